//! The skeleton of an explicit category: the full subcategory on one object (the smallest id)
//! per isomorphism class of objects. Any two choices of representatives give isomorphic full
//! subcategories, so the skeleton is well defined up to isomorphism; it is equivalent to the
//! category and skeletal.
//!
//! This small helper exists for the skeletal counts of the enumerator (the search module has
//! its own skeleton with equivalence witnesses); it is checked by the tests against
//! [`super::is_skeletal`].
//!
//! Complexity: `O(Σ |hom(x,y)|·|hom(y,x)|)` to find isomorphic objects, then linear in the
//! composable pairs of the subcategory.

use crate::core::explicit::FiniteCategory;
use crate::core::functor::inverse;
use crate::core::ids::ObjId;

/// The isomorphism class (smallest member) of each object.
pub fn iso_classes(c: &FiniteCategory) -> Vec<usize> {
    let k = c.n_objects();
    let mut rep: Vec<usize> = (0..k).collect();
    for x in c.objects() {
        if rep[x.index()] != x.index() {
            continue;
        }
        for f in c.outgoing(x) {
            let y = c.cod(*f);
            if y.index() > x.index() && rep[y.index()] == y.index() && inverse(c, *f).is_some() {
                rep[y.index()] = x.index();
            }
        }
    }
    rep
}

/// The skeleton: the full subcategory on the smallest object of each isomorphism class.
pub fn skeleton(c: &FiniteCategory) -> FiniteCategory {
    let rep = iso_classes(c);
    let keep: Vec<ObjId> = c
        .objects()
        .filter(|x| rep[x.index()] == x.index())
        .collect();
    let mut new_obj = vec![usize::MAX; c.n_objects()];
    for (i, x) in keep.iter().enumerate() {
        new_obj[x.index()] = i;
    }
    let arrows: Vec<usize> = c
        .arrows()
        .filter(|&a| {
            new_obj[c.dom(a).index()] != usize::MAX && new_obj[c.cod(a).index()] != usize::MAX
        })
        .map(|a| a.index())
        .collect();
    let mut new_arrow = vec![usize::MAX; c.n_arrows()];
    for (i, &a) in arrows.iter().enumerate() {
        new_arrow[a] = i;
    }
    let aid = |i: usize| crate::core::ids::ArrowId::new(i).expect("in range");
    let ends: Vec<(usize, usize)> = arrows
        .iter()
        .map(|&a| {
            (
                new_obj[c.dom(aid(a)).index()],
                new_obj[c.cod(aid(a)).index()],
            )
        })
        .collect();
    let ids: Vec<usize> = keep
        .iter()
        .map(|&x| new_arrow[c.identity(x).index()])
        .collect();
    crate::construct::from_fn(keep.len(), &ends, &ids, |g, f| {
        let h = c
            .compose(aid(arrows[g]), aid(arrows[f]))
            .expect("a valid category");
        new_arrow[h.index()]
    })
    .expect("a full subcategory is no larger than its category")
}
