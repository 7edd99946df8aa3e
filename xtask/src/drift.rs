//! `cargo xtask drift REV`: how far both FMUs' outputs moved since commit REV. It builds the
//! FMU binaries of REV (from `git archive`, in target/drift) and of the work tree, runs both
//! through the same Co-Simulation master loops, and prints the largest relative change of
//! every output: Parachute's over the 16 canopies and the extreme cases, ParachuteForce's
//! over the 16 canopies and its own extreme cases along one input path. A change that should
//! not move the results (the performance issue asks for 1e-13 at most) fails above that
//! bound.

use crate::host::{Instance, Library};
use parachute::physics::CANOPIES;
use std::collections::HashMap;
use std::path::{Path, PathBuf};
use std::process::Command;

/// The largest relative change the performance work may cause (the bound).
const BOUND: f64 = 1e-13;

/// Gravity in every case: the start value of g \[m/s2\].
const G: f64 = parachute::parachute_description::start::g;

/// Parachute's outputs compared.
const OUTPUTS: [&str; 11] = [
    "V", "x", "F_D", "a", "CDA", "F_max", "t_O", "a_max_g", "t_steady", "x_steady", "t_f",
];

/// ParachuteForce's outputs compared (F_D, the scale of F's components, first).
const FORCE_OUTPUTS: [&str; 9] = [
    "F_D", "F_x", "F_y", "F_z", "CDA", "F_max", "t_O", "t_ls", "t_f",
];

/// One build of one model: its library and its value references by variable name, read
/// from that build's own modelDescription (a revision may number them otherwise).
struct Model<'a> {
    lib: &'a Library,
    vrs: HashMap<String, u32>,
}

impl Model<'_> {
    /// The value reference of variable `name`.
    fn vr(&self, name: &str) -> Result<u32, String> {
        self.vrs
            .get(name)
            .copied()
            .ok_or_else(|| format!("no variable {name} in this build's modelDescription"))
    }

    fn vrs(&self, names: &[&str]) -> Result<Vec<u32>, String> {
        names.iter().map(|n| self.vr(n)).collect()
    }
}

/// Every ScalarVariable's (name, valueReference) in the first of `files` that exists.
fn value_references(files: &[PathBuf]) -> Result<HashMap<String, u32>, String> {
    let file = files
        .iter()
        .find(|f| f.exists())
        .ok_or_else(|| format!("none of {files:?} exists"))?;
    let xml = std::fs::read_to_string(file).map_err(|e| format!("{}: {e}", file.display()))?;
    let attr = |tag: &str, name: &str| {
        let start = tag.find(&format!(" {name}=\""))? + name.len() + 3;
        Some(tag[start..].split('"').next()?.to_string())
    };
    let mut out = HashMap::new();
    for tag in xml.split("<ScalarVariable").skip(1) {
        let tag = tag.split('>').next().unwrap_or("");
        if let (Some(n), Some(v)) = (attr(tag, "name"), attr(tag, "valueReference")) {
            let vr = v.parse().map_err(|_| format!("{n}: valueReference {v}"))?;
            out.insert(n, vr);
        }
    }
    Ok(out)
}

/// One case: its name, the canopy, and Real parameters set before initialization (with
/// beta_user, use_beta is set too).
struct Case {
    name: String,
    canopy: i32,
    reals: Vec<(&'static str, f64)>,
}

fn case(name: &str, canopy: i32, reals: &[(&'static str, f64)]) -> Case {
    Case {
        name: name.into(),
        canopy,
        reals: reals.to_vec(),
    }
}

/// The 16 canopies with every other parameter at its start value.
fn canopies() -> impl Iterator<Item = Case> {
    (1..=CANOPIES.len() as i32).map(|c| case(&format!("canopy {c}"), c, &[]))
}

/// Parachute's cases: the canopies, then the extreme but valid inputs of
/// tests/integration/extremes.rs.
fn cases() -> Vec<Case> {
    let mut out: Vec<Case> = canopies().collect();
    out.extend([
        case("m = 0.01 kg", 1, &[("m", 0.01)]),
        case("m = 1e5 kg", 1, &[("m", 1e5)]),
        case("V0 = 1 m/s", 1, &[("V0", 1.0)]),
        case("V0 = 300 m/s", 1, &[("V0", 300.0)]),
        case("beta = 0.5", 5, &[("beta_user", 0.5)]),
        case("beta = 6", 9, &[("beta_user", 6.0)]),
        case("m = 1e5 kg, V0 = 300 m/s", 12, &[("m", 1e5), ("V0", 300.0)]),
    ]);
    out
}

/// ParachuteForce's cases: the canopies, then sizing extremes (Eq. 8), the inflation
/// exponents of the reefed and of Doherr's canopies, and a pilot chute's (CDA)_i.
fn force_cases() -> Vec<Case> {
    let mut out: Vec<Case> = canopies().collect();
    out.extend([
        case("m = 0.01 kg", 1, &[("m", 0.01)]),
        case("m = 1e5 kg", 1, &[("m", 1e5)]),
        case("V_s = 1 m/s", 3, &[("V_s", 1.0)]),
        case("beta = 0.5", 5, &[("beta_user", 0.5)]),
        case("beta = 6", 9, &[("beta_user", 6.0)]),
        case("CDA_i = 0.05 m2", 3, &[("CDA_i", 0.05)]),
    ]);
    out
}

/// An instance of `m` with `case`'s parameters (with `beta_user`, `use_beta` is set
/// true), initialized; `before` sets what else the model needs first.
fn start<'a>(
    m: &Model<'a>,
    case: &Case,
    before: impl FnOnce(&mut Instance<'a>) -> Result<(), String>,
) -> Result<Instance<'a>, String> {
    let mut f = m.lib.instantiate()?;
    f.set_integer(&[m.vr("canopy")?], &[case.canopy])?;
    for (name, v) in &case.reals {
        if *name == "beta_user" {
            f.set_boolean(m.vr("use_beta")?, true)?;
        }
        f.set_real(&[m.vr(name)?], &[*v])?;
    }
    before(&mut f)?;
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

/// Every output of a Parachute case at every communication point.
fn run(m: &Model<'_>, case: &Case, points: &[f64]) -> Result<Vec<Vec<f64>>, String> {
    let vrs = m.vrs(&OUTPUTS)?;
    let mut f = start(m, case, |_| Ok(()))?;
    let mut t = 0.0;
    let mut rows = Vec::new();
    for &te in points {
        f.do_step(t, te - t)?;
        t = te;
        let mut row = vec![0.0; vrs.len()];
        f.get_real(&vrs, &mut row)?;
        rows.push(row);
    }
    Ok(rows)
}

/// The air-relative velocity of ParachuteForce's input path at `t` \[m/s\]: a drop at
/// 100 m/s slowing towards 6 m/s, with a side wind.
fn force_v(t: f64) -> [f64; 3] {
    [3.0, -2.0, 6.0 + 94.0 * (-t / 2.0).exp()]
}

/// Every output of a ParachuteForce case along the input path: deployed at 0.5 s, then
/// held inputs over 800 steps of 0.0123 s (about 10 s: filling, its peaks, the inflated
/// canopy), the density falling from 1.225 to 1.1 kg/m3.
fn run_force(m: &Model<'_>, case: &Case) -> Result<Vec<Vec<f64>>, String> {
    let deploy = m.vr("deploy")?;
    let mut f = start(m, case, |f| f.set_boolean(deploy, false))?;
    let vrs = m.vrs(&FORCE_OUTPUTS)?;
    let inputs = m.vrs(&["v_x", "v_y", "v_z", "rho"])?;
    let h = 0.0123;
    let mut rows = Vec::new();
    for k in 0..800 {
        let t = k as f64 * h;
        let [v_x, v_y, v_z] = force_v(t);
        f.set_real(&inputs, &[v_x, v_y, v_z, 1.225 - 0.0125 * t])?;
        if t >= 0.5 {
            f.set_boolean(deploy, true)?;
        }
        f.do_step(t, h)?;
        let mut row = vec![0.0; vrs.len()];
        f.get_real(&vrs, &mut row)?;
        rows.push(row);
    }
    Ok(rows)
}

/// The relative change from `b` to `a` of an output whose scale is `scale`.
fn rel(a: f64, b: f64, scale: f64) -> f64 {
    if a == b {
        0.0
    } else {
        (a - b).abs() / scale.max(f64::MIN_POSITIVE)
    }
}

/// The scale of Parachute's output `k` with value `b`. a = g - F_D/m and a_max_g =
/// F_max/(m·g) - 1 are differences that pass through zero (at the steady descent, for a
/// shock of 1 g): their change is relative to the larger of their two terms.
fn scale(k: usize, b: f64) -> f64 {
    match OUTPUTS[k] {
        "a" => b.abs().max((b - G).abs()),
        "a_max_g" => b.abs().max((b + 1.0).abs()),
        _ => b.abs(),
    }
}

/// The scale of ParachuteForce's output `k` in `row`: F's components pass through zero
/// with the velocity's, so their change is relative to the force's magnitude F_D.
fn force_scale(k: usize, row: &[f64]) -> f64 {
    match FORCE_OUTPUTS[k] {
        "F_x" | "F_y" | "F_z" => row[0].abs(),
        _ => row[k].abs(),
    }
}

/// The largest change of each output so far and the case it was seen in.
struct Worst {
    names: Vec<&'static str>,
    worst: Vec<(f64, String)>,
}

impl Worst {
    fn new(outputs: &[&'static str]) -> Worst {
        Worst {
            names: outputs.to_vec(),
            worst: vec![(0.0, String::new()); outputs.len()],
        }
    }

    /// Takes in one case's rows, `a` against `b`, each value's change relative to
    /// `scale(k, row of b)`; prints the case's largest.
    fn add(
        &mut self,
        name: &str,
        a: &[Vec<f64>],
        b: &[Vec<f64>],
        scale: impl Fn(usize, &[f64]) -> f64,
    ) {
        let mut case_worst = 0.0_f64;
        for (ra, rb) in a.iter().zip(b) {
            for (k, (x, y)) in ra.iter().zip(rb).enumerate() {
                let r = rel(*x, *y, scale(k, rb));
                case_worst = case_worst.max(r);
                if r > self.worst[k].0 {
                    self.worst[k] = (r, name.to_string());
                }
            }
        }
        println!("{name:<28} largest relative change {case_worst:.1e}");
    }

    /// Prints each output's largest change; returns the largest of all.
    fn report(&self, model: &str, rev: &str) -> f64 {
        println!("\n{model}: per output, the largest relative change since {rev} and its case:");
        for (name, (r, case)) in self.names.iter().zip(&self.worst) {
            println!("  {name:<9} {r:.1e}  {case}");
        }
        self.worst.iter().map(|w| w.0).fold(0.0, f64::max)
    }
}

/// The cdylibs compared: Parachute's and ParachuteForce's (package, library file).
const PACKAGES: [(&str, &str); 2] = [
    ("parachute-fmu", "libparachute_fmu.so"),
    ("parachute-force-fmu", "libparachute_force_fmu.so"),
];

/// Builds both cdylibs of `rev` in target/drift and returns their paths.
fn build_base(rev: &str) -> Result<[PathBuf; 2], String> {
    let dir = crate::target_dir().join("drift");
    let src = dir.join("src");
    let _ = std::fs::remove_dir_all(&src);
    std::fs::create_dir_all(&src).map_err(|e| e.to_string())?;
    // -m: the files get the time of extraction, not REV's commit time, so that cargo
    // rebuilds what an earlier, later REV left in target/drift (it compares times)
    let archive = format!(
        "git archive --format=tar {rev} | tar -x -m -C '{}'",
        src.display()
    );
    crate::run(Command::new("sh").args(["-c", &archive]))?;
    let mut build = Command::new(crate::cargo());
    build.args(["build", "--quiet", "--release"]);
    for (package, _) in PACKAGES {
        build.args(["-p", package]);
    }
    crate::run(
        build
            .arg("--manifest-path")
            .arg(src.join("Cargo.toml"))
            .env("CARGO_TARGET_DIR", dir.join("target")),
    )?;
    copies(&dir.join("target/release"), &dir, "base")
}

/// Copies of both libraries in `to`, under names with `tag`: two libraries of the same file
/// name would be one to dlopen.
fn copies(from: &Path, to: &Path, tag: &str) -> Result<[PathBuf; 2], String> {
    let copy = |file: &str| {
        let (src, dst) = (from.join(file), to.join(format!("{tag}-{file}")));
        std::fs::copy(&src, &dst).map_err(|e| format!("{}: {e}", src.display()))?;
        Ok::<_, String>(dst)
    };
    Ok([copy(PACKAGES[0].1)?, copy(PACKAGES[1].1)?])
}

fn build_head() -> Result<[PathBuf; 2], String> {
    let mut build = Command::new(crate::cargo());
    build.args(["build", "--quiet", "--release"]);
    for (package, _) in PACKAGES {
        build.args(["-p", package]);
    }
    crate::run(&mut build)?;
    let t = crate::target_dir();
    copies(&t.join("release"), &t.join("drift"), "head")
}

/// Parachute: every case on the grid of its own filling time and steady instant.
fn compare_parachute(base: &Model<'_>, head: &Model<'_>, rev: &str) -> Result<f64, String> {
    let mut w = Worst::new(&OUTPUTS);
    for case in cases() {
        let mut f = start(base, &case, |_| Ok(()))?;
        let mut tv = [0.0; 2];
        f.get_real(&base.vrs(&["t_f", "t_steady"])?, &mut tv)?;
        drop(f);
        let points = grid(tv[0], tv[1]);
        let (a, b) = (run(head, &case, &points)?, run(base, &case, &points)?);
        w.add(&case.name, &a, &b, |k, row| scale(k, row[k]));
    }
    Ok(w.report("Parachute", rev))
}

/// ParachuteForce: every case along the same input path.
fn compare_force(base: &Model<'_>, head: &Model<'_>, rev: &str) -> Result<f64, String> {
    let mut w = Worst::new(&FORCE_OUTPUTS);
    for case in force_cases() {
        let (a, b) = (run_force(head, &case)?, run_force(base, &case)?);
        w.add(&case.name, &a, &b, force_scale);
    }
    Ok(w.report("ParachuteForce", rev))
}

/// The base and head builds of model `id`: each library with the value references of its
/// own XML in `dirs`, found under the model's name or (Parachute) its name before the
/// rename, modelDescription.xml.
fn pair<'a>(libs: [&'a Library; 2], dirs: [&Path; 2], id: &str) -> Result<[Model<'a>; 2], String> {
    let model = |lib, dir: &Path| -> Result<Model<'a>, String> {
        let mut files = vec![dir.join(format!("{id}.xml"))];
        files.extend((id == "Parachute").then(|| dir.join("modelDescription.xml")));
        Ok(Model {
            lib,
            vrs: value_references(&files)?,
        })
    };
    Ok([model(libs[0], dirs[0])?, model(libs[1], dirs[1])?])
}

/// The task: compare the work tree's outputs with those of `rev`.
pub fn run_task(rev: &str) -> Result<(), String> {
    let ([base_p, base_f], [head_p, head_f]) = (build_base(rev)?, build_head()?);
    let base_xml = crate::target_dir().join("drift/src/modelDescription");
    let head_xml = crate::root().join("modelDescription");
    let (lib_bp, lib_hp) = (Library::open(&base_p)?, Library::open(&head_p)?);
    let [base, head] = pair([&lib_bp, &lib_hp], [&base_xml, &head_xml], "Parachute")?;
    let max_p = compare_parachute(&base, &head, rev)?;
    println!();
    let guid = parachute::parachute_force_description::GUID;
    let (lib_bf, lib_hf) = (
        Library::open_model(&base_f, guid)?,
        Library::open_model(&head_f, guid)?,
    );
    let [base, head] = pair([&lib_bf, &lib_hf], [&base_xml, &head_xml], "ParachuteForce")?;
    let max_f = compare_force(&base, &head, rev)?;
    let max = max_p.max(max_f);
    if max <= BOUND {
        println!("\nlargest {max:.1e} <= {BOUND:e}");
        Ok(())
    } else {
        Err(format!(
            "outputs moved by {max:.1e} > {BOUND:e} since {rev}"
        ))
    }
}
