//! Comma categories `(F ↓ G)`, slices `C/c` and coslices `c/C`, and the categories of cones and
//! cocones of a diagram, each built as an explicit table and checked by the kernel.
//! docs/semantics.md section 2, "Comma categories, slices and cones".
//!
//! # Design
//!
//! Every construction returns a [`Construction`]: the category as a kernel-checked
//! [`Category`] (only `Category::new` or a check makes one, so nothing here can hand out a table
//! that was not checked) and its projection functors, each checked by the kernel's
//! `check_functor` before it is returned. A construction that fails either check is an internal
//! error ([`ConstructionError::Rejected`]), never a result.
//!
//! Sizes are checked as the table is listed: a construction with more than `max_arrows` arrows
//! (every object has its identity, so objects count too) is refused with
//! [`ConstructionError::TooLarge`] before the table is allocated, and so is one whose
//! composition table would have more than [`MAX_PAIRS`] composable pairs. The default arrow
//! limit is [`MAX_ARROWS`]. Every element listed is a step of the budget; when it runs out the
//! construction stops with [`ConstructionError::Stopped`], and the kernel's axiom check reads
//! the budget's clock too.
//!
//! Names: an object `(a, b, h)` of a comma category is named `(a, h, b)`, an arrow `(u, v)` is
//! named `(u, v)` (the pair alone does not determine the ends when `F` or `G` identifies
//! arrows, so a pair that labels several arrows gets its source object added:
//! `(u, v) at (a, h, b)`). A slice names its objects by their arrow `h: x → c` and its arrows by
//! `u`; a coslice likewise; a cone by its apex and legs, `X (j: l, k: m)`, and an arrow of cones
//! by its arrow of `C`, with its source cone where that is ambiguous.

use std::collections::HashMap;

use crate::budget::Budget;
use crate::core::functor::{check_functor, Functor};
use crate::core::universal::{for_each_cone, show_cone, Cone, Side};
use crate::core::{ArrowId, Category, FiniteCategory, ObjId};

/// The default limit on the arrows of a constructed category (objects count, by their
/// identities).
pub const MAX_ARROWS: usize = 100_000;

/// The limit on the composable pairs of a constructed category (its composition table holds
/// one 4-byte entry per pair: 40 MB at most).
pub const MAX_PAIRS: u64 = 10_000_000;

/// Why a construction returned no category.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum ConstructionError {
    /// More arrows (or composable pairs) than the limit: refused before the table was built.
    TooLarge {
        /// `"arrows"` or `"composable pairs"`.
        what: &'static str,
        /// How many were counted when the limit was passed (at least this many).
        at_least: u64,
        /// The limit.
        limit: u64,
    },
    /// The budget ran out.
    Stopped {
        /// The steps taken (elements listed).
        steps: u64,
    },
    /// The input is not what the construction takes (a map that is not a functor), or the
    /// kernel rejected what was built (an internal error).
    Rejected(String),
}

impl std::fmt::Display for ConstructionError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            ConstructionError::TooLarge {
                what,
                at_least,
                limit,
            } => write!(
                f,
                "the construction has more than {limit} {what} (at least {at_least} counted): refused before building it"
            ),
            ConstructionError::Stopped { steps } => {
                write!(
                    f,
                    "the budget ran out after {} of the construction",
                    super::count(*steps, "step")
                )
            }
            ConstructionError::Rejected(m) => f.write_str(m),
        }
    }
}

impl std::error::Error for ConstructionError {}

/// A constructed category, checked by the kernel, with its projection functors (each checked
/// as a functor by the kernel) and what its objects and arrows stand for.
#[derive(Debug, Clone)]
pub struct Construction<O, A> {
    /// The category.
    pub category: Category,
    /// What each object is (a comma object `(a, b, h)`, a cone).
    pub objects: Vec<O>,
    /// What each arrow is (a pair `(u, v)`, an arrow of `C`).
    pub arrows: Vec<A>,
    /// The projections, in the order the constructor documents (for a comma category
    /// `(F ↓ G)`: to `A`, then to `B`; for cones: to `C`).
    pub projections: Vec<Functor>,
    /// The steps taken (elements listed), for the caller's budget.
    pub steps: u64,
}

/// An object `(a, b, h: F a → G b)` of a comma category.
pub type CommaObject = (ObjId, ObjId, ArrowId);

/// The comma category of `F: A → C` and `G: B → C`, with its projections to `A` and to `B`.
pub type Comma = Construction<CommaObject, (ArrowId, ArrowId)>;

/// The category of cones (cocones) of a diagram, with its projection to `C` (apex, arrow).
pub type Cones = Construction<Cone, ArrowId>;

/// The steps counter of a construction, charged against a budget.
struct Steps<'a> {
    n: u64,
    budget: &'a Budget,
}

impl Steps<'_> {
    fn step(&mut self) -> Result<(), ConstructionError> {
        self.n += 1;
        if self.budget.exhausted(self.n) {
            return Err(ConstructionError::Stopped { steps: self.n });
        }
        Ok(())
    }
}

fn too_large(what: &'static str, at_least: u64, limit: u64) -> ConstructionError {
    ConstructionError::TooLarge {
        what,
        at_least,
        limit,
    }
}

fn rejected(what: &str, e: impl std::fmt::Display) -> ConstructionError {
    ConstructionError::Rejected(format!("internal error: the {what} built: {e}"))
}

/// The arrows of a category to assemble: ends, identities, names, and the composite of two
/// composable arrows.
struct Parts<'a> {
    n_objects: usize,
    dom: Vec<ObjId>,
    cod: Vec<ObjId>,
    identity: Vec<ArrowId>,
    object_names: Vec<String>,
    arrow_names: Vec<String>,
    compose: &'a dyn Fn(ArrowId, ArrowId) -> Option<ArrowId>,
}

/// Builds the table of `p` (every composite `g∘f` asked of `p.compose`), then has the kernel
/// check it on the budget's clock.
fn assemble(
    p: Parts<'_>,
    what: &str,
    steps: &mut Steps<'_>,
) -> Result<Category, ConstructionError> {
    let pairs = crate::core::explicit::composable_pairs(p.n_objects, &p.dom, &p.cod);
    if pairs > MAX_PAIRS as u128 {
        return Err(too_large(
            "composable pairs",
            u64::try_from(pairs).unwrap_or(u64::MAX),
            MAX_PAIRS,
        ));
    }
    let mut t = FiniteCategory::with_budget(p.n_objects, p.dom, p.cod, p.identity, MAX_PAIRS)
        .map_err(|e| rejected(what, e))?;
    for g in t.arrows() {
        let x = t.dom(g);
        let incoming: Vec<ArrowId> = t.incoming(x).to_vec();
        for f in incoming {
            steps.step()?;
            let h = (p.compose)(g, f).ok_or_else(|| {
                rejected(
                    what,
                    format!("no composite of arrows {} and {}", g.index(), f.index()),
                )
            })?;
            t.set_composite(g, f, h).map_err(|e| rejected(what, e))?;
        }
    }
    t.set_names(Some(p.object_names), Some(p.arrow_names))
        .map_err(|e| rejected(what, e))?;
    let budget = steps.budget;
    match Category::check_until(t, crate::core::AssocMethod::Generators, 1, &|| {
        budget.expired()
    }) {
        Err(_) => Err(ConstructionError::Stopped { steps: steps.n }),
        Ok(Err(e)) => Err(rejected(what, e)),
        Ok(Ok(c)) => Ok(c),
    }
}

/// Names that are unique: the `base` names, with `extra` added to those that repeat.
fn disambiguate(base: Vec<String>, extra: impl Fn(usize) -> String) -> Vec<String> {
    let mut count: HashMap<&str, usize> = HashMap::new();
    for b in &base {
        *count.entry(b.as_str()).or_default() += 1;
    }
    let repeated: Vec<bool> = base.iter().map(|b| count[b.as_str()] > 1).collect();
    base.iter()
        .zip(repeated)
        .enumerate()
        .map(|(i, (b, r))| {
            if r {
                format!("{b} at {}", extra(i))
            } else {
                b.clone()
            }
        })
        .collect()
}

fn check_projection(
    src: &Category,
    dst: &Category,
    p: &Functor,
    what: &str,
) -> Result<(), ConstructionError> {
    match check_functor(src.table(), dst.table(), p, 1)
        .into_iter()
        .next()
    {
        None => Ok(()),
        Some(v) => Err(rejected(
            what,
            format!(
                "a projection is not a functor: {}",
                v.describe(src.table(), dst.table(), p)
            ),
        )),
    }
}

/// The comma category `(F ↓ G)` of `f: a → c` and `g: b → c`: objects `(x, y, h: F x → G y)`,
/// arrows `(u, v): (x, y, h) → (x', y', h')` with `u: x → x'`, `v: y → y'` and
/// `G v ∘ h = h' ∘ F u`, composed componentwise. Projections: to `a`, then to `b`. A map that is
/// not a functor is [`ConstructionError::Rejected`]; more than `max_arrows` arrows is
/// [`ConstructionError::TooLarge`].
pub fn comma(
    a: &Category,
    b: &Category,
    c: &Category,
    f: &Functor,
    g: &Functor,
    max_arrows: usize,
    budget: &Budget,
) -> Result<Comma, ConstructionError> {
    comma_named(a, b, c, f, g, max_arrows, budget, Naming::Full)
}

/// How the objects and arrows of a comma category are named.
#[derive(Clone, Copy, PartialEq, Eq)]
enum Naming {
    /// `(a, h, b)` and `(u, v)`.
    Full,
    /// A slice: `h` and `u`.
    Slice,
    /// A coslice: `h` and `v`.
    Coslice,
    /// For Kan extensions: `(a, h)` and `u` (the other side is the one-object category).
    KanLeft,
    /// `(a, h)` and `v`.
    KanRight,
}

#[allow(clippy::too_many_arguments)]
fn comma_named(
    a: &Category,
    b: &Category,
    c: &Category,
    f: &Functor,
    g: &Functor,
    max_arrows: usize,
    budget: &Budget,
    naming: Naming,
) -> Result<Comma, ConstructionError> {
    let (at, bt, ct) = (a.table(), b.table(), c.table());
    for (src, fun, which) in [(at, f, "first"), (bt, g, "second")] {
        if let Some(v) = check_functor(src, ct, fun, 1).into_iter().next() {
            return Err(ConstructionError::Rejected(format!(
                "the {which} functor of the comma category is not a functor: {}",
                v.describe(src, ct, fun)
            )));
        }
    }
    let mut steps = Steps { n: 0, budget };
    let limit = max_arrows as u64;
    // Objects, each with its identity: counted against the arrow limit as they are listed.
    let mut objects: Vec<CommaObject> = Vec::new();
    let mut index: HashMap<CommaObject, u32> = HashMap::new();
    for x in at.objects() {
        for y in bt.objects() {
            for h in ct.hom(f.objects[x.index()], g.objects[y.index()]) {
                steps.step()?;
                if objects.len() as u64 >= limit {
                    return Err(too_large("arrows", objects.len() as u64 + 1, limit));
                }
                index.insert((x, y, h), objects.len() as u32);
                objects.push((x, y, h));
            }
        }
    }
    // Arrows out of each object: every u out of x and v out of y, and every h' the square
    // allows (there may be several with the same ends).
    let mut arrows: Vec<(ArrowId, ArrowId)> = Vec::new();
    let mut dom = Vec::new();
    let mut cod = Vec::new();
    let mut by_parts: HashMap<(u32, u32, ArrowId, ArrowId), u32> = HashMap::new();
    let mut identity = vec![ArrowId::default(); objects.len()];
    for (i, &(x, y, h)) in objects.iter().enumerate() {
        for &u in at.outgoing(x) {
            for &v in bt.outgoing(y) {
                let (x2, y2) = (at.cod(u), bt.cod(v));
                let Some(gvh) = ct.compose(g.arrows[v.index()], h) else {
                    return Err(rejected("comma category", "G v ∘ h undefined"));
                };
                for h2 in ct.hom(f.objects[x2.index()], g.objects[y2.index()]) {
                    steps.step()?;
                    if ct.compose(h2, f.arrows[u.index()]) != Some(gvh) {
                        continue;
                    }
                    if arrows.len() as u64 >= limit {
                        return Err(too_large("arrows", arrows.len() as u64 + 1, limit));
                    }
                    let j = index[&(x2, y2, h2)];
                    let id = ArrowId::from_u32(arrows.len() as u32);
                    if u == at.identity(x) && v == bt.identity(y) && j as usize == i {
                        identity[i] = id;
                    }
                    by_parts.insert((i as u32, j, u, v), arrows.len() as u32);
                    arrows.push((u, v));
                    dom.push(ObjId::from_u32(i as u32));
                    cod.push(ObjId::from_u32(j));
                }
            }
        }
    }
    let on = |x: ObjId| at.object_name(x).into_owned();
    let ob = |y: ObjId| bt.object_name(y).into_owned();
    let ah = |h: ArrowId| ct.arrow_name(h).into_owned();
    let object_names: Vec<String> = objects
        .iter()
        .map(|&(x, y, h)| match naming {
            Naming::Full => format!("({}, {}, {})", on(x), ah(h), ob(y)),
            Naming::Slice | Naming::Coslice => ah(h),
            Naming::KanLeft => format!("({}, {})", on(x), ah(h)),
            Naming::KanRight => format!("({}, {})", ob(y), ah(h)),
        })
        .collect();
    let base: Vec<String> = arrows
        .iter()
        .map(|&(u, v)| match naming {
            Naming::Full => format!("({}, {})", at.arrow_name(u), bt.arrow_name(v)),
            Naming::Slice | Naming::KanLeft => at.arrow_name(u).into_owned(),
            Naming::Coslice | Naming::KanRight => bt.arrow_name(v).into_owned(),
        })
        .collect();
    let arrow_names = disambiguate(base, |k| object_names[dom[k].index()].clone());
    let left = Functor {
        objects: objects.iter().map(|o| o.0).collect(),
        arrows: arrows.iter().map(|p| p.0).collect(),
    };
    let right = Functor {
        objects: objects.iter().map(|o| o.1).collect(),
        arrows: arrows.iter().map(|p| p.1).collect(),
    };
    let compose = |q: ArrowId, p: ArrowId| -> Option<ArrowId> {
        let (u, v) = arrows[p.index()];
        let (u2, v2) = arrows[q.index()];
        let key = (
            dom[p.index()].raw(),
            cod[q.index()].raw(),
            at.compose(u2, u)?,
            bt.compose(v2, v)?,
        );
        by_parts.get(&key).map(|&k| ArrowId::from_u32(k))
    };
    let parts = Parts {
        n_objects: objects.len(),
        dom: dom.clone(),
        cod: cod.clone(),
        identity,
        object_names,
        arrow_names,
        compose: &compose,
    };
    let category = assemble(parts, "comma category", &mut steps)?;
    check_projection(&category, a, &left, "comma category")?;
    check_projection(&category, b, &right, "comma category")?;
    Ok(Construction {
        category,
        objects,
        arrows,
        projections: vec![left, right],
        steps: steps.n,
    })
}

/// The category `1`: one object `*` and its identity `1_*`, checked by the kernel.
pub fn terminal_category() -> Category {
    let mut t = FiniteCategory::new(
        1,
        vec![ObjId::from_u32(0)],
        vec![ObjId::from_u32(0)],
        vec![ArrowId::from_u32(0)],
    )
    .expect("one object, one arrow");
    t.fill_identity_composites();
    t.set_names(Some(vec!["*".into()]), Some(vec!["1_*".into()]))
        .expect("one name each");
    Category::new(t).expect("the category 1 is a category")
}

/// The functor `1 → C` picking the object `x`.
pub fn constant(c: &FiniteCategory, x: ObjId) -> Functor {
    Functor {
        objects: vec![x],
        arrows: vec![c.identity(x)],
    }
}

fn in_range(c: &Category, x: ObjId) -> Result<(), ConstructionError> {
    if x.index() >= c.n_objects() {
        return Err(ConstructionError::Rejected(format!(
            "object {} is not an object of the category ({})",
            x.index(),
            super::count(c.n_objects() as u64, "object")
        )));
    }
    Ok(())
}

/// The slice `C/x`, the comma category `(Id ↓ x)`: objects the arrows `h: y → x`, arrows
/// `u: y → y'` with `h' ∘ u = h`. Projections: to `C` (the domain), then to `1`.
pub fn slice(
    c: &Category,
    x: ObjId,
    max_arrows: usize,
    budget: &Budget,
) -> Result<Comma, ConstructionError> {
    in_range(c, x)?;
    let one = terminal_category();
    let id = Functor::identity(c.table());
    let k = constant(c.table(), x);
    comma_named(c, &one, c, &id, &k, max_arrows, budget, Naming::Slice)
}

/// The coslice `x/C`, the comma category `(x ↓ Id)`: objects the arrows `h: x → y`, arrows
/// `v: y → y'` with `v ∘ h = h'`. Projections: to `1`, then to `C` (the codomain).
pub fn coslice(
    c: &Category,
    x: ObjId,
    max_arrows: usize,
    budget: &Budget,
) -> Result<Comma, ConstructionError> {
    in_range(c, x)?;
    let one = terminal_category();
    let id = Functor::identity(c.table());
    let k = constant(c.table(), x);
    comma_named(&one, c, c, &k, &id, max_arrows, budget, Naming::Coslice)
}

/// `(K ↓ b)` (for [`Side::Colimit`]: objects `(a, h: K a → b)`, projection to `A` first) or
/// `(b ↓ K)` (for [`Side::Limit`]: objects `(a, h: b → K a)`, projection to `A` second), named
/// `(a, h)`: the index categories of the pointwise Kan extensions.
pub(crate) fn kan_comma(
    a: &Category,
    b: &Category,
    k: &Functor,
    y: ObjId,
    side: Side,
    max_arrows: usize,
    budget: &Budget,
) -> Result<Comma, ConstructionError> {
    in_range(b, y)?;
    let one = terminal_category();
    let point = constant(b.table(), y);
    match side {
        Side::Colimit => comma_named(a, &one, b, k, &point, max_arrows, budget, Naming::KanLeft),
        Side::Limit => comma_named(&one, a, b, &point, k, max_arrows, budget, Naming::KanRight),
    }
}

/// The category of cones (for [`Side::Colimit`], cocones) over the diagram `d: j → c`: objects
/// the cones, arrows `h: (X, l) → (Y, m)` the arrows `h: X → Y` of `c` with `m_i ∘ h = l_i` for
/// every object `i` of `j` (cocones: `h ∘ l_i = m_i`), composed in `c`. A limit is a terminal
/// object of the category of cones; a colimit is an initial object of the category of cocones.
/// Projection: to `c` (apex, arrow).
pub fn cones(
    j: &Category,
    c: &Category,
    d: &Functor,
    side: Side,
    max_arrows: usize,
    budget: &Budget,
) -> Result<Cones, ConstructionError> {
    let (jt, ct) = (j.table(), c.table());
    if let Some(v) = check_functor(jt, ct, d, 1).into_iter().next() {
        return Err(ConstructionError::Rejected(format!(
            "the diagram is not a functor: {}",
            v.describe(jt, ct, d)
        )));
    }
    let mut steps = Steps { n: 0, budget };
    let limit = max_arrows as u64;
    let mut objects: Vec<Cone> = Vec::new();
    let mut fail: Option<ConstructionError> = None;
    for x in ct.objects() {
        let done = for_each_cone(jt, ct, d, side, x, &mut |k| {
            if let Err(e) = steps.step() {
                fail = Some(e);
                return false;
            }
            if objects.len() as u64 >= limit {
                fail = Some(too_large("arrows", objects.len() as u64 + 1, limit));
                return false;
            }
            objects.push(k.clone());
            true
        });
        if !done {
            break;
        }
    }
    if let Some(e) = fail {
        return Err(e);
    }
    let index: HashMap<&Cone, u32> = objects
        .iter()
        .enumerate()
        .map(|(i, k)| (k, i as u32))
        .collect();
    // An arrow is determined by one end and `h`: for cones, its target and `h` (the source's
    // legs are `m_i ∘ h`); for cocones, its source and `h` (the target's legs are `h ∘ l_i`).
    let mut arrows: Vec<ArrowId> = Vec::new();
    let mut dom = Vec::new();
    let mut cod = Vec::new();
    let mut identity = vec![ArrowId::default(); objects.len()];
    let mut by_parts: HashMap<(u32, u32, ArrowId), u32> = HashMap::new();
    for (i, k) in objects.iter().enumerate() {
        let near: &[ArrowId] = match side {
            Side::Limit => ct.incoming(k.apex),
            Side::Colimit => ct.outgoing(k.apex),
        };
        for &h in near {
            steps.step()?;
            let legs: Option<Vec<ArrowId>> = k
                .legs
                .iter()
                .map(|&l| match side {
                    Side::Limit => ct.compose(l, h),
                    Side::Colimit => ct.compose(h, l),
                })
                .collect();
            let other = Cone {
                apex: match side {
                    Side::Limit => ct.dom(h),
                    Side::Colimit => ct.cod(h),
                },
                legs: legs
                    .ok_or_else(|| rejected("category of cones", "a leg composite undefined"))?,
            };
            let Some(&o) = index.get(&other) else {
                return Err(rejected(
                    "category of cones",
                    "a cone composed with an arrow is not listed as a cone",
                ));
            };
            let (s, t) = match side {
                Side::Limit => (o, i as u32),
                Side::Colimit => (i as u32, o),
            };
            if arrows.len() as u64 >= limit {
                return Err(too_large("arrows", arrows.len() as u64 + 1, limit));
            }
            let id = ArrowId::from_u32(arrows.len() as u32);
            if h == ct.identity(k.apex) {
                identity[i] = id;
            }
            by_parts.insert((s, t, h), arrows.len() as u32);
            arrows.push(h);
            dom.push(ObjId::from_u32(s));
            cod.push(ObjId::from_u32(t));
        }
    }
    let object_names: Vec<String> = objects.iter().map(|k| show_cone(jt, ct, k)).collect();
    let base: Vec<String> = arrows
        .iter()
        .map(|&h| ct.arrow_name(h).into_owned())
        .collect();
    let arrow_names = disambiguate(base, |a| object_names[dom[a].index()].clone());
    let projection = Functor {
        objects: objects.iter().map(|k| k.apex).collect(),
        arrows: arrows.clone(),
    };
    let compose = |q: ArrowId, p: ArrowId| -> Option<ArrowId> {
        let key = (
            dom[p.index()].raw(),
            cod[q.index()].raw(),
            ct.compose(arrows[q.index()], arrows[p.index()])?,
        );
        by_parts.get(&key).map(|&k| ArrowId::from_u32(k))
    };
    let what = match side {
        Side::Limit => "category of cones",
        Side::Colimit => "category of cocones",
    };
    let parts = Parts {
        n_objects: objects.len(),
        dom: dom.clone(),
        cod: cod.clone(),
        identity,
        object_names,
        arrow_names,
        compose: &compose,
    };
    let category = assemble(parts, what, &mut steps)?;
    check_projection(&category, c, &projection, what)?;
    Ok(Construction {
        category,
        objects,
        arrows,
        projections: vec![projection],
        steps: steps.n,
    })
}
