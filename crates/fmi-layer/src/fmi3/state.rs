//! The FMI 3.0 state machine (sections 2.3.1 to 2.3.9, 3.2.1 and 4.2.1 of the standard) as
//! one table: for every function that takes an instance, the bit mask of the states it may
//! be called in.
//!
//! The states are those an instance of this layer can be in. The standard's others need
//! what the models do not have: Configuration and Reconfiguration Mode structural
//! parameters, Intermediate Update Mode the intermediate-update callback, Clock Activation
//! and Clock Update Mode clocks and Scheduled Execution; the functions that would enter them
//! are refused. FMI 3.0 has no error state: a function that returns fmi3Error leaves the
//! instance in Terminated (section 2.3.1, "FMU State Settable"), from which fmi3Reset
//! recovers.

use crate::fmi::instance::Version;
use crate::fmi::model::Interface;
use crate::fmi::table::{function_table, mask};
use crate::fmi::vars::{Causality, Initial, SetPhases, VarInfo, Variability};

/// An instance's state. Each is one bit so that a function's allowed states are a mask.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[repr(u32)]
pub enum State {
    Instantiated = 1 << 0,
    InitializationMode = 1 << 1,
    EventMode = 1 << 2,
    ContinuousTimeMode = 1 << 3,
    StepMode = 1 << 4,
    Terminated = 1 << 5,
}

impl State {
    /// Every state, for tests that walk the table.
    pub const ALL: [State; 6] = [
        State::Instantiated,
        State::InitializationMode,
        State::EventMode,
        State::ContinuousTimeMode,
        State::StepMode,
        State::Terminated,
    ];

    /// The state's bit.
    pub const fn bit(self) -> u32 {
        self as u32
    }
}

use State::*;

/// Which interface a function belongs to (the sections of fmi3FunctionTypes.h).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Scope {
    Common,
    ModelExchange,
    CoSimulation,
    ScheduledExecution,
}

/// The super state "FMU State Settable": every state of an instance.
const SETTABLE: u32 = mask![
    Instantiated,
    InitializationMode,
    EventMode,
    ContinuousTimeMode,
    StepMode,
    Terminated
];
/// The super state "Initialized".
const INITIALIZED: u32 = mask![EventMode, ContinuousTimeMode, StepMode];
/// fmi3Get{VariableType} (Clock included, section 1.4): Initialization, Event,
/// Continuous-Time and Step Mode, Terminated.
const GET: u32 = mask![InitializationMode, Terminated] | INITIALIZED;
/// fmi3Set{VariableType} (Clock included): Instantiated, Initialization, Event,
/// Continuous-Time and Step Mode (which variables in which state: [`settable_in`]).
const SET: u32 = mask![Instantiated, InitializationMode] | INITIALIZED;
/// The partial derivatives, where the getters are allowed.
const DERIVATIVES: u32 = GET;
/// Model Exchange's evaluations: Initialization, Event and Continuous-Time Mode, Terminated.
const EVALUATE: u32 = mask![
    InitializationMode,
    EventMode,
    ContinuousTimeMode,
    Terminated
];

function_table! {
    "fmi3";
    SetDebugLogging: Common = SETTABLE;
    FreeInstance: Common = SETTABLE;
    Reset: Common = SETTABLE;
    EnterInitializationMode: Common = Instantiated as u32;
    ExitInitializationMode: Common = InitializationMode as u32;
    EnterEventMode: Common = mask![ContinuousTimeMode, StepMode];
    Terminate: Common = INITIALIZED;
    GetFloat32: Common = GET;
    GetFloat64: Common = GET;
    GetInt8: Common = GET;
    GetUInt8: Common = GET;
    GetInt16: Common = GET;
    GetUInt16: Common = GET;
    GetInt32: Common = GET;
    GetUInt32: Common = GET;
    GetInt64: Common = GET;
    GetUInt64: Common = GET;
    GetBoolean: Common = GET;
    GetString: Common = GET;
    GetBinary: Common = GET;
    GetClock: Common = GET;
    SetFloat32: Common = SET;
    SetFloat64: Common = SET;
    SetInt8: Common = SET;
    SetUInt8: Common = SET;
    SetInt16: Common = SET;
    SetUInt16: Common = SET;
    SetInt32: Common = SET;
    SetUInt32: Common = SET;
    SetInt64: Common = SET;
    SetUInt64: Common = SET;
    SetBoolean: Common = SET;
    SetString: Common = SET;
    SetBinary: Common = SET;
    SetClock: Common = SET;
    // section 2.2.10 sets no state restriction
    GetNumberOfVariableDependencies: Common = SETTABLE;
    GetVariableDependencies: Common = SETTABLE;
    GetFMUState: Common = SETTABLE;
    SetFMUState: Common = SETTABLE;
    FreeFMUState: Common = SETTABLE;
    SerializedFMUStateSize: Common = SETTABLE;
    SerializeFMUState: Common = SETTABLE;
    DeserializeFMUState: Common = SETTABLE;
    GetDirectionalDerivative: Common = DERIVATIVES;
    GetAdjointDerivative: Common = DERIVATIVES;
    EnterConfigurationMode: Common = mask![Instantiated, EventMode, StepMode];
    // only in Configuration and Reconfiguration Mode, which this layer never enters
    ExitConfigurationMode: Common = 0;
    GetIntervalDecimal: Common = mask![InitializationMode, EventMode];
    GetIntervalFraction: Common = mask![InitializationMode, EventMode];
    GetShiftDecimal: Common = InitializationMode as u32;
    GetShiftFraction: Common = InitializationMode as u32;
    SetIntervalDecimal: Common = InitializationMode as u32;
    SetIntervalFraction: Common = InitializationMode as u32;
    SetShiftDecimal: Common = InitializationMode as u32;
    SetShiftFraction: Common = InitializationMode as u32;
    EvaluateDiscreteStates: Common = EventMode as u32;
    UpdateDiscreteStates: Common = EventMode as u32;
    EnterContinuousTimeMode: ModelExchange = EventMode as u32;
    CompletedIntegratorStep: ModelExchange = ContinuousTimeMode as u32;
    SetTime: ModelExchange = ContinuousTimeMode as u32;
    SetContinuousStates: ModelExchange = ContinuousTimeMode as u32;
    GetContinuousStateDerivatives: ModelExchange = EVALUATE;
    GetEventIndicators: ModelExchange = EVALUATE;
    GetContinuousStates: ModelExchange = EVALUATE;
    GetNominalsOfContinuousStates: ModelExchange = mask![InitializationMode, Terminated] | INITIALIZED;
    GetNumberOfEventIndicators: ModelExchange = mask![Instantiated, EventMode];
    GetNumberOfContinuousStates: ModelExchange = mask![Instantiated, EventMode];
    EnterStepMode: CoSimulation = EventMode as u32;
    GetOutputDerivatives: CoSimulation = mask![StepMode, Terminated];
    DoStep: CoSimulation = StepMode as u32;
    // only in Clock Activation Mode, which this layer never enters
    ActivateModelPartition: ScheduledExecution = 0;
}

/// The states in which fmi3Set{VariableType} may set a variable of this causality,
/// variability and initial (sections 2.3.2, 2.3.3, 2.3.5, 3.2.1 and 4.2.1), as a mask of
/// [`State`] bits: FMI 2.0's rule ([`SetPhases`]), between steps meaning Event and Step Mode.
/// Continuous-time states, which the standard also lets fmi3SetFloat64 set in Event and
/// Continuous-Time Mode, are set by fmi3SetContinuousStates only here.
pub const fn settable_in(c: Causality, v: Variability, i: Initial) -> u32 {
    SetPhases::of(c, v, i).mask([
        Instantiated as u32,
        InitializationMode as u32,
        mask![EventMode, StepMode],
        ContinuousTimeMode as u32,
    ])
}

impl Func {
    /// Whether the function may be called in `state`.
    pub fn allowed_in(self, state: State) -> bool {
        self.allowed() & state.bit() != 0
    }
}

/// The first state number in serialized FMU states: FMI 2.0's are 0 to 11, so a state
/// serialized by the other version's FMU is refused.
const CODE_BASE: u32 = 100;

/// FMI 3.0's state machine, for the shared [`Instance`](crate::fmi::instance::Instance).
pub struct Fmi3;

impl Version for Fmi3 {
    type State = State;
    type Func = Func;
    const INSTANTIATED: State = Instantiated;
    const INITIALIZATION_MODE: State = InitializationMode;
    const EVENT_MODE: State = EventMode;
    const CONTINUOUS_TIME_MODE: State = ContinuousTimeMode;
    const TERMINATED: State = Terminated;

    /// Model Exchange starts in Event Mode, Co-Simulation (without event mode) in Step Mode.
    fn initialized(kind: Interface) -> State {
        match kind {
            Interface::ModelExchange => EventMode,
            Interface::CoSimulation => StepMode,
        }
    }

    /// fmi3Error leaves every state for Terminated (section 2.3.1).
    fn failed(_: State) -> State {
        Terminated
    }

    fn bit(s: State) -> u32 {
        s.bit()
    }

    fn settable(v: &VarInfo) -> u32 {
        v.settable_fmi3
    }

    fn name(f: Func) -> &'static str {
        f.name()
    }

    fn of_interface(f: Func, kind: Interface) -> bool {
        match f.scope() {
            Scope::ModelExchange => kind == Interface::ModelExchange,
            Scope::CoSimulation => kind == Interface::CoSimulation,
            Scope::ScheduledExecution => false,
            Scope::Common => true,
        }
    }

    fn allowed_in(f: Func, s: State) -> bool {
        f.allowed_in(s)
    }

    fn code(s: State) -> u32 {
        CODE_BASE + s.bit().trailing_zeros()
    }

    fn from_code(code: u32) -> Option<State> {
        State::ALL.into_iter().find(|s| Self::code(*s) == code)
    }

    /// An error leaves an instance in Terminated whether or not it was initialized.
    fn consistent(s: State, kind: Interface, initialized: Option<Interface>) -> bool {
        let running = initialized == Some(kind);
        match s {
            Instantiated | InitializationMode => initialized.is_none(),
            StepMode => kind == Interface::CoSimulation && running,
            // Co-Simulation with eventModeUsed has an Event Mode too
            EventMode => running,
            ContinuousTimeMode => kind == Interface::ModelExchange && running,
            Terminated => running || initialized.is_none(),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The standard's "Allowed Function Calls" of each state and super state, transcribed
    /// from its text (sections 2.3.1 to 2.3.9, 3.2.1, 4.2.1; FMI 3.0.2) without the fmi3
    /// prefix, independently of the table above. `{VariableType}` stands for every
    /// variable type, Clock included (section 1.4).
    const STANDARD: &[(&str, &[&str])] = &[
        (
            "FMU State Settable",
            &[
                "SetDebugLogging",
                "Reset",
                "FreeInstance",
                "GetFMUState",
                "SetFMUState",
                "FreeFMUState",
                "SerializedFMUStateSize",
                "SerializeFMUState",
                "DeserializeFMUState",
            ],
        ),
        (
            "Instantiated",
            &[
                "Set{VariableType}",
                "EnterConfigurationMode",
                "GetNumberOfContinuousStates",
                "GetNumberOfEventIndicators",
                "EnterInitializationMode",
            ],
        ),
        (
            "Initialization Mode",
            &[
                "Set{VariableType}",
                "Get{VariableType}",
                "GetContinuousStateDerivatives",
                "GetContinuousStates",
                "GetNominalsOfContinuousStates",
                "GetDirectionalDerivative",
                "GetAdjointDerivative",
                "GetEventIndicators",
                "GetShiftDecimal",
                "GetShiftFraction",
                "GetIntervalDecimal",
                "GetIntervalFraction",
                "SetShiftDecimal",
                "SetShiftFraction",
                "SetIntervalDecimal",
                "SetIntervalFraction",
                "ExitInitializationMode",
            ],
        ),
        (
            "Initialized",
            &["GetNominalsOfContinuousStates", "Terminate"],
        ),
        // section 2.2.10 describes these two without naming a state
        (
            "any",
            &["GetNumberOfVariableDependencies", "GetVariableDependencies"],
        ),
        (
            "Event Mode",
            &[
                "Set{VariableType}",
                "Get{VariableType}",
                "SetClock",
                "GetClock",
                "GetIntervalDecimal",
                "GetIntervalFraction",
                "GetDirectionalDerivative",
                "GetAdjointDerivative",
                "GetContinuousStates",
                "GetContinuousStateDerivatives",
                "GetEventIndicators",
                "GetNumberOfContinuousStates",
                "GetNumberOfEventIndicators",
                "EvaluateDiscreteStates",
                "UpdateDiscreteStates",
                "EnterConfigurationMode",
                "EnterContinuousTimeMode",
                "EnterStepMode",
            ],
        ),
        (
            "Terminated",
            &[
                "Get{VariableType}",
                "GetContinuousStateDerivatives",
                "GetContinuousStates",
                "GetNominalsOfContinuousStates",
                "GetEventIndicators",
                "GetDirectionalDerivative",
                "GetAdjointDerivative",
                "GetOutputDerivatives",
            ],
        ),
        (
            "Continuous-Time Mode",
            &[
                "SetTime",
                "Set{VariableType}",
                "Get{VariableType}",
                "SetContinuousStates",
                "GetContinuousStates",
                "GetContinuousStateDerivatives",
                "GetEventIndicators",
                "CompletedIntegratorStep",
                "EnterEventMode",
                "GetDirectionalDerivative",
                "GetAdjointDerivative",
            ],
        ),
        (
            "Step Mode",
            &[
                "Set{VariableType}",
                "Get{VariableType}",
                "GetOutputDerivatives",
                "GetDirectionalDerivative",
                "GetAdjointDerivative",
                "DoStep",
                "EnterEventMode",
                "EnterConfigurationMode",
            ],
        ),
    ];

    /// The variable types of fmi3Get/Set{VariableType}.
    const TYPES: [&str; 14] = [
        "Float32", "Float64", "Int8", "UInt8", "Int16", "UInt16", "Int32", "UInt32", "Int64",
        "UInt64", "Boolean", "String", "Binary", "Clock",
    ];

    /// The states a state or super state of the transcription stands for.
    fn states(name: &str) -> Vec<State> {
        match name {
            "FMU State Settable" | "any" => State::ALL.to_vec(),
            "Initialized" => vec![EventMode, ContinuousTimeMode, StepMode],
            "Instantiated" => vec![Instantiated],
            "Initialization Mode" => vec![InitializationMode],
            "Event Mode" => vec![EventMode],
            "Continuous-Time Mode" => vec![ContinuousTimeMode],
            "Step Mode" => vec![StepMode],
            "Terminated" => vec![Terminated],
            _ => panic!("unknown state {name}"),
        }
    }

    /// Whether the transcription allows `f` (a name without the prefix) in `state`.
    fn standard_allows(f: &str, state: State) -> bool {
        STANDARD.iter().any(|(name, calls)| {
            states(name).contains(&state)
                && calls.iter().any(|c| match c.split_once("{VariableType}") {
                    Some((verb, _)) => TYPES.iter().any(|t| format!("{verb}{t}") == f),
                    None => *c == f,
                })
        })
    }

    /// Every (state, function) pair, legal and illegal, against the transcription: the
    /// functions of Scheduled Execution and of the Configuration Modes are legal in none of
    /// this layer's states.
    #[test]
    fn the_table_is_the_standards_allowed_calls() {
        for f in Func::ALL {
            let name = f.name().strip_prefix("fmi3").unwrap();
            for s in State::ALL {
                assert_eq!(f.allowed_in(s), standard_allows(name, s), "{name} in {s:?}");
            }
        }
        // every name of the transcription is a function of the table
        for (_, calls) in STANDARD {
            for c in calls.iter().filter(|c| !c.contains('{')) {
                assert!(
                    Func::ALL.iter().any(|f| f.name() == format!("fmi3{c}")),
                    "{c}"
                );
            }
        }
    }

    /// State numbers round-trip and are none of FMI 2.0's.
    #[test]
    fn codes_round_trip_and_differ_from_fmi2s() {
        for s in State::ALL {
            assert_eq!(Fmi3::from_code(Fmi3::code(s)), Some(s));
        }
        // the numbers are part of the serialized format: states written before must load
        assert_eq!(State::ALL.map(Fmi3::code), [100, 101, 102, 103, 104, 105]);
        for s in crate::fmi2::state::State::ALL {
            assert_eq!(Fmi3::from_code(s.code()), None, "{s:?}");
        }
    }

    /// The (interface, state, model initialized for) triples a run can reach: every other
    /// is refused in a serialized state.
    #[test]
    fn a_serialized_state_must_be_one_a_run_can_reach() {
        use Interface::{CoSimulation as Cs, ModelExchange as Me};
        let reachable = [
            (Cs, Instantiated, None),
            (Cs, InitializationMode, None),
            (Cs, StepMode, Some(Cs)),
            (Cs, EventMode, Some(Cs)), // with eventModeUsed
            (Cs, Terminated, Some(Cs)),
            (Cs, Terminated, None),
            (Me, Instantiated, None),
            (Me, InitializationMode, None),
            (Me, EventMode, Some(Me)),
            (Me, ContinuousTimeMode, Some(Me)),
            (Me, Terminated, Some(Me)),
            (Me, Terminated, None),
        ];
        for kind in [Cs, Me] {
            for s in State::ALL {
                for init in [None, Some(Cs), Some(Me)] {
                    let want = reachable.contains(&(kind, s, init));
                    let got = Fmi3::consistent(s, kind, init);
                    assert_eq!(got, want, "{kind:?} {s:?} {init:?}");
                }
            }
        }
    }

    /// Initialization, an error, the interfaces.
    #[test]
    fn the_transitions_are_the_standards() {
        assert_eq!(Fmi3::initialized(Interface::ModelExchange), EventMode);
        assert_eq!(Fmi3::initialized(Interface::CoSimulation), StepMode);
        for s in State::ALL {
            assert_eq!(Fmi3::failed(s), Terminated);
        }
        let of = |f, k| Fmi3::of_interface(f, k);
        assert!(of(Func::DoStep, Interface::CoSimulation));
        assert!(!of(Func::DoStep, Interface::ModelExchange));
        assert!(of(Func::SetTime, Interface::ModelExchange));
        assert!(!of(Func::SetTime, Interface::CoSimulation));
        assert!(of(Func::GetFloat64, Interface::ModelExchange));
        assert!(of(Func::GetFloat64, Interface::CoSimulation));
        for k in [Interface::ModelExchange, Interface::CoSimulation] {
            assert!(!of(Func::ActivateModelPartition, k));
        }
    }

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

    /// The interfaces, as fmi3FunctionTypes.h groups the functions.
    #[test]
    fn scopes_are_the_headers_sections() {
        let me = [
            "EnterContinuousTimeMode",
            "CompletedIntegratorStep",
            "SetTime",
            "SetContinuousStates",
            "GetContinuousStateDerivatives",
            "GetEventIndicators",
            "GetContinuousStates",
            "GetNominalsOfContinuousStates",
            "GetNumberOfEventIndicators",
            "GetNumberOfContinuousStates",
        ];
        let cs = ["EnterStepMode", "GetOutputDerivatives", "DoStep"];
        for f in Func::ALL {
            let name = f.name().strip_prefix("fmi3").unwrap();
            let want = if me.contains(&name) {
                Scope::ModelExchange
            } else if cs.contains(&name) {
                Scope::CoSimulation
            } else if name == "ActivateModelPartition" {
                Scope::ScheduledExecution
            } else {
                Scope::Common
            };
            assert_eq!(f.scope(), want, "{name}");
        }
        // the header's 75 functions but the three fmi3Instantiate* and
        // fmi3GetVersion
        assert_eq!(Func::ALL.len(), 71);
    }

    /// The variable rule written out case by case from the standard's text.
    #[test]
    fn what_may_be_set_in_each_state_is_the_standards_rule() {
        use Causality as C;
        use Initial as I;
        use Variability as V;
        let cases = [
            // a fixed parameter: before and in Initialization Mode
            (
                C::Parameter,
                V::Fixed,
                I::Exact,
                mask![Instantiated, InitializationMode],
            ),
            // a tunable one: also in Event and Step Mode
            (
                C::Parameter,
                V::Tunable,
                I::Exact,
                mask![Instantiated, InitializationMode, EventMode, StepMode],
            ),
            // a continuous input: everywhere but Terminated
            (C::Input, V::Continuous, I::None, SET),
            // a discrete input: not in Continuous-Time Mode
            (
                C::Input,
                V::Discrete,
                I::None,
                mask![Instantiated, InitializationMode, EventMode, StepMode],
            ),
            // initial approx: a guess before initialization only
            (C::Local, V::Continuous, I::Approx, Instantiated as u32),
            // a continuous state (initial exact): its start value
            (
                C::Local,
                V::Continuous,
                I::Exact,
                mask![Instantiated, InitializationMode],
            ),
            // calculated, constant: never
            (C::Output, V::Continuous, I::Calculated, 0),
            (C::CalculatedParameter, V::Fixed, I::Calculated, 0),
            (C::Parameter, V::Constant, I::Exact, 0),
            (C::Independent, V::Continuous, I::None, 0),
        ];
        for (c, v, i, want) in cases {
            assert_eq!(settable_in(c, v, i), want, "{c:?} {v:?} {i:?}");
        }
    }
}
