//! Models written for the layer's own tests, as small as a model can be (Reference-FMUs'
//! Dahlquist without its variable): no variables, time their only state. [`Stub`] has both
//! interfaces, [`CsStub`] Co-Simulation only and [`MeStub`] Model Exchange only, so that
//! each arm of the export macros is compiled and what a model lacks is refused. The real
//! models are tested through the layer in the root package's tests.

use crate::fmi::bytes::{ReadError, Reader, Writer};
use crate::fmi::model::{
    CoSimulation, Error, EventInfo, EventSink, Interface, Model, ModelExchange,
};
use crate::fmi::vars::{Description, LogCategory, VarInfo, VarType};

/// The log categories the layer logs in.
const CATEGORIES: [&str; 4] = [
    LogCategory::Events.name(),
    LogCategory::StatusWarning.name(),
    LogCategory::StatusError.name(),
    LogCategory::Calls.name(),
];

/// A stub's modelDescription: no variables, the layer's log categories, the interfaces
/// given.
const fn description(co_simulation: bool, model_exchange: bool) -> Description {
    Description {
        model_identifier: "Stub",
        guid: "{stub}",
        variables: &[],
        log_categories: &CATEGORIES,
        lookup,
        co_simulation,
        model_exchange,
        n_states: 0,
        n_event_indicators: 0,
        independent: None,
    }
}

fn lookup(_: VarType, _: u32) -> Option<&'static VarInfo> {
    None
}

fn none<T>(vr: u32) -> Result<T, Error> {
    Err(Error::NotOne(vr, "a variable of the stub"))
}

/// One stub type with its Model implementation: no variables, time its only state.
macro_rules! stub {
    ($(#[$doc:meta])* $stub:ident: $cs:literal, $me:literal) => {
        $(#[$doc])*
        #[derive(Clone, Debug, Default)]
        pub struct $stub {
            t: f64,
            initialized: Option<Interface>,
        }

        impl Model for $stub {
            const DESCRIPTION: &'static Description = &description($cs, $me);
            fn new() -> Self {
                $stub::default()
            }
            fn get_real(&mut self, vr: u32) -> Result<f64, Error> {
                none(vr)
            }
            fn get_integer(&mut self, vr: u32) -> Result<i32, Error> {
                none(vr)
            }
            fn get_boolean(&mut self, vr: u32) -> Result<bool, Error> {
                none(vr)
            }
            fn set_real(&mut self, vr: u32, _: f64) -> Result<(), Error> {
                none(vr)
            }
            fn set_integer(&mut self, vr: u32, _: i32) -> Result<(), Error> {
                none(vr)
            }
            fn set_boolean(&mut self, vr: u32, _: bool) -> Result<(), Error> {
                none(vr)
            }
            fn setup_experiment(&mut self, start_time: f64, _: Option<f64>) -> Result<(), Error> {
                self.t = start_time;
                Ok(())
            }
            fn exit_initialization_mode(
                &mut self,
                interface: Interface,
                _: EventSink<'_>,
            ) -> Result<(), Error> {
                self.initialized = Some(interface);
                Ok(())
            }
            fn time(&self) -> f64 {
                self.t
            }
            fn initialized(&self) -> Option<Interface> {
                self.initialized
            }
            fn save(&self, w: &mut Writer) {
                w.f64(self.t);
                w.bool(self.initialized.is_some());
            }
            fn load(r: &mut Reader<'_>, interface: Interface) -> Result<Self, ReadError> {
                let t = r.f64()?;
                let initialized = r.bool()?.then_some(interface);
                Ok($stub { t, initialized })
            }
        }
    };
}

stub!(
    /// Both interfaces.
    Stub: true, true
);
stub!(
    /// Co-Simulation only.
    CsStub: true, false
);
stub!(
    /// Model Exchange only.
    MeStub: false, true
);

/// The Co-Simulation of a stub: a step moves time to its end; no events.
macro_rules! co_simulation {
    ($($stub:ident),*) => {
        $(
            impl CoSimulation for $stub {
                fn do_step(&mut self, t_end: f64, _: EventSink<'_>) -> Result<(), Error> {
                    self.t = t_end;
                    Ok(())
                }
                fn next_event(&mut self, _: f64, _: f64) -> Option<f64> {
                    None
                }
            }
        )*
    };
}

co_simulation!(Stub, CsStub);

/// The Model Exchange of a stub: time is all it keeps.
macro_rules! model_exchange {
    ($($stub:ident),*) => {
        $(
            impl ModelExchange for $stub {
                fn set_time(&mut self, t: f64) -> Result<(), Error> {
                    self.t = t;
                    Ok(())
                }
                fn set_continuous_states(&mut self, _: &[f64]) -> Result<(), Error> {
                    Ok(())
                }
                fn continuous_states(&mut self, _: &mut [f64]) -> Result<(), Error> {
                    Ok(())
                }
                fn nominals(&mut self, _: &mut [f64]) -> Result<(), Error> {
                    Ok(())
                }
                fn derivatives(&mut self, _: &mut [f64]) -> Result<(), Error> {
                    Ok(())
                }
                fn event_indicators(&mut self, _: &mut [f64]) -> Result<(), Error> {
                    Ok(())
                }
                fn event_update(&mut self, _: EventSink<'_>) -> Result<EventInfo, Error> {
                    Ok(EventInfo::default())
                }
                fn completed_integrator_step(&mut self, _: EventSink<'_>) -> Result<bool, Error> {
                    Ok(false)
                }
            }
        )*
    };
}

model_exchange!(Stub, MeStub);

/// Each single-interface arm of the export macros, compiled (the FMU binaries use only the
/// arm with both interfaces).
#[allow(dead_code)]
mod exports {
    pub mod cs2 {
        crate::export_fmi2!(in_process crate::stub::CsStub: CoSimulation);
    }
    pub mod me2 {
        crate::export_fmi2!(in_process crate::stub::MeStub: ModelExchange);
    }
    pub mod cs3 {
        crate::export_fmi3!(in_process crate::stub::CsStub: CoSimulation);
    }
    pub mod me3 {
        crate::export_fmi3!(in_process crate::stub::MeStub: ModelExchange);
    }
}

// The tests call the exports as a host does: through the C ABI.
#[allow(unsafe_code)]
mod tests {
    use super::exports::{cs3, me3};
    use crate::fmi3::abi::{Fmi3Instance, Fmi3Status, Fmi3String};
    use std::ffi::c_void;
    use std::ptr;

    const OK: Fmi3Status = 0;
    const ERROR: Fmi3Status = 3;

    /// # Safety
    /// Any arguments: nothing is read.
    unsafe extern "C" fn silent(_: *mut c_void, _: Fmi3Status, _: Fmi3String, _: Fmi3String) {}

    /// fmi3InstantiateCoSimulation of `instantiate`'s model, with or without Event Mode.
    fn cs(
        instantiate: unsafe extern "C" fn(
            Fmi3String,
            Fmi3String,
            Fmi3String,
            u8,
            u8,
            u8,
            u8,
            *const u32,
            usize,
            *mut c_void,
            Option<crate::fmi3::abi::LogMessageFn>,
            *const c_void,
        ) -> Fmi3Instance,
        event_mode: u8,
    ) -> Fmi3Instance {
        let (name, token) = (c"s".as_ptr(), c"{stub}".as_ptr());
        let env = ptr::null_mut();
        // SAFETY: NUL-terminated strings, no required variables, a logger that reads nothing.
        unsafe {
            instantiate(
                name,
                token,
                name,
                0,
                0,
                event_mode,
                0,
                ptr::null(),
                0,
                env,
                Some(silent),
                ptr::null(),
            )
        }
    }

    #[test]
    fn a_co_simulation_only_model_steps_but_has_no_event_mode() {
        assert!(cs(cs3::fmi3InstantiateCoSimulation, 1).is_null());
        let c = cs(cs3::fmi3InstantiateCoSimulation, 0);
        assert!(!c.is_null());
        let mut flags = [0u8; 3];
        let mut t = 0.0;
        let [a, b, e] = &mut flags;
        // SAFETY: `c` is live; the outputs are live locals.
        unsafe {
            assert_eq!(cs3::fmi3EnterInitializationMode(c, 0, 0.0, 0.0, 0, 0.0), OK);
            assert_eq!(cs3::fmi3ExitInitializationMode(c), OK);
            assert_eq!(cs3::fmi3DoStep(c, 0.0, 0.5, 0, a, b, e, &mut t), OK);
            assert_eq!(t, 0.5);
            // the event update is Model Exchange's, which this model lacks
            let mut f = [0u8; 5];
            let [p, q, r, s, u] = &mut f;
            assert_eq!(
                cs3::fmi3UpdateDiscreteStates(c, p, q, r, s, u, &mut t),
                ERROR
            );
            cs3::fmi3FreeInstance(c);
        }
    }

    #[test]
    fn a_model_exchange_only_model_refuses_co_simulation() {
        assert!(cs(me3::fmi3InstantiateCoSimulation, 0).is_null());
        let (name, token) = (c"s".as_ptr(), c"{stub}".as_ptr());
        // SAFETY: NUL-terminated strings, a logger that reads nothing; freed once.
        unsafe {
            let c = me3::fmi3InstantiateModelExchange(
                name,
                token,
                name,
                0,
                0,
                ptr::null_mut(),
                Some(silent),
            );
            assert!(!c.is_null());
            assert_eq!(me3::fmi3EnterInitializationMode(c, 0, 0.0, 0.0, 0, 0.0), OK);
            assert_eq!(me3::fmi3ExitInitializationMode(c), OK);
            // initialization ends in Event Mode, and time moves in Continuous-Time Mode
            assert_eq!(me3::fmi3EnterContinuousTimeMode(c), OK);
            assert_eq!(me3::fmi3SetTime(c, 0.25), OK);
            me3::fmi3FreeInstance(c);
        }
    }

    /// A model that keeps no values ready (the trait's default `cached_reals`) answers
    /// fmi2GetReal through its variable table: the stub has no Real, so any value
    /// reference is refused, however many are asked for.
    #[test]
    fn a_model_without_cached_values_answers_get_real_by_its_table() {
        use crate::fmi::model::{Interface, Model};
        use crate::fmi2::instance::Instance;
        let mut i =
            Instance::<super::CsStub>::new(Interface::CoSimulation, Box::new(|_, _, _| {}), false);
        assert!(!i.model_mut().cached_reals(&[1], &mut [0.0]));
        for vrs in [&[1][..], &[0, 7]] {
            let mut out = vec![0.0; vrs.len()];
            assert!(i.get_real(vrs, &mut out).is_err(), "{vrs:?}");
        }
    }
}
