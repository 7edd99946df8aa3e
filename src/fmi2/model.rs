//! What a model must provide to the generic FMI 2.0 layer. The layer checks states, value
//! references, types and settability before it calls any of these, so a model only answers
//! for values it owns and validates their ranges.

use super::bytes::{ReadError, Reader, Writer};
use super::vars::{self, VarInfo, VarType};
use std::fmt;

/// Something the model reports while it computes (only formatted if the category is on).
pub type EventSink<'a> = &'a mut dyn FnMut(fmt::Arguments<'_>);

/// What fmi2NewDiscreteStates reports (fmi2EventInfo).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct EventInfo {
    pub new_discrete_states_needed: bool,
    pub terminate_simulation: bool,
    pub nominals_of_continuous_states_changed: bool,
    pub values_of_continuous_states_changed: bool,
    /// The next time event, if any [s].
    pub next_event_time: Option<f64>,
}

/// A model behind the FMI 2.0 Co-Simulation and Model Exchange interfaces.
pub trait Model: Clone + Sized + 'static {
    /// The variable table (generated from modelDescription.xml).
    const VARIABLES: &'static [VarInfo];
    /// The GUID (generated from modelDescription.xml).
    const GUID: &'static str;
    /// The log categories (generated from modelDescription.xml).
    const LOG_CATEGORIES: &'static [&'static str];

    /// The variable of base type `ty` with value reference `vr`. The default searches
    /// [`Model::VARIABLES`]; a model may supply a faster generated lookup.
    fn lookup(ty: VarType, vr: u32) -> Option<&'static VarInfo> {
        vars::lookup(Self::VARIABLES, ty, vr)
    }

    /// A model with every start value.
    fn new() -> Self;

    /// Value of a Real variable.
    fn get_real(&mut self, vr: u32) -> Result<f64, String>;
    /// Values of Real variables (checked Real and not the independent variable); a model may
    /// answer a batch faster than one by one.
    fn get_reals(&mut self, vrs: &[u32], values: &mut [f64]) -> Result<(), String> {
        for (vr, out) in vrs.iter().zip(values.iter_mut()) {
            *out = self.get_real(*vr)?;
        }
        Ok(())
    }
    /// Value of an Integer or Enumeration variable.
    fn get_integer(&mut self, vr: u32) -> Result<i32, String>;
    /// Value of a Boolean variable.
    fn get_boolean(&mut self, vr: u32) -> Result<bool, String>;
    /// Sets a Real variable; rejects out-of-range values without changing anything.
    fn set_real(&mut self, vr: u32, value: f64) -> Result<(), String>;
    /// Sets an Integer or Enumeration variable.
    fn set_integer(&mut self, vr: u32, value: i32) -> Result<(), String>;
    /// Sets a Boolean variable.
    fn set_boolean(&mut self, vr: u32, value: bool) -> Result<(), String>;

    /// fmi2SetupExperiment: start time and, if given, the relative tolerance.
    fn setup_experiment(&mut self, start_time: f64, tolerance: Option<f64>) -> Result<(), String>;
    /// fmi2ExitInitializationMode: the parameters are final; compute what depends on them.
    /// `model_exchange`: the importer integrates the states (otherwise the model does, in
    /// do_step).
    fn exit_initialization_mode(&mut self, model_exchange: bool) -> Result<(), String>;
    /// Current time [s].
    fn time(&self) -> f64;
    /// Advances to `t_end` (> time()). Must not allocate on the heap unless `events` is
    /// called, and then only for formatting.
    fn do_step(&mut self, t_end: f64, events: EventSink<'_>) -> Result<(), String>;

    /// fmi2GetDirectionalDerivative for one (unknown, known) pair: ∂unknown/∂known at the
    /// current point.
    fn partial_derivative(&mut self, unknown: u32, known: u32) -> Result<f64, String>;
    /// fmi2GetRealOutputDerivatives: the `order`-th time derivative of a Real output (CS).
    fn output_derivative(&mut self, vr: u32, order: i32) -> Result<f64, String>;

    // Model Exchange. The layer checks states and array lengths first.

    /// Number of continuous states (ModelStructure/Derivatives).
    const N_STATES: usize;
    /// numberOfEventIndicators.
    const N_EVENT_INDICATORS: usize;
    /// fmi2SetTime [s].
    fn set_time(&mut self, t: f64) -> Result<(), String>;
    /// fmi2SetContinuousStates (N_STATES values).
    fn set_continuous_states(&mut self, x: &[f64]) -> Result<(), String>;
    /// fmi2GetContinuousStates.
    fn continuous_states(&mut self, x: &mut [f64]) -> Result<(), String>;
    /// fmi2GetNominalsOfContinuousStates.
    fn nominals(&mut self, x: &mut [f64]) -> Result<(), String>;
    /// fmi2GetDerivatives.
    fn derivatives(&mut self, dx: &mut [f64]) -> Result<(), String>;
    /// fmi2GetEventIndicators (N_EVENT_INDICATORS values).
    fn event_indicators(&mut self, z: &mut [f64]) -> Result<(), String>;
    /// fmi2NewDiscreteStates: handle the event at the current time and state.
    fn event_update(&mut self, events: EventSink<'_>) -> Result<EventInfo, String>;
    /// fmi2CompletedIntegratorStep: an integrator step was accepted at the current point.
    /// Returns whether the model wants event mode.
    fn completed_integrator_step(&mut self) -> Result<bool, String>;

    /// Appends the complete model state.
    fn save(&self, w: &mut Writer);
    /// Reads a state written by [`Model::save`], validating every value.
    fn load(r: &mut Reader<'_>) -> Result<Self, ReadError>;
}
