//! `cargo xtask cross-check [--out DIR]`: the FMU as an exporting tool publishes it in the FMI
//! cross-check repository layout (fmi-cross-check, the format tool vendors exchange):
//!
//! ```text
//! DIR/fmus/2.0/{cs,me}/{linux64,win64}/parachute/<version>/<model>/
//!     <model>.fmu  <model>_ref.csv  <model>_ref.opt  ReadMe.md
//! ```
//!
//! for both models, Parachute and ParachuteForce.
//!
//! DIR defaults to target/cross-check. The reference result is the packaged FMU's own
//! Co-Simulation run through the `fmi` crate's importer (its outputs do not depend on the step,
//! and tests/reference.rs and the Python tests hold them to independent references). Both
//! interfaces and both platforms are in the one FMU, so every directory gets the same files.
//! tests/python/test_cross_check.py runs fmpy's validator and cross-check simulation on it.

use crate::fmu::{self, Product};
use crate::root;
use fmi::fmi2::import::Fmi2Import;
use fmi::fmi2::instance::{CoSimulation, Common};
use parachute::fmi::vars::{Causality, VarInfo, VarType};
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
/// The most outputs a reference lists (see [`reference`]).
const MAX_SIGNALS: usize = 17;
/// fmpy's cross-check simulation uses RelTol for the ME solver; CS ignores it.
const REL_TOL: f64 = 1e-6;

/// Every output of the FMU, with its value reference and type.
fn outputs(variables: &'static [VarInfo]) -> Vec<(&'static str, u32, VarType)> {
    variables
        .iter()
        .filter(|v| v.causality == Causality::Output)
        .map(|v| (v.name, v.vr, v.ty))
        .collect()
}

/// The reference CSV, the packaged FMU run in Co-Simulation at STEP, and the outputs it
/// lists: those that change over the run. One that is constant in the default case (the
/// reefed stages' peaks and the stage without reefing, a flag) tells a cross-check nothing,
/// and fmpy's cross-check report draws one row per signal and cannot draw more than 17 (at
/// its spacing plotly refuses 18 rows): the first 17 that change, in the XML's order.
fn reference(
    fmu_path: &Path,
    variables: &'static [VarInfo],
) -> Result<(String, Vec<&'static str>), String> {
    let e = |what: &'static str| move |err: fmi::fmi2::Fmi2Error| format!("{what}: {err:?}");
    let import: Fmi2Import = fmi::import::from_path(fmu_path)
        .map_err(|err| format!("import {}: {err}", fmu_path.display()))?;
    let mut inst = import
        .instantiate_cs("cross-check", false, false)
        .map_err(|err| format!("instantiate: {err:?}"))?;
    Common::setup_experiment(&mut inst, None, START, Some(STOP)).map_err(e("setup"))?;
    Common::enter_initialization_mode(&mut inst).map_err(e("enter init"))?;
    Common::exit_initialization_mode(&mut inst).map_err(e("exit init"))?;
    let outs = outputs(variables);
    // the time column, then one column per output, as written
    let mut columns: Vec<Vec<String>> = vec![Vec::new(); outs.len() + 1];
    let n = ((STOP - START) / STEP).round() as usize;
    for k in 0..=n {
        let t = START + k as f64 * STEP;
        if k > 0 {
            CoSimulation::do_step(&inst, START + (k - 1) as f64 * STEP, STEP, true)
                .map_err(e("do_step"))?;
        }
        columns[0].push(t.to_string());
        for (col, &(_, r, ty)) in columns[1..].iter_mut().zip(&outs) {
            col.push(match ty {
                VarType::Boolean => {
                    let mut b = [0];
                    Common::get_boolean(&mut inst, &[r], &mut b).map_err(e("get"))?;
                    b[0].to_string()
                }
                VarType::Integer => {
                    let mut i = [0];
                    Common::get_integer(&mut inst, &[r], &mut i).map_err(e("get"))?;
                    i[0].to_string()
                }
                _ => {
                    let mut v = [0.0];
                    Common::get_real(&mut inst, &[r], &mut v).map_err(e("get"))?;
                    // shortest repr that reads back to the same double
                    format!("{:?}", v[0])
                }
            });
        }
    }
    let varies = |c: &Vec<String>| c.iter().any(|v| *v != c[0]);
    let mut kept = vec![0];
    kept.extend(
        (1..columns.len())
            .filter(|&k| varies(&columns[k]))
            .take(MAX_SIGNALS),
    );
    let mut csv = String::from("\"time\"");
    for &k in &kept[1..] {
        write!(csv, ",\"{}\"", outs[k - 1].0).unwrap();
    }
    for (row, t) in columns[0].iter().enumerate() {
        csv.push('\n');
        csv.push_str(t);
        for &k in &kept[1..] {
            write!(csv, ",{}", columns[k][row]).unwrap();
        }
    }
    csv.push('\n');
    Ok((csv, kept[1..].iter().map(|&k| outs[k - 1].0).collect()))
}

fn readme(m: &Product, fmi_type: &str, platform: &str, listed: &[&str]) -> String {
    let id = m.id;
    let mut about = m.readme.split("\n---\n").map(str::trim_end);
    let (Some(model), Some(experiment), Some(me)) = (about.next(), about.next(), about.next())
    else {
        panic!("{id}.readme.md: three paragraphs separated by lines of ---");
    };
    let outs: Vec<String> = listed.iter().map(|n| format!("`{n}`")).collect();
    format!(
        "# {id} ({TOOL} {VERSION}), FMI 2.0 {kind}, {platform}\n\n{}\n\n\
         - Experiment: {}, from t = {START} s to {STOP} s.\n\
         - Reference ({id}_ref.csv): the FMU's own Co-Simulation outputs every {STEP} s. They\n\
           do not depend on the communication step (exact events, closed forms where they\n\
           exist); the FMU's tests hold them to independent references.\n\
         - Outputs: {}, the first 17 that change in this experiment (fmpy's report draws no more; the others are constant).\n\
           Booleans and Integers are written as integers.\n\
         - {}\n\
         - The FMU holds both binaries (linux64 and win64) and both interfaces; the FMU, the\n\
           reference and the options are the same in all four directories.\n\n\
         Written by `cargo xtask cross-check`.\n",
        model,
        experiment,
        outs.join(", "),
        if fmi_type == "me" {
            me
        } else {
            "Co-Simulation: any communication step gives the same values at the communication points (the FMU integrates with exact events)."
        },
        kind = if fmi_type == "cs" {
            "Co-Simulation"
        } else {
            "Model Exchange"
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
    eprintln!("[cross-check 1/3] building the FMUs");
    fmu::build()?;
    for m in fmu::PRODUCTS {
        publish(m, &out)?;
    }
    println!("wrote {}", out.join("fmus").display());
    Ok(())
}

/// The input file the rules ask of a model with inputs (`<model>_in.csv`): every input held
/// at its start value from START to STOP, which is what the reference was computed with.
fn inputs_csv(variables: &'static [VarInfo]) -> Option<String> {
    let ins: Vec<&VarInfo> = variables
        .iter()
        .filter(|v| v.causality == Causality::Input)
        .collect();
    if ins.is_empty() {
        return None;
    }
    let mut csv = String::from("\"time\"");
    for v in &ins {
        write!(csv, ",\"{}\"", v.name).unwrap();
    }
    for t in [START, STOP] {
        write!(csv, "\n{t}").unwrap();
        for v in &ins {
            let value = match v.start {
                "true" => "1",
                "false" => "0",
                s => s,
            };
            write!(csv, ",{value}").unwrap();
        }
    }
    csv.push('\n');
    Some(csv)
}

/// One model's four directories.
fn publish(m: &Product, out: &Path) -> Result<(), String> {
    let id = m.id;
    let fmu_path = m.path();
    eprintln!("[cross-check 2/3] {id}: reference result ({STOP} s, step {STEP} s)");
    let (csv, listed) = reference(&fmu_path, m.description.variables)?;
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
            .join(id);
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
        std::fs::copy(&fmu_path, dir.join(format!("{id}.fmu"))).map_err(|e| e.to_string())?;
        write(format!("{id}_ref.csv"), csv.as_bytes())?;
        write(format!("{id}_ref.opt"), opt.as_bytes())?;
        if let Some(inputs) = inputs_csv(m.description.variables) {
            write(format!("{id}_in.csv"), inputs.as_bytes())?;
        }
        write(
            "ReadMe.md".into(),
            readme(m, fmi_type, platform, &listed).as_bytes(),
        )?;
    }
    Ok(())
}
