//! A host program for valgrind memcheck (`cargo xtask test` runs it under valgrind): loads the
//! FMU's shared library and loops over instantiate, initialize, run, FMU states (get, set,
//! serialize, deserialize, free), directional and output derivatives, Model Exchange calls,
//! a refused call with its reset, and free. Every other round is a reefed design (1 to 3
//! reefed stages at the XML's default ratios and cut times), whose runs cross cuts and fill
//! ends and whose states carry the stages.
//!
//! The same for ParachuteForce's library when it is given: steps along input paths (held and
//! with input derivatives), the reefed designs, a release, FMU states, a refused call and
//! reset, Model Exchange events.
//!
//! Then both libraries' FMI 3.0 functions (each binary exports both versions): Co-Simulation
//! steps, directional and adjoint derivatives, FMU states, a refused call and reset, Model
//! Exchange.
//!
//! And ParachuteDescent's library when it is given: Co-Simulation to the touchdown (the
//! step that ends there returns fmi2Discard), FMU states in flight, a refused call and
//! reset, Model Exchange through time and state events; the FMI 3.0 step that ends the
//! descent.
//!
//! usage: memcheck LIBRARY [ROUNDS [FORCE_LIBRARY [DESCENT_LIBRARY]]]

use fmu_test_host::host;
use fmu_test_host::host3;

use host::{Api, Fmu};
use parachute::parachute_description::vr;

/// OK, or Warning: a reefed stage that starts outside Eq. 2's validated airspeeds.
const WARNING: i32 = 1;

fn main() {
    let mut args = std::env::args().skip(1);
    let lib = args.next().expect("usage: memcheck LIBRARY [ROUNDS]");
    let rounds: usize = args.next().and_then(|s| s.parse().ok()).unwrap_or(20);
    // SAFETY: loading the FMU's own shared library runs no initialisers beyond Rust's std.
    let library = unsafe { libloading::Library::new(&lib) }.expect("load the library");
    let api = Api::load_model(&library, parachute::parachute_description::GUID);
    let mut checksum = 0.0;
    for k in 0..rounds {
        // Co-Simulation
        let mut f = Fmu::new(&api);
        f.set_integer(vr::canopy, 1 + (k % 16) as i32);
        f.set_real(vr::m, 50.0 + k as f64);
        f.set_integer(vr::reef_stages, reef_stages(k));
        f.initialize(Some(1e-10));
        let mut out = [0.0; 3];
        for s in 0..200 {
            assert!(f.do_step(s as f64 * 0.02, 0.02) <= WARNING);
            assert_eq!(f.get_reals(&[vr::V, vr::x, vr::F_D], &mut out), 0);
        }
        checksum += out[1] + f.partial(vr::F_D, vr::V) + f.output_derivative(vr::V, 2);
        // a reefed design has cut its first reefing line by t = 4 s
        assert_eq!(f.get_integer(vr::stage) > 1, reef_stages(k) > 0);
        checksum += f.get_real(vr::F_max_2);
        f.fmu_state_round_trip();
        // a refused call, then reset and run again
        let mut v = [0.0];
        assert_eq!(f.get_reals(&[9999], &mut v), 3);
        f.reset();
        f.initialize(None);
        assert!(f.do_step(0.0, 1.0) <= WARNING);
        drop(f);
        // Model Exchange
        let mut m = Fmu::new_me(&api);
        m.set_integer(vr::reef_stages, reef_stages(k));
        m.initialize(None);
        m.enter_continuous_time();
        m.set_point(0.3, [90.0, 25.0]);
        checksum += m.derivatives()[0] + m.partial(vr::der_V, vr::m);
        // the first cut (reef_time_1's default, 2 s) as the time event it is announced as
        m.event_at(2.0, [60.0, 150.0]);
        assert_eq!(m.get_integer(vr::stage), 1 + i32::from(reef_stages(k) > 0));
        checksum += m.derivatives()[0];
        m.fmu_state_round_trip();
    }
    let force = args.next();
    if let Some(force) = &force {
        checksum += force_rounds(force, rounds);
    }
    checksum += fmi3_rounds(
        &library,
        parachute::parachute_description::GUID,
        rounds,
        true,
    );
    if let Some(force) = &force {
        // SAFETY: as for the first library.
        let library = unsafe { libloading::Library::new(force) }.expect("load the library");
        checksum += fmi3_rounds(
            &library,
            parachute::parachute_force_description::GUID,
            rounds,
            false,
        );
    }
    if let Some(descent) = args.next() {
        checksum += descent_rounds(&descent, rounds);
    }
    host::take_log();
    host3::take_log();
    println!("{rounds} rounds, checksum {checksum:.6}");
}

/// ParachuteDescent's calls, `rounds` times (odd rounds without the drogue, every third
/// with a time trigger); returns a checksum.
fn descent_rounds(lib: &str, rounds: usize) -> f64 {
    use parachute::parachute_descent_description::{vr, GUID};
    // SAFETY: as for the first library.
    let library = unsafe { libloading::Library::new(lib) }.expect("load the library");
    let api = Api::load_model(&library, GUID);
    let mut checksum = 0.0;
    for k in 0..rounds {
        let design = |f: &mut Fmu| {
            f.set_boolean(vr::drogue_used, k % 2 == 0);
            f.set_integer(vr::main_trigger, i32::from(k % 3 != 0));
            f.set_real(vr::h0, 800.0 + 10.0 * k as f64);
            f.set_real(vr::main_h_trigger, 500.0);
        };
        let mut f = Fmu::new(&api);
        design(&mut f);
        f.initialize(None);
        let mut t = 0.0;
        // to the touchdown: the step that reaches it returns fmi2Discard
        while f.do_step(t, 5.0) <= WARNING {
            t += 5.0;
            if t == 20.0 {
                f.fmu_state_round_trip();
            }
        }
        checksum += f.get_real(vr::t_td) + f.get_real(vr::main_F_max);
        let mut v = [0.0];
        assert_eq!(f.get_reals(&[9999], &mut v), 3);
        f.reset();
        design(&mut f);
        f.initialize(None);
        assert!(f.do_step(0.0, 1.0) <= WARNING);
        drop(f);
        // Model Exchange: the states are six; a time event (the drogue's line stretch, or
        // the main's time trigger) and a state event (below the trigger altitude)
        let mut m = Fmu::new_me(&api);
        design(&mut m);
        m.initialize(None);
        m.enter_continuous_time();
        let n = 6;
        checksum += m.derivatives_of(n)[5];
        m.set_time(1.0);
        m.enter_event_mode();
        m.event_iteration();
        m.enter_continuous_time_mode();
        checksum += m.derivatives_of(n)[3] + m.get_real(vr::z_touchdown);
        m.fmu_state_round_trip();
    }
    checksum + descent3(&library, GUID)
}

/// The FMI 3.0 step that ends ParachuteDescent's descent.
fn descent3(library: &libloading::Library, guid: &'static str) -> f64 {
    let api = host3::Api3::load(library, guid);
    let mut f = host3::Fmu3::with_event_mode(&api, true);
    f.initialize(false);
    let mut t = 0.0;
    loop {
        let (st, _, _, last, stop) = f.do_step_end(t, 50.0);
        assert!(st <= WARNING);
        t = last;
        if stop {
            return t;
        }
    }
}

/// ParachuteForce's calls, `rounds` times; returns a checksum.
fn force_rounds(lib: &str, rounds: usize) -> f64 {
    use parachute::parachute_force_description::{vr, GUID};
    // SAFETY: as for the first library.
    let library = unsafe { libloading::Library::new(lib) }.expect("load the library");
    let api = Api::load_model(&library, GUID);
    let mut checksum = 0.0;
    for k in 0..rounds {
        let mut f = Fmu::new(&api);
        f.set_real(vr::m, 50.0 + k as f64);
        f.set_integer(vr::reef_stages, reef_stages(k));
        f.initialize(None);
        let mut out = [0.0; 4];
        for s in 0..200 {
            // a reefed round cuts the canopy away after 3 s
            assert_eq!(f.set_boolean(vr::release, k % 2 == 1 && s >= 150), 0);
            f.set_real(vr::v_x, 3.0);
            f.set_real(vr::v_z, 100.0 - s as f64 * 0.4);
            assert_eq!(f.set_input_slopes(&[vr::v_z], &[-20.0]), 0);
            assert!(f.do_step(s as f64 * 0.02, 0.02) <= WARNING);
            assert_eq!(
                f.get_reals(&[vr::F_x, vr::F_y, vr::F_z, vr::F_max], &mut out),
                0
            );
        }
        assert_eq!(f.get_integer(vr::phase) == 4, k % 2 == 1);
        checksum += out[3];
        f.fmu_state_round_trip();
        let mut v = [0.0];
        assert_eq!(f.get_reals(&[9999], &mut v), 3);
        f.reset();
        f.initialize(None);
        assert!(f.do_step(0.0, 1.0) <= WARNING);
        drop(f);
        let mut m = Fmu::new_me(&api);
        m.set_integer(vr::reef_stages, reef_stages(k));
        m.initialize(None);
        m.enter_continuous_time();
        checksum += m.get_real(vr::t_f);
        m.fmu_state_round_trip();
    }
    checksum
}

/// Round `k`'s number of reefed stages: 0 in even rounds, 1 to 3 in odd ones.
fn reef_stages(k: usize) -> i32 {
    if k % 2 == 0 {
        0
    } else {
        1 + (k / 2 % 3) as i32
    }
}

/// The FMI 3.0 functions of the library with instantiation token `token`, `rounds` times;
/// `payload`: the model is Parachute (states, its variables), else ParachuteForce.
fn fmi3_rounds(
    library: &libloading::Library,
    token: &'static str,
    rounds: usize,
    payload: bool,
) -> f64 {
    use host3::{Api3, Fmu3};
    let api = Api3::load(library, token);
    let (m, out, known, reef) = if payload {
        (vr::m, vr::F_D, vr::V, vr::reef_stages)
    } else {
        use parachute::parachute_force_description::vr as f;
        (f::m, f::F_D, f::v_z, f::reef_stages)
    };
    let mut checksum = 0.0;
    for k in 0..rounds {
        let mut f = Fmu3::new(&api, false);
        assert_eq!(f.set_float64(m, 50.0 + k as f64), 0);
        assert_eq!(f.set_int32(reef, reef_stages(k)), 0);
        f.initialize(false);
        for s in 0..200 {
            assert!(f.do_step(s as f64 * 0.02, 0.02) <= WARNING);
        }
        let (d, a) = f.partials(out, known);
        checksum += f.get_float64(out) + d + a;
        f.fmu_state_round_trip();
        let mut v = [0.0];
        assert_eq!(f.get_float64s(&[9999], &mut v), 3);
        assert_eq!(f.reset(), 0);
        f.initialize(false);
        assert!(f.do_step(0.0, 1.0) <= WARNING);
        drop(f);
        let mut me = Fmu3::new(&api, true);
        me.initialize(true);
        checksum += me.get_float64(out);
        me.fmu_state_round_trip();
    }
    checksum
}
