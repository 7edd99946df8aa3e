//! The FMI 2.0 instance: the shared [`Instance`](crate::fmi::instance::Instance) with FMI
//! 2.0's state machine, and what only FMI 2.0 has (the status functions).

use super::state::Fmi2;
pub use crate::fmi::instance::{CallResult, Done, Handle, LogFn, Snapshot, Status};
use crate::fmi::model::Model;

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

impl<M: Model> Instance<M> {
    /// fmi2GetRealStatus: only fmi2LastSuccessfulTime is available.
    pub fn get_real_status(&self, kind: i32) -> Result<(Done, f64), String> {
        match StatusKind::from_c(kind) {
            Some(StatusKind::LastSuccessfulTime) => Ok((Done::Ok, self.model.time())),
            Some(_) => Ok((Done::Discard, 0.0)),
            None => Err(format!("unknown fmi2StatusKind {kind}")),
        }
    }

    /// fmi2GetBooleanStatus: only fmi2Terminated is available; never true.
    pub fn get_boolean_status(&self, kind: i32) -> Result<(Done, bool), String> {
        match StatusKind::from_c(kind) {
            Some(StatusKind::Terminated) => Ok((Done::Ok, false)),
            Some(_) => Ok((Done::Discard, false)),
            None => Err(format!("unknown fmi2StatusKind {kind}")),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::super::state::{Func, State};
    use super::*;
    use crate::fmi::instance::Version;
    use crate::fmi::model::Interface;
    use crate::fmi::vars::{Causality, Initial, LogCategory, VarInfo, VarType, Variability};
    use crate::model::ParachuteModel;

    /// An instance of `M` with a silent logger, not initialized.
    fn fresh<M: Model>(kind: Interface) -> Instance<M> {
        Instance::new(kind, Box::new(|_, _, _| {}), false)
    }

    /// An instance of `M` initialized for an experiment from `start` \[s\] to `stop`.
    fn running<M: Model>(kind: Interface, start: f64, stop: Option<f64>) -> Instance<M> {
        let mut i = fresh(kind);
        i.setup_experiment(None, start, stop).unwrap();
        i.enter_initialization_mode().unwrap();
        i.exit_initialization_mode().unwrap();
        i
    }

    /// A Co-Simulation instance of the default parachute from `start` \[s\], stop time
    /// `stop`, in StepComplete.
    fn cs(start: f64, stop: Option<f64>) -> Instance<ParachuteModel> {
        running(Interface::CoSimulation, start, stop)
    }

    #[test]
    fn a_communication_point_may_differ_from_the_fmus_time_by_rounding_only() {
        // the slack is 1000 ulps of the larger magnitude: 1000 * 2^-52 * 100 = 2.2e-11 at
        // t = 100 s; 1e-12 is well inside it, 1e-9 well outside, and at t = 100 s the slack
        // of a relative rule is 100 times what an absolute 1000 ulps of 1.0 would give
        for (start, off, ok) in [
            (100.0, 1e-12, true),
            (100.0, -1e-12, true),
            (100.0, 1e-9, false),
            (0.0, 1e-14, true),
            (0.0, 1e-9, false),
        ] {
            let mut i = cs(start, None);
            let got = i.do_step(start + off, 0.5);
            assert_eq!(got.is_ok(), ok, "start {start}, off {off}: {got:?}");
        }
    }

    #[test]
    fn a_step_may_pass_the_stop_time_by_rounding_only() {
        for (h, ok) in [(1.0 + 1e-13, true), (1.0 + 1e-9, false), (0.5, true)] {
            let mut i = cs(100.0, Some(101.0));
            let got = i.do_step(100.0, h);
            assert_eq!(got.is_ok(), ok, "h {h}: {got:?}");
        }
        // a step of h ends at t + h
        let mut i = cs(100.0, Some(101.0));
        i.do_step(100.0, 0.25).unwrap();
        assert_eq!(i.model.time(), 100.25);
        assert!(i.do_step(100.25, 0.75).is_ok());
    }

    #[test]
    fn the_experiment_is_checked_before_the_model_sees_it() {
        let i = || fresh::<ParachuteModel>(Interface::CoSimulation);
        for (tol, start, stop, words) in [
            (Some(0.0), 0.0, None, "tolerance"),
            (Some(-1e-6), 0.0, None, "tolerance"),
            (Some(f64::NAN), 0.0, None, "tolerance"),
            (Some(f64::INFINITY), 0.0, None, "tolerance"),
            (None, f64::NAN, None, "startTime"),
            (None, 1.0, Some(0.5), "stopTime"),
            (None, 0.0, Some(f64::INFINITY), "stopTime"),
        ] {
            let e = i().setup_experiment(tol, start, stop).unwrap_err();
            assert!(e.contains(words), "{tol:?} {start} {stop:?}: {e}");
        }
        // the smallest tolerance and a stop time equal to the start time are accepted
        let mut ok = i();
        assert!(ok
            .setup_experiment(Some(f64::MIN_POSITIVE), 2.0, Some(2.0))
            .is_ok());
        assert_eq!(ok.stop_time, Some(2.0));
    }

    #[test]
    fn the_status_functions_answer_what_they_have() {
        let mut i = cs(3.0, None);
        i.do_step(3.0, 0.5).unwrap();
        for (kind, want) in [
            (0, (Done::Discard, 0.0)),
            (1, (Done::Discard, 0.0)),
            (2, (Done::Ok, 3.5)),
            (3, (Done::Discard, 0.0)),
        ] {
            assert_eq!(i.get_real_status(kind), Ok(want), "kind {kind}");
        }
        for (kind, want) in [
            (0, (Done::Discard, false)),
            (2, (Done::Discard, false)),
            (3, (Done::Ok, false)),
        ] {
            assert_eq!(i.get_boolean_status(kind), Ok(want), "kind {kind}");
        }
        for kind in [-1, 4] {
            assert!(i.get_real_status(kind).is_err());
            assert!(i.get_boolean_status(kind).is_err());
        }
        assert_eq!(Status::from(Done::Discard), Status::Discard);
        assert_eq!(Status::from(Done::Ok), Status::Ok);
    }

    /// What an instance logged: (status, category, message).
    type Logged = std::rc::Rc<std::cell::RefCell<Vec<(Status, String, String)>>>;

    /// A Co-Simulation instance of the default parachute, instantiated with logging off,
    /// whose log lands in the returned list.
    fn logging() -> (Instance<ParachuteModel>, Logged) {
        let logged = Logged::default();
        let sink = logged.clone();
        let log: LogFn = Box::new(move |s, c, m| sink.borrow_mut().push((s, c.into(), m.into())));
        (Instance::new(Interface::CoSimulation, log, false), logged)
    }

    /// The categories logged since the last call, emptied.
    fn categories(logged: &Logged) -> Vec<String> {
        logged.borrow_mut().drain(..).map(|(_, c, _)| c).collect()
    }

    #[test]
    fn each_category_logs_only_while_it_is_switched_on() {
        let (mut i, logged) = logging();
        let setup = i.call(Func::SetupExperiment, |i| {
            i.setup_experiment(None, 0.0, None)
        });
        assert_eq!(setup, Status::Ok);
        assert!(categories(&logged).is_empty(), "logging off");
        // one category on: it logs, the others stay off although logging is now on
        i.set_debug_logging(true, &["logCalls"]).unwrap();
        assert_eq!(
            i.call(Func::EnterInitializationMode, |i| i
                .enter_initialization_mode()),
            Status::Ok
        );
        assert_eq!(categories(&logged), ["logCalls"]);
        i.exit_initialization_mode().unwrap();
        let t_f = i.model.get_real(crate::model_description::vr::t_f).unwrap();
        i.do_step(0.0, 2.0 * t_f).unwrap();
        assert!(
            categories(&logged).is_empty(),
            "logEvents is off: {:?}",
            logged
        );
        // switched off again while logging stays on
        i.set_debug_logging(false, &["logCalls"]).unwrap();
        assert_eq!(i.call(Func::GetReal, |_| Ok(Done::Ok)), Status::Ok);
        assert!(categories(&logged).is_empty());
        i.set_debug_logging(true, &["logEvents"]).unwrap();
        i.do_step(2.0 * t_f, 100.0).unwrap();
        assert_eq!(categories(&logged), ["logEvents"], "the steady instant");
        // errors are logged in any case, and move the instance to Error
        i.set_debug_logging(false, &[]).unwrap();
        assert_eq!(i.call(Func::DoStep, |_| Err("no".into())), Status::Error);
        let error = (
            Status::Error,
            String::from("logStatusError"),
            String::from("fmi2DoStep: no"),
        );
        assert_eq!(*logged.borrow(), [error]);
        assert_eq!(i.state(), State::Error);
        // every category at once, and an undeclared one refused
        i.set_debug_logging(true, &[]).unwrap();
        assert!(i.category_on(LogCategory::Events) && i.category_on(LogCategory::Calls));
        let e = i.set_debug_logging(true, &["logNothing"]).unwrap_err();
        assert!(e.contains("logNothing") && e.contains("logCalls"), "{e}");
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
            let mut i = cs(0.0, None);
            i.state = st;
            assert_eq!(kinds.map(|k| i.settable(&k)), want, "{st:?}");
            for k in kinds.iter().filter(|k| !i.settable(k)) {
                let e = i.check_settable(k).unwrap_err();
                assert!(e.contains(&format!("cannot be set in state {st:?}")), "{e}");
            }
        }
    }

    #[test]
    fn a_value_that_is_not_finite_is_named_and_refused() {
        // within the description's ranges (|v| <= 1e4 m/s, rho <= 100 kg/m3) the force is
        // finite; the layer's last check is reached here with a density set below the
        // layer's range check, in the model itself
        use crate::force_description::vr as f;
        use crate::force_model::ParachuteForceModel;
        let mut i = running::<ParachuteForceModel>(Interface::CoSimulation, 0.0, None);
        i.do_step(0.0, 1.0).unwrap();
        i.model.set_real(f::rho, 1e306).unwrap();
        i.model.set_real(f::v_y, 50.0).unwrap();
        let mut out = [0.0; 3];
        let e = i.get_real(&[f::v_x, f::F_y, f::F_D], &mut out).unwrap_err();
        let want = "F_y = -inf is not finite (the parameters are outside the model's range)";
        assert_eq!(e, want);
    }

    #[test]
    fn the_directional_derivative_is_linear_in_the_seed() {
        use crate::model_description::vr as p;
        let mut i = running::<ParachuteModel>(Interface::ModelExchange, 0.0, None);
        // after filling, where the drag pulls (at t = 0 the drag area is 0)
        i.set_time(1.0).unwrap();
        i.set_continuous_states(&[60.0, 70.0]).unwrap();
        let (unknowns, knowns) = ([p::der_V, p::F_D], [p::V, p::x]);
        let mut unit = [[0.0; 2]; 2];
        for (j, col) in unit.iter_mut().enumerate() {
            let mut seed = [0.0; 2];
            seed[j] = 1.0;
            i.directional_derivative(&unknowns, &knowns, &seed, col)
                .unwrap();
        }
        let mut both = [0.0; 2];
        i.directional_derivative(&unknowns, &knowns, &[2.0, -3.0], &mut both)
            .unwrap();
        for k in 0..2 {
            // the same products summed in the same order: equal to the last bit
            assert_eq!(both[k], 2.0 * unit[0][k] - 3.0 * unit[1][k], "{unit:?}");
            assert_ne!(
                unit[0][k], 0.0,
                "a zero partial would not show the seed's scale"
            );
        }
    }

    #[test]
    fn a_serialized_state_must_be_one_a_run_can_reach() {
        use Interface::{CoSimulation as Cs, ModelExchange as Me};
        // (interface, instance state, the model initialized for) that a run reaches:
        // before initialization nothing is initialized; afterwards the model is initialized
        // for the instance's own interface; Error can come before or after; this layer never
        // leaves a doStep pending and never reaches Fatal
        let reachable = [
            (Cs, State::Instantiated, None),
            (Cs, State::InitializationMode, None),
            (Cs, State::StepComplete, Some(Cs)),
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

    #[test]
    fn arrays_of_states_and_indicators_must_have_the_models_length() {
        let mut i = running::<ParachuteModel>(Interface::ModelExchange, 0.0, None);
        let mut three = [0.0; 3];
        let e = "nx: 3 elements given, the model has 2";
        assert_eq!(i.continuous_states(&mut three), Err(e.into()));
        assert_eq!(i.nominals(&mut three), Err(e.into()));
        assert_eq!(i.derivatives(&mut three), Err(e.into()));
        assert_eq!(i.set_continuous_states(&three), Err(e.into()));
        let n = ParachuteModel::DESCRIPTION.n_event_indicators;
        let e = format!("ni: {} elements given, the model has {n}", n + 1);
        assert_eq!(i.event_indicators(&mut vec![0.0; n + 1]), Err(e));
        assert!(i.continuous_states(&mut [0.0; 2]).is_ok());
    }
}
