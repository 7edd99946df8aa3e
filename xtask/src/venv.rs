//! The Python side of the suite and of the report and benchmark plots.

use crate::{root, run as sh};
use std::path::PathBuf;
use std::process::Command;

/// The project's venv (.venv) with the pinned packages of tests/python/requirements.txt,
/// created or updated when the pins change; returns its python.
pub fn python() -> Result<PathBuf, String> {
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
