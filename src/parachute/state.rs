//! The Model Exchange block of ParachuteModel's serialized state: what [`Me`] writes, and
//! the checks that a block read back is one a run of this design could have reached.

use super::me::Me;
use super::outputs::{finite, velocity_in_range};
use crate::fmi::bytes::{ReadError, Reader, Writer};
use crate::physics::record::StageRecord;
use crate::physics::reefing::StageLaw;
use crate::physics::Parachute;

/// Writes `me`: the time and states, the running maxima, the events found, the stages.
pub(super) fn save_me(me: &Me, w: &mut Writer) {
    for v in [me.t, me.y[0], me.y[1], me.F_max, me.t_O, me.z_shock_after] {
        w.f64(v);
    }
    for v in [me.t_steady, me.x_steady, me.z_steady_after] {
        w.f64(v);
    }
    for b in [me.rising, me.t_f_done, me.steady] {
        w.bool(b);
    }
    // at most 3
    w.u32(me.stage as u32);
    for (a, b) in me.starts.into_iter().chain(me.stage_peaks) {
        w.f64(a);
        w.f64(b);
    }
    w.f64(me.z_sign);
}

/// Reads the Model Exchange block of a serialized state of design `p` started at
/// `start_time` \[s\] and checks it against the run that could have written it.
pub(super) fn load_me(r: &mut Reader<'_>, p: Parachute, start_time: f64) -> Result<Me, ReadError> {
    let mut me = read_me(r, p, start_time)?;
    let tau = me.t - start_time;
    let Some(law) = check_stage(&me, tau)? else {
        return Err(inconsistent("a stage the design does not have"));
    };
    me.law = law;
    check_me(&me, start_time)?;
    Ok(me)
}

/// The values of a serialized Model Exchange block, each finite (the stage's law is the
/// first stage's until [`check_stage`] has found it).
fn read_me(r: &mut Reader<'_>, p: Parachute, start_time: f64) -> Result<Me, ReadError> {
    let mut me = Me::new(p, start_time);
    let mut f = |name: &'static str| -> Result<f64, ReadError> { Ok(finite(name, r.f64()?)?) };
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
    me.stage = r.u32()? as usize;
    for start in &mut me.starts {
        *start = (
            finite("stage start", r.f64()?)?,
            finite("stage start", r.f64()?)?,
        );
    }
    for peak in &mut me.stage_peaks {
        *peak = (
            finite("stage peak", r.f64()?)?,
            finite("stage peak", r.f64()?)?,
        );
    }
    me.z_sign = r.f64()?;
    Ok(me)
}
/// The law of the stage a serialized Model Exchange state is in, checked against the
/// design: the first stage started at line stretch with (CDA)_i and V0, every later start
/// within the model's velocity range, and the record of the stages one a run reaches
/// ([`StageRecord`]). `None` for a stage beyond the last.
fn check_stage(me: &Me, tau: f64) -> Result<Option<StageLaw>, ReadError> {
    let p = &me.p;
    let (A, V) = me.starts.get(me.stage).copied().unwrap_or_default();
    let Some(law) = p.stage_law(me.stage, A, V) else {
        return Ok(None);
    };
    if me.starts[0] != (p.CDA_i, p.V0) {
        return Err(inconsistent(
            "a first stage that did not start at line stretch",
        ));
    }
    if !me.starts[1..=me.stage]
        .iter()
        .all(|s| velocity_in_range(p, s.1))
    {
        return Err(inconsistent(
            "a stage starting at a velocity beyond the model's range",
        ));
    }
    let record = StageRecord {
        stages: p.stages.as_slice(),
        D0: p.D0,
        CDA0: p.CDA0,
        stage: me.stage,
        starts: me.starts,
        peaks: me.stage_peaks,
        F_max: me.F_max,
        tau,
        released: None,
        rho: Some(p.rho),
    };
    record.check().map_err(inconsistent)?;
    Ok(Some(law))
}

/// The rules a Model Exchange state read back must meet, once its stage's law is known:
/// what a run from `start` \[s\] can reach.
fn check_me(me: &Me, start: f64) -> Result<(), ReadError> {
    let (p, law, tau) = (&me.p, &me.law, me.t - start);
    let t_full = if me.full() {
        law.fill_end()
    } else {
        f64::INFINITY
    };
    let checks = [
        (tau >= 0.0, "time before the start time"),
        (
            velocity_in_range(p, me.y[0]),
            "a velocity V beyond the model's range",
        ),
        (me.F_max >= 0.0, "negative F_max"),
        ((0.0..=tau).contains(&me.t_O), "t_O outside [0, t]"),
        (
            !me.t_f_done || (law.fills() && me.t >= start + law.fill_end()),
            "t_f passed before t_f",
        ),
        (
            me.z_sign.abs() == 1.0 && (me.stage > 0 || me.z_sign == 1.0),
            "a shock indicator's sign other than 1 (or -1 after a cut)",
        ),
        (
            !me.t_f_done || me.z_shock_after.abs() == 1.0,
            "a shock indicator other than -1 or 1 after t_f",
        ),
        (!me.steady || me.full(), "steady before t_f"),
        (
            me.steady || (me.t_steady == 0.0 && me.x_steady == 0.0),
            "a steady instant without steady descent",
        ),
        (
            !me.steady || (t_full <= me.t_steady && me.t_steady <= tau),
            "t_steady outside [t_f, t]",
        ),
        (
            !me.steady || me.z_steady_after.abs() == 1.0,
            "a steady indicator other than -1 or 1",
        ),
    ];
    match checks.iter().find(|(ok, _)| !ok) {
        None => Ok(()),
        Some((_, what)) => Err(inconsistent(what)),
    }
}

/// A state whose values no run of the design reaches together (`what`: the rule broken).
fn inconsistent(what: &str) -> ReadError {
    ReadError::Inconsistent(what.into())
}
