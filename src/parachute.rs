//! The parachute model behind the generic FMI layer: maps value references (generated from
//! modelDescription.xml) to the physics core. Like a Reference-FMU's `model.c`, it knows the
//! variables but not the C ABI.
//!
//! The model is in one `Phase` at a time: before initialization ends (`Setup`), as
//! Co-Simulation (`Cs`, with the precomputed descent) or as Model Exchange (`Me`, with the
//! importer's states). Each phase holds exactly what it needs, so no path has to assume that
//! something exists, and a deserialized state can only be one of these.

use crate::fmi::bytes::{ReadError, Reader, Writer};
use crate::fmi::model::{
    load_real, CoSimulation, Error, EventInfo, EventSink, Interface, Model, ModelExchange,
};
use crate::fmi::vars::{Description, VarType};
use crate::parachute_description::{vr, Params, Value, DESCRIPTION};
use crate::physics::derivatives::{partials, shock_indicator, time_derivs, At, Known, TimeDerivs};
use crate::physics::params::{non_negative, positive, steady_factor, ParamError};
use crate::physics::trajectory::DEFAULT_RTOL;
use crate::physics::{Canopy, Inputs, Parachute, Sample, Trajectory};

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
        Inputs {
            canopy: if self.canopy_no != 0 {
                self.canopy_no
            } else {
                self.canopy
            },
            m: self.m,
            V0: self.V0,
            V_s: self.V_s,
            rho: self.rho,
            g: self.g,
            SF: self.SF,
            D0: self.use_D0.then_some(self.D0_user),
            CD0: self.use_CD0.then_some(self.CD0_user),
            n: self.use_n.then_some(self.n_user),
            beta: self.use_beta.then_some(self.beta_user),
            CDA_i: self.CDA_i,
        }
    }

    fn parachute(&self) -> Result<Parachute, Error> {
        Parachute::new(&self.inputs()).map_err(Error::physics)
    }

    fn trajectory(&self, rtol: f64) -> Result<Trajectory, Error> {
        Trajectory::new(self.parachute()?, rtol).map_err(Error::physics)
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

/// Model Exchange after initialization: the importer's time and states, and the events.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Me {
    p: Parachute,
    /// Absolute time \[s\] (fmi2SetTime).
    t: f64,
    /// States \[V, x\] (fmi2SetContinuousStates).
    y: [f64; 2],
    /// Running maximum of F_D over the event and accepted points so far \[N\], and its instant
    /// since line stretch \[s\].
    F_max: f64,
    t_O: f64,
    /// Whether the shock indicator was positive (F_D rising) at the last accepted point.
    rising: bool,
    /// The time event t = t_f has been handled.
    t_f_done: bool,
    /// The shock indicator from t_f on: -1 or 1, the sign it had there.
    z_shock_after: f64,
    steady: bool,
    t_steady: f64,
    x_steady: f64,
    /// The steady indicator once steady was found (nothing more to find).
    z_steady_after: f64,
}

/// One instant's values, from either interface.
#[derive(Clone, Copy)]
struct Point {
    p: Parachute,
    tau: f64,
    V: f64,
    x: f64,
    CDA: f64,
    F_D: f64,
    a: f64,
    F_max: f64,
    t_O: f64,
    a_max_g: f64,
    steady: bool,
    t_steady: f64,
    x_steady: f64,
}

fn point_of(tr: &Trajectory, s: &Sample) -> Point {
    let shock = tr.shock(s);
    Point {
        p: tr.p,
        tau: s.t,
        V: s.V,
        x: s.x,
        CDA: s.CDA,
        F_D: s.F_D,
        a: s.a,
        F_max: shock.F_max,
        t_O: shock.t_O,
        a_max_g: shock.a_max_g,
        steady: s.t >= tr.t_steady,
        t_steady: tr.t_steady,
        x_steady: tr.x_steady,
    }
}

/// The two event indicators at sample `s` of descent `tr`, as [`Me::indicators`] gives them
/// on it: the shock indicator while filling, then the sign it had at t_f; the steady
/// criterion from t_f, then -1 if the descent was steady at t_f and 1 if it became so later.
fn indicators_on(tr: &Trajectory, s: &Sample) -> [f64; 2] {
    let p = &tr.p;
    if s.t < p.t_f {
        return [shock_indicator(p, s.t, s.V), -1.0];
    }
    let V_f = tr.sample(p.t_f, &mut 0).V;
    let z_shock = if shock_indicator(p, p.t_f, V_f) > 0.0 {
        1.0
    } else {
        -1.0
    };
    let z_steady = match (s.t >= tr.t_steady, tr.t_steady <= p.t_f) {
        (false, _) => p.steady_margin(s.V),
        (true, true) => -1.0,
        (true, false) => 1.0,
    };
    [z_shock, z_steady]
}

/// The texts of the events both interfaces report (logEvents).
mod event_text {
    use crate::fmi::model::EventSink;

    pub fn peak(events: EventSink<'_>, F_D: f64, t: f64) {
        events(format_args!(
            "drag force peak F_D = {F_D} N at t = {t} s after line stretch"
        ));
    }

    pub fn filled(events: EventSink<'_>, t_f: f64) {
        events(format_args!(
            "canopy filled at t_f = {t_f} s after line stretch"
        ));
    }

    pub fn steady(events: EventSink<'_>, t: f64, x: f64) {
        events(format_args!(
            "steady descent at t = {t} s after line stretch, steady distance x = {x} m"
        ));
    }
}

impl Me {
    fn new(p: Parachute, start_time: f64) -> Me {
        Me {
            p,
            t: start_time,
            y: [p.V0, 0.0],
            F_max: p.F_D(p.CDA_i, p.V0),
            t_O: 0.0,
            rising: shock_indicator(&p, 0.0, p.V0) > 0.0,
            t_f_done: false,
            z_shock_after: 0.0,
            steady: false,
            t_steady: 0.0,
            x_steady: 0.0,
            z_steady_after: 0.0,
        }
    }

    fn point(&self, start_time: f64) -> Point {
        let p = self.p;
        let tau = self.t - start_time;
        let [V, x] = self.y;
        let CDA = p.CDA(tau);
        let F_D = p.F_D(CDA, V);
        let (F_max, t_O) = if F_D > self.F_max {
            (F_D, tau)
        } else {
            (self.F_max, self.t_O)
        };
        Point {
            p,
            tau,
            V,
            x,
            CDA,
            F_D,
            a: p.accel_of(F_D),
            F_max,
            t_O,
            a_max_g: p.a_max_g(F_max),
            steady: self.steady,
            t_steady: self.t_steady,
            x_steady: self.x_steady,
        }
    }

    /// The two event indicators: the opening shock (dF_D/dt during filling) and the steady
    /// criterion (eligible from t_f). Each is frozen, with the sign it had, once it has
    /// nothing left to find, so neither sits at or chatters around zero.
    fn indicators(&self, start_time: f64) -> [f64; 2] {
        let tau = self.t - start_time;
        let z_shock = if self.t_f_done {
            self.z_shock_after
        } else {
            shock_indicator(&self.p, tau, self.y[0])
        };
        let z_steady = match (self.t_f_done, self.steady) {
            (false, _) => -1.0,
            (true, false) => self.p.steady_margin(self.y[0]),
            (true, true) => self.z_steady_after,
        };
        [z_shock, z_steady]
    }

    /// Takes the current point into the running maximum of F_D, and reports a peak of F_D
    /// if the shock indicator has turned from rising to falling since the last point.
    fn record(&mut self, start_time: f64, events: EventSink<'_>) {
        let pt = self.point(start_time);
        self.F_max = pt.F_max;
        self.t_O = pt.t_O;
        if !self.t_f_done {
            let rising = self.indicators(start_time)[0] > 0.0;
            if self.rising && !rising {
                event_text::peak(events, pt.F_D, pt.tau);
            }
            self.rising = rising;
        }
    }

    /// The event update at the current point: the time event t_f, and the steady instant.
    fn event_update(&mut self, start_time: f64, events: EventSink<'_>) -> EventInfo {
        let p = self.p;
        let at_t_f = !self.t_f_done && self.t >= start_time + p.t_f;
        if at_t_f {
            // from here on the indicator keeps the sign the importer last saw (a host that
            // does not re-evaluate the indicators after a time event sees no crossing); F_D
            // can peak here only as the kink of the full canopy, which CS does not report
            // as a peak either
            let z = self.indicators(start_time)[0];
            self.z_shock_after = if z > 0.0 { 1.0 } else { -1.0 };
            self.t_f_done = true;
            self.rising = false;
            event_text::filled(events, p.t_f);
        }
        if self.t_f_done && !self.steady && p.is_steady(self.y[0]) {
            self.steady = true;
            self.t_steady = self.t - start_time;
            self.x_steady = self.y[1];
            // steady at the t_f event: the importer last saw -1; at a crossing: positive
            self.z_steady_after = if at_t_f { -1.0 } else { 1.0 };
            event_text::steady(events, self.t_steady, self.x_steady);
        }
        EventInfo {
            next_event_time: (!self.t_f_done).then_some(start_time + p.t_f),
            ..EventInfo::default()
        }
    }
}

/// The FMU's model: parameters, experiment and phase.
#[derive(Clone, Debug)]
pub struct ParachuteModel {
    params: Params,
    /// Line stretch \[s\].
    start_time: f64,
    rtol: f64,
    phase: Phase,
}

fn finite(name: &str, v: f64) -> Result<f64, Error> {
    if v.is_finite() {
        Ok(v)
    } else {
        Err(Error::Invalid(format!("{name} = {v} must be finite")))
    }
}

/// The calculated parameters of `p` by value reference.
fn calculated(p: &Parachute) -> [(u32, f64); 8] {
    [
        (vr::D0, p.D0),
        (vr::CD0, p.CD0),
        (vr::n, p.n),
        (vr::beta, p.beta),
        (vr::CDA0, p.CDA0),
        (vr::t_f, p.t_f),
        (vr::V_t, p.V_t),
        (vr::R_m, p.R_m),
    ]
}

/// Whether `r` is a calculated parameter.
fn is_calculated(r: u32) -> bool {
    matches!(
        r,
        vr::D0 | vr::CD0 | vr::n | vr::beta | vr::CDA0 | vr::t_f | vr::V_t | vr::R_m
    )
}

/// The outputs a co-simulation step leaves ready, in value-reference order: a master's
/// reads of them take no lookup ([`Model::cached_reals`]).
const CACHED: [u32; 5] = [vr::V, vr::x, vr::F_D, vr::a, vr::CDA];
// consecutive, as the XML numbers them (checked at compile time)
const _: () = assert!(CACHED[1] == CACHED[0] + 1);
const _: () = assert!(CACHED[2] == CACHED[0] + 2);
const _: () = assert!(CACHED[3] == CACHED[0] + 3);
const _: () = assert!(CACHED[4] == CACHED[0] + 4);

/// The values of [`CACHED`] in a sample.
#[inline]
fn cached(s: &Sample) -> [f64; 5] {
    [s.V, s.x, s.F_D, s.a, s.CDA]
}

/// An output (or a state derivative) at a point.
fn output(pt: &Point, r: u32) -> Result<f64, Error> {
    Ok(match r {
        vr::V | vr::der_x => pt.V,
        vr::x => pt.x,
        vr::F_D => pt.F_D,
        vr::a | vr::der_V => pt.a,
        vr::CDA => pt.CDA,
        vr::F_max => pt.F_max,
        vr::t_O => pt.t_O,
        vr::a_max_g => pt.a_max_g,
        vr::t_steady | vr::x_steady if !pt.steady => 0.0,
        vr::t_steady => pt.t_steady,
        vr::x_steady => pt.x_steady,
        _ => return Err(Error::NoValue(VarType::Real, r)),
    })
}

/// The error of a step whose descent is not finite. Out of line and by value: formatting
/// the sample's fields in place kept the sample in memory on the normal path, where the
/// step's copy into the instance read it back in pieces the stores could not forward.
#[cold]
#[inline(never)]
fn not_finite(t: f64, V: f64, x: f64) -> Error {
    Error::Physics(format!(
        "the descent at t = {t} s is not finite (V = {V}, x = {x}): the step leaves the model's range"
    ))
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
        let (params, rtol) = (&self.params, self.rtol);
        built
            .get_or_insert_with(|| params.trajectory(rtol))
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

    /// Reads the Model Exchange block of a serialized state and checks it against the run
    /// that could have written it.
    fn load_me(&self, r: &mut Reader<'_>) -> Result<Me, ReadError> {
        let p = self.params.parachute()?;
        let start = self.start_time;
        let mut me = Me::new(p, start);
        let mut f = |name: &str| -> Result<f64, ReadError> { Ok(finite(name, r.f64()?)?) };
        me.t = f("Model Exchange time")?;
        me.y = [f("V")?, f("x")?];
        me.F_max = f("F_max")?;
        me.t_O = f("t_O")?;
        me.z_shock_after = f("shock indicator")?;
        me.t_steady = f("t_steady")?;
        me.x_steady = f("x_steady")?;
        me.z_steady_after = f("steady indicator")?;
        me.rising = r.bool()?;
        me.t_f_done = r.bool()?;
        me.steady = r.bool()?;
        let tau = me.t - start;
        let checks = [
            (tau >= 0.0, "time before the start time"),
            (me.F_max >= 0.0, "negative F_max"),
            ((0.0..=tau).contains(&me.t_O), "t_O outside [0, t]"),
            (
                !me.t_f_done || me.t >= start + p.t_f,
                "t_f passed before t_f",
            ),
            (
                !me.t_f_done || me.z_shock_after.abs() == 1.0,
                "a shock indicator other than -1 or 1 after t_f",
            ),
            (!me.steady || me.t_f_done, "steady before t_f"),
            (
                me.steady || (me.t_steady == 0.0 && me.x_steady == 0.0),
                "a steady instant without steady descent",
            ),
            (
                !me.steady || (p.t_f <= me.t_steady && me.t_steady <= tau),
                "t_steady outside [t_f, t]",
            ),
            (
                !me.steady || me.z_steady_after.abs() == 1.0,
                "a steady indicator other than -1 or 1",
            ),
        ];
        match checks.iter().find(|(ok, _)| !ok) {
            None => Ok(me),
            Some((_, what)) => Err(format!("serialized FMU state is inconsistent: {what}")),
        }
    }
}

/// The physics' rule for the value of Real parameter `r` (the layer has checked the XML's
/// range, which cannot say "> 0" or "> 1").
fn checked_real(r: u32, v: f64) -> Result<f64, ParamError> {
    match r {
        vr::SF => steady_factor(v),
        vr::CDA_i => non_negative("CDA_i", v),
        _ => positive(
            (DESCRIPTION.lookup)(VarType::Real, r).map_or("?", |x| x.name),
            v,
        ),
    }
}

/// The rule for the value of Integer parameter `r`: `canopy` is a Table 1 number, and
/// `canopy_no` one too or 0 (use `canopy`).
fn checked_canopy(r: u32, v: i32) -> Result<i32, Error> {
    if r == vr::canopy {
        Canopy::checked(v).map_err(Error::Invalid)
    } else {
        Canopy::checked_no(v).map_err(Error::Invalid)
    }
}

/// Phase codes of the serialized state.
const SETUP: u32 = 0;
const CS: u32 = 1;
const ME: u32 = 2;

impl Model for ParachuteModel {
    const DESCRIPTION: &'static Description = &DESCRIPTION;

    fn new() -> Self {
        ParachuteModel {
            params: Params::START,
            start_time: 0.0,
            rtol: DEFAULT_RTOL,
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
                found.map_or_else(
                    || Err(Error::Invalid(format!("{r} is not calculated"))),
                    |(_, v)| Ok(v),
                )?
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
        self.params
            .integer(r)
            .ok_or(Error::NoValue(VarType::Integer, r))
    }

    fn get_boolean(&mut self, r: u32) -> Result<bool, Error> {
        match self.params.boolean(r) {
            Some(v) => Ok(v),
            None if r == vr::steady => Ok(self.point()?.steady),
            None => Err(Error::NoValue(VarType::Boolean, r)),
        }
    }

    fn set_real(&mut self, r: u32, v: f64) -> Result<(), Error> {
        let slot = self.params.real_mut(r);
        *slot.ok_or(Error::NotSettable(VarType::Real, r))? =
            checked_real(r, v).map_err(|e| Error::Invalid(e.to_string()))?;
        self.invalidate();
        Ok(())
    }

    fn set_integer(&mut self, r: u32, v: i32) -> Result<(), Error> {
        let slot = self.params.integer_mut(r);
        *slot.ok_or(Error::NotSettable(VarType::Integer, r))? = checked_canopy(r, v)?;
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
        // The tolerance drives the filling-phase integrator; below 1e-14 a double cannot
        // follow it, above 1e-2 the events would be meaningless.
        self.rtol = tolerance.map_or(DEFAULT_RTOL, |t| t.clamp(1e-14, 1e-2));
        self.invalidate();
        Ok(())
    }

    fn exit_initialization_mode(&mut self, interface: Interface) -> Result<(), Error> {
        let start = self.start_time;
        self.phase = match interface {
            Interface::CoSimulation => Phase::Cs(Cs::new(self.take_trajectory()?, start, start)),
            Interface::ModelExchange => Phase::Me(Me::new(self.params.parachute()?, start)),
        };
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
                return Err(Error::Invalid(format!(
                "value reference {known} is not a known of the partial derivatives (V, x, m, V0)"
            )))
            }
        };
        let at = At {
            t: pt.tau,
            V: pt.V,
            CDA: pt.CDA,
            F_D: pt.F_D,
            F_max: pt.F_max,
        };
        let d = partials(&pt.p, &at, !self.params.use_D0, known);
        Ok(match unknown {
            vr::V | vr::der_x => d.V,
            vr::x => d.x,
            vr::F_D => d.F_D,
            vr::a | vr::der_V => d.a,
            vr::CDA => d.CDA,
            vr::F_max => d.F_max,
            vr::a_max_g => d.a_max_g,
            vr::t_O | vr::t_steady | vr::x_steady => 0.0,
            _ => {
                return Err(Error::Invalid(format!(
                    "value reference {unknown} is not an output or a state derivative"
                )))
            }
        })
    }

    fn save(&self, w: &mut Writer) {
        self.params.save(w);
        w.f64(self.start_time);
        w.f64(self.rtol);
        match &self.phase {
            // what Setup caches is derived from the above again on load
            Phase::Setup(_) => w.u32(SETUP),
            Phase::Cs(cs) => {
                w.u32(CS);
                w.f64(cs.t);
            }
            Phase::Me(me) => {
                w.u32(ME);
                for v in [me.t, me.y[0], me.y[1], me.F_max, me.t_O, me.z_shock_after] {
                    w.f64(v);
                }
                for v in [me.t_steady, me.x_steady, me.z_steady_after] {
                    w.f64(v);
                }
                for b in [me.rising, me.t_f_done, me.steady] {
                    w.bool(b);
                }
            }
        }
    }

    fn load(r: &mut Reader<'_>, interface: Interface) -> Result<Self, ReadError> {
        let mut m = ParachuteModel::new();
        Params::load(r, |vr, v| match v {
            Value::Real(x) => load_real(&mut m, vr, x),
            Value::Integer(i) => Ok(m.set_integer(vr, i)?),
            Value::Boolean(b) => Ok(m.set_boolean(vr, b)?),
        })?;
        m.start_time = finite("startTime", r.f64()?)?;
        let rtol = r.f64()?;
        if !(1e-14..=1e-2).contains(&rtol) {
            return Err(format!(
                "serialized FMU state has an invalid tolerance {rtol}"
            ));
        }
        m.rtol = rtol;
        let start = m.start_time;
        m.phase = match (r.u32()?, interface) {
            (SETUP, _) => Phase::Setup(None),
            (CS, Interface::CoSimulation) => {
                let t = finite("time", r.f64()?)?;
                if t < start {
                    return Err(format!(
                        "serialized FMU state has time {t} before its start time {start}"
                    ));
                }
                Phase::Cs(Cs::new(m.params.trajectory(rtol)?, start, t))
            }
            (ME, Interface::ModelExchange) => Phase::Me(m.load_me(r)?),
            (code, _) => {
                return Err(format!(
                    "serialized FMU state has phase {code}, which a {interface:?} instance cannot be in"
                ))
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
    for pk in tr.peaks().iter().filter(|pk| passed(pk.t)) {
        event_text::peak(events, pk.F_D, pk.t);
    }
    if passed(tr.p.t_f) {
        event_text::filled(events, tr.p.t_f);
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
        let tr = &cs.traj;
        let peaks = tr.peaks().iter().map(|pk| pk.t);
        peaks
            .chain([tr.p.t_f, tr.t_steady])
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
            return Err(Error::Invalid(format!(
                "order {order} is not 1 or 2 (maxOutputDerivativeOrder = 2)"
            )));
        }
        let k = order as usize;
        let TimeDerivs { V, x, F_D, CDA } =
            time_derivs(&pt.p, pt.tau, pt.V, pt.x).ok_or_else(|| {
                Error::Physics(format!(
                    "d^{k}/dt^{k} is infinite at t = {} (beta < 2)",
                    pt.tau
                ))
            })?;
        // F_max follows F_D while F_D rises through a new maximum, and is constant otherwise
        let rising = pt.F_D >= pt.F_max && F_D[1] > 0.0;
        let F_max = if rising { F_D[k] } else { 0.0 };
        Ok(match r {
            vr::V => V[k],
            vr::x => x[k],
            vr::F_D => F_D[k],
            vr::a => -F_D[k] / pt.p.m,
            vr::CDA => CDA[k],
            vr::F_max => F_max,
            vr::a_max_g => F_max / (pt.p.m * pt.p.g),
            _ => 0.0, // t_O, t_steady, x_steady: piecewise constant
        })
    }
}

impl ModelExchange for ParachuteModel {
    fn set_time(&mut self, t: f64) -> Result<(), Error> {
        self.me()?.t = t;
        Ok(())
    }

    fn set_continuous_states(&mut self, x: &[f64]) -> Result<(), Error> {
        self.me()?.y = [x[0], x[1]];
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
mod tests {
    use super::*;
    use crate::fmi::vars::{lookup, VarType};
    use crate::parachute_description::{lookup as generated, VARIABLES};

    #[test]
    fn the_generated_lookup_agrees_with_the_table() {
        for ty in [
            VarType::Real,
            VarType::Integer,
            VarType::Boolean,
            VarType::String,
        ] {
            for r in 0..1000 {
                assert_eq!(generated(ty, r), lookup(&VARIABLES, ty, r), "{ty:?} {r}");
            }
        }
    }

    /// Co-Simulation (and the instance before initialization) gives the event indicators
    /// Model Exchange has on the same descent: the shock indicator while filling and the
    /// sign it had at t_f afterwards, the steady criterion from t_f and then the sign it had
    /// when the descent became steady. Three descents: the paper's default (F_D falling at
    /// t_f, steady later), a small canopy (D0 = 2 m: F_D still rising at t_f) and a slow one
    /// (V0 = 10 m/s, SF = 2: steady at t_f itself); at t_f exactly and on a grid.
    #[test]
    fn co_simulation_gives_the_event_indicators_model_exchange_has_on_its_descent() {
        let cases: [&[(u32, f64)]; 3] = [
            &[],
            &[(vr::use_D0, 1.0), (vr::D0_user, 2.0)],
            &[(vr::V0, 10.0), (vr::SF, 2.0)],
        ];
        let mut after = Vec::new();
        for set in cases {
            after.push(indicators_along_a_descent(set));
        }
        // (z_shock, z_steady) after t_f and at the end: the signs each case is chosen for
        assert_eq!(after[0], [-1.0, 1.0]);
        assert_eq!(after[1][0], 1.0, "F_D rises at t_f with a small canopy");
        assert_eq!(after[2][1], -1.0, "steady at t_f");
    }

    /// Runs a CS and an ME model with parameters `set` (Booleans as 0/1) side by side, the
    /// ME states taken from the CS run at t_f and at 10 ms steps to 8 s, and asserts that
    /// the indicators agree; returns them at the end.
    fn indicators_along_a_descent(set: &[(u32, f64)]) -> [f64; 2] {
        let z = |m: &mut ParachuteModel| {
            [
                m.get_real(vr::z_shock).unwrap(),
                m.get_real(vr::z_steady).unwrap(),
            ]
        };
        let sink = &mut |_: std::fmt::Arguments<'_>| {};
        let model = |kind| {
            let mut m = ParachuteModel::new();
            for &(r, v) in set {
                match r {
                    vr::use_D0 => m.set_boolean(r, v != 0.0).unwrap(),
                    _ => m.set_real(r, v).unwrap(),
                }
            }
            m.setup_experiment(0.0, None).unwrap();
            let before = z(&mut m);
            m.exit_initialization_mode(kind).unwrap();
            (m, before)
        };
        let (mut cs, before) = model(Interface::CoSimulation);
        let (mut me, _) = model(Interface::ModelExchange);
        me.event_update(sink).unwrap();
        assert_eq!(before, z(&mut me), "at line stretch, before initialization");
        assert_eq!(before[1], -1.0);
        let t_f = cs.get_real(vr::t_f).unwrap();
        let mut times: Vec<f64> = (1..=800).map(|k| k as f64 * 0.01).collect();
        times.push(t_f);
        times.sort_by(f64::total_cmp);
        for t in times {
            cs.do_step(t, sink).unwrap();
            let x = [cs.get_real(vr::V).unwrap(), cs.get_real(vr::x).unwrap()];
            me.set_time(t).unwrap();
            me.set_continuous_states(&x).unwrap();
            me.event_update(sink).unwrap();
            assert_eq!(z(&mut cs), z(&mut me), "t = {t}");
        }
        z(&mut cs)
    }

    #[test]
    fn a_failed_descent_is_built_once_and_remembered() {
        let mut m = ParachuteModel::new();
        // a filling phase too stiff for the explicit integrator's step limit
        for (r, v) in [(vr::m, 1e-3), (vr::V_s, 1e-2), (vr::V0, 1e-2)] {
            m.set_real(r, v).unwrap();
        }
        let first = m.get_real(vr::F_D).unwrap_err();
        assert!(
            matches!(&first, Error::Physics(e) if e.contains("steps")),
            "{first}"
        );
        assert!(matches!(&m.phase, Phase::Setup(Some(Err(e))) if *e == first));
        assert_eq!(m.get_real(vr::x).unwrap_err(), first);
        assert_eq!(
            m.exit_initialization_mode(Interface::CoSimulation)
                .unwrap_err(),
            first
        );
        // a parameter change forgets it
        m.set_real(vr::V0, 100.0).unwrap();
        assert!(matches!(&m.phase, Phase::Setup(None)));
        assert!(m.get_real(vr::F_D).is_ok());
    }

    #[test]
    fn the_start_values_are_the_physics_defaults() {
        assert_eq!(Params::START.inputs(), Inputs::default());
    }

    /// A Model Exchange instance of the default parachute whose experiment starts at
    /// `start` \[s\].
    fn me_from(start: f64) -> ParachuteModel {
        let mut m = ParachuteModel::new();
        m.setup_experiment(start, None).unwrap();
        m.exit_initialization_mode(Interface::ModelExchange)
            .unwrap();
        m
    }

    /// An importer's visit at `tau` after the start \[s\] with the states `y`: the
    /// indicators it reads, then an event update; returns them and the indicators after.
    fn visit(m: &mut ParachuteModel, tau: f64, y: [f64; 2]) -> ([f64; 2], [f64; 2]) {
        m.set_time(m.start_time + tau).unwrap();
        m.set_continuous_states(&y).unwrap();
        let (mut before, mut after) = ([0.0; 2], [0.0; 2]);
        m.event_indicators(&mut before).unwrap();
        m.event_update(&mut |_| {}).unwrap();
        m.event_indicators(&mut after).unwrap();
        (before, after)
    }

    #[test]
    fn model_exchange_measures_every_instant_from_the_start_time() {
        // start + tau - start == tau for these, so both instances see the same instants
        let (mut a, mut b) = (me_from(0.0), me_from(64.0));
        let p = a.parachute().unwrap();
        let visits = [(0.25, [95.0, 24.0]), (0.5, [90.0, 47.0])];
        for (tau, y) in visits {
            assert_eq!(visit(&mut a, tau, y), visit(&mut b, tau, y), "tau = {tau}");
        }
        // the time event t_f, then a steady state at tau = 2
        for m in [&mut a, &mut b] {
            visit(m, p.t_f, [3.0 * p.V_t, 60.0]);
            visit(m, 2.0, [p.V_t, 70.0]);
            assert_eq!(m.get_real(vr::t_steady), Ok(2.0));
            assert_eq!(m.get_real(vr::x_steady), Ok(70.0));
        }
    }

    #[test]
    fn the_steady_indicator_keeps_the_sign_the_importer_last_saw() {
        let p = me_from(0.0).parachute().unwrap();
        // steady already at the time event t_f: the importer saw -1 before it
        let mut at_t_f = me_from(0.0);
        let (before, after) = visit(&mut at_t_f, p.t_f, [p.V_t, 60.0]);
        assert_eq!((before[1], after[1]), (-1.0, -1.0));
        assert_eq!(visit(&mut at_t_f, 3.0, [p.V_t, 80.0]).0[1], -1.0);
        // steady at a crossing after t_f: the importer saw the margin turn positive
        let mut later = me_from(0.0);
        visit(&mut later, p.t_f, [3.0 * p.V_t, 60.0]);
        let (before, after) = visit(&mut later, 2.0, [p.V_t, 70.0]);
        assert!(before[1] > 0.0, "{before:?}");
        assert_eq!(after[1], 1.0);
    }

    #[test]
    fn co_simulation_reads_agree_on_the_hot_path_and_the_general_one() {
        let mut m = ParachuteModel::new();
        m.set_integer(vr::canopy_no, 5).unwrap();
        assert_eq!(m.get_integer(vr::canopy_no), Ok(5));
        m.exit_initialization_mode(Interface::CoSimulation).unwrap();
        let Phase::Cs(cs) = &m.phase else {
            unreachable!()
        };
        let (t_steady, x_steady) = (cs.traj.t_steady, cs.traj.x_steady);
        // every cached value, in another order and repeated
        let hot = [vr::CDA, vr::V, vr::x, vr::F_D, vr::a, vr::V];
        for t in [0.0, 0.5 * t_steady, 2.0 * t_steady] {
            if t > 0.0 {
                m.do_step(t, &mut |_| {}).unwrap();
            }
            let mut values = [0.0; 6];
            assert!(m.cached_reals(&hot, &mut values));
            assert_eq!(values, hot.map(|r| m.get_real(r).unwrap()), "t = {t}");
            // one value it does not keep (either side of the range) and it answers none
            for other in [vr::V - 1, vr::CDA + 1] {
                assert!(!m.cached_reals(&[vr::V, other], &mut [0.0; 2]), "{other}");
            }
            // t_steady and x_steady are 0 until the descent is steady
            let steady = t > t_steady;
            assert_eq!(m.get_boolean(vr::steady), Ok(steady));
            let expected = if steady {
                (t_steady, x_steady)
            } else {
                (0.0, 0.0)
            };
            let read = (m.get_real(vr::t_steady), m.get_real(vr::x_steady));
            assert_eq!(read, (Ok(expected.0), Ok(expected.1)), "t = {t}");
        }
    }

    #[test]
    fn a_descent_that_is_not_finite_is_named_with_its_time_and_values() {
        let e = not_finite(2.5, f64::INFINITY, f64::NAN);
        assert_eq!(
            e.to_string(),
            "the descent at t = 2.5 s is not finite (V = inf, x = NaN): the step leaves the model's range"
        );
    }

    #[test]
    fn only_a_co_simulation_instance_keeps_values_ready() {
        let mut m = ParachuteModel::new();
        assert!(!m.cached_reals(&[vr::V], &mut [0.0]));
        m.exit_initialization_mode(Interface::ModelExchange)
            .unwrap();
        assert!(!m.cached_reals(&[vr::V], &mut [0.0]));
        // what a co-simulation instance keeps ready are Reals of the model
        for r in CACHED {
            assert!(
                crate::parachute_description::lookup(VarType::Real, r).is_some(),
                "{r}"
            );
        }
    }

    #[test]
    fn model_exchange_functions_refuse_a_co_simulation_instance() {
        let mut m = ParachuteModel::new();
        m.exit_initialization_mode(Interface::CoSimulation).unwrap();
        assert_eq!(m.set_time(1.0), Err(Error::Phase("not in Model Exchange")));
        assert_eq!(m.event_indicators(&mut [0.0; 2]), Err(not_me()));
    }

    #[test]
    fn every_parameter_reads_back_what_was_set() {
        crate::fmi::model::check_read_back::<super::ParachuteModel>();
    }

    /// The descent's t_f, t_steady and peak instants of a Co-Simulation instance \[s\].
    fn events_of(m: &ParachuteModel) -> (f64, f64, Vec<f64>) {
        let Phase::Cs(cs) = &m.phase else {
            unreachable!()
        };
        let peaks = cs.traj.peaks().iter().map(|pk| pk.t).collect();
        (cs.traj.p.t_f, cs.traj.t_steady, peaks)
    }

    #[test]
    fn co_simulation_reports_each_event_once_in_the_step_that_contains_it() {
        for start in [0.0, 64.0] {
            let mut m = ParachuteModel::new();
            m.setup_experiment(start, None).unwrap();
            m.exit_initialization_mode(Interface::CoSimulation).unwrap();
            let (t_f, t_steady, peaks) = events_of(&m);
            assert!(!peaks.is_empty());
            // steps that end exactly at t_f and at t_steady, and steps that start there
            let ends = [0.5 * t_f, t_f, 1.5 * t_f, t_steady, 2.0 * t_steady];
            let mut t0 = start;
            for t1 in ends.map(|tau| start + tau) {
                let mut said = Vec::new();
                m.do_step(t1, &mut |a| said.push(a.to_string())).unwrap();
                // the instants since line stretch that the step covers
                let inside = |tau: f64| t0 - start < tau && tau <= t1 - start;
                let count = |what: &str| said.iter().filter(|s| s.contains(what)).count();
                let peaks_inside = peaks.iter().filter(|t| inside(**t)).count();
                assert_eq!(count("peak"), peaks_inside, "({t0}, {t1}]: {said:?}");
                assert_eq!(count("filled"), inside(t_f) as usize, "({t0}, {t1}]");
                assert_eq!(count("steady"), inside(t_steady) as usize, "({t0}, {t1}]");
                t0 = t1;
            }
        }
    }

    /// Over 200 steps of filling: how often dF_D/dt > 0 was seen below the running maximum
    /// and at it, asserting dF_max/dt is 0 in the first case and dF_D/dt in the second.
    fn shock_slopes(mut m: ParachuteModel) -> (usize, usize) {
        m.exit_initialization_mode(Interface::CoSimulation).unwrap();
        let (t_f, _, _) = events_of(&m);
        let (mut below, mut at) = (0, 0);
        for k in 1..=200 {
            m.do_step(k as f64 * t_f / 200.0, &mut |_| {}).unwrap();
            let dF_D = m.output_derivative(vr::F_D, 1).unwrap();
            let dF_max = m.output_derivative(vr::F_max, 1).unwrap();
            let (F_D, F_max) = (m.get_real(vr::F_D).unwrap(), m.get_real(vr::F_max).unwrap());
            if dF_D > 0.0 && F_D < F_max {
                assert_eq!(dF_max, 0.0, "step {k}");
                below += 1;
            } else if dF_D > 0.0 {
                assert_eq!(dF_max, dF_D, "step {k}");
                at += 1;
            }
        }
        (below, at)
    }

    #[test]
    fn the_opening_shock_rises_with_F_D_only_through_a_new_maximum() {
        // the paper's case: F_D rises from 0, each step a new maximum
        assert!(shock_slopes(ParachuteModel::new()).1 > 0);
        // a pilot drag area of 10 % with beta = 2: F_D first falls, rises below its start
        // value for about a fifth of t_f, then passes it
        let mut m = ParachuteModel::new();
        m.set_boolean(vr::use_beta, true).unwrap();
        m.set_real(vr::beta_user, 2.0).unwrap();
        let CDA0 = m.get_real(vr::CDA0).unwrap();
        m.set_real(vr::CDA_i, 0.1 * CDA0).unwrap();
        let (below, at) = shock_slopes(m);
        assert!(below > 0 && at > 0, "{below} {at}");
    }

    #[test]
    fn output_derivatives_are_the_outputs_differentiated() {
        const OUTPUTS: [u32; 7] = [
            vr::V,
            vr::x,
            vr::F_D,
            vr::a,
            vr::CDA,
            vr::F_max,
            vr::a_max_g,
        ];
        let mut m = ParachuteModel::new();
        m.exit_initialization_mode(Interface::CoSimulation).unwrap();
        let (t_f, _, _) = events_of(&m);
        // central differences with h = 1e-4 t_f: the descent changes on a time scale of about
        // t_f/10, so their truncation errors are about (h/(t_f/10))^2 = 1e-6 of the scale
        // f/t_f^k; rounding adds eps f/h^k, below 1e-7 of it. 1e-4 leaves room for both.
        let h = 1e-4 * t_f;
        let read = |m: &mut ParachuteModel| OUTPUTS.map(|r| m.get_real(r).unwrap());
        // while filling, F_D rising through new maxima and falling after its peak, and after
        for t in [0.05 * t_f, 0.5 * t_f, 2.0 * t_f] {
            m.do_step(t - h, &mut |_| {}).unwrap();
            let before = read(&mut m);
            m.do_step(t, &mut |_| {}).unwrap();
            let now = read(&mut m);
            let d = [1, 2].map(|k| OUTPUTS.map(|r| m.output_derivative(r, k).unwrap()));
            m.do_step(t + h, &mut |_| {}).unwrap();
            let after = read(&mut m);
            for i in 0..OUTPUTS.len() {
                let fd = [
                    (after[i] - before[i]) / (2.0 * h),
                    (after[i] - 2.0 * now[i] + before[i]) / (h * h),
                ];
                for k in 0..2 {
                    let scale = d[k][i].abs().max(now[i].abs() / t_f.powi(k as i32 + 1));
                    let what = format!("d^{}/dt^{} of {} at t = {t}", k + 1, k + 1, OUTPUTS[i]);
                    assert!(
                        (d[k][i] - fd[k]).abs() <= 1e-4 * scale,
                        "{what}: {} vs {}",
                        d[k][i],
                        fd[k]
                    );
                }
            }
        }
    }

    #[test]
    fn the_nominals_are_the_descents_velocity_and_distance_scales() {
        let mut m = me_from(0.0);
        let p = m.parachute().unwrap();
        let mut x = [0.0; 2];
        m.nominals(&mut x).unwrap();
        // V_t < V0 in the paper's drop, and V_t t_f (about 8 m) is above the 1 m floor
        assert_eq!(x, [p.V_t, p.V_t * p.t_f]);
        assert!(p.V_t < p.V0 && p.V_t * p.t_f > 1.0);
    }

    #[test]
    fn a_completed_integrator_step_takes_its_point_into_the_opening_shock() {
        let mut m = me_from(0.0);
        let t_f = m.parachute().unwrap().t_f;
        let at = |m: &mut ParachuteModel, tau: f64, V: f64| {
            m.set_time(tau).unwrap();
            m.set_continuous_states(&[V, 10.0]).unwrap();
            m.get_real(vr::F_D).unwrap()
        };
        let F_A = at(&mut m, 0.5 * t_f, 100.0);
        assert_eq!(m.completed_integrator_step(&mut |_| {}), Ok(false));
        // a later point with less drag (1.2 times the drag area, a quarter of V^2)
        let F_B = at(&mut m, 0.6 * t_f, 50.0);
        assert!(F_B < F_A);
        assert_eq!(m.get_real(vr::F_max), Ok(F_A));
        assert_eq!(m.get_real(vr::t_O), Ok(0.5 * t_f));
    }

    #[test]
    fn inputs_cannot_be_interpolated() {
        // canInterpolateInputs="false": the layer's default answer
        let mut m = ParachuteModel::new();
        m.exit_initialization_mode(Interface::CoSimulation).unwrap();
        assert!(m.set_input_derivative(vr::m, 1, 1.0).is_err());
    }

    /// The model itself refuses a Boolean value reference it does not have (the layer
    /// checks first, but the model's answer does not lean on that).
    #[test]
    fn a_boolean_it_does_not_have_is_refused() {
        let mut m = ParachuteModel::new();
        assert!(m.get_boolean(9999).is_err());
        assert!(m.set_boolean(9999, true).is_err());
    }
}
