//! What a run's record of one canopy's stages satisfies, written once for every model: a
//! restored state (an FMU state read back, which is untrusted) is checked against it.

use super::reefing::{Stage, StageLaw, STAGES};

/// The share by which F_D must exceed a recorded maximum to be a new one. F_D is computed
/// to a few ulps, and a held input that a master reads back through its own interpolation
/// (fmpy's of a constant CSV column) moves by an ulp: on the plateau of a full canopy such a
/// rise would move t_O by seconds. F_max is the running maximum to this share, and t_O the
/// instant it was reached.
pub const RISE: f64 = 1e-12;

/// One canopy's record of its stages at the current instant, times since line stretch.
#[allow(non_snake_case)]
#[derive(Clone, Copy, Debug)]
pub struct StageRecord<'a> {
    /// The design's stages, and the canopy's D0 \[m\] and (CDA)0 \[m2\].
    pub stages: &'a [Stage],
    pub D0: f64,
    pub CDA0: f64,
    /// The stage in progress (0 for the first).
    pub stage: usize,
    /// The drag area \[m2\] and airspeed \[m/s\] each stage started with ((0, 0) for those to
    /// come; the first's is line stretch's, which the model checks).
    pub starts: [(f64, f64); STAGES],
    /// Each stage's peak F_D \[N\] and its instant \[s\] ((0, 0) for those to come).
    pub peaks: [(f64, f64); STAGES],
    /// The largest F_D so far \[N\].
    pub F_max: f64,
    /// Now \[s\], and the release \[s\] if the canopy was cut away.
    pub tau: f64,
    pub released: Option<f64>,
    /// The density \[kg/m3\] every stage started in, where the model's is constant.
    pub rho: Option<f64>,
}

#[allow(non_snake_case)]
impl StageRecord<'_> {
    /// The first rule the record breaks, in words, if any:
    /// - the stage exists; each stage after the first starts from the area the one before
    ///   had at its cut (its law from its own start), with airspeed; none is cut after the
    ///   release; stages to come have no start and no peak;
    /// - each started stage's peak lies in the stage's interval and is at least F_D at the
    ///   stage's start (where the density is known);
    /// - F_max is the largest stage peak, to the share [`RISE`] by which a running maximum
    ///   must rise (the models take each maximum with it).
    pub fn check(&self) -> Result<(), &'static str> {
        let Some(now) = self.stages.get(self.stage) else {
            return Err("a stage the design does not have");
        };
        let end = self.released.map_or(self.tau, |r| r.min(self.tau));
        // a cut is taken at t_ls + its time, read back as t - t_ls: rounding of the larger
        let slack = 1e3 * f64::EPSILON * self.tau.abs().max(1.0);
        if self.tau + slack < now.start || end + slack < now.start {
            return Err("a stage started after the current time or the release");
        }
        for k in 0..STAGES {
            self.check_stage(k, end, slack)?;
        }
        let highest = self.peaks.iter().fold(0.0, |a: f64, p| a.max(p.0));
        let (lo, hi) = (highest / (1.0 + RISE), highest * (1.0 + RISE));
        if !(lo <= self.F_max && self.F_max <= hi) {
            return Err("an F_max other than the largest stage peak");
        }
        Ok(())
    }

    /// Stage `k`'s start and peak, the record ending at `end` \[s\].
    fn check_stage(&self, k: usize, end: f64, slack: f64) -> Result<(), &'static str> {
        let ((A, V), (F, t_O)) = (self.starts[k], self.peaks[k]);
        if k > self.stage {
            return match (A, V, F, t_O) == (0.0, 0.0, 0.0, 0.0) {
                true => Ok(()),
                false => Err("a start or a peak of a stage to come"),
            };
        }
        let s = &self.stages[k];
        if k > 0 {
            let (A0, V0) = self.starts[k - 1];
            let before = StageLaw::new(&self.stages[k - 1], A0, V0, self.D0, self.CDA0);
            if A != before.CDA(before.end) {
                return Err(
                    "a stage starting from another area than the one before had at its cut",
                );
            }
            if !(V > 0.0 && V.is_finite()) {
                return Err("a stage starting without airspeed");
            }
        }
        let last = if k < self.stage { s.end.min(end) } else { end };
        if !(F >= 0.0 && s.start <= t_O + slack && t_O <= last + slack) {
            return Err("a stage's peak outside the stage");
        }
        if self.rho.is_some_and(|rho| F < 0.5 * rho * A * V * V) {
            return Err("a stage's peak below F_D at its start");
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests;
