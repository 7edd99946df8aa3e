//! Each of the 44 FMI 2.0 and 75 FMI 3.0 exported functions has the type of the standard's
//! header (fmi2FunctionTypes.h, fmi3FunctionTypes.h, as fmi-sys's bindgen translates them),
//! checked by the compiler:
//! [`AbiEq`] holds for two function pointer types only if every parameter and the result
//! are the same C type. The structs passed by pointer are checked by their layout.
//!
//! One pair is allowed besides identical types: the header's enums (fmi2Status, fmi2Type,
//! fmi2StatusKind) are `unsigned int` for GCC (bindgen's `u32`) and `int` for MSVC; the FMU
//! declares them `int`. Both are 32-bit integers passed in the same registers, and every
//! value the standard defines is in 0..=5.
//!
//! FMI 3.0 adds two such pairs. fmi3Boolean is C's `bool`; the FMU reads it as `u8` (one
//! byte, passed and returned like `bool`), so that a host's byte other than 0 or 1 is a
//! value, not undefined behaviour. The callbacks the FMU never calls (intermediate update,
//! clock update, preemption locks) are `*const c_void`: a nullable function pointer and a
//! data pointer have the same size and are passed alike on every platform FMI names.

use fmi_sys::fmi2 as h;
use fmi_sys::fmi3 as h3;
use parachute::fmi2::abi::{CallbackFunctions, EventInfoC, LoggerFn};
use parachute::fmi3::abi::LogMessageFn;
use parachute::parachute::fmi2 as e;
use parachute::parachute::fmi3 as e3;
use std::ffi::{c_char, c_int, c_uint, c_void};
use std::mem::{align_of, offset_of, size_of};

/// `Self` and `T` are the same C type.
trait AbiEq<T> {}

macro_rules! same {
    ($($a:ty => $b:ty),* $(,)?) => { $(impl AbiEq<$b> for $a {})* };
}
same! {
    f64 => f64, usize => usize, c_int => c_int, c_uint => c_uint, c_int => u32, () => (),
    *const c_char => *const c_char, *mut c_void => *mut c_void, *mut c_char => *mut c_char,
    *const c_uint => *const c_uint, *const f64 => *const f64, *mut f64 => *mut f64,
    *mut c_int => *mut c_int, *const c_int => *const c_int, *mut c_int => *mut u32,
    *mut usize => *mut usize, *mut *mut c_void => *mut *mut c_void,
    *const *const c_char => *const *const c_char, *mut *const c_char => *mut *const c_char,
    *const CallbackFunctions => *const h::fmi2CallbackFunctions,
    *mut EventInfoC => *mut h::fmi2EventInfo,
    // FMI 3.0
    // (u32 is c_uint and i8 is c_char, both above)
    u8 => bool, *mut u8 => *mut bool, *const u8 => *const bool,
    *mut u32 => *mut u32, *mut u8 => *mut u8, *const u8 => *const u8,
    *mut f32 => *mut f32, *const f32 => *const f32,
    *mut i16 => *mut i16, *const i16 => *const i16, *mut u16 => *mut u16, *const u16 => *const u16,
    *mut i64 => *mut i64, *const i64 => *const i64, *mut u64 => *mut u64, *const u64 => *const u64,
    *mut *const u8 => *mut *const u8, *const *const u8 => *const *const u8,
    *const usize => *const usize,
    *const c_void => h3::fmi3IntermediateUpdateCallback,
    *const c_void => h3::fmi3ClockUpdateCallback,
    // fmi3LockPreemptionCallback, which is also fmi3UnlockPreemptionCallback's type
    *const c_void => h3::fmi3LockPreemptionCallback,
}

macro_rules! fn_eq {
    ($(($($a:ident $b:ident),*)),*) => {$(
        impl<$($a: AbiEq<$b>, $b,)* R: AbiEq<S>, S> AbiEq<unsafe extern "C" fn($($b),*) -> S>
            for unsafe extern "C" fn($($a),*) -> R {}
    )*};
}
fn_eq! {
    (), (A1 B1), (A1 B1, A2 B2), (A1 B1, A2 B2, A3 B3), (A1 B1, A2 B2, A3 B3, A4 B4),
    (A1 B1, A2 B2, A3 B3, A4 B4, A5 B5), (A1 B1, A2 B2, A3 B3, A4 B4, A5 B5, A6 B6),
    (A1 B1, A2 B2, A3 B3, A4 B4, A5 B5, A6 B6, A7 B7),
    (A1 B1, A2 B2, A3 B3, A4 B4, A5 B5, A6 B6, A7 B7, A8 B8),
    (A1 B1, A2 B2, A3 B3, A4 B4, A5 B5, A6 B6, A7 B7, A8 B8, A9 B9),
    (A1 B1, A2 B2, A3 B3, A4 B4, A5 B5, A6 B6, A7 B7, A8 B8, A9 B9, A10 B10),
    (A1 B1, A2 B2, A3 B3, A4 B4, A5 B5, A6 B6, A7 B7, A8 B8, A9 B9, A10 B10, A11 B11, A12 B12)
}

// a nullable function pointer (fmi3LogMessageCallback) is its function type's
impl<A: AbiEq<B>, B> AbiEq<Option<B>> for Option<A> {}

impl AbiEq<unsafe extern "C" fn(*mut c_void, *const c_char, u32, *const c_char, *const c_char, ...)>
    for LoggerFn
{
}

fn abi_eq<A: AbiEq<B>, B>() {}

/// Compiles only if `ours` has the header's type.
fn same_type<A: AbiEq<B>, B>(_ours: A, _header: Option<B>) {}

#[test]
fn the_exports_have_the_header_types() {
    macro_rules! check {
        ($($f:ident($($p:tt),*): $t:ident),* $(,)?) => {$(
            let header: h::$t = None;
            same_type(e::$f as unsafe extern "C" fn($($p),*) -> _, header);
        )*};
    }
    check! {
        fmi2GetTypesPlatform(): fmi2GetTypesPlatformTYPE,
        fmi2GetVersion(): fmi2GetVersionTYPE,
        fmi2SetDebugLogging(_, _, _, _): fmi2SetDebugLoggingTYPE,
        fmi2Instantiate(_, _, _, _, _, _, _): fmi2InstantiateTYPE,
        fmi2FreeInstance(_): fmi2FreeInstanceTYPE,
        fmi2SetupExperiment(_, _, _, _, _, _): fmi2SetupExperimentTYPE,
        fmi2EnterInitializationMode(_): fmi2EnterInitializationModeTYPE,
        fmi2ExitInitializationMode(_): fmi2ExitInitializationModeTYPE,
        fmi2Terminate(_): fmi2TerminateTYPE,
        fmi2Reset(_): fmi2ResetTYPE,
        fmi2GetReal(_, _, _, _): fmi2GetRealTYPE,
        fmi2GetInteger(_, _, _, _): fmi2GetIntegerTYPE,
        fmi2GetBoolean(_, _, _, _): fmi2GetBooleanTYPE,
        fmi2GetString(_, _, _, _): fmi2GetStringTYPE,
        fmi2SetReal(_, _, _, _): fmi2SetRealTYPE,
        fmi2SetInteger(_, _, _, _): fmi2SetIntegerTYPE,
        fmi2SetBoolean(_, _, _, _): fmi2SetBooleanTYPE,
        fmi2SetString(_, _, _, _): fmi2SetStringTYPE,
        fmi2GetFMUstate(_, _): fmi2GetFMUstateTYPE,
        fmi2SetFMUstate(_, _): fmi2SetFMUstateTYPE,
        fmi2FreeFMUstate(_, _): fmi2FreeFMUstateTYPE,
        fmi2SerializedFMUstateSize(_, _, _): fmi2SerializedFMUstateSizeTYPE,
        fmi2SerializeFMUstate(_, _, _, _): fmi2SerializeFMUstateTYPE,
        fmi2DeSerializeFMUstate(_, _, _, _): fmi2DeSerializeFMUstateTYPE,
        fmi2GetDirectionalDerivative(_, _, _, _, _, _, _): fmi2GetDirectionalDerivativeTYPE,
        fmi2EnterEventMode(_): fmi2EnterEventModeTYPE,
        fmi2NewDiscreteStates(_, _): fmi2NewDiscreteStatesTYPE,
        fmi2EnterContinuousTimeMode(_): fmi2EnterContinuousTimeModeTYPE,
        fmi2CompletedIntegratorStep(_, _, _, _): fmi2CompletedIntegratorStepTYPE,
        fmi2SetTime(_, _): fmi2SetTimeTYPE,
        fmi2SetContinuousStates(_, _, _): fmi2SetContinuousStatesTYPE,
        fmi2GetDerivatives(_, _, _): fmi2GetDerivativesTYPE,
        fmi2GetEventIndicators(_, _, _): fmi2GetEventIndicatorsTYPE,
        fmi2GetContinuousStates(_, _, _): fmi2GetContinuousStatesTYPE,
        fmi2GetNominalsOfContinuousStates(_, _, _): fmi2GetNominalsOfContinuousStatesTYPE,
        fmi2SetRealInputDerivatives(_, _, _, _, _): fmi2SetRealInputDerivativesTYPE,
        fmi2GetRealOutputDerivatives(_, _, _, _, _): fmi2GetRealOutputDerivativesTYPE,
        fmi2DoStep(_, _, _, _): fmi2DoStepTYPE,
        fmi2CancelStep(_): fmi2CancelStepTYPE,
        fmi2GetStatus(_, _, _): fmi2GetStatusTYPE,
        fmi2GetRealStatus(_, _, _): fmi2GetRealStatusTYPE,
        fmi2GetIntegerStatus(_, _, _): fmi2GetIntegerStatusTYPE,
        fmi2GetBooleanStatus(_, _, _): fmi2GetBooleanStatusTYPE,
        fmi2GetStringStatus(_, _, _): fmi2GetStringStatusTYPE,
    }
}

#[test]
fn the_fmi3_exports_have_the_header_types() {
    abi_eq::<Option<LogMessageFn>, h3::fmi3LogMessageCallback>();
    macro_rules! check {
        ($($f:ident($($p:tt),*): $t:ident),* $(,)?) => {$(
            let header: h3::$t = None;
            same_type(e3::$f as unsafe extern "C" fn($($p),*) -> _, header);
        )*};
    }
    check! {
        fmi3GetVersion(): fmi3GetVersionTYPE,
        fmi3SetDebugLogging(_, _, _, _): fmi3SetDebugLoggingTYPE,
        fmi3InstantiateModelExchange(_, _, _, _, _, _, _): fmi3InstantiateModelExchangeTYPE,
        fmi3InstantiateCoSimulation(_, _, _, _, _, _, _, _, _, _, _, _): fmi3InstantiateCoSimulationTYPE,
        fmi3InstantiateScheduledExecution(_, _, _, _, _, _, _, _, _, _): fmi3InstantiateScheduledExecutionTYPE,
        fmi3FreeInstance(_): fmi3FreeInstanceTYPE,
        fmi3EnterInitializationMode(_, _, _, _, _, _): fmi3EnterInitializationModeTYPE,
        fmi3ExitInitializationMode(_): fmi3ExitInitializationModeTYPE,
        fmi3EnterEventMode(_): fmi3EnterEventModeTYPE,
        fmi3Terminate(_): fmi3TerminateTYPE,
        fmi3Reset(_): fmi3ResetTYPE,
        fmi3GetFloat32(_, _, _, _, _): fmi3GetFloat32TYPE,
        fmi3GetFloat64(_, _, _, _, _): fmi3GetFloat64TYPE,
        fmi3GetInt8(_, _, _, _, _): fmi3GetInt8TYPE,
        fmi3GetUInt8(_, _, _, _, _): fmi3GetUInt8TYPE,
        fmi3GetInt16(_, _, _, _, _): fmi3GetInt16TYPE,
        fmi3GetUInt16(_, _, _, _, _): fmi3GetUInt16TYPE,
        fmi3GetInt32(_, _, _, _, _): fmi3GetInt32TYPE,
        fmi3GetUInt32(_, _, _, _, _): fmi3GetUInt32TYPE,
        fmi3GetInt64(_, _, _, _, _): fmi3GetInt64TYPE,
        fmi3GetUInt64(_, _, _, _, _): fmi3GetUInt64TYPE,
        fmi3GetBoolean(_, _, _, _, _): fmi3GetBooleanTYPE,
        fmi3GetString(_, _, _, _, _): fmi3GetStringTYPE,
        fmi3GetBinary(_, _, _, _, _, _): fmi3GetBinaryTYPE,
        fmi3GetClock(_, _, _, _): fmi3GetClockTYPE,
        fmi3SetFloat32(_, _, _, _, _): fmi3SetFloat32TYPE,
        fmi3SetFloat64(_, _, _, _, _): fmi3SetFloat64TYPE,
        fmi3SetInt8(_, _, _, _, _): fmi3SetInt8TYPE,
        fmi3SetUInt8(_, _, _, _, _): fmi3SetUInt8TYPE,
        fmi3SetInt16(_, _, _, _, _): fmi3SetInt16TYPE,
        fmi3SetUInt16(_, _, _, _, _): fmi3SetUInt16TYPE,
        fmi3SetInt32(_, _, _, _, _): fmi3SetInt32TYPE,
        fmi3SetUInt32(_, _, _, _, _): fmi3SetUInt32TYPE,
        fmi3SetInt64(_, _, _, _, _): fmi3SetInt64TYPE,
        fmi3SetUInt64(_, _, _, _, _): fmi3SetUInt64TYPE,
        fmi3SetBoolean(_, _, _, _, _): fmi3SetBooleanTYPE,
        fmi3SetString(_, _, _, _, _): fmi3SetStringTYPE,
        fmi3SetBinary(_, _, _, _, _, _): fmi3SetBinaryTYPE,
        fmi3SetClock(_, _, _, _): fmi3SetClockTYPE,
        fmi3GetNumberOfVariableDependencies(_, _, _): fmi3GetNumberOfVariableDependenciesTYPE,
        fmi3GetVariableDependencies(_, _, _, _, _, _, _): fmi3GetVariableDependenciesTYPE,
        fmi3GetFMUState(_, _): fmi3GetFMUStateTYPE,
        fmi3SetFMUState(_, _): fmi3SetFMUStateTYPE,
        fmi3FreeFMUState(_, _): fmi3FreeFMUStateTYPE,
        fmi3SerializedFMUStateSize(_, _, _): fmi3SerializedFMUStateSizeTYPE,
        fmi3SerializeFMUState(_, _, _, _): fmi3SerializeFMUStateTYPE,
        fmi3DeserializeFMUState(_, _, _, _): fmi3DeserializeFMUStateTYPE,
        fmi3GetDirectionalDerivative(_, _, _, _, _, _, _, _, _): fmi3GetDirectionalDerivativeTYPE,
        fmi3GetAdjointDerivative(_, _, _, _, _, _, _, _, _): fmi3GetAdjointDerivativeTYPE,
        fmi3EnterConfigurationMode(_): fmi3EnterConfigurationModeTYPE,
        fmi3ExitConfigurationMode(_): fmi3ExitConfigurationModeTYPE,
        fmi3GetIntervalDecimal(_, _, _, _, _): fmi3GetIntervalDecimalTYPE,
        fmi3GetIntervalFraction(_, _, _, _, _, _): fmi3GetIntervalFractionTYPE,
        fmi3GetShiftDecimal(_, _, _, _): fmi3GetShiftDecimalTYPE,
        fmi3GetShiftFraction(_, _, _, _, _): fmi3GetShiftFractionTYPE,
        fmi3SetIntervalDecimal(_, _, _, _): fmi3SetIntervalDecimalTYPE,
        fmi3SetIntervalFraction(_, _, _, _, _): fmi3SetIntervalFractionTYPE,
        fmi3SetShiftDecimal(_, _, _, _): fmi3SetShiftDecimalTYPE,
        fmi3SetShiftFraction(_, _, _, _, _): fmi3SetShiftFractionTYPE,
        fmi3EvaluateDiscreteStates(_): fmi3EvaluateDiscreteStatesTYPE,
        fmi3UpdateDiscreteStates(_, _, _, _, _, _, _): fmi3UpdateDiscreteStatesTYPE,
        fmi3EnterContinuousTimeMode(_): fmi3EnterContinuousTimeModeTYPE,
        fmi3CompletedIntegratorStep(_, _, _, _): fmi3CompletedIntegratorStepTYPE,
        fmi3SetTime(_, _): fmi3SetTimeTYPE,
        fmi3SetContinuousStates(_, _, _): fmi3SetContinuousStatesTYPE,
        fmi3GetContinuousStateDerivatives(_, _, _): fmi3GetContinuousStateDerivativesTYPE,
        fmi3GetEventIndicators(_, _, _): fmi3GetEventIndicatorsTYPE,
        fmi3GetContinuousStates(_, _, _): fmi3GetContinuousStatesTYPE,
        fmi3GetNominalsOfContinuousStates(_, _, _): fmi3GetNominalsOfContinuousStatesTYPE,
        fmi3GetNumberOfEventIndicators(_, _): fmi3GetNumberOfEventIndicatorsTYPE,
        fmi3GetNumberOfContinuousStates(_, _): fmi3GetNumberOfContinuousStatesTYPE,
        fmi3EnterStepMode(_): fmi3EnterStepModeTYPE,
        fmi3GetOutputDerivatives(_, _, _, _, _, _): fmi3GetOutputDerivativesTYPE,
        fmi3DoStep(_, _, _, _, _, _, _, _): fmi3DoStepTYPE,
        fmi3ActivateModelPartition(_, _, _): fmi3ActivateModelPartitionTYPE,
    }
}

#[test]
fn the_structs_have_the_header_layout() {
    type C = CallbackFunctions;
    type Hc = h::fmi2CallbackFunctions;
    assert_eq!(
        (size_of::<C>(), align_of::<C>()),
        (size_of::<Hc>(), align_of::<Hc>())
    );
    assert_eq!(offset_of!(C, logger), offset_of!(Hc, logger));
    assert_eq!(
        offset_of!(C, allocate_memory),
        offset_of!(Hc, allocateMemory)
    );
    assert_eq!(offset_of!(C, free_memory), offset_of!(Hc, freeMemory));
    assert_eq!(offset_of!(C, step_finished), offset_of!(Hc, stepFinished));
    assert_eq!(
        offset_of!(C, component_environment),
        offset_of!(Hc, componentEnvironment)
    );
    // the logger is the header's variadic type (this compiles only if it is)
    type HeaderLogger = unsafe extern "C" fn(
        h::fmi2ComponentEnvironment,
        h::fmi2String,
        h::fmi2Status,
        h::fmi2String,
        h::fmi2String,
        ...
    );
    let _: h::fmi2CallbackLogger = None::<HeaderLogger>;
    abi_eq::<LoggerFn, HeaderLogger>();
    type E = EventInfoC;
    type He = h::fmi2EventInfo;
    assert_eq!(
        (size_of::<E>(), align_of::<E>()),
        (size_of::<He>(), align_of::<He>())
    );
    assert_eq!(
        offset_of!(E, new_discrete_states_needed),
        offset_of!(He, newDiscreteStatesNeeded)
    );
    assert_eq!(
        offset_of!(E, terminate_simulation),
        offset_of!(He, terminateSimulation)
    );
    assert_eq!(
        offset_of!(E, nominals_of_continuous_states_changed),
        offset_of!(He, nominalsOfContinuousStatesChanged)
    );
    assert_eq!(
        offset_of!(E, values_of_continuous_states_changed),
        offset_of!(He, valuesOfContinuousStatesChanged)
    );
    assert_eq!(
        offset_of!(E, next_event_time_defined),
        offset_of!(He, nextEventTimeDefined)
    );
    assert_eq!(
        offset_of!(E, next_event_time),
        offset_of!(He, nextEventTime)
    );
}
