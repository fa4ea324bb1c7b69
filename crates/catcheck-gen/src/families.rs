//! Fixed families of categories: abelian and dihedral groups, two non-isomorphic groups of
//! order 16 with the same element orders, semidirect products of cyclic groups, grids, the
//! block model's category of mobility, and a category with an isomorphic copy of one object
//! added.

use crate::random::aid;
use catcheck::construct::from_fn;
use catcheck_core::{Category, ObjId, Preorder};
use std::collections::HashMap;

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
    from_fn(1, &ends, &[0], mul).expect("Z4 ⋊ Z4 is a group")
}

/// The semidirect product `Z_m ⋊_a Z_n` as a one-object category: elements `(i, j)` with
/// `i ∈ Z_m`, `j ∈ Z_n` (arrow `j·m + i`, arrow 0 the identity) and
/// `(i, j)·(k, l) = (i + a^j·k, j + l)`. `None` unless `k ↦ a·k` is an automorphism of `Z_m`
/// (`gcd(a, m) = 1`) whose order divides `n` (`a^n ≡ 1 mod m`), which is exactly when the
/// formula is a group. `a = 1` gives `Z_m × Z_n`. Examples: `Z32 ⋊_17 Z32` and `Z64 ⋊_33 Z16`
/// have the element orders of `Z32 × Z32` and `Z64 × Z16` but are not commutative.
pub fn semidirect_cyclic(m: usize, n: usize, a: usize) -> Option<Category> {
    if m == 0 || n == 0 || gcd(a % m, m) != 1 || pow_mod(a, n, m) != 1 % m {
        return None;
    }
    let powers: Vec<usize> = (0..n).map(|j| pow_mod(a, j, m)).collect();
    let ends = vec![(0, 0); m * n];
    Some(
        from_fn(1, &ends, &[0], |g, f| {
            let (i, j) = (g % m, g / m);
            let (k, l) = (f % m, f / m);
            ((j + l) % n) * m + (i + powers[j] * k) % m
        })
        .expect("a semidirect product of cyclic groups is a group"),
    )
}

/// `Z_m × Z_n` in the encoding of [`semidirect_cyclic`] (arrow `j·m + i` is `(i, j)`).
pub fn cyclic_product(m: usize, n: usize) -> Category {
    semidirect_cyclic(m, n, 1).expect("the trivial action is an automorphism")
}

fn gcd(a: usize, b: usize) -> usize {
    if b == 0 {
        a
    } else {
        gcd(b, a % b)
    }
}

fn pow_mod(a: usize, e: usize, m: usize) -> usize {
    let (mut r, mut b, mut e) = (1 % m, a % m, e);
    while e > 0 {
        if e & 1 == 1 {
            r = r * b % m;
        }
        b = b * b % m;
        e >>= 1;
    }
    r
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
            _ => unreachable!("units are 0..4"),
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
    .expect("Z2 × Q8 is a group")
}

/// The element orders of a one-object category that is a group, sorted.
pub fn element_orders(c: &Category) -> Vec<usize> {
    let e = c.identity(ObjId::new(0).expect("object 0"));
    let mut v: Vec<usize> = c
        .arrows()
        .map(|a| {
            let mut x = a;
            let mut k = 1;
            while x != e {
                x = c.compose(a, x).expect("a one-object category composes");
                k += 1;
            }
            k
        })
        .collect();
    v.sort_unstable();
    v
}

/// The poset `{0..a} × {0..b}` under the product order (element `(i, j)` is `i·b + j`); with
/// `a = 1`, the chain of `b` elements.
pub fn grid(a: usize, b: usize) -> Preorder {
    let idx = |i: usize, j: usize| i * b + j;
    let mut edges = Vec::new();
    for i in 0..a {
        for j in 0..b {
            if i + 1 < a {
                edges.push((idx(i, j), idx(i + 1, j)));
            }
            if j + 1 < b {
                edges.push((idx(i, j), idx(i, j + 1)));
            }
        }
    }
    Preorder::from_relation(a * b, &edges).expect("a relation on a·b objects")
}

/// The block model's transition system (docs/semantics.md section 4) with `m` areas and `b`
/// blocks: states are the arrangements (compositions of `b` into `m` parts), a step moves one
/// block to an adjacent area. Returns its category of mobility (every state is reachable from
/// every other, since every step can be undone: one strongly connected component).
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
    let index: HashMap<Vec<u8>, usize> = states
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

/// `c` with an isomorphic copy `x'` of object `x` added: objects `0..n` and `n` (the copy);
/// the arrows `u → v` are the arrows `π u → π v` of `c` (`π` sends the copy to `x`).
pub fn add_iso_copy(c: &Category, x: usize) -> Category {
    let n = c.n_objects();
    let pi = |u: usize| ObjId::new(if u == n { x } else { u }).expect("an object index");
    let mut arrows: Vec<(usize, usize, usize)> = Vec::new(); // (u, v, arrow of c)
    let mut index = HashMap::new();
    for u in 0..=n {
        for v in 0..=n {
            for a in c.hom(pi(u), pi(v)) {
                index.insert((u, v, a.index()), arrows.len());
                arrows.push((u, v, a.index()));
            }
        }
    }
    let ends: Vec<(usize, usize)> = arrows.iter().map(|&(u, v, _)| (u, v)).collect();
    let ids: Vec<usize> = (0..=n)
        .map(|u| index[&(u, u, c.identity(pi(u)).index())])
        .collect();
    from_fn(n + 1, &ends, &ids, |g, f| {
        let (u, _, fa) = arrows[f];
        let (_, w, ga) = arrows[g];
        let h = c
            .compose(aid(ga), aid(fa))
            .expect("composable in c")
            .index();
        index[&(u, w, h)]
    })
    .expect("a category with a copy of an object is a category")
}

/// Every category with `n` arrows up to isomorphism (`catcheck::enumerate`'s census), each
/// checked by the kernel. Panics if the kernel refuses one: the enumeration is wrong.
pub fn all_categories(n: usize) -> Vec<Category> {
    let mut v = Vec::new();
    catcheck::enumerate::enumerate(
        &catcheck::enumerate::Options {
            arrows: n,
            objects: None,
            skeletal: false,
        },
        &mut |f| {
            v.push(
                f.category()
                    .expect("the kernel accepts every generated category"),
            )
        },
    );
    v
}
