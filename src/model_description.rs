//! Generated from modelDescription/modelDescription.xml by build.rs: the GUID, the variable
//! table, value references (`vr::m`, ...), start values (`start::m`, ...), the parameters as one
//! record (`Params`: fields, start values, get and set by value reference, their part of the
//! serialized state), enumerations and the `DESCRIPTION` the FMI layer reads.
use crate::fmi::bytes::{ReadError, Reader, Writer};
use crate::fmi::vars::{ArrayView, Causality, Description, Initial, VarInfo, VarType, Variability};
use crate::fmi2::state::settable_in as fmi2_settable;
use crate::fmi3::state::settable_in as fmi3_settable;
include!(concat!(env!("OUT_DIR"), "/model_description.rs"));
