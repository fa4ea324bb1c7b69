//! Canonical forms of explicit finite categories: two categories get the same canonical form
//! exactly when they are isomorphic.
//!
//! # Design
//!
//! A category is determined up to isomorphism by its composition table as a partial binary
//! operation on arrows (identities are the two-sided units, the ends of an arrow are the
//! identities it composes with). So the canonical form is a canonical *labelling* of the arrows,
//! and the form itself is the relabelled table, printed in the composition-table format
//! (`m[i][j]` = `i∘j`, or `n` when undefined); objects are numbered in the order of their
//! identities.
//!
//! The labelling is found as nauty finds one for graphs ([`search`]): colour refinement on the
//! arrows using the composition structure ([`refine`]: identity or not, endo or not, hom-set
//! sizes, then the multisets of colours of composites in each row and column), then an
//! individualisation-refinement search whose leaves are labellings, keeping the leaf with the
//! lexicographically smallest relabelled table, with pruning by the automorphisms found. The
//! form is an invariant because every step commutes with isomorphisms, and complete because the
//! table it prints determines the category (see [`search`] for the argument).
//!
//! The canonical category is built with [`crate::construct::relabel`], and
//! [`Canonical::verify`] hands the relabelling and its inverse to the core's
//! [`crate::core::check_isomorphism`], so every printed form comes with a checked isomorphism
//! from the input.
//!
//! [`graph`] encodes a category as a vertex-coloured graph for nauty and Traces (the benchmark
//! and the cross-check tests).
//!
//! # Example
//!
//! ```
//! use catcheck::canon::canonical_form;
//! use catcheck::construct::{cyclic_group, relabel};
//! let z4 = cyclic_group(4);
//! let (r, _) = relabel(&z4, &[0], &[2, 0, 3, 1]).unwrap();
//! let (a, b) = (canonical_form(&z4).unwrap(), canonical_form(&r).unwrap());
//! assert_eq!(a.table_line(), b.table_line());
//! a.verify(&z4).unwrap();
//! ```

pub mod graph;
pub mod refine;
pub mod search;

use crate::core::axioms::{check_category, AssocMethod};
use crate::core::explicit::FiniteCategory;
use crate::core::functor::{check_isomorphism, Functor, IsoWitness};
use crate::core::ids::{ArrowId, ObjId};
pub use search::SearchStats;
use std::fmt;

/// The largest category given a canonical form: the certificates are `m×m` tables, three of
/// which are held at a time (64 MiB each at this size).
pub const MAX_ARROWS: usize = 4096;

/// The default node budget of the canonical search.
pub const DEFAULT_MAX_NODES: u64 = 10_000_000;

/// Why no canonical form was computed.
#[derive(Debug, Clone, PartialEq, Eq)]
#[non_exhaustive]
pub enum CanonError {
    /// The input is not a category (the first violation, described).
    NotACategory(String),
    /// More arrows than [`MAX_ARROWS`].
    TooLarge {
        /// The number of arrows.
        arrows: usize,
    },
    /// The search exceeded its node budget.
    OutOfBudget {
        /// Nodes visited.
        nodes: u64,
    },
}

impl fmt::Display for CanonError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            CanonError::NotACategory(s) => write!(f, "not a category: {s}"),
            CanonError::TooLarge { arrows } => write!(
                f,
                "{arrows} arrows, above the limit of {MAX_ARROWS} for a canonical form"
            ),
            CanonError::OutOfBudget { nodes } => write!(
                f,
                "the canonical search stopped after {nodes} tree nodes (the budget) without finishing"
            ),
        }
    }
}

impl std::error::Error for CanonError {}

/// A canonical form with the labelling that produced it.
#[derive(Debug, Clone)]
pub struct Canonical {
    /// `arrows[a]`: the canonical index of arrow `a`.
    pub arrows: Vec<usize>,
    /// `objects[x]`: the canonical index of object `x` (in the order of the identities).
    pub objects: Vec<usize>,
    /// The canonical category (the input relabelled).
    pub category: FiniteCategory,
    /// The certificate: the canonical table, row-major, `m` for undefined.
    pub certificate: Vec<u32>,
    /// Search counters.
    pub stats: SearchStats,
}

impl Canonical {
    /// The canonical form as a composition-table line.
    pub fn table_line(&self) -> String {
        crate::theory::table::to_line(&self.category)
    }

    /// A 64-bit FNV-1a hash of the certificate (for display; equality of forms is equality of
    /// certificates).
    pub fn hash(&self) -> u64 {
        let mut h: u64 = 0xcbf29ce484222325;
        for &x in std::iter::once(&(self.certificate.len() as u32)).chain(&self.certificate) {
            for b in x.to_le_bytes() {
                h ^= b as u64;
                h = h.wrapping_mul(0x100000001b3);
            }
        }
        h
    }

    /// Re-checks with the core that the relabelling is an isomorphism from `source` onto the
    /// canonical category.
    pub fn verify(&self, source: &FiniteCategory) -> Result<(), String> {
        let inv = |p: &[usize]| {
            let mut v = vec![0usize; p.len()];
            for (i, &x) in p.iter().enumerate() {
                v[x] = i;
            }
            v
        };
        let (ia, io) = (inv(&self.arrows), inv(&self.objects));
        let fwd = Functor {
            objects: self.objects.iter().map(|&x| oid(x)).collect(),
            arrows: self.arrows.iter().map(|&a| aid(a)).collect(),
        };
        let bwd = Functor {
            objects: io.iter().map(|&x| oid(x)).collect(),
            arrows: ia.iter().map(|&a| aid(a)).collect(),
        };
        check_isomorphism(
            source,
            &self.category,
            &IsoWitness {
                forward: fwd,
                backward: bwd,
            },
        )
        .map_err(|e| e.to_string())
    }
}

fn oid(i: usize) -> ObjId {
    ObjId::new(i).expect("in range")
}
fn aid(i: usize) -> ArrowId {
    ArrowId::new(i).expect("in range")
}

/// The canonical form of a category, with the default node budget.
///
/// # Arguments
/// `c`: an explicit category; it is checked first (an invalid table has no canonical form).
///
/// # Returns
/// The canonical labelling and the relabelled category; two inputs give equal
/// [`Canonical::certificate`]s (and table lines) exactly when they are isomorphic.
///
/// # Complexity
/// Refinement is `O(P log P)` per round for `P` composable pairs; the search is exponential in
/// the worst case and small for the categories met in practice (see [`search`]).
pub fn canonical_form(c: &FiniteCategory) -> Result<Canonical, CanonError> {
    canonical_form_with_budget(c, DEFAULT_MAX_NODES)
}

/// As [`canonical_form`] with a budget on search-tree nodes.
pub fn canonical_form_with_budget(
    c: &FiniteCategory,
    max_nodes: u64,
) -> Result<Canonical, CanonError> {
    if c.n_arrows() > MAX_ARROWS {
        return Err(CanonError::TooLarge {
            arrows: c.n_arrows(),
        });
    }
    let rep = check_category(c, AssocMethod::Generators, 1);
    if let Some(v) = rep.violations.first() {
        return Err(CanonError::NotACategory(v.describe(c)));
    }
    canonical_form_unchecked(c, max_nodes)
}

/// As [`canonical_form_with_budget`] for a category already known to be valid (the enumerator's
/// output) and of at most [`MAX_ARROWS`] arrows; the caller guarantees both (an invalid table
/// may panic in the relabelling).
pub fn canonical_form_unchecked(
    c: &FiniteCategory,
    max_nodes: u64,
) -> Result<Canonical, CanonError> {
    let col = refine::initial(c);
    let (lab, cert, stats) = search::canonical_labelling(c, col, max_nodes)
        .map_err(|e| CanonError::OutOfBudget { nodes: e.nodes })?;
    let arrows: Vec<usize> = lab.iter().map(|&p| p as usize).collect();
    let mut xs: Vec<ObjId> = c.objects().collect();
    xs.sort_by_key(|&x| arrows[c.identity(x).index()]);
    let mut objects = vec![0usize; c.n_objects()];
    for (i, x) in xs.iter().enumerate() {
        objects[x.index()] = i;
    }
    let (category, _) = crate::construct::relabel(c, &objects, &arrows)
        .map_err(|e| CanonError::NotACategory(e.to_string()))?;
    Ok(Canonical {
        arrows,
        objects,
        category,
        certificate: cert,
        stats,
    })
}
