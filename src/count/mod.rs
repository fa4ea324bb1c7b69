//! Exact and approximate counts of the block model of Fig. 4E: states and transitions.
//!
//! # The model
//!
//! `N` pixels (a power of two) seen at scale `S` form `M = N / 2^S` areas in a line, numbered
//! `1..=M`; area `i` is adjacent to `i - 1` and `i + 1`. `B` identical blocks (the paper: `B = M`)
//! lie in the areas. A **state** is an arrangement `(c_1, ..., c_M)` of non-negative integers with
//! `c_1 + ... + c_M = B`. A **move** takes one block from an area `i` with `c_i ≥ 1` to an area `j`
//! adjacent to `i`.
//!
//! # The closed forms
//!
//! **States.** An arrangement is a word of `B` stars (blocks) and `M - 1` bars (walls between
//! areas), so (stars and bars)
//!
//! ```text
//! states(M, B) = C(B + M - 1, M - 1).
//! ```
//!
//! **Transitions.** Count the pairs (state, legal move). Group them by the move's ordered pair of
//! adjacent areas `(i → j)`; there are `2 (M - 1)` such pairs (each of the `M - 1` walls is crossed
//! leftwards or rightwards). For a fixed `(i → j)` the move is legal exactly in the states with
//! `c_i ≥ 1`, and taking one block out of area `i` is a bijection from those states onto the
//! arrangements of `B - 1` blocks over `M` areas, of which there are `C(B - 1 + M - 1, M - 1)`.
//! Hence
//!
//! ```text
//! transitions(M, B) = 2 (M - 1) · C(B + M - 2, M - 1).
//! ```
//!
//! (`C(a, b) = 0` for `b > a`, so `B = 0` gives no transition, and `M = 1` gives none either.)
//!
//! **A transition is a directed (state, move) pair.** Two different moves from one state lead to
//! two different states (the pair `(i, j)` can be read off the difference of the two arrangements),
//! so this is also the number of directed edges of the transition graph: no edge is counted twice,
//! identities are not counted, and `x → y` and `y → x` count as two. This is the reading that
//! reproduces the paper's figures: at `N = 1024` and `S = 7` (`M = B = 8`) it gives 6,435 states
//! and 48,048 transitions ("about `10^3` and `10^4`"); at `S = 3` (`M = B = 128`) about
//! `10^75.46` states and `10^77.57` transitions ("about `10^75` and `10^77`"). Counting undirected
//! edges would halve the transitions (24,024 at `S = 7`). The tests check both closed forms, and
//! the absence of parallel moves, against [`brute`] enumeration for every small `M` and `B`.
//!
//! **The identity the exact method uses.** With `a = B + M - 1` and `k = M - 1`,
//! `C(a - 1, k) = C(a, k) · (a - k) / a = C(a, k) · B / (B + M - 1)`, so
//!
//! ```text
//! transitions = states · 2 (M - 1) B / (B + M - 1)      (an exact division),
//! ```
//!
//! and one big binomial serves both counts.
//!
//! # The methods
//!
//! | method | module | result | cost at `M = B = 2^20` |
//! |---|---|---|---|
//! | exact (default) | `exact` | big integers: prime factorisation by Legendre's formula, a balanced product tree ([`product`]) | 0.15 s of CPU with both decimal conversions (BENCHMARKS.md) |
//! | `f64` | `float` | a floating-point product with a proven error bound; refuses with [`CountError::Overflow`] outside the `f64` range | overflows: transitions from `M = B = 512`, states from 1024 |
//! | `lgamma` | `lgamma` | `exp` of Stirling's series in a form where nothing cancels; never overflows, proven bound about `24 u ln C` | `O(1)`, proven relative-error bound 4.2e-9 |
//!
//! Approximate results are [`Estimate`]s: a natural logarithm, an upper bound on the relative
//! error, and never `inf` or `NaN`. [`count_by`] (in `by_method`) gives both counts by a
//! chosen method, as `catcheck count` prints them.
//!
//! # Example
//!
//! ```
//! use catcheck::count::{BlockModel, exact_counts};
//! let model = BlockModel::new(1024, 7, None).unwrap();
//! assert_eq!((model.areas(), model.blocks()), (8, 8));
//! let c = exact_counts(&model).unwrap();
//! assert_eq!(c.states.to_string(), "6435");
//! assert_eq!(c.transitions.to_string(), "48048");
//! ```

pub mod brute;
pub(crate) mod by_method;
pub mod closed;
pub(crate) mod estimate;
pub(crate) mod exact;
pub(crate) mod float;
pub(crate) mod lgamma;
mod model;
pub mod primes;
pub mod product;

pub use by_method::{count_by, Count, Observer, Quiet};
pub use estimate::Estimate;
pub use exact::{
    binomial, binomial_until, exact_counts, exact_counts_until, legendre, log10_natural,
    transitions_from_states, CountStopped, ExactCounts,
};
pub use float::{f64_counts, f64_states, f64_transitions};
pub use lgamma::{lgamma_counts, ln_gamma};
pub use model::{BlockModel, CountError, Method, MAX_EXACT_TOP, MAX_SIZE};

/// The two counts of a block model as approximations.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ApproxCounts {
    /// The number of states.
    pub states: Estimate,
    /// The number of transitions.
    pub transitions: Estimate,
}
