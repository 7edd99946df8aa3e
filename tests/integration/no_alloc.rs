//! fmi2DoStep, fmi2GetReal and fmi2GetBoolean allocate nothing on the heap, in the filling phase, across t_f
//! and after full inflation. A counting global allocator sees every allocation of this test
//! binary, which links the FMU's exports in-process. It counts per thread, so the test
//! harness's own threads do not show up in the count of the thread that drives the FMU.

use crate::common::host::{api, Fmu};
use parachute::parachute_description::vr;
use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;

struct Counting;

thread_local! {
    /// Allocations made by this thread.
    static COUNT: Cell<u64> = const { Cell::new(0) };
}

fn allocations() -> u64 {
    COUNT.with(Cell::get)
}

fn count() {
    // try_with: during thread teardown the slot may be gone; such allocations are not ours.
    let _ = COUNT.try_with(|c| c.set(c.get() + 1));
}

// SAFETY: forwards to the system allocator unchanged; only counts calls.
unsafe impl GlobalAlloc for Counting {
    /// # Safety
    /// GlobalAlloc::alloc's contract.
    unsafe fn alloc(&self, l: Layout) -> *mut u8 {
        count();
        // SAFETY: same contract as the caller's.
        unsafe { System.alloc(l) }
    }
    /// # Safety
    /// GlobalAlloc::dealloc's contract: `p` came from this allocator with layout `l`.
    unsafe fn dealloc(&self, p: *mut u8, l: Layout) {
        // SAFETY: same contract as the caller's.
        unsafe { System.dealloc(p, l) }
    }
    /// # Safety
    /// GlobalAlloc::realloc's contract: `p` came from this allocator with layout `l`.
    unsafe fn realloc(&self, p: *mut u8, l: Layout, n: usize) -> *mut u8 {
        count();
        // SAFETY: same contract as the caller's.
        unsafe { System.realloc(p, l, n) }
    }
}

#[global_allocator]
static A: Counting = Counting;

#[test]
fn do_step_and_the_getters_do_not_allocate() {
    let api = api("Parachute");
    for h in [1e-4, 1e-3, 0.1, 1.0] {
        let mut fmu = Fmu::new(&api);
        fmu.initialize(None);
        let t_f = fmu.get_real(vr::t_f);
        let vrs = [vr::V, vr::x, vr::F_D, vr::F_max, vr::t_O, vr::x_steady];
        let mut out = [0.0; 6];
        let before = allocations();
        let mut t = 0.0;
        // through the filling phase, across t_f, past the steady instant
        let steps = (10.0 / h) as usize;
        for _ in 0..steps {
            assert_eq!(fmu.do_step(t, h), 0);
            t += h;
            assert_eq!(fmu.get_reals(&vrs, &mut out), 0);
            fmu.get_boolean(vr::steady);
        }
        let n = allocations() - before;
        assert!(
            t > 3.0 * t_f && out[5] > 0.0,
            "the run reached the steady descent"
        );
        assert_eq!(n, 0, "{n} allocations in {steps} steps of h = {h}");
    }
}

#[test]
fn the_counter_sees_allocations_made_inside_the_fmu() {
    // The counter is not blind: instantiation allocates, and so does the first evaluation.
    let api = api("Parachute");
    let before = allocations();
    let mut fmu = Fmu::new(&api);
    fmu.initialize(None);
    assert!(allocations() > before);
}
