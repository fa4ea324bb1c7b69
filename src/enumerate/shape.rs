//! Object structures ("shapes"): how many non-identity arrows go from each object to each other,
//! one representative per isomorphism class, and the symmetry group of the arrow layout.
//!
//! A shape on `k` objects is a `k×k` matrix `c` of natural numbers, `c[x][y]` the number of
//! non-identity arrows `x → y` (a multigraph with loops). Two categories can be isomorphic only
//! if their shapes are conjugate under a permutation of the objects, so the enumerator visits
//! one shape per conjugacy class: the shape whose row-major matrix is lexicographically smallest
//! among its `k!` conjugates (orderly: a matrix is kept exactly when it is its own minimum).
//!
//! Shapes that cannot carry a category are dropped: when `c[x][y] > 0` and `c[y][z] > 0` with
//! `x ≠ z`, composites `x → z` must exist, so `c[x][z] > 0`.
//!
//! # The layout and its group
//!
//! The arrows of a shape are laid out as: the identities `0..k` (arrow `x` is `1_x`), then the
//! non-identity arrows grouped by hom-set in row-major order of `(dom, cod)`. An isomorphism
//! between two categories with this layout is an object permutation `σ` with `c∘σ = c` together
//! with a bijection `hom(x, y) → hom(σx, σy)` for each hom-set, and every such pair is a layout
//! permutation. [`Layout::group`] lists these permutations (each as an arrow permutation), up to
//! their action on the non-identity arrows (which determines the action on every composition
//! table: the identities that can appear as composites belong to objects with a non-identity
//! arrow, and those are moved as their arrows are).
//!
//! Complexity: shapes are enumerated as all matrices with the given sum, each compared with its
//! `k!` conjugates; the group has `|Aut c| · Π c[x][y]!` elements. Both are small for the sizes
//! the enumerator reaches (n ≤ 8: at most 5,040 layout permutations, for the monoids).

use hashbrown::HashSet;

/// All permutations of `0..k` (k ≤ 8 in practice), in lexicographic order.
pub fn permutations(k: usize) -> Vec<Vec<u8>> {
    fn rec(k: usize, cur: &mut Vec<u8>, used: &mut Vec<bool>, out: &mut Vec<Vec<u8>>) {
        if cur.len() == k {
            out.push(cur.clone());
            return;
        }
        for i in 0..k {
            if !used[i] {
                used[i] = true;
                cur.push(i as u8);
                rec(k, cur, used, out);
                cur.pop();
                used[i] = false;
            }
        }
    }
    let mut out = Vec::new();
    rec(k, &mut Vec::new(), &mut vec![false; k], &mut out);
    out
}

/// Calls `f` with one permutation `p` of the objects for each conjugate `c[p[x]][p[y]]` of the
/// shape up to the objects without non-identity arrows ("isolated"): every entry involving an
/// isolated object is 0 whichever isolated object it is, so permutations that differ only in
/// where the isolated objects go give the same conjugate, and only one of them (the isolated
/// objects in increasing order) is generated: `k!/i!` permutations for `i` isolated objects,
/// one for the discrete shape. Stops when `f` returns `false`; returns whether it ran to the
/// end.
fn for_conjugates(sh: &Shape, f: &mut dyn FnMut(&[u8]) -> bool) -> bool {
    let k = sh.k;
    let isolated: Vec<bool> = (0..k)
        .map(|x| (0..k).all(|y| sh.counts[x * k + y] == 0 && sh.counts[y * k + x] == 0))
        .collect();
    let iso: Vec<u8> = (0..k as u8).filter(|&x| isolated[x as usize]).collect();
    #[allow(clippy::too_many_arguments)]
    fn rec(
        k: usize,
        isolated: &[bool],
        iso: &[u8],
        next_iso: usize,
        used: &mut [bool],
        cur: &mut Vec<u8>,
        f: &mut dyn FnMut(&[u8]) -> bool,
    ) -> bool {
        if cur.len() == k {
            return f(cur);
        }
        // The next isolated object (all isolated objects are alike), or a non-isolated one.
        if next_iso < iso.len() {
            cur.push(iso[next_iso]);
            let go = rec(k, isolated, iso, next_iso + 1, used, cur, f);
            cur.pop();
            if !go {
                return false;
            }
        }
        for x in 0..k {
            if !isolated[x] && !used[x] {
                used[x] = true;
                cur.push(x as u8);
                let go = rec(k, isolated, iso, next_iso, used, cur, f);
                cur.pop();
                used[x] = false;
                if !go {
                    return false;
                }
            }
        }
        true
    }
    rec(
        k,
        &isolated,
        &iso,
        0,
        &mut vec![false; k],
        &mut Vec::with_capacity(k),
        f,
    )
}

/// An object structure: `counts[x*k + y]` non-identity arrows `x → y`.
#[derive(Debug, Clone, PartialEq, Eq, Hash)]
pub struct Shape {
    /// The number of objects.
    pub k: usize,
    /// Row-major `k×k` counts of non-identity arrows.
    pub counts: Vec<u8>,
}

impl Shape {
    /// The number of arrows (identities included).
    pub fn n_arrows(&self) -> usize {
        self.k + self.counts.iter().map(|&c| c as usize).sum::<usize>()
    }

    fn can_compose(&self) -> bool {
        let k = self.k;
        let c = |x: usize, y: usize| self.counts[x * k + y];
        for x in 0..k {
            for y in 0..k {
                if c(x, y) == 0 {
                    continue;
                }
                for z in 0..k {
                    if z != x && c(y, z) > 0 && c(x, z) == 0 {
                        return false;
                    }
                }
            }
        }
        true
    }

    fn conjugate_cmp(&self, p: &[u8]) -> std::cmp::Ordering {
        let k = self.k;
        for x in 0..k {
            for y in 0..k {
                let a = self.counts[p[x] as usize * k + p[y] as usize];
                let b = self.counts[x * k + y];
                if a != b {
                    return a.cmp(&b);
                }
            }
        }
        std::cmp::Ordering::Equal
    }
}

/// The shapes with `n` arrows on `k` objects, one per conjugacy class, that can carry a
/// category, in lexicographic order of their matrices.
pub fn shapes(n: usize, k: usize) -> Vec<Shape> {
    shapes_until(n, k, &|| false).expect("never stopped")
}

/// [`shapes`], asking `stop` at every candidate shape (each costs up to `k!` conjugates):
/// `None` when it said stop.
pub(crate) fn shapes_until(n: usize, k: usize, stop: &dyn Fn() -> bool) -> Option<Vec<Shape>> {
    if k > n || (k == 0 && n > 0) {
        return Some(Vec::new());
    }
    let s = n - k;
    let mut out = Vec::new();
    let mut counts = vec![0u8; k * k];
    let mut stopped = false;
    // All compositions of s into k*k parts, in lexicographic order.
    #[allow(clippy::too_many_arguments)]
    fn rec(
        i: usize,
        left: usize,
        counts: &mut Vec<u8>,
        k: usize,
        out: &mut Vec<Shape>,
        stop: &dyn Fn() -> bool,
        stopped: &mut bool,
    ) {
        if *stopped {
            return;
        }
        if i == counts.len() {
            if left == 0 {
                if stop() {
                    *stopped = true;
                    return;
                }
                let sh = Shape {
                    k,
                    counts: counts.clone(),
                };
                if sh.can_compose()
                    && for_conjugates(&sh, &mut |p| {
                        sh.conjugate_cmp(p) != std::cmp::Ordering::Less
                    })
                {
                    out.push(sh);
                }
            }
            return;
        }
        if i + 1 == counts.len() {
            counts[i] = left as u8;
            rec(i + 1, 0, counts, k, out, stop, stopped);
            counts[i] = 0;
            return;
        }
        for v in 0..=left {
            counts[i] = v as u8;
            rec(i + 1, left - v, counts, k, out, stop, stopped);
        }
        counts[i] = 0;
    }
    if k == 0 {
        return Some(vec![Shape {
            k: 0,
            counts: Vec::new(),
        }]);
    }
    rec(0, s, &mut counts, k, &mut out, stop, &mut stopped);
    (!stopped).then_some(out)
}

/// The arrow layout of a shape: identities first, then the hom-sets in row-major order.
#[derive(Debug, Clone)]
pub struct Layout {
    /// The shape.
    pub shape: Shape,
    /// The number of arrows.
    pub n: usize,
    /// Domain of each arrow.
    pub dom: Vec<u8>,
    /// Codomain of each arrow.
    pub cod: Vec<u8>,
    /// `hom[x*k + y]`: the arrows `x → y` in index order (the identity first when `x = y`).
    pub hom: Vec<Vec<u8>>,
}

impl Layout {
    /// The layout of a shape.
    pub fn new(shape: &Shape) -> Layout {
        let k = shape.k;
        let mut dom: Vec<u8> = (0..k as u8).collect();
        let mut cod: Vec<u8> = (0..k as u8).collect();
        let mut hom = vec![Vec::new(); k * k];
        for x in 0..k {
            hom[x * k + x].push(x as u8);
        }
        for x in 0..k {
            for y in 0..k {
                for _ in 0..shape.counts[x * k + y] {
                    hom[x * k + y].push(dom.len() as u8);
                    dom.push(x as u8);
                    cod.push(y as u8);
                }
            }
        }
        Layout {
            shape: shape.clone(),
            n: dom.len(),
            dom,
            cod,
            hom,
        }
    }

    /// Whether arrow `a` is an identity.
    #[inline]
    pub fn is_identity(&self, a: usize) -> bool {
        a < self.shape.k
    }

    /// The number of elements of [`Layout::group`], without listing them: the object
    /// permutations that preserve the shape (up to those of the objects without non-identity
    /// arrows, which act trivially), times the bijections of each hom-set, minus the trivial
    /// one (saturating).
    pub fn group_order(&self) -> u128 {
        let k = self.shape.k;
        if self.n == k {
            return 0;
        }
        let fact = |m: u8| -> u128 { (1..=m as u128).product() };
        let homs: u128 = self
            .shape
            .counts
            .iter()
            .fold(1u128, |acc, &c| acc.saturating_mul(fact(c)));
        // Object permutations that differ only on the objects without non-identity arrows act
        // alike on the non-identity arrows: one of each is counted.
        let mut autos: u128 = 0;
        for_conjugates(&self.shape, &mut |p| {
            if self.shape.conjugate_cmp(p) == std::cmp::Ordering::Equal {
                autos += 1;
            }
            true
        });
        autos.saturating_mul(homs) - 1
    }

    /// The layout permutations other than those acting trivially on non-identity arrows, each
    /// as an arrow permutation `perm[a]` (see the module doc). Deduplicated by their action on
    /// the non-identity arrows.
    pub fn group(&self) -> Vec<Vec<u8>> {
        self.group_with(&mut |_| false)
            .expect("a stop predicate that never stops")
    }

    /// As [`Layout::group`], calling `stop(i)` at the `i`-th permutation listed: `None` when it
    /// returns `true`.
    ///
    /// Deduplication without a set: two object permutations give the same arrow permutations
    /// exactly when they agree on the objects with non-identity arrows (an arrow `x → y` goes
    /// into the hom-set `σx → σy`, and a different `σx` is a different hom-set), so one
    /// permutation is kept per restriction to those objects, and each then gives distinct
    /// arrow permutations (the bijections inside the hom-sets); the trivial one is left out.
    pub fn group_with(&self, stop: &mut dyn FnMut(u64) -> bool) -> Option<Vec<Vec<u8>>> {
        let k = self.shape.k;
        let n = self.n;
        if n == k {
            return Some(Vec::new());
        }
        let active: Vec<usize> = (0..k)
            .filter(|&x| {
                (0..k).any(|y| self.shape.counts[x * k + y] + self.shape.counts[y * k + x] > 0)
            })
            .collect();
        let mut restrictions: HashSet<Vec<u8>> = HashSet::new();
        let mut out = Vec::new();
        let mut sigmas = Vec::new();
        for_conjugates(&self.shape, &mut |p| {
            if self.shape.conjugate_cmp(p) == std::cmp::Ordering::Equal
                && restrictions.insert(active.iter().map(|&x| p[x]).collect())
            {
                sigmas.push(p.to_vec());
            }
            true
        });
        let mut listed = 0u64;
        for sigma in sigmas {
            // sigma maps x to sigma[x] with c[sigma x][sigma y] = c[x][y].
            let homs: Vec<(usize, usize)> = (0..k * k)
                .filter(|&i| self.shape.counts[i] > 0)
                .map(|i| (i / k, i % k))
                .collect();
            let mut perm: Vec<u8> = vec![0; n];
            perm[..k].copy_from_slice(&sigma[..k]);
            if !self.extend(&homs, 0, &sigma, &mut perm, &mut out, &mut listed, stop) {
                return None;
            }
        }
        Some(out)
    }

    /// Lists the arrow permutations over `sigma` from hom-set `i` on; `false` when `stop` said
    /// so.
    #[allow(clippy::too_many_arguments)]
    fn extend(
        &self,
        homs: &[(usize, usize)],
        i: usize,
        sigma: &[u8],
        perm: &mut Vec<u8>,
        out: &mut Vec<Vec<u8>>,
        listed: &mut u64,
        stop: &mut dyn FnMut(u64) -> bool,
    ) -> bool {
        let k = self.shape.k;
        if i == homs.len() {
            if perm[k..]
                .iter()
                .enumerate()
                .all(|(j, &a)| a as usize == k + j)
            {
                return true; // the trivial permutation
            }
            *listed += 1;
            if stop(*listed) {
                return false;
            }
            out.push(perm.clone());
            return true;
        }
        let (x, y) = homs[i];
        let skip = usize::from(x == y); // the identity is not permuted
        let src: Vec<u8> = self.hom[x * k + y][skip..].to_vec();
        let (sx, sy) = (sigma[x] as usize, sigma[y] as usize);
        let dst: Vec<u8> = self.hom[sx * k + sy][skip..].to_vec();
        for p in permutations(src.len()) {
            for (j, &a) in src.iter().enumerate() {
                perm[a as usize] = dst[p[j] as usize];
            }
            if !self.extend(homs, i + 1, sigma, perm, out, listed, stop) {
                return false;
            }
        }
        true
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn shape_counts_small() {
        // n = 2: one object with one extra endo-arrow, or two discrete objects.
        assert_eq!(shapes(2, 1).len(), 1);
        assert_eq!(shapes(2, 2).len(), 1);
        // n = 3, k = 2: one non-identity arrow between the two objects (one shape up to iso) or
        // a loop on one of them.
        assert_eq!(shapes(3, 2).len(), 2);
    }

    #[test]
    fn group_sizes() {
        let sh = Shape {
            k: 1,
            counts: vec![3],
        };
        assert_eq!(Layout::new(&sh).group().len(), 5); // 3! - 1
        assert_eq!(Layout::new(&sh).group_order(), 5);
        let sh = Shape {
            k: 2,
            counts: vec![1, 0, 0, 1],
        };
        assert_eq!(Layout::new(&sh).group().len(), 1); // the swap
        assert_eq!(Layout::new(&sh).group_order(), 1);
        for n in 1..=7 {
            for k in 0..=n {
                for sh in shapes(n, k) {
                    let lay = Layout::new(&sh);
                    assert_eq!(lay.group_order(), lay.group().len() as u128, "{sh:?}");
                }
            }
        }
    }
}
