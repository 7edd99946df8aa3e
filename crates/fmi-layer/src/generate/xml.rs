//! The modelDescription as serde reads it: what the generator needs of an FMI 2.0 file.

use serde::Deserialize;

#[derive(Deserialize)]
pub(super) struct Md {
    #[serde(rename = "@guid")]
    pub(super) guid: String,
    #[serde(rename = "@fmiVersion")]
    pub(super) fmi_version: String,
    #[serde(rename = "@numberOfEventIndicators")]
    pub(super) number_of_event_indicators: Option<usize>,
    #[serde(rename = "CoSimulation")]
    pub(super) co_simulation: Option<Interface>,
    #[serde(rename = "ModelExchange")]
    pub(super) model_exchange: Option<Interface>,
    #[serde(rename = "TypeDefinitions")]
    pub(super) type_definitions: Option<TypeDefinitions>,
    #[serde(rename = "LogCategories")]
    pub(super) log_categories: Option<LogCategories>,
    #[serde(rename = "ModelVariables")]
    pub(super) model_variables: ModelVariables,
    #[serde(rename = "ModelStructure")]
    pub(super) model_structure: ModelStructure,
}

#[derive(Deserialize)]
pub(super) struct Interface {
    #[serde(rename = "@modelIdentifier")]
    pub(super) model_identifier: String,
}

#[derive(Deserialize)]
pub(super) struct TypeDefinitions {
    #[serde(rename = "SimpleType", default)]
    pub(super) types: Vec<SimpleType>,
}

#[derive(Deserialize)]
pub(super) struct SimpleType {
    #[serde(rename = "@name")]
    pub(super) name: String,
    #[serde(rename = "Enumeration")]
    pub(super) enumeration: Option<Enumeration>,
}

#[derive(Deserialize)]
pub(super) struct Enumeration {
    #[serde(rename = "Item", default)]
    pub(super) items: Vec<Item>,
}

#[derive(Deserialize)]
/// An item of an enumeration type, as the XML gives it.
pub struct Item {
    /// Its name.
    #[serde(rename = "@name")]
    pub name: String,
    /// Its value (FMI 2.0: 1, 2, ... in order).
    #[serde(rename = "@value")]
    pub value: i32,
    /// Its description, if it has one.
    #[serde(rename = "@description")]
    pub description: Option<String>,
}

#[derive(Deserialize)]
pub(super) struct LogCategories {
    #[serde(rename = "Category", default)]
    pub(super) categories: Vec<Category>,
}

#[derive(Deserialize)]
pub(super) struct Category {
    #[serde(rename = "@name")]
    pub(super) name: String,
}

#[derive(Deserialize)]
pub(super) struct ModelVariables {
    #[serde(rename = "ScalarVariable", default)]
    pub(super) variables: Vec<ScalarVariable>,
}

#[derive(Deserialize)]
pub(super) struct Typed {
    #[serde(rename = "@start")]
    pub(super) start: Option<String>,
    #[serde(rename = "@declaredType")]
    pub(super) declared_type: Option<String>,
    #[serde(rename = "@unit")]
    pub(super) unit: Option<String>,
    #[serde(rename = "@derivative")]
    pub(super) derivative: Option<usize>,
    #[serde(rename = "@min")]
    pub(super) min: Option<String>,
    #[serde(rename = "@max")]
    pub(super) max: Option<String>,
}

#[derive(Deserialize)]
pub(super) struct ScalarVariable {
    #[serde(rename = "@name")]
    pub(super) name: String,
    #[serde(rename = "@valueReference")]
    pub(super) value_reference: u32,
    #[serde(rename = "@causality")]
    pub(super) causality: Option<String>,
    #[serde(rename = "@variability")]
    pub(super) variability: Option<String>,
    #[serde(rename = "@initial")]
    pub(super) initial: Option<String>,
    #[serde(rename = "@description")]
    pub(super) description: Option<String>,
    #[serde(rename = "Real")]
    pub(super) real: Option<Typed>,
    #[serde(rename = "Integer")]
    pub(super) integer: Option<Typed>,
    #[serde(rename = "Boolean")]
    pub(super) boolean: Option<Typed>,
    #[serde(rename = "String")]
    pub(super) string: Option<Typed>,
    #[serde(rename = "Enumeration")]
    pub(super) enumeration: Option<Typed>,
}

#[derive(Deserialize, Default)]
pub(super) struct Unknowns {
    #[serde(rename = "Unknown", default)]
    pub(super) unknowns: Vec<Unknown>,
}

#[derive(Deserialize)]
pub(super) struct Unknown {
    #[serde(rename = "@index")]
    pub(super) index: usize,
    #[serde(rename = "@dependencies")]
    pub(super) dependencies: Option<String>,
    #[serde(rename = "@dependenciesKind")]
    pub(super) dependencies_kind: Option<String>,
}

#[derive(Deserialize)]
pub(super) struct ModelStructure {
    #[serde(rename = "Outputs", default)]
    pub(super) outputs: Unknowns,
    #[serde(rename = "Derivatives", default)]
    pub(super) derivatives: Unknowns,
    #[serde(rename = "InitialUnknowns", default)]
    pub(super) initial_unknowns: Unknowns,
}
