//! The gripper of Section 3 of the paper (docs/semantics.md section 5): simulation, the Fig. 4 panels,
//! the calibration of the height unit, and the transition systems that the simulator generates
//! for the categories of mobility.
//!
//! | file | what |
//! |---|---|
//! | `error` | every rejection, saying what and where |
//! | `target` | TARGET A and B (eq. 15), target files |
//! | `params` | parameters, validation, the exact integer model |
//! | `rng` | xoshiro256++ per run, seeded from `(seed, run)` |
//! | `sim` | STEPS 1-5, the incremental tracker of the fitting measure |
//! | `blockmax` | block maxima with tie counts: the maximizing `(S, P)` without a full scan |
//! | `reference` | the full-recomputation tracker the incremental one is tested against |
//! | `stats` | many runs over threads; exact sums over runs; progress |
//! | [`crossover`] | crossover cycles of `R_a` curves |
//! | [`fig4`] | the panels of Fig. 4 (CSV and SVG), exact block-model counts for panel E |
//! | [`mob`] | the branching transition system of all runs of a small gripper, as a theory file |
//! | [`accuracy`] | runs against standard error and time; incremental against full recomputation |
//! | [`calibrate`] | the height unit from the paper's crossovers |
//!
//! Design decisions are recorded in each module's doc; the central one (exact integer
//! arithmetic, so that ties are exact and incremental == full recomputation bit for bit) is in
//! `params`.

pub mod accuracy;
pub(crate) mod blockmax;
pub mod calibrate;
pub(crate) mod crossover;
pub(crate) mod error;
pub mod fig4;
pub mod mob;
pub(crate) mod params;
pub(crate) mod reference;
pub(crate) mod rng;
pub(crate) mod sim;
pub(crate) mod stats;
pub(crate) mod target;

pub use crossover::crossover;
pub use error::GripperError;
pub use params::{Model, Params, DEFAULT_UNIT, MAX_CYCLES, MAX_N, SUBUNITS};
pub use reference::FullRecompute;
pub use sim::{Fitness, Incremental, Move, Sim, Step};
pub use stats::{
    simulate, simulate_with, simulate_within, Keep, Progress, Stats, Tracker, CLOCK_EVERY_CYCLES,
    MAX_RUNS,
};
pub use target::{parse_profile, TargetKind};
