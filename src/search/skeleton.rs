//! Skeletons of explicit categories (the one skeleton of the library: the enumerator's skeletal
//! counts use it too).
//!
//! # Design
//!
//! Two objects are isomorphic when some arrow between them has an inverse. The classes are
//! found with a union-find over the invertible arrows; the representative of a class is its
//! smallest object. The skeleton is the full subcategory on the representatives (its arrows are
//! the arrows of `C` between representatives, in id order, with their names). For each object
//! `x` an isomorphism `i_x: x → rep(x)` is chosen (the identity on representatives), and the
//! retraction `R: C → Sk` sends `f: x → y` to `i_y ∘ f ∘ i_x⁻¹`. With the inclusion `I`,
//! `η_x = i_x: x → I R x` and `ε = 1` (since `R I = Id`), `(R, I, η, ε)` is an equivalence
//! `C ≃ Sk`, which [`skeleton`] re-checks with [`crate::core::check_equivalence`]. The skeleton
//! itself is handed out as a checked [`Category`].
//!
//! # Complexity
//!
//! `O(Σ_a |hom(cod a, dom a)|)` to find the invertible arrows, then `O(composable pairs)` for
//! the skeleton's table and `O(arrows)` for the retraction.
//!
//! # Example
//!
//! ```
//! use catcheck::construct::from_fn;
//! use catcheck::search::skeleton::skeleton;
//! // two isomorphic objects: 0 ⇄ 1 with f, g inverse
//! let ends = [(0, 0), (1, 1), (0, 1), (1, 0)];
//! let c = from_fn(2, &ends, &[0, 1], |g, f| match (g, f) {
//!     (x, 0) | (x, 1) => x, (0, x) | (1, x) => x,
//!     (2, 3) => 1, (3, 2) => 0, _ => unreachable!(),
//! }).unwrap(); // a checked Category
//! let s = skeleton(&c).unwrap();
//! assert_eq!(s.category.n_objects(), 1);
//! ```

use super::budget::{Budget, Report};
use super::error::SearchError;
use super::meter::Meter;
use super::props::arrow_props_metered;
use crate::construct::table_from_fn;
use crate::core::axioms::grouped;
use crate::core::functor::inverse;
use crate::core::AssocMethod;
use crate::core::{
    check_equivalence_until, ArrowId, Category, EquivalenceWitness, Functor, NaturalTransformation,
    ObjId,
};

/// The skeleton of an explicit category with the equivalence witnessing it.
#[derive(Debug, Clone)]
pub struct Skeleton {
    /// The isomorphism classes of objects, each in object order.
    pub classes: Vec<Vec<ObjId>>,
    /// The representative of each class (its smallest object), in class order.
    pub representatives: Vec<ObjId>,
    /// The skeleton (object `k` is representative `k`), checked by the kernel.
    pub category: Category,
    /// The equivalence `C ≃ Sk`: retraction `R`, inclusion `I`, `η_x = i_x`, `ε = 1`.
    pub witness: EquivalenceWitness,
    /// For each arrow of the skeleton, the arrow of `C` it is.
    pub arrow_in_source: Vec<ArrowId>,
}

fn find(parent: &mut [usize], mut x: usize) -> usize {
    while parent[x] != x {
        parent[x] = parent[parent[x]];
        x = parent[x];
    }
    x
}

/// Computes the skeleton of an explicit category with the equivalence `C ≃ Sk`. `Err` only when
/// the kernel rejects what was built ([`SearchError::WitnessRejected`], an internal error): a
/// full subcategory is never larger than the category.
pub fn skeleton(c: &Category) -> Result<Skeleton, SearchError> {
    match skeleton_within(c, &Budget::unlimited()) {
        Ok(r) => r,
        // An unlimited budget never expires.
        Err(s) => Err(SearchError::rejected("the skeleton", s)),
    }
}

/// Where [`skeleton_within`] stopped at the deadline: the phase and how far it got.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct SkeletonStopped {
    /// `invertible arrows`, `skeleton table`, `axioms of the skeleton`, `retraction`.
    pub phase: &'static str,
    /// How far it got, in words.
    pub progress: String,
}

impl std::fmt::Display for SkeletonStopped {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{}: {}", self.phase, self.progress)
    }
}

/// [`skeleton`] that reads `budget`'s clock in every phase: finding the invertible arrows,
/// building the skeleton's table, the kernel's check of its axioms, the retraction and the
/// final kernel check of the equivalence. The outer `Err` says where the deadline stopped it.
pub fn skeleton_within(
    c: &Category,
    budget: &Budget,
) -> Result<Result<Skeleton, SearchError>, SkeletonStopped> {
    let mut meter = Meter::new(budget);
    let m = c.n_arrows() as u64;
    let of = |phase, k: u64, total: u64, unit: &str| SkeletonStopped {
        phase,
        progress: format!("{} of {} {unit}", grouped(k), grouped(total)),
    };
    budget.report(Report::Phase("invertible arrows"));
    let props = arrow_props_metered(c, &mut meter)
        .map_err(|k| of("invertible arrows", k as u64, m, "arrows"))?;
    skeleton_from(c, &props, &mut meter)
}

/// What a step of [`skeleton_from`] gives: `Err` where the deadline stopped it, `Ok(Err)` when
/// the kernel rejected what was built.
type Step<T> = Result<Result<T, SearchError>, SkeletonStopped>;

/// The `?` of a [`Step`] on its inner `Result`: the value, or return `Ok(Err(e))`.
macro_rules! tri {
    ($e:expr) => {
        match $e {
            Ok(v) => v,
            Err(e) => return Ok(Err(e)),
        }
    };
}

/// `k of total unit` at `phase`.
fn stopped_at(phase: &'static str, k: u64, total: u64, unit: &str) -> SkeletonStopped {
    SkeletonStopped {
        phase,
        progress: format!("{} of {} {unit}", grouped(k), grouped(total)),
    }
}

/// The rest of [`skeleton_within`], with the arrows' properties.
fn skeleton_from(
    c: &Category,
    props: &[super::props::ArrowProps],
    meter: &mut Meter<'_>,
) -> Step<Skeleton> {
    meter.budget().report(Report::Phase("skeleton table"));
    let cl = iso_classes(c, props);
    let (iso_to_rep, iso_from_rep) = tri!(isos_to_representatives(c, props, &cl, meter)?);
    let (built, table) = tri!(skeleton_table(c, &cl.reps, meter)?);
    let budget = meter.budget();
    let sk = tri!(skeleton_axioms(built, budget)?);
    let witness = tri!(retraction(
        c,
        &cl,
        &table,
        &sk,
        iso_to_rep,
        &iso_from_rep,
        meter
    )?);
    if meter.budget().expired() {
        return Err(SkeletonStopped {
            phase: "kernel check of the equivalence",
            progress: "not started (the skeleton and its retraction were built)".into(),
        });
    }
    budget.report(Report::Phase("kernel check of the equivalence"));
    match check_equivalence_until(c, &sk, &witness, &|| budget.expired()) {
        Err(s) => {
            return Err(SkeletonStopped {
                phase: "kernel check of the equivalence",
                progress: s.to_string(),
            })
        }
        Ok(r) => tri!(r.map_err(|e| SearchError::rejected("the skeleton's equivalence", e))),
    }
    Ok(Ok(Skeleton {
        classes: cl.classes,
        representatives: cl.reps,
        category: sk,
        witness,
        arrow_in_source: table.arrow_in_source,
    }))
}

/// The isomorphism classes of the objects of a category.
struct Classes {
    /// The classes, each in object order, in the order of their smallest objects.
    classes: Vec<Vec<ObjId>>,
    /// The representative (smallest object) of each class.
    reps: Vec<ObjId>,
    /// The class of each object.
    class_of: Vec<usize>,
}

/// The isomorphism classes of the objects of `c`: a union-find over the invertible arrows
/// (`props[a].iso`), each class represented by its smallest object.
fn iso_classes(c: &Category, props: &[super::props::ArrowProps]) -> Classes {
    let n = c.n_objects();
    let mut parent: Vec<usize> = (0..n).collect();
    for a in c.arrows() {
        if props[a.index()].iso {
            let (x, y) = (
                find(&mut parent, c.dom(a).index()),
                find(&mut parent, c.cod(a).index()),
            );
            if x != y {
                let (lo, hi) = (x.min(y), x.max(y));
                parent[hi] = lo;
            }
        }
    }
    let root: Vec<usize> = (0..n).map(|x| find(&mut parent, x)).collect();
    let mut class_index = vec![usize::MAX; n];
    let mut classes: Vec<Vec<ObjId>> = Vec::new();
    let mut reps = Vec::new();
    for (x, &r) in root.iter().enumerate() {
        if class_index[r] == usize::MAX {
            class_index[r] = classes.len();
            classes.push(Vec::new());
            reps.push(ObjId::from_u32(r as u32));
        }
        classes[class_index[r]].push(ObjId::from_u32(x as u32));
    }
    let class_of: Vec<usize> = (0..n).map(|x| class_index[root[x]]).collect();
    Classes {
        classes,
        reps,
        class_of,
    }
}

/// For each object `x`, an isomorphism `i_x: x → rep(x)` (the identity on representatives)
/// and its inverse, metered by the arrows out of `x` searched.
fn isos_to_representatives(
    c: &Category,
    props: &[super::props::ArrowProps],
    cl: &Classes,
    meter: &mut Meter<'_>,
) -> Step<(Vec<ArrowId>, Vec<ArrowId>)> {
    let n = c.n_objects();
    let mut iso_to_rep = Vec::with_capacity(n);
    let mut iso_from_rep = Vec::with_capacity(n);
    for x in c.objects() {
        let r = cl.reps[cl.class_of[x.index()]];
        let i = if r == x {
            c.identity(x)
        } else {
            if meter.spend(c.outgoing(x).len() as u64) {
                return Err(stopped_at(
                    "isomorphisms to the representatives",
                    x.index() as u64,
                    n as u64,
                    "objects",
                ));
            }
            tri!(c.hom(x, r).find(|a| props[a.index()].iso).ok_or_else(|| {
                SearchError::rejected(
                    "the skeleton's classes",
                    format!(
                        "no isomorphism from object {} to its representative",
                        x.index()
                    ),
                )
            }))
        };
        let inv = tri!(inverse(c, i).ok_or_else(|| {
            SearchError::rejected("the skeleton's classes", "an isomorphism has no inverse")
        }));
        iso_to_rep.push(i);
        iso_from_rep.push(inv);
    }
    Ok(Ok((iso_to_rep, iso_from_rep)))
}

/// Where the skeleton's arrows are in `C` and back.
struct Table {
    /// For each arrow of the skeleton, the arrow of `C` it is.
    arrow_in_source: Vec<ArrowId>,
    /// For each arrow of `C` between representatives, its index in the skeleton (else
    /// `u32::MAX`).
    skel_index: Vec<u32>,
}

/// The skeleton's table: the arrows of `c` between the representatives `reps`, composed as
/// in `c` (one meter step per composite looked up), with their names; not yet checked by the
/// kernel.
fn skeleton_table(
    c: &Category,
    reps: &[ObjId],
    meter: &mut Meter<'_>,
) -> Step<(crate::core::FiniteCategory, Table)> {
    let n = c.n_objects();
    let mut skel_index = vec![u32::MAX; c.n_arrows()];
    let mut arrow_in_source = Vec::new();
    let mut ends = Vec::new();
    let rep_pos: Vec<usize> = {
        let mut v = vec![usize::MAX; n];
        for (k, r) in reps.iter().enumerate() {
            v[r.index()] = k;
        }
        v
    };
    for a in c.arrows() {
        let (x, y) = (c.dom(a).index(), c.cod(a).index());
        if rep_pos[x] != usize::MAX && rep_pos[y] != usize::MAX {
            skel_index[a.index()] = arrow_in_source.len() as u32;
            arrow_in_source.push(a);
            ends.push((rep_pos[x], rep_pos[y]));
        }
    }
    let ids: Vec<usize> = reps
        .iter()
        .map(|&r| skel_index[c.identity(r).index()] as usize)
        .collect();
    let mut fail = None;
    let (mut pairs, mut late) = (0u64, false);
    let built = table_from_fn(reps.len(), &ends, &ids, |g, f| {
        pairs += 1;
        if late || meter.spend(1) {
            late = true;
            return 0;
        }
        match c.compose(arrow_in_source[g], arrow_in_source[f]) {
            Some(h) => skel_index[h.index()] as usize,
            None => {
                fail = Some(());
                0
            }
        }
    });
    if late {
        return Err(SkeletonStopped {
            phase: "skeleton table",
            progress: format!(
                "{} composites of {} arrows looked up",
                grouped(pairs),
                grouped(arrow_in_source.len() as u64)
            ),
        });
    }
    let mut sk = tri!(built.map_err(SearchError::TooLarge));
    if fail.is_some() {
        return Ok(Err(SearchError::rejected(
            "the skeleton",
            "a composite of the category is undefined",
        )));
    }
    let onames: Vec<String> = reps
        .iter()
        .map(|&r| c.object_name(r).into_owned())
        .collect();
    let anames: Vec<String> = arrow_in_source
        .iter()
        .map(|&a| c.arrow_name(a).into_owned())
        .collect();
    tri!(sk
        .set_names(Some(onames), Some(anames))
        .map_err(|e| SearchError::rejected("the skeleton's names", e)));
    Ok(Ok((
        sk,
        Table {
            arrow_in_source,
            skel_index,
        },
    )))
}

/// The kernel's check of the skeleton's axioms, on `budget`'s clock.
fn skeleton_axioms(sk: crate::core::FiniteCategory, budget: &Budget) -> Step<Category> {
    budget.report(Report::Phase("axioms of the skeleton"));
    let sk = match Category::check_until(sk, AssocMethod::Generators, 1, &|| budget.expired()) {
        Err(s) => {
            return Err(SkeletonStopped {
                phase: "axioms of the skeleton",
                progress: s.to_string(),
            })
        }
        Ok(r) => tri!(r.map_err(|e| SearchError::rejected("the skeleton", e))),
    };
    Ok(Ok(sk))
}

/// The retraction `R: C → Sk` (`f: x → y` to `i_y ∘ f ∘ i_x⁻¹`, one meter step per arrow), the
/// inclusion `I`, and the equivalence `(R, I, η = i, ε = 1)`.
fn retraction(
    c: &Category,
    cl: &Classes,
    table: &Table,
    sk: &Category,
    iso_to_rep: Vec<ArrowId>,
    iso_from_rep: &[ArrowId],
    meter: &mut Meter<'_>,
) -> Step<EquivalenceWitness> {
    let m = c.n_arrows() as u64;
    // Retraction R and inclusion I.
    meter.budget().report(Report::Phase("retraction"));
    let mut r_arrows = Vec::with_capacity(c.n_arrows());
    for f in c.arrows() {
        if meter.spend(1) {
            return Err(stopped_at("retraction", f.index() as u64, m, "arrows"));
        }
        let (x, y) = (c.dom(f), c.cod(f));
        let g = tri!(c
            .compose(f, iso_from_rep[x.index()])
            .and_then(|g| c.compose(iso_to_rep[y.index()], g))
            .ok_or_else(|| {
                SearchError::rejected("the retraction", "a composite of the category is undefined")
            }));
        r_arrows.push(ArrowId::from_u32(table.skel_index[g.index()]));
    }
    let retraction = Functor {
        objects: c
            .objects()
            .map(|x| ObjId::from_u32(cl.class_of[x.index()] as u32))
            .collect(),
        arrows: r_arrows,
    };
    let inclusion = Functor {
        objects: cl.reps.clone(),
        arrows: table.arrow_in_source.clone(),
    };
    Ok(Ok(EquivalenceWitness {
        forward: retraction,
        backward: inclusion,
        unit: NaturalTransformation {
            components: iso_to_rep,
        },
        counit: NaturalTransformation {
            components: sk.objects().map(|k| sk.identity(k)).collect(),
        },
    }))
}
