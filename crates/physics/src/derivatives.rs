//! Analytic derivatives of Eq. 3-6: time derivatives of the outputs (for output derivatives
//! and the opening-shock event indicator) and partial derivatives with respect to the state V
//! and the parameters m and V0 (for directional derivatives). At t = t_f every time derivative
//! is the right-hand limit (the canopy is full from t_f on), which is the value a master needs
//! to extrapolate over the next step.

use super::filling::{ratio_pow, Side};
use super::params::Parachute;
use super::reefing::StageLaw;

/// d^k(CDA)/dt^k for k = 0, 1, 2 at `t` \[s\] since line stretch (right-hand limits); at
/// t = 0 the second is infinite for beta < 2 (beta ≠ 1), and the first too for beta < 1.
#[allow(non_snake_case)]
pub fn CDA_derivs(p: &Parachute, t: f64) -> [f64; 3] {
    if t >= p.t_f {
        return [p.CDA0, 0.0, 0.0];
    }
    let t = t.max(0.0);
    let r = t / p.t_f;
    let dA = p.CDA0 - p.CDA_i;
    let b = p.beta;
    let d1 = p.dCDA_dt(t, Side::Right);
    let d2 = if b == 1.0 {
        0.0
    } else {
        dA * b * (b - 1.0) / (p.t_f * p.t_f) * ratio_pow(r, b - 2.0)
    };
    [p.CDA(t), d1, d2]
}

/// The outputs and their first two time derivatives at one instant.
#[allow(non_snake_case)]
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TimeDerivs {
    /// V, dV/dt, d²V/dt² \[m/s, m/s2, m/s3\].
    pub V: [f64; 3],
    /// x, dx/dt, d²x/dt² \[m, m/s, m/s2\].
    pub x: [f64; 3],
    /// F_D, dF_D/dt, d²F_D/dt² \[N, N/s, N/s2\].
    pub F_D: [f64; 3],
    /// CDA and its derivatives \[m2, m2/s, m2/s2\].
    pub CDA: [f64; 3],
}

/// The time derivatives along the solution through (t, V, x): dV/dt = a by Eq. 5, and
/// dF_D/dt = ½·rho·(CDA'·V² + 2·CDA·V·a), differentiated once more for the second order.
/// Where (CDA)(t) has an infinite derivative (see [`CDA_derivs`]), so have those built on
/// it (not a number where infinity meets 0); the others stay finite.
#[allow(non_snake_case)]
pub fn time_derivs(p: &Parachute, t: f64, V: f64, x: f64) -> TimeDerivs {
    let c = CDA_derivs(p, t);
    let q = 0.5 * p.rho;
    let F = p.F_D(c[0], V);
    let a = p.accel_of(F);
    let dF = q * (c[1] * V * V + 2.0 * c[0] * V * a);
    let da = -dF / p.m;
    let d2F = q * (c[2] * V * V + 4.0 * c[1] * V * a + 2.0 * c[0] * (a * a + V * da));
    TimeDerivs {
        V: [V, a, da],
        x: [x, V, a],
        F_D: [F, dF, d2F],
        CDA: c,
    }
}

/// Partial derivatives of (CDA)(t) at fixed t with respect to m and V0 \[m2/kg, m2/(m/s)\].
/// `sized`: D0 comes from Eq. 8 (so (CDA)0 ∝ m and t_f ∝ sqrt(m)); otherwise D0 is given.
#[allow(non_snake_case)]
pub fn dCDA_dparams(p: &Parachute, t: f64, sized: bool) -> (f64, f64) {
    let (dCDA0_dm, dtf_dm) = if sized {
        (p.CDA0 / p.m, 0.5 * p.t_f / p.m)
    } else {
        (0.0, 0.0)
    };
    let dtf_dV0 = -p.t_f / p.V0;
    if t >= p.t_f {
        return (dCDA0_dm, 0.0);
    }
    let r = t.max(0.0) / p.t_f;
    // CDA = CDA_i + (CDA0 - CDA_i)·r^beta, r = t/t_f
    let dCDA_dCDA0 = ratio_pow(r, p.beta);
    let dCDA_dtf = if r == 0.0 {
        0.0
    } else {
        -(p.CDA0 - p.CDA_i) * p.beta * ratio_pow(r, p.beta) / p.t_f
    };
    (
        dCDA_dCDA0 * dCDA0_dm + dCDA_dtf * dtf_dm,
        dCDA_dtf * dtf_dV0,
    )
}

/// ∂(CDA)/∂m and ∂(CDA)/∂V0 \[m2/kg, m2/(m/s)\] at `tau` \[s\] since line stretch, for a
/// reefed opening whose started stages are `laws` (in order; the last is in progress), at
/// fixed states and with the airspeed each stage started with held (a state of the past):
/// stage k's law is Eq. 3 from the area A_k it found to its target over n_k·D0/V(t_k), and
/// A_k is the law of stage k - 1 at the cut, so the sensitivities chain through the cuts:
/// ∂CDA/∂p = (∂CDA/∂p at fixed A_k) + (1 - r^beta_k)·∂A_k/∂p. Only the first stage's
/// filling time depends on V0. With one law this is [`dCDA_dparams`].
#[allow(non_snake_case)]
pub fn staged_dCDA_dparams(p: &Parachute, laws: &[StageLaw], tau: f64, sized: bool) -> (f64, f64) {
    let Some((now, before)) = laws.split_last() else {
        return (0.0, 0.0);
    };
    if before.is_empty() {
        return dCDA_dparams(&p.stage_view(now), tau - now.start, sized);
    }
    let mut dA = (0.0, 0.0);
    for (k, law) in before.iter().enumerate() {
        dA = chained(p, law, law.end, sized, k == 0, dA);
    }
    chained(p, now, tau, sized, false, dA)
}

/// One stage's ∂(CDA)/∂(m, V0) at `tau` \[s\] since line stretch, given those of the area it
/// started from, `dA`; `first`: the stage whose filling time has V0 in it.
#[allow(non_snake_case)]
fn chained(
    p: &Parachute,
    law: &StageLaw,
    tau: f64,
    sized: bool,
    first: bool,
    dA: (f64, f64),
) -> (f64, f64) {
    let view = p.stage_view(law);
    let local = tau - law.start;
    let (dm, dV0) = dCDA_dparams(&view, local, sized);
    let dV0 = if first { dV0 } else { 0.0 };
    let held = if local >= view.t_f {
        0.0
    } else {
        1.0 - ratio_pow(local.max(0.0) / view.t_f, view.beta)
    };
    (dm + held * dA.0, dV0 + held * dA.1)
}

/// The opening-shock event indicator at `t` \[s\] since line stretch, for an importer's
/// root-finding: dF_D/dt = ½·rho·(CDA'·V² + 2·CDA·V·a) of the filling law, scaled to O(1)
/// by ½·rho·(CDA)0·V0²/t_f. Its + to - crossings during filling are the peaks of F_D.
///
/// - The filling law's derivative is taken at min(t, t_f) from the left, so the indicator
///   is continuous up to t_f and the kink of F_D at t_f is no crossing (the caller freezes
///   the indicator from t_f on: F_D has no maximum once the canopy is full).
/// - It never sits at zero where nothing is to be found: at t = 0 with (CDA)_i = 0 and
///   beta > 1, dF_D/dt is 0, so the indicator is divided by the positive (t/t_f)^(beta-1),
///   which keeps its sign and roots and starts it at beta; where dF_D/dt is infinite
///   (t = 0, beta < 1) it is +1 (F_D rises from line stretch).
#[allow(non_snake_case)]
pub fn shock_indicator(p: &Parachute, t: f64, V: f64) -> f64 {
    let t = t.clamp(0.0, p.t_f);
    let a = p.accel(t, V);
    if p.CDA_i == 0.0 && p.beta > 1.0 {
        return (p.beta * V * V + 2.0 * t * V * a) / (p.V0 * p.V0);
    }
    let dCDA = p.dCDA_dt(t, Side::Left);
    let dF = 0.5 * p.rho * (dCDA * V * V + 2.0 * p.CDA(t) * V * a);
    let z = dF / (0.5 * p.rho * p.CDA0 * p.V0 * p.V0 / p.t_f);
    if z.is_finite() {
        z
    } else {
        1.0
    }
}

/// What a directional derivative is taken with respect to (at fixed states).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Known {
    V,
    X,
    M,
    V0,
}

/// Partial derivatives of the outputs with respect to one [`Known`], at fixed states
/// (chain rule through Eq. 3-6; for m and V0 through Eq. 2 and, if `sized`, Eq. 8).
#[allow(non_snake_case)]
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Partials {
    pub V: f64,
    pub x: f64,
    pub CDA: f64,
    pub F_D: f64,
    /// of a = dV/dt (and of der(V)).
    pub a: f64,
    pub F_max: f64,
    pub a_max_g: f64,
}

/// The values at one instant that [`partials`] needs.
#[allow(non_snake_case)]
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct At {
    pub V: f64,
    pub CDA: f64,
    pub F_D: f64,
    /// The running maximum of F_D \[N\].
    pub F_max: f64,
}

/// ∂(outputs)/∂known at `at`, for the drag area's sensitivities to m and V0 `dCDA_dparams`
/// ([`dCDA_dparams`], or [`staged_dCDA_dparams`] for a reefed opening).
#[allow(non_snake_case)]
pub fn partials(p: &Parachute, at: &At, dCDA_dparams: (f64, f64), known: Known) -> Partials {
    let (dCDA_dm, dCDA_dV0) = dCDA_dparams;
    let half_rho_V2 = 0.5 * p.rho * at.V * at.V;
    let (dCDA, dF) = match known {
        Known::V => (0.0, p.rho * at.CDA * at.V),
        Known::X => (0.0, 0.0),
        Known::M => (dCDA_dm, half_rho_V2 * dCDA_dm),
        Known::V0 => (dCDA_dV0, half_rho_V2 * dCDA_dV0),
    };
    // a = g - F_D/m and a_max_g = F_max/(m g) - 1 also depend on m explicitly
    let explicit_m = |f: f64| if known == Known::M { f } else { 0.0 };
    let at_max = if at.F_D >= at.F_max { 1.0 } else { 0.0 };
    Partials {
        V: if known == Known::V { 1.0 } else { 0.0 },
        x: if known == Known::X { 1.0 } else { 0.0 },
        CDA: dCDA,
        F_D: dF,
        a: -dF / p.m + explicit_m(at.F_D / (p.m * p.m)),
        F_max: at_max * dF,
        a_max_g: at_max * dF / (p.m * p.g) - explicit_m(at.F_max / (p.m * p.m * p.g)),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::Inputs;

    fn p(i: Inputs) -> Parachute {
        Parachute::new(&i).unwrap()
    }

    /// (beta, (CDA)_i \[m2\]): Eq. 3's linear, quadratic and general powers (above and below
    /// 1), with and without an initial drag area.
    const CASES: [(Option<f64>, f64); 4] = [
        (None, 0.0),
        (Some(2.0), 0.0),
        (Some(2.7), 0.3),
        (Some(0.6), 0.2),
    ];

    #[test]
    fn cda_derivatives_match_differences() {
        for beta in [1.0, 2.0, 2.7] {
            let p = p(Inputs {
                beta: Some(beta),
                CDA_i: 0.3,
                ..Inputs::default()
            });
            let t = 0.37 * p.t_f;
            let h = 1e-5 * p.t_f;
            let c = CDA_derivs(&p, t);
            let d1 = (p.CDA(t + h) - p.CDA(t - h)) / (2.0 * h);
            let d2 = (p.CDA(t + h) - 2.0 * p.CDA(t) + p.CDA(t - h)) / (h * h);
            assert!((c[1] - d1).abs() < 1e-8 * d1.abs().max(1.0), "{beta}");
            assert!((c[2] - d2).abs() < 1e-4 * d2.abs().max(1.0), "{beta}");
        }
    }

    #[test]
    fn parameter_partials_match_differences() {
        // beta = 1 (canopy 3) hides a factor beta, and CDA_i = 0 the difference CDA0 - CDA_i;
        // beta = 2.7 takes the general power
        for (sized, beta, CDA_i) in [
            (true, None, 0.0),
            (false, None, 0.0),
            (true, Some(2.7), 0.3),
            (false, Some(2.7), 0.3),
        ] {
            let base = Inputs {
                D0: (!sized).then_some(7.4),
                beta,
                CDA_i,
                ..Inputs::default()
            };
            let pp = p(base);
            for t in [0.3 * pp.t_f, 0.9 * pp.t_f, 2.0 * pp.t_f] {
                let (dm, dv) = dCDA_dparams(&pp, t, sized);
                let e = 1e-6;
                let f = |m: f64, V0: f64| p(Inputs { m, V0, ..base }).CDA(t);
                let fm = (f(100.0 * (1.0 + e), 100.0) - f(100.0 * (1.0 - e), 100.0)) / (200.0 * e);
                let fv = (f(100.0, 100.0 * (1.0 + e)) - f(100.0, 100.0 * (1.0 - e))) / (200.0 * e);
                assert!(
                    (dm - fm).abs() < 1e-6 * fm.abs().max(1e-3),
                    "{sized} {t} {dm} {fm}"
                );
                assert!(
                    (dv - fv).abs() < 1e-6 * fv.abs().max(1e-3),
                    "{sized} {t} {dv} {fv}"
                );
            }
        }
    }

    /// The staged sensitivities are the difference quotients of the staged law rebuilt for
    /// m ± e and V0 ± e with each stage's airspeed at its start held: through filled and
    /// skipped stages into the last, sized or not. Stage 1 fills when cut at 1.5 s (t_f,1 is
    /// about 0.3 s) and is skipped when cut at 0.15 s, which carries V0 into the later
    /// stages' areas; stage 2 (t_f,2 about 0.5 s) is always cut while filling.
    #[test]
    fn staged_parameter_partials_match_differences() {
        use crate::reefing::{Overshoot, ReefInput, Reefing};
        let stage = |ratio, time| ReefInput {
            ratio,
            time,
            n: Some(4.0),
            beta: Some(2.0),
            over: Overshoot::NONE,
        };
        // the airspeeds each stage starts with, held
        let V = [100.0, 60.0, 40.0];
        let mut carried = 0;
        for (sized, cut) in [(true, 1.5), (false, 1.5), (true, 0.15), (false, 0.15)] {
            let reefing = Reefing {
                stages: 2,
                reef: [stage(0.1, cut), stage(0.4, cut + 0.3), stage(0.9, 9.0)],
                full: Overshoot::NONE,
            };
            let base = Inputs {
                D0: (!sized).then_some(7.4),
                reefing,
                ..Inputs::default()
            };
            let laws = |m: f64, V0: f64| {
                let pp = p(Inputs { m, V0, ..base });
                let mut V = V;
                V[0] = V0;
                let mut laws: Vec<StageLaw> = Vec::new();
                let mut A = pp.CDA_i;
                for (k, &Vk) in V.iter().enumerate() {
                    let law = pp.stage_law(k, A, Vk).unwrap();
                    A = law.CDA(law.end);
                    laws.push(law);
                }
                (pp, laws)
            };
            let (pp, ls) = laws(100.0, 100.0);
            assert_eq!(
                (ls[0].fills(), ls[1].fills()),
                (cut == 1.5, false),
                "{ls:?}"
            );
            for (k, tau) in [(0, 0.3), (0, 0.9), (1, 0.1), (2, 0.2), (2, 6.0)] {
                let tau = if k == 0 {
                    tau * ls[0].t_f
                } else {
                    ls[k].start + tau
                };
                let (dm, dv) = staged_dCDA_dparams(&pp, &ls[..=k], tau, sized);
                let e = 1e-6;
                let f = |m: f64, V0: f64| laws(m, V0).1[k].CDA(tau);
                let fm = (f(100.0 * (1.0 + e), 100.0) - f(100.0 * (1.0 - e), 100.0)) / (200.0 * e);
                let fv = (f(100.0, 100.0 * (1.0 + e)) - f(100.0, 100.0 * (1.0 - e))) / (200.0 * e);
                let what = format!("sized {sized}, stage {k}, tau {tau}");
                if k > 0 && dv != 0.0 {
                    carried += 1;
                }
                assert!(
                    (dm - fm).abs() < 1e-6 * fm.abs().max(1e-3),
                    "{what}: {dm} {fm}"
                );
                assert!(
                    (dv - fv).abs() < 1e-6 * fv.abs().max(1e-3),
                    "{what}: {dv} {fv}"
                );
            }
        }
        assert!(
            carried >= 4,
            "V0 reaches the later stages through a skipped one"
        );
    }

    /// The second time derivatives are the first ones differentiated along the solution:
    /// the central difference of the analytic dV/dt and dF_D/dt over ±h on the integrated
    /// trajectory converges to them at order 2. The test asks for an observed order >= 1.7
    /// between h = 1e-4·t_f and 1e-5·t_f: the errors are about 1e-7 and 1e-9 of the
    /// derivative's scale there, so rounding (about 1e-11 at the small h: eps times the
    /// terms, over h) and the h⁴ term move the observed order by less than 0.01. A wrong
    /// second derivative leaves an error that does not shrink with h (order about 0).
    #[test]
    fn second_time_derivatives_are_the_first_ones_differentiated() {
        use crate::trajectory::{Trajectory, DEFAULT_RTOL};
        for (beta, CDA_i) in CASES {
            let p = p(Inputs {
                beta,
                CDA_i,
                ..Inputs::default()
            });
            let tr = Trajectory::new(p, DEFAULT_RTOL).unwrap();
            let d = |t: f64| {
                let s = tr.sample(t, &mut 0);
                time_derivs(&p, t, s.V, s.x)
            };
            // |analytic second derivative - central difference of the first| of V and F_D
            let errors = |t: f64, h: f64| {
                let (lo, mid, hi) = (d(t - h), d(t), d(t + h));
                let err = |lo: [f64; 3], mid: [f64; 3], hi: [f64; 3]| {
                    (mid[2] - (hi[1] - lo[1]) / (2.0 * h)).abs()
                };
                [err(lo.V, mid.V, hi.V), err(lo.F_D, mid.F_D, hi.F_D)]
            };
            for t in [0.3 * p.t_f, 0.8 * p.t_f, 1.5 * p.t_f] {
                let (big, small) = (errors(t, 1e-4 * p.t_f), errors(t, 1e-5 * p.t_f));
                for k in 0..2 {
                    let order = (big[k] / small[k]).log10();
                    assert!(order >= 1.7, "{beta:?} t = {t}, output {k}: order {order}");
                }
                let mid = d(t);
                assert_eq!(mid.x[1], mid.V[0]);
                assert_eq!(mid.x[2], mid.V[1]);
            }
        }
    }

    /// The event indicator is what its doc says: dF_D/dt over ½·rho·(CDA)0·V0²/t_f, divided
    /// by (t/t_f)^(beta-1) where (CDA)_i = 0 and beta > 1, and it starts at beta, 1 or +1,
    /// never at 0. dF_D/dt comes from `time_derivs` (the left and right limits agree before
    /// t_f). The two arrangements of one formula differ by rounding: a few ulps of the
    /// O(1) terms, so 1e-12 absolute.
    #[test]
    fn the_shock_indicator_is_the_scaled_dfd_dt() {
        for (beta, CDA_i) in CASES {
            let p = p(Inputs {
                beta,
                CDA_i,
                ..Inputs::default()
            });
            let divided = CDA_i == 0.0 && p.beta > 1.0;
            for (t, V) in [
                (0.3 * p.t_f, 80.0),
                (0.7 * p.t_f, 40.0),
                (0.7 * p.t_f, 15.0),
            ] {
                let dF = time_derivs(&p, t, V, 0.0).F_D[1];
                let mut z = dF / (0.5 * p.rho * p.CDA0 * p.V0 * p.V0 / p.t_f);
                if divided {
                    z /= (t / p.t_f).powf(p.beta - 1.0);
                }
                let got = shock_indicator(&p, t, V);
                assert!(
                    (got - z).abs() < 1e-12,
                    "{beta:?} {CDA_i} {t} {V}: {got} vs {z}"
                );
            }
        }
        let at_zero = |beta: f64| {
            let p = p(Inputs {
                beta: Some(beta),
                ..Inputs::default()
            });
            shock_indicator(&p, 0.0, p.V0)
        };
        // beta where dF_D/dt is 0 at t = 0, the scaled (CDA)0/t_f·V0² at beta = 1, +1 for +∞
        assert_eq!(at_zero(2.0), 2.0);
        assert_eq!(at_zero(2.7), 2.7);
        assert!((at_zero(1.0) - 1.0).abs() <= 2.0 * f64::EPSILON); // through Eq. 3's general form
        assert_eq!(at_zero(0.6), 1.0);
    }
}
