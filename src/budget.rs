//! Budgets: a node (or step) limit, a wall-clock deadline, a stop flag and the progress
//! observers, shared by every long computation of the library (the searches, canonical forms,
//! enumeration, the categories of mobility, the gripper's exploration and the readers of theory
//! and table files); `catcheck::search::budget` is the same module. A layer of its own below all
//! of them (it uses nothing of the crate but the byte counter of `crate::memory`).
//!
//! A search that runs out of budget stops and reports how far it got; callers turn that into the
//! answer "undecided" (exit status 3), never into a negative answer.
//!
//! Design decisions:
//! - Limits are a value, [`Budget`], passed to each call (in the style of regex-automata's
//!   `Config`: built with `with_*` methods, cheap to clone). There are no thread-local limits:
//!   two computations on one thread with different budgets do not see each other's limits, and a
//!   worker thread handed a budget sees its stop flag.
//! - The hot path ([`Budget::exhausted`], [`Budget::tick`]) reads plain fields: the clock, the
//!   stop flag (one relaxed atomic load) and the node observer only every [`CLOCK_EVERY`] nodes
//!   or [`TICK_EVERY`] steps.
//! - The observers are `Send + Sync` so that a budget can go to worker threads; the command
//!   line's observer draws on its own thread only (`src/cli/watch.rs`).
//! - A budget knows the limits it was given ([`Budget::timeout`], [`Budget::max_nodes`],
//!   [`Budget::max_states`], [`Budget::max_memory`]) and says which one stopped a computation,
//!   by its flag ([`Budget::stopped_by`]: `the time limit (--timeout 1 s)`, `the memory limit
//!   (--max-memory 1G)`, `interrupted`), so that every undecided message can name it.
//! - The state limit lives here only: the computations that build state spaces (the categories
//!   of mobility, the gripper's exploration) read [`Budget::states_limit`], which is
//!   [`Budget::max_states`] or [`DEFAULT_MAX_STATES`] when unset.
//! - The memory limit is a limit of the call like the others: [`Budget::expired`] (the periodic
//!   check, every [`CLOCK_EVERY`] nodes or [`TICK_EVERY`] steps, so no cost per node) compares
//!   the heap bytes in use, as the counting allocator of `crate::memory` counts them, with
//!   [`MEMORY_STOP_NUM`]/[`MEMORY_STOP_DEN`] of the budget's limit, and stops the computation
//!   (undecided) once they pass it; the rest of the limit is left for the allocations between
//!   two checks and for writing the answer. The count is of the whole process, not of the one
//!   call. The process-wide allocator stays the backstop: a single allocation that would pass
//!   its limit (`--max-memory`) ends the process with exit status 3.
//! - Without the counting allocator as the global allocator (a library user who did not
//!   install `catcheck::memory::Budget`) the bytes in use are unknown, and
//!   [`Budget::with_max_memory`] refuses a limit ([`MemoryNotCounted`]) rather than pretend to
//!   enforce it.

use std::cell::Cell;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::Arc;
use std::time::{Duration, Instant};

/// What a long computation tells the observer of its budget ([`Budget::with_observer`]) as it
/// runs: the command line turns it into its progress line; the library itself draws nothing.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[non_exhaustive]
pub enum Report<'a> {
    /// A phase begins (`colour refinement`, `search`, `re-check`).
    Phase(&'a str),
    /// The search nodes visited so far by the current search (reported when the clock is
    /// read: every [`CLOCK_EVERY`] nodes of [`Budget::exhausted`]).
    Nodes(u64),
}

/// The observer of the computations run with a budget ([`Budget::with_observer`]).
pub type Observer = Arc<dyn Fn(Report<'_>) + Send + Sync>;

/// How far a read has got, told to the read observer of its budget
/// ([`Budget::with_read_observer`]): the command line turns it into its progress line (the
/// reader itself draws nothing). `crate::theory::ReadReport` is the same type.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[non_exhaustive]
pub enum ReadReport<'a> {
    /// The reading of the file (its name as errors say it) begins.
    File(&'a str),
    /// Bytes read from the file so far, of its size when it is a regular file (every 1 MiB).
    Read {
        /// Bytes read.
        done: u64,
        /// The file's size, if known.
        total: Option<u64>,
    },
    /// Bytes of the text parsed as JSON so far, of the text's length (every 1024 values).
    Parsed {
        /// About this many bytes parsed.
        done: u64,
        /// The text's length.
        total: u64,
    },
    /// The JSON is parsed; its entries are being built (and resolved).
    Entries,
}

/// The observer of the reads run with a budget ([`Budget::with_read_observer`]).
pub type ReadObserver = Arc<dyn Fn(ReadReport<'_>) + Send + Sync>;

/// The limits of one call: a node limit, a wall-clock deadline, a stop flag, the progress
/// observers, and (for the messages and the commands that have them) a state limit and a
/// memory limit. Cheap to clone (two `Arc`s at most).
///
/// ```
/// use catcheck::budget::Budget;
/// use std::sync::{atomic::AtomicBool, Arc};
/// use std::time::Duration;
///
/// let stop = Arc::new(AtomicBool::new(false));
/// let b = Budget::unlimited()
///     .with_timeout(Some(Duration::from_secs(5)))
///     .with_max_nodes(Some(1_000_000))
///     .with_stop(stop.clone());
/// assert!(!b.expired());
/// stop.store(true, std::sync::atomic::Ordering::Relaxed);
/// assert!(b.expired());
/// assert_eq!(b.stopped_by(), "interrupted");
/// ```
#[derive(Clone, Default)]
pub struct Budget {
    /// The largest number of search nodes visited (`None`: no limit).
    pub max_nodes: Option<u64>,
    /// The wall-clock deadline (`None`: no limit).
    pub deadline: Option<Instant>,
    /// The stop flag: once set (by another thread, or a signal handler), every computation run
    /// with this budget ends as out of budget at its next look at the clock. The caller knows
    /// it set the flag and says "interrupted" instead of "undecided".
    pub stop: Option<Arc<AtomicBool>>,
    /// The timeout the deadline was made of ([`Budget::with_timeout`]), to name it.
    pub timeout: Option<Duration>,
    /// The state limit (`--max-states`): the largest state space a computation builds
    /// (`None`: [`DEFAULT_MAX_STATES`], see [`Budget::states_limit`]).
    pub max_states: Option<usize>,
    /// The memory limit (`--max-memory`, bytes), set by [`Budget::with_max_memory`] only.
    max_memory: Option<usize>,
    /// Set when the memory limit stopped a computation, shared by the clones of the budget:
    /// [`Budget::stopped_by`] names it after the memory is given back.
    memory_hit: Arc<AtomicBool>,
    /// The observer of phases and node counts.
    pub observer: Option<Observer>,
    /// The observer of reads.
    pub read_observer: Option<ReadObserver>,
}

impl std::fmt::Debug for Budget {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Budget")
            .field("max_nodes", &self.max_nodes)
            .field("deadline", &self.deadline)
            .field("stop", &self.stop)
            .field("timeout", &self.timeout)
            .field("max_states", &self.max_states)
            .field("max_memory", &self.max_memory)
            .field("memory_hit", &self.memory_hit.load(Ordering::Relaxed))
            .field("observer", &self.observer.is_some())
            .field("read_observer", &self.read_observer.is_some())
            .finish()
    }
}

impl Budget {
    /// No limits.
    pub fn unlimited() -> Self {
        Budget::default()
    }

    /// A budget of at most `max_nodes` nodes and `timeout` of wall-clock time (from now).
    pub fn new(max_nodes: Option<u64>, timeout: Option<Duration>) -> Self {
        Budget::unlimited()
            .with_max_nodes(max_nodes)
            .with_timeout(timeout)
    }

    /// This budget with the node limit `max_nodes`.
    pub fn with_max_nodes(mut self, max_nodes: Option<u64>) -> Self {
        self.max_nodes = max_nodes;
        self
    }

    /// This budget with a deadline `timeout` from now (`None`: none).
    pub fn with_timeout(mut self, timeout: Option<Duration>) -> Self {
        self.timeout = timeout;
        self.deadline = timeout.map(|t| Instant::now() + t);
        self
    }

    /// This budget with the deadline `deadline` (`None`: none); its timeout is not known.
    pub fn with_deadline(mut self, deadline: Option<Instant>) -> Self {
        self.deadline = deadline;
        self
    }

    /// This budget with the stop flag `stop`.
    pub fn with_stop(mut self, stop: Arc<AtomicBool>) -> Self {
        self.stop = Some(stop);
        self
    }

    /// This budget with the state limit `max_states` (`--max-states`; `None`:
    /// [`DEFAULT_MAX_STATES`]).
    pub fn with_max_states(mut self, max_states: Option<usize>) -> Self {
        self.max_states = max_states;
        self
    }

    /// The state limit of the computations run with this budget: [`Budget::max_states`], or
    /// [`DEFAULT_MAX_STATES`] when unset.
    pub fn states_limit(&self) -> usize {
        self.max_states.unwrap_or(DEFAULT_MAX_STATES)
    }

    /// This budget with the memory limit `max_memory` (`--max-memory`, bytes; `None`: none):
    /// its periodic check stops a computation once the heap bytes in use pass
    /// [`MEMORY_STOP_NUM`]/[`MEMORY_STOP_DEN`] of it (see the module). Refused
    /// ([`MemoryNotCounted`]) when the counting allocator `catcheck::memory::Budget` is not the
    /// global allocator of the process: the bytes in use are not known then.
    ///
    /// ```
    /// use catcheck::budget::Budget;
    /// // A doctest does not install the counting allocator: the limit is refused, not ignored.
    /// assert!(Budget::unlimited().with_max_memory(Some(1 << 30)).is_err());
    /// assert!(Budget::unlimited().with_max_memory(None).is_ok());
    /// ```
    pub fn with_max_memory(mut self, max_memory: Option<usize>) -> Result<Self, MemoryNotCounted> {
        if max_memory.is_some() && crate::memory::in_use().is_none() {
            return Err(MemoryNotCounted);
        }
        self.max_memory = max_memory;
        Ok(self)
    }

    /// Whether the memory limit has stopped a computation run with this budget (or a clone of
    /// it), as [`Budget::over_memory`] found; without reading the bytes in use again.
    pub fn memory_stopped(&self) -> bool {
        self.max_memory.is_some() && self.memory_hit.load(Ordering::Relaxed)
    }

    /// The memory limit of this budget (`--max-memory`, bytes), if any.
    pub fn max_memory(&self) -> Option<usize> {
        self.max_memory
    }

    /// This budget with the observer of phases and node counts `observer`.
    pub fn with_observer(mut self, observer: Option<Observer>) -> Self {
        self.observer = observer;
        self
    }

    /// This budget with the observer of reads `observer`.
    pub fn with_read_observer(mut self, observer: Option<ReadObserver>) -> Self {
        self.read_observer = observer;
        self
    }

    /// This budget's time limit, stop flag and observers, without its node limit: for a phase
    /// that counts steps of its own.
    pub fn clock_only(&self) -> Self {
        Budget {
            max_nodes: None,
            ..self.clone()
        }
    }

    /// Whether a search that has visited `nodes` nodes must stop. The clock (and the stop flag)
    /// is read every [`CLOCK_EVERY`] nodes only (reading it costs about 25 ns, so this is
    /// cheap; a node costs at least its propagation).
    #[inline]
    pub fn exhausted(&self, nodes: u64) -> bool {
        if let Some(m) = self.max_nodes {
            if nodes >= m {
                return true;
            }
        }
        nodes.is_multiple_of(CLOCK_EVERY) && self.clock_read(nodes)
    }

    /// The clock read of [`Budget::exhausted`]: the node count to the observer, then
    /// [`Budget::expired`].
    #[inline(never)]
    fn clock_read(&self, nodes: u64) -> bool {
        if let Some(o) = &self.observer {
            o(Report::Nodes(nodes));
        }
        self.expired()
    }

    /// Whether the deadline has passed or the stop flag is set, reading the clock now. The
    /// phases that are not node loops (invariants, colour refinement, closures, table checks,
    /// candidate scans) call this every few thousand elementary steps (see [`Budget::tick`]),
    /// so that every phase stops close to the deadline.
    pub fn expired(&self) -> bool {
        self.stopped() || self.deadline.is_some_and(|d| Instant::now() >= d) || self.over_memory()
    }

    /// Whether the memory limit has stopped a computation run with this budget, reading the
    /// bytes in use now (see the module): once it has, it stays so.
    pub fn over_memory(&self) -> bool {
        let Some(limit) = self.max_memory else {
            return false;
        };
        if self.memory_hit.load(Ordering::Relaxed) {
            return true;
        }
        let stop_at = limit / MEMORY_STOP_DEN * MEMORY_STOP_NUM;
        let over = crate::memory::in_use().is_some_and(|used| used > stop_at);
        if over {
            self.memory_hit.store(true, Ordering::Relaxed);
        }
        over
    }

    /// Whether the stop flag is set.
    pub fn stopped(&self) -> bool {
        self.stop
            .as_ref()
            .is_some_and(|f| f.load(Ordering::Relaxed))
    }

    /// Whether a phase loop at iteration `i` must stop: [`Budget::expired`], read every
    /// [`TICK_EVERY`] iterations only. For loops whose iterations cost a few nanoseconds.
    #[inline]
    pub fn tick(&self, i: u64) -> bool {
        i.is_multiple_of(TICK_EVERY) && self.expired()
    }

    /// Whether this budget can ever run out (a node limit, a deadline, a stop flag or a memory
    /// limit).
    pub fn is_limited(&self) -> bool {
        self.max_nodes.is_some()
            || self.deadline.is_some()
            || self.stop.is_some()
            || self.max_memory.is_some()
    }

    /// Tells `r` to the observer, if any.
    #[cold]
    #[inline(never)]
    pub fn report(&self, r: Report<'_>) {
        if let Some(o) = &self.observer {
            o(r);
        }
    }

    /// Tells `r` to the read observer, if any.
    #[cold]
    #[inline(never)]
    pub(crate) fn read_report(&self, r: ReadReport<'_>) {
        if let Some(o) = &self.read_observer {
            o(r);
        }
    }

    /// The limit that stopped a computation run with this budget, in words naming its flag:
    /// `interrupted` when the stop flag is set, else `the memory limit (--max-memory SIZE)`
    /// when the memory limit stopped it ([`Budget::over_memory`]), else `the time limit
    /// (--timeout T s)` when the deadline has passed (or no other limit is known), else `the
    /// node budget (--max-nodes N)`. For the messages of the answer "undecided".
    pub fn stopped_by(&self) -> String {
        if self.stopped() {
            return "interrupted".to_string();
        }
        if let Some(m) = self.max_memory.filter(|_| self.memory_stopped()) {
            return format!("the memory limit (--max-memory {})", size_words(m));
        }
        let timed_out = self.deadline.is_some_and(|d| Instant::now() >= d);
        match self.max_nodes {
            Some(n) if !timed_out => format!("the node budget (--max-nodes {n})"),
            _ => self.time_limit(),
        }
    }

    /// `why` (the reason of an answer "undecided") naming the limit that stopped it: as it is
    /// when it names one already (a flag, or `interrupted`), else with `; stopped by ` and
    /// [`Budget::stopped_by`] (`...; stopped by the time limit (--timeout 1 s)`). The one place
    /// where the commands name the limit of an undecided answer, whatever the phase.
    pub fn name_limit(&self, why: &str) -> String {
        if names_a_limit(why) {
            why.to_string()
        } else {
            format!("{why}; stopped by {}", self.stopped_by())
        }
    }

    /// The time limit in words: `the time limit (--timeout T s)` (T in seconds, as given), or
    /// `the time limit` when its timeout is not known.
    pub(crate) fn time_limit(&self) -> String {
        match self.timeout {
            Some(t) => format!("the time limit (--timeout {} s)", t.as_secs_f64()),
            None => "the time limit".to_string(),
        }
    }

    /// The read limits of this budget: its deadline, stop flag and read observer, with a step
    /// counter ([`ReadLimits::tick`]).
    pub fn read_limits(&self) -> ReadLimits {
        ReadLimits {
            budget: self.clone(),
            steps: Cell::new(0),
        }
    }
}

/// The limits of one read of a theory or table file ([`Budget::read_limits`]): the deadline,
/// stop flag and read observer of a budget, and the count of the reading loop's steps. A reader
/// holds one per read; its methods are the checks a reading loop makes.
#[derive(Clone, Debug, Default)]
pub struct ReadLimits {
    budget: Budget,
    steps: Cell<u64>,
}

impl ReadLimits {
    /// No limits (and no observer).
    pub fn unlimited() -> Self {
        ReadLimits::default()
    }

    /// The budget these limits were made of.
    pub fn budget(&self) -> &Budget {
        &self.budget
    }

    /// Whether the deadline has passed or the stop flag is set: either stops the read.
    pub fn expired(&self) -> bool {
        self.budget.expired()
    }

    /// Counts one step of a reading loop; the count so far.
    #[inline]
    pub fn step(&self) -> u64 {
        let n = self.steps.get().wrapping_add(1);
        self.steps.set(n);
        n
    }

    /// One step of a reading loop: [`ReadLimits::expired`], looked at every 1024 steps only.
    #[inline]
    pub fn tick(&self) -> bool {
        self.step().is_multiple_of(1024) && self.expired()
    }

    /// Tells `r` to the read observer, if any.
    #[inline]
    pub fn report(&self, r: ReadReport<'_>) {
        if self.budget.read_observer.is_some() {
            self.budget.read_report(r);
        }
    }

    /// The deadline, for readers that build with a budget of their own (the block models of
    /// `crate::mob`).
    pub fn deadline(&self) -> Option<Instant> {
        self.budget.deadline
    }
}

/// The error of [`Budget::with_max_memory`]: the counting allocator of `crate::memory` is not
/// the global allocator of this process, so the bytes in use are not known and a memory limit
/// could not be kept.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct MemoryNotCounted;

impl std::fmt::Display for MemoryNotCounted {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(
            "a memory limit needs catcheck::memory::Budget as the global allocator \
             (#[global_allocator]), which counts the bytes in use",
        )
    }
}

impl std::error::Error for MemoryNotCounted {}

/// A memory limit stops a computation once the bytes in use pass `MEMORY_STOP_NUM /
/// MEMORY_STOP_DEN` of it ([`Budget::over_memory`]).
pub const MEMORY_STOP_NUM: usize = 7;
/// See [`MEMORY_STOP_NUM`].
pub const MEMORY_STOP_DEN: usize = 8;

/// The default state limit of the computations that build state spaces, when the budget sets
/// none ([`Budget::states_limit`]).
pub const DEFAULT_MAX_STATES: usize = 1_000_000;

/// `bytes` as `--max-memory` would take it: with the largest suffix T, G, M or K (powers of
/// 1024) that divides it, else in bytes (`1G`, `1536M`, `1000`).
pub fn size_words(bytes: usize) -> String {
    for (shift, suffix) in [(40, 'T'), (30, 'G'), (20, 'M'), (10, 'K')] {
        if bytes != 0 && bytes.is_multiple_of(1usize << shift) {
            return format!("{}{suffix}", bytes >> shift);
        }
    }
    bytes.to_string()
}

/// The words that name a limit in a reason ([`Budget::name_limit`]).
const LIMIT_WORDS: [&str; 6] = [
    "--timeout",
    "--max-nodes",
    "--max-steps",
    "--max-states",
    "--max-memory",
    "interrupted",
];

/// Whether the reason `why` of an answer "undecided" names the limit that stopped it already
/// (a limit's flag, such as `--timeout`, or `interrupted`): [`Budget::name_limit`] adds none
/// then.
pub fn names_a_limit(why: &str) -> bool {
    LIMIT_WORDS.iter().any(|w| why.contains(w))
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
    use std::sync::Mutex;

    #[test]
    fn the_stop_flag_ends_a_search_run_with_its_budget_only() {
        let flag = Arc::new(AtomicBool::new(false));
        let b = Budget::unlimited().with_stop(flag.clone());
        let other = Budget::unlimited();
        assert!(!b.exhausted(1024));
        flag.store(true, Ordering::Relaxed);
        assert!(b.exhausted(1024));
        assert!(!b.exhausted(1025), "read every CLOCK_EVERY nodes only");
        assert!(b.expired(), "a phase check reads it at once");
        assert!(b.tick(0) && !b.tick(1));
        assert!(b.read_limits().expired(), "and a read");
        // Another thread handed the budget sees the flag; a budget without it does not.
        std::thread::scope(|s| s.spawn(|| assert!(b.exhausted(1024))).join().unwrap());
        assert!(!other.exhausted(1024) && !other.expired());
        assert_eq!(b.stopped_by(), "interrupted");
    }

    #[test]
    fn two_budgets_on_one_thread_do_not_see_each_others_limits() {
        let late = Budget::new(Some(10), Some(Duration::from_secs(3600)));
        let past = Budget::new(None, Some(Duration::ZERO));
        assert!(past.expired() && !late.expired());
        assert!(late.exhausted(10) && !past.exhausted(10));
        assert!(past.read_limits().expired() && !late.read_limits().expired());
        assert_eq!(late.stopped_by(), "the node budget (--max-nodes 10)");
        assert_eq!(past.stopped_by(), "the time limit (--timeout 0 s)");
        let half = Budget::new(None, Some(Duration::from_millis(500)));
        assert_eq!(half.time_limit(), "the time limit (--timeout 0.5 s)");
        assert_eq!(Budget::unlimited().time_limit(), "the time limit");
        assert_eq!(
            past.name_limit("the time limit ran out in the skeleton"),
            "the time limit ran out in the skeleton; stopped by the time limit (--timeout 0 s)"
        );
        let named = "x; stopped by the time limit (--timeout 5 s)";
        assert_eq!(past.name_limit(named), named, "named once");
    }

    #[test]
    fn the_observer_hears_phases_and_the_nodes_at_each_clock_read_of_its_budget_only() {
        let heard = Arc::new(Mutex::new(Vec::new()));
        let h = heard.clone();
        let b = Budget::unlimited().with_observer(Some(Arc::new(move |r: Report<'_>| {
            h.lock().unwrap().push(format!("{r:?}"))
        })));
        b.report(Report::Phase("search"));
        for n in 1..=2 * CLOCK_EVERY {
            assert!(!b.exhausted(n));
        }
        let quiet = Budget::unlimited();
        quiet.report(Report::Phase("elsewhere"));
        assert!(!quiet.exhausted(CLOCK_EVERY));
        assert_eq!(
            *heard.lock().unwrap(),
            [
                "Phase(\"search\")".to_string(),
                format!("Nodes({CLOCK_EVERY})"),
                format!("Nodes({})", 2 * CLOCK_EVERY)
            ]
        );
    }

    #[test]
    fn the_read_limits_tick_every_1024_steps_and_report_to_the_read_observer() {
        let heard = Arc::new(Mutex::new(0usize));
        let h = heard.clone();
        let b = Budget::new(None, Some(Duration::ZERO))
            .with_read_observer(Some(Arc::new(move |_| *h.lock().unwrap() += 1)));
        let r = b.read_limits();
        let ticks: Vec<u64> = (1..=2048).filter(|_| r.tick()).map(|_| 0).collect();
        assert_eq!(ticks.len(), 2, "the clock is looked at every 1024 steps");
        r.report(ReadReport::Entries);
        assert_eq!(*heard.lock().unwrap(), 1);
        assert!(!ReadLimits::unlimited().expired());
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
