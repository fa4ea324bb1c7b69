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
//!    `2^(S−1)` in the right one, change by one unit the other way (a uniform subset: a random
//!    bit mask with the right popcount, see `Sim::draw`). Edge
//!    area: all `2^S` pixels of its one neighbour change (the edge rule).
//!
//! Total height is conserved: `2^S` units leave and `2^S` arrive.

use super::blockmax::BlockMax;
use super::params::Model;
use rand::{Rng, RngCore};

use super::rng::Xoshiro256pp;

/// The random stream of run `run` under `seed`: independent of which thread runs it.
pub fn run_rng(seed: u64, run: u64) -> Xoshiro256pp {
    Xoshiro256pp::for_run(seed, run)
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
    /// The maximal key and how many areas attain it.
    fn best(&self) -> (i64, usize);
    /// The flat index of the `r`-th area (left to right, scale by scale) attaining the maximum
    /// `best` (as returned by [`Fitness::best`]).
    fn nth_best(&self, best: i64, r: usize) -> usize;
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
pub(crate) fn d_of(h: &[i64], a: usize) -> i64 {
    let m = h.len();
    if a == 0 {
        2 * (h[0] - h[1])
    } else if a == m - 1 {
        2 * (h[m - 1] - h[m - 2])
    } else {
        2 * h[a] - h[a - 1] - h[a + 1]
    }
}

/// The incremental tracker: only what a move touches is updated.
///
/// - `R_a`: the terms `A_x = N·H_x − ΣH` of the changed pixels (`ΣH` is constant: total
///   height is conserved).
/// - Area sums: at the finest scale, the move's area (sub-area by sub-area) and each neighbour
///   pixel; at each coarser scale, the areas over the move's pixel span, from their two halves.
/// - Keys: the areas over the span and one more on each side (their neighbours' sums changed);
///   then the `BlockMax` blocks meeting those ranges.
#[derive(Debug, Clone)]
pub struct Incremental {
    hsum: Vec<Vec<i64>>,
    keys: Vec<i64>,
    blocks: BlockMax,
    a: Vec<i64>,
    ra: i64,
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
        let a: Vec<i64> = model
            .target
            .iter()
            .map(|&t| -(n as i64) * t - htot)
            .collect();
        let ra = a.iter().map(|v| v.abs()).sum();
        let mut me = Incremental {
            hsum,
            keys: vec![0; model.n_keys()],
            blocks: BlockMax::new(&[]),
            a,
            ra,
        };
        for si in 0..model.n_scales() {
            for a in 0..me.hsum[si].len() {
                me.keys[model.offsets[si] + a] = me.key(model, si, a);
            }
        }
        me.blocks = BlockMax::new(&me.keys);
        me
    }

    fn best(&self) -> (i64, usize) {
        let (b, c) = self.blocks.best();
        (b, c as usize)
    }

    fn nth_best(&self, best: i64, r: usize) -> usize {
        self.blocks.select(&self.keys, best, r as u32)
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

    fn apply(&mut self, model: &Model, _g: &[i64], mv: &Move) {
        let q = model.q;
        let nq = model.n as i64 * q;
        let big_s = mv.s;
        let len = 1usize << big_s;
        let start = mv.p << big_s;
        // R_a.
        let mut ra = self.ra;
        let up = mv.dir * nq;
        for v in &mut self.a[start..start + len] {
            let old = *v;
            *v += up;
            ra += v.abs() - old.abs();
        }
        for &x in &mv.pixels {
            let old = self.a[x];
            let new = old - mv.dir * nq;
            self.a[x] = new;
            ra += new.abs() - old.abs();
        }
        self.ra = ra;
        // The pixel span of the move (the area and its neighbours).
        let m_big = model.n >> big_s;
        let lo = (if mv.p > 0 { mv.p - 1 } else { mv.p }) << big_s;
        let hi = (if mv.p + 1 < m_big { mv.p + 2 } else { mv.p + 1 }) << big_s;
        // Area sums at the finest scale.
        let s0 = model.smin;
        {
            let h = &mut self.hsum[0];
            let k = big_s - s0;
            let sub = (1i64 << s0) * q * mv.dir;
            for v in &mut h[(mv.p << k)..((mv.p + 1) << k)] {
                *v += sub;
            }
            for &x in &mv.pixels {
                h[x >> s0] -= mv.dir * q;
            }
        }
        // From the first scale at which the whole span lies in one area, no sum changes (the
        // move conserves particles), so neither does any key there or above.
        let live = (0..model.n_scales())
            .find(|&si| {
                let s = s0 + si as u32;
                lo >> s == (hi - 1) >> s
            })
            .unwrap_or(model.n_scales());
        // Coarser scales from their halves, over the span.
        for si in 1..live {
            let s = s0 + si as u32;
            let (fine, coarse) = self.hsum.split_at_mut(si);
            let fine = &fine[si - 1];
            let coarse = &mut coarse[0];
            for a in (lo >> s)..=((hi - 1) >> s) {
                coarse[a] = fine[2 * a] + fine[2 * a + 1];
            }
        }
        // Keys over the span and one area beyond on each side, and their blocks.
        for si in 0..live {
            let s = s0 + si as u32;
            let m = model.n >> s;
            let a0 = (lo >> s).saturating_sub(1);
            let a1 = (((hi - 1) >> s) + 1).min(m - 1);
            let o = model.offsets[si];
            let shift = model.smax - s;
            let h = &self.hsum[si];
            // Edges apart, D is 2·h[a] − h[a−1] − h[a+1]: over windows of three sums.
            let (i0, i1) = (a0.max(1), a1.min(m - 2));
            if a0 == 0 {
                let d = 2 * (h[0] - h[1]);
                self.blocks.set(&mut self.keys, o, d.abs() << shift);
            }
            if i0 <= i1 {
                for (k, w) in h[i0 - 1..=i1 + 1].windows(3).enumerate() {
                    let d = 2 * w[1] - w[0] - w[2];
                    self.blocks
                        .set(&mut self.keys, o + i0 + k, d.abs() << shift);
                }
            }
            if a1 == m - 1 {
                let d = 2 * (h[m - 1] - h[m - 2]);
                self.blocks.set(&mut self.keys, o + m - 1, d.abs() << shift);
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
    rng: Xoshiro256pp,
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

    /// Draws `k` distinct pixels uniformly among `len` starting at `start` and appends them to
    /// the move. For `len <= 64`: a uniformly random `len`-bit mask, redrawn until it has
    /// exactly `k` bits (conditioned on its popcount a uniform mask is a uniform `k`-subset; for
    /// `k = len/2` about 3 draws at `len = 8`, 10 at `len = 64`). Beyond: partial Fisher-Yates.
    fn draw(&mut self, start: usize, len: usize, k: usize) {
        if len <= 64 {
            let full = if len == 64 {
                u64::MAX
            } else {
                (1u64 << len) - 1
            };
            let mut m = self.rng.next_u64() & full;
            while m.count_ones() as usize != k {
                m = self.rng.next_u64() & full;
            }
            while m != 0 {
                self.mv.pixels.push(start + m.trailing_zeros() as usize);
                m &= m - 1;
            }
            return;
        }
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
        let (best, count) = self.fit.best();
        if best <= 0 {
            return Step {
                scale: None,
                area: 0,
                particles: 0,
            };
        }
        let r = if count == 1 {
            0
        } else {
            self.rng.gen_range(0..count)
        };
        let flat = self.fit.nth_best(best, r);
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
        for v in &mut self.g[p * len..(p + 1) * len] {
            *v += dir;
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
