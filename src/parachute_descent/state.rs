//! ParachuteDescentModel's serialized state: the parameters, the experiment and the phase
//! (Co-Simulation: its time, the descent computed again; Model Exchange: the course, which
//! physics::descent::Course::restore checks against what a run reaches, the touchdown and
//! the indicators' signs).

use super::{Cs, Me, ParachuteDescentModel, Phase};
use crate::fmi::bytes::{ReadError, Reader, Writer};
use crate::fmi::model::{Interface, Model};
use crate::parachute_descent_description::Params;
use crate::physics::descent::motion::Y6;
use crate::physics::descent::{CanopyRun, Course, Descent, Saved, DEFAULT_RTOL};
use crate::physics::reefing::STAGES;

use crate::experiment::{CS, ME, SETUP};

fn opt(w: &mut Writer, v: Option<f64>) {
    w.bool(v.is_some());
    w.f64(v.unwrap_or(0.0));
}

fn read_opt(r: &mut Reader<'_>) -> Result<Option<f64>, ReadError> {
    let some = r.bool()?;
    let v = finite(r.f64()?)?;
    Ok(some.then_some(v))
}

fn finite(v: f64) -> Result<f64, ReadError> {
    match v.is_finite() {
        true => Ok(v),
        false => Err(ReadError::Value(format!("{v}, which is not finite"))),
    }
}

fn states(w: &mut Writer, y: &Y6) {
    for v in y {
        w.f64(*v);
    }
}

fn read_states(r: &mut Reader<'_>) -> Result<Y6, ReadError> {
    let mut y = [0.0; 6];
    for v in &mut y {
        *v = finite(r.f64()?)?;
    }
    Ok(y)
}

pub(super) fn save(m: &ParachuteDescentModel, w: &mut Writer) {
    m.params.save(w);
    crate::experiment::save(w, m.start_time, m.tolerance);
    match &m.phase {
        Phase::Setup(_) => w.u32(SETUP),
        Phase::Cs(cs) => {
            w.u32(CS);
            w.f64(cs.t);
        }
        Phase::Me(me) => {
            w.u32(ME);
            save_me(me, w);
        }
    }
}

fn save_me(me: &Me, w: &mut Writer) {
    let s = me.course.saved();
    w.f64(s.t);
    states(w, &s.y);
    w.bool(s.rising);
    opt(w, s.t_trigger);
    for run in &s.canopy {
        opt(w, run.t_ls);
        w.f64(run.h_ls);
        w.f64(run.V_ls);
        // at most 3
        w.u32(run.stage as u32);
        for k in 0..STAGES {
            w.f64(run.V_start[k]);
            w.f64(run.peaks[k].0);
            w.f64(run.peaks[k].1);
        }
        opt(w, run.released);
    }
    opt(w, me.touchdown.map(|td| td.0));
    states(w, &me.touchdown.map_or([0.0; 6], |td| td.1));
    for s in me.sign {
        w.f64(s);
    }
    for b in me.rising {
        w.bool(b);
    }
}

/// Reads a state [`save`] wrote for `interface`, checking each value against what a run
/// could have reached.
pub(super) fn load(
    r: &mut Reader<'_>,
    interface: Interface,
) -> Result<ParachuteDescentModel, ReadError> {
    let mut m = ParachuteDescentModel::new();
    Params::load_into(r, &mut m)?;
    (m.start_time, m.tolerance) = crate::experiment::load(r)?;
    let invalid = |e: crate::physics::descent::DescentError| ReadError::Value(e.to_string());
    m.phase = match (r.u32()?, interface) {
        (SETUP, _) => Phase::Setup(None),
        (CS, Interface::CoSimulation) => {
            let t = finite(r.f64()?)?;
            let d = m.params.design().map_err(invalid)?;
            let descent = Descent::new(&d, DEFAULT_RTOL).map_err(invalid)?;
            if !(0.0..=descent.touchdown.t).contains(&t) {
                return Err(ReadError::Inconsistent(format!(
                    "time {t} s since release, outside the descent (0 to its touchdown at {} s)",
                    descent.touchdown.t
                )));
            }
            Phase::Cs(Box::new(Cs::new(descent, t)))
        }
        (ME, Interface::ModelExchange) => {
            let d = m.params.design().map_err(invalid)?;
            let course = Course::new(&d);
            Phase::Me(Box::new(load_me(r, course)?))
        }
        (code, _) => {
            return Err(ReadError::Value(format!(
                "phase {code}, which a {interface:?} instance cannot be in"
            )))
        }
    };
    Ok(m)
}

/// The Model Exchange block, on the course at release `fresh` of the design.
fn load_me(r: &mut Reader<'_>, fresh: Course) -> Result<Me, ReadError> {
    let t = finite(r.f64()?)?;
    let y = read_states(r)?;
    let rising = r.bool()?;
    let t_trigger = read_opt(r)?;
    let mut canopy = [fresh.canopy[0].clone(), fresh.canopy[1].clone()];
    for run in &mut canopy {
        *run = read_run(r, run.clone())?;
    }
    let saved = Saved {
        t,
        y,
        rising,
        t_trigger,
        canopy,
    };
    let course = Course::restore(&fresh.design, &saved)
        .map_err(|why| ReadError::Inconsistent(why.into()))?;
    let td_t = read_opt(r)?;
    let td_y = read_states(r)?;
    if td_t.is_some_and(|at| !(at >= 0.0 && at <= t)) {
        return Err(ReadError::Inconsistent(
            "a touchdown after the current time".into(),
        ));
    }
    let mut sign = [0.0; super::outputs::INDICATORS];
    for s in &mut sign {
        *s = r.f64()?;
        if !(*s == 1.0 || *s == -1.0) {
            return Err(ReadError::Value(format!("an indicator's sign {s}")));
        }
    }
    let rising_peaks = [r.bool()?, r.bool()?];
    Ok(Me {
        course,
        touchdown: td_t.map(|at| (at, td_y)),
        sign,
        rising: rising_peaks,
        logged_to: t,
    })
}

fn read_run(r: &mut Reader<'_>, mut run: CanopyRun) -> Result<CanopyRun, ReadError> {
    run.t_ls = read_opt(r)?;
    run.h_ls = finite(r.f64()?)?;
    run.V_ls = finite(r.f64()?)?;
    run.stage = r.u32()? as usize;
    if run.stage >= STAGES {
        return Err(ReadError::Value(format!("stage {}", run.stage + 1)));
    }
    for k in 0..STAGES {
        run.V_start[k] = finite(r.f64()?)?;
        run.peaks[k] = (finite(r.f64()?)?, finite(r.f64()?)?);
    }
    run.released = read_opt(r)?;
    Ok(run)
}
