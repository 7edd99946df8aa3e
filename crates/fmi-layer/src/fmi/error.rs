//! Why a model refuses a call: the error every model function returns, below the traits
//! ([`super::model`]) and the serialized state ([`super::bytes`]) that both carry it.

use super::vars::VarType;
use std::fmt;
use std::sync::Arc;

/// Why a model refuses a call. Its Display is the message the layer logs (with the
/// function's name before it) and returns fmi2Error or fmi3Error for.
#[derive(Clone, Debug, PartialEq)]
pub enum Error {
    /// No variable of this base type with this value reference has a value to give.
    NoValue(VarType, u32),
    /// This base type's variable with this value reference is not one the model sets.
    NotSettable(VarType, u32),
    /// A value reference that is not one of those the call takes (what they are, in words:
    /// "a Real input").
    NotOne(u32, &'static str),
    /// A derivative order the model does not provide (the order asked, the highest one).
    Order(i32, i32),
    /// A value that must be finite (its name, the value).
    NotFinite(&'static str, f64),
    /// The call needs another phase than the model's (what is wrong, in words: "not in
    /// Model Exchange", "initialization has ended").
    Phase(&'static str),
    /// A value or an argument the model's rules refuse: the model's own error.
    Invalid(Reason),
    /// The physics could not compute what was asked: the physics' own error.
    Physics(Reason),
    /// The model does not provide what the call asks for (what, in words).
    Unsupported(&'static str),
}

impl Error {
    /// A value the model's rules refuse, with the model's error (a typed error, or
    /// [`Reason::text`] for a rule that has no type of its own).
    pub fn invalid(e: impl Into<Reason>) -> Error {
        Error::Invalid(e.into())
    }

    /// A failure of the physics, with its error.
    pub fn physics(e: impl Into<Reason>) -> Error {
        Error::Physics(e.into())
    }
}

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Error::NoValue(ty, vr) => write!(f, "{ty:?} value reference {vr} has no value"),
            Error::NotSettable(ty, vr) => {
                write!(f, "{ty:?} value reference {vr} is not settable")
            }
            Error::NotOne(vr, what) => write!(f, "value reference {vr} is not {what}"),
            Error::Order(order, max) => write!(
                f,
                "order {order} is not provided: the orders are 1 to {max} \
                 (maxOutputDerivativeOrder)"
            ),
            Error::NotFinite(name, v) => write!(f, "{name} = {} must be finite", Shortest(*v)),
            Error::Phase(what) | Error::Unsupported(what) => f.write_str(what),
            Error::Invalid(why) | Error::Physics(why) => why.fmt(f),
        }
    }
}

impl std::error::Error for Error {
    fn source(&self) -> Option<&(dyn std::error::Error + 'static)> {
        match self {
            Error::Invalid(why) | Error::Physics(why) => Some(&*why.0),
            _ => None,
        }
    }
}

/// A number as a message shows it: the shortest text that reads back as the same double,
/// with an exponent where the plain decimal would run long (1e-300, not 300 digits), and no
/// ".0" on whole numbers (2, 0.3, 1e-300, inf, NaN).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Shortest(pub f64);

impl fmt::Display for Shortest {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let s = format!("{:?}", self.0);
        f.write_str(s.strip_suffix(".0").unwrap_or(&s))
    }
}

/// The layer's messages are text.
impl From<Error> for String {
    fn from(e: Error) -> String {
        e.to_string()
    }
}

/// A model's or the physics' own error, kept with its type (reach it with
/// [`std::error::Error::source`] and `downcast_ref`); shared, so an [`Error`] clones.
#[derive(Clone, Debug)]
pub struct Reason(Arc<dyn std::error::Error + Send + Sync>);

impl Reason {
    /// A rule that has no error type of its own, in words.
    pub fn text(what: impl Into<String>) -> Reason {
        Reason(Arc::new(Text(what.into())))
    }

    /// The error, if it is an `E`.
    pub fn downcast_ref<E: std::error::Error + 'static>(&self) -> Option<&E> {
        self.0.downcast_ref()
    }
}

impl<E: std::error::Error + Send + Sync + 'static> From<E> for Reason {
    fn from(e: E) -> Reason {
        Reason(Arc::new(e))
    }
}

impl fmt::Display for Reason {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        self.0.fmt(f)
    }
}

/// Two reasons are equal when they say the same (the errors' types need not be comparable).
impl PartialEq for Reason {
    fn eq(&self, other: &Reason) -> bool {
        self.to_string() == other.to_string()
    }
}

/// [`Reason::text`]'s error.
#[derive(Debug)]
struct Text(String);

impl fmt::Display for Text {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for Text {}
