//! The element's part of ParachuteForceModel's serialized state: what it writes, and the
//! checks that an element read back is one a run of this design could have reached.

use crate::fmi::bytes::{ReadError, Reader, Writer};
use crate::fmi::model::Error;
use crate::physics::force::{ForceElement, LineStretch, STAGES};
use crate::physics::params::Sizing;

/// Writes the element `el`: its line stretch, opening shock, stages and release.
pub(super) fn save_element(el: &ForceElement, w: &mut Writer) {
    let ls = el.deployed;
    w.bool(ls.is_some());
    let ls = ls.unwrap_or(LineStretch {
        t_ls: 0.0,
        t_f: 0.0,
        V: 0.0,
    });
    for v in [ls.t_ls, ls.V, el.F_max, el.t_O] {
        w.f64(v);
    }
    // at most 3
    w.u32(el.stage as u32);
    for (a, b) in el.starts.into_iter().chain(el.stage_peaks) {
        w.f64(a);
        w.f64(b);
    }
    w.bool(el.released.is_some());
    w.f64(el.released.unwrap_or(0.0));
}

/// Reads the element of a serialized state of the canopy `sizing` started at `start_time`
/// and now at `t` \[s\], and checks it against the run that could have written it.
pub(super) fn load_element(
    r: &mut Reader<'_>,
    sizing: Sizing,
    start_time: f64,
    t: f64,
) -> Result<ForceElement, ReadError> {
    let mut el = ForceElement::new(sizing);
    let finite = |name: &str, v: f64| -> Result<f64, ReadError> {
        if v.is_finite() {
            Ok(v)
        } else {
            Err(ReadError::Value(format!("a non-finite {name}")))
        }
    };
    let deployed = r.bool()?;
    let t_ls = finite("t_ls", r.f64()?)?;
    let V = finite("airspeed at line stretch", r.f64()?)?;
    el.F_max = finite("F_max", r.f64()?)?;
    el.t_O = finite("t_O", r.f64()?)?;
    if deployed {
        let mut fresh = ForceElement::new(el.sizing);
        // the same airspeed along any axis gives the same t_f
        fresh
            .line_stretch(t_ls, [V, 0.0, 0.0], 0.0)
            .map_err(Error::physics)?;
        (el.deployed, el.starts, el.law) = (fresh.deployed, fresh.starts, fresh.law);
    }
    let stage = r.u32()? as usize;
    let mut pairs = [(0.0, 0.0); 2 * STAGES];
    for pair in &mut pairs {
        *pair = (
            finite("stage value", r.f64()?)?,
            finite("stage value", r.f64()?)?,
        );
    }
    let (starts, peaks) = pairs.split_at(STAGES);
    let as_array = |p: &[(f64, f64)]| std::array::from_fn(|k| p[k]);
    let released = r.bool()?;
    let t_rel = finite("release time", r.f64()?)?;
    el.released = released.then_some(t_rel);
    let checks = [
        (
            !deployed || (start_time <= t_ls && t_ls <= t),
            "line stretch outside [start time, t]",
        ),
        (
            !deployed || V > 0.0,
            "a non-positive airspeed at line stretch",
        ),
        (
            !deployed || el.deployed.is_some(),
            "line stretch at an airspeed whose square underflows to 0, which deploys nothing",
        ),
        (el.F_max >= 0.0, "a negative F_max"),
        (
            (0.0..=(t - t_ls).max(0.0)).contains(&el.t_O),
            "t_O outside [0, t - t_ls]",
        ),
        (
            deployed || (el.F_max == 0.0 && el.t_O == 0.0),
            "an opening shock before line stretch",
        ),
        (released || t_rel == 0.0, "a release time without release"),
        (
            !released || (start_time <= t_rel && t_rel <= t),
            "a release outside [start time, t]",
        ),
        (
            !released || !deployed || t_ls <= t_rel,
            "a release before line stretch of a canopy that opened",
        ),
    ];
    if let Some((_, what)) = checks.iter().find(|(ok, _)| !ok) {
        return Err(ReadError::Inconsistent((*what).into()));
    }
    el.resume(stage, as_array(starts), as_array(peaks), t)
        .map_err(|what| ReadError::Inconsistent(what.into()))?;
    Ok(el)
}
