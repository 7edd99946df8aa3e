//! One canopy's outputs at one instant, from its course up to then: for a computed descent
//! ([`super::sample`]) and for a course driven by an importer ([`super::course`]) alike.

use super::canopy_run::CanopyRun;
use super::motion::{Motion, Y6};
use crate::force::{Phase, STAGES};
use crate::reefing::Piece;

/// One canopy's outputs at one instant.
#[allow(non_snake_case)]
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CanopyNow {
    pub phase: Phase,
    /// The stage in progress, 1-based (0 before line stretch).
    pub stage: usize,
    /// Drag area \[m2\] and drag force \[N\].
    pub CDA: f64,
    pub F_D: f64,
    /// The largest F_D so far \[N\] and its instant \[s\] since line stretch.
    pub F_max: f64,
    pub t_O: f64,
    /// The same per stage (0 for stages not reached).
    pub F_max_k: [f64; STAGES],
    pub t_O_k: [f64; STAGES],
}

#[allow(non_snake_case)]
impl CanopyNow {
    /// Canopy `c`'s outputs at `t` \[s\] with the state `y` under the motion `m` (what
    /// pulls then), from its course `run` up to `t` and the `stage` in progress then
    /// (1-based, 0 before line stretch).
    pub fn of(m: &Motion<'_>, c: usize, run: &CanopyRun, stage: usize, t: f64, y: &Y6) -> Self {
        let open = m.config.canopy[c];
        // a run's record may hold a line stretch after `t` (a computed descent's)
        let stretched = run.t_ls.filter(|&t_ls| t_ls <= t);
        let phase = match (stretched, open) {
            (_, Some(o)) if o.piece == Piece::Filling => Phase::Filling,
            (_, Some(_)) if stage < run_stages(m.design, c) => Phase::Reefed,
            (_, Some(_)) => Phase::Inflated,
            (Some(_), None) => Phase::Released,
            (None, None) if run.released.is_some_and(|r| r <= t) => Phase::Released,
            (None, None) => Phase::Stowed,
        };
        let (CDA, F_D) = match open {
            Some(o) => (o.CDA(t), m.F_D(c, t, y)),
            None => (0.0, 0.0),
        };
        let now = open.map(|_| (F_D, stage));
        let (F_max_k, t_O_k) = running(run, t, now);
        let k = (0..STAGES).fold(
            0,
            |best, k| if F_max_k[k] > F_max_k[best] { k } else { best },
        );
        CanopyNow {
            phase,
            stage,
            CDA,
            F_D,
            F_max: F_max_k[k],
            t_O: t_O_k[k],
            F_max_k,
            t_O_k,
        }
    }
}

/// The number of stages canopy `c` opens through.
fn run_stages(d: &super::Design, c: usize) -> usize {
    d.sizing(c).map_or(1, |s| s.stages.as_slice().len())
}

/// Each stage's running maximum of F_D at `t` and its instant since line stretch, with
/// `now` = (F_D(t), stage) while the canopy pulls.
fn running(run: &CanopyRun, t: f64, now: Option<(f64, usize)>) -> ([f64; STAGES], [f64; STAGES]) {
    let (mut F, mut at) = ([0.0; STAGES], [0.0; STAGES]);
    let t_ls = run.t_ls.unwrap_or(0.0);
    let past = run.rises.iter().take_while(|r| r.0 <= t);
    for (t_r, F_r, k) in past.copied().chain(now.map(|(F_D, s)| (t, F_D, s - 1))) {
        if F_r > F[k] {
            (F[k], at[k]) = (F_r, t_r - t_ls);
        }
    }
    (F, at)
}
