//! The paper's method (section III): "an explicit solution" of Eq. 6 at a fixed time step of
//! 0.01, 0.001 or 0.0001 s, stopped when V reaches SF·V_t. The paper does not name its
//! scheme; this is the plainest explicit one, forward Euler, with the events read off the
//! steps: F_max is the largest F_D at a step, t_O that step's time, and the steady instant the
//! first step (at or after t_f) that meets the criterion. The grid t_k = k·dt does not hit t_f.
//!
//! It exists as a baseline for benchmarks and reports, so it is written as plainly as the
//! paper describes it, not tuned.

use super::{dV_dt, is_steady, Events, Params};
use parachute_physics::Parachute;

/// The result of one fixed-step run.
#[allow(non_snake_case)]
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FixedStepRun {
    /// Events sampled at the steps.
    pub events: Events,
    /// Velocity \[m/s\] at the last step.
    pub V: f64,
    /// Distance \[m\] at the last step.
    pub x: f64,
    /// Time of the last step \[s\].
    pub t: f64,
    /// Steps taken.
    pub steps: u64,
}

/// Forward Euler on Eq. 6 with step `dt` \[s\] from line stretch until `t_end` \[s\] (or until
/// the steady instant, if `stop_at_steady`).
pub fn run(p: &Parachute, dt: f64, t_end: f64, stop_at_steady: bool) -> FixedStepRun {
    run_observed(p, dt, t_end, stop_at_steady, |_, _, _| {})
}

/// [`run`], calling `observe(t, V, x)` with the state after every step.
#[allow(non_snake_case)]
pub fn run_observed(
    p: &Parachute,
    dt: f64,
    t_end: f64,
    stop_at_steady: bool,
    mut observe: impl FnMut(f64, f64, f64),
) -> FixedStepRun {
    let q = Params::from(p);
    let (mut V, mut x) = (p.V0, 0.0);
    let mut F_max = f64::NEG_INFINITY;
    let mut t_O = 0.0;
    let (mut t_steady, mut x_steady) = (f64::NAN, f64::NAN);
    let mut k = 0u64;
    loop {
        let t = k as f64 * dt;
        let a = dV_dt(&q, t, V);
        let F_D = p.m * (p.g - a);
        if F_D > F_max {
            F_max = F_D;
            t_O = t;
        }
        if t_steady.is_nan() && t >= p.t_f && is_steady(&q, V) {
            t_steady = t;
            x_steady = x;
            if stop_at_steady {
                break;
            }
        }
        if t >= t_end {
            break;
        }
        x += dt * V;
        V += dt * a;
        k += 1;
        observe(k as f64 * dt, V, x);
    }
    FixedStepRun {
        events: Events {
            F_max,
            t_O,
            a_max_g: F_max / (p.m * p.g) - 1.0,
            t_steady,
            x_steady,
        },
        V,
        x,
        t: k as f64 * dt,
        steps: k,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::reference::rk4::Reference;
    use parachute_physics::Inputs;

    /// Forward Euler converges at first order: the least-squares slope of log(error) against
    /// log(dt) over dt = 1e-3 ... 6.25e-5 (five halvings) is 1 to within 0.1 for F_max and
    /// x_steady. A single halving is not enough: x_steady is read at the first step past the
    /// steady instant, whose offset from it varies with dt and bends a two-point order by up
    /// to 0.3.
    #[test]
    fn converges_at_first_order_to_the_reference() {
        let p = Parachute::new(&Inputs::default()).unwrap();
        let r = Reference::new(&p, 0.0).events_until(f64::INFINITY);
        let dts: Vec<f64> = (0..5).map(|k| 1e-3 / f64::from(1 << k)).collect();
        let errs: Vec<(f64, f64)> = dts
            .iter()
            .map(|&dt| {
                let e = run(&p, dt, 100.0, true).events;
                ((e.x_steady - r.x_steady).abs(), (e.F_max - r.F_max).abs())
            })
            .collect();
        let slope = |ys: Vec<f64>| {
            let xs: Vec<f64> = dts.iter().map(|d| d.ln()).collect();
            let ys: Vec<f64> = ys.iter().map(|y| y.ln()).collect();
            let n = xs.len() as f64;
            let (mx, my) = (xs.iter().sum::<f64>() / n, ys.iter().sum::<f64>() / n);
            let sxy: f64 = xs.iter().zip(&ys).map(|(x, y)| (x - mx) * (y - my)).sum();
            let sxx: f64 = xs.iter().map(|x| (x - mx) * (x - mx)).sum();
            sxy / sxx
        };
        for (what, order) in [
            ("x_steady", slope(errs.iter().map(|e| e.0).collect())),
            ("F_max", slope(errs.iter().map(|e| e.1).collect())),
        ] {
            assert!((order - 1.0).abs() < 0.1, "{what}: observed order {order}");
        }
    }
}
