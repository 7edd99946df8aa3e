//! What the FMUs are measured against, in a crate no FMU links:
//!
//! - [`paper`]: the seed paper's Tables 2-6 and its known discrepancies, with typed verdicts.
//! - [`reference`](mod@reference): independent solutions of Eq. 6 (RK4 on a fine grid; the paper's Euler).
#![forbid(unsafe_code)]
// Names follow the paper's nomenclature (V0, t_f, CD0, F_D, ...).
#![allow(non_snake_case)]

pub mod paper;
pub mod reference;
