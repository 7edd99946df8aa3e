//! ParachuteForce's inputs as the host drives them: the values, the triggers and the input
//! derivatives of a step, their ranges along it, and what they leave pending.

use crate::fmi::model::{Error, Reason};
use crate::fmi::vars::VarType;
use crate::parachute_force_description::{lookup, start, vr};
use crate::physics::force::{ForceElement, InputPath};

/// The inputs: air-relative velocity v \[m/s\], density rho \[kg/m3\], the triggers, and
/// the first-order derivatives of v and rho for the next step
/// (fmi2SetRealInputDerivatives).
#[derive(Clone, Copy, Debug, PartialEq)]
pub(super) struct Drive {
    pub(super) v: [f64; 3],
    pub(super) rho: f64,
    pub(super) deploy: bool,
    pub(super) release: bool,
    pub(super) dv: [f64; 3],
    pub(super) drho: f64,
}

impl Drive {
    pub(super) fn start() -> Self {
        Drive {
            v: [start::v_x, start::v_y, start::v_z],
            rho: start::rho,
            deploy: start::deploy,
            release: start::release,
            dv: [0.0; 3],
            drho: 0.0,
        }
    }

    /// The input path of a step from `t0`.
    pub(super) fn path(&self, t0: f64) -> InputPath {
        InputPath {
            t0,
            v: self.v,
            dv: self.dv,
            rho: self.rho,
            drho: self.drho,
        }
    }
}

/// Ok if every input stays within its declared range over the step to `t_end` \[s\] along
/// the slopes set (straight lines, so at both ends); else an error naming the input.
pub(super) fn check_path(d: &Drive, t: f64, t_end: f64) -> Result<(), Error> {
    let path = d.path(t);
    if path.is_held() {
        return Ok(());
    }
    let (v, rho) = path.at(t_end);
    let ends = [
        (vr::v_x, v[0]),
        (vr::v_y, v[1]),
        (vr::v_z, v[2]),
        (vr::rho, rho),
    ];
    for (r, x) in ends {
        let Some(info) = lookup(VarType::Real, r) else {
            continue;
        };
        if !info.in_range(x) {
            return Err(Error::invalid(Reason::text(format!(
                "along the derivative set, {} would reach {x:?} at the end of the step \
                 (t = {t_end}), outside its range [{:?}, {:?}]: the step is refused",
                info.name, info.min, info.max
            ))));
        }
    }
    Ok(())
}

/// Whether a release is pending: release is true and the canopy not yet released.
pub(super) fn release_pending(el: &ForceElement, d: &Drive) -> bool {
    d.release && el.released.is_none()
}

/// Whether a line stretch is pending: deploy is true, the canopy still stowed and not
/// released (a release pending with it comes first: the canopy never opens).
pub(super) fn stretch_pending(el: &ForceElement, d: &Drive) -> bool {
    d.deploy && el.deployed.is_none() && el.released.is_none() && !d.release
}

/// Whether the element has something pending: a release, a line stretch.
pub(super) fn pending(el: &ForceElement, d: &Drive) -> bool {
    release_pending(el, d) || stretch_pending(el, d)
}
