//! The reference count: enumerate every arrangement and every move of the block model.
//!
//! The obvious loops, for the tests to hold the closed forms to: every arrangement
//! `(c_1, ..., c_M)` with sum `B` is generated once (in lexicographic order), and from each
//! every move `i → i ± 1` with `c_i ≥ 1` is applied and its target arrangement built. The
//! targets of one state are checked to be pairwise different (no parallel moves), so the move
//! count is also the number of directed edges of the transition graph.
//!
//! # Arguments
//! `areas` (`M ≥ 1`), `blocks` (`B ≥ 0`), and a `limit` on the number of states.
//!
//! # Returns
//! `None` when there are more than `limit` states; otherwise the counts.
//!
//! # Complexity
//! `O(states · M)` time, `O(M)` memory beyond the targets of one state.
//!
//! # Example
//! ```
//! use catcheck::count::brute::enumerate;
//! let c = enumerate(8, 8, 10_000).unwrap();
//! assert_eq!((c.states, c.transitions, c.parallel_moves), (6435, 48048, 0));
//! ```

/// What the enumeration found.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct BruteCounts {
    /// Arrangements.
    pub states: u64,
    /// (state, legal move) pairs.
    pub transitions: u64,
    /// Moves from one state that reach the same target as another move from it (expected 0).
    pub parallel_moves: u64,
}

/// Enumerates the block model with `areas` areas and `blocks` blocks, up to `limit` states.
pub fn enumerate(areas: usize, blocks: u32, limit: u64) -> Option<BruteCounts> {
    assert!(areas >= 1, "at least one area");
    let mut c = vec![0u32; areas];
    let mut out = BruteCounts {
        states: 0,
        transitions: 0,
        parallel_moves: 0,
    };
    // First arrangement: everything in the last area.
    c[areas - 1] = blocks;
    let mut targets: Vec<Vec<u32>> = Vec::new();
    loop {
        out.states += 1;
        if out.states > limit {
            return None;
        }
        debug_assert_eq!(c.iter().sum::<u32>(), blocks);
        targets.clear();
        for i in 0..areas {
            if c[i] == 0 {
                continue;
            }
            for j in [i.wrapping_sub(1), i + 1] {
                if j < areas {
                    let mut t = c.clone();
                    t[i] -= 1;
                    t[j] += 1;
                    out.transitions += 1;
                    if targets.contains(&t) {
                        out.parallel_moves += 1;
                    }
                    targets.push(t);
                }
            }
        }
        if !next_arrangement(&mut c) {
            return Some(out);
        }
    }
}

/// Steps to the next arrangement with the same sum in lexicographic order; false after the last.
fn next_arrangement(c: &mut [u32]) -> bool {
    // The rightmost i < m - 1 whose suffix c[i + 1 ..] is positive gets one more block; the
    // rest of that suffix goes to the last area.
    let m = c.len();
    let mut i = m - 1;
    let mut suffix = c[m - 1];
    loop {
        if i == 0 {
            return false;
        }
        i -= 1;
        if suffix > 0 {
            // Move one unit into position i, put the rest of the suffix at the end.
            c[i] += 1;
            for x in c.iter_mut().skip(i + 1) {
                *x = 0;
            }
            c[m - 1] = suffix - 1;
            return true;
        }
        suffix += c[i];
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn tiny_cases_by_hand() {
        // One area: one state, no move.
        assert_eq!(enumerate(1, 5, 10).unwrap().states, 1);
        assert_eq!(enumerate(1, 5, 10).unwrap().transitions, 0);
        // Two areas, one block: (0,1) and (1,0), one move each.
        let c = enumerate(2, 1, 10).unwrap();
        assert_eq!((c.states, c.transitions), (2, 2));
        // No blocks: one state, no move.
        let c = enumerate(4, 0, 10).unwrap();
        assert_eq!((c.states, c.transitions), (1, 0));
        // Three areas, two blocks: 6 states; moves: (2,0,0):1 (0,2,0):2 (0,0,2):1
        // (1,1,0):3 (1,0,1):2 (0,1,1):3 = 12.
        let c = enumerate(3, 2, 10).unwrap();
        assert_eq!((c.states, c.transitions), (6, 12));
        assert!(enumerate(3, 2, 5).is_none());
    }
}
