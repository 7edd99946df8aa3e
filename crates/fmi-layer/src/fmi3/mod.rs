//! The generic FMI 3.0 layer: thin, and it names no model.
//!
//! - [`state`]: the standard's "Allowed Function Calls" as one table of masks.
//! - the shared [`Instance`](crate::fmi::instance::Instance) with this state machine.
//! - [`abi`]: the `extern "C"` functions, generic over the model, and the
//!   [`export_fmi3!`](crate::export_fmi3) macro that gives them their C names for one model.

#[allow(unsafe_code)]
pub mod abi;
mod export;
pub mod state;

use crate::fmi::call::CallError;
use crate::fmi::instance::{CallResult, Done};
use crate::fmi::model::{CoSimulation, Interface, Model};
use state::State;

/// An FMI 3.0 instance of model `M`.
pub type Instance<M> = crate::fmi::instance::Instance<M, state::Fmi3>;

/// Where an FMI 3.0 Co-Simulation step ended (fmi3DoStep's outputs).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StepEnd {
    /// An event lies in the step (at its end, if it returned early); only with eventModeUsed.
    pub event_handling_needed: bool,
    /// The step ended at that event, before its end; only with earlyReturnAllowed.
    pub early_return: bool,
    /// The FMU's time after the step \[s\].
    pub last_successful_time: f64,
    /// The model's simulation ended in the step, at `last_successful_time`
    /// ([`CoSimulation::terminated`]): the master is to call fmi3Terminate.
    pub terminate_simulation: bool,
}

impl<M: Model> Instance<M> {
    /// Whether this is a Co-Simulation instance with eventModeUsed.
    fn cs_event_mode(&self) -> bool {
        self.interface() == Interface::CoSimulation && self.cs_options.event_mode_used
    }

    /// fmi3ExitInitializationMode: Co-Simulation with eventModeUsed goes to Event Mode
    /// (section 4.2.1), as Model Exchange does.
    pub fn exit_initialization_mode3(&mut self) -> CallResult {
        self.exit_initialization_mode()?;
        if self.cs_event_mode() {
            self.state = State::EventMode;
        }
        Ok(Done::Ok)
    }

    /// fmi3EnterEventMode: Model Exchange's, and Co-Simulation's with eventModeUsed.
    pub fn enter_event_mode3(&mut self) -> CallResult {
        if self.interface() == Interface::CoSimulation && !self.cs_event_mode() {
            return Err(CallError::Call(
                "this Co-Simulation instance has no event mode (eventModeUsed = false)".into(),
            ));
        }
        self.state = State::EventMode;
        Ok(Done::Ok)
    }

    /// fmi3EnterStepMode.
    pub fn enter_step_mode(&mut self) -> CallResult {
        self.state = State::StepMode;
        Ok(Done::Ok)
    }
}

impl<M: CoSimulation> Instance<M> {
    /// fmi3DoStep: with eventModeUsed, whether the model passes an event in the step (one
    /// its `CoSimulation::next_event` names) and, with earlyReturnAllowed, the step ends at
    /// the first one, exactly. An event is one after the model's own time, however close
    /// (an event at that time, where a step returned early, is behind); the slack for
    /// rounding is only for accepting the master's communication point.
    pub fn do_step3(&mut self, t: f64, h: f64) -> Result<StepEnd, CallError> {
        // the step the master passed is checked before an early end shortens it
        let t_end = self.check_step(t, h)?;
        let opts = self.cs_options;
        let event = if opts.event_mode_used {
            self.model.next_event(self.model.time(), t_end)
        } else {
            None
        };
        let early = event.filter(|te| opts.early_return_allowed && *te < t_end);
        self.step_to(early.unwrap_or(t_end))?;
        let end = self.model.time();
        let terminated = self.model.terminated();
        // a simulation that ends inside the step returns early where the master allows it;
        // without, the step is the master's and lastSuccessfulTime says where it ended
        let ended_early = terminated && end < t_end && opts.early_return_allowed;
        Ok(StepEnd {
            event_handling_needed: event.is_some_and(|te| te <= end),
            early_return: early.is_some() || ended_early,
            last_successful_time: end,
            terminate_simulation: terminated,
        })
    }
}
