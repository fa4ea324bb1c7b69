//! Functors and natural transformations between explicit categories, and the witness checks of
//! isomorphism and equivalence built from them.
//!
//! Every check here is the plain loop over the definition of docs/semantics.md section 2: a functor
//! preserves `dom`, `cod`, identities and every composite; a natural transformation has
//! components of the right type and a commuting square for every arrow; an isomorphism of
//! categories is a pair of functors composing to identities on the nose; an equivalence is a
//! pair of functors with natural isomorphisms `Id ⇒ G∘F` and `F∘G ⇒ Id`. Anything malformed in a
//! witness (a wrong length, an id out of range) is a violation, never skipped.

use super::axioms::{grouped, STOP_EVERY};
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
    // A predicate that never says stop never stops the check.
    check_functor_until(src, dst, fun, limit, &|| false).unwrap_or_default()
}

/// Where a kernel check of a functor, a natural transformation or a witness stopped because
/// its predicate said so: the part being checked and how much of it was done.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct CheckStopped {
    /// The part of a witness being checked (`the forward functor`, `G∘F`, `the unit, the target
    /// functor`), or empty for a lone functor or transformation.
    pub which: String,
    /// What `done` and `total` count: `objects mapped`, `arrows mapped`, `arrows typed`,
    /// `identities`, `composable pairs` (a functor); `components typed`, `naturality squares`,
    /// `components inverted` (a natural transformation); `objects` (a round trip against the
    /// identity); `generating arrows`, `components` (thin categories).
    pub unit: &'static str,
    /// How many were checked.
    pub done: u64,
    /// How many there are in this step.
    pub total: u64,
}

impl CheckStopped {
    /// The same, inside the part `which` of a larger check.
    pub(crate) fn within(mut self, which: &str) -> Self {
        self.which = if self.which.is_empty() {
            which.to_string()
        } else {
            format!("{which}, {}", self.which)
        };
        self
    }
}

/// `the forward functor: 123,456 of 1,000,000 composable pairs`.
impl std::fmt::Display for CheckStopped {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        if !self.which.is_empty() {
            write!(f, "{}: ", self.which)?;
        }
        write!(
            f,
            "{} of {} {}",
            grouped(self.done),
            grouped(self.total),
            self.unit
        )
    }
}

/// Counts the steps of a kernel check and asks the stop predicate every [`STOP_EVERY`] of them
/// (and at the first).
pub(crate) struct Ticker<'a> {
    stop: &'a dyn Fn() -> bool,
    work: u64,
    next: u64,
}

impl<'a> Ticker<'a> {
    pub(crate) fn new(stop: &'a dyn Fn() -> bool) -> Self {
        Ticker {
            stop,
            work: 0,
            next: 0,
        }
    }

    /// One more step of `total` (`done` of them were done before it) counted in `unit`; stopped
    /// when the predicate, asked every [`STOP_EVERY`] steps, says so.
    #[inline]
    pub(crate) fn step(
        &mut self,
        unit: &'static str,
        done: usize,
        total: usize,
    ) -> Result<(), CheckStopped> {
        self.work += 1;
        if self.work > self.next {
            self.next = self.work.saturating_add(STOP_EVERY - 1);
            if (self.stop)() {
                return Err(CheckStopped {
                    which: String::new(),
                    unit,
                    done: done as u64,
                    total: total as u64,
                });
            }
        }
        Ok(())
    }
}

/// [`check_functor`] that asks `stop` every [`STOP_EVERY`] arrows, objects or composable pairs
/// looked at (and at the first) and ends with [`CheckStopped`] when it says so; a check that is
/// not stopped returns what [`check_functor`] returns.
pub fn check_functor_until(
    src: &FiniteCategory,
    dst: &FiniteCategory,
    fun: &Functor,
    limit: usize,
    stop: &dyn Fn() -> bool,
) -> Result<Vec<FunctorViolation>, CheckStopped> {
    let mut tick = Ticker::new(stop);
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
        return Ok(out);
    }
    let (n_obj, n_arr) = (src.n_objects(), src.n_arrows());
    for x in src.objects() {
        tick.step("objects mapped", x.index(), n_obj)?;
        let i = fun.objects[x.index()].index();
        if i >= dst.n_objects() {
            out.push(FunctorViolation::ObjectOutOfRange {
                object: x,
                image: i,
            });
        }
    }
    for a in src.arrows() {
        tick.step("arrows mapped", a.index(), n_arr)?;
        let i = fun.arrows[a.index()].index();
        if i >= dst.n_arrows() {
            out.push(FunctorViolation::ArrowOutOfRange { arrow: a, image: i });
        }
    }
    if !out.is_empty() {
        out.truncate(limit);
        return Ok(out);
    }
    let fo = |x: ObjId| fun.objects[x.index()];
    let fa = |a: ArrowId| fun.arrows[a.index()];
    let mut typed = true;
    for f in src.arrows() {
        tick.step("arrows typed", f.index(), n_arr)?;
        let img = fa(f);
        if dst.dom(img) != fo(src.dom(f)) || dst.cod(img) != fo(src.cod(f)) {
            typed = false;
            out.push(FunctorViolation::DomCod { f });
            if out.len() >= limit {
                return Ok(out);
            }
        }
    }
    for x in src.objects() {
        tick.step("identities", x.index(), n_obj)?;
        if fa(src.identity(x)) != dst.identity(fo(x)) {
            out.push(FunctorViolation::Identity { object: x });
            if out.len() >= limit {
                return Ok(out);
            }
        }
    }
    if !typed {
        return Ok(out);
    }
    let pairs = src.n_composable_pairs();
    let mut done = 0usize;
    for g in src.arrows() {
        for (f, gf) in src.row(g) {
            tick.step("composable pairs", done, pairs)?;
            done += 1;
            let Some(gf) = gf else { continue };
            if dst.compose(fa(g), fa(f)) != Some(fa(gf)) {
                out.push(FunctorViolation::Composition { g, f, gf });
                if out.len() >= limit {
                    return Ok(out);
                }
            }
        }
    }
    Ok(out)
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
    // A predicate that never says stop never stops the check.
    check_natural_until(src, dst, f, g, t, require_iso, limit, &|| false).unwrap_or_default()
}

/// [`check_natural`] that asks `stop` every [`STOP_EVERY`] steps (objects, arrows, composable
/// pairs of the two functors' checks, `which` `the source functor` or `the target functor`) and
/// ends with [`CheckStopped`] when it says so; a check that is not stopped returns what
/// [`check_natural`] returns.
#[allow(clippy::too_many_arguments)]
pub fn check_natural_until(
    src: &FiniteCategory,
    dst: &FiniteCategory,
    f: &Functor,
    g: &Functor,
    t: &NaturalTransformation,
    require_iso: bool,
    limit: usize,
    stop: &dyn Fn() -> bool,
) -> Result<Vec<NaturalityViolation>, CheckStopped> {
    let limit = limit.max(1);
    for (which, words, fun) in [
        ("source", "the source functor", f),
        ("target", "the target functor", g),
    ] {
        let v = check_functor_until(src, dst, fun, 1, stop).map_err(|s| s.within(words))?;
        if let Some(v) = v.into_iter().next() {
            return Ok(vec![NaturalityViolation::Functor {
                which,
                violation: v,
            }]);
        }
    }
    if t.components.len() != src.n_objects() {
        return Ok(vec![NaturalityViolation::WrongLength {
            expected: src.n_objects(),
            found: t.components.len(),
        }]);
    }
    let mut tick = Ticker::new(stop);
    let (n_obj, n_arr) = (src.n_objects(), src.n_arrows());
    let mut out = Vec::new();
    for x in src.objects() {
        tick.step("components typed", x.index(), n_obj)?;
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
        return Ok(out);
    }
    for a in src.arrows() {
        tick.step("naturality squares", a.index(), n_arr)?;
        let (x, y) = (src.dom(a), src.cod(a));
        let left = dst.compose(t.components[y.index()], f.arrows[a.index()]);
        let right = dst.compose(g.arrows[a.index()], t.components[x.index()]);
        if left.is_none() || left != right {
            out.push(NaturalityViolation::NotNatural { f: a });
            if out.len() >= limit {
                return Ok(out);
            }
        }
    }
    if require_iso {
        for x in src.objects() {
            tick.step("components inverted", x.index(), n_obj)?;
            if inverse(dst, t.components[x.index()]).is_none() {
                out.push(NaturalityViolation::NotInvertible { object: x });
                if out.len() >= limit {
                    return Ok(out);
                }
            }
        }
    }
    Ok(out)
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
    words: &'static str,
    src: &FiniteCategory,
    dst: &FiniteCategory,
    f: &Functor,
    stop: &dyn Fn() -> bool,
) -> Result<Result<(), WitnessError>, CheckStopped> {
    let v = check_functor_until(src, dst, f, 1, stop).map_err(|s| s.within(words))?;
    Ok(match v.into_iter().next() {
        Some(violation) => Err(WitnessError::Functor {
            which,
            description: violation.describe(src, dst, f),
            violation,
        }),
        None => Ok(()),
    })
}

fn identity_ok(
    which: &'static str,
    c: &FiniteCategory,
    f: &Functor,
    stop: &dyn Fn() -> bool,
) -> Result<Result<(), WitnessError>, CheckStopped> {
    let mut tick = Ticker::new(stop);
    let (n_obj, n_arr) = (c.n_objects(), c.n_arrows());
    for x in c.objects() {
        tick.step("objects", x.index(), n_obj)
            .map_err(|s| s.within(which))?;
        if f.objects[x.index()] != x {
            return Ok(Err(WitnessError::NotIdentity {
                which,
                at: format!(
                    "object {} goes to {}",
                    c.object_name(x),
                    c.object_name(f.objects[x.index()])
                ),
            }));
        }
    }
    for a in c.arrows() {
        tick.step("arrows", a.index(), n_arr)
            .map_err(|s| s.within(which))?;
        if f.arrows[a.index()] != a {
            return Ok(Err(WitnessError::NotIdentity {
                which,
                at: format!(
                    "arrow {} goes to {}",
                    c.arrow_name(a),
                    c.arrow_name(f.arrows[a.index()])
                ),
            }));
        }
    }
    Ok(Ok(()))
}

/// Checks that `forward: C → D` and `backward: D → C` are functors, and returns the two round
/// trips `G∘F: C → C` and `F∘G: D → D` (what the isomorphism and equivalence checks compare with
/// the identities).
fn round_trips(
    c: &FiniteCategory,
    d: &FiniteCategory,
    forward: &Functor,
    backward: &Functor,
    stop: &dyn Fn() -> bool,
) -> Result<Result<(Functor, Functor), WitnessError>, CheckStopped> {
    if let Err(e) = functor_ok("forward", "the forward functor", c, d, forward, stop)? {
        return Ok(Err(e));
    }
    if let Err(e) = functor_ok("backward", "the backward functor", d, c, backward, stop)? {
        return Ok(Err(e));
    }
    let gf = forward.then(backward).expect("checked functors compose");
    let fg = backward.then(forward).expect("checked functors compose");
    Ok(Ok((gf, fg)))
}

/// Checks an isomorphism witness `C ≅ D`.
pub fn check_isomorphism(
    c: &FiniteCategory,
    d: &FiniteCategory,
    w: &IsoWitness,
) -> Result<(), WitnessError> {
    // A predicate that never says stop never stops the check.
    check_isomorphism_until(c, d, w, &|| false).unwrap_or(Ok(()))
}

/// [`check_isomorphism`] that asks `stop` every [`STOP_EVERY`] steps (and at the start of each
/// part: the two functors, `G∘F`, `F∘G`) and ends with [`CheckStopped`] (the part and how far)
/// when it says so; a check that is not stopped returns what [`check_isomorphism`] returns.
pub fn check_isomorphism_until(
    c: &FiniteCategory,
    d: &FiniteCategory,
    w: &IsoWitness,
    stop: &dyn Fn() -> bool,
) -> Result<Result<(), WitnessError>, CheckStopped> {
    let (gf, fg) = match round_trips(c, d, &w.forward, &w.backward, stop)? {
        Ok(t) => t,
        Err(e) => return Ok(Err(e)),
    };
    if let Err(e) = identity_ok("G∘F", c, &gf, stop)? {
        return Ok(Err(e));
    }
    identity_ok("F∘G", d, &fg, stop)
}

/// Checks an equivalence witness `C ≃ D`.
pub fn check_equivalence(
    c: &FiniteCategory,
    d: &FiniteCategory,
    w: &EquivalenceWitness,
) -> Result<(), WitnessError> {
    // A predicate that never says stop never stops the check.
    check_equivalence_until(c, d, w, &|| false).unwrap_or(Ok(()))
}

/// [`check_equivalence`] that asks `stop` every [`STOP_EVERY`] steps (and at the start of each
/// part: the two functors, the unit, the counit) and ends with [`CheckStopped`] (the part and
/// how far) when it says so; a check that is not stopped returns what [`check_equivalence`]
/// returns.
pub fn check_equivalence_until(
    c: &FiniteCategory,
    d: &FiniteCategory,
    w: &EquivalenceWitness,
    stop: &dyn Fn() -> bool,
) -> Result<Result<(), WitnessError>, CheckStopped> {
    let (gf, fg) = match round_trips(c, d, &w.forward, &w.backward, stop)? {
        Ok(t) => t,
        Err(e) => return Ok(Err(e)),
    };
    let idc = Functor::identity(c);
    let idd = Functor::identity(d);
    let unit = check_natural_until(c, c, &idc, &gf, &w.unit, true, 1, stop)
        .map_err(|s| s.within("the unit"))?;
    if let Some(v) = unit.into_iter().next() {
        return Ok(Err(WitnessError::Natural {
            which: "unit",
            description: v.describe(c, c, &idc, &gf, &w.unit),
            violation: v,
        }));
    }
    let counit = check_natural_until(d, d, &fg, &idd, &w.counit, true, 1, stop)
        .map_err(|s| s.within("the counit"))?;
    if let Some(v) = counit.into_iter().next() {
        return Ok(Err(WitnessError::Natural {
            which: "counit",
            description: v.describe(d, d, &fg, &idd, &w.counit),
            violation: v,
        }));
    }
    Ok(Ok(()))
}
