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

/// Exports the FMI 2.0 functions of a model (see the module documentation).
#[macro_export]
macro_rules! export_fmi2 {
    ($M:ty: CoSimulation, ModelExchange) => { $crate::__fmi2!([no_mangle] $M, cs, me); };
    ($M:ty: CoSimulation) => { $crate::__fmi2!([no_mangle] $M, cs, no_me); };
    ($M:ty: ModelExchange) => { $crate::__fmi2!([no_mangle] $M, no_cs, me); };
    (in_process $M:ty: CoSimulation, ModelExchange) => { $crate::__fmi2!([inline] $M, cs, me); };
    (in_process $M:ty: CoSimulation) => { $crate::__fmi2!([inline] $M, cs, no_me); };
    (in_process $M:ty: ModelExchange) => { $crate::__fmi2!([inline] $M, no_cs, me); };
}

#[doc(hidden)]
#[macro_export]
macro_rules! __fmi2 {
    ([$a:meta] $M:ty, $cs:ident, $me:ident) => {
        const _: () = $crate::fmi::vars::check(<$M as $crate::fmi::model::Model>::DESCRIPTION);
        const _: () = assert!(
            <$M as $crate::fmi::model::Model>::DESCRIPTION.co_simulation == $crate::__fmi_flag!($cs)
                && <$M as $crate::fmi::model::Model>::DESCRIPTION.model_exchange == $crate::__fmi_flag!($me),
            "the interfaces given to export_fmi2! differ from those modelDescription.xml declares"
        );
        #[$a]
        #[allow(unsafe_code, non_snake_case, clippy::missing_safety_doc, clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi2Instantiate(
            instance_name: $crate::fmi2::abi::Fmi2String,
            fmu_type: ::std::ffi::c_int,
            fmu_guid: $crate::fmi2::abi::Fmi2String,
            fmu_resource_location: $crate::fmi2::abi::Fmi2String,
            functions: *const $crate::fmi2::abi::CallbackFunctions,
            visible: $crate::fmi2::abi::Fmi2Boolean,
            logging_on: $crate::fmi2::abi::Fmi2Boolean,
        ) -> $crate::fmi2::abi::Component {
            // SAFETY: the host's arguments, passed on unchanged; the contract is the standard's.
            unsafe {
                $crate::fmi2::abi::fmi2Instantiate::<$M>(
                    instance_name, fmu_type, fmu_guid, fmu_resource_location, functions,
                    visible, logging_on,
                )
            }
        }

        #[$a]
        #[allow(non_snake_case)]
        pub extern "C" fn fmi2GetTypesPlatform() -> *const ::std::ffi::c_char {
            $crate::fmi2::abi::fmi2GetTypesPlatform()
        }

        #[$a]
        #[allow(non_snake_case)]
        pub extern "C" fn fmi2GetVersion() -> *const ::std::ffi::c_char {
            $crate::fmi2::abi::fmi2GetVersion()
        }
        // the C types of the signatures below, by their short names
        #[allow(unused_imports)]
        use $crate::fmi2::abi::{Component, EventInfoC, Fmi2Boolean, Fmi2Status, Fmi2String, FmuState, ValueReference};
        #[allow(unused_imports)]
        use ::std::ffi::{c_char, c_int};
        $crate::__fmi_fns!(fmi2 yes [$a] $M;
        FreeInstance => fmi2FreeInstance(c: Component) -> ();
        SetDebugLogging => fmi2SetDebugLogging(c: Component, logging_on: Fmi2Boolean, n_categories: usize, categories: *const Fmi2String) -> Fmi2Status;
        SetupExperiment => fmi2SetupExperiment(c: Component, tolerance_defined: Fmi2Boolean, tolerance: f64, start_time: f64, stop_time_defined: Fmi2Boolean, stop_time: f64) -> Fmi2Status;
        EnterInitializationMode => fmi2EnterInitializationMode(c: Component) -> Fmi2Status;
        ExitInitializationMode => fmi2ExitInitializationMode(c: Component) -> Fmi2Status;
        Terminate => fmi2Terminate(c: Component) -> Fmi2Status;
        Reset => fmi2Reset(c: Component) -> Fmi2Status;
        GetReal => fmi2GetReal(c: Component, vr: *const ValueReference, nvr: usize, value: *mut f64) -> Fmi2Status;
        GetInteger => fmi2GetInteger(c: Component, vr: *const ValueReference, nvr: usize, value: *mut c_int) -> Fmi2Status;
        GetBoolean => fmi2GetBoolean(c: Component, vr: *const ValueReference, nvr: usize, value: *mut Fmi2Boolean) -> Fmi2Status;
        GetString => fmi2GetString(c: Component, vr: *const ValueReference, nvr: usize, value: *mut Fmi2String) -> Fmi2Status;
        SetReal => fmi2SetReal(c: Component, vr: *const ValueReference, nvr: usize, value: *const f64) -> Fmi2Status;
        SetInteger => fmi2SetInteger(c: Component, vr: *const ValueReference, nvr: usize, value: *const c_int) -> Fmi2Status;
        SetBoolean => fmi2SetBoolean(c: Component, vr: *const ValueReference, nvr: usize, value: *const Fmi2Boolean) -> Fmi2Status;
        SetString => fmi2SetString(c: Component, vr: *const ValueReference, nvr: usize, value: *const Fmi2String) -> Fmi2Status;
        GetFMUstate => fmi2GetFMUstate(c: Component, state: *mut FmuState) -> Fmi2Status;
        SetFMUstate => fmi2SetFMUstate(c: Component, state: FmuState) -> Fmi2Status;
        FreeFMUstate => fmi2FreeFMUstate(c: Component, state: *mut FmuState) -> Fmi2Status;
        SerializedFMUstateSize => fmi2SerializedFMUstateSize(c: Component, state: FmuState, size: *mut usize) -> Fmi2Status;
        SerializeFMUstate => fmi2SerializeFMUstate(c: Component, state: FmuState, serialized: *mut c_char, size: usize) -> Fmi2Status;
        DeSerializeFMUstate => fmi2DeSerializeFMUstate(c: Component, serialized: *const c_char, size: usize, state: *mut FmuState) -> Fmi2Status;
        GetDirectionalDerivative => fmi2GetDirectionalDerivative(c: Component, v_unknown_ref: *const ValueReference, n_unknown: usize, v_known_ref: *const ValueReference, n_known: usize, dv_known: *const f64, dv_unknown: *mut f64) -> Fmi2Status;
        );
        $crate::__fmi_fns!(fmi2 $cs [$a] $M;
        SetRealInputDerivatives => fmi2SetRealInputDerivatives(c: Component, vr: *const ValueReference, nvr: usize, order: *const c_int, value: *const f64) -> Fmi2Status;
        GetRealOutputDerivatives => fmi2GetRealOutputDerivatives(c: Component, vr: *const ValueReference, nvr: usize, order: *const c_int, value: *mut f64) -> Fmi2Status;
        DoStep => fmi2DoStep(c: Component, current_communication_point: f64, communication_step_size: f64, no_set_fmu_state_prior_to_current_point: Fmi2Boolean) -> Fmi2Status;
        CancelStep => fmi2CancelStep(c: Component) -> Fmi2Status;
        GetStatus => fmi2GetStatus(c: Component, kind: c_int, value: *mut Fmi2Status) -> Fmi2Status;
        GetRealStatus => fmi2GetRealStatus(c: Component, kind: c_int, value: *mut f64) -> Fmi2Status;
        GetIntegerStatus => fmi2GetIntegerStatus(c: Component, kind: c_int, value: *mut c_int) -> Fmi2Status;
        GetBooleanStatus => fmi2GetBooleanStatus(c: Component, kind: c_int, value: *mut Fmi2Boolean) -> Fmi2Status;
        GetStringStatus => fmi2GetStringStatus(c: Component, kind: c_int, value: *mut Fmi2String) -> Fmi2Status;
        );
        $crate::__fmi_fns!(fmi2 $me [$a] $M;
        EnterEventMode => fmi2EnterEventMode(c: Component) -> Fmi2Status;
        NewDiscreteStates => fmi2NewDiscreteStates(c: Component, event_info: *mut EventInfoC) -> Fmi2Status;
        EnterContinuousTimeMode => fmi2EnterContinuousTimeMode(c: Component) -> Fmi2Status;
        CompletedIntegratorStep => fmi2CompletedIntegratorStep(c: Component, no_set_fmu_state_prior_to_current_point: Fmi2Boolean, enter_event_mode: *mut Fmi2Boolean, terminate_simulation: *mut Fmi2Boolean) -> Fmi2Status;
        SetTime => fmi2SetTime(c: Component, time: f64) -> Fmi2Status;
        SetContinuousStates => fmi2SetContinuousStates(c: Component, x: *const f64, nx: usize) -> Fmi2Status;
        GetDerivatives => fmi2GetDerivatives(c: Component, derivatives: *mut f64, nx: usize) -> Fmi2Status;
        GetEventIndicators => fmi2GetEventIndicators(c: Component, event_indicators: *mut f64, ni: usize) -> Fmi2Status;
        GetContinuousStates => fmi2GetContinuousStates(c: Component, x: *mut f64, nx: usize) -> Fmi2Status;
        GetNominalsOfContinuousStates => fmi2GetNominalsOfContinuousStates(c: Component, x_nominal: *mut f64, nx: usize) -> Fmi2Status;
        );
    };
}
