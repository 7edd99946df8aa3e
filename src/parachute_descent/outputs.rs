//! The values of one instant, from either interface, and what is read off them by value
//! reference; the event indicators as functions of a course.

use super::CANOPIES;
use crate::parachute_descent_description::vr;
use crate::physics::descent::course::Event;
use crate::physics::descent::motion::Y6;
use crate::physics::descent::{CanopyNow, Course, Descent, Design, DROGUE, MAIN};
use crate::physics::reefing::Piece;

/// The number of event indicators.
pub(super) const INDICATORS: usize = 8;

/// One instant: the state and its derivative, the density, each canopy's outputs and line
/// stretch, the touchdown once it came.
#[derive(Clone, Debug, PartialEq)]
pub(super) struct Point {
    pub(super) y: Y6,
    pub(super) dy: Y6,
    pub(super) rho: f64,
    pub(super) canopy: [CanopyNow; 2],
    /// Each canopy's line stretch: (t_ls \[s\] since release, h_ls \[m\], V_ls \[m/s\]), zeros
    /// before it.
    pub(super) ls: [(f64, f64, f64); 2],
    /// The touchdown: its instant \[s\] since release and the state there.
    pub(super) touchdown: Option<(f64, Y6)>,
}

impl Point {
    /// The descent's values at `t` \[s\] since release.
    pub(super) fn of_descent(d: &Descent, t: f64) -> Point {
        let y = d.state(t);
        let m = d.motion(t);
        let ls = |c: usize| {
            let run = &d.canopy[c];
            match run.t_ls {
                Some(t_ls) if t_ls <= t => (t_ls, run.h_ls, run.V_ls),
                _ => (0.0, 0.0, 0.0),
            }
        };
        let td = &d.touchdown;
        Point {
            y,
            dy: m.rhs(t, &y),
            rho: m.flow(&y).rho,
            canopy: [d.canopy_at(DROGUE, t), d.canopy_at(MAIN, t)],
            ls: [ls(DROGUE), ls(MAIN)],
            touchdown: (t >= td.t).then_some((td.t, td.y)),
        }
    }

    /// The course's values at its instant, with the touchdown `td` if it came.
    pub(super) fn of_course(c: &Course, td: Option<(f64, Y6)>) -> Point {
        let m = c.motion();
        let ls = |k: usize| {
            let run = &c.canopy[k];
            run.t_ls
                .map_or((0.0, 0.0, 0.0), |t| (t, run.h_ls, run.V_ls))
        };
        Point {
            y: c.y,
            dy: m.rhs(c.t, &c.y),
            rho: m.flow(&c.y).rho,
            canopy: [c.canopy_now(DROGUE), c.canopy_now(MAIN)],
            ls: [ls(DROGUE), ls(MAIN)],
            touchdown: td,
        }
    }
}

/// Canopy `c`'s own Real output `r` (not of its block), if it is one.
fn canopy_output(p: &Point, c: usize, r: u32) -> Option<f64> {
    let own = [
        [
            vr::drogue_F_D,
            vr::drogue_CDA,
            vr::drogue_t_ls,
            vr::drogue_h_ls,
            vr::drogue_V_ls,
            vr::drogue_F_max,
            vr::drogue_t_O,
        ],
        [
            vr::main_F_D,
            vr::main_CDA,
            vr::main_t_ls,
            vr::main_h_ls,
            vr::main_V_ls,
            vr::main_F_max,
            vr::main_t_O,
        ],
    ];
    let now = &p.canopy[c];
    let (t_ls, h_ls, V_ls) = p.ls[c];
    let values = [now.F_D, now.CDA, t_ls, h_ls, V_ls, now.F_max, now.t_O];
    if let Some(i) = own[c].iter().position(|&x| x == r) {
        return Some(values[i]);
    }
    CANOPIES[c]
        .stage_output(r)
        .map(|(k, force)| if force { now.F_max_k[k] } else { now.t_O_k[k] })
}

/// The Real output or state derivative `r` at `p` (None: not one).
pub(super) fn output(p: &Point, r: u32) -> Option<f64> {
    let state = [vr::x, vr::y, vr::h, vr::v_x, vr::v_y, vr::v_z];
    let der = [
        vr::der_x,
        vr::der_y,
        vr::der_h,
        vr::der_v_x,
        vr::der_v_y,
        vr::der_v_z,
    ];
    if let Some(i) = state.iter().position(|&x| x == r) {
        return Some(p.y[i]);
    }
    if let Some(i) = der.iter().position(|&x| x == r) {
        return Some(p.dy[i]);
    }
    let (t_td, y_td) = p.touchdown.unwrap_or((0.0, [0.0; 6]));
    let landed = |v: f64| if p.touchdown.is_some() { v } else { 0.0 };
    Some(match r {
        vr::rho => p.rho,
        vr::t_td => t_td,
        vr::x_td => y_td[0],
        vr::y_td => y_td[1],
        vr::v_td => landed((y_td[3] * y_td[3] + y_td[4] * y_td[4] + y_td[5] * y_td[5]).sqrt()),
        vr::v_z_td => y_td[5],
        _ => return canopy_output(p, DROGUE, r).or_else(|| canopy_output(p, MAIN, r)),
    })
}

/// The Integer output `r` at `p`: each canopy's phase and stage.
pub(super) fn integer(p: &Point, r: u32) -> Option<i32> {
    let [drogue, main] = &p.canopy;
    // the phase is a small code, the stage at most 4
    Some(match r {
        vr::drogue_phase => drogue.phase as i32,
        vr::main_phase => main.phase as i32,
        _ if r == CANOPIES[DROGUE].stage => drogue.stage as i32,
        _ if r == CANOPIES[MAIN].stage => main.stage as i32,
        _ => return None,
    })
}

/// Each canopy's calculated parameter `r` (D0, CD0, n, beta, CDA0) in design `d`; 0 for the
/// drogue of a design without one.
pub(super) fn calculated(d: &Design, r: u32) -> Option<f64> {
    CANOPIES.iter().enumerate().find_map(|(c, b)| {
        let at = [b.D0, b.CD0, b.n, b.beta, b.CDA0]
            .iter()
            .position(|&x| x == r)?;
        let s = d.sizing(c);
        Some(s.map_or(0.0, |s| [s.D0, s.CD0, s.n, s.beta, s.CDA0][at]))
    })
}

/// The position of the event indicator `r` among them, if it is one.
pub(super) fn indicator_index(r: u32) -> Option<usize> {
    ORDER.iter().position(|&x| x == r)
}

/// The indicators' value references, in their order (ParachuteDescent.fmi3.xml's).
const ORDER: [u32; INDICATORS] = [
    vr::z_touchdown,
    vr::z_below,
    vr::z_above,
    vr::z_trigger,
    vr::z_apex,
    vr::z_top,
    vr::drogue_z_peak,
    vr::main_z_peak,
];

/// The state events, as the first six indicators watch them.
pub(super) const EVENTS: [Event; 6] = [
    Event::Touchdown,
    Event::Below,
    Event::Above,
    Event::Trigger,
    Event::Apex,
    Event::Top,
];

/// The indicators of course `c` (touched down: `landed`), each positive before its event
/// and falling through 0 at it, or a constant where it has nothing to find: 1, and -1 for
/// the touchdown and the apex once passed. The last two: each canopy's dF_D/dt while a stage
/// fills or returns (its roots are the peaks of F_D), 1 while it holds its area or does not
/// pull.
pub(super) fn raw_indicators(c: &Course, landed: bool) -> [f64; INDICATORS] {
    let watched = c.watched();
    let mut z = [1.0; INDICATORS];
    for (i, e) in EVENTS.iter().enumerate() {
        z[i] = if watched.contains(e) {
            c.indicator(*e, &c.y)
        } else if matches!(e, Event::Apex) {
            -1.0
        } else {
            1.0
        };
    }
    if landed {
        z[0] = -1.0;
    }
    let m = c.motion();
    let dy = m.rhs(c.t, &c.y);
    for k in [DROGUE, MAIN] {
        if let Some(o) = m.config.canopy[k] {
            if o.piece != Piece::Held {
                z[6 + k] = m.dF_D_dt(k, c.t, &c.y, &dy);
            }
        }
    }
    z
}

/// The indicators on the exact descent `d` at `t` \[s\] since release: those of a course at
/// that instant (Model Exchange's, before it keeps the signs the importer saw).
pub(super) fn raw_indicators_on(d: &Descent, t: f64) -> [f64; INDICATORS] {
    let y = d.state(t);
    let rising = d.design.v0[2] > 0.0 && y[5] > 0.0;
    let mut c = Course::at(&d.design, t, y, rising);
    c.t_trigger = d.t_trigger.filter(|&at| at <= t);
    let mut z = raw_indicators(&c, t >= d.touchdown.t);
    let m = d.motion(t);
    let dy = m.rhs(t, &y);
    for k in [DROGUE, MAIN] {
        z[6 + k] = match m.config.canopy[k] {
            Some(o) if o.piece != Piece::Held => m.dF_D_dt(k, t, &y, &dy),
            _ => 1.0,
        };
    }
    z
}

/// The instants \[s\] since release a Co-Simulation master may want to stop at: each
/// segment's start after release, each stage's peak, the touchdown.
pub(super) fn event_times(d: &Descent) -> impl Iterator<Item = f64> + '_ {
    let starts = d.segments.iter().skip(1).map(|s| s.nodes[0].t);
    let peaks = d.canopy.iter().flat_map(|run| {
        let t_ls = run.t_ls.unwrap_or(0.0);
        let started = run.t_ls.map_or(0, |_| run.stage + 1);
        run.peaks[..started].iter().map(move |p| t_ls + p.1)
    });
    starts.chain(peaks).chain([d.touchdown.t])
}
