//! The FMI 2.0 state machines (sections 3.2.3 and 4.2.4 of the standard) as one table: for
//! every function, the bit mask of the states it may be called in.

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

use State::*;

const fn m(states: &[State]) -> u32 {
    let mut mask = 0;
    let mut i = 0;
    while i < states.len() {
        mask |= states[i] as u32;
        i += 1;
    }
    mask
}

const ANY_INSTANCE: u32 = m(&[
    Instantiated,
    InitializationMode,
    EventMode,
    ContinuousTimeMode,
    StepComplete,
    StepFailed,
    StepCanceled,
    Terminated,
    Error,
]);
/// Get* and the like: every instance state but Instantiated.
const GETTERS: u32 = ANY_INSTANCE & !(Instantiated as u32);

/// Every fmi2 function that takes an instance.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Func {
    SetDebugLogging,
    FreeInstance,
    SetupExperiment,
    EnterInitializationMode,
    ExitInitializationMode,
    Terminate,
    Reset,
    GetReal,
    GetInteger,
    GetBoolean,
    GetString,
    SetReal,
    SetInteger,
    SetBoolean,
    SetString,
    GetFMUstate,
    SetFMUstate,
    FreeFMUstate,
    SerializedFMUstateSize,
    SerializeFMUstate,
    DeSerializeFMUstate,
    GetDirectionalDerivative,
    // Co-Simulation
    SetRealInputDerivatives,
    GetRealOutputDerivatives,
    DoStep,
    CancelStep,
    GetStatus,
    GetRealStatus,
    GetIntegerStatus,
    GetBooleanStatus,
    GetStringStatus,
    // Model Exchange
    EnterEventMode,
    NewDiscreteStates,
    EnterContinuousTimeMode,
    CompletedIntegratorStep,
    SetTime,
    SetContinuousStates,
    GetDerivatives,
    GetEventIndicators,
    GetContinuousStates,
    GetNominalsOfContinuousStates,
}

impl Func {
    /// Every function, for tests that walk the table.
    pub const ALL: [Func; 41] = [
        Func::SetDebugLogging,
        Func::FreeInstance,
        Func::SetupExperiment,
        Func::EnterInitializationMode,
        Func::ExitInitializationMode,
        Func::Terminate,
        Func::Reset,
        Func::GetReal,
        Func::GetInteger,
        Func::GetBoolean,
        Func::GetString,
        Func::SetReal,
        Func::SetInteger,
        Func::SetBoolean,
        Func::SetString,
        Func::GetFMUstate,
        Func::SetFMUstate,
        Func::FreeFMUstate,
        Func::SerializedFMUstateSize,
        Func::SerializeFMUstate,
        Func::DeSerializeFMUstate,
        Func::GetDirectionalDerivative,
        Func::SetRealInputDerivatives,
        Func::GetRealOutputDerivatives,
        Func::DoStep,
        Func::CancelStep,
        Func::GetStatus,
        Func::GetRealStatus,
        Func::GetIntegerStatus,
        Func::GetBooleanStatus,
        Func::GetStringStatus,
        Func::EnterEventMode,
        Func::NewDiscreteStates,
        Func::EnterContinuousTimeMode,
        Func::CompletedIntegratorStep,
        Func::SetTime,
        Func::SetContinuousStates,
        Func::GetDerivatives,
        Func::GetEventIndicators,
        Func::GetContinuousStates,
        Func::GetNominalsOfContinuousStates,
    ];

    /// The states the function may be called in (the standard's state tables; the same
    /// masks as the Modelica Association's Reference-FMUs).
    pub const fn allowed(self) -> u32 {
        match self {
            Func::SetDebugLogging => ANY_INSTANCE | StepInProgress as u32,
            Func::FreeInstance | Func::Reset => ANY_INSTANCE,
            Func::GetFMUstate
            | Func::SetFMUstate
            | Func::FreeFMUstate
            | Func::SerializedFMUstateSize
            | Func::SerializeFMUstate
            | Func::DeSerializeFMUstate => ANY_INSTANCE,
            Func::SetupExperiment | Func::EnterInitializationMode => Instantiated as u32,
            Func::ExitInitializationMode => InitializationMode as u32,
            Func::Terminate => m(&[EventMode, ContinuousTimeMode, StepComplete, StepFailed]),
            Func::GetReal
            | Func::GetInteger
            | Func::GetBoolean
            | Func::GetString
            | Func::GetDirectionalDerivative => GETTERS,
            Func::SetReal => m(&[
                Instantiated,
                InitializationMode,
                EventMode,
                ContinuousTimeMode,
                StepComplete,
            ]),
            Func::SetInteger | Func::SetBoolean | Func::SetString => {
                m(&[Instantiated, InitializationMode, EventMode, StepComplete])
            }
            Func::SetRealInputDerivatives => m(&[Instantiated, InitializationMode, StepComplete]),
            Func::GetRealOutputDerivatives => {
                m(&[StepComplete, StepFailed, StepCanceled, Terminated, Error])
            }
            Func::DoStep => StepComplete as u32,
            Func::CancelStep => StepInProgress as u32,
            Func::GetStatus
            | Func::GetRealStatus
            | Func::GetIntegerStatus
            | Func::GetBooleanStatus
            | Func::GetStringStatus => m(&[StepComplete, StepInProgress, StepFailed, Terminated]),
            Func::EnterEventMode => m(&[EventMode, ContinuousTimeMode]),
            Func::NewDiscreteStates | Func::EnterContinuousTimeMode => EventMode as u32,
            Func::CompletedIntegratorStep | Func::SetContinuousStates => ContinuousTimeMode as u32,
            Func::SetTime => m(&[EventMode, ContinuousTimeMode]),
            Func::GetEventIndicators | Func::GetContinuousStates => m(&[
                InitializationMode,
                EventMode,
                ContinuousTimeMode,
                Terminated,
                Error,
            ]),
            Func::GetDerivatives => m(&[EventMode, ContinuousTimeMode, Terminated, Error]),
            Func::GetNominalsOfContinuousStates => m(&[
                Instantiated,
                EventMode,
                ContinuousTimeMode,
                Terminated,
                Error,
            ]),
        }
    }

    /// Whether the function may be called in `state`.
    pub fn allowed_in(self, state: State) -> bool {
        self.allowed() & state.bit() != 0
    }

    /// `Some(true)` for the Model Exchange functions, `Some(false)` for the Co-Simulation
    /// ones, `None` for the common ones. A shared state (Terminated, Error) does not make a
    /// function of the other interface legal.
    pub const fn interface(self) -> Option<bool> {
        match self {
            Func::SetRealInputDerivatives
            | Func::GetRealOutputDerivatives
            | Func::DoStep
            | Func::CancelStep
            | Func::GetStatus
            | Func::GetRealStatus
            | Func::GetIntegerStatus
            | Func::GetBooleanStatus
            | Func::GetStringStatus => Some(false),
            Func::EnterEventMode
            | Func::NewDiscreteStates
            | Func::EnterContinuousTimeMode
            | Func::CompletedIntegratorStep
            | Func::SetTime
            | Func::SetContinuousStates
            | Func::GetDerivatives
            | Func::GetEventIndicators
            | Func::GetContinuousStates
            | Func::GetNominalsOfContinuousStates => Some(true),
            _ => None,
        }
    }

    /// The C name, for messages.
    pub fn name(self) -> &'static str {
        match self {
            Func::SetDebugLogging => "fmi2SetDebugLogging",
            Func::FreeInstance => "fmi2FreeInstance",
            Func::SetupExperiment => "fmi2SetupExperiment",
            Func::EnterInitializationMode => "fmi2EnterInitializationMode",
            Func::ExitInitializationMode => "fmi2ExitInitializationMode",
            Func::Terminate => "fmi2Terminate",
            Func::Reset => "fmi2Reset",
            Func::GetReal => "fmi2GetReal",
            Func::GetInteger => "fmi2GetInteger",
            Func::GetBoolean => "fmi2GetBoolean",
            Func::GetString => "fmi2GetString",
            Func::SetReal => "fmi2SetReal",
            Func::SetInteger => "fmi2SetInteger",
            Func::SetBoolean => "fmi2SetBoolean",
            Func::SetString => "fmi2SetString",
            Func::GetFMUstate => "fmi2GetFMUstate",
            Func::SetFMUstate => "fmi2SetFMUstate",
            Func::FreeFMUstate => "fmi2FreeFMUstate",
            Func::SerializedFMUstateSize => "fmi2SerializedFMUstateSize",
            Func::SerializeFMUstate => "fmi2SerializeFMUstate",
            Func::DeSerializeFMUstate => "fmi2DeSerializeFMUstate",
            Func::GetDirectionalDerivative => "fmi2GetDirectionalDerivative",
            Func::SetRealInputDerivatives => "fmi2SetRealInputDerivatives",
            Func::GetRealOutputDerivatives => "fmi2GetRealOutputDerivatives",
            Func::DoStep => "fmi2DoStep",
            Func::CancelStep => "fmi2CancelStep",
            Func::GetStatus => "fmi2GetStatus",
            Func::GetRealStatus => "fmi2GetRealStatus",
            Func::GetIntegerStatus => "fmi2GetIntegerStatus",
            Func::GetBooleanStatus => "fmi2GetBooleanStatus",
            Func::GetStringStatus => "fmi2GetStringStatus",
            Func::EnterEventMode => "fmi2EnterEventMode",
            Func::NewDiscreteStates => "fmi2NewDiscreteStates",
            Func::EnterContinuousTimeMode => "fmi2EnterContinuousTimeMode",
            Func::CompletedIntegratorStep => "fmi2CompletedIntegratorStep",
            Func::SetTime => "fmi2SetTime",
            Func::SetContinuousStates => "fmi2SetContinuousStates",
            Func::GetDerivatives => "fmi2GetDerivatives",
            Func::GetEventIndicators => "fmi2GetEventIndicators",
            Func::GetContinuousStates => "fmi2GetContinuousStates",
            Func::GetNominalsOfContinuousStates => "fmi2GetNominalsOfContinuousStates",
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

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
