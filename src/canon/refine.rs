//! Colour refinement on the arrows of a category.
//!
//! A colouring is an ordered partition of the arrows, stored as `col[a]` in `0..k` (cells are
//! ordered by colour). One round gives each arrow the signature
//!
//! ```text
//! ( col[a], col[1_dom a], col[1_cod a],
//!   sorted [(col[f], col[a∘f]) : cod f = dom a],
//!   sorted [(col[h], col[h∘a]) : dom h = cod a] )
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

/// The initial colouring: by (is an identity, is an endo-arrow, |hom(dom, cod)|,
/// |hom(cod, dom)|), ranked.
pub fn initial(c: &FiniteCategory) -> Vec<u32> {
    let keys: Vec<[u32; 4]> = c
        .arrows()
        .map(|a| {
            let (x, y) = (c.dom(a), c.cod(a));
            [
                u32::from(c.identity(x) != a),
                u32::from(x != y),
                c.hom(x, y).count() as u32,
                c.hom(y, x).count() as u32,
            ]
        })
        .collect();
    rank(&keys)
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
pub fn refine(c: &FiniteCategory, col: &mut Vec<u32>) {
    let mut k = n_colours(col);
    if k == c.n_arrows() {
        return;
    }
    loop {
        let sigs: Vec<Vec<u32>> = c
            .arrows()
            .map(|a| signature(c, col, a))
            .collect();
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
    let mut row: Vec<u64> = c
        .row(a)
        .map(|(f, h)| pair(col[f.index()], h.map(|h| col[h.index()])))
        .collect();
    row.sort_unstable();
    let mut column: Vec<u64> = c
        .outgoing(y)
        .iter()
        .map(|&h| pair(col[h.index()], c.compose(h, a).map(|v| col[v.index()])))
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

#[inline]
fn pair(a: u32, b: Option<u32>) -> u64 {
    ((a as u64) << 32) | b.unwrap_or(u32::MAX) as u64
}
