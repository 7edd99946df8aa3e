//! A host program for valgrind memcheck (`cargo xtask test` runs it under valgrind): loads the
//! FMU's shared library and loops over instantiate, initialize, run, FMU states (get, set,
//! serialize, deserialize, free), directional and output derivatives, Model Exchange calls,
//! a refused call with its reset, and free.
//!
//! The same for ParachuteForce's library when it is given: steps along input paths (held and
//! with input derivatives), FMU states, a refused call and reset, Model Exchange events.
//!
//! usage: memcheck LIBRARY [ROUNDS [FORCE_LIBRARY]]

#[path = "../tests/integration/common/host.rs"]
#[allow(dead_code)] // a host for every test; this program uses part of it
mod host;

use host::{Api, Fmu};
use parachute::model_description::vr;

fn main() {
    let mut args = std::env::args().skip(1);
    let lib = args.next().expect("usage: memcheck LIBRARY [ROUNDS]");
    let rounds: usize = args.next().and_then(|s| s.parse().ok()).unwrap_or(20);
    // SAFETY: loading the FMU's own shared library runs no initialisers beyond Rust's std.
    let library = unsafe { libloading::Library::new(&lib) }.expect("load the library");
    let api = Api::load(&library);
    let mut checksum = 0.0;
    for k in 0..rounds {
        // Co-Simulation
        let mut f = Fmu::new(&api);
        f.set_integer(vr::canopy, 1 + (k % 16) as i32);
        f.set_real(vr::m, 50.0 + k as f64);
        f.initialize(Some(1e-10));
        let mut out = [0.0; 3];
        for s in 0..200 {
            assert_eq!(f.do_step(s as f64 * 0.02, 0.02), 0);
            assert_eq!(f.get_reals(&[vr::V, vr::x, vr::F_D], &mut out), 0);
        }
        checksum += out[1] + f.partial(vr::F_D, vr::V) + f.output_derivative(vr::V, 2);
        f.fmu_state_round_trip();
        // a refused call, then reset and run again
        let mut v = [0.0];
        assert_eq!(f.get_reals(&[9999], &mut v), 3);
        f.reset();
        f.initialize(None);
        assert_eq!(f.do_step(0.0, 1.0), 0);
        drop(f);
        // Model Exchange
        let mut m = Fmu::new_me(&api);
        m.initialize(None);
        m.enter_continuous_time();
        m.set_point(0.3, [90.0, 25.0]);
        checksum += m.derivatives()[0] + m.partial(vr::der_V, vr::m);
        m.fmu_state_round_trip();
    }
    if let Some(force) = args.next() {
        checksum += force_rounds(&force, rounds);
    }
    host::take_log();
    println!("{rounds} rounds, checksum {checksum:.6}");
}

/// ParachuteForce's calls, `rounds` times; returns a checksum.
fn force_rounds(lib: &str, rounds: usize) -> f64 {
    use parachute::force_description::{vr, GUID};
    // SAFETY: as for the first library.
    let library = unsafe { libloading::Library::new(lib) }.expect("load the library");
    let api = Api::load_model(&library, GUID);
    let mut checksum = 0.0;
    for k in 0..rounds {
        let mut f = Fmu::new(&api);
        f.set_real(vr::m, 50.0 + k as f64);
        f.initialize(None);
        let mut out = [0.0; 4];
        for s in 0..200 {
            f.set_real(vr::v_x, 3.0);
            f.set_real(vr::v_z, 100.0 - s as f64 * 0.4);
            assert_eq!(f.set_input_slopes(&[vr::v_z], &[-20.0]), 0);
            assert_eq!(f.do_step(s as f64 * 0.02, 0.02), 0);
            assert_eq!(
                f.get_reals(&[vr::F_x, vr::F_y, vr::F_z, vr::F_max], &mut out),
                0
            );
        }
        checksum += out[3];
        f.fmu_state_round_trip();
        let mut v = [0.0];
        assert_eq!(f.get_reals(&[9999], &mut v), 3);
        f.reset();
        f.initialize(None);
        assert_eq!(f.do_step(0.0, 1.0), 0);
        drop(f);
        let mut m = Fmu::new_me(&api);
        m.initialize(None);
        m.enter_continuous_time();
        checksum += m.get_real(vr::t_f);
        m.fmu_state_round_trip();
    }
    checksum
}
