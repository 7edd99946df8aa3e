//! A descent's discrete state at the current instant: what has been deployed, cut and
//! released, the main's trigger, which wind levels and layer bases lie below, each stage's
//! peak so far; the events due now and the indicators of those to come. The Co-Simulation
//! solver ([`super::run`]) drives it with its own integration; Model Exchange with the
//! importer's.

use super::canopy_run::CanopyRun;
use super::motion::{Config, Motion, Y6};
use super::now::CanopyNow;
use super::{DescentError, Design, Trigger, DROGUE, MAIN};
use crate::filling::Side;
use crate::reefing::StageLaw;

/// A state event: each indicator is positive before it and crosses to <= 0.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Event {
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
pub enum Kink {
    Wind,
    Layer,
}

/// The discrete state of a descent at the instant `t` with the state `y`.
#[derive(Clone, Debug, PartialEq)]
pub struct Course {
    pub design: Design,
    /// The current instant \[s\] since release and the state there.
    pub t: f64,
    pub y: Y6,
    pub canopy: [CanopyRun; 2],
    /// The kinks above the ground, lowest first, and how many lie below the vehicle.
    kinks: Vec<(f64, Kink)>,
    below: usize,
    /// The wind levels and layer bases at or below the ground (below the vehicle always).
    under: [usize; 2],
    /// Whether the vehicle still rises (before its apex).
    rising: bool,
    /// The main's trigger \[s\], once it came, and its line stretch then due.
    pub t_trigger: Option<f64>,
    main_ls: Option<f64>,
}

impl Course {
    /// At release: nothing deployed, the kinks below and above h0 sorted out.
    pub fn new(d: &Design) -> Course {
        let y = [0.0, 0.0, d.h0, d.v0[0], d.v0[1], d.v0[2]];
        Course::at(d, 0.0, y, d.v0[2] > 0.0)
    }

    /// At `t` \[s\] with the state `y`, nothing deployed yet, the kinks below and above the
    /// vehicle sorted out (a kink at its altitude lies above it if it falls, below if it
    /// still rises).
    pub fn at(d: &Design, t: f64, y: Y6, rising: bool) -> Course {
        let mut kinks: Vec<(f64, Kink)> = d.wind.kinks().map(|h| (h, Kink::Wind)).collect();
        kinks.extend(d.atmosphere.kinks().map(|h| (h, Kink::Layer)));
        let under = [Kink::Wind, Kink::Layer]
            .map(|kind| kinks.iter().filter(|k| k.1 == kind && k.0 <= 0.0).count());
        kinks.retain(|k| k.0 > 0.0);
        kinks.sort_by(|a, b| a.0.total_cmp(&b.0));
        let below = kinks
            .iter()
            .filter(|k| k.0 < y[2] || (rising && k.0 == y[2]))
            .count();
        Course {
            design: *d,
            t,
            y,
            canopy: [CanopyRun::new(), CanopyRun::new()],
            kinks,
            below,
            under,
            rising,
            t_trigger: None,
            main_ls: None,
        }
    }

    /// What holds from the current instant on.
    pub fn config(&self) -> Config {
        let below = &self.kinks[..self.below];
        let count = |kind| below.iter().filter(|k| k.1 == kind).count();
        Config {
            canopy: [self.canopy[0].open(self.t), self.canopy[1].open(self.t)],
            wind: self.under[0] + count(Kink::Wind),
            layer: self.under[1] + count(Kink::Layer),
        }
    }

    /// The next time event after the current instant (infinite if none).
    pub fn next_time(&self) -> f64 {
        let t = self.t;
        let mut next = self.canopy[0].next_time(t).min(self.canopy[1].next_time(t));
        if let (Some(dr), None, None) = (
            &self.design.drogue,
            self.canopy[0].t_ls,
            self.canopy[0].released,
        ) {
            next = next.min(dr.t_ls);
        }
        if let (Trigger::After(at), None) = (self.design.main.trigger, self.t_trigger) {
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
    pub fn time_events(&mut self) -> Result<(), DescentError> {
        let t = self.t;
        if let (Trigger::After(at), None) = (self.design.main.trigger, self.t_trigger) {
            if at <= t {
                self.fire(t);
            }
        }
        if let Some(dr) = self.design.drogue {
            let c = &self.canopy[DROGUE];
            if c.t_ls.is_none() && c.released.is_none() && dr.t_ls <= t {
                self.stretch(DROGUE)?;
            }
        }
        if let (Some(at), None) = (self.main_ls, self.canopy[MAIN].t_ls) {
            if at <= t {
                self.stretch(MAIN)?;
                let release = self.design.drogue.is_some_and(|dr| dr.release);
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

    /// Whether the vehicle still rises (before its apex).
    pub fn rising(&self) -> bool {
        self.rising
    }

    /// The main's trigger at `t`.
    pub(super) fn fire(&mut self, t: f64) {
        self.t_trigger = Some(t);
        self.main_ls = Some(t + self.design.main.lag);
    }

    /// The airspeed at the current instant.
    pub fn airspeed(&self) -> f64 {
        let m = Motion {
            design: &self.design,
            config: self.config(),
        };
        m.flow(&self.y).speed2.sqrt()
    }

    /// Canopy `c`'s line stretch at the current instant.
    fn stretch(&mut self, c: usize) -> Result<(), DescentError> {
        let (t, V) = (self.t, self.airspeed());
        let s = self
            .design
            .sizing(c)
            .copied()
            .ok_or(DescentError::StillAir {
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
        run.V_start[0] = V;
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
            let Some(s) = self.design.sizing(c).copied() else {
                return Ok(());
            };
            let k = self.canopy[c].stage + 1;
            let next = StageLaw::new(&s.stages.as_slice()[k], CDA, V, s.D0, s.CDA0);
            crate::rules::positive("t_f", next.t_f)?;
            let run = &mut self.canopy[c];
            run.stage = k;
            run.laws[k] = next;
            run.V_start[k] = V;
        }
        Ok(())
    }

    /// The state events that may end this segment.
    pub fn watched(&self) -> Vec<Event> {
        let mut ev = vec![Event::Touchdown];
        if self.below > 0 {
            ev.push(Event::Below);
        }
        if let (Trigger::Below(_), None) = (self.design.main.trigger, self.t_trigger) {
            ev.push(Event::Trigger);
        }
        if self.rising {
            ev.push(Event::Apex);
            if self.below < self.kinks.len() {
                ev.push(Event::Above);
            }
            if self.design.atmosphere.h_max().is_finite() {
                ev.push(Event::Top);
            }
        }
        ev
    }

    /// Event `e`'s indicator at state `y`.
    pub fn indicator(&self, e: Event, y: &Y6) -> f64 {
        match e {
            Event::Touchdown => y[2],
            Event::Apex => y[5],
            Event::Below => y[2] - self.kinks[self.below - 1].0,
            Event::Above => self.kinks[self.below].0 - y[2],
            Event::Trigger => match self.design.main.trigger {
                Trigger::Below(h) => y[2] - h,
                Trigger::After(_) => 1.0,
            },
            Event::Top => self.design.atmosphere.h_max() - y[2],
        }
    }

    /// What the state event `e` changes; whether it is the touchdown.
    pub fn passed(&mut self, e: Event) -> Result<bool, DescentError> {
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
                    h_max: self.design.atmosphere.h_max(),
                    t: self.t,
                })
            }
        }
        Ok(false)
    }

    /// What pulls from the current instant on.
    pub fn motion(&self) -> Motion<'_> {
        Motion {
            design: &self.design,
            config: self.config(),
        }
    }

    /// Canopy `c`'s outputs at the current instant.
    pub fn canopy_now(&self, c: usize) -> CanopyNow {
        let run = &self.canopy[c];
        let stage = if run.t_ls.is_some() { run.stage + 1 } else { 0 };
        CanopyNow::of(&self.motion(), c, run, stage, self.t, &self.y)
    }

    /// Records every pulling canopy's F_D at (`t`, `y`) under `m` in its stage's peak.
    pub fn record_all(&mut self, m: &Motion<'_>, t: f64, y: &Y6) {
        for c in [DROGUE, MAIN] {
            if m.config.canopy[c].is_some() {
                self.canopy[c].record(t, m.F_D(c, t, y));
            }
        }
    }
}
