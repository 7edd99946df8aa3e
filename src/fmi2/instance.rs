//! One FMU instance: the state machine, value-reference checks, logging policy, the
//! experiment's time and stop time, and FMU states. Safe Rust, generic over the model; the
//! C ABI in `export.rs` turns pointers into the slices and strings this module takes.

use super::state::{Func, Scope, State};
use crate::fmi::bytes::{self, Reader, Writer};
use crate::fmi::model::{lookup, CoSimulation, EventInfo, Interface, Model, ModelExchange};
use crate::fmi::vars::{Causality, LogCategory, VarInfo, VarType};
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

/// What a call that did not fail answers (an error is the `Err` of [`CallResult`], so that
/// no successful path can report fmi2Error without moving to the Error state).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Done {
    Ok,
    /// fmi2Discard: the information asked for is not available (status functions).
    Discard,
}

impl From<Done> for Status {
    fn from(d: Done) -> Status {
        match d {
            Done::Ok => Status::Ok,
            Done::Discard => Status::Discard,
        }
    }
}

/// The result of an instance call: success, or an error message for the logger.
pub type CallResult = Result<Done, String>;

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

/// Where log messages go: (status, category, message). Built by the C layer around the
/// importer's logger callback.
pub type LogFn = Box<dyn Fn(Status, &str, &str)>;

/// A saved FMU state: the model and the instance state it was in.
#[derive(Clone, Debug)]
pub struct Snapshot<M> {
    pub model: M,
    pub state: State,
}

/// Opaque handle of an FMU state, as the C layer hands it out: a number drawn from a
/// per-instance counter (never an address), so a freed handle is never valid again.
pub type Handle = usize;

/// A model instance.
pub struct Instance<M: Model> {
    kind: Interface,
    log: LogFn,
    logging_on: bool,
    /// Whether each of the layer's [`LogCategory`]s is switched on.
    categories: [bool; LogCategory::ALL.len()],
    pub(crate) state: State,
    pub(crate) model: M,
    stop_time: Option<f64>,
    snapshots: Vec<(Handle, Snapshot<M>)>,
    /// The last handle handed out.
    last_handle: Handle,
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
            categories: [logging_on; LogCategory::ALL.len()],
            state: State::Instantiated,
            model: M::new(),
            stop_time: None,
            snapshots: Vec::new(),
            last_handle: 0,
        }
    }

    /// The current state.
    pub fn state(&self) -> State {
        self.state
    }

    #[inline]
    fn category_on(&self, category: LogCategory) -> bool {
        self.logging_on && self.categories[category as usize]
    }

    /// Logs `args` in `category` if it is switched on. Errors are always logged.
    pub fn log(&self, status: Status, category: LogCategory, args: fmt::Arguments<'_>) {
        if status >= Status::Error || self.category_on(category) {
            (self.log)(status, category.name(), &args.to_string());
        }
    }

    /// Logs an error and moves to the Error state (or keeps Fatal).
    pub fn fail(&mut self, msg: &str) -> Status {
        self.log(
            Status::Error,
            LogCategory::StatusError,
            format_args!("{msg}"),
        );
        if self.state != State::Fatal {
            self.state = State::Error;
        }
        Status::Error
    }

    /// Runs `f` if `func` is allowed in the current state; any error is logged and moves
    /// the instance to the Error state, as the standard prescribes for fmi2Error.
    #[inline]
    pub fn call(&mut self, func: Func, f: impl FnOnce(&mut Self) -> CallResult) -> Status {
        if self.category_on(LogCategory::Calls) {
            self.log(
                Status::Ok,
                LogCategory::Calls,
                format_args!("{}", func.name()),
            );
        }
        let wrong_interface = match func.scope() {
            Scope::ModelExchange => self.kind != Interface::ModelExchange,
            Scope::CoSimulation => self.kind != Interface::CoSimulation,
            Scope::Common => false,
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
            Ok(done) => done.into(),
            Err(msg) => self.fail(&format!("{}: {msg}", func.name())),
        }
    }

    /// fmi2SetDebugLogging.
    pub fn set_debug_logging(&mut self, on: bool, categories: &[&str]) -> CallResult {
        if categories.is_empty() {
            self.logging_on = on;
            self.categories = [on; LogCategory::ALL.len()];
            return Ok(Done::Ok);
        }
        let declared = M::DESCRIPTION.log_categories;
        for name in categories {
            if !declared.contains(name) {
                return Err(format!(
                    "unknown log category {name:?} (declared: {})",
                    declared.join(", ")
                ));
            }
            // a declared category the layer never logs in is accepted and has no effect
            if let Some(c) = LogCategory::ALL.iter().find(|c| c.name() == *name) {
                self.categories[*c as usize] = on;
            }
        }
        if on {
            self.logging_on = true;
        }
        Ok(Done::Ok)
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
        Ok(Done::Ok)
    }

    /// fmi2EnterInitializationMode.
    pub fn enter_initialization_mode(&mut self) -> CallResult {
        self.state = State::InitializationMode;
        Ok(Done::Ok)
    }

    /// fmi2ExitInitializationMode.
    pub fn exit_initialization_mode(&mut self) -> CallResult {
        self.model.exit_initialization_mode(self.kind)?;
        self.state = match self.kind {
            Interface::ModelExchange => State::EventMode,
            Interface::CoSimulation => State::StepComplete,
        };
        Ok(Done::Ok)
    }

    /// fmi2Terminate.
    pub fn terminate(&mut self) -> CallResult {
        self.state = State::Terminated;
        Ok(Done::Ok)
    }

    /// fmi2Reset: back to Instantiated with the start values. FMU states stay valid.
    pub fn reset(&mut self) -> CallResult {
        self.model = M::new();
        self.stop_time = None;
        self.state = State::Instantiated;
        Ok(Done::Ok)
    }

    #[inline]
    fn var(&self, ty: VarType, vr: u32) -> Result<&'static VarInfo, String> {
        lookup::<M>(ty, vr).ok_or_else(|| Self::no_var(ty, vr))
    }

    #[cold]
    fn no_var(ty: VarType, vr: u32) -> String {
        match M::DESCRIPTION.variables.iter().find(|v| v.vr == vr) {
            Some(v) => format!(
                "value reference {vr} is {} of type {:?}, not {ty:?}",
                v.name, v.ty
            ),
            None => format!("unknown value reference {vr} of type {ty:?}"),
        }
    }

    /// Ok if variable `v` may be set in the current state (FMI 2.0 section 4.2.4).
    #[inline]
    fn check_settable(&self, v: &VarInfo) -> Result<(), String> {
        if self.settable(v) {
            Ok(())
        } else {
            Err(self.not_settable(v))
        }
    }

    #[inline]
    fn settable(&self, v: &VarInfo) -> bool {
        v.settable_fmi2 & self.state.bit() != 0
    }

    #[cold]
    fn not_settable(&self, v: &VarInfo) -> String {
        format!(
            "{} ({:?} {:?}, initial {:?}) cannot be set in state {:?}",
            v.name, v.causality, v.variability, v.initial, self.state
        )
    }

    /// fmi2GetReal. No value leaves non-finite: a model that computes one answers an error
    /// that names the variable.
    #[inline]
    pub fn get_real(&mut self, vrs: &[u32], values: &mut [f64]) -> CallResult {
        // check every reference first, then let the model answer them in one go
        let time = M::DESCRIPTION.independent;
        let mut has_time = false;
        for vr in vrs {
            self.var(VarType::Real, *vr)?;
            has_time |= Some(*vr) == time;
        }
        if has_time {
            for (vr, out) in vrs.iter().zip(values.iter_mut()) {
                *out = if Some(*vr) == time {
                    self.model.time()
                } else {
                    self.model.get_real(*vr)?
                };
            }
        } else {
            self.model.get_reals(vrs, values)?;
        }
        Self::all_finite(vrs, values)
    }

    /// Ok if every value is finite, else an error naming the first variable that is not.
    #[inline]
    fn all_finite(vrs: &[u32], values: &[f64]) -> CallResult {
        if values.iter().all(|v| v.is_finite()) {
            Ok(Done::Ok)
        } else {
            Err(Self::non_finite(vrs, values))
        }
    }

    #[cold]
    fn non_finite(vrs: &[u32], values: &[f64]) -> String {
        let i = values.iter().position(|v| !v.is_finite()).unwrap_or(0);
        let (vr, v) = (vrs[i], values[i]);
        let name = lookup::<M>(VarType::Real, vr).map_or("?", |v| v.name);
        format!("{name} = {v} is not finite (the parameters are outside the model's range)")
    }

    /// fmi2GetInteger.
    pub fn get_integer(&mut self, vrs: &[u32], values: &mut [i32]) -> CallResult {
        for (vr, out) in vrs.iter().zip(values.iter_mut()) {
            self.var(VarType::Integer, *vr)?;
            *out = self.model.get_integer(*vr)?;
        }
        Ok(Done::Ok)
    }

    /// fmi2GetBoolean, into fmi2Boolean (C int) values.
    pub fn get_boolean(&mut self, vrs: &[u32], values: &mut [i32]) -> CallResult {
        for (vr, out) in vrs.iter().zip(values.iter_mut()) {
            self.var(VarType::Boolean, *vr)?;
            *out = self.model.get_boolean(*vr)? as i32;
        }
        Ok(Done::Ok)
    }

    /// fmi2GetString and fmi2SetString: this layer knows String variables only by their
    /// table entry.
    pub fn check_string_vrs(&self, vrs: &[u32]) -> CallResult {
        if vrs.is_empty() {
            return Ok(Done::Ok);
        }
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
            if !v.in_range(*value) {
                return Err(Self::out_of_range(v, *value));
            }
            self.model.set_real(*vr, *value)?;
        }
        Ok(Done::Ok)
    }

    #[cold]
    fn out_of_range(v: &VarInfo, value: f64) -> String {
        let show = |b: f64| {
            if b.is_finite() {
                b.to_string()
            } else {
                "-".into()
            }
        };
        format!(
            "{} = {value} is outside its range [{}, {}] (modelDescription.xml min and max)",
            v.name,
            show(v.min),
            show(v.max)
        )
    }

    /// fmi2SetInteger.
    pub fn set_integer(&mut self, vrs: &[u32], values: &[i32]) -> CallResult {
        for (vr, value) in vrs.iter().zip(values) {
            let v = self.var(VarType::Integer, *vr)?;
            self.check_settable(v)?;
            self.model.set_integer(*vr, *value)?;
        }
        Ok(Done::Ok)
    }

    /// fmi2SetBoolean, from fmi2Boolean (C int) values: any non-zero value is true.
    pub fn set_boolean(&mut self, vrs: &[u32], values: &[i32]) -> CallResult {
        for (vr, value) in vrs.iter().zip(values) {
            let v = self.var(VarType::Boolean, *vr)?;
            self.check_settable(v)?;
            self.model.set_boolean(*vr, *value != 0)?;
        }
        Ok(Done::Ok)
    }

    /// fmi2GetDirectionalDerivative: dv_unknown = J · dv_known, J\[i\]\[j\] = ∂unknown_i/∂known_j.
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
        Self::all_finite(unknowns, dv_unknown)
    }

    /// The sink through which the model reports events: formatted and logged only when
    /// logEvents is on.
    fn with_events<R>(
        &mut self,
        f: impl FnOnce(&mut M, crate::fmi::model::EventSink<'_>) -> R,
    ) -> R {
        let on = self.category_on(LogCategory::Events);
        let Instance { model, log, .. } = self;
        let mut sink = |args: fmt::Arguments<'_>| {
            if on {
                log(Status::Ok, LogCategory::Events.name(), &args.to_string());
            }
        };
        f(model, &mut sink)
    }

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

    fn find_snapshot(&self, h: Handle) -> Result<usize, String> {
        self.snapshots
            .iter()
            .position(|(k, _)| *k == h)
            .ok_or_else(|| {
                format!("FMU state {h:#x} does not belong to this instance (or was freed)")
            })
    }

    fn store_snapshot(
        &mut self,
        existing: Option<Handle>,
        snap: Snapshot<M>,
    ) -> Result<Handle, String> {
        if let Some(h) = existing {
            let i = self.find_snapshot(h)?;
            self.snapshots[i].1 = snap;
            return Ok(h);
        }
        // handles count up from 1 and are never reused; a wrap-around would take 2^64 calls
        self.last_handle = self.last_handle.wrapping_add(1).max(1);
        self.snapshots.push((self.last_handle, snap));
        Ok(self.last_handle)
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
        let snap = &self.snapshots[i].1;
        self.model = snap.model.clone();
        self.state = snap.state;
        Ok(Done::Ok)
    }

    /// fmi2FreeFMUstate.
    pub fn free_fmu_state(&mut self, h: Handle) -> CallResult {
        let i = self.find_snapshot(h)?;
        self.snapshots.swap_remove(i);
        Ok(Done::Ok)
    }

    /// The bytes of a state (fmi2SerializedFMUstateSize and fmi2SerializeFMUstate).
    pub fn serialize_fmu_state(&self, h: Handle) -> Result<Vec<u8>, String> {
        let snap = &self.snapshots[self.find_snapshot(h)?].1;
        let mut w = Writer::default();
        w.u32(self.kind as u32);
        w.u32(snap.state.code());
        snap.model.save(&mut w);
        Ok(bytes::frame(M::DESCRIPTION.guid, &w.buf))
    }

    /// Whether an instance of this interface in `state` can hold a model initialized for
    /// `initialized` (the cross-field invariant a serialized state must satisfy).
    fn consistent(&self, state: State, initialized: Option<Interface>) -> bool {
        let running = initialized == Some(self.kind);
        match state {
            State::Instantiated | State::InitializationMode => initialized.is_none(),
            State::StepComplete => self.kind == Interface::CoSimulation && running,
            State::EventMode | State::ContinuousTimeMode => {
                self.kind == Interface::ModelExchange && running
            }
            State::Terminated => running,
            State::Error => running || initialized.is_none(),
            _ => false,
        }
    }

    /// fmi2DeSerializeFMUstate: a new state, or `existing` overwritten. The bytes are
    /// untrusted: a state is accepted only if some run could have reached it.
    pub fn deserialize_fmu_state(
        &mut self,
        data: &[u8],
        existing: Option<Handle>,
    ) -> Result<Handle, String> {
        let payload = bytes::unframe(M::DESCRIPTION.guid, data)?;
        let mut r = Reader::new(payload);
        let kind = r.u32()?;
        if kind != self.kind as u32 {
            return Err(format!(
                "serialized FMU state is of interface {kind}, this instance is {:?} ({})",
                self.kind, self.kind as u32
            ));
        }
        let code = r.u32()?;
        let state = State::from_code(code)
            .ok_or_else(|| format!("serialized FMU state has an invalid instance state {code}"))?;
        let model = M::load(&mut r, self.kind)?;
        r.finish()?;
        if !self.consistent(state, model.initialized()) {
            return Err(format!(
                "serialized FMU state is inconsistent: instance state {state:?} with a model {}",
                match model.initialized() {
                    Some(i) => format!("initialized for {i:?}"),
                    None => "not initialized".into(),
                }
            ));
        }
        self.store_snapshot(existing, Snapshot { model, state })
    }
}

impl<M: CoSimulation> Instance<M> {
    /// fmi2DoStep: the step must start at the FMU's time (to rounding), have h > 0, end at a
    /// finite time and at or before a defined stop time.
    #[inline]
    pub fn do_step(&mut self, t: f64, h: f64) -> CallResult {
        let t_end = t + h;
        if !(t_end.is_finite() && h > 0.0) {
            return Err(format!(
                "currentCommunicationPoint = {t} and communicationStepSize = {h} must be finite, h > 0, and end at a finite time"
            ));
        }
        let now = self.model.time();
        // a master that adds h as the FMU does passes the FMU's time exactly
        if t != now && (t - now).abs() > time_slack(t, now) {
            return Err(format!(
                "currentCommunicationPoint = {t} is not the FMU's current time {now}"
            ));
        }
        if let Some(stop) = self.stop_time {
            if t_end > stop + time_slack(t_end, stop) {
                return Err(format!(
                    "the step to {t_end} passes the defined stopTime = {stop}"
                ));
            }
        }
        self.with_events(|model, sink| model.do_step(t_end, sink))?;
        Ok(Done::Ok)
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
        Self::all_finite(vrs, values)
    }

    /// fmi2SetRealInputDerivatives.
    pub fn set_input_derivatives(
        &mut self,
        vrs: &[u32],
        orders: &[i32],
        values: &[f64],
    ) -> CallResult {
        for ((vr, order), value) in vrs.iter().zip(orders).zip(values) {
            let v = self.var(VarType::Real, *vr)?;
            if v.causality != Causality::Input {
                return Err(format!("{} is not an input", v.name));
            }
            if !value.is_finite() {
                return Err(format!(
                    "the derivative of {} must be finite, not {value}",
                    v.name
                ));
            }
            self.model.set_input_derivative(*vr, *order, *value)?;
        }
        Ok(Done::Ok)
    }
}

impl<M: ModelExchange> Instance<M> {
    /// fmi2SetTime.
    pub fn set_time(&mut self, t: f64) -> CallResult {
        if !t.is_finite() {
            return Err(format!("time = {t} must be finite"));
        }
        self.model.set_time(t)?;
        Ok(Done::Ok)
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
        Self::check_nx(x.len(), M::DESCRIPTION.n_states, "nx")?;
        if let Some(v) = x.iter().find(|v| !v.is_finite()) {
            return Err(format!("continuous state value {v} must be finite"));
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
        f: fn(&mut M, &mut [f64]) -> Result<(), String>,
    ) -> CallResult {
        Self::check_nx(x.len(), n, what)?;
        f(&mut self.model, x)?;
        match x.iter().position(|v| !v.is_finite()) {
            None => Ok(Done::Ok),
            Some(i) => Err(format!("{what}: element {i} is {} (not finite)", x[i])),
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
        self.state = State::EventMode;
        Ok(Done::Ok)
    }

    /// fmi2EnterContinuousTimeMode.
    pub fn enter_continuous_time_mode(&mut self) -> CallResult {
        self.state = State::ContinuousTimeMode;
        Ok(Done::Ok)
    }

    /// fmi2NewDiscreteStates.
    pub fn new_discrete_states(&mut self) -> Result<EventInfo, String> {
        self.with_events(|model, sink| model.event_update(sink))
    }

    /// fmi2CompletedIntegratorStep: (enterEventMode, terminateSimulation).
    pub fn completed_integrator_step(&mut self) -> Result<(bool, bool), String> {
        let enter = self.with_events(|model, sink| model.completed_integrator_step(sink))?;
        Ok((enter, false))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fmi::vars::{Initial, Variability};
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
            let i = fresh::<ParachuteModel>(kind);
            for st in State::ALL {
                for init in [None, Some(Cs), Some(Me)] {
                    let want = reachable.contains(&(kind, st, init));
                    assert_eq!(i.consistent(st, init), want, "{kind:?} {st:?} {init:?}");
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
