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
//! states, the variable-dependency functions) is refused with fmi3Error. The functions and
//! their C signatures are written once, in `__fmi3_functions!` (see [`crate::fmi::export`]).

/// Exports the FMI 3.0 functions of a model (see the module documentation).
#[macro_export]
macro_rules! export_fmi3 {
    ($($model:tt)*) => {
        $crate::__fmi_export!(
            fmi3 __fmi3_functions __fmi3_model __fmi3_exports
            {Fmi3Boolean, Fmi3FmuState, Fmi3Instance, Fmi3Status, Fmi3String, LogMessageFn, ValueReference}
            $($model)*
        );
    };
}

/// The 75 FMI 3.0 functions with the C signatures of fmi3FunctionTypes.h, each written once
/// (see [`crate::fmi::export`] for the groups).
#[doc(hidden)]
#[macro_export]
macro_rules! __fmi3_functions {
    ($then:ident!($($pre:tt)*)) => {
        $crate::$then! { $($pre)*
            platform GetVersion => fmi3GetVersion() -> *const c_char;
            common InstantiateModelExchange => fmi3InstantiateModelExchange(instance_name: Fmi3String, instantiation_token: Fmi3String, resource_path: Fmi3String, visible: Fmi3Boolean, logging_on: Fmi3Boolean, instance_environment: *mut c_void, log_message: Option<LogMessageFn>) -> Fmi3Instance;
            common InstantiateCoSimulation => fmi3InstantiateCoSimulation(instance_name: Fmi3String, instantiation_token: Fmi3String, resource_path: Fmi3String, visible: Fmi3Boolean, logging_on: Fmi3Boolean, event_mode_used: Fmi3Boolean, early_return_allowed: Fmi3Boolean, required_intermediate_variables: *const ValueReference, n_required_intermediate_variables: usize, instance_environment: *mut c_void, log_message: Option<LogMessageFn>, intermediate_update: *const c_void) -> Fmi3Instance;
            common InstantiateScheduledExecution => fmi3InstantiateScheduledExecution(instance_name: Fmi3String, instantiation_token: Fmi3String, resource_path: Fmi3String, visible: Fmi3Boolean, logging_on: Fmi3Boolean, instance_environment: *mut c_void, log_message: Option<LogMessageFn>, clock_update: *const c_void, lock_preemption: *const c_void, unlock_preemption: *const c_void) -> Fmi3Instance;
            common FreeInstance => fmi3FreeInstance(c: Fmi3Instance) -> ();
            common SetDebugLogging => fmi3SetDebugLogging(c: Fmi3Instance, logging_on: Fmi3Boolean, n_categories: usize, categories: *const Fmi3String) -> Fmi3Status;
            common EnterInitializationMode => fmi3EnterInitializationMode(c: Fmi3Instance, tolerance_defined: Fmi3Boolean, tolerance: f64, start_time: f64, stop_time_defined: Fmi3Boolean, stop_time: f64) -> Fmi3Status;
            common ExitInitializationMode => fmi3ExitInitializationMode(c: Fmi3Instance) -> Fmi3Status;
            common EnterEventMode => fmi3EnterEventMode(c: Fmi3Instance) -> Fmi3Status;
            common Terminate => fmi3Terminate(c: Fmi3Instance) -> Fmi3Status;
            common Reset => fmi3Reset(c: Fmi3Instance) -> Fmi3Status;
            common GetFloat32 => fmi3GetFloat32(c: Fmi3Instance, vr: *const ValueReference, nvr: usize, values: *mut f32, n_values: usize) -> Fmi3Status;
            common GetFloat64 => fmi3GetFloat64(c: Fmi3Instance, vr: *const ValueReference, nvr: usize, values: *mut f64, n_values: usize) -> Fmi3Status;
            common GetInt8 => fmi3GetInt8(c: Fmi3Instance, vr: *const ValueReference, nvr: usize, values: *mut i8, n_values: usize) -> Fmi3Status;
            common GetUInt8 => fmi3GetUInt8(c: Fmi3Instance, vr: *const ValueReference, nvr: usize, values: *mut u8, n_values: usize) -> Fmi3Status;
            common GetInt16 => fmi3GetInt16(c: Fmi3Instance, vr: *const ValueReference, nvr: usize, values: *mut i16, n_values: usize) -> Fmi3Status;
            common GetUInt16 => fmi3GetUInt16(c: Fmi3Instance, vr: *const ValueReference, nvr: usize, values: *mut u16, n_values: usize) -> Fmi3Status;
            common GetInt32 => fmi3GetInt32(c: Fmi3Instance, vr: *const ValueReference, nvr: usize, values: *mut i32, n_values: usize) -> Fmi3Status;
            common GetUInt32 => fmi3GetUInt32(c: Fmi3Instance, vr: *const ValueReference, nvr: usize, values: *mut u32, n_values: usize) -> Fmi3Status;
            common GetInt64 => fmi3GetInt64(c: Fmi3Instance, vr: *const ValueReference, nvr: usize, values: *mut i64, n_values: usize) -> Fmi3Status;
            common GetUInt64 => fmi3GetUInt64(c: Fmi3Instance, vr: *const ValueReference, nvr: usize, values: *mut u64, n_values: usize) -> Fmi3Status;
            common GetBoolean => fmi3GetBoolean(c: Fmi3Instance, vr: *const ValueReference, nvr: usize, values: *mut Fmi3Boolean, n_values: usize) -> Fmi3Status;
            common GetString => fmi3GetString(c: Fmi3Instance, vr: *const ValueReference, nvr: usize, values: *mut Fmi3String, n_values: usize) -> Fmi3Status;
            common GetBinary => fmi3GetBinary(c: Fmi3Instance, vr: *const ValueReference, nvr: usize, value_sizes: *mut usize, values: *mut *const u8, n_values: usize) -> Fmi3Status;
            common SetFloat32 => fmi3SetFloat32(c: Fmi3Instance, vr: *const ValueReference, nvr: usize, values: *const f32, n_values: usize) -> Fmi3Status;
            common SetFloat64 => fmi3SetFloat64(c: Fmi3Instance, vr: *const ValueReference, nvr: usize, values: *const f64, n_values: usize) -> Fmi3Status;
            common SetInt8 => fmi3SetInt8(c: Fmi3Instance, vr: *const ValueReference, nvr: usize, values: *const i8, n_values: usize) -> Fmi3Status;
            common SetUInt8 => fmi3SetUInt8(c: Fmi3Instance, vr: *const ValueReference, nvr: usize, values: *const u8, n_values: usize) -> Fmi3Status;
            common SetInt16 => fmi3SetInt16(c: Fmi3Instance, vr: *const ValueReference, nvr: usize, values: *const i16, n_values: usize) -> Fmi3Status;
            common SetUInt16 => fmi3SetUInt16(c: Fmi3Instance, vr: *const ValueReference, nvr: usize, values: *const u16, n_values: usize) -> Fmi3Status;
            common SetInt32 => fmi3SetInt32(c: Fmi3Instance, vr: *const ValueReference, nvr: usize, values: *const i32, n_values: usize) -> Fmi3Status;
            common SetUInt32 => fmi3SetUInt32(c: Fmi3Instance, vr: *const ValueReference, nvr: usize, values: *const u32, n_values: usize) -> Fmi3Status;
            common SetInt64 => fmi3SetInt64(c: Fmi3Instance, vr: *const ValueReference, nvr: usize, values: *const i64, n_values: usize) -> Fmi3Status;
            common SetUInt64 => fmi3SetUInt64(c: Fmi3Instance, vr: *const ValueReference, nvr: usize, values: *const u64, n_values: usize) -> Fmi3Status;
            common SetBoolean => fmi3SetBoolean(c: Fmi3Instance, vr: *const ValueReference, nvr: usize, values: *const Fmi3Boolean, n_values: usize) -> Fmi3Status;
            common SetString => fmi3SetString(c: Fmi3Instance, vr: *const ValueReference, nvr: usize, values: *const Fmi3String, n_values: usize) -> Fmi3Status;
            common SetBinary => fmi3SetBinary(c: Fmi3Instance, vr: *const ValueReference, nvr: usize, value_sizes: *const usize, values: *const *const u8, n_values: usize) -> Fmi3Status;
            common GetFMUState => fmi3GetFMUState(c: Fmi3Instance, state: *mut Fmi3FmuState) -> Fmi3Status;
            common SetFMUState => fmi3SetFMUState(c: Fmi3Instance, state: Fmi3FmuState) -> Fmi3Status;
            common FreeFMUState => fmi3FreeFMUState(c: Fmi3Instance, state: *mut Fmi3FmuState) -> Fmi3Status;
            common SerializedFMUStateSize => fmi3SerializedFMUStateSize(c: Fmi3Instance, state: Fmi3FmuState, size: *mut usize) -> Fmi3Status;
            common SerializeFMUState => fmi3SerializeFMUState(c: Fmi3Instance, state: Fmi3FmuState, serialized: *mut u8, size: usize) -> Fmi3Status;
            common DeserializeFMUState => fmi3DeserializeFMUState(c: Fmi3Instance, serialized: *const u8, size: usize, state: *mut Fmi3FmuState) -> Fmi3Status;
            common GetDirectionalDerivative => fmi3GetDirectionalDerivative(c: Fmi3Instance, unknowns: *const ValueReference, n_unknowns: usize, knowns: *const ValueReference, n_knowns: usize, seed: *const f64, n_seed: usize, sensitivity: *mut f64, n_sensitivity: usize) -> Fmi3Status;
            common GetAdjointDerivative => fmi3GetAdjointDerivative(c: Fmi3Instance, unknowns: *const ValueReference, n_unknowns: usize, knowns: *const ValueReference, n_knowns: usize, seed: *const f64, n_seed: usize, sensitivity: *mut f64, n_sensitivity: usize) -> Fmi3Status;
            none GetClock => fmi3GetClock(c: Fmi3Instance, vr: *const ValueReference, nvr: usize, values: *mut Fmi3Boolean) -> Fmi3Status;
            none SetClock => fmi3SetClock(c: Fmi3Instance, vr: *const ValueReference, nvr: usize, values: *const Fmi3Boolean) -> Fmi3Status;
            none GetNumberOfVariableDependencies => fmi3GetNumberOfVariableDependencies(c: Fmi3Instance, vr: ValueReference, n: *mut usize) -> Fmi3Status;
            none GetVariableDependencies => fmi3GetVariableDependencies(c: Fmi3Instance, dependent: ValueReference, element_indices_of_dependent: *mut usize, independents: *mut ValueReference, element_indices_of_independents: *mut usize, dependency_kinds: *mut c_int, n: usize) -> Fmi3Status;
            none EnterConfigurationMode => fmi3EnterConfigurationMode(c: Fmi3Instance) -> Fmi3Status;
            none ExitConfigurationMode => fmi3ExitConfigurationMode(c: Fmi3Instance) -> Fmi3Status;
            none GetIntervalDecimal => fmi3GetIntervalDecimal(c: Fmi3Instance, vr: *const ValueReference, nvr: usize, intervals: *mut f64, qualifiers: *mut c_int) -> Fmi3Status;
            none GetIntervalFraction => fmi3GetIntervalFraction(c: Fmi3Instance, vr: *const ValueReference, nvr: usize, counters: *mut u64, resolutions: *mut u64, qualifiers: *mut c_int) -> Fmi3Status;
            none GetShiftDecimal => fmi3GetShiftDecimal(c: Fmi3Instance, vr: *const ValueReference, nvr: usize, shifts: *mut f64) -> Fmi3Status;
            none GetShiftFraction => fmi3GetShiftFraction(c: Fmi3Instance, vr: *const ValueReference, nvr: usize, counters: *mut u64, resolutions: *mut u64) -> Fmi3Status;
            none SetIntervalDecimal => fmi3SetIntervalDecimal(c: Fmi3Instance, vr: *const ValueReference, nvr: usize, intervals: *const f64) -> Fmi3Status;
            none SetIntervalFraction => fmi3SetIntervalFraction(c: Fmi3Instance, vr: *const ValueReference, nvr: usize, counters: *const u64, resolutions: *const u64) -> Fmi3Status;
            none SetShiftDecimal => fmi3SetShiftDecimal(c: Fmi3Instance, vr: *const ValueReference, nvr: usize, shifts: *const f64) -> Fmi3Status;
            none SetShiftFraction => fmi3SetShiftFraction(c: Fmi3Instance, vr: *const ValueReference, nvr: usize, counters: *const u64, resolutions: *const u64) -> Fmi3Status;
            none EvaluateDiscreteStates => fmi3EvaluateDiscreteStates(c: Fmi3Instance) -> Fmi3Status;
            none ActivateModelPartition => fmi3ActivateModelPartition(c: Fmi3Instance, clock_reference: ValueReference, activation_time: f64) -> Fmi3Status;
            cs EnterStepMode => fmi3EnterStepMode(c: Fmi3Instance) -> Fmi3Status;
            cs GetOutputDerivatives => fmi3GetOutputDerivatives(c: Fmi3Instance, vr: *const ValueReference, nvr: usize, orders: *const i32, values: *mut f64, n_values: usize) -> Fmi3Status;
            cs DoStep => fmi3DoStep(c: Fmi3Instance, current_communication_point: f64, communication_step_size: f64, no_set_fmu_state_prior_to_current_point: Fmi3Boolean, event_handling_needed: *mut Fmi3Boolean, terminate_simulation: *mut Fmi3Boolean, early_return: *mut Fmi3Boolean, last_successful_time: *mut f64) -> Fmi3Status;
            me UpdateDiscreteStates => fmi3UpdateDiscreteStates(c: Fmi3Instance, discrete_states_need_update: *mut Fmi3Boolean, terminate_simulation: *mut Fmi3Boolean, nominals_changed: *mut Fmi3Boolean, values_changed: *mut Fmi3Boolean, next_event_time_defined: *mut Fmi3Boolean, next_event_time: *mut f64) -> Fmi3Status;
            me EnterContinuousTimeMode => fmi3EnterContinuousTimeMode(c: Fmi3Instance) -> Fmi3Status;
            me CompletedIntegratorStep => fmi3CompletedIntegratorStep(c: Fmi3Instance, no_set_fmu_state_prior_to_current_point: Fmi3Boolean, enter_event_mode: *mut Fmi3Boolean, terminate_simulation: *mut Fmi3Boolean) -> Fmi3Status;
            me SetTime => fmi3SetTime(c: Fmi3Instance, time: f64) -> Fmi3Status;
            me SetContinuousStates => fmi3SetContinuousStates(c: Fmi3Instance, x: *const f64, nx: usize) -> Fmi3Status;
            me GetContinuousStateDerivatives => fmi3GetContinuousStateDerivatives(c: Fmi3Instance, derivatives: *mut f64, nx: usize) -> Fmi3Status;
            me GetEventIndicators => fmi3GetEventIndicators(c: Fmi3Instance, event_indicators: *mut f64, ni: usize) -> Fmi3Status;
            me GetContinuousStates => fmi3GetContinuousStates(c: Fmi3Instance, x: *mut f64, nx: usize) -> Fmi3Status;
            me GetNominalsOfContinuousStates => fmi3GetNominalsOfContinuousStates(c: Fmi3Instance, nominals: *mut f64, nx: usize) -> Fmi3Status;
            me GetNumberOfEventIndicators => fmi3GetNumberOfEventIndicators(c: Fmi3Instance, n: *mut usize) -> Fmi3Status;
            me GetNumberOfContinuousStates => fmi3GetNumberOfContinuousStates(c: Fmi3Instance, n: *mut usize) -> Fmi3Status;
        }
    };
}
