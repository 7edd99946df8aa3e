//! Model Exchange under a host that does what CVode does inside Reference-FMUs' fmusim, and
//! no more: an adaptive integrator with root-finding on the event indicators that is never
//! re-initialised after an event. That is the host that exposed an indicator sitting at
//! zero (fmusim aborted with "cvRcheck2: Root found at and very near t"). The host keeps
//! CVode's rules for its stored indicator values:
//! - after each accepted step they are the values at the step's end (before any event);
//! - after a root (state event) they are evaluated again at the root, after the event, and
//!   an indicator that is exactly 0 there and just after it is an error (CVode's cvRcheck2);
//! - after a time event (stop time) they are not evaluated again.
//!
//! At every tolerance and parameter set tried, the run must see exactly the real events
//! (the interior F_D peaks, the end of filling, the steady instant), and an indicator with
//! nothing left to find must stay away from zero.

use parachute::parachute::fmi2 as e;
use parachute::parachute_description::{vr, GUID};
use parachute::physics::derivatives::time_derivs;
use parachute::physics::{Inputs, Parachute, Trajectory};
use std::ffi::{c_int, c_void, CString};

const N: usize = 2;

struct Me {
    c: *mut c_void,
}

/// OK, or Warning (a reefed stage that starts outside Eq. 2's validated airspeeds).
fn ok(status: c_int, what: &str) {
    assert!(status <= 1, "{what} returned {status}");
}

impl Me {
    fn new(params: &[(u32, f64)], canopy: i32, rtol: f64) -> Me {
        Me::with(params, &[(vr::canopy, canopy)], rtol)
    }

    /// An instance with the Real and Integer parameters given (use_beta if beta_user is).
    fn with(params: &[(u32, f64)], ints: &[(u32, i32)], rtol: f64) -> Me {
        let use_beta = params.iter().any(|(r, _)| *r == vr::beta_user) as c_int;
        let name = CString::new("no-reinit").unwrap();
        let guid = CString::new(GUID).unwrap();
        // SAFETY: NUL-terminated strings and a static callback table, live for the call.
        let c = unsafe {
            e::fmi2Instantiate(
                name.as_ptr(),
                0,
                guid.as_ptr(),
                c"".as_ptr(),
                &crate::common::host::CALLBACKS.0,
                0,
                0,
            )
        };
        assert!(!c.is_null());
        // SAFETY: (every call below) `c` is live; every pointer is a live local of the
        // length passed.
        unsafe {
            for (r, v) in params {
                ok(e::fmi2SetReal(c, r, 1, v), "fmi2SetReal");
            }
            for (r, v) in ints {
                ok(e::fmi2SetInteger(c, r, 1, v), "fmi2SetInteger");
            }
            ok(
                e::fmi2SetBoolean(c, &vr::use_beta, 1, &use_beta),
                "fmi2SetBoolean",
            );
            let cat = c"logEvents".as_ptr();
            ok(e::fmi2SetDebugLogging(c, 1, 1, &cat), "fmi2SetDebugLogging");
            ok(e::fmi2SetupExperiment(c, 1, rtol, 0.0, 0, 0.0), "setup");
            ok(e::fmi2EnterInitializationMode(c), "enter init");
            ok(e::fmi2ExitInitializationMode(c), "exit init");
        }
        Me { c }
    }

    /// Event iteration; returns the next time event.
    fn event_iteration(&mut self) -> Option<f64> {
        let mut info = parachute::fmi2::abi::EventInfoC::default();
        loop {
            // SAFETY: live instance and a live event-info record.
            ok(
                unsafe { e::fmi2NewDiscreteStates(self.c, &mut info) },
                "nds",
            );
            if info.new_discrete_states_needed == 0 {
                break;
            }
        }
        (info.next_event_time_defined != 0).then_some(info.next_event_time)
    }

    fn set(&mut self, t: f64, x: &[f64; N]) {
        // SAFETY: live instance, N states.
        unsafe {
            ok(e::fmi2SetTime(self.c, t), "fmi2SetTime");
            ok(e::fmi2SetContinuousStates(self.c, x.as_ptr(), N), "states");
        }
    }

    fn f(&mut self, t: f64, x: &[f64; N]) -> [f64; N] {
        self.set(t, x);
        let mut dx = [0.0; N];
        // SAFETY: live instance, N derivatives.
        ok(
            unsafe { e::fmi2GetDerivatives(self.c, dx.as_mut_ptr(), N) },
            "der",
        );
        dx
    }

    fn g(&mut self, t: f64, x: &[f64; N]) -> [f64; 2] {
        self.set(t, x);
        let mut z = [0.0; 2];
        // SAFETY: live instance, 2 indicators.
        ok(
            unsafe { e::fmi2GetEventIndicators(self.c, z.as_mut_ptr(), 2) },
            "ind",
        );
        z
    }

    fn event(&mut self) -> Option<f64> {
        // SAFETY: live instance.
        unsafe { ok(e::fmi2EnterEventMode(self.c), "enter event mode") };
        let next = self.event_iteration();
        // SAFETY: live instance.
        unsafe { ok(e::fmi2EnterContinuousTimeMode(self.c), "enter CT mode") };
        next
    }

    fn real(&mut self, r: u32) -> f64 {
        let mut v = f64::NAN;
        // SAFETY: live instance, one value.
        ok(
            unsafe { e::fmi2GetReal(self.c, &r, 1, &mut v) },
            "fmi2GetReal",
        );
        v
    }
}

impl Drop for Me {
    fn drop(&mut self) {
        // SAFETY: live instance, freed once.
        unsafe { e::fmi2FreeInstance(self.c) };
    }
}

/// One Bogacki–Shampine 3(2) step: the 3rd-order solution and the error estimate.
fn bs32(me: &mut Me, t: f64, x: &[f64; N], h: f64) -> ([f64; N], [f64; N]) {
    let add = |a: &[f64; N], k: &[(f64, [f64; N])]| {
        let mut y = *a;
        for (c, kk) in k {
            for i in 0..N {
                y[i] += h * c * kk[i];
            }
        }
        y
    };
    let k1 = me.f(t, x);
    let k2 = me.f(t + 0.5 * h, &add(x, &[(0.5, k1)]));
    let k3 = me.f(t + 0.75 * h, &add(x, &[(0.75, k2)]));
    let y = add(x, &[(2.0 / 9.0, k1), (1.0 / 3.0, k2), (4.0 / 9.0, k3)]);
    let k4 = me.f(t + h, &y);
    let z = add(
        x,
        &[(7.0 / 24.0, k1), (0.25, k2), (1.0 / 3.0, k3), (0.125, k4)],
    );
    (y, [y[0] - z[0], y[1] - z[1]])
}

/// What one run saw.
#[derive(Debug, Default)]
struct Seen {
    state_events: usize,
    time_events: usize,
    /// The smallest |indicator| at accepted points after both indicators had nothing left
    /// to find (after the steady instant).
    min_after: f64,
    F_max: f64,
    t_O: f64,
    t_steady: f64,
}

/// Whether an indicator changed sign (or reached 0) between `a` and `b`, as CVode tests.
fn crossed(a: &[f64; 2], b: &[f64; 2]) -> bool {
    (0..2).any(|i| b[i] == 0.0 || a[i] * b[i] < 0.0)
}

/// CVode's smallest time increment near `t` for a step `h`.
fn smallh(t: f64, h: f64) -> f64 {
    100.0 * f64::EPSILON * (t.abs() + h.abs())
}

/// The integrator's state between steps.
struct Host<'a> {
    me: &'a mut Me,
    rtol: f64,
    nominal: [f64; N],
    t: f64,
    x: [f64; N],
    /// The stored indicator values (CVode's glo).
    glo: [f64; 2],
    h: f64,
    next_time_event: Option<f64>,
    seen: Seen,
}

impl Host<'_> {
    /// One attempted step towards `stop`: None if rejected, else the accepted (t, x) and the
    /// error norm.
    fn attempt(&mut self, stop: f64) -> Option<(f64, [f64; N], f64, f64)> {
        let h_try = self.h.min(stop - self.t);
        let (y, err) = bs32(self.me, self.t, &self.x, h_try);
        let e_norm = (0..N)
            .map(|i| (err[i] / (self.rtol * (y[i].abs().max(self.nominal[i])))).abs())
            .fold(0.0f64, f64::max);
        if e_norm > 1.0 {
            self.h = h_try * (0.9 * e_norm.powf(-1.0 / 3.0)).max(0.2);
            return None;
        }
        let t_new = if h_try == stop - self.t {
            stop
        } else {
            self.t + h_try
        };
        Some((t_new, y, e_norm, h_try))
    }

    /// The earliest root in (t, t_new] by bisection on the step length (to CVode's ttol),
    /// then the event there and CVode's cvRcheck2: the indicators evaluated again at the root,
    /// after the event; one that is 0 there and just after it is the error fmusim reported.
    fn root(&mut self, t_new: f64) {
        let (mut lo, mut hi) = (0.0, t_new - self.t);
        let ttol = smallh(self.t, t_new - self.t);
        while hi - lo > ttol {
            let mid = 0.5 * (lo + hi);
            let (ym, _) = bs32(self.me, self.t, &self.x, mid);
            if crossed(&self.glo, &self.me.g(self.t + mid, &ym)) {
                hi = mid;
            } else {
                lo = mid;
            }
        }
        let (yr, _) = bs32(self.me, self.t, &self.x, hi);
        self.t += hi;
        self.x = yr;
        self.me.set(self.t, &self.x);
        self.seen.state_events += 1;
        self.next_time_event = self.me.event();
        self.glo = self.me.g(self.t, &self.x);
        if self.glo.contains(&0.0) {
            let dt = smallh(self.t, self.h);
            let (yp, _) = bs32(self.me, self.t, &self.x, dt);
            let gp = self.me.g(self.t + dt, &yp);
            for (i, (lo, near)) in self.glo.iter().zip(gp).enumerate() {
                assert!(
                    !(*lo == 0.0 && near == 0.0),
                    "indicator {i}: root found at and very near t = {}",
                    self.t
                );
            }
        }
    }

    /// An accepted step without a root: the stored indicators become the step end's; a time
    /// event at the step's end is handled without evaluating them again (a stop-time return).
    fn accept(&mut self, t_new: f64, y: [f64; N], ghi: [f64; 2]) {
        (self.t, self.x, self.glo) = (t_new, y, ghi);
        self.me.set(self.t, &self.x);
        let (mut enter, mut terminate) = (0, 0);
        // SAFETY: live instance, two flags.
        ok(
            unsafe { e::fmi2CompletedIntegratorStep(self.me.c, 1, &mut enter, &mut terminate) },
            "completed step",
        );
        assert_eq!((enter, terminate), (0, 0));
        if self.seen.t_steady > 0.0 {
            self.seen.min_after = self.seen.min_after.min(ghi[0].abs()).min(ghi[1].abs());
        }
        if Some(self.t) == self.next_time_event {
            self.seen.time_events += 1;
            self.next_time_event = self.me.event();
        }
        if self.me.real(vr::t_steady) > 0.0 && self.seen.t_steady == 0.0 {
            self.seen.t_steady = self.me.real(vr::t_steady);
        }
    }
}

/// Integrates to `t_end` as described in the module documentation.
fn run(me: &mut Me, rtol: f64, t_end: f64) -> Seen {
    let next_time_event = me.event_iteration();
    let mut nominal = [0.0; N];
    let mut x = [0.0; N];
    // SAFETY: live instance, N values each.
    unsafe {
        ok(e::fmi2EnterContinuousTimeMode(me.c), "enter CT mode");
        ok(
            e::fmi2GetNominalsOfContinuousStates(me.c, nominal.as_mut_ptr(), N),
            "nominals",
        );
        ok(
            e::fmi2GetContinuousStates(me.c, x.as_mut_ptr(), N),
            "states",
        );
    }
    let glo = me.g(0.0, &x);
    if glo.contains(&0.0) {
        // cvRcheck1: a zero at the start must not persist
        let g = me.g(smallh(0.0, 1e-3), &x);
        assert!(!g.contains(&0.0), "an indicator is zero at and near t0");
    }
    let seen = Seen {
        min_after: f64::INFINITY,
        ..Seen::default()
    };
    let mut host = Host {
        me,
        rtol,
        nominal,
        t: 0.0,
        x,
        glo,
        h: 1e-3,
        next_time_event,
        seen,
    };
    while host.t < t_end {
        let stop = host.next_time_event.unwrap_or(t_end).min(t_end);
        let Some((t_new, y, e_norm, h_try)) = host.attempt(stop) else {
            continue;
        };
        let ghi = host.me.g(t_new, &y);
        if crossed(&host.glo, &ghi) {
            host.root(t_new);
            continue;
        }
        host.accept(t_new, y, ghi);
        host.h = (h_try * (0.9 * e_norm.max(1e-10).powf(-1.0 / 3.0)).min(5.0)).min(0.05);
    }
    let mut seen = host.seen;
    seen.F_max = host.me.real(vr::F_max);
    seen.t_O = host.me.real(vr::t_O);
    seen
}

/// The sign changes of dF_D/dt inside the filling phase: the interior maxima of F_D (the
/// peaks) and minima (with a drag area at line stretch F_D first falls). Read off the
/// reference descent on a grid of 20 000 points, with the analytic dF_D/dt.
fn extrema_while_filling(tr: &Trajectory) -> usize {
    let n = 20_000;
    let mut c = 0;
    let signs: Vec<bool> = (1..n)
        .map(|k| {
            let t = tr.p.t_f * k as f64 / n as f64;
            let s = tr.sample(t, &mut c);
            let d = time_derivs(&tr.p, t, s.V, s.x);
            d.F_D[1] > 0.0
        })
        .collect();
    signs.windows(2).filter(|w| w[0] != w[1]).count()
}

#[test]
#[allow(non_snake_case)]
fn a_host_without_reinitialisation_sees_exactly_the_real_events() {
    let cases: &[(i32, &[(u32, f64)])] = &[
        (3, &[]),
        (8, &[(vr::m, 150.0)]),
        (13, &[(vr::m, 150.0)]),
        (1, &[(vr::m, 1500.0)]),
        (16, &[(vr::V0, 50.0)]),
        (8, &[(vr::CDA_i, 0.3)]),
        (5, &[(vr::beta_user, 0.5)]),
        (9, &[(vr::beta_user, 6.0)]),
    ];
    for (canopy, params) in cases {
        let mut inputs = Inputs {
            canopy: *canopy,
            ..Inputs::default()
        };
        for (r, v) in *params {
            match *r {
                vr::m => inputs.m = *v,
                vr::V0 => inputs.V0 = *v,
                vr::CDA_i => inputs.CDA_i = *v,
                vr::beta_user => inputs.beta = Some(*v),
                _ => unreachable!(),
            }
        }
        let tr = Trajectory::new(Parachute::new(&inputs).unwrap(), 1e-12).unwrap();
        let shock = tr.opening_shock();
        let extrema = extrema_while_filling(&tr);
        assert!(extrema >= tr.peaks().len());
        for rtol in [1e-4, 1e-5, 1e-6, 1e-7, 1e-8] {
            let mut me = Me::new(params, *canopy, rtol);
            crate::common::host::take_log();
            let seen = run(&mut me, rtol, 2.0 * tr.t_steady);
            let log = crate::common::host::take_log();
            let logged = |what: &str| log.iter().filter(|(_, m)| m.contains(what)).count();
            let what = format!("canopy {canopy} {params:?} rtol {rtol}: {seen:?}");
            // the extrema of F_D and the steady instant are state events, t_f the one
            // time event
            assert_eq!(seen.state_events, extrema + 1, "{what}");
            assert_eq!(seen.time_events, 1, "{what}");
            // both indicators are ±1 once they have nothing left to find
            assert!(seen.min_after >= 1.0, "{what}");
            assert!(seen.t_steady > 0.0, "{what}");
            // logEvents reports what CS reports: each peak, the end of filling, steady
            assert_eq!(
                logged("drag force peak"),
                tr.peaks().len(),
                "{what} {log:?}"
            );
            assert_eq!(logged("canopy filled"), 1, "{what} {log:?}");
            assert_eq!(logged("steady descent"), 1, "{what} {log:?}");
            // the host's own accuracy: at most a few hundred steps at local tolerance rtol
            assert!(
                (seen.F_max / shock.F_max - 1.0).abs() < 1e3 * rtol,
                "{what} {shock:?}"
            );
        }
    }
}

/// The sign changes of dF_D/dt inside each stage's filling (each stage's law: the stage seen
/// as a canopy of its own), on a grid of 20 000 points per stage.
fn staged_extrema(tr: &Trajectory) -> usize {
    let mut count = 0;
    for st in tr.stages() {
        let law = st.law;
        let view = tr.p.stage_view(&law);
        let end = law.fill_end().min(law.end) - law.start;
        let n = 20_000;
        let signs: Vec<bool> = (1..n)
            .map(|k| {
                let tau = end * k as f64 / n as f64;
                let s = tr.sample(law.start + tau, &mut 0);
                time_derivs(&view, tau, s.V, s.x).F_D[1] > 0.0
            })
            .collect();
        count += signs.windows(2).filter(|w| w[0] != w[1]).count();
    }
    count
}

/// Reefed designs under the same host: each stage start and each fill end reached is a time
/// event, and the host sees exactly the real state events: the extrema of F_D inside the
/// stages' fillings and the steady instant, no more (the shock indicator of a stage that
/// holds its area is frozen, and takes up the next stage's law at the cut, a time event
/// after which this host evaluates nothing again).
#[test]
#[allow(non_snake_case)]
fn reefed_designs_see_exactly_the_real_events() {
    let cases: &[(i32, &[(u32, f64)])] = &[
        (
            5,
            &[
                (vr::reef_time_1, 1.0),
                (vr::reef_time_2, 1.3),
                (vr::reef_n_1, 3.0),
            ],
        ),
        (8, &[(vr::reef_time_1, 0.3), (vr::reef_time_2, 2.0)]),
        (
            3,
            &[
                (vr::reef_time_1, 2.0),
                (vr::reef_time_2, 2.5),
                (vr::reef_beta_2, 0.5),
            ],
        ),
    ];
    for (canopy, params) in cases {
        let mut inputs = Inputs {
            canopy: *canopy,
            ..Inputs::default()
        };
        inputs.reefing.stages = 2;
        for (r, v) in *params {
            match *r {
                vr::reef_time_1 => inputs.reefing.reef[0].time = *v,
                vr::reef_time_2 => inputs.reefing.reef[1].time = *v,
                vr::reef_n_1 => inputs.reefing.reef[0].n = Some(*v),
                vr::reef_beta_2 => inputs.reefing.reef[1].beta = Some(*v),
                _ => unreachable!(),
            }
        }
        let tr = Trajectory::new(Parachute::new(&inputs).unwrap(), 1e-12).unwrap();
        let extrema = staged_extrema(&tr);
        let stages = tr.stages();
        let time_events = stages.len() - 1 + stages.iter().filter(|s| s.law.fills()).count();
        for rtol in [1e-5, 1e-6, 1e-7, 1e-8] {
            let ints = [(vr::canopy, *canopy), (vr::reef_stages, 2)];
            let mut me = Me::with(params, &ints, rtol);
            crate::common::host::take_log();
            let seen = run(&mut me, rtol, 2.0 * tr.t_steady);
            let log = crate::common::host::take_log();
            let logged = |what: &str| log.iter().filter(|(_, m)| m.contains(what)).count();
            let what = format!("canopy {canopy} {params:?} rtol {rtol}: {seen:?}");
            // logEvents reports what CS reports: each peak, each cut, each fill end
            assert_eq!(
                logged("drag force peak"),
                tr.peaks().len(),
                "{what} {log:?}"
            );
            assert_eq!(logged("reefing line"), stages.len() - 1, "{what} {log:?}");
            let fills = stages.iter().filter(|s| s.law.fills()).count();
            let filled = logged("canopy filled") + logged("reefed stage");
            assert_eq!(filled, fills, "{what} {log:?}");
            assert_eq!(seen.time_events, time_events, "{what}");
            assert_eq!(seen.state_events, extrema + 1, "{what}");
            assert!(seen.min_after >= 1.0, "{what}");
        }
    }
}
