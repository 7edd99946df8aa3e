//! Each of the 44 exported functions has the type of the standard's header
//! (fmi2FunctionTypes.h, as fmi-sys's bindgen translates it), checked by the compiler:
//! [`AbiEq`] holds for two function pointer types only if every parameter and the result
//! are the same C type. The structs passed by pointer are checked by their layout.
//!
//! One pair is allowed besides identical types: the header's enums (fmi2Status, fmi2Type,
//! fmi2StatusKind) are `unsigned int` for GCC (bindgen's `u32`) and `int` for MSVC; the FMU
//! declares them `int`. Both are 32-bit integers passed in the same registers, and every
//! value the standard defines is in 0..=5.

use fmi_sys::fmi2 as h;
use parachute::fmi2::abi::{CallbackFunctions, EventInfoC, LoggerFn};
use parachute::model::fmi2 as e;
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
    (A1 B1, A2 B2, A3 B3, A4 B4, A5 B5, A6 B6, A7 B7)
}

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
