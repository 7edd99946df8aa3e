//! Extreme but valid inputs through the C ABI (in-process): masses 0.01 to 1e5 kg, V0 1 to
//! 300 m/s (V0 below the terminal velocity too), beta = 0.5 and 6, filling times from about
//! 1e-3 s to 1e3 s, runs to t = 1e6 s, communication steps from 1e-9 s to 1e4 s. Every
//! output is finite and agrees with the independent RK4 reference; inputs where the physics is
//! undefined get a clear error.

#![allow(non_snake_case)]

use crate::common::calls::{last_time, Call};
use crate::common::host::{api, take_log, Api, Fmu};
use crate::common::subject::Subject;
use parachute::parachute_description::vr;
use parachute::physics::{Inputs, Parachute};
use parachute_validation::reference::rk4::Reference;

fn close(a: f64, b: f64, rel: f64) -> bool {
    (a - b).abs() <= rel * b.abs().max(1e-12)
}

fn fmu<'a>(api: &'a Api, i: &Inputs) -> Fmu<'a> {
    let mut f = Fmu::new(api);
    f.set_integer(vr::canopy, i.canopy);
    f.set_real(vr::m, i.m);
    f.set_real(vr::V0, i.V0);
    f.set_real(vr::CDA_i, i.CDA_i);
    if let Some(b) = i.beta {
        Call::SetBoolean(vr::use_beta, true).run(&Subject::parachute(), f.c);
        f.set_real(vr::beta_user, b);
    }
    f.initialize(None);
    f
}

const ALL: [u32; 11] = [
    vr::V,
    vr::x,
    vr::F_D,
    vr::a,
    vr::CDA,
    vr::F_max,
    vr::t_O,
    vr::a_max_g,
    vr::t_steady,
    vr::x_steady,
    vr::t_f,
];

fn all_finite(f: &mut Fmu) -> bool {
    let mut v = [0.0; 11];
    f.get_reals(&ALL, &mut v) == 0 && v.iter().all(|x| x.is_finite())
}

/// Steps `f` from its time to `t` in one step and compares V, x, F_D with the reference.
fn check_at(f: &mut Fmu, r: &Reference, t: f64, rel: f64, what: &str) {
    let now = last_time(f.api, f.c);
    if t > now {
        assert_eq!(f.do_step(now, t - now), 0, "{what}: step to {t}");
    }
    let y = r.at(t);
    let F = r.F_D(t);
    assert!(all_finite(f), "{what}: a non-finite output at {t}");
    let (V, x, F_D) = (f.get_real(vr::V), f.get_real(vr::x), f.get_real(vr::F_D));
    assert!(close(V, y[0], rel), "{what} t {t}: V {V} vs {}", y[0]);
    assert!(close(x, y[1], rel), "{what} t {t}: x {x} vs {}", y[1]);
    assert!(close(F_D, F, rel), "{what} t {t}: F_D {F_D} vs {F}");
}

fn check_case(api: &Api, i: Inputs, rel: f64) {
    let p = Parachute::new(&i).unwrap();
    let what = format!(
        "m {} V0 {} beta {:?} (t_f {:.3e} s)",
        i.m, i.V0, i.beta, p.t_f
    );
    let mut f = fmu(api, &i);
    // how far to integrate the reference: past the FMU's steady instant (the FMU's own value
    // is only used for that)
    let tau = p.V_t / p.g;
    let probe = {
        let mut g = fmu(api, &i);
        assert_eq!(g.do_step(0.0, 1e3 * (p.t_f + tau)), 0);
        g.get_real(vr::t_steady)
    };
    let r = Reference::new(&p, (2.0 * p.t_f).max(probe + 2.0 * tau));
    let (t_s, x_s) = r.steady().expect("the reference reaches steady");
    let mut times = [0.25 * p.t_f, 0.5 * p.t_f, p.t_f, 2.0 * p.t_f, t_s + tau];
    times.sort_by(f64::total_cmp);
    for t in times {
        check_at(&mut f, &r, t, rel, &what);
    }
    let e = r.events_until(t_s + tau);
    let F_max = f.get_real(vr::F_max);
    assert!(
        close(F_max, e.F_max, rel),
        "{what}: F_max {F_max} vs {}",
        e.F_max
    );
    assert!(
        close(f.get_real(vr::t_steady), t_s, rel),
        "{what}: t_steady"
    );
    assert!(
        close(f.get_real(vr::x_steady), x_s, rel),
        "{what}: x_steady"
    );
    // and on to t = 1e6 s: the terminal velocity, and x growing at V_t
    let T = last_time(f.api, f.c);
    let x_T = f.get_real(vr::x);
    assert_eq!(f.do_step(T, 1e6 - T), 0);
    assert!(all_finite(&mut f), "{what}: at 1e6 s");
    assert!(close(f.get_real(vr::V), p.V_t, 1e-12), "{what}: V at 1e6 s");
    // from t_s + tau on, x - V_t·t converges as e^(-2t/tau): the rest is below 1e-9 of x
    let x_lin = x_T + p.V_t * (1e6 - T);
    let gap = f.get_real(vr::x) - x_lin;
    assert!(
        gap.abs() <= 1e-9 * x_lin + p.V_t * tau,
        "{what}: x at 1e6 s off by {gap}"
    );
}

/// 1e-9: the FMU's rtol is 1e-12 and the reference's error ~1e-13 (16384 steps of RK4); the
/// bound leaves the error growth of long, stiff filling phases room.
const REL: f64 = 1e-9;

#[test]
fn masses_and_velocities_over_the_whole_range() {
    let api = api("Parachute");
    for m in [0.01, 1.0, 100.0, 1e4, 1e5] {
        for V0 in [1.0, 10.0, 100.0, 300.0] {
            // V0 = 1 and 10 m/s are at or below the terminal velocity (10 m/s): it accelerates
            check_case(
                &api,
                Inputs {
                    m,
                    V0,
                    ..Inputs::default()
                },
                REL,
            );
        }
    }
}

#[test]
fn inflation_exponents_half_and_six() {
    let api = api("Parachute");
    let d = Inputs::default();
    // beta = 0.5: d(CDA)/dt is infinite at t = 0; the reference takes 2^22 steps there (at
    // 2^18 its order-1.5 error is still 1e-9; measured against DOPRI at rtol 1e-14)
    for (beta, canopy, CDA_i) in [(6.0, 8, 0.0), (0.5, 3, 0.0), (0.5, 3, 1.0)] {
        let i = Inputs {
            beta: Some(beta),
            canopy,
            CDA_i,
            ..d
        };
        check_case(&api, i, REL);
    }
}

#[test]
fn communication_steps_from_1e_9_to_1e4_s() {
    let api = api("Parachute");
    let i = Inputs::default();
    let p = Parachute::new(&i).unwrap();
    let r = Reference::new(&p, 10.0);
    let mut f = fmu(&api, &i);
    // a thousand steps of 1e-9 s from line stretch
    let mut t = 0.0;
    for _ in 0..1000 {
        assert_eq!(f.do_step(t, 1e-9), 0);
        t += 1e-9;
    }
    let now = last_time(f.api, f.c);
    check_at(&mut f, &r, now, REL, "1e-9 steps from 0");
    // across t_f in steps of 1e-9
    let start = p.t_f - 5e-9;
    assert_eq!(
        f.do_step(last_time(f.api, f.c), start - last_time(f.api, f.c)),
        0
    );
    for _ in 0..10 {
        let now = last_time(f.api, f.c);
        assert_eq!(f.do_step(now, 1e-9), 0);
        let now = last_time(f.api, f.c);
        check_at(&mut f, &r, now, REL, "1e-9 steps across t_f");
    }
    // steps of 1e4 s
    let mut g = fmu(&api, &i);
    for k in 0..100 {
        assert_eq!(g.do_step(k as f64 * 1e4, 1e4), 0);
        assert!(all_finite(&mut g));
    }
    assert!(close(g.get_real(vr::V), p.V_t, 1e-12));
    take_log();
}

#[test]
fn parameters_outside_the_physical_range_are_refused() {
    let api = api("Parachute");
    // a mass so small that the drag area would underflow (no descent is defined there):
    // refused by modelDescription.xml's min, which the layer enforces for every Real
    for (r, v) in [
        (vr::m, 1e-320),
        (vr::m, 1e8),
        (vr::g, 1e-310),
        (vr::V0, 1e-200),
    ] {
        let f = Fmu::new(&api);
        take_log();
        assert_eq!(
            Call::SetReal(r, v).run(&Subject::parachute(), f.c),
            3,
            "{r} = {v}"
        );
        // the value as the shortest text that reads back (1e-310, not 310 digits)
        let shown = format!("{v:?}");
        let says = format!("= {} is outside its range", shown.trim_end_matches(".0"));
        let log = take_log();
        assert!(
            log.iter().any(|(_, m)| m.contains(&says)),
            "{says}: {log:?}"
        );
    }
}

#[test]
fn steps_to_a_state_that_is_not_finite_are_refused() {
    let api = api("Parachute");
    // x = V_t·t overflows long before t = 1e308, and so it does after a start of -1.7e308
    for start in [0.0, -1.7e308] {
        let mut f = Fmu::new(&api);
        let setup = Call::SetupExperiment {
            tol: None,
            start,
            stop: None,
        };
        assert_eq!(setup.run(&Subject::parachute(), f.c), 0);
        assert_eq!(
            Call::EnterInitializationMode.run(&Subject::parachute(), f.c),
            0
        );
        assert_eq!(
            Call::ExitInitializationMode.run(&Subject::parachute(), f.c),
            0
        );
        take_log();
        // SAFETY: a live instance; no pointers.
        let status = unsafe { (api.do_step)(f.c, start, 1e308, 1) };
        assert_eq!(status, 3, "start {start}");
        let log = take_log();
        assert!(log.iter().any(|(_, m)| m.contains("not finite")), "{log:?}");
        // the time did not move (the getters still answer in the Error state), and a reset
        // recovers
        assert_eq!(f.get_real(vr::time), start);
        assert_eq!(Call::Reset.run(&Subject::parachute(), f.c), 0);
    }
}
