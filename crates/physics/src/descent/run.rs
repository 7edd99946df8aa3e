//! The descent's event loop: the events at the current instant, then one segment of
//! adaptive integration to the next time event or to the first state event on the way,
//! located on the dense output; again until touchdown.

use super::motion::{Config, Motion, Open, Y6};
use super::{DescentError, Design, Trigger, DROGUE, MAIN};
use crate::dopri::{self, Node, SolverError, Stepper, Tolerance};
use crate::filling::Side;
use crate::force::STAGES;
use crate::reefing::{Piece, StageLaw};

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

/// One canopy's course: line stretch, the stages it started, release, its peaks.
#[allow(non_snake_case)]
#[derive(Clone, Debug, PartialEq)]
pub struct CanopyRun {
    /// Line stretch \[s\] since release, with the altitude \[m\] and airspeed \[m/s\] there.
    pub t_ls: Option<f64>,
    pub h_ls: f64,
    pub V_ls: f64,
    /// The stage in progress (0 until line stretch).
    pub stage: usize,
    /// The laws of the stages started so far (0..=stage).
    pub laws: [StageLaw; STAGES],
    /// Release (cut-away) \[s\] since release of the vehicle.
    pub released: Option<f64>,
    /// Each stage's peak drag force \[N\] and its instant \[s\] since line stretch.
    pub peaks: [(f64, f64); STAGES],
    /// Each value that raised its stage's peak: (t \[s\] since release, F_D \[N\], stage), in
    /// time order; with F_D(t) they give the running maxima at any instant.
    pub rises: Vec<(f64, f64, usize)>,
}

impl CanopyRun {
    fn new() -> CanopyRun {
        CanopyRun {
            t_ls: None,
            h_ls: 0.0,
            V_ls: 0.0,
            stage: 0,
            laws: [StageLaw::default(); STAGES],
            released: None,
            peaks: [(0.0, 0.0); STAGES],
            rises: Vec::new(),
        }
    }

    /// The canopy's law in progress, with its line stretch, while it pulls.
    fn pulling(&self) -> Option<(f64, &StageLaw)> {
        match (self.t_ls, self.released) {
            (Some(t_ls), None) => Some((t_ls, &self.laws[self.stage])),
            _ => None,
        }
    }

    /// What pulls from `t` on (the pieces taken from the right of `t`).
    fn open(&self, t: f64) -> Option<Open> {
        let (t_ls, law) = self.pulling()?;
        let piece = if t >= t_ls + law.settle_end() {
            Piece::Held
        } else if t >= t_ls + law.fill_end() {
            Piece::Returning
        } else {
            Piece::Filling
        };
        Some(Open {
            t_ls,
            law: *law,
            piece,
        })
    }

    /// The canopy's next kink or cut after `t` \[s\].
    fn next_time(&self, t: f64) -> f64 {
        let Some((t_ls, law)) = self.pulling() else {
            return f64::INFINITY;
        };
        [law.end, law.fill_end(), law.settle_end()]
            .into_iter()
            .map(|tau| t_ls + tau)
            .filter(|&at| at > t && at <= t_ls + law.end)
            .fold(f64::INFINITY, f64::min)
    }

    /// Records `F` at `t` for the stage in progress if it raises the stage's peak.
    fn record(&mut self, t: f64, F: f64) {
        let (Some(t_ls), k) = (self.t_ls, self.stage) else {
            return;
        };
        if F > self.peaks[k].0 {
            self.peaks[k] = (F, t - t_ls);
            self.rises.push((t, F, k));
        }
    }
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

/// A state event: each indicator is positive before it and crosses to <= 0.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Event {
    /// h = 0.
    Touchdown,
    /// v_z = 0 while rising.
    Apex,
    /// The next kink below (wind level or layer base).
    Below,
    /// The next kink above, while rising.
    Above,
    /// The main's trigger altitude.
    Trigger,
    /// The atmosphere's top, while rising.
    Top,
}

/// What a kink is of.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Kink {
    Wind,
    Layer,
}

/// The loop's state.
struct Run<'a> {
    d: &'a Design,
    tol: Tolerance<6>,
    t: f64,
    y: Y6,
    canopy: [CanopyRun; 2],
    /// The kinks above the ground, lowest first, and how many lie below the vehicle.
    kinks: Vec<(f64, Kink)>,
    below: usize,
    /// The wind levels and layer bases at or below the ground (below the vehicle always).
    under: [usize; 2],
    rising: bool,
    t_trigger: Option<f64>,
    main_ls: Option<f64>,
    segments: Vec<Segment>,
    steps: usize,
}

impl Descent {
    /// Computes the descent of `d` at relative tolerance `rtol` (absolute: `rtol` m and
    /// `rtol`·0.1 m/s).
    pub fn new(d: &Design, rtol: f64) -> Result<Descent, DescentError> {
        d.check()?;
        let mut r = Run::new(d, rtol);
        loop {
            r.time_events()?;
            if let Some(td) = r.segment()? {
                return Ok(Descent {
                    design: *d,
                    segments: r.segments,
                    canopy: r.canopy,
                    t_trigger: r.t_trigger,
                    touchdown: td,
                });
            }
        }
    }
}

impl<'a> Run<'a> {
    fn new(d: &'a Design, rtol: f64) -> Run<'a> {
        let y = [0.0, 0.0, d.h0, d.v0[0], d.v0[1], d.v0[2]];
        let mut kinks: Vec<(f64, Kink)> = d.wind.kinks().map(|h| (h, Kink::Wind)).collect();
        kinks.extend(d.atmosphere.kinks().map(|h| (h, Kink::Layer)));
        let under = [Kink::Wind, Kink::Layer]
            .map(|kind| kinks.iter().filter(|k| k.1 == kind && k.0 <= 0.0).count());
        kinks.retain(|k| k.0 > 0.0);
        kinks.sort_by(|a, b| a.0.total_cmp(&b.0));
        let rising = d.v0[2] > 0.0;
        // a kink at h0 lies above a vehicle that falls from it, below one that rises
        let below = kinks
            .iter()
            .filter(|k| k.0 < d.h0 || (rising && k.0 == d.h0))
            .count();
        Run {
            d,
            tol: Tolerance {
                rtol,
                atol: [rtol, rtol, rtol, 0.1 * rtol, 0.1 * rtol, 0.1 * rtol],
            },
            t: 0.0,
            y,
            canopy: [CanopyRun::new(), CanopyRun::new()],
            kinks,
            below,
            under,
            rising,
            t_trigger: None,
            main_ls: None,
            segments: Vec::new(),
            steps: 0,
        }
    }

    /// What holds from the current instant on.
    fn config(&self) -> Config {
        let below = &self.kinks[..self.below];
        let count = |kind| below.iter().filter(|k| k.1 == kind).count();
        Config {
            canopy: [self.canopy[0].open(self.t), self.canopy[1].open(self.t)],
            wind: self.under[0] + count(Kink::Wind),
            layer: self.under[1] + count(Kink::Layer),
        }
    }

    /// The next time event after the current instant (infinite if none).
    fn next_time(&self) -> f64 {
        let t = self.t;
        let mut next = self.canopy[0].next_time(t).min(self.canopy[1].next_time(t));
        if let (Some(dr), None, None) =
            (&self.d.drogue, self.canopy[0].t_ls, self.canopy[0].released)
        {
            next = next.min(dr.t_ls);
        }
        if let (Trigger::After(at), None) = (self.d.main.trigger, self.t_trigger) {
            next = next.min(at);
        }
        if let (Some(at), None) = (self.main_ls, self.canopy[MAIN].t_ls) {
            next = next.min(at);
        }
        if next > t {
            next
        } else {
            f64::INFINITY
        }
    }

    /// Everything due at the current instant: the trigger by time, line stretches, the
    /// drogue's release, cuts.
    fn time_events(&mut self) -> Result<(), DescentError> {
        let t = self.t;
        if let (Trigger::After(at), None) = (self.d.main.trigger, self.t_trigger) {
            if at <= t {
                self.fire(t);
            }
        }
        if let Some(dr) = self.d.drogue {
            let c = &self.canopy[DROGUE];
            if c.t_ls.is_none() && c.released.is_none() && dr.t_ls <= t {
                self.stretch(DROGUE)?;
            }
        }
        if let (Some(at), None) = (self.main_ls, self.canopy[MAIN].t_ls) {
            if at <= t {
                self.stretch(MAIN)?;
                let release = self.d.drogue.is_some_and(|dr| dr.release);
                if release && self.canopy[DROGUE].released.is_none() {
                    self.canopy[DROGUE].released = Some(t);
                }
            }
        }
        for c in [DROGUE, MAIN] {
            self.cuts(c)?;
        }
        Ok(())
    }

    /// The main's trigger at `t`.
    fn fire(&mut self, t: f64) {
        self.t_trigger = Some(t);
        self.main_ls = Some(t + self.d.main.lag);
    }

    /// The airspeed at the current instant.
    fn airspeed(&self) -> f64 {
        let m = Motion {
            design: self.d,
            config: self.config(),
        };
        m.flow(&self.y).speed2.sqrt()
    }

    /// Canopy `c`'s line stretch at the current instant.
    fn stretch(&mut self, c: usize) -> Result<(), DescentError> {
        let (t, V) = (self.t, self.airspeed());
        let s = self.d.sizing(c).copied().ok_or(DescentError::StillAir {
            canopy: c,
            what: "line stretch",
            t,
        })?;
        if V == 0.0 {
            return Err(DescentError::StillAir {
                canopy: c,
                what: "line stretch",
                t,
            });
        }
        let stages = s.stages.as_slice();
        let law = StageLaw::new(&stages[0], s.CDA_i, V, s.D0, s.CDA0);
        crate::rules::positive("t_f", law.t_f)?;
        let run = &mut self.canopy[c];
        run.t_ls = Some(t);
        run.h_ls = self.y[2];
        run.V_ls = V;
        run.laws[0] = law;
        Ok(())
    }

    /// Canopy `c`'s cuts due at the current instant: each next stage starts from the area
    /// reached with the airspeed now.
    fn cuts(&mut self, c: usize) -> Result<(), DescentError> {
        let t = self.t;
        while let Some((t_ls, law)) = self.canopy[c].pulling() {
            if t < t_ls + law.end {
                return Ok(());
            }
            let tau = t - t_ls;
            let CDA = law.CDA_on(law.piece(tau, Side::Left), tau);
            let V = self.airspeed();
            if V == 0.0 {
                return Err(DescentError::StillAir {
                    canopy: c,
                    what: "cut",
                    t,
                });
            }
            let Some(s) = self.d.sizing(c).copied() else {
                return Ok(());
            };
            let k = self.canopy[c].stage + 1;
            let next = StageLaw::new(&s.stages.as_slice()[k], CDA, V, s.D0, s.CDA0);
            crate::rules::positive("t_f", next.t_f)?;
            let run = &mut self.canopy[c];
            run.stage = k;
            run.laws[k] = next;
        }
        Ok(())
    }

    /// The state events that may end this segment.
    fn watched(&self) -> Vec<Event> {
        let mut ev = vec![Event::Touchdown];
        if self.below > 0 {
            ev.push(Event::Below);
        }
        if let (Trigger::Below(_), None) = (self.d.main.trigger, self.t_trigger) {
            ev.push(Event::Trigger);
        }
        if self.rising {
            ev.push(Event::Apex);
            if self.below < self.kinks.len() {
                ev.push(Event::Above);
            }
            if self.d.atmosphere.h_max().is_finite() {
                ev.push(Event::Top);
            }
        }
        ev
    }

    /// Event `e`'s indicator at state `y`.
    fn indicator(&self, e: Event, y: &Y6) -> f64 {
        match e {
            Event::Touchdown => y[2],
            Event::Apex => y[5],
            Event::Below => y[2] - self.kinks[self.below - 1].0,
            Event::Above => self.kinks[self.below].0 - y[2],
            Event::Trigger => match self.d.main.trigger {
                Trigger::Below(h) => y[2] - h,
                Trigger::After(_) => 1.0,
            },
            Event::Top => self.d.atmosphere.h_max() - y[2],
        }
    }

    /// One segment from the current instant: to the next time event, or to the first state
    /// event on the way; the touchdown if that ends it.
    fn segment(&mut self) -> Result<Option<Touchdown>, DescentError> {
        let config = self.config();
        let m = Motion {
            design: self.d,
            config,
        };
        let f = |t: f64, y: &Y6| m.rhs(t, y);
        let t_end = self.next_time().min(self.t + HORIZON);
        let mut stepper = Stepper::new(&f, self.t, self.y, t_end);
        let mut nodes = vec![stepper.node()];
        let watched = self.watched();
        self.record_all(&m, &nodes[0]);
        let mut hit = Vec::new();
        while let Some(b) = stepper.step(&f, &self.tol)? {
            self.steps += 1;
            if self.steps > MAX_STEPS {
                return Err(SolverError::TooManySteps {
                    t: b.t,
                    steps: MAX_STEPS,
                }
                .into());
            }
            let a = nodes[nodes.len() - 1];
            let b = self.first_crossing(&f, &watched, &a, &b).unwrap_or(b);
            self.peaks_between(&m, &f, &a, &b);
            nodes.push(b);
            // every watched event crossed by then (two at one altitude are one instant)
            hit = watched
                .iter()
                .copied()
                .filter(|&e| self.indicator(e, &a.y) > 0.0 && self.indicator(e, &b.y) <= 0.0)
                .collect();
            if !hit.is_empty() {
                break;
            }
        }
        let last = nodes[nodes.len() - 1];
        self.record_all(&m, &last);
        self.segments.push(Segment { config, nodes });
        (self.t, self.y) = (last.t, last.y);
        let mut landed = false;
        for e in hit {
            landed |= self.passed(e)?;
        }
        Ok(landed.then_some(Touchdown {
            t: last.t,
            y: last.y,
        }))
    }

    /// What the state event `e` changes; whether it is the touchdown.
    fn passed(&mut self, e: Event) -> Result<bool, DescentError> {
        match e {
            Event::Touchdown => return Ok(true),
            Event::Apex => self.rising = false,
            Event::Below => {
                let h = self.kinks[self.below - 1].0;
                while self.below > 0 && self.kinks[self.below - 1].0 == h {
                    self.below -= 1;
                }
            }
            Event::Above => {
                let h = self.kinks[self.below].0;
                while self.below < self.kinks.len() && self.kinks[self.below].0 == h {
                    self.below += 1;
                }
            }
            Event::Trigger => self.fire(self.t),
            Event::Top => {
                return Err(DescentError::AboveAtmosphere {
                    h: self.y[2],
                    h_max: self.d.atmosphere.h_max(),
                    t: self.t,
                })
            }
        }
        Ok(false)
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
            let (ga, gb) = (self.indicator(e, &a.y), self.indicator(e, &b.y));
            if !(ga > 0.0 && gb <= 0.0) {
                continue;
            }
            let t_e = locate(a.t, b.t, ga, gb, |t| self.indicator(e, &dense(f, a, t)));
            if first.is_none_or(|t| t_e < t) {
                first = Some(t_e);
            }
        }
        let t = first?;
        let y = if t == b.t { b.y } else { dense(f, a, t) };
        Some(Node { t, y, dy: f(t, &y) })
    }

    /// Each pulling canopy's local maxima of F_D in (a.t, b.t).
    fn peaks_between<F: Fn(f64, &Y6) -> Y6>(
        &mut self,
        m: &Motion<'_>,
        f: &F,
        a: &Node<6>,
        b: &Node<6>,
    ) {
        for c in [DROGUE, MAIN] {
            if m.config.canopy[c].is_none() {
                continue;
            }
            let sa = m.dF_D_dt(c, a.t, &a.y, &a.dy);
            let sb = m.dF_D_dt(c, b.t, &b.y, &b.dy);
            if !(sa > 0.0 && sb <= 0.0) {
                continue;
            }
            let slope = |t: f64| {
                let y = dense(f, a, t);
                m.dF_D_dt(c, t, &y, &f(t, &y))
            };
            let t = locate(a.t, b.t, sa, sb, slope);
            let y = if t == b.t { b.y } else { dense(f, a, t) };
            self.canopy[c].record(t, m.F_D(c, t, &y));
        }
    }

    /// Records every pulling canopy's F_D at a segment's end node.
    fn record_all(&mut self, m: &Motion<'_>, n: &Node<6>) {
        for c in [DROGUE, MAIN] {
            if m.config.canopy[c].is_some() {
                self.canopy[c].record(n.t, m.F_D(c, n.t, &n.y));
            }
        }
    }
}

/// The state at `t` from node `a` (one more step of the 5th-order method: see
/// [`crate::dopri`]).
fn dense<F: Fn(f64, &Y6) -> Y6>(f: &F, a: &Node<6>, t: f64) -> Y6 {
    if t == a.t {
        a.y
    } else {
        dopri::advance(f, a.t, &a.y, &a.dy, t - a.t)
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
