//! ParachuteForceModel's unit tests: the binding's value references, line stretch, events and state.

use crate::fmi::vars::{lookup, VarType};
use crate::parachute_force_description::{lookup as generated, start, VARIABLES};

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

/// A model at `t` with inputs `v`, `rho`, initialized for Co-Simulation at 0 with a line
/// stretch at `t_ls` (None: deploy stays false; a later one is pending at `t_ls`).
fn at(t_ls: Option<f64>, t: f64, v: [f64; 3], rho: f64) -> super::ParachuteForceModel {
    at_design(None, t_ls, t, v, rho)
}

/// [`at`] for a canopy with one reefed stage cut `cut` seconds after line stretch (None:
/// no reefing).
fn at_design(
    cut: Option<f64>,
    t_ls: Option<f64>,
    t: f64,
    v: [f64; 3],
    rho: f64,
) -> super::ParachuteForceModel {
    use crate::fmi::model::{CoSimulation, Interface, Model};
    use crate::parachute_force_description::vr;
    let mut m = super::ParachuteForceModel::new();
    if let Some(cut) = cut {
        m.set_integer(vr::reef_stages, 1).unwrap();
        m.set_real(vr::reef_time_1, cut).unwrap();
    }
    m.set_boolean(vr::deploy, t_ls == Some(0.0)).unwrap();
    m.exit_initialization_mode(Interface::CoSimulation, &mut |_, _| {})
        .unwrap();
    for (r, x) in [vr::v_x, vr::v_y, vr::v_z].into_iter().zip(v) {
        m.set_real(r, x).unwrap();
    }
    m.set_real(vr::rho, rho).unwrap();
    if t > m.time() {
        m.do_step(t, &mut |_, _| {}).unwrap();
    }
    if t_ls.is_some_and(|t| t > 0.0) {
        m.set_boolean(vr::deploy, true).unwrap();
    }
    m
}

/// First time derivatives of the outputs against the outputs one step later along the
/// same input slopes, Richardson-extrapolated from steps of h = 1e-4 s and h/2
/// (error O(h²): |f‴|·h² is below 1e-7 of F/t_f here; rounding 1e-16·F/h is 1e-9 of it):
/// tolerance 1e-6 of the derivative's scale. While filling with rising inputs (F_max and
/// t_O follow), inflated and held, inflated and slowing (F_max stays), stowed; and a reefed
/// canopy in each stage, where the stage's own peak follows.
#[test]
fn output_derivatives_are_the_outputs_rates() {
    use crate::fmi::model::{CoSimulation, Model};
    use crate::parachute_force_description::vr;
    let (v, rho) = ([12.0, -7.0, 60.0], 1.1);
    let outputs = [
        vr::F_x,
        vr::F_y,
        vr::F_z,
        vr::F_D,
        vr::CDA,
        vr::t_ls,
        vr::t_f,
        vr::F_max,
        vr::t_O,
        vr::F_max_1,
        vr::t_O_1,
        vr::F_max_2,
        vr::t_O_2,
    ];
    // (what, reefing line cut, line stretch, t, dv, drho); the reefed stage is cut while it
    // fills at 0.5 s
    let cases = [
        (
            "filling, rising",
            None,
            Some(0.0),
            0.02,
            [0.5, 0.0, 20.0],
            0.01,
        ),
        ("inflated, held", None, Some(0.0), 5.0, [0.0; 3], 0.0),
        (
            "inflated, slowing",
            None,
            Some(0.0),
            5.0,
            [0.0, 1.0, -3.0],
            -0.02,
        ),
        ("stowed", None, None, 0.3, [1.0, 2.0, 3.0], 0.0),
        (
            "stage 1 filling, rising",
            Some(0.5),
            Some(0.0),
            0.02,
            [0.5, 0.0, 20.0],
            0.01,
        ),
        (
            "stage 2 filling, rising",
            Some(0.5),
            Some(0.0),
            0.52,
            [0.5, 0.0, 20.0],
            0.01,
        ),
        (
            "stage 2 filling, slowing",
            Some(0.5),
            Some(0.0),
            0.52,
            [0.0, 0.0, -30.0],
            0.0,
        ),
    ];
    for (what, cut, t_ls, t, dv, drho) in cases {
        let mut m = at_design(cut, t_ls, t, v, rho);
        for (r, c) in [vr::v_x, vr::v_y, vr::v_z].into_iter().zip(dv) {
            m.set_input_derivative(r, 1, c).unwrap();
        }
        m.set_input_derivative(vr::rho, 1, drho).unwrap();
        let start = m.clone();
        let later = |u: u32, h: f64| {
            let mut n = start.clone();
            n.do_step(t + h, &mut |_, _| {}).unwrap();
            n.get_real(u).unwrap()
        };
        for u in outputs {
            let (y, h) = (m.get_real(u).unwrap(), 1e-4);
            let rate = |h: f64| (later(u, h) - y) / h;
            let fd = 2.0 * rate(h / 2.0) - rate(h);
            let d = m.output_derivative(u, 1).unwrap();
            let tol = 1e-6 * (fd.abs() + y.abs() / 0.3).max(1e-9);
            assert!(
                (d - fd).abs() <= tol,
                "{what}: d{u}/dt = {d}, difference {fd}"
            );
        }
        assert!(m.output_derivative(vr::F_x, 2).is_err(), "order 2");
    }
    // released while filling: the canopy is gone, nothing changes any more
    let mut m = at(Some(0.0), 0.02, v, rho);
    m.set_boolean(vr::release, true).unwrap();
    m.do_step(0.03, &mut |_, _| {}).unwrap();
    assert_eq!(m.get_real(vr::CDA), Ok(0.0));
    for u in [vr::CDA, vr::F_D, vr::F_z, vr::F_max] {
        assert_eq!(m.output_derivative(u, 1), Ok(0.0), "d{u}/dt once released");
    }
}

/// Every partial derivative against a central difference of the output, the inputs
/// changed at the current instant only (the run up to it is the same): while filling
/// above the recorded maximum of F_D (F_max follows F_D), inflated below it, with a line
/// stretch pending (t_f depends on v), stowed. Tolerance: the difference's truncation
/// error h²/6·|f‴| with h = 1e-6 of the input's scale, and its rounding, 1e-16/h of the
/// output: 1e-8 of the output's scale covers both with a margin of 100.
#[test]
fn partial_derivatives_are_central_differences() {
    use crate::fmi::model::Model;
    use crate::parachute_force_description::vr;
    let knowns = [vr::v_x, vr::v_y, vr::v_z, vr::rho];
    let unknowns = [
        vr::F_x,
        vr::F_y,
        vr::F_z,
        vr::F_D,
        vr::CDA,
        vr::t_ls,
        vr::t_f,
        vr::F_max,
        vr::t_O,
        vr::D0,
        vr::CDA0,
        vr::F_max_1,
        vr::t_O_1,
        vr::F_max_2,
        vr::t_O_2,
    ];
    let (v, rho) = ([12.0, -7.0, 60.0], 1.1);
    // (what, reefing line cut, line stretch, t, v at t); the reefed stage is cut while it
    // fills, so that stage 2 starts at its predecessor's peak
    let cases = [
        (
            "filling, above the maximum",
            None,
            Some(0.0),
            0.02,
            [12.0, -7.0, 61.0],
        ),
        (
            "inflated, below the maximum",
            None,
            Some(0.0),
            5.0,
            [12.0, -7.0, 50.0],
        ),
        ("line stretch pending", None, Some(0.5), 0.5, v),
        ("stowed", None, None, 0.3, v),
        (
            "stage 2 filling, above both peaks",
            Some(0.5),
            Some(0.0),
            0.52,
            [12.0, -7.0, 61.0],
        ),
        (
            "stage 2 filling, below its peak",
            Some(0.5),
            Some(0.0),
            0.52,
            [12.0, -7.0, 50.0],
        ),
    ];
    for (what, cut, t_ls, t, v_now) in cases {
        let now = |known: u32, x: f64| {
            let mut m = at_design(cut, t_ls, t, v, rho);
            for (r, c) in [vr::v_x, vr::v_y, vr::v_z].into_iter().zip(v_now) {
                m.set_real(r, c).unwrap();
            }
            m.set_real(known, x).unwrap();
            m
        };
        for (k, known) in knowns.iter().enumerate() {
            let (scale, x0) = if k < 3 { (60.0, v_now[k]) } else { (rho, rho) };
            let h = 1e-6 * scale;
            let f = |u: u32, x: f64| now(*known, x).get_real(u).unwrap();
            let mut m = now(*known, x0);
            for u in unknowns {
                let d = m.partial_derivative(u, *known).unwrap();
                let fd = (f(u, x0 + h) - f(u, x0 - h)) / (2.0 * h);
                let tol = 1e-8 * (f(u, x0).abs() / scale).max(fd.abs()).max(1e-6);
                assert!(
                    (d - fd).abs() <= tol,
                    "{what}: d{u}/d{known} = {d}, difference {fd}"
                );
            }
        }
    }
    // at the recorded maximum (F_D rising, recorded at the step's end) F_max has a kink:
    // its derivative is the right one, where the running maximum follows F_D
    let mut m = at(Some(0.0), 0.02, v, rho);
    let d = m.partial_derivative(vr::F_max, vr::v_z).unwrap();
    assert_eq!(d, m.partial_derivative(vr::F_D, vr::v_z).unwrap());
    assert!(d > 0.0);
    // at zero airspeed the Jacobian of F is 0 (|v|·v is flat there), not 0/0
    let mut m = at(Some(0.0), 5.0, v, rho);
    for r in [vr::v_x, vr::v_y, vr::v_z] {
        m.set_real(r, 0.0).unwrap();
    }
    for (u, k) in [vr::F_x, vr::F_y, vr::F_z].into_iter().zip(knowns) {
        assert_eq!(
            m.partial_derivative(u, k).unwrap(),
            0.0,
            "d{u}/d{k} at rest"
        );
    }
    // inputs and parameters are not unknowns, outputs and parameters not knowns
    let mut m = at(Some(0.0), 1.0, v, rho);
    assert!(m.partial_derivative(vr::v_x, vr::v_y).is_err());
    assert!(m.partial_derivative(vr::F_x, vr::F_D).is_err());
    assert!(m.partial_derivative(vr::F_x, vr::m).is_err());
}

#[test]
fn line_stretch_and_the_end_of_filling_are_reported_as_events() {
    use crate::fmi::model::{CoSimulation, Interface, Model};
    use crate::parachute_force_description::vr;
    let mut m = super::ParachuteForceModel::new();
    m.setup_experiment(1.0, None).unwrap();
    m.set_boolean(vr::deploy, false).unwrap();
    m.exit_initialization_mode(Interface::CoSimulation, &mut |_, _| {})
        .unwrap();
    assert_eq!(m.time(), 1.0, "the experiment's start time");
    let mut seen = Vec::new();
    m.do_step(1.5, &mut |_, a| seen.push(a.to_string()))
        .unwrap();
    assert!(seen.is_empty(), "stowed: {seen:?}");
    m.set_boolean(vr::deploy, true).unwrap();
    let t_f = m.get_real(vr::t_f).unwrap();
    m.do_step(1.5 + t_f / 2.0, &mut |_, a| seen.push(a.to_string()))
        .unwrap();
    assert_eq!(seen.len(), 1, "{seen:?}");
    assert!(seen[0].starts_with("line stretch at t = 1.5 s with airspeed "));
    assert!(seen[0].ends_with(&format!(": filling time t_f = {t_f} s")));
    // a step that ends exactly at the end of filling reports it, the next one does not,
    // also when it follows its inputs along a slope (a held one is not followed at all)
    m.do_step(1.5 + t_f, &mut |_, a| seen.push(a.to_string()))
        .unwrap();
    assert_eq!(
        seen[1..],
        [format!("canopy filled at t = {t_f} s after line stretch")]
    );
    m.set_input_derivative(vr::v_z, 1, -1.0).unwrap();
    m.do_step(1.5 + 2.0 * t_f, &mut |_, a| seen.push(a.to_string()))
        .unwrap();
    assert_eq!(seen.len(), 2, "{seen:?}");
}

#[test]
fn a_reference_without_a_value_is_named() {
    use crate::fmi::model::Model;
    let mut m = super::ParachuteForceModel::new();
    let want = super::Error::NoValue(super::VarType::Real, 9999);
    assert_eq!(want.to_string(), "Real value reference 9999 has no value");
    assert_eq!(m.get_real(9999), Err(want.clone()));
    assert_eq!(m.get_reals(&[9999], &mut [0.0]), Err(want));
}

#[test]
fn every_parameter_and_input_reads_back_what_was_set() {
    crate::fmi::model::check_read_back::<super::ParachuteForceModel>();
}

#[test]
fn one_value_read_alone_equals_the_batch_read() {
    // two code paths: the layer reads one value at a time when the time is asked for too
    use crate::fmi::model::{CoSimulation, Interface, Model};
    let mut m = super::ParachuteForceModel::new();
    m.exit_initialization_mode(Interface::CoSimulation, &mut |_, _| {})
        .unwrap();
    let t_f = m
        .get_real(crate::parachute_force_description::vr::t_f)
        .unwrap();
    m.do_step(t_f / 3.0, &mut |_, _| {}).unwrap();
    let reals: Vec<u32> = VARIABLES
        .iter()
        .filter(|v| v.ty == VarType::Real)
        .map(|v| v.vr)
        .filter(|r| Some(*r) != super::DESCRIPTION.independent)
        .collect();
    let mut batch = vec![f64::NAN; reals.len()];
    m.get_reals(&reals, &mut batch).unwrap();
    for (r, b) in reals.iter().zip(&batch) {
        assert_eq!(m.get_real(*r), Ok(*b), "vr {r}");
    }
}

#[test]
fn the_outputs_are_read_without_the_lookup_once_the_element_runs() {
    use crate::fmi::model::{Interface, Model};
    use crate::parachute_force_description::vr;
    let outputs = [
        vr::F_z,
        vr::F_x,
        vr::F_y,
        vr::F_D,
        vr::CDA,
        vr::F_max,
        vr::t_O,
    ];
    let calculated = [
        vr::t_ls,
        vr::t_f,
        vr::D0,
        vr::CD0,
        vr::n,
        vr::beta,
        vr::CDA0,
    ];
    let hot: Vec<u32> = outputs
        .iter()
        .chain(&calculated)
        .chain(&[vr::F_z])
        .copied()
        .collect();
    let mut values = vec![f64::NAN; hot.len()];
    // before initialization, and with a line stretch pending: the general way
    let mut m = super::ParachuteForceModel::new();
    assert!(!m.cached_reals(&hot, &mut values));
    m.exit_initialization_mode(Interface::CoSimulation, &mut |_, _| {})
        .unwrap();
    m.set_boolean(vr::deploy, true).unwrap();
    assert!(!m.cached_reals(&hot, &mut values));
    // while filling and inflated: every one, in any order, as get_real reads it
    for t in [0.3, 5.0] {
        let mut m = at(Some(0.0), t, [3.0, -2.0, 40.0], 1.1);
        assert!(m.cached_reals(&hot, &mut values), "t = {t}");
        for (r, v) in hot.iter().zip(&values) {
            assert_eq!(m.get_real(*r), Ok(*v), "vr {r} at t = {t}");
        }
        // a parameter, an input or the time among them: the general way
        for other in [vr::m, vr::v_x, vr::rho, 0] {
            assert!(!m.cached_reals(&[vr::F_x, other], &mut [0.0; 2]), "{other}");
        }
    }
}

#[test]
fn each_input_follows_its_own_derivative_over_a_step() {
    use crate::fmi::model::{CoSimulation, Interface, Model};
    use crate::parachute_force_description::vr;
    let mut m = super::ParachuteForceModel::new();
    m.exit_initialization_mode(Interface::CoSimulation, &mut |_, _| {})
        .unwrap();
    let inputs = [vr::v_x, vr::v_y, vr::v_z, vr::rho];
    let before = inputs.map(|r| m.get_real(r).unwrap());
    // slopes that are exact in binary, over a step of 0.25 s
    let slopes = [1.0, -2.0, 4.0, -0.5];
    for (r, s) in inputs.iter().zip(slopes) {
        m.set_input_derivative(*r, 1, s).unwrap();
    }
    m.do_step(0.25, &mut |_, _| {}).unwrap();
    for ((r, b), s) in inputs.iter().zip(before).zip(slopes) {
        assert_eq!(m.get_real(*r), Ok(b + 0.25 * s), "vr {r}");
    }
    // the derivatives held for that step only
    m.do_step(0.5, &mut |_, _| {}).unwrap();
    for ((r, b), s) in inputs.iter().zip(before).zip(slopes) {
        assert_eq!(m.get_real(*r), Ok(b + 0.25 * s), "vr {r}");
    }
    assert!(m.set_input_derivative(vr::v_x, 2, 1.0).is_err());
    assert!(m.set_input_derivative(vr::F_x, 1, 1.0).is_err());
}

#[test]
fn after_filling_a_slope_of_any_one_input_is_followed() {
    // a step after filling with held inputs follows nothing: one slope must undo that
    use crate::fmi::model::{CoSimulation, Interface, Model};
    use crate::parachute_force_description::vr;
    for r in [vr::v_x, vr::v_y, vr::v_z, vr::rho] {
        let mut m = super::ParachuteForceModel::new();
        m.exit_initialization_mode(Interface::CoSimulation, &mut |_, _| {})
            .unwrap();
        m.do_step(10.0, &mut |_, _| {}).unwrap();
        assert_eq!(m.get_integer(vr::phase), Ok(2), "inflated");
        let before = m.get_real(r).unwrap();
        // exact in binary over a step of 0.25 s
        m.set_input_derivative(r, 1, -0.5).unwrap();
        m.do_step(10.25, &mut |_, _| {}).unwrap();
        assert_eq!(m.get_real(r), Ok(before - 0.125), "vr {r}");
    }
}

/// The model itself refuses a Boolean value reference it does not have, to read or to
/// set (the layer checks first, but the model's answer does not lean on that).
#[test]
fn a_boolean_it_does_not_have_is_refused() {
    use super::*;
    let mut m = ParachuteForceModel::new();
    assert!(m.get_boolean(9999).is_err());
    assert!(m.set_boolean(9999, !start::deploy).is_err());
    assert_eq!(m.get_boolean(vr::deploy), Ok(start::deploy));
}

#[test]
fn the_design_mass_ratio_is_parachutes_r_m_for_the_same_canopy() {
    use crate::physics::{Inputs, Parachute};
    // Parachute sizes the same canopy for the same m, g, density and V_s (its rho is
    // ParachuteForce's rho_s)
    for m in [1.0, 100.0, 2e4] {
        let mut f = <super::ParachuteForceModel as crate::fmi::model::Model>::new();
        crate::fmi::model::Model::set_real(&mut f, super::vr::m, m).unwrap();
        let sizing = f.params.sizing().unwrap();
        let p = Parachute::new(&Inputs {
            m,
            ..Inputs::default()
        })
        .unwrap();
        let R_m = super::design_mass_ratio(&f.params, &sizing);
        assert!(
            (R_m / p.R_m - 1.0).abs() < 1e-15,
            "m = {m}: {R_m} against {}",
            p.R_m
        );
    }
}

/// A reefed element (two reefed stages cut 1.5 s and 1.8 s after a line stretch at the
/// start time, 1 s, at a held airspeed: the first fills before its cut, the second is cut
/// while filling). Co-Simulation stepped to each of its events (`next_event`) and to the
/// midpoints between logs each fill end and cut once, in the step that ends there, with
/// its time, stage and (for a cut) the drag area the next stage opens from; Model Exchange
/// taking the same events as time events logs the same texts, each once.
#[test]
fn a_reefed_elements_fill_ends_and_cuts_are_logged_once_with_their_times() {
    use crate::fmi::model::{CoSimulation, Interface, Model, ModelExchange};
    use crate::parachute_force_description::vr;
    let reefed = |interface| {
        let mut m = super::ParachuteForceModel::new();
        m.setup_experiment(1.0, None).unwrap();
        m.set_integer(vr::reef_stages, 2).unwrap();
        m.set_real(vr::reef_time_1, 1.5).unwrap();
        m.set_real(vr::reef_time_2, 1.8).unwrap();
        m.exit_initialization_mode(interface, &mut |_, _| {})
            .unwrap();
        m
    };
    let mut cs = reefed(Interface::CoSimulation);
    let t_f = cs.get_real(vr::t_f).unwrap();
    // every peak and its instant: each stage's, and the whole opening's
    const PEAKS: [u32; 8] = [
        vr::F_max_1,
        vr::t_O_1,
        vr::F_max_2,
        vr::t_O_2,
        vr::F_max_3,
        vr::t_O_3,
        vr::F_max,
        vr::t_O,
    ];
    let (mut t, mut cs_log, mut between) = (1.0, Vec::new(), Vec::new());
    let mut cs_peaks = Vec::new();
    while let Some(te) = cs.next_event(t, 100.0) {
        cs.do_step(0.5 * (t + te), &mut |_, a| between.push(a.to_string()))
            .unwrap();
        let mut said = Vec::new();
        cs.do_step(te, &mut |_, a| said.push(a.to_string()))
            .unwrap();
        let cda = cs.get_real(vr::CDA).unwrap();
        cs_log.push((te, said, cda));
        cs_peaks.push(PEAKS.map(|r| cs.get_real(r).unwrap()));
        t = te;
    }
    assert_eq!(
        between.len(),
        1,
        "only the line stretch between events: {between:?}"
    );
    assert!(between[0].starts_with("line stretch at t = 1 s"));
    let times: Vec<f64> = cs_log.iter().map(|e| e.0).collect();
    assert_eq!(times.len(), 4, "{cs_log:?}");
    let (t1, t4) = (1.0 + t_f, 2.8 + t_f);
    assert!((times[0] - t1).abs() < 1e-12 && (times[3] - t4).abs() < 1e-12);
    assert_eq!(times[1..3], [2.5, 2.8]);
    // the times since line stretch (at the start time, 1 s), as Parachute's and t_O_k
    let want = [
        format!("reefed stage 1 filled at t = {t_f} s after line stretch"),
        format!(
            "reefing line 1 cut at t = 1.5 s after line stretch: stage 2 opens from CDA = {} m2",
            cs_log[1].2
        ),
        format!(
            "reefing line 2 cut at t = 1.8 s after line stretch: stage 3 opens from CDA = {} m2",
            cs_log[2].2
        ),
        format!("canopy filled at t = {} s after line stretch", 1.8 + t_f),
    ];
    for ((_, said, _), w) in cs_log.iter().zip(&want) {
        assert_eq!(said, std::slice::from_ref(w));
    }
    let mut me = reefed(Interface::ModelExchange);
    let (mut me_log, mut me_peaks) = (Vec::new(), Vec::new());
    let mut next = me.event_update(&mut |_, _| {}).unwrap().next_event_time;
    while let Some(te) = next {
        me.set_time(te).unwrap();
        let mut said = Vec::new();
        next = me
            .event_update(&mut |_, a| said.push(a.to_string()))
            .unwrap()
            .next_event_time;
        me_log.push((te, said));
        me_peaks.push(PEAKS.map(|r| me.get_real(r).unwrap()));
    }
    // the peaks Model Exchange records at its time events are Co-Simulation's; a cut
    // starts its stage's peak at the cut (t_O_k since line stretch)
    assert_eq!(me_peaks, cs_peaks);
    assert_eq!((me_peaks[1][3], me_peaks[2][5]), (2.5 - 1.0, 2.8 - 1.0));
    // the same instants, the same texts: the fill ends and the cuts
    assert_eq!(me_log.iter().map(|e| e.0).collect::<Vec<_>>(), times);
    for (m, c) in me_log.iter().zip(&cs_log) {
        assert_eq!(m.1, c.1, "at t = {}", m.0);
    }
    // once: a completed integrator step at a fill end, then its event update and another
    // at the same instant log it at the first only
    let mut me = reefed(Interface::ModelExchange);
    me.event_update(&mut |_, _| {}).unwrap();
    me.set_time(0.5 * (1.0 + times[0])).unwrap();
    let mut said = Vec::new();
    me.completed_integrator_step(&mut |_, a| said.push(a.to_string()))
        .unwrap();
    assert!(said.is_empty(), "nothing before the fill end: {said:?}");
    me.set_time(times[0]).unwrap();
    me.completed_integrator_step(&mut |_, a| said.push(a.to_string()))
        .unwrap();
    for _ in 0..2 {
        me.event_update(&mut |_, a| said.push(a.to_string()))
            .unwrap();
    }
    assert_eq!(said, cs_log[0].1);
    // a state restored after the fill end does not log it again
    let mut w = crate::fmi::bytes::Writer::default();
    me.save(&mut w);
    let mut back = super::ParachuteForceModel::load(
        &mut crate::fmi::bytes::Reader::new(&w.buf),
        Interface::ModelExchange,
    )
    .unwrap();
    let mut again = Vec::new();
    back.event_update(&mut |_, a| again.push(a.to_string()))
        .unwrap();
    assert!(again.is_empty(), "{again:?}");
}

/// A canopy cut away while it fills logs no later fill end or cut: released at 0.6 s (set at
/// 0.5 s, taken by the next step or event; one reefed stage, its fill end at 1.29 s and its
/// cut at 2.25 s still ahead), the steps to 5.1 s log nothing, in Co-Simulation and in Model
/// Exchange (which logged "reefed stage 1 filled"), while the canopy is released (phase 4,
/// no drag area).
#[test]
fn a_released_canopy_logs_no_later_fill_end_or_cut() {
    use crate::fmi::model::{CoSimulation, Interface, Model, ModelExchange};
    use crate::parachute_force_description::vr;
    for kind in [Interface::CoSimulation, Interface::ModelExchange] {
        let mut m = super::ParachuteForceModel::new();
        m.set_integer(vr::reef_stages, 1).unwrap();
        m.exit_initialization_mode(kind, &mut |_, _| {}).unwrap();
        let mut seen = Vec::new();
        let to = |m: &mut super::ParachuteForceModel, t: f64, seen: &mut Vec<String>| {
            let mut log = |_, a: std::fmt::Arguments<'_>| seen.push(a.to_string());
            if kind == Interface::CoSimulation {
                m.do_step(t, &mut log).unwrap();
            } else {
                m.set_time(t).unwrap();
                m.event_update(&mut log).unwrap();
            }
        };
        to(&mut m, 0.25, &mut seen);
        to(&mut m, 0.5, &mut seen);
        let t_f = m.get_real(vr::t_f).unwrap();
        assert!(t_f > 0.5, "stage 1 still fills at the release: t_f = {t_f}");
        m.set_boolean(vr::release, true).unwrap();
        to(&mut m, 0.6, &mut seen);
        let before = seen.len();
        for k in 1..=45 {
            to(&mut m, 0.5 + k as f64 * 0.1, &mut seen);
        }
        assert_eq!(seen[before..], [] as [String; 0], "{kind:?}: {seen:?}");
        assert_eq!(m.get_integer(vr::phase), Ok(4), "{kind:?}");
        assert_eq!(m.get_real(vr::CDA), Ok(0.0), "{kind:?}");
    }
}
