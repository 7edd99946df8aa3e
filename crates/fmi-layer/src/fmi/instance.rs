//! One FMU instance of any FMI version: the state machine, value-reference checks, logging
//! policy, the experiment's time and stop time, and FMU states. Safe Rust, generic over the
//! model and over the FMI version ([`Version`]: its states and its table of functions); each
//! version's C ABI turns pointers into the slices and strings this module takes.

use super::bytes::{self, Reader, Writer};
pub use super::call::{CallError, CallResult, Done};
use super::error::Shortest;
use super::model::{lookup, Interface, Model, Report};
use super::vars::{LogCategory, VarInfo, VarType};
use std::fmt;

mod cs;
mod me;
mod types;
pub use types::{CsOptions, Handle, Instance, LogFn, Snapshot, Status, Version};

impl<M: Model, V: Version> Instance<M, V> {
    /// A new instance in state Instantiated with the model's start values.
    pub fn new(kind: Interface, log: LogFn, logging_on: bool) -> Self {
        Instance {
            kind,
            log,
            logging_on,
            categories: [logging_on; LogCategory::ALL.len()],
            state: V::INSTANTIATED,
            model: M::new(),
            stop_time: None,
            snapshots: Vec::new(),
            last_handle: 0,
            cs_options: CsOptions::default(),
            me_floor: None,
            warned: false,
        }
    }

    /// The current state.
    pub fn state(&self) -> V::State {
        self.state
    }

    /// The interface the instance was instantiated for.
    pub fn interface(&self) -> Interface {
        self.kind
    }

    /// The model, as the layer's checks leave it.
    pub fn model(&self) -> &M {
        &self.model
    }

    /// The model, to change behind the layer's checks (for tests that reach states no
    /// host call can).
    pub fn model_mut(&mut self) -> &mut M {
        &mut self.model
    }

    /// The stop time of the experiment, if the host gave one.
    pub fn stop_time(&self) -> Option<f64> {
        self.stop_time
    }

    #[inline]
    /// Whether the host has switched log category `category` on.
    pub fn category_on(&self, category: LogCategory) -> bool {
        self.logging_on && self.categories[category as usize]
    }

    /// Logs `args` in `category` if it is switched on. Errors are always logged.
    pub fn log(&self, status: Status, category: LogCategory, args: fmt::Arguments<'_>) {
        if status >= Status::Error || self.category_on(category) {
            (self.log)(status, category.name(), &args.to_string());
        }
    }

    /// Logs an error and moves to the state the version prescribes after an error.
    pub fn fail(&mut self, msg: &str) -> Status {
        self.log(
            Status::Error,
            LogCategory::StatusError,
            format_args!("{msg}"),
        );
        self.state = V::failed(self.state);
        Status::Error
    }

    /// Runs `f` if `func` is allowed in the current state; any error is logged and moves
    /// the instance to the state the standard prescribes after an error.
    #[inline]
    pub fn call(&mut self, func: V::Func, f: impl FnOnce(&mut Self) -> CallResult) -> Status {
        // the name only on the paths that print it (it is a table lookup)
        let name = || V::name(func);
        if self.category_on(LogCategory::Calls) {
            self.log(Status::Ok, LogCategory::Calls, format_args!("{}", name()));
        }
        if !V::of_interface(func, self.kind) {
            let msg = format!(
                "{}: illegal call sequence (not a function of {:?})",
                name(),
                self.kind
            );
            return self.fail(&msg);
        }
        if !V::allowed_in(func, self.state) {
            let msg = format!(
                "{}: illegal call sequence (not allowed in state {:?})",
                name(),
                self.state
            );
            return self.fail(&msg);
        }
        self.warned = false;
        match f(self) {
            // the computation goes on outside the validated range: the standard's Warning
            Ok(Done::Ok) if self.warned => Status::Warning,
            Ok(done) => done.into(),
            Err(msg) => self.fail(&format!("{}: {msg}", name())),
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
        if let Some(name) = categories.iter().find(|n| !declared.contains(n)) {
            return Err(CallError::Argument(format!(
                "unknown log category {name:?} (declared: {})",
                declared.join(", ")
            )));
        }
        // FMI 2.0 §2.1.5 (and FMI 3.0's fmi3SetDebugLogging): with loggingOn and
        // categories, only those are logged; without loggingOn, all but those
        self.logging_on = true;
        self.categories = [!on; LogCategory::ALL.len()];
        for name in categories {
            // a declared category the layer never logs in is accepted and has no effect
            if let Some(c) = LogCategory::ALL.iter().find(|c| c.name() == *name) {
                self.categories[*c as usize] = on;
            }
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
            return Err(CallError::Argument(format!(
                "startTime = {start} must be finite"
            )));
        }
        if let Some(tol) = tolerance {
            if !(tol.is_finite() && tol > 0.0) {
                return Err(CallError::Argument(format!(
                    "tolerance = {tol} must be finite and > 0"
                )));
            }
        }
        if let Some(stop) = stop {
            if !(stop.is_finite() && stop >= start) {
                return Err(CallError::Argument(format!(
                    "stopTime = {stop} must be finite and >= startTime = {start}"
                )));
            }
        }
        self.model.setup_experiment(start, tolerance)?;
        self.stop_time = stop;
        Ok(Done::Ok)
    }

    /// fmi2EnterInitializationMode.
    pub fn enter_initialization_mode(&mut self) -> CallResult {
        self.state = V::INITIALIZATION_MODE;
        Ok(Done::Ok)
    }

    /// fmi2ExitInitializationMode.
    pub fn exit_initialization_mode(&mut self) -> CallResult {
        let kind = self.kind;
        self.with_events(|model, sink| model.exit_initialization_mode(kind, sink))?;
        self.state = V::initialized(self.kind);
        self.me_floor = None;
        Ok(Done::Ok)
    }

    /// fmi2Terminate.
    pub fn terminate(&mut self) -> CallResult {
        self.state = V::TERMINATED;
        Ok(Done::Ok)
    }

    /// fmi2Reset: back to Instantiated with the start values. FMU states stay valid.
    pub fn reset(&mut self) -> CallResult {
        self.model = M::new();
        self.stop_time = None;
        self.me_floor = None;
        self.state = V::INSTANTIATED;
        Ok(Done::Ok)
    }

    #[inline]
    fn var(&self, ty: VarType, vr: u32) -> Result<&'static VarInfo, CallError> {
        lookup::<M>(ty, vr).ok_or_else(|| CallError::Variable(Self::no_var(ty, vr)))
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
    pub(crate) fn check_settable(&self, v: &VarInfo) -> Result<(), CallError> {
        if self.settable(v) {
            Ok(())
        } else {
            Err(CallError::Variable(self.not_settable(v)))
        }
    }

    #[inline]
    pub(crate) fn settable(&self, v: &VarInfo) -> bool {
        V::settable(v) & V::bit(self.state) != 0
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
        // a co-simulation master's hot path
        if self.model.cached_reals(vrs, values) {
            return Self::all_finite(vrs, values);
        }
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
            Err(CallError::Variable(Self::non_finite(vrs, values)))
        }
    }

    #[cold]
    fn non_finite(vrs: &[u32], values: &[f64]) -> String {
        let i = values.iter().position(|v| !v.is_finite()).unwrap_or(0);
        let (vr, v) = (vrs[i], values[i]);
        let name = lookup::<M>(VarType::Real, vr).map_or("?", |v| v.name);
        format!(
            "{name} = {v} is not finite: the parameters, inputs or states are outside the \
             model's range"
        )
    }

    /// fmi2GetInteger (Integer and Enumeration variables alike).
    pub fn get_integer(&mut self, vrs: &[u32], values: &mut [i32]) -> CallResult {
        self.get_int(vrs, values, None)
    }

    /// The values of Integer variables (`enumeration` Some(false)), Enumerations (Some(true))
    /// or both (None): FMI 3.0 reads Integer as Int32 and Enumeration as Int64.
    pub fn get_int<T: From<i32>>(
        &mut self,
        vrs: &[u32],
        values: &mut [T],
        enumeration: Option<bool>,
    ) -> CallResult {
        for (vr, out) in vrs.iter().zip(values.iter_mut()) {
            self.int_var(*vr, enumeration)?;
            *out = self.model.get_integer(*vr)?.into();
        }
        Ok(Done::Ok)
    }

    /// An Integer variable, an Enumeration or either (see [`Self::get_int`]).
    fn int_var(&self, vr: u32, enumeration: Option<bool>) -> Result<&'static VarInfo, CallError> {
        let v = self.var(VarType::Integer, vr)?;
        match enumeration {
            Some(e) if e != v.declared_type.is_some() => Err(CallError::Variable(format!(
                "value reference {vr} is {}, not of type {}",
                v.name,
                if e { "Enumeration" } else { "Integer" }
            ))),
            _ => Ok(v),
        }
    }

    /// fmi2GetBoolean and fmi3GetBoolean, into C int or C bool values.
    pub fn get_boolean<T: From<bool>>(&mut self, vrs: &[u32], values: &mut [T]) -> CallResult {
        for (vr, out) in vrs.iter().zip(values.iter_mut()) {
            self.var(VarType::Boolean, *vr)?;
            *out = self.model.get_boolean(*vr)?.into();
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
        Err(CallError::Variable(
            "String variables are not supported by this model".into(),
        ))
    }

    /// A getter or setter of a type (`what`) the model has no variable of: nothing to do
    /// for no value references, else an error that names the first.
    pub fn no_variables(&self, what: &str, vrs: &[u32]) -> CallResult {
        match vrs.first() {
            None => Ok(Done::Ok),
            Some(vr) => Err(CallError::Variable(format!(
                "value reference {vr}: this model has no {what} variables"
            ))),
        }
    }

    /// fmi2SetReal.
    pub fn set_real(&mut self, vrs: &[u32], values: &[f64]) -> CallResult {
        self.all_or_nothing(vrs.len(), |i| {
            for (vr, value) in vrs.iter().zip(values) {
                let v = i.var(VarType::Real, *vr)?;
                i.check_settable(v)?;
                if !v.in_range(*value) {
                    return Err(CallError::Variable(Self::out_of_range(v, *value)));
                }
                i.model.set_real(*vr, *value)?;
            }
            Ok(Done::Ok)
        })
    }

    /// Runs `set`, a setter of `n` values; if it fails, the model is as it was before the
    /// call (a refused write changes nothing). A single value needs no copy: every check
    /// comes before the model takes it.
    #[inline]
    fn all_or_nothing(
        &mut self,
        n: usize,
        set: impl FnOnce(&mut Self) -> CallResult,
    ) -> CallResult {
        if n <= 1 {
            return set(self);
        }
        let before = self.model.clone();
        let result = set(self);
        if result.is_err() {
            self.model = before;
        }
        result
    }

    #[cold]
    fn out_of_range(v: &VarInfo, value: f64) -> String {
        let show = |b: f64| {
            if b.is_finite() {
                Shortest(b).to_string()
            } else {
                "-".into()
            }
        };
        format!(
            "{} = {} is outside its range [{}, {}] (modelDescription.xml min and max)",
            v.name,
            Shortest(value),
            show(v.min),
            show(v.max)
        )
    }

    /// fmi2SetInteger (Integer and Enumeration variables alike).
    pub fn set_integer(&mut self, vrs: &[u32], values: &[i32]) -> CallResult {
        self.set_int(vrs, values, None)
    }

    /// Sets Integer variables, Enumerations or both (see [`Self::get_int`]); a value beyond
    /// the 32 bits the models hold is refused.
    pub fn set_int<T: Copy + TryInto<i32> + fmt::Display>(
        &mut self,
        vrs: &[u32],
        values: &[T],
        enumeration: Option<bool>,
    ) -> CallResult {
        self.all_or_nothing(vrs.len(), |i| {
            for (vr, value) in vrs.iter().zip(values) {
                let v = i.int_var(*vr, enumeration)?;
                i.check_settable(v)?;
                let Ok(x) = (*value).try_into() else {
                    return Err(CallError::Variable(format!(
                        "{} = {value} is not one of its values",
                        v.name
                    )));
                };
                i.model.set_integer(*vr, x)?;
            }
            Ok(Done::Ok)
        })
    }

    /// fmi2SetBoolean and fmi3SetBoolean, from C int or C bool values read as bytes: any
    /// non-zero value is true.
    pub fn set_boolean<T: Copy + Into<i32>>(&mut self, vrs: &[u32], values: &[T]) -> CallResult {
        self.all_or_nothing(vrs.len(), |i| {
            for (vr, value) in vrs.iter().zip(values) {
                let v = i.var(VarType::Boolean, *vr)?;
                i.check_settable(v)?;
                i.model.set_boolean(*vr, (*value).into() != 0)?;
            }
            Ok(Done::Ok)
        })
    }

    /// fmi2GetDirectionalDerivative and fmi3GetDirectionalDerivative:
    /// dv_unknown = J · dv_known, J\[i\]\[j\] = ∂unknown_i/∂known_j.
    pub fn directional_derivative(
        &mut self,
        unknowns: &[u32],
        knowns: &[u32],
        dv_known: &[f64],
        dv_unknown: &mut [f64],
    ) -> CallResult {
        self.check_partials(unknowns, knowns, dv_known)?;
        for (u, out) in unknowns.iter().zip(dv_unknown.iter_mut()) {
            let mut sum = 0.0;
            for (k, dv) in knowns.iter().zip(dv_known) {
                sum += self.model.partial_derivative(*u, *k)? * dv;
            }
            *out = sum;
        }
        Self::all_finite(unknowns, dv_unknown)
    }

    /// fmi3GetAdjointDerivative: sensitivity = seedᵀ · J, the transpose of
    /// [`Self::directional_derivative`]'s product (`seed` has one value per unknown,
    /// `sensitivity` one per known).
    pub fn adjoint_derivative(
        &mut self,
        unknowns: &[u32],
        knowns: &[u32],
        seed: &[f64],
        sensitivity: &mut [f64],
    ) -> CallResult {
        self.check_partials(unknowns, knowns, seed)?;
        for (k, out) in knowns.iter().zip(sensitivity.iter_mut()) {
            let mut sum = 0.0;
            for (u, s) in unknowns.iter().zip(seed) {
                sum += s * self.model.partial_derivative(*u, *k)?;
            }
            *out = sum;
        }
        Self::all_finite(knowns, sensitivity)
    }

    /// The references of a partial-derivative call are Real variables; the seed is finite.
    fn check_partials(&self, unknowns: &[u32], knowns: &[u32], seed: &[f64]) -> CallResult {
        for vr in unknowns.iter().chain(knowns) {
            self.var(VarType::Real, *vr)?;
        }
        match seed.iter().find(|v| !v.is_finite()) {
            Some(v) => Err(CallError::Variable(format!("the seed contains {v}"))),
            None => Ok(Done::Ok),
        }
    }

    /// The sink through which the model reports events: formatted and logged only when
    /// logEvents is on.
    /// Co-Simulation's Event Mode update: the model takes the discrete inputs set at the
    /// current instant ([`Model::commit_instant`]).
    pub fn commit_instant(&mut self) -> Result<(), CallError> {
        self.with_events(|model, sink| model.commit_instant(sink))?;
        Ok(())
    }

    fn with_events<R>(
        &mut self,
        f: impl FnOnce(&mut M, crate::fmi::model::EventSink<'_>) -> R,
    ) -> R {
        let on = [
            self.category_on(LogCategory::Events),
            self.category_on(LogCategory::StatusWarning),
        ];
        let Instance {
            model, log, warned, ..
        } = self;
        let mut sink = |report: Report, args: fmt::Arguments<'_>| {
            let (status, category) = match report {
                Report::Event => (Status::Ok, LogCategory::Events),
                Report::Warning => (Status::Warning, LogCategory::StatusWarning),
            };
            // a warning sets the call's status whether or not its category is logged
            *warned |= report == Report::Warning;
            if on[usize::from(report == Report::Warning)] {
                log(status, category.name(), &args.to_string());
            }
        };
        f(model, &mut sink)
    }

    fn find_snapshot(&self, h: Handle) -> Result<usize, CallError> {
        self.snapshots
            .iter()
            .position(|(k, _)| *k == h)
            .ok_or_else(|| {
                CallError::FmuState(format!(
                    "FMU state {h:#x} does not belong to this instance (or was freed)"
                ))
            })
    }

    fn store_snapshot(
        &mut self,
        existing: Option<Handle>,
        snap: Snapshot<M, V::State>,
    ) -> Result<Handle, CallError> {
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
    pub fn get_fmu_state(&mut self, existing: Option<Handle>) -> Result<Handle, CallError> {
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
        self.me_floor = None;
        Ok(Done::Ok)
    }

    /// fmi2FreeFMUstate.
    pub fn free_fmu_state(&mut self, h: Handle) -> CallResult {
        let i = self.find_snapshot(h)?;
        self.snapshots.swap_remove(i);
        Ok(Done::Ok)
    }

    /// The bytes of a state (fmi2SerializedFMUstateSize and fmi2SerializeFMUstate).
    pub fn serialize_fmu_state(&self, h: Handle) -> Result<Vec<u8>, CallError> {
        let snap = &self.snapshots[self.find_snapshot(h)?].1;
        let mut w = Writer::default();
        w.u32(self.kind as u32);
        w.u32(V::code(snap.state));
        snap.model.save(&mut w);
        Ok(bytes::frame(M::DESCRIPTION.guid, &w.buf))
    }

    /// fmi2DeSerializeFMUstate: a new state, or `existing` overwritten. The bytes are
    /// untrusted: a state is accepted only if some run could have reached it.
    pub fn deserialize_fmu_state(
        &mut self,
        data: &[u8],
        existing: Option<Handle>,
    ) -> Result<Handle, CallError> {
        let payload = bytes::unframe(M::DESCRIPTION.guid, data)?;
        let mut r = Reader::new(payload);
        let kind = r.u32()?;
        if kind != self.kind as u32 {
            return Err(CallError::FmuState(format!(
                "serialized FMU state is of interface {kind}, this instance is {:?} ({})",
                self.kind, self.kind as u32
            )));
        }
        let code = r.u32()?;
        let state = V::from_code(code).ok_or_else(|| {
            CallError::FmuState(format!(
                "serialized FMU state has an invalid instance state {code}"
            ))
        })?;
        let model = M::load(&mut r, self.kind)?;
        r.finish()?;
        if !V::consistent(state, self.kind, model.initialized()) {
            return Err(CallError::FmuState(format!(
                "serialized FMU state is inconsistent: instance state {state:?} with a model {}",
                match model.initialized() {
                    Some(i) => format!("initialized for {i:?}"),
                    None => "not initialized".into(),
                }
            )));
        }
        let event_mode = state == V::EVENT_MODE && self.kind == Interface::CoSimulation;
        if event_mode && !self.cs_options.event_mode_used {
            return Err(CallError::FmuState(
                "serialized FMU state is in Event Mode, which this Co-Simulation \
                 instance cannot enter (it was instantiated without eventModeUsed)"
                    .into(),
            ));
        }
        self.store_snapshot(existing, Snapshot { model, state })
    }
}
