//! One FMU instance: the state machine, value-reference checks, logging policy, the
//! experiment's time and stop time, and FMU states. Safe Rust, generic over the model; the
//! C ABI in `export.rs` turns pointers into the slices and strings this module takes.

use super::bytes::{self, Reader, Writer};
use super::model::{EventInfo, Model};
use super::state::{Func, State};
use super::vars::{Causality, Initial, VarInfo, VarType, Variability};
use std::fmt;

/// fmi2Status.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
#[repr(i32)]
pub enum Status {
    Ok = 0,
    Warning = 1,
    Discard = 2,
    Error = 3,
    Fatal = 4,
    Pending = 5,
}

/// The result of an instance call: a status, or an error message for the logger.
pub type CallResult = Result<Status, String>;

/// Where log messages go: (status, category, message). Built by the C layer around the
/// importer's logger callback.
pub type LogFn = Box<dyn Fn(Status, &str, &str)>;

/// A saved FMU state: the model and the instance state it was in.
#[derive(Clone, Debug)]
pub struct Snapshot<M> {
    pub model: M,
    pub state: State,
}

/// Opaque handle of an FMU state, as the C layer hands it out (the snapshot's address).
pub type Handle = usize;

/// The interface an instance was created for (fmi2Type, whose C values these are).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[repr(u32)]
pub enum Interface {
    ModelExchange = 0,
    CoSimulation = 1,
}

/// A model instance.
pub struct Instance<M: Model> {
    kind: Interface,
    log: LogFn,
    logging_on: bool,
    categories: Vec<bool>,
    pub(crate) state: State,
    pub(crate) model: M,
    stop_time: Option<f64>,
    snapshots: Vec<Box<Snapshot<M>>>,
}

/// Time comparisons accept this many ulps of the larger magnitude (a master's t + h).
fn time_slack(a: f64, b: f64) -> f64 {
    1e3 * f64::EPSILON * a.abs().max(b.abs()).max(1.0)
}

impl<M: Model> Instance<M> {
    /// A new instance in state Instantiated with the model's start values.
    pub fn new(kind: Interface, log: LogFn, logging_on: bool) -> Self {
        Instance {
            kind,
            log,
            logging_on,
            categories: vec![logging_on; M::LOG_CATEGORIES.len()],
            state: State::Instantiated,
            model: M::new(),
            stop_time: None,
            snapshots: Vec::new(),
        }
    }

    /// The current state.
    pub fn state(&self) -> State {
        self.state
    }

    fn category_on(&self, category: &str) -> bool {
        self.logging_on
            && M::LOG_CATEGORIES
                .iter()
                .position(|c| *c == category)
                .is_some_and(|i| self.categories[i])
    }

    /// Logs `args` in `category` if it is switched on. Errors are always logged.
    pub fn log(&self, status: Status, category: &str, args: fmt::Arguments<'_>) {
        if status >= Status::Error || self.category_on(category) {
            (self.log)(status, category, &args.to_string());
        }
    }

    /// Logs an error and moves to the Error state (or keeps Fatal).
    pub fn fail(&mut self, msg: &str) -> Status {
        self.log(Status::Error, "logStatusError", format_args!("{msg}"));
        if self.state != State::Fatal {
            self.state = State::Error;
        }
        Status::Error
    }

    /// Runs `f` if `func` is allowed in the current state; any error is logged and moves
    /// the instance to the Error state, as the standard prescribes for fmi2Error.
    #[inline]
    pub fn call(&mut self, func: Func, f: impl FnOnce(&mut Self) -> CallResult) -> Status {
        if self.category_on("logCalls") {
            self.log(Status::Ok, "logCalls", format_args!("{}", func.name()));
        }
        let wrong_interface = match func.interface() {
            Some(true) => self.kind != Interface::ModelExchange,
            Some(false) => self.kind != Interface::CoSimulation,
            None => false,
        };
        if wrong_interface {
            let msg = format!(
                "{}: illegal call sequence (not a function of {:?})",
                func.name(),
                self.kind
            );
            return self.fail(&msg);
        }
        if !func.allowed_in(self.state) {
            let msg = format!(
                "{}: illegal call sequence (not allowed in state {:?})",
                func.name(),
                self.state
            );
            return self.fail(&msg);
        }
        match f(self) {
            Ok(s) => s,
            Err(msg) => self.fail(&format!("{}: {msg}", func.name())),
        }
    }

    /// fmi2SetDebugLogging.
    pub fn set_debug_logging(&mut self, on: bool, categories: &[&str]) -> CallResult {
        if categories.is_empty() {
            self.logging_on = on;
            self.categories.iter_mut().for_each(|c| *c = on);
            return Ok(Status::Ok);
        }
        for name in categories {
            let i = M::LOG_CATEGORIES
                .iter()
                .position(|c| c == name)
                .ok_or_else(|| {
                    format!(
                        "unknown log category {name:?} (declared: {})",
                        M::LOG_CATEGORIES.join(", ")
                    )
                })?;
            self.categories[i] = on;
        }
        if on {
            self.logging_on = true;
        }
        Ok(Status::Ok)
    }

    /// fmi2SetupExperiment.
    pub fn setup_experiment(
        &mut self,
        tolerance: Option<f64>,
        start: f64,
        stop: Option<f64>,
    ) -> CallResult {
        if !start.is_finite() {
            return Err(format!("startTime = {start} must be finite"));
        }
        if let Some(tol) = tolerance {
            if !(tol.is_finite() && tol > 0.0) {
                return Err(format!("tolerance = {tol} must be finite and > 0"));
            }
        }
        if let Some(stop) = stop {
            if !(stop.is_finite() && stop >= start) {
                return Err(format!(
                    "stopTime = {stop} must be finite and >= startTime = {start}"
                ));
            }
        }
        self.model.setup_experiment(start, tolerance)?;
        self.stop_time = stop;
        Ok(Status::Ok)
    }

    /// fmi2EnterInitializationMode.
    pub fn enter_initialization_mode(&mut self) -> CallResult {
        self.state = State::InitializationMode;
        Ok(Status::Ok)
    }

    /// fmi2ExitInitializationMode.
    pub fn exit_initialization_mode(&mut self) -> CallResult {
        let me = self.kind == Interface::ModelExchange;
        self.model.exit_initialization_mode(me)?;
        self.state = if me {
            State::EventMode
        } else {
            State::StepComplete
        };
        Ok(Status::Ok)
    }

    /// fmi2Terminate.
    pub fn terminate(&mut self) -> CallResult {
        self.state = State::Terminated;
        Ok(Status::Ok)
    }

    /// fmi2Reset: back to Instantiated with the start values. FMU states stay valid.
    pub fn reset(&mut self) -> CallResult {
        self.model = M::new();
        self.stop_time = None;
        self.state = State::Instantiated;
        Ok(Status::Ok)
    }

    #[inline]
    fn var(&self, ty: VarType, vr: u32) -> Result<&'static VarInfo, String> {
        M::lookup(ty, vr).ok_or_else(|| {
            let other = M::VARIABLES.iter().find(|v| v.vr == vr);
            match other {
                Some(v) => format!(
                    "value reference {vr} is {} of type {:?}, not {ty:?}",
                    v.name, v.ty
                ),
                None => format!("unknown value reference {vr} of type {ty:?}"),
            }
        })
    }

    /// Whether variable `v` may be set in the current state (FMI 2.0 section 4.2.4).
    fn check_settable(&self, v: &VarInfo) -> Result<(), String> {
        let ok = match self.state {
            State::Instantiated => {
                v.variability != Variability::Constant
                    && (matches!(v.initial, Initial::Exact | Initial::Approx)
                        || v.causality == Causality::Input)
            }
            State::InitializationMode => {
                v.initial == Initial::Exact || v.causality == Causality::Input
            }
            State::StepComplete | State::EventMode | State::ContinuousTimeMode => {
                v.causality == Causality::Input
                    || (v.causality == Causality::Parameter
                        && v.variability == Variability::Tunable)
            }
            _ => false,
        };
        if ok {
            Ok(())
        } else {
            Err(format!(
                "{} ({:?} {:?}, initial {:?}) cannot be set in state {:?}",
                v.name, v.causality, v.variability, v.initial, self.state
            ))
        }
    }

    /// fmi2GetReal.
    #[inline]
    pub fn get_real(&mut self, vrs: &[u32], values: &mut [f64]) -> CallResult {
        // check every reference first, then let the model answer them in one go
        let mut time = false;
        for vr in vrs {
            time |= self.var(VarType::Real, *vr)?.causality == Causality::Independent;
        }
        if time {
            for (vr, out) in vrs.iter().zip(values.iter_mut()) {
                *out = match M::lookup(VarType::Real, *vr) {
                    Some(v) if v.causality == Causality::Independent => self.model.time(),
                    _ => self.model.get_real(*vr)?,
                };
            }
        } else {
            self.model.get_reals(vrs, values)?;
        }
        Ok(Status::Ok)
    }

    /// fmi2GetInteger.
    pub fn get_integer(&mut self, vrs: &[u32], values: &mut [i32]) -> CallResult {
        for (vr, out) in vrs.iter().zip(values.iter_mut()) {
            self.var(VarType::Integer, *vr)?;
            *out = self.model.get_integer(*vr)?;
        }
        Ok(Status::Ok)
    }

    /// fmi2GetBoolean, into fmi2Boolean (C int) values.
    pub fn get_boolean(&mut self, vrs: &[u32], values: &mut [i32]) -> CallResult {
        for (vr, out) in vrs.iter().zip(values.iter_mut()) {
            self.var(VarType::Boolean, *vr)?;
            *out = self.model.get_boolean(*vr)? as i32;
        }
        Ok(Status::Ok)
    }

    /// fmi2GetString: this layer knows String variables only by their table entry.
    pub fn check_string_vrs(&self, vrs: &[u32]) -> CallResult {
        for vr in vrs {
            self.var(VarType::String, *vr)?;
        }
        Err("String variables are not supported by this model".into())
    }

    /// fmi2SetReal.
    pub fn set_real(&mut self, vrs: &[u32], values: &[f64]) -> CallResult {
        for (vr, value) in vrs.iter().zip(values) {
            let v = self.var(VarType::Real, *vr)?;
            self.check_settable(v)?;
            self.model.set_real(*vr, *value)?;
        }
        Ok(Status::Ok)
    }

    /// fmi2SetInteger.
    pub fn set_integer(&mut self, vrs: &[u32], values: &[i32]) -> CallResult {
        for (vr, value) in vrs.iter().zip(values) {
            let v = self.var(VarType::Integer, *vr)?;
            self.check_settable(v)?;
            self.model.set_integer(*vr, *value)?;
        }
        Ok(Status::Ok)
    }

    /// fmi2SetBoolean, from fmi2Boolean (C int) values: any non-zero value is true.
    pub fn set_boolean(&mut self, vrs: &[u32], values: &[i32]) -> CallResult {
        for (vr, value) in vrs.iter().zip(values) {
            let v = self.var(VarType::Boolean, *vr)?;
            self.check_settable(v)?;
            self.model.set_boolean(*vr, *value != 0)?;
        }
        Ok(Status::Ok)
    }

    /// fmi2DoStep: the step must start at the FMU's time (to rounding), have h > 0 and end
    /// at or before a defined stop time.
    #[inline]
    pub fn do_step(&mut self, t: f64, h: f64) -> CallResult {
        if !(t.is_finite() && h.is_finite() && h > 0.0) {
            return Err(format!(
                "currentCommunicationPoint = {t} and communicationStepSize = {h} must be finite, h > 0"
            ));
        }
        let now = self.model.time();
        if (t - now).abs() > time_slack(t, now) {
            return Err(format!(
                "currentCommunicationPoint = {t} is not the FMU's current time {now}"
            ));
        }
        let t_end = t + h;
        if let Some(stop) = self.stop_time {
            if t_end > stop + time_slack(t_end, stop) {
                return Err(format!(
                    "the step to {t_end} passes the defined stopTime = {stop}"
                ));
            }
        }
        let events_on = self.category_on("logEvents");
        let Instance { model, log, .. } = self;
        let mut sink = |args: fmt::Arguments<'_>| {
            if events_on {
                log(Status::Ok, "logEvents", &args.to_string());
            }
        };
        model.do_step(t_end, &mut sink)?;
        Ok(Status::Ok)
    }

    /// fmi2GetDirectionalDerivative: dv_unknown = J · dv_known, J[i][j] = ∂unknown_i/∂known_j.
    pub fn directional_derivative(
        &mut self,
        unknowns: &[u32],
        knowns: &[u32],
        dv_known: &[f64],
        dv_unknown: &mut [f64],
    ) -> CallResult {
        for vr in unknowns.iter().chain(knowns) {
            self.var(VarType::Real, *vr)?;
        }
        if let Some(v) = dv_known.iter().find(|v| !v.is_finite()) {
            return Err(format!("dvKnown contains {v}"));
        }
        for (u, out) in unknowns.iter().zip(dv_unknown.iter_mut()) {
            let mut sum = 0.0;
            for (k, dv) in knowns.iter().zip(dv_known) {
                sum += self.model.partial_derivative(*u, *k)? * dv;
            }
            *out = sum;
        }
        Ok(Status::Ok)
    }

    /// fmi2GetRealOutputDerivatives.
    pub fn output_derivatives(
        &mut self,
        vrs: &[u32],
        orders: &[i32],
        values: &mut [f64],
    ) -> CallResult {
        for ((vr, order), out) in vrs.iter().zip(orders).zip(values.iter_mut()) {
            let v = self.var(VarType::Real, *vr)?;
            if v.causality != Causality::Output {
                return Err(format!("{} is not an output", v.name));
            }
            *out = self.model.output_derivative(*vr, *order)?;
        }
        Ok(Status::Ok)
    }

    /// fmi2SetTime.
    pub fn set_time(&mut self, t: f64) -> CallResult {
        if !t.is_finite() {
            return Err(format!("time = {t} must be finite"));
        }
        self.model.set_time(t)?;
        Ok(Status::Ok)
    }

    fn check_nx(n: usize, want: usize, what: &str) -> Result<(), String> {
        if n == want {
            Ok(())
        } else {
            Err(format!("{what}: {n} elements given, the model has {want}"))
        }
    }

    /// fmi2SetContinuousStates.
    pub fn set_continuous_states(&mut self, x: &[f64]) -> CallResult {
        Self::check_nx(x.len(), M::N_STATES, "nx")?;
        if let Some(v) = x.iter().find(|v| !v.is_finite()) {
            return Err(format!("continuous state value {v} must be finite"));
        }
        self.model.set_continuous_states(x)?;
        Ok(Status::Ok)
    }

    /// fmi2GetContinuousStates.
    pub fn continuous_states(&mut self, x: &mut [f64]) -> CallResult {
        Self::check_nx(x.len(), M::N_STATES, "nx")?;
        self.model.continuous_states(x)?;
        Ok(Status::Ok)
    }

    /// fmi2GetNominalsOfContinuousStates.
    pub fn nominals(&mut self, x: &mut [f64]) -> CallResult {
        Self::check_nx(x.len(), M::N_STATES, "nx")?;
        self.model.nominals(x)?;
        Ok(Status::Ok)
    }

    /// fmi2GetDerivatives.
    pub fn derivatives(&mut self, dx: &mut [f64]) -> CallResult {
        Self::check_nx(dx.len(), M::N_STATES, "nx")?;
        self.model.derivatives(dx)?;
        Ok(Status::Ok)
    }

    /// fmi2GetEventIndicators.
    pub fn event_indicators(&mut self, z: &mut [f64]) -> CallResult {
        Self::check_nx(z.len(), M::N_EVENT_INDICATORS, "ni")?;
        self.model.event_indicators(z)?;
        Ok(Status::Ok)
    }

    /// fmi2EnterEventMode.
    pub fn enter_event_mode(&mut self) -> CallResult {
        self.state = State::EventMode;
        Ok(Status::Ok)
    }

    /// fmi2EnterContinuousTimeMode.
    pub fn enter_continuous_time_mode(&mut self) -> CallResult {
        self.state = State::ContinuousTimeMode;
        Ok(Status::Ok)
    }

    /// fmi2NewDiscreteStates.
    pub fn new_discrete_states(&mut self) -> Result<EventInfo, String> {
        let events_on = self.category_on("logEvents");
        let Instance { model, log, .. } = self;
        let mut sink = |args: fmt::Arguments<'_>| {
            if events_on {
                log(Status::Ok, "logEvents", &args.to_string());
            }
        };
        model.event_update(&mut sink)
    }

    /// fmi2CompletedIntegratorStep: (enterEventMode, terminateSimulation).
    pub fn completed_integrator_step(&mut self) -> Result<(bool, bool), String> {
        Ok((self.model.completed_integrator_step()?, false))
    }

    /// fmi2GetRealStatus: only fmi2LastSuccessfulTime (kind 2) is available.
    pub fn get_real_status(&self, kind: i32) -> Result<(Status, f64), String> {
        if kind == 2 {
            Ok((Status::Ok, self.model.time()))
        } else {
            Ok((Status::Discard, 0.0))
        }
    }

    /// fmi2GetBooleanStatus: only fmi2Terminated (kind 3) is available; never true.
    pub fn get_boolean_status(&self, kind: i32) -> Result<(Status, bool), String> {
        if kind == 3 {
            Ok((Status::Ok, false))
        } else {
            Ok((Status::Discard, false))
        }
    }

    fn find_snapshot(&self, h: Handle) -> Result<usize, String> {
        self.snapshots
            .iter()
            .position(|s| &**s as *const Snapshot<M> as Handle == h)
            .ok_or_else(|| format!("FMU state {h:#x} does not belong to this instance"))
    }

    fn store_snapshot(
        &mut self,
        existing: Option<Handle>,
        snap: Snapshot<M>,
    ) -> Result<Handle, String> {
        match existing {
            Some(h) => {
                let i = self.find_snapshot(h)?;
                *self.snapshots[i] = snap;
                Ok(h)
            }
            None => {
                let b = Box::new(snap);
                let h = &*b as *const Snapshot<M> as Handle;
                self.snapshots.push(b);
                Ok(h)
            }
        }
    }

    /// fmi2GetFMUstate: a new state, or `existing` overwritten.
    pub fn get_fmu_state(&mut self, existing: Option<Handle>) -> Result<Handle, String> {
        let snap = Snapshot {
            model: self.model.clone(),
            state: self.state,
        };
        self.store_snapshot(existing, snap)
    }

    /// fmi2SetFMUstate.
    pub fn set_fmu_state(&mut self, h: Handle) -> CallResult {
        let i = self.find_snapshot(h)?;
        let snap = &self.snapshots[i];
        self.model = snap.model.clone();
        self.state = snap.state;
        Ok(Status::Ok)
    }

    /// fmi2FreeFMUstate.
    pub fn free_fmu_state(&mut self, h: Handle) -> CallResult {
        let i = self.find_snapshot(h)?;
        self.snapshots.swap_remove(i);
        Ok(Status::Ok)
    }

    /// The bytes of a state (fmi2SerializedFMUstateSize and fmi2SerializeFMUstate).
    pub fn serialize_fmu_state(&self, h: Handle) -> Result<Vec<u8>, String> {
        let snap = &self.snapshots[self.find_snapshot(h)?];
        let mut w = Writer::default();
        w.u32(self.kind as u32);
        w.u32(snap.state.code());
        snap.model.save(&mut w);
        Ok(bytes::frame(M::GUID, &w.buf))
    }

    /// fmi2DeSerializeFMUstate: a new state, or `existing` overwritten.
    pub fn deserialize_fmu_state(
        &mut self,
        data: &[u8],
        existing: Option<Handle>,
    ) -> Result<Handle, String> {
        let payload = bytes::unframe(M::GUID, data)?;
        let mut r = Reader::new(payload);
        let kind = r.u32()?;
        if kind != self.kind as u32 {
            return Err(format!(
                "serialized FMU state is of interface {kind}, this instance is {:?} ({})",
                self.kind, self.kind as u32
            ));
        }
        let code = r.u32()?;
        // the states an instance of this interface can be in (and so can have saved)
        let reachable = |s: &State| match s {
            State::Instantiated | State::InitializationMode | State::Terminated | State::Error => {
                true
            }
            State::StepComplete => self.kind == Interface::CoSimulation,
            State::EventMode | State::ContinuousTimeMode => self.kind == Interface::ModelExchange,
            _ => false,
        };
        let state = State::from_code(code)
            .filter(reachable)
            .ok_or_else(|| format!("serialized FMU state has an invalid instance state {code}"))?;
        let model = M::load(&mut r)?;
        r.finish()?;
        self.store_snapshot(existing, Snapshot { model, state })
    }
}
