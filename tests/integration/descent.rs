//! The descent in the physics core against the independent reference
//! (`parachute_validation::reference::descent`: the same physics written out again, RK4 on
//! a fixed step with every time event a node and every crossed altitude a step's end, its
//! own US76, wind, stage law and peak search). They share only the parameters.
//!
//! Random designs: with and without the drogue (cut away or kept), 0 to 3 reefed stages of
//! the main, over-inflation or not, both atmospheres, 0 to 4 wind levels, both triggers.
//! The reference runs at two steps, 2 ms and 1 ms: RK4's error falls by 16 between them, so
//! their difference bounds the finer one's error, and the test first checks that it is far
//! below what is compared (touchdown time and speed and every stage's peak to 1e-8
//! relative, the landing point to 1e-8 of the distance from the release point, each peak's
//! instant to 1e-7 s where the peak is sharp enough to define one).

use parachute::physics::atmosphere::Atmosphere;
use parachute::physics::descent::{self, Descent, Drogue, Main, DROGUE, MAIN};
use parachute::physics::params::{CanopyChoice, Sizing};
use parachute::physics::reefing::{Overshoot, ReefInput, Reefing};
use parachute::physics::wind::{Level, Wind};
use parachute_validation::reference::descent as reference;

use crate::common::rng::Lcg;

/// The descent model's integration tolerance: its default.
const RTOL: f64 = descent::DEFAULT_RTOL;

/// One random canopy in both forms.
fn canopy(rng: &mut Lcg, no: i32, stages: usize, D0: Option<f64>) -> (Reefing, reference::Canopy) {
    let mut reef = Vec::new();
    let (mut ratio, mut time) = (0.0, 0.0);
    for _ in 0..stages {
        ratio += rng.between(0.05, 0.25);
        time += rng.between(1.0, 3.0);
        let over = if rng.next() < 0.5 {
            (1.0, 0.0)
        } else {
            (rng.between(1.05, 1.4), rng.between(0.2, 1.0))
        };
        let n = (rng.next() < 0.3).then(|| rng.between(3.0, 12.0));
        reef.push(reference::Stage {
            ratio,
            time,
            n,
            beta: None,
            Cx: over.0,
            t_x: over.1,
        });
    }
    let full = if rng.next() < 0.5 {
        (1.0, 0.0)
    } else {
        (rng.between(1.05, 1.3), rng.between(0.2, 1.0))
    };
    let mut r = Reefing {
        stages: stages as i32,
        full: Overshoot {
            Cx: full.0,
            t_x: full.1,
        },
        ..Reefing::default()
    };
    for (k, s) in reef.iter().enumerate() {
        r.reef[k] = ReefInput {
            ratio: s.ratio,
            time: s.time,
            n: s.n,
            beta: None,
            over: Overshoot {
                Cx: s.Cx,
                t_x: s.t_x,
            },
        };
    }
    let c = reference::Canopy {
        no,
        D0,
        rho_s: 1.225,
        V_s: 7.0,
        CDA_i: 0.0,
        reef,
        Cx: full.0,
        t_x: full.1,
    };
    (r, c)
}

fn sizing(no: i32, D0: Option<f64>, reefing: Reefing, m: f64, g: f64) -> Sizing {
    let choice = CanopyChoice {
        canopy: no,
        D0,
        CD0: None,
        n: None,
        beta: None,
        CDA_i: 0.0,
        reefing,
    };
    Sizing::new(&choice, m, g, 1.225, 7.0).unwrap()
}

/// Design `i` in both forms.
fn design(i: usize, rng: &mut Lcg) -> (descent::Design, reference::Design) {
    let (m, g) = (rng.between(50.0, 1000.0), 9.80665);
    let CDA_v = if i % 3 == 0 {
        0.0
    } else {
        rng.between(0.0, 1.0)
    };
    let h0 = rng.between(400.0, 2000.0);
    let v0 = [
        rng.between(-40.0, 100.0),
        rng.between(-30.0, 30.0),
        rng.between(-30.0, 5.0),
    ];
    let us76 = (i % 2 == 0).then(|| (rng.between(-300.0, 2000.0), rng.between(-20.0, 20.0)));
    let rho = rng.between(0.9, 1.3);
    let mut wind: Vec<[f64; 3]> = Vec::new();
    let mut h = rng.between(-200.0, 300.0);
    for _ in 0..(i % 5) {
        wind.push([h, rng.between(-15.0, 15.0), rng.between(-15.0, 15.0)]);
        h += rng.between(100.0, 900.0);
    }
    let drogue = (i % 3 != 1).then(|| {
        let D0 = Some(rng.between(1.0, 4.0));
        let (r, c) = canopy(rng, [1, 2, 3, 4, 6][i % 5], 0, D0);
        (r, c, rng.between(0.0, 2.0), rng.next() < 0.7)
    });
    let main_no = 1 + (i % 16) as i32;
    let main_D0 = (i % 4 == 3).then(|| rng.between(6.0, 20.0));
    let (main_r, main_c) = canopy(rng, main_no, i % 4, main_D0);
    let trigger = if i % 2 == 1 {
        reference::Trigger::Below(rng.between(0.3, 0.7) * h0)
    } else {
        reference::Trigger::After(rng.between(2.0, 12.0))
    };
    let lag = rng.between(0.0, 1.5);
    let physics = descent::Design {
        m,
        g,
        CDA_v,
        h0,
        v0,
        atmosphere: match us76 {
            Some((ground, dT)) => Atmosphere::us76(ground, dT).unwrap(),
            None => Atmosphere::constant("rho", rho).unwrap(),
        },
        wind: Wind::new(
            &wind
                .iter()
                .map(|l| Level {
                    h: l[0],
                    east: l[1],
                    north: l[2],
                })
                .collect::<Vec<_>>(),
        )
        .unwrap(),
        drogue: drogue.as_ref().map(|(r, c, t_ls, release)| Drogue {
            sizing: sizing(c.no, c.D0, *r, m, g),
            t_ls: *t_ls,
            release: *release,
        }),
        main: Main {
            sizing: sizing(main_no, main_D0, main_r, m, g),
            trigger: match trigger {
                reference::Trigger::Below(h) => descent::Trigger::Below(h),
                reference::Trigger::After(t) => descent::Trigger::After(t),
            },
            lag,
        },
    };
    let refd = reference::Design {
        m,
        g,
        CDA_v,
        h0,
        v0,
        us76,
        rho,
        wind,
        drogue: drogue.map(|(_, c, t_ls, release)| (c, t_ls, release)),
        main: main_c,
        trigger,
        lag,
    };
    (physics, refd)
}

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs().max(f64::MIN_POSITIVE)
}

/// The largest difference between two results of the reference, in the compared measures.
fn spread(a: &reference::Result, b: &reference::Result) -> f64 {
    let mut worst = rel(a.t_td, b.t_td);
    for c in 0..2 {
        for (p, q) in a.canopy[c].peaks.iter().zip(&b.canopy[c].peaks) {
            worst = worst.max(rel(p.0, q.0));
        }
    }
    worst
}

#[test]
fn random_descents_match_the_independent_reference() {
    let mut rng = Lcg(0x5eed_0046);
    for i in 0..24 {
        let (d, r) = design(i, &mut rng);
        let coarse = reference::descent(&r, 2e-3);
        let fine = reference::descent(&r, 1e-3);
        let error = spread(&coarse, &fine);
        assert!(
            error < 1e-10,
            "design {i}: the reference's own error {error:e}"
        );
        let got = Descent::new(&d, RTOL).unwrap_or_else(|e| panic!("design {i}: {e}"));
        let td = got.touchdown;
        assert!(
            rel(td.t, fine.t_td) < 1e-8,
            "design {i}: t_td {} vs {}",
            td.t,
            fine.t_td
        );
        let speed = |y: &[f64; 6]| (y[3] * y[3] + y[4] * y[4] + y[5] * y[5]).sqrt();
        let v_rel = rel(speed(&td.y), speed(&fine.y_td));
        assert!(v_rel < 1e-8, "design {i}: v_td {v_rel:e}");
        let dist = (fine.y_td[0].powi(2) + fine.y_td[1].powi(2) + d.h0 * d.h0).sqrt();
        let miss = (td.y[0] - fine.y_td[0]).hypot(td.y[1] - fine.y_td[1]);
        assert!(
            miss < 1e-8 * dist,
            "design {i}: landing point off by {miss} m"
        );
        for c in [DROGUE, MAIN] {
            let (run, want) = (&got.canopy[c], &fine.canopy[c]);
            assert_eq!(
                run.t_ls.is_some(),
                want.t_ls.is_some(),
                "design {i}, canopy {c}"
            );
            if let (Some(a), Some(b)) = (run.t_ls, want.t_ls) {
                assert!(
                    (a - b).abs() < 1e-8,
                    "design {i}, canopy {c}: t_ls {a} vs {b}"
                );
            }
            for (k, q) in want.peaks.iter().enumerate() {
                let p = run.peaks[k];
                let what = format!("design {i}, canopy {c}, stage {k}: {p:?} vs {q:?}");
                assert!(rel(p.0, q.0) < 1e-8, "{what}");
                assert!((p.1 - q.1).abs() < 1e-7, "{what}");
            }
        }
    }
}
