//! What the generic FMI layers share, whatever the FMI version: the traits a model
//! implements ([`model`]), its variable table's types ([`vars`]), the instance each
//! version's C functions drive ([`instance`], generic over the version's state machine) and
//! the serialized FMU-state format ([`bytes`]). Nothing here names a model or a C type.

pub mod bytes;
pub mod call;
pub mod error;
mod export;
#[allow(unsafe_code)]
pub mod ffi;
pub mod instance;
pub mod model;
pub(crate) mod table;
pub mod vars;
