//! Composite systems and their parts (docs/semantics.md section 3).
//!
//! A composite system is a transition system whose states `σ` project onto its parts (robot,
//! target, any subsystem). A part is given either
//! - by its projection alone (*derived*): the part's `Mob_{φ_i}` has as objects the projections
//!   of the composite states reachable from `φ`, and as arrows the reachability of the projected
//!   one-step relation `p(σ) → p(σ')` for every step `σ → σ'` between reachable states; the
//!   projection `P_i: Mob_φ → Mob_{φ_i}` is then a functor by construction (and the core checks
//!   it anyway); or
//! - with *dynamics of its own* (a transition system): its `Mob` is that system's from its own
//!   initial state, and the projection must be *checked*: every reachable composite state must
//!   project onto a state of that `Mob`, `P_i(φ) = φ_i`, and every composite step must go to an
//!   arrow. A failure is kept with the part, naming the offending state or step, and every
//!   command that needs the projection reports it.
//!
//! Complexity: `O(n + e)` per part plus building the part's preorder.

use super::system::Mob;
use crate::core::ids::ObjId;
use crate::core::thin::{Preorder, ThinError};
use crate::core::thin_functor::{check_monotone, MonotoneMap};
use hashbrown::HashMap;
use std::fmt;

/// Why a composite could not be built.
#[derive(Debug, Clone, PartialEq, Eq)]
#[non_exhaustive]
pub enum CompositeError {
    /// A projection has not one label per composite state.
    LabelCount {
        /// The part.
        part: String,
        /// The labels given.
        labels: usize,
        /// The composite's states.
        states: usize,
    },
    /// A part's preorder could not be built.
    Thin(ThinError),
    /// The core rejects a derived projection (a functor by construction: an internal error).
    DerivedRejected {
        /// The part.
        part: String,
        /// The core's counterexample.
        why: String,
    },
}

impl fmt::Display for CompositeError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            CompositeError::LabelCount {
                part,
                labels,
                states,
            } => write!(
                f,
                "the projection onto {part} has {labels} labels, but the composite has {states} states (one label per state)"
            ),
            CompositeError::Thin(e) => write!(f, "{e}"),
            CompositeError::DerivedRejected { part, why } => write!(
                f,
                "internal error: the core rejects the derived projection onto {part}, a functor by construction: {why}"
            ),
        }
    }
}

impl std::error::Error for CompositeError {}

/// A composite state and the part's state it projects onto, beside the part's initial state.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Mismatch {
    /// The part.
    pub part: String,
    /// The composite state.
    pub state: String,
    /// The part's state it projects onto.
    pub image: String,
    /// The part's initial state.
    pub initial: String,
    /// The part's system entry.
    pub system: String,
}

/// Why the projection onto a part with dynamics of its own is not a functor.
#[derive(Debug, Clone, PartialEq, Eq)]
#[non_exhaustive]
pub enum ProjectionError {
    /// A reachable composite state projects onto a state the part cannot reach.
    Unreachable(Mismatch),
    /// The composite's initial state does not project onto the part's.
    Initial(Mismatch),
    /// A composite step goes to no arrow of the part's `Mob`.
    Step {
        /// The part.
        part: String,
        /// The core's counterexample (the step).
        step: String,
    },
}

impl fmt::Display for ProjectionError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ProjectionError::Unreachable(m) => write!(
                f,
                "composite state {} projects onto {} state {}, which is not reachable from the initial state {} of {:?}: no functor Mob(composite) → Mob({})",
                m.state, m.part, m.image, m.initial, m.system, m.part
            ),
            ProjectionError::Initial(m) => write!(
                f,
                "the projection onto {} sends the initial state {} to {}, not to the initial state {} of {:?}",
                m.part, m.state, m.image, m.initial, m.system
            ),
            ProjectionError::Step { part, step } => write!(
                f,
                "the projection onto {part} is not a functor Mob(composite) → Mob({part}): composite step {step}"
            ),
        }
    }
}

impl std::error::Error for ProjectionError {}

/// One part of a composite.
#[derive(Debug, Clone)]
pub struct Part {
    /// Its name (`robot`, `target`, ...).
    pub name: String,
    /// Its category of mobility.
    pub mob: Preorder,
    /// Its initial state as an object of `mob`.
    pub initial: ObjId,
    /// The projection functor `Mob(composite) → mob`, checked by the core; or why it is not one.
    pub projection: Result<MonotoneMap, ProjectionError>,
    /// Whether the part came with dynamics of its own.
    pub own_dynamics: bool,
}

/// How a part is given.
#[derive(Debug, Clone)]
pub enum PartSpec {
    /// By a label per composite state.
    Derived {
        /// The part's name.
        name: String,
        /// One label per composite state (reachable or not).
        labels: Vec<String>,
    },
    /// With its own dynamics.
    Own {
        /// The part's name.
        name: String,
        /// One state of `system` per composite state.
        states: Vec<usize>,
        /// The same as written (the names of those states).
        labels: Vec<String>,
        /// The part's `Mob`.
        system: Box<Mob>,
        /// The name of the system entry (for messages).
        system_name: String,
    },
}

/// A composite system: its `Mob` and its parts.
#[derive(Debug, Clone)]
pub struct Composite {
    /// `Mob_φ` of the composite.
    pub mob: Mob,
    /// The parts, in file order.
    pub parts: Vec<Part>,
}

impl Composite {
    /// Builds the parts. Label vectors must have one entry per composite state (the reader
    /// checks this and reports the JSON path; here a wrong length is an error too).
    pub fn new(mob: Mob, specs: Vec<PartSpec>) -> Result<Composite, CompositeError> {
        let mut parts = Vec::with_capacity(specs.len());
        for s in specs {
            parts.push(match s {
                PartSpec::Derived { name, labels } => derived(&mob, name, &labels)?,
                PartSpec::Own {
                    name,
                    states,
                    labels,
                    system,
                    system_name,
                } => own(&mob, name, &states, &labels, *system, &system_name)?,
            });
        }
        Ok(Composite { mob, parts })
    }

    /// The part called `name`.
    pub fn part(&self, name: &str) -> Option<&Part> {
        self.parts.iter().find(|p| p.name == name)
    }
}

fn check_len(mob: &Mob, name: &str, len: usize) -> Result<(), CompositeError> {
    if len != mob.n_system_states() {
        return Err(CompositeError::LabelCount {
            part: name.to_string(),
            labels: len,
            states: mob.n_system_states(),
        });
    }
    Ok(())
}

fn derived(mob: &Mob, name: String, labels: &[String]) -> Result<Part, CompositeError> {
    check_len(mob, &name, labels.len())?;
    let c = &mob.preorder;
    let mut index: HashMap<&str, u32> = HashMap::new();
    let mut names: Vec<String> = Vec::new();
    let mut objects = Vec::with_capacity(c.n_objects());
    for x in c.objects() {
        let l = labels[mob.state_of(x)].as_str();
        let next = names.len() as u32;
        let i = *index.entry(l).or_insert_with(|| {
            names.push(l.to_string());
            next
        });
        objects.push(ObjId::from_u32(i));
    }
    let edges: Vec<(usize, usize)> = c
        .generating_edges()
        .iter()
        .map(|&(a, b)| (objects[a.index()].index(), objects[b.index()].index()))
        .collect();
    let mut p = Preorder::from_relation(names.len(), &edges).map_err(CompositeError::Thin)?;
    p.set_names(Some(names)).map_err(CompositeError::Thin)?;
    let f = MonotoneMap { objects };
    if let Some(v) = check_monotone(c, &p, &f, 1).first() {
        return Err(CompositeError::DerivedRejected {
            part: name,
            why: v.describe(c, &p, &f),
        });
    }
    let initial = f.objects[mob.initial.index()];
    Ok(Part {
        name,
        mob: p,
        initial,
        projection: Ok(f),
        own_dynamics: false,
    })
}

fn own(
    mob: &Mob,
    name: String,
    states: &[usize],
    labels: &[String],
    system: Mob,
    system_name: &str,
) -> Result<Part, CompositeError> {
    check_len(mob, &name, states.len())?;
    let c = &mob.preorder;
    let p = system.preorder.clone();
    let initial = system.initial;
    let mut objects = Vec::with_capacity(c.n_objects());
    let mut problem = None;
    for x in c.objects() {
        let s = states[mob.state_of(x)];
        match system.object_of(s) {
            Some(o) => objects.push(o),
            None => {
                problem = Some(ProjectionError::Unreachable(Mismatch {
                    part: name.clone(),
                    state: c.object_name(x).into_owned(),
                    image: labels
                        .get(mob.state_of(x))
                        .cloned()
                        .unwrap_or_else(|| s.to_string()),
                    initial: p.object_name(initial).into_owned(),
                    system: system_name.to_string(),
                }));
                break;
            }
        }
    }
    let projection = match problem {
        Some(m) => Err(m),
        None => {
            let f = MonotoneMap { objects };
            let phi = f.objects[mob.initial.index()];
            if phi != initial {
                Err(ProjectionError::Initial(Mismatch {
                    part: name.clone(),
                    state: c.object_name(mob.initial).into_owned(),
                    image: p.object_name(phi).into_owned(),
                    initial: p.object_name(initial).into_owned(),
                    system: system_name.to_string(),
                }))
            } else if let Some(v) = check_monotone(c, &p, &f, 1).first() {
                Err(ProjectionError::Step {
                    part: name.clone(),
                    step: v
                        .describe(c, &p, &f)
                        .trim_start_matches("arrow ")
                        .to_string(),
                })
            } else {
                Ok(f)
            }
        }
    };
    Ok(Part {
        name,
        mob: p,
        initial,
        projection,
        own_dynamics: true,
    })
}
