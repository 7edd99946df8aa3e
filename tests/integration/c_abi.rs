//! The C ABI as a trust boundary, in-process and small enough to run under Miri and
//! AddressSanitizer as well (`cargo xtask test` runs this module under both; see
//! docs/reliability.md):
//! - a logger that calls back into the instance it is logging for (GetReal, Reset,
//!   FreeInstance from inside a call) gets fmi2Error, or for FreeInstance a deferred free,
//!   and never a second `&mut` to the instance (every model, [`Subject::all`]);
//! - a freed FMU-state handle is refused, even if a new state was made since (every model);
//! - serialized FMU states are untrusted input: a crafted one is refused with fmi2Error, a
//!   real one continues bit for bit.

use crate::common::calls::serialize;
use crate::common::host::{api, logger_fn, message, take_log, Api, Callbacks, CALLBACKS};
use crate::common::subject::Subject;
use parachute::fmi::bytes;
use parachute::parachute::fmi2 as e;
use parachute::parachute_description::{vr, GUID};
use std::ffi::{c_char, c_int, c_void, CString};
use std::ptr;

const OK: c_int = 0;
const ERROR: c_int = 3;

/// What a reentrant logger does when it is called.
#[derive(Clone, Copy, PartialEq)]
enum Reenter {
    GetReal,
    Reset,
    Free,
}

/// The logger's environment: the model, the instance, what to do, what happened.
struct Ctx<'a> {
    s: &'a Subject,
    c: *mut c_void,
    action: Reenter,
    /// Statuses of the calls the logger made into the FMU.
    statuses: Vec<c_int>,
    messages: Vec<String>,
    freed: bool,
}

fn reenter(env: *mut c_void, _status: c_int, fmt: *const c_char, msg: *const c_char) {
    let ctx = env as *mut Ctx;
    // SAFETY: `env` is the Ctx the test put into the callback table, which the test does
    // not touch while the FMU runs. Every borrow here is short and none is held across the
    // call into the FMU, which may call this logger again. `fmt` and `msg` are the FMU's
    // logger arguments (NULL or NUL-terminated strings valid for the call).
    let (s, c, action, freed) = unsafe {
        (*ctx).messages.extend(message(fmt, msg));
        ((*ctx).s, (*ctx).c, (*ctx).action, (*ctx).freed)
    };
    let e = &s.api;
    if c.is_null() || freed {
        return;
    }
    // SAFETY: the instance is live (not yet freed by this logger); one value each.
    let status = unsafe {
        match action {
            Reenter::GetReal => {
                let mut v = 0.0;
                (e.get_real)(c, &s.progress, 1, &mut v)
            }
            Reenter::Reset => (e.reset)(c),
            Reenter::Free => {
                (e.free_instance)(c);
                (*ctx).freed = true;
                return;
            }
        }
    };
    // SAFETY: as above.
    unsafe { (*ctx).statuses.push(status) };
}

logger_fn! {
    const REENTER = reenter;
}

/// A CS instance whose logger calls back as `ctx.action` says; logEvents on (only, so the
/// logger runs for errors and events, not for every call). `ctx` is reached only through
/// this pointer until the test takes it back with [`done`].
fn instance(ctx: *mut Ctx) -> *mut c_void {
    // SAFETY: `ctx` is the live box of [`ctx`]; the FMU is not running.
    let e = unsafe { &(*ctx).s.api };
    let callbacks = Callbacks {
        logger: Some(REENTER),
        allocate_memory: None,
        free_memory: None,
        step_finished: None,
        component_environment: ctx as *mut c_void,
    };
    let guid = CString::new(e.guid).unwrap();
    // SAFETY: the strings and the table outlive the call (the FMU copies the table).
    let c = unsafe {
        (e.instantiate)(
            c"reentrant".as_ptr(),
            1,
            guid.as_ptr(),
            c"".as_ptr(),
            &callbacks,
            0,
            0,
        )
    };
    assert!(!c.is_null());
    let events = c"logEvents".as_ptr();
    // SAFETY: `c` is live; one category name.
    assert_eq!(unsafe { (e.set_debug_logging)(c, 1, 1, &events) }, OK);
    // SAFETY: `ctx` is the live box of [`ctx`]; the FMU is not running.
    unsafe { (*ctx).c = c };
    c
}

/// A logger environment on the heap, as a raw pointer (the FMU's logger reaches it too).
fn ctx(s: &Subject, action: Reenter) -> *mut Ctx<'_> {
    Box::into_raw(Box::new(Ctx {
        s,
        c: ptr::null_mut(),
        action,
        statuses: Vec::new(),
        messages: Vec::new(),
        freed: false,
    }))
}

/// The environment back, once no call into the FMU is running.
fn done<'a>(ctx: *mut Ctx<'a>) -> Box<Ctx<'a>> {
    // SAFETY: from Box::into_raw in [`ctx`]; the FMU no longer calls the logger.
    unsafe { Box::from_raw(ctx) }
}

/// Initializes a CS instance at the start values (line stretch at 0).
///
/// # Safety
/// `c` is a live CS instance of the model whose functions `e` are, in state Instantiated.
unsafe fn initialize(e: &Api, c: *mut c_void) {
    // SAFETY: forwarded contract.
    unsafe {
        assert_eq!((e.setup_experiment)(c, 0, 0.0, 0.0, 0, 0.0), OK);
        assert_eq!((e.enter_initialization_mode)(c), OK);
        assert_eq!((e.exit_initialization_mode)(c), OK);
    }
}

#[test]
fn a_logger_that_reads_the_instance_while_an_error_is_logged_is_refused() {
    for s in Subject::all() {
        let (e, m) = (&s.api, s.vr("m"));
        let env = ctx(&s, Reenter::GetReal);
        let c = instance(env);
        // SAFETY: `c` is live; one value reference and one value.
        let status = unsafe { (e.set_real)(c, &m, 1, &-1.0) };
        assert_eq!(status, ERROR);
        // SAFETY: the FMU is not running; read through the pointer the logger also uses
        let ctx = unsafe { &*env };
        // the logger's GetReal was refused while the SetReal ran, with a message of its own
        assert!(!ctx.statuses.is_empty() && ctx.statuses.iter().all(|s| *s == ERROR));
        assert!(
            ctx.messages.iter().any(|m| m.contains("refused")),
            "{}: {:?}",
            s.name,
            ctx.messages
        );
        // afterwards the instance answers again (Error allows getters), and Reset recovers
        let mut v = 0.0;
        // SAFETY: `c` is live.
        unsafe {
            assert_eq!((e.get_real)(c, &m, 1, &mut v), OK);
            let start = s
                .description
                .variables
                .iter()
                .find(|v| v.vr == m)
                .unwrap()
                .start;
            assert_eq!(
                v,
                start.parse::<f64>().unwrap(),
                "{}: m keeps its start value",
                s.name
            );
            assert_eq!((e.reset)(c), OK);
            (e.free_instance)(c);
        }
        done(env);
    }
}

/// A peak's instant and an instant at or after it that a 2 s step from the start values
/// passes: t_O and t_f (the canopy's fill end); in the descent, the drogue's t_O (within its
/// fill time of 0.44 s) and its line stretch 1 s after release.
fn peak_and_end(s: &Subject) -> [u32; 2] {
    match s.name {
        "ParachuteDescent" => [s.vr("drogue_t_O"), s.vr("drogue_t_ls")],
        _ => [s.vr("t_O"), s.vr("t_f")],
    }
}

#[test]
fn a_logger_that_resets_during_a_step_is_refused_and_the_step_completes() {
    for s in Subject::all() {
        let e = &s.api;
        let env = ctx(&s, Reenter::Reset);
        let c = instance(env);
        let mut x = [0.0; 2];
        let vrs = peak_and_end(&s);
        // SAFETY: `c` is live; two value references and two values.
        unsafe {
            initialize(e, c);
            // the step passes the peak and t_f, which are logged as events
            assert_eq!((e.do_step)(c, 0.0, 2.0, 1), OK);
            assert_eq!((e.get_real)(c, vrs.as_ptr(), 2, x.as_mut_ptr()), OK);
            (e.free_instance)(c);
        }
        let ctx = done(env);
        assert!(ctx.statuses.len() >= 2 && ctx.statuses.iter().all(|s| *s == ERROR));
        // the step ran to its end: the peak (at t_f with ParachuteForce's held inputs) is known
        assert!(0.0 < x[0] && x[0] <= x[1], "{}: {x:?}", s.name);
    }
}

#[test]
fn a_logger_that_frees_the_instance_during_a_step_frees_it_afterwards() {
    for s in Subject::all() {
        let env = ctx(&s, Reenter::Free);
        let c = instance(env);
        // SAFETY: `c` is live until the logger frees it; it is not used after the step.
        let status = unsafe {
            initialize(&s.api, c);
            (s.api.do_step)(c, 0.0, 2.0, 1)
        };
        assert_eq!(status, OK);
        assert!(done(env).freed, "{}", s.name);
        // Miri and ASan check that nothing touched the instance after the deferred free and
        // that it was freed (no leak)
    }
}

#[test]
fn a_freed_fmu_state_handle_stays_invalid() {
    for s in Subject::all() {
        let e = &s.api;
        let mut f = s.instance(false);
        f.initialize(None);
        assert_eq!(f.do_step(0.0, 0.5), OK);
        let c = f.c;
        let mut s1: *mut c_void = ptr::null_mut();
        let mut s2: *mut c_void = ptr::null_mut();
        // SAFETY: `c` is live; the handles are locals.
        unsafe {
            assert_eq!((e.get_fmu_state)(c, &mut s1), OK);
            let stale = s1;
            assert_eq!((e.free_fmu_state)(c, &mut s1), OK);
            assert!(s1.is_null());
            assert_eq!((e.get_fmu_state)(c, &mut s2), OK);
            assert_ne!(s2, stale, "{}: a new state reuses a freed handle", s.name);
            take_log();
            assert_eq!((e.set_fmu_state)(c, stale), ERROR);
            assert!(take_log()
                .iter()
                .any(|(_, m)| m.contains("does not belong")));
            assert_eq!((e.reset)(c), OK);
            assert_eq!((e.free_fmu_state)(c, &mut s2), OK);
        }
    }
}

/// A CS instance with the test host's logger, initialized and stepped to `t`.
fn stepped(t: f64) -> *mut c_void {
    let (api, guid) = (api("Parachute"), CString::new(GUID).unwrap());
    // SAFETY: static callbacks, strings live for the call; then a live instance.
    unsafe {
        let c = e::fmi2Instantiate(
            c"s".as_ptr(),
            1,
            guid.as_ptr(),
            c"".as_ptr(),
            &CALLBACKS.0,
            0,
            0,
        );
        assert!(!c.is_null());
        initialize(&api, c);
        if t > 0.0 {
            assert_eq!(e::fmi2DoStep(c, 0.0, t, 1), OK);
        }
        c
    }
}

/// Deserializes `data` into `c` and sets it; the status of the deserialization.
fn restore(c: *mut c_void, data: &[u8]) -> c_int {
    let mut s: *mut c_void = ptr::null_mut();
    // SAFETY: `c` is live; `data` is a live buffer of its length.
    unsafe {
        let status = e::fmi2DeSerializeFMUstate(c, data.as_ptr().cast(), data.len(), &mut s);
        if status == OK {
            assert_eq!(e::fmi2SetFMUstate(c, s), OK);
            assert_eq!(e::fmi2FreeFMUstate(c, &mut s), OK);
        }
        status
    }
}

/// `data` with its payload changed by `f` and the frame (checksum) made anew, as a
/// crafted or buggy writer would.
fn crafted(data: &[u8], f: impl FnOnce(&mut Vec<u8>)) -> Vec<u8> {
    let mut payload = bytes::unframe(GUID, data).unwrap().to_vec();
    f(&mut payload);
    bytes::frame(GUID, &payload)
}

/// Each (what, bytes, words) case is refused with an error whose message has `words`; a
/// reset follows each.
fn all_refused(c: *mut c_void, cases: Vec<(&str, Vec<u8>, &str)>) {
    for (what, data, words) in cases {
        take_log();
        assert_eq!(restore(c, &data), ERROR, "{what}");
        let log = take_log();
        assert!(
            log.iter().any(|(s, m)| *s == ERROR && m.contains(words)),
            "{what}: {log:?}"
        );
        // SAFETY: `c` is live.
        unsafe { assert_eq!(e::fmi2Reset(c), OK) };
    }
}

/// Offsets in the payload (see ParachuteModel::save): interface, instance state, the
/// parameters (the generated `Params::save`: 3 i32, 23 f64 and 4 bool, in XML order), start
/// time, tolerance, then the phase.
const STATE: usize = 4;
const PHASE: usize = 4 + 4 + 12 + 184 + 4 + 8 + 8;

/// Where the payload keeps the mass m (in the parameter block, at its place in the XML).
fn mass_at() -> usize {
    use crate::state_fuzz::{header_and_params, Field};
    let (_, params, after) = header_and_params(&parachute::parachute_description::VARIABLES);
    assert_eq!(
        after + 16,
        PHASE,
        "the parameter block ends before start time and tolerance"
    );
    let at = params.iter().find_map(|(v, f)| match f {
        Field::F64(at) if v.vr == vr::m => Some(*at),
        _ => None,
    });
    at.expect("m is a Real parameter")
}

#[test]
fn a_real_state_continues_bit_for_bit() {
    let c = stepped(0.3);
    let data = serialize(&api("Parachute"), c);
    let d = stepped(0.0);
    // a state at the start time itself restores too
    let at_start = serialize(&api("Parachute"), d);
    assert_eq!(restore(d, &at_start), OK);
    assert_eq!(restore(d, &data), OK);
    let mut a = [0.0; 3];
    let mut b = [0.0; 3];
    let vrs = [vr::V, vr::x, vr::F_max];
    // SAFETY: live instances; three values each.
    unsafe {
        assert_eq!(e::fmi2DoStep(c, 0.3, 0.4, 1), OK);
        assert_eq!(e::fmi2DoStep(d, 0.3, 0.4, 1), OK);
        assert_eq!(e::fmi2GetReal(c, vrs.as_ptr(), 3, a.as_mut_ptr()), OK);
        assert_eq!(e::fmi2GetReal(d, vrs.as_ptr(), 3, b.as_mut_ptr()), OK);
        e::fmi2FreeInstance(c);
        e::fmi2FreeInstance(d);
    }
    assert_eq!(a.map(f64::to_bits), b.map(f64::to_bits));
}

#[test]
fn crafted_states_are_refused() {
    let c = stepped(0.3);
    let cs = serialize(&api("Parachute"), c);
    // SAFETY: `c` is live.
    unsafe { assert_eq!(e::fmi2Reset(c), OK) };
    let fresh = serialize(&api("Parachute"), c); // Instantiated, phase Setup
    let step_complete = bytes::unframe(GUID, &cs).unwrap()[STATE..STATE + 4].to_vec();
    let cases: Vec<(&str, Vec<u8>, &str)> = vec![
        (
            "StepComplete with a model that was never initialized",
            crafted(&fresh, |p| {
                p[STATE..STATE + 4].copy_from_slice(&step_complete)
            }),
            "inconsistent",
        ),
        (
            "a Co-Simulation state with a Model Exchange phase",
            crafted(&cs, |p| {
                p[PHASE..PHASE + 4].copy_from_slice(&2u32.to_le_bytes())
            }),
            "cannot be in",
        ),
        (
            "a Co-Simulation time of infinity",
            crafted(&cs, |p| {
                p[PHASE + 4..PHASE + 12].copy_from_slice(&f64::INFINITY.to_le_bytes())
            }),
            "must be finite",
        ),
        (
            "a negative mass",
            crafted(&cs, |p| {
                let at = mass_at();
                p[at..at + 8].copy_from_slice(&(-1.0f64).to_le_bytes())
            }),
            "m = -1",
        ),
        ("trailing bytes", crafted(&cs, |p| p.push(0)), ""),
    ];
    all_refused(c, cases);
    // SAFETY: `c` is live.
    unsafe { e::fmi2FreeInstance(c) };
}

/// An ME instance started at `start`, moved through event mode to each (t, [V, x]) of
/// `points` in turn, with the test host's logger.
fn me_at(start: f64, points: &[(f64, [f64; 2])]) -> *mut c_void {
    me_with(start, &[], &[], points)
}

/// [`me_at`] with the Integer and Real parameters `ints` and `reals` set first.
fn me_with(
    start: f64,
    ints: &[(u32, i32)],
    reals: &[(u32, f64)],
    points: &[(f64, [f64; 2])],
) -> *mut c_void {
    let guid = CString::new(GUID).unwrap();
    let mut info = parachute::fmi2::abi::EventInfoC::default();
    // SAFETY: static callbacks and live locals; then a live instance.
    unsafe {
        let c = e::fmi2Instantiate(
            c"me".as_ptr(),
            0,
            guid.as_ptr(),
            c"".as_ptr(),
            &CALLBACKS.0,
            0,
            0,
        );
        assert!(!c.is_null());
        for (r, v) in ints {
            assert_eq!(e::fmi2SetInteger(c, r, 1, v), OK);
        }
        for (r, v) in reals {
            assert_eq!(e::fmi2SetReal(c, r, 1, v), OK);
        }
        assert_eq!(e::fmi2SetupExperiment(c, 0, 0.0, start, 0, 0.0), OK);
        assert_eq!(e::fmi2EnterInitializationMode(c), OK);
        assert_eq!(e::fmi2ExitInitializationMode(c), OK);
        assert_eq!(e::fmi2NewDiscreteStates(c, &mut info), OK);
        assert_eq!(e::fmi2EnterContinuousTimeMode(c), OK);
        for (t, x) in points {
            assert_eq!(e::fmi2SetTime(c, start + t), OK);
            assert_eq!(e::fmi2SetContinuousStates(c, x.as_ptr(), 2), OK);
            assert_eq!(e::fmi2EnterEventMode(c), OK);
            assert_eq!(e::fmi2NewDiscreteStates(c, &mut info), OK);
            assert_eq!(e::fmi2EnterContinuousTimeMode(c), OK);
        }
        assert_eq!(e::fmi2EnterEventMode(c), OK);
        c
    }
}

/// An ME instance past the t_f event at t = 2 s (V = 12, x = 40), in event mode.
fn me_past_t_f() -> *mut c_void {
    let c = me_at(0.0, &[(2.0, [12.0, 40.0])]);
    let mut info = parachute::fmi2::abi::EventInfoC::default();
    // SAFETY: a live instance in event mode; a live local.
    unsafe { assert_eq!(e::fmi2NewDiscreteStates(c, &mut info), OK) };
    assert_eq!(info.next_event_time_defined, 0, "t_f is past");
    c
}

/// Each rule of a serialized ME descent on its own, in the three parts of a descent: filling
/// (before t_f, after a start at 10 s), inflated, steady. Each state as written restores.
#[test]
fn crafted_model_exchange_states_break_one_rule_each() {
    let f64_at = |off: usize, v: f64| {
        move |p: &mut Vec<u8>| p[PHASE + off..PHASE + off + 8].copy_from_slice(&v.to_le_bytes())
    };
    let filling = me_at(10.0, &[(0.2, [95.0, 19.0])]);
    let early = serialize(&api("Parachute"), filling);
    assert_eq!(restore(filling, &early), OK, "a state before t_f restores");
    let steady = me_at(0.0, &[(2.0, [12.0, 40.0]), (4.0, [10.05, 90.0])]);
    let late = serialize(&api("Parachute"), steady);
    let payload = bytes::unframe(GUID, &late).unwrap();
    assert_eq!(payload[PHASE + 78], 1, "the descent is steady at 4 s");
    assert_eq!(restore(steady, &late), OK, "a steady state restores");
    let early_cases: Vec<(&str, Vec<u8>, &str)> = vec![
        (
            "t_f passed at 0.2 s",
            crafted(&early, |p| {
                p[PHASE + 77] = 1;
                f64_at(44, 1.0)(p);
            }),
            "t_f passed before t_f",
        ),
        // tau = t - start = 0.2 s, so t_O = 0.5 s lies after t (but before t + start)
        (
            "t_O after t - start",
            crafted(&early, f64_at(36, 0.5)),
            "t_O",
        ),
        // the ME block's last field (after 9 f64, 3 bool, the stage, 8 starts and 8 peaks):
        // the indicator's sign, 1 in the first stage
        (
            "a shock indicator's sign of -1 before any cut",
            crafted(&early, f64_at(4 + 72 + 3 + 4 + 128, -1.0)),
            "shock indicator's sign",
        ),
        (
            "a stage beyond the design",
            crafted(&early, |p| {
                p[PHASE + 79..PHASE + 83].copy_from_slice(&1u32.to_le_bytes())
            }),
            "a stage the design does not have",
        ),
        (
            "a second stage's start before line stretch's",
            crafted(&early, f64_at(4 + 72 + 3 + 4 + 16, 1.0)),
            "a start or a peak of a stage to come",
        ),
        (
            "a peak of a stage to come",
            crafted(&early, f64_at(4 + 72 + 3 + 4 + 64 + 16, 5.0)),
            "a start or a peak of a stage to come",
        ),
    ];
    all_refused(filling, early_cases);
    // the same rule from a start at 0 (where start + t_f and start·t_f differ most)
    let from_0 = me_at(0.0, &[(0.2, [95.0, 19.0])]);
    let early_0 = serialize(&api("Parachute"), from_0);
    let t_f_passed = crafted(&early_0, |p| {
        p[PHASE + 77] = 1;
        f64_at(44, 1.0)(p);
    });
    all_refused(
        from_0,
        vec![("t_f passed at 0.2 s", t_f_passed, "t_f passed before t_f")],
    );
    let late_cases: Vec<(&str, Vec<u8>, &str)> = vec![(
        "t_steady after t",
        crafted(&late, f64_at(52, 5.0)),
        "t_steady outside",
    )];
    all_refused(steady, late_cases);
    // SAFETY: live instances.
    unsafe {
        e::fmi2FreeInstance(filling);
        e::fmi2FreeInstance(from_0);
        e::fmi2FreeInstance(steady);
    }
}

/// A reefed descent in its second stage (one reefed stage cut at 0.5 s): each rule on the
/// stages' starts and peaks on its own (physics::record, the rules every model shares).
/// Stage 2 starts from the area stage 1 had at its cut with an airspeed in (0, the largest
/// the outputs allow); each stage's peak lies in its interval, is at least F_D at the
/// stage's start, and F_max is the largest of them. Not under Miri: the rules are
/// logic, and the C ABI's handling of a refused state is what the tests above check there.
#[test]
#[cfg_attr(miri, ignore)]
fn crafted_stage_starts_and_peaks_break_one_rule_each() {
    let c = me_with(
        0.0,
        &[(vr::reef_stages, 1)],
        &[(vr::reef_time_1, 0.5)],
        &[(0.2, [95.0, 19.0]), (0.5, [90.0, 46.0])],
    );
    let mut cda0 = 0.0;
    // SAFETY: a live instance; one value reference and one output.
    unsafe { assert_eq!(e::fmi2GetReal(c, &vr::CDA0, 1, &mut cda0), OK) };
    let state = serialize(&api("Parachute"), c);
    let p = bytes::unframe(GUID, &state).unwrap();
    let u32_at =
        |off: usize| u32::from_le_bytes(p[PHASE + off..PHASE + off + 4].try_into().unwrap());
    assert_eq!(u32_at(79), 1, "the second stage (index 1) after the cut");
    assert_eq!(restore(c, &state), OK, "a second stage's state restores");
    let f64_at = |off: usize, v: f64| {
        move |p: &mut Vec<u8>| p[PHASE + off..PHASE + off + 8].copy_from_slice(&v.to_le_bytes())
    };
    // stage k's start (area, airspeed) and peak (F, t since line stretch)
    let (start, peak) = (|k: usize| 83 + 16 * k, |k: usize| 147 + 16 * k);
    let area = "another area than the one before had at its cut";
    let peaks = "peak outside the stage";
    let f_max = "an F_max other than the largest stage peak";
    let cases: Vec<(&str, Vec<u8>, &str)> = vec![
        (
            "a negative start area",
            crafted(&state, f64_at(start(1), -1e-3)),
            area,
        ),
        (
            "a start area above reefed stage 1's",
            crafted(&state, f64_at(start(1), 0.1 * cda0 * 1.01)),
            area,
        ),
        (
            "stage 2 from less area than stage 1 reached",
            crafted(&state, f64_at(start(1), 0.1 * cda0 * 0.99)),
            area,
        ),
        (
            "a start at rest",
            crafted(&state, f64_at(start(1) + 8, 0.0)),
            "without airspeed",
        ),
        (
            "a start airspeed beyond the outputs' range",
            crafted(&state, f64_at(start(1) + 8, 1e200)),
            "a velocity beyond the model's range",
        ),
        (
            "F_max = 1e300 above every stage peak",
            crafted(&state, f64_at(28, 1e300)),
            f_max,
        ),
        (
            "a stage peak above F_max",
            crafted(&state, f64_at(peak(1), 1e6)),
            f_max,
        ),
        (
            "stage 2's peak 0, below F_D at its start",
            crafted(&state, f64_at(peak(1), 0.0)),
            "below F_D at its start",
        ),
        (
            "a negative peak",
            crafted(&state, f64_at(peak(1), -1.0)),
            peaks,
        ),
        (
            "stage 2's peak before its start",
            crafted(&state, f64_at(peak(1) + 8, 0.4)),
            peaks,
        ),
        (
            "stage 1's peak after now",
            crafted(&state, f64_at(peak(0) + 8, 0.6)),
            peaks,
        ),
    ];
    all_refused(c, cases);
    // SAFETY: a live instance.
    unsafe { e::fmi2FreeInstance(c) };
}

#[test]
fn crafted_model_exchange_states_are_refused() {
    let c = me_past_t_f();
    let me = serialize(&api("Parachute"), c);
    assert_eq!(restore(c, &me), OK);
    let f64_at = |off: usize, v: f64| {
        move |p: &mut Vec<u8>| p[PHASE + off..PHASE + off + 8].copy_from_slice(&v.to_le_bytes())
    };
    let bool_at = |off: usize, v: u8| move |p: &mut Vec<u8>| p[PHASE + off] = v;
    let cases: Vec<(&str, Vec<u8>, &str)> = vec![
        (
            "t_steady = inf",
            crafted(&me, f64_at(52, f64::INFINITY)),
            "t_steady",
        ),
        (
            "x_steady = NaN",
            crafted(&me, f64_at(60, f64::NAN)),
            "x_steady",
        ),
        (
            "V = inf",
            crafted(&me, f64_at(12, f64::INFINITY)),
            "V = inf",
        ),
        (
            "steady without t_f",
            crafted(&me, |p| {
                bool_at(77, 0)(p);
                bool_at(78, 1)(p);
            }),
            "inconsistent",
        ),
        (
            "a steady instant without steady descent",
            crafted(&me, f64_at(52, 1.0)),
            "inconsistent",
        ),
        ("t_O after t", crafted(&me, f64_at(36, 5.0)), "t_O"),
        ("a bool of 2", crafted(&me, bool_at(76, 2)), ""),
    ];
    all_refused(c, cases);
    // SAFETY: `c` is live.
    unsafe { e::fmi2FreeInstance(c) };
}

// ------------------------------------------------------------------------------------------
// FMI 3.0: the same rules through the fmi3 functions (one shell and guard serve both)
// ------------------------------------------------------------------------------------------

/// What an FMI 3.0 logger that calls back into its instance saw.
struct Ctx3<'a> {
    s: &'a Subject,
    c: *mut c_void,
    action: Reenter,
    statuses: Vec<c_int>,
    messages: Vec<String>,
    freed: bool,
}

/// fmi3LogMessageCallback that calls back into the instance as `ctx.action` says.
///
/// # Safety
/// `env` points to the test's live `Ctx3`, whose instance is the one logging; `msg` is a
/// NUL-terminated string valid for the call.
unsafe extern "C" fn reenter3(
    env: *mut c_void,
    _status: c_int,
    _cat: *const c_char,
    msg: *const c_char,
) {
    let ctx = env as *mut Ctx3;
    // SAFETY: `env` is the Ctx3 the test made, untouched by it while the FMU runs; the
    // message is a NUL-terminated string valid for the call; no borrow is held across the
    // call into the FMU, which may call this logger again.
    let (s, c, action, freed) = unsafe {
        let text = std::ffi::CStr::from_ptr(msg).to_string_lossy().into_owned();
        (*ctx).messages.push(text);
        ((*ctx).s, (*ctx).c, (*ctx).action, (*ctx).freed)
    };
    let e = &s.api3;
    if c.is_null() || freed {
        return;
    }
    // SAFETY: the instance is live (not yet freed by this logger); one value each.
    let status = unsafe {
        match action {
            Reenter::GetReal => {
                let mut v = 0.0;
                (e.get_float64)(c, &s.progress, 1, &mut v, 1)
            }
            Reenter::Reset => (e.reset)(c),
            Reenter::Free => {
                (e.free_instance)(c);
                (*ctx).freed = true;
                return;
            }
        }
    };
    // SAFETY: as above.
    unsafe { (*ctx).statuses.push(status) };
}

/// An FMI 3.0 CS instance whose logger calls back as `action` says, logEvents on, with its
/// environment (reached by the test only through the returned pointer until it takes it
/// back with Box::from_raw).
fn instance3<'a>(s: &'a Subject, action: Reenter) -> (*mut c_void, *mut Ctx3<'a>) {
    let env = Box::into_raw(Box::new(Ctx3 {
        s,
        c: ptr::null_mut(),
        action,
        statuses: Vec::new(),
        messages: Vec::new(),
        freed: false,
    }));
    let e = &s.api3;
    let token = CString::new(e.token).unwrap();
    // SAFETY: NUL-terminated strings that outlive the call; `env` is live until the test
    // takes it back; the logger is a static function.
    let c = unsafe {
        (e.instantiate_cs)(
            c"reentrant".as_ptr(),
            token.as_ptr(),
            c"".as_ptr(),
            0,
            0,
            0,
            0,
            ptr::null(),
            0,
            env as *mut c_void,
            Some(reenter3),
            ptr::null(),
        )
    };
    assert!(!c.is_null());
    let events = c"logEvents".as_ptr();
    // SAFETY: `c` is live; one category; `env` is not in use by the FMU now.
    unsafe {
        assert_eq!((e.set_debug_logging)(c, 1, 1, &events), OK);
        (*env).c = c;
    }
    (c, env)
}

/// fmi3EnterInitializationMode at 0 and out of it.
///
/// # Safety
/// `c` is a live FMI 3.0 instance of `s`, in state Instantiated.
unsafe fn initialize3(s: &Subject, c: *mut c_void) {
    // SAFETY: forwarded contract; no pointers.
    unsafe {
        assert_eq!(
            (s.api3.enter_initialization_mode)(c, 0, 0.0, 0.0, 0, 0.0),
            OK
        );
        assert_eq!((s.api3.exit_initialization_mode)(c), OK);
    }
}

/// fmi3DoStep from `t` by `h`.
///
/// # Safety
/// `c` is a live FMI 3.0 CS instance of `s`.
unsafe fn step3(s: &Subject, c: *mut c_void, t: f64, h: f64) -> c_int {
    let (mut a, mut b, mut d, mut last) = (0, 0, 0, 0.0);
    // SAFETY: forwarded contract; four live outputs.
    unsafe { (s.api3.do_step)(c, t, h, 1, &mut a, &mut b, &mut d, &mut last) }
}

#[test]
fn fmi3_a_logger_that_reads_the_instance_while_an_error_is_logged_is_refused() {
    for s in Subject::all() {
        let (c, env) = instance3(&s, Reenter::GetReal);
        let m = s.vr("m");
        // SAFETY: `c` is live; one value reference and one value.
        let status = unsafe { (s.api3.set_float64)(c, &m, 1, &-1.0, 1) };
        assert_eq!(status, ERROR);
        // the error left the instance in Terminated; Reset recovers
        // SAFETY: `c` is live; then freed and not used.
        unsafe {
            assert_eq!((s.api3.reset)(c), OK);
            (s.api3.free_instance)(c);
        }
        // SAFETY: the instance is freed; `env` came from Box::into_raw.
        let ctx = unsafe { Box::from_raw(env) };
        assert!(!ctx.statuses.is_empty() && ctx.statuses.iter().all(|s| *s == ERROR));
        assert!(
            ctx.messages.iter().any(|m| m.contains("refused")),
            "{:?}",
            ctx.messages
        );
    }
}

#[test]
fn fmi3_a_logger_that_resets_during_a_step_is_refused_and_the_step_completes() {
    for s in Subject::all() {
        let (c, env) = instance3(&s, Reenter::Reset);
        let vrs = peak_and_end(&s);
        let mut x = [0.0; 2];
        // SAFETY: `c` is live; two value references and two values.
        unsafe {
            initialize3(&s, c);
            assert_eq!(step3(&s, c, 0.0, 2.0), OK);
            assert_eq!(
                (s.api3.get_float64)(c, vrs.as_ptr(), 2, x.as_mut_ptr(), 2),
                OK
            );
            (s.api3.free_instance)(c);
        }
        // SAFETY: the instance is freed; `env` came from Box::into_raw.
        let ctx = unsafe { Box::from_raw(env) };
        assert!(ctx.statuses.len() >= 2 && ctx.statuses.iter().all(|s| *s == ERROR));
        assert!(0.0 < x[0] && x[0] <= x[1], "{}: {x:?}", s.name);
    }
}

#[test]
fn fmi3_a_logger_that_frees_the_instance_during_a_step_frees_it_afterwards() {
    for s in Subject::all() {
        let (c, env) = instance3(&s, Reenter::Free);
        // SAFETY: `c` is live until the logger frees it; not used after the step.
        let status = unsafe {
            initialize3(&s, c);
            step3(&s, c, 0.0, 2.0)
        };
        assert_eq!(status, OK);
        // SAFETY: the instance is freed; `env` came from Box::into_raw.
        assert!(unsafe { Box::from_raw(env) }.freed, "{}", s.name);
    }
}

/// The serialized bytes of a new FMU state of FMI 3.0 instance `c` of `s`.
fn serialize3(s: &Subject, c: *mut c_void) -> Vec<u8> {
    let e = &s.api3;
    let (mut h, mut n): (*mut c_void, usize) = (ptr::null_mut(), 0);
    // SAFETY: `c` is live; `buf` has the size the FMU reported.
    unsafe {
        assert_eq!((e.get_fmu_state)(c, &mut h), OK);
        assert_eq!((e.serialized_fmu_state_size)(c, h, &mut n), OK);
        let mut buf = vec![0u8; n];
        assert_eq!((e.serialize_fmu_state)(c, h, buf.as_mut_ptr(), n), OK);
        assert_eq!((e.free_fmu_state)(c, &mut h), OK);
        buf
    }
}

/// Deserializes `data` into FMI 3.0 instance `c` of `s` and sets it; the deserialization's
/// status.
fn restore3(s: &Subject, c: *mut c_void, data: &[u8]) -> c_int {
    let e = &s.api3;
    let mut h: *mut c_void = ptr::null_mut();
    // SAFETY: `c` is live; `data` is a live buffer of its length.
    unsafe {
        let status = (e.deserialize_fmu_state)(c, data.as_ptr(), data.len(), &mut h);
        if status == OK {
            assert_eq!((e.set_fmu_state)(c, h), OK);
            assert_eq!((e.free_fmu_state)(c, &mut h), OK);
        }
        status
    }
}

#[test]
fn fmi3_states_continue_bit_for_bit_and_crafted_ones_are_refused() {
    let s = Subject::parachute();
    let mut a = s.instance3(false);
    a.initialize(false);
    assert_eq!(a.do_step(0.0, 0.3), OK);
    let data = serialize3(&s, a.c);
    let mut b = s.instance3(false);
    b.initialize(false);
    assert_eq!(restore3(&s, b.c, &data), OK);
    assert_eq!((a.do_step(0.3, 0.4), b.do_step(0.3, 0.4)), (OK, OK));
    let vrs = [vr::V, vr::x, vr::F_max];
    let (mut x, mut y) = ([0.0; 3], [0.0; 3]);
    assert_eq!(
        (a.get_float64s(&vrs, &mut x), b.get_float64s(&vrs, &mut y)),
        (OK, OK)
    );
    assert_eq!(x.map(f64::to_bits), y.map(f64::to_bits));
    // an FMI 2.0 state of the same model: its instance-state code is not FMI 3.0's
    let c2 = stepped(0.3);
    let fmi2_state = serialize(&api("Parachute"), c2);
    // SAFETY: `c2` is live and not used after.
    unsafe { e::fmi2FreeInstance(c2) };
    // a fresh instance's state claiming Step Mode, a flipped byte, trailing bytes
    let mut fresh = s.instance3(false);
    let new = serialize3(&s, fresh.c);
    let step_mode = bytes::unframe(GUID, &data).unwrap()[STATE..STATE + 4].to_vec();
    let mut flipped = data.clone();
    let mid = flipped.len() / 2;
    flipped[mid] ^= 1;
    let cases: Vec<(&str, Vec<u8>, &str)> = vec![
        ("an FMI 2.0 state", fmi2_state, "state"),
        (
            "Step Mode never initialized",
            crafted(&new, |p| p[STATE..STATE + 4].copy_from_slice(&step_mode)),
            "inconsistent",
        ),
        ("a flipped byte", flipped, "checksum"),
        ("trailing bytes", crafted(&data, |p| p.push(0)), ""),
    ];
    for (what, bytes, words) in cases {
        take_log();
        crate::common::host3::take_log();
        assert_eq!(restore3(&s, fresh.c, &bytes), ERROR, "{what}");
        let log = crate::common::host3::take_log();
        assert!(
            log.iter().any(|(st, m)| *st == ERROR && m.contains(words)),
            "{what}: {log:?}"
        );
        assert_eq!(fresh.reset(), OK);
    }
}
