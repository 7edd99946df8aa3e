//! `modelDescription/<id>.fmi3.xml`: what only a model's FMI 3.0 modelDescription has (array
//! views of scalar variables; the event indicators, which FMI 3.0 names and FMI 2.0 only
//! counts).

use super::fail;
use super::fmi3;
use super::variables::{check_position, ident};
use super::xml::{Md, ScalarVariable};
use serde::Deserialize;
use std::collections::HashSet;
use std::path::Path;

/// `modelDescription/<model>.fmi3.xml` (none: nothing beyond the FMI 2.0 file).
#[derive(Deserialize, Default)]
pub(super) struct Fmi3Extensions {
    #[serde(rename = "ArrayView", default)]
    arrays: Vec<ArrayViewXml>,
    #[serde(rename = "EventIndicator", default)]
    event_indicators: Vec<EventIndicatorXml>,
}

#[derive(Deserialize)]
struct EventIndicatorXml {
    #[serde(rename = "@name")]
    name: String,
}

impl Fmi3Extensions {
    /// Reads `path` if it exists.
    pub(super) fn read(path: &Path) -> Fmi3Extensions {
        println!("cargo:rerun-if-changed={}", path.display());
        let Ok(xml) = std::fs::read_to_string(path) else {
            return Fmi3Extensions::default();
        };
        let at = path.display();
        quick_xml::de::from_str(&xml).unwrap_or_else(|e| fail(format!("{at}: {e}")))
    }
}

#[derive(Deserialize)]
struct ArrayViewXml {
    #[serde(rename = "@name")]
    name: String,
    #[serde(rename = "@valueReference")]
    value_reference: u32,
    #[serde(rename = "@elements")]
    elements: String,
    #[serde(rename = "@description")]
    description: String,
}

/// The array views of `path`, checked: each a new name and value reference, its elements
/// Real variables of the model that agree on causality, variability, unit, min and max.
pub(super) fn array_views(md: &Md, ext: Fmi3Extensions) -> Vec<fmi3::Array> {
    let vars = &md.model_variables.variables;
    let mut taken: HashSet<u32> = vars.iter().map(|v| v.value_reference).collect();
    ext.arrays
        .into_iter()
        .enumerate()
        .map(|(k, a)| {
            // after the scalars, in order
            check_position(&a.name, a.value_reference, vars.len() + k + 1);
            let elements: Vec<&ScalarVariable> = a
                .elements
                .split_whitespace()
                .map(|n| {
                    vars.iter()
                        .find(|v| v.name == n && v.real.is_some())
                        .unwrap_or_else(|| fail(format!("{}: {n} is not a Real variable", a.name)))
                })
                .collect();
            let key = |v: &ScalarVariable| {
                let r = v.real.as_ref().unwrap();
                (
                    v.causality.clone(),
                    v.variability.clone(),
                    r.unit.clone(),
                    r.min.clone(),
                    r.max.clone(),
                )
            };
            if elements.is_empty() || elements.iter().any(|e| key(e) != key(elements[0])) {
                fail(format!(
                    "{}: the elements must agree on causality, variability, unit, min and max",
                    a.name
                ));
            }
            if elements[0].causality.as_deref() != Some("input") {
                fail(format!(
                    "{}: only inputs are arrays (see the file's comment)",
                    a.name
                ));
            }
            if !taken.insert(a.value_reference) || vars.iter().any(|v| v.name == a.name) {
                fail(format!("{}: its name or value reference is taken", a.name));
            }
            fmi3::Array {
                name: a.name,
                vr: a.value_reference,
                description: a.description,
                elements: elements.iter().map(|e| e.value_reference).collect(),
            }
        })
        .collect()
}

/// ARRAYS.
pub(super) fn array_items(arrays: &[fmi3::Array]) -> String {
    let entries: Vec<String> = arrays
        .iter()
        .map(|a| {
            format!(
                "    ArrayView {{ name: {:?}, vr: {}, elements: &{:?} }},",
                a.name, a.vr, a.elements
            )
        })
        .collect();
    format!(
        "/// FMI 3.0's array variables (views of scalar variables).\npub static ARRAYS: [ArrayView; {}] = [\n{}\n];\n",
        arrays.len(),
        entries.join("\n")
    )
}

/// The arrays' value-reference constants, for the `vr` module.
pub(super) fn array_vrs(arrays: &[fmi3::Array]) -> String {
    arrays
        .iter()
        .map(|a| {
            let id = ident(&a.name);
            format!(
                "    /// `{}` (FMI 3.0 only): {}\n    pub const {id}: u32 = {};\n",
                a.name, a.description, a.vr
            )
        })
        .collect()
}

/// The value references of the event-indicator variables the extensions name (each a local
/// continuous Real), as many as numberOfEventIndicators says.
pub(super) fn event_indicators(md: &Md, ext: &Fmi3Extensions) -> Vec<u32> {
    let n = md.number_of_event_indicators.unwrap_or(0);
    if ext.event_indicators.len() != n {
        fail(format!(
            "numberOfEventIndicators = {n}, but <model>.fmi3.xml names {} EventIndicator",
            ext.event_indicators.len()
        ));
    }
    let vars = &md.model_variables.variables;
    ext.event_indicators
        .iter()
        .map(|EventIndicatorXml { name }| {
            let Some(v) = vars.iter().find(|v| v.name == *name) else {
                fail(format!("event indicator {name} is not a variable"));
            };
            let local = v.causality.as_deref().unwrap_or("local") == "local";
            let continuous = v.variability.as_deref().unwrap_or("continuous") == "continuous";
            if v.real.is_none() || !local || !continuous {
                fail(format!(
                    "{name}: an event indicator is a local continuous Real"
                ));
            }
            v.value_reference
        })
        .collect()
}
