//! The section on ParachuteDescent: one whole descent, the reference descent of its
//! documentation (its start values), through the FMU, against the independent fixed-step
//! RK4 reference (crates/validation) at the step where it meets the FMU's accuracy, measured
//! in the same run.

use super::{fmt_ns, timed, Harness};
use fmu_test_host::host::{Api, Fmu};
use parachute::parachute_descent_description::{block_vr, vr, GUID};
use parachute_validation::reference::descent::{self as reference, Canopy, Design, Stage, Trigger};
use std::fmt::Write as _;
use std::hint::black_box;

/// The FMU's start values as the reference writes a design.
fn design() -> Design {
    let stage = |ratio, time| Stage {
        ratio,
        time,
        n: None,
        beta: None,
        Cx: 1.0,
        t_x: 0.0,
    };
    let canopy = |no, D0, reef, Cx, t_x| Canopy {
        no,
        D0,
        rho_s: 1.225,
        V_s: 7.0,
        CDA_i: 0.0,
        reef,
        Cx,
        t_x,
    };
    Design {
        m: 500.0,
        g: 9.80665,
        CDA_v: 0.5,
        h0: 3000.0,
        v0: [80.0, 0.0, -10.0],
        us76: Some((0.0, 0.0)),
        rho: 1.225,
        wind: vec![
            [0.0, 3.0, 0.0],
            [500.0, 8.0, 2.0],
            [1500.0, 12.0, 4.0],
            [3000.0, 15.0, 6.0],
        ],
        drogue: Some((canopy(2, Some(2.5), Vec::new(), 1.0, 0.0), 1.0, true)),
        main: canopy(5, None, vec![stage(0.1, 3.0), stage(0.3, 6.0)], 1.1, 0.5),
        trigger: Trigger::Below(1500.0),
        lag: 1.0,
    }
}

/// One descent through the FMU: instantiate, initialize (the descent is computed), one
/// step to the touchdown, the touchdown and the main's stage peaks read, free.
fn fmu_descent(api: &Api) -> [f64; 4] {
    let m = block_vr::main_canopy;
    let mut f = Fmu::new(api);
    f.initialize(None);
    f.do_step(0.0, 1e3);
    let mut out = [0.0; 4];
    f.get_reals(&[vr::t_td, m.F_max_1, m.F_max_2, m.F_max_3], &mut out);
    out
}

/// The section, written into `md`; the FMU per descent over the reference per descent.
pub fn section(h: &mut Harness, md: &mut String, lib: &str) -> f64 {
    // SAFETY: loading the FMU's own shared library runs no initialisers beyond Rust's std.
    let library = unsafe { libloading::Library::new(lib) }
        .unwrap_or_else(|e| panic!("cannot load {lib}: {e} (run `cargo xtask fmu` first)"));
    let api = Api::load_model(&library, GUID);
    let d = design();
    let rk4 = |dt: f64| reference::descent(&d, dt);
    let fmu = h.measure("ParachuteDescent, one descent", || {
        timed(|| {
            black_box(fmu_descent(&api));
            1
        })
    });
    let base = h.measure("reference RK4 at 1e-3 s, one descent", || {
        timed(|| {
            black_box(rk4(1e-3));
            1
        })
    });
    let (got, r1, r2) = (fmu_descent(&api), rk4(1e-3), rk4(2e-3));
    let rel = |a: f64, b: f64| ((a - b) / b).abs();
    let peak = |r: &reference::Result, k: usize| r.canopy[1].peaks[k].0;
    let err = |r: &reference::Result| {
        (0..3).fold(rel(got[0], r.t_td), |e, k| {
            e.max(rel(got[1 + k], peak(r, k)))
        })
    };
    writeln!(md, "### ParachuteDescent: one whole descent\n").unwrap();
    writeln!(md, "The reference descent (the FMU's start values: 500 kg from 3000 m, a drogue, a main in two reefed stages with over-inflation, US76, four wind levels; {:.1} s to touchdown). FMU: instantiate, initialize (the whole descent computed, every event located), one doStep to the touchdown, GetReal of t_td and the main's three stage peaks, free. Baseline: the independent reference (crates/validation/src/reference/descent.rs), RK4 at a fixed step of 1e-3 s with every event a step's end.\n", got[0]).unwrap();
    writeln!(
        md,
        "| | per descent | FMU / baseline | largest difference from the FMU (t_td, stage peaks) |"
    )
    .unwrap();
    writeln!(md, "|---|---:|---:|---:|").unwrap();
    writeln!(
        md,
        "| ParachuteDescent.fmu | {} | 1 | |",
        fmt_ns(fmu.median)
    )
    .unwrap();
    writeln!(
        md,
        "| reference RK4, 1e-3 s | {} | {:.3} | {:.1e} |",
        fmt_ns(base.median),
        fmu.median / base.median,
        err(&r1)
    )
    .unwrap();
    writeln!(md, "| reference RK4, 2e-3 s | | | {:.1e} |\n", err(&r2)).unwrap();
    writeln!(md, "RocketPy runs in Python, outside this harness: examples/rocketpy_descent.py flies the same descent in it and prints its Flight's time.\n").unwrap();
    fmu.median / base.median
}
