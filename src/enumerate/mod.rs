//! Enumeration of every category with `n` arrows, each once up to isomorphism.
//!
//! # Design
//!
//! Generation is orderly, in two stages, so that nothing is stored and nothing is deduplicated
//! after the fact:
//!
//! 1. `shape`: the object structure, i.e. the number of non-identity arrows in each hom-set, a
//!    `k×k` matrix taken up to simultaneous permutation of rows and columns (one lexicographically
//!    smallest representative per class), dropping matrices that cannot be closed under
//!    composition.
//! 2. [`fill`]: for each shape, a backtracking search over the composites of non-identity
//!    arrows, checking associativity as soon as a triple is defined, and keeping only tables that
//!    are lexicographically smallest in their orbit under the layout's symmetry group
//!    (object automorphisms of the shape × permutations inside each hom-set). The lex-leader
//!    test runs on every partial table, which prunes all but one branch per orbit early.
//!
//! The two stages are independent: isomorphic categories have conjugate shapes, and within one
//! layout isomorphic tables are exactly the orbits of the group (proved in the module docs of
//! `shape` and [`fill`]). The tests check the result three ways: against the published totals
//! (OEIS A125696, A058129), against a brute-force count that tries every table and every
//! relabelling, and with the canonical form of [`crate::canon`] (no two emitted categories share
//! one, and the core accepts each).
//!
//! A category is skeletal when no two distinct objects are isomorphic; [`is_skeletal`] tests it
//! on the table. [`census`] runs the enumerator for `catcheck enumerate`: every category it hands
//! out is a checked [`Category`] (the kernel's check, Light's test), and with `verify` it also
//! checks with canonical forms that no two are isomorphic and that the skeleton of each
//! ([`crate::search::skeleton`]) is among the skeletal categories of its own size.
//!
//! The inner loop (the filler) works on raw byte tables of its own layout; only the categories
//! it emits are built as tables and checked, so the checks cost a small fraction of the run.
//!
//! # Example
//!
//! ```
//! use catcheck::enumerate::{enumerate, Options};
//! let s = enumerate(&Options { arrows: 3, objects: None, skeletal: false }, &mut |_| {});
//! assert_eq!(s.total(), 11);
//! assert_eq!(s.by_objects[&1], 7); // the monoids of order 3
//! ```

pub mod fill;
pub mod labelled;
pub(crate) mod shape;
pub mod split;

pub use fill::is_skeletal;
pub use shape::{shapes, Layout, Shape};

use crate::canon::{canonical_form, CanonError};
use crate::core::explicit::FiniteCategory;
use crate::core::{Category, InvalidCategory};
use crate::search::SearchError;
use hashbrown::HashSet;
use std::collections::BTreeMap;
use std::fmt;

/// The largest number of arrows accepted (arrow ids are bytes in the search).
pub const MAX_ARROWS: usize = 12;

/// What to enumerate.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Options {
    /// The number of arrows (identities included).
    pub arrows: usize,
    /// Only categories with this many objects.
    pub objects: Option<usize>,
    /// Only skeletal categories.
    pub skeletal: bool,
}

/// One category produced by the enumerator, in the layout of its shape.
pub struct Found<'a> {
    /// The layout (identities first, then the hom-sets).
    pub layout: &'a Layout,
    /// `table[g*n + f]` = `g∘f`, or [`fill::NONE`] when not composable.
    pub table: &'a [u8],
    /// Whether it is skeletal.
    pub skeletal: bool,
}

impl Found<'_> {
    /// The category, checked by the kernel (Light's test); `Err` would be a defect of the
    /// enumerator (the tests check that it never happens).
    pub fn category(&self) -> Result<Category, Box<InvalidCategory>> {
        Category::new(to_table(self.layout, self.table))
    }
}

/// The explicit table of a full table in a layout (a category by construction; checked by
/// [`Found::category`]).
fn to_table(lay: &Layout, table: &[u8]) -> FiniteCategory {
    let n = lay.n;
    let ends: Vec<(usize, usize)> = (0..n)
        .map(|a| (lay.dom[a] as usize, lay.cod[a] as usize))
        .collect();
    let ids: Vec<usize> = (0..lay.shape.k).collect();
    crate::construct::table_from_fn(lay.shape.k, &ends, &ids, |g, f| table[g * n + f] as usize)
        .expect("a layout of at most MAX_ARROWS arrows fits")
}

/// Counts of one run.
#[derive(Debug, Clone, Default, PartialEq, Eq)]
pub struct Stats {
    /// Categories generated (after the `skeletal` filter), per number of objects.
    pub by_objects: BTreeMap<usize, u64>,
    /// Skeletal categories among all generated (before the filter), per number of objects.
    pub skeletal_by_objects: BTreeMap<usize, u64>,
    /// Shapes visited.
    pub shapes: u64,
    /// Search nodes visited.
    pub nodes: u64,
}

impl Stats {
    /// The number of categories generated (saturating at `u64::MAX`).
    pub fn total(&self) -> u64 {
        self.by_objects
            .values()
            .fold(0u64, |a, &c| a.saturating_add(c))
    }

    /// The number of skeletal categories generated (saturating at `u64::MAX`).
    pub fn skeletal_total(&self) -> u64 {
        self.skeletal_by_objects
            .values()
            .fold(0u64, |a, &c| a.saturating_add(c))
    }
}

/// Enumerates the categories with `opts.arrows` arrows, calling `visit` on each (kept by the
/// filters) exactly once up to isomorphism.
///
/// Returns the counts per object number. Panics if `opts.arrows > MAX_ARROWS` (callers check).
///
/// Complexity: exponential in `n`; n = 7 takes seconds, see BENCHMARKS.md for the figures.
pub fn enumerate(opts: &Options, visit: &mut dyn FnMut(&Found)) -> Stats {
    enumerate_with_progress(opts, visit, &mut |_, _, _| {})
}

/// As [`enumerate`], calling `progress(k, shapes done, shapes of k)` after each shape.
pub fn enumerate_with_progress(
    opts: &Options,
    visit: &mut dyn FnMut(&Found),
    progress: &mut dyn FnMut(usize, usize, usize),
) -> Stats {
    enumerate_budgeted(opts, visit, progress, &crate::search::Budget::unlimited())
        .expect("an unlimited budget does not run out")
}

/// As [`enumerate_with_progress`] within `budget`: `None` when it runs out (the clock is read
/// while building each shape's group and every few search nodes).
pub(crate) fn enumerate_budgeted(
    opts: &Options,
    visit: &mut dyn FnMut(&Found),
    progress: &mut dyn FnMut(usize, usize, usize),
    budget: &crate::search::Budget,
) -> Option<Stats> {
    assert!(opts.arrows <= MAX_ARROWS, "at most {MAX_ARROWS} arrows");
    let n = opts.arrows;
    let mut stats = Stats::default();
    let ks: Vec<usize> = match opts.objects {
        Some(k) => vec![k],
        None => (0..=n).collect(),
    };
    for k in ks {
        let shs = shape::shapes_until(n, k, &|| budget.expired())?;
        if shs.is_empty() {
            continue;
        }
        let mut count = 0u64;
        let mut skel = 0u64;
        for (i, sh) in shs.iter().enumerate() {
            let lay = Layout::new(sh);
            let mut filler = fill::Filler::with_budget(&lay, budget.clone())?;
            filler.run(&mut |tab| {
                let s = is_skeletal(&lay, tab);
                if s {
                    skel += 1;
                }
                if opts.skeletal && !s {
                    return;
                }
                count += 1;
                visit(&Found {
                    layout: &lay,
                    table: tab,
                    skeletal: s,
                });
            });
            if filler.stopped {
                return None;
            }
            stats.nodes += filler.nodes;
            stats.shapes += 1;
            progress(k, i + 1, shs.len());
        }
        stats.by_objects.insert(k, count);
        stats.skeletal_by_objects.insert(k, skel);
    }
    Some(stats)
}

/// What [`census`] runs.
#[derive(Debug, Clone)]
pub struct Census {
    /// What to enumerate.
    pub options: Options,
    /// Also check with canonical forms that the categories are pairwise non-isomorphic and that
    /// the skeleton of each is among the skeletal categories that the enumerator generates with
    /// as many arrows and objects as the skeleton has (those of this run for a skeletal
    /// category, a separate run of that cell otherwise).
    pub verify: bool,
}

/// The outcome of the checks of [`Census::verify`].
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Verified {
    /// The number of distinct canonical forms (the number of categories).
    pub distinct_forms: usize,
    /// The number of distinct skeletons, all found among the skeletal categories.
    pub distinct_skeletons: usize,
}

/// The result of [`census`].
#[derive(Debug, Clone)]
pub struct CensusReport {
    /// The counts.
    pub stats: Stats,
    /// The verification, when asked for.
    pub verified: Option<Verified>,
    /// The wall-clock time of the enumeration itself (with the per-category checks, without
    /// the second pass of the verification over the skeletal categories).
    pub enumeration: std::time::Duration,
}

/// Why a census stopped. Every variant but [`EnumerateError::Visit`] is an internal error: a
/// check of the enumerator's output failed.
#[derive(Debug)]
#[non_exhaustive]
pub enum EnumerateError {
    /// A generated table is not a category.
    NotACategory(Box<InvalidCategory>),
    /// Two generated categories have the same canonical form (the table line of the second).
    DuplicateForm(String),
    /// Skeletons of generated categories missing from the skeletal categories generated.
    SkeletonsMissing(usize),
    /// A canonical form could not be computed.
    Canon(CanonError),
    /// A skeleton could not be computed.
    Skeleton(SearchError),
    /// The visitor failed (e.g. writing the tables to a file).
    Visit(std::io::Error),
    /// A shape of the cell has a layout group too large for the filler's tables (more than
    /// [`fill::MAX_GROUP`] permutations): the cell is not enumerated (undecided, not refused
    /// as wrong input).
    GroupTooLarge {
        /// The number of objects of the shape.
        objects: usize,
        /// The order of its layout group (saturated at `u128::MAX`).
        order: u128,
    },
    /// The filler's group tables would take more than [`fill::MAX_GROUP_BYTES`] bytes (the
    /// shape with the most, or all the shapes of the cell together, which the plan holds at
    /// once): estimated before anything is built; undecided, not wrong input.
    TablesTooLarge {
        /// The number of objects of the shape with the largest tables.
        objects: usize,
        /// The bytes of that shape's tables ([`fill::table_bytes`]).
        bytes: u128,
        /// The bytes of the tables of every shape of the cell.
        total: u128,
    },
    /// The time limit or the node limit ran out (`catcheck enumerate --timeout`,
    /// `--max-nodes`): undecided, with how far the census got.
    OutOfBudget {
        /// The phase, in words, with how far it got in it.
        phase: String,
        /// The search nodes visited (the plan's and the units' finished in order).
        nodes: u64,
        /// The work units finished, in order (none before the plan is made).
        units_done: u64,
        /// The work units of the part (0 before the plan is made).
        units: u64,
        /// The categories counted in the units finished.
        found: u64,
    },
}

impl EnumerateError {
    /// Whether this is an internal error (a failed check of the enumerator's output).
    pub fn is_internal(&self) -> bool {
        !matches!(
            self,
            EnumerateError::Visit(_)
                | EnumerateError::GroupTooLarge { .. }
                | EnumerateError::TablesTooLarge { .. }
                | EnumerateError::OutOfBudget { .. }
        )
    }
}

impl fmt::Display for EnumerateError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            EnumerateError::NotACategory(e) => write!(
                f,
                "internal error: the enumerator produced a table that is not a category ({e}): {}",
                crate::theory::table::to_line(&e.table)
            ),
            EnumerateError::GroupTooLarge { objects, order } => write!(
                f,
                "a shape with {objects} object{} has a layout group of {order} permutations, more than the {} the filler's tables allow",
                if *objects == 1 { "" } else { "s" },
                fill::MAX_GROUP
            ),
            EnumerateError::TablesTooLarge {
                objects,
                bytes,
                total,
            } => write!(
                f,
                "the filler's group tables would take {bytes} bytes for a shape with {objects} object{} ({total} for every shape of the cell), more than the {} allowed",
                if *objects == 1 { "" } else { "s" },
                fill::MAX_GROUP_BYTES
            ),
            EnumerateError::OutOfBudget { phase, .. } => write!(f, "{phase}"),
            EnumerateError::DuplicateForm(t) => write!(
                f,
                "internal error: two generated categories have the same canonical form: {t}"
            ),
            EnumerateError::SkeletonsMissing(k) => write!(
                f,
                "internal error: {k} skeletons of generated categories are not among the skeletal categories generated"
            ),
            EnumerateError::Canon(e) => {
                write!(f, "internal error: canonical form of a generated category: {e}")
            }
            EnumerateError::Skeleton(e) => {
                write!(f, "internal error: skeleton of a generated category: {e}")
            }
            EnumerateError::Visit(e) => write!(f, "{e}"),
        }
    }
}

impl std::error::Error for EnumerateError {}

fn form(c: &Category) -> Result<Vec<u8>, EnumerateError> {
    let cf = canonical_form(c).map_err(EnumerateError::Canon)?;
    Ok(cf.certificate.iter().map(|&x| x as u8).collect())
}

/// Runs the enumerator for `catcheck enumerate`: calls `visit` on every category (checked by
/// the kernel), `progress` after each work unit and shape, and with `census.verify` checks
/// the results with canonical forms (see [`Census::verify`]). One thread, the whole cell: see
/// [`split::census_split`] for threads and parts (this is its part `0/1` on one thread).
///
/// Panics if `census.options.arrows > MAX_ARROWS` (callers check).
pub fn census(
    census: &Census,
    visit: &mut dyn FnMut(&Category) -> std::io::Result<()>,
    progress: &mut dyn FnMut(&split::Progress),
) -> Result<CensusReport, EnumerateError> {
    split::census_split(census, split::Part::WHOLE, 1, Some(visit), progress).map(|r| r.report)
}

/// The canonical forms of the skeletal categories with `m` arrows and `k` objects (`None` when
/// `budget` runs out).
fn skeletal_forms(
    m: usize,
    k: usize,
    budget: &crate::search::Budget,
) -> Result<Option<HashSet<Vec<u8>>>, EnumerateError> {
    let mut error = None;
    let mut skeletal: HashSet<Vec<u8>> = HashSet::new();
    let o = Options {
        arrows: m,
        objects: Some(k),
        skeletal: true,
    };
    let done = enumerate_budgeted(
        &o,
        &mut |f| {
            if error.is_none() {
                match f
                    .category()
                    .map_err(EnumerateError::NotACategory)
                    .and_then(|c| form(&c))
                {
                    Ok(k) => {
                        skeletal.insert(k);
                    }
                    Err(e) => error = Some(e),
                }
            }
        },
        &mut |_, _, _| {},
        budget,
    );
    match error {
        Some(e) => Err(e),
        None => Ok(done.map(|_| skeletal)),
    }
}
