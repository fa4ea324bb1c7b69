//! Universal properties: cones and limits, cocones and colimits, on explicit and thin
//! categories, and Galois connections (adjunctions between preorders). docs/semantics.md
//! section 2, "Limits, colimits and adjoints".
//!
//! A diagram is a functor `D: J → C`. A *cone* over `D` is an apex `X` of `C` with one leg
//! `l_j: X → D j` per object `j` of `J` such that `D u ∘ l_j = l_k` for every arrow `u: j → k`
//! of `J`. It is a *limit* when every cone `(Y, m)` over `D` factors through it by exactly one
//! arrow `h: Y → X` (`l_j ∘ h = m_j` for every `j`). Cocones and colimits are the same in the
//! opposite category: legs `D j → X`, `l_k ∘ D u = l_j`, factorizations `h: X → Y` with
//! `h ∘ l_j = m_j`.
//!
//! The checks here are written once, for cones, over a view of the categories that reads every
//! arrow backwards when [`Side::Colimit`] is asked for ([`View`]: `dom` and `cod` swapped,
//! `g∘f` read as `f∘g`). The limit check is brute force on purpose: for every object `Y` of `C`
//! it lists every cone with apex `Y` (backtracking over the objects of `J`, a leg at a time,
//! each arrow of `J` checked as soon as both its ends have legs) and counts the arrows through
//! which it factors. No search, no cleverness: the search for a limit is in the library, and
//! this is the check its answer must pass.
//!
//! On a thin category (a preorder) every diagram commutes and a cone is a lower bound of the
//! image objects; a limit is a greatest lower bound. [`check_thin_limit`] decides that on the
//! component bitsets ([`Preorder::reachable_components`]), never building a table of arrows.
//! [`check_galois`] checks a Galois connection `f ⊣ g` between preorders, and
//! [`check_adjunction`] an adjunction between explicit categories given with its unit and counit
//! (naturality by the kernel's `check_natural`, then the two triangle identities).

use super::explicit::FiniteCategory;
use super::functor::{check_functor, Functor, FunctorViolation};
use super::ids::{ArrowId, ObjId};
use super::thin::Preorder;
use super::thin_functor::{check_monotone, MonotoneMap, ThinViolation};

/// Which universal property: a limit (cones, legs out of the apex) or a colimit (cocones,
/// legs into the apex).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Side {
    /// Cones and limits.
    Limit,
    /// Cocones and colimits.
    Colimit,
}

impl Side {
    /// "cone" or "cocone".
    pub fn cone_word(self) -> &'static str {
        match self {
            Side::Limit => "cone",
            Side::Colimit => "cocone",
        }
    }

    /// "limit" or "colimit".
    pub fn word(self) -> &'static str {
        match self {
            Side::Limit => "limit",
            Side::Colimit => "colimit",
        }
    }
}

/// A cone (or cocone) over a diagram `D: J → C`: an apex and one leg per object of `J`.
#[derive(Debug, Clone, PartialEq, Eq, Hash)]
pub struct Cone {
    /// The apex, an object of `C`.
    pub apex: ObjId,
    /// `legs[j]`: the leg at object `j` of `J` (`apex → D j` for a cone, `D j → apex` for a
    /// cocone).
    pub legs: Vec<ArrowId>,
}

/// A category read forwards or backwards: the opposite category without building it.
#[derive(Clone, Copy)]
pub struct View<'a> {
    /// The category.
    pub c: &'a FiniteCategory,
    /// Whether arrows are read backwards.
    pub op: bool,
}

impl View<'_> {
    /// The domain of `a` in the view.
    pub fn dom(&self, a: ArrowId) -> ObjId {
        if self.op {
            self.c.cod(a)
        } else {
            self.c.dom(a)
        }
    }

    /// The codomain of `a` in the view.
    pub fn cod(&self, a: ArrowId) -> ObjId {
        if self.op {
            self.c.dom(a)
        } else {
            self.c.cod(a)
        }
    }

    /// `g∘f` in the view (`f` first).
    pub fn compose(&self, g: ArrowId, f: ArrowId) -> Option<ArrowId> {
        if self.op {
            self.c.compose(f, g)
        } else {
            self.c.compose(g, f)
        }
    }

    /// The arrows `x → y` of the view.
    pub fn hom(&self, x: ObjId, y: ObjId) -> Vec<ArrowId> {
        if self.op {
            self.c.hom(y, x).collect()
        } else {
            self.c.hom(x, y).collect()
        }
    }
}

fn views<'a>(j: &'a FiniteCategory, c: &'a FiniteCategory, side: Side) -> (View<'a>, View<'a>) {
    let op = side == Side::Colimit;
    (View { c: j, op }, View { c, op })
}

/// One way a cone is not a cone, or not a limit.
#[derive(Debug, Clone, PartialEq, Eq)]
#[non_exhaustive]
pub enum ConeViolation {
    /// The diagram is not a functor `J → C`.
    Diagram(FunctorViolation),
    /// The apex is not an object of `C`.
    ApexOutOfRange {
        /// The bad index.
        apex: usize,
    },
    /// Not one leg per object of `J`.
    WrongLength {
        /// The number of objects of `J`.
        expected: usize,
        /// The number of legs.
        found: usize,
    },
    /// A leg is not an arrow of `C`.
    LegOutOfRange {
        /// The object of `J`.
        j: ObjId,
        /// The bad index.
        leg: usize,
    },
    /// The leg at `j` does not go from the apex to `D j` (into the apex from `D j`, for a
    /// cocone).
    LegType {
        /// The object of `J`.
        j: ObjId,
    },
    /// The triangle of the arrow `u: j → k` of `J` does not commute: `D u ∘ l_j != l_k`
    /// (`l_k ∘ D u != l_j` for a cocone).
    NotCommuting {
        /// The arrow of `J`.
        u: ArrowId,
    },
    /// A cone over the diagram factors through the candidate by `factorizations` arrows, not
    /// exactly one.
    NotUniversal {
        /// The cone that does not factor uniquely.
        other: Cone,
        /// How many arrows it factors through (0, or 2 and more).
        factorizations: usize,
    },
    /// The caller's stop predicate ended the check.
    Stopped {
        /// The cones checked before it stopped.
        cones: u64,
    },
}

impl ConeViolation {
    /// A short machine name.
    pub fn kind(&self) -> &'static str {
        match self {
            ConeViolation::Diagram(_) => "diagram",
            ConeViolation::ApexOutOfRange { .. } => "apex_out_of_range",
            ConeViolation::WrongLength { .. } => "wrong_length",
            ConeViolation::LegOutOfRange { .. } => "leg_out_of_range",
            ConeViolation::LegType { .. } => "leg_type",
            ConeViolation::NotCommuting { .. } => "not_commuting",
            ConeViolation::NotUniversal { .. } => "not_universal",
            ConeViolation::Stopped { .. } => "stopped",
        }
    }

    /// The violation in words, by the names of `J` and `C` (`cone` is the candidate checked).
    pub fn describe(
        &self,
        j: &FiniteCategory,
        c: &FiniteCategory,
        d: &Functor,
        side: Side,
        cone: &Cone,
    ) -> String {
        let word = side.cone_word();
        let leg = |x: ObjId| {
            cone.legs
                .get(x.index())
                .filter(|a| a.index() < c.n_arrows())
                .map(|&a| c.arrow_name(a).into_owned())
                .unwrap_or_else(|| "?".into())
        };
        match self {
            ConeViolation::Diagram(v) => {
                format!("the diagram is not a functor: {}", v.describe(j, c, d))
            }
            ConeViolation::ApexOutOfRange { apex } => format!(
                "the apex {apex} is not an object of the category ({} objects)",
                c.n_objects()
            ),
            ConeViolation::WrongLength { expected, found } => format!(
                "{found} legs given, expected {expected} (one per object of the diagram's shape)"
            ),
            ConeViolation::LegOutOfRange { j: x, leg } => format!(
                "the leg at {} is {leg}, which is not an arrow of the category",
                j.object_name(*x)
            ),
            ConeViolation::LegType { j: x } => {
                let a = cone.legs[x.index()];
                let (from, to) = match side {
                    Side::Limit => (cone.apex, d.objects[x.index()]),
                    Side::Colimit => (d.objects[x.index()], cone.apex),
                };
                format!(
                    "the leg at {} is {}: {} → {}, expected an arrow {} → {}",
                    j.object_name(*x),
                    c.arrow_name(a),
                    c.object_name(c.dom(a)),
                    c.object_name(c.cod(a)),
                    c.object_name(from),
                    c.object_name(to)
                )
            }
            ConeViolation::NotCommuting { u } => {
                let (a, b) = (j.dom(*u), j.cod(*u));
                let du = c.arrow_name(d.arrows[u.index()]).into_owned();
                match side {
                    Side::Limit => format!(
                        "the {word} does not commute at {}: {} → {}: {} ∘ {} is not {}",
                        j.arrow_name(*u),
                        j.object_name(a),
                        j.object_name(b),
                        du,
                        leg(a),
                        leg(b)
                    ),
                    Side::Colimit => format!(
                        "the {word} does not commute at {}: {} → {}: {} ∘ {} is not {}",
                        j.arrow_name(*u),
                        j.object_name(a),
                        j.object_name(b),
                        leg(b),
                        du,
                        leg(a)
                    ),
                }
            }
            ConeViolation::NotUniversal {
                other,
                factorizations,
            } => format!(
                "the {word} {} factors through {} by {factorizations} arrows, not exactly one",
                show_cone(j, c, other),
                show_cone(j, c, cone)
            ),
            ConeViolation::Stopped { cones } => {
                format!("stopped after checking {cones} {word}s")
            }
        }
    }
}

/// A cone by names: `X (j: leg, k: leg)`.
pub fn show_cone(j: &FiniteCategory, c: &FiniteCategory, cone: &Cone) -> String {
    let legs: Vec<String> = cone
        .legs
        .iter()
        .enumerate()
        .map(|(x, &a)| {
            let name = if a.index() < c.n_arrows() {
                c.arrow_name(a).into_owned()
            } else {
                "?".into()
            };
            format!("{}: {name}", j.object_name(ObjId::from_u32(x as u32)))
        })
        .collect();
    let apex = if cone.apex.index() < c.n_objects() {
        c.object_name(cone.apex).into_owned()
    } else {
        "?".into()
    };
    format!("{apex} ({})", legs.join(", "))
}

/// Checks that `cone` is a cone (or, for [`Side::Colimit`], a cocone) over the diagram
/// `d: j → c`. The categories are assumed checked; the diagram is checked as a functor first,
/// and nothing of the cone is trusted. Returns the first violation.
pub fn check_cone(
    j: &FiniteCategory,
    c: &FiniteCategory,
    d: &Functor,
    side: Side,
    cone: &Cone,
) -> Result<(), ConeViolation> {
    if let Some(v) = check_functor(j, c, d, 1).into_iter().next() {
        return Err(ConeViolation::Diagram(v));
    }
    if cone.apex.index() >= c.n_objects() {
        return Err(ConeViolation::ApexOutOfRange {
            apex: cone.apex.index(),
        });
    }
    if cone.legs.len() != j.n_objects() {
        return Err(ConeViolation::WrongLength {
            expected: j.n_objects(),
            found: cone.legs.len(),
        });
    }
    let (vj, vc) = views(j, c, side);
    for x in j.objects() {
        let a = cone.legs[x.index()];
        if a.index() >= c.n_arrows() {
            return Err(ConeViolation::LegOutOfRange {
                j: x,
                leg: a.index(),
            });
        }
        if vc.dom(a) != cone.apex || vc.cod(a) != d.objects[x.index()] {
            return Err(ConeViolation::LegType { j: x });
        }
    }
    for u in j.arrows() {
        let (a, b) = (vj.dom(u), vj.cod(u));
        let du = d.arrows[u.index()];
        if vc.compose(du, cone.legs[a.index()]) != Some(cone.legs[b.index()]) {
            // Named in J's own direction (u: dom → cod), as the file gives it.
            return Err(ConeViolation::NotCommuting { u });
        }
    }
    Ok(())
}

/// The number of arrows `h` through which `other` factors through `cone`: `h: other.apex →
/// cone.apex` with `l_j ∘ h = m_j` for every `j` (`h: cone.apex → other.apex` with
/// `h ∘ l_j = m_j` for cocones). Both are assumed to be cones over the same diagram.
pub fn factorizations(c: &FiniteCategory, side: Side, cone: &Cone, other: &Cone) -> usize {
    let vc = View {
        c,
        op: side == Side::Colimit,
    };
    vc.hom(other.apex, cone.apex)
        .into_iter()
        .filter(|&h| {
            cone.legs
                .iter()
                .zip(&other.legs)
                .all(|(&l, &m)| vc.compose(l, h) == Some(m))
        })
        .count()
}

/// Calls `each` with every cone (cocone) over `d: j → c` whose apex is `x`, in a fixed order
/// (legs chosen for the objects of `J` in id order, each among `hom(x, D j)` in id order),
/// until it returns `false`. Returns whether the listing went to its end. `d` must be a functor
/// (see [`check_cone`]). Plain backtracking: each arrow of `J` is checked once both its ends
/// have legs.
pub fn for_each_cone(
    j: &FiniteCategory,
    c: &FiniteCategory,
    d: &Functor,
    side: Side,
    x: ObjId,
    each: &mut dyn FnMut(&Cone) -> bool,
) -> bool {
    let (vj, vc) = views(j, c, side);
    let n = j.n_objects();
    let choices: Vec<Vec<ArrowId>> = j
        .objects()
        .map(|o| vc.hom(x, d.objects[o.index()]))
        .collect();
    // The arrows of J to check once object `k` has its leg: those whose later end is `k`.
    let mut due: Vec<Vec<ArrowId>> = vec![Vec::new(); n];
    for u in j.arrows() {
        let k = vj.dom(u).index().max(vj.cod(u).index());
        due[k].push(u);
    }
    let mut cone = Cone {
        apex: x,
        legs: vec![ArrowId::default(); n],
    };
    /// What the backtracking reads: the leg choices, the arrows due at each object, the views.
    struct Listing<'a> {
        choices: Vec<Vec<ArrowId>>,
        due: Vec<Vec<ArrowId>>,
        vj: View<'a>,
        vc: View<'a>,
        d: &'a Functor,
    }
    fn go(k: usize, l: &Listing<'_>, cone: &mut Cone, each: &mut dyn FnMut(&Cone) -> bool) -> bool {
        if k == l.choices.len() {
            return each(cone);
        }
        for &a in &l.choices[k] {
            cone.legs[k] = a;
            let fits = l.due[k].iter().all(|&u| {
                let (s, t) = (l.vj.dom(u), l.vj.cod(u));
                l.vc.compose(l.d.arrows[u.index()], cone.legs[s.index()])
                    == Some(cone.legs[t.index()])
            });
            if fits && !go(k + 1, l, cone, each) {
                return false;
            }
        }
        true
    }
    let listing = Listing {
        choices,
        due,
        vj,
        vc,
        d,
    };
    go(0, &listing, &mut cone, each)
}

/// Checks that `cone` is a limit (for [`Side::Colimit`], a colimit) of `d: j → c`: a cone, and
/// every cone over `d` with any apex factors through it by exactly one arrow. Brute force over
/// every object of `c` and every cone with that apex; `stop` is called before each cone
/// is checked and ends the check with [`ConeViolation::Stopped`] when it says so.
pub fn check_limit(
    j: &FiniteCategory,
    c: &FiniteCategory,
    d: &Functor,
    side: Side,
    cone: &Cone,
    stop: &mut dyn FnMut() -> bool,
) -> Result<(), ConeViolation> {
    check_cone(j, c, d, side, cone)?;
    let mut found: Result<(), ConeViolation> = Ok(());
    let mut cones = 0u64;
    for x in c.objects() {
        let complete = for_each_cone(j, c, d, side, x, &mut |other| {
            if stop() {
                found = Err(ConeViolation::Stopped { cones });
                return false;
            }
            cones += 1;
            let n = factorizations(c, side, cone, other);
            if n != 1 {
                found = Err(ConeViolation::NotUniversal {
                    other: other.clone(),
                    factorizations: n,
                });
                return false;
            }
            true
        });
        if !complete {
            break;
        }
    }
    found
}

/// One way an object is not the greatest lower bound (least upper bound) of objects of a
/// preorder.
#[derive(Debug, Clone, PartialEq, Eq)]
#[non_exhaustive]
pub enum ThinLimitViolation {
    /// An object is out of range.
    OutOfRange {
        /// The bad index.
        object: usize,
    },
    /// The apex is not below (above, for a colimit) the image object `object`.
    NotABound {
        /// The image object it is not below (above).
        object: ObjId,
    },
    /// `bound` is a lower (upper) bound of the image objects that is not below (above) the
    /// apex.
    NotGreatest {
        /// The bound.
        bound: ObjId,
    },
}

impl ThinLimitViolation {
    /// A short machine name.
    pub fn kind(&self) -> &'static str {
        match self {
            ThinLimitViolation::OutOfRange { .. } => "object_out_of_range",
            ThinLimitViolation::NotABound { .. } => "not_a_bound",
            ThinLimitViolation::NotGreatest { .. } => "not_greatest",
        }
    }

    /// The violation in words.
    pub fn describe(&self, p: &Preorder, side: Side, apex: ObjId) -> String {
        let name = |x: ObjId| p.object_name(x).into_owned();
        let (rel, bound) = match side {
            Side::Limit => ("≤", "lower"),
            Side::Colimit => ("≥", "upper"),
        };
        match self {
            ThinLimitViolation::OutOfRange { object } => {
                format!("object {object} out of range ({} objects)", p.n_objects())
            }
            ThinLimitViolation::NotABound { object } => {
                format!("{} {rel} {} does not hold", name(apex), name(*object))
            }
            ThinLimitViolation::NotGreatest { bound: b } => format!(
                "{} is a {bound} bound but {} {rel} {} does not hold",
                name(*b),
                name(*b),
                name(apex)
            ),
        }
    }
}

/// The components that are lower (upper) bounds of the components `targets`, as one bit per
/// component: for a colimit the intersection of the rows of `targets`; for a limit the
/// components `c` whose row holds every target.
pub fn thin_bounds(p: &Preorder, targets: &[usize], side: Side) -> bitvec::vec::BitVec {
    let k = p.n_components();
    match side {
        Side::Colimit => {
            let mut b = bitvec::bitvec![1; k];
            for &t in targets {
                b &= p.reachable_components(t);
            }
            b
        }
        Side::Limit => (0..k)
            .map(|c| {
                let row = p.reachable_components(c);
                targets.iter().all(|&t| row[t])
            })
            .collect(),
    }
}

/// Checks that `apex` is a greatest lower bound ([`Side::Limit`]) or least upper bound
/// ([`Side::Colimit`]) of `objects` in `p`, the limit (colimit) of any diagram in `p` whose
/// image objects are `objects` (every diagram in a thin category commutes). Works on the
/// components' bitsets: the bounds are one bitset, and each must reach (be reached by) the
/// apex's component.
pub fn check_thin_limit(
    p: &Preorder,
    objects: &[ObjId],
    apex: ObjId,
    side: Side,
) -> Result<(), ThinLimitViolation> {
    for &x in objects.iter().chain([&apex]) {
        if x.index() >= p.n_objects() {
            return Err(ThinLimitViolation::OutOfRange { object: x.index() });
        }
    }
    let below = |x: ObjId, y: ObjId| match side {
        Side::Limit => p.le(x, y),
        Side::Colimit => p.le(y, x),
    };
    for &x in objects {
        if !below(apex, x) {
            return Err(ThinLimitViolation::NotABound { object: x });
        }
    }
    let targets: Vec<usize> = objects.iter().map(|&x| p.component(x)).collect();
    let a = p.component(apex);
    for b in thin_bounds(p, &targets, side).iter_ones() {
        let ok = match side {
            Side::Limit => p.component_le(b, a),
            Side::Colimit => p.component_le(a, b),
        };
        if !ok {
            return Err(ThinLimitViolation::NotGreatest {
                bound: p.members(b)[0],
            });
        }
    }
    Ok(())
}

/// One way a pair of monotone maps is not a Galois connection `f ⊣ g`.
#[derive(Debug, Clone, PartialEq, Eq)]
#[non_exhaustive]
pub enum GaloisViolation {
    /// `f` (`which = "f"`, `P → Q`) or `g` (`"g"`, `Q → P`) is not monotone.
    Monotone {
        /// "f" or "g".
        which: &'static str,
        /// What is wrong with it.
        violation: ThinViolation,
    },
    /// `p ≤ g(f p)` does not hold (no unit component at `p`).
    Unit {
        /// The object of `P`.
        p: ObjId,
    },
    /// `f(g q) ≤ q` does not hold (no counit component at `q`).
    Counit {
        /// The object of `Q`.
        q: ObjId,
    },
}

impl GaloisViolation {
    /// A short machine name.
    pub fn kind(&self) -> &'static str {
        match self {
            GaloisViolation::Monotone { .. } => "not_monotone",
            GaloisViolation::Unit { .. } => "unit",
            GaloisViolation::Counit { .. } => "counit",
        }
    }

    /// The violation in words.
    pub fn describe(&self, p: &Preorder, q: &Preorder, f: &MonotoneMap, g: &MonotoneMap) -> String {
        match self {
            GaloisViolation::Monotone { which, violation } => {
                let text = if *which == "f" {
                    violation.describe(p, q, f)
                } else {
                    violation.describe(q, p, g)
                };
                format!("{which} is not monotone: {text}")
            }
            GaloisViolation::Unit { p: x } => {
                let fx = f.objects[x.index()];
                let gfx = g.objects[fx.index()];
                format!(
                    "{} ≤ g(f({})) = g({}) = {} does not hold",
                    p.object_name(*x),
                    p.object_name(*x),
                    q.object_name(fx),
                    p.object_name(gfx)
                )
            }
            GaloisViolation::Counit { q: y } => {
                let gy = g.objects[y.index()];
                let fgy = f.objects[gy.index()];
                format!(
                    "f(g({})) = f({}) = {} ≤ {} does not hold",
                    q.object_name(*y),
                    p.object_name(gy),
                    q.object_name(fgy),
                    q.object_name(*y)
                )
            }
        }
    }
}

/// Checks that `f: P → Q` is left adjoint to `g: Q → P` between preorders (a Galois
/// connection): both monotone, `p ≤ g(f p)` for every `p` (the unit) and `f(g q) ≤ q` for every
/// `q` (the counit). For preorders this is the same as `f p ≤ q ⟺ p ≤ g q` for all `p`, `q`:
/// from the unit and counit, `f p ≤ q` gives `p ≤ g f p ≤ g q` and `p ≤ g q` gives
/// `f p ≤ f g q ≤ q` (by monotonicity); conversely `f p ≤ f p` gives `p ≤ g f p` and
/// `g q ≤ g q` gives `f g q ≤ q`. The triangle identities hold automatically in a thin category.
pub fn check_galois(
    p: &Preorder,
    q: &Preorder,
    f: &MonotoneMap,
    g: &MonotoneMap,
) -> Result<(), GaloisViolation> {
    if let Some(v) = check_monotone(p, q, f, 1).into_iter().next() {
        return Err(GaloisViolation::Monotone {
            which: "f",
            violation: v,
        });
    }
    if let Some(v) = check_monotone(q, p, g, 1).into_iter().next() {
        return Err(GaloisViolation::Monotone {
            which: "g",
            violation: v,
        });
    }
    for x in p.objects() {
        if !p.le(x, g.objects[f.objects[x.index()].index()]) {
            return Err(GaloisViolation::Unit { p: x });
        }
    }
    for y in q.objects() {
        if !q.le(f.objects[g.objects[y.index()].index()], y) {
            return Err(GaloisViolation::Counit { q: y });
        }
    }
    Ok(())
}

/// One way a quadruple `(F, G, η, ε)` is not an adjunction `F ⊣ G` between explicit categories.
#[derive(Debug, Clone, PartialEq, Eq)]
#[non_exhaustive]
pub enum AdjunctionViolation {
    /// `F: C → D` or `G: D → C` is not a functor.
    Functor {
        /// "F" or "G".
        which: &'static str,
        /// What is wrong with it.
        violation: FunctorViolation,
    },
    /// The unit `η: Id_C ⇒ G∘F` or the counit `ε: F∘G ⇒ Id_D` is not natural (or malformed).
    Natural {
        /// "unit" or "counit".
        which: &'static str,
        /// What is wrong with it.
        violation: super::functor::NaturalityViolation,
    },
    /// `ε_{F x} ∘ F(η_x) != 1_{F x}` at the object `x` of `C`.
    LeftTriangle {
        /// The object of `C`.
        object: ObjId,
    },
    /// `G(ε_y) ∘ η_{G y} != 1_{G y}` at the object `y` of `D`.
    RightTriangle {
        /// The object of `D`.
        object: ObjId,
    },
}

impl AdjunctionViolation {
    /// A short machine name.
    pub fn kind(&self) -> &'static str {
        match self {
            AdjunctionViolation::Functor { .. } => "functor",
            AdjunctionViolation::Natural { .. } => "not_natural",
            AdjunctionViolation::LeftTriangle { .. } => "left_triangle",
            AdjunctionViolation::RightTriangle { .. } => "right_triangle",
        }
    }

    /// The violation in words (`c` and `d` name the objects).
    pub fn describe(&self, c: &FiniteCategory, d: &FiniteCategory) -> String {
        match self {
            AdjunctionViolation::Functor { which, violation } => {
                format!("{which} is not a functor: {violation}")
            }
            AdjunctionViolation::Natural { which, violation } => {
                format!("the {which} is not a natural transformation: {violation}")
            }
            AdjunctionViolation::LeftTriangle { object } => format!(
                "ε_F({x}) ∘ F(η_{x}) is not the identity of F({x})",
                x = c.object_name(*object)
            ),
            AdjunctionViolation::RightTriangle { object } => format!(
                "G(ε_{y}) ∘ η_G({y}) is not the identity of G({y})",
                y = d.object_name(*object)
            ),
        }
    }
}

/// Checks that `f: c → d` is left adjoint to `g: d → c` with unit `unit: Id_c ⇒ g∘f` (components
/// in `c`) and counit `counit: f∘g ⇒ Id_d` (components in `d`): both functors, both
/// transformations natural (the kernel's `check_natural`), and the two triangle identities
/// `ε_{F x} ∘ F(η_x) = 1_{F x}` and `G(ε_y) ∘ η_{G y} = 1_{G y}`, arrow by arrow.
pub fn check_adjunction(
    c: &FiniteCategory,
    d: &FiniteCategory,
    f: &Functor,
    g: &Functor,
    unit: &super::functor::NaturalTransformation,
    counit: &super::functor::NaturalTransformation,
) -> Result<(), AdjunctionViolation> {
    match check_adjunction_until(c, d, f, g, unit, counit, &|| false) {
        Ok(r) => r,
        // A predicate that never says stop never stops the check.
        Err(_) => Ok(()),
    }
}

/// [`check_adjunction`], asking `stop` as the kernel's functor and naturality checks do
/// (`check_functor_until`, `check_natural_until`) and every 65,536 objects of the triangle
/// identities: `Err` says where it stopped.
pub fn check_adjunction_until(
    c: &FiniteCategory,
    d: &FiniteCategory,
    f: &Functor,
    g: &Functor,
    unit: &super::functor::NaturalTransformation,
    counit: &super::functor::NaturalTransformation,
    stop: &dyn Fn() -> bool,
) -> Result<Result<(), AdjunctionViolation>, super::functor::CheckStopped> {
    use super::functor::{check_functor_until, check_natural_until, CheckStopped};
    for (which, src, dst, fun) in [("F", c, d, f), ("G", d, c, g)] {
        let found = check_functor_until(src, dst, fun, 1, stop)
            .map_err(|s| s.within(&format!("the functor {which}")))?;
        if let Some(v) = found.into_iter().next() {
            return Ok(Err(AdjunctionViolation::Functor {
                which,
                violation: v,
            }));
        }
    }
    let gf = f.then(g).expect("checked functors compose");
    let fg = g.then(f).expect("checked functors compose");
    let unit_v = check_natural_until(c, c, &Functor::identity(c), &gf, unit, false, 1, stop)
        .map_err(|s| s.within("the unit"))?;
    if let Some(v) = unit_v.into_iter().next() {
        return Ok(Err(AdjunctionViolation::Natural {
            which: "unit",
            violation: v,
        }));
    }
    let counit_v = check_natural_until(d, d, &fg, &Functor::identity(d), counit, false, 1, stop)
        .map_err(|s| s.within("the counit"))?;
    if let Some(v) = counit_v.into_iter().next() {
        return Ok(Err(AdjunctionViolation::Natural {
            which: "counit",
            violation: v,
        }));
    }
    let every = |i: usize, total: usize, unit: &'static str| -> Result<(), CheckStopped> {
        if i.is_multiple_of(65_536) && stop() {
            return Err(CheckStopped {
                which: "the triangle identities".to_string(),
                unit,
                done: i as u64,
                total: total as u64,
            });
        }
        Ok(())
    };
    for x in c.objects() {
        every(x.index(), c.n_objects(), "objects of the left triangle")?;
        let fx = f.objects[x.index()];
        let f_eta = f.arrows[unit.components[x.index()].index()];
        if d.compose(counit.components[fx.index()], f_eta) != Some(d.identity(fx)) {
            return Ok(Err(AdjunctionViolation::LeftTriangle { object: x }));
        }
    }
    for y in d.objects() {
        every(y.index(), d.n_objects(), "objects of the right triangle")?;
        let gy = g.objects[y.index()];
        let g_eps = g.arrows[counit.components[y.index()].index()];
        if c.compose(g_eps, unit.components[gy.index()]) != Some(c.identity(gy)) {
            return Ok(Err(AdjunctionViolation::RightTriangle { object: y }));
        }
    }
    Ok(Ok(()))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn o(i: u32) -> ObjId {
        ObjId::from_u32(i)
    }
    fn a(i: u32) -> ArrowId {
        ArrowId::from_u32(i)
    }

    /// A category from objects, non-identity arrows `(dom, cod)` and composites `(g, f, g∘f)`;
    /// identities are arrows `0..n`.
    fn cat(n: usize, arrows: &[(u32, u32)], comp: &[(u32, u32, u32)]) -> FiniteCategory {
        let mut dom: Vec<ObjId> = (0..n as u32).map(o).collect();
        let mut cod = dom.clone();
        for &(d, c) in arrows {
            dom.push(o(d));
            cod.push(o(c));
        }
        let ids = (0..n as u32).map(a).collect();
        let mut c = FiniteCategory::new(n, dom, cod, ids).unwrap();
        c.fill_identity_composites();
        for &(g, f, h) in comp {
            c.set_composite(a(g), a(f), a(h)).unwrap();
        }
        assert!(crate::Category::new(c.clone()).is_ok());
        c
    }

    /// The discrete category on two objects.
    fn two() -> FiniteCategory {
        cat(2, &[], &[])
    }

    /// P with p: P → A, q: P → B (a product of A and B), and Z with z1: Z → A, z2: Z → B,
    /// u: Z → P, p∘u = z1, q∘u = z2. Objects: A=0, B=1, P=2, Z=3; arrows 0..4 identities,
    /// p=4, q=5, z1=6, z2=7, u=8.
    fn span() -> FiniteCategory {
        cat(
            4,
            &[(2, 0), (2, 1), (3, 0), (3, 1), (3, 2)],
            &[(4, 8, 6), (5, 8, 7)],
        )
    }

    fn diagram_ab() -> Functor {
        Functor {
            objects: vec![o(0), o(1)],
            arrows: vec![a(0), a(1)],
        }
    }

    #[test]
    fn a_product_is_a_limit_and_a_corrupted_one_is_not() {
        let (j, c, d) = (two(), span(), diagram_ab());
        let p = Cone {
            apex: o(2),
            legs: vec![a(4), a(5)],
        };
        assert_eq!(
            check_limit(&j, &c, &d, Side::Limit, &p, &mut || false),
            Ok(())
        );
        // Z is a cone, but P factors through it by no arrow.
        let z = Cone {
            apex: o(3),
            legs: vec![a(6), a(7)],
        };
        assert_eq!(check_cone(&j, &c, &d, Side::Limit, &z), Ok(()));
        let e = check_limit(&j, &c, &d, Side::Limit, &z, &mut || false).unwrap_err();
        assert_eq!(e.kind(), "not_universal");
        assert!(
            e.describe(&j, &c, &d, Side::Limit, &z)
                .contains("by 0 arrows"),
            "{e:?}"
        );
        // A wrong leg: q where p belongs.
        let bad = Cone {
            apex: o(2),
            legs: vec![a(5), a(5)],
        };
        assert_eq!(
            check_cone(&j, &c, &d, Side::Limit, &bad),
            Err(ConeViolation::LegType { j: o(0) })
        );
        // The wrong apex.
        let bad = Cone {
            apex: o(3),
            legs: vec![a(4), a(5)],
        };
        assert_eq!(
            check_cone(&j, &c, &d, Side::Limit, &bad)
                .unwrap_err()
                .kind(),
            "leg_type"
        );
        // It stops when told.
        assert_eq!(
            check_limit(&j, &c, &d, Side::Limit, &p, &mut || true),
            Err(ConeViolation::Stopped { cones: 0 })
        );
    }

    #[test]
    fn two_parallel_factorizations_are_not_unique() {
        // A, B, P as above with p, q, and a second arrow u': P → P? Use P with an idempotent
        // e: P → P, p∘e = p, q∘e = q: then P factors through itself by 1 and e.
        // Objects A=0 B=1 P=2; arrows: ids 0..3, p=3, q=4, e=5.
        let c = cat(
            3,
            &[(2, 0), (2, 1), (2, 2)],
            &[(3, 5, 3), (4, 5, 4), (5, 5, 5)],
        );
        let p = Cone {
            apex: o(2),
            legs: vec![a(3), a(4)],
        };
        let e = check_limit(&two(), &c, &diagram_ab(), Side::Limit, &p, &mut || false);
        assert_eq!(
            e,
            Err(ConeViolation::NotUniversal {
                other: p.clone(),
                factorizations: 2
            })
        );
    }

    #[test]
    fn colimits_read_the_arrows_backwards() {
        // The coproduct in the opposite of span: the same data read backwards.
        let c = span();
        let (j, d) = (two(), diagram_ab());
        // In `span`, P is a product; reading every arrow backwards it is a coproduct only in
        // the opposite, so in `span` itself A and B have no cocone at all.
        let mut none = true;
        for x in c.objects() {
            for_each_cone(&j, &c, &d, Side::Colimit, x, &mut |_| {
                none = false;
                false
            });
        }
        assert!(none);
        // An equalizer shape, coequalized: A ⇉ B with f, g, and k: B → Q with k∘f = k∘g = h.
        // Objects A=0, B=1, Q=2; arrows ids 0..3, f=3, g=4, k=5, h=6.
        let c = cat(
            3,
            &[(0, 1), (0, 1), (1, 2), (0, 2)],
            &[(5, 3, 6), (5, 4, 6)],
        );
        let j = cat(2, &[(0, 1), (0, 1)], &[]);
        let d = Functor {
            objects: vec![o(0), o(1)],
            arrows: vec![a(0), a(1), a(3), a(4)],
        };
        let q = Cone {
            apex: o(2),
            legs: vec![a(6), a(5)],
        };
        assert_eq!(
            check_limit(&j, &c, &d, Side::Colimit, &q, &mut || false),
            Ok(())
        );
        // A leg that breaks the triangle of f: 1_A... the leg at A must be h, not f.
        let bad = Cone {
            apex: o(1),
            legs: vec![a(3), a(1)],
        };
        let e = check_cone(&j, &c, &d, Side::Colimit, &bad).unwrap_err();
        assert_eq!(e.kind(), "not_commuting");
        assert!(e
            .describe(&j, &c, &d, Side::Colimit, &bad)
            .contains("does not commute"));
    }

    fn diamond() -> Preorder {
        // bot ≤ a, b ≤ top: a lattice. Objects bot=0 a=1 b=2 top=3.
        Preorder::from_relation(4, &[(0, 1), (0, 2), (1, 3), (2, 3)]).unwrap()
    }

    #[test]
    fn meets_and_joins_on_the_bitsets() {
        let p = diamond();
        assert_eq!(
            check_thin_limit(&p, &[o(1), o(2)], o(0), Side::Limit),
            Ok(())
        );
        assert_eq!(
            check_thin_limit(&p, &[o(1), o(2)], o(3), Side::Colimit),
            Ok(())
        );
        assert_eq!(
            check_thin_limit(&p, &[o(1), o(2)], o(1), Side::Limit),
            Err(ThinLimitViolation::NotABound { object: o(2) })
        );
        // Two bottoms (no meet of a and b): bot is a lower bound but not the greatest.
        let q = Preorder::from_relation(4, &[(0, 2), (0, 3), (1, 2), (1, 3)]).unwrap();
        assert_eq!(
            check_thin_limit(&q, &[o(2), o(3)], o(0), Side::Limit),
            Err(ThinLimitViolation::NotGreatest { bound: o(1) })
        );
        // The empty diagram: a terminal object is a top.
        assert_eq!(check_thin_limit(&p, &[], o(3), Side::Limit), Ok(()));
        assert!(check_thin_limit(&p, &[], o(1), Side::Limit).is_err());
        assert!(check_thin_limit(&p, &[o(9)], o(1), Side::Limit).is_err());
    }

    #[test]
    fn a_galois_connection_and_corrupted_ones() {
        // f: diamond → 2-chain {0 ≤ 1}: bot ↦ 0, others ↦ 1. Right adjoint g: 0 ↦ bot, 1 ↦ top.
        let p = diamond();
        let q = Preorder::from_relation(2, &[(0, 1)]).unwrap();
        let f = MonotoneMap {
            objects: vec![o(0), o(1), o(1), o(1)],
        };
        let g = MonotoneMap {
            objects: vec![o(0), o(3)],
        };
        assert_eq!(check_galois(&p, &q, &f, &g), Ok(()));
        let wrong = MonotoneMap {
            objects: vec![o(0), o(1)],
        };
        let e = check_galois(&p, &q, &f, &wrong).unwrap_err();
        assert_eq!(e, GaloisViolation::Unit { p: o(2) });
        assert!(e.describe(&p, &q, &f, &wrong).contains("does not hold"));
        let wrong = MonotoneMap {
            objects: vec![o(1), o(3)],
        };
        assert_eq!(
            check_galois(&p, &q, &f, &wrong),
            Err(GaloisViolation::Counit { q: o(0) })
        );
        let wrong = MonotoneMap {
            objects: vec![o(3), o(0)],
        };
        assert_eq!(
            check_galois(&p, &q, &f, &wrong).unwrap_err().kind(),
            "not_monotone"
        );
    }

    #[test]
    fn adjunctions_by_their_triangles() {
        use crate::functor::NaturalTransformation;
        // Z/2: one object, identity 0 and the involution s = 1.
        let z2 = cat(1, &[(0, 0)], &[(1, 1, 0)]);
        let id = Functor::identity(&z2);
        let t = |c: u32| NaturalTransformation {
            components: vec![a(c)],
        };
        assert_eq!(check_adjunction(&z2, &z2, &id, &id, &t(0), &t(0)), Ok(()));
        // s is natural (Z/2 is commutative) and s∘s = 1: (s, s) is a unit and counit too.
        assert_eq!(check_adjunction(&z2, &z2, &id, &id, &t(1), &t(1)), Ok(()));
        // A corrupted counit: the triangles fail.
        assert_eq!(
            check_adjunction(&z2, &z2, &id, &id, &t(1), &t(0)),
            Err(AdjunctionViolation::LeftTriangle { object: o(0) })
        );
        // A component of the wrong length is a naturality violation, not a panic.
        let bad = NaturalTransformation { components: vec![] };
        let e = check_adjunction(&z2, &z2, &id, &id, &bad, &t(0)).unwrap_err();
        assert_eq!(e.kind(), "not_natural");
        // The walking arrow X → Y, terminal object 1: the functor to 1 has a right adjoint
        // picking Y (the terminal object) and no adjunction picks X.
        let arrow = cat(2, &[(0, 1)], &[]);
        let one = cat(1, &[], &[]);
        let to_one = Functor {
            objects: vec![o(0), o(0)],
            arrows: vec![a(0), a(0), a(0)],
        };
        let pick = |y: u32| Functor {
            objects: vec![o(y)],
            arrows: vec![a(y)],
        };
        // unit: x → G(F x) = Y: 1_X... X → Y is arrow 2, Y → Y is 1_Y.
        let unit = NaturalTransformation {
            components: vec![a(2), a(1)],
        };
        assert_eq!(
            check_adjunction(&arrow, &one, &to_one, &pick(1), &unit, &t(0)),
            Ok(())
        );
        let unit_x = NaturalTransformation {
            components: vec![a(0), a(2)],
        };
        assert!(check_adjunction(&arrow, &one, &to_one, &pick(0), &unit_x, &t(0)).is_err());
    }
}
