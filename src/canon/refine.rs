//! Colour refinement on the arrows of a category.
//!
//! A colouring is an ordered partition of the arrows, stored as `col[a]` in `0..k` (cells are
//! ordered by colour). One round gives each arrow the signature
//!
//! ```text
//! ( col[a], col[1_dom a], col[1_cod a],
//!   sorted [(col[f], col[a∘f], a∘f = a, a∘f = f) : cod f = dom a],
//!   sorted [(col[h], col[h∘a], h∘a = a, h∘a = h) : dom h = cod a] )
//! ```
//!
//! and renumbers arrows by the rank of their signature among the distinct signatures. The first
//! component is the old colour, so cells only split and keep their order; rounds repeat until
//! the number of colours stops growing (at most `m` rounds). Everything is computed from colours
//! and the composition structure only, never from arrow ids, so the result commutes with
//! isomorphisms: if `φ: C → D` is an isomorphism and `col_D = col_C ∘ φ⁻¹` before, the same holds
//! after. That is all the canonical search needs from refinement (it is a heuristic for speed;
//! correctness rests on the search).
//!
//! Complexity: one round sorts `Σ_a (|in(dom a)| + |out(cod a)|)` pairs, i.e. `O(P log P)` for
//! `P` composable pairs.

use crate::core::explicit::FiniteCategory;
use crate::core::ids::ArrowId;
use crate::core::Category;

/// The initial colouring: by (is an identity, is an endo-arrow, |hom(dom, cod)|,
/// |hom(cod, dom)|, and for an endo-arrow the index and period of its powers `a, a², a³, …`,
/// e.g. the order of a group element), ranked.
pub fn initial(c: &Category) -> Vec<u32> {
    let keys: Vec<[u32; 6]> = c
        .arrows()
        .map(|a| {
            let (x, y) = (c.dom(a), c.cod(a));
            let (index, period) = if x == y { powers(c, a) } else { (0, 0) };
            [
                u32::from(c.identity(x) != a),
                u32::from(x != y),
                c.hom(x, y).count() as u32,
                c.hom(y, x).count() as u32,
                index,
                period,
            ]
        })
        .collect();
    rank(&keys)
}

/// The index and period of the monogenic semigroup of an endo-arrow: the powers `a^1, a^2, ...`
/// repeat from `a^index` on with period `period`. Bounded by the number of arrows; a table with
/// a missing composite (not a category) stops the walk and gives `(0, 0)`.
fn powers(c: &FiniteCategory, a: ArrowId) -> (u32, u32) {
    let m = c.n_arrows();
    let mut first_seen = vec![u32::MAX; m];
    let mut p = a;
    for k in 1..=(m as u32 + 1) {
        if first_seen[p.index()] != u32::MAX {
            let i = first_seen[p.index()];
            return (i, k - i);
        }
        first_seen[p.index()] = k;
        match c.compose(a, p) {
            Some(q) => p = q,
            None => return (0, 0),
        }
    }
    (0, 0)
}

/// Ranks keys: equal keys get equal colours, colours ordered as the keys.
pub fn rank<K: Ord + Clone>(keys: &[K]) -> Vec<u32> {
    let mut sorted: Vec<K> = keys.to_vec();
    sorted.sort();
    sorted.dedup();
    keys.iter()
        .map(|k| sorted.binary_search(k).expect("present") as u32)
        .collect()
}

/// The number of colours of a colouring (colours are `0..k`).
pub fn n_colours(col: &[u32]) -> usize {
    col.iter().map(|&c| c as usize + 1).max().unwrap_or(0)
}

/// Refines `col` to the coarsest stable colouring below it (in place).
pub fn refine(c: &Category, col: &mut Vec<u32>) {
    refine_table(c, col)
}

/// [`refine`] on the table (the search's nodes hold the table of a checked category).
pub(crate) fn refine_table(c: &FiniteCategory, col: &mut Vec<u32>) {
    let mut k = n_colours(col);
    if k == c.n_arrows() {
        return;
    }
    loop {
        let sigs: Vec<Vec<u32>> = c.arrows().map(|a| signature(c, col, a)).collect();
        let new = rank(&sigs);
        let k2 = n_colours(&new);
        *col = new;
        if k2 == k || k2 == c.n_arrows() {
            return;
        }
        k = k2;
    }
}

fn signature(c: &FiniteCategory, col: &[u32], a: ArrowId) -> Vec<u32> {
    let (x, y) = (c.dom(a), c.cod(a));
    let mut row: Vec<u64> = c.row(a).map(|(f, h)| key(col, a, f, h)).collect();
    row.sort_unstable();
    let mut column: Vec<u64> = c
        .outgoing(y)
        .iter()
        .map(|&h| key(col, a, h, c.compose(h, a)))
        .collect();
    column.sort_unstable();
    let mut s = Vec::with_capacity(5 + 2 * (row.len() + column.len()));
    s.push(col[a.index()]);
    s.push(col[c.identity(x).index()]);
    s.push(col[c.identity(y).index()]);
    s.push(row.len() as u32);
    for p in row {
        s.push((p >> 32) as u32);
        s.push(p as u32);
    }
    s.push(u32::MAX);
    for p in column {
        s.push((p >> 32) as u32);
        s.push(p as u32);
    }
    s
}

/// The key of one composite `v` of `a` with `other` (either side): the colours of `other` and of
/// `v`, and whether `v` is `a` itself or `other` itself (two bits). Colours are below `2^30`
/// (at most `u32::MAX` arrows would not fit, but the limit of composable pairs keeps `m` far
/// below that), so the key packs into 64 bits.
#[inline]
fn key(col: &[u32], a: ArrowId, other: ArrowId, v: Option<ArrowId>) -> u64 {
    let (vc, same_a, same_other) = match v {
        Some(v) => (col[v.index()] as u64, v == a, v == other),
        None => ((1u64 << 31) - 1, false, false),
    };
    ((col[other.index()] as u64) << 33)
        | (vc << 2)
        | (u64::from(same_a) << 1)
        | u64::from(same_other)
}
