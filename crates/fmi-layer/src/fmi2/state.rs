//! The FMI 2.0 state machines (sections 3.2.3 and 4.2.4 of the standard) as one table: for
//! every function, the bit mask of the states it may be called in; for every kind of
//! variable, the mask of the states it may be set in.

use crate::fmi::instance::Version;
use crate::fmi::model::Interface;
use crate::fmi::vars::{Causality, Initial, SetPhases, VarInfo, Variability};

/// An instance's state. Each is one bit so that a function's allowed states are a mask.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[repr(u32)]
pub enum State {
    StartAndEnd = 1 << 0,
    Instantiated = 1 << 1,
    InitializationMode = 1 << 2,
    EventMode = 1 << 3,
    ContinuousTimeMode = 1 << 4,
    StepComplete = 1 << 5,
    StepInProgress = 1 << 6,
    StepFailed = 1 << 7,
    StepCanceled = 1 << 8,
    Terminated = 1 << 9,
    Error = 1 << 10,
    Fatal = 1 << 11,
}

impl State {
    /// Every state, for tests that walk the table.
    pub const ALL: [State; 12] = [
        State::StartAndEnd,
        State::Instantiated,
        State::InitializationMode,
        State::EventMode,
        State::ContinuousTimeMode,
        State::StepComplete,
        State::StepInProgress,
        State::StepFailed,
        State::StepCanceled,
        State::Terminated,
        State::Error,
        State::Fatal,
    ];

    /// The state's bit.
    pub const fn bit(self) -> u32 {
        self as u32
    }

    /// Stable number for serialized FMU states.
    pub fn code(self) -> u32 {
        self.bit().trailing_zeros()
    }

    /// Inverse of [`State::code`].
    pub fn from_code(code: u32) -> Option<State> {
        State::ALL.iter().copied().find(|s| s.code() == code)
    }
}

use crate::fmi::table::mask;
use State::*;

/// The states in which fmi2Set* may set a variable of this causality, variability and
/// initial (FMI 2.0 sections 3.2.3 and 4.2.4), as a mask of [`State`] bits. build.rs puts it
/// in every variable's [`VarInfo::settable_fmi2`](crate::fmi::vars::VarInfo::settable_fmi2), so that the
/// check on a master's hot path is one AND.
pub const fn settable_in(c: Causality, v: Variability, i: Initial) -> u32 {
    SetPhases::of(c, v, i).mask([
        Instantiated as u32,
        InitializationMode as u32,
        mask![StepComplete, EventMode],
        ContinuousTimeMode as u32,
    ])
}

const ANY_INSTANCE: u32 = mask![
    Instantiated,
    InitializationMode,
    EventMode,
    ContinuousTimeMode,
    StepComplete,
    StepFailed,
    StepCanceled,
    Terminated,
    Error,
];
/// Get* and the like: every instance state but Instantiated.
const GETTERS: u32 = ANY_INSTANCE & !(Instantiated as u32);

/// Which interface a function belongs to. A shared state (Terminated, Error) does not make a
/// function of the other interface legal.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Scope {
    Common,
    CoSimulation,
    ModelExchange,
}

// The one table of fmi2 functions that take an instance: name, interface and the states each
// may be called in. These are the standard's tables (sections 3.2.3 and 4.2.4), as
// Reference-FMUs encode them, with one addition: the standard's "error" state is a state of
// its own here (every function that reports an error moves the instance there; Reset,
// FreeInstance, the getters and FMU states stay allowed, as the standard allows them after
// fmi2Error).
crate::fmi::table::function_table! {
    "fmi2";
    SetDebugLogging: Common = ANY_INSTANCE | StepInProgress as u32;
    FreeInstance: Common = ANY_INSTANCE;
    SetupExperiment: Common = Instantiated as u32;
    EnterInitializationMode: Common = Instantiated as u32;
    ExitInitializationMode: Common = InitializationMode as u32;
    Terminate: Common = mask![EventMode, ContinuousTimeMode, StepComplete, StepFailed];
    Reset: Common = ANY_INSTANCE;
    GetReal: Common = GETTERS;
    GetInteger: Common = GETTERS;
    GetBoolean: Common = GETTERS;
    GetString: Common = GETTERS;
    SetReal: Common = mask![Instantiated, InitializationMode, EventMode, ContinuousTimeMode, StepComplete];
    SetInteger: Common = mask![Instantiated, InitializationMode, EventMode, StepComplete];
    SetBoolean: Common = mask![Instantiated, InitializationMode, EventMode, StepComplete];
    SetString: Common = mask![Instantiated, InitializationMode, EventMode, StepComplete];
    GetFMUstate: Common = ANY_INSTANCE;
    SetFMUstate: Common = ANY_INSTANCE;
    FreeFMUstate: Common = ANY_INSTANCE;
    SerializedFMUstateSize: Common = ANY_INSTANCE;
    SerializeFMUstate: Common = ANY_INSTANCE;
    DeSerializeFMUstate: Common = ANY_INSTANCE;
    GetDirectionalDerivative: Common = GETTERS;
    SetRealInputDerivatives: CoSimulation = mask![Instantiated, InitializationMode, StepComplete];
    GetRealOutputDerivatives: CoSimulation = mask![StepComplete, StepFailed, StepCanceled, Terminated, Error];
    DoStep: CoSimulation = StepComplete as u32;
    CancelStep: CoSimulation = StepInProgress as u32;
    GetStatus: CoSimulation = STATUS;
    GetRealStatus: CoSimulation = STATUS;
    GetIntegerStatus: CoSimulation = STATUS;
    GetBooleanStatus: CoSimulation = STATUS;
    GetStringStatus: CoSimulation = STATUS;
    EnterEventMode: ModelExchange = mask![EventMode, ContinuousTimeMode];
    NewDiscreteStates: ModelExchange = EventMode as u32;
    EnterContinuousTimeMode: ModelExchange = EventMode as u32;
    CompletedIntegratorStep: ModelExchange = ContinuousTimeMode as u32;
    SetTime: ModelExchange = mask![EventMode, ContinuousTimeMode];
    SetContinuousStates: ModelExchange = ContinuousTimeMode as u32;
    GetDerivatives: ModelExchange = mask![EventMode, ContinuousTimeMode, Terminated, Error];
    GetEventIndicators: ModelExchange = mask![InitializationMode, EventMode, ContinuousTimeMode, Terminated, Error];
    GetContinuousStates: ModelExchange = mask![InitializationMode, EventMode, ContinuousTimeMode, Terminated, Error];
    GetNominalsOfContinuousStates: ModelExchange = mask![Instantiated, EventMode, ContinuousTimeMode, Terminated, Error];
}

/// The CS status functions.
const STATUS: u32 = mask![StepComplete, StepInProgress, StepFailed, Terminated];

impl Func {
    /// Whether the function may be called in `state`.
    pub fn allowed_in(self, state: State) -> bool {
        self.allowed() & state.bit() != 0
    }
}

/// FMI 2.0's state machine, for the shared [`Instance`](crate::fmi::instance::Instance).
pub struct Fmi2;

impl Version for Fmi2 {
    type State = State;
    type Func = Func;
    const INSTANTIATED: State = Instantiated;
    const INITIALIZATION_MODE: State = InitializationMode;
    const EVENT_MODE: State = EventMode;
    const CONTINUOUS_TIME_MODE: State = ContinuousTimeMode;
    const TERMINATED: State = Terminated;

    fn initialized(kind: Interface) -> State {
        match kind {
            Interface::ModelExchange => EventMode,
            Interface::CoSimulation => StepComplete,
        }
    }

    /// fmi2Error moves an instance to the Error state; Fatal stays Fatal.
    fn failed(s: State) -> State {
        if s == Fatal {
            Fatal
        } else {
            Error
        }
    }

    fn bit(s: State) -> u32 {
        s.bit()
    }

    fn settable(v: &VarInfo) -> u32 {
        v.settable_fmi2
    }

    fn name(f: Func) -> &'static str {
        f.name()
    }

    fn of_interface(f: Func, kind: Interface) -> bool {
        match f.scope() {
            Scope::ModelExchange => kind == Interface::ModelExchange,
            Scope::CoSimulation => kind == Interface::CoSimulation,
            Scope::Common => true,
        }
    }

    fn allowed_in(f: Func, s: State) -> bool {
        f.allowed_in(s)
    }

    fn code(s: State) -> u32 {
        s.code()
    }

    fn from_code(code: u32) -> Option<State> {
        State::from_code(code)
    }

    fn consistent(s: State, kind: Interface, initialized: Option<Interface>) -> bool {
        let running = initialized == Some(kind);
        match s {
            Instantiated | InitializationMode => initialized.is_none(),
            // StepFailed: after the step that ended the model's simulation (fmi2Discard)
            StepComplete | StepFailed => kind == Interface::CoSimulation && running,
            EventMode | ContinuousTimeMode => kind == Interface::ModelExchange && running,
            Terminated => running,
            Error => running || initialized.is_none(),
            _ => false,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The masks rely on it: every state is one bit, and no two share one.
    #[test]
    fn every_state_is_a_bit_of_its_own() {
        let mut seen = 0u32;
        for s in State::ALL {
            assert_eq!(s.bit().count_ones(), 1, "{s:?}");
            assert_eq!(seen & s.bit(), 0, "{s:?}");
            seen |= s.bit();
        }
    }

    #[test]
    fn codes_round_trip() {
        for s in State::ALL {
            assert_eq!(State::from_code(s.code()), Some(s));
        }
        assert_eq!(State::from_code(99), None);
    }

    #[test]
    fn co_simulation_table_spot_checks() {
        assert!(Func::DoStep.allowed_in(StepComplete));
        assert!(!Func::DoStep.allowed_in(Instantiated));
        assert!(!Func::GetReal.allowed_in(Instantiated));
        assert!(Func::Reset.allowed_in(Error));
        assert!(!Func::Reset.allowed_in(Fatal));
        assert!(Func::FreeInstance.allowed_in(Terminated));
        assert!(!Func::Terminate.allowed_in(Instantiated));
    }
}
