//! The Python side of the suite and of the report and benchmark plots.

use crate::{root, run as sh};
use std::path::{Path, PathBuf};
use std::process::Command;

/// The project's venv (.venv) with the pinned packages of tests/python/requirements.txt,
/// created or updated when the pins change; returns its python.
pub fn python() -> Result<PathBuf, String> {
    python_in(
        &root().join(".venv"),
        &root().join("tests/python/requirements.txt"),
    )
}

/// The venv `venv` with the packages of `req`, created or updated when `req` changes;
/// returns its python.
pub fn python_in(venv: &Path, req: &Path) -> Result<PathBuf, String> {
    let py = venv.join("bin/python");
    let stamp = venv.join(".requirements");
    let wanted = std::fs::read_to_string(req).map_err(|e| format!("{}: {e}", req.display()))?;
    if !py.exists() {
        sh(Command::new("python3").args(["-m", "venv"]).arg(venv))?;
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
            .arg(req))?;
        std::fs::write(&stamp, &wanted).map_err(|e| e.to_string())?;
    }
    Ok(py)
}
