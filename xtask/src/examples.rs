//! `cargo xtask examples [--quick]`: the user's path to the examples in one command. It
//! builds the FMUs, installs examples/requirements.txt into target/examples/.venv (once,
//! and again when the pins change), and runs examples/airdrop.py, examples/dispersion.py (the
//! dispersion tool on its default study), examples/drogue_main.py and
//! examples/rocketpy_descent.py from there, each writing its tables and PNGs under
//! target/examples/. `--quick` runs them small (what the test suite does,
//! through the same install). rocketpy_descent.py also writes the comparison that
//! docs/rocketpy.md must be.

use crate::{fmu, root, run as sh, venv};
use std::process::Command;

/// Each example with its arguments (the full run, the quick one) and the files it writes.
type Example = (
    &'static str,
    &'static [&'static str],
    &'static [&'static str],
    &'static [&'static str],
);
const EXAMPLES: [Example; 4] = [
    (
        "airdrop",
        &[],
        &["--h", "0.01"],
        &["airdrop.csv", "airdrop.png"],
    ),
    (
        "dispersion",
        &["--fresh"],
        &["--samples", "200", "--workers", "2", "--fresh"],
        &[
            "summary.md",
            "summary.json",
            "footprint.png",
            "exceedance.png",
        ],
    ),
    (
        "drogue_main",
        &[],
        &["--h", "0.01"],
        &["drogue_main.csv", "drogue_main.png"],
    ),
    (
        "rocketpy_descent",
        &[],
        &[],
        &["rocketpy_descent.csv", "rocketpy_descent.png"],
    ),
];

/// The examples' venv (target/examples/.venv, examples/requirements.txt); its python.
pub fn python() -> Result<std::path::PathBuf, String> {
    venv::python_in(
        &crate::target_dir().join("examples/.venv"),
        &root().join("examples/requirements.txt"),
    )
}

pub fn run(quick: bool) -> Result<(), String> {
    fmu::build()?;
    let dir = crate::target_dir().join("examples");
    let py = python()?;
    for (name, full, small, files) in EXAMPLES {
        let out = dir.join(name);
        eprintln!("xtask: examples: {name}.py, writing {}", out.display());
        sh(Command::new(&py)
            .arg(root().join(format!("examples/{name}.py")))
            .args(if quick { small } else { full })
            .arg("--out")
            .arg(&out))?;
        for file in files.iter().map(|f| out.join(f)) {
            if !file.exists() {
                return Err(format!("{name}.py wrote no {}", file.display()));
            }
        }
    }
    rocketpy_doc(&dir.join("rocketpy_descent/rocketpy_descent.md"))
}

/// docs/rocketpy.md must be what rocketpy_descent.py wrote at `written`.
fn rocketpy_doc(written: &std::path::Path) -> Result<(), String> {
    let read = |p: &std::path::Path| {
        std::fs::read_to_string(p).map_err(|e| format!("{}: {e}", p.display()))
    };
    let doc = root().join("docs/rocketpy.md");
    if read(written)? != read(&doc)? {
        return Err(format!(
            "{} is not what examples/rocketpy_descent.py writes now: copy {} there",
            doc.display(),
            written.display()
        ));
    }
    Ok(())
}
