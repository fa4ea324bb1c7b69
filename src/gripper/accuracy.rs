//! Speed against accuracy: how the standard errors of the crossover cycles and of `R_a` fall
//! with the number of runs, what each number of runs costs in time, and what the incremental
//! tracker saves against full recomputation.
//!
//! The crossovers are statistics of mean curves, with no closed-form error; their standard
//! error for `n` runs is estimated by the bootstrap: `n` runs are drawn with replacement from a
//! pool of simulated runs (the largest `n`), the four mean curves are formed, the crossovers
//! found; the standard deviation over resamples is the standard error. (For `n` equal to the
//! pool this is the ordinary bootstrap; for smaller `n` it is the bootstrap of an `n`-run
//! experiment.) The standard error of `R_a` is the usual `s/√n` at the given cycle. The time is
//! measured: the four curves are simulated afresh with `n` runs.

use super::crossover::crossover_int;
use super::params::Params;
use super::reference::FullRecompute;
use super::sim::{Fitness, Incremental};
use super::stats::{simulate, Keep, Progress};
use super::target::TargetKind;
use super::GripperError;
use crate::chart::{Chart, Series, Style};
use crate::output::FileSet;
use rand::{Rng, SeedableRng};
use std::path::Path;

/// One row of the runs-against-error table.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct AccuracyRow {
    /// Runs.
    pub runs: usize,
    /// Mean crossover (over resamples) 5→4, 4→3, 3→2.
    pub crossover_mean: [f64; 3],
    /// Their standard errors.
    pub crossover_se: [f64; 3],
    /// Resamples in which a crossover was missing, per crossover.
    pub crossover_missing: [usize; 3],
    /// Standard error of the mean `R_a` (`S_min = 2`) at the last cycle.
    pub ra_se: f64,
    /// Seconds to simulate the four curves with this many runs.
    pub seconds: f64,
}

/// Runs against error and time, for TARGET A, `S_min = 2..5`.
pub fn runs_vs_error(
    unit: f64,
    cycles: usize,
    runs_list: &[usize],
    resamples: usize,
    seed: u64,
    threads: usize,
    progress: Option<&Progress>,
) -> Result<Vec<AccuracyRow>, GripperError> {
    let pool = runs_list.iter().copied().max().unwrap_or(0);
    let models = (2..=5)
        .map(|smin| {
            Params {
                unit,
                cycles,
                ..Params::paper(TargetKind::A, smin)
            }
            .model()
        })
        .collect::<Result<Vec<_>, _>>()?;
    let keep = Keep {
        scales: false,
        per_run: true,
    };
    let pooled: Vec<_> = models
        .iter()
        .map(|m| simulate::<Incremental>(m, seed, pool, threads, keep, progress))
        .collect();
    let len = cycles + 1;
    let mut rows = Vec::new();
    let mut rng = rand::rngs::StdRng::seed_from_u64(seed ^ 0xB007);
    for &n in runs_list {
        let start = std::time::Instant::now();
        let fresh: Vec<_> = models
            .iter()
            .map(|m| simulate::<Incremental>(m, seed, n, threads, Keep::default(), progress))
            .collect();
        let seconds = start.elapsed().as_secs_f64();
        let ra_se = fresh[0].ra_sem(cycles);
        let mut xs: [Vec<f64>; 3] = [Vec::new(), Vec::new(), Vec::new()];
        let mut missing = [0usize; 3];
        let mut sums = vec![vec![0i128; len]; 4];
        for _ in 0..resamples {
            for s in sums.iter_mut() {
                s.iter_mut().for_each(|v| *v = 0);
            }
            for _ in 0..n {
                let r = rng.gen_range(0..pool);
                for (k, st) in pooled.iter().enumerate() {
                    let traj = &st.per_run[r * len..(r + 1) * len];
                    for (a, &b) in sums[k].iter_mut().zip(traj) {
                        *a += b as i128;
                    }
                }
            }
            let c = [
                crossover_int(&sums[3], &sums[2]),
                crossover_int(&sums[2], &sums[1]),
                crossover_int(&sums[1], &sums[0]),
            ];
            for i in 0..3 {
                match c[i] {
                    Some(v) => xs[i].push(v as f64),
                    None => missing[i] += 1,
                }
            }
        }
        let stat = |v: &Vec<f64>| -> (f64, f64) {
            if v.is_empty() {
                return (f64::NAN, f64::NAN);
            }
            let m = v.iter().sum::<f64>() / v.len() as f64;
            let var =
                v.iter().map(|x| (x - m) * (x - m)).sum::<f64>() / (v.len().max(2) - 1) as f64;
            (m, var.sqrt())
        };
        let s = [stat(&xs[0]), stat(&xs[1]), stat(&xs[2])];
        rows.push(AccuracyRow {
            runs: n,
            crossover_mean: [s[0].0, s[1].0, s[2].0],
            crossover_se: [s[0].1, s[1].1, s[2].1],
            crossover_missing: missing,
            ra_se,
            seconds,
        });
    }
    Ok(rows)
}

/// One row of the incremental-against-full table.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct TrackerRow {
    /// Pixels.
    pub n: usize,
    /// Coarsest scale used (`log2 N − 3`, so the coarsest scale has 8 areas as in the paper).
    pub smax: u32,
    /// Cycles per second, incremental tracker (one thread, best of three).
    pub incremental: f64,
    /// Cycles per second, full recomputation (one thread).
    pub full: f64,
    /// Whether the two gave identical statistics.
    pub identical: bool,
}

/// The statistics and the best of three timings (cycles per second, one thread): the machine
/// may be shared, and the fastest repetition is the least disturbed.
fn timed<F: Fitness>(
    m: &super::Model,
    runs: usize,
    progress: Option<&Progress>,
) -> (super::Stats, f64) {
    let start = std::time::Instant::now();
    let st = simulate::<F>(m, 1, runs, 1, Keep::default(), progress);
    let mut best = start.elapsed().as_secs_f64();
    for _ in 0..2 {
        let start = std::time::Instant::now();
        let again = simulate::<F>(m, 1, runs, 1, Keep::default(), progress);
        best = best.min(start.elapsed().as_secs_f64());
        debug_assert_eq!(again, st);
    }
    (st, (runs * m.cycles) as f64 / best)
}

/// Incremental against full recomputation for `N = 2^k`, TARGET A, `S_min = 2`, one thread.
pub fn incremental_vs_full(
    ns: &[usize],
    unit: f64,
    cycles: usize,
    runs: usize,
) -> Result<Vec<TrackerRow>, GripperError> {
    incremental_vs_full_with(ns, unit, cycles, runs, None)
}

/// The runs [`incremental_vs_full_with`] reports to its progress count: three timings of each
/// tracker for each pixel count.
pub fn tracker_runs_total(ns: &[usize], runs: usize) -> u64 {
    (ns.len() * 2 * 3 * runs) as u64
}

/// [`incremental_vs_full`], counting every simulated run in `progress` (in all
/// [`tracker_runs_total`]).
pub fn incremental_vs_full_with(
    ns: &[usize],
    unit: f64,
    cycles: usize,
    runs: usize,
    progress: Option<&Progress>,
) -> Result<Vec<TrackerRow>, GripperError> {
    let mut rows = Vec::new();
    for &n in ns {
        let smax = n.trailing_zeros().saturating_sub(3).max(2);
        let m = Params {
            n,
            smax,
            unit,
            cycles,
            ..Params::paper(TargetKind::A, 2)
        }
        .model()?;
        let (a, inc) = timed::<Incremental>(&m, runs, progress);
        let (b, full) = timed::<FullRecompute>(&m, runs, progress);
        rows.push(TrackerRow {
            n,
            smax,
            incremental: inc,
            full,
            identical: a == b,
        });
    }
    Ok(rows)
}
/// The CSV tables [`write_accuracy`] wrote (the same text as the files).
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct AccuracyCsv {
    /// `runs_vs_error.csv`.
    pub runs_vs_error: String,
    /// `incremental_vs_full.csv`.
    pub incremental_vs_full: String,
}

/// Writes one file through `files` (under its temporary name until the set is committed): when
/// a write fails the files already written are removed too and the folder is as it was, so the
/// tables and charts are all new or all old ([`crate::output::FileSet`]).
fn write(files: &mut FileSet, name: &str, text: &str) -> Result<(), GripperError> {
    files
        .write(name, text.as_bytes())
        .map_err(|(p, e)| GripperError::Io {
            path: p.display().to_string(),
            why: format!("cannot write: {e} (the files written before it were removed)"),
        })
}

/// Writes the tables and charts of `catcheck gripper accuracy` into `dir` (which must exist):
/// `runs_vs_error.csv`, `runs_vs_crossover_se.svg`, `runs_vs_ra_se.svg`, `runs_vs_time.svg`,
/// `incremental_vs_full.csv` and `incremental_vs_full.svg`.
pub fn write_accuracy(
    dir: &Path,
    rows: &[AccuracyRow],
    trk: &[TrackerRow],
    resamples: usize,
    cycles: usize,
    threads: usize,
) -> Result<AccuracyCsv, GripperError> {
    let mut files = FileSet::new(dir);
    let mut csv = String::from(
        "runs,cross54_mean,cross54_se,cross43_mean,cross43_se,cross32_mean,cross32_se,ra_final_se,seconds\n",
    );
    for r in rows {
        csv.push_str(&format!(
            "{},{:.1},{:.2},{:.1},{:.2},{:.1},{:.2},{:.6},{:.3}\n",
            r.runs,
            r.crossover_mean[0],
            r.crossover_se[0],
            r.crossover_mean[1],
            r.crossover_se[1],
            r.crossover_mean[2],
            r.crossover_se[2],
            r.ra_se,
            r.seconds
        ));
    }
    write(&mut files, "runs_vs_error.csv", &csv)?;
    let runs_vs_error = csv;
    let pts = |f: &dyn Fn(&AccuracyRow) -> f64| {
        rows.iter()
            .map(|r| (r.runs as f64, f(r)))
            .collect::<Vec<_>>()
    };
    let chart = Chart {
        title: format!(
            "Standard error of the crossover cycles against runs ({} bootstrap resamples)",
            resamples
        ),
        xlabel: "runs (log scale)".into(),
        ylabel: "standard error (cycles)".into(),
        series: vec![
            Series::new(
                "5→4 (paper 375)",
                "cyan",
                Style::Line,
                pts(&|r| r.crossover_se[0]),
            ),
            Series::new(
                "4→3 (paper 888)",
                "blue",
                Style::Line,
                pts(&|r| r.crossover_se[1]),
            ),
            Series::new(
                "3→2 (paper 1398)",
                "green",
                Style::Line,
                pts(&|r| r.crossover_se[2]),
            ),
        ],
        log_x: true,
        ..Chart::default()
    };
    write(&mut files, "runs_vs_crossover_se.svg", &chart.to_svg())?;
    let chart = Chart {
        title: format!(
            "Standard error of R_a at cycle {} (S_min = 2) against runs",
            cycles
        ),
        xlabel: "runs (log scale)".into(),
        ylabel: "standard error of R_a".into(),
        series: vec![Series::new(
            "S_min = 2",
            "red",
            Style::Line,
            pts(&|r| r.ra_se),
        )],
        log_x: true,
        ..Chart::default()
    };
    write(&mut files, "runs_vs_ra_se.svg", &chart.to_svg())?;
    let chart = Chart {
        title: format!("Time for the four R_a curves of Fig. 4D ({threads} threads)"),
        xlabel: "runs (log scale)".into(),
        ylabel: "seconds".into(),
        series: vec![Series::new(
            "seconds",
            "black",
            Style::Line,
            pts(&|r| r.seconds),
        )],
        log_x: true,
        ..Chart::default()
    };
    write(&mut files, "runs_vs_time.svg", &chart.to_svg())?;
    let mut csv =
        String::from("n,smax,incremental_cycles_per_s,full_cycles_per_s,speedup,identical\n");
    for r in trk {
        csv.push_str(&format!(
            "{},{},{:.0},{:.0},{:.2},{}\n",
            r.n,
            r.smax,
            r.incremental,
            r.full,
            r.incremental / r.full,
            r.identical
        ));
    }
    write(&mut files, "incremental_vs_full.csv", &csv)?;
    let incremental_vs_full = csv;
    let chart = Chart {
        title: "Incremental update against full recomputation (1 thread, identical output)".into(),
        xlabel: "pixels N (log scale)".into(),
        ylabel: "cycles per second".into(),
        series: vec![
            Series::new(
                "incremental",
                "red",
                Style::Line,
                trk.iter().map(|r| (r.n as f64, r.incremental)).collect(),
            ),
            Series::new(
                "full recomputation",
                "blue",
                Style::Line,
                trk.iter().map(|r| (r.n as f64, r.full)).collect(),
            ),
        ],
        log_x: true,
        ..Chart::default()
    };
    write(&mut files, "incremental_vs_full.svg", &chart.to_svg())?;
    files.commit().map_err(|(p, e)| GripperError::Io {
        path: p.display().to_string(),
        why: format!("cannot write: {e} (every file of the set was left as it was)"),
    })?;
    Ok(AccuracyCsv {
        runs_vs_error,
        incremental_vs_full,
    })
}
