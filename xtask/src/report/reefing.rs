//! The report's section on reefed stages: reefed designs through the packaged FMU against the
//! independent staged reference at two communication steps, and what published
//! reefed-inflation data there is to compare with.

use super::{e, Report};
use fmi::fmi2::import::Fmi2Import;
use fmi::fmi2::instance::{CoSimulation, Common};
use parachute::parachute_description::vr;
use parachute::physics::reefing::{Overshoot, ReefInput, Reefing};
use parachute::physics::{Inputs, Parachute};
use parachute_validation::reference::staged::{ReefStage, StagedReference};
use parachute_validation::reference::Params;
use std::fmt::Write as _;

/// Seconds simulated: every stage has filled and peaked by then.
const T_END: f64 = 30.0;

/// A ringsail main of 1000 kg sized for 7 m/s, opened at 45 m/s, reefed to 6 % of its drag
/// area until `cut_1` and to 20 % until 8 s after line stretch.
fn design(cut_1: f64) -> Inputs {
    let stage = |ratio, time| ReefInput {
        ratio,
        time,
        n: None,
        beta: None,
        over: Overshoot::NONE,
    };
    Inputs {
        canopy: 5,
        m: 1000.0,
        V0: 45.0,
        V_s: 7.0,
        reefing: Reefing {
            stages: 2,
            reef: [stage(0.06, cut_1), stage(0.2, 8.0), stage(0.6, 9.0)],
            full: Overshoot::NONE,
        },
        ..Inputs::default()
    }
}

/// Each stage's (F_max_k, t_O_k) from the FMU in Co-Simulation at step `h`.
fn through_fmu(import: &Fmi2Import, d: &Inputs, h: f64) -> Result<[(f64, f64); 3], String> {
    let mut inst = import
        .instantiate_cs("reefing", false, false)
        .map_err(|err| format!("instantiate: {err:?}"))?;
    let r = &d.reefing;
    Common::set_integer(
        &mut inst,
        &[vr::canopy, vr::reef_stages],
        &[d.canopy, r.stages],
    )
    .map_err(e("set canopy, reef_stages"))?;
    let reals = [
        (vr::m, d.m),
        (vr::V0, d.V0),
        (vr::V_s, d.V_s),
        (vr::reef_ratio_1, r.reef[0].ratio),
        (vr::reef_time_1, r.reef[0].time),
        (vr::reef_ratio_2, r.reef[1].ratio),
        (vr::reef_time_2, r.reef[1].time),
    ];
    for (k, v) in reals {
        Common::set_real(&mut inst, &[k], &[v]).map_err(e("set a parameter"))?;
    }
    Common::setup_experiment(&mut inst, None, 0.0, None).map_err(e("setup"))?;
    Common::enter_initialization_mode(&mut inst).map_err(e("enter init"))?;
    Common::exit_initialization_mode(&mut inst).map_err(e("exit init"))?;
    let n = (T_END / h).round() as u64;
    for k in 0..n {
        CoSimulation::do_step(&inst, k as f64 * h, h, true).map_err(e("do_step"))?;
    }
    let names = [
        vr::F_max_1,
        vr::F_max_2,
        vr::F_max_3,
        vr::t_O_1,
        vr::t_O_2,
        vr::t_O_3,
    ];
    let mut v = [0.0; 6];
    Common::get_real(&mut inst, &names, &mut v).map_err(e("get"))?;
    Ok([(v[0], v[3]), (v[1], v[4]), (v[2], v[5])])
}

/// The same from the staged reference (its own law and searches).
fn by_reference(d: &Inputs) -> Result<[(f64, f64); 3], String> {
    let p = Parachute::new(d).map_err(|e| e.to_string())?;
    let reef: Vec<ReefStage> = d.reefing.reef[..d.reefing.stages as usize]
        .iter()
        .map(|s| ReefStage {
            ratio: s.ratio,
            time: s.time,
            n: s.n,
            beta: s.beta,
        })
        .collect();
    let r = StagedReference::new(&Params::from(&p), &reef, T_END);
    let mut out = [(0.0, 0.0); 3];
    for (k, o) in out.iter_mut().enumerate() {
        let pk = r
            .stage_peak(k, T_END)
            .ok_or("a stage the reference lacks")?;
        *o = (pk.F_max, pk.t_O);
    }
    Ok(out)
}

impl Report<'_> {
    /// Every stage's peak through the FMU within 1e-9 of the reference (its error is about
    /// 1e-13, the FMU's tolerance 1e-12) and its instant within 1e-6 s (a maximum is flat:
    /// both searches resolve its instant to about the square root of their accuracy), at a
    /// step of 0.01 s and of 1 s alike.
    pub(super) fn reefing(&mut self) -> Result<(), String> {
        writeln!(self.md, "## Reefed stages\n").unwrap();
        self.para("reefing", &[]);
        writeln!(self.md, "| design | step [s] | stage | F_max_k [N] | reference [N] | rel. error | t_O_k [s] | reference [s] |\n|---|---:|---:|---:|---:|---:|---:|---:|").unwrap();
        for (name, cut_1) in [("nominal", 4.0), ("first stage cut at 0.5 s", 0.5)] {
            let d = design(cut_1);
            let want = by_reference(&d)?;
            for h in [0.01, 1.0] {
                let got = through_fmu(self.import, &d, h)?;
                for (k, ((F, t), (F_r, t_r))) in got.iter().zip(want).enumerate() {
                    let rel = (F - F_r).abs() / F_r;
                    if rel > 1e-9 || (t - t_r).abs() > 1e-6 {
                        self.failures.push(format!(
                            "{name}, h = {h}, stage {}: {F} at {t} vs {F_r} at {t_r}",
                            k + 1
                        ));
                    }
                    writeln!(
                        self.md,
                        "| {name} | {h} | {} | {F:.2} | {F_r:.2} | {rel:.1e} | {t:.6} | {t_r:.6} |",
                        k + 1
                    )
                    .unwrap();
                }
            }
        }
        writeln!(self.md).unwrap();
        self.para("reefing-data", &[]);
        Ok(())
    }
}
