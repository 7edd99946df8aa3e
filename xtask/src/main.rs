//! Build automation: `cargo xtask <task>` (see README.md).
//!
//! - `fmu`:  build the release library and write target/fmu/Parachute.fmu
//! - `demo`: the main job: Table 2 through the packaged FMU, beside the paper
//! - `test`: the whole test suite (cargo tests, then Python tests in a pinned venv)
//! - `report`: the whole paper through the FMU, into target/report/ and docs/validation/
//!   (`--check`: fail if docs/validation/ is not what the code produces)
//! - `bench`: benchmarks and docs/performance.md (`--quick`: a short smoke run)
//! - `cross-check`: the FMU, reference results and ReadMe in the FMI cross-check layout
//!   (`--out DIR`, default target/cross-check)

// Names follow the paper's nomenclature (V0, t_O, ...).
#![allow(non_snake_case)]

mod bench;
mod cross_check;
mod demo;
mod fmu;
mod report;
mod test;

use std::path::{Path, PathBuf};
use std::process::{Command, ExitCode};

/// The workspace root.
pub fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .expect("xtask lives in the workspace")
        .to_path_buf()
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

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let result = match args.first().map(String::as_str) {
        Some("fmu") => fmu::build().map(|p| println!("wrote {}", p.display())),
        Some("demo") => demo::run(),
        Some("test") => test::run(),
        Some("report") => report::run(args.iter().any(|a| a == "--check")),
        Some("bench") => bench::run(args.iter().any(|a| a == "--quick")),
        Some("cross-check") => cross_check::run(&args[1..]),
        _ => Err(
            "usage: cargo xtask <fmu | demo | test | report [--check] | bench [--quick] | cross-check [--out DIR]>"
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
