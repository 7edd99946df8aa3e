//! The serialized state of ParachuteForceModel: what it writes, and the checks that a state
//! read back is one a run of this design could have reached.

use super::*;

/// Interface codes of the serialized state (0: not initialized).
fn interface_code(i: Option<Interface>) -> u32 {
    match i {
        None => 0,
        Some(Interface::ModelExchange) => 1,
        Some(Interface::CoSimulation) => 2,
    }
}

impl ParachuteForceModel {
    /// Writes the serialized state: the parameters, the drive, the time and the element.
    pub(super) fn save_state(&self, w: &mut Writer) {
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
            let ls = el.deployed;
            w.bool(ls.is_some());
            let ls = ls.unwrap_or(LineStretch {
                t_ls: 0.0,
                t_f: 0.0,
                V: 0.0,
            });
            for v in [ls.t_ls, ls.V, el.F_max, el.t_O] {
                w.f64(v);
            }
            // at most 3
            w.u32(el.stage as u32);
            for (a, b) in el.starts.into_iter().chain(el.stage_peaks) {
                w.f64(a);
                w.f64(b);
            }
            w.bool(el.released.is_some());
            w.f64(el.released.unwrap_or(0.0));
        }
    }

    /// Reads a serialized state that [`ParachuteForceModel::save_state`] wrote for
    /// `interface`, checking each value against what a run could have reached.
    pub(super) fn load_state(r: &mut Reader<'_>, interface: Interface) -> Result<Self, ReadError> {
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
                let el = m.load_element(r)?;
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

    /// Reads the element of a serialized state and checks it against the run that could
    /// have written it.
    fn load_element(&self, r: &mut Reader<'_>) -> Result<ForceElement, ReadError> {
        let mut el = ForceElement::new(self.params.sizing()?);
        let finite = |name: &str, v: f64| -> Result<f64, ReadError> {
            if v.is_finite() {
                Ok(v)
            } else {
                Err(ReadError::Value(format!("a non-finite {name}")))
            }
        };
        let deployed = r.bool()?;
        let t_ls = finite("t_ls", r.f64()?)?;
        let V = finite("airspeed at line stretch", r.f64()?)?;
        el.F_max = finite("F_max", r.f64()?)?;
        el.t_O = finite("t_O", r.f64()?)?;
        if deployed {
            let mut fresh = ForceElement::new(el.sizing);
            // the same airspeed along any axis gives the same t_f
            fresh
                .line_stretch(t_ls, [V, 0.0, 0.0], 0.0)
                .map_err(Error::physics)?;
            (el.deployed, el.starts, el.law) = (fresh.deployed, fresh.starts, fresh.law);
        }
        let stage = r.u32()? as usize;
        let mut pairs = [(0.0, 0.0); 2 * STAGES];
        for pair in &mut pairs {
            *pair = (
                finite("stage value", r.f64()?)?,
                finite("stage value", r.f64()?)?,
            );
        }
        let (starts, peaks) = pairs.split_at(STAGES);
        let as_array = |p: &[(f64, f64)]| std::array::from_fn(|k| p[k]);
        let released = r.bool()?;
        let t_rel = finite("release time", r.f64()?)?;
        el.released = released.then_some(t_rel);
        let checks = [
            (
                !deployed || (self.start_time <= t_ls && t_ls <= self.t),
                "line stretch outside [start time, t]",
            ),
            (
                !deployed || V > 0.0,
                "a non-positive airspeed at line stretch",
            ),
            (
                !deployed || el.deployed.is_some(),
                "line stretch at an airspeed whose square underflows to 0, which deploys nothing",
            ),
            (el.F_max >= 0.0, "a negative F_max"),
            (
                (0.0..=(self.t - t_ls).max(0.0)).contains(&el.t_O),
                "t_O outside [0, t - t_ls]",
            ),
            (
                deployed || (el.F_max == 0.0 && el.t_O == 0.0),
                "an opening shock before line stretch",
            ),
            (released || t_rel == 0.0, "a release time without release"),
            (
                !released || (self.start_time <= t_rel && t_rel <= self.t),
                "a release outside [start time, t]",
            ),
            (
                !released || !deployed || t_ls <= t_rel,
                "a release before line stretch of a canopy that opened",
            ),
        ];
        if let Some((_, what)) = checks.iter().find(|(ok, _)| !ok) {
            return Err(ReadError::Inconsistent((*what).into()));
        }
        el.resume(stage, as_array(starts), as_array(peaks), self.t)
            .map_err(|what| ReadError::Inconsistent(what.into()))?;
        Ok(el)
    }
}
