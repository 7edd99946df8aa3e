//! Every fmi3 function that takes an instance, called through a model's FMI 3.0 exports
//! (any [`Subject`]) with one value reference and one value that a test chooses, for the
//! state-table, misuse and fuzz tests. An exhaustive match over the layer's table of
//! functions, so a function added there must be answered here. Unsafe by nature: each call
//! passes live buffers of the lengths it states.

use crate::common::subject::Subject;
use parachute::fmi::vars::{Causality, VarType};
use parachute::fmi3::state::Func;
use std::ffi::{c_int, c_void};
use std::ptr;

/// A call of one function: the value reference and the value it passes where it passes one
/// (a step size for fmi3DoStep, a time for fmi3SetTime).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Call3 {
    pub func: Func,
    pub vr: u32,
    pub x: f64,
}

/// The FMU's time, read as the independent variable (NaN where the getter is refused).
pub fn time_of(s: &Subject, c: *mut c_void) -> f64 {
    let Some(vr) = s.description.independent else {
        return f64::NAN;
    };
    let mut t = f64::NAN;
    // SAFETY: `c` is a live instance of `s` or NULL; one value reference, one output.
    let st = unsafe { (s.api3.get_float64)(c, &vr, 1, &mut t, 1) };
    if st == 0 {
        t
    } else {
        f64::NAN
    }
}

/// Gets a new FMU state, sets it back, serializes, deserializes, sets and frees both: the
/// worst status of the chain (the first call's if it fails).
///
/// # Safety
/// `c` is NULL or a live instance of `s`.
unsafe fn state_round_trip(s: &Subject, c: *mut c_void) -> c_int {
    let e = &s.api3;
    let mut h: *mut c_void = ptr::null_mut();
    // SAFETY: forwarded contract; the handles and `size` are live locals, `buf` has `size`
    // bytes.
    unsafe {
        let st = (e.get_fmu_state)(c, &mut h);
        if st != 0 {
            return st;
        }
        let mut size = 0usize;
        let mut st = (e.set_fmu_state)(c, h).max((e.serialized_fmu_state_size)(c, h, &mut size));
        let mut buf = vec![0u8; size];
        st = st.max((e.serialize_fmu_state)(c, h, buf.as_mut_ptr(), size));
        let mut h2: *mut c_void = ptr::null_mut();
        st = st.max((e.deserialize_fmu_state)(c, buf.as_ptr(), size, &mut h2));
        st = st.max((e.free_fmu_state)(c, &mut h));
        if !h2.is_null() {
            st = st.max((e.set_fmu_state)(c, h2));
            st = st.max((e.free_fmu_state)(c, &mut h2));
        }
        st
    }
}

/// The serialized bytes of `c`'s FMU state now (None if `c` refuses to give one); Err names
/// the call that failed after it gave one.
///
/// # Safety
/// `c` is a live instance of `s`.
unsafe fn state_bytes(s: &Subject, c: *mut c_void) -> Result<Option<Vec<u8>>, String> {
    let e = &s.api3;
    let (mut h, mut n): (*mut c_void, usize) = (ptr::null_mut(), 0);
    let check = |st: c_int, what: &str| match st {
        0 => Ok(()),
        _ => Err(format!("{what}: status {st}")),
    };
    // SAFETY: forwarded contract; the handle and size are live locals, `buf` has `n` bytes.
    unsafe {
        if (e.get_fmu_state)(c, &mut h) != 0 {
            return Ok(None);
        }
        check(
            (e.serialized_fmu_state_size)(c, h, &mut n),
            "fmi3SerializedFMUStateSize",
        )?;
        let mut buf = vec![0u8; n];
        check(
            (e.serialize_fmu_state)(c, h, buf.as_mut_ptr(), n),
            "fmi3SerializeFMUState",
        )?;
        check((e.free_fmu_state)(c, &mut h), "fmi3FreeFMUState")?;
        Ok(Some(buf))
    }
}

/// A state `c` wrote, read back: its bytes deserialized into `mirror` (another instance of
/// `s`, instantiated alike) and set there, where they serialize to the same bytes. Ok(false)
/// if `c` refuses to give a state where it is.
pub fn read_back3(s: &Subject, c: *mut c_void, mirror: *mut c_void) -> Result<bool, String> {
    let e = &s.api3;
    // SAFETY: `c` and `mirror` are live instances of `s`; `bytes` has its length; the
    // handle is a live local.
    unsafe {
        let Some(bytes) = state_bytes(s, c)? else {
            return Ok(false);
        };
        let mut h = ptr::null_mut();
        if (e.deserialize_fmu_state)(mirror, bytes.as_ptr(), bytes.len(), &mut h) != 0 {
            return Err("fmi3DeserializeFMUState refuses the state".into());
        }
        let set = (e.set_fmu_state)(mirror, h);
        let free = (e.free_fmu_state)(mirror, &mut h);
        if (set, free) != (0, 0) {
            return Err(format!("fmi3SetFMUState {set}, fmi3FreeFMUState {free}"));
        }
        match state_bytes(s, mirror)? {
            Some(again) if again == bytes => Ok(true),
            _ => Err("the state read back serializes to other bytes".into()),
        }
    }
}

impl Call3 {
    /// A plausible call of `func` on `s` (valid arguments): the variables of the function's
    /// type that `s` has, a step of 10 ms, the state functions as one round trip.
    pub fn plausible(func: Func, s: &Subject) -> Call3 {
        let integer = s
            .vrs(VarType::Integer)
            .into_iter()
            .find(|vr| {
                s.description
                    .variables
                    .iter()
                    .any(|v| v.vr == *vr && v.declared_type.is_none())
            })
            .unwrap_or(9999);
        let enumeration = s.vr("canopy");
        let switch = s.first(VarType::Boolean, Causality::Parameter);
        let (vr, x) = match func {
            Func::GetFloat64 => (s.progress, 0.0),
            Func::SetFloat64 => s.parameter,
            Func::GetInt32 | Func::SetInt32 => (integer, 3.0),
            Func::GetInt64 | Func::SetInt64 => (enumeration, 3.0),
            Func::GetBoolean | Func::SetBoolean => (switch, 0.0),
            Func::GetDirectionalDerivative | Func::GetAdjointDerivative => {
                s.partial.map_or((s.progress, 0.0), |(u, k)| (u, k as f64))
            }
            Func::GetOutputDerivatives => (s.progress, 1.0),
            Func::DoStep => (0, 0.01),
            Func::SetContinuousStates => (0, 100.0),
            _ => (s.progress, 0.0),
        };
        Call3 { func, vr, x }
    }

    /// [`Call3::plausible`] of every function.
    pub fn every(s: &Subject) -> Vec<Call3> {
        Func::ALL.iter().map(|f| Call3::plausible(*f, s)).collect()
    }

    /// Calls the function on instance `c` (which may be NULL) of `s`; returns the status.
    /// fmi3FreeInstance is not called (it has no status): a status of 0 stands for it.
    pub fn run(self, s: &Subject, c: *mut c_void) -> c_int {
        let e = &s.api3;
        let (vr, x) = (self.vr, self.x);
        let (nx, nz) = (s.description.n_states, s.description.n_event_indicators);
        let mut buf = vec![0.0; nx.max(nz).max(1)];
        let (mut b, mut n, mut u) = ([0u8; 6], 0usize, [0u64; 2]);
        let mut q: c_int = 0;
        let vrp: *const u32 = &vr;
        // SAFETY: every pointer passed is a live local of the stated length, or NULL with a
        // length of 0; `c` is a live instance of `s` or NULL.
        unsafe {
            match self.func {
                Func::FreeInstance => 0,
                Func::SetDebugLogging => (e.set_debug_logging)(c, 0, 0, ptr::null()),
                Func::Reset => (e.reset)(c),
                Func::EnterInitializationMode => {
                    (e.enter_initialization_mode)(c, 0, 0.0, 0.0, 0, 0.0)
                }
                Func::ExitInitializationMode => (e.exit_initialization_mode)(c),
                Func::EnterEventMode => (e.enter_event_mode)(c),
                Func::Terminate => (e.terminate)(c),
                Func::GetFloat32 => (e.get_float32)(c, ptr::null(), 0, ptr::null_mut(), 0),
                Func::GetFloat64 => (e.get_float64)(c, vrp, 1, buf.as_mut_ptr(), 1),
                Func::GetInt8 => (e.get_int8)(c, ptr::null(), 0, ptr::null_mut(), 0),
                Func::GetUInt8 => (e.get_uint8)(c, ptr::null(), 0, ptr::null_mut(), 0),
                Func::GetInt16 => (e.get_int16)(c, ptr::null(), 0, ptr::null_mut(), 0),
                Func::GetUInt16 => (e.get_uint16)(c, ptr::null(), 0, ptr::null_mut(), 0),
                Func::GetInt32 => {
                    let mut v = 0;
                    (e.get_int32)(c, vrp, 1, &mut v, 1)
                }
                Func::GetUInt32 => (e.get_uint32)(c, ptr::null(), 0, ptr::null_mut(), 0),
                Func::GetInt64 => {
                    let mut v = 0;
                    (e.get_int64)(c, vrp, 1, &mut v, 1)
                }
                Func::GetUInt64 => (e.get_uint64)(c, ptr::null(), 0, ptr::null_mut(), 0),
                Func::GetBoolean => (e.get_boolean)(c, vrp, 1, b.as_mut_ptr(), 1),
                Func::GetString => (e.get_string)(c, ptr::null(), 0, ptr::null_mut(), 0),
                Func::GetBinary => {
                    (e.get_binary)(c, ptr::null(), 0, ptr::null_mut(), ptr::null_mut(), 0)
                }
                Func::GetClock => (e.get_clock)(c, ptr::null(), 0, ptr::null_mut()),
                Func::SetFloat32 => (e.set_float32)(c, ptr::null(), 0, ptr::null(), 0),
                Func::SetFloat64 => (e.set_float64)(c, vrp, 1, &x, 1),
                Func::SetInt8 => (e.set_int8)(c, ptr::null(), 0, ptr::null(), 0),
                Func::SetUInt8 => (e.set_uint8)(c, ptr::null(), 0, ptr::null(), 0),
                Func::SetInt16 => (e.set_int16)(c, ptr::null(), 0, ptr::null(), 0),
                Func::SetUInt16 => (e.set_uint16)(c, ptr::null(), 0, ptr::null(), 0),
                Func::SetInt32 => (e.set_int32)(c, vrp, 1, &(x as i32), 1),
                Func::SetUInt32 => (e.set_uint32)(c, ptr::null(), 0, ptr::null(), 0),
                Func::SetInt64 => (e.set_int64)(c, vrp, 1, &(x as i64), 1),
                Func::SetUInt64 => (e.set_uint64)(c, ptr::null(), 0, ptr::null(), 0),
                Func::SetBoolean => (e.set_boolean)(c, vrp, 1, &u8::from(x != 0.0), 1),
                Func::SetString => (e.set_string)(c, ptr::null(), 0, ptr::null(), 0),
                Func::SetBinary => (e.set_binary)(c, ptr::null(), 0, ptr::null(), ptr::null(), 0),
                Func::SetClock => (e.set_clock)(c, ptr::null(), 0, ptr::null()),
                Func::GetNumberOfVariableDependencies => {
                    (e.get_number_of_variable_dependencies)(c, vr, &mut n)
                }
                Func::GetVariableDependencies => (e.get_variable_dependencies)(
                    c,
                    vr,
                    ptr::null_mut(),
                    ptr::null_mut(),
                    ptr::null_mut(),
                    ptr::null_mut(),
                    0,
                ),
                Func::GetFMUState => state_round_trip(s, c),
                Func::SetFMUState => (e.set_fmu_state)(c, ptr::null_mut()),
                Func::FreeFMUState => (e.free_fmu_state)(c, &mut ptr::null_mut()),
                Func::SerializedFMUStateSize => {
                    (e.serialized_fmu_state_size)(c, ptr::null_mut(), &mut n)
                }
                Func::SerializeFMUState => {
                    (e.serialize_fmu_state)(c, ptr::null_mut(), ptr::null_mut(), 0)
                }
                Func::DeserializeFMUState => {
                    (e.deserialize_fmu_state)(c, ptr::null(), 0, &mut ptr::null_mut())
                }
                Func::GetDirectionalDerivative => {
                    let known = x as u32;
                    let mut out = 0.0;
                    (e.get_directional_derivative)(c, vrp, 1, &known, 1, &1.0, 1, &mut out, 1)
                }
                Func::GetAdjointDerivative => {
                    let known = x as u32;
                    let mut out = 0.0;
                    (e.get_adjoint_derivative)(c, vrp, 1, &known, 1, &1.0, 1, &mut out, 1)
                }
                Func::EnterConfigurationMode => (e.enter_configuration_mode)(c),
                Func::ExitConfigurationMode => (e.exit_configuration_mode)(c),
                Func::GetIntervalDecimal => {
                    (e.get_interval_decimal)(c, ptr::null(), 0, ptr::null_mut(), &mut q)
                }
                Func::GetIntervalFraction => {
                    let [a, r] = &mut u;
                    (e.get_interval_fraction)(c, ptr::null(), 0, a, r, &mut q)
                }
                Func::GetShiftDecimal => (e.get_shift_decimal)(c, ptr::null(), 0, ptr::null_mut()),
                Func::GetShiftFraction => {
                    let [a, r] = &mut u;
                    (e.get_shift_fraction)(c, ptr::null(), 0, a, r)
                }
                Func::SetIntervalDecimal => {
                    (e.set_interval_decimal)(c, ptr::null(), 0, ptr::null())
                }
                Func::SetIntervalFraction => {
                    (e.set_interval_fraction)(c, ptr::null(), 0, ptr::null(), ptr::null())
                }
                Func::SetShiftDecimal => (e.set_shift_decimal)(c, ptr::null(), 0, ptr::null()),
                Func::SetShiftFraction => {
                    (e.set_shift_fraction)(c, ptr::null(), 0, ptr::null(), ptr::null())
                }
                Func::EvaluateDiscreteStates => (e.evaluate_discrete_states)(c),
                Func::UpdateDiscreteStates => {
                    let [b0, b1, b2, b3, b4, _] = &mut b;
                    let mut t = 0.0;
                    (e.update_discrete_states)(c, b0, b1, b2, b3, b4, &mut t)
                }
                Func::EnterContinuousTimeMode => (e.enter_continuous_time_mode)(c),
                Func::CompletedIntegratorStep => {
                    let [b0, b1, ..] = &mut b;
                    (e.completed_integrator_step)(c, 1, b0, b1)
                }
                Func::SetTime => (e.set_time)(c, x),
                Func::SetContinuousStates => {
                    let states: Vec<f64> = [x, 0.0].into_iter().cycle().take(nx).collect();
                    (e.set_continuous_states)(c, states.as_ptr(), nx)
                }
                Func::GetContinuousStateDerivatives => {
                    (e.get_continuous_state_derivatives)(c, buf.as_mut_ptr(), nx)
                }
                Func::GetEventIndicators => (e.get_event_indicators)(c, buf.as_mut_ptr(), nz),
                Func::GetContinuousStates => (e.get_continuous_states)(c, buf.as_mut_ptr(), nx),
                Func::GetNominalsOfContinuousStates => {
                    (e.get_nominals_of_continuous_states)(c, buf.as_mut_ptr(), nx)
                }
                Func::GetNumberOfEventIndicators => (e.get_number_of_event_indicators)(c, &mut n),
                Func::GetNumberOfContinuousStates => (e.get_number_of_continuous_states)(c, &mut n),
                Func::EnterStepMode => (e.enter_step_mode)(c),
                Func::GetOutputDerivatives => {
                    let mut v = 0.0;
                    (e.get_output_derivatives)(c, vrp, 1, &(x as i32), &mut v, 1)
                }
                Func::DoStep => {
                    let t = time_of(s, c);
                    let t = if t.is_nan() { 0.0 } else { t };
                    let [b0, b1, b2, ..] = &mut b;
                    let mut last = 0.0;
                    (e.do_step)(c, t, x, 1, b0, b1, b2, &mut last)
                }
                Func::ActivateModelPartition => (e.activate_model_partition)(c, 0, 0.0),
            }
        }
    }
}
