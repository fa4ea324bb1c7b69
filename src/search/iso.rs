//! Deciding whether two finite categories are isomorphic.
//!
//! # Design
//!
//! Invariants first ([`super::invariants::first_difference`]: counts, hom-set size profiles,
//! isomorphisms, idempotents, element orders), then colour refinement in lockstep
//! ([`super::invariants::refine`]); either can reject, with the invariant in words. Otherwise the
//! functor search of [`super::functors`] looks for a colour-preserving functor that is bijective
//! on objects and arrows. Its inverse is read off, and the pair is re-checked by
//! [`crate::core::check_isomorphism`] before it is returned: a failed re-check is
//! [`SearchError::WitnessRejected`], never an answer. An exhausted search is a negative answer that says so; a search
//! out of budget is [`Decision::Undecided`].
//!
//! Thin categories go to [`super::thin`] (isomorphism of preorders on the bitsets). A thin and
//! an explicit category are compared by reading the explicit one as a preorder when all its
//! hom-sets have at most one arrow (otherwise they are not isomorphic: a hom-set size differs).
//!
//! Inputs are checked categories ([`Category`], [`Preorder`], or [`Checked`] for either), so an
//! answer is never given about a table that breaks the axioms.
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
use super::error::SearchError;
use super::functors::{first_unchecked, Colouring, Constraints};
use super::invariants::{first_difference, refine, Refined};
use super::thin::{component_isomorphism, iso_from_matching, Matching};
use crate::core::thin_functor::{check_thin_isomorphism, MonotoneMap};
use crate::core::{check_isomorphism, ArrowId, Category, Checked, FiniteCategory, Functor, ObjId};
use crate::core::{IsoWitness, Preorder, ThinError};
use std::fmt;

/// A three-way answer with a witness when positive.
#[derive(Debug, Clone, PartialEq, Eq)]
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

    /// The same answer with the witness mapped.
    pub fn map<V>(self, f: impl FnOnce(W) -> V) -> Decision<V> {
        match self {
            Decision::Yes(w) => Decision::Yes(f(w)),
            Decision::No(r) => Decision::No(r),
            Decision::Undecided(r) => Decision::Undecided(r),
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

impl<W> Answer<W> {
    /// The same answer with the witness mapped.
    pub fn map<V>(self, f: impl FnOnce(W) -> V) -> Answer<V> {
        Answer {
            decision: self.decision.map(f),
            nodes: self.nodes,
        }
    }
}

/// The inverse of a functor that is bijective on objects and arrows.
pub(crate) fn inverse_functor(c: &FiniteCategory, d: &FiniteCategory, f: &Functor) -> Functor {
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

/// Decides `c ≅ d` for explicit categories. `Err` only when the kernel rejects the witness
/// found ([`SearchError::WitnessRejected`], an internal error).
///
/// Complexity: invariants and refinement `O(rounds · composable pairs)`; the search is
/// exponential in the number of generators in the worst case.
pub fn isomorphism(
    c: &Category,
    d: &Category,
    budget: &Budget,
) -> Result<Answer<IsoWitness>, SearchError> {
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
    let (found, stats) = first_unchecked(c, d, &cons, budget);
    let decision = match found {
        Some(f) => {
            let w = IsoWitness {
                backward: inverse_functor(c, d, &f),
                forward: f,
            };
            check_isomorphism(c, d, &w)
                .map_err(|e| SearchError::rejected("the isomorphism found", e))?;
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

/// Decides `p ≅ q` for thin categories. `Err` only when the kernel rejects the witness found
/// (an internal error).
pub fn thin_isomorphism(
    p: &Preorder,
    q: &Preorder,
    budget: &Budget,
) -> Result<Answer<(MonotoneMap, MonotoneMap)>, SearchError> {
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
            check_thin_isomorphism(p, q, &f, &g)
                .map_err(|e| SearchError::rejected("the isomorphism found", e.kind()))?;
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

/// Why an explicit category was not read as a preorder.
#[derive(Debug, Clone, PartialEq, Eq)]
#[non_exhaustive]
pub enum NotThin {
    /// A hom-set has two or more arrows.
    HomSet {
        /// The domain of the hom-set.
        from: ObjId,
        /// The codomain of the hom-set.
        to: ObjId,
        /// Its number of arrows (at least 2).
        arrows: usize,
    },
    /// The preorder's closure would exceed the kernel's memory budget.
    TooLarge(ThinError),
}

impl fmt::Display for NotThin {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            NotThin::HomSet { from, to, arrows } => write!(
                f,
                "{arrows} arrows between objects {} and {}",
                from.index(),
                to.index()
            ),
            NotThin::TooLarge(e) => write!(f, "{e}"),
        }
    }
}

impl std::error::Error for NotThin {}

/// The preorder of an explicit category whose hom-sets have at most one arrow (the same
/// category, up to the identity-on-objects isomorphism), or why not.
pub fn as_preorder(c: &Category) -> Result<Preorder, NotThin> {
    let mut seen = hashbrown::HashMap::new();
    for a in c.arrows() {
        let k = seen.entry((c.dom(a), c.cod(a))).or_insert(0usize);
        *k += 1;
        if *k > 1 {
            return Err(NotThin::HomSet {
                from: c.dom(a),
                to: c.cod(a),
                arrows: c.hom(c.dom(a), c.cod(a)).count(),
            });
        }
    }
    let edges: Vec<(usize, usize)> = c
        .arrows()
        .map(|a| (c.dom(a).index(), c.cod(a).index()))
        .collect();
    let mut p = Preorder::from_relation(c.n_objects(), &edges).map_err(NotThin::TooLarge)?;
    if let Some(names) = c.object_names() {
        let _ = p.set_names(Some(names.to_vec()));
    }
    Ok(p)
}

/// Decides `a ≅ b` for checked categories of either kind.
pub fn any_isomorphism(
    a: &Checked,
    b: &Checked,
    budget: &Budget,
) -> Result<Answer<AnyIso>, SearchError> {
    let thin = |r: Answer<(MonotoneMap, MonotoneMap)>| r.map(|(f, g)| AnyIso::Thin(f, g));
    match (a, b) {
        (Checked::Explicit(c), Checked::Explicit(d)) => {
            Ok(isomorphism(c, d, budget)?.map(AnyIso::Explicit))
        }
        (Checked::Thin(p), Checked::Thin(q)) => Ok(thin(thin_isomorphism(p, q, budget)?)),
        (Checked::Explicit(c), Checked::Thin(q)) => match as_preorder(c) {
            Ok(p) => Ok(thin(thin_isomorphism(&p, q, budget)?)),
            Err(e) => not_thin(c, e, "first"),
        },
        (Checked::Thin(p), Checked::Explicit(d)) => match as_preorder(d) {
            Ok(q) => Ok(thin(thin_isomorphism(p, &q, budget)?)),
            Err(e) => not_thin(d, e, "second"),
        },
    }
}

fn not_thin<W>(c: &FiniteCategory, e: NotThin, which: &str) -> Result<Answer<W>, SearchError> {
    match e {
        NotThin::HomSet { from, to, arrows } => Ok(Answer {
            decision: Decision::No(format!(
                "the other category is thin, but the {which} has {arrows} arrows {} → {}",
                c.object_name(from),
                c.object_name(to)
            )),
            nodes: 0,
        }),
        NotThin::TooLarge(e) => Err(SearchError::PreorderTooLarge(e)),
    }
}
