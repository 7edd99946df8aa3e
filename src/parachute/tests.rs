//! ParachuteModel's unit tests: the binding's value references, phases, events and state.

use super::outputs::{reported_sign, velocity_in_range};
use super::*;
use crate::fmi::vars::{lookup, VarType};
use crate::parachute_description::{lookup as generated, VARIABLES};
use crate::physics::dopri::SolverError;

#[test]
fn the_generated_lookup_agrees_with_the_table() {
    for ty in [
        VarType::Real,
        VarType::Integer,
        VarType::Boolean,
        VarType::String,
    ] {
        for r in 0..1000 {
            assert_eq!(generated(ty, r), lookup(&VARIABLES, ty, r), "{ty:?} {r}");
        }
    }
}

/// Co-Simulation (and the instance before initialization) gives the event indicators
/// Model Exchange has on the same descent: the shock indicator while filling and the
/// sign it had at t_f afterwards, the steady criterion from t_f and then the sign it had
/// when the descent became steady. Three descents: the paper's default (F_D falling at
/// t_f, steady later), a small canopy (D0 = 2 m: F_D still rising at t_f) and a slow one
/// (V0 = 10 m/s, SF = 2: steady at t_f itself); at t_f exactly and on a grid.
#[test]
fn co_simulation_gives_the_event_indicators_model_exchange_has_on_its_descent() {
    let cases: [&[(u32, f64)]; 3] = [
        &[],
        &[(vr::use_D0, 1.0), (vr::D0_user, 2.0)],
        &[(vr::V0, 10.0), (vr::SF, 2.0)],
    ];
    let mut after = Vec::new();
    for set in cases {
        after.push(indicators_along_a_descent(set));
    }
    // (z_shock, z_steady) after t_f and at the end: the signs each case is chosen for
    assert_eq!(after[0], [-1.0, 1.0]);
    assert_eq!(after[1][0], 1.0, "F_D rises at t_f with a small canopy");
    assert_eq!(after[2][1], -1.0, "steady at t_f");
}

/// The same for reefed designs, at every stage start and fill end too: a flat circular
/// canopy (beta = 2) cut at 0.3 s while its first stage fills and at 2 s, where the
/// shock indicator's sign is turned at a cut (F_D peaks at the first cut), and a ringsail
/// whose first stage fills before its cut.
#[test]
fn co_simulation_gives_the_indicators_of_a_reefed_model_exchange() {
    let cases: [&[(u32, f64)]; 2] = [
        &[
            (vr::canopy, 8.0),
            (vr::reef_stages, 2.0),
            (vr::reef_time_1, 0.3),
            (vr::reef_time_2, 2.0),
        ],
        &[
            (vr::canopy, 5.0),
            (vr::reef_stages, 2.0),
            (vr::reef_time_1, 1.0),
            (vr::reef_time_2, 1.3),
            (vr::reef_n_1, 3.0),
        ],
    ];
    for set in cases {
        assert_eq!(
            indicators_along_a_descent(set)[1],
            1.0,
            "steady after the last fill end"
        );
    }
    // the first design turns the sign at a cut: the rule is exercised
    let mut m = ParachuteModel::new();
    for &(r, v) in cases[0] {
        set_param(&mut m, r, v);
    }
    m.exit_initialization_mode(Interface::CoSimulation, &mut |_, _| {})
        .unwrap();
    let Phase::Cs(cs) = &m.phase else {
        panic!("CS")
    };
    assert!((0..3).any(|k| reported_sign(&cs.traj, k) == -1.0));
}

/// A Model Exchange state after a cut that turned the shock indicator's sign (the flat
/// circular design above, its states taken from its CS run) reads back, sign included; a
/// sign other than +-1 is refused.
#[test]
fn a_turned_indicator_sign_reads_back() {
    let set = [
        (vr::canopy, 8.0),
        (vr::reef_stages, 2.0),
        (vr::reef_time_1, 0.3),
        (vr::reef_time_2, 2.0),
    ];
    let sink = &mut |_: crate::fmi::model::Report, _: std::fmt::Arguments<'_>| {};
    let model = |kind| {
        let mut m = ParachuteModel::new();
        for &(r, v) in &set {
            set_param(&mut m, r, v);
        }
        m.exit_initialization_mode(kind, &mut |_, _| {}).unwrap();
        m
    };
    let (mut cs, mut me) = (
        model(Interface::CoSimulation),
        model(Interface::ModelExchange),
    );
    me.event_update(sink).unwrap();
    let mut turned = 0;
    for k in 1..=250 {
        let t = k as f64 * 0.01;
        cs.do_step(t, sink).unwrap();
        let x = [cs.get_real(vr::V).unwrap(), cs.get_real(vr::x).unwrap()];
        me.set_time(t).unwrap();
        me.set_continuous_states(&x).unwrap();
        me.event_update(sink).unwrap();
        if me.me().unwrap().z_sign == -1.0 {
            turned += 1;
            let mut w = Writer::default();
            me.save(&mut w);
            let back = ParachuteModel::load(&mut Reader::new(&w.buf), Interface::ModelExchange);
            assert_eq!(back.unwrap().me().unwrap().z_sign, -1.0, "t = {t}");
        }
    }
    assert!(turned > 0, "the design turns the sign at a cut");
    me.me().unwrap().z_sign = 0.5;
    let mut w = Writer::default();
    me.save(&mut w);
    let e = ParachuteModel::load(&mut Reader::new(&w.buf), Interface::ModelExchange).unwrap_err();
    let rule = "a shock indicator's sign other than 1 (or -1 after a cut)";
    assert_eq!(e, ReadError::Inconsistent(rule.into()));
}

/// Sets parameter `r` to `v`: Booleans as 0/1, Integers rounded.
fn set_param(m: &mut ParachuteModel, r: u32, v: f64) {
    match r {
        vr::use_D0 => m.set_boolean(r, v != 0.0).unwrap(),
        vr::canopy | vr::reef_stages => m.set_integer(r, v as i32).unwrap(),
        _ => m.set_real(r, v).unwrap(),
    }
}

/// Runs a CS and an ME model with parameters `set` (see [`set_param`]) side by side, the
/// ME states taken from the CS run at its events (t_f, each stage start and fill end, the
/// peaks) and at 10 ms steps to 8 s, and asserts that the indicators agree; returns them at
/// the end.
fn indicators_along_a_descent(set: &[(u32, f64)]) -> [f64; 2] {
    let z = |m: &mut ParachuteModel| {
        [
            m.get_real(vr::z_shock).unwrap(),
            m.get_real(vr::z_steady).unwrap(),
        ]
    };
    let sink = &mut |_: crate::fmi::model::Report, _: std::fmt::Arguments<'_>| {};
    let model = |kind| {
        let mut m = ParachuteModel::new();
        for &(r, v) in set {
            set_param(&mut m, r, v);
        }
        m.setup_experiment(0.0, None).unwrap();
        let before = z(&mut m);
        m.exit_initialization_mode(kind, &mut |_, _| {}).unwrap();
        (m, before)
    };
    let (mut cs, before) = model(Interface::CoSimulation);
    let (mut me, _) = model(Interface::ModelExchange);
    me.event_update(sink).unwrap();
    assert_eq!(before, z(&mut me), "at line stretch, before initialization");
    assert_eq!(before[1], -1.0);
    let t_f = cs.get_real(vr::t_f).unwrap();
    let mut times: Vec<f64> = (1..=800).map(|k| k as f64 * 0.01).collect();
    times.push(t_f);
    // every stage start, fill end (t_f among them without reefing) and peak; not the
    // steady instant, a root ME's indicator reaches only to rounding
    if let Phase::Cs(c) = &cs.phase {
        let steady = c.traj.t_steady;
        times.extend(c.traj.event_times().filter(|t| *t < 8.0 && *t != steady));
    }
    times.sort_by(f64::total_cmp);
    times.dedup();
    for t in times {
        cs.do_step(t, sink).unwrap();
        let x = [cs.get_real(vr::V).unwrap(), cs.get_real(vr::x).unwrap()];
        me.set_time(t).unwrap();
        me.set_continuous_states(&x).unwrap();
        me.event_update(sink).unwrap();
        assert_eq!(z(&mut cs), z(&mut me), "t = {t}");
    }
    z(&mut cs)
}

#[test]
fn a_failed_descent_is_built_once_and_remembered() {
    let mut m = ParachuteModel::new();
    // a filling phase too stiff for the explicit integrator's step limit
    for (r, v) in [(vr::m, 1e-3), (vr::V_s, 1e-2), (vr::V0, 1e-2)] {
        m.set_real(r, v).unwrap();
    }
    let first = m.get_real(vr::F_D).unwrap_err();
    assert!(
        matches!(&first, Error::Physics(e)
            if matches!(e.downcast_ref(), Some(SolverError::TooManySteps { .. }))),
        "{first}"
    );
    assert!(matches!(&m.phase, Phase::Setup(Some(Err(e))) if *e == first));
    assert_eq!(m.get_real(vr::x).unwrap_err(), first);
    assert_eq!(
        m.exit_initialization_mode(Interface::CoSimulation, &mut |_, _| {})
            .unwrap_err(),
        first
    );
    // a parameter change forgets it
    m.set_real(vr::V0, 100.0).unwrap();
    assert!(matches!(&m.phase, Phase::Setup(None)));
    assert!(m.get_real(vr::F_D).is_ok());
}

#[test]
fn the_start_values_are_the_physics_defaults() {
    assert_eq!(Params::START.inputs(), Inputs::default());
}

/// A Model Exchange instance of the default parachute whose experiment starts at
/// `start` \[s\].
fn me_from(start: f64) -> ParachuteModel {
    let mut m = ParachuteModel::new();
    m.setup_experiment(start, None).unwrap();
    m.exit_initialization_mode(Interface::ModelExchange, &mut |_, _| {})
        .unwrap();
    m
}

/// An importer's visit at `tau` after the start \[s\] with the states `y`: the
/// indicators it reads, then an event update; returns them and the indicators after.
fn visit(m: &mut ParachuteModel, tau: f64, y: [f64; 2]) -> ([f64; 2], [f64; 2]) {
    m.set_time(m.start_time + tau).unwrap();
    m.set_continuous_states(&y).unwrap();
    let (mut before, mut after) = ([0.0; 2], [0.0; 2]);
    m.event_indicators(&mut before).unwrap();
    m.event_update(&mut |_, _| {}).unwrap();
    m.event_indicators(&mut after).unwrap();
    (before, after)
}

#[test]
fn model_exchange_measures_every_instant_from_the_start_time() {
    // start + tau - start == tau for these, so both instances see the same instants
    let (mut a, mut b) = (me_from(0.0), me_from(64.0));
    let p = a.parachute().unwrap();
    let visits = [(0.25, [95.0, 24.0]), (0.5, [90.0, 47.0])];
    for (tau, y) in visits {
        assert_eq!(visit(&mut a, tau, y), visit(&mut b, tau, y), "tau = {tau}");
    }
    // the time event t_f, then a steady state at tau = 2
    for m in [&mut a, &mut b] {
        visit(m, p.t_f, [3.0 * p.V_t, 60.0]);
        visit(m, 2.0, [p.V_t, 70.0]);
        assert_eq!(m.get_real(vr::t_steady), Ok(2.0));
        assert_eq!(m.get_real(vr::x_steady), Ok(70.0));
    }
}

/// A reefed descent (one reefed stage, filled before its cut at 1.5 s) in Model Exchange from
/// start times 0 and 64, visited on its exact trajectory: the same outputs at the same
/// instants since line stretch (to the rounding of the start time), stage 2's peak starting at its cut (t_O_2 = 1.5 s), and a
/// completed integrator step past stage 2's peak logs it (the stage starts rising).
#[test]
fn a_reefed_model_exchange_measures_its_stages_from_the_start_time() {
    let reefed = |start: f64| {
        let mut m = ParachuteModel::new();
        m.set_integer(vr::reef_stages, 1).unwrap();
        set_param(&mut m, vr::reef_time_1, 1.5);
        m.setup_experiment(start, None).unwrap();
        m.exit_initialization_mode(Interface::ModelExchange, &mut |_, _| {})
            .unwrap();
        m
    };
    let (mut a, mut b) = (reefed(0.0), reefed(64.0));
    let Phase::Me(me) = &a.phase else {
        unreachable!()
    };
    let tr = Trajectory::new(me.p, 1e-12).unwrap();
    let second = tr.stages()[1].law;
    let peak_2 = tr.peaks().iter().find(|pk| pk.stage == 1).unwrap().t;
    let at = |tau: f64| {
        let s = tr.sample(tau, &mut 0);
        [s.V, s.x]
    };
    let outputs = [
        vr::V,
        vr::F_D,
        vr::F_max_1,
        vr::t_O_1,
        vr::F_max_2,
        vr::t_O_2,
    ];
    for tau in [tr.stages()[0].law.fill_end(), second.start] {
        let (y, read) = (at(tau), |m: &mut ParachuteModel| {
            outputs.map(|r| m.get_real(r).unwrap())
        });
        visit(&mut a, tau, y);
        visit(&mut b, tau, y);
        // 64 + tau - 64 is tau to within an ulp of 64 (1.4e-14 s)
        for (x, z) in read(&mut a).into_iter().zip(read(&mut b)) {
            assert!(
                (x - z).abs() <= 1e-13 * x.abs().max(1.0),
                "tau = {tau}: {x} vs {z}"
            );
        }
    }
    for m in [&mut a, &mut b] {
        assert_eq!(m.get_integer(vr::stage), Ok(2));
        assert_eq!(m.get_real(vr::t_O_2), Ok(1.5));
        let after = 0.5 * (peak_2 + second.fill_end());
        assert!(peak_2 < after && after < second.fill_end());
        m.set_time(m.start_time + after).unwrap();
        m.set_continuous_states(&at(after)).unwrap();
        let mut said = Vec::new();
        m.completed_integrator_step(&mut |_, a| said.push(a.to_string()))
            .unwrap();
        assert!(said.iter().any(|s| s.contains("peak")), "{said:?}");
    }
    // a state whose first stage peaked after its own instant is refused: the stages' times
    // are measured from the start time (64 here) when a state is read back too
    let start = b.start_time;
    let Phase::Me(me) = &mut b.phase else {
        unreachable!()
    };
    me.stage_peaks[0].1 = me.t - start + 1.0;
    let mut w = Writer::default();
    b.save(&mut w);
    let e = ParachuteModel::load(&mut Reader::new(&w.buf), Interface::ModelExchange).unwrap_err();
    assert_eq!(
        e,
        ReadError::Inconsistent("a stage's peak outside the stage".into())
    );
}

#[test]
fn the_steady_indicator_keeps_the_sign_the_importer_last_saw() {
    let p = me_from(0.0).parachute().unwrap();
    // steady already at the time event t_f: the importer saw -1 before it
    let mut at_t_f = me_from(0.0);
    let (before, after) = visit(&mut at_t_f, p.t_f, [p.V_t, 60.0]);
    assert_eq!((before[1], after[1]), (-1.0, -1.0));
    assert_eq!(visit(&mut at_t_f, 3.0, [p.V_t, 80.0]).0[1], -1.0);
    // steady at a crossing after t_f: the importer saw the margin turn positive
    let mut later = me_from(0.0);
    visit(&mut later, p.t_f, [3.0 * p.V_t, 60.0]);
    let (before, after) = visit(&mut later, 2.0, [p.V_t, 70.0]);
    assert!(before[1] > 0.0, "{before:?}");
    assert_eq!(after[1], 1.0);
}

#[test]
fn co_simulation_reads_agree_on_the_hot_path_and_the_general_one() {
    let mut m = ParachuteModel::new();
    m.set_integer(vr::canopy_no, 5).unwrap();
    assert_eq!(m.get_integer(vr::canopy_no), Ok(5));
    m.exit_initialization_mode(Interface::CoSimulation, &mut |_, _| {})
        .unwrap();
    let Phase::Cs(cs) = &m.phase else {
        unreachable!()
    };
    let (t_steady, x_steady) = (cs.traj.t_steady, cs.traj.x_steady);
    // every cached value, in another order and repeated
    let hot = [vr::CDA, vr::V, vr::x, vr::F_D, vr::a, vr::V];
    for t in [0.0, 0.5 * t_steady, 2.0 * t_steady] {
        if t > 0.0 {
            m.do_step(t, &mut |_, _| {}).unwrap();
        }
        let mut values = [0.0; 6];
        assert!(m.cached_reals(&hot, &mut values));
        assert_eq!(values, hot.map(|r| m.get_real(r).unwrap()), "t = {t}");
        // one value it does not keep (either side of the range) and it answers none
        for other in [vr::V - 1, vr::CDA + 1] {
            assert!(!m.cached_reals(&[vr::V, other], &mut [0.0; 2]), "{other}");
        }
        // t_steady and x_steady are 0 until the descent is steady
        let steady = t > t_steady;
        assert_eq!(m.get_boolean(vr::steady), Ok(steady));
        let expected = if steady {
            (t_steady, x_steady)
        } else {
            (0.0, 0.0)
        };
        let read = (m.get_real(vr::t_steady), m.get_real(vr::x_steady));
        assert_eq!(read, (Ok(expected.0), Ok(expected.1)), "t = {t}");
    }
}

#[test]
fn a_descent_that_is_not_finite_is_named_with_its_time_and_values() {
    let e = not_finite(2.5, f64::INFINITY, f64::NAN);
    assert_eq!(
        e.to_string(),
        "the descent at t = 2.5 s is not finite (V = inf, x = NaN): the step leaves the model's range"
    );
}

#[test]
fn only_a_co_simulation_instance_keeps_values_ready() {
    let mut m = ParachuteModel::new();
    assert!(!m.cached_reals(&[vr::V], &mut [0.0]));
    m.exit_initialization_mode(Interface::ModelExchange, &mut |_, _| {})
        .unwrap();
    assert!(!m.cached_reals(&[vr::V], &mut [0.0]));
    // what a co-simulation instance keeps ready are Reals of the model
    for r in CACHED {
        assert!(
            crate::parachute_description::lookup(VarType::Real, r).is_some(),
            "{r}"
        );
    }
}

#[test]
fn model_exchange_functions_refuse_a_co_simulation_instance() {
    let mut m = ParachuteModel::new();
    m.exit_initialization_mode(Interface::CoSimulation, &mut |_, _| {})
        .unwrap();
    assert_eq!(m.set_time(1.0), Err(Error::Phase("not in Model Exchange")));
    assert_eq!(m.event_indicators(&mut [0.0; 2]), Err(not_me()));
}

#[test]
fn every_parameter_reads_back_what_was_set() {
    crate::fmi::model::check_read_back::<super::ParachuteModel>();
}

/// The descent's t_f, t_steady and peak instants of a Co-Simulation instance \[s\].
fn events_of(m: &ParachuteModel) -> (f64, f64, Vec<f64>) {
    let Phase::Cs(cs) = &m.phase else {
        unreachable!()
    };
    let peaks = cs.traj.peaks().iter().map(|pk| pk.t).collect();
    (cs.traj.p.t_f, cs.traj.t_steady, peaks)
}

#[test]
fn co_simulation_reports_each_event_once_in_the_step_that_contains_it() {
    for start in [0.0, 64.0] {
        let mut m = ParachuteModel::new();
        m.setup_experiment(start, None).unwrap();
        m.exit_initialization_mode(Interface::CoSimulation, &mut |_, _| {})
            .unwrap();
        let (t_f, t_steady, peaks) = events_of(&m);
        assert!(!peaks.is_empty());
        // steps that end exactly at t_f and at t_steady, and steps that start there
        let ends = [0.5 * t_f, t_f, 1.5 * t_f, t_steady, 2.0 * t_steady];
        let mut t0 = start;
        for t1 in ends.map(|tau| start + tau) {
            let mut said = Vec::new();
            m.do_step(t1, &mut |_, a| said.push(a.to_string())).unwrap();
            // the instants since line stretch that the step covers
            let inside = |tau: f64| t0 - start < tau && tau <= t1 - start;
            let count = |what: &str| said.iter().filter(|s| s.contains(what)).count();
            let peaks_inside = peaks.iter().filter(|t| inside(**t)).count();
            assert_eq!(count("peak"), peaks_inside, "({t0}, {t1}]: {said:?}");
            assert_eq!(count("filled"), inside(t_f) as usize, "({t0}, {t1}]");
            assert_eq!(count("steady"), inside(t_steady) as usize, "({t0}, {t1}]");
            t0 = t1;
        }
    }
}

/// A reefed design (two reefed stages: the first fills before its cut at 1.5 s, the second is
/// cut while filling at 1.8 s) stepped from event to event, and to each event and the
/// midpoints between:
/// every step logs each cut, each stage's fill end (with the stage's number), each peak and
/// the steady instant that lie in it, once.
#[test]
fn co_simulation_reports_each_stage_event_once_in_the_step_that_contains_it() {
    let reefed = || {
        let mut m = ParachuteModel::new();
        m.set_integer(vr::reef_stages, 2).unwrap();
        set_param(&mut m, vr::reef_time_1, 1.5);
        set_param(&mut m, vr::reef_time_2, 1.8);
        m.exit_initialization_mode(Interface::CoSimulation, &mut |_, _| {})
            .unwrap();
        m
    };
    let mut m = reefed();
    let Phase::Cs(cs) = &m.phase else {
        unreachable!()
    };
    let tr = cs.traj.clone();
    let laws: Vec<_> = tr.stages().iter().map(|s| s.law).collect();
    assert!(laws[0].fills() && !laws[1].fills() && laws[2].fills());
    let mut events: Vec<f64> = tr.event_times().collect();
    events.sort_by(f64::total_cmp);
    // steps from event to event, then the same design again with midpoints between
    let mut ends = events.clone();
    ends.push(0.0);
    for pair in events.windows(2) {
        ends.extend([0.5 * (pair[0] + pair[1]), pair[1]]);
    }
    let (mut t0, mut said_all) = (0.0, 0);
    for t1 in ends {
        if t1 == 0.0 {
            assert_eq!(said_all, events.len(), "every event, once");
            m = reefed();
            (t0, said_all) = (0.0, 0);
            continue;
        }
        let mut said = Vec::new();
        m.do_step(t1, &mut |_, a| said.push(a.to_string())).unwrap();
        let inside = |tau: f64| t0 < tau && tau <= t1;
        let count = |what: &str| said.iter().filter(|s| s.contains(what)).count();
        for (k, law) in laws.iter().enumerate().skip(1) {
            let cut = format!("reefing line {k} cut");
            assert_eq!(
                count(&cut),
                inside(law.start) as usize,
                "({t0}, {t1}]: {said:?}"
            );
        }
        for (k, law) in laws.iter().enumerate() {
            let filled = match k + 1 {
                3 => "canopy filled".to_string(),
                stage => format!("reefed stage {stage} filled"),
            };
            let want = law.fills() && inside(law.fill_end());
            assert_eq!(count(&filled), want as usize, "({t0}, {t1}]: {said:?}");
        }
        let peaks = tr.peaks().iter().filter(|pk| inside(pk.t)).count();
        assert_eq!(count("peak"), peaks, "({t0}, {t1}]: {said:?}");
        assert_eq!(count("steady"), inside(tr.t_steady) as usize);
        said_all += said.len();
        t0 = t1;
    }
    assert_eq!(said_all, events.len(), "every event, once");
}

/// Over 200 steps of filling: how often dF_D/dt > 0 was seen below the running maximum
/// and at it, asserting dF_max/dt is 0 in the first case and dF_D/dt in the second.
fn shock_slopes(mut m: ParachuteModel) -> (usize, usize) {
    m.exit_initialization_mode(Interface::CoSimulation, &mut |_, _| {})
        .unwrap();
    let (t_f, _, _) = events_of(&m);
    let (mut below, mut at) = (0, 0);
    for k in 1..=200 {
        m.do_step(k as f64 * t_f / 200.0, &mut |_, _| {}).unwrap();
        let dF_D = m.output_derivative(vr::F_D, 1).unwrap();
        let dF_max = m.output_derivative(vr::F_max, 1).unwrap();
        let (F_D, F_max) = (m.get_real(vr::F_D).unwrap(), m.get_real(vr::F_max).unwrap());
        if dF_D > 0.0 && F_D < F_max {
            assert_eq!(dF_max, 0.0, "step {k}");
            below += 1;
        } else if dF_D > 0.0 {
            assert_eq!(dF_max, dF_D, "step {k}");
            at += 1;
        }
    }
    (below, at)
}

#[test]
fn the_opening_shock_rises_with_F_D_only_through_a_new_maximum() {
    // the paper's case: F_D rises from 0, each step a new maximum
    assert!(shock_slopes(ParachuteModel::new()).1 > 0);
    // a pilot drag area of 10 % with beta = 2: F_D first falls, rises below its start
    // value for about a fifth of t_f, then passes it
    let mut m = ParachuteModel::new();
    m.set_boolean(vr::use_beta, true).unwrap();
    m.set_real(vr::beta_user, 2.0).unwrap();
    let CDA0 = m.get_real(vr::CDA0).unwrap();
    m.set_real(vr::CDA_i, 0.1 * CDA0).unwrap();
    let (below, at) = shock_slopes(m);
    assert!(below > 0 && at > 0, "{below} {at}");
}

/// Asserts that the first and second output derivatives of `outputs` of `m` (initialized in
/// Co-Simulation) at each instant of `times` are central differences of the outputs, with
/// h = 1e-4·`t_f`: the descent changes on a time scale of about t_f/10, so their truncation
/// errors are about (h/(t_f/10))^2 = 1e-6 of the scale f/t_f^k; rounding adds eps f/h^k,
/// below 1e-7 of it. 1e-4 leaves room for both. No instant lies within h of an event.
fn check_output_derivatives(m: &mut ParachuteModel, outputs: &[u32], t_f: f64, times: &[f64]) {
    let h = 1e-4 * t_f;
    let read = |m: &mut ParachuteModel| {
        outputs
            .iter()
            .map(|r| m.get_real(*r).unwrap())
            .collect::<Vec<_>>()
    };
    for &t in times {
        m.do_step(t - h, &mut |_, _| {}).unwrap();
        let before = read(m);
        m.do_step(t, &mut |_, _| {}).unwrap();
        let now = read(m);
        let d = [1, 2].map(|k| {
            outputs
                .iter()
                .map(|r| m.output_derivative(*r, k).unwrap())
                .collect::<Vec<_>>()
        });
        m.do_step(t + h, &mut |_, _| {}).unwrap();
        let after = read(m);
        for i in 0..outputs.len() {
            let fd = [
                (after[i] - before[i]) / (2.0 * h),
                (after[i] - 2.0 * now[i] + before[i]) / (h * h),
            ];
            for k in 0..2 {
                let scale = d[k][i].abs().max(now[i].abs() / t_f.powi(k as i32 + 1));
                let what = format!("d^{}/dt^{} of {} at t = {t}", k + 1, k + 1, outputs[i]);
                assert!(
                    (d[k][i] - fd[k]).abs() <= 1e-4 * scale,
                    "{what}: {} vs {}",
                    d[k][i],
                    fd[k]
                );
            }
        }
    }
}

/// Every output with a time derivative; t_O follows the time while F_D rises through a new
/// maximum.
const DIFFERENTIABLE: [u32; 8] = [
    vr::V,
    vr::x,
    vr::F_D,
    vr::a,
    vr::CDA,
    vr::F_max,
    vr::a_max_g,
    vr::t_O,
];

#[test]
fn output_derivatives_are_the_outputs_differentiated() {
    let mut m = ParachuteModel::new();
    m.exit_initialization_mode(Interface::CoSimulation, &mut |_, _| {})
        .unwrap();
    let (t_f, _, _) = events_of(&m);
    // while filling, F_D rising through new maxima and falling after its peak, and after
    let times = [0.05 * t_f, 0.5 * t_f, 2.0 * t_f];
    check_output_derivatives(&mut m, &DIFFERENTIABLE, t_f, &times);
}

/// A reefed canopy (one reefed stage, filled before its cut at 1.5 s): the same in each stage,
/// and for each stage's peak and its instant (constant once the stage is over).
#[test]
fn a_reefed_canopys_output_derivatives_are_its_outputs_differentiated() {
    let mut m = ParachuteModel::new();
    m.set_integer(vr::reef_stages, 1).unwrap();
    set_param(&mut m, vr::reef_time_1, 1.5);
    m.exit_initialization_mode(Interface::CoSimulation, &mut |_, _| {})
        .unwrap();
    let Phase::Cs(cs) = &m.phase else {
        unreachable!()
    };
    let [first, second] = [0, 1].map(|k| cs.traj.stages()[k].law);
    assert!(first.fills() && second.fills(), "{first:?} {second:?}");
    let (t_f1, t_f2) = (first.fill_end(), second.fill_end() - second.start);
    let mut outputs = DIFFERENTIABLE.to_vec();
    outputs.extend([vr::F_max_1, vr::t_O_1, vr::F_max_2, vr::t_O_2]);
    let times = [
        0.05 * t_f1,
        0.5 * t_f1,
        1.5 * t_f1,
        1.5 + 0.05 * t_f2,
        1.5 + 0.5 * t_f2,
        1.5 + 2.0 * t_f2,
    ];
    check_output_derivatives(&mut m, &outputs, t_f1.min(t_f2), &times);
}

#[test]
fn the_nominals_are_the_descents_velocity_and_distance_scales() {
    let mut m = me_from(0.0);
    let p = m.parachute().unwrap();
    let mut x = [0.0; 2];
    m.nominals(&mut x).unwrap();
    // V_t < V0 in the paper's drop, and V_t t_f (about 8 m) is above the 1 m floor
    assert_eq!(x, [p.V_t, p.V_t * p.t_f]);
    assert!(p.V_t < p.V0 && p.V_t * p.t_f > 1.0);
}

#[test]
fn a_completed_integrator_step_takes_its_point_into_the_opening_shock() {
    let mut m = me_from(0.0);
    let t_f = m.parachute().unwrap().t_f;
    let at = |m: &mut ParachuteModel, tau: f64, V: f64| {
        m.set_time(tau).unwrap();
        m.set_continuous_states(&[V, 10.0]).unwrap();
        m.get_real(vr::F_D).unwrap()
    };
    let F_A = at(&mut m, 0.5 * t_f, 100.0);
    assert_eq!(m.completed_integrator_step(&mut |_, _| {}), Ok(false));
    // a later point with less drag (1.2 times the drag area, a quarter of V^2)
    let F_B = at(&mut m, 0.6 * t_f, 50.0);
    assert!(F_B < F_A);
    assert_eq!(m.get_real(vr::F_max), Ok(F_A));
    assert_eq!(m.get_real(vr::t_O), Ok(0.5 * t_f));
}

#[test]
fn inputs_cannot_be_interpolated() {
    // canInterpolateInputs="false": the layer's default answer
    let mut m = ParachuteModel::new();
    m.exit_initialization_mode(Interface::CoSimulation, &mut |_, _| {})
        .unwrap();
    assert!(m.set_input_derivative(vr::m, 1, 1.0).is_err());
}

/// The model itself refuses a Boolean value reference it does not have (the layer
/// checks first, but the model's answer does not lean on that).
#[test]
fn a_boolean_it_does_not_have_is_refused() {
    let mut m = ParachuteModel::new();
    assert!(m.get_boolean(9999).is_err());
    assert!(m.set_boolean(9999, true).is_err());
}

/// The same for an Integer, also once a descent exists (whose stage is the one Integer
/// output).
#[test]
fn an_integer_it_does_not_have_is_refused() {
    let mut m = ParachuteModel::new();
    m.exit_initialization_mode(Interface::CoSimulation, &mut |_, _| {})
        .unwrap();
    assert_eq!(m.get_integer(vr::stage), Ok(1));
    assert!(m.get_integer(9999).is_err());
    assert!(m.get_integer(vr::V).is_err());
}

#[test]
fn a_velocity_whose_drag_force_overflows_is_refused_where_it_is_set_and_in_a_state() {
    let mut m = me_from(0.0);
    let p = m.parachute().unwrap();
    // V·dV/dt ~ V³ overflows first, near 1e103 m/s for this canopy
    let (V_ok, V_bad) = (1e100, 1e200);
    assert!(velocity_in_range(&p, V_ok) && velocity_in_range(&p, -V_ok));
    assert!(!velocity_in_range(&p, V_bad) && !velocity_in_range(&p, -V_bad));
    // between the two: the drag force and dV/dt are finite, V·dV/dt is not
    let F = p.F_D(p.CDA0, 1e120);
    assert!(F.is_finite() && p.accel_of(F).is_finite() && !(1e120 * p.accel_of(F)).is_finite());
    assert!(!velocity_in_range(&p, 1e120));
    let e = m.set_continuous_states(&[V_bad, 0.0]).unwrap_err();
    assert!(e.to_string().contains("V = 1e200 m/s is beyond"), "{e}");
    assert_eq!(m.get_real(vr::V), Ok(p.V0), "a refused state is not taken");
    // a state that holds such a velocity is refused when it is read
    m.me().unwrap().y[0] = V_bad;
    let mut w = Writer::default();
    m.save(&mut w);
    let e = ParachuteModel::load(&mut Reader::new(&w.buf), Interface::ModelExchange).unwrap_err();
    let rule = "a velocity V beyond the model's range";
    assert_eq!(e, ReadError::Inconsistent(rule.into()));
}

/// With 1 < beta < 2 the second time derivative of (CDA)(t) is infinite where a stage starts
/// (r^(beta - 2) at r = 0) and every first derivative is finite: at line stretch and at a
/// cut, order 1 answers (dV/dt = g - F_D/m, dCDA/dt = 0 from zero drag area at line
/// stretch) and only the infinite second derivatives are refused, naming the output.
#[test]
fn only_an_infinite_output_derivative_is_refused() {
    let mut m = ParachuteModel::new();
    m.set_boolean(vr::use_beta, true).unwrap();
    set_param(&mut m, vr::beta_user, 1.5);
    m.set_integer(vr::reef_stages, 1).unwrap();
    set_param(&mut m, vr::reef_time_1, 0.5);
    m.exit_initialization_mode(Interface::CoSimulation, &mut |_, _| {})
        .unwrap();
    let g = m.get_real(vr::g).unwrap();
    assert_eq!(m.output_derivative(vr::V, 1), Ok(g));
    assert_eq!(m.output_derivative(vr::CDA, 1), Ok(0.0));
    assert_eq!(m.output_derivative(vr::F_D, 1), Ok(0.0));
    assert_eq!(m.output_derivative(vr::x, 2), Ok(g), "d²x/dt² = dV/dt");
    for r in [vr::CDA, vr::F_D] {
        let e = m.output_derivative(r, 2).unwrap_err().to_string();
        assert!(e.contains("is not finite"), "{e}");
    }
    // at the cut, stage 2 starts filling from the area stage 1 reached
    m.do_step(0.5, &mut |_, _| {}).unwrap();
    assert_eq!(m.get_integer(vr::stage), Ok(2));
    for r in [vr::V, vr::CDA, vr::F_D, vr::F_max_2] {
        let d = m.output_derivative(r, 1).unwrap();
        assert!(d.is_finite(), "{r}: {d}");
    }
    assert!(m.output_derivative(vr::CDA, 2).is_err());
}

/// An event update handles every time event due at its instant: from a start time of 1e14 s
/// (where one ulp is 0.016 s) the second stage's fill time, n·D0/V = 0.01·D0/V of a few
/// milliseconds, ends at the instant of its own cut (2 s after line stretch), and the one
/// update there takes the cut and that fill end, so that the next event time it announces
/// is after the current time (a host that stops the event iteration when
/// newDiscreteStatesNeeded is false, as fmpy does, would otherwise integrate from t to t).
#[test]
fn an_event_update_takes_every_time_event_due_at_its_instant() {
    let start = 1e14;
    let mut m = ParachuteModel::new();
    m.set_integer(vr::reef_stages, 2).unwrap();
    set_param(&mut m, vr::reef_n_2, 0.01);
    m.setup_experiment(start, None).unwrap();
    m.exit_initialization_mode(Interface::ModelExchange, &mut |_, _| {})
        .unwrap();
    let mut t = start;
    let mut updates = 0;
    while let Some(next) = m.event_update(&mut |_, _| {}).unwrap().next_event_time {
        assert!(next > t, "announced {next} at t = {t}");
        assert!(
            !m.event_update(&mut |_, _| {})
                .unwrap()
                .new_discrete_states_needed
        );
        t = next;
        m.set_time(t).unwrap();
        updates += 1;
        assert!(updates < 10, "the stages' events end");
    }
    assert_eq!(
        m.get_integer(vr::stage),
        Ok(3),
        "the full canopy, after both cuts"
    );
}
