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
//! the one with the lowest score, when the scores tell (see [`decide`]): never when no candidate
//! found any crossover (every score is then the same penalty), nor when the two lowest scores
//! are equal within their statistical error, nor from single runs (which have none to compare).
//!
//! **Statistical error of a score.** A crossover `c` of two mean curves is uncertain over the
//! cycles around it where the curves are within two standard errors of each other
//! (`|mean_fine - mean_coarse| ≤ 2·√(sem_fine² + sem_coarse²)`); `δc` is the larger distance from
//! `c` to the ends of that window, at least one cycle (the resolution). The score's error is
//! the first-order `Σ 2 |ln(c / paper)| · δc / c` over the crossovers found.

use super::crossover::crossover_int;
use super::params::Params;
use super::stats::{simulate_within, Keep, Progress, Tracker};
use super::target::TargetKind;
use super::GripperError;
use crate::budget::Budget;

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
    /// The score's statistical error (module doc); 0 when no crossover was found.
    pub score_error: f64,
}

/// The unit of the best (lowest) score, if any, whether or not the scores tell it apart (see
/// [`decide`] for the answer the command gives).
pub fn best_unit(results: &[UnitResult]) -> Option<f64> {
    results
        .iter()
        .min_by(|x, y| x.score.total_cmp(&y.score))
        .map(|r| r.unit)
}

/// What a calibration concludes.
#[derive(Debug, Clone, PartialEq)]
pub enum Decision {
    /// This unit scores best, by more than the statistical error.
    Best(f64),
    /// The scores do not tell: why.
    Undecided(String),
}

/// The calibration's answer from the results of `runs` runs of `cycles` cycles each.
pub fn decide(results: &[UnitResult], runs: usize, cycles: usize) -> Decision {
    let mut order: Vec<&UnitResult> = results.iter().collect();
    order.sort_by(|x, y| x.score.total_cmp(&y.score));
    let Some(best) = order.first() else {
        return Decision::Undecided("no candidate unit was given".into());
    };
    if results
        .iter()
        .all(|r| r.crossovers.iter().all(Option::is_none))
    {
        return Decision::Undecided(format!(
            "no candidate unit found any crossover within --cycles {cycles} (the paper's are at \
             cycles {}, {} and {}), so every score is the same penalty of three missing \
             crossovers; raise --cycles above {}",
            PAPER_CROSSOVERS[0], PAPER_CROSSOVERS[1], PAPER_CROSSOVERS[2], PAPER_CROSSOVERS[2]
        ));
    }
    let Some(second) = order.get(1) else {
        return Decision::Best(best.unit);
    };
    if runs < 2 {
        return Decision::Undecided(format!(
            "with --runs {runs} the scores have no statistical error to compare them by (the \
             lowest: unit {} scores {:.4}, unit {} {:.4}); use --runs 2 or more",
            best.unit, best.score, second.unit, second.score
        ));
    }
    let gap = second.score - best.score;
    let err = best.score_error + second.score_error;
    // A NaN error (an overflowed standard error) ties too.
    if gap.partial_cmp(&err) != Some(std::cmp::Ordering::Greater) {
        return Decision::Undecided(format!(
            "the two lowest scores tie within their statistical error: unit {} scores {:.4} ± \
             {:.4}, unit {} {:.4} ± {:.4}; use more --runs or --cycles",
            best.unit, best.score, best.score_error, second.unit, second.score, second.score_error
        ));
    }
    Decision::Best(best.unit)
}

/// The statistical error of a crossover `c` of `coarse` by `fine` (module doc), in cycles.
fn crossover_error(coarse: &super::Stats, fine: &super::Stats, c: usize) -> f64 {
    let len = coarse.ra_sum.len().min(fine.ra_sum.len());
    let close = |t: usize| {
        let d = (fine.ra_mean(t) - coarse.ra_mean(t)).abs();
        let sem = fine.ra_sem(t).hypot(coarse.ra_sem(t));
        // An unknown (NaN) error counts as close: the crossover is then as uncertain as can be.
        d.partial_cmp(&(2.0 * sem)) != Some(std::cmp::Ordering::Greater)
    };
    let mut lo = c.min(len.saturating_sub(1));
    while lo > 0 && close(lo - 1) {
        lo -= 1;
    }
    let mut hi = c;
    while hi + 1 < len && close(hi + 1) {
        hi += 1;
    }
    ((c - lo).max(hi - c) as f64).max(1.0)
}

/// The statistical error of [`score`] given each crossover's error in cycles.
pub fn score_error(c: &[Option<usize>; 3], errors: &[f64; 3]) -> f64 {
    c.iter()
        .zip(PAPER_CROSSOVERS)
        .zip(errors)
        .map(|((x, p), e)| match x {
            Some(x) if *x > 0 => 2.0 * ((*x as f64) / p as f64).ln().abs() * e / *x as f64,
            Some(_) => f64::INFINITY,
            None => 0.0,
        })
        .sum()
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
/// statistics (index 0 is `S_min = 2`). [`evaluate_within`] without a limit.
pub fn evaluate(
    unit: f64,
    cycles: usize,
    runs: usize,
    seed: u64,
    threads: usize,
    progress: Option<&Progress>,
) -> Result<(UnitResult, Vec<super::Stats>), GripperError> {
    evaluate_within(
        unit,
        cycles,
        runs,
        seed,
        threads,
        progress,
        &Budget::unlimited(),
    )
}

/// [`evaluate`] within `budget`: the four models are checked before any is simulated, and the
/// simulations read the budget's clock ([`super::simulate_within`]; out of budget:
/// [`GripperError::Undecided`]).
pub fn evaluate_within(
    unit: f64,
    cycles: usize,
    runs: usize,
    seed: u64,
    threads: usize,
    progress: Option<&Progress>,
    budget: &Budget,
) -> Result<(UnitResult, Vec<super::Stats>), GripperError> {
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
    let mut all = Vec::new();
    for m in &models {
        all.push(simulate_within(
            Tracker::Incremental,
            m,
            seed,
            runs,
            threads,
            Keep::default(),
            progress,
            budget,
        )?);
    }
    let cross = [
        crossover_int(&all[3].ra_sum, &all[2].ra_sum),
        crossover_int(&all[2].ra_sum, &all[1].ra_sum),
        crossover_int(&all[1].ra_sum, &all[0].ra_sum),
    ];
    let pairs = [(3, 2), (2, 1), (1, 0)];
    let errors = [0, 1, 2].map(|i| {
        cross[i].map_or(0.0, |c| {
            crossover_error(&all[pairs[i].0], &all[pairs[i].1], c)
        })
    });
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
            score_error: score_error(&cross, &errors),
        },
        all,
    ))
}
