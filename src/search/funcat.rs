//! Functor categories `Fun(A, B)` (the paper's Definition 7).
//!
//! # Design
//!
//! Objects are the functors `A → B` (found by [`super::functors::search`], in the order it
//! finds them), arrows the natural transformations between them, composed componentwise
//! (`(s∘t)_X = s_X ∘ t_X`), with identity components as identities. The natural
//! transformations `F ⇒ G` are enumerated by [`super::backtrack`] over the objects of `A`
//! (the candidates of `t_X` are `B(F X, G X)`), checking the naturality square of every arrow
//! between objects already assigned. Every functor and every transformation found is
//! re-checked by the core ([`crate::core::check_functor`], [`crate::core::check_natural`]).
//!
//! Sizes are counted exactly before anything is built: more functors than `max_objects`, or
//! more transformations than `max_arrows`, is refused with the exact number (when the count
//! itself finishes within the budget).
//!
//! # Complexity
//!
//! The search for functors, then for each ordered pair of functors a search over components:
//! `O(Π |B(F X, G X)|)` in the worst case. The table has `Σ_G in(G)·out(G)` entries.

use super::backtrack::{backtrack, UNSET};
use super::budget::{Budget, Completion};
use super::functors::{search, Constraints};
use crate::construct::from_fn;
use crate::core::{
    check_functor, check_natural, ArrowId, FiniteCategory, Functor, NaturalTransformation, ObjId,
};
use hashbrown::HashMap;

/// A functor category with what its objects and arrows are.
#[derive(Debug, Clone)]
pub struct FunctorCategory {
    /// `Fun(A, B)`: object `i` is `functors[i]`, arrow `j` is `transformations[j]`.
    pub category: FiniteCategory,
    /// The functors `A → B`.
    pub functors: Vec<Functor>,
    /// The natural transformations: `(source functor, target functor, components)`.
    pub transformations: Vec<(usize, usize, NaturalTransformation)>,
}

/// Why a functor category was not built.
#[derive(Debug, Clone, PartialEq, Eq)]
#[non_exhaustive]
pub enum FuncatError {
    /// Too large: `what` ("objects" or "arrows") counted exactly.
    TooLarge {
        /// "objects (functors)" or "arrows (natural transformations)".
        what: &'static str,
        /// The exact count.
        count: u64,
        /// The limit.
        limit: u64,
    },
    /// The budget ran out while counting.
    Undecided {
        /// What was being counted.
        what: &'static str,
        /// How many were found so far.
        so_far: u64,
    },
    /// An internal error (a failed re-check) or a table too large to build.
    Other(String),
}

impl std::fmt::Display for FuncatError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            FuncatError::TooLarge { what, count, limit } => write!(
                f,
                "Fun(A, B) would have {count} {what}, above the limit of {limit}"
            ),
            FuncatError::Undecided { what, so_far } => write!(
                f,
                "the search budget ran out while counting the {what} of Fun(A, B) ({so_far} found so far)"
            ),
            FuncatError::Other(m) => write!(f, "{m}"),
        }
    }
}

/// Every natural transformation `f ⇒ g` (functors `a → b`), with `visit` returning whether to
/// go on. Returns the number found and whether the search completed.
pub fn transformations(
    a: &FiniteCategory,
    b: &FiniteCategory,
    f: &Functor,
    g: &Functor,
    budget: &Budget,
    mut visit: impl FnMut(&[u32]) -> bool,
) -> (u64, Completion) {
    let order: Vec<usize> = (0..a.n_objects()).collect();
    let stats = backtrack(
        a.n_objects(),
        &order,
        |x, val| {
            let xo = ObjId::from_u32(x as u32);
            let (fx, gx) = (f.objects[x], g.objects[x]);
            b.hom(fx, gx)
                .filter(|&t| {
                    // squares of the arrows x → y and y → x with y assigned (or y = x)
                    let ok_out = a.outgoing(xo).iter().all(|&h| {
                        let y = a.cod(h).index();
                        let ty = if y == x {
                            Some(t.raw())
                        } else {
                            Some(val[y]).filter(|&v| v != UNSET)
                        };
                        let Some(ty) = ty else { return true };
                        let ty = ArrowId::from_u32(ty);
                        b.compose(ty, f.arrows[h.index()]).is_some()
                            && b.compose(ty, f.arrows[h.index()])
                                == b.compose(g.arrows[h.index()], t)
                    });
                    let ok_in = a.incoming(xo).iter().all(|&h| {
                        let y = a.dom(h).index();
                        if y == x {
                            return true; // covered above
                        }
                        let ty = val[y];
                        if ty == UNSET {
                            return true;
                        }
                        let ty = ArrowId::from_u32(ty);
                        b.compose(t, f.arrows[h.index()]).is_some()
                            && b.compose(t, f.arrows[h.index()])
                                == b.compose(g.arrows[h.index()], ty)
                    });
                    ok_out && ok_in
                })
                .map(|t| t.raw())
                .collect()
        },
        budget,
        |val| visit(val),
    );
    (stats.found, stats.completion)
}

/// Builds `Fun(a, b)` for valid categories, refusing with the exact size beyond the limits.
pub fn functor_category(
    a: &FiniteCategory,
    b: &FiniteCategory,
    max_objects: u64,
    max_arrows: u64,
    budget: &Budget,
) -> Result<FunctorCategory, FuncatError> {
    let mut functors: Vec<Functor> = Vec::new();
    let stats = search(a, b, &Constraints::default(), budget, |f| {
        if (functors.len() as u64) < max_objects {
            functors.push(f.clone());
        }
        true
    });
    if stats.completion != Completion::Complete {
        return Err(FuncatError::Undecided {
            what: "objects (functors)",
            so_far: stats.found,
        });
    }
    if stats.found > max_objects {
        return Err(FuncatError::TooLarge {
            what: "objects (functors)",
            count: stats.found,
            limit: max_objects,
        });
    }
    for f in &functors {
        if let Some(v) = check_functor(a, b, f, 1).into_iter().next() {
            return Err(FuncatError::Other(format!(
                "bug: a functor found fails the core's check: {}",
                v.describe(a, b, f)
            )));
        }
    }
    let k = functors.len();
    let mut trans: Vec<(usize, usize, NaturalTransformation)> = Vec::new();
    let mut total = 0u64;
    for i in 0..k {
        for j in 0..k {
            let (n, done) = transformations(a, b, &functors[i], &functors[j], budget, |val| {
                total += 1;
                if total <= max_arrows {
                    trans.push((
                        i,
                        j,
                        NaturalTransformation {
                            components: val.iter().map(|&t| ArrowId::from_u32(t)).collect(),
                        },
                    ));
                }
                true
            });
            let _ = n;
            if done != Completion::Complete {
                return Err(FuncatError::Undecided {
                    what: "arrows (natural transformations)",
                    so_far: total,
                });
            }
        }
    }
    if total > max_arrows {
        return Err(FuncatError::TooLarge {
            what: "arrows (natural transformations)",
            count: total,
            limit: max_arrows,
        });
    }
    for (i, j, t) in &trans {
        if let Some(v) = check_natural(a, b, &functors[*i], &functors[*j], t, false, 1)
            .into_iter()
            .next()
        {
            return Err(FuncatError::Other(format!(
                "bug: a natural transformation found fails the core's check: {}",
                v.describe(a, b, &functors[*i], &functors[*j], t)
            )));
        }
    }
    let index: HashMap<(usize, usize, Vec<ArrowId>), usize> = trans
        .iter()
        .enumerate()
        .map(|(n, (i, j, t))| ((*i, *j, t.components.clone()), n))
        .collect();
    let ends: Vec<(usize, usize)> = trans.iter().map(|(i, j, _)| (*i, *j)).collect();
    let mut ids = Vec::with_capacity(k);
    for (i, f) in functors.iter().enumerate() {
        let comps: Vec<ArrowId> = a
            .objects()
            .map(|x| b.identity(f.objects[x.index()]))
            .collect();
        let id = index.get(&(i, i, comps)).copied().ok_or_else(|| {
            FuncatError::Other("bug: the identity transformation was not found".into())
        })?;
        ids.push(id);
    }
    let mut missing = false;
    let mut cat = from_fn(k, &ends, &ids, |s, t| {
        // s ∘ t: first t: F ⇒ G, then s: G ⇒ H
        let (fi, _, tt) = &trans[t];
        let (_, hi, ss) = &trans[s];
        let comps: Option<Vec<ArrowId>> = tt
            .components
            .iter()
            .zip(&ss.components)
            .map(|(&x, &y)| b.compose(y, x))
            .collect();
        match comps.and_then(|c| index.get(&(*fi, *hi, c)).copied()) {
            Some(h) => h,
            None => {
                missing = true;
                0
            }
        }
    })
    .map_err(|e| FuncatError::Other(format!("Fun(A, B) cannot be built: {e}")))?;
    if missing {
        return Err(FuncatError::Other(
            "bug: a composite of natural transformations is not among those found".into(),
        ));
    }
    let onames: Vec<String> = (0..k).map(|i| format!("F{i}")).collect();
    let anames: Vec<String> = (0..trans.len()).map(|j| format!("t{j}")).collect();
    cat.set_names(Some(onames), Some(anames))
        .map_err(|e| FuncatError::Other(format!("bug: {e}")))?;
    Ok(FunctorCategory {
        category: cat,
        functors,
        transformations: trans,
    })
}
