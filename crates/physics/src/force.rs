//! The canopy as a force element (ParachuteForce.fmu): the vehicle's air-relative velocity
//! v and the air density rho go in, the drag force F = -½·rho·(CDA)(t)·|v|·v comes out
//! (Eq. 4 with the direction of v), where (CDA)(t) follows Eq. 3 from line stretch on and
//! t_f = n·D0/|v(t_ls)| (Eq. 2). Before line stretch the canopy is stowed and pulls nothing.
//! Line stretch needs airflow: while the airspeed is zero the canopy stays stowed (Eq. 2
//! would give an infinite filling time), and it stretches at the first instant with
//! airspeed.
//!
//! A reefed canopy opens in stages ([`crate::reefing`]): stage k + 1 starts at the k-th cut,
//! reef_time_k after line stretch, from the area reached, over n_k·D0/|v| with the airspeed
//! then. A released canopy (cut away) pulls nothing from then on.
//!
//! The element never integrates anything: it is exact along the input path it is given.
//! Over a communication step the inputs are held or follow straight lines
//! ([`InputPath`]); the running maximum of the drag force over that path is found with each
//! stage's fill end and start as breakpoints and every interior peak located by bisection
//! on dF_D/dt.

use super::filling::Side;
use super::params::Sizing;
use super::record::StageRecord;
use super::reefing::{Piece, StageLaw};
use super::rules::{positive, ParamError};
use std::fmt;

/// Bisection halvings that locate an interior peak: 2^-64 of a sub-interval is below the
/// spacing of doubles, so the loop ends when the bracket stops shrinking.
const MAX_HALVINGS: usize = 64;

/// Sub-intervals whose ends bracket the sign changes of dF_D/dt over one step: two peaks
/// closer than 1/16 of a step (a dip of F_D shallower than the inputs' curvature can make
/// within it) would be taken as one.
const BRACKETS: usize = 16;

pub use super::record::RISE;

/// Why the element cannot go on.
#[derive(Clone, Debug, PartialEq)]
pub enum ForceError {
    /// A derived value overflowed or underflowed.
    Param(ParamError),
    /// The density along the input path became negative.
    NegativeDensity { t: f64, rho: f64 },
    /// A reefed stage starts at zero airspeed (its filling time would be infinite).
    StillAir { t: f64, stage: usize },
}

impl fmt::Display for ForceError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ForceError::Param(e) => e.fmt(f),
            ForceError::NegativeDensity { t, rho } => write!(
                f,
                "the density input reaches rho = {rho} kg/m3 < 0 at t = {t} s along its derivative"
            ),
            ForceError::StillAir { t, stage } => write!(
                f,
                "stage {stage} starts at t = {t} s at zero airspeed: its filling time n*D0/|v| would be infinite"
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
    /// Filling time of the first stage t_f = n·D0/|v(t_ls)| \[s\] (Eq. 2; the whole canopy's
    /// without reefing).
    pub t_f: f64,
    /// Airspeed at line stretch |v(t_ls)| \[m/s\].
    pub V: f64,
}

pub use super::reefing::STAGES;

/// The state of the force element: the canopy, whether and when it deployed, its stage,
/// whether it was released, and the opening shock so far.
#[allow(non_snake_case)]
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ForceElement {
    pub sizing: Sizing,
    /// None while stowed.
    pub deployed: Option<LineStretch>,
    /// The stage in progress (0 for the first, also while stowed).
    pub stage: usize,
    /// The drag area and airspeed each stage started with ((0, 0) for those to come).
    pub starts: [(f64, f64); STAGES],
    /// The law of the stage in progress, in the time since line stretch (derived from its
    /// start; a placeholder while stowed).
    pub law: StageLaw,
    /// Each stage's running maximum of F_D \[N\] and its instant since line stretch \[s\].
    pub stage_peaks: [(f64, f64); STAGES],
    /// The instant of release (cut-away) \[s\], once released: no drag from then on.
    pub released: Option<f64>,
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
pub enum Phase {
    Stowed = 0,
    /// A stage is filling.
    Filling = 1,
    /// The full canopy, filled.
    Inflated = 2,
    /// A reefed stage has filled and holds its area until its cut.
    Reefed = 3,
    /// Cut away: no drag.
    Released = 4,
}

#[allow(non_snake_case)]
impl ForceElement {
    /// A stowed canopy.
    pub fn new(sizing: Sizing) -> ForceElement {
        ForceElement {
            sizing,
            deployed: None,
            stage: 0,
            starts: [(0.0, 0.0); STAGES],
            law: StageLaw::default(),
            stage_peaks: [(0.0, 0.0); STAGES],
            released: None,
            F_max: 0.0,
            t_O: 0.0,
        }
    }

    /// Line stretch at `t` \[s\] with air-relative velocity `v` \[m/s\] and density `rho`
    /// \[kg/m3\]: fixes t_f (Eq. 2), starts the first stage and the running maximum. A
    /// deployed canopy stays deployed: a second call changes nothing, and neither does one
    /// after release. At zero airspeed nothing happens: the canopy stays stowed until a call
    /// with airspeed.
    pub fn line_stretch(&mut self, t: f64, v: [f64; 3], rho: f64) -> Result<(), ForceError> {
        let V = speed2(&v).sqrt();
        if self.deployed.is_some() || self.released.is_some() || V == 0.0 {
            return Ok(());
        }
        self.start_stage(0, self.sizing.CDA_i, V);
        let t_f = positive("t_f", self.law.t_f).map_err(ForceError::Param)?;
        self.deployed = Some(LineStretch { t_ls: t, t_f, V });
        self.F_max = 0.0;
        self.record(t, v, rho);
        Ok(())
    }

    /// Stage `k` starts with drag area `CDA` \[m2\] at airspeed `V` \[m/s\].
    fn start_stage(&mut self, k: usize, CDA: f64, V: f64) {
        let stages = self.sizing.stages.as_slice();
        let s = &self.sizing;
        self.law = StageLaw::new(&stages[k], CDA, V, s.D0, s.CDA0);
        self.stage = k;
        self.starts[k] = (CDA, V);
    }

    /// The law of stage `k` as it started (`starts`), if it has.
    pub fn stage_law(&self, k: usize) -> Option<StageLaw> {
        let s = self.sizing.stages.as_slice().get(k)?;
        let (CDA, V) = self.starts[k];
        (self.deployed.is_some() && k <= self.stage)
            .then(|| StageLaw::new(s, CDA, V, self.sizing.D0, self.sizing.CDA0))
    }

    /// Puts a deployed element (line stretch done) into stage `stage` with the stages'
    /// `starts` and running `peaks` of a serialized state at time `t` \[s\], checked against
    /// the design: each stage so far started from an area the stage before can reach and
    /// with airspeed, its start is not after `t`, and each peak lies in its stage's interval
    /// ((0, 0) for the stages to come, and for every stage while stowed).
    #[allow(clippy::type_complexity)]
    pub fn resume(
        &mut self,
        stage: usize,
        starts: [(f64, f64); STAGES],
        peaks: [(f64, f64); STAGES],
        t: f64,
    ) -> Result<(), &'static str> {
        let design = self.sizing.stages;
        let stages = design.as_slice();
        let Some(ls) = self.deployed else {
            let none = [(0.0, 0.0); STAGES];
            return if (stage, starts, peaks) == (0, none, none) {
                Ok(())
            } else {
                Err("a stage before line stretch")
            };
        };
        if stage >= stages.len() {
            return Err("a stage the design does not have");
        }
        if starts[0] != self.starts[0] {
            return Err("a first stage that did not start at line stretch");
        }
        let tau = t - ls.t_ls;
        StageRecord {
            stages,
            D0: self.sizing.D0,
            CDA0: self.sizing.CDA0,
            stage,
            starts,
            peaks,
            F_max: self.F_max,
            tau,
            released: self.released.map(|r| r - ls.t_ls),
            rho: None,
        }
        .check()?;
        for (k, &(A, V)) in starts.iter().enumerate().take(stage + 1).skip(1) {
            self.start_stage(k, A, V);
        }
        self.stage_peaks = peaks;
        Ok(())
    }

    /// Releases the canopy (cut-away) at `t` \[s\]: no drag from then on; the peaks keep what
    /// they saw. Released before line stretch, it never opens.
    pub fn release(&mut self, t: f64) {
        self.released.get_or_insert(t);
    }

    /// The absolute instants \[s\] of the stage in progress's fill end and of the end of
    /// its over-inflation (each infinity if it is cut first; the end of over-inflation also
    /// without one) and of its cut (infinity for the last), for line stretch `ls`.
    fn breakpoints(&self, ls: &LineStretch) -> (f64, f64, f64) {
        let l = &self.law;
        let before_cut = |yes: bool, tau: f64| if yes { ls.t_ls + tau } else { f64::INFINITY };
        let fill = before_cut(l.fills(), l.fill_end());
        let settle = before_cut(l.settles() && l.t_x > 0.0, l.settle_end());
        (fill, settle, ls.t_ls + l.end)
    }

    /// The next instant after `t` \[s\] at which the element changes law: the fill end of the
    /// stage in progress, the end of its over-inflation or its cut (none while stowed, once
    /// released or after the last stage has settled).
    pub fn next_breakpoint(&self, t: f64) -> Option<f64> {
        let ls = self.deployed.filter(|_| self.released.is_none())?;
        let (fill, settle, cut) = self.breakpoints(&ls);
        [fill, settle, cut]
            .into_iter()
            .find(|&b| b > t && b.is_finite())
    }

    /// The piece of the stage in progress's law at `t` \[s\] (from the right), by its
    /// absolute kinks t_ls + fill end and t_ls + end of over-inflation (the breakpoints
    /// `advance` steps to: t - t_ls can round to just below them there).
    fn piece(&self, ls: &LineStretch, t: f64) -> Piece {
        if t >= ls.t_ls + self.law.settle_end() {
            Piece::Held
        } else if t >= ls.t_ls + self.law.fill_end() {
            Piece::Returning
        } else {
            Piece::Filling
        }
    }

    /// Whether the stage in progress has a cut at or before `t` \[s\] not yet taken.
    pub fn cut_due(&self, t: f64) -> bool {
        let live = self.deployed.filter(|_| self.released.is_none());
        live.is_some_and(|ls| ls.t_ls + self.law.end <= t)
    }

    /// Starts every stage whose cut is at or before `t` \[s\] (a Model Exchange event, or a
    /// restored state), with the airspeed of `v` \[m/s\] and the area reached.
    pub fn catch_up(&mut self, t: f64, v: &[f64; 3], rho: f64) -> Result<(), ForceError> {
        while let (true, Some(ls)) = (self.cut_due(t), self.deployed) {
            self.cut(ls.t_ls + self.law.end, v, rho)?;
        }
        Ok(())
    }

    /// The cut at `t` \[s\] that ends the stage in progress: the next starts from the area
    /// reached with the airspeed of `v` \[m/s\], and its running maximum from F_D there.
    fn cut(&mut self, t: f64, v: &[f64; 3], rho: f64) -> Result<(), ForceError> {
        let V = speed2(v).sqrt();
        let k = self.stage + 1;
        if V == 0.0 {
            return Err(ForceError::StillAir { t, stage: k + 1 });
        }
        // the stage that ends sees F_D at its cut (a step's end has recorded it already)
        self.record(t, *v, rho);
        let CDA = self.law.CDA(self.law.end);
        self.start_stage(k, CDA, V);
        let t_ls = self.deployed.map_or(t, |ls| ls.t_ls);
        self.stage_peaks[k] = (self.F_D(t, v, rho), t - t_ls);
        Ok(())
    }

    /// Drag area (CDA)(t) \[m2\] (Eq. 3 of the stage in progress); 0 while stowed and once
    /// released.
    pub fn CDA(&self, t: f64) -> f64 {
        match self.deployed {
            None => 0.0,
            Some(_) if self.released.is_some() => 0.0,
            Some(ls) => match self.piece(&ls, t) {
                Piece::Filling => self.law.CDA(t - ls.t_ls),
                piece => self.law.CDA_on(piece, t - ls.t_ls),
            },
        }
    }

    /// Where the element is at `t` \[s\].
    pub fn phase(&self, t: f64) -> Phase {
        let last = self.stage + 1 == self.sizing.stages.as_slice().len();
        match self.deployed {
            _ if self.released.is_some() => Phase::Released,
            None => Phase::Stowed,
            Some(ls) if t < ls.t_ls + self.law.fill_end() => Phase::Filling,
            Some(_) if last => Phase::Inflated,
            Some(_) => Phase::Reefed,
        }
    }

    /// The number of the stage in progress: 0 while stowed, 1 from line stretch to K + 1
    /// (the full canopy).
    pub fn stage_number(&self) -> usize {
        if self.deployed.is_some() {
            self.stage + 1
        } else {
            0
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
    /// (Eq. 3 differentiated, the over-inflation's return): 0 while stowed, once released
    /// and once the stage holds its area.
    pub fn dCDA_dt(&self, t: f64) -> f64 {
        match self.deployed {
            _ if self.released.is_some() => 0.0,
            Some(ls) => match self.piece(&ls, t) {
                Piece::Filling => self.law.dCDA_dt(t - ls.t_ls, Side::Right),
                piece => self.law.dCDA_dt_on(piece, t - ls.t_ls),
            },
            None => 0.0,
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
        self.stage_peaks[self.stage] = self.stage_shock_with(self.stage, t, F_D);
    }

    /// (F_max_k \[N\], t_O_k \[s\]) of stage `k` as [`ForceElement::record_F_D`] of `F_D` at
    /// `t` would leave them (only the stage in progress takes it in; (0, 0) beyond the
    /// last stage).
    #[inline]
    pub fn stage_shock_with(&self, k: usize, t: f64, F_D: f64) -> (f64, f64) {
        let Some(&(F, t_O)) = self.stage_peaks.get(k) else {
            return (0.0, 0.0);
        };
        match self.deployed {
            Some(ls) if k == self.stage && F_D > F * (1.0 + RISE) => (F_D, t - ls.t_ls),
            _ => (F, t_O),
        }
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
    /// with each fill end and cut as a breakpoint (a cut starts the next stage) and interior
    /// peaks located exactly. A refused path (a negative density) changes nothing.
    pub fn advance(&mut self, path: &InputPath, t1: f64) -> Result<(), ForceError> {
        let rho1 = path.at(t1).1;
        if rho1 < 0.0 {
            return Err(ForceError::NegativeDensity { t: t1, rho: rho1 });
        }
        if self.cut_at_zero_airspeed(path, t1) {
            let (t, stage) = self.zero_airspeed_cut(path, t1);
            return Err(ForceError::StillAir { t, stage });
        }
        let Some(ls) = self.deployed.filter(|_| self.released.is_none()) else {
            return Ok(());
        };
        let mut a = path.t0;
        // each stage has a fill end, an end of over-inflation and a cut: 3 breakpoints per
        // stage, then t1
        for _ in 0..3 * STAGES + 1 {
            let (fill, settle, cut) = self.breakpoints(&ls);
            let b = [fill, settle]
                .into_iter()
                .find(|&k| a < k && k <= t1)
                .unwrap_or(cut.min(t1));
            if b > a {
                if may_peak(path, a < ls.t_ls + self.law.settle_end()) {
                    self.peaks(path, ls, a, b);
                }
                let (v, rho) = path.at(b);
                self.record(b, v, rho);
            }
            if b == cut {
                let (v, rho) = path.at(b);
                self.cut(b, &v, rho)?;
            } else if b >= t1 {
                break;
            }
            a = b;
        }
        Ok(())
    }

    /// Whether a cut within (t0, `t1`] of `path` comes at zero airspeed.
    fn cut_at_zero_airspeed(&self, path: &InputPath, t1: f64) -> bool {
        self.zero_airspeed_cut(path, t1).0.is_finite()
    }

    /// The first cut within (t0, `t1`] of `path` at zero airspeed and its stage (infinity if
    /// none): checked before the step changes anything.
    fn zero_airspeed_cut(&self, path: &InputPath, t1: f64) -> (f64, usize) {
        let (Some(ls), None) = (self.deployed, self.released) else {
            return (f64::INFINITY, 0);
        };
        let stages = self.sizing.stages.as_slice();
        for (k, s) in stages.iter().enumerate().skip(self.stage + 1) {
            let t = ls.t_ls + s.start;
            if t > t1 {
                break;
            }
            if t > path.t0 && speed2(&path.at(t).0) == 0.0 {
                return (t, k + 1);
            }
        }
        (f64::INFINITY, 0)
    }

    /// dF_D/dt \[N/s\] along `path` at `t`, with the side of the fill end given.
    fn dF_D_dt(&self, path: &InputPath, t: f64, ls: LineStretch, side: Side) -> f64 {
        let (v, rho) = path.at(t);
        let tau = t - ls.t_ls;
        let q = speed2(&v);
        let dq = 2.0 * (v[0] * path.dv[0] + v[1] * path.dv[1] + v[2] * path.dv[2]);
        let CDA = self.law.CDA(tau);
        let dCDA = self.law.dCDA_dt(tau, side);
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

/// Whether F_D can have an interior maximum on a piece of `path` that lies in filling or in
/// the over-inflation's return (`changing`: the area changes) or after them. With held
/// inputs F_D follows (CDA)(t), which only grows while filling and falls in a line while
/// returning; once the area holds, with a held density F_D is |v(t)|² times a constant, a
/// convex quadratic.
fn may_peak(path: &InputPath, changing: bool) -> bool {
    !(path.is_held() || (!changing && path.drho == 0.0))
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
            reefing: Default::default(),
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
            reefing: Default::default(),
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
        assert_eq!(f.phase(0.0), Phase::Stowed);
        assert_eq!(f.F_D(0.5, &[0.0, 0.0, 10.0], 1.2), 0.0);
        f.line_stretch(1.0, [0.0, 50.0, 0.0], 1.2).unwrap();
        let once = f;
        f.line_stretch(2.0, [0.0, 10.0, 0.0], 1.2).unwrap();
        assert_eq!(f, once);
        assert_eq!(f.phase(1.0), Phase::Filling);
        assert_eq!(f.phase(1.0 + once.deployed.unwrap().t_f), Phase::Inflated);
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
            assert_eq!(f.phase(10.0 + tau), Phase::Filling);
        }
        assert_eq!(f.phase(10.0 + 1.5 * t_f), Phase::Inflated);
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
        assert_eq!(f.phase(10.0 + t_f), Phase::Inflated);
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

    /// A sizing with three reefed stages cut at 0.5, 1 and 1.5 s after line stretch, each
    /// filling in n_k·D0/|v| with n_k = `n`.
    fn reefed(n: f64) -> Sizing {
        use crate::reefing::{Overshoot, ReefInput, Reefing};
        let stage = |ratio, time| ReefInput {
            ratio,
            time,
            n: Some(n),
            beta: None,
            over: Overshoot::NONE,
        };
        let c = CanopyChoice {
            canopy: 3,
            D0: None,
            CD0: None,
            n: None,
            beta: None,
            CDA_i: 0.0,
            reefing: Reefing {
                stages: 3,
                reef: [stage(0.1, 0.5), stage(0.2, 1.0), stage(0.4, 1.5)],
                full: Overshoot::NONE,
            },
        };
        Sizing::new(&c, 100.0, 9.81, 1.2, 10.0).unwrap()
    }

    /// Along held inputs a reefed canopy steps through its fill ends and cuts exactly,
    /// whatever the steps: each stage grows from the area reached to its target, the stage
    /// peaks are each stage's largest F_D (its fill end here: F_D only grows with held
    /// inputs), and the next breakpoint is the next fill end or cut.
    #[test]
    fn a_reefed_canopy_steps_through_its_stages_exactly() {
        let v = [0.0, 0.0, 80.0];
        let run = |h: f64| {
            let mut f = ForceElement::new(reefed(2.0));
            f.line_stretch(0.25, v, 1.2).unwrap();
            let mut t = 0.25;
            while t < 4.0 {
                let t1 = (t + h).min(4.0);
                f.advance(&InputPath::held(t, v, 1.2), t1).unwrap();
                t = t1;
            }
            f
        };
        let (a, b) = (run(0.5), run(0.013));
        assert_eq!(a.stage_peaks, b.stage_peaks);
        assert_eq!((a.F_max, a.t_O), (b.F_max, b.t_O));
        // one step over all seven breakpoints (four fill ends, three cuts) and the piece
        // after them, along a rising airspeed: F_D rises to the step's end
        let rising = InputPath {
            t0: 0.25,
            v,
            dv: [0.0, 0.0, 2.0],
            rho: 1.2,
            drho: 0.0,
        };
        let mut c = ForceElement::new(reefed(2.0));
        c.line_stretch(0.25, v, 1.2).unwrap();
        c.advance(&rising, 4.0).unwrap();
        let (v1, rho1) = rising.at(4.0);
        assert_eq!(c.stage, 3);
        assert_eq!((c.F_max, c.t_O), (c.F_D(4.0, &v1, rho1), 4.0 - 0.25));
        assert_eq!(
            (a.stage, a.stage_number(), a.phase(4.0)),
            (3, 4, Phase::Inflated)
        );
        let s = a.sizing;
        // stage 1 fills in 2·D0/80 < 0.5 s: the second starts from its target
        assert_eq!(a.starts[1], (0.1 * s.CDA0, 80.0));
        assert_eq!(a.starts[2], (0.2 * s.CDA0, 80.0));
        for k in 0..3 {
            let law = a.stage_law(k).unwrap();
            assert!(law.fills(), "stage {k}");
            let (F, t_O) = a.stage_peaks[k];
            assert_eq!(t_O, law.fill_end(), "stage {k}");
            assert_eq!(F, 0.5 * 1.2 * law.CDA_target * 80.0 * 80.0, "stage {k}");
        }
        let mut f = ForceElement::new(reefed(2.0));
        assert_eq!(f.stage_law(0), None, "stowed: no stage has started");
        f.line_stretch(0.25, v, 1.2).unwrap();
        assert!(f.stage_law(0).is_some() && f.stage_law(1).is_none());
        let fill_1 = 0.25 + f.law.fill_end();
        assert_eq!(f.next_breakpoint(0.25), Some(fill_1));
        assert_eq!(f.next_breakpoint(fill_1), Some(0.75));
        assert_eq!(f.phase(fill_1), Phase::Reefed);
        f.advance(&InputPath::held(0.25, v, 1.2), 0.75).unwrap();
        assert_eq!((f.stage, f.phase(0.75)), (1, Phase::Filling));
        assert_eq!(f.CDA(0.75), 0.1 * s.CDA0, "continuous at the cut");
    }

    /// A stage cut before it fills hands on the area it reached (n = 40: stage 1 would fill
    /// in 40·D0/80, about 3.7 s).
    #[test]
    fn a_stage_cut_while_filling_hands_on_the_area_reached() {
        let v = [0.0, 0.0, 80.0];
        let mut f = ForceElement::new(reefed(40.0));
        f.line_stretch(0.0, v, 1.2).unwrap();
        let law = f.law;
        assert!(!law.fills());
        assert_eq!(
            f.next_breakpoint(0.0),
            Some(0.5),
            "no fill end before the cut"
        );
        f.advance(&InputPath::held(0.0, v, 1.2), 0.7).unwrap();
        assert_eq!(f.starts[1], (law.CDA(0.5), 80.0));
        assert!(f.starts[1].0 < 0.1 * f.sizing.CDA0);
        // the cut stage peaks at its cut: F_D rose until then
        assert_eq!(f.stage_peaks[0].1, 0.5);
    }

    /// Released, the canopy pulls nothing for good and the peaks keep what they saw;
    /// released before line stretch it never opens.
    #[test]
    fn a_released_canopy_pulls_nothing_and_keeps_its_peaks() {
        let v = [0.0, 0.0, 80.0];
        let mut f = ForceElement::new(reefed(2.0));
        f.line_stretch(0.0, v, 1.2).unwrap();
        f.advance(&InputPath::held(0.0, v, 1.2), 0.7).unwrap();
        let kept = (f.F_max, f.t_O, f.stage_peaks);
        f.release(0.7);
        f.release(0.9); // latched: the first instant stays
        assert_eq!(f.released, Some(0.7));
        assert_eq!(
            (f.CDA(0.8), f.F_D(0.8, &v, 1.2), f.dCDA_dt(0.8)),
            (0.0, 0.0, 0.0)
        );
        assert_eq!(f.phase(0.8), Phase::Released);
        assert_eq!(f.next_breakpoint(0.7), None);
        f.advance(&InputPath::held(0.7, v, 1.2), 3.0).unwrap();
        assert_eq!((f.F_max, f.t_O, f.stage_peaks), kept);
        assert_eq!(f.stage, 1, "no cut after release");
        let mut g = ForceElement::new(reefed(2.0));
        g.release(0.0);
        g.line_stretch(0.1, v, 1.2).unwrap();
        assert_eq!(
            (g.deployed, g.phase(0.2), g.stage_number()),
            (None, Phase::Released, 0)
        );
    }

    /// A cut at zero airspeed is refused before the step changes anything (its filling
    /// time would be infinite); one in Model Exchange (catch_up) too.
    #[test]
    fn a_cut_in_still_air_is_refused() {
        let mut f = ForceElement::new(reefed(2.0));
        f.line_stretch(0.0, [0.0, 0.0, 80.0], 1.2).unwrap();
        let before = f;
        // v_z falls from 80 to 0 at t = 0.5, the first cut
        let path = InputPath {
            t0: 0.0,
            v: [0.0, 0.0, 80.0],
            dv: [0.0, 0.0, -160.0],
            rho: 1.2,
            drho: 0.0,
        };
        let e = f.advance(&path, 0.6).unwrap_err();
        assert_eq!(e, ForceError::StillAir { t: 0.5, stage: 2 });
        assert!(e
            .to_string()
            .contains("stage 2 starts at t = 0.5 s at zero airspeed"));
        assert_eq!(f, before);
        // a step that ends at that cut is refused the same; one that ends before it runs
        let mut g = before;
        assert_eq!(
            g.advance(&path, 0.5),
            Err(ForceError::StillAir { t: 0.5, stage: 2 })
        );
        assert_eq!(g, before);
        assert!(g.advance(&path, 0.4).is_ok());
        assert_eq!(
            f.catch_up(0.5, &[0.0; 3], 1.2),
            Err(ForceError::StillAir { t: 0.5, stage: 2 })
        );
        assert_eq!(f, before);
        assert!(f.cut_due(0.5) && !f.cut_due(0.49));
    }

    /// A serialized stage is resumed only where the design can have it.
    #[test]
    fn resume_checks_the_stages_against_the_design() {
        let v = [0.0, 0.0, 80.0];
        let mut f = ForceElement::new(reefed(2.0));
        f.line_stretch(0.0, v, 1.2).unwrap();
        f.advance(&InputPath::held(0.0, v, 1.2), 1.2).unwrap();
        // the overall peak and the release are the caller's to restore, before the stages
        let fresh = || {
            let mut g = ForceElement::new(reefed(2.0));
            g.line_stretch(0.0, v, 1.2).unwrap();
            (g.F_max, g.t_O) = (f.F_max, f.t_O);
            g
        };
        let mut g = fresh();
        g.resume(f.stage, f.starts, f.stage_peaks, 1.2).unwrap();
        assert_eq!(g, f);
        let resumed = |stage: usize, starts, peaks, t| fresh().resume(stage, starts, peaks, t);
        assert!(resumed(4, f.starts, f.stage_peaks, 1.2)
            .unwrap_err()
            .contains("does not have"));
        assert!(resumed(2, f.starts, f.stage_peaks, 0.9)
            .unwrap_err()
            .contains("started after the current time"));
        let mut starts = f.starts;
        starts[2].0 = 0.5 * f.sizing.CDA0; // above stage 2's 0.2·(CDA)0
        assert!(resumed(2, starts, f.stage_peaks, 1.2)
            .unwrap_err()
            .contains("another area than the one before had at its cut"));
        starts = f.starts;
        starts[3] = (1.0, 80.0); // a stage to come
        assert!(resumed(2, starts, f.stage_peaks, 1.2)
            .unwrap_err()
            .contains("a stage to come"));
        let mut peaks = f.stage_peaks;
        peaks[0].0 = 2.0 * f.F_max; // F_max_1 = 2·F_max
        assert!(resumed(2, f.starts, peaks, 1.2)
            .unwrap_err()
            .contains("largest stage peak"));
        // a release before two cuts that were taken
        let mut early = fresh();
        early.release(0.7);
        assert!(early
            .resume(2, f.starts, f.stage_peaks, 1.2)
            .unwrap_err()
            .contains("after the current time or the release"));
        let mut peaks = f.stage_peaks;
        peaks[1].1 = 0.2; // before stage 2 starts
        assert!(resumed(2, f.starts, peaks, 1.2)
            .unwrap_err()
            .contains("peak outside"));
        let stowed = ForceElement::new(reefed(2.0));
        let none = [(0.0, 0.0); STAGES];
        assert!(stowed.clone().resume(0, none, none, 1.0).is_ok());
        assert!(stowed.clone().resume(1, none, none, 1.0).is_err());
    }

    /// A full canopy (ribbon, sized as `reefed`'s) that overshoots by `Cx` and returns
    /// over `t_x`.
    fn overshooting(Cx: f64, t_x: f64) -> Sizing {
        use crate::reefing::{Overshoot, Reefing};
        let c = CanopyChoice {
            canopy: 3,
            D0: None,
            CD0: None,
            n: None,
            beta: None,
            CDA_i: 0.0,
            reefing: Reefing::default().with_overshoot(
                Overshoot { Cx, t_x },
                [Overshoot::NONE; crate::reefing::MAX_REEF],
            ),
        };
        Sizing::new(&c, 100.0, 9.81, 1.2, 10.0).unwrap()
    }

    /// Over-inflation in the element: along held inputs the area reaches C_x·(CDA)0 at the
    /// fill end (the peak), returns in a line to (CDA)0 at the end of over-inflation, a
    /// breakpoint of its own; the phase is Inflated from the fill end.
    #[test]
    fn an_overshooting_canopy_peaks_at_its_fill_end_and_returns() {
        let (v, rho) = ([0.0, 0.0, 80.0], 1.2);
        let mut f = ForceElement::new(overshooting(1.25, 0.4));
        f.line_stretch(0.0, v, rho).unwrap();
        let (t_f, CDA0) = (f.law.t_f, f.sizing.CDA0);
        assert_eq!(f.next_breakpoint(0.0), Some(t_f));
        assert_eq!(f.next_breakpoint(t_f), Some(t_f + 0.4));
        assert_eq!(f.next_breakpoint(t_f + 0.4), None);
        let path = InputPath::held(0.0, v, rho);
        f.advance(&path, t_f + 1.0).unwrap();
        assert_eq!(f.CDA(t_f), 1.25 * CDA0);
        assert_eq!(f.CDA(t_f + 0.2), CDA0 * (1.25 - 0.25 * 0.5));
        assert_eq!((f.CDA(t_f + 0.4), f.CDA(t_f + 0.9)), (CDA0, CDA0));
        assert_eq!(f.dCDA_dt(t_f), -0.25 * CDA0 / 0.4);
        assert_eq!(f.dCDA_dt(t_f + 0.4), 0.0);
        assert_eq!((f.F_max, f.t_O), (0.5 * rho * 1.25 * CDA0 * 6400.0, t_f));
        assert_eq!(f.phase(t_f), Phase::Inflated);
        assert_eq!(f.phase(t_f - 1e-9), Phase::Filling);
    }

    /// With the airspeed rising along a step, F_D may peak inside the return: with C_x =
    /// 1.25, t_x = 2 s and |v| = 80 + 5·s m/s (s since the fill end), F_D ∝ (1.25 -
    /// 0.125·s)·(80 + 5·s)² peaks at s = 4/3 s, above its value at the fill end.
    #[test]
    fn a_peak_inside_the_return_is_found() {
        let rho = 1.2;
        let mut f = ForceElement::new(overshooting(1.25, 2.0));
        f.line_stretch(0.0, [0.0, 0.0, 80.0], rho).unwrap();
        let (t_f, CDA0) = (f.law.t_f, f.sizing.CDA0);
        f.advance(&InputPath::held(0.0, [0.0, 0.0, 80.0], rho), t_f)
            .unwrap();
        let path = InputPath {
            t0: t_f,
            v: [0.0, 0.0, 80.0],
            dv: [0.0, 0.0, 5.0],
            rho,
            drho: 0.0,
        };
        f.advance(&path, t_f + 2.0).unwrap();
        let s = 4.0 / 3.0;
        let want = 0.5 * rho * CDA0 * (1.25 - 0.125 * s) * (80.0 + 5.0 * s).powi(2);
        // bisection to the spacing of doubles; F_D is flat at its peak, so its value is
        // exact to rounding and its instant to about sqrt(eps) of the step
        assert!(
            (f.F_max / want - 1.0).abs() < 1e-14,
            "{} vs {want}",
            f.F_max
        );
        assert!((f.t_O - (t_f + s)).abs() < 1e-7, "{} vs {}", f.t_O, t_f + s);
    }
}
