//! `catcheck gripper ...`: flag handling and output; the work is in `catcheck::gripper`.

use super::args::{
    GripperAccuracyArgs, GripperArgs, GripperCalibrateArgs, GripperCommand, GripperFig4Args,
    GripperMobArgs, GripperModelArgs, GripperRunArgs, GripperSimulateArgs, TargetArg,
    TargetStateArg,
};
use super::load::Undecided;
use super::CliError;
use catcheck::budget::Budget;
use catcheck::gripper::{
    parse_profile, simulate_within, GripperError, Keep, Model, Params, Progress, TargetKind,
    Tracker, MAX_RUNS,
};
use catcheck::progress::Bar;
use std::path::Path;

/// A progress bar of `catcheck gripper CMD` counting runs, and the library's run count that
/// moves it (hidden with `--json` or when standard error is not a terminal).
fn runs_bar(cmd: &str, stage: &str, total: u64, json: bool) -> (Bar, Progress) {
    let bar = Bar::new(
        &format!("catcheck gripper {cmd}"),
        stage,
        total,
        "runs",
        json,
    );
    let count = Progress::reporting(stage, total, bar.position_setter());
    (bar, count)
}

/// Runs `catcheck gripper`.
pub fn run(a: GripperArgs) -> Result<i32, CliError> {
    match a.command {
        GripperCommand::Simulate(s) => run_simulate(s),
        GripperCommand::Fig4(f) => run_fig4(f),
        GripperCommand::Calibrate(c) => run_calibrate(c),
        GripperCommand::Accuracy(x) => run_accuracy(x),
        GripperCommand::Mob(m) => run_mob(m),
    }
}

/// The target of the model: A, B, or the profile of the target file, read within `budget`.
pub(super) fn target_kind(
    target: TargetArg,
    file: &Option<std::path::PathBuf>,
    n: usize,
    budget: &catcheck::budget::Budget,
) -> Result<TargetKind, CliError> {
    match file {
        Some(path) => {
            let shown = catcheck::theory::input_name(path);
            let text = catcheck::theory::read_text_within(path, budget).map_err(|e| {
                CliError(format!(
                    "{shown}: cannot read the target file: {}",
                    e.message
                ))
            })?;
            Ok(TargetKind::Profile(parse_profile(&text, &shown, n)?))
        }
        None => Ok(match target {
            TargetArg::A => TargetKind::A,
            TargetArg::B => TargetKind::B,
        }),
    }
}

/// The parameters of the model flags, a target file read within `budget`.
pub(super) fn params(m: &GripperModelArgs, budget: &Budget) -> Result<Params, CliError> {
    // The pixel count is checked before a target file is read against it.
    if m.n < 4 || !m.n.is_power_of_two() || m.n > catcheck::gripper::MAX_N {
        return Err(CliError(format!(
            "--n {}: the pixel count must be a power of two between 4 and {}",
            m.n,
            catcheck::gripper::MAX_N
        )));
    }
    Ok(Params {
        n: m.n,
        target: target_kind(m.target, &m.target_file, m.n, budget)?,
        waves: m.waves,
        smin: m.smin,
        smax: m.smax,
        unit: m.unit,
        cycles: m.cycles,
    })
}

pub(super) fn check_runs(r: &GripperRunArgs) -> Result<usize, CliError> {
    if r.runs == 0 {
        return Err(CliError("--runs 0: at least one run is needed".into()));
    }
    if r.runs > MAX_RUNS {
        return Err(CliError(format!(
            "--runs {}: at most {MAX_RUNS} runs",
            r.runs
        )));
    }
    if r.threads > MAX_THREADS {
        return Err(CliError(format!(
            "--threads {}: at most {MAX_THREADS}",
            r.threads
        )));
    }
    Ok(threads(r.threads))
}

/// The most worker threads accepted.
const MAX_THREADS: usize = 1024;

pub(super) fn threads(t: usize) -> usize {
    if t == 0 {
        std::thread::available_parallelism().map_or(1, |n| n.get())
    } else {
        t
    }
}

/// The answer of `command` when `e` is the budget running out ([`GripperError::Undecided`]):
/// undecided, exit status 3 (with `--json` one document `{"undecided": true, "reason",
/// "phase": "simulation"}`); any other error is the command's error.
fn undecided_or(command: &str, json: bool, e: GripperError) -> Result<i32, CliError> {
    match e {
        GripperError::Undecided { why } => Undecided::new(command, why)
            .fields(serde_json::json!({"phase": "simulation"}))
            .exit(json),
        e => Err(e.into()),
    }
}

fn write_file(path: &Path, text: &str) -> Result<(), CliError> {
    super::write_output(path, text.as_bytes(), |e| {
        CliError(format!("{}: cannot write: {e}", path.display()))
    })
}

fn run_simulate(a: GripperSimulateArgs) -> Result<i32, CliError> {
    // The clock starts before the parameters are checked and the target is read.
    let budget = a.time.budget()?;
    let p = params(&a.model, &budget)?;
    let threads = check_runs(&a.run)?;
    let model: Model = p.model()?;
    let keep = Keep {
        scales: a.scales,
        per_run: false,
    };
    let (bar, progress) = runs_bar("simulate", "simulating", a.run.runs as u64, a.json);
    let start = std::time::Instant::now();
    let tracker = if a.reference {
        Tracker::Full
    } else {
        Tracker::Incremental
    };
    let stats = simulate_within(
        tracker,
        &model,
        a.run.seed,
        a.run.runs,
        threads,
        keep,
        Some(&progress),
        &budget,
    );
    bar.finish();
    let stats = match stats {
        Ok(s) => s,
        Err(e) => return undecided_or("gripper simulate", a.json, e),
    };
    let secs = start.elapsed().as_secs_f64();
    let csv = stats.csv(a.scales);
    match &a.out {
        Some(path) => write_file(path, &csv)?,
        None if !a.json => out!("{csv}")?,
        None => {}
    }
    if a.json {
        let c = model.cycles;
        let summary = serde_json::json!({
            "n": model.n, "target": p.target.name(), "smin": model.smin, "smax": model.smax,
            "unit": model.unit, "cycles": c, "runs": stats.runs, "seed": a.run.seed,
            "threads": threads, "tracker": tracker.name(),
            "ra_initial": stats.ra_mean(0), "ra_final": stats.ra_mean(c),
            "ra_final_sem": stats.ra_sem(c),
            "seconds": secs,
            "cycles_per_second": stats.runs as f64 * c as f64 / secs,
            "csv": a.out.as_ref().map(|p| p.display().to_string()),
        });
        super::print_json("gripper simulate", &summary)?;
    }
    Ok(super::EXIT_HOLDS)
}

fn run_calibrate(a: GripperCalibrateArgs) -> Result<i32, CliError> {
    use catcheck::gripper::calibrate::{decide, evaluate_within, Decision, PAPER_CROSSOVERS};
    let budget = a.time.budget()?;
    let threads = check_runs(&a.run)?;
    if a.units.is_empty() {
        return Err(CliError("--units: give at least one unit".into()));
    }
    // Each candidate is checked as `--unit` would be, but named as what was given: `--units`.
    let as_units = |u: f64, e: catcheck::gripper::GripperError| match e {
        catcheck::gripper::GripperError::BadParameter {
            name: "--unit",
            why,
        } => CliError(format!("--units: the candidate {u}: {why}")),
        e => e.into(),
    };
    for &u in &a.units {
        let p = Params {
            unit: u,
            cycles: a.cycles,
            ..Params::paper(catcheck::gripper::TargetKind::A, 2)
        };
        p.model().map_err(|e| as_units(u, e))?;
    }
    let (bar, progress) = runs_bar(
        "calibrate",
        &format!("{} units x 4 curves", a.units.len()),
        (a.units.len() as u64)
            .saturating_mul(4)
            .saturating_mul(a.run.runs as u64),
        a.json,
    );
    let results = a
        .units
        .iter()
        .map(|&u| {
            evaluate_within(
                u,
                a.cycles,
                a.run.runs,
                a.run.seed,
                threads,
                Some(&progress),
                &budget,
            )
        })
        .collect::<Result<Vec<_>, _>>();
    bar.finish();
    let results = match results {
        Ok(r) => r,
        Err(e) => return undecided_or("gripper calibrate", a.json, e),
    };
    let results: Vec<_> = results.into_iter().map(|(r, _)| r).collect();
    // A best unit only when the scores tell one (never from no crossover, or a tie).
    let decision = decide(&results, a.run.runs, a.cycles);
    let (best, reason, code) = match &decision {
        Decision::Best(u) => (Some(*u), None, super::EXIT_HOLDS),
        Decision::Undecided(why) => (None, Some(why.clone()), super::EXIT_UNDECIDED),
    };
    if a.json {
        let mut v = serde_json::json!({
            "paper_crossovers": PAPER_CROSSOVERS, "runs": a.run.runs, "cycles": a.cycles,
            "seed": a.run.seed, "results": results, "best_unit": best,
        });
        return match &reason {
            Some(r) => Undecided::new("gripper calibrate", r.clone())
                .fields(v)
                .exit(true),
            None => {
                v["undecided"] = false.into();
                super::print_json("gripper calibrate", &v)?;
                Ok(code)
            }
        };
    }
    let show = |c: Option<usize>| c.map_or("-".to_string(), |c| c.to_string());
    outln!(
        "# TARGET A, S_min = 2..5, S_max = 7, N = 1024, {} runs, {} cycles, seed {}",
        a.run.runs,
        a.cycles,
        a.run.seed
    )?;
    outln!("# paper: crossovers 5->4 375, 4->3 888, 3->2 1398; identical until ~200; 64 particles at first")?;
    outln!("unit\t5->4\t4->3\t3->2\tidentical_until\tparticles_1_50\tra_final(2,3,4,5)\tscore\tscore_error")?;
    for r in &results {
        outln!(
            "{}\t{}\t{}\t{}\t{}\t{:.1}\t{:.4},{:.4},{:.4},{:.4}\t{:.4}\t{:.4}",
            r.unit,
            show(r.crossovers[0]),
            show(r.crossovers[1]),
            show(r.crossovers[2]),
            show(r.identical_until),
            r.initial_particles,
            r.ra_final[0],
            r.ra_final[1],
            r.ra_final[2],
            r.ra_final[3],
            r.score,
            r.score_error
        )?;
    }
    match (best, reason) {
        (Some(b), _) => outln!("best unit: {b}")?,
        (None, Some(why)) => Undecided::new("gripper calibrate", why).print(false)?,
        (None, None) => {}
    }
    Ok(code)
}

fn run_fig4(a: GripperFig4Args) -> Result<i32, CliError> {
    use catcheck::gripper::fig4::{write_fig4_within, Fig4Config};
    let budget = a.time.budget()?;
    let threads = check_runs(&a.run)?;
    // The library checks every parameter before it creates the directory or computes anything.
    let cfg = Fig4Config {
        unit: a.unit,
        cycles: a.cycles,
        runs: a.run.runs,
        seed: a.run.seed,
        threads,
    };
    let (bar, progress) = runs_bar(
        "fig4",
        "panels D and F",
        8u64.saturating_mul(a.run.runs as u64),
        a.json,
    );
    let s = write_fig4_within(&a.out, &cfg, Some(&progress), &budget);
    bar.finish();
    let s = match s {
        Ok(s) => s,
        Err(e) => return undecided_or("gripper fig4", a.json, e),
    };
    if a.json {
        super::print_json("gripper fig4", &s)?;
        return Ok(super::EXIT_HOLDS);
    }
    let show = |c: Option<usize>| c.map_or("none".to_string(), |c| c.to_string());
    outln!("wrote {} files to {}", s.files.len(), a.out.display())?;
    outln!(
        "TARGET A crossovers 5->4, 4->3, 3->2: {}, {}, {} (paper: 375, 888, 1398)",
        show(s.crossovers_a[0]),
        show(s.crossovers_a[1]),
        show(s.crossovers_a[2])
    )?;
    outln!(
        "TARGET B crossovers 5->4, 4->3, 3->2: {}, {}, {}",
        show(s.crossovers_b[0]),
        show(s.crossovers_b[1]),
        show(s.crossovers_b[2])
    )?;
    outln!(
        "TARGET A curves identical until cycle {} (paper: about 200)",
        show(s.identical_until_a)
    )?;
    outln!(
        "R_a (S_min = 2) at the start and at cycle {}: A {:.4} -> {:.4}, B {:.4} -> {:.4}",
        a.cycles,
        s.ra_a.0,
        s.ra_a.1,
        s.ra_b.0,
        s.ra_b.1
    )?;
    outln!(
        "panels D and F: {} cycles in {:.2} s ({:.2e} cycles/s, {threads} threads)",
        s.cycles_simulated,
        s.seconds,
        s.cycles_simulated as f64 / s.seconds
    )?;
    Ok(super::EXIT_HOLDS)
}

fn run_accuracy(a: GripperAccuracyArgs) -> Result<i32, CliError> {
    use catcheck::gripper::accuracy::{
        incremental_vs_full_with, runs_vs_error, tracker_runs_total, write_accuracy,
    };
    if a.runs_list.is_empty() || a.runs_list.contains(&0) || a.resamples == 0 {
        return Err(CliError(
            "--runs-list needs positive numbers of runs and --resamples at least 1".into(),
        ));
    }
    if a.runs_list.iter().any(|&r| r > MAX_RUNS) {
        return Err(CliError(format!("--runs-list: at most {MAX_RUNS} runs")));
    }
    if a.tracker_n
        .iter()
        .any(|&n| n < 32 || !n.is_power_of_two() || n > (1 << 16))
    {
        return Err(CliError(
            "--tracker-n: pixel counts must be powers of two between 32 and 65536".into(),
        ));
    }
    let pool = a.runs_list.iter().copied().max().unwrap_or(0);
    if pool.saturating_mul(a.cycles.saturating_add(1)) > 100_000_000 {
        return Err(CliError(format!(
            "--runs-list up to {pool} with --cycles {}: the bootstrap pool would keep more than \
             10^8 values per curve; use fewer runs or cycles",
            a.cycles
        )));
    }
    if a.tracker_runs == 0 || a.tracker_runs > MAX_RUNS {
        return Err(CliError(
            "--tracker-runs 0: at least one run is needed".into(),
        ));
    }
    if a.threads > MAX_THREADS {
        return Err(CliError(format!(
            "--threads {}: at most {MAX_THREADS}",
            a.threads
        )));
    }
    let threads = threads(a.threads);
    std::fs::create_dir_all(&a.out).map_err(|e| {
        CliError(format!(
            "{}: cannot create the directory: {e}",
            a.out.display()
        ))
    })?;
    let pool = a.runs_list.iter().copied().max().unwrap_or(0);
    let total: usize = 4 * (pool + a.runs_list.iter().sum::<usize>());
    let (bar, progress) = runs_bar("accuracy", "1/2 runs against error", total as u64, a.json);
    let rows = runs_vs_error(
        a.unit,
        a.cycles,
        &a.runs_list,
        a.resamples,
        a.seed,
        threads,
        Some(&progress),
    )?;
    // The tracker timings (one thread) are a stage of their own, with their own estimate.
    let trackers = tracker_runs_total(&a.tracker_n, a.tracker_runs);
    bar.stage("2/2 incremental against full, 1 thread", trackers, "runs");
    let progress = Progress::reporting("trackers", trackers, bar.position_setter());
    let trk = incremental_vs_full_with(
        &a.tracker_n,
        a.unit,
        a.cycles,
        a.tracker_runs,
        Some(&progress),
    )?;
    bar.finish();
    let csv = write_accuracy(&a.out, &rows, &trk, a.resamples, a.cycles, threads)?;
    let all_identical = trk.iter().all(|r| r.identical);
    if a.json {
        let v = serde_json::json!({"runs_vs_error": rows, "incremental_vs_full": trk});
        super::print_json("gripper accuracy", &v)?;
    } else {
        out!("{}{}", csv.runs_vs_error, csv.incremental_vs_full)?;
    }
    if !all_identical {
        errln!("catcheck: the incremental and full trackers disagreed")?;
        return Ok(super::EXIT_FAILS);
    }
    Ok(super::EXIT_HOLDS)
}

fn run_mob(a: GripperMobArgs) -> Result<i32, CliError> {
    use catcheck::gripper::mob::{
        check_pixels, generate_within, GenerateError, MobRequest, TargetState,
    };
    // The clock starts before the parameters are checked and the target is read.
    let budget = a.time.budget()?.with_max_states(Some(a.max_states));
    if a.json && a.out.is_none() {
        return Err(CliError(
            "--json needs --out FILE (without it the theory file itself goes to standard output)"
                .into(),
        ));
    }
    check_pixels(a.n)?;
    if a.horizon > catcheck::gripper::MAX_CYCLES {
        return Err(CliError(format!(
            "--horizon: between 0 and {} cycles, got {}",
            catcheck::gripper::MAX_CYCLES,
            a.horizon
        )));
    }
    let req = MobRequest {
        params: Params {
            n: a.n,
            target: target_kind(a.target, &a.target_file, a.n, &budget)?,
            waves: a.waves,
            smin: a.smin,
            smax: a.smax.unwrap_or(a.n.trailing_zeros() - 1),
            unit: a.unit,
            cycles: a.horizon.max(1),
        },
        horizon: a.horizon,
        allow_open: a.allow_open,
        target_state: match a.target_state {
            TargetStateArg::Held => TargetState::Held,
            TargetStateArg::Constant => TargetState::Constant,
        },
    };
    let bar = Bar::spinner(
        "catcheck gripper mob",
        "generating the transition system",
        a.json,
    );
    let generated = generate_within(&req, &budget);
    drop(bar);
    let mut g = match generated {
        Ok(g) => g,
        Err(GenerateError::Refused(refusal)) => {
            errln!("catcheck: gripper mob: {refusal}")?;
            return Ok(super::EXIT_UNDECIDED);
        }
        Err(e) => return Err(e.into()),
    };
    // Through a `Value`: its keys come out sorted, as they always have.
    let text = serde_json::to_value(&g.theory)?.to_string() + "\n";
    match &a.out {
        Some(path) => write_file(path, &text)?,
        None => out!("{text}")?,
    }
    g.summary.out = a.out.as_ref().map(|p| p.display().to_string());
    let s = &g.summary;
    if a.json {
        // `states` and `transitions` are decimal strings in every document (the JSON contract).
        let mut v = serde_json::to_value(s)?;
        v["states"] = s.states.to_string().into();
        v["transitions"] = s.transitions.to_string().into();
        super::print_json("gripper mob", &v)?;
    } else if a.out.is_some() {
        errln!(
            "{}: {} states, {} transitions, {} rest states, every state reaches rest: {}",
            s.name,
            s.states,
            s.transitions,
            s.rest_states,
            s.all_reach_rest
        )?;
    }
    Ok(super::EXIT_HOLDS)
}
