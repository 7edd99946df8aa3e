//! The models' build script: the generator (fmi-layer's `generate`) turns every
//! modelDescription/<id>.xml into its Rust module and its FMI 3.0 modelDescription; what is
//! left here is the models' own: their Canopy items against Table 1 as the physics crate has
//! it, and the hash of the sources the FMU binaries are built from.

use fmi_layer::generate::{generate, Item, Model};
use std::path::Path;

fn main() {
    // `cargo xtask mutants` names the hash itself: hashing src/ would rebuild the whole crate
    // for every mutant, and a mutant's tree packages no FMU that could be stale.
    println!("cargo:rerun-if-env-changed=PARACHUTE_SOURCE_HASH");
    let hash = std::env::var("PARACHUTE_SOURCE_HASH").unwrap_or_else(|_| source_hash());
    println!("cargo:rustc-env=PARACHUTE_SOURCE_HASH={hash}");
    for model in generate(Path::new("modelDescription"), "fmi_layer") {
        if let Some(items) = model.enumeration("Canopy") {
            check_canopy_items(&model, items);
        }
    }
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
fn check_canopy_items(model: &Model, canopy: &[Item]) {
    let rows = &parachute_physics::canopy::CELLS;
    if canopy.len() != rows.len() {
        model.fail(&format!(
            "Canopy has {} items, Table 1 {} rows",
            canopy.len(),
            rows.len()
        ));
    }
    for (item, [no, name, _, cd0_min, cd0_max, n, beta]) in canopy.iter().zip(rows) {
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
            model.fail(&format!(
                "Canopy item {} ({:?}) is not Table 1 row {no}: {want}",
                item.value, item.description
            ));
        }
    }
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
