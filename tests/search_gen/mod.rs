//! Generators for the search tests: small random categories of several shapes, relabellings,
//! mutations, isomorphic copies of objects, and groups of order 16.
#![allow(dead_code)]

use catcheck::construct::ConstructError;
use catcheck::construct::{
    disjoint_union, from_fn, from_preorder, opposite, product, relabel, transformation_monoid,
};
use catcheck::core::{check_category, AssocMethod, Category, Functor, Preorder};
use rand::rngs::StdRng;
use rand::seq::SliceRandom;
use rand::{Rng, SeedableRng};

pub fn rng(seed: u64) -> StdRng {
    StdRng::seed_from_u64(seed)
}

/// A random poset on `n` elements (random DAG edges under a random order, density `p`).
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
    Preorder::from_relation(n, &edges).unwrap()
}

/// A random preorder (cycles allowed) on `n` elements.
pub fn random_preorder(r: &mut StdRng, n: usize, p: f64) -> Preorder {
    let mut edges = Vec::new();
    for i in 0..n {
        for j in 0..n {
            if i != j && r.gen_bool(p) {
                edges.push((i, j));
            }
        }
    }
    Preorder::from_relation(n, &edges).unwrap()
}

/// A random transformation monoid on `k` points with `g` random generators.
pub fn random_monoid(r: &mut StdRng, k: usize, g: usize) -> Category {
    let gens: Vec<Vec<usize>> = (0..g)
        .map(|_| (0..k).map(|_| r.gen_range(0..k)).collect())
        .collect();
    transformation_monoid(k, &gens)
}

/// A random small category of one of several shapes, with at most about `max_arrows` arrows.
pub fn random_category(r: &mut StdRng, max_arrows: usize) -> Category {
    loop {
        let c = match r.gen_range(0..6) {
            0 => {
                let g = r.gen_range(1..=2);
                random_monoid(r, 3, g)
            }
            1 => {
                let n = r.gen_range(1..=5);
                from_preorder(&random_preorder(r, n, 0.3)).unwrap()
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
                catcheck::construct::free_category(n, &edges, 200).unwrap()
            }
            3 => {
                let a = random_monoid(r, 2, 1);
                let b = from_preorder(&random_poset(r, 2, 0.7)).unwrap();
                product(&a, &b).unwrap()
            }
            4 => {
                let a = random_monoid(r, 3, 1);
                let b = from_preorder(&random_preorder(r, 2, 0.5)).unwrap();
                disjoint_union(&a, &b).unwrap()
            }
            _ => opposite(&random_monoid(r, 3, 2)),
        };
        if c.n_arrows() <= max_arrows {
            return c;
        }
    }
}

/// A random relabelling of `c` and the isomorphism to it.
pub fn random_relabel(r: &mut StdRng, c: &Category) -> (Category, Functor) {
    let mut op: Vec<usize> = (0..c.n_objects()).collect();
    op.shuffle(r);
    let mut ap: Vec<usize> = (0..c.n_arrows()).collect();
    ap.shuffle(r);
    relabel(c, &op, &ap).unwrap()
}

/// `c` with one composition entry `g∘f` changed to another arrow of the same hom-set, when the
/// result is still a category (tries a few times).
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
                c.compose(aid(a), aid(b)).unwrap().index()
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

fn aid(i: usize) -> catcheck::core::ArrowId {
    catcheck::core::ArrowId::new(i).unwrap()
}

/// `c` with an isomorphic copy `x'` of object `x` added: objects `0..n` and `n` (the copy);
/// the arrows `u → v` are the arrows `π u → π v` of `c` (`π` sends the copy to `x`).
pub fn add_iso_copy(c: &Category, x: usize) -> Category {
    let n = c.n_objects();
    let pi = |u: usize| if u == n { x } else { u };
    let mut arrows: Vec<(usize, usize, usize)> = Vec::new(); // (u, v, arrow of c)
    let mut index = std::collections::HashMap::new();
    for u in 0..=n {
        for v in 0..=n {
            for a in c.hom(
                catcheck::core::ObjId::new(pi(u)).unwrap(),
                catcheck::core::ObjId::new(pi(v)).unwrap(),
            ) {
                index.insert((u, v, a.index()), arrows.len());
                arrows.push((u, v, a.index()));
            }
        }
    }
    let ends: Vec<(usize, usize)> = arrows.iter().map(|&(u, v, _)| (u, v)).collect();
    let ids: Vec<usize> = (0..=n)
        .map(|u| {
            index[&(
                u,
                u,
                c.identity(catcheck::core::ObjId::new(pi(u)).unwrap())
                    .index(),
            )]
        })
        .collect();
    from_fn(n + 1, &ends, &ids, |g, f| {
        let (u, _, fa) = arrows[f];
        let (_, w, ga) = arrows[g];
        let h = c.compose(aid(ga), aid(fa)).unwrap().index();
        index[&(u, w, h)]
    })
    .unwrap()
}

/// `Z4 ⋊ Z4` with `b a b⁻¹ = a⁻¹`: element `a^i b^j` is arrow `4j + i`.
pub fn z4_semidirect_z4() -> Category {
    let mul = |x: usize, y: usize| {
        let (i, j) = (x % 4, x / 4);
        let (k, l) = (y % 4, y / 4);
        let k2 = if j % 2 == 0 { k } else { (4 - k) % 4 };
        ((j + l) % 4) * 4 + (i + k2) % 4
    };
    let ends = vec![(0, 0); 16];
    // arrow g∘f = f then g: in a group, g·f
    from_fn(1, &ends, &[0], mul).unwrap()
}

/// `Z2 × Q8`: element `(s, q)` is arrow `8s + q`, `q` indexing `±1, ±i, ±j, ±k`.
pub fn z2_times_q8() -> Category {
    // quaternion units as (sign, unit) with unit 0=1,1=i,2=j,3=k
    let qmul = |a: (u8, u8), b: (u8, u8)| -> (u8, u8) {
        let (sa, ua) = a;
        let (sb, ub) = b;
        let (s, u) = match (ua, ub) {
            (0, u) | (u, 0) => (0, u),
            (x, y) if x == y => (1, 0),
            (1, 2) => (0, 3),
            (2, 3) => (0, 1),
            (3, 1) => (0, 2),
            (2, 1) => (1, 3),
            (3, 2) => (1, 1),
            (1, 3) => (1, 2),
            _ => unreachable!(),
        };
        ((sa + sb + s) % 2, u)
    };
    let enc = |q: (u8, u8)| (q.0 as usize) * 4 + q.1 as usize;
    let dec = |x: usize| ((x / 4) as u8, (x % 4) as u8);
    let ends = vec![(0, 0); 16];
    from_fn(1, &ends, &[0], |g, f| {
        let (s1, q1) = (g / 8, g % 8);
        let (s2, q2) = (f / 8, f % 8);
        ((s1 + s2) % 2) * 8 + enc(qmul(dec(q1), dec(q2)))
    })
    .unwrap()
}

/// Element-order statistics of a one-object category (a group): sorted orders.
pub fn element_orders(c: &Category) -> Vec<usize> {
    let e = c.identity(catcheck::core::ObjId::new(0).unwrap());
    let mut v: Vec<usize> = c
        .arrows()
        .map(|a| {
            let mut x = a;
            let mut k = 1;
            while x != e {
                x = c.compose(a, x).unwrap();
                k += 1;
            }
            k
        })
        .collect();
    v.sort_unstable();
    v
}
