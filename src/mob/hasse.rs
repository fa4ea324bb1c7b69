//! The Hasse diagram of a skeleton (the poset of strongly connected components), in DOT for
//! Graphviz. The covering pairs come from [`crate::hasse::covers`], the one cover routine of the
//! library; this module only draws them.
//!
//! Example:
//! ```
//! use catcheck::core::Preorder;
//! use catcheck::mob::hasse::to_dot;
//! // 0 → 1 → 2 and 0 → 2: only the covers are drawn.
//! let p = Preorder::from_relation(3, &[(0, 1), (1, 2), (0, 2)]).unwrap();
//! let dot = to_dot(&p, "chain", 10).unwrap();
//! assert_eq!(dot.matches(" -> ").count(), 2);
//! ```

use super::MobError;
use crate::core::thin::Preorder;
use std::fmt::Write;

/// The default largest skeleton drawn.
pub const DEFAULT_MAX_DOT: usize = 2_000;

/// The covering pairs `(c, d)` of the component poset (`c < d`), in lexicographic order (the
/// order the drawing lists them).
fn sorted_covers(p: &Preorder) -> Vec<(usize, usize)> {
    let mut e: Vec<(usize, usize)> = crate::hasse::covers(p).pairs().collect();
    e.sort_unstable();
    e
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
    for (c, d) in sorted_covers(p) {
        let _ = writeln!(s, "  c{c} -> c{d};");
    }
    s.push_str("}\n");
    Ok(s)
}
