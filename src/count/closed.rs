//! The closed forms for any number of areas `M` (not only the powers of two of a
//! [`BlockModel`](super::BlockModel)), computed the plain way: two separate binomials, no
//! division. The exact method is tested against these, and these against [`brute`](super::brute)
//! enumeration.
//!
//! # Arguments
//! `areas` (`M`), `blocks` (`B`). `M = 0` has the one empty arrangement when `B = 0` and none
//! otherwise, and no move.
//!
//! # Returns
//! `C(B + M - 1, M - 1)` and `2 (M - 1) · C(B + M - 2, M - 1)`.
//!
//! # Complexity
//! That of [`binomial`] with top `B + M - 1`: callers keep it small.
//!
//! # Example
//! ```
//! use catcheck::count::closed;
//! assert_eq!(closed::states(3, 2).to_string(), "6");
//! assert_eq!(closed::transitions(3, 2).to_string(), "12");
//! ```

use super::exact::binomial;
use malachite_nz::natural::Natural;

/// `C(B + M - 1, M - 1)`, the number of arrangements of `blocks` blocks over `areas` areas.
pub fn states(areas: u64, blocks: u64) -> Natural {
    if areas == 0 {
        return Natural::from(u64::from(blocks == 0));
    }
    binomial(blocks + areas - 1, areas - 1)
}

/// `2 (M - 1) · C(B + M - 2, M - 1)`, the number of (state, move) pairs.
pub fn transitions(areas: u64, blocks: u64) -> Natural {
    if areas <= 1 || blocks == 0 {
        return Natural::from(0u64);
    }
    Natural::from(2 * (areas - 1)) * binomial(blocks + areas - 2, areas - 1)
}
