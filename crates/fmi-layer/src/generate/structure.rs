//! ModelStructure: checked against what the variables require, and generated as STATES,
//! DEPENDENCIES and the lookup tables by value reference.

use super::fail;
use super::variables::Variables;
use super::xml::{Md, Unknown, Unknowns};
use std::collections::BTreeSet;

/// ModelStructure's Outputs, InitialUnknowns and Derivatives list exactly what the
/// variables require, in ascending order.
pub(super) fn check_structure(md: &Md, vars: &Variables) {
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
pub(super) fn structure_items(md: &Md) -> String {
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
