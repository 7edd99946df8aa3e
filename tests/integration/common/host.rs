//! The FMI 2.0 test host (the crate fmu-test-host), and [`api`]: this crate's models'
//! in-process exports as an [`Api`].

pub use fmu_test_host::host::*;
pub use fmu_test_host::logger_fn;

/// `e::$f`: the function `$f` of the exports module that the caller names `e`.
macro_rules! direct {
    ($f:ident) => {
        e::$f as _
    };
}

/// [`api`], over every model of modelDescription/ (`parachute::with_models!`).
macro_rules! in_process {
    ($(($id:ident, $binding:ident, $description:ident)),* $(,)?) => {
        /// The in-process FMI 2.0 exports of the model with modelIdentifier `id`, linked
        /// into the test binary (so a test's global allocator sees every allocation).
        pub fn api(id: &str) -> Api {
            $(if id == stringify!($id) {
                use parachute::$binding::fmi2 as e;
                let guid = parachute::$description::GUID;
                return fmu_test_host::api_from!(guid, direct, e::fmi2Instantiate);
            })*
            panic!("no model {id} in modelDescription/")
        }
    };
}
parachute::with_models!(in_process);
