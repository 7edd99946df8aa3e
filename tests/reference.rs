//! The physics core against an independent high-accuracy reference: classical RK4 at a fixed
//! step of t_f/2^14 (global error O(h^4), about 1e-14 here), run straight through t_f with no
//! closed form, with its own peak and steady searches by bisection. Shares no code with the
//! core except the parameter derivation.

use parachute::physics::{Inputs, Parachute, Trajectory, CANOPIES};

struct Rk4<'a> {
    p: &'a Parachute,
}

impl Rk4<'_> {
    fn f(&self, t: f64, v: f64) -> f64 {
        let p = self.p;
        let cda = if t < p.t_f {
            p.CDA_i + (p.CDA0 - p.CDA_i) * (t / p.t_f).powf(p.beta)
        } else {
            p.CDA0
        };
        p.g - 0.5 * p.rho * cda * v * v / p.m
    }

    fn step(&self, t: f64, y: [f64; 2], h: f64) -> [f64; 2] {
        let k1 = self.f(t, y[0]);
        let k2 = self.f(t + h / 2.0, y[0] + h / 2.0 * k1);
        let k3 = self.f(t + h / 2.0, y[0] + h / 2.0 * k2);
        let k4 = self.f(t + h, y[0] + h * k3);
        let v = y[0] + h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
        // x' = V: integrate with the same stages
        let x = y[1]
            + h / 6.0
                * (y[0]
                    + 2.0 * (y[0] + h / 2.0 * k1)
                    + 2.0 * (y[0] + h / 2.0 * k2)
                    + (y[0] + h * k3));
        [v, x]
    }

    /// Fixed steps of `h` from 0 (the grid has a node at t_f) until `t_end`.
    fn grid(&self, h: f64, t_end: f64) -> Vec<[f64; 2]> {
        let mut nodes = vec![[self.p.V0, 0.0]];
        let mut k = 0u64;
        while (k as f64) * h < t_end {
            let y = self.step(k as f64 * h, *nodes.last().unwrap(), h);
            nodes.push(y);
            k += 1;
        }
        nodes
    }
}

/// The reference solution: the grid plus one partial RK4 step to any time.
struct Reference<'a> {
    rk: Rk4<'a>,
    h: f64,
    nodes: Vec<[f64; 2]>,
}

impl Reference<'_> {
    fn at(&self, t: f64) -> [f64; 2] {
        let k = ((t / self.h).floor() as usize).min(self.nodes.len() - 1);
        let s = k as f64 * self.h;
        if t > s {
            self.rk.step(s, self.nodes[k], t - s)
        } else {
            self.nodes[k]
        }
    }
}

/// Bisection for a sign change of `f` from + (at `a`) to - (at `b`): 60 halvings.
fn bisect(f: impl Fn(f64) -> f64, mut a: f64, mut b: f64) -> f64 {
    for _ in 0..60 {
        let c = 0.5 * (a + b);
        if f(c) > 0.0 {
            a = c
        } else {
            b = c
        }
    }
    0.5 * (a + b)
}

fn close(a: f64, b: f64, rel: f64) -> bool {
    (a - b).abs() <= rel * b.abs().max(1e-300)
}

fn check(inputs: Inputs) {
    let p = Parachute::new(&inputs).unwrap();
    let tr = Trajectory::new(p, 1e-12).unwrap();
    let h = p.t_f / 16384.0;
    let t_end = (tr.t_steady * 1.5).max(4.0 * p.t_f).max(4.0) + h;
    let rk = Rk4 { p: &p };
    let nodes = rk.grid(h, t_end);
    let r = Reference { rk, h, nodes };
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
        // 1e-10: the accuracy asked of the core; RK4's own error here is ~1e-13.
        assert!(
            close(s.V, y[0], 1e-10),
            "{} V({t}) {} vs {}",
            inputs.canopy,
            s.V,
            y[0]
        );
        assert!(
            close(s.x, y[1], 1e-10),
            "{} x({t}) {} vs {}",
            inputs.canopy,
            s.x,
            y[1]
        );
    }
    // Opening shock: bisection on dF_D/dt by central differences of the reference.
    let fd = |t: f64| {
        let y = r.at(t);
        0.5 * p.rho * p.CDA(t) * y[0] * y[0]
    };
    let d = |t: f64| {
        let e = 1e-7 * p.t_f;
        fd(t + e) - fd(t - e)
    };
    let (a, b) = (1e-3 * p.t_f, p.t_f * (1.0 - 1e-6));
    if d(b) < 0.0 {
        let shock = tr.opening_shock();
        let t_ref = bisect(d, a, b);
        assert!(
            close(shock.t_O, t_ref, 1e-6),
            "t_O {} vs {t_ref}",
            shock.t_O
        );
        assert!(
            close(shock.F_max, fd(t_ref), 1e-10),
            "F_max {} vs {}",
            shock.F_max,
            fd(t_ref)
        );
    }
    // Steady instant: bisection on V - SF·V_t after t_f, by the reference alone.
    let g = |t: f64| r.at(t)[0] - p.SF * p.V_t;
    if g(p.t_f) > 0.0 {
        let t_ref = bisect(g, p.t_f, t_end);
        assert!(
            close(tr.t_steady, t_ref, 1e-9),
            "t_steady {} vs {t_ref}",
            tr.t_steady
        );
        assert!(close(tr.x_steady, r.at(t_ref)[1], 1e-9));
    }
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
