//! The whole descent of one parachute, stage by stage (one stage without reefing): each
//! stage's filling integrated once with adaptive Dormand–Prince steps ending exactly at its
//! fill end or at its cut, the closed form while a stage holds its filled area and after the
//! last stage has filled, and the events (stage starts, fill ends, the peaks of the opening
//! shock, the steady instant) located exactly.
//!
//! Everything here is a pure function of the parameters and the tolerance, so two instances
//! with the same inputs give bit-identical results, whatever times they are sampled at.

use super::closed_form::{ConstantDragDescent, VX};
use super::dopri::{self, Dopri5, Method, Node, SolverError, Tolerance, Y};
use super::filling::{ratio_pow, Power};
use super::params::{Motion, Parachute};
use super::reefing::StageLaw;

/// `$body` with `$rhs` bound to Eq. 6 as a first-order system (V', x') = (dV/dt, V) of the
/// [`Motion`] `$motion`, beta's case of the filling law matched once, outside `$body`:
/// each arm's closure has its case as a constant, so the six evaluations of a
/// Dormand-Prince step do not test it again.
macro_rules! with_rhs {
    ($motion:expr, |$rhs:ident| $body:expr) => {{
        let motion: &Motion = $motion;
        match motion.beta {
            Power::Zero => with_rhs!(@arm motion, Power::Zero, $rhs, $body),
            Power::One => with_rhs!(@arm motion, Power::One, $rhs, $body),
            Power::Two => with_rhs!(@arm motion, Power::Two, $rhs, $body),
            real => with_rhs!(@arm motion, real, $rhs, $body),
        }
    }};
    (@arm $motion:ident, $beta:expr, $rhs:ident, $body:expr) => {{
        let beta = $beta;
        let $rhs = |t: f64, y: &Y| [$motion.accel_with(t, y[0], beta), y[0]];
        $body
    }};
}

/// Default relative tolerance of the filling-phase integration.
pub const DEFAULT_RTOL: f64 = 1e-12;
/// Limit on accepted steps of the filling phase (shared equally by the stages).
pub const MAX_STEPS: usize = 500_000;

/// The model's outputs at one instant.
#[allow(non_snake_case)]
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Sample {
    /// Time since line stretch \[s\].
    pub t: f64,
    /// Velocity V \[m/s\] (positive downwards).
    pub V: f64,
    /// Distance from line stretch x \[m\].
    pub x: f64,
    /// Drag area (CDA)(t) \[m2\] (Eq. 3).
    pub CDA: f64,
    /// Drag force F_D \[N\] (Eq. 4).
    pub F_D: f64,
    /// Acceleration dV/dt \[m/s2\] (Eq. 5).
    pub a: f64,
}

/// The opening shock seen so far: the running maximum of F_D over \[0, t\] (or over one
/// stage's part of it).
#[allow(non_snake_case)]
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Shock {
    /// Largest drag force so far, F_max \[N\].
    pub F_max: f64,
    /// Its instant t_O \[s\] since line stretch.
    pub t_O: f64,
    /// The deceleration at that instant in multiples of g: F_max/(m·g) - 1 \[1\].
    pub a_max_g: f64,
}

/// A local maximum of F_D inside a stage's filling.
#[allow(non_snake_case)]
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Peak {
    /// Instant \[s\] since line stretch.
    pub t: f64,
    /// F_D there \[N\].
    pub F_D: f64,
    /// The stage it is in (0 for the first).
    pub stage: usize,
}

/// One stage of the descent as integrated: its filling from the state it found, then (if it
/// fills before it is cut) the closed form under its filled area.
#[allow(non_snake_case)]
#[derive(Clone, Debug, PartialEq)]
pub struct StagePath {
    /// The stage's drag-area law.
    pub law: StageLaw,
    /// Airspeed at the stage's start \[m/s\] (V0 for the first): the V of its Eq. 2.
    pub V_start: f64,
    /// The accepted nodes of its filling, in the time since the stage started (first 0, last
    /// its filling time or its cut).
    nodes: Vec<Node>,
    /// Eq. 6 as the integrator evaluated it, in the stage's own time.
    motion: Motion,
    /// The descent while the filled stage holds its area (none for a stage cut while filling).
    held: Option<ConstantDragDescent>,
    /// F_D \[N\] at the start, at the fill end (if it fills) and at the end (if it ends).
    F_start: f64,
    F_fill: f64,
    F_end: f64,
    /// Drag area \[m2\] and state at the end: what the next stage starts from.
    CDA_end: f64,
    y_end: Y,
}

/// The precomputed descent.
#[allow(non_snake_case)]
#[derive(Clone, Debug, PartialEq)]
pub struct Trajectory {
    /// The parameters it was computed for.
    pub p: Parachute,
    /// Relative tolerance used.
    pub rtol: f64,
    stages: Vec<StagePath>,
    peaks: Vec<Peak>,
    /// 1/m [1/kg]: sampling multiplies instead of dividing (a division is the longest
    /// latency in a step after inflation).
    inv_m: f64,
    /// First instant t >= the last fill end with |V/V_t - 1| <= SF - 1 \[s\].
    pub t_steady: f64,
    /// Distance travelled until t_steady (the paper's steady distance) \[m\].
    pub x_steady: f64,
}

/// The terminal velocity \[m/s\] under the drag area `CDA` \[m2\] (V_t for (CDA)0).
#[allow(non_snake_case)]
fn terminal_velocity(p: &Parachute, CDA: f64) -> f64 {
    if CDA == p.CDA0 {
        p.V_t
    } else {
        (2.0 * p.m * p.g / (p.rho * CDA)).sqrt()
    }
}

#[allow(non_snake_case)]
/// Illinois (modified regula falsi): where `f` changes sign from + at `a` to - at `b` (`fa`,
/// `fb` their values), to a bracket of 4 ulps. Each step takes the secant point, or the
/// midpoint when the secant leaves the bracket and every 8th step (so it cannot stall); an
/// end kept twice in a row has its value halved. Returns the end with the smaller |f|, or a
/// point where f is exactly 0.
fn illinois(
    f: impl Fn(f64) -> f64,
    (mut a, mut fa): (f64, f64),
    (mut b, mut fb): (f64, f64),
) -> f64 {
    let mut side = 0i8;
    for it in 0..200 {
        if b - a <= 4.0 * f64::EPSILON * b.abs() {
            break;
        }
        let mut c = (a * fb - b * fa) / (fb - fa);
        // fall back to bisection when the secant leaves the bracket or stalls
        if !(c > a && c < b) || it % 8 == 7 {
            c = 0.5 * (a + b);
        }
        let fc = f(c);
        if fc > 0.0 {
            a = c;
            fa = fc;
            if side == 1 {
                fb *= 0.5;
            }
            side = 1;
        } else if fc < 0.0 {
            b = c;
            fb = fc;
            if side == -1 {
                fa *= 0.5;
            }
            side = -1;
        } else {
            return c;
        }
    }
    if fa.abs() < fb.abs() {
        a
    } else {
        b
    }
}

impl StagePath {
    /// Integrates the stage `law` from the state `y0` it starts with.
    fn new(
        p: &Parachute,
        law: StageLaw,
        y0: Y,
        tol: &Tolerance,
        max_steps: usize,
    ) -> Result<StagePath, SolverError> {
        let motion = p.motion_of(law.CDA_start, law.CDA_target, law.beta, law.t_f);
        let span = if law.fills() {
            law.t_f
        } else {
            law.end - law.start
        };
        let nodes = with_rhs!(&motion, |rhs| dopri::integrate(
            &rhs, 0.0, y0, span, tol, max_steps
        ))?;
        // integrate returns the initial node at least
        let Some(last) = nodes.last() else {
            return Err(SolverError::StepSizeUnderflow { t: law.start });
        };
        let y_f = last.y;
        let V_t = terminal_velocity(p, law.CDA_target);
        let held = law
            .fills()
            .then(|| ConstantDragDescent::new(law.fill_end(), y_f[0], y_f[1], V_t, p.g));
        let y_end = match &held {
            Some(h) if law.end.is_finite() => {
                let VX { V, x } = h.at(law.end);
                [V, x]
            }
            _ => y_f,
        };
        let CDA_end = law.CDA(law.end);
        Ok(StagePath {
            law,
            V_start: y0[0],
            nodes,
            motion,
            held,
            F_start: p.F_D(law.CDA_start, y0[0]),
            F_fill: p.F_D(law.CDA_target, y_f[0]),
            F_end: p.F_D(CDA_end, y_end[0]),
            CDA_end,
            y_end,
        })
    }

    /// dF_D/dt divided by ½·rho·V [N/s per (kg/m3·m/s)] at `tau` \[s\] into the stage: its
    /// sign is the sign of dF_D/dt. Uses the filling law's left limit at the fill end.
    fn shock_indicator(&self, p: &Parachute, tau: f64, V: f64) -> f64 {
        let l = &self.law;
        let r = tau / l.t_f;
        let cda = l.CDA_start + (l.CDA_target - l.CDA_start) * ratio_pow(r, l.beta);
        let dcda = (l.CDA_target - l.CDA_start) * l.beta / l.t_f * ratio_pow(r, l.beta - 1.0);
        let a = p.g - 0.5 * p.rho * cda * V * V / p.m;
        dcda * V + 2.0 * cda * a
    }

    /// Sign of the indicator just after the stage starts.
    fn shock_indicator_at_start(&self, p: &Parachute) -> f64 {
        let l = &self.law;
        if l.CDA_start == 0.0 || l.beta < 1.0 {
            1.0 // F_D rises from 0, or d(CDA)/dt is infinite at the start
        } else {
            self.shock_indicator(p, 0.0, self.nodes[0].y[0])
        }
    }

    /// The state at `tau` in \[tau_n, tau_{n+1}\] (stage time) by one 5th-order step from
    /// node `n`.
    fn dense(&self, n: usize, tau: f64) -> Y {
        let node = &self.nodes[n];
        if tau == node.t {
            return node.y;
        }
        with_rhs!(&self.motion, |rhs| Dopri5::advance(
            &rhs,
            node.t,
            &node.y,
            &node.dy,
            tau - node.t
        ))
    }

    /// The interior maxima of F_D while the stage fills (stage number `stage`), in time
    /// order.
    fn find_peaks(&self, p: &Parachute, stage: usize, peaks: &mut Vec<Peak>) {
        let mut e_prev = self.shock_indicator_at_start(p);
        for n in 0..self.nodes.len() - 1 {
            let b = self.nodes[n + 1];
            let e_b = self.shock_indicator(p, b.t, b.y[0]);
            if e_prev > 0.0 && e_b <= 0.0 {
                let tau = if e_b == 0.0 {
                    b.t
                } else {
                    self.locate_peak(p, n, e_prev, e_b)
                };
                let y = self.dense(n, tau);
                let t = self.law.start + tau;
                peaks.push(Peak {
                    t,
                    F_D: p.F_D(self.law.CDA(t), y[0]),
                    stage,
                });
            }
            e_prev = e_b;
        }
    }

    /// The peak inside node interval `n`: the shock indicator's sign change from + (`e_a0`
    /// at the interval's start) to - (`e_b0` at its end), by [`illinois`].
    fn locate_peak(&self, p: &Parachute, n: usize, e_a0: f64, e_b0: f64) -> f64 {
        let e = |c: f64| self.shock_indicator(p, c, self.dense(n, c)[0]);
        illinois(e, (self.nodes[n].t, e_a0), (self.nodes[n + 1].t, e_b0))
    }

    /// The state at `tau` \[s\] into the stage's filling (see [`Trajectory::sample`]).
    #[inline(never)]
    fn filling(&self, tau: f64, cursor: &mut usize) -> Y {
        let last = self.nodes.len() - 1;
        let mut n = (*cursor).min(last - 1);
        if self.nodes[n].t > tau || self.nodes[n + 1].t <= tau {
            if self.nodes[n + 2.min(last - n)].t > tau && self.nodes[n].t <= tau {
                n += 1; // the next interval: the usual forward march
            } else {
                // a jump: the last node at or before tau, by bisection
                n = self.nodes[..last].partition_point(|nd| nd.t <= tau).max(1) - 1;
            }
        }
        *cursor = n;
        self.dense(n, tau)
    }

    /// The largest F_D of stage `stage` over \[its start, min(`s.t`, its end)\] (`s.t` at or
    /// after its start) and its instant: F_D is monotone between the start, the located
    /// peaks, the fill end and the end.
    fn best(&self, stage: usize, peaks: &[Peak], s: &Sample) -> (f64, f64) {
        let l = &self.law;
        let mut best = (self.F_start, l.start);
        let mut consider = |F: f64, t: f64| {
            if F > best.0 {
                best = (F, t);
            }
        };
        let here = peaks.iter().filter(|pk| pk.stage == stage);
        for pk in here.take_while(|pk| pk.t <= s.t) {
            consider(pk.F_D, pk.t);
        }
        if s.t >= l.fill_end() && self.held.is_some() {
            consider(self.F_fill, l.fill_end());
        }
        if s.t >= l.end {
            consider(self.F_end, l.end);
        } else {
            consider(s.F_D, s.t);
        }
        best
    }
}

#[allow(non_snake_case)]
impl Trajectory {
    /// Integrates the opening of `p`, stage by stage, at relative tolerance `rtol` and
    /// locates the events.
    pub fn new(p: Parachute, rtol: f64) -> Result<Trajectory, SolverError> {
        let v_scale = p.V0.max(p.V_t);
        let tol = Tolerance {
            rtol,
            atol: [rtol * 1e-3 * v_scale, rtol * 1e-3 * v_scale * p.t_f],
        };
        let plan = p.stages.as_slice();
        let max_steps = MAX_STEPS / plan.len();
        let mut stages: Vec<StagePath> = Vec::with_capacity(plan.len());
        let mut peaks = Vec::new();
        let (mut CDA, mut y) = (p.CDA_i, [p.V0, 0.0]);
        for (k, s) in plan.iter().enumerate() {
            let law = StageLaw::new(s, CDA, y[0], p.D0, p.CDA0);
            let path = StagePath::new(&p, law, y, &tol, max_steps)?;
            path.find_peaks(&p, k, &mut peaks);
            (CDA, y) = (path.CDA_end, path.y_end);
            stages.push(path);
        }
        // the last stage fills (it never ends) unless its filling time is not finite
        let Some(post) = stages.last().and_then(|s| s.held) else {
            return Err(SolverError::StepSizeUnderflow { t: f64::INFINITY });
        };
        let t_steady = post.steady_time(p.SF);
        let x_steady = post.at(t_steady).x;
        Ok(Trajectory {
            p,
            rtol,
            stages,
            peaks,
            inv_m: 1.0 / p.m,
            t_steady,
            x_steady,
        })
    }

    /// The stages as integrated, in the order they open (one without reefing).
    pub fn stages(&self) -> &[StagePath] {
        &self.stages
    }

    /// The accepted integration nodes of the first stage's filling (first t = 0, last its
    /// filling time or its cut): the whole filling phase without reefing.
    pub fn nodes(&self) -> &[Node] {
        &self.stages[0].nodes
    }

    /// Interior maxima of F_D during filling, in time order.
    pub fn peaks(&self) -> &[Peak] {
        &self.peaks
    }

    /// The instant the canopy is full: the last stage's fill end \[s\] since line stretch
    /// (t_f without reefing).
    pub fn t_filled(&self) -> f64 {
        self.last().law.fill_end()
    }

    fn last(&self) -> &StagePath {
        &self.stages[self.stages.len() - 1]
    }

    /// The first event instant (a stage start, an interior peak of F_D, a fill end or
    /// t_steady) after `tau` \[s\] since line stretch, or infinity after the last: a step that
    /// ends before it has no event to report.
    pub fn next_event_after(&self, tau: f64) -> f64 {
        self.event_times()
            .filter(|&te| te > tau)
            .fold(f64::INFINITY, f64::min)
    }

    /// Every event instant \[s\] since line stretch, not in order: the interior peaks of
    /// F_D, the stages' starts after line stretch, the fill ends reached and t_steady.
    pub fn event_times(&self) -> impl Iterator<Item = f64> + '_ {
        let peaks = self.peaks.iter().map(|pk| pk.t);
        let starts = self.stages[1..].iter().map(|s| s.law.start);
        let filled = self.stages.iter().filter(|s| s.law.fills());
        peaks
            .chain(starts)
            .chain(filled.map(|s| s.law.fill_end()))
            .chain([self.t_steady])
    }

    /// The stage in progress at `t` \[s\] since line stretch (t >= 0).
    #[inline(always)]
    pub fn stage_at(&self, t: f64) -> &StagePath {
        let k = self.stages.partition_point(|s| s.law.start <= t).max(1) - 1;
        &self.stages[k]
    }

    /// The number of the stage in progress at `t` \[s\] since line stretch: 1 for the first
    /// (from line stretch on), K + 1 for the last.
    pub fn stage_number(&self, t: f64) -> usize {
        self.stages.partition_point(|s| s.law.start <= t).max(1)
    }

    /// The outputs at `t` \[s\] since line stretch (t >= 0). `cursor` caches the node interval
    /// of the previous call, so a forward-marching caller pays no search. Inlined: a caller
    /// that stores the sample then writes its fields as they are computed (a sample returned
    /// through memory and copied on was read back in pieces that the stores could not
    /// forward, a stall of about a tenth of a step).
    #[inline(always)]
    pub fn sample(&self, t: f64, cursor: &mut usize) -> Sample {
        let p = &self.p;
        let t = t.max(0.0);
        let st = self.stage_at(t);
        let (V, x) = match &st.held {
            Some(held) if t >= st.law.fill_end() => {
                let VX { V, x } = held.at(t);
                (V, x)
            }
            _ => {
                let y = st.filling(t - st.law.start, cursor);
                (y[0], y[1])
            }
        };
        let CDA = st.law.CDA(t);
        let F_D = p.F_D(CDA, V);
        Sample {
            t,
            V,
            x,
            CDA,
            F_D,
            a: p.g - F_D * self.inv_m,
        }
    }

    /// The running maximum of F_D over \[0, s.t\], exact: F_D is monotone between the stage
    /// starts, the located interior peaks, the fill ends and the ends.
    pub fn shock(&self, s: &Sample) -> Shock {
        let mut best = (self.stages[0].F_start, 0.0);
        for (k, st) in self.stages.iter().enumerate() {
            if st.law.start > s.t {
                break;
            }
            let (F, t) = st.best(k, &self.peaks, s);
            if F > best.0 {
                best = (F, t);
            }
        }
        self.shock_of(best)
    }

    /// The running maximum of F_D over stage `k` (0 for the first) up to `s.t`, or `None`
    /// for a stage that has not started then or does not exist.
    pub fn stage_shock(&self, k: usize, s: &Sample) -> Option<Shock> {
        let st = self.stages.get(k).filter(|st| st.law.start <= s.t)?;
        Some(self.shock_of(st.best(k, &self.peaks, s)))
    }

    fn shock_of(&self, (F_max, t_O): (f64, f64)) -> Shock {
        Shock {
            F_max,
            t_O,
            a_max_g: self.p.a_max_g(F_max),
        }
    }

    /// The shock over the whole descent (at t = t_steady or the last fill end, whichever is
    /// later: F_D is monotone after it).
    pub fn opening_shock(&self) -> Shock {
        let t = self.t_steady.max(self.t_filled());
        self.shock(&self.sample(t, &mut 0))
    }
}

#[cfg(test)]
mod tests {
    use super::super::params::Inputs;
    use super::*;

    fn traj(i: Inputs) -> Trajectory {
        Trajectory::new(Parachute::new(&i).unwrap(), DEFAULT_RTOL).unwrap()
    }

    #[test]
    fn ends_exactly_at_t_f_and_continues_smoothly() {
        let tr = traj(Inputs::default());
        assert_eq!(tr.nodes().last().unwrap().t, tr.p.t_f);
        let tf = tr.p.t_f;
        let a = tr.sample(tf * (1.0 - 1e-12), &mut 0);
        let b = tr.sample(tf, &mut 0);
        assert!((a.V - b.V).abs() < 1e-9 * b.V);
        assert!((a.x - b.x).abs() < 1e-9 * b.x);
    }

    /// The events in time order: the peak, t_f, t_steady, then none; an event at `tau`
    /// itself is not after it.
    #[test]
    fn the_next_event_after_each_event_is_the_following_one() {
        let tr = traj(Inputs::default());
        let (pk, t_f, t_steady) = (tr.peaks()[0].t, tr.p.t_f, tr.t_steady);
        assert!(0.0 < pk && pk < t_f && t_f < t_steady);
        assert_eq!(tr.next_event_after(0.0), pk);
        assert_eq!(tr.next_event_after(pk), t_f);
        assert_eq!(tr.next_event_after(0.5 * (pk + t_f)), t_f);
        assert_eq!(tr.next_event_after(t_f), t_steady);
        assert_eq!(tr.next_event_after(t_steady), f64::INFINITY);
    }

    #[test]
    fn the_peak_is_a_root_of_dfd_dt() {
        let tr = traj(Inputs::default());
        assert_eq!(tr.peaks().len(), 1);
        let pk = tr.peaks()[0];
        let h = 1e-6;
        let f = |t| tr.sample(t, &mut 0).F_D;
        assert!(f(pk.t - h) < pk.F_D && f(pk.t + h) < pk.F_D);
    }

    #[test]
    fn sampling_order_does_not_matter() {
        let tr = traj(Inputs::default());
        let mut c = 0;
        let fwd: Vec<_> = (0..200)
            .map(|i| tr.sample(i as f64 * 0.01, &mut c))
            .collect();
        for (i, s) in fwd.iter().enumerate().rev() {
            let mut c2 = 0;
            assert_eq!(*s, tr.sample(i as f64 * 0.01, &mut c2));
        }
    }

    /// `sample` steps from the last node at or before t, whatever the cursor held: forward,
    /// backward, by jumps or from a stale cursor, the cursor ends on that node's interval and
    /// the value is, bit for bit, one step from that node.
    #[test]
    fn sample_steps_from_the_last_node_at_or_before_t() {
        let tr = traj(Inputs::default());
        let nodes = tr.nodes();
        assert!(nodes.len() > 8, "{} nodes", nodes.len());
        let mut ts = Vec::new();
        for w in nodes.windows(2) {
            ts.extend([w[0].t, 0.5 * (w[0].t + w[1].t)]);
        }
        let back: Vec<f64> = ts.iter().rev().copied().collect();
        let jumps: Vec<f64> = (0..ts.len()).map(|i| ts[(i * 7919) % ts.len()]).collect();
        // every other node: each call lands exactly on the node after the next interval
        let skips: Vec<f64> = ts.iter().step_by(4).copied().collect();
        let orders = [
            (&ts, 0),
            (&back, 0),
            (&jumps, 0),
            (&skips, 0),
            (&ts, usize::MAX),
        ];
        for (order, start) in orders {
            let mut cursor = start;
            for &t in order {
                let n = nodes.iter().rposition(|nd| nd.t <= t).unwrap();
                let s = tr.sample(t, &mut cursor);
                assert_eq!(cursor, n, "t = {t}");
                let y = tr.stages[0].dense(n, t);
                assert_eq!((s.V, s.x), (y[0], y[1]), "t = {t}");
            }
        }
    }

    /// Eq. 5 in the samples: a = g - F_D/m with F_D = ½·rho·(CDA)(t)·V² (Eq. 4), and a is
    /// dV/dt: the central difference of V over ±1e-5·t_f agrees to 1e-6 (the truncation,
    /// h²/6 of the third derivative, is about 3e-9 of the scale here, as measured for the
    /// second derivatives in derivatives.rs).
    #[test]
    fn samples_obey_eqs_4_and_5() {
        let tr = traj(Inputs::default());
        let p = tr.p;
        for t in [0.2 * p.t_f, 0.6 * p.t_f, 2.0 * p.t_f, 9.0 * p.t_f] {
            let s = tr.sample(t, &mut 0);
            let F = 0.5 * p.rho * p.CDA(t) * s.V * s.V;
            assert!((s.F_D - F).abs() <= 4.0 * f64::EPSILON * F, "t = {t}");
            let a = p.g - F / p.m;
            assert!(
                (s.a - a).abs() <= 4.0 * f64::EPSILON * (p.g + F / p.m),
                "t = {t}"
            );
            let h = 1e-5 * p.t_f;
            let dV = (tr.sample(t + h, &mut 0).V - tr.sample(t - h, &mut 0).V) / (2.0 * h);
            let scale = s.a.abs().max(s.V / p.t_f);
            assert!((s.a - dV).abs() < 1e-6 * scale, "t = {t}: {} vs {dV}", s.a);
        }
    }

    /// Extreme overrides put the opening shock inside the first integration step:
    /// beta = 0.7 with (CDA)_i at 80 % of (CDA)0 (F_D rises for about 2e-7 s), and a
    /// canopy that only falls from line stretch (beta = 1, (CDA)_i at 50 %) has no peak.
    #[test]
    fn peaks_at_line_stretch_found_or_absent() {
        let (CDA0, V0) = (traj(Inputs::default()).p.CDA0, 150.0);
        let case = |beta: f64, share: f64| {
            traj(Inputs {
                beta: Some(beta),
                CDA_i: share * CDA0,
                V0,
                ..Inputs::default()
            })
        };
        let tr = case(0.7, 0.8);
        assert_eq!(tr.peaks().len(), 1);
        let pk = tr.peaks()[0];
        assert!(pk.t > 0.0 && pk.t < tr.nodes()[1].t, "{pk:?}");
        let f = |t: f64| tr.sample(t, &mut 0).F_D;
        assert!(pk.F_D > f(0.0) && pk.F_D > f(2.0 * pk.t), "{pk:?}");
        assert_eq!(tr.opening_shock().t_O, pk.t);

        let tr = case(1.0, 0.5);
        assert!(tr.stages[0].shock_indicator_at_start(&tr.p) < 0.0);
        assert_eq!(tr.peaks(), &[]);
        let shock = tr.opening_shock();
        assert_eq!((shock.F_max, shock.t_O), (tr.stages[0].F_start, 0.0));
        // F_D rises from 0 where (CDA)_i = 0, whatever beta
        for beta in [0.5, 1.0, 2.0, 2.7] {
            let tr = traj(Inputs {
                beta: Some(beta),
                ..Inputs::default()
            });
            assert!(
                tr.stages[0].shock_indicator_at_start(&tr.p) > 0.0,
                "beta = {beta}"
            );
        }
    }

    /// Illinois is superlinear where the function is smooth: each root below is found to
    /// its 4-ulp bracket in at most 13 evaluations. Its order 1.44 takes a first secant's
    /// error of about 5 % to 1e-15 in 7; with the first secant, the midpoint forced at the
    /// 8th step and up to 3 steps closing the far end, 12; one more as margin (measured 5,
    /// 10, 12). Plain regula falsi (no halving) needs 19 and 25, bisection 52: an accuracy
    /// test alone cannot see a secant step or a halving made useless, since the bisection
    /// fallback still finds the root.
    #[test]
    fn illinois_finds_a_smooth_sign_change_in_few_evaluations() {
        // the function, the bracket, the root
        type Root = (fn(f64) -> f64, f64, f64, f64);
        let roots: [Root; 3] = [
            (f64::cos, 1.0, 2.0, std::f64::consts::FRAC_PI_2),
            (|x| 2.0 - x * x, 1.0, 2.0, std::f64::consts::SQRT_2),
            (
                |x| (-8.0 * x).exp() - 0.5,
                0.0,
                1.0,
                std::f64::consts::LN_2 / 8.0,
            ),
        ];
        for (g, a, b, root) in roots {
            let calls = std::cell::Cell::new(0);
            let f = |x: f64| {
                calls.set(calls.get() + 1);
                g(x)
            };
            let t = illinois(f, (a, g(a)), (b, g(b)));
            assert!(
                (t - root).abs() <= 4.0 * f64::EPSILON * root,
                "{t} vs {root}"
            );
            assert!(
                calls.get() <= 13,
                "root {root}: {} evaluations",
                calls.get()
            );
        }
    }

    /// Illinois ends at the sign change of the shock indicator within the 4-ulp bracket it
    /// stops at, from the true end values or from distorted ones (which make the secant
    /// stall or leave the bracket, so the halving and the bisection fallback do the work).
    /// 16·eps·t on either side is 12 ulps past any such bracket; the indicator's rounding
    /// (a few eps of its O(1e4) terms) is a tenth of its change over that distance.
    #[test]
    fn the_peak_search_ends_at_the_sign_change_from_any_start() {
        let CDA0 = traj(Inputs::default()).p.CDA0;
        // the last case peaks at about 2e-7 s, inside the first step (see above)
        for (beta, CDA_i, V0) in [
            (1.0, 0.0, 100.0),
            (2.0, 0.0, 100.0),
            (2.7, 0.0, 100.0),
            (0.7, 0.8 * CDA0, 150.0),
        ] {
            let tr = traj(Inputs {
                beta: Some(beta),
                CDA_i,
                V0,
                ..Inputs::default()
            });
            assert_eq!(tr.peaks().len(), 1, "beta = {beta}");
            let t_pk = tr.peaks()[0].t;
            let n = tr.nodes().iter().rposition(|nd| nd.t < t_pk).unwrap();
            let st = &tr.stages[0];
            let e = |t: f64| st.shock_indicator(&tr.p, t, st.dense(n, t)[0]);
            let (a, b) = (tr.nodes()[n].t, tr.nodes()[n + 1].t);
            let starts = [(e(a), e(b)), (1e30, -1e-30), (1e-30, -1e30), (1.0, -1.0)];
            for (k, (ea, eb)) in starts.into_iter().enumerate() {
                let t = st.locate_peak(&tr.p, n, ea, eb);
                let d = 16.0 * f64::EPSILON * t;
                assert!(
                    e(t - d) > 0.0 && e(t + d) < 0.0,
                    "beta {beta} start {k}: {t}"
                );
                // both within 4 ulps of the sign change
                assert!((t - t_pk).abs() <= 8.0 * f64::EPSILON * t, "{t} vs {t_pk}");
            }
        }
    }

    /// A reefed design: every stage start and reached fill end is an event, in time order;
    /// a stage cut while filling has no fill end, and the next starts from the area reached.
    #[test]
    fn stage_starts_and_fill_ends_are_events() {
        use super::super::reefing::{Overshoot, ReefInput, Reefing};
        let t_f = traj(Inputs::default()).p.t_f;
        let stage = |ratio, time| ReefInput {
            ratio,
            time,
            n: Some(2.0),
            beta: None,
            over: Overshoot::NONE,
        };
        // stage 1 fills (2·D0/V0 < 2 t_f), stage 2 is cut after 0.05 t_f
        let reefing = Reefing {
            stages: 2,
            reef: [
                stage(0.1, 2.0 * t_f),
                stage(0.4, 2.05 * t_f),
                stage(0.6, 0.0),
            ],
            full: Overshoot::NONE,
        };
        let tr = traj(Inputs {
            reefing,
            ..Inputs::default()
        });
        let [a, b, c] = tr.stages() else {
            panic!("three stages")
        };
        assert!(a.law.fills() && !b.law.fills() && c.law.fills());
        assert_eq!(b.law.CDA_start, a.law.CDA_target);
        assert_eq!(c.law.CDA_start, b.law.CDA(b.law.end));
        assert!(c.law.CDA_start < b.law.CDA_target);
        let mut events = vec![a.law.fill_end(), b.law.start, c.law.start, c.law.fill_end()];
        events.extend(tr.peaks().iter().map(|pk| pk.t));
        events.push(tr.t_steady);
        events.sort_by(f64::total_cmp);
        let mut tau = 0.0;
        for &te in &events {
            assert_eq!(tr.next_event_after(tau), te, "after {tau}");
            tau = te;
        }
        assert_eq!(tr.next_event_after(tau), f64::INFINITY);
        assert_eq!(tr.t_filled(), c.law.fill_end());
        let number = |t: f64| tr.stage_number(t);
        assert_eq!(
            (number(0.0), number(b.law.start), number(c.law.start)),
            (1, 2, 3)
        );
        assert_eq!(number(b.law.start * (1.0 - 1e-12)), 1);
        // the samples follow each stage's law, continuous at the cuts
        for st in tr.stages() {
            let s = tr.sample(st.law.start, &mut 0);
            assert_eq!(s.CDA, st.law.CDA_start);
        }
        // a stage not yet started has no peak
        let s = tr.sample(0.5 * b.law.start, &mut 0);
        assert!(tr.stage_shock(0, &s).is_some() && tr.stage_shock(1, &s).is_none());
        assert!(tr.stage_shock(3, &tr.sample(1e9, &mut 0)).is_none());
    }
}
