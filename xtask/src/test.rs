//! `cargo xtask test`: the whole suite. Builds the FMU, runs every cargo test (physics,
//! FMI layer, importer tests on the packaged FMU, the Windows DLL under wine), writes the
//! cross-check tree, then the Python tests (fmpy, fmutool, scipy reference, Ecos, the fmpy
//! container, fmpy's cross-check tools, the Dask sweep) in a venv with pinned packages that
//! this task creates, valgrind memcheck over a host loop (examples/memcheck.rs), and last a
//! short smoke run of `cargo xtask bench --quick`, after `cargo xtask report --check` (the
//! committed docs/validation/ must be what the code produces).

use crate::{fmu, root, run as sh};
use std::path::Path;
use std::process::Command;

/// The release of fmi-sim (rust-fmi's simulator) the FMI 3.0 FMUs are checked with.
const FMI_SIM_VERSION: &str = "0.7.0";

/// fmi-sim, installed from the crates registry into target/tools unless it is there.
pub fn fmi_sim() -> Result<std::path::PathBuf, String> {
    let root = crate::target_dir().join("tools");
    let exe = root.join("bin/fmi-sim");
    let version = Command::new(&exe).arg("--version").output();
    if version.is_ok_and(|o| String::from_utf8_lossy(&o.stdout).contains(FMI_SIM_VERSION)) {
        return Ok(exe);
    }
    eprintln!(
        "xtask: installing fmi-sim {FMI_SIM_VERSION} into {}",
        root.display()
    );
    sh(Command::new(crate::cargo())
        .args([
            "install",
            "--locked",
            "--force",
            "fmi-sim",
            "--version",
            FMI_SIM_VERSION,
        ])
        .arg("--root")
        .arg(&root))?;
    Ok(exe)
}

pub fn run_python_tests() -> Result<(), String> {
    let py = crate::venv::python()?;
    let fmi_sim = fmi_sim()?;
    let mut pytest = Command::new(&py);
    pytest.args(["-m", "pytest", "-q", "tests/python"]);
    for p in fmu::PRODUCTS {
        pytest.env(p.env_var(), p.path());
        pytest.env(p.env_var() + "3", p.fmi3_path());
    }
    sh(pytest.env("PARACHUTE_FMI_SIM", fmi_sim))
}

/// valgrind memcheck over a host loop (examples/memcheck.rs) on the FMUs' binaries: any
/// memory error, or any definitely or indirectly lost byte, fails.
fn memcheck() -> Result<(), String> {
    sh(Command::new(crate::cargo()).args(["build", "--release", "--example", "memcheck"]))?;
    sh(Command::new("valgrind")
        .args([
            "--error-exitcode=1",
            "--leak-check=full",
            "--errors-for-leak-kinds=definite,indirect",
            "--show-leak-kinds=definite,indirect",
        ])
        .arg(root().join("target/release/examples/memcheck"))
        .arg(crate::fmu::linux_library())
        .arg("20")
        .arg(crate::fmu::product("ParachuteForce").linux_library())
        .arg(crate::fmu::product("ParachuteDescent").linux_library()))
}

/// Cargo of the nightly toolchain (through rustup: the CARGO this task runs under is the
/// stable toolchain's binary, which knows no `+nightly`).
fn nightly_cargo() -> Command {
    let mut c = Command::new("rustup");
    c.args(["run", "nightly", "cargo"]);
    c
}

/// The in-process C-ABI tests (tests/integration/c_abi.rs: a logger that calls back into
/// the FMU, FMU-state handles, crafted states) under Miri, with real variadic loggers.
/// Strict provenance: FMU-state handles are numbers, never addresses. Deterministic floats:
/// Miri otherwise perturbs exp and ln by a few ulps per call, and the bit-for-bit
/// continuation test compares two computations of the same descent.
/// Both aliasing models: Stacked Borrows (Miri's default), then Tree Borrows.
fn miri() -> Result<(), String> {
    for model in ["", " -Zmiri-tree-borrows"] {
        let flags = format!("-Zmiri-strict-provenance -Zmiri-deterministic-floats{model}");
        sh(nightly_cargo()
            .args(["miri", "test", "--test", "integration", "c_abi::"])
            .env("MIRIFLAGS", flags))?;
    }
    Ok(())
}

/// The same tests, and the fuzzers of the C ABI and of serialized states (both models', FMI
/// 2.0 and 3.0), on an AddressSanitizer build (nightly; its own target directory).
fn asan() -> Result<(), String> {
    let target = ["--target", "x86_64-unknown-linux-gnu"];
    sh(nightly_cargo()
        .arg("test")
        .args(target)
        .args([
            "--test",
            "integration",
            "--",
            "c_abi::",
            "state_fuzz::",
            "fuzz_api::",
            "crafted_parachute_force_states",
        ])
        .env("RUSTFLAGS", "-Zsanitizer=address")
        .env("CARGO_TARGET_DIR", root().join("target/asan"))
        .env("PARACHUTE_FUZZ_SEQUENCES", "10000"))
}

/// The main job on a bare toolchain: the xtask that runs the demo depends on no bindgen
/// (so no libclang), and `cargo xtask demo` succeeds in a fresh target directory with MinGW
/// hidden from PATH and LIBCLANG_PATH unset, packaging linux64 only.
fn bare_demo() -> Result<(), String> {
    let tree = Command::new(crate::cargo())
        .args([
            "tree",
            "--package",
            "xtask",
            "--edges",
            "normal,build",
            "--prefix",
            "none",
        ])
        .current_dir(root())
        .output()
        .map_err(|e| e.to_string())?;
    let tree = String::from_utf8_lossy(&tree.stdout);
    if let Some(dep) = ["bindgen", "fmi-sys", "clang-sys"]
        .iter()
        .find(|d| tree.contains(*d))
    {
        return Err(format!(
            "the demo's xtask depends on {dep}, which needs libclang"
        ));
    }
    // PATH without the Windows cross toolchain: every other program of PATH's directories
    let bare = crate::target_dir().join("bare");
    let bin = bare.join("bin");
    let _ = std::fs::remove_dir_all(&bin);
    std::fs::create_dir_all(&bin).map_err(|e| e.to_string())?;
    let path = std::env::var("PATH").unwrap_or_default();
    for dir in std::env::split_paths(&path) {
        for entry in std::fs::read_dir(&dir).into_iter().flatten().flatten() {
            let name = entry.file_name();
            let link = bin.join(&name);
            if !name.to_string_lossy().contains("mingw32") && !link.exists() {
                let _ = std::os::unix::fs::symlink(entry.path(), link);
            }
        }
    }
    let out = Command::new(crate::cargo())
        .args(["xtask", "demo"])
        .current_dir(root())
        .env("PATH", &bin)
        .env("CARGO_TARGET_DIR", bare.join("target"))
        .env_remove("LIBCLANG_PATH")
        .env_remove("PARACHUTE_REQUIRE_WIN64")
        .output()
        .map_err(|e| e.to_string())?;
    let (stdout, stderr) = (
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&out.stderr),
    );
    let rows = stdout.lines().filter(|l| l.contains(" | ")).count();
    if !out.status.success() || rows != 17 || !stderr.contains("packaging linux64 only") {
        return Err(format!(
            "the bare-toolchain demo failed ({}):\n{stdout}\n{stderr}",
            out.status
        ));
    }
    Ok(())
}

pub fn run() -> Result<(), String> {
    let stages = 11;
    let started = std::time::Instant::now();
    // each stage's heading says how long the run has taken so far
    let stage = |k: u32, what: &str| {
        let m = started.elapsed().as_secs_f64() / 60.0;
        eprintln!("[test {k}/{stages}] {what} (at {m:.1} min)")
    };
    stage(
        1,
        "build and package the FMU (linux64 and win64), then again: the same bytes",
    );
    let path = fmu::build()?;
    assert!(Path::new(&path).exists());
    fmu::check_reproducible()?;
    stage(
        2,
        "cargo tests (physics, FMI layer, generator, importers, fuzzing, Windows DLL under wine)",
    );
    sh(Command::new(crate::cargo())
        .args(["test", "--workspace"])
        .env("PARACHUTE_REQUIRE_FMU", "1"))?;
    // the generator's own tests (its feature is a build script's, which the workspace's
    // test build does not enable): the assembler and the blocks on a two-canopy stub
    sh(Command::new(crate::cargo()).args([
        "test",
        "-p",
        "fmi-layer",
        "--features",
        "generate",
        "--lib",
    ]))?;
    stage(3, "the C-ABI tests under Miri");
    miri()?;
    stage(4, "the C-ABI tests and fuzzers under AddressSanitizer");
    asan()?;
    // the cross-check tree that tests/python/test_cross_check.py validates
    stage(5, "cross-check tree");
    crate::cross_check::run(&[])?;
    stage(
        6,
        "Python tests (fmpy, fmutool, Ecos, container, cross-check, Dask; FMI 3.0: fmpy, fmi-sim), then the examples from their own install",
    );
    run_python_tests()?;
    crate::examples::run(true)?;
    stage(7, "valgrind memcheck");
    memcheck()?;
    // the committed docs/validation/ must be what the code produces
    stage(8, "report --check");
    crate::report::run(true)?;
    // the benchmark command must keep working: a short smoke run (no timing is asserted)
    stage(9, "bench --quick (smoke run)");
    crate::bench::run(true)?;
    stage(10, "the demo on a bare toolchain (no libclang, no MinGW)");
    bare_demo()?;
    stage(
        11,
        "mutants of the last change to the sources (cargo-mutants)",
    );
    crate::mutants::ci()?;
    let m = started.elapsed().as_secs_f64() / 60.0;
    eprintln!("[test] all {stages} stages passed in {m:.1} min");
    Ok(())
}
