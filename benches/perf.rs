//! The performance harness (`cargo xtask bench`, or `cargo bench --bench perf`): the FMU's
//! C ABI in a co-simulation master's loop, full runs of Table 2, and the paper's fixed-step
//! method as the baseline, measured in the same run. See docs/performance.md.
//!
//! Method: each measurement repeats a sample (a timed loop of calls) after 3 warm-up samples
//! until it has at least 15 samples and has spent its time budget; it reports the median
//! and the quartiles of the per-unit time. Ratios are taken between medians of the same run.
//!
//! Arguments: `--out DIR` (default target/bench), `--quick` (short budgets, for CI smoke runs),
//! `--lib PATH` (default $PARACHUTE_LIB or target/release/libparachute_fmu.so), `--force-lib
//! PATH` (ParachuteForce's, default target/release/libparachute_force_fmu.so).

#![allow(non_snake_case)] // the paper's nomenclature (F_max, ...)

#[path = "perf/descent.rs"]
mod descent;

use fmu_test_host::host;

use host::{Api, Fmu};
use parachute::parachute_description::vr;
use parachute::physics::{Inputs, Parachute, CANOPIES};
use parachute_validation::reference::{fixed_step, rk4::Reference, Events};
use std::fmt::Write as _;
use std::hint::black_box;
use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

/// Median and quartiles of one measurement [ns per unit].
#[derive(Clone, Copy)]
struct Stats {
    median: f64,
    q1: f64,
    q3: f64,
}

struct Harness {
    budget: Duration,
    progress: (usize, usize),
}

impl Harness {
    /// Times `sample`, which runs some units of work and returns (timed duration, units).
    fn measure(&mut self, what: &str, mut sample: impl FnMut() -> (Duration, u64)) -> Stats {
        self.progress.0 += 1;
        eprint!("[{:>2}/{}] {what} ... ", self.progress.0, self.progress.1);
        for _ in 0..3 {
            sample();
        }
        let mut per_unit = Vec::new();
        let start = Instant::now();
        while per_unit.len() < 15 || (start.elapsed() < self.budget && per_unit.len() < 100_000) {
            let (d, units) = sample();
            per_unit.push(d.as_nanos() as f64 / units.max(1) as f64);
        }
        per_unit.sort_by(f64::total_cmp);
        let q = |f: f64| per_unit[((per_unit.len() - 1) as f64 * f).round() as usize];
        let s = Stats {
            median: q(0.5),
            q1: q(0.25),
            q3: q(0.75),
        };
        eprintln!("{} (n = {})", fmt_ns(s.median), per_unit.len());
        s
    }
}

fn fmt_ns(ns: f64) -> String {
    if ns >= 1e6 {
        format!("{:.3} ms", ns / 1e6)
    } else if ns >= 1e3 {
        format!("{:.2} µs", ns / 1e3)
    } else {
        format!("{ns:.1} ns")
    }
}

fn timed(f: impl FnOnce() -> u64) -> (Duration, u64) {
    let t = Instant::now();
    let n = f();
    (t.elapsed(), n)
}

const OUT_VRS: [u32; 3] = [vr::V, vr::x, vr::F_D];

/// One master-loop step: doStep, then the three reads.
#[inline]
fn master_step(fmu: &mut Fmu, t: f64, h: f64, out: &mut [f64; 3]) {
    step_and_read(fmu, t, h, &OUT_VRS, out);
}

/// doStep, then fmi2GetReal of the three values `vrs`.
#[inline]
fn step_and_read(fmu: &mut Fmu, t: f64, h: f64, vrs: &[u32; 3], out: &mut [f64; 3]) {
    let s = fmu.do_step(t, h) | fmu.get_reals(vrs, out);
    debug_assert_eq!(s, 0);
    black_box(out);
}

/// A full 10 s run of the master loop at step h (instantiate, initialize, 10/h steps, free);
/// returns the final F_max and x_steady read through the API.
fn fmu_run(api: &Api, inputs: &Inputs, h: f64, t_end: f64, tol: Option<f64>) -> (f64, f64) {
    let mut fmu = Fmu::new(api);
    fmu.set_integer(vr::canopy, inputs.canopy);
    fmu.set_real(vr::m, inputs.m);
    fmu.set_real(vr::V0, inputs.V0);
    fmu.initialize(tol);
    let mut out = [0.0; 3];
    let n = (t_end / h).round() as u64;
    for k in 0..n {
        master_step(&mut fmu, k as f64 * h, h, &mut out);
    }
    (fmu.get_real(vr::F_max), fmu.get_real(vr::x_steady))
}

/// Fresh instances at `t0` (reached by one untimed step), enough that `n` steps on each make
/// a long timed loop; and how many.
fn batch(api: &Api, t0: f64, n: u64) -> (Vec<Fmu<'_>>, usize) {
    let batch = (2000 / n.max(1)).max(1) as usize;
    let fmus = (0..batch)
        .map(|_| {
            let mut f = Fmu::new(api);
            f.initialize(None);
            if t0 > 0.0 {
                assert_eq!(f.do_step(0.0, t0), 0);
            }
            f
        })
        .collect();
    (fmus, batch)
}

/// Times `n` master-loop steps of size `h` from `t0` (reached by one untimed step), over a
/// batch of fresh instances so that even a few steps per instance make a long timed loop.
fn phase(api: &Api, t0: f64, h: f64, n: u64) -> (Duration, u64) {
    phase_reading(api, t0, h, n, &OUT_VRS)
}

/// [`phase`] for any FMU, reading the three values `vrs` after each step.
fn phase_reading(api: &Api, t0: f64, h: f64, n: u64, vrs: &[u32; 3]) -> (Duration, u64) {
    let (mut fmus, batch) = batch(api, t0, n);
    let mut out = [0.0; 3];
    timed(|| {
        for fmu in &mut fmus {
            for k in 0..n {
                step_and_read(fmu, t0 + k as f64 * h, h, vrs, &mut out);
            }
        }
        n * batch as u64
    })
}

fn rel(a: f64, b: f64) -> f64 {
    ((a - b) / b).abs()
}

/// max(|ΔF_max/F_max|, |Δx_steady/x_steady|) against the reference.
fn event_error(F_max: f64, x_steady: f64, r: &Events) -> (f64, f64) {
    (rel(F_max, r.F_max), rel(x_steady, r.x_steady))
}

fn sci(v: f64) -> String {
    if v == 0.0 {
        "0".into()
    } else {
        format!("{v:.1e}")
    }
}

#[allow(non_snake_case)]
/// The command line: `--out DIR`, `--quick`, `--lib PATH`, `--force-lib PATH`,
/// `--descent-lib PATH`.
struct Args {
    out_dir: PathBuf,
    quick: bool,
    lib: String,
    force_lib: String,
    descent_lib: String,
}

fn args() -> Args {
    let mut args = std::env::args().skip(1);
    let mut a = Args {
        out_dir: PathBuf::from("target/bench"),
        quick: false,
        lib: std::env::var("PARACHUTE_LIB")
            .unwrap_or_else(|_| "target/release/libparachute_fmu.so".into()),
        force_lib: "target/release/libparachute_force_fmu.so".into(),
        descent_lib: "target/release/libparachute_descent_fmu.so".into(),
    };
    while let Some(arg) = args.next() {
        match arg.as_str() {
            "--out" => a.out_dir = args.next().expect("--out DIR").into(),
            "--quick" => a.quick = true,
            "--lib" => a.lib = args.next().expect("--lib PATH"),
            "--force-lib" => a.force_lib = args.next().expect("--force-lib PATH"),
            "--descent-lib" => a.descent_lib = args.next().expect("--descent-lib PATH"),
            _ => {} // cargo bench passes --bench
        }
    }
    a
}

const HS: [f64; 5] = [1e-4, 1e-3, 1e-2, 0.1, 1.0];
const DTS: [f64; 4] = [1e-2, 1e-3, 1e-4, 1e-5];
const TOLS: [f64; 5] = [1e-4, 1e-6, 1e-8, 1e-10, 1e-12];
const SPANS: [f64; 5] = [10.0, 1e2, 1e3, 1e4, 1e5];

/// What the sections share: the harness, the FMU, Table 2's first row, its reference
/// events and the Markdown being written.
struct Bench<'a> {
    h: Harness,
    api: &'a Api,
    p: Parachute,
    case: Inputs,
    reference: Events,
    md: String,
}

/// The headline figures, for summary.json.
struct Summary {
    cost_ratio: f64,
    acc_F: f64,
    acc_x: f64,
    post_1e3: f64,
    fmu_10s: f64,
    euler_10s: f64,
}

fn main() {
    let Args {
        out_dir,
        quick,
        lib,
        force_lib,
        descent_lib,
    } = args();
    std::fs::create_dir_all(&out_dir).expect("create the output directory");
    // SAFETY: loading the FMU's own shared library runs no initialisers beyond Rust's std.
    let library = unsafe { libloading::Library::new(&lib) }
        .unwrap_or_else(|e| panic!("cannot load {lib}: {e} (run `cargo xtask fmu` first)"));
    let api = Api::load_model(&library, parachute::parachute_description::GUID);
    let case = Inputs::default(); // Table 2, first row
    let p = Parachute::new(&case).expect("Table 2 case");
    // SAFETY: as above, ParachuteForce's library.
    let force_library = unsafe { libloading::Library::new(&force_lib) }
        .unwrap_or_else(|e| panic!("cannot load {force_lib}: {e} (run `cargo xtask fmu` first)"));
    let force_api = Api::load_model(&force_library, parachute::parachute_force_description::GUID);
    let reference_dir = std::env::var_os("REFERENCE_FMUS").map(PathBuf::from);
    let steps = 2 * HS.len()
        + 3
        + 2
        + 2 * CANOPIES.len()
        + DTS.len()
        + TOLS.len()
        + SPANS.len()
        + 2
        + 2
        + reference_dir.as_ref().map_or(0, |_| REFERENCE_FMUS.len());
    let mut b = Bench {
        h: Harness {
            budget: Duration::from_millis(if quick { 30 } else { 600 }),
            progress: (0, steps),
        },
        api: &api,
        p,
        case,
        reference: Reference::new(&p, 10.0).events_until(10.0),
        md: String::new(),
    };
    let (post_1e3, fill_1e3, _, plain) = master_loop(&mut b);
    let force_post = force_loop(&mut b, &force_api, post_1e3, plain);
    let reference = reference_dir.map_or_else(Vec::new, |dir| {
        reference_loop(&mut b, &dir, plain, post_1e3)
    });
    let summary = target_run(&mut b, post_1e3);
    full_runs(&mut b);
    descent::section(&mut b.h, &mut b.md, &descent_lib);
    let csv = work_precision(&mut b);
    let init = span_cost(&mut b);
    let g = Goals {
        plain,
        post_1e3,
        fill_1e3,
        force_post,
        init,
        reference,
    };
    goals(&mut b.md, &g, &summary);
    write_outputs(&out_dir, &b.md, &csv, &summary);
}

/// The performance issue's unit of cost: `n` steps of plain forward Euler of Eq. 6 at
/// dt \[s\] with beta = 1 ((CDA)(t) linear while filling, so no powf) and the running
/// maximum of F_D as its only bookkeeping; returns F_max \[N\].
fn plain_euler(p: &Parachute, dt: f64, n: u64) -> f64 {
    let (mut V, mut F_max) = (black_box(p.V0), 0.0_f64);
    let (half_rho, inv_m) = (0.5 * p.rho, 1.0 / p.m);
    for i in 0..n {
        let t = i as f64 * dt;
        let CDA = if t < p.t_f {
            p.CDA0 * t / p.t_f
        } else {
            p.CDA0
        };
        let F_D = half_rho * CDA * V * V;
        F_max = F_max.max(F_D);
        V += (p.g - F_D * inv_m) * dt;
    }
    F_max
}

/// Section 1: the master loop; returns Parachute's step after inflation at h = 1e-3 and
/// the two baselines' Euler steps (the paper's method's, the plain one's), all in ns.
fn master_loop(b: &mut Bench) -> (f64, f64, f64, f64) {
    let Bench { h, api, p, md, .. } = b;
    let hs = HS;
    let mut loop_rows = Vec::new();
    for &hh in &hs {
        // the steps that end strictly before t_f, and those from t_f to the end of the
        // default experiment (10 s)
        let n_fill = (p.t_f / hh).ceil() as u64 - 1;
        let n_post = ((10.0 - p.t_f) / hh).floor() as u64;
        let fill = (n_fill > 0).then(|| {
            h.measure(&format!("doStep+GetReal while filling, h = {hh:e}"), || {
                phase(api, 0.0, hh, n_fill)
            })
        });
        let post = h.measure(
            &format!("doStep+GetReal after inflation, h = {hh:e}"),
            || phase(api, p.t_f, hh, n_post),
        );
        loop_rows.push((hh, fill, post));
    }
    let euler_step = h.measure(
        "paper's method, one Euler step (dt = 1e-4, 10 s run)",
        || {
            let r = timed(|| fixed_step::run(p, 1e-4, 10.0, false).steps);
            black_box(r)
        },
    );
    let plain = h.measure(
        "plain Euler step of Eq. 6, beta = 1 (10 s at dt = 1e-4)",
        || {
            timed(|| {
                black_box(plain_euler(p, 1e-4, 100_000));
                100_000
            })
        },
    );
    writeln!(
        md,
        "### The master loop: fmi2DoStep, then fmi2GetReal of V, x and F_D\n"
    )
    .unwrap();
    writeln!(md, "Table 2's first row (ribbon, m = 100 kg, V0 = 100 m/s, t_f = {:.4} s). While filling: the steps from 0 that end before t_f. After inflation: the steps from t_f to 10 s (the default experiment). Median [quartiles] per step; per simulated second = per step / h.\n", p.t_f).unwrap();
    writeln!(md, "| h [s] | while filling: ns/step | ns per simulated s | after inflation: ns/step | ns per simulated s |").unwrap();
    writeln!(md, "|---:|---:|---:|---:|---:|").unwrap();
    for (hh, fill, post) in &loop_rows {
        let f = fill.map_or(("n/a (h > t_f)".into(), "n/a".into()), |s| {
            (
                format!("{:.0} [{:.0}, {:.0}]", s.median, s.q1, s.q3),
                format!("{:.3e}", s.median / hh),
            )
        });
        writeln!(
            md,
            "| {hh:e} | {} | {} | {:.1} [{:.1}, {:.1}] | {:.3e} |",
            f.0,
            f.1,
            post.median,
            post.q1,
            post.q3,
            post.median / hh
        )
        .unwrap();
    }
    writeln!(md, "\nBaseline in the same run: the paper's method costs {:.1} ns per Euler step of Eq. 6 (averaged over a 10 s run at dt = 1e-4 s), that is {:.3e} ns per simulated second.\n", euler_step.median, euler_step.median / 1e-4).unwrap();
    writeln!(md, "The performance issue's unit, a plain forward Euler step of Eq. 6 at beta = 1 (no powf; the running maximum of F_D its only bookkeeping), costs {:.2} [{:.2}, {:.2}] ns in this run.\n", plain.median, plain.q1, plain.q3).unwrap();
    let fill_1e3 = loop_rows[1].1.map_or(f64::NAN, |s| s.median);
    (
        loop_rows[1].2.median,
        fill_1e3,
        euler_step.median,
        plain.median,
    )
}

const FORCE_IN: [u32; 3] = [
    parachute::parachute_force_description::vr::v_x,
    parachute::parachute_force_description::vr::v_y,
    parachute::parachute_force_description::vr::v_z,
];
const FORCE_OUT: [u32; 4] = [
    parachute::parachute_force_description::vr::F_x,
    parachute::parachute_force_description::vr::F_y,
    parachute::parachute_force_description::vr::F_z,
    parachute::parachute_force_description::vr::F_D,
];

/// Times `n` ParachuteForce master steps of size `h` from `t0`: fmi2SetReal of v (three
/// values, slowly changing, as a vehicle gives them), fmi2DoStep, fmi2GetReal of F and F_D.
fn force_phase(api: &Api, t0: f64, h: f64, n: u64) -> (Duration, u64) {
    let (mut fmus, batch) = batch(api, t0, n);
    let mut out = [0.0; 4];
    timed(|| {
        for fmu in &mut fmus {
            for k in 0..n {
                let v = [1.0, 0.5, 100.0 - 1e-3 * k as f64];
                // SAFETY: three value references and three values, live for the call.
                let s = unsafe { (fmu.api.set_real)(fmu.c, FORCE_IN.as_ptr(), 3, v.as_ptr()) }
                    | fmu.do_step(t0 + k as f64 * h, h)
                    | fmu.get_reals(&FORCE_OUT, &mut out);
                debug_assert_eq!(s, 0);
                black_box(&out);
            }
        }
        n * batch as u64
    })
}

/// Section 1b: ParachuteForce's master step at h = 1e-3, while filling and after inflation,
/// against Parachute's step (`post_1e3`) and the plain Euler step (`euler`) \[ns\].
fn force_loop(b: &mut Bench, api: &Api, post_1e3: f64, euler: f64) -> f64 {
    let Bench { h, p, md, .. } = b;
    let hh = 1e-3;
    let fill = h.measure("ParachuteForce: set v, doStep, get F while filling", || {
        force_phase(api, 0.0, hh, (p.t_f / hh) as u64 - 1)
    });
    let post = h.measure(
        "ParachuteForce: set v, doStep, get F after inflation",
        || force_phase(api, 2.0 * p.t_f, hh, 2000),
    );
    writeln!(md, "### ParachuteForce: fmi2SetReal of v_x, v_y, v_z, fmi2DoStep, fmi2GetReal of F_x, F_y, F_z, F_D
").unwrap();
    writeln!(md, "The same canopy at h = 1e-3 s with held inputs (the master sets a new v before every step). Median [quartiles] per step, the ratio to Parachute's master step after inflation and to the plain Euler step, both measured above in this run.
").unwrap();
    writeln!(
        md,
        "| phase | ns/step | / Parachute's step | Euler steps |\n|---|---:|---:|---:|"
    )
    .unwrap();
    for (what, s) in [("while filling", fill), ("after inflation", post)] {
        writeln!(
            md,
            "| {what} | {:.1} [{:.1}, {:.1}] | {:.2} | {:.1} |",
            s.median,
            s.q1,
            s.q3,
            s.median / post_1e3,
            s.median / euler
        )
        .unwrap();
    }
    // the ParachuteForce issue's target, 60 ns, was set where a plain Euler step took 4.9 ns
    let target = 60.0 / 4.9;
    let met = if post.median / euler <= target {
        "**met**"
    } else {
        "**not met**"
    };
    writeln!(md, "\nTarget after inflation: at most {target:.1} Euler steps (60 ns where the plain Euler step took 4.9 ns, the machine the target was set on): {:.1}, {met}.\n", post.median / euler).unwrap();
    // the same machine measured Parachute's step after inflation at 29.5 ns
    writeln!(md, "The ratio to the Euler step depends on the CPU: that loop is one chain of dependent multiplications, bound by their latency, while an FMU step is hundreds of mostly independent instructions, bound by how many the CPU issues per cycle. Parachute's own step after inflation, measured at 6.1 Euler steps where the target was set, costs {:.1} here. In units of that step, which the target was 60 / 29.5 = 2.03 of, ParachuteForce's step costs {:.2}.\n", post_1e3 / euler, post.median / post_1e3).unwrap();
    post.median
}

/// Modelica's Reference-FMUs (C), the performance issue's point of comparison: name (file
/// stem), instantiation token, the three values read after each step (Dahlquist: time, x,
/// der_x; BouncingBall: h, der_h, v), and the cost in plain Euler steps the issue measured
/// where it was filed.
const REFERENCE_FMUS: [(&str, &str, [u32; 3], f64); 2] = [
    (
        "Dahlquist",
        "{221063D2-EF4A-45FE-B954-B5BFEEA9A59B}",
        [0, 1, 2],
        4.9,
    ),
    (
        "BouncingBall",
        "{1AE5E10D-9521-4DE3-80B9-D0EAAA7D5AF1}",
        [1, 2, 3],
        5.3,
    ),
];

/// Section 1c, only when `dir` ($REFERENCE_FMUS) holds the Reference-FMUs built as FMI 2.0
/// shared libraries with one Euler step per doStep (benches/build_reference_fmus.sh): their
/// master step at h = 1e-3 s from t = 0, 2000 steps, against the plain Euler step and
/// Parachute's step after inflation (`post_1e3`), both \[ns\]. Returns each one's median.
fn reference_loop(
    b: &mut Bench,
    dir: &Path,
    plain: f64,
    post_1e3: f64,
) -> Vec<(&'static str, f64)> {
    let Bench { h, md, .. } = b;
    writeln!(md, "### Modelica's Reference-FMUs (C), built here\n").unwrap();
    writeln!(md, "Built by benches/build_reference_fmus.sh (FMI 2.0, gcc -O2, one internal Euler step per doStep at h = 1e-3 s) and measured in this run by the same loop: fmi2DoStep, then fmi2GetReal of three values (Dahlquist: time, x, der_x; BouncingBall: h, der_h, v), 2000 steps from t = 0. Median [quartiles] per step.\n").unwrap();
    writeln!(md, "| model | ns/step | Euler steps | Parachute's step after inflation / this |\n|---|---:|---:|---:|").unwrap();
    let mut measured = Vec::new();
    for (name, guid, vrs, _) in REFERENCE_FMUS {
        let path = dir.join(format!("{name}.so"));
        // SAFETY: a Reference-FMU's shared library is plain C with no initialisers.
        let lib = unsafe { libloading::Library::new(&path) }
            .unwrap_or_else(|e| panic!("cannot load {}: {e}", path.display()));
        let api = Api::load_model(&lib, guid);
        let s = h.measure(
            &format!("Reference-FMUs {name}: doStep+GetReal, h = 1e-3"),
            || phase_reading(&api, 0.0, 1e-3, 2000, &vrs),
        );
        writeln!(
            md,
            "| {name} | {:.1} [{:.1}, {:.1}] | {:.1} | {:.2} |",
            s.median,
            s.q1,
            s.q3,
            s.median / plain,
            post_1e3 / s.median
        )
        .unwrap();
        measured.push((name, s.median));
    }
    md.push('\n');
    measured
}

/// Section 2, the target: a 10 s run at h = 1e-3 against Euler at dt = 1e-4.
fn target_run(b: &mut Bench, post_1e3: f64) -> Summary {
    let Bench {
        h,
        api,
        p,
        case,
        reference,
        md,
    } = b;
    let fmu_10s = h.measure("FMU: full 10 s run, h = 1e-3 (instantiate to free)", || {
        timed(|| {
            black_box(fmu_run(api, case, 1e-3, 10.0, None));
            1
        })
    });
    let euler_10s = h.measure("paper's method: full 10 s run, dt = 1e-4", || {
        timed(|| {
            black_box(fixed_step::run(p, 1e-4, 10.0, false));
            1
        })
    });
    let (fmu_F, fmu_x) = fmu_run(api, case, 1e-3, 10.0, None);
    let e_run = fixed_step::run(p, 1e-4, 10.0, false).events;
    let fmu_err = event_error(fmu_F, fmu_x, reference);
    let eul_err = event_error(e_run.F_max, e_run.x_steady, reference);
    // the reference's own accuracy bounds how small a measured error can be
    let floor = 1e-13;
    let gain = |e: f64, f: f64| e / f.max(floor);
    let cost_ratio = fmu_10s.median / euler_10s.median;
    let acc_F = gain(eul_err.0, fmu_err.0);
    let acc_x = gain(eul_err.1, fmu_err.1);
    writeln!(md, "### Target: a 10 s run of the master loop\n").unwrap();
    writeln!(
        md,
        "| method | time per run | rel. error F_max | rel. error x_steady |"
    )
    .unwrap();
    writeln!(md, "|---|---:|---:|---:|").unwrap();
    writeln!(md, "| FMU, h = 1e-3 s (instantiate, initialize, 10 000 × (doStep + 3 reads), free) | {} | {} | {} |", fmt_ns(fmu_10s.median), sci(fmu_err.0), sci(fmu_err.1)).unwrap();
    writeln!(
        md,
        "| paper's method, Euler dt = 1e-4 s (100 000 steps) | {} | {} | {} |\n",
        fmt_ns(euler_10s.median),
        sci(eul_err.0),
        sci(eul_err.1)
    )
    .unwrap();
    writeln!(md, "Errors are against the RK4 reference, whose own accuracy is about {floor:.0e}; an FMU error below that is counted as {floor:.0e} in the ratios.\n").unwrap();
    let verdict = |ok: bool| if ok { "**met**" } else { "**missed**" };
    writeln!(md, "| target | measured | |").unwrap();
    writeln!(md, "|---|---:|---|").unwrap();
    writeln!(
        md,
        "| FMU cost / baseline cost <= 1 | {cost_ratio:.2} | {} |",
        verdict(cost_ratio <= 1.0)
    )
    .unwrap();
    writeln!(
        md,
        "| accuracy gain in F_max >= 1e5 | {acc_F:.1e} | {} |",
        verdict(acc_F >= 1e5)
    )
    .unwrap();
    writeln!(
        md,
        "| accuracy gain in x_steady >= 1e5 | {acc_x:.1e} | {} |",
        verdict(acc_x >= 1e5)
    )
    .unwrap();
    writeln!(
        md,
        "| one step after inflation (h = 1e-3) < 100 ns | {post_1e3:.1} ns | {} |\n",
        verdict(post_1e3 < 100.0)
    )
    .unwrap();

    Summary {
        cost_ratio,
        acc_F,
        acc_x,
        post_1e3,
        fmu_10s: fmu_10s.median,
        euler_10s: euler_10s.median,
    }
}

/// Section 3: full runs to the steady instant, all of Table 2.
fn full_runs(b: &mut Bench) {
    let Bench {
        h, api, case, md, ..
    } = b;
    writeln!(
        md,
        "### Full runs to the steady instant, Table 2 (m = 100 kg, V0 = 100 m/s)\n"
    )
    .unwrap();
    writeln!(md, "FMU: instantiate, set the canopy, initialize, then doStep (h = 1e-3 s) + GetReal(V, x, F_D) + GetBoolean(steady) until steady, free. Baseline: the paper's Euler at dt = 1e-4 s until steady.\n").unwrap();
    writeln!(md, "| canopy | t_steady [s] | FMU per run | baseline per run | FMU / baseline | FMU rel. error x_steady | baseline rel. error x_steady |").unwrap();
    writeln!(md, "|---|---:|---:|---:|---:|---:|---:|").unwrap();
    let mut ratios = Vec::new();
    for c in &CANOPIES {
        let inp = Inputs {
            canopy: c.no,
            ..*case
        };
        let pc = Parachute::new(&inp).expect("Table 2 case");
        let run = || {
            let mut fmu = Fmu::new(api);
            fmu.set_integer(vr::canopy, c.no);
            fmu.initialize(None);
            let mut out = [0.0; 3];
            let mut k = 0u64;
            while !fmu.get_boolean(vr::steady) {
                master_step(&mut fmu, k as f64 * 1e-3, 1e-3, &mut out);
                k += 1;
            }
            fmu.get_real(vr::x_steady)
        };
        let f = h.measure(&format!("FMU run to steady, {}", c.name), || {
            timed(|| {
                black_box(run());
                1
            })
        });
        let b = h.measure(&format!("baseline run to steady, {}", c.name), || {
            timed(|| {
                black_box(fixed_step::run(&pc, 1e-4, f64::INFINITY, true));
                1
            })
        });
        let r = Reference::new(&pc, 0.0).events_until(f64::INFINITY);
        let xb = fixed_step::run(&pc, 1e-4, f64::INFINITY, true)
            .events
            .x_steady;
        ratios.push(f.median / b.median);
        writeln!(
            md,
            "| {} | {:.3} | {} | {} | {:.2} | {} | {} |",
            c.name,
            r.t_steady,
            fmt_ns(f.median),
            fmt_ns(b.median),
            f.median / b.median,
            sci(rel(run(), r.x_steady)),
            sci(rel(xb, r.x_steady))
        )
        .unwrap();
    }
    ratios.sort_by(f64::total_cmp);
    writeln!(
        md,
        "\nFMU / baseline over the 16 canopies: median {:.2}, range {:.2} to {:.2}.\n",
        ratios[8], ratios[0], ratios[15]
    )
    .unwrap();
}

/// Section 4, work and precision: Euler at four steps, the FMU at five tolerances; returns the CSV.
fn work_precision(b: &mut Bench) -> String {
    let Bench {
        h,
        api,
        p,
        case,
        reference,
        md,
    } = b;
    let (dts, tols) = (DTS, TOLS);
    let mut csv = String::from("method,setting,cost_ns,err_F_max,err_x_steady\n");
    writeln!(md, "### Work and precision (10 s run, Table 2 first row)\n").unwrap();
    writeln!(
        md,
        "| method | setting | time per run | rel. error F_max | rel. error x_steady |"
    )
    .unwrap();
    writeln!(md, "|---|---|---:|---:|---:|").unwrap();
    for &dt in &dts {
        let s = h.measure(&format!("paper's method, dt = {dt:e}"), || {
            timed(|| {
                black_box(fixed_step::run(p, dt, 10.0, false));
                1
            })
        });
        let e = fixed_step::run(p, dt, 10.0, false).events;
        let (eF, ex) = event_error(e.F_max, e.x_steady, reference);
        writeln!(
            md,
            "| paper's method (Euler) | dt = {dt:e} s | {} | {} | {} |",
            fmt_ns(s.median),
            sci(eF),
            sci(ex)
        )
        .unwrap();
        writeln!(csv, "euler,dt={dt:e},{},{eF:e},{ex:e}", s.median).unwrap();
    }
    for &tol in &tols {
        let s = h.measure(&format!("FMU 10 s run, tolerance {tol:e}"), || {
            timed(|| {
                black_box(fmu_run(api, case, 1e-3, 10.0, Some(tol)));
                1
            })
        });
        let (F, x) = fmu_run(api, case, 1e-3, 10.0, Some(tol));
        let (eF, ex) = event_error(F, x, reference);
        writeln!(
            md,
            "| FMU (h = 1e-3 s) | tolerance = {tol:e} | {} | {} | {} |",
            fmt_ns(s.median),
            sci(eF),
            sci(ex)
        )
        .unwrap();
        writeln!(csv, "fmu,tol={tol:e},{},{eF:e},{ex:e}", s.median).unwrap();
    }
    writeln!(md).unwrap();

    csv
}

/// Section 5: cost against the simulated span, and instantiate + initialize + free.
fn span_cost(b: &mut Bench) -> f64 {
    let Bench { h, api, p, md, .. } = b;
    let spans = SPANS;
    writeln!(
        md,
        "### Cost against the simulated time span (h = 1 s after inflation)\n"
    )
    .unwrap();
    writeln!(md, "| span [s] | steps | ns per step |").unwrap();
    writeln!(md, "|---:|---:|---:|").unwrap();
    for &span in &spans {
        let n = span as u64;
        let s = h.measure(&format!("after inflation to t = {span:e} s, h = 1"), || {
            let mut fmu = Fmu::new(api);
            fmu.initialize(None);
            assert_eq!(fmu.do_step(0.0, p.t_f), 0);
            let mut out = [0.0; 3];
            timed(|| {
                for k in 0..n {
                    master_step(&mut fmu, p.t_f + k as f64, 1.0, &mut out);
                }
                assert!(out.iter().all(|v| v.is_finite()));
                n
            })
        });
        writeln!(md, "| {span:e} | {n} | {:.1} |", s.median).unwrap();
    }
    let init = h.measure(
        "instantiate + initialize + free (the filling-phase integration)",
        || {
            timed(|| {
                let mut fmu = Fmu::new(api);
                fmu.initialize(None);
                1
            })
        },
    );
    writeln!(
        md,
        "\nInstantiate, initialize (which integrates the whole filling phase once) and free: {}.\n",
        fmt_ns(init.median)
    )
    .unwrap();
    init.median
}

/// What the performance issue's goals are measured by, in this run \[ns\].
struct Goals {
    /// The plain Euler step, the unit.
    plain: f64,
    post_1e3: f64,
    fill_1e3: f64,
    force_post: f64,
    init: f64,
    /// The Reference-FMUs' steps, when built here (section 1c).
    reference: Vec<(&'static str, f64)>,
}

/// The performance issue's goals against this run, as a section put first in the results.
fn goals(md: &mut String, g: &Goals, s: &Summary) {
    let verdict = |ok: bool| if ok { "**met**" } else { "**missed**" };
    let steps = |ns: f64| ns / g.plain;
    let rows = [
        (
            "Parachute's master step after inflation (h = 1e-3 s) <= 4.0 Euler steps",
            format!("{:.1} ({:.1} ns)", steps(g.post_1e3), g.post_1e3),
            steps(g.post_1e3) <= 4.0,
        ),
        (
            "Parachute's master step while filling (h = 1e-3 s) <= 4.0 Euler steps",
            format!("{:.1} ({:.1} ns)", steps(g.fill_1e3), g.fill_1e3),
            steps(g.fill_1e3) <= 4.0,
        ),
        (
            "10 s at h = 1e-3 s <= 0.45 x the Euler run at dt = 1e-4 s",
            format!("{:.2}", s.cost_ratio),
            s.cost_ratio <= 0.45,
        ),
        (
            "... with the error advantage >= 1e5 (F_max, x_steady)",
            format!("{:.1e}, {:.1e}", s.acc_F, s.acc_x),
            s.acc_F.min(s.acc_x) >= 1e5,
        ),
        (
            "ParachuteForce's master step after inflation <= 4.0 Euler steps",
            format!("{:.1} ({:.1} ns)", steps(g.force_post), g.force_post),
            steps(g.force_post) <= 4.0,
        ),
        (
            "instantiate + initialize + free <= 20 µs",
            fmt_ns(g.init),
            g.init <= 20e3,
        ),
    ];
    let mut t = String::from(include_str!("performance-goals.md"));
    writeln!(t, "| goal | measured | |\n|---|---:|---|").unwrap();
    for (what, measured, ok) in rows {
        writeln!(t, "| {what} | {measured} | {} |", verdict(ok)).unwrap();
    }
    writeln!(
        t,
        "\nThe unit, a plain forward Euler step of Eq. 6, cost {:.2} ns in this run.\n",
        g.plain
    )
    .unwrap();
    reference_terms(&mut t, g);
    md.insert_str(0, &t);
}

/// When the Reference-FMUs were measured (section 1c): what they cost here against where the
/// issue was filed, and the step goals in the issue's own terms, 4.0 / 4.9 of Dahlquist's step.
fn reference_terms(t: &mut String, g: &Goals) {
    let Some(&(_, dahlquist)) = g.reference.first() else {
        return;
    };
    for (&(name, ns), (_, _, _, there)) in g.reference.iter().zip(REFERENCE_FMUS) {
        writeln!(t, "Rebuilt and measured in this run (section \"Modelica's Reference-FMUs\"), {name} costs {:.1} Euler steps ({there} where the issue was filed).\n", ns / g.plain).unwrap();
    }
    let bar = 4.0 / REFERENCE_FMUS[0].3;
    let verdict = |ns: f64| {
        let r = ns / dahlquist;
        format!("{r:.2}, {}", if r <= bar { "met" } else { "missed" })
    };
    writeln!(t, "The goal of 4.0 Euler steps was {bar:.2} of Dahlquist's step where it was set. In those terms, this run: Parachute's step after inflation {}; while filling {}; ParachuteForce's step after inflation {}.\n", verdict(g.post_1e3), verdict(g.fill_1e3), verdict(g.force_post)).unwrap();
}

fn write_outputs(out_dir: &Path, md: &str, csv: &str, s: &Summary) {
    std::fs::write(out_dir.join("tables.md"), md).expect("write tables.md");
    std::fs::write(out_dir.join("work_precision.csv"), csv).expect("write work_precision.csv");
    std::fs::write(
        out_dir.join("summary.json"),
        format!(
            "{{\"cost_ratio\": {}, \"accuracy_gain_F_max\": {}, \"accuracy_gain_x_steady\": {}, \"post_step_ns\": {}, \"fmu_10s_ns\": {}, \"euler_10s_ns\": {}}}\n",
            s.cost_ratio, s.acc_F, s.acc_x, s.post_1e3, s.fmu_10s, s.euler_10s
        ),
    )
    .expect("write summary.json");
    eprintln!("wrote {}", out_dir.display());
}
