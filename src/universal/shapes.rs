//! The shapes `J` of the named limits and the diagrams `J → C` they pick: two objects
//! (products and coproducts), no object (terminal and initial objects), two parallel arrows
//! (equalizers and coequalizers), a cospan `left → base ← right` (pullbacks) and a span
//! `left ← base → right` (pushouts). Each shape is an explicit category checked by the kernel;
//! its object names are the keys of the legs in the output.

use crate::core::functor::Functor;
use crate::core::{ArrowId, Category, FiniteCategory, ObjId};

use super::Rejected;

fn o(i: usize) -> ObjId {
    ObjId::from_u32(i as u32)
}

/// A category on `objects` whose arrows are the identities (named `1_X`) and `arrows`
/// (`(name, dom, cod)`, no two composable), checked by the kernel.
fn shape(objects: &[&str], arrows: &[(&str, usize, usize)]) -> Result<Category, Rejected> {
    let n = objects.len();
    let mut dom: Vec<ObjId> = (0..n).map(o).collect();
    let mut cod = dom.clone();
    let mut names: Vec<String> = objects.iter().map(|x| format!("1_{x}")).collect();
    for &(name, d, c) in arrows {
        dom.push(o(d));
        cod.push(o(c));
        names.push(name.to_string());
    }
    let ids = (0..n).map(|i| ArrowId::from_u32(i as u32)).collect();
    let err = |e: String| Rejected(format!("internal error: a diagram shape: {e}"));
    let mut t = FiniteCategory::new(n, dom, cod, ids).map_err(|e| err(e.to_string()))?;
    t.fill_identity_composites();
    t.set_names(
        Some(objects.iter().map(|s| s.to_string()).collect()),
        Some(names),
    )
    .map_err(|e| err(e.to_string()))?;
    Category::new(t).map_err(|e| err(e.to_string()))
}

/// The diagram with the given object images and images of the non-identity arrows of `j`
/// (identities go to identities).
fn diagram(j: &Category, c: &FiniteCategory, objects: &[ObjId], arrows: &[ArrowId]) -> Functor {
    let mut map: Vec<ArrowId> = objects.iter().map(|&x| c.identity(x)).collect();
    map.extend_from_slice(arrows);
    debug_assert_eq!(map.len(), j.n_arrows());
    Functor {
        objects: objects.to_vec(),
        arrows: map,
    }
}

/// The empty diagram (its limit is a terminal object, its colimit an initial one).
pub fn empty(c: &FiniteCategory) -> Result<(Category, Functor), Rejected> {
    let j = shape(&[], &[])?;
    let d = diagram(&j, c, &[], &[]);
    Ok((j, d))
}

/// The objects `a` and `b` (their limit is a product, their colimit a coproduct); the shape's
/// objects are `left` and `right`.
pub fn pair(c: &FiniteCategory, a: ObjId, b: ObjId) -> Result<(Category, Functor), Rejected> {
    let j = shape(&["left", "right"], &[])?;
    let d = diagram(&j, c, &[a, b], &[]);
    Ok((j, d))
}

fn ends(c: &FiniteCategory, f: ArrowId) -> String {
    format!(
        "{}: {} → {}",
        c.arrow_name(f),
        c.object_name(c.dom(f)),
        c.object_name(c.cod(f))
    )
}

/// Two parallel arrows `f, g: a → b` (an equalizer, or a coequalizer); the shape's objects are
/// `source` and `target`, its arrows `first` and `second`.
pub fn parallel(
    c: &FiniteCategory,
    f: ArrowId,
    g: ArrowId,
) -> Result<(Category, Functor), Rejected> {
    if c.dom(f) != c.dom(g) || c.cod(f) != c.cod(g) {
        return Err(Rejected(format!(
            "the arrows are not parallel: {} and {}",
            ends(c, f),
            ends(c, g)
        )));
    }
    let j = shape(&["source", "target"], &[("first", 0, 1), ("second", 0, 1)])?;
    let d = diagram(&j, c, &[c.dom(f), c.cod(f)], &[f, g]);
    Ok((j, d))
}

/// A cospan `f: a → x ← b: g` (a pullback); the shape's objects are `left`, `right` and
/// `base`.
pub fn cospan(c: &FiniteCategory, f: ArrowId, g: ArrowId) -> Result<(Category, Functor), Rejected> {
    if c.cod(f) != c.cod(g) {
        return Err(Rejected(format!(
            "a pullback needs two arrows into one object: {} and {}",
            ends(c, f),
            ends(c, g)
        )));
    }
    let j = shape(
        &["left", "right", "base"],
        &[("left_arrow", 0, 2), ("right_arrow", 1, 2)],
    )?;
    let d = diagram(&j, c, &[c.dom(f), c.dom(g), c.cod(f)], &[f, g]);
    Ok((j, d))
}

/// A span `a ← x → b` of `f: x → a`, `g: x → b` (a pushout); the shape's objects are `left`,
/// `right` and `base`.
pub fn span(c: &FiniteCategory, f: ArrowId, g: ArrowId) -> Result<(Category, Functor), Rejected> {
    if c.dom(f) != c.dom(g) {
        return Err(Rejected(format!(
            "a pushout needs two arrows out of one object: {} and {}",
            ends(c, f),
            ends(c, g)
        )));
    }
    let j = shape(
        &["left", "right", "base"],
        &[("left_arrow", 2, 0), ("right_arrow", 2, 1)],
    )?;
    let d = diagram(&j, c, &[c.cod(f), c.cod(g), c.dom(f)], &[f, g]);
    Ok((j, d))
}
