//! Input families for the isomorphism benchmark (`catcheck bench iso`) and its tests: groups as
//! one-object categories, random posets, random transformation monoids, the block model's
//! category of mobility, and random relabellings. Deterministic given the seed.

use crate::construct::{from_fn, relabel, transformation_monoid};
use crate::core::{Category, Preorder};
use rand::rngs::StdRng;
use rand::seq::SliceRandom;
use rand::{Rng, SeedableRng};

/// A seeded random generator.
pub fn rng(seed: u64) -> StdRng {
    StdRng::seed_from_u64(seed)
}

/// The abelian group `Z_{n1} × ... × Z_{nk}` as a one-object category (mixed-radix
/// encoding of elements, arrow 0 the identity).
pub fn abelian_group(orders: &[usize]) -> Category {
    let size: usize = orders.iter().product();
    let ends = vec![(0, 0); size];
    from_fn(1, &ends, &[0], |g, f| {
        let (mut a, mut b, mut out, mut scale) = (g, f, 0, 1);
        for &n in orders {
            out += ((a % n + b % n) % n) * scale;
            a /= n;
            b /= n;
            scale *= n;
        }
        out
    })
    .expect("an abelian group is a category")
}

/// The dihedral group of order `2n` (rotations `r^i` are arrows `i`, reflections `s r^i`
/// are `n + i`).
pub fn dihedral_group(n: usize) -> Category {
    let ends = vec![(0, 0); 2 * n];
    // element (k, i) = s^k r^i; (s^k r^i)(s^l r^j) = s^(k+l) r^((-1)^l i + j)
    from_fn(1, &ends, &[0], |g, f| {
        let (k, i) = (g / n, g % n);
        let (l, j) = (f / n, f % n);
        let i2 = if l == 0 { i } else { (n - i) % n };
        ((k + l) % 2) * n + (i2 + j) % n
    })
    .expect("a dihedral group is a category")
}

/// A random relabelling of `c` (objects and arrows permuted).
pub fn relabelled(r: &mut StdRng, c: &Category) -> Category {
    let mut op: Vec<usize> = (0..c.n_objects()).collect();
    op.shuffle(r);
    let mut ap: Vec<usize> = (0..c.n_arrows()).collect();
    ap.shuffle(r);
    relabel(c, &op, &ap).expect("a relabelling of a category").0
}

/// A random poset on `n` elements: each pair `i < j` (under a random order) is an edge with
/// probability `degree / n`.
pub fn random_poset(r: &mut StdRng, n: usize, degree: f64) -> Preorder {
    let mut perm: Vec<usize> = (0..n).collect();
    perm.shuffle(r);
    let p = (degree / n as f64).min(1.0);
    let mut edges = Vec::new();
    for i in 0..n {
        for j in i + 1..n {
            if r.gen_bool(p) {
                edges.push((perm[i], perm[j]));
            }
        }
    }
    Preorder::from_relation(n, &edges).expect("a relation on n objects")
}

/// A random relabelling of a preorder.
pub fn relabelled_preorder(r: &mut StdRng, p: &Preorder) -> Preorder {
    let n = p.n_objects();
    let mut perm: Vec<usize> = (0..n).collect();
    perm.shuffle(r);
    let mut edges: Vec<(usize, usize)> = p
        .generating_edges()
        .iter()
        .map(|&(a, b)| (perm[a.index()], perm[b.index()]))
        .collect();
    edges.shuffle(r);
    Preorder::from_relation(n, &edges).expect("a relation on n objects")
}

/// A random transformation monoid on `k` points with two generators whose size lies in
/// `lo..=hi` (tries until one does, at most 10 000 times).
pub fn random_monoid(r: &mut StdRng, k: usize, lo: usize, hi: usize) -> Option<Category> {
    for _ in 0..10_000 {
        let gens: Vec<Vec<usize>> = (0..2)
            .map(|_| (0..k).map(|_| r.gen_range(0..k)).collect())
            .collect();
        // bound the closure cheaply: k^k elements at most
        let m = transformation_monoid(k, &gens);
        if (lo..=hi).contains(&m.n_arrows()) {
            return Some(m);
        }
    }
    None
}

/// The block model's transition system (docs/semantics.md section 4) with `m` areas and `b` blocks:
/// states are the arrangements (compositions of `b` into `m` parts), a step moves one block to
/// an adjacent area. Returns its category of mobility from the arrangement with every block in
/// the first area (every state is reachable, and every step can be undone, so it is one
/// strongly connected component).
pub fn block_model_mob(m: usize, b: usize) -> Preorder {
    let mut states: Vec<Vec<u8>> = Vec::new();
    let mut cur = vec![0u8; m];
    fn rec(i: usize, left: usize, cur: &mut Vec<u8>, out: &mut Vec<Vec<u8>>) {
        if i + 1 == cur.len() {
            cur[i] = left as u8;
            out.push(cur.clone());
            return;
        }
        for k in 0..=left {
            cur[i] = k as u8;
            rec(i + 1, left - k, cur, out);
        }
    }
    rec(0, b, &mut cur, &mut states);
    let index: hashbrown::HashMap<Vec<u8>, usize> = states
        .iter()
        .enumerate()
        .map(|(i, s)| (s.clone(), i))
        .collect();
    let mut edges = Vec::new();
    for (i, s) in states.iter().enumerate() {
        for a in 0..m {
            if s[a] == 0 {
                continue;
            }
            for nb in [a.wrapping_sub(1), a + 1] {
                if nb < m {
                    let mut t = s.clone();
                    t[a] -= 1;
                    t[nb] += 1;
                    edges.push((i, index[&t]));
                }
            }
        }
    }
    Preorder::from_relation(states.len(), &edges).expect("a relation on the states")
}
