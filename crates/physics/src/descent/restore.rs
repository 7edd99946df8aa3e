//! A course read back from saved values (a Model Exchange state): what the design fixes is
//! derived again (each stage's law from the airspeed it started with and the area of the
//! cut before, the kinks below, the main's line stretch), and what is left is checked
//! against what a run of the design could have reached.

use super::canopy_run::CanopyRun;
use super::course::Course;
use super::motion::Y6;
use super::{Design, Trigger, DROGUE, MAIN};
use crate::filling::Side;
use crate::record::StageRecord;
use crate::reefing::StageLaw;

/// What a saved course holds besides its design: the instant and state, whether the
/// vehicle still rises, the main's trigger, and per canopy its line stretch (instant,
/// altitude, airspeed), stage, each stage's starting airspeed, release and peaks.
#[derive(Clone, Debug, PartialEq)]
pub struct Saved {
    pub t: f64,
    pub y: Y6,
    pub rising: bool,
    pub t_trigger: Option<f64>,
    pub canopy: [CanopyRun; 2],
}

impl Course {
    /// The values to save.
    pub fn saved(&self) -> Saved {
        Saved {
            t: self.t,
            y: self.y,
            rising: self.rising(),
            t_trigger: self.t_trigger,
            canopy: self.canopy.clone(),
        }
    }

    /// The course of `d` that `s` describes, or why no run of `d` reaches it (the laws and
    /// the record of rises in `s` are ignored: they are derived).
    pub fn restore(d: &Design, s: &Saved) -> Result<Course, &'static str> {
        if !(s.t.is_finite() && s.t >= 0.0 && s.y.iter().all(|v| v.is_finite())) {
            return Err("a time or state that is not finite, or a time before release");
        }
        if s.rising && !(s.y[5] >= 0.0 || d.v0[2] > 0.0) {
            return Err("a vehicle rising that never rose");
        }
        let mut c = Course::at(d, s.t, s.y, s.rising);
        if let Some(at) = s.t_trigger {
            let fixed = match d.main.trigger {
                Trigger::After(t) => at == t,
                Trigger::Below(_) => true,
            };
            if !(fixed && at >= 0.0 && at <= s.t) {
                return Err("a trigger the design does not give at that instant");
            }
            c.fire(at);
        }
        for k in [DROGUE, MAIN] {
            c.canopy[k] = run(d, &c, k, &s.canopy[k])?;
        }
        let drogue_cut = c.canopy[DROGUE].released;
        let main_ls = c.canopy[MAIN].t_ls;
        let release = d.drogue.is_some_and(|dr| dr.release);
        if c.canopy[MAIN].released.is_some() || (drogue_cut.is_some() && drogue_cut != main_ls) {
            return Err("a canopy cut away other than the drogue at the main's line stretch");
        }
        if !release && drogue_cut.is_some() || release && main_ls.is_some() != drogue_cut.is_some()
        {
            return Err("a drogue release the design does not have");
        }
        Ok(c)
    }
}

/// Canopy `k`'s run as `saved` gives it, its laws derived and checked.
fn run(d: &Design, c: &Course, k: usize, saved: &CanopyRun) -> Result<CanopyRun, &'static str> {
    let mut r = CanopyRun {
        laws: Default::default(),
        rises: Vec::new(),
        ..saved.clone()
    };
    if let Some(at) = r.released {
        if !(at >= 0.0 && at <= c.t) {
            return Err("a release after the current time");
        }
    }
    let (Some(t_ls), Some(s)) = (r.t_ls, d.sizing(k)) else {
        let none = r.t_ls.is_none() && r.stage == 0;
        let zero = r.peaks == [(0.0, 0.0); 4] && r.V_start == [0.0; 4];
        return match none && zero && (d.sizing(k).is_some() || r.released.is_none()) {
            true => Ok(r),
            false => Err("a canopy that has not stretched its lines with a stage or a peak"),
        };
    };
    let due = match k {
        DROGUE => d.drogue.map(|dr| dr.t_ls),
        _ => c.t_trigger.map(|t| t + d.main.lag),
    };
    let speeds = |v: f64| v.is_finite() && v > 0.0;
    if due != Some(t_ls) || t_ls > c.t || !speeds(r.V_ls) || r.V_start[0] != r.V_ls {
        return Err("a line stretch the design does not give at that instant");
    }
    if !r.h_ls.is_finite() {
        return Err("a line stretch at an altitude that is not finite");
    }
    let stages = s.stages.as_slice();
    let mut starts = [(0.0, 0.0); 4];
    let mut A = s.CDA_i;
    for j in 0..=r.stage.min(stages.len() - 1) {
        if j > 0 {
            let law = &r.laws[j - 1];
            A = law.CDA_on(law.piece(law.end, Side::Left), law.end);
        }
        starts[j] = (A, r.V_start[j]);
        r.laws[j] = StageLaw::new(&stages[j], A, r.V_start[j], s.D0, s.CDA0);
    }
    for (start, V) in starts.iter_mut().zip(r.V_start).skip(r.stage + 1) {
        *start = (0.0, V);
    }
    let F_max = r.peaks.iter().fold(0.0, |a: f64, p| a.max(p.0));
    let record = StageRecord {
        stages,
        D0: s.D0,
        CDA0: s.CDA0,
        stage: r.stage,
        starts,
        peaks: r.peaks,
        F_max,
        tau: c.t - t_ls,
        released: r.released.map(|at| at - t_ls),
        rho: None,
    };
    record.check()?;
    let mut rises: Vec<(f64, f64, usize)> = (0..=r.stage)
        .filter(|&j| r.peaks[j].0 > 0.0)
        .map(|j| (t_ls + r.peaks[j].1, r.peaks[j].0, j))
        .collect();
    rises.sort_by(|a, b| a.0.total_cmp(&b.0));
    r.rises = rises;
    Ok(r)
}
