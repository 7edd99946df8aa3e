//! Solutions of Eq. 6 that the FMU is *measured against*; they are not used by the FMU.
//!
//! - [`rk4`]: an independent high-accuracy reference (classical RK4 on a fine fixed grid, no
//!   closed form, its own event searches). It shares no code with [`parachute_physics`]: with
//!   [`Params::derive`] it also derives D0, t_f, (CDA)0 and V_t itself from its own reading of
//!   Table 1 (the transcribed data, data/canopies.csv, is all it shares).
//! - [`staged`]: the same kind of reference for reefed designs (stages, cuts, skipped
//!   stages), with its own staged drag-area law and its own searches.
//! - [`descent`]: the same kind of reference for the descent in three dimensions (drogue,
//!   reefed main, triggers, the standard atmosphere, wind, over-inflation, touchdown).
//! - [`fixed_step`]: the paper's own method (explicit integration at a fixed time step,
//!   events sampled at the steps), kept plain as the baseline of benchmarks and reports.
//!
//! Pure Rust; nothing about FMI.

pub mod descent;
pub mod fixed_step;
pub mod rk4;
pub mod staged;

use parachute_physics::Parachute;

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

/// The parameters the references integrate with. [`Params::derive`] is the independent
/// derivation (its own reading of Table 1 and its own Eqs. 2, 3 and 8); `From<&Parachute>`
/// takes the physics core's, for the references' other uses.
#[allow(non_snake_case)]
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Params {
    pub m: f64,
    pub V0: f64,
    pub rho: f64,
    pub g: f64,
    pub SF: f64,
    pub D0: f64,
    /// Filling parameter n \[1\] (Eq. 2).
    pub n: f64,
    pub beta: f64,
    pub CDA0: f64,
    pub CDA_i: f64,
    pub t_f: f64,
    pub V_t: f64,
}

impl From<&Parachute> for Params {
    fn from(p: &Parachute) -> Params {
        Params {
            m: p.m,
            V0: p.V0,
            rho: p.rho,
            g: p.g,
            SF: p.SF,
            D0: p.D0,
            n: p.n,
            beta: p.beta,
            CDA0: p.CDA0,
            CDA_i: p.CDA_i,
            t_f: p.t_f,
            V_t: p.V_t,
        }
    }
}

/// A descent as the user states it (the FMU's parameters), for [`Params::derive`].
#[allow(non_snake_case)]
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Case {
    /// Table 1's number.
    pub canopy: i32,
    pub m: f64,
    pub V0: f64,
    pub V_s: f64,
    pub rho: f64,
    pub g: f64,
    pub SF: f64,
    /// Overrides of the sizing and of Table 1's values.
    pub D0: Option<f64>,
    pub CD0: Option<f64>,
    pub n: Option<f64>,
    pub beta: Option<f64>,
    pub CDA_i: f64,
}

impl Case {
    /// The paper's case for `canopy` at (m, V0): rho = 1.2, g = 9.81, V_s = 10, SF = 1.01.
    #[allow(non_snake_case)]
    pub fn paper(canopy: i32, m: f64, V0: f64) -> Case {
        Case {
            canopy,
            m,
            V0,
            V_s: 10.0,
            rho: 1.2,
            g: 9.81,
            SF: 1.01,
            D0: None,
            CD0: None,
            n: None,
            beta: None,
            CDA_i: 0.0,
        }
    }
}

/// This module's own reading of Table 1 (data/canopies.csv, the transcribed data): for
/// canopy `no`, (CD0 at the middle of the range, n, beta by the class).
pub(crate) fn table_1(no: i32) -> (f64, f64, f64) {
    let row = include_str!("../../../../data/canopies.csv")
        .lines()
        .filter(|l| !l.starts_with('#'))
        .skip(1)
        .map(|l| l.split(',').collect::<Vec<_>>())
        .find(|c| c[0] == no.to_string())
        .unwrap_or_else(|| panic!("canopy {no} is not in Table 1"));
    let num = |s: &str| s.parse::<f64>().expect("a number in data/canopies.csv");
    let beta = if row[2] == "slotted" { 1.0 } else { 2.0 };
    ((num(row[3]) + num(row[4])) / 2.0, num(row[5]), beta)
}

impl Params {
    /// The independent derivation: Table 1 read here, Eq. 8 (m g = ½ rho CD0 (pi D0²/4) V_s²)
    /// solved for D0, (CDA)0 = CD0 pi D0²/4, Eq. 2 t_f = n D0/V0 and V_t = sqrt(2 m g/(rho
    /// (CDA)0)), each written out here.
    #[allow(non_snake_case)]
    pub fn derive(c: &Case) -> Params {
        let (cd0, n, beta) = table_1(c.canopy);
        let CD0 = c.CD0.unwrap_or(cd0);
        let area_per_D0_sq = std::f64::consts::FRAC_PI_4;
        let D0 = c.D0.unwrap_or_else(|| {
            (c.m * c.g / (0.5 * c.rho * CD0 * area_per_D0_sq * c.V_s * c.V_s)).sqrt()
        });
        let CDA0 = CD0 * area_per_D0_sq * D0 * D0;
        Params {
            m: c.m,
            V0: c.V0,
            rho: c.rho,
            g: c.g,
            SF: c.SF,
            D0,
            n: c.n.unwrap_or(n),
            beta: c.beta.unwrap_or(beta),
            CDA0,
            CDA_i: c.CDA_i,
            t_f: c.n.unwrap_or(n) * D0 / c.V0,
            V_t: (2.0 * c.m * c.g / (c.rho * CDA0)).sqrt(),
        }
    }
}

/// dV/dt of Eq. 6 \[m/s2\], written out again here from Eqs. 3-5 so that the references share
/// no code with the physics core.
#[allow(non_snake_case)]
pub(crate) fn dV_dt(p: &Params, t: f64, V: f64) -> f64 {
    let cda = if t < p.t_f {
        p.CDA_i + (p.CDA0 - p.CDA_i) * (t.max(0.0) / p.t_f).powf(p.beta)
    } else {
        p.CDA0
    };
    p.g - 0.5 * p.rho * cda * V * V / p.m
}

/// Whether `V` \[m/s\] is steady by the factor SF: |V/V_t - 1| <= SF - 1 (the references'
/// own copy of the criterion).
#[allow(non_snake_case)]
pub(crate) fn is_steady(p: &Params, V: f64) -> bool {
    (V / p.V_t - 1.0).abs() <= p.SF - 1.0
}
