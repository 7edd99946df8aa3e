//! `cargo xtask mutants [--in-diff REV | --since REV | --file GLOB ... [--re REGEX]] [-j N]` (or `--ci`:
//! what CI runs, see [`ci`]; or `--no-run`:
//! docs/testing.md again from the record, after docs/mutants-equivalent.txt changed): mutation testing with cargo-mutants
//! (installed from the crates registry on first use) over the models' src/, the FMI layer's
//! and the physics crate's sources ([`MUTATED`]), and
//! docs/testing.md written from its outcomes: the score per module and every surviving mutant,
//! each either killed since or listed in docs/mutants-equivalent.txt with why it is
//! equivalent. `--in-diff REV` tests only the mutants of what changed since REV (what CI
//! runs); without it all of them (the full run; docs/testing.md says how long it took).
//! `--since REV` records an edit made after the record was taken at REV: the record and the
//! equivalents are carried through `git diff REV` (a mutant of an unchanged line keeps its
//! outcome under its new line number, one of a changed line is dropped), then the mutants of
//! the changed lines run and are recorded. An unchanged line's outcome is carried on the
//! assumption cargo-mutants' own `--in-diff` makes: that an edit elsewhere does not change
//! whether the suite catches it; a whole-file run re-checks that.
//!
//! The suite each mutant runs is the crate's unit tests and the integration binary, with the
//! two fuzzers shortened (PARACHUTE_FUZZ_SEQUENCES, PARACHUTE_STATE_FUZZ_CASES): a mutant
//! they catch at all they catch in the first thousand cases.

use crate::{root, run as sh};
use std::collections::BTreeMap;
use std::fmt::Write as _;
use std::process::Command;

/// The cargo-mutants release the project is measured with.
const VERSION: &str = "27";

/// The mutated packages and their sources: the models' crate, the FMI layer and the
/// physics crate. The validation crate (the test oracles) is not mutated: a mutant there is
/// a wrong reference, not a wrong FMU. Each mutant runs the tests of all three packages
/// (.cargo/mutants.toml), so a mutant of the layer or the physics meets the integration
/// tests of the FMUs too.
const MUTATED: [(&str, &str); 3] = [
    ("parachute", "src"),
    ("fmi-layer", "crates/fmi-layer/src"),
    ("parachute-physics", "crates/physics/src"),
];

/// cargo-mutants' `--package` arguments for [`MUTATED`].
fn package_args() -> Vec<&'static str> {
    MUTATED
        .iter()
        .flat_map(|(p, _)| ["--package", *p])
        .collect()
}

/// cargo-mutants' `--test-package` arguments: every mutant runs the tests of all of
/// [`MUTATED`]. Given on the command line because cargo-mutants 27 does not apply the
/// config's `test_package` to a run whose mutants are all in one package (a run of physics
/// mutants alone ran the physics crate's unit tests, not the FMUs' integration tests).
fn test_package_args() -> Vec<&'static str> {
    MUTATED
        .iter()
        .flat_map(|(p, _)| ["--test-package", *p])
        .collect()
}

fn installed() -> bool {
    Command::new(crate::cargo())
        .args(["mutants", "--version"])
        .output()
        .is_ok_and(|o| o.status.success())
}

/// Installs cargo-mutants from the crates registry unless it is there.
fn install() -> Result<(), String> {
    if installed() {
        return Ok(());
    }
    sh(Command::new(crate::cargo())
        .args(["install", "--locked", "cargo-mutants", "--version"])
        .arg(format!("^{VERSION}")))
}

/// Runs cargo-mutants with `args`; its outcomes land in target/mutants/mutants.out.
fn mutate(args: &[String]) -> Result<(), String> {
    install()?;
    let out = crate::target_dir().join("mutants");
    // a run with no mutant to test writes no lists: the last run's must not stand for it
    let _ = std::fs::remove_dir_all(out.join("mutants.out"));
    // nextest stops a mutant's run at its first failing test: most mutants end in a second
    let nextest = Command::new(crate::cargo())
        .args(["nextest", "--version"])
        .output()
        .is_ok_and(|o| o.status.success());
    let tool = if nextest { "nextest" } else { "cargo" };
    eprintln!("xtask: cargo mutants with --test-tool {tool}");
    let status = Command::new(crate::cargo())
        .arg("mutants")
        .args(package_args())
        .args(test_package_args())
        // the baseline runs only the mutated packages' tests, and the timeout it sets would
        // cut a mutant's run of all three short (a hang still counts as caught)
        .args(["--minimum-test-timeout", "120"])
        .args(["--no-shuffle", "--output"])
        .arg(&out)
        .arg(format!("--test-tool={tool}"))
        .args(args)
        .env("PARACHUTE_FUZZ_SEQUENCES", "2000")
        .env("PARACHUTE_STATE_FUZZ_CASES", "2000")
        // build.rs then skips hashing src/, which would rebuild the crate for every mutant
        .env("PARACHUTE_SOURCE_HASH", "mutant")
        .current_dir(root())
        .status()
        .map_err(|e| format!("cannot start cargo mutants: {e}"))?;
    // exit codes: 0 all caught, 2 some missed, 3 some timed out; 1 and 4 are usage or
    // baseline failures
    match status.code() {
        Some(0) | Some(2) | Some(3) => Ok(()),
        _ => Err(format!("cargo mutants failed ({status})")),
    }
}

/// (file, line, description) of every mutant with outcome `what` (caught, missed, timeout,
/// unviable), from cargo-mutants' plain-text lists.
fn listed(what: &str) -> Vec<String> {
    let path = crate::target_dir().join(format!("mutants/mutants.out/{what}.txt"));
    std::fs::read_to_string(path)
        .unwrap_or_default()
        .lines()
        .map(str::to_string)
        .collect()
}

/// The module (file) of a mutant line "crates/physics/src/params.rs:123:5: replace ...".
fn module(line: &str) -> String {
    line.split(':').next().unwrap_or("").to_string()
}

/// The surviving mutants shown equivalent: "file:line:column: description | reason" lines,
/// as cargo-mutants names them (a line moved by an edit must be recorded again). The last
/// " | " ends the mutant: a description may hold one ("replace | with ^"), a reason may not.
fn equivalents() -> Vec<(String, String)> {
    let text =
        std::fs::read_to_string(root().join("docs/mutants-equivalent.txt")).unwrap_or_default();
    text.lines()
        .filter(|l| !l.starts_with('#') && l.contains(" | "))
        .filter_map(|l| {
            l.rsplit_once(" | ")
                .map(|(m, why)| (m.trim().to_string(), why.trim().to_string()))
        })
        .collect()
}

/// A mutant's name as cargo-mutants lists it: "src/x.rs:12:5: replace f -> bool with true".
fn key(line: &str) -> String {
    line.trim().to_string()
}

/// The current outcome of every recorded mutant: docs/mutants-outcomes.txt, lines
/// `<outcome> <mutant>`. A run replaces the lines of the modules it tested, so runs over
/// different files add up; the record keeps outcomes, not the runs that produced them.
const OUTCOMES: &str = "docs/mutants-outcomes.txt";
const KINDS: [&str; 4] = ["caught", "missed", "timeout", "unviable"];

/// Merges the last run's outcomes into the record; returns the merged record.
fn merge(args: &[String]) -> Result<String, String> {
    let path = root().join(OUTCOMES);
    let old = std::fs::read_to_string(&path).unwrap_or_default();
    let mut fresh: Vec<String> = Vec::new();
    for kind in KINDS {
        fresh.extend(listed(kind).iter().map(|l| format!("{kind} {}", key(l))));
    }
    let tested: std::collections::BTreeSet<String> = fresh
        .iter()
        .map(|l| module(l.split_once(' ').map_or("", |x| x.1)))
        .collect();
    // a run of some mutants (--re) replaces their lines, and drops the tested modules'
    // lines of mutants the source no longer has (moved by an edit); a run of whole files
    // replaces the files' lines
    let some = args.iter().any(|a| a == "--re" || a == "--since");
    let mutants: std::collections::BTreeSet<&str> = fresh
        .iter()
        .filter_map(|l| l.split_once(' '))
        .map(|x| x.1)
        .collect();
    let current = if some {
        existing(&tested)?
    } else {
        Default::default()
    };
    let mut lines: Vec<String> = old
        .lines()
        .filter(|l| !l.starts_with('#') && !l.is_empty() && !l.starts_with("run "))
        .filter(|l| {
            let m = l.split_once(' ').map_or("", |x| x.1);
            if some {
                !mutants.contains(m) && (!tested.contains(&module(m)) || current.contains(m))
            } else {
                !tested.contains(&module(m))
            }
        })
        .map(str::to_string)
        .collect();
    lines.extend(fresh);
    lines.sort();
    // two runs of the same command (one waiting on the other's lock) leave one line
    lines.dedup();
    let text = format!(
        "# Generated by cargo xtask mutants: every recorded mutant's outcome. Do not edit by hand.\n{}\n",
        lines.join("\n")
    );
    std::fs::write(&path, &text).map_err(|e| format!("{}: {e}", path.display()))?;
    Ok(text)
}

/// Every mutant that cargo-mutants finds in `modules` as the source stands.
fn existing(
    modules: &std::collections::BTreeSet<String>,
) -> Result<std::collections::BTreeSet<String>, String> {
    let mut list = Command::new(crate::cargo());
    list.args(["mutants", "--list"])
        .args(package_args())
        .current_dir(root());
    for m in modules {
        list.args(["--file", m]);
    }
    let out = list
        .output()
        .map_err(|e| format!("cargo mutants --list: {e}"))?;
    if !out.status.success() {
        return Err(format!("cargo mutants --list failed ({})", out.status));
    }
    Ok(String::from_utf8_lossy(&out.stdout)
        .lines()
        .map(key)
        .collect())
}

/// The mutated sources: every .rs file under [`MUTATED`]'s folders.
fn sources() -> Vec<String> {
    fn walk(dir: &std::path::Path, out: &mut Vec<String>) {
        for e in std::fs::read_dir(dir).into_iter().flatten().flatten() {
            let p = e.path();
            if p.is_dir() {
                walk(&p, out);
            } else if p.extension().is_some_and(|x| x == "rs") {
                out.push(p.strip_prefix(root()).unwrap_or(&p).display().to_string());
            }
        }
    }
    let mut out = Vec::new();
    for (_, dir) in MUTATED {
        walk(&root().join(dir), &mut out);
    }
    let excluded = excluded_dirs();
    out.retain(|f| !excluded.iter().any(|d| f.starts_with(d)));
    out.sort();
    out
}

/// The folders .cargo/mutants.toml's `exclude_globs` leave out (each glob `<dir>/**`).
fn excluded_dirs() -> Vec<String> {
    let toml = std::fs::read_to_string(root().join(".cargo/mutants.toml")).unwrap_or_default();
    let Some(line) = toml.lines().find(|l| l.starts_with("exclude_globs")) else {
        return Vec::new();
    };
    line.split('"')
        .skip(1)
        .step_by(2)
        .filter_map(|g| g.strip_suffix("**"))
        .map(str::to_string)
        .collect()
}

/// The bytes a run's outcomes and their merge depend on: the sources, tests/ and the record. A run
/// refuses to merge if they changed while cargo-mutants ran (an edit, a stash), which would
/// record outcomes of one tree under the line numbers of another.
fn snapshot() -> Vec<u8> {
    fn walk(dir: &std::path::Path, out: &mut Vec<u8>) {
        let mut entries: Vec<_> = std::fs::read_dir(dir)
            .into_iter()
            .flatten()
            .flatten()
            .map(|e| e.path())
            .collect();
        entries.sort();
        for p in entries {
            if p.is_dir() {
                walk(&p, out);
            } else {
                out.extend(p.display().to_string().bytes());
                out.extend(std::fs::read(&p).unwrap_or_default());
            }
        }
    }
    let mut out = Vec::new();
    for d in [
        "src",
        "crates",
        "tests",
        "docs/mutants-outcomes.txt",
        "docs/mutants-equivalent.txt",
    ] {
        let p = root().join(d);
        if p.is_dir() {
            walk(&p, &mut out);
        } else {
            out.extend(std::fs::read(&p).unwrap_or_default());
        }
    }
    out
}

/// docs/testing.md from the merged record; fails if a missed mutant is not a listed
/// equivalent.
fn write_doc(args: &[String]) -> Result<(), String> {
    let record = match args.first().map(String::as_str) {
        // --no-run: only the page from the record as it stands
        Some("--record") => {
            std::fs::read_to_string(root().join(OUTCOMES)).map_err(|e| e.to_string())?
        }
        _ => merge(args)?,
    };
    let of = |kind: &str| -> Vec<String> {
        record
            .lines()
            .filter_map(|l| l.strip_prefix(kind).and_then(|r| r.strip_prefix(' ')))
            .map(str::to_string)
            .collect()
    };
    let (caught, missed, timeout, unviable) =
        (of("caught"), of("missed"), of("timeout"), of("unviable"));
    let equivalent = equivalents();
    let is_equivalent = |l: &String| equivalent.iter().any(|(k, _)| *k == key(l));
    // caught, missed (not equivalent), equivalent, timed out, unviable
    let mut per: BTreeMap<String, [usize; 5]> = BTreeMap::new();
    for l in &caught {
        per.entry(module(l)).or_default()[0] += 1;
    }
    for l in &missed {
        per.entry(module(l)).or_default()[if is_equivalent(l) { 2 } else { 1 }] += 1;
    }
    for (k, list) in [(3, &timeout), (4, &unviable)] {
        for l in list.iter() {
            per.entry(module(l)).or_default()[k] += 1;
        }
    }
    // every mutant the source has now: how much of each module the record covers
    let now = existing(&sources().into_iter().collect())?;
    let mut total: BTreeMap<String, usize> = BTreeMap::new();
    for k in &now {
        *total.entry(module(k)).or_default() += 1;
    }
    let mut md = String::from("# Testing: the mutation score\n\nGenerated by `cargo xtask mutants` (cargo-mutants over src/, crates/fmi-layer/src/ and crates/physics/src/; see xtask/src/mutants.rs) from docs/mutants-outcomes.txt, the current outcome of every recorded mutant. Do not edit by hand.\n\n");
    writeln!(md, "| module | recorded | caught | missed | equivalent | timed out | unviable | score |\n|---|---:|---:|---:|---:|---:|---:|---:|").unwrap();
    let mut unrecorded = 0;
    for (m, [c, mi, eq, t, u]) in &per {
        // a module whose every mutant is equivalent or unviable has no score to give
        let score = match c + mi + t {
            0 => "–".to_string(),
            n => format!("{:.1} %", 100.0 * (c + t) as f64 / n as f64),
        };
        let of = total.get(m).copied().unwrap_or(0);
        unrecorded += of.saturating_sub(c + mi + eq + t + u);
        writeln!(
            md,
            "| {m} | {} of {of} | {c} | {mi} | {eq} | {t} | {u} | {score} |",
            c + mi + eq + t + u,
        )
        .unwrap();
    }
    writeln!(md, "\nScore: caught and timed-out mutants (a hang counts as caught) over all but the equivalent and unviable ones (those do not compile); – where none is left.\n\n## Surviving mutants\n").unwrap();
    let mut unexplained = Vec::new();
    for l in &missed {
        match equivalent.iter().find(|(k, _)| *k == key(l)) {
            Some((_, why)) => writeln!(md, "- `{}`: equivalent: {why}", key(l)).unwrap(),
            None => {
                writeln!(md, "- `{}`: **not killed, not shown equivalent**", key(l)).unwrap();
                unexplained.push(key(l));
            }
        }
    }
    if missed.is_empty() {
        writeln!(md, "None.").unwrap();
    }
    let (mut missing, mut none) = (Vec::new(), Vec::new());
    for f in sources().into_iter().filter(|f| !per.contains_key(f)) {
        match total.get(&f) {
            Some(n) => {
                unrecorded += n;
                missing.push(format!("`{f}` ({n})"));
            }
            None => none.push(format!("`{f}`")),
        }
    }
    let where_ = if missing.is_empty() {
        "no other module".to_string()
    } else {
        missing.join(", ")
    };
    let summary = if unrecorded == 0 {
        format!(
            "None: every one of the {} mutants that the sources have now is recorded.",
            now.len()
        )
    } else {
        format!("{unrecorded} of the {} mutants that the sources have now: the rest of the partly recorded modules above, and {where_}.", now.len())
    };
    writeln!(md, "\n## Not recorded yet\n\n{summary} `cargo xtask mutants --file FILE` records a module; with no arguments it runs the whole of src/, crates/fmi-layer/src/ and crates/physics/src/ (the validation crate, the test oracles, is not mutated).\n\nNo mutants at all (declarations only): {}.", none.join(", ")).unwrap();
    std::fs::write(root().join("docs/testing.md"), md).map_err(|e| e.to_string())?;
    if unexplained.is_empty() {
        Ok(())
    } else {
        Err(format!(
            "{} surviving mutants are neither killed nor listed as equivalent:\n{}",
            unexplained.len(),
            unexplained.join("\n")
        ))
    }
}

/// `git diff REV` of the mutated sources with `context` lines around each change. Renames
/// are followed (`-M`): a file moved between the mutated folders shows only its changed
/// lines, under its new path, which is what cargo-mutants' `--in-diff` and the record's
/// carry read (the record names mutants by their new paths).
fn git_diff(rev: &str, context: &str) -> Result<String, String> {
    let out = Command::new("git")
        .args(["diff", "-M", context, rev, "--"])
        .args(MUTATED.map(|(_, dir)| dir))
        .current_dir(root())
        .output()
        .map_err(|e| format!("git diff: {e}"))?;
    if !out.status.success() {
        return Err(format!("git diff {rev} failed"));
    }
    Ok(String::from_utf8_lossy(&out.stdout).into_owned())
}

/// `--in-diff REV` and `--since REV` become cargo-mutants' `--in-diff FILE` with
/// `git diff REV` of the mutated sources.
fn diff_args(args: &[String]) -> Result<Vec<String>, String> {
    let Some(i) = args.iter().position(|a| a == "--in-diff" || a == "--since") else {
        return Ok(args.to_vec());
    };
    let rev = args
        .get(i + 1)
        .ok_or("--in-diff and --since need a revision")?;
    let dir = crate::target_dir().join("mutants");
    std::fs::create_dir_all(&dir).map_err(|e| e.to_string())?;
    let file = dir.join("change.diff");
    std::fs::write(&file, git_diff(rev, "-U3")?).map_err(|e| e.to_string())?;
    let mut v = args.to_vec();
    v[i] = "--in-diff".into();
    v[i + 1] = file.display().to_string();
    Ok(v)
}

/// The hunks of a `git diff -U0`, per file by its old path: its new path (another if the
/// diff renames it) and its hunks (old start, old length, new start, new length).
type Hunks = BTreeMap<String, (String, Vec<[u32; 4]>)>;

fn hunks(diff: &str) -> Hunks {
    let mut out = Hunks::new();
    let mut old = String::new();
    // "-a,b" or "-a" (length 1)
    let range = |r: &str| -> Option<[u32; 2]> {
        let (a, b) = r.split_once(',').unwrap_or((r, "1"));
        Some([a.parse().ok()?, b.parse().ok()?])
    };
    for l in diff.lines() {
        // "--- /dev/null" (a new file) and "+++ /dev/null" (a deleted one) keep that name
        let path = |f: &str, side: &str| f.strip_prefix(side).unwrap_or(f).to_string();
        if let Some(f) = l.strip_prefix("--- ").or(l.strip_prefix("rename from ")) {
            old = path(f, "a/");
        } else if let Some(f) = l.strip_prefix("+++ ").or(l.strip_prefix("rename to ")) {
            out.entry(old.clone()).or_default().0 = path(f, "b/");
        } else if let Some(h) = l.strip_prefix("@@ -") {
            let mut parts = h.split(' ');
            let was = parts.next().and_then(range);
            let now = parts
                .next()
                .and_then(|r| r.strip_prefix('+'))
                .and_then(range);
            if let (Some([a, b]), Some([c, d])) = (was, now) {
                out.entry(old.clone()).or_default().1.push([a, b, c, d]);
            }
        }
    }
    out
}

/// Where old line `line` is after the change `hunks` (in order): None if it changed.
fn carry_line(hunks: &[[u32; 4]], line: u32) -> Option<u32> {
    let mut new = line;
    for &[a, b, c, d] in hunks {
        if b > 0 && (a..a + b).contains(&line) {
            return None;
        }
        // the first old and new lines after the hunk (a length of 0 names the line before)
        let old_end = if b > 0 { a + b } else { a + 1 };
        let new_end = if d > 0 { c + d } else { c + 1 };
        if line >= old_end {
            new = line + new_end - old_end;
        }
    }
    Some(new)
}

/// A record or equivalents line carried through the change: its mutant "file:line:col:"
/// renumbered, or None if that line changed. Lines naming no mutant stay as they are.
fn carry(hunks: &Hunks, l: &str) -> Option<String> {
    let at = MUTATED
        .iter()
        .filter_map(|(_, dir)| l.find(&format!("{dir}/")))
        .min()
        .unwrap_or(l.len());
    let (head, rest) = l.split_at(at);
    let mut it = rest.splitn(3, ':');
    let (Some(file), Some(line), Some(tail)) = (it.next(), it.next(), it.next()) else {
        return Some(l.to_string());
    };
    let (Some((new, h)), Ok(n)) = (hunks.get(file), line.parse::<u32>()) else {
        return Some(l.to_string());
    };
    carry_line(h, n).map(|n| format!("{head}{new}:{n}:{tail}"))
}

/// `--since REV`: the record and the equivalents carried from REV to the working tree: each
/// line renumbered through the diff, or, where the diff removed its line, carried to where the
/// code moved as it was ([`moves`]). Returns the mutants carried by a move, which the run then
/// leaves out (the diff shows their lines as new).
fn carry_record(rev: &str) -> Result<Vec<String>, String> {
    let h = hunks(&git_diff(rev, "-U0")?);
    let files = [OUTCOMES, "docs/mutants-equivalent.txt"];
    let mut texts = Vec::new();
    let mut dropped = Vec::new();
    for f in files {
        let text = std::fs::read_to_string(root().join(f)).map_err(|e| format!("{f}: {e}"))?;
        for l in text.lines().filter(|l| carry(&h, l).is_none()) {
            dropped.push(mutant_of(l).to_string());
        }
        texts.push(text);
    }
    let moved = moves(rev, &dropped)?;
    for (f, text) in files.iter().zip(texts) {
        let kept: Vec<String> = text
            .lines()
            .filter_map(|l| match carry(&h, l) {
                Some(l) => Some(l),
                None => moved
                    .get(mutant_of(l))
                    .map(|new| l.replacen(mutant_of(l), new, 1)),
            })
            .collect();
        std::fs::write(root().join(f), kept.join("\n") + "\n").map_err(|e| format!("{f}: {e}"))?;
    }
    Ok(moved.into_values().collect())
}

/// The mutant a record line (`caught <mutant>`) or an equivalents line (`<mutant> | why`)
/// names.
fn mutant_of(line: &str) -> &str {
    let m = line.rsplit_once(" | ").map_or(line, |(m, _)| m);
    match m.split_once(' ') {
        Some((kind, rest)) if KINDS.contains(&kind) => rest,
        _ => m,
    }
}

/// "file:line:col: description" -> (file, line, col, description).
fn parts(mutant: &str) -> Option<(&str, usize, &str, &str)> {
    let mut it = mutant.splitn(4, ':');
    let (file, line, col, desc) = (it.next()?, it.next()?, it.next()?, it.next()?);
    Some((file, line.parse().ok()?, col, desc))
}

/// Mutants the change moved as they were (a function from one file to another): each of
/// `dropped` (mutants of REV whose line the diff removed) matched to the working tree's
/// mutant with the same description and column, on a line of the same text, not matched
/// already. Old name -> new name.
fn moves(rev: &str, dropped: &[String]) -> Result<BTreeMap<String, String>, String> {
    let mut old_files: BTreeMap<String, Vec<String>> = BTreeMap::new();
    let mut new_files: BTreeMap<String, Vec<String>> = BTreeMap::new();
    let line_of =
        |files: &mut BTreeMap<String, Vec<String>>, at: Option<&str>, file: &str, n: usize| {
            let lines = files.entry(file.to_string()).or_insert_with(|| {
                let text = match at {
                    Some(rev) => Command::new("git")
                        .args(["show", &format!("{rev}:{file}")])
                        .current_dir(root())
                        .output()
                        .map(|o| String::from_utf8_lossy(&o.stdout).into_owned())
                        .unwrap_or_default(),
                    None => std::fs::read_to_string(root().join(file)).unwrap_or_default(),
                };
                text.lines().map(|l| l.trim().to_string()).collect()
            });
            lines.get(n.wrapping_sub(1)).cloned().unwrap_or_default()
        };
    let mut candidates: BTreeMap<(String, String, String), Vec<String>> = BTreeMap::new();
    for m in existing(&Default::default())? {
        if let Some((file, n, col, desc)) = parts(&m) {
            let text = line_of(&mut new_files, None, file, n);
            candidates
                .entry((desc.into(), col.into(), text))
                .or_default()
                .push(m.clone());
        }
    }
    let mut out = BTreeMap::new();
    for m in dropped {
        let Some((file, n, col, desc)) = parts(m) else {
            continue;
        };
        let text = line_of(&mut old_files, Some(rev), file, n);
        if let Some(new) = candidates.get_mut(&(desc.into(), col.into(), text)) {
            if !new.is_empty() {
                out.insert(m.clone(), new.remove(0));
            }
        }
    }
    Ok(out)
}

/// `^name$` as a regular expression (cargo-mutants' `--exclude-re`).
fn exact(name: &str) -> String {
    let mut re = String::from("^");
    for c in name.chars() {
        if "\\.+*?()|[]{}^$".contains(c) {
            re.push('\\');
        }
        re.push(c);
    }
    re + "$"
}

/// At most this many mutants in CI's run: about 10 s each at -j 2 on the CI machine, after a
/// 90 s baseline build.
const CI_MUTANTS: usize = 30;

/// What `cargo xtask test` runs: the mutants of the last change to the sources (the newest
/// commit that changed them, against its parent), the record of the newest code, which must hold
/// again: no mutant survives that is not listed as equivalent. A change with more than
/// [`CI_MUTANTS`] mutants runs its first shard of that size (cargo-mutants' `--shard`).
/// `cargo xtask mutants --ci` runs the same.
pub fn ci() -> Result<(), String> {
    let git = |args: &[&str]| {
        Command::new("git")
            .args(args)
            .current_dir(root())
            .output()
            .ok()
            .filter(|o| o.status.success())
            .map(|o| String::from_utf8_lossy(&o.stdout).trim().to_string())
    };
    let mut log = vec!["log", "-1", "--format=%H", "--"];
    log.extend(MUTATED.map(|(_, dir)| dir));
    let last = git(&log).unwrap_or_default();
    let Some(parent) = git(&["rev-parse", "--verify", "--quiet", &format!("{last}~1")]) else {
        // a shallow clone: no previous commit to diff against
        eprintln!(
            "xtask: no parent of the last change to the sources here (a shallow clone?): no mutants"
        );
        return Ok(());
    };
    let mut args = vec!["--in-diff".to_string(), parent, "-j".into(), "2".into()];
    install()?;
    let listed = Command::new(crate::cargo())
        .args(["mutants", "--list"])
        .args(package_args())
        .args(diff_args(&args)?.iter().take(2))
        .current_dir(root())
        .output()
        .map_err(|e| format!("cargo mutants --list: {e}"))?;
    let n = String::from_utf8_lossy(&listed.stdout).lines().count();
    let shards = n.div_ceil(CI_MUTANTS);
    eprintln!("xtask: the last change to the sources ({last:.10}) has {n} mutants");
    if n == 0 {
        return Ok(());
    }
    if shards > 1 {
        eprintln!("xtask: running the first of {shards} shards");
        args.extend(["--shard".into(), format!("0/{shards}")]);
    }
    run(&args)
}

pub fn run(args: &[String]) -> Result<(), String> {
    let started = std::time::Instant::now();
    if args.iter().any(|a| a == "--ci") {
        return ci();
    }
    if args.iter().any(|a| a == "--no-run") {
        // docs/testing.md from the record as it stands (after editing the equivalents)
        return write_doc(&["--record".into()]);
    }
    let mut mutate_args = diff_args(args)?;
    if let Some(i) = args.iter().position(|a| a == "--since") {
        let moved = carry_record(args.get(i + 1).ok_or("--since needs a revision")?)?;
        eprintln!(
            "xtask: {} recorded mutants moved with their code",
            moved.len()
        );
        for m in moved {
            mutate_args.extend(["--exclude-re".into(), exact(&m)]);
        }
    }
    let before = snapshot();
    mutate(&mutate_args)?;
    if snapshot() != before {
        return Err("the sources, tests/ or the record changed while cargo-mutants ran: nothing is recorded (run again on an unchanged tree)".into());
    }
    if args.iter().any(|a| a == "--in-diff") {
        // a partial run: only the verdict, no rewrite of the full run's record
        let missed: Vec<String> = listed("missed").iter().map(|l| key(l)).collect();
        let equivalent = equivalents();
        let bad: Vec<&String> = missed
            .iter()
            .filter(|m| !equivalent.iter().any(|(k, _)| k == *m))
            .collect();
        return if bad.is_empty() {
            eprintln!(
                "xtask: mutants of the change: {} caught, {} missed (all listed equivalent)",
                listed("caught").len(),
                missed.len()
            );
            Ok(())
        } else {
            Err(format!(
                "mutants of the change that the suite misses:\n{}",
                bad.iter()
                    .map(|b| b.as_str())
                    .collect::<Vec<_>>()
                    .join("\n")
            ))
        };
    }
    let minutes = started.elapsed().as_secs_f64() / 60.0;
    eprintln!("xtask: mutants ran {minutes:.1} min");
    write_doc(args)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_line_is_carried_past_insertions_deletions_and_changes() {
        // old 3 replaced by two lines; after old 6, one line inserted; old 9-10 deleted
        let diff =
            "--- a/src/a.rs\n+++ b/src/a.rs\n@@ -3 +3,2 @@\n@@ -6,0 +8 @@\n@@ -9,2 +10,0 @@\n";
        let h = hunks(diff);
        let a = &h["src/a.rs"].1;
        let moved: Vec<Option<u32>> = (1..=12).map(|l| carry_line(a, l)).collect();
        let want = [1, 2, 0, 5, 6, 7, 9, 10, 0, 0, 11, 12].map(|l| (l > 0).then_some(l));
        assert_eq!(moved, want);
        let kept = |l: &str| carry(&h, l);
        assert_eq!(
            kept("caught src/a.rs:7:5: replace f -> bool with true").as_deref(),
            Some("caught src/a.rs:9:5: replace f -> bool with true")
        );
        assert_eq!(kept("missed src/a.rs:3:9: replace + with -"), None);
        // another file (one under crates/ whose path ends like the changed one's too) and a
        // comment are kept as they are
        for l in [
            "caught src/b.rs:3:1: x",
            "caught crates/physics/src/a.rs:7:5: x",
            "# src/a.rs:3",
        ] {
            assert_eq!(kept(l).as_deref(), Some(l));
        }
    }

    #[test]
    fn a_mutant_name_is_read_off_either_file_and_matched_exactly() {
        let m = "src/a.rs:3:9: replace + with - in f";
        for l in [
            format!("caught {m}"),
            format!("{m} | why | not"),
            m.to_string(),
        ] {
            assert_eq!(
                mutant_of(&l),
                if l.contains("| not") {
                    "src/a.rs:3:9: replace + with - in f | why"
                } else {
                    m
                }
            );
        }
        assert_eq!(
            parts(m),
            Some(("src/a.rs", 3, "9", " replace + with - in f"))
        );
        assert_eq!(exact("a.rs:1: x + (y)"), r"^a\.rs:1: x \+ \(y\)$");
    }

    #[test]
    fn a_line_follows_its_file_when_the_diff_renames_it() {
        // renamed with a change (old 2 replaced by two lines), and renamed as it is
        let diff = "diff --git a/src/a.rs b/src/c.rs\nrename from src/a.rs\nrename to src/c.rs\n\
                    --- a/src/a.rs\n+++ b/src/c.rs\n@@ -2 +2,2 @@\n\
                    diff --git a/src/b.rs b/src/d.rs\nsimilarity index 100%\n\
                    rename from src/b.rs\nrename to src/d.rs\n";
        let h = hunks(diff);
        let kept = |l: &str| carry(&h, l);
        assert_eq!(
            kept("caught src/a.rs:5:1: x").as_deref(),
            Some("caught src/c.rs:6:1: x")
        );
        assert_eq!(kept("caught src/a.rs:2:1: x"), None);
        assert_eq!(
            kept("caught src/b.rs:5:1: x").as_deref(),
            Some("caught src/d.rs:5:1: x")
        );
    }
}
