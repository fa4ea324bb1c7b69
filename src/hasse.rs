//! The Hasse diagram of a preorder: the covering pairs of its poset of components.
//!
//! A component `d` *covers* `c` when `c < d` (`d` is reachable from `c`, and they differ) and
//! no component lies strictly between. The covers are the transitive reduction of the
//! condensation; they are determined by the order alone (not by the generating relation), so
//! anything computed from them is an isomorphism invariant, and two posets are isomorphic
//! exactly when their Hasse diagrams are. This is the cover computation of the library: the
//! thin isomorphism search refines colours on it and the nauty encoding of thin categories
//! draws it; [`Covers::pairs`] gives the same pairs as the Graphviz output of the skeleton of a
//! category of mobility (`mob::hasse`).
//!
//! # Design
//!
//! Every cover `c < d` is a generating edge of the condensation (a longer path would pass
//! through a component strictly between), so only those edges are examined; see [`covers`].
//! The result is stored in compressed rows (CSR) both ways, so the upper and lower covers of a
//! component are slices.
//!
//! # Example
//!
//! ```
//! use catcheck::core::{ObjId, Preorder};
//! use catcheck::hasse::covers;
//! // 0 → 1 → 2 and 0 → 2: only the covers 0 < 1 and 1 < 2 remain.
//! let p = Preorder::from_relation(3, &[(0, 1), (1, 2), (0, 2)]).unwrap();
//! let h = covers(&p);
//! assert_eq!(h.len(), 2);
//! let c = |x: u32| p.component(ObjId::from_u32(x));
//! let (c0, c1, c2) = (c(0), c(1), c(2));
//! let mut pairs: Vec<(usize, usize)> = h.pairs().collect();
//! pairs.sort();
//! let mut want = vec![(c0, c1), (c1, c2)];
//! want.sort();
//! assert_eq!(pairs, want);
//! ```

use crate::core::Preorder;

/// `words |= b`, a word at a time (`words` holds at least `b.len()` bits, Lsb0 as the rows of
/// [`Preorder`]); bit by bit when `b` does not start at a word boundary.
fn or_into(words: &mut [usize], b: &bitvec::slice::BitSlice) {
    match b.domain() {
        bitvec::domain::Domain::Region {
            head: None,
            body,
            tail,
        } => {
            for (w, &x) in words.iter_mut().zip(body) {
                *w |= x;
            }
            if let Some(t) = tail {
                words[body.len()] |= t.load_value();
            }
        }
        _ => {
            for i in b.iter_ones() {
                words[i / usize::BITS as usize] |= 1 << (i % usize::BITS as usize);
            }
        }
    }
}

/// The Hasse diagram of the poset of components (the transitive reduction of the
/// condensation), in compressed rows: `up[up_start[c]..up_start[c + 1]]` are the components
/// covering `c`, `down[..]` those covered by `c`. It is determined by the order alone, not by
/// the generating relation, so colours refined on it are isomorphism invariants.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Covers {
    up_start: Vec<u32>,
    up: Vec<u32>,
    down_start: Vec<u32>,
    down: Vec<u32>,
}

impl Covers {
    /// The components covering `c` (its upper covers).
    pub fn ups(&self, c: usize) -> &[u32] {
        &self.up[self.up_start[c] as usize..self.up_start[c + 1] as usize]
    }

    /// The components covered by `c` (its lower covers).
    pub(crate) fn downs(&self, c: usize) -> &[u32] {
        &self.down[self.down_start[c] as usize..self.down_start[c + 1] as usize]
    }
}

/// The covering pairs of the poset of components of `p`.
///
/// Every cover `c < d` is a generating edge of the condensation (a longer path would pass
/// through a component strictly between), and a condensation edge `c → d` is a cover unless
/// `d` is reachable from another out-neighbour `e` of `c`. Such an `e` has a larger number
/// than `d` (components are numbered so that `e ≤ d` implies `e ≥ d`), so the out-neighbours
/// are taken in decreasing order and each is tested against those before it: pairwise look-ups
/// for a short list, one bitset union per neighbour for a long one.
///
/// Complexity: `O(e + Σ min(deg², deg·k/64))` for `e` generating edges and `k` components.
pub fn covers(p: &Preorder) -> Covers {
    let k = p.n_components();
    if k <= 1 {
        // no covers; skips the pass over the generating edges (all inside the one component,
        // as in a strongly connected category of mobility)
        return Covers {
            up_start: vec![0; k + 1],
            up: Vec::new(),
            down_start: vec![0; k + 1],
            down: Vec::new(),
        };
    }
    // the condensation's edges in compressed rows (counting sort by source), each row sorted
    // and deduplicated in place
    let mut start = vec![0u32; k + 1];
    for &(a, b) in p.generating_edges() {
        let (c, d) = (p.component(a), p.component(b));
        if c != d {
            start[c + 1] += 1;
        }
    }
    for c in 0..k {
        start[c + 1] += start[c];
    }
    let mut fill: Vec<u32> = start[..k].to_vec();
    let mut adj = vec![0u32; start[k] as usize];
    for &(a, b) in p.generating_edges() {
        let (c, d) = (p.component(a), p.component(b));
        if c != d {
            adj[fill[c] as usize] = d as u32;
            fill[c] += 1;
        }
    }
    let mut up_start = Vec::with_capacity(k + 1);
    let mut up: Vec<u32> = Vec::with_capacity(adj.len());
    let mut indeg = vec![0u32; k];
    let mut seen: Vec<usize> = Vec::new();
    up_start.push(0);
    for c in 0..k {
        let nb = &mut adj[start[c] as usize..start[c + 1] as usize];
        nb.sort_unstable();
        let mut len = 0;
        for i in 0..nb.len() {
            if len == 0 || nb[i] != nb[len - 1] {
                nb[len] = nb[i];
                len += 1;
            }
        }
        let nb = &nb[..len];
        // take the neighbours in decreasing order
        if nb.len() <= 8 + k / 64 {
            for (i, &d) in nb.iter().enumerate().rev() {
                if !nb[i + 1..]
                    .iter()
                    .any(|&e| p.component_le(e as usize, d as usize))
                {
                    up.push(d);
                    indeg[d as usize] += 1;
                }
            }
        } else {
            seen.clear();
            seen.resize(k.div_ceil(usize::BITS as usize), 0);
            for &d in nb.iter().rev() {
                let d = d as usize;
                if seen[d / usize::BITS as usize] >> (d % usize::BITS as usize) & 1 == 0 {
                    up.push(d as u32);
                    indeg[d] += 1;
                }
                or_into(&mut seen, p.reachable_components(d));
            }
        }
        up_start.push(up.len() as u32);
    }
    let mut down_start = Vec::with_capacity(k + 1);
    down_start.push(0u32);
    for c in 0..k {
        down_start.push(down_start[c] + indeg[c]);
    }
    let mut fill: Vec<u32> = down_start[..k].to_vec();
    let mut down = vec![0u32; up.len()];
    for c in 0..k {
        for i in up_start[c] as usize..up_start[c + 1] as usize {
            let d = up[i] as usize;
            down[fill[d] as usize] = c as u32;
            fill[d] += 1;
        }
    }
    Covers {
        up_start,
        up,
        down_start,
        down,
    }
}

impl Covers {
    /// The number of components.
    pub fn n_components(&self) -> usize {
        self.up_start.len() - 1
    }

    /// The number of covering pairs.
    pub fn len(&self) -> usize {
        self.up.len()
    }

    /// Whether there is no covering pair (at most one component, or none comparable).
    pub fn is_empty(&self) -> bool {
        self.up.is_empty()
    }

    /// The covering pairs `(c, d)`, `c < d` (`d` covers `c`), by component `c` in increasing
    /// order.
    pub fn pairs(&self) -> impl Iterator<Item = (usize, usize)> + '_ {
        (0..self.n_components())
            .flat_map(move |c| self.ups(c).iter().map(move |&d| (c, d as usize)))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::core::ObjId;
    use rand::rngs::StdRng;
    use rand::{Rng, SeedableRng};

    /// The covers equal the transitive reduction read off the order by brute force (`c < d`
    /// with nothing strictly between), whatever the generating relation: sparse, dense (the
    /// whole order, so that long neighbour lists take the bitset branch), with cycles
    /// (components of several objects).
    #[test]
    fn covers_are_the_transitive_reduction() {
        let mut r = StdRng::seed_from_u64(5);
        for round in 0..60 {
            let n = r.gen_range(1..=150);
            let density = [0.02, 0.1, 0.5][round % 3];
            let mut edges = Vec::new();
            for a in 0..n {
                for b in 0..n {
                    if a != b && r.gen_bool(density / if a < b { 1.0 } else { 20.0 }) {
                        edges.push((a, b));
                    }
                }
            }
            let p0 = Preorder::from_relation(n, &edges).unwrap();
            // the same order generated by all its pairs
            let all: Vec<(usize, usize)> = (0..n)
                .flat_map(|a| (0..n).map(move |b| (a, b)))
                .filter(|&(a, b)| p0.le(ObjId::from_u32(a as u32), ObjId::from_u32(b as u32)))
                .collect();
            let p1 = Preorder::from_relation(n, &all).unwrap();
            for p in [&p0, &p1] {
                let k = p.n_components();
                let h = covers(p);
                assert_eq!(h.n_components(), k);
                let lt = |x: usize, y: usize| x != y && p.component_le(x, y);
                let mut brute = Vec::new();
                for c in 0..k {
                    let mut want: Vec<u32> = (0..k)
                        .filter(|&d| lt(c, d) && !(0..k).any(|e| lt(c, e) && lt(e, d)))
                        .map(|d| d as u32)
                        .collect();
                    brute.extend(want.iter().map(|&d| (c, d as usize)));
                    let mut got = h.ups(c).to_vec();
                    want.sort_unstable();
                    got.sort_unstable();
                    assert_eq!(got, want, "round {round}, component {c}: upper covers");
                    let mut want: Vec<u32> = (0..k)
                        .filter(|&d| lt(d, c) && !(0..k).any(|e| lt(d, e) && lt(e, c)))
                        .map(|d| d as u32)
                        .collect();
                    let mut got = h.downs(c).to_vec();
                    want.sort_unstable();
                    got.sort_unstable();
                    assert_eq!(got, want, "round {round}, component {c}: lower covers");
                }
                let mut pairs: Vec<(usize, usize)> = h.pairs().collect();
                pairs.sort_unstable();
                brute.sort_unstable();
                assert_eq!(pairs, brute, "round {round}: pairs");
                assert_eq!(h.len(), brute.len());
            }
        }
    }
}
