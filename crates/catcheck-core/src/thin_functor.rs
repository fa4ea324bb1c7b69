//! Functors and natural transformations between thin categories.
//!
//! Between preorders a functor is a monotone map of objects (the arrow map is forced), a
//! natural transformation `F ⇒ G` exists exactly when `F x ≤ G x` for every `x` (it is unique,
//! and naturality is automatic because every square of a thin category commutes), and it is a
//! natural isomorphism exactly when also `G x ≤ F x`. Witnesses therefore consist of object maps
//! and reachability facts, which these checks look up in the bitsets.
//!
//! Monotonicity is checked on the generating relation: `≤` on the source is the
//! reflexive-transitive closure of its generating edges and `≤` on the target is reflexive and
//! transitive, so `F` is monotone exactly when `F a ≤ F b` for each generating edge `a → b`.
//! [`check_monotone_reference`] checks every pair `x ≤ y` instead, for tests.

use super::functor::{CheckStopped, Ticker};
use super::ids::ObjId;
use super::thin::Preorder;

/// A functor between thin categories: its object map.
#[derive(Debug, Clone, PartialEq, Eq, Hash)]
pub struct MonotoneMap {
    /// The image of each object.
    pub objects: Vec<ObjId>,
}

impl MonotoneMap {
    /// The identity of `p`.
    pub fn identity(p: &Preorder) -> Self {
        MonotoneMap {
            objects: p.objects().collect(),
        }
    }

    /// First `self`, then `g`; `None` if an image is out of range of `g`.
    pub fn then(&self, g: &MonotoneMap) -> Option<MonotoneMap> {
        Some(MonotoneMap {
            objects: self
                .objects
                .iter()
                .map(|x| g.objects.get(x.index()).copied())
                .collect::<Option<_>>()?,
        })
    }
}

/// One way a map fails to be a functor of thin categories, or a witness fails.
#[derive(Debug, Clone, PartialEq, Eq)]
#[non_exhaustive]
pub enum ThinViolation {
    /// The object map has the wrong length.
    WrongLength {
        /// The number of objects of the source.
        expected: usize,
        /// The length of the map.
        found: usize,
    },
    /// An image is not an object of the target.
    OutOfRange {
        /// The source object.
        object: ObjId,
        /// Its image.
        image: usize,
    },
    /// `x ≤ y` but not `F x ≤ F y`.
    NotMonotone {
        /// The source of the arrow.
        x: ObjId,
        /// The target of the arrow.
        y: ObjId,
    },
    /// No component `F x → G x` (not `F x ≤ G x`).
    NoComponent {
        /// The object.
        object: ObjId,
    },
    /// The component `F x → G x` is not invertible (not `G x ≤ F x`).
    NotInvertible {
        /// The object.
        object: ObjId,
    },
    /// A composite is not the identity on the nose.
    NotIdentity {
        /// "G∘F" or "F∘G".
        which: &'static str,
        /// The object where it differs.
        object: ObjId,
    },
}

impl ThinViolation {
    /// A short machine name.
    pub fn kind(&self) -> &'static str {
        match self {
            ThinViolation::WrongLength { .. } => "wrong_length",
            ThinViolation::OutOfRange { .. } => "object_out_of_range",
            ThinViolation::NotMonotone { .. } => "not_monotone",
            ThinViolation::NoComponent { .. } => "no_component",
            ThinViolation::NotInvertible { .. } => "not_invertible",
            ThinViolation::NotIdentity { .. } => "not_identity",
        }
    }

    /// The counterexample in words (`src` names the objects of the source).
    pub fn describe(&self, src: &Preorder, dst: &Preorder, f: &MonotoneMap) -> String {
        let so = |x: ObjId| src.object_name(x).into_owned();
        let img = |x: ObjId| {
            f.objects
                .get(x.index())
                .filter(|y| y.index() < dst.n_objects())
                .map(|&y| dst.object_name(y).into_owned())
                .unwrap_or_else(|| "?".into())
        };
        match *self {
            ThinViolation::WrongLength { expected, found } => {
                format!("the object map has {found} entries, expected {expected}")
            }
            ThinViolation::OutOfRange { object, image } => format!(
                "object {} is sent to {image}, which is not an object of the target ({} objects)",
                so(object),
                dst.n_objects()
            ),
            ThinViolation::NotMonotone { x, y } => format!(
                "arrow {} → {} is sent to {} → {}, which is not an arrow of the target",
                so(x),
                so(y),
                img(x),
                img(y)
            ),
            ThinViolation::NoComponent { object } => {
                format!(
                    "no component at {}: the first image does not reach the second",
                    so(object)
                )
            }
            ThinViolation::NotInvertible { object } => format!(
                "component at {} is not invertible: the second image does not reach the first",
                so(object)
            ),
            ThinViolation::NotIdentity { which, object } => {
                format!("{which} is not the identity at {}", so(object))
            }
        }
    }
}

/// The violation with ids (`o1`); [`ThinViolation::describe`] gives names.
impl std::fmt::Display for ThinViolation {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match *self {
            ThinViolation::WrongLength { expected, found } => {
                write!(f, "the object map has {found} entries, expected {expected}")
            }
            ThinViolation::OutOfRange { object, image } => write!(
                f,
                "object {object:?} is sent to {image}, which is not an object of the target"
            ),
            ThinViolation::NotMonotone { x, y } => write!(
                f,
                "the arrow {x:?} → {y:?} is not sent to an arrow of the target"
            ),
            ThinViolation::NoComponent { object } => write!(
                f,
                "no component at {object:?}: the first image does not reach the second"
            ),
            ThinViolation::NotInvertible { object } => write!(
                f,
                "component at {object:?} is not invertible: the second image does not reach the first"
            ),
            ThinViolation::NotIdentity { which, object } => {
                write!(f, "{which} is not the identity at {object:?}")
            }
        }
    }
}

impl std::error::Error for ThinViolation {}

fn check_shape(
    src: &Preorder,
    dst: &Preorder,
    f: &MonotoneMap,
    tick: &mut Ticker<'_>,
) -> Result<Vec<ThinViolation>, CheckStopped> {
    if f.objects.len() != src.n_objects() {
        return Ok(vec![ThinViolation::WrongLength {
            expected: src.n_objects(),
            found: f.objects.len(),
        }]);
    }
    let n = src.n_objects();
    let mut out = Vec::new();
    for x in src.objects() {
        tick.step("objects mapped", x.index(), n)?;
        if f.objects[x.index()].index() >= dst.n_objects() {
            out.push(ThinViolation::OutOfRange {
                object: x,
                image: f.objects[x.index()].index(),
            });
        }
    }
    Ok(out)
}

/// Checks that `f` is a functor `src → dst` (monotone), on the generating edges.
pub fn check_monotone(
    src: &Preorder,
    dst: &Preorder,
    f: &MonotoneMap,
    limit: usize,
) -> Vec<ThinViolation> {
    // A predicate that never says stop never stops the check.
    check_monotone_until(src, dst, f, limit, &|| false).unwrap_or_default()
}

/// [`check_monotone`] that asks `stop` every [`STOP_EVERY`](crate::axioms::STOP_EVERY) objects or generating edges looked
/// at (and at the first) and ends with [`CheckStopped`] when it says so; a check that is not
/// stopped returns what [`check_monotone`] returns.
pub fn check_monotone_until(
    src: &Preorder,
    dst: &Preorder,
    f: &MonotoneMap,
    limit: usize,
    stop: &dyn Fn() -> bool,
) -> Result<Vec<ThinViolation>, CheckStopped> {
    let mut tick = Ticker::new(stop);
    monotone(src, dst, f, limit, &mut tick)
}

fn monotone(
    src: &Preorder,
    dst: &Preorder,
    f: &MonotoneMap,
    limit: usize,
    tick: &mut Ticker<'_>,
) -> Result<Vec<ThinViolation>, CheckStopped> {
    let mut out = check_shape(src, dst, f, tick)?;
    if !out.is_empty() {
        out.truncate(limit.max(1));
        return Ok(out);
    }
    let edges = src.generating_edges();
    for (i, &(x, y)) in edges.iter().enumerate() {
        tick.step("generating arrows", i, edges.len())?;
        if !dst.le(f.objects[x.index()], f.objects[y.index()]) {
            out.push(ThinViolation::NotMonotone { x, y });
            if out.len() >= limit.max(1) {
                break;
            }
        }
    }
    Ok(out)
}

/// Checks monotonicity on every pair `x ≤ y` (quadratic; the reference for tests).
pub fn check_monotone_reference(
    src: &Preorder,
    dst: &Preorder,
    f: &MonotoneMap,
    limit: usize,
) -> Vec<ThinViolation> {
    let never = || false;
    let mut out = check_shape(src, dst, f, &mut Ticker::new(&never)).unwrap_or_default();
    if !out.is_empty() {
        out.truncate(limit.max(1));
        return out;
    }
    for x in src.objects() {
        for y in src.objects() {
            if src.le(x, y) && !dst.le(f.objects[x.index()], f.objects[y.index()]) {
                out.push(ThinViolation::NotMonotone { x, y });
                if out.len() >= limit.max(1) {
                    return out;
                }
            }
        }
    }
    out
}

/// Checks that there is a natural transformation `f ⇒ g` (and, when `require_iso`, a natural
/// isomorphism) between monotone maps `src → dst`. Both maps are checked first.
pub fn check_thin_natural(
    src: &Preorder,
    dst: &Preorder,
    f: &MonotoneMap,
    g: &MonotoneMap,
    require_iso: bool,
    limit: usize,
) -> Vec<ThinViolation> {
    // A predicate that never says stop never stops the check.
    check_thin_natural_until(src, dst, f, g, require_iso, limit, &|| false).unwrap_or_default()
}

/// [`check_thin_natural`] that asks `stop` every [`STOP_EVERY`](crate::axioms::STOP_EVERY) steps and ends with
/// [`CheckStopped`] when it says so; a check that is not stopped returns what
/// [`check_thin_natural`] returns.
pub fn check_thin_natural_until(
    src: &Preorder,
    dst: &Preorder,
    f: &MonotoneMap,
    g: &MonotoneMap,
    require_iso: bool,
    limit: usize,
    stop: &dyn Fn() -> bool,
) -> Result<Vec<ThinViolation>, CheckStopped> {
    let mut tick = Ticker::new(stop);
    for (words, m) in [("the source functor", f), ("the target functor", g)] {
        let v = monotone(src, dst, m, limit, &mut tick).map_err(|s| s.within(words))?;
        if !v.is_empty() {
            return Ok(v);
        }
    }
    let n = src.n_objects();
    let mut out = Vec::new();
    for x in src.objects() {
        tick.step("components", x.index(), n)?;
        let (fx, gx) = (f.objects[x.index()], g.objects[x.index()]);
        if !dst.le(fx, gx) {
            out.push(ThinViolation::NoComponent { object: x });
        } else if require_iso && !dst.le(gx, fx) {
            out.push(ThinViolation::NotInvertible { object: x });
        }
        if out.len() >= limit.max(1) {
            break;
        }
    }
    Ok(out)
}

/// Checks an isomorphism of thin categories: monotone `f`, `g` with `g∘f = Id`, `f∘g = Id`.
pub fn check_thin_isomorphism(
    p: &Preorder,
    q: &Preorder,
    f: &MonotoneMap,
    g: &MonotoneMap,
) -> Result<(), ThinViolation> {
    // A predicate that never says stop never stops the check.
    check_thin_isomorphism_until(p, q, f, g, &|| false).unwrap_or(Ok(()))
}

/// [`check_thin_isomorphism`] that asks `stop` every [`STOP_EVERY`](crate::axioms::STOP_EVERY) steps and ends with
/// [`CheckStopped`] (the part and how far) when it says so; a check that is not stopped returns
/// what [`check_thin_isomorphism`] returns.
pub fn check_thin_isomorphism_until(
    p: &Preorder,
    q: &Preorder,
    f: &MonotoneMap,
    g: &MonotoneMap,
    stop: &dyn Fn() -> bool,
) -> Result<Result<(), ThinViolation>, CheckStopped> {
    let mut tick = Ticker::new(stop);
    if let Err(e) = both_monotone(p, q, f, g, &mut tick)? {
        return Ok(Err(e));
    }
    let n = p.n_objects();
    for x in p.objects() {
        tick.step("objects", x.index(), n)
            .map_err(|s| s.within("G∘F"))?;
        if g.objects[f.objects[x.index()].index()] != x {
            return Ok(Err(ThinViolation::NotIdentity {
                which: "G∘F",
                object: x,
            }));
        }
    }
    let n = q.n_objects();
    for y in q.objects() {
        tick.step("objects", y.index(), n)
            .map_err(|s| s.within("F∘G"))?;
        if f.objects[g.objects[y.index()].index()] != y {
            return Ok(Err(ThinViolation::NotIdentity {
                which: "F∘G",
                object: y,
            }));
        }
    }
    Ok(Ok(()))
}

/// Checks an equivalence of thin categories: monotone `f`, `g` with `x ≅ g(f x)` for every
/// object `x` of `p` (the unit) and `f(g y) ≅ y` for every `y` of `q` (the counit).
pub fn check_thin_equivalence(
    p: &Preorder,
    q: &Preorder,
    f: &MonotoneMap,
    g: &MonotoneMap,
) -> Result<(), ThinViolation> {
    // A predicate that never says stop never stops the check.
    check_thin_equivalence_until(p, q, f, g, &|| false).unwrap_or(Ok(()))
}

/// [`check_thin_equivalence`] that asks `stop` every [`STOP_EVERY`](crate::axioms::STOP_EVERY) steps and ends with
/// [`CheckStopped`] (the part and how far) when it says so; a check that is not stopped returns
/// what [`check_thin_equivalence`] returns.
pub fn check_thin_equivalence_until(
    p: &Preorder,
    q: &Preorder,
    f: &MonotoneMap,
    g: &MonotoneMap,
    stop: &dyn Fn() -> bool,
) -> Result<Result<(), ThinViolation>, CheckStopped> {
    let mut tick = Ticker::new(stop);
    if let Err(e) = both_monotone(p, q, f, g, &mut tick)? {
        return Ok(Err(e));
    }
    let gf = f.then(g).expect("checked maps compose");
    let fg = g.then(f).expect("checked maps compose");
    let unit = check_thin_natural_until(p, p, &MonotoneMap::identity(p), &gf, true, 1, stop)
        .map_err(|s| s.within("the unit"))?;
    if let Err(e) = first(unit) {
        return Ok(Err(e));
    }
    let counit = check_thin_natural_until(q, q, &fg, &MonotoneMap::identity(q), true, 1, stop)
        .map_err(|s| s.within("the counit"))?;
    Ok(first(counit))
}

/// The first violation of `f: p → q` or of `g: q → p` being monotone (the forward functor
/// first), on `tick`'s clock.
fn both_monotone(
    p: &Preorder,
    q: &Preorder,
    f: &MonotoneMap,
    g: &MonotoneMap,
    tick: &mut Ticker<'_>,
) -> Result<Result<(), ThinViolation>, CheckStopped> {
    if let Err(e) = first(monotone(p, q, f, 1, tick).map_err(|s| s.within("the forward functor"))?)
    {
        return Ok(Err(e));
    }
    Ok(first(
        monotone(q, p, g, 1, tick).map_err(|s| s.within("the backward functor"))?,
    ))
}

fn first(v: Vec<ThinViolation>) -> Result<(), ThinViolation> {
    match v.into_iter().next() {
        Some(e) => Err(e),
        None => Ok(()),
    }
}
