//! The FMI 3.0 Model Exchange functions, generic over the model (a model without Model
//! Exchange never exports them: see export_fmi3!).

use super::entry::{args, guard, Fmi3Status};
use crate::fmi::ffi::{in_slice, out_slice, required, write_out};
use crate::fmi::instance::Done;
use crate::fmi::model::ModelExchange;
use crate::fmi3::state::Func;

// ------------------------------------------------------------------------------------------
// Model Exchange
// ------------------------------------------------------------------------------------------

/// # Safety
/// The caller guarantees:
/// - `c` is NULL or an instance that this FMU's fmi3Instantiate* returned and fmi3FreeInstance
///   has not freed, and no other call on that instance runs at the same time.
pub unsafe fn fmi3EnterContinuousTimeMode<M: ModelExchange>(
    (c,): args::fmi3EnterContinuousTimeMode,
) -> Fmi3Status {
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
/// - `c` is NULL or an instance that this FMU's fmi3Instantiate* returned and fmi3FreeInstance
///   has not freed, and no other call on that instance runs at the same time.
/// - `enter_event_mode` is NULL or valid for one `Fmi3Boolean` to be written.
/// - `terminate_simulation` is NULL or valid for one `Fmi3Boolean` to be written.
pub unsafe fn fmi3CompletedIntegratorStep<M: ModelExchange>(
    (c, _no_set_fmu_state_prior_to_current_point, enter_event_mode, terminate_simulation): args::fmi3CompletedIntegratorStep,
) -> Fmi3Status {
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
/// - `c` is NULL or an instance that this FMU's fmi3Instantiate* returned and fmi3FreeInstance
///   has not freed, and no other call on that instance runs at the same time.
pub unsafe fn fmi3SetTime<M: ModelExchange>((c, time): args::fmi3SetTime) -> Fmi3Status {
    // SAFETY: the caller meets the `# Safety` above: what guard and the pointer helpers
    // need (they check NULL and lengths before they make a reference).
    unsafe { guard::<M>(c, Func::SetTime, |i| i.set_time(time)) }
}

/// # Safety
/// The caller guarantees:
/// - `c` is NULL or an instance that this FMU's fmi3Instantiate* returned and fmi3FreeInstance
///   has not freed, and no other call on that instance runs at the same time.
/// - `x` is NULL or valid for `nx` values of `f64` to be read.
pub unsafe fn fmi3SetContinuousStates<M: ModelExchange>(
    (c, x, nx): args::fmi3SetContinuousStates,
) -> Fmi3Status {
    // SAFETY: the caller meets the `# Safety` above: what guard and the pointer helpers
    // need (they check NULL and lengths before they make a reference).
    unsafe {
        guard::<M>(c, Func::SetContinuousStates, |i| {
            i.set_continuous_states(in_slice(x, nx, "continuousStates[]")?)
        })
    }
}

/// # Safety
/// The caller guarantees:
/// - `c` is NULL or an instance that this FMU's fmi3Instantiate* returned and fmi3FreeInstance
///   has not freed, and no other call on that instance runs at the same time.
/// - `derivatives` is NULL or valid for `nx` values of `f64` to be written.
pub unsafe fn fmi3GetContinuousStateDerivatives<M: ModelExchange>(
    (c, derivatives, nx): args::fmi3GetContinuousStateDerivatives,
) -> Fmi3Status {
    // SAFETY: the caller meets the `# Safety` above: what guard and the pointer helpers
    // need (they check NULL and lengths before they make a reference).
    unsafe {
        guard::<M>(c, Func::GetContinuousStateDerivatives, |i| {
            i.derivatives(out_slice(derivatives, nx, "derivatives[]")?)
        })
    }
}

/// # Safety
/// The caller guarantees:
/// - `c` is NULL or an instance that this FMU's fmi3Instantiate* returned and fmi3FreeInstance
///   has not freed, and no other call on that instance runs at the same time.
/// - `event_indicators` is NULL or valid for `ni` values of `f64` to be written.
pub unsafe fn fmi3GetEventIndicators<M: ModelExchange>(
    (c, event_indicators, ni): args::fmi3GetEventIndicators,
) -> Fmi3Status {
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
/// - `c` is NULL or an instance that this FMU's fmi3Instantiate* returned and fmi3FreeInstance
///   has not freed, and no other call on that instance runs at the same time.
/// - `x` is NULL or valid for `nx` values of `f64` to be written.
pub unsafe fn fmi3GetContinuousStates<M: ModelExchange>(
    (c, x, nx): args::fmi3GetContinuousStates,
) -> Fmi3Status {
    // SAFETY: the caller meets the `# Safety` above: what guard and the pointer helpers
    // need (they check NULL and lengths before they make a reference).
    unsafe {
        guard::<M>(c, Func::GetContinuousStates, |i| {
            i.continuous_states(out_slice(x, nx, "continuousStates[]")?)
        })
    }
}

/// # Safety
/// The caller guarantees:
/// - `c` is NULL or an instance that this FMU's fmi3Instantiate* returned and fmi3FreeInstance
///   has not freed, and no other call on that instance runs at the same time.
/// - `nominals` is NULL or valid for `nx` values of `f64` to be written.
pub unsafe fn fmi3GetNominalsOfContinuousStates<M: ModelExchange>(
    (c, nominals, nx): args::fmi3GetNominalsOfContinuousStates,
) -> Fmi3Status {
    // SAFETY: the caller meets the `# Safety` above: what guard and the pointer helpers
    // need (they check NULL and lengths before they make a reference).
    unsafe {
        guard::<M>(c, Func::GetNominalsOfContinuousStates, |i| {
            i.nominals(out_slice(nominals, nx, "nominals[]")?)
        })
    }
}

/// # Safety
/// The caller guarantees:
/// - `c` is NULL or an instance that this FMU's fmi3Instantiate* returned and fmi3FreeInstance
///   has not freed, and no other call on that instance runs at the same time.
/// - `n` is NULL or valid for one `usize` to be written.
pub unsafe fn fmi3GetNumberOfEventIndicators<M: ModelExchange>(
    (c, n): args::fmi3GetNumberOfEventIndicators,
) -> Fmi3Status {
    // SAFETY: the caller meets the `# Safety` above: what guard and the pointer helpers
    // need (they check NULL and lengths before they make a reference).
    unsafe {
        guard::<M>(c, Func::GetNumberOfEventIndicators, |_| {
            write_out(n, M::DESCRIPTION.n_event_indicators, "nEventIndicators")?;
            Ok(Done::Ok)
        })
    }
}

/// # Safety
/// The caller guarantees:
/// - `c` is NULL or an instance that this FMU's fmi3Instantiate* returned and fmi3FreeInstance
///   has not freed, and no other call on that instance runs at the same time.
/// - `n` is NULL or valid for one `usize` to be written.
pub unsafe fn fmi3GetNumberOfContinuousStates<M: ModelExchange>(
    (c, n): args::fmi3GetNumberOfContinuousStates,
) -> Fmi3Status {
    // SAFETY: the caller meets the `# Safety` above: what guard and the pointer helpers
    // need (they check NULL and lengths before they make a reference).
    unsafe {
        guard::<M>(c, Func::GetNumberOfContinuousStates, |_| {
            write_out(n, M::DESCRIPTION.n_states, "nContinuousStates")?;
            Ok(Done::Ok)
        })
    }
}
