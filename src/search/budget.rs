//! Search budgets: a node limit and a wall-clock deadline, shared by every search of this module.
//!
//! A search that runs out of budget stops and reports how far it got; callers turn that into the
//! answer "undecided" (exit status 3), never into a negative answer.

use std::time::{Duration, Instant};

/// Limits on a search.
#[derive(Debug, Clone, Copy, Default)]
pub struct Budget {
    /// The largest number of search nodes visited (`None`: no limit).
    pub max_nodes: Option<u64>,
    /// The wall-clock deadline (`None`: no limit).
    pub deadline: Option<Instant>,
}

impl Budget {
    /// No limits.
    pub fn unlimited() -> Self {
        Budget::default()
    }

    /// A budget of at most `max_nodes` nodes and `timeout` of wall-clock time.
    pub fn new(max_nodes: Option<u64>, timeout: Option<Duration>) -> Self {
        Budget {
            max_nodes,
            deadline: timeout.map(|t| Instant::now() + t),
        }
    }

    /// Whether a search that has visited `nodes` nodes must stop. The clock is read every
    /// 1024 nodes only.
    #[inline]
    pub fn exhausted(&self, nodes: u64) -> bool {
        if let Some(m) = self.max_nodes {
            if nodes >= m {
                return true;
            }
        }
        if nodes.is_multiple_of(1024) {
            if let Some(d) = self.deadline {
                return Instant::now() >= d;
            }
        }
        false
    }
}

/// How a search ended.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Completion {
    /// The whole search space was visited (or the caller asked to stop after a result).
    Complete,
    /// The budget ran out first.
    OutOfBudget,
}

/// Statistics of one search.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct SearchStats {
    /// Search nodes visited (choices tried).
    pub nodes: u64,
    /// Results found (leaves that passed every constraint).
    pub found: u64,
    /// How it ended.
    pub completion: Completion,
}
