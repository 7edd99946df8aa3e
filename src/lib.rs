//! Parachute inflation and descent (Mohaghegh & Jahannama) as an FMI 2.0 FMU.
//! See ARCHITECTURE.md for the code map.
#![deny(unsafe_op_in_unsafe_fn)]
// Names follow the paper's nomenclature (V0, t_f, CD0, F_D, ...).
#![allow(non_snake_case)]

pub mod fmi2;
pub mod model;
pub mod model_description;
pub mod paper;
pub mod physics;
pub mod reference;
