//! Random call sequences over the whole C API (in-process), from proptest. Zero crashes and
//! zero panics, caught or not (a caught panic would log "internal error"), and on every valid
//! sequence: V and x finite, x non-decreasing while V > 0, F_D >= 0, F_max >= F_D and
//! t_O <= the current time.
//!
//! PARACHUTE_FUZZ_SEQUENCES sets the number of sequences (default 100 000, about 20 s).

#![allow(non_snake_case)]

use crate::common::calls::{last_time, Call};
use crate::common::host::{take_log, Api, Fmu};
use parachute::model_description::vr;
use proptest::prelude::*;
use proptest::test_runner::{Config, TestRunner};
use std::sync::atomic::{AtomicU64, Ordering::Relaxed};

const OK: i32 = 0;

/// Successful steps and calls refused, over all sequences (for the report).
static STEPS: AtomicU64 = AtomicU64::new(0);
static CALLS: AtomicU64 = AtomicU64::new(0);
static REFUSED: AtomicU64 = AtomicU64::new(0);

fn value() -> impl Strategy<Value = f64> {
    prop_oneof![
        20 => (-3.0..4.0f64).prop_map(|e| 10f64.powf(e)),
        1 => Just(f64::NAN),
        1 => Just(f64::INFINITY),
        1 => Just(0.0),
        1 => -100.0..0.0f64,
    ]
}

fn real_vr() -> impl Strategy<Value = u32> {
    prop_oneof![
        Just(vr::m),
        Just(vr::V0),
        Just(vr::V_s),
        Just(vr::rho),
        Just(vr::g),
        Just(vr::SF),
        Just(vr::D0_user),
        Just(vr::CD0_user),
        Just(vr::n_user),
        Just(vr::beta_user),
        Just(vr::CDA_i),
        Just(vr::V),
        Just(vr::x),
        Just(vr::F_D),
        Just(vr::F_max),
        Just(vr::t_f),
        Just(vr::der_V),
        Just(9999u32),
        Just(vr::canopy),
        Just(vr::steady),
    ]
}

fn step() -> impl Strategy<Value = f64> {
    prop_oneof![
        20 => (-9.0..4.0f64).prop_map(|e| 10f64.powf(e)),
        1 => Just(0.0),
        1 => Just(-0.1),
        1 => Just(f64::NAN),
    ]
}

fn call() -> impl Strategy<Value = Call> {
    prop_oneof![
        1 => any::<bool>().prop_map(Call::SetDebugLogging),
        1 => (prop::option::of(value()), prop_oneof![Just(0.0), -10.0..10.0f64], prop::option::of(0.0..20.0f64))
            .prop_map(|(tol, start, stop)| Call::SetupExperiment { tol, start, stop }),
        1 => Just(Call::EnterInitializationMode),
        1 => Just(Call::ExitInitializationMode),
        1 => Just(Call::Terminate),
        3 => Just(Call::Reset),
        1 => real_vr().prop_map(Call::GetReal),
        1 => real_vr().prop_map(Call::GetInteger),
        1 => real_vr().prop_map(Call::GetBoolean),
        1 => (real_vr(), value()).prop_map(|(r, v)| Call::SetReal(r, v)),
        1 => (prop_oneof![Just(vr::canopy), Just(vr::canopy_no)], -2..19i32)
            .prop_map(|(r, v)| Call::SetInteger(r, v)),
        1 => (prop_oneof![Just(vr::use_D0), Just(vr::use_n), Just(vr::steady)], any::<bool>())
            .prop_map(|(r, v)| Call::SetBoolean(r, v)),
        1 => Just(Call::FmuStateRoundTrip),
        1 => (real_vr(), real_vr()).prop_map(|(u, k)| Call::GetDirectionalDerivative(u, k)),
        1 => (real_vr(), -1..4i32).prop_map(|(r, o)| Call::GetRealOutputDerivatives(r, o)),
        12 => step().prop_map(Call::DoStep),
        1 => Just(Call::CancelStep),
        1 => Just(Call::GetRealStatus),
        1 => Just(Call::GetBooleanStatus),
        1 => Just(Call::EnterEventMode),
        1 => Just(Call::NewDiscreteStates),
        1 => Just(Call::EnterContinuousTimeMode),
        1 => Just(Call::CompletedIntegratorStep),
        1 => value().prop_map(Call::SetTime),
        1 => (value(), value()).prop_map(|(v, x)| Call::SetContinuousStates(v, x)),
        1 => Just(Call::GetDerivatives),
        1 => Just(Call::GetEventIndicators),
        1 => Just(Call::GetContinuousStates),
    ]
}

/// Calls that are legal after a Co-Simulation initialization, with an occasional arbitrary one.
fn mostly_valid() -> impl Strategy<Value = Call> {
    let out = prop_oneof![
        Just(vr::V),
        Just(vr::x),
        Just(vr::F_D),
        Just(vr::F_max),
        Just(vr::a)
    ];
    prop_oneof![
        10 => (-9.0..3.0f64).prop_map(|e| Call::DoStep(10f64.powf(e))),
        2 => out.clone().prop_map(Call::GetReal),
        1 => Just(Call::FmuStateRoundTrip),
        1 => (out.clone(), prop_oneof![Just(vr::V), Just(vr::m), Just(vr::V0)])
            .prop_map(|(u, k)| Call::GetDirectionalDerivative(u, k)),
        1 => (out, 0..3i32).prop_map(|(r, o)| Call::GetRealOutputDerivatives(r, o)),
        1 => Just(Call::GetRealStatus),
        1 => call(),
    ]
}

/// Reads the outputs; None if the instance is not in a state that has them.
fn outputs(f: &mut Fmu) -> Option<[f64; 5]> {
    let vrs = [vr::V, vr::x, vr::F_D, vr::F_max, vr::t_O];
    let mut v = [0.0; 5];
    (f.get_reals(&vrs, &mut v) == OK).then_some(v)
}

fn sequence(api: &Api, me: bool, calls: &[Call]) -> Result<(), TestCaseError> {
    let mut f = if me { Fmu::new_me(api) } else { Fmu::new(api) };
    let mut start = 0.0;
    // (x, V) after the last successful DoStep of an unbroken descent
    let mut prev: Option<(f64, f64)> = None;
    for c in calls {
        let st = c.run(f.c);
        CALLS.fetch_add(1, Relaxed);
        if st != OK {
            REFUSED.fetch_add(1, Relaxed);
        }
        match c {
            Call::SetupExperiment { start: s, .. } if st == OK => start = *s,
            Call::Reset => start = 0.0,
            _ => {}
        }
        if !matches!(c, Call::DoStep(_)) {
            prev = None; // a reset, a restored state or new parameters start a new descent
        }
        let log = take_log();
        prop_assert!(
            !log.iter().any(|(_, m)| m.contains("internal error")),
            "a panic: {log:?}"
        );
        if let Call::DoStep(_) = c {
            if st != OK {
                prev = None;
                continue;
            }
            STEPS.fetch_add(1, Relaxed);
            let o = outputs(&mut f).ok_or_else(|| TestCaseError::fail("outputs after a step"))?;
            let [V, x, F_D, F_max, t_O] = o;
            let tau = last_time(f.c) - start;
            prop_assert!(V.is_finite() && x.is_finite(), "V {V} x {x}");
            prop_assert!(F_D >= 0.0 && F_max >= F_D, "F_D {F_D} F_max {F_max}");
            prop_assert!(t_O <= tau * (1.0 + 1e-12) + 1e-12, "t_O {t_O} > t {tau}");
            if let Some((x0, V0)) = prev {
                if V0 > 0.0 && V > 0.0 {
                    prop_assert!(x >= x0, "x fell from {x0} to {x}");
                }
            }
            prev = Some((x, V));
        } else if st == OK && me {
            if let Some([V, x, F_D, F_max, _]) = outputs(&mut f) {
                prop_assert!(V.is_finite() && x.is_finite() && F_D >= 0.0 && F_max >= F_D);
            }
        }
    }
    take_log();
    Ok(())
}

#[test]
fn random_call_sequences_never_crash_and_keep_the_invariants() {
    let n: u32 = std::env::var("PARACHUTE_FUZZ_SEQUENCES")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(100_000);
    assert!(n > 0, "PARACHUTE_FUZZ_SEQUENCES = 0 tests nothing");
    let api = Api::in_process();
    let mut runner = TestRunner::new(Config {
        cases: n,
        failure_persistence: None,
        ..Config::default()
    });
    // most sequences start with a valid initialization, so that stepping is reached often;
    // half of those go on with calls that are legal there (and an occasional arbitrary one)
    let init = |tail: Vec<Call>| {
        let mut v = vec![
            Call::SetupExperiment {
                tol: None,
                start: 0.0,
                stop: None,
            },
            Call::EnterInitializationMode,
            Call::ExitInitializationMode,
        ];
        v.extend(tail);
        v
    };
    let calls = prop_oneof![
        2 => prop::collection::vec(mostly_valid(), 0..40).prop_map(init),
        1 => prop::collection::vec(call(), 0..30).prop_map(init),
        1 => prop::collection::vec(call(), 1..30),
    ];
    let started = std::time::Instant::now();
    runner
        .run(&(any::<bool>(), calls), |(me, calls)| {
            sequence(&api, me, &calls)
        })
        .unwrap();
    eprintln!(
        "{n} random call sequences in {:.1} s: {} calls, {} refused, {} successful steps",
        started.elapsed().as_secs_f64(),
        CALLS.load(Relaxed),
        REFUSED.load(Relaxed),
        STEPS.load(Relaxed)
    );
    // the work that proves the run tested something: three in four sequences start from a
    // valid initialization and half of those go on with legal calls, so a run makes about
    // 19 calls and 2 successful steps a sequence (measured over 10^6); these floors are a
    // quarter of that, so only a run that stopped stepping (or calling) fails them
    let (calls, refused, steps) = (
        CALLS.load(Relaxed),
        REFUSED.load(Relaxed),
        STEPS.load(Relaxed),
    );
    let n = u64::from(n);
    assert!(calls >= 4 * n, "only {calls} calls in {n} sequences");
    assert!(
        steps >= n / 2,
        "only {steps} successful steps in {n} sequences"
    );
    assert!(
        calls - refused >= 2 * n,
        "only {} successful calls",
        calls - refused
    );
}
