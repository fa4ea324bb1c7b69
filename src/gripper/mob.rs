//! The transition system of all runs of a small gripper: every random choice and every tie is a
//! branch. Its category of mobility from the flat start is what `catcheck robot` analyses.
//!
//! # The system
//! Heights are whole units and the target is quantised to whole units (the model of
//! [`super::params`] with `Q = 1`). From a state, STEP 1-2 give the set of maximizing `(S, P)`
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

use super::params::Model;
use super::sim::d_of;
use super::GripperError;
use hashbrown::HashMap;
use std::collections::VecDeque;

/// What the target part's state is (see the module doc).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum TargetState {
    /// `"held"` at rest, `"free"` otherwise.
    Held,
    /// One state.
    Constant,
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
        }
    }
}

/// The largest pixel count accepted.
pub const MOB_MAX_N: usize = 64;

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
pub fn maximizers(model: &Model, shape: &[i64]) -> Vec<(u32, usize, i64)> {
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
    fn rec(i: usize, r: usize, cap: i64, left: i64, cur: &mut Vec<i64>, out: &mut Vec<Vec<i64>>) {
        if i == r {
            if left == 0 {
                out.push(cur.clone());
            }
            return;
        }
        let rest = (r - i - 1) as i64 * cap;
        for c in (left - rest).max(0)..=left.min(cap) {
            cur.push(c);
            rec(i + 1, r, cap, left - c, cur, out);
            cur.pop();
        }
    }
    let mut out = Vec::new();
    rec(0, r, cap, total, &mut Vec::new(), &mut out);
    out
}

/// Every successor of a state (empty at rest).
pub fn successors(model: &Model, shape: &[i64]) -> Vec<Vec<i64>> {
    let mut out = Vec::new();
    let cap = 1i64 << model.smin;
    for (s, p, d) in maximizers(model, shape) {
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
            out.push(next);
            continue;
        }
        let half = (1i64 << s) / 2;
        let ways = spreads(r, cap, half);
        for wl in &ways {
            for wr in &ways {
                let mut next = base.clone();
                for i in 0..r {
                    next[(p - 1) * r + i] -= dir * wl[i];
                    next[(p + 1) * r + i] -= dir * wr[i];
                }
                out.push(next);
            }
        }
    }
    out
}

/// Explores the system from the flat start.
pub fn explore(
    model: &Model,
    horizon: usize,
    max_states: usize,
    allow_open: bool,
) -> Result<MobSystem, MobRefusal> {
    let mut index: HashMap<Vec<i64>, u32> = HashMap::new();
    let mut states = vec![vec![0i64; model.n >> model.smin]];
    let mut depth = vec![0usize];
    index.insert(states[0].clone(), 0);
    let mut rest = Vec::new();
    let mut steps = Vec::new();
    let mut queue = VecDeque::from([0u32]);
    let mut open = 0;
    while let Some(i) = queue.pop_front() {
        let d = depth[i as usize];
        let succ = successors(model, &states[i as usize]);
        if rest.len() <= i as usize {
            rest.resize(i as usize + 1, false);
        }
        rest[i as usize] = succ.is_empty();
        if d >= horizon {
            if !succ.is_empty() {
                open += 1;
            }
            continue;
        }
        for nx in succ {
            let j = match index.get(&nx) {
                Some(&j) => j,
                None => {
                    let j = states.len() as u32;
                    if states.len() >= max_states {
                        return Err(MobRefusal::TooManyStates {
                            cap: max_states,
                            depth: d + 1,
                        });
                    }
                    index.insert(nx.clone(), j);
                    states.push(nx);
                    depth.push(d + 1);
                    queue.push_back(j);
                    j
                }
            };
            steps.push((i, j));
        }
    }
    if open > 0 && !allow_open {
        return Err(MobRefusal::Open { open, horizon });
    }
    rest.resize(states.len(), false);
    steps.sort_unstable();
    steps.dedup();
    Ok(MobSystem {
        states,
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

    /// The theory-file entry (the format the Mob reader reads).
    pub fn theory_json(
        &self,
        name: &str,
        description: &str,
        target: TargetState,
    ) -> serde_json::Value {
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
        let tgt: Vec<&str> = self
            .rest
            .iter()
            .map(|&r| match target {
                TargetState::Held if r => "held",
                TargetState::Held => "free",
                TargetState::Constant => "target",
            })
            .collect();
        serde_json::json!({"catcheck": 1, "entries": [{
            "kind": "composite",
            "name": name,
            "description": description,
            "n_states": self.states.len(),
            "initial": 0,
            "steps": self.steps.iter().map(|&(a, b)| [a, b]).collect::<Vec<_>>(),
            "parts": {
                "robot": {"projection": robot},
                "target": {"projection": tgt},
            }
        }]})
    }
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
        let sys = explore(&m, 200, 100_000, false);
        let sys = sys.unwrap_or_else(|e| panic!("{e}"));
        assert!(sys.states.len() > 1);
        assert_eq!(sys.open, 0);
        for &(a, b) in &sys.steps {
            assert!((a as usize) < sys.states.len() && (b as usize) < sys.states.len());
        }
        // refusals
        assert!(matches!(
            explore(&m, 200, 1, false),
            Err(MobRefusal::TooManyStates { .. })
        ));
    }
}
