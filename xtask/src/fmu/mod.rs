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
use std::path::{Path, PathBuf};
use std::process::Command;
use zip::write::SimpleFileOptions;

mod variables;

/// One FMU the project builds: one per `modelDescription/<id>.xml` (`parachute::with_models!`),
/// each found by convention: its binary is the cdylib of `fmus/<snake id>/` (package
/// `<snake id>-fmu`, with `-` for `_`), its documentation the template
/// `xtask/src/fmu/<id>.html` and its cross-check ReadMe `xtask/src/fmu/<id>.readme.md`.
pub struct Product {
    /// The modelIdentifier: the FMU's and its binaries' file name.
    pub id: &'static str,
    /// The snake_case id: the module of its binding and the directory of its cdylib.
    pub snake: &'static str,
    /// Its complete FMI 2.0 modelDescription, which the generator assembles from its source
    /// XML and the blocks that includes.
    pub fmi2_xml: &'static str,
    /// Its FMI 3.0 modelDescription, which the generator writes from `fmi2_xml`.
    pub fmi3_xml: &'static str,
    /// What the FMI layer knows of it (generated from `xml`).
    pub description: &'static parachute::fmi::vars::Description,
    /// The template of documentation/index.html (see [`documentation`]).
    pub documentation: &'static str,
    /// The cross-check ReadMe's paragraphs on the model, its experiment and Model Exchange,
    /// separated by lines of `---`.
    #[cfg_attr(not(feature = "importer"), allow(dead_code))] // cross_check.rs reads it
    pub readme: &'static str,
}

macro_rules! products {
    ($(($id:ident, $binding:ident, $description:ident)),* $(,)?) => {
        /// Every FMU `cargo xtask fmu` writes, in file-name order of their XML.
        pub const PRODUCTS: &[Product] = &[$(Product {
            id: stringify!($id),
            snake: stringify!($binding),
            fmi2_xml: parachute::$description::XML,
            fmi3_xml: parachute::$description::FMI3_XML,
            description: &parachute::$description::DESCRIPTION,
            documentation: include_str!(concat!(stringify!($id), ".html")),
            readme: include_str!(concat!(stringify!($id), ".readme.md")),
        }),*];
    };
}
parachute::with_models!(products);

/// The product with modelIdentifier `id`.
pub fn product(id: &str) -> &'static Product {
    PRODUCTS
        .iter()
        .find(|p| p.id == id)
        .unwrap_or_else(|| panic!("no model {id} in modelDescription/"))
}

impl Product {
    /// The workspace package whose cdylib is the FMU's binary.
    pub fn package(&self) -> String {
        format!("{}-fmu", self.snake.replace('_', "-"))
    }

    /// That cdylib's file stem (`lib<stem>.so`, `<stem>.dll`).
    pub fn library(&self) -> String {
        format!("{}_fmu", self.snake)
    }

    /// The environment variable that names the packaged FMI 2.0 FMU for the Python tests
    /// (`PARACHUTE_FORCE_FMU`; with `3` appended, the FMI 3.0 one).
    #[cfg_attr(not(feature = "importer"), allow(dead_code))] // test.rs's Python stage
    pub fn env_var(&self) -> String {
        format!("{}_FMU", self.snake.to_uppercase())
    }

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
        crate::target_dir().join(format!("release/lib{}.so", self.library()))
    }
}

fn esc(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
}

/// The variables of causality `c`.
fn of_causality(table: &'static [VarInfo], c: Causality) -> Vec<&'static VarInfo> {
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

/// documentation/index.html: the product's template with the variable tables (from the XML
/// via the generated table) and Table 1 (from the physics crate) filled in.
pub fn documentation(p: &Product) -> String {
    let group = |c: Causality| variables::html_rows(&of_causality(p.description.variables, c));
    p.documentation
        .replace("{head}", variables::HTML_HEAD)
        .replace("{inputs}", &group(Causality::Input))
        .replace("{parameters}", &group(Causality::Parameter))
        .replace("{calculated}", &group(Causality::CalculatedParameter))
        .replace("{outputs}", &group(Causality::Output))
        .replace("{canopies}", &canopy_rows())
}

/// The Linux release library of Parachute.fmu.
pub fn linux_library() -> PathBuf {
    product("Parachute").linux_library()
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
        cmd.args(["--package", &p.package()]);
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
            let dll = dir.join(format!("{}.dll", p.library()));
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
    built().map(|(path, _)| path)
}

/// What [`build`] wrote: one line per FMU (its path, FMI version, interfaces, platforms).
pub fn written() -> Result<Vec<String>, String> {
    built().map(|(_, lines)| lines)
}

fn built() -> Result<(PathBuf, Vec<String>), String> {
    type Built = Result<(PathBuf, Vec<String>), String>;
    static BUILT: std::sync::OnceLock<Built> = std::sync::OnceLock::new();
    BUILT.get_or_init(build_and_package).clone()
}

fn build_and_package() -> Result<(PathBuf, Vec<String>), String> {
    let cargo = crate::cargo();
    eprintln!("[fmu 1/3] linux64 release build");
    build_packages(&cargo, None)?;
    eprintln!("[fmu 2/3] win64 release build ({WINDOWS_TARGET})");
    let dlls = build_windows(&cargo)?;
    eprintln!("[fmu 3/3] packaging");
    variables::write()?;
    let date = generation_date();
    let mut lines = Vec::new();
    for (k, p) in PRODUCTS.iter().enumerate() {
        let dll = dlls.as_ref().map(|d| &d[k][..]);
        lines.push(package(p, Fmi::V2, date.as_deref(), dll)?);
        lines.push(package(p, Fmi::V3, date.as_deref(), dll)?);
    }
    Ok((product("Parachute").path(), lines))
}

/// Builds every FMU a second time from the same sources (each binary linked again) and
/// checks that every package is the same, byte for byte, as the first build's: the same
/// sources and toolchain give the same FMU (no link timestamp, no build path, the zip's
/// fixed dates), so a regression suite may pin binaries. Names the entries that differ.
pub fn check_reproducible() -> Result<(), String> {
    build()?;
    let paths: Vec<PathBuf> = PRODUCTS
        .iter()
        .flat_map(|p| [p.path(), p.fmi3_path()])
        .collect();
    let read = |p: &PathBuf| std::fs::read(p).map_err(|e| format!("{}: {e}", p.display()));
    let first = paths.iter().map(read).collect::<Result<Vec<_>, _>>()?;
    // each FMU crate's source is touched (not changed): cargo compiles and links it again
    let fmus = root().join("fmus");
    for dir in std::fs::read_dir(&fmus)
        .map_err(|e| e.to_string())?
        .flatten()
    {
        let lib = dir.path().join("lib.rs");
        let f = std::fs::File::options().write(true).open(&lib);
        f.and_then(|f| f.set_modified(std::time::SystemTime::now()))
            .map_err(|e| format!("{}: {e}", lib.display()))?;
    }
    build_and_package()?;
    let differ: Vec<String> = paths
        .iter()
        .zip(&first)
        .filter_map(|(p, was)| {
            let now = read(p).ok()?;
            (now != *was).then(|| format!("{} ({})", p.display(), changed_entries(was, &now)))
        })
        .collect();
    if differ.is_empty() {
        eprintln!(
            "xtask: a second build gives the same {} FMUs, byte for byte",
            paths.len()
        );
        Ok(())
    } else {
        Err(format!(
            "a second build from the same sources differs: {}",
            differ.join("; ")
        ))
    }
}

/// The names of the entries whose contents differ between two zips.
fn changed_entries(a: &[u8], b: &[u8]) -> String {
    let crcs = |z: &[u8]| -> Vec<(String, u32)> {
        let Ok(mut zip) = zip::ZipArchive::new(std::io::Cursor::new(z)) else {
            return Vec::new();
        };
        (0..zip.len())
            .filter_map(|i| {
                zip.by_index(i)
                    .ok()
                    .map(|f| (f.name().to_string(), f.crc32()))
            })
            .collect()
    };
    let (a, b) = (crcs(a), crcs(b));
    let names: Vec<&str> = a
        .iter()
        .filter(|e| !b.contains(e))
        .map(|e| e.0.as_str())
        .collect();
    if names.is_empty() {
        "the archive itself".into()
    } else {
        names.join(", ")
    }
}

/// One line of what was written: the FMU's path, FMI version, interfaces and platforms.
fn listing(p: &Product, v: Fmi, out: &Path, platforms: &[&str]) -> String {
    let d = p.description;
    let interfaces = [
        (d.co_simulation, "Co-Simulation"),
        (d.model_exchange, "Model Exchange"),
    ];
    let interfaces: Vec<&str> = interfaces.iter().filter(|i| i.0).map(|i| i.1).collect();
    let version = match v {
        Fmi::V2 => "2.0",
        Fmi::V3 => "3.0",
    };
    format!(
        "wrote {}: FMI {version}, {}, {}",
        out.display(),
        interfaces.join(" + "),
        platforms.join(" + ")
    )
}

/// The FMI 3.0 package's documentation/index.html: the model's, with what FMI 3.0 changes
/// (fmi3.html) after its title.
fn fmi3_documentation(p: &Product) -> String {
    let fmi3 = include_str!("fmi3.html");
    let doc = documentation(p);
    match doc.find("</h1>") {
        Some(at) => format!("{}{fmi3}{}", &doc[..at + 5], &doc[at + 5..]),
        None => doc + fmi3,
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
/// Writes one FMU; returns its [`listing`] line.
fn package(p: &Product, v: Fmi, date: Option<&str>, dll: Option<&[u8]>) -> Result<String, String> {
    let lib = p.linux_library();
    let binary = std::fs::read(&lib).map_err(|e| format!("{}: {e}", lib.display()))?;
    let (src, out, [linux, windows]) = match v {
        Fmi::V2 => (p.fmi2_xml.to_string(), p.path(), ["linux64", "win64"]),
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
        Fmi::V2 => documentation(p),
        Fmi::V3 => fmi3_documentation(p),
    };
    let mut entries: Vec<(String, &[u8])> = vec![
        (SOURCE_HASH_ENTRY.into(), parachute::SOURCE_HASH.as_bytes()),
        ("modelDescription.xml".into(), &xml),
        (format!("binaries/{linux}/{}.so", p.id), &binary),
        ("documentation/index.html".into(), doc.as_bytes()),
    ];
    let mut platforms = vec![linux];
    if let Some(dll) = dll {
        entries.push((format!("binaries/{windows}/{}.dll", p.id), dll));
        platforms.push(windows);
    }
    for (name, data) in entries {
        zip.start_file(name, opts).map_err(|e| e.to_string())?;
        zip.write_all(data).map_err(|e| e.to_string())?;
    }
    zip.finish().map_err(|e| e.to_string())?;
    Ok(listing(p, v, &out, &platforms))
}
