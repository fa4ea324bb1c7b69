//! The checking core: finite categories, functors, natural transformations, and the checks of
//! THEORY.md sections 1 and 2.
//!
//! This module tree depends on nothing else in the crate. Everything above it (search,
//! skeletons, generators, the simulator) hands its answers here to be checked, never the
//! reverse. The reference checks are the obvious loops over the definitions, so that they can be
//! trusted by reading them; the faster checks beside them (Light's associativity test,
//! monotonicity on generating edges) are tested against the reference ones. Nothing unknown in a
//! witness is ever accepted: a wrong length or an out-of-range id is a violation.

pub mod axioms;
pub mod explicit;
pub mod functor;
pub mod ids;
pub mod thin;
pub mod thin_functor;

pub use axioms::{check_category, AssocMethod, Report, Violation};
pub use explicit::{BuildError, FiniteCategory};
pub use functor::{
    check_equivalence, check_functor, check_isomorphism, check_natural, EquivalenceWitness,
    Functor, FunctorViolation, IsoWitness, NaturalTransformation, NaturalityViolation,
    WitnessError,
};
pub use ids::{ArrowId, ObjId};
pub use thin::{Preorder, ThinError};
pub use thin_functor::{
    check_monotone, check_thin_equivalence, check_thin_isomorphism, check_thin_natural,
    MonotoneMap, ThinViolation,
};

/// A finite category in either representation.
#[derive(Debug, Clone)]
pub enum AnyCategory {
    /// An explicit composition table.
    Explicit(FiniteCategory),
    /// A thin category stored as a preorder.
    Thin(Preorder),
}

impl AnyCategory {
    /// The number of objects.
    pub fn n_objects(&self) -> usize {
        match self {
            AnyCategory::Explicit(c) => c.n_objects(),
            AnyCategory::Thin(p) => p.n_objects(),
        }
    }

    /// The number of arrows, exactly.
    pub fn n_arrows(&self) -> num_bigint::BigUint {
        match self {
            AnyCategory::Explicit(c) => num_bigint::BigUint::from(c.n_arrows()),
            AnyCategory::Thin(p) => p.n_arrows(),
        }
    }

    /// "explicit" or "thin".
    pub fn kind(&self) -> &'static str {
        match self {
            AnyCategory::Explicit(_) => "explicit",
            AnyCategory::Thin(_) => "thin",
        }
    }
}
