//! The one call of `catcheck functors`: the functor search between explicit categories
//! ([`super::functors::search`]) or between preorders ([`super::thin::monotone_maps`]), counted,
//! its first functor kept, stopped at the first functor or at a limit of the count, and, when
//! the answer is not a whole one, the reason in words (docs/semantics.md section 2).
//!
//! Design: the caller sees every functor as it is found ([`find_functors`]'s `each`, which may
//! print it, or stop the search by returning `false`); everything else the command reports is
//! in the [`FunctorsFound`] returned. Every functor handed out was re-checked by the kernel
//! inside the search it wraps.

use super::functors::{search, Constraints};
use super::thin::{monotone_maps, ThinConstraints};
use super::{Budget, Completion, SearchError};
use crate::core::thin_functor::MonotoneMap;
use crate::core::{Category, Functor, Preorder};

/// What the search is asked for.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum FindMode {
    /// The first functor found.
    First,
    /// Every functor (each handed to the caller as found).
    All,
    /// The number of functors.
    Count,
}

impl FindMode {
    /// The mode's name, as `--json` reports it: `first`, `all` or `count`.
    pub fn name(self) -> &'static str {
        match self {
            FindMode::First => "first",
            FindMode::All => "all",
            FindMode::Count => "count",
        }
    }
}

/// The two categories searched between, with the constraints of the search.
#[derive(Clone, Copy, Debug)]
pub enum FindPair<'a> {
    /// Functors between explicit categories.
    Explicit(&'a Category, &'a Category, &'a Constraints),
    /// Monotone maps between preorders.
    Thin(&'a Preorder, &'a Preorder, &'a ThinConstraints),
}

/// A functor as the search hands it to the caller.
#[derive(Clone, Copy, Debug)]
pub enum Found<'a> {
    /// A functor between explicit categories.
    Explicit(&'a Functor),
    /// A monotone map between preorders.
    Thin(&'a MonotoneMap),
}

impl Found<'_> {
    /// The functor, owned.
    pub fn owned(self) -> FoundMap {
        match self {
            Found::Explicit(f) => FoundMap::Explicit(f.clone()),
            Found::Thin(f) => FoundMap::Thin(f.clone()),
        }
    }
}

/// A functor found, owned.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum FoundMap {
    /// A functor between explicit categories.
    Explicit(Functor),
    /// A monotone map between preorders.
    Thin(MonotoneMap),
}

/// What [`find_functors`] found: how many, the first, and how the search ended.
#[derive(Clone, Debug)]
pub struct FunctorsFound {
    /// What was asked.
    pub mode: FindMode,
    /// How many functors were found (with [`FindMode::First`]: 0 or 1).
    pub found: u64,
    /// The first functor found.
    pub first: Option<FoundMap>,
    /// Whether the count reached the limit given and the search stopped there.
    pub hit_limit: bool,
    /// Whether the search went through or its budget ran out.
    pub completion: Completion,
    /// The search nodes visited.
    pub nodes: u64,
    /// Why the answer is not a whole one (a lower bound of the count, or no functor found),
    /// when it is not: the limit that stopped it named ([`Budget::name_limit`]), or the
    /// exhausted search that found none.
    pub reason: Option<String>,
}

impl FunctorsFound {
    /// Whether the search went through: every functor counted (or the first found).
    pub fn complete(&self) -> bool {
        self.completion == Completion::Complete && (!self.hit_limit || self.mode == FindMode::First)
    }

    /// Whether the answer is undecided: a count or listing that did not go through, or no
    /// functor found by a search that did not go through.
    pub fn undecided(&self) -> bool {
        !(self.complete() || self.mode == FindMode::First && self.found > 0)
    }
}

/// Searches the functors of `pair` within `budget` as `mode` asks: the first, or every one
/// (`All`, `Count`) up to `limit` functors (none: no limit). `each` is handed each functor as
/// it is found with its index; returning `false` stops the search (the result then says how
/// far it went). A `section_of` constraint that is not a functor the other way is
/// [`SearchError::SectionNotAFunctor`].
pub fn find_functors(
    pair: FindPair<'_>,
    mode: FindMode,
    limit: Option<u64>,
    budget: &Budget,
    mut each: impl FnMut(u64, Found<'_>) -> bool,
) -> Result<FunctorsFound, SearchError> {
    let cap = limit.unwrap_or(u64::MAX);
    let mut found = 0u64;
    let mut first = None;
    let mut hit_limit = false;
    let mut visit = |f: Found<'_>| {
        first.get_or_insert_with(|| f.owned());
        found += 1;
        if !each(found - 1, f) {
            return false;
        }
        if found >= cap {
            hit_limit = true;
            return false;
        }
        mode != FindMode::First
    };
    let stats = match pair {
        FindPair::Explicit(c, d, cons) => {
            search(c, d, cons, budget, |f| visit(Found::Explicit(f)))?
        }
        FindPair::Thin(p, q, cons) => monotone_maps(p, q, cons, budget, |f| visit(Found::Thin(f)))?,
    };
    let mut result = FunctorsFound {
        mode,
        found,
        first,
        hit_limit,
        completion: stats.completion,
        nodes: stats.nodes,
        reason: None,
    };
    let complete = result.complete();
    let nodes = result.nodes;
    result.reason = match mode {
        FindMode::Count | FindMode::All if !complete => Some(if hit_limit {
            format!("stopped at --limit {cap}")
        } else {
            budget.name_limit(&format!("search budget exhausted after {nodes} nodes"))
        }),
        FindMode::First if found == 0 => Some(if complete {
            format!("exhausted search: no such functor ({nodes} nodes)")
        } else {
            budget.name_limit(&format!(
                "search budget exhausted after {nodes} nodes without finding one"
            ))
        }),
        _ => None,
    };
    Ok(result)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::construct::cyclic_group;

    fn z(n: usize) -> Category {
        cyclic_group(n).expect("a cyclic group")
    }

    /// The homomorphisms `Z4 → Z2`: two, counted whole, each handed out once, in order.
    #[test]
    fn counts_every_functor_and_hands_each_out() {
        let (c, d) = (z(4), z(2));
        let cons = Constraints::default();
        let mut seen = Vec::new();
        let found = find_functors(
            FindPair::Explicit(&c, &d, &cons),
            FindMode::Count,
            None,
            &Budget::unlimited(),
            |i, _| {
                seen.push(i);
                true
            },
        )
        .expect("the search runs");
        assert_eq!(found.found, 2);
        assert_eq!(seen, [0, 1]);
        assert!(found.complete() && !found.undecided());
        assert_eq!(found.reason, None);
        assert!(found.first.is_some());
    }

    /// A count stopped at its limit is a lower bound, undecided, with the limit as its reason;
    /// the first functor alone is a whole answer.
    #[test]
    fn a_limit_makes_a_lower_bound_and_the_first_is_whole() {
        let (c, d) = (z(4), z(2));
        let cons = Constraints::default();
        let bud = Budget::unlimited();
        let pair = FindPair::Explicit(&c, &d, &cons);
        let count = find_functors(pair, FindMode::Count, Some(1), &bud, |_, _| true).unwrap();
        assert!(count.hit_limit && !count.complete() && count.undecided());
        assert_eq!(count.reason.as_deref(), Some("stopped at --limit 1"));
        let first = find_functors(pair, FindMode::First, None, &bud, |_, _| true).unwrap();
        assert_eq!((first.found, first.undecided()), (1, false));
        assert_eq!(first.reason, None);
    }

    /// The one homomorphism `Z2 → Z3` is the trivial one, not faithful: the search for a
    /// faithful functor is exhausted, and says so.
    #[test]
    fn an_exhausted_search_says_none() {
        let (c, d) = (z(2), z(3));
        let cons = Constraints {
            faithful: true,
            ..Constraints::default()
        };
        let found = find_functors(
            FindPair::Explicit(&c, &d, &cons),
            FindMode::First,
            None,
            &Budget::unlimited(),
            |_, _| true,
        )
        .unwrap();
        assert_eq!(found.found, 0);
        assert!(!found.undecided());
        let reason = found.reason.unwrap();
        assert!(
            reason.starts_with("exhausted search: no such functor ("),
            "{reason}"
        );
    }
}
