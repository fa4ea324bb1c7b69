//! Where the exact count's time goes, and why `malachite-nz` rather than `num-bigint`: the same
//! binomial `C(2M - 1, M - 1)` (the states at scale 0, `M = B = N`) by the same prime
//! factorisation and product tree, multiplied and converted to decimal with each crate.
//!
//! ```text
//! cargo run --release --example count_bignum -- 20     # N = 2^20 (default)
//! ```

use catcheck::count::legendre;
use catcheck::count::primes::primes_up_to;
use catcheck::count::product::{pack_words, product_tree};
use std::time::Instant;

fn num_bigint_tree(words: &[u64]) -> num_bigint::BigUint {
    if words.len() <= 16 {
        return words
            .iter()
            .map(|&w| num_bigint::BigUint::from(w))
            .product();
    }
    let (lo, hi) = words.split_at(words.len() / 2);
    num_bigint_tree(lo) * num_bigint_tree(hi)
}

fn main() {
    let e: u32 = std::env::args()
        .nth(1)
        .and_then(|s| s.parse().ok())
        .filter(|&e| e <= 24)
        .unwrap_or(20);
    let m = 1u64 << e;
    let (n, k) = (2 * m - 1, m - 1);
    let t = Instant::now();
    let primes = primes_up_to(n);
    let words = pack_words(primes.iter().filter_map(|&p| {
        let x = legendre(n, p) - legendre(k, p) - legendre(n - k, p);
        (x > 0).then_some((p, x))
    }));
    println!(
        "C({n}, {k}): sieve and exponents {:.1} ms, {} primes, {} words",
        t.elapsed().as_secs_f64() * 1e3,
        primes.len(),
        words.len()
    );
    for round in 0..2 {
        let t = Instant::now();
        let a = num_bigint_tree(&words);
        let tp = t.elapsed();
        let t = Instant::now();
        let sa = a.to_string();
        let tc = t.elapsed();
        let t = Instant::now();
        let b = product_tree(&words);
        let mp = t.elapsed();
        let t = Instant::now();
        let sb = b.to_string();
        let mc = t.elapsed();
        assert_eq!(sa, sb, "the two crates disagree");
        println!(
            "round {round}: num-bigint 0.4: product {:.1} ms, to_string {:.1} ms | malachite-nz: product {:.1} ms, to_string {:.1} ms | {} digits, equal",
            tp.as_secs_f64() * 1e3,
            tc.as_secs_f64() * 1e3,
            mp.as_secs_f64() * 1e3,
            mc.as_secs_f64() * 1e3,
            sb.len()
        );
    }
}
