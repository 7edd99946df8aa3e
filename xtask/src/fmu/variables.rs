//! The variable tables of every FMU, from the generated descriptions (so from the XML):
//! docs/variables.md, and the rows of each documentation/index.html.

use super::{esc, PRODUCTS};
use crate::root;
use parachute::fmi::vars::{Causality, VarInfo, VarType};

/// The variable's type as its modelDescription names it (an Enumeration by its type).
pub fn type_name(v: &VarInfo) -> String {
    match (v.ty, v.declared_type) {
        (VarType::Integer, Some(t)) => format!("Enumeration ({t})"),
        (ty, _) => format!("{ty:?}"),
    }
}

/// The variable's range, `[min, max]` with `-` for an open end, or empty if it has none.
pub fn range(v: &VarInfo) -> String {
    let end = |b: f64| {
        if b.is_finite() {
            b.to_string()
        } else {
            "-".into()
        }
    };
    if v.min.is_finite() || v.max.is_finite() {
        format!("[{}, {}]", end(v.min), end(v.max))
    } else {
        String::new()
    }
}

/// The causality's name in the XML.
pub fn causality(c: Causality) -> &'static str {
    match c {
        Causality::Parameter => "parameter",
        Causality::CalculatedParameter => "calculatedParameter",
        Causality::Input => "input",
        Causality::Output => "output",
        Causality::Local => "local",
        Causality::Independent => "independent",
    }
}

/// One FMU's table in Markdown.
fn table(id: &str, vars: &[VarInfo]) -> String {
    let cell = |s: &str| s.replace('|', "\\|");
    let mut out = format!(
        "## {id}.fmu\n\n| name | causality | type | unit | start | range | value reference | description |\n|---|---|---|---|---|---|---|---|\n"
    );
    for v in vars {
        out += &format!(
            "| `{}` | {} | {} | {} | {} | {} | {} | {} |\n",
            v.name,
            causality(v.causality),
            type_name(v),
            cell(v.unit),
            cell(v.start),
            range(v),
            v.vr,
            cell(v.description)
        );
    }
    out
}

/// docs/variables.md as the XML gives it.
pub fn markdown() -> String {
    let tables: Vec<String> = PRODUCTS
        .iter()
        .map(|p| table(p.id, p.description.variables))
        .collect();
    include_str!("variables.md").replace("{tables}", &tables.join("\n"))
}

/// Writes docs/variables.md.
pub fn write() -> Result<(), String> {
    let path = root().join("docs/variables.md");
    std::fs::write(&path, markdown()).map_err(|e| format!("{}: {e}", path.display()))
}

/// A table's rows in HTML (documentation/index.html).
pub fn html_rows(vars: &[&VarInfo]) -> String {
    vars.iter()
        .map(|v| {
            format!(
                "<tr><td><code>{}</code></td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>\n",
                esc(v.name),
                esc(&type_name(v)),
                esc(v.unit),
                esc(v.start),
                esc(&range(v)),
                v.vr,
                esc(v.description)
            )
        })
        .collect()
}

/// The header row of an HTML variable table.
pub const HTML_HEAD: &str = "<tr><th>name</th><th>type</th><th>unit</th><th>start</th><th>range</th><th>value reference</th><th>description</th></tr>";

#[cfg(test)]
mod tests {
    #[test]
    fn docs_variables_md_is_what_the_xml_gives() {
        let path = crate::root().join("docs/variables.md");
        let committed = std::fs::read_to_string(&path).unwrap_or_default();
        assert!(
            committed == super::markdown(),
            "docs/variables.md differs from the modelDescriptions: run `cargo xtask fmu` and commit it"
        );
    }

    #[test]
    fn every_variable_has_a_row_with_its_type_range_and_reference() {
        let md = super::markdown();
        for p in super::PRODUCTS {
            let section = md.split(&format!("## {}.fmu", p.id)).nth(1).unwrap();
            let section = section.split("\n## ").next().unwrap();
            for v in p.description.variables {
                let row = section
                    .lines()
                    .find(|l| l.starts_with(&format!("| `{}` |", v.name)))
                    .unwrap_or_else(|| panic!("{}: no row for {}", p.id, v.name));
                assert!(row.contains(&format!(" {} |", v.vr)), "{row}");
                assert!(row.contains(&super::type_name(v)), "{row}");
            }
        }
        let m = parachute::parachute_force_description::VARIABLES
            .iter()
            .find(|v| v.name == "m")
            .unwrap();
        assert_eq!(super::range(m), "[0.001, 10000000]");
    }
}
