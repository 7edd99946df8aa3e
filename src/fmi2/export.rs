//! The C ABI: the 44 `fmi2*` entry points. This is the only module with `unsafe`. Each
//! function turns raw pointers into references, slices and strings once, inside the
//! instance's call guard, which checks the state machine, catches every panic and reports
//! errors through the logger. No panic crosses this boundary.

#![allow(clippy::missing_safety_doc)] // the contract of every function is the FMI 2.0 standard

use super::instance::{CallResult, Handle, Instance, Interface, LogFn, Status};
use super::model::Model;
use super::state::Func;
use crate::model::ParachuteModel;
use std::ffi::{c_char, c_int, c_uint, c_void, CStr, CString};
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::ptr;

/// The model this binary exports.
type M = ParachuteModel;

type Fmi2Component = *mut c_void;
type Fmi2Status = c_int;
type Fmi2String = *const c_char;
type Fmi2Boolean = c_int;
type Fmi2ValueReference = c_uint;
type Fmi2FmuState = *mut c_void;

/// fmi2CallbackLogger: (componentEnvironment, instanceName, status, category, message, ...).
type LoggerFn =
    unsafe extern "C" fn(*mut c_void, Fmi2String, Fmi2Status, Fmi2String, Fmi2String, ...);

/// fmi2CallbackFunctions.
#[repr(C)]
pub struct CallbackFunctions {
    logger: Option<LoggerFn>,
    allocate_memory: Option<unsafe extern "C" fn(usize, usize) -> *mut c_void>,
    free_memory: Option<unsafe extern "C" fn(*mut c_void)>,
    step_finished: Option<unsafe extern "C" fn(*mut c_void, Fmi2Status)>,
    component_environment: *mut c_void,
}

const FMI2_CO_SIMULATION: c_int = 1;
const FMI2_MODEL_EXCHANGE: c_int = 0;

fn c_string(s: &str) -> CString {
    CString::new(s.replace('\0', "\u{fffd}")).unwrap_or_default()
}

/// Calls the importer's logger with "%s" as the format, so no user text is ever
/// interpreted as a printf format.
fn call_logger(
    logger: LoggerFn,
    env: *mut c_void,
    name: &CStr,
    status: Status,
    category: &str,
    msg: &str,
) {
    let category = c_string(category);
    let msg = c_string(msg);
    // SAFETY: `logger` is the importer's fmi2CallbackLogger (checked non-NULL at
    // instantiation); every string is NUL-terminated and outlives the call; the format "%s"
    // consumes exactly the one `char*` vararg passed.
    unsafe {
        logger(
            env,
            name.as_ptr(),
            status as Fmi2Status,
            category.as_ptr(),
            c"%s".as_ptr(),
            msg.as_ptr(),
        )
    }
}

/// Reads a C string argument.
fn c_str<'a>(p: *const c_char, what: &str) -> Result<&'a str, String> {
    if p.is_null() {
        return Err(format!("{what} is NULL"));
    }
    // SAFETY: the standard requires a NUL-terminated string for non-NULL `p`, valid for the
    // duration of the call.
    unsafe { CStr::from_ptr(p) }
        .to_str()
        .map_err(|_| format!("{what} is not UTF-8"))
}

fn check_len<T>(n: usize, what: &str) -> Result<(), String> {
    if n > isize::MAX as usize / std::mem::size_of::<T>().max(1) {
        Err(format!("{what} has an impossible length {n}"))
    } else {
        Ok(())
    }
}

/// An input array of `n` elements.
fn in_slice<'a, T>(p: *const T, n: usize, what: &str) -> Result<&'a [T], String> {
    if n == 0 {
        return Ok(&[]);
    }
    if p.is_null() {
        return Err(format!("{what} is NULL with {n} elements"));
    }
    check_len::<T>(n, what)?;
    // SAFETY: the standard requires `p` to point to `n` valid elements for the call.
    Ok(unsafe { std::slice::from_raw_parts(p, n) })
}

/// An output array of `n` elements.
fn out_slice<'a, T>(p: *mut T, n: usize, what: &str) -> Result<&'a mut [T], String> {
    if n == 0 {
        return Ok(&mut []);
    }
    if p.is_null() {
        return Err(format!("{what} is NULL with {n} elements"));
    }
    check_len::<T>(n, what)?;
    // SAFETY: the standard requires `p` to point to `n` writable elements that nothing
    // else accesses during the call.
    Ok(unsafe { std::slice::from_raw_parts_mut(p, n) })
}

/// Writes one value through an output pointer.
fn write_out<T>(p: *mut T, v: T, what: &str) -> Result<(), String> {
    if p.is_null() {
        return Err(format!("{what} is NULL"));
    }
    // SAFETY: non-NULL output pointers point to writable storage by the standard.
    unsafe { p.write(v) };
    Ok(())
}

fn panic_text(p: &(dyn std::any::Any + Send)) -> String {
    p.downcast_ref::<&str>()
        .map(|s| s.to_string())
        .or_else(|| p.downcast_ref::<String>().cloned())
        .unwrap_or_else(|| "unknown panic".into())
}

/// The guard every instance function goes through.
fn guard(
    c: Fmi2Component,
    func: Func,
    f: impl FnOnce(&mut Instance<M>) -> CallResult,
) -> Fmi2Status {
    if c.is_null() {
        return Status::Error as Fmi2Status;
    }
    // SAFETY: a non-NULL component was returned by fmi2Instantiate (Box::into_raw) and not
    // yet passed to fmi2FreeInstance; the standard forbids concurrent calls on one instance.
    let inst = unsafe { &mut *(c as *mut Instance<M>) };
    match catch_unwind(AssertUnwindSafe(|| inst.call(func, f))) {
        Ok(s) => s as Fmi2Status,
        Err(p) => {
            let msg = format!("{}: internal error: {}", func.name(), panic_text(&*p));
            catch_unwind(AssertUnwindSafe(|| inst.fail(&msg))).unwrap_or(Status::Error)
                as Fmi2Status
        }
    }
}

// ------------------------------------------------------------------------------------------
// Platform and version
// ------------------------------------------------------------------------------------------

#[no_mangle]
pub extern "C" fn fmi2GetTypesPlatform() -> *const c_char {
    c"default".as_ptr()
}

#[no_mangle]
pub extern "C" fn fmi2GetVersion() -> *const c_char {
    c"2.0".as_ptr()
}

// ------------------------------------------------------------------------------------------
// Creation and destruction
// ------------------------------------------------------------------------------------------

fn instantiate(
    instance_name: Fmi2String,
    fmu_type: c_int,
    guid: Fmi2String,
    functions: *const CallbackFunctions,
    logging_on: bool,
) -> Fmi2Component {
    if functions.is_null() {
        return ptr::null_mut();
    }
    // SAFETY: non-NULL `functions` points to an fmi2CallbackFunctions by the standard; it is
    // read once here and not kept.
    let functions = unsafe { &*functions };
    let Some(logger) = functions.logger else {
        return ptr::null_mut();
    };
    let env = functions.component_environment;
    let name = match c_str(instance_name, "instanceName") {
        Ok(n) => c_string(n),
        Err(e) => {
            call_logger(logger, env, c"", Status::Error, "logStatusError", &e);
            return ptr::null_mut();
        }
    };
    let fail = |msg: &str| {
        call_logger(
            logger,
            env,
            &name,
            Status::Error,
            "logStatusError",
            &format!("fmi2Instantiate: {msg}"),
        );
        ptr::null_mut()
    };
    match c_str(guid, "fmuGUID") {
        Ok(g) if g == M::GUID => {}
        Ok(g) => {
            return fail(&format!(
                "fmuGUID {g} does not match this FMU's GUID {}",
                M::GUID
            ))
        }
        Err(e) => return fail(&e),
    }
    let kind = match fmu_type {
        FMI2_CO_SIMULATION => Interface::CoSimulation,
        FMI2_MODEL_EXCHANGE if crate::model_description::HAS_MODEL_EXCHANGE => {
            Interface::ModelExchange
        }
        FMI2_MODEL_EXCHANGE => {
            return fail("this FMU implements Co-Simulation only (fmuType = fmi2ModelExchange)")
        }
        t => return fail(&format!("unknown fmuType {t}")),
    };
    let log_name = name.clone();
    let log: LogFn = Box::new(move |status, category, msg| {
        call_logger(logger, env, &log_name, status, category, msg)
    });
    Box::into_raw(Box::new(Instance::<M>::new(kind, log, logging_on))) as Fmi2Component
}

#[no_mangle]
pub unsafe extern "C" fn fmi2Instantiate(
    instance_name: Fmi2String,
    fmu_type: c_int,
    fmu_guid: Fmi2String,
    _fmu_resource_location: Fmi2String,
    functions: *const CallbackFunctions,
    _visible: Fmi2Boolean,
    logging_on: Fmi2Boolean,
) -> Fmi2Component {
    catch_unwind(|| {
        instantiate(
            instance_name,
            fmu_type,
            fmu_guid,
            functions,
            logging_on != 0,
        )
    })
    .unwrap_or(ptr::null_mut())
}

#[no_mangle]
pub unsafe extern "C" fn fmi2FreeInstance(c: Fmi2Component) {
    if c.is_null() {
        return;
    }
    let _ = catch_unwind(|| {
        // SAFETY: `c` came from Box::into_raw in fmi2Instantiate and the importer gives it
        // up here; it is not used again.
        drop(unsafe { Box::from_raw(c as *mut Instance<M>) });
    });
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SetDebugLogging(
    c: Fmi2Component,
    logging_on: Fmi2Boolean,
    n_categories: usize,
    categories: *const Fmi2String,
) -> Fmi2Status {
    guard(c, Func::SetDebugLogging, |i| {
        let ptrs = in_slice(categories, n_categories, "categories[]")?;
        let names = ptrs
            .iter()
            .map(|p| c_str(*p, "category"))
            .collect::<Result<Vec<_>, _>>()?;
        i.set_debug_logging(logging_on != 0, &names)
    })
}

// ------------------------------------------------------------------------------------------
// Initialization, termination, reset
// ------------------------------------------------------------------------------------------

#[no_mangle]
pub unsafe extern "C" fn fmi2SetupExperiment(
    c: Fmi2Component,
    tolerance_defined: Fmi2Boolean,
    tolerance: f64,
    start_time: f64,
    stop_time_defined: Fmi2Boolean,
    stop_time: f64,
) -> Fmi2Status {
    guard(c, Func::SetupExperiment, |i| {
        i.setup_experiment(
            (tolerance_defined != 0).then_some(tolerance),
            start_time,
            (stop_time_defined != 0).then_some(stop_time),
        )
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2EnterInitializationMode(c: Fmi2Component) -> Fmi2Status {
    guard(c, Func::EnterInitializationMode, |i| {
        i.enter_initialization_mode()
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2ExitInitializationMode(c: Fmi2Component) -> Fmi2Status {
    guard(c, Func::ExitInitializationMode, |i| {
        i.exit_initialization_mode()
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2Terminate(c: Fmi2Component) -> Fmi2Status {
    guard(c, Func::Terminate, |i| i.terminate())
}

#[no_mangle]
pub unsafe extern "C" fn fmi2Reset(c: Fmi2Component) -> Fmi2Status {
    guard(c, Func::Reset, |i| i.reset())
}

// ------------------------------------------------------------------------------------------
// Getting and setting values
// ------------------------------------------------------------------------------------------

#[no_mangle]
pub unsafe extern "C" fn fmi2GetReal(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    nvr: usize,
    value: *mut f64,
) -> Fmi2Status {
    guard(c, Func::GetReal, |i| {
        let vrs = in_slice(vr, nvr, "vr[]")?;
        let values = out_slice(value, nvr, "value[]")?;
        i.get_real(vrs, values)
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetInteger(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    nvr: usize,
    value: *mut c_int,
) -> Fmi2Status {
    guard(c, Func::GetInteger, |i| {
        let vrs = in_slice(vr, nvr, "vr[]")?;
        let values = out_slice(value, nvr, "value[]")?;
        i.get_integer(vrs, values)
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetBoolean(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    nvr: usize,
    value: *mut Fmi2Boolean,
) -> Fmi2Status {
    guard(c, Func::GetBoolean, |i| {
        let vrs = in_slice(vr, nvr, "vr[]")?;
        i.get_boolean(vrs, out_slice(value, nvr, "value[]")?)
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetString(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    nvr: usize,
    value: *mut Fmi2String,
) -> Fmi2Status {
    guard(c, Func::GetString, |i| {
        let vrs = in_slice(vr, nvr, "vr[]")?;
        out_slice(value, nvr, "value[]")?;
        if vrs.is_empty() {
            return Ok(Status::Ok);
        }
        i.check_string_vrs(vrs)
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SetReal(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    nvr: usize,
    value: *const f64,
) -> Fmi2Status {
    guard(c, Func::SetReal, |i| {
        i.set_real(in_slice(vr, nvr, "vr[]")?, in_slice(value, nvr, "value[]")?)
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SetInteger(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    nvr: usize,
    value: *const c_int,
) -> Fmi2Status {
    guard(c, Func::SetInteger, |i| {
        i.set_integer(in_slice(vr, nvr, "vr[]")?, in_slice(value, nvr, "value[]")?)
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SetBoolean(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    nvr: usize,
    value: *const Fmi2Boolean,
) -> Fmi2Status {
    guard(c, Func::SetBoolean, |i| {
        i.set_boolean(in_slice(vr, nvr, "vr[]")?, in_slice(value, nvr, "value[]")?)
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SetString(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    nvr: usize,
    value: *const Fmi2String,
) -> Fmi2Status {
    guard(c, Func::SetString, |i| {
        let vrs = in_slice(vr, nvr, "vr[]")?;
        in_slice(value, nvr, "value[]")?;
        if vrs.is_empty() {
            return Ok(Status::Ok);
        }
        i.check_string_vrs(vrs)
    })
}

// ------------------------------------------------------------------------------------------
// FMU states
// ------------------------------------------------------------------------------------------

fn existing(state: *mut Fmi2FmuState) -> Result<Option<Handle>, String> {
    if state.is_null() {
        return Err("FMUstate pointer is NULL".into());
    }
    // SAFETY: non-NULL, and the standard makes it point to an fmi2FMUstate variable.
    let h = unsafe { state.read() } as Handle;
    Ok((h != 0).then_some(h))
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetFMUstate(c: Fmi2Component, state: *mut Fmi2FmuState) -> Fmi2Status {
    guard(c, Func::GetFMUstate, |i| {
        let h = i.get_fmu_state(existing(state)?)?;
        write_out(state, h as Fmi2FmuState, "FMUstate")?;
        Ok(Status::Ok)
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SetFMUstate(c: Fmi2Component, state: Fmi2FmuState) -> Fmi2Status {
    guard(c, Func::SetFMUstate, |i| {
        if state.is_null() {
            return Err("FMUstate is NULL".into());
        }
        i.set_fmu_state(state as Handle)
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2FreeFMUstate(
    c: Fmi2Component,
    state: *mut Fmi2FmuState,
) -> Fmi2Status {
    guard(c, Func::FreeFMUstate, |i| {
        let Some(h) = existing(state)? else {
            return Ok(Status::Ok); // freeing NULL is a no-op
        };
        i.free_fmu_state(h)?;
        write_out(state, ptr::null_mut(), "FMUstate")?;
        Ok(Status::Ok)
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SerializedFMUstateSize(
    c: Fmi2Component,
    state: Fmi2FmuState,
    size: *mut usize,
) -> Fmi2Status {
    guard(c, Func::SerializedFMUstateSize, |i| {
        let bytes = i.serialize_fmu_state(state as Handle)?;
        write_out(size, bytes.len(), "size")?;
        Ok(Status::Ok)
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SerializeFMUstate(
    c: Fmi2Component,
    state: Fmi2FmuState,
    serialized: *mut c_char,
    size: usize,
) -> Fmi2Status {
    guard(c, Func::SerializeFMUstate, |i| {
        let bytes = i.serialize_fmu_state(state as Handle)?;
        if size < bytes.len() {
            return Err(format!(
                "size = {size} is smaller than the state's {} bytes",
                bytes.len()
            ));
        }
        let out = out_slice(serialized as *mut u8, bytes.len(), "serializedState[]")?;
        out.copy_from_slice(&bytes);
        Ok(Status::Ok)
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2DeSerializeFMUstate(
    c: Fmi2Component,
    serialized: *const c_char,
    size: usize,
    state: *mut Fmi2FmuState,
) -> Fmi2Status {
    guard(c, Func::DeSerializeFMUstate, |i| {
        let data = in_slice(serialized as *const u8, size, "serializedState[]")?;
        let h = i.deserialize_fmu_state(data, existing(state)?)?;
        write_out(state, h as Fmi2FmuState, "FMUstate")?;
        Ok(Status::Ok)
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetDirectionalDerivative(
    c: Fmi2Component,
    v_unknown_ref: *const Fmi2ValueReference,
    n_unknown: usize,
    v_known_ref: *const Fmi2ValueReference,
    n_known: usize,
    dv_known: *const f64,
    dv_unknown: *mut f64,
) -> Fmi2Status {
    guard(c, Func::GetDirectionalDerivative, |i| {
        i.directional_derivative(
            in_slice(v_unknown_ref, n_unknown, "vUnknown_ref[]")?,
            in_slice(v_known_ref, n_known, "vKnown_ref[]")?,
            in_slice(dv_known, n_known, "dvKnown[]")?,
            out_slice(dv_unknown, n_unknown, "dvUnknown[]")?,
        )
    })
}

// ------------------------------------------------------------------------------------------
// Co-Simulation
// ------------------------------------------------------------------------------------------

#[no_mangle]
pub unsafe extern "C" fn fmi2SetRealInputDerivatives(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    nvr: usize,
    _order: *const c_int,
    _value: *const f64,
) -> Fmi2Status {
    guard(c, Func::SetRealInputDerivatives, |_| {
        match in_slice(vr, nvr, "vr[]")?.first() {
            None => Ok(Status::Ok),
            Some(v) => Err(format!(
                "value reference {v} is not an input (this FMU has no inputs)"
            )),
        }
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetRealOutputDerivatives(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    nvr: usize,
    order: *const c_int,
    value: *mut f64,
) -> Fmi2Status {
    guard(c, Func::GetRealOutputDerivatives, |i| {
        i.output_derivatives(
            in_slice(vr, nvr, "vr[]")?,
            in_slice(order, nvr, "order[]")?,
            out_slice(value, nvr, "value[]")?,
        )
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2DoStep(
    c: Fmi2Component,
    current_communication_point: f64,
    communication_step_size: f64,
    _no_set_fmu_state_prior_to_current_point: Fmi2Boolean,
) -> Fmi2Status {
    guard(c, Func::DoStep, |i| {
        i.do_step(current_communication_point, communication_step_size)
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2CancelStep(c: Fmi2Component) -> Fmi2Status {
    // Only allowed in StepInProgress, which this synchronous FMU never enters.
    guard(c, Func::CancelStep, |_| Ok(Status::Ok))
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetStatus(
    c: Fmi2Component,
    _kind: c_int,
    _value: *mut Fmi2Status,
) -> Fmi2Status {
    // fmi2DoStepStatus and fmi2PendingStatus exist only after fmi2Pending, never returned.
    guard(c, Func::GetStatus, |_| Ok(Status::Discard))
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetRealStatus(
    c: Fmi2Component,
    kind: c_int,
    value: *mut f64,
) -> Fmi2Status {
    guard(c, Func::GetRealStatus, |i| {
        let (s, v) = i.get_real_status(kind)?;
        write_out(value, v, "value")?;
        Ok(s)
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetIntegerStatus(
    c: Fmi2Component,
    _kind: c_int,
    _value: *mut c_int,
) -> Fmi2Status {
    guard(c, Func::GetIntegerStatus, |_| Ok(Status::Discard))
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetBooleanStatus(
    c: Fmi2Component,
    kind: c_int,
    value: *mut Fmi2Boolean,
) -> Fmi2Status {
    guard(c, Func::GetBooleanStatus, |i| {
        let (s, v) = i.get_boolean_status(kind)?;
        write_out(value, v as Fmi2Boolean, "value")?;
        Ok(s)
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetStringStatus(
    c: Fmi2Component,
    _kind: c_int,
    _value: *mut Fmi2String,
) -> Fmi2Status {
    guard(c, Func::GetStringStatus, |_| Ok(Status::Discard))
}

// ------------------------------------------------------------------------------------------
// Model Exchange (a Co-Simulation instance is refused these by the instance's call guard)
// ------------------------------------------------------------------------------------------

/// fmi2EventInfo.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default)]
pub struct EventInfoC {
    pub new_discrete_states_needed: Fmi2Boolean,
    pub terminate_simulation: Fmi2Boolean,
    pub nominals_of_continuous_states_changed: Fmi2Boolean,
    pub values_of_continuous_states_changed: Fmi2Boolean,
    pub next_event_time_defined: Fmi2Boolean,
    pub next_event_time: f64,
}

#[no_mangle]
pub unsafe extern "C" fn fmi2EnterEventMode(c: Fmi2Component) -> Fmi2Status {
    guard(c, Func::EnterEventMode, |i| i.enter_event_mode())
}

#[no_mangle]
pub unsafe extern "C" fn fmi2NewDiscreteStates(
    c: Fmi2Component,
    event_info: *mut EventInfoC,
) -> Fmi2Status {
    guard(c, Func::NewDiscreteStates, |i| {
        if event_info.is_null() {
            return Err("fmi2EventInfo is NULL".into());
        }
        let e = i.new_discrete_states()?;
        let info = EventInfoC {
            new_discrete_states_needed: e.new_discrete_states_needed as Fmi2Boolean,
            terminate_simulation: e.terminate_simulation as Fmi2Boolean,
            nominals_of_continuous_states_changed: e.nominals_of_continuous_states_changed
                as Fmi2Boolean,
            values_of_continuous_states_changed: e.values_of_continuous_states_changed
                as Fmi2Boolean,
            next_event_time_defined: e.next_event_time.is_some() as Fmi2Boolean,
            next_event_time: e.next_event_time.unwrap_or(0.0),
        };
        write_out(event_info, info, "fmi2EventInfo")?;
        Ok(Status::Ok)
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2EnterContinuousTimeMode(c: Fmi2Component) -> Fmi2Status {
    guard(c, Func::EnterContinuousTimeMode, |i| {
        i.enter_continuous_time_mode()
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2CompletedIntegratorStep(
    c: Fmi2Component,
    _no_set_fmu_state_prior_to_current_point: Fmi2Boolean,
    enter_event_mode: *mut Fmi2Boolean,
    terminate_simulation: *mut Fmi2Boolean,
) -> Fmi2Status {
    guard(c, Func::CompletedIntegratorStep, |i| {
        let (enter, terminate) = i.completed_integrator_step()?;
        write_out(enter_event_mode, enter as Fmi2Boolean, "enterEventMode")?;
        write_out(
            terminate_simulation,
            terminate as Fmi2Boolean,
            "terminateSimulation",
        )?;
        Ok(Status::Ok)
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SetTime(c: Fmi2Component, time: f64) -> Fmi2Status {
    guard(c, Func::SetTime, |i| i.set_time(time))
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SetContinuousStates(
    c: Fmi2Component,
    x: *const f64,
    nx: usize,
) -> Fmi2Status {
    guard(c, Func::SetContinuousStates, |i| {
        i.set_continuous_states(in_slice(x, nx, "x[]")?)
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetDerivatives(
    c: Fmi2Component,
    derivatives: *mut f64,
    nx: usize,
) -> Fmi2Status {
    guard(c, Func::GetDerivatives, |i| {
        i.derivatives(out_slice(derivatives, nx, "derivatives[]")?)
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetEventIndicators(
    c: Fmi2Component,
    event_indicators: *mut f64,
    ni: usize,
) -> Fmi2Status {
    guard(c, Func::GetEventIndicators, |i| {
        i.event_indicators(out_slice(event_indicators, ni, "eventIndicators[]")?)
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetContinuousStates(
    c: Fmi2Component,
    x: *mut f64,
    nx: usize,
) -> Fmi2Status {
    guard(c, Func::GetContinuousStates, |i| {
        i.continuous_states(out_slice(x, nx, "x[]")?)
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetNominalsOfContinuousStates(
    c: Fmi2Component,
    x_nominal: *mut f64,
    nx: usize,
) -> Fmi2Status {
    guard(c, Func::GetNominalsOfContinuousStates, |i| {
        i.nominals(out_slice(x_nominal, nx, "x_nominal[]")?)
    })
}
