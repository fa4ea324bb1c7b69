//! Functors and natural transformations between explicit categories, and the witness checks of
//! isomorphism and equivalence built from them.
//!
//! Every check here is the plain loop over the definition of docs/semantics.md section 2: a functor
//! preserves `dom`, `cod`, identities and every composite; a natural transformation has
//! components of the right type and a commuting square for every arrow; an isomorphism of
//! categories is a pair of functors composing to identities on the nose; an equivalence is a
//! pair of functors with natural isomorphisms `Id ⇒ G∘F` and `F∘G ⇒ Id`. Anything malformed in a
//! witness (a wrong length, an id out of range) is a violation, never skipped.

use super::explicit::FiniteCategory;
use super::ids::{ArrowId, ObjId};

/// A functor between explicit categories, given by its object and arrow maps.
#[derive(Debug, Clone, PartialEq, Eq, Hash)]
pub struct Functor {
    /// The image of each object of the source.
    pub objects: Vec<ObjId>,
    /// The image of each arrow of the source.
    pub arrows: Vec<ArrowId>,
}

impl Functor {
    /// The identity functor of `c`.
    pub fn identity(c: &FiniteCategory) -> Self {
        Functor {
            objects: c.objects().collect(),
            arrows: c.arrows().collect(),
        }
    }

    /// `g ∘ self` (first `self`, then `g`). Returns `None` when an image of `self` is out of the
    /// range of `g`'s maps.
    pub fn then(&self, g: &Functor) -> Option<Functor> {
        Some(Functor {
            objects: self
                .objects
                .iter()
                .map(|x| g.objects.get(x.index()).copied())
                .collect::<Option<_>>()?,
            arrows: self
                .arrows
                .iter()
                .map(|a| g.arrows.get(a.index()).copied())
                .collect::<Option<_>>()?,
        })
    }
}

/// One way a map fails to be a functor.
#[derive(Debug, Clone, PartialEq, Eq)]
#[non_exhaustive]
pub enum FunctorViolation {
    /// The object or arrow map has the wrong length.
    WrongLength {
        /// "objects" or "arrows".
        what: &'static str,
        /// The size of the source.
        expected: usize,
        /// The length of the map.
        found: usize,
    },
    /// An object image is not an object of the target.
    ObjectOutOfRange {
        /// The source object.
        object: ObjId,
        /// Its image.
        image: usize,
    },
    /// An arrow image is not an arrow of the target.
    ArrowOutOfRange {
        /// The source arrow.
        arrow: ArrowId,
        /// Its image.
        image: usize,
    },
    /// `F f` does not go from `F(dom f)` to `F(cod f)`.
    DomCod {
        /// The source arrow.
        f: ArrowId,
    },
    /// `F(1_X) != 1_{F X}`.
    Identity {
        /// The source object.
        object: ObjId,
    },
    /// `F(g∘f) != F g ∘ F f`.
    Composition {
        /// Second arrow.
        g: ArrowId,
        /// First arrow.
        f: ArrowId,
        /// `g∘f` in the source.
        gf: ArrowId,
    },
}

impl FunctorViolation {
    /// A short machine name.
    pub fn kind(&self) -> &'static str {
        match self {
            FunctorViolation::WrongLength { .. } => "wrong_length",
            FunctorViolation::ObjectOutOfRange { .. } => "object_out_of_range",
            FunctorViolation::ArrowOutOfRange { .. } => "arrow_out_of_range",
            FunctorViolation::DomCod { .. } => "dom_cod",
            FunctorViolation::Identity { .. } => "identity",
            FunctorViolation::Composition { .. } => "composition",
        }
    }

    /// The counterexample in words.
    pub fn describe(&self, src: &FiniteCategory, dst: &FiniteCategory, fun: &Functor) -> String {
        let sa = |a: ArrowId| src.arrow_name(a).into_owned();
        let so = |x: ObjId| src.object_name(x).into_owned();
        let da = |a: ArrowId| dst.arrow_name(a).into_owned();
        let dobj = |x: ObjId| dst.object_name(x).into_owned();
        match *self {
            FunctorViolation::WrongLength {
                what,
                expected,
                found,
            } => {
                format!("the {what} map has {found} entries, expected {expected}")
            }
            FunctorViolation::ObjectOutOfRange { object, image } => format!(
                "object {} is sent to {image}, which is not an object of the target ({} objects)",
                so(object),
                dst.n_objects()
            ),
            FunctorViolation::ArrowOutOfRange { arrow, image } => format!(
                "arrow {} is sent to {image}, which is not an arrow of the target ({} arrows)",
                sa(arrow),
                dst.n_arrows()
            ),
            FunctorViolation::DomCod { f } => {
                let img = fun.arrows[f.index()];
                format!(
                    "F({}) = {}: {} → {}, but F({}) = {} and F({}) = {}",
                    sa(f),
                    da(img),
                    dobj(dst.dom(img)),
                    dobj(dst.cod(img)),
                    so(src.dom(f)),
                    dobj(fun.objects[src.dom(f).index()]),
                    so(src.cod(f)),
                    dobj(fun.objects[src.cod(f).index()])
                )
            }
            FunctorViolation::Identity { object } => {
                let fx = fun.objects[object.index()];
                format!(
                    "F sends the identity {} of {} to {}, but the identity of F({}) = {} is {}",
                    sa(src.identity(object)),
                    so(object),
                    da(fun.arrows[src.identity(object).index()]),
                    so(object),
                    dobj(fx),
                    da(dst.identity(fx))
                )
            }
            FunctorViolation::Composition { g, f, gf } => {
                let (fg, ff) = (fun.arrows[g.index()], fun.arrows[f.index()]);
                let right = dst
                    .compose(fg, ff)
                    .map(da)
                    .unwrap_or_else(|| "undefined".to_string());
                format!(
                    "F({}∘{}) = F({}) = {}, but F({})∘F({}) = {}∘{} = {}",
                    sa(g),
                    sa(f),
                    sa(gf),
                    da(fun.arrows[gf.index()]),
                    sa(g),
                    sa(f),
                    da(fg),
                    da(ff),
                    right
                )
            }
        }
    }
}

/// The violation with ids (`a3`, `o1`); [`FunctorViolation::describe`] gives names.
impl std::fmt::Display for FunctorViolation {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match *self {
            FunctorViolation::WrongLength {
                what,
                expected,
                found,
            } => write!(f, "the {what} map has {found} entries, expected {expected}"),
            FunctorViolation::ObjectOutOfRange { object, image } => write!(
                f,
                "object {object:?} is sent to {image}, which is not an object of the target"
            ),
            FunctorViolation::ArrowOutOfRange { arrow, image } => write!(
                f,
                "arrow {arrow:?} is sent to {image}, which is not an arrow of the target"
            ),
            FunctorViolation::DomCod { f: a } => write!(
                f,
                "the image of arrow {a:?} does not go from the image of its domain to the image of its codomain"
            ),
            FunctorViolation::Identity { object } => write!(
                f,
                "the identity of {object:?} is not sent to the identity of its image"
            ),
            FunctorViolation::Composition { g, f: a, gf } => write!(
                f,
                "F({g:?}∘{a:?}) = F({gf:?}) differs from F({g:?})∘F({a:?})"
            ),
        }
    }
}

impl std::error::Error for FunctorViolation {}

/// Checks the functor laws of `fun: src → dst`, returning at most `limit` violations.
///
/// The categories are assumed valid (check them first); the maps are not trusted at all.
pub fn check_functor(
    src: &FiniteCategory,
    dst: &FiniteCategory,
    fun: &Functor,
    limit: usize,
) -> Vec<FunctorViolation> {
    let mut out = Vec::new();
    let limit = limit.max(1);
    if fun.objects.len() != src.n_objects() {
        out.push(FunctorViolation::WrongLength {
            what: "objects",
            expected: src.n_objects(),
            found: fun.objects.len(),
        });
    }
    if fun.arrows.len() != src.n_arrows() {
        out.push(FunctorViolation::WrongLength {
            what: "arrows",
            expected: src.n_arrows(),
            found: fun.arrows.len(),
        });
    }
    if !out.is_empty() {
        return out;
    }
    for x in src.objects() {
        let i = fun.objects[x.index()].index();
        if i >= dst.n_objects() {
            out.push(FunctorViolation::ObjectOutOfRange {
                object: x,
                image: i,
            });
        }
    }
    for a in src.arrows() {
        let i = fun.arrows[a.index()].index();
        if i >= dst.n_arrows() {
            out.push(FunctorViolation::ArrowOutOfRange { arrow: a, image: i });
        }
    }
    if !out.is_empty() {
        out.truncate(limit);
        return out;
    }
    let fo = |x: ObjId| fun.objects[x.index()];
    let fa = |a: ArrowId| fun.arrows[a.index()];
    let mut typed = true;
    for f in src.arrows() {
        let img = fa(f);
        if dst.dom(img) != fo(src.dom(f)) || dst.cod(img) != fo(src.cod(f)) {
            typed = false;
            out.push(FunctorViolation::DomCod { f });
            if out.len() >= limit {
                return out;
            }
        }
    }
    for x in src.objects() {
        if fa(src.identity(x)) != dst.identity(fo(x)) {
            out.push(FunctorViolation::Identity { object: x });
            if out.len() >= limit {
                return out;
            }
        }
    }
    if !typed {
        return out;
    }
    for g in src.arrows() {
        for (f, gf) in src.row(g) {
            let Some(gf) = gf else { continue };
            if dst.compose(fa(g), fa(f)) != Some(fa(gf)) {
                out.push(FunctorViolation::Composition { g, f, gf });
                if out.len() >= limit {
                    return out;
                }
            }
        }
    }
    out
}

/// A natural transformation, given by its components (one arrow of the target per object of
/// the source).
#[derive(Debug, Clone, PartialEq, Eq, Hash)]
pub struct NaturalTransformation {
    /// `components[X] = t_X`.
    pub components: Vec<ArrowId>,
}

/// One way a family of arrows fails to be a natural transformation (or isomorphism).
#[derive(Debug, Clone, PartialEq, Eq)]
#[non_exhaustive]
pub enum NaturalityViolation {
    /// One of the two functors is not a functor.
    Functor {
        /// "source" or "target" (the functor `F` or `G` of `t: F ⇒ G`).
        which: &'static str,
        /// What is wrong with it.
        violation: FunctorViolation,
    },
    /// The functors do not share source and target categories (their map lengths differ).
    Mismatch,
    /// Wrong number of components.
    WrongLength {
        /// The number of objects of the source.
        expected: usize,
        /// The number of components.
        found: usize,
    },
    /// A component is not an arrow of the target.
    ArrowOutOfRange {
        /// The object.
        object: ObjId,
        /// The bad index.
        image: usize,
    },
    /// `t_X` is not an arrow `F X → G X`.
    ComponentType {
        /// The object.
        object: ObjId,
    },
    /// `t_Y ∘ F f != G f ∘ t_X`.
    NotNatural {
        /// The arrow `f: X → Y` of the source.
        f: ArrowId,
    },
    /// `t_X` has no inverse.
    NotInvertible {
        /// The object.
        object: ObjId,
    },
}

impl NaturalityViolation {
    /// A short machine name.
    pub fn kind(&self) -> &'static str {
        match self {
            NaturalityViolation::Functor { .. } => "functor",
            NaturalityViolation::Mismatch => "mismatch",
            NaturalityViolation::WrongLength { .. } => "wrong_length",
            NaturalityViolation::ArrowOutOfRange { .. } => "arrow_out_of_range",
            NaturalityViolation::ComponentType { .. } => "component_type",
            NaturalityViolation::NotNatural { .. } => "not_natural",
            NaturalityViolation::NotInvertible { .. } => "not_invertible",
        }
    }

    /// The counterexample in words.
    pub fn describe(
        &self,
        src: &FiniteCategory,
        dst: &FiniteCategory,
        f: &Functor,
        g: &Functor,
        t: &NaturalTransformation,
    ) -> String {
        let sa = |a: ArrowId| src.arrow_name(a).into_owned();
        let so = |x: ObjId| src.object_name(x).into_owned();
        let da = |a: ArrowId| dst.arrow_name(a).into_owned();
        let dobj = |x: ObjId| dst.object_name(x).into_owned();
        match self {
            NaturalityViolation::Functor { which, violation } => {
                let fun = if *which == "source" { f } else { g };
                format!(
                    "the {which} functor is not a functor: {}",
                    violation.describe(src, dst, fun)
                )
            }
            NaturalityViolation::Mismatch => {
                "the two functors do not have the same source and target".to_string()
            }
            NaturalityViolation::WrongLength { expected, found } => {
                format!("{found} components given, expected {expected} (one per object)")
            }
            NaturalityViolation::ArrowOutOfRange { object, image } => format!(
                "component at {} is {image}, which is not an arrow of the target",
                so(*object)
            ),
            NaturalityViolation::ComponentType { object } => {
                let c = t.components[object.index()];
                format!(
                    "component at {} is {}: {} → {}, expected an arrow {} → {}",
                    so(*object),
                    da(c),
                    dobj(dst.dom(c)),
                    dobj(dst.cod(c)),
                    dobj(f.objects[object.index()]),
                    dobj(g.objects[object.index()])
                )
            }
            NaturalityViolation::NotNatural { f: a } => {
                let (x, y) = (src.dom(*a), src.cod(*a));
                let (tx, ty) = (t.components[x.index()], t.components[y.index()]);
                let left = dst.compose(ty, f.arrows[a.index()]);
                let right = dst.compose(g.arrows[a.index()], tx);
                let show = |v: Option<ArrowId>| v.map(da).unwrap_or_else(|| "undefined".into());
                format!(
                    "square of {}: {} → {} does not commute: t_{}∘F({}) = {}∘{} = {}, G({})∘t_{} = {}∘{} = {}",
                    sa(*a),
                    so(x),
                    so(y),
                    so(y),
                    sa(*a),
                    da(ty),
                    da(f.arrows[a.index()]),
                    show(left),
                    sa(*a),
                    so(x),
                    da(g.arrows[a.index()]),
                    da(tx),
                    show(right)
                )
            }
            NaturalityViolation::NotInvertible { object } => {
                let c = t.components[object.index()];
                format!("component at {} ({}) has no inverse", so(*object), da(c))
            }
        }
    }
}

/// The violation with ids (`a3`, `o1`); [`NaturalityViolation::describe`] gives names.
impl std::fmt::Display for NaturalityViolation {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            NaturalityViolation::Functor { which, violation } => {
                write!(f, "the {which} functor is not a functor: {violation}")
            }
            NaturalityViolation::Mismatch => {
                write!(f, "the two functors do not have the same source and target")
            }
            NaturalityViolation::WrongLength { expected, found } => write!(
                f,
                "{found} components given, expected {expected} (one per object)"
            ),
            NaturalityViolation::ArrowOutOfRange { object, image } => write!(
                f,
                "component at {object:?} is {image}, which is not an arrow of the target"
            ),
            NaturalityViolation::ComponentType { object } => write!(
                f,
                "component at {object:?} is not an arrow from the first functor's image to the second's"
            ),
            NaturalityViolation::NotNatural { f: a } => {
                write!(f, "the naturality square of {a:?} does not commute")
            }
            NaturalityViolation::NotInvertible { object } => {
                write!(f, "component at {object:?} has no inverse")
            }
        }
    }
}

impl std::error::Error for NaturalityViolation {}

/// The inverse of `a` in `c`, if it has one.
pub fn inverse(c: &FiniteCategory, a: ArrowId) -> Option<ArrowId> {
    let (x, y) = (c.dom(a), c.cod(a));
    c.hom(y, x)
        .find(|&b| c.compose(b, a) == Some(c.identity(x)) && c.compose(a, b) == Some(c.identity(y)))
}

/// Checks that `t: f ⇒ g` is a natural transformation between functors `src → dst`, and, when
/// `require_iso`, that every component is invertible. Both functors are checked first.
pub fn check_natural(
    src: &FiniteCategory,
    dst: &FiniteCategory,
    f: &Functor,
    g: &Functor,
    t: &NaturalTransformation,
    require_iso: bool,
    limit: usize,
) -> Vec<NaturalityViolation> {
    let limit = limit.max(1);
    for (which, fun) in [("source", f), ("target", g)] {
        if let Some(v) = check_functor(src, dst, fun, 1).into_iter().next() {
            return vec![NaturalityViolation::Functor {
                which,
                violation: v,
            }];
        }
    }
    if t.components.len() != src.n_objects() {
        return vec![NaturalityViolation::WrongLength {
            expected: src.n_objects(),
            found: t.components.len(),
        }];
    }
    let mut out = Vec::new();
    for x in src.objects() {
        let c = t.components[x.index()];
        if c.index() >= dst.n_arrows() {
            out.push(NaturalityViolation::ArrowOutOfRange {
                object: x,
                image: c.index(),
            });
        } else if dst.dom(c) != f.objects[x.index()] || dst.cod(c) != g.objects[x.index()] {
            out.push(NaturalityViolation::ComponentType { object: x });
        }
    }
    if !out.is_empty() {
        out.truncate(limit);
        return out;
    }
    for a in src.arrows() {
        let (x, y) = (src.dom(a), src.cod(a));
        let left = dst.compose(t.components[y.index()], f.arrows[a.index()]);
        let right = dst.compose(g.arrows[a.index()], t.components[x.index()]);
        if left.is_none() || left != right {
            out.push(NaturalityViolation::NotNatural { f: a });
            if out.len() >= limit {
                return out;
            }
        }
    }
    if require_iso {
        for x in src.objects() {
            if inverse(dst, t.components[x.index()]).is_none() {
                out.push(NaturalityViolation::NotInvertible { object: x });
                if out.len() >= limit {
                    return out;
                }
            }
        }
    }
    out
}

/// A witness that two categories are isomorphic: functors composing to identities.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct IsoWitness {
    /// `F: C → D`.
    pub forward: Functor,
    /// `G: D → C`.
    pub backward: Functor,
}

/// A witness that two categories are equivalent: `F`, `G`, `η: Id ⇒ G∘F`, `ε: F∘G ⇒ Id`.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct EquivalenceWitness {
    /// `F: C → D`.
    pub forward: Functor,
    /// `G: D → C`.
    pub backward: Functor,
    /// `η: Id_C ⇒ G∘F`, components in `C`.
    pub unit: NaturalTransformation,
    /// `ε: F∘G ⇒ Id_D`, components in `D`.
    pub counit: NaturalTransformation,
}

/// Why a witness was rejected.
#[derive(Debug, Clone, PartialEq, Eq)]
#[non_exhaustive]
pub enum WitnessError {
    /// `F` or `G` is not a functor.
    Functor {
        /// "forward" (`F`) or "backward" (`G`).
        which: &'static str,
        /// The first violation.
        violation: FunctorViolation,
        /// It, in words with the categories' names.
        description: String,
    },
    /// `G∘F` or `F∘G` is not the identity.
    NotIdentity {
        /// "G∘F" or "F∘G".
        which: &'static str,
        /// A description of the first object or arrow where it differs.
        at: String,
    },
    /// `η` or `ε` is not a natural isomorphism.
    Natural {
        /// "unit" or "counit".
        which: &'static str,
        /// The first violation.
        violation: NaturalityViolation,
        /// It, in words with the categories' names.
        description: String,
    },
}

impl std::fmt::Display for WitnessError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            WitnessError::Functor {
                which, description, ..
            } => write!(f, "the {which} functor is not a functor: {description}"),
            WitnessError::NotIdentity { which, at } => {
                write!(f, "{which} is not the identity: {at}")
            }
            WitnessError::Natural {
                which, description, ..
            } => write!(f, "the {which} is not a natural isomorphism: {description}"),
        }
    }
}

impl std::error::Error for WitnessError {
    fn source(&self) -> Option<&(dyn std::error::Error + 'static)> {
        match self {
            WitnessError::Functor { violation, .. } => Some(violation),
            WitnessError::Natural { violation, .. } => Some(violation),
            WitnessError::NotIdentity { .. } => None,
        }
    }
}

fn functor_ok(
    which: &'static str,
    src: &FiniteCategory,
    dst: &FiniteCategory,
    f: &Functor,
) -> Result<(), WitnessError> {
    match check_functor(src, dst, f, 1).into_iter().next() {
        Some(violation) => Err(WitnessError::Functor {
            which,
            description: violation.describe(src, dst, f),
            violation,
        }),
        None => Ok(()),
    }
}

fn identity_ok(which: &'static str, c: &FiniteCategory, f: &Functor) -> Result<(), WitnessError> {
    for x in c.objects() {
        if f.objects[x.index()] != x {
            return Err(WitnessError::NotIdentity {
                which,
                at: format!(
                    "object {} goes to {}",
                    c.object_name(x),
                    c.object_name(f.objects[x.index()])
                ),
            });
        }
    }
    for a in c.arrows() {
        if f.arrows[a.index()] != a {
            return Err(WitnessError::NotIdentity {
                which,
                at: format!(
                    "arrow {} goes to {}",
                    c.arrow_name(a),
                    c.arrow_name(f.arrows[a.index()])
                ),
            });
        }
    }
    Ok(())
}

/// Checks that `forward: C → D` and `backward: D → C` are functors, and returns the two round
/// trips `G∘F: C → C` and `F∘G: D → D` (what the isomorphism and equivalence checks compare with
/// the identities).
fn round_trips(
    c: &FiniteCategory,
    d: &FiniteCategory,
    forward: &Functor,
    backward: &Functor,
) -> Result<(Functor, Functor), WitnessError> {
    functor_ok("forward", c, d, forward)?;
    functor_ok("backward", d, c, backward)?;
    let gf = forward.then(backward).expect("checked functors compose");
    let fg = backward.then(forward).expect("checked functors compose");
    Ok((gf, fg))
}

/// Checks an isomorphism witness `C ≅ D`.
pub fn check_isomorphism(
    c: &FiniteCategory,
    d: &FiniteCategory,
    w: &IsoWitness,
) -> Result<(), WitnessError> {
    let (gf, fg) = round_trips(c, d, &w.forward, &w.backward)?;
    identity_ok("G∘F", c, &gf)?;
    identity_ok("F∘G", d, &fg)
}

/// Checks an equivalence witness `C ≃ D`.
pub fn check_equivalence(
    c: &FiniteCategory,
    d: &FiniteCategory,
    w: &EquivalenceWitness,
) -> Result<(), WitnessError> {
    let (gf, fg) = round_trips(c, d, &w.forward, &w.backward)?;
    let idc = Functor::identity(c);
    let idd = Functor::identity(d);
    if let Some(v) = check_natural(c, c, &idc, &gf, &w.unit, true, 1)
        .into_iter()
        .next()
    {
        return Err(WitnessError::Natural {
            which: "unit",
            description: v.describe(c, c, &idc, &gf, &w.unit),
            violation: v,
        });
    }
    if let Some(v) = check_natural(d, d, &fg, &idd, &w.counit, true, 1)
        .into_iter()
        .next()
    {
        return Err(WitnessError::Natural {
            which: "counit",
            description: v.describe(d, d, &fg, &idd, &w.counit),
            violation: v,
        });
    }
    Ok(())
}
