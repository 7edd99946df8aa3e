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

use super::filling::{filling_CDA, ratio_pow, Power, Side};
use super::rules::{positive, ParamError};

/// The most reefed stages a canopy may have.
pub const MAX_REEF: usize = 3;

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
}

/// The reefing the user chose: the first `stages` entries of `reef` are used, the others
/// are ignored.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Reefing {
    /// Number of reefed stages K, 0..=3 (0: the canopy opens in one stage, Eq. 3).
    pub stages: i32,
    /// The reefed stages in the order they open.
    pub reef: [ReefInput; MAX_REEF],
}

impl Default for Reefing {
    /// No reefing (the stages' values are placeholders, used only once `stages` counts them).
    fn default() -> Self {
        let stage = |ratio, time| ReefInput {
            ratio,
            time,
            n: None,
            beta: None,
        };
        Reefing {
            stages: 0,
            reef: [stage(0.1, 2.0), stage(0.3, 4.0), stage(0.6, 6.0)],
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
            }),
        }
    }
}

/// The parameters' names, by stage (for messages).
const RATIO: [&str; MAX_REEF] = ["reef_ratio_1", "reef_ratio_2", "reef_ratio_3"];
const TIME: [&str; MAX_REEF] = ["reef_time_1", "reef_time_2", "reef_time_3"];
const N: [&str; MAX_REEF] = ["reef_n_1", "reef_n_2", "reef_n_3"];
const BETA: [&str; MAX_REEF] = ["reef_beta_1", "reef_beta_2", "reef_beta_3"];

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
}

/// The validated stages of one canopy, K + 1 of them.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Stages {
    len: usize,
    stage: [Stage; MAX_REEF + 1],
}

#[allow(non_snake_case)]
impl Stages {
    /// One unreefed stage: the canopy's `n` and `beta` (Eqs. 2 and 3).
    pub fn unreefed(n: f64, beta: f64) -> Stages {
        let full = Stage {
            ratio: 1.0,
            start: 0.0,
            end: f64::INFINITY,
            n,
            beta,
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
/// its target over its filling time (Eq. 2 with the airspeed at its start), then the target.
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
        }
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

    /// d(CDA)/dt \[m2/s\] at `t` \[s\] after line stretch, inside the stage (Eq. 3
    /// differentiated), with its one-sided limit at the fill end named: the filling law's
    /// slope from the left, 0 (filled) from the right.
    pub fn dCDA_dt(&self, t: f64, side: Side) -> f64 {
        let filled = match side {
            Side::Left => t > self.fill_end(),
            Side::Right => t >= self.fill_end(),
        };
        if filled {
            0.0
        } else {
            let r = (t - self.start).max(0.0) / self.t_f;
            (self.CDA_target - self.CDA_start) * self.beta / self.t_f
                * ratio_pow(r, self.beta - 1.0)
        }
    }

    /// (CDA)(t) \[m2\] at `t` \[s\] after line stretch, inside the stage (Eq. 3 from its start,
    /// then its target).
    pub fn CDA(&self, t: f64) -> f64 {
        if t >= self.fill_end() {
            self.CDA_target
        } else {
            let r = (t - self.start).max(0.0) / self.t_f;
            filling_CDA(self.CDA_start, self.CDA_target, r, Power::of(self.beta))
        }
    }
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
}
