//! The right-hand side of a descent between two events: which canopy pulls by which piece
//! of its law, which wind piece and atmosphere layer hold (fixed over a segment, so the
//! right-hand side is smooth there and each formula extends past its kink for a step that
//! overshoots one), and the drag force of each canopy with its time derivative.

use super::Design;
use crate::dopri::State;
use crate::reefing::{Piece, StageLaw};

/// The state (x, y, h, v_x, v_y, v_z) \[m, m/s\].
pub type Y6 = State<6>;

/// A canopy that pulls: its line stretch \[s\], its stage's law and the piece of it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Open {
    pub t_ls: f64,
    pub law: StageLaw,
    pub piece: Piece,
}

impl Open {
    /// (CDA)(t) \[m2\] at time `t` \[s\] (since release).
    #[allow(non_snake_case)]
    pub fn CDA(&self, t: f64) -> f64 {
        self.law.CDA_on(self.piece, t - self.t_ls)
    }

    /// d(CDA)/dt \[m2/s\] at time `t` \[s\].
    #[allow(non_snake_case)]
    pub fn dCDA_dt(&self, t: f64) -> f64 {
        self.law.dCDA_dt_on(self.piece, t - self.t_ls)
    }
}

/// What holds over a segment.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Config {
    /// Each canopy's law while it pulls (None: stowed or released).
    pub canopy: [Option<Open>; 2],
    /// The wind's piece ([`crate::wind::Wind::piece`]).
    pub wind: usize,
    /// The atmosphere's layer ([`crate::atmosphere::Atmosphere::layer`]).
    pub layer: usize,
}

/// The air as the vehicle meets it at one instant.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Flow {
    /// Velocity relative to the air u = v - w \[m/s\].
    pub u: [f64; 3],
    /// |u|² \[m2/s2\].
    pub speed2: f64,
    /// ρ \[kg/m3\] and dρ/dh \[kg/m4\].
    pub rho: f64,
    pub drho_dh: f64,
    /// dw/dh \[1/s\] (east, north).
    pub dw_dh: [f64; 2],
}

/// A design and what holds over one segment: the right-hand side and the drag forces.
#[derive(Clone, Copy, Debug)]
pub struct Motion<'a> {
    pub design: &'a Design,
    pub config: Config,
}

#[allow(non_snake_case)]
impl Motion<'_> {
    /// The air at state `y`.
    pub fn flow(&self, y: &Y6) -> Flow {
        let d = self.design;
        let (w, dw_dh) = d.wind.at_in(self.config.wind, y[2]);
        let (rho, drho_dh) = d.atmosphere.rho_slope_in(self.config.layer, y[2]);
        let u = [y[3] - w[0], y[4] - w[1], y[5]];
        Flow {
            u,
            speed2: u[0] * u[0] + u[1] * u[1] + u[2] * u[2],
            rho,
            drho_dh,
            dw_dh,
        }
    }

    /// The drag area of everything that pulls at time `t` \[m2\] (vehicle and canopies).
    pub fn CDA(&self, t: f64) -> f64 {
        let canopies = self.config.canopy.iter().flatten();
        canopies.fold(self.design.CDA_v, |a, o| a + o.CDA(t))
    }

    /// dy/dt at (`t`, `y`).
    pub fn rhs(&self, t: f64, y: &Y6) -> Y6 {
        let f = self.flow(y);
        let k = -0.5 * f.rho * self.CDA(t) * f.speed2.sqrt() / self.design.m;
        [
            y[3],
            y[4],
            y[5],
            k * f.u[0],
            k * f.u[1],
            k * f.u[2] - self.design.g,
        ]
    }

    /// Canopy `c`'s drag force F_D = ½·ρ·(CDA)·|u|² \[N\] at (`t`, `y`) (0 unless it pulls).
    pub fn F_D(&self, c: usize, t: f64, y: &Y6) -> f64 {
        match &self.config.canopy[c] {
            Some(o) => {
                let f = self.flow(y);
                0.5 * f.rho * o.CDA(t) * f.speed2
            }
            None => 0.0,
        }
    }

    /// dF_D/dt \[N/s\] of canopy `c` at (`t`, `y`) with slope `dy` = rhs(t, y):
    /// ½·(dρ/dh·v_z·(CDA)·|u|² + ρ·d(CDA)/dt·|u|² + 2·ρ·(CDA)·u·du/dt), where
    /// du/dt = dv/dt - dw/dh·v_z (0 unless it pulls).
    pub fn dF_D_dt(&self, c: usize, t: f64, y: &Y6, dy: &Y6) -> f64 {
        let Some(o) = &self.config.canopy[c] else {
            return 0.0;
        };
        let f = self.flow(y);
        let du = [dy[3] - f.dw_dh[0] * y[5], dy[4] - f.dw_dh[1] * y[5], dy[5]];
        let u_du = f.u[0] * du[0] + f.u[1] * du[1] + f.u[2] * du[2];
        let CDA = o.CDA(t);
        0.5 * (f.drho_dh * y[5] * CDA * f.speed2
            + f.rho * o.dCDA_dt(t) * f.speed2
            + 2.0 * f.rho * CDA * u_du)
    }
}
