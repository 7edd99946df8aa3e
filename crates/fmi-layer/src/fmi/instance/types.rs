//! The instance's record and the types around it: what an FMI version tells the instance
//! ([`Version`]), the status, the logger, saved FMU states, FMI 3.0's Co-Simulation options.
//! instance.rs and its interface parts (cs.rs, me.rs) hold the behaviour.

use super::super::call::Done;
use super::super::model::{Interface, Model};
use super::super::vars::{LogCategory, VarInfo};
use std::fmt::Debug;

/// What an FMI version's layer tells the instance: its states and the table of its
/// functions (each version's `state.rs`).
pub trait Version: 'static {
    /// An instance's state, one bit each.
    type State: Copy + Debug + PartialEq;
    /// A function that takes an instance.
    type Func: Copy;
    /// A new or reset instance.
    const INSTANTIATED: Self::State;
    const INITIALIZATION_MODE: Self::State;
    const EVENT_MODE: Self::State;
    const CONTINUOUS_TIME_MODE: Self::State;
    const TERMINATED: Self::State;
    /// The state initialization leaves an instance of interface `kind` in.
    fn initialized(kind: Interface) -> Self::State;
    /// The state a function that reports an error leaves an instance in `s` in.
    fn failed(s: Self::State) -> Self::State;
    fn bit(s: Self::State) -> u32;
    /// The variable's mask of the states it may be set in.
    fn settable(v: &VarInfo) -> u32;
    /// The function's C name, for messages.
    fn name(f: Self::Func) -> &'static str;
    /// Whether the function belongs to interface `kind` (or to every interface).
    fn of_interface(f: Self::Func, kind: Interface) -> bool;
    /// Whether the function may be called in state `s`.
    fn allowed_in(f: Self::Func, s: Self::State) -> bool;
    /// The state's number in serialized FMU states, and back (None: no state's number).
    fn code(s: Self::State) -> u32;
    fn from_code(code: u32) -> Option<Self::State>;
    /// Whether an instance of interface `kind` in state `s` can hold a model initialized
    /// for `initialized` (the cross-field invariant a serialized state must satisfy).
    fn consistent(s: Self::State, kind: Interface, initialized: Option<Interface>) -> bool;
}

/// fmi2Status and fmi3Status (FMI 3.0 has no Pending).
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
#[repr(i32)]
pub enum Status {
    Ok = 0,
    Warning = 1,
    Discard = 2,
    Error = 3,
    Fatal = 4,
    Pending = 5,
}

impl From<Done> for Status {
    fn from(d: Done) -> Status {
        match d {
            Done::Ok => Status::Ok,
            Done::Discard => Status::Discard,
        }
    }
}

/// Where log messages go: (status, category, message). Built by the C layer around the
/// importer's logger callback.
pub type LogFn = Box<dyn Fn(Status, &str, &str)>;

/// A saved FMU state: the model and the instance state it was in.
#[derive(Clone, Debug)]
pub struct Snapshot<M, S> {
    pub model: M,
    pub state: S,
}

/// Opaque handle of an FMU state, as the C layer hands it out: a number drawn from a
/// per-instance counter (never an address), so a freed handle is never valid again.
pub type Handle = usize;

/// A model instance.
pub struct Instance<M: Model, V: Version> {
    pub(super) kind: Interface,
    pub(super) log: LogFn,
    pub(super) logging_on: bool,
    /// Whether each of the layer's [`LogCategory`]s is switched on.
    pub(super) categories: [bool; LogCategory::ALL.len()],
    pub(crate) state: V::State,
    pub(crate) model: M,
    pub(crate) stop_time: Option<f64>,
    pub(super) snapshots: Vec<(Handle, Snapshot<M, V::State>)>,
    /// The last handle handed out.
    pub(super) last_handle: Handle,
    /// Whether the call in progress reported a warning (its status is then Warning).
    pub(super) warned: bool,
    /// FMI 3.0 Co-Simulation's instantiation options (FMI 2.0 has neither).
    pub(crate) cs_options: CsOptions,
    /// Model Exchange: the time of the last accepted point (a completed integrator step or
    /// an event), which the importer's time may not go before; `None` until the first
    /// `set_time` after initialization or a restored state, which takes the model's time.
    pub(crate) me_floor: Option<f64>,
}

/// What an FMI 3.0 Co-Simulation master asks for at instantiation: Event Mode around the
/// model's events (eventModeUsed), and steps that end at them (earlyReturnAllowed).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct CsOptions {
    pub event_mode_used: bool,
    pub early_return_allowed: bool,
}
