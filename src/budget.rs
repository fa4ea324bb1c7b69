//! Budgets: a node (or step) limit and a wall-clock deadline, shared by every long computation
//! of the library (the searches, canonical forms, enumeration, the categories of mobility and
//! the gripper's exploration); `catcheck::search::budget` is the same module. A layer of its own
//! below all of them (it uses nothing of the crate).
//!
//! A search that runs out of budget stops and reports how far it got; callers turn that into the
//! answer "undecided" (exit status 3), never into a negative answer.

use std::cell::RefCell;
use std::rc::Rc;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::Arc;
use std::time::{Duration, Instant};

thread_local! {
    /// The stop flag of [`with_stop_flag`] on this thread, if one is installed.
    static STOP: RefCell<Option<Arc<AtomicBool>>> = const { RefCell::new(None) };
}

/// Runs `f` with `stop` as this thread's stop flag: once another thread sets it, every search
/// of this module that `f` runs on this thread ends as out of budget, as at a deadline (the
/// flag is read with the clock, every [`CLOCK_EVERY`] nodes and at every phase check
/// [`Budget::expired`]), and so does every read of a theory or table file on this thread (the
/// reading clock, `crate::theory::read_expired`, reads [`stop_requested`] too). The caller
/// knows it set the flag and says "interrupted" instead of "undecided". The Python bindings use this to let Ctrl-C stop a
/// search; the previous flag (if any) is restored afterwards, also when `f` panics.
pub fn with_stop_flag<T>(stop: Arc<AtomicBool>, f: impl FnOnce() -> T) -> T {
    struct Restore(Option<Arc<AtomicBool>>);
    impl Drop for Restore {
        fn drop(&mut self) {
            let prev = self.0.take();
            STOP.with(|s| *s.borrow_mut() = prev);
        }
    }
    let _restore = Restore(STOP.with(|s| s.borrow_mut().replace(stop)));
    f()
}

/// Whether this thread's stop flag ([`with_stop_flag`]) is set (`false` when none is
/// installed). For loops that read no [`Budget`], such as the reader's.
pub fn stop_requested() -> bool {
    STOP.with(|s| {
        s.borrow()
            .as_ref()
            .is_some_and(|f| f.load(Ordering::Relaxed))
    })
}

/// What a long computation tells the observer of its thread ([`set_observer`]) as it runs:
/// the command line turns it into its progress line; the library itself draws nothing.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[non_exhaustive]
pub enum Report<'a> {
    /// A phase begins (`colour refinement`, `search`, `re-check`).
    Phase(&'a str),
    /// The search nodes visited so far by the current search (reported when the clock is
    /// read: every [`CLOCK_EVERY`] nodes of [`Budget::exhausted`]).
    Nodes(u64),
}

/// The observer of [`set_observer`].
pub type Observer = Rc<dyn Fn(Report<'_>)>;

thread_local! {
    /// The observer of [`set_observer`] on this thread, if one is installed.
    static OBSERVER: RefCell<Option<Observer>> = const { RefCell::new(None) };
}

/// Installs `observer` (`None`: none) as the observer of the computations run on this thread,
/// returning the previous one. It is called with every [`report`]: phases as they begin, the
/// node count of a search when its clock is read, so that its cost is that of reading the
/// clock. Computations on other threads report nothing.
pub fn set_observer(observer: Option<Observer>) -> Option<Observer> {
    OBSERVER.with(|o| o.replace(observer))
}

/// Tells `r` to the observer of this thread ([`set_observer`]), if any.
#[cold]
#[inline(never)]
pub fn report(r: Report<'_>) {
    // A clone, so that the observer may install another one.
    let f = OBSERVER.with(|o| o.borrow().clone());
    if let Some(f) = f {
        f(r);
    }
}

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

    /// Whether a search that has visited `nodes` nodes must stop. The clock (and the stop flag
    /// of [`with_stop_flag`]) is read every [`CLOCK_EVERY`] nodes only (reading it costs about
    /// 25 ns, so this is cheap; a node costs at least its propagation).
    #[inline]
    pub fn exhausted(&self, nodes: u64) -> bool {
        if let Some(m) = self.max_nodes {
            if nodes >= m {
                return true;
            }
        }
        nodes.is_multiple_of(CLOCK_EVERY) && {
            report(Report::Nodes(nodes));
            self.expired()
        }
    }

    /// Whether the deadline has passed or the stop flag of [`with_stop_flag`] is set, reading
    /// the clock now. The phases that are not node loops (invariants, colour refinement,
    /// closures, table checks, candidate scans) call this every few thousand elementary steps
    /// (see [`Budget::tick`]), so that every phase stops close to the deadline.
    pub fn expired(&self) -> bool {
        if stop_requested() {
            return true;
        }
        self.deadline.is_some_and(|d| Instant::now() >= d)
    }

    /// Whether a phase loop at iteration `i` must stop: [`Budget::expired`], read every
    /// [`TICK_EVERY`] iterations only. For loops whose iterations cost a few nanoseconds.
    #[inline]
    pub fn tick(&self, i: u64) -> bool {
        i.is_multiple_of(TICK_EVERY) && self.expired()
    }

    /// Whether this budget can ever run out (a node limit, a deadline, or a stop flag
    /// installed on this thread).
    pub fn is_limited(&self) -> bool {
        self.max_nodes.is_some() || self.deadline.is_some() || STOP.with(|s| s.borrow().is_some())
    }
}

/// [`Budget::exhausted`] reads the clock every this many search nodes.
pub const CLOCK_EVERY: u64 = 64;

/// [`Budget::tick`] reads the clock every this many loop iterations.
pub const TICK_EVERY: u64 = 4096;

/// The default wall-clock budget of every command that can run long, in seconds
/// (`--timeout` overrides it; `--timeout 0` is no limit). GUIDE.md "Limits".
pub const DEFAULT_TIMEOUT_SECS: f64 = 600.0;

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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_stop_flag_ends_a_search_on_its_thread_only_while_installed() {
        let flag = Arc::new(AtomicBool::new(false));
        let b = Budget::unlimited();
        with_stop_flag(flag.clone(), || {
            assert!(!b.exhausted(1024));
            flag.store(true, Ordering::Relaxed);
            assert!(b.exhausted(1024));
            assert!(!b.exhausted(1025), "read every CLOCK_EVERY nodes only");
            assert!(b.expired(), "a phase check reads it at once");
            assert!(b.tick(0) && !b.tick(1));
            // Another thread has no flag.
            std::thread::scope(|s| s.spawn(|| assert!(!b.exhausted(1024))).join().unwrap());
        });
        assert!(!b.exhausted(1024), "removed after the call");
    }

    #[test]
    fn the_observer_hears_phases_and_the_nodes_at_each_clock_read_on_its_thread_only() {
        let heard = Rc::new(RefCell::new(Vec::new()));
        let h = heard.clone();
        let prev = set_observer(Some(Rc::new(move |r: Report<'_>| {
            h.borrow_mut().push(format!("{r:?}"))
        })));
        assert!(prev.is_none());
        report(Report::Phase("search"));
        let b = Budget::unlimited();
        for n in 1..=2 * CLOCK_EVERY {
            assert!(!b.exhausted(n));
        }
        std::thread::scope(|s| {
            s.spawn(|| report(Report::Phase("elsewhere")))
                .join()
                .unwrap()
        });
        assert!(set_observer(None).is_some());
        report(Report::Phase("after"));
        assert_eq!(
            *heard.borrow(),
            [
                "Phase(\"search\")".to_string(),
                format!("Nodes({CLOCK_EVERY})"),
                format!("Nodes({})", 2 * CLOCK_EVERY)
            ]
        );
    }

    #[test]
    fn a_deadline_is_seen_within_clock_every_nodes() {
        let b = Budget::new(None, Some(Duration::ZERO));
        assert!(b.expired());
        assert!(b.exhausted(CLOCK_EVERY));
        assert!(!b.exhausted(CLOCK_EVERY + 1));
        assert!(!Budget::unlimited().expired());
    }
}
