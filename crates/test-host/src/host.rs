//! A minimal FMI 2.0 host (Co-Simulation and Model Exchange) for the tests, benchmarks,
//! examples and xtask: the fmi2 function pointers either from a shared library (dlopen, as a
//! master loads it: [`Api::load_model`]) or from a model's in-process exports (through
//! [`crate::api_from!`], so a test's global allocator sees every allocation).
//! Calling C function pointers is unsafe by nature; each call states why it is sound.

use std::ffi::{c_char, c_int, c_uint, c_void, CString};
use std::ptr;

pub type Component = *mut c_void;
type Str = *const c_char;

/// fmi2CallbackFunctions: the FMU's own declaration, the one there is.
pub type Callbacks = fmi_layer::fmi2::abi::CallbackFunctions;

thread_local! {
    /// What the FMU logged on this thread (the FMU calls the logger on the caller's thread).
    static LOG: std::cell::RefCell<Vec<(c_int, String)>> = const { std::cell::RefCell::new(Vec::new()) };
}

/// Takes the (status, message) pairs logged on this thread so far.
pub fn take_log() -> Vec<(c_int, String)> {
    LOG.with(|l| std::mem::take(&mut *l.borrow_mut()))
}

/// Defines a `const` logger of the standard's variadic type from a handler
/// `fn(env, status, format, message)`, which receives the one `char*` that follows the
/// FMU's "%s" format (the FMU never sends anything else). Under Miri it is a real variadic
/// function (nightly's `c_variadic`), so the ABI is exactly the standard's. Stable Rust
/// cannot define one, so elsewhere a fixed-arity function stands in: on x86-64 (System V
/// and Windows) a variadic call passes its leading arguments exactly as that takes them.
#[macro_export]
macro_rules! logger_fn {
    ($vis:vis const $name:ident = $handler:path;) => {
        #[cfg(miri)]
        $vis const $name: $crate::fmi_layer::fmi2::abi::LoggerFn = {
            /// # Safety
            /// The FMU's call: `env` is the test's environment, the strings NUL-terminated,
            /// and one `*const c_char` argument follows `fmt`.
            unsafe extern "C" fn f(
                env: *mut std::ffi::c_void,
                _name: *const std::ffi::c_char,
                status: std::ffi::c_int,
                _category: *const std::ffi::c_char,
                fmt: *const std::ffi::c_char,
                mut args: ...
            ) {
                // SAFETY: the FMU passes one `char*` after its "%s" format.
                let msg = unsafe { args.next_arg::<*const std::ffi::c_char>() };
                $handler(env, status, fmt, msg)
            }
            f
        };
        #[cfg(not(miri))]
        $vis const $name: $crate::fmi_layer::fmi2::abi::LoggerFn = {
            extern "C" fn f(
                env: *mut std::ffi::c_void,
                _name: *const std::ffi::c_char,
                status: std::ffi::c_int,
                _category: *const std::ffi::c_char,
                fmt: *const std::ffi::c_char,
                msg: *const std::ffi::c_char,
            ) {
                $handler(env, status, fmt, msg)
            }
            type Fixed = extern "C" fn(
                *mut std::ffi::c_void,
                *const std::ffi::c_char,
                std::ffi::c_int,
                *const std::ffi::c_char,
                *const std::ffi::c_char,
                *const std::ffi::c_char,
            );
            // SAFETY: see the macro's documentation; both are `extern "C"` function
            // pointers of the same size.
            unsafe { std::mem::transmute::<Fixed, $crate::fmi_layer::fmi2::abi::LoggerFn>(f as Fixed) }
        };
    };
}
/// The message a logger received, checked to come with the "%s" format.
///
/// # Safety
/// `fmt` and `msg` are NULL or NUL-terminated strings valid for the call (as the FMU
/// passes them to its logger).
pub unsafe fn message(fmt: Str, msg: Str) -> Option<String> {
    if fmt.is_null() || msg.is_null() {
        return None;
    }
    // SAFETY: non-NULL, and NUL-terminated and valid by the caller's guarantee.
    let (fmt, msg) = unsafe { (std::ffi::CStr::from_ptr(fmt), std::ffi::CStr::from_ptr(msg)) };
    Some(if fmt.to_bytes() == b"%s" {
        msg.to_string_lossy().into_owned()
    } else {
        format!("<format {:?} is not %s>", fmt)
    })
}

fn record(_env: *mut c_void, status: c_int, fmt: Str, msg: Str) {
    // SAFETY: the logger's arguments as the FMU passes them: NULL or NUL-terminated strings
    // valid for the call.
    if let Some(text) = unsafe { message(fmt, msg) } {
        LOG.with(|l| l.borrow_mut().push((status, text)));
    }
}

logger_fn! {
    const LOGGER = record;
}

/// A callback table that may live in a static.
pub struct SyncCallbacks(pub Callbacks);

// SAFETY: the table is immutable and holds only function pointers and a null environment.
unsafe impl Sync for SyncCallbacks {}

impl std::ops::Deref for SyncCallbacks {
    type Target = Callbacks;
    fn deref(&self) -> &Callbacks {
        &self.0
    }
}

/// The callback table with this module's logger.
pub static CALLBACKS: SyncCallbacks = SyncCallbacks(Callbacks {
    logger: Some(LOGGER),
    allocate_memory: None,
    free_memory: None,
    step_finished: None,
    component_environment: std::ptr::null_mut(),
});

/// A callback table whose logger is NULL (which fmi2Instantiate must refuse).
pub fn without_logger() -> Callbacks {
    Callbacks {
        logger: None,
        ..CALLBACKS.0
    }
}

type VrPtr = *const c_uint;

type InstantiateFn =
    unsafe extern "C" fn(Str, c_int, Str, Str, *const Callbacks, c_int, c_int) -> Component;

/// Every fmi2 function that takes an instance, and fmi2Instantiate.
///
/// # Safety
/// Each field is one of the FMU's C functions, so calling it needs what that function's
/// `# Safety` says (crates/fmi-layer/src/fmi2/abi.rs): an instance this FMU made and has not freed, used by
/// no other call at the time, and pointers that are NULL or valid for the counts passed.
#[allow(dead_code)] // some are called only by benches/perf.rs and examples/memcheck.rs
pub struct Api {
    /// The GUID of the model the functions belong to.
    pub guid: &'static str,
    pub instantiate: InstantiateFn,
    pub free_instance: unsafe extern "C" fn(Component),
    pub set_debug_logging: unsafe extern "C" fn(Component, c_int, usize, *const Str) -> c_int,
    pub terminate: unsafe extern "C" fn(Component) -> c_int,
    pub get_string: unsafe extern "C" fn(Component, VrPtr, usize, *mut Str) -> c_int,
    pub set_string: unsafe extern "C" fn(Component, VrPtr, usize, *const Str) -> c_int,
    pub cancel_step: unsafe extern "C" fn(Component) -> c_int,
    pub get_status: unsafe extern "C" fn(Component, c_int, *mut c_int) -> c_int,
    pub get_integer_status: unsafe extern "C" fn(Component, c_int, *mut c_int) -> c_int,
    pub get_boolean_status: unsafe extern "C" fn(Component, c_int, *mut c_int) -> c_int,
    pub get_string_status: unsafe extern "C" fn(Component, c_int, *mut Str) -> c_int,
    pub get_event_indicators: unsafe extern "C" fn(Component, *mut f64, usize) -> c_int,
    pub get_continuous_states: unsafe extern "C" fn(Component, *mut f64, usize) -> c_int,
    pub get_nominals_of_continuous_states:
        unsafe extern "C" fn(Component, *mut f64, usize) -> c_int,
    pub setup_experiment: unsafe extern "C" fn(Component, c_int, f64, f64, c_int, f64) -> c_int,
    pub enter_initialization_mode: unsafe extern "C" fn(Component) -> c_int,
    pub exit_initialization_mode: unsafe extern "C" fn(Component) -> c_int,
    pub do_step: unsafe extern "C" fn(Component, f64, f64, c_int) -> c_int,
    pub get_real: unsafe extern "C" fn(Component, VrPtr, usize, *mut f64) -> c_int,
    pub get_boolean: unsafe extern "C" fn(Component, VrPtr, usize, *mut c_int) -> c_int,
    pub get_integer: unsafe extern "C" fn(Component, VrPtr, usize, *mut c_int) -> c_int,
    pub set_boolean: unsafe extern "C" fn(Component, VrPtr, usize, *const c_int) -> c_int,
    pub set_real_input_derivatives:
        unsafe extern "C" fn(Component, VrPtr, usize, *const c_int, *const f64) -> c_int,
    pub enter_event_mode: unsafe extern "C" fn(Component) -> c_int,
    pub get_real_status: unsafe extern "C" fn(Component, c_int, *mut f64) -> c_int,
    pub completed_integrator_step:
        unsafe extern "C" fn(Component, c_int, *mut c_int, *mut c_int) -> c_int,
    pub set_real: unsafe extern "C" fn(Component, VrPtr, usize, *const f64) -> c_int,
    pub set_integer: unsafe extern "C" fn(Component, VrPtr, usize, *const c_int) -> c_int,
    pub get_directional_derivative:
        unsafe extern "C" fn(Component, VrPtr, usize, VrPtr, usize, *const f64, *mut f64) -> c_int,
    pub get_real_output_derivatives:
        unsafe extern "C" fn(Component, VrPtr, usize, *const c_int, *mut f64) -> c_int,
    pub set_time: unsafe extern "C" fn(Component, f64) -> c_int,
    pub set_continuous_states: unsafe extern "C" fn(Component, *const f64, usize) -> c_int,
    pub get_derivatives: unsafe extern "C" fn(Component, *mut f64, usize) -> c_int,
    pub new_discrete_states: unsafe extern "C" fn(Component, *mut EventInfo) -> c_int,
    pub enter_continuous_time_mode: unsafe extern "C" fn(Component) -> c_int,
    pub reset: unsafe extern "C" fn(Component) -> c_int,
    pub get_fmu_state: unsafe extern "C" fn(Component, *mut *mut c_void) -> c_int,
    pub set_fmu_state: unsafe extern "C" fn(Component, *mut c_void) -> c_int,
    pub free_fmu_state: unsafe extern "C" fn(Component, *mut *mut c_void) -> c_int,
    pub serialized_fmu_state_size:
        unsafe extern "C" fn(Component, *mut c_void, *mut usize) -> c_int,
    pub serialize_fmu_state:
        unsafe extern "C" fn(Component, *mut c_void, *mut c_char, usize) -> c_int,
    pub deserialize_fmu_state:
        unsafe extern "C" fn(Component, *const c_char, usize, *mut *mut c_void) -> c_int,
}

/// fmi2EventInfo.
pub use fmi_layer::fmi2::abi::EventInfoC as EventInfo;

/// An [`Api`] of the functions `$get!(fmi2Name)` gives (in-process exports or a library's
/// symbols), with `$instantiate` for fmi2Instantiate.
#[macro_export]
macro_rules! api_from {
    ($guid:expr, $get:ident, $instantiate:expr) => {
        $crate::host::Api {
            guid: $guid,
            instantiate: $instantiate,
            free_instance: $get!(fmi2FreeInstance),
            set_debug_logging: $get!(fmi2SetDebugLogging),
            terminate: $get!(fmi2Terminate),
            get_string: $get!(fmi2GetString),
            set_string: $get!(fmi2SetString),
            cancel_step: $get!(fmi2CancelStep),
            get_status: $get!(fmi2GetStatus),
            get_integer_status: $get!(fmi2GetIntegerStatus),
            get_boolean_status: $get!(fmi2GetBooleanStatus),
            get_string_status: $get!(fmi2GetStringStatus),
            get_event_indicators: $get!(fmi2GetEventIndicators),
            get_continuous_states: $get!(fmi2GetContinuousStates),
            get_nominals_of_continuous_states: $get!(fmi2GetNominalsOfContinuousStates),
            setup_experiment: $get!(fmi2SetupExperiment),
            enter_initialization_mode: $get!(fmi2EnterInitializationMode),
            exit_initialization_mode: $get!(fmi2ExitInitializationMode),
            do_step: $get!(fmi2DoStep),
            get_real: $get!(fmi2GetReal),
            get_boolean: $get!(fmi2GetBoolean),
            get_integer: $get!(fmi2GetInteger),
            set_boolean: $get!(fmi2SetBoolean),
            set_real_input_derivatives: $get!(fmi2SetRealInputDerivatives),
            enter_event_mode: $get!(fmi2EnterEventMode),
            get_real_status: $get!(fmi2GetRealStatus),
            completed_integrator_step: $get!(fmi2CompletedIntegratorStep),
            set_real: $get!(fmi2SetReal),
            set_integer: $get!(fmi2SetInteger),
            get_directional_derivative: $get!(fmi2GetDirectionalDerivative),
            get_real_output_derivatives: $get!(fmi2GetRealOutputDerivatives),
            set_time: $get!(fmi2SetTime),
            set_continuous_states: $get!(fmi2SetContinuousStates),
            get_derivatives: $get!(fmi2GetDerivatives),
            new_discrete_states: $get!(fmi2NewDiscreteStates),
            enter_continuous_time_mode: $get!(fmi2EnterContinuousTimeMode),
            reset: $get!(fmi2Reset),
            get_fmu_state: $get!(fmi2GetFMUstate),
            set_fmu_state: $get!(fmi2SetFMUstate),
            free_fmu_state: $get!(fmi2FreeFMUstate),
            serialized_fmu_state_size: $get!(fmi2SerializedFMUstateSize),
            serialize_fmu_state: $get!(fmi2SerializeFMUstate),
            deserialize_fmu_state: $get!(fmi2DeSerializeFMUstate),
        }
    };
}

/// Loads a shared library: an FMU's binary (its own or a cdylib of this project's).
pub fn open_library(path: &std::path::Path) -> Result<libloading::Library, String> {
    // SAFETY: the library is an FMU binary, whose loading runs no initializers beyond its
    // language runtime's; the caller keeps it loaded while it uses any Api made from it.
    unsafe { libloading::Library::new(path) }.map_err(|e| format!("{}: {e}", path.display()))
}

impl Api {
    /// The exports of the shared library of the model with `guid`.
    #[allow(dead_code)] // benches/perf.rs loads ParachuteForce's .so
    pub fn load_model(lib: &libloading::Library, guid: &'static str) -> Api {
        macro_rules! sym {
            ($f:ident) => {
                // SAFETY: the symbol is the FMU's export of that name, whose C signature is the
                // standard's, which the field type spells out; `lib` outlives the Api.
                *unsafe { lib.get(concat!(stringify!($f), "\0").as_bytes()) }
                    .unwrap_or_else(|e| panic!("{}: {e}", stringify!($f)))
            };
        }
        api_from!(guid, sym, sym!(fmi2Instantiate))
    }
}

/// One instance, freed on drop.
pub struct Fmu<'a> {
    pub api: &'a Api,
    pub c: Component,
}

/// OK, or Warning (the computation goes on, outside the model's validated range).
fn ok(status: c_int, what: &str) {
    assert!(status <= 1, "{what} returned status {status}");
}

impl<'a> Fmu<'a> {
    /// Instantiates a Co-Simulation instance with logging off.
    pub fn new(api: &'a Api) -> Fmu<'a> {
        Fmu::with_type(api, 1)
    }

    /// Instantiates a Model Exchange instance with logging off.
    pub fn new_me(api: &'a Api) -> Fmu<'a> {
        Fmu::with_type(api, 0)
    }

    fn with_type(api: &'a Api, fmu_type: c_int) -> Fmu<'a> {
        let name = CString::new("host").unwrap();
        let guid = CString::new(api.guid).unwrap();
        // SAFETY: all strings are NUL-terminated and outlive the call; CALLBACKS is static.
        let c = unsafe {
            (api.instantiate)(
                name.as_ptr(),
                fmu_type,
                guid.as_ptr(),
                c"".as_ptr(),
                &CALLBACKS.0,
                0,
                0,
            )
        };
        assert!(!c.is_null(), "fmi2Instantiate failed");
        Fmu { api, c }
    }

    pub fn set_real(&mut self, vr: u32, v: f64) {
        // SAFETY: one value reference and one value, both live for the call.
        ok(
            unsafe { (self.api.set_real)(self.c, &vr, 1, &v) },
            "fmi2SetReal",
        );
    }

    pub fn set_integer(&mut self, vr: u32, v: i32) {
        // SAFETY: as set_real.
        ok(
            unsafe { (self.api.set_integer)(self.c, &vr, 1, &v) },
            "fmi2SetInteger",
        );
    }

    /// SetupExperiment (tolerance if given, start 0, no stop time) and initialization;
    /// the status of fmi2ExitInitializationMode (OK, or Warning outside the validated range).
    pub fn initialize(&mut self, tolerance: Option<f64>) -> c_int {
        let (tol_on, tol) = (tolerance.is_some() as c_int, tolerance.unwrap_or(0.0));
        // SAFETY: `self.c` is a live instance; these take no pointers.
        unsafe {
            ok(
                (self.api.setup_experiment)(self.c, tol_on, tol, 0.0, 0, 0.0),
                "fmi2SetupExperiment",
            );
            ok(
                (self.api.enter_initialization_mode)(self.c),
                "fmi2EnterInitializationMode",
            );
            let st = (self.api.exit_initialization_mode)(self.c);
            ok(st, "fmi2ExitInitializationMode");
            st
        }
    }

    /// fmi2DoStep; returns the status.
    #[inline]
    pub fn do_step(&mut self, t: f64, h: f64) -> c_int {
        // SAFETY: `self.c` is a live instance; no pointers.
        unsafe { (self.api.do_step)(self.c, t, h, 1) }
    }

    /// fmi2GetReal into `out`; returns the status.
    #[inline]
    pub fn get_reals(&mut self, vrs: &[u32], out: &mut [f64]) -> c_int {
        assert_eq!(vrs.len(), out.len());
        // SAFETY: both arrays have vrs.len() elements and live for the call.
        unsafe { (self.api.get_real)(self.c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr()) }
    }

    pub fn get_real(&mut self, vr: u32) -> f64 {
        let mut v = [0.0];
        ok(self.get_reals(&[vr], &mut v), "fmi2GetReal");
        v[0]
    }

    pub fn set_boolean(&mut self, vr: u32, v: bool) -> c_int {
        let v = v as c_int;
        // SAFETY: one value reference and one value, both live for the call.
        unsafe { (self.api.set_boolean)(self.c, &vr, 1, &v) }
    }

    pub fn get_integer(&mut self, vr: u32) -> i32 {
        let mut v: c_int = 0;
        // SAFETY: one value reference and one output, both live for the call.
        ok(
            unsafe { (self.api.get_integer)(self.c, &vr, 1, &mut v) },
            "fmi2GetInteger",
        );
        v
    }

    /// fmi2SetRealInputDerivatives of order 1 for `vrs`; returns the status.
    pub fn set_input_slopes(&mut self, vrs: &[u32], slopes: &[f64]) -> c_int {
        assert_eq!(vrs.len(), slopes.len());
        let orders = vec![1 as c_int; vrs.len()];
        // SAFETY: the three arrays have vrs.len() elements and live for the call.
        unsafe {
            (self.api.set_real_input_derivatives)(
                self.c,
                vrs.as_ptr(),
                vrs.len(),
                orders.as_ptr(),
                slopes.as_ptr(),
            )
        }
    }

    /// fmi2SetReal; returns the status.
    pub fn try_set_real(&mut self, vr: u32, v: f64) -> c_int {
        // SAFETY: one value reference and one value, both live for the call.
        unsafe { (self.api.set_real)(self.c, &vr, 1, &v) }
    }

    pub fn get_boolean(&mut self, vr: u32) -> bool {
        let mut v: c_int = 0;
        // SAFETY: one value reference and one output, both live for the call.
        ok(
            unsafe { (self.api.get_boolean)(self.c, &vr, 1, &mut v) },
            "fmi2GetBoolean",
        );
        v != 0
    }
}

impl Fmu<'_> {
    /// ∂unknown/∂known by fmi2GetDirectionalDerivative (seed 1).
    pub fn partial(&mut self, unknown: u32, known: u32) -> f64 {
        let mut out = 0.0;
        // SAFETY: one unknown, one known, one seed and one output, all live for the call.
        let s = unsafe {
            (self.api.get_directional_derivative)(self.c, &unknown, 1, &known, 1, &1.0, &mut out)
        };
        ok(s, "fmi2GetDirectionalDerivative");
        out
    }

    /// d^order/dt^order of output `vr` by fmi2GetRealOutputDerivatives.
    pub fn output_derivative(&mut self, vr: u32, order: i32) -> f64 {
        let mut out = 0.0;
        // SAFETY: one value reference, order and output, all live for the call.
        let s = unsafe { (self.api.get_real_output_derivatives)(self.c, &vr, 1, &order, &mut out) };
        ok(s, "fmi2GetRealOutputDerivatives");
        out
    }

    /// Model Exchange after initialization: the event iteration, then continuous-time mode.
    pub fn enter_continuous_time(&mut self) {
        let mut info = EventInfo::default();
        // SAFETY: `info` is a live fmi2EventInfo.
        ok(
            unsafe { (self.api.new_discrete_states)(self.c, &mut info) },
            "fmi2NewDiscreteStates",
        );
        // SAFETY: no pointers.
        ok(
            unsafe { (self.api.enter_continuous_time_mode)(self.c) },
            "fmi2EnterContinuousTimeMode",
        );
    }

    /// fmi2SetTime and fmi2SetContinuousStates.
    pub fn set_point(&mut self, t: f64, x: [f64; 2]) {
        // SAFETY: no pointers / two live states.
        unsafe {
            ok((self.api.set_time)(self.c, t), "fmi2SetTime");
            ok(
                (self.api.set_continuous_states)(self.c, x.as_ptr(), 2),
                "fmi2SetContinuousStates",
            );
        }
    }

    /// fmi2SetDebugLogging on, for `categories` (none: all of them).
    pub fn logging(&self, categories: &[&std::ffi::CStr]) {
        let names: Vec<*const std::ffi::c_char> = categories.iter().map(|c| c.as_ptr()).collect();
        // SAFETY: a live instance; `names` has its length and outlives the call.
        let st = unsafe { (self.api.set_debug_logging)(self.c, 1, names.len(), names.as_ptr()) };
        ok(st, "fmi2SetDebugLogging");
    }

    /// An event at (t, x) from continuous-time mode: [`Fmu::set_point`], fmi2EnterEventMode,
    /// the event iteration and back to continuous-time mode.
    pub fn event_at(&mut self, t: f64, x: [f64; 2]) {
        self.set_point(t, x);
        // SAFETY: no pointers.
        ok(
            unsafe { (self.api.enter_event_mode)(self.c) },
            "fmi2EnterEventMode",
        );
        self.enter_continuous_time();
    }

    /// fmi2NewDiscreteStates until no new discrete states are needed; the last EventInfo.
    pub fn event_iteration(&mut self) -> EventInfo {
        loop {
            let mut info = EventInfo::default();
            // SAFETY: `info` is a live fmi2EventInfo.
            let st = unsafe { (self.api.new_discrete_states)(self.c, &mut info) };
            ok(st, "fmi2NewDiscreteStates");
            if info.new_discrete_states_needed == 0 {
                return info;
            }
        }
    }

    /// fmi2EnterEventMode.
    pub fn enter_event_mode(&mut self) {
        // SAFETY: no pointers.
        ok(
            unsafe { (self.api.enter_event_mode)(self.c) },
            "fmi2EnterEventMode",
        );
    }

    /// fmi2EnterContinuousTimeMode.
    pub fn enter_continuous_time_mode(&mut self) {
        // SAFETY: no pointers.
        let st = unsafe { (self.api.enter_continuous_time_mode)(self.c) };
        ok(st, "fmi2EnterContinuousTimeMode");
    }

    /// fmi2CompletedIntegratorStep (no state set in between); whether an event is due.
    pub fn completed_integrator_step(&mut self) -> bool {
        let (mut event, mut stop) = (0, 0);
        // SAFETY: two live outputs.
        let st = unsafe { (self.api.completed_integrator_step)(self.c, 1, &mut event, &mut stop) };
        ok(st, "fmi2CompletedIntegratorStep");
        event != 0
    }

    /// fmi2SetTime.
    pub fn set_time(&mut self, t: f64) {
        // SAFETY: no pointers.
        ok(unsafe { (self.api.set_time)(self.c, t) }, "fmi2SetTime");
    }

    /// fmi2GetDerivatives.
    pub fn derivatives(&mut self) -> [f64; 2] {
        let mut dx = [0.0; 2];
        // SAFETY: two live outputs.
        ok(
            unsafe { (self.api.get_derivatives)(self.c, dx.as_mut_ptr(), 2) },
            "fmi2GetDerivatives",
        );
        dx
    }

    /// fmi2GetDerivatives of a model with `n` states.
    pub fn derivatives_of(&mut self, n: usize) -> Vec<f64> {
        let mut dx = vec![0.0; n];
        // SAFETY: `n` live outputs.
        ok(
            unsafe { (self.api.get_derivatives)(self.c, dx.as_mut_ptr(), n) },
            "fmi2GetDerivatives",
        );
        dx
    }
}

#[allow(dead_code)] // used by examples/memcheck.rs
impl Fmu<'_> {
    /// fmi2Reset.
    pub fn reset(&mut self) {
        // SAFETY: no pointers.
        ok(unsafe { (self.api.reset)(self.c) }, "fmi2Reset");
    }

    /// Gets an FMU state, sets it back, serializes and deserializes it, and frees both.
    pub fn fmu_state_round_trip(&mut self) {
        let a = self.api;
        let (mut s, mut s2): (*mut c_void, *mut c_void) = (ptr::null_mut(), ptr::null_mut());
        let mut size = 0usize;
        // SAFETY: live instance; `s`, `s2`, `size` are live outputs; `buf` has `size` bytes.
        unsafe {
            ok((a.get_fmu_state)(self.c, &mut s), "fmi2GetFMUstate");
            ok((a.set_fmu_state)(self.c, s), "fmi2SetFMUstate");
            ok(
                (a.serialized_fmu_state_size)(self.c, s, &mut size),
                "fmi2SerializedFMUstateSize",
            );
            let mut buf = vec![0 as c_char; size];
            ok(
                (a.serialize_fmu_state)(self.c, s, buf.as_mut_ptr(), size),
                "fmi2SerializeFMUstate",
            );
            let st = (a.deserialize_fmu_state)(self.c, buf.as_ptr(), size, &mut s2);
            assert_eq!(st, 0, "fmi2DeSerializeFMUstate: {:?}", take_log());
            ok((a.set_fmu_state)(self.c, s2), "fmi2SetFMUstate");
            ok((a.free_fmu_state)(self.c, &mut s), "fmi2FreeFMUstate");
            ok((a.free_fmu_state)(self.c, &mut s2), "fmi2FreeFMUstate");
        }
    }
}

impl Drop for Fmu<'_> {
    fn drop(&mut self) {
        // SAFETY: `self.c` came from fmi2Instantiate and is freed exactly once, here.
        unsafe { (self.api.free_instance)(self.c) }
    }
}
