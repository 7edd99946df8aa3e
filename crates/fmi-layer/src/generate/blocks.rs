//! What is generated of the blocks a model includes (see `assemble`): one record of a
//! block's parameters and one of its value references, each declared once for every model
//! (`blocks::<Block>`, `blocks::<Block>Vrs` in `$OUT_DIR/models.rs`), and per include the
//! model's `Params::<prefix><block>_block()` and `block_vr::<prefix><block>`, so that code
//! shared by the models reads a block the same way whatever its prefix and positions.

use super::assemble::Included;
use super::variables::{base_type, ident};
use super::xml::{Md, ScalarVariable};
use super::{fail, snake, Model};
use std::collections::BTreeMap;
use std::fmt::Write as _;

/// One variable of an include: its name in the block, the model's variable, and whether it
/// is a parameter.
struct Member<'a> {
    name: String,
    var: &'a ScalarVariable,
    parameter: bool,
}

/// The variables of `inc` in `md`, named as in the block.
fn members<'a>(md: &'a Md, inc: &Included) -> Vec<Member<'a>> {
    let vars = &md.model_variables.variables[inc.first..inc.first + inc.len];
    vars.iter()
        .map(|v| Member {
            name: ident(v.name.strip_prefix(&inc.prefix).unwrap_or(&v.name)),
            var: v,
            parameter: v.causality.as_deref() == Some("parameter"),
        })
        .collect()
}

/// The Rust type of a parameter's values.
fn rust_type(v: &ScalarVariable) -> &'static str {
    match base_type(v).2 {
        t @ ("f64" | "i32" | "bool") => t,
        _ => fail(format!(
            "{}: a block's parameter is Real, Integer or Boolean",
            v.name
        )),
    }
}

/// The name of an include's accessor and value-reference record: `<prefix><snake block>`.
fn include_name(inc: &Included) -> String {
    format!("{}{}", inc.prefix, snake(&inc.block))
}

/// A model's items for its includes: `Params::<name>_block()` and `block_vr::<name>`.
pub(super) fn include_items(md: &Md, includes: &[Included]) -> String {
    if includes.is_empty() {
        return String::new();
    }
    let (mut access, mut vrs) = (String::new(), String::new());
    for inc in includes {
        let (block, name) = (&inc.block, include_name(inc));
        let ms = members(md, inc);
        let fields: String = ms
            .iter()
            .filter(|m| m.parameter)
            .map(|m| format!("            {}: self.{},\n", m.name, ident(&m.var.name)))
            .collect();
        writeln!(
            access,
            "    /// The parameters of the {block} block included with prefix {:?}.
    pub fn {name}_block(&self) -> super::blocks::{block} {{
        super::blocks::{block} {{
{fields}        }}
    }}",
            inc.prefix
        )
        .unwrap();
        let fields: String = ms
            .iter()
            .map(|m| format!("        {}: {},\n", m.name, m.var.value_reference))
            .collect();
        writeln!(
            vrs,
            "    /// The value references of the {block} block included with prefix {:?}.
    pub const {name}: super::super::blocks::{block}Vrs = super::super::blocks::{block}Vrs {{
{fields}    }};",
            inc.prefix
        )
        .unwrap();
    }
    format!(
        "
#[allow(dead_code)]
impl Params {{
{access}}}

/// The value references of each included block, by `<prefix><block>`.
#[allow(non_upper_case_globals, dead_code)]
pub mod block_vr {{
{vrs}}}
"
    )
}

/// `blocks`: each block's parameter record and value-reference record, once (from the
/// first model that includes it; every include of a block has the same variables).
pub(super) fn block_types(models: &[Model]) -> String {
    let mut first: BTreeMap<&str, (&Model, &Included)> = BTreeMap::new();
    for m in models {
        for inc in &m.includes {
            let seen = first.entry(&inc.block).or_insert((m, inc));
            let names = |(m, i): (&Model, &Included)| -> Vec<String> {
                members(&m.md, i).into_iter().map(|x| x.name).collect()
            };
            if names(*seen) != names((m, inc)) {
                fail(format!("two includes of block {} differ", inc.block));
            }
        }
    }
    if first.is_empty() {
        return String::new();
    }
    let mut out = String::new();
    for (block, (m, inc)) in first {
        out += &block_type(block, &members(&m.md, inc));
    }
    format!(
        "/// The blocks of variables the models include (modelDescription/blocks/): for each, its
/// parameters as one record and its variables' value references as another.
#[allow(non_snake_case, dead_code)]
pub mod blocks {{
{out}}}
"
    )
}

/// The two records of one block.
fn block_type(block: &str, ms: &[Member<'_>]) -> String {
    let doc = |m: &Member<'_>| m.var.description.clone().unwrap_or_default();
    let params: String = ms
        .iter()
        .filter(|m| m.parameter)
        .map(|m| {
            let (d, t) = (doc(m), rust_type(m.var));
            format!("        /// {d}\n        pub {}: {t},\n", m.name)
        })
        .collect();
    let vrs: String = ms
        .iter()
        .map(|m| format!("        /// `{}`\n        pub {}: u32,\n", m.name, m.name))
        .collect();
    format!(
        "    /// The parameters of one {block} block (modelDescription/blocks/{block}.xml), as the
    /// user set them.
    #[derive(Clone, Copy, Debug, PartialEq)]
    pub struct {block} {{
{params}    }}

    /// The value references of one {block} block's variables in the model that includes it.
    #[derive(Clone, Copy, Debug, PartialEq, Eq)]
    pub struct {block}Vrs {{
{vrs}    }}
"
    )
}
