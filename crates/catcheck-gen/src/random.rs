//! Seeded random generators: posets, preorders, transformation monoids, small categories of
//! several shapes, relabellings and one-entry mutations.
//!
//! Each generator draws from the [`StdRng`] it is given in a fixed order, so the same seed gives
//! the same input (the isomorphism benchmark and the search tests rely on it).

use catcheck::construct::ConstructError;
use catcheck::construct::{
    disjoint_union, free_category, from_fn, from_preorder, opposite, product, relabel,
    transformation_monoid,
};
use catcheck_core::{check_category, ArrowId, AssocMethod, Category, Functor, Preorder};
use rand::rngs::StdRng;
use rand::seq::SliceRandom;
use rand::{Rng, SeedableRng};

/// A seeded random generator.
pub fn rng(seed: u64) -> StdRng {
    StdRng::seed_from_u64(seed)
}

/// A random poset on `n` elements: under a random order of the elements, each pair `i < j` is
/// a generating edge with probability `p`.
pub fn random_poset(r: &mut StdRng, n: usize, p: f64) -> Preorder {
    let mut perm: Vec<usize> = (0..n).collect();
    perm.shuffle(r);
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

/// [`random_poset`] with about `degree` generating edges per element: edge probability
/// `degree / n` (at most 1). The posets of the isomorphism benchmark.
pub fn random_poset_with_degree(r: &mut StdRng, n: usize, degree: f64) -> Preorder {
    random_poset(r, n, (degree / n as f64).min(1.0))
}

/// A random preorder (cycles allowed) on `n` elements: each ordered pair of distinct elements
/// is a generating edge with probability `p`.
pub fn random_preorder(r: &mut StdRng, n: usize, p: f64) -> Preorder {
    let mut edges = Vec::new();
    for i in 0..n {
        for j in 0..n {
            if i != j && r.gen_bool(p) {
                edges.push((i, j));
            }
        }
    }
    Preorder::from_relation(n, &edges).expect("a relation on n objects")
}

/// A random transformation monoid on `k` points with `g` random generators.
pub fn random_monoid(r: &mut StdRng, k: usize, g: usize) -> Category {
    let gens: Vec<Vec<usize>> = (0..g)
        .map(|_| (0..k).map(|_| r.gen_range(0..k)).collect())
        .collect();
    transformation_monoid(k, &gens)
        .expect("a transformation monoid of at most 10,000 elements (MAX_ELEMENTS)")
}

/// A random transformation monoid on `k` points with two generators whose size lies in
/// `lo..=hi`: draws [`random_monoid`] until one does, at most 10 000 times (`None` then).
pub fn random_monoid_sized(r: &mut StdRng, k: usize, lo: usize, hi: usize) -> Option<Category> {
    (0..10_000)
        .map(|_| random_monoid(r, k, 2))
        .find(|m| (lo..=hi).contains(&m.n_arrows()))
}

/// A random small category of one of several shapes (a monoid, a preorder, a free category on
/// a DAG, a product, a disjoint union, an opposite), with at most `max_arrows` arrows (shapes
/// are drawn again until one fits).
pub fn random_category(r: &mut StdRng, max_arrows: usize) -> Category {
    loop {
        let c = match r.gen_range(0..6) {
            0 => {
                let g = r.gen_range(1..=2);
                random_monoid(r, 3, g)
            }
            1 => {
                let n = r.gen_range(1..=5);
                from_preorder(&random_preorder(r, n, 0.3)).expect("a small preorder")
            }
            2 => {
                let n = r.gen_range(1..=4);
                let mut edges = Vec::new();
                for i in 0..n {
                    for j in i + 1..n {
                        for _ in 0..r.gen_range(0..=1) {
                            edges.push((i, j));
                        }
                    }
                }
                free_category(n, &edges, 200).expect("a DAG has a finite free category")
            }
            3 => {
                let a = random_monoid(r, 2, 1);
                let b = from_preorder(&random_poset(r, 2, 0.7)).expect("a small poset");
                product(&a, &b).expect("a small product")
            }
            4 => {
                let a = random_monoid(r, 3, 1);
                let b = from_preorder(&random_preorder(r, 2, 0.5)).expect("a small preorder");
                disjoint_union(&a, &b).expect("a small disjoint union")
            }
            _ => opposite(&random_monoid(r, 3, 2)),
        };
        if c.n_arrows() <= max_arrows {
            return c;
        }
    }
}

/// A random relabelling of `c` (objects and arrows permuted) and the isomorphism to it.
pub fn random_relabel(r: &mut StdRng, c: &Category) -> (Category, Functor) {
    let mut op: Vec<usize> = (0..c.n_objects()).collect();
    op.shuffle(r);
    let mut ap: Vec<usize> = (0..c.n_arrows()).collect();
    ap.shuffle(r);
    relabel(c, &op, &ap).expect("a relabelling of a category")
}

/// A random relabelling of a preorder: its generating edges renamed by a random permutation of
/// the objects and given in a random order.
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

/// `c` with one composition entry `g∘f` changed to another arrow of the same hom-set, when the
/// result is still a category (tries a few times; `None` if no try gives one).
pub fn mutate(r: &mut StdRng, c: &Category) -> Option<Category> {
    let pairs: Vec<(usize, usize)> = c
        .arrows()
        .flat_map(|g| c.row(g).map(move |(f, _)| (g.index(), f.index())))
        .collect();
    for _ in 0..20 {
        let &(g, f) = pairs.choose(r)?;
        let (g_, f_) = (aid(g), aid(f));
        let old = c.compose(g_, f_)?;
        let hom: Vec<usize> = c
            .hom(c.dom(f_), c.cod(g_))
            .map(|a| a.index())
            .filter(|&a| a != old.index())
            .collect();
        let Some(&new) = hom.choose(r) else { continue };
        let ends: Vec<(usize, usize)> = c
            .arrows()
            .map(|a| (c.dom(a).index(), c.cod(a).index()))
            .collect();
        let ids: Vec<usize> = c.objects().map(|x| c.identity(x).index()).collect();
        let d = match from_fn(c.n_objects(), &ends, &ids, |a, b| {
            if (a, b) == (g, f) {
                new
            } else {
                c.compose(aid(a), aid(b))
                    .expect("a composable pair of a category")
                    .index()
            }
        }) {
            Ok(d) => d,
            // the kernel's check (Light's test) refused the mutated table: try another entry
            Err(ConstructError::NotACategory(_)) => continue,
            Err(_) => return None,
        };
        // the reference check agrees with the one `from_fn` ran
        assert!(check_category(&d, AssocMethod::Reference, 1).is_valid());
        return Some(d);
    }
    None
}

/// The arrow id `i` (an index of an arrow of a category, so in range).
pub(crate) fn aid(i: usize) -> ArrowId {
    ArrowId::new(i).expect("an arrow index")
}
