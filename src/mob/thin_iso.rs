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
/// Fullness without the quadratic loop: let `π` send a component of `p` to the component of
/// its image. A full functor reflects isomorphism, so `π` must be injective; then, since a
/// functor maps the up-set of `c` into the up-set of `π c`, `F` is full exactly when the up-set of
/// `c` has as many components as the up-set of `π c` has components in the image of `π`.
///
/// Complexity: `O(n + k_p · k_q / 64)` for `k_p`, `k_q` components.
pub fn thin_functor_is_equivalence(
    p: &Preorder,
    q: &Preorder,
    f: &MonotoneMap,
) -> Result<MonotoneMap, String> {
    use bitvec::prelude::*;
    let (kp, kq) = (p.n_components(), q.n_components());
    let rep = |c: usize| p.members(c)[0];
    let pi: Vec<usize> = (0..kp)
        .map(|c| q.component(f.objects[rep(c).index()]))
        .collect();
    let not_full = |x: ObjId, y: ObjId| {
        format!(
            "not full: F {} ≤ F {} but not {} ≤ {}",
            p.object_name(x),
            p.object_name(y),
            p.object_name(x),
            p.object_name(y)
        )
    };
    let mut back: Vec<Option<usize>> = vec![None; kq];
    for (c, &e) in pi.iter().enumerate() {
        if let Some(d) = back[e] {
            // F c ≅ F d but c, d are different components: one direction fails.
            let (x, y) = if p.component_le(c, d) { (d, c) } else { (c, d) };
            return Err(not_full(rep(x), rep(y)));
        }
        back[e] = Some(c);
    }
    let mut image: BitVec = bitvec![0; kq];
    for &e in &pi {
        image.set(e, true);
    }
    for (c, &e) in pi.iter().enumerate() {
        let mut up = q.reachable_components(e).to_bitvec();
        up &= &image;
        if up.count_ones() != p.reachable_components(c).count_ones() {
            // A functor maps up-sets into up-sets, so a count mismatch has a witness.
            return Err(up
                .iter_ones()
                .filter_map(|e| back[e])
                .find(|&d| !p.component_le(c, d))
                .map(|d| not_full(rep(c), rep(d)))
                .unwrap_or_else(|| "not a functor: it does not map up-sets into up-sets".into()));
        }
    }
    // G y: a preimage of y itself when there is one (then F G y = y), else of an isomorphic one.
    let mut hit: Vec<Option<ObjId>> = vec![None; kq];
    let mut exact: Vec<Option<ObjId>> = vec![None; q.n_objects()];
    for x in p.objects() {
        let y = f.objects[x.index()];
        hit[q.component(y)].get_or_insert(x);
        exact[y.index()].get_or_insert(x);
    }
    let mut g = Vec::with_capacity(q.n_objects());
    for y in q.objects() {
        match exact[y.index()].or(hit[q.component(y)]) {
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
