//! The C ABI: the 44 `fmi2*` functions, generic over the model, and [`export_fmi2!`](crate::export_fmi2), which
//! gives them their C names for one model. With `fmi::ffi` (which the helpers and the shell
//! below come from) and `fmi3::abi`, the only modules with `unsafe`.
//!
//! - Every pointer from the host is turned into a reference, slice or string once, by an
//!   `unsafe fn` whose `# Safety` section says what the standard guarantees.
//! - Every instance function runs inside `guard`: it refuses a call on an instance that is
//!   already inside a call (a logger that calls back into the FMU), so no second `&mut`
//!   to an instance can exist; it catches every panic; errors go to the logger with "%s".
//! - fmi2FreeInstance from inside a call is deferred until that call returns.

use super::instance::{Instance, LogFn, Status};
use super::state::{Fmi2, Func};
use crate::fmi::ffi::{self, c_str, c_string, in_slice, out_slice, Shell};
use crate::fmi::model::{Interface, Model};
use std::ffi::{c_char, c_int, c_void, CString};
use std::panic::catch_unwind;
use std::ptr;

mod cs;
mod entry;
mod me;
pub use cs::*;
use entry::guard;
pub use entry::*;
pub use me::*;

const FMI2_MODEL_EXCHANGE: c_int = 0;
const FMI2_CO_SIMULATION: c_int = 1;

/// The host's logger and what it needs, kept by the instance.
#[derive(Clone)]
struct Logger {
    logger: LoggerFn,
    env: *mut c_void,
    name: CString,
}

impl Logger {
    /// Calls the host's logger with "%s" as the format, so no text is ever interpreted as a
    /// printf format.
    fn log(&self, status: Status, category: &str, msg: &str) {
        let category = c_string(category);
        let msg = c_string(msg);
        // SAFETY: `logger` is the host's fmi2CallbackLogger (non-NULL, checked at
        // instantiation); every string is NUL-terminated and outlives the call; the format
        // "%s" consumes exactly the one `char*` vararg passed.
        unsafe {
            (self.logger)(
                self.env,
                self.name.as_ptr(),
                status as Fmi2Status,
                category.as_ptr(),
                c"%s".as_ptr(),
                msg.as_ptr(),
            )
        }
    }

    fn boxed(&self) -> LogFn {
        let me = self.clone();
        Box::new(move |status, category, msg| me.log(status, category, msg))
    }
}

// ------------------------------------------------------------------------------------------
// Platform, creation and destruction
// ------------------------------------------------------------------------------------------

pub fn fmi2GetTypesPlatform() -> *const c_char {
    c"default".as_ptr()
}

pub fn fmi2GetVersion() -> *const c_char {
    c"2.0".as_ptr()
}

/// fmi2Instantiate. The interfaces are those modelDescription.xml declares, which the
/// export macro checks against the ones it was given at compile time.
///
/// # Safety
/// The caller guarantees: `instance_name` and `guid` are NULL or NUL-terminated strings;
/// `functions` is NULL or points to an fmi2CallbackFunctions whose `logger`, if not NULL, is
/// a function of the header's fmi2CallbackLogger type.
unsafe fn instantiate<M: Model>(
    instance_name: Fmi2String,
    fmu_type: c_int,
    guid: Fmi2String,
    functions: *const CallbackFunctions,
    logging_on: bool,
) -> Component {
    if functions.is_null() {
        return ptr::null_mut();
    }
    // SAFETY: non-NULL `functions` points to an fmi2CallbackFunctions by the standard; it is
    // copied here and not kept.
    let functions = unsafe { *functions };
    let Some(logger) = functions.logger else {
        return ptr::null_mut();
    };
    let env = functions.component_environment;
    // SAFETY: instanceName is a C string by the standard.
    let name = match unsafe { c_str(instance_name, "instanceName") } {
        Ok(n) => c_string(n),
        Err(e) => {
            let anon = Logger {
                logger,
                env,
                name: CString::default(),
            };
            anon.log(
                Status::Error,
                "logStatusError",
                &format!("fmi2Instantiate: {e}"),
            );
            return ptr::null_mut();
        }
    };
    let logger = Logger { logger, env, name };
    let fail = |msg: &str| {
        logger.log(
            Status::Error,
            "logStatusError",
            &format!("fmi2Instantiate: {msg}"),
        );
        ptr::null_mut()
    };
    let d = M::DESCRIPTION;
    // SAFETY: fmuGUID is a C string by the standard.
    match unsafe { c_str(guid, "fmuGUID") } {
        Ok(g) if g == d.guid => {}
        Ok(g) => {
            return fail(&format!(
                "fmuGUID {g} does not match this FMU's GUID {}",
                d.guid
            ))
        }
        Err(e) => return fail(&e.to_string()),
    }
    let kind = match fmu_type {
        FMI2_CO_SIMULATION if d.co_simulation => Interface::CoSimulation,
        FMI2_MODEL_EXCHANGE if d.model_exchange => Interface::ModelExchange,
        FMI2_CO_SIMULATION | FMI2_MODEL_EXCHANGE => {
            return fail(&format!("this FMU does not implement fmuType {fmu_type}"))
        }
        t => return fail(&format!("unknown fmuType {t}")),
    };
    let instance = Instance::<M>::new(kind, logger.boxed(), logging_on);
    Shell::into_raw(logger.boxed(), instance)
}

/// # Safety
/// The caller guarantees:
/// - `instance_name` is NULL or a NUL-terminated string.
/// - `fmu_guid` is NULL or a NUL-terminated string.
/// - `_fmu_resource_location` is NULL or a NUL-terminated string.
/// - `functions` is NULL or points to an fmi2CallbackFunctions whose `logger`, if not NULL,
///   is a function of the header's fmi2CallbackLogger type.
pub unsafe fn fmi2Instantiate<M: Model>(
    (instance_name, fmu_type, fmu_guid, _fmu_resource_location, functions, _visible, logging_on): args::fmi2Instantiate,
) -> Component {
    catch_unwind(|| {
        // SAFETY: forwarded contract.
        unsafe {
            instantiate::<M>(
                instance_name,
                fmu_type,
                fmu_guid,
                functions,
                logging_on != 0,
            )
        }
    })
    .unwrap_or(ptr::null_mut())
}

/// # Safety
/// `c` is NULL or a live component of this `M`; it is not used after this call.
pub unsafe fn fmi2FreeInstance<M: Model>((c,): args::fmi2FreeInstance) {
    // SAFETY: forwarded contract.
    unsafe { ffi::free::<M, Fmi2>(c) }
}

/// # Safety
/// The caller guarantees:
/// - `c` is NULL or an instance that this FMU's fmi2Instantiate returned and fmi2FreeInstance
///   has not freed, and no other call on that instance runs at the same time.
/// - `categories` is NULL or valid for `n_categories` values of `Fmi2String` to be read.
pub unsafe fn fmi2SetDebugLogging<M: Model>(
    (c, logging_on, n_categories, categories): args::fmi2SetDebugLogging,
) -> Fmi2Status {
    // SAFETY: the caller meets the `# Safety` above: what guard and the pointer helpers
    // need (they check NULL and lengths before they make a reference).
    unsafe {
        guard::<M>(c, Func::SetDebugLogging, |i| {
            let ptrs = in_slice(categories, n_categories, "categories[]")?;
            let names = ptrs
                .iter()
                .map(|p| c_str(*p, "category"))
                .collect::<Result<Vec<_>, _>>()?;
            i.set_debug_logging(logging_on != 0, &names)
        })
    }
}

// ------------------------------------------------------------------------------------------
// Initialization, termination, reset
// ------------------------------------------------------------------------------------------

/// # Safety
/// The caller guarantees:
/// - `c` is NULL or an instance that this FMU's fmi2Instantiate returned and fmi2FreeInstance
///   has not freed, and no other call on that instance runs at the same time.
pub unsafe fn fmi2SetupExperiment<M: Model>(
    (c, tolerance_defined, tolerance, start_time, stop_time_defined, stop_time): args::fmi2SetupExperiment,
) -> Fmi2Status {
    // SAFETY: the caller meets the `# Safety` above: what guard and the pointer helpers
    // need (they check NULL and lengths before they make a reference).
    unsafe {
        guard::<M>(c, Func::SetupExperiment, |i| {
            i.setup_experiment(
                (tolerance_defined != 0).then_some(tolerance),
                start_time,
                (stop_time_defined != 0).then_some(stop_time),
            )
        })
    }
}

/// # Safety
/// The caller guarantees:
/// - `c` is NULL or an instance that this FMU's fmi2Instantiate returned and fmi2FreeInstance
///   has not freed, and no other call on that instance runs at the same time.
pub unsafe fn fmi2EnterInitializationMode<M: Model>(
    (c,): args::fmi2EnterInitializationMode,
) -> Fmi2Status {
    // SAFETY: the caller meets the `# Safety` above: what guard and the pointer helpers
    // need (they check NULL and lengths before they make a reference).
    unsafe {
        guard::<M>(c, Func::EnterInitializationMode, |i| {
            i.enter_initialization_mode()
        })
    }
}

/// # Safety
/// The caller guarantees:
/// - `c` is NULL or an instance that this FMU's fmi2Instantiate returned and fmi2FreeInstance
///   has not freed, and no other call on that instance runs at the same time.
pub unsafe fn fmi2ExitInitializationMode<M: Model>(
    (c,): args::fmi2ExitInitializationMode,
) -> Fmi2Status {
    // SAFETY: the caller meets the `# Safety` above: what guard and the pointer helpers
    // need (they check NULL and lengths before they make a reference).
    unsafe {
        guard::<M>(c, Func::ExitInitializationMode, |i| {
            i.exit_initialization_mode()
        })
    }
}

/// # Safety
/// The caller guarantees:
/// - `c` is NULL or an instance that this FMU's fmi2Instantiate returned and fmi2FreeInstance
///   has not freed, and no other call on that instance runs at the same time.
pub unsafe fn fmi2Terminate<M: Model>((c,): args::fmi2Terminate) -> Fmi2Status {
    // SAFETY: the caller meets the `# Safety` above: what guard and the pointer helpers
    // need (they check NULL and lengths before they make a reference).
    unsafe { guard::<M>(c, Func::Terminate, |i| i.terminate()) }
}

/// # Safety
/// The caller guarantees:
/// - `c` is NULL or an instance that this FMU's fmi2Instantiate returned and fmi2FreeInstance
///   has not freed, and no other call on that instance runs at the same time.
pub unsafe fn fmi2Reset<M: Model>((c,): args::fmi2Reset) -> Fmi2Status {
    // SAFETY: the caller meets the `# Safety` above: what guard and the pointer helpers
    // need (they check NULL and lengths before they make a reference).
    unsafe { guard::<M>(c, Func::Reset, |i| i.reset()) }
}

// ------------------------------------------------------------------------------------------
// Getting and setting values
// ------------------------------------------------------------------------------------------

/// # Safety
/// The caller guarantees:
/// - `c` is NULL or an instance that this FMU's fmi2Instantiate returned and fmi2FreeInstance
///   has not freed, and no other call on that instance runs at the same time.
/// - `vr` is NULL or valid for `nvr` values of `ValueReference` to be read.
/// - `value` is NULL or valid for `nvr` values of `f64` to be written.
pub unsafe fn fmi2GetReal<M: Model>((c, vr, nvr, value): args::fmi2GetReal) -> Fmi2Status {
    // SAFETY: the caller meets the `# Safety` above: what guard and the pointer helpers
    // need (they check NULL and lengths before they make a reference).
    unsafe {
        guard::<M>(c, Func::GetReal, |i| {
            i.get_real(
                in_slice(vr, nvr, "vr[]")?,
                out_slice(value, nvr, "value[]")?,
            )
        })
    }
}

/// # Safety
/// The caller guarantees:
/// - `c` is NULL or an instance that this FMU's fmi2Instantiate returned and fmi2FreeInstance
///   has not freed, and no other call on that instance runs at the same time.
/// - `vr` is NULL or valid for `nvr` values of `ValueReference` to be read.
/// - `value` is NULL or valid for `nvr` values of `c_int` to be written.
pub unsafe fn fmi2GetInteger<M: Model>((c, vr, nvr, value): args::fmi2GetInteger) -> Fmi2Status {
    // SAFETY: the caller meets the `# Safety` above: what guard and the pointer helpers
    // need (they check NULL and lengths before they make a reference).
    unsafe {
        guard::<M>(c, Func::GetInteger, |i| {
            i.get_integer(
                in_slice(vr, nvr, "vr[]")?,
                out_slice(value, nvr, "value[]")?,
            )
        })
    }
}

/// # Safety
/// The caller guarantees:
/// - `c` is NULL or an instance that this FMU's fmi2Instantiate returned and fmi2FreeInstance
///   has not freed, and no other call on that instance runs at the same time.
/// - `vr` is NULL or valid for `nvr` values of `ValueReference` to be read.
/// - `value` is NULL or valid for `nvr` values of `Fmi2Boolean` to be written.
pub unsafe fn fmi2GetBoolean<M: Model>((c, vr, nvr, value): args::fmi2GetBoolean) -> Fmi2Status {
    // SAFETY: the caller meets the `# Safety` above: what guard and the pointer helpers
    // need (they check NULL and lengths before they make a reference).
    unsafe {
        guard::<M>(c, Func::GetBoolean, |i| {
            i.get_boolean(
                in_slice(vr, nvr, "vr[]")?,
                out_slice(value, nvr, "value[]")?,
            )
        })
    }
}

/// # Safety
/// The caller guarantees:
/// - `c` is NULL or an instance that this FMU's fmi2Instantiate returned and fmi2FreeInstance
///   has not freed, and no other call on that instance runs at the same time.
/// - `vr` is NULL or valid for `nvr` values of `ValueReference` to be read.
/// - `value` is NULL or valid for `nvr` values of `Fmi2String` to be written.
pub unsafe fn fmi2GetString<M: Model>((c, vr, nvr, value): args::fmi2GetString) -> Fmi2Status {
    // SAFETY: the caller meets the `# Safety` above: what guard and the pointer helpers
    // need (they check NULL and lengths before they make a reference).
    unsafe {
        guard::<M>(c, Func::GetString, |i| {
            out_slice(value, nvr, "value[]")?;
            i.check_string_vrs(in_slice(vr, nvr, "vr[]")?)
        })
    }
}

/// # Safety
/// The caller guarantees:
/// - `c` is NULL or an instance that this FMU's fmi2Instantiate returned and fmi2FreeInstance
///   has not freed, and no other call on that instance runs at the same time.
/// - `vr` is NULL or valid for `nvr` values of `ValueReference` to be read.
/// - `value` is NULL or valid for `nvr` values of `f64` to be read.
pub unsafe fn fmi2SetReal<M: Model>((c, vr, nvr, value): args::fmi2SetReal) -> Fmi2Status {
    // SAFETY: the caller meets the `# Safety` above: what guard and the pointer helpers
    // need (they check NULL and lengths before they make a reference).
    unsafe {
        guard::<M>(c, Func::SetReal, |i| {
            i.set_real(in_slice(vr, nvr, "vr[]")?, in_slice(value, nvr, "value[]")?)
        })
    }
}

/// # Safety
/// The caller guarantees:
/// - `c` is NULL or an instance that this FMU's fmi2Instantiate returned and fmi2FreeInstance
///   has not freed, and no other call on that instance runs at the same time.
/// - `vr` is NULL or valid for `nvr` values of `ValueReference` to be read.
/// - `value` is NULL or valid for `nvr` values of `c_int` to be read.
pub unsafe fn fmi2SetInteger<M: Model>((c, vr, nvr, value): args::fmi2SetInteger) -> Fmi2Status {
    // SAFETY: the caller meets the `# Safety` above: what guard and the pointer helpers
    // need (they check NULL and lengths before they make a reference).
    unsafe {
        guard::<M>(c, Func::SetInteger, |i| {
            i.set_integer(in_slice(vr, nvr, "vr[]")?, in_slice(value, nvr, "value[]")?)
        })
    }
}

/// # Safety
/// The caller guarantees:
/// - `c` is NULL or an instance that this FMU's fmi2Instantiate returned and fmi2FreeInstance
///   has not freed, and no other call on that instance runs at the same time.
/// - `vr` is NULL or valid for `nvr` values of `ValueReference` to be read.
/// - `value` is NULL or valid for `nvr` values of `Fmi2Boolean` to be read.
pub unsafe fn fmi2SetBoolean<M: Model>((c, vr, nvr, value): args::fmi2SetBoolean) -> Fmi2Status {
    // SAFETY: the caller meets the `# Safety` above: what guard and the pointer helpers
    // need (they check NULL and lengths before they make a reference).
    unsafe {
        guard::<M>(c, Func::SetBoolean, |i| {
            i.set_boolean(in_slice(vr, nvr, "vr[]")?, in_slice(value, nvr, "value[]")?)
        })
    }
}

/// # Safety
/// The caller guarantees:
/// - `c` is NULL or an instance that this FMU's fmi2Instantiate returned and fmi2FreeInstance
///   has not freed, and no other call on that instance runs at the same time.
/// - `vr` is NULL or valid for `nvr` values of `ValueReference` to be read.
/// - `value` is NULL or valid for `nvr` values of `Fmi2String` to be read.
pub unsafe fn fmi2SetString<M: Model>((c, vr, nvr, value): args::fmi2SetString) -> Fmi2Status {
    // SAFETY: the caller meets the `# Safety` above: what guard and the pointer helpers
    // need (they check NULL and lengths before they make a reference).
    unsafe {
        guard::<M>(c, Func::SetString, |i| {
            in_slice(value, nvr, "value[]")?;
            i.check_string_vrs(in_slice(vr, nvr, "vr[]")?)
        })
    }
}

// ------------------------------------------------------------------------------------------
// FMU states and derivatives
// ------------------------------------------------------------------------------------------

/// # Safety
/// The caller guarantees:
/// - `c` is NULL or an instance that this FMU's fmi2Instantiate returned and fmi2FreeInstance
///   has not freed, and no other call on that instance runs at the same time.
/// - `state` is NULL or valid for one `FmuState` to be written.
pub unsafe fn fmi2GetFMUstate<M: Model>((c, state): args::fmi2GetFMUstate) -> Fmi2Status {
    // SAFETY: the caller meets the `# Safety` above: what guard and the pointer helpers
    // need (they check NULL and lengths before they make a reference).
    unsafe { guard::<M>(c, Func::GetFMUstate, |i| ffi::get_fmu_state(i, state)) }
}

/// # Safety
/// The caller guarantees:
/// - `c` is NULL or an instance that this FMU's fmi2Instantiate returned and fmi2FreeInstance
///   has not freed, and no other call on that instance runs at the same time.
/// - `state` may be any value: FMU states are handles, looked up and never dereferenced.
pub unsafe fn fmi2SetFMUstate<M: Model>((c, state): args::fmi2SetFMUstate) -> Fmi2Status {
    // SAFETY: the caller meets the `# Safety` above: what guard and the pointer helpers
    // need (they check NULL and lengths before they make a reference).
    unsafe { guard::<M>(c, Func::SetFMUstate, |i| ffi::set_fmu_state(i, state)) }
}

/// # Safety
/// The caller guarantees:
/// - `c` is NULL or an instance that this FMU's fmi2Instantiate returned and fmi2FreeInstance
///   has not freed, and no other call on that instance runs at the same time.
/// - `state` is NULL or valid for one `FmuState` to be written.
pub unsafe fn fmi2FreeFMUstate<M: Model>((c, state): args::fmi2FreeFMUstate) -> Fmi2Status {
    // SAFETY: the caller meets the `# Safety` above: what guard and the pointer helpers
    // need (they check NULL and lengths before they make a reference).
    unsafe { guard::<M>(c, Func::FreeFMUstate, |i| ffi::free_fmu_state(i, state)) }
}

/// # Safety
/// The caller guarantees:
/// - `c` is NULL or an instance that this FMU's fmi2Instantiate returned and fmi2FreeInstance
///   has not freed, and no other call on that instance runs at the same time.
/// - `state` may be any value: FMU states are handles, looked up and never dereferenced.
/// - `size` is NULL or valid for one `usize` to be written.
pub unsafe fn fmi2SerializedFMUstateSize<M: Model>(
    (c, state, size): args::fmi2SerializedFMUstateSize,
) -> Fmi2Status {
    // SAFETY: the caller meets the `# Safety` above: what guard and the pointer helpers
    // need (they check NULL and lengths before they make a reference).
    unsafe {
        guard::<M>(c, Func::SerializedFMUstateSize, |i| {
            ffi::serialized_size(i, state, size)
        })
    }
}

/// # Safety
/// The caller guarantees:
/// - `c` is NULL or an instance that this FMU's fmi2Instantiate returned and fmi2FreeInstance
///   has not freed, and no other call on that instance runs at the same time.
/// - `state` may be any value: FMU states are handles, looked up and never dereferenced.
/// - `serialized` is NULL or valid for `size` values of `c_char` to be written.
pub unsafe fn fmi2SerializeFMUstate<M: Model>(
    (c, state, serialized, size): args::fmi2SerializeFMUstate,
) -> Fmi2Status {
    // SAFETY: the caller meets the `# Safety` above: what guard and the pointer helpers
    // need (they check NULL and lengths before they make a reference).
    unsafe {
        guard::<M>(c, Func::SerializeFMUstate, |i| {
            ffi::serialize(i, state, serialized as *mut u8, size)
        })
    }
}

/// # Safety
/// The caller guarantees:
/// - `c` is NULL or an instance that this FMU's fmi2Instantiate returned and fmi2FreeInstance
///   has not freed, and no other call on that instance runs at the same time.
/// - `serialized` is NULL or valid for `size` values of `c_char` to be read.
/// - `state` is NULL or valid for one `FmuState` to be written.
pub unsafe fn fmi2DeSerializeFMUstate<M: Model>(
    (c, serialized, size, state): args::fmi2DeSerializeFMUstate,
) -> Fmi2Status {
    // SAFETY: the caller meets the `# Safety` above: what guard and the pointer helpers
    // need (they check NULL and lengths before they make a reference).
    unsafe {
        guard::<M>(c, Func::DeSerializeFMUstate, |i| {
            ffi::deserialize(i, serialized as *const u8, size, state)
        })
    }
}

/// # Safety
/// The caller guarantees:
/// - `c` is NULL or an instance that this FMU's fmi2Instantiate returned and fmi2FreeInstance
///   has not freed, and no other call on that instance runs at the same time.
/// - `v_unknown_ref` is NULL or valid for `n_unknown` values of `ValueReference` to be read.
/// - `v_known_ref` is NULL or valid for `n_known` values of `ValueReference` to be read.
/// - `dv_known` is NULL or valid for `n_known` values of `f64` to be read.
/// - `dv_unknown` is NULL or valid for `n_unknown` values of `f64` to be written.
pub unsafe fn fmi2GetDirectionalDerivative<M: Model>(
    (c, v_unknown_ref, n_unknown, v_known_ref, n_known, dv_known, dv_unknown): args::fmi2GetDirectionalDerivative,
) -> Fmi2Status {
    // SAFETY: the caller meets the `# Safety` above: what guard and the pointer helpers
    // need (they check NULL and lengths before they make a reference).
    unsafe {
        guard::<M>(c, Func::GetDirectionalDerivative, |i| {
            i.directional_derivative(
                in_slice(v_unknown_ref, n_unknown, "vUnknown_ref[]")?,
                in_slice(v_known_ref, n_known, "vKnown_ref[]")?,
                in_slice(dv_known, n_known, "dvKnown[]")?,
                out_slice(dv_unknown, n_unknown, "dvUnknown[]")?,
            )
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_platform_and_version_are_the_standards_strings() {
        use std::ffi::CStr;
        // SAFETY: both return pointers to static NUL-terminated strings.
        let (platform, version) = unsafe {
            (
                CStr::from_ptr(fmi2GetTypesPlatform()),
                CStr::from_ptr(fmi2GetVersion()),
            )
        };
        assert_eq!((platform, version), (c"default", c"2.0"));
    }
}
