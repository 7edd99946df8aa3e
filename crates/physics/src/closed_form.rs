//! Closed-form solution of Eq. 5 once the drag area is constant (t >= t_f).
//!
//! With k = ½·rho·(CDA)0/m, V_t = sqrt(g/k) and tau = V_t/g, Eq. 5 reads
//! dV/dt = g·(1 - V²/V_t²). With s = t - t_f and V(t_f) = V_f:
//! - V_f > V_t: V = V_t·coth(s/tau + b), b = atanh(V_t/V_f), x = x_f + V_t·tau·ln(sinh(s/tau + b)/sinh(b));
//! - V_f < V_t: V = V_t·tanh(s/tau + b), b = atanh(V_f/V_t), x = x_f + V_t·tau·ln(cosh(s/tau + b)/cosh(b));
//! - V_f = V_t: V = V_t, x = x_f + V_t·s.
//!
//! The logarithms are evaluated as (a - b) + ln(1 ∓ e^(-2a)) - ln(1 ∓ e^(-2b)), which neither
//! overflows for long times nor loses digits near V_t. One evaluation costs one exponential and
//! one `ln`: with E = e^(-2a) - 1 (from `exp`, or `exp_m1` near a = 0), coth a = (2 + E)/(-E), tanh a = (-E)/(2 + E),
//! 1 - e^(-2a) = -E and 1 + e^(-2a) = 2 + E; the b terms are constants.

/// atanh(r) for 0 <= r < 1, written so that r close to 1 keeps its digits when `one_minus_r`
/// is exact (computed as a difference of velocities, not as 1 - r).
fn atanh_split(r: f64, one_minus_r: f64) -> f64 {
    if r < 0.5 {
        0.5 * (r.ln_1p() - (-r).ln_1p())
    } else {
        0.5 * ((1.0 + r) / one_minus_r).ln()
    }
}

#[derive(Clone, Copy, Debug, PartialEq)]
enum Branch {
    /// V_f > V_t: decelerating towards V_t (coth).
    Above,
    /// V_f < V_t: accelerating towards V_t (tanh).
    Below,
    /// V_f = V_t.
    Terminal,
}

/// The descent under the full drag area from (t0, V_f, x_f).
#[allow(non_snake_case)]
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ConstantDragDescent {
    /// Start of the closed form \[s\] (t_f).
    pub t0: f64,
    /// Velocity at t0 \[m/s\].
    pub V_f: f64,
    /// Distance at t0 \[m\].
    pub x_f: f64,
    /// Terminal velocity \[m/s\].
    pub V_t: f64,
    /// Time scale tau = V_t/g \[s\].
    pub tau: f64,
    /// 1/tau \[1/s\].
    inv_tau: f64,
    b: f64,
    /// ln(1 ∓ e^(-2b)), the constant part of x.
    ln_b: f64,
    branch: Branch,
}

/// Velocity \[m/s\] and distance \[m\] at one instant.
#[allow(non_snake_case)]
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct VX {
    pub V: f64,
    pub x: f64,
}

#[allow(non_snake_case)]
impl ConstantDragDescent {
    /// The closed form through (`t0`, `V_f`, `x_f`) with terminal velocity `V_t` \[m/s\] under
    /// gravity `g` \[m/s2\]. `V_f` and `V_t` must be > 0.
    pub fn new(t0: f64, V_f: f64, x_f: f64, V_t: f64, g: f64) -> Self {
        let (branch, b) = if V_f > V_t {
            (Branch::Above, atanh_split(V_t / V_f, (V_f - V_t) / V_f))
        } else if V_f < V_t {
            (Branch::Below, atanh_split(V_f / V_t, (V_t - V_f) / V_t))
        } else {
            (Branch::Terminal, 0.0)
        };
        let e_b = (-2.0 * b).exp_m1();
        let ln_b = match branch {
            Branch::Above => (-e_b).ln(),
            Branch::Below => (2.0 + e_b).ln(),
            Branch::Terminal => 0.0,
        };
        ConstantDragDescent {
            t0,
            V_f,
            x_f,
            V_t,
            tau: V_t / g,
            inv_tau: g / V_t,
            b,
            ln_b,
            branch,
        }
    }

    /// Velocity and distance at `t` >= t0 (exactly (V_f, x_f) at t0).
    #[inline]
    pub fn at(&self, t: f64) -> VX {
        let s = t - self.t0;
        if s == 0.0 {
            return VX {
                V: self.V_f,
                x: self.x_f,
            };
        }
        let u = s * self.inv_tau;
        let scale = self.V_t * self.tau;
        // E = e^(-2a) - 1, a = u + b. For 2a > 0.7 > ln 2, e^(-2a) < 1/2 and the subtraction
        // loses no digits, so the cheaper `exp` serves; near a = 0 `exp_m1` keeps them.
        let two_a = 2.0 * (u + self.b);
        // e = e^(-2a). Once e < 1e-4, ln(1 ∓ e) is its series to e³ (the next term, e⁴/4,
        // is below 2.5e-17 of the u it is added to), which spares the logarithm for most of
        // the steady descent; once 2a > 40, e is below half an ulp of 1 and V = V_t exactly.
        if two_a > 40.0 {
            return VX {
                V: self.V_t,
                x: self.x_f + scale * (u - self.ln_b),
            };
        }
        let (e, E) = if two_a > 0.7 {
            let e = (-two_a).exp();
            (e, e - 1.0)
        } else {
            let E = (-two_a).exp_m1();
            (1.0 + E, E)
        };
        let small = e < 1e-4;
        let (V, dx) = match self.branch {
            // V = V_t coth a; ln(sinh a / sinh b) = u + ln(1 - e^-2a) - ln(1 - e^-2b)
            Branch::Above => {
                let ln = if small {
                    -e * (1.0 + e * (0.5 + e / 3.0))
                } else {
                    (-E).ln()
                };
                (self.V_t * (2.0 + E) / -E, u + ln - self.ln_b)
            }
            // V = V_t tanh a; ln(cosh a / cosh b) = u + ln(1 + e^-2a) - ln(1 + e^-2b)
            Branch::Below => {
                let ln = if small {
                    e * (1.0 - e * (0.5 - e / 3.0))
                } else {
                    (2.0 + E).ln()
                };
                (self.V_t * -E / (2.0 + E), u + ln - self.ln_b)
            }
            Branch::Terminal => (self.V_t, u),
        };
        VX {
            V,
            x: self.x_f + scale * dx,
        }
    }

    /// The first instant t >= t0 at which |V/V_t - 1| <= SF - 1 (SF > 1), exactly.
    pub fn steady_time(&self, SF: f64) -> f64 {
        let target = match self.branch {
            Branch::Terminal => return self.t0,
            // V/V_t = coth(a) <= SF  <=>  a >= atanh(1/SF)
            Branch::Above => atanh_split(1.0 / SF, (SF - 1.0) / SF),
            // V/V_t = tanh(a) >= 2 - SF  <=>  a >= atanh(2 - SF)
            Branch::Below => {
                if SF >= 2.0 {
                    return self.t0;
                }
                atanh_split(2.0 - SF, SF - 1.0)
            }
        };
        if self.b >= target {
            self.t0
        } else {
            self.t0 + self.tau * (target - self.b)
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn close_to_a_0_the_closed_form_keeps_its_digits() {
        // V_f = 1e5·V_t: b = atanh(1e-5), and a short time later a = u + b ≈ 1.1e-5, where
        // e^(-2a) - 1 taken as a difference would keep only 11 digits (errors of 5e-12).
        // Against the textbook form with std's atanh, tanh, sinh and ln: V within a few
        // roundings of 1.1e-16 each; x = scale·(u + ln(-E) - ln_b) subtracts two logarithms
        // near -10.7 to get 0.095, so one ulp of theirs (1.8e-15) is 2e-14 of x.
        let (V_t, g) = (10.0, 9.81);
        let c = ConstantDragDescent::new(0.0, 1e5 * V_t, 0.0, V_t, g);
        let tau = V_t / g;
        for u in [1e-6, 3e-6] {
            let (b, a) = ((1e-5f64).atanh(), u + (1e-5f64).atanh());
            let got = c.at(u * tau);
            let V = V_t / a.tanh();
            let x = V_t * tau * (a.sinh() / b.sinh()).ln();
            assert!((got.V / V - 1.0).abs() < 1e-14, "u {u}: V {} vs {V}", got.V);
            assert!((got.x / x - 1.0).abs() < 1e-12, "u {u}: x {} vs {x}", got.x);
        }
    }

    #[test]
    fn atanh_split_keeps_the_digits_of_a_small_ratio() {
        // atanh r = r + r³/3 + ..., so for r = 1e-10 it is r to 1e-20 relative; ln((1 + r)/(1 - r))
        // would lose about 6 digits there (a logarithm of a number within 2e-10 of 1). The
        // bound: two ln_1p and their difference, each within half an ulp of the result.
        for r in [1e-10f64, 3e-7, 1e-3] {
            let series = r + r * r * r / 3.0 + r.powi(5) / 5.0;
            let got = atanh_split(r, 1.0 - r);
            let bound = 2.0 * f64::EPSILON * series;
            assert!((got - series).abs() <= bound, "r {r}: {got} vs {series}");
        }
    }

    fn check_ode(c: &ConstantDragDescent, g: f64, t: f64) {
        // dV/dt = g (1 - V²/V_t²) and dx/dt = V, by central differences.
        let h = 1e-5 * c.tau;
        let (p, m) = (c.at(t + h), c.at(t - h));
        let v = c.at(t).V;
        let dv = (p.V - m.V) / (2.0 * h);
        let dx = (p.x - m.x) / (2.0 * h);
        assert!((dv - g * (1.0 - (v / c.V_t).powi(2))).abs() < 1e-6 * g);
        assert!((dx - v).abs() < 1e-8 * v);
    }

    #[test]
    fn satisfies_the_ode_on_both_branches() {
        for V_f in [100.0, 10.5, 9.5, 1.0] {
            let c = ConstantDragDescent::new(0.4, V_f, 30.0, 10.0, 9.81);
            assert_eq!(c.at(0.4), VX { V: V_f, x: 30.0 });
            for t in [0.5, 1.0, 3.0] {
                check_ode(&c, 9.81, t);
            }
        }
    }

    #[test]
    fn the_series_and_the_cut_off_agree_with_the_logarithms() {
        // across e = 1e-4 (the series) and 2a = 40 (V = V_t): x as the direct formula gives it
        for V_f in [60.0, 2.0] {
            let c = ConstantDragDescent::new(0.0, V_f, 0.0, 10.0, 9.81);
            let direct = |t: f64| {
                let u = t / c.tau;
                let a = u + c.b;
                let f = |z: f64| match c.branch {
                    Branch::Above => (-(-2.0 * z).exp_m1()).ln(),
                    _ => (-2.0 * z).exp().ln_1p(),
                };
                c.V_t * c.tau * (u + f(a) - f(c.b))
            };
            for a in [4.0, 4.6, 4.62, 5.0, 8.0, 19.9, 20.1, 30.0] {
                let t = (a - c.b) * c.tau;
                let x = c.at(t).x;
                assert!(
                    (x - direct(t)).abs() <= 4.0 * f64::EPSILON * x,
                    "{V_f} a {a}"
                );
            }
        }
    }

    #[test]
    fn long_times_stay_finite_and_linear() {
        let c = ConstantDragDescent::new(0.0, 50.0, 0.0, 10.0, 9.81);
        let a = c.at(1e6);
        let b = c.at(1e6 + 1.0);
        assert_eq!(a.V, 10.0);
        assert!((b.x - a.x - 10.0).abs() < 1e-6);
        let c = ConstantDragDescent::new(0.0, 2.0, 0.0, 10.0, 9.81);
        assert!(c.at(1e6).x.is_finite());
    }

    #[test]
    fn steady_time_is_where_v_hits_the_band() {
        let c = ConstantDragDescent::new(0.4, 60.0, 0.0, 10.0, 9.81);
        let ts = c.steady_time(1.01);
        assert!((c.at(ts).V / 10.0 - 1.01).abs() < 1e-13);
        let c = ConstantDragDescent::new(0.4, 2.0, 0.0, 10.0, 9.81);
        let ts = c.steady_time(1.01);
        assert!((c.at(ts).V / 10.0 - 0.99).abs() < 1e-13);
        // already inside the band at t0
        let c = ConstantDragDescent::new(0.4, 10.05, 0.0, 10.0, 9.81);
        assert_eq!(c.steady_time(1.01), 0.4);
    }
}
