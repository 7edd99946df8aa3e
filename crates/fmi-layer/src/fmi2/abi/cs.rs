//! The FMI 2.0 Co-Simulation functions, generic over the model (a model without
//! Co-Simulation never exports them: see export_fmi2!).

use super::entry::{args, guard, Fmi2Status};
use crate::fmi::ffi::{in_slice, out_slice, write_out};
use crate::fmi::model::CoSimulation;
use crate::fmi2::instance::Done;
use crate::fmi2::state::Func;

// ------------------------------------------------------------------------------------------
// Co-Simulation
// ------------------------------------------------------------------------------------------

/// # Safety
/// The caller guarantees:
/// - `c` is NULL or an instance that this FMU's fmi2Instantiate returned and fmi2FreeInstance
///   has not freed, and no other call on that instance runs at the same time.
/// - `vr` is NULL or valid for `nvr` values of `ValueReference` to be read.
/// - `order` is NULL or valid for `nvr` values of `c_int` to be read.
/// - `value` is NULL or valid for `nvr` values of `f64` to be read.
pub unsafe fn fmi2SetRealInputDerivatives<M: CoSimulation>(
    (c, vr, nvr, order, value): args::fmi2SetRealInputDerivatives,
) -> Fmi2Status {
    // SAFETY: the caller meets the `# Safety` above: what guard and the pointer helpers
    // need (they check NULL and lengths before they make a reference).
    unsafe {
        guard::<M>(c, Func::SetRealInputDerivatives, |i| {
            i.set_input_derivatives(
                in_slice(vr, nvr, "vr[]")?,
                in_slice(order, nvr, "order[]")?,
                in_slice(value, nvr, "value[]")?,
            )
        })
    }
}

/// # Safety
/// The caller guarantees:
/// - `c` is NULL or an instance that this FMU's fmi2Instantiate returned and fmi2FreeInstance
///   has not freed, and no other call on that instance runs at the same time.
/// - `vr` is NULL or valid for `nvr` values of `ValueReference` to be read.
/// - `order` is NULL or valid for `nvr` values of `c_int` to be read.
/// - `value` is NULL or valid for `nvr` values of `f64` to be written.
pub unsafe fn fmi2GetRealOutputDerivatives<M: CoSimulation>(
    (c, vr, nvr, order, value): args::fmi2GetRealOutputDerivatives,
) -> Fmi2Status {
    // SAFETY: the caller meets the `# Safety` above: what guard and the pointer helpers
    // need (they check NULL and lengths before they make a reference).
    unsafe {
        guard::<M>(c, Func::GetRealOutputDerivatives, |i| {
            i.output_derivatives(
                in_slice(vr, nvr, "vr[]")?,
                in_slice(order, nvr, "order[]")?,
                out_slice(value, nvr, "value[]")?,
            )
        })
    }
}

/// # Safety
/// The caller guarantees:
/// - `c` is NULL or an instance that this FMU's fmi2Instantiate returned and fmi2FreeInstance
///   has not freed, and no other call on that instance runs at the same time.
pub unsafe fn fmi2DoStep<M: CoSimulation>(
    (
        c,
        current_communication_point,
        communication_step_size,
        _no_set_fmu_state_prior_to_current_point,
    ): args::fmi2DoStep,
) -> Fmi2Status {
    // SAFETY: the caller meets the `# Safety` above: what guard and the pointer helpers
    // need (they check NULL and lengths before they make a reference).
    unsafe {
        guard::<M>(c, Func::DoStep, |i| {
            i.do_step2(current_communication_point, communication_step_size)
        })
    }
}

/// # Safety
/// The caller guarantees:
/// - `c` is NULL or an instance that this FMU's fmi2Instantiate returned and fmi2FreeInstance
///   has not freed, and no other call on that instance runs at the same time.
pub unsafe fn fmi2CancelStep<M: CoSimulation>((c,): args::fmi2CancelStep) -> Fmi2Status {
    // Only allowed in StepInProgress, which this synchronous layer never enters.
    // SAFETY: the caller meets the `# Safety` above: what guard and the pointer helpers
    // need (they check NULL and lengths before they make a reference).
    unsafe { guard::<M>(c, Func::CancelStep, |_| Ok(Done::Ok)) }
}

/// # Safety
/// The caller guarantees:
/// - `c` is NULL or an instance that this FMU's fmi2Instantiate returned and fmi2FreeInstance
///   has not freed, and no other call on that instance runs at the same time.
/// - `_value` may be anything: it is not read.
pub unsafe fn fmi2GetStatus<M: CoSimulation>(
    (c, _kind, _value): args::fmi2GetStatus,
) -> Fmi2Status {
    // fmi2DoStepStatus and fmi2PendingStatus exist only after fmi2Pending, never returned.
    // SAFETY: the caller meets the `# Safety` above: what guard and the pointer helpers
    // need (they check NULL and lengths before they make a reference).
    unsafe { guard::<M>(c, Func::GetStatus, |_| Ok(Done::Discard)) }
}

/// # Safety
/// The caller guarantees:
/// - `c` is NULL or an instance that this FMU's fmi2Instantiate returned and fmi2FreeInstance
///   has not freed, and no other call on that instance runs at the same time.
/// - `value` is NULL or valid for one `f64` to be written.
pub unsafe fn fmi2GetRealStatus<M: CoSimulation>(
    (c, kind, value): args::fmi2GetRealStatus,
) -> Fmi2Status {
    // SAFETY: the caller meets the `# Safety` above: what guard and the pointer helpers
    // need (they check NULL and lengths before they make a reference).
    unsafe {
        guard::<M>(c, Func::GetRealStatus, |i| {
            let (s, v) = i.get_real_status(kind)?;
            write_out(value, v, "value")?;
            Ok(s)
        })
    }
}

/// # Safety
/// The caller guarantees:
/// - `c` is NULL or an instance that this FMU's fmi2Instantiate returned and fmi2FreeInstance
///   has not freed, and no other call on that instance runs at the same time.
/// - `_value` may be anything: it is not read.
pub unsafe fn fmi2GetIntegerStatus<M: CoSimulation>(
    (c, _kind, _value): args::fmi2GetIntegerStatus,
) -> Fmi2Status {
    // SAFETY: the caller meets the `# Safety` above: what guard and the pointer helpers
    // need (they check NULL and lengths before they make a reference).
    unsafe { guard::<M>(c, Func::GetIntegerStatus, |_| Ok(Done::Discard)) }
}

/// # Safety
/// The caller guarantees:
/// - `c` is NULL or an instance that this FMU's fmi2Instantiate returned and fmi2FreeInstance
///   has not freed, and no other call on that instance runs at the same time.
/// - `value` is NULL or valid for one `Fmi2Boolean` to be written.
pub unsafe fn fmi2GetBooleanStatus<M: CoSimulation>(
    (c, kind, value): args::fmi2GetBooleanStatus,
) -> Fmi2Status {
    // SAFETY: the caller meets the `# Safety` above: what guard and the pointer helpers
    // need (they check NULL and lengths before they make a reference).
    unsafe {
        guard::<M>(c, Func::GetBooleanStatus, |i| {
            let (s, v) = i.get_boolean_status(kind)?;
            write_out(value, v.into(), "value")?;
            Ok(s)
        })
    }
}

/// # Safety
/// The caller guarantees:
/// - `c` is NULL or an instance that this FMU's fmi2Instantiate returned and fmi2FreeInstance
///   has not freed, and no other call on that instance runs at the same time.
/// - `_value` may be anything: it is not read.
pub unsafe fn fmi2GetStringStatus<M: CoSimulation>(
    (c, _kind, _value): args::fmi2GetStringStatus,
) -> Fmi2Status {
    // SAFETY: the caller meets the `# Safety` above: what guard and the pointer helpers
    // need (they check NULL and lengths before they make a reference).
    unsafe { guard::<M>(c, Func::GetStringStatus, |_| Ok(Done::Discard)) }
}
