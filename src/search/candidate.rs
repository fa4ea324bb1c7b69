//! Whether a *given* functor is an equivalence, with the quasi-inverse and the natural
//! isomorphisms built from it and re-checked by the core.
//!
//! A functor is an equivalence exactly when it is full, faithful and essentially surjective
//! (docs/semantics.md section 2). Theory files often name the functor they mean (the coarse-graining of
//! the block model, a projection of a composite): `catcheck equivalence` reports whether that
//! candidate is itself an equivalence, and uses it for the witness when it is.
//!
//! Explicit categories: for a full and faithful `F: C → D` that is essentially surjective, choose
//! for each object `d` of `D` an object `G d` of `C` and an isomorphism `u_d: F G d → d` (the
//! identity when `d` is itself an image). Then `G g = F⁻¹(u_{d'}⁻¹ ∘ g ∘ u_d)` for `g: d → d'`
//! (unique by full faithfulness), `ε_d = u_d`, and `η_X = F⁻¹(u_{F X}⁻¹)`: `X → G F X`. All of it is
//! re-checked by [`check_equivalence`].

use crate::core::explicit::FiniteCategory;
use crate::core::functor::{
    check_equivalence, check_functor, inverse, EquivalenceWitness, Functor, NaturalTransformation,
};
use crate::core::ids::{ArrowId, ObjId};
use crate::core::thin::Preorder;
use crate::core::thin_functor::{check_thin_equivalence, MonotoneMap};
use hashbrown::HashMap;

/// Whether the functor `f: c → d` between explicit categories is an equivalence: `Ok` with a
/// witness re-checked by the core, or why not (not a functor, not faithful, not full, not
/// essentially surjective), naming the objects and arrows concerned.
///
/// Complexity: `O(Σ_{X,Y} |C(X, Y)| + |D₀|·|C₀|·h)` with `h` the largest hom-set.
pub fn explicit_functor_is_equivalence(
    c: &FiniteCategory,
    d: &FiniteCategory,
    f: &Functor,
) -> Result<EquivalenceWitness, String> {
    if let Some(v) = check_functor(c, d, f, 1).into_iter().next() {
        return Err(format!("not a functor: {}", v.describe(c, d, f)));
    }
    // Faithful and full: F restricted to each hom-set is a bijection onto the image hom-set.
    for x in c.objects() {
        for y in c.objects() {
            let (fx, fy) = (f.objects[x.index()], f.objects[y.index()]);
            let mut seen: HashMap<ArrowId, ArrowId> = HashMap::new();
            for a in c.hom(x, y) {
                let img = f.arrows[a.index()];
                if let Some(b) = seen.insert(img, a) {
                    return Err(format!(
                        "not faithful: {} and {} both go to {}",
                        c.arrow_name(b),
                        c.arrow_name(a),
                        d.arrow_name(img)
                    ));
                }
            }
            for g in d.hom(fx, fy) {
                if !seen.contains_key(&g) {
                    return Err(format!(
                        "not full: {}: F{} → F{} is the image of no arrow {} → {}",
                        d.arrow_name(g),
                        c.object_name(x),
                        c.object_name(y),
                        c.object_name(x),
                        c.object_name(y)
                    ));
                }
            }
        }
    }
    // Essentially surjective: each d gets an object G d and an iso u_d: F G d → d.
    let mut image_of: Vec<Option<ObjId>> = vec![None; d.n_objects()];
    for x in c.objects() {
        image_of[f.objects[x.index()].index()].get_or_insert(x);
    }
    let mut g_obj = Vec::with_capacity(d.n_objects());
    let mut u = Vec::with_capacity(d.n_objects());
    for y in d.objects() {
        if let Some(x) = image_of[y.index()] {
            g_obj.push(x);
            u.push(d.identity(y));
            continue;
        }
        let found = c.objects().find_map(|x| {
            let fx = f.objects[x.index()];
            d.hom(fx, y)
                .find(|&a| inverse(d, a).is_some())
                .map(|a| (x, a))
        });
        match found {
            Some((x, a)) => {
                g_obj.push(x);
                u.push(a);
            }
            None => {
                return Err(format!(
                    "not essentially surjective: {} is isomorphic to no image",
                    d.object_name(y)
                ))
            }
        }
    }
    // Preimage of an arrow F X → F Y, looked up among the arrows X → Y.
    let pre = |x: ObjId, y: ObjId, g: ArrowId| -> Option<ArrowId> {
        c.hom(x, y).find(|&a| f.arrows[a.index()] == g)
    };
    let mut g_arr = Vec::with_capacity(d.n_arrows());
    for g in d.arrows() {
        let (s, t) = (d.dom(g), d.cod(g));
        let us = u[s.index()];
        let ut_inv = inverse(d, u[t.index()]).ok_or("bug: a chosen isomorphism has no inverse")?;
        let conj = d
            .compose(g, us)
            .and_then(|x| d.compose(ut_inv, x))
            .ok_or("bug: composites of a valid category are defined")?;
        let a = pre(g_obj[s.index()], g_obj[t.index()], conj)
            .ok_or("bug: full functor without a preimage")?;
        g_arr.push(a);
    }
    let backward = Functor {
        objects: g_obj,
        arrows: g_arr,
    };
    let mut eta = Vec::with_capacity(c.n_objects());
    for x in c.objects() {
        let fx = f.objects[x.index()];
        let inv = inverse(d, u[fx.index()]).ok_or("bug: a chosen isomorphism has no inverse")?;
        let gfx = backward.objects[fx.index()];
        eta.push(pre(x, gfx, inv).ok_or("bug: full functor without a preimage")?);
    }
    let w = EquivalenceWitness {
        forward: f.clone(),
        backward,
        unit: NaturalTransformation { components: eta },
        counit: NaturalTransformation { components: u },
    };
    check_equivalence(c, d, &w)
        .map_err(|e| format!("bug: the witness built from the candidate fails the core: {e}"))?;
    Ok(w)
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
    use crate::core::ids::ObjId;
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
