//! A computed descent read at any instant: the state from the dense output of the node
//! before it, each canopy's phase, stage, drag and running peaks. At an event's instant the
//! values after the event are given (the segment that starts there).

use super::course::CanopyRun;
use super::motion::{Motion, Y6};
use super::run::{Descent, Segment};
use crate::dopri;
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
impl Descent {
    /// The segment that holds `t` (the later one at a boundary), `t` limited to the
    /// descent's span.
    fn segment_at(&self, t: f64) -> (&Segment, f64) {
        let t = t.clamp(0.0, self.touchdown.t);
        let i = self.segments.partition_point(|s| s.nodes[0].t <= t);
        (&self.segments[i.saturating_sub(1)], t)
    }

    /// The state (x, y, h, v_x, v_y, v_z) at `t` \[s\] since release (the touchdown's after
    /// it).
    pub fn state(&self, t: f64) -> Y6 {
        let (s, t) = self.segment_at(t);
        let k = s.nodes.partition_point(|n| n.t <= t).saturating_sub(1);
        let n = &s.nodes[k];
        if n.t == t {
            return n.y;
        }
        let m = Motion {
            design: &self.design,
            config: s.config,
        };
        dopri::advance(&|t, y: &Y6| m.rhs(t, y), n.t, &n.y, &n.dy, t - n.t)
    }

    /// The motion (what pulls) at `t`.
    pub fn motion(&self, t: f64) -> Motion<'_> {
        let (s, _) = self.segment_at(t);
        Motion {
            design: &self.design,
            config: s.config,
        }
    }

    /// Canopy `c`'s outputs at `t` \[s\] since release.
    pub fn canopy_at(&self, c: usize, t: f64) -> CanopyNow {
        let t = t.clamp(0.0, self.touchdown.t);
        let run = &self.canopy[c];
        CanopyNow::of(&self.motion(t), c, run, stage_at(run, t), t, &self.state(t))
    }
}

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

/// The stage in progress at `t`, 1-based (0 before line stretch).
fn stage_at(run: &CanopyRun, t: f64) -> usize {
    let Some(t_ls) = run.t_ls.filter(|&t_ls| t_ls <= t) else {
        return 0;
    };
    let started = (1..=run.stage).filter(|&k| t_ls + run.laws[k].start <= t);
    1 + started.count()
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
