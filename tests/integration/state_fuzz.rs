//! A structure-aware fuzzer for fmi2DeSerializeFMUstate: real serialized states of every
//! kind (each instance state of both interfaces), with one to three fields set to hostile
//! or plausible values and the frame (checksum) made anew, so every case passes the frame
//! check and reaches the model's validation. Each case is deserialized into a CS and an
//! ME instance; an accepted state is set and driven.
//!
//! Checked for every case: the answer is fmi2OK or fmi2Error, never a panic (no "internal
//! error" is logged) and never a non-finite Real with fmi2OK. An accepted Co-Simulation
//! state continues bit for bit as a fresh run with the same (decoded) parameters does.
//! The counts of cases, accepted, refused and compared states are asserted, so a run that
//! exercised nothing fails. PARACHUTE_STATE_FUZZ_CASES sets the number of cases (default
//! 20 000; set it to millions for a long run).

use crate::common::calls::serialize;
use crate::common::host::{api, take_log, CALLBACKS};
use parachute::fmi::bytes;
use parachute::fmi::vars::{Causality, VarInfo, VarType};
use parachute::fmi2::abi::EventInfoC;
use parachute::parachute::fmi2 as e;
use parachute::parachute_description::{vr, GUID, VARIABLES};
use std::ffi::{c_int, c_void, CString};
use std::ptr;

const OK: c_int = 0;
/// The computation goes on outside the validated range (a reefed stage's airspeed).
const WARNING: c_int = 1;
const ERROR: c_int = 3;

/// A field of the payload (see ParachuteModel::save and Instance::serialize_fmu_state).
#[derive(Clone, Copy, Debug)]
pub enum Field {
    U32(usize),
    I32(usize),
    F64(usize),
    Bool(usize),
}

/// The layer's header of a payload (two U32), then the parameter block the generated
/// `Params::save` writes: every parameter of `variables`, in XML order, each with the field
/// it is. Returns the header's and the parameters' fields and the offset after them.
pub fn header_and_params(variables: &[VarInfo]) -> (Vec<Field>, Vec<(&VarInfo, Field)>, usize) {
    let mut at = 8;
    let params = variables
        .iter()
        .filter(|v| v.causality == Causality::Parameter)
        .map(|v| {
            let (field, n) = match v.ty {
                VarType::Real => (Field::F64(at), 8),
                VarType::Integer => (Field::I32(at), 4),
                VarType::Boolean => (Field::Bool(at), 1),
                VarType::String => unreachable!("{}: no String parameter is saved", v.name),
            };
            at += n;
            (v, field)
        })
        .collect();
    (vec![Field::U32(0), Field::U32(4)], params, at)
}

/// The payload's fields, in order.
fn fields(payload: &[u8]) -> Vec<Field> {
    let (mut f, params, mut at) = header_and_params(&VARIABLES);
    f.extend(params.iter().map(|(_, field)| *field));
    let mut push = |f: &mut Vec<Field>, k: fn(usize) -> Field, n: usize| {
        f.push(k(at));
        at += n;
        at
    };
    for _ in 0..2 {
        push(&mut f, Field::F64, 8); // start time, tolerance
    }
    let phase_at = push(&mut f, Field::U32, 4) - 4;
    let phase = u32::from_le_bytes(payload[phase_at..phase_at + 4].try_into().unwrap());
    let mut end = phase_at + 4;
    match phase {
        1 => end = push(&mut f, Field::F64, 8),
        2 => {
            for _ in 0..9 {
                end = push(&mut f, Field::F64, 8);
            }
            for _ in 0..3 {
                end = push(&mut f, Field::Bool, 1);
            }
            push(&mut f, Field::U32, 4); // the stage
            for _ in 0..2 * 4 + 2 * 4 + 1 {
                // each stage's initial drag area and airspeed, each stage's peak and instant,
                // the shock indicator's sign
                end = push(&mut f, Field::F64, 8);
            }
        }
        _ => {}
    }
    assert_eq!(end, payload.len(), "the fuzzer's layout is the model's");
    f
}

/// xorshift64*: a small seeded generator (the cases repeat for a seed).
pub struct Rng(pub u64);

impl Rng {
    pub fn next(&mut self) -> u64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        self.0.wrapping_mul(0x2545_f491_4f6c_dd1d)
    }
    pub fn below(&mut self, n: usize) -> usize {
        (self.next() % n as u64) as usize
    }
}

/// Sets `field` of `p` to a value chosen for trouble (or its own value: a no-op).
pub fn mutate(p: &mut [u8], field: Field, rng: &mut Rng) {
    match field {
        Field::F64(at) => {
            let v = f64::from_le_bytes(p[at..at + 8].try_into().unwrap());
            let choices = [
                v,
                0.0,
                -0.0,
                -1.0,
                1.0,
                f64::NAN,
                f64::INFINITY,
                f64::NEG_INFINITY,
                1e-300,
                1e300,
                v * (1.0 + 1e-9),
                v + 1.0,
                -v,
                f64::from_bits(rng.next()),
                2.0 * v,
                0.5 * v,
            ];
            let x = choices[rng.below(choices.len())];
            p[at..at + 8].copy_from_slice(&x.to_le_bytes());
        }
        Field::I32(at) => {
            let choices = [0, -1, 17, 1 + rng.below(16) as i32, i32::MIN, i32::MAX];
            p[at..at + 4].copy_from_slice(&choices[rng.below(6)].to_le_bytes());
        }
        Field::U32(at) => {
            let choices = [0, 1, 2, 3, rng.below(13) as u32, u32::MAX];
            p[at..at + 4].copy_from_slice(&choices[rng.below(6)].to_le_bytes());
        }
        Field::Bool(at) => p[at] = [0, 1, 2, 255][rng.below(4)],
    }
}

fn instantiate(kind: c_int) -> *mut c_void {
    let guid = CString::new(GUID).unwrap();
    // SAFETY: static callbacks, strings live for the call.
    let c = unsafe {
        e::fmi2Instantiate(
            c"fuzz".as_ptr(),
            kind,
            guid.as_ptr(),
            c"".as_ptr(),
            &CALLBACKS.0,
            0,
            0,
        )
    };
    assert!(!c.is_null());
    c
}

/// Serialized states of every kind: CS Instantiated, InitializationMode, StepComplete at
/// several times and canopies, Terminated, Error; ME EventMode, ContinuousTimeMode in
/// filling and after it, Terminated.
fn seeds() -> Vec<Vec<u8>> {
    let api = api("Parachute");
    let mut out = Vec::new();
    // SAFETY: (throughout) live instances, live locals of the lengths passed.
    unsafe {
        for (canopy, m) in [(3, 100.0), (8, 150.0), (16, 1500.0)] {
            let c = instantiate(1);
            assert_eq!(e::fmi2SetInteger(c, &vr::canopy, 1, &canopy), OK);
            assert_eq!(e::fmi2SetReal(c, &vr::m, 1, &m), OK);
            out.push(serialize(&api, c));
            assert_eq!(e::fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0), OK);
            assert_eq!(e::fmi2EnterInitializationMode(c), OK);
            out.push(serialize(&api, c));
            assert!(e::fmi2ExitInitializationMode(c) <= WARNING, "OK or Warning");
            let mut t = 0.0;
            for h in [0.1, 0.2, 0.7, 4.0] {
                out.push(serialize(&api, c));
                assert!(e::fmi2DoStep(c, t, h, 1) <= WARNING, "OK or Warning");
                t += h;
            }
            out.push(serialize(&api, c));
            assert_eq!(e::fmi2Terminate(c), OK);
            out.push(serialize(&api, c));
            e::fmi2FreeInstance(c);
        }
        let c = instantiate(1);
        let _ = e::fmi2SetReal(c, &vr::m, 1, &-1.0); // -> Error
        out.push(serialize(&api, c));
        e::fmi2FreeInstance(c);
        let c = instantiate(0);
        assert_eq!(e::fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0), OK);
        assert_eq!(e::fmi2EnterInitializationMode(c), OK);
        assert!(e::fmi2ExitInitializationMode(c) <= WARNING, "OK or Warning");
        out.push(serialize(&api, c));
        let mut info = EventInfoC::default();
        assert!(
            e::fmi2NewDiscreteStates(c, &mut info) <= WARNING,
            "OK or Warning"
        );
        assert_eq!(e::fmi2EnterContinuousTimeMode(c), OK);
        for (t, x) in [
            (0.2, [95.0, 19.0]),
            (1.5, [14.0, 60.0]),
            (4.0, [10.05, 90.0]),
        ] {
            assert_eq!(e::fmi2SetTime(c, t), OK);
            assert_eq!(e::fmi2SetContinuousStates(c, x.as_ptr(), 2), OK);
            assert_eq!(e::fmi2EnterEventMode(c), OK);
            assert!(
                e::fmi2NewDiscreteStates(c, &mut info) <= WARNING,
                "OK or Warning"
            );
            out.push(serialize(&api, c));
            assert_eq!(e::fmi2EnterContinuousTimeMode(c), OK);
            out.push(serialize(&api, c));
        }
        assert_eq!(e::fmi2Terminate(c), OK);
        out.push(serialize(&api, c));
        e::fmi2FreeInstance(c);
        out.extend(reefed_seeds());
    }
    out
}

/// Reefed runs: a CS run with two reefed stages, stepped across its cuts; an ME run with one
/// (its first stage fills at about 1.04 s, line 1 is cut at 2 s, the canopy is full at about
/// 4.3 s), in every part of its opening.
fn reefed_seeds() -> Vec<Vec<u8>> {
    let api = api("Parachute");
    let mut out = Vec::new();
    // SAFETY: (throughout) live instances, live locals of the lengths passed.
    unsafe {
        let c = instantiate(1);
        assert_eq!(e::fmi2SetInteger(c, &vr::reef_stages, 1, &2), OK);
        assert_eq!(e::fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0), OK);
        assert_eq!(e::fmi2EnterInitializationMode(c), OK);
        assert!(e::fmi2ExitInitializationMode(c) <= WARNING, "OK or Warning");
        let mut t = 0.0;
        for h in [1.0, 1.5, 2.0, 3.0] {
            assert!(e::fmi2DoStep(c, t, h, 1) <= WARNING, "OK or Warning");
            t += h;
            out.push(serialize(&api, c));
        }
        e::fmi2FreeInstance(c);
        let c = instantiate(0);
        assert_eq!(e::fmi2SetInteger(c, &vr::reef_stages, 1, &1), OK);
        assert_eq!(e::fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0), OK);
        assert_eq!(e::fmi2EnterInitializationMode(c), OK);
        assert!(e::fmi2ExitInitializationMode(c) <= WARNING, "OK or Warning");
        let mut info = EventInfoC::default();
        assert!(
            e::fmi2NewDiscreteStates(c, &mut info) <= WARNING,
            "OK or Warning"
        );
        assert_eq!(e::fmi2EnterContinuousTimeMode(c), OK);
        for (t, x) in [
            (0.5, [80.0, 40.0]),
            (1.5, [50.0, 90.0]),
            (2.0, [45.0, 110.0]),
            (2.5, [30.0, 125.0]),
            (6.0, [10.05, 180.0]),
        ] {
            assert_eq!(e::fmi2SetTime(c, t), OK);
            assert_eq!(e::fmi2SetContinuousStates(c, x.as_ptr(), 2), OK);
            assert_eq!(e::fmi2EnterEventMode(c), OK);
            assert!(
                e::fmi2NewDiscreteStates(c, &mut info) <= WARNING,
                "OK or Warning"
            );
            out.push(serialize(&api, c));
            assert_eq!(e::fmi2EnterContinuousTimeMode(c), OK);
        }
        e::fmi2FreeInstance(c);
    }
    out
}

/// Every Real variable's value reference but `time`.
fn reals() -> Vec<u32> {
    VARIABLES
        .iter()
        .filter(|v| v.ty == VarType::Real && v.causality != Causality::Independent)
        .map(|v| v.vr)
        .collect()
}

/// Reads every Real; a status of OK must come with finite values.
fn read_all(c: *mut c_void, vrs: &[u32]) -> Option<Vec<f64>> {
    let mut v = vec![0.0; vrs.len()];
    // SAFETY: `c` is live; the buffers have vrs.len() elements.
    let s = unsafe { e::fmi2GetReal(c, vrs.as_ptr(), vrs.len(), v.as_mut_ptr()) };
    assert!(s == OK || s == ERROR, "GetReal status {s}");
    if s == OK {
        assert!(
            v.iter().all(|x| x.is_finite()),
            "non-finite Real with fmi2OK: {v:?}"
        );
    }
    (s == OK).then_some(v)
}

/// A fresh CS run with the parameters of `payload` (decoded), started at its start time
/// 0 with its tolerance, stepped to `t`: what the run that wrote the state would be.
fn fresh_run(payload: &[u8], t: f64) -> *mut c_void {
    let f64_at = |at: usize| f64::from_le_bytes(payload[at..at + 8].try_into().unwrap());
    let i32_at = |at: usize| i32::from_le_bytes(payload[at..at + 4].try_into().unwrap());
    let c = instantiate(1);
    let (_, params, after) = header_and_params(&VARIABLES);
    // SAFETY: `c` is live; one value each.
    unsafe {
        for (v, field) in params {
            let status = match field {
                Field::F64(at) => e::fmi2SetReal(c, &v.vr, 1, &f64_at(at)),
                Field::I32(at) => e::fmi2SetInteger(c, &v.vr, 1, &i32_at(at)),
                Field::Bool(at) => e::fmi2SetBoolean(c, &v.vr, 1, &(payload[at] as c_int)),
                Field::U32(_) => unreachable!(),
            };
            assert_eq!(status, OK, "{}", v.name);
        }
        // the tolerance follows the start time
        assert_eq!(
            e::fmi2SetupExperiment(c, 1, f64_at(after + 8), 0.0, 0, 0.0),
            OK
        );
        assert_eq!(e::fmi2EnterInitializationMode(c), OK);
        assert!(e::fmi2ExitInitializationMode(c) <= WARNING, "OK or Warning");
        if t > 0.0 {
            assert!(e::fmi2DoStep(c, 0.0, t, 1) <= WARNING, "OK or Warning");
        }
    }
    c
}

#[derive(Debug, Default)]
struct Counts {
    cases: usize,
    accepted: usize,
    refused: usize,
    compared: usize,
    driven_me: usize,
}

/// One case: `data` into a fresh instance of `kind`, then driven if accepted.
fn run_case(data: &[u8], kind: c_int, vrs: &[u32], n: &mut Counts) {
    let c = instantiate(kind);
    let mut s: *mut c_void = ptr::null_mut();
    take_log();
    // SAFETY: `c` is live; `data` is a live buffer of its length.
    let status = unsafe { e::fmi2DeSerializeFMUstate(c, data.as_ptr().cast(), data.len(), &mut s) };
    assert!(status == OK || status == ERROR, "status {status}");
    if status == ERROR {
        n.refused += 1;
    } else {
        n.accepted += 1;
        // SAFETY: `c` is live and `s` its state.
        assert_eq!(unsafe { e::fmi2SetFMUstate(c, s) }, OK);
        drive(c, data, kind, vrs, n);
    }
    let log = take_log();
    assert!(
        !log.iter().any(|(_, m)| m.contains("internal error")),
        "a panic: {log:?}"
    );
    // SAFETY: `c` is live; freed once.
    unsafe { e::fmi2FreeInstance(c) };
}

fn drive(c: *mut c_void, data: &[u8], kind: c_int, vrs: &[u32], n: &mut Counts) {
    let payload = bytes::unframe(GUID, data).unwrap();
    read_all(c, vrs);
    let mut t = f64::NAN;
    // SAFETY: `c` is live; live locals.
    unsafe {
        if kind == 0 {
            let mut dx = [0.0; 2];
            let mut z = [0.0; 2];
            for s in [
                e::fmi2GetDerivatives(c, dx.as_mut_ptr(), 2),
                e::fmi2GetEventIndicators(c, z.as_mut_ptr(), 2),
            ] {
                assert!(s == OK || s == ERROR);
            }
            if e::fmi2GetDerivatives(c, dx.as_mut_ptr(), 2) == OK {
                assert!(dx.iter().all(|v| v.is_finite()));
                n.driven_me += 1;
            }
            return;
        }
        if e::fmi2GetRealStatus(c, 2, &mut t) != OK {
            return; // not StepComplete
        }
    }
    let at = header_and_params(&VARIABLES).2; // the start time follows the parameters
    let start = f64::from_le_bytes(payload[at..at + 8].try_into().unwrap());
    let mine = step_and_read(c, t, vrs);
    if let (0.0, Some(a)) = (start, mine) {
        let fresh = fresh_run(payload, t);
        let theirs = step_and_read(fresh, t, vrs);
        // SAFETY: live; freed once.
        unsafe { e::fmi2FreeInstance(fresh) };
        let b = theirs.expect("the fresh run steps");
        assert_eq!(
            a.iter().map(|v| v.to_bits()).collect::<Vec<_>>(),
            b.iter().map(|v| v.to_bits()).collect::<Vec<_>>(),
            "an accepted state does not continue as its run"
        );
        n.compared += 1;
    }
}

/// Two steps from `t`, then every Real (None if a step is refused).
fn step_and_read(c: *mut c_void, t: f64, vrs: &[u32]) -> Option<Vec<f64>> {
    // SAFETY: `c` is live.
    unsafe {
        for (t0, h) in [(t, 0.05), (t + 0.05, 0.7)] {
            let s = e::fmi2DoStep(c, t0, h, 1);
            assert!(s == OK || s == WARNING || s == ERROR);
            if s == ERROR {
                return None;
            }
        }
    }
    read_all(c, vrs)
}

#[test]
fn crafted_states_are_refused_or_continue_as_their_run() {
    let cases: usize = std::env::var("PARACHUTE_STATE_FUZZ_CASES")
        .map(|v| v.parse().expect("a number"))
        .unwrap_or(20_000);
    assert!(cases > 0, "PARACHUTE_STATE_FUZZ_CASES = 0 tests nothing");
    let seeds = seeds();
    let vrs = reals();
    let mut rng = Rng(0x9e37_79b9_7f4a_7c15);
    let mut n = Counts::default();
    for _ in 0..cases {
        let seed = &seeds[rng.below(seeds.len())];
        let mut payload = bytes::unframe(GUID, seed).unwrap().to_vec();
        let f = fields(&payload);
        for _ in 0..1 + rng.below(3) {
            mutate(&mut payload, f[rng.below(f.len())], &mut rng);
        }
        let data = bytes::frame(GUID, &payload);
        n.cases += 1;
        for kind in [0, 1] {
            run_case(&data, kind, &vrs, &mut n);
        }
    }
    eprintln!("state fuzz: {n:?}");
    // each case is tried as both interfaces, and at least one of them refuses it (an FMU
    // state is of one interface)
    assert_eq!(n.accepted + n.refused, 2 * cases);
    assert!(n.refused >= cases, "{n:?}");
    assert!(n.accepted >= cases / 10, "{n:?}");
    assert!(n.compared >= cases / 50, "{n:?}");
    assert!(n.driven_me >= cases / 50, "{n:?}");
}

/// The same fuzzer through the FMI 3.0 functions: seeds from FMI 3.0 instances of every
/// state (Co-Simulation with and without Event Mode, Model Exchange), each case
/// deserialized into an FMI 3.0 CS and ME instance; an accepted Co-Simulation state in Step
/// Mode continues bit for bit as a fresh FMI 2.0 run with the decoded parameters does (the
/// two versions give the same bits, tests/integration/fmi3_import.rs).
pub(crate) mod fmi3 {
    use super::{
        fields, fresh_run, header_and_params, mutate, reals, step_and_read, Rng, ERROR, OK,
    };
    use crate::common::host3::{api3, take_log, Api3, Fmu3};
    use parachute::fmi::bytes;
    use parachute::parachute_description::{vr, GUID, VARIABLES};
    use std::ffi::{c_int, c_void};
    use std::ptr;

    /// The serialized current state of `f`.
    pub(crate) fn serialize(f: &Fmu3) -> Vec<u8> {
        let e = f.api;
        let (mut h, mut n): (*mut c_void, usize) = (ptr::null_mut(), 0);
        // SAFETY: a live instance; `buf` has the size the FMU reported.
        unsafe {
            assert_eq!((e.get_fmu_state)(f.c, &mut h), OK);
            assert_eq!((e.serialized_fmu_state_size)(f.c, h, &mut n), OK);
            let mut buf = vec![0u8; n];
            assert_eq!((e.serialize_fmu_state)(f.c, h, buf.as_mut_ptr(), n), OK);
            assert_eq!((e.free_fmu_state)(f.c, &mut h), OK);
            buf
        }
    }

    /// Serialized FMI 3.0 states: CS Instantiated, Initialization Mode, Step Mode at several
    /// times, Event Mode (eventModeUsed), Terminated (after a run and after an error); ME
    /// Event Mode and Continuous-Time Mode in filling and after it.
    fn seeds(api: &Api3) -> Vec<Vec<u8>> {
        let mut out = Vec::new();
        for (canopy, m) in [(3_i64, 100.0), (8, 150.0), (16, 1500.0)] {
            let mut f = Fmu3::new(api, false);
            assert_eq!(
                // SAFETY: one value reference and one value.
                unsafe { (api.set_int64)(f.c, &vr::canopy, 1, &canopy, 1) },
                OK
            );
            assert_eq!(f.set_float64(vr::m, m), OK);
            out.push(serialize(&f));
            f.enter_initialization();
            out.push(serialize(&f));
            // SAFETY: a live instance.
            assert_eq!(unsafe { (api.exit_initialization_mode)(f.c) }, OK);
            let mut t = 0.0;
            for h in [0.1, 0.2, 0.7, 4.0] {
                out.push(serialize(&f));
                assert_eq!(f.do_step(t, h), OK);
                t += h;
            }
            // SAFETY: a live instance.
            assert_eq!(unsafe { (api.terminate)(f.c) }, OK);
            out.push(serialize(&f));
        }
        let mut f = Fmu3::with_events(api);
        f.enter_initialization();
        // SAFETY: a live instance.
        assert_eq!(unsafe { (api.exit_initialization_mode)(f.c) }, OK);
        out.push(serialize(&f)); // CS Event Mode
        let mut f = Fmu3::new(api, false);
        assert_ne!(f.set_float64(vr::m, -1.0), OK); // -> Terminated
        out.push(serialize(&f));
        let mut f = Fmu3::new(api, true);
        f.initialize(true);
        for (t, x) in [
            (0.2, [95.0, 19.0]),
            (1.5, [14.0, 60.0]),
            (4.0, [10.05, 90.0]),
        ] {
            // SAFETY: a live instance; two states.
            unsafe {
                assert_eq!((api.set_time)(f.c, t), OK);
                assert_eq!((api.set_continuous_states)(f.c, x.as_ptr(), 2), OK);
                assert_eq!((api.enter_event_mode)(f.c), OK);
            }
            f.update_discrete_states();
            out.push(serialize(&f));
            // SAFETY: a live instance.
            assert_eq!(unsafe { (api.enter_continuous_time_mode)(f.c) }, OK);
            out.push(serialize(&f));
        }
        take_log();
        out
    }

    /// Every Real; OK must come with finite values.
    fn read_all(f: &mut Fmu3, vrs: &[u32]) -> bool {
        let mut v = vec![0.0; vrs.len()];
        let s = f.get_float64s(vrs, &mut v);
        assert!(s == OK || s == ERROR, "GetFloat64 status {s}");
        assert!(
            s != OK || v.iter().all(|x| x.is_finite()),
            "non-finite with fmi3OK: {v:?}"
        );
        s == OK
    }

    #[derive(Debug, Default)]
    struct Counts {
        cases: usize,
        accepted: usize,
        refused: usize,
        compared: usize,
    }

    /// One case into a fresh FMI 3.0 instance (`me` or CS), driven if accepted.
    fn run_case(api: &Api3, data: &[u8], me: bool, vrs: &[u32], n: &mut Counts) {
        let mut f = Fmu3::new(api, me);
        let mut h: *mut c_void = ptr::null_mut();
        take_log();
        // SAFETY: a live instance; `data` is a live buffer of its length.
        let status: c_int =
            unsafe { (api.deserialize_fmu_state)(f.c, data.as_ptr(), data.len(), &mut h) };
        assert!(status == OK || status == ERROR, "status {status}");
        if status == ERROR {
            n.refused += 1;
        } else {
            n.accepted += 1;
            // SAFETY: a live instance and its state.
            assert_eq!(unsafe { (api.set_fmu_state)(f.c, h) }, OK);
            read_all(&mut f, vrs);
            if !me {
                compare(&mut f, data, vrs, n);
            }
        }
        let log = take_log();
        assert!(
            !log.iter().any(|(_, m)| m.contains("internal error")),
            "a panic: {log:?}"
        );
    }

    /// An accepted CS state in Step Mode from start time 0: two steps equal a fresh run's.
    fn compare(f: &mut Fmu3, data: &[u8], vrs: &[u32], n: &mut Counts) {
        let payload = bytes::unframe(GUID, data).unwrap();
        let t = crate::common::calls3::time_of(&crate::common::subject::Subject::parachute(), f.c);
        let at = header_and_params(&VARIABLES).2; // the start time follows the parameters
        let start = f64::from_le_bytes(payload[at..at + 8].try_into().unwrap());
        let stepped = t.is_finite() && f.do_step(t, 0.05) == OK && f.do_step(t + 0.05, 0.7) == OK;
        if !(stepped && start == 0.0) {
            return;
        }
        let mut mine = vec![0.0; vrs.len()];
        assert_eq!(f.get_float64s(vrs, &mut mine), OK);
        let fresh = fresh_run(payload, t);
        let theirs = step_and_read(fresh, t, vrs).expect("the fresh run steps");
        // SAFETY: live; freed once.
        unsafe { parachute::parachute::fmi2::fmi2FreeInstance(fresh) };
        let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
        assert_eq!(
            bits(&mine),
            bits(&theirs),
            "an accepted state does not continue as its run"
        );
        n.compared += 1;
    }

    #[test]
    fn fmi3_crafted_states_are_refused_or_continue_as_their_run() {
        let cases: usize = std::env::var("PARACHUTE_STATE_FUZZ_CASES")
            .map(|v| v.parse().expect("a number"))
            .unwrap_or(20_000);
        let api = api3("Parachute");
        let seeds = seeds(&api);
        let vrs = reals();
        let mut rng = Rng(0x2545_f491_4f6c_dd1d);
        let mut n = Counts::default();
        for _ in 0..cases {
            let seed = &seeds[rng.below(seeds.len())];
            let mut payload = bytes::unframe(GUID, seed).unwrap().to_vec();
            let f = fields(&payload);
            for _ in 0..1 + rng.below(3) {
                mutate(&mut payload, f[rng.below(f.len())], &mut rng);
            }
            let data = bytes::frame(GUID, &payload);
            n.cases += 1;
            for me in [true, false] {
                run_case(&api, &data, me, &vrs, &mut n);
            }
        }
        eprintln!("FMI 3.0 state fuzz: {n:?}");
        assert_eq!(n.accepted + n.refused, 2 * cases);
        assert!(n.refused >= cases, "{n:?}");
        assert!(n.accepted >= cases / 10, "{n:?}");
        assert!(n.compared >= cases / 50, "{n:?}");
    }
}
