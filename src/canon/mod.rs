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
//! The input is a checked [`Category`] (an invalid table has no canonical form; the kernel's
//! [`Category::new`] refuses it first). The canonical category is built with
//! [`crate::construct::relabel`], and [`canonical_form`] hands the relabelling and its inverse
//! to the core's [`crate::core::check_isomorphism`] ([`Canonical::verify`]) before returning,
//! so every form comes with a checked isomorphism from the input.
//!
//! `lexmin` computes another canonical form, the SmallCategories database's: the
//! lexicographically least table with the identities first, by a branch and bound over the
//! relabellings (refinement cannot be used there).
//!
//! `catcheck_gen::nauty` (in the test generators' crate) encodes a category as a vertex-coloured
//! graph for nauty and Traces (the benchmark and the cross-check tests).
//!
//! # Example
//!
//! ```
//! use catcheck::canon::canonical_form;
//! use catcheck::construct::{cyclic_group, relabel};
//! let z4 = cyclic_group(4).unwrap();
//! let (r, _) = relabel(&z4, &[0], &[2, 0, 3, 1]).unwrap();
//! let (a, b) = (canonical_form(&z4).unwrap(), canonical_form(&r).unwrap());
//! assert_eq!(a.table_line(), b.table_line());
//! a.verify(&z4).unwrap();
//! ```

pub(crate) mod lexmin;
pub mod refine;
pub mod search;

use crate::core::functor::{check_isomorphism_until, CheckStopped, Functor, IsoWitness};
use crate::core::ids::{ArrowId, ObjId};
use crate::core::Category;
use crate::search::budget::{Budget, Report};
pub use lexmin::{lexmin_form, lexmin_form_with_budget, lexmin_form_within};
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
    /// The relabelling found is not an isomorphism onto the canonical category (an internal
    /// error: the kernel's reason).
    WitnessRejected(String),
    /// The deadline of the budget passed first (the answer is "undecided").
    OutOfTime {
        /// The phase: `initial colouring`, `colour refinement`, `canonical search`,
        /// `certificate of a leaf`, `kernel check of the relabelling`.
        phase: &'static str,
        /// How far it got, in words (counters of the search included).
        progress: String,
        /// Tree nodes visited.
        nodes: u64,
    },
}

impl CanonError {
    /// Whether this is an internal error (a failed re-check).
    pub fn is_internal(&self) -> bool {
        matches!(self, CanonError::WitnessRejected(_))
    }
}

impl fmt::Display for CanonError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            CanonError::TooLarge { arrows } => write!(
                f,
                "{arrows} arrows, above the limit of {MAX_ARROWS} for a canonical form"
            ),
            CanonError::OutOfBudget { nodes } => write!(
                f,
                "the canonical search stopped after {nodes} tree nodes (the budget) without finishing"
            ),
            CanonError::OutOfTime {
                phase, progress, ..
            } => write!(f, "the time limit passed in the {phase}: {progress}"),
            CanonError::WitnessRejected(s) => write!(
                f,
                "internal error: the canonical relabelling fails the kernel's isomorphism check: {s}"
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
    /// The canonical category (the input relabelled), checked by the kernel.
    pub category: Category,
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
    /// canonical category ([`canonical_form`] has done so before returning).
    pub fn verify(&self, source: &Category) -> Result<(), CanonError> {
        // A predicate that never says stop never stops the check.
        self.verify_until(source, &|| false)
    }

    /// [`Canonical::verify`] that asks `stop` as the kernel's check goes
    /// ([`crate::core::check_isomorphism_until`]); [`CanonError::OutOfTime`] (phase `kernel
    /// check of the relabelling`) when it says stop.
    pub fn verify_until(
        &self,
        source: &Category,
        stop: &dyn Fn() -> bool,
    ) -> Result<(), CanonError> {
        check_isomorphism_until(
            source,
            &self.category,
            &witness(&self.arrows, &self.objects),
            stop,
        )
        .map_err(|s| stopped_in_check(s, self.stats.nodes))?
        .map_err(|e| CanonError::WitnessRejected(e.to_string()))
    }
}

/// The isomorphism of a relabelling (`arrows[a]`, `objects[x]`: the new labels) and its inverse.
fn witness(arrows: &[usize], objects: &[usize]) -> IsoWitness {
    let inv = |p: &[usize]| {
        let mut v = vec![0usize; p.len()];
        for (i, &x) in p.iter().enumerate() {
            v[x] = i;
        }
        v
    };
    let (ia, io) = (inv(arrows), inv(objects));
    IsoWitness {
        forward: Functor {
            objects: objects.iter().map(|&x| oid(x)).collect(),
            arrows: arrows.iter().map(|&a| aid(a)).collect(),
        },
        backward: Functor {
            objects: io.iter().map(|&x| oid(x)).collect(),
            arrows: ia.iter().map(|&a| aid(a)).collect(),
        },
    }
}

/// The error of a kernel check of the relabelling stopped by the deadline.
fn stopped_in_check(s: CheckStopped, nodes: u64) -> CanonError {
    CanonError::OutOfTime {
        phase: "kernel check of the relabelling",
        progress: s.to_string(),
        nodes,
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
/// `c`: a checked explicit category.
///
/// # Returns
/// The canonical labelling and the relabelled category; two inputs give equal
/// [`Canonical::certificate`]s (and table lines) exactly when they are isomorphic. The
/// relabelling has been re-checked by the kernel.
///
/// # Complexity
/// Refinement is `O(P log P)` per round for `P` composable pairs; the search is exponential in
/// the worst case and small for the categories met in practice (see [`search`]).
pub fn canonical_form(c: &Category) -> Result<Canonical, CanonError> {
    canonical_form_with_budget(c, DEFAULT_MAX_NODES)
}

/// As [`canonical_form`] with a budget on search-tree nodes.
pub fn canonical_form_with_budget(c: &Category, max_nodes: u64) -> Result<Canonical, CanonError> {
    canonical_form_within(c, max_nodes, &Budget::unlimited())
}

/// As [`canonical_form_with_budget`], also stopping when `budget`'s deadline passes
/// ([`CanonError::OutOfTime`], with the phase and how far it got): the clock is read in the
/// initial colouring, in every refinement, at every search node and in every leaf's
/// certificate. (`budget.max_nodes` is not used: `max_nodes` is the node budget.)
pub fn canonical_form_within(
    c: &Category,
    max_nodes: u64,
    budget: &Budget,
) -> Result<Canonical, CanonError> {
    if c.n_arrows() > MAX_ARROWS {
        return Err(CanonError::TooLarge {
            arrows: c.n_arrows(),
        });
    }
    budget.report(Report::Phase("colour refinement"));
    let col = refine::initial_within(c, budget).map_err(|e| CanonError::OutOfTime {
        phase: e.phase,
        progress: e.progress,
        nodes: 0,
    })?;
    budget.report(Report::Phase("canonical search"));
    let (lab, cert, stats) = search::canonical_labelling_within(c, col, max_nodes, budget)
        .map_err(|e| match e.time {
            None => CanonError::OutOfBudget { nodes: e.nodes },
            Some((phase, progress)) => CanonError::OutOfTime {
                phase,
                progress,
                nodes: e.nodes,
            },
        })?;
    let arrows: Vec<usize> = lab.iter().map(|&p| p as usize).collect();
    let mut xs: Vec<ObjId> = c.objects().collect();
    xs.sort_by_key(|&x| arrows[c.identity(x).index()]);
    let mut objects = vec![0usize; c.n_objects()];
    for (i, x) in xs.iter().enumerate() {
        objects[x.index()] = i;
    }
    relabelled(c, arrows, objects, cert, stats, budget)
}

/// The canonical form of `c` under the relabelling `arrows`, `objects` (new labels), with its
/// certificate: the relabelled category, re-checked by the kernel as isomorphic to `c`
/// ([`Canonical::verify`]). The last step of every form in this module.
fn relabelled(
    c: &Category,
    arrows: Vec<usize>,
    objects: Vec<usize>,
    certificate: Vec<u32>,
    stats: SearchStats,
    budget: &Budget,
) -> Result<Canonical, CanonError> {
    budget.report(Report::Phase("re-check"));
    let (table, _) = crate::construct::relabel_table(c, &objects, &arrows)
        .map_err(|e| CanonError::WitnessRejected(e.to_string()))?;
    // The kernel checks the isomorphism from `c` onto the relabelled table once; that makes the
    // table a category (Category::isomorphic_image_until), with no second check of its axioms.
    let category = Category::isomorphic_image_until(c, table, &witness(&arrows, &objects), &|| {
        budget.expired()
    })
    .map_err(|s| stopped_in_check(s, stats.nodes))?
    .map_err(|e| CanonError::WitnessRejected(e.1.to_string()))?;
    Ok(Canonical {
        arrows,
        objects,
        category,
        certificate,
        stats,
    })
}
