//! Parachute's outputs at one instant, from either interface: the values of a [`Point`],
//! what is read off it by value reference, and the event indicators on the exact descent.

use crate::fmi::model::{Error, Reason};
use crate::fmi::vars::VarType;
use crate::parachute_description::{block_vr, vr};
use crate::physics::derivatives::{shock_indicator, time_derivs, TimeDerivs};
use crate::physics::reefing::StageLaw;
use crate::physics::{validity, Parachute, Sample, Trajectory};

/// The most stages a design has (three reefed and the full canopy).
pub(super) const STAGES: usize = 4;

/// One instant's values, from either interface.
#[derive(Clone, Copy)]
pub(super) struct Point {
    pub(super) p: Parachute,
    /// The law of the stage in progress, and its number (1 from line stretch).
    pub(super) law: StageLaw,
    pub(super) stage: usize,
    /// Each stage's running peak of F_D and its instant (0, 0 before it starts).
    pub(super) stage_peaks: [(f64, f64); STAGES],
    pub(super) tau: f64,
    pub(super) V: f64,
    pub(super) x: f64,
    pub(super) CDA: f64,
    pub(super) F_D: f64,
    pub(super) a: f64,
    pub(super) F_max: f64,
    pub(super) t_O: f64,
    pub(super) a_max_g: f64,
    pub(super) steady: bool,
    pub(super) t_steady: f64,
    pub(super) x_steady: f64,
}

pub(super) fn point_of(tr: &Trajectory, s: &Sample) -> Point {
    let shock = tr.shock(s);
    let stage_peaks = std::array::from_fn(|k| {
        tr.stage_shock(k, s)
            .map_or((0.0, 0.0), |sh| (sh.F_max, sh.t_O))
    });
    Point {
        p: tr.p,
        law: tr.stage_at(s.t).law,
        stage: tr.stage_number(s.t),
        stage_peaks,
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
/// on it: the shock indicator of the stage filling, then the sign it had at the stage's
/// fill end; the steady criterion once the canopy is full, then -1 if the descent was
/// steady when it filled and 1 if it became so later.
pub(super) fn indicators_on(tr: &Trajectory, s: &Sample) -> [f64; 2] {
    let law = &tr.stage_at(s.t).law;
    let z_sign = reported_sign(tr, tr.stage_number(s.t) - 1);
    let t_f = law.fill_end();
    if s.t < t_f {
        let view = tr.p.stage_view(law);
        return [z_sign * shock_indicator(&view, s.t - law.start, s.V), -1.0];
    }
    let z_shock = frozen(tr, law, z_sign, t_f);
    if t_f < tr.t_filled() {
        return [z_shock, -1.0];
    }
    let p = &tr.p;
    let z_steady = match (s.t >= tr.t_steady, tr.t_steady <= t_f) {
        (false, _) => p.steady_margin(s.V),
        (true, true) => -1.0,
        (true, false) => 1.0,
    };
    [z_shock, z_steady]
}

/// The stage's dF_D/dt at `t` \[s\] since line stretch, scaled: the shock indicator before its
/// reported sign (the filling law's left limit at the fill end).
pub(super) fn dF_D_sign(tr: &Trajectory, law: &StageLaw, t: f64) -> f64 {
    let V = tr.sample(t, &mut 0).V;
    shock_indicator(&tr.p.stage_view(law), t - law.start, V)
}

/// The shock indicator frozen at `t` (a fill end or a cut): the sign it has there, reported
/// with `z_sign`.
pub(super) fn frozen(tr: &Trajectory, law: &StageLaw, z_sign: f64, t: f64) -> f64 {
    sign(z_sign * dF_D_sign(tr, law, t))
}

/// The sign stage `k`'s dF_D/dt is reported with in Model Exchange (`Me::z_sign`), on the
/// exact descent: at each cut, the one that keeps the sign the indicator had before it.
pub(super) fn reported_sign(tr: &Trajectory, k: usize) -> f64 {
    let stages = tr.stages();
    let mut z_sign = 1.0;
    // k is a stage of the design (the stage number less 1)
    for pair in stages[..=k].windows(2) {
        let (old, new) = (&pair[0].law, &pair[1].law);
        let seen = if old.fills() {
            frozen(tr, old, z_sign, old.fill_end())
        } else {
            frozen(tr, old, z_sign, old.end)
        };
        z_sign = seen * sign(dF_D_sign(tr, new, new.start));
    }
    z_sign
}

/// Whether the design `p` lies where Eq. 2 is validated (line-stretch velocity V0 and mass
/// ratio R_m).
pub(super) fn in_validity_range(p: &Parachute) -> bool {
    validity::speed_in_range(p.V0) && validity::mass_ratio_in_range(p.R_m)
}

pub(super) fn finite(name: &'static str, v: f64) -> Result<f64, Error> {
    if v.is_finite() {
        Ok(v)
    } else {
        Err(Error::NotFinite(name, v))
    }
}

/// The calculated parameters of `p` by value reference.
pub(super) fn calculated(p: &Parachute) -> [(u32, f64); 8] {
    [
        (vr::D0, p.D0),
        (vr::CD0, p.CD0),
        (vr::n, p.n),
        (vr::beta, p.beta),
        (vr::CDA0, p.CDA0),
        // the first stage's, as ParachuteForce's t_f (reef_n_1 when the design gives one)
        (vr::t_f, p.first_stage().t_f),
        (vr::V_t, p.V_t),
        (vr::R_m, p.R_m),
    ]
}

/// Whether `r` is a calculated parameter.
pub(super) fn is_calculated(r: u32) -> bool {
    matches!(
        r,
        vr::D0 | vr::CD0 | vr::n | vr::beta | vr::CDA0 | vr::t_f | vr::V_t | vr::R_m
    )
}

/// The outputs a co-simulation step leaves ready, in value-reference order: a master's
/// reads of them take no lookup ([`Model::cached_reals`]).
pub(super) const CACHED: [u32; 5] = [vr::V, vr::x, vr::F_D, vr::a, vr::CDA];
// consecutive, as the XML numbers them (checked at compile time)
const _: () = assert!(CACHED[1] == CACHED[0] + 1);
const _: () = assert!(CACHED[2] == CACHED[0] + 2);
const _: () = assert!(CACHED[3] == CACHED[0] + 3);
const _: () = assert!(CACHED[4] == CACHED[0] + 4);

/// The values of [`CACHED`] in a sample.
#[inline]
pub(super) fn cached(s: &Sample) -> [f64; 5] {
    [s.V, s.x, s.F_D, s.a, s.CDA]
}

/// An output (or a state derivative) at a point.
pub(super) fn output(pt: &Point, r: u32) -> Result<f64, Error> {
    Ok(match r {
        vr::V | vr::der_x => pt.V,
        vr::x => pt.x,
        vr::F_D => pt.F_D,
        vr::a | vr::der_V => pt.a,
        vr::CDA => pt.CDA,
        vr::F_max => pt.F_max,
        vr::t_O => pt.t_O,
        _ if stage_output(r).is_some() => {
            let (k, peak) = stage_output(r).unwrap_or_default();
            let (F, t) = pt.stage_peaks[k];
            if peak {
                F
            } else {
                t
            }
        }
        vr::a_max_g => pt.a_max_g,
        vr::t_steady | vr::x_steady if !pt.steady => 0.0,
        vr::t_steady => pt.t_steady,
        vr::x_steady => pt.x_steady,
        _ => return Err(Error::NoValue(VarType::Real, r)),
    })
}

/// The first [`STAGES`] laws of `laws` in an array, and how many there are (no allocation:
/// directional derivatives run in an integrator's Jacobian).
pub(super) fn on_stack(laws: impl IntoIterator<Item = StageLaw>) -> ([StageLaw; STAGES], usize) {
    let mut out = [StageLaw::default(); STAGES];
    let mut n = 0;
    for (slot, law) in out.iter_mut().zip(laws) {
        *slot = law;
        n += 1;
    }
    (out, n)
}

/// F_max_k and t_O_k by value reference: the stage (0 for the first) and whether it is the
/// force (or its instant).
#[inline]
pub(super) fn stage_output(r: u32) -> Option<(usize, bool)> {
    block_vr::canopy.stage_output(r)
}

/// The error of a step whose descent is not finite. Out of line and by value: formatting
/// the sample's fields in place kept the sample in memory on the normal path, where the
/// step's copy into the instance read it back in pieces the stores could not forward.
#[cold]
#[inline(never)]
pub(super) fn not_finite(t: f64, V: f64, x: f64) -> Error {
    Error::physics(Reason::text(format!(
        "the descent at t = {t} s is not finite (V = {V}, x = {x}): the step leaves the model's range"
    )))
}

/// 1 for a positive `z`, else -1: the sign an indicator is frozen with.
pub(super) fn sign(z: f64) -> f64 {
    if z > 0.0 {
        1.0
    } else {
        -1.0
    }
}

/// Whether every output at velocity `V` \[m/s\] is finite whatever the drag area: the drag
/// force of the full canopy (Eq. 4), the acceleration (Eq. 5), a_max_g and V·dV/dt (the
/// shock indicator's term).
pub(super) fn velocity_in_range(p: &Parachute, V: f64) -> bool {
    let F = p.F_D(p.CDA0, V);
    let a = p.accel_of(F);
    [F, a, p.a_max_g(F), V * a].iter().all(|v| v.is_finite())
}

/// d^k/dt^k (k = 1 or 2) of output `r` at the point `pt`, along the solution (Eq. 5 and Eq.
/// 3 differentiated); infinite (or not a number) where (CDA)(t)'s derivative is, at the start
/// of a stage with beta < 2.
pub(super) fn time_derivative(pt: &Point, r: u32, k: usize) -> f64 {
    let view = pt.p.stage_view(&pt.law);
    let TimeDerivs { V, x, F_D, CDA } = time_derivs(&view, pt.tau - pt.law.start, pt.V, pt.x);
    // while F_D rises through a new maximum, F_max follows F_D and t_O is the time;
    // otherwise both are constant
    let rising = |F_max: f64| pt.F_D >= F_max && F_D[1] > 0.0;
    let follow = |rising: bool| match (rising, k) {
        (false, _) => (0.0, 0.0),
        (true, 1) => (F_D[1], 1.0),
        (true, _) => (F_D[k], 0.0),
    };
    let (F_max, t_O) = follow(rising(pt.F_max));
    if let Some((j, peak)) = stage_output(r) {
        let now = j + 1 == pt.stage && rising(pt.stage_peaks[j].0);
        let (F_max_j, t_O_j) = follow(now);
        return if peak { F_max_j } else { t_O_j };
    }
    match r {
        vr::V => V[k],
        vr::x => x[k],
        vr::F_D => F_D[k],
        vr::a => -F_D[k] / pt.p.m,
        vr::CDA => CDA[k],
        vr::F_max => F_max,
        vr::a_max_g => F_max / (pt.p.m * pt.p.g),
        vr::t_O => t_O,
        _ => 0.0, // t_steady, x_steady: piecewise constant
    }
}
