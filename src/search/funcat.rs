//! Functor categories `Fun(A, B)` (the paper's Definition 7).
//!
//! # Design
//!
//! Objects are the functors `A → B` (found by the engine of [`super::functors`], in the order
//! it finds them), arrows the natural transformations between them, composed componentwise
//! (`(s∘t)_X = s_X ∘ t_X`), with identity components as identities. The natural
//! transformations `F ⇒ G` are enumerated by `super::backtrack` over the objects of `A`
//! (the candidates of `t_X` are `B(F X, G X)`), checking the naturality square of every arrow
//! between objects already assigned. Every functor and every transformation found is
//! re-checked by the core ([`crate::core::check_functor`], [`crate::core::check_natural`]), and
//! the table built is checked as a category ([`Category::new`]) before it is returned.
//!
//! Sizes are counted exactly before anything is built, and before any functor of `A` as a
//! whole is enumerated: `Fun(A₁ ⊔ A₂, B) ≅ Fun(A₁, B) × Fun(A₂, B)`, so the numbers of objects
//! and of arrows are the products over the connected components of `A` of those of each
//! component's functor category ([`size_estimate`]; a component of one object with only its
//! identity contributes `|Ob B|` and `|Ar B|` at once). More functors than `max_objects`, or
//! more transformations than `max_arrows`, is refused with that number (saturated at
//! `u64::MAX`, then said as "at least"), when the per-component counts finish within the
//! budget.
//!
//! # Complexity
//!
//! The search for functors, then for each ordered pair of functors a search over components:
//! `O(Π |B(F X, G X)|)` in the worst case. The table has `Σ_G in(G)·out(G)` entries.

use super::backtrack::{backtrack, UNSET};
use super::budget::{Budget, Completion};
use super::functors::{search_unchecked, Constraints};
use crate::construct::try_table_from_fn;
use crate::core::{
    check_functor, check_natural, ArrowId, BuildError, Category, FiniteCategory, Functor,
    NaturalTransformation, ObjId,
};
use hashbrown::HashMap;

/// A functor category with what its objects and arrows are.
#[derive(Debug, Clone)]
pub struct FunctorCategory {
    /// `Fun(A, B)`: object `i` is `functors[i]`, arrow `j` is `transformations[j]`; checked by
    /// the kernel.
    pub category: Category,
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
        /// What was being done ("counting the objects (functors)", "composing the composable
        /// pairs of arrows").
        what: &'static str,
        /// How many were found so far.
        so_far: u64,
    },
    /// The table is too large to build.
    Build(BuildError),
    /// Something built was rejected by the kernel (an internal error).
    WitnessRejected {
        /// What was rejected.
        what: &'static str,
        /// The kernel's reason.
        reason: String,
    },
}

impl FuncatError {
    /// Whether this is an internal error (a failed re-check).
    pub fn is_internal(&self) -> bool {
        matches!(self, FuncatError::WitnessRejected { .. })
    }
}

fn rejected(what: &'static str, reason: impl std::fmt::Display) -> FuncatError {
    FuncatError::WitnessRejected {
        what,
        reason: reason.to_string(),
    }
}

impl std::fmt::Display for FuncatError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            FuncatError::TooLarge { what, count, limit } => write!(
                f,
                "Fun(A, B) would have {}{count} {what}, above the limit of {limit}{}",
                if *count == u64::MAX { "at least " } else { "" },
                if *count == u64::MAX {
                    " (the count saturated at 2^64 - 1)"
                } else {
                    ""
                }
            ),
            FuncatError::Undecided { what, so_far } => write!(
                f,
                "the search budget ran out while {what} of Fun(A, B) ({so_far} so far)"
            ),
            FuncatError::Build(e) => write!(f, "Fun(A, B) cannot be built: {e}"),
            FuncatError::WitnessRejected { what, reason } => write!(
                f,
                "internal error: {what} fails the kernel's check: {reason}"
            ),
        }
    }
}

impl std::error::Error for FuncatError {}

/// Every natural transformation `f ⇒ g` (functors `a → b`, which the caller has checked), with
/// `visit` returning whether to go on. Returns the number found and whether the search
/// completed.
fn transformations(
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

/// The connected components of `a`: the objects of each, in increasing order.
fn components(a: &FiniteCategory) -> Vec<Vec<ObjId>> {
    let n = a.n_objects();
    let mut parent: Vec<usize> = (0..n).collect();
    fn find(p: &mut [usize], mut x: usize) -> usize {
        while p[x] != x {
            p[x] = p[p[x]];
            x = p[x];
        }
        x
    }
    for f in a.arrows() {
        let (x, y) = (
            find(&mut parent, a.dom(f).index()),
            find(&mut parent, a.cod(f).index()),
        );
        if x != y {
            parent[x.max(y)] = x.min(y);
        }
    }
    let mut index = vec![usize::MAX; n];
    let mut out: Vec<Vec<ObjId>> = Vec::new();
    for x in 0..n {
        let r = find(&mut parent, x);
        if index[r] == usize::MAX {
            index[r] = out.len();
            out.push(Vec::new());
        }
        out[index[r]].push(ObjId::from_u32(x as u32));
    }
    out
}

/// The full subcategory of `a` on `objs` (a connected component: every arrow between them).
fn subcategory(a: &FiniteCategory, objs: &[ObjId]) -> Result<FiniteCategory, BuildError> {
    let mut local = HashMap::new();
    for (i, &x) in objs.iter().enumerate() {
        local.insert(x, ObjId::from_u32(i as u32));
    }
    let arrows: Vec<ArrowId> = objs
        .iter()
        .flat_map(|&x| a.outgoing(x).iter().copied())
        .collect();
    let aidx: HashMap<ArrowId, ArrowId> = arrows
        .iter()
        .enumerate()
        .map(|(i, &f)| (f, ArrowId::from_u32(i as u32)))
        .collect();
    let dom = arrows.iter().map(|&f| local[&a.dom(f)]).collect();
    let cod = arrows.iter().map(|&f| local[&a.cod(f)]).collect();
    let identity = objs.iter().map(|&x| aidx[&a.identity(x)]).collect();
    let mut c = FiniteCategory::new(objs.len(), dom, cod, identity)?;
    for &f in &arrows {
        for &g in a.outgoing(a.cod(f)) {
            if let Some(h) = a.compose(g, f) {
                c.set_composite(aidx[&g], aidx[&f], aidx[&h])?;
            }
        }
    }
    Ok(c)
}

/// The numbers of objects and of arrows of `Fun(a, b)`, saturated at `u64::MAX`, computed per
/// connected component of `a` (see the module documentation) without enumerating the functors
/// of `a` as a whole. `Err(Undecided)` when the budget runs out first.
///
/// Complexity: `O(|Ob a| + |Ar a|)` plus, per component with more than its identity, the
/// functor category search of that component alone.
pub fn size_estimate(
    a: &FiniteCategory,
    b: &FiniteCategory,
    budget: &Budget,
) -> Result<(u64, u64), FuncatError> {
    let (mut objects, mut arrows) = (1u64, 1u64);
    let trivial = (b.n_objects() as u64, b.n_arrows() as u64);
    for (i, comp) in components(a).iter().enumerate() {
        if budget.tick(i as u64) {
            return Err(FuncatError::Undecided {
                what: "estimating the size, per connected component of A,",
                so_far: i as u64,
            });
        }
        let (o, r) = if comp.len() == 1 && a.outgoing(comp[0]).len() == 1 {
            trivial
        } else {
            let c = subcategory(a, comp).map_err(FuncatError::Build)?;
            component_size(&c, b, budget)?
        };
        objects = objects.saturating_mul(o);
        arrows = arrows.saturating_mul(r);
        if objects == 0 {
            return Ok((0, 0));
        }
    }
    Ok((objects, arrows))
}

/// The numbers of objects and arrows of `Fun(c, b)` for a connected `c`, by enumeration.
fn component_size(
    c: &FiniteCategory,
    b: &FiniteCategory,
    budget: &Budget,
) -> Result<(u64, u64), FuncatError> {
    let mut functors: Vec<Functor> = Vec::new();
    let stats = search_unchecked(c, b, &Constraints::default(), budget, |f| {
        functors.push(f.clone());
        true
    });
    if stats.completion != Completion::Complete {
        return Err(FuncatError::Undecided {
            what: "counting the objects (functors)",
            so_far: stats.found,
        });
    }
    let mut total = 0u64;
    for f in &functors {
        for g in &functors {
            let (n, done) = transformations(c, b, f, g, budget, |_| true);
            total = total.saturating_add(n);
            if done != Completion::Complete {
                return Err(FuncatError::Undecided {
                    what: "counting the arrows (natural transformations)",
                    so_far: total,
                });
            }
        }
    }
    Ok((functors.len() as u64, total))
}

/// Builds `Fun(a, b)`, refusing with the exact size beyond the limits. Every functor and
/// natural transformation is re-checked by the kernel, and so is the category built.
pub fn functor_category(
    a: &Category,
    b: &Category,
    max_objects: u64,
    max_arrows: u64,
    budget: &Budget,
) -> Result<FunctorCategory, FuncatError> {
    // Refuse before enumerating anything of `a` as a whole.
    let (n_objects, n_arrows) = size_estimate(a, b, budget)?;
    if n_objects > max_objects {
        return Err(FuncatError::TooLarge {
            what: "objects (functors)",
            count: n_objects,
            limit: max_objects,
        });
    }
    if n_arrows > max_arrows {
        return Err(FuncatError::TooLarge {
            what: "arrows (natural transformations)",
            count: n_arrows,
            limit: max_arrows,
        });
    }
    let functors = functor_objects(a, b, max_objects, budget)?;
    let trans = transformation_arrows(a, b, &functors, max_arrows, budget)?;
    let cat = composition_table(a, b, &functors, &trans, budget)?;
    Ok(FunctorCategory {
        category: cat,
        functors,
        transformations: trans,
    })
}

/// [`FuncatError::Undecided`]: the clock ran out in `what`, after `so_far` items.
fn late(what: &'static str, so_far: u64) -> FuncatError {
    FuncatError::Undecided { what, so_far }
}

/// The objects of `Fun(a, b)`: every functor (at most `max_objects`, else
/// [`FuncatError::TooLarge`]), each re-checked by the kernel on `budget`'s clock.
fn functor_objects(
    a: &Category,
    b: &Category,
    max_objects: u64,
    budget: &Budget,
) -> Result<Vec<Functor>, FuncatError> {
    let mut functors: Vec<Functor> = Vec::new();
    let stats = search_unchecked(a, b, &Constraints::default(), budget, |f| {
        if (functors.len() as u64) < max_objects {
            functors.push(f.clone());
        }
        true
    });
    if stats.completion != Completion::Complete {
        return Err(FuncatError::Undecided {
            what: "counting the objects (functors)",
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
    // Every phase below reads the clock: the checks and the table every few thousand steps.
    for (i, f) in functors.iter().enumerate() {
        if budget.tick(i as u64) {
            return Err(late(
                "re-checking by the kernel the objects (functors)",
                i as u64,
            ));
        }
        if let Some(v) = check_functor(a, b, f, 1).into_iter().next() {
            return Err(rejected("a functor found", v.describe(a, b, f)));
        }
    }
    Ok(functors)
}

/// The arrows of `Fun(a, b)`: every natural transformation between the `functors` (at most
/// `max_arrows`, else [`FuncatError::TooLarge`]), as `(source, target, transformation)`, each
/// re-checked by the kernel on `budget`'s clock.
fn transformation_arrows(
    a: &Category,
    b: &Category,
    functors: &[Functor],
    max_arrows: u64,
    budget: &Budget,
) -> Result<Vec<(usize, usize, NaturalTransformation)>, FuncatError> {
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
                    what: "counting the arrows (natural transformations)",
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
    for (n, (i, j, t)) in trans.iter().enumerate() {
        if budget.tick(n as u64) {
            return Err(late(
                "re-checking by the kernel the arrows (natural transformations)",
                n as u64,
            ));
        }
        if let Some(v) = check_natural(a, b, &functors[*i], &functors[*j], t, false, 1)
            .into_iter()
            .next()
        {
            return Err(rejected(
                "a natural transformation found",
                v.describe(a, b, &functors[*i], &functors[*j], t),
            ));
        }
    }
    Ok(trans)
}

/// The category `Fun(a, b)` on the `functors` and the transformations `trans`: identities,
/// the table of vertical composites (on `budget`'s clock), the names `F0, ...`, `t0, ...`,
/// and the kernel's check of the axioms.
fn composition_table(
    a: &Category,
    b: &Category,
    functors: &[Functor],
    trans: &[(usize, usize, NaturalTransformation)],
    budget: &Budget,
) -> Result<Category, FuncatError> {
    let k = functors.len();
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
            rejected(
                "the list of transformations",
                "the identity transformation is not among them",
            )
        })?;
        ids.push(id);
    }
    if budget.expired() {
        return Err(late(
            "indexing the arrows (natural transformations)",
            trans.len() as u64,
        ));
    }
    let mut missing = false;
    let mut stopped = false;
    let mut pairs = 0u64;
    let built = try_table_from_fn(k, &ends, &ids, |s, t| {
        pairs += 1;
        if budget.tick(pairs) {
            stopped = true;
            return None;
        }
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
            Some(h) => Some(h),
            None => {
                missing = true;
                Some(0)
            }
        }
    });
    if stopped || budget.expired() {
        return Err(late(
            "composing the composable pairs of arrows",
            pairs.saturating_sub(1),
        ));
    }
    let Some(mut cat) = built.map_err(FuncatError::Build)? else {
        return Err(late(
            "composing the composable pairs of arrows",
            pairs.saturating_sub(1),
        ));
    };
    if missing {
        return Err(rejected(
            "the list of transformations",
            "a composite of natural transformations is not among them",
        ));
    }
    let onames: Vec<String> = (0..k).map(|i| format!("F{i}")).collect();
    let anames: Vec<String> = (0..trans.len()).map(|j| format!("t{j}")).collect();
    cat.set_names(Some(onames), Some(anames))
        .map_err(|e| rejected("the names of Fun(A, B)", e))?;
    // The kernel's check of the table built, on the clock too.
    let cat = match Category::check_until(cat, crate::core::AssocMethod::Generators, 1, &|| {
        budget.expired()
    }) {
        Err(s) => return Err(late("checking the axioms (in the kernel)", s.done)),
        Ok(r) => r.map_err(|e| rejected("Fun(A, B)", e))?,
    };
    Ok(cat)
}
