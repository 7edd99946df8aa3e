//! The canopy as a force element (ParachuteForce.fmu): the vehicle's air-relative velocity
//! v and the air density rho go in, the drag force F = -½·rho·(CDA)(t)·|v|·v comes out
//! (Eq. 4 with the direction of v), where (CDA)(t) follows Eq. 3 from line stretch on and
//! t_f = n·D0/|v(t_ls)| (Eq. 2). Before line stretch the canopy is stowed and pulls nothing.
//! Line stretch needs airflow: while the airspeed is zero the canopy stays stowed (Eq. 2
//! would give an infinite filling time), and it stretches at the first instant with
//! airspeed.
//!
//! The element never integrates anything: it is exact along the input path it is given.
//! Over a communication step the inputs are held or follow straight lines
//! ([`InputPath`]); the running maximum of the drag force over that path is found with the
//! end of filling as a breakpoint and every interior peak located by bisection on
//! dF_D/dt.

use super::params::{positive, ParamError, Side, Sizing};
use std::fmt;

/// Bisection halvings that locate an interior peak: 2^-64 of a sub-interval is below the
/// spacing of doubles, so the loop ends when the bracket stops shrinking.
const MAX_HALVINGS: usize = 64;

/// Sub-intervals whose ends bracket the sign changes of dF_D/dt over one step: two peaks
/// closer than 1/16 of a step (a dip of F_D shallower than the inputs' curvature can make
/// within it) would be taken as one.
const BRACKETS: usize = 16;

/// The share by which F_D must exceed the recorded F_max to be a new maximum. F_D is computed
/// to a few ulps, and a held input that a master reads back through its own interpolation
/// (fmpy's of a constant CSV column) moves by an ulp: on the plateau of a full canopy such a
/// rise would move t_O by seconds. F_max is the running maximum to this share, and t_O the
/// instant it was reached.
pub const RISE: f64 = 1e-12;

/// Why the element cannot go on.
#[derive(Clone, Debug, PartialEq)]
pub enum ForceError {
    /// A derived value overflowed or underflowed.
    Param(ParamError),
    /// The density along the input path became negative.
    NegativeDensity { t: f64, rho: f64 },
}

impl fmt::Display for ForceError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ForceError::Param(e) => e.fmt(f),
            ForceError::NegativeDensity { t, rho } => write!(
                f,
                "the density input reaches rho = {rho} kg/m3 < 0 at t = {t} s along its derivative"
            ),
        }
    }
}

impl std::error::Error for ForceError {}

/// The inputs over one communication step from `t0`: v(t) = v + dv·(t - t0) \[m/s\] and
/// rho(t) = rho + drho·(t - t0) \[kg/m3\] (first-order input derivatives; zero slopes hold
/// the inputs).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct InputPath {
    pub t0: f64,
    pub v: [f64; 3],
    pub dv: [f64; 3],
    pub rho: f64,
    pub drho: f64,
}

impl InputPath {
    /// Inputs held at `v` and `rho` from `t0`.
    pub fn held(t0: f64, v: [f64; 3], rho: f64) -> InputPath {
        InputPath {
            t0,
            v,
            dv: [0.0; 3],
            rho,
            drho: 0.0,
        }
    }

    /// v \[m/s\] and rho \[kg/m3\] at `t` \[s\].
    pub fn at(&self, t: f64) -> ([f64; 3], f64) {
        let s = t - self.t0;
        let v = [0, 1, 2].map(|i| self.v[i] + self.dv[i] * s);
        (v, self.rho + self.drho * s)
    }

    /// Whether the inputs are held (no slope at all).
    pub fn is_held(&self) -> bool {
        self.dv[0] == 0.0 && self.dv[1] == 0.0 && self.dv[2] == 0.0 && self.drho == 0.0
    }
}

/// |v|² \[m2/s2\].
fn speed2(v: &[f64; 3]) -> f64 {
    v[0] * v[0] + v[1] * v[1] + v[2] * v[2]
}

/// Line stretch and the filling time it fixed.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LineStretch {
    /// Instant of line stretch t_ls \[s\].
    pub t_ls: f64,
    /// Filling time t_f = n·D0/|v(t_ls)| \[s\] (Eq. 2).
    pub t_f: f64,
    /// Airspeed at line stretch |v(t_ls)| \[m/s\].
    pub V: f64,
}

/// The state of the force element: the canopy, whether and when it deployed, and the
/// opening shock so far.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ForceElement {
    pub sizing: Sizing,
    /// None while stowed.
    pub deployed: Option<LineStretch>,
    /// Running maximum of F_D over the input path since line stretch \[N\] (0 while stowed).
    pub F_max: f64,
    /// Instant of F_max since line stretch \[s\].
    pub t_O: f64,
}

/// ∂F/∂v, ∂F/∂rho, ∂F_D/∂v and ∂F_D/∂rho at one instant ([`ForceElement::drag_partials`]);
/// `dF_dv[i][j]` is ∂F_i/∂v_j \[kg/s\].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DragPartials {
    pub dF_dv: [[f64; 3]; 3],
    /// \[N·m3/kg\]
    pub dF_drho: [f64; 3],
    /// \[kg/s\]
    pub dF_D_dv: [f64; 3],
    /// \[N·m3/kg\]
    pub dF_D_drho: f64,
}

/// Where the element is (the `phase` output).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[repr(i32)]
pub enum Stage {
    Stowed = 0,
    Filling = 1,
    Inflated = 2,
}

impl ForceElement {
    /// A stowed canopy.
    pub fn new(sizing: Sizing) -> ForceElement {
        ForceElement {
            sizing,
            deployed: None,
            F_max: 0.0,
            t_O: 0.0,
        }
    }

    /// Line stretch at `t` \[s\] with air-relative velocity `v` \[m/s\] and density `rho`
    /// \[kg/m3\]: fixes t_f (Eq. 2) and starts the running maximum. A deployed canopy stays
    /// deployed: a second call changes nothing. At zero airspeed nothing happens: the canopy
    /// stays stowed until a call with airspeed.
    pub fn line_stretch(&mut self, t: f64, v: [f64; 3], rho: f64) -> Result<(), ForceError> {
        let V = speed2(&v).sqrt();
        if self.deployed.is_some() || V == 0.0 {
            return Ok(());
        }
        let t_f = positive("t_f", self.sizing.t_f(V)).map_err(ForceError::Param)?;
        self.deployed = Some(LineStretch { t_ls: t, t_f, V });
        self.F_max = 0.0;
        self.record(t, v, rho);
        Ok(())
    }

    /// Drag area (CDA)(t) \[m2\] (Eq. 3); 0 while stowed.
    pub fn CDA(&self, t: f64) -> f64 {
        match self.deployed {
            None => 0.0,
            // full from the end of filling as an instant, t_ls + t_f (the breakpoint that
            // `advance` steps to): t - t_ls can round to just below t_f there
            Some(ls) if t >= ls.t_ls + ls.t_f => self.sizing.CDA0,
            Some(ls) => self.sizing.CDA(t - ls.t_ls, ls.t_f),
        }
    }

    /// The stage at `t` \[s\].
    pub fn stage(&self, t: f64) -> Stage {
        match self.deployed {
            None => Stage::Stowed,
            Some(ls) if t < ls.t_ls + ls.t_f => Stage::Filling,
            Some(_) => Stage::Inflated,
        }
    }

    /// Drag force magnitude F_D = ½·rho·(CDA)(t)·|v|² \[N\] (Eq. 4).
    pub fn F_D(&self, t: f64, v: &[f64; 3], rho: f64) -> f64 {
        0.5 * rho * self.CDA(t) * speed2(v)
    }

    /// Drag force on the vehicle F = -½·rho·(CDA)(t)·|v|·v \[N\], against v, and its
    /// magnitude F_D (Eq. 4), from one evaluation of (CDA)(t).
    pub fn drag(&self, t: f64, v: &[f64; 3], rho: f64) -> ([f64; 3], f64) {
        let (CDA, q) = (self.CDA(t), speed2(v));
        let k = -0.5 * rho * CDA * q.sqrt();
        (v.map(|c| k * c), 0.5 * rho * CDA * q)
    }

    /// The partial derivatives of the drag force at `t` with respect to the air-relative
    /// velocity `v` \[m/s\] and the density `rho` \[kg/m3\] (Eq. 4 differentiated; (CDA)(t)
    /// does not depend on them).
    pub fn drag_partials(&self, t: f64, v: &[f64; 3], rho: f64) -> DragPartials {
        let (CDA, V) = (self.CDA(t), speed2(v).sqrt());
        // ∂(|v|·v_i)/∂v_j = |v|·δij + v_i·v_j/|v|, which tends to 0 with |v|
        let dF_dv = [0, 1, 2].map(|i| {
            [0, 1, 2].map(|j| {
                let vv = if V > 0.0 { v[i] * v[j] / V } else { 0.0 };
                -0.5 * rho * CDA * (if i == j { V + vv } else { vv })
            })
        });
        DragPartials {
            dF_dv,
            dF_drho: v.map(|c| -0.5 * CDA * V * c),
            dF_D_dv: v.map(|c| rho * CDA * c),
            dF_D_drho: 0.5 * CDA * V * V,
        }
    }

    /// d(CDA)/dt \[m2/s\] at `t` \[s\] from the right, the side a step from `t` follows
    /// (Eq. 3 differentiated): 0 while stowed and from the end of filling, t_ls + t_f, on.
    pub fn dCDA_dt(&self, t: f64) -> f64 {
        match self.deployed {
            Some(ls) if t < ls.t_ls + ls.t_f => {
                self.sizing.dCDA_dt(t - ls.t_ls, ls.t_f, Side::Right)
            }
            _ => 0.0,
        }
    }

    /// dF/dt \[N/s\] and dF_D/dt \[N/s\] at `t` from the right along inputs that change at
    /// `dv` \[m/s2\] and `drho` \[kg/m3/s\]: the chain rule over Eq. 4, with (CDA)(t)'s own rate.
    pub fn drag_rates(
        &self,
        t: f64,
        v: &[f64; 3],
        rho: f64,
        dv: &[f64; 3],
        drho: f64,
    ) -> ([f64; 3], f64) {
        let p = self.drag_partials(t, v, rho);
        let (dCDA, V) = (self.dCDA_dt(t), speed2(v).sqrt());
        let along = |row: &[f64; 3]| row[0] * dv[0] + row[1] * dv[1] + row[2] * dv[2];
        let dF = [0, 1, 2]
            .map(|i| along(&p.dF_dv[i]) + p.dF_drho[i] * drho - 0.5 * rho * V * v[i] * dCDA);
        let dF_D = along(&p.dF_D_dv) + p.dF_D_drho * drho + 0.5 * rho * V * V * dCDA;
        (dF, dF_D)
    }

    /// Takes F_D at one point of the input path into the running maximum: a new maximum
    /// must exceed the recorded one by the share [`RISE`].
    pub fn record(&mut self, t: f64, v: [f64; 3], rho: f64) {
        let F_D = self.F_D(t, &v, rho);
        self.record_F_D(t, F_D);
    }

    /// [`ForceElement::record`] of a drag force magnitude `F_D` \[N\] already known at `t`.
    pub fn record_F_D(&mut self, t: f64, F_D: f64) {
        (self.F_max, self.t_O) = self.shock_with(t, F_D);
    }

    /// (F_max \[N\], t_O \[s\]) as [`ForceElement::record_F_D`] of `F_D` at `t` would leave
    /// them, without changing the element.
    #[inline]
    pub fn shock_with(&self, t: f64, F_D: f64) -> (f64, f64) {
        match self.deployed {
            Some(ls) if self.exceeds(F_D) => (F_D, t - ls.t_ls),
            _ => (self.F_max, self.t_O),
        }
    }

    /// Whether `F_D` \[N\] would be a new maximum: it exceeds the recorded one by the share
    /// [`RISE`] (while stowed nothing is recorded).
    #[inline]
    pub fn exceeds(&self, F_D: f64) -> bool {
        self.deployed.is_some() && F_D > self.F_max * (1.0 + RISE)
    }

    /// Follows `path` from its t0 to `t1` \[s\]: the running maximum of F_D over the path,
    /// with the end of filling t_ls + t_f as a breakpoint and interior peaks located exactly.
    pub fn advance(&mut self, path: &InputPath, t1: f64) -> Result<(), ForceError> {
        let rho1 = path.at(t1).1;
        if rho1 < 0.0 {
            return Err(ForceError::NegativeDensity { t: t1, rho: rho1 });
        }
        let Some(ls) = self.deployed else {
            return Ok(());
        };
        let t_e = ls.t_ls + ls.t_f;
        let mut a = path.t0;
        for b in [t_e, t1] {
            if b > a && b <= t1 {
                if may_peak(path, a < t_e) {
                    self.peaks(path, ls, a, b);
                }
                let (v, rho) = path.at(b);
                self.record(b, v, rho);
                a = b;
            }
        }
        Ok(())
    }

    /// dF_D/dt \[N/s\] along `path` at `t`, with the side of t_f given.
    fn dF_D_dt(&self, path: &InputPath, t: f64, ls: LineStretch, side: Side) -> f64 {
        let (v, rho) = path.at(t);
        let tau = t - ls.t_ls;
        let q = speed2(&v);
        let dq = 2.0 * (v[0] * path.dv[0] + v[1] * path.dv[1] + v[2] * path.dv[2]);
        let CDA = self.sizing.CDA(tau, ls.t_f);
        let dCDA = self.sizing.dCDA_dt(tau, ls.t_f, side);
        0.5 * (path.drho * CDA * q + rho * dCDA * q + rho * CDA * dq)
    }

    /// The interior maxima of F_D on (a, b), where F_D is smooth: each sign change of
    /// dF_D/dt from + to - between bracket ends, refined by bisection. Out of line: a
    /// master's step after filling with held inputs never needs it.
    #[inline(never)]
    fn peaks(&mut self, path: &InputPath, ls: LineStretch, a: f64, b: f64) {
        // the slope from the left on (a, b]: b may be the end of filling
        let this = *self;
        let d = |t: f64| this.dF_D_dt(path, t, ls, Side::Left);
        let h = (b - a) / BRACKETS as f64;
        let mut lo = a;
        let mut d_lo = d(a);
        for k in 1..=BRACKETS {
            let hi = if k == BRACKETS { b } else { a + k as f64 * h };
            let d_hi = d(hi);
            if d_lo > 0.0 && d_hi < 0.0 {
                let t = bisect(&d, lo, hi);
                let (v, rho) = path.at(t);
                self.record(t, v, rho);
            }
            (lo, d_lo) = (hi, d_hi);
        }
    }
}

/// Whether F_D can have an interior maximum on a piece of `path` that lies in filling
/// (`filling`) or after it. With held inputs F_D follows (CDA)(t), which only grows; after
/// filling with a held density F_D is |v(t)|² times a constant, a convex quadratic.
fn may_peak(path: &InputPath, filling: bool) -> bool {
    !(path.is_held() || (!filling && path.drho == 0.0))
}

/// The zero of `d` in (lo, hi), where d(lo) > 0 > d(hi), to the spacing of doubles.
fn bisect(d: &impl Fn(f64) -> f64, mut lo: f64, mut hi: f64) -> f64 {
    for _ in 0..MAX_HALVINGS {
        let mid = 0.5 * (lo + hi);
        if mid <= lo || mid >= hi {
            break;
        }
        if d(mid) > 0.0 {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    0.5 * (lo + hi)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::params::{CanopyChoice, Inputs, Parachute};

    fn sizing() -> Sizing {
        let c = CanopyChoice {
            canopy: 3,
            D0: None,
            CD0: None,
            n: None,
            beta: None,
            CDA_i: 0.0,
        };
        Sizing::new(&c, 100.0, 9.81, 1.2, 10.0).unwrap()
    }

    /// d(CDA)/dt is the filling law's slope at t - t_ls from the right, and 0 from the end of
    /// filling as an instant on, also where t - t_ls rounds to just below t_f there.
    #[test]
    fn the_drag_areas_rate_is_the_filling_laws_from_the_right() {
        // beta = 2: the slope changes along the filling, so a wrong instant shows
        let c = CanopyChoice {
            canopy: 3,
            D0: None,
            CD0: None,
            n: None,
            beta: Some(2.0),
            CDA_i: 0.0,
        };
        let s = Sizing::new(&c, 100.0, 9.81, 1.2, 10.0).unwrap();
        let mut stowed = ForceElement::new(s);
        assert_eq!(stowed.dCDA_dt(1.0), 0.0);
        // a line stretch at t_ls > 0 whose end of filling, t_ls + t_f, gives back less than
        // t_f when t_ls is taken off
        let t_ls = (1..200)
            .map(|k| k as f64 * 0.0137)
            .find(|&t_ls| {
                let mut f = ForceElement::new(s);
                f.line_stretch(t_ls, [0.0, 0.0, 70.0], 1.2).unwrap();
                let t_f = f.deployed.unwrap().t_f;
                (t_ls + t_f) - t_ls < t_f
            })
            .expect("a t_ls that rounds below");
        stowed.line_stretch(t_ls, [0.0, 0.0, 70.0], 1.2).unwrap();
        let f = stowed;
        let t_f = f.deployed.unwrap().t_f;
        for tau in [0.1, 0.5, 0.9].map(|r| r * t_f) {
            let want = s.dCDA_dt(tau, t_f, Side::Right);
            assert!(want > 0.0);
            let got = f.dCDA_dt(t_ls + tau);
            assert!((got - want).abs() <= 1e-12 * want, "{tau}: {got} vs {want}");
        }
        assert_eq!(f.dCDA_dt(t_ls + t_f), 0.0, "from the end of filling on");
        assert_eq!(f.dCDA_dt(t_ls + 2.0 * t_f), 0.0);
    }

    #[test]
    fn the_paper_case_has_the_paper_descents_drag_area_and_filling_time() {
        let p = Parachute::new(&Inputs::default()).unwrap();
        let mut f = ForceElement::new(sizing());
        // line stretch at 0, so that t - t_ls is t to the bit
        f.line_stretch(0.0, [0.0, 0.0, 100.0], 1.2).unwrap();
        let ls = f.deployed.unwrap();
        assert_eq!(ls.t_f, p.t_f);
        for tau in [0.0, 0.1, 0.5, p.t_f, 3.0] {
            assert_eq!(f.CDA(tau), p.CDA(tau));
            let v = [0.0, 0.0, 80.0];
            // the same product in another order: within two roundings
            let F_D = p.F_D(p.CDA(tau), 80.0);
            assert!((f.F_D(tau, &v, 1.2) - F_D).abs() <= 2.0 * f64::EPSILON * F_D);
        }
    }

    #[test]
    fn the_force_opposes_the_velocity_and_has_the_drag_magnitude() {
        let mut f = ForceElement::new(sizing());
        let v = [3.0, -4.0, 12.0];
        f.line_stretch(0.0, v, 1.1).unwrap();
        let t = 0.3;
        let (F, F_D) = f.drag(t, &v, 1.1);
        assert_eq!(F_D, f.F_D(t, &v, 1.1));
        assert!((speed2(&F).sqrt() / F_D - 1.0).abs() < 1e-15);
        // antiparallel: F·v = -|F||v|
        let dot = F[0] * v[0] + F[1] * v[1] + F[2] * v[2];
        assert!((dot / (F_D * 13.0) + 1.0).abs() < 1e-15);
    }

    #[test]
    fn line_stretch_waits_for_airspeed_and_a_second_line_stretch_changes_nothing() {
        let mut f = ForceElement::new(sizing());
        assert_eq!(f.line_stretch(0.0, [0.0; 3], 1.2), Ok(()));
        assert_eq!(f.stage(0.0), Stage::Stowed);
        assert_eq!(f.F_D(0.5, &[0.0, 0.0, 10.0], 1.2), 0.0);
        f.line_stretch(1.0, [0.0, 50.0, 0.0], 1.2).unwrap();
        let once = f;
        f.line_stretch(2.0, [0.0, 10.0, 0.0], 1.2).unwrap();
        assert_eq!(f, once);
        assert_eq!(f.stage(1.0), Stage::Filling);
        assert_eq!(f.stage(1.0 + once.deployed.unwrap().t_f), Stage::Inflated);
    }

    #[test]
    fn an_interior_peak_on_a_decelerating_path_is_located_where_dF_D_dt_vanishes() {
        let mut f = ForceElement::new(sizing());
        f.line_stretch(0.0, [0.0, 0.0, 100.0], 1.2).unwrap();
        let t_f = f.deployed.unwrap().t_f;
        // the speed falls fast enough that F_D peaks before t_f
        let path = InputPath {
            dv: [0.0, 0.0, -60.0],
            ..InputPath::held(0.0, [0.0, 0.0, 100.0], 1.2)
        };
        f.advance(&path, t_f).unwrap();
        // beta = 1, CDA_i = 0: F_D ∝ t·(100 - 60 t)², whose maximum is at t = 100/180
        let t_star = 100.0 / 180.0;
        assert!(t_star < t_f);
        assert!((f.t_O - t_star).abs() < 1e-12, "{} vs {t_star}", f.t_O);
        let (v, rho) = path.at(t_star);
        assert_eq!(f.F_max, f.F_D(t_star, &v, rho));
    }

    #[test]
    fn held_inputs_peak_at_the_end_of_filling_however_the_step_is_cut() {
        let v = [10.0, 0.0, 90.0];
        let mut one = ForceElement::new(sizing());
        one.line_stretch(0.0, v, 1.2).unwrap();
        let mut many = one;
        one.advance(&InputPath::held(0.0, v, 1.2), 5.0).unwrap();
        for k in 0..7 {
            let t0 = k as f64 * 0.7;
            many.advance(&InputPath::held(t0, v, 1.2), t0 + 0.7)
                .unwrap();
        }
        let t_f = one.deployed.unwrap().t_f;
        assert_eq!((one.F_max, one.t_O), (many.F_max, many.t_O));
        assert_eq!(one.t_O, t_f);
    }

    #[test]
    fn a_late_line_stretch_shifts_the_drag_area_law_and_the_stages() {
        let mut f = ForceElement::new(sizing());
        f.line_stretch(10.0, [0.0, 60.0, 0.0], 1.2).unwrap();
        let t_f = f.deployed.unwrap().t_f;
        for tau in [0.1, 0.5 * t_f, 0.9 * t_f] {
            let want = f.sizing.CDA(tau, t_f);
            assert!((f.CDA(10.0 + tau) / want - 1.0).abs() < 1e-13, "{tau}");
            assert_eq!(f.stage(10.0 + tau), Stage::Filling);
        }
        assert_eq!(f.stage(10.0 + 1.5 * t_f), Stage::Inflated);
        assert_eq!(f.CDA(10.0 + 1.5 * t_f), f.sizing.CDA0);
    }

    /// The first positive root of A + 2B·s + 3C·s² = 0: where (s/t_f)·q(s) peaks for
    /// q(s) = A + B·s + C·s² (beta = 1, CDA_i = 0).
    fn peak_of(A: f64, B: f64, C: f64) -> f64 {
        let (a, b, c) = (3.0 * C, 2.0 * B, A);
        let d = (b * b - 4.0 * a * c).sqrt();
        [(-b + d) / (2.0 * a), (-b - d) / (2.0 * a)]
            .into_iter()
            .filter(|s| *s > 0.0)
            .fold(f64::INFINITY, f64::min)
    }

    #[test]
    fn a_peak_on_a_three_dimensional_path_after_a_late_line_stretch() {
        let t_ls = 10.0;
        let mut f = ForceElement::new(sizing());
        let (v0, dv) = ([30.0, -20.0, 90.0], [-15.0, 10.0, -50.0]);
        f.line_stretch(t_ls, v0, 1.2).unwrap();
        let t_f = f.deployed.unwrap().t_f;
        let path = InputPath {
            dv,
            ..InputPath::held(t_ls, v0, 1.2)
        };
        f.advance(&path, t_ls + t_f).unwrap();
        // q(s) = |v0 + dv·s|²
        let dot = |a: [f64; 3], b: [f64; 3]| a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
        let s = peak_of(dot(v0, v0), 2.0 * dot(v0, dv), dot(dv, dv));
        assert!(s < t_f);
        assert!((f.t_O - s).abs() < 1e-12, "t_O {} vs {s}", f.t_O);
        let (v, rho) = path.at(t_ls + s);
        assert!((f.F_max / f.F_D(t_ls + s, &v, rho) - 1.0).abs() < 1e-13);
    }

    #[test]
    fn held_inputs_after_a_late_line_stretch_peak_at_t_f_since_line_stretch() {
        let mut f = ForceElement::new(sizing());
        f.line_stretch(10.0, [0.0, 0.0, 80.0], 1.2).unwrap();
        let t_f = f.deployed.unwrap().t_f;
        f.advance(
            &InputPath::held(10.0, [0.0, 0.0, 80.0], 1.2),
            10.0 + 2.0 * t_f,
        )
        .unwrap();
        // at the end of filling, not at the end of the step: t_O = (t_ls + t_f) - t_ls, to
        // the rounding of that difference (an ulp of t_ls)
        assert!(
            (f.t_O - t_f).abs() <= 2.0 * f64::EPSILON * 10.0,
            "{} vs {t_f}",
            f.t_O
        ); // here (10 + t_f) - 10 rounds below t_f: full all the same at the instant t_ls + t_f
        assert!((10.0 + t_f) - 10.0 < t_f);
        assert_eq!(f.CDA(10.0 + t_f), f.sizing.CDA0);
        assert_eq!(f.stage(10.0 + t_f), Stage::Inflated);
    }

    #[test]
    fn a_peak_inside_a_step_that_ends_rising_is_found() {
        // v_z = 100 - 150 s passes through 0 at s = 2/3: F_D ∝ s·(100 - 150 s)² (beta = 1)
        // peaks at s = 100/450, falls to 0 and rises again to the step's end at 0.85, where
        // it is still below the peak; dF_D/dt > 0 at both ends of the step
        let mut f = ForceElement::new(sizing());
        f.line_stretch(0.0, [0.0, 0.0, 100.0], 1.2).unwrap();
        let path = InputPath {
            dv: [0.0, 0.0, -150.0],
            ..InputPath::held(0.0, [0.0, 0.0, 100.0], 1.2)
        };
        f.advance(&path, 0.85).unwrap();
        let s = 100.0 / 450.0;
        assert!((f.t_O - s).abs() < 1e-12, "t_O {} vs {s}", f.t_O);
    }

    #[test]
    fn no_drag_is_no_new_maximum() {
        // (CDA)_i = 0: F_D = 0 at line stretch, and in a vacuum after it
        let mut f = ForceElement::new(sizing());
        f.line_stretch(0.0, [0.0, 0.0, 100.0], 1.2).unwrap();
        assert_eq!((f.F_max, f.t_O), (0.0, 0.0));
        f.record(0.5, [0.0, 0.0, 100.0], 0.0);
        assert_eq!((f.F_max, f.t_O), (0.0, 0.0));
    }

    #[test]
    fn a_step_after_the_end_of_filling_takes_no_point_from_before_its_start() {
        let mut f = ForceElement::new(sizing());
        f.line_stretch(0.0, [0.0, 0.0, 100.0], 1.2).unwrap();
        let t_f = f.deployed.unwrap().t_f;
        let t0 = 2.0 * t_f;
        f.advance(&InputPath::held(0.0, [0.0, 0.0, 100.0], 1.2), t0)
            .unwrap();
        let before = (f.F_max, f.t_O);
        // a fast deceleration from 50 m/s: extrapolated back to t_f it would exceed 100 m/s
        let path = InputPath {
            dv: [0.0, 0.0, -60.0],
            ..InputPath::held(t0, [0.0, 0.0, 50.0], 1.2)
        };
        assert!(path.at(t_f).0[2] > 100.0);
        f.advance(&path, t0 + 0.5).unwrap();
        assert_eq!((f.F_max, f.t_O), before);
    }

    #[test]
    fn a_rising_density_and_a_falling_speed_peak_after_filling() {
        let mut f = ForceElement::new(sizing());
        f.line_stretch(0.0, [0.0, 0.0, 100.0], 1.2).unwrap();
        let t0 = 2.0 * f.deployed.unwrap().t_f;
        f.advance(&InputPath::held(0.0, [0.0, 0.0, 100.0], 1.2), t0)
            .unwrap();
        // a fresh maximum to find: F_D ∝ (1 + 0.5 s)·(50 - 5 s)², largest where
        // 0.5·(50 - 5 s) = 10·(1 + 0.5 s), at s = 2
        f.F_max = 0.0;
        let path = InputPath {
            dv: [0.0, 0.0, -5.0],
            drho: 0.5,
            ..InputPath::held(t0, [0.0, 0.0, 50.0], 1.0)
        };
        f.advance(&path, t0 + 4.0).unwrap();
        assert!(
            (f.t_O - (t0 + 2.0)).abs() < 1e-12,
            "{} vs {}",
            f.t_O,
            t0 + 2.0
        );
    }

    #[test]
    fn a_falling_density_alone_makes_an_interior_peak_while_filling() {
        let mut f = ForceElement::new(sizing());
        f.line_stretch(0.0, [0.0, 0.0, 100.0], 1.2).unwrap();
        let t_f = f.deployed.unwrap().t_f;
        // beta = 1, CDA_i = 0, v held: F_D ∝ (1.2 - s)·s, largest at s = 0.6 < t_f
        let path = InputPath {
            drho: -1.0,
            ..InputPath::held(0.0, [0.0, 0.0, 100.0], 1.2)
        };
        f.advance(&path, t_f).unwrap();
        assert!((f.t_O - 0.6).abs() < 1e-12, "{}", f.t_O);
        let F = 0.5 * 0.6 * f.sizing.CDA(0.6, t_f) * 1e4;
        assert!((f.F_max / F - 1.0).abs() < 1e-13);
    }

    #[test]
    fn a_rise_by_rounding_on_the_plateau_is_no_new_maximum() {
        let mut f = ForceElement::new(sizing());
        f.line_stretch(0.0, [0.0, 0.0, 100.0], 1.2).unwrap();
        let t_f = f.deployed.unwrap().t_f;
        f.advance(&InputPath::held(0.0, [0.0, 0.0, 100.0], 1.2), 2.0 * t_f)
            .unwrap();
        let at_t_f = (f.F_max, f.t_O);
        // the density one ulp up: the same plateau
        let rho = f64::from_bits(1.2f64.to_bits() + 1);
        f.record(3.0 * t_f, [0.0, 0.0, 100.0], rho);
        assert_eq!((f.F_max, f.t_O), at_t_f);
        // a rise above RISE is a new maximum
        f.record(4.0 * t_f, [0.0, 0.0, 100.0], 1.2 * (1.0 + 1e-11));
        assert_eq!(f.t_O, 4.0 * t_f);
        assert!(f.F_max > at_t_f.0);
    }

    #[test]
    fn errors_say_what_went_wrong() {
        let e = ForceError::NegativeDensity { t: 2.5, rho: -0.5 };
        assert_eq!(
            e.to_string(),
            "the density input reaches rho = -0.5 kg/m3 < 0 at t = 2.5 s along its derivative"
        );
        let p = ForceError::Param(ParamError::NotPositive("t_f", f64::INFINITY));
        assert_eq!(p.to_string(), "t_f = inf must be finite and > 0");
    }

    #[test]
    fn a_density_path_that_turns_negative_is_an_error() {
        let mut f = ForceElement::new(sizing());
        let path = InputPath {
            drho: -1.0,
            ..InputPath::held(0.0, [0.0, 0.0, 50.0], 0.5)
        };
        assert!(matches!(
            f.advance(&path, 1.0),
            Err(ForceError::NegativeDensity { .. })
        ));
        assert!(f.advance(&path, 0.5).is_ok());
    }
}
