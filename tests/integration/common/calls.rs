//! Every fmi2 function that takes an instance, called with plausible arguments through a
//! model's exports (in-process, any [`Subject`]), for the state-table, misuse and fuzz tests. Unsafe by nature: each call
//! passes live buffers of the lengths it states.

use crate::common::host::Api;
use crate::common::subject::Subject;
use parachute::fmi::vars::{Causality, VarType};
use parachute::fmi2::abi::EventInfoC;
use parachute::fmi2::state::Func;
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
    /// fmi2SetRealInputDerivatives of order 1 for one value reference.
    SetInputSlope(u32, f64),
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
pub fn last_time(e: &Api, c: *mut c_void) -> f64 {
    let mut t = f64::NAN;
    // SAFETY: `c` is a live instance of the model whose functions `e` are; one output.
    unsafe { (e.get_real_status)(c, 2, &mut t) };
    t
}

/// Gets a new FMU state, sets it back, serializes it, deserializes it and frees both; -1 (no
/// fmi2Status) if getting the state succeeded but a later step failed.
///
/// # Safety
/// `c` is NULL or a live instance of the model whose functions `e` are.
unsafe fn state_round_trip(e: &Api, c: *mut c_void) -> c_int {
    let mut s: *mut c_void = ptr::null_mut();
    // SAFETY: forwarded contract; the handles and `size` are live locals, `buf` has `size`
    // bytes.
    unsafe {
        let st = (e.get_fmu_state)(c, &mut s);
        if st != 0 {
            return st;
        }
        let mut size = 0usize;
        let mut st = (e.set_fmu_state)(c, s).max((e.serialized_fmu_state_size)(c, s, &mut size));
        let mut buf = vec![0 as c_char; size];
        st = st.max((e.serialize_fmu_state)(c, s, buf.as_mut_ptr(), size));
        let mut s2: *mut c_void = ptr::null_mut();
        st = st.max((e.deserialize_fmu_state)(c, buf.as_ptr(), size, &mut s2));
        st = st.max((e.free_fmu_state)(c, &mut s));
        if !s2.is_null() {
            st = st.max((e.set_fmu_state)(c, s2));
            st = st.max((e.free_fmu_state)(c, &mut s2));
        }
        if st == 0 {
            0
        } else {
            -1
        }
    }
}

impl Call {
    /// Calls the function on instance `c` (which may be NULL) of `s`; returns the status.
    /// The state arrays have the model's lengths.
    pub fn run(self, s: &Subject, c: *mut c_void) -> c_int {
        let e = &s.api;
        let (nx, nz) = (s.description.n_states, s.description.n_event_indicators);
        let mut buf = vec![0.0; nx.max(nz).max(1)];
        // SAFETY: every pointer passed is a live local of the stated length, or NULL with a
        // length of 0; `c` is a live instance of `s` or NULL.
        unsafe {
            match self {
                Call::SetDebugLogging(on) => (e.set_debug_logging)(c, on as c_int, 0, ptr::null()),
                Call::SetupExperiment { tol, start, stop } => (e.setup_experiment)(
                    c,
                    tol.is_some() as c_int,
                    tol.unwrap_or(0.0),
                    start,
                    stop.is_some() as c_int,
                    stop.unwrap_or(0.0),
                ),
                Call::EnterInitializationMode => (e.enter_initialization_mode)(c),
                Call::ExitInitializationMode => (e.exit_initialization_mode)(c),
                Call::Terminate => (e.terminate)(c),
                Call::Reset => (e.reset)(c),
                Call::GetReal(r) => (e.get_real)(c, &r, 1, buf.as_mut_ptr().cast()),
                Call::GetInteger(r) => {
                    let mut v = 0;
                    (e.get_integer)(c, &r, 1, &mut v)
                }
                Call::GetBoolean(r) => {
                    let mut v = 0;
                    (e.get_boolean)(c, &r, 1, &mut v)
                }
                Call::GetString => (e.get_string)(c, ptr::null(), 0, ptr::null_mut()),
                Call::SetReal(r, v) => (e.set_real)(c, &r, 1, &v),
                Call::SetInteger(r, v) => (e.set_integer)(c, &r, 1, &v),
                Call::SetBoolean(r, v) => (e.set_boolean)(c, &r, 1, &(v as c_int)),
                Call::SetString => (e.set_string)(c, ptr::null(), 0, ptr::null()),
                Call::FmuStateRoundTrip => state_round_trip(e, c),
                Call::GetDirectionalDerivative(u, k) => {
                    let mut out = 0.0;
                    (e.get_directional_derivative)(c, &u, 1, &k, 1, &1.0, &mut out)
                }
                Call::SetRealInputDerivatives => {
                    (e.set_real_input_derivatives)(c, ptr::null(), 0, ptr::null(), ptr::null())
                }
                Call::SetInputSlope(r, slope) => {
                    (e.set_real_input_derivatives)(c, &r, 1, &1, &slope)
                }
                Call::GetRealOutputDerivatives(r, order) => {
                    let mut v = 0.0;
                    (e.get_real_output_derivatives)(c, &r, 1, &order, &mut v)
                }
                Call::DoStep(h) => {
                    let t = if c.is_null() { 0.0 } else { last_time(e, c) };
                    (e.do_step)(c, if t.is_nan() { 0.0 } else { t }, h, 1)
                }
                Call::CancelStep => (e.cancel_step)(c),
                Call::GetStatus => {
                    let mut v = 0;
                    (e.get_status)(c, 0, &mut v)
                }
                Call::GetRealStatus => (e.get_real_status)(c, 2, buf.as_mut_ptr().cast()),
                Call::GetIntegerStatus => {
                    let mut v = 0;
                    (e.get_integer_status)(c, 0, &mut v)
                }
                Call::GetBooleanStatus => {
                    let mut v = 0;
                    (e.get_boolean_status)(c, 3, &mut v)
                }
                Call::GetStringStatus => {
                    let mut v: *const c_char = ptr::null();
                    (e.get_string_status)(c, 0, &mut v)
                }
                Call::EnterEventMode => (e.enter_event_mode)(c),
                Call::NewDiscreteStates => {
                    let mut info = EventInfoC::default();
                    (e.new_discrete_states)(c, &mut info)
                }
                Call::EnterContinuousTimeMode => (e.enter_continuous_time_mode)(c),
                Call::CompletedIntegratorStep => {
                    let (mut a, mut b) = (0, 0);
                    (e.completed_integrator_step)(c, 1, &mut a, &mut b)
                }
                Call::SetTime(t) => (e.set_time)(c, t),
                Call::SetContinuousStates(v, x) => {
                    let states: Vec<f64> = [v, x].into_iter().cycle().take(nx).collect();
                    (e.set_continuous_states)(c, states.as_ptr(), nx)
                }
                Call::GetDerivatives => (e.get_derivatives)(c, buf.as_mut_ptr(), nx),
                Call::GetEventIndicators => (e.get_event_indicators)(c, buf.as_mut_ptr(), nz),
                Call::GetContinuousStates => (e.get_continuous_states)(c, buf.as_mut_ptr(), nx),
                Call::GetNominalsOfContinuousStates => {
                    (e.get_nominals_of_continuous_states)(c, buf.as_mut_ptr(), nx)
                }
            }
        }
    }

    /// One plausible call (valid arguments) of the function, for the state tables; None for
    /// the functions those tables leave out (creation, destruction, logging, Reset and the
    /// FMU-state functions, which the round trip stands for). An exhaustive match over the
    /// layer's one table of functions, so a function added there must be answered here.
    pub fn plausible(f: Func, s: &Subject) -> Option<Call> {
        let integer = s.first(VarType::Integer, Causality::Parameter);
        let switch = s.first(VarType::Boolean, Causality::Parameter);
        Some(match f {
            Func::SetupExperiment => Call::SetupExperiment {
                tol: None,
                start: 0.0,
                stop: None,
            },
            Func::EnterInitializationMode => Call::EnterInitializationMode,
            Func::ExitInitializationMode => Call::ExitInitializationMode,
            Func::Terminate => Call::Terminate,
            Func::GetReal => Call::GetReal(s.progress),
            Func::GetInteger => Call::GetInteger(integer),
            Func::GetBoolean => Call::GetBoolean(switch),
            Func::GetString => Call::GetString,
            Func::SetReal => Call::SetReal(s.parameter.0, s.parameter.1),
            Func::SetInteger => Call::SetInteger(integer, 3),
            Func::SetBoolean => Call::SetBoolean(switch, false),
            Func::SetString => Call::SetString,
            Func::GetFMUstate => Call::FmuStateRoundTrip,
            Func::GetDirectionalDerivative => {
                let (u, k) = s.partial.unwrap_or((s.progress, s.parameter.0));
                Call::GetDirectionalDerivative(u, k)
            }
            Func::SetRealInputDerivatives => Call::SetRealInputDerivatives,
            Func::GetRealOutputDerivatives => Call::GetRealOutputDerivatives(s.progress, 1),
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
    pub fn every(s: &Subject) -> Vec<(&'static str, Call)> {
        Func::ALL
            .iter()
            .filter_map(|f| Some((f.name(), Call::plausible(*f, s)?)))
            .collect()
    }
}

/// The serialized bytes of a new FMU state of `c` (got, sized, serialized and freed).
pub fn serialize(e: &Api, c: *mut c_void) -> Vec<u8> {
    let mut s: *mut c_void = ptr::null_mut();
    let mut n = 0;
    // SAFETY: `c` is a live instance of the model whose functions `e` are; `buf` has the
    // size the FMU reported.
    unsafe {
        assert_eq!((e.get_fmu_state)(c, &mut s), 0);
        assert_eq!((e.serialized_fmu_state_size)(c, s, &mut n), 0);
        let mut buf = vec![0u8; n];
        assert_eq!((e.serialize_fmu_state)(c, s, buf.as_mut_ptr().cast(), n), 0);
        assert_eq!((e.free_fmu_state)(c, &mut s), 0);
        buf
    }
}

/// A state `c` wrote, read back: `c`'s FMU state now, got, serialized, deserialized into
/// `mirror` (another instance of the same model and interface) and set there, where it
/// serializes to the same bytes. Ok(false) if `c` refuses to give a state where it is
/// (nothing to read back); Err names the first call that failed after it gave one.
pub fn read_back(e: &Api, c: *mut c_void, mirror: *mut c_void) -> Result<bool, String> {
    let (mut s, mut s2, mut n): (*mut c_void, *mut c_void, usize) =
        (ptr::null_mut(), ptr::null_mut(), 0);
    // SAFETY: `c` and `mirror` are live instances of the model whose functions `e` are; the
    // handles and size are live locals; `buf` has the size the FMU reported.
    unsafe {
        if (e.get_fmu_state)(c, &mut s) != 0 {
            return Ok(false);
        }
        let check = |st: i32, what: &str| {
            if st == 0 {
                Ok(())
            } else {
                Err(format!("{what}: status {st}"))
            }
        };
        check(
            (e.serialized_fmu_state_size)(c, s, &mut n),
            "fmi2SerializedFMUstateSize",
        )?;
        let mut buf = vec![0u8; n];
        check(
            (e.serialize_fmu_state)(c, s, buf.as_mut_ptr().cast(), n),
            "fmi2SerializeFMUstate",
        )?;
        check((e.free_fmu_state)(c, &mut s), "fmi2FreeFMUstate")?;
        check(
            (e.deserialize_fmu_state)(mirror, buf.as_ptr().cast(), n, &mut s2),
            "fmi2DeSerializeFMUstate",
        )?;
        let set = (e.set_fmu_state)(mirror, s2);
        check(
            (e.free_fmu_state)(mirror, &mut s2),
            "fmi2FreeFMUstate (mirror)",
        )?;
        check(set, "fmi2SetFMUstate (mirror)")?;
    }
    Ok(true)
}
