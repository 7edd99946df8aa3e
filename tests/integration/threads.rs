//! Independent instances: 8 threads × 100 instances, each with its own parameters, give
//! results bit-identical to the same 800 runs done serially.

use crate::common::host::{Api, Fmu};
use parachute::model_description::vr;

/// The outputs of run `i` (its own canopy, mass and velocity): every step's V, x, F_D and the
/// final events, as bits.
fn run(api: &Api, i: usize) -> Vec<u64> {
    let mut f = Fmu::new(api);
    f.set_integer(vr::canopy, 1 + (i % 16) as i32);
    f.set_real(vr::m, 20.0 + 7.0 * i as f64);
    f.set_real(vr::V0, 40.0 + (i % 13) as f64 * 9.0);
    f.initialize(None);
    let vrs = [vr::V, vr::x, vr::F_D];
    let mut out = [0.0; 3];
    let mut bits = Vec::with_capacity(1300);
    let h = 0.02;
    for k in 0..300 {
        assert_eq!(f.do_step(k as f64 * h, h), 0);
        assert_eq!(f.get_reals(&vrs, &mut out), 0);
        bits.extend(out.map(f64::to_bits));
    }
    for r in [vr::F_max, vr::t_O, vr::t_steady, vr::x_steady] {
        bits.push(f.get_real(r).to_bits());
    }
    bits
}

#[test]
fn eight_threads_of_a_hundred_instances_match_a_serial_run_bit_for_bit() {
    let api = Api::in_process();
    let serial: Vec<Vec<u64>> = (0..800).map(|i| run(&api, i)).collect();
    let parallel: Vec<Vec<Vec<u64>>> = std::thread::scope(|s| {
        let handles: Vec<_> = (0..8)
            .map(|t| {
                let api = &api;
                s.spawn(move || (t * 100..(t + 1) * 100).map(|i| run(api, i)).collect())
            })
            .collect();
        handles.into_iter().map(|h| h.join().unwrap()).collect()
    });
    let parallel: Vec<Vec<u64>> = parallel.into_iter().flatten().collect();
    assert_eq!(parallel.len(), 800);
    for (i, (a, b)) in serial.iter().zip(&parallel).enumerate() {
        assert_eq!(a, b, "run {i} differs between serial and threaded");
    }
    // and the runs really differ from each other
    assert_ne!(serial[0], serial[1]);
}
