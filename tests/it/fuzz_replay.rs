//! The fuzz targets' bodies on the stable toolchain, on every `cargo test`: the seeds, every
//! past crash (`fuzz/regressions/<target>/`, and `fuzz/artifacts/<target>/` when a local fuzz
//! run left one), and mutated seeds from proptest. The bodies are the same functions the
//! targets run: `fuzz/checks.rs` and `fuzz/args_check.rs`, included here as in the targets.
//!
//! The seeds (fuzz/README.md): every file under `theories/` and `tests/data/` (the repository's
//! own inputs, no copies), and the small hand-made files under `fuzz/seeds/<target>/`
//! (certificates written by `catcheck iso|equivalence|skeleton|functors --certificate`, target
//! files, command lines, count parameters). Every reader target reads every seed file.

use proptest::prelude::*;
use std::path::{Path, PathBuf};

#[path = "../../fuzz/checks.rs"]
mod checks;

// The flag definitions of the `catcheck` program (`crate::cli`) are included at the top of the
// test binary (`tests/it/main.rs`), where `fuzz/args_check.rs` and `src/cli/help.rs` look for
// them.
use crate::cli;

#[path = "../../fuzz/args_check.rs"]
mod args_check;

/// Every target: its name and its body.
fn targets() -> Vec<(&'static str, checks::Body)> {
    let mut v = checks::TARGETS.to_vec();
    v.push(("args", args_check::args));
    v
}

/// The targets that read files (every seed file is replayed through each of them).
const READERS: [&str; 4] = ["theory", "table", "certificate", "target"];

fn root() -> &'static Path {
    Path::new(env!("CARGO_MANIFEST_DIR"))
}

/// Every file under `dir`, recursively, in a fixed order (nothing when `dir` is absent).
fn files_under(dir: &Path, out: &mut Vec<PathBuf>) {
    let Ok(entries) = std::fs::read_dir(dir) else {
        return;
    };
    let mut paths: Vec<PathBuf> = entries.map(|e| e.unwrap().path()).collect();
    paths.sort();
    for p in paths {
        if p.is_dir() {
            files_under(&p, out);
        } else if p
            .file_name()
            .is_some_and(|n| n != "README.md" && n != ".gitkeep")
        {
            out.push(p);
        }
    }
}

fn files(rel: &str) -> Vec<PathBuf> {
    let mut v = Vec::new();
    files_under(&root().join(rel), &mut v);
    v
}

/// The seed files of `target`: its own folder `fuzz/seeds/<target>/`, and for the readers
/// every file of `theories/`, `tests/data/` and `fuzz/seeds/`.
fn seed_paths(target: &str) -> Vec<PathBuf> {
    if READERS.contains(&target) {
        let mut v = files("theories");
        v.extend(files("tests/data"));
        v.extend(files("fuzz/seeds"));
        v
    } else {
        files(&format!("fuzz/seeds/{target}"))
    }
}

/// The past crashes of `target`: the committed regressions and any local artifacts.
fn crash_paths(target: &str) -> Vec<PathBuf> {
    let mut v = files(&format!("fuzz/regressions/{target}"));
    v.extend(files(&format!("fuzz/artifacts/{target}")));
    v
}

fn read(p: &Path) -> Vec<u8> {
    std::fs::read(p).unwrap_or_else(|e| panic!("{}: {e}", p.display()))
}

/// Runs `body` on `bytes`, naming the file when it panics.
fn replay(target: &str, body: checks::Body, p: &Path) {
    let bytes = read(p);
    let r = std::panic::catch_unwind(|| body(&bytes));
    assert!(r.is_ok(), "fuzz target {target} panics on {}", p.display());
}

/// The seed corpus holds every kind of input: theory files with every kind of entry, invalid
/// ones, the kinds of the categories of mobility, table files, certificates of every claim
/// (accepted and rejected), target files, command lines and count parameters.
#[test]
fn seed_corpus_covers_the_inputs() {
    let names: Vec<String> = seed_paths("theory")
        .iter()
        .map(|p| p.strip_prefix(root()).unwrap().display().to_string())
        .collect();
    for want in [
        "theories/gripper_s7.json",
        "theories/invalid/not_associative.json",
        "theories/jamming_gripper.json",
        "tests/data/tables.txt",
        "tests/data/canon/tables.txt",
        "tests/data/smallcats/cats3-2.txt",
        "tests/data/mob/critical_needs_search.json",
        "tests/data/mob/s6_too_large.json",
        "fuzz/seeds/certificate/iso_z6_z2xz3.json",
        "fuzz/seeds/certificate/equivalence_twins_arrow.json",
        "fuzz/seeds/certificate/functor_chain2_chain3.json",
        "fuzz/seeds/certificate/iso_thin_divisors12.json",
        "fuzz/seeds/certificate/rejected_iso_not_a_functor.json",
        "fuzz/seeds/target/n16_sine.txt",
    ] {
        assert!(names.iter().any(|n| n == want), "{want} is not replayed");
    }
    assert!(names.len() >= 50, "only {} seeds", names.len());
    for t in ["args", "count", "paths"] {
        assert!(seed_paths(t).len() >= 4, "too few seeds of {t}");
    }
}

/// The certificate seeds are what they say: each `rejected_*` is refused by a check, each other
/// one is accepted, so the fuzzer starts from both sides of the verifier.
#[test]
fn certificate_seeds_are_accepted_or_rejected_as_named() {
    use catcheck::core::certificate::{verify, CertError};
    let seeds = files("fuzz/seeds/certificate");
    assert!(seeds.len() >= 6);
    for p in seeds {
        let text = String::from_utf8(read(&p)).unwrap();
        let name = p.file_name().unwrap().to_string_lossy().to_string();
        match verify(&text) {
            Ok(_) => assert!(!name.starts_with("rejected_"), "{name} is accepted"),
            Err(CertError::Rejected(_)) => {
                assert!(name.starts_with("rejected_"), "{name} is rejected")
            }
            Err(e) => panic!("{name}: {e}"),
        }
    }
}

/// The seeds of `args` are command lines the program's parser reads (one argument per line):
/// each parses, or is refused only for a value out of its range (the inputs once wrong, such as
/// `--timeout 1e10`, which the flag's own parser refuses), never for an unknown flag or command.
#[test]
fn args_seeds_parse() {
    for p in seed_paths("args") {
        let argv = args_check::argv(&read(&p));
        let r = cli::help::command().try_get_matches_from(&argv);
        if let Err(e) = &r {
            assert_eq!(
                e.kind(),
                clap::error::ErrorKind::ValueValidation,
                "{}: {argv:?}: {e}",
                p.display()
            );
        }
    }
}

#[test]
fn every_target_replays_its_seeds() {
    for (name, body) in targets() {
        let seeds = seed_paths(name);
        assert!(!seeds.is_empty(), "{name} has no seeds");
        for p in &seeds {
            replay(name, body, p);
        }
    }
}

/// Every past crash, fixed: `fuzz/regressions/<target>/` (committed) and
/// `fuzz/artifacts/<target>/` (a local fuzz run's findings, before they are committed).
#[test]
fn every_past_crash_is_fixed() {
    let mut n = 0;
    for (name, body) in targets() {
        for p in crash_paths(name) {
            replay(name, body, &p);
            n += 1;
        }
    }
    // The folders hold at least the crash of the `target` target found by the first fuzz run.
    assert!(n >= 1, "no regression replayed");
}

/// Every example line of every help page is a command line the `args` body runs on.
#[test]
fn help_examples_run_through_the_args_target() {
    fn walk(cmd: &clap::Command, path: &str, out: &mut Vec<String>) {
        if let Some(ex) = cli::help::examples(path) {
            out.extend(ex.iter().map(|s| s.to_string()));
        }
        for s in cmd.get_subcommands() {
            let p = format!("{path} {}", s.get_name());
            walk(s, p.trim(), out);
        }
    }
    let mut lines = Vec::new();
    walk(&cli::help::command(), "", &mut lines);
    let mut n = 0;
    for line in lines {
        for part in line.split("&&").flat_map(|p| p.split('|')) {
            let words: Vec<&str> = part.split_whitespace().collect();
            let Some(at) = words.iter().position(|w| *w == "catcheck") else {
                continue;
            };
            let args: Vec<&str> = words[at + 1..]
                .iter()
                .copied()
                .take_while(|w| *w != ">")
                .collect();
            args_check::args(args.join("\n").as_bytes());
            n += 1;
        }
    }
    assert!(n >= 30, "only {n} example command lines");
}

fn all_seeds() -> Vec<Vec<u8>> {
    seed_paths("theory").iter().map(|p| read(p)).collect()
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(if std::env::var("CATCHECK_HEAVY").is_ok() { 20_000 } else { 300 }))]

    #[test]
    fn mutated_seeds_do_not_panic(which in any::<usize>(), edits in proptest::collection::vec((any::<usize>(), any::<u8>()), 1..8)) {
        let s = all_seeds();
        let mut bytes = s[which % s.len()].clone();
        for (pos, b) in edits {
            let i = pos % bytes.len().max(1);
            if bytes.is_empty() { bytes.push(b) } else { bytes[i] = b }
        }
        for (_, body) in targets() {
            body(&bytes);
        }
    }

    #[test]
    fn spliced_seeds_do_not_panic(a in any::<usize>(), b in any::<usize>(), cut in any::<usize>()) {
        let s = all_seeds();
        let (x, y) = (&s[a % s.len()], &s[b % s.len()]);
        let mut bytes = x[..cut % x.len().max(1)].to_vec();
        bytes.extend_from_slice(&y[cut % y.len().max(1)..]);
        for (_, body) in targets() {
            body(&bytes);
        }
    }

    #[test]
    fn arbitrary_bytes_do_not_panic(bytes in proptest::collection::vec(any::<u8>(), 0..256)) {
        for (_, body) in targets() {
            body(&bytes);
        }
    }
}
