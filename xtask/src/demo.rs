//! `cargo xtask demo`, the main job: builds the FMUs, runs Table 2's 16 canopies through the
//! packaged Parachute.fmu's binary (loaded by the project's test host, which needs no
//! bindgen, so a bare Rust toolchain suffices), prints them beside the paper with the
//! deviations, and writes target/demo/table2.csv; then the reference descent through
//! ParachuteDescent.fmu's binary, from release to touchdown: each canopy's line stretch and
//! stage peaks, the landing point, target/demo/descent.csv.

use crate::{fmu, progress::Progress};
use fmu_test_host::host::{open_library, Api, Fmu};
use parachute::parachute_description::vr;
use parachute::parachute_description::DESCRIPTION;
use parachute_validation::paper;
use std::fmt::Write as _;
use std::io::Read;
use std::path::{Path, PathBuf};

/// What the FMU reports for one case.
pub struct Result {
    pub t_f: f64,
    pub x_steady: f64,
    pub a_max_g: f64,
    pub t_O: f64,
}

/// Runs one (canopy, m, V0) case through the packaged FMU at communication step `h` until
/// the FMU reports the steady instant.
pub fn run_case(
    api: &Api,
    canopy: i32,
    m: f64,
    V0: f64,
    h: f64,
) -> std::result::Result<Result, String> {
    let mut inst = Fmu::new(api);
    inst.set_integer(vr::canopy, canopy);
    inst.set_real(vr::m, m);
    inst.set_real(vr::V0, V0);
    inst.initialize(None);
    let stop = 60.0;
    let mut n = 0u32;
    loop {
        let t = n as f64 * h;
        if t >= stop {
            return Err("no steady descent before 60 s".into());
        }
        // OK, or Warning (a design outside Eq. 2's validated range, computed all the same)
        if inst.do_step(t, h) > 1 {
            return Err(format!("fmi2DoStep failed at t = {t}"));
        }
        n += 1;
        if inst.get_boolean(vr::steady) {
            break;
        }
    }
    let vrs = [vr::t_f, vr::x_steady, vr::a_max_g, vr::t_O];
    let v = vrs.map(|r| inst.get_real(r));
    Ok(Result {
        t_f: v[0],
        x_steady: v[1],
        a_max_g: v[2],
        t_O: v[3],
    })
}

/// Extracts `binaries/linux64/<id>.so` from the FMU `fmu` of model `id` into `dir`; its path.
fn extract_binary(fmu: &Path, id: &str, dir: &Path) -> std::result::Result<PathBuf, String> {
    let file = std::fs::File::open(fmu).map_err(|e| format!("{}: {e}", fmu.display()))?;
    let mut zip = zip::ZipArchive::new(file).map_err(|e| e.to_string())?;
    let entry = format!("binaries/linux64/{id}.so");
    let mut bytes = Vec::new();
    zip.by_name(&entry)
        .map_err(|e| format!("{entry}: {e}"))?
        .read_to_end(&mut bytes)
        .map_err(|e| e.to_string())?;
    std::fs::create_dir_all(dir).map_err(|e| e.to_string())?;
    let so = dir.join(format!("{id}.so"));
    std::fs::write(&so, bytes).map_err(|e| format!("{}: {e}", so.display()))?;
    Ok(so)
}

fn rel(a: f64, b: f64) -> f64 {
    a / b - 1.0
}

pub fn run() -> std::result::Result<(), String> {
    let path = fmu::build()?;
    let dir = crate::target_dir().join("demo");
    let lib = open_library(&extract_binary(&path, DESCRIPTION.model_identifier, &dir)?)?;
    let api = Api::load_model(&lib, DESCRIPTION.guid);
    let rows: Vec<_> = paper::rows().into_iter().filter(|r| r.table == 2).collect();
    // before the table: in a log that merges stdout and stderr, its line comes first
    let mut progress = Progress::new("demo", rows.len());
    println!(
        "Table 2 (m = 100 kg, V0 = 100 m/s, V_s = 10 m/s, rho = 1.2 kg/m3, g = 9.81 m/s2, CD0 = middle of Table 1's range)"
    );
    println!(
        "through {} (its linux64 binary), h = 0.01 s; canopy: Table 1's number, the value of the FMU's canopy parameter\n",
        path.display()
    );
    println!(
        "{:>6} {:<22} {:>9} {:>9} {:>7} | {:>7} {:>7} {:>7} | {:>7} {:>7} {:>7} | {:>6} {:>6} | verdict",
        "canopy",
        "name",
        "x_s paper",
        "x_s FMU",
        "dev %",
        "t_f pap",
        "t_f FMU",
        "dev %",
        "a paper",
        "a FMU",
        "dev %",
        "t_O p",
        "t_O F"
    );
    let mut csv = String::from("canopy_no,canopy,x_steady_paper_m,x_steady_fmu_m,t_f_paper_s,t_f_fmu_s,a_max_paper_g,a_max_fmu_g,t_O_paper_s,t_O_fmu_s,verdict\n");
    let (mut ok, mut outliers, mut bad) = (0, 0, 0);
    for r in &rows {
        progress.step(&r.name);
        let f = run_case(&api, r.canopy, r.m, r.V0, 0.01)?;
        let dx = rel(f.x_steady, r.x_steady);
        let dt = rel(f.t_f, r.t_f);
        let da = rel(f.a_max_g, r.a_max_g);
        let v = paper::verdict(r, f.t_f, f.x_steady, f.a_max_g, f.t_O);
        if v.ok() {
            ok += 1;
        } else if v.failed() {
            bad += 1;
        } else {
            outliers += 1;
        }
        progress.clear();
        println!(
            "{:>6} {:<22} {:>9.2} {:>9.2} {:>+7.2} | {:>7.3} {:>7.3} {:>+7.2} | {:>7.2} {:>7.2} {:>+7.2} | {:>6.3} {:>6.3} | {v}",
            r.canopy, r.name, r.x_steady, f.x_steady, 100.0 * dx, r.t_f, f.t_f, 100.0 * dt, r.a_max_g, f.a_max_g, 100.0 * da, r.t_O, f.t_O
        );
        writeln!(
            csv,
            "{},{},{},{:.6},{},{:.6},{},{:.6},{},{:.6},{}",
            r.canopy,
            r.name,
            r.x_steady,
            f.x_steady,
            r.t_f,
            f.t_f,
            r.a_max_g,
            f.a_max_g,
            r.t_O,
            f.t_O,
            v
        )
        .unwrap();
    }
    println!(
        "\nbounds: x_steady and t_f within {} %, a_max within {} %, t_O within {} s",
        100.0 * paper::TOL_X_STEADY,
        100.0 * paper::TOL_A_MAX,
        paper::TOL_T_O
    );
    for d in paper::DISCREPANCIES.iter().filter(|d| d.table == 2) {
        println!("paper outlier: {}", d.why);
    }
    let out = crate::target_dir().join("demo/table2.csv");
    std::fs::create_dir_all(out.parent().unwrap()).map_err(|e| e.to_string())?;
    std::fs::write(&out, csv).map_err(|e| e.to_string())?;
    println!("{ok} rows within bounds, {outliers} with the paper's own outliers, {bad} failing; wrote {}", out.display());
    if bad > 0 {
        return Err(format!("{bad} rows outside the bounds"));
    }
    descent(&dir)
}

/// The reference descent (ParachuteDescent's start values) from release to touchdown,
/// sampled every 0.1 s into `dir`/descent.csv, with its events printed.
fn descent(dir: &Path) -> std::result::Result<(), String> {
    use parachute::parachute_descent_description::{block_vr, vr, DESCRIPTION as D};
    let path = fmu::product("ParachuteDescent").path();
    let lib = open_library(&extract_binary(&path, D.model_identifier, dir)?)?;
    let api = Api::load_model(&lib, D.guid);
    let mut f = Fmu::new(&api);
    f.initialize(None);
    let cols = [vr::x, vr::y, vr::h, vr::v_z, vr::drogue_F_D, vr::main_F_D];
    let mut csv = String::from("t_s,x_m,y_m,h_m,v_z_m_s,drogue_F_D_N,main_F_D_N\n");
    let (mut k, mut out) = (0u32, [0.0; 6]);
    // the step that reaches touchdown ends there (fmi2Discard: fmi2Terminated)
    while f.do_step(f64::from(k) * 0.1, 0.1) <= 1 {
        k += 1;
        f.get_reals(&cols, &mut out);
        writeln!(
            csv,
            "{:.1},{}",
            f64::from(k) * 0.1,
            out.map(|v| format!("{v:.6}")).join(",")
        )
        .unwrap();
    }
    println!("\nThe reference descent through {} (its linux64 binary): 500 kg released at 3000 m at 80 m/s east, a drogue after 1 s, the main triggered at 1500 m, reefed twice, US76, four wind levels", path.display());
    for (name, c, t_ls, h_ls, V_ls) in [
        (
            "drogue",
            block_vr::drogue_canopy,
            vr::drogue_t_ls,
            vr::drogue_h_ls,
            vr::drogue_V_ls,
        ),
        (
            "main",
            block_vr::main_canopy,
            vr::main_t_ls,
            vr::main_h_ls,
            vr::main_V_ls,
        ),
    ] {
        let peaks =
            [c.F_max_1, c.F_max_2, c.F_max_3].map(|r| format!("{:.2}", f.get_real(r) / 1e3));
        println!(
            "{name:>6}: line stretch at {:.3} s, h = {:.1} m, {:.2} m/s; stage peaks {} kN",
            f.get_real(t_ls),
            f.get_real(h_ls),
            f.get_real(V_ls),
            peaks.join(", ")
        );
    }
    let [t, x, y, v] = [vr::t_td, vr::x_td, vr::y_td, vr::v_td].map(|r| f.get_real(r));
    let out = dir.join("descent.csv");
    std::fs::write(&out, csv).map_err(|e| e.to_string())?;
    println!(
        "touchdown at {t:.3} s, {x:.1} m east, {y:.1} m north, at {v:.3} m/s; wrote {}",
        out.display()
    );
    Ok(())
}
