//! `cargo xtask fmu`: release builds for Linux and (cross-built with MinGW) Windows, then
//! target/fmu/Parachute.fmu and target/fmu/ParachuteForce.fmu, each with its
//! modelDescription.xml, `binaries/linux64/<id>.so`, `binaries/win64/<id>.dll` and
//! documentation/index.html; and their FMI 3.0 twins, target/fmu/3.0/Parachute.fmu and
//! target/fmu/3.0/ParachuteForce.fmu (binaries/x86_64-linux, binaries/x86_64-windows, the
//! modelDescription build.rs writes from the FMI 2.0 one; the same binaries).

use crate::{root, run};
use parachute::fmi::vars::{Causality, VarInfo};
use parachute::physics::{CanopyClass, CANOPIES};
use std::io::Write;
use std::path::PathBuf;
use std::process::Command;
use zip::write::SimpleFileOptions;

/// One FMU the project builds.
pub struct Product {
    /// The modelIdentifier: the FMU's and its binaries' file name.
    pub id: &'static str,
    /// The workspace package whose cdylib is the FMU's binary.
    pub package: &'static str,
    /// That cdylib's file stem (`lib<stem>.so`, `<stem>.dll`).
    pub library: &'static str,
    /// Its modelDescription, from the workspace root.
    pub xml: &'static str,
    /// Its FMI 3.0 modelDescription, which build.rs writes from `xml`.
    pub fmi3_xml: &'static str,
    /// What the FMI layer knows of it (generated from `xml`).
    pub description: &'static parachute::fmi::vars::Description,
    /// documentation/index.html.
    pub documentation: fn() -> String,
}

/// Parachute.fmu: the paper's payload and canopy.
pub const PARACHUTE: Product = Product {
    id: parachute::model_description::MODEL_IDENTIFIER,
    package: "parachute-fmu",
    library: "parachute_fmu",
    xml: "modelDescription/modelDescription.xml",
    fmi3_xml: parachute::model_description::FMI3_XML,
    description: &parachute::model_description::DESCRIPTION,
    documentation,
};

/// ParachuteForce.fmu: the canopy as a force element.
pub const FORCE: Product = Product {
    id: parachute::force_description::MODEL_IDENTIFIER,
    package: "parachute-force-fmu",
    library: "parachute_force_fmu",
    xml: "modelDescription/ParachuteForce.xml",
    fmi3_xml: parachute::force_description::FMI3_XML,
    description: &parachute::force_description::DESCRIPTION,
    documentation: force_documentation,
};

/// Every FMU `cargo xtask fmu` writes.
pub const PRODUCTS: [&Product; 2] = [&PARACHUTE, &FORCE];

impl Product {
    /// Path of the packaged FMI 2.0 FMU.
    pub fn path(&self) -> PathBuf {
        crate::target_dir()
            .join("fmu")
            .join(format!("{}.fmu", self.id))
    }

    /// Path of the packaged FMI 3.0 FMU: the same file name in target/fmu/3.0/, as the
    /// Modelica Reference-FMUs lay out their FMI versions.
    pub fn fmi3_path(&self) -> PathBuf {
        crate::target_dir()
            .join("fmu/3.0")
            .join(format!("{}.fmu", self.id))
    }

    /// The Linux release library.
    pub fn linux_library(&self) -> PathBuf {
        crate::target_dir().join(format!("release/lib{}.so", self.library))
    }
}

fn esc(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
}

fn rows(vars: &[&VarInfo]) -> String {
    vars.iter()
        .map(|v| {
            format!(
                "<tr><td><code>{}</code></td><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>\n",
                esc(v.name),
                esc(v.unit),
                esc(v.start),
                v.vr,
                esc(v.description)
            )
        })
        .collect()
}

/// The header row of a variable table.
const HEAD: &str =
    "<tr><th>name</th><th>unit</th><th>start</th><th>value reference</th><th>description</th></tr>";

/// The variables of causality `c`.
fn variables(table: &'static [VarInfo], c: Causality) -> Vec<&'static VarInfo> {
    table.iter().filter(|v| v.causality == c).collect()
}

/// Table 1 as table rows, from the physics core.
fn canopy_rows() -> String {
    CANOPIES
        .iter()
        .map(|c| {
            format!(
                "<tr><td>{}</td><td>{}</td><td>{}</td><td>{:.2}-{:.2}</td><td>{:.3}</td><td>{}</td><td>{}</td></tr>\n",
                c.no,
                esc(c.name),
                match c.class {
                    CanopyClass::Slotted => "slotted",
                    CanopyClass::SolidTextile => "solid textile",
                },
                c.CD0_min,
                c.CD0_max,
                c.CD0(),
                c.n,
                c.beta()
            )
        })
        .collect()
}

/// ParachuteForce's documentation/index.html: its template (ParachuteForce.html) with the
/// variable tables (from the XML via the generated table) and Table 1 filled in.
pub fn force_documentation() -> String {
    let group = |c: Causality| rows(&variables(&parachute::force_description::VARIABLES, c));
    include_str!("ParachuteForce.html")
        .replace("{head}", HEAD)
        .replace("{inputs}", &group(Causality::Input))
        .replace("{parameters}", &group(Causality::Parameter))
        .replace("{calculated}", &group(Causality::CalculatedParameter))
        .replace("{outputs}", &group(Causality::Output))
        .replace("{canopies}", &canopy_rows())
}

/// documentation/index.html: the model, its equations, the variables (from the XML via the
/// generated table), the canopy table (from the physics core) and the limits.
pub fn documentation() -> String {
    let group = |c: Causality| variables(&parachute::model_description::VARIABLES, c);
    let canopies = canopy_rows();
    let head = HEAD;
    format!(
        r#"<!DOCTYPE html>
<html lang="en"><head><meta charset="utf-8"><title>Parachute FMU</title>
<style>body{{font-family:sans-serif;max-width:60em;margin:auto}}table{{border-collapse:collapse}}td,th{{border:1px solid #aaa;padding:2px 6px}}</style>
</head><body>
<h1>Parachute: inflation and descent of a recovery parachute</h1>
<p>An FMI 2.0 FMU (Co-Simulation and Model Exchange) of the model of F. Mohaghegh and M. R. Jahannama,
<em>Decisive Roll of Filling Time on Classification of Parachute Types</em>. A payload of mass m
reaches line stretch at velocity V0 (t = 0 is the experiment's start time); the canopy fills
during the filling time t_f, then descends with its full drag area.</p>
<p>Co-Simulation: the FMU integrates itself with exact events, for any step size. Model
Exchange: states V and x, a time event at t_f, event indicators dF_D/dt (opening-shock peak)
and the steady criterion. Both: analytic directional derivatives; CS: output derivatives up to
order 2.</p>
<h2>Equations</h2>
<ul>
<li>Filling time (Eq. 2): t_f = n·D0/V0</li>
<li>Drag area (Eq. 3): (CDA)(t) = (CDA)_i + ((CDA)0 − (CDA)_i)·(t/t_f)^β for t &lt; t_f, (CDA)0 afterwards; (CDA)0 = CD0·π·D0²/4; the paper has (CDA)_i = 0</li>
<li>Drag (Eq. 4): F_D = ½·ρ·(CDA)(t)·V²</li>
<li>Motion (Eqs. 5-7): m·dV/dt = m·g − F_D, dx/dt = V, V(0) = V0, x(0) = 0</li>
<li>Sizing (Eq. 8): D0 = sqrt(8·m·g/(π·ρ·CD0·V_s²)), unless <code>use_D0</code> gives D0 directly</li>
<li>Steady (the paper's SF): the first t ≥ t_f with |V/V_t − 1| ≤ SF − 1, with V_t = sqrt(2·m·g/(ρ·(CDA)0))</li>
</ul>
<h2>Numerics</h2>
<p>The filling phase is integrated once, at initialization, by an adaptive Dormand–Prince 5(4)
method at relative tolerance 1e-12 (or the tolerance given to fmi2SetupExperiment), ending
exactly at t_f. After t_f the exact closed form (coth/tanh, with the matching logarithms for x)
is used. The opening shock (maximum of F_D) is located by root-finding on dF_D/dt = 0, and the
steady instant by inverting the closed form. Outputs therefore do not depend on the
communication step size.</p>
<h2>Canopies (Table 1)</h2>
<p>The <code>canopy</code> parameter is an Enumeration with Table 1's numbers. CD0 defaults to the
middle of the range; <code>use_CD0</code>, <code>use_n</code> and <code>use_beta</code> override a
canopy's values (for example β = 0.5 reefed, β = 6 after Doherr).</p>
<p>Importers that do not show Enumerations (Ecos, for example) pick the canopy with the plain
Integer parameter <code>canopy_no</code> (value reference 101): 0, its start value, means "use
<code>canopy</code>", and 1-16 overrides it. It has its own value reference rather than being an
alias of <code>canopy</code>, because FMI 2.0 allows at most one settable variable in an alias set.</p>
<h2>Platforms</h2>
<p>binaries/linux64 (x86-64 Linux, glibc) and binaries/win64 (x86-64 Windows 10 or later,
statically linked: it needs no MinGW or Visual C++ runtime DLL). Both binaries give the same
results to within a few units in the last place.</p>
<table><tr><th>no.</th><th>type</th><th>class</th><th>CD0 range</th><th>CD0 used</th><th>n</th><th>β</th></tr>
{canopies}</table>
<h2>Parameters</h2><table>{head}{}</table>
<h2>Calculated parameters</h2><table>{head}{}</table>
<h2>Outputs</h2><table>{head}{}</table>
<h2>Limits</h2>
<ul>
<li>Vertical descent only, constant air density and gravity, no added mass, no over-inflation, no wake recontact: the paper's model.</li>
<li>Eq. 2 is stated for 46 ≤ V0 ≤ 152 m/s and R_m ≤ 10; the FMU computes outside that range but the model's validity is the user's judgement.</li>
<li>Parameters are fixed: they can be set before initialization only. The FMU has no inputs.</li>
<li>Model Exchange: the importer's solver integrates V and x; its accuracy is the solver's. Co-Simulation is exact to about 1e-12 for any step.</li>
<li>Every physical parameter must be finite and &gt; 0 (SF &gt; 1, CDA_i ≥ 0 and ≤ (CDA)0); bad values get fmi2Error with a message.</li>
</ul>
</body></html>
"#,
        rows(&group(Causality::Parameter)),
        rows(&group(Causality::CalculatedParameter)),
        rows(&group(Causality::Output)),
    )
}

/// The Linux release library of Parachute.fmu.
pub fn linux_library() -> PathBuf {
    PARACHUTE.linux_library()
}

/// The FMU entry that names the sources its binaries were built from
/// (`parachute::SOURCE_HASH`); the tests refuse an FMU whose entry differs from theirs.
pub const SOURCE_HASH_ENTRY: &str = "resources/source-hash";

/// The Rust target of the Windows binaries (linker and static CRT: .cargo/config.toml).
pub const WINDOWS_TARGET: &str = "x86_64-pc-windows-gnu";

/// What adds the Windows binary, for messages.
const WINDOWS_SETUP: &str = "rustup target add x86_64-pc-windows-gnu && apt-get install --no-install-recommends gcc-mingw-w64-x86-64";

/// Whether the FMU must carry the Windows binary: PARACHUTE_REQUIRE_WIN64 is set (by CI
/// and `cargo xtask test`) or `cargo xtask fmu --require-win64` was given; otherwise a
/// machine without the cross toolchain packages linux64 only and says so.
pub fn win64_required() -> bool {
    std::env::var_os("PARACHUTE_REQUIRE_WIN64").is_some()
}

/// What is missing for the Windows binary, if anything.
fn windows_missing() -> Option<&'static str> {
    let installed = Command::new("rustup")
        .args(["target", "list", "--installed"])
        .output()
        .map(|o| String::from_utf8_lossy(&o.stdout).contains(WINDOWS_TARGET))
        .unwrap_or(true); // no rustup: let cargo report what is missing
    if !installed {
        return Some("the Rust target x86_64-pc-windows-gnu");
    }
    let linker = Command::new("x86_64-w64-mingw32-gcc")
        .arg("--version")
        .output();
    if linker.is_err() {
        return Some("MinGW's linker (gcc-mingw-w64-x86-64)");
    }
    None
}

/// `cargo build --release` of every product's package, for `target` if given.
fn build_packages(cargo: &str, target: Option<&str>) -> Result<(), String> {
    let mut cmd = Command::new(cargo);
    cmd.args(["build", "--release"]);
    for p in PRODUCTS {
        cmd.args(["--package", p.package]);
    }
    if let Some(t) = target {
        cmd.args(["--target", t]);
    }
    run(&mut cmd)
}

/// Builds the Windows DLLs (in PRODUCTS order), or None (with one line saying how to add
/// them) where the cross toolchain is missing and win64 is not required.
fn build_windows(cargo: &str) -> Result<Option<Vec<Vec<u8>>>, String> {
    if let Some(what) = windows_missing() {
        if win64_required() {
            return Err(format!("the Windows binary needs {what}: {WINDOWS_SETUP}"));
        }
        eprintln!(
            "xtask: packaging linux64 only ({what} is missing); to add win64: {WINDOWS_SETUP}"
        );
        return Ok(None);
    }
    build_packages(cargo, Some(WINDOWS_TARGET))?;
    let dir = crate::target_dir().join(format!("{WINDOWS_TARGET}/release"));
    PRODUCTS
        .iter()
        .map(|p| {
            let dll = dir.join(format!("{}.dll", p.library));
            std::fs::read(&dll).map_err(|e| format!("{}: {e}", dll.display()))
        })
        .collect::<Result<Vec<_>, _>>()
        .map(Some)
}

/// The FMU's generationDateAndTime (xs:dateTime, UTC): SOURCE_DATE_EPOCH if set, else the
/// commit date of HEAD, so the same commit packages the same bytes. None outside a git tree.
fn generation_date() -> Option<String> {
    let out = match std::env::var("SOURCE_DATE_EPOCH") {
        Ok(epoch) => Command::new("date")
            .args(["-u", "-d", &format!("@{epoch}"), "+%Y-%m-%dT%H:%M:%SZ"])
            .output(),
        Err(_) => Command::new("git")
            .args([
                "log",
                "-1",
                "--format=%cd",
                "--date=format-local:%Y-%m-%dT%H:%M:%SZ",
            ])
            .env("TZ", "UTC")
            .current_dir(root())
            .output(),
    }
    .ok()?;
    let date = String::from_utf8(out.stdout).ok()?.trim().to_string();
    (out.status.success() && date.len() == 20).then_some(date)
}

/// The packaged modelDescription.xml: the source file with generationDateAndTime added after
/// generationTool (the one attribute that belongs to the build, not to the source).
pub fn packaged_xml(src: &str, date: Option<&str>) -> Result<String, String> {
    let Some(date) = date else {
        return Ok(src.to_string());
    };
    let key = "generationTool=\"";
    let at = src
        .find(key)
        .ok_or("modelDescription.xml has no generationTool")?;
    let end = at
        + key.len()
        + src[at + key.len()..]
            .find('"')
            .ok_or("bad generationTool")?
        + 1;
    Ok(format!(
        "{}\n  generationDateAndTime=\"{date}\"{}",
        &src[..end],
        &src[end..]
    ))
}

/// Builds and packages every FMU (once per xtask run: the demo, report, bench and test
/// tasks all ask for it); returns the path of Parachute.fmu.
pub fn build() -> Result<PathBuf, String> {
    static BUILT: std::sync::OnceLock<Result<PathBuf, String>> = std::sync::OnceLock::new();
    BUILT.get_or_init(build_and_package).clone()
}

fn build_and_package() -> Result<PathBuf, String> {
    let cargo = crate::cargo();
    eprintln!("[fmu 1/3] linux64 release build");
    build_packages(&cargo, None)?;
    eprintln!("[fmu 2/3] win64 release build ({WINDOWS_TARGET})");
    let dlls = build_windows(&cargo)?;
    eprintln!("[fmu 3/3] packaging");
    let date = generation_date();
    for (k, p) in PRODUCTS.iter().enumerate() {
        let dll = dlls.as_ref().map(|d| &d[k][..]);
        package(p, Fmi::V2, date.as_deref(), dll)?;
        package(p, Fmi::V3, date.as_deref(), dll)?;
    }
    Ok(PARACHUTE.path())
}

/// The FMI 3.0 package's documentation/index.html: the model's, with what FMI 3.0 changes
/// (fmi3.html) after its title, and the model's array variables.
fn fmi3_documentation(p: &Product) -> String {
    let d = p.description;
    let name = |vr: &u32| {
        d.variables
            .iter()
            .find(|v| v.vr == *vr)
            .map_or("?", |v| v.name)
    };
    let arrays: String = d
        .arrays
        .iter()
        .map(|a| {
            let elements: Vec<&str> = a.elements.iter().map(name).collect();
            format!(
                "<li>The input array <code>{}</code> (dimension {}) is {}: setting either sets the same input.</li>\n",
                a.name,
                elements.len(),
                elements.join(", ")
            )
        })
        .collect();
    let fmi3 = include_str!("fmi3.html").replace("{arrays}", &arrays);
    let doc = (p.documentation)();
    match doc.find("</h1>") {
        Some(at) => format!("{}{fmi3}{}", &doc[..at + 5], &doc[at + 5..]),
        None => doc + &fmi3,
    }
}

/// The FMI version of a package: its modelDescription, file and binary directories.
#[derive(Clone, Copy)]
enum Fmi {
    V2,
    V3,
}

/// Writes one product's FMU of one FMI version (one binary serves both: it exports the
/// fmi2 and the fmi3 functions).
fn package(p: &Product, v: Fmi, date: Option<&str>, dll: Option<&[u8]>) -> Result<(), String> {
    let lib = p.linux_library();
    let binary = std::fs::read(&lib).map_err(|e| format!("{}: {e}", lib.display()))?;
    let (src, out, [linux, windows]) = match v {
        Fmi::V2 => {
            let xml_path = root().join(p.xml);
            let src = std::fs::read_to_string(&xml_path)
                .map_err(|e| format!("{}: {e}", xml_path.display()))?;
            (src, p.path(), ["linux64", "win64"])
        }
        Fmi::V3 => (
            p.fmi3_xml.to_string(),
            p.fmi3_path(),
            ["x86_64-linux", "x86_64-windows"],
        ),
    };
    let xml = packaged_xml(&src, date)?.into_bytes();
    std::fs::create_dir_all(out.parent().unwrap()).map_err(|e| e.to_string())?;
    let file = std::fs::File::create(&out).map_err(|e| format!("{}: {e}", out.display()))?;
    let mut zip = zip::ZipWriter::new(file);
    let opts = SimpleFileOptions::default().compression_method(zip::CompressionMethod::Deflated);
    let doc = match v {
        Fmi::V2 => (p.documentation)(),
        Fmi::V3 => fmi3_documentation(p),
    };
    let mut entries: Vec<(String, &[u8])> = vec![
        (SOURCE_HASH_ENTRY.into(), parachute::SOURCE_HASH.as_bytes()),
        ("modelDescription.xml".into(), &xml),
        (format!("binaries/{linux}/{}.so", p.id), &binary),
        ("documentation/index.html".into(), doc.as_bytes()),
    ];
    if let Some(dll) = dll {
        entries.push((format!("binaries/{windows}/{}.dll", p.id), dll));
    }
    for (name, data) in entries {
        zip.start_file(name, opts).map_err(|e| e.to_string())?;
        zip.write_all(data).map_err(|e| e.to_string())?;
    }
    zip.finish().map_err(|e| e.to_string())?;
    Ok(())
}
