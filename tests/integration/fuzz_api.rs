//! Random call sequences over the whole C API (in-process), from proptest, for every model
//! ([`Subject::all`]). Zero crashes and zero panics, caught or not (a caught panic would log
//! "internal error"), and on every valid sequence the model's output invariants
//! ([`Subject::invariants`]: for Parachute V and x finite, x non-decreasing while V > 0,
//! 0 <= F_D <= F_max, t_O <= t; for ParachuteForce F finite with |F| = F_D, F_max never
//! falling). After every call, the state the instance writes is read back into another
//! instance ([`read_back`], [`read_back3`](crate::common::calls3::read_back3)): it deserializes, sets and serializes to the same
//! bytes, and after a step it gives the same outputs.
//!
//! PARACHUTE_FUZZ_SEQUENCES sets the number of sequences per model (default 100 000, about
//! 20 s each).

use crate::common::calls::{last_time, read_back, Call};
use crate::common::host::{take_log, Fmu};
use crate::common::subject::Subject;
use parachute::fmi::vars::{Causality, VarType};
use proptest::prelude::*;
use proptest::strategy::Union;
use proptest::test_runner::{Config, TestRunner};
use std::sync::atomic::{AtomicU64, Ordering::Relaxed};

const OK: i32 = 0;
const WARNING: i32 = 1;

/// Calls made, calls refused and successful steps, over all sequences of one model.
#[derive(Default)]
struct Counts {
    calls: AtomicU64,
    refused: AtomicU64,
    steps: AtomicU64,
}

fn value() -> impl Strategy<Value = f64> {
    prop_oneof![
        20 => (-3.0..4.0f64).prop_map(|e| 10f64.powf(e)),
        1 => Just(f64::NAN),
        1 => Just(f64::INFINITY),
        1 => Just(0.0),
        1 => -100.0..0.0f64,
        // huge but finite (a state or input beyond any model's range)
        1 => Just(1e200),
    ]
}

/// Any value reference of `s`'s variables of type `ty`, or an unknown one.
fn any_vr(s: &Subject, ty: VarType) -> impl Strategy<Value = u32> {
    let mut vrs = s.vrs(ty);
    vrs.extend([9999, s.first(VarType::Integer, Causality::Parameter)]);
    prop::sample::select(vrs)
}

fn step() -> impl Strategy<Value = f64> {
    prop_oneof![
        20 => (-9.0..4.0f64).prop_map(|e| 10f64.powf(e)),
        1 => Just(0.0),
        1 => Just(-0.1),
        1 => Just(f64::NAN),
    ]
}

fn call(s: &Subject) -> impl Strategy<Value = Call> {
    let real_vr = || any_vr(s, VarType::Real);
    let integers = prop::sample::select(s.vrs(VarType::Integer));
    let booleans = prop::sample::select(s.vrs(VarType::Boolean));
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
        1 => (integers, -2..19i32).prop_map(|(r, v)| Call::SetInteger(r, v)),
        1 => (booleans, any::<bool>()).prop_map(|(r, v)| Call::SetBoolean(r, v)),
        1 => Just(Call::FmuStateRoundTrip),
        1 => (real_vr(), real_vr()).prop_map(|(u, k)| Call::GetDirectionalDerivative(u, k)),
        1 => (real_vr(), value()).prop_map(|(r, v)| Call::SetInputSlope(r, v)),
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

/// Calls that are legal after a Co-Simulation initialization (with inputs, if the model has
/// any, set to plausible values and slopes), with an occasional arbitrary one.
fn mostly_valid(s: &Subject) -> impl Strategy<Value = Call> {
    let out = prop::sample::select(s.outputs.to_vec());
    let mut arms: Vec<(u32, BoxedStrategy<Call>)> = vec![
        (
            10,
            (-9.0..3.0f64)
                .prop_map(|e| Call::DoStep(10f64.powf(e)))
                .boxed(),
        ),
        (2, out.clone().prop_map(Call::GetReal).boxed()),
        (1, Just(Call::FmuStateRoundTrip).boxed()),
        (1, Just(Call::GetRealStatus).boxed()),
        (1, call(s).boxed()),
    ];
    if let Some((_, k)) = s.partial {
        let known = prop::sample::select(vec![k, s.parameter.0]);
        let dd = (out.clone(), known).prop_map(|(u, k)| Call::GetDirectionalDerivative(u, k));
        arms.push((1, dd.boxed()));
    }
    if s.max_output_derivative_order > 0 {
        let orders = 0..=s.max_output_derivative_order;
        let derivative = (out, orders).prop_map(|(r, o)| Call::GetRealOutputDerivatives(r, o));
        arms.push((1, derivative.boxed()));
    }
    for &(r, lo, hi) in s.inputs {
        let set = (lo..hi).prop_map(move |v| Call::SetReal(r, v));
        let slope = (-300.0..300.0f64).prop_map(move |v| Call::SetInputSlope(r, v));
        arms.extend([(2, set.boxed()), (1, slope.boxed())]);
    }
    Union::new_weighted(arms)
}

/// Reads `s`'s invariant outputs; None if the instance is not in a state that has them.
fn outputs(s: &Subject, f: &mut Fmu) -> Option<Vec<f64>> {
    let mut v = vec![0.0; s.outputs.len()];
    (f.get_reals(s.outputs, &mut v) == OK).then_some(v)
}

fn sequence(s: &Subject, n: &Counts, me: bool, calls: &[Call]) -> Result<(), TestCaseError> {
    let mut f = s.instance(me);
    // where every state `f` writes is read back, after every call
    let mut mirror = s.instance(me);
    let mut start = 0.0;
    // the outputs after the last successful DoStep of an unbroken run
    let mut prev: Option<Vec<f64>> = None;
    for c in calls {
        // OK, or Warning: the call did what it was asked
        let st = c.run(s, f.c);
        let done = st == OK || st == WARNING;
        n.calls.fetch_add(1, Relaxed);
        if !done {
            n.refused.fetch_add(1, Relaxed);
        }
        match c {
            Call::SetupExperiment { start: s, .. } if done => start = *s,
            Call::Reset => start = 0.0,
            _ => {}
        }
        let log = take_log();
        prop_assert!(
            !log.iter().any(|(_, m)| m.contains("internal error")),
            "a panic: {log:?}"
        );
        read_back(f.api, f.c, mirror.c)
            .map_err(|e| TestCaseError::fail(format!("after {c:?}: {e}: {:?}", take_log())))?;
        take_log();
        if !matches!(c, Call::DoStep(_)) {
            // a reset, a restored state or new parameters start a new run
            prev = None;
            if done && me {
                if let Some(now) = outputs(s, &mut f) {
                    (s.invariants)(&now, None, f64::INFINITY, false)
                        .map_err(TestCaseError::fail)?;
                }
            }
        } else if !done {
            prev = None;
        } else {
            n.steps.fetch_add(1, Relaxed);
            let now =
                outputs(s, &mut f).ok_or_else(|| TestCaseError::fail("outputs after a step"))?;
            let tau = last_time(f.api, f.c) - start;
            (s.invariants)(&now, prev.as_deref(), tau, true).map_err(TestCaseError::fail)?;
            let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
            let there = outputs(s, &mut mirror)
                .ok_or_else(|| TestCaseError::fail("outputs of the state read back"))?;
            prop_assert_eq!(
                bits(&now),
                bits(&there),
                "the outputs of the state read back"
            );
            prev = Some(now);
        }
    }
    take_log();
    Ok(())
}

/// Runs PARACHUTE_FUZZ_SEQUENCES random sequences on `s` and checks that they did work.
fn fuzz(s: Subject) {
    let n: u32 = std::env::var("PARACHUTE_FUZZ_SEQUENCES")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(100_000);
    assert!(n > 0, "PARACHUTE_FUZZ_SEQUENCES = 0 tests nothing");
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
        2 => prop::collection::vec(mostly_valid(&s), 0..40).prop_map(init),
        1 => prop::collection::vec(call(&s), 0..30).prop_map(init),
        1 => prop::collection::vec(call(&s), 1..30),
    ];
    let counts = Counts::default();
    let started = std::time::Instant::now();
    runner
        .run(&(any::<bool>(), calls), |(me, calls)| {
            sequence(&s, &counts, me, &calls)
        })
        .unwrap();
    let (calls, refused, steps) = (
        counts.calls.load(Relaxed),
        counts.refused.load(Relaxed),
        counts.steps.load(Relaxed),
    );
    eprintln!(
        "{}: {n} random call sequences in {:.1} s: {calls} calls, {refused} refused, {steps} successful steps",
        s.name,
        started.elapsed().as_secs_f64(),
    );
    // the work that proves the run tested something: three in four sequences start from a
    // valid initialization and half of those go on with legal calls, so a run makes about
    // 19 calls a sequence, and 2.0 successful steps for Parachute and 1.3 for ParachuteForce
    // (measured over 10^5 each; ParachuteForce's inputs take some of the legal calls); the
    // floors are a quarter to two fifths of that, so only a run that stopped stepping (or
    // calling) fails them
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

#[test]
fn random_call_sequences_never_crash_parachute_and_keep_its_invariants() {
    fuzz(Subject::parachute());
}

#[test]
fn random_call_sequences_never_crash_parachute_force_and_keep_its_invariants() {
    fuzz(Subject::force());
}

// ------------------------------------------------------------------------------------------
// FMI 3.0: random sequences of every fmi3 function (crate::common::calls3), the same rules
// ------------------------------------------------------------------------------------------

mod fmi3 {
    use super::{step, value, Counts, OK, WARNING};
    use crate::common::calls3::{read_back3, time_of, Call3};
    use crate::common::host3::{take_log, Fmu3};
    use crate::common::subject::Subject;
    use parachute::fmi3::state::Func;
    use proptest::prelude::*;
    use proptest::test_runner::{Config, TestRunner};
    use std::sync::atomic::Ordering::Relaxed;

    /// Any function with any of `s`'s value references (or an unknown one) and any value;
    /// steps and the state round trip more often than the rest.
    fn call(s: &Subject) -> impl Strategy<Value = Call3> {
        let mut vrs: Vec<u32> = s.description.variables.iter().map(|v| v.vr).collect();
        vrs.push(9999);
        let any = (
            prop::sample::select(Func::ALL.to_vec()),
            prop::sample::select(vrs),
            value(),
        )
            .prop_map(|(func, vr, x)| Call3 { func, vr, x });
        let plausible: Vec<Call3> = Call3::every(s);
        prop_oneof![
            4 => any,
            2 => prop::sample::select(plausible),
            6 => step().prop_map(|h| Call3 { func: Func::DoStep, vr: 0, x: h }),
        ]
    }

    /// Calls that are legal after a Co-Simulation initialization (plausible inputs, the
    /// outputs, derivatives, the state round trip), with an occasional arbitrary one.
    fn mostly_valid(s: &Subject) -> impl Strategy<Value = Call3> {
        let out = prop::sample::select(s.outputs.to_vec());
        let with = |func: Func| move |(vr, x): (u32, f64)| Call3 { func, vr, x };
        let known = s.partial.map_or(s.parameter.0, |(_, k)| k) as f64;
        let orders = 0..=s.max_output_derivative_order;
        let mut arms: Vec<(u32, BoxedStrategy<Call3>)> = vec![
            (
                10,
                (-9.0..3.0f64)
                    .prop_map(|e| Call3 {
                        func: Func::DoStep,
                        vr: 0,
                        x: 10f64.powf(e),
                    })
                    .boxed(),
            ),
            (
                2,
                (out.clone(), Just(0.0))
                    .prop_map(with(Func::GetFloat64))
                    .boxed(),
            ),
            (
                1,
                (out.clone(), Just(known))
                    .prop_map(with(Func::GetDirectionalDerivative))
                    .boxed(),
            ),
            (
                1,
                (out.clone(), Just(known))
                    .prop_map(with(Func::GetAdjointDerivative))
                    .boxed(),
            ),
            (
                1,
                (out, orders.prop_map(f64::from))
                    .prop_map(with(Func::GetOutputDerivatives))
                    .boxed(),
            ),
            (1, Just(Call3::plausible(Func::GetFMUState, s)).boxed()),
            (1, call(s).boxed()),
        ];
        for &(r, lo, hi) in s.inputs {
            arms.push((
                2,
                (Just(r), lo..hi).prop_map(with(Func::SetFloat64)).boxed(),
            ));
        }
        proptest::strategy::Union::new_weighted(arms)
    }

    fn sequence(s: &Subject, n: &Counts, me: bool, calls: &[Call3]) -> Result<(), TestCaseError> {
        let mut f = Fmu3::new(&s.api3, me);
        // where every state `f` writes is read back, after every call
        let mut mirror = Fmu3::new(&s.api3, me);
        let mut prev: Option<Vec<f64>> = None;
        for c in calls {
            // OK, or Warning: the call did what it was asked
            let st = c.run(s, f.c);
            let done = st == OK || st == WARNING;
            n.calls.fetch_add(1, Relaxed);
            if !done {
                n.refused.fetch_add(1, Relaxed);
            }
            let log = take_log();
            prop_assert!(
                !log.iter().any(|(_, m)| m.contains("internal error")),
                "a panic: {log:?}"
            );
            // a Warning is returned whether or not logStatusWarning is on
            prop_assert!(
                done || !log.is_empty(),
                "{c:?}: status {st} and nothing logged"
            );
            read_back3(s, f.c, mirror.c)
                .map_err(|e| TestCaseError::fail(format!("after {c:?}: {e}: {:?}", take_log())))?;
            let mut now = vec![0.0; s.outputs.len()];
            let read = f.get_float64s(s.outputs, &mut now) == OK;
            take_log();
            if c.func != Func::DoStep || !done {
                prev = None;
                continue;
            }
            n.steps.fetch_add(1, Relaxed);
            prop_assert!(read, "outputs after a step");
            let tau = time_of(s, f.c);
            (s.invariants)(&now, prev.as_deref(), tau, true).map_err(TestCaseError::fail)?;
            let mut there = vec![0.0; s.outputs.len()];
            prop_assert_eq!(mirror.get_float64s(s.outputs, &mut there), OK);
            let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
            prop_assert_eq!(
                bits(&now),
                bits(&there),
                "the outputs of the state read back"
            );
            prev = Some(now);
        }
        Ok(())
    }

    /// PARACHUTE_FUZZ_SEQUENCES random sequences of fmi3 calls on `s`: three in four
    /// after a valid initialization, half of those with legal calls.
    fn fuzz(s: Subject) {
        let n: u32 = std::env::var("PARACHUTE_FUZZ_SEQUENCES")
            .ok()
            .and_then(|s| s.parse().ok())
            .unwrap_or(100_000);
        assert!(n > 0);
        let mut runner = TestRunner::new(Config {
            cases: n,
            failure_persistence: None,
            ..Config::default()
        });
        let head = [
            Call3::plausible(Func::EnterInitializationMode, &s),
            Call3::plausible(Func::ExitInitializationMode, &s),
        ];
        let init = move |tail: Vec<Call3>| head.iter().copied().chain(tail).collect::<Vec<_>>();
        let calls = prop_oneof![
            2 => prop::collection::vec(mostly_valid(&s), 0..40).prop_map(init),
            1 => prop::collection::vec(call(&s), 0..30).prop_map(init),
            1 => prop::collection::vec(call(&s), 1..30),
        ];
        let counts = Counts::default();
        runner
            .run(&(any::<bool>(), calls), |(me, calls)| {
                sequence(&s, &counts, me, &calls)
            })
            .unwrap();
        let (calls, steps) = (counts.calls.load(Relaxed), counts.steps.load(Relaxed));
        eprintln!(
            "{} (FMI 3.0): {n} random call sequences: {calls} calls, {steps} successful steps",
            s.name
        );
        // about 18.5 calls and 2.4 (Parachute) or 1.5 (ParachuteForce) successful steps a
        // sequence (measured over 25 000 each); a run that stopped calling or stepping
        // fails these floors
        let n = u64::from(n);
        assert!(calls >= 4 * n, "only {calls} calls in {n} sequences");
        assert!(
            steps >= n / 2,
            "only {steps} successful steps in {n} sequences"
        );
    }

    #[test]
    fn fmi3_random_call_sequences_never_crash_parachute_and_keep_its_invariants() {
        fuzz(Subject::parachute());
    }

    #[test]
    fn fmi3_random_call_sequences_never_crash_parachute_force_and_keep_its_invariants() {
        fuzz(Subject::force());
    }
}
