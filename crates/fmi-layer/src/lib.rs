//! A generic FMI 2.0 and FMI 3.0 export layer. It names no model: a model implements
//! [`fmi::model::Model`] (and [`fmi::model::CoSimulation`], [`fmi::model::ModelExchange`]
//! for the interfaces it has), and an FMU's binary is one [`export_fmi2!`] and one
//! [`export_fmi3!`] line naming it.
//!
//! - [`fmi`]: what both versions share: the model traits, the variable table's types, the
//!   instance, the serialized-state frame, the unsafe helpers of the C ABI.
//! - [`fmi2`], [`fmi3`]: each version's state table and `extern "C"` functions.
//!
//! [`fmi::ffi`], [`fmi2::abi`] and [`fmi3::abi`] are the only modules with `unsafe`.
#![deny(unsafe_code)]
#![deny(unsafe_op_in_unsafe_fn)]
// The C functions keep the standard's names (fmi2DoStep, ...), and so do their arguments.
#![allow(non_snake_case)]

pub mod fmi;
pub mod fmi2;
pub mod fmi3;
#[cfg(feature = "generate")]
pub mod generate;
#[cfg(test)]
mod stub;
