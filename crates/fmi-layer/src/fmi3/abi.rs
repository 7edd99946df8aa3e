//! The C ABI of FMI 3.0: the `fmi3*` functions, generic over the model, which
//! [`export_fmi3!`](crate::export_fmi3) gives their C names for one model. Pointers become
//! references, slices and strings through [`crate::fmi::ffi`], and every instance function
//! runs inside its guard (reentrancy refused, panics caught, a deferred free).
//!
//! What the models have: Float64 (Real), Int32 (Integer), Int64 (Enumeration, section
//! 2.4.7.3 of the standard) and Boolean variables, all scalars. The functions of the other
//! types answer fmi3OK for no value references and fmi3Error naming the first one
//! otherwise; those of what the FMUs do not declare (clocks, Configuration Mode,
//! Scheduled Execution, intermediate update) are refused with fmi3Error. Co-Simulation has
//! Event Mode (eventModeUsed) and early return at the model's events.

use super::state::{Fmi3, Func};
use super::Instance;
use crate::fmi::call::CallError;
use crate::fmi::ffi::Shell;
use crate::fmi::ffi::{self, c_str, c_string, in_slice, out_slice, required, write_out};
use crate::fmi::instance::{CallResult, CsOptions, Done, LogFn, Status};
use crate::fmi::model::{EventInfo, Interface, Model, ModelExchange};
use std::ffi::{c_char, c_void};
use std::panic::catch_unwind;
use std::ptr;

mod cs;
mod entry;
mod me;
mod values;
pub use cs::*;
use entry::guard;
pub use entry::*;
pub use me::*;
pub use values::*;

/// The host's logger and its environment, kept by the instance, and the instance's name.
#[derive(Clone)]
struct Logger {
    log_message: LogMessageFn,
    env: *mut c_void,
    /// "<instanceName>: " (empty until the name is known): fmi3LogMessageCallback has no
    /// instance name, so a drogue's message and a main's would look alike without it.
    name: String,
}

impl Logger {
    /// Calls the host's logger (FMI 3.0 passes the message itself; there is no format),
    /// the message after the instance's name.
    fn log(&self, status: Status, category: &str, msg: &str) {
        let msg = format!("{}{msg}", self.name);
        let (category, msg) = (c_string(category), c_string(&msg));
        // SAFETY: `log_message` is the host's fmi3LogMessageCallback (non-NULL, checked at
        // instantiation); both strings are NUL-terminated and outlive the call.
        unsafe {
            (self.log_message)(
                self.env,
                status as Fmi3Status,
                category.as_ptr(),
                msg.as_ptr(),
            )
        }
    }

    fn boxed(&self) -> LogFn {
        let me = self.clone();
        Box::new(move |status, category, msg| me.log(status, category, msg))
    }
}

pub fn fmi3GetVersion() -> *const c_char {
    c"3.0".as_ptr()
}

/// What fmi3InstantiateCoSimulation asks for beyond the common arguments.
#[derive(Clone, Copy)]
struct CsArgs {
    options: CsOptions,
    n_required_intermediate: usize,
}

/// fmi3InstantiateModelExchange and fmi3InstantiateCoSimulation.
///
/// # Safety
/// The caller guarantees: `instance_name` and `token` are NULL or NUL-terminated strings;
/// `log_message` is None or a function of the header's fmi3LogMessageCallback type; `env`
/// may be any pointer (it is only passed back to `log_message`).
unsafe fn instantiate<M: Model>(
    kind: Interface,
    instance_name: Fmi3String,
    token: Fmi3String,
    logging_on: bool,
    env: *mut c_void,
    log_message: Option<LogMessageFn>,
    cs: Option<CsArgs>,
) -> Fmi3Instance {
    let Some(log_message) = log_message else {
        return ptr::null_mut();
    };
    // SAFETY: instanceName is a C string by the standard (checked again below).
    let name =
        unsafe { c_str(instance_name, "instanceName") }.map_or(String::new(), |n| format!("{n}: "));
    let logger = Logger {
        log_message,
        env,
        name,
    };
    let fail = |msg: &str| {
        let msg = format!("fmi3Instantiate: {msg}");
        logger.log(Status::Error, "logStatusError", &msg);
        ptr::null_mut()
    };
    let d = M::DESCRIPTION;
    // SAFETY: instanceName and instantiationToken are C strings by the standard.
    if let Err(e) = unsafe { c_str(instance_name, "instanceName") } {
        return fail(&e.to_string());
    }
    // SAFETY: as above.
    match unsafe { c_str(token, "instantiationToken") } {
        Ok(t) if t == d.guid => {}
        Ok(t) => {
            return fail(&format!(
                "instantiationToken {t} does not match this FMU's {}",
                d.guid
            ))
        }
        Err(e) => return fail(&e.to_string()),
    }
    let declared = match kind {
        Interface::CoSimulation => d.co_simulation,
        Interface::ModelExchange => d.model_exchange,
    };
    if !declared {
        return fail(&format!("this FMU does not provide {kind:?}"));
    }
    // Co-Simulation's Event Mode runs the model's event update (fmi3UpdateDiscreteStates),
    // which a model without Model Exchange does not have: its XML says hasEventMode="false"
    if cs.is_some_and(|cs| cs.options.event_mode_used) && !d.model_exchange {
        return fail("eventModeUsed, but this FMU has no Event Mode (hasEventMode=\"false\")");
    }
    if cs.is_some_and(|cs| cs.n_required_intermediate > 0) {
        return fail(
            "requiredIntermediateVariables given, but this FMU provides no intermediate update",
        );
    }
    let mut instance = Instance::<M>::new(kind, logger.boxed(), logging_on);
    if let Some(cs) = cs {
        instance.cs_options = cs.options;
    }
    Shell::into_raw(logger.boxed(), instance)
}

/// # Safety
/// The caller guarantees:
/// - `instance_name` is NULL or a NUL-terminated string.
/// - `instantiation_token` is NULL or a NUL-terminated string.
/// - `_resource_path` is NULL or a NUL-terminated string.
/// - `instance_environment` may be any pointer: it is only passed back to `log_message`.
/// - `log_message` is None or a function of the header's fmi3LogMessageCallback type.
pub unsafe fn fmi3InstantiateModelExchange<M: Model>(
    (
        instance_name,
        instantiation_token,
        _resource_path,
        _visible,
        logging_on,
        instance_environment,
        log_message,
    ): args::fmi3InstantiateModelExchange,
) -> Fmi3Instance {
    catch_unwind(|| {
        // SAFETY: forwarded contract.
        unsafe {
            instantiate::<M>(
                Interface::ModelExchange,
                instance_name,
                instantiation_token,
                logging_on != 0,
                instance_environment,
                log_message,
                None,
            )
        }
    })
    .unwrap_or(ptr::null_mut())
}

/// # Safety
/// The caller guarantees:
/// - `instance_name` is NULL or a NUL-terminated string.
/// - `instantiation_token` is NULL or a NUL-terminated string.
/// - `_resource_path` is NULL or a NUL-terminated string.
/// - `_required_intermediate_variables` is NULL or valid for `n_required_intermediate_variables` values of `ValueReference` to be read.
/// - `instance_environment` may be any pointer: it is only passed back to `log_message`.
/// - `log_message` is None or a function of the header's fmi3LogMessageCallback type.
/// - `_intermediate_update` may be anything: it is never called.
pub unsafe fn fmi3InstantiateCoSimulation<M: Model>(
    (
        instance_name,
        instantiation_token,
        _resource_path,
        _visible,
        logging_on,
        event_mode_used,
        early_return_allowed,
        _required_intermediate_variables,
        n_required_intermediate_variables,
        instance_environment,
        log_message,
        _intermediate_update,
    ): args::fmi3InstantiateCoSimulation,
) -> Fmi3Instance {
    let cs = CsArgs {
        options: CsOptions {
            event_mode_used: event_mode_used != 0,
            early_return_allowed: early_return_allowed != 0,
        },
        n_required_intermediate: n_required_intermediate_variables,
    };
    catch_unwind(|| {
        // SAFETY: forwarded contract.
        unsafe {
            instantiate::<M>(
                Interface::CoSimulation,
                instance_name,
                instantiation_token,
                logging_on != 0,
                instance_environment,
                log_message,
                Some(cs),
            )
        }
    })
    .unwrap_or(ptr::null_mut())
}

/// Scheduled Execution is not provided: no instance (the standard's answer is NULL).
pub fn fmi3InstantiateScheduledExecution<M: Model>(
    _: args::fmi3InstantiateScheduledExecution,
) -> Fmi3Instance {
    ptr::null_mut()
}

/// # Safety
/// `c` is NULL or a live instance of this `M`; it is not used after this call.
pub unsafe fn fmi3FreeInstance<M: Model>((c,): args::fmi3FreeInstance) {
    // SAFETY: forwarded contract.
    unsafe { ffi::free::<M, Fmi3>(c) }
}

/// # Safety
/// The caller guarantees:
/// - `c` is NULL or an instance that this FMU's fmi3Instantiate* returned and fmi3FreeInstance
///   has not freed, and no other call on that instance runs at the same time.
/// - `categories` is NULL or valid for `n_categories` values of `Fmi3String` to be read.
pub unsafe fn fmi3SetDebugLogging<M: Model>(
    (c, logging_on, n_categories, categories): args::fmi3SetDebugLogging,
) -> Fmi3Status {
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

/// fmi3EnterInitializationMode: the experiment (FMI 2.0's fmi2SetupExperiment) and the mode.
///
/// # Safety
/// The caller guarantees:
/// - `c` is NULL or an instance that this FMU's fmi3Instantiate* returned and fmi3FreeInstance
///   has not freed, and no other call on that instance runs at the same time.
pub unsafe fn fmi3EnterInitializationMode<M: Model>(
    (c, tolerance_defined, tolerance, start_time, stop_time_defined, stop_time): args::fmi3EnterInitializationMode,
) -> Fmi3Status {
    // SAFETY: the caller meets the `# Safety` above: what guard and the pointer helpers
    // need (they check NULL and lengths before they make a reference).
    unsafe {
        guard::<M>(c, Func::EnterInitializationMode, |i| {
            i.setup_experiment(
                (tolerance_defined != 0).then_some(tolerance),
                start_time,
                (stop_time_defined != 0).then_some(stop_time),
            )?;
            i.enter_initialization_mode()
        })
    }
}

/// # Safety
/// The caller guarantees:
/// - `c` is NULL or an instance that this FMU's fmi3Instantiate* returned and fmi3FreeInstance
///   has not freed, and no other call on that instance runs at the same time.
pub unsafe fn fmi3ExitInitializationMode<M: Model>(
    (c,): args::fmi3ExitInitializationMode,
) -> Fmi3Status {
    // SAFETY: the caller meets the `# Safety` above: what guard and the pointer helpers
    // need (they check NULL and lengths before they make a reference).
    unsafe {
        guard::<M>(c, Func::ExitInitializationMode, |i| {
            i.exit_initialization_mode3()
        })
    }
}

/// Event Mode: Model Exchange's, and Co-Simulation's with eventModeUsed.
///
/// # Safety
/// The caller guarantees:
/// - `c` is NULL or an instance that this FMU's fmi3Instantiate* returned and fmi3FreeInstance
///   has not freed, and no other call on that instance runs at the same time.
pub unsafe fn fmi3EnterEventMode<M: Model>((c,): args::fmi3EnterEventMode) -> Fmi3Status {
    // SAFETY: the caller meets the `# Safety` above: what guard and the pointer helpers
    // need (they check NULL and lengths before they make a reference).
    unsafe { guard::<M>(c, Func::EnterEventMode, |i| i.enter_event_mode3()) }
}

/// # Safety
/// The caller guarantees:
/// - `c` is NULL or an instance that this FMU's fmi3Instantiate* returned and fmi3FreeInstance
///   has not freed, and no other call on that instance runs at the same time.
pub unsafe fn fmi3Terminate<M: Model>((c,): args::fmi3Terminate) -> Fmi3Status {
    // SAFETY: the caller meets the `# Safety` above: what guard and the pointer helpers
    // need (they check NULL and lengths before they make a reference).
    unsafe { guard::<M>(c, Func::Terminate, |i| i.terminate()) }
}

/// # Safety
/// The caller guarantees:
/// - `c` is NULL or an instance that this FMU's fmi3Instantiate* returned and fmi3FreeInstance
///   has not freed, and no other call on that instance runs at the same time.
pub unsafe fn fmi3Reset<M: Model>((c,): args::fmi3Reset) -> Fmi3Status {
    // SAFETY: the caller meets the `# Safety` above: what guard and the pointer helpers
    // need (they check NULL and lengths before they make a reference).
    unsafe { guard::<M>(c, Func::Reset, |i| i.reset()) }
}

// ------------------------------------------------------------------------------------------
// FMU states and derivatives
// ------------------------------------------------------------------------------------------

/// # Safety
/// The caller guarantees:
/// - `c` is NULL or an instance that this FMU's fmi3Instantiate* returned and fmi3FreeInstance
///   has not freed, and no other call on that instance runs at the same time.
/// - `state` is NULL or valid for one `FmuState` to be written.
pub unsafe fn fmi3GetFMUState<M: Model>((c, state): args::fmi3GetFMUState) -> Fmi3Status {
    // SAFETY: the caller meets the `# Safety` above: what guard and the pointer helpers
    // need (they check NULL and lengths before they make a reference).
    unsafe { guard::<M>(c, Func::GetFMUState, |i| ffi::get_fmu_state(i, state)) }
}

/// # Safety
/// The caller guarantees:
/// - `c` is NULL or an instance that this FMU's fmi3Instantiate* returned and fmi3FreeInstance
///   has not freed, and no other call on that instance runs at the same time.
/// - `state` may be any value: FMU states are handles, looked up and never dereferenced.
pub unsafe fn fmi3SetFMUState<M: Model>((c, state): args::fmi3SetFMUState) -> Fmi3Status {
    // SAFETY: the caller meets the `# Safety` above: what guard and the pointer helpers
    // need (they check NULL and lengths before they make a reference).
    unsafe { guard::<M>(c, Func::SetFMUState, |i| ffi::set_fmu_state(i, state)) }
}

/// # Safety
/// The caller guarantees:
/// - `c` is NULL or an instance that this FMU's fmi3Instantiate* returned and fmi3FreeInstance
///   has not freed, and no other call on that instance runs at the same time.
/// - `state` is NULL or valid for one `FmuState` to be written.
pub unsafe fn fmi3FreeFMUState<M: Model>((c, state): args::fmi3FreeFMUState) -> Fmi3Status {
    // SAFETY: the caller meets the `# Safety` above: what guard and the pointer helpers
    // need (they check NULL and lengths before they make a reference).
    unsafe { guard::<M>(c, Func::FreeFMUState, |i| ffi::free_fmu_state(i, state)) }
}

/// # Safety
/// The caller guarantees:
/// - `c` is NULL or an instance that this FMU's fmi3Instantiate* returned and fmi3FreeInstance
///   has not freed, and no other call on that instance runs at the same time.
/// - `state` may be any value: FMU states are handles, looked up and never dereferenced.
/// - `size` is NULL or valid for one `usize` to be written.
pub unsafe fn fmi3SerializedFMUStateSize<M: Model>(
    (c, state, size): args::fmi3SerializedFMUStateSize,
) -> Fmi3Status {
    // SAFETY: the caller meets the `# Safety` above: what guard and the pointer helpers
    // need (they check NULL and lengths before they make a reference).
    unsafe {
        guard::<M>(c, Func::SerializedFMUStateSize, |i| {
            ffi::serialized_size(i, state, size)
        })
    }
}

/// # Safety
/// The caller guarantees:
/// - `c` is NULL or an instance that this FMU's fmi3Instantiate* returned and fmi3FreeInstance
///   has not freed, and no other call on that instance runs at the same time.
/// - `state` may be any value: FMU states are handles, looked up and never dereferenced.
/// - `serialized` is NULL or valid for `size` values of `u8` to be written.
pub unsafe fn fmi3SerializeFMUState<M: Model>(
    (c, state, serialized, size): args::fmi3SerializeFMUState,
) -> Fmi3Status {
    // SAFETY: the caller meets the `# Safety` above: what guard and the pointer helpers
    // need (they check NULL and lengths before they make a reference).
    unsafe {
        guard::<M>(c, Func::SerializeFMUState, |i| {
            ffi::serialize(i, state, serialized, size)
        })
    }
}

/// # Safety
/// The caller guarantees:
/// - `c` is NULL or an instance that this FMU's fmi3Instantiate* returned and fmi3FreeInstance
///   has not freed, and no other call on that instance runs at the same time.
/// - `serialized` is NULL or valid for `size` values of `u8` to be read.
/// - `state` is NULL or valid for one `FmuState` to be written.
pub unsafe fn fmi3DeserializeFMUState<M: Model>(
    (c, serialized, size, state): args::fmi3DeserializeFMUState,
) -> Fmi3Status {
    // SAFETY: the caller meets the `# Safety` above: what guard and the pointer helpers
    // need (they check NULL and lengths before they make a reference).
    unsafe {
        guard::<M>(c, Func::DeserializeFMUState, |i| {
            ffi::deserialize(i, serialized, size, state)
        })
    }
}

/// The lengths of a partial-derivative call: the seed and the sensitivity have one value
/// per known and per unknown element (directional) or the other way round (adjoint).
fn partial_lengths(n_seed: usize, want_seed: usize, n_sens: usize, want_sens: usize) -> CallResult {
    if n_seed == want_seed && n_sens == want_sens {
        Ok(Done::Ok)
    } else {
        Err(CallError::Argument(format!(
            "nSeed = {n_seed} and nSensitivity = {n_sens} must be {want_seed} and {want_sens}"
        )))
    }
}

/// # Safety
/// The caller guarantees:
/// - `c` is NULL or an instance that this FMU's fmi3Instantiate* returned and fmi3FreeInstance
///   has not freed, and no other call on that instance runs at the same time.
/// - `unknowns` is NULL or valid for `n_unknowns` values of `ValueReference` to be read.
/// - `knowns` is NULL or valid for `n_knowns` values of `ValueReference` to be read.
/// - `seed` is NULL or valid for `n_seed` values of `f64` to be read.
/// - `sensitivity` is NULL or valid for `n_sensitivity` values of `f64` to be written.
pub unsafe fn fmi3GetDirectionalDerivative<M: Model>(
    (c, unknowns, n_unknowns, knowns, n_knowns, seed, n_seed, sensitivity, n_sensitivity): args::fmi3GetDirectionalDerivative,
) -> Fmi3Status {
    // SAFETY: the caller meets the `# Safety` above: what guard and the pointer helpers
    // need (they check NULL and lengths before they make a reference).
    unsafe {
        guard::<M>(c, Func::GetDirectionalDerivative, |i| {
            let unknowns = in_slice(unknowns, n_unknowns, "unknowns[]")?;
            let knowns = in_slice(knowns, n_knowns, "knowns[]")?;
            partial_lengths(n_seed, knowns.len(), n_sensitivity, unknowns.len())?;
            i.directional_derivative(
                unknowns,
                knowns,
                in_slice(seed, n_seed, "seed[]")?,
                out_slice(sensitivity, n_sensitivity, "sensitivity[]")?,
            )
        })
    }
}

/// # Safety
/// The caller guarantees:
/// - `c` is NULL or an instance that this FMU's fmi3Instantiate* returned and fmi3FreeInstance
///   has not freed, and no other call on that instance runs at the same time.
/// - `unknowns` is NULL or valid for `n_unknowns` values of `ValueReference` to be read.
/// - `knowns` is NULL or valid for `n_knowns` values of `ValueReference` to be read.
/// - `seed` is NULL or valid for `n_seed` values of `f64` to be read.
/// - `sensitivity` is NULL or valid for `n_sensitivity` values of `f64` to be written.
pub unsafe fn fmi3GetAdjointDerivative<M: Model>(
    (c, unknowns, n_unknowns, knowns, n_knowns, seed, n_seed, sensitivity, n_sensitivity): args::fmi3GetAdjointDerivative,
) -> Fmi3Status {
    // SAFETY: the caller meets the `# Safety` above: what guard and the pointer helpers
    // need (they check NULL and lengths before they make a reference).
    unsafe {
        guard::<M>(c, Func::GetAdjointDerivative, |i| {
            let unknowns = in_slice(unknowns, n_unknowns, "unknowns[]")?;
            let knowns = in_slice(knowns, n_knowns, "knowns[]")?;
            partial_lengths(n_seed, unknowns.len(), n_sensitivity, knowns.len())?;
            i.adjoint_derivative(
                unknowns,
                knowns,
                in_slice(seed, n_seed, "seed[]")?,
                out_slice(sensitivity, n_sensitivity, "sensitivity[]")?,
            )
        })
    }
}

/// # Safety
/// The caller guarantees:
/// - `c` is NULL or an instance that this FMU's fmi3Instantiate* returned and fmi3FreeInstance
///   has not freed, and no other call on that instance runs at the same time.
/// - `discrete_states_need_update` is NULL or valid for one `Fmi3Boolean` to be written.
/// - `terminate_simulation` is NULL or valid for one `Fmi3Boolean` to be written.
/// - `nominals_changed` is NULL or valid for one `Fmi3Boolean` to be written.
/// - `values_changed` is NULL or valid for one `Fmi3Boolean` to be written.
/// - `next_event_time_defined` is NULL or valid for one `Fmi3Boolean` to be written.
/// - `next_event_time` is NULL or valid for one `f64` to be written.
pub unsafe fn fmi3UpdateDiscreteStates<M: ModelExchange>(
    (
        c,
        discrete_states_need_update,
        terminate_simulation,
        nominals_changed,
        values_changed,
        next_event_time_defined,
        next_event_time,
    ): args::fmi3UpdateDiscreteStates,
) -> Fmi3Status {
    // SAFETY: the caller meets the `# Safety` above: what guard and the pointer helpers
    // need (they check NULL and lengths before they make a reference).
    unsafe {
        guard::<M>(c, Func::UpdateDiscreteStates, |i| {
            let flags = [
                (discrete_states_need_update, "discreteStatesNeedUpdate"),
                (terminate_simulation, "terminateSimulation"),
                (nominals_changed, "nominalsOfContinuousStatesChanged"),
                (values_changed, "valuesOfContinuousStatesChanged"),
                (next_event_time_defined, "nextEventTimeDefined"),
            ];
            for (p, what) in flags {
                required(p, what)?;
            }
            required(next_event_time, "nextEventTime")?;
            // Co-Simulation's events are instants the model passes: no discrete state to
            // update there, but the discrete inputs set in Event Mode are taken
            let e = match i.interface() {
                Interface::CoSimulation => {
                    i.commit_instant()?;
                    EventInfo::default()
                }
                Interface::ModelExchange => i.new_discrete_states()?,
            };
            let flags = [
                (
                    discrete_states_need_update,
                    e.new_discrete_states_needed,
                    "discreteStatesNeedUpdate",
                ),
                (
                    terminate_simulation,
                    e.terminate_simulation,
                    "terminateSimulation",
                ),
                (
                    nominals_changed,
                    e.nominals_of_continuous_states_changed,
                    "nominalsOfContinuousStatesChanged",
                ),
                (
                    values_changed,
                    e.values_of_continuous_states_changed,
                    "valuesOfContinuousStatesChanged",
                ),
                (
                    next_event_time_defined,
                    e.next_event_time.is_some(),
                    "nextEventTimeDefined",
                ),
            ];
            for (p, v, what) in flags {
                write_out(p, v.into(), what)?;
            }
            write_out(
                next_event_time,
                e.next_event_time.unwrap_or(0.0),
                "nextEventTime",
            )?;
            Ok(Done::Ok)
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_version_is_the_standards_string() {
        // SAFETY: a pointer to a static NUL-terminated string.
        let v = unsafe { std::ffi::CStr::from_ptr(fmi3GetVersion()) };
        assert_eq!(v, c"3.0");
    }

    #[test]
    fn lengths_are_checked_before_any_pointer_is_read() {
        assert_eq!(scalars(3, 3), Ok(3));
        let e = scalars(3, 2).unwrap_err();
        assert!(
            matches!(&e, CallError::Argument(m) if m.contains("nValues = 2")),
            "{e:?}"
        );
        assert!(partial_lengths(2, 2, 1, 1).is_ok());
        assert!(partial_lengths(2, 1, 1, 1).is_err());
        assert!(partial_lengths(1, 1, 2, 1).is_err());
    }
}
