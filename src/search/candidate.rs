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
//! re-checked by the kernel's [`check_equivalence`](crate::core::functor::check_equivalence).
//!
//! The functor given is checked by the kernel first
//! ([`check_functor`](crate::core::functor::check_functor),
//! [`check_monotone`](crate::core::thin_functor::check_monotone));
//! a map that is not a functor is [`CandidateError::NotAFunctor`].

use crate::core::functor::{
    check_equivalence_until, check_functor_until, inverse, EquivalenceWitness, Functor,
    NaturalTransformation,
};
use crate::core::ids::{ArrowId, ObjId};
use crate::core::thin::Preorder;
use crate::core::thin_functor::{check_monotone_until, check_thin_equivalence_until, MonotoneMap};
use crate::core::Category;
use hashbrown::HashMap;

/// The candidate checks ask their stop predicate every this many steps.
const STOP_EVERY: u64 = 4096;
use std::fmt;

/// Why a given functor is not an equivalence (each with the objects and arrows concerned, in
/// words), or why its witness could not be returned.
#[derive(Debug, Clone, PartialEq, Eq)]
#[non_exhaustive]
pub enum CandidateError {
    /// The map is not a functor (the kernel's first violation).
    NotAFunctor(String),
    /// Two arrows of one hom-set have the same image.
    NotFaithful(String),
    /// An arrow between images is the image of no arrow.
    NotFull(String),
    /// An object is isomorphic to no image.
    NotEssentiallySurjective(String),
    /// The quasi-inverse built was rejected by the kernel (an internal error).
    WitnessRejected(String),
    /// The stop predicate said stop before the answer (how far it got, in words): undecided.
    Stopped(String),
}

impl CandidateError {
    /// Whether this is an internal error (a failed re-check) rather than an answer.
    pub fn is_internal(&self) -> bool {
        matches!(self, CandidateError::WitnessRejected(_))
    }
}

impl fmt::Display for CandidateError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            CandidateError::NotAFunctor(s) => write!(f, "not a functor: {s}"),
            CandidateError::NotFaithful(s) => write!(f, "not faithful: {s}"),
            CandidateError::NotFull(s) => write!(f, "not full: {s}"),
            CandidateError::NotEssentiallySurjective(s) => {
                write!(f, "not essentially surjective: {s}")
            }
            CandidateError::Stopped(s) => write!(f, "undecided: stopped {s}"),
            CandidateError::WitnessRejected(s) => write!(
                f,
                "internal error: the witness built from the candidate fails the kernel's check: {s}"
            ),
        }
    }
}

impl std::error::Error for CandidateError {}

fn rejected(what: &str) -> CandidateError {
    CandidateError::WitnessRejected(what.to_string())
}

/// Whether the functor `f: c → d` between explicit categories is an equivalence: `Ok` with a
/// witness re-checked by the core, or why not (not a functor, not faithful, not full, not
/// essentially surjective), naming the objects and arrows concerned.
///
/// Complexity: `O(|C₁| + |D₁| · i)` hash look-ups, `i` the largest number of isomorphisms
/// out of an object of `D` (a fullness failure is found after at most `|C₁| + 1` look-ups of
/// the pairs of preimages of an arrow of `D`), plus the kernel's checks.
pub fn explicit_functor_is_equivalence(
    c: &Category,
    d: &Category,
    f: &Functor,
) -> Result<EquivalenceWitness, CandidateError> {
    explicit_functor_is_equivalence_until(c, d, f, &|| false)
}

/// [`explicit_functor_is_equivalence`], asking `stop` every few thousand steps (and in the
/// kernel's checks): [`CandidateError::Stopped`] when it says so.
pub(crate) fn explicit_functor_is_equivalence_until(
    c: &Category,
    d: &Category,
    f: &Functor,
    stop: &dyn Fn() -> bool,
) -> Result<EquivalenceWitness, CandidateError> {
    let stopped = |what: &str| CandidateError::Stopped(what.to_string());
    match check_functor_until(c, d, f, 1, stop) {
        Err(s) => {
            return Err(stopped(&format!(
                "in the kernel's check of the candidate: {s}"
            )))
        }
        Ok(v) => {
            if let Some(v) = v.into_iter().next() {
                return Err(CandidateError::NotAFunctor(v.describe(c, d, f)));
            }
        }
    }
    let mut steps = 0u64;
    let mut tick = |what: &str| -> Result<(), CandidateError> {
        steps += 1;
        if steps.is_multiple_of(STOP_EVERY) && stop() {
            return Err(stopped(what));
        }
        Ok(())
    };
    // Faithful: no two arrows X → Y with one image. `by_image[(X, Y, F a)] = a`.
    let mut by_image: HashMap<(ObjId, ObjId, ArrowId), ArrowId> =
        HashMap::with_capacity(c.n_arrows());
    for a in c.arrows() {
        tick("while checking that the candidate is faithful")?;
        let (x, y) = (c.dom(a), c.cod(a));
        let img = f.arrows[a.index()];
        if let Some(b) = by_image.insert((x, y, img), a) {
            return Err(CandidateError::NotFaithful(format!(
                "{} and {} both go to {}",
                c.arrow_name(b),
                c.arrow_name(a),
                d.arrow_name(img)
            )));
        }
    }
    // Full: every arrow g: F X → F Y is the image of an arrow X → Y, for every pair of
    // preimages X of dom g and Y of cod g. Each look-up that succeeds is an arrow of C, so a
    // failure is found after at most |C₁| + 1 of them.
    let mut preimages: Vec<Vec<ObjId>> = vec![Vec::new(); d.n_objects()];
    for x in c.objects() {
        preimages[f.objects[x.index()].index()].push(x);
    }
    for g in d.arrows() {
        let (s, t) = (d.dom(g), d.cod(g));
        for &x in &preimages[s.index()] {
            for &y in &preimages[t.index()] {
                tick("while checking that the candidate is full")?;
                if !by_image.contains_key(&(x, y, g)) {
                    return Err(CandidateError::NotFull(format!(
                        "{}: F{} → F{} is the image of no arrow {} → {}",
                        d.arrow_name(g),
                        c.object_name(x),
                        c.object_name(y),
                        c.object_name(x),
                        c.object_name(y)
                    )));
                }
            }
        }
    }
    // Essentially surjective: each d gets an object G d and an iso u_d: F G d → d, the
    // identity when d is an image, else an isomorphism into d from an image.
    let mut g_obj: Vec<Option<ObjId>> = preimages.iter().map(|p| p.first().copied()).collect();
    let mut u: Vec<Option<ArrowId>> = d
        .objects()
        .map(|y| g_obj[y.index()].map(|_| d.identity(y)))
        .collect();
    for a in d.arrows() {
        tick("while checking that the candidate is essentially surjective")?;
        let (s, t) = (d.dom(a), d.cod(a));
        if u[t.index()].is_none() && !preimages[s.index()].is_empty() && inverse(d, a).is_some() {
            g_obj[t.index()] = Some(preimages[s.index()][0]);
            u[t.index()] = Some(a);
        }
    }
    let mut g_objects = Vec::with_capacity(d.n_objects());
    let mut u_all = Vec::with_capacity(d.n_objects());
    for y in d.objects() {
        match (g_obj[y.index()], u[y.index()]) {
            (Some(x), Some(a)) => {
                g_objects.push(x);
                u_all.push(a);
            }
            _ => {
                return Err(CandidateError::NotEssentiallySurjective(format!(
                    "{} is isomorphic to no image",
                    d.object_name(y)
                )))
            }
        }
    }
    let (g_obj, u) = (g_objects, u_all);
    // Preimage of an arrow F X → F Y among the arrows X → Y (unique: faithful).
    let pre =
        |x: ObjId, y: ObjId, g: ArrowId| -> Option<ArrowId> { by_image.get(&(x, y, g)).copied() };
    let mut g_arr = Vec::with_capacity(d.n_arrows());
    for g in d.arrows() {
        tick("while building the quasi-inverse")?;
        let (s, t) = (d.dom(g), d.cod(g));
        let us = u[s.index()];
        let ut_inv = inverse(d, u[t.index()])
            .ok_or_else(|| rejected("a chosen isomorphism has no inverse"))?;
        let conj = d
            .compose(g, us)
            .and_then(|x| d.compose(ut_inv, x))
            .ok_or_else(|| rejected("a composite of the category is undefined"))?;
        let a = pre(g_obj[s.index()], g_obj[t.index()], conj)
            .ok_or_else(|| rejected("a full functor without a preimage"))?;
        g_arr.push(a);
    }
    let backward = Functor {
        objects: g_obj,
        arrows: g_arr,
    };
    let mut eta = Vec::with_capacity(c.n_objects());
    for x in c.objects() {
        tick("while building the unit")?;
        let fx = f.objects[x.index()];
        let inv = inverse(d, u[fx.index()])
            .ok_or_else(|| rejected("a chosen isomorphism has no inverse"))?;
        let gfx = backward.objects[fx.index()];
        eta.push(pre(x, gfx, inv).ok_or_else(|| rejected("a full functor without a preimage"))?);
    }
    let w = EquivalenceWitness {
        forward: f.clone(),
        backward,
        unit: NaturalTransformation { components: eta },
        counit: NaturalTransformation { components: u },
    };
    match check_equivalence_until(c, d, &w, stop) {
        Err(s) => Err(stopped(&format!(
            "in the kernel's check of the witness: {s}"
        ))),
        Ok(Err(e)) => Err(CandidateError::WitnessRejected(e.to_string())),
        Ok(Ok(())) => Ok(w),
    }
}

/// Whether the map `f: p → q` is an equivalence: `Ok(G)` with a quasi-inverse re-checked by the
/// core, or why not: not a functor (not monotone, checked by the kernel first), not full (`x`,
/// `y` with `F x ≤ F y` but not `x ≤ y`; faithfulness is automatic between thin categories) or
/// not essentially surjective (an object of `q` isomorphic to no image).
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
) -> Result<MonotoneMap, CandidateError> {
    thin_functor_is_equivalence_until(p, q, f, &|| false)
}

/// [`thin_functor_is_equivalence`], asking `stop` in the kernel's checks and once per
/// component of `p` in the fullness test: [`CandidateError::Stopped`] when it says so.
pub fn thin_functor_is_equivalence_until(
    p: &Preorder,
    q: &Preorder,
    f: &MonotoneMap,
    stop: &dyn Fn() -> bool,
) -> Result<MonotoneMap, CandidateError> {
    use bitvec::prelude::*;
    let stopped = |what: String| CandidateError::Stopped(what);
    match check_monotone_until(p, q, f, 1, stop) {
        Err(s) => {
            return Err(stopped(format!(
                "in the kernel's check of the candidate: {s}"
            )))
        }
        Ok(v) => {
            if let Some(v) = v.into_iter().next() {
                return Err(CandidateError::NotAFunctor(v.describe(p, q, f)));
            }
        }
    }
    let (kp, kq) = (p.n_components(), q.n_components());
    let rep = |c: usize| p.members(c)[0];
    let pi: Vec<usize> = (0..kp)
        .map(|c| q.component(f.objects[rep(c).index()]))
        .collect();
    let not_full = |x: ObjId, y: ObjId| {
        CandidateError::NotFull(format!(
            "F {} ≤ F {} but not {} ≤ {}",
            p.object_name(x),
            p.object_name(y),
            p.object_name(x),
            p.object_name(y)
        ))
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
        if stop() {
            return Err(stopped(format!(
                "while checking that the candidate is full, after {c} of {kp} components"
            )));
        }
        let mut up = q.reachable_components(e).to_bitvec();
        up &= &image;
        if up.count_ones() != p.reachable_components(c).count_ones() {
            // A functor maps up-sets into up-sets, so a count mismatch has a witness.
            return Err(up
                .iter_ones()
                .filter_map(|e| back[e])
                .find(|&d| !p.component_le(c, d))
                .map(|d| not_full(rep(c), rep(d)))
                .unwrap_or_else(|| {
                    CandidateError::NotAFunctor("it does not map up-sets into up-sets".into())
                }));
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
                return Err(CandidateError::NotEssentiallySurjective(format!(
                    "no object goes to one isomorphic to {}",
                    q.object_name(y)
                )))
            }
        }
    }
    let g = MonotoneMap { objects: g };
    match check_thin_equivalence_until(p, q, f, &g, stop) {
        Err(s) => Err(stopped(format!(
            "in the kernel's check of the witness: {s}"
        ))),
        Ok(Err(e)) => Err(CandidateError::WitnessRejected(e.describe(p, q, f))),
        Ok(Ok(())) => Ok(g),
    }
}
