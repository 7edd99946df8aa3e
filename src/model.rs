//! The parachute model behind the FMI layer: maps value references (generated from
//! modelDescription.xml) to the physics core. Like a Reference-FMU's `model.c`, it knows the
//! variables but not the C ABI.

use crate::fmi2::bytes::{ReadError, Reader, Writer};
use crate::fmi2::model::{EventSink, Model};
use crate::fmi2::vars::{VarInfo, VarType};
use crate::model_description::{start, vr, GUID, LOG_CATEGORIES, VARIABLES};
use crate::physics::params::{non_negative, positive, steady_factor};
use crate::physics::trajectory::DEFAULT_RTOL;
use crate::physics::{Canopy, Inputs, Parachute, Sample, Trajectory};

/// The parameter values as the user set them (before overrides are resolved).
#[derive(Clone, Copy, Debug, PartialEq)]
struct Params {
    canopy: i32,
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
            canopy: self.canopy,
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

    fn parachute(&mut self) -> Result<Parachute, String> {
        Ok(self.trajectory()?.p)
    }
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
            vr::D0 => self.parachute()?.D0,
            vr::CD0 => self.parachute()?.CD0,
            vr::n => self.parachute()?.n,
            vr::beta => self.parachute()?.beta,
            vr::CDA0 => self.parachute()?.CDA0,
            vr::t_f => self.parachute()?.t_f,
            vr::V_t => self.parachute()?.V_t,
            vr::R_m => self.parachute()?.R_m,
            _ => {
                let (o, tr) = self.outputs()?;
                let shock = || tr.shock(&o.s);
                match r {
                    vr::V => o.s.V,
                    vr::x => o.s.x,
                    vr::F_D => o.s.F_D,
                    vr::a => o.s.a,
                    vr::CDA => o.s.CDA,
                    vr::F_max => shock().F_max,
                    vr::t_O => shock().t_O,
                    vr::a_max_g => shock().a_max_g,
                    vr::t_steady | vr::x_steady if !o.steady => 0.0,
                    vr::t_steady => tr.t_steady,
                    vr::x_steady => tr.x_steady,
                    _ => return Err(format!("Real value reference {r} has no value")),
                }
            }
        })
    }

    fn get_integer(&mut self, r: u32) -> Result<i32, String> {
        match r {
            vr::canopy => Ok(self.params.canopy),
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
            vr::steady => Ok(self.outputs()?.0.steady),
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

    fn exit_initialization_mode(&mut self) -> Result<(), String> {
        self.outputs().map(|_| ())
    }

    fn time(&self) -> f64 {
        self.t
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
    }

    fn load(r: &mut Reader<'_>) -> Result<Self, ReadError> {
        let mut m = ParachuteModel::new();
        m.set_integer(vr::canopy, r.i32()?)?;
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
