//! Every misuse of the C ABI gets a clean fmi2Error (or NULL from fmi2Instantiate) with a
//! logged message, and the instance stays freeable and comes back with fmi2Reset; for every
//! model ([`Subject::all`]). The cases and answers are tabulated in docs/reliability.md.

use crate::common::calls::{last_time, serialize, Call};
use crate::common::host::{take_log, Callbacks, Fmu, CALLBACKS};
use crate::common::subject::Subject;
use parachute::fmi::vars::{Causality, VarType};
use std::ffi::{c_char, c_int, c_void, CString};
use std::ptr;

const OK: c_int = 0;
const ERROR: c_int = 3;

/// Asserts `status` is fmi2Error and that a message containing `words` was logged.
fn refused(status: c_int, words: &str, what: &str) {
    let log = take_log();
    assert_eq!(status, ERROR, "{what}: status {status}, log {log:?}");
    assert!(
        log.iter().any(|(s, m)| *s == ERROR && m.contains(words)),
        "{what}: no logged error containing {words:?} in {log:?}"
    );
}

/// After an error: fmi2Reset brings the instance back, and it runs.
fn recovers(s: &Subject, f: &mut Fmu, me: bool) {
    assert_eq!(Call::Reset.run(s, f.c), OK, "{}", s.name);
    f.initialize(None);
    if me {
        f.enter_continuous_time();
        assert!(f.get_real(s.progress).is_finite(), "{}", s.name);
        if s.description.n_states > 0 {
            let n = s.description.n_states;
            assert!(f.derivatives_of(n)[0].is_finite(), "{}", s.name);
        }
    } else {
        assert_eq!(f.do_step(0.0, 0.5), OK, "{}", s.name);
        assert!(f.get_real(s.progress) > 0.0, "{}", s.name);
    }
    take_log();
}

/// Setup (start 0, stop time `stop` if given) and initialization, each expected to succeed.
fn initialize(s: &Subject, f: &Fmu, stop: Option<f64>) {
    let setup = Call::SetupExperiment {
        tol: None,
        start: 0.0,
        stop,
    };
    for c in [
        setup,
        Call::EnterInitializationMode,
        Call::ExitInitializationMode,
    ] {
        assert_eq!(c.run(s, f.c), OK, "{}: {c:?}", s.name);
    }
}

#[test]
fn bad_parameter_values_are_errors() {
    for s in Subject::all() {
        for (name, r) in s.real_parameters() {
            // the XML's min says what the range holds: a parameter with min 0 may be 0
            // (CDA_i = 0 is the paper's case, a reefed stage's n or beta 0 means the
            // canopy's, a time 0 is none), one with a negative min may be negative (a
            // velocity, the wind, the ground); SF must exceed 1, and an over-inflation
            // factor be at least 1. The rules of a canopy's variables are the same with a
            // prefix (a model with two canopies).
            let min = s
                .description
                .variables
                .iter()
                .find(|v| v.vr == r)
                .unwrap()
                .min;
            let base = ["drogue_", "main_"]
                .iter()
                .find_map(|p| name.strip_prefix(p))
                .unwrap_or(name);
            let mut bad = vec![f64::NAN, f64::INFINITY, f64::NEG_INFINITY];
            let negative_ok = min < 0.0 && min.is_finite();
            if negative_ok {
                bad.push(min - 1.0);
            } else {
                bad.extend([-1.0, -1e-300]);
            }
            if !negative_ok && min != 0.0 {
                bad.push(0.0);
            }
            if base == "SF" {
                bad.extend([1.0, 0.5]);
            }
            if base == "Cx" || base.starts_with("reef_Cx_") {
                bad.push(1.0 - f64::EPSILON);
            }
            for v in bad {
                let mut f = s.instance(false);
                take_log();
                let what = format!("{}: {name} = {v}", s.name);
                refused(Call::SetReal(r, v).run(&s, f.c), name, &what);
                recovers(&s, &mut f, false);
            }
        }
        // an initial drag area larger than the full one is refused when the model is built
        let mut f = s.instance(false);
        f.set_real(s.vr("CDA_i"), 1e6);
        let setup = Call::SetupExperiment {
            tol: None,
            start: 0.0,
            stop: None,
        };
        assert_eq!(setup.run(&s, f.c), OK);
        assert_eq!(Call::EnterInitializationMode.run(&s, f.c), OK);
        let exit = Call::ExitInitializationMode.run(&s, f.c);
        refused(exit, "CDA_i", &format!("{}: CDA_i > CDA0", s.name));
        recovers(&s, &mut f, false);
        // an over-inflation with no time to return is refused when the model is built
        if s.description.variables.iter().any(|v| v.name == "Cx") {
            let mut f = s.instance(false);
            f.set_real(s.vr("Cx"), 1.2);
            assert_eq!(setup.run(&s, f.c), OK);
            assert_eq!(Call::EnterInitializationMode.run(&s, f.c), OK);
            let exit = Call::ExitInitializationMode.run(&s, f.c);
            refused(
                exit,
                "t_x = 0, but Cx = 1.2",
                &format!("{}: Cx > 1, t_x = 0", s.name),
            );
            recovers(&s, &mut f, false);
        }
    }
}

/// Reefing the stages cannot follow is refused when the model is built, with a message
/// naming the parameter: too many stages, ratios or cut times out of order, a ratio of 1, a
/// first stage smaller than the drag area at line stretch.
#[test]
fn bad_reefing_is_refused_at_initialization() {
    let cases: [(&str, &[(&str, f64)]); 4] = [
        ("reef_stages", &[]),
        ("reef_ratio_2", &[("reef_ratio_2", 0.05)]),
        ("reef_time_3", &[("reef_time_3", 4.0)]),
        ("reef_ratio_1", &[("CDA_i", 10.0), ("reef_ratio_1", 1e-3)]),
    ];
    let reefed = Subject::all().into_iter();
    for s in reefed.filter(|s| {
        s.description
            .variables
            .iter()
            .any(|v| v.name == "reef_stages")
    }) {
        for (k, (named, reals)) in cases.iter().enumerate() {
            let mut f = s.instance(false);
            let stages = if k == 0 { 4 } else { 3 };
            let st = Call::SetInteger(s.vr("reef_stages"), stages).run(&s, f.c);
            assert_eq!(st, OK, "{}", s.name);
            for &(name, v) in *reals {
                f.set_real(s.vr(name), v);
            }
            initialize_refused(&s, &f, named);
            recovers(&s, &mut f, false);
        }
    }
}

/// A reefed stage's values that no run can take are refused where they are set, through the
/// C ABI, naming the parameter (its XML range, and the canopy block's rules beyond it), in
/// every model with a canopy; the instance recovers.
#[test]
fn a_stages_extremes_are_refused_where_they_are_set() {
    let cases = [
        ("reef_time_1", 5e-324),
        ("reef_ratio_1", 1e-308),
        ("reef_ratio_1", 1.0),
        ("reef_n_1", 5e-324),
        ("reef_beta_2", 1e-3),
    ];
    let reefed = Subject::all().into_iter();
    for s in reefed.filter(|s| s.description.variables.iter().any(|v| v.name == "reef_n_1")) {
        for (name, v) in cases {
            let mut f = s.instance(false);
            let what = format!("{}: {name} = {v:e}", s.name);
            refused(Call::SetReal(s.vr(name), v).run(&s, f.c), name, &what);
            recovers(&s, &mut f, false);
        }
    }
}

/// Setup and Enter succeed, Exit is refused with a message naming `named`.
fn initialize_refused(s: &Subject, f: &Fmu, named: &str) {
    let setup = Call::SetupExperiment {
        tol: None,
        start: 0.0,
        stop: None,
    };
    assert_eq!(setup.run(s, f.c), OK);
    assert_eq!(Call::EnterInitializationMode.run(s, f.c), OK);
    let exit = Call::ExitInitializationMode.run(s, f.c);
    refused(exit, named, &format!("{}: bad {named}", s.name));
}

#[test]
fn unknown_canopies_and_fixed_parameters_after_initialization() {
    for s in Subject::all() {
        // canopy_no = 0 is valid (it means "use canopy")
        let bad: [(&str, &[i32]); 2] = [
            ("canopy", &[0, 17, -1, i32::MAX, i32::MIN]),
            ("canopy_no", &[17, -1, i32::MAX, i32::MIN]),
        ];
        for (name, values) in bad {
            for &v in values {
                let mut f = s.instance(false);
                let what = format!("{}: {name} {v}", s.name);
                let st = Call::SetInteger(s.vr(name), v).run(&s, f.c);
                refused(st, &format!("{name} = {v}"), &what);
                recovers(&s, &mut f, false);
            }
        }
        let mut f = s.instance(false);
        f.initialize(None);
        let fixed = [
            Call::SetReal(s.vr("m"), 50.0),
            Call::SetInteger(s.vr("canopy"), 4),
            Call::SetInteger(s.vr("canopy_no"), 4),
        ];
        for c in fixed {
            refused(
                c.run(&s, f.c),
                "cannot be set",
                &format!("{}: {c:?} after init", s.name),
            );
            recovers(&s, &mut f, false);
        }
        // a calculated parameter or an output is never settable
        let calculated = s.first(VarType::Real, Causality::CalculatedParameter);
        let output = s.first(VarType::Real, Causality::Output);
        for r in [calculated, output] {
            let mut f = s.instance(false);
            let st = Call::SetReal(r, 1.0).run(&s, f.c);
            refused(st, "cannot be set", &format!("{}: set {r}", s.name));
            recovers(&s, &mut f, false);
        }
    }
}

#[test]
fn bad_value_references_and_arrays() {
    for s in Subject::all() {
        let e = &s.api;
        let mut f = s.instance(false);
        f.initialize(None);
        let integer = s.first(VarType::Integer, Causality::Parameter);
        let boolean = s.first(VarType::Boolean, Causality::Parameter);
        for (call, words) in [
            (Call::GetReal(9999), "unknown value reference"),
            (Call::GetInteger(s.progress), "not Integer"),
            (Call::GetBoolean(integer), "Boolean"),
            (Call::GetReal(boolean), "not Real"),
        ] {
            refused(call.run(&s, f.c), words, &format!("{}: {call:?}", s.name));
            recovers(&s, &mut f, false);
        }
        // nvr = 0 is a valid empty request, with or without arrays
        // SAFETY: zero-length requests with NULL arrays, which the standard allows.
        unsafe {
            assert_eq!((e.get_real)(f.c, ptr::null(), 0, ptr::null_mut()), OK);
            assert_eq!((e.set_real)(f.c, ptr::null(), 0, ptr::null()), OK);
            assert_eq!((e.get_integer)(f.c, ptr::null(), 0, ptr::null_mut()), OK);
            assert_eq!((e.get_boolean)(f.c, ptr::null(), 0, ptr::null_mut()), OK);
        }
        // NULL arrays with nvr > 0, one call at a time (each is refused, then reset)
        let r = s.progress;
        let null_array = |k: usize, c: *mut c_void| {
            let (mut v, mut d) = (0.0, [0.0; 2]);
            // SAFETY: the FMU must check the NULL pointers before reading them; the others
            // are live locals of the stated lengths.
            unsafe {
                match k {
                    0 => (e.get_real)(c, ptr::null(), 1, &mut v),
                    1 => (e.get_real)(c, &r, 1, ptr::null_mut()),
                    2 => (e.set_real)(c, &r, 2, ptr::null()),
                    3 => (e.get_boolean)(c, ptr::null(), 3, ptr::null_mut()),
                    _ => (e.get_directional_derivative)(
                        c,
                        ptr::null(),
                        1,
                        &r,
                        1,
                        &1.0,
                        d.as_mut_ptr(),
                    ),
                }
            }
        };
        for k in 0..5 {
            refused(
                null_array(k, f.c),
                "NULL",
                &format!("{}: NULL array, case {k}", s.name),
            );
            recovers(&s, &mut f, false);
        }
        // a length no array can have (more than isize::MAX bytes): refused before any
        // slice is formed
        let mut v = 0.0;
        // SAFETY: the FMU must refuse the length before reading either array.
        let st = unsafe { (e.get_real)(f.c, &r, usize::MAX, &mut v) };
        refused(
            st,
            "impossible length",
            &format!("{}: nvr = usize::MAX", s.name),
        );
        recovers(&s, &mut f, false);
    }
}

#[test]
fn null_instances_bad_guids_callbacks_and_types() {
    for s in Subject::all() {
        let e = &s.api;
        // A NULL instance: fmi2Error from every function, nothing to log to (no instance).
        for (name, call) in Call::every(&s) {
            assert_eq!(
                call.run(&s, ptr::null_mut()),
                ERROR,
                "{}: {name}(NULL)",
                s.name
            );
        }
        // SAFETY: NULL is accepted by fmi2FreeInstance.
        unsafe { (e.free_instance)(ptr::null_mut()) };
        let name = CString::new("t").unwrap();
        let guid = CString::new(e.guid).unwrap();
        let bad_guid = CString::new("{00000000-0000-0000-0000-000000000000}").unwrap();
        let inst = |n: *const c_char, t: c_int, g: &CString, cb: *const Callbacks| {
            // SAFETY: NUL-terminated strings or NULL; `cb` is NULL or a live callback table.
            unsafe { (e.instantiate)(n, t, g.as_ptr(), c"".as_ptr(), cb, 0, 0) }
        };
        assert!(inst(name.as_ptr(), 1, &bad_guid, &*CALLBACKS).is_null());
        refused(ERROR, "GUID", "wrong GUID");
        assert!(
            inst(name.as_ptr(), 1, &guid, ptr::null()).is_null(),
            "NULL callbacks"
        );
        let no_logger = crate::common::host::without_logger();
        assert!(
            inst(name.as_ptr(), 1, &guid, &no_logger).is_null(),
            "NULL logger"
        );
        assert!(inst(name.as_ptr(), 7, &guid, &*CALLBACKS).is_null());
        refused(ERROR, "fmuType", "fmuType 7");
        assert!(inst(ptr::null(), 1, &guid, &*CALLBACKS).is_null());
        refused(ERROR, "instanceName", "NULL instance name");
    }
}

#[test]
fn bad_steps() {
    for s in Subject::all() {
        let mut f = s.instance(false);
        initialize(&s, &f, Some(1.0));
        for (t, h, words) in [
            (0.0, 0.0, "h > 0"),
            (0.0, -0.1, "h > 0"),
            (0.0, f64::NAN, "finite"),
            (0.0, f64::INFINITY, "finite"),
            (0.5, 0.1, "not the FMU's current time"),
            (0.0, 1.5, "stopTime"),
        ] {
            // SAFETY: a live instance; no pointers.
            let st = unsafe { (s.api.do_step)(f.c, t, h, 1) };
            refused(st, words, &format!("{}: DoStep({t}, {h})", s.name));
            assert_eq!(Call::Reset.run(&s, f.c), OK);
            initialize(&s, &f, Some(1.0));
        }
        // the last step may end exactly at the stop time
        assert_eq!(f.do_step(0.0, 1.0), OK);
        take_log();
    }
}

/// Deserializes `bytes` into a new FMU state of `f` and sets it; returns the first non-OK
/// status.
fn restore(f: &Fmu, bytes: &[u8]) -> c_int {
    let (e, mut s) = (f.api, ptr::null_mut());
    // SAFETY: a live instance; `bytes` has the stated length.
    unsafe {
        let st = (e.deserialize_fmu_state)(f.c, bytes.as_ptr().cast(), bytes.len(), &mut s);
        if st != OK {
            return st;
        }
        let st = (e.set_fmu_state)(f.c, s);
        (e.free_fmu_state)(f.c, &mut s);
        st
    }
}

/// Hostile byte strings made from a good serialized state, each with words its refusal
/// must log.
fn corruptions(good: &[u8]) -> Vec<(String, Vec<u8>, &'static str)> {
    let mut seed = 0x9e3779b97f4a7c15u64;
    let mut rnd = move || {
        seed ^= seed << 13;
        seed ^= seed >> 7;
        seed ^= seed << 17;
        seed
    };
    let n = good.len();
    let mut cases: Vec<(String, Vec<u8>, &str)> = vec![
        ("empty".into(), vec![], "serialized"),
        ("truncated".into(), good[..n / 2].to_vec(), "serialized"),
        (
            "one byte short".into(),
            good[..n - 1].to_vec(),
            "serialized",
        ),
        ("oversized".into(), [good, &[0; 16]].concat(), "serialized"),
    ];
    let mut wrong_version = good.to_vec();
    wrong_version[8] ^= 0x7f; // the u32 after the 8-byte magic
    cases.push(("wrong version".into(), wrong_version, "version"));
    let mut flipped = good.to_vec();
    flipped[n / 2] ^= 1;
    cases.push(("one bit flipped".into(), flipped, "checksum"));
    for k in 0..200 {
        let len = (rnd() % 300) as usize;
        let junk = (0..len).map(|_| rnd() as u8).collect();
        cases.push((format!("random {k}"), junk, "serialized"));
    }
    cases
}

#[test]
fn corrupt_serialized_states_are_refused() {
    for s in Subject::all() {
        let mut f = s.instance(false);
        f.initialize(None);
        assert_eq!(f.do_step(0.0, 0.3), OK);
        let good = serialize(&s.api, f.c);
        for (what, bytes, words) in &corruptions(&good) {
            take_log();
            let st = restore(&f, bytes);
            let log = take_log();
            assert_eq!(st, ERROR, "{}: {what}", s.name);
            assert!(
                log.iter()
                    .any(|(_, m)| m.contains(words) || m.contains("FMU state")),
                "{}: {what}: {log:?} lacks {words}",
                s.name
            );
            recovers(&s, &mut f, false);
        }
        // the good bytes still restore
        assert_eq!(restore(&f, &good), OK);
        assert_eq!(last_time(&s.api, f.c), 0.3);
    }
}

#[test]
fn a_state_from_another_instance_brings_its_parameters() {
    // Decided: a serialized state is the whole model (parameters, time, dynamics), so another
    // instance of the same FMU (GUID checked) that restores it continues that run.
    for s in Subject::all() {
        let (p, value) = s.parameter;
        let mut a = s.instance(false);
        a.set_integer(s.vr("canopy"), 8);
        a.set_real(p, value);
        a.initialize(None);
        assert_eq!(a.do_step(0.0, 0.4), OK);
        let bytes = serialize(&s.api, a.c);
        let mut b = s.instance(false);
        b.initialize(None); // the start values
        assert_eq!(restore(&b, &bytes), OK);
        assert_eq!(a.do_step(0.4, 0.6), OK);
        assert_eq!(b.do_step(0.4, 0.6), OK);
        for &r in s.outputs.iter().chain(&[p]) {
            let (x, y) = (a.get_real(r), b.get_real(r));
            assert_eq!(x.to_bits(), y.to_bits(), "{}: vr {r}", s.name);
        }
        assert_eq!(b.get_integer(s.vr("canopy")), 8);
        // an FMU state handle of another instance is refused
        let mut h: *mut c_void = ptr::null_mut();
        // SAFETY: live instances; `h` belongs to `a`.
        unsafe {
            assert_eq!((s.api.get_fmu_state)(a.c, &mut h), OK);
            let st = (s.api.set_fmu_state)(b.c, h);
            refused(
                st,
                "does not belong",
                &format!("{}: foreign handle", s.name),
            );
            (s.api.free_fmu_state)(a.c, &mut h);
        }
    }
}

/// The standard's state tables (FMI 2.0.5, sections 3.2.3 and 4.2.4), written out here
/// independently of the FMU's own mask table: for each function, the states it may be called in.
fn allowed(name: &str, me: bool, state: &str) -> bool {
    let any = [
        "Instantiated",
        "InitializationMode",
        "EventMode",
        "ContinuousTimeMode",
        "StepComplete",
        "Terminated",
        "Error",
    ];
    let list: &[&str] = match (name, me) {
        ("fmi2SetupExperiment" | "fmi2EnterInitializationMode", _) => &["Instantiated"],
        ("fmi2ExitInitializationMode", _) => &["InitializationMode"],
        ("fmi2Terminate", false) => &["StepComplete"],
        ("fmi2Terminate", true) => &["EventMode", "ContinuousTimeMode"],
        (
            "fmi2GetReal"
            | "fmi2GetInteger"
            | "fmi2GetBoolean"
            | "fmi2GetString"
            | "fmi2GetDirectionalDerivative",
            false,
        ) => &["InitializationMode", "StepComplete", "Terminated", "Error"],
        (
            "fmi2GetReal"
            | "fmi2GetInteger"
            | "fmi2GetBoolean"
            | "fmi2GetString"
            | "fmi2GetDirectionalDerivative",
            true,
        ) => &[
            "InitializationMode",
            "EventMode",
            "ContinuousTimeMode",
            "Terminated",
            "Error",
        ],
        ("fmi2SetReal", false) => &["Instantiated", "InitializationMode", "StepComplete"],
        ("fmi2SetReal", true) => &[
            "Instantiated",
            "InitializationMode",
            "EventMode",
            "ContinuousTimeMode",
        ],
        ("fmi2SetInteger" | "fmi2SetBoolean" | "fmi2SetString", false) => {
            &["Instantiated", "InitializationMode", "StepComplete"]
        }
        ("fmi2SetInteger" | "fmi2SetBoolean" | "fmi2SetString", true) => {
            &["Instantiated", "InitializationMode", "EventMode"]
        }
        ("fmi2GetFMUstate", _) => &any,
        // Co-Simulation only
        ("fmi2SetRealInputDerivatives", false) => {
            &["Instantiated", "InitializationMode", "StepComplete"]
        }
        ("fmi2GetRealOutputDerivatives", false) => &["StepComplete", "Terminated", "Error"],
        ("fmi2DoStep", false) => &["StepComplete"],
        ("fmi2CancelStep", false) => &[], // stepInProgress, never reached: doStep is synchronous
        (
            "fmi2GetStatus"
            | "fmi2GetRealStatus"
            | "fmi2GetIntegerStatus"
            | "fmi2GetBooleanStatus"
            | "fmi2GetStringStatus",
            false,
        ) => &["StepComplete", "Terminated"],
        // Model Exchange only
        ("fmi2EnterEventMode", true) => &["EventMode", "ContinuousTimeMode"],
        ("fmi2NewDiscreteStates" | "fmi2EnterContinuousTimeMode", true) => &["EventMode"],
        ("fmi2CompletedIntegratorStep" | "fmi2SetContinuousStates", true) => {
            &["ContinuousTimeMode"]
        }
        ("fmi2SetTime", true) => &["EventMode", "ContinuousTimeMode"],
        ("fmi2GetDerivatives", true) => &["EventMode", "ContinuousTimeMode", "Terminated", "Error"],
        ("fmi2GetEventIndicators" | "fmi2GetContinuousStates", true) => &[
            "InitializationMode",
            "EventMode",
            "ContinuousTimeMode",
            "Terminated",
            "Error",
        ],
        ("fmi2GetNominalsOfContinuousStates", true) => &[
            "Instantiated",
            "EventMode",
            "ContinuousTimeMode",
            "Terminated",
            "Error",
        ],
        _ => &[], // a function of the other interface
    };
    list.contains(&state)
}

/// A fresh instance of `s` driven into `state`.
fn reach<'a>(s: &'a Subject, me: bool, state: &str) -> Fmu<'a> {
    let mut f = s.instance(me);
    match state {
        "Instantiated" => {}
        "InitializationMode" => {
            let setup = Call::SetupExperiment {
                tol: None,
                start: 0.0,
                stop: None,
            };
            assert_eq!(setup.run(s, f.c), OK);
            assert_eq!(Call::EnterInitializationMode.run(s, f.c), OK);
        }
        "StepComplete" | "EventMode" => {
            f.initialize(None);
        }
        "ContinuousTimeMode" => {
            f.initialize(None);
            f.enter_continuous_time();
        }
        "Terminated" => {
            f.initialize(None);
            assert_eq!(Call::Terminate.run(s, f.c), OK);
        }
        "Error" => {
            f.initialize(None);
            assert_eq!(Call::GetReal(9999).run(s, f.c), ERROR);
        }
        _ => unreachable!(),
    }
    take_log();
    f
}

/// The states of Co-Simulation (`me` false) or Model Exchange that an instance can reach.
fn states(me: bool) -> &'static [&'static str] {
    if me {
        &[
            "Instantiated",
            "InitializationMode",
            "EventMode",
            "ContinuousTimeMode",
            "Terminated",
            "Error",
        ]
    } else {
        &[
            "Instantiated",
            "InitializationMode",
            "StepComplete",
            "Terminated",
            "Error",
        ]
    }
}

#[test]
fn every_illegal_call_sequence_is_refused_and_reset_recovers() {
    for s in Subject::all() {
        let mut illegal = 0;
        for me in [false, true] {
            for state in states(me) {
                for (name, call) in Call::every(&s) {
                    let mut f = reach(&s, me, state);
                    let st = call.run(&s, f.c);
                    let log = take_log();
                    let sequence_error =
                        log.iter().any(|(_, m)| m.contains("illegal call sequence"));
                    let what = format!("{}: {name} in {state} (ME {me})", s.name);
                    if allowed(name, me, state) {
                        assert!(!sequence_error, "{what} is legal: {log:?}");
                    } else {
                        illegal += 1;
                        assert_eq!(st, ERROR, "{what}");
                        assert!(sequence_error, "{what}: {log:?}");
                        recovers(&s, &mut f, me);
                    }
                }
            }
        }
        assert!(illegal > 200, "{}: {illegal} illegal pairs tried", s.name);
        eprintln!(
            "{}: {illegal} illegal (state, function) pairs refused",
            s.name
        );
    }
}

#[test]
fn model_exchange_time_never_goes_before_the_last_accepted_point() {
    for s in Subject::all() {
        let mut f = s.instance(true);
        initialize(&s, &f, None);
        f.enter_continuous_time();
        take_log();
        let what = |c: &str| format!("{}: {c}", s.name);
        refused(
            Call::SetTime(-1.0).run(&s, f.c),
            "before 0",
            &what("start 0, then -1"),
        );
        recovers(&s, &mut f, true);
        // an integrator that rejects a step goes back within it, which is allowed ...
        for t in [2.0, 1.0, 1.5] {
            assert_eq!(
                Call::SetTime(t).run(&s, f.c),
                OK,
                "{}",
                what(&t.to_string())
            );
        }
        // ... but not before the point it accepted
        assert_eq!(Call::CompletedIntegratorStep.run(&s, f.c), OK);
        refused(
            Call::SetTime(1.0).run(&s, f.c),
            "before 1.5",
            &what("1.5 accepted, then 1"),
        );
        recovers(&s, &mut f, true);
        // a restored state sets the point its time was
        assert_eq!(Call::SetTime(2.0).run(&s, f.c), OK);
        let bytes = serialize(&s.api, f.c);
        assert_eq!(restore(&f, &bytes), OK, "{}", what("restore"));
        refused(
            Call::SetTime(1.9).run(&s, f.c),
            "before 2",
            &what("restored at 2, then 1.9"),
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
        let mut f = s.instance(true);
        initialize(&s, &f, None);
        f.enter_continuous_time();
        take_log();
        let x = [1e200, 0.0];
        // SAFETY: a live instance; two states.
        let st = unsafe { (s.api.set_continuous_states)(f.c, x.as_ptr(), 2) };
        refused(st, "V = 1e200 m/s is beyond the model's range", s.name);
        recovers(&s, &mut f, true);
    }
    assert_eq!(n, 1, "Parachute has the states");
}

#[test]
fn a_step_that_cannot_advance_the_time_is_refused() {
    for s in Subject::all() {
        let f = s.instance(false);
        initialize(&s, &f, None);
        // SAFETY: a live instance; no pointers.
        assert_eq!(unsafe { (s.api.do_step)(f.c, 0.0, 1.0, 1) }, OK);
        take_log();
        // SAFETY: as above.
        let st = unsafe { (s.api.do_step)(f.c, 1.0, 1e-300, 1) };
        refused(st, "does not advance the time", s.name);
    }
}
