//! The panels of the paper's Fig. 4, as CSV (the data) and SVG (a chart of it).
//!
//! | panel | file | what | the paper |
//! |---|---|---|---|
//! | A | `fig4a` | TARGET A | one spatial frequency |
//! | B | `fig4b` | TARGET B | two frequencies, same `R_a` as A |
//! | C | `fig4c` | gripper snapshots, TARGET B, one run, `S = 2..7` | the gripper approaches TARGET B |
//! | D | `fig4d` | mean `R_a`, TARGET A, `S_min = 2, 3, 4, 5` (red, green, blue, cyan) | crossovers 375, 888, 1398; identical until ~200 |
//! | D (B) | `fig4d_b` | the same for TARGET B | (not in the paper) |
//! | E | `fig4e` | states and transitions of the block model per scale (exact, log10; the CSV has `S = 0..9`, the chart the paper's `S = 2..7` and a second panel with their ratio) | ~10^75 / 10^77 at S = 3, ~10^3 / 10^4 at S = 7 |
//! | F | `fig4f` | mean `R_a`, TARGET A (red) and B (blue), `S_min = 2` | A decreases faster |
//! | G | `fig4g` | particles moved, averaged over cycles `t−9..t`, A and B, mean over runs and run 0 | 64 until ~100, drop near 200, oscillation for B |
//!
//! Panel E counts arrangements of `B = M = N/2^S` blocks over `M` areas (`C(2M−1, M−1)`) and
//! one-block moves between adjacent areas (`2(M−1)·C(2M−2, M−1)`), as exact integers, with the
//! closed forms of [`crate::count::closed`] (the counts `catcheck count` prints, tested there
//! against enumeration; docs/semantics.md section 4).

use super::crossover::crossover_int;
use super::params::{Model, Params};
use super::sim::{Incremental, Sim};
use super::stats::{simulate_within, Keep, Progress, Stats, Tracker, CLOCK_EVERY_CYCLES, MAX_RUNS};
use super::target::TargetKind;
use super::GripperError;
use crate::budget::Budget;
use crate::chart::{side_by_side, Chart, Series, Style};
use crate::count::closed;
use crate::count::exact::log10_natural;
use crate::output::FileSet;
use std::path::Path;

/// The configuration of `catcheck gripper fig4`.
#[derive(Debug, Clone, PartialEq)]
pub struct Fig4Config {
    /// Height unit.
    pub unit: f64,
    /// Cycles per run.
    pub cycles: usize,
    /// Runs per curve.
    pub runs: usize,
    /// Seed.
    pub seed: u64,
    /// Threads.
    pub threads: usize,
}

/// What `fig4` produced.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct Fig4Summary {
    /// Files written (names within the directory).
    pub files: Vec<String>,
    /// Crossovers 5→4, 4→3, 3→2 for TARGET A.
    pub crossovers_a: [Option<usize>; 3],
    /// The same for TARGET B.
    pub crossovers_b: [Option<usize>; 3],
    /// First cycle at which the TARGET A curves of panel D differ.
    pub identical_until_a: Option<usize>,
    /// Mean `R_a` at the flat start and at the last cycle, A and B (`S_min = 2`).
    pub ra_a: (f64, f64),
    /// The same for B.
    pub ra_b: (f64, f64),
    /// Seconds spent simulating panels D and F.
    pub seconds: f64,
    /// Cycles simulated for panels D and F.
    pub cycles_simulated: u64,
}

/// Writes one file of the figure through `files` (under its temporary name until the whole
/// figure is committed): when a write fails (a full disk) the files this run already wrote are
/// removed too and the folder is as it was ([`crate::output::FileSet`]).
fn write(files: &mut FileSet, name: &str, text: &str) -> Result<(), GripperError> {
    files
        .write(name, text.as_bytes())
        .map_err(|(p, e)| GripperError::Io {
            path: p.display().to_string(),
            why: format!("cannot write: {e} (the files written before it were removed)"),
        })
}

fn profile_panel(
    name: &str,
    title: &str,
    target: &TargetKind,
    files: &mut FileSet,
) -> Result<(), GripperError> {
    let v = target.profile(1024, 8);
    let mut csv = String::from("x,target\n");
    for (x, t) in v.iter().enumerate() {
        csv.push_str(&format!("{x},{t:.8}\n"));
    }
    write(files, &format!("{name}.csv"), &csv)?;
    let chart = Chart {
        title: title.into(),
        xlabel: "pixel x".into(),
        ylabel: "TARGET(x)".into(),
        series: vec![Series::new(
            target.name(),
            "black",
            Style::Line,
            v.iter().enumerate().map(|(x, &t)| (x as f64, t)).collect(),
        )],
        ..Chart::default()
    };
    write(files, &format!("{name}.svg"), &chart.to_svg())
}

fn ra_series(st: &Stats, name: &str, color: &str) -> Series {
    Series::new(
        name,
        color,
        Style::Line,
        (0..=st.cycles).map(|t| (t as f64, st.ra_mean(t))).collect(),
    )
}

fn window10(st: &[f64]) -> Vec<f64> {
    (0..st.len())
        .map(|t| {
            let lo = t.saturating_sub(9).max(1);
            if t == 0 {
                0.0
            } else {
                st[lo..=t].iter().sum::<f64>() / (t + 1 - lo) as f64
            }
        })
        .collect()
}

/// The scales of Fig. 4E's chart: those the paper's runs use (`S_min = 2` to `S_max = 7`),
/// which include the two it quotes (`S = 3` and `S = 7`). The CSV has every scale `0..=9`.
pub const PANEL_E_SCALES: std::ops::RangeInclusive<u32> = 2..=7;

/// A row of Fig. 4E: `(scale, areas, log10 states, log10 transitions)`.
pub type PanelERow = (u32, usize, f64, f64);

/// The chart of Fig. 4E from its rows ([`PanelERow`]): two
/// panels side by side. Left, `log10` of the states (red, solid line, circles) and of the
/// transitions (blue, dashed line, squares) at the scales [`PANEL_E_SCALES`]; right, how far
/// apart the two are, `log10(transitions / states)`, against `log10 M` (grey, dashed): about one
/// more decade of transitions per decade of areas, the gap the left panel can only hint at on an
/// axis of 150 decades.
pub(crate) fn panel_e_svg(rows: &[PanelERow]) -> String {
    let shown: Vec<_> = rows
        .iter()
        .filter(|r| PANEL_E_SCALES.contains(&r.0))
        .collect();
    let pts = |f: &dyn Fn(&PanelERow) -> f64| -> Vec<(f64, f64)> {
        shown.iter().map(|r| (r.0 as f64, f(r))).collect()
    };
    let counts = Chart {
        title: "Fig. 4E: block model, N = 1024, B = M blocks (exact)".into(),
        xlabel: "scale S (areas M = 1024 / 2^S)".into(),
        ylabel: "log10 count".into(),
        series: vec![
            Series::new("states", "#d62728", Style::LineCircles, pts(&|r| r.2)),
            Series::new(
                "transitions",
                "#1f5fb4",
                Style::DashedSquares,
                pts(&|r| r.3),
            ),
        ],
        // the two scales the paper quotes (about 10^75 / 10^77 at S = 3, 10^3 / 10^4 at S = 7)
        labels: shown
            .iter()
            .filter(|r| r.0 == 3 || r.0 == 7)
            .map(|r| {
                let y = if r.0 == 3 { r.3 + 8.0 } else { r.3 + 45.0 };
                (
                    r.0 as f64,
                    y,
                    format!(
                        "S = {}: 10^{:.2} states, 10^{:.2} transitions",
                        r.0, r.2, r.3
                    ),
                )
            })
            .collect(),
        ..Chart::default()
    };
    let gap = Chart {
        title: "Fig. 4E: transitions per state".into(),
        xlabel: "scale S".into(),
        ylabel: "log10 (transitions / states)".into(),
        series: vec![
            Series::new(
                "transitions / states",
                "#1f5fb4",
                Style::LinePoints,
                pts(&|r| r.3 - r.2),
            ),
            Series::new(
                "areas M",
                "#777",
                Style::Dashed,
                pts(&|r| (r.1 as f64).log10()),
            ),
        ],
        ..Chart::default()
    };
    side_by_side(&[counts, gap])
}

/// The models of the figure, every parameter of a [`Fig4Config`] checked
/// ([`Fig4Config::check`]): for TARGET A then B, `S_min = 2, 3, 4, 5`.
#[derive(Debug, Clone)]
pub struct Fig4Models {
    curves: [[Model; 4]; 2],
}

impl Fig4Config {
    /// Checks every parameter (the runs, the height unit, the cycles, through [`Params::model`]
    /// for each of the eight curves) and builds the models: [`write_fig4_within`] computes and
    /// writes nothing before this has passed.
    pub fn check(&self) -> Result<Fig4Models, GripperError> {
        if self.runs == 0 || self.runs > MAX_RUNS {
            return Err(GripperError::BadParameter {
                name: "--runs",
                why: format!("between 1 and {MAX_RUNS} runs, got {}", self.runs),
            });
        }
        let four = |target: TargetKind| -> Result<[Model; 4], GripperError> {
            Ok([
                params(self, target.clone(), 2).model()?,
                params(self, target.clone(), 3).model()?,
                params(self, target.clone(), 4).model()?,
                params(self, target, 5).model()?,
            ])
        };
        Ok(Fig4Models {
            curves: [four(TargetKind::A)?, four(TargetKind::B)?],
        })
    }
}

/// Writes every panel into `dir` (created if missing): [`write_fig4_within`] without a limit.
pub fn write_fig4(
    dir: &Path,
    cfg: &Fig4Config,
    progress: Option<&Progress>,
) -> Result<Fig4Summary, GripperError> {
    write_fig4_within(dir, cfg, progress, &Budget::unlimited())
}

/// Writes every panel into `dir` (created if missing), within `budget`: every parameter is
/// checked first ([`Fig4Config::check`]), the simulations read the budget's clock
/// ([`simulate_within`]), and the files are one set ([`FileSet`]), committed when the whole
/// figure is written: on any error (a bad parameter, a file that cannot be written, the budget
/// run out: [`GripperError::Undecided`]) the folder's files are as they were.
pub fn write_fig4_within(
    dir: &Path,
    cfg: &Fig4Config,
    progress: Option<&Progress>,
    budget: &Budget,
) -> Result<Fig4Summary, GripperError> {
    let models = cfg.check()?;
    let mut files = FileSet::create_in(dir).map_err(|e| GripperError::Io {
        path: dir.display().to_string(),
        why: format!("cannot create the directory: {e}"),
    })?;
    profile_panel(
        "fig4a",
        "Fig. 4A: TARGET A = sin(2πx/N·8)",
        &TargetKind::A,
        &mut files,
    )?;
    profile_panel(
        "fig4b",
        "Fig. 4B: TARGET B = 0.8·(sin(2πx/N·4) + sin(2πx/N·8))",
        &TargetKind::B,
        &mut files,
    )?;

    // Panels D and F: 2 targets x 4 S_min.
    let start = std::time::Instant::now();
    let curves = simulate_curves(cfg, &models, progress, budget)?;
    let seconds = start.elapsed().as_secs_f64();
    let cycles_simulated = 8u64
        .saturating_mul(cfg.runs as u64)
        .saturating_mul(cfg.cycles as u64);
    let cross = [
        panel_d(&mut files, cfg, 0, &curves[0])?,
        panel_d(&mut files, cfg, 1, &curves[1])?,
    ];
    let identical_until_a = (0..=cfg.cycles)
        .find(|&t| (1..4).any(|k| curves[0][k].ra_sum[t] != curves[0][0].ra_sum[t]));
    let (a2, b2) = (&curves[0][0], &curves[1][0]);
    panel_f(&mut files, cfg, a2, b2)?;
    panel_g(&mut files, cfg, &models, a2, b2, budget)?;
    panel_c(&mut files, cfg, &models, budget)?;
    panel_e(&mut files)?;

    let names = files.names();
    files.commit().map_err(|(p, e)| GripperError::Io {
        path: p.display().to_string(),
        why: format!("cannot write: {e} (every file of the figure was left as it was)"),
    })?;
    Ok(Fig4Summary {
        files: names,
        crossovers_a: cross[0],
        crossovers_b: cross[1],
        identical_until_a,
        ra_a: (a2.ra_mean(0), a2.ra_mean(cfg.cycles)),
        ra_b: (b2.ra_mean(0), b2.ra_mean(cfg.cycles)),
        seconds,
        cycles_simulated,
    })
}

/// The paper's parameters for `target` and `smin`, with the height unit and the cycles of
/// `cfg`.
fn params(cfg: &Fig4Config, target: TargetKind, smin: u32) -> Params {
    Params {
        unit: cfg.unit,
        cycles: cfg.cycles,
        ..Params::paper(target, smin)
    }
}

/// The simulations behind panels D, F and G: for TARGET A then B, the statistics of
/// `cfg.runs` runs for `S_min = 2, 3, 4, 5`, within `budget`.
fn simulate_curves(
    cfg: &Fig4Config,
    models: &Fig4Models,
    progress: Option<&Progress>,
    budget: &Budget,
) -> Result<Vec<Vec<Stats>>, GripperError> {
    let mut curves: Vec<Vec<Stats>> = Vec::new();
    for four in &models.curves {
        let mut v = Vec::new();
        for m in four {
            v.push(simulate_within(
                Tracker::Incremental,
                m,
                cfg.seed,
                cfg.runs,
                cfg.threads,
                Keep::default(),
                progress,
                budget,
            )?);
        }
        curves.push(v);
    }
    Ok(curves)
}

/// Run 0 of `m` for `cycles` cycles within `budget` (its clock read every
/// [`CLOCK_EVERY_CYCLES`] cycles), `each` called with the simulator after every cycle.
fn run0_within(
    m: &Model,
    seed: u64,
    cycles: usize,
    what: &str,
    budget: &Budget,
    mut each: impl FnMut(usize, &mut Sim<Incremental>),
) -> Result<(), GripperError> {
    let mut sim: Sim<Incremental> = Sim::new(m, seed, 0);
    for t in 1..=cycles {
        if t.is_multiple_of(CLOCK_EVERY_CYCLES) && budget.expired() {
            return Err(GripperError::Undecided {
                why: budget.name_limit(&format!(
                    "{what} stopped at cycle {t} of {cycles} of its run"
                )),
            });
        }
        each(t, &mut sim);
    }
    Ok(())
}

/// Panel D for target `ti` (0: A, `fig4d`; 1: B, `fig4d_b`) from its four curves `v`
/// (`S_min = 2..5`): the CSV and the chart; returns the crossovers 5→4, 4→3, 3→2.
fn panel_d(
    files: &mut FileSet,
    cfg: &Fig4Config,
    ti: usize,
    v: &[Stats],
) -> Result<[Option<usize>; 3], GripperError> {
    let colors = ["red", "green", "blue", "cyan"];
    let tname = ["A", "B"][ti];
    let cross = [
        crossover_int(&v[3].ra_sum, &v[2].ra_sum),
        crossover_int(&v[2].ra_sum, &v[1].ra_sum),
        crossover_int(&v[1].ra_sum, &v[0].ra_sum),
    ];
    let mut csv = String::from("cycle");
    for smin in 2..=5 {
        csv.push_str(&format!(",ra_smin{smin},sem_smin{smin}"));
    }
    csv.push('\n');
    for t in 0..=cfg.cycles {
        csv.push_str(&t.to_string());
        for st in v {
            csv.push_str(&format!(",{:.8},{:.8}", st.ra_mean(t), st.ra_sem(t)));
        }
        csv.push('\n');
    }
    let name = if ti == 0 { "fig4d" } else { "fig4d_b" };
    write(files, &format!("{name}.csv"), &csv)?;
    let labels = ["5→4", "4→3", "3→2"];
    let chart = Chart {
        title: format!(
            "Fig. 4{}: R_a, TARGET {tname}, S_max = 7, {} runs",
            if ti == 0 { "D" } else { "D (B)" },
            cfg.runs
        ),
        xlabel: "cycle".into(),
        ylabel: "R_a".into(),
        series: (0..4)
            .map(|k| ra_series(&v[k], &format!("S_min = {}", k + 2), colors[k]))
            .collect(),
        markers: cross
            .iter()
            .zip(labels)
            .filter_map(|(c, l)| c.map(|c| (c as f64, format!("{l} at {c}"))))
            .collect(),
        ..Chart::default()
    };
    write(files, &format!("{name}.svg"), &chart.to_svg())?;
    Ok(cross)
}

/// Panel F: mean `R_a` for TARGET A (`a2`) and B (`b2`), `S_min = 2`.
fn panel_f(
    files: &mut FileSet,
    cfg: &Fig4Config,
    a2: &Stats,
    b2: &Stats,
) -> Result<(), GripperError> {
    let mut csv = String::from("cycle,ra_a,sem_a,ra_b,sem_b\n");
    for t in 0..=cfg.cycles {
        csv.push_str(&format!(
            "{t},{:.8},{:.8},{:.8},{:.8}\n",
            a2.ra_mean(t),
            a2.ra_sem(t),
            b2.ra_mean(t),
            b2.ra_sem(t)
        ));
    }
    write(files, "fig4f.csv", &csv)?;
    let chart = Chart {
        title: format!("Fig. 4F: R_a, TARGET A and B, S_min = 2, {} runs", cfg.runs),
        xlabel: "cycle".into(),
        ylabel: "R_a".into(),
        series: vec![
            ra_series(a2, "TARGET A", "red"),
            ra_series(b2, "TARGET B", "blue"),
        ],
        ..Chart::default()
    };
    write(files, "fig4f.svg", &chart.to_svg())
}

/// Panel G: particles, window t-9..t; mean over runs (of `a2`, `b2`) and run 0 (simulated
/// again here).
fn panel_g(
    files: &mut FileSet,
    cfg: &Fig4Config,
    models: &Fig4Models,
    a2: &Stats,
    b2: &Stats,
    budget: &Budget,
) -> Result<(), GripperError> {
    let run0 = |ti: usize| -> Result<Vec<f64>, GripperError> {
        let mut v = vec![0.0];
        let what = ["panel G, TARGET A", "panel G, TARGET B"][ti];
        run0_within(
            &models.curves[ti][0],
            cfg.seed,
            cfg.cycles,
            what,
            budget,
            |_, sim| v.push(sim.step().particles as f64),
        )?;
        Ok(window10(&v))
    };
    let mean_a = window10(
        &(0..=cfg.cycles)
            .map(|t| a2.particles_mean(t))
            .collect::<Vec<_>>(),
    );
    let mean_b = window10(
        &(0..=cfg.cycles)
            .map(|t| b2.particles_mean(t))
            .collect::<Vec<_>>(),
    );
    let (r0a, r0b) = (run0(0)?, run0(1)?);
    let mut csv = String::from("cycle,a_mean,b_mean,a_run0,b_run0\n");
    for t in 0..=cfg.cycles {
        csv.push_str(&format!(
            "{t},{:.4},{:.4},{:.1},{:.1}\n",
            mean_a[t], mean_b[t], r0a[t], r0b[t]
        ));
    }
    write(files, "fig4g.csv", &csv)?;
    let pts = |v: &[f64]| {
        v.iter()
            .enumerate()
            .skip(1)
            .map(|(t, &y)| (t as f64, y))
            .collect()
    };
    let chart = Chart {
        title: "Fig. 4G: particles moved, mean of cycles t-9..t".into(),
        xlabel: "cycle".into(),
        ylabel: "particles".into(),
        series: vec![
            Series::new("A, mean of runs", "red", Style::Line, pts(&mean_a)),
            Series::new("B, mean of runs", "blue", Style::Line, pts(&mean_b)),
            Series::new("A, run 0", "#f4a", Style::Dashed, pts(&r0a)),
            Series::new("B, run 0", "#4af", Style::Dashed, pts(&r0b)),
        ],
        ..Chart::default()
    };
    write(files, "fig4g.svg", &chart.to_svg())
}

/// Panel C: snapshots of one run (run 0), TARGET B, at cycles 0, 50, ..., 3000 (those within
/// `cfg.cycles`).
fn panel_c(
    files: &mut FileSet,
    cfg: &Fig4Config,
    models: &Fig4Models,
    budget: &Budget,
) -> Result<(), GripperError> {
    let m = &models.curves[1][0];
    let snaps: Vec<usize> = [0usize, 50, 100, 200, 500, 1000, 3000]
        .into_iter()
        .filter(|&c| c <= cfg.cycles)
        .collect();
    let last = snaps.last().copied().unwrap_or(0);
    let shot = |sim: &Sim<Incremental>| -> Vec<f64> {
        sim.heights().iter().map(|&g| g as f64 * cfg.unit).collect()
    };
    let mut shots: Vec<Vec<f64>> = vec![shot(&Sim::new(m, cfg.seed, 0))];
    run0_within(m, cfg.seed, last, "panel C", budget, |t, sim| {
        sim.step();
        if snaps.contains(&t) {
            shots.push(shot(sim));
        }
    })?;
    let mut csv = String::from("x,target");
    for c in &snaps {
        csv.push_str(&format!(",gripper_t{c}"));
    }
    csv.push('\n');
    for x in 0..m.n {
        csv.push_str(&format!("{x},{:.8}", m.target_real[x]));
        for s in &shots {
            csv.push_str(&format!(",{:.6}", s[x]));
        }
        csv.push('\n');
    }
    write(files, "fig4c.csv", &csv)?;
    let palette = ["#999", "#c8a", "#a6c", "#46c", "#2a8", "#c60", "#d00"];
    let mut series = vec![Series::new(
        "TARGET B",
        "black",
        Style::Dashed,
        m.target_real
            .iter()
            .enumerate()
            .map(|(x, &v)| (x as f64, v))
            .collect(),
    )];
    for (k, c) in snaps.iter().enumerate() {
        series.push(Series::new(
            &format!("cycle {c}"),
            palette[k % palette.len()],
            Style::Line,
            shots[k]
                .iter()
                .enumerate()
                .map(|(x, &v)| (x as f64, v))
                .collect(),
        ));
    }
    let chart = Chart {
        title: "Fig. 4C: GRIPPER(x) from the flat start, TARGET B, run 0".into(),
        xlabel: "pixel x".into(),
        ylabel: "height".into(),
        series,
        ..Chart::default()
    };
    write(files, "fig4c.svg", &chart.to_svg())
}

/// Panel E: the exact numbers of states and transitions of the block model for `S = 0..9`.
fn panel_e(files: &mut FileSet) -> Result<(), GripperError> {
    let mut csv = String::from("scale,areas,states,transitions,log10_states,log10_transitions\n");
    let mut rows = Vec::new();
    for s in 0..=9u32 {
        let m = 1024usize >> s;
        let (st, tr) = (
            closed::states(m as u64, m as u64),
            closed::transitions(m as u64, m as u64),
        );
        let (ls, lt) = (log10_natural(&st), log10_natural(&tr));
        csv.push_str(&format!("{s},{m},{st},{tr},{ls:.3},{lt:.3}\n"));
        rows.push((s, m, ls, lt));
    }
    write(files, "fig4e.csv", &csv)?;
    write(files, "fig4e.svg", &panel_e_svg(&rows))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn panel_e_counts_have_the_papers_magnitudes() {
        // S = 7 (8 areas) and S = 3 (128 areas) of N = 1024
        assert_eq!(closed::states(8, 8).to_string(), "6435");
        assert_eq!(closed::transitions(8, 8).to_string(), "48048");
        assert_eq!(log10_natural(&closed::states(128, 128)).floor(), 75.0);
        assert_eq!(log10_natural(&closed::transitions(128, 128)).floor(), 77.0);
    }
}
