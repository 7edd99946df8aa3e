//! The texts of the events both interfaces report (logEvents).

use crate::fmi::model::{EventSink, Report};
use crate::physics::reefing::Stage;
use crate::physics::validity::{mass_ratio_in_range, speed_in_range, R_M_MAX, V_MAX, V_MIN};
use crate::physics::Parachute;

/// Warnings for what of `p` lies outside Eq. 2's validated range (logStatusWarning).
pub fn validity(events: EventSink<'_>, p: &Parachute) {
    if !speed_in_range(p.V0) {
        events(Report::Warning, format_args!(
            "line stretch at V0 = {} m/s, outside the {V_MIN} to {V_MAX} m/s Eq. 2 (the filling time) is validated for: the results extrapolate it",
            p.V0
        ));
    }
    if !mass_ratio_in_range(p.R_m) {
        events(Report::Warning, format_args!(
            "mass ratio R_m = {} above the {R_M_MAX} Eq. 2 is stated for: the results extrapolate it",
            p.R_m
        ));
    }
}

/// A warning if stage `stage` (1-based; `design` its stage) starts, at the cut `t` \[s\]
/// after line stretch, with an airspeed `V` \[m/s\] outside the range Eq. 2 (its filling
/// time) is validated for, and takes the canopy's n (a reefed stage's own reef_n_k is the
/// user's).
pub fn stage_validity(events: EventSink<'_>, design: &Stage, stage: usize, t: f64, V: f64) {
    if !design.in_validity_range(V) {
        events(Report::Warning, format_args!(
            "stage {stage} starts at t = {t} s after line stretch with airspeed {V} m/s, outside the {V_MIN} to {V_MAX} m/s Eq. 2 (its filling time) is validated for: the results extrapolate it"
        ));
    }
}

pub fn peak(events: EventSink<'_>, F_D: f64, t: f64) {
    events(
        Report::Event,
        format_args!("drag force peak F_D = {F_D} N at t = {t} s after line stretch"),
    );
}

pub fn filled(events: EventSink<'_>, t_f: f64) {
    events(
        Report::Event,
        format_args!("canopy filled at t_f = {t_f} s after line stretch"),
    );
}

/// Reefed stage `k` (1-based) has filled to its drag area.
pub fn stage_filled(events: EventSink<'_>, k: usize, t: f64) {
    events(
        Report::Event,
        format_args!("reefed stage {k} filled at t = {t} s after line stretch"),
    );
}

/// Reefing line `k` is cut: stage k + 1 starts.
pub fn cut(events: EventSink<'_>, k: usize, t: f64, CDA: f64) {
    events(
        Report::Event,
        format_args!(
            "reefing line {k} cut at t = {t} s after line stretch: stage {} opens from CDA = {CDA} m2",
            k + 1
        ),
    );
}

/// The end of stage `k`'s (1-based) filling, of `stages` stages.
pub fn fill_end(events: EventSink<'_>, k: usize, stages: usize, t: f64) {
    if k == stages {
        filled(events, t)
    } else {
        stage_filled(events, k, t)
    }
}

pub fn steady(events: EventSink<'_>, t: f64, x: f64) {
    events(
        Report::Event,
        format_args!("steady descent at t = {t} s after line stretch, steady distance x = {x} m"),
    );
}
