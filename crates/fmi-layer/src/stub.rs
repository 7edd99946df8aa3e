//! A model written for the layer's own tests, as small as a model can be (Reference-FMUs'
//! Dahlquist without its variable): no variables, both interfaces, time its only state.
//! What a test of the layer needs of a model is an instance to drive; the real models are
//! tested through the layer in the root package's tests.

use crate::fmi::bytes::{ReadError, Reader, Writer};
use crate::fmi::model::{CoSimulation, EventInfo, EventSink, Interface, Model, ModelExchange};
use crate::fmi::vars::{Description, LogCategory, VarInfo, VarType};

/// The stub's modelDescription: no variables, the layer's log categories.
pub static DESCRIPTION: Description = Description {
    model_identifier: "Stub",
    guid: "{stub}",
    variables: &[],
    log_categories: &[
        LogCategory::Events.name(),
        LogCategory::StatusWarning.name(),
        LogCategory::StatusError.name(),
        LogCategory::Calls.name(),
    ],
    lookup,
    co_simulation: true,
    model_exchange: true,
    n_states: 0,
    n_event_indicators: 0,
    independent: None,
    arrays: &[],
};

fn lookup(_: VarType, _: u32) -> Option<&'static VarInfo> {
    None
}

/// The stub: its time and the interface it was initialized for.
#[derive(Clone, Debug, Default)]
pub struct Stub {
    t: f64,
    initialized: Option<Interface>,
}

fn none<T>(vr: u32) -> Result<T, String> {
    Err(format!("the stub has no variable {vr}"))
}

impl Model for Stub {
    const DESCRIPTION: &'static Description = &DESCRIPTION;
    fn new() -> Self {
        Stub::default()
    }
    fn get_real(&mut self, vr: u32) -> Result<f64, String> {
        none(vr)
    }
    fn get_integer(&mut self, vr: u32) -> Result<i32, String> {
        none(vr)
    }
    fn get_boolean(&mut self, vr: u32) -> Result<bool, String> {
        none(vr)
    }
    fn set_real(&mut self, vr: u32, _: f64) -> Result<(), String> {
        none(vr)
    }
    fn set_integer(&mut self, vr: u32, _: i32) -> Result<(), String> {
        none(vr)
    }
    fn set_boolean(&mut self, vr: u32, _: bool) -> Result<(), String> {
        none(vr)
    }
    fn setup_experiment(&mut self, start_time: f64, _: Option<f64>) -> Result<(), String> {
        self.t = start_time;
        Ok(())
    }
    fn exit_initialization_mode(&mut self, interface: Interface) -> Result<(), String> {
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
        Ok(Stub { t, initialized })
    }
}

impl CoSimulation for Stub {
    fn do_step(&mut self, t_end: f64, _: EventSink<'_>) -> Result<(), String> {
        self.t = t_end;
        Ok(())
    }
    fn next_event(&mut self, _: f64, _: f64) -> Option<f64> {
        None
    }
}

impl ModelExchange for Stub {
    fn set_time(&mut self, t: f64) -> Result<(), String> {
        self.t = t;
        Ok(())
    }
    fn set_continuous_states(&mut self, _: &[f64]) -> Result<(), String> {
        Ok(())
    }
    fn continuous_states(&mut self, _: &mut [f64]) -> Result<(), String> {
        Ok(())
    }
    fn nominals(&mut self, _: &mut [f64]) -> Result<(), String> {
        Ok(())
    }
    fn derivatives(&mut self, _: &mut [f64]) -> Result<(), String> {
        Ok(())
    }
    fn event_indicators(&mut self, _: &mut [f64]) -> Result<(), String> {
        Ok(())
    }
    fn event_update(&mut self, _: EventSink<'_>) -> Result<EventInfo, String> {
        Ok(EventInfo::default())
    }
    fn completed_integrator_step(&mut self, _: EventSink<'_>) -> Result<bool, String> {
        Ok(false)
    }
}
