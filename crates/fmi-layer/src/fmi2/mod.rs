//! The generic FMI 2.0 layer: thin, and it names no model.
//!
//! - [`state`]: the standard's state machine as one table of masks.
//! - [`instance`]: the shared [`Instance`](crate::fmi::instance::Instance) (state checks,
//!   value references, logging, time, FMU states; safe Rust) with this state machine.
//! - [`abi`]: the 44 `extern "C"` functions, generic over the model, and the
//!   [`export_fmi2!`](crate::export_fmi2) macro that gives them their C names for one model;
//!   with `fmi::ffi` and `fmi3::abi` the only modules with `unsafe`.

#[allow(unsafe_code)]
pub mod abi;
mod export;
pub mod instance;
pub mod state;
