//! The parachute model behind the FMI layer: maps value references (generated from
//! modelDescription.xml) to the physics core. Like a Reference-FMU's `model.c`, it knows the
//! variables but not the C ABI.

use crate::fmi2::bytes::{ReadError, Reader, Writer};
use crate::fmi2::model::{EventInfo, EventSink, Model};
use crate::fmi2::vars::{VarInfo, VarType};
use crate::model_description::{start, vr, GUID, LOG_CATEGORIES, VARIABLES};
use crate::physics::derivatives::{dCDA_dparams, time_derivs, TimeDerivs};
use crate::physics::params::{non_negative, positive, steady_factor};
use crate::physics::trajectory::DEFAULT_RTOL;
use crate::physics::{Canopy, Inputs, Parachute, Sample, Trajectory};

/// The parameter values as the user set them (before overrides are resolved).
#[derive(Clone, Copy, Debug, PartialEq)]
struct Params {
    canopy: i32,
    /// The Integer view of the canopy (0: use `canopy`), for importers without Enumerations.
    canopy_no: i32,
    m: f64,
    V0: f64,
    V_s: f64,
    rho: f64,
    g: f64,
    SF: f64,
    use_D0: bool,
    D0_user: f64,
    use_CD0: bool,
    CD0_user: f64,
    use_n: bool,
    n_user: f64,
    use_beta: bool,
    beta_user: f64,
    CDA_i: f64,
}

impl Params {
    /// The start values of modelDescription.xml.
    fn start() -> Self {
        Params {
            canopy: start::canopy,
            canopy_no: start::canopy_no,
            m: start::m,
            V0: start::V0,
            V_s: start::V_s,
            rho: start::rho,
            g: start::g,
            SF: start::SF,
            use_D0: start::use_D0,
            D0_user: start::D0_user,
            use_CD0: start::use_CD0,
            CD0_user: start::CD0_user,
            use_n: start::use_n,
            n_user: start::n_user,
            use_beta: start::use_beta,
            beta_user: start::beta_user,
            CDA_i: start::CDA_i,
        }
    }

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
}

/// The outputs at the current time (the shock, a running maximum, is derived on request).
#[derive(Clone, Copy, Debug, PartialEq)]
struct Outputs {
    s: Sample,
    steady: bool,
}

/// Model Exchange: the importer integrates the states; the model keeps the events.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Me {
    p: Parachute,
    /// Absolute time [s] (fmi2SetTime).
    t: f64,
    /// States [V, x] (fmi2SetContinuousStates).
    y: [f64; 2],
    /// Running maximum of F_D over the event and accepted points so far [N], and its instant
    /// since line stretch [s].
    F_max: f64,
    t_O: f64,
    /// The time event t = t_f has been handled.
    t_f_done: bool,
    steady: bool,
    t_steady: f64,
    x_steady: f64,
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
    steady: bool,
    t_steady: f64,
    x_steady: f64,
}

impl Me {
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
            a: p.g - F_D / p.m,
            F_max,
            t_O,
            steady: self.steady,
            t_steady: self.t_steady,
            x_steady: self.x_steady,
        }
    }

    /// Takes the current point into the running maximum of F_D.
    fn record_max(&mut self, start_time: f64) -> bool {
        let pt = self.point(start_time);
        let new = pt.F_max > self.F_max;
        self.F_max = pt.F_max;
        self.t_O = pt.t_O;
        new
    }
}

/// The FMU's model: parameters, experiment, time and the precomputed descent.
#[derive(Clone, Debug)]
pub struct ParachuteModel {
    params: Params,
    start_time: f64,
    rtol: f64,
    /// Current (absolute) time [s]; line stretch is at `start_time`.
    t: f64,
    /// The descent for the current parameters; `None` after a parameter changed.
    traj: Option<Trajectory>,
    out: Option<Outputs>,
    cursor: usize,
    /// Set when the instance runs as Model Exchange (after initialization).
    me: Option<Me>,
}

fn finite(name: &str, v: f64) -> Result<f64, String> {
    if v.is_finite() {
        Ok(v)
    } else {
        Err(format!("{name} = {v} must be finite"))
    }
}

impl ParachuteModel {
    fn trajectory(&mut self) -> Result<&Trajectory, String> {
        if self.traj.is_none() {
            let p = Parachute::new(&self.params.inputs()).map_err(|e| e.to_string())?;
            let tr = Trajectory::new(p, self.rtol).map_err(|e| e.to_string())?;
            self.traj = Some(tr);
            self.cursor = 0;
        }
        Ok(self.traj.as_ref().expect("just built"))
    }

    /// The outputs at the current time, and their trajectory.
    #[inline]
    fn outputs(&mut self) -> Result<(&Outputs, &Trajectory), String> {
        if self.out.is_none() {
            self.trajectory()?;
            self.out = Some(self.compute_outputs());
        }
        match (&self.out, &self.traj) {
            (Some(o), Some(tr)) => Ok((o, tr)),
            _ => unreachable!("outputs are computed from an existing trajectory"),
        }
    }

    /// The outputs at the current time; the trajectory must exist.
    #[inline]
    fn compute_outputs(&mut self) -> Outputs {
        let tr = self.traj.as_ref().expect("trajectory exists");
        let tau = self.t - self.start_time;
        let s = tr.sample(tau, &mut self.cursor);
        Outputs {
            s,
            steady: tau >= tr.t_steady,
        }
    }

    fn invalidate(&mut self) {
        self.traj = None;
        self.out = None;
    }

    /// The values at the current instant, from the importer's states (Model Exchange) or
    /// from the precomputed descent (Co-Simulation).
    #[inline]
    fn point(&mut self) -> Result<Point, String> {
        if let Some(me) = &self.me {
            return Ok(me.point(self.start_time));
        }
        let (o, tr) = self.outputs()?;
        let shock = tr.shock(&o.s);
        Ok(Point {
            p: tr.p,
            tau: o.s.t,
            V: o.s.V,
            x: o.s.x,
            CDA: o.s.CDA,
            F_D: o.s.F_D,
            a: o.s.a,
            F_max: shock.F_max,
            t_O: shock.t_O,
            steady: o.steady,
            t_steady: tr.t_steady,
            x_steady: tr.x_steady,
        })
    }

    fn me(&mut self) -> Result<&mut Me, String> {
        self.me.as_mut().ok_or_else(not_me)
    }

    fn parachute(&mut self) -> Result<Parachute, String> {
        Ok(self.trajectory()?.p)
    }
}

/// A calculated parameter.
fn calculated(p: &Parachute, r: u32) -> f64 {
    match r {
        vr::D0 => p.D0,
        vr::CD0 => p.CD0,
        vr::n => p.n,
        vr::beta => p.beta,
        vr::CDA0 => p.CDA0,
        vr::t_f => p.t_f,
        vr::V_t => p.V_t,
        _ => p.R_m,
    }
}

/// An output (or a state derivative) at a point.
fn output(pt: &Point, r: u32) -> Result<f64, String> {
    Ok(match r {
        vr::V | vr::der_x => pt.V,
        vr::x => pt.x,
        vr::F_D => pt.F_D,
        vr::a | vr::der_V => pt.a,
        vr::CDA => pt.CDA,
        vr::F_max => pt.F_max,
        vr::t_O => pt.t_O,
        vr::a_max_g => pt.F_max / (pt.p.m * pt.p.g) - 1.0,
        vr::t_steady | vr::x_steady if !pt.steady => 0.0,
        vr::t_steady => pt.t_steady,
        vr::x_steady => pt.x_steady,
        _ => return Err(format!("Real value reference {r} has no value")),
    })
}

fn not_me() -> String {
    "not in Model Exchange".into()
}

impl Model for ParachuteModel {
    const VARIABLES: &'static [VarInfo] = &VARIABLES;
    const GUID: &'static str = GUID;
    const LOG_CATEGORIES: &'static [&'static str] = &LOG_CATEGORIES;

    fn lookup(ty: VarType, vr: u32) -> Option<&'static VarInfo> {
        crate::model_description::lookup(ty, vr)
    }

    fn new() -> Self {
        ParachuteModel {
            params: Params::start(),
            start_time: 0.0,
            rtol: DEFAULT_RTOL,
            t: 0.0,
            traj: None,
            out: None,
            cursor: 0,
            me: None,
        }
    }

    #[inline]
    fn get_real(&mut self, r: u32) -> Result<f64, String> {
        let p = &self.params;
        Ok(match r {
            vr::m => p.m,
            vr::V0 => p.V0,
            vr::V_s => p.V_s,
            vr::rho => p.rho,
            vr::g => p.g,
            vr::SF => p.SF,
            vr::D0_user => p.D0_user,
            vr::CD0_user => p.CD0_user,
            vr::n_user => p.n_user,
            vr::beta_user => p.beta_user,
            vr::CDA_i => p.CDA_i,
            vr::D0 | vr::CD0 | vr::n | vr::beta | vr::CDA0 | vr::t_f | vr::V_t | vr::R_m
                if self.me.is_some() =>
            {
                let p = self.me.as_ref().map(|me| me.p).expect("checked");
                calculated(&p, r)
            }
            vr::D0 => self.parachute()?.D0,
            vr::CD0 => self.parachute()?.CD0,
            vr::n => self.parachute()?.n,
            vr::beta => self.parachute()?.beta,
            vr::CDA0 => self.parachute()?.CDA0,
            vr::t_f => self.parachute()?.t_f,
            vr::V_t => self.parachute()?.V_t,
            vr::R_m => self.parachute()?.R_m,
            _ => output(&self.point()?, r)?,
        })
    }

    #[inline]
    fn get_reals(&mut self, vrs: &[u32], values: &mut [f64]) -> Result<(), String> {
        // a co-simulation master's hot path: outputs of the cached sample, read in place
        let hot = |r: &u32| matches!(*r, vr::V | vr::x | vr::F_D | vr::a | vr::CDA);
        if self.me.is_none() && vrs.iter().all(hot) {
            let s = &self.outputs()?.0.s;
            for (r, out) in vrs.iter().zip(values.iter_mut()) {
                *out = match *r {
                    vr::V => s.V,
                    vr::x => s.x,
                    vr::F_D => s.F_D,
                    vr::CDA => s.CDA,
                    _ => s.a,
                };
            }
            return Ok(());
        }
        for (r, out) in vrs.iter().zip(values.iter_mut()) {
            *out = self.get_real(*r)?;
        }
        Ok(())
    }

    fn get_integer(&mut self, r: u32) -> Result<i32, String> {
        match r {
            vr::canopy => Ok(self.params.canopy),
            vr::canopy_no => Ok(self.params.canopy_no),
            _ => Err(format!("Integer value reference {r} has no value")),
        }
    }

    fn get_boolean(&mut self, r: u32) -> Result<bool, String> {
        let p = &self.params;
        match r {
            vr::use_D0 => Ok(p.use_D0),
            vr::use_CD0 => Ok(p.use_CD0),
            vr::use_n => Ok(p.use_n),
            vr::use_beta => Ok(p.use_beta),
            vr::steady => Ok(self.point()?.steady),
            _ => Err(format!("Boolean value reference {r} has no value")),
        }
    }

    fn set_real(&mut self, r: u32, v: f64) -> Result<(), String> {
        let e = |e: crate::physics::ParamError| e.to_string();
        let p = &mut self.params;
        match r {
            vr::m => p.m = positive("m", v).map_err(e)?,
            vr::V0 => p.V0 = positive("V0", v).map_err(e)?,
            vr::V_s => p.V_s = positive("V_s", v).map_err(e)?,
            vr::rho => p.rho = positive("rho", v).map_err(e)?,
            vr::g => p.g = positive("g", v).map_err(e)?,
            vr::SF => p.SF = steady_factor(v).map_err(e)?,
            vr::D0_user => p.D0_user = positive("D0_user", v).map_err(e)?,
            vr::CD0_user => p.CD0_user = positive("CD0_user", v).map_err(e)?,
            vr::n_user => p.n_user = positive("n_user", v).map_err(e)?,
            vr::beta_user => p.beta_user = positive("beta_user", v).map_err(e)?,
            vr::CDA_i => p.CDA_i = non_negative("CDA_i", v).map_err(e)?,
            _ => return Err(format!("Real value reference {r} is not settable")),
        }
        self.invalidate();
        Ok(())
    }

    fn set_integer(&mut self, r: u32, v: i32) -> Result<(), String> {
        match r {
            vr::canopy => {
                let c = Canopy::by_no(v)
                    .ok_or_else(|| format!("canopy = {v} is not a Table 1 canopy (1..16)"))?;
                self.params.canopy = c.no;
            }
            vr::canopy_no => {
                if v != 0 && Canopy::by_no(v).is_none() {
                    return Err(format!(
                        "canopy_no = {v} is neither 0 (use canopy) nor a Table 1 canopy (1..16)"
                    ));
                }
                self.params.canopy_no = v;
            }
            _ => return Err(format!("Integer value reference {r} is not settable")),
        }
        self.invalidate();
        Ok(())
    }

    fn set_boolean(&mut self, r: u32, v: bool) -> Result<(), String> {
        let p = &mut self.params;
        match r {
            vr::use_D0 => p.use_D0 = v,
            vr::use_CD0 => p.use_CD0 = v,
            vr::use_n => p.use_n = v,
            vr::use_beta => p.use_beta = v,
            _ => return Err(format!("Boolean value reference {r} is not settable")),
        }
        self.invalidate();
        Ok(())
    }

    fn setup_experiment(&mut self, start_time: f64, tolerance: Option<f64>) -> Result<(), String> {
        self.start_time = finite("startTime", start_time)?;
        self.t = start_time;
        // The tolerance drives the filling-phase integrator; below 1e-14 a double cannot
        // follow it, above 1e-2 the events would be meaningless.
        self.rtol = tolerance.map_or(DEFAULT_RTOL, |t| t.clamp(1e-14, 1e-2));
        self.invalidate();
        Ok(())
    }

    fn exit_initialization_mode(&mut self, model_exchange: bool) -> Result<(), String> {
        if !model_exchange {
            return self.outputs().map(|_| ());
        }
        let p = Parachute::new(&self.params.inputs()).map_err(|e| e.to_string())?;
        self.me = Some(Me {
            p,
            t: self.start_time,
            y: [p.V0, 0.0],
            F_max: p.F_D(p.CDA_i, p.V0),
            t_O: 0.0,
            t_f_done: false,
            steady: false,
            t_steady: 0.0,
            x_steady: 0.0,
        });
        Ok(())
    }

    fn time(&self) -> f64 {
        self.me.as_ref().map_or(self.t, |me| me.t)
    }

    fn partial_derivative(&mut self, unknown: u32, known: u32) -> Result<f64, String> {
        let pt = self.point()?;
        let p = &pt.p;
        let sized = !self.params.use_D0;
        let (dCDA_dm, dCDA_dV0) = dCDA_dparams(p, pt.tau, sized);
        let half_rho_V2 = 0.5 * p.rho * pt.V * pt.V;
        // ∂(CDA)/∂known and ∂F_D/∂known at fixed states
        let (dCDA, dF) = match known {
            vr::V => (0.0, p.rho * pt.CDA * pt.V),
            vr::x => (0.0, 0.0),
            vr::m => (dCDA_dm, half_rho_V2 * dCDA_dm),
            vr::V0 => (dCDA_dV0, half_rho_V2 * dCDA_dV0),
            _ => {
                return Err(format!(
                "value reference {known} is not a known of the partial derivatives (V, x, m, V0)"
            ))
            }
        };
        let d_explicit_m = |f: f64| if known == vr::m { f } else { 0.0 };
        let at_max = pt.F_D >= pt.F_max;
        Ok(match unknown {
            vr::V => (known == vr::V) as i32 as f64,
            vr::x => (known == vr::x) as i32 as f64,
            vr::der_x => (known == vr::V) as i32 as f64,
            vr::F_D => dF,
            vr::a | vr::der_V => -dF / p.m + d_explicit_m(pt.F_D / (p.m * p.m)),
            vr::CDA => dCDA,
            vr::F_max => at_max as i32 as f64 * dF,
            vr::a_max_g => {
                at_max as i32 as f64 * dF / (p.m * p.g) - d_explicit_m(pt.F_max / (p.m * p.m * p.g))
            }
            vr::t_O | vr::t_steady | vr::x_steady => 0.0,
            _ => {
                return Err(format!(
                    "value reference {unknown} is not an output or a state derivative"
                ))
            }
        })
    }

    fn output_derivative(&mut self, r: u32, order: i32) -> Result<f64, String> {
        let pt = self.point()?;
        if order == 0 {
            return output(&pt, r);
        }
        if !(1..=2).contains(&order) {
            return Err(format!(
                "order {order} is not 1 or 2 (maxOutputDerivativeOrder = 2)"
            ));
        }
        let k = order as usize;
        let TimeDerivs { V, x, F_D, CDA } = time_derivs(&pt.p, pt.tau, pt.V, pt.x)
            .ok_or_else(|| format!("d^{k}/dt^{k} is infinite at t = {} (beta < 2)", pt.tau))?;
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

    const N_STATES: usize = 2;
    const N_EVENT_INDICATORS: usize = crate::model_description::NUMBER_OF_EVENT_INDICATORS;

    fn set_time(&mut self, t: f64) -> Result<(), String> {
        self.me()?.t = t;
        Ok(())
    }

    fn set_continuous_states(&mut self, x: &[f64]) -> Result<(), String> {
        self.me()?.y = [x[0], x[1]];
        Ok(())
    }

    fn continuous_states(&mut self, x: &mut [f64]) -> Result<(), String> {
        x.copy_from_slice(&self.me()?.y);
        Ok(())
    }

    fn nominals(&mut self, x: &mut [f64]) -> Result<(), String> {
        // before initialization: from the start values
        let p = match &self.me {
            Some(me) => me.p,
            None => Parachute::new(&self.params.inputs()).map_err(|e| e.to_string())?,
        };
        // The smaller velocity scale: importers take the absolute tolerance as rtol·nominal,
        // and near the steady descent V is V_t.
        x.copy_from_slice(&[p.V0.min(p.V_t), (p.V_t * p.t_f).max(1.0)]);
        Ok(())
    }

    fn derivatives(&mut self, dx: &mut [f64]) -> Result<(), String> {
        let start = self.start_time;
        let pt = self.me()?.point(start);
        dx.copy_from_slice(&[pt.a, pt.V]);
        Ok(())
    }

    fn event_indicators(&mut self, z: &mut [f64]) -> Result<(), String> {
        let start = self.start_time;
        let me = self.me()?;
        let pt = me.point(start);
        let p = &pt.p;
        // z0: dF_D/dt, scaled to O(1); its + to - crossings are the opening-shock peaks
        let scale = 0.5 * p.rho * p.CDA0 * p.V0 * p.V0 / p.t_f;
        let z0 = time_derivs(p, pt.tau, pt.V, pt.x).map_or(1.0, |d| d.F_D[1] / scale);
        // z1: >= 0 once steady (eligible from t_f on, which is a time event)
        let z1 = if me.t < start + p.t_f {
            -1.0
        } else {
            (p.SF - 1.0) - (pt.V / p.V_t - 1.0).abs()
        };
        z[0] = if z0.is_finite() { z0 } else { 1.0 };
        z[1] = z1;
        Ok(())
    }

    fn event_update(&mut self, events: EventSink<'_>) -> Result<EventInfo, String> {
        let start = self.start_time;
        let me = self.me()?;
        let p = me.p;
        if me.record_max(start) {
            events(format_args!(
                "running maximum of F_D = {} N at t = {} s after line stretch",
                me.F_max, me.t_O
            ));
        }
        if !me.t_f_done && me.t >= start + p.t_f {
            me.t_f_done = true;
            events(format_args!(
                "canopy filled at t_f = {} s after line stretch",
                p.t_f
            ));
        }
        if me.t_f_done && !me.steady && (me.y[0] / p.V_t - 1.0).abs() <= p.SF - 1.0 {
            me.steady = true;
            me.t_steady = me.t - start;
            me.x_steady = me.y[1];
            events(format_args!(
                "steady descent at t = {} s after line stretch, steady distance x = {} m",
                me.t_steady, me.x_steady
            ));
        }
        Ok(EventInfo {
            next_event_time: (!me.t_f_done).then_some(start + p.t_f),
            ..EventInfo::default()
        })
    }

    fn completed_integrator_step(&mut self) -> Result<bool, String> {
        let start = self.start_time;
        self.me()?.record_max(start);
        Ok(false)
    }

    #[inline]
    fn do_step(&mut self, t_end: f64, events: EventSink<'_>) -> Result<(), String> {
        let tau0 = self.t - self.start_time;
        self.t = t_end;
        let o = self.compute_outputs();
        self.out = Some(o);
        let tr = self
            .traj
            .as_ref()
            .expect("trajectory exists after initialization");
        let tau1 = o.s.t;
        let passed = |te: f64| tau0 < te && te <= tau1;
        for pk in tr.peaks().iter().filter(|pk| passed(pk.t)) {
            events(format_args!(
                "drag force peak F_D = {} N at t = {} s after line stretch",
                pk.F_D, pk.t
            ));
        }
        if passed(tr.p.t_f) {
            events(format_args!(
                "canopy filled at t_f = {} s after line stretch",
                tr.p.t_f
            ));
        }
        if passed(tr.t_steady) {
            events(format_args!(
                "steady descent at t = {} s after line stretch, steady distance x = {} m",
                tr.t_steady, tr.x_steady
            ));
        }
        Ok(())
    }

    fn save(&self, w: &mut Writer) {
        let p = &self.params;
        w.i32(p.canopy);
        w.i32(p.canopy_no);
        for v in [p.m, p.V0, p.V_s, p.rho, p.g, p.SF] {
            w.f64(v);
        }
        w.bool(p.use_D0);
        w.f64(p.D0_user);
        w.bool(p.use_CD0);
        w.f64(p.CD0_user);
        w.bool(p.use_n);
        w.f64(p.n_user);
        w.bool(p.use_beta);
        w.f64(p.beta_user);
        w.f64(p.CDA_i);
        w.f64(self.start_time);
        w.f64(self.rtol);
        w.f64(self.t);
        w.bool(self.out.is_some());
        w.bool(self.me.is_some());
        if let Some(me) = &self.me {
            for v in [me.t, me.y[0], me.y[1], me.F_max, me.t_O] {
                w.f64(v);
            }
            w.bool(me.t_f_done);
            w.bool(me.steady);
            w.f64(me.t_steady);
            w.f64(me.x_steady);
        }
    }

    fn load(r: &mut Reader<'_>) -> Result<Self, ReadError> {
        let mut m = ParachuteModel::new();
        m.set_integer(vr::canopy, r.i32()?)?;
        m.set_integer(vr::canopy_no, r.i32()?)?;
        for v in [vr::m, vr::V0, vr::V_s, vr::rho, vr::g, vr::SF] {
            m.set_real(v, r.f64()?)?;
        }
        for (b, v) in [
            (vr::use_D0, vr::D0_user),
            (vr::use_CD0, vr::CD0_user),
            (vr::use_n, vr::n_user),
            (vr::use_beta, vr::beta_user),
        ] {
            m.set_boolean(b, r.bool()?)?;
            m.set_real(v, r.f64()?)?;
        }
        m.set_real(vr::CDA_i, r.f64()?)?;
        let start_time = finite("startTime", r.f64()?)?;
        let rtol = r.f64()?;
        if !(1e-14..=1e-2).contains(&rtol) {
            return Err(format!(
                "serialized FMU state has an invalid tolerance {rtol}"
            ));
        }
        let t = finite("time", r.f64()?)?;
        if t < start_time {
            return Err(format!(
                "serialized FMU state has time {t} before its start time {start_time}"
            ));
        }
        m.start_time = start_time;
        m.rtol = rtol;
        m.t = t;
        if r.bool()? {
            m.outputs()?;
        }
        if r.bool()? {
            m.exit_initialization_mode(true)?;
            let me = m.me.as_mut().expect("just set");
            let mut f = || -> Result<f64, ReadError> {
                let v = r.f64()?;
                finite("Model Exchange state", v)
            };
            me.t = f()?;
            me.y = [f()?, f()?];
            me.F_max = f()?;
            me.t_O = f()?;
            me.t_f_done = r.bool()?;
            me.steady = r.bool()?;
            me.t_steady = r.f64()?;
            me.x_steady = r.f64()?;
        }
        Ok(m)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fmi2::vars::lookup;

    #[test]
    fn the_generated_lookup_agrees_with_the_table() {
        for ty in [
            VarType::Real,
            VarType::Integer,
            VarType::Boolean,
            VarType::String,
        ] {
            for r in 0..1000 {
                assert_eq!(
                    <ParachuteModel as Model>::lookup(ty, r),
                    lookup(&VARIABLES, ty, r),
                    "{ty:?} {r}"
                );
            }
        }
    }
}
