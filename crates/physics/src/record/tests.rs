use super::*;
use crate::force::{ForceElement, InputPath};
use crate::params::{CanopyChoice, Sizing};
use crate::reefing::{Overshoot, ReefInput, Reefing};

/// A record a run reaches: a ribbon in three reefed stages (cuts at 0.5, 1 and 1.5 s, the
/// last overshooting) along a slowing airspeed, read at 2 s.
fn run() -> (ForceElement, f64) {
    let stage = |ratio, time| ReefInput {
        ratio,
        time,
        n: Some(4.0),
        beta: None,
        over: Overshoot { Cx: 1.2, t_x: 0.1 },
    };
    let c = CanopyChoice {
        canopy: 3,
        D0: None,
        CD0: None,
        n: None,
        beta: None,
        CDA_i: 0.0,
        reefing: Reefing {
            stages: 3,
            reef: [stage(0.1, 0.5), stage(0.2, 1.0), stage(0.4, 1.5)],
            full: Overshoot::NONE,
        },
    };
    (
        reached(Sizing::new(&c, 100.0, 9.81, 1.2, 10.0).unwrap(), 2.0),
        2.0,
    )
}

/// The element of `sizing` from line stretch at 80 m/s to `tau`, the airspeed falling at
/// 20 m/s².
fn reached(sizing: Sizing, tau: f64) -> ForceElement {
    let mut f = ForceElement::new(sizing);
    f.line_stretch(0.0, [0.0, 0.0, 80.0], 1.2).unwrap();
    let path = InputPath {
        t0: 0.0,
        v: [0.0, 0.0, 80.0],
        dv: [0.0, 0.0, -20.0],
        rho: 1.2,
        drho: 0.0,
    };
    f.advance(&path, tau).unwrap();
    f
}

fn record(f: &ForceElement, tau: f64) -> StageRecord<'_> {
    StageRecord {
        stages: f.sizing.stages.as_slice(),
        D0: f.sizing.D0,
        CDA0: f.sizing.CDA0,
        stage: f.stage,
        starts: f.starts,
        peaks: f.stage_peaks,
        F_max: f.F_max,
        tau,
        released: None,
        rho: Some(1.2),
    }
}

#[test]
fn a_record_a_run_reaches_passes() {
    let (f, tau) = run();
    assert_eq!(f.stage, 3);
    assert_eq!(record(&f, tau).check(), Ok(()));
    // and at every instant of the run, with or without the density
    for i in 1..=20 {
        let tau = f64::from(i) * 0.1;
        let g = reached(f.sizing, tau);
        assert_eq!(record(&g, tau).check(), Ok(()), "at {tau}");
        let without = StageRecord {
            rho: None,
            ..record(&g, tau)
        };
        assert_eq!(without.check(), Ok(()), "at {tau}");
    }
}

/// Each rule, broken by one crafted value (issue 48's states among them).
#[test]
fn each_rule_refuses_what_no_run_reaches() {
    let (f, tau) = run();
    let good = record(&f, tau);
    let says = |r: StageRecord<'_>| r.check().unwrap_err();
    let mut peaks = good.peaks;
    peaks[0].1 = 0.7; // t_O_1 after stage 1 ended
    assert_eq!(
        says(StageRecord { peaks, ..good }),
        "a stage's peak outside the stage"
    );
    assert_eq!(
        says(StageRecord {
            F_max: 1e300,
            ..good
        }),
        "an F_max other than the largest stage peak"
    );
    let mut peaks = good.peaks;
    peaks[1].0 = 2.0 * good.F_max; // a stage peak above F_max
    assert_eq!(
        says(StageRecord { peaks, ..good }),
        "an F_max other than the largest stage peak"
    );
    let mut peaks = good.peaks;
    peaks[1].0 = 0.0; // below F_D at its own start
    assert_eq!(
        says(StageRecord { peaks, ..good }),
        "a stage's peak below F_D at its start"
    );
    let mut starts = good.starts;
    starts[2].0 *= 0.9; // stage 3 from less area than stage 2 reached
    assert_eq!(
        says(StageRecord { starts, ..good }),
        "a stage starting from another area than the one before had at its cut"
    );
    let mut starts = good.starts;
    starts[1].1 = 0.0;
    assert_eq!(
        says(StageRecord { starts, ..good }),
        "a stage starting without airspeed"
    );
    // a release before two cuts that were taken
    assert_eq!(
        says(StageRecord {
            released: Some(0.7),
            ..good
        }),
        "a stage started after the current time or the release"
    );
    assert_eq!(
        says(StageRecord { stage: 4, ..good }),
        "a stage the design does not have"
    );
    let early = StageRecord {
        stage: 1,
        starts: [good.starts[0], good.starts[1], (0.0, 0.0), (0.0, 1.0)],
        ..good
    };
    assert_eq!(says(early), "a start or a peak of a stage to come");
    let mut peaks = good.peaks;
    peaks[3].0 = -1.0;
    assert_eq!(
        says(StageRecord { peaks, ..good }),
        "a stage's peak outside the stage"
    );
}
