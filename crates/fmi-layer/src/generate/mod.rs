//! The XML-to-Rust generator, for build scripts (feature `generate`): every FMI 2.0
//! modelDescription in a directory is a model, checked and turned into the Rust the layer
//! reads, so that a model's code names its variables and writes none of their plumbing.
//!
//! For `<dir>/<id>.xml` (its file name is its modelIdentifier; the blocks it includes are in
//! `<dir>/blocks/`, see `assemble`) and, if there is one, `<dir>/<id>.fmi3.xml` (what only
//! FMI 3.0 says: the names of the event indicators), [`generate`] writes `$OUT_DIR/<id>.xml`,
//! the complete FMI 2.0 modelDescription, and `$OUT_DIR/<id>.rs`: the GUID, the model identifier,
//! the log categories, the variable table, one value reference and one start value
//! constant per variable (`vr::m`, `start::m`), the parameters as one record (`Params`:
//! fields, start values, get and set by value reference, their part of the serialized
//! state), the ModelStructure and the `DESCRIPTION` the layer reads; and
//! `$OUT_DIR/<id>.fmi3.xml`, the FMI 3.0 modelDescription written from the FMI 2.0 one.
//! `$OUT_DIR/models.rs` names them all (see [`generate`]). Code that names a variable the
//! XML lacks fails to compile; an XML the standard's rules refuse stops the build.

mod assemble;
mod blocks;
mod extensions;
mod fmi3;
mod lookup;
mod structure;
mod variables;
mod xml;

pub use xml::Item;

use extensions::Fmi3Extensions;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use variables::Variables;
use xml::Md;

thread_local! {
    /// The modelDescription being read, for the messages of `fail`.
    static XML: std::cell::RefCell<String> = const { std::cell::RefCell::new(String::new()) };
}

/// Stops the build with `msg`, naming the modelDescription being read.
fn fail(msg: String) -> ! {
    panic!("{}: {msg}", XML.with_borrow(|x| x.clone()))
}

/// `causality` -> `Causality`.
fn camel(s: &str) -> String {
    let mut c = s.chars();
    match c.next() {
        Some(f) => f.to_uppercase().collect::<String>() + c.as_str(),
        None => String::new(),
    }
}

/// One model: a modelDescription the generator has read, checked and written out.
pub struct Model {
    /// Its modelIdentifier (the XML's file name, the FMU's and its binary's).
    pub id: String,
    /// Its source XML (which `assemble` makes the complete FMI 2.0 modelDescription of).
    pub xml: PathBuf,
    md: Md,
    includes: Vec<assemble::Included>,
}

impl Model {
    /// The items of the XML's enumeration type `name`, if it declares one.
    pub fn enumeration(&self, name: &str) -> Option<&[Item]> {
        let types = self.md.type_definitions.as_ref()?;
        let t = types.types.iter().find(|t| t.name == name)?;
        t.enumeration.as_ref().map(|e| &e.items[..])
    }

    /// Stops the build with `msg` about this model (a check of the model's own).
    pub fn fail(&self, msg: &str) -> ! {
        panic!("{}: {msg}", self.xml.display())
    }
}

/// Reads every `<dir>/<id>.xml` (in file-name order), checks it, writes its module and its
/// FMI 3.0 modelDescription into `$OUT_DIR`, and writes `$OUT_DIR/models.rs`: one module
/// `<snake id>_description` per model (the generated items, over the layer's types at
/// `$layer`, the path by which the including crate names this crate) and the macro
/// `with_models!`, which hands `(<Id>, <snake id>, <snake id>_description)` of each to a macro.
/// Panics (stops the build) at the first rule an XML breaks.
pub fn generate(dir: &Path, layer: &str) -> Vec<Model> {
    println!("cargo:rerun-if-changed={}", dir.display());
    let out_dir = PathBuf::from(std::env::var("OUT_DIR").expect("OUT_DIR: run from build.rs"));
    let models: Vec<Model> = model_files(dir)
        .into_iter()
        .map(|xml| describe(xml, dir, &out_dir))
        .collect();
    std::fs::write(out_dir.join("models.rs"), roster(&models, layer)).unwrap();
    models
}

/// `<dir>/<id>.xml`, in file-name order (not the `<id>.fmi3.xml` beside them).
fn model_files(dir: &Path) -> Vec<PathBuf> {
    let entries = std::fs::read_dir(dir).unwrap_or_else(|e| panic!("{}: {e}", dir.display()));
    let mut files: Vec<PathBuf> = entries
        .flatten()
        .map(|e| e.path())
        .filter(|p| p.extension().is_some_and(|x| x == "xml"))
        .filter(|p| !p.to_string_lossy().ends_with(".fmi3.xml"))
        .collect();
    files.sort();
    files
}

/// `ParachuteForce` -> `parachute_force`.
pub fn snake(id: &str) -> String {
    let mut out = String::new();
    for (i, c) in id.chars().enumerate() {
        if c.is_uppercase() && i > 0 {
            out.push('_');
        }
        out.extend(c.to_lowercase());
    }
    out
}

/// Assembles one model's XML (with the blocks of `dir`), checks it and writes its complete
/// FMI 2.0 modelDescription, its module and its FMI 3.0 modelDescription.
fn describe(xml: PathBuf, dir: &Path, out_dir: &Path) -> Model {
    XML.set(xml.display().to_string());
    println!("cargo:rerun-if-changed={}", xml.display());
    let src = std::fs::read_to_string(&xml).unwrap_or_else(|e| fail(format!("cannot read: {e}")));
    let assembled = assemble::assemble(&src, dir);
    let md = parse(&assembled.xml);
    let id = model_identifier(&md);
    if xml.file_stem().is_none_or(|s| *s != *id) {
        fail(format!("the file of model {id} is named {id}.xml"));
    }
    check_type_names(&md);
    let vars = Variables::collect(&md);
    structure::check_structure(&md, &vars);
    let ext = Fmi3Extensions::read(&xml.with_extension("fmi3.xml"));
    let indicators = extensions::event_indicators(&md, &ext);
    let mut out = header(&xml, &md, &id);
    out.push_str(&structure::structure_items(&md));
    out.push_str(&vars.items());
    out.push_str(&blocks::include_items(&md, &assembled.includes));
    out.push_str(DESCRIPTION);
    let (fmi2_name, fmi3_name) = (format!("{id}.xml"), format!("{id}.fmi3.xml"));
    std::fs::write(out_dir.join(&fmi2_name), &assembled.xml).unwrap();
    write_fmi3(&md, &indicators, &assembled.xml, &out_dir.join(&fmi3_name));
    writeln!(
        out,
        "/// The value references of the event indicators, in order.
pub const EVENT_INDICATORS: [u32; {}] = {indicators:?};
/// The complete FMI 2.0 modelDescription.xml, assembled by the generator from the source
/// at [`XML_PATH`] and the blocks it includes.
pub const XML: &str = include_str!(concat!(env!(\"OUT_DIR\"), \"/{fmi2_name}\"));
/// The FMI 3.0 modelDescription.xml, written by the generator from this one.
pub const FMI3_XML: &str = include_str!(concat!(env!(\"OUT_DIR\"), \"/{fmi3_name}\"));",
        indicators.len()
    )
    .unwrap();
    std::fs::write(out_dir.join(format!("{id}.rs")), out).unwrap();
    Model {
        id,
        xml,
        md,
        includes: assembled.includes,
    }
}

/// `$OUT_DIR/models.rs` (see [`generate`]).
fn roster(models: &[Model], layer: &str) -> String {
    let mut out = String::from("// Generated by fmi-layer's generator. Do not edit.\n");
    out.push_str(&blocks::block_types(models));
    let mut calls = String::new();
    for m in models {
        let (id, snake) = (&m.id, snake(&m.id));
        writeln!(
            out,
            "/// Generated from {xml}: {id}'s GUID, variable table, value references (`vr::`),
/// start values (`start::`), parameters (`Params`) and the `DESCRIPTION` the FMI layer reads.
pub mod {snake}_description {{
    /// The modelDescription this module is generated from.
    pub const XML_PATH: &str = {xml:?};
    use {layer}::fmi::bytes::{{ReadError, Reader, Writer}};
    use {layer}::fmi::model::{{load_real, Model}};
    use {layer}::fmi::vars::{{Causality, Description, Initial, VarInfo, VarType, Variability}};
    use {layer}::fmi2::state::settable_in as fmi2_settable;
    use {layer}::fmi3::state::settable_in as fmi3_settable;
    include!(concat!(env!(\"OUT_DIR\"), \"/{id}.rs\"));
}}",
            xml = m.xml.display().to_string(),
        )
        .unwrap();
        writeln!(calls, "            ({id}, {snake}, {snake}_description),").unwrap();
    }
    writeln!(
        out,
        "/// Calls `$m! {{ (<Id>, <binding>, <description>), ... }}` once, with every model of
/// modelDescription/ in file-name order: its modelIdentifier, the module of its binding (by
/// convention the snake_case id: `src/<snake id>.rs`, with its in-process exports `fmi2`
/// and `fmi3`) and its generated description module. The one list of the models, read off
/// the directory.
#[macro_export]
macro_rules! with_models {{
    ($m:ident) => {{
        $m! {{
{calls}        }}
    }};
}}"
    )
    .unwrap();
    out
}

/// Writes the FMI 3.0 modelDescription of the complete FMI 2.0 one `src` and checks what it
/// lists against it.
fn write_fmi3(md: &Md, indicators: &[u32], src: &str, dest: &Path) {
    let source = XML.with_borrow(|x| x.clone());
    let cx = fmi3::Context {
        units: &units(md),
        vrs: &md
            .model_variables
            .variables
            .iter()
            .map(|v| v.value_reference)
            .collect::<Vec<_>>(),
        event_indicators: indicators,
        source: &source,
        model_exchange: md.model_exchange.is_some(),
    };
    let out = fmi3::convert(src, &cx).unwrap_or_else(|e| fail(format!("FMI 3.0: {e}")));
    check_fmi3(md, &out, indicators.len(), cx.vrs.len());
    std::fs::write(dest, out).unwrap();
}

/// No type (FMI 2.0's SimpleTypes, FMI 3.0's unit types) has a variable's name: FMI 3.0
/// gives them one namespace.
fn check_type_names(md: &Md) {
    let simple = md
        .type_definitions
        .iter()
        .flat_map(|t| &t.types)
        .map(|t| t.name.clone());
    let unit = units(md).into_iter().map(|u| fmi3::unit_type(&u));
    for name in simple.chain(unit) {
        if md.model_variables.variables.iter().any(|v| v.name == name) {
            fail(format!(
                "the type {name} has a variable's name (FMI 3.0 refuses it)"
            ));
        }
    }
}

/// The units of the Real variables, sorted.
fn units(md: &Md) -> Vec<String> {
    let units: std::collections::BTreeSet<String> = md
        .model_variables
        .variables
        .iter()
        .filter_map(|v| v.real.as_ref()?.unit.clone())
        .collect();
    if md.type_definitions.is_none() && !units.is_empty() {
        fail("FMI 3.0: the unit types need a TypeDefinitions element".into());
    }
    units.into_iter().collect()
}

/// The FMI 3.0 file `out` lists as many variables, outputs, derivatives, initial unknowns
/// and event indicators as the FMI 2.0 one.
fn check_fmi3(md: &Md, out: &str, indicators: usize, variables: usize) {
    let count = |pat: &str| out.matches(pat).count();
    let ms = &md.model_structure;
    for (what, fmi2, fmi3) in [
        (
            "variables",
            variables,
            count(" valueReference=")
                - count("  <Output ")
                - count("<ContinuousStateDerivative ")
                - count("<InitialUnknown ")
                - count("<EventIndicator "),
        ),
        ("outputs", ms.outputs.unknowns.len(), count("<Output ")),
        (
            "derivatives",
            ms.derivatives.unknowns.len(),
            count("<ContinuousStateDerivative "),
        ),
        (
            "initial unknowns",
            ms.initial_unknowns.unknowns.len(),
            count("<InitialUnknown "),
        ),
        ("event indicators", indicators, count("<EventIndicator ")),
    ] {
        if fmi2 != fmi3 {
            fail(format!(
                "FMI 3.0: {fmi3} {what}, not the {fmi2} that the FMI 2.0 file gives"
            ));
        }
    }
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
    co_simulation: true, // the generator requires the CoSimulation element
    model_exchange: HAS_MODEL_EXCHANGE,
    n_states: STATES.len(),
    n_event_indicators: NUMBER_OF_EVENT_INDICATORS,
    independent: INDEPENDENT,
};
";

/// Deserializes the complete XML; the FMI version must be 2.0.
fn parse(xml: &str) -> Md {
    let md: Md = quick_xml::de::from_str(xml).unwrap_or_else(|e| fail(format!("{e}")));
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
        "// Generated by fmi-layer's generator from {}. Do not edit.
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
