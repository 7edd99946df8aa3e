//! What a model provides to the generic FMI layers. The layers check states, value
//! references, types, settability and array lengths before they call any of these, so a
//! model only answers for values it owns and validates their ranges.
//!
//! [`Model`] is what every model implements; [`CoSimulation`] and [`ModelExchange`] are the
//! interfaces a model may add. A model that lacks one writes nothing for it: the export
//! macro is told which interfaces it has and the layer refuses the others. Nothing here
//! is specific to FMI 2.0, so that an FMI 3.0 layer can drive the same models.

use super::bytes::{ReadError, Reader, Writer};
pub use super::error::{Error, Reason};
use super::vars::{Description, VarType};
use std::fmt;

/// What kind of thing a model reports through an [`EventSink`].
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Report {
    /// An event it passed (logged with status OK in logEvents).
    Event,
    /// The computation goes on, but outside the range the model is validated for (logged
    /// with status Warning in logStatusWarning; never an error).
    Warning,
}

/// Something the model reports while it computes (only formatted if its category is on).
pub type EventSink<'a> = &'a mut dyn FnMut(Report, fmt::Arguments<'_>);

/// What an event update reports (FMI 2.0 fmi2EventInfo).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct EventInfo {
    pub new_discrete_states_needed: bool,
    pub terminate_simulation: bool,
    pub nominals_of_continuous_states_changed: bool,
    pub values_of_continuous_states_changed: bool,
    /// The next time event, if any \[s\].
    pub next_event_time: Option<f64>,
}

/// The interface an instance runs as.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[repr(u32)]
pub enum Interface {
    ModelExchange = 0,
    CoSimulation = 1,
}

/// What every model provides.
pub trait Model: Clone + Sized + 'static {
    /// The model's modelDescription.xml, as build.rs generated it.
    const DESCRIPTION: &'static Description;

    /// A model with every start value.
    fn new() -> Self;

    /// Value of a Real variable.
    fn get_real(&mut self, vr: u32) -> Result<f64, Error>;
    /// Values of Real variables (checked Real and not the independent variable); a model may
    /// answer a batch faster than one by one.
    fn get_reals(&mut self, vrs: &[u32], values: &mut [f64]) -> Result<(), Error> {
        for (vr, out) in vrs.iter().zip(values.iter_mut()) {
            *out = self.get_real(*vr)?;
        }
        Ok(())
    }
    /// The values of `vrs` if the model has them all at hand (a master's reads after a
    /// step: the outputs a step left ready, or those of the current instant), read without
    /// the layer's lookup: true if it wrote every one. It answers only for Real variables
    /// of its own, never for the independent variable; the layer still checks that the
    /// values are finite.
    #[inline]
    fn cached_reals(&self, vrs: &[u32], values: &mut [f64]) -> bool {
        let _ = (vrs, values);
        false
    }
    /// Value of an Integer or Enumeration variable.
    fn get_integer(&mut self, vr: u32) -> Result<i32, Error>;
    /// Value of a Boolean variable.
    fn get_boolean(&mut self, vr: u32) -> Result<bool, Error>;
    /// Sets a Real variable; rejects out-of-range values without changing anything.
    fn set_real(&mut self, vr: u32, value: f64) -> Result<(), Error>;
    /// Sets an Integer or Enumeration variable.
    fn set_integer(&mut self, vr: u32, value: i32) -> Result<(), Error>;
    /// Sets a Boolean variable.
    fn set_boolean(&mut self, vr: u32, value: bool) -> Result<(), Error>;

    /// The experiment: start time and, if given, the relative tolerance.
    fn setup_experiment(&mut self, start_time: f64, tolerance: Option<f64>) -> Result<(), Error>;
    /// End of initialization: the parameters are final; compute what depends on them for
    /// the interface the instance runs as (and report, for example, parameters outside
    /// the model's validated range).
    fn exit_initialization_mode(
        &mut self,
        interface: Interface,
        events: EventSink<'_>,
    ) -> Result<(), Error>;
    /// Co-Simulation's Event Mode (FMI 3.0's fmi3UpdateDiscreteStates): takes the discrete
    /// inputs set at the current instant, so that a pulse set there and reset before Step
    /// Mode is seen, as Model Exchange's event update sees it. The default: a model without
    /// discrete inputs has nothing to take.
    fn commit_instant(&mut self, events: EventSink<'_>) -> Result<(), Error> {
        let _ = events;
        Ok(())
    }
    /// Current time \[s\].
    fn time(&self) -> f64;
    /// The interface initialization was completed for, or None before that.
    fn initialized(&self) -> Option<Interface>;

    /// One partial derivative ∂unknown/∂known at the current point (directional and
    /// adjoint derivatives are built from these).
    fn partial_derivative(&mut self, unknown: u32, known: u32) -> Result<f64, Error> {
        let _ = (unknown, known);
        Err(Error::Unsupported(
            "this model provides no partial derivatives",
        ))
    }

    /// Appends the complete model state.
    fn save(&self, w: &mut Writer);
    /// Reads a state written by [`Model::save`]. Untrusted input: every value and every
    /// relation between values is checked, and what can be derived is derived again, so the
    /// result is a model some run could have reached, or an error.
    fn load(r: &mut Reader<'_>, interface: Interface) -> Result<Self, ReadError>;
}

/// A model that integrates itself between communication points.
pub trait CoSimulation: Model {
    /// Advances to `t_end` (> time()). Must not allocate on the heap unless `events` is
    /// called, and then only for formatting.
    fn do_step(&mut self, t_end: f64, events: EventSink<'_>) -> Result<(), Error>;
    /// The `order`-th time derivative of a Real output at the current time.
    fn output_derivative(&mut self, vr: u32, order: i32) -> Result<f64, Error> {
        let _ = (vr, order);
        Err(Error::Unsupported(
            "this model provides no output derivatives",
        ))
    }
    /// Sets the `order`-th time derivative of a Real input, held over the next step.
    fn set_input_derivative(&mut self, vr: u32, order: i32, value: f64) -> Result<(), Error> {
        let _ = (order, value);
        Err(Error::NotOne(vr, "an input that can be interpolated"))
    }
    /// The first instant `te` with `after < te <= t_end` \[s\] at which the model passes
    /// an event a master may want to handle (FMI 3.0 Co-Simulation's event mode), with the
    /// inputs held from the current time; None: there is none. (No default: a model says
    /// what its events are, or that it has none.)
    fn next_event(&mut self, after: f64, t_end: f64) -> Option<f64>;
    /// Whether the model's simulation has ended (a descent's touchdown): the step that got
    /// there stopped at that instant, its time, and no step goes further. FMI 2.0's layer
    /// then answers that step with fmi2Discard and fmi2Terminated; FMI 3.0's with
    /// terminateSimulation. The default: a model that runs for ever.
    fn terminated(&self) -> bool {
        false
    }
}

/// A model whose continuous states the importer integrates.
pub trait ModelExchange: Model {
    /// Sets the time \[s\].
    fn set_time(&mut self, t: f64) -> Result<(), Error>;
    /// Sets the continuous states (`DESCRIPTION.n_states` finite values).
    fn set_continuous_states(&mut self, x: &[f64]) -> Result<(), Error>;
    /// The continuous states.
    fn continuous_states(&mut self, x: &mut [f64]) -> Result<(), Error>;
    /// The states' nominal values.
    fn nominals(&mut self, x: &mut [f64]) -> Result<(), Error>;
    /// The states' time derivatives.
    fn derivatives(&mut self, dx: &mut [f64]) -> Result<(), Error>;
    /// The event indicators (`DESCRIPTION.n_event_indicators` values).
    fn event_indicators(&mut self, z: &mut [f64]) -> Result<(), Error>;
    /// Handles the event at the current time and state.
    fn event_update(&mut self, events: EventSink<'_>) -> Result<EventInfo, Error>;
    /// An integrator step was accepted at the current point. Returns whether the model
    /// wants event mode.
    fn completed_integrator_step(&mut self, events: EventSink<'_>) -> Result<bool, Error>;
}

/// The variable of base type `ty` with value reference `vr` of model `M`.
#[inline]
pub fn lookup<M: Model>(ty: VarType, vr: u32) -> Option<&'static super::vars::VarInfo> {
    (M::DESCRIPTION.lookup)(ty, vr)
}

/// A Real of a serialized state for model `M`: within the XML's min and max, as
/// fmi2SetReal requires, then set (and validated) by the model.
pub fn load_real<M: Model>(m: &mut M, vr: u32, v: f64) -> Result<(), ReadError> {
    match lookup::<M>(VarType::Real, vr) {
        Some(var) if var.in_range(v) => Ok(m.set_real(vr, v)?),
        Some(var) => Err(ReadError::Value(format!(
            "{} = {v}, outside its range",
            var.name
        ))),
        None => Err(ReadError::Value(format!(
            "value reference {vr}, which is not a Real"
        ))),
    }
}

/// Test support for every model: sets each parameter and input of `M` to a valid value
/// other than its start value and reads it back (Reals also through `get_reals`); panics
/// at the first that does not. For a model's own tests, never called by the layer.
pub fn check_read_back<M: Model>() {
    use super::vars::Causality;
    let mut m = M::new();
    let settable =
        |v: &&super::vars::VarInfo| matches!(v.causality, Causality::Parameter | Causality::Input);
    for v in M::DESCRIPTION.variables.iter().filter(settable) {
        let r = v.vr;
        match v.ty {
            VarType::Real => {
                // a quarter above the start value (0.125 for a zero start) is valid for all
                let start: f64 = v.start.parse().unwrap();
                let x = if start == 0.0 { 0.125 } else { 1.25 * start };
                m.set_real(r, x).unwrap();
                assert_eq!(m.get_real(r), Ok(x), "{}", v.name);
                let mut one = [f64::NAN];
                m.get_reals(&[r], &mut one).unwrap();
                assert_eq!(one, [x], "{}", v.name);
            }
            VarType::Boolean => {
                let x = v.start != "true";
                m.set_boolean(r, x).unwrap();
                assert_eq!(m.get_boolean(r), Ok(x), "{}", v.name);
            }
            VarType::Integer => {
                m.set_integer(r, 7).unwrap();
                assert_eq!(m.get_integer(r), Ok(7), "{}", v.name);
            }
            VarType::String => unreachable!("{}", v.name),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::{Error, Reason, VarType};

    #[test]
    fn each_error_says_what_is_wrong() {
        let says = [
            (
                Error::NoValue(VarType::Real, 7),
                "Real value reference 7 has no value",
            ),
            (
                Error::NotSettable(VarType::Boolean, 3),
                "Boolean value reference 3 is not settable",
            ),
            (
                Error::Phase("not in Model Exchange"),
                "not in Model Exchange",
            ),
            (
                Error::invalid(Reason::text("m = -1 must be > 0")),
                "m = -1 must be > 0",
            ),
            (
                Error::physics(Reason::text("too many steps")),
                "too many steps",
            ),
            (
                Error::NotOne(4, "a Real input"),
                "value reference 4 is not a Real input",
            ),
            (
                Error::Order(3, 2),
                "order 3 is not provided: the orders are 1 to 2 (maxOutputDerivativeOrder)",
            ),
            (
                Error::NotFinite("time", f64::NAN),
                "time = NaN must be finite",
            ),
            (
                Error::Unsupported("no partial derivatives"),
                "no partial derivatives",
            ),
        ];
        for (e, want) in says {
            assert_eq!(String::from(e.clone()), want, "{e:?}");
        }
    }

    /// The model's own error is kept with its type, and two reasons that say the same are
    /// equal whatever their types.
    #[test]
    fn a_reason_keeps_the_error_and_its_type() {
        use std::error::Error as _;
        let e = Error::physics(std::fmt::Error);
        let source = e.source().expect("the physics' error is the source");
        assert!(source.downcast_ref::<std::fmt::Error>().is_some());
        let Error::Physics(why) = &e else {
            unreachable!()
        };
        assert!(why.downcast_ref::<std::fmt::Error>().is_some());
        assert_eq!(e, Error::physics(Reason::text(std::fmt::Error.to_string())));
        assert_ne!(e, Error::invalid(Reason::text("other")));
        assert!(Error::Phase("x").source().is_none());
    }

    #[test]
    fn the_defaults_refuse_what_a_model_does_not_provide() {
        use super::{CoSimulation, Model};
        let mut m = crate::stub::CsStub::new();
        let no = |what| Err(Error::Unsupported(what));
        assert_eq!(
            m.partial_derivative(1, 2),
            no("this model provides no partial derivatives")
        );
        assert_eq!(
            m.output_derivative(1, 1),
            no("this model provides no output derivatives")
        );
        assert_eq!(
            m.set_input_derivative(7, 1, 0.5),
            Err(Error::NotOne(7, "an input that can be interpolated"))
        );
    }
}
