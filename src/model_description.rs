//! Generated from modelDescription/modelDescription.xml by build.rs: the GUID, the variable
//! table, value references (`vr::m`, ...), start values (`start::m`, ...) and enumerations.
use crate::fmi2::vars::{Causality, Initial, VarInfo, VarType, Variability};
include!(concat!(env!("OUT_DIR"), "/model_description.rs"));
