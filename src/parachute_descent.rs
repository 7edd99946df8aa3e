//! The ParachuteDescent model behind the generic FMI layer: a descent from release to
//! touchdown under a drogue and a main (physics::descent). Value references are generated
//! from modelDescription/ParachuteDescent.xml, whose two canopies are the canopy and
//! over-inflation blocks included with the prefixes `drogue_` and `main_`.
//!
//! Co-Simulation computes the whole descent at initialization, every event located exactly,
//! and a step samples it; the step that reaches touchdown ends there. Model Exchange drives
//! the same discrete state (physics::descent::Course) with the importer's integration.

use crate::blocks::CanopyVrs;
use crate::canopy;
use crate::fmi::bytes::{ReadError, Reader, Writer};
use crate::fmi::model::{
    CoSimulation, Error, EventInfo, EventSink, Interface, Model, ModelExchange,
};
use crate::fmi::vars::{Description, VarType};
use crate::parachute_descent_description::{block_vr, vr, Params, DESCRIPTION};
use crate::physics::atmosphere::Atmosphere;
use crate::physics::descent::{
    Course, Descent, DescentError, Design, Drogue, Main, Trigger, DEFAULT_RTOL, DROGUE, MAIN,
};
use crate::physics::params::Sizing;
use crate::physics::rules::{non_negative, positive, ParamError};
use crate::physics::wind::{Level, Wind, MAX_LEVELS};

mod event_text;
mod me;
mod outputs;
mod state;

use me::Me;
use outputs::{Point, INDICATORS};

/// The model's FMI 2.0 functions without C names, for hosts that link it in-process. The
/// FMU binary (fmus/parachute_descent) exports the same functions under their C names.
pub mod fmi2 {
    crate::export_fmi2!(in_process super::ParachuteDescentModel: CoSimulation, ModelExchange);
}

/// The same for FMI 3.0 (`export_fmi3!`).
pub mod fmi3 {
    crate::export_fmi3!(in_process super::ParachuteDescentModel: CoSimulation, ModelExchange);
}

/// The two canopies' blocks, by canopy index (physics::descent::DROGUE, MAIN).
const CANOPIES: [CanopyVrs; 2] = [block_vr::drogue_canopy, block_vr::main_canopy];
/// Their prefixes.
const PREFIXES: [&str; 2] = ["drogue_", "main_"];

/// `e` with each parameter name as the variable of the canopy with prefix `prefix` (the
/// canopy's rules name `n`; the model's variable is `main_n`).
fn prefixed(e: ParamError, prefix: &str) -> ParamError {
    e.renamed(|name| {
        let own = DESCRIPTION
            .variables
            .iter()
            .find(|v| v.name.strip_prefix(prefix).is_some_and(|rest| rest == name));
        own.map_or(name, |v| v.name)
    })
}

/// What the parameters (the generated record, as the user set them) give the physics.
impl Params {
    /// Canopy `c`'s sizing (Eq. 8 at its own density and V_s, unless D0 is given).
    fn sizing(&self, c: usize) -> Result<Sizing, DescentError> {
        let (block, over, rho_s) = match c {
            DROGUE => (
                self.drogue_canopy_block(),
                self.drogue_overshoot_block(),
                self.drogue_rho_s,
            ),
            _ => (
                self.main_canopy_block(),
                self.main_overshoot_block(),
                self.main_rho_s,
            ),
        };
        let choice = over.on(block.choice());
        Sizing::new(&choice, self.m, self.g, rho_s, block.V_s)
            .map_err(|e| DescentError::Param(prefixed(e, PREFIXES[c])))
    }

    fn atmosphere(&self) -> Result<Atmosphere, ParamError> {
        match self.atmosphere {
            0 => Atmosphere::constant("rho_const", self.rho_const),
            _ => Atmosphere::us76(self.h_ground, self.dT),
        }
    }

    fn wind(&self) -> Result<Wind, ParamError> {
        let h = [
            self.wind_h_1,
            self.wind_h_2,
            self.wind_h_3,
            self.wind_h_4,
            self.wind_h_5,
            self.wind_h_6,
            self.wind_h_7,
            self.wind_h_8,
        ];
        let east = [
            self.wind_e_1,
            self.wind_e_2,
            self.wind_e_3,
            self.wind_e_4,
            self.wind_e_5,
            self.wind_e_6,
            self.wind_e_7,
            self.wind_e_8,
        ];
        let north = [
            self.wind_n_1,
            self.wind_n_2,
            self.wind_n_3,
            self.wind_n_4,
            self.wind_n_5,
            self.wind_n_6,
            self.wind_n_7,
            self.wind_n_8,
        ];
        let mut levels = [Level::default(); MAX_LEVELS];
        for (k, l) in levels.iter_mut().enumerate() {
            *l = Level {
                h: h[k],
                east: east[k],
                north: north[k],
            };
        }
        // 0 to 8 (the XML's range)
        let n = usize::try_from(self.wind_levels)
            .unwrap_or(0)
            .min(MAX_LEVELS);
        Wind::new(&levels[..n])
    }

    /// The descent's design, checked.
    fn design(&self) -> Result<Design, DescentError> {
        let drogue = match self.drogue_used {
            true => Some(Drogue {
                sizing: self.sizing(DROGUE)?,
                t_ls: self.drogue_t_deploy,
                release: self.drogue_release,
            }),
            false => None,
        };
        let trigger = match self.main_trigger {
            0 => Trigger::After(self.main_t_trigger),
            _ => Trigger::Below(self.main_h_trigger),
        };
        let d = Design {
            m: self.m,
            g: self.g,
            CDA_v: self.CDA_v,
            h0: self.h0,
            v0: [self.v_x0, self.v_y0, self.v_z0],
            atmosphere: self.atmosphere()?,
            wind: self.wind()?,
            drogue,
            main: Main {
                sizing: self.sizing(MAIN)?,
                trigger,
                lag: self.main_lag,
            },
        };
        d.check()?;
        Ok(d)
    }

    /// Each canopy's sizing density \[kg/m3\].
    fn rho_s(&self) -> [f64; 2] {
        [self.drogue_rho_s, self.main_rho_s]
    }

    /// The course at release, with what is due then (a drogue deployed at once).
    fn course(&self) -> Result<Course, DescentError> {
        let mut c = Course::new(&self.design()?);
        c.time_events()?;
        Ok(c)
    }
}

/// Where the model is in its life.
#[derive(Clone, Debug)]
enum Phase {
    /// Before initialization ends: the course at release, built on the first Get and kept
    /// (or the failure to build it) until a parameter changes.
    Setup(Option<Result<Box<Course>, Error>>),
    /// Co-Simulation: the precomputed descent.
    Cs(Box<Cs>),
    /// Model Exchange: the importer integrates the states.
    Me(Box<Me>),
}

/// Co-Simulation after initialization.
#[derive(Clone, Debug)]
struct Cs {
    descent: Descent,
    /// The time since release \[s\] and the outputs there.
    t: f64,
    point: Point,
}

impl Cs {
    fn new(descent: Descent, t: f64) -> Cs {
        let point = Point::of_descent(&descent, t);
        Cs { descent, t, point }
    }

    /// Whether the step that got here reached touchdown.
    fn ended(&self) -> bool {
        self.t >= self.descent.touchdown.t
    }
}

/// The FMU's model: parameters, experiment and phase.
#[derive(Clone, Debug)]
pub struct ParachuteDescentModel {
    params: Params,
    /// Release \[s\].
    start_time: f64,
    /// The importer's tolerance, kept so that a state restores what was set; the descent
    /// runs at its own DEFAULT_RTOL whatever an importer passes.
    tolerance: f64,
    phase: Phase,
}

fn physics(e: DescentError) -> Error {
    Error::physics(e)
}

fn not_me() -> Error {
    Error::Phase("not in Model Exchange")
}

/// The rule for the value `v` of Real parameter `r` beyond the XML's range: velocities,
/// the ground, the day's offset and the wind may be negative; times and the vehicle's drag
/// area may be 0; the over-inflation and canopy blocks' own rules; > 0 for the rest.
fn checked_real(r: u32, v: f64) -> Result<f64, ParamError> {
    let name = (DESCRIPTION.lookup)(VarType::Real, r).map_or("?", |x| x.name);
    let free = [vr::v_x0, vr::v_y0, vr::v_z0, vr::h_ground, vr::dT];
    let wind = vr::wind_h_1..=vr::wind_n_8;
    if free.contains(&r) || wind.contains(&r) {
        return Ok(v);
    }
    let zero_ok = [
        vr::CDA_v,
        vr::drogue_t_deploy,
        vr::main_lag,
        vr::main_t_trigger,
    ];
    if zero_ok.contains(&r) {
        return non_negative(name, v);
    }
    for over in [block_vr::drogue_overshoot, block_vr::main_overshoot] {
        if let Some(checked) = over.rule(r, name, v) {
            return checked;
        }
    }
    match r {
        vr::main_h_trigger => positive(name, v),
        _ => canopy::checked_real(&CANOPIES, DESCRIPTION.lookup, r, v),
    }
}

/// Logs what the computed descent `d` passed in (`t0`, `t1`] \[s\] since release.
fn cs_passed(events: EventSink<'_>, d: &Descent, t0: f64, t1: f64) {
    let td = Some((d.touchdown.t, d.touchdown.y));
    event_text::passed(events, &d.canopy, d.t_trigger, td, t0, t1, true);
}

impl ParachuteDescentModel {
    /// The course at release being set up (built on first use, a failure remembered).
    fn setup_course(&mut self) -> Result<&Course, Error> {
        let Phase::Setup(built) = &mut self.phase else {
            return Err(Error::Phase("initialization has ended"));
        };
        let params = &self.params;
        built
            .get_or_insert_with(|| params.course().map(Box::new).map_err(physics))
            .as_ref()
            .map(|c| &**c)
            .map_err(Clone::clone)
    }

    /// The values at the current instant.
    fn point(&mut self) -> Result<Point, Error> {
        match &self.phase {
            Phase::Cs(cs) => Ok(cs.point.clone()),
            Phase::Me(me) => Ok(me.point()),
            Phase::Setup(_) => Ok(Point::of_course(self.setup_course()?, None)),
        }
    }

    /// The design in force.
    fn design(&mut self) -> Result<Design, Error> {
        match &self.phase {
            Phase::Cs(cs) => Ok(cs.descent.design),
            Phase::Me(me) => Ok(me.course.design),
            Phase::Setup(_) => Ok(self.setup_course()?.design),
        }
    }

    /// The event indicators at the current instant: Model Exchange's, else their values
    /// on the exact descent.
    fn indicators(&mut self) -> Result<[f64; INDICATORS], Error> {
        match &self.phase {
            Phase::Me(me) => Ok(me.indicators()),
            Phase::Cs(cs) => Ok(outputs::raw_indicators_on(&cs.descent, cs.t)),
            Phase::Setup(_) => Ok(outputs::raw_indicators(self.setup_course()?, false)),
        }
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

    /// Whether every opening so far lies where Eq. 2 is validated.
    fn in_validity_range(&mut self) -> Result<bool, Error> {
        let d = self.design()?;
        let p = self.point()?;
        Ok(event_text::in_validity_range(&d, self.params.rho_s(), &p))
    }
}

impl Model for ParachuteDescentModel {
    const DESCRIPTION: &'static Description = &DESCRIPTION;

    fn new() -> Self {
        ParachuteDescentModel {
            params: Params::START,
            start_time: 0.0,
            tolerance: DEFAULT_RTOL,
            phase: Phase::Setup(None),
        }
    }

    fn get_real(&mut self, r: u32) -> Result<f64, Error> {
        if let Some(v) = self.params.real(r) {
            return Ok(v);
        }
        if let Some(i) = outputs::indicator_index(r) {
            return Ok(self.indicators()?[i]);
        }
        if let Some(v) = outputs::calculated(&self.design()?, r) {
            return Ok(v);
        }
        outputs::output(&self.point()?, r).ok_or(Error::NoValue(VarType::Real, r))
    }

    #[inline]
    fn cached_reals(&self, vrs: &[u32], values: &mut [f64]) -> bool {
        let Phase::Cs(cs) = &self.phase else {
            return false;
        };
        for (r, out) in vrs.iter().zip(values.iter_mut()) {
            match outputs::output(&cs.point, *r) {
                Some(v) => *out = v,
                None => return false,
            }
        }
        true
    }

    fn get_integer(&mut self, r: u32) -> Result<i32, Error> {
        if let Some(v) = self.params.integer(r) {
            return Ok(v);
        }
        let p = self.point()?;
        outputs::integer(&p, r).ok_or(Error::NoValue(VarType::Integer, r))
    }

    fn get_boolean(&mut self, r: u32) -> Result<bool, Error> {
        match self.params.boolean(r) {
            Some(v) => Ok(v),
            None if r == vr::touchdown => Ok(self.point()?.touchdown.is_some()),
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
            canopy::checked_integer(&CANOPIES, r, v)?;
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
        if !start_time.is_finite() {
            return Err(Error::NotFinite("startTime", start_time));
        }
        self.start_time = start_time;
        self.tolerance = tolerance.unwrap_or(DEFAULT_RTOL);
        self.invalidate();
        Ok(())
    }

    fn exit_initialization_mode(
        &mut self,
        interface: Interface,
        events: EventSink<'_>,
    ) -> Result<(), Error> {
        let d = self.params.design().map_err(physics)?;
        event_text::design_validity(events, &d, self.params.rho_s());
        self.phase = match interface {
            Interface::CoSimulation => {
                let descent = Descent::new(&d, DEFAULT_RTOL).map_err(physics)?;
                cs_passed(events, &descent, f64::NEG_INFINITY, 0.0);
                Phase::Cs(Box::new(Cs::new(descent, 0.0)))
            }
            Interface::ModelExchange => {
                let me = Me::new(self.params.course().map_err(physics)?, events);
                Phase::Me(Box::new(me))
            }
        };
        Ok(())
    }

    fn time(&self) -> f64 {
        self.start_time
            + match &self.phase {
                Phase::Setup(_) => 0.0,
                Phase::Cs(cs) => cs.t,
                Phase::Me(me) => me.course.t,
            }
    }

    fn initialized(&self) -> Option<Interface> {
        match &self.phase {
            Phase::Setup(_) => None,
            Phase::Cs(_) => Some(Interface::CoSimulation),
            Phase::Me(_) => Some(Interface::ModelExchange),
        }
    }

    fn save(&self, w: &mut Writer) {
        state::save(self, w)
    }

    fn load(r: &mut Reader<'_>, interface: Interface) -> Result<Self, ReadError> {
        state::load(r, interface)
    }
}

impl CoSimulation for ParachuteDescentModel {
    /// Each segment's start (line stretches, the trigger, cuts, fill ends, kinks), each
    /// stage's peak and the touchdown.
    fn next_event(&mut self, after: f64, t_end: f64) -> Option<f64> {
        let start = self.start_time;
        let Phase::Cs(cs) = &self.phase else {
            return None;
        };
        outputs::event_times(&cs.descent)
            .map(|tau| start + tau)
            .filter(|te| after < *te && *te <= t_end)
            .min_by(f64::total_cmp)
    }

    fn do_step(&mut self, t_end: f64, events: EventSink<'_>) -> Result<(), Error> {
        let start = self.start_time;
        let Phase::Cs(cs) = &mut self.phase else {
            return Err(Error::Phase("not initialized for Co-Simulation"));
        };
        if cs.ended() {
            return Err(Error::Phase(
                "the descent has ended at touchdown: no step goes further",
            ));
        }
        let t0 = cs.t;
        let t1 = (t_end - start).min(cs.descent.touchdown.t);
        cs.t = t1;
        cs.point = Point::of_descent(&cs.descent, t1);
        cs_passed(events, &cs.descent, t0, t1);
        Ok(())
    }

    fn terminated(&self) -> bool {
        matches!(&self.phase, Phase::Cs(cs) if cs.ended())
    }
}

impl ModelExchange for ParachuteDescentModel {
    fn set_time(&mut self, t: f64) -> Result<(), Error> {
        let start = self.start_time;
        self.me()?.set_time(t - start);
        Ok(())
    }

    fn set_continuous_states(&mut self, x: &[f64]) -> Result<(), Error> {
        let mut y = [0.0; 6];
        y.copy_from_slice(x);
        self.me()?.set_states(y);
        Ok(())
    }

    fn continuous_states(&mut self, x: &mut [f64]) -> Result<(), Error> {
        x.copy_from_slice(&self.me()?.course.y);
        Ok(())
    }

    fn nominals(&mut self, x: &mut [f64]) -> Result<(), Error> {
        // before initialization from the start values: lengths h0, speeds the release's
        let d = match &self.phase {
            Phase::Me(me) => me.course.design,
            _ => self.params.design().map_err(physics)?,
        };
        let V = d.v0.iter().map(|v| v * v).sum::<f64>().sqrt().max(1.0);
        x.copy_from_slice(&[d.h0, d.h0, d.h0, V, V, V]);
        Ok(())
    }

    fn derivatives(&mut self, dx: &mut [f64]) -> Result<(), Error> {
        let dy = self.me()?.point().dy;
        if let Some(v) = dy.iter().find(|v| !v.is_finite()) {
            return Err(Error::NotFinite("a state derivative", *v));
        }
        dx.copy_from_slice(&dy);
        Ok(())
    }

    fn event_indicators(&mut self, z: &mut [f64]) -> Result<(), Error> {
        z.copy_from_slice(&self.me()?.indicators());
        Ok(())
    }

    fn event_update(&mut self, events: EventSink<'_>) -> Result<EventInfo, Error> {
        let start = self.start_time;
        let info = self.me()?.event_update(events).map_err(physics)?;
        Ok(EventInfo {
            next_event_time: info.next_event_time.map(|t| start + t),
            ..info
        })
    }

    /// Event mode is asked for where a state event has passed unhandled (a host that does
    /// not locate the indicators' crossings).
    fn completed_integrator_step(&mut self, events: EventSink<'_>) -> Result<bool, Error> {
        let me = self.me()?;
        me.accepted(events);
        Ok(me.event_due())
    }
}

#[cfg(test)]
mod tests;
