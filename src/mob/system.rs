//! Transition systems and their categories of mobility (docs/semantics.md section 3).
//!
//! A [`TransitionSystem`] has states `0..n`, a one-step relation and an initial state `φ`.
//! [`Mob`] is its category of mobility `Mob_φ`: the thin category whose objects are the states
//! reachable from `φ` and which has one arrow `x → y` exactly when `y` is reachable from `x` in
//! zero or more steps. It is built in three passes: a breadth-first search from `φ` over the
//! step relation in compressed adjacency form (the reachable states, numbered in increasing
//! state order), the step relation restricted to them, and [`Preorder::from_relation`] (strongly
//! connected components and reachability bitsets). It is never a table of arrows.
//!
//! Complexity: `O(n + e)` for the search and the restriction, then the preorder's own
//! `O(n + e + k·e_c/64)` for `k` components and `e_c` edges of the condensation.
//!
//! Example:
//! ```
//! use catcheck::mob::TransitionSystem;
//! let ts = TransitionSystem::new(4, 0, vec![(0, 1), (1, 0), (1, 2)], None).unwrap();
//! let mob = ts.mob().unwrap();
//! assert_eq!(mob.preorder.n_objects(), 3); // state 3 is not reachable from 0
//! assert_eq!(mob.preorder.n_components(), 2); // {0, 1} and {2}
//! ```

use crate::core::ids::ObjId;
use crate::core::thin::{Preorder, ThinError};
use std::fmt;

/// Why a transition system or its `Mob` could not be built.
#[derive(Debug, Clone, PartialEq, Eq)]
#[non_exhaustive]
pub enum SystemError {
    /// A step names a state that does not exist.
    UnknownState {
        /// The index of the step.
        step: usize,
        /// The bad state index.
        value: usize,
        /// The number of states.
        n_states: usize,
    },
    /// The initial state does not exist.
    InitialOutOfRange {
        /// The bad index.
        initial: usize,
        /// The number of states.
        n_states: usize,
    },
    /// The names do not match the states.
    NamesLength {
        /// The number of states.
        n_states: usize,
        /// The number of names.
        names: usize,
    },
    /// The preorder could not be built.
    Thin(ThinError),
}

impl fmt::Display for SystemError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            SystemError::UnknownState {
                step,
                value,
                n_states,
            } => write!(
                f,
                "step {step} names state {value}, but there are only {n_states} states (0..{})",
                n_states.saturating_sub(1)
            ),
            SystemError::InitialOutOfRange { initial, n_states } => write!(
                f,
                "initial state {initial} out of range (there are {n_states} states)"
            ),
            SystemError::NamesLength { n_states, names } => {
                write!(f, "{names} state names for {n_states} states")
            }
            SystemError::Thin(e) => write!(f, "{e}"),
        }
    }
}

impl std::error::Error for SystemError {}

/// A finite transition system: states `0..n_states`, a one-step relation, an initial state.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct TransitionSystem {
    n_states: usize,
    initial: usize,
    steps: Vec<(u32, u32)>,
    names: Option<Vec<String>>,
}

impl TransitionSystem {
    /// A transition system; every step and the initial state are checked to be in range (the
    /// reader checks `n_states` against the budget's state limit before this).
    pub fn new(
        n_states: usize,
        initial: usize,
        steps: Vec<(usize, usize)>,
        names: Option<Vec<String>>,
    ) -> Result<Self, SystemError> {
        if initial >= n_states {
            return Err(SystemError::InitialOutOfRange { initial, n_states });
        }
        if let Some(n) = &names {
            if n.len() != n_states {
                return Err(SystemError::NamesLength {
                    n_states,
                    names: n.len(),
                });
            }
        }
        let mut s = Vec::with_capacity(steps.len());
        for (i, &(a, b)) in steps.iter().enumerate() {
            for v in [a, b] {
                if v >= n_states {
                    return Err(SystemError::UnknownState {
                        step: i,
                        value: v,
                        n_states,
                    });
                }
            }
            s.push((a as u32, b as u32));
        }
        Ok(TransitionSystem {
            n_states,
            initial,
            steps: s,
            names,
        })
    }

    /// The number of states (reachable or not).
    pub fn n_states(&self) -> usize {
        self.n_states
    }

    /// The initial state.
    pub fn initial(&self) -> usize {
        self.initial
    }

    /// The one-step relation, as given.
    pub fn steps(&self) -> &[(u32, u32)] {
        &self.steps
    }

    /// The state names, if given.
    pub fn names(&self) -> Option<&[String]> {
        self.names.as_deref()
    }

    /// The name of state `i` (its index when no names were given).
    pub(crate) fn state_name(&self, i: usize) -> String {
        match &self.names {
            Some(n) => n[i].clone(),
            None => i.to_string(),
        }
    }

    /// Its category of mobility `Mob_φ` from the initial state.
    pub fn mob(&self) -> Result<Mob, SystemError> {
        Mob::build(
            self.n_states,
            self.initial,
            &self.steps,
            self.names.as_deref(),
        )
    }
}

/// A category of mobility: the preorder of reachability on the states reachable from `φ`.
#[derive(Debug, Clone)]
pub struct Mob {
    /// The thin category; object `i` is system state `state_of(i)`.
    pub preorder: Preorder,
    /// The initial state `φ` as an object.
    pub initial: ObjId,
    /// Object → system state, or `None` when every state is reachable and numbered as itself.
    state_of: Option<Vec<u32>>,
    /// System state → object (`u32::MAX` when unreachable); `None` as above.
    object_of: Option<Vec<u32>>,
    n_system_states: usize,
}

impl Mob {
    /// Builds `Mob_φ` from a step relation on `n` states (checked in range) with initial state
    /// `initial`; `names` name the system's states.
    pub fn build(
        n: usize,
        initial: usize,
        steps: &[(u32, u32)],
        names: Option<&[String]>,
    ) -> Result<Mob, SystemError> {
        if initial >= n {
            return Err(SystemError::InitialOutOfRange {
                initial,
                n_states: n,
            });
        }
        for (i, &(a, b)) in steps.iter().enumerate() {
            for v in [a as usize, b as usize] {
                if v >= n {
                    return Err(SystemError::UnknownState {
                        step: i,
                        value: v,
                        n_states: n,
                    });
                }
            }
        }
        // CSR adjacency of the step relation.
        let mut start = vec![0usize; n + 1];
        for &(a, _) in steps {
            start[a as usize + 1] += 1;
        }
        for i in 0..n {
            start[i + 1] += start[i];
        }
        let mut fill = start.clone();
        let mut adj = vec![0u32; steps.len()];
        for &(a, b) in steps {
            adj[fill[a as usize]] = b;
            fill[a as usize] += 1;
        }
        drop(fill);
        // Breadth-first search from φ.
        let mut seen = vec![false; n];
        let mut queue = vec![initial as u32];
        seen[initial] = true;
        let mut head = 0;
        while head < queue.len() {
            let v = queue[head] as usize;
            head += 1;
            for &w in &adj[start[v]..start[v + 1]] {
                if !seen[w as usize] {
                    seen[w as usize] = true;
                    queue.push(w);
                }
            }
        }
        drop(queue);
        let all = seen.iter().all(|&s| s);
        let (state_of, object_of, m) = if all {
            (None, None, n)
        } else {
            let mut state_of = Vec::new();
            let mut object_of = vec![u32::MAX; n];
            for (s, &r) in seen.iter().enumerate() {
                if r {
                    object_of[s] = state_of.len() as u32;
                    state_of.push(s as u32);
                }
            }
            let m = state_of.len();
            (Some(state_of), Some(object_of), m)
        };
        let obj = |s: u32| -> usize {
            match &object_of {
                None => s as usize,
                Some(o) => o[s as usize] as usize,
            }
        };
        let mut edges: Vec<(usize, usize)> = Vec::new();
        for &(a, b) in steps {
            if seen[a as usize] {
                edges.push((obj(a), obj(b)));
            }
        }
        let mut preorder = Preorder::from_relation(m, &edges).map_err(SystemError::Thin)?;
        drop(edges);
        if let Some(names) = names {
            let v: Vec<String> = (0..m)
                .map(|i| match &state_of {
                    None => names[i].clone(),
                    Some(s) => names[s[i] as usize].clone(),
                })
                .collect();
            preorder.set_names(Some(v)).map_err(SystemError::Thin)?;
        }
        let initial = ObjId::from_u32(obj(initial as u32) as u32);
        Ok(Mob {
            preorder,
            initial,
            state_of,
            object_of,
            n_system_states: n,
        })
    }

    /// A `Mob` whose every state is reachable and numbered as itself (the block model).
    pub(crate) fn from_complete(preorder: Preorder, initial: ObjId) -> Mob {
        let n = preorder.n_objects();
        Mob {
            preorder,
            initial,
            state_of: None,
            object_of: None,
            n_system_states: n,
        }
    }

    /// The system state of object `x`.
    pub fn state_of(&self, x: ObjId) -> usize {
        match &self.state_of {
            None => x.index(),
            Some(s) => s[x.index()] as usize,
        }
    }

    /// The object of system state `s`, or `None` when it is not reachable from `φ`.
    pub fn object_of(&self, s: usize) -> Option<ObjId> {
        if s >= self.n_system_states {
            return None;
        }
        match &self.object_of {
            None => Some(ObjId::from_u32(s as u32)),
            Some(o) => (o[s] != u32::MAX).then(|| ObjId::from_u32(o[s])),
        }
    }

    /// The number of states of the system (reachable or not).
    pub(crate) fn n_system_states(&self) -> usize {
        self.n_system_states
    }

    /// The number of generating transitions: distinct steps between reachable states, loops
    /// left out.
    pub fn n_generating(&self) -> usize {
        self.preorder.generating_edges().len()
    }
}

/// The full subcategory of `p` on the objects reachable from `x` ("Mob from `x`"), and the
/// objects of `p` it consists of (object `i` of the result is `members[i]`).
///
/// Complexity: `O(n + e)` plus building the sub-preorder.
pub fn from_object(p: &Preorder, x: ObjId) -> (Preorder, Vec<ObjId>) {
    let c = p.component(x);
    let mut members: Vec<ObjId> = p
        .reachable_components(c)
        .iter_ones()
        .flat_map(|d| p.members(d).iter().copied())
        .collect();
    members.sort_unstable();
    let mut index = vec![u32::MAX; p.n_objects()];
    for (i, m) in members.iter().enumerate() {
        index[m.index()] = i as u32;
    }
    // A generating edge leaving the up-set stays in it (its target is reachable too).
    let edges: Vec<(usize, usize)> = p
        .generating_edges()
        .iter()
        .filter(|(a, _)| index[a.index()] != u32::MAX)
        .map(|&(a, b)| (index[a.index()] as usize, index[b.index()] as usize))
        .collect();
    let mut q = Preorder::from_relation_with_budget(members.len(), &edges, u128::MAX)
        .expect("a sub-preorder of a valid preorder is valid");
    if let Some(names) = p.names() {
        let n: Vec<String> = members
            .iter()
            .map(|m| names[m.index()].to_string())
            .collect();
        q.set_names(Some(n)).expect("one name per member");
    }
    (q, members)
}
