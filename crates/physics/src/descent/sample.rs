//! A computed descent read at any instant: the state from the dense output of the node
//! before it, each canopy's outputs ([`CanopyNow`]). At an event's instant the
//! values after the event are given (the segment that starts there).

use super::canopy_run::CanopyRun;
use super::motion::{Motion, Y6};
use super::now::CanopyNow;
use super::run::{dense, Descent, Segment};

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
        dense(&|t, y: &Y6| m.rhs(t, y), n, t)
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

/// The stage in progress at `t`, 1-based (0 before line stretch).
fn stage_at(run: &CanopyRun, t: f64) -> usize {
    let Some(t_ls) = run.t_ls.filter(|&t_ls| t_ls <= t) else {
        return 0;
    };
    let started = (1..=run.stage).filter(|&k| t_ls + run.laws[k].start <= t);
    1 + started.count()
}
