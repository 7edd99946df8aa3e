//! The lookup tables by value reference, generated from the variables' (type, vr) pairs.

use super::fail;
use std::collections::BTreeMap;
use std::fmt::Write as _;

/// Tables indexed by value reference (the variable in VARIABLES, or None), one per base
/// type, and the lookup function over them that fmi2GetReal calls for every value.
pub(super) fn lookup_items(by_type: &BTreeMap<&'static str, Vec<(u32, usize)>>) -> String {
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
