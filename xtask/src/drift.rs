//! `cargo xtask drift REV`: how far Parachute's outputs moved since commit REV. It builds the
//! FMU binary of REV (from `git archive`, in target/drift) and of the work tree, runs both
//! through the same Co-Simulation master loops, and prints the largest relative change of
//! every output over the 16 canopies and the extreme cases. A change that should not move
//! the results (the performance issue asks for 1e-13 at most) fails above that bound.

use crate::host::{Instance, Library};
use parachute::model_description::vr;
use parachute::physics::CANOPIES;
use std::path::{Path, PathBuf};
use std::process::Command;

/// The largest relative change the performance work may cause (the bound).
const BOUND: f64 = 1e-13;

/// Gravity in every case: the start value of g \[m/s2\].
const G: f64 = parachute::model_description::start::g;

/// The outputs compared, by name.
const OUTPUTS: [(&str, u32); 11] = [
    ("V", vr::V),
    ("x", vr::x),
    ("F_D", vr::F_D),
    ("a", vr::a),
    ("CDA", vr::CDA),
    ("F_max", vr::F_max),
    ("t_O", vr::t_O),
    ("a_max_g", vr::a_max_g),
    ("t_steady", vr::t_steady),
    ("x_steady", vr::x_steady),
    ("t_f", vr::t_f),
];

/// One case: its name, the canopy, and Real parameters set before initialization (with
/// beta_user, use_beta is set too).
struct Case {
    name: String,
    canopy: i32,
    reals: Vec<(u32, f64)>,
}

fn cases() -> Vec<Case> {
    let mut out: Vec<Case> = (1..=CANOPIES.len() as i32)
        .map(|c| Case {
            name: format!("canopy {c}"),
            canopy: c,
            reals: vec![],
        })
        .collect();
    // the extreme but valid inputs of tests/integration/extremes.rs
    let case = |name: &str, canopy, reals: &[(u32, f64)]| Case {
        name: name.into(),
        canopy,
        reals: reals.to_vec(),
    };
    out.extend([
        case("m = 0.01 kg", 1, &[(vr::m, 0.01)]),
        case("m = 1e5 kg", 1, &[(vr::m, 1e5)]),
        case("V0 = 1 m/s", 1, &[(vr::V0, 1.0)]),
        case("V0 = 300 m/s", 1, &[(vr::V0, 300.0)]),
        case("beta = 0.5", 5, &[(vr::beta_user, 0.5)]),
        case("beta = 6", 9, &[(vr::beta_user, 6.0)]),
        case(
            "m = 1e5 kg, V0 = 300 m/s",
            12,
            &[(vr::m, 1e5), (vr::V0, 300.0)],
        ),
    ]);
    out
}

fn start<'a>(lib: &'a Library, case: &Case) -> Result<Instance<'a>, String> {
    let mut f = lib.instantiate()?;
    f.set_integer(&[vr::canopy], &[case.canopy])?;
    for (r, v) in &case.reals {
        if *r == vr::beta_user {
            f.set_boolean(vr::use_beta, true)?;
        }
        f.set_real(&[*r], &[*v])?;
    }
    f.initialize(1e12)?;
    Ok(f)
}

/// The communication points of a case: 24 odd-sized steps through filling, then 150 to
/// past the steady instant.
fn grid(t_f: f64, t_steady: f64) -> Vec<f64> {
    let filling = (1..=24).map(|k| k as f64 * t_f / 23.7);
    let t0 = 24.0 * t_f / 23.7;
    let t_end = 1.2 * t_steady.max(t_f) + t_f;
    let after = (1..=150).map(move |k| t0 + k as f64 * (t_end - t0) / 150.0);
    filling.chain(after).collect()
}

/// Every output of every case at every communication point.
fn run(lib: &Library, case: &Case, points: &[f64]) -> Result<Vec<[f64; 11]>, String> {
    let vrs = OUTPUTS.map(|o| o.1);
    let mut f = start(lib, case)?;
    let mut t = 0.0;
    let mut rows = Vec::new();
    for &te in points {
        f.do_step(t, te - t)?;
        t = te;
        let mut row = [0.0; 11];
        f.get_real(&vrs, &mut row)?;
        rows.push(row);
    }
    Ok(rows)
}

/// The relative change from `b` to `a` of output `k`. a = g - F_D/m and a_max_g =
/// F_max/(m·g) - 1 are differences that pass through zero (at the steady descent, for a
/// shock of 1 g): their change is relative to the larger of their two terms.
fn rel(k: usize, a: f64, b: f64) -> f64 {
    let scale = match OUTPUTS[k].0 {
        "a" => b.abs().max((b - G).abs()),
        "a_max_g" => b.abs().max((b + 1.0).abs()),
        _ => b.abs(),
    };
    if a == b {
        0.0
    } else {
        (a - b).abs() / scale.max(f64::MIN_POSITIVE)
    }
}

/// Builds Parachute's cdylib of `rev` in target/drift and returns its path.
fn build_base(rev: &str) -> Result<PathBuf, String> {
    let dir = crate::target_dir().join("drift");
    let src = dir.join("src");
    let _ = std::fs::remove_dir_all(&src);
    std::fs::create_dir_all(&src).map_err(|e| e.to_string())?;
    let archive = format!(
        "git archive --format=tar {rev} | tar -x -C '{}'",
        src.display()
    );
    crate::run(Command::new("sh").args(["-c", &archive]))?;
    crate::run(
        Command::new(crate::cargo())
            .args(["build", "--quiet", "--release", "-p", "parachute-fmu"])
            .arg("--manifest-path")
            .arg(src.join("Cargo.toml"))
            .env("CARGO_TARGET_DIR", dir.join("target")),
    )?;
    copy(
        &dir.join("target/release/libparachute_fmu.so"),
        &dir.join("base.so"),
    )
}

/// A copy under another name: two libraries of the same file name would be one to dlopen.
fn copy(from: &Path, to: &Path) -> Result<PathBuf, String> {
    std::fs::copy(from, to).map_err(|e| format!("{}: {e}", from.display()))?;
    Ok(to.to_path_buf())
}

fn build_head() -> Result<PathBuf, String> {
    crate::run(Command::new(crate::cargo()).args([
        "build",
        "--quiet",
        "--release",
        "-p",
        "parachute-fmu",
    ]))?;
    let t = crate::target_dir();
    copy(
        &t.join("release/libparachute_fmu.so"),
        &t.join("drift/head.so"),
    )
}

/// The task: compare the work tree's outputs with those of `rev`.
pub fn run_task(rev: &str) -> Result<(), String> {
    let base = Library::open(&build_base(rev)?)?;
    let head = Library::open(&build_head()?)?;
    let mut worst: [(f64, String); 11] = Default::default();
    for case in cases() {
        let mut f = start(&base, &case)?;
        let mut tv = [0.0; 2];
        f.get_real(&[vr::t_f, vr::t_steady], &mut tv)?;
        drop(f);
        let points = grid(tv[0], tv[1]);
        let (a, b) = (run(&head, &case, &points)?, run(&base, &case, &points)?);
        let mut case_worst = 0.0_f64;
        for (ra, rb) in a.iter().zip(&b) {
            for (k, (x, y)) in ra.iter().zip(rb).enumerate() {
                let r = rel(k, *x, *y);
                case_worst = case_worst.max(r);
                if r > worst[k].0 {
                    worst[k] = (r, case.name.clone());
                }
            }
        }
        println!("{:<28} largest relative change {case_worst:.1e}", case.name);
    }
    println!("\nper output, the largest relative change since {rev} and its case:");
    for ((name, _), (r, case)) in OUTPUTS.iter().zip(&worst) {
        println!("  {name:<9} {r:.1e}  {case}");
    }
    let max = worst.iter().map(|w| w.0).fold(0.0, f64::max);
    if max <= BOUND {
        println!("largest {max:.1e} <= {BOUND:e}");
        Ok(())
    } else {
        Err(format!(
            "outputs moved by {max:.1e} > {BOUND:e} since {rev}"
        ))
    }
}
