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
use crate::search::budget::Budget;
use crate::search::meter::Meter;

/// Where a refinement phase stopped at the deadline: the phase and how far it got, in words.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Stopped {
    /// `initial colouring`, `colour refinement`, ...
    pub phase: &'static str,
    /// How far it got: `round 2, 1,024 of 4,096 arrows`.
    pub progress: String,
}

/// The initial colouring: by (is an identity, is an endo-arrow, |hom(dom, cod)|,
/// |hom(cod, dom)|, and for an endo-arrow the index and period of its powers `a, a², a³, …`,
/// e.g. the order of a group element), ranked.
pub fn initial(c: &Category) -> Vec<u32> {
    initial_within(c, &Budget::unlimited()).unwrap_or_default()
}

/// [`initial`] that reads the clock of `budget` as it goes (each arrow's powers and hom-set
/// sizes cost up to `O(m)`): `Err` with how far it got when the deadline passed.
pub(crate) fn initial_within(c: &Category, budget: &Budget) -> Result<Vec<u32>, Stopped> {
    let mut meter = Meter::new(budget);
    let m = c.n_arrows() as u64;
    let mut done = 0u64;
    let mut stopped = false;
    let keys: Vec<[u32; 6]> = c
        .arrows()
        .map_while(|a| {
            if meter.spend(m.max(1)) {
                stopped = true;
                return None;
            }
            done += 1;
            let (x, y) = (c.dom(a), c.cod(a));
            let (index, period) = if x == y { powers(c, a) } else { (0, 0) };
            Some([
                u32::from(c.identity(x) != a),
                u32::from(x != y),
                c.hom(x, y).count() as u32,
                c.hom(y, x).count() as u32,
                index,
                period,
            ])
        })
        .collect();
    if stopped {
        return Err(Stopped {
            phase: "initial colouring",
            progress: format!(
                "{} of {} arrows",
                crate::core::axioms::grouped(done),
                crate::core::axioms::grouped(m)
            ),
        });
    }
    Ok(rank(&keys))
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
pub(crate) fn n_colours(col: &[u32]) -> usize {
    col.iter().map(|&c| c as usize + 1).max().unwrap_or(0)
}

/// Refines `col` to the coarsest stable colouring below it (in place).
// The public signature of before (a `&mut Vec`), though a slice is all it needs now.
#[allow(clippy::ptr_arg)]
pub fn refine(c: &Category, col: &mut Vec<u32>) {
    refine_table(c, col)
}

/// [`refine`] on the table (the search's nodes hold the table of a checked category).
pub(crate) fn refine_table(c: &FiniteCategory, col: &mut [u32]) {
    let budget = Budget::unlimited();
    let _ = refine_metered(c, col, &mut Meter::new(&budget));
}

/// [`refine_table`] that counts its work on `meter` (each arrow's signature costs its row and
/// column) and stops when the deadline passes: `Err` with the round and the arrows done. The
/// colouring is then left as it was before the round.
///
/// The signatures of a round are written one after the other into one buffer (no allocation
/// per arrow) and the arrows are ranked by sorting their indices by signature; the colours are
/// those of [`rank`] on the signatures as vectors (lexicographic order, a prefix first).
pub(crate) fn refine_metered(
    c: &FiniteCategory,
    col: &mut [u32],
    meter: &mut Meter<'_>,
) -> Result<(), Stopped> {
    let mut k = n_colours(col);
    let m = c.n_arrows();
    if k == m {
        return Ok(());
    }
    let mut round = 1u64;
    // Each signature is 5 words and two per composite in its row and column.
    let (mut words, mut widest) = (0usize, 0usize);
    for a in c.arrows() {
        let (r, k) = (c.incoming(c.dom(a)).len(), c.outgoing(c.cod(a)).len());
        words += 5 + 2 * (r + k);
        widest = widest.max(r.max(k));
    }
    let mut buf: Vec<u32> = Vec::with_capacity(words);
    let mut start: Vec<usize> = Vec::with_capacity(m + 1);
    let mut keys: Vec<u64> = Vec::with_capacity(widest);
    let mut order: Vec<u32> = (0..m as u32).collect();
    let mut new = vec![0u32; m];
    loop {
        buf.clear();
        start.clear();
        for a in c.arrows() {
            let w = c.incoming(c.dom(a)).len() + c.outgoing(c.cod(a)).len() + 1;
            if meter.spend(w as u64) {
                return Err(Stopped {
                    phase: "colour refinement",
                    progress: format!(
                        "round {round}, {} of {} arrows, {} colours",
                        crate::core::axioms::grouped(a.index() as u64),
                        crate::core::axioms::grouped(m as u64),
                        crate::core::axioms::grouped(k as u64)
                    ),
                });
            }
            start.push(buf.len());
            signature_into(c, col, a, &mut keys, &mut buf);
        }
        start.push(buf.len());
        let sig = |i: u32| &buf[start[i as usize]..start[i as usize + 1]];
        order.sort_unstable_by(|&x, &y| sig(x).cmp(sig(y)));
        let mut colour = 0u32;
        for (i, &a) in order.iter().enumerate() {
            if i > 0 && sig(order[i - 1]) != sig(a) {
                colour += 1;
            }
            new[a as usize] = colour;
        }
        let k2 = colour as usize + 1;
        col.copy_from_slice(&new);
        if k2 == k || k2 == m {
            return Ok(());
        }
        k = k2;
        round += 1;
    }
}

/// Appends the signature of `a` (the module doc's) to `out`, as the sequence
/// `col[a], col[1_dom a], col[1_cod a], |row|, row keys (two words each), u32::MAX, column
/// keys (two words each)`, each list of keys sorted; `keys` is scratch space.
fn signature_into(
    c: &FiniteCategory,
    col: &[u32],
    a: ArrowId,
    keys: &mut Vec<u64>,
    out: &mut Vec<u32>,
) {
    let (x, y) = (c.dom(a), c.cod(a));
    out.push(col[a.index()]);
    out.push(col[c.identity(x).index()]);
    out.push(col[c.identity(y).index()]);
    keys.clear();
    keys.extend(c.row(a).map(|(f, h)| key(col, a, f, h)));
    keys.sort_unstable();
    out.push(keys.len() as u32);
    for &p in keys.iter() {
        out.push((p >> 32) as u32);
        out.push(p as u32);
    }
    out.push(u32::MAX);
    keys.clear();
    keys.extend(
        c.outgoing(y)
            .iter()
            .map(|&h| key(col, a, h, c.compose(h, a))),
    );
    keys.sort_unstable();
    for &p in keys.iter() {
        out.push((p >> 32) as u32);
        out.push(p as u32);
    }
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::construct::{cyclic_group, product_group};
    use crate::enumerate::{enumerate, Options};

    // The signature as one vector per arrow, as refinement computed it before the flat
    // buffer (verbatim): the reference the flat one must match.
    fn signature_vec(c: &FiniteCategory, col: &[u32], a: ArrowId) -> Vec<u32> {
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

    fn refine_reference(c: &FiniteCategory, col: &mut Vec<u32>) {
        let m = c.n_arrows();
        let mut k = n_colours(col);
        if k == m {
            return;
        }
        loop {
            let sigs: Vec<Vec<u32>> = c.arrows().map(|a| signature_vec(c, col, a)).collect();
            let new = rank(&sigs);
            let k2 = n_colours(&new);
            *col = new;
            if k2 == k || k2 == m {
                return;
            }
            k = k2;
        }
    }

    #[test]
    fn the_flat_refinement_gives_the_colours_of_ranking_the_signature_vectors() {
        let mut cats: Vec<Category> = Vec::new();
        for arrows in 1..=5 {
            enumerate(
                &Options {
                    arrows,
                    objects: None,
                    skeletal: false,
                },
                &mut |f| cats.push(f.category().unwrap()),
            );
        }
        cats.extend([
            cyclic_group(12).unwrap(),
            product_group(2, 6).unwrap(),
            product_group(4, 4).unwrap(),
        ]);
        let mut compared = 0;
        for c in &cats {
            let m = c.n_arrows();
            let start = initial(c);
            // The initial colouring, and each arrow individualised in it (as the search does).
            let mut colourings = vec![start.clone()];
            for a in 0..m {
                let t = start[a];
                let mut child: Vec<u32> = start
                    .iter()
                    .map(|&x| if x >= t { x + 1 } else { x })
                    .collect();
                child[a] = t;
                colourings.push(child);
            }
            for col in colourings {
                let (mut ours, mut reference) = (col.clone(), col);
                refine_table(c, &mut ours);
                refine_reference(c, &mut reference);
                assert_eq!(ours, reference, "{}", crate::theory::table::to_line(c));
                compared += 1;
            }
        }
        assert!(compared > 1000, "{compared}");
    }
}
