//! Reads each model's modelDescription (the single source of truth for its variables; see
//! `MODELS`), checks its ModelStructure and its Canopy items, and generates
//! `$OUT_DIR/<module>.rs`: the GUID, the model identifier, the log categories, the variable
//! table, one value reference and one start value constant per variable, the parameters as
//! one record (`Params`: so a model writes no field, getter, setter or state code for them),
//! the enumeration items and the `DESCRIPTION` the FMI layer reads. Code that names a variable the XML lacks
//! fails to compile. The Canopy items are checked against Table 1 as the physics crate has it.

#[path = "build/fmi3.rs"]
mod fmi3;

use serde::Deserialize;
use std::collections::{BTreeMap, BTreeSet, HashSet};
use std::fmt::Write as _;
use std::path::Path;

#[derive(Deserialize)]
struct Md {
    #[serde(rename = "@guid")]
    guid: String,
    #[serde(rename = "@fmiVersion")]
    fmi_version: String,
    #[serde(rename = "@numberOfEventIndicators")]
    number_of_event_indicators: Option<usize>,
    #[serde(rename = "CoSimulation")]
    co_simulation: Option<Interface>,
    #[serde(rename = "ModelExchange")]
    model_exchange: Option<Interface>,
    #[serde(rename = "TypeDefinitions")]
    type_definitions: Option<TypeDefinitions>,
    #[serde(rename = "LogCategories")]
    log_categories: Option<LogCategories>,
    #[serde(rename = "ModelVariables")]
    model_variables: ModelVariables,
    #[serde(rename = "ModelStructure")]
    model_structure: ModelStructure,
}

#[derive(Deserialize)]
struct Interface {
    #[serde(rename = "@modelIdentifier")]
    model_identifier: String,
}

#[derive(Deserialize)]
struct TypeDefinitions {
    #[serde(rename = "SimpleType", default)]
    types: Vec<SimpleType>,
}

#[derive(Deserialize)]
struct SimpleType {
    #[serde(rename = "@name")]
    name: String,
    #[serde(rename = "Enumeration")]
    enumeration: Option<Enumeration>,
}

#[derive(Deserialize)]
struct Enumeration {
    #[serde(rename = "Item", default)]
    items: Vec<Item>,
}

#[derive(Deserialize)]
struct Item {
    #[serde(rename = "@name")]
    name: String,
    #[serde(rename = "@value")]
    value: i32,
    #[serde(rename = "@description")]
    description: Option<String>,
}

#[derive(Deserialize)]
struct LogCategories {
    #[serde(rename = "Category", default)]
    categories: Vec<Category>,
}

#[derive(Deserialize)]
struct Category {
    #[serde(rename = "@name")]
    name: String,
}

#[derive(Deserialize)]
struct ModelVariables {
    #[serde(rename = "ScalarVariable", default)]
    variables: Vec<ScalarVariable>,
}

#[derive(Deserialize)]
struct Typed {
    #[serde(rename = "@start")]
    start: Option<String>,
    #[serde(rename = "@declaredType")]
    declared_type: Option<String>,
    #[serde(rename = "@unit")]
    unit: Option<String>,
    #[serde(rename = "@derivative")]
    derivative: Option<usize>,
    #[serde(rename = "@min")]
    min: Option<String>,
    #[serde(rename = "@max")]
    max: Option<String>,
}

#[derive(Deserialize)]
struct ScalarVariable {
    #[serde(rename = "@name")]
    name: String,
    #[serde(rename = "@valueReference")]
    value_reference: u32,
    #[serde(rename = "@causality")]
    causality: Option<String>,
    #[serde(rename = "@variability")]
    variability: Option<String>,
    #[serde(rename = "@initial")]
    initial: Option<String>,
    #[serde(rename = "@description")]
    description: Option<String>,
    #[serde(rename = "Real")]
    real: Option<Typed>,
    #[serde(rename = "Integer")]
    integer: Option<Typed>,
    #[serde(rename = "Boolean")]
    boolean: Option<Typed>,
    #[serde(rename = "String")]
    string: Option<Typed>,
    #[serde(rename = "Enumeration")]
    enumeration: Option<Typed>,
}

#[derive(Deserialize, Default)]
struct Unknowns {
    #[serde(rename = "Unknown", default)]
    unknowns: Vec<Unknown>,
}

#[derive(Deserialize)]
struct Unknown {
    #[serde(rename = "@index")]
    index: usize,
    #[serde(rename = "@dependencies")]
    dependencies: Option<String>,
    #[serde(rename = "@dependenciesKind")]
    dependencies_kind: Option<String>,
}

#[derive(Deserialize)]
struct ModelStructure {
    #[serde(rename = "Outputs", default)]
    outputs: Unknowns,
    #[serde(rename = "Derivatives", default)]
    derivatives: Unknowns,
    #[serde(rename = "InitialUnknowns", default)]
    initial_unknowns: Unknowns,
}

fn camel(s: &str) -> String {
    let mut c = s.chars();
    match c.next() {
        Some(f) => f.to_uppercase().collect::<String>() + c.as_str(),
        None => String::new(),
    }
}

/// The XML's Canopy items: value = Table 1's number, description = "<name>: CD0 <min>-<max>,
/// n <n>, beta <beta>" with the cells of data/canopies.csv (the physics crate's `CELLS`).
fn check_canopy_items(md: &Md) {
    let rows = &parachute_physics::canopy::CELLS;
    let types = md
        .type_definitions
        .as_ref()
        .map(|t| &t.types[..])
        .unwrap_or_default();
    let canopy = types
        .iter()
        .find(|t| t.name == "Canopy")
        .and_then(|t| t.enumeration.as_ref())
        .unwrap_or_else(|| fail("no Canopy enumeration type".into()));
    if canopy.items.len() != rows.len() {
        fail(format!(
            "Canopy has {} items, Table 1 {} rows",
            canopy.items.len(),
            rows.len()
        ));
    }
    for (item, [no, name, _, cd0_min, cd0_max, n, beta]) in canopy.items.iter().zip(rows) {
        let want = format!("{name}: CD0 {cd0_min}-{cd0_max}, n {n}, beta {beta}");
        // the item name is the canopy's name as an identifier: "Extended skirt 14.3%" ->
        // ExtendedSkirt14_3
        let ident: String = name
            .replace('.', "_")
            .split([' ', '-', '%'])
            .map(camel)
            .collect();
        if item.value.to_string() != *no
            || item.description.as_deref() != Some(&want)
            || item.name != ident
        {
            fail(format!(
                "Canopy item {} ({:?}) is not Table 1 row {no}: {want}",
                item.value, item.description
            ));
        }
    }
}

/// A min or max attribute as Rust (`1e-3`; none: the infinity `open`); it must be a finite
/// number.
fn bound(name: &str, what: &str, v: &Option<String>, open: &str) -> String {
    match v {
        None => open.into(),
        Some(s) => match s.parse::<f64>() {
            Ok(x) if x.is_finite() => format!("{x:?}"),
            _ => fail(format!("{name}: {what} = {s:?} is not a finite number")),
        },
    }
}

/// The models: (modelDescription, generated module, the event-indicator variables in
/// order, what only the FMI 3.0 modelDescription has if anything: array views of scalar
/// variables). FMI 3.0 lists the event indicators as variables (ModelStructure/EventIndicator);
/// FMI 2.0 only counts them and has no place to name them (an Annotations element inside a
/// ScalarVariable is valid FMI 2.0, but the `fmi` crate's importer refuses it), so their
/// names are here and the XML declares them as local variables.
const MODELS: [(&str, &str, &[&str], Option<&str>); 2] = [
    (
        "modelDescription/modelDescription.xml",
        "model_description.rs",
        &["z_shock", "z_steady"],
        None,
    ),
    (
        "modelDescription/ParachuteForce.xml",
        "force_description.rs",
        &[],
        Some("modelDescription/ParachuteForce.fmi3.xml"),
    ),
];

/// modelDescription/<model>.fmi3.xml.
#[derive(Deserialize, Default)]
struct Fmi3Extensions {
    #[serde(rename = "ArrayView", default)]
    arrays: Vec<ArrayViewXml>,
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
fn array_views(md: &Md, path: Option<&str>) -> Vec<fmi3::Array> {
    let Some(path) = path else {
        return Vec::new();
    };
    println!("cargo:rerun-if-changed={path}");
    let xml = std::fs::read_to_string(path).unwrap_or_else(|e| fail(format!("{path}: {e}")));
    let ext: Fmi3Extensions =
        quick_xml::de::from_str(&xml).unwrap_or_else(|e| fail(format!("{path}: {e}")));
    let vars = &md.model_variables.variables;
    let mut taken: HashSet<u32> = vars.iter().map(|v| v.value_reference).collect();
    ext.arrays
        .into_iter()
        .map(|a| {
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
fn array_items(arrays: &[fmi3::Array]) -> String {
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
fn array_vrs(arrays: &[fmi3::Array]) -> String {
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

thread_local! {
    /// The modelDescription being read, for the messages of `fail`.
    static XML: std::cell::Cell<&'static str> = const { std::cell::Cell::new("") };
}

fn fail(msg: String) -> ! {
    panic!("{}: {msg}", XML.get())
}

/// FNV-1a 64 over every file the FMU binary is built from, in path order: the binary's
/// source identity, which the packaged FMU carries (resources/source-hash) so that tests
/// refuse a stale one.
fn source_hash() -> String {
    fn walk(dir: &Path, files: &mut Vec<std::path::PathBuf>) {
        println!("cargo:rerun-if-changed={}", dir.display());
        let Ok(entries) = std::fs::read_dir(dir) else {
            return;
        };
        for e in entries.flatten() {
            let p = e.path();
            if p.is_dir() {
                walk(&p, files);
            } else {
                files.push(p);
            }
        }
    }
    let mut files = vec![
        Path::new("build.rs").to_path_buf(),
        Path::new("Cargo.toml").to_path_buf(),
        Path::new("data/canopies.csv").to_path_buf(),
    ];
    for dir in [
        "src",
        "modelDescription",
        "fmus",
        "build",
        "crates/physics",
        "crates/fmi-layer",
    ] {
        walk(Path::new(dir), &mut files);
    }
    files.retain(|p| !p.components().any(|c| c.as_os_str() == "target"));
    files.sort();
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for f in &files {
        println!("cargo:rerun-if-changed={}", f.display());
        let data = std::fs::read(f).unwrap_or_default();
        for b in f.to_string_lossy().bytes().chain([0]).chain(data) {
            h = (h ^ b as u64).wrapping_mul(0x0100_0000_01b3);
        }
    }
    format!("{h:016x}")
}

fn main() {
    // `cargo xtask mutants` names the hash itself: hashing src/ would rebuild the whole crate
    // for every mutant, and a mutant's tree packages no FMU that could be stale.
    println!("cargo:rerun-if-env-changed=PARACHUTE_SOURCE_HASH");
    let hash = std::env::var("PARACHUTE_SOURCE_HASH").unwrap_or_else(|_| source_hash());
    println!("cargo:rustc-env=PARACHUTE_SOURCE_HASH={hash}");
    for (xml, module, indicators, fmi3_extensions) in MODELS {
        describe(xml, module, indicators, fmi3_extensions);
    }
}

/// Checks one model's XML and writes its module.
fn describe(xml: &'static str, module: &str, indicators: &[&str], fmi3_extensions: Option<&str>) {
    XML.set(xml);
    let path = Path::new(xml);
    let md = parse(path);
    let id = model_identifier(&md);
    check_canopy_items(&md);
    let mut vars = Variables::collect(&md);
    check_structure(&md, &vars);
    let indicators = event_indicators(&md, indicators);
    let arrays = array_views(&md, fmi3_extensions);
    vars.vrs.push_str(&array_vrs(&arrays));
    let mut out = header(path, &md, &id);
    out.push_str(&structure_items(&md));
    out.push_str(&vars.items());
    out.push_str(&array_items(&arrays));
    out.push_str(DESCRIPTION);
    let out_dir = Path::new(&std::env::var("OUT_DIR").unwrap()).to_path_buf();
    let fmi3_name = module.replace(".rs", ".fmi3.xml");
    write_fmi3(&md, &indicators, &arrays, xml, &out_dir.join(&fmi3_name));
    writeln!(
        out,
        "/// The value references of the event indicators, in order.
pub const EVENT_INDICATORS: [u32; {}] = {indicators:?};
/// The FMI 3.0 modelDescription.xml, written by build.rs from this one (build/fmi3.rs).
pub const FMI3_XML: &str = include_str!(concat!(env!(\"OUT_DIR\"), \"/{fmi3_name}\"));",
        indicators.len()
    )
    .unwrap();
    std::fs::write(out_dir.join(module), out).unwrap();
}

/// The value references of the event-indicator variables `names` (each a local continuous
/// Real), as many as numberOfEventIndicators says.
fn event_indicators(md: &Md, names: &[&str]) -> Vec<u32> {
    let n = md.number_of_event_indicators.unwrap_or(0);
    if names.len() != n {
        fail(format!(
            "numberOfEventIndicators = {n}, but build.rs's MODELS names {} event indicators",
            names.len()
        ));
    }
    let vars = &md.model_variables.variables;
    names
        .iter()
        .map(|name| {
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

/// Writes the FMI 3.0 modelDescription and checks what it lists against the FMI 2.0 one.
fn write_fmi3(md: &Md, indicators: &[u32], arrays: &[fmi3::Array], xml: &str, dest: &Path) {
    let src = std::fs::read_to_string(xml).unwrap_or_else(|e| fail(format!("cannot read: {e}")));
    let vrs: Vec<u32> = md
        .model_variables
        .variables
        .iter()
        .map(|v| v.value_reference)
        .collect();
    let units: BTreeSet<String> = md
        .model_variables
        .variables
        .iter()
        .filter_map(|v| v.real.as_ref()?.unit.clone())
        .collect();
    if md.type_definitions.is_none() && !units.is_empty() {
        fail("FMI 3.0: the unit types need a TypeDefinitions element".into());
    }
    let units: Vec<String> = units.into_iter().collect();
    let cx = fmi3::Context {
        arrays,
        units: &units,
        vrs: &vrs,
        event_indicators: indicators,
        source: xml,
        model_exchange: md.model_exchange.is_some(),
    };
    let out = fmi3::convert(&src, &cx).unwrap_or_else(|e| fail(format!("FMI 3.0: {e}")));
    let count = |s: &str, pat: &str| s.matches(pat).count();
    let ms = &md.model_structure;
    for (what, fmi2, fmi3) in [
        (
            "variables",
            vrs.len() + arrays.len(),
            count(&out, " valueReference=")
                - count(&out, "  <Output ")
                - count(&out, "<ContinuousStateDerivative ")
                - count(&out, "<InitialUnknown ")
                - count(&out, "<EventIndicator "),
        ),
        (
            "outputs",
            ms.outputs.unknowns.len(),
            count(&out, "<Output "),
        ),
        (
            "derivatives",
            ms.derivatives.unknowns.len(),
            count(&out, "<ContinuousStateDerivative "),
        ),
        (
            "initial unknowns",
            ms.initial_unknowns.unknowns.len(),
            count(&out, "<InitialUnknown "),
        ),
        (
            "event indicators",
            indicators.len(),
            count(&out, "<EventIndicator "),
        ),
    ] {
        if fmi2 != fmi3 {
            fail(format!(
                "FMI 3.0: {fmi3} {what}, not the {fmi2} that the FMI 2.0 file and the arrays give"
            ));
        }
    }
    std::fs::write(dest, out).unwrap();
}

/// What the generic FMI layer needs of a modelDescription, from the items above.
const DESCRIPTION: &str = "
/// What the generic FMI layer needs of the modelDescription.
pub const DESCRIPTION: Description = Description {
    model_identifier: MODEL_IDENTIFIER,
    guid: GUID,
    variables: &VARIABLES,
    log_categories: &LOG_CATEGORIES,
    lookup,
    co_simulation: true, // build.rs requires the CoSimulation element
    model_exchange: HAS_MODEL_EXCHANGE,
    n_states: STATES.len(),
    n_event_indicators: NUMBER_OF_EVENT_INDICATORS,
    independent: INDEPENDENT,
    arrays: &ARRAYS,
};
";

/// Reads and deserializes the XML; the FMI version must be 2.0.
fn parse(path: &Path) -> Md {
    println!("cargo:rerun-if-changed={}", path.display());
    let xml = std::fs::read_to_string(path).unwrap_or_else(|e| fail(format!("cannot read: {e}")));
    let md: Md = quick_xml::de::from_str(&xml).unwrap_or_else(|e| fail(format!("{e}")));
    if md.fmi_version != "2.0" {
        fail(format!("fmiVersion {} is not 2.0", md.fmi_version));
    }
    md
}

/// The modelIdentifier, the same for both interfaces.
fn model_identifier(md: &Md) -> String {
    let id = md
        .co_simulation
        .as_ref()
        .map(|c| c.model_identifier.clone())
        .unwrap_or_else(|| fail("no CoSimulation element".into()));
    if md
        .model_exchange
        .as_ref()
        .is_some_and(|me| me.model_identifier != id)
    {
        fail("ModelExchange and CoSimulation modelIdentifiers differ".into());
    }
    id
}

/// GUID, modelIdentifier, interfaces and log categories.
fn header(path: &Path, md: &Md, id: &str) -> String {
    let cats: Vec<&str> = md
        .log_categories
        .as_ref()
        .map(|l| l.categories.iter().map(|c| c.name.as_str()).collect())
        .unwrap_or_default();
    format!(
        "// Generated by build.rs from {}. Do not edit.
/// The GUID of modelDescription.xml; fmi2Instantiate checks it.
pub const GUID: &str = {:?};
/// The modelIdentifier (the binary's name).
pub const MODEL_IDENTIFIER: &str = {id:?};
/// Whether the XML declares Model Exchange.
pub const HAS_MODEL_EXCHANGE: bool = {};
/// The declared log categories, in XML order.
pub const LOG_CATEGORIES: [&str; {}] = {cats:?};
",
        path.display(),
        md.guid,
        md.model_exchange.is_some(),
        cats.len(),
    )
}

/// What the variable list gives: the generated table, constants and lookup entries, and
/// the ModelStructure the standard requires of it.
#[derive(Default)]
struct Variables {
    table: String,
    vrs: String,
    starts: String,
    /// (type, vr) -> index into VARIABLES, for the lookup tables
    by_type: BTreeMap<&'static str, Vec<(u32, usize)>>,
    seen: HashSet<(&'static str, u32)>,
    /// 1-based indices of the derivatives, outputs and required initial unknowns
    derivatives: BTreeSet<usize>,
    outputs: BTreeSet<usize>,
    initial_unknowns: BTreeSet<usize>,
    /// The parameters (causality="parameter"), in XML order, for the generated `Params`
    params: Vec<Param>,
}

/// One parameter of the generated `Params` record.
struct Param {
    /// Its Rust name (the field and the vr:: and start:: constants).
    id: String,
    /// Its base type (Real, Integer, an Enumeration too, or Boolean) and the Rust type of
    /// its values (also the name of the state writer's method).
    ty: (&'static str, &'static str),
    description: String,
}

/// The base type, its element and the Rust type of a variable's values.
fn base_type(v: &ScalarVariable) -> (&'static str, &Typed, &'static str) {
    match (&v.real, &v.integer, &v.boolean, &v.string, &v.enumeration) {
        (Some(e), None, None, None, None) => ("Real", e, "f64"),
        (None, Some(e), None, None, None) => ("Integer", e, "i32"),
        (None, None, Some(e), None, None) => ("Boolean", e, "bool"),
        (None, None, None, Some(e), None) => ("String", e, "&str"),
        (None, None, None, None, Some(e)) => ("Integer", e, "i32"),
        _ => fail(format!("{}: needs exactly one type element", v.name)),
    }
}

/// The initial attribute, with the standard's default for the causality.
fn initial_of<'a>(v: &'a ScalarVariable, causality: &str, el: &Typed) -> &'a str {
    match (v.initial.as_deref(), causality) {
        (Some(x), _) => x,
        (None, "parameter") => "exact",
        (None, "calculatedParameter") => "calculated",
        (None, "output") | (None, "local") if el.start.is_some() => "exact",
        (None, "output") | (None, "local") => "calculated",
        _ => "none",
    }
}

/// The Rust name of a variable: der(V) -> der_V.
fn ident(name: &str) -> String {
    match name.strip_prefix("der(").and_then(|r| r.strip_suffix(')')) {
        Some(state) => format!("der_{state}"),
        None => name.to_string(),
    }
    .replace(['.', '[', ']', ','], "_")
}

/// The start value as a Rust literal of `rust_ty`.
fn start_literal(v: &ScalarVariable, s: &str, rust_ty: &str) -> String {
    let bad = format!("{}: bad start", v.name);
    match rust_ty {
        "f64" => format!("{:?}", s.parse::<f64>().unwrap_or_else(|_| fail(bad))),
        "i32" => s.parse::<i32>().unwrap_or_else(|_| fail(bad)).to_string(),
        "bool" => match s {
            "true" | "1" => "true".into(),
            "false" | "0" => "false".into(),
            _ => fail(bad),
        },
        _ => format!("{s:?}"),
    }
}

impl Variables {
    fn collect(md: &Md) -> Variables {
        let mut vars = Variables::default();
        let n = md.model_variables.variables.len();
        for (i, v) in md.model_variables.variables.iter().enumerate() {
            vars.add(i, v, n);
        }
        vars
    }

    /// Checks variable `i` (0-based) and records it.
    fn add(&mut self, i: usize, v: &ScalarVariable, n: usize) {
        let causality = v.causality.as_deref().unwrap_or("local");
        let variability = v.variability.as_deref().unwrap_or("continuous");
        let (ty, el, rust_ty) = base_type(v);
        let initial = initial_of(v, causality, el);
        check_variable(v, ty, el, initial, causality);
        if !self.seen.insert((ty, v.value_reference)) {
            fail(format!(
                "{}: value reference {} of type {ty} used twice",
                v.name, v.value_reference
            ));
        }
        self.by_type
            .entry(ty)
            .or_default()
            .push((v.value_reference, i));
        self.record_structure(i + 1, v, el, ty, initial, causality, n);
        self.emit(v, el, ty, rust_ty, causality, variability, initial);
    }

    /// What ModelStructure must list for variable `index` (1-based).
    #[allow(clippy::too_many_arguments)]
    fn record_structure(
        &mut self,
        index: usize,
        v: &ScalarVariable,
        el: &Typed,
        ty: &str,
        initial: &str,
        causality: &str,
        n: usize,
    ) {
        if let Some(state) = el.derivative {
            self.derivatives.insert(index);
            if state == 0 || state > n {
                fail(format!(
                    "{}: derivative={state} is not a variable index",
                    v.name
                ));
            }
            if ty != "Real" || matches!(initial, "approx" | "calculated") {
                self.initial_unknowns.insert(index);
            }
        }
        if causality == "output" {
            self.outputs.insert(index);
        }
        if (causality == "output" && matches!(initial, "approx" | "calculated"))
            || causality == "calculatedParameter"
        {
            self.initial_unknowns.insert(index);
        }
    }

    /// The variable's VarInfo entry, its vr:: constant and its start:: constant.
    #[allow(clippy::too_many_arguments)]
    fn emit(
        &mut self,
        v: &ScalarVariable,
        el: &Typed,
        ty: &str,
        rust_ty: &str,
        causality: &str,
        variability: &str,
        initial: &str,
    ) {
        let declared = match &el.declared_type {
            Some(t) => format!("Some({t:?})"),
            None => "None".into(),
        };
        writeln!(
            self.table,
            "    VarInfo {{ name: {:?}, vr: {}, ty: VarType::{ty}, causality: Causality::{}, variability: Variability::{}, initial: Initial::{}, declared_type: {declared}, unit: {:?}, start: {:?}, min: {}, max: {}, description: {:?}, settable_fmi2: fmi2_settable(Causality::{2}, Variability::{3}, Initial::{4}), settable_fmi3: fmi3_settable(Causality::{2}, Variability::{3}, Initial::{4}) }},",
            v.name,
            v.value_reference,
            camel(causality),
            camel(variability),
            camel(initial),
            el.unit.clone().unwrap_or_default(),
            el.start.clone().unwrap_or_default(),
            bound(&v.name, "min", &el.min, "f64::NEG_INFINITY"),
            bound(&v.name, "max", &el.max, "f64::INFINITY"),
            v.description.clone().unwrap_or_default()
        )
        .unwrap();
        let id = ident(&v.name);
        let doc = v.description.as_deref().unwrap_or("");
        if causality == "parameter" {
            self.params.push(Param {
                id: id.clone(),
                ty: match rust_ty {
                    "f64" => ("Real", "f64"),
                    "i32" => ("Integer", "i32"),
                    "bool" => ("Boolean", "bool"),
                    _ => fail(format!(
                        "{}: a {ty} parameter has no place in Params",
                        v.name
                    )),
                },
                description: doc.to_string(),
            });
        }
        writeln!(self.vrs, "    /// `{}`: {doc}", v.name).unwrap();
        writeln!(self.vrs, "    pub const {id}: u32 = {};", v.value_reference).unwrap();
        if let Some(s) = &el.start {
            let lit = start_literal(v, s, rust_ty);
            writeln!(self.starts, "    pub const {id}: {rust_ty} = {lit};").unwrap();
        }
    }

    /// VARIABLES, the lookup tables and function, vr:: and start::.
    fn items(&self) -> String {
        let n = self.table.lines().count();
        let mut out = format!(
            "/// Every ScalarVariable, in XML order (index i + 1).\npub static VARIABLES: [VarInfo; {n}] = [\n{}];\n",
            self.table
        );
        out.push_str(&lookup_items(&self.by_type));
        writeln!(
            out,
            "/// Value references by variable name.\n#[allow(non_upper_case_globals, dead_code)]\npub mod vr {{\n{}}}",
            self.vrs
        )
        .unwrap();
        writeln!(
            out,
            "/// Start values by variable name.\n#[allow(non_upper_case_globals, dead_code)]\npub mod start {{\n{}}}",
            self.starts
        )
        .unwrap();
        out.push_str(&params_items(&self.params));
        out
    }
}

/// The generated `Params` (see [`params_items`]) around its field list.
const PARAMS: &str = "
/// The parameters of the XML (causality=\"parameter\"), in XML order, as the user set them.
/// What a value may be is the layer's to check (the XML's range) and the model's (its
/// physics): `Params` only holds it.
#[derive(Clone, Copy, Debug, PartialEq)]
#[allow(non_snake_case)]
pub struct Params {
@FIELDS@}

/// A parameter's value, by its base type (an Enumeration is an Integer).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Value {
    Real(f64),
    Integer(i32),
    Boolean(bool),
}

#[allow(dead_code, clippy::match_single_binding)]
impl Params {
    /// The start values of the XML.
    pub const START: Params = Params {
@START@    };
@ACCESS@
    /// Writes every parameter, in XML order: its part of the serialized state.
    pub fn save(&self, w: &mut Writer) {
@SAVE@    }

    /// Reads every parameter in the order [`Params::save`] writes them and hands each to
    /// `set`, which checks and keeps it.
    pub fn load(
        r: &mut Reader<'_>,
        mut set: impl FnMut(u32, Value) -> Result<(), ReadError>,
    ) -> Result<(), ReadError> {
@LOAD@        Ok(())
    }
}
";

/// The value of a parameter of one base type by value reference, to read and to set.
const ACCESS: &str = "
    /// The @TY@ parameter with value reference `r`; None if `r` is not one.
    #[inline]
    pub fn @GET@(&self, r: u32) -> Option<@RUST@> {
        Some(match r {
@ARMS@            _ => return None,
        })
    }

    /// Where the @TY@ parameter with value reference `r` is kept; None if `r` is not one.
    #[inline]
    pub fn @GET@_mut(&mut self, r: u32) -> Option<&mut @RUST@> {
        Some(match r {
@MUT_ARMS@            _ => return None,
        })
    }
";

/// `Params`, the parameters of the XML as one record (the [`PARAMS`] template): the
/// struct with its start values, the value of each by value reference, and its part of the
/// serialized state.
fn params_items(params: &[Param]) -> String {
    let each = |f: &dyn Fn(&Param) -> String| params.iter().map(f).collect::<String>();
    let mut access = String::new();
    for (ty, rust_ty, get) in [
        ("Real", "f64", "real"),
        ("Integer", "i32", "integer"),
        ("Boolean", "bool", "boolean"),
    ] {
        let mine: Vec<&Param> = params.iter().filter(|p| p.ty.0 == ty).collect();
        let arms = |value: &str| -> String {
            let arm = |p: &&Param| format!("            vr::{0} => {value}self.{0},\n", p.id);
            mine.iter().map(arm).collect()
        };
        access += &ACCESS
            .replace("@MUT_ARMS@", &arms("&mut "))
            .replace("@ARMS@", &arms(""))
            .replace("@TY@", ty)
            .replace("@GET@", get)
            .replace("@RUST@", rust_ty);
    }
    PARAMS
        .replace(
            "@FIELDS@",
            &each(&|p| format!("    /// {}\n    pub {}: {},\n", p.description, p.id, p.ty.1)),
        )
        .replace(
            "@START@",
            &each(&|p| format!("        {0}: start::{0},\n", p.id)),
        )
        .replace("@ACCESS@", &access)
        .replace(
            "@SAVE@",
            &each(&|p| format!("        w.{}(self.{});\n", p.ty.1, p.id)),
        )
        .replace(
            "@LOAD@",
            &each(&|p| {
                format!(
                    "        set(vr::{}, Value::{}(r.{}()?))?;\n",
                    p.id, p.ty.0, p.ty.1
                )
            }),
        )
}

/// The rules of the standard (and of fmpy's validator) for one variable.
fn check_variable(v: &ScalarVariable, ty: &str, el: &Typed, initial: &str, causality: &str) {
    if ty != "Real" && v.variability.is_none() {
        fail(format!(
            "{}: non-Real variables must state their variability",
            v.name
        ));
    }
    if v.description.as_deref().unwrap_or("").is_empty() {
        fail(format!("{}: every variable needs a description", v.name));
    }
    let needs_start = matches!(initial, "exact" | "approx") || causality == "input";
    if needs_start != el.start.is_some() {
        fail(format!(
            "{}: start value present iff initial is exact/approx or input",
            v.name
        ));
    }
}

/// ModelStructure's Outputs, InitialUnknowns and Derivatives list exactly what the
/// variables require, in ascending order.
fn check_structure(md: &Md, vars: &Variables) {
    let listed = |u: &Unknowns, what: &str| -> BTreeSet<usize> {
        let v: Vec<usize> = u.unknowns.iter().map(|x| x.index).collect();
        if v.windows(2).any(|w| w[0] >= w[1]) {
            fail(format!(
                "ModelStructure/{what} must be in ascending index order"
            ));
        }
        v.into_iter().collect()
    };
    let ms = &md.model_structure;
    for (list, what, want) in [
        (&ms.outputs, "Outputs", &vars.outputs),
        (
            &ms.initial_unknowns,
            "InitialUnknowns",
            &vars.initial_unknowns,
        ),
        (&ms.derivatives, "Derivatives", &vars.derivatives),
    ] {
        if listed(list, what) != *want {
            fail(format!("ModelStructure/{what} must list exactly {want:?}"));
        }
    }
}

/// The value reference of the variable with 1-based `index`.
fn vr_of(md: &Md, index: usize) -> u32 {
    md.model_variables
        .variables
        .get(index.wrapping_sub(1))
        .map(|v| v.value_reference)
        .unwrap_or_else(|| fail(format!("index {index} is not a variable")))
}

/// One Unknown's dependencies as (unknown vr, known vrs, kinds); both must be given.
fn dependency_entry(md: &Md, u: &Unknown) -> String {
    let kinds = ["dependent", "constant", "fixed", "tunable", "discrete"];
    let Some(d) = &u.dependencies else {
        fail(format!(
            "Unknown {}: give its dependencies explicitly",
            u.index
        ));
    };
    let list: Vec<usize> = d
        .split_whitespace()
        .map(|x| {
            x.parse()
                .unwrap_or_else(|_| fail(format!("bad dependencies {d:?}")))
        })
        .collect();
    let kind: Vec<&str> = u
        .dependencies_kind
        .as_deref()
        .unwrap_or_else(|| fail(format!("Unknown {}: give dependenciesKind", u.index)))
        .split_whitespace()
        .collect();
    if kind.len() != list.len() || kind.iter().any(|k| !kinds.contains(k)) {
        fail(format!("Unknown {}: bad dependenciesKind", u.index));
    }
    let known: Vec<String> = list.iter().map(|&i| vr_of(md, i).to_string()).collect();
    let kind: Vec<String> = kind.iter().map(|k| format!("{k:?}")).collect();
    format!(
        "    ({}, &[{}], &[{}]),",
        vr_of(md, u.index),
        known.join(", "),
        kind.join(", ")
    )
}

/// STATES, NUMBER_OF_EVENT_INDICATORS, INDEPENDENT and DEPENDENCIES.
fn structure_items(md: &Md) -> String {
    let ms = &md.model_structure;
    let independent = md
        .model_variables
        .variables
        .iter()
        .find(|v| v.causality.as_deref() == Some("independent"))
        .map_or("None".into(), |v| format!("Some({})", v.value_reference));
    let deps: Vec<String> = ms
        .outputs
        .unknowns
        .iter()
        .chain(&ms.derivatives.unknowns)
        .map(|u| dependency_entry(md, u))
        .collect();
    let states: Vec<String> = ms
        .derivatives
        .unknowns
        .iter()
        .map(|u| {
            let der = &md.model_variables.variables[u.index - 1];
            let Some(state) = der.real.as_ref().and_then(|r| r.derivative) else {
                fail(format!(
                    "{}: a listed derivative needs a derivative attribute",
                    der.name
                ));
            };
            format!("({}, {})", vr_of(md, state), der.value_reference)
        })
        .collect();
    format!(
        "/// (state, derivative) value references, in ModelStructure/Derivatives order.
pub const STATES: [(u32, u32); {}] = [{}];
/// numberOfEventIndicators.
pub const NUMBER_OF_EVENT_INDICATORS: usize = {};
/// The value reference of the independent variable (time), if there is one.
pub const INDEPENDENT: Option<u32> = {};
/// The declared dependencies of Outputs and Derivatives: (unknown, knowns, kinds) by
/// value reference.
#[allow(clippy::type_complexity)]
pub static DEPENDENCIES: &[(u32, &[u32], &[&str])] = &[
{}
];
",
        states.len(),
        states.join(", "),
        md.number_of_event_indicators.unwrap_or(0),
        independent,
        deps.join("\n")
    )
}

/// Tables indexed by value reference (the variable in VARIABLES, or None), one per base
/// type, and the lookup function over them that fmi2GetReal calls for every value.
fn lookup_items(by_type: &BTreeMap<&'static str, Vec<(u32, usize)>>) -> String {
    let mut out = String::new();
    let mut arms = String::new();
    for ty in ["Real", "Integer", "Boolean", "String"] {
        let entries = by_type.get(ty).cloned().unwrap_or_default();
        let len = entries.iter().map(|e| e.0 as usize + 1).max().unwrap_or(0);
        if len > 4096 {
            fail(format!(
                "{ty} value references up to {len}: too sparse for a lookup table"
            ));
        }
        let mut table = vec!["None".to_string(); len];
        for (r, i) in entries {
            table[r as usize] = format!("Some(&VARIABLES[{i}])");
        }
        let name = ty.to_uppercase();
        let table = table.join(", ");
        writeln!(
            out,
            "static LOOKUP_{name}: [Option<&VarInfo>; {len}] = [{table}];"
        )
        .unwrap();
        writeln!(arms, "        VarType::{ty} => &LOOKUP_{name},").unwrap();
    }
    writeln!(
        out,
        "/// The variable of base type `ty` with value reference `vr`, from a table indexed by the
/// value reference: fmi2GetReal and fmi2SetReal call it for every value.
#[inline]
pub fn lookup(ty: VarType, vr: u32) -> Option<&'static VarInfo> {{
    let table: &[Option<&VarInfo>] = match ty {{
{arms}    }};
    table.get(vr as usize).copied().flatten()
}}"
    )
    .unwrap();
    out
}
