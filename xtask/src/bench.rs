//! `cargo xtask bench [--quick]`: the performance harness (benches/perf.rs) on the packaged
//! FMU's binary, fmpy's end-to-end picture (benches/fmpy_share.py), the dispersion tool's
//! descents a second (benches/dispersion_bench.py), the work-precision plot, and
//! docs/performance.md assembled from what this run measured. `--quick` is a short smoke
//! run into target/bench-quick that leaves docs/ alone.

use crate::{fmu, root, run as sh};
use std::process::Command;

fn read(p: &std::path::Path) -> Result<String, String> {
    std::fs::read_to_string(p).map_err(|e| format!("{}: {e}", p.display()))
}

/// A one-line description of this machine: CPU model, cores, OS.
fn machine() -> String {
    let cpu = std::fs::read_to_string("/proc/cpuinfo")
        .ok()
        .and_then(|c| {
            c.lines()
                .find(|l| l.starts_with("model name"))
                .and_then(|l| l.split(':').nth(1))
                .map(|s| s.trim().to_string())
        })
        .unwrap_or_else(|| "unknown CPU".into());
    let cores = std::thread::available_parallelism().map_or(0, |n| n.get());
    let os = std::fs::read_to_string("/etc/os-release")
        .ok()
        .and_then(|c| {
            c.lines().find(|l| l.starts_with("PRETTY_NAME=")).map(|l| {
                l.trim_start_matches("PRETTY_NAME=")
                    .trim_matches('"')
                    .to_string()
            })
        })
        .unwrap_or_default();
    format!("{cpu}, {cores} cores available, {os}")
}

pub fn run(quick: bool) -> Result<(), String> {
    let fmu_file = fmu::build()?;
    let lib = crate::fmu::linux_library();
    let out = root().join(if quick {
        "target/bench-quick"
    } else {
        "target/bench"
    });
    std::fs::create_dir_all(&out).map_err(|e| e.to_string())?;
    let cargo = crate::cargo();
    let mut bench = Command::new(&cargo);
    bench
        .args(["bench", "--bench", "perf", "--", "--out"])
        .arg(&out)
        .arg("--lib")
        .arg(&lib)
        .arg("--force-lib")
        .arg(crate::fmu::product("ParachuteForce").linux_library())
        .arg("--descent-lib")
        .arg(crate::fmu::product("ParachuteDescent").linux_library());
    if quick {
        bench.arg("--quick");
    }
    sh(&mut bench)?;
    let py = crate::venv::python()?;
    let summary = read(&out.join("summary.json"))?;
    let mut share = Command::new(&py);
    share
        .arg("benches/fmpy_share.py")
        .arg(&fmu_file)
        .arg(out.join("summary.json"))
        .arg(out.join("fmpy.md"));
    if quick {
        share.arg("--quick");
    }
    sh(&mut share)?;
    // the dispersion tool end to end, beside fmpy's and RocketPy's loops (the examples' venv)
    let mut dispersion = Command::new(crate::examples::python()?);
    dispersion
        .arg("benches/dispersion_bench.py")
        .arg(out.join("dispersion.md"));
    if quick {
        dispersion.arg("--quick");
    }
    sh(&mut dispersion)?;
    sh(Command::new(&py)
        .arg("benches/plot_work_precision.py")
        .arg(out.join("work_precision.csv"))
        .arg(out.join("work_precision.png")))?;
    let doc = format!(
        "{}\n## Machine\n\n{}\n\n## Results of this run\n\n{}\n{}\n{}\n## Work-precision plot\n\n![error against cost](performance/work_precision.png)\n\n{}",
        read(&root().join("benches/performance-head.md"))?,
        machine(),
        read(&out.join("tables.md"))?,
        read(&out.join("fmpy.md"))?,
        read(&out.join("dispersion.md"))?,
        read(&root().join("benches/performance-tail.md"))?,
    );
    std::fs::write(out.join("performance.md"), &doc).map_err(|e| e.to_string())?;
    if !quick {
        let docs = root().join("docs");
        std::fs::create_dir_all(docs.join("performance")).map_err(|e| e.to_string())?;
        std::fs::write(docs.join("performance.md"), &doc).map_err(|e| e.to_string())?;
        std::fs::copy(
            out.join("work_precision.png"),
            docs.join("performance/work_precision.png"),
        )
        .map_err(|e| e.to_string())?;
        println!("wrote docs/performance.md");
    }
    println!("summary: {}", summary.trim());
    Ok(())
}
