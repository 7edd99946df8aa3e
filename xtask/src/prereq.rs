//! What `cargo xtask test` needs beyond a Rust toolchain, checked in a few seconds before
//! anything is built, and installed when this process may (root, or sudo without a
//! password, on Debian or Ubuntu); otherwise it stops at once with the exact commands.
//!
//! - Debian packages: libclang-dev (bindgen, for the `fmi` importer the tests use),
//!   valgrind (memcheck), gcc-mingw-w64-x86-64 and wine64 (the win64 binary and its test;
//!   installed without recommends), python3-venv where `python3 -m venv` cannot work;
//! - rustup: the x86_64-pc-windows-gnu target; a nightly toolchain with miri and rust-src
//!   (the C-ABI tests under Miri and AddressSanitizer).

use std::process::Command;

/// One missing thing and the command that installs it.
struct Missing {
    what: String,
    install: Vec<String>,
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
            out.push(Missing {
                what: names.join(", "),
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

/// Checks every prerequisite; installs what is missing if it may, else fails with the
/// commands that would.
pub fn ensure() -> Result<(), String> {
    let missing = missing();
    if missing.is_empty() {
        eprintln!("xtask: prerequisites: all present");
        return Ok(());
    }
    let commands: Vec<&String> = missing.iter().flat_map(|m| &m.install).collect();
    let what: Vec<&str> = missing.iter().map(|m| m.what.as_str()).collect();
    let apt = missing.iter().any(|m| m.install[0].contains("apt-get"));
    if apt && !may_install() {
        return Err(format!(
            "missing: {}. Install them with:\n  {}",
            what.join("; "),
            commands
                .iter()
                .map(|c| c.as_str())
                .collect::<Vec<_>>()
                .join("\n  ")
        ));
    }
    for m in &missing {
        eprintln!("xtask: installing {}", m.what);
        for c in &m.install {
            crate::run(Command::new("sh").args(["-c", c]))?;
        }
    }
    Ok(())
}
