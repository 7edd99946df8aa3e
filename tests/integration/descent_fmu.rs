//! ParachuteDescent through its C exports: Co-Simulation ends at the touchdown the way each
//! standard says (FMI 2.0: fmi2Discard, fmi2Terminated and fmi2LastSuccessfulTime; FMI 3.0:
//! terminateSimulation with lastSuccessfulTime, returning early where the master allows it),
//! and its results do not depend on the communication step: the descent is computed once,
//! every event located exactly, so any step sizes give the same touchdown and peaks bit for
//! bit.

use crate::common::host::{api, Fmu};
use crate::common::host3::{api3, Fmu3};
use parachute::parachute_descent_description::{block_vr, vr};

const OK: i32 = 0;
const DISCARD: i32 = 2;
const ERROR: i32 = 3;

/// The outputs that hold from touchdown on, and the peaks.
fn landed() -> Vec<u32> {
    let (d, m) = (block_vr::drogue_canopy, block_vr::main_canopy);
    vec![
        vr::t_td,
        vr::x_td,
        vr::y_td,
        vr::v_td,
        vr::v_z_td,
        vr::h,
        d.F_max_1,
        d.t_O_1,
        m.F_max_1,
        m.F_max_2,
        m.F_max_3,
        m.t_O_1,
        m.t_O_2,
        m.t_O_3,
        vr::main_F_max,
    ]
}

/// An FMI 2.0 run from the start values with steps of `h` to touchdown: the outputs there
/// and the last successful time.
fn run2(h: f64) -> (Vec<f64>, f64) {
    let api = api("ParachuteDescent");
    let mut f = Fmu::new(&api);
    assert_eq!(f.initialize(None), OK);
    let mut t = 0.0;
    let status = loop {
        let st = f.do_step(t, h);
        if st != OK {
            break st;
        }
        t += h;
        assert!(t < 1e3, "no touchdown by {t} s");
    };
    assert_eq!(status, DISCARD, "the step that reaches touchdown");
    let (mut terminated, mut last) = (0, f64::NAN);
    // SAFETY: a live instance and one live output each.
    unsafe {
        assert_eq!((api.get_boolean_status)(f.c, 3, &mut terminated), OK);
        assert_eq!((api.get_real_status)(f.c, 2, &mut last), OK);
    }
    assert_eq!(terminated, 1, "fmi2Terminated");
    assert!(t < last && last <= t + h, "{t} < {last} <= {t} + {h}");
    let vrs = landed();
    let mut out = vec![0.0; vrs.len()];
    assert_eq!(f.get_reals(&vrs, &mut out), OK);
    assert!(f.get_boolean(vr::touchdown));
    // StepFailed: no step goes further
    assert_eq!(f.do_step(last, h), ERROR);
    (out, last)
}

#[test]
fn fmi2_co_simulation_ends_at_touchdown_the_same_for_any_step() {
    let (want, t_td) = run2(0.1);
    assert_eq!(want[0], t_td, "t_td is the last successful time");
    assert!(want[5].abs() < 1e-9, "h = {} at touchdown", want[5]);
    assert!(want.iter().all(|v| v.is_finite()));
    for h in [0.37, 3.0, 50.0, 1e3] {
        let (got, last) = run2(h);
        assert_eq!(got, want, "h = {h}");
        assert_eq!(last, t_td, "h = {h}");
    }
}

/// FMI 3.0: terminateSimulation at the touchdown, lastSuccessfulTime the touchdown; with
/// earlyReturnAllowed the step returns early, without it earlyReturn stays false; the
/// values are FMI 2.0's bit for bit.
#[test]
fn fmi3_co_simulation_ends_at_touchdown_with_terminate_simulation() {
    let (want, t_td) = run2(0.1);
    let api = api3("ParachuteDescent");
    for early in [false, true] {
        for h in [0.1, 7.0] {
            let mut f = Fmu3::with_event_mode(&api, early);
            f.initialize(false);
            let mut t = 0.0;
            loop {
                let (st, _, early_return, last, stop) = f.do_step_end(t, h);
                assert_eq!(st, OK);
                if stop {
                    assert_eq!(last, t_td, "early {early}, h = {h}");
                    assert_eq!(early_return, early && last < t + h);
                    break;
                }
                t = last;
                assert!(t < 1e3);
            }
            let vrs = landed();
            let mut out = vec![0.0; vrs.len()];
            assert_eq!(f.get_float64s(&vrs, &mut out), OK);
            assert_eq!(out, want, "early {early}, h = {h}");
        }
    }
}
