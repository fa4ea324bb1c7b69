//! The exact method: binomial coefficients as big integers, by prime factorisation and a
//! balanced product tree.
//!
//! By Legendre's formula the exponent of a prime `p` in `n!` is `Σ_{i≥1} ⌊n / p^i⌋`, so the
//! exponent of `p` in `C(n, k) = n! / (k! (n-k)!)` is
//! `Σ_{i≥1} (⌊n / p^i⌋ - ⌊k / p^i⌋ - ⌊(n-k) / p^i⌋)`, each term 0 or 1 (Kummer: the number of
//! carries when adding `k` and `n - k` in base `p`). Every prime factor is at most `n`, so
//! `C(n, k)` is the product of `p^e` over the primes `p ≤ n`: the primes come from a sieve
//! ([`primes`](super::primes)), are packed into 64-bit words, and the words are multiplied by a
//! balanced product tree ([`product`](super::product)). No division of big numbers is ever done,
//! which is what makes this faster than the multiplicative formula `Π (n-k+i)/i`.
//!
//! Transitions come from states by one exact division by a machine word (see the
//! [module doc](super)).
//!
//! # Arguments
//! [`binomial`]`(n, k)`; [`exact_counts`]`(model)`.
//!
//! # Returns
//! `C(n, k)` (0 for `k > n`); both counts of the model, or [`CountError::TooLargeForExact`].
//!
//! # Complexity
//! `O(n log log n)` for the sieve and the exponents, `O(M(w) log w)` for the product tree, where
//! `w ≈ n / 64` is the number of words of the result and `M` the cost of multiplication
//! (`malachite-nz`: FFT for large operands). Decimal conversion (`to_string`) is
//! `malachite-nz`'s subquadratic divide-and-conquer.
//!
//! # Example
//! ```
//! use catcheck::count::binomial;
//! assert_eq!(binomial(255, 127).to_string().len(), 76);
//! assert_eq!(binomial(5, 7).to_string(), "0");
//! ```

use super::model::{BlockModel, CountError, MAX_EXACT_TOP};
use super::primes::{primes_up_to, primes_up_to_until};
use super::product::{pack_words, product_tree, product_tree_until};
use malachite_base::num::arithmetic::traits::DivExact;
use malachite_base::num::logic::traits::SignificantBits;
use malachite_nz::natural::Natural;

/// The exponent of the prime `p` in `n!` (Legendre's formula).
pub fn legendre(n: u64, p: u64) -> u64 {
    let mut e = 0;
    let mut m = n;
    while m > 0 {
        m /= p;
        e += m;
    }
    e
}

/// Up to this `min(k, n - k)` a binomial of a large `n` is the plain product formula.
const SMALL_K: u64 = 4096;

/// `C(n, k)`, exactly (0 when `k > n`).
///
/// Memory and time grow with `n` (about `n / 16` bytes of sieve, `n` bits of result): callers
/// bound `n` (the block model by [`MAX_EXACT_TOP`]). With `min(k, n - k) ≤ 4096` and
/// `n > 4096²` it is `(n-k+1)···n / k!` instead, `O(k)` words of work whatever `n` (any
/// `n < 2^64`).
pub fn binomial(n: u64, k: u64) -> Natural {
    if k > n {
        return Natural::from(0u64);
    }
    let k = k.min(n - k);
    if k == 0 {
        return Natural::from(1u64);
    }
    if k <= SMALL_K && n > SMALL_K * SMALL_K {
        // Few factors: (n-k+1)···n / k!, two product trees and one exact division, without a
        // sieve up to n (which would be n / 16 bytes: 128 GiB at n = 2^41).
        let top: Vec<u64> = (n - k + 1..=n).collect();
        let bottom: Vec<u64> = (1..=k).collect();
        return product_tree(&top).div_exact(product_tree(&bottom));
    }
    let primes = primes_up_to(n);
    let powers = primes.iter().filter_map(|&p| {
        let e = legendre(n, p) - legendre(k, p) - legendre(n - k, p);
        (e > 0).then_some((p, e))
    });
    product_tree(&pack_words(powers))
}

/// An exact count stopped by its stop predicate ([`binomial_until`], [`exact_counts_until`]):
/// no count, never a wrong one. `phase` says where: `sieve`, `exponents`, `product tree`,
/// `division`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct CountStopped {
    /// Where it stopped.
    pub phase: &'static str,
}

impl std::fmt::Display for CountStopped {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "the exact count stopped in its {}", self.phase)
    }
}

/// [`binomial`] that asks `stop` as it goes: in the sieve (before each prime's multiples,
/// [`primes_up_to_until`]), every 65,536 primes of the exponents, before each multiplication of
/// the product tree ([`product_tree_until`]) and before the exact division. `Err` when it says
/// stop. Between two questions there is at most one multiplication of big numbers (the longest
/// is the last one of the tree).
pub fn binomial_until(n: u64, k: u64, stop: &dyn Fn() -> bool) -> Result<Natural, CountStopped> {
    let at = |phase| CountStopped { phase };
    if k > n {
        return Ok(Natural::from(0u64));
    }
    let k = k.min(n - k);
    if k == 0 {
        return Ok(Natural::from(1u64));
    }
    if k <= SMALL_K && n > SMALL_K * SMALL_K {
        let top: Vec<u64> = (n - k + 1..=n).collect();
        let bottom: Vec<u64> = (1..=k).collect();
        let t = product_tree_until(&top, stop).map_err(|_| at("product tree"))?;
        let b = product_tree_until(&bottom, stop).map_err(|_| at("product tree"))?;
        if stop() {
            return Err(at("division"));
        }
        return Ok(t.div_exact(b));
    }
    let primes = primes_up_to_until(n, stop).ok_or(at("sieve"))?;
    let mut stopped = false;
    let powers = primes
        .iter()
        .enumerate()
        .map_while(|(i, &p)| {
            if i % 65_536 == 0 && stop() {
                stopped = true;
                return None;
            }
            Some((p, legendre(n, p) - legendre(k, p) - legendre(n - k, p)))
        })
        .filter(|&(_, e)| e > 0);
    let words = pack_words(powers);
    if stopped {
        return Err(at("exponents"));
    }
    drop(primes);
    product_tree_until(&words, stop).map_err(|_| at("product tree"))
}

/// The two counts of a block model, exactly.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct ExactCounts {
    /// `C(B + M - 1, M - 1)`.
    pub states: Natural,
    /// `2 (M - 1) · C(B + M - 2, M - 1)`.
    pub transitions: Natural,
}

impl ExactCounts {
    /// Both counts in decimal, converted on two threads at once when they are large (the
    /// conversion of a number of hundreds of thousands of digits costs more than computing it).
    pub fn to_decimal(&self) -> (String, String) {
        // Below some 10,000 digits a thread costs more than it saves.
        if self.states.significant_bits() < 1 << 15 {
            return (self.states.to_string(), self.transitions.to_string());
        }
        std::thread::scope(|s| {
            let t = s.spawn(|| self.transitions.to_string());
            let states = self.states.to_string();
            // The spawned closure cannot panic short of running out of memory; propagate if so.
            let transitions = t.join().unwrap_or_else(|e| std::panic::resume_unwind(e));
            (states, transitions)
        })
    }
}

/// Both counts of `model`, exactly.
///
/// # Errors
/// [`CountError::TooLargeForExact`] when `B + M - 1 > MAX_EXACT_TOP`.
pub fn exact_counts(model: &BlockModel) -> Result<ExactCounts, CountError> {
    let (a, k) = model.states_binomial();
    if a > MAX_EXACT_TOP {
        return Err(CountError::TooLargeForExact { top: a });
    }
    let states = binomial(a, k);
    let transitions = transitions_from_states(model, &states);
    Ok(ExactCounts {
        states,
        transitions,
    })
}

/// [`exact_counts`] that asks `stop` as it goes ([`binomial_until`], and before the division
/// that gives the transitions): the outer `Err` when it said stop, the inner one the refusal of
/// [`exact_counts`]. The Python bindings stop the largest exact counts on Ctrl-C with it.
pub fn exact_counts_until(
    model: &BlockModel,
    stop: &dyn Fn() -> bool,
) -> Result<Result<ExactCounts, CountError>, CountStopped> {
    let (a, k) = model.states_binomial();
    if a > MAX_EXACT_TOP {
        return Ok(Err(CountError::TooLargeForExact { top: a }));
    }
    let states = binomial_until(a, k, stop)?;
    if stop() {
        return Err(CountStopped { phase: "division" });
    }
    let transitions = transitions_from_states(model, &states);
    Ok(Ok(ExactCounts {
        states,
        transitions,
    }))
}

/// `transitions = states · 2 (M - 1) B / (B + M - 1)`, one exact division by a word (see the
/// [module doc](super)); `states` must be `C(B + M - 1, M - 1)` with `B + M - 1 ≤ MAX_EXACT_TOP`.
pub fn transitions_from_states(model: &BlockModel, states: &Natural) -> Natural {
    let (b, m) = (model.blocks(), model.areas());
    if m == 1 || b == 0 {
        return Natural::from(0u64);
    }
    // Both factors fit a u64 since B + M - 1 ≤ 2^27.
    (states * Natural::from(2 * (m - 1) * b)).div_exact(Natural::from(b + m - 1))
}

/// `(ln m, e)` with `x ≈ m · 2^e` and `1 ≤ m < 2` (relative error below `2^-52`); `(-inf, 0)`
/// for zero. Keeping `ln m` below `ln 2` keeps its absolute error near `1e-16`.
pub(crate) fn ln_parts(x: &Natural) -> (f64, u64) {
    let bits = x.significant_bits();
    if bits == 0 {
        return (f64::NEG_INFINITY, 0);
    }
    let (top, shift) = if bits <= 64 {
        (u64::try_from(x).unwrap_or(u64::MAX), 0)
    } else {
        (
            u64::try_from(&(x >> (bits - 64))).unwrap_or(u64::MAX),
            bits - 64,
        )
    };
    // top has exactly min(bits, 64) bits: scale it into [1, 2) (exact power-of-two scaling).
    let top_bits = bits - shift;
    let m = top as f64 / 2f64.powi(top_bits as i32 - 1);
    (m.ln(), shift + top_bits - 1)
}

/// `log10 x` to about 15 significant digits (`-inf` for zero).
pub fn log10_natural(x: &Natural) -> f64 {
    let (lt, s) = ln_parts(x);
    (lt + s as f64 * std::f64::consts::LN_2) / std::f64::consts::LN_10
}

#[cfg(test)]
mod tests {
    use super::*;

    fn pascal(n: usize) -> Vec<Vec<Natural>> {
        let mut rows: Vec<Vec<Natural>> = vec![vec![Natural::from(1u64)]];
        for i in 1..=n {
            let prev = &rows[i - 1];
            let mut row = vec![Natural::from(1u64); i + 1];
            for j in 1..i {
                row[j] = &prev[j - 1] + &prev[j];
            }
            rows.push(row);
        }
        rows
    }

    #[test]
    fn matches_pascals_triangle() {
        let rows = pascal(300);
        for n in 0..=300u64 {
            for k in 0..=n + 2 {
                let want = rows[n as usize]
                    .get(k as usize)
                    .cloned()
                    .unwrap_or(Natural::from(0u64));
                assert_eq!(binomial(n, k), want, "C({n}, {k})");
            }
        }
    }

    #[test]
    fn matches_malachites_own_binomial() {
        use malachite_base::num::arithmetic::traits::BinomialCoefficient;
        for (n, k) in [
            (2047u64, 1023u64),
            (100_000, 3),
            (100_000, 49_999),
            (65_535, 32_767),
            // The product formula of a small k and a large n.
            (16_777_217, 3),
            (16_777_217, 4096),
            (16_777_217, 16_777_217 - 100),
            ((1 << 41) + 5, 7),
            (u64::MAX, 2),
        ] {
            let want = Natural::binomial_coefficient(Natural::from(n), Natural::from(k));
            assert_eq!(binomial(n, k), want, "C({n}, {k})");
        }
    }

    #[test]
    fn a_stopped_count_gives_no_count() {
        use std::cell::Cell;
        // Never stopped: the same numbers, on both paths (the sieve; few factors of a big n).
        for (n, k) in [(0, 0), (5, 7), (300, 150), (100_000, 31_415), (1 << 30, 3)] {
            assert_eq!(
                binomial_until(n, k, &|| false),
                Ok(binomial(n, k)),
                "C({n}, {k})"
            );
        }
        assert_eq!(
            binomial_until(100_000, 50_000, &|| true),
            Err(CountStopped { phase: "sieve" })
        );
        assert_eq!(
            binomial_until(1 << 30, 3, &|| true),
            Err(CountStopped { phase: "division" }),
            "three factors: no product of subtrees to stop"
        );
        // Stopped at any question: in the sieve, the exponents or the product tree; never a
        // number. `asked`: how many questions the unstopped count asks.
        let asked = Cell::new(0u32);
        let want = binomial_until(2_000_000, 1_000_000, &|| {
            asked.set(asked.get() + 1);
            false
        });
        assert_eq!(want, Ok(binomial(2_000_000, 1_000_000)));
        let total = asked.get();
        assert!(total > 1000, "{total} questions");
        let after = |yes_from: u32| {
            let asked = Cell::new(0u32);
            binomial_until(2_000_000, 1_000_000, &move || {
                asked.set(asked.get() + 1);
                asked.get() >= yes_from
            })
        };
        let mut phases = std::collections::BTreeSet::new();
        // Every question of the sieve and the exponents (the first few hundred), then a sample.
        for yes_from in (1..400).chain((400..=total).step_by(97)).chain([total]) {
            match after(yes_from) {
                Err(s) => {
                    phases.insert(s.phase);
                }
                Ok(_) => panic!("stopped at question {yes_from} of {total} but gave a count"),
            }
        }
        assert_eq!(
            phases.into_iter().collect::<Vec<_>>(),
            ["exponents", "product tree", "sieve"]
        );
        let m = BlockModel::new(1024, 3, None).unwrap();
        assert_eq!(exact_counts_until(&m, &|| false), Ok(exact_counts(&m)));
        assert!(exact_counts_until(&m, &|| true).is_err());
        let huge = BlockModel::new(1 << 40, 0, None).unwrap();
        assert!(matches!(
            exact_counts_until(&huge, &|| true),
            Ok(Err(CountError::TooLargeForExact { .. }))
        ));
    }

    #[test]
    fn legendre_formula() {
        assert_eq!(legendre(10, 2), 8); // 10! = 2^8 · 3^4 · 5^2 · 7
        assert_eq!(legendre(10, 3), 4);
        assert_eq!(legendre(10, 11), 0);
    }

    #[test]
    fn log10_of_big_numbers() {
        assert_eq!(log10_natural(&Natural::from(0u64)), f64::NEG_INFINITY);
        assert!((log10_natural(&Natural::from(1000u64)) - 3.0).abs() < 1e-15);
        let big = Natural::from(10u64).pow_ref(700);
        assert!((log10_natural(&big) - 700.0).abs() < 1e-12);
    }

    trait PowRef {
        fn pow_ref(&self, e: u64) -> Natural;
    }
    impl PowRef for Natural {
        fn pow_ref(&self, e: u64) -> Natural {
            use malachite_base::num::arithmetic::traits::Pow;
            self.clone().pow(e)
        }
    }
}
