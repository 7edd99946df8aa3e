//! Generated from modelDescription/modelDescription.xml by build.rs: the GUID, the variable
//! table, value references (`vr::m`, ...), start values (`start::m`, ...) and enumerations.
use crate::fmi::vars::{Causality, Description, Initial, VarInfo, VarType, Variability};
include!(concat!(env!("OUT_DIR"), "/model_description.rs"));

/// What the generic FMI layer needs of modelDescription.xml.
pub const DESCRIPTION: Description = Description {
    model_identifier: MODEL_IDENTIFIER,
    guid: GUID,
    variables: &VARIABLES,
    log_categories: &LOG_CATEGORIES,
    lookup,
    co_simulation: true, // build.rs requires the CoSimulation element
    model_exchange: HAS_MODEL_EXCHANGE,
    n_states: STATES.len(),
    n_event_indicators: NUMBER_OF_EVENT_INDICATORS,
};
