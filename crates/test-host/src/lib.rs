//! A minimal FMI 2.0 and FMI 3.0 host for the tests, the benchmarks and the examples: every
//! function as a pointer, and instance types that free themselves. It names no model: an
//! [`host::Api`] comes from a shared library ([`host::Api::load_model`]) or, in-process,
//! from a model's exports module through [`api_from!`]; an [`host3::Api3`] from a library
//! ([`host3::Api3::load`]) or from [`fmi3_functions!`]'s list, which the crate that links
//! the models turns into a struct of its exports.
#![allow(non_snake_case)]
// Under Miri the loggers are real variadic functions (see `logger_fn!`).
#![cfg_attr(miri, feature(c_variadic))]

pub mod host;
pub mod host3;

/// The layer whose C types the hosts use (for the exported macros' paths).
pub use fmi_layer;
