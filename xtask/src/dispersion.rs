//! `cargo xtask dispersion [STUDY] [options]`: the dispersion tool (python/parachute_dispersion)
//! in one command. It builds the FMUs, sets up the examples' venv (examples/requirements.txt,
//! once) and runs `python -m parachute_dispersion` there with the arguments given (the
//! default study: examples/studies/descent.toml; results under `target/dispersion/<study>/`).

use crate::{examples, fmu, root, run as sh};
use std::process::Command;

pub fn run(args: &[String]) -> Result<(), String> {
    fmu::build()?;
    let py = examples::python()?;
    sh(Command::new(py)
        .args(["-m", "parachute_dispersion"])
        .args(args)
        .env("PYTHONPATH", root().join("python")))
}
