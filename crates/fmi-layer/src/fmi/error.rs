//! Why a model refuses a call: the error every model function returns, below the traits
//! ([`super::model`]) and the serialized state ([`super::bytes`]) that both carry it.

use super::vars::VarType;
use std::fmt;

/// Why a model refuses a call. Its Display is the message the layer logs (with the
/// function's name before it) and returns fmi2Error or fmi3Error for.
#[derive(Clone, Debug, PartialEq)]
pub enum Error {
    /// No variable of this base type with this value reference has a value to give.
    NoValue(VarType, u32),
    /// This base type's variable with this value reference is not one the model sets.
    NotSettable(VarType, u32),
    /// The call needs another phase than the model's (what is wrong, in words: "not in
    /// Model Exchange", "initialization has ended").
    Phase(&'static str),
    /// A value or an argument the model's rules refuse (the rule, in words).
    Invalid(String),
    /// The physics could not compute what was asked (its message).
    Physics(String),
    /// The model does not provide what the call asks for (what, in words).
    Unsupported(&'static str),
}

impl Error {
    /// A failure of the physics, by its message.
    pub fn physics(e: impl fmt::Display) -> Error {
        Error::Physics(e.to_string())
    }
}

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Error::NoValue(ty, vr) => write!(f, "{ty:?} value reference {vr} has no value"),
            Error::NotSettable(ty, vr) => {
                write!(f, "{ty:?} value reference {vr} is not settable")
            }
            Error::Phase(what) | Error::Unsupported(what) => f.write_str(what),
            Error::Invalid(what) | Error::Physics(what) => f.write_str(what),
        }
    }
}

impl std::error::Error for Error {}

/// The layer's messages are text.
impl From<Error> for String {
    fn from(e: Error) -> String {
        e.to_string()
    }
}
