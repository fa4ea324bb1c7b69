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
//! | `error` | the typed errors of these checks |
//! | [`hasse`] | the Hasse diagram of a skeleton, for Graphviz |
//! | [`generators`] | the drawing of an explicit category: its generating arrows, the composites listed |
//! | [`theory`] | the theory-file kinds `transition_system`, `composite`, `block_model`, `coarse_grain` |
//! | [`scene`] | what `catcheck robot` checks: the scene of a theory file, and the answer |
//! | [`sizes`] | the sizes `catcheck mob` reports |
//! | [`read`] | reading theory files with the basic kinds and these (what the commands read) |
//! | [`thin_iso`] | the isomorphism and equivalence tests on preorders this module calls |
//!
//! Design decisions:
//! - A `Mob` is always a [`Preorder`](crate::core::Preorder) built from the step relation
//!   restricted to the states reachable from the initial state, by strongly connected components
//!   and reachability bitsets; it is never expanded into a table of arrows.
//! - Layering: the basic theory reader ([`crate::theory`]) knows nothing of this module; this
//!   module registers its kinds with it ([`kinds`]), and `catcheck check` asks each entry's kind
//!   for its summary and problems. This module uses [`crate::search`] (isomorphism and
//!   equivalence of preorders); nothing below it uses this module.
//! - Sizes are checked before anything is built: a limit on the number of states (the budget's
//!   state limit, [`crate::budget::Budget::states_limit`], set per call by `--max-states`)
//!   refuses, with the exact size, any transition system or block model above it. The limit
//!   travels with each call (in the budget the reader is given), never in a global; the
//!   default is [`DEFAULT_MAX_STATES`].
//! - Every functor this module derives (projections, coarse-graining, sections, witnesses) is
//!   handed to the checking core before it is reported; a witness the core rejects is
//!   [`MobError::WitnessRejected`], an error, never an answer.
//! - Results are typed values whose `serde::Serialize` form is the JSON of the commands
//!   ([`definitions::Verdict`], [`scene::RobotAnswer`], [`sizes::MobSize`]); the command line
//!   serializes and prints them, the library builds no JSON.

pub mod block;
pub mod coarse;
pub mod composite;
pub mod critical;
pub mod definitions;
pub(crate) mod error;
pub mod generators;
pub mod hasse;
pub mod read;
pub mod scene;
pub mod section;
pub mod sizes;
pub mod system;
pub mod theory;
pub mod thin_iso;

pub use block::{BlockError, BlockModel, Ranker};
pub use composite::{Composite, Part};
pub use definitions::{robot_report, RobotReport, Verdict};
pub use error::MobError;
pub use system::{Mob, SystemError, TransitionSystem};
pub use theory::kinds;

/// The default limit on the number of states of a transition system or block model that is
/// built (one million: about 0.5 GiB for a block model with `B = M = 16`, see BENCHMARKS.md):
/// the budget's, [`crate::budget::DEFAULT_MAX_STATES`].
pub use crate::budget::DEFAULT_MAX_STATES;
