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

/// An FMI 3.0 instance of model `M`.
pub type Instance<M> = crate::fmi::instance::Instance<M, state::Fmi3>;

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
