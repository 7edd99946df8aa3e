//! The Rust integration tests, as one test binary (one link of the crate): C-ABI hosts
//! in-process and over the packaged FMU, the `fmi` crate's importer, references, properties,
//! fuzzing, threads, allocation counts and the Windows DLL. Shared hosts are in [`common`].

// Names follow the paper (V0, t_f, F_max, ...).
#![allow(non_snake_case)]
// Under Miri the test loggers are real variadic functions (common::host::logger_fn!).
#![cfg_attr(miri, feature(c_variadic))]

mod c_abi;
mod common;
mod derivatives;
mod descent;
mod descent_fmu;
mod events3;
mod extremes;
mod fmi3_import;
mod fmu_import;
mod force;
mod fuzz_api;
mod independent;
mod layer;
mod me_no_reinit;
mod misuse;
mod misuse3;
mod model_exchange;
mod no_alloc;
mod paper_tables;
mod properties;
mod reefing;
mod reference;
mod signatures;
mod state_fuzz;
mod threads;
mod validity;
mod windows;
