//! ParachuteDescent through its C exports: Co-Simulation ends at the touchdown the way each
//! standard says (FMI 2.0: fmi2Discard, fmi2Terminated and fmi2LastSuccessfulTime; FMI 3.0:
//! terminateSimulation with lastSuccessfulTime, returning early where the master allows it),
//! and its results do not depend on the communication step: the descent is computed once,
//! every event located exactly, so any step sizes give the same touchdown and peaks bit for
//! bit.

use crate::common::host::{api, take_log, Fmu};
use crate::common::host3::{api3, Fmu3};
use parachute::parachute_descent_description::{block_vr, vr};

const OK: i32 = 0;
const DISCARD: i32 = 2;
const ERROR: i32 = 3;

/// The outputs that hold from touchdown on, and the peaks.
fn landed() -> Vec<u32> {
    let (d, m) = (block_vr::drogue_canopy, block_vr::main_canopy);
    vec![
        vr::t_td,
        vr::x_td,
        vr::y_td,
        vr::v_td,
        vr::v_z_td,
        vr::h,
        d.F_max_1,
        d.t_O_1,
        m.F_max_1,
        m.F_max_2,
        m.F_max_3,
        m.t_O_1,
        m.t_O_2,
        m.t_O_3,
        vr::main_F_max,
    ]
}

/// An FMI 2.0 run from the start values with steps of `h` to touchdown: the outputs there
/// and the last successful time.
fn run2(h: f64) -> (Vec<f64>, f64) {
    let api = api("ParachuteDescent");
    let mut f = Fmu::new(&api);
    assert_eq!(f.initialize(None), OK);
    let mut t = 0.0;
    let status = loop {
        let st = f.do_step(t, h);
        if st != OK {
            break st;
        }
        t += h;
        assert!(t < 1e3, "no touchdown by {t} s");
    };
    assert_eq!(status, DISCARD, "the step that reaches touchdown");
    let (mut terminated, mut last) = (0, f64::NAN);
    // SAFETY: a live instance and one live output each.
    unsafe {
        assert_eq!((api.get_boolean_status)(f.c, 3, &mut terminated), OK);
        assert_eq!((api.get_real_status)(f.c, 2, &mut last), OK);
    }
    assert_eq!(terminated, 1, "fmi2Terminated");
    assert!(t < last && last <= t + h, "{t} < {last} <= {t} + {h}");
    let vrs = landed();
    let mut out = vec![0.0; vrs.len()];
    assert_eq!(f.get_reals(&vrs, &mut out), OK);
    assert!(f.get_boolean(vr::touchdown));
    // StepFailed: no step goes further
    assert_eq!(f.do_step(last, h), ERROR);
    (out, last)
}

#[test]
fn fmi2_co_simulation_ends_at_touchdown_the_same_for_any_step() {
    let (want, t_td) = run2(0.1);
    assert_eq!(want[0], t_td, "t_td is the last successful time");
    assert!(want[5].abs() < 1e-9, "h = {} at touchdown", want[5]);
    assert!(want.iter().all(|v| v.is_finite()));
    for h in [0.37, 3.0, 50.0, 1e3] {
        let (got, last) = run2(h);
        assert_eq!(got, want, "h = {h}");
        assert_eq!(last, t_td, "h = {h}");
    }
}

/// FMI 3.0: terminateSimulation at the touchdown, lastSuccessfulTime the touchdown; with
/// earlyReturnAllowed the step returns early, without it earlyReturn stays false; the
/// values are FMI 2.0's bit for bit.
#[test]
fn fmi3_co_simulation_ends_at_touchdown_with_terminate_simulation() {
    let (want, t_td) = run2(0.1);
    let api = api3("ParachuteDescent");
    for early in [false, true] {
        for h in [0.1, 7.0] {
            let mut f = Fmu3::with_event_mode(&api, early);
            f.initialize(false);
            let mut t = 0.0;
            loop {
                let (st, _, early_return, last, stop) = f.do_step_end(t, h);
                assert_eq!(st, OK);
                if stop {
                    assert_eq!(last, t_td, "early {early}, h = {h}");
                    assert_eq!(early_return, early && last < t + h);
                    break;
                }
                t = last;
                assert!(t < 1e3);
            }
            let vrs = landed();
            let mut out = vec![0.0; vrs.len()];
            assert_eq!(f.get_float64s(&vrs, &mut out), OK);
            assert_eq!(out, want, "early {early}, h = {h}");
        }
    }
}

/// The states and indicators of ParachuteDescent.
const N: usize = 6;
const Z: usize = 8;

/// A Model Exchange host: classical RK4 at a fixed step `dt`, stepping exactly onto each
/// time event, locating each state event by 60 bisections on the indicators' signs,
/// handling events until the FMU asks to terminate (the touchdown).
struct MeHost<'a> {
    f: Fmu<'a>,
    events: usize,
    /// Whether the indicators are evaluated again after a time event (fmpy does; CVode
    /// inside fmusim does not: it keeps the values from before the event).
    reinit: bool,
    /// Whether the host locates state events (false: a fixed-step host without
    /// root-finding, which ends the run itself when h falls below 0).
    roots: bool,
    /// The largest of each canopy's F_D the host read after each accepted step.
    seen: [f64; 2],
}

impl<'a> MeHost<'a> {
    fn new(api: &'a crate::common::host::Api, reinit: bool, roots: bool) -> MeHost<'a> {
        MeHost {
            f: Fmu::new_me(api),
            events: 0,
            reinit,
            roots,
            seen: [0.0; 2],
        }
    }

    fn set(&mut self, t: f64, y: &[f64; N]) {
        // SAFETY: a live instance; N states.
        unsafe {
            assert_eq!((self.f.api.set_time)(self.f.c, t), OK);
            let st = (self.f.api.set_continuous_states)(self.f.c, y.as_ptr(), N);
            assert_eq!(st, OK);
        }
    }

    fn rhs(&mut self, t: f64, y: &[f64; N]) -> [f64; N] {
        self.set(t, y);
        let dx = self.f.derivatives_of(N);
        std::array::from_fn(|i| dx[i])
    }

    fn indicators(&mut self) -> [f64; Z] {
        let mut z = [0.0; Z];
        // SAFETY: Z live outputs.
        let st = unsafe { (self.f.api.get_event_indicators)(self.f.c, z.as_mut_ptr(), Z) };
        assert_eq!(st, OK);
        z
    }

    /// One RK4 step of `h` from (t, y), left set in the FMU.
    fn rk4(&mut self, t: f64, y: &[f64; N], h: f64) -> [f64; N] {
        let at = |y: &[f64; N], k: &[f64; N], c: f64| std::array::from_fn(|i| y[i] + c * k[i]);
        let k1 = self.rhs(t, y);
        let k2 = self.rhs(t + h / 2.0, &at(y, &k1, h / 2.0));
        let k3 = self.rhs(t + h / 2.0, &at(y, &k2, h / 2.0));
        let k4 = self.rhs(t + h, &at(y, &k3, h));
        let y1 = std::array::from_fn(|i| y[i] + h / 6.0 * (k1[i] + 2.0 * (k2[i] + k3[i]) + k4[i]));
        self.set(t + h, &y1);
        y1
    }

    /// The event iteration at the current point; the next time event, or None once the
    /// FMU asked to terminate.
    fn event(&mut self) -> Option<f64> {
        self.events += 1;
        self.f.enter_event_mode();
        let info = self.f.event_iteration();
        if info.terminate_simulation != 0 {
            return None;
        }
        self.f.enter_continuous_time_mode();
        Some(match info.next_event_time_defined {
            0 => f64::INFINITY,
            _ => info.next_event_time,
        })
    }

    /// Runs to touchdown.
    fn run(&mut self, dt: f64) {
        let mut next = {
            let info = self.f.event_iteration();
            self.f.enter_continuous_time_mode();
            match info.next_event_time_defined {
                0 => f64::INFINITY,
                _ => info.next_event_time,
            }
        };
        let mut y = [0.0; N];
        // SAFETY: N live outputs.
        unsafe { (self.f.api.get_continuous_states)(self.f.c, y.as_mut_ptr(), N) };
        let (mut t, mut z) = (0.0, self.indicators());
        let crossed = |a: &[f64; Z], b: &[f64; Z]| (0..Z).any(|k| (a[k] > 0.0) != (b[k] > 0.0));
        loop {
            let timed = t + dt >= next;
            let h = if timed { next - t } else { dt };
            let y0 = y;
            y = self.rk4(t, &y0, h);
            let z1 = self.indicators();
            let mut t1 = if timed { next } else { t + h };
            let hit = self.roots && crossed(&z, &z1);
            if hit {
                let (mut a, mut b) = (0.0, h);
                for _ in 0..60 {
                    let c = 0.5 * (a + b);
                    self.rk4(t, &y0, c);
                    if crossed(&z, &self.indicators()) {
                        b = c
                    } else {
                        a = c
                    }
                }
                y = self.rk4(t, &y0, b);
                t1 = t + b;
            }
            t = t1;
            let asked = self.f.completed_integrator_step();
            for (c, r) in [vr::drogue_F_D, vr::main_F_D].into_iter().enumerate() {
                self.seen[c] = self.seen[c].max(self.f.get_real(r));
            }
            if !self.roots && y[2] < 0.0 {
                return;
            }
            if timed || hit || asked {
                match self.event() {
                    Some(te) => next = te,
                    None => return,
                }
                // SAFETY: N live outputs.
                unsafe { (self.f.api.get_continuous_states)(self.f.c, y.as_mut_ptr(), N) };
            }
            z = if timed && !hit && !self.reinit {
                z1
            } else {
                self.indicators()
            };
            assert!(t < 1e3, "no touchdown by {t} s");
        }
    }
}

/// Model Exchange under an RK4 host converges to Co-Simulation's exact descent at the
/// method's fourth order: the touchdown's instant, place and speed and every stage's peak,
/// from the start values (drogue, two reefed main stages with over-inflation, the US76
/// layers and four wind levels as state events).
#[test]
fn model_exchange_converges_to_co_simulation_at_fourth_order() {
    let (want, _) = run2(0.1);
    let api = api("ParachuteDescent");
    let err = |dt: f64| {
        let mut host = MeHost::new(&api, true, true);
        assert_eq!(host.f.initialize(None), OK);
        host.run(dt);
        // asked again after the touchdown, the event update still asks to terminate
        host.f.enter_event_mode();
        assert_ne!(host.f.event_iteration().terminate_simulation, 0);
        let vrs = landed();
        let mut got = vec![0.0; vrs.len()];
        assert_eq!(host.f.get_reals(&vrs, &mut got), OK);
        let rel = |k: usize| ((got[k] - want[k]) / want[k]).abs();
        let errs: Vec<f64> = [0, 1, 2, 6, 8, 9, 10, 14].iter().map(|&k| rel(k)).collect();
        // the speed at touchdown is the steady descent's, which forgets earlier errors (an
        // attracting equilibrium): it stays at Co-Simulation's own accuracy
        assert!(rel(3) < 1e-10, "v_td: {}", rel(3));
        (errs, host.events)
    };
    // (at 0.01 s the errors reach 1e-12, Co-Simulation's own accuracy at DEFAULT_RTOL =
    // 1e-11: the steps halved here keep them well above it, where the order shows)
    let (coarse, _) = err(0.08);
    let (fine, events) = err(0.04);
    // the drogue's line stretch, its peak, the trigger, the main's line stretch and cuts,
    // each stage's peak and fill end, the return's end, the wind levels and layer bases
    assert!(events >= 10, "{events} events");
    for (c, f) in coarse.iter().zip(&fine) {
        assert!(*f < 1e-7, "{fine:?}");
        // fourth order: halving the step divides the error by 16 (8: some margin)
        assert!(*f < c / 8.0, "order: {coarse:?} -> {fine:?}");
    }
}

/// The main alone, vertical, in still air of constant density, without over-inflation, is
/// Parachute.fmu's descent: V = -v_z, x = h0 - h, the same F_D, F_max, t_O and every stage's
/// peak, to 1e-10 (both integrate at rtol 1e-11 and 1e-12 with exact events: their own
/// accuracies), unreefed and with one and two reefed stages.
#[test]
fn the_main_alone_in_still_air_is_parachute_fmu() {
    use parachute::parachute_description::{block_vr as p_block, vr as p};
    let (pa, da) = (api("Parachute"), api("ParachuteDescent"));
    let m = block_vr::main_canopy;
    let h0 = 1e5;
    for K in 0..=2 {
        let mut a = Fmu::new(&pa);
        let mut b = Fmu::new(&da);
        let c = p_block::canopy;
        for (f, stages, times, ratios) in [
            (
                &mut a,
                c.reef_stages,
                [c.reef_time_1, c.reef_time_2],
                [c.reef_ratio_1, c.reef_ratio_2],
            ),
            (
                &mut b,
                m.reef_stages,
                [m.reef_time_1, m.reef_time_2],
                [m.reef_ratio_1, m.reef_ratio_2],
            ),
        ] {
            f.set_integer(stages, K);
            for (r, v) in times.into_iter().zip([1.2, 2.5]) {
                f.set_real(r, v);
            }
            for (r, v) in ratios.into_iter().zip([0.15, 0.4]) {
                f.set_real(r, v);
            }
        }
        b.set_integer(m.canopy, 3);
        b.set_real(m.V_s, 10.0);
        b.set_real(vr::main_rho_s, 1.2);
        b.set_real(vr::main_Cx, 1.0);
        b.set_real(vr::main_t_x, 0.0);
        b.set_boolean(vr::drogue_used, false);
        b.set_integer(vr::atmosphere, 0);
        b.set_real(vr::rho_const, 1.2);
        b.set_integer(vr::wind_levels, 0);
        b.set_real(vr::m, 100.0);
        b.set_real(vr::g, 9.81);
        b.set_real(vr::CDA_v, 0.0);
        b.set_real(vr::h0, h0);
        b.set_real(vr::v_x0, 0.0);
        b.set_real(vr::v_z0, -100.0);
        b.set_integer(vr::main_trigger, 0);
        b.set_real(vr::main_t_trigger, 0.0);
        b.set_real(vr::main_lag, 0.0);
        assert!(a.initialize(None) <= 1 && b.initialize(None) <= 1);
        let mut t = 0.0;
        for t_next in [0.3, 0.9, 1.2, 2.0, 2.5, 4.0, 9.0, 30.0] {
            assert!(a.do_step(t, t_next - t) <= 1 && b.do_step(t, t_next - t) <= 1);
            t = t_next;
            let pairs = [
                (a.get_real(p::V), -b.get_real(vr::v_z)),
                (a.get_real(p::x), h0 - b.get_real(vr::h)),
                (a.get_real(p::F_D), b.get_real(vr::main_F_D)),
                (a.get_real(p::F_max), b.get_real(vr::main_F_max)),
                (a.get_real(p::t_O), b.get_real(vr::main_t_O)),
                (a.get_real(c.F_max_1), b.get_real(m.F_max_1)),
                (a.get_real(c.F_max_2), b.get_real(m.F_max_2)),
                (a.get_real(c.F_max_3), b.get_real(m.F_max_3)),
                (a.get_real(c.t_O_1), b.get_real(m.t_O_1)),
                (a.get_real(c.t_O_2), b.get_real(m.t_O_2)),
                (a.get_real(c.t_O_3), b.get_real(m.t_O_3)),
            ];
            for (k, (x, y)) in pairs.iter().enumerate() {
                // x = h0 - h loses the digits of h0 = 1e5 m: 1e-10 of h0
                let scale = if k == 1 { h0 } else { x.abs().max(1e-300) };
                assert!(
                    (x - y).abs() <= 1e-10 * scale,
                    "K = {K}, t = {t}, #{k}: {x} vs {y}"
                );
            }
            assert_eq!(
                a.get_integer(c.stage),
                b.get_integer(m.stage),
                "K = {K}, t = {t}"
            );
        }
    }
}

/// A host that does not evaluate the indicators again after a time event (as CVode inside
/// fmusim) sees the same events and gets the same descent: across every event each indicator
/// keeps the sign the host saw, so none seems to cross where nothing happened.
#[test]
fn a_host_that_keeps_the_indicators_across_time_events_sees_the_same_events() {
    let api = api("ParachuteDescent");
    let run = |reinit: bool| {
        let mut host = MeHost::new(&api, reinit, true);
        assert_eq!(host.f.initialize(None), OK);
        host.run(0.04);
        let vrs = landed();
        let mut got = vec![0.0; vrs.len()];
        assert_eq!(host.f.get_reals(&vrs, &mut got), OK);
        (got, host.events)
    };
    let (a, n_a) = run(true);
    let (b, n_b) = run(false);
    assert_eq!(n_a, n_b, "events");
    assert_eq!(a, b);
}

/// Without root-finding (a fixed-step host that handles the time events and the events the
/// FMU asks for at completed integrator steps: a state event passed), the trigger and the
/// touchdown come a step late at most, and each canopy's F_max is the running maximum of F_D
/// over the points the host accepted: exactly the largest F_D it read after its steps,
/// within the step's reach of the exact peak.
#[test]
fn without_root_finding_the_peaks_are_the_maxima_over_the_accepted_points() {
    let (want, _) = run2(0.1);
    let api = api("ParachuteDescent");
    let mut host = MeHost::new(&api, true, false);
    assert_eq!(host.f.initialize(None), OK);
    host.run(0.01);
    let got = [vr::drogue_F_max, vr::main_F_max].map(|r| host.f.get_real(r));
    assert_eq!(got, host.seen);
    // event mode only where something happened: the time events, the kinks, the trigger,
    // the touchdown (about 15), not at every step (20 000)
    assert!(host.events < 40, "{} events", host.events);
    // the main's exact peak (want[14]) is missed by at most the F_D change over a step
    assert!(
        got[1] <= want[14] && got[1] > 0.99 * want[14],
        "{got:?} vs {}",
        want[14]
    );
}

/// Model Exchange logs each canopy's peaks as it passes them (each a fall of its dF_D/dt
/// through 0 between two accepted points): the drogue's one and the main's three stages'.
#[test]
fn model_exchange_logs_each_stage_peak_once() {
    let api = api("ParachuteDescent");
    let mut host = MeHost::new(&api, true, true);
    host.f.logging(&[c"logEvents"]);
    assert_eq!(host.f.initialize(None), OK);
    take_log();
    host.run(0.04);
    let log = take_log();
    let peaks = |who: &str| {
        log.iter()
            .filter(|(_, m)| m.contains(&format!("the {who}'s stage")) && m.contains("peaks"))
            .count()
    };
    assert_eq!((peaks("drogue"), peaks("main")), (1, 3), "{log:?}");
    // and each of the other events once: line stretches, trigger, release, cuts, touchdown
    for words in [
        "the drogue's line stretch",
        "the main is triggered",
        "the drogue is cut away",
        "the main's line stretch",
        "the main's reefing line 1 cut",
        "the main's reefing line 2 cut",
        "touchdown at",
    ] {
        let n = log.iter().filter(|(_, m)| m.contains(words)).count();
        assert_eq!(n, 1, "{words}: {log:?}");
    }
}
