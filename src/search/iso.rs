//! Deciding whether two finite categories are isomorphic.
//!
//! # Design
//!
//! Invariants first ([`super::invariants::first_difference`]: counts, hom-set size profiles,
//! isomorphisms, idempotents, element orders), then colour refinement in lockstep
//! ([`super::invariants::refine`]); either can reject, with the invariant in words. Otherwise the
//! functor search of [`super::functors`] looks for a colour-preserving functor that is bijective
//! on objects and arrows. Its inverse is read off, and the pair is re-checked by
//! [`crate::core::check_isomorphism`] before it is returned: a failed re-check is an error
//! (a bug), never an answer. An exhausted search is a negative answer that says so; a search
//! out of budget is [`Decision::Undecided`].
//!
//! Thin categories go to [`super::thin`] (isomorphism of preorders on the bitsets). A thin and
//! an explicit category are compared by reading the explicit one as a preorder when all its
//! hom-sets have at most one arrow (otherwise they are not isomorphic: a hom-set size differs).
//!
//! # Example
//!
//! ```
//! use catcheck::construct::{cyclic_group, product_group};
//! use catcheck::search::{iso::{isomorphism, Decision}, Budget};
//! let d = isomorphism(&cyclic_group(6), &product_group(2, 3), &Budget::unlimited()).unwrap();
//! assert!(matches!(d.decision, Decision::Yes(_)));
//! let d = isomorphism(&cyclic_group(4), &product_group(2, 2), &Budget::unlimited()).unwrap();
//! assert!(matches!(d.decision, Decision::No(_)));
//! ```

use super::budget::{Budget, Completion, SearchStats};
use super::functors::{first, Colouring, Constraints};
use super::invariants::{first_difference, refine, Refined};
use super::thin::{component_isomorphism, iso_from_matching, Matching};
use crate::core::thin_functor::{check_thin_isomorphism, MonotoneMap};
use crate::core::{check_isomorphism, AnyCategory, ArrowId, FiniteCategory, Functor, ObjId};
use crate::core::{IsoWitness, Preorder};

/// A three-way answer with a witness when positive.
#[derive(Debug, Clone)]
pub enum Decision<W> {
    /// The property holds; the witness (already re-checked by the core).
    Yes(W),
    /// It does not; why, in words.
    No(String),
    /// The budget ran out; how far the search got, in words.
    Undecided(String),
}

impl<W> Decision<W> {
    /// `Some(true)`, `Some(false)` or `None` (undecided).
    pub fn as_bool(&self) -> Option<bool> {
        match self {
            Decision::Yes(_) => Some(true),
            Decision::No(_) => Some(false),
            Decision::Undecided(_) => None,
        }
    }

    /// The reason (for a positive answer, "witness found").
    pub fn reason(&self) -> &str {
        match self {
            Decision::Yes(_) => "witness found and re-checked by the core",
            Decision::No(r) | Decision::Undecided(r) => r,
        }
    }
}

/// An isomorphism witness of either kind.
#[derive(Debug, Clone)]
pub enum AnyIso {
    /// Between explicit categories.
    Explicit(IsoWitness),
    /// Between thin categories (object maps).
    Thin(MonotoneMap, MonotoneMap),
}

/// An answer with the search statistics.
#[derive(Debug, Clone)]
pub struct Answer<W> {
    /// The answer.
    pub decision: Decision<W>,
    /// Nodes visited by the search (0 when an invariant decided).
    pub nodes: u64,
}

/// The inverse of a functor that is bijective on objects and arrows.
pub fn inverse_functor(c: &FiniteCategory, d: &FiniteCategory, f: &Functor) -> Functor {
    let mut objects = vec![ObjId::default(); d.n_objects()];
    let mut arrows = vec![ArrowId::default(); d.n_arrows()];
    for x in c.objects() {
        objects[f.objects[x.index()].index()] = x;
    }
    for a in c.arrows() {
        arrows[f.arrows[a.index()].index()] = a;
    }
    Functor { objects, arrows }
}

fn out_of_budget(stats: &SearchStats, what: &str) -> String {
    format!(
        "search budget exhausted after {} nodes without finding {what} or ruling it out",
        stats.nodes
    )
}

/// Decides `c ≅ d` for explicit categories (both assumed valid). `Err` only on a failed
/// re-check (a bug).
///
/// Complexity: invariants and refinement `O(rounds · composable pairs)`; the search is
/// exponential in the number of generators in the worst case.
pub fn isomorphism(
    c: &FiniteCategory,
    d: &FiniteCategory,
    budget: &Budget,
) -> Result<Answer<IsoWitness>, String> {
    if let Some(r) = first_difference(c, d) {
        return Ok(Answer {
            decision: Decision::No(r),
            nodes: 0,
        });
    }
    let (left, right) = match refine(c, d, 64) {
        Refined::Differ {
            round,
            what,
            classes,
        } => {
            return Ok(Answer {
                decision: Decision::No(format!(
                    "colour refinement on the composition structure separates them after {round} rounds: the {what} fall into {} and {} colour classes, or classes of different sizes",
                    classes.0, classes.1
                )),
                nodes: 0,
            })
        }
        Refined::Same { left, right, .. } => (left, right),
    };
    let cons = Constraints {
        isomorphism: true,
        bijective_on_objects: true,
        colours: Some(Colouring {
            src_objects: left.objects,
            src_arrows: left.arrows,
            dst_objects: right.objects,
            dst_arrows: right.arrows,
        }),
        ..Constraints::default()
    };
    let (found, stats) = first(c, d, &cons, budget);
    let decision = match found {
        Some(f) => {
            let w = IsoWitness {
                backward: inverse_functor(c, d, &f),
                forward: f,
            };
            check_isomorphism(c, d, &w)
                .map_err(|e| format!("bug: the isomorphism found fails the core's check: {e}"))?;
            Decision::Yes(w)
        }
        None if stats.completion == Completion::Complete => Decision::No(format!(
            "exhausted search: the invariants agree, but no colour-preserving bijection is a functor ({} nodes)",
            stats.nodes
        )),
        None => Decision::Undecided(out_of_budget(&stats, "an isomorphism")),
    };
    Ok(Answer {
        decision,
        nodes: stats.nodes,
    })
}

/// Decides `p ≅ q` for thin categories. `Err` only on a failed re-check (a bug).
pub fn thin_isomorphism(
    p: &Preorder,
    q: &Preorder,
    budget: &Budget,
) -> Result<Answer<(MonotoneMap, MonotoneMap)>, String> {
    if p.n_objects() != q.n_objects() {
        return Ok(Answer {
            decision: Decision::No(format!(
                "different numbers of objects: {} and {}",
                p.n_objects(),
                q.n_objects()
            )),
            nodes: 0,
        });
    }
    let (m, stats) = component_isomorphism(p, q, true, budget);
    let decision = match m {
        Matching::Found(m) => {
            let (f, g) = iso_from_matching(p, q, &m);
            check_thin_isomorphism(p, q, &f, &g).map_err(|e| {
                format!(
                    "bug: the isomorphism found fails the core's check: {}",
                    e.kind()
                )
            })?;
            Decision::Yes((f, g))
        }
        Matching::None(r) => Decision::No(r),
        Matching::Undecided(s) => Decision::Undecided(out_of_budget(&s, "an isomorphism")),
    };
    Ok(Answer {
        decision,
        nodes: stats.nodes,
    })
}

/// The preorder of an explicit category whose hom-sets have at most one arrow, or the first
/// hom-set with more (`(x, y, size)`).
pub fn as_preorder(c: &FiniteCategory) -> Result<Preorder, (ObjId, ObjId, usize)> {
    let mut seen = hashbrown::HashMap::new();
    for a in c.arrows() {
        let k = seen.entry((c.dom(a), c.cod(a))).or_insert(0usize);
        *k += 1;
        if *k > 1 {
            return Err((c.dom(a), c.cod(a), c.hom(c.dom(a), c.cod(a)).count()));
        }
    }
    let edges: Vec<(usize, usize)> = c
        .arrows()
        .map(|a| (c.dom(a).index(), c.cod(a).index()))
        .collect();
    let mut p = Preorder::from_relation(c.n_objects(), &edges)
        .map_err(|_| (ObjId::default(), ObjId::default(), 0))?;
    if let Some(names) = c.object_names() {
        let _ = p.set_names(Some(names.to_vec()));
    }
    Ok(p)
}

/// Decides `a ≅ b` for categories of either kind.
pub fn any_isomorphism(
    a: &AnyCategory,
    b: &AnyCategory,
    budget: &Budget,
) -> Result<Answer<AnyIso>, String> {
    let thin = |r: Answer<(MonotoneMap, MonotoneMap)>| Answer {
        nodes: r.nodes,
        decision: match r.decision {
            Decision::Yes((f, g)) => Decision::Yes(AnyIso::Thin(f, g)),
            Decision::No(s) => Decision::No(s),
            Decision::Undecided(s) => Decision::Undecided(s),
        },
    };
    match (a, b) {
        (AnyCategory::Explicit(c), AnyCategory::Explicit(d)) => {
            let r = isomorphism(c, d, budget)?;
            Ok(Answer {
                nodes: r.nodes,
                decision: match r.decision {
                    Decision::Yes(w) => Decision::Yes(AnyIso::Explicit(w)),
                    Decision::No(s) => Decision::No(s),
                    Decision::Undecided(s) => Decision::Undecided(s),
                },
            })
        }
        (AnyCategory::Thin(p), AnyCategory::Thin(q)) => Ok(thin(thin_isomorphism(p, q, budget)?)),
        (AnyCategory::Explicit(c), AnyCategory::Thin(q)) => match as_preorder(c) {
            Ok(p) => Ok(thin(thin_isomorphism(&p, q, budget)?)),
            Err((x, y, k)) => Ok(not_thin(c, x, y, k, "first")),
        },
        (AnyCategory::Thin(p), AnyCategory::Explicit(d)) => match as_preorder(d) {
            Ok(q) => Ok(thin(thin_isomorphism(p, &q, budget)?)),
            Err((x, y, k)) => Ok(not_thin(d, x, y, k, "second")),
        },
    }
}

fn not_thin<W>(c: &FiniteCategory, x: ObjId, y: ObjId, k: usize, which: &str) -> Answer<W> {
    Answer {
        decision: Decision::No(format!(
            "the other category is thin, but the {which} has {k} arrows {} → {}",
            c.object_name(x),
            c.object_name(y)
        )),
        nodes: 0,
    }
}
