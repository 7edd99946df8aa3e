//! The FMI 2.0 instance: the shared [`Instance`](crate::fmi::instance::Instance) with FMI
//! 2.0's state machine, and what only FMI 2.0 has (the status functions).

use super::state::Fmi2;
pub use crate::fmi::instance::{CallError, CallResult, Done, Handle, LogFn, Snapshot, Status};
use crate::fmi::model::CoSimulation;

/// An FMI 2.0 instance of model `M`.
pub type Instance<M> = crate::fmi::instance::Instance<M, Fmi2>;

/// fmi2StatusKind, the argument of the fmi2Get*Status functions.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum StatusKind {
    DoStepStatus,
    PendingStatus,
    LastSuccessfulTime,
    Terminated,
}

impl StatusKind {
    /// The C value (fmi2DoStepStatus = 0, ...), or None for an unknown kind.
    pub fn from_c(kind: i32) -> Option<StatusKind> {
        [
            StatusKind::DoStepStatus,
            StatusKind::PendingStatus,
            StatusKind::LastSuccessfulTime,
            StatusKind::Terminated,
        ]
        .get(usize::try_from(kind).ok()?)
        .copied()
    }
}

impl<M: CoSimulation> Instance<M> {
    /// fmi2DoStep: [`crate::fmi::instance::Instance::do_step`]; a step that ends the model's
    /// simulation (it stopped at that instant, [`CoSimulation::terminated`]) returns
    /// fmi2Discard and leaves the instance in StepFailed, where fmi2Terminated is true and
    /// fmi2LastSuccessfulTime is the end (FMI 2.0 section 4.2.3).
    pub fn do_step2(&mut self, t: f64, h: f64) -> CallResult {
        let done = self.do_step(t, h)?;
        if self.model.terminated() {
            self.state = super::state::State::StepFailed;
            return Ok(Done::Discard);
        }
        Ok(done)
    }

    /// fmi2GetRealStatus: only fmi2LastSuccessfulTime is available.
    pub fn get_real_status(&self, kind: i32) -> Result<(Done, f64), CallError> {
        match StatusKind::from_c(kind) {
            Some(StatusKind::LastSuccessfulTime) => Ok((Done::Ok, self.model.time())),
            Some(_) => Ok((Done::Discard, 0.0)),
            None => Err(CallError::Argument(format!(
                "unknown fmi2StatusKind {kind}"
            ))),
        }
    }

    /// fmi2GetBooleanStatus: only fmi2Terminated is available: true once the model's
    /// simulation has ended.
    pub fn get_boolean_status(&self, kind: i32) -> Result<(Done, bool), CallError> {
        match StatusKind::from_c(kind) {
            Some(StatusKind::Terminated) => Ok((Done::Ok, self.model.terminated())),
            Some(_) => Ok((Done::Discard, false)),
            None => Err(CallError::Argument(format!(
                "unknown fmi2StatusKind {kind}"
            ))),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::super::state::{Fmi2, State};
    use super::*;
    use crate::fmi::instance::Version;
    use crate::fmi::model::{Interface, Model};
    use crate::fmi::vars::{Causality, Initial, VarInfo, VarType, Variability};
    use crate::stub::Stub;

    /// An instance of `M` initialized for an experiment from `start` \[s\] to `stop`.
    fn running<M: Model>(kind: Interface, start: f64, stop: Option<f64>) -> Instance<M> {
        let mut i = Instance::new(kind, Box::new(|_, _, _| {}), false);
        i.setup_experiment(None, start, stop).unwrap();
        i.enter_initialization_mode().unwrap();
        i.exit_initialization_mode().unwrap();
        i
    }

    /// A Real variable of the given kind, for the layer's own rules.
    fn var(causality: Causality, variability: Variability, initial: Initial) -> VarInfo {
        VarInfo {
            name: "x",
            vr: 0,
            ty: VarType::Real,
            causality,
            variability,
            initial,
            declared_type: None,
            unit: "",
            start: "",
            min: f64::NEG_INFINITY,
            max: f64::INFINITY,
            description: "",
            settable_fmi2: crate::fmi2::state::settable_in(causality, variability, initial),
            settable_fmi3: crate::fmi3::state::settable_in(causality, variability, initial),
        }
    }

    #[test]
    fn what_may_be_set_in_each_state_is_the_standards_rule() {
        use Causality as C;
        use Variability as V;
        // FMI 2.0 section 4.2.4 (CS) and 3.2.3 (ME), one variable of each kind a model may
        // declare, written out case by case
        let fixed = var(C::Parameter, V::Fixed, Initial::Exact);
        let tunable = var(C::Parameter, V::Tunable, Initial::Exact);
        let calculated = var(C::CalculatedParameter, V::Fixed, Initial::Calculated);
        let input = var(C::Input, V::Continuous, Initial::None);
        let discrete_input = var(C::Input, V::Discrete, Initial::None);
        let output = var(C::Output, V::Continuous, Initial::Calculated);
        let state = var(C::Local, V::Continuous, Initial::Approx);
        let exact_output = var(C::Output, V::Discrete, Initial::Exact);
        let constant = var(C::Output, V::Constant, Initial::Exact);
        let kinds = [
            fixed,
            tunable,
            calculated,
            input,
            discrete_input,
            output,
            state,
            exact_output,
            constant,
        ];
        let yes = |vs: &[VarInfo]| kinds.map(|k| vs.contains(&k));
        let during_steps = yes(&[tunable, input, discrete_input]);
        for (st, want) in [
            (
                State::Instantiated,
                yes(&[fixed, tunable, input, discrete_input, state, exact_output]),
            ),
            (
                State::InitializationMode,
                yes(&[fixed, tunable, input, discrete_input, exact_output]),
            ),
            (State::EventMode, during_steps),
            (State::StepComplete, during_steps),
            (State::ContinuousTimeMode, yes(&[input])),
            (State::Terminated, yes(&[])),
            (State::Error, yes(&[])),
            (State::StepInProgress, yes(&[])),
        ] {
            let mut i = running::<Stub>(Interface::CoSimulation, 0.0, None);
            i.state = st;
            assert_eq!(kinds.map(|k| i.settable(&k)), want, "{st:?}");
            for k in kinds.iter().filter(|k| !i.settable(k)) {
                let e = i.check_settable(k).unwrap_err();
                let want = format!("cannot be set in state {st:?}");
                assert!(
                    matches!(&e, CallError::Variable(m) if m.contains(&want)),
                    "{e:?}"
                );
            }
        }
    }

    #[test]
    fn a_serialized_state_must_be_one_a_run_can_reach() {
        use Interface::{CoSimulation as Cs, ModelExchange as Me};
        // (interface, instance state, the model initialized for) that a run reaches:
        // before initialization nothing is initialized; afterwards the model is initialized
        // for the instance's own interface; Error can come before or after; StepFailed
        // follows the step that ended a model's simulation; this layer never leaves a doStep
        // pending and never reaches Fatal
        let reachable = [
            (Cs, State::Instantiated, None),
            (Cs, State::InitializationMode, None),
            (Cs, State::StepComplete, Some(Cs)),
            (Cs, State::StepFailed, Some(Cs)),
            (Cs, State::Terminated, Some(Cs)),
            (Cs, State::Error, None),
            (Cs, State::Error, Some(Cs)),
            (Me, State::Instantiated, None),
            (Me, State::InitializationMode, None),
            (Me, State::EventMode, Some(Me)),
            (Me, State::ContinuousTimeMode, Some(Me)),
            (Me, State::Terminated, Some(Me)),
            (Me, State::Error, None),
            (Me, State::Error, Some(Me)),
        ];
        for kind in [Cs, Me] {
            for st in State::ALL {
                for init in [None, Some(Cs), Some(Me)] {
                    let want = reachable.contains(&(kind, st, init));
                    let got = Fmi2::consistent(st, kind, init);
                    assert_eq!(got, want, "{kind:?} {st:?} {init:?}");
                }
            }
        }
    }
}
