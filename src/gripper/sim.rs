//! The simulator: STEPS 1-5 of the paper, one cycle at a time, with the fitting measure kept
//! by a [`Fitness`] tracker.
//!
//! Two trackers implement the same interface: [`Incremental`] updates only what a move
//! touches, and [`crate::gripper::reference::FullRecompute`] recomputes everything from the
//! pixels after every move. The move itself (the choice among tied maxima, the choice of the
//! `2^(S-1)` distinct pixels on each side) is made here, once, for both; so two simulators with
//! the same seed and different trackers make the same moves exactly when the trackers agree,
//! which the tests check cycle by cycle.
//!
//! # One cycle
//! 1. Every area `P` at every scale `S_min..=S_max` has a key `|D_P|·2^(S_max−S)` (exact
//!    integers, see [`crate::gripper::params`]); `R` is proportional to the key.
//! 2. The maximal keys are counted in the order (scale ascending, area ascending); if there are
//!    several, one is drawn uniformly (`gen_range(0..count)`); if the maximum is 0 nothing moves
//!    (the gripper fits at every considered scale) and the cycle moves 0 particles.
//! 3. If `D_P > 0` the `2^S` pixels of `P` are lowered by one unit, else raised.
//! 4. Interior area: `2^(S−1)` distinct pixels drawn uniformly in the left neighbour, then
//!    `2^(S−1)` in the right one, change by one unit the other way (partial Fisher-Yates). Edge
//!    area: all `2^S` pixels of its one neighbour change (the edge rule).
//!
//! Total height is conserved: `2^S` units leave and `2^S` arrive.

use super::params::Model;
use rand::rngs::StdRng;
use rand::{Rng, SeedableRng};

/// SplitMix64's finaliser: a bijective mix of 64 bits.
pub fn splitmix64(mut z: u64) -> u64 {
    z = z.wrapping_add(0x9E37_79B9_7F4A_7C15);
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^ (z >> 31)
}

/// The random stream of run `run` under `seed`: independent of which thread runs it.
pub fn run_rng(seed: u64, run: u64) -> StdRng {
    StdRng::seed_from_u64(splitmix64(seed ^ splitmix64(run)))
}

/// One move: at scale `s`, area `p`, the area's pixels change by `dir` units and the listed
/// neighbour pixels by `−dir`.
#[derive(Debug, Clone, PartialEq, Eq, Default)]
pub struct Move {
    /// The scale.
    pub s: u32,
    /// The area (at scale `s`).
    pub p: usize,
    /// `−1` (the area is too high: it is lowered) or `+1`.
    pub dir: i64,
    /// The neighbour pixels that change by `−dir` (left ones first).
    pub pixels: Vec<usize>,
}

/// What a cycle did.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Step {
    /// The winning scale, or `None` if nothing moved.
    pub scale: Option<u32>,
    /// The winning area.
    pub area: usize,
    /// Particles moved (`2^S`, or 0).
    pub particles: u32,
}

/// Keeps the fitting measure of every area at every scale, and `R_a`.
pub trait Fitness {
    /// A tracker for the flat start of `model`.
    fn new(model: &Model) -> Self;
    /// The keys (`|D|·2^(S_max−S)`), flat, scale by scale (see [`Model::offsets`]).
    fn keys(&self) -> &[i64];
    /// The signed `D` of area `p` at scale `s`.
    fn d(&self, model: &Model, s: u32, p: usize) -> i64;
    /// `Σ_x |N·H_x − ΣH|`.
    fn ra_int(&self) -> i64;
    /// Brings the tracker up to date after `mv` was applied to the heights `g` (already
    /// updated).
    fn apply(&mut self, model: &Model, g: &[i64], mv: &Move);
}

/// `D` of area `a` from the area sums `h` of one scale (edge rule at both ends).
#[inline]
pub fn d_of(h: &[i64], a: usize) -> i64 {
    let m = h.len();
    if a == 0 {
        2 * (h[0] - h[1])
    } else if a == m - 1 {
        2 * (h[m - 1] - h[m - 2])
    } else {
        2 * h[a] - h[a - 1] - h[a + 1]
    }
}

/// The incremental tracker: area sums at every scale and `R_a` updated pixel by pixel (or area
/// by area at scales at least as coarse as the move's), keys recomputed only for the areas
/// whose sums or whose neighbours' sums changed.
#[derive(Debug, Clone)]
pub struct Incremental {
    hsum: Vec<Vec<i64>>,
    keys: Vec<i64>,
    ra: i64,
    htot: i64,
}

impl Incremental {
    fn key(&self, model: &Model, si: usize, a: usize) -> i64 {
        let s = model.smin + si as u32;
        d_of(&self.hsum[si], a).abs() << (model.smax - s)
    }
}

impl Fitness for Incremental {
    fn new(model: &Model) -> Self {
        let n = model.n;
        let htot: i64 = -model.target.iter().sum::<i64>();
        let mut hsum = Vec::with_capacity(model.n_scales());
        for s in model.smin..=model.smax {
            let len = 1usize << s;
            hsum.push(
                (0..n >> s)
                    .map(|a| -model.target[a * len..(a + 1) * len].iter().sum::<i64>())
                    .collect::<Vec<_>>(),
            );
        }
        let ra = model
            .target
            .iter()
            .map(|&t| (-(n as i64) * t - htot).abs())
            .sum();
        let mut me = Incremental {
            hsum,
            keys: vec![0; model.n_keys()],
            ra,
            htot,
        };
        for si in 0..model.n_scales() {
            for a in 0..me.hsum[si].len() {
                me.keys[model.offsets[si] + a] = me.key(model, si, a);
            }
        }
        me
    }

    fn keys(&self) -> &[i64] {
        &self.keys
    }

    fn d(&self, model: &Model, s: u32, p: usize) -> i64 {
        d_of(&self.hsum[(s - model.smin) as usize], p)
    }

    fn ra_int(&self) -> i64 {
        self.ra
    }

    fn apply(&mut self, model: &Model, g: &[i64], mv: &Move) {
        let n = model.n as i64;
        let q = model.q;
        let big_s = mv.s;
        let len = 1usize << big_s;
        let start = mv.p << big_s;
        // R_a: every changed pixel.
        let mut ra = self.ra;
        let mut touch = |x: usize, delta: i64| {
            let h_new = q * g[x] - model.target[x];
            let h_old = h_new - delta * q;
            ra += (n * h_new - self.htot).abs() - (n * h_old - self.htot).abs();
        };
        for x in start..start + len {
            touch(x, mv.dir);
        }
        for &x in &mv.pixels {
            touch(x, -mv.dir);
        }
        self.ra = ra;
        // Area sums.
        for (si, s) in (model.smin..=model.smax).enumerate() {
            let h = &mut self.hsum[si];
            if s >= big_s {
                let shift = s - big_s;
                h[mv.p >> shift] += mv.dir * len as i64 * q;
                for &x in &mv.pixels {
                    h[x >> s] -= mv.dir * q;
                }
            } else {
                let sub = 1i64 << s;
                let k = big_s - s;
                for a in (mv.p << k)..((mv.p + 1) << k) {
                    h[a] += mv.dir * sub * q;
                }
                for &x in &mv.pixels {
                    h[x >> s] -= mv.dir * q;
                }
            }
        }
        // Keys of the touched areas and their neighbours.
        let m_big = model.n >> big_s;
        let lo = (if mv.p > 0 { mv.p - 1 } else { mv.p }) << big_s;
        let hi = (if mv.p + 1 < m_big { mv.p + 2 } else { mv.p + 1 }) << big_s;
        for si in 0..model.n_scales() {
            let s = model.smin + si as u32;
            let m = model.n >> s;
            let a0 = (lo >> s).saturating_sub(1);
            let a1 = (((hi - 1) >> s) + 1).min(m - 1);
            for a in a0..=a1 {
                self.keys[model.offsets[si] + a] = self.key(model, si, a);
            }
        }
    }
}

/// A simulator: the gripper heights (in units), a tracker, and the run's random stream.
#[derive(Debug, Clone)]
pub struct Sim<'m, F: Fitness> {
    model: &'m Model,
    g: Vec<i64>,
    fit: F,
    scratch: Vec<usize>,
    mv: Move,
    rng: StdRng,
}

impl<'m, F: Fitness> Sim<'m, F> {
    /// The flat start, with the random stream of `run` under `seed`.
    pub fn new(model: &'m Model, seed: u64, run: u64) -> Self {
        Sim {
            model,
            g: vec![0; model.n],
            fit: F::new(model),
            scratch: Vec::with_capacity(1 << model.smax),
            mv: Move::default(),
            rng: run_rng(seed, run),
        }
    }

    /// The gripper heights, in units.
    pub fn heights(&self) -> &[i64] {
        &self.g
    }

    /// The tracker.
    pub fn fitness(&self) -> &F {
        &self.fit
    }

    /// The last move made.
    pub fn last_move(&self) -> &Move {
        &self.mv
    }

    /// `Σ_x |N·H_x − ΣH|` (see [`Model::ra_real`]).
    pub fn ra_int(&self) -> i64 {
        self.fit.ra_int()
    }

    /// Draws `k` distinct pixels uniformly among `len` starting at `start` (partial
    /// Fisher-Yates) and appends them to the move.
    fn draw(&mut self, start: usize, len: usize, k: usize) {
        self.scratch.clear();
        self.scratch.extend(0..len);
        for i in 0..k {
            let j = self.rng.gen_range(i..len);
            self.scratch.swap(i, j);
            self.mv.pixels.push(start + self.scratch[i]);
        }
    }

    /// One cycle (STEPS 1-4).
    pub fn step(&mut self) -> Step {
        let model = self.model;
        let keys = self.fit.keys();
        let mut best = 0i64;
        let mut count = 0usize;
        let mut first = 0usize;
        for (i, &k) in keys.iter().enumerate() {
            if k > best {
                best = k;
                count = 1;
                first = i;
            } else if k == best {
                count += 1;
            }
        }
        if best == 0 {
            return Step {
                scale: None,
                area: 0,
                particles: 0,
            };
        }
        let flat = if count == 1 {
            first
        } else {
            let r = self.rng.gen_range(0..count);
            keys.iter()
                .enumerate()
                .filter(|&(_, &k)| k == best)
                .nth(r)
                .map(|(i, _)| i)
                .unwrap_or(first)
        };
        let (s, p) = model.decode(flat);
        let d = self.fit.d(model, s, p);
        let dir = if d > 0 { -1 } else { 1 };
        let len = 1usize << s;
        let m = model.n >> s;
        self.mv.s = s;
        self.mv.p = p;
        self.mv.dir = dir;
        self.mv.pixels.clear();
        if p == 0 {
            self.mv.pixels.extend(len..2 * len);
        } else if p == m - 1 {
            self.mv.pixels.extend((p - 1) * len..p * len);
        } else {
            self.draw((p - 1) * len, len, len / 2);
            self.draw((p + 1) * len, len, len / 2);
        }
        for x in p * len..(p + 1) * len {
            self.g[x] += dir;
        }
        for &x in &self.mv.pixels {
            self.g[x] -= dir;
        }
        self.fit.apply(model, &self.g, &self.mv);
        Step {
            scale: Some(s),
            area: p,
            particles: len as u32,
        }
    }
}
