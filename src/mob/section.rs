//! Definition 9 (control): sections `s: Mob_{φ_0} → Mob_φ` of a projection, `P_0 ∘ s = Id`.
//!
//! A section picks, for each object `ρ` of the part, a composite state in the fibre
//! `P^{-1}(ρ)`, monotonically. Between thin categories monotonicity on the part's generating
//! edges suffices (its order is their reflexive-transitive closure, the composite's is
//! transitive), and two states of one fibre in the same strongly connected component of the
//! composite are interchangeable for every constraint. So the search runs over *classes*
//! (fibre ∩ component), each with its multiplicity, and the number of sections is the sum over
//! class assignments of the product of the multiplicities: exact, as a big integer, however large
//! the fibres. The search is backtracking in breadth-first order of the part's generating graph,
//! checking each choice against the neighbours already assigned, after arc consistency (AC-3) on the
//! generating edges. It stops after `max_nodes` assignments and then reports a lower bound.
//!
//! The section returned is re-checked: by the core ([`check_monotone`]) for being a functor, and
//! for `P ∘ s = Id` by comparing object maps (the identity on the nose is a plain equality).
//!
//! Arguments: the composite's `Mob` `c`, the part's `Mob` `r`, the projection `p: c → r`, a
//! node budget. Returns: [`Sections`] (one re-checkable section, the exact count or a lower
//! bound, or the part object with an empty fibre).
//!
//! Complexity: exponential in the worst case (it is a constraint satisfaction problem), bounded
//! by `max_nodes`; `O(k·d)` per node for `k` part objects and domain size `d`.
//!
//! Example:
//! ```
//! use catcheck::core::{MonotoneMap, ObjId, Preorder};
//! use catcheck::mob::section::{check_section, sections};
//! // The composite a ⇄ b → c projects onto the part x → y (a, b ↦ x; c ↦ y).
//! let c = Preorder::from_relation(3, &[(0, 1), (1, 0), (1, 2)]).unwrap();
//! let r = Preorder::from_relation(2, &[(0, 1)]).unwrap();
//! let o = ObjId::from_u32;
//! let p = MonotoneMap { objects: vec![o(0), o(0), o(1)] };
//! let s = sections(&c, &r, &p, 1000);
//! assert_eq!(s.count, 2u32.into()); // s(x) = a or b, s(y) = c
//! assert!(check_section(&c, &r, &p, s.example.as_ref().unwrap()).is_ok());
//! ```

use crate::core::ids::ObjId;
use crate::core::thin::Preorder;
use crate::core::thin_functor::{check_monotone, MonotoneMap};
use num_bigint::BigUint;
use num_traits::{One, Zero};
use std::fmt;

/// Why a map is not a section of a projection.
#[derive(Debug, Clone, PartialEq, Eq)]
#[non_exhaustive]
pub enum SectionError {
    /// It is not a functor (the core's counterexample).
    NotAFunctor(String),
    /// `P ∘ s` is not the identity at this object of the robot's `Mob`.
    NotIdentityAt(String),
}

impl fmt::Display for SectionError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            SectionError::NotAFunctor(m) => write!(f, "not a functor: {m}"),
            SectionError::NotIdentityAt(x) => write!(f, "P∘s is not the identity at {x}"),
        }
    }
}

impl std::error::Error for SectionError {}

/// The outcome of the search for sections.
#[derive(Debug, Clone)]
pub struct Sections {
    /// One section, re-checked.
    pub example: Option<MonotoneMap>,
    /// The number of sections found (all of them when `complete`).
    pub count: BigUint,
    /// Whether the search finished.
    pub complete: bool,
    /// Search nodes visited.
    pub nodes: u64,
    /// A part object that is the image of no composite state, if any.
    pub empty_fibre: Option<ObjId>,
}

/// The search is not attempted for parts with more objects than this (its recursion is one
/// level per part object).
pub(crate) const MAX_PART_OBJECTS: usize = 20_000;

#[derive(Clone, Copy)]
struct Class {
    comp: usize,
    rep: ObjId,
    mult: usize,
}

/// Searches the sections of `p: c → r`.
pub fn sections(c: &Preorder, r: &Preorder, p: &MonotoneMap, max_nodes: u64) -> Sections {
    let k = r.n_objects();
    // Classes of each fibre.
    let mut doms: Vec<Vec<Class>> = vec![Vec::new(); k];
    for x in c.objects() {
        let rho = p.objects[x.index()].index();
        let comp = c.component(x);
        match doms[rho].iter_mut().find(|cl| cl.comp == comp) {
            Some(cl) => cl.mult += 1,
            None => doms[rho].push(Class {
                comp,
                rep: x,
                mult: 1,
            }),
        }
    }
    let none = |nodes| Sections {
        example: None,
        count: BigUint::zero(),
        complete: true,
        nodes,
        empty_fibre: None,
    };
    if k > MAX_PART_OBJECTS {
        return Sections {
            complete: false,
            ..none(0)
        };
    }
    if let Some(rho) = (0..k).find(|&i| doms[i].is_empty()) {
        return Sections {
            empty_fibre: Some(ObjId::from_u32(rho as u32)),
            ..none(0)
        };
    }
    // Generating edges of r, both directions.
    let mut out_n: Vec<Vec<usize>> = vec![Vec::new(); k];
    let mut in_n: Vec<Vec<usize>> = vec![Vec::new(); k];
    for &(a, b) in r.generating_edges() {
        out_n[a.index()].push(b.index());
        in_n[b.index()].push(a.index());
    }
    // AC-3.
    let ok = |a: &Class, b: &Class| c.component_le(a.comp, b.comp);
    let mut queue: Vec<(usize, usize)> = r
        .generating_edges()
        .iter()
        .flat_map(|&(a, b)| [(a.index(), b.index()), (b.index(), a.index())])
        .collect();
    while let Some((x, y)) = queue.pop() {
        // Revise x against y: is x → y a generating edge, or y → x?
        let fwd = out_n[x].contains(&y);
        let bwd = in_n[x].contains(&y);
        let before = doms[x].len();
        let dy = doms[y].clone();
        doms[x].retain(|a| dy.iter().any(|b| (!fwd || ok(a, b)) && (!bwd || ok(b, a))));
        if doms[x].is_empty() {
            return none(0);
        }
        if doms[x].len() != before {
            for &z in out_n[x].iter().chain(in_n[x].iter()) {
                if z != y {
                    queue.push((z, x));
                }
            }
        }
    }
    // Variable order: breadth-first over the undirected generating graph.
    let mut order = Vec::with_capacity(k);
    let mut seen = vec![false; k];
    for s in 0..k {
        if seen[s] {
            continue;
        }
        seen[s] = true;
        let start = order.len();
        order.push(s);
        let mut h = start;
        while h < order.len() {
            let v = order[h];
            h += 1;
            for &w in out_n[v].iter().chain(in_n[v].iter()) {
                if !seen[w] {
                    seen[w] = true;
                    order.push(w);
                }
            }
        }
    }
    let mut st = Search {
        c,
        doms: &doms,
        out_n: &out_n,
        in_n: &in_n,
        order: &order,
        assign: vec![usize::MAX; k],
        count: BigUint::zero(),
        nodes: 0,
        max_nodes,
        aborted: false,
        example: None,
    };
    st.go(0, BigUint::one());
    let example = st.example.take().map(|a: Vec<usize>| MonotoneMap {
        objects: a
            .iter()
            .enumerate()
            .map(|(rho, &ci)| doms[rho][ci].rep)
            .collect(),
    });
    Sections {
        example,
        count: st.count,
        complete: !st.aborted,
        nodes: st.nodes,
        empty_fibre: None,
    }
}

struct Search<'a> {
    c: &'a Preorder,
    doms: &'a [Vec<Class>],
    out_n: &'a [Vec<usize>],
    in_n: &'a [Vec<usize>],
    order: &'a [usize],
    assign: Vec<usize>,
    count: BigUint,
    nodes: u64,
    max_nodes: u64,
    aborted: bool,
    example: Option<Vec<usize>>,
}

impl Search<'_> {
    fn consistent(&self, v: usize, ci: usize) -> bool {
        let a = self.doms[v][ci].comp;
        self.out_n[v].iter().all(|&w| {
            let j = self.assign[w];
            j == usize::MAX || self.c.component_le(a, self.doms[w][j].comp)
        }) && self.in_n[v].iter().all(|&w| {
            let j = self.assign[w];
            j == usize::MAX || self.c.component_le(self.doms[w][j].comp, a)
        })
    }

    fn go(&mut self, depth: usize, weight: BigUint) {
        if self.aborted {
            return;
        }
        if depth == self.order.len() {
            self.count += weight;
            if self.example.is_none() {
                self.example = Some(self.assign.clone());
            }
            return;
        }
        let v = self.order[depth];
        for ci in 0..self.doms[v].len() {
            if self.nodes >= self.max_nodes {
                self.aborted = true;
                return;
            }
            self.nodes += 1;
            if self.consistent(v, ci) {
                self.assign[v] = ci;
                let w = &weight * BigUint::from(self.doms[v][ci].mult);
                self.go(depth + 1, w);
                self.assign[v] = usize::MAX;
                if self.aborted {
                    return;
                }
            }
        }
    }
}

/// Re-checks a section: `s` is a functor `r → c` (by the core) and `p ∘ s = Id_r`.
pub fn check_section(
    c: &Preorder,
    r: &Preorder,
    p: &MonotoneMap,
    s: &MonotoneMap,
) -> Result<(), SectionError> {
    if let Some(v) = check_monotone(r, c, s, 1).first() {
        return Err(SectionError::NotAFunctor(v.describe(r, c, s)));
    }
    for rho in r.objects() {
        let x = s.objects[rho.index()];
        if p.objects.get(x.index()) != Some(&rho) {
            return Err(SectionError::NotIdentityAt(r.object_name(rho).into_owned()));
        }
    }
    Ok(())
}
