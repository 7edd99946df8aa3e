//! What an instance does in Model Exchange: the importer's time and states, the model's
//! derivatives and event indicators (checked finite), event updates.

use super::types::{Instance, Version};
use crate::fmi::call::{CallError, CallResult, Done};
use crate::fmi::model::{Error, EventInfo, ModelExchange};

impl<M: ModelExchange, V: Version> Instance<M, V> {
    /// fmi2SetTime: never before the last accepted point (the start time, a completed
    /// integrator step, an event, or the time of a restored state). An integrator that
    /// rejects a step sets an earlier time than its last attempt, never an earlier one.
    pub fn set_time(&mut self, t: f64) -> CallResult {
        if !t.is_finite() {
            return Err(CallError::Argument(format!("time = {t} must be finite")));
        }
        let floor = self.me_floor.unwrap_or_else(|| self.model.time());
        if t < floor {
            return Err(CallError::Argument(format!(
                "time = {t} is before {floor}, the last accepted point (start time, \
                 completed integrator step, event or restored state)"
            )));
        }
        self.model.set_time(t)?;
        self.me_floor = Some(floor);
        Ok(Done::Ok)
    }

    /// The current point is accepted: the importer's time may not go before it.
    fn accept(&mut self) {
        self.me_floor = Some(self.model.time());
    }

    fn check_nx(n: usize, want: usize, what: &str) -> Result<(), CallError> {
        if n == want {
            Ok(())
        } else {
            Err(CallError::Argument(format!(
                "{what}: {n} elements given, the model has {want}"
            )))
        }
    }

    /// fmi2SetContinuousStates.
    pub fn set_continuous_states(&mut self, x: &[f64]) -> CallResult {
        Self::check_nx(x.len(), M::DESCRIPTION.n_states, "nx")?;
        if let Some(v) = x.iter().find(|v| !v.is_finite()) {
            return Err(CallError::Argument(format!(
                "continuous state value {v} must be finite"
            )));
        }
        self.model.set_continuous_states(x)?;
        Ok(Done::Ok)
    }

    /// A model answer of `n` values, checked finite.
    fn states_out(
        &mut self,
        x: &mut [f64],
        n: usize,
        what: &str,
        f: fn(&mut M, &mut [f64]) -> Result<(), Error>,
    ) -> CallResult {
        Self::check_nx(x.len(), n, what)?;
        f(&mut self.model, x)?;
        match x.iter().position(|v| !v.is_finite()) {
            None => Ok(Done::Ok),
            Some(i) => Err(CallError::Argument(format!(
                "{what}: element {i} is {} (not finite)",
                x[i]
            ))),
        }
    }

    /// fmi2GetContinuousStates.
    pub fn continuous_states(&mut self, x: &mut [f64]) -> CallResult {
        self.states_out(x, M::DESCRIPTION.n_states, "nx", M::continuous_states)
    }

    /// fmi2GetNominalsOfContinuousStates.
    pub fn nominals(&mut self, x: &mut [f64]) -> CallResult {
        self.states_out(x, M::DESCRIPTION.n_states, "nx", M::nominals)
    }

    /// fmi2GetDerivatives.
    pub fn derivatives(&mut self, dx: &mut [f64]) -> CallResult {
        self.states_out(dx, M::DESCRIPTION.n_states, "nx", M::derivatives)
    }

    /// fmi2GetEventIndicators.
    pub fn event_indicators(&mut self, z: &mut [f64]) -> CallResult {
        self.states_out(
            z,
            M::DESCRIPTION.n_event_indicators,
            "ni",
            M::event_indicators,
        )
    }

    /// fmi2EnterEventMode.
    pub fn enter_event_mode(&mut self) -> CallResult {
        self.state = V::EVENT_MODE;
        Ok(Done::Ok)
    }

    /// fmi2EnterContinuousTimeMode.
    pub fn enter_continuous_time_mode(&mut self) -> CallResult {
        self.state = V::CONTINUOUS_TIME_MODE;
        Ok(Done::Ok)
    }

    /// fmi2NewDiscreteStates.
    pub fn new_discrete_states(&mut self) -> Result<EventInfo, CallError> {
        let info = self.with_events(|model, sink| model.event_update(sink))?;
        self.accept();
        Ok(info)
    }

    /// fmi2CompletedIntegratorStep: (enterEventMode, terminateSimulation).
    pub fn completed_integrator_step(&mut self) -> Result<(bool, bool), CallError> {
        let enter = self.with_events(|model, sink| model.completed_integrator_step(sink))?;
        self.accept();
        Ok((enter, false))
    }
}
