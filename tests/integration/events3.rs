//! FMI 3.0 Co-Simulation's Event Mode and early return through the in-process exports of
//! every model (the same runs as tests/integration/fmi3_import.rs gives the packaged FMUs
//! through the `fmi` crate, here where a change to the layer or a model is seen at once):
//! the steps end at the model's events, exactly there, never twice, and a step that ends at
//! an event anyway is not an early return.

use crate::common::host3::{take_log, Fmu3};
use crate::common::subject::Subject;
use parachute::{parachute_description, parachute_force_description};

const OK: i32 = 0;
const ERROR: i32 = 3;

/// Instant and outputs.
type Row = (f64, Vec<f64>);

/// A run of `f` (initialized, in Step Mode) with steps to the multiples of `h` up to
/// `t_end`, `set` before each step; (the rows at the steps that reported an event, the rows
/// at every step's end).
fn run(
    f: &mut Fmu3,
    h: f64,
    t_end: f64,
    out: &[u32],
    set: &dyn Fn(&mut Fmu3, f64),
) -> (Vec<Row>, Vec<Row>) {
    let (mut t, mut events, mut ends) = (0.0, Vec::new(), Vec::new());
    while t < t_end - 1e-9 {
        set(f, t);
        let next = ((t / h + 1e-9).floor() + 1.0) * h;
        let (st, event, early, last) = f.do_step_flags(t, next - t);
        assert_eq!(st, OK, "{:?}", take_log());
        assert_eq!(
            early,
            last < next,
            "early return iff the step ended before {next}"
        );
        assert!(
            last > t,
            "a step that returned early went forward ({t} -> {last})"
        );
        t = last;
        let mut v = vec![0.0; out.len()];
        assert_eq!(f.get_float64s(out, &mut v), OK);
        if event {
            events.push((t, v.clone()));
            assert_eq!(
                // SAFETY: a live instance; no pointers.
                unsafe { (f.api.enter_event_mode)(f.c) },
                OK,
                "{:?}",
                take_log()
            );
            f.update_discrete_states();
            // SAFETY: as above.
            assert_eq!(unsafe { (f.api.enter_step_mode)(f.c) }, OK);
        }
        ends.push((t, v));
    }
    (events, ends)
}

fn close(got: f64, want: f64) -> bool {
    (got - want).abs() <= 4.0 * f64::EPSILON * want.abs()
}

#[test]
fn parachutes_steps_end_at_the_shock_t_f_and_steady_and_nowhere_else() {
    use parachute_description::vr;
    let s = Subject::parachute();
    let out = [
        vr::V,
        vr::F_D,
        vr::F_max,
        vr::CDA,
        vr::CDA0,
        vr::t_O,
        vr::t_f,
        vr::t_steady,
    ];
    let none = |_: &mut Fmu3, _: f64| {};
    let mut f = Fmu3::with_event_mode(&s.api3, true);
    f.initialize(false);
    let (events, ends) = run(&mut f, 0.5, 10.0, &out, &none);
    let last = &ends.last().unwrap().1;
    let want = [last[5], last[6], last[7]]; // t_O, t_f, t_steady
    let times: Vec<f64> = events.iter().map(|e| e.0).collect();
    assert_eq!(times.len(), 3, "{times:?}");
    assert!(
        times.iter().zip(want).all(|(g, w)| close(*g, w)),
        "{times:?} vs {want:?}"
    );
    assert_eq!(events[0].1[1], events[0].1[2], "F_D is F_max at the peak");
    assert_eq!(events[1].1[3], events[1].1[4], "(CDA) is (CDA)0 at t_f");
    // at the regular points, the run without events bit for bit
    let mut plain = s.instance3(false);
    plain.initialize(false);
    let (no_events, regular) = run(&mut plain, 0.5, 10.0, &out, &none);
    assert!(no_events.is_empty(), "no events without eventModeUsed");
    let grid: Vec<&Row> = ends.iter().filter(|e| !times.contains(&e.0)).collect();
    assert_eq!(grid.len(), regular.len());
    for (a, b) in grid.iter().zip(&regular) {
        let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
        assert_eq!((a.0, bits(&a.1)), (b.0, bits(&b.1)));
    }
    // without early return, each event is reported at the end of its step
    let mut late = Fmu3::with_event_mode(&s.api3, false);
    late.initialize(false);
    let (reported, _) = run(&mut late, 0.5, 10.0, &out, &none);
    let at: Vec<f64> = reported.iter().map(|e| e.0).collect();
    let mut ceil: Vec<f64> = want.iter().map(|t| (t / 0.5).ceil() * 0.5).collect();
    ceil.dedup();
    assert_eq!(at, ceil);
}

/// A reefed Parachute (two reefed stages; the first fills before its cut at 1 s, the second
/// is cut while filling at 1.3 s): the steps end at every stage start and fill end, at each
/// peak and at the steady instant, exactly there (the physics core's event instants), and
/// at the regular points it is the run without events bit for bit.
#[test]
fn a_reefed_parachutes_steps_end_at_every_stage_event() {
    use parachute::physics::{Inputs, Parachute, Trajectory};
    use parachute_description::vr;
    let s = Subject::parachute();
    let out = [
        vr::V,
        vr::F_D,
        vr::F_max,
        vr::F_max_1,
        vr::F_max_2,
        vr::F_max_3,
    ];
    let none = |_: &mut Fmu3, _: f64| {};
    let reefed = |f: &mut Fmu3| {
        assert_eq!(f.set_int32(vr::reef_stages, 2), OK);
        for (r, v) in [
            (vr::reef_time_1, 1.0),
            (vr::reef_time_2, 1.3),
            (vr::reef_n_1, 3.0),
        ] {
            assert_eq!(f.set_float64(r, v), OK);
        }
        f.initialize(false);
    };
    let mut f = Fmu3::with_event_mode(&s.api3, true);
    reefed(&mut f);
    let (events, ends) = run(&mut f, 0.5, 10.0, &out, &none);
    let mut inputs = Inputs::default();
    inputs.reefing.stages = 2;
    (inputs.reefing.reef[0].time, inputs.reefing.reef[1].time) = (1.0, 1.3);
    inputs.reefing.reef[0].n = Some(3.0);
    let tr = Trajectory::new(Parachute::new(&inputs).unwrap(), 1e-12).unwrap();
    let mut want: Vec<f64> = tr.event_times().filter(|t| *t < 10.0).collect();
    want.sort_by(f64::total_cmp);
    let times: Vec<f64> = events.iter().map(|e| e.0).collect();
    assert_eq!(times.len(), want.len(), "{times:?} vs {want:?}");
    assert!(
        times.iter().zip(&want).all(|(g, w)| close(*g, *w)),
        "{times:?} vs {want:?}"
    );
    // two cuts, two fill ends (the second stage is cut), a peak or more, steady
    assert!(want.len() >= 6, "{want:?}");
    let mut plain = s.instance3(false);
    reefed(&mut plain);
    let (no_events, regular) = run(&mut plain, 0.5, 10.0, &out, &none);
    assert!(no_events.is_empty());
    // the first cut, at 1 s, is a regular point too
    let grid: Vec<&Row> = ends.iter().filter(|e| (e.0 / 0.5).fract() == 0.0).collect();
    assert_eq!(grid.len(), regular.len());
    for (a, b) in grid.iter().zip(&regular) {
        let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
        assert_eq!((a.0, bits(&a.1)), (b.0, bits(&b.1)));
    }
}

/// A reefed ParachuteForce at a held airspeed (two reefed stages cut at 1 s and 1.3 s, the
/// first filling before its cut): a step ends early exactly where the canopy's phase or stage
/// changes and nowhere else; each event is what it claims (a cut at t_ls + reef_time_k that
/// starts the next stage, or a fill end where the stage's drag area reaches its target), and
/// at the regular points it is the run without events bit for bit.
#[test]
fn a_reefed_force_elements_steps_end_at_every_cut_and_fill_end() {
    use parachute_force_description::vr;
    let s = Subject::force();
    let out = [vr::F_D, vr::F_max, vr::CDA, vr::F_max_1, vr::F_max_2];
    let reefed = |f: &mut Fmu3| {
        assert_eq!(f.set_int32(vr::reef_stages, 2), OK);
        for (r, v) in [
            (vr::reef_time_1, 1.0),
            (vr::reef_time_2, 1.3),
            (vr::reef_n_1, 3.0),
        ] {
            assert_eq!(f.set_float64(r, v), OK);
        }
        f.initialize(false);
    };
    // (t, phase, stage) after every step; the step that reported an event
    let mut f = Fmu3::with_event_mode(&s.api3, true);
    reefed(&mut f);
    let (t_f, cda0, ratio_1) = (
        f.get_float64(vr::t_f),
        f.get_float64(vr::CDA0),
        f.get_float64(vr::reef_ratio_1),
    );
    assert_eq!(f.get_float64(vr::t_ls), 0.0);
    let (mut t, mut was, mut events, mut ends) = (0.0_f64, (1, 1), Vec::new(), Vec::new());
    while t < 4.0 - 1e-9 {
        let next = ((t / 0.5 + 1e-9).floor() + 1.0) * 0.5;
        let (st, event, early, last) = f.do_step_flags(t, next - t);
        assert_eq!((st, early), (OK, last < next), "{:?}", take_log());
        t = last;
        let now = (f.get_int32(vr::phase), f.get_int32(vr::stage));
        assert_eq!(event, now != was, "an event at {t} iff {was:?} -> {now:?}");
        let mut v = vec![0.0; out.len()];
        assert_eq!(f.get_float64s(&out, &mut v), OK);
        if event {
            events.push((t, now, v[2]));
            // SAFETY: a live instance; no pointers.
            assert_eq!(unsafe { (f.api.enter_event_mode)(f.c) }, OK);
            f.update_discrete_states();
            // SAFETY: as above.
            assert_eq!(unsafe { (f.api.enter_step_mode)(f.c) }, OK);
        }
        was = now;
        ends.push((t, v));
    }
    // stage 1 fills at t_f to ratio_1·(CDA)0 and holds; the cuts at 1 s and 1.3 s; the full
    // canopy's fill end last
    assert!(t_f < 1.0, "{t_f}");
    let [first, cut_1, cut_2, .., full] = events[..] else {
        panic!("{events:?}")
    };
    assert!(close(first.0, t_f) && first.1 == (3, 1), "{first:?}");
    assert!(
        close(first.2, ratio_1 * cda0),
        "{first:?} vs {}",
        ratio_1 * cda0
    );
    assert_eq!((cut_1.0, cut_1.1 .1, cut_2.0, cut_2.1 .1), (1.0, 2, 1.3, 3));
    assert_eq!((full.1, full.2), ((2, 3), cda0), "{full:?}");
    assert_eq!(
        events.len(),
        4,
        "the second stage is cut while it fills: {events:?}"
    );
    // the regular points: the run without events
    let mut plain = s.instance3(false);
    reefed(&mut plain);
    let none = |_: &mut Fmu3, _: f64| {};
    let (no_events, regular) = run(&mut plain, 0.5, 4.0, &out, &none);
    assert!(no_events.is_empty());
    let grid: Vec<&Row> = ends.iter().filter(|e| (e.0 / 0.5).fract() == 0.0).collect();
    assert_eq!(grid.len(), regular.len());
    for (a, b) in grid.iter().zip(&regular) {
        let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
        assert_eq!((a.0, bits(&a.1)), (b.0, bits(&b.1)));
    }
}

#[test]
fn a_step_that_ends_at_an_event_is_not_an_early_return() {
    use parachute_description::vr;
    let s = Subject::parachute();
    let mut f = Fmu3::with_event_mode(&s.api3, true);
    f.initialize(false);
    let t_f = f.get_float64(vr::t_f);
    // the first event is the peak, before t_f: a step to it returns early
    let (st, event, early, t_O) = f.do_step_flags(0.0, t_f);
    assert_eq!((st, event, early), (OK, true, true));
    assert!(t_O < t_f);
    // from the peak a step of exactly t_f - t_O ends at t_f, the next event: not early
    let (st, event, early, last) = f.do_step_flags(t_O, t_f - t_O);
    assert_eq!((st, event, early), (OK, true, false), "{last} vs {t_f}");
    assert_eq!(last, t_O + (t_f - t_O));
}

#[test]
fn the_force_elements_step_ends_at_the_end_of_filling_of_a_line_stretch_just_set() {
    use parachute_force_description::vr;
    let s = Subject::force();
    let out = [vr::F_D, vr::F_max, vr::t_ls, vr::t_f];
    let mut f = Fmu3::with_event_mode(&s.api3, true);
    assert_eq!(
        // SAFETY: one value reference and one byte.
        unsafe { (s.api3.set_boolean)(f.c, &vr::deploy, 1, &0, 1) },
        OK
    );
    f.initialize(false);
    // deploy at 0.5 s: the line stretch is pending when the next step asks for events
    let set = |f: &mut Fmu3, t: f64| {
        assert_eq!(f.set_float64(vr::v_z, 100.0 - 5.0 * t), OK);
        if t == 0.5 {
            assert_eq!(
                // SAFETY: as above.
                unsafe { (f.api.set_boolean)(f.c, &vr::deploy, 1, &1, 1) },
                OK
            );
        }
    };
    let (events, ends) = run(&mut f, 0.5, 3.0, &out, &set);
    assert_eq!(events.len(), 1, "{events:?}");
    let (te, v) = &events[0];
    assert_eq!(v[2], 0.5, "line stretch at 0.5 s");
    assert!(close(*te, v[2] + v[3]), "{te} vs {v:?}");
    assert_eq!(v[0], v[1], "F_D is F_max at the end of filling");
    assert!(ends.last().unwrap().1[1] >= v[1]);
}

#[test]
fn event_mode_is_entered_where_it_exists_only() {
    for s in Subject::all() {
        // Model Exchange, from Continuous-Time Mode
        let mut me = s.instance3(true);
        me.initialize(true);
        // SAFETY: a live instance; no pointers.
        assert_eq!(unsafe { (s.api3.enter_event_mode)(me.c) }, OK, "{}", s.name);
        // Co-Simulation with eventModeUsed: Event Mode after initialization, and from a step
        let mut cs = Fmu3::with_event_mode(&s.api3, false);
        cs.initialize(false);
        assert_eq!(cs.do_step(0.0, 0.01), OK);
        // SAFETY: as above.
        assert_eq!(unsafe { (s.api3.enter_event_mode)(cs.c) }, OK, "{}", s.name);
        // without it, fmi3EnterEventMode is an error that says why
        let mut plain = s.instance3(false);
        plain.initialize(false);
        take_log();
        // SAFETY: as above.
        assert_eq!(unsafe { (s.api3.enter_event_mode)(plain.c) }, ERROR);
        assert!(take_log()
            .iter()
            .any(|(_, m)| m.contains("eventModeUsed = false")));
    }
}

/// A line stretch set just before a step that is long enough to hold the whole filling: the
/// step ends at its end (the model finds the pending line stretch's filling time).
#[test]
fn a_step_after_a_line_stretch_just_set_ends_at_its_end_of_filling() {
    use parachute_force_description::vr;
    let s = Subject::force();
    let mut f = Fmu3::with_event_mode(&s.api3, true);
    assert_eq!(
        // SAFETY: one value reference and one byte, then the same on a live instance.
        unsafe { (s.api3.set_boolean)(f.c, &vr::deploy, 1, &0, 1) },
        OK
    );
    f.initialize(false);
    assert_eq!(f.do_step(0.0, 0.5), OK);
    assert_eq!(
        // SAFETY: as above.
        unsafe { (s.api3.set_boolean)(f.c, &vr::deploy, 1, &1, 1) },
        OK
    );
    let (st, event, early, last) = f.do_step_flags(0.5, 3.0);
    assert_eq!((st, event, early), (OK, true, true), "{:?}", take_log());
    let t_f = f.get_float64(vr::t_f);
    assert_eq!(f.get_float64(vr::t_ls), 0.5);
    assert!(close(last, 0.5 + t_f), "{last} vs {}", 0.5 + t_f);
    assert_eq!(f.get_float64(vr::F_D), f.get_float64(vr::F_max));
}

/// A master that accumulates its time (t += 0.1) reaches 0.7999999999999999, one ulp before
/// a cut at 0.8 s: the step from there must still report the cut, with an early return to
/// 0.8 exactly, in every model with reefed stages; and a cut 1e-13 s ahead is the one the
/// step returns at, not a later event. The slack of 1000 ulps is for accepting the master's
/// own communication point, not for passing over the model's events.
#[test]
fn an_event_an_ulp_after_the_communication_point_is_reported() {
    for s in Subject::all() {
        if !s
            .description
            .variables
            .iter()
            .any(|v| v.name == "reef_time_1")
        {
            continue;
        }
        for (cut, name) in [(0.8, "0.8"), (0.7 + 0.1 + 1e-13, "0.8 + 1e-13")] {
            let mut f = Fmu3::with_event_mode(&s.api3, true);
            assert_eq!(f.set_int32(s.vr("reef_stages"), 1), OK);
            assert_eq!(f.set_float64(s.vr("reef_time_1"), cut), OK);
            f.initialize(false);
            let (mut t, mut stops) = (0.0, Vec::new());
            for _ in 0..9 {
                let (st, event, early, last) = f.do_step_flags(t, 0.1);
                assert_eq!(st, OK, "{:?}", take_log());
                if event {
                    stops.push((t, early, last));
                    // SAFETY: a live instance; no pointers.
                    assert_eq!(unsafe { (f.api.enter_event_mode)(f.c) }, OK);
                    f.update_discrete_states();
                    // SAFETY: as above.
                    assert_eq!(unsafe { (f.api.enter_step_mode)(f.c) }, OK);
                }
                // the master's own accumulated time, unless the step ended early
                t = if early { last } else { t + 0.1 };
            }
            let at_cut = stops.iter().find(|(_, early, last)| *early && *last == cut);
            assert!(
                at_cut.is_some(),
                "{}: cut at {name}: no early return there: {stops:?}",
                s.name
            );
        }
    }
}

/// A discrete input seen in Co-Simulation's Event Mode is committed there: a `release`
/// pulse (true in Event Mode, fmi3UpdateDiscreteStates, false again before Step Mode) cuts
/// the canopy away for good, and a `deploy` pulse stretches its lines, as in Model Exchange.
#[test]
fn a_pulse_set_in_event_mode_is_committed_there() {
    use parachute_force_description::vr;
    let s = Subject::force();
    let set_bool = |f: &Fmu3, r: u32, v: u8| {
        // SAFETY: one value reference and one byte.
        assert_eq!(unsafe { (f.api.set_boolean)(f.c, &r, 1, &v, 1) }, OK);
    };
    for pulse in [vr::deploy, vr::release] {
        let mut f = Fmu3::with_event_mode(&s.api3, false);
        // deployed from the start for the release pulse, stowed for the deploy pulse
        set_bool(&f, vr::deploy, u8::from(pulse == vr::release));
        f.initialize(false);
        assert_eq!(f.set_float64(vr::v_z, 80.0), OK);
        assert_eq!(f.do_step(0.0, 0.5), OK);
        // SAFETY: a live instance; no pointers.
        assert_eq!(unsafe { (f.api.enter_event_mode)(f.c) }, OK);
        set_bool(&f, pulse, 1);
        f.update_discrete_states();
        set_bool(&f, pulse, 0);
        // SAFETY: as above.
        assert_eq!(unsafe { (f.api.enter_step_mode)(f.c) }, OK);
        assert_eq!(f.do_step(0.5, 0.5), OK, "{:?}", take_log());
        let mut v = [0.0; 3];
        assert_eq!(f.get_float64s(&[vr::F_D, vr::t_ls, vr::CDA], &mut v), OK);
        let mut phase = [-1i32];
        // SAFETY: one value reference, one Int32.
        let st = unsafe { (f.api.get_int32)(f.c, &vr::phase, 1, phase.as_mut_ptr(), 1) };
        assert_eq!(st, OK);
        if pulse == vr::release {
            assert_eq!((phase[0], v[0]), (4, 0.0), "released for good: {v:?}");
        } else {
            assert_eq!(v[1], 0.5, "the line stretch at the event: {v:?}");
            assert!(
                v[0] > 0.0 && phase[0] != 0,
                "deployed: {v:?} phase {phase:?}"
            );
        }
    }
}
