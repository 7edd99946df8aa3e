//! The FMI 3.0 FMUs (target/fmu/3.0/) through the `fmi` crate's FMI 3.0 importer, against
//! the FMI 2.0 FMUs through its FMI 2.0 importer: the same model behind two standards, so
//! the same results bit for bit where the maths is the same (the same communication points,
//! the same host integrator steps). Run `cargo xtask fmu` first (`cargo xtask test` does).

use fmi::fmi2::import::Fmi2Import;
use fmi::fmi3::import::Fmi3Import;
use fmi::fmi3::{CoSimulation as _, Common as _, Fmi3Model, GetSet as _};
use fmi::traits::{FmiModelExchange, FmiStatus};
use fmi::EventFlags;
use parachute::{parachute_description, parachute_force_description};
use std::fmt::Debug;

use crate::common::artifact::{packaged, packaged3};

/// Both FMUs of model `id`, or None (skipped, see `artifact::packaged`).
fn imports(id: &str) -> Option<(Fmi2Import, Fmi3Import)> {
    let two = fmi::import::from_path(packaged(id)?).expect("import the FMI 2.0 FMU");
    let three = fmi::import::from_path(packaged3(id)?).expect("import the FMI 3.0 FMU");
    Some((two, three))
}

/// Initialization Mode from 0 s, no tolerance, no stop time, and out of it.
fn initialize<I: fmi::traits::FmiInstance>(i: &mut I)
where
    <I::Status as FmiStatus>::Err: Debug,
{
    fmi::traits::FmiInstance::enter_initialization_mode(i, None, 0.0, None).unwrap();
    fmi::traits::FmiInstance::exit_initialization_mode(i).unwrap();
}

/// Parachute's Co-Simulation, 800 steps of 10 ms: the FMI 3.0 outputs are the FMI 2.0
/// ones bit for bit at every communication point, and doStep reports a whole step.
#[test]
fn parachute_co_simulation_is_fmi2s_bit_for_bit() {
    use fmi::fmi2::instance::{CoSimulation as _, Common as _};
    use parachute_description::vr;
    let Some((two, three)) = imports("Parachute") else {
        return;
    };
    let outs = [
        vr::V,
        vr::x,
        vr::F_D,
        vr::a,
        vr::F_max,
        vr::t_O,
        vr::z_shock,
    ];
    let mut i2 = two.instantiate_cs("two", false, false).unwrap();
    initialize(&mut i2);
    let mut i3 = three
        .instantiate_cs("three", false, false, false, false, &[])
        .unwrap();
    initialize(&mut i3);
    let (mut a, mut b) = ([0.0; 7], [0.0; 7]);
    for k in 0..800 {
        let (t, h) = (k as f64 * 0.01, 0.01);
        i2.do_step(t, h, true).unwrap();
        let (mut event, mut terminate, mut early, mut last) = (true, true, true, 0.0);
        i3.do_step(
            t,
            h,
            true,
            &mut event,
            &mut terminate,
            &mut early,
            &mut last,
        )
        .unwrap();
        assert_eq!((event, terminate, early), (false, false, false));
        assert_eq!(last, t + h, "lastSuccessfulTime is the step's end");
        i2.get_real(&outs, &mut a).unwrap();
        i3.get_float64(&outs, &mut b).unwrap();
        assert_eq!(a.map(f64::to_bits), b.map(f64::to_bits), "step {k}");
    }
    let mut steady = [false];
    i3.get_boolean(&[vr::steady], &mut steady).unwrap();
    assert!(steady[0], "steady by t = 8 s (Table 2, Ribbon: 6.6 s)");
}

/// ParachuteForce driven along a deceleration, inputs held over each step (FMI 3.0 has no
/// input derivatives): the forces are FMI 2.0's bit for bit.
#[test]
fn parachute_force_co_simulation_is_fmi2s_bit_for_bit() {
    use fmi::fmi2::instance::{CoSimulation as _, Common as _};
    use parachute_force_description::vr;
    let Some((two, three)) = imports("ParachuteForce") else {
        return;
    };
    let outs = [
        vr::F_x,
        vr::F_z,
        vr::F_D,
        vr::CDA,
        vr::F_max,
        vr::t_O,
        vr::t_f,
    ];
    let mut i2 = two.instantiate_cs("two", false, false).unwrap();
    initialize(&mut i2);
    let mut i3 = three
        .instantiate_cs("three", false, false, false, false, &[])
        .unwrap();
    initialize(&mut i3);
    let (mut a, mut b) = ([0.0; 7], [0.0; 7]);
    for k in 0..400 {
        let (t, h) = (k as f64 * 0.01, 0.01);
        let v = [3.0, 100.0 - 0.2 * k as f64];
        i2.set_real(&[vr::v_x, vr::v_z], &v).unwrap();
        i3.set_float64(&[vr::v_x, vr::v_z], &v).unwrap();
        i2.do_step(t, h, true).unwrap();
        let (mut e, mut s, mut r, mut last) = (false, false, false, 0.0);
        i3.do_step(t, h, true, &mut e, &mut s, &mut r, &mut last)
            .unwrap();
        i2.get_real(&outs, &mut a).unwrap();
        i3.get_float64(&outs, &mut b).unwrap();
        assert_eq!(a.map(f64::to_bits), b.map(f64::to_bits), "step {k}");
    }
    assert!(a[4] > 0.0, "an opening shock was recorded");
}

/// One run of a host integrator over a Model Exchange instance of either version: classical
/// RK4 with fixed steps, onto the time events exactly; an event iteration at every step
/// whose end changes an indicator's sign. Returns `out` after every step.
fn me_run<I: FmiModelExchange>(
    i: &mut I,
    nx: usize,
    nz: usize,
    mut out: impl FnMut(&mut I) -> Vec<f64>,
) -> Vec<Vec<f64>>
where
    <I::Status as FmiStatus>::Err: Debug,
{
    fn updated<I: FmiModelExchange>(i: &mut I) -> Option<f64>
    where
        <I::Status as FmiStatus>::Err: Debug,
    {
        let mut flags = EventFlags::default();
        loop {
            flags.reset();
            i.update_discrete_states(&mut flags).unwrap();
            if !flags.discrete_states_need_update {
                return flags.next_event_time;
            }
        }
    }
    initialize(i);
    let mut next = updated(i);
    i.enter_continuous_time_mode().unwrap();
    let (mut x, mut z, mut z_new) = (vec![0.0; nx], vec![0.0; nz], vec![0.0; nz]);
    i.get_continuous_states(&mut x).unwrap();
    i.get_event_indicators(&mut z).unwrap();
    let f = |i: &mut I, t: f64, x: &[f64]| {
        i.set_time(t).unwrap();
        i.set_continuous_states(x).unwrap();
        let mut dx = vec![0.0; x.len()];
        i.get_continuous_state_derivatives(&mut dx).unwrap();
        dx
    };
    let axpy = |x: &[f64], h: f64, d: &[f64]| -> Vec<f64> {
        x.iter().zip(d).map(|(x, d)| x + h * d).collect()
    };
    let (mut t, mut rows) = (0.0, Vec::new());
    while t < 3.0 {
        let h = next.map_or(0.01, |te| (te - t).min(0.01));
        let k1 = f(i, t, &x);
        let k2 = f(i, t + h / 2.0, &axpy(&x, h / 2.0, &k1));
        let k3 = f(i, t + h / 2.0, &axpy(&x, h / 2.0, &k2));
        let k4 = f(i, t + h, &axpy(&x, h, &k3));
        for (k, xk) in x.iter_mut().enumerate() {
            *xk += h / 6.0 * (k1[k] + 2.0 * k2[k] + 2.0 * k3[k] + k4[k]);
        }
        t += h;
        i.set_time(t).unwrap();
        i.set_continuous_states(&x).unwrap();
        let (mut enter, mut terminate) = (false, false);
        i.completed_integrator_step(true, &mut enter, &mut terminate)
            .unwrap();
        i.get_event_indicators(&mut z_new).unwrap();
        let crossed = z.iter().zip(&z_new).any(|(a, b)| (*a > 0.0) != (*b > 0.0));
        if enter || crossed || next.is_some_and(|te| t >= te) {
            FmiModelExchange::enter_event_mode(i).unwrap();
            next = updated(i);
            i.enter_continuous_time_mode().unwrap();
            i.get_event_indicators(&mut z_new).unwrap();
        }
        z.clone_from(&z_new);
        rows.push(out(i));
    }
    rows
}

/// Parachute in Model Exchange under the same host steps: states, derivatives, indicators
/// and outputs equal FMI 2.0's bit for bit, through the time event t_f and the peak.
#[test]
fn parachute_model_exchange_is_fmi2s_bit_for_bit() {
    use parachute_description::vr;
    let Some((two, three)) = imports("Parachute") else {
        return;
    };
    let outs = [
        vr::V,
        vr::x,
        vr::F_D,
        vr::F_max,
        vr::t_O,
        vr::z_shock,
        vr::z_steady,
    ];
    let mut i2 = two.instantiate_me("two", false, false).unwrap();
    let a = me_run(&mut i2, 2, 2, |i| {
        let mut v = vec![0.0; outs.len()];
        fmi::fmi2::instance::Common::get_real(i, &outs, &mut v).unwrap();
        v
    });
    let mut i3 = three.instantiate_me("three", false, false).unwrap();
    use fmi::fmi3::ModelExchange as _;
    assert_eq!(i3.get_number_of_continuous_states(), Ok(2));
    assert_eq!(i3.get_number_of_event_indicators(), Ok(2));
    let b = me_run(&mut i3, 2, 2, |i| {
        let mut v = vec![0.0; outs.len()];
        i.get_float64(&outs, &mut v).unwrap();
        v
    });
    assert_eq!(a.len(), b.len());
    let bits = |r: &[Vec<f64>]| -> Vec<Vec<u64>> {
        r.iter()
            .map(|v| v.iter().map(|x| x.to_bits()).collect())
            .collect()
    };
    assert_eq!(bits(&a), bits(&b));
    let last = a.last().unwrap();
    assert!(
        last[3] > 0.0 && last[4] > 0.0,
        "the opening shock was recorded"
    );
    assert_eq!(
        last[5].abs(),
        1.0,
        "after t_f the shock indicator is frozen at ±1"
    );
}

/// ParachuteForce in Model Exchange (no states; the time event at t_ls + t_f).
#[test]
fn parachute_force_model_exchange_is_fmi2s_bit_for_bit() {
    use parachute_force_description::vr;
    let Some((two, three)) = imports("ParachuteForce") else {
        return;
    };
    let outs = [vr::F_z, vr::F_D, vr::CDA, vr::F_max, vr::t_O];
    let mut i2 = two.instantiate_me("two", false, false).unwrap();
    let a = me_run(&mut i2, 0, 0, |i| {
        let mut v = vec![0.0; outs.len()];
        fmi::fmi2::instance::Common::get_real(i, &outs, &mut v).unwrap();
        v
    });
    let mut i3 = three.instantiate_me("three", false, false).unwrap();
    let b = me_run(&mut i3, 0, 0, |i| {
        let mut v = vec![0.0; outs.len()];
        i.get_float64(&outs, &mut v).unwrap();
        v
    });
    assert_eq!(a, b);
    assert!(a.last().unwrap()[2] > 0.0, "the canopy filled");
}

/// FMI 3.0's types: the Enumeration canopy is Int64, the Integer canopy_no Int32, and
/// neither answers to the other's function; a value beyond the enumeration is refused.
#[test]
fn the_enumeration_is_int64_and_the_integer_int32() {
    use parachute_description::vr;
    let Some((_, three)) = imports("Parachute") else {
        return;
    };
    let enter = |i: &mut fmi::fmi3::instance::InstanceCS| {
        fmi::traits::FmiInstance::enter_initialization_mode(i, None, 0.0, None).unwrap();
    };
    let fresh = || {
        three
            .instantiate_cs("types", false, false, false, false, &[])
            .unwrap()
    };
    let mut i = fresh();
    i.set_int64(&[vr::canopy], &[9]).unwrap();
    i.set_int32(&[vr::canopy_no], &[0]).unwrap();
    enter(&mut i);
    let (mut c, mut n) = ([0_i64], [7_i32]);
    i.get_int64(&[vr::canopy], &mut c).unwrap();
    i.get_int32(&[vr::canopy_no], &mut n).unwrap();
    assert_eq!((c, n), ([9], [0]));
    let mut start = fresh();
    enter(&mut start);
    start.get_int64(&[vr::canopy], &mut c).unwrap();
    assert_eq!(c, [3], "the start value, Ribbon");
    assert!(start.get_int32(&[vr::canopy], &mut n).is_err());
    let mut i = fresh();
    enter(&mut i);
    assert!(i.get_int64(&[vr::canopy_no], &mut c).is_err());
    assert!(fresh().set_int64(&[vr::canopy], &[1 << 40]).is_err());
    assert!(
        fresh().set_int64(&[vr::canopy], &[17]).is_err(),
        "Table 1 has 16 rows"
    );
    assert!(fresh().set_int32(&[vr::canopy], &[1]).is_err());
}

/// What the FMUs do not provide answers fmi3Error (and a Co-Simulation instance without
/// event mode cannot enter one).
#[test]
fn what_is_not_provided_is_refused() {
    let Some((_, three)) = imports("ParachuteForce") else {
        return;
    };
    let mut i = three
        .instantiate_cs("cs", false, false, false, false, &[])
        .unwrap();
    initialize(&mut i);
    assert!(fmi::fmi3::Common::enter_event_mode(&mut i).is_err());
    let mut i = three
        .instantiate_cs("cs", false, false, false, false, &[])
        .unwrap();
    assert!(i.enter_configuration_mode().is_err());
    // no Float32 variables: nothing to get is fine, a value reference is an error
    let mut i = three
        .instantiate_cs("cs", false, false, false, false, &[])
        .unwrap();
    fmi::traits::FmiInstance::enter_initialization_mode(&mut i, None, 0.0, None).unwrap();
    assert!(i.get_float32(&[], &mut []).is_ok());
    assert!(i.get_float32(&[50], &mut [0.0]).is_err());
    fmi::traits::FmiInstance::reset(&mut i).unwrap();
}

/// A Co-Simulation run with event mode: steps of `h` to `t_end`; with `early`, each step
/// that passes an event ends there. Returns (the event instants, with `out` there; `out` at
/// every step's end).
#[allow(clippy::type_complexity)]
fn run_with_events(
    three: &Fmi3Import,
    early: bool,
    h: f64,
    t_end: f64,
    out: &[u32],
    set: impl Fn(&mut fmi::fmi3::instance::InstanceCS, f64),
) -> (Vec<(f64, Vec<f64>)>, Vec<(f64, Vec<f64>)>) {
    use fmi::fmi3::Common;
    let mut i = three
        .instantiate_cs("ev", false, false, true, early, &[])
        .unwrap();
    let event_iteration = |i: &mut fmi::fmi3::instance::InstanceCS| {
        let mut flags = EventFlags::default();
        Common::update_discrete_states(i, &mut flags).unwrap();
        assert!(!flags.discrete_states_need_update && !flags.terminate_simulation);
        i.enter_step_mode().unwrap();
    };
    initialize(&mut i); // to Event Mode, as eventModeUsed asks
    event_iteration(&mut i);
    let (mut t, mut events, mut ends) = (0.0, Vec::new(), Vec::new());
    let read = |i: &mut fmi::fmi3::instance::InstanceCS| {
        let mut v = vec![0.0; out.len()];
        i.get_float64(out, &mut v).unwrap();
        v
    };
    while t < t_end - 1e-9 {
        set(&mut i, t);
        let next = ((t / h + 1e-9).floor() + 1.0) * h;
        let (mut event, mut stop, mut returned, mut last) = (false, false, false, 0.0);
        i.do_step(
            t,
            next - t,
            true,
            &mut event,
            &mut stop,
            &mut returned,
            &mut last,
        )
        .unwrap();
        assert!(!stop);
        assert_eq!(
            returned,
            early && last < next,
            "early return iff it ended before {next}"
        );
        t = last;
        if event {
            events.push((t, read(&mut i)));
            Common::enter_event_mode(&mut i).unwrap();
            event_iteration(&mut i);
        }
        ends.push((t, read(&mut i)));
    }
    (events, ends)
}

/// Parachute with event mode and early return: the steps end at the peak of F_D, at t_f and
/// at the steady instant, where F_D is F_max, (CDA) is (CDA)0 and the descent becomes
/// steady; at the regular points the outputs are those of a run without events, bit for
/// bit (Co-Simulation samples one precomputed descent). Without early return each of those
/// steps reports the event at its end.
#[test]
fn parachute_co_simulation_events_end_the_steps_at_the_shock_t_f_and_steady() {
    use parachute_description::vr;
    let Some((_, three)) = imports("Parachute") else {
        return;
    };
    let out = [
        vr::V,
        vr::x,
        vr::F_D,
        vr::F_max,
        vr::CDA,
        vr::CDA0,
        vr::t_O,
        vr::t_f,
        vr::t_steady,
    ];
    let (events, ends) = run_with_events(&three, true, 0.5, 10.0, &out, |_, _| {});
    let last = &ends.last().unwrap().1;
    let (t_O, t_f, t_steady) = (last[6], last[7], last[8]);
    let times: Vec<f64> = events.iter().map(|e| e.0).collect();
    let want = [t_O, t_f, t_steady];
    assert_eq!(times.len(), 3, "{times:?}");
    for (got, want) in times.iter().zip(want) {
        assert!(
            (got - want).abs() <= 4.0 * f64::EPSILON * want,
            "{got} vs {want}"
        );
    }
    let at = |k: usize| &events[k].1;
    assert_eq!(at(0)[2], at(0)[3], "F_D is F_max at the peak");
    assert_eq!(at(1)[4], at(1)[5], "(CDA) is (CDA)0 at t_f");
    assert!(at(2)[0] > 0.0 && at(2)[8] > 0.0);
    let (_, plain) = run_with_events(&three, false, 0.5, 10.0, &out, |_, _| {});
    let regular: Vec<&(f64, Vec<f64>)> = ends.iter().filter(|e| !times.contains(&e.0)).collect();
    assert_eq!(regular.len(), plain.len());
    for (a, b) in regular.iter().zip(&plain) {
        assert_eq!(a.0, b.0);
        let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
        assert_eq!(bits(&a.1), bits(&b.1), "t = {}", a.0);
    }
    // without early return: the steps that contain the events report them at their end
    let (late, _) = run_with_events(&three, false, 0.5, 10.0, &out, |_, _| {});
    let late: Vec<f64> = late.iter().map(|e| e.0).collect();
    let ceil = |t: f64| (t / 0.5).ceil() * 0.5;
    let mut want: Vec<f64> = want.iter().map(|t| ceil(*t)).collect();
    want.dedup();
    assert_eq!(late, want);
}

/// ParachuteForce with event mode and early return, inputs held over each step: the step
/// ends at the end of filling, where F_D is the opening shock F_max.
#[test]
fn parachute_force_co_simulation_events_end_a_step_at_the_end_of_filling() {
    use parachute_force_description::vr;
    let Some((_, three)) = imports("ParachuteForce") else {
        return;
    };
    let out = [vr::F_D, vr::F_max, vr::t_ls, vr::t_f];
    let set = |i: &mut fmi::fmi3::instance::InstanceCS, t: f64| {
        i.set_float64(&[vr::v_z], &[100.0 - 5.0 * t]).unwrap();
    };
    let (events, ends) = run_with_events(&three, true, 0.25, 3.0, &out, set);
    assert_eq!(events.len(), 1, "{events:?}");
    let (te, v) = &events[0];
    assert!(
        (te - (v[2] + v[3])).abs() <= 4.0 * f64::EPSILON * te,
        "{te} vs {v:?}"
    );
    assert_eq!(v[0], v[1], "F_D is F_max at the end of filling");
    assert!(ends.last().unwrap().1[1] >= v[1]);
}
