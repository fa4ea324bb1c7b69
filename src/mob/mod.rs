//! Categories of mobility (docs/semantics.md sections 3 and 4): transition systems and their `Mob`, the
//! block model of Fig. 4E, coarse-graining, composite systems with projections, and the paper's
//! Definitions 9-14.
//!
//! | file | concept |
//! |---|---|
//! | [`system`] | a transition system and its category of mobility `Mob_φ` |
//! | [`block`] | the block model, with combinatorial ranking of arrangements |
//! | [`coarse`] | coarse-graining from scale `S` to `S + 1`, a functor checked by the core |
//! | [`composite`] | composite systems, parts, projection functors |
//! | [`section`] | Definition 9: sections of a projection (control) |
//! | [`critical`] | Definitions 12 and 13: critical states, effectiveness |
//! | [`definitions`] | Definitions 9-14 together, as `catcheck robot` reports them |
//! | [`hasse`] | the Hasse diagram of a skeleton, for Graphviz |
//! | [`theory`] | the theory-file kinds `transition_system`, `composite`, `block_model`, `coarse_grain` |
//! | [`thin_iso`] | the isomorphism and equivalence tests on preorders this module calls |
//!
//! Design decisions:
//! - A `Mob` is always a [`Preorder`](crate::core::Preorder) built from the step relation
//!   restricted to the states reachable from the initial state, by strongly connected components
//!   and reachability bitsets; it is never expanded into a table of arrows.
//! - Sizes are checked before anything is built: a process-wide limit on the number of states
//!   ([`max_states`], set by `--max-states`) refuses, with the exact size, any transition system or
//!   block model above it. The limit is process-wide (an atomic) because theory files are read by
//!   every command through one reader whose signature does not carry limits; the default is
//!   [`DEFAULT_MAX_STATES`].
//! - Every functor this module derives (projections, coarse-graining, sections, witnesses) is
//!   handed to the checking core before it is reported.

pub mod block;
pub mod coarse;
pub mod composite;
pub mod critical;
pub mod definitions;
pub mod hasse;
pub mod section;
pub mod system;
pub mod theory;
pub mod thin_iso;

use std::sync::atomic::{AtomicUsize, Ordering};

pub use block::{BlockError, BlockModel, Ranker};
pub use composite::{Composite, Part};
pub use definitions::{robot_report, RobotReport, Verdict};
pub use system::{Mob, SystemError, TransitionSystem};

/// The default limit on the number of states of a transition system or block model that is
/// built (one million: about 0.5 GiB for a block model with `B = M = 16`, see the README).
pub const DEFAULT_MAX_STATES: usize = 1_000_000;

static MAX_STATES: AtomicUsize = AtomicUsize::new(DEFAULT_MAX_STATES);

/// The current limit on the number of states built (process-wide).
pub fn max_states() -> usize {
    MAX_STATES.load(Ordering::Relaxed)
}

/// Sets the limit on the number of states built (process-wide; `--max-states`).
pub fn set_max_states(n: usize) {
    MAX_STATES.store(n, Ordering::Relaxed);
}
