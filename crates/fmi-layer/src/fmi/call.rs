//! Why the layer refuses a call: [`CallError`], its own reasons by kind, which carry the
//! model's ([`Error`]) and the state reader's ([`ReadError`]); and [`CallResult`].

use super::bytes::ReadError;
use super::error::Error;
use std::fmt;

/// What a call that did not fail answers (an error is the `Err` of [`CallResult`], so that
/// no successful path can report fmi2Error without moving to the Error state).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Done {
    Ok,
    /// fmi2Discard: the information asked for is not available (status functions).
    Discard,
}

/// What a call returns: done, or refused and why.
pub type CallResult = Result<Done, CallError>;

/// Why the layer refuses a call, by what is wrong. Its Display is the message the layer logs
/// after the function's name; the call returns fmi2Error or fmi3Error.
#[derive(Clone, Debug, PartialEq)]
pub enum CallError {
    /// An argument the standard's rules refuse: a NULL pointer, an impossible length, a time
    /// or tolerance out of range, an unknown status kind (the rule, in words).
    Argument(String),
    /// A variable the call cannot use as asked: unknown, of another type, not settable in
    /// the instance's state, a value outside its range (in words).
    Variable(String),
    /// A call the instance does not take: an interface or a mode it was not set up for (in
    /// words).
    Call(String),
    /// A step the instance cannot take from where it is (in words).
    Step(String),
    /// An FMU state the instance did not make, or cannot take (in words).
    FmuState(String),
    /// The model refused.
    Model(Error),
    /// A serialized FMU state was refused.
    Read(ReadError),
}

impl fmt::Display for CallError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            CallError::Argument(what)
            | CallError::Variable(what)
            | CallError::Call(what)
            | CallError::Step(what)
            | CallError::FmuState(what) => f.write_str(what),
            CallError::Model(e) => e.fmt(f),
            CallError::Read(e) => e.fmt(f),
        }
    }
}

impl std::error::Error for CallError {}

impl From<Error> for CallError {
    fn from(e: Error) -> Self {
        CallError::Model(e)
    }
}

impl From<ReadError> for CallError {
    fn from(e: ReadError) -> Self {
        CallError::Read(e)
    }
}
