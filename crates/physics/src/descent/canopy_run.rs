//! One canopy's course through a descent: its line stretch, the stages it started, its
//! release and its stage peaks, and what pulls from an instant on. Below the course
//! ([`super::course`]) and the outputs ([`super::now`]), which both read it.

use super::motion::Open;
use crate::force::STAGES;
use crate::reefing::{Piece, StageLaw};

/// One canopy's course: line stretch, the stages it started, release, its peaks.
#[allow(non_snake_case)]
#[derive(Clone, Debug, PartialEq)]
pub struct CanopyRun {
    /// Line stretch \[s\] since release, with the altitude \[m\] and airspeed \[m/s\] there.
    pub t_ls: Option<f64>,
    pub h_ls: f64,
    pub V_ls: f64,
    /// The stage in progress (0 until line stretch).
    pub stage: usize,
    /// The laws of the stages started so far (0..=stage).
    pub laws: [StageLaw; STAGES],
    /// The airspeed \[m/s\] each stage started with (0 for those to come).
    pub V_start: [f64; STAGES],
    /// Release (cut-away) \[s\] since release of the vehicle.
    pub released: Option<f64>,
    /// Each stage's peak drag force \[N\] and its instant \[s\] since line stretch.
    pub peaks: [(f64, f64); STAGES],
    /// Each value that raised its stage's peak: (t \[s\] since release, F_D \[N\], stage), in
    /// time order; with F_D(t) they give the running maxima at any instant.
    pub rises: Vec<(f64, f64, usize)>,
}

impl CanopyRun {
    pub(super) fn new() -> CanopyRun {
        CanopyRun {
            t_ls: None,
            h_ls: 0.0,
            V_ls: 0.0,
            stage: 0,
            laws: [StageLaw::default(); STAGES],
            V_start: [0.0; STAGES],
            released: None,
            peaks: [(0.0, 0.0); STAGES],
            rises: Vec::new(),
        }
    }

    /// The canopy's law in progress, with its line stretch, while it pulls.
    pub(super) fn pulling(&self) -> Option<(f64, &StageLaw)> {
        match (self.t_ls, self.released) {
            (Some(t_ls), None) => Some((t_ls, &self.laws[self.stage])),
            _ => None,
        }
    }

    /// What pulls from `t` on (the pieces taken from the right of `t`).
    pub(super) fn open(&self, t: f64) -> Option<Open> {
        let (t_ls, law) = self.pulling()?;
        let piece = if t >= t_ls + law.settle_end() {
            Piece::Held
        } else if t >= t_ls + law.fill_end() {
            Piece::Returning
        } else {
            Piece::Filling
        };
        Some(Open {
            t_ls,
            law: *law,
            piece,
        })
    }

    /// The canopy's next kink or cut after `t` \[s\].
    pub(super) fn next_time(&self, t: f64) -> f64 {
        let Some((t_ls, law)) = self.pulling() else {
            return f64::INFINITY;
        };
        [law.end, law.fill_end(), law.settle_end()]
            .into_iter()
            .map(|tau| t_ls + tau)
            .filter(|&at| at > t && at <= t_ls + law.end)
            .fold(f64::INFINITY, f64::min)
    }

    /// Records `F` at `t` for the stage in progress if it raises the stage's peak.
    pub fn record(&mut self, t: f64, F: f64) {
        let (Some(t_ls), k) = (self.t_ls, self.stage) else {
            return;
        };
        if F > self.peaks[k].0 {
            self.peaks[k] = (F, t - t_ls);
            self.rises.push((t, F, k));
        }
    }
}
