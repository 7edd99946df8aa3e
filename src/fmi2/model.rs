//! What a model must provide to the generic FMI 2.0 layer. The layer checks states, value
//! references, types and settability before it calls any of these, so a model only answers
//! for values it owns and validates their ranges.

use super::bytes::{ReadError, Reader, Writer};
use super::vars::{self, VarInfo, VarType};
use std::fmt;

/// Something the model reports while it computes (only formatted if the category is on).
pub type EventSink<'a> = &'a mut dyn FnMut(fmt::Arguments<'_>);

/// A model behind the FMI 2.0 Co-Simulation interface.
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
    fn exit_initialization_mode(&mut self) -> Result<(), String>;
    /// Current time [s].
    fn time(&self) -> f64;
    /// Advances to `t_end` (> time()). Must not allocate on the heap unless `events` is
    /// called, and then only for formatting.
    fn do_step(&mut self, t_end: f64, events: EventSink<'_>) -> Result<(), String>;

    /// Appends the complete model state.
    fn save(&self, w: &mut Writer);
    /// Reads a state written by [`Model::save`], validating every value.
    fn load(r: &mut Reader<'_>) -> Result<Self, ReadError>;
}
