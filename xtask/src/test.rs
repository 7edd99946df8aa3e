//! `cargo xtask test`: the whole suite. Builds the FMU, runs every cargo test (physics,
//! FMI layer, importer tests on the packaged FMU, the Windows DLL under wine), writes the
//! cross-check tree, then the Python tests (fmpy, fmutool, scipy reference, Ecos, the fmpy
//! container, fmpy's cross-check tools, the Dask sweep) in a venv with pinned packages that
//! this task creates, valgrind memcheck over a host loop (examples/memcheck.rs), and last a
//! short smoke run of `cargo xtask bench --quick`, after `cargo xtask report --check` (the
//! committed docs/validation/ must be what the code produces).

use crate::{fmu, root, run as sh};
use std::path::{Path, PathBuf};
use std::process::Command;

/// The project's venv (.venv) with the pinned packages of tests/python/requirements.txt,
/// created or updated when the pins change; returns its python.
pub fn venv_python() -> Result<PathBuf, String> {
    let venv = root().join(".venv");
    let py = venv.join("bin/python");
    let req = root().join("tests/python/requirements.txt");
    let stamp = venv.join(".requirements");
    let wanted = std::fs::read_to_string(&req).map_err(|e| format!("{}: {e}", req.display()))?;
    if !py.exists() {
        sh(Command::new("python3").args(["-m", "venv"]).arg(&venv))?;
    }
    if std::fs::read_to_string(&stamp).ok().as_deref() != Some(wanted.as_str()) {
        sh(Command::new(&py)
            .args([
                "-m",
                "pip",
                "install",
                "--quiet",
                "--disable-pip-version-check",
                "-r",
            ])
            .arg(&req))?;
        std::fs::write(&stamp, &wanted).map_err(|e| e.to_string())?;
    }
    Ok(py)
}

pub fn run_python_tests() -> Result<(), String> {
    let py = venv_python()?;
    sh(Command::new(&py)
        .args(["-m", "pytest", "-q", "tests/python"])
        .env("PARACHUTE_FMU", fmu::fmu_path()))
}

/// valgrind memcheck over a host loop (examples/memcheck.rs) on the FMU's binary: any memory
/// error, or any definitely or indirectly lost byte, fails.
fn memcheck() -> Result<(), String> {
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
    sh(Command::new(&cargo).args(["build", "--release", "--example", "memcheck"]))?;
    sh(Command::new("valgrind")
        .args([
            "--error-exitcode=1",
            "--leak-check=full",
            "--errors-for-leak-kinds=definite,indirect",
            "--show-leak-kinds=definite,indirect",
        ])
        .arg(root().join("target/release/examples/memcheck"))
        .arg(crate::fmu::linux_library())
        .arg("20"))
}

pub fn run() -> Result<(), String> {
    let stage = |k: u32, what: &str| eprintln!("[test {k}/7] {what}");
    stage(1, "build and package the FMU");
    let path = fmu::build()?;
    assert!(Path::new(&path).exists());
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
    stage(
        2,
        "cargo tests (physics, FMI layer, importers, fuzzing, Windows DLL under wine)",
    );
    sh(Command::new(&cargo).args(["test", "--workspace"]))?;
    // the cross-check tree that tests/python/test_cross_check.py validates
    stage(3, "cross-check tree");
    crate::cross_check::run(&[])?;
    stage(
        4,
        "Python tests (fmpy, fmutool, Ecos, container, cross-check, Dask)",
    );
    run_python_tests()?;
    stage(5, "valgrind memcheck");
    memcheck()?;
    // the committed docs/validation/ must be what the code produces
    stage(6, "report --check");
    crate::report::run(true)?;
    // the benchmark command must keep working: a short smoke run (no timing is asserted)
    stage(7, "bench --quick (smoke run)");
    crate::bench::run(true)
}
