//! Reefed stages: the paper's filling law (Eqs. 2 and 3) applied once per stage.
//!
//! A canopy opens through K + 1 stages, K = `reef_stages` (0 to [`MAX_REEF`]). Stage 1 starts
//! at line stretch; stage k + 1 starts when the k-th reefing line is cut, `reef_time_k` after
//! line stretch. Each stage grows the drag area it finds to its target (`reef_ratio_k`·(CDA)0
//! while reefed, (CDA)0 for the last) over its own filling time t_f,k = n_k·D0/V(t_k) (Eq. 2
//! with the airspeed at the stage's start and the full canopy's D0, as in CPAS practice),
//! following Eq. 3 with the stage's exponent beta_k, and then holds it until the next stage
//! starts. A stage cut before it has filled hands on the area it reached. With K = 0 this is
//! Eqs. 2 and 3 exactly.
//!
//! Over-inflation (NASA's CPAS practice, which the paper's law lacks): a stage may overshoot
//! its target. It then grows by Eq. 3 to C_x times its target at its fill end and returns
//! linearly to the target over t_x ([`Overshoot`]); C_x = 1 is the paper's law. A cut
//! during the return hands the area at the cut to the next stage, which grows (or shrinks)
//! it to its own target by the same law. Typical values: CPAS fits C_x of about 1.1 to 1.4
//! for the reefed main stages and about 1.1 to 1.2 for the full open main, t_x a fraction
//! of a second to about a second (Ray and Machín, "Simulation of Parachute Inflation
//! Dynamics Using an Eulerian Computational Framework for Fluid-Structure Interfaces
//! Evolving in Time", and the CPAS model memo: Ray, E. S., "Reconstruction of Orion
//! Engineering Development Unit Parachute Inflation Loads", AIAA 2013-1260).

use super::filling::{filling_CDA, ratio_pow, Power, Side};
use super::rules::{non_negative, positive, ParamError};

/// The most reefed stages a canopy may have.
pub const MAX_REEF: usize = 3;

/// The most stages a canopy has (the reefed ones and the full canopy).
pub const STAGES: usize = MAX_REEF + 1;

/// One reefed stage as the user states it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ReefInput {
    /// The stage's drag area over the full one, (CDA)/(CDA)0 \[1\], in (0, 1).
    pub ratio: f64,
    /// When the reefing line is cut (the next stage starts) \[s\] after line stretch.
    pub time: f64,
    /// Filling parameter n_k \[1\] (Eq. 2); `None`: the canopy's n.
    pub n: Option<f64>,
    /// Inflation exponent beta_k \[1\] (Eq. 3); `None`: the canopy's beta.
    pub beta: Option<f64>,
    /// The stage's over-inflation.
    pub over: Overshoot,
}

/// A stage's over-inflation: Eq. 3 grows the area to `Cx` times the stage's target at its
/// fill end, then it returns linearly to the target over `t_x`.
#[allow(non_snake_case)]
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Overshoot {
    /// Over-inflation factor C_x \[1\] (>= 1; 1: none, the paper's law).
    pub Cx: f64,
    /// Time t_x \[s\] of the return to the target (>= 0; > 0 where C_x > 1).
    pub t_x: f64,
}

impl Overshoot {
    /// No over-inflation (the paper's law).
    pub const NONE: Overshoot = Overshoot { Cx: 1.0, t_x: 0.0 };

    /// Checks the rule: C_x finite and >= 1, t_x finite and >= 0, and t_x > 0 where
    /// C_x > 1; `names` are (C_x's, t_x's) for the message.
    fn checked(self, names: (&'static str, &'static str)) -> Result<Overshoot, ParamError> {
        let Overshoot { Cx, t_x } = self;
        non_negative(names.1, t_x)?;
        if !(Cx.is_finite() && Cx >= 1.0) {
            return Err(ParamError::Overshoot { name: names.0, Cx });
        }
        if Cx > 1.0 && t_x == 0.0 {
            return Err(ParamError::NoReturn {
                name: names.1,
                Cx_name: names.0,
                Cx,
            });
        }
        Ok(self)
    }
}

impl Default for Overshoot {
    fn default() -> Self {
        Overshoot::NONE
    }
}

/// The reefing the user chose: the first `stages` entries of `reef` are used, the others
/// are ignored.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Reefing {
    /// Number of reefed stages K, 0..=3 (0: the canopy opens in one stage, Eq. 3).
    pub stages: i32,
    /// The reefed stages in the order they open.
    pub reef: [ReefInput; MAX_REEF],
    /// The full canopy's (last stage's) over-inflation.
    pub full: Overshoot,
}

impl Default for Reefing {
    /// No reefing (the stages' values are placeholders, used only once `stages` counts them).
    fn default() -> Self {
        let stage = |ratio, time| ReefInput {
            ratio,
            time,
            n: None,
            beta: None,
            over: Overshoot::NONE,
        };
        Reefing {
            stages: 0,
            reef: [stage(0.1, 2.0), stage(0.3, 4.0), stage(0.6, 6.0)],
            full: Overshoot::NONE,
        }
    }
}

impl Reefing {
    /// The reefing of the FMUs' parameters: `stages` = reef_stages, then reef_ratio_k,
    /// reef_time_k, reef_n_k and reef_beta_k for k = 1, 2, 3, where n or beta 0 stands for
    /// the canopy's.
    pub fn from_parameters(
        stages: i32,
        ratio: [f64; MAX_REEF],
        time: [f64; MAX_REEF],
        n: [f64; MAX_REEF],
        beta: [f64; MAX_REEF],
    ) -> Reefing {
        let given = |v: f64| (v != 0.0).then_some(v);
        Reefing {
            stages,
            reef: std::array::from_fn(|k| ReefInput {
                ratio: ratio[k],
                time: time[k],
                n: given(n[k]),
                beta: given(beta[k]),
                over: Overshoot::NONE,
            }),
            full: Overshoot::NONE,
        }
    }

    /// The same with over-inflation: the full canopy's `full` and the reefed stages'
    /// `reef` (C_x, t_x of each).
    pub fn with_overshoot(mut self, full: Overshoot, reef: [Overshoot; MAX_REEF]) -> Reefing {
        self.full = full;
        for (r, o) in self.reef.iter_mut().zip(reef) {
            r.over = o;
        }
        self
    }
}

/// The parameters' names, by stage (for messages).
const RATIO: [&str; MAX_REEF] = ["reef_ratio_1", "reef_ratio_2", "reef_ratio_3"];
const TIME: [&str; MAX_REEF] = ["reef_time_1", "reef_time_2", "reef_time_3"];
const N: [&str; MAX_REEF] = ["reef_n_1", "reef_n_2", "reef_n_3"];
const BETA: [&str; MAX_REEF] = ["reef_beta_1", "reef_beta_2", "reef_beta_3"];
const CX: [&str; MAX_REEF] = ["reef_Cx_1", "reef_Cx_2", "reef_Cx_3"];
const T_X: [&str; MAX_REEF] = ["reef_t_x_1", "reef_t_x_2", "reef_t_x_3"];

/// One stage of the opening, with its effective values.
#[allow(non_snake_case)]
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Stage {
    /// The drag area the stage fills to over (CDA)0 \[1\] (1 for the last stage).
    pub ratio: f64,
    /// Start \[s\] after line stretch (0 for the first stage).
    pub start: f64,
    /// Start of the next stage \[s\] after line stretch (infinity for the last).
    pub end: f64,
    /// Filling parameter n_k \[1\].
    pub n: f64,
    /// Inflation exponent beta_k \[1\].
    pub beta: f64,
    /// Over-inflation.
    pub over: Overshoot,
    /// Whether n_k is the stage's own (reef_n_k, from the user's tests) rather than the
    /// canopy's: Eq. 2's validated airspeeds then say nothing about the stage.
    pub own_n: bool,
}

impl Stage {
    /// Whether Eq. 2's validated range covers this stage started at airspeed `V` \[m/s\]:
    /// a stage with its own n_k is the user's, not Eq. 2's.
    pub fn in_validity_range(&self, V: f64) -> bool {
        self.own_n || super::validity::speed_in_range(V)
    }
}

/// The validated stages of one canopy, K + 1 of them.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Stages {
    len: usize,
    stage: [Stage; MAX_REEF + 1],
}

#[allow(non_snake_case)]
impl Stages {
    /// One unreefed stage: the canopy's `n` and `beta` (Eqs. 2 and 3), no over-inflation.
    pub fn unreefed(n: f64, beta: f64) -> Stages {
        let full = Stage {
            ratio: 1.0,
            start: 0.0,
            end: f64::INFINITY,
            n,
            beta,
            over: Overshoot::NONE,
            own_n: false,
        };
        Stages {
            len: 1,
            stage: [full; MAX_REEF + 1],
        }
    }

    /// Validates `r` for a canopy with filling parameter `n`, exponent `beta`, drag area
    /// `CDA_i` \[m2\] at line stretch and full drag area `CDA0` \[m2\]; each message names the
    /// parameter at fault.
    pub fn new(
        r: &Reefing,
        n: f64,
        beta: f64,
        CDA_i: f64,
        CDA0: f64,
    ) -> Result<Stages, ParamError> {
        let K = usize::try_from(r.stages)
            .ok()
            .filter(|&K| K <= MAX_REEF)
            .ok_or(ParamError::ReefStages(r.stages))?;
        let mut s = Stages::unreefed(n, beta);
        s.stage[K.min(MAX_REEF)].over = r.full.checked(("Cx", "t_x"))?;
        for (k, reef) in r.reef.iter().enumerate().take(K) {
            let ratio = reef.ratio;
            if !(ratio > 0.0 && ratio < 1.0) {
                return Err(ParamError::NotAFraction(RATIO[k], ratio));
            }
            let time = positive(TIME[k], reef.time)?;
            if k > 0 {
                increasing(RATIO, k, ratio, s.stage[k - 1].ratio)?;
                increasing(TIME, k, time, s.stage[k].start)?;
            }
            s.stage[k] = Stage {
                ratio,
                start: s.stage[k].start,
                end: time,
                n: positive(N[k], reef.n.unwrap_or(n))?,
                beta: positive(BETA[k], reef.beta.unwrap_or(beta))?,
                over: reef.over.checked((CX[k], T_X[k]))?,
                own_n: reef.n.is_some(),
            };
            s.stage[k + 1].start = time;
        }
        s.len = K + 1;
        if K > 0 && CDA_i > s.stage[0].ratio * CDA0 {
            let CDA_1 = s.stage[0].ratio * CDA0;
            return Err(ParamError::FirstStageArea { CDA_i, CDA_1 });
        }
        Ok(s)
    }

    /// The stages in the order they open (K + 1 of them).
    pub fn as_slice(&self) -> &[Stage] {
        &self.stage[..self.len]
    }

    /// The number of reefed stages K.
    pub fn reefed(&self) -> usize {
        self.len - 1
    }
}

/// Checks that stage `k`'s value `v` exceeds the one before, `prev`.
fn increasing(
    names: [&'static str; MAX_REEF],
    k: usize,
    v: f64,
    prev: f64,
) -> Result<(), ParamError> {
    if v > prev {
        Ok(())
    } else {
        Err(ParamError::NotIncreasing {
            name: names[k],
            v,
            before: names[k - 1],
            prev,
        })
    }
}

/// One stage's drag-area law once it has started: Eq. 3 from the area found at its start to
/// C_x times its target over its filling time (Eq. 2 with the airspeed at its start), back
/// to the target in a straight line over t_x, then the target.
/// (The default, all zero, is a placeholder to be overwritten.)
#[allow(non_snake_case)]
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct StageLaw {
    /// Start \[s\] after line stretch.
    pub start: f64,
    /// Start of the next stage \[s\] (infinity for the last).
    pub end: f64,
    /// Filling time t_f,k = n_k·D0/V(t_k) \[s\] (Eq. 2).
    pub t_f: f64,
    /// Drag area found at the start \[m2\] ((CDA)_i for the first stage).
    pub CDA_start: f64,
    /// Drag area the stage fills to \[m2\].
    pub CDA_target: f64,
    /// Inflation exponent beta_k \[1\].
    pub beta: f64,
    /// Over-inflation factor C_x \[1\] (1: none) and the time of the return t_x \[s\].
    pub Cx: f64,
    pub t_x: f64,
}

#[allow(non_snake_case)]
impl StageLaw {
    /// Stage `s` started with drag area `CDA_start` \[m2\] at airspeed `V` \[m/s\], for a canopy
    /// of nominal diameter `D0` \[m\] and full drag area `CDA0` \[m2\].
    pub fn new(s: &Stage, CDA_start: f64, V: f64, D0: f64, CDA0: f64) -> StageLaw {
        StageLaw {
            start: s.start,
            end: s.end,
            t_f: s.n * D0 / V,
            CDA_start,
            CDA_target: s.ratio * CDA0,
            beta: s.beta,
            Cx: s.over.Cx,
            t_x: s.over.t_x,
        }
    }

    /// The instant the over-inflation has returned to the target \[s\] after line stretch
    /// (the fill end without over-inflation; reached only if before [`StageLaw::end`]).
    pub fn settle_end(&self) -> f64 {
        self.fill_end() + self.t_x
    }

    /// Whether the stage returns to its target before the next one starts.
    pub fn settles(&self) -> bool {
        self.settle_end() < self.end
    }

    /// The drag area at the fill end \[m2\], C_x times the target.
    pub fn CDA_peak(&self) -> f64 {
        self.Cx * self.CDA_target
    }

    /// The instant the stage has filled \[s\] after line stretch (reached only if before
    /// [`StageLaw::end`]).
    pub fn fill_end(&self) -> f64 {
        self.start + self.t_f
    }

    /// Whether the stage fills before the next one starts (else it is cut while filling).
    pub fn fills(&self) -> bool {
        self.fill_end() < self.end
    }

    /// The piece of the law that holds `t` \[s\] after line stretch, inside the stage, with
    /// the one-sided choice at the fill end and at the return's end: from the left the piece
    /// before, from the right the piece after.
    pub fn piece(&self, t: f64, side: Side) -> Piece {
        let past = |edge: f64| match side {
            Side::Left => t > edge,
            Side::Right => t >= edge,
        };
        if past(self.settle_end()) {
            Piece::Held
        } else if past(self.fill_end()) {
            Piece::Returning
        } else {
            Piece::Filling
        }
    }

    /// (CDA)(t) \[m2\] at `t` \[s\] after line stretch by the formula of `piece` (extended
    /// beyond it): Eq. 3 from the area found to C_x times the target, the straight return,
    /// or the target.
    pub fn CDA_on(&self, piece: Piece, t: f64) -> f64 {
        match piece {
            Piece::Held => self.CDA_target,
            Piece::Returning => {
                let back = (t - self.fill_end()) / self.t_x;
                self.CDA_target * (self.Cx - (self.Cx - 1.0) * back)
            }
            Piece::Filling => {
                let r = (t - self.start).max(0.0) / self.t_f;
                filling_CDA(self.CDA_start, self.CDA_peak(), r, Power::of(self.beta))
            }
        }
    }

    /// d(CDA)/dt \[m2/s\] at `t` \[s\] after line stretch by the formula of `piece` (Eq. 3
    /// differentiated, the return's slope, or 0).
    pub fn dCDA_dt_on(&self, piece: Piece, t: f64) -> f64 {
        match piece {
            Piece::Held => 0.0,
            Piece::Returning => (1.0 - self.Cx) * self.CDA_target / self.t_x,
            Piece::Filling => {
                let r = (t - self.start).max(0.0) / self.t_f;
                (self.CDA_peak() - self.CDA_start) * self.beta / self.t_f
                    * ratio_pow(r, self.beta - 1.0)
            }
        }
    }

    /// d(CDA)/dt \[m2/s\] at `t` \[s\] after line stretch, inside the stage, with its
    /// one-sided limits at the kinks named (see [`StageLaw::piece`]).
    pub fn dCDA_dt(&self, t: f64, side: Side) -> f64 {
        self.dCDA_dt_on(self.piece(t, side), t)
    }

    /// (CDA)(t) \[m2\] at `t` \[s\] after line stretch, inside the stage (continuous: the
    /// pieces meet at the kinks).
    pub fn CDA(&self, t: f64) -> f64 {
        self.CDA_on(self.piece(t, Side::Right), t)
    }
}

/// The pieces of a stage's law, between its kinks.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Piece {
    /// Eq. 3, up to the fill end.
    Filling,
    /// The straight return from C_x times the target (over-inflation only).
    Returning,
    /// The target, held until the next stage.
    Held,
}

#[cfg(test)]
mod tests {
    use super::*;

    fn reefing(stages: i32) -> Reefing {
        Reefing {
            stages,
            ..Reefing::default()
        }
    }

    fn error(r: &Reefing, CDA_i: f64) -> String {
        Stages::new(r, 14.0, 1.0, CDA_i, 10.0)
            .unwrap_err()
            .to_string()
    }

    #[test]
    fn no_reefing_is_one_full_stage() {
        let s = Stages::new(&Reefing::default(), 14.0, 1.0, 0.0, 10.0).unwrap();
        assert_eq!(s, Stages::unreefed(14.0, 1.0));
        let [full] = s.as_slice() else {
            panic!("{s:?}")
        };
        assert_eq!(
            (full.ratio, full.start, full.end),
            (1.0, 0.0, f64::INFINITY)
        );
        assert_eq!((full.n, full.beta, s.reefed()), (14.0, 1.0, 0));
    }

    #[test]
    fn reefed_stages_take_their_values_or_the_canopys() {
        let mut r = reefing(2);
        r.reef[1].n = Some(3.0);
        r.reef[0].beta = Some(0.5);
        let s = Stages::new(&r, 14.0, 1.0, 0.0, 10.0).unwrap();
        let [a, b, c] = s.as_slice() else {
            panic!("{s:?}")
        };
        assert_eq!(
            (a.ratio, a.start, a.end, a.n, a.beta),
            (0.1, 0.0, 2.0, 14.0, 0.5)
        );
        assert_eq!(
            (b.ratio, b.start, b.end, b.n, b.beta),
            (0.3, 2.0, 4.0, 3.0, 1.0)
        );
        assert_eq!(
            (c.ratio, c.start, c.end, c.n, c.beta),
            (1.0, 4.0, f64::INFINITY, 14.0, 1.0)
        );
        // a stage with its own n is the user's: Eq. 2's airspeeds do not bound it
        assert_eq!((a.own_n, b.own_n, c.own_n), (false, true, false));
        assert!(b.in_validity_range(10.0) && !a.in_validity_range(10.0));
        assert!(a.in_validity_range(50.0) && !c.in_validity_range(200.0));
    }

    #[test]
    fn bad_stages_are_named() {
        for k in [-1, 4] {
            assert!(error(&reefing(k), 0.0).contains(&format!("reef_stages = {k}")));
        }
        for v in [0.0, 1.0, f64::NAN, -0.5] {
            let mut r = reefing(1);
            r.reef[0].ratio = v;
            assert!(error(&r, 0.0).contains("reef_ratio_1"), "{v}");
        }
        let mut r = reefing(3);
        r.reef[2].ratio = 0.3;
        assert_eq!(
            error(&r, 0.0),
            "reef_ratio_3 = 0.3 must exceed reef_ratio_2 = 0.3"
        );
        let mut r = reefing(2);
        r.reef[1].time = 1.5;
        assert_eq!(
            error(&r, 0.0),
            "reef_time_2 = 1.5 must exceed reef_time_1 = 2"
        );
        let mut r = reefing(1);
        r.reef[0].time = 0.0;
        assert!(error(&r, 0.0).contains("reef_time_1 = 0"));
        r.reef[0].time = f64::INFINITY;
        assert!(error(&r, 0.0).contains("reef_time_1 = inf"));
        let mut r = reefing(2);
        r.reef[1].n = Some(-1.0);
        assert!(error(&r, 0.0).contains("reef_n_2 = -1"));
        r.reef[1].n = None;
        r.reef[1].beta = Some(0.0);
        assert!(error(&r, 0.0).contains("reef_beta_2 = 0"));
        // the drag area at line stretch must not exceed the first stage's (0.1·10 m2)
        assert!(error(&reefing(1), 1.5).contains("reef_ratio_1*(CDA)0 = 1 m2"));
        assert!(Stages::new(&reefing(1), 14.0, 1.0, 1.0, 10.0).is_ok());
        assert!(Stages::new(&reefing(0), 14.0, 1.0, 1.5, 10.0).is_ok());
    }

    #[test]
    fn values_beyond_the_stages_are_ignored() {
        let mut r = reefing(1);
        r.reef[1] = ReefInput {
            ratio: f64::NAN,
            time: -1.0,
            n: Some(0.0),
            beta: Some(f64::NAN),
            over: Overshoot { Cx: 0.5, t_x: -1.0 },
        };
        assert_eq!(Stages::new(&r, 14.0, 1.0, 0.0, 10.0).unwrap().reefed(), 1);
    }

    #[test]
    fn a_stage_grows_from_the_area_it_finds_to_its_target() {
        let s = Stage {
            ratio: 0.5,
            start: 2.0,
            end: 5.0,
            n: 4.0,
            beta: 2.0,
            over: Overshoot::NONE,
            own_n: false,
        };
        let law = StageLaw::new(&s, 1.0, 80.0, 10.0, 8.0);
        assert_eq!(law.t_f, 4.0 * 10.0 / 80.0);
        assert_eq!((law.CDA(1.0), law.CDA(2.0)), (1.0, 1.0));
        assert_eq!(law.CDA(2.0 + 0.25), 1.0 + 3.0 * 0.25);
        assert_eq!((law.CDA(law.fill_end()), law.CDA(4.0)), (4.0, 4.0));
        assert!(law.fills());
        let cut = StageLaw { end: 2.1, ..law };
        assert!(!cut.fills());
        // its slope is Eq. 3 differentiated in the stage's own time, from the area it found:
        // (4 - 1)·2/t_f·(t/t_f) at t = t_f/2 after its start, and at the fill end the left
        // limit 2·3/t_f, the right one 0
        let t_f = law.t_f;
        assert_eq!(
            law.dCDA_dt(2.0 + 0.5 * t_f, Side::Right),
            3.0 * 2.0 / t_f * 0.5
        );
        assert_eq!(law.dCDA_dt(law.fill_end(), Side::Left), 3.0 * 2.0 / t_f);
        assert_eq!(law.dCDA_dt(law.fill_end(), Side::Right), 0.0);
    }

    /// Over-inflation: Eq. 3 to C_x times the target at the fill end, a straight return to
    /// the target over t_x, the slopes of each piece with their sides at both kinks.
    #[test]
    fn an_overshoot_grows_past_the_target_and_returns_in_a_line() {
        let s = Stage {
            ratio: 0.5,
            start: 2.0,
            end: 9.0,
            n: 4.0,
            beta: 2.0,
            over: Overshoot { Cx: 1.25, t_x: 0.5 },
            own_n: false,
        };
        let law = StageLaw::new(&s, 1.0, 80.0, 10.0, 8.0);
        let (t_f, fill, settle) = (law.t_f, law.fill_end(), law.settle_end());
        assert_eq!((settle - fill, law.CDA_peak()), (0.5, 5.0));
        assert!(law.fills() && law.settles());
        assert_eq!(law.CDA(2.0 + 0.5 * t_f), 1.0 + 4.0 * 0.25);
        assert_eq!(law.CDA(fill), 5.0);
        assert_eq!(law.CDA(fill + 0.25), 4.0 * (1.25 - 0.25 * 0.5));
        assert_eq!((law.CDA(settle), law.CDA(8.0)), (4.0, 4.0));
        assert_eq!(law.dCDA_dt(fill, Side::Left), 4.0 * 2.0 / t_f);
        assert_eq!(law.dCDA_dt(fill, Side::Right), -0.25 * 4.0 / 0.5);
        assert_eq!(law.dCDA_dt(settle, Side::Left), -0.25 * 4.0 / 0.5);
        assert_eq!(law.dCDA_dt(settle, Side::Right), 0.0);
        // a stage that starts above its target shrinks to it by the same law
        let shrink = StageLaw::new(
            &Stage {
                over: Overshoot::NONE,
                ..s
            },
            6.0,
            80.0,
            10.0,
            8.0,
        );
        assert_eq!(shrink.CDA(2.0 + 0.5 * t_f), 6.0 - 2.0 * 0.25);
        assert!(shrink.dCDA_dt(2.0 + 0.5 * t_f, Side::Left) < 0.0);
    }

    /// C_x = 1 is the paper's law, whatever t_x: the same areas and slopes, bit for bit.
    #[test]
    fn no_overshoot_is_the_papers_law() {
        let s = Stage {
            ratio: 0.3,
            start: 1.0,
            end: 4.0,
            n: 3.0,
            beta: 1.5,
            over: Overshoot::NONE,
            own_n: false,
        };
        let paper = StageLaw::new(&s, 0.5, 60.0, 9.0, 20.0);
        let with_t_x = StageLaw::new(
            &Stage {
                over: Overshoot { Cx: 1.0, t_x: 0.7 },
                ..s
            },
            0.5,
            60.0,
            9.0,
            20.0,
        );
        for i in 0..=40 {
            let t = 1.0 + 0.1 * f64::from(i);
            assert_eq!(paper.CDA(t).to_bits(), with_t_x.CDA(t).to_bits(), "{t}");
            for side in [Side::Left, Side::Right] {
                let (a, b) = (paper.dCDA_dt(t, side), with_t_x.dCDA_dt(t, side));
                assert_eq!(a.to_bits(), b.to_bits(), "{t} {side:?}");
            }
        }
    }

    #[test]
    fn an_overshoot_needs_a_factor_of_one_or_more_and_a_return() {
        let with = |full: Overshoot, first: Overshoot| {
            let mut r = reefing(1).with_overshoot(full, [Overshoot::NONE; MAX_REEF]);
            r.reef[0].over = first;
            Stages::new(&r, 14.0, 1.0, 0.0, 10.0).map(|s| s.as_slice().to_vec())
        };
        let ok = Overshoot { Cx: 1.2, t_x: 0.4 };
        let stages = with(ok, Overshoot { Cx: 1.0, t_x: 0.3 }).unwrap();
        assert_eq!((stages[0].over.t_x, stages[1].over), (0.3, ok));
        for (full, first, says) in [
            (
                Overshoot { Cx: 0.9, t_x: 0.4 },
                Overshoot::NONE,
                "Cx = 0.9 must be finite and >= 1",
            ),
            (
                Overshoot { Cx: 1.2, t_x: 0.0 },
                Overshoot::NONE,
                "t_x = 0, but Cx = 1.2 > 1",
            ),
            (
                Overshoot { Cx: 1.2, t_x: -1.0 },
                Overshoot::NONE,
                "t_x = -1 must be finite",
            ),
            (
                ok,
                Overshoot {
                    Cx: f64::NAN,
                    t_x: 1.0,
                },
                "reef_Cx_1 = NaN",
            ),
            (
                ok,
                Overshoot { Cx: 1.5, t_x: 0.0 },
                "reef_t_x_1 = 0, but reef_Cx_1 = 1.5",
            ),
        ] {
            let e = with(full, first).unwrap_err().to_string();
            assert!(e.starts_with(says), "{e}");
        }
    }
}
