//! The reference tracker: after every move, every area sum, every key and `R_a` are
//! recomputed from the pixels, by the obvious loops. It exists to be trusted by reading, and to
//! check [`crate::gripper::sim::Incremental`] against (the tests compare whole trajectories).

use super::params::Model;
use super::sim::{d_of, Fitness, Move};

/// Recomputes everything from the pixel heights after every move.
#[derive(Debug, Clone)]
pub struct FullRecompute {
    hsum: Vec<Vec<i64>>,
    keys: Vec<i64>,
    ra: i64,
}

impl FullRecompute {
    fn recompute(&mut self, model: &Model, g: &[i64]) {
        let n = model.n;
        let h: Vec<i64> = (0..n).map(|x| model.q * g[x] - model.target[x]).collect();
        let total: i64 = h.iter().sum();
        self.ra = h.iter().map(|&v| (n as i64 * v - total).abs()).sum();
        self.hsum.clear();
        self.keys.clear();
        for s in model.smin..=model.smax {
            let len = 1usize << s;
            let sums: Vec<i64> = (0..n / len)
                .map(|a| h[a * len..(a + 1) * len].iter().sum())
                .collect();
            for a in 0..sums.len() {
                self.keys.push(d_of(&sums, a).abs() << (model.smax - s));
            }
            self.hsum.push(sums);
        }
    }
}

impl Fitness for FullRecompute {
    fn new(model: &Model) -> Self {
        let mut me = FullRecompute {
            hsum: Vec::new(),
            keys: Vec::new(),
            ra: 0,
        };
        me.recompute(model, &vec![0; model.n]);
        me
    }

    fn keys(&self) -> &[i64] {
        &self.keys
    }

    fn best(&self) -> (i64, usize) {
        let best = self.keys.iter().copied().max().unwrap_or(0);
        (best, self.keys.iter().filter(|&&k| k == best).count())
    }

    fn nth_best(&self, best: i64, r: usize) -> usize {
        (0..self.keys.len())
            .filter(|&i| self.keys[i] == best)
            .nth(r)
            .unwrap_or(0)
    }

    fn d(&self, model: &Model, s: u32, p: usize) -> i64 {
        d_of(&self.hsum[(s - model.smin) as usize], p)
    }

    fn ra_int(&self) -> i64 {
        self.ra
    }

    fn apply(&mut self, model: &Model, g: &[i64], _mv: &Move) {
        self.recompute(model, g);
    }
}
