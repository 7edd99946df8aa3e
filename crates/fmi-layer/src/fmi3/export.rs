//! [`export_fmi3!`](crate::export_fmi3): the FMI 3.0 functions of one model under their C
//! names, next to its FMI 2.0 ones (the names differ, so one binary serves both FMUs):
//!
//! ```ignore
//! parachute::export_fmi3!(parachute::parachute::ParachuteModel: CoSimulation, ModelExchange);
//! ```
//!
//! As with [`export_fmi2!`](crate::export_fmi2), each wrapper forwards to the generic
//! function of its name in `abi.rs`, the functions of an interface not named refuse every
//! call, and a compile-time check ties the list to the interfaces the XML declares. What no
//! model here has (clocks, Configuration Mode, Scheduled Execution, evaluated discrete
//! states, the variable-dependency functions) is refused with fmi3Error.

/// Exports the FMI 3.0 functions of a model (see the module documentation).
#[macro_export]
macro_rules! export_fmi3 {
    ($M:ty: CoSimulation, ModelExchange) => { $crate::__fmi3!([no_mangle] $M, cs, me); };
    ($M:ty: CoSimulation) => { $crate::__fmi3!([no_mangle] $M, cs, no_me); };
    ($M:ty: ModelExchange) => { $crate::__fmi3!([no_mangle] $M, no_cs, me); };
    (in_process $M:ty: CoSimulation, ModelExchange) => { $crate::__fmi3!([inline] $M, cs, me); };
    (in_process $M:ty: CoSimulation) => { $crate::__fmi3!([inline] $M, cs, no_me); };
    (in_process $M:ty: ModelExchange) => { $crate::__fmi3!([inline] $M, no_cs, me); };
}

#[doc(hidden)]
#[macro_export]
macro_rules! __fmi3 {
    ([$a:meta] $M:ty, $cs:ident, $me:ident) => {
        const _: () = $crate::fmi::vars::check(<$M as $crate::fmi::model::Model>::DESCRIPTION);
        const _: () = assert!(
            <$M as $crate::fmi::model::Model>::DESCRIPTION.co_simulation == $crate::__fmi_flag!($cs)
                && <$M as $crate::fmi::model::Model>::DESCRIPTION.model_exchange == $crate::__fmi_flag!($me),
            "the interfaces given to export_fmi3! differ from those modelDescription.xml declares"
        );

        #[$a]
        #[allow(non_snake_case)]
        pub extern "C" fn fmi3GetVersion() -> *const ::std::ffi::c_char {
            $crate::fmi3::abi::fmi3GetVersion()
        }

        #[$a]
        #[allow(non_snake_case, clippy::too_many_arguments)]
        pub extern "C" fn fmi3InstantiateScheduledExecution(
            instance_name: $crate::fmi3::abi::Fmi3String,
            instantiation_token: $crate::fmi3::abi::Fmi3String,
            resource_path: $crate::fmi3::abi::Fmi3String,
            visible: $crate::fmi3::abi::Fmi3Boolean,
            logging_on: $crate::fmi3::abi::Fmi3Boolean,
            instance_environment: *mut ::std::ffi::c_void,
            log_message: Option<$crate::fmi3::abi::LogMessageFn>,
            clock_update: *const ::std::ffi::c_void,
            lock_preemption: *const ::std::ffi::c_void,
            unlock_preemption: *const ::std::ffi::c_void,
        ) -> $crate::fmi3::abi::Fmi3Instance {
            $crate::fmi3::abi::fmi3InstantiateScheduledExecution::<$M>(
                instance_name, instantiation_token, resource_path, visible, logging_on,
                instance_environment, log_message, clock_update, lock_preemption,
                unlock_preemption,
            )
        }

        #[$a]
        #[allow(unsafe_code, non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi3InstantiateModelExchange(
            instance_name: $crate::fmi3::abi::Fmi3String,
            instantiation_token: $crate::fmi3::abi::Fmi3String,
            resource_path: $crate::fmi3::abi::Fmi3String,
            visible: $crate::fmi3::abi::Fmi3Boolean,
            logging_on: $crate::fmi3::abi::Fmi3Boolean,
            instance_environment: *mut ::std::ffi::c_void,
            log_message: Option<$crate::fmi3::abi::LogMessageFn>,
        ) -> $crate::fmi3::abi::Fmi3Instance {
            // SAFETY: the host's arguments, passed on unchanged; the contract is the standard's.
            unsafe {
                $crate::fmi3::abi::fmi3InstantiateModelExchange::<$M>(
                    instance_name, instantiation_token, resource_path, visible, logging_on,
                    instance_environment, log_message,
                )
            }
        }

        #[$a]
        #[allow(unsafe_code, non_snake_case, clippy::missing_safety_doc, clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi3InstantiateCoSimulation(
            instance_name: $crate::fmi3::abi::Fmi3String,
            instantiation_token: $crate::fmi3::abi::Fmi3String,
            resource_path: $crate::fmi3::abi::Fmi3String,
            visible: $crate::fmi3::abi::Fmi3Boolean,
            logging_on: $crate::fmi3::abi::Fmi3Boolean,
            event_mode_used: $crate::fmi3::abi::Fmi3Boolean,
            early_return_allowed: $crate::fmi3::abi::Fmi3Boolean,
            required_intermediate_variables: *const $crate::fmi3::abi::ValueReference,
            n_required_intermediate_variables: usize,
            instance_environment: *mut ::std::ffi::c_void,
            log_message: Option<$crate::fmi3::abi::LogMessageFn>,
            intermediate_update: *const ::std::ffi::c_void,
        ) -> $crate::fmi3::abi::Fmi3Instance {
            // SAFETY: the host's arguments, passed on unchanged; the contract is the standard's.
            unsafe {
                $crate::fmi3::abi::fmi3InstantiateCoSimulation::<$M>(
                    instance_name, instantiation_token, resource_path, visible, logging_on,
                    event_mode_used, early_return_allowed, required_intermediate_variables,
                    n_required_intermediate_variables, instance_environment, log_message,
                    intermediate_update,
                )
            }
        }

        #[$a]
        #[allow(unsafe_code, non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi3FreeInstance(instance: $crate::fmi3::abi::Fmi3Instance) {
            // SAFETY: the host's argument, passed on unchanged; the contract is the standard's.
            unsafe { $crate::fmi3::abi::fmi3FreeInstance::<$M>(instance) }
        }

        // the C types of the signatures below, by their short names (value references are u32)
        #[allow(unused_imports)]
        use $crate::fmi3::abi::{Fmi3Boolean, Fmi3FmuState, Fmi3Instance, Fmi3Status, Fmi3String};
        $crate::__fmi_fns!(fmi3 yes [$a] $M;
        SetDebugLogging => fmi3SetDebugLogging(c: Fmi3Instance, logging_on: Fmi3Boolean, n_categories: usize, categories: *const Fmi3String) -> Fmi3Status;
        EnterInitializationMode => fmi3EnterInitializationMode(c: Fmi3Instance, tolerance_defined: Fmi3Boolean, tolerance: f64, start_time: f64, stop_time_defined: Fmi3Boolean, stop_time: f64) -> Fmi3Status;
        ExitInitializationMode => fmi3ExitInitializationMode(c: Fmi3Instance) -> Fmi3Status;
        EnterEventMode => fmi3EnterEventMode(c: Fmi3Instance) -> Fmi3Status;
        Terminate => fmi3Terminate(c: Fmi3Instance) -> Fmi3Status;
        Reset => fmi3Reset(c: Fmi3Instance) -> Fmi3Status;
        GetFloat32 => fmi3GetFloat32(c: Fmi3Instance, vr: *const u32, nvr: usize, values: *mut f32, n_values: usize) -> Fmi3Status;
        GetFloat64 => fmi3GetFloat64(c: Fmi3Instance, vr: *const u32, nvr: usize, values: *mut f64, n_values: usize) -> Fmi3Status;
        GetInt8 => fmi3GetInt8(c: Fmi3Instance, vr: *const u32, nvr: usize, values: *mut i8, n_values: usize) -> Fmi3Status;
        GetUInt8 => fmi3GetUInt8(c: Fmi3Instance, vr: *const u32, nvr: usize, values: *mut u8, n_values: usize) -> Fmi3Status;
        GetInt16 => fmi3GetInt16(c: Fmi3Instance, vr: *const u32, nvr: usize, values: *mut i16, n_values: usize) -> Fmi3Status;
        GetUInt16 => fmi3GetUInt16(c: Fmi3Instance, vr: *const u32, nvr: usize, values: *mut u16, n_values: usize) -> Fmi3Status;
        GetInt32 => fmi3GetInt32(c: Fmi3Instance, vr: *const u32, nvr: usize, values: *mut i32, n_values: usize) -> Fmi3Status;
        GetUInt32 => fmi3GetUInt32(c: Fmi3Instance, vr: *const u32, nvr: usize, values: *mut u32, n_values: usize) -> Fmi3Status;
        GetInt64 => fmi3GetInt64(c: Fmi3Instance, vr: *const u32, nvr: usize, values: *mut i64, n_values: usize) -> Fmi3Status;
        GetUInt64 => fmi3GetUInt64(c: Fmi3Instance, vr: *const u32, nvr: usize, values: *mut u64, n_values: usize) -> Fmi3Status;
        GetBoolean => fmi3GetBoolean(c: Fmi3Instance, vr: *const u32, nvr: usize, values: *mut Fmi3Boolean, n_values: usize) -> Fmi3Status;
        GetString => fmi3GetString(c: Fmi3Instance, vr: *const u32, nvr: usize, values: *mut Fmi3String, n_values: usize) -> Fmi3Status;
        GetBinary => fmi3GetBinary(c: Fmi3Instance, vr: *const u32, nvr: usize, value_sizes: *mut usize, values: *mut *const u8, n_values: usize) -> Fmi3Status;
        SetFloat32 => fmi3SetFloat32(c: Fmi3Instance, vr: *const u32, nvr: usize, values: *const f32, n_values: usize) -> Fmi3Status;
        SetFloat64 => fmi3SetFloat64(c: Fmi3Instance, vr: *const u32, nvr: usize, values: *const f64, n_values: usize) -> Fmi3Status;
        SetInt8 => fmi3SetInt8(c: Fmi3Instance, vr: *const u32, nvr: usize, values: *const i8, n_values: usize) -> Fmi3Status;
        SetUInt8 => fmi3SetUInt8(c: Fmi3Instance, vr: *const u32, nvr: usize, values: *const u8, n_values: usize) -> Fmi3Status;
        SetInt16 => fmi3SetInt16(c: Fmi3Instance, vr: *const u32, nvr: usize, values: *const i16, n_values: usize) -> Fmi3Status;
        SetUInt16 => fmi3SetUInt16(c: Fmi3Instance, vr: *const u32, nvr: usize, values: *const u16, n_values: usize) -> Fmi3Status;
        SetInt32 => fmi3SetInt32(c: Fmi3Instance, vr: *const u32, nvr: usize, values: *const i32, n_values: usize) -> Fmi3Status;
        SetUInt32 => fmi3SetUInt32(c: Fmi3Instance, vr: *const u32, nvr: usize, values: *const u32, n_values: usize) -> Fmi3Status;
        SetInt64 => fmi3SetInt64(c: Fmi3Instance, vr: *const u32, nvr: usize, values: *const i64, n_values: usize) -> Fmi3Status;
        SetUInt64 => fmi3SetUInt64(c: Fmi3Instance, vr: *const u32, nvr: usize, values: *const u64, n_values: usize) -> Fmi3Status;
        SetBoolean => fmi3SetBoolean(c: Fmi3Instance, vr: *const u32, nvr: usize, values: *const Fmi3Boolean, n_values: usize) -> Fmi3Status;
        SetString => fmi3SetString(c: Fmi3Instance, vr: *const u32, nvr: usize, values: *const Fmi3String, n_values: usize) -> Fmi3Status;
        SetBinary => fmi3SetBinary(c: Fmi3Instance, vr: *const u32, nvr: usize, value_sizes: *const usize, values: *const *const u8, n_values: usize) -> Fmi3Status;
        GetFMUState => fmi3GetFMUState(c: Fmi3Instance, state: *mut Fmi3FmuState) -> Fmi3Status;
        SetFMUState => fmi3SetFMUState(c: Fmi3Instance, state: Fmi3FmuState) -> Fmi3Status;
        FreeFMUState => fmi3FreeFMUState(c: Fmi3Instance, state: *mut Fmi3FmuState) -> Fmi3Status;
        SerializedFMUStateSize => fmi3SerializedFMUStateSize(c: Fmi3Instance, state: Fmi3FmuState, size: *mut usize) -> Fmi3Status;
        SerializeFMUState => fmi3SerializeFMUState(c: Fmi3Instance, state: Fmi3FmuState, serialized: *mut u8, size: usize) -> Fmi3Status;
        DeserializeFMUState => fmi3DeserializeFMUState(c: Fmi3Instance, serialized: *const u8, size: usize, state: *mut Fmi3FmuState) -> Fmi3Status;
        GetDirectionalDerivative => fmi3GetDirectionalDerivative(c: Fmi3Instance, unknowns: *const u32, n_unknowns: usize, knowns: *const u32, n_knowns: usize, seed: *const f64, n_seed: usize, sensitivity: *mut f64, n_sensitivity: usize) -> Fmi3Status;
        GetAdjointDerivative => fmi3GetAdjointDerivative(c: Fmi3Instance, unknowns: *const u32, n_unknowns: usize, knowns: *const u32, n_knowns: usize, seed: *const f64, n_seed: usize, sensitivity: *mut f64, n_sensitivity: usize) -> Fmi3Status;
        );
        $crate::__fmi_fns!(fmi3 no [$a] $M;
        GetClock => fmi3GetClock(c: Fmi3Instance, vr: *const u32, nvr: usize, values: *mut Fmi3Boolean) -> Fmi3Status;
        SetClock => fmi3SetClock(c: Fmi3Instance, vr: *const u32, nvr: usize, values: *const Fmi3Boolean) -> Fmi3Status;
        GetNumberOfVariableDependencies => fmi3GetNumberOfVariableDependencies(c: Fmi3Instance, vr: u32, n: *mut usize) -> Fmi3Status;
        GetVariableDependencies => fmi3GetVariableDependencies(c: Fmi3Instance, dependent: u32, element_indices_of_dependent: *mut usize, independents: *mut u32, element_indices_of_independents: *mut usize, dependency_kinds: *mut ::std::ffi::c_int, n: usize) -> Fmi3Status;
        EnterConfigurationMode => fmi3EnterConfigurationMode(c: Fmi3Instance) -> Fmi3Status;
        ExitConfigurationMode => fmi3ExitConfigurationMode(c: Fmi3Instance) -> Fmi3Status;
        GetIntervalDecimal => fmi3GetIntervalDecimal(c: Fmi3Instance, vr: *const u32, nvr: usize, intervals: *mut f64, qualifiers: *mut ::std::ffi::c_int) -> Fmi3Status;
        GetIntervalFraction => fmi3GetIntervalFraction(c: Fmi3Instance, vr: *const u32, nvr: usize, counters: *mut u64, resolutions: *mut u64, qualifiers: *mut ::std::ffi::c_int) -> Fmi3Status;
        GetShiftDecimal => fmi3GetShiftDecimal(c: Fmi3Instance, vr: *const u32, nvr: usize, shifts: *mut f64) -> Fmi3Status;
        GetShiftFraction => fmi3GetShiftFraction(c: Fmi3Instance, vr: *const u32, nvr: usize, counters: *mut u64, resolutions: *mut u64) -> Fmi3Status;
        SetIntervalDecimal => fmi3SetIntervalDecimal(c: Fmi3Instance, vr: *const u32, nvr: usize, intervals: *const f64) -> Fmi3Status;
        SetIntervalFraction => fmi3SetIntervalFraction(c: Fmi3Instance, vr: *const u32, nvr: usize, counters: *const u64, resolutions: *const u64) -> Fmi3Status;
        SetShiftDecimal => fmi3SetShiftDecimal(c: Fmi3Instance, vr: *const u32, nvr: usize, shifts: *const f64) -> Fmi3Status;
        SetShiftFraction => fmi3SetShiftFraction(c: Fmi3Instance, vr: *const u32, nvr: usize, counters: *const u64, resolutions: *const u64) -> Fmi3Status;
        EvaluateDiscreteStates => fmi3EvaluateDiscreteStates(c: Fmi3Instance) -> Fmi3Status;
        ActivateModelPartition => fmi3ActivateModelPartition(c: Fmi3Instance, clock_reference: u32, activation_time: f64) -> Fmi3Status;
        );
        $crate::__fmi_fns!(fmi3 $cs [$a] $M;
        EnterStepMode => fmi3EnterStepMode(c: Fmi3Instance) -> Fmi3Status;
        GetOutputDerivatives => fmi3GetOutputDerivatives(c: Fmi3Instance, vr: *const u32, nvr: usize, orders: *const i32, values: *mut f64, n_values: usize) -> Fmi3Status;
        DoStep => fmi3DoStep(c: Fmi3Instance, current_communication_point: f64, communication_step_size: f64, no_set_fmu_state_prior_to_current_point: Fmi3Boolean, event_handling_needed: *mut Fmi3Boolean, terminate_simulation: *mut Fmi3Boolean, early_return: *mut Fmi3Boolean, last_successful_time: *mut f64) -> Fmi3Status;
        );
        $crate::__fmi_fns!(fmi3 $me [$a] $M;
        UpdateDiscreteStates => fmi3UpdateDiscreteStates(c: Fmi3Instance, discrete_states_need_update: *mut Fmi3Boolean, terminate_simulation: *mut Fmi3Boolean, nominals_changed: *mut Fmi3Boolean, values_changed: *mut Fmi3Boolean, next_event_time_defined: *mut Fmi3Boolean, next_event_time: *mut f64) -> Fmi3Status;
        EnterContinuousTimeMode => fmi3EnterContinuousTimeMode(c: Fmi3Instance) -> Fmi3Status;
        CompletedIntegratorStep => fmi3CompletedIntegratorStep(c: Fmi3Instance, no_set_fmu_state_prior_to_current_point: Fmi3Boolean, enter_event_mode: *mut Fmi3Boolean, terminate_simulation: *mut Fmi3Boolean) -> Fmi3Status;
        SetTime => fmi3SetTime(c: Fmi3Instance, time: f64) -> Fmi3Status;
        SetContinuousStates => fmi3SetContinuousStates(c: Fmi3Instance, x: *const f64, nx: usize) -> Fmi3Status;
        GetContinuousStateDerivatives => fmi3GetContinuousStateDerivatives(c: Fmi3Instance, derivatives: *mut f64, nx: usize) -> Fmi3Status;
        GetEventIndicators => fmi3GetEventIndicators(c: Fmi3Instance, event_indicators: *mut f64, ni: usize) -> Fmi3Status;
        GetContinuousStates => fmi3GetContinuousStates(c: Fmi3Instance, x: *mut f64, nx: usize) -> Fmi3Status;
        GetNominalsOfContinuousStates => fmi3GetNominalsOfContinuousStates(c: Fmi3Instance, nominals: *mut f64, nx: usize) -> Fmi3Status;
        GetNumberOfEventIndicators => fmi3GetNumberOfEventIndicators(c: Fmi3Instance, n: *mut usize) -> Fmi3Status;
        GetNumberOfContinuousStates => fmi3GetNumberOfContinuousStates(c: Fmi3Instance, n: *mut usize) -> Fmi3Status;
        );
    };
}
