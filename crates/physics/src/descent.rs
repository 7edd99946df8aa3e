//! A descent from release to touchdown: a point mass under a drogue and a main canopy, in
//! a standard atmosphere and a wind profile.
//!
//! A ground frame: x east, y north, h up (altitude above the ground; the release point is
//! x = y = 0, h = h0). With u = v - w(h) the velocity relative to the air (w the horizontal
//! wind) the state y = (x, y, h, v_x, v_y, v_z) follows
//!
//!   m·dv/dt = -m·g·e_h - ½·ρ(h)·(CDA_v + Σ_c (CDA)_c(t))·|u|·u,
//!
//! where each canopy c's drag area (CDA)_c follows its stages ([`crate::reefing`]) from its
//! line stretch: Eq. 3 per stage with t_f,k = n_k·D0/|u| at the stage's start (Eq. 2, as
//! the force element defines it), over-inflation if given, 0 once released. The drogue
//! stretches its lines `t_ls` after release; the main is triggered at a time or when h
//! falls through an altitude, and stretches its lines `lag` later; the drogue may be cut
//! away at the main's line stretch.
//!
//! Every event is located exactly and integration restarts there ([`run`]): the time
//! events (each line stretch, the trigger by time, the release, each cut, fill end and
//! over-inflation's end) end a segment at their instant; the state events (touchdown h = 0,
//! the trigger altitude, each wind level and layer base, the apex) by root finding on the
//! integrator's dense output. Between events the right-hand side is smooth ([`motion`]).
//! Each stage's peak drag force is the largest of its local maxima (roots of dF_D/dt) and
//! its values at the ends of the segments it spans.

pub mod canopy_run;
pub mod course;
pub mod motion;
pub mod now;
pub mod restore;
pub mod run;
pub mod sample;

use super::atmosphere::Atmosphere;
use super::dopri::SolverError;
use super::params::Sizing;
use super::rules::{non_negative, positive, ParamError};
use super::wind::Wind;
use std::fmt;

pub use canopy_run::CanopyRun;
pub use course::{Course, Event};
pub use now::CanopyNow;
pub use restore::Saved;
pub use run::{Descent, Segment, Touchdown};

/// The relative tolerance at which a descent meets its validation against the independent
/// reference (tests/integration/descent.rs: touchdown, landing point and every stage's peak
/// to 1e-8, every peak's instant to 1e-7 s; at 1e-10 a flat peak's instant was 1.5e-7 s
/// off).
pub const DEFAULT_RTOL: f64 = 1e-11;

/// The canopies, by index.
pub const DROGUE: usize = 0;
pub const MAIN: usize = 1;
/// The canopies' names (their variables' prefixes without the underscore).
pub const NAMES: [&str; 2] = ["drogue", "main"];

/// When the main is triggered.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Trigger {
    /// At this time \[s\] after release.
    After(f64),
    /// When h falls through this altitude \[m\] above the ground.
    Below(f64),
}

/// The drogue: its canopy, its line stretch after release, and whether it is cut away at
/// the main's line stretch.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Drogue {
    pub sizing: Sizing,
    /// Line stretch \[s\] after release.
    pub t_ls: f64,
    /// Whether it is cut away at the main's line stretch.
    pub release: bool,
}

/// The main: its canopy, its trigger, and its line stretch `lag` \[s\] after the trigger.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Main {
    pub sizing: Sizing,
    pub trigger: Trigger,
    pub lag: f64,
}

/// A descent's design: the vehicle, where and how it is released, the air, the canopies.
#[allow(non_snake_case)]
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Design {
    /// Mass m \[kg\].
    pub m: f64,
    /// Gravity g \[m/s2\].
    pub g: f64,
    /// The vehicle's own drag area \[m2\].
    pub CDA_v: f64,
    /// Release altitude h0 \[m\] above the ground.
    pub h0: f64,
    /// Velocity at release (v_x0, v_y0, v_z0) \[m/s\].
    pub v0: [f64; 3],
    pub atmosphere: Atmosphere,
    pub wind: Wind,
    /// None: no drogue.
    pub drogue: Option<Drogue>,
    pub main: Main,
}

/// Why a descent cannot be computed.
#[derive(Clone, Debug, PartialEq)]
pub enum DescentError {
    /// A parameter breaks its rule.
    Param(ParamError),
    /// The release altitude is not above the main's trigger altitude.
    TriggerBelowRelease { h0: f64, h_trigger: f64 },
    /// The release altitude is above the atmosphere's top.
    AboveAtmosphere { h: f64, h_max: f64, t: f64 },
    /// A canopy's line stretch or cut at zero airspeed (its filling time would be infinite).
    StillAir {
        canopy: usize,
        what: &'static str,
        t: f64,
    },
    /// The integrator failed.
    Solver(SolverError),
}

impl From<ParamError> for DescentError {
    fn from(e: ParamError) -> Self {
        DescentError::Param(e)
    }
}

impl From<SolverError> for DescentError {
    fn from(e: SolverError) -> Self {
        DescentError::Solver(e)
    }
}

impl fmt::Display for DescentError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            DescentError::Param(e) => e.fmt(f),
            DescentError::TriggerBelowRelease { h0, h_trigger } => write!(
                f,
                "h0 = {h0} m must be above main_h_trigger = {h_trigger} m (the main's \
                 trigger altitude would never be crossed)"
            ),
            DescentError::AboveAtmosphere { h, h_max, t } => write!(
                f,
                "h = {h} m at t = {t} s is above the atmosphere's top ({h_max} m above \
                 the ground: 86 km above sea level)"
            ),
            DescentError::StillAir { canopy, what, t } => write!(
                f,
                "the {} canopy's {what} at t = {t} s finds zero airspeed (its filling time \
                 n*D0/|u| would be infinite)",
                NAMES[*canopy]
            ),
            DescentError::Solver(e) => e.fmt(f),
        }
    }
}

impl std::error::Error for DescentError {}

impl Design {
    /// Checks what the parts' own constructors do not: the vehicle, the release, the
    /// triggers (each message names the parameter).
    pub fn check(&self) -> Result<(), DescentError> {
        positive("m", self.m)?;
        positive("g", self.g)?;
        non_negative("CDA_v", self.CDA_v)?;
        positive("h0", self.h0)?;
        for (name, v) in ["v_x0", "v_y0", "v_z0"].into_iter().zip(self.v0) {
            if !v.is_finite() {
                return Err(ParamError::OutOfRange {
                    name,
                    v,
                    min: f64::MIN,
                    max: f64::MAX,
                    what: "a velocity",
                }
                .into());
            }
        }
        let h_max = self.atmosphere.h_max();
        if self.h0 > h_max {
            return Err(DescentError::AboveAtmosphere {
                h: self.h0,
                h_max,
                t: 0.0,
            });
        }
        if let Some(d) = &self.drogue {
            non_negative("drogue_t_ls", d.t_ls)?;
        }
        non_negative("main_lag", self.main.lag)?;
        match self.main.trigger {
            Trigger::After(t) => {
                non_negative("main_t_trigger", t)?;
            }
            Trigger::Below(h) => {
                positive("main_h_trigger", h)?;
                if self.h0 <= h {
                    return Err(DescentError::TriggerBelowRelease {
                        h0: self.h0,
                        h_trigger: h,
                    });
                }
            }
        }
        Ok(())
    }

    /// The canopy `c`'s sizing, if it is used.
    pub fn sizing(&self, c: usize) -> Option<&Sizing> {
        match c {
            DROGUE => self.drogue.as_ref().map(|d| &d.sizing),
            _ => Some(&self.main.sizing),
        }
    }
}

#[cfg(test)]
mod tests;
