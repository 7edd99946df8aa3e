use super::*;
use crate::atmosphere::Atmosphere;
use crate::force::Phase;
use crate::params::{CanopyChoice, Inputs, Parachute};
use crate::reefing::{Overshoot, ReefInput, Reefing};
use crate::trajectory::Trajectory;
use crate::wind::{Level, Wind};

const G: f64 = 9.80665;
const RTOL: f64 = 1e-12;

fn choice(canopy: i32, D0: Option<f64>, reefing: Reefing) -> CanopyChoice {
    CanopyChoice {
        canopy,
        D0,
        CD0: None,
        n: None,
        beta: None,
        CDA_i: 0.0,
        reefing,
    }
}

fn stage(ratio: f64, time: f64) -> ReefInput {
    ReefInput {
        ratio,
        time,
        n: None,
        beta: None,
        over: Overshoot::NONE,
    }
}

/// The reference descent of the descent model's documentation.
pub(crate) fn reference() -> Design {
    let m = 500.0;
    let main_reefing = Reefing {
        stages: 2,
        reef: [stage(0.1, 3.0), stage(0.3, 6.0), stage(0.6, 9.0)],
        full: Overshoot { Cx: 1.1, t_x: 0.5 },
    };
    let level = |h, east, north| Level { h, east, north };
    Design {
        m,
        g: G,
        CDA_v: 0.5,
        h0: 3000.0,
        v0: [80.0, 0.0, -10.0],
        atmosphere: Atmosphere::us76(0.0, 0.0).unwrap(),
        wind: Wind::new(&[
            level(0.0, 3.0, 0.0),
            level(500.0, 8.0, 2.0),
            level(1500.0, 12.0, 4.0),
            level(3000.0, 15.0, 6.0),
        ])
        .unwrap(),
        drogue: Some(Drogue {
            sizing: Sizing::new(&choice(2, Some(2.5), Reefing::default()), m, G, 1.225, 7.0)
                .unwrap(),
            t_ls: 1.0,
            release: true,
        }),
        main: Main {
            sizing: Sizing::new(&choice(5, None, main_reefing), m, G, 1.225, 7.0).unwrap(),
            trigger: Trigger::Below(1500.0),
            lag: 1.0,
        },
    }
}

/// The main alone, vertical, in still air of constant density, without over-inflation, is
/// the paper's descent (Parachute): the same V(t) = -v_z, x(t) = h0 - h, the same peaks.
#[test]
fn the_main_alone_in_still_air_is_the_papers_descent() {
    for K in 0..=2 {
        let reefing = Reefing {
            stages: K,
            reef: [stage(0.15, 0.6), stage(0.4, 1.4), stage(0.7, 2.0)],
            full: Overshoot::NONE,
        };
        let c = choice(8, None, reefing);
        let (m, V0, rho) = (120.0, 60.0, 1.1);
        let p = Parachute::new(&Inputs::new(&c, m, V0, 6.0, rho, G, 1.02)).unwrap();
        let tr = Trajectory::new(p, RTOL).unwrap();
        let d = Design {
            m,
            g: G,
            CDA_v: 0.0,
            h0: 5000.0,
            v0: [0.0, 0.0, -V0],
            atmosphere: Atmosphere::constant("rho", rho).unwrap(),
            wind: Wind::still(),
            drogue: None,
            main: Main {
                sizing: Sizing::new(&c, m, G, rho, 6.0).unwrap(),
                trigger: Trigger::After(0.0),
                lag: 0.0,
            },
        };
        let dc = Descent::new(&d, RTOL).unwrap();
        let mut cursor = 0;
        for i in 0..=60 {
            let t = 0.05 * f64::from(i);
            let s = tr.sample(t, &mut cursor);
            let y = dc.state(t);
            let close = |a: f64, b: f64| (a - b).abs() <= 1e-10 * b.abs().max(1.0);
            assert!(
                close(-y[5], s.V),
                "K = {K}, t = {t}: V {} vs {}",
                -y[5],
                s.V
            );
            assert!(close(5000.0 - y[2], s.x), "K = {K}, t = {t}: x");
            let now = dc.canopy_at(MAIN, t);
            assert!(close(now.F_D, s.F_D), "K = {K}, t = {t}: F_D");
            let shock = tr.shock(&s);
            assert!(close(now.F_max, shock.F_max), "K = {K}, t = {t}: F_max");
            assert!((now.t_O - shock.t_O).abs() < 1e-9, "K = {K}, t = {t}: t_O");
        }
        for k in 0..=K as usize {
            let end = tr.sample(3.0, &mut cursor);
            let want = tr.stage_shock(k, &end).unwrap();
            let got = dc.canopy_at(MAIN, 3.0);
            let rel = (got.F_max_k[k] / want.F_max - 1.0).abs();
            assert!(rel < 1e-10, "K = {K}, stage {k}: {rel:e}");
            assert!(
                (got.t_O_k[k] - want.t_O).abs() < 1e-9,
                "K = {K}, stage {k}: t_O"
            );
        }
    }
}

/// The reference descent: the drogue from 1 s, the main triggered at 1500 m, the drogue
/// cut away at the main's line stretch, both reefed stages and the full canopy, touchdown.
#[test]
fn the_reference_descent_opens_both_canopies_and_lands() {
    let dc = Descent::new(&reference(), 1e-10).unwrap();
    let [drogue, main] = &dc.canopy;
    assert_eq!(drogue.t_ls, Some(1.0));
    let t_trigger = dc.t_trigger.unwrap();
    let y = dc.state(t_trigger);
    assert!((y[2] - 1500.0).abs() < 1e-9, "h at the trigger: {}", y[2]);
    assert_eq!(main.t_ls, Some(t_trigger + 1.0));
    assert_eq!(drogue.released, main.t_ls);
    assert_eq!(main.stage, 2);
    let td = dc.touchdown;
    assert!(td.y[2].abs() < 1e-9, "h at touchdown: {}", td.y[2]);
    // the main's steady descent: about 7 m/s near the ground (sized for it)
    assert!((-td.y[5] - 7.0).abs() < 0.5, "v_z at touchdown {}", td.y[5]);
    // the drift: downwind, east and north
    assert!(td.y[0] > 0.0 && td.y[1] > 0.0, "{:?}", td.y);
    let now = dc.canopy_at(MAIN, td.t);
    assert_eq!((now.phase, now.stage), (Phase::Inflated, 3));
    for k in 0..3 {
        assert!(now.F_max_k[k] > 0.0, "stage {k}");
    }
    assert!(now.F_max >= now.F_max_k.iter().fold(0.0, |a: f64, &b| a.max(b)));
    let d = dc.canopy_at(DROGUE, td.t);
    assert_eq!(d.phase, Phase::Released);
    assert!(d.F_max > 0.0 && d.CDA == 0.0);
    // each phase in its time: stowed before line stretch, filling, inflated, released
    let at = |c: usize, t: f64| {
        let now = dc.canopy_at(c, t);
        (now.phase, now.stage)
    };
    assert_eq!(at(DROGUE, 0.5), (Phase::Stowed, 0));
    assert_eq!(at(DROGUE, 1.1), (Phase::Filling, 1));
    assert_eq!(at(DROGUE, t_trigger), (Phase::Inflated, 1));
    assert_eq!(at(MAIN, t_trigger), (Phase::Stowed, 0));
    assert_eq!(at(MAIN, t_trigger + 1.01), (Phase::Filling, 1));
    assert_eq!(at(MAIN, t_trigger + 3.5), (Phase::Reefed, 1));
    assert_eq!(at(MAIN, t_trigger + 4.01).1, 2);
    assert_eq!(at(DROGUE, t_trigger + 1.0).0, Phase::Released);
}

/// A trigger altitude at or above the release altitude, or a canopy whose line stretch
/// finds still air, is refused with a message naming it.
#[test]
fn impossible_designs_are_refused() {
    let mut d = reference();
    d.h0 = 1500.0;
    let e = Descent::new(&d, 1e-10).unwrap_err();
    assert!(
        e.to_string()
            .starts_with("h0 = 1500 m must be above main_h_trigger"),
        "{e}"
    );
    let mut d = reference();
    d.v0 = [0.0; 3];
    d.wind = Wind::still();
    d.drogue.as_mut().unwrap().t_ls = 0.0;
    let e = Descent::new(&d, 1e-10).unwrap_err();
    assert!(
        e.to_string()
            .starts_with("the drogue canopy's line stretch at t = 0 s"),
        "{e}"
    );
}

/// A drogue cut away before its lines stretched (the main's line stretch came first) never
/// opens: it reads Released from the cut on, Stowed before, and never pulls.
#[test]
fn a_drogue_cut_away_before_its_line_stretch_is_released_unopened() {
    let mut d = reference();
    d.drogue.as_mut().unwrap().t_ls = 20.0;
    d.main.trigger = Trigger::After(2.0);
    d.main.lag = 1.0;
    let dc = Descent::new(&d, 1e-10).unwrap();
    let [drogue, main] = &dc.canopy;
    assert_eq!(main.t_ls, Some(3.0));
    assert_eq!((drogue.t_ls, drogue.released), (None, Some(3.0)));
    let at = |t: f64| dc.canopy_at(DROGUE, t);
    assert_eq!((at(2.5).phase, at(2.5).stage), (Phase::Stowed, 0));
    for t in [3.0, 25.0, dc.touchdown.t] {
        let now = at(t);
        assert_eq!(
            (now.phase, now.F_D, now.F_max),
            (Phase::Released, 0.0, 0.0),
            "t = {t}"
        );
    }
}

/// A course read back from its saved values: the one a run reached restores to itself, and
/// each value no run of the design reaches is refused with its reason.
#[test]
fn a_saved_course_restores_and_every_crafted_one_is_refused() {
    let mut d = reference();
    d.drogue.as_mut().unwrap().t_ls = 0.0;
    d.main.trigger = Trigger::After(0.25);
    d.main.lag = 0.25;
    // the drogue's line stretch at release, the trigger at 0.25 s, the main's line stretch
    // and the drogue's release at 0.5 s (the course's states are not integrated here:
    // restore checks the discrete record, not the motion)
    let mut c = Course::new(&d);
    for t in [0.0, 0.25, 0.5] {
        c.t = t;
        c.time_events().unwrap();
    }
    let design = c.design;
    let m = super::motion::Motion {
        design: &design,
        config: c.config(),
    };
    let y = c.y;
    c.record_all(&m, 0.5, &y);
    let saved = c.saved();
    let back = Course::restore(&d, &saved).unwrap();
    assert_eq!(back.saved(), saved);
    let refused = |change: &dyn Fn(&mut Saved), why: &str| {
        let mut s = saved.clone();
        change(&mut s);
        assert_eq!(Course::restore(&d, &s).unwrap_err(), why);
    };
    let state = "a time or state that is not finite, or a time before release";
    refused(&|s| s.t = f64::NAN, state);
    refused(&|s| s.t = -1.0, state);
    refused(&|s| s.t = 0.4, "a release after the current time");
    refused(&|s| s.y[4] = f64::INFINITY, state);
    refused(&|s| s.rising = true, "a vehicle rising that never rose");
    let trigger = "a trigger the design does not give at that instant";
    refused(&|s| s.t_trigger = Some(0.5), trigger);
    let cut = "a canopy cut away other than the drogue at the main's line stretch";
    refused(&|s| s.canopy[MAIN].released = Some(0.5), cut);
    let late = "a release after the current time";
    refused(&|s| s.canopy[DROGUE].released = Some(0.75), late);
    refused(
        &|s| s.canopy[DROGUE].released = None,
        "a drogue release the design does not have",
    );
    let ls = "a line stretch the design does not give at that instant";
    refused(&|s| s.canopy[DROGUE].t_ls = Some(0.25), ls);
    refused(&|s| s.canopy[MAIN].t_ls = Some(0.25), ls);
    refused(&|s| s.canopy[MAIN].V_ls = 0.0, ls);
    refused(&|s| s.canopy[MAIN].V_start[0] = 1.0, ls);
    refused(
        &|s| {
            s.canopy[MAIN].V_ls = 0.0;
            s.canopy[MAIN].V_start[0] = 0.0;
        },
        ls,
    );
    refused(
        &|s| s.canopy[MAIN].h_ls = f64::NAN,
        "a line stretch at an altitude that is not finite",
    );
    refused(
        &|s| s.canopy[MAIN].stage = 3,
        "a stage the design does not have",
    );
    // released level (v_z0 = 0) it never rose either, and released rising it may still
    let (mut level, mut up) = (d, d);
    level.v0[2] = 0.0;
    up.v0[2] = 5.0;
    let mut s = saved.clone();
    s.rising = true;
    let never = "a vehicle rising that never rose";
    assert_eq!(Course::restore(&level, &s).unwrap_err(), never);
    assert!(Course::restore(&up, &s).is_ok());
    // later: a time after the trigger; the saved record still holds, and a trigger by time
    // at another instant before it is refused
    let mut later = saved.clone();
    later.t = 0.75;
    assert!(Course::restore(&d, &later).is_ok());
    later.t_trigger = Some(0.125);
    assert_eq!(Course::restore(&d, &later).unwrap_err(), trigger);
    // an altitude trigger may come at any instant, but not after the current one
    let mut below = d;
    below.main.trigger = Trigger::Below(1000.0);
    let mut s = saved.clone();
    s.t_trigger = Some(1.0);
    assert_eq!(Course::restore(&below, &s).unwrap_err(), trigger);
    // a line stretch after the current instant, alone (the drogue kept, no peaks recorded)
    let mut kept = d;
    kept.drogue.as_mut().unwrap().release = false;
    let mut c = Course::new(&kept);
    for t in [0.0, 0.25, 0.5] {
        c.t = t;
        c.time_events().unwrap();
    }
    let mut s = c.saved();
    assert!(Course::restore(&kept, &s).is_ok());
    s.t = 0.4;
    assert_eq!(Course::restore(&kept, &s).unwrap_err(), ls);
    // a drogue cut away before its line stretch (the main's came first) restores as such
    let mut first = d;
    first.drogue.as_mut().unwrap().t_ls = 20.0;
    let mut c = Course::new(&first);
    for t in [0.0, 0.25, 0.5] {
        c.t = t;
        c.time_events().unwrap();
    }
    assert_eq!(
        (c.canopy[DROGUE].t_ls, c.canopy[DROGUE].released),
        (None, Some(0.5))
    );
    let back = Course::restore(&first, &c.saved()).unwrap();
    assert_eq!(back.canopy[DROGUE].released, Some(0.5));
    // without the drogue, a drogue's record is refused
    let mut plain = d;
    plain.drogue = None;
    let mut s = saved.clone();
    s.canopy[DROGUE] = CanopyRun::new();
    let unopened = "a canopy that has not stretched its lines with a stage or a peak";
    let changes: [&dyn Fn(&mut CanopyRun); 4] = [
        &|r| r.stage = 1,
        &|r| r.peaks[0] = (1.0, 0.0),
        &|r| r.V_start[1] = 3.0,
        &|r| r.released = Some(0.0),
    ];
    for change in changes {
        let mut crafted = s.clone();
        change(&mut crafted.canopy[DROGUE]);
        assert_eq!(Course::restore(&plain, &crafted).unwrap_err(), unopened);
    }
    // its empty record is what it has
    s.canopy[DROGUE].released = None;
    assert!(Course::restore(&plain, &s).is_ok());
}

#[test]
fn two_events_in_one_step_end_it_at_the_earlier() {
    // a wind level 1 cm below the trigger altitude: falling, both are crossed within one
    // step, the trigger first; each is located at its own altitude
    let mut d = reference();
    let mut levels: Vec<Level> = d.wind.levels().to_vec();
    levels[2].h = 1500.0 - 0.01;
    d.wind = Wind::new(&levels).unwrap();
    let dc = Descent::new(&d, 1e-10).unwrap();
    let t_trigger = dc.t_trigger.unwrap();
    assert!((dc.state(t_trigger)[2] - 1500.0).abs() < 1e-9);
    let at_kink = dc
        .segments
        .iter()
        .map(|s| s.nodes[0])
        .find(|n| n.t > t_trigger)
        .unwrap();
    assert!(
        (at_kink.y[2] - (1500.0 - 0.01)).abs() < 1e-9,
        "{}",
        at_kink.y[2]
    );
}

#[test]
fn a_descent_of_more_steps_than_its_limit_is_refused() {
    let d = reference();
    let dc = Descent::new(&d, DEFAULT_RTOL).unwrap();
    let steps: usize = dc.segments.iter().map(|s| s.nodes.len() - 1).sum();
    assert_eq!(Descent::limited(&d, DEFAULT_RTOL, steps), Ok(dc));
    match Descent::limited(&d, DEFAULT_RTOL, steps - 1) {
        Err(DescentError::Solver(SolverError::TooManySteps { steps: s, .. })) => {
            assert_eq!(s, steps - 1)
        }
        other => panic!("{other:?}"),
    }
}

#[test]
fn the_absolute_tolerance_is_rtol_metres_and_a_tenth_of_it_in_metres_a_second() {
    // the velocities' absolute tolerance matters only where a component is below 0.1 m/s
    // (rtol·|v| dominates elsewhere), too rarely for a descent's outputs to show it: the
    // documented scales are checked as they are
    let t = super::run::tolerance(1e-11);
    assert_eq!(t.rtol, 1e-11);
    assert_eq!(t.atol[..3], [1e-11; 3]);
    for v in &t.atol[3..] {
        assert!((v / 1e-12 - 1.0).abs() < 1e-15, "{v:e}");
    }
}
