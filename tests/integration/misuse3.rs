//! Every misuse of the FMI 3.0 C ABI gets a clean fmi3Error (or NULL from an instantiate
//! function) with a logged message; an error leaves the instance in Terminated (FMI 3.0 has
//! no error state), where it stays freeable and fmi3Reset brings it back; for every model
//! ([`Subject::all`]), from the same machinery as FMI 2.0's misuse tests.
//!
//! The oracle of the state-table walk is the layer's table itself, which
//! crates/fmi-layer/src/fmi3/state.rs tests pair by pair against a transcription of the
//! standard's "Allowed Function Calls": here it checks that every C function goes through the guard with its
//! own entry and that every refused pair ends in Terminated and recovers.

use crate::common::calls3::{time_of, Call3};
use crate::common::host3::{take_log, Fmu3, LOGGER};
use crate::common::subject::Subject;
use parachute::fmi3::state::{Func, Scope, State};
use std::ffi::{c_int, c_void, CString};
use std::ptr;

const OK: c_int = 0;
const ERROR: c_int = 3;

/// Asserts `status` is fmi3Error and that a message containing `words` was logged.
fn refused(status: c_int, words: &str, what: &str) {
    let log = take_log();
    assert_eq!(status, ERROR, "{what}: status {status}, log {log:?}");
    assert!(
        log.iter().any(|(s, m)| *s == ERROR && m.contains(words)),
        "{what}: no logged error containing {words:?} in {log:?}"
    );
}

/// After an error: the instance is in Terminated (getters answer, a step does not), and
/// fmi3Reset brings it back to a run.
fn recovers(s: &Subject, f: &mut Fmu3, me: bool) {
    let mut v = [0.0];
    let m = s.parameter.0;
    assert_eq!(
        f.get_float64s(&[m], &mut v),
        OK,
        "{}: a getter in Terminated",
        s.name
    );
    assert_eq!(
        Call3::plausible(Func::ExitInitializationMode, s).run(s, f.c),
        ERROR
    );
    assert_eq!(f.reset(), OK, "{}", s.name);
    f.initialize(me); // with event mode, through Event Mode to Step Mode
    if !me {
        assert_eq!(f.do_step(0.0, 0.5), OK, "{}: {:?}", s.name, take_log());
        assert!(f.get_float64(s.progress) > 0.0, "{}", s.name);
    } else {
        assert!(f.get_float64(s.progress).is_finite(), "{}", s.name);
    }
    take_log();
}

/// The states an instance of Co-Simulation (`me` false) or Model Exchange can be in (for
/// Co-Simulation, Event Mode with eventModeUsed).
fn states(me: bool) -> &'static [State] {
    use State::*;
    if me {
        &[
            Instantiated,
            InitializationMode,
            EventMode,
            ContinuousTimeMode,
            Terminated,
        ]
    } else {
        &[
            Instantiated,
            InitializationMode,
            EventMode,
            StepMode,
            Terminated,
        ]
    }
}

/// A fresh instance of `s` driven into `state` (Co-Simulation's Event Mode: an instance with
/// eventModeUsed after its initialization).
fn reach<'a>(s: &'a Subject, me: bool, state: State) -> Fmu3<'a> {
    let mut f = if !me && state == State::EventMode {
        Fmu3::with_events(&s.api3)
    } else {
        s.instance3(me)
    };
    let exit = Call3::plausible(Func::ExitInitializationMode, s);
    match state {
        State::Instantiated => {}
        State::InitializationMode => f.enter_initialization(),
        State::EventMode | State::StepMode => {
            f.enter_initialization();
            assert_eq!(exit.run(s, f.c), OK);
        }
        State::ContinuousTimeMode => f.initialize(true),
        State::Terminated => {
            f.initialize(me);
            assert_eq!(Call3::plausible(Func::Terminate, s).run(s, f.c), OK);
        }
    }
    take_log();
    f
}

/// Whether the table allows `func` in `state` for this interface.
fn allowed(func: Func, me: bool, state: State) -> bool {
    let of_interface = match func.scope() {
        Scope::Common => true,
        Scope::ModelExchange => me,
        Scope::CoSimulation => !me,
        Scope::ScheduledExecution => false,
    };
    of_interface && func.allowed_in(state)
}

#[test]
fn every_illegal_call_sequence_is_refused_and_reset_recovers() {
    for s in Subject::all() {
        let mut illegal = 0;
        for me in [false, true] {
            for &state in states(me) {
                for call in Call3::every(&s) {
                    if matches!(call.func, Func::FreeInstance | Func::Reset) {
                        continue; // allowed everywhere; recovers() calls Reset
                    }
                    let mut f = reach(&s, me, state);
                    let st = call.run(&s, f.c);
                    let log = take_log();
                    let sequence = log.iter().any(|(_, m)| m.contains("illegal call sequence"));
                    let what = format!("{}: {:?} in {state:?} (ME {me})", s.name, call.func);
                    if allowed(call.func, me, state) {
                        assert!(!sequence, "{what} is legal: {log:?}");
                    } else {
                        illegal += 1;
                        assert_eq!(st, ERROR, "{what}");
                        assert!(sequence, "{what}: {log:?}");
                        // the message names the instance, then the function called (each its
                        // own guard entry): FMI 3.0's logger has no instance name of its own
                        let named = log.iter().any(|(_, m)| {
                            m.strip_prefix("host3: ")
                                .is_some_and(|rest| rest.starts_with(call.func.name()))
                        });
                        assert!(named, "{what}: {log:?}");
                        recovers(&s, &mut f, me);
                    }
                }
            }
        }
        assert!(illegal > 250, "{}: {illegal} illegal pairs tried", s.name);
        eprintln!(
            "{}: {illegal} illegal FMI 3.0 (state, function) pairs refused",
            s.name
        );
    }
}

#[test]
fn a_null_instance_and_bad_instantiations_are_refused() {
    for s in Subject::all() {
        let e = &s.api3;
        for call in Call3::every(&s) {
            if call.func != Func::FreeInstance {
                let st = call.run(&s, ptr::null_mut());
                assert_eq!(st, ERROR, "{}: {:?}(NULL)", s.name, call.func);
            }
        }
        // SAFETY: NULL is accepted by fmi3FreeInstance.
        unsafe { (e.free_instance)(ptr::null_mut()) };
        let token = CString::new(e.token).unwrap();
        let bad = c"{00000000-0000-0000-0000-000000000000}";
        let (name, path, env) = (c"t".as_ptr(), c"".as_ptr(), ptr::null_mut());
        // SAFETY: (every instantiation below) NUL-terminated strings or NULL, a static
        // logger or none; nothing is kept but the returned instance, freed if not NULL.
        let cs = |n, t, event_mode: u8, required: &[u32], log| unsafe {
            let (r, nr) = (required.as_ptr(), required.len());
            (e.instantiate_cs)(
                n,
                t,
                path,
                0,
                0,
                event_mode,
                0,
                r,
                nr,
                env,
                log,
                ptr::null(),
            )
        };
        type Args<'a> = (
            *const std::ffi::c_char,
            *const std::ffi::c_char,
            u8,
            &'a [u32],
        );
        let cases: [(&str, Args, &str); 4] = [
            (
                "a wrong token",
                (name, bad.as_ptr(), 0, &[]),
                "instantiationToken",
            ),
            (
                "a NULL token",
                (name, ptr::null(), 0, &[]),
                "instantiationToken",
            ),
            (
                "a NULL name",
                (ptr::null(), token.as_ptr(), 0, &[]),
                "instanceName",
            ),
            (
                "intermediate variables",
                (name, token.as_ptr(), 0, &[1]),
                "intermediate",
            ),
        ];
        for (what, (n, t, event_mode, required), words) in cases {
            let c = cs(n, t, event_mode, required, Some(LOGGER));
            assert!(c.is_null(), "{}: {what}", s.name);
            refused(ERROR, words, &format!("{}: {what}", s.name));
        }
        assert!(
            cs(name, token.as_ptr(), 0, &[], None).is_null(),
            "no logger"
        );
        // SAFETY: as above.
        let me = unsafe { (e.instantiate_me)(name, bad.as_ptr(), path, 0, 0, env, Some(LOGGER)) };
        assert!(me.is_null());
        refused(ERROR, "instantiationToken", "ME: a wrong token");
        // SAFETY: as above; the callbacks, never called, may be NULL.
        let se = unsafe {
            (e.instantiate_se)(
                name,
                token.as_ptr(),
                path,
                0,
                0,
                env,
                Some(LOGGER),
                ptr::null(),
                ptr::null(),
                ptr::null(),
            )
        };
        assert!(
            se.is_null(),
            "{}: Scheduled Execution is not provided",
            s.name
        );
    }
}

#[test]
fn bad_arrays_types_and_values_are_errors_and_reset_recovers() {
    for s in Subject::all() {
        let e = &s.api3;
        let m = s.parameter.0;
        let enumeration = s.vr("canopy");
        let integer = s.vr("canopy_no");
        type Case<'a> = (&'a str, &'a str, Box<dyn Fn(&Fmu3) -> c_int + 'a>);
        // SAFETY: (every closure) live locals of the stated lengths, or NULL where the case
        // is a NULL array; `f.c` is a live instance.
        let cases: Vec<Case> = vec![
            (
                "nValues != nValueReferences",
                "nValues = 2",
                // SAFETY: a live instance; NULL or live locals, whatever the counts (the FMU checks them).
                Box::new(|f: &Fmu3| unsafe { (e.set_float64)(f.c, &m, 1, [1.0, 2.0].as_ptr(), 2) }),
            ),
            (
                "a NULL value array",
                "NULL",
                // SAFETY: a live instance; NULL or live locals, whatever the counts (the FMU checks them).
                Box::new(|f: &Fmu3| unsafe { (e.set_float64)(f.c, &m, 1, ptr::null(), 1) }),
            ),
            (
                "a NULL reference array",
                "NULL",
                // SAFETY: a live instance; NULL or live locals, whatever the counts (the FMU checks them).
                Box::new(|f: &Fmu3| unsafe { (e.set_float64)(f.c, ptr::null(), 1, &1.0, 1) }),
            ),
            (
                "an impossible length",
                "impossible length",
                // SAFETY: a live instance; NULL or live locals, whatever the counts (the FMU checks them).
                Box::new(|f: &Fmu3| unsafe {
                    (e.set_float64)(f.c, &m, usize::MAX, &1.0, usize::MAX)
                }),
            ),
            (
                "an unknown value reference",
                "9999",
                // SAFETY: a live instance; NULL or live locals, whatever the counts (the FMU checks them).
                Box::new(|f: &Fmu3| unsafe { (e.set_float64)(f.c, &9999, 1, &1.0, 1) }),
            ),
            (
                "NaN",
                "NaN",
                // SAFETY: a live instance; NULL or live locals, whatever the counts (the FMU checks them).
                Box::new(|f: &Fmu3| unsafe { (e.set_float64)(f.c, &m, 1, &f64::NAN, 1) }),
            ),
            (
                "an Enumeration as Int32",
                "not of type Integer",
                // SAFETY: a live instance; NULL or live locals, whatever the counts (the FMU checks them).
                Box::new(|f: &Fmu3| unsafe { (e.set_int32)(f.c, &enumeration, 1, &3, 1) }),
            ),
            (
                "an Integer as Int64",
                "not of type Enumeration",
                // SAFETY: a live instance; NULL or live locals, whatever the counts (the FMU checks them).
                Box::new(|f: &Fmu3| unsafe { (e.set_int64)(f.c, &integer, 1, &3, 1) }),
            ),
            (
                "an Enumeration beyond 32 bits",
                "not one of its values",
                // SAFETY: a live instance; NULL or live locals, whatever the counts (the FMU checks them).
                Box::new(|f: &Fmu3| unsafe { (e.set_int64)(f.c, &enumeration, 1, &(1 << 40), 1) }),
            ),
            (
                "a Float32 reference",
                "no Float32 variables",
                // SAFETY: a live instance; NULL or live locals, whatever the counts (the FMU checks them).
                Box::new(|f: &Fmu3| unsafe { (e.set_float32)(f.c, &m, 1, &1.0, 1) }),
            ),
            (
                "a seed of the wrong length",
                "nSeed = 2",
                // SAFETY: a live instance; NULL or live locals, whatever the counts (the FMU checks them).
                Box::new(|f: &Fmu3| unsafe {
                    let mut out = 0.0;
                    (e.get_directional_derivative)(
                        f.c,
                        &m,
                        1,
                        &m,
                        1,
                        [1.0, 1.0].as_ptr(),
                        2,
                        &mut out,
                        1,
                    )
                }),
            ),
        ];
        for (what, words, case) in &cases {
            let mut f = s.instance3(false);
            if what.starts_with("a seed") {
                f.enter_initialization();
            }
            take_log();
            refused(case(&f), words, &format!("{}: {what}", s.name));
            recovers(&s, &mut f, false);
        }
        // a boolean byte other than 0 or 1 is true, not undefined behaviour
        let switch = s.vr("use_D0");
        let mut f = s.instance3(false);
        // SAFETY: one value reference and one byte.
        assert_eq!(unsafe { (e.set_boolean)(f.c, &switch, 1, &7, 1) }, OK);
        f.enter_initialization();
        let mut b = [0u8];
        assert_eq!(
            // SAFETY: one value reference and one output.
            unsafe { (e.get_boolean)(f.c, &switch, 1, b.as_mut_ptr(), 1) },
            OK
        );
        assert_eq!(b, [1]);
    }
}

/// A step must start at the FMU's time, and after a refused one the instance is
/// Terminated; nothing non-finite ever leaves with fmi3OK.
#[test]
fn a_bad_step_is_refused_and_outputs_stay_finite() {
    for s in Subject::all() {
        for (t, h, words) in [
            (1.0, 0.1, "not the FMU's current time"),
            (0.0, 0.0, "h > 0"),
            (0.0, f64::NAN, "h > 0"),
            (0.0, f64::INFINITY, "finite"),
        ] {
            let mut f = s.instance3(false);
            f.initialize(false);
            refused(
                f.do_step(t, h),
                words,
                &format!("{}: doStep({t}, {h})", s.name),
            );
            recovers(&s, &mut f, false);
        }
        let mut f = s.instance3(false);
        f.initialize(false);
        for k in 0..200 {
            assert_eq!(f.do_step(k as f64 * 0.05, 0.05), OK);
            assert_eq!(time_of(&s, f.c), k as f64 * 0.05 + 0.05, "t + h");
            let mut v = vec![0.0; s.outputs.len()];
            assert_eq!(f.get_float64s(s.outputs, &mut v), OK);
            assert!(v.iter().all(|x| x.is_finite()), "{}: {v:?}", s.name);
        }
    }
}

#[test]
fn model_exchange_time_never_goes_before_the_last_accepted_point() {
    let call = |func, x| Call3 { func, vr: 0, x };
    for s in Subject::all() {
        let mut f = s.instance3(true);
        f.initialize(true);
        take_log();
        let what = |c: &str| format!("{}: {c}", s.name);
        let set_time = |f: &Fmu3, t| call(Func::SetTime, t).run(&s, f.c);
        refused(set_time(&f, -1.0), "before 0", &what("start 0, then -1"));
        recovers(&s, &mut f, true);
        // within a rejected step, back is allowed; before the accepted point, not
        for t in [2.0, 1.0, 1.5] {
            assert_eq!(set_time(&f, t), OK, "{}", what(&t.to_string()));
        }
        assert_eq!(call(Func::CompletedIntegratorStep, 0.0).run(&s, f.c), OK);
        refused(
            set_time(&f, 1.0),
            "before 1.5",
            &what("1.5 accepted, then 1"),
        );
        take_log();
    }
}

#[test]
fn a_velocity_beyond_the_models_range_is_refused_where_it_is_set() {
    let with_states = Subject::all()
        .into_iter()
        .filter(|s| s.description.n_states == 2);
    let mut n = 0;
    for s in with_states {
        n += 1;
        let mut f = s.instance3(true);
        f.initialize(true);
        take_log();
        let x = [1e200, 0.0];
        // SAFETY: a live instance; two states.
        let st = unsafe { (s.api3.set_continuous_states)(f.c, x.as_ptr(), 2) };
        refused(st, "V = 1e200 m/s is beyond the model's range", s.name);
        recovers(&s, &mut f, true);
    }
    assert_eq!(n, 1, "Parachute has the states");
}

#[test]
fn an_event_mode_state_is_refused_by_an_instance_without_event_mode() {
    for s in Subject::all() {
        let mut with = Fmu3::with_event_mode(&s.api3, false);
        with.enter_initialization();
        // SAFETY: a live instance; no pointers.
        assert_eq!(unsafe { (s.api3.exit_initialization_mode)(with.c) }, OK);
        let in_event_mode = crate::state_fuzz::fmi3::serialize(&with);
        let mut without = s.instance3(false);
        without.initialize(false);
        take_log();
        let mut h = ptr::null_mut();
        let data = in_event_mode.as_ptr();
        // SAFETY: a live instance; `data` has its length; a live handle slot.
        let st =
            unsafe { (s.api3.deserialize_fmu_state)(without.c, data, in_event_mode.len(), &mut h) };
        refused(st, "without eventModeUsed", s.name);
        // the instance that wrote it reads it back
        let mut h = ptr::null_mut();
        // SAFETY: as above.
        let st =
            unsafe { (s.api3.deserialize_fmu_state)(with.c, data, in_event_mode.len(), &mut h) };
        assert_eq!(st, OK, "{}: {:?}", s.name, take_log());
    }
}

#[test]
fn a_step_checks_its_arguments_before_it_runs() {
    for s in Subject::all() {
        // each output NULL in turn: refused, and the time has not moved
        for k in 0..4 {
            let mut f = s.instance3(false);
            f.initialize(false);
            take_log();
            let (mut a, mut b, mut c, mut t) = (0u8, 0u8, 0u8, 0.0);
            let mut outs: [*mut c_void; 4] = [
                (&raw mut a).cast(),
                (&raw mut b).cast(),
                (&raw mut c).cast(),
                (&raw mut t).cast(),
            ];
            outs[k] = ptr::null_mut();
            // SAFETY: a live instance; live outputs but the one NULL.
            let st = unsafe {
                (s.api3.do_step)(
                    f.c,
                    0.0,
                    0.5,
                    0,
                    outs[0].cast(),
                    outs[1].cast(),
                    outs[2].cast(),
                    outs[3].cast(),
                )
            };
            refused(st, "is NULL", &format!("{}: output {k} NULL", s.name));
            assert_eq!(time_of(&s, f.c), 0.0, "{}: the step did not run", s.name);
        }
        // with early return, a step from the wrong time is named as the master passed it
        let mut f = Fmu3::with_event_mode(&s.api3, true);
        f.initialize(false);
        take_log();
        refused(
            f.do_step(5.0, 1.0),
            "currentCommunicationPoint = 5 is not",
            s.name,
        );
        // a step that cannot advance the time
        let mut f = s.instance3(false);
        f.initialize(false);
        assert_eq!(f.do_step(0.0, 1.0), OK);
        take_log();
        refused(f.do_step(1.0, 1e-300), "does not advance the time", s.name);
    }
}

/// A write of ParachuteForce's velocity, its three scalars in one fmi3SetFloat64, with a NaN
/// in the middle is refused and changes none of them.
#[test]
fn a_refused_velocity_write_changes_nothing() {
    use parachute::parachute_force_description::vr;
    let s = Subject::force();
    let mut f = s.instance3(false);
    f.initialize(false);
    let v = [vr::v_x, vr::v_y, vr::v_z];
    let set = |x: [f64; 3]| {
        // SAFETY: a live instance; three value references and three values.
        unsafe { (s.api3.set_float64)(f.c, v.as_ptr(), 3, x.as_ptr(), 3) }
    };
    assert_eq!(set([4.0, 5.0, 6.0]), OK);
    take_log();
    refused(set([1.0, f64::NAN, 3.0]), "NaN", "v");
    let mut now = [0.0; 3];
    // SAFETY: as above, to be written.
    let st = unsafe { (s.api3.get_float64)(f.c, v.as_ptr(), 3, now.as_mut_ptr(), 3) };
    assert_eq!((st, now), (OK, [4.0, 5.0, 6.0]));
}
