//! The fast path for thin categories: isomorphism of preorders, skeletons as posets of strongly
//! connected components, equivalence as isomorphism of those posets, and monotone-map search.
//! Nothing here expands a preorder into a composition table: every question is answered on
//! the reachability bitsets of [`Preorder`].
//!
//! # Design
//!
//! Two preorders are isomorphic exactly when there is a bijection of their components that
//! preserves the component sizes and reachability both ways (members of matched components
//! are then matched in any order). They are equivalent exactly when the posets of components
//! are isomorphic, sizes ignored. Both reduce to [`component_isomorphism`], which refines
//! colours on the components (size, then the multisets of colours of the strict up-set and
//! down-set, as in [`super::invariants`]) and backtracks over colour-preserving maps, checking
//! each new pair against every pair already matched (`O(k)` per candidate with bitsets).
//!
//! Witnesses are object maps (the arrow maps are forced) whose checks in
//! [`crate::core::thin_functor`] are reachability look-ups.

use super::backtrack::{backtrack, UNSET};
use super::budget::{Budget, SearchStats};
use crate::core::thin_functor::MonotoneMap;
use crate::core::{ObjId, Preorder};
use bitvec::prelude::*;
use hashbrown::HashMap;

#[inline]
fn mix(mut x: u64) -> u64 {
    x = x.wrapping_add(0x9E37_79B9_7F4A_7C15);
    x = (x ^ (x >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    x = (x ^ (x >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    x ^ (x >> 31)
}

fn transpose(p: &Preorder) -> Vec<BitVec> {
    let k = p.n_components();
    let mut t = vec![bitvec![0; k]; k];
    for c in 0..k {
        for d in p.reachable_components(c).iter_ones() {
            t[d].set(c, true);
        }
    }
    t
}

fn colours(p: &Preorder, down: &[BitVec], weighted: bool, rounds: usize) -> Vec<Vec<u64>> {
    let k = p.n_components();
    let mut col: Vec<u64> = (0..k)
        .map(|c| {
            let size = if weighted {
                p.members(c).len() as u64
            } else {
                0
            };
            mix(mix(size)
                ^ (p.reachable_components(c).count_ones() as u64).rotate_left(21)
                ^ (down[c].count_ones() as u64).rotate_left(42))
        })
        .collect();
    let mut all = vec![col.clone()];
    for _ in 0..rounds {
        let next: Vec<u64> = (0..k)
            .map(|c| {
                let up = p
                    .reachable_components(c)
                    .iter_ones()
                    .filter(|&d| d != c)
                    .fold(0u64, |s, d| s.wrapping_add(mix(col[d])));
                let dn = down[c]
                    .iter_ones()
                    .filter(|&d| d != c)
                    .fold(0u64, |s, d| s.wrapping_add(mix(col[d] ^ 1)));
                mix(col[c] ^ mix(up).rotate_left(13) ^ mix(dn).rotate_left(29))
            })
            .collect();
        col = next;
        all.push(col.clone());
    }
    all
}

fn hist(v: &[u64]) -> Vec<(u64, usize)> {
    let mut m: HashMap<u64, usize> = HashMap::new();
    for &x in v {
        *m.entry(x).or_insert(0) += 1;
    }
    let mut h: Vec<_> = m.into_iter().collect();
    h.sort_unstable();
    h
}

/// The outcome of a component matching.
#[derive(Debug, Clone)]
pub enum Matching {
    /// `map[c]` is the component of the second preorder matched to component `c`.
    Found(Vec<usize>),
    /// No matching exists; the reason in words.
    None(String),
    /// The budget ran out.
    Undecided(SearchStats),
}

/// Finds a bijection between the components of `p` and `q` preserving reachability both ways
/// (and, when `weighted`, the number of members of each component).
///
/// Complexity: `O(k²)` bits for the transposed closure, `O(k²)` per refinement round, then the
/// search: `O(k)` per node.
pub fn component_isomorphism(
    p: &Preorder,
    q: &Preorder,
    weighted: bool,
    budget: &Budget,
) -> (Matching, SearchStats) {
    let empty = SearchStats {
        nodes: 0,
        found: 0,
        completion: super::budget::Completion::Complete,
    };
    let k = p.n_components();
    if k != q.n_components() {
        return (
            Matching::None(format!(
                "different numbers of isomorphism classes of objects (strongly connected components): {} and {}",
                k,
                q.n_components()
            )),
            empty,
        );
    }
    if weighted {
        let mut a: Vec<usize> = (0..k).map(|c| p.members(c).len()).collect();
        let mut b: Vec<usize> = (0..k).map(|c| q.members(c).len()).collect();
        a.sort_unstable();
        b.sort_unstable();
        if a != b {
            return (
                Matching::None("different multisets of component sizes".to_string()),
                empty,
            );
        }
    }
    let rel = |r: &Preorder| -> usize {
        (0..r.n_components())
            .map(|c| r.reachable_components(c).count_ones())
            .sum()
    };
    let (ra, rb) = (rel(p), rel(q));
    if ra != rb {
        return (
            Matching::None(format!(
                "different numbers of reachable pairs of components: {ra} and {rb}"
            )),
            empty,
        );
    }
    let (dp, dq) = (transpose(p), transpose(q));
    // Refine until the class count is stable (at most k rounds); compare every round.
    let mut rounds = 0;
    let (mut cp, mut cq);
    let mut prev = 0;
    loop {
        cp = colours(p, &dp, weighted, rounds)
            .pop()
            .expect("round 0 exists");
        cq = colours(q, &dq, weighted, rounds)
            .pop()
            .expect("round 0 exists");
        let (hp, hq) = (hist(&cp), hist(&cq));
        if hp != hq {
            return (
                Matching::None(format!(
                    "colour refinement on the reachability relation separates them after {rounds} rounds ({} and {} colour classes)",
                    hp.len(),
                    hq.len()
                )),
                empty,
            );
        }
        if (rounds > 0 && hp.len() == prev) || hp.len() == k || rounds >= k {
            break;
        }
        prev = hp.len();
        rounds += 1;
    }
    // Candidates by colour.
    let mut by_colour: HashMap<u64, Vec<u32>> = HashMap::new();
    for (d, &c) in cq.iter().enumerate() {
        by_colour.entry(c).or_default().push(d as u32);
    }
    let mut order: Vec<usize> = (0..k).collect();
    order.sort_by_key(|&c| (by_colour[&cp[c]].len(), c));
    let mut used = vec![false; k];
    let mut assigned: Vec<usize> = Vec::new();
    let mut result = None;
    let stats = backtrack(
        k,
        &order,
        |c, val| {
            // keep `used` and `assigned` in sync with `val` (the driver assigns in order)
            assigned.retain(|&x| val[x] != UNSET);
            for u in used.iter_mut() {
                *u = false;
            }
            for &x in &assigned {
                used[val[x] as usize] = true;
            }
            let out: Vec<u32> = by_colour[&cp[c]]
                .iter()
                .copied()
                .filter(|&d| {
                    !used[d as usize]
                        && assigned.iter().all(|&x| {
                            let e = val[x] as usize;
                            p.component_le(c, x) == q.component_le(d as usize, e)
                                && p.component_le(x, c) == q.component_le(e, d as usize)
                        })
                })
                .collect();
            assigned.push(c);
            out
        },
        budget,
        |val| {
            result = Some(val.iter().map(|&d| d as usize).collect::<Vec<_>>());
            false
        },
    );
    match result {
        Some(m) => (Matching::Found(m), stats),
        None if stats.completion == super::budget::Completion::Complete => (
            Matching::None(format!(
                "exhausted search: no reachability-preserving bijection of components ({} nodes)",
                stats.nodes
            )),
            stats,
        ),
        None => (Matching::Undecided(stats), stats),
    }
}

/// The isomorphism `p → q` (and its inverse) given by a size-preserving component matching.
pub fn iso_from_matching(p: &Preorder, q: &Preorder, m: &[usize]) -> (MonotoneMap, MonotoneMap) {
    let mut f = vec![ObjId::default(); p.n_objects()];
    let mut g = vec![ObjId::default(); q.n_objects()];
    for (c, &d) in m.iter().enumerate() {
        for (&x, &y) in p.members(c).iter().zip(q.members(d)) {
            f[x.index()] = y;
            g[y.index()] = x;
        }
    }
    (MonotoneMap { objects: f }, MonotoneMap { objects: g })
}

/// The equivalence `p → q` (and back) given by a component matching: each object goes to the
/// first member of the matched component.
pub fn equivalence_from_matching(
    p: &Preorder,
    q: &Preorder,
    m: &[usize],
) -> (MonotoneMap, MonotoneMap) {
    let mut inv = vec![0usize; m.len()];
    for (c, &d) in m.iter().enumerate() {
        inv[d] = c;
    }
    let f = p
        .objects()
        .map(|x| q.members(m[p.component(x)])[0])
        .collect();
    let g = q
        .objects()
        .map(|y| p.members(inv[q.component(y)])[0])
        .collect();
    (MonotoneMap { objects: f }, MonotoneMap { objects: g })
}

/// The skeleton of `p` (the poset of its components), with the retraction `p → skeleton`
/// (each object to its component) and the inclusion `skeleton → p` (each component to its
/// first member).
pub fn skeleton(p: &Preorder) -> (Preorder, MonotoneMap, MonotoneMap) {
    let s = p.skeleton();
    let r = MonotoneMap {
        objects: p
            .objects()
            .map(|x| ObjId::from_u32(p.component(x) as u32))
            .collect(),
    };
    let i = MonotoneMap {
        objects: (0..p.n_components()).map(|c| p.members(c)[0]).collect(),
    };
    (s, r, i)
}

/// Constraints on monotone maps.
#[derive(Debug, Clone, Default)]
pub struct ThinConstraints {
    /// Fixed images `(x, F x)`.
    pub fix_objects: Vec<(ObjId, ObjId)>,
    /// Full: `F x ≤ F y` implies `x ≤ y`.
    pub full: bool,
    /// Bijective on objects.
    pub bijective_on_objects: bool,
    /// Sections of `P: target → source` (`P ∘ F = Id`).
    pub section_of: Option<MonotoneMap>,
}

/// Searches the monotone maps `p → q` (the functors between thin categories; every functor
/// of thin categories is faithful). `visit` returns whether to go on.
///
/// Complexity: exponential in the worst case; `O(n)` per node (the checks against the objects
/// already placed).
pub fn monotone_maps(
    p: &Preorder,
    q: &Preorder,
    cons: &ThinConstraints,
    budget: &Budget,
    mut visit: impl FnMut(&MonotoneMap) -> bool,
) -> SearchStats {
    let n = p.n_objects();
    let mut fixed = vec![UNSET; n];
    let none = SearchStats {
        nodes: 0,
        found: 0,
        completion: super::budget::Completion::Complete,
    };
    for &(x, y) in &cons.fix_objects {
        if x.index() >= n || y.index() >= q.n_objects() {
            return none;
        }
        if fixed[x.index()] != UNSET && fixed[x.index()] != y.raw() {
            return none;
        }
        fixed[x.index()] = y.raw();
    }
    if cons.bijective_on_objects && n != q.n_objects() {
        return none;
    }
    if let Some(s) = &cons.section_of {
        if s.objects.len() != q.n_objects() || s.objects.iter().any(|x| x.index() >= n) {
            return none;
        }
    }
    // Order: breadth-first along the generating edges so that constraints bite early.
    let mut adj: Vec<Vec<usize>> = vec![Vec::new(); n];
    for &(a, b) in p.generating_edges() {
        adj[a.index()].push(b.index());
        adj[b.index()].push(a.index());
    }
    let mut order = Vec::with_capacity(n);
    let mut seen = vec![false; n];
    for root in 0..n {
        if seen[root] {
            continue;
        }
        seen[root] = true;
        let mut queue = std::collections::VecDeque::from([root]);
        while let Some(x) = queue.pop_front() {
            order.push(x);
            for &y in &adj[x] {
                if !seen[y] {
                    seen[y] = true;
                    queue.push_back(y);
                }
            }
        }
    }
    let mut placed: Vec<usize> = Vec::new();
    backtrack(
        n,
        &order,
        |x, val| {
            placed.retain(|&z| val[z] != UNSET);
            let xo = ObjId::from_u32(x as u32);
            let out = (0..q.n_objects() as u32)
                .filter(|&y| {
                    if fixed[x] != UNSET && fixed[x] != y {
                        return false;
                    }
                    let yo = ObjId::from_u32(y);
                    if let Some(s) = &cons.section_of {
                        if s.objects[y as usize] != xo {
                            return false;
                        }
                    }
                    placed.iter().all(|&z| {
                        let zo = ObjId::from_u32(z as u32);
                        let w = ObjId::from_u32(val[z]);
                        if cons.bijective_on_objects && w == yo {
                            return false;
                        }
                        // monotone on every pair (exact, not only generating edges)
                        if p.le(xo, zo) && !q.le(yo, w) || p.le(zo, xo) && !q.le(w, yo) {
                            return false;
                        }
                        if cons.full
                            && (q.le(yo, w) && !p.le(xo, zo) || q.le(w, yo) && !p.le(zo, xo))
                        {
                            return false;
                        }
                        true
                    })
                })
                .collect();
            placed.push(x);
            out
        },
        budget,
        |val| {
            let m = MonotoneMap {
                objects: val.iter().map(|&y| ObjId::from_u32(y)).collect(),
            };
            visit(&m)
        },
    )
}
