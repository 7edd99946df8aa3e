//! The texts of the events ParachuteDescent reports (logEvents) and its warnings
//! (logStatusWarning). Times count from release, as the model's outputs do, except a
//! stage's peak and cut, which count from the canopy's line stretch as t_O_k does.

use super::outputs::Point;
use crate::fmi::model::{EventSink, Report};
use crate::physics::descent::motion::Y6;
use crate::physics::descent::{CanopyRun, Design, NAMES};
use crate::physics::validity;

/// The design mass ratio rho_s·(CDA)0^1.5/m of each canopy of `d` that is used, with
/// `rho_s` each canopy's sizing density \[kg/m3\].
fn mass_ratios(d: &Design, rho_s: [f64; 2]) -> [Option<f64>; 2] {
    std::array::from_fn(|c| d.sizing(c).map(|s| rho_s[c] * s.CDA0.powf(1.5) / d.m))
}

/// Warns about each canopy sized outside the mass ratio Eq. 2 is validated for.
pub(super) fn design_validity(events: EventSink<'_>, d: &Design, rho_s: [f64; 2]) {
    for (c, R_m) in mass_ratios(d, rho_s).into_iter().enumerate() {
        if let Some(R_m) = R_m.filter(|&r| !validity::mass_ratio_in_range(r)) {
            events(Report::Warning, format_args!(
                "the {} canopy's design mass ratio rho_s*(CDA)0^1.5/m = {R_m} is above the {} Eq. 2 (the filling time) is validated for: the results extrapolate it",
                NAMES[c], validity::R_M_MAX
            ));
        }
    }
}

/// Whether both canopies' mass ratios and every line stretch so far lie where Eq. 2 is
/// validated.
pub(super) fn in_validity_range(d: &Design, rho_s: [f64; 2], p: &Point) -> bool {
    let sized = mass_ratios(d, rho_s)
        .into_iter()
        .flatten()
        .all(validity::mass_ratio_in_range);
    let stretched = p.ls.iter().filter(|ls| ls.2 > 0.0);
    sized
        && stretched
            .into_iter()
            .all(|ls| validity::speed_in_range(ls.2))
}

/// Canopy `c`'s peak F_D \[N\] in its stage `stage` (1-based) at `t` \[s\] since release.
pub(super) fn peak(events: EventSink<'_>, c: usize, stage: usize, F: f64, t: f64) {
    events(
        Report::Event,
        format_args!(
            "the {}'s stage {stage} peaks: F_D = {F} N at t = {t} s",
            NAMES[c]
        ),
    );
}

/// Logs what happened in (`t0`, `t1`] \[s\] since release: each canopy's line stretch (with
/// a warning outside Eq. 2's range), cuts, release and, `with_peaks` (a computed descent,
/// whose peaks are final), each stage's peak; the main's trigger, the touchdown.
pub(super) fn passed(
    events: EventSink<'_>,
    runs: &[CanopyRun; 2],
    t_trigger: Option<f64>,
    touchdown: Option<(f64, Y6)>,
    t0: f64,
    t1: f64,
    with_peaks: bool,
) {
    let within = |t: f64| t0 < t && t <= t1;
    // each instant that may be absent is NaN then (never within), so that no branch reads
    // the payload of a None
    let t = instant(t_trigger);
    if within(t) {
        events(
            Report::Event,
            format_args!("the main is triggered at t = {t} s"),
        );
    }
    for (c, run) in runs.iter().enumerate() {
        stages(events, c, run, &within);
        if with_peaks {
            peaks(events, c, run, &within);
        }
        let t = instant(run.released);
        if within(t) {
            events(
                Report::Event,
                format_args!("the {} is cut away at t = {t} s", NAMES[c]),
            );
        }
    }
    let (t, y) = (
        instant(touchdown.map(|td| td.0)),
        touchdown.map_or([0.0; 6], |td| td.1),
    );
    if within(t) {
        let v = (y[3] * y[3] + y[4] * y[4] + y[5] * y[5]).sqrt();
        events(
            Report::Event,
            format_args!(
                "touchdown at t = {t} s, x = {} m, y = {} m, at {v} m/s (vertical {} m/s)",
                y[0], y[1], y[5]
            ),
        );
    }
}

/// Canopy `c`'s line stretch and cuts within the window.
fn stages(events: EventSink<'_>, c: usize, run: &CanopyRun, within: &dyn Fn(f64) -> bool) {
    let t_ls = instant(run.t_ls);
    if t_ls.is_nan() {
        return;
    }
    let name = NAMES[c];
    if within(t_ls) {
        let (h, V) = (run.h_ls, run.V_ls);
        events(Report::Event, format_args!(
            "the {name}'s line stretch at t = {t_ls} s, h = {h} m, airspeed {V} m/s: filling time t_f = {} s",
            run.laws[0].t_f
        ));
        if !validity::speed_in_range(V) {
            events(Report::Warning, format_args!(
                "the {name}'s line stretch at t = {t_ls} s with airspeed {V} m/s, outside the {} to {} m/s Eq. 2 (the filling time) is validated for: the results extrapolate it",
                validity::V_MIN, validity::V_MAX
            ));
        }
    }
    for k in 1..=run.stage {
        let law = &run.laws[k];
        if within(t_ls + law.start) {
            events(Report::Event, format_args!(
                "the {name}'s reefing line {k} cut at t = {} s after its line stretch: stage {} opens from CDA = {} m2 at airspeed {} m/s",
                law.start, k + 1, law.CDA_start, run.V_start[k]
            ));
        }
    }
}

/// Canopy `c`'s stage peaks within the window.
fn peaks(events: EventSink<'_>, c: usize, run: &CanopyRun, within: &dyn Fn(f64) -> bool) {
    let t_ls = instant(run.t_ls);
    if t_ls.is_nan() {
        return;
    }
    for (k, &(F, tau)) in run.peaks[..=run.stage].iter().enumerate() {
        if within(t_ls + tau) {
            peak(events, c, k + 1, F, t_ls + tau);
        }
    }
}

/// The instant `t`, or NaN for none. (The result is opaque to the optimizer, which would
/// otherwise compare a None's undefined payload before its tag: harmless, but what
/// valgrind reports.)
fn instant(t: Option<f64>) -> f64 {
    std::hint::black_box(t.unwrap_or(f64::NAN))
}
