//! ParachuteModel in Model Exchange: the importer's time and states, the time events (each
//! stage's start and fill end) and the state events (the peaks of the opening shock, the
//! steady instant), kept in [`Me`].

use super::event_text;
use super::outputs::{sign, Point, STAGES};
use crate::fmi::model::{EventInfo, EventSink};
use crate::physics::derivatives::shock_indicator;
use crate::physics::reefing::StageLaw;
use crate::physics::Parachute;

/// Model Exchange after initialization: the importer's time and states, and the events.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(super) struct Me {
    pub(super) p: Parachute,
    /// Absolute time \[s\] (fmi2SetTime).
    pub(super) t: f64,
    /// States \[V, x\] (fmi2SetContinuousStates).
    pub(super) y: [f64; 2],
    /// Running maximum of F_D over the event and accepted points so far \[N\], and its instant
    /// since line stretch \[s\].
    pub(super) F_max: f64,
    pub(super) t_O: f64,
    /// The stage in progress (0 for the first), the drag area and airspeed each stage
    /// started with ((0, 0) for those to come), and the law of the one in progress (derived
    /// from them).
    pub(super) stage: usize,
    pub(super) starts: [(f64, f64); STAGES],
    pub(super) law: StageLaw,
    /// Each stage's running maximum of F_D and its instant ((0, 0) before it starts).
    pub(super) stage_peaks: [(f64, f64); STAGES],
    /// Whether the shock indicator was positive (F_D rising) at the last accepted point.
    pub(super) rising: bool,
    /// The time event at the stage's fill end has been handled (the last stage's: t_f).
    pub(super) t_f_done: bool,
    /// The shock indicator from the fill end on: -1 or 1, the sign it had there.
    pub(super) z_shock_after: f64,
    /// The sign (1 or -1) the stage's dF_D/dt is reported with as the shock indicator: 1 in
    /// the first stage; at each cut the one that keeps the indicator's sign as the importer
    /// last saw it (the roots are dF_D/dt's either way; a host that does not evaluate the
    /// indicators again after the cut, a time event, sees no crossing there).
    pub(super) z_sign: f64,
    pub(super) steady: bool,
    pub(super) t_steady: f64,
    pub(super) x_steady: f64,
    /// The steady indicator once steady was found (nothing more to find).
    pub(super) z_steady_after: f64,
}

impl Me {
    pub(super) fn new(p: Parachute, start_time: f64) -> Me {
        let F_0 = p.F_D(p.CDA_i, p.V0);
        let law = p.first_stage();
        let mut stage_peaks = [(0.0, 0.0); STAGES];
        stage_peaks[0] = (F_0, 0.0);
        let mut starts = [(0.0, 0.0); STAGES];
        starts[0] = (p.CDA_i, p.V0);
        Me {
            p,
            t: start_time,
            y: [p.V0, 0.0],
            F_max: F_0,
            t_O: 0.0,
            stage: 0,
            starts,
            law,
            stage_peaks,
            rising: shock_indicator(&p.stage_view(&law), 0.0, p.V0) > 0.0,
            t_f_done: false,
            z_shock_after: 0.0,
            z_sign: 1.0,
            steady: false,
            t_steady: 0.0,
            x_steady: 0.0,
            z_steady_after: 0.0,
        }
    }

    pub(super) fn point(&self, start_time: f64) -> Point {
        let p = self.p;
        let tau = self.t - start_time;
        let [V, x] = self.y;
        let CDA = self.law.CDA(tau);
        let F_D = p.F_D(CDA, V);
        let higher = |(F, t): (f64, f64)| if F_D > F { (F_D, tau) } else { (F, t) };
        let (F_max, t_O) = higher((self.F_max, self.t_O));
        let mut stage_peaks = self.stage_peaks;
        stage_peaks[self.stage] = higher(stage_peaks[self.stage]);
        Point {
            p,
            law: self.law,
            stage: self.stage + 1,
            stage_peaks,
            tau,
            V,
            x,
            CDA,
            F_D,
            a: p.accel_of(F_D),
            F_max,
            t_O,
            a_max_g: p.a_max_g(F_max),
            steady: self.steady,
            t_steady: self.t_steady,
            x_steady: self.x_steady,
        }
    }

    /// The laws of the stages started so far, in order (the last is in progress).
    pub(super) fn laws(&self) -> impl Iterator<Item = StageLaw> + '_ {
        let started = self.starts[..=self.stage].iter().enumerate();
        started.filter_map(|(k, &(A, V))| self.p.stage_law(k, A, V))
    }

    /// Whether the last stage has filled (the canopy is full).
    pub(super) fn full(&self) -> bool {
        self.t_f_done && self.stage + 1 == self.p.stages.as_slice().len()
    }

    /// The two event indicators: the opening shock (dF_D/dt while a stage fills) and the
    /// steady criterion (eligible once the canopy is full). Each is frozen, with the sign it
    /// had, while it has nothing to find (a filled stage holds its area, so F_D has no
    /// maximum), so neither sits at or chatters around zero.
    pub(super) fn indicators(&self, start_time: f64) -> [f64; 2] {
        let z_shock = if self.t_f_done {
            self.z_shock_after
        } else {
            self.z_sign * self.dF_D_sign(start_time)
        };
        let z_steady = match (self.full(), self.steady) {
            (false, _) => -1.0,
            (true, false) => self.p.steady_margin(self.y[0]),
            (true, true) => self.z_steady_after,
        };
        [z_shock, z_steady]
    }

    /// The stage's dF_D/dt, scaled (its sign is dF_D/dt's): the shock indicator before
    /// [`Me::z_sign`].
    fn dF_D_sign(&self, start_time: f64) -> f64 {
        let view = self.p.stage_view(&self.law);
        shock_indicator(&view, self.t - start_time - self.law.start, self.y[0])
    }

    /// Takes the current point into the running maximum of F_D, and reports a peak of F_D
    /// if the shock indicator has turned from rising to falling since the last point.
    pub(super) fn record(&mut self, start_time: f64, events: EventSink<'_>) {
        let pt = self.point(start_time);
        self.F_max = pt.F_max;
        self.t_O = pt.t_O;
        self.stage_peaks = pt.stage_peaks;
        if !self.t_f_done {
            let rising = self.dF_D_sign(start_time) > 0.0;
            if self.rising && !rising {
                event_text::peak(events, pt.F_D, pt.tau);
            }
            self.rising = rising;
        }
    }

    /// The event update at the current point: the time events (the stage's fill end, the
    /// next stage's start), and the steady instant.
    pub(super) fn event_update(&mut self, start_time: f64, events: EventSink<'_>) -> EventInfo {
        let p = self.p;
        // every time event due now, in order: a stage may fill at its own cut
        let mut at_t_f = false;
        loop {
            let before = (self.stage, self.t_f_done);
            at_t_f |= self.time_events(start_time, events);
            if (self.stage, self.t_f_done) == before {
                break;
            }
        }
        let at_t_f = at_t_f && self.full();
        if self.full() && !self.steady && p.is_steady(self.y[0]) {
            self.steady = true;
            self.t_steady = self.t - start_time;
            self.x_steady = self.y[1];
            // steady at the t_f event: the importer last saw -1; at a crossing: positive
            self.z_steady_after = if at_t_f { -1.0 } else { 1.0 };
            event_text::steady(events, self.t_steady, self.x_steady);
        }
        let fill_end = (!self.t_f_done && self.law.fills()).then_some(self.law.fill_end());
        let next = fill_end.unwrap_or(self.law.end);
        EventInfo {
            next_event_time: next.is_finite().then_some(start_time + next),
            ..EventInfo::default()
        }
    }

    /// The stage's fill end and its cut, where due at the current point; whether the fill end
    /// was.
    fn time_events(&mut self, start_time: f64, events: EventSink<'_>) -> bool {
        let at_t_f =
            !self.t_f_done && self.law.fills() && self.t >= start_time + self.law.fill_end();
        if at_t_f {
            // from here on the indicator keeps the sign the importer last saw (a host that
            // does not re-evaluate the indicators after a time event sees no crossing); F_D
            // can peak here only as the kink of the filled stage, which CS does not report
            // as a peak either
            self.z_shock_after = sign(self.indicators(start_time)[0]);
            self.t_f_done = true;
            self.rising = false;
            let n = self.p.stages.as_slice().len();
            event_text::fill_end(events, self.stage + 1, n, self.law.fill_end());
        }
        if self.t >= start_time + self.law.end {
            self.next_stage(start_time, events);
        }
        at_t_f
    }

    /// The cut at the end of the stage: the next starts from the drag area reached and the
    /// airspeed now.
    fn next_stage(&mut self, start_time: f64, events: EventSink<'_>) {
        let CDA = self.law.CDA(self.law.end);
        let Some(law) = self.p.stage_law(self.stage + 1, CDA, self.y[0]) else {
            return;
        };
        let seen = sign(self.indicators(start_time)[0]);
        self.stage += 1;
        self.starts[self.stage] = (CDA, self.y[0]);
        self.law = law;
        self.t_f_done = false;
        self.z_shock_after = 0.0;
        let tau = self.t - start_time;
        self.stage_peaks[self.stage] = (self.p.F_D(CDA, self.y[0]), tau);
        let z = self.dF_D_sign(start_time);
        self.z_sign = seen * sign(z);
        self.rising = z > 0.0;
        event_text::cut(events, self.stage, law.start, CDA);
        let design = &self.p.stages.as_slice()[self.stage];
        event_text::stage_validity(events, design, self.stage + 1, law.start, self.y[0]);
    }
}
