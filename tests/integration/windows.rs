//! The Windows binary of the packaged FMU (binaries/win64/Parachute.dll, cross-built with
//! MinGW; issue 6):
//! - it exports exactly the 44 fmi2 and 75 fmi3 functions and imports only Windows system DLLs (it is
//!   linked statically: no libgcc_s, libwinpthread or libstdc++ DLL has to travel with it);
//! - under wine, a small C master (tests/windows/host.c, compiled here with MinGW) loads it
//!   with LoadLibrary and runs all 16 canopies, a refused parameter with fmi2Reset, and an FMU
//!   state round trip. Its values must equal the Linux binary's, run here in-process; then
//!   the same through its fmi3 functions, equal to its fmi2 rows bit for bit (the FMI 3.0
//!   FMU's binaries/x86_64-windows/Parachute.dll is the same file).
//!
//! Needs Debian's gcc-mingw-w64-x86-64 and wine64 (`.ci/run` installs them).

use crate::common::host::{api, Fmu};
use parachute::parachute_description::{vr, GUID};
use std::path::{Path, PathBuf};
use std::process::Command;

fn dll() -> Option<Vec<u8>> {
    crate::common::artifact::fmu_file("binaries/win64/Parachute.dll")
}

/// DLLs every Windows installation has (the Win32 API, the C runtime that ships with Windows,
/// and the API sets, which the loader maps to system DLLs).
fn is_system_dll(name: &str) -> bool {
    let n = name.to_ascii_lowercase();
    const SYSTEM: [&str; 10] = [
        "kernel32.dll",
        "ntdll.dll",
        "msvcrt.dll",
        "advapi32.dll",
        "userenv.dll",
        "ws2_32.dll",
        "bcrypt.dll",
        "bcryptprimitives.dll",
        "user32.dll",
        "shell32.dll",
    ];
    SYSTEM.contains(&n.as_str()) || n.starts_with("api-ms-win-")
}

#[test]
fn the_fmi3_fmus_binaries_are_the_fmi2_fmus() {
    use crate::common::artifact::{entry, packaged, packaged3};
    for id in ["Parachute", "ParachuteForce"] {
        let (Some(two), Some(three)) = (packaged(id), packaged3(id)) else {
            return;
        };
        for (a, b) in [("linux64", "x86_64-linux"), ("win64", "x86_64-windows")] {
            let ext = if a == "linux64" { "so" } else { "dll" };
            let (x, y) = (
                format!("binaries/{a}/{id}.{ext}"),
                format!("binaries/{b}/{id}.{ext}"),
            );
            assert!(
                entry(&two, &x) == entry(&three, &y),
                "{id}: {x} and {y} differ"
            );
        }
    }
}

#[test]
fn the_dll_exports_exactly_the_fmi2_and_fmi3_functions() {
    let Some(dll) = dll() else { return };
    crate::common::artifact::assert_exports_exactly_fmi2_and_fmi3(&dll);
}

#[test]
fn the_dll_imports_only_system_dlls() {
    let Some(dll) = dll() else { return };
    let libs = crate::common::artifact::imported_libraries(&dll);
    assert!(
        libs.iter().any(|l| l.eq_ignore_ascii_case("kernel32.dll")),
        "{libs:?}"
    );
    let foreign: Vec<&String> = libs.iter().filter(|l| !is_system_dll(l)).collect();
    assert!(
        foreign.is_empty(),
        "the DLL needs non-system DLLs {foreign:?} (all: {libs:?})"
    );
}

fn target_dir() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("target/windows-host")
}

/// wine's loader: `wine` where the wrapper is installed, else Debian's wine64 binary.
fn wine() -> PathBuf {
    for p in ["/usr/bin/wine", "/usr/bin/wine64", "/usr/lib/wine/wine64"] {
        if Path::new(p).exists() {
            return p.into();
        }
    }
    panic!("wine is not installed: apt-get install wine64 (see README)");
}

/// The Linux binary's values for the host's loop: canopy 1..16, 200 steps of 0.05 s.
fn linux_rows() -> Vec<(i32, usize, [f64; 6])> {
    let api = api("Parachute");
    let out = [vr::V, vr::x, vr::F_D, vr::F_max, vr::t_O, vr::x_steady];
    let mut rows = Vec::new();
    for canopy in 1..=16 {
        let mut f = Fmu::new(&api);
        f.set_integer(vr::canopy, canopy);
        f.initialize(None);
        for k in 0..200 {
            assert_eq!(f.do_step(k as f64 * 0.05, 0.05), 0);
            let mut v = [0.0; 6];
            assert_eq!(f.get_reals(&out, &mut v), 0);
            rows.push((canopy, k + 1, v));
        }
    }
    rows
}

#[test]
fn the_dll_runs_under_wine_and_equals_the_linux_binary() {
    // (fmi2 and fmi3 rows: the DLL is the binary of both FMUs)
    let dir = target_dir();
    std::fs::create_dir_all(&dir).unwrap();
    let dll_path = dir.join("Parachute.dll");
    let Some(dll) = dll() else { return };
    std::fs::write(&dll_path, dll).unwrap();
    let host = dir.join("host.exe");
    let src = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("tests/windows/host.c");
    let cc = Command::new("x86_64-w64-mingw32-gcc")
        .args(["-O2", "-Wall", "-Werror", "-static", "-o"])
        .arg(&host)
        .arg(&src)
        .status()
        .expect("x86_64-w64-mingw32-gcc runs (apt-get install gcc-mingw-w64-x86-64)");
    assert!(cc.success(), "compiling {}", src.display());
    // wine 8.0 lacks bcryptprimitives.dll, which Windows 10+ has and Rust's std imports
    // (tests/windows/bcryptprimitives.c says more); the stand-in lives only in this directory.
    let shim = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("tests/windows/bcryptprimitives.c");
    let cc = Command::new("x86_64-w64-mingw32-gcc")
        .args(["-O2", "-Wall", "-Werror", "-shared", "-o"])
        .arg(dir.join("bcryptprimitives.dll"))
        .arg(&shim)
        .arg("-ladvapi32")
        .status()
        .expect("x86_64-w64-mingw32-gcc runs");
    assert!(cc.success(), "compiling {}", shim.display());

    let vrs = [
        vr::canopy,
        vr::V,
        vr::x,
        vr::F_D,
        vr::F_max,
        vr::t_O,
        vr::x_steady,
    ];
    // LoadLibrary("Parachute.dll") finds it in the application's directory, as on Windows
    let out = Command::new(wine())
        .current_dir(&dir)
        .arg(&host)
        .arg("Parachute.dll")
        .arg(GUID)
        .args(vrs.iter().map(|v| v.to_string()))
        // a prefix of our own under target/, created on the first run (about 20 s)
        .env("WINEPREFIX", dir.join("wineprefix"))
        .env("WINEDEBUG", "-all")
        .env("WINEDLLOVERRIDES", "mscoree,mshtml=")
        .output()
        .expect("wine runs");
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert!(
        out.status.success(),
        "host.exe under wine failed: {}\nstdout tail: {}",
        String::from_utf8_lossy(&out.stderr),
        stdout.lines().rev().take(5).collect::<Vec<_>>().join("\n")
    );
    let lines: Vec<&str> = stdout.lines().map(str::trim_end).collect();
    assert_eq!(lines.first(), Some(&"version 2.0"));
    assert_eq!(lines.last(), Some(&"done"));
    assert!(
        lines
            .iter()
            .any(|l| l.starts_with("error ") && l.contains("canopy = 17")),
        "{:?}",
        lines.iter().rev().take(4).collect::<Vec<_>>()
    );
    assert!(lines.iter().any(|l| l.starts_with("state ok ")));
    // the same DLL through its fmi3 functions: the fmi2 rows' bits, and a refused canopy
    assert!(lines.contains(&"version3 3.0"));
    let rows3: Vec<&str> = lines
        .iter()
        .filter_map(|l| l.strip_prefix("row3 "))
        .collect();
    let rows2: Vec<&str> = lines
        .iter()
        .filter_map(|l| l.strip_prefix("row "))
        .collect();
    assert_eq!(rows3, rows2, "fmi3 and fmi2 rows of the same DLL differ");
    assert!(
        lines
            .iter()
            .any(|l| l.starts_with("error3 ") && l.contains("canopy = 17")),
        "{:?}",
        lines.iter().rev().take(4).collect::<Vec<_>>()
    );

    let win: Vec<(i32, usize, [f64; 6])> = lines
        .iter()
        .filter_map(|l| l.strip_prefix("row "))
        .map(|l| {
            let w: Vec<&str> = l.split(' ').collect();
            let mut v = [0.0; 6];
            for (j, s) in w[2..].iter().enumerate() {
                v[j] = s.parse().unwrap();
            }
            (w[0].parse().unwrap(), w[1].parse().unwrap(), v)
        })
        .collect();
    let linux = linux_rows();
    assert_eq!(win.len(), linux.len());
    let mut worst = 0.0f64;
    for ((c, k, w), (c2, k2, l)) in win.iter().zip(&linux) {
        assert_eq!((c, k), (c2, k2));
        for j in 0..6 {
            // Same Rust code, but the math library differs (MinGW's vs glibc's exp, log and
            // pow, each within an ulp or so). Measured: at most 7.8e-16 relative, a few ulps;
            // 1e-14 allows an order more and would still catch any real difference.
            let d = (w[j] - l[j]).abs() / l[j].abs().max(1e-300);
            worst = worst.max(if l[j] == 0.0 { w[j].abs() } else { d });
            assert!(
                (w[j] - l[j]).abs() <= 1e-14 * l[j].abs(),
                "canopy {c}, step {k}, output {j}: windows {} vs linux {}",
                w[j],
                l[j]
            );
        }
    }
    eprintln!("windows vs linux: worst relative difference {worst:e}");
}
