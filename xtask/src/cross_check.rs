//! `cargo xtask cross-check [--out DIR]`: the FMU as an exporting tool publishes it in the FMI
//! cross-check repository layout (fmi-cross-check, the format tool vendors exchange):
//!
//! ```text
//! DIR/fmus/2.0/{cs,me}/{linux64,win64}/parachute/<version>/Parachute/
//!     Parachute.fmu  Parachute_ref.csv  Parachute_ref.opt  ReadMe.md
//! ```
//!
//! DIR defaults to target/cross-check. The reference result is the packaged FMU's own
//! Co-Simulation run through the `fmi` crate's importer (its outputs do not depend on the step,
//! and tests/reference.rs and the Python tests hold them to independent references). Both
//! interfaces and both platforms are in the one FMU, so every directory gets the same files.
//! tests/python/test_cross_check.py runs fmpy's validator and cross-check simulation on it.

use crate::{fmu, root};
use fmi::fmi2::import::Fmi2Import;
use fmi::fmi2::instance::{CoSimulation, Common};
use parachute::fmi::vars::{Causality, VarType};
use parachute::model_description::{MODEL_IDENTIFIER, VARIABLES};
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

/// The exporting tool's name and version in the repository's paths.
pub const TOOL: &str = "parachute";
pub const VERSION: &str = env!("CARGO_PKG_VERSION");

/// The experiment: the FMU's default case (Table 2, row 1: Ribbon, 100 kg, 100 m/s) to past
/// the steady instant (about 5.5 s), with 501 samples (the rules ask for at most 1000 rows).
const START: f64 = 0.0;
const STOP: f64 = 10.0;
const STEP: f64 = 0.02;
/// fmpy's cross-check simulation uses RelTol for the ME solver; CS ignores it.
const REL_TOL: f64 = 1e-6;

/// The outputs the reference lists (every output of the FMU), with whether each is Boolean.
fn outputs() -> Vec<(&'static str, u32, bool)> {
    VARIABLES
        .iter()
        .filter(|v| v.causality == Causality::Output)
        .map(|v| (v.name, v.vr, v.ty == VarType::Boolean))
        .collect()
}

/// The reference CSV: the packaged FMU run in Co-Simulation at STEP.
fn reference(fmu_path: &Path) -> Result<String, String> {
    let e = |what: &'static str| move |err: fmi::fmi2::Fmi2Error| format!("{what}: {err:?}");
    let import: Fmi2Import = fmi::import::from_path(fmu_path)
        .map_err(|err| format!("import {}: {err}", fmu_path.display()))?;
    let mut inst = import
        .instantiate_cs("cross-check", false, false)
        .map_err(|err| format!("instantiate: {err:?}"))?;
    Common::setup_experiment(&mut inst, None, START, Some(STOP)).map_err(e("setup"))?;
    Common::enter_initialization_mode(&mut inst).map_err(e("enter init"))?;
    Common::exit_initialization_mode(&mut inst).map_err(e("exit init"))?;
    let outs = outputs();
    let mut csv = String::from("\"time\"");
    for (name, _, _) in &outs {
        write!(csv, ",\"{name}\"").unwrap();
    }
    csv.push('\n');
    let n = ((STOP - START) / STEP).round() as usize;
    for k in 0..=n {
        let t = START + k as f64 * STEP;
        if k > 0 {
            CoSimulation::do_step(&inst, START + (k - 1) as f64 * STEP, STEP, true)
                .map_err(e("do_step"))?;
        }
        write!(csv, "{t}").unwrap();
        for &(_, r, boolean) in &outs {
            if boolean {
                let mut b = [0];
                Common::get_boolean(&mut inst, &[r], &mut b).map_err(e("get"))?;
                write!(csv, ",{}", b[0]).unwrap();
            } else {
                let mut v = [0.0];
                Common::get_real(&mut inst, &[r], &mut v).map_err(e("get"))?;
                // shortest repr that reads back to the same double
                write!(csv, ",{:?}", v[0]).unwrap();
            }
        }
        csv.push('\n');
    }
    Ok(csv)
}

fn readme(fmi_type: &str, platform: &str) -> String {
    let outs: Vec<String> = outputs().iter().map(|(n, _, _)| format!("`{n}`")).collect();
    format!(
        "# {MODEL_IDENTIFIER} ({TOOL} {VERSION}), FMI 2.0 {kind}, {platform}\n\n\
         Parachute inflation and descent after Mohaghegh and Jahannama, *Decisive Roll of Filling\n\
         Time on Classification of Parachute Types*: filling time t_f = n*D0/V0, drag area\n\
         (CDA)(t) = (CDA)0*(t/t_f)^beta while the canopy fills, m*dV/dt = m*g - 0.5*rho*(CDA)(t)*V^2.\n\n\
         - Experiment: the FMU's start values (canopy 3, Ribbon; m = 100 kg; V0 = 100 m/s;\n\
           V_s = 10 m/s), from t = {START} s to {STOP} s; no inputs.\n\
         - Reference ({MODEL_IDENTIFIER}_ref.csv): the FMU's own Co-Simulation outputs every\n\
           {STEP} s. They do not depend on the communication step: the filling phase is\n\
           integrated at relative tolerance 1e-12 and ends exactly at t_f, the descent after it is\n\
           the closed form. The FMU's tests hold them to an independent RK4 reference (1e-10) and\n\
           to scipy's DOP853 (1e-9).\n\
         - Outputs: {}. `steady` is a Boolean, written 0/1.\n\
         - {me}\n\
         - The FMU holds both binaries (linux64 and win64) and both interfaces; the FMU, the\n\
           reference and the options are the same in all four directories.\n\n\
         Written by `cargo xtask cross-check`.\n",
        outs.join(", "),
        kind = if fmi_type == "cs" {
            "Co-Simulation"
        } else {
            "Model Exchange"
        },
        me = if fmi_type == "me" {
            "Model Exchange: states V and x, a time event at t_f and state events at the \
             opening-shock peak and the steady instant; solved by the importer (RelTol in \
             the .opt file), so expect the solver's error, not the reference's."
        } else {
            "Co-Simulation: any communication step gives the same values at the communication \
             points (the FMU integrates with exact events)."
        },
    )
}

pub fn run(args: &[String]) -> Result<(), String> {
    let out = match args.iter().position(|a| a == "--out") {
        Some(i) => PathBuf::from(
            args.get(i + 1)
                .ok_or("--out needs a directory")?
                .to_string(),
        ),
        None => root().join("target/cross-check"),
    };
    eprintln!("[cross-check 1/3] building the FMU");
    let fmu_path = fmu::build()?;
    eprintln!("[cross-check 2/3] reference result ({STOP} s, step {STEP} s)");
    let csv = reference(&fmu_path)?;
    let opt = format!("StepSize,{STEP}\nStartTime,{START}\nStopTime,{STOP}\nRelTol,{REL_TOL}\n");
    let dirs: Vec<(&str, &str)> = ["cs", "me"]
        .into_iter()
        .flat_map(|t| ["linux64", "win64"].map(|p| (t, p)))
        .collect();
    for (i, (fmi_type, platform)) in dirs.iter().enumerate() {
        let dir = out
            .join("fmus/2.0")
            .join(fmi_type)
            .join(platform)
            .join(TOOL)
            .join(VERSION)
            .join(MODEL_IDENTIFIER);
        eprintln!(
            "[cross-check 3/3] ({}/{}) {}",
            i + 1,
            dirs.len(),
            dir.display()
        );
        std::fs::create_dir_all(&dir).map_err(|e| format!("{}: {e}", dir.display()))?;
        let write = |name: String, data: &[u8]| {
            let p = dir.join(name);
            std::fs::write(&p, data).map_err(|e| format!("{}: {e}", p.display()))
        };
        std::fs::copy(&fmu_path, dir.join(format!("{MODEL_IDENTIFIER}.fmu")))
            .map_err(|e| e.to_string())?;
        write(format!("{MODEL_IDENTIFIER}_ref.csv"), csv.as_bytes())?;
        write(format!("{MODEL_IDENTIFIER}_ref.opt"), opt.as_bytes())?;
        write("ReadMe.md".into(), readme(fmi_type, platform).as_bytes())?;
    }
    println!("wrote {}", out.join("fmus").display());
    Ok(())
}
