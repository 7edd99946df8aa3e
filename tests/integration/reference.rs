//! The physics core against the independent high-accuracy reference
//! (`parachute_validation::reference::rk4`: classical RK4 at a fixed step of t_f/2^14, global error
//! about 1e-13 here, run straight through t_f with no closed form, with its own peak and
//! steady searches by bisection). It shares no code with the core except the parameters.

use parachute::physics::{Inputs, Parachute, Trajectory, CANOPIES};
use parachute_validation::reference::rk4::Reference;

fn close(a: f64, b: f64, rel: f64) -> bool {
    (a - b).abs() <= rel * b.abs().max(1e-300)
}

fn check(inputs: Inputs) {
    let p = Parachute::new(&inputs).unwrap();
    let tr = Trajectory::new(p, 1e-12).unwrap();
    let r = Reference::new(&p, (4.0 * p.t_f).max(4.0));
    for t in [
        0.1 * p.t_f,
        0.5 * p.t_f,
        p.t_f,
        1.5 * p.t_f,
        3.0 * p.t_f,
        4.0,
    ] {
        let y = r.at(t);
        let s = tr.sample(t, &mut 0);
        // 1e-10: the accuracy asked of the core; the reference's own error is ~1e-13.
        let c = inputs.canopy;
        assert!(close(s.V, y[0], 1e-10), "{c} V({t}) {} vs {}", s.V, y[0]);
        assert!(close(s.x, y[1], 1e-10), "{c} x({t}) {} vs {}", s.x, y[1]);
    }
    let e = r.events_until(r.t_end());
    let shock = tr.opening_shock();
    // t_O: a maximum is flat, so its instant is known to ~sqrt(eps) of the peak's curvature;
    // 1e-6 relative is what both root-finders resolve. F_max itself is exact to 1e-10.
    assert!(
        close(shock.t_O, e.t_O, 1e-6),
        "t_O {} vs {}",
        shock.t_O,
        e.t_O
    );
    assert!(
        close(shock.F_max, e.F_max, 1e-10),
        "F_max {} vs {}",
        shock.F_max,
        e.F_max
    );
    assert!(
        close(tr.t_steady, e.t_steady, 1e-9),
        "t_steady {} vs {}",
        tr.t_steady,
        e.t_steady
    );
    assert!(close(tr.x_steady, e.x_steady, 1e-9));
}

#[test]
fn every_table_1_canopy_matches_rk4() {
    for c in &CANOPIES {
        check(Inputs {
            canopy: c.no,
            ..Inputs::default()
        });
    }
}

#[test]
fn heavy_slow_and_custom_cases_match_rk4() {
    let d = Inputs::default();
    check(Inputs { m: 1500.0, ..d });
    check(Inputs {
        V0: 50.0,
        canopy: 13,
        ..d
    });
    check(Inputs {
        beta: Some(6.0),
        canopy: 8,
        ..d
    });
    check(Inputs {
        CDA_i: 0.5,
        canopy: 4,
        ..d
    });
    check(Inputs {
        D0: Some(11.5),
        canopy: 9,
        m: 158.0,
        V0: 61.0,
        ..d
    });
}
