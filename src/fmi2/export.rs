//! [`export_fmi2!`](crate::export_fmi2): the 44 FMI 2.0 functions of one model under their
//! C names. Each wrapper only forwards its arguments to the generic function of the same
//! name in `abi.rs`, so a model's binary is one line:
//!
//! ```ignore
//! parachute::export_fmi2!(parachute::model::ParachuteModel: CoSimulation, ModelExchange);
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
macro_rules! __fmi2_flag {
    (cs) => {
        true
    };
    (me) => {
        true
    };
    (no_cs) => {
        false
    };
    (no_me) => {
        false
    };
}

#[doc(hidden)]
#[macro_export]
macro_rules! __fmi2 {
    ([$a:meta] $M:ty, $cs:ident, $me:ident) => {
        const _: () = $crate::fmi::vars::check(<$M as $crate::fmi::model::Model>::DESCRIPTION);
        const _: () = assert!(
            <$M as $crate::fmi::model::Model>::DESCRIPTION.co_simulation == $crate::__fmi2_flag!($cs)
                && <$M as $crate::fmi::model::Model>::DESCRIPTION.model_exchange == $crate::__fmi2_flag!($me),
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

        #[$a]
        #[allow(unsafe_code, non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi2FreeInstance(c: $crate::fmi2::abi::Component)  {
            // SAFETY: the host's arguments, passed on unchanged; the contract is the standard's.
            unsafe { $crate::fmi2::abi::fmi2FreeInstance::<$M>(c) }
        }
        #[$a]
        #[allow(unsafe_code, non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi2SetDebugLogging(c: $crate::fmi2::abi::Component, logging_on: $crate::fmi2::abi::Fmi2Boolean, n_categories: usize, categories: *const $crate::fmi2::abi::Fmi2String) -> $crate::fmi2::abi::Fmi2Status {
            // SAFETY: the host's arguments, passed on unchanged; the contract is the standard's.
            unsafe { $crate::fmi2::abi::fmi2SetDebugLogging::<$M>(c, logging_on, n_categories, categories) }
        }
        #[$a]
        #[allow(unsafe_code, non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi2SetupExperiment(c: $crate::fmi2::abi::Component, tolerance_defined: $crate::fmi2::abi::Fmi2Boolean, tolerance: f64, start_time: f64, stop_time_defined: $crate::fmi2::abi::Fmi2Boolean, stop_time: f64) -> $crate::fmi2::abi::Fmi2Status {
            // SAFETY: the host's arguments, passed on unchanged; the contract is the standard's.
            unsafe { $crate::fmi2::abi::fmi2SetupExperiment::<$M>(c, tolerance_defined, tolerance, start_time, stop_time_defined, stop_time) }
        }
        #[$a]
        #[allow(unsafe_code, non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi2EnterInitializationMode(c: $crate::fmi2::abi::Component) -> $crate::fmi2::abi::Fmi2Status {
            // SAFETY: the host's arguments, passed on unchanged; the contract is the standard's.
            unsafe { $crate::fmi2::abi::fmi2EnterInitializationMode::<$M>(c) }
        }
        #[$a]
        #[allow(unsafe_code, non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi2ExitInitializationMode(c: $crate::fmi2::abi::Component) -> $crate::fmi2::abi::Fmi2Status {
            // SAFETY: the host's arguments, passed on unchanged; the contract is the standard's.
            unsafe { $crate::fmi2::abi::fmi2ExitInitializationMode::<$M>(c) }
        }
        #[$a]
        #[allow(unsafe_code, non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi2Terminate(c: $crate::fmi2::abi::Component) -> $crate::fmi2::abi::Fmi2Status {
            // SAFETY: the host's arguments, passed on unchanged; the contract is the standard's.
            unsafe { $crate::fmi2::abi::fmi2Terminate::<$M>(c) }
        }
        #[$a]
        #[allow(unsafe_code, non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi2Reset(c: $crate::fmi2::abi::Component) -> $crate::fmi2::abi::Fmi2Status {
            // SAFETY: the host's arguments, passed on unchanged; the contract is the standard's.
            unsafe { $crate::fmi2::abi::fmi2Reset::<$M>(c) }
        }
        #[$a]
        #[allow(unsafe_code, non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi2GetReal(c: $crate::fmi2::abi::Component, vr: *const $crate::fmi2::abi::ValueReference, nvr: usize, value: *mut f64) -> $crate::fmi2::abi::Fmi2Status {
            // SAFETY: the host's arguments, passed on unchanged; the contract is the standard's.
            unsafe { $crate::fmi2::abi::fmi2GetReal::<$M>(c, vr, nvr, value) }
        }
        #[$a]
        #[allow(unsafe_code, non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi2GetInteger(c: $crate::fmi2::abi::Component, vr: *const $crate::fmi2::abi::ValueReference, nvr: usize, value: *mut ::std::ffi::c_int) -> $crate::fmi2::abi::Fmi2Status {
            // SAFETY: the host's arguments, passed on unchanged; the contract is the standard's.
            unsafe { $crate::fmi2::abi::fmi2GetInteger::<$M>(c, vr, nvr, value) }
        }
        #[$a]
        #[allow(unsafe_code, non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi2GetBoolean(c: $crate::fmi2::abi::Component, vr: *const $crate::fmi2::abi::ValueReference, nvr: usize, value: *mut $crate::fmi2::abi::Fmi2Boolean) -> $crate::fmi2::abi::Fmi2Status {
            // SAFETY: the host's arguments, passed on unchanged; the contract is the standard's.
            unsafe { $crate::fmi2::abi::fmi2GetBoolean::<$M>(c, vr, nvr, value) }
        }
        #[$a]
        #[allow(unsafe_code, non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi2GetString(c: $crate::fmi2::abi::Component, vr: *const $crate::fmi2::abi::ValueReference, nvr: usize, value: *mut $crate::fmi2::abi::Fmi2String) -> $crate::fmi2::abi::Fmi2Status {
            // SAFETY: the host's arguments, passed on unchanged; the contract is the standard's.
            unsafe { $crate::fmi2::abi::fmi2GetString::<$M>(c, vr, nvr, value) }
        }
        #[$a]
        #[allow(unsafe_code, non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi2SetReal(c: $crate::fmi2::abi::Component, vr: *const $crate::fmi2::abi::ValueReference, nvr: usize, value: *const f64) -> $crate::fmi2::abi::Fmi2Status {
            // SAFETY: the host's arguments, passed on unchanged; the contract is the standard's.
            unsafe { $crate::fmi2::abi::fmi2SetReal::<$M>(c, vr, nvr, value) }
        }
        #[$a]
        #[allow(unsafe_code, non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi2SetInteger(c: $crate::fmi2::abi::Component, vr: *const $crate::fmi2::abi::ValueReference, nvr: usize, value: *const ::std::ffi::c_int) -> $crate::fmi2::abi::Fmi2Status {
            // SAFETY: the host's arguments, passed on unchanged; the contract is the standard's.
            unsafe { $crate::fmi2::abi::fmi2SetInteger::<$M>(c, vr, nvr, value) }
        }
        #[$a]
        #[allow(unsafe_code, non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi2SetBoolean(c: $crate::fmi2::abi::Component, vr: *const $crate::fmi2::abi::ValueReference, nvr: usize, value: *const $crate::fmi2::abi::Fmi2Boolean) -> $crate::fmi2::abi::Fmi2Status {
            // SAFETY: the host's arguments, passed on unchanged; the contract is the standard's.
            unsafe { $crate::fmi2::abi::fmi2SetBoolean::<$M>(c, vr, nvr, value) }
        }
        #[$a]
        #[allow(unsafe_code, non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi2SetString(c: $crate::fmi2::abi::Component, vr: *const $crate::fmi2::abi::ValueReference, nvr: usize, value: *const $crate::fmi2::abi::Fmi2String) -> $crate::fmi2::abi::Fmi2Status {
            // SAFETY: the host's arguments, passed on unchanged; the contract is the standard's.
            unsafe { $crate::fmi2::abi::fmi2SetString::<$M>(c, vr, nvr, value) }
        }
        #[$a]
        #[allow(unsafe_code, non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi2GetFMUstate(c: $crate::fmi2::abi::Component, state: *mut $crate::fmi2::abi::FmuState) -> $crate::fmi2::abi::Fmi2Status {
            // SAFETY: the host's arguments, passed on unchanged; the contract is the standard's.
            unsafe { $crate::fmi2::abi::fmi2GetFMUstate::<$M>(c, state) }
        }
        #[$a]
        #[allow(unsafe_code, non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi2SetFMUstate(c: $crate::fmi2::abi::Component, state: $crate::fmi2::abi::FmuState) -> $crate::fmi2::abi::Fmi2Status {
            // SAFETY: the host's arguments, passed on unchanged; the contract is the standard's.
            unsafe { $crate::fmi2::abi::fmi2SetFMUstate::<$M>(c, state) }
        }
        #[$a]
        #[allow(unsafe_code, non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi2FreeFMUstate(c: $crate::fmi2::abi::Component, state: *mut $crate::fmi2::abi::FmuState) -> $crate::fmi2::abi::Fmi2Status {
            // SAFETY: the host's arguments, passed on unchanged; the contract is the standard's.
            unsafe { $crate::fmi2::abi::fmi2FreeFMUstate::<$M>(c, state) }
        }
        #[$a]
        #[allow(unsafe_code, non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi2SerializedFMUstateSize(c: $crate::fmi2::abi::Component, state: $crate::fmi2::abi::FmuState, size: *mut usize) -> $crate::fmi2::abi::Fmi2Status {
            // SAFETY: the host's arguments, passed on unchanged; the contract is the standard's.
            unsafe { $crate::fmi2::abi::fmi2SerializedFMUstateSize::<$M>(c, state, size) }
        }
        #[$a]
        #[allow(unsafe_code, non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi2SerializeFMUstate(c: $crate::fmi2::abi::Component, state: $crate::fmi2::abi::FmuState, serialized: *mut ::std::ffi::c_char, size: usize) -> $crate::fmi2::abi::Fmi2Status {
            // SAFETY: the host's arguments, passed on unchanged; the contract is the standard's.
            unsafe { $crate::fmi2::abi::fmi2SerializeFMUstate::<$M>(c, state, serialized, size) }
        }
        #[$a]
        #[allow(unsafe_code, non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi2DeSerializeFMUstate(c: $crate::fmi2::abi::Component, serialized: *const ::std::ffi::c_char, size: usize, state: *mut $crate::fmi2::abi::FmuState) -> $crate::fmi2::abi::Fmi2Status {
            // SAFETY: the host's arguments, passed on unchanged; the contract is the standard's.
            unsafe { $crate::fmi2::abi::fmi2DeSerializeFMUstate::<$M>(c, serialized, size, state) }
        }
        #[$a]
        #[allow(unsafe_code, non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi2GetDirectionalDerivative(c: $crate::fmi2::abi::Component, v_unknown_ref: *const $crate::fmi2::abi::ValueReference, n_unknown: usize, v_known_ref: *const $crate::fmi2::abi::ValueReference, n_known: usize, dv_known: *const f64, dv_unknown: *mut f64) -> $crate::fmi2::abi::Fmi2Status {
            // SAFETY: the host's arguments, passed on unchanged; the contract is the standard's.
            unsafe { $crate::fmi2::abi::fmi2GetDirectionalDerivative::<$M>(c, v_unknown_ref, n_unknown, v_known_ref, n_known, dv_known, dv_unknown) }
        }

        $crate::__fmi2_cs!($cs [$a] $M);
        $crate::__fmi2_me!($me [$a] $M);
    };
}

#[doc(hidden)]
#[macro_export]
macro_rules! __fmi2_cs {
    (cs [$a:meta] $M:ty) => {
        #[$a]
        #[allow(unsafe_code, non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi2SetRealInputDerivatives(
            c: $crate::fmi2::abi::Component,
            vr: *const $crate::fmi2::abi::ValueReference,
            nvr: usize,
            order: *const ::std::ffi::c_int,
            value: *const f64,
        ) -> $crate::fmi2::abi::Fmi2Status {
            // SAFETY: the host's arguments, passed on unchanged; the contract is the standard's.
            unsafe {
                $crate::fmi2::abi::fmi2SetRealInputDerivatives::<$M>(c, vr, nvr, order, value)
            }
        }
        #[$a]
        #[allow(unsafe_code, non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi2GetRealOutputDerivatives(
            c: $crate::fmi2::abi::Component,
            vr: *const $crate::fmi2::abi::ValueReference,
            nvr: usize,
            order: *const ::std::ffi::c_int,
            value: *mut f64,
        ) -> $crate::fmi2::abi::Fmi2Status {
            // SAFETY: the host's arguments, passed on unchanged; the contract is the standard's.
            unsafe {
                $crate::fmi2::abi::fmi2GetRealOutputDerivatives::<$M>(c, vr, nvr, order, value)
            }
        }
        #[$a]
        #[allow(unsafe_code, non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi2DoStep(
            c: $crate::fmi2::abi::Component,
            current_communication_point: f64,
            communication_step_size: f64,
            no_set_fmu_state_prior_to_current_point: $crate::fmi2::abi::Fmi2Boolean,
        ) -> $crate::fmi2::abi::Fmi2Status {
            // SAFETY: the host's arguments, passed on unchanged; the contract is the standard's.
            unsafe {
                $crate::fmi2::abi::fmi2DoStep::<$M>(
                    c,
                    current_communication_point,
                    communication_step_size,
                    no_set_fmu_state_prior_to_current_point,
                )
            }
        }
        #[$a]
        #[allow(unsafe_code, non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi2CancelStep(
            c: $crate::fmi2::abi::Component,
        ) -> $crate::fmi2::abi::Fmi2Status {
            // SAFETY: the host's arguments, passed on unchanged; the contract is the standard's.
            unsafe { $crate::fmi2::abi::fmi2CancelStep::<$M>(c) }
        }
        #[$a]
        #[allow(unsafe_code, non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi2GetStatus(
            c: $crate::fmi2::abi::Component,
            kind: ::std::ffi::c_int,
            value: *mut $crate::fmi2::abi::Fmi2Status,
        ) -> $crate::fmi2::abi::Fmi2Status {
            // SAFETY: the host's arguments, passed on unchanged; the contract is the standard's.
            unsafe { $crate::fmi2::abi::fmi2GetStatus::<$M>(c, kind, value) }
        }
        #[$a]
        #[allow(unsafe_code, non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi2GetRealStatus(
            c: $crate::fmi2::abi::Component,
            kind: ::std::ffi::c_int,
            value: *mut f64,
        ) -> $crate::fmi2::abi::Fmi2Status {
            // SAFETY: the host's arguments, passed on unchanged; the contract is the standard's.
            unsafe { $crate::fmi2::abi::fmi2GetRealStatus::<$M>(c, kind, value) }
        }
        #[$a]
        #[allow(unsafe_code, non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi2GetIntegerStatus(
            c: $crate::fmi2::abi::Component,
            kind: ::std::ffi::c_int,
            value: *mut ::std::ffi::c_int,
        ) -> $crate::fmi2::abi::Fmi2Status {
            // SAFETY: the host's arguments, passed on unchanged; the contract is the standard's.
            unsafe { $crate::fmi2::abi::fmi2GetIntegerStatus::<$M>(c, kind, value) }
        }
        #[$a]
        #[allow(unsafe_code, non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi2GetBooleanStatus(
            c: $crate::fmi2::abi::Component,
            kind: ::std::ffi::c_int,
            value: *mut $crate::fmi2::abi::Fmi2Boolean,
        ) -> $crate::fmi2::abi::Fmi2Status {
            // SAFETY: the host's arguments, passed on unchanged; the contract is the standard's.
            unsafe { $crate::fmi2::abi::fmi2GetBooleanStatus::<$M>(c, kind, value) }
        }
        #[$a]
        #[allow(unsafe_code, non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi2GetStringStatus(
            c: $crate::fmi2::abi::Component,
            kind: ::std::ffi::c_int,
            value: *mut $crate::fmi2::abi::Fmi2String,
        ) -> $crate::fmi2::abi::Fmi2Status {
            // SAFETY: the host's arguments, passed on unchanged; the contract is the standard's.
            unsafe { $crate::fmi2::abi::fmi2GetStringStatus::<$M>(c, kind, value) }
        }
    };
    (no_cs [$a:meta] $M:ty) => {
        #[$a]
        #[allow(unsafe_code, non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi2SetRealInputDerivatives(
            c: $crate::fmi2::abi::Component,
            vr: *const $crate::fmi2::abi::ValueReference,
            nvr: usize,
            order: *const ::std::ffi::c_int,
            value: *const f64,
        ) -> $crate::fmi2::abi::Fmi2Status {
            // SAFETY: the host's arguments, passed on unchanged; the contract is the standard's.
            unsafe {
                let _ = vr;
                let _ = nvr;
                let _ = order;
                let _ = value;
                $crate::fmi2::abi::refused::<$M>(
                    c,
                    $crate::fmi2::state::Func::SetRealInputDerivatives,
                )
            }
        }
        #[$a]
        #[allow(unsafe_code, non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi2GetRealOutputDerivatives(
            c: $crate::fmi2::abi::Component,
            vr: *const $crate::fmi2::abi::ValueReference,
            nvr: usize,
            order: *const ::std::ffi::c_int,
            value: *mut f64,
        ) -> $crate::fmi2::abi::Fmi2Status {
            // SAFETY: the host's arguments, passed on unchanged; the contract is the standard's.
            unsafe {
                let _ = vr;
                let _ = nvr;
                let _ = order;
                let _ = value;
                $crate::fmi2::abi::refused::<$M>(
                    c,
                    $crate::fmi2::state::Func::GetRealOutputDerivatives,
                )
            }
        }
        #[$a]
        #[allow(unsafe_code, non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi2DoStep(
            c: $crate::fmi2::abi::Component,
            current_communication_point: f64,
            communication_step_size: f64,
            no_set_fmu_state_prior_to_current_point: $crate::fmi2::abi::Fmi2Boolean,
        ) -> $crate::fmi2::abi::Fmi2Status {
            // SAFETY: the host's arguments, passed on unchanged; the contract is the standard's.
            unsafe {
                let _ = current_communication_point;
                let _ = communication_step_size;
                let _ = no_set_fmu_state_prior_to_current_point;
                $crate::fmi2::abi::refused::<$M>(c, $crate::fmi2::state::Func::DoStep)
            }
        }
        #[$a]
        #[allow(unsafe_code, non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi2CancelStep(
            c: $crate::fmi2::abi::Component,
        ) -> $crate::fmi2::abi::Fmi2Status {
            // SAFETY: the host's arguments, passed on unchanged; the contract is the standard's.
            unsafe { $crate::fmi2::abi::refused::<$M>(c, $crate::fmi2::state::Func::CancelStep) }
        }
        #[$a]
        #[allow(unsafe_code, non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi2GetStatus(
            c: $crate::fmi2::abi::Component,
            kind: ::std::ffi::c_int,
            value: *mut $crate::fmi2::abi::Fmi2Status,
        ) -> $crate::fmi2::abi::Fmi2Status {
            // SAFETY: the host's arguments, passed on unchanged; the contract is the standard's.
            unsafe {
                let _ = kind;
                let _ = value;
                $crate::fmi2::abi::refused::<$M>(c, $crate::fmi2::state::Func::GetStatus)
            }
        }
        #[$a]
        #[allow(unsafe_code, non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi2GetRealStatus(
            c: $crate::fmi2::abi::Component,
            kind: ::std::ffi::c_int,
            value: *mut f64,
        ) -> $crate::fmi2::abi::Fmi2Status {
            // SAFETY: the host's arguments, passed on unchanged; the contract is the standard's.
            unsafe {
                let _ = kind;
                let _ = value;
                $crate::fmi2::abi::refused::<$M>(c, $crate::fmi2::state::Func::GetRealStatus)
            }
        }
        #[$a]
        #[allow(unsafe_code, non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi2GetIntegerStatus(
            c: $crate::fmi2::abi::Component,
            kind: ::std::ffi::c_int,
            value: *mut ::std::ffi::c_int,
        ) -> $crate::fmi2::abi::Fmi2Status {
            // SAFETY: the host's arguments, passed on unchanged; the contract is the standard's.
            unsafe {
                let _ = kind;
                let _ = value;
                $crate::fmi2::abi::refused::<$M>(c, $crate::fmi2::state::Func::GetIntegerStatus)
            }
        }
        #[$a]
        #[allow(unsafe_code, non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi2GetBooleanStatus(
            c: $crate::fmi2::abi::Component,
            kind: ::std::ffi::c_int,
            value: *mut $crate::fmi2::abi::Fmi2Boolean,
        ) -> $crate::fmi2::abi::Fmi2Status {
            // SAFETY: the host's arguments, passed on unchanged; the contract is the standard's.
            unsafe {
                let _ = kind;
                let _ = value;
                $crate::fmi2::abi::refused::<$M>(c, $crate::fmi2::state::Func::GetBooleanStatus)
            }
        }
        #[$a]
        #[allow(unsafe_code, non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi2GetStringStatus(
            c: $crate::fmi2::abi::Component,
            kind: ::std::ffi::c_int,
            value: *mut $crate::fmi2::abi::Fmi2String,
        ) -> $crate::fmi2::abi::Fmi2Status {
            // SAFETY: the host's arguments, passed on unchanged; the contract is the standard's.
            unsafe {
                let _ = kind;
                let _ = value;
                $crate::fmi2::abi::refused::<$M>(c, $crate::fmi2::state::Func::GetStringStatus)
            }
        }
    };
}

#[doc(hidden)]
#[macro_export]
macro_rules! __fmi2_me {
    (me [$a:meta] $M:ty) => {
        #[$a]
        #[allow(unsafe_code, non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi2EnterEventMode(
            c: $crate::fmi2::abi::Component,
        ) -> $crate::fmi2::abi::Fmi2Status {
            // SAFETY: the host's arguments, passed on unchanged; the contract is the standard's.
            unsafe { $crate::fmi2::abi::fmi2EnterEventMode::<$M>(c) }
        }
        #[$a]
        #[allow(unsafe_code, non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi2NewDiscreteStates(
            c: $crate::fmi2::abi::Component,
            event_info: *mut $crate::fmi2::abi::EventInfoC,
        ) -> $crate::fmi2::abi::Fmi2Status {
            // SAFETY: the host's arguments, passed on unchanged; the contract is the standard's.
            unsafe { $crate::fmi2::abi::fmi2NewDiscreteStates::<$M>(c, event_info) }
        }
        #[$a]
        #[allow(unsafe_code, non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi2EnterContinuousTimeMode(
            c: $crate::fmi2::abi::Component,
        ) -> $crate::fmi2::abi::Fmi2Status {
            // SAFETY: the host's arguments, passed on unchanged; the contract is the standard's.
            unsafe { $crate::fmi2::abi::fmi2EnterContinuousTimeMode::<$M>(c) }
        }
        #[$a]
        #[allow(unsafe_code, non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi2CompletedIntegratorStep(
            c: $crate::fmi2::abi::Component,
            no_set_fmu_state_prior_to_current_point: $crate::fmi2::abi::Fmi2Boolean,
            enter_event_mode: *mut $crate::fmi2::abi::Fmi2Boolean,
            terminate_simulation: *mut $crate::fmi2::abi::Fmi2Boolean,
        ) -> $crate::fmi2::abi::Fmi2Status {
            // SAFETY: the host's arguments, passed on unchanged; the contract is the standard's.
            unsafe {
                $crate::fmi2::abi::fmi2CompletedIntegratorStep::<$M>(
                    c,
                    no_set_fmu_state_prior_to_current_point,
                    enter_event_mode,
                    terminate_simulation,
                )
            }
        }
        #[$a]
        #[allow(unsafe_code, non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi2SetTime(
            c: $crate::fmi2::abi::Component,
            time: f64,
        ) -> $crate::fmi2::abi::Fmi2Status {
            // SAFETY: the host's arguments, passed on unchanged; the contract is the standard's.
            unsafe { $crate::fmi2::abi::fmi2SetTime::<$M>(c, time) }
        }
        #[$a]
        #[allow(unsafe_code, non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi2SetContinuousStates(
            c: $crate::fmi2::abi::Component,
            x: *const f64,
            nx: usize,
        ) -> $crate::fmi2::abi::Fmi2Status {
            // SAFETY: the host's arguments, passed on unchanged; the contract is the standard's.
            unsafe { $crate::fmi2::abi::fmi2SetContinuousStates::<$M>(c, x, nx) }
        }
        #[$a]
        #[allow(unsafe_code, non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi2GetDerivatives(
            c: $crate::fmi2::abi::Component,
            derivatives: *mut f64,
            nx: usize,
        ) -> $crate::fmi2::abi::Fmi2Status {
            // SAFETY: the host's arguments, passed on unchanged; the contract is the standard's.
            unsafe { $crate::fmi2::abi::fmi2GetDerivatives::<$M>(c, derivatives, nx) }
        }
        #[$a]
        #[allow(unsafe_code, non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi2GetEventIndicators(
            c: $crate::fmi2::abi::Component,
            event_indicators: *mut f64,
            ni: usize,
        ) -> $crate::fmi2::abi::Fmi2Status {
            // SAFETY: the host's arguments, passed on unchanged; the contract is the standard's.
            unsafe { $crate::fmi2::abi::fmi2GetEventIndicators::<$M>(c, event_indicators, ni) }
        }
        #[$a]
        #[allow(unsafe_code, non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi2GetContinuousStates(
            c: $crate::fmi2::abi::Component,
            x: *mut f64,
            nx: usize,
        ) -> $crate::fmi2::abi::Fmi2Status {
            // SAFETY: the host's arguments, passed on unchanged; the contract is the standard's.
            unsafe { $crate::fmi2::abi::fmi2GetContinuousStates::<$M>(c, x, nx) }
        }
        #[$a]
        #[allow(unsafe_code, non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi2GetNominalsOfContinuousStates(
            c: $crate::fmi2::abi::Component,
            x_nominal: *mut f64,
            nx: usize,
        ) -> $crate::fmi2::abi::Fmi2Status {
            // SAFETY: the host's arguments, passed on unchanged; the contract is the standard's.
            unsafe { $crate::fmi2::abi::fmi2GetNominalsOfContinuousStates::<$M>(c, x_nominal, nx) }
        }
    };
    (no_me [$a:meta] $M:ty) => {
        #[$a]
        #[allow(unsafe_code, non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi2EnterEventMode(
            c: $crate::fmi2::abi::Component,
        ) -> $crate::fmi2::abi::Fmi2Status {
            // SAFETY: the host's arguments, passed on unchanged; the contract is the standard's.
            unsafe {
                $crate::fmi2::abi::refused::<$M>(c, $crate::fmi2::state::Func::EnterEventMode)
            }
        }
        #[$a]
        #[allow(unsafe_code, non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi2NewDiscreteStates(
            c: $crate::fmi2::abi::Component,
            event_info: *mut $crate::fmi2::abi::EventInfoC,
        ) -> $crate::fmi2::abi::Fmi2Status {
            // SAFETY: the host's arguments, passed on unchanged; the contract is the standard's.
            unsafe {
                let _ = event_info;
                $crate::fmi2::abi::refused::<$M>(c, $crate::fmi2::state::Func::NewDiscreteStates)
            }
        }
        #[$a]
        #[allow(unsafe_code, non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi2EnterContinuousTimeMode(
            c: $crate::fmi2::abi::Component,
        ) -> $crate::fmi2::abi::Fmi2Status {
            // SAFETY: the host's arguments, passed on unchanged; the contract is the standard's.
            unsafe {
                $crate::fmi2::abi::refused::<$M>(
                    c,
                    $crate::fmi2::state::Func::EnterContinuousTimeMode,
                )
            }
        }
        #[$a]
        #[allow(unsafe_code, non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi2CompletedIntegratorStep(
            c: $crate::fmi2::abi::Component,
            no_set_fmu_state_prior_to_current_point: $crate::fmi2::abi::Fmi2Boolean,
            enter_event_mode: *mut $crate::fmi2::abi::Fmi2Boolean,
            terminate_simulation: *mut $crate::fmi2::abi::Fmi2Boolean,
        ) -> $crate::fmi2::abi::Fmi2Status {
            // SAFETY: the host's arguments, passed on unchanged; the contract is the standard's.
            unsafe {
                let _ = no_set_fmu_state_prior_to_current_point;
                let _ = enter_event_mode;
                let _ = terminate_simulation;
                $crate::fmi2::abi::refused::<$M>(
                    c,
                    $crate::fmi2::state::Func::CompletedIntegratorStep,
                )
            }
        }
        #[$a]
        #[allow(unsafe_code, non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi2SetTime(
            c: $crate::fmi2::abi::Component,
            time: f64,
        ) -> $crate::fmi2::abi::Fmi2Status {
            // SAFETY: the host's arguments, passed on unchanged; the contract is the standard's.
            unsafe {
                let _ = time;
                $crate::fmi2::abi::refused::<$M>(c, $crate::fmi2::state::Func::SetTime)
            }
        }
        #[$a]
        #[allow(unsafe_code, non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi2SetContinuousStates(
            c: $crate::fmi2::abi::Component,
            x: *const f64,
            nx: usize,
        ) -> $crate::fmi2::abi::Fmi2Status {
            // SAFETY: the host's arguments, passed on unchanged; the contract is the standard's.
            unsafe {
                let _ = x;
                let _ = nx;
                $crate::fmi2::abi::refused::<$M>(c, $crate::fmi2::state::Func::SetContinuousStates)
            }
        }
        #[$a]
        #[allow(unsafe_code, non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi2GetDerivatives(
            c: $crate::fmi2::abi::Component,
            derivatives: *mut f64,
            nx: usize,
        ) -> $crate::fmi2::abi::Fmi2Status {
            // SAFETY: the host's arguments, passed on unchanged; the contract is the standard's.
            unsafe {
                let _ = derivatives;
                let _ = nx;
                $crate::fmi2::abi::refused::<$M>(c, $crate::fmi2::state::Func::GetDerivatives)
            }
        }
        #[$a]
        #[allow(unsafe_code, non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi2GetEventIndicators(
            c: $crate::fmi2::abi::Component,
            event_indicators: *mut f64,
            ni: usize,
        ) -> $crate::fmi2::abi::Fmi2Status {
            // SAFETY: the host's arguments, passed on unchanged; the contract is the standard's.
            unsafe {
                let _ = event_indicators;
                let _ = ni;
                $crate::fmi2::abi::refused::<$M>(c, $crate::fmi2::state::Func::GetEventIndicators)
            }
        }
        #[$a]
        #[allow(unsafe_code, non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi2GetContinuousStates(
            c: $crate::fmi2::abi::Component,
            x: *mut f64,
            nx: usize,
        ) -> $crate::fmi2::abi::Fmi2Status {
            // SAFETY: the host's arguments, passed on unchanged; the contract is the standard's.
            unsafe {
                let _ = x;
                let _ = nx;
                $crate::fmi2::abi::refused::<$M>(c, $crate::fmi2::state::Func::GetContinuousStates)
            }
        }
        #[$a]
        #[allow(unsafe_code, non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi2GetNominalsOfContinuousStates(
            c: $crate::fmi2::abi::Component,
            x_nominal: *mut f64,
            nx: usize,
        ) -> $crate::fmi2::abi::Fmi2Status {
            // SAFETY: the host's arguments, passed on unchanged; the contract is the standard's.
            unsafe {
                let _ = x_nominal;
                let _ = nx;
                $crate::fmi2::abi::refused::<$M>(
                    c,
                    $crate::fmi2::state::Func::GetNominalsOfContinuousStates,
                )
            }
        }
    };
}
