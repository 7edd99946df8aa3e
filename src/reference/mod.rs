//! Solutions of Eq. 6 that the FMU is *measured against*; they are not used by the FMU.
//!
//! - [`rk4`]: an independent high-accuracy reference (classical RK4 on a fine fixed grid, no
//!   closed form, its own event searches). It shares no solver or event code with
//!   [`crate::physics::trajectory`], only the parameter derivation ([`Parachute`]).
//! - [`fixed_step`]: the paper's own method (explicit integration at a fixed time step,
//!   events sampled at the steps), kept plain as the baseline of benchmarks and reports.
//!
//! Pure Rust; nothing about FMI.

pub mod fixed_step;
pub mod rk4;

use crate::physics::Parachute;

/// The events of one descent, as a method computes them.
#[allow(non_snake_case)]
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Events {
    /// Largest drag force F_max \[N\] over the run.
    pub F_max: f64,
    /// Its instant t_O \[s\] since line stretch.
    pub t_O: f64,
    /// F_max/(m·g) - 1 \[1\].
    pub a_max_g: f64,
    /// First instant t >= t_f with |V/V_t - 1| <= SF - 1 \[s\] (NaN if not reached).
    pub t_steady: f64,
    /// Distance travelled until t_steady \[m\] (NaN if not reached).
    pub x_steady: f64,
}

/// dV/dt of Eq. 6 \[m/s2\], written out again here from Eqs. 3-5 so that the references share
/// no code with the physics core but the parameters.
#[allow(non_snake_case)]
pub(crate) fn dV_dt(p: &Parachute, t: f64, V: f64) -> f64 {
    let cda = if t < p.t_f {
        p.CDA_i + (p.CDA0 - p.CDA_i) * (t.max(0.0) / p.t_f).powf(p.beta)
    } else {
        p.CDA0
    };
    p.g - 0.5 * p.rho * cda * V * V / p.m
}

/// Whether `V` \[m/s\] is steady by the factor SF: |V/V_t - 1| <= SF - 1.
#[allow(non_snake_case)]
pub(crate) fn is_steady(p: &Parachute, V: f64) -> bool {
    (V / p.V_t - 1.0).abs() <= p.SF - 1.0
}
