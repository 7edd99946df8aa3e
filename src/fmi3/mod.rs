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

use crate::fmi::instance::{time_slack, CallResult, Done};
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
            return Err(
                "this Co-Simulation instance has no event mode (eventModeUsed = false)".into(),
            );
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
    /// fmi3DoStep: with eventModeUsed, whether the model passes an event in the step (its
    /// end of filling, opening shock, steady instant) and, with earlyReturnAllowed, the
    /// step ends at the first one. Events at the current time (a step that returned early
    /// to it, to rounding) are behind.
    pub fn do_step3(&mut self, t: f64, h: f64) -> Result<StepEnd, String> {
        let opts = self.cs_options;
        let event = if opts.event_mode_used {
            let now = self.model.time();
            self.model.next_event(now + time_slack(now, now), t + h)
        } else {
            None
        };
        let early = event.filter(|te| opts.early_return_allowed && *te < t + h);
        match early {
            Some(te) => self.do_step(t, te - t)?,
            None => self.do_step(t, h)?,
        };
        Ok(StepEnd {
            event_handling_needed: event.is_some(),
            early_return: early.is_some(),
            last_successful_time: self.model.time(),
        })
    }
}

#[cfg(test)]
mod tests {
    use super::state::{Func, State};
    use super::Instance;
    use crate::fmi::instance::{Done, Status};
    use crate::fmi::model::{Interface, Model};
    use crate::fmi2::state::Func as Func2;
    use crate::force_model::ParachuteForceModel;
    use crate::model::ParachuteModel;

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
        use crate::force_description::vr;
        type M = ParachuteForceModel;
        let mut i3 = fresh::<M>(Interface::CoSimulation);
        let mut i2 = crate::fmi2::instance::Instance::<M>::new(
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
        use crate::force_description::vr;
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
        use crate::force_description::vr;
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
        assert_eq!(i.call(Func::Reset, |_| Err("why".into())), Status::Error);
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
        use crate::model_description::vr;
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
