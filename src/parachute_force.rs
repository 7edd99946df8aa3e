//! The ParachuteForce model behind the generic FMI layer: the canopy as a force element that
//! a vehicle model drives (physics::force). Value references are generated from
//! modelDescription/ParachuteForce.xml.
//!
//! The element has no continuous state: its outputs are the drag force of the current
//! inputs, and what it remembers is line stretch and the opening shock. `deploy` takes
//! effect when the model next commits (the start of a doStep, an event update, a completed
//! integrator step); until then the outputs already show the canopy as if line stretch were
//! now, so that they are a direct feedthrough of the inputs at every instant.

use crate::canopy;
use crate::fmi::bytes::{ReadError, Reader, Writer};
use crate::fmi::model::{
    load_real, CoSimulation, Error, EventInfo, EventSink, Interface, Model, ModelExchange, Reason,
    Report,
};
use crate::fmi::vars::{Description, VarType};
use crate::parachute_force_description::{block_vr, vr, Params, DESCRIPTION};
use crate::physics::force::{ForceElement, Phase};
use crate::physics::params::Sizing;
use crate::physics::rules::{non_negative, ParamError};
use crate::physics::validity;

mod drive;
mod event_text;
mod now;
mod state;

use drive::{check_path, pending, release_pending, stretch_pending, Drive};
use event_text::{log_cut, log_line_stretch, log_stages};
use now::{stage_output, Now};

/// The model's FMI 2.0 functions without C names, for hosts that link it in-process. The
/// FMU binary (fmus/parachute_force) exports the same functions under their C names.
pub mod fmi2 {
    crate::export_fmi2!(in_process super::ParachuteForceModel: CoSimulation, ModelExchange);
}

/// The same for FMI 3.0 (`export_fmi3!`).
pub mod fmi3 {
    crate::export_fmi3!(in_process super::ParachuteForceModel: CoSimulation, ModelExchange);
}

/// What the parameters (the generated record, as the user set them) give the physics.
impl Params {
    fn sizing(&self) -> Result<Sizing, Error> {
        let c = self.canopy_block();
        let choice = self.overshoot_block().on(c.choice());
        Sizing::new(&choice, self.m, self.g, self.rho_s, c.V_s).map_err(Error::physics)
    }
}

/// The FMU's model.
#[derive(Clone, Debug)]
pub struct ParachuteForceModel {
    params: Params,
    drive: Drive,
    start_time: f64,
    /// Current time \[s\].
    t: f64,
    /// After initialization: the interface and the element.
    running: Option<(Interface, ForceElement)>,
    /// Model Exchange: the time \[s\] up to which its commits have logged the fill ends
    /// (none yet: -inf; not in the serialized state: a restored instance logs from its
    /// own time on).
    logged_to: f64,
}

#[cold]
fn no_value(r: u32) -> Error {
    Error::NoValue(VarType::Real, r)
}

/// The design mass ratio R_m = rho_s·(CDA)0^1.5/m \[1\] of the canopy `s` sized for `p`.
fn design_mass_ratio(p: &Params, s: &Sizing) -> f64 {
    p.rho_s * s.CDA0.powf(1.5) / p.m
}

impl ParachuteForceModel {
    /// Whether the opening lies where Eq. 2 is validated: the design mass ratio and the
    /// airspeed of the line stretch the canopy has had (none before it).
    fn in_validity_range(&self) -> Result<bool, Error> {
        let (sizing, speeds) = match &self.running {
            // the opening: a later stage's start outside the range is warned about at its
            // cut and does not change the flag (a reefed design's fill constants are the
            // user's, from tests)
            Some((_, el)) => {
                let stretch = el.deployed.is_none_or(|ls| validity::speed_in_range(ls.V));
                (el.sizing, stretch)
            }
            None => (self.params.sizing()?, true),
        };
        let R_m = design_mass_ratio(&self.params, &sizing);
        Ok(validity::mass_ratio_in_range(R_m) && speeds)
    }

    /// The values at the current time: the element as it stands, with a pending line
    /// stretch (deploy true, still stowed) applied in a copy in `slot`, not committed.
    #[inline]
    fn now<'a>(&'a self, slot: &'a mut Option<ForceElement>) -> Result<Now<'a>, Error> {
        let el = match &self.running {
            Some((_, el)) if !pending(el, &self.drive) => el,
            _ => slot.insert(self.pending_element()?),
        };
        Ok(Now::new(el, self.t, &self.drive))
    }

    /// The element with a pending line stretch applied at the current time (before
    /// initialization: sized from the parameters).
    #[cold]
    fn pending_element(&self) -> Result<ForceElement, Error> {
        let mut el = match &self.running {
            Some((_, el)) => *el,
            None => ForceElement::new(self.params.sizing()?),
        };
        Self::settle(&mut el, self.t, &self.drive, &mut |_, _| {})?;
        Ok(el)
    }

    /// Applies a pending release, then a pending line stretch, at `t` with the inputs `d`,
    /// each logged as an event.
    #[inline]
    fn settle(
        el: &mut ForceElement,
        t: f64,
        d: &Drive,
        events: EventSink<'_>,
    ) -> Result<(), Error> {
        if release_pending(el, d) {
            el.release(t);
            events(
                Report::Event,
                format_args!("released (cut away) at t = {t} s: no drag from now on"),
            );
        }
        if stretch_pending(el, d) {
            Self::stretch(el, t, d, events)
        } else {
            Ok(())
        }
    }

    #[cold]
    fn stretch(
        el: &mut ForceElement,
        t: f64,
        d: &Drive,
        events: EventSink<'_>,
    ) -> Result<(), Error> {
        el.line_stretch(t, d.v, d.rho).map_err(Error::physics)?;
        if let Some(ls) = &el.deployed {
            log_line_stretch(events, ls);
        }
        Ok(())
    }

    /// Commits the current instant: a pending release or line stretch, the cuts due (Model
    /// Exchange's time events), and the current F_D.
    #[inline(always)]
    fn commit(&mut self, events: EventSink<'_>) -> Result<(), Error> {
        let (t, d) = (self.t, &self.drive);
        let Some((_, el)) = &mut self.running else {
            return Err(Error::Phase("not initialized"));
        };
        Self::settle(el, t, d, events)?;
        if el.cut_due(t) {
            Self::catch_up(el, t, d, events)?;
        }
        el.record(t, d.v, d.rho);
        Ok(())
    }

    /// [`ParachuteForceModel::commit`] in Model Exchange, which also logs the fill end of
    /// the stage in progress once, at the first commit at or after it (its time event): the
    /// cuts are logged as they are taken.
    fn commit_me(&mut self, events: EventSink<'_>) -> Result<(), Error> {
        self.commit(events)?;
        if let Some((_, el)) = &self.running {
            // the same stage before and after: only its fill end can be logged
            log_stages(events, el, el, self.logged_to, self.t);
        }
        self.logged_to = self.t;
        Ok(())
    }

    /// The cuts at or before `t` not yet taken (Model Exchange's time events), logged.
    #[cold]
    fn catch_up(
        el: &mut ForceElement,
        t: f64,
        d: &Drive,
        events: EventSink<'_>,
    ) -> Result<(), Error> {
        let before = el.stage;
        el.catch_up(t, &d.v, d.rho).map_err(Error::physics)?;
        for k in before + 1..=el.stage {
            log_cut(events, el, k);
        }
        Ok(())
    }

    /// A parameter or input as stored (None: an output or calculated parameter).
    #[inline]
    fn stored(&self, r: u32) -> Option<f64> {
        let d = &self.drive;
        Some(match r {
            vr::v_x => d.v[0],
            vr::v_y => d.v[1],
            vr::v_z => d.v[2],
            vr::rho => d.rho,
            _ => return self.params.real(r),
        })
    }
}

/// The physics' rule for the value of Real parameter `r` (the layer has checked the XML's
/// range, which cannot say "> 0").
fn checked_real(r: u32, v: f64) -> Result<f64, ParamError> {
    let name = (DESCRIPTION.lookup)(VarType::Real, r).map_or("?", |x| x.name);
    match block_vr::overshoot.rule(r, name, v) {
        Some(checked) => checked,
        None => canopy::checked_real(&[block_vr::canopy], DESCRIPTION.lookup, r, v),
    }
}

impl Model for ParachuteForceModel {
    const DESCRIPTION: &'static Description = &DESCRIPTION;

    fn new() -> Self {
        ParachuteForceModel {
            params: Params::START,
            drive: Drive::start(),
            start_time: 0.0,
            t: 0.0,
            running: None,
            logged_to: f64::NEG_INFINITY,
        }
    }

    fn get_real(&mut self, r: u32) -> Result<f64, Error> {
        match self.stored(r) {
            Some(v) => Ok(v),
            None => self.now(&mut None)?.output(r).ok_or_else(|| no_value(r)),
        }
    }

    /// The outputs and calculated parameters at the current instant, without the layer's
    /// lookup (their match is the check), once the element runs and no line stretch is
    /// pending; anything else (a parameter or input among `vrs`) goes the general way.
    #[inline(always)]
    fn cached_reals(&self, vrs: &[u32], values: &mut [f64]) -> bool {
        match &self.running {
            Some((_, el)) if !pending(el, &self.drive) => {
                let now = Now::new(el, self.t, &self.drive);
                for (r, out) in vrs.iter().zip(values) {
                    match now.output(*r) {
                        Some(v) => *out = v,
                        None => return false,
                    }
                }
                true
            }
            _ => false,
        }
    }

    // always: with an FMI 2.0 and an FMI 3.0 caller the optimizer would keep it out of line
    // (and then evaluate the filling law's pow ahead of the branch that needs it)
    #[inline(always)]
    fn get_reals(&mut self, vrs: &[u32], values: &mut [f64]) -> Result<(), Error> {
        match &self.running {
            // the current instant once for all the values asked for (outputs among
            // parameters and inputs: outputs alone come through cached_reals)
            Some((_, el)) if !pending(el, &self.drive) => {
                let now = Now::new(el, self.t, &self.drive);
                for (r, out) in vrs.iter().zip(values) {
                    let v = now.output(*r).or_else(|| self.stored(*r));
                    *out = v.ok_or_else(|| no_value(*r))?;
                }
            }
            // before initialization or with a line stretch pending: one by one
            _ => {
                for (r, out) in vrs.iter().zip(values) {
                    *out = self.get_real(*r)?;
                }
            }
        }
        Ok(())
    }

    /// ∂unknown/∂known at the current instant (a pending line stretch applied) for the
    /// Real inputs v_x, v_y, v_z and rho: Eq. 4 differentiated for F and F_D, F_D's for
    /// F_max where the current F_D is the maximum (at the kink where it was just recorded,
    /// the right derivative), and -t_f·v_j/|v|² for t_f where the
    /// current v fixes it (a line stretch pending now; Eq. 2). (CDA)(t), t_ls, t_O and the
    /// calculated parameters do not depend on the inputs.
    fn partial_derivative(&mut self, unknown: u32, known: u32) -> Result<f64, Error> {
        let j = match known {
            vr::v_x => Some(0),
            vr::v_y => Some(1),
            vr::v_z => Some(2),
            vr::rho => None,
            _ => {
                return Err(Error::NotOne(
                    known,
                    "a known of the partial derivatives (v_x, v_y, v_z, rho)",
                ))
            }
        };
        let d = self.drive;
        // before initialization or with a line stretch pending, the current v fixes t_f
        let copied = self.running.as_ref().is_none_or(|(_, el)| pending(el, &d));
        let mut slot = None;
        let now = self.now(&mut slot)?;
        let p = now.el.drag_partials(now.t, &d.v, d.rho);
        let dF_D = j.map_or(p.dF_D_drho, |j| p.dF_D_dv[j]);
        let dF = |i: usize| j.map_or(p.dF_drho[i], |j| p.dF_dv[i][j]);
        let stretched_now = copied && now.el.deployed.is_some();
        Ok(match unknown {
            vr::F_x => dF(0),
            vr::F_y => dF(1),
            vr::F_z => dF(2),
            vr::F_D => dF_D,
            // at the maximum (a new one, or the one just recorded: a kink) F_max follows F_D
            vr::F_max if now.el.deployed.is_some() && now.F_D >= now.el.F_max => dF_D,
            _ if stage_output(unknown).is_some() => match stage_output(unknown) {
                Some((k, true)) if now.el.deployed.is_some() && k == now.el.stage => {
                    let at_peak = now.F_D >= now.el.stage_peaks[k].0;
                    if at_peak {
                        dF_D
                    } else {
                        0.0
                    }
                }
                _ => 0.0,
            },
            vr::t_f if stretched_now => match (j, &now.el.deployed) {
                (Some(j), Some(ls)) => -ls.t_f * d.v[j] / (ls.V * ls.V),
                _ => 0.0,
            },
            vr::F_max | vr::t_f | vr::CDA | vr::t_ls | vr::t_O => 0.0,
            vr::D0 | vr::CD0 | vr::n | vr::beta | vr::CDA0 => 0.0,
            _ => return Err(Error::NotOne(unknown, "an output or calculated parameter")),
        })
    }

    fn get_integer(&mut self, r: u32) -> Result<i32, Error> {
        if let Some(v) = self.params.integer(r) {
            return Ok(v);
        }
        match r {
            vr::phase => {
                let mut slot = None;
                let now = self.now(&mut slot)?;
                Ok(now.el.phase(now.t) as i32)
            }
            vr::stage => {
                let mut slot = None;
                // at most 4
                Ok(self.now(&mut slot)?.el.stage_number() as i32)
            }
            _ => Err(Error::NoValue(VarType::Integer, r)),
        }
    }

    fn get_boolean(&mut self, r: u32) -> Result<bool, Error> {
        match self.params.boolean(r) {
            Some(v) => Ok(v),
            None if r == vr::deploy => Ok(self.drive.deploy),
            None if r == vr::release => Ok(self.drive.release),
            None if r == vr::in_validity_range => self.in_validity_range(),
            None => Err(Error::NoValue(VarType::Boolean, r)),
        }
    }

    #[inline(always)]
    fn set_real(&mut self, r: u32, v: f64) -> Result<(), Error> {
        let e = |e: ParamError| Error::invalid(e);
        let d = &mut self.drive;
        match r {
            vr::v_x => d.v[0] = v,
            vr::v_y => d.v[1] = v,
            vr::v_z => d.v[2] = v,
            vr::rho => d.rho = non_negative("rho", v).map_err(e)?,
            _ => {
                let slot = self.params.real_mut(r);
                *slot.ok_or(Error::NotSettable(VarType::Real, r))? =
                    checked_real(r, v).map_err(e)?;
            }
        }
        Ok(())
    }

    fn set_integer(&mut self, r: u32, v: i32) -> Result<(), Error> {
        let slot = self.params.integer_mut(r);
        // reef_stages is checked with the other reefing parameters at initialization
        *slot.ok_or(Error::NotSettable(VarType::Integer, r))? =
            canopy::checked_integer(&[block_vr::canopy], r, v)?;
        Ok(())
    }

    fn set_boolean(&mut self, r: u32, v: bool) -> Result<(), Error> {
        match self.params.boolean_mut(r) {
            Some(slot) => *slot = v,
            None if r == vr::deploy => self.drive.deploy = v,
            None if r == vr::release => self.drive.release = v,
            None => return Err(Error::NotSettable(VarType::Boolean, r)),
        }
        Ok(())
    }

    /// A release or deploy set in Co-Simulation's Event Mode is taken there.
    fn commit_instant(&mut self, events: EventSink<'_>) -> Result<(), Error> {
        self.commit(events)
    }

    fn setup_experiment(&mut self, start_time: f64, _tolerance: Option<f64>) -> Result<(), Error> {
        // the element is exact along its input path: there is nothing for a tolerance to drive
        if !start_time.is_finite() {
            return Err(Error::NotFinite("startTime", start_time));
        }
        self.start_time = start_time;
        self.t = start_time;
        Ok(())
    }

    fn exit_initialization_mode(
        &mut self,
        interface: Interface,
        events: EventSink<'_>,
    ) -> Result<(), Error> {
        let sizing = self.params.sizing()?;
        let R_m = design_mass_ratio(&self.params, &sizing);
        if !validity::mass_ratio_in_range(R_m) {
            events(Report::Warning, format_args!(
                "design mass ratio rho_s*(CDA)0^1.5/m = {R_m} above the {} Eq. 2 is stated for: the results extrapolate it",
                validity::R_M_MAX
            ));
        }
        self.running = Some((interface, ForceElement::new(sizing)));
        Ok(())
    }

    fn time(&self) -> f64 {
        self.t
    }

    fn initialized(&self) -> Option<Interface> {
        self.running.map(|(i, _)| i)
    }

    fn save(&self, w: &mut Writer) {
        self.save_state(w)
    }

    fn load(r: &mut Reader<'_>, interface: Interface) -> Result<Self, ReadError> {
        Self::load_state(r, interface)
    }
}

/// Interface codes of the serialized state (0: not initialized).
fn interface_code(i: Option<Interface>) -> u32 {
    match i {
        None => 0,
        Some(Interface::ModelExchange) => 1,
        Some(Interface::CoSimulation) => 2,
    }
}

/// The serialized state: the parameters, the drive, the time and the element.
impl ParachuteForceModel {
    /// Writes the serialized state: the parameters, the drive, the time and the element.
    fn save_state(&self, w: &mut Writer) {
        self.params.save(w);
        let d = &self.drive;
        for v in d.v.iter().chain([&d.rho]).chain(&d.dv).chain([&d.drho]) {
            w.f64(*v);
        }
        w.bool(d.deploy);
        w.bool(d.release);
        w.f64(self.start_time);
        w.f64(self.t);
        w.u32(interface_code(self.initialized()));
        if let Some((_, el)) = &self.running {
            state::save_element(el, w);
        }
    }

    /// Reads a serialized state that [`ParachuteForceModel::save_state`] wrote for
    /// `interface`, checking each value against what a run could have reached.
    fn load_state(r: &mut Reader<'_>, interface: Interface) -> Result<Self, ReadError> {
        let mut m = ParachuteForceModel::new();
        Params::load_into(r, &mut m)?;
        for v in [vr::v_x, vr::v_y, vr::v_z, vr::rho] {
            load_real(&mut m, v, r.f64()?)?;
        }
        let mut slopes = [0.0; 4];
        for s in &mut slopes {
            *s = r.f64()?;
            if !s.is_finite() {
                return Err(ReadError::Value("a non-finite input derivative".into()));
            }
        }
        m.drive.dv = [slopes[0], slopes[1], slopes[2]];
        m.drive.drho = slopes[3];
        m.drive.deploy = r.bool()?;
        m.drive.release = r.bool()?;
        m.setup_experiment(r.f64()?, None)?;
        m.t = r.f64()?;
        m.logged_to = m.t;
        if !(m.t.is_finite() && m.t >= m.start_time) {
            return Err(ReadError::Value(format!(
                "time {} before its start time {}",
                m.t, m.start_time
            )));
        }
        match (r.u32()?, interface_code(Some(interface))) {
            (0, _) => {}
            (code, want) if code == want => {
                let el = state::load_element(r, m.params.sizing()?, m.start_time, m.t)?;
                m.running = Some((interface, el));
            }
            (code, _) => {
                return Err(ReadError::Value(format!(
                    "interface code {code}, which a {interface:?} instance cannot be in"
                )))
            }
        }
        Ok(m)
    }
}

impl CoSimulation for ParachuteForceModel {
    /// The next fill end or cut (with a pending line stretch at the current time): with held
    /// inputs F_D rises while a stage fills, so a fill end is also that stage's peak.
    fn next_event(&mut self, after: f64, t_end: f64) -> Option<f64> {
        let el = match &self.running {
            Some((_, el)) if !pending(el, &self.drive) => *el,
            Some(_) => self.pending_element().ok()?,
            None => return None,
        };
        el.next_breakpoint(after).filter(|&b| b <= t_end)
    }

    #[inline(always)]
    fn do_step(&mut self, t_end: f64, events: EventSink<'_>) -> Result<(), Error> {
        check_path(&self.drive, self.t, t_end)?;
        self.commit(events)?;
        let t = self.t;
        let Some((_, el)) = &mut self.running else {
            return Err(Error::Phase("not initialized"));
        };
        // after filling (or once released) with held inputs F_D is constant over the step,
        // and commit has just recorded it: nothing to follow (a master's usual step)
        let phase = el.phase(t);
        if self.drive.path(t).is_held() && matches!(phase, Phase::Inflated | Phase::Released) {
            self.t = t_end;
            return Ok(());
        }
        let path = self.drive.path(t);
        let before = *el;
        // advance refuses a path (a negative density, a cut in still air) before it changes
        // the element
        el.advance(&path, t_end).map_err(Error::physics)?;
        log_stages(events, &before, el, t, t_end);
        // the inputs at the end of the path they followed; the derivatives were for this step
        let (v, rho) = path.at(t_end);
        self.drive = Drive {
            v,
            rho,
            dv: [0.0; 3],
            drho: 0.0,
            ..self.drive
        };
        self.t = t_end;
        Ok(())
    }

    /// The first time derivative of an output at the current instant, from the right: along
    /// the input slopes set for the next step (fmi2SetRealInputDerivatives; none: held) and
    /// the filling law. F_max follows F_D where the current F_D is the maximum and rises
    /// (and t_O then grows at 1); t_ls, t_f and the calculated parameters are constant.
    fn output_derivative(&mut self, r: u32, order: i32) -> Result<f64, Error> {
        if order != 1 {
            return Err(Error::Order(order, 1));
        }
        let d = self.drive;
        let mut slot = None;
        let now = self.now(&mut slot)?;
        let (el, t) = (now.el, now.t);
        let (dF, dF_D) = el.drag_rates(t, &d.v, d.rho, &d.dv, d.drho);
        let rising_max = el.deployed.is_some() && now.F_D >= el.F_max && dF_D > 0.0;
        if let Some((k, peak)) = stage_output(r) {
            let live = el.deployed.is_some() && k == el.stage;
            let rising = live && now.F_D >= el.stage_peaks[k].0 && dF_D > 0.0;
            return Ok(match (rising, peak) {
                (false, _) => 0.0,
                (true, true) => dF_D,
                (true, false) => 1.0,
            });
        }
        Ok(match r {
            vr::F_x => dF[0],
            vr::F_y => dF[1],
            vr::F_z => dF[2],
            vr::F_D => dF_D,
            vr::CDA => el.dCDA_dt(t),
            vr::F_max if rising_max => dF_D,
            vr::t_O if rising_max => 1.0,
            _ => 0.0,
        })
    }

    fn set_input_derivative(&mut self, r: u32, order: i32, value: f64) -> Result<(), Error> {
        if order != 1 {
            return Err(Error::invalid(Reason::text(format!(
                "order {order} is not 1: the inputs follow straight lines over a step"
            ))));
        }
        let d = &mut self.drive;
        match r {
            vr::v_x => d.dv[0] = value,
            vr::v_y => d.dv[1] = value,
            vr::v_z => d.dv[2] = value,
            vr::rho => d.drho = value,
            _ => return Err(Error::NotOne(r, "a Real input")),
        }
        Ok(())
    }
}

impl ModelExchange for ParachuteForceModel {
    fn set_time(&mut self, t: f64) -> Result<(), Error> {
        self.t = t;
        Ok(())
    }

    fn set_continuous_states(&mut self, _x: &[f64]) -> Result<(), Error> {
        Ok(())
    }

    fn continuous_states(&mut self, _x: &mut [f64]) -> Result<(), Error> {
        Ok(())
    }

    fn nominals(&mut self, _x: &mut [f64]) -> Result<(), Error> {
        Ok(())
    }

    fn derivatives(&mut self, _dx: &mut [f64]) -> Result<(), Error> {
        Ok(())
    }

    fn event_indicators(&mut self, _z: &mut [f64]) -> Result<(), Error> {
        Ok(())
    }

    fn event_update(&mut self, events: EventSink<'_>) -> Result<EventInfo, Error> {
        self.commit_me(events)?;
        let next = match &self.running {
            Some((_, el)) => el.next_breakpoint(self.t),
            None => None,
        };
        Ok(EventInfo {
            next_event_time: next,
            ..EventInfo::default()
        })
    }

    fn completed_integrator_step(&mut self, events: EventSink<'_>) -> Result<bool, Error> {
        self.commit_me(events)?;
        Ok(false)
    }
}

#[cfg(test)]
mod tests;
