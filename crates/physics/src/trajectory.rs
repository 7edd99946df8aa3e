//! The whole descent of one parachute: the filling phase integrated once with adaptive
//! Dormand–Prince steps ending exactly at t_f, the closed form afterwards, and the events
//! (opening shock, steady instant) located exactly.
//!
//! Everything here is a pure function of the parameters and the tolerance, so two instances
//! with the same inputs give bit-identical results, whatever times they are sampled at.

use super::closed_form::{ConstantDragDescent, VX};
use super::dopri::{self, Node, SolverError, Tolerance, Y};
use super::params::{ratio_pow, Motion, Parachute, Power};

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
/// Limit on accepted steps of the filling phase.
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

/// The opening shock seen so far: the running maximum of F_D over \[0, t\].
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

/// A local maximum of F_D inside the filling phase.
#[allow(non_snake_case)]
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Peak {
    /// Instant \[s\].
    pub t: f64,
    /// F_D there \[N\].
    pub F_D: f64,
}

/// The precomputed descent.
#[allow(non_snake_case)]
#[derive(Clone, Debug, PartialEq)]
pub struct Trajectory {
    /// The parameters it was computed for.
    pub p: Parachute,
    /// Relative tolerance used.
    pub rtol: f64,
    nodes: Vec<Node>,
    peaks: Vec<Peak>,
    F_D0: f64,
    F_Df: f64,
    /// 1/m [1/kg]: sampling multiplies instead of dividing (a division is the longest
    /// latency in a step after inflation).
    inv_m: f64,
    /// Eq. 6 as the integrator evaluated it (dense output evaluates it the same way).
    motion: Motion,
    post: ConstantDragDescent,
    /// First instant t >= t_f with |V/V_t - 1| <= SF - 1 \[s\].
    pub t_steady: f64,
    /// Distance travelled until t_steady (the paper's steady distance) \[m\].
    pub x_steady: f64,
}

#[allow(non_snake_case)]
impl Trajectory {
    /// Integrates the filling phase of `p` at relative tolerance `rtol` and locates the events.
    pub fn new(p: Parachute, rtol: f64) -> Result<Trajectory, SolverError> {
        let motion = p.motion();
        let v_scale = p.V0.max(p.V_t);
        let tol = Tolerance {
            rtol,
            atol: [rtol * 1e-3 * v_scale, rtol * 1e-3 * v_scale * p.t_f],
        };
        let nodes = with_rhs!(&motion, |rhs| dopri::integrate(
            &rhs,
            0.0,
            [p.V0, 0.0],
            p.t_f,
            &tol,
            MAX_STEPS
        ))?;
        // integrate returns the initial node at least
        let Some(end) = nodes.last() else {
            return Err(SolverError::StepSizeUnderflow { t: 0.0 });
        };
        let (V_f, x_f) = (end.y[0], end.y[1]);
        let post = ConstantDragDescent::new(p.t_f, V_f, x_f, p.V_t, p.g);
        let t_steady = post.steady_time(p.SF);
        let x_steady = post.at(t_steady).x;
        let mut tr = Trajectory {
            p,
            rtol,
            peaks: Vec::new(),
            F_D0: p.F_D(p.CDA_i, p.V0),
            F_Df: p.F_D(p.CDA0, V_f),
            inv_m: 1.0 / p.m,
            motion,
            nodes,
            post,
            t_steady,
            x_steady,
        };
        tr.peaks = tr.find_peaks();
        Ok(tr)
    }

    /// The accepted integration nodes of the filling phase (first t = 0, last t = t_f).
    pub fn nodes(&self) -> &[Node] {
        &self.nodes
    }

    /// Interior maxima of F_D during filling, in time order.
    pub fn peaks(&self) -> &[Peak] {
        &self.peaks
    }

    /// The first event instant (an interior peak of F_D, t_f or t_steady) after `tau` \[s\]
    /// since line stretch, or infinity after the last: a step that ends before it has no
    /// event to report.
    pub fn next_event_after(&self, tau: f64) -> f64 {
        let peaks = self.peaks.iter().map(|pk| pk.t);
        peaks
            .chain([self.p.t_f, self.t_steady])
            .filter(|&te| te > tau)
            .fold(f64::INFINITY, f64::min)
    }

    /// dF_D/dt divided by ½·rho·V [N/s per (kg/m3·m/s)]: its sign is the sign of dF_D/dt.
    /// Uses the filling law's left limit at t = t_f.
    fn shock_indicator(&self, t: f64, V: f64) -> f64 {
        let p = &self.p;
        let r = t / p.t_f;
        let cda = p.CDA_i + (p.CDA0 - p.CDA_i) * ratio_pow(r, p.beta);
        let dcda = (p.CDA0 - p.CDA_i) * p.beta / p.t_f * ratio_pow(r, p.beta - 1.0);
        let a = p.g - 0.5 * p.rho * cda * V * V / p.m;
        dcda * V + 2.0 * cda * a
    }

    /// Sign of the indicator just after t = 0.
    fn shock_indicator_at_zero(&self) -> f64 {
        let p = &self.p;
        if p.CDA_i == 0.0 || p.beta < 1.0 {
            1.0 // F_D rises from 0, or d(CDA)/dt is infinite at 0
        } else {
            self.shock_indicator(0.0, p.V0)
        }
    }

    /// The state at `t` in \[t_n, t_{n+1}\] by one 5th-order step from node `n`.
    fn dense(&self, n: usize, t: f64) -> Y {
        let node = &self.nodes[n];
        if t == node.t {
            return node.y;
        }
        with_rhs!(&self.motion, |rhs| dopri::advance(
            &rhs,
            node.t,
            &node.y,
            &node.dy,
            t - node.t
        ))
    }

    fn find_peaks(&self) -> Vec<Peak> {
        let mut peaks = Vec::new();
        let mut e_prev = self.shock_indicator_at_zero();
        for n in 0..self.nodes.len() - 1 {
            let b = self.nodes[n + 1];
            let e_b = self.shock_indicator(b.t, b.y[0]);
            if e_prev > 0.0 && e_b <= 0.0 {
                let t = if e_b == 0.0 {
                    b.t
                } else {
                    self.locate_peak(n, e_prev, e_b)
                };
                let y = self.dense(n, t);
                peaks.push(Peak {
                    t,
                    F_D: self.p.F_D(self.p.CDA(t), y[0]),
                });
            }
            e_prev = e_b;
        }
        peaks
    }

    /// Illinois (modified regula falsi) on the shock indicator inside node interval `n`.
    fn locate_peak(&self, n: usize, e_a0: f64, e_b0: f64) -> f64 {
        let (mut a, mut b) = (self.nodes[n].t, self.nodes[n + 1].t);
        let (mut fa, mut fb) = (e_a0, e_b0);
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
            let fc = self.shock_indicator(c, self.dense(n, c)[0]);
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

    /// The outputs at `t` \[s\] since line stretch (t >= 0). `cursor` caches the node interval
    /// of the previous call, so a forward-marching caller pays no search. Inlined: a caller
    /// that stores the sample then writes its fields as they are computed (a sample returned
    /// through memory and copied on was read back in pieces that the stores could not
    /// forward, a stall of about a tenth of a step).
    #[inline(always)]
    pub fn sample(&self, t: f64, cursor: &mut usize) -> Sample {
        let p = &self.p;
        let t = t.max(0.0);
        let (V, x) = if t >= p.t_f {
            let VX { V, x } = self.post.at(t);
            (V, x)
        } else {
            let y = self.filling(t, cursor);
            (y[0], y[1])
        };
        let CDA = p.CDA(t);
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

    /// The state at `t` in \[0, t_f) (see [`Trajectory::sample`]).
    #[inline(never)]
    fn filling(&self, t: f64, cursor: &mut usize) -> Y {
        let last = self.nodes.len() - 1;
        let mut n = (*cursor).min(last - 1);
        if self.nodes[n].t > t || self.nodes[n + 1].t <= t {
            if self.nodes[n + 2.min(last - n)].t > t && self.nodes[n].t <= t {
                n += 1; // the next interval: the usual forward march
            } else {
                // a jump: the last node at or before t, by bisection
                n = self.nodes[..last].partition_point(|nd| nd.t <= t).max(1) - 1;
            }
        }
        *cursor = n;
        self.dense(n, t)
    }

    /// The running maximum of F_D over \[0, s.t\], exact: F_D is monotone between the located
    /// interior peaks, the kink at t_f and the ends.
    pub fn shock(&self, s: &Sample) -> Shock {
        let mut F_max = self.F_D0;
        let mut t_O = 0.0;
        for pk in self.peaks.iter().take_while(|pk| pk.t <= s.t) {
            if pk.F_D > F_max {
                F_max = pk.F_D;
                t_O = pk.t;
            }
        }
        if s.t >= self.p.t_f && self.F_Df > F_max {
            F_max = self.F_Df;
            t_O = self.p.t_f;
        }
        if s.F_D > F_max {
            F_max = s.F_D;
            t_O = s.t;
        }
        Shock {
            F_max,
            t_O,
            a_max_g: self.p.a_max_g(F_max),
        }
    }

    /// The shock over the whole descent (at t = t_steady or t_f, whichever is later: F_D is
    /// monotone after t_f).
    pub fn opening_shock(&self) -> Shock {
        let t = self.t_steady.max(self.p.t_f);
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
                let y = tr.dense(n, t);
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
        assert!(tr.shock_indicator_at_zero() < 0.0);
        assert_eq!(tr.peaks(), &[]);
        let shock = tr.opening_shock();
        assert_eq!((shock.F_max, shock.t_O), (tr.F_D0, 0.0));
        // F_D rises from 0 where (CDA)_i = 0, whatever beta
        for beta in [0.5, 1.0, 2.0, 2.7] {
            let tr = traj(Inputs {
                beta: Some(beta),
                ..Inputs::default()
            });
            assert!(tr.shock_indicator_at_zero() > 0.0, "beta = {beta}");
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
            let e = |t: f64| tr.shock_indicator(t, tr.dense(n, t)[0]);
            let (a, b) = (tr.nodes()[n].t, tr.nodes()[n + 1].t);
            let starts = [(e(a), e(b)), (1e30, -1e-30), (1e-30, -1e30), (1.0, -1.0)];
            for (k, (ea, eb)) in starts.into_iter().enumerate() {
                let t = tr.locate_peak(n, ea, eb);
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
}
