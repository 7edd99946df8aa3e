//! Independent instances: 8 threads × 100 instances, each with its own parameters, give
//! results bit-identical to the same 800 runs done serially ([`threads_match_serial`], which
//! tests/integration/force.rs runs for ParachuteForce too).

use crate::common::host::{api, Api, Fmu};
use crate::common::host3::{api3, Api3, Fmu3};
use parachute::parachute_description::vr;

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

/// Runs `run(api, i)` for i < threads·per serially and on `threads` threads of `per`
/// instances each, and asserts that both give the same bits and that the runs differ.
pub fn threads_match_serial<A: Sync>(
    api: &A,
    threads: usize,
    per: usize,
    run: fn(&A, usize) -> Vec<u64>,
) {
    let n = threads * per;
    let serial: Vec<Vec<u64>> = (0..n).map(|i| run(api, i)).collect();
    let parallel: Vec<Vec<u64>> = std::thread::scope(|s| {
        let handles: Vec<_> = (0..threads)
            .map(|t| {
                s.spawn(move || {
                    (t * per..(t + 1) * per)
                        .map(|i| run(api, i))
                        .collect::<Vec<_>>()
                })
            })
            .collect();
        handles
            .into_iter()
            .flat_map(|h| h.join().unwrap())
            .collect()
    });
    assert_eq!(parallel.len(), n);
    for (i, (a, b)) in serial.iter().zip(&parallel).enumerate() {
        assert_eq!(a, b, "run {i} differs between serial and threaded");
    }
    // and the runs really differ from each other
    assert_ne!(serial[0], serial[1]);
}

#[test]
fn eight_threads_of_a_hundred_instances_match_a_serial_run_bit_for_bit() {
    threads_match_serial(&api("Parachute"), 8, 100, run);
}

/// [`run`] through the FMI 3.0 functions (the canopy as an Int64 Enumeration).
fn run3(api: &Api3, i: usize) -> Vec<u64> {
    let mut f = Fmu3::new(api, false);
    let canopy = 1 + (i % 16) as i64;
    assert_eq!(
        // SAFETY: one value reference and one value, both live for the call.
        unsafe { (api.set_int64)(f.c, &vr::canopy, 1, &canopy, 1) },
        0
    );
    assert_eq!(f.set_float64(vr::m, 20.0 + 7.0 * i as f64), 0);
    assert_eq!(f.set_float64(vr::V0, 40.0 + (i % 13) as f64 * 9.0), 0);
    f.initialize(false);
    let vrs = [vr::V, vr::x, vr::F_D];
    let mut out = [0.0; 3];
    let mut bits = Vec::with_capacity(1300);
    let h = 0.02;
    for k in 0..300 {
        assert_eq!(f.do_step(k as f64 * h, h), 0);
        assert_eq!(f.get_float64s(&vrs, &mut out), 0);
        bits.extend(out.map(f64::to_bits));
    }
    for r in [vr::F_max, vr::t_O, vr::t_steady, vr::x_steady] {
        bits.push(f.get_float64(r).to_bits());
    }
    bits
}

/// FMI 3.0 instances on 4 threads match their serial runs, and each run is FMI 2.0's.
#[test]
fn fmi3_instances_on_four_threads_match_serial_and_fmi2_bit_for_bit() {
    let api3 = api3("Parachute");
    threads_match_serial(&api3, 4, 50, run3);
    let api = api("Parachute");
    for i in [0, 7, 33, 199] {
        assert_eq!(
            run3(&api3, i),
            run(&api, i),
            "run {i}: FMI 3.0 differs from FMI 2.0"
        );
    }
}

/// Concurrent calls on one instance, which the standard forbids and hosts make by mistake:
/// each call either runs alone or is refused with fmi2Error (the guard's busy flag is
/// atomic), those that run answer what a serial call does, and the instance is unharmed.
#[test]
fn concurrent_calls_on_one_instance_run_alone_or_are_refused() {
    /// The instance pointer, shared on purpose.
    struct Shared(crate::common::host::Component);
    // SAFETY: the FMU guards every call on the instance with an atomic flag; the test
    // shares the pointer to exercise exactly that.
    unsafe impl Sync for Shared {}
    impl Shared {
        fn c(&self) -> crate::common::host::Component {
            self.0
        }
    }
    let api = api("Parachute");
    let mut f = Fmu::new(&api);
    f.initialize(None);
    assert_eq!(f.do_step(0.0, 0.5), 0);
    let want = f.get_real(vr::F_D).to_bits();
    let (c, threads, calls) = (Shared(f.c), 4, 100_000);
    let start = std::sync::Barrier::new(threads);
    let counts: Vec<[usize; 2]> = std::thread::scope(|s| {
        let run = || {
            let mut n = [0, 0];
            start.wait();
            for _ in 0..calls {
                let mut v = 0.0;
                // SAFETY: a live instance and live locals; the calls race on purpose.
                match unsafe { (api.get_real)(c.c(), &vr::F_D, 1, &mut v) } {
                    0 if v.to_bits() == want => n[0] += 1,
                    3 => n[1] += 1,
                    s => panic!("status {s}, F_D {v}"),
                }
            }
            n
        };
        let runs: Vec<_> = (0..threads).map(|_| s.spawn(run)).collect();
        runs.into_iter().map(|h| h.join().unwrap()).collect()
    });
    let (ran, refused) = counts.iter().fold((0, 0), |a, n| (a.0 + n[0], a.1 + n[1]));
    eprintln!("{threads} threads x {calls} fmi2GetReal: {ran} ran, {refused} refused");
    assert_eq!(ran + refused, threads * calls);
    assert!(ran >= calls, "at least one thread's worth ran: {ran}");
    assert_eq!(f.get_real(vr::F_D).to_bits(), want);
    assert_eq!(f.do_step(0.5, 0.5), 0);
}
