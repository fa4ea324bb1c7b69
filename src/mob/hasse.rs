//! The Hasse diagram of a skeleton (the poset of strongly connected components), for Graphviz.
//!
//! `d` covers `c` when `c < d` and nothing lies strictly between. A cover is always an edge of
//! the condensation (a path `c → ... → d` through another component would put it between), so
//! the covers of `c` are its condensation successors minus everything strictly above another
//! successor: one bitset union per condensation edge.
//!
//! Complexity: `O(e_c · k / 64)` for `k` components and `e_c` condensation edges.
//!
//! Example:
//! ```
//! use catcheck::core::Preorder;
//! use catcheck::mob::hasse::hasse_edges;
//! // 0 → 1 → 2 and 0 → 2: only the covers remain.
//! let p = Preorder::from_relation(3, &[(0, 1), (1, 2), (0, 2)]).unwrap();
//! let e = hasse_edges(&p);
//! assert_eq!(e.len(), 2);
//! ```

use super::MobError;
use crate::core::thin::Preorder;
use bitvec::prelude::*;
use std::fmt::Write;

/// The default largest skeleton drawn.
pub const DEFAULT_MAX_DOT: usize = 2_000;

/// The covering pairs `(c, d)` of the component poset (`c < d`, `d` reachable from `c`).
pub fn hasse_edges(p: &Preorder) -> Vec<(usize, usize)> {
    let k = p.n_components();
    let mut succ: Vec<Vec<usize>> = vec![Vec::new(); k];
    for &(a, b) in p.generating_edges() {
        let (ca, cb) = (p.component(a), p.component(b));
        if ca != cb {
            succ[ca].push(cb);
        }
    }
    let mut out = Vec::new();
    for (c, s) in succ.iter_mut().enumerate() {
        s.sort_unstable();
        s.dedup();
        let mut above: BitVec = bitvec![0; k];
        for &e in s.iter() {
            let mut r = p.reachable_components(e).to_bitvec();
            r.set(e, false);
            above |= r;
        }
        for &d in s.iter() {
            if !above[d] {
                out.push((c, d));
            }
        }
    }
    out
}

fn esc(s: &str) -> String {
    s.replace('\\', "\\\\").replace('"', "\\\"")
}

/// The Hasse diagram of the skeleton of `p` in DOT; each node is a component, labelled by a
/// member's name and the component's size; refused when the skeleton has more than `max`
/// objects.
pub fn to_dot(p: &Preorder, title: &str, max: usize) -> Result<String, MobError> {
    let k = p.n_components();
    if k > max {
        return Err(MobError::TooLargeToDraw { objects: k, max });
    }
    let mut s = String::new();
    let _ = writeln!(s, "digraph \"{}\" {{", esc(title));
    let _ = writeln!(s, "  rankdir=BT;\n  node [shape=box];");
    for c in 0..k {
        let m = p.members(c);
        let label = if m.len() == 1 {
            p.object_name(m[0]).into_owned()
        } else {
            format!("{} (+{} isomorphic)", p.object_name(m[0]), m.len() - 1)
        };
        let _ = writeln!(s, "  c{c} [label=\"{}\"];", esc(&label));
    }
    for (c, d) in hasse_edges(p) {
        let _ = writeln!(s, "  c{c} -> c{d};");
    }
    s.push_str("}\n");
    Ok(s)
}
