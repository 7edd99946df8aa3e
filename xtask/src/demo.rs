//! `cargo xtask demo`, the main job: builds the FMU, runs Table 2's 16 canopies through the
//! packaged FMU's binary (loaded by the project's test host, which needs no bindgen, so a
//! bare Rust toolchain suffices), prints them beside the paper with the deviations, and
//! writes target/demo/table2.csv.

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

/// Extracts `binaries/linux64/<id>.so` from the FMU `fmu` into `dir`; its path.
fn extract_binary(fmu: &Path, dir: &Path) -> std::result::Result<PathBuf, String> {
    let file = std::fs::File::open(fmu).map_err(|e| format!("{}: {e}", fmu.display()))?;
    let mut zip = zip::ZipArchive::new(file).map_err(|e| e.to_string())?;
    let entry = format!("binaries/linux64/{}.so", DESCRIPTION.model_identifier);
    let mut bytes = Vec::new();
    zip.by_name(&entry)
        .map_err(|e| format!("{entry}: {e}"))?
        .read_to_end(&mut bytes)
        .map_err(|e| e.to_string())?;
    std::fs::create_dir_all(dir).map_err(|e| e.to_string())?;
    let so = dir.join(format!("{}.so", DESCRIPTION.model_identifier));
    std::fs::write(&so, bytes).map_err(|e| format!("{}: {e}", so.display()))?;
    Ok(so)
}

fn rel(a: f64, b: f64) -> f64 {
    a / b - 1.0
}

pub fn run() -> std::result::Result<(), String> {
    let path = fmu::build()?;
    let lib = open_library(&extract_binary(&path, &crate::target_dir().join("demo"))?)?;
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
    Ok(())
}
