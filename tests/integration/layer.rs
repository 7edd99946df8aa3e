//! The generic FMI layers (crates/fmi-layer) driven by the real models: the instance's
//! time checks, experiment, status functions, logging, settability, finiteness, derivatives
//! and serialized states (FMI 2.0), and FMI 3.0's modes, early return, adjoints, errors and
//! reset. The layer crate names no model, so what needs one is tested here.

mod fmi2 {
    use parachute::fmi::model::Interface;
    use parachute::fmi::model::Model;
    use parachute::fmi::vars::LogCategory;
    use parachute::fmi2::instance::*;
    use parachute::fmi2::state::{Func, State};
    use parachute::parachute::ParachuteModel;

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
        assert_eq!(i.model_mut().time(), 100.25);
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
            let argument = matches!(&e, CallError::Argument(m) if m.contains(words));
            assert!(argument, "{tol:?} {start} {stop:?}: {e:?}");
        }
        // the smallest tolerance and a stop time equal to the start time are accepted
        let mut ok = i();
        assert!(ok
            .setup_experiment(Some(f64::MIN_POSITIVE), 2.0, Some(2.0))
            .is_ok());
        assert_eq!(ok.stop_time(), Some(2.0));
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
        let t_f = i
            .model_mut()
            .get_real(parachute::parachute_description::vr::t_f)
            .unwrap();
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
        let no = |_: &mut _| Err(CallError::Argument("no".into()));
        assert_eq!(i.call(Func::DoStep, no), Status::Error);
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
        let named = |m: &str| m.contains("logNothing") && m.contains("logCalls");
        assert!(matches!(&e, CallError::Argument(m) if named(m)), "{e:?}");
    }

    #[test]
    fn a_value_that_is_not_finite_is_named_and_refused() {
        // within the description's ranges (|v| <= 1e4 m/s, rho <= 100 kg/m3) the force is
        // finite; the layer's last check is reached here with a density set below the
        // layer's range check, in the model itself
        use parachute::parachute_force::ParachuteForceModel;
        use parachute::parachute_force_description::vr as f;
        let mut i = running::<ParachuteForceModel>(Interface::CoSimulation, 0.0, None);
        i.do_step(0.0, 1.0).unwrap();
        i.model_mut().set_real(f::rho, 1e306).unwrap();
        i.model_mut().set_real(f::v_y, 50.0).unwrap();
        let mut out = [0.0; 3];
        let e = i.get_real(&[f::v_x, f::F_y, f::F_D], &mut out).unwrap_err();
        let want = "F_y = -inf is not finite: the parameters, inputs or states are outside the model's range";
        assert_eq!(e, CallError::Variable(want.into()));
    }

    #[test]
    fn the_directional_derivative_is_linear_in_the_seed() {
        use parachute::parachute_description::vr as p;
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
    fn arrays_of_states_and_indicators_must_have_the_models_length() {
        let mut i = running::<ParachuteModel>(Interface::ModelExchange, 0.0, None);
        let mut three = [0.0; 3];
        let e = Err(CallError::Argument(
            "nx: 3 elements given, the model has 2".into(),
        ));
        assert_eq!(i.continuous_states(&mut three), e);
        assert_eq!(i.nominals(&mut three), e);
        assert_eq!(i.derivatives(&mut three), e);
        assert_eq!(i.set_continuous_states(&three), e);
        let n = ParachuteModel::DESCRIPTION.n_event_indicators;
        let e = format!("ni: {} elements given, the model has {n}", n + 1);
        assert_eq!(
            i.event_indicators(&mut vec![0.0; n + 1]),
            Err(CallError::Argument(e))
        );
        assert!(i.continuous_states(&mut [0.0; 2]).is_ok());
    }
}

mod fmi3 {
    use parachute::fmi::instance::{CallError, Done, Status};
    use parachute::fmi::model::{Interface, Model};
    use parachute::fmi2::state::Func as Func2;
    use parachute::fmi3::state::{Func, State};
    use parachute::fmi3::Instance;
    use parachute::parachute::ParachuteModel;
    use parachute::parachute_force::ParachuteForceModel;

    fn fresh<M: Model>(kind: Interface) -> Instance<M> {
        Instance::new(kind, Box::new(|_, _, _| {}), false)
    }

    /// fmi3EnterInitializationMode: the experiment (tolerance, start, stop) and the mode.
    fn initialize<M: Model>(i: &mut Instance<M>) {
        let init = i.call(Func::EnterInitializationMode, |i| {
            i.setup_experiment(None, 0.0, None)?;
            i.enter_initialization_mode()
        });
        assert_eq!(init, Status::Ok);
        assert_eq!(i.state(), State::InitializationMode);
        let exit = i.call(Func::ExitInitializationMode, |i| {
            i.exit_initialization_mode()
        });
        assert_eq!(exit, Status::Ok);
    }

    /// ParachuteForce's master loop through the FMI 3.0 state machine gives FMI 2.0's
    /// forces bit for bit (the same model, the same steps).
    #[test]
    fn a_co_simulation_run_is_fmi2s_run_bit_for_bit() {
        use parachute::parachute_force_description::vr;
        type M = ParachuteForceModel;
        let mut i3 = fresh::<M>(Interface::CoSimulation);
        let mut i2 = parachute::fmi2::instance::Instance::<M>::new(
            Interface::CoSimulation,
            Box::new(|_, _, _| {}),
            false,
        );
        initialize(&mut i3);
        assert_eq!(i3.state(), State::StepMode);
        for (f, g) in [
            (Func2::SetupExperiment, 0),
            (Func2::EnterInitializationMode, 1),
            (Func2::ExitInitializationMode, 2),
        ] {
            let s = i2.call(f, |i| match g {
                0 => i.setup_experiment(None, 0.0, None),
                1 => i.enter_initialization_mode(),
                _ => i.exit_initialization_mode(),
            });
            assert_eq!(s, Status::Ok);
        }
        let outs = [vr::F_x, vr::F_z, vr::F_D, vr::F_max, vr::t_O];
        let (mut a, mut b) = ([0.0; 5], [0.0; 5]);
        for k in 0..400 {
            let (t, h, v) = (k as f64 * 1e-2, 1e-2, [3.0, 100.0 - 0.2 * k as f64]);
            let set = |i: &mut Instance<M>| i.set_real(&[vr::v_x, vr::v_z], &v);
            assert_eq!(i3.call(Func::SetFloat64, set), Status::Ok);
            assert_eq!(i3.call(Func::DoStep, |i| i.do_step(t, h)), Status::Ok);
            assert_eq!(
                i3.call(Func::GetFloat64, |i| i.get_real(&outs, &mut a)),
                Status::Ok
            );
            assert_eq!(
                i2.call(Func2::SetReal, |i| i.set_real(&[vr::v_x, vr::v_z], &v)),
                Status::Ok
            );
            assert_eq!(i2.call(Func2::DoStep, |i| i.do_step(t, h)), Status::Ok);
            assert_eq!(
                i2.call(Func2::GetReal, |i| i.get_real(&outs, &mut b)),
                Status::Ok
            );
            assert_eq!(a.map(f64::to_bits), b.map(f64::to_bits), "step {k}");
        }
        assert!(a[3] > 0.0, "an opening shock was recorded");
    }

    /// fmi3GetAdjointDerivative is the transpose's product of the Jacobian the directional
    /// derivative gives, summed in the same order (so the same bits).
    #[test]
    fn the_adjoint_is_the_transposed_jacobians_product() {
        use parachute::parachute_force_description::vr;
        let mut i = fresh::<ParachuteForceModel>(Interface::CoSimulation);
        initialize(&mut i);
        assert_eq!(i.set_real(&[vr::v_x, vr::v_z], &[4.0, 90.0]), Ok(Done::Ok));
        assert_eq!(i.do_step(0.0, 0.4), Ok(Done::Ok));
        let unknowns = [vr::F_x, vr::F_z, vr::F_D];
        let knowns = [vr::v_x, vr::v_y, vr::v_z, vr::rho];
        let mut jac = [[0.0; 4]; 3];
        for (k, known) in knowns.iter().enumerate() {
            let mut col = [0.0; 3];
            i.directional_derivative(&unknowns, &[*known], &[1.0], &mut col)
                .unwrap();
            for (row, c) in jac.iter_mut().zip(col) {
                row[k] = c;
            }
        }
        let seed = [0.3, -1.7, 2.5];
        let mut got = [0.0; 4];
        i.adjoint_derivative(&unknowns, &knowns, &seed, &mut got)
            .unwrap();
        let mut want = [0.0; 4];
        for (k, w) in want.iter_mut().enumerate() {
            for (row, s) in jac.iter().zip(seed) {
                *w += s * row[k];
            }
        }
        assert_eq!(got.map(f64::to_bits), want.map(f64::to_bits));
        assert!(
            got[0] != 0.0 && got[2] != 0.0,
            "the v_x and v_z columns: {got:?}"
        );
        // a non-finite seed is refused
        let nan = [f64::NAN, 0.0, 0.0];
        assert!(i
            .adjoint_derivative(&unknowns, &knowns, &nan, &mut got)
            .is_err());
    }

    /// An illegal call answers fmi3Error and leaves the instance in Terminated, where the
    /// getters still answer; fmi3Reset recovers.
    #[test]
    fn an_error_terminates_and_reset_recovers() {
        use parachute::parachute_force_description::vr;
        let mut i = fresh::<ParachuteForceModel>(Interface::CoSimulation);
        let mut v = [0.0];
        // a getter before initialization
        let get = i.call(Func::GetFloat64, |i| i.get_real(&[vr::F_D], &mut v));
        assert_eq!(get, Status::Error);
        assert_eq!(i.state(), State::Terminated);
        assert_eq!(
            i.call(Func::GetFloat64, |i| i.get_real(&[vr::m], &mut v)),
            Status::Ok
        );
        assert_eq!(v[0], 100.0);
        // a function of the other interface, a step in Terminated
        assert_eq!(i.call(Func::SetTime, |_| Ok(Done::Ok)), Status::Error);
        assert_eq!(i.call(Func::DoStep, |i| i.do_step(0.0, 1.0)), Status::Error);
        assert_eq!(i.call(Func::Reset, |i| i.reset()), Status::Ok);
        assert_eq!(i.state(), State::Instantiated);
        initialize(&mut i);
        assert_eq!(i.call(Func::DoStep, |i| i.do_step(0.0, 1.0)), Status::Ok);
        assert_eq!(i.call(Func::Terminate, |i| i.terminate()), Status::Ok);
        assert_eq!(i.state(), State::Terminated);
    }

    /// An error names the fmi3 function, its state and the model's reason.
    #[test]
    fn an_error_message_names_the_fmi3_function() {
        use std::sync::{Arc, Mutex};
        let logged = Arc::new(Mutex::new(Vec::new()));
        let sink = Arc::clone(&logged);
        let log = move |_: Status, _: &str, m: &str| sink.lock().unwrap().push(m.to_string());
        let mut i =
            Instance::<ParachuteForceModel>::new(Interface::CoSimulation, Box::new(log), false);
        assert_eq!(i.call(Func::DoStep, |i| i.do_step(0.0, 1.0)), Status::Error);
        let why = |_: &mut _| Err(CallError::Argument("why".into()));
        assert_eq!(i.call(Func::Reset, why), Status::Error);
        let logged = logged.lock().unwrap();
        assert_eq!(
            *logged,
            [
                "fmi3DoStep: illegal call sequence (not allowed in state Instantiated)",
                "fmi3Reset: why"
            ]
        );
    }

    /// Model Exchange: Event Mode after initialization, Continuous-Time Mode, derivatives;
    /// a parameter cannot be set there, a continuous state only by SetContinuousStates.
    #[test]
    fn a_model_exchange_run_walks_the_modes() {
        use parachute::parachute_description::vr;
        let mut i = fresh::<ParachuteModel>(Interface::ModelExchange);
        initialize(&mut i);
        assert_eq!(i.state(), State::EventMode);
        let ct = i.call(Func::EnterContinuousTimeMode, |i| {
            i.enter_continuous_time_mode()
        });
        assert_eq!(ct, Status::Ok);
        assert_eq!(i.call(Func::SetTime, |i| i.set_time(0.5)), Status::Ok);
        let x = [60.0, 30.0];
        let set = i.call(Func::SetContinuousStates, |i| i.set_continuous_states(&x));
        assert_eq!(set, Status::Ok);
        let mut dx = [0.0; 2];
        assert_eq!(
            i.call(Func::GetContinuousStateDerivatives, |i| i
                .derivatives(&mut dx)),
            Status::Ok
        );
        assert_eq!(dx[1], 60.0, "dx/dt = V");
        assert_eq!(
            i.call(Func::SetFloat64, |i| i.set_real(&[vr::m], &[50.0])),
            Status::Error
        );
        assert_eq!(i.state(), State::Terminated);
    }
}

/// The generated descriptions as the layer reads them.
mod descriptions {
    use parachute::fmi::vars::*;

    #[test]
    fn a_description_declares_exactly_its_log_categories() {
        let d = parachute::parachute_description::DESCRIPTION;
        for c in d.log_categories {
            assert!(d.declares(c), "{c}");
        }
        // a prefix, an extension, another case, nothing
        for c in ["logEvent", "logEventsX", "logevents", ""] {
            assert!(!d.declares(c), "{c}");
        }
    }

    #[test]
    fn the_check_refuses_a_description_without_the_layers_categories() {
        let d = parachute::parachute_description::DESCRIPTION;
        check(&d);
        for missing in LogCategory::ALL {
            let others: Vec<&'static str> = LogCategory::ALL
                .iter()
                .filter(|c| **c != missing)
                .map(|c| c.name())
                .collect();
            let bad = Description {
                log_categories: others.leak(),
                ..d
            };
            assert!(
                std::panic::catch_unwind(|| check(&bad)).is_err(),
                "{missing:?}"
            );
        }
    }

    /// build.rs writes each variable's FMI 2.0 and FMI 3.0 masks from its own causality,
    /// variability and initial: the layers' rules.
    #[test]
    fn every_generated_mask_is_the_rule_for_its_variable() {
        let models = [
            parachute::parachute_description::DESCRIPTION,
            parachute::parachute_force_description::DESCRIPTION,
        ];
        for v in models.iter().flat_map(|d| d.variables) {
            let rule2 = parachute::fmi2::state::settable_in(v.causality, v.variability, v.initial);
            let rule3 = parachute::fmi3::state::settable_in(v.causality, v.variability, v.initial);
            assert_eq!(v.settable_fmi2, rule2, "{}", v.name);
            assert_eq!(v.settable_fmi3, rule3, "{}", v.name);
        }
    }
}
