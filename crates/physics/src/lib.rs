//! The physics core: pure Rust, no FFI, nothing about FMI (this crate depends on nothing).
//!
//! - [`atmosphere`]: constant density, or the U.S. Standard Atmosphere 1976.
//! - [`canopy`]: Table 1 of the paper.
//! - [`params`]: inputs, validation, sizing (Eq. 8), filling time (Eq. 2), drag area (Eq. 3).
//! - [`dopri`]: the Dormand–Prince integrators: DOPRI5 (the paper's descent) and DOP853 (a
//!   descent in three dimensions).
//! - [`descent`]: a descent in three dimensions from release to touchdown: a drogue and a
//!   reefed main, triggers, the standard atmosphere, wind, over-inflation.
//! - [`closed_form`]: the exact solution with constant drag area.
//! - [`trajectory`]: one descent with its events.
//! - [`force`]: the canopy as a force element on a vehicle (ParachuteForce).
//! - [`derivatives`]: analytic time and parameter derivatives (output and directional
//!   derivatives, event indicators).
//! - [`record`]: what a run's record of its stages satisfies (restored states are checked).
//! - [`reefing`]: reefed stages, Eq. 2 and 3 per stage.
//! - [`validity`]: where Eq. 2 is validated (line-stretch velocity, mass ratio).
//! - [`wind`]: the horizontal wind as a profile in altitude.
#![forbid(unsafe_code)]
// Names follow the paper's nomenclature (V0, t_f, CD0, F_D, ...).
#![allow(non_snake_case)]

pub mod atmosphere;
pub mod canopy;
pub mod closed_form;
pub mod derivatives;
pub mod descent;
pub mod dopri;
pub mod filling;
pub mod force;
pub mod params;
pub mod record;
pub mod reefing;
pub mod rules;
pub mod trajectory;
pub mod validity;
pub mod wind;

pub use canopy::{Canopy, CanopyClass, CANOPIES};
pub use params::{Inputs, Parachute};
pub use rules::ParamError;
pub use trajectory::{Sample, Shock, Trajectory};
