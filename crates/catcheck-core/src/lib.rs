//! The checking kernel of catcheck: finite categories, functors, natural transformations, the
//! checks of docs/semantics.md sections 1 and 2, and the verifier of certificates.
//!
//! This is the code to audit in order to trust catcheck. It depends on no other part of
//! catcheck: everything above it (search, skeletons, generators, the simulator) hands its
//! answers here to be checked, never the reverse. The reference checks are the plain loops of
//! the definitions, so that they can be trusted by reading them; the faster checks beside them
//! (Light's associativity test, monotonicity on generating edges) are tested against them.
//! Nothing unknown or unchecked in a witness is ever accepted: a wrong length, an
//! out-of-range id or an unknown key is a rejection. The crate's README gives the trust
//! argument file by file.
//!
//! ```
//! use catcheck_core::{
//!     check_functor, check_isomorphism, ArrowId, Category, FiniteCategory, Functor, IsoWitness,
//!     ObjId,
//! };
//! let (x, id, s) = (ObjId::from_u32(0), ArrowId::from_u32(0), ArrowId::from_u32(1));
//! // Z/2 as a category: one object, its identity (arrow 0) and an involution s (arrow 1).
//! let mut table = FiniteCategory::new(1, vec![x, x], vec![x, x], vec![id]).unwrap();
//! table.fill_identity_composites(); // 1∘f = f = f∘1
//! table.set_composite(s, s, id).unwrap(); // s∘s = 1
//! // Only a successful axiom check makes a `Category`.
//! let z2 = Category::new(table.clone()).expect("Z/2 is a category");
//!
//! // The identity functor, and the map sending s to the identity, are functors Z/2 → Z/2 ...
//! let identity = Functor { objects: vec![x], arrows: vec![id, s] };
//! let trivial = Functor { objects: vec![x], arrows: vec![id, id] };
//! assert!(check_functor(&z2, &z2, &identity, 1).is_empty());
//! assert!(check_functor(&z2, &z2, &trivial, 1).is_empty());
//! // ... the first is an isomorphism, the second is not: G∘F is not the identity.
//! let iso = IsoWitness { forward: identity.clone(), backward: identity };
//! assert!(check_isomorphism(&z2, &z2, &iso).is_ok());
//! let not_iso = IsoWitness { forward: trivial.clone(), backward: trivial };
//! assert!(check_isomorphism(&z2, &z2, &not_iso).is_err());
//!
//! // A table that breaks an axiom is refused, with its counterexample.
//! let mut broken = FiniteCategory::new(1, vec![x, x], vec![x, x], vec![id]).unwrap();
//! broken.fill_identity_composites();
//! broken.set_composite(s, s, s).unwrap(); // s∘s = s: fine (an idempotent) ...
//! assert!(Category::new(broken).is_ok());
//! let mut broken = FiniteCategory::new(1, vec![x, x], vec![x, x], vec![id]).unwrap();
//! broken.set_composite(s, s, id).unwrap(); // ... but with no unit composites filled in,
//! let e = Category::new(broken).unwrap_err(); // 1∘s is missing.
//! assert_eq!(e.report.violations[0].kind(), "missing_composite");
//! ```
//!
//! | module | what |
//! |---|---|
//! | [`ids`] | `ObjId`, `ArrowId`: small `u32` ids |
//! | [`explicit`] | `FiniteCategory`: an explicit composition table, possibly invalid |
//! | [`axioms`] | `check_category`: the axioms, by the reference loop or Light's test |
//! | [`category`] | `Category`: a table the check accepted; `Checked` for either kind |
//! | [`thin`] | `Preorder`: thin categories as reachability bitsets |
//! | [`functor`] | functors, natural transformations, isomorphism and equivalence witnesses |
//! | [`thin_functor`] | the same between thin categories (monotone maps) |
//! | [`universal`] | cones, limits and colimits; greatest lower bounds; Galois connections |
//! | [`certificate`] | `verify`: re-checking a certificate file with this crate alone |
//! | [`json`] | the one JSON reader (a compact tape, strict: duplicate keys, size limits), shared with the library's theory reader |

#![forbid(unsafe_code)]
#![deny(missing_docs)]
// The reference checks are written as the plain index loops of the definitions, on purpose.
#![allow(clippy::needless_range_loop)]

pub mod axioms;
pub mod category;
pub mod certificate;
pub mod explicit;
pub mod functor;
pub mod ids;
pub mod json;
pub mod thin;
pub mod thin_functor;
pub mod universal;

pub use axioms::{check_category, check_category_until, AssocMethod, Report, Stopped, Violation};
pub use category::{Category, Checked, InvalidCategory};
pub use explicit::{BuildError, FiniteCategory};
pub use functor::{
    check_equivalence, check_equivalence_until, check_functor, check_functor_until,
    check_isomorphism, check_isomorphism_until, check_natural, check_natural_until, CheckStopped,
    EquivalenceWitness, Functor, FunctorViolation, IsoWitness, NaturalTransformation,
    NaturalityViolation, WitnessError,
};
pub use ids::{ArrowId, ObjId};
pub use thin::{Preorder, ThinError};
pub use thin_functor::{
    check_monotone, check_monotone_until, check_thin_equivalence, check_thin_equivalence_until,
    check_thin_isomorphism, check_thin_isomorphism_until, check_thin_natural,
    check_thin_natural_until, MonotoneMap, ThinViolation,
};
pub use universal::{
    check_adjunction, check_adjunction_until, check_cone, check_galois, check_limit,
    check_thin_limit, Cone, ConeViolation, GaloisViolation, Side, ThinLimitViolation,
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
