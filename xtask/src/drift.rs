//! `cargo xtask drift REV`: how far both FMUs' outputs moved since commit REV. It builds the
//! FMU binaries of REV (from `git archive`, in target/drift) and of the work tree, drives
//! both through the same host loops (the test host's, over each library's exports), and
//! prints the largest relative change of every output. Each model runs its cases in FMI 2.0
//! Co-Simulation, FMI 3.0 Co-Simulation and FMI 2.0 Model Exchange (a fixed-step RK4 host
//! that stops at every time event): Parachute over the 16 canopies, the extreme cases and
//! reefed designs; ParachuteForce over the 16 canopies, its own extremes, reefed designs and
//! releases along one input path. The stages' peaks are among the outputs compared. A change
//! that should not move the results fails above [`BOUND`].

use fmu_test_host::host::{open_library, Api, Fmu};
use fmu_test_host::host3::{Api3, Fmu3};
use parachute::physics::CANOPIES;
use std::collections::HashMap;
use std::path::{Path, PathBuf};
use std::process::Command;

/// The largest relative change a change meant not to move the results may cause.
const BOUND: f64 = 1e-13;

/// Gravity in every case: the start value of g \[m/s2\].
const G: f64 = parachute::parachute_description::start::g;

/// The stages' peaks and their instants, compared in both models.
const STAGES: [&str; 8] = [
    "F_max_1", "F_max_2", "F_max_3", "F_max_4", "t_O_1", "t_O_2", "t_O_3", "t_O_4",
];

/// Parachute's outputs compared (then [`STAGES`]).
const OUTPUTS: [&str; 11] = [
    "V", "x", "F_D", "a", "CDA", "F_max", "t_O", "a_max_g", "t_steady", "x_steady", "t_f",
];

/// ParachuteForce's outputs compared (F_D, the scale of F's components, first; then
/// [`STAGES`]).
const FORCE_OUTPUTS: [&str; 9] = [
    "F_D", "F_x", "F_y", "F_z", "CDA", "F_max", "t_O", "t_ls", "t_f",
];

/// A parameter's value.
#[derive(Clone, Copy)]
enum Value {
    Real(f64),
    Integer(i32),
    Boolean(bool),
}

/// One case: its name and the parameters set before initialization (the canopy as
/// `canopy_no`; with beta_user, use_beta is set too), and for ParachuteForce the instant of
/// a release, if any.
struct Case {
    name: String,
    params: Vec<(&'static str, Value)>,
    release: Option<f64>,
}

fn case(name: &str, canopy: i32, reals: &[(&'static str, f64)]) -> Case {
    let mut params = vec![("canopy_no", Value::Integer(canopy))];
    for &(n, v) in reals {
        if n == "beta_user" {
            params.push(("use_beta", Value::Boolean(true)));
        }
        params.push((n, Value::Real(v)));
    }
    Case {
        name: name.into(),
        params,
        release: None,
    }
}

/// `case` with `k` reefed stages.
fn reefed(name: &str, canopy: i32, k: i32, reals: &[(&'static str, f64)]) -> Case {
    let mut c = case(name, canopy, reals);
    c.params.push(("reef_stages", Value::Integer(k)));
    c
}

/// The 16 canopies with every other parameter at its start value.
fn canopies() -> impl Iterator<Item = Case> {
    (1..=CANOPIES.len() as i32).map(|c| case(&format!("canopy {c}"), c, &[]))
}

/// Parachute's cases: the canopies, the extreme but valid inputs of
/// tests/integration/extremes.rs, and reefed designs (1 to 3 stages, the cuts at their start
/// values 2, 4 and 6 s, own fill constants and exponents).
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
        reefed("reefed 1, flat circular", 8, 1, &[]),
        reefed("reefed 2, ringsail", 5, 2, &[("reef_n_2", 4.0)]),
        reefed(
            "reefed 3, ribbon",
            3,
            3,
            &[("reef_beta_1", 0.5), ("reef_beta_3", 1.5), ("m", 400.0)],
        ),
    ]);
    out
}

/// ParachuteForce's cases: the canopies, sizing extremes (Eq. 8), the inflation exponents
/// of the reefed and of Doherr's canopies, a pilot chute's (CDA)_i, reefed designs, and
/// releases (after the opening, and while a reefed stage fills).
fn force_cases() -> Vec<Case> {
    let mut out: Vec<Case> = canopies().collect();
    out.extend([
        case("m = 0.01 kg", 1, &[("m", 0.01)]),
        case("m = 1e5 kg", 1, &[("m", 1e5)]),
        case("V_s = 1 m/s", 3, &[("V_s", 1.0)]),
        case("beta = 0.5", 5, &[("beta_user", 0.5)]),
        case("beta = 6", 9, &[("beta_user", 6.0)]),
        case("CDA_i = 0.05 m2", 3, &[("CDA_i", 0.05)]),
        reefed(
            "reefed 2, ringsail",
            5,
            2,
            &[("reef_time_1", 1.0), ("reef_time_2", 2.5)],
        ),
        reefed("reefed 3, ribbon", 3, 3, &[("reef_n_3", 6.0)]),
    ]);
    let mut released = case("released at 4 s", 8, &[]);
    released.release = Some(4.0);
    let mut cut = reefed("reefed 2, released at 2.2 s", 5, 2, &[("reef_time_1", 1.0)]);
    cut.release = Some(2.2);
    out.extend([released, cut]);
    out
}

/// What a loop needs of an instance, whatever its FMI version and interface.
trait Host {
    fn set(&mut self, vr: u32, v: Value);
    fn initialize(&mut self);
    fn step(&mut self, t: f64, h: f64);
    fn get(&mut self, vrs: &[u32]) -> Vec<f64>;
}

impl Host for Fmu<'_> {
    fn set(&mut self, vr: u32, v: Value) {
        match v {
            Value::Real(x) => self.set_real(vr, x),
            Value::Integer(i) => self.set_integer(vr, i),
            Value::Boolean(b) => assert_eq!(self.set_boolean(vr, b), 0, "fmi2SetBoolean"),
        }
    }
    fn initialize(&mut self) {
        Fmu::initialize(self, None);
    }
    fn step(&mut self, t: f64, h: f64) {
        // OK, or Warning (a stage that starts outside Eq. 2's validated airspeeds)
        let st = self.do_step(t, h);
        assert!(
            st <= 1,
            "fmi2DoStep at {t}: {st}, {:?}",
            fmu_test_host::host::take_log()
        );
    }
    fn get(&mut self, vrs: &[u32]) -> Vec<f64> {
        let mut out = vec![0.0; vrs.len()];
        assert_eq!(self.get_reals(vrs, &mut out), 0, "fmi2GetReal");
        out
    }
}

impl Host for Fmu3<'_> {
    fn set(&mut self, vr: u32, v: Value) {
        let st = match v {
            Value::Real(x) => self.set_float64(vr, x),
            Value::Integer(i) => self.set_int32(vr, i),
            Value::Boolean(b) => self.set_bool(vr, b),
        };
        assert_eq!(st, 0, "fmi3Set of {vr}");
    }
    fn initialize(&mut self) {
        Fmu3::initialize(self, false);
    }
    fn step(&mut self, t: f64, h: f64) {
        let st = self.do_step(t, h);
        assert!(st <= 1, "fmi3DoStep at {t}: {st}");
    }
    fn get(&mut self, vrs: &[u32]) -> Vec<f64> {
        let mut out = vec![0.0; vrs.len()];
        assert_eq!(self.get_float64s(vrs, &mut out), 0, "fmi3GetFloat64");
        out
    }
}

/// One build of one model: its exports and its value references by variable name (a
/// revision may number them otherwise).
struct Model {
    api: Api,
    api3: Api3,
    vrs: HashMap<String, u32>,
}

impl Model {
    fn load(lib: &libloading::Library, vrs: HashMap<String, u32>, guid: &str) -> Model {
        let guid: &'static str = Box::leak(guid.to_string().into_boxed_str());
        Model {
            api: Api::load_model(lib, guid),
            api3: Api3::load(lib, guid),
            vrs,
        }
    }

    /// The value reference of variable `name`.
    fn vr(&self, name: &str) -> u32 {
        *self
            .vrs
            .get(name)
            .unwrap_or_else(|| panic!("no variable {name} in this build's modelDescription"))
    }

    fn vrs(&self, names: &[&str]) -> Vec<u32> {
        names.iter().map(|n| self.vr(n)).collect()
    }

    /// Sets `case`'s parameters on `f`.
    fn setup(&self, f: &mut impl Host, case: &Case) {
        for &(name, v) in &case.params {
            f.set(self.vr(name), v);
        }
    }
}

/// The communication points of a Parachute case: 24 odd-sized steps through filling, then
/// 150 to `t_end`.
fn grid(t_f: f64, t_end: f64) -> Vec<f64> {
    let filling = (1..=24).map(|k| k as f64 * t_f / 23.7);
    let t0 = 24.0 * t_f / 23.7;
    let after = (1..=150).map(move |k| t0 + k as f64 * (t_end - t0) / 150.0);
    filling.chain(after).collect()
}

/// Where a Parachute case's grid ends: past its steady instant and its last cut.
fn end_of(t_f: f64, t_steady: f64, case: &Case) -> f64 {
    let stages = case.params.iter().any(|(n, _)| *n == "reef_stages");
    let cuts = if stages { 6.5 } else { 0.0 };
    1.2 * t_steady.max(t_f).max(cuts) + t_f
}

/// Parachute's outputs and its stages' peaks.
fn parachute_outputs() -> Vec<&'static str> {
    OUTPUTS.iter().chain(&STAGES).copied().collect()
}

/// Every output of a Parachute case at every communication point, in Co-Simulation.
fn run(m: &Model, mut f: impl Host, case: &Case, points: &[f64]) -> Vec<Vec<f64>> {
    let vrs = m.vrs(&parachute_outputs());
    m.setup(&mut f, case);
    f.initialize();
    let mut t = 0.0;
    let mut rows = Vec::new();
    for &te in points {
        f.step(t, te - t);
        t = te;
        rows.push(f.get(&vrs));
    }
    rows
}

/// One classical RK4 step of Parachute's states (V, x) from `t` by `h`.
fn rk4(f: &mut Fmu<'_>, t: f64, x: [f64; 2], h: f64) -> [f64; 2] {
    let mut eval = |t: f64, x: [f64; 2]| {
        f.set_point(t, x);
        f.derivatives()
    };
    let at = |x: [f64; 2], k: [f64; 2], c: f64| [x[0] + c * k[0], x[1] + c * k[1]];
    let k1 = eval(t, x);
    let k2 = eval(t + h / 2.0, at(x, k1, h / 2.0));
    let k3 = eval(t + h / 2.0, at(x, k2, h / 2.0));
    let k4 = eval(t + h, at(x, k3, h));
    let mut out = x;
    for i in 0..2 {
        out[i] += h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
    }
    out
}

/// The longest step of the Model Exchange host \[s\]: well inside RK4's stability region
/// for the descents' time scale V_t/g (about 1 s for the 10 m/s design speed).
const ME_STEP: f64 = 0.01;

/// Every output of a Parachute case on the same points in Model Exchange: RK4 steps of at
/// most [`ME_STEP`] between them, each shortened to end at a time event, which the host
/// then handles.
fn run_me(m: &Model, case: &Case, points: &[f64]) -> Vec<Vec<f64>> {
    let vrs = m.vrs(&parachute_outputs());
    let mut f = Fmu::new_me(&m.api);
    m.setup(&mut f, case);
    Fmu::initialize(&mut f, None);
    let mut next = time_event(f.event_iteration());
    f.enter_continuous_time_mode();
    let (mut t, mut x) = (0.0, [f.get_real(m.vr("V")), f.get_real(m.vr("x"))]);
    let mut rows = Vec::new();
    for &te in points {
        while t < te {
            let t1 = te.min(next).min(t + ME_STEP);
            x = rk4(&mut f, t, x, t1 - t);
            t = t1;
            f.set_point(t, x);
            let due = f.completed_integrator_step();
            if due || t >= next {
                f.enter_event_mode();
                next = time_event(f.event_iteration());
                f.enter_continuous_time_mode();
            }
        }
        rows.push(Host::get(&mut f, &vrs));
    }
    rows
}

/// The next time event an event iteration announced (infinity for none).
fn time_event(info: fmu_test_host::host::EventInfo) -> f64 {
    if info.next_event_time_defined != 0 {
        info.next_event_time
    } else {
        f64::INFINITY
    }
}

/// The air-relative velocity of ParachuteForce's input path at `t` \[m/s\]: a drop at
/// 100 m/s slowing towards 6 m/s, with a side wind.
fn force_v(t: f64) -> [f64; 3] {
    [3.0, -2.0, 6.0 + 94.0 * (-t / 2.0).exp()]
}

/// The inputs of ParachuteForce's path at `t`: v, and rho falling from 1.225 to 1.1 kg/m3.
fn force_inputs(t: f64) -> [f64; 4] {
    let [v_x, v_y, v_z] = force_v(t);
    [v_x, v_y, v_z, 1.225 - 0.0125 * t]
}

/// ParachuteForce's outputs and its stages' peaks.
fn force_outputs() -> Vec<&'static str> {
    FORCE_OUTPUTS.iter().chain(&STAGES).copied().collect()
}

/// The step of ParachuteForce's loops and their number (about 10 s: filling, the peaks, the
/// inflated canopy).
const H: f64 = 0.0123;
const STEPS: usize = 800;

/// Every output of a ParachuteForce case along the input path in Co-Simulation: deployed
/// at 0.5 s (and released at the case's instant), held inputs over each step.
fn run_force(m: &Model, mut f: impl Host, case: &Case) -> Vec<Vec<f64>> {
    let (deploy, release) = (m.vr("deploy"), m.vr("release"));
    m.setup(&mut f, case);
    f.set(deploy, Value::Boolean(false));
    f.initialize();
    let (vrs, inputs) = (
        m.vrs(&force_outputs()),
        m.vrs(&["v_x", "v_y", "v_z", "rho"]),
    );
    let mut rows = Vec::new();
    for k in 0..STEPS {
        let t = k as f64 * H;
        for (vr, v) in inputs.iter().zip(force_inputs(t)) {
            f.set(*vr, Value::Real(v));
        }
        if t >= 0.5 {
            f.set(deploy, Value::Boolean(true));
        }
        if case.release.is_some_and(|r| t >= r) {
            f.set(release, Value::Boolean(true));
        }
        f.step(t, H);
        rows.push(f.get(&vrs));
    }
    rows
}

/// The same path in Model Exchange (no states): the inputs set at each point, deploy and
/// release in event mode at the first point at or after their instants, time events
/// handled at the first point at or after them.
fn run_force_me(m: &Model, case: &Case) -> Vec<Vec<f64>> {
    let (deploy, release) = (m.vr("deploy"), m.vr("release"));
    let mut f = Fmu::new_me(&m.api);
    m.setup(&mut f, case);
    assert_eq!(f.set_boolean(deploy, false), 0);
    Fmu::initialize(&mut f, None);
    let mut next = time_event(f.event_iteration());
    f.enter_continuous_time_mode();
    let (vrs, inputs) = (
        m.vrs(&force_outputs()),
        m.vrs(&["v_x", "v_y", "v_z", "rho"]),
    );
    let (mut deployed, mut released) = (false, false);
    let mut rows = Vec::new();
    for k in 1..=STEPS {
        let t = k as f64 * H;
        f.set_time(t);
        for (vr, v) in inputs.iter().zip(force_inputs(t)) {
            f.set_real(*vr, v);
        }
        let deploy_now = !deployed && t >= 0.5;
        let release_now = !released && case.release.is_some_and(|r| t >= r);
        let due = f.completed_integrator_step();
        if due || t >= next || deploy_now || release_now {
            f.enter_event_mode();
            if deploy_now {
                assert_eq!(f.set_boolean(deploy, true), 0);
                deployed = true;
            }
            if release_now {
                assert_eq!(f.set_boolean(release, true), 0);
                released = true;
            }
            next = time_event(f.event_iteration());
            f.enter_continuous_time_mode();
        }
        rows.push(Host::get(&mut f, &vrs));
    }
    rows
}

/// The relative change from `b` to `a` of an output whose scale is `scale`.
fn rel(a: f64, b: f64, scale: f64) -> f64 {
    if a == b || (a.is_nan() && b.is_nan()) {
        0.0
    } else {
        (a - b).abs() / scale.max(f64::MIN_POSITIVE)
    }
}

/// The scale of Parachute's output `k` with value `b`. a = g - F_D/m and a_max_g =
/// F_max/(m·g) - 1 are differences that pass through zero (at the steady descent, for a
/// shock of 1 g): their change is relative to the larger of their two terms.
fn scale(k: usize, b: f64) -> f64 {
    match parachute_outputs()[k] {
        "a" => b.abs().max((b - G).abs()),
        "a_max_g" => b.abs().max((b + 1.0).abs()),
        _ => b.abs(),
    }
}

/// The scale of ParachuteForce's output `k` in `row`: F's components pass through zero
/// with the velocity's, so their change is relative to the force's magnitude F_D.
fn force_scale(k: usize, row: &[f64]) -> f64 {
    match force_outputs()[k] {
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
    fn new(outputs: Vec<&'static str>) -> Worst {
        let n = outputs.len();
        Worst {
            names: outputs,
            worst: vec![(0.0, String::new()); n],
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
        println!("{name:<44} largest relative change {case_worst:.1e}");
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

/// `cargo build --release` of both cdylibs, with `manifest` if given.
fn build(manifest: Option<&Path>, target: Option<&Path>) -> Result<(), String> {
    let mut build = Command::new(crate::cargo());
    build.args(["build", "--quiet", "--release"]);
    for (package, _) in PACKAGES {
        build.args(["-p", package]);
    }
    if let Some(m) = manifest {
        build.arg("--manifest-path").arg(m);
    }
    if let Some(t) = target {
        build.env("CARGO_TARGET_DIR", t);
    }
    crate::run(&mut build)
}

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
    build(Some(&src.join("Cargo.toml")), Some(&dir.join("target")))?;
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
    build(None, None)?;
    let t = crate::target_dir();
    copies(&t.join("release"), &t.join("drift"), "head")
}

/// A modelDescription's GUID and every ScalarVariable's (name, valueReference).
fn read_xml(xml: &str) -> (String, HashMap<String, u32>) {
    let attr = |tag: &str, name: &str| {
        let start = tag.find(&format!(" {name}=\""))? + name.len() + 3;
        Some(tag[start..].split('"').next()?.to_string())
    };
    let guid = xml
        .split("<fmiModelDescription")
        .nth(1)
        .and_then(|t| attr(t, "guid"))
        .unwrap_or_default();
    let mut out = HashMap::new();
    for tag in xml.split("<ScalarVariable").skip(1) {
        let tag = tag.split('>').next().unwrap_or("");
        if let (Some(n), Some(v)) = (attr(tag, "name"), attr(tag, "valueReference")) {
            out.insert(n, v.parse().unwrap_or(u32::MAX));
        }
    }
    (guid, out)
}

/// The complete modelDescription of model `id` in REV's tree `src` built into `target`:
/// its source file where that numbers the variables, else the one the generator assembled.
fn base_xml(src: &Path, target: &Path, id: &str) -> Result<String, String> {
    let file = src.join(format!("modelDescription/{id}.xml"));
    let text = std::fs::read_to_string(&file).map_err(|e| format!("{}: {e}", file.display()))?;
    if text.contains("valueReference=") {
        return Ok(text);
    }
    let build = target.join("release/build");
    let entries = std::fs::read_dir(&build).map_err(|e| format!("{}: {e}", build.display()))?;
    let newest = entries
        .flatten()
        .map(|e| e.path().join(format!("out/{id}.xml")))
        .filter(|p| p.exists())
        .max_by_key(|p| p.metadata().and_then(|m| m.modified()).ok())
        .ok_or_else(|| format!("no generated {id}.xml under {}", build.display()))?;
    std::fs::read_to_string(&newest).map_err(|e| e.to_string())
}

/// The head build's (GUID, value references) of model `id`, from its generated table.
fn head_vrs(d: &parachute::fmi::vars::Description) -> (String, HashMap<String, u32>) {
    let vrs = d.variables.iter().map(|v| (v.name.to_string(), v.vr));
    (d.guid.to_string(), vrs.collect())
}

/// Parachute: every case on the grid of its own filling time and steady instant, in each
/// interface.
fn compare_parachute(base: &Model, head: &Model, rev: &str) -> f64 {
    let mut w = Worst::new(parachute_outputs());
    for case in cases() {
        let mut f = Fmu::new(&base.api);
        base.setup(&mut f, &case);
        Host::initialize(&mut f);
        let tv = Host::get(&mut f, &base.vrs(&["t_f", "t_steady"]));
        drop(f);
        let points = grid(tv[0], end_of(tv[0], tv[1], &case));
        let cs2 = |m: &Model| run(m, Fmu::new(&m.api), &case, &points);
        w.add(&case.name, &cs2(head), &cs2(base), |k, r| scale(k, r[k]));
        let cs3 = |m: &Model| run(m, Fmu3::new(&m.api3, false), &case, &points);
        let name = format!("{} (FMI 3.0)", case.name);
        w.add(&name, &cs3(head), &cs3(base), |k, r| scale(k, r[k]));
        let me = |m: &Model| run_me(m, &case, &points);
        let name = format!("{} (Model Exchange)", case.name);
        w.add(&name, &me(head), &me(base), |k, r| scale(k, r[k]));
    }
    w.report("Parachute", rev)
}

/// ParachuteForce: every case along the same input path, in each interface.
fn compare_force(base: &Model, head: &Model, rev: &str) -> f64 {
    let mut w = Worst::new(force_outputs());
    for case in force_cases() {
        let cs2 = |m: &Model| run_force(m, Fmu::new(&m.api), &case);
        w.add(&case.name, &cs2(head), &cs2(base), force_scale);
        let cs3 = |m: &Model| run_force(m, Fmu3::new(&m.api3, false), &case);
        let name = format!("{} (FMI 3.0)", case.name);
        w.add(&name, &cs3(head), &cs3(base), force_scale);
        let me = |m: &Model| run_force_me(m, &case);
        let name = format!("{} (Model Exchange)", case.name);
        w.add(&name, &me(head), &me(base), force_scale);
    }
    w.report("ParachuteForce", rev)
}

/// The task: compare the work tree's outputs with those of `rev`.
pub fn run_task(rev: &str) -> Result<(), String> {
    let (base_libs, head_libs) = (build_base(rev)?, build_head()?);
    let drift = crate::target_dir().join("drift");
    let heads = [
        &parachute::parachute_description::DESCRIPTION,
        &parachute::parachute_force_description::DESCRIPTION,
    ];
    let mut max = 0.0_f64;
    for (k, id) in ["Parachute", "ParachuteForce"].into_iter().enumerate() {
        let xml = base_xml(&drift.join("src"), &drift.join("target"), id)?;
        let ((base_guid, base_vrs), (head_guid, head_vrs)) = (read_xml(&xml), head_vrs(heads[k]));
        let (lib_b, lib_h) = (open_library(&base_libs[k])?, open_library(&head_libs[k])?);
        let base = Model::load(&lib_b, base_vrs, &base_guid);
        let head = Model::load(&lib_h, head_vrs, &head_guid);
        let worst = match id {
            "Parachute" => compare_parachute(&base, &head, rev),
            _ => compare_force(&base, &head, rev),
        };
        max = max.max(worst);
        println!();
    }
    if max <= BOUND {
        println!("largest {max:.1e} <= {BOUND:e}");
        Ok(())
    } else {
        Err(format!(
            "outputs moved by {max:.1e} > {BOUND:e} since {rev}"
        ))
    }
}
