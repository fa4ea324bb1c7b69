//! The isomorphism and equivalence tests on preorders used by this module: those of
//! [`crate::search`] (issue 4: isomorphism of the condensation posets with component sizes as
//! colours, equivalence as isomorphism of the posets, colour refinement then backtracking), with
//! the three-way [`Decision`] answer, and [`thin_functor_is_equivalence`], which decides whether
//! a *given* functor of thin categories is an equivalence (full, faithful, essentially
//! surjective) and returns a quasi-inverse that the core re-checks.

use crate::core::ids::ObjId;
use crate::core::thin::Preorder;
use crate::core::thin_functor::{check_thin_equivalence, MonotoneMap};
pub use crate::search::iso::Decision;
pub use crate::search::Budget;

/// Decides `p ≅ q` (witness re-checked by the core); `Err` only for a failed re-check (a bug).
pub fn thin_isomorphism(
    p: &Preorder,
    q: &Preorder,
    budget: &Budget,
) -> Result<Decision<(MonotoneMap, MonotoneMap)>, String> {
    crate::search::iso::thin_isomorphism(p, q, budget).map(|a| a.decision)
}

/// Decides `p ≃ q` (witness re-checked by the core); `Err` only for a failed re-check (a bug).
pub fn thin_equivalence(
    p: &Preorder,
    q: &Preorder,
    budget: &Budget,
) -> Result<Decision<(MonotoneMap, MonotoneMap)>, String> {
    crate::search::equivalence::thin_equivalence(p, q, budget).map(|a| a.decision)
}

/// Whether the functor `f: p → q` (already checked monotone) is an equivalence: `Ok(G)` with a
/// quasi-inverse re-checked by the core, or why not: not full (`x`, `y` with `F x ≤ F y` but not
/// `x ≤ y`; faithfulness is automatic between thin categories) or not essentially surjective
/// (an object of `q` isomorphic to no image).
///
/// Complexity: `O(k²)` for `k` components of `p` (fullness only depends on components), `O(n)`
/// for the rest.
pub fn thin_functor_is_equivalence(
    p: &Preorder,
    q: &Preorder,
    f: &MonotoneMap,
) -> Result<MonotoneMap, String> {
    let k = p.n_components();
    let rep = |c: usize| p.members(c)[0];
    for c in 0..k {
        for d in 0..k {
            let (x, y) = (rep(c), rep(d));
            if !p.component_le(c, d) && q.le(f.objects[x.index()], f.objects[y.index()]) {
                return Err(format!(
                    "not full: F {} ≤ F {} but not {} ≤ {}",
                    p.object_name(x),
                    p.object_name(y),
                    p.object_name(x),
                    p.object_name(y)
                ));
            }
        }
    }
    let mut hit: Vec<Option<ObjId>> = vec![None; q.n_components()];
    for x in p.objects() {
        let d = q.component(f.objects[x.index()]);
        hit[d].get_or_insert(x);
    }
    let mut g = Vec::with_capacity(q.n_objects());
    for y in q.objects() {
        match hit[q.component(y)] {
            Some(x) => g.push(x),
            None => {
                return Err(format!(
                    "not essentially surjective: no object goes to one isomorphic to {}",
                    q.object_name(y)
                ))
            }
        }
    }
    let g = MonotoneMap { objects: g };
    check_thin_equivalence(p, q, f, &g)
        .map(|()| g.clone())
        .map_err(|e| format!("bug: {}", e.describe(p, q, f)))
}
