//! The Co-Simulation solver of a descent: the events at the current instant, then one
//! segment of adaptive integration to the next time event or to the first state event on
//! the way, located on the dense output; again until touchdown.

use super::canopy_run::CanopyRun;
use super::course::{Course, Event};
use super::motion::{Config, Motion, Y6};
use super::{DescentError, Design, DROGUE, MAIN};
use crate::dopri::{Dop853, Method, Node, SolverError, Stepper, Tolerance};

/// The most accepted steps a descent may take.
pub const MAX_STEPS: usize = 1_000_000;
/// The longest segment \[s\] when no time event is ahead (an artificial boundary only).
const HORIZON: f64 = 1e4;

/// One stretch of integration between two events: what held, and the accepted nodes (the
/// first at its start, the last at its end).
#[derive(Clone, Debug, PartialEq)]
pub struct Segment {
    pub config: Config,
    pub nodes: Vec<Node<6>>,
}

/// The instant of touchdown and the state there.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Touchdown {
    pub t: f64,
    pub y: Y6,
}

/// A computed descent.
#[derive(Clone, Debug, PartialEq)]
pub struct Descent {
    pub design: Design,
    pub segments: Vec<Segment>,
    pub canopy: [CanopyRun; 2],
    /// The main's trigger \[s\] since release, if it came.
    pub t_trigger: Option<f64>,
    pub touchdown: Touchdown,
}

/// The integration around a course.
struct Solver {
    c: Course,
    tol: Tolerance<6>,
    segments: Vec<Segment>,
    steps: usize,
    max_steps: usize,
}

impl Descent {
    /// Computes the descent of `d` at relative tolerance `rtol` (absolute: [`tolerance`]).
    pub fn new(d: &Design, rtol: f64) -> Result<Descent, DescentError> {
        Descent::limited(d, rtol, MAX_STEPS)
    }

    /// [`Descent::new`] refused with [`SolverError::TooManySteps`] beyond `max_steps`
    /// accepted steps.
    pub fn limited(d: &Design, rtol: f64, max_steps: usize) -> Result<Descent, DescentError> {
        d.check()?;
        let mut r = Solver {
            c: Course::new(d),
            tol: tolerance(rtol),
            segments: Vec::new(),
            steps: 0,
            max_steps,
        };
        loop {
            r.c.time_events()?;
            if let Some(td) = r.segment()? {
                return Ok(Descent {
                    design: *d,
                    segments: r.segments,
                    canopy: r.c.canopy,
                    t_trigger: r.c.t_trigger,
                    touchdown: td,
                });
            }
        }
    }
}

/// The integration's tolerance for relative tolerance `rtol`: absolute `rtol` m on the
/// position and `rtol`·0.1 m/s on the velocity.
pub fn tolerance(rtol: f64) -> Tolerance<6> {
    let v = 0.1 * rtol;
    Tolerance {
        rtol,
        atol: [rtol, rtol, rtol, v, v, v],
    }
}

impl Solver {
    /// One segment from the current instant: to the next time event, or to the first state
    /// event on the way; the touchdown if that ends it.
    fn segment(&mut self) -> Result<Option<Touchdown>, DescentError> {
        let (d, config) = (self.c.design, self.c.config());
        let m = Motion { design: &d, config };
        let f = |t: f64, y: &Y6| m.rhs(t, y);
        let t_end = self.c.next_time().min(self.c.t + HORIZON);
        let mut stepper = Stepper::<6, Dop853>::new(&f, self.c.t, self.c.y, t_end);
        let mut nodes = vec![stepper.node()];
        let watched = self.c.watched();
        let (t0, y0) = (self.c.t, self.c.y);
        self.c.record_all(&m, t0, &y0);
        let mut hit = Vec::new();
        // each pulling canopy's dF_D/dt at the last node (the next step's start)
        let mut slope_a = [None; 2];
        while let Some(b) = stepper.step(&f, &self.tol)? {
            self.steps += 1;
            if self.steps > self.max_steps {
                return Err(SolverError::TooManySteps {
                    t: b.t,
                    steps: self.max_steps,
                }
                .into());
            }
            let a = nodes[nodes.len() - 1];
            let b = self.first_crossing(&f, &watched, &a, &b).unwrap_or(b);
            self.peaks_between(&m, &f, &a, &b, &mut slope_a);
            nodes.push(b);
            // every watched event crossed by then (two at one altitude are one instant)
            hit = watched
                .iter()
                .copied()
                .filter(|&e| self.c.indicator(e, &a.y) > 0.0 && self.c.indicator(e, &b.y) <= 0.0)
                .collect();
            if !hit.is_empty() {
                break;
            }
        }
        let last = nodes[nodes.len() - 1];
        self.c.record_all(&m, last.t, &last.y);
        self.segments.push(Segment { config, nodes });
        (self.c.t, self.c.y) = (last.t, last.y);
        let mut landed = false;
        for e in hit {
            landed |= self.c.passed(e)?;
        }
        Ok(landed.then_some(Touchdown {
            t: last.t,
            y: last.y,
        }))
    }

    /// The node at the earliest state event in (a.t, b.t], if any.
    fn first_crossing<F: Fn(f64, &Y6) -> Y6>(
        &self,
        f: &F,
        watched: &[Event],
        a: &Node<6>,
        b: &Node<6>,
    ) -> Option<Node<6>> {
        let mut first: Option<f64> = None;
        for &e in watched {
            let (ga, gb) = (self.c.indicator(e, &a.y), self.c.indicator(e, &b.y));
            if !(ga > 0.0 && gb <= 0.0) {
                continue;
            }
            let t_e = locate(a.t, b.t, ga, gb, |t| self.c.indicator(e, &dense(f, a, t)));
            if first.is_none_or(|t| t_e < t) {
                first = Some(t_e);
            }
        }
        let t = first?;
        let y = if t == b.t { b.y } else { dense(f, a, t) };
        Some(Node { t, y, dy: f(t, &y) })
    }

    /// Each pulling canopy's local maxima of F_D in (a.t, b.t); `slope_a` holds each one's
    /// dF_D/dt at `a` if known, and is left holding it at `b`.
    fn peaks_between<F: Fn(f64, &Y6) -> Y6>(
        &mut self,
        m: &Motion<'_>,
        f: &F,
        a: &Node<6>,
        b: &Node<6>,
        slope_a: &mut [Option<f64>; 2],
    ) {
        for c in [DROGUE, MAIN] {
            if m.config.canopy[c].is_none() {
                continue;
            }
            let sa = slope_a[c].unwrap_or_else(|| m.dF_D_dt(c, a.t, &a.y, &a.dy));
            let sb = m.dF_D_dt(c, b.t, &b.y, &b.dy);
            slope_a[c] = Some(sb);
            if !(sa > 0.0 && sb <= 0.0) {
                continue;
            }
            let slope = |t: f64| {
                let y = dense(f, a, t);
                m.dF_D_dt(c, t, &y, &f(t, &y))
            };
            let t = locate(a.t, b.t, sa, sb, slope);
            let y = if t == b.t { b.y } else { dense(f, a, t) };
            self.c.canopy[c].record(t, m.F_D(c, t, &y));
        }
    }
}

/// The state at `t` from node `a` (one more step of DOP853, the descent's method: see
/// [`crate::dopri`]).
pub fn dense<F: Fn(f64, &Y6) -> Y6>(f: &F, a: &Node<6>, t: f64) -> Y6 {
    if t == a.t {
        a.y
    } else {
        Dop853::advance(f, a.t, &a.y, &a.dy, t - a.t)
    }
}

/// The instant in (`lo`, `hi`] where `g` crosses from > 0 to <= 0, given g(lo) = `g_lo`,
/// positive, and g(hi) = `g_hi`, not: Illinois steps, a bisection whenever the last step did
/// not halve the bracket, until the bracket is two adjacent doubles; the end after the
/// crossing is returned.
fn locate(mut lo: f64, mut hi: f64, mut g_lo: f64, mut g_hi: f64, g: impl Fn(f64) -> f64) -> f64 {
    let mut side = 0;
    let mut before = f64::INFINITY;
    while g_hi != 0.0 {
        let mid = 0.5 * (lo + hi);
        if !(mid > lo && mid < hi) {
            break;
        }
        let width = hi - lo;
        let secant = (lo * g_hi - hi * g_lo) / (g_hi - g_lo);
        let t = if width <= 0.5 * before && secant > lo && secant < hi {
            secant
        } else {
            mid
        };
        before = width;
        let gt = g(t);
        if gt > 0.0 {
            (lo, g_lo) = (t, gt);
            if side == 1 {
                g_hi *= 0.5;
            }
            side = 1;
        } else {
            (hi, g_hi) = (t, gt);
            if side == -1 {
                g_lo *= 0.5;
            }
            side = -1;
        }
    }
    hi
}
