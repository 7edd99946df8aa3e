//! Analytic derivatives through the C ABI (in-process) against finite differences of the
//! FMU's own outputs, and the declared ModelStructure dependencies against the sparsity of
//! the Jacobian.
//!
//! Tolerances: central differences of step d have truncation error ~d²·f'''/6 and rounding
//! error ~eps·|f|/d; with d = 1e-5 (relative) both are below 1e-7 relative for these smooth
//! functions, so 1e-6 is asserted for first derivatives. Second differences (d = 1e-3 s) carry
//! ~d²·f''''/12, asserted at 1e-4 relative.

#![allow(non_snake_case)]

use crate::common::host::{api, Api, Fmu};
use parachute::fmi::vars::VarType;
use parachute::parachute_description::{lookup, vr, DEPENDENCIES, STATES};

fn close(a: f64, b: f64, rel: f64, abs: f64) -> bool {
    (a - b).abs() <= rel * b.abs().max(a.abs()) + abs
}

/// A Co-Simulation instance advanced to `t` in one step (steps never change the result).
fn cs_at<'a>(api: &'a Api, t: f64) -> Fmu<'a> {
    let mut f = Fmu::new(api);
    f.initialize(None);
    if t > 0.0 {
        assert_eq!(f.do_step(0.0, t), 0);
    }
    f
}

const OUTS: [u32; 3] = [vr::V, vr::x, vr::F_D];

#[test]
fn output_derivatives_match_differences_of_the_outputs() {
    let api = api("Parachute");
    let t_f = cs_at(&api, 0.0).get_real(vr::t_f);
    let val = |t: f64, r: u32| cs_at(&api, t).get_real(r);
    for t in [0.2 * t_f, 0.6 * t_f, t_f, 1.5 * t_f, 4.0] {
        let mut f = cs_at(&api, t);
        for r in OUTS {
            let (d1, d2) = (f.output_derivative(r, 1), f.output_derivative(r, 2));
            let (fd1, fd2) = if t == t_f {
                // at t_f the FMU gives the right-hand limits: one-sided differences
                let d = 1e-5;
                let (f0, f1, f2) = (val(t, r), val(t + d, r), val(t + 2.0 * d, r));
                let e = 1e-3;
                let g = [0.0, 1.0, 2.0, 3.0].map(|k| val(t + k * e, r));
                (
                    (-3.0 * f0 + 4.0 * f1 - f2) / (2.0 * d),
                    // second-order accurate one-sided second difference
                    (2.0 * g[0] - 5.0 * g[1] + 4.0 * g[2] - g[3]) / (e * e),
                )
            } else {
                let d = 1e-5;
                let e = 1e-3;
                (
                    (val(t + d, r) - val(t - d, r)) / (2.0 * d),
                    (val(t + e, r) - 2.0 * val(t, r) + val(t - e, r)) / (e * e),
                )
            };
            assert!(
                close(d1, fd1, 1e-6, 1e-9),
                "vr {r} t {t}: d/dt {d1} vs {fd1}"
            );
            assert!(
                close(d2, fd2, 1e-4, 1e-6),
                "vr {r} t {t}: d2/dt2 {d2} vs {fd2}"
            );
        }
    }
}

/// A Model Exchange instance (parameters m, V0) in continuous-time mode at (t, V, x).
fn me_at<'a>(api: &'a Api, m: f64, V0: f64, t: f64, x: [f64; 2]) -> Fmu<'a> {
    let mut f = Fmu::new_me(api);
    f.set_real(vr::m, m);
    f.set_real(vr::V0, V0);
    f.initialize(None);
    f.enter_continuous_time();
    f.set_point(t, x);
    f
}

/// Everything a partial derivative can be asked of, read at the current point.
const UNKNOWNS: [u32; 10] = [
    vr::V,
    vr::x,
    vr::F_D,
    vr::a,
    vr::CDA,
    vr::F_max,
    vr::a_max_g,
    vr::t_O,
    vr::der_V,
    vr::der_x,
];

#[test]
fn directional_derivatives_match_differences() {
    let api = api("Parachute");
    let (m, V0) = (100.0, 100.0);
    let t_f = cs_at(&api, 0.0).get_real(vr::t_f);
    for (t, V, x) in [
        (0.3 * t_f, 60.0, 20.0),
        (0.8 * t_f, 25.0, 50.0),
        (2.0, 12.0, 70.0),
    ] {
        let mut f = me_at(&api, m, V0, t, [V, x]);
        for known in [vr::V, vr::x, vr::m, vr::V0] {
            let base = match known {
                vr::V => V,
                vr::x => x,
                vr::m => m,
                _ => V0,
            };
            let d = 1e-5 * base;
            let at = |s: f64| {
                let mut g = match known {
                    vr::V => me_at(&api, m, V0, t, [V + s, x]),
                    vr::x => me_at(&api, m, V0, t, [V, x + s]),
                    vr::m => me_at(&api, m + s, V0, t, [V, x]),
                    _ => me_at(&api, m, V0 + s, t, [V, x]),
                };
                UNKNOWNS.map(|u| g.get_real(u))
            };
            let (hi, lo) = (at(d), at(-d));
            for (k, u) in UNKNOWNS.iter().enumerate() {
                let J = f.partial(*u, known);
                let fd = (hi[k] - lo[k]) / (2.0 * d);
                assert!(
                    close(J, fd, 1e-6, 1e-9),
                    "d{u}/d{known} at t {t}: {J} vs {fd}"
                );
            }
        }
        // the derivatives the importer integrates are the declared der(V), der(x)
        let dx = f.derivatives();
        assert_eq!(dx, [f.get_real(vr::der_V), f.get_real(vr::der_x)]);
    }
}

#[test]
fn declared_dependencies_are_the_sparsity_of_the_jacobian() {
    let api = api("Parachute");
    let t_f = cs_at(&api, 0.0).get_real(vr::t_f);
    // points early (F_D rising: F_max follows it), late in filling and after it
    let points = [
        (0.05 * t_f, 99.0, 4.0),
        (0.7 * t_f, 30.0, 45.0),
        (3.0, 11.0, 75.0),
    ];
    let states: Vec<u32> = STATES.iter().map(|s| s.0).collect();
    assert_eq!(DEPENDENCIES.len(), 14, "12 outputs and 2 derivatives");
    for (unknown, knowns, kinds) in DEPENDENCIES {
        if lookup(VarType::Real, *unknown).is_none() {
            assert!(
                knowns.is_empty(),
                "a non-Real unknown has no partial derivatives"
            );
            continue;
        }
        for &s in &states {
            let nonzero = points
                .iter()
                .filter(|(t, V, x)| {
                    me_at(&api, 100.0, 100.0, *t, [*V, *x]).partial(*unknown, s) != 0.0
                })
                .count();
            match knowns.iter().position(|k| *k == s) {
                Some(i) => {
                    assert!(nonzero > 0, "{unknown} is declared to depend on {s}");
                    if kinds[i] == "constant" {
                        for (t, V, x) in points {
                            let J = me_at(&api, 100.0, 100.0, t, [V, x]).partial(*unknown, s);
                            assert_eq!(J, 1.0, "{unknown} = {s} (constant factor 1)");
                        }
                    }
                }
                None => assert_eq!(nonzero, 0, "{unknown} is declared not to depend on {s}"),
            }
        }
    }
}
