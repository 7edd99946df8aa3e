//! Build automation: `cargo xtask <task>` (see README.md).
//!
//! - `fmu`:  build the release libraries and write target/fmu/Parachute.fmu (`--require-win64`:
//!   fail rather than package linux64 only where the Windows cross toolchain is missing;
//!   `--twice`: build again and check that every package is the same, byte for byte)
//! - `demo`: the main job: Table 2 through the packaged FMU, beside the paper
//! - `dispersion [STUDY] [OPTIONS]`: a dispersion study (python/parachute_dispersion; the
//!   default study examples/studies/descent.toml) in the examples' venv
//! - `test`: the whole test suite; checks (and where it may, installs) its prerequisites first
//! - `report`: the whole paper through the FMU, into target/report/ and docs/validation/
//!   (`--check`: fail if docs/validation/ is not what the code produces)
//! - `bench`: benchmarks and docs/performance.md (`--quick`: a short smoke run)
//! - `cross-check`: the FMU, reference results and ReadMe in the FMI cross-check layout
//!   (`--out DIR`, default target/cross-check)
//! - `mutants`: mutation testing with cargo-mutants; the modules it runs get their rows in
//!   docs/testing.md (`--file GLOB`: only those files; `--in-diff REV`: only the mutants of
//!   what changed since REV, a verdict without rows; `--ci`: what CI runs)
//! - `drift REV`: how far both FMUs' outputs moved since commit REV (largest relative change
//!   in FMI 2.0 and 3.0 Co-Simulation and in Model Exchange; fails above 1e-13)
//!
//! `fmu`, `demo` and `bench` need only a Rust toolchain (and a C linker). `report`,
//! `cross-check` and `test` drive the FMU through the `fmi` crate's importer, whose bindgen
//! needs libclang: they run in an xtask built with the `importer` feature, which a plain
//! `cargo xtask` starts for them (after `test` has seen to the prerequisites).

// Names follow the paper's nomenclature (V0, t_O, ...).
#![allow(non_snake_case)]

mod bench;
#[cfg(feature = "importer")]
mod cross_check;
mod demo;
mod dispersion;
mod drift;
mod examples;
mod fmu;
mod mutants;
mod prereq;
mod progress;
#[cfg(feature = "importer")]
mod report;
#[cfg(feature = "importer")]
mod test;
mod venv;

use std::path::{Path, PathBuf};
use std::process::{Command, ExitCode};

/// The workspace root.
pub fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .expect("xtask lives in the workspace")
        .to_path_buf()
}

/// Where cargo builds: CARGO_TARGET_DIR, else target/ in the workspace.
pub fn target_dir() -> PathBuf {
    std::env::var_os("CARGO_TARGET_DIR").map_or_else(|| root().join("target"), PathBuf::from)
}

/// The cargo that runs this task.
pub fn cargo() -> String {
    std::env::var("CARGO").unwrap_or_else(|_| "cargo".into())
}

/// Runs a command in the workspace root, failing on a non-zero exit.
pub fn run(cmd: &mut Command) -> Result<(), String> {
    eprintln!("xtask: $ {cmd:?}");
    let status = cmd
        .current_dir(root())
        .status()
        .map_err(|e| format!("cannot start {cmd:?}: {e}"))?;
    if status.success() {
        Ok(())
    } else {
        Err(format!("{cmd:?} failed with {status}"))
    }
}

/// Runs this task again in an xtask built with the importer (see the module documentation).
#[cfg(not(feature = "importer"))]
fn with_importer(args: &[String]) -> Result<(), String> {
    run(Command::new(cargo())
        .args([
            "run",
            "--quiet",
            "--package",
            "xtask",
            "--features",
            "importer",
            "--",
        ])
        .args(args))
}

#[cfg(feature = "importer")]
fn importer_task(args: &[String]) -> Result<(), String> {
    let flag = |f: &str| args.iter().any(|a| a == f);
    match args[0].as_str() {
        "test" => test::run(),
        "report" => report::run(flag("--check")),
        _ => cross_check::run(&args[1..]),
    }
}

#[cfg(not(feature = "importer"))]
fn importer_task(args: &[String]) -> Result<(), String> {
    with_importer(args)
}

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let flag = |f: &str| args.iter().any(|a| a == f);
    let result = match args.first().map(String::as_str) {
        Some("fmu") => {
            if flag("--require-win64") {
                std::env::set_var("PARACHUTE_REQUIRE_WIN64", "1");
            }
            let written = fmu::written().map(|lines| lines.iter().for_each(|l| println!("{l}")));
            if flag("--twice") {
                written.and_then(|()| fmu::check_reproducible())
            } else {
                written
            }
        }
        Some("demo") => demo::run(),
        Some("prereqs") => prereq::list(),
        Some("examples") => examples::run(flag("--quick")),
        Some("dispersion") => dispersion::run(&args[1..]),
        Some("test") => prereq::ensure().and_then(|()| {
            // the whole suite ships the Windows binary and tests it
            std::env::set_var("PARACHUTE_REQUIRE_WIN64", "1");
            importer_task(&args)
        }),
        Some("report") | Some("cross-check") => importer_task(&args),
        Some("bench") => bench::run(flag("--quick")),
        Some("mutants") => mutants::run(&args[1..]),
        Some("drift") => match args.get(1) {
            Some(rev) => drift::run_task(rev),
            None => Err("usage: cargo xtask drift REV".into()),
        },
        _ => Err(
            "usage: cargo xtask <fmu [--require-win64] [--twice] | demo | examples [--quick] | dispersion [STUDY] [OPTIONS] | test | prereqs | report [--check] | bench [--quick] | cross-check [--out DIR] | mutants [--file GLOB] [--in-diff REV] [--ci] | drift REV>"
                .into(),
        ),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("xtask: error: {e}");
            ExitCode::FAILURE
        }
    }
}
