//! [`export_fmi2!`](crate::export_fmi2): the 44 FMI 2.0 functions of one model under their
//! C names. Each wrapper only forwards its arguments to the generic function of the same
//! name in `abi.rs`, so a model's binary is one line:
//!
//! ```ignore
//! parachute::export_fmi2!(parachute::parachute::ParachuteModel: CoSimulation, ModelExchange);
//! ```
//!
//! The interfaces named are the ones the model implements; the functions of an interface
//! not named refuse every call with fmi2Error. A compile-time check ties the list to the
//! interfaces the model's modelDescription.xml declares. `in_process` gives the same
//! functions without C names, for hosts that link the model (tests, benchmarks).
//!
//! The functions and their C signatures are written once, in `__fmi2_functions!` (see
//! [`crate::fmi::export`]).

/// Exports the FMI 2.0 functions of a model (see the module documentation).
#[macro_export]
macro_rules! export_fmi2 {
    ($($model:tt)*) => {
        $crate::__fmi_export!(
            fmi2 __fmi2_functions __fmi2_model __fmi2_exports
            {CallbackFunctions, Component, EventInfoC, Fmi2Boolean, Fmi2Status, Fmi2String, FmuState, ValueReference}
            $($model)*
        );
    };
}

/// The 44 FMI 2.0 functions with the C signatures of fmi2FunctionTypes.h, each written once
/// (see [`crate::fmi::export`] for the groups).
#[doc(hidden)]
#[macro_export]
macro_rules! __fmi2_functions {
    ($then:ident!($($pre:tt)*)) => {
        $crate::$then! { $($pre)*
            platform GetTypesPlatform => fmi2GetTypesPlatform() -> *const c_char;
            platform GetVersion => fmi2GetVersion() -> *const c_char;
            common Instantiate => fmi2Instantiate(instance_name: Fmi2String, fmu_type: c_int, fmu_guid: Fmi2String, fmu_resource_location: Fmi2String, functions: *const CallbackFunctions, visible: Fmi2Boolean, logging_on: Fmi2Boolean) -> Component;
            common FreeInstance => fmi2FreeInstance(c: Component) -> ();
            common SetDebugLogging => fmi2SetDebugLogging(c: Component, logging_on: Fmi2Boolean, n_categories: usize, categories: *const Fmi2String) -> Fmi2Status;
            common SetupExperiment => fmi2SetupExperiment(c: Component, tolerance_defined: Fmi2Boolean, tolerance: f64, start_time: f64, stop_time_defined: Fmi2Boolean, stop_time: f64) -> Fmi2Status;
            common EnterInitializationMode => fmi2EnterInitializationMode(c: Component) -> Fmi2Status;
            common ExitInitializationMode => fmi2ExitInitializationMode(c: Component) -> Fmi2Status;
            common Terminate => fmi2Terminate(c: Component) -> Fmi2Status;
            common Reset => fmi2Reset(c: Component) -> Fmi2Status;
            common GetReal => fmi2GetReal(c: Component, vr: *const ValueReference, nvr: usize, value: *mut f64) -> Fmi2Status;
            common GetInteger => fmi2GetInteger(c: Component, vr: *const ValueReference, nvr: usize, value: *mut c_int) -> Fmi2Status;
            common GetBoolean => fmi2GetBoolean(c: Component, vr: *const ValueReference, nvr: usize, value: *mut Fmi2Boolean) -> Fmi2Status;
            common GetString => fmi2GetString(c: Component, vr: *const ValueReference, nvr: usize, value: *mut Fmi2String) -> Fmi2Status;
            common SetReal => fmi2SetReal(c: Component, vr: *const ValueReference, nvr: usize, value: *const f64) -> Fmi2Status;
            common SetInteger => fmi2SetInteger(c: Component, vr: *const ValueReference, nvr: usize, value: *const c_int) -> Fmi2Status;
            common SetBoolean => fmi2SetBoolean(c: Component, vr: *const ValueReference, nvr: usize, value: *const Fmi2Boolean) -> Fmi2Status;
            common SetString => fmi2SetString(c: Component, vr: *const ValueReference, nvr: usize, value: *const Fmi2String) -> Fmi2Status;
            common GetFMUstate => fmi2GetFMUstate(c: Component, state: *mut FmuState) -> Fmi2Status;
            common SetFMUstate => fmi2SetFMUstate(c: Component, state: FmuState) -> Fmi2Status;
            common FreeFMUstate => fmi2FreeFMUstate(c: Component, state: *mut FmuState) -> Fmi2Status;
            common SerializedFMUstateSize => fmi2SerializedFMUstateSize(c: Component, state: FmuState, size: *mut usize) -> Fmi2Status;
            common SerializeFMUstate => fmi2SerializeFMUstate(c: Component, state: FmuState, serialized: *mut c_char, size: usize) -> Fmi2Status;
            common DeSerializeFMUstate => fmi2DeSerializeFMUstate(c: Component, serialized: *const c_char, size: usize, state: *mut FmuState) -> Fmi2Status;
            common GetDirectionalDerivative => fmi2GetDirectionalDerivative(c: Component, v_unknown_ref: *const ValueReference, n_unknown: usize, v_known_ref: *const ValueReference, n_known: usize, dv_known: *const f64, dv_unknown: *mut f64) -> Fmi2Status;
            cs SetRealInputDerivatives => fmi2SetRealInputDerivatives(c: Component, vr: *const ValueReference, nvr: usize, order: *const c_int, value: *const f64) -> Fmi2Status;
            cs GetRealOutputDerivatives => fmi2GetRealOutputDerivatives(c: Component, vr: *const ValueReference, nvr: usize, order: *const c_int, value: *mut f64) -> Fmi2Status;
            cs DoStep => fmi2DoStep(c: Component, current_communication_point: f64, communication_step_size: f64, no_set_fmu_state_prior_to_current_point: Fmi2Boolean) -> Fmi2Status;
            cs CancelStep => fmi2CancelStep(c: Component) -> Fmi2Status;
            cs GetStatus => fmi2GetStatus(c: Component, kind: c_int, value: *mut Fmi2Status) -> Fmi2Status;
            cs GetRealStatus => fmi2GetRealStatus(c: Component, kind: c_int, value: *mut f64) -> Fmi2Status;
            cs GetIntegerStatus => fmi2GetIntegerStatus(c: Component, kind: c_int, value: *mut c_int) -> Fmi2Status;
            cs GetBooleanStatus => fmi2GetBooleanStatus(c: Component, kind: c_int, value: *mut Fmi2Boolean) -> Fmi2Status;
            cs GetStringStatus => fmi2GetStringStatus(c: Component, kind: c_int, value: *mut Fmi2String) -> Fmi2Status;
            me EnterEventMode => fmi2EnterEventMode(c: Component) -> Fmi2Status;
            me NewDiscreteStates => fmi2NewDiscreteStates(c: Component, event_info: *mut EventInfoC) -> Fmi2Status;
            me EnterContinuousTimeMode => fmi2EnterContinuousTimeMode(c: Component) -> Fmi2Status;
            me CompletedIntegratorStep => fmi2CompletedIntegratorStep(c: Component, no_set_fmu_state_prior_to_current_point: Fmi2Boolean, enter_event_mode: *mut Fmi2Boolean, terminate_simulation: *mut Fmi2Boolean) -> Fmi2Status;
            me SetTime => fmi2SetTime(c: Component, time: f64) -> Fmi2Status;
            me SetContinuousStates => fmi2SetContinuousStates(c: Component, x: *const f64, nx: usize) -> Fmi2Status;
            me GetDerivatives => fmi2GetDerivatives(c: Component, derivatives: *mut f64, nx: usize) -> Fmi2Status;
            me GetEventIndicators => fmi2GetEventIndicators(c: Component, event_indicators: *mut f64, ni: usize) -> Fmi2Status;
            me GetContinuousStates => fmi2GetContinuousStates(c: Component, x: *mut f64, nx: usize) -> Fmi2Status;
            me GetNominalsOfContinuousStates => fmi2GetNominalsOfContinuousStates(c: Component, x_nominal: *mut f64, nx: usize) -> Fmi2Status;
        }
    };
}
