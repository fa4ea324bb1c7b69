//! The block model of Fig. 4E (docs/semantics.md section 4), as a generated transition system.
//!
//! `N` pixels (a power of two), scale `S`, `M = N / 2^S` areas in a row, `B` blocks. A state is
//! an arrangement `(c_1, ..., c_M)` of non-negative counts with sum `B`; a transition moves one
//! block from an area to an adjacent area. There are `C(B+M-1, M-1)` arrangements and
//! `2(M-1)·C(B+M-2, M-1)` moves (each of the `M-1` boundaries is crossed in each direction from
//! every arrangement whose area on the near side is non-empty, and fixing one block there leaves
//! `C(B-1+M-1, M-1)` arrangements).
//!
//! **Ranking.** Arrangements are ranked by the combinatorial number system, never hashed: by
//! stars and bars, `(c_1..c_M)` is the `(M-1)`-subset of bar positions
//! `p_j = c_1 + ... + c_j + (j - 1)` of `{0, ..., B+M-2}`, and its rank is the colexicographic
//! rank `Σ_j C(p_j, j)`, a bijection onto `0..C(B+M-1, M-1)`. A move across boundary `j`
//! changes only `p_j` by one, so the rank of its target is the rank of its source plus or minus
//! one binomial coefficient, `C(p_j - 1, j - 1)` (rightwards) or `C(p_j, j - 1)` (leftwards):
//! every move costs one table look-up. Arrangements are visited in rank order by the colex
//! successor of the bar positions (amortised `O(1)` per arrangement).
//!
//! **Mob.** Every arrangement is reachable from every other (a block can be walked to any area
//! one step at a time), so `Mob` from any initial arrangement has every arrangement as an object,
//! numbered by its rank, and is one strongly connected component. It is nevertheless built from
//! the moves by the preorder's SCC pass, as every `Mob` is, and the tests check the single
//! component rather than assume it.
//!
//! **Memory.** Building the `Mob` holds the moves as a `(usize, usize)` list (16 bytes a move),
//! the preorder's sorted copy (8 bytes) and adjacency (4 bytes), and per arrangement the
//! component bookkeeping; measured, about 28 bytes a move plus 46 bytes an arrangement at the
//! peak, so about 480 bytes an arrangement at `B = M = 16` (BENCHMARKS.md has the figures: the
//! largest built on a 24 GiB machine has 17,383,860 arrangements, 6.7 GiB, 29 s).
//!
//! Example:
//! ```
//! use catcheck::mob::BlockModel;
//! let m = BlockModel::new(1024, 7, Some(8)).unwrap();
//! assert_eq!(m.n_states().to_string(), "6435");
//! assert_eq!(m.n_moves().to_string(), "48048");
//! let mob = m.build(10_000).unwrap();
//! assert_eq!(mob.preorder.n_components(), 1);
//! ```

use super::system::Mob;
use crate::core::ids::ObjId;
use crate::core::thin::Preorder;
use num_bigint::BigUint;
use num_traits::{One, ToPrimitive, Zero};
use std::fmt;

/// The largest `N` accepted (`2^40`).
pub const MAX_N: u64 = 1 << 40;
/// The largest block count accepted (`2^31`; counts are stored as `u32`).
pub(crate) const MAX_BLOCKS: u64 = 1 << 31;
/// Arrangements are named (`(1,0,2)`) only up to this many states; beyond, by their rank.
pub(crate) const MAX_NAMED: usize = 1_000_000;

/// Why a block model could not be made or built.
#[derive(Debug, Clone, PartialEq, Eq)]
#[non_exhaustive]
pub enum BlockError {
    /// `N` is not a power of two in range.
    BadN(u64),
    /// The scale exceeds `log2 N`.
    BadScale {
        /// `N`.
        n: u64,
        /// The scale.
        scale: u64,
    },
    /// The block count is out of range.
    BadBlocks(u64),
    /// More arrangements than the limit.
    TooLarge {
        /// The model, described.
        model: String,
        /// The exact number of arrangements, in decimal, or `None` when too long to compute here.
        states: Option<String>,
        /// The number of moves, in decimal, when computed.
        moves: Option<String>,
        /// The limit on states.
        limit: usize,
        /// The `catcheck count` command that counts it.
        count_command: String,
        /// Whether the limit was set by the caller (a command's `--max-states`), so that the
        /// message may say to raise it; a command without that flag has a fixed limit.
        settable: bool,
    },
    /// Too many areas to build (the ranking table would be too large).
    TooManyAreas(u64),
    /// An initial arrangement of the wrong shape.
    BadInitial(String),
    /// The time limit ran out while building the Mob ([`BlockModel::build_within`]).
    OutOfBudget {
        /// The model, described.
        model: String,
        /// The phase, with how far it got.
        phase: String,
    },
}

impl fmt::Display for BlockError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            BlockError::BadN(n) => {
                write!(f, "n must be a power of two between 1 and 2^40, found {n}")
            }
            BlockError::BadScale { n, scale } => write!(
                f,
                "scale must be between 0 and log2(n) = {} for n = {n}, found {scale}",
                n.trailing_zeros()
            ),
            BlockError::BadBlocks(b) => {
                write!(f, "blocks must be at most 2^31, found {b}")
            }
            BlockError::TooLarge {
                model,
                states,
                moves,
                limit,
                count_command,
                settable,
            } => {
                match states {
                    Some(s) => write!(f, "the {model} has {} arrangements", short_decimal_str(s))?,
                    None => write!(f, "the {model} has far more arrangements")?,
                }
                if let Some(m) = moves {
                    write!(f, " and {} moves", short_decimal_str(m))?;
                }
                if *settable {
                    write!(
                        f,
                        ", above the limit of {limit} states for building its Mob; count it without building it with `{count_command}`, or raise the limit with --max-states (about {} bytes a state; see BENCHMARKS.md)",
                        BYTES_PER_STATE_HINT
                    )
                } else {
                    write!(
                        f,
                        ", above the limit of {limit} states for building its Mob (this command's fixed limit; `catcheck mob` can raise it); count it without building it with `{count_command}`"
                    )
                }
            }
            BlockError::TooManyAreas(m) => write!(
                f,
                "{m} areas with this many blocks are too many to build: the ranking table needs areas × (blocks + 2) entries, at most 2^30"
            ),
            BlockError::BadInitial(m) => write!(f, "{m}"),
            BlockError::OutOfBudget { model, phase } => write!(
                f,
                "the time limit ran out building the Mob of the {model}, while {phase}"
            ),
        }
    }
}

impl std::error::Error for BlockError {}

/// The peak bytes per arrangement when building at `B = M = 16`, from the measured 28 bytes a
/// move and 46 bytes an arrangement (BENCHMARKS.md).
pub(crate) const BYTES_PER_STATE_HINT: usize = 480;

/// The block model: `N` pixels, scale `S`, `M = N / 2^S` areas, `B` blocks.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct BlockModel {
    /// `N`, a power of two.
    pub n: u64,
    /// The scale `S`.
    pub scale: u32,
    /// `M = N / 2^S`.
    pub areas: u64,
    /// `B`.
    pub blocks: u64,
}

/// `C(n, k)` exactly.
pub fn binomial(n: u64, k: u64) -> BigUint {
    if k > n {
        return BigUint::zero();
    }
    let k = k.min(n - k);
    let mut r = BigUint::one();
    for i in 0..k {
        r *= n - i;
        r /= i + 1;
    }
    r
}

/// Binomials above this `min(k, n - k)` are not computed for error messages.
const MAX_EXACT_K: u64 = 20_000;

impl BlockModel {
    /// The block model for `n` pixels at `scale`, with `blocks` blocks (default `M`).
    pub fn new(n: u64, scale: u64, blocks: Option<u64>) -> Result<Self, BlockError> {
        if n == 0 || !n.is_power_of_two() || n > MAX_N {
            return Err(BlockError::BadN(n));
        }
        if scale > n.trailing_zeros() as u64 {
            return Err(BlockError::BadScale { n, scale });
        }
        let areas = n >> scale;
        let blocks = blocks.unwrap_or(areas);
        if blocks > MAX_BLOCKS {
            return Err(BlockError::BadBlocks(blocks));
        }
        Ok(BlockModel {
            n,
            scale: scale as u32,
            areas,
            blocks,
        })
    }

    /// "block model N=1024, scale 7 (8 areas), 8 blocks".
    pub fn describe(&self) -> String {
        format!(
            "block model N={}, scale {} ({} areas), {} blocks",
            self.n, self.scale, self.areas, self.blocks
        )
    }

    /// The number of arrangements, `C(B+M-1, M-1)`, exactly.
    pub fn n_states(&self) -> BigUint {
        binomial(self.blocks + self.areas - 1, self.areas - 1)
    }

    /// The number of moves, `2(M-1)·C(B+M-2, M-1)`, exactly.
    pub fn n_moves(&self) -> BigUint {
        if self.blocks == 0 || self.areas == 1 {
            return BigUint::zero();
        }
        binomial(self.blocks + self.areas - 2, self.areas - 1) * (2 * (self.areas - 1))
    }

    /// The number of arrangements if it is at most `limit`, else `None` (without computing
    /// huge binomials).
    pub fn n_states_at_most(&self, limit: u64) -> Option<u64> {
        let n = self.blocks + self.areas - 1;
        let k = (self.areas - 1).min(self.blocks);
        // C(n, i) grows with i for i <= n/2, and k <= n/2.
        let mut r: u128 = 1;
        for i in 0..k {
            r = r * (n - i) as u128 / (i + 1) as u128;
            if r > limit as u128 {
                return None;
            }
        }
        Some(r as u64)
    }

    /// The `catcheck count` command that counts this model.
    pub(crate) fn count_command(&self) -> String {
        let mut s = format!("catcheck count --n {} --scale {}", self.n, self.scale);
        if self.blocks != self.areas {
            s.push_str(&format!(" --blocks {}", self.blocks));
        }
        s
    }

    fn too_large(&self, limit: usize) -> BlockError {
        let k = (self.areas - 1).min(self.blocks);
        let exact = k <= MAX_EXACT_K;
        BlockError::TooLarge {
            model: self.describe(),
            states: exact.then(|| self.n_states().to_string()),
            moves: exact.then(|| self.n_moves().to_string()),
            limit,
            count_command: self.count_command(),
            settable: true,
        }
    }

    /// The ranker of this model's arrangements, if there are at most `limit` of them.
    pub fn ranker(&self, limit: usize) -> Result<Ranker, BlockError> {
        let cap = (limit as u64).min(crate::core::ids::MAX_ID as u64);
        let total = self
            .n_states_at_most(cap)
            .ok_or_else(|| self.too_large(limit))?;
        if (self.areas as u128) * (self.blocks as u128 + 2) > 1 << 30 {
            return Err(BlockError::TooManyAreas(self.areas));
        }
        Ok(Ranker::new(
            self.areas as usize,
            self.blocks as usize,
            total,
        ))
    }

    /// The default initial arrangement: the blocks spread as evenly as possible, the remainder
    /// one each to the leftmost areas.
    pub(crate) fn default_initial(&self) -> Vec<u64> {
        let (q, r) = (self.blocks / self.areas, self.blocks % self.areas);
        (0..self.areas).map(|i| q + u64::from(i < r)).collect()
    }

    /// Checks an initial arrangement.
    pub(crate) fn check_initial(&self, counts: &[u64]) -> Result<(), BlockError> {
        if counts.len() as u64 != self.areas {
            return Err(BlockError::BadInitial(format!(
                "an initial arrangement needs one count per area ({}), found {}",
                self.areas,
                counts.len()
            )));
        }
        let sum: u128 = counts.iter().map(|&c| c as u128).sum();
        if sum != self.blocks as u128 {
            return Err(BlockError::BadInitial(format!(
                "the initial counts sum to {sum}, but there are {} blocks",
                self.blocks
            )));
        }
        Ok(())
    }

    /// Builds the `Mob` (every arrangement, numbered by rank; every move), refusing above
    /// `limit` states. The initial object is the default initial arrangement.
    pub fn build(&self, limit: usize) -> Result<Mob, BlockError> {
        self.build_from(limit, None)
    }

    /// As [`BlockModel::build`] from the given initial arrangement.
    pub fn build_from(&self, limit: usize, initial: Option<&[u64]>) -> Result<Mob, BlockError> {
        self.build_within(limit, initial, &crate::search::Budget::unlimited())
    }

    /// As [`BlockModel::build_from`] within `budget`'s time limit: the moves, the preorder
    /// (its sort, components and closure) and the names each read the clock every few
    /// thousand states; [`BlockError::OutOfBudget`] says which phase and how far.
    pub fn build_within(
        &self,
        limit: usize,
        initial: Option<&[u64]>,
        budget: &crate::search::Budget,
    ) -> Result<Mob, BlockError> {
        let out = |phase: String| BlockError::OutOfBudget {
            model: self.describe(),
            phase,
        };
        let r = self.ranker(limit)?;
        let init: Vec<u64> = match initial {
            Some(c) => {
                self.check_initial(c)?;
                c.to_vec()
            }
            None => self.default_initial(),
        };
        let init32: Vec<u32> = init.iter().map(|&c| c as u32).collect();
        let total = r.total();
        let edges = r.moves_within(&mut |i| budget.tick(i)).map_err(|done| {
            out(format!(
                "listing the moves: {done} of {total} arrangements done"
            ))
        })?;
        let mut p = match Preorder::from_relation_with_stop(total, &edges, u128::MAX, &mut || {
            budget.expired()
        }) {
            Ok(p) => p,
            Err(crate::core::thin::ThinError::Stopped { rows, components }) => {
                return Err(out(format!(
                    "building the preorder of the {total} arrangements ({} moves): {rows} of {components} closure rows",
                    edges.len()
                )))
            }
            Err(crate::core::thin::ThinError::StoppedInComponents { visited, objects }) => {
                return Err(out(format!(
                    "building the preorder of the {total} arrangements ({} moves): its strongly connected components, {visited} of {objects} arrangements visited",
                    edges.len()
                )))
            }
            Err(e) => panic!("moves are between ranks in range: {e}"),
        };
        drop(edges);
        if total <= MAX_NAMED {
            let mut names = Vec::with_capacity(total);
            let mut it = r.iter();
            while let Some(c) = it.next_counts() {
                if budget.tick(names.len() as u64) {
                    return Err(out(format!(
                        "naming the arrangements: {} of {total}",
                        names.len()
                    )));
                }
                names.push(arrangement_name(c));
            }
            p.set_names(Some(names)).expect("one name per arrangement");
        }
        let initial = ObjId::from_u32(r.rank(&init32) as u32);
        Ok(Mob::from_complete(p, initial))
    }
}

/// `(1,0,2)`.
pub(crate) fn arrangement_name(c: &[u32]) -> String {
    let mut s = String::with_capacity(2 * c.len() + 2);
    s.push('(');
    for (i, x) in c.iter().enumerate() {
        if i > 0 {
            s.push(',');
        }
        s.push_str(&x.to_string());
    }
    s.push(')');
    s
}

/// Ranks and unranks the arrangements of `B` blocks over `M` areas (colex rank of the bar
/// positions), with a table of the binomials it needs.
#[derive(Debug, Clone)]
pub struct Ranker {
    m: usize,
    b: usize,
    total: usize,
    /// `table[j * (B + 2) + d] = C(j - 1 + d, j)` for `j < M`, `d <= B + 1` (a bar position
    /// `p_j` is between `j - 1` and `j - 1 + B`), saturating.
    table: Vec<u64>,
}

impl Ranker {
    fn new(m: usize, b: usize, total: u64) -> Ranker {
        let w = b + 2;
        let mut table = vec![0u64; m * w];
        for t in table.iter_mut().take(w) {
            *t = 1;
        }
        for j in 1..m {
            for d in 1..w {
                table[j * w + d] = table[(j - 1) * w + d].saturating_add(table[j * w + d - 1]);
            }
        }
        Ranker {
            m,
            b,
            total: total as usize,
            table,
        }
    }

    /// The ranker of the arrangements of `b` blocks over `m >= 1` areas (any `m`, not only the
    /// block model's powers of two), if there are at most `limit` of them.
    pub fn with_limit(m: usize, b: usize, limit: usize) -> Option<Ranker> {
        if m == 0 || (m as u128) * (b as u128 + 2) > 1 << 30 {
            return None;
        }
        let n = (b + m - 1) as u128;
        let k = ((m - 1).min(b)) as u128;
        let mut r: u128 = 1;
        for i in 0..k {
            r = r * (n - i) / (i + 1);
            if r > limit as u128 {
                return None;
            }
        }
        Some(Ranker::new(m, b, r as u64))
    }

    /// `C(p, j)` for `j - 1 <= p <= j + B`.
    #[inline]
    fn c(&self, p: usize, j: usize) -> u64 {
        self.table[j * (self.b + 2) + (p + 1 - j)]
    }

    /// The number of arrangements.
    pub fn total(&self) -> usize {
        self.total
    }

    /// The number of areas.
    pub fn areas(&self) -> usize {
        self.m
    }

    /// The number of blocks.
    pub fn blocks(&self) -> usize {
        self.b
    }

    /// The rank of an arrangement (counts must have length `M` and sum `B`).
    pub fn rank(&self, counts: &[u32]) -> u64 {
        let mut r = 0u64;
        let mut sum = 0usize;
        for j in 1..self.m {
            sum += counts[j - 1] as usize;
            r += self.c(sum + j - 1, j);
        }
        r
    }

    /// The arrangement of rank `r` (`r < total`).
    pub fn unrank(&self, mut r: u64) -> Vec<u32> {
        let k = self.m - 1;
        let mut pos = vec![0usize; k + 2];
        let mut hi = self.b + self.m - 1; // exclusive bound for p_j
        for j in (1..=k).rev() {
            let mut p = (hi - 1).min(self.b + j - 1);
            while self.c(p, j) > r {
                p -= 1;
            }
            pos[j] = p;
            r -= self.c(p, j);
            hi = p;
        }
        counts_from_positions(&pos, self.m, self.b)
    }

    /// An iterator over the arrangements in rank order.
    pub fn iter(&self) -> RankIter<'_> {
        RankIter::new(self)
    }

    /// Every move as `(rank, rank)`, sorted.
    pub fn all_moves(&self) -> Vec<(usize, usize)> {
        self.moves_within(&mut |_| false)
            .expect("a stop predicate that never stops")
    }

    /// As [`Ranker::all_moves`], calling `stop(r)` before the moves of the arrangement of rank
    /// `r`: `Err(r)` (the arrangements done) when it returns `true`.
    pub(crate) fn moves_within(
        &self,
        stop: &mut dyn FnMut(u64) -> bool,
    ) -> Result<Vec<(usize, usize)>, u64> {
        let per = if self.b == 0 {
            0
        } else {
            2 * (self.m - 1) * self.b / (self.b + self.m - 1) + 1
        };
        let mut out = Vec::with_capacity(self.total.saturating_mul(per));
        let mut it = self.iter();
        let mut r = 0u64;
        let mut buf: Vec<u64> = Vec::with_capacity(2 * self.m);
        // Sorted by source, then target: the preorder's sort then finds the list in order.
        while it.advance() {
            if stop(r) {
                return Err(r);
            }
            buf.clear();
            it.moves(r, |t| buf.push(t));
            buf.sort_unstable();
            out.extend(buf.iter().map(|&t| (r as usize, t as usize)));
            r += 1;
        }
        Ok(out)
    }

    /// The moves from the arrangement `counts` of rank `r`, as target ranks.
    pub fn moves_of(&self, counts: &[u32], r: u64) -> Vec<u64> {
        let mut pos = vec![0usize; self.m + 1];
        let mut sum = 0;
        for j in 1..self.m {
            sum += counts[j - 1] as usize;
            pos[j] = sum + j - 1;
        }
        let mut out = Vec::new();
        moves_from_positions(self, &pos, r, |t| out.push(t));
        out
    }
}

fn counts_from_positions(pos: &[usize], m: usize, b: usize) -> Vec<u32> {
    // p_0 = -1, p_M = B + M - 1; c_j = p_j - p_{j-1} - 1.
    let mut out = Vec::with_capacity(m);
    let mut prev: isize = -1;
    let bars = pos[1..m].iter().map(|&p| p as isize);
    for p in bars.chain(std::iter::once((b + m - 1) as isize)) {
        out.push((p - prev - 1) as u32);
        prev = p;
    }
    out
}

/// `pos[1..m]` are the bar positions (`pos[0]` unused).
#[inline]
fn moves_from_positions(rk: &Ranker, pos: &[usize], r: u64, mut f: impl FnMut(u64)) {
    let m = rk.m;
    let top = rk.b + m - 1;
    for j in 1..m {
        let p = pos[j];
        let below = if j == 1 { 0 } else { pos[j - 1] + 1 };
        let above = if j + 1 == m { top } else { pos[j + 1] };
        // c_j = p - below > 0: a block of area j crosses boundary j rightwards (p_j decreases).
        if p > below {
            f(r - rk.c(p - 1, j - 1));
        }
        // c_{j+1} = above - p - 1 > 0: a block of area j+1 crosses leftwards (p_j increases).
        if above > p + 1 {
            f(r + rk.c(p, j - 1));
        }
    }
}

/// Visits arrangements in rank order (colex successor of the bar positions).
pub struct RankIter<'a> {
    rk: &'a Ranker,
    pos: Vec<usize>,
    counts: Vec<u32>,
    started: bool,
    done: bool,
}

impl<'a> RankIter<'a> {
    fn new(rk: &'a Ranker) -> Self {
        let k = rk.m - 1;
        let mut pos = vec![0usize; rk.m + 1];
        for (j, p) in pos.iter_mut().enumerate().take(k + 1).skip(1) {
            *p = j - 1;
        }
        RankIter {
            rk,
            pos,
            counts: Vec::new(),
            started: false,
            done: false,
        }
    }

    /// Moves to the next arrangement; `false` when there is none.
    pub fn advance(&mut self) -> bool {
        if self.done {
            return false;
        }
        if !self.started {
            self.started = true;
            return true;
        }
        let k = self.rk.m - 1;
        let top = self.rk.b + self.rk.m - 1;
        // Smallest j with p_j + 1 < p_{j+1} (p_{k+1} = top).
        let mut j = 1;
        while j <= k {
            let next = if j == k { top } else { self.pos[j + 1] };
            if self.pos[j] + 1 < next {
                break;
            }
            j += 1;
        }
        if j > k {
            self.done = true;
            return false;
        }
        self.pos[j] += 1;
        for i in 1..j {
            self.pos[i] = i - 1;
        }
        true
    }

    /// The moves from the current arrangement (of rank `r`), as target ranks.
    pub fn moves(&self, r: u64, f: impl FnMut(u64)) {
        moves_from_positions(self.rk, &self.pos, r, f);
    }

    /// The current arrangement's counts.
    pub fn counts(&mut self) -> &[u32] {
        self.counts = counts_from_positions(&self.pos, self.rk.m, self.rk.b);
        &self.counts
    }

    /// Advances and returns the next arrangement's counts.
    pub fn next_counts(&mut self) -> Option<&[u32]> {
        if self.advance() {
            Some(self.counts())
        } else {
            None
        }
    }
}

/// The straightforward construction the ranking replaces, for tests and `catcheck-bench mob`:
/// every arrangement enumerated and numbered in a hash map, every move's target looked up. The
/// numbering is the ranker's (arrangements are enumerated in rank order), so the two
/// constructions give the same sorted move list.
///
/// Complexity: `O(n · M)` expected for `n` arrangements, with a hash of `M` counts per look-up.
pub fn hashed_moves(rk: &Ranker) -> Vec<(usize, usize)> {
    use hashbrown::HashMap;
    let mut index: HashMap<Vec<u32>, u32> = HashMap::with_capacity(rk.total());
    let mut all: Vec<Vec<u32>> = Vec::with_capacity(rk.total());
    let mut it = rk.iter();
    while let Some(c) = it.next_counts() {
        index.insert(c.to_vec(), all.len() as u32);
        all.push(c.to_vec());
    }
    let mut out = Vec::new();
    let mut buf: Vec<usize> = Vec::new();
    let mut b = vec![0u32; rk.areas()];
    for (r, a) in all.iter().enumerate() {
        buf.clear();
        for i in 0..a.len().saturating_sub(1) {
            for (src, dst) in [(i, i + 1), (i + 1, i)] {
                if a[src] > 0 {
                    b.copy_from_slice(a);
                    b[src] -= 1;
                    b[dst] += 1;
                    buf.push(index[&b] as usize);
                }
            }
        }
        buf.sort_unstable();
        out.extend(buf.iter().map(|&t| (r, t)));
    }
    out
}

/// `log10` of a big integer (for messages).
pub fn log10(x: &BigUint) -> f64 {
    let bits = x.bits();
    if bits < 1000 {
        x.to_f64().map(f64::log10).unwrap_or(f64::INFINITY)
    } else {
        let shift = bits - 64;
        let top = (x >> shift).to_f64().unwrap_or(0.0);
        top.log10() + shift as f64 * std::f64::consts::LOG10_2
    }
}

/// A big integer for a line of text: in full up to 30 digits, else its leading and trailing
/// digits, its length and its order of magnitude.
pub fn short_decimal(x: &BigUint) -> String {
    short_decimal_str(&x.to_string())
}

/// As [`short_decimal`] for a decimal string.
pub(crate) fn short_decimal_str(s: &str) -> String {
    if s.len() <= 30 {
        return s.to_string();
    }
    let lead: f64 = s[..4].parse::<f64>().unwrap_or(0.0) / 1000.0;
    let (mut m, mut e) = ((lead * 100.0).round() / 100.0, s.len() - 1);
    if m >= 10.0 {
        m /= 10.0;
        e += 1;
    }
    format!(
        "{}…{} ({} digits, about {m:.2}e{e})",
        &s[..12],
        &s[s.len() - 6..],
        s.len(),
    )
}
