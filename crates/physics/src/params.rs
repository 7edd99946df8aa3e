//! Parameters of one descent and the quantities derived from them (Eqs. 2, 3 and 8).

use super::canopy::Canopy;
use super::filling::{filling_CDA, ratio_pow, Power, Side};
use super::reefing::{Reefing, StageLaw, Stages};
use super::rules::{non_negative, positive, steady_factor, ParamError};
use std::f64::consts::PI;

/// What the user chooses. Every value is SI. The `Option` overrides replace the
/// canopy's Table 1 values (a custom or reefed canopy); `None` keeps Table 1.
#[allow(non_snake_case)]
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Inputs {
    /// Table 1 number of the canopy type, 1..=16.
    pub canopy: i32,
    /// Total recovery mass m \[kg\].
    pub m: f64,
    /// Velocity at line stretch V0 \[m/s\] (Eq. 7).
    pub V0: f64,
    /// Design steady descent velocity V_s \[m/s\], used by Eq. 8 to size D0.
    pub V_s: f64,
    /// Air density rho \[kg/m3\].
    pub rho: f64,
    /// Gravity acceleration g \[m/s2\].
    pub g: f64,
    /// Steady factor SF \[1\]: steady once |V/V_t - 1| <= SF - 1.
    pub SF: f64,
    /// Nominal diameter D0 \[m\] given by the user instead of Eq. 8.
    pub D0: Option<f64>,
    /// Drag coefficient CD0 \[1\] instead of the middle of Table 1's range.
    pub CD0: Option<f64>,
    /// Filling parameter n \[1\] instead of Table 1's.
    pub n: Option<f64>,
    /// Inflation exponent beta \[1\] instead of the class's 1 or 2 (0.5 reefed, 6 Doherr).
    pub beta: Option<f64>,
    /// Drag area present at line stretch (CDA)_i \[m2\] (vehicle, pilot chute); 0 in the paper.
    pub CDA_i: f64,
    /// Reefed stages (none in the paper).
    pub reefing: Reefing,
}

impl Default for Inputs {
    /// Table 2's first row: a ribbon canopy, 100 kg, 100 m/s, sized for 10 m/s.
    fn default() -> Self {
        Inputs {
            canopy: 3,
            m: 100.0,
            V0: 100.0,
            V_s: 10.0,
            rho: 1.2,
            g: 9.81,
            SF: 1.01,
            D0: None,
            CD0: None,
            n: None,
            beta: None,
            CDA_i: 0.0,
            reefing: Reefing::default(),
        }
    }
}

/// Eq. 6 divided by m, dV/dt = g - (½·rho/m)·(CDA)(t)·V² \[m/s2\], with its constants folded:
/// the integrator's inner loop evaluates it six times per step, and the two divisions of
/// the plain form (t/t_f and F_D/m) were the longest latencies on its critical path.
#[allow(non_snake_case)]
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Motion {
    g: f64,
    /// ½·rho/m \[1/m\].
    half_rho_over_m: f64,
    CDA_i: f64,
    CDA0: f64,
    /// The inflation exponent beta by its case.
    pub beta: Power,
    t_f: f64,
    /// 1/t_f \[1/s\].
    inv_t_f: f64,
}

#[allow(non_snake_case)]
impl Motion {
    /// (CDA)(t) \[m2\] at `t` \[s\] after line stretch (Eq. 3; (CDA)0 from t_f on).
    #[inline]
    pub fn CDA(&self, t: f64) -> f64 {
        self.CDA_with(t, self.beta)
    }

    /// dV/dt \[m/s2\] at `t` \[s\] and velocity `V` \[m/s\] (Eq. 5 with Eq. 3 and 4).
    #[inline]
    pub fn accel(&self, t: f64, V: f64) -> f64 {
        self.accel_with(t, V, self.beta)
    }

    /// [`Motion::accel`] with beta's case given: called with a constant case (see
    /// `Trajectory`'s `with_rhs!`), the test of the case leaves each evaluation.
    #[inline(always)]
    pub fn accel_with(&self, t: f64, V: f64, beta: Power) -> f64 {
        self.g - self.half_rho_over_m * self.CDA_with(t, beta) * V * V
    }

    #[inline(always)]
    fn CDA_with(&self, t: f64, beta: Power) -> f64 {
        if t >= self.t_f {
            self.CDA0
        } else {
            filling_CDA(self.CDA_i, self.CDA0, t.max(0.0) * self.inv_t_f, beta)
        }
    }
}

/// One fully determined descent: the effective values the equations use.
#[allow(non_snake_case)]
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Parachute {
    /// Total recovery mass m \[kg\].
    pub m: f64,
    /// Velocity at line stretch V0 \[m/s\].
    pub V0: f64,
    /// Air density rho \[kg/m3\].
    pub rho: f64,
    /// Gravity acceleration g \[m/s2\].
    pub g: f64,
    /// Steady factor SF \[1\].
    pub SF: f64,
    /// Effective nominal diameter D0 \[m\] (Eq. 8, or given).
    pub D0: f64,
    /// Effective drag coefficient CD0 \[1\].
    pub CD0: f64,
    /// Effective filling parameter n \[1\].
    pub n: f64,
    /// Effective inflation exponent beta \[1\] (Eq. 3).
    pub beta: f64,
    /// Full drag area (CDA)0 = CD0·pi·D0²/4 \[m2\].
    pub CDA0: f64,
    /// Drag area at line stretch (CDA)_i \[m2\].
    pub CDA_i: f64,
    /// Filling time t_f = n·D0/V0 \[s\] (Eq. 2).
    pub t_f: f64,
    /// Terminal velocity V_t = sqrt(2·m·g/(rho·(CDA)0)) \[m/s\] with the full drag area.
    pub V_t: f64,
    /// Mass ratio R_m = rho·(CDA)0^1.5/m \[1\].
    pub R_m: f64,
    /// The stages the canopy opens through (one without reefing).
    pub stages: Stages,
}

/// Eq. 8: the nominal diameter D0 \[m\] for which the full canopy descends steadily at `V_s`:
/// m·g = ½·rho·CD0·(pi·D0²/4)·V_s².
#[allow(non_snake_case)]
pub fn nominal_diameter(m: f64, g: f64, rho: f64, CD0: f64, V_s: f64) -> f64 {
    (8.0 * m * g / (PI * rho * CD0 * V_s * V_s)).sqrt()
}

/// The canopy chosen: a Table 1 row and the user's overrides of its values (`None` keeps
/// Table 1; see [`Inputs`]).
#[allow(non_snake_case)]
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CanopyChoice {
    /// Table 1 number of the canopy type, 1..=16.
    pub canopy: i32,
    /// Nominal diameter D0 \[m\] instead of Eq. 8.
    pub D0: Option<f64>,
    /// Drag coefficient CD0 \[1\] instead of the middle of Table 1's range.
    pub CD0: Option<f64>,
    /// Filling parameter n \[1\] instead of Table 1's.
    pub n: Option<f64>,
    /// Inflation exponent beta \[1\] instead of the class's.
    pub beta: Option<f64>,
    /// Drag area present at line stretch (CDA)_i \[m2\].
    pub CDA_i: f64,
    /// Reefed stages (none in the paper).
    pub reefing: Reefing,
}

/// A sized canopy: the effective values of Table 1, the overrides and Eq. 8, which do not
/// depend on the velocity at line stretch.
#[allow(non_snake_case)]
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Sizing {
    /// Effective nominal diameter D0 \[m\] (Eq. 8, or given).
    pub D0: f64,
    /// Effective drag coefficient CD0 \[1\].
    pub CD0: f64,
    /// Effective filling parameter n \[1\] (Eq. 2).
    pub n: f64,
    /// Effective inflation exponent beta \[1\] (Eq. 3).
    pub beta: f64,
    /// Full drag area (CDA)0 = CD0·pi·D0²/4 \[m2\].
    pub CDA0: f64,
    /// Drag area at line stretch (CDA)_i \[m2\].
    pub CDA_i: f64,
    /// The stages the canopy opens through (one without reefing).
    pub stages: Stages,
}

#[allow(non_snake_case)]
impl Sizing {
    /// Validates the choice and sizes the canopy by Eq. 8 for mass `m` \[kg\], gravity `g`
    /// \[m/s2\], density `rho` \[kg/m3\] and design steady velocity `V_s` \[m/s\] (all
    /// already checked > 0).
    pub fn new(c: &CanopyChoice, m: f64, g: f64, rho: f64, V_s: f64) -> Result<Sizing, ParamError> {
        let canopy = Canopy::by_no(c.canopy).ok_or(ParamError::UnknownCanopy(c.canopy))?;
        let CD0 = positive("CD0", c.CD0.unwrap_or(canopy.CD0()))?;
        let n = positive("n", c.n.unwrap_or(canopy.n))?;
        let beta = positive("beta", c.beta.unwrap_or(canopy.beta()))?;
        let D0 = match c.D0 {
            Some(d) => positive("D0", d)?,
            None => nominal_diameter(m, g, rho, CD0, V_s),
        };
        let CDA_i = non_negative("CDA_i", c.CDA_i)?;
        let CDA0 = CD0 * PI * D0 * D0 / 4.0;
        if CDA_i > CDA0 {
            return Err(ParamError::InitialDragArea { CDA_i, CDA0 });
        }
        // finite inputs can still overflow or underflow here
        positive("CDA0", CDA0)?;
        let stages = Stages::new(&c.reefing, n, beta, CDA_i, CDA0)?;
        Ok(Sizing {
            D0,
            CD0,
            n,
            beta,
            CDA0,
            CDA_i,
            stages,
        })
    }

    /// Filling time t_f = n·D0/V \[s\] for the airspeed `V` \[m/s\] at line stretch (Eq. 2).
    pub fn t_f(&self, V: f64) -> f64 {
        self.n * self.D0 / V
    }

    /// Drag area (CDA)(t) \[m2\] at `t` \[s\] after line stretch for the filling time `t_f`
    /// \[s\] (Eq. 3, with (CDA)_i): (CDA)_i + ((CDA)0 - (CDA)_i)·(t/t_f)^beta while filling,
    /// (CDA)0 afterwards.
    pub fn CDA(&self, t: f64, t_f: f64) -> f64 {
        if t >= t_f {
            self.CDA0
        } else {
            filling_CDA(
                self.CDA_i,
                self.CDA0,
                t.max(0.0) / t_f,
                Power::of(self.beta),
            )
        }
    }

    /// d(CDA)/dt \[m2/s\] of Eq. 3 at `t` \[s\] for the filling time `t_f` \[s\], with its
    /// one-sided limit at t_f named: the filling law's slope from the left, 0 (a full canopy)
    /// from the right.
    pub fn dCDA_dt(&self, t: f64, t_f: f64, side: Side) -> f64 {
        let filled = match side {
            Side::Left => t > t_f,
            Side::Right => t >= t_f,
        };
        if filled {
            0.0
        } else {
            let r = t.max(0.0) / t_f;
            (self.CDA0 - self.CDA_i) * self.beta / t_f * ratio_pow(r, self.beta - 1.0)
        }
    }
}

impl Inputs {
    /// The inputs of the canopy `c` on a descent with mass `m` \[kg\], velocity at line
    /// stretch `V0` \[m/s\], design steady velocity `V_s` \[m/s\] (Eq. 8), density `rho`
    /// \[kg/m3\], gravity `g` \[m/s2\] and steady factor `SF` \[1\].
    pub fn new(c: &CanopyChoice, m: f64, V0: f64, V_s: f64, rho: f64, g: f64, SF: f64) -> Inputs {
        Inputs {
            canopy: c.canopy,
            m,
            V0,
            V_s,
            rho,
            g,
            SF,
            D0: c.D0,
            CD0: c.CD0,
            n: c.n,
            beta: c.beta,
            CDA_i: c.CDA_i,
            reefing: c.reefing,
        }
    }

    /// The canopy part of the inputs.
    pub fn choice(&self) -> CanopyChoice {
        CanopyChoice {
            canopy: self.canopy,
            D0: self.D0,
            CD0: self.CD0,
            n: self.n,
            beta: self.beta,
            CDA_i: self.CDA_i,
            reefing: self.reefing,
        }
    }
}

#[allow(non_snake_case)]
impl Parachute {
    /// Validates `inputs` and derives the effective descent.
    pub fn new(inputs: &Inputs) -> Result<Parachute, ParamError> {
        if Canopy::by_no(inputs.canopy).is_none() {
            return Err(ParamError::UnknownCanopy(inputs.canopy));
        }
        let m = positive("m", inputs.m)?;
        let V0 = positive("V0", inputs.V0)?;
        let V_s = positive("V_s", inputs.V_s)?;
        let rho = positive("rho", inputs.rho)?;
        let g = positive("g", inputs.g)?;
        let SF = steady_factor(inputs.SF)?;
        let s = Sizing::new(&inputs.choice(), m, g, rho, V_s)?;
        let t_f = s.t_f(V0);
        let V_t = (2.0 * m * g / (rho * s.CDA0)).sqrt();
        let R_m = rho * s.CDA0.powf(1.5) / m;
        for (name, v) in [("t_f", t_f), ("V_t", V_t), ("R_m", R_m)] {
            // Finite inputs can still overflow or underflow here.
            positive(name, v)?;
        }
        Ok(Parachute {
            m,
            V0,
            rho,
            g,
            SF,
            D0: s.D0,
            CD0: s.CD0,
            n: s.n,
            beta: s.beta,
            CDA0: s.CDA0,
            CDA_i: s.CDA_i,
            t_f,
            V_t,
            R_m,
            stages: s.stages,
        })
    }

    /// The sized canopy of this descent.
    pub fn sizing(&self) -> Sizing {
        Sizing {
            D0: self.D0,
            CD0: self.CD0,
            n: self.n,
            beta: self.beta,
            CDA0: self.CDA0,
            CDA_i: self.CDA_i,
            stages: self.stages,
        }
    }

    /// Drag area (CDA)(t) \[m2\] at `t` \[s\] after line stretch (Eq. 3, with (CDA)_i).
    pub fn CDA(&self, t: f64) -> f64 {
        self.sizing().CDA(t, self.t_f)
    }

    /// d(CDA)/dt \[m2/s\] of Eq. 3 at `t` \[s\], one-sided at t_f as `side` says.
    pub fn dCDA_dt(&self, t: f64, side: Side) -> f64 {
        self.sizing().dCDA_dt(t, self.t_f, side)
    }

    /// Stage `law` seen as a canopy of its own, in the time since it started: the area it
    /// starts from as (CDA)_i, its target as (CDA)0, its filling time and exponent as t_f and
    /// beta; V_t stays the full canopy's. Eq. 3 to 6 of the view ([`Parachute::CDA`], the
    /// derivatives, the shock indicator) are then the stage's. The first stage without
    /// reefing is the canopy itself, field for field.
    pub fn stage_view(&self, law: &StageLaw) -> Parachute {
        Parachute {
            CDA_i: law.CDA_start,
            CDA0: law.CDA_target,
            t_f: law.t_f,
            beta: law.beta,
            ..*self
        }
    }

    /// The drag-area law of stage `k` (0 for the first) started with area `CDA_start` \[m2\]
    /// at airspeed `V` \[m/s\] (Eq. 2 with V, Eq. 3), or `None` beyond the last stage.
    pub fn stage_law(&self, k: usize, CDA_start: f64, V: f64) -> Option<StageLaw> {
        let s = self.stages.as_slice().get(k)?;
        Some(StageLaw::new(s, CDA_start, V, self.D0, self.CDA0))
    }

    /// The first stage's law: from (CDA)_i at line stretch, at V0.
    pub fn first_stage(&self) -> StageLaw {
        let s = &self.stages.as_slice()[0];
        StageLaw::new(s, self.CDA_i, self.V0, self.D0, self.CDA0)
    }

    /// Drag force F_D = ½·rho·CDA·V² \[N\] (Eq. 4).
    pub fn F_D(&self, CDA: f64, V: f64) -> f64 {
        0.5 * self.rho * CDA * V * V
    }

    /// The steady criterion: |V/V_t - 1| <= SF - 1 (the paper's "steady" once t >= t_f).
    pub fn is_steady(&self, V: f64) -> bool {
        self.steady_margin(V) >= 0.0
    }

    /// (SF - 1) - |V/V_t - 1| \[1\]: >= 0 exactly when V is steady.
    pub fn steady_margin(&self, V: f64) -> f64 {
        (self.SF - 1.0) - (V / self.V_t - 1.0).abs()
    }

    /// Acceleration dV/dt = g - F_D/m \[m/s2\] (Eq. 5; positive downwards).
    pub fn accel(&self, t: f64, V: f64) -> f64 {
        self.motion().accel(t, V)
    }

    /// Eq. 6 with its constants folded, for evaluating it many times.
    pub fn motion(&self) -> Motion {
        self.motion_of(self.CDA_i, self.CDA0, self.beta, self.t_f)
    }

    /// Eq. 6 for a filling law from `CDA_start` to `CDA_target` \[m2\] with exponent `beta`
    /// over `t_f` \[s\], in the time since it started (one reefed stage, or the whole
    /// opening).
    pub fn motion_of(&self, CDA_start: f64, CDA_target: f64, beta: f64, t_f: f64) -> Motion {
        Motion {
            g: self.g,
            half_rho_over_m: 0.5 * self.rho / self.m,
            CDA_i: CDA_start,
            CDA0: CDA_target,
            beta: Power::of(beta),
            t_f,
            inv_t_f: 1.0 / t_f,
        }
    }

    /// Acceleration dV/dt = g - F_D/m \[m/s2\] for a drag force `F_D` \[N\] (Eq. 5).
    pub fn accel_of(&self, F_D: f64) -> f64 {
        self.g - F_D / self.m
    }

    /// The peak deceleration in multiples of g for a peak drag force `F_max` \[N\]:
    /// F_max/(m·g) - 1 \[1\] (the paper's "maximum acceleration").
    pub fn a_max_g(&self, F_max: f64) -> f64 {
        F_max / (self.m * self.g) - 1.0
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn eq8_sizes_for_the_design_velocity() {
        let p = Parachute::new(&Inputs::default()).unwrap();
        // With Eq. 8 the terminal velocity of the full canopy is V_s.
        assert!((p.V_t - 10.0).abs() < 1e-12);
        let D0 = nominal_diameter(100.0, 9.81, 1.2, 0.38, 10.0);
        assert!((p.D0 - D0).abs() < 1e-15 * D0);
        assert!((p.t_f - 14.0 * D0 / 100.0).abs() < 1e-15);
        // Table 2 prints t_f = 1.039 s for the ribbon canopy; the paper's unprinted rho, g
        // and CD0 leave about 0.3 % (shared facts: within 0.4 %), so 0.5 % is the bound.
        assert!((p.t_f / 1.039 - 1.0).abs() < 5e-3, "t_f = {}", p.t_f);
    }

    #[test]
    fn eq8_filling_time_scales_with_sqrt_mass() {
        let p1 = Parachute::new(&Inputs::default()).unwrap();
        let p2 = Parachute::new(&Inputs {
            m: 1500.0,
            ..Inputs::default()
        })
        .unwrap();
        assert!((p2.t_f / p1.t_f - 15f64.sqrt()).abs() < 1e-14);
    }

    #[test]
    fn overrides_replace_table_1() {
        let p = Parachute::new(&Inputs {
            D0: Some(11.5),
            CD0: Some(0.8),
            n: Some(9.0),
            beta: Some(0.5),
            ..Inputs::default()
        })
        .unwrap();
        assert_eq!((p.D0, p.CD0, p.n, p.beta), (11.5, 0.8, 9.0, 0.5));
        assert!((p.CDA0 - 0.8 * PI * 11.5 * 11.5 / 4.0).abs() < 1e-12);
    }

    #[test]
    fn drag_area_law_is_continuous_at_t_f() {
        let p = Parachute::new(&Inputs {
            CDA_i: 1.0,
            ..Inputs::default()
        })
        .unwrap();
        assert_eq!(p.CDA(0.0), 1.0);
        let below = p.CDA(p.t_f * (1.0 - 1e-15));
        assert!((below - p.CDA0).abs() < 1e-12 * p.CDA0);
        assert_eq!(p.CDA(p.t_f), p.CDA0);
        assert_eq!(p.CDA(2.0 * p.t_f), p.CDA0);
    }

    /// Motion, Eq. 6 with its constants folded, is Eq. 3 to 5 evaluated directly, to the
    /// rounding of the folding (1/t_f and rho/(2m) each rounded once: a few ulp), and (CDA)0
    /// exactly from t_f on, for every canopy with and without an initial drag area.
    #[test]
    fn motion_is_eq_3_to_5_with_the_constants_folded() {
        let close = |a: f64, b: f64, scale: f64| (a - b).abs() <= 8.0 * f64::EPSILON * scale;
        for canopy in 1..=16 {
            for CDA_i in [0.0, 1.0] {
                let p = Parachute::new(&Inputs {
                    canopy,
                    CDA_i,
                    ..Inputs::default()
                })
                .unwrap();
                let m = p.motion();
                for k in 0..=20 {
                    let t = p.t_f * k as f64 / 20.0;
                    let V = p.V0 * (1.0 - 0.04 * k as f64);
                    assert!(close(m.CDA(t), p.CDA(t), p.CDA0), "{canopy} {t}");
                    let direct = p.g - p.F_D(p.CDA(t), V) / p.m;
                    assert!(
                        close(m.accel(t, V), direct, p.g.max(direct.abs())),
                        "{canopy} {t}"
                    );
                }
                assert_eq!(m.CDA(-1.0), p.CDA_i);
                assert_eq!(m.CDA(p.t_f), p.CDA0, "{canopy}");
                assert_eq!(m.CDA(2.0 * p.t_f), p.CDA0);
            }
        }
    }

    #[test]
    fn bad_inputs_are_named() {
        let bad = |i: Inputs| Parachute::new(&i).unwrap_err().to_string();
        let d = Inputs::default();
        assert!(bad(Inputs { m: -1.0, ..d }).contains("m = -1"));
        assert!(bad(Inputs { V0: f64::NAN, ..d }).contains("V0 = NaN"));
        assert!(bad(Inputs { canopy: 17, ..d }).contains("canopy = 17"));
        assert!(bad(Inputs { SF: 1.0, ..d }).contains("SF"));
        assert!(bad(Inputs {
            beta: Some(0.0),
            ..d
        })
        .contains("beta"));
        assert!(bad(Inputs { CDA_i: 1e9, ..d }).contains("exceeds"));
        assert!(bad(Inputs {
            rho: f64::INFINITY,
            ..d
        })
        .contains("rho"));
        // CDA_i may be 0 but neither negative nor infinite
        for CDA_i in [-1e-3, f64::INFINITY, f64::NAN] {
            assert!(bad(Inputs { CDA_i, ..d }).contains("CDA_i"), "{CDA_i}");
        }
        assert!(Parachute::new(&Inputs { CDA_i: 0.0, ..d }).is_ok());
    }

    #[test]
    fn the_slope_at_t_f_is_one_sided_as_named() {
        let p = Parachute::new(&Inputs::default()).unwrap();
        // beta = 1: the filling law's slope is (CDA)0/t_f up to t_f, from the left
        let slope = p.CDA0 / p.t_f;
        assert!((p.dCDA_dt(p.t_f, Side::Left) / slope - 1.0).abs() < 1e-15);
        assert_eq!(p.dCDA_dt(p.t_f, Side::Right), 0.0);
        let after = p.t_f * (1.0 + 1e-12);
        assert_eq!(p.dCDA_dt(after, Side::Left), 0.0);
        assert_eq!(p.dCDA_dt(after, Side::Right), 0.0);
        let before = p.t_f * (1.0 - 1e-12);
        assert!((p.dCDA_dt(before, Side::Right) / slope - 1.0).abs() < 1e-15);
    }
}
