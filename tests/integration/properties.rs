//! Property-based tests of the scaling claims, over random canopies, masses and velocities.
//!
//! - Eq. 8 with Eq. 2: t_f ∝ sqrt(m) at fixed V0 and t_f ∝ 1/V0 at fixed m (to rounding).
//! - Similarity of Eq. 6: with V0' = k·V0, g' = k²·g and V_s' = k·V_s the sized diameter is
//!   unchanged (Eq. 8), t_f' = t_f/k, and u = V/V0 as a function of t/t_f is the same, so
//!   t_O' = t_O/k, F_max' = k²·F_max, x_steady' = x_steady and a_max_g' = a_max_g exactly.
//!   A wrong exponent (beta, the V² of the drag, sqrt in Eq. 8, V0 in Eq. 2) or a missing term
//!   (gravity, the ½ of the dynamic pressure) breaks it. Bound 1e-8: each side is integrated to
//!   rtol 1e-12 on grids of its own.
//! - The steady velocity is the design velocity V_s (Eq. 8 sizes the canopy for it).
#![allow(non_snake_case)] // the paper's nomenclature (V0, t_O, ...)

use parachute::physics::{Inputs, Parachute, Trajectory};
use proptest::prelude::*;

fn descent(i: &Inputs) -> Trajectory {
    Trajectory::new(Parachute::new(i).unwrap(), 1e-12).unwrap()
}

fn inputs() -> impl Strategy<Value = Inputs> {
    (1..=16i32, 5.0..2000.0f64, 30.0..200.0f64).prop_map(|(canopy, m, V0)| Inputs {
        canopy,
        m,
        V0,
        ..Inputs::default()
    })
}

fn close(a: f64, b: f64, rel: f64) -> bool {
    (a - b).abs() <= rel * b.abs()
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    #[test]
    fn filling_time_scales_as_sqrt_m_over_v0(i in inputs(), km in 0.1..10.0f64, kv in 0.5..2.0f64) {
        let a = Parachute::new(&i).unwrap();
        let b = Parachute::new(&Inputs { m: i.m * km, V0: i.V0 * kv, ..i }).unwrap();
        prop_assert!(close(b.t_f / a.t_f, km.sqrt() / kv, 1e-13));
    }

    #[test]
    fn similarity_of_eq_6(i in inputs(), k in 0.5..2.0f64) {
        let a = descent(&i);
        let b = descent(&Inputs { V0: k * i.V0, g: k * k * i.g, V_s: k * i.V_s, ..i });
        let (sa, sb) = (a.opening_shock(), b.opening_shock());
        prop_assert!(close(b.p.D0, a.p.D0, 1e-14));
        prop_assert!(close(b.p.t_f, a.p.t_f / k, 1e-14));
        prop_assert!(close(sb.F_max, k * k * sa.F_max, 1e-8), "{} {}", sb.F_max, k * k * sa.F_max);
        prop_assert!(close(sb.t_O, sa.t_O / k, 1e-6));
        prop_assert!(close(sb.a_max_g, sa.a_max_g, 1e-8));
        prop_assert!(close(b.x_steady, a.x_steady, 1e-8));
        prop_assert!(close(b.t_steady, a.t_steady / k, 1e-8));
        for tau in [0.1, 0.5, 0.9, 2.0] {
            let va = a.sample(tau * a.p.t_f, &mut 0).V / i.V0;
            let vb = b.sample(tau * b.p.t_f, &mut 0).V / (k * i.V0);
            prop_assert!(close(vb, va, 1e-8));
        }
    }

    #[test]
    fn the_steady_velocity_is_the_design_velocity(i in inputs()) {
        let a = descent(&i);
        prop_assert!(close(a.p.V_t, i.V_s, 1e-14));
        let v = a.sample(a.t_steady + 50.0 * a.p.V_t / a.p.g, &mut 0).V;
        prop_assert!(close(v, i.V_s, 1e-12));
    }
}
