//! The FMI 3.0 Co-Simulation functions, generic over the model (a model without
//! Co-Simulation never exports them: see export_fmi3!).

use super::entry::{args, guard, scalars, Fmi3Status};
use crate::fmi::ffi::{in_slice, out_slice, required, write_out};
use crate::fmi::instance::Done;
use crate::fmi::model::CoSimulation;
use crate::fmi3::state::Func;

// ------------------------------------------------------------------------------------------
// Co-Simulation
// ------------------------------------------------------------------------------------------

/// # Safety
/// The caller guarantees:
/// - `c` is NULL or an instance that this FMU's fmi3Instantiate* returned and fmi3FreeInstance
///   has not freed, and no other call on that instance runs at the same time.
pub unsafe fn fmi3EnterStepMode<M: CoSimulation>((c,): args::fmi3EnterStepMode) -> Fmi3Status {
    // only from Event Mode (the table), which Co-Simulation has with eventModeUsed
    // SAFETY: the caller meets the `# Safety` above: what guard and the pointer helpers
    // need (they check NULL and lengths before they make a reference).
    unsafe { guard::<M>(c, Func::EnterStepMode, |i| i.enter_step_mode()) }
}

/// # Safety
/// The caller guarantees:
/// - `c` is NULL or an instance that this FMU's fmi3Instantiate* returned and fmi3FreeInstance
///   has not freed, and no other call on that instance runs at the same time.
/// - `vr` is NULL or valid for `nvr` values of `ValueReference` to be read.
/// - `orders` is NULL or valid for `nvr` values of `i32` to be read.
/// - `values` is NULL or valid for `n_values` values of `f64` to be written.
pub unsafe fn fmi3GetOutputDerivatives<M: CoSimulation>(
    (c, vr, nvr, orders, values, n_values): args::fmi3GetOutputDerivatives,
) -> Fmi3Status {
    // SAFETY: the caller meets the `# Safety` above: what guard and the pointer helpers
    // need (they check NULL and lengths before they make a reference).
    unsafe {
        guard::<M>(c, Func::GetOutputDerivatives, |i| {
            let vrs = in_slice(vr, nvr, "valueReferences[]")?;
            let orders = in_slice(orders, nvr, "orders[]")?;
            let n = scalars(nvr, n_values)?;
            i.output_derivatives(vrs, orders, out_slice(values, n, "values[]")?)
        })
    }
}

/// fmi3DoStep: the whole step, or with earlyReturnAllowed up to the model's next event
/// (see [`crate::fmi3::Instance::do_step3`]).
///
/// # Safety
/// The caller guarantees:
/// - `c` is NULL or an instance that this FMU's fmi3Instantiate* returned and fmi3FreeInstance
///   has not freed, and no other call on that instance runs at the same time.
/// - `event_handling_needed` is NULL or valid for one `Fmi3Boolean` to be written.
/// - `terminate_simulation` is NULL or valid for one `Fmi3Boolean` to be written.
/// - `early_return` is NULL or valid for one `Fmi3Boolean` to be written.
/// - `last_successful_time` is NULL or valid for one `f64` to be written.
pub unsafe fn fmi3DoStep<M: CoSimulation>(
    (
        c,
        current_communication_point,
        communication_step_size,
        _no_set_fmu_state_prior_to_current_point,
        event_handling_needed,
        terminate_simulation,
        early_return,
        last_successful_time,
    ): args::fmi3DoStep,
) -> Fmi3Status {
    // SAFETY: the caller meets the `# Safety` above: what guard and the pointer helpers
    // need (they check NULL and lengths before they make a reference).
    unsafe {
        guard::<M>(c, Func::DoStep, |i| {
            required(event_handling_needed, "eventHandlingNeeded")?;
            required(terminate_simulation, "terminateSimulation")?;
            required(early_return, "earlyReturn")?;
            required(last_successful_time, "lastSuccessfulTime")?;
            let end = i.do_step3(current_communication_point, communication_step_size)?;
            let event = end.event_handling_needed.into();
            write_out(event_handling_needed, event, "eventHandlingNeeded")?;
            let terminate = end.terminate_simulation.into();
            write_out(terminate_simulation, terminate, "terminateSimulation")?;
            write_out(early_return, end.early_return.into(), "earlyReturn")?;
            write_out(
                last_successful_time,
                end.last_successful_time,
                "lastSuccessfulTime",
            )?;
            Ok(Done::Ok)
        })
    }
}
