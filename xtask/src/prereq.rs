//! What `cargo xtask test` needs beyond a Rust toolchain, checked in a few seconds before
//! anything is built, and installed when this process may (root, or sudo without a
//! password, on Debian or Ubuntu) after it has said what it installs and why; otherwise, or
//! with PARACHUTE_NO_INSTALL=1, it stops at once with the exact commands.
//! `cargo xtask prereqs` prints the same list and installs nothing.
//!
//! - Debian packages: libclang-dev (bindgen, for the `fmi` importer the tests use),
//!   valgrind (memcheck), gcc-mingw-w64-x86-64 and wine64 (the win64 binary and its test;
//!   installed without recommends), python3-venv where `python3 -m venv` cannot work;
//! - rustup: the x86_64-pc-windows-gnu target; a nightly toolchain with miri and rust-src
//!   (the C-ABI tests under Miri and AddressSanitizer).

use std::process::Command;

/// One missing thing, what the suite needs it for, and the command that installs it.
struct Missing {
    what: String,
    why: String,
    install: Vec<String>,
}

/// What the suite needs Debian package `p` for.
fn why(p: &str) -> &'static str {
    match p {
        "libclang-dev" => "bindgen, for the `fmi` crate's importers the tests load the FMUs with",
        "valgrind" => "memcheck over both FMUs' binaries",
        "gcc-mingw-w64-x86-64" => "the linker of the win64 binary",
        "wine64" => "runs the win64 binary in its test",
        _ => "the Python suite's pinned .venv (fmpy, fmi-sim, the co-simulation engines)",
    }
}

fn ok(cmd: &mut Command) -> bool {
    cmd.output().is_ok_and(|o| o.status.success())
}

fn stdout(cmd: &mut Command) -> String {
    cmd.output()
        .map(|o| String::from_utf8_lossy(&o.stdout).into_owned())
        .unwrap_or_default()
}

/// The Debian packages not installed, as (package, without recommends).
fn missing_packages() -> Vec<(&'static str, bool)> {
    let mut want = vec![
        ("libclang-dev", false),
        ("valgrind", false),
        ("gcc-mingw-w64-x86-64", true),
        ("wine64", true),
    ];
    if !ok(Command::new("python3").args(["-c", "import venv, ensurepip"])) {
        want.push(("python3-venv", false));
    }
    want.into_iter()
        .filter(|(p, _)| !ok(Command::new("dpkg").args(["-s", p])))
        .collect()
}

fn missing() -> Vec<Missing> {
    let mut out = Vec::new();
    let packages = missing_packages();
    let sudo = if is_root() { "" } else { "sudo " };
    for lean in [false, true] {
        let names: Vec<&str> = packages
            .iter()
            .filter(|p| p.1 == lean)
            .map(|p| p.0)
            .collect();
        if !names.is_empty() {
            let flags = if lean { " --no-install-recommends" } else { "" };
            let why: Vec<String> = names.iter().map(|n| format!("{n}: {}", why(n))).collect();
            out.push(Missing {
                what: names.join(", "),
                why: why.join("; "),
                install: vec![
                    format!("{sudo}apt-get update -qq"),
                    format!(
                        "{sudo}env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq{flags} {}",
                        names.join(" ")
                    ),
                ],
            });
        }
    }
    let targets = stdout(Command::new("rustup").args(["target", "list", "--installed"]));
    if !targets.lines().any(|l| l == crate::fmu::WINDOWS_TARGET) {
        out.push(Missing {
            what: format!("the Rust target {}", crate::fmu::WINDOWS_TARGET),
            why: "the win64 binary of both FMUs".into(),
            install: vec![format!("rustup target add {}", crate::fmu::WINDOWS_TARGET)],
        });
    }
    let nightly = stdout(Command::new("rustup").args([
        "component",
        "list",
        "--installed",
        "--toolchain",
        "nightly",
    ]));
    if !(nightly.contains("miri") && nightly.contains("rust-src")) {
        out.push(Missing {
            what: "a nightly toolchain with miri and rust-src".into(),
            why: "the C-ABI tests under Miri and AddressSanitizer".into(),
            install: vec![
                "rustup toolchain install nightly --profile minimal --component miri,rust-src"
                    .into(),
            ],
        });
    }
    out
}

fn is_root() -> bool {
    stdout(Command::new("id").arg("-u")).trim() == "0"
}

/// Whether this process may install system packages here.
fn may_install() -> bool {
    std::path::Path::new("/etc/debian_version").exists()
        && (is_root() || ok(Command::new("sudo").args(["-n", "true"])))
}

/// The missing prerequisites, why the suite needs each, and the commands that install them.
fn describe(missing: &[Missing]) -> String {
    let mut text = String::new();
    for m in missing {
        text += &format!("  - {} ({})\n", m.what, m.why);
    }
    text += "with:\n";
    for c in missing.iter().flat_map(|m| &m.install) {
        text += &format!("  {c}\n");
    }
    text
}

/// `cargo xtask prereqs`: what `cargo xtask test` would install here, and how; installs
/// nothing.
pub fn list() -> Result<(), String> {
    let missing = missing();
    if missing.is_empty() {
        println!("all prerequisites of cargo xtask test are present");
    } else {
        print!("cargo xtask test needs:\n{}", describe(&missing));
    }
    Ok(())
}

/// Checks every prerequisite; installs what is missing if it may (saying first what and
/// why), else fails with the commands that would.
pub fn ensure() -> Result<(), String> {
    let missing = missing();
    if missing.is_empty() {
        eprintln!("xtask: prerequisites: all present");
        return Ok(());
    }
    let apt = missing.iter().any(|m| m.install[0].contains("apt-get"));
    let refused = std::env::var_os("PARACHUTE_NO_INSTALL").is_some();
    if refused || (apt && !may_install()) {
        return Err(format!(
            "missing prerequisites; install them and run again:\n{}",
            describe(&missing)
        ));
    }
    eprintln!(
        "xtask: installing what the suite needs (PARACHUTE_NO_INSTALL=1, or `cargo xtask \
         prereqs`, gives this list without installing):\n{}",
        describe(&missing)
    );
    for m in &missing {
        eprintln!("xtask: installing {}", m.what);
        for c in &m.install {
            crate::run(Command::new("sh").args(["-c", c]))?;
        }
    }
    Ok(())
}
