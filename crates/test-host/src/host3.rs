//! A minimal FMI 3.0 host for Rust tests: every fmi3 function as a pointer, from this
//! crate's in-process exports or from a shared library (dlopen), and one instance type that
//! frees itself. Calling C function pointers is unsafe by nature; each call states why it is
//! sound.
#![allow(dead_code)]

pub use fmi_layer::fmi3::abi::LogMessageFn;
/// fmi3Boolean, fmi3Instance, fmi3String, fmi3Status and `const fmi3ValueReference*`.
pub type B = fmi_layer::fmi3::abi::Fmi3Boolean;
pub type I = fmi_layer::fmi3::abi::Fmi3Instance;
pub type S = fmi_layer::fmi3::abi::Fmi3String;
use std::ffi::{c_int, c_void, CStr, CString};

pub type St = c_int;
pub type Vr = *const u32;

thread_local! {
    /// What the FMU logged on this thread: (status, category, message).
    static LOG: std::cell::RefCell<Vec<(c_int, String, String)>> =
        const { std::cell::RefCell::new(Vec::new()) };
}

/// Takes the (status, message) pairs logged on this thread so far.
pub fn take_log() -> Vec<(c_int, String)> {
    LOG.with(|l| std::mem::take(&mut *l.borrow_mut()))
        .into_iter()
        .map(|(s, _, m)| (s, m))
        .collect()
}

/// The text of a C string the FMU passed ("<NULL>" for none).
fn text(p: S) -> String {
    if p.is_null() {
        return "<NULL>".into();
    }
    // SAFETY: the FMU passes NUL-terminated strings valid for the call.
    unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned()
}

/// fmi3LogMessageCallback: records what the FMU logs.
///
/// # Safety
/// `category` and `message` are NULL or NUL-terminated strings valid for the call.
pub unsafe extern "C" fn logger(_env: *mut c_void, status: c_int, category: S, message: S) {
    LOG.with(|l| l.borrow_mut().push((status, text(category), text(message))));
}

pub const LOGGER: LogMessageFn = logger;

/// Declares [`Api3`] from [`fmi3_functions!`]'s list, and its constructor from a library.
macro_rules! api3 {
    ([] $($field:ident: $name:ident: $ty:ty;)*) => {
        /// Every fmi3 function of one model.
        pub struct Api3 {
            /// The instantiation token of the model the functions belong to.
            pub token: &'static str,
            $(pub $field: $ty,)*
        }

        impl Api3 {
            /// The exports of a shared library of the model with `token`, which must outlive
            /// the Api3.
            pub fn load(lib: &libloading::Library, token: &'static str) -> Api3 {
                Api3 {
                    token,
                    $($field: {
                        // SAFETY: the symbol is the FMU's export of that name, whose C
                        // signature is the standard's, which the field type spells out.
                        *unsafe { lib.get::<$ty>(concat!(stringify!($name), "\0").as_bytes()) }
                            .unwrap_or_else(|e| panic!("{}: {e}", stringify!($name)))
                    },)*
                }
            }
        }
    };
}

/// Calls `$m! { [$args] field: C name: type; ... }` with every fmi3 function: the one list of
/// them, from which [`Api3`] and an in-process Api3 (see the crate documentation) are built.
/// Its types are this module's short names ([`S`], [`B`], [`I`], [`St`], [`Vr`],
/// [`LogMessageFn`]) and `c_void`, which the invoking module imports.
#[macro_export]
macro_rules! fmi3_functions {
    ($m:ident $(, $arg:tt)*) => {
        $m! { [$($arg)*]
        instantiate_me: fmi3InstantiateModelExchange:
            unsafe extern "C" fn(S, S, S, B, B, *mut c_void, Option<LogMessageFn>) -> I;
        instantiate_cs: fmi3InstantiateCoSimulation: unsafe extern "C" fn(
            S, S, S, B, B, B, B, Vr, usize, *mut c_void, Option<LogMessageFn>, *const c_void,
        ) -> I;
        instantiate_se: fmi3InstantiateScheduledExecution: unsafe extern "C" fn(
            S, S, S, B, B, *mut c_void, Option<LogMessageFn>, *const c_void, *const c_void,
            *const c_void,
        ) -> I;
        free_instance: fmi3FreeInstance: unsafe extern "C" fn(I);
        set_debug_logging: fmi3SetDebugLogging: unsafe extern "C" fn(I, B, usize, *const S) -> St;
        enter_initialization_mode: fmi3EnterInitializationMode:
            unsafe extern "C" fn(I, B, f64, f64, B, f64) -> St;
        exit_initialization_mode: fmi3ExitInitializationMode: unsafe extern "C" fn(I) -> St;
        enter_event_mode: fmi3EnterEventMode: unsafe extern "C" fn(I) -> St;
        terminate: fmi3Terminate: unsafe extern "C" fn(I) -> St;
        reset: fmi3Reset: unsafe extern "C" fn(I) -> St;
        get_float32: fmi3GetFloat32: unsafe extern "C" fn(I, Vr, usize, *mut f32, usize) -> St;
        get_float64: fmi3GetFloat64: unsafe extern "C" fn(I, Vr, usize, *mut f64, usize) -> St;
        get_int8: fmi3GetInt8: unsafe extern "C" fn(I, Vr, usize, *mut i8, usize) -> St;
        get_uint8: fmi3GetUInt8: unsafe extern "C" fn(I, Vr, usize, *mut u8, usize) -> St;
        get_int16: fmi3GetInt16: unsafe extern "C" fn(I, Vr, usize, *mut i16, usize) -> St;
        get_uint16: fmi3GetUInt16: unsafe extern "C" fn(I, Vr, usize, *mut u16, usize) -> St;
        get_int32: fmi3GetInt32: unsafe extern "C" fn(I, Vr, usize, *mut i32, usize) -> St;
        get_uint32: fmi3GetUInt32: unsafe extern "C" fn(I, Vr, usize, *mut u32, usize) -> St;
        get_int64: fmi3GetInt64: unsafe extern "C" fn(I, Vr, usize, *mut i64, usize) -> St;
        get_uint64: fmi3GetUInt64: unsafe extern "C" fn(I, Vr, usize, *mut u64, usize) -> St;
        get_boolean: fmi3GetBoolean: unsafe extern "C" fn(I, Vr, usize, *mut B, usize) -> St;
        get_string: fmi3GetString: unsafe extern "C" fn(I, Vr, usize, *mut S, usize) -> St;
        get_binary: fmi3GetBinary:
            unsafe extern "C" fn(I, Vr, usize, *mut usize, *mut *const u8, usize) -> St;
        get_clock: fmi3GetClock: unsafe extern "C" fn(I, Vr, usize, *mut B) -> St;
        set_float32: fmi3SetFloat32: unsafe extern "C" fn(I, Vr, usize, *const f32, usize) -> St;
        set_float64: fmi3SetFloat64: unsafe extern "C" fn(I, Vr, usize, *const f64, usize) -> St;
        set_int8: fmi3SetInt8: unsafe extern "C" fn(I, Vr, usize, *const i8, usize) -> St;
        set_uint8: fmi3SetUInt8: unsafe extern "C" fn(I, Vr, usize, *const u8, usize) -> St;
        set_int16: fmi3SetInt16: unsafe extern "C" fn(I, Vr, usize, *const i16, usize) -> St;
        set_uint16: fmi3SetUInt16: unsafe extern "C" fn(I, Vr, usize, *const u16, usize) -> St;
        set_int32: fmi3SetInt32: unsafe extern "C" fn(I, Vr, usize, *const i32, usize) -> St;
        set_uint32: fmi3SetUInt32: unsafe extern "C" fn(I, Vr, usize, *const u32, usize) -> St;
        set_int64: fmi3SetInt64: unsafe extern "C" fn(I, Vr, usize, *const i64, usize) -> St;
        set_uint64: fmi3SetUInt64: unsafe extern "C" fn(I, Vr, usize, *const u64, usize) -> St;
        set_boolean: fmi3SetBoolean: unsafe extern "C" fn(I, Vr, usize, *const B, usize) -> St;
        set_string: fmi3SetString: unsafe extern "C" fn(I, Vr, usize, *const S, usize) -> St;
        set_binary: fmi3SetBinary:
            unsafe extern "C" fn(I, Vr, usize, *const usize, *const *const u8, usize) -> St;
        set_clock: fmi3SetClock: unsafe extern "C" fn(I, Vr, usize, *const B) -> St;
        get_number_of_variable_dependencies: fmi3GetNumberOfVariableDependencies:
            unsafe extern "C" fn(I, u32, *mut usize) -> St;
        get_variable_dependencies: fmi3GetVariableDependencies: unsafe extern "C" fn(
            I, u32, *mut usize, *mut u32, *mut usize, *mut c_int, usize,
        ) -> St;
        get_fmu_state: fmi3GetFMUState: unsafe extern "C" fn(I, *mut *mut c_void) -> St;
        set_fmu_state: fmi3SetFMUState: unsafe extern "C" fn(I, *mut c_void) -> St;
        free_fmu_state: fmi3FreeFMUState: unsafe extern "C" fn(I, *mut *mut c_void) -> St;
        serialized_fmu_state_size: fmi3SerializedFMUStateSize:
            unsafe extern "C" fn(I, *mut c_void, *mut usize) -> St;
        serialize_fmu_state: fmi3SerializeFMUState:
            unsafe extern "C" fn(I, *mut c_void, *mut u8, usize) -> St;
        deserialize_fmu_state: fmi3DeserializeFMUState:
            unsafe extern "C" fn(I, *const u8, usize, *mut *mut c_void) -> St;
        get_directional_derivative: fmi3GetDirectionalDerivative: unsafe extern "C" fn(
            I, Vr, usize, Vr, usize, *const f64, usize, *mut f64, usize,
        ) -> St;
        get_adjoint_derivative: fmi3GetAdjointDerivative: unsafe extern "C" fn(
            I, Vr, usize, Vr, usize, *const f64, usize, *mut f64, usize,
        ) -> St;
        enter_configuration_mode: fmi3EnterConfigurationMode: unsafe extern "C" fn(I) -> St;
        exit_configuration_mode: fmi3ExitConfigurationMode: unsafe extern "C" fn(I) -> St;
        get_interval_decimal: fmi3GetIntervalDecimal:
            unsafe extern "C" fn(I, Vr, usize, *mut f64, *mut c_int) -> St;
        get_interval_fraction: fmi3GetIntervalFraction:
            unsafe extern "C" fn(I, Vr, usize, *mut u64, *mut u64, *mut c_int) -> St;
        get_shift_decimal: fmi3GetShiftDecimal: unsafe extern "C" fn(I, Vr, usize, *mut f64) -> St;
        get_shift_fraction: fmi3GetShiftFraction:
            unsafe extern "C" fn(I, Vr, usize, *mut u64, *mut u64) -> St;
        set_interval_decimal: fmi3SetIntervalDecimal:
            unsafe extern "C" fn(I, Vr, usize, *const f64) -> St;
        set_interval_fraction: fmi3SetIntervalFraction:
            unsafe extern "C" fn(I, Vr, usize, *const u64, *const u64) -> St;
        set_shift_decimal: fmi3SetShiftDecimal: unsafe extern "C" fn(I, Vr, usize, *const f64) -> St;
        set_shift_fraction: fmi3SetShiftFraction:
            unsafe extern "C" fn(I, Vr, usize, *const u64, *const u64) -> St;
        evaluate_discrete_states: fmi3EvaluateDiscreteStates: unsafe extern "C" fn(I) -> St;
        update_discrete_states: fmi3UpdateDiscreteStates:
            unsafe extern "C" fn(I, *mut B, *mut B, *mut B, *mut B, *mut B, *mut f64) -> St;
        enter_continuous_time_mode: fmi3EnterContinuousTimeMode: unsafe extern "C" fn(I) -> St;
        completed_integrator_step: fmi3CompletedIntegratorStep:
            unsafe extern "C" fn(I, B, *mut B, *mut B) -> St;
        set_time: fmi3SetTime: unsafe extern "C" fn(I, f64) -> St;
        set_continuous_states: fmi3SetContinuousStates: unsafe extern "C" fn(I, *const f64, usize) -> St;
        get_continuous_state_derivatives: fmi3GetContinuousStateDerivatives:
            unsafe extern "C" fn(I, *mut f64, usize) -> St;
        get_event_indicators: fmi3GetEventIndicators: unsafe extern "C" fn(I, *mut f64, usize) -> St;
        get_continuous_states: fmi3GetContinuousStates: unsafe extern "C" fn(I, *mut f64, usize) -> St;
        get_nominals_of_continuous_states: fmi3GetNominalsOfContinuousStates:
            unsafe extern "C" fn(I, *mut f64, usize) -> St;
        get_number_of_event_indicators: fmi3GetNumberOfEventIndicators:
            unsafe extern "C" fn(I, *mut usize) -> St;
        get_number_of_continuous_states: fmi3GetNumberOfContinuousStates:
            unsafe extern "C" fn(I, *mut usize) -> St;
        enter_step_mode: fmi3EnterStepMode: unsafe extern "C" fn(I) -> St;
        get_output_derivatives: fmi3GetOutputDerivatives:
            unsafe extern "C" fn(I, Vr, usize, *const i32, *mut f64, usize) -> St;
        do_step: fmi3DoStep:
            unsafe extern "C" fn(I, f64, f64, B, *mut B, *mut B, *mut B, *mut f64) -> St;
        activate_model_partition: fmi3ActivateModelPartition: unsafe extern "C" fn(I, u32, f64) -> St;
        }
    };
}

fmi3_functions!(api3);

/// OK, or Warning (the computation goes on, outside the model's validated range).
fn ok(status: c_int, what: &str) {
    assert!(
        status <= 1,
        "{what} returned status {status}: {:?}",
        take_log()
    );
}

/// One FMI 3.0 instance, freed on drop.
pub struct Fmu3<'a> {
    pub api: &'a Api3,
    pub c: I,
    /// A Co-Simulation instance with eventModeUsed (and earlyReturnAllowed).
    pub event_mode: bool,
}

impl<'a> Fmu3<'a> {
    /// A Co-Simulation (`me` false) or Model Exchange instance, logging off, with this
    /// module's logger.
    pub fn new(api: &'a Api3, me: bool) -> Fmu3<'a> {
        Fmu3::instantiate(api, me, false, false)
    }

    /// A Co-Simulation instance with eventModeUsed and earlyReturnAllowed.
    pub fn with_events(api: &'a Api3) -> Fmu3<'a> {
        Fmu3::instantiate(api, false, true, true)
    }

    /// A Co-Simulation instance with eventModeUsed, and earlyReturnAllowed if `early`.
    pub fn with_event_mode(api: &'a Api3, early: bool) -> Fmu3<'a> {
        Fmu3::instantiate(api, false, true, early)
    }

    fn instantiate(api: &'a Api3, me: bool, events: bool, early: bool) -> Fmu3<'a> {
        let token = CString::new(api.token).unwrap();
        let (name, path) = (c"host3".as_ptr(), c"".as_ptr());
        let env = std::ptr::null_mut();
        // SAFETY: NUL-terminated strings that outlive the call; a static logger.
        let c = unsafe {
            if me {
                (api.instantiate_me)(name, token.as_ptr(), path, 0, 0, env, Some(LOGGER))
            } else {
                let (no_vrs, ev, er) = (std::ptr::null(), u8::from(events), u8::from(early));
                (api.instantiate_cs)(
                    name,
                    token.as_ptr(),
                    path,
                    0,
                    0,
                    ev,
                    er,
                    no_vrs,
                    0,
                    env,
                    Some(LOGGER),
                    std::ptr::null(),
                )
            }
        };
        assert!(!c.is_null(), "fmi3Instantiate failed: {:?}", take_log());
        Fmu3 {
            api,
            c,
            event_mode: events,
        }
    }

    /// fmi3EnterInitializationMode (start 0, no tolerance, no stop time).
    pub fn enter_initialization(&mut self) {
        // SAFETY: a live instance; no pointers.
        let st = unsafe { (self.api.enter_initialization_mode)(self.c, 0, 0.0, 0.0, 0, 0.0) };
        ok(st, "fmi3EnterInitializationMode");
    }

    /// Initialization, and for Model Exchange the event iteration and Continuous-Time Mode
    /// (for Co-Simulation with event mode, the event iteration and Step Mode).
    pub fn initialize(&mut self, me: bool) {
        self.enter_initialization();
        // SAFETY: a live instance; no pointers.
        ok(
            unsafe { (self.api.exit_initialization_mode)(self.c) },
            "fmi3ExitInitializationMode",
        );
        if me {
            self.update_discrete_states();
            // SAFETY: as above.
            let st = unsafe { (self.api.enter_continuous_time_mode)(self.c) };
            ok(st, "fmi3EnterContinuousTimeMode");
        } else if self.event_mode {
            self.update_discrete_states();
            // SAFETY: as above.
            ok(
                unsafe { (self.api.enter_step_mode)(self.c) },
                "fmi3EnterStepMode",
            );
        }
    }

    /// fmi3UpdateDiscreteStates; returns the next event time, if any.
    pub fn update_discrete_states(&mut self) -> Option<f64> {
        let (mut a, mut b, mut c, mut d, mut e, mut t) = (0, 0, 0, 0, 0, 0.0);
        // SAFETY: six live outputs.
        let st = unsafe {
            (self.api.update_discrete_states)(
                self.c, &mut a, &mut b, &mut c, &mut d, &mut e, &mut t,
            )
        };
        ok(st, "fmi3UpdateDiscreteStates");
        (e != 0).then_some(t)
    }

    /// fmi3DoStep from `t` by `h`; returns the status.
    pub fn do_step(&mut self, t: f64, h: f64) -> c_int {
        self.do_step_flags(t, h).0
    }

    /// fmi3DoStep from `t` by `h`: (status, eventHandlingNeeded, earlyReturn,
    /// lastSuccessfulTime); terminateSimulation must be false.
    pub fn do_step_flags(&mut self, t: f64, h: f64) -> (c_int, bool, bool, f64) {
        let (st, event, early, last, stop) = self.do_step_end(t, h);
        assert!(!stop, "terminateSimulation");
        (st, event, early, last)
    }

    /// fmi3DoStep from `t` by `h`: (status, eventHandlingNeeded, earlyReturn,
    /// lastSuccessfulTime, terminateSimulation).
    pub fn do_step_end(&mut self, t: f64, h: f64) -> (c_int, bool, bool, f64, bool) {
        let (mut event, mut stop, mut early, mut last) = (0, 0, 0, f64::NAN);
        // SAFETY: four live outputs.
        let st = unsafe {
            (self.api.do_step)(
                self.c, t, h, 1, &mut event, &mut stop, &mut early, &mut last,
            )
        };
        (st, event != 0, early != 0, last, stop != 0)
    }

    /// fmi3GetFloat64 into `out`; returns the status.
    pub fn get_float64s(&mut self, vrs: &[u32], out: &mut [f64]) -> c_int {
        // SAFETY: both arrays live for the call with the lengths passed.
        unsafe {
            (self.api.get_float64)(self.c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr(), out.len())
        }
    }

    pub fn get_float64(&mut self, vr: u32) -> f64 {
        let mut v = [0.0];
        ok(self.get_float64s(&[vr], &mut v), "fmi3GetFloat64");
        v[0]
    }

    /// fmi3SetFloat64; returns the status.
    pub fn set_float64(&mut self, vr: u32, v: f64) -> c_int {
        // SAFETY: one value reference and one value, both live for the call.
        unsafe { (self.api.set_float64)(self.c, &vr, 1, &v, 1) }
    }

    /// fmi3SetBoolean of one variable; returns the status.
    pub fn set_bool(&mut self, vr: u32, v: bool) -> c_int {
        let v = B::from(v);
        // SAFETY: one value reference and one value, both live for the call.
        unsafe { (self.api.set_boolean)(self.c, &vr, 1, &v, 1) }
    }

    /// fmi3GetInt32 of one variable.
    pub fn get_int32(&mut self, vr: u32) -> i32 {
        let mut v = 0;
        // SAFETY: one value reference and one output, both live for the call.
        let st = unsafe { (self.api.get_int32)(self.c, &vr, 1, &mut v, 1) };
        ok(st, "fmi3GetInt32");
        v
    }

    /// fmi3SetInt32; returns the status.
    pub fn set_int32(&mut self, vr: u32, v: i32) -> c_int {
        // SAFETY: one value reference and one value, both live for the call.
        unsafe { (self.api.set_int32)(self.c, &vr, 1, &v, 1) }
    }

    /// Gets an FMU state, sets it back, serializes and deserializes it, and frees both.
    pub fn fmu_state_round_trip(&mut self) {
        let a = self.api;
        let (mut h, mut h2): (*mut c_void, *mut c_void) =
            (std::ptr::null_mut(), std::ptr::null_mut());
        let mut size = 0usize;
        // SAFETY: a live instance; `h`, `h2`, `size` are live outputs; `buf` has `size` bytes.
        unsafe {
            ok((a.get_fmu_state)(self.c, &mut h), "fmi3GetFMUState");
            ok((a.set_fmu_state)(self.c, h), "fmi3SetFMUState");
            ok(
                (a.serialized_fmu_state_size)(self.c, h, &mut size),
                "fmi3SerializedFMUStateSize",
            );
            let mut buf = vec![0u8; size];
            ok(
                (a.serialize_fmu_state)(self.c, h, buf.as_mut_ptr(), size),
                "fmi3SerializeFMUState",
            );
            ok(
                (a.deserialize_fmu_state)(self.c, buf.as_ptr(), size, &mut h2),
                "fmi3DeserializeFMUState",
            );
            ok((a.set_fmu_state)(self.c, h2), "fmi3SetFMUState");
            ok((a.free_fmu_state)(self.c, &mut h), "fmi3FreeFMUState");
            ok((a.free_fmu_state)(self.c, &mut h2), "fmi3FreeFMUState");
        }
    }

    /// The directional and the adjoint derivative of `unknown` with respect to `known`
    /// (seed 1 each).
    pub fn partials(&mut self, unknown: u32, known: u32) -> (f64, f64) {
        let (mut d, mut a) = (0.0, 0.0);
        let e = self.api;
        // SAFETY: one unknown, one known, one seed and one output each, all live.
        unsafe {
            ok(
                (e.get_directional_derivative)(self.c, &unknown, 1, &known, 1, &1.0, 1, &mut d, 1),
                "fmi3GetDirectionalDerivative",
            );
            ok(
                (e.get_adjoint_derivative)(self.c, &unknown, 1, &known, 1, &1.0, 1, &mut a, 1),
                "fmi3GetAdjointDerivative",
            );
        }
        (d, a)
    }

    /// fmi3Reset; returns the status.
    pub fn reset(&mut self) -> c_int {
        // SAFETY: a live instance; no pointers.
        unsafe { (self.api.reset)(self.c) }
    }
}

impl Drop for Fmu3<'_> {
    fn drop(&mut self) {
        // SAFETY: `self.c` came from an fmi3Instantiate function and is freed once, here.
        unsafe { (self.api.free_instance)(self.c) }
    }
}
