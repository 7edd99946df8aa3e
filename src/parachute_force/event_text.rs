//! The texts of the events ParachuteForce reports (logEvents). Line stretch gives its
//! instant; every later event counts from it, as Parachute's events and the t_O_k outputs
//! do.

use crate::fmi::model::{EventSink, Report};
use crate::physics::force::{ForceElement, LineStretch};
use crate::physics::validity;

pub(super) fn log_line_stretch(events: EventSink<'_>, ls: &LineStretch) {
    events(
        Report::Event,
        format_args!(
            "line stretch at t = {} s with airspeed {} m/s: filling time t_f = {} s",
            ls.t_ls, ls.V, ls.t_f
        ),
    );
    if !validity::speed_in_range(ls.V) {
        events(Report::Warning, format_args!(
            "line stretch at t = {} s with airspeed {} m/s, outside the {} to {} m/s Eq. 2 (the filling time) is validated for: the results extrapolate it",
            ls.t_ls, ls.V, validity::V_MIN, validity::V_MAX
        ));
    }
}

/// Stage `stage` (1-based; `last`: the full canopy) filled at `t` \[s\] after line stretch.
fn log_filled(events: EventSink<'_>, t: f64, stage: usize, last: bool) {
    if last {
        events(
            Report::Event,
            format_args!("canopy filled at t = {t} s after line stretch"),
        );
    } else {
        events(
            Report::Event,
            format_args!("reefed stage {stage} filled at t = {t} s after line stretch"),
        );
    }
}

/// Reefing line `k` of `el` cut (its stage k + 1 started): the stage opens from the drag
/// area reached at the airspeed then, with a warning if that is outside Eq. 2's validated
/// range for a stage that takes the canopy's n. Times since line stretch.
pub(super) fn log_cut(events: EventSink<'_>, el: &ForceElement, k: usize) {
    let (Some(law), Some(design)) = (el.stage_law(k), el.sizing.stages.as_slice().get(k)) else {
        return;
    };
    let (t, stage, CDA, V) = (law.start, k + 1, law.CDA_start, el.starts[k].1);
    events(
        Report::Event,
        format_args!(
            "reefing line {k} cut at t = {t} s after line stretch: stage {stage} opens from CDA = {CDA} m2"
        ),
    );
    if !design.in_validity_range(V) {
        events(Report::Warning, format_args!(
            "stage {stage} starts at t = {t} s after line stretch with airspeed {V} m/s, outside the {} to {} m/s Eq. 2 (its filling time) is validated for: the results extrapolate it",
            validity::V_MIN, validity::V_MAX
        ));
    }
}

/// Logs the fill ends and cuts the element passed from `before` (its state at `t0`) to
/// `after` (at `t1`), those before its release only.
pub(super) fn log_stages(
    events: EventSink<'_>,
    before: &ForceElement,
    after: &ForceElement,
    t0: f64,
    t1: f64,
) {
    let Some(ls) = after.deployed else {
        return;
    };
    let n = after.sizing.stages.as_slice().len();
    // a canopy cut away neither fills nor opens a stage any more
    let gone = after.released.unwrap_or(f64::INFINITY);
    let passed = |t: f64| t0 < t && t <= t1 && t < gone;
    for k in before.stage..=after.stage {
        let Some(law) = after.stage_law(k) else {
            continue;
        };
        if k > before.stage && passed(ls.t_ls + law.start) {
            log_cut(events, after, k);
        }
        if law.fills() && passed(ls.t_ls + law.fill_end()) {
            log_filled(events, law.fill_end(), k + 1, k + 1 == n);
        }
    }
}
