//! `cargo xtask mutants [--file GLOB ...] [--in-diff REV] [-j N]` (or `--ci`, what CI runs:
//! see [`ci`]; or `--doc`, docs/testing.md again after docs/mutants-equivalent.txt changed):
//! mutation testing with cargo-mutants (installed from the crates registry on
//! first use) over the models' src/, the FMI layer's and the physics crate's sources
//! ([`MUTATED`]). cargo-mutants' own lists of the run stay in target/mutants/mutants.out.
//!
//! The repository keeps the evidence, not the log: docs/testing.md has each module's score
//! with the commit it was measured at, and every surviving mutant with the reason it is
//! equivalent, from docs/mutants-equivalent.txt. A run over whole modules (no `--in-diff`;
//! all of them without `--file`) replaces those modules' rows; a run of a change's mutants
//! (`--in-diff REV`, and CI's) gives only its verdict. Either fails if a mutant survives
//! that docs/mutants-equivalent.txt does not explain: its lines name a mutant by file,
//! function and mutation text (`src/x.rs: replace > with >= in f | why`), not by line and
//! column, so an edit elsewhere in the file does not move it.
//!
//! The suite each mutant runs is the crate's unit tests and the integration binary, with the
//! two fuzzers shortened (PARACHUTE_FUZZ_SEQUENCES, PARACHUTE_STATE_FUZZ_CASES): a mutant
//! they catch at all they catch in the first thousand cases.

use crate::{root, run as sh};
use std::collections::BTreeMap;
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

/// The surviving mutants shown equivalent: "file: description | reason" lines (see the
/// module's documentation). The last " | " ends the mutant: a description may hold one
/// ("replace | with ^"), a reason may not.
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

/// The key of a mutant as cargo-mutants lists it ("src/x.rs:12:5: replace f -> bool with
/// true"): its file and description, without line and column ("src/x.rs: replace f -> bool
/// with true").
fn key(line: &str) -> String {
    let line = line.trim();
    let mut parts = line.splitn(4, ':');
    match (parts.next(), parts.next(), parts.next(), parts.next()) {
        (Some(file), Some(l), Some(c), Some(rest))
            if l.parse::<u32>().is_ok() && c.parse::<u32>().is_ok() =>
        {
            format!("{file}:{rest}")
        }
        _ => line.to_string(),
    }
}

/// The missed mutants of the last run that docs/mutants-equivalent.txt does not explain.
fn unexplained() -> Vec<String> {
    let equivalent = equivalents();
    let listed_equivalent = |k: &String| equivalent.iter().any(|(e, _)| e == k);
    listed("missed")
        .iter()
        .map(|l| key(l))
        .filter(|k| !listed_equivalent(k))
        .collect()
}

/// The bytes a run's verdict depends on: the sources and tests/. A run refuses to record if
/// they changed while cargo-mutants ran (an edit, a stash), which would record the outcomes
/// of one tree as another's.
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
    for d in ["src", "crates", "tests"] {
        walk(&root().join(d), &mut out);
    }
    out
}

/// What `git args` prints in the project's root, trimmed; None if it fails.
fn git(args: &[&str]) -> Option<String> {
    Command::new("git")
        .args(args)
        .current_dir(root())
        .output()
        .ok()
        .filter(|o| o.status.success())
        .map(|o| String::from_utf8_lossy(&o.stdout).trim().to_string())
}

/// The commit the tree is at, with "+" if the mutated sources or tests differ from it.
fn measured_at() -> String {
    let head = git(&["rev-parse", "--short=7", "HEAD"]).unwrap_or_default();
    let mut diff = vec!["status", "--porcelain", "--"];
    diff.extend(MUTATED.map(|(_, dir)| dir));
    diff.push("tests");
    let dirty = git(&diff).is_some_and(|d| !d.is_empty());
    if dirty {
        head + "+"
    } else {
        head
    }
}

/// One module's row: caught, missed (not shown equivalent), equivalent, timed out, unviable.
#[derive(Default)]
struct Row {
    counts: [usize; 5],
}

impl Row {
    /// Counts one mutant from cargo-mutants' list `kind` (caught, missed, timeout,
    /// unviable); a missed one that docs/mutants-equivalent.txt explains is `equivalent`.
    fn add(&mut self, kind: &str, equivalent: bool) {
        let slot = match kind {
            "caught" => 0,
            "missed" if equivalent => 2,
            "missed" => 1,
            "timeout" => 3,
            _ => 4,
        };
        self.counts[slot] += 1;
    }

    fn line(&self, module: &str, at: &str) -> String {
        let [c, m, eq, t, u] = self.counts;
        // a module whose every mutant is equivalent or unviable has no score to give
        let score = match c + m + t {
            0 => "–".to_string(),
            n => format!("{:.1} %", 100.0 * (c + t) as f64 / n as f64),
        };
        format!(
            "| {module} | {at} | {} | {c} | {m} | {eq} | {t} | {u} | {score} |",
            c + m + eq + t + u
        )
    }
}

/// The table's head in docs/testing.md.
const TABLE_HEAD: &str = "| module | measured at | mutants | caught | missed | equivalent | timed out | unviable | score |\n|---|---|---:|---:|---:|---:|---:|---:|---:|";

/// docs/testing.md's rows of the modules the last run tested replaced by its outcomes (the
/// others kept as they are; with `runs` false, every row kept: the page again after
/// docs/mutants-equivalent.txt changed), and the surviving mutants from that file.
fn write_doc(runs: bool) -> Result<(), String> {
    let path = root().join("docs/testing.md");
    let old = std::fs::read_to_string(&path).unwrap_or_default();
    let mut rows: BTreeMap<String, String> = old
        .lines()
        .filter(|l| l.starts_with("| ") && !l.starts_with("| module"))
        .filter_map(|l| Some((l[2..].split(" |").next()?.to_string(), l.to_string())))
        .collect();
    let mut fresh: BTreeMap<String, Row> = BTreeMap::new();
    let bad = if runs { unexplained() } else { Vec::new() };
    let kinds = if runs {
        &["caught", "missed", "timeout", "unviable"][..]
    } else {
        &[]
    };
    for kind in kinds {
        for l in listed(kind) {
            let equivalent = !bad.contains(&key(&l));
            fresh.entry(module(&l)).or_default().add(kind, equivalent);
        }
    }
    let at = measured_at();
    for (m, row) in &fresh {
        rows.insert(m.clone(), row.line(m, &at));
    }
    let mut md = String::from(include_str!("mutants.md"));
    let table: Vec<&str> = rows.values().map(String::as_str).collect();
    let survivors: String = bad
        .iter()
        .map(|m| format!("- `{m}`: **not killed, not shown equivalent**\n"))
        .chain(
            equivalents()
                .iter()
                .map(|(m, why)| format!("- `{m}`: {why}\n")),
        )
        .collect();
    md = md
        .replace("{table}", &format!("{TABLE_HEAD}\n{}", table.join("\n")))
        .replace("{survivors}", survivors.trim_end());
    std::fs::write(&path, md).map_err(|e| format!("{}: {e}", path.display()))
}

/// `git diff REV` of the mutated sources with `context` lines around each change. Renames
/// are followed (`-M`): a file moved between the mutated folders shows only its changed
/// lines, under its new path, which is what cargo-mutants' `--in-diff` reads.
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

/// `--in-diff REV` becomes cargo-mutants' `--in-diff FILE` with `git diff REV` of the
/// mutated sources.
fn diff_args(args: &[String]) -> Result<Vec<String>, String> {
    let Some(i) = args.iter().position(|a| a == "--in-diff") else {
        return Ok(args.to_vec());
    };
    let rev = args.get(i + 1).ok_or("--in-diff needs a revision")?;
    let dir = crate::target_dir().join("mutants");
    std::fs::create_dir_all(&dir).map_err(|e| e.to_string())?;
    let file = dir.join("change.diff");
    std::fs::write(&file, git_diff(rev, "-U3")?).map_err(|e| e.to_string())?;
    let mut v = args.to_vec();
    v[i + 1] = file.display().to_string();
    Ok(v)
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
    if args.iter().any(|a| a == "--doc") {
        return write_doc(false);
    }
    let before = snapshot();
    mutate(&diff_args(args)?)?;
    if snapshot() != before {
        return Err("the sources or tests/ changed while cargo-mutants ran: nothing is recorded (run again on an unchanged tree)".into());
    }
    let minutes = started.elapsed().as_secs_f64() / 60.0;
    let bad = unexplained();
    eprintln!(
        "xtask: mutants ran {minutes:.1} min: {} caught, {} missed ({} of them not listed equivalent), {} timed out, {} unviable",
        listed("caught").len(),
        listed("missed").len(),
        bad.len(),
        listed("timeout").len(),
        listed("unviable").len()
    );
    // a run over whole modules records its rows, survivors too, before its verdict; the
    // mutants of a change (--in-diff, CI's) give the verdict only
    if !args.iter().any(|a| a == "--in-diff") {
        write_doc(true)?;
    }
    if bad.is_empty() {
        Ok(())
    } else {
        Err(format!(
            "mutants that the suite misses and docs/mutants-equivalent.txt does not explain:\n{}",
            bad.join("\n")
        ))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_row_counts_each_outcome_in_its_column_and_scores_the_rest() {
        let mut row = Row::default();
        for (kind, n, equivalent) in [
            ("caught", 5, false),
            ("missed", 1, false),
            ("missed", 2, true),
            ("timeout", 3, false),
            ("unviable", 4, false),
        ] {
            for _ in 0..n {
                row.add(kind, equivalent);
            }
        }
        // 15 mutants: 5 caught, 1 missed, 2 equivalent, 3 timed out, 4 unviable; the score
        // is (5 + 3) of (5 + 1 + 3)
        assert_eq!(
            row.line("src/a.rs", "abc1234"),
            "| src/a.rs | abc1234 | 15 | 5 | 1 | 2 | 3 | 4 | 88.9 % |"
        );
        let mut none = Row::default();
        none.add("unviable", false);
        none.add("missed", true);
        assert!(none.line("m", "c").ends_with("| 0 | 0 | 1 | 0 | 1 | – |"));
    }

    #[test]
    fn a_mutant_is_keyed_by_file_and_text_not_by_line() {
        for (listed, want) in [
            (
                "src/a.rs:3:9: replace + with - in f",
                "src/a.rs: replace + with - in f",
            ),
            (
                "crates/x/src/b.rs:120:33: replace | with ^ in <impl T for U>::g",
                "crates/x/src/b.rs: replace | with ^ in <impl T for U>::g",
            ),
            (
                "src/a.rs: replace f -> bool with true",
                "src/a.rs: replace f -> bool with true",
            ),
        ] {
            assert_eq!(key(listed), want);
        }
        // the same mutation of the same function on another line is the same key
        assert_eq!(key("src/a.rs:3:9: x in f"), key("src/a.rs:40:2: x in f"));
        assert_ne!(key("src/a.rs:3:9: x in f"), key("src/b.rs:3:9: x in f"));
    }
}
