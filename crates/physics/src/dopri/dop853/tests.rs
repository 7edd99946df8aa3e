use super::super::{integrate_with, Node, Tolerance, Y};
use super::*;

/// y0' = -y0 (e^-t), y1' = t - y1 (t - 1 + 2e^-t from 1): a step of size h from t = 0.
fn one_step(h: f64) -> (Y, Y, f64) {
    let f = |t: f64, y: &Y| [-y[0], t - y[1]];
    let y0 = [1.0, 1.0];
    let tol = Tolerance {
        rtol: 1e-12,
        atol: [1e-12; 2],
    };
    let (y, dy, err2) = Dop853::attempt(&f, 0.0, &y0, &f(0.0, &y0), h, &tol);
    assert_eq!(dy, f(h, &y), "the slope at the new point");
    assert_eq!(y, Dop853::advance(&f, 0.0, &y0, &f(0.0, &y0), h));
    (y, [(-h).exp(), h - 1.0 + 2.0 * (-h).exp()], err2)
}

#[test]
fn eighth_order_local_error() {
    // the local error is O(h^9): halving h divides it by about 2^9 = 512
    let err = |h: f64| {
        let (y, exact, _) = one_step(h);
        [(y[0] - exact[0]).abs(), (y[1] - exact[1]).abs()]
    };
    let (e1, e2) = (err(0.4), err(0.2));
    for c in 0..2 {
        let ratio = e1[c] / e2[c];
        assert!(
            ratio > 400.0 && ratio < 620.0,
            "component {c}: ratio {ratio}"
        );
    }
}

#[test]
fn the_error_estimate_falls_at_its_order() {
    // |h|·e5²/sqrt(e5² + 0.01·e3²): e5 = O(h^6) and e3 = O(h^4) give err = O(h^8) while
    // the 3rd-order term dominates the denominator; err² then falls by 2^16 for half h
    let (_, _, a) = one_step(0.4);
    let (_, _, b) = one_step(0.2);
    let ratio = a / b;
    assert!(
        ratio > 2f64.powi(15) && ratio < 2f64.powi(17),
        "ratio {ratio:e}"
    );
}

#[test]
fn the_factor_is_the_clamped_eighth_root() {
    for err in [1e-9, 1e-3, 0.3, 1.0, 2.0, 40.0, 1e6] {
        let exact = (0.9 * f64::powf(err, -1.0 / 8.0)).clamp(0.2, 5.0);
        let got = Dop853::factor(err * err, 0.2, 5.0);
        assert!(
            (got / exact - 1.0).abs() < 1e-14,
            "err {err}: {got} vs {exact}"
        );
    }
    assert_eq!(Dop853::factor(0.0, 0.2, 5.0), 5.0);
    assert_eq!(Dop853::factor(1e300, 0.1, 0.9), 0.1);
}

#[test]
fn meets_the_tolerance_in_few_steps() {
    // y'' = -y as a system, over two periods: the global error stays near the tolerance,
    // with steps a few times fewer than DOPRI5's on the same problem
    let f = |_t: f64, y: &Y| [y[1], -y[0]];
    let t_end = 4.0 * std::f64::consts::PI;
    let run = |rtol: f64, eight: bool| -> Vec<Node<2>> {
        let tol = Tolerance {
            rtol,
            atol: [rtol; 2],
        };
        if eight {
            integrate_with::<2, Dop853, _>(&f, 0.0, [0.0, 1.0], t_end, &tol, 100_000).unwrap()
        } else {
            integrate_with::<2, super::super::Dopri5, _>(&f, 0.0, [0.0, 1.0], t_end, &tol, 100_000)
                .unwrap()
        }
    };
    for rtol in [1e-8, 1e-11] {
        let nodes = run(rtol, true);
        let last = nodes.last().unwrap();
        assert_eq!(last.t, t_end);
        let err = (last.y[0] - t_end.sin())
            .abs()
            .max((last.y[1] - t_end.cos()).abs());
        assert!(err < 100.0 * rtol, "rtol {rtol}: error {err:e}");
        let five = run(rtol, false).len();
        assert!(
            nodes.len() * 3 < five,
            "rtol {rtol}: {} steps against DOPRI5's {five}",
            nodes.len()
        );
    }
}

#[test]
fn a_step_with_no_error_at_all_is_accepted_at_the_largest_growth() {
    // y' = 0: every stage is 0, both estimates are 0 and so is the error
    let f = |_t: f64, _y: &Y| [0.0, 0.0];
    let tol = Tolerance {
        rtol: 1e-12,
        atol: [1e-12; 2],
    };
    let (y, _, err2) = Dop853::attempt(&f, 0.0, &[1.0, 2.0], &[0.0, 0.0], 0.5, &tol);
    assert_eq!((y, err2), ([1.0, 2.0], 0.0));
    let nodes = integrate_with::<2, Dop853, _>(&f, 0.0, [1.0, 2.0], 1.0, &tol, 100).unwrap();
    // from the first step of 1e-4 of the span, five times larger each step, to the end
    let h: Vec<f64> = nodes.windows(2).map(|w| w[1].t - w[0].t).collect();
    assert_eq!(h.len(), 7, "{h:?}");
    for w in h.windows(2).take(5) {
        assert!((w[1] / w[0] - 5.0).abs() < 1e-9, "{h:?}");
    }
}

#[test]
fn the_error_norm_is_a_scaled_root_mean_square() {
    // II.10's norm is homogeneous: err² falls as 1/λ² when every tolerance grows by λ; it
    // does not change when a linear problem's state and absolute tolerances grow together,
    // nor when a component is repeated (the mean over components). Powers of two keep every
    // product exact, so the equalities hold to the last bits.
    let f1 = |_t: f64, y: &[f64; 1]| [-y[0]];
    let f2 = |_t: f64, y: &[f64; 2]| [-y[0], -y[1]];
    let h = 0.3;
    let err2_1 = |y0: f64, atol: f64, rtol: f64| {
        let tol = Tolerance { rtol, atol: [atol] };
        Dop853::attempt(&f1, 0.0, &[y0], &[-y0], h, &tol).2
    };
    let base = err2_1(1.0, 1.0, 0.0);
    assert!(base > 0.0);
    for lambda in [2f64.powi(-10), 16.0, 2f64.powi(13)] {
        let scaled = err2_1(1.0, lambda, 0.0);
        assert!(
            (scaled * lambda * lambda / base - 1.0).abs() < 1e-14,
            "lambda {lambda}"
        );
    }
    let mixed = err2_1(1.0, 1e-9, 1e-6);
    for mu in [2f64.powi(-14), 2f64.powi(20)] {
        let got = err2_1(mu, 1e-9 * mu, 1e-6);
        assert!(
            (got / mixed - 1.0).abs() < 1e-14,
            "mu {mu}: {got:e} vs {mixed:e}"
        );
    }
    let tol2 = Tolerance {
        rtol: 1e-6,
        atol: [1e-9; 2],
    };
    let twice = Dop853::attempt(&f2, 0.0, &[1.0, 1.0], &[-1.0, -1.0], h, &tol2).2;
    assert!(
        (twice / mixed - 1.0).abs() < 1e-14,
        "{twice:e} vs {mixed:e}"
    );
}
