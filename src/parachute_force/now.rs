//! ParachuteForce's outputs at the current instant: the element's values for the inputs
//! now, by value reference.

use super::drive::Drive;
use crate::parachute_force_description::{block_vr, vr};
use crate::physics::force::{ForceElement, LineStretch};

/// The values at the current instant.
pub(super) struct Now<'a> {
    /// The element, with a pending line stretch applied (then a copy).
    pub(super) el: &'a ForceElement,
    pub(super) t: f64,
    /// The drag force and its magnitude of the current inputs.
    pub(super) F: [f64; 3],
    pub(super) F_D: f64,
}

impl<'a> Now<'a> {
    /// The values of element `el` at `t` with the inputs `d`.
    #[inline]
    pub(super) fn new(el: &'a ForceElement, t: f64, d: &Drive) -> Self {
        let (F, F_D) = el.drag(t, &d.v, d.rho);
        Now { el, t, F, F_D }
    }

    /// Output or calculated parameter `r` (None: `r` is neither).
    #[inline(always)]
    pub(super) fn output(&self, r: u32) -> Option<f64> {
        let el = self.el;
        // Only t_ls and t_f read the line stretch (zeros while stowed), so it is read in
        // their arms: copied out of its Option before the match, it would be copied for
        // every value asked for, the outputs of a master's hot path (F_x, F_y, F_z, F_D)
        // among them.
        let ls = |field: fn(&LineStretch) -> f64| el.deployed.as_ref().map_or(0.0, field);
        Some(match r {
            vr::F_x => self.F[0],
            vr::F_y => self.F[1],
            vr::F_z => self.F[2],
            vr::F_D => self.F_D,
            vr::CDA => el.CDA(self.t),
            vr::t_ls => ls(|l| l.t_ls),
            vr::t_f => ls(|l| l.t_f),
            // the opening shock with the current F_D taken in
            vr::F_max => el.shock_with(self.t, self.F_D).0,
            vr::t_O => el.shock_with(self.t, self.F_D).1,
            _ if stage_output(r).is_some() => {
                let (k, peak) = stage_output(r).unwrap_or_default();
                let (F, t) = el.stage_shock_with(k, self.t, self.F_D);
                if peak {
                    F
                } else {
                    t
                }
            }
            vr::D0 => el.sizing.D0,
            vr::CD0 => el.sizing.CD0,
            vr::n => el.sizing.n,
            vr::beta => el.sizing.beta,
            vr::CDA0 => el.sizing.CDA0,
            _ => return None,
        })
    }
}

/// F_max_k and t_O_k by value reference: the stage (0 for the first) and whether it is the
/// force (or its instant).
#[inline]
pub(super) fn stage_output(r: u32) -> Option<(usize, bool)> {
    block_vr::canopy.stage_output(r)
}
