//! Calibration of the height unit against what the paper reports.
//!
//! The paper does not state the unit. It reports, for TARGET A with `S = S_min..7` and 1000
//! runs: the crossover cycles of the `R_a` curves of `S_min = 5, 4, 3` by the next finer one
//! (375, 888, 1398), identical curves until about cycle 200, and 64 particles per cycle at first.
//! Every one of these is a count of moves, and the number of moves needed to remove a given
//! misfit scales like `1/u`; so the crossovers pin the unit down. For each candidate unit this
//! simulates the four curves with the same seeds and reports the crossovers, the first cycle at
//! which the curves differ, the mean particles per cycle over the first 50 cycles, and the score
//! `Σ ln²(crossover / paper's)` (a missing crossover scores as a factor of 10). The best unit is
//! the one with the lowest score.

use super::crossover::crossover_int;
use super::params::Params;
use super::sim::Incremental;
use super::stats::{simulate, Keep, Progress};
use super::target::TargetKind;
use super::GripperError;

/// The paper's crossovers: `S_min = 5` by 4, 4 by 3, 3 by 2 (TARGET A).
pub const PAPER_CROSSOVERS: [usize; 3] = [375, 888, 1398];

/// The calibration result for one unit.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct UnitResult {
    /// The height unit.
    pub unit: f64,
    /// Crossovers 5→4, 4→3, 3→2.
    pub crossovers: [Option<usize>; 3],
    /// First cycle at which the four curves are not all identical.
    pub identical_until: Option<usize>,
    /// Mean particles per cycle over cycles 1..=50 (`S_min = 2`).
    pub initial_particles: f64,
    /// Final `R_a` per `S_min = 2, 3, 4, 5`.
    pub ra_final: [f64; 4],
    /// `Σ ln²(crossover / paper)`.
    pub score: f64,
}

/// The unit of the best (lowest) score, if any.
pub fn best_unit(results: &[UnitResult]) -> Option<f64> {
    results
        .iter()
        .min_by(|x, y| x.score.total_cmp(&y.score))
        .map(|r| r.unit)
}

/// The score of a set of crossovers against the paper's.
pub fn score(c: &[Option<usize>; 3]) -> f64 {
    c.iter()
        .zip(PAPER_CROSSOVERS)
        .map(|(x, p)| match x {
            Some(x) => ((*x as f64) / p as f64).ln().powi(2),
            None => 10f64.ln().powi(2),
        })
        .sum()
}

/// Simulates TARGET A for `S_min = 2..=5` at one unit; returns the result and the four
/// statistics (index 0 is `S_min = 2`).
pub fn evaluate(
    unit: f64,
    cycles: usize,
    runs: usize,
    seed: u64,
    threads: usize,
    progress: Option<&Progress>,
) -> Result<(UnitResult, Vec<super::Stats>), GripperError> {
    let mut all = Vec::new();
    for smin in 2..=5 {
        let p = Params {
            unit,
            cycles,
            ..Params::paper(TargetKind::A, smin)
        };
        let m = p.model()?;
        all.push(simulate::<Incremental>(
            &m,
            seed,
            runs,
            threads,
            Keep::default(),
            progress,
        ));
    }
    let cross = [
        crossover_int(&all[3].ra_sum, &all[2].ra_sum),
        crossover_int(&all[2].ra_sum, &all[1].ra_sum),
        crossover_int(&all[1].ra_sum, &all[0].ra_sum),
    ];
    let identical_until =
        (0..=cycles).find(|&t| (1..4).any(|k| all[k].ra_sum[t] != all[0].ra_sum[t]));
    let upto = 50.min(cycles);
    let initial_particles = (1..=upto).map(|t| all[0].particles_mean(t)).sum::<f64>() / upto as f64;
    let ra_final = [0, 1, 2, 3].map(|k| all[k].ra_mean(cycles));
    Ok((
        UnitResult {
            unit,
            crossovers: cross,
            identical_until,
            initial_particles,
            ra_final,
            score: score(&cross),
        },
        all,
    ))
}
