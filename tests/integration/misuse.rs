//! Every misuse of the C ABI gets a clean fmi2Error (or NULL from fmi2Instantiate) with a
//! logged message, and the instance stays freeable and comes back with fmi2Reset. The cases
//! and answers are tabulated in docs/reliability.md.

#![allow(non_snake_case)]

use crate::common::calls::Call;
use crate::common::host::{take_log, Api, Callbacks, Fmu, CALLBACKS};
use parachute::model::fmi2 as e;
use parachute::model_description::{vr, GUID};
use std::ffi::{c_int, c_void, CString};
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
fn recovers(f: &mut Fmu, me: bool) {
    assert_eq!(Call::Reset.run(f.c), OK);
    f.initialize(None);
    if me {
        f.enter_continuous_time();
        assert!(f.derivatives()[0].is_finite());
    } else {
        assert_eq!(f.do_step(0.0, 0.5), OK);
        assert!(f.get_real(vr::x) > 0.0);
    }
    take_log();
}

#[test]
fn bad_parameter_values_are_errors() {
    let api = Api::in_process();
    let physical = [
        ("m", vr::m),
        ("V0", vr::V0),
        ("V_s", vr::V_s),
        ("rho", vr::rho),
        ("g", vr::g),
        ("SF", vr::SF),
        ("D0_user", vr::D0_user),
        ("CD0_user", vr::CD0_user),
        ("n_user", vr::n_user),
        ("beta_user", vr::beta_user),
        ("CDA_i", vr::CDA_i),
    ];
    for (name, r) in physical {
        // CDA_i = 0 is the paper's case, valid; SF must exceed 1.
        let mut bad = vec![f64::NAN, f64::INFINITY, f64::NEG_INFINITY, -1.0, -1e-300];
        if name != "CDA_i" {
            bad.push(0.0);
        }
        if name == "SF" {
            bad.extend([1.0, 0.5]);
        }
        for v in bad {
            let mut f = Fmu::new(&api);
            take_log();
            refused(Call::SetReal(r, v).run(f.c), name, &format!("{name} = {v}"));
            recovers(&mut f, false);
        }
    }
    // an initial drag area larger than the full one is refused when the descent is built
    let mut f = Fmu::new(&api);
    f.set_real(vr::CDA_i, 1e6);
    let st = Call::SetupExperiment {
        tol: None,
        start: 0.0,
        stop: None,
    }
    .run(f.c);
    assert_eq!(st, OK);
    assert_eq!(Call::EnterInitializationMode.run(f.c), OK);
    refused(
        Call::ExitInitializationMode.run(f.c),
        "CDA_i",
        "CDA_i > CDA0",
    );
    recovers(&mut f, false);
}

#[test]
fn unknown_canopies_and_fixed_parameters_after_initialization() {
    let api = Api::in_process();
    // canopy_no = 0 is valid (it means "use canopy")
    let bad: [(u32, &str, &[i32]); 2] = [
        (vr::canopy, "canopy", &[0, 17, -1, i32::MAX, i32::MIN]),
        (vr::canopy_no, "canopy_no", &[17, -1, i32::MAX, i32::MIN]),
    ];
    for (r, name, values) in bad {
        for &v in values {
            let mut f = Fmu::new(&api);
            refused(
                Call::SetInteger(r, v).run(f.c),
                &format!("{name} = {v}"),
                &format!("{name} {v}"),
            );
            recovers(&mut f, false);
        }
    }
    let mut f = Fmu::new(&api);
    f.initialize(None);
    refused(
        Call::SetReal(vr::m, 50.0).run(f.c),
        "cannot be set",
        "m after initialization",
    );
    recovers(&mut f, false);
    refused(
        Call::SetInteger(vr::canopy, 4).run(f.c),
        "cannot be set",
        "canopy after init",
    );
    recovers(&mut f, false);
    refused(
        Call::SetInteger(vr::canopy_no, 4).run(f.c),
        "cannot be set",
        "canopy_no after init",
    );
    // a calculated parameter or an output is never settable
    let mut f = Fmu::new(&api);
    refused(Call::SetReal(vr::t_f, 1.0).run(f.c), "cannot be set", "t_f");
    assert_eq!(Call::Reset.run(f.c), OK);
    refused(Call::SetReal(vr::V, 1.0).run(f.c), "cannot be set", "V");
    recovers(&mut f, false);
}

#[test]
fn bad_value_references_and_arrays() {
    let api = Api::in_process();
    let mut f = Fmu::new(&api);
    f.initialize(None);
    refused(
        Call::GetReal(9999).run(f.c),
        "unknown value reference",
        "GetReal 9999",
    );
    recovers(&mut f, false);
    refused(
        Call::GetInteger(vr::V).run(f.c),
        "not Integer",
        "GetInteger of a Real",
    );
    recovers(&mut f, false);
    refused(
        Call::GetBoolean(vr::canopy).run(f.c),
        "Boolean",
        "GetBoolean of an Integer",
    );
    recovers(&mut f, false);
    refused(
        Call::GetReal(vr::steady).run(f.c),
        "not Real",
        "GetReal of a Boolean",
    );
    recovers(&mut f, false);
    // nvr = 0 is a valid empty request, with or without arrays
    // SAFETY: zero-length requests with NULL arrays, which the standard allows.
    unsafe {
        assert_eq!(e::fmi2GetReal(f.c, ptr::null(), 0, ptr::null_mut()), OK);
        assert_eq!(e::fmi2SetReal(f.c, ptr::null(), 0, ptr::null()), OK);
        assert_eq!(e::fmi2GetInteger(f.c, ptr::null(), 0, ptr::null_mut()), OK);
        assert_eq!(e::fmi2GetBoolean(f.c, ptr::null(), 0, ptr::null_mut()), OK);
    }
    // NULL arrays with nvr > 0
    let r = vr::V;
    let mut v = 0.0;
    // SAFETY: the FMU must check the NULL pointers before reading them.
    unsafe {
        refused(
            e::fmi2GetReal(f.c, ptr::null(), 1, &mut v),
            "NULL",
            "GetReal vr NULL",
        );
        recovers(&mut f, false);
        refused(
            e::fmi2GetReal(f.c, &r, 1, ptr::null_mut()),
            "NULL",
            "GetReal value NULL",
        );
        recovers(&mut f, false);
        refused(
            e::fmi2SetReal(f.c, &r, 2, ptr::null()),
            "NULL",
            "SetReal value NULL",
        );
        recovers(&mut f, false);
        refused(
            e::fmi2GetBoolean(f.c, ptr::null(), 3, ptr::null_mut()),
            "NULL",
            "GetBoolean NULL",
        );
        recovers(&mut f, false);
        let mut d = [0.0; 2];
        refused(
            e::fmi2GetDirectionalDerivative(f.c, ptr::null(), 1, &r, 1, &1.0, d.as_mut_ptr()),
            "NULL",
            "dd NULL",
        );
    }
    take_log();
}

#[test]
fn null_instances_bad_guids_callbacks_and_types() {
    // A NULL instance: fmi2Error from every function, nothing to log to (no instance).
    for (name, call) in Call::every() {
        assert_eq!(call.run(ptr::null_mut()), ERROR, "{name}(NULL)");
    }
    // SAFETY: NULL is accepted by fmi2FreeInstance.
    unsafe { e::fmi2FreeInstance(ptr::null_mut()) };
    let name = CString::new("t").unwrap();
    let guid = CString::new(GUID).unwrap();
    let bad_guid = CString::new("{00000000-0000-0000-0000-000000000000}").unwrap();
    let inst = |t: c_int, g: &CString, cb: *const Callbacks| {
        // SAFETY: NUL-terminated strings; `cb` is NULL or a live callback table.
        unsafe { e::fmi2Instantiate(name.as_ptr(), t, g.as_ptr(), c"".as_ptr(), cb.cast(), 0, 0) }
    };
    assert!(inst(1, &bad_guid, &*CALLBACKS).is_null());
    refused(ERROR, "GUID", "wrong GUID");
    assert!(inst(1, &guid, ptr::null()).is_null(), "NULL callbacks");
    let no_logger = crate::common::host::without_logger();
    assert!(inst(1, &guid, &no_logger).is_null(), "NULL logger");
    assert!(inst(7, &guid, &*CALLBACKS).is_null());
    refused(ERROR, "fmuType", "fmuType 7");
    // SAFETY: a NULL instance name is checked.
    let c = unsafe {
        e::fmi2Instantiate(
            ptr::null(),
            1,
            guid.as_ptr(),
            ptr::null(),
            &*CALLBACKS as *const Callbacks,
            0,
            0,
        )
    };
    assert!(c.is_null());
    refused(ERROR, "instanceName", "NULL instance name");
}

#[test]
fn bad_steps() {
    let api = Api::in_process();
    let mut f = Fmu::new(&api);
    // initialized with a stop time of 1 s
    let init = |f: &Fmu| {
        let setup = Call::SetupExperiment {
            tol: None,
            start: 0.0,
            stop: Some(1.0),
        };
        for c in [
            setup,
            Call::EnterInitializationMode,
            Call::ExitInitializationMode,
        ] {
            assert_eq!(c.run(f.c), OK);
        }
    };
    init(&f);
    for (t, h, words) in [
        (0.0, 0.0, "h > 0"),
        (0.0, -0.1, "h > 0"),
        (0.0, f64::NAN, "finite"),
        (0.0, f64::INFINITY, "finite"),
        (0.5, 0.1, "not the FMU's current time"),
        (0.0, 1.5, "stopTime"),
    ] {
        // SAFETY: a live instance; no pointers.
        refused(
            unsafe { e::fmi2DoStep(f.c, t, h, 1) },
            words,
            &format!("DoStep({t}, {h})"),
        );
        assert_eq!(Call::Reset.run(f.c), OK);
        init(&f);
    }
    // the last step may end exactly at the stop time
    assert_eq!(f.do_step(0.0, 1.0), OK);
    take_log();
}

/// Serializes the FMU state of `f`.
fn serialize(f: &Fmu) -> Vec<u8> {
    let mut s: *mut c_void = ptr::null_mut();
    let mut size = 0;
    // SAFETY: a live instance, live outputs; the buffer has `size` bytes.
    unsafe {
        assert_eq!(e::fmi2GetFMUstate(f.c, &mut s), OK);
        assert_eq!(e::fmi2SerializedFMUstateSize(f.c, s, &mut size), OK);
        let mut buf = vec![0u8; size];
        assert_eq!(
            e::fmi2SerializeFMUstate(f.c, s, buf.as_mut_ptr().cast(), size),
            OK
        );
        assert_eq!(e::fmi2FreeFMUstate(f.c, &mut s), OK);
        buf
    }
}

/// Deserializes `bytes` into a new FMU state of `f` and sets it; returns the first non-OK
/// status.
fn restore(f: &Fmu, bytes: &[u8]) -> c_int {
    let mut s: *mut c_void = ptr::null_mut();
    // SAFETY: a live instance; `bytes` has the stated length.
    unsafe {
        let st = e::fmi2DeSerializeFMUstate(f.c, bytes.as_ptr().cast(), bytes.len(), &mut s);
        if st != OK {
            return st;
        }
        let st = e::fmi2SetFMUstate(f.c, s);
        e::fmi2FreeFMUstate(f.c, &mut s);
        st
    }
}

#[test]
fn corrupt_serialized_states_are_refused() {
    let api = Api::in_process();
    let mut f = Fmu::new(&api);
    f.initialize(None);
    assert_eq!(f.do_step(0.0, 0.3), OK);
    let good = serialize(&f);
    let mut seed = 0x9e3779b97f4a7c15u64;
    let mut rnd = move || {
        seed ^= seed << 13;
        seed ^= seed >> 7;
        seed ^= seed << 17;
        seed
    };
    let mut cases: Vec<(String, Vec<u8>, &str)> = vec![
        ("empty".into(), vec![], "serialized"),
        (
            "truncated".into(),
            good[..good.len() / 2].to_vec(),
            "serialized",
        ),
        (
            "one byte short".into(),
            good[..good.len() - 1].to_vec(),
            "serialized",
        ),
        (
            "oversized".into(),
            [good.clone(), vec![0; 16]].concat(),
            "serialized",
        ),
    ];
    let mut wrong_version = good.clone();
    wrong_version[8] ^= 0x7f; // the u32 after the 8-byte magic
    cases.push(("wrong version".into(), wrong_version, "version"));
    let mut flipped = good.clone();
    flipped[good.len() / 2] ^= 1;
    cases.push(("one bit flipped".into(), flipped, "checksum"));
    for k in 0..200 {
        let n = (rnd() % 300) as usize;
        cases.push((
            format!("random {k}"),
            (0..n).map(|_| rnd() as u8).collect(),
            "serialized",
        ));
    }
    for (what, bytes, words) in &cases {
        take_log();
        let st = restore(&f, bytes);
        let log = take_log();
        assert_eq!(st, ERROR, "{what}");
        assert!(
            log.iter()
                .any(|(_, m)| m.contains(words) || m.contains("FMU state")),
            "{what}: {log:?} lacks {words}"
        );
        recovers(&mut f, false);
    }
    // the good bytes still restore
    assert_eq!(restore(&f, &good), OK);
    assert_eq!(last_time_of(&f), 0.3);
}

fn last_time_of(f: &Fmu) -> f64 {
    crate::common::calls::last_time(f.c)
}

#[test]
fn a_state_from_another_instance_brings_its_parameters() {
    // Decided: a serialized state is the whole model (parameters, time, descent), so another
    // instance of the same FMU (GUID checked) that restores it continues that descent.
    let api = Api::in_process();
    let mut a = Fmu::new(&api);
    a.set_integer(vr::canopy, 8);
    a.set_real(vr::m, 250.0);
    a.initialize(None);
    assert_eq!(a.do_step(0.0, 0.4), OK);
    let bytes = serialize(&a);
    let mut b = Fmu::new(&api);
    b.initialize(None); // canopy 3, 100 kg
    assert_eq!(restore(&b, &bytes), OK);
    assert_eq!(a.do_step(0.4, 0.6), OK);
    assert_eq!(b.do_step(0.4, 0.6), OK);
    for r in [vr::V, vr::x, vr::F_max, vr::t_f, vr::m] {
        assert_eq!(a.get_real(r).to_bits(), b.get_real(r).to_bits(), "vr {r}");
    }
    let mut cv = 0;
    // SAFETY: live instance and output.
    unsafe { e::fmi2GetInteger(b.c, &vr::canopy, 1, &mut cv) };
    assert_eq!(cv, 8);
    // an FMU state handle of another instance is refused
    let mut s: *mut c_void = ptr::null_mut();
    // SAFETY: live instances; `s` belongs to `a`.
    unsafe {
        assert_eq!(e::fmi2GetFMUstate(a.c, &mut s), OK);
        refused(
            e::fmi2SetFMUstate(b.c, s),
            "does not belong",
            "foreign handle",
        );
        e::fmi2FreeFMUstate(a.c, &mut s);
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

/// A fresh instance driven into `state`.
fn reach<'a>(api: &'a Api, me: bool, state: &str) -> Fmu<'a> {
    let mut f = if me { Fmu::new_me(api) } else { Fmu::new(api) };
    let setup = Call::SetupExperiment {
        tol: None,
        start: 0.0,
        stop: None,
    };
    match state {
        "Instantiated" => {}
        "InitializationMode" => {
            assert_eq!(setup.run(f.c), OK);
            assert_eq!(Call::EnterInitializationMode.run(f.c), OK);
        }
        "StepComplete" | "EventMode" => f.initialize(None),
        "ContinuousTimeMode" => {
            f.initialize(None);
            f.enter_continuous_time();
        }
        "Terminated" => {
            f.initialize(None);
            assert_eq!(Call::Terminate.run(f.c), OK);
        }
        "Error" => {
            f.initialize(None);
            assert_eq!(Call::GetReal(9999).run(f.c), ERROR);
        }
        _ => unreachable!(),
    }
    take_log();
    f
}

#[test]
fn every_illegal_call_sequence_is_refused_and_reset_recovers() {
    let api = Api::in_process();
    let mut illegal = 0;
    for me in [false, true] {
        let states: &[&str] = if me {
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
        };
        for state in states {
            for (name, call) in Call::every() {
                let mut f = reach(&api, me, state);
                let st = call.run(f.c);
                let log = take_log();
                let sequence_error = log.iter().any(|(_, m)| m.contains("illegal call sequence"));
                if allowed(name, me, state) {
                    assert!(
                        !sequence_error,
                        "{name} is legal in {state} (ME {me}): {log:?}"
                    );
                } else {
                    illegal += 1;
                    assert_eq!(st, ERROR, "{name} in {state} (ME {me})");
                    assert!(sequence_error, "{name} in {state} (ME {me}): {log:?}");
                    recovers(&mut f, me);
                }
            }
        }
    }
    assert!(illegal > 200, "{illegal} illegal pairs tried");
    eprintln!("{illegal} illegal (state, function) pairs refused");
}
