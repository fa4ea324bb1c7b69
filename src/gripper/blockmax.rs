//! The maximum of the keys and its multiplicity, kept per block of keys: the structure that
//! finds the maximizing `(S, P)` without scanning every area every cycle.
//!
//! The flat key array (scale by scale, area by area) is cut into blocks of `b` keys
//! (`b` a power of two near `√K / 2`: 16 for the paper's `K = 504`); each block keeps its maximum
//! and how many of its keys attain it. A move changes the keys of a few short ranges (one per
//! scale), and only the blocks meeting them are recomputed. The global maximum and its count are
//! one pass over the `K / b` block summaries; [`BlockMax::select`] finds the `r`-th maximal key
//! in flat order, the same key a left-to-right scan would find, so the tie broken at random is
//! the reference tracker's.
//!
//! This replaced a max segment tree: with six scales a move updates six ranges, and the tree's
//! `2·log K` ancestors per range cost more than recomputing a 16-key block (measured with
//! callgrind: 4.3k against well under 1k instructions per cycle).
//!
//! Complexity: `O(b)` per touched block, `O(K / b)` for the maximum, `O(K / b + b)` to select.

/// Block maxima with counts (see the module doc).
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct BlockMax {
    shift: u32,
    max: Vec<i64>,
    cnt: Vec<u32>,
}

impl BlockMax {
    /// Summaries of `keys`.
    pub fn new(keys: &[i64]) -> BlockMax {
        let k = keys.len().max(1);
        let root = (k as f64).sqrt() / 2.0;
        let b = (root.ceil() as usize).max(4).next_power_of_two();
        let shift = b.trailing_zeros();
        let nb = k.div_ceil(b);
        let mut me = BlockMax {
            shift,
            max: vec![i64::MIN; nb],
            cnt: vec![0; nb],
        };
        if !keys.is_empty() {
            me.update(keys, 0, keys.len() - 1);
        }
        me
    }

    /// Recomputes the blocks that meet `lo..=hi`.
    pub fn update(&mut self, keys: &[i64], lo: usize, hi: usize) {
        for blk in (lo >> self.shift)..=(hi >> self.shift) {
            let start = blk << self.shift;
            let end = (start + (1 << self.shift)).min(keys.len());
            let (mut m, mut c) = (i64::MIN, 0u32);
            for &v in &keys[start..end] {
                if v > m {
                    m = v;
                    c = 1;
                } else if v == m {
                    c += 1;
                }
            }
            self.max[blk] = m;
            self.cnt[blk] = c;
        }
    }

    /// Sets `keys[i] = v` and keeps the block summary: `O(1)` unless the block loses its only
    /// maximal key, in which case the block is rescanned.
    #[inline]
    pub fn set(&mut self, keys: &mut [i64], i: usize, v: i64) {
        let old = keys[i];
        if old == v {
            return;
        }
        keys[i] = v;
        let blk = i >> self.shift;
        let m = self.max[blk];
        if v > m {
            self.max[blk] = v;
            self.cnt[blk] = 1;
        } else if v == m {
            self.cnt[blk] += 1;
        } else if old == m {
            if self.cnt[blk] > 1 {
                self.cnt[blk] -= 1;
            } else {
                self.update(keys, i, i);
            }
        }
    }

    /// The maximum key and how many keys attain it.
    pub fn best(&self) -> (i64, u32) {
        let m = self.max.iter().copied().max().unwrap_or(i64::MIN);
        let c = self
            .max
            .iter()
            .zip(&self.cnt)
            .filter(|(&v, _)| v == m)
            .map(|(_, &c)| c)
            .sum();
        (m, c)
    }

    /// The flat index of the `r`-th (0-based, left to right) key attaining the maximum `best`
    /// (as returned by [`BlockMax::best`]).
    pub fn select(&self, keys: &[i64], best: i64, mut r: u32) -> usize {
        let m = best;
        for (blk, (&v, &c)) in self.max.iter().zip(&self.cnt).enumerate() {
            if v != m {
                continue;
            }
            if r < c {
                let start = blk << self.shift;
                let end = (start + (1 << self.shift)).min(keys.len());
                for (i, &k) in keys[start..end].iter().enumerate() {
                    if k == m {
                        if r == 0 {
                            return start + i;
                        }
                        r -= 1;
                    }
                }
            }
            r -= c;
        }
        0
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::{Rng, SeedableRng};

    #[test]
    fn blocks_agree_with_a_scan() {
        let mut rng = rand::rngs::StdRng::seed_from_u64(3);
        for len in [1usize, 2, 5, 17, 504, 2047] {
            let mut keys: Vec<i64> = (0..len).map(|_| rng.gen_range(0..6)).collect();
            let mut t = BlockMax::new(&keys);
            for _ in 0..200 {
                let lo = rng.gen_range(0..len);
                let hi = rng.gen_range(lo..len.min(lo + 40));
                if rng.gen_bool(0.5) {
                    for k in &mut keys[lo..=hi] {
                        *k = rng.gen_range(0..6);
                    }
                    t.update(&keys, lo, hi);
                } else {
                    for i in lo..=hi {
                        t.set(&mut keys, i, rng.gen_range(0..6));
                    }
                }
                let best = *keys.iter().max().unwrap();
                let at: Vec<usize> = (0..len).filter(|&i| keys[i] == best).collect();
                assert_eq!(t.best(), (best, at.len() as u32));
                for (r, &i) in at.iter().enumerate() {
                    assert_eq!(t.select(&keys, best, r as u32), i);
                }
            }
        }
    }
}
