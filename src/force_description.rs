//! Generated from modelDescription/ParachuteForce.xml by build.rs: ParachuteForce's GUID,
//! variable table, value references (`vr::v_x`, ...), start values, the parameters as one
//! record (`Params`), enumerations and the `DESCRIPTION` the FMI layer reads.
use crate::fmi::bytes::{ReadError, Reader, Writer};
use crate::fmi::vars::{ArrayView, Causality, Description, Initial, VarInfo, VarType, Variability};
use crate::fmi2::state::settable_in as fmi2_settable;
use crate::fmi3::state::settable_in as fmi3_settable;
include!(concat!(env!("OUT_DIR"), "/force_description.rs"));
