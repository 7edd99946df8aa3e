//! The FMI 2.0 Model Exchange functions, generic over the model (a model without Model
//! Exchange never exports them: see export_fmi2!).

use super::entry::{args, guard, Fmi2Status};
use crate::fmi::ffi::{in_slice, out_slice, required, write_out};
use crate::fmi::model::ModelExchange;
use crate::fmi2::instance::{CallError, Done};
use crate::fmi2::state::Func;

// ------------------------------------------------------------------------------------------
// Model Exchange
// ------------------------------------------------------------------------------------------

/// # Safety
/// The caller guarantees:
/// - `c` is NULL or an instance that this FMU's fmi2Instantiate returned and fmi2FreeInstance
///   has not freed, and no other call on that instance runs at the same time.
pub unsafe fn fmi2EnterEventMode<M: ModelExchange>((c,): args::fmi2EnterEventMode) -> Fmi2Status {
    // SAFETY: the caller meets the `# Safety` above: what guard and the pointer helpers
    // need (they check NULL and lengths before they make a reference).
    unsafe { guard::<M>(c, Func::EnterEventMode, |i| i.enter_event_mode()) }
}

/// # Safety
/// The caller guarantees:
/// - `c` is NULL or an instance that this FMU's fmi2Instantiate returned and fmi2FreeInstance
///   has not freed, and no other call on that instance runs at the same time.
/// - `event_info` is NULL or valid for one `EventInfoC` to be written.
pub unsafe fn fmi2NewDiscreteStates<M: ModelExchange>(
    (c, event_info): args::fmi2NewDiscreteStates,
) -> Fmi2Status {
    // SAFETY: the caller meets the `# Safety` above: what guard and the pointer helpers
    // need (they check NULL and lengths before they make a reference).
    unsafe {
        guard::<M>(c, Func::NewDiscreteStates, |i| {
            if event_info.is_null() {
                return Err(CallError::Argument("fmi2EventInfo is NULL".into()));
            }
            let e = i.new_discrete_states()?;
            write_out(event_info, e.into(), "fmi2EventInfo")?;
            Ok(Done::Ok)
        })
    }
}

/// # Safety
/// The caller guarantees:
/// - `c` is NULL or an instance that this FMU's fmi2Instantiate returned and fmi2FreeInstance
///   has not freed, and no other call on that instance runs at the same time.
pub unsafe fn fmi2EnterContinuousTimeMode<M: ModelExchange>(
    (c,): args::fmi2EnterContinuousTimeMode,
) -> Fmi2Status {
    // SAFETY: the caller meets the `# Safety` above: what guard and the pointer helpers
    // need (they check NULL and lengths before they make a reference).
    unsafe {
        guard::<M>(c, Func::EnterContinuousTimeMode, |i| {
            i.enter_continuous_time_mode()
        })
    }
}

/// # Safety
/// The caller guarantees:
/// - `c` is NULL or an instance that this FMU's fmi2Instantiate returned and fmi2FreeInstance
///   has not freed, and no other call on that instance runs at the same time.
/// - `enter_event_mode` is NULL or valid for one `Fmi2Boolean` to be written.
/// - `terminate_simulation` is NULL or valid for one `Fmi2Boolean` to be written.
pub unsafe fn fmi2CompletedIntegratorStep<M: ModelExchange>(
    (c, _no_set_fmu_state_prior_to_current_point, enter_event_mode, terminate_simulation): args::fmi2CompletedIntegratorStep,
) -> Fmi2Status {
    // SAFETY: the caller meets the `# Safety` above: what guard and the pointer helpers
    // need (they check NULL and lengths before they make a reference).
    unsafe {
        guard::<M>(c, Func::CompletedIntegratorStep, |i| {
            required(enter_event_mode, "enterEventMode")?;
            required(terminate_simulation, "terminateSimulation")?;
            let (enter, terminate) = i.completed_integrator_step()?;
            write_out(enter_event_mode, enter.into(), "enterEventMode")?;
            write_out(
                terminate_simulation,
                terminate.into(),
                "terminateSimulation",
            )?;
            Ok(Done::Ok)
        })
    }
}

/// # Safety
/// The caller guarantees:
/// - `c` is NULL or an instance that this FMU's fmi2Instantiate returned and fmi2FreeInstance
///   has not freed, and no other call on that instance runs at the same time.
pub unsafe fn fmi2SetTime<M: ModelExchange>((c, time): args::fmi2SetTime) -> Fmi2Status {
    // SAFETY: the caller meets the `# Safety` above: what guard and the pointer helpers
    // need (they check NULL and lengths before they make a reference).
    unsafe { guard::<M>(c, Func::SetTime, |i| i.set_time(time)) }
}

/// # Safety
/// The caller guarantees:
/// - `c` is NULL or an instance that this FMU's fmi2Instantiate returned and fmi2FreeInstance
///   has not freed, and no other call on that instance runs at the same time.
/// - `x` is NULL or valid for `nx` values of `f64` to be read.
pub unsafe fn fmi2SetContinuousStates<M: ModelExchange>(
    (c, x, nx): args::fmi2SetContinuousStates,
) -> Fmi2Status {
    // SAFETY: the caller meets the `# Safety` above: what guard and the pointer helpers
    // need (they check NULL and lengths before they make a reference).
    unsafe {
        guard::<M>(c, Func::SetContinuousStates, |i| {
            i.set_continuous_states(in_slice(x, nx, "x[]")?)
        })
    }
}

/// # Safety
/// The caller guarantees:
/// - `c` is NULL or an instance that this FMU's fmi2Instantiate returned and fmi2FreeInstance
///   has not freed, and no other call on that instance runs at the same time.
/// - `derivatives` is NULL or valid for `nx` values of `f64` to be written.
pub unsafe fn fmi2GetDerivatives<M: ModelExchange>(
    (c, derivatives, nx): args::fmi2GetDerivatives,
) -> Fmi2Status {
    // SAFETY: the caller meets the `# Safety` above: what guard and the pointer helpers
    // need (they check NULL and lengths before they make a reference).
    unsafe {
        guard::<M>(c, Func::GetDerivatives, |i| {
            i.derivatives(out_slice(derivatives, nx, "derivatives[]")?)
        })
    }
}

/// # Safety
/// The caller guarantees:
/// - `c` is NULL or an instance that this FMU's fmi2Instantiate returned and fmi2FreeInstance
///   has not freed, and no other call on that instance runs at the same time.
/// - `event_indicators` is NULL or valid for `ni` values of `f64` to be written.
pub unsafe fn fmi2GetEventIndicators<M: ModelExchange>(
    (c, event_indicators, ni): args::fmi2GetEventIndicators,
) -> Fmi2Status {
    // SAFETY: the caller meets the `# Safety` above: what guard and the pointer helpers
    // need (they check NULL and lengths before they make a reference).
    unsafe {
        guard::<M>(c, Func::GetEventIndicators, |i| {
            i.event_indicators(out_slice(event_indicators, ni, "eventIndicators[]")?)
        })
    }
}

/// # Safety
/// The caller guarantees:
/// - `c` is NULL or an instance that this FMU's fmi2Instantiate returned and fmi2FreeInstance
///   has not freed, and no other call on that instance runs at the same time.
/// - `x` is NULL or valid for `nx` values of `f64` to be written.
pub unsafe fn fmi2GetContinuousStates<M: ModelExchange>(
    (c, x, nx): args::fmi2GetContinuousStates,
) -> Fmi2Status {
    // SAFETY: the caller meets the `# Safety` above: what guard and the pointer helpers
    // need (they check NULL and lengths before they make a reference).
    unsafe {
        guard::<M>(c, Func::GetContinuousStates, |i| {
            i.continuous_states(out_slice(x, nx, "x[]")?)
        })
    }
}

/// # Safety
/// The caller guarantees:
/// - `c` is NULL or an instance that this FMU's fmi2Instantiate returned and fmi2FreeInstance
///   has not freed, and no other call on that instance runs at the same time.
/// - `x_nominal` is NULL or valid for `nx` values of `f64` to be written.
pub unsafe fn fmi2GetNominalsOfContinuousStates<M: ModelExchange>(
    (c, x_nominal, nx): args::fmi2GetNominalsOfContinuousStates,
) -> Fmi2Status {
    // SAFETY: the caller meets the `# Safety` above: what guard and the pointer helpers
    // need (they check NULL and lengths before they make a reference).
    unsafe {
        guard::<M>(c, Func::GetNominalsOfContinuousStates, |i| {
            i.nominals(out_slice(x_nominal, nx, "x_nominal[]")?)
        })
    }
}
