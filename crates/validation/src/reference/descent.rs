//! The independent reference for the descent model: the same physics written out again here
//! (a point mass in a ground frame, gravity, the vehicle's and each canopy's drag
//! -½·ρ(h)·(CDA)·|u|·u with u = v - w(h); the U.S. Standard Atmosphere 1976 from its own
//! table and constants; the wind profile; each canopy's stages with over-inflation; the
//! triggers, the drogue's release, touchdown), integrated by classical RK4 with a fixed
//! step. Every time event is a grid node; every altitude the path crosses (touchdown, the
//! trigger altitude, each wind level and layer base) ends a step exactly, found by
//! bisection on the RK4 step's length; each peak of F_D by bisection on this module's own
//! dF_D/dt. It shares no code with [`parachute_physics`] (the canopy's Table 1 values come
//! from this crate's own reading of data/canopies.csv).

use std::f64::consts::PI;

/// One reefed stage as the user states it (`None`: the canopy's n or beta).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Stage {
    pub ratio: f64,
    /// The cut that ends it \[s\] after line stretch.
    pub time: f64,
    pub n: Option<f64>,
    pub beta: Option<f64>,
    /// Over-inflation factor and return time (1, 0: none).
    pub Cx: f64,
    pub t_x: f64,
}

/// A canopy as the user states it.
#[derive(Clone, Debug, PartialEq)]
pub struct Canopy {
    /// Table 1's number.
    pub no: i32,
    /// Given D0 \[m\], or sized by Eq. 8 at (rho_s, V_s).
    pub D0: Option<f64>,
    pub rho_s: f64,
    pub V_s: f64,
    pub CDA_i: f64,
    pub reef: Vec<Stage>,
    /// The full canopy's over-inflation.
    pub Cx: f64,
    pub t_x: f64,
}

/// When the main is triggered.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Trigger {
    After(f64),
    Below(f64),
}

/// A descent as the user states it.
#[derive(Clone, Debug, PartialEq)]
pub struct Design {
    pub m: f64,
    pub g: f64,
    pub CDA_v: f64,
    pub h0: f64,
    pub v0: [f64; 3],
    /// None: constant density `rho`; Some((h_ground, dT)): the standard.
    pub us76: Option<(f64, f64)>,
    pub rho: f64,
    /// (h, east, north) levels.
    pub wind: Vec<[f64; 3]>,
    /// The drogue, its line stretch \[s\] after release, whether it is cut away at the
    /// main's line stretch.
    pub drogue: Option<(Canopy, f64, bool)>,
    pub main: Canopy,
    pub trigger: Trigger,
    pub lag: f64,
}

/// One canopy's result.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct CanopyResult {
    /// Line stretch \[s\].
    pub t_ls: Option<f64>,
    /// Each started stage's peak drag force \[N\] and its instant \[s\] since line stretch.
    pub peaks: Vec<(f64, f64)>,
}

/// The reference's result.
#[derive(Clone, Debug, PartialEq)]
pub struct Result {
    /// Touchdown \[s\] and the state there (x, y, h, v_x, v_y, v_z).
    pub t_td: f64,
    pub y_td: [f64; 6],
    pub canopy: [CanopyResult; 2],
}

type Y = [f64; 6];

/// The standard's layers: geopotential base \[m\], lapse rate \[K/m\] (its Table 4).
const LAYERS: [(f64, f64); 7] = [
    (0.0, -6.5e-3),
    (11e3, 0.0),
    (20e3, 1e-3),
    (32e3, 2.8e-3),
    (47e3, 0.0),
    (51e3, -2.8e-3),
    (71e3, -2e-3),
];
const R_EARTH: f64 = 6_356_766.0;

/// The air: constant, or the standard with each base's (H_b, L_b, T_b, p_b).
struct Air {
    rho: f64,
    std: Option<(f64, f64, Vec<[f64; 4]>)>,
}

impl Air {
    fn new(d: &Design) -> Air {
        let std = d.us76.map(|(ground, dT)| {
            let gmr = 9.80665 * 0.0289644 / 8.31432;
            let mut b = vec![[0.0, LAYERS[0].1, 288.15, 101_325.0]];
            for &(H, L) in &LAYERS[1..] {
                let [H0, L0, T0, p0] = b[b.len() - 1];
                let T = T0 + L0 * (H - H0);
                let p = if L0 == 0.0 {
                    p0 * (-gmr * (H - H0) / T0).exp()
                } else {
                    p0 * (T0 / T).powf(gmr / L0)
                };
                b.push([H, L, T, p]);
            }
            (ground, dT, b)
        });
        Air { rho: d.rho, std }
    }

    /// ρ(h) \[kg/m3\].
    fn rho(&self, h: f64) -> f64 {
        let Some((ground, dT, b)) = &self.std else {
            return self.rho;
        };
        let z = ground + h;
        let H = R_EARTH * z / (R_EARTH + z);
        let [H0, L, T0, p0] = *b.iter().rev().find(|l| l[0] <= H).unwrap_or(&b[0]);
        let T = T0 + L * (H - H0);
        let gmr = 9.80665 * 0.0289644 / 8.31432;
        let p = if L == 0.0 {
            p0 * (-gmr * (H - H0) / T0).exp()
        } else {
            p0 * (T0 / T).powf(gmr / L)
        };
        p * 0.0289644 / (8.31432 * (T + dT))
    }

    /// The layer bases as altitudes above the ground.
    fn bases(&self) -> Vec<f64> {
        match &self.std {
            Some((ground, _, _)) => LAYERS[1..]
                .iter()
                .map(|&(H, _)| R_EARTH * H / (R_EARTH - H) - ground)
                .collect(),
            None => Vec::new(),
        }
    }
}

/// The wind (east, north) at `h`: linear between levels, constant outside.
fn wind(levels: &[[f64; 3]], h: f64) -> [f64; 2] {
    let (Some(first), Some(last)) = (levels.first(), levels.last()) else {
        return [0.0; 2];
    };
    if h <= first[0] {
        return [first[1], first[2]];
    }
    if h >= last[0] {
        return [last[1], last[2]];
    }
    let i = levels
        .iter()
        .position(|l| l[0] > h)
        .unwrap_or(levels.len() - 1);
    let (a, b) = (levels[i - 1], levels[i]);
    let s = (h - a[0]) / (b[0] - a[0]);
    [a[1] + s * (b[1] - a[1]), a[2] + s * (b[2] - a[2])]
}

/// One stage's law, in time since line stretch.
#[derive(Clone, Copy, Debug)]
struct Law {
    start: f64,
    end: f64,
    t_f: f64,
    from: f64,
    to: f64,
    beta: f64,
    Cx: f64,
    t_x: f64,
}

impl Law {
    fn cda(&self, tau: f64) -> f64 {
        let s = tau - self.start;
        if s < self.t_f {
            let peak = self.Cx * self.to;
            self.from + (peak - self.from) * (s.max(0.0) / self.t_f).powf(self.beta)
        } else if s < self.t_f + self.t_x {
            self.to * (self.Cx - (self.Cx - 1.0) * (s - self.t_f) / self.t_x)
        } else {
            self.to
        }
    }

    /// The slope; at a kink, the piece after it.
    fn dcda(&self, tau: f64) -> f64 {
        let s = tau - self.start;
        if s < self.t_f {
            let peak = self.Cx * self.to;
            (peak - self.from) * self.beta / self.t_f
                * (s.max(0.0) / self.t_f).powf(self.beta - 1.0)
        } else if s < self.t_f + self.t_x {
            -(self.Cx - 1.0) * self.to / self.t_x
        } else {
            0.0
        }
    }
}

/// A canopy's course.
#[derive(Clone, Debug, Default)]
struct Course {
    t_ls: Option<f64>,
    laws: Vec<Law>,
    released: bool,
    peaks: Vec<(f64, f64)>,
}

/// The canopy's sized values: (D0, CDA0, n, beta, the stages' (ratio, time, n, beta, Cx,
/// t_x) with the full canopy last).
fn sized(c: &Canopy, m: f64, g: f64) -> (f64, f64, Vec<[f64; 6]>) {
    let (CD0, n, beta) = super::table_1(c.no);
    let D0 =
        c.D0.unwrap_or_else(|| (8.0 * m * g / (PI * c.rho_s * CD0 * c.V_s * c.V_s)).sqrt());
    let CDA0 = CD0 * PI * D0 * D0 / 4.0;
    let mut stages: Vec<[f64; 6]> = c
        .reef
        .iter()
        .map(|s| {
            [
                s.ratio,
                s.time,
                s.n.unwrap_or(n),
                s.beta.unwrap_or(beta),
                s.Cx,
                s.t_x,
            ]
        })
        .collect();
    stages.push([1.0, f64::INFINITY, n, beta, c.Cx, c.t_x]);
    (D0, CDA0, stages)
}

/// A sized canopy: D0 \[m\], (CDA)0 \[m2\], its stages' (ratio, time, n, beta, C_x, t_x)
/// with the full canopy last, (CDA)_i \[m2\].
type Sized = (f64, f64, Vec<[f64; 6]>, f64);

/// The integration.
struct Sim<'a> {
    d: &'a Design,
    air: Air,
    /// Per canopy: D0, CDA0, stages, CDA_i.
    sizes: [Option<Sized>; 2],
    course: [Course; 2],
    t_trigger: Option<f64>,
}

impl Sim<'_> {
    /// Canopy c's drag area at t.
    fn cda(&self, c: usize, t: f64) -> f64 {
        let k = &self.course[c];
        match (k.t_ls, k.released, k.laws.last()) {
            (Some(t_ls), false, Some(l)) => l.cda(t - t_ls),
            _ => 0.0,
        }
    }

    fn dcda(&self, c: usize, t: f64) -> f64 {
        let k = &self.course[c];
        match (k.t_ls, k.released, k.laws.last()) {
            (Some(t_ls), false, Some(l)) => l.dcda(t - t_ls),
            _ => 0.0,
        }
    }

    /// Velocity relative to the air.
    fn u(&self, y: &Y) -> [f64; 3] {
        let w = wind(&self.d.wind, y[2]);
        [y[3] - w[0], y[4] - w[1], y[5]]
    }

    fn f(&self, t: f64, y: &Y) -> Y {
        let u = self.u(y);
        let speed = (u[0] * u[0] + u[1] * u[1] + u[2] * u[2]).sqrt();
        let cda = self.d.CDA_v + self.cda(0, t) + self.cda(1, t);
        let k = 0.5 * self.air.rho(y[2]) * cda * speed / self.d.m;
        [y[3], y[4], y[5], -k * u[0], -k * u[1], -k * u[2] - self.d.g]
    }

    fn drag(&self, c: usize, t: f64, y: &Y) -> f64 {
        let u = self.u(y);
        0.5 * self.air.rho(y[2]) * self.cda(c, t) * (u[0] * u[0] + u[1] * u[1] + u[2] * u[2])
    }

    /// dF_D/dt by central differences of ρ and w in h (step 1e-3 m: second order, about
    /// 1e-13 relative on these smooth profiles) and the exact slope of (CDA).
    fn ddrag(&self, c: usize, t: f64, y: &Y) -> f64 {
        let dy = self.f(t, y);
        let u = self.u(y);
        let e = 1e-3;
        let drho = (self.air.rho(y[2] + e) - self.air.rho(y[2] - e)) / (2.0 * e);
        let (wp, wm) = (wind(&self.d.wind, y[2] + e), wind(&self.d.wind, y[2] - e));
        let dw = [(wp[0] - wm[0]) / (2.0 * e), (wp[1] - wm[1]) / (2.0 * e)];
        let du = [dy[3] - dw[0] * y[5], dy[4] - dw[1] * y[5], dy[5]];
        let u2 = u[0] * u[0] + u[1] * u[1] + u[2] * u[2];
        let rho = self.air.rho(y[2]);
        let cda = self.cda(c, t);
        0.5 * (drho * y[5] * cda * u2
            + rho * self.dcda(c, t) * u2
            + 2.0 * rho * cda * (u[0] * du[0] + u[1] * du[1] + u[2] * du[2]))
    }

    fn rk4(&self, t: f64, y: &Y, h: f64) -> Y {
        let add = |y: &Y, k: &Y, s: f64| std::array::from_fn(|i| y[i] + s * k[i]);
        let k1 = self.f(t, y);
        let k2 = self.f(t + h / 2.0, &add(y, &k1, h / 2.0));
        let k3 = self.f(t + h / 2.0, &add(y, &k2, h / 2.0));
        let k4 = self.f(t + h, &add(y, &k3, h));
        std::array::from_fn(|i| y[i] + h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]))
    }

    /// Starts canopy c's stage k at t with the area `from`.
    fn start(&mut self, c: usize, k: usize, y: &Y, from: f64) {
        let Some((D0, CDA0, stages, _)) = &self.sizes[c] else {
            return;
        };
        let u = self.u(y);
        let V = (u[0] * u[0] + u[1] * u[1] + u[2] * u[2]).sqrt();
        let s = stages[k];
        let start = if k == 0 { 0.0 } else { stages[k - 1][1] };
        let law = Law {
            start,
            end: s[1],
            t_f: s[2] * D0 / V,
            from,
            to: s[0] * CDA0,
            beta: s[3],
            Cx: s[4],
            t_x: s[5],
        };
        self.course[c].laws.push(law);
        self.course[c].peaks.push((0.0, 0.0));
    }

    /// The events due at t.
    fn events_at(&mut self, t: f64, y: &Y) {
        if let (Trigger::After(at), None) = (self.d.trigger, self.t_trigger) {
            if at <= t {
                self.t_trigger = Some(t);
            }
        }
        if let Some((_, t_ls, _)) = &self.d.drogue {
            if self.course[0].t_ls.is_none() && !self.course[0].released && *t_ls <= t {
                self.course[0].t_ls = Some(t);
                let from = self.sizes[0].as_ref().map_or(0.0, |s| s.3);
                self.start(0, 0, y, from);
            }
        }
        if let Some(tt) = self.t_trigger {
            if self.course[1].t_ls.is_none() && tt + self.d.lag <= t {
                self.course[1].t_ls = Some(t);
                let from = self.sizes[1].as_ref().map_or(0.0, |s| s.3);
                self.start(1, 0, y, from);
                if self.d.drogue.as_ref().is_some_and(|d| d.2) {
                    self.course[0].released = true;
                }
            }
        }
        for c in 0..2 {
            loop {
                let k = &self.course[c];
                let (Some(t_ls), false, Some(l)) = (k.t_ls, k.released, k.laws.last()) else {
                    break;
                };
                if t < t_ls + l.end {
                    break;
                }
                let from = l.cda(l.end);
                let n = k.laws.len();
                self.start(c, n, y, from);
            }
        }
    }

    /// The time events after t.
    fn next_event(&self, t: f64) -> f64 {
        let mut times = Vec::new();
        if let Some((_, t_ls, _)) = &self.d.drogue {
            times.push(*t_ls);
        }
        if let Trigger::After(at) = self.d.trigger {
            times.push(at);
        }
        if let Some(tt) = self.t_trigger {
            times.push(tt + self.d.lag);
        }
        for k in &self.course {
            if let (Some(t_ls), false, Some(l)) = (k.t_ls, k.released, k.laws.last()) {
                for tau in [l.start + l.t_f, l.start + l.t_f + l.t_x, l.end] {
                    times.push(t_ls + tau);
                }
            }
        }
        times
            .into_iter()
            .filter(|&x| x > t)
            .fold(f64::INFINITY, f64::min)
    }

    /// Records F_D at (t, y) in each pulling canopy's stage peak.
    fn record(&mut self, t: f64, y: &Y) {
        for c in 0..2 {
            let F = self.drag(c, t, y);
            let k = &mut self.course[c];
            if let (Some(t_ls), false, Some(p)) = (k.t_ls, k.released, k.peaks.last_mut()) {
                if F > p.0 {
                    *p = (F, t - t_ls);
                }
            }
        }
    }

    /// The altitudes a step may not cross without ending there.
    fn levels(&self) -> Vec<f64> {
        let mut l: Vec<f64> = self.d.wind.iter().map(|w| w[0]).collect();
        l.extend(self.air.bases());
        if let (Trigger::Below(h), None) = (self.d.trigger, self.t_trigger) {
            l.push(h);
        }
        l.push(0.0);
        l
    }
}

/// The largest s in (0, h] with sign(g(s)) = sign(g(0)) is approached by bisection; the
/// returned s is just after the sign change.
fn bisect(h: f64, g: impl Fn(f64) -> f64) -> f64 {
    let (mut lo, mut hi) = (0.0, h);
    let s0 = g(0.0) > 0.0;
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if !(mid > lo && mid < hi) {
            break;
        }
        if (g(mid) > 0.0) == s0 {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    hi
}

/// The descent of `d` by RK4 with steps of at most `h` \[s\].
pub fn descent(d: &Design, h: f64) -> Result {
    let size = |c: &Canopy| {
        let (D0, CDA0, stages) = sized(c, d.m, d.g);
        (D0, CDA0, stages, c.CDA_i)
    };
    let mut s = Sim {
        d,
        air: Air::new(d),
        sizes: [d.drogue.as_ref().map(|x| size(&x.0)), Some(size(&d.main))],
        course: [Course::default(), Course::default()],
        t_trigger: None,
    };
    let (mut t, mut y) = (0.0, [0.0, 0.0, d.h0, d.v0[0], d.v0[1], d.v0[2]]);
    loop {
        s.events_at(t, &y);
        s.record(t, &y);
        let mut step = h.min(s.next_event(t) - t);
        let mut y1 = s.rk4(t, &y, step);
        // end the step at the first altitude it crosses
        let crossed = |a: f64, b: f64, l: f64| (a - l > 0.0) != (b - l > 0.0);
        for l in s.levels() {
            if crossed(y[2], y1[2], l) {
                let at = bisect(step, |x| s.rk4(t, &y, x)[2] - l);
                if at < step {
                    step = at;
                    y1 = s.rk4(t, &y, step);
                }
            }
        }
        // the peaks inside the step
        for c in 0..2 {
            let (da, db) = (s.ddrag(c, t, &y), s.ddrag(c, t + step, &y1));
            if da > 0.0 && db <= 0.0 {
                let at = bisect(step, |x| s.ddrag(c, t + x, &s.rk4(t, &y, x)));
                let yp = s.rk4(t, &y, at);
                s.record(t + at, &yp);
            }
        }
        s.record(t + step, &y1);
        let fell = |l: f64| y[2] > l && y1[2] <= l;
        if let (Trigger::Below(ht), None) = (d.trigger, s.t_trigger) {
            if fell(ht) {
                s.t_trigger = Some(t + step);
            }
        }
        (t, y) = (t + step, y1);
        if y[2] <= 0.0 {
            return Result {
                t_td: t,
                y_td: y,
                canopy: s.course.map(|k| CanopyResult {
                    t_ls: k.t_ls,
                    peaks: k.peaks,
                }),
            };
        }
    }
}
