//! Many runs of one configuration, over threads, and the statistics over runs.
//!
//! Run `r` always uses the random stream [`run_rng`](super::sim::run_rng)`(seed, r)`
//! (xoshiro256++, see [`super::rng`]), whichever thread takes it, and the per-cycle sums over
//! runs are exact integers (`R_a` is an integer in the simulator, see [`super::params`]), so the
//! sums, and everything printed from them, are the same for every thread count and every
//! schedule. Threads are `std::thread::scope`d workers
//! pulling run indices from an atomic counter; no dependency is needed for that.
//!
//! [`simulate_within`] runs within a [`Budget`] (`--timeout`): every worker reads its clock
//! before each run and every [`CLOCK_EVERY_CYCLES`] cycles within a run, so a simulation of
//! any size ends soon after its deadline, with an error ([`GripperError::Undecided`]) rather
//! than statistics of part of the runs.

use super::params::Model;
use super::sim::{Fitness, Sim};
use super::GripperError;
use crate::budget::Budget;
use std::sync::atomic::{AtomicBool, AtomicU64, AtomicUsize, Ordering};

/// The largest number of runs accepted in one configuration (keeps the exact sums of squares
/// inside `u128`).
pub const MAX_RUNS: usize = 1 << 20;

/// A worker of [`simulate_within`] reads the budget's clock every this many cycles of a run
/// (a cycle costs a microsecond or more, a clock read some 25 ns).
pub const CLOCK_EVERY_CYCLES: usize = 16;

/// What to keep besides the means.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct Keep {
    /// The winning scale's distribution per cycle.
    pub scales: bool,
    /// Every run's `R_a` trajectory (for resampling).
    pub per_run: bool,
}

/// Sums over runs, per cycle (index 0 is the flat start, index `t` the state after `t` cycles).
#[derive(Debug, Clone, PartialEq)]
pub struct Stats {
    /// Runs.
    pub runs: usize,
    /// Cycles per run.
    pub cycles: usize,
    /// Scales (`S_min`, number of scales), for the scale distribution.
    pub smin: u32,
    /// Number of scales.
    pub n_scales: usize,
    /// `Σ_runs` of the integer `R_a`.
    pub ra_sum: Vec<i128>,
    /// `Σ_runs` of its square (`None` at a cycle where the exact sum would overflow).
    pub ra_sq: Vec<Option<u128>>,
    /// `Σ_runs` of the particles moved in the cycle.
    pub particles: Vec<u64>,
    /// Per cycle, `n_scales + 1` counts: runs won by each scale, then runs where nothing moved.
    pub scale_counts: Vec<u32>,
    /// Per run (run-major), the integer `R_a` at every cycle, if kept.
    pub per_run: Vec<i64>,
    /// Factor from the integer `R_a` to real units.
    pub ra_factor: f64,
}

impl Stats {
    fn empty(model: &Model, keep: Keep) -> Stats {
        let c = model.cycles + 1;
        let ns = model.n_scales();
        Stats {
            runs: 0,
            cycles: model.cycles,
            smin: model.smin,
            n_scales: ns,
            ra_sum: vec![0; c],
            ra_sq: vec![Some(0); c],
            particles: vec![0; c],
            scale_counts: if keep.scales {
                vec![0; c * (ns + 1)]
            } else {
                Vec::new()
            },
            per_run: Vec::new(),
            ra_factor: model.ra_real(1.0),
        }
    }

    fn merge(&mut self, o: &Stats) {
        self.runs += o.runs;
        for i in 0..self.ra_sum.len() {
            self.ra_sum[i] += o.ra_sum[i];
            self.ra_sq[i] = match (self.ra_sq[i], o.ra_sq[i]) {
                (Some(a), Some(b)) => a.checked_add(b),
                _ => None,
            };
            self.particles[i] += o.particles[i];
        }
        for (a, b) in self.scale_counts.iter_mut().zip(&o.scale_counts) {
            *a += b;
        }
    }

    /// Mean `R_a` (real units) at cycle `t`.
    pub fn ra_mean(&self, t: usize) -> f64 {
        self.ra_sum[t] as f64 / self.runs as f64 * self.ra_factor
    }

    /// Standard error of the mean `R_a` at cycle `t` (0 for one run; NaN on overflow).
    pub fn ra_sem(&self, t: usize) -> f64 {
        let n = self.runs as i128;
        if n < 2 {
            return 0.0;
        }
        let Some(sq) = self.ra_sq[t] else {
            return f64::NAN;
        };
        // n·Σx² − (Σx)², exact when it fits.
        let s = self.ra_sum[t];
        let var_num = (sq as i128)
            .checked_mul(n)
            .and_then(|a| s.checked_mul(s).map(|b| a - b));
        let var = match var_num {
            Some(v) => v as f64 / (n * (n - 1)) as f64,
            None => {
                let m = s as f64 / n as f64;
                (sq as f64 - n as f64 * m * m) / (n - 1) as f64
            }
        };
        (var.max(0.0) / n as f64).sqrt() * self.ra_factor
    }

    /// Mean particles moved in cycle `t`.
    pub fn particles_mean(&self, t: usize) -> f64 {
        self.particles[t] as f64 / self.runs as f64
    }

    /// Fraction of runs in which scale `smin + k` won at cycle `t` (`k = n_scales`: nothing
    /// moved).
    /// NaN if the distribution was not kept ([`Keep::scales`]) or the indices are out of range.
    pub fn scale_fraction(&self, t: usize, k: usize) -> f64 {
        match self.scale_counts.get(t * (self.n_scales + 1) + k) {
            Some(&c) if k <= self.n_scales => c as f64 / self.runs as f64,
            _ => f64::NAN,
        }
    }

    /// The CSV of `catcheck gripper simulate`.
    pub fn csv(&self, scales: bool) -> String {
        let mut out = String::from("cycle,ra_mean,ra_sem,particles_mean");
        let with_scales = scales && !self.scale_counts.is_empty();
        if with_scales {
            for k in 0..self.n_scales {
                out.push_str(&format!(",win_s{}", self.smin + k as u32));
            }
            out.push_str(",win_none");
        }
        out.push('\n');
        for t in 0..=self.cycles {
            out.push_str(&format!(
                "{t},{:.8},{:.8},{:.4}",
                self.ra_mean(t),
                self.ra_sem(t),
                self.particles_mean(t)
            ));
            if with_scales {
                for k in 0..=self.n_scales {
                    out.push_str(&format!(",{:.4}", self.scale_fraction(t, k)));
                }
            }
            out.push('\n');
        }
        out
    }
}

/// Progress over a batch of runs: a count of the runs done that the simulation raises from its
/// worker threads, and an optional report called with the new count after each run (the
/// command-line programs forward it to their progress bar; the library prints nothing).
pub struct Progress {
    done: AtomicU64,
    total: u64,
    label: String,
    report: Option<Box<Report>>,
    stop: AtomicBool,
}

/// What [`Progress`] calls after each run, with the runs done so far.
type Report = dyn Fn(u64) + Send + Sync;

impl std::fmt::Debug for Progress {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Progress")
            .field("done", &self.done())
            .field("total", &self.total)
            .field("label", &self.label)
            .field("reporting", &self.report.is_some())
            .finish()
    }
}

impl Progress {
    /// A progress count for `total` runs, without a report.
    pub fn new(label: &str, total: u64) -> Progress {
        Progress {
            done: AtomicU64::new(0),
            total,
            label: label.to_string(),
            report: None,
            stop: AtomicBool::new(false),
        }
    }

    /// A progress count for `total` runs that calls `report(runs done)` after each run (from
    /// the thread that did it; the calls of several threads may come in any order).
    pub fn reporting(
        label: &str,
        total: u64,
        report: impl Fn(u64) + Send + Sync + 'static,
    ) -> Progress {
        Progress {
            report: Some(Box::new(report)),
            ..Progress::new(label, total)
        }
    }

    /// Asks the simulation reporting to this counter to stop: no run starts after this (the
    /// runs under way finish), and [`simulate`] returns the statistics of the runs done so far,
    /// which the caller must treat as incomplete. The Python bindings call this on Ctrl-C.
    pub fn stop(&self) {
        self.stop.store(true, Ordering::Relaxed);
    }

    /// Whether [`Progress::stop`] was called.
    pub fn stopped(&self) -> bool {
        self.stop.load(Ordering::Relaxed)
    }

    /// The runs done so far.
    pub fn done(&self) -> u64 {
        self.done.load(Ordering::Relaxed)
    }

    /// The runs expected in all.
    pub fn total(&self) -> u64 {
        self.total
    }

    /// The label given at creation.
    pub fn label(&self) -> &str {
        &self.label
    }

    fn tick(&self) {
        let done = self.done.fetch_add(1, Ordering::Relaxed) + 1;
        if let Some(r) = &self.report {
            r(done);
        }
    }
}

/// A thread's kept per-run trajectories, by run index.
type KeptRuns = Vec<(usize, Vec<i64>)>;

/// Which tracker of the fitting measure a simulation uses (they agree bit for bit).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[non_exhaustive]
pub enum Tracker {
    /// The incremental tracker ([`crate::gripper::Incremental`]).
    Incremental,
    /// The full recomputation ([`crate::gripper::FullRecompute`]), the reference.
    Full,
}

impl Tracker {
    /// Its name in summaries (`incremental`, `full`).
    pub fn name(self) -> &'static str {
        match self {
            Tracker::Incremental => "incremental",
            Tracker::Full => "full",
        }
    }
}

/// [`simulate`] with the tracker chosen at run time.
pub fn simulate_with(
    tracker: Tracker,
    model: &Model,
    seed: u64,
    runs: usize,
    threads: usize,
    keep: Keep,
    progress: Option<&Progress>,
) -> Stats {
    match tracker {
        Tracker::Incremental => {
            simulate::<crate::gripper::Incremental>(model, seed, runs, threads, keep, progress)
        }
        Tracker::Full => {
            simulate::<crate::gripper::FullRecompute>(model, seed, runs, threads, keep, progress)
        }
    }
}

/// Runs `runs` runs of `model` from the flat start over `threads` threads. When `progress` is
/// stopped ([`Progress::stop`]) no further run starts, and the statistics cover the runs done
/// ([`Stats::runs`] is then below `runs`).
pub fn simulate<F: Fitness>(
    model: &Model,
    seed: u64,
    runs: usize,
    threads: usize,
    keep: Keep,
    progress: Option<&Progress>,
) -> Stats {
    // Without a budget nothing runs out: the error case does not occur.
    simulate_runs::<F>(model, seed, runs, threads, keep, progress, None)
        .unwrap_or_else(|_| Stats::empty(model, keep))
}

/// [`simulate_with`] within `budget`: the statistics of all `runs` runs, or, when the budget
/// runs out first (its deadline, stop flag or memory limit; read before each run and every
/// [`CLOCK_EVERY_CYCLES`] cycles), [`GripperError::Undecided`] saying how many runs were done
/// and naming the limit ([`Budget::name_limit`]). A stopped `progress` ([`Progress::stop`])
/// ends it as [`simulate`] does, with the runs done.
#[allow(clippy::too_many_arguments)]
pub fn simulate_within(
    tracker: Tracker,
    model: &Model,
    seed: u64,
    runs: usize,
    threads: usize,
    keep: Keep,
    progress: Option<&Progress>,
    budget: &Budget,
) -> Result<Stats, GripperError> {
    let b = Some(budget);
    let run = match tracker {
        Tracker::Incremental => simulate_runs::<crate::gripper::Incremental>(
            model, seed, runs, threads, keep, progress, b,
        ),
        Tracker::Full => simulate_runs::<crate::gripper::FullRecompute>(
            model, seed, runs, threads, keep, progress, b,
        ),
    };
    run.map_err(|done| GripperError::Undecided {
        why: budget.name_limit(&format!(
            "the simulation stopped after {done} of {runs} runs of {} cycles (N = {}, S = {}..{})",
            model.cycles, model.n, model.smin, model.smax
        )),
    })
}

/// The runs of [`simulate`], within `budget` if given: the statistics, or when the budget ran
/// out the number of runs completed (the partial sums are not merged: they are thrown away).
fn simulate_runs<F: Fitness>(
    model: &Model,
    seed: u64,
    runs: usize,
    threads: usize,
    keep: Keep,
    progress: Option<&Progress>,
    budget: Option<&Budget>,
) -> Result<Stats, usize> {
    let threads = threads.clamp(1, runs.max(1));
    let next = AtomicUsize::new(0);
    let out_of_budget = AtomicBool::new(false);
    let parts: Vec<(Stats, KeptRuns)> = std::thread::scope(|sc| {
        let handles: Vec<_> = (0..threads)
            .map(|_| {
                sc.spawn(|| {
                    let mut st = Stats::empty(model, keep);
                    let mut kept = Vec::new();
                    loop {
                        if progress.is_some_and(Progress::stopped)
                            || out_of_budget.load(Ordering::Relaxed)
                        {
                            break;
                        }
                        let r = next.fetch_add(1, Ordering::Relaxed);
                        if r >= runs {
                            break;
                        }
                        let Some(traj) =
                            run_into::<F>(model, seed, r as u64, &mut st, keep, budget)
                        else {
                            out_of_budget.store(true, Ordering::Relaxed);
                            break;
                        };
                        if keep.per_run {
                            kept.push((r, traj));
                        }
                        if let Some(p) = progress {
                            p.tick();
                        }
                    }
                    (st, kept)
                })
            })
            .collect();
        handles
            .into_iter()
            .map(|h| h.join().expect("simulation thread"))
            .collect()
    });
    if out_of_budget.into_inner() {
        return Err(parts.iter().map(|(st, _)| st.runs).sum());
    }
    let mut total = Stats::empty(model, keep);
    let mut kept_all: Vec<(usize, Vec<i64>)> = Vec::new();
    for (st, kept) in parts {
        total.merge(&st);
        kept_all.extend(kept);
    }
    if keep.per_run {
        kept_all.sort_by_key(|(r, _)| *r);
        total.per_run = kept_all.into_iter().flat_map(|(_, v)| v).collect();
    }
    Ok(total)
}

fn run_into<F: Fitness>(
    model: &Model,
    seed: u64,
    run: u64,
    st: &mut Stats,
    keep: Keep,
    budget: Option<&Budget>,
) -> Option<Vec<i64>> {
    // The clock, before the run and every `CLOCK_EVERY_CYCLES` cycles (`None`: it ran out; the
    // run's partial sums are then in `st`, which the caller throws away).
    let expired =
        |t: usize| t.is_multiple_of(CLOCK_EVERY_CYCLES) && budget.is_some_and(Budget::expired);
    if expired(0) {
        return None;
    }
    let mut sim: Sim<F> = Sim::new(model, seed, run);
    let ns = model.n_scales();
    let mut traj = if keep.per_run {
        Vec::with_capacity(model.cycles + 1)
    } else {
        Vec::new()
    };
    let mut record = |st: &mut Stats, t: usize, ra: i64, scale: Option<u32>, particles: u32| {
        st.ra_sum[t] += ra as i128;
        let sq = (ra as u128) * (ra as u128);
        st.ra_sq[t] = st.ra_sq[t].and_then(|a| a.checked_add(sq));
        st.particles[t] += particles as u64;
        if keep.scales {
            let k = scale.map_or(ns, |s| (s - model.smin) as usize);
            st.scale_counts[t * (ns + 1) + k] += 1;
        }
        if keep.per_run {
            traj.push(ra);
        }
    };
    record(st, 0, sim.ra_int(), None, 0);
    for t in 1..=model.cycles {
        if expired(t) {
            return None;
        }
        let step = sim.step();
        record(st, t, sim.ra_int(), step.scale, step.particles);
    }
    st.runs += 1;
    Some(traj)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::gripper::{Params, TargetKind};

    #[test]
    fn a_stopped_progress_starts_no_further_run() {
        let model = Params {
            cycles: 5,
            ..Params::paper(TargetKind::A, 2)
        }
        .model()
        .unwrap();
        let p = Progress::new("test", 8);
        let all = simulate_with(
            Tracker::Incremental,
            &model,
            1,
            8,
            2,
            Keep::default(),
            Some(&p),
        );
        assert_eq!((all.runs, p.done(), p.stopped()), (8, 8, false));
        let q = Progress::new("test", 8);
        q.stop();
        let none = simulate_with(
            Tracker::Incremental,
            &model,
            1,
            8,
            2,
            Keep::default(),
            Some(&q),
        );
        assert_eq!((none.runs, q.done()), (0, 0));
    }
}
