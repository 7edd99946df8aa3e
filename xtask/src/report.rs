//! `cargo xtask report [--check]`: everything the seed paper computes, through the packaged FMU
//! (the `fmi` crate's importer): Tables 2-6 beside the paper, the data of Figures 2-7, the claims
//! of section V checked, Eq. 10 with Table 7, the section IV validation cases, and step-size
//! independence beside the paper's fixed-step method. Writes target/report/ (Markdown, CSV, and
//! PNG figures drawn by xtask/report_figures.py) and refreshes docs/validation/. With
//! `--check` it writes target/report/ only and fails if docs/validation/ differs from it.

use crate::{fmu, root, run as sh};
use fmi::fmi2::import::Fmi2Import;
use fmi::fmi2::instance::{CoSimulation, Common};
use parachute::model_description::vr;
use parachute::paper;
use parachute::physics::{Canopy, Inputs, Parachute, CANOPIES};
use parachute::reference::{fixed_step, rk4::Reference};
use std::fmt::Write as _;
use std::path::Path;
use std::process::Command;

/// One run's parameters (the FMU's start values for everything else).
#[derive(Clone, Copy)]
struct Case {
    canopy: i32,
    m: f64,
    V0: f64,
    D0: Option<f64>,
    CDA_i: f64,
}

impl Case {
    fn paper(canopy: i32, m: f64, V0: f64) -> Case {
        Case {
            canopy,
            m,
            V0,
            D0: None,
            CDA_i: 0.0,
        }
    }
}

/// What one run through the FMU gives.
#[derive(Default)]
struct Run {
    /// (t, V, x, F_D, a) at every communication point.
    series: Vec<[f64; 5]>,
    t_f: f64,
    x_steady: f64,
    t_steady: f64,
    a_max_g: f64,
    t_O: f64,
    F_max: f64,
    R_m: f64,
    V_t: f64,
    D0: f64,
}

fn e(what: &'static str) -> impl Fn(fmi::fmi2::Fmi2Error) -> String {
    move |err| format!("{what}: {err:?}")
}

/// Runs `c` through the FMU at communication step `h` until `t_end` (or, if `t_end` is None,
/// until the FMU reports the steady instant).
fn simulate(import: &Fmi2Import, c: &Case, h: f64, t_end: Option<f64>) -> Result<Run, String> {
    let mut inst = import
        .instantiate_cs("report", false, false)
        .map_err(|err| format!("instantiate: {err:?}"))?;
    Common::set_integer(&mut inst, &[vr::canopy], &[c.canopy]).map_err(e("set canopy"))?;
    Common::set_real(
        &mut inst,
        &[vr::m, vr::V0, vr::CDA_i],
        &[c.m, c.V0, c.CDA_i],
    )
    .map_err(e("set m, V0, CDA_i"))?;
    if let Some(D0) = c.D0 {
        Common::set_boolean(&mut inst, &[vr::use_D0], &[1]).map_err(e("set use_D0"))?;
        Common::set_real(&mut inst, &[vr::D0_user], &[D0]).map_err(e("set D0"))?;
    }
    Common::setup_experiment(&mut inst, None, 0.0, None).map_err(e("setup"))?;
    Common::enter_initialization_mode(&mut inst).map_err(e("enter init"))?;
    Common::exit_initialization_mode(&mut inst).map_err(e("exit init"))?;
    let mut run = Run::default();
    let outs = [vr::V, vr::x, vr::F_D, vr::a];
    let mut v = [0.0; 4];
    Common::get_real(&mut inst, &outs, &mut v).map_err(e("get"))?;
    run.series.push([0.0, v[0], v[1], v[2], v[3]]);
    let mut n = 0u64;
    loop {
        let t = n as f64 * h;
        let done = match t_end {
            Some(te) => t >= te - 0.5 * h,
            None => {
                let mut s = [0];
                Common::get_boolean(&mut inst, &[vr::steady], &mut s).map_err(e("get"))?;
                s[0] != 0 || t > 600.0
            }
        };
        if done {
            break;
        }
        CoSimulation::do_step(&inst, t, h, true).map_err(e("do_step"))?;
        n += 1;
        Common::get_real(&mut inst, &outs, &mut v).map_err(e("get"))?;
        run.series.push([n as f64 * h, v[0], v[1], v[2], v[3]]);
    }
    let names = [
        vr::t_f,
        vr::x_steady,
        vr::t_steady,
        vr::a_max_g,
        vr::t_O,
        vr::F_max,
        vr::R_m,
        vr::V_t,
        vr::D0,
    ];
    let mut w = [0.0; 9];
    Common::get_real(&mut inst, &names, &mut w).map_err(e("get"))?;
    [
        run.t_f,
        run.x_steady,
        run.t_steady,
        run.a_max_g,
        run.t_O,
        run.F_max,
        run.R_m,
        run.V_t,
        run.D0,
    ] = w;
    Ok(run)
}

fn pct(a: f64, b: f64) -> f64 {
    100.0 * (a / b - 1.0)
}

/// The (table, m, V0) cases of Tables 2-6 and the figures that plot them.
const TABLES: [(u32, f64, f64, u32); 5] = [
    (2, 100.0, 100.0, 2),
    (3, 1500.0, 100.0, 4),
    (4, 100.0, 50.0, 5),
    (5, 100.0, 152.0, 6),
    (6, 50.0, 100.0, 7),
];

/// Table 7: (canopy name, alpha, R_m threshold).
const TABLE_7: [(&str, f64, f64); 16] = [
    ("Flat ribbon", 0.54, 0.4),
    ("Conical ribbon", 0.52, 0.3),
    ("Ribbon", 0.63, 0.3),
    ("Ringslot", 0.48, 0.3),
    ("Ringsail", 0.56, 0.25),
    ("Disc-gap-band", 0.59, 0.3),
    ("Cross", 0.50, 0.25),
    ("Flat circular", 0.85, 0.5),
    ("Conical", 0.85, 0.5),
    ("Biconical", 0.84, 0.5),
    ("Triconical", 0.83, 0.5),
    ("Extended skirt 10%", 0.75, 0.3),
    ("Extended skirt 14.3%", 0.75, 0.3),
    ("Hemispherical", 0.88, 0.5),
    ("Guide surface", 1.31, 1.8),
    ("Annular", 0.80, 0.4),
];

fn canopy(no: i32) -> &'static Canopy {
    Canopy::by_no(no).expect("Table 1 canopy")
}

/// Whether two sequences are ordered the same way (no pair inverted).
fn same_order(a: &[f64], b: &[f64]) -> bool {
    (0..a.len()).all(|i| (0..a.len()).all(|j| (a[i] < a[j]) == (b[i] < b[j]) || a[i] == a[j]))
}

fn write_series_csv(
    path: &Path,
    header: &str,
    runs: &[(String, &Run)],
    col: usize,
) -> Result<(), String> {
    let mut s = format!(
        "t_s,{}\n",
        runs.iter()
            .map(|r| r.0.clone())
            .collect::<Vec<_>>()
            .join(",")
    );
    let n = runs.iter().map(|r| r.1.series.len()).min().unwrap_or(0);
    for k in 0..n {
        write!(s, "{:.4}", runs[0].1.series[k][0]).unwrap();
        for (_, r) in runs {
            write!(s, ",{:.6}", r.series[k][col]).unwrap();
        }
        s.push('\n');
    }
    let _ = header;
    std::fs::write(path, s).map_err(|e| format!("{}: {e}", path.display()))
}

pub fn run(check: bool) -> Result<(), String> {
    let path = fmu::build()?;
    let import: Fmi2Import =
        fmi::import::from_path(&path).map_err(|e| format!("import {}: {e}", path.display()))?;
    let out = root().join("target/report");
    let _ = std::fs::remove_dir_all(&out);
    std::fs::create_dir_all(out.join("data")).map_err(|e| e.to_string())?;
    let mut md = String::new();
    let d = Inputs::default();
    writeln!(
        md,
        "# Validation report: the seed paper through Parachute.fmu\n"
    )
    .unwrap();
    writeln!(md, "Generated by `cargo xtask report` from the packaged FMU (Co-Simulation, driven by the `fmi` crate's importer); `cargo xtask report --check` verifies that this committed copy is what the code produces. Do not edit by hand.\n").unwrap();
    writeln!(md, "The paper prints neither rho nor g. Used throughout: rho = {} kg/m3, g = {} m/s2, CD0 = the middle of Table 1's range, the canopy sized by Eq. 8 for a steady descent at V_s = {} m/s, steady when |V/V_t - 1| <= SF - 1 with SF = {}, and zero drag area at line stretch unless stated.\n", d.rho, d.g, d.V_s, d.SF).unwrap();

    writeln!(
        md,
        "The canopy values used (Table 1; D0 by Eq. 8 for m = 100 kg):\n"
    )
    .unwrap();
    writeln!(md, "| no. | canopy | CD0 range | CD0 used | n | beta | D0 at 100 kg [m] |\n|---:|---|---|---:|---:|---:|---:|").unwrap();
    for c in &CANOPIES {
        let p = Parachute::new(&Inputs { canopy: c.no, ..d }).map_err(|e| e.to_string())?;
        writeln!(
            md,
            "| {} | {} | {}-{} | {} | {} | {} | {:.3} |",
            c.no,
            c.name,
            c.CD0_min,
            c.CD0_max,
            c.CD0(),
            c.n,
            c.beta(),
            p.D0
        )
        .unwrap();
    }
    writeln!(md).unwrap();

    // --- Tables 2-6 -------------------------------------------------------------------------
    let rows = paper::rows();
    let mut results = Vec::new();
    let mut csv = String::from("table,canopy_no,canopy,x_steady_paper_m,x_steady_fmu_m,t_f_paper_s,t_f_fmu_s,a_max_paper_g,a_max_fmu_g,t_O_paper_s,t_O_fmu_s,t_O_over_t_f_paper,t_O_over_t_f_fmu,verdict\n");
    let (mut n_ok, mut n_out, mut n_fail) = (0, 0, 0);
    let mut progress = crate::progress::Progress::new("report: Tables 2-6", rows.len());
    for r in rows.iter() {
        progress.step(&r.name);
        let f = simulate(&import, &Case::paper(r.canopy, r.m, r.V0), 0.01, None)?;
        let v = paper::verdict(r, f.t_f, f.x_steady, f.a_max_g, f.t_O);
        if v.ok() {
            n_ok += 1;
        } else if v.failed() {
            n_fail += 1;
        } else {
            n_out += 1;
        }
        writeln!(
            csv,
            "{},{},{},{},{:.4},{},{:.5},{},{:.4},{},{:.5},{},{:.5},{v}",
            r.table,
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
            r.t_O_over_t_f,
            f.t_O / f.t_f
        )
        .unwrap();
        results.push((r.clone(), f, v));
    }
    drop(progress);
    std::fs::write(out.join("data/tables.csv"), &csv).map_err(|e| e.to_string())?;
    writeln!(md, "## Tables 2-6\n").unwrap();
    writeln!(md, "Every row of the paper's Tables 2-6 (80 rows, `data/tables.csv`), each run through the FMU at a communication step of 0.01 s until it reports the steady instant. Bounds: the filling time and the steady distance within {} %, the maximum acceleration within {} % (the paper prints 3-4 digits), t_O within {} s (printed with 2-3 digits). Summary: **{n_ok} rows within every bound, {n_out} rows where only a documented paper outlier differs, {n_fail} failing.**\n", 100.0 * paper::TOL_T_F, 100.0 * paper::TOL_A_MAX, paper::TOL_T_O).unwrap();
    writeln!(md, "Rows where the paper disagrees with itself (an accurate solution of its own model cannot match them):\n").unwrap();
    for dsc in &paper::DISCREPANCIES {
        writeln!(md, "- Table {}: {}.", dsc.table, dsc.why).unwrap();
    }
    writeln!(md).unwrap();
    for &(table, m, V0, _) in &TABLES {
        writeln!(md, "### Table {table}: m = {m} kg, V0 = {V0} m/s\n").unwrap();
        writeln!(md, "| canopy | x_steady paper [m] | FMU | dev % | t_f paper [s] | FMU | dev % | a_max paper [g] | FMU | dev % | t_O paper [s] | FMU | t_O/t_f paper | FMU | verdict |").unwrap();
        writeln!(
            md,
            "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---|"
        )
        .unwrap();
        for (r, f, v) in results.iter().filter(|x| x.0.table == table) {
            writeln!(md, "| {} | {} | {:.2} | {:+.2} | {} | {:.3} | {:+.2} | {} | {:.2} | {:+.2} | {} | {:.3} | {} | {:.3} | {v} |", r.name, r.x_steady, f.x_steady, pct(f.x_steady, r.x_steady), r.t_f, f.t_f, pct(f.t_f, r.t_f), r.a_max_g, f.a_max_g, pct(f.a_max_g, r.a_max_g), r.t_O, f.t_O, r.t_O_over_t_f, f.t_O / f.t_f).unwrap();
        }
        writeln!(md).unwrap();
    }
    let t6: Vec<f64> = results
        .iter()
        .filter(|x| x.0.table == 6)
        .map(|x| pct(x.1.x_steady, x.0.x_steady))
        .collect();
    let (lo, hi) = t6
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &x| {
            (a.min(x), b.max(x))
        });
    writeln!(md, "Evidence for Table 6: its filling times and accelerations agree with the FMU as well as those of Tables 2-5, yet the FMU's steady distance is {lo:+.2} % to {hi:+.2} % above every distance Table 6 prints. The steady distance follows from the same filling time through the same equation, so the printed distances are not consistent with the printed filling times. The tests assert this band.\n").unwrap();

    // --- Figures 2-7 ------------------------------------------------------------------------
    writeln!(md, "## Figures 2-7\n").unwrap();
    writeln!(md, "Velocity against time for the slotted and cross group (beta = 1, left) and the solid-textile group (beta = 2, right) at each (m, V0) case, from the FMU at a communication step of 0.005 s; Figure 3 is the acceleration for m = 100 kg, V0 = 100 m/s. Data in `data/fig*.csv`.\n").unwrap();
    let mut heavy_rise = Vec::new();
    let mut progress = crate::progress::Progress::new("report: Figures 2-7", TABLES.len());
    for &(table, m, V0, fig) in &TABLES {
        progress.step(&format!("Figure {fig}"));
        let t_end = results
            .iter()
            .filter(|x| x.0.table == table)
            .map(|x| x.1.t_steady)
            .fold(0.0, f64::max)
            * 1.15;
        let runs: Vec<(String, Run)> = CANOPIES
            .iter()
            .map(|c| {
                Ok((
                    format!("{}|{}", c.name, c.beta()),
                    simulate(&import, &Case::paper(c.no, m, V0), 0.005, Some(t_end))?,
                ))
            })
            .collect::<Result<_, String>>()?;
        let refs: Vec<(String, &Run)> = runs.iter().map(|(n, r)| (n.clone(), r)).collect();
        write_series_csv(&out.join(format!("data/fig{fig}.csv")), "V", &refs, 1)?;
        if fig == 2 {
            write_series_csv(&out.join("data/fig3.csv"), "a", &refs, 4)?;
        }
        for (name, r) in &runs {
            let (t_pk, V_pk) =
                r.series
                    .iter()
                    .fold((0.0, 0.0), |b, s| if s[1] > b.1 { (s[0], s[1]) } else { b });
            heavy_rise.push((
                table,
                m,
                V0,
                name.split('|').next().unwrap_or("").to_string(),
                V_pk - V0,
                t_pk,
            ));
        }
        writeln!(
            md,
            "![Figure {fig}: velocity, m = {m} kg, V0 = {V0} m/s](fig{fig}.png)\n"
        )
        .unwrap();
        if fig == 2 {
            writeln!(
                md,
                "![Figure 3: acceleration, m = 100 kg, V0 = 100 m/s](fig3.png)\n"
            )
            .unwrap();
        }
    }
    drop(progress);

    // --- the claims of section V ------------------------------------------------------------
    writeln!(md, "## The claims of section V, checked\n").unwrap();
    let group = |table: u32, beta: f64| -> Vec<&(paper::PaperRow, Run, paper::Verdict)> {
        results
            .iter()
            .filter(|x| x.0.table == table && canopy(x.0.canopy).beta() == beta)
            .collect()
    };
    writeln!(md, "| claim | check | result |\n|---|---|---|").unwrap();
    for &(table, ..) in &TABLES {
        for beta in [1.0, 2.0] {
            let g = group(table, beta);
            let xs: Vec<f64> = g.iter().map(|x| x.1.x_steady).collect();
            let tf: Vec<f64> = g.iter().map(|x| x.1.t_f).collect();
            writeln!(md, "| within each group, the order by steady distance is the order by filling time | Table {table}, beta = {beta} ({} canopies) | {} |", g.len(), if same_order(&xs, &tf) { "holds" } else { "**does not hold**" }).unwrap();
        }
    }
    let ratio_range = |ta: u32, tb: u32, f: &dyn Fn(&Run) -> f64| -> (f64, f64) {
        let mut lo = f64::INFINITY;
        let mut hi = f64::NEG_INFINITY;
        for a in results.iter().filter(|x| x.0.table == ta) {
            let b = results
                .iter()
                .find(|x| x.0.table == tb && x.0.canopy == a.0.canopy)
                .expect("same canopy");
            let q = f(&b.1) / f(&a.1);
            lo = lo.min(q);
            hi = hi.max(q);
        }
        (lo, hi)
    };
    let (lo, hi) = ratio_range(2, 3, &|r| r.t_f);
    writeln!(md, "| t_f2/t_f1 = sqrt(m2/m1) (Eq. 8) | Table 3 / Table 2: sqrt(1500/100) = {:.6} | {lo:.6} to {hi:.6} for all 16 canopies |", 15f64.sqrt()).unwrap();
    let (lo, hi) = ratio_range(2, 6, &|r| r.t_f);
    writeln!(md, "| t_f2/t_f1 = sqrt(m2/m1) (Eq. 8) | Table 6 / Table 2: sqrt(50/100) = {:.6} | {lo:.6} to {hi:.6} |", 0.5f64.sqrt()).unwrap();
    for (ta, tb, k) in [(2, 5, 1.52f64), (4, 5, 3.04), (4, 2, 2.0)] {
        let (lo, hi) = ratio_range(ta, tb, &|r| r.a_max_g);
        let (flo, fhi) = ratio_range(ta, tb, &|r| r.F_max);
        writeln!(md, "| the maximum acceleration grows as V0^2 | Table {tb} / Table {ta}: ({k})^2 = {:.3} | a_max ratio {lo:.3} to {hi:.3}; F_max ratio {flo:.3} to {fhi:.3}: roughly, not exactly (t_f = n·D0/V0 also shrinks as V0 grows) |", k * k).unwrap();
    }
    for &(table, ..) in &TABLES {
        let s1 = group(table, 1.0)
            .iter()
            .map(|x| x.1.t_O / x.1.t_f)
            .fold(f64::NEG_INFINITY, f64::max);
        let s2 = group(table, 2.0)
            .iter()
            .map(|x| x.1.t_O / x.1.t_f)
            .fold(f64::INFINITY, f64::min);
        writeln!(md, "| t_O/t_f is higher for solid textile than for slotted canopies | Table {table}: smallest beta = 2 value {s2:.3} vs largest beta = 1 value {s1:.3} | {} |", if s2 > s1 { "holds" } else { "**does not hold**" }).unwrap();
    }
    let mut falls = 0;
    for c in &CANOPIES {
        let q = |t: u32| {
            results
                .iter()
                .find(|x| x.0.table == t && x.0.canopy == c.no)
                .map(|x| x.1.t_O / x.1.t_f)
                .unwrap_or(f64::NAN)
        };
        if q(6) > q(2) && q(2) > q(3) {
            falls += 1;
        }
    }
    writeln!(md, "| t_O/t_f falls as the mass grows | t_O/t_f at 50 kg (Table 6) > 100 kg (Table 2) > 1500 kg (Table 3), V0 = 100 m/s | holds for {falls} of 16 canopies |").unwrap();
    let rise = |table: u32| -> (f64, f64) {
        heavy_rise
            .iter()
            .filter(|x| x.0 == table)
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), x| {
                (a.min(x.4), b.max(x.4))
            })
    };
    for (table, what) in [
        (3, "heavy payload (1500 kg, 100 m/s)"),
        (4, "low V0 (100 kg, 50 m/s)"),
        (2, "reference case (100 kg, 100 m/s)"),
        (5, "fast case (100 kg, 152 m/s)"),
    ] {
        let (lo, hi) = rise(table);
        writeln!(md, "| with a heavy payload or a low V0, the velocity rises at first | {what}: V_max - V0 over the 16 canopies | {lo:.2} to {hi:.2} m/s |").unwrap();
    }
    writeln!(md, "\nThe velocity rises at first in every case, because the drag area is zero at line stretch (dV/dt = g at t = 0); the rise is large only for the heavy payload and the low V0, as the paper says.\n").unwrap();

    // --- Eq. 10 with Table 7 ----------------------------------------------------------------
    writeln!(md, "## Eq. 10 with Table 7\n").unwrap();
    writeln!(md, "Eq. 10: t_O/t_f = alpha·R_m^gamma, gamma = 1/2 (beta = 1) or 1/3 (beta = 2), R_m = rho·(CDA)0^1.5/m, with alpha and the R_m threshold of Table 7, against the t_O/t_f the FMU gives for Tables 2 and 3.\n").unwrap();
    writeln!(md, "| canopy | alpha | R_m threshold | Table 2: R_m | Eq. 10 | FMU | Table 3: R_m | Eq. 10 | FMU |\n|---|---:|---:|---:|---:|---:|---:|---:|---:|").unwrap();
    let mut worst: f64 = 0.0;
    for (name, alpha, thr) in TABLE_7 {
        let c = CANOPIES
            .iter()
            .find(|c| c.name == name)
            .expect("Table 7 names Table 1 canopies");
        let gamma = if c.beta() == 1.0 { 0.5 } else { 1.0 / 3.0 };
        let mut cells = String::new();
        for t in [2, 3] {
            let f = &results
                .iter()
                .find(|x| x.0.table == t && x.0.canopy == c.no)
                .expect("row")
                .1;
            let eq10 = alpha * f.R_m.powf(gamma);
            worst = worst.max((eq10 / (f.t_O / f.t_f) - 1.0).abs());
            write!(
                cells,
                " {:.3} | {:.3} | {:.3} |",
                f.R_m,
                eq10,
                f.t_O / f.t_f
            )
            .unwrap();
        }
        writeln!(md, "| {name} | {alpha} | {thr} |{cells}").unwrap();
    }
    writeln!(md, "\nEq. 10 with Table 7's alpha and the paper's R_m does not reproduce the t_O/t_f column (worst disagreement {:.0} %); the t_O/t_f of the tables is a simulation result, and so it is treated here.\n", 100.0 * worst).unwrap();

    // --- section IV validation cases ----------------------------------------------------------
    writeln!(md, "## Section IV: the validation cases\n").unwrap();
    writeln!(md, "The paper compares with these only in figures (Figs. 8 and 9) and prints no numbers, so the runs below can be compared with its text only: Garrard's 11.5 m conical canopy, 158 kg, from 61 m/s to about 6.5 m/s; Strickland and Macha's 3 m ringslot, 13.6 kg, from 76.4 m/s to 8.5 m/s. The nominal diameter is given (use_D0), not sized by Eq. 8.\n").unwrap();
    // Strickland and Macha: vehicle and pilot-chute drag present from line stretch; the paper
    // gives no value, so one illustrative value is shown beside zero.
    let CDA_i_sm = 0.1;
    let cases = [
        (
            "Garrard",
            Case {
                canopy: 9,
                m: 158.0,
                V0: 61.0,
                D0: Some(11.5),
                CDA_i: 0.0,
            },
            6.5,
        ),
        (
            "Strickland and Macha, CDA_i = 0",
            Case {
                canopy: 4,
                m: 13.6,
                V0: 76.4,
                D0: Some(3.0),
                CDA_i: 0.0,
            },
            8.5,
        ),
        (
            "Strickland and Macha, CDA_i = 0.1 m2",
            Case {
                canopy: 4,
                m: 13.6,
                V0: 76.4,
                D0: Some(3.0),
                CDA_i: CDA_i_sm,
            },
            8.5,
        ),
    ];
    writeln!(md, "| case | t_f [s] | V_t [m/s] | paper's steady velocity [m/s] | F_max [N] | a_max [g] | t_O [s] | t_steady [s] | x_steady [m] |\n|---|---:|---:|---:|---:|---:|---:|---:|---:|").unwrap();
    let mut vruns = Vec::new();
    for (name, c, vs) in cases {
        let r = simulate(&import, &c, 0.002, Some(8.0))?;
        writeln!(
            md,
            "| {name} | {:.3} | {:.2} | {vs} | {:.0} | {:.2} | {:.3} | {:.3} | {:.2} |",
            r.t_f, r.V_t, r.F_max, r.a_max_g, r.t_O, r.t_steady, r.x_steady
        )
        .unwrap();
        vruns.push((name.to_string(), r));
    }
    let refs: Vec<(String, &Run)> = vruns.iter().map(|(n, r)| (n.clone(), r)).collect();
    write_series_csv(&out.join("data/validation.csv"), "V", &refs, 1)?;
    writeln!(md, "\nThe terminal velocities follow from CD0 = the middle of Table 1's range with the given diameters (Garrard's 6.5 m/s implies a larger CD0 or a smaller canopy; the paper also notes that Garrard neglected gravity). The drag area at line stretch (`CDA_i`, default 0) is the parameter issue 3 asks for: (CDA)(t) = CDA_i + ((CDA)0 - CDA_i)·(t/t_f)^beta. With it, the velocity falls from the first instant instead of rising, which is the early-stage difference the paper describes for Fig. 9. The value 0.1 m2 is illustrative; the paper does not give one.\n").unwrap();
    writeln!(
        md,
        "![Section IV validation cases: velocity against time](validation.png)\n"
    )
    .unwrap();

    // --- step-size independence ---------------------------------------------------------------
    writeln!(md, "## Step-size independence\n").unwrap();
    let p = Parachute::new(&d).map_err(|e| e.to_string())?;
    let reference = Reference::new(&p, 10.0);
    let ev = reference.events_until(10.0);
    let F_D_ref = |t: f64| reference.F_D(t);
    writeln!(md, "Table 2's first row (ribbon, 100 kg, 100 m/s) to t = 10 s, against the RK4 reference (src/reference/rk4.rs, error about 1e-13). For the FMU: the largest relative error of V, x and F_D over all communication points, and the errors of F_max, t_O and x_steady. For the paper's method (forward Euler at a fixed step, events read off the steps) the same quantities at its steps.\n").unwrap();
    writeln!(md, "| method | step [s] | max rel. error V | x | F_D | F_max | t_O (abs.) [s] | x_steady |\n|---|---:|---:|---:|---:|---:|---:|---:|").unwrap();
    let sci = |v: f64| {
        if v == 0.0 {
            "0".to_string()
        } else {
            format!("{v:.1e}")
        }
    };
    let mut step_csv =
        String::from("method,step_s,err_V,err_x,err_F_D,err_F_max,err_t_O,err_x_steady\n");
    for h in [1e-4, 1e-3, 1e-2, 0.1, 1.0] {
        let r = simulate(&import, &Case::paper(3, 100.0, 100.0), h, Some(10.0))?;
        let mut m = [0.0f64; 3];
        for s in &r.series[1..] {
            let y = reference.at(s[0]);
            m[0] = m[0].max((s[1] / y[0] - 1.0).abs());
            m[1] = m[1].max((s[2] / y[1] - 1.0).abs());
            m[2] = m[2].max((s[3] / F_D_ref(s[0]) - 1.0).abs());
        }
        let row = [
            m[0],
            m[1],
            m[2],
            (r.F_max / ev.F_max - 1.0).abs(),
            (r.t_O - ev.t_O).abs(),
            (r.x_steady / ev.x_steady - 1.0).abs(),
        ];
        writeln!(md, "| FMU | {h:e} | {} |", row.map(sci).join(" | ")).unwrap();
        writeln!(
            step_csv,
            "fmu,{h:e},{}",
            row.map(|v| format!("{v:e}")).join(",")
        )
        .unwrap();
    }
    for dt in [1e-2f64, 1e-3, 1e-4] {
        let n = (10.0 / dt).round() as u64;
        let (mut V, mut x) = (p.V0, 0.0);
        let mut m = [0.0f64; 3];
        // the paper's method, step by step, so its states can be compared at every step
        for k in 0..n {
            let t = k as f64 * dt;
            let cda = p.CDA(t);
            let a = p.g - 0.5 * p.rho * cda * V * V / p.m;
            x += dt * V;
            V += dt * a;
            let t1 = (k + 1) as f64 * dt;
            let y = reference.at(t1);
            m[0] = m[0].max((V / y[0] - 1.0).abs());
            m[1] = m[1].max((x / y[1] - 1.0).abs());
            m[2] = m[2].max((0.5 * p.rho * p.CDA(t1) * V * V / F_D_ref(t1) - 1.0).abs());
        }
        let e = fixed_step::run(&p, dt, 10.0, false).events;
        let row = [
            m[0],
            m[1],
            m[2],
            (e.F_max / ev.F_max - 1.0).abs(),
            (e.t_O - ev.t_O).abs(),
            (e.x_steady / ev.x_steady - 1.0).abs(),
        ];
        writeln!(
            md,
            "| paper's method (Euler) | {dt:e} | {} |",
            row.map(sci).join(" | ")
        )
        .unwrap();
        writeln!(
            step_csv,
            "euler,{dt:e},{}",
            row.map(|v| format!("{v:e}")).join(",")
        )
        .unwrap();
    }
    std::fs::write(out.join("data/step_size.csv"), step_csv).map_err(|e| e.to_string())?;
    writeln!(md, "\nThe FMU's outputs do not depend on the communication step: the filling phase is integrated once, on its own adaptive grid that ends exactly at t_f, outputs between its nodes come from a 5th-order step from the nearest node, the constant-drag phase is the closed form, and the peak and the steady instant are roots located by root-finding. The paper's method errs at first order in dt and, in addition, by reading the events at its steps; the paper's own check (\"the results coincided well\" at 0.01, 0.001 and 0.0001 s) compares only the printed digits.\n").unwrap();

    std::fs::write(out.join("README.md"), &md).map_err(|e| e.to_string())?;
    let py = crate::venv::python()?;
    sh(Command::new(&py).arg("xtask/report_figures.py").arg(&out))?;
    let docs = root().join("docs/validation");
    if check {
        compare(&out, &docs)?;
        println!("docs/validation/ matches what the code produces");
    } else {
        let _ = std::fs::remove_dir_all(&docs);
        copy_dir(&out, &docs)?;
        println!("wrote target/report/ and docs/validation/");
    }
    if n_fail > 0 {
        return Err(format!("{n_fail} rows of Tables 2-6 outside the bounds"));
    }
    Ok(())
}

fn copy_dir(from: &Path, to: &Path) -> Result<(), String> {
    std::fs::create_dir_all(to).map_err(|e| e.to_string())?;
    for entry in std::fs::read_dir(from).map_err(|e| e.to_string())? {
        let entry = entry.map_err(|e| e.to_string())?;
        let (src, dst) = (entry.path(), to.join(entry.file_name()));
        if src.is_dir() {
            copy_dir(&src, &dst)?;
        } else {
            std::fs::copy(&src, &dst).map_err(|e| e.to_string())?;
        }
    }
    Ok(())
}

/// Fails unless every file under `a` is byte-equal to the same file under `b` and back.
fn compare(a: &Path, b: &Path) -> Result<(), String> {
    fn list(root: &Path, dir: &Path, out: &mut Vec<std::path::PathBuf>) {
        if let Ok(rd) = std::fs::read_dir(dir) {
            for e in rd.flatten() {
                let p = e.path();
                if p.is_dir() {
                    list(root, &p, out);
                } else if let Ok(r) = p.strip_prefix(root) {
                    out.push(r.to_path_buf());
                }
            }
        }
    }
    let (mut fa, mut fb) = (Vec::new(), Vec::new());
    list(a, a, &mut fa);
    list(b, b, &mut fb);
    fa.sort();
    fb.sort();
    if fa != fb {
        return Err(format!(
            "docs/validation/ has files {fb:?}, the report has {fa:?}: run `cargo xtask report`"
        ));
    }
    for f in &fa {
        if std::fs::read(a.join(f)).ok() != std::fs::read(b.join(f)).ok() {
            return Err(format!("docs/validation/{} differs from what `cargo xtask report` produces: run it and commit", f.display()));
        }
    }
    Ok(())
}
