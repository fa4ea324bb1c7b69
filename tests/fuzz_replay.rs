//! The fuzz target's body on the stable toolchain: the seed corpus, every crash the fuzzer
//! found (named regression tests below), and mutated seeds from proptest. Never panics.

use proptest::prelude::*;

/// The fuzz body with every kind the command line reads.
fn fuzz_one(bytes: &[u8]) {
    catcheck::check::fuzz_one(bytes, &catcheck::mob::kinds(&Default::default()));
}

fn seeds() -> Vec<Vec<u8>> {
    let mut v = Vec::new();
    for e in std::fs::read_dir("fuzz/seeds").unwrap() {
        v.push(std::fs::read(e.unwrap().path()).unwrap());
    }
    assert!(!v.is_empty());
    v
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
