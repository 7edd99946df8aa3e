//! Reefed designs in the physics core against the independent staged reference
//! (`parachute_validation::reference::staged`: its own staged law, RK4 on a fixed grid per
//! piece with every stage start and fill end a node, its own peak and steady searches). They
//! share only the parameters.
//!
//! Random designs: every Table 1 canopy, 1 to 3 reefed stages, reefed fill constants and
//! exponents of their own or the canopy's, cut times that skip stages (a cut before the
//! stage has filled). Tolerances as in reference.rs: the reference's error is about 1e-13,
//! the core integrates at rtol 1e-12, so states and peak forces agree to 1e-9; a peak's
//! instant is known to about sqrt(1e-13) of its curvature by either search: 1e-6.

use parachute::physics::reefing::{Overshoot, ReefInput, Reefing};
use parachute::physics::{Inputs, Parachute, Trajectory};
use parachute_validation::reference::staged::{ReefStage, StagedReference};
use parachute_validation::reference::Params;

use crate::common::rng::Lcg;

/// Design `i`: canopy 1 + i mod 16, 1 + i mod 3 reefed stages.
fn design(i: usize, rng: &mut Lcg) -> Inputs {
    let base = Inputs {
        canopy: 1 + (i % 16) as i32,
        m: rng.between(50.0, 800.0),
        V0: rng.between(50.0, 150.0),
        ..Inputs::default()
    };
    let t_f = Parachute::new(&base).unwrap().t_f;
    let K = 1 + i % 3;
    let mut reefing = Reefing {
        stages: K as i32,
        ..Reefing::default()
    };
    let (mut ratio, mut time) = (0.0, 0.0);
    for k in 0..K {
        ratio += rng.between(0.03, 0.9 / K as f64);
        // cut after 0.05 to 3 filling times of the full canopy: short ones skip the stage
        time += rng.between(0.05, 3.0) * t_f;
        let n = (rng.next() < 0.5).then(|| rng.between(1.0, 12.0));
        let beta = match (rng.next() * 5.0) as u32 {
            0 => Some(0.5),
            1 => Some(1.0),
            2 => Some(2.5),
            _ => None,
        };
        reefing.reef[k] = ReefInput {
            ratio,
            time,
            n,
            beta,
            over: Overshoot::NONE,
        };
    }
    Inputs { reefing, ..base }
}

fn close(a: f64, b: f64, rel: f64, scale: f64) -> bool {
    (a - b).abs() <= rel * b.abs().max(scale)
}

/// The reference for `inputs`: the design as the user states it, the canopy's values taken
/// from the core's parameters (the unreefed law is checked independently in reference.rs).
fn reference(inputs: &Inputs, p: &Parachute, t_end: f64) -> StagedReference {
    let r = &inputs.reefing;
    let reef: Vec<ReefStage> = r.reef[..r.stages as usize]
        .iter()
        .map(|s| ReefStage {
            ratio: s.ratio,
            time: s.time,
            n: s.n,
            beta: s.beta,
        })
        .collect();
    StagedReference::new(&Params::from(p), &reef, t_end)
}

/// States, drag area, stage and every stage's running peak at `t`.
fn check_at(tr: &Trajectory, r: &StagedReference, t: f64, what: &str) {
    let s = tr.sample(t, &mut 0);
    let y = r.at(t);
    let p = &tr.p;
    assert!(
        close(s.V, y[0], 1e-9, 0.0),
        "{what} V({t}) {} vs {}",
        s.V,
        y[0]
    );
    assert!(
        close(s.x, y[1], 1e-9, p.D0),
        "{what} x({t}) {} vs {}",
        s.x,
        y[1]
    );
    // the first stage's law is a closed form of t (a few ulp); a later stage's depends on
    // V(t_k) through t_f,k = n_k·D0/V(t_k): beta_k (< 3) times V's error (< 1e-11 at rtol
    // 1e-12 over a few stages) bounds it by 1e-10
    let rel = if r.stage_at(t) == 0 { 1e-12 } else { 1e-10 };
    let cda = r.cda(t);
    assert!(
        close(s.CDA, cda, rel, 0.0),
        "{what} CDA({t}) {} vs {cda}",
        s.CDA
    );
    assert_eq!(tr.stage_number(t), r.stage_at(t) + 1, "{what} stage at {t}");
    for k in 0..4 {
        let (got, want) = (tr.stage_shock(k, &s), r.stage_peak(k, t));
        assert_eq!(got.is_some(), want.is_some(), "{what} stage {k} at {t}");
        let (Some(got), Some(want)) = (got, want) else {
            continue;
        };
        let tag = format!("{what} stage {k} at {t}");
        assert!(
            close(got.F_max, want.F_max, 1e-9, 0.0),
            "{tag}: {got:?} {want:?}"
        );
        assert!(
            close(got.t_O, want.t_O, 1e-6, p.t_f),
            "{tag}: {got:?} {want:?}"
        );
    }
    // the whole opening's peak is the largest stage's (the first such stage on a tie)
    let want = (0..4)
        .filter_map(|k| r.stage_peak(k, t))
        .fold(None, |best: Option<(f64, f64)>, pk| match best {
            Some(b) if b.0 >= pk.F_max => Some(b),
            _ => Some((pk.F_max, pk.t_O)),
        })
        .unwrap();
    let got = tr.shock(&s);
    assert!(
        close(got.F_max, want.0, 1e-9, 0.0) && close(got.t_O, want.1, 1e-6, p.t_f),
        "{what} F_max at {t}: {got:?} vs {want:?}"
    );
}

#[test]
fn random_reefed_designs_match_the_staged_reference() {
    let mut rng = Lcg(0x5eed_2026);
    let mut skipped = 0;
    for i in 0..48 {
        let inputs = design(i, &mut rng);
        let p = Parachute::new(&inputs).unwrap();
        let tr = Trajectory::new(p, 1e-12).unwrap();
        let t_end = 1.5 * tr.t_filled() + 1.0;
        let r = reference(&inputs, &p, t_end);
        let what = format!("design {i} {:?}", inputs.reefing);
        let stages = tr.stages();
        skipped += stages.iter().filter(|s| !s.law.fills()).count();
        assert!(
            close(tr.t_filled(), r.t_filled(), 1e-9, 0.0),
            "{what} t_filled"
        );
        let mut ts: Vec<f64> = (0..=40).map(|j| t_end * j as f64 / 40.0).collect();
        for te in r.event_times() {
            ts.extend([te, te * (1.0 + 1e-9), te * (1.0 - 1e-9)]);
        }
        for t in ts {
            check_at(&tr, &r, t, &what);
        }
        let (t_s, x_s) = r.steady().expect("the reference reaches steady");
        assert!(close(tr.t_steady, t_s, 1e-9, 0.0), "{what} t_steady");
        assert!(close(tr.x_steady, x_s, 1e-9, 0.0), "{what} x_steady");
    }
    // the designs exercise stages cut before they fill
    assert!(skipped >= 8, "{skipped} skipped stages");
}
