//! The primes up to a bound, by the sieve of Eratosthenes over the odd numbers.
//!
//! # Arguments
//! `n`, the bound (inclusive).
//!
//! # Returns
//! The primes `p ≤ n`, ascending.
//!
//! # Complexity
//! `O(n log log n)` time, `n / 16` bytes of sieve (one bit per odd number).
//!
//! # Example
//! ```
//! assert_eq!(catcheck::count::primes::primes_up_to(20), vec![2, 3, 5, 7, 11, 13, 17, 19]);
//! ```

/// The primes `p ≤ n`, ascending.
pub fn primes_up_to(n: u64) -> Vec<u64> {
    primes_up_to_until(n, &|| false).unwrap_or_default()
}

/// [`primes_up_to`] that asks `stop` before crossing out the multiples of each prime and every
/// 65,536 words of the sieve while collecting: `None` when it says stop (a predicate that
/// never says stop never gives `None`).
pub fn primes_up_to_until(n: u64, stop: &dyn Fn() -> bool) -> Option<Vec<u64>> {
    let mut out = Vec::new();
    if n < 2 {
        return Some(out);
    }
    out.push(2);
    // Bit i stands for the odd number 2i + 1; set means composite.
    let len = n.div_ceil(2) as usize; // odd numbers 1, 3, ..., ≤ n
    let mut composite = vec![0u64; len.div_ceil(64)];
    let mut i = 1usize;
    loop {
        let p = 2 * i as u64 + 1;
        if p.saturating_mul(p) > n {
            break;
        }
        if composite[i / 64] >> (i % 64) & 1 == 0 {
            if stop() {
                return None;
            }
            // Cross out p², p² + 2p, ...: index (p² - 1) / 2, step p.
            let mut j = ((p * p - 1) / 2) as usize;
            while j < len {
                composite[j / 64] |= 1 << (j % 64);
                j += p as usize;
            }
        }
        i += 1;
    }
    for (w, &word) in composite.iter().enumerate() {
        if w % 65_536 == 0 && stop() {
            return None;
        }
        let mut free = !word;
        while free != 0 {
            let b = free.trailing_zeros() as usize;
            free &= free - 1;
            let idx = w * 64 + b;
            if idx == 0 || idx >= len {
                continue;
            }
            out.push(2 * idx as u64 + 1);
        }
    }
    Some(out)
}

#[cfg(test)]
mod tests {
    use super::primes_up_to;

    fn is_prime(n: u64) -> bool {
        n >= 2
            && (2..n)
                .take_while(|d| d * d <= n)
                .all(|d| !n.is_multiple_of(d))
    }

    #[test]
    fn a_stopped_sieve_gives_no_primes() {
        assert_eq!(super::primes_up_to_until(1000, &|| true), None);
        assert_eq!(super::primes_up_to_until(1, &|| true), Some(vec![]));
        assert_eq!(
            super::primes_up_to_until(100_000, &|| false),
            Some(primes_up_to(100_000))
        );
    }

    #[test]
    fn matches_trial_division() {
        for n in 0..600 {
            let want: Vec<u64> = (0..=n).filter(|&k| is_prime(k)).collect();
            assert_eq!(primes_up_to(n), want, "n = {n}");
        }
    }

    #[test]
    fn prime_counting_function() {
        assert_eq!(primes_up_to(1_000_000).len(), 78_498);
        assert_eq!(primes_up_to(1 << 21).len(), 155_611);
    }
}
