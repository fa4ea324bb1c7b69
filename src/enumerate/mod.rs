//! Enumeration of every category with `n` arrows, each once up to isomorphism.
//!
//! # Design
//!
//! Generation is orderly, in two stages, so that nothing is stored and nothing is deduplicated
//! after the fact:
//!
//! 1. [`shape`]: the object structure, i.e. the number of non-identity arrows in each hom-set, a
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
//! [`shape`] and [`fill`]). The tests check the result three ways: against the published totals
//! (OEIS A125696, A058129), against a brute-force count that tries every table and every
//! relabelling, and with the canonical form of [`crate::canon`] (no two emitted categories share
//! one, and the core accepts each).
//!
//! A category is skeletal when no two distinct objects are isomorphic; [`is_skeletal`] tests it
//! on the table, and [`skeleton()`] builds the full subcategory on one object per isomorphism
//! class (used to check the skeletal counts: the skeleton of every category with `n` arrows is
//! among the skeletal categories with at most `n` arrows).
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
pub mod shape;
pub mod skeleton;

pub use fill::is_skeletal;
pub use shape::{shapes, Layout, Shape};
pub use skeleton::skeleton;

use crate::core::explicit::FiniteCategory;
use std::collections::BTreeMap;

/// The largest number of arrows accepted (arrow ids are bytes in the search).
pub const MAX_ARROWS: usize = 12;

/// What to enumerate.
#[derive(Debug, Clone)]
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
    /// The category as an explicit [`FiniteCategory`].
    pub fn category(&self) -> FiniteCategory {
        to_category(self.layout, self.table)
    }
}

/// Builds the explicit category of a full table in a layout.
pub fn to_category(lay: &Layout, table: &[u8]) -> FiniteCategory {
    let n = lay.n;
    let ends: Vec<(usize, usize)> = (0..n)
        .map(|a| (lay.dom[a] as usize, lay.cod[a] as usize))
        .collect();
    let ids: Vec<usize> = (0..lay.shape.k).collect();
    crate::construct::from_fn(lay.shape.k, &ends, &ids, |g, f| table[g * n + f] as usize)
        .expect("a layout of at most MAX_ARROWS arrows fits")
}

/// Counts of one run.
#[derive(Debug, Clone, Default)]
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
    /// The number of categories generated.
    pub fn total(&self) -> u64 {
        self.by_objects.values().sum()
    }

    /// The number of skeletal categories generated.
    pub fn skeletal_total(&self) -> u64 {
        self.skeletal_by_objects.values().sum()
    }
}

/// Enumerates the categories with `opts.arrows` arrows, calling `visit` on each (kept by the
/// filters) exactly once up to isomorphism.
///
/// Returns the counts per object number. Panics if `opts.arrows > MAX_ARROWS` (callers check).
///
/// Complexity: exponential in `n`; n = 7 takes seconds, see the README for the figures.
pub fn enumerate(opts: &Options, visit: &mut dyn FnMut(&Found)) -> Stats {
    enumerate_with_progress(opts, visit, &mut |_, _, _| {})
}

/// As [`enumerate`], calling `progress(k, shapes done, shapes of k)` after each shape.
pub fn enumerate_with_progress(
    opts: &Options,
    visit: &mut dyn FnMut(&Found),
    progress: &mut dyn FnMut(usize, usize, usize),
) -> Stats {
    assert!(opts.arrows <= MAX_ARROWS, "at most {MAX_ARROWS} arrows");
    let n = opts.arrows;
    let mut stats = Stats::default();
    let ks: Vec<usize> = match opts.objects {
        Some(k) => vec![k],
        None => (0..=n).collect(),
    };
    for k in ks {
        let shs = shapes(n, k);
        if shs.is_empty() {
            continue;
        }
        let mut count = 0u64;
        let mut skel = 0u64;
        for (i, sh) in shs.iter().enumerate() {
            let lay = Layout::new(sh);
            let mut filler = fill::Filler::new(&lay);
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
            stats.nodes += filler.nodes;
            stats.shapes += 1;
            progress(k, i + 1, shs.len());
        }
        stats.by_objects.insert(k, count);
        stats.skeletal_by_objects.insert(k, skel);
    }
    stats
}
