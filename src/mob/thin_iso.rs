//! The isomorphism and equivalence tests on preorders used by this module: those of
//! [`crate::search`] (isomorphism of the condensation posets with component sizes as
//! colours, equivalence as isomorphism of the posets, colour refinement then backtracking), with
//! the three-way [`Decision`] answer, and [`thin_functor_is_equivalence`], which decides whether
//! a *given* functor of thin categories is an equivalence (full, faithful, essentially
//! surjective) and returns a quasi-inverse that the core re-checks.

use super::MobError;
use crate::core::thin::Preorder;
use crate::core::thin_functor::MonotoneMap;
pub use crate::search::iso::Decision;
pub use crate::search::Budget;

/// Decides `p ≅ q` (witness re-checked by the core); `Err` only when the search fails (its
/// witness rejected by the core: an internal error).
pub fn thin_isomorphism(
    p: &Preorder,
    q: &Preorder,
    budget: &Budget,
) -> Result<Decision<(MonotoneMap, MonotoneMap)>, MobError> {
    crate::search::iso::thin_isomorphism(p, q, budget)
        .map(|a| a.decision)
        .map_err(MobError::Search)
}

/// Decides `p ≃ q` (witness re-checked by the core); `Err` only when the search fails.
pub fn thin_equivalence(
    p: &Preorder,
    q: &Preorder,
    budget: &Budget,
) -> Result<Decision<(MonotoneMap, MonotoneMap)>, MobError> {
    crate::search::equivalence::thin_equivalence(p, q, budget)
        .map(|a| a.decision)
        .map_err(MobError::Search)
}

/// Whether the given map is an equivalence: the quasi-inverse, re-checked by the core, or why
/// not (see [`crate::search::candidate`]).
pub use crate::search::candidate::{
    thin_functor_is_equivalence, thin_functor_is_equivalence_until, CandidateError,
};
