//! The FMI 2.0 Co-Simulation functions, generic over the model (a model without
//! Co-Simulation never exports them: see export_fmi2!).

use super::*;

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
pub unsafe extern "C" fn fmi2SetRealInputDerivatives<M: CoSimulation>(
    c: Component,
    vr: *const ValueReference,
    nvr: usize,
    order: *const c_int,
    value: *const f64,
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
pub unsafe extern "C" fn fmi2GetRealOutputDerivatives<M: CoSimulation>(
    c: Component,
    vr: *const ValueReference,
    nvr: usize,
    order: *const c_int,
    value: *mut f64,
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
pub unsafe extern "C" fn fmi2DoStep<M: CoSimulation>(
    c: Component,
    current_communication_point: f64,
    communication_step_size: f64,
    _no_set_fmu_state_prior_to_current_point: Fmi2Boolean,
) -> Fmi2Status {
    // SAFETY: the caller meets the `# Safety` above: what guard and the pointer helpers
    // need (they check NULL and lengths before they make a reference).
    unsafe {
        guard::<M>(c, Func::DoStep, |i| {
            i.do_step(current_communication_point, communication_step_size)
        })
    }
}

/// # Safety
/// The caller guarantees:
/// - `c` is NULL or an instance that this FMU's fmi2Instantiate returned and fmi2FreeInstance
///   has not freed, and no other call on that instance runs at the same time.
pub unsafe extern "C" fn fmi2CancelStep<M: CoSimulation>(c: Component) -> Fmi2Status {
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
pub unsafe extern "C" fn fmi2GetStatus<M: CoSimulation>(
    c: Component,
    _kind: c_int,
    _value: *mut Fmi2Status,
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
pub unsafe extern "C" fn fmi2GetRealStatus<M: CoSimulation>(
    c: Component,
    kind: c_int,
    value: *mut f64,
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
pub unsafe extern "C" fn fmi2GetIntegerStatus<M: CoSimulation>(
    c: Component,
    _kind: c_int,
    _value: *mut c_int,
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
pub unsafe extern "C" fn fmi2GetBooleanStatus<M: CoSimulation>(
    c: Component,
    kind: c_int,
    value: *mut Fmi2Boolean,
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
pub unsafe extern "C" fn fmi2GetStringStatus<M: CoSimulation>(
    c: Component,
    _kind: c_int,
    _value: *mut Fmi2String,
) -> Fmi2Status {
    // SAFETY: the caller meets the `# Safety` above: what guard and the pointer helpers
    // need (they check NULL and lengths before they make a reference).
    unsafe { guard::<M>(c, Func::GetStringStatus, |_| Ok(Done::Discard)) }
}
