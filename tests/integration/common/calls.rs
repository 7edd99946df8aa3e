//! Every fmi2 function that takes an instance, called with plausible arguments through the
//! FMU's exports (in-process), for the state-table and fuzz tests. Unsafe by nature: each call
//! passes live buffers of the lengths it states.

use parachute::fmi2::abi::EventInfoC;
use parachute::fmi2::state::Func;
use parachute::model::fmi2 as e;
use parachute::model_description::vr;
use std::ffi::{c_char, c_int, c_void};
use std::ptr;

/// An instance function with the arguments that matter.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Call {
    SetDebugLogging(bool),
    SetupExperiment {
        tol: Option<f64>,
        start: f64,
        stop: Option<f64>,
    },
    EnterInitializationMode,
    ExitInitializationMode,
    Terminate,
    Reset,
    GetReal(u32),
    GetInteger(u32),
    GetBoolean(u32),
    GetString,
    SetReal(u32, f64),
    SetInteger(u32, i32),
    SetBoolean(u32, bool),
    SetString,
    /// Get a new FMU state, set it back, serialize it, deserialize it and free both. Returns
    /// -1 (no fmi2Status) if getting the state succeeded but a later step failed.
    FmuStateRoundTrip,
    GetDirectionalDerivative(u32, u32),
    SetRealInputDerivatives,
    GetRealOutputDerivatives(u32, i32),
    DoStep(f64),
    CancelStep,
    GetStatus,
    GetRealStatus,
    GetIntegerStatus,
    GetBooleanStatus,
    GetStringStatus,
    EnterEventMode,
    NewDiscreteStates,
    EnterContinuousTimeMode,
    CompletedIntegratorStep,
    SetTime(f64),
    SetContinuousStates(f64, f64),
    GetDerivatives,
    GetEventIndicators,
    GetContinuousStates,
    GetNominalsOfContinuousStates,
}

/// The FMU's current time, read back through GetRealStatus(fmi2LastSuccessfulTime); CS only.
pub fn last_time(c: *mut c_void) -> f64 {
    let mut t = f64::NAN;
    // SAFETY: `c` is a live instance; one output.
    unsafe { e::fmi2GetRealStatus(c, 2, &mut t) };
    t
}

impl Call {
    /// Calls the function on instance `c` (which may be NULL); returns the status.
    pub fn run(self, c: *mut c_void) -> c_int {
        // SAFETY: every pointer passed is a live local of the stated length, or NULL with a
        // length of 0; `c` is a live instance or NULL.
        unsafe {
            match self {
                Call::SetDebugLogging(on) => e::fmi2SetDebugLogging(c, on as c_int, 0, ptr::null()),
                Call::SetupExperiment { tol, start, stop } => e::fmi2SetupExperiment(
                    c,
                    tol.is_some() as c_int,
                    tol.unwrap_or(0.0),
                    start,
                    stop.is_some() as c_int,
                    stop.unwrap_or(0.0),
                ),
                Call::EnterInitializationMode => e::fmi2EnterInitializationMode(c),
                Call::ExitInitializationMode => e::fmi2ExitInitializationMode(c),
                Call::Terminate => e::fmi2Terminate(c),
                Call::Reset => e::fmi2Reset(c),
                Call::GetReal(r) => {
                    let mut v = 0.0;
                    e::fmi2GetReal(c, &r, 1, &mut v)
                }
                Call::GetInteger(r) => {
                    let mut v = 0;
                    e::fmi2GetInteger(c, &r, 1, &mut v)
                }
                Call::GetBoolean(r) => {
                    let mut v = 0;
                    e::fmi2GetBoolean(c, &r, 1, &mut v)
                }
                Call::GetString => e::fmi2GetString(c, ptr::null(), 0, ptr::null_mut()),
                Call::SetReal(r, v) => e::fmi2SetReal(c, &r, 1, &v),
                Call::SetInteger(r, v) => e::fmi2SetInteger(c, &r, 1, &v),
                Call::SetBoolean(r, v) => e::fmi2SetBoolean(c, &r, 1, &(v as c_int)),
                Call::SetString => e::fmi2SetString(c, ptr::null(), 0, ptr::null()),
                Call::FmuStateRoundTrip => {
                    let mut s: *mut c_void = ptr::null_mut();
                    let st = e::fmi2GetFMUstate(c, &mut s);
                    if st != 0 {
                        return st;
                    }
                    let mut size = 0usize;
                    let mut st = e::fmi2SetFMUstate(c, s)
                        .max(e::fmi2SerializedFMUstateSize(c, s, &mut size));
                    let mut buf = vec![0 as c_char; size];
                    st = st.max(e::fmi2SerializeFMUstate(c, s, buf.as_mut_ptr(), size));
                    let mut s2: *mut c_void = ptr::null_mut();
                    st = st.max(e::fmi2DeSerializeFMUstate(c, buf.as_ptr(), size, &mut s2));
                    st = st.max(e::fmi2FreeFMUstate(c, &mut s));
                    if !s2.is_null() {
                        st = st.max(e::fmi2SetFMUstate(c, s2));
                        st = st.max(e::fmi2FreeFMUstate(c, &mut s2));
                    }
                    if st == 0 {
                        0
                    } else {
                        -1
                    }
                }
                Call::GetDirectionalDerivative(u, k) => {
                    let mut out = 0.0;
                    e::fmi2GetDirectionalDerivative(c, &u, 1, &k, 1, &1.0, &mut out)
                }
                Call::SetRealInputDerivatives => {
                    e::fmi2SetRealInputDerivatives(c, ptr::null(), 0, ptr::null(), ptr::null())
                }
                Call::GetRealOutputDerivatives(r, order) => {
                    let mut v = 0.0;
                    e::fmi2GetRealOutputDerivatives(c, &r, 1, &order, &mut v)
                }
                Call::DoStep(h) => {
                    let t = if c.is_null() { 0.0 } else { last_time(c) };
                    e::fmi2DoStep(c, if t.is_nan() { 0.0 } else { t }, h, 1)
                }
                Call::CancelStep => e::fmi2CancelStep(c),
                Call::GetStatus => {
                    let mut s = 0;
                    e::fmi2GetStatus(c, 0, &mut s)
                }
                Call::GetRealStatus => {
                    let mut v = 0.0;
                    e::fmi2GetRealStatus(c, 2, &mut v)
                }
                Call::GetIntegerStatus => {
                    let mut v = 0;
                    e::fmi2GetIntegerStatus(c, 0, &mut v)
                }
                Call::GetBooleanStatus => {
                    let mut v = 0;
                    e::fmi2GetBooleanStatus(c, 3, &mut v)
                }
                Call::GetStringStatus => {
                    let mut v: *const c_char = ptr::null();
                    e::fmi2GetStringStatus(c, 0, &mut v)
                }
                Call::EnterEventMode => e::fmi2EnterEventMode(c),
                Call::NewDiscreteStates => {
                    let mut info = EventInfoC::default();
                    e::fmi2NewDiscreteStates(c, &mut info)
                }
                Call::EnterContinuousTimeMode => e::fmi2EnterContinuousTimeMode(c),
                Call::CompletedIntegratorStep => {
                    let (mut a, mut b) = (0, 0);
                    e::fmi2CompletedIntegratorStep(c, 1, &mut a, &mut b)
                }
                Call::SetTime(t) => e::fmi2SetTime(c, t),
                Call::SetContinuousStates(v, x) => {
                    e::fmi2SetContinuousStates(c, [v, x].as_ptr(), 2)
                }
                Call::GetDerivatives => {
                    let mut d = [0.0; 2];
                    e::fmi2GetDerivatives(c, d.as_mut_ptr(), 2)
                }
                Call::GetEventIndicators => {
                    let mut z = [0.0; 2];
                    e::fmi2GetEventIndicators(c, z.as_mut_ptr(), 2)
                }
                Call::GetContinuousStates => {
                    let mut x = [0.0; 2];
                    e::fmi2GetContinuousStates(c, x.as_mut_ptr(), 2)
                }
                Call::GetNominalsOfContinuousStates => {
                    let mut x = [0.0; 2];
                    e::fmi2GetNominalsOfContinuousStates(c, x.as_mut_ptr(), 2)
                }
            }
        }
    }

    /// One plausible call (valid arguments) of the function, for the state tables; None for
    /// the functions those tables leave out (creation, destruction, logging, Reset and the
    /// FMU-state functions, which the round trip stands for). An exhaustive match over the
    /// layer's one table of functions, so a function added there must be answered here.
    pub fn plausible(f: Func) -> Option<Call> {
        Some(match f {
            Func::SetupExperiment => Call::SetupExperiment {
                tol: None,
                start: 0.0,
                stop: None,
            },
            Func::EnterInitializationMode => Call::EnterInitializationMode,
            Func::ExitInitializationMode => Call::ExitInitializationMode,
            Func::Terminate => Call::Terminate,
            Func::GetReal => Call::GetReal(vr::V),
            Func::GetInteger => Call::GetInteger(vr::canopy),
            Func::GetBoolean => Call::GetBoolean(vr::steady),
            Func::GetString => Call::GetString,
            Func::SetReal => Call::SetReal(vr::m, 100.0),
            Func::SetInteger => Call::SetInteger(vr::canopy, 3),
            Func::SetBoolean => Call::SetBoolean(vr::use_D0, false),
            Func::SetString => Call::SetString,
            Func::GetFMUstate => Call::FmuStateRoundTrip,
            Func::GetDirectionalDerivative => Call::GetDirectionalDerivative(vr::F_D, vr::V),
            Func::SetRealInputDerivatives => Call::SetRealInputDerivatives,
            Func::GetRealOutputDerivatives => Call::GetRealOutputDerivatives(vr::V, 1),
            Func::DoStep => Call::DoStep(0.01),
            Func::CancelStep => Call::CancelStep,
            Func::GetStatus => Call::GetStatus,
            Func::GetRealStatus => Call::GetRealStatus,
            Func::GetIntegerStatus => Call::GetIntegerStatus,
            Func::GetBooleanStatus => Call::GetBooleanStatus,
            Func::GetStringStatus => Call::GetStringStatus,
            Func::EnterEventMode => Call::EnterEventMode,
            Func::NewDiscreteStates => Call::NewDiscreteStates,
            Func::EnterContinuousTimeMode => Call::EnterContinuousTimeMode,
            Func::CompletedIntegratorStep => Call::CompletedIntegratorStep,
            Func::SetTime => Call::SetTime(0.0),
            Func::SetContinuousStates => Call::SetContinuousStates(100.0, 0.0),
            Func::GetDerivatives => Call::GetDerivatives,
            Func::GetEventIndicators => Call::GetEventIndicators,
            Func::GetContinuousStates => Call::GetContinuousStates,
            Func::GetNominalsOfContinuousStates => Call::GetNominalsOfContinuousStates,
            Func::SetDebugLogging
            | Func::FreeInstance
            | Func::Reset
            | Func::SetFMUstate
            | Func::FreeFMUstate
            | Func::SerializedFMUstateSize
            | Func::SerializeFMUstate
            | Func::DeSerializeFMUstate => return None,
        })
    }

    /// [`Call::plausible`] of every function, with its C name.
    pub fn every() -> Vec<(&'static str, Call)> {
        Func::ALL
            .iter()
            .filter_map(|f| Some((f.name(), Call::plausible(*f)?)))
            .collect()
    }
}

/// The serialized bytes of a new FMU state of `c` (got, sized, serialized and freed).
pub fn serialize(c: *mut c_void) -> Vec<u8> {
    let mut s: *mut c_void = ptr::null_mut();
    let mut n = 0;
    // SAFETY: `c` is live; `buf` has the size the FMU reported.
    unsafe {
        assert_eq!(e::fmi2GetFMUstate(c, &mut s), 0);
        assert_eq!(e::fmi2SerializedFMUstateSize(c, s, &mut n), 0);
        let mut buf = vec![0u8; n];
        assert_eq!(
            e::fmi2SerializeFMUstate(c, s, buf.as_mut_ptr().cast(), n),
            0
        );
        assert_eq!(e::fmi2FreeFMUstate(c, &mut s), 0);
        buf
    }
}
