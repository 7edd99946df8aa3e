//! ParachuteDescentModel in Model Exchange: the importer's time and states on a course
//! (physics::descent::Course), its time events (line stretches, the time trigger, cuts, fill
//! and over-inflation ends) and state events (touchdown, kinks, the altitude trigger, the
//! apex, the atmosphere's top, each canopy's peaks), kept in [`Me`].

use super::event_text;
use super::outputs::{raw_indicators, Point, EVENTS, INDICATORS};
use crate::fmi::model::{EventInfo, EventSink};
use crate::physics::descent::motion::{Motion, Y6};
use crate::physics::descent::{Course, DescentError, DROGUE, MAIN};

/// The most state events one event update passes (each pass takes at least one; a design
/// has at most 8 wind levels, 7 layer bases, the trigger, the apex, the top and touchdown).
const MAX_PASSES: usize = 32;

/// Model Exchange after initialization.
#[derive(Clone, Debug, PartialEq)]
pub(super) struct Me {
    /// The course at the importer's time and states.
    pub(super) course: Course,
    /// The touchdown, once it came: its instant \[s\] since release and the state there.
    pub(super) touchdown: Option<(f64, Y6)>,
    /// Each indicator is reported times its sign (1 or -1), chosen at each event so that
    /// the importer sees the sign it saw before the event: nothing crosses at an event,
    /// and a host that does not evaluate the indicators again after it sees no crossing.
    pub(super) sign: [f64; INDICATORS],
    /// Whether each canopy's dF_D/dt was positive at the last accepted point (a fall to
    /// <= 0 is a peak, logged).
    pub(super) rising: [bool; 2],
    /// The time \[s\] since release up to which events are logged (not in the serialized
    /// state: a restored instance logs from its own time on).
    pub(super) logged_to: f64,
}

impl Me {
    /// At release, with what is due then already taken (`course` as
    /// [`super::Params::course`] gives it).
    pub(super) fn new(course: Course, events: EventSink<'_>) -> Me {
        let mut me = Me {
            course,
            touchdown: None,
            sign: [1.0; INDICATORS],
            rising: [false; 2],
            logged_to: f64::NEG_INFINITY,
        };
        me.record();
        me.log(events);
        me.rising = me.peaks_rising();
        me
    }

    pub(super) fn set_time(&mut self, t: f64) {
        self.course.t = t;
    }

    pub(super) fn set_states(&mut self, y: Y6) {
        self.course.y = y;
    }

    pub(super) fn point(&self) -> Point {
        Point::of_course(&self.course, self.touchdown)
    }

    /// The indicators as the importer sees them.
    pub(super) fn indicators(&self) -> [f64; INDICATORS] {
        let z = raw_indicators(&self.course, self.touchdown.is_some());
        std::array::from_fn(|i| self.sign[i] * z[i])
    }

    /// Whether each canopy's dF_D/dt is positive now (whatever piece of its law holds: a
    /// stage that has filled has a peak at its fill end when F_D falls after it).
    fn peaks_rising(&self) -> [bool; 2] {
        let c = &self.course;
        let m = c.motion();
        let dy = m.rhs(c.t, &c.y);
        [DROGUE, MAIN].map(|k| m.config.canopy[k].is_some() && m.dF_D_dt(k, c.t, &c.y, &dy) > 0.0)
    }

    /// Logs each canopy whose dF_D/dt has fallen through 0 since the last accepted point,
    /// where F_D is its stage's peak so far (a local maximum below it, in a descent that
    /// holds its drag area, is none of a stage's peaks).
    fn log_peaks(&mut self, events: EventSink<'_>) {
        let now = self.peaks_rising();
        let p = self.point();
        for c in [DROGUE, MAIN] {
            let n = &p.canopy[c];
            let k = n.stage.max(1) - 1;
            if self.rising[c] && !now[c] && n.F_D >= n.F_max_k[k] {
                event_text::peak(events, c, n.stage, n.F_D, self.course.t);
            }
        }
        self.rising = now;
    }

    /// Whether a state event has passed since the last event: a watched indicator is <= 0
    /// (a host without root-finding is asked for event mode at its next accepted point).
    pub(super) fn event_due(&self) -> bool {
        let c = &self.course;
        let watched = c.watched();
        self.touchdown.is_none()
            && EVENTS
                .iter()
                .any(|e| watched.contains(e) && c.indicator(*e, &c.y) <= 0.0)
    }

    /// Takes every pulling canopy's F_D now into its stage's peak.
    fn record(&mut self) {
        let d = self.course.design;
        let m = Motion {
            design: &d,
            config: self.course.config(),
        };
        let (t, y) = (self.course.t, self.course.y);
        self.course.record_all(&m, t, &y);
    }

    /// An accepted point (a completed integrator step, or an event's): F_D into the
    /// peaks, and a peak logged where a canopy's dF_D/dt fell through 0 since the last.
    pub(super) fn accepted(&mut self, events: EventSink<'_>) {
        if self.touchdown.is_some() {
            return;
        }
        self.record();
        self.log_peaks(events);
    }

    /// The event update at the current point: the state events whose indicators have
    /// fallen to <= 0, then the time events due; the next time event (since release).
    pub(super) fn event_update(
        &mut self,
        events: EventSink<'_>,
    ) -> Result<EventInfo, DescentError> {
        if self.touchdown.is_some() {
            return Ok(EventInfo {
                terminate_simulation: true,
                ..EventInfo::default()
            });
        }
        let seen = self.indicators();
        self.accepted(events);
        let landed = self.state_events()?;
        if landed {
            self.touchdown = Some((self.course.t, self.course.y));
        } else {
            self.course.time_events()?;
            self.record();
        }
        self.log(events);
        // (a stage that fills now was logged above if it peaked here: the course's law from
        // the fill end on already holds at its instant; a stage that starts now rises)
        self.rising = self.peaks_rising();
        let z = raw_indicators(&self.course, landed);
        let sgn = |v: f64| if v > 0.0 { 1.0 } else { -1.0 };
        self.sign = std::array::from_fn(|i| sgn(seen[i]) * sgn(z[i]));
        let next = self.course.next_time();
        Ok(EventInfo {
            terminate_simulation: landed,
            next_event_time: (!landed && next.is_finite()).then_some(next),
            ..EventInfo::default()
        })
    }

    /// Passes every watched state event whose indicator is <= 0 now (the importer may have
    /// stepped past several kinks); whether the touchdown was one.
    fn state_events(&mut self) -> Result<bool, DescentError> {
        for _ in 0..MAX_PASSES {
            let c = &self.course;
            let watched = c.watched();
            let due = EVENTS
                .iter()
                .copied()
                .filter(|e| watched.contains(e) && c.indicator(*e, &c.y) <= 0.0);
            let mut any = false;
            for e in due.collect::<Vec<_>>() {
                any = true;
                if self.course.passed(e)? {
                    return Ok(true);
                }
            }
            if !any {
                break;
            }
        }
        Ok(false)
    }

    /// Logs what the course passed since the last log.
    fn log(&mut self, events: EventSink<'_>) {
        let c = &self.course;
        event_text::passed(
            events,
            &c.canopy,
            c.t_trigger,
            self.touchdown,
            self.logged_to,
            c.t,
            false,
        );
        self.logged_to = c.t;
    }
}
