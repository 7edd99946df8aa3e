//! The FMU, through its C ABI, against the independent reference: `Reference::independent`
//! derives D0 (Eq. 8), t_f (Eq. 2), (CDA)0 and V_t itself from its own reading of Table 1
//! (data/canopies.csv) and shares no code with the physics crate. Every Table 1 canopy at the five
//! (m, V0) operating points of Tables 2-6, plus cases with a drag area at line stretch and
//! with each override (D0, CD0, n, beta).
//!
//! Tolerances: the reference's own error is about 1e-13 (RK4 at 2^14 steps per filling
//! time); the FMU integrates at rtol 1e-12. So values agree to 1e-9, and the calculated
//! parameters, closed-form arithmetic on both sides, to 1e-13. t_O is a maximum's instant,
//! known only to about sqrt(1e-13) of the peak's curvature by either root-finder: 1e-6.

use crate::common::host::{api, Api, Fmu};
use parachute::parachute::fmi2 as e;
use parachute::parachute_description::vr;
use parachute_validation::reference::rk4::Reference;
use parachute_validation::reference::{Case, Params};
use std::ffi::c_int;

fn close(a: f64, b: f64, rel: f64) -> bool {
    (a - b).abs() <= rel * b.abs().max(1e-300)
}

/// The FMU with the parameters of `c` (the others at their start values), initialized.
fn fmu<'a>(api: &'a Api, c: &Case) -> Fmu<'a> {
    let mut f = Fmu::new(api);
    f.set_integer(vr::canopy, c.canopy);
    for (r, v) in [(vr::m, c.m), (vr::V0, c.V0), (vr::CDA_i, c.CDA_i)] {
        f.set_real(r, v);
    }
    for (flag, r, v) in [
        (vr::use_D0, vr::D0_user, c.D0),
        (vr::use_CD0, vr::CD0_user, c.CD0),
        (vr::use_n, vr::n_user, c.n),
        (vr::use_beta, vr::beta_user, c.beta),
    ] {
        if let Some(v) = v {
            let on: c_int = 1;
            // SAFETY: a live instance; one value reference and one value.
            assert_eq!(unsafe { e::fmi2SetBoolean(f.c, &flag, 1, &on) }, 0);
            f.set_real(r, v);
        }
    }
    f.initialize(None);
    f
}

fn check(api: &Api, c: &Case) {
    let p = Params::derive(c);
    let what = format!("{c:?}");
    let mut f = fmu(api, c);
    for (r, want, name) in [
        (vr::D0, p.D0, "D0"),
        (vr::CDA0, p.CDA0, "CDA0"),
        (vr::t_f, p.t_f, "t_f"),
        (vr::V_t, p.V_t, "V_t"),
        (vr::beta, p.beta, "beta"),
    ] {
        let got = f.get_real(r);
        assert!(close(got, want, 1e-13), "{what}: {name} {got} vs {want}");
    }
    let r = Reference::independent(c, 4.0 * p.t_f);
    let ev = r.events_until(r.t_end());
    let mut now = 0.0;
    let last = (1.2 * ev.t_steady).min(r.t_end());
    for t in [0.25 * p.t_f, 0.5 * p.t_f, p.t_f, 2.0 * p.t_f, last] {
        if t <= now {
            continue;
        }
        assert_eq!(f.do_step(now, t - now), 0, "{what}: step to {t}");
        now = t;
        let y = r.at(t);
        let (V, x) = (f.get_real(vr::V), f.get_real(vr::x));
        assert!(close(V, y[0], 1e-9), "{what}: V({t}) {V} vs {}", y[0]);
        assert!(close(x, y[1], 1e-9), "{what}: x({t}) {x} vs {}", y[1]);
    }
    let (F_max, t_O) = (f.get_real(vr::F_max), f.get_real(vr::t_O));
    let (t_s, x_s) = (f.get_real(vr::t_steady), f.get_real(vr::x_steady));
    assert!(
        close(F_max, ev.F_max, 1e-9),
        "{what}: F_max {F_max} vs {}",
        ev.F_max
    );
    assert!(close(t_O, ev.t_O, 1e-6), "{what}: t_O {t_O} vs {}", ev.t_O);
    assert!(
        close(t_s, ev.t_steady, 1e-9),
        "{what}: t_steady {t_s} vs {}",
        ev.t_steady
    );
    assert!(
        close(x_s, ev.x_steady, 1e-9),
        "{what}: x_steady {x_s} vs {}",
        ev.x_steady
    );
}

/// The (m, V0) of Tables 2-6.
const OPERATING_POINTS: [(f64, f64); 5] = [
    (100.0, 100.0),
    (1500.0, 100.0),
    (100.0, 50.0),
    (100.0, 152.0),
    (50.0, 100.0),
];

#[test]
fn every_canopy_at_every_operating_point_matches_the_independent_reference() {
    let api = api("Parachute");
    for canopy in 1..=16 {
        for (m, V0) in OPERATING_POINTS {
            check(&api, &Case::paper(canopy, m, V0));
        }
    }
}

#[test]
fn initial_drag_area_and_every_override_match_the_independent_reference() {
    let api = api("Parachute");
    let d = |canopy| Case::paper(canopy, 100.0, 100.0);
    for c in [
        Case { CDA_i: 0.3, ..d(8) },
        Case { CDA_i: 0.5, ..d(4) },
        Case {
            D0: Some(11.5),
            m: 158.0,
            V0: 61.0,
            ..d(9)
        },
        Case {
            CD0: Some(0.7),
            ..d(5)
        },
        Case {
            n: Some(9.0),
            ..d(10)
        },
        Case {
            beta: Some(2.0),
            ..d(1)
        },
        Case {
            beta: Some(6.0),
            ..d(14)
        },
        Case {
            beta: Some(0.5),
            CDA_i: 0.2,
            ..d(12)
        },
    ] {
        check(&api, &c);
    }
}
