//! Pointwise Kan extensions of `F: A → C` along `K: A → B`, explicit and thin.
//! docs/semantics.md section 2, "Kan extensions".
//!
//! The left extension at `b` is the colimit of `(K ↓ b) → A → C` (objects `(a, h: K a → b)`,
//! sent to `F a`), the right one the limit of `(b ↓ K) → A → C` (objects `(a, h: b → K a)`).
//! Each pointwise (co)limit is found by [`super::explicit::explicit_limit`], which has the
//! kernel re-check it (`check_limit`) before returning it. On an arrow `g: b → b'` the
//! extension is the one arrow through which the cocone of `b'`, read along
//! `(a, h) ↦ (a, g ∘ h)`, factors (for the right extension: the cone of `b`, read along
//! `(a, h') ↦ (a, h' ∘ g)`); there is exactly one, by the universal property, and anything else
//! is an internal error. The functor `B → C` so built is checked by the kernel's
//! `check_functor`, and the universal transformation (`η_a`: the leg at `(a, 1_{K a})`, a
//! transformation `F ⇒ Lan_K F ∘ K`; `ε_a: Ran_K F ∘ K ⇒ F` likewise) by `check_natural`.
//!
//! On thin categories (preorders) the pointwise colimit is the least upper bound of
//! `{F a : K a ≤ b}` and the limit the greatest lower bound of `{F a : b ≤ K a}`, found by
//! [`super::thin::thin_limit`] on the bitsets (each re-checked by the kernel there); the
//! extension is checked monotone (`check_monotone`) and the transformation by
//! `F a ≤ Lan(K a)` (`Ran(K a) ≤ F a`) for every `a`.
//!
//! Budget: every comma category and every pointwise search is charged to one budget (its node
//! limit counts the steps of all of them together); the comma categories have the arrow limit
//! the caller gives ([`super::comma::MAX_ARROWS`] by default), and one that is larger is an
//! undecided answer, never a guess.

use std::collections::HashMap;
use std::ops::ControlFlow;

use crate::budget::Budget;
use crate::core::functor::{check_functor, check_natural, Functor, NaturalTransformation};
use crate::core::thin::Preorder;
use crate::core::thin_functor::{check_monotone, MonotoneMap};
use crate::core::universal::{Cone, Side};
use crate::core::{ArrowId, Category, ObjId};

use super::comma::{kan_comma, ConstructionError};
use super::explicit::{explicit_limit, LimitAnswer};
use super::thin::{thin_limit, ThinLimit};
use super::Rejected;

/// A left (right) Kan extension found and re-checked.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct KanExtension {
    /// `Lan_K F` (or `Ran_K F`): `B → C`.
    pub functor: Functor,
    /// `η: F ⇒ Lan_K F ∘ K` (or `ε: Ran_K F ∘ K ⇒ F`), one component per object of `A`.
    pub transformation: NaturalTransformation,
    /// The pointwise colimit cocone (limit cone) at each object `b` of `B`, over the comma
    /// category of `b` (its objects are listed in [`KanExtension::indices`]).
    pub cones: Vec<Cone>,
    /// For each `b`, the objects `(a, h)` of its comma category, in the order of the legs.
    pub indices: Vec<Vec<(ObjId, ArrowId)>>,
}

/// The answer of [`kan_extension`].
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum KanAnswer {
    /// The extension, re-checked.
    Exists(KanExtension),
    /// The pointwise colimit (limit) at `at` does not exist, for `reason`.
    NoExtension {
        /// The object of `B`.
        at: ObjId,
        /// Why, as `explicit_limit` (or `thin_limit`) gives it.
        reason: String,
    },
    /// The budget or the size limit stopped it at `at`.
    Undecided {
        /// The object of `B` whose (co)limit was being computed.
        at: ObjId,
        /// The objects of `B` done before.
        done: usize,
        /// Why it stopped, in words.
        reason: String,
        /// Whether the budget stopped it (`false`: a comma category above the arrow limit).
        budget: bool,
    },
}

/// Which extension: [`Side::Colimit`] for the left one (pointwise colimits), [`Side::Limit`]
/// for the right one.
pub fn extension_word(side: Side) -> &'static str {
    match side {
        Side::Colimit => "left",
        Side::Limit => "right",
    }
}

/// The pointwise left (`side` [`Side::Colimit`]) or right ([`Side::Limit`]) Kan extension of
/// `f: a → c` along `k: a → b`. Maps that are not functors, and an answer the kernel rejects,
/// are [`Rejected`].
#[allow(clippy::too_many_arguments)]
pub fn kan_extension(
    a: &Category,
    b: &Category,
    c: &Category,
    k: &Functor,
    f: &Functor,
    side: Side,
    max_arrows: usize,
    budget: &Budget,
) -> Result<KanAnswer, Rejected> {
    let (at, bt, ct) = (a.table(), b.table(), c.table());
    for (fun, dst, name) in [(k, bt, "K"), (f, ct, "F")] {
        if let Some(v) = check_functor(at, dst, fun, 1).into_iter().next() {
            return Err(Rejected(format!(
                "{name} is not a functor: {}",
                v.describe(at, dst, fun)
            )));
        }
    }
    let (cones, indices) = match pointwise(a, b, c, k, f, side, max_arrows, budget)? {
        ControlFlow::Continue(found) => found,
        ControlFlow::Break(answer) => return Ok(answer),
    };
    // The legs by (a, h), for each b.
    let legs: Vec<HashMap<(ObjId, ArrowId), ArrowId>> = indices
        .iter()
        .zip(&cones)
        .map(|(ix, cone)| ix.iter().copied().zip(cone.legs.iter().copied()).collect())
        .collect();
    let arrows = arrow_images(b, c, side, &cones, &indices, &legs)?;
    let functor = Functor {
        objects: cones.iter().map(|k| k.apex).collect(),
        arrows,
    };
    if let Some(v) = check_functor(bt, ct, &functor, 1).into_iter().next() {
        return Err(internal(&format!(
            "the extension is not a functor: {}",
            v.describe(bt, ct, &functor)
        )));
    }
    let transformation = universal_transformation(a, b, c, k, f, side, &functor, &legs)?;
    Ok(KanAnswer::Exists(KanExtension {
        functor,
        transformation,
        cones,
        indices,
    }))
}

/// The (co)limit cones and their comma categories' objects, one per object of `B`.
type Pointwise = (Vec<Cone>, Vec<Vec<(ObjId, ArrowId)>>);

/// The first step of [`kan_extension`]: for each object `y` of `B`, the (co)limit of `F ∘
/// projection` over the comma category of `y` (within what is left of `budget`'s nodes), and
/// the comma category's objects `(a, h)` in the order of the legs. `Break` is the answer when
/// some `y` has none or the budget or the size limit stopped it.
#[allow(clippy::too_many_arguments)]
fn pointwise(
    a: &Category,
    b: &Category,
    c: &Category,
    k: &Functor,
    f: &Functor,
    side: Side,
    max_arrows: usize,
    budget: &Budget,
) -> Result<ControlFlow<KanAnswer, Pointwise>, Rejected> {
    let (bt, ct) = (b.table(), c.table());
    let mut used = 0u64;
    let mut cones = Vec::with_capacity(bt.n_objects());
    let mut indices = Vec::with_capacity(bt.n_objects());
    for y in bt.objects() {
        let left = budget
            .clone()
            .with_max_nodes(budget.max_nodes.map(|m| m.saturating_sub(used)));
        let undecided = |reason: String, budget: bool| {
            ControlFlow::Break(KanAnswer::Undecided {
                at: y,
                done: y.index(),
                reason,
                budget,
            })
        };
        let comma = match kan_comma(a, b, k, y, side, max_arrows, &left) {
            Ok(cm) => cm,
            Err(ConstructionError::Rejected(m)) => return Err(Rejected(m)),
            Err(e @ ConstructionError::TooLarge { .. }) => {
                return Ok(undecided(format!("its comma category: {e}"), false))
            }
            Err(e) => return Ok(undecided(format!("its comma category: {e}"), true)),
        };
        used += comma.steps;
        let proj = &comma.projections[if side == Side::Colimit { 0 } else { 1 }];
        let Some(d) = proj.then(f) else {
            return Err(Rejected(
                "internal error: F ∘ projection out of range".into(),
            ));
        };
        let left = budget
            .clone()
            .with_max_nodes(budget.max_nodes.map(|m| m.saturating_sub(used)));
        match explicit_limit(&comma.category, c, &d, side, &left)? {
            LimitAnswer::Exists(cone) => cones.push(cone),
            LimitAnswer::NoLimit(why) => {
                return Ok(ControlFlow::Break(KanAnswer::NoExtension {
                    at: y,
                    reason: why.describe(comma.category.table(), ct, side),
                }))
            }
            LimitAnswer::Undecided {
                cones,
                refuted,
                steps,
            } => {
                let reason = format!(
                    "the budget ran out after {} of its {}: {} tried, {refuted} refuted",
                    super::count(steps, "step"),
                    side.word(),
                    super::count(cones, side.cone_word())
                );
                return Ok(undecided(reason, true));
            }
        }
        indices.push(
            comma
                .objects
                .iter()
                .map(|&(x, z, h)| (if side == Side::Colimit { x } else { z }, h))
                .collect::<Vec<_>>(),
        );
    }
    Ok(ControlFlow::Continue((cones, indices)))
}

/// The extension's image of each arrow `g: y → y'` of `B`: the one arrow between the apexes
/// that the (co)cones' universal property gives, found among all of them by the conditions
/// on the legs (exactly one must fit).
fn arrow_images(
    b: &Category,
    c: &Category,
    side: Side,
    cones: &[Cone],
    indices: &[Vec<(ObjId, ArrowId)>],
    legs: &[HashMap<(ObjId, ArrowId), ArrowId>],
) -> Result<Vec<ArrowId>, Rejected> {
    let (bt, ct) = (b.table(), c.table());
    let mut arrows = Vec::with_capacity(bt.n_arrows());
    for g in bt.arrows() {
        let (y, y2) = (bt.dom(g), bt.cod(g));
        let (from, to) = (cones[y.index()].apex, cones[y2.index()].apex);
        // The conditions `t` must meet, as pairs (leg through t, leg it must equal).
        let mut conds: Vec<(ArrowId, ArrowId)> = Vec::new();
        match side {
            Side::Colimit => {
                // t ∘ λ_(a,h) = λ'_(a, g∘h) for every (a, h) over y.
                for (&(x, h), &l) in indices[y.index()].iter().zip(&cones[y.index()].legs) {
                    let gh = bt
                        .compose(g, h)
                        .ok_or_else(|| internal("g ∘ h undefined"))?;
                    let l2 = *legs[y2.index()]
                        .get(&(x, gh))
                        .ok_or_else(|| internal("(a, g ∘ h) is not in the comma category"))?;
                    conds.push((l, l2));
                }
            }
            Side::Limit => {
                // ρ'_(a,h') ∘ t = ρ_(a, h'∘g) for every (a, h') under y2.
                for (&(x, h2), &l2) in indices[y2.index()].iter().zip(&cones[y2.index()].legs) {
                    let hg = bt
                        .compose(h2, g)
                        .ok_or_else(|| internal("h' ∘ g undefined"))?;
                    let l = *legs[y.index()]
                        .get(&(x, hg))
                        .ok_or_else(|| internal("(a, h' ∘ g) is not in the comma category"))?;
                    conds.push((l2, l));
                }
            }
        }
        let fits: Vec<ArrowId> = ct
            .hom(from, to)
            .filter(|&t| {
                conds.iter().all(|&(l, m)| match side {
                    Side::Colimit => ct.compose(t, l) == Some(m),
                    Side::Limit => ct.compose(l, t) == Some(m),
                })
            })
            .collect();
        if fits.len() != 1 {
            return Err(internal(&format!(
                "the arrow {} of B has {} candidate images, not exactly one",
                bt.arrow_name(g),
                fits.len()
            )));
        }
        arrows.push(fits[0]);
    }
    Ok(arrows)
}

/// The universal transformation `η: F ⇒ Lan_K F ∘ K` (or `ε: Ran_K F ∘ K ⇒ F`): at `x`, the
/// leg at `(x, 1_{K x})`; re-checked natural by the kernel.
#[allow(clippy::too_many_arguments)]
fn universal_transformation(
    a: &Category,
    b: &Category,
    c: &Category,
    k: &Functor,
    f: &Functor,
    side: Side,
    functor: &Functor,
    legs: &[HashMap<(ObjId, ArrowId), ArrowId>],
) -> Result<NaturalTransformation, Rejected> {
    let (at, bt, ct) = (a.table(), b.table(), c.table());
    let components: Vec<ArrowId> = at
        .objects()
        .map(|x| {
            let ky = k.objects[x.index()];
            legs[ky.index()]
                .get(&(x, bt.identity(ky)))
                .copied()
                .ok_or_else(|| internal("(a, 1_{K a}) is not in the comma category"))
        })
        .collect::<Result<_, _>>()?;
    let transformation = NaturalTransformation { components };
    let Some(lk) = k.then(functor) else {
        return Err(internal("the extension ∘ K is out of range"));
    };
    let (src, dst) = match side {
        Side::Colimit => (f, &lk),
        Side::Limit => (&lk, f),
    };
    if let Some(v) = check_natural(at, ct, src, dst, &transformation, false, 1)
        .into_iter()
        .next()
    {
        return Err(internal(&format!(
            "the universal transformation is not natural: {}",
            v.describe(at, ct, src, dst, &transformation)
        )));
    }
    Ok(transformation)
}

fn internal(m: &str) -> Rejected {
    Rejected(format!("internal error: the Kan extension built: {m}"))
}

/// The answer of [`thin_kan_extension`].
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum ThinKanAnswer {
    /// The extension `B → C`, re-checked monotone, with `F a ≤ Lan(K a)` (`Ran(K a) ≤ F a`)
    /// checked for every `a`.
    Exists(MonotoneMap),
    /// The least upper (greatest lower) bound at `at` does not exist, for `reason`.
    NoExtension {
        /// The object of `B`.
        at: ObjId,
        /// Why, as `thin_limit` gives it.
        reason: String,
    },
    /// The clock stopped it at `at`.
    Undecided {
        /// The object of `B` being computed.
        at: ObjId,
    },
}

/// The pointwise left ([`Side::Colimit`]) or right Kan extension of the monotone map
/// `f: a → c` along `k: a → b`, between preorders: `Lan(y)` is the least upper bound of
/// `{f x : k x ≤ y}`, `Ran(y)` the greatest lower bound of `{f x : y ≤ k x}`. `stop` is asked
/// once per object of `b`.
pub fn thin_kan_extension(
    a: &Preorder,
    b: &Preorder,
    c: &Preorder,
    k: &MonotoneMap,
    f: &MonotoneMap,
    side: Side,
    stop: &dyn Fn() -> bool,
) -> Result<ThinKanAnswer, Rejected> {
    for (fun, dst, name) in [(k, b, "K"), (f, c, "F")] {
        if let Some(v) = check_monotone(a, dst, fun, 1).into_iter().next() {
            return Err(Rejected(format!(
                "{name} is not a functor: {}",
                v.describe(a, dst, fun)
            )));
        }
    }
    let mut objects = Vec::with_capacity(b.n_objects());
    for y in b.objects() {
        if stop() {
            return Ok(ThinKanAnswer::Undecided { at: y });
        }
        let over: Vec<ObjId> = a
            .objects()
            .filter(|&x| {
                let kx = k.objects[x.index()];
                match side {
                    Side::Colimit => b.le(kx, y),
                    Side::Limit => b.le(y, kx),
                }
            })
            .map(|x| f.objects[x.index()])
            .collect();
        match thin_limit(c, &over, side)? {
            ThinLimit::Exists(z) => objects.push(z),
            ThinLimit::NoLimit(why) => {
                return Ok(ThinKanAnswer::NoExtension {
                    at: y,
                    reason: why.describe(c, side),
                })
            }
        }
    }
    let ext = MonotoneMap { objects };
    if let Some(v) = check_monotone(b, c, &ext, 1).into_iter().next() {
        return Err(internal(&format!(
            "the extension is not monotone: {}",
            v.describe(b, c, &ext)
        )));
    }
    for x in a.objects() {
        let (fx, ekx) = (
            f.objects[x.index()],
            ext.objects[k.objects[x.index()].index()],
        );
        let ok = match side {
            Side::Colimit => c.le(fx, ekx),
            Side::Limit => c.le(ekx, fx),
        };
        if !ok {
            return Err(internal(&format!(
                "no arrow of the universal transformation at {}",
                a.object_name(x)
            )));
        }
    }
    Ok(ThinKanAnswer::Exists(ext))
}
