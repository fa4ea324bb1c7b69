//! The product of many machine words as one big integer, by a balanced product tree.
//!
//! Multiplying the factors one by one costs `Θ(n²)` word operations for an `n`-word result.
//! Splitting the list in halves and multiplying the two half-products makes every level of the
//! tree multiply numbers of about equal size, which is where fast multiplication (Karatsuba,
//! Toom-Cook, FFT in `malachite-nz`) pays off: `O(M(n) log n)` for a result of `n` words.
//!
//! # Arguments
//! `words`, the factors (any order; ones are harmless).
//!
//! # Returns
//! Their product (`1` for no factors).
//!
//! # Complexity
//! `O(M(n) log n)` where `n` is the size of the result in words and `M` the cost of a
//! multiplication.
//!
//! # Example
//! ```
//! use catcheck::count::product::{pack_words, product_tree};
//! let words = pack_words([(2, 10), (3, 5), (7, 1)]);
//! assert_eq!(product_tree(&words).to_string(), (1024u64 * 243 * 7).to_string());
//! ```

use malachite_nz::natural::Natural;

/// Below this many words a slice is multiplied left to right (each step a big × word product).
const LEAF: usize = 16;

/// The product of `words` by a balanced product tree.
pub fn product_tree(words: &[u64]) -> Natural {
    match tree(words, &mut || Ok::<(), std::convert::Infallible>(())) {
        Ok(p) => p,
        Err(never) => match never {},
    }
}

/// A product tree stopped by its stop predicate ([`product_tree_until`]): no product, never a
/// wrong one.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct TreeStopped;

/// [`product_tree`] that asks `stop` before each multiplication of two subtrees (every node
/// above the leaves of 16 words): `Err` when it says stop. Between two questions there is at
/// most one multiplication, the last one (of two halves of the result) the longest.
pub fn product_tree_until(words: &[u64], stop: &dyn Fn() -> bool) -> Result<Natural, TreeStopped> {
    tree(words, &mut || {
        if stop() {
            Err(TreeStopped)
        } else {
            Ok(())
        }
    })
}

fn tree<E>(words: &[u64], go_on: &mut dyn FnMut() -> Result<(), E>) -> Result<Natural, E> {
    if words.len() <= LEAF {
        let mut acc = Natural::from(1u64);
        for &w in words {
            acc *= Natural::from(w);
        }
        return Ok(acc);
    }
    let (lo, hi) = words.split_at(words.len() / 2);
    go_on()?;
    let lo = tree(lo, go_on)?;
    let hi = tree(hi, go_on)?;
    go_on()?;
    Ok(lo * hi)
}

/// Packs prime powers `(p, e)` (meaning `p^e`) into as few `u64` words as a greedy left-to-right
/// pass allows: each word is a product of factors `p` that still fits 64 bits.
pub fn pack_words(powers: impl IntoIterator<Item = (u64, u64)>) -> Vec<u64> {
    let mut out = Vec::new();
    let mut acc: u64 = 1;
    for (p, e) in powers {
        for _ in 0..e {
            match acc.checked_mul(p) {
                Some(x) => acc = x,
                None => {
                    out.push(acc);
                    acc = p;
                }
            }
        }
    }
    if acc != 1 || out.is_empty() {
        out.push(acc);
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn tree_equals_left_to_right_product() {
        let words: Vec<u64> = (1..2000u64)
            .map(|i| i.wrapping_mul(0x9E37_79B9_7F4A_7C15) | 1)
            .collect();
        for len in [0, 1, 2, 15, 16, 17, 100, 1999] {
            let mut want = Natural::from(1u64);
            for &w in &words[..len] {
                want *= Natural::from(w);
            }
            assert_eq!(product_tree(&words[..len]), want, "len = {len}");
        }
    }

    #[test]
    fn a_stopped_tree_gives_no_product() {
        use std::cell::Cell;
        let words: Vec<u64> = (1..5000u64).map(|i| i | 1).collect();
        assert_eq!(
            product_tree_until(&words, &|| false),
            Ok(product_tree(&words))
        );
        assert_eq!(product_tree_until(&words, &|| true), Err(TreeStopped));
        // Stopped after some products: still no product.
        let asked = Cell::new(0u32);
        let late = || {
            asked.set(asked.get() + 1);
            asked.get() > 100
        };
        assert_eq!(product_tree_until(&words, &late), Err(TreeStopped));
        assert_eq!(asked.get(), 101, "stops at the first yes");
        // Few words: no multiplication of subtrees, nothing to ask.
        assert_eq!(
            product_tree_until(&words[..16], &|| true),
            Ok(product_tree(&words[..16]))
        );
    }

    #[test]
    fn packing_keeps_the_product() {
        let powers = [(2u64, 70u64), (3, 41), (1_000_003, 3), (4_294_967_311, 2)];
        let words = pack_words(powers);
        assert!(words.len() < 70 + 41 + 3 + 2);
        let mut want = Natural::from(1u64);
        for (p, e) in powers {
            for _ in 0..e {
                want *= Natural::from(p);
            }
        }
        assert_eq!(product_tree(&words), want);
        assert_eq!(pack_words([]), vec![1]);
    }
}
