//! The generic FMI 2.0 layer: thin, and it knows nothing about parachutes.
//!
//! - [`vars`]: the variable table's types (the table is generated from modelDescription.xml).
//! - [`state`]: the standard's state machine as one table of masks.
//! - [`model`]: the trait a model implements.
//! - [`instance`]: state checks, value references, logging, time, FMU states (safe Rust).
//! - [`bytes`]: the serialized FMU state format.
//! - `export`: the 44 `extern "C"` entry points, the only `unsafe` code.

pub mod bytes;
pub mod export;
pub mod instance;
pub mod model;
pub mod state;
pub mod vars;
