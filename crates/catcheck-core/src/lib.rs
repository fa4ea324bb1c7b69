//! The checking kernel of catcheck: finite categories, functors, natural transformations, and
//! the checks of docs/semantics.md sections 1 and 2.
//!
//! This crate depends on no other part of catcheck. Everything above it (search,
//! skeletons, generators, the simulator) hands its answers here to be checked, never the
//! reverse. The reference checks are the obvious loops over the definitions, so that they can be
//! trusted by reading them; the faster checks beside them (Light's associativity test,
//! monotonicity on generating edges) are tested against the reference ones. Nothing unknown in a
//! witness is ever accepted: a wrong length or an out-of-range id is a violation.

#![deny(missing_docs)]
// The reference checks are written as the plain index loops of the definitions, on purpose.
#![allow(clippy::needless_range_loop)]

pub mod axioms;
pub mod category;
pub mod explicit;
pub mod functor;
pub mod ids;
pub mod thin;
pub mod thin_functor;

pub use axioms::{check_category, AssocMethod, Report, Violation};
pub use category::{Category, Checked, InvalidCategory};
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

/// A borrowed view of a finite category in either representation (what [`AnyCategory`] holds,
/// without copying it: a category of mobility can have millions of objects).
#[derive(Debug, Clone, Copy)]
pub enum CategoryRef<'a> {
    /// An explicit composition table.
    Explicit(&'a FiniteCategory),
    /// A thin category stored as a preorder.
    Thin(&'a Preorder),
}

impl CategoryRef<'_> {
    /// The number of objects.
    pub fn n_objects(&self) -> usize {
        match self {
            CategoryRef::Explicit(c) => c.n_objects(),
            CategoryRef::Thin(p) => p.n_objects(),
        }
    }

    /// The name of object `x`.
    pub fn object_name(&self, x: ObjId) -> String {
        match self {
            CategoryRef::Explicit(c) => c.object_name(x).into_owned(),
            CategoryRef::Thin(p) => p.object_name(x).into_owned(),
        }
    }

    /// "explicit" or "thin".
    pub fn kind(&self) -> &'static str {
        match self {
            CategoryRef::Explicit(_) => "explicit",
            CategoryRef::Thin(_) => "thin",
        }
    }

    /// An owned copy.
    pub fn to_owned(&self) -> AnyCategory {
        match self {
            CategoryRef::Explicit(c) => AnyCategory::Explicit((*c).clone()),
            CategoryRef::Thin(p) => AnyCategory::Thin((*p).clone()),
        }
    }
}

impl AnyCategory {
    /// A borrowed view.
    pub fn view(&self) -> CategoryRef<'_> {
        match self {
            AnyCategory::Explicit(c) => CategoryRef::Explicit(c),
            AnyCategory::Thin(p) => CategoryRef::Thin(p),
        }
    }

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
