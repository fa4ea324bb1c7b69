//! A plain iterative backtracking driver over variables with candidate lists, used by the
//! searches that need no propagation (monotone maps, maps of posets, natural transformations).
//!
//! Iterative so that thousands of variables cannot overflow the stack.

use super::budget::{Budget, Completion, SearchStats};

/// The "unassigned" value.
pub const UNSET: u32 = u32::MAX;

/// Assigns the variables in `order` one by one. `cands(var, assignment)` returns the values
/// of `var` consistent with the variables assigned so far (the others are [`UNSET`]); `visit`
/// is called with each complete assignment and returns whether to go on.
///
/// Complexity: the number of nodes times the cost of `cands`.
pub fn backtrack(
    n_vars: usize,
    order: &[usize],
    mut cands: impl FnMut(usize, &[u32]) -> Vec<u32>,
    budget: &Budget,
    mut visit: impl FnMut(&[u32]) -> bool,
) -> SearchStats {
    let mut stats = SearchStats {
        nodes: 0,
        found: 0,
        completion: Completion::Complete,
    };
    let mut val = vec![UNSET; n_vars];
    let mut frames: Vec<(Vec<u32>, usize)> = Vec::new();
    let mut descend = true;
    loop {
        if descend {
            let i = frames.len();
            if i == order.len() {
                stats.found += 1;
                if !visit(&val) {
                    return stats;
                }
                descend = false;
            } else {
                let c = cands(order[i], &val);
                frames.push((c, 0));
                descend = false;
            }
            continue;
        }
        let depth = frames.len();
        let Some((c, next)) = frames.last_mut() else {
            return stats;
        };
        let var = order[depth - 1];
        if *next < c.len() {
            val[var] = c[*next];
            *next += 1;
            stats.nodes += 1;
            if budget.exhausted(stats.nodes) {
                stats.completion = Completion::OutOfBudget;
                return stats;
            }
            descend = true;
        } else {
            val[var] = UNSET;
            frames.pop();
        }
    }
}
