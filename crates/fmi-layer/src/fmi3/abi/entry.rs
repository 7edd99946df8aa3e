//! Where a C call enters the FMI 3.0 layer: the C types, each function's parameter tuple
//! (`args`), `guard`, through which every instance function reaches its instance, and the
//! checks of array lengths that the interface modules (cs.rs, me.rs, values.rs) and abi.rs
//! share.

use super::super::state::{Fmi3, Func};
use super::super::Instance;
use crate::fmi::call::CallError;
use crate::fmi::ffi;
use crate::fmi::instance::CallResult;
use crate::fmi::model::Model;
use std::ffi::{c_char, c_int, c_void};

pub type Fmi3Instance = *mut c_void;
pub type Fmi3Status = c_int;
pub type Fmi3String = *const c_char;
/// fmi3Boolean (C's bool), read as a byte: a host's byte other than 0 or 1 means true
/// rather than undefined behaviour.
pub type Fmi3Boolean = u8;
pub type ValueReference = u32;
pub use crate::fmi::ffi::FmuState as Fmi3FmuState;

/// The parameter types of each function, from the one list of C signatures
/// ([`__fmi3_functions!`](crate::__fmi3_functions)): `args::cName` is what the generic function
/// `cName` takes, as a tuple.
pub mod args {
    use super::*;
    crate::__fmi3_functions!(__fmi_args!());
}

/// fmi3LogMessageCallback: (instanceEnvironment, status, category, message).
pub type LogMessageFn = unsafe extern "C" fn(*mut c_void, Fmi3Status, Fmi3String, Fmi3String);

/// [`ffi::guard`] with FMI 3.0's state machine, its status as the C value.
///
/// # Safety
/// `c` is NULL or an instance returned by this module's instantiate functions for this
/// `M` and not yet freed; calls on one instance are not concurrent (FMI 3.0 §2.2.1).
#[inline(always)]
pub(super) unsafe fn guard<M: Model>(
    c: Fmi3Instance,
    func: Func,
    f: impl FnOnce(&mut Instance<M>) -> CallResult,
) -> Fmi3Status {
    // SAFETY: forwarded contract.
    unsafe { ffi::guard::<M, Fmi3>(c, func, f) as Fmi3Status }
}

/// A function of what the model or this layer does not provide.
///
/// # Safety
/// The caller guarantees what `guard` needs: `c` is NULL or a live instance of this `M`
/// that no other call is using.
pub unsafe fn refused<M: Model>(c: Fmi3Instance, func: Func) -> Fmi3Status {
    // SAFETY: forwarded contract.
    unsafe {
        guard::<M>(c, func, |_| {
            Err(CallError::Argument(
                "not provided by this FMU (see its modelDescription.xml)".into(),
            ))
        })
    }
}

/// Every variable is a scalar: nValues must be nValueReferences.
pub(super) fn scalars(nvr: usize, n_values: usize) -> Result<usize, CallError> {
    if n_values == nvr {
        Ok(nvr)
    } else {
        Err(CallError::Argument(format!(
            "nValues = {n_values}, but the {nvr} variables have {nvr} values"
        )))
    }
}
