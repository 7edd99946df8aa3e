//! Where the model leaves the range Eq. 2 is validated for (line-stretch velocity 46 to
//! 152 m/s, mass ratio up to 10), both FMUs warn through the logger (status Warning, in
//! logStatusWarning, which a host can switch off) and say it in the Boolean output
//! `in_validity_range`; the call itself succeeds with the status Warning (the standard's
//! "the computation can continue"), whatever the logging.

use crate::common::host::{api, take_log, Fmu};
use parachute::parachute_description::vr;
use parachute::parachute_force_description::vr as force;
use std::ffi::c_int;

const OK: c_int = 0;
const WARNING: c_int = 1;

/// The warnings logged since the last look.
fn warnings() -> Vec<String> {
    take_log()
        .into_iter()
        .filter(|(s, _)| *s == WARNING)
        .map(|(_, m)| m)
        .collect()
}

/// Parachute initialized with `reals` set and logging on (for `categories`), with the
/// status of fmi2ExitInitializationMode.
fn parachute<'a>(
    api: &'a crate::common::host::Api,
    reals: &[(u32, f64)],
    categories: &[&std::ffi::CStr],
) -> (Fmu<'a>, c_int) {
    let mut f = Fmu::new(api);
    f.logging(categories);
    for (r, v) in reals {
        f.set_real(*r, *v);
    }
    take_log();
    let st = f.initialize(None);
    (f, st)
}

#[test]
fn parachute_warns_at_initialization_where_eq_2_is_not_validated() {
    let api = api("Parachute");
    for (reals, words) in [
        (
            vec![(vr::V0, 30.0)],
            Some("V0 = 30 m/s, outside the 46 to 152 m/s"),
        ),
        (vec![(vr::V0, 200.0)], Some("V0 = 200 m/s, outside")),
        (vec![(vr::m, 1e5)], Some("mass ratio R_m = ")),
        (vec![(vr::V0, 46.0)], None),
        (vec![(vr::V0, 152.0)], None),
        (vec![], None),
    ] {
        let (mut f, st) = parachute(&api, &reals, &[]);
        let said = warnings();
        match words {
            Some(w) => {
                assert!(said.iter().any(|m| m.contains(w)), "{reals:?}: {said:?}");
                assert!(!f.get_boolean(vr::in_validity_range), "{reals:?}");
                assert_eq!(st, WARNING, "{reals:?}");
            }
            None => {
                assert!(said.is_empty(), "{reals:?}: {said:?}");
                assert!(f.get_boolean(vr::in_validity_range), "{reals:?}");
                assert_eq!(st, OK, "{reals:?}");
            }
        }
        // the descent is computed all the same
        assert_eq!(f.do_step(0.0, 0.5), OK);
        assert!(f.get_real(vr::F_max) > 0.0);
    }
    // a host that logs logEvents only (the standard's fmi2SetDebugLogging with categories)
    // hears no warning; the status and the output still say it
    let (mut f, st) = parachute(&api, &[(vr::V0, 30.0)], &[c"logEvents"]);
    assert_eq!(warnings(), Vec::<String>::new());
    assert!(!f.get_boolean(vr::in_validity_range));
    assert_eq!(st, WARNING);
    // and one that logs warnings only hears the warning and nothing else
    let (_, st) = parachute(&api, &[(vr::V0, 30.0)], &[c"logStatusWarning"]);
    let log = take_log();
    assert_eq!(st, WARNING);
    assert!(
        !log.is_empty() && log.iter().all(|(s, _)| *s == WARNING),
        "{log:?}"
    );
}

#[test]
fn parachute_force_warns_at_a_line_stretch_outside_eq_2s_airspeeds() {
    let api = api("ParachuteForce");
    for (v_z, inside) in [(25.0, false), (100.0, true), (160.0, false)] {
        let mut f = Fmu::new(&api);
        f.logging(&[]);
        f.initialize(None);
        assert!(
            f.get_boolean(force::in_validity_range),
            "before line stretch"
        );
        f.set_real(force::v_z, v_z);
        take_log();
        let st = f.do_step(0.0, 0.1);
        assert_eq!(st, if inside { OK } else { WARNING }, "v_z = {v_z}");
        let said = warnings();
        assert_eq!(
            f.get_boolean(force::in_validity_range),
            inside,
            "v_z = {v_z}"
        );
        let warned = said
            .iter()
            .any(|m| m.contains(&format!("airspeed {v_z} m/s, outside the 46 to 152")));
        assert_eq!(warned, !inside, "v_z = {v_z}: {said:?}");
        assert!(f.get_real(force::F_D) > 0.0);
    }
    // a design mass ratio above 10 (a heavy payload sized for a slow descent)
    let mut f = Fmu::new(&api);
    f.logging(&[]);
    f.set_real(force::m, 1e5);
    take_log();
    f.initialize(None);
    assert!(warnings().iter().any(|m| m.contains("design mass ratio")));
    assert!(!f.get_boolean(force::in_validity_range));
}

/// Eq. 2 gives each reefed stage its filling time from the airspeed it starts with, so a
/// stage that starts outside 46 to 152 m/s is warned about at its cut: in Co-Simulation in
/// the step that holds the cut, in Model Exchange at the cut's time event. A cut at a
/// validated airspeed says nothing. `in_validity_range` speaks of the opening (line stretch
/// and the mass ratio) and stays true.
#[test]
fn a_reefed_stage_that_starts_outside_eq_2s_airspeeds_is_warned_about_at_its_cut() {
    let api = api("Parachute");
    let reefed = |f: &mut Fmu, t_cut: f64| {
        f.logging(&[]);
        f.set_integer(vr::reef_stages, 1);
        f.set_real(vr::reef_time_1, t_cut);
    };
    for (t_cut, inside) in [(3.0, false), (0.05, true)] {
        let mut cs = Fmu::new(&api);
        reefed(&mut cs, t_cut);
        cs.initialize(None);
        assert_eq!(cs.do_step(0.0, t_cut - 0.01), OK);
        assert!(cs.get_boolean(vr::in_validity_range), "before the cut");
        let x_before = [cs.get_real(vr::V), cs.get_real(vr::x)];
        take_log();
        let st = cs.do_step(t_cut - 0.01, 0.02);
        assert_eq!(st, if inside { OK } else { WARNING }, "cut at {t_cut}");
        let said = warnings();
        let words = format!("stage 2 starts at t = {t_cut} s after line stretch with airspeed");
        let warned = said
            .iter()
            .any(|m| m.contains(&words) && m.contains("outside the 46"));
        assert_eq!(warned, !inside, "cut at {t_cut}: {said:?}");
        assert!(cs.get_boolean(vr::in_validity_range), "the opening's flag");
        // Model Exchange, at the states of the Co-Simulation run
        let mut cs_at_cut = Fmu::new(&api);
        reefed(&mut cs_at_cut, t_cut);
        cs_at_cut.initialize(None);
        assert!(cs_at_cut.do_step(0.0, t_cut) <= WARNING);
        let x_cut = [cs_at_cut.get_real(vr::V), cs_at_cut.get_real(vr::x)];
        let mut me = Fmu::new_me(&api);
        reefed(&mut me, t_cut);
        me.initialize(None);
        me.enter_continuous_time();
        me.set_point(t_cut - 0.01, x_before);
        assert!(me.get_boolean(vr::in_validity_range), "before the cut");
        take_log();
        me.event_at(t_cut, x_cut);
        assert_eq!(warnings(), said, "cut at {t_cut}");
        assert!(me.get_boolean(vr::in_validity_range), "the opening's flag");
    }
}

#[test]
fn parachute_force_warns_at_a_cut_outside_eq_2s_airspeeds() {
    let api = api("ParachuteForce");
    for (v_z, inside) in [(30.0, false), (100.0, true)] {
        let mut f = Fmu::new(&api);
        f.logging(&[]);
        f.set_integer(force::reef_stages, 1);
        f.set_real(force::reef_time_1, 1.0);
        f.set_real(force::v_z, 100.0);
        f.initialize(None);
        assert_eq!(f.do_step(0.0, 0.5), OK);
        // the airspeed falls to v_z before the cut (the element is driven, not the payload)
        f.set_real(force::v_z, v_z);
        assert_eq!(f.do_step(0.5, 0.4), OK);
        assert!(f.get_boolean(force::in_validity_range), "before the cut");
        take_log();
        let st = f.do_step(0.9, 0.2);
        assert_eq!(st, if inside { OK } else { WARNING }, "v_z = {v_z}");
        let said = warnings();
        let words = format!(
            "stage 2 starts at t = 1 s after line stretch with airspeed {v_z} m/s, outside the 46"
        );
        assert_eq!(said.iter().any(|m| m.contains(&words)), !inside, "{said:?}");
        assert!(
            f.get_boolean(force::in_validity_range),
            "v_z = {v_z}: the opening's flag"
        );
    }
}

/// A reefed stage with its own filling constant (reef_n_k, from the user's tests) is the
/// user's, not Eq. 2's: it starts at any airspeed without a warning, and the call is OK;
/// the full canopy, which takes the canopy's n, is warned about at its low-airspeed cut.
#[test]
fn a_stage_with_its_own_filling_constant_is_not_eq_2s() {
    let force_api = api("ParachuteForce");
    for (own_n, want) in [(5.0, OK), (0.0, WARNING)] {
        let mut f = Fmu::new(&force_api);
        f.logging(&[]);
        f.set_integer(force::reef_stages, 2);
        f.set_real(force::reef_time_1, 1.0);
        f.set_real(force::reef_time_2, 5.0);
        f.set_real(force::reef_n_2, own_n);
        f.set_real(force::v_z, 100.0);
        assert_eq!(f.initialize(None), OK);
        assert_eq!(f.do_step(0.0, 0.5), OK);
        f.set_real(force::v_z, 20.0);
        take_log();
        // reefed stage 2 starts at 1 s at 20 m/s
        assert_eq!(f.do_step(0.5, 1.0), want, "reef_n_2 = {own_n}");
        assert_eq!(warnings().is_empty(), want == OK, "reef_n_2 = {own_n}");
        assert!(
            f.get_boolean(force::in_validity_range),
            "the opening was validated"
        );
        // the full canopy at 5 s, with the canopy's n, at 20 m/s
        assert_eq!(f.do_step(1.5, 4.0), WARNING);
        assert!(f.get_boolean(force::in_validity_range));
    }
}
