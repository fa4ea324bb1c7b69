//! Isomorphism invariants of explicit categories: counts, hom-set size profiles, local arrow
//! properties, and colour refinement on the composition structure.
//!
//! # Colour refinement
//!
//! Every arrow starts with a colour made of its local properties (`super::props`) and the
//! size of its hom-set; every object with the sizes of its endomorphism monoid and its in- and
//! out-degree. A round recolours each arrow `a` by its colour, the colours of its ends, and the
//! multisets `{(colour b, colour(b∘a))}` over the arrows `b` after it and
//! `{(colour b, colour(a∘b))}` over the arrows `b` before it; each object by its colour and the
//! multisets of colours of its outgoing and incoming arrows. Colours are 64-bit hashes and
//! multisets are sums of mixed hashes, so a round costs `O(composable pairs)`.
//!
//! Soundness does not depend on the hash being collision-free: the colour of an arrow is a
//! function of the isomorphism type of the category with that arrow marked, so an isomorphism
//! maps every arrow to one of the same colour. Hence different colour histograms prove that the
//! categories are not isomorphic, and restricting the search to colour-preserving maps loses
//! no isomorphism. A collision only makes the refinement weaker.
//!
//! The two categories are refined in lockstep with the same function, round by round, until
//! the number of colour classes stops growing.

use super::budget::Budget;
use super::meter::Meter;
use super::props::arrow_props_metered;
use crate::core::{Category, FiniteCategory};
use hashbrown::HashMap;

#[inline]
fn mix(mut x: u64) -> u64 {
    // splitmix64 finaliser
    x = x.wrapping_add(0x9E37_79B9_7F4A_7C15);
    x = (x ^ (x >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    x = (x ^ (x >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    x ^ (x >> 31)
}

#[inline]
fn h2(a: u64, b: u64) -> u64 {
    mix(a.rotate_left(17) ^ mix(b))
}

/// The colours of one category.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Colours {
    /// One colour per object.
    pub objects: Vec<u64>,
    /// One colour per arrow.
    pub arrows: Vec<u64>,
}

fn initial(c: &FiniteCategory, meter: &mut Meter<'_>) -> Option<Colours> {
    let props = arrow_props_metered(c, meter).ok()?;
    let n = c.n_objects();
    if meter.spend((n + c.n_arrows()) as u64) {
        return None;
    }
    let mut end = vec![0u64; n];
    for a in c.arrows() {
        if c.dom(a) == c.cod(a) {
            end[c.dom(a).index()] += 1;
        }
    }
    let objects: Vec<u64> = c
        .objects()
        .map(|x| {
            h2(
                h2(end[x.index()], c.outgoing(x).len() as u64),
                c.incoming(x).len() as u64,
            )
        })
        .collect();
    let mut arrows = Vec::with_capacity(c.n_arrows());
    for a in c.arrows() {
        let hom = c.hom(c.dom(a), c.cod(a)).count() as u64;
        if meter.spend(hom + 1) {
            return None;
        }
        arrows.push({
            let p = props[a.index()];
            let flags = p.identity as u64
                | (p.endo as u64) << 1
                | (p.iso as u64) << 2
                | (p.idempotent as u64) << 3;
            h2(
                h2(flags, (p.power.0 as u64) << 32 | p.power.1 as u64),
                h2(
                    hom,
                    h2(objects[c.dom(a).index()], objects[c.cod(a).index()]),
                ),
            )
        });
    }
    Some(Colours { objects, arrows })
}

fn round(c: &FiniteCategory, old: &Colours, meter: &mut Meter<'_>) -> Option<Colours> {
    let mut arrows = Vec::with_capacity(c.n_arrows());
    for a in c.arrows() {
        let work = c.outgoing(c.cod(a)).len() + c.incoming(c.dom(a)).len() + 1;
        if meter.spend(work as u64) {
            return None;
        }
        arrows.push({
            let mut after = 0u64;
            for &b in c.outgoing(c.cod(a)) {
                if let Some(ba) = c.compose(b, a) {
                    after =
                        after.wrapping_add(mix(h2(old.arrows[b.index()], old.arrows[ba.index()])));
                }
            }
            let mut before = 0u64;
            for &b in c.incoming(c.dom(a)) {
                if let Some(ab) = c.compose(a, b) {
                    before = before
                        .wrapping_add(mix(h2(old.arrows[b.index()], old.arrows[ab.index()]) ^ 1));
                }
            }
            h2(
                h2(old.arrows[a.index()], after),
                h2(
                    before,
                    h2(old.objects[c.dom(a).index()], old.objects[c.cod(a).index()]),
                ),
            )
        });
    }
    if meter.spend((c.n_objects() + 2 * c.n_arrows()) as u64) {
        return None;
    }
    let objects = c
        .objects()
        .map(|x| {
            let out: u64 = c
                .outgoing(x)
                .iter()
                .fold(0u64, |s, a| s.wrapping_add(mix(old.arrows[a.index()])));
            let inc: u64 = c
                .incoming(x)
                .iter()
                .fold(0u64, |s, a| s.wrapping_add(mix(old.arrows[a.index()] ^ 2)));
            h2(old.objects[x.index()], h2(out, inc))
        })
        .collect();
    Some(Colours { objects, arrows })
}

fn histogram(v: &[u64]) -> Vec<(u64, usize)> {
    let mut s = v.to_vec();
    s.sort_unstable();
    let mut h: Vec<(u64, usize)> = Vec::new();
    for x in s {
        match h.last_mut() {
            Some((y, n)) if *y == x => *n += 1,
            _ => h.push((x, 1)),
        }
    }
    h
}

fn classes(c: &Colours) -> usize {
    let mut o: Vec<u64> = c.objects.clone();
    o.sort_unstable();
    o.dedup();
    let mut a: Vec<u64> = c.arrows.clone();
    a.sort_unstable();
    a.dedup();
    o.len() + a.len()
}

/// The outcome of refining two categories together.
#[derive(Debug, Clone)]
pub enum Refined {
    /// The colour histograms agree after `rounds` rounds (stable): the colours.
    Same {
        /// Colours of the first category.
        left: Colours,
        /// Colours of the second category.
        right: Colours,
        /// The number of rounds run.
        rounds: usize,
    },
    /// The histograms differ after `round` rounds (0: the initial colouring).
    Differ {
        /// The round.
        round: usize,
        /// "objects" or "arrows".
        what: &'static str,
        /// The number of colour classes of that kind in each category.
        classes: (usize, usize),
    },
}

/// Refines the colourings of `a` and `b` in lockstep (see the module doc), at most
/// `max_rounds` rounds.
///
/// Complexity: `O(rounds · composable pairs)`.
pub fn refine(a: &Category, b: &Category, max_rounds: usize) -> Refined {
    refine_within(a, b, max_rounds, &Budget::unlimited()).expect("no limit")
}

/// [`refine`] on the clock of `budget` (every round, the initial colouring and each histogram
/// count their steps on a [`Meter`]): `None` when it ran out.
pub(crate) fn refine_within(
    a: &Category,
    b: &Category,
    max_rounds: usize,
    budget: &Budget,
) -> Option<Refined> {
    let mut meter = Meter::new(budget);
    let (mut ca, mut cb) = (initial(a, &mut meter)?, initial(b, &mut meter)?);
    let mut prev = 0usize;
    let mut r = 0usize;
    loop {
        for (what, x, y) in [
            ("objects", &ca.objects, &cb.objects),
            ("arrows", &ca.arrows, &cb.arrows),
        ] {
            if meter.spend(4 * (x.len() + y.len()) as u64) {
                return None;
            }
            let (hx, hy) = (histogram(x), histogram(y));
            if hx != hy {
                return Some(Refined::Differ {
                    round: r,
                    what,
                    classes: (hx.len(), hy.len()),
                });
            }
        }
        if meter.spend(4 * (ca.objects.len() + ca.arrows.len()) as u64) {
            return None;
        }
        let k = classes(&ca);
        if (r > 0 && k == prev) || r >= max_rounds || k == a.n_objects() + a.n_arrows() {
            return Some(Refined::Same {
                left: ca,
                right: cb,
                rounds: r,
            });
        }
        prev = k;
        ca = round(a, &ca, &mut meter)?;
        cb = round(b, &cb, &mut meter)?;
        r += 1;
    }
}

/// Cheap invariants, compared in order; returns the first that differs, in words.
pub fn first_difference(a: &Category, b: &Category) -> Option<String> {
    first_difference_within(a, b, &Budget::unlimited()).expect("no limit")
}

/// [`first_difference`] on the clock of `budget` (the hom-set profiles and the arrow
/// properties count their steps on a [`Meter`]): `Err(())` when it ran out.
#[allow(clippy::result_unit_err)]
pub(crate) fn first_difference_within(
    a: &Category,
    b: &Category,
    budget: &Budget,
) -> Result<Option<String>, ()> {
    let mut meter = Meter::new(budget);
    first_difference_metered(a, b, &mut meter)
}

fn first_difference_metered(
    a: &Category,
    b: &Category,
    meter: &mut Meter<'_>,
) -> Result<Option<String>, ()> {
    if a.n_objects() != b.n_objects() {
        return Ok(Some(format!(
            "different numbers of objects: {} and {}",
            a.n_objects(),
            b.n_objects()
        )));
    }
    if a.n_arrows() != b.n_arrows() {
        return Ok(Some(format!(
            "different numbers of arrows: {} and {}",
            a.n_arrows(),
            b.n_arrows()
        )));
    }
    if a.n_composable_pairs() != b.n_composable_pairs() {
        return Ok(Some(format!(
            "different numbers of composable pairs: {} and {}",
            a.n_composable_pairs(),
            b.n_composable_pairs()
        )));
    }
    if meter.spend(2 * (a.n_arrows() + b.n_arrows()) as u64) {
        return Err(());
    }
    let profile = |c: &FiniteCategory| {
        let mut m: HashMap<(u32, u32), u64> = HashMap::new();
        for f in c.arrows() {
            *m.entry((c.dom(f).raw(), c.cod(f).raw())).or_insert(0) += 1;
        }
        let mut endo = Vec::new();
        let mut other = Vec::new();
        for (&(x, y), &k) in &m {
            if x == y {
                endo.push(k);
            } else {
                other.push(k);
            }
        }
        endo.sort_unstable();
        other.sort_unstable();
        (endo, other)
    };
    let (pa, pb) = (profile(a), profile(b));
    if pa.0 != pb.0 {
        return Ok(Some(format!(
            "different sizes of endomorphism monoids: {:?} and {:?}",
            pa.0, pb.0
        )));
    }
    if pa.1 != pb.1 {
        return Ok(Some(format!(
            "different multisets of sizes of non-empty hom-sets between distinct objects: {:?} and {:?}",
            pa.1, pb.1
        )));
    }
    let qa = arrow_props_metered(a, meter).map_err(|_| ())?;
    let qb = arrow_props_metered(b, meter).map_err(|_| ())?;
    if meter.spend(4 * (qa.len() + qb.len()) as u64) {
        return Err(());
    }
    let count = |q: &[super::props::ArrowProps], f: &dyn Fn(&super::props::ArrowProps) -> bool| {
        q.iter().filter(|p| f(p)).count()
    };
    type Test = (&'static str, fn(&super::props::ArrowProps) -> bool);
    let tests: [Test; 2] = [
        ("isomorphisms", |p| p.iso),
        ("idempotents", |p| p.idempotent),
    ];
    for (name, t) in tests {
        let (x, y) = (count(&qa, &t), count(&qb, &t));
        if x != y {
            return Ok(Some(format!("different numbers of {name}: {x} and {y}")));
        }
    }
    let mut oa: Vec<(u32, u32)> = qa.iter().filter(|p| p.endo).map(|p| p.power).collect();
    let mut ob: Vec<(u32, u32)> = qb.iter().filter(|p| p.endo).map(|p| p.power).collect();
    oa.sort_unstable();
    ob.sort_unstable();
    if oa != ob {
        return Ok(Some(
            "different multisets of (index, period) of endomorphisms (element orders)".to_string(),
        ));
    }
    Ok(None)
}

/// The colour classes as a list of arrows per class size, for messages.
pub fn class_count(c: &[u64]) -> usize {
    histogram(c).len()
}
