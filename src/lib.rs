//! Parachute inflation and descent (Mohaghegh & Jahannama) as FMI 2.0 and FMI 3.0 FMUs.
//! See ARCHITECTURE.md for the code map.
//!
//! - [`physics`]: the paper's model, pure Rust (the crate parachute-physics).
//! - [`fmi`], [`fmi2`], [`fmi3`]: the generic FMI layers (the crate fmi-layer, which names
//!   no model).
//! - [`parachute`], [`parachute_force`]: the models behind those layers; each FMU binary
//!   (fmus/) is one [`export_fmi2!`] and one [`export_fmi3!`] line.
//! - [`parachute_description`], [`parachute_force_description`]: what fmi-layer's generator
//!   writes from each `modelDescription/<id>.xml` (one `<snake id>_description` module per
//!   XML, found by file name), and [`with_models!`], the one list of the models.
#![deny(unsafe_code)]
#![deny(unsafe_op_in_unsafe_fn)]
// Names follow the paper's nomenclature (V0, t_f, CD0, F_D, ...).
#![allow(non_snake_case)]

pub mod canopy;
pub mod experiment;
pub mod parachute;
pub mod parachute_descent;
pub mod parachute_force;

include!(concat!(env!("OUT_DIR"), "/models.rs"));

/// The paper's model, pure Rust: a crate of its own (crates/physics), which knows no FMI.
pub use parachute_physics as physics;

/// The generic FMI layers: a crate of their own (crates/fmi-layer), which names no model.
pub use fmi_layer::{export_fmi2, export_fmi3, fmi, fmi2, fmi3};

/// A hash of the sources the FMU binary is built from (src/, modelDescription/, build.rs,
/// Cargo.toml), computed by build.rs. The binary carries it (see [`export_fmi2!`]) so that
/// tests can refuse a packaged FMU that was built from other sources.
pub const SOURCE_HASH: &str = env!("PARACHUTE_SOURCE_HASH");
