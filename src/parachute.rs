//! The parachute model behind the generic FMI layer: maps value references (generated from
//! modelDescription.xml) to the physics core. Like a Reference-FMU's `model.c`, it knows the
//! variables but not the C ABI.
//!
//! The model is in one `Phase` at a time: before initialization ends (`Setup`), as
//! Co-Simulation (`Cs`, with the precomputed descent) or as Model Exchange (`Me`, with the
//! importer's states). Each phase holds exactly what it needs, so no path has to assume that
//! something exists, and a deserialized state can only be one of these.

use crate::canopy;
use crate::fmi::bytes::{ReadError, Reader, Writer};
use crate::fmi::model::{
    CoSimulation, Error, EventInfo, EventSink, Interface, Model, ModelExchange, Reason,
};
use crate::fmi::vars::{Description, VarType};
use crate::parachute_description::{block_vr, vr, Params, DESCRIPTION};
use crate::physics::derivatives::{partials, staged_dCDA_dparams, At, Known};
use crate::physics::rules::{steady_factor, ParamError};
use crate::physics::trajectory::DEFAULT_RTOL;
use crate::physics::{Inputs, Parachute, Sample, Trajectory};

mod event_text;
mod me;
mod outputs;
mod state;

use me::Me;
use outputs::{
    cached, calculated, finite, in_validity_range, indicators_on, is_calculated, not_finite,
    on_stack, output, point_of, stage_output, time_derivative, velocity_in_range, Point, CACHED,
};

/// The model's FMI 2.0 functions without C names, for hosts that link it in-process (tests,
/// benchmarks). The FMU binary (fmus/parachute) exports the same functions under their C
/// names with `export_fmi2!(ParachuteModel: CoSimulation, ModelExchange)`.
pub mod fmi2 {
    crate::export_fmi2!(in_process super::ParachuteModel: CoSimulation, ModelExchange);
}

/// The same for FMI 3.0 (`export_fmi3!`).
pub mod fmi3 {
    crate::export_fmi3!(in_process super::ParachuteModel: CoSimulation, ModelExchange);
}

/// What the parameters (the generated record, as the user set them) give the physics.
impl Params {
    fn inputs(&self) -> Inputs {
        let c = self.canopy_block();
        Inputs::new(
            &c.choice(),
            self.m,
            self.V0,
            c.V_s,
            self.rho,
            self.g,
            self.SF,
        )
    }

    fn parachute(&self) -> Result<Parachute, Error> {
        Parachute::new(&self.inputs()).map_err(Error::physics)
    }

    /// The descent, its filling phase integrated at the FMU's own tolerance.
    fn trajectory(&self) -> Result<Trajectory, Error> {
        Trajectory::new(self.parachute()?, DEFAULT_RTOL).map_err(Error::physics)
    }
}

/// Where the model is in its life.
#[derive(Clone, Debug)]
enum Phase {
    /// Before initialization ends. The descent is built on the first Get (initialization
    /// mode) and kept, as is a failure to build it, until a parameter changes.
    Setup(Option<Result<Trajectory, Error>>),
    /// Co-Simulation: the precomputed descent and the outputs at the current time.
    Cs(Cs),
    /// Model Exchange: the importer integrates the states.
    Me(Me),
}

/// Co-Simulation after initialization.
#[derive(Clone, Debug)]
struct Cs {
    traj: Trajectory,
    /// Current (absolute) time \[s\].
    t: f64,
    /// The outputs at `t`.
    s: Sample,
    /// The node interval of the last sample (a forward march pays no search).
    cursor: usize,
    /// The first event instant after `t`, since line stretch \[s\]
    /// ([`Trajectory::next_event_after`]).
    next_event: f64,
}

impl Cs {
    fn new(traj: Trajectory, start_time: f64, t: f64) -> Cs {
        let mut cursor = 0;
        let s = traj.sample(t - start_time, &mut cursor);
        let next_event = traj.next_event_after(t - start_time);
        Cs {
            traj,
            t,
            s,
            cursor,
            next_event,
        }
    }

    fn point(&self) -> Point {
        point_of(&self.traj, &self.s)
    }
}

/// The FMU's model: parameters, experiment and phase.
#[derive(Clone, Debug)]
pub struct ParachuteModel {
    params: Params,
    /// Line stretch \[s\].
    start_time: f64,
    /// The importer's tolerance (fmi2SetupExperiment), kept so that a state restores what
    /// was set. The descent never uses it: the FMU integrates the filling phase at its own
    /// DEFAULT_RTOL, so Co-Simulation gives the same values whatever an importer passes.
    tolerance: f64,
    phase: Phase,
}

fn not_me() -> Error {
    Error::Phase("not in Model Exchange")
}

impl ParachuteModel {
    /// The descent being set up (built on first use, a failure remembered).
    fn setup_trajectory(&mut self) -> Result<&Trajectory, Error> {
        let Phase::Setup(built) = &mut self.phase else {
            return Err(Error::Phase("initialization has ended"));
        };
        let params = &self.params;
        built
            .get_or_insert_with(|| params.trajectory())
            .as_ref()
            .map_err(Clone::clone)
    }

    /// The descent set up, moved out of the setup phase (which is left empty): initialization
    /// ends with it, and copying its nodes would cost as much as a tenth of building them.
    fn take_trajectory(&mut self) -> Result<Trajectory, Error> {
        self.setup_trajectory()?;
        match std::mem::replace(&mut self.phase, Phase::Setup(None)) {
            Phase::Setup(Some(Ok(traj))) => Ok(traj),
            other => {
                self.phase = other;
                Err(Error::Phase("initialization has ended"))
            }
        }
    }

    /// The values at the current instant.
    #[inline]
    fn point(&mut self) -> Result<Point, Error> {
        let start = self.start_time;
        match &self.phase {
            Phase::Cs(cs) => Ok(cs.point()),
            Phase::Me(me) => Ok(me.point(start)),
            Phase::Setup(_) => {
                let tr = self.setup_trajectory()?;
                Ok(point_of(tr, &tr.sample(0.0, &mut 0)))
            }
        }
    }

    /// The effective parameters.
    fn parachute(&mut self) -> Result<Parachute, Error> {
        match &self.phase {
            Phase::Cs(cs) => Ok(cs.traj.p),
            Phase::Me(me) => Ok(me.p),
            Phase::Setup(_) => Ok(self.setup_trajectory()?.p),
        }
    }

    /// The event indicator `r` (z_shock or z_steady): in Model Exchange the importer's,
    /// else the values Model Exchange has on the exact descent (see [`indicators_on`]).
    fn indicator(&mut self, r: u32) -> Result<f64, Error> {
        let start = self.start_time;
        let z = match &self.phase {
            Phase::Me(me) => me.indicators(start),
            Phase::Cs(cs) => indicators_on(&cs.traj, &cs.s),
            Phase::Setup(_) => {
                let tr = self.setup_trajectory()?;
                indicators_on(tr, &tr.sample(0.0, &mut 0))
            }
        };
        Ok(z[usize::from(r == vr::z_steady)])
    }

    /// Whether the opening lies where Eq. 2 is validated: line stretch (V0) and the mass
    /// ratio. A later stage's start outside it is warned about at its cut, and does not
    /// change the flag: a reefed design's fill constants are the user's, from tests.
    fn in_validity_range(&mut self) -> Result<bool, Error> {
        Ok(in_validity_range(&self.parachute()?))
    }

    fn me(&mut self) -> Result<&mut Me, Error> {
        match &mut self.phase {
            Phase::Me(me) => Ok(me),
            _ => Err(not_me()),
        }
    }

    /// A parameter changed: what was built from the old values is gone.
    fn invalidate(&mut self) {
        self.phase = Phase::Setup(None);
    }
}

/// The physics' rule for the value of Real parameter `r` (the layer has checked the XML's
/// range, which cannot say "> 0" or "> 1").
fn checked_real(r: u32, v: f64) -> Result<f64, ParamError> {
    match r {
        vr::SF => steady_factor(v),
        _ => canopy::checked_real(&[block_vr::canopy], DESCRIPTION.lookup, r, v),
    }
}

impl Model for ParachuteModel {
    const DESCRIPTION: &'static Description = &DESCRIPTION;

    fn new() -> Self {
        ParachuteModel {
            params: Params::START,
            start_time: 0.0,
            tolerance: DEFAULT_RTOL,
            phase: Phase::Setup(None),
        }
    }

    #[inline]
    fn get_real(&mut self, r: u32) -> Result<f64, Error> {
        if let Some(v) = self.params.real(r) {
            return Ok(v);
        }
        Ok(match r {
            _ if is_calculated(r) => {
                let p = self.parachute()?;
                let found = calculated(&p).into_iter().find(|(v, _)| *v == r);
                found.map_or_else(|| Err(Error::NoValue(VarType::Real, r)), |(_, v)| Ok(v))?
            }
            vr::z_shock | vr::z_steady => self.indicator(r)?,
            _ => output(&self.point()?, r)?,
        })
    }

    #[inline]
    fn cached_reals(&self, vrs: &[u32], values: &mut [f64]) -> bool {
        let Phase::Cs(cs) = &self.phase else {
            return false;
        };
        let row = cached(&cs.s);
        for (r, out) in vrs.iter().zip(values.iter_mut()) {
            match row.get(r.wrapping_sub(CACHED[0]) as usize) {
                Some(v) => *out = *v,
                None => return false,
            }
        }
        true
    }

    fn get_integer(&mut self, r: u32) -> Result<i32, Error> {
        match self.params.integer(r) {
            Some(v) => Ok(v),
            // at most 4
            None if r == vr::stage => Ok(self.point()?.stage as i32),
            None => Err(Error::NoValue(VarType::Integer, r)),
        }
    }

    fn get_boolean(&mut self, r: u32) -> Result<bool, Error> {
        match self.params.boolean(r) {
            Some(v) => Ok(v),
            None if r == vr::steady => Ok(self.point()?.steady),
            None if r == vr::in_validity_range => self.in_validity_range(),
            None => Err(Error::NoValue(VarType::Boolean, r)),
        }
    }

    fn set_real(&mut self, r: u32, v: f64) -> Result<(), Error> {
        let slot = self.params.real_mut(r);
        *slot.ok_or(Error::NotSettable(VarType::Real, r))? =
            checked_real(r, v).map_err(Error::invalid)?;
        self.invalidate();
        Ok(())
    }

    fn set_integer(&mut self, r: u32, v: i32) -> Result<(), Error> {
        let slot = self.params.integer_mut(r);
        *slot.ok_or(Error::NotSettable(VarType::Integer, r))? =
            canopy::checked_integer(&[block_vr::canopy], r, v)?;
        self.invalidate();
        Ok(())
    }

    fn set_boolean(&mut self, r: u32, v: bool) -> Result<(), Error> {
        let slot = self.params.boolean_mut(r);
        *slot.ok_or(Error::NotSettable(VarType::Boolean, r))? = v;
        self.invalidate();
        Ok(())
    }

    fn setup_experiment(&mut self, start_time: f64, tolerance: Option<f64>) -> Result<(), Error> {
        self.start_time = finite("startTime", start_time)?;
        // kept, not used: an importer's tolerance (OMSimulator passes 1e-4) is for its own
        // solver, and must not loosen the FMU's (the layer has checked it is finite and > 0)
        self.tolerance = tolerance.unwrap_or(DEFAULT_RTOL);
        self.invalidate();
        Ok(())
    }

    fn exit_initialization_mode(
        &mut self,
        interface: Interface,
        events: EventSink<'_>,
    ) -> Result<(), Error> {
        let start = self.start_time;
        self.phase = match interface {
            Interface::CoSimulation => Phase::Cs(Cs::new(self.take_trajectory()?, start, start)),
            Interface::ModelExchange => Phase::Me(Me::new(self.params.parachute()?, start)),
        };
        event_text::validity(events, &self.parachute()?);
        Ok(())
    }

    fn time(&self) -> f64 {
        match &self.phase {
            Phase::Setup(_) => self.start_time,
            Phase::Cs(cs) => cs.t,
            Phase::Me(me) => me.t,
        }
    }

    fn initialized(&self) -> Option<Interface> {
        match &self.phase {
            Phase::Setup(_) => None,
            Phase::Cs(_) => Some(Interface::CoSimulation),
            Phase::Me(_) => Some(Interface::ModelExchange),
        }
    }

    fn partial_derivative(&mut self, unknown: u32, known: u32) -> Result<f64, Error> {
        let pt = self.point()?;
        let known = match known {
            vr::V => Known::V,
            vr::x => Known::X,
            vr::m => Known::M,
            vr::V0 => Known::V0,
            _ => {
                return Err(Error::NotOne(
                    known,
                    "a known of the partial derivatives (V, x, m, V0)",
                ))
            }
        };
        let at = At {
            V: pt.V,
            CDA: pt.CDA,
            F_D: pt.F_D,
            F_max: pt.F_max,
        };
        let sized = !self.params.use_D0;
        let (laws, n) = match &self.phase {
            Phase::Me(me) => on_stack(me.laws()),
            Phase::Cs(Cs { traj, .. }) => on_stack(traj.stages().iter().map(|s| s.law)),
            Phase::Setup(_) => on_stack([pt.law]),
        };
        let started = &laws[..n.min(pt.stage)];
        let dCDA = staged_dCDA_dparams(&pt.p, started, pt.tau, sized);
        let d = partials(&pt.p.stage_view(&pt.law), &at, dCDA, known);
        Ok(match unknown {
            vr::V | vr::der_x => d.V,
            vr::x => d.x,
            vr::F_D => d.F_D,
            vr::a | vr::der_V => d.a,
            vr::CDA => d.CDA,
            vr::F_max => d.F_max,
            vr::a_max_g => d.a_max_g,
            vr::t_O | vr::t_steady | vr::x_steady => 0.0,
            _ => match stage_output(unknown) {
                // F_max_k follows F_D while the stage in progress is at its peak
                Some((k, true)) if k + 1 == pt.stage && pt.F_D >= pt.stage_peaks[k].0 => d.F_D,
                Some(_) => 0.0,
                None => return Err(Error::NotOne(unknown, "an output or a state derivative")),
            },
        })
    }

    fn save(&self, w: &mut Writer) {
        self.save_state(w)
    }

    fn load(r: &mut Reader<'_>, interface: Interface) -> Result<Self, ReadError> {
        Self::load_state(r, interface)
    }
}

use crate::experiment::{CS, ME, SETUP};

/// The serialized state: the parameters, the experiment and the phase.
impl ParachuteModel {
    fn save_state(&self, w: &mut Writer) {
        self.params.save(w);
        crate::experiment::save(w, self.start_time, self.tolerance);
        match &self.phase {
            // what Setup caches is derived from the above again on load
            Phase::Setup(_) => w.u32(SETUP),
            Phase::Cs(cs) => {
                w.u32(CS);
                w.f64(cs.t);
            }
            Phase::Me(me) => {
                w.u32(ME);
                state::save_me(me, w);
            }
        }
    }

    /// Reads a serialized state that [`ParachuteModel::save_state`] wrote for `interface`,
    /// checking each value against what a run could have reached.
    fn load_state(r: &mut Reader<'_>, interface: Interface) -> Result<Self, ReadError> {
        let mut m = ParachuteModel::new();
        Params::load_into(r, &mut m)?;
        (m.start_time, m.tolerance) = crate::experiment::load(r)?;
        let start = m.start_time;
        m.phase = match (r.u32()?, interface) {
            (SETUP, _) => Phase::Setup(None),
            (CS, Interface::CoSimulation) => {
                let t = finite("time", r.f64()?)?;
                if t < start {
                    return Err(ReadError::Value(format!(
                        "time {t} before its start time {start}"
                    )));
                }
                Phase::Cs(Cs::new(m.params.trajectory()?, start, t))
            }
            (ME, Interface::ModelExchange) => {
                Phase::Me(state::load_me(r, m.params.parachute()?, start)?)
            }
            (code, _) => {
                return Err(ReadError::Value(format!(
                    "phase {code}, which a {interface:?} instance cannot be in"
                )))
            }
        };
        Ok(m)
    }
}

/// Logs the events of `tr` in the step (tau0, tau1] (times since line stretch \[s\]).
// always: it runs in every filling step, where a call costs more than its body
#[inline(always)]
fn report_events(tr: &Trajectory, tau0: f64, tau1: f64, events: EventSink<'_>) {
    let passed = |te: f64| tau0 < te && te <= tau1;
    let n = tr.stages().len();
    for (k, st) in tr.stages().iter().enumerate() {
        let law = &st.law;
        if k > 0 && passed(law.start) {
            event_text::cut(events, k, law.start, law.CDA_start);
            let design = &tr.p.stages.as_slice()[k];
            event_text::stage_validity(events, design, k + 1, law.start, st.V_start);
        }
        for pk in tr.peaks().iter().filter(|pk| pk.stage == k && passed(pk.t)) {
            event_text::peak(events, pk.F_D, pk.t);
        }
        if law.fills() && passed(law.fill_end()) {
            event_text::fill_end(events, k + 1, n, law.fill_end());
        }
    }
    if passed(tr.t_steady) {
        event_text::steady(events, tr.t_steady, tr.x_steady);
    }
}

impl CoSimulation for ParachuteModel {
    /// The peaks of F_D, the end of filling t_f and the steady instant.
    fn next_event(&mut self, after: f64, t_end: f64) -> Option<f64> {
        let start = self.start_time;
        let Phase::Cs(cs) = &self.phase else {
            return None;
        };
        cs.traj
            .event_times()
            .map(|tau| start + tau)
            .filter(|te| after < *te && *te <= t_end)
            .min_by(f64::total_cmp)
    }

    // always: with an FMI 2.0 and an FMI 3.0 caller the optimizer would keep it out of line
    #[inline(always)]
    fn do_step(&mut self, t_end: f64, events: EventSink<'_>) -> Result<(), Error> {
        let start = self.start_time;
        let Phase::Cs(cs) = &mut self.phase else {
            return Err(Error::Phase("not initialized for Co-Simulation"));
        };
        let tau0 = cs.t - start;
        let s = cs.traj.sample(t_end - start, &mut cs.cursor);
        if ![s.t, s.V, s.x, s.F_D].iter().all(|v| v.is_finite()) {
            return Err(not_finite(t_end, s.V, s.x));
        }
        cs.t = t_end;
        cs.s = s;
        // a step that ends before the next event (most steps) has nothing to scan
        if s.t >= cs.next_event {
            report_events(&cs.traj, tau0, s.t, events);
            cs.next_event = cs.traj.next_event_after(s.t);
        }
        Ok(())
    }

    fn output_derivative(&mut self, r: u32, order: i32) -> Result<f64, Error> {
        let pt = self.point()?;
        if order == 0 {
            return output(&pt, r);
        }
        if !(1..=2).contains(&order) {
            return Err(Error::Order(order, 2));
        }
        let k = order as usize;
        let d = time_derivative(&pt, r, k);
        if d.is_finite() {
            return Ok(d);
        }
        let name = (DESCRIPTION.lookup)(VarType::Real, r).map_or("?", |v| v.name);
        Err(Error::physics(Reason::text(format!(
            "d^{k}({name})/dt^{k} is not finite at t = {} s since line stretch: the stage's \
             drag area grows as r^beta with beta = {} < 2 from its start",
            pt.tau, pt.law.beta
        ))))
    }
}

impl ModelExchange for ParachuteModel {
    fn set_time(&mut self, t: f64) -> Result<(), Error> {
        self.me()?.t = t;
        Ok(())
    }

    fn set_continuous_states(&mut self, x: &[f64]) -> Result<(), Error> {
        let me = self.me()?;
        if !velocity_in_range(&me.p, x[0]) {
            return Err(Error::invalid(Reason::text(format!(
                "V = {:?} m/s is beyond the model's range: the drag force of the full canopy, \
                 ½·rho·(CDA)0·V², or the deceleration it gives would not be finite",
                x[0]
            ))));
        }
        me.y = [x[0], x[1]];
        Ok(())
    }

    fn continuous_states(&mut self, x: &mut [f64]) -> Result<(), Error> {
        x.copy_from_slice(&self.me()?.y);
        Ok(())
    }

    fn nominals(&mut self, x: &mut [f64]) -> Result<(), Error> {
        // before initialization: from the start values
        let p = match &self.phase {
            Phase::Me(me) => me.p,
            _ => self.params.parachute()?,
        };
        // The smaller velocity scale: importers take the absolute tolerance as rtol·nominal,
        // and near the steady descent V is V_t.
        x.copy_from_slice(&[p.V0.min(p.V_t), (p.V_t * p.t_f).max(1.0)]);
        Ok(())
    }

    fn derivatives(&mut self, dx: &mut [f64]) -> Result<(), Error> {
        let start = self.start_time;
        let pt = self.me()?.point(start);
        dx.copy_from_slice(&[pt.a, pt.V]);
        Ok(())
    }

    fn event_indicators(&mut self, z: &mut [f64]) -> Result<(), Error> {
        let start = self.start_time;
        z.copy_from_slice(&self.me()?.indicators(start));
        Ok(())
    }

    fn event_update(&mut self, events: EventSink<'_>) -> Result<EventInfo, Error> {
        let start = self.start_time;
        let me = self.me()?;
        me.record(start, events);
        Ok(me.event_update(start, events))
    }

    fn completed_integrator_step(&mut self, events: EventSink<'_>) -> Result<bool, Error> {
        let start = self.start_time;
        self.me()?.record(start, events);
        Ok(false)
    }
}

#[cfg(test)]
mod tests;
