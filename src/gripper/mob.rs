//! The transition system of all runs of a small gripper: every random choice and every tie is a
//! branch. Its category of mobility from the flat start is what `catcheck robot` analyses.
//!
//! # The system
//! Heights are whole units and the target is quantised to whole units (the model of
//! `super::params` with `Q = 1`). From a state, STEP 1-2 give the set of maximizing `(S, P)`
//! (all of them: a tie is a branch); for each, STEP 3 fixes the area's change, and STEP 4
//! branches over every choice of `2^(S−1)` distinct pixels in the left neighbour and every
//! choice in the right one (an edge area has exactly one successor).
//!
//! A state is the gripper at its own resolution: its sum over each area of scale `S_min` (the
//! particle count of each "bean"-sized area, in units; the target is constant). This is an
//! exact lumping, not an approximation: every `R` at every scale `S ≥ S_min` is a function of
//! these sums, so two pixel shapes with the same sums have the same futures (at this
//! resolution), and the pixel choices of STEP 4 branch into as many successors as there are
//! distinct spreads of the `2^(S−1)` particles over the neighbour's `S_min` sub-areas. The pixel
//! shape itself is not a finite system: inside an area of `2^S_min` pixels the split of its sum
//! is never seen by the dynamics and random-walks without bound (with pixel states, `N = 8`,
//! `S_min = 1` passes 100 000 states within 15 cycles). A state where no area has
//! `R > 0` has no successor: the gripper is at rest. States are explored breadth-first from the
//! flat start up to a horizon of cycles and a cap on the number of states; above the cap the
//! build is refused, and a system cut by the horizon (states at the horizon that are not at
//! rest) is refused unless asked for.
//!
//! # The parts
//! - `robot`: the gripper's shape at its resolution, `"G_0,G_1,..."` (the sums above); the robot
//!   projection is injective, so the composite and the robot have the same states and what
//!   differs between the two categories is only the target's contribution.
//! - `target`: the target is held constant by the simulator, so its state is not its shape. By
//!   default ([`TargetState::Held`]) it is whether it is held: `"held"` when the gripper is at
//!   rest (it fits the target at every considered scale: no move applies), `"free"` otherwise.
//!   Under docs/semantics.md Def. 12 the rest states are then critical (`Mob` from a rest state is one
//!   object, like the target's `Mob` from `held`), and so is a free state whose whole future is
//!   one step to a single rest state (like `free → held`). With [`TargetState::Constant`] (one
//!   label for all states) exactly the rest states are critical. Either way a state that only
//!   oscillates (a limit cycle of the deterministic part of the dynamics) never becomes critical,
//!   and the category is effective exactly when every state can reach rest.

//!
//! [`generate_within`] is `catcheck gripper mob`: it checks the parameters, explores the system and
//! returns the theory file ([`TheoryFile`]) and a summary ([`MobSummary`]) as typed values whose
//! `serde::Serialize` forms are the file and the `--json` line.

use super::params::{Model, Params};
use super::sim::d_of;
use super::GripperError;
use hashbrown::{DefaultHashBuilder, HashTable};
use serde::Serialize;
use std::collections::VecDeque;
use std::fmt;
use std::hash::BuildHasher;

/// What the target part's state is (see the module doc).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum TargetState {
    /// `"held"` at rest, `"free"` otherwise.
    Held,
    /// One state.
    Constant,
}

impl TargetState {
    /// Its name on the command line and in the summary (`held`, `constant`).
    pub fn name(self) -> &'static str {
        match self {
            TargetState::Held => "held",
            TargetState::Constant => "constant",
        }
    }
}

/// The explored system.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct MobSystem {
    /// The states: the gripper's sums over the areas of scale `S_min`, in units; state 0 is the
    /// flat start.
    pub states: Vec<Vec<i64>>,
    /// One-step transitions, ordered pairs of state indices, sorted, without repeats.
    pub steps: Vec<(u32, u32)>,
    /// Whether each state is at rest.
    pub rest: Vec<bool>,
    /// BFS depth (cycles from the flat start) of each state.
    pub depth: Vec<usize>,
    /// States at the horizon that are not at rest (left unexpanded).
    pub open: usize,
}

/// Why the build was refused.
#[derive(Debug, Clone, PartialEq, Eq)]
#[non_exhaustive]
pub enum MobRefusal {
    /// More states than the cap.
    TooManyStates {
        /// The cap.
        cap: usize,
        /// The depth being explored when the cap was passed.
        depth: usize,
    },
    /// The horizon cut the system.
    Open {
        /// States at the horizon that are not at rest.
        open: usize,
        /// The horizon.
        horizon: usize,
    },
    /// The time limit ran out (`--timeout`): undecided, with how far the exploration got.
    OutOfTime {
        /// The phase, in words.
        phase: &'static str,
        /// The states found so far.
        states: usize,
        /// The states whose successors were listed.
        explored: usize,
        /// The transitions found so far.
        transitions: usize,
    },
}

impl std::fmt::Display for MobRefusal {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            MobRefusal::TooManyStates { cap, depth } => write!(
                f,
                "more than --max-states {cap} states reachable within {depth} cycles of the flat \
                 start; raise --max-states, lower --horizon, or use a coarser --unit or --smin"
            ),
            MobRefusal::Open { open, horizon } => write!(
                f,
                "the system is not closed within --horizon {horizon}: {open} states at the \
                 horizon are not at rest; raise --horizon, or pass --allow-open to write the cut \
                 system"
            ),
            MobRefusal::OutOfTime {
                phase,
                states,
                explored,
                transitions,
            } => write!(
                f,
                "undecided: the time limit (--timeout) ran out while {phase}: {states} states found, \
                 {explored} of them explored, {transitions} transitions"
            ),
        }
    }
}

impl std::error::Error for MobRefusal {}

/// The largest pixel count accepted.
pub(crate) const MOB_MAX_N: usize = 64;

/// Checks the pixel count before anything else (a target file is read against it).
pub fn check_pixels(n: usize) -> Result<(), GripperError> {
    if n < 4 || !n.is_power_of_two() || n > MOB_MAX_N {
        return Err(GripperError::BadPixelCount {
            n,
            why: format!("gripper mob needs a power of two between 4 and {MOB_MAX_N}"),
        });
    }
    Ok(())
}

/// Checks that `model` is small enough for exhaustive branching.
pub fn check_model(model: &Model) -> Result<(), GripperError> {
    if model.n > MOB_MAX_N {
        return Err(GripperError::BadPixelCount {
            n: model.n,
            why: format!("gripper mob enumerates every run; at most {MOB_MAX_N} pixels"),
        });
    }
    if model.q != 1 {
        return Err(GripperError::BadParameter {
            name: "model",
            why: "gripper mob needs the target in whole units (Q = 1)".into(),
        });
    }
    Ok(())
}

/// The gripper's sums over the areas of scale `S_min` (in units) from its pixel heights.
pub fn shape_of(model: &Model, g: &[i64]) -> Vec<i64> {
    g.chunks(1 << model.smin).map(|c| c.iter().sum()).collect()
}

/// The maximizing `(S, P, D)` of a state (area sums at `S_min`), all of them; empty at rest.
pub(crate) fn maximizers(model: &Model, shape: &[i64]) -> Vec<(u32, usize, i64)> {
    let t0: Vec<i64> = model
        .target
        .chunks(1 << model.smin)
        .map(|c| c.iter().sum())
        .collect();
    let mut sums: Vec<i64> = shape.iter().zip(&t0).map(|(g, t)| g - t).collect();
    let mut best = 0i64;
    let mut out = Vec::new();
    for s in model.smin..=model.smax {
        if s > model.smin {
            sums = sums.chunks(2).map(|c| c.iter().sum()).collect();
        }
        for a in 0..sums.len() {
            let d = d_of(&sums, a);
            let key = d.abs() << (model.smax - s);
            if key > best {
                best = key;
                out.clear();
            }
            if key == best && key > 0 {
                out.push((s, a, d));
            }
        }
    }
    out
}

/// Every way to place `total` particles over `r` sub-areas of `cap` pixels each, one particle
/// per pixel at most: the distinct outcomes, at resolution `S_min`, of drawing `total` distinct
/// pixels of an area of `r·cap`.
fn spreads(r: usize, cap: i64, total: i64) -> Vec<Vec<i64>> {
    let mut out = Vec::new();
    spreads_rec(0, r, cap, total, &mut Vec::new(), &mut |v| {
        out.push(v.to_vec());
        true
    });
    out
}

/// The number of [`spreads`] `(r, cap, total)`, without listing them (saturating).
fn count_spreads(r: usize, cap: i64, total: i64) -> u128 {
    if total < 0 {
        return 0;
    }
    let t = total as usize;
    // ways[j]: placements of j particles over the sub-areas so far
    let mut ways = vec![0u128; t + 1];
    ways[0] = 1;
    for _ in 0..r {
        let mut next = vec![0u128; t + 1];
        for (j, &w) in ways.iter().enumerate() {
            if w == 0 {
                continue;
            }
            for c in 0..=(cap.max(0) as usize).min(t - j) {
                next[j + c] = next[j + c].saturating_add(w);
            }
        }
        ways = next;
    }
    ways[t]
}

/// Every successor of a state (empty at rest).
pub fn successors(model: &Model, shape: &[i64]) -> Vec<Vec<i64>> {
    let mut out = Vec::new();
    let listed = for_each_successor(
        model,
        shape,
        u128::MAX,
        &crate::budget::Budget::unlimited(),
        |next| {
            out.push(next);
            Ok::<(), ()>(())
        },
    );
    debug_assert!(matches!(listed, Ok(Listing::Listed)));
    out
}

/// How [`for_each_successor`] ended.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Listing {
    /// Every successor was handed on.
    Listed,
    /// One maximizer alone gives more than the limit of distinct successors (counted before
    /// any is listed): the system has more states than the limit. Nothing was handed on.
    TooMany,
    /// The budget ran out while the spreads were listed.
    OutOfTime,
}

/// Hands every successor of a state to `each`, in the order [`successors`] lists them, one
/// at a time (a state of a large model has up to `limit` of them: they are never all held at
/// once), or nothing when one maximizer alone gives more than `limit` distinct successors
/// (the pairs of spreads on its two sides, counted first: [`Listing::TooMany`]). The listing
/// of the spreads reads `budget`'s clock every [`crate::budget::TICK_EVERY`] spreads; `each`
/// reads it as it inserts (see [`explore_within`]) and stops the listing with its error.
fn for_each_successor<E>(
    model: &Model,
    shape: &[i64],
    limit: u128,
    budget: &crate::budget::Budget,
    mut each: impl FnMut(Vec<i64>) -> Result<(), E>,
) -> Result<Listing, E> {
    let cap = 1i64 << model.smin;
    let found = maximizers(model, shape);
    for &(s, p, _) in &found {
        let r = 1usize << (s - model.smin);
        let m = model.n >> s;
        if p != 0 && p != m - 1 {
            let n = count_spreads(r, cap, (1i64 << s) / 2);
            if n.saturating_mul(n) > limit {
                return Ok(Listing::TooMany);
            }
        }
    }
    for (s, p, d) in found {
        let r = 1usize << (s - model.smin);
        let m = model.n >> s;
        let dir = if d > 0 { -1 } else { 1 };
        let mut base = shape.to_vec();
        for v in &mut base[p * r..(p + 1) * r] {
            *v += dir * cap;
        }
        if p == 0 || p == m - 1 {
            let nb = if p == 0 { 1 } else { m - 2 };
            let mut next = base;
            for v in &mut next[nb * r..(nb + 1) * r] {
                *v -= dir * cap;
            }
            each(next)?;
            continue;
        }
        let half = (1i64 << s) / 2;
        let Some(ways) = spreads_within(r, cap, half, budget) else {
            return Ok(Listing::OutOfTime);
        };
        for wl in &ways {
            for wr in &ways {
                let mut next = base.clone();
                for i in 0..r {
                    next[(p - 1) * r + i] -= dir * wl[i];
                    next[(p + 1) * r + i] -= dir * wr[i];
                }
                each(next)?;
            }
        }
    }
    Ok(Listing::Listed)
}

/// [`spreads`], or `None` when `budget` runs out while they are listed (its clock read every
/// [`crate::budget::TICK_EVERY`] spreads).
fn spreads_within(
    r: usize,
    cap: i64,
    total: i64,
    budget: &crate::budget::Budget,
) -> Option<Vec<Vec<i64>>> {
    if !budget.is_limited() {
        return Some(spreads(r, cap, total));
    }
    let n = count_spreads(r, cap, total);
    if n <= crate::budget::TICK_EVERY as u128 {
        return Some(spreads(r, cap, total));
    }
    // Many spreads: listed in the same order, with a look at the clock between blocks.
    let mut out = Vec::new();
    let mut cur = Vec::new();
    let mut stopped = false;
    spreads_rec(0, r, cap, total, &mut cur, &mut |v| {
        out.push(v.to_vec());
        if budget.tick(out.len() as u64) {
            stopped = true;
        }
        !stopped
    });
    (!stopped).then_some(out)
}

/// The recursion of [`spreads`]: `each` is called with every placement in order and stops the
/// listing by returning `false`; returns whether it was not stopped.
fn spreads_rec(
    i: usize,
    r: usize,
    cap: i64,
    left: i64,
    cur: &mut Vec<i64>,
    each: &mut dyn FnMut(&[i64]) -> bool,
) -> bool {
    if i == r {
        return left != 0 || each(cur);
    }
    let rest = (r - i - 1) as i64 * cap;
    for c in (left - rest).max(0)..=left.min(cap) {
        cur.push(c);
        let go_on = spreads_rec(i + 1, r, cap, left - c, cur, each);
        cur.pop();
        if !go_on {
            return false;
        }
    }
    true
}

/// Explores the system from the flat start within `budget`: at most its state limit
/// ([`crate::budget::Budget::states_limit`]) of states; its clock is read every
/// [`crate::budget::TICK_EVERY`] states explored, every [`crate::budget::TICK_EVERY`]
/// successors listed (one state of a large model has up to the state limit of them), while
/// many spreads are listed, and before the sort of the transitions ([`MobRefusal::OutOfTime`]).
pub fn explore_within(
    model: &Model,
    horizon: usize,
    allow_open: bool,
    budget: &crate::budget::Budget,
) -> Result<MobSystem, MobRefusal> {
    const PHASE: &str = "exploring the runs from the flat start";
    let max_states = budget.states_limit();
    let mut explored = 0u64;
    let mut listed = 0u64;
    // The states one after another in one buffer (`w` sums each) and a table of their
    // indices: no allocation per state, so that a refusal (the time limit) gives back its
    // memory at once and the table grows without moving the states.
    let w = model.n >> model.smin;
    let mut flat = vec![0i64; w];
    let mut n_states = 1usize;
    let hasher = DefaultHashBuilder::default();
    let mut index: HashTable<u32> = HashTable::new();
    index.insert_unique(hasher.hash_one(&flat[..w]), 0, |_| 0);
    let mut depth = vec![0usize];
    let mut rest = Vec::new();
    let mut steps = Vec::new();
    let mut queue = VecDeque::from([0u32]);
    let mut open = 0;
    while let Some(i) = queue.pop_front() {
        if budget.tick(explored) {
            return Err(MobRefusal::OutOfTime {
                phase: PHASE,
                states: n_states,
                explored: explored as usize,
                transitions: steps.len(),
            });
        }
        explored += 1;
        let d = depth[i as usize];
        if rest.len() <= i as usize {
            rest.resize(i as usize + 1, false);
        }
        let shape = flat[i as usize * w..(i as usize + 1) * w].to_vec();
        if d >= horizon {
            // Beyond the horizon only whether it is at rest counts (a maximizer always has a
            // successor); a state that is not is open.
            let at_rest = maximizers(model, &shape).is_empty();
            rest[i as usize] = at_rest;
            if !at_rest {
                open += 1;
            }
            continue;
        }
        let mut any = false;
        let listing = for_each_successor(model, &shape, max_states as u128, budget, |nx| {
            any = true;
            listed += 1;
            if budget.tick(listed) {
                return Err(MobRefusal::OutOfTime {
                    phase: PHASE,
                    states: n_states,
                    explored: explored as usize,
                    transitions: steps.len(),
                });
            }
            let hash = hasher.hash_one(&nx[..]);
            let at = |k: u32| &flat[k as usize * w..(k as usize + 1) * w];
            let j = match index.find(hash, |&k| at(k) == &nx[..]) {
                Some(&j) => j,
                None => {
                    let j = n_states as u32;
                    if n_states >= max_states {
                        return Err(MobRefusal::TooManyStates {
                            cap: max_states,
                            depth: d + 1,
                        });
                    }
                    flat.extend_from_slice(&nx);
                    n_states += 1;
                    let flat = &flat;
                    index.insert_unique(hash, j, |&k| {
                        hasher.hash_one(&flat[k as usize * w..(k as usize + 1) * w])
                    });
                    depth.push(d + 1);
                    queue.push_back(j);
                    j
                }
            };
            steps.push((i, j));
            Ok(())
        })?;
        match listing {
            Listing::Listed => rest[i as usize] = !any,
            Listing::TooMany => {
                return Err(MobRefusal::TooManyStates {
                    cap: max_states,
                    depth: d + 1,
                })
            }
            Listing::OutOfTime => {
                return Err(MobRefusal::OutOfTime {
                    phase: PHASE,
                    states: n_states,
                    explored: explored as usize,
                    transitions: steps.len(),
                })
            }
        }
    }
    if open > 0 && !allow_open {
        return Err(MobRefusal::Open { open, horizon });
    }
    rest.resize(n_states, false);
    if budget.expired() {
        return Err(MobRefusal::OutOfTime {
            phase: "sorting the transitions",
            states: n_states,
            explored: explored as usize,
            transitions: steps.len(),
        });
    }
    steps.sort_unstable();
    steps.dedup();
    Ok(MobSystem {
        states: flat.chunks(w.max(1)).map(<[i64]>::to_vec).collect(),
        steps,
        rest,
        depth,
        open,
    })
}

impl MobSystem {
    /// Whether every state can reach a rest state (then, under either target-state reading,
    /// every state has an arrow to a critical state).
    pub fn all_reach_rest(&self) -> bool {
        let n = self.states.len();
        let mut rev: Vec<Vec<u32>> = vec![Vec::new(); n];
        for &(a, b) in &self.steps {
            rev[b as usize].push(a);
        }
        let mut seen = self.rest.clone();
        let mut stack: Vec<u32> = (0..n as u32).filter(|&i| self.rest[i as usize]).collect();
        while let Some(v) = stack.pop() {
            for &u in &rev[v as usize] {
                if !seen[u as usize] {
                    seen[u as usize] = true;
                    stack.push(u);
                }
            }
        }
        seen.iter().all(|&s| s)
    }

    /// The theory file of this system (the format the Mob reader reads).
    pub(crate) fn theory_file(
        &self,
        name: &str,
        description: &str,
        target: TargetState,
    ) -> TheoryFile {
        let robot: Vec<String> = self
            .states
            .iter()
            .map(|g| {
                g.iter()
                    .map(|v| v.to_string())
                    .collect::<Vec<_>>()
                    .join(",")
            })
            .collect();
        let tgt: Vec<&'static str> = self
            .rest
            .iter()
            .map(|&r| match target {
                TargetState::Held if r => "held",
                TargetState::Held => "free",
                TargetState::Constant => "target",
            })
            .collect();
        TheoryFile {
            catcheck: 1,
            entries: [CompositeEntry {
                kind: "composite",
                name: name.to_string(),
                description: description.to_string(),
                n_states: self.states.len(),
                initial: 0,
                steps: self.steps.iter().map(|&(a, b)| [a, b]).collect(),
                parts: Parts {
                    robot: Projection { projection: robot },
                    target: Projection { projection: tgt },
                },
            }],
        }
    }
}

/// A theory file of one composite entry (its `Serialize` form is the file).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct TheoryFile {
    /// The format version (1).
    pub catcheck: u32,
    /// The one entry.
    pub entries: [CompositeEntry; 1],
}

/// A `composite` entry with inline dynamics and two derived parts.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct CompositeEntry {
    /// `composite`.
    pub kind: &'static str,
    /// Its name.
    pub name: String,
    /// What it is, in words.
    pub description: String,
    /// Its states.
    pub n_states: usize,
    /// Its initial state (the flat start, 0).
    pub initial: usize,
    /// Its steps.
    pub steps: Vec<[u32; 2]>,
    /// Its parts.
    pub parts: Parts,
}

/// The parts of the generated composite.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Parts {
    /// The gripper's shape.
    pub robot: Projection<String>,
    /// The target's state.
    pub target: Projection<&'static str>,
}

/// A part given by its projection (one label per state).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Projection<T> {
    /// The labels.
    pub projection: Vec<T>,
}

/// What `catcheck gripper mob` generates from.
#[derive(Debug, Clone)]
pub struct MobRequest {
    /// The model's parameters (`cycles` is unused here).
    pub params: Params,
    /// Cycles explored from the flat start.
    pub horizon: usize,
    /// Whether a system cut by the horizon is written anyway.
    pub allow_open: bool,
    /// What the target part's state is.
    pub target_state: TargetState,
}

/// The sizes of the generated system (the `--json` line of `catcheck gripper mob`).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct MobSummary {
    /// The entry's name.
    pub name: String,
    /// Pixels.
    pub n: usize,
    /// The target's name.
    pub target: &'static str,
    /// Finest scale.
    pub smin: u32,
    /// Coarsest scale.
    pub smax: u32,
    /// The height unit.
    pub unit: f64,
    /// What the target part's state is.
    pub target_state: &'static str,
    /// States.
    pub states: usize,
    /// Transitions.
    pub transitions: usize,
    /// States at rest.
    pub rest_states: usize,
    /// Whether every state can reach rest.
    pub all_reach_rest: bool,
    /// The deepest state's cycles from the start.
    pub max_depth: usize,
    /// States at the horizon not at rest.
    pub open: usize,
    /// Where the file was written (filled in by the caller).
    pub out: Option<String>,
}

/// The generated theory file and its summary.
#[derive(Debug, Clone, PartialEq)]
pub struct Generated {
    /// The file.
    pub theory: TheoryFile,
    /// Its summary.
    pub summary: MobSummary,
}

/// Why nothing was generated.
#[derive(Debug, Clone, PartialEq, Eq)]
#[non_exhaustive]
pub enum GenerateError {
    /// A rejected parameter (an input error).
    Gripper(GripperError),
    /// The exploration was refused (too many states, or cut by the horizon: undecided).
    Refused(MobRefusal),
}

impl fmt::Display for GenerateError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            GenerateError::Gripper(e) => write!(f, "{e}"),
            GenerateError::Refused(e) => write!(f, "{e}"),
        }
    }
}

impl std::error::Error for GenerateError {}

impl From<GripperError> for GenerateError {
    fn from(e: GripperError) -> Self {
        GenerateError::Gripper(e)
    }
}

/// `catcheck gripper mob`: checks the parameters, explores every run from the flat start and
/// returns the theory file with its summary, within `budget` (`--timeout`, `--max-states`):
/// the exploration reads its clock and its state limit ([`explore_within`]).
pub fn generate_within(
    req: &MobRequest,
    budget: &crate::budget::Budget,
) -> Result<Generated, GenerateError> {
    let p = &req.params;
    check_pixels(p.n)?;
    p.model()?; // every parameter check of the simulator
    let profile = p.target.profile(p.n, p.waves);
    let model = Model::new(p, &profile, 1)?;
    check_model(&model)?;
    let sys = explore_within(&model, req.horizon, req.allow_open, budget)
        .map_err(GenerateError::Refused)?;
    let ts = req.target_state;
    let tname = p.target.name();
    let name = format!("gripper_n{}_{}_smin{}", p.n, tname.to_lowercase(), p.smin);
    let rest = sys.rest.iter().filter(|&&r| r).count();
    let max_depth = sys.depth.iter().copied().max().unwrap_or(0);
    let target_units: Vec<String> = model.target.iter().map(|t| t.to_string()).collect();
    let description = format!(
        "All runs of the gripper of Section 3 from the flat start: N = {} pixels, TARGET {} \
         (waves {}) quantised to whole units of {} ({}), scales {}..{}; every tie and every \
         choice of pixels is a branch. A state is the gripper's sum over each area of scale \
         S_min = {} (its shape at its own resolution: an exact lumping, since every R is a \
         function of these sums); the robot projection is that shape. The target is constant \
         in the simulator, so its state here is {}. {} states, {} transitions, {} rest states, \
         deepest state {} cycles from the start{}.",
        p.n,
        tname,
        p.waves,
        p.unit,
        target_units.join(","),
        model.smin,
        model.smax,
        model.smin,
        if ts == TargetState::Held {
            "whether it is held: \"held\" when the gripper is at rest (no area has R > 0), \
             \"free\" otherwise"
        } else {
            "a single constant state"
        },
        sys.states.len(),
        sys.steps.len(),
        rest,
        max_depth,
        if sys.open > 0 {
            format!(
                "; CUT by the horizon of {} cycles: {} states at the horizon are not at rest and \
                 have no successors here",
                req.horizon, sys.open
            )
        } else {
            String::new()
        }
    );
    let summary = MobSummary {
        name: name.clone(),
        n: p.n,
        target: tname,
        smin: model.smin,
        smax: model.smax,
        unit: p.unit,
        target_state: ts.name(),
        states: sys.states.len(),
        transitions: sys.steps.len(),
        rest_states: rest,
        all_reach_rest: sys.all_reach_rest(),
        max_depth,
        open: sys.open,
        out: None,
    };
    Ok(Generated {
        theory: sys.theory_file(&name, &description, ts),
        summary,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::gripper::{Params, TargetKind};

    fn small(n: usize, smin: u32, smax: u32, unit: f64, target: TargetKind) -> Model {
        let p = Params {
            n,
            target,
            waves: 2,
            smin,
            smax,
            unit,
            cycles: 1,
        };
        let prof = p.target.profile(n, p.waves);
        Model::new(&p, &prof, 1).unwrap()
    }

    #[test]
    fn successors_branch_over_spreads_and_conserve_height() {
        // a bump in the middle area at scale 2 of 16 pixels; S_min = 1 (areas of 2 pixels)
        let mut t = vec![0.0; 16];
        for v in t.iter_mut().skip(4).take(4) {
            *v = -3.0;
        }
        let m = small(16, 1, 2, 1.0, TargetKind::Profile(t));
        let flat = vec![0i64; 8];
        let mx = maximizers(&m, &flat);
        // |D| ties between the edge area 0 (one successor) and the interior area 1 at scale 2
        assert_eq!(
            mx.iter().map(|&(s, p, _)| (s, p)).collect::<Vec<_>>(),
            vec![(2, 0), (2, 1)]
        );
        let succ = successors(&m, &flat);
        // interior: 2 particles over 2 sub-areas of 2 pixels, 3 spreads a side: 9; edge: 1
        assert_eq!(succ.len(), 10);
        for s in &succ {
            assert_eq!(s.iter().sum::<i64>(), 0);
        }
        assert!(succ[1..].iter().all(|s| s[2] == -2 && s[3] == -2));
        let uniq: std::collections::BTreeSet<_> = succ.iter().collect();
        assert_eq!(uniq.len(), 10);
        assert_eq!(spreads(2, 2, 2), vec![vec![0, 2], vec![1, 1], vec![2, 0]]);
        // pixel shapes lump to the sums
        assert_eq!(
            shape_of(&m, &[1, -1, 0, 0, 2, 2, 0, 0, 0, 0, 0, 0, 0, 0, 0, -4]),
            vec![0, 0, 4, 0, 0, 0, 0, -4]
        );
    }

    #[test]
    fn explore_is_closed_and_reaches_rest_on_a_tiny_model() {
        let m = small(8, 1, 2, 0.5, TargetKind::A);
        let within = |n| crate::budget::Budget::unlimited().with_max_states(Some(n));
        let sys = explore_within(&m, 200, false, &within(100_000));
        let sys = sys.unwrap_or_else(|e| panic!("{e}"));
        assert!(sys.states.len() > 1);
        assert_eq!(sys.open, 0);
        for &(a, b) in &sys.steps {
            assert!((a as usize) < sys.states.len() && (b as usize) < sys.states.len());
        }
        // refusals
        assert!(matches!(
            explore_within(&m, 200, false, &within(1)),
            Err(MobRefusal::TooManyStates { .. })
        ));
    }
}
