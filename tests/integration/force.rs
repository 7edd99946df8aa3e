//! ParachuteForce through its C ABI (in-process): the force law against an independent
//! derivation (crates/validation's reference own Eqs. 2, 3 and 8), the opening shock located exactly on a
//! linear input path, line stretch and the deploy trigger, bad inputs, the declared
//! dependencies against what the outputs really depend on, and Model Exchange: its time
//! event, its F_max over accepted points, and the exact coupling with a vehicle ODE, which
//! reproduces Parachute.fmu's descent.

#![allow(non_snake_case)]

use crate::common::calls::serialize;
use crate::common::host::{api, take_log, Api, EventInfo, Fmu};
use parachute::parachute_force_description::{vr, DEPENDENCIES};
use parachute_validation::reference::{Case, Params};

const RHO: f64 = 1.2;

fn initialized(api: &Api) -> Fmu<'_> {
    let mut f = Fmu::new(api);
    f.initialize(None);
    f
}

/// The paper's canopy (Ribbon, 100 kg, sized for 10 m/s), derived independently.
fn paper() -> Params {
    Params::derive(&Case::paper(3, 100.0, 100.0))
}

/// (CDA)(tau) of Eq. 3 with (CDA)_i = 0, written out here.
fn CDA(p: &Params, tau: f64) -> f64 {
    p.CDA0 * (tau / p.t_f).min(1.0).powf(p.beta)
}

/// Relative agreement to 1e-13: the FMU and the reference evaluate the same closed
/// expressions in another order (a few roundings of 1.1e-16 each).
fn close(a: f64, b: f64) -> bool {
    (a - b).abs() <= 1e-13 * b.abs().max(1e-300)
}

#[test]
fn held_inputs_give_the_paper_canopys_drag_and_the_shock_at_the_end_of_filling() {
    let api = api("ParachuteForce");
    let p = paper();
    for h in [0.3, 0.01, 1.7] {
        let mut f = initialized(&api);
        assert!(close(f.get_real(vr::t_f), p.t_f), "t_f pending at t = 0");
        let mut t = 0.0;
        while t < 3.0 {
            assert_eq!(f.do_step(t, h), 0);
            t += h;
            let F_D = 0.5 * RHO * CDA(&p, t) * 100.0 * 100.0;
            assert!(close(f.get_real(vr::F_D), F_D), "h {h} t {t}");
            assert!(close(-f.get_real(vr::F_z), F_D), "F_z opposes v_z");
            assert_eq!([f.get_real(vr::F_x), f.get_real(vr::F_y)], [0.0, 0.0]);
        }
        assert_eq!(f.get_integer(vr::phase), 2);
        // held inputs: F_D grows with (CDA)(t) to its end, t_f, whatever the steps
        assert!(close(f.get_real(vr::t_O), p.t_f), "h {h}");
        assert!(close(f.get_real(vr::F_max), 0.5 * RHO * p.CDA0 * 1e4));
        assert!(close(f.get_real(vr::D0), p.D0) && close(f.get_real(vr::CDA0), p.CDA0));
    }
}

/// The peak of F_D ∝ (t/t_f)·(V0 - k·t)² (beta = 1) on v_z = V0 - k·t, in closed form:
/// dF_D/dt = 0 at t* = V0/(3k).
#[test]
fn the_shock_on_a_linear_input_path_is_the_exact_peak_for_any_step() {
    let api = api("ParachuteForce");
    let p = paper();
    let (V0, k) = (100.0, 60.0);
    let t_star = V0 / (3.0 * k);
    assert!(t_star < p.t_f);
    let F_star = 0.5 * RHO * CDA(&p, t_star) * (V0 - k * t_star).powi(2);
    for h in [1.0, 0.1, 0.037] {
        let mut f = initialized(&api);
        let mut t = 0.0;
        while t < 1.0 - 1e-12 {
            f.set_real(vr::v_z, V0 - k * t);
            assert_eq!(f.set_input_slopes(&[vr::v_z], &[-k]), 0);
            assert_eq!(f.do_step(t, h), 0);
            t += h;
        }
        // bisection to the spacing of doubles in t: t_O to 1e-12 s, F_max to 1e-13
        let (F_max, t_O) = (f.get_real(vr::F_max), f.get_real(vr::t_O));
        assert!((t_O - t_star).abs() < 1e-12, "h {h}: t_O {t_O} vs {t_star}");
        assert!(close(F_max, F_star), "h {h}: F_max {F_max} vs {F_star}");
        // the inputs moved along their line to the end of the last step
        assert!(close(f.get_real(vr::v_z), V0 - k * t));
    }
}

#[test]
fn line_stretch_is_the_first_instant_deploy_is_true_and_a_later_false_changes_nothing() {
    let api = api("ParachuteForce");
    let p = Params::derive(&Case::paper(3, 100.0, 80.0));
    let mut f = Fmu::new(&api);
    assert_eq!(f.set_boolean(vr::deploy, false), 0);
    f.initialize(None);
    f.set_real(vr::v_z, 80.0);
    for k in 0..4 {
        assert_eq!(f.do_step(0.5 * k as f64, 0.5), 0);
        assert_eq!(f.get_real(vr::F_D), 0.0, "stowed");
        assert_eq!(f.get_integer(vr::phase), 0);
    }
    assert_eq!(f.set_boolean(vr::deploy, true), 0);
    // pending: the outputs show line stretch now, at 80 m/s
    assert_eq!(f.get_real(vr::t_ls), 2.0);
    assert!(close(f.get_real(vr::t_f), p.t_f));
    assert_eq!(f.do_step(2.0, 0.25), 0);
    assert_eq!(f.get_integer(vr::phase), 1);
    assert_eq!(f.set_boolean(vr::deploy, false), 0);
    assert_eq!(f.do_step(2.25, 5.0), 0);
    assert_eq!(
        f.get_integer(vr::phase),
        2,
        "a later false does not stow the canopy"
    );
    assert_eq!(f.get_real(vr::t_ls), 2.0);
    assert!(close(f.get_real(vr::F_D), 0.5 * RHO * p.CDA0 * 6400.0));
}

#[test]
fn bad_inputs_are_errors_reset_recovers_and_line_stretch_waits_for_airspeed() {
    let api = api("ParachuteForce");
    let mut f = initialized(&api);
    take_log();
    for (r, v) in [
        (vr::v_x, f64::NAN),
        (vr::v_y, f64::INFINITY),
        (vr::v_z, 2e4),
        (vr::rho, -1e-3),
    ] {
        assert_eq!(f.try_set_real(r, v), 3, "{r} = {v}");
        f.reset();
        f.initialize(None);
    }
    // rho = 0 pulls nothing
    f.set_real(vr::rho, 0.0);
    assert_eq!(f.do_step(0.0, 0.1), 0);
    assert_eq!(f.get_real(vr::F_D), 0.0);
    // a density slope that turns rho negative within the step
    assert_eq!(f.set_input_slopes(&[vr::rho], &[-1.0]), 0);
    take_log();
    assert_eq!(f.do_step(0.1, 0.1), 3);
    let log = take_log();
    assert!(
        log.iter().any(|(_, m)| m.contains("rho would reach -0.1")),
        "{log:?}"
    );
    // line stretch waits for airspeed: stowed while |v| = 0, then at the first step with it
    f.reset();
    f.initialize(None);
    f.set_real(vr::v_z, 0.0);
    assert_eq!(f.do_step(0.0, 0.1), 0);
    assert_eq!(f.get_integer(vr::phase), 0);
    assert_eq!(f.get_real(vr::F_D), 0.0);
    f.set_real(vr::v_z, 50.0);
    assert_eq!(f.do_step(0.1, 0.1), 0);
    assert_eq!(f.get_real(vr::t_ls), 0.1);
    assert!(f.get_real(vr::F_D) > 0.0);
}

const INPUTS: [u32; 4] = [vr::v_x, vr::v_y, vr::v_z, vr::rho];

/// The outputs (Real and `phase`) at the current instant.
fn outputs(f: &mut Fmu) -> Vec<(u32, f64)> {
    DEPENDENCIES
        .iter()
        .map(|(o, _, _)| {
            let v = match *o {
                vr::phase | vr::stage => f.get_integer(*o) as f64,
                vr::in_validity_range => f64::from(u8::from(f.get_boolean(*o))),
                _ => f.get_real(*o),
            };
            (*o, v)
        })
        .collect()
}

/// (output, input) pairs whose output changes when the input is perturbed, at the
/// current instant (deploy and release toggled, each Real input moved away from zero by
/// 1 % + 0.5).
fn observed(f: &mut Fmu) -> Vec<(u32, u32)> {
    let base = outputs(f);
    let mut pairs = Vec::new();
    let mut note = |after: Vec<(u32, f64)>, input: u32| {
        for ((o, a), (_, b)) in base.iter().zip(after) {
            if *a != b {
                pairs.push((*o, input));
            }
        }
    };
    for r in INPUTS {
        let v = f.get_real(r);
        // away from zero: a larger airspeed or density, so that the current instant can
        // become the new maximum (t_O's dependency shows only then)
        f.set_real(r, v * 1.01 + 0.5f64.copysign(v));
        note(outputs(f), r);
        f.set_real(r, v);
    }
    for trigger in [vr::deploy, vr::release] {
        let d = f.get_boolean(trigger);
        assert_eq!(f.set_boolean(trigger, !d), 0);
        note(outputs(f), trigger);
        assert_eq!(f.set_boolean(trigger, d), 0);
    }
    pairs
}

#[test]
fn the_declared_dependencies_are_exactly_what_the_outputs_depend_on() {
    let api = api("ParachuteForce");
    let declared: Vec<(u32, u32)> = DEPENDENCIES
        .iter()
        .flat_map(|(o, ins, _)| ins.iter().map(move |i| (*o, *i)))
        .collect();
    let mut seen = Vec::new();
    // pending line stretch at t = 0, filling at 0.5 s, inflated at 3 s; with a pilot chute
    // (CDA_i > 0), or the force at line stretch would be 0 whatever deploy says
    let mut f = Fmu::new(&api);
    f.set_real(vr::CDA_i, 1.0);
    f.initialize(None);
    let mut now = 0.0;
    // every component non-zero, or F_y = k·v_y would not depend on v_x
    f.set_real(vr::v_x, 3.0);
    f.set_real(vr::v_y, -4.0);
    for t in [0.0, 0.5, 3.0] {
        if t > now {
            assert_eq!(f.do_step(now, t - now), 0);
            now = t;
        }
        seen.extend(observed(&mut f));
    }
    // stowed at t = 1 s (at t = 0 a pending line stretch has t_ls = 0, the stowed value)
    let mut g = Fmu::new(&api);
    assert_eq!(g.set_boolean(vr::deploy, false), 0);
    g.initialize(None);
    assert_eq!(g.do_step(0.0, 1.0), 0);
    seen.extend(observed(&mut g));
    // three reefed stages cut at 0.5, 1 and 1.5 s, each filling in about 0.15 s (n = 2),
    // each seen while it fills and its F_D rises and while it holds its area (its peak's
    // instant then depends on the inputs: a larger F_D is a new peak now)
    let mut r = Fmu::new(&api);
    r.set_real(vr::CDA_i, 1.0);
    r.set_integer(vr::reef_stages, 3);
    let cuts = [vr::reef_time_1, vr::reef_time_2, vr::reef_time_3];
    let fills = [vr::reef_n_1, vr::reef_n_2, vr::reef_n_3];
    for (k, (c, n)) in cuts.into_iter().zip(fills).enumerate() {
        r.set_real(c, 0.5 * (k + 1) as f64);
        r.set_real(n, 2.0);
    }
    r.initialize(None);
    r.set_real(vr::v_x, 3.0);
    r.set_real(vr::v_y, -4.0);
    let mut now = 0.0;
    for t in [0.1, 0.3, 0.6, 0.8, 1.1, 1.3, 1.6, 3.0] {
        assert_eq!(r.do_step(now, t - now), 0);
        now = t;
        seen.extend(observed(&mut r));
    }
    for p in &seen {
        assert!(declared.contains(p), "undeclared dependency {p:?}");
    }
    for p in &declared {
        assert!(seen.contains(p), "declared but never observed: {p:?}");
    }
}

/// What the coupled descent asks of a Model Exchange instance of ParachuteForce in
/// continuous-time mode: this crate's host over the C ABI, or the `fmi` crate's importer.
trait MeHost {
    fn set_time(&mut self, t: f64);
    fn set_v_z(&mut self, v: f64);
    fn get(&mut self, r: u32) -> f64;
    /// fmi2CompletedIntegratorStep (asserting no event is asked for).
    fn completed(&mut self);
    /// The time event: event mode, the event iteration, continuous-time mode again; returns
    /// whether a next time event is defined.
    fn time_event(&mut self) -> bool;
    /// An FMU state of the current point, and setting it back: the time may not go before
    /// an accepted point, so the host looks back at its solution from the start's state.
    type Mark;
    fn mark(&mut self) -> Self::Mark;
    fn rewind(&mut self, mark: &Self::Mark);
}

impl MeHost for Fmu<'_> {
    fn set_time(&mut self, t: f64) {
        set_time(self, t);
    }
    fn set_v_z(&mut self, v: f64) {
        self.set_real(vr::v_z, v);
    }
    fn get(&mut self, r: u32) -> f64 {
        self.get_real(r)
    }
    fn completed(&mut self) {
        completed(self);
    }
    fn time_event(&mut self) -> bool {
        let mut ev = EventInfo::default();
        // SAFETY: no pointers; then a live fmi2EventInfo
        unsafe {
            assert_eq!((self.api.enter_event_mode)(self.c), 0);
            assert_eq!((self.api.new_discrete_states)(self.c, &mut ev), 0);
            assert_eq!((self.api.enter_continuous_time_mode)(self.c), 0);
        }
        ev.next_event_time_defined != 0
    }
    type Mark = *mut std::ffi::c_void;
    fn mark(&mut self) -> Self::Mark {
        let mut h = std::ptr::null_mut();
        // SAFETY: a live instance; `h` is a live handle slot.
        unsafe { assert_eq!((self.api.get_fmu_state)(self.c, &mut h), 0) };
        h
    }
    fn rewind(&mut self, mark: &Self::Mark) {
        // SAFETY: a live instance and a handle `mark` got from it.
        unsafe { assert_eq!((self.api.set_fmu_state)(self.c, *mark), 0) };
    }
}

impl MeHost for fmi::fmi2::instance::InstanceME {
    fn set_time(&mut self, t: f64) {
        fmi::fmi2::instance::ModelExchange::set_time(self, t).unwrap();
    }
    fn set_v_z(&mut self, v: f64) {
        fmi::fmi2::instance::Common::set_real(self, &[vr::v_z], &[v]).unwrap();
    }
    fn get(&mut self, r: u32) -> f64 {
        let mut v = [0.0];
        fmi::fmi2::instance::Common::get_real(self, &[r], &mut v).unwrap();
        v[0]
    }
    fn completed(&mut self) {
        let (mut enter, mut stop) = (false, false);
        fmi::fmi2::instance::ModelExchange::completed_integrator_step(
            self, true, &mut enter, &mut stop,
        )
        .unwrap();
        assert!(!enter && !stop);
    }
    fn time_event(&mut self) -> bool {
        use fmi::fmi2::instance::ModelExchange;
        self.enter_event_mode().unwrap();
        let mut flags = fmi::EventFlags::default();
        self.new_discrete_states(&mut flags).unwrap();
        self.enter_continuous_time_mode().unwrap();
        flags.next_event_time.is_some()
    }
    type Mark = fmi::fmi2::instance::FmuState;
    fn mark(&mut self) -> Self::Mark {
        self.get_fmu_state().unwrap()
    }
    fn rewind(&mut self, mark: &Self::Mark) {
        Result::<_, _>::from(self.set_fmu_state(mark)).unwrap();
    }
}

/// An adaptive RK4 (step doubling, local error 1e-13 of the speed) for the vehicle:
/// dV/dt = g + F_z(t, V)/m, dx/dt = V, with z downwards, F_z from the FMU.
struct Vehicle<H: MeHost> {
    f: H,
    m: f64,
    g: f64,
}

impl<H: MeHost> Vehicle<H> {
    fn rhs(&mut self, t: f64, y: [f64; 2]) -> [f64; 2] {
        self.f.set_time(t);
        self.f.set_v_z(y[0]);
        [self.g + self.f.get(vr::F_z) / self.m, y[0]]
    }

    fn rk4(&mut self, t: f64, y: [f64; 2], h: f64) -> [f64; 2] {
        let add = |y: [f64; 2], k: [f64; 2], s: f64| [y[0] + s * k[0], y[1] + s * k[1]];
        let k1 = self.rhs(t, y);
        let k2 = self.rhs(t + h / 2.0, add(y, k1, h / 2.0));
        let k3 = self.rhs(t + h / 2.0, add(y, k2, h / 2.0));
        let k4 = self.rhs(t + h, add(y, k3, h));
        [0, 1].map(|i| y[i] + h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]))
    }

    /// One accepted step from (t, y) of at most `h`, ending at `t_stop` at the latest;
    /// returns (t, y, the step taken).
    fn step(&mut self, t: f64, y: [f64; 2], mut h: f64, t_stop: f64) -> (f64, [f64; 2], f64) {
        loop {
            let h1 = h.min(t_stop - t);
            let full = self.rk4(t, y, h1);
            let half = self.rk4(t, y, h1 / 2.0);
            let two = self.rk4(t + h1 / 2.0, half, h1 / 2.0);
            if (two[0] - full[0]).abs() <= 1e-13 * two[0].abs() || h1 < 1e-9 {
                let t1 = if h1 == t_stop - t { t_stop } else { t + h1 };
                return (t1, two, h1);
            }
            h = h1 / 2.0;
        }
    }
}

fn set_time(f: &mut Fmu, t: f64) {
    // SAFETY: a live instance; no pointers.
    assert_eq!(unsafe { (f.api.set_time)(f.c, t) }, 0);
}

fn completed(f: &mut Fmu) {
    let (mut enter, mut stop) = (0, 0);
    // SAFETY: two live outputs.
    let s = unsafe { (f.api.completed_integrator_step)(f.c, 1, &mut enter, &mut stop) };
    assert_eq!((s, enter, stop), (0, 0, 0));
}

fn event_iteration(f: &mut Fmu) -> EventInfo {
    let mut info = EventInfo::default();
    // SAFETY: a live fmi2EventInfo.
    assert_eq!(unsafe { (f.api.new_discrete_states)(f.c, &mut info) }, 0);
    info
}

/// A Model Exchange instance of this crate's in-process ParachuteForce, in continuous-time
/// mode, after checking its first event iteration: the time event t_ls + t_f, and deploy
/// refused in continuous-time mode.
fn in_process_me(api: &Api) -> Fmu<'_> {
    let mut f = Fmu::new_me(api);
    f.initialize(None);
    let info = event_iteration(&mut f);
    assert_eq!(info.next_event_time_defined, 1);
    assert_eq!(
        info.next_event_time,
        f.get_real(vr::t_f),
        "the time event is t_ls + t_f"
    );
    f.enter_continuous_time();
    // deploy is a discrete input: not in continuous-time mode
    assert_eq!(f.set_boolean(vr::deploy, false), 3);
    f.reset();
    f.initialize(None);
    event_iteration(&mut f);
    f.enter_continuous_time();
    f
}

/// The coupled descent in Model Exchange: (F_max, t_O, t_steady, x_steady) located on the
/// host's own solution (F_max where dF_D/dt vanishes next to the largest accepted F_D,
/// t_steady by bisection on the steady criterion with SF = 1.01, V_t from the FMU's (CDA)0),
/// and F_max as the FMU reports it over the accepted points.
fn coupled_descent<H: MeHost>(f: H) -> ([f64; 4], f64) {
    let (m, g) = (100.0, 9.81);
    let mut v = Vehicle { f, m, g };
    let t_f = v.f.get(vr::t_f);
    let V_t = (2.0 * m * g / (RHO * v.f.get(vr::CDA0))).sqrt();
    let mut nodes = vec![(0.0, [100.0, 0.0])];
    let start = v.f.mark();
    let mut h = 1e-4;
    let mut F_at_points = 0.0f64;
    while nodes.last().unwrap().0 < 8.0 {
        let (t, y) = *nodes.last().unwrap();
        let stop = if t < t_f { t_f } else { 8.0 };
        let (t1, y1, h1) = v.step(t, y, 2.0 * h, stop);
        h = h1;
        nodes.push((t1, y1));
        v.rhs(t1, y1);
        v.f.completed();
        F_at_points = F_at_points.max(v.f.get(vr::F_D));
        if t1 == t_f {
            assert!(!v.f.time_event(), "no event after t_f");
        }
    }
    // the FMU's F_max is the largest F_D over the accepted points
    assert_eq!(v.f.get(vr::F_max), F_at_points);
    v.f.rewind(&start);
    let F: Vec<f64> = nodes.iter().map(|&(t, y)| F_D(&mut v, t, y)).collect();
    let k = (0..F.len()).max_by(|&a, &b| F[a].total_cmp(&F[b])).unwrap();
    let (mut F_max, mut t_O) = (F[k], nodes[k].0);
    for j in [k.saturating_sub(1), k] {
        if j + 1 < nodes.len() {
            let (t, y) = nodes[j];
            if let Some((tp, Fp)) = peak(&mut v, t, y, nodes[j + 1].0 - t) {
                if Fp > F_max {
                    (F_max, t_O) = (Fp, tp);
                }
            }
        }
    }
    let steady = |y: [f64; 2]| (y[0] / V_t - 1.0).abs() <= 0.01;
    let s = (1..nodes.len())
        .find(|&j| nodes[j].0 >= t_f && steady(nodes[j].1))
        .unwrap();
    let (t, y) = nodes[s - 1];
    let (mut lo, mut hi) = (t.max(t_f), nodes[s].0);
    for _ in 0..80 {
        let mid = 0.5 * (lo + hi);
        if steady(v.rk4(t, y, mid - t)) {
            hi = mid;
        } else {
            lo = mid;
        }
    }
    let x_steady = v.rk4(t, y, hi - t)[1];
    ([F_max, t_O, hi, x_steady], F_at_points)
}

/// F_D at (t, y).
fn F_D<H: MeHost>(v: &mut Vehicle<H>, t: f64, y: [f64; 2]) -> f64 {
    v.rhs(t, y);
    v.f.get(vr::F_D)
}

/// dF_D/dt \[N/s\] at the RK4 substep `s` from (t, y): ½·rho·(CDA'·V² + 2·CDA·V·V'), with
/// V' from the vehicle's equation and CDA' a central difference of the FMU's CDA output
/// (a function of time alone; for beta = 1 linear while filling, so the difference is exact
/// but for rounding, about 1e-16·CDA/DT relative).
fn dF_D<H: MeHost>(v: &mut Vehicle<H>, t: f64, y: [f64; 2], s: f64) -> f64 {
    const DT: f64 = 1e-6;
    let ys = v.rk4(t, y, s);
    let mut CDA_at = |t: f64| {
        v.f.set_time(t);
        v.f.get(vr::CDA)
    };
    let dCDA = (CDA_at(t + s + DT) - CDA_at(t + s - DT)) / (2.0 * DT);
    let a = v.rhs(t + s, ys)[0];
    let CDA = v.f.get(vr::CDA);
    0.5 * RHO * (dCDA * ys[0] * ys[0] + 2.0 * CDA * ys[0] * a)
}

/// The peak of F_D in the RK4 substeps of (t, t + h), where dF_D/dt falls through zero,
/// by bisection on dF_D/dt; None if it does not change sign there.
fn peak<H: MeHost>(v: &mut Vehicle<H>, t: f64, y: [f64; 2], h: f64) -> Option<(f64, f64)> {
    let (mut lo, mut hi) = (0.0, h);
    if !(dF_D(v, t, y, lo) > 0.0 && dF_D(v, t, y, hi) < 0.0) {
        return None;
    }
    for _ in 0..80 {
        let mid = 0.5 * (lo + hi);
        if dF_D(v, t, y, mid) > 0.0 {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    let s = 0.5 * (lo + hi);
    let ys = v.rk4(t, y, s);
    Some((t + s, F_D(v, t + s, ys)))
}

/// A reefed ParachuteForce in Model Exchange on the paper's payload (the vehicle of
/// [`Vehicle`], the host stepping exactly onto every time event: each fill end and cut) is
/// Parachute.fmu's reefed descent with the same stages (two reefed stages: the first fills
/// before its cut at 1 s, the second is cut while filling at 1.3 s). At every accepted
/// point V, x, F_D, (CDA) and the stage agree within 1e-8 (both solve the same ODE to about
/// 1e-12: Parachute's rtol, the host's local 1e-13; the stages' filling times come from
/// the airspeed at their starts, as accurate), and each stage's peak over the accepted
/// points is the largest of Parachute's F_D at them to the same 1e-8.
#[test]
fn a_reefed_force_on_the_payload_is_parachutes_reefed_descent() {
    use parachute::parachute_description::vr as pvr;
    let close = |a: f64, b: f64| (a - b).abs() <= 1e-8 * b.abs().max(1e-3);
    let (fapi, papi) = (api("ParachuteForce"), api("Parachute"));
    let mut f = Fmu::new_me(&fapi);
    let mut p = Fmu::new(&papi);
    f.set_integer(vr::reef_stages, 2);
    p.set_integer(pvr::reef_stages, 2);
    for ((a, b), x) in [
        ((vr::reef_time_1, pvr::reef_time_1), 1.0),
        ((vr::reef_time_2, pvr::reef_time_2), 1.3),
        ((vr::reef_n_1, pvr::reef_n_1), 3.0),
    ] {
        f.set_real(a, x);
        p.set_real(b, x);
    }
    f.initialize(None);
    p.initialize(None);
    let mut info = event_iteration(&mut f);
    f.enter_continuous_time();
    let mut v = Vehicle {
        f,
        m: 100.0,
        g: 9.81,
    };
    let (mut t, mut y, mut h) = (0.0, [100.0, 0.0], 1e-4);
    let (mut peaks, mut events) = ([0.0f64; 4], 0);
    let mut stage = 1;
    while t < 6.0 {
        let defined = info.next_event_time_defined != 0;
        let stop = if defined {
            info.next_event_time.min(6.0)
        } else {
            6.0
        };
        let t0 = t;
        (t, y, h) = v.step(t, y, 2.0 * h, stop);
        v.rhs(t, y);
        v.f.completed();
        if defined && t == info.next_event_time {
            events += 1;
            // SAFETY: no pointers.
            assert_eq!(unsafe { (v.f.api.enter_event_mode)(v.f.c) }, 0);
            info = event_iteration(&mut v.f);
            v.f.enter_continuous_time();
        }
        assert_eq!(p.do_step(t0, t - t0), 0);
        let what = format!("t = {t}");
        assert!(close(y[0], p.get_real(pvr::V)), "V at {what}");
        assert!(close(y[1], p.get_real(pvr::x)), "x at {what}");
        let F = p.get_real(pvr::F_D);
        assert!(close(v.f.get_real(vr::F_D), F), "F_D at {what}");
        assert!(
            close(v.f.get_real(vr::CDA), p.get_real(pvr::CDA)),
            "CDA at {what}"
        );
        let now = p.get_integer(pvr::stage);
        assert_eq!(v.f.get_integer(vr::stage), now, "stage at {what}");
        // a cut's instant belongs to both stages
        for k in [stage, now] {
            peaks[k as usize - 1] = peaks[k as usize - 1].max(F);
        }
        stage = now;
    }
    // the fill ends of the first and last stages and the two cuts
    assert_eq!((events, stage), (4, 3));
    let force_peaks = [vr::F_max_1, vr::F_max_2, vr::F_max_3].map(|r| v.f.get_real(r));
    for (k, (got, want)) in force_peaks.iter().zip(peaks).enumerate() {
        assert!(close(*got, want), "stage {}: {got} vs {want}", k + 1);
    }
}

/// Release (cut-away) through the C ABI in Co-Simulation: from the step it is set the
/// force is exactly 0 for good (a later false changes nothing), phase is 4, and F_max and
/// the stage's peak keep what they saw; released before line stretch, the canopy never
/// opens (logEvents says so, and deploy later changes nothing).
#[test]
fn a_released_canopy_pulls_nothing_for_good() {
    let api = api("ParachuteForce");
    let mut f = initialized(&api);
    assert_eq!(f.do_step(0.0, 0.6), 0);
    let kept = [vr::F_max, vr::t_O, vr::F_max_1, vr::t_O_1].map(|r| f.get_real(r));
    assert!(kept[0] > 0.0);
    assert_eq!(f.set_boolean(vr::release, true), 0);
    f.logging(&[]);
    // pending: the outputs already show it, before the step commits it
    assert_eq!(f.get_real(vr::F_z), 0.0);
    assert_eq!(f.get_integer(vr::phase), 4);
    take_log();
    assert_eq!(f.do_step(0.6, 0.4), 0);
    assert!(take_log()
        .iter()
        .any(|(_, m)| m.contains("released (cut away) at t = 0.6 s")));
    assert_eq!(f.set_boolean(vr::release, false), 0);
    assert_eq!(f.do_step(1.0, 2.0), 0);
    for r in [vr::F_x, vr::F_y, vr::F_z, vr::F_D, vr::CDA] {
        assert_eq!(f.get_real(r), 0.0, "{r}");
    }
    assert_eq!((f.get_integer(vr::phase), f.get_integer(vr::stage)), (4, 1));
    let now = [vr::F_max, vr::t_O, vr::F_max_1, vr::t_O_1].map(|r| f.get_real(r));
    assert_eq!(now, kept);
    let mut g = Fmu::new(&api);
    assert_eq!(g.set_boolean(vr::deploy, false), 0);
    assert_eq!(g.set_boolean(vr::release, true), 0);
    g.initialize(None);
    assert_eq!(g.do_step(0.0, 0.5), 0);
    assert_eq!(g.set_boolean(vr::deploy, true), 0);
    assert_eq!(g.do_step(0.5, 1.0), 0);
    assert_eq!(
        (
            g.get_real(vr::t_ls),
            g.get_real(vr::F_D),
            g.get_real(vr::F_max)
        ),
        (0.0, 0.0, 0.0)
    );
    assert_eq!((g.get_integer(vr::phase), g.get_integer(vr::stage)), (4, 0));
}

/// Checks a coupled descent against Parachute.fmu's.
fn is_parachutes_descent(([F_max, t_O, t_steady, x_steady], F_points): ([f64; 4], f64)) {
    use parachute::parachute_description::vr as pvr;
    let papi = api("Parachute");
    let mut p = Fmu::new(&papi);
    p.initialize(None);
    assert_eq!(p.do_step(0.0, 8.0), 0);
    // both solve the same ODE to ~1e-12 (Parachute's rtol, the host's local 1e-13); the
    // located events are as accurate as the solutions near them: 1e-8 leaves the peak's
    // flatness room (F_max to second order, t_O to first order of the error)
    for (name, got, r) in [
        ("F_max", F_max, pvr::F_max),
        ("t_O", t_O, pvr::t_O),
        ("t_steady", t_steady, pvr::t_steady),
        ("x_steady", x_steady, pvr::x_steady),
    ] {
        let want = p.get_real(r);
        assert!(
            (got - want).abs() <= 1e-8 * want.abs(),
            "{name}: coupled {got} vs Parachute {want}"
        );
    }
    assert!(F_points <= F_max && F_points > 0.99 * F_max);
}

#[test]
fn model_exchange_coupled_with_the_vehicle_is_parachutes_descent() {
    let api = api("ParachuteForce");
    is_parachutes_descent(coupled_descent(in_process_me(&api)));
}

/// The same through the `fmi` crate's Model Exchange import of the packaged FMU.
#[test]
fn the_fmi_crates_import_coupled_with_the_vehicle_is_parachutes_descent() {
    use fmi::fmi2::instance::{Common, ModelExchange};
    let Some(path) = crate::common::artifact::packaged("ParachuteForce") else {
        return;
    };
    let import: fmi::fmi2::import::Fmi2Import =
        fmi::import::from_path(path).expect("import ParachuteForce.fmu");
    let mut me = import.instantiate_me("me", false, false).unwrap();
    Common::setup_experiment(&mut me, None, 0.0, None).unwrap();
    Common::enter_initialization_mode(&mut me).unwrap();
    Common::exit_initialization_mode(&mut me).unwrap();
    let mut flags = fmi::EventFlags::default();
    me.new_discrete_states(&mut flags).unwrap();
    assert_eq!(flags.next_event_time, Some(MeHost::get(&mut me, vr::t_f)));
    me.enter_continuous_time_mode().unwrap();
    is_parachutes_descent(coupled_descent(me));
}

/// Run `i` of the thread test: its own mass, deploy time and input path, every step's F and
/// the final F_max and t_O, as bits.
fn threaded_run(api: &Api, i: usize) -> Vec<u64> {
    let mut f = Fmu::new(api);
    f.set_real(vr::m, 20.0 + 7.0 * i as f64);
    assert_eq!(f.set_boolean(vr::deploy, false), 0);
    f.initialize(None);
    let h = 0.01;
    let mut bits = Vec::with_capacity(1000);
    let mut out = [0.0; 3];
    for k in 0..300 {
        let t = k as f64 * h;
        if k == i % 50 {
            assert_eq!(f.set_boolean(vr::deploy, true), 0);
        }
        f.set_real(vr::v_x, 5.0 + (i % 7) as f64);
        f.set_real(vr::v_z, 100.0 - 20.0 * t);
        assert_eq!(f.set_input_slopes(&[vr::v_z], &[-20.0]), 0);
        assert_eq!(f.do_step(t, h), 0);
        assert_eq!(f.get_reals(&[vr::F_x, vr::F_z, vr::F_D], &mut out), 0);
        bits.extend(out.map(f64::to_bits));
    }
    bits.extend([f.get_real(vr::F_max), f.get_real(vr::t_O)].map(f64::to_bits));
    bits
}

#[test]
fn four_threads_of_fifty_instances_match_a_serial_run_bit_for_bit() {
    crate::threads::threads_match_serial(&api("ParachuteForce"), 4, 50, threaded_run);
}

/// The payload's fields (the layer's header, then ParachuteForceModel::save).
fn force_fields(payload: &[u8]) -> Vec<crate::state_fuzz::Field> {
    use crate::state_fuzz::{header_and_params, Field};
    let (mut f, params, mut at) =
        header_and_params(&parachute::parachute_force_description::VARIABLES);
    f.extend(params.iter().map(|(_, field)| *field));
    let mut add = |f: &mut Vec<Field>, k: fn(usize) -> Field, n: usize| {
        f.push(k(at));
        at += n;
        at
    };
    for _ in 0..8 {
        add(&mut f, Field::F64, 8); // v, rho, their slopes
    }
    add(&mut f, Field::Bool, 1); // deploy
    add(&mut f, Field::Bool, 1); // release
    add(&mut f, Field::F64, 8); // start time
    add(&mut f, Field::F64, 8); // t
    let mut end = add(&mut f, Field::U32, 4); // interface
    if end < payload.len() {
        add(&mut f, Field::Bool, 1);
        for _ in 0..4 {
            add(&mut f, Field::F64, 8); // t_ls, airspeed, F_max, t_O
        }
        add(&mut f, Field::U32, 4); // the stage
        for _ in 0..4 * 2 * 2 {
            add(&mut f, Field::F64, 8); // each stage's start (area, airspeed) and peak
        }
        add(&mut f, Field::Bool, 1); // released
        end = add(&mut f, Field::F64, 8); // when
    }
    assert_eq!(end, payload.len(), "the fuzzer's layout is the model's");
    f
}

/// Seeds: states before initialization, stowed, filling (with input slopes), inflated, and
/// Model Exchange after its event iteration.
fn force_seeds(api: &Api) -> Vec<(Vec<u8>, bool)> {
    let mut out = Vec::new();
    let mut f = Fmu::new(api);
    out.push((serialize(f.api, f.c), false));
    assert_eq!(f.set_boolean(vr::deploy, false), 0);
    f.initialize(None);
    assert_eq!(f.do_step(0.0, 0.5), 0);
    out.push((serialize(f.api, f.c), false));
    assert_eq!(f.set_boolean(vr::deploy, true), 0);
    f.set_real(vr::v_x, 4.0);
    assert_eq!(f.set_input_slopes(&[vr::v_z, vr::rho], &[-5.0, -0.01]), 0);
    assert_eq!(f.do_step(0.5, 0.3), 0);
    assert_eq!(f.set_input_slopes(&[vr::v_z], &[-5.0]), 0);
    out.push((serialize(f.api, f.c), false));
    assert_eq!(f.do_step(0.8, 3.0), 0);
    out.push((serialize(f.api, f.c), false));
    let mut m = Fmu::new_me(api);
    m.initialize(None);
    event_iteration(&mut m);
    out.push((serialize(m.api, m.c), true));
    out.extend(reefed_seeds(api));
    out
}

/// Reefed seeds: a canopy with two reefed stages (cut at 0.5 and 1 s after line stretch,
/// each filling in about 0.15 s: n = 2) in Co-Simulation while a stage fills, while one holds,
/// inflated and then released; and one in Model Exchange after its first events.
fn reefed_seeds(api: &Api) -> Vec<(Vec<u8>, bool)> {
    let reefed = |f: &mut Fmu| {
        f.set_integer(vr::reef_stages, 2);
        for (c, n, t) in [
            (vr::reef_time_1, vr::reef_n_1, 0.5),
            (vr::reef_time_2, vr::reef_n_2, 1.0),
        ] {
            f.set_real(c, t);
            f.set_real(n, 2.0);
        }
        f.initialize(None);
    };
    let mut out = Vec::new();
    let mut f = Fmu::new(api);
    reefed(&mut f);
    let mut t = 0.0;
    for h in [0.1, 0.3, 0.3, 0.4, 2.0] {
        assert_eq!(f.do_step(t, h), 0);
        t += h;
        out.push((serialize(f.api, f.c), false));
    }
    assert_eq!(f.set_boolean(vr::release, true), 0);
    assert_eq!(f.do_step(t, 0.5), 0);
    out.push((serialize(f.api, f.c), false));
    let mut m = Fmu::new_me(api);
    reefed(&mut m);
    event_iteration(&mut m);
    out.push((serialize(m.api, m.c), true));
    out
}

/// `seed` with the field `k` places from the end of its payload set to `v` (an f64 field,
/// or a u32 one that takes `v` as an integer), framed anew.
fn with_field_from_end(seed: &[u8], k: usize, v: f64) -> Vec<u8> {
    use crate::state_fuzz::Field;
    use parachute::fmi::bytes;
    use parachute::parachute_force_description::GUID;
    let mut payload = bytes::unframe(GUID, seed).unwrap().to_vec();
    let fields = force_fields(&payload);
    match fields[fields.len() - k] {
        Field::F64(at) => payload[at..at + 8].copy_from_slice(&f64::to_le_bytes(v)),
        Field::U32(at) => payload[at..at + 4].copy_from_slice(&(v as u32).to_le_bytes()),
        Field::Bool(at) => payload[at] = u8::from(v != 0.0),
        _ => panic!("field {k} from the end is neither f64, u32 nor bool"),
    }
    bytes::frame(GUID, &payload)
}

/// Deserializes `data` into a new Co-Simulation instance: the status and the log.
fn deserialized(api: &Api, data: &[u8]) -> (i32, Vec<(i32, String)>) {
    let f = Fmu::new(api);
    let mut s: *mut std::ffi::c_void = std::ptr::null_mut();
    take_log();
    // SAFETY: a live instance and a live buffer of its length.
    let status =
        unsafe { (api.deserialize_fmu_state)(f.c, data.as_ptr().cast(), data.len(), &mut s) };
    if status == 0 {
        // SAFETY: `s` is the instance's state.
        unsafe { (api.free_fmu_state)(f.c, &mut s) };
    }
    (status, take_log())
}

/// The element's rules for a serialized state, each on its own: a line stretch lies within
/// [start time, t] and has a positive airspeed, t_O lies within [0, t - t_ls], a stowed
/// element has no opening shock, the stage is one of the design's with the starts and
/// peaks its stages can give, and a release lies within the run (after line stretch for a
/// canopy that opened); a stowed element as written (no line stretch, airspeed, F_max and
/// t_O 0) restores.
#[test]
fn a_serialized_line_stretch_outside_the_run_or_without_airspeed_is_refused() {
    let api = api("ParachuteForce");
    let seeds = force_seeds(&api);
    let (stowed, inflated) = (&seeds[1].0, &seeds[3].0); // inflated: line stretch at 0.5 s, now 3.8 s
    assert_eq!(deserialized(&api, stowed).0, 0, "a stowed state restores");
    // reefed, released at 3.1 s after a line stretch at 0 (start time 0), now 3.6 s
    let released = &seeds[10].0;
    // reefed, in stage 2 (cut at 0.5 s), now 0.7 s; stage 1 reached reef_ratio_1·(CDA)0
    let second = &seeds[7].0;
    assert_eq!(
        deserialized(&api, second).0,
        0,
        "a second stage's state restores"
    );
    let reach = 0.1 * initialized(&api).get_real(vr::CDA0);
    assert_eq!(
        deserialized(&api, released).0,
        0,
        "a released state restores"
    );
    // the fields from the end: when released (1), released (2), each stage's peak and
    // instant (stage 1's at 10 and 9, ..., stage 4's at 4 and 3), each stage's start area
    // and airspeed (stage 1's at 18 and 17, stage 2's at 16 and 15, ...), the stage (19),
    // t_O (20), F_max (21), airspeed (22), t_ls (23)
    for (seed, k, v, words) in [
        (inflated, 23, -1.0, "line stretch outside"),
        (inflated, 23, 10.0, "line stretch outside"),
        (inflated, 22, -100.0, "non-positive airspeed"),
        (inflated, 22, 0.0, "non-positive airspeed"),
        // a denormal airspeed: |v|² underflows and the canopy would stay stowed
        (inflated, 22, 1e-170, "underflows to 0"),
        (inflated, 20, 3.5, "t_O outside"), // t - t_ls = 3.3
        (stowed, 21, 5.0, "opening shock before line stretch"),
        (stowed, 20, 0.1, "opening shock before line stretch"),
        (inflated, 19, 1.0, "a stage the design does not have"),
        (stowed, 19, 1.0, "a stage before line stretch"),
        (inflated, 16, 1.0, "a start or a peak of a stage to come"),
        (inflated, 18, 0.5, "did not start at line stretch"),
        (inflated, 9, 3.5, "peak outside the stage"),
        (inflated, 8, 5.0, "a start or a peak of a stage to come"),
        (stowed, 10, 5.0, "a stage before line stretch"),
        (inflated, 1, 1.0, "a release time without release"),
        (inflated, 2, 1.0, "a release before line stretch"),
        (
            second,
            16,
            1.01 * reach,
            "another area than the one before had at its cut",
        ),
        (second, 15, 0.0, "without airspeed"),
        (released, 1, 3.7, "a release outside [start time, t]"),
        (released, 1, -0.5, "a release outside [start time, t]"),
        // the fields before the element: the interface code (25: 1 is Model Exchange), t (26)
        (inflated, 25, 1.0, "cannot be in"),
        (inflated, 26, -1.0, "before its start time"),
    ] {
        let (status, log) = deserialized(&api, &with_field_from_end(seed, k, v));
        assert_eq!(status, 3, "field {k} = {v}");
        assert!(log.iter().any(|(_, m)| m.contains(words)), "{v}: {log:?}");
    }
}

/// Input derivatives hold for one step: after it the inputs stand at the end of their lines
/// and the next step, with no new derivatives, holds them.
#[test]
fn input_slopes_last_one_step_and_leave_the_inputs_at_their_ends() {
    let api = api("ParachuteForce");
    let mut f = initialized(&api);
    f.set_real(vr::v_z, 100.0);
    assert_eq!(
        f.set_input_slopes(&[vr::v_x, vr::v_z, vr::rho], &[2.0, -10.0, -0.01]),
        0
    );
    assert_eq!(f.do_step(0.0, 0.5), 0);
    // 0 + 2·0.5, 100 - 10·0.5 and 1.2 - 0.01·0.5, each one rounding
    let ends = [(vr::v_x, 1.0), (vr::v_z, 95.0), (vr::rho, 1.2 - 0.005)];
    for (r, want) in ends {
        assert!((f.get_real(r) - want).abs() <= 1e-15 * want, "vr {r}");
    }
    let F_D = f.get_real(vr::F_D);
    assert_eq!(f.do_step(0.5, 0.5), 0);
    for (r, want) in ends {
        assert!(
            (f.get_real(r) - want).abs() <= 1e-15 * want,
            "vr {r} after a held step"
        );
    }
    // held inputs: F_D grows with (CDA)(t) only
    let p = paper();
    let q = 1.0 + 95.0 * 95.0;
    let want = 0.5 * 1.195 * CDA(&p, 1.0) * q;
    assert!(
        close(f.get_real(vr::F_D), want) && F_D <= want,
        "{} vs {want}",
        f.get_real(vr::F_D)
    );
}

/// Every Real of ParachuteForce through one instance: fmi2OK with finite values, or fmi2Error.
fn all_reals_finite_or_refused(f: &mut Fmu) -> bool {
    use parachute::fmi::vars::VarType;
    let vrs: Vec<u32> = parachute::parachute_force_description::VARIABLES
        .iter()
        .filter(|v| v.ty == VarType::Real)
        .map(|v| v.vr)
        .collect();
    let mut out = vec![0.0; vrs.len()];
    match f.get_reals(&vrs, &mut out) {
        0 => {
            assert!(out.iter().all(|v| v.is_finite()), "non-finite with fmi2OK");
            true
        }
        s => {
            assert_eq!(s, 3);
            false
        }
    }
}

/// The state fuzzer of state_fuzz.rs over ParachuteForce's states: one to three fields set to
/// hostile or plausible values, the frame made anew; each case deserialized into an instance
/// of its interface, and an accepted state set, read and (Co-Simulation) stepped.
#[test]
fn crafted_parachute_force_states_are_refused_or_run_finite() {
    let api = api("ParachuteForce");
    let seeds = force_seeds(&api);
    fuzz_force_states(
        "ParachuteForce states",
        &seeds,
        0x9e37_79b9_7f4a_7c15,
        |data, me| {
            let mut f = if me {
                Fmu::new_me(&api)
            } else {
                Fmu::new(&api)
            };
            let mut s: *mut std::ffi::c_void = std::ptr::null_mut();
            take_log();
            // SAFETY: a live instance and a live buffer of its length.
            let status = unsafe {
                (api.deserialize_fmu_state)(f.c, data.as_ptr().cast(), data.len(), &mut s)
            };
            let case = if status != 0 {
                assert_eq!(status, 3);
                Outcome::Refused
            } else {
                // SAFETY: `s` is the instance's state.
                assert_eq!(unsafe { (api.set_fmu_state)(f.c, s) }, 0);
                all_reals_finite_or_refused(&mut f);
                let mut t = f64::NAN;
                // SAFETY: a live instance and an output.
                if !me && unsafe { (api.get_real_status)(f.c, 2, &mut t) } != 0 {
                    t = f64::NAN; // not StepComplete
                }
                step_once(
                    &mut f,
                    t,
                    |f, t| f.do_step(t, 0.25),
                    all_reals_finite_or_refused,
                )
            };
            no_panic(&take_log());
            case
        },
    );
}

/// What one fuzz case came to: its state refused, accepted, or accepted and stepped.
enum Outcome {
    Refused,
    Accepted,
    Stepped,
}

/// Instance `f` of an accepted state at time `t` (NaN: not one to step), stepped once by
/// `step` (its status) and read by `read` (whether fmi2OK or fmi3OK, with finite values).
fn step_once<F>(
    f: &mut F,
    t: f64,
    step: impl FnOnce(&mut F, f64) -> i32,
    read: impl FnOnce(&mut F) -> bool,
) -> Outcome {
    if t.is_nan() {
        return Outcome::Accepted;
    }
    // a Warning (a line stretch or cut outside Eq. 2's airspeeds) steps like OK
    let s = step(f, t);
    assert!(s <= 1 || s == 3, "status {s}");
    if s <= 1 && read(f) {
        Outcome::Stepped
    } else {
        Outcome::Accepted
    }
}

fn no_panic(log: &[(i32, String)]) {
    assert!(
        !log.iter().any(|(_, m)| m.contains("internal error")),
        "{log:?}"
    );
}

/// The state fuzzer of state_fuzz.rs over ParachuteForce's states, for either FMI version:
/// each case a seed (with whether it is Model Exchange) with one to three fields set to
/// hostile or plausible values and the frame made anew, which `run` deserializes into an
/// instance of its interface and, if accepted, sets, reads and (Co-Simulation) steps.
/// Both answers must occur, and accepted states that ran.
fn fuzz_force_states(
    what: &str,
    seeds: &[(Vec<u8>, bool)],
    rng: u64,
    mut run: impl FnMut(&[u8], bool) -> Outcome,
) {
    use crate::state_fuzz::{mutate, Rng};
    use parachute::fmi::bytes;
    use parachute::parachute_force_description::GUID;
    let cases: usize = std::env::var("PARACHUTE_STATE_FUZZ_CASES")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(20_000)
        / 4;
    assert!(cases > 0, "no cases");
    let mut rng = Rng(rng);
    let (mut accepted, mut refused, mut stepped) = (0, 0, 0);
    for k in 0..cases {
        let (seed, me) = &seeds[k % seeds.len()];
        let mut payload = bytes::unframe(GUID, seed).unwrap().to_vec();
        let fields = force_fields(&payload);
        for _ in 0..1 + rng.below(3) {
            mutate(&mut payload, fields[rng.below(fields.len())], &mut rng);
        }
        match run(&bytes::frame(GUID, &payload), *me) {
            Outcome::Refused => refused += 1,
            Outcome::Accepted => accepted += 1,
            Outcome::Stepped => {
                accepted += 1;
                stepped += 1;
            }
        }
    }
    eprintln!("{what}: {cases} cases, {accepted} accepted, {refused} refused, {stepped} stepped");
    assert!(accepted >= cases / 10 && refused >= cases / 10 && stepped >= cases / 20);
}

/// ParachuteForce's FMI 3.0 states of every kind: Co-Simulation instantiated, stowed in Step
/// Mode, deployed while filling (with input slopes), inflated, in Event Mode (eventModeUsed),
/// and Model Exchange after its event iteration; each with whether it is Model Exchange.
fn fmi3_force_seeds(api: &crate::common::host3::Api3) -> Vec<(Vec<u8>, bool)> {
    use crate::common::host3::Fmu3;
    use crate::state_fuzz::fmi3::serialize;
    let mut out = Vec::new();
    let mut f = Fmu3::new(api, false);
    out.push((serialize(&f), false));
    // SAFETY: a live instance, one value reference and one value.
    assert_eq!(unsafe { (api.set_boolean)(f.c, &vr::deploy, 1, &0, 1) }, 0);
    f.initialize(false);
    assert_eq!(f.do_step(0.0, 0.5), 0);
    out.push((serialize(&f), false));
    // SAFETY: as above.
    assert_eq!(unsafe { (api.set_boolean)(f.c, &vr::deploy, 1, &1, 1) }, 0);
    assert_eq!(f.set_float64(vr::v_x, 4.0), 0);
    assert_eq!(f.do_step(0.5, 0.3), 0);
    out.push((serialize(&f), false));
    assert_eq!(f.do_step(0.8, 3.0), 0);
    out.push((serialize(&f), false));
    let mut e = Fmu3::with_events(api);
    e.enter_initialization();
    // SAFETY: a live instance.
    assert_eq!(unsafe { (api.exit_initialization_mode)(e.c) }, 0);
    out.push((serialize(&e), false)); // Event Mode
    let mut m = Fmu3::new(api, true);
    m.initialize(true);
    out.push((serialize(&m), true));
    out
}

/// The state fuzzer through FMI 3.0's functions: ParachuteForce's FMI 3.0 states with one to
/// three fields set to hostile or plausible values, the frame made anew; each case
/// deserialized into an FMI 3.0 instance of its interface, and an accepted state set, read
/// (fmi3OK with finite values, or fmi3Error) and, in Co-Simulation, stepped.
#[test]
fn fmi3_crafted_parachute_force_states_are_refused_or_run_finite() {
    use crate::common::host3::{api3, take_log, Fmu3};
    use parachute::fmi::vars::VarType;
    use parachute::parachute_force_description::VARIABLES;
    let api = api3("ParachuteForce");
    let seeds = fmi3_force_seeds(&api);
    let vrs: Vec<u32> = VARIABLES
        .iter()
        .filter(|v| v.ty == VarType::Real)
        .map(|v| v.vr)
        .collect();
    let read_all = |f: &mut Fmu3| {
        let mut out = vec![0.0; vrs.len()];
        let s = f.get_float64s(&vrs, &mut out);
        assert!(s == 0 || s == 3, "status {s}");
        assert!(
            s != 0 || out.iter().all(|v| v.is_finite()),
            "non-finite with fmi3OK"
        );
        s == 0
    };
    let force = crate::common::subject::Subject::force();
    let what = "ParachuteForce FMI 3.0 states";
    fuzz_force_states(what, &seeds, 0x94d0_49bb_1331_11eb, |data, me| {
        let mut f = Fmu3::new(&api, me);
        let mut s: *mut std::ffi::c_void = std::ptr::null_mut();
        take_log();
        // SAFETY: a live instance and a live buffer of its length.
        let status = unsafe { (api.deserialize_fmu_state)(f.c, data.as_ptr(), data.len(), &mut s) };
        let case = if status != 0 {
            assert_eq!(status, 3);
            Outcome::Refused
        } else {
            // SAFETY: `s` is the instance's state.
            assert_eq!(unsafe { (api.set_fmu_state)(f.c, s) }, 0);
            read_all(&mut f);
            let t = if me {
                f64::NAN
            } else {
                crate::common::calls3::time_of(&force, f.c)
            };
            step_once(&mut f, t, |f, t| f.do_step(t, 0.25), read_all)
        };
        no_panic(&take_log());
        case
    });
}

#[test]
fn a_step_along_which_an_input_leaves_its_range_is_refused() {
    let api = api("ParachuteForce");
    let mut f = initialized(&api);
    take_log();
    // v_z = 100 and rho = 1.2 at the start; the slopes of the reproducers
    for (r, slope, t, h, words) in [
        (vr::v_z, 1e6, 0.0, 1.0, "v_z would reach 1000100.0"),
        (vr::rho, 1e3, 0.0, 1.0, "rho would reach 1001.2"),
        (vr::v_z, 1e308, 0.0, 10.0, "v_z would reach inf"),
        (vr::v_x, -2e4, 0.0, 1.0, "v_x would reach -20000.0"),
    ] {
        assert_eq!(f.set_input_slopes(&[r], &[slope]), 0);
        assert_eq!(f.do_step(t, h), 3, "der({r}) = {slope}, step {h}");
        let log = take_log();
        assert!(
            log.iter().any(|(_, m)| m.contains(words)),
            "{words}: {log:?}"
        );
        f.reset();
        f.initialize(None);
    }
    // the ends of the range are inside it; a refused step changed nothing
    assert_eq!(f.set_input_slopes(&[vr::v_z], &[9900.0]), 0);
    assert_eq!(f.do_step(0.0, 1.0), 0, "{:?}", take_log());
    assert_eq!(f.get_real(vr::v_z), 1e4);
}
