//! The drawing of an explicit category (`catcheck mob FILE#NAME --dot OUT` on a `"kind":
//! "category"` entry): its objects as nodes, a generating set of its arrows as edges, every
//! other non-identity arrow listed with one decomposition.
//!
//! # The rule
//!
//! An arrow is *irreducible* when it is not an identity and not equal to `g∘f` for any two
//! non-identity arrows `f`, `g`. Every set of arrows that generates the category under
//! composition contains every irreducible arrow (an irreducible arrow is not a composite of
//! other arrows), so the irreducible arrows are always drawn. They need not generate the
//! category: in a group every element is a composite of others (`r = r2∘r2` in `Z3`), and
//! then nothing would be drawn. So the drawn set is completed deterministically:
//!
//! 1. start from the irreducible arrows;
//! 2. take the non-identity arrows in increasing index, and add each one that the arrows drawn
//!    so far do not generate;
//! 3. take the arrows added in step 2 in increasing index, and drop each one that the other
//!    drawn arrows still generate.
//!
//! The drawn arrows generate every arrow, and none of them can be dropped (step 3 leaves no
//! redundant arrow: an arrow kept there was needed by a superset of the final set). The arrows
//! added in step 2 are drawn dashed. Every non-identity arrow not drawn is listed, in the
//! graph's label, as `h = g∘f` with the first decomposition found (`g` by increasing index, then
//! `f` in the order of the table's row), `f` and `g` non-identity arrows (drawn or not).
//!
//! # Example
//!
//! ```
//! use catcheck::core::{ArrowId, Category, FiniteCategory, ObjId};
//! use catcheck::mob::generators::{generated, generators};
//! // Z3: e, r, r2 with r∘r = r2; r and r2 are both composites, so r (the first) is added.
//! let o = ObjId::from_u32(0);
//! let mut t = FiniteCategory::new(1, vec![o; 3], vec![o; 3], vec![ArrowId::from_u32(0)]).unwrap();
//! t.fill_identity_composites();
//! let a = ArrowId::from_u32;
//! for (g, f, h) in [(1, 1, 2), (1, 2, 0), (2, 1, 0), (2, 2, 1)] {
//!     t.set_composite(a(g), a(f), a(h)).unwrap();
//! }
//! let c = Category::new(t).unwrap();
//! let g = generators(&c);
//! assert!(g.irreducible.is_empty());
//! assert_eq!(g.extra, vec![a(1)]);
//! assert_eq!(g.composites, vec![(a(2), a(1), a(1))]);
//! assert!(generated(&c, &g.drawn()).iter().all(|&x| x));
//! ```

use crate::core::{ArrowId, Category};
use std::fmt;
use std::fmt::Write as _;

/// The largest number of arrows drawn by default (`--dot-max`, shared with the Hasse diagram).
pub const DEFAULT_MAX_ARROWS: usize = super::hasse::DEFAULT_MAX_DOT;

/// The arrows of a drawing of an explicit category (see the module doc for the rule).
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Generators {
    /// The irreducible arrows (not identities, not `g∘f` for non-identity `f`, `g`), by index.
    pub irreducible: Vec<ArrowId>,
    /// The composite arrows drawn as well so that the drawn arrows generate, by index.
    pub extra: Vec<ArrowId>,
    /// Every non-identity arrow not drawn, as `(h, g, f)` with `h = g∘f`, by index of `h`.
    pub composites: Vec<(ArrowId, ArrowId, ArrowId)>,
}

impl Generators {
    /// The drawn arrows (irreducible and extra), by index.
    pub fn drawn(&self) -> Vec<ArrowId> {
        let mut d: Vec<ArrowId> = self
            .irreducible
            .iter()
            .chain(&self.extra)
            .copied()
            .collect();
        d.sort_unstable();
        d
    }
}

/// The category has too many arrows to draw.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct TooManyArrows {
    /// Its arrows.
    pub arrows: usize,
    /// The limit (`--dot-max`).
    pub max: usize,
}

impl fmt::Display for TooManyArrows {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "the category has {} arrows, above the --dot-max limit of {}: a drawing that large is unreadable; raise --dot-max to draw it anyway",
            self.arrows, self.max
        )
    }
}

impl std::error::Error for TooManyArrows {}

fn identities(c: &Category) -> Vec<bool> {
    let mut id = vec![false; c.n_arrows()];
    for x in c.objects() {
        id[c.identity(x).index()] = true;
    }
    id
}

/// Which arrows the arrows `gens` generate under composition (with the identities): `out[a]`
/// for arrow `a`. Every generated arrow is an identity or a path `d_k∘…∘d_1` of generators, so
/// the set is grown from the identities by composing generators on the left.
pub fn generated(c: &Category, gens: &[ArrowId]) -> Vec<bool> {
    let mut is_gen = vec![false; c.n_arrows()];
    for &g in gens {
        is_gen[g.index()] = true;
    }
    let mut seen = identities(c);
    let mut queue: Vec<ArrowId> = c.objects().map(|x| c.identity(x)).collect();
    while let Some(s) = queue.pop() {
        for &d in c.outgoing(c.cod(s)) {
            if !is_gen[d.index()] {
                continue;
            }
            if let Some(h) = c.compose(d, s) {
                if !seen[h.index()] {
                    seen[h.index()] = true;
                    queue.push(h);
                }
            }
        }
    }
    seen
}

/// The arrows drawn for `c` (see the module doc for the rule).
///
/// Complexity: `O(p)` for the decompositions (`p` composable pairs), and one closure
/// (`O(p)`) per non-identity arrow not generated by the irreducible ones.
pub fn generators(c: &Category) -> Generators {
    let n = c.n_arrows();
    let id = identities(c);
    let mut decomposition: Vec<Option<(ArrowId, ArrowId)>> = vec![None; n];
    for g in c.arrows().filter(|g| !id[g.index()]) {
        for (f, h) in c.row(g) {
            if let Some(h) = h {
                if !id[f.index()] && decomposition[h.index()].is_none() {
                    decomposition[h.index()] = Some((g, f));
                }
            }
        }
    }
    let irreducible: Vec<ArrowId> = c
        .arrows()
        .filter(|a| !id[a.index()] && decomposition[a.index()].is_none())
        .collect();
    let mut drawn = irreducible.clone();
    let mut have = generated(c, &drawn);
    let mut added = Vec::new();
    for a in c.arrows() {
        if !have[a.index()] {
            added.push(a);
            drawn.push(a);
            have = generated(c, &drawn);
        }
    }
    let mut extra = Vec::new();
    for (i, &a) in added.iter().enumerate() {
        let others: Vec<ArrowId> = irreducible
            .iter()
            .chain(&extra)
            .chain(&added[i + 1..])
            .copied()
            .collect();
        if !generated(c, &others)[a.index()] {
            extra.push(a);
        }
    }
    let mut is_drawn = vec![false; n];
    for &a in irreducible.iter().chain(&extra) {
        is_drawn[a.index()] = true;
    }
    let composites = c
        .arrows()
        .filter(|a| !id[a.index()] && !is_drawn[a.index()])
        .map(|h| {
            let (g, f) = decomposition[h.index()]
                .expect("a non-identity arrow that is not irreducible has a decomposition");
            (h, g, f)
        })
        .collect();
    Generators {
        irreducible,
        extra,
        composites,
    }
}

fn esc(s: &str) -> String {
    s.replace('\\', "\\\\").replace('"', "\\\"")
}

/// The drawing of `c` in DOT (see the module doc for the rule): a node per object (its name),
/// an edge per drawn arrow labelled with the arrow's name (dashed when it is a composite drawn
/// so that the drawn arrows generate), and the graph's label `composites: h = g∘f, ...`
/// listing every other non-identity arrow. Refused when `c` has more than `max` arrows.
pub fn to_dot(c: &Category, title: &str, max: usize) -> Result<String, TooManyArrows> {
    if c.n_arrows() > max {
        return Err(TooManyArrows {
            arrows: c.n_arrows(),
            max,
        });
    }
    let g = generators(c);
    let mut s = String::new();
    let _ = writeln!(s, "digraph \"{}\" {{", esc(title));
    let _ = writeln!(
        s,
        "  // irreducible arrows: {}; composites drawn so that the drawn arrows generate (dashed): {}; composites listed: {}",
        g.irreducible.len(),
        g.extra.len(),
        g.composites.len()
    );
    let _ = writeln!(s, "  node [shape=box];");
    for x in c.objects() {
        let _ = writeln!(
            s,
            "  o{} [label=\"{}\"];",
            x.index(),
            esc(&c.object_name(x))
        );
    }
    let extra: std::collections::BTreeSet<ArrowId> = g.extra.iter().copied().collect();
    for a in g.drawn() {
        let style = if extra.contains(&a) {
            ", style=dashed"
        } else {
            ""
        };
        let _ = writeln!(
            s,
            "  o{} -> o{} [label=\"{}\"{style}];",
            c.dom(a).index(),
            c.cod(a).index(),
            esc(&c.arrow_name(a))
        );
    }
    if !g.composites.is_empty() {
        let list: Vec<String> = g
            .composites
            .iter()
            .map(|&(h, gg, f)| {
                format!(
                    "{} = {}∘{}",
                    c.arrow_name(h),
                    c.arrow_name(gg),
                    c.arrow_name(f)
                )
            })
            .collect();
        let _ = writeln!(s, "  label=\"composites: {}\";", esc(&list.join(", ")));
    }
    s.push_str("}\n");
    Ok(s)
}
