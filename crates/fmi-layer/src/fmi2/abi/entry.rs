//! Where a C call enters the FMI 2.0 layer: the C types, each function's parameter tuple
//! (`args`), the callback and event-info structs, and `guard`, through which every instance
//! function reaches its instance. The interface modules (cs.rs, me.rs) and abi.rs share it.

use super::super::instance::{CallError, CallResult, Instance};
use super::super::state::{Fmi2, Func};
use crate::fmi::ffi;
use crate::fmi::model::{EventInfo, Model};
use std::ffi::{c_char, c_int, c_uint, c_void};

pub type Component = *mut c_void;
pub type Fmi2Status = c_int;
pub type Fmi2String = *const c_char;
pub type Fmi2Boolean = c_int;
pub type ValueReference = c_uint;
pub use crate::fmi::ffi::FmuState;

/// The parameter types of each function, from the one list of C signatures
/// ([`__fmi2_functions!`](crate::__fmi2_functions)): `args::cName` is what the generic function
/// `cName` takes, as a tuple.
pub mod args {
    use super::*;
    crate::__fmi2_functions!(__fmi_args!());
}

/// fmi2CallbackLogger: (componentEnvironment, instanceName, status, category, message, ...).
pub type LoggerFn =
    unsafe extern "C" fn(*mut c_void, Fmi2String, Fmi2Status, Fmi2String, Fmi2String, ...);

/// fmi2CallbackFunctions, the one declaration of it (hosts in the tests use this one too).
#[repr(C)]
#[derive(Clone, Copy, Debug)]
pub struct CallbackFunctions {
    pub logger: Option<LoggerFn>,
    pub allocate_memory: Option<unsafe extern "C" fn(usize, usize) -> *mut c_void>,
    pub free_memory: Option<unsafe extern "C" fn(*mut c_void)>,
    pub step_finished: Option<unsafe extern "C" fn(*mut c_void, Fmi2Status)>,
    pub component_environment: *mut c_void,
}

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

impl From<EventInfo> for EventInfoC {
    fn from(e: EventInfo) -> Self {
        EventInfoC {
            new_discrete_states_needed: e.new_discrete_states_needed.into(),
            terminate_simulation: e.terminate_simulation.into(),
            nominals_of_continuous_states_changed: e.nominals_of_continuous_states_changed.into(),
            values_of_continuous_states_changed: e.values_of_continuous_states_changed.into(),
            next_event_time_defined: e.next_event_time.is_some().into(),
            next_event_time: e.next_event_time.unwrap_or(0.0),
        }
    }
}

/// [`ffi::guard`] with FMI 2.0's state machine, its status as the C value.
///
/// # Safety
/// `c` is NULL or a component returned by [`fmi2Instantiate`] for this `M` and not yet
/// freed; calls on one instance are not concurrent (FMI 2.0 §2.1.5).
#[inline(always)]
pub(super) unsafe fn guard<M: Model>(
    c: Component,
    func: Func,
    f: impl FnOnce(&mut Instance<M>) -> CallResult,
) -> Fmi2Status {
    // SAFETY: forwarded contract.
    unsafe { ffi::guard::<M, Fmi2>(c, func, f) as Fmi2Status }
}

/// A function of an interface the model does not have.
///
/// # Safety
/// The caller guarantees what `guard` needs: `c` is NULL or a live component of this `M`
/// that no other call is using.
pub unsafe fn refused<M: Model>(c: Component, func: Func) -> Fmi2Status {
    // SAFETY: forwarded contract.
    unsafe {
        guard::<M>(c, func, |_| {
            Err(CallError::Call(
                "the model does not provide this interface".into(),
            ))
        })
    }
}
