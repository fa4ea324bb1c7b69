//! The fuzz target's body on the stable toolchain: the seed corpus, every crash the fuzzer
//! found (named regression tests below), and mutated seeds from proptest. Never panics.

use proptest::prelude::*;

/// The fuzz body with every kind the command line reads.
fn fuzz_one(bytes: &[u8]) {
    catcheck::check::fuzz_one(bytes, &catcheck::mob::kinds(&Default::default()));
}

fn seeds() -> Vec<Vec<u8>> {
    // The seed corpus is every file under the folders fuzz/README.md hands to the fuzzer.
    let v: Vec<Vec<u8>> = seed_paths()
        .iter()
        .map(|p| std::fs::read(p).unwrap())
        .collect();
    assert!(!v.is_empty());
    v
}

/// The folders whose files are the fuzz target's seed corpus (fuzz/README.md): every theory
/// file, every input the tests read, and hand-written seeds when there are any.
const SEED_DIRS: [&str; 3] = ["theories", "tests/data", "fuzz/seeds"];

/// Every file under the seed folders, recursively, in a fixed order.
fn seed_paths() -> Vec<std::path::PathBuf> {
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR"));
    let mut v = Vec::new();
    for d in SEED_DIRS {
        files_under(&root.join(d), &mut v);
    }
    v
}

fn files_under(dir: &std::path::Path, out: &mut Vec<std::path::PathBuf>) {
    let Ok(entries) = std::fs::read_dir(dir) else {
        return;
    };
    let mut paths: Vec<std::path::PathBuf> = entries.map(|e| e.unwrap().path()).collect();
    paths.sort();
    for p in paths {
        if p.is_dir() {
            files_under(&p, out);
        } else {
            out.push(p);
        }
    }
}

/// The corpus holds every kind of input the former copies in `fuzz/seeds` did: theory files with
/// every kind of entry, invalid ones, the kinds of the categories of mobility, and a
/// composition-table file.
#[test]
fn seed_corpus_covers_the_inputs() {
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR"));
    let names: Vec<String> = seed_paths()
        .iter()
        .map(|p| p.strip_prefix(root).unwrap().display().to_string())
        .collect();
    for want in [
        "theories/gripper_s7.json",
        "theories/invalid/not_associative.json",
        "theories/jamming_gripper.json",
        "tests/data/tables.txt",
        "tests/data/mob/critical_needs_search.json",
        "tests/data/mob/s6_too_large.json",
    ] {
        assert!(names.iter().any(|n| n == want), "{want} is not replayed");
    }
    assert!(names.len() >= 35, "only {} seeds", names.len());
}

#[test]
fn seed_corpus_does_not_panic() {
    for s in seeds() {
        fuzz_one(&s);
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(if std::env::var("CATCHECK_HEAVY").is_ok() { 20_000 } else { 500 }))]

    #[test]
    fn mutated_seeds_do_not_panic(which in any::<usize>(), edits in proptest::collection::vec((any::<usize>(), any::<u8>()), 1..8)) {
        let s = seeds();
        let mut bytes = s[which % s.len()].clone();
        for (pos, b) in edits {
            let i = pos % bytes.len().max(1);
            if bytes.is_empty() { bytes.push(b) } else { bytes[i] = b }
        }
        fuzz_one(&bytes);
    }

    #[test]
    fn spliced_seeds_do_not_panic(a in any::<usize>(), b in any::<usize>(), cut in any::<usize>()) {
        let s = seeds();
        let (x, y) = (&s[a % s.len()], &s[b % s.len()]);
        let mut bytes = x[..cut % x.len()].to_vec();
        bytes.extend_from_slice(&y[cut % y.len()..]);
        fuzz_one(&bytes);
    }

    #[test]
    fn arbitrary_bytes_do_not_panic(bytes in proptest::collection::vec(any::<u8>(), 0..256)) {
        fuzz_one(&bytes);
    }
}
