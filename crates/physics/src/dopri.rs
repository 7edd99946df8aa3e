//! Dormand–Prince 5(4) explicit Runge–Kutta pair with step-size control (Hairer, Nørsett &
//! Wanner, *Solving ODEs I*, II.4–II.5), for `N` states: the two y = \[V, x\] of Eq. 6 (the
//! default), or the six of a descent in three dimensions.
//!
//! Output between accepted steps ("dense output") is produced by one more step of the
//! 5th-order method from the last accepted node to the requested time. That step is shorter
//! than the accepted one, so it is at least as accurate, and it never changes the grid of
//! accepted nodes: results do not depend on where they are sampled.

mod dop853;
pub use dop853::Dop853;

/// State vector [V, x]: velocity \[m/s\] and distance from line stretch \[m\].
pub type Y = [f64; 2];

/// A state vector of `N` components.
pub type State<const N: usize> = [f64; N];

const C2: f64 = 1.0 / 5.0;
const C3: f64 = 3.0 / 10.0;
const C4: f64 = 4.0 / 5.0;
const C5: f64 = 8.0 / 9.0;
const A21: f64 = 1.0 / 5.0;
const A31: f64 = 3.0 / 40.0;
const A32: f64 = 9.0 / 40.0;
const A41: f64 = 44.0 / 45.0;
const A42: f64 = -56.0 / 15.0;
const A43: f64 = 32.0 / 9.0;
const A51: f64 = 19372.0 / 6561.0;
const A52: f64 = -25360.0 / 2187.0;
const A53: f64 = 64448.0 / 6561.0;
const A54: f64 = -212.0 / 729.0;
const A61: f64 = 9017.0 / 3168.0;
const A62: f64 = -355.0 / 33.0;
const A63: f64 = 46732.0 / 5247.0;
const A64: f64 = 49.0 / 176.0;
const A65: f64 = -5103.0 / 18656.0;
const B1: f64 = 35.0 / 384.0;
const B3: f64 = 500.0 / 1113.0;
const B4: f64 = 125.0 / 192.0;
const B5: f64 = -2187.0 / 6784.0;
const B6: f64 = 11.0 / 84.0;
// E = b(5th order) - b(4th order)
const E1: f64 = 71.0 / 57600.0;
const E3: f64 = -71.0 / 16695.0;
const E4: f64 = 71.0 / 1920.0;
const E5: f64 = -17253.0 / 339200.0;
const E6: f64 = 22.0 / 525.0;
const E7: f64 = -1.0 / 40.0;

#[inline]
fn comb<const N: usize>(y: &State<N>, h: f64, terms: &[(f64, &State<N>)]) -> State<N> {
    let Some(((a_last, k_last), earlier)) = terms.split_last() else {
        return *y;
    };
    let mut out = *y;
    for (i, o) in out.iter_mut().enumerate() {
        let mut s = 0.0;
        for (a, k) in earlier {
            s += a * k[i];
        }
        *o = (*o + h * s) + (h * a_last) * k_last[i];
    }
    out
}

/// The 5th-order solution of one Dormand–Prince step of size `h` from (`t`, `y`), given the
/// slope `k1` = f(t, y) (the node's, so it is not evaluated again), and the stages k1..k6.
#[inline]
fn solution<const N: usize, F: Fn(f64, &State<N>) -> State<N>>(
    f: &F,
    t: f64,
    y: &State<N>,
    k1: &State<N>,
    h: f64,
) -> (State<N>, [State<N>; 6]) {
    let k1 = *k1;
    let k2 = f(t + C2 * h, &comb(y, h, &[(A21, &k1)]));
    let k3 = f(t + C3 * h, &comb(y, h, &[(A31, &k1), (A32, &k2)]));
    let k4 = f(
        t + C4 * h,
        &comb(y, h, &[(A41, &k1), (A42, &k2), (A43, &k3)]),
    );
    let k5 = f(
        t + C5 * h,
        &comb(y, h, &[(A51, &k1), (A52, &k2), (A53, &k3), (A54, &k4)]),
    );
    let k6 = f(
        t + h,
        &comb(
            y,
            h,
            &[(A61, &k1), (A62, &k2), (A63, &k3), (A64, &k4), (A65, &k5)],
        ),
    );
    let y5 = comb(
        y,
        h,
        &[(B1, &k1), (B3, &k3), (B4, &k4), (B5, &k5), (B6, &k6)],
    );
    (y5, [k1, k2, k3, k4, k5, k6])
}

/// One Dormand–Prince step of size `h` from (`t`, `y`) with slope `k1` = f(t, y): the
/// 5th-order solution, the difference to the embedded 4th-order one (the local error
/// estimate), and the slope at the new point (first same as last).
pub fn step<const N: usize, F: Fn(f64, &State<N>) -> State<N>>(
    f: &F,
    t: f64,
    y: &State<N>,
    k1: &State<N>,
    h: f64,
) -> (State<N>, State<N>, State<N>) {
    let (y5, [k1, _, k3, k4, k5, k6]) = solution(f, t, y, k1, h);
    let k7 = f(t + h, &y5);
    let mut err = [0.0; N];
    for (i, e) in err.iter_mut().enumerate() {
        *e = h * (E1 * k1[i] + E3 * k3[i] + E4 * k4[i] + E5 * k5[i] + E6 * k6[i] + E7 * k7[i]);
    }
    (y5, err, k7)
}

/// The step-size factor 0.9·err^(-1/5) of the standard controller (Hairer, Nørsett & Wanner
/// I, II.4, Eq. 4.13) from the squared error norm `err2` = err² >= 0, clamped to \[`lo`,
/// `hi`\].
///
/// The root err2^(-1/10) is an estimate from the bit pattern refined by two Newton steps
/// (within 1.5e-4 of the exact root): glibc's `pow`, and then the square root of the error
/// norm, sat on the step's critical path (they took 13 % and 5 % of building a descent), and
/// a step size needs no more digits (the nodes' accuracy does not depend on them: `cargo
/// xtask drift` measured the outputs move by 1e-14). Errors beyond those the clamp decides
/// are cut off, so the root sees normal numbers.
#[inline]
pub fn step_factor(err2: f64, lo: f64, hi: f64) -> f64 {
    // (with a margin of 2^(1/5) in the factor, so that the clamp decides at the ends)
    let x = err2.clamp(0.25 * (0.9 / hi).powi(10), 4.0 * (0.9 / lo).powi(10));
    // x^(-1/10) from its exponent: bits ≈ 2^52·(1023 + log2), so the root's bits are about
    // 2^52·1023·11/10 - bits(x)/10. That constant lowered by 54·2^42 halves the estimate's
    // worst error over the ten octaves its error repeats with, to 3.0 %.
    const SEED: i64 = (1.1 * 1023.0 * (1u64 << 52) as f64) as i64 - 54 * (1 << 42);
    let mut y = f64::from_bits((SEED - x.to_bits() as i64 / 10) as u64);
    for _ in 0..2 {
        // Newton on y^-10 = x: the relative error e becomes about -5.5e²
        let y2 = y * y;
        let y4 = y2 * y2;
        y *= (11.0 - (x * y2) * (y4 * y4)) * 0.1;
    }
    (0.9 * y).clamp(lo, hi)
}

/// An embedded explicit Runge–Kutta pair, as [`Stepper`] drives it.
pub trait Method {
    /// One attempted step of size `h` from (`t`, `y`) with slope `dy` = f(t, y): the new
    /// state, its slope, and the squared error norm under `tol` (the step is accepted at
    /// <= 1).
    fn attempt<const N: usize, F: Fn(f64, &State<N>) -> State<N>>(
        f: &F,
        t: f64,
        y: &State<N>,
        dy: &State<N>,
        h: f64,
        tol: &Tolerance<N>,
    ) -> (State<N>, State<N>, f64);

    /// The factor the next step size takes from the squared error norm `err2`, clamped to
    /// \[`lo`, `hi`\].
    fn factor(err2: f64, lo: f64, hi: f64) -> f64;

    /// The solution of a step of size `h` from (`t`, `y`) with slope `dy`: dense output.
    fn advance<const N: usize, F: Fn(f64, &State<N>) -> State<N>>(
        f: &F,
        t: f64,
        y: &State<N>,
        dy: &State<N>,
        h: f64,
    ) -> State<N>;
}

/// DOPRI5, the Dormand–Prince 5(4) pair of this module.
#[derive(Clone, Copy, Debug)]
pub struct Dopri5;

impl Method for Dopri5 {
    fn attempt<const N: usize, F: Fn(f64, &State<N>) -> State<N>>(
        f: &F,
        t: f64,
        y: &State<N>,
        dy: &State<N>,
        h: f64,
        tol: &Tolerance<N>,
    ) -> (State<N>, State<N>, f64) {
        let (y_new, e, dy_new) = step(f, t, y, dy, h);
        let mut sum = 0.0;
        for i in 0..N {
            let inv_sc = 1.0 / (tol.atol[i] + tol.rtol * y[i].abs().max(y_new[i].abs()));
            sum += (e[i] * inv_sc).powi(2);
        }
        // err² of II.4 (4.11), the mean of the squares: its root is taken by step_factor
        (y_new, dy_new, sum / N as f64)
    }

    fn factor(err2: f64, lo: f64, hi: f64) -> f64 {
        step_factor(err2, lo, hi)
    }

    /// The 5th-order solution: five evaluations of `f`.
    fn advance<const N: usize, F: Fn(f64, &State<N>) -> State<N>>(
        f: &F,
        t: f64,
        y: &State<N>,
        dy: &State<N>,
        h: f64,
    ) -> State<N> {
        solution(f, t, y, dy, h).0
    }
}

/// One accepted point of the solution.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Node<const N: usize = 2> {
    /// Time \[s\] (since line stretch for Eq. 6).
    pub t: f64,
    /// State at `t` (\[V, x\] for Eq. 6).
    pub y: State<N>,
    /// Slope f(t, y) there.
    pub dy: State<N>,
}

/// Accuracy requested from the integrator.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Tolerance<const N: usize = 2> {
    /// Relative tolerance per step.
    pub rtol: f64,
    /// Absolute tolerance per component.
    pub atol: State<N>,
}

/// Why an integration could not finish.
#[derive(Clone, Debug, PartialEq)]
pub enum SolverError {
    /// More accepted steps than the limit were needed.
    TooManySteps { t: f64, steps: usize },
    /// The step size fell below the resolution of `t`, or the solution stopped being finite.
    StepSizeUnderflow { t: f64 },
}

impl std::fmt::Display for SolverError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            SolverError::TooManySteps { t, steps } => write!(
                f,
                "the integrator needed more than {steps} steps (stopped at t = {t} s)"
            ),
            SolverError::StepSizeUnderflow { t } => write!(
                f,
                "the integrator's step size underflowed or the solution became non-finite at t = {t} s"
            ),
        }
    }
}

impl std::error::Error for SolverError {}

/// Integrates y' = f(t, y) from (`t0`, `y0`) to exactly `t_end` with adaptive DOPRI5 steps
/// and returns every accepted node, the first being (`t0`, `y0`) and the last exactly `t_end`.
pub fn integrate<const N: usize, F: Fn(f64, &State<N>) -> State<N>>(
    f: &F,
    t0: f64,
    y0: State<N>,
    t_end: f64,
    tol: &Tolerance<N>,
    max_steps: usize,
) -> Result<Vec<Node<N>>, SolverError> {
    integrate_with::<N, Dopri5, F>(f, t0, y0, t_end, tol, max_steps)
}

/// [`integrate`] with the method `M`.
pub fn integrate_with<const N: usize, M: Method, F: Fn(f64, &State<N>) -> State<N>>(
    f: &F,
    t0: f64,
    y0: State<N>,
    t_end: f64,
    tol: &Tolerance<N>,
    max_steps: usize,
) -> Result<Vec<Node<N>>, SolverError> {
    let mut stepper = Stepper::<N, M>::new(f, t0, y0, t_end);
    let mut nodes = vec![stepper.node()];
    while !stepper.done() {
        if nodes.len() > max_steps {
            return Err(SolverError::TooManySteps {
                t: stepper.t,
                steps: max_steps,
            });
        }
        nodes.extend(stepper.step(f, tol)?);
    }
    Ok(nodes)
}

/// The adaptive integration from a node towards `t_end`, one accepted step at a time, so
/// that a caller can stop it at an event between nodes (and start another from there).
#[derive(Clone, Copy, Debug)]
pub struct Stepper<const N: usize, M: Method = Dopri5> {
    t: f64,
    y: State<N>,
    dy: State<N>,
    t_end: f64,
    span: f64,
    /// The next step size to try.
    h: f64,
    rejected_last: bool,
    method: std::marker::PhantomData<M>,
}

impl<const N: usize, M: Method> Stepper<N, M> {
    /// From (`t0`, `y0`) to `t_end`.
    pub fn new<F: Fn(f64, &State<N>) -> State<N>>(
        f: &F,
        t0: f64,
        y0: State<N>,
        t_end: f64,
    ) -> Stepper<N, M> {
        let span = t_end - t0;
        Stepper {
            t: t0,
            y: y0,
            dy: f(t0, &y0),
            t_end,
            span,
            // A small first step; the controller grows it quickly. It must be small because
            // the right-hand side may be singular at t0 (beta < 1 gives an infinite
            // d(CDA)/dt).
            h: span * 1e-4,
            rejected_last: false,
            method: std::marker::PhantomData,
        }
    }

    /// The last accepted node (the start before the first step).
    pub fn node(&self) -> Node<N> {
        Node {
            t: self.t,
            y: self.y,
            dy: self.dy,
        }
    }

    /// Whether `t_end` is reached.
    pub fn done(&self) -> bool {
        self.t >= self.t_end
    }

    /// The next accepted node, or None once `t_end` is reached.
    pub fn step<F: Fn(f64, &State<N>) -> State<N>>(
        &mut self,
        f: &F,
        tol: &Tolerance<N>,
    ) -> Result<Option<Node<N>>, SolverError> {
        let (t, t_end) = (self.t, self.t_end);
        if t >= t_end {
            return Ok(None);
        }
        loop {
            let last = t + self.h >= t_end;
            if last {
                self.h = t_end - t;
            }
            let h = self.h;
            if h <= f64::EPSILON * t.abs().max(self.span) * 0.5 {
                return Err(SolverError::StepSizeUnderflow { t });
            }
            let (y_new, dy_new, err2) = M::attempt(f, t, &self.y, &self.dy, h, tol);
            if !err2.is_finite() || !y_new.iter().all(|v| v.is_finite()) {
                self.h *= 0.1;
                self.rejected_last = true;
                continue;
            }
            if err2 <= 1.0 {
                self.t = if last { t_end } else { t + h };
                self.y = y_new;
                self.dy = dy_new;
                let mut fac = M::factor(err2, 0.2, 5.0);
                if self.rejected_last {
                    fac = fac.min(1.0);
                }
                self.rejected_last = false;
                self.h *= fac;
                return Ok(Some(self.node()));
            }
            self.h *= M::factor(err2, 0.1, 0.9);
            self.rejected_last = true;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn step_factor_is_the_clamped_fifth_root() {
        // every error from 1e-300 to 1e300, 20 per decade
        for k in -6000..=6000 {
            let err = 10f64.powf(k as f64 / 20.0);
            for (lo, hi) in [(0.2, 5.0), (0.1, 0.9)] {
                let exact = (0.9 * err.powf(-0.2)).clamp(lo, hi);
                let got = step_factor(err * err, lo, hi);
                assert!(
                    (got / exact - 1.0).abs() < 1.5e-4,
                    "err {err:e}: {got} vs {exact}"
                );
            }
        }
        assert_eq!(step_factor(0.0, 0.2, 5.0), 5.0);
        assert_eq!(step_factor(f64::MAX, 0.1, 0.9), 0.1);
    }

    #[test]
    fn fifth_order_on_a_known_solution() {
        // y0' = -y0 (exp), y1' = cos t.
        let f = |t: f64, y: &Y| [-y[0], t.cos()];
        let exact = |h: f64| [(-h).exp(), h.sin()];
        let y0 = [1.0, 0.0];
        let (y1, _, _) = step(&f, 0.0, &y0, &f(0.0, &y0), 0.1);
        let (y2, _, _) = step(&f, 0.0, &y0, &f(0.0, &y0), 0.05);
        let e1 = (y1[0] - exact(0.1)[0]).abs();
        let e2 = (y2[0] - exact(0.05)[0]).abs();
        // local error is O(h^6): halving h divides it by about 64
        assert!(e1 / e2 > 40.0 && e1 / e2 < 90.0, "ratio {}", e1 / e2);
    }

    #[test]
    fn hits_the_end_exactly_and_meets_the_tolerance() {
        let f = |_t: f64, y: &Y| [-y[0], y[0]];
        let tol = Tolerance {
            rtol: 1e-12,
            atol: [1e-18, 1e-18],
        };
        let nodes = integrate(&f, 0.0, [1.0, 0.0], 0.7, &tol, 100_000).unwrap();
        let last = nodes.last().unwrap();
        assert_eq!(last.t, 0.7);
        let exact = (-0.7f64).exp();
        assert!((last.y[0] - exact).abs() < 1e-11 * exact);
        assert!((last.y[1] - (1.0 - exact)).abs() < 1e-11);
    }

    #[test]
    fn fifth_order_on_a_problem_that_depends_on_t_and_y() {
        // y' = t - y, y(0) = 1: y = t - 1 + 2 e^-t; the stages' times matter here
        let f = |t: f64, y: &Y| [t - y[0], 0.0];
        let exact = |h: f64| h - 1.0 + 2.0 * (-h).exp();
        let err = |h: f64| {
            let y0 = [1.0, 0.0];
            (step(&f, 0.0, &y0, &f(0.0, &y0), h).0[0] - exact(h)).abs()
        };
        // local error O(h^6): halving h divides it by about 64
        let ratio = err(0.1) / err(0.05);
        assert!(ratio > 40.0 && ratio < 90.0, "ratio {ratio}");
    }

    /// The times at which `integrate` evaluates f on y' = `rhs`, from (`t0`, `y0`) to `t_end`.
    fn calls(
        rhs: impl Fn(f64, &Y) -> Y,
        (t0, y0): (f64, Y),
        t_end: f64,
        tol: &Tolerance,
    ) -> (Result<Vec<Node>, SolverError>, Vec<f64>) {
        let times = std::cell::RefCell::new(Vec::new());
        let f = |t: f64, y: &Y| {
            times.borrow_mut().push(t);
            rhs(t, y)
        };
        let r = integrate(&f, t0, y0, t_end, tol, 100_000);
        (r, times.into_inner())
    }

    const TIGHT: Tolerance = Tolerance {
        rtol: 1e-10,
        atol: [1e-12, 1e-12],
    };

    #[test]
    fn the_first_step_is_a_ten_thousandth_of_the_span() {
        let (r, times) = calls(|_, y| [-y[0], 1.0], (2.0, [1.0, 0.0]), 2.7, &TIGHT);
        assert!(r.is_ok());
        // f at the start, then the first stage of the first step, at t0 + h/5
        assert_eq!(times[0], 2.0);
        let h = 0.7 * 1e-4;
        assert!((times[1] - (2.0 + h / 5.0)).abs() < 1e-15, "{}", times[1]);
    }

    #[test]
    fn max_steps_limits_the_accepted_steps() {
        let f = |_t: f64, y: &Y| [-y[0], y[0]];
        let run = |max| integrate(&f, 0.0, [1.0, 0.0], 3.0, &TIGHT, max);
        let n = run(100_000).unwrap().len() - 1;
        assert!(n > 2);
        assert_eq!(run(n).unwrap().len(), n + 1);
        assert!(matches!(
            run(n - 1),
            Err(SolverError::TooManySteps { steps, .. }) if steps == n - 1
        ));
    }

    #[test]
    fn a_non_finite_error_estimate_rejects_the_step_until_t_cannot_advance() {
        // V stays 0 with no absolute tolerance for it: every estimate is 0/0, so each try
        // is rejected and h shrinks tenfold, from 1e-4 of the span until t + h == t
        let tol = Tolerance {
            rtol: 1e-8,
            atol: [0.0, 1e-8],
        };
        let (t0, span) = (4.0, 0.5);
        let (r, times) = calls(|_, _| [0.0, 1.0], (t0, [0.0; 2]), t0 + span, &tol);
        assert_eq!(r, Err(SolverError::StepSizeUnderflow { t: t0 }));
        let (mut h, mut tries) = (span * 1e-4, 0);
        while t0 + h != t0 {
            h *= 0.1;
            tries += 1;
        }
        // f at the start, then six evaluations per try (five stages and the new slope)
        assert_eq!(times.len(), 1 + 6 * tries, "{tries} tries");
    }

    /// err of II.4 (4.11): the rms over the components of e / (atol + rtol max(|y|, |y_new|)).
    fn error_norm(e: &Y, y: &Y, y_new: &Y, tol: &Tolerance) -> f64 {
        let sum: f64 = (0..2)
            .map(|i| {
                let sc = tol.atol[i] + tol.rtol * y[i].abs().max(y_new[i].abs());
                (e[i] / sc).powi(2)
            })
            .sum();
        (sum / 2.0).sqrt()
    }

    /// Step sizes equal as read off times t <= 5 (each rounded to half an ulp, 4.4e-16):
    /// to 4 ulp of 1, and a relative 1.5e-4 for the prediction: step_factor's root is
    /// within 1.5e-4 (its test), which covers the prediction's own 1e-10 (its err is a sum of
    /// stages that cancels to about 1e-4 of their size, so that a relative 1e-15 change of
    /// h moves it by up to about 1e-11).
    fn same_step(h: f64, predicted: f64) -> bool {
        (h - predicted).abs() <= 4.0 * f64::EPSILON + 1.5e-4 * h
    }

    #[test]
    fn a_rejected_step_is_retried_with_the_controllers_smaller_step() {
        // a jump of f at t = 0.5: the steps across it are rejected, each retried with
        // h · clamp(0.9 err^(-1/5), 0.1, 0.9)
        let rhs = |t: f64, _: &Y| [if t < 0.5 { 0.0 } else { 1.0 }, 1.0];
        let (r, times) = calls(rhs, (0.0, [1.0, 0.0]), 1.0, &TIGHT);
        let nodes = r.unwrap();
        // each try evaluates f at t + h/5, 3h/10, 4h/5, 8h/9, h and h: (t, h) from the first
        // and the fifth
        let tries: Vec<(f64, f64)> = times[1..]
            .chunks(6)
            .map(|c| {
                let h = (c[4] - c[0]) / 0.8;
                (c[4] - h, h)
            })
            .collect();
        let mut rejected = 0;
        for w in tries.windows(2) {
            let ((t, h), (t_next, h_next)) = (w[0], w[1]);
            if (t_next - t).abs() > 1e-12 {
                continue; // accepted
            }
            rejected += 1;
            let node = nodes.iter().find(|n| (n.t - t).abs() <= 1e-12).unwrap();
            let (y_new, e, _) = step(&rhs, node.t, &node.y, &node.dy, h);
            let fac = (0.9 * error_norm(&e, &node.y, &y_new, &TIGHT).powf(-0.2)).clamp(0.1, 0.9);
            assert!(
                same_step(h_next, h * fac),
                "at t = {t}: {h_next} against {}",
                h * fac
            );
        }
        assert!(rejected > 0);
    }

    #[test]
    fn the_step_size_follows_the_controller_of_hairer_norsett_wanner() {
        // II.4 (4.11)-(4.13): err = rms(e / (atol + rtol max(|y|, |y_new|))), h_new = h ·
        // clamp(0.9 err^(-1/5), 0.2, 5) after an accepted step
        let f = |_t: f64, y: &Y| [-y[0], 2.0 * y[0]];
        let tol = Tolerance {
            rtol: 1e-7,
            atol: [1e-9, 1e-3],
        };
        let nodes = integrate(&f, 0.0, [1.0, 0.0], 5.0, &tol, 100_000).unwrap();
        assert!(nodes.len() > 10);
        for w in nodes.windows(3).take(nodes.len() - 3) {
            let (a, b, c) = (w[0], w[1], w[2]);
            let h = b.t - a.t;
            let (y_new, e, _) = step(&f, a.t, &a.y, &a.dy, h);
            let fac = (0.9 * error_norm(&e, &a.y, &y_new, &tol).powf(-0.2)).clamp(0.2, 5.0);
            let h_next = c.t - b.t;
            assert!(
                same_step(h_next, h * fac),
                "at t = {}: {h_next} against {}",
                b.t,
                h * fac
            );
        }
    }
}
