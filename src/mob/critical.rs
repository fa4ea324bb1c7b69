//! Definitions 12 and 13: critical states and effectiveness.
//!
//! A state `c` of the composite is *critical* when `Mob` from `c` (the full subcategory of
//! `Mob(composite)` on the states reachable from `c`) is isomorphic to the target's `Mob` from
//! `P_target(c)` (the full subcategory of `Mob(target)` on the target states reachable from
//! `P_target(c)` *in the target's own category of mobility*, that is by the projected step
//! relation of the whole composite). The isomorphism asked for is any isomorphism of thin
//! categories, as docs/semantics.md states it; whether the projection itself restricts to one is
//! reported beside it, and is the alternative reading `--critical through-projection`
//! ([`critical_states_with`]). The target's `Mob` from `P_target(c)` may contain target moves that the
//! composite can make only from other states (a lift that needs a grip): such a `c` is not
//! critical, because the target can do more than the composite from `c` lets it.
//!
//! Both sides depend only on the strongly connected component of `c` (isomorphic states have
//! the same up-set, and a functor sends them to isomorphic target states, which have the same
//! up-set too), so each component is decided once. A size comparison of the two up-sets is
//! tried before the isomorphism search.
//!
//! A composite is *effective* (Definition 13) when every state has an arrow to some critical
//! state: one pass over the condensation in topological order marks the components that reach a
//! critical one.
//!
//! Complexity: per component, `O(n + e)` to build the two up-sets and then the isomorphism
//! test; `O(n + e)` for effectiveness.
//!
//! Example:
//! ```
//! use catcheck::core::{MonotoneMap, ObjId, Preorder};
//! use catcheck::mob::critical::{critical_states, not_reaching};
//! use catcheck::search::Budget;
//! // Composite: a → b → c; the target only sees "moving" (a, b) and "held" (c).
//! let c = Preorder::from_relation(3, &[(0, 1), (1, 2)]).unwrap();
//! let t = Preorder::from_relation(2, &[(0, 1)]).unwrap();
//! let o = ObjId::from_u32;
//! let pt = MonotoneMap { objects: vec![o(0), o(0), o(1)] };
//! let cs = critical_states(&c, &t, &pt, &Budget::unlimited()).unwrap();
//! assert_eq!(cs.critical, vec![o(1), o(2)]); // from a there are 3 states, the target has 2
//! assert!(not_reaching(&c, &cs).0.is_empty()); // effective
//! ```

use super::system::from_object;
use super::thin_iso::{thin_isomorphism, Budget, Decision};
use super::MobError;
use crate::core::ids::ObjId;
use crate::core::thin::Preorder;
use crate::core::thin_functor::{check_thin_isomorphism, MonotoneMap};

/// What was decided about one component of the composite.
#[derive(Debug, Clone)]
pub enum ComponentVerdict {
    /// Critical, with the isomorphism `Mob from c → target's Mob from P(c)` (on the up-sets'
    /// own numbering) and whether the restricted projection is itself one.
    Critical {
        /// Whether `P_target` restricted to the up-set is an isomorphism.
        via_projection: bool,
    },
    /// Not critical, and why.
    NotCritical(String),
    /// The isomorphism search hit its budget.
    Undecided(String),
}

/// The critical states of a composite.
#[derive(Debug, Clone)]
pub struct CriticalStates {
    /// The verdict for each component of the composite.
    pub components: Vec<ComponentVerdict>,
    /// The critical states, in object order.
    pub critical: Vec<ObjId>,
    /// States whose component was left undecided.
    pub undecided: Vec<ObjId>,
}

/// Decides, for every state of `c`, whether it is critical for the target `(t, pt)`.
pub fn critical_states(
    c: &Preorder,
    t: &Preorder,
    pt: &MonotoneMap,
    budget: &Budget,
) -> Result<CriticalStates, MobError> {
    critical_states_with(c, t, pt, budget, false)
}

/// As [`critical_states`]; with `through_projection`, a state is critical only when `P_target`
/// itself restricts to an isomorphism (the `--critical through-projection` reading), and no
/// isomorphism search is run.
pub fn critical_states_with(
    c: &Preorder,
    t: &Preorder,
    pt: &MonotoneMap,
    budget: &Budget,
    through_projection: bool,
) -> Result<CriticalStates, MobError> {
    let k = c.n_components();
    let sizes: Vec<usize> = (0..k).map(|d| c.members(d).len()).collect();
    let tsizes: Vec<usize> = (0..t.n_components()).map(|d| t.members(d).len()).collect();
    let mut components = Vec::with_capacity(k);
    for comp in 0..k {
        let x = c.members(comp)[0];
        let y = pt.objects[x.index()];
        let up: usize = c
            .reachable_components(comp)
            .iter_ones()
            .map(|d| sizes[d])
            .sum();
        let tup: usize = t
            .reachable_components(t.component(y))
            .iter_ones()
            .map(|d| tsizes[d])
            .sum();
        if up != tup {
            let obj = |k: usize| {
                if k == 1 {
                    "1 object".to_string()
                } else {
                    format!("{k} objects")
                }
            };
            components.push(ComponentVerdict::NotCritical(format!(
                "Mob from {} has {}, the target's Mob from {} has {}",
                c.object_name(x),
                obj(up),
                t.object_name(y),
                obj(tup)
            )));
            continue;
        }
        let (a, am) = from_object(c, x);
        let (b, bm) = from_object(t, y);
        // First: does P_target restricted to the up-sets give an isomorphism (re-checked)?
        let mut pos = vec![u32::MAX; t.n_objects()];
        for (i, m) in bm.iter().enumerate() {
            pos[m.index()] = i as u32;
        }
        let restricted: Option<Vec<ObjId>> = am
            .iter()
            .map(|m| {
                let i = pos[pt.objects[m.index()].index()];
                (i != u32::MAX).then(|| ObjId::from_u32(i))
            })
            .collect();
        let via_projection = restricted.is_some_and(|objects| {
            let pf = MonotoneMap { objects };
            let mut inv = vec![ObjId::from_u32(0); b.n_objects()];
            let mut hit = vec![false; b.n_objects()];
            for (i, &o) in pf.objects.iter().enumerate() {
                if hit[o.index()] {
                    return false;
                }
                hit[o.index()] = true;
                inv[o.index()] = ObjId::from_u32(i as u32);
            }
            hit.iter().all(|&h| h)
                && check_thin_isomorphism(&a, &b, &pf, &MonotoneMap { objects: inv }).is_ok()
        });
        if via_projection {
            components.push(ComponentVerdict::Critical {
                via_projection: true,
            });
            continue;
        }
        if through_projection {
            components.push(ComponentVerdict::NotCritical(format!(
                "P_target does not restrict to an isomorphism from Mob from {} onto the target's Mob from {}",
                c.object_name(x),
                t.object_name(y)
            )));
            continue;
        }
        let v = match thin_isomorphism(&a, &b, budget)? {
            Decision::Yes((f, g)) => {
                if let Err(e) = check_thin_isomorphism(&a, &b, &f, &g) {
                    return Err(MobError::rejected(
                        format!("the isomorphism found for state {}", c.object_name(x)),
                        e.describe(&a, &b, &f),
                    ));
                }
                ComponentVerdict::Critical {
                    via_projection: false,
                }
            }
            Decision::No(why) => ComponentVerdict::NotCritical(format!(
                "Mob from {} is not isomorphic to the target's Mob from {}: {why}",
                c.object_name(x),
                t.object_name(y)
            )),
            Decision::Undecided(why) => ComponentVerdict::Undecided(why),
        };
        components.push(v);
    }
    let mut critical = Vec::new();
    let mut undecided = Vec::new();
    for x in c.objects() {
        match components[c.component(x)] {
            ComponentVerdict::Critical { .. } => critical.push(x),
            ComponentVerdict::Undecided(_) => undecided.push(x),
            ComponentVerdict::NotCritical(_) => {}
        }
    }
    Ok(CriticalStates {
        components,
        critical,
        undecided,
    })
}

/// Definition 13: the states with no arrow to any critical state (empty when effective). With
/// undecided components, a state counts as failing only when it reaches no critical and no
/// undecided component; the second vector holds the states that reach only undecided ones.
pub fn not_reaching(c: &Preorder, cs: &CriticalStates) -> (Vec<ObjId>, Vec<ObjId>) {
    let k = c.n_components();
    // Components are numbered so that every component reachable from `d` has a number no
    // larger than `d`'s: one pass in increasing order over the generating edges suffices.
    let mut out_edges: Vec<Vec<usize>> = vec![Vec::new(); k];
    for &(a, b) in c.generating_edges() {
        let (ca, cb) = (c.component(a), c.component(b));
        if ca != cb {
            out_edges[ca].push(cb);
        }
    }
    let mut reaches_crit = vec![false; k];
    let mut reaches_und = vec![false; k];
    for d in 0..k {
        reaches_crit[d] = matches!(cs.components[d], ComponentVerdict::Critical { .. });
        reaches_und[d] = matches!(cs.components[d], ComponentVerdict::Undecided(_));
        for &e in &out_edges[d] {
            debug_assert!(e < d);
            reaches_crit[d] |= reaches_crit[e];
            reaches_und[d] |= reaches_und[e];
        }
    }
    let mut fail = Vec::new();
    let mut unknown = Vec::new();
    for x in c.objects() {
        let d = c.component(x);
        if !reaches_crit[d] {
            if reaches_und[d] {
                unknown.push(x);
            } else {
                fail.push(x);
            }
        }
    }
    (fail, unknown)
}
