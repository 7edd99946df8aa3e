//! The FMI 3.0 test host (the crate fmu-test-host), and [`api3`]: this crate's models'
//! in-process exports as an [`Api3`].

pub use fmu_test_host::host3::*;
use std::ffi::{c_int, c_void};

/// The [`Api3`] of one model's in-process exports (its binding and description modules),
/// from `fmu_test_host::fmi3_functions!`'s list.
macro_rules! api3_of {
    ([$binding:ident $description:ident] $($field:ident: $name:ident: $ty:ty;)*) => {
        Api3 {
            token: parachute::$description::GUID,
            $($field: parachute::$binding::fmi3::$name as $ty,)*
        }
    };
}

/// [`api3`], over every model of modelDescription/ (`parachute::with_models!`).
macro_rules! in_process3 {
    ($(($id:ident, $binding:ident, $description:ident)),* $(,)?) => {
        /// The in-process FMI 3.0 exports of the model with modelIdentifier `id`, linked
        /// into the test binary.
        pub fn api3(id: &str) -> Api3 {
            $(if id == stringify!($id) {
                return fmu_test_host::fmi3_functions!(api3_of, $binding, $description);
            })*
            panic!("no model {id} in modelDescription/")
        }
    };
}
parachute::with_models!(in_process3);
