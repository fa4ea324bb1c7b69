//! `catcheck-bench count`: speed against accuracy of the three count methods, with Python's
//! `math.comb` (and GMP through `gmpy2`, when installed) as baselines measured in the same run.
//!
//! For each `N = 2^e` from `--min-log2-n` to `--max-log2-n`, at scale 0 (`M = B = N`, the largest
//! counts at that `N`), every method computes both counts; the exact method and the baselines also
//! convert both to decimal (what `catcheck count` prints). Each measurement repeats until
//! `--min-time-ms` has passed and keeps the best time. The baseline is `scripts/count_baseline.py`,
//! compiled in and run as `python3 -c`, which times itself (interpreter start-up excluded, as the
//! process start-up of catcheck is). Checks, which decide the exit status (0 all hold, 1 one
//! fails): the exact digits equal Python's and GMP's, and each estimate's measured relative error
//! is within its stated bound. Timings never decide anything. Writes `bench-count.csv` and
//! `bench-count.svg` into `--out`.

use crate::args::CountArgs;
use crate::error::{library, BenchError};
use catcheck::chart::{panels, Panel, Series, Style};
use catcheck::count::{
    exact_counts, f64_states, f64_transitions, lgamma_counts, BlockModel, Estimate, ExactCounts,
};
use catcheck::progress::Bar;
use catcheck::status::{EXIT_FAILS, EXIT_HOLDS, EXIT_USAGE};
use std::fmt::Write as _;
use std::process::Command;
use std::time::{Duration, Instant};

/// The baseline script, compiled in so that the benchmark runs from any directory.
const BASELINE: &str = include_str!("../../../scripts/count_baseline.py");

/// Errors of zero are drawn at this height on the log axis.
const ZERO_FLOOR: f64 = 1e-17;

/// Runs `f` at least once and until `min_time` has passed; the first result and the best time
/// per call. Fast functions run in batches of calls (each batch at least 100 µs) so that the
/// clock's resolution does not show.
fn measure<T>(min_time: Duration, mut f: impl FnMut() -> T) -> (T, f64, u64) {
    let t0 = Instant::now();
    let first = f();
    let once = t0.elapsed().as_secs_f64();
    let batch = if once >= 1e-4 {
        1
    } else {
        ((1e-4 / once.max(1e-9)).ceil() as u64).min(1_000_000)
    };
    let mut best = once;
    let mut total = t0.elapsed();
    let mut calls = 1u64;
    while total < min_time {
        let t = Instant::now();
        for _ in 0..batch {
            std::hint::black_box(f());
        }
        let dt = t.elapsed();
        best = best.min(dt.as_secs_f64() / batch as f64);
        total += dt;
        calls += batch;
    }
    (first, best, calls)
}

/// An approximate method's outcome at one `N`.
enum Approx {
    Ok {
        seconds: f64,
        reps: u64,
        error: f64,
        bound: f64,
    },
    Overflow {
        seconds: f64,
        what: &'static str,
    },
}

/// A baseline's outcome at one `N`.
enum Baseline {
    Ran {
        seconds: f64,
        reps: u64,
        matches: bool,
    },
    Skipped(String),
}

struct Row {
    log2: u32,
    n: u64,
    digits: usize,
    exact_s: f64,
    exact_reps: u64,
    f64m: Approx,
    lgamma: Approx,
    python: Baseline,
    gmp: Baseline,
}

/// Worst measured error and worst bound over both counts; whether each is within its bound.
fn errors(ests: [Estimate; 2], exact: &ExactCounts) -> (f64, f64, bool) {
    let mut worst = (0.0f64, 0.0f64, true);
    for (e, x) in ests.iter().zip([&exact.states, &exact.transitions]) {
        let err = e.relative_error(x);
        worst.0 = worst.0.max(err);
        worst.1 = worst.1.max(e.rel_bound());
        worst.2 &= err <= e.rel_bound();
    }
    worst
}

/// Runs the baseline script; `Err` is the reason to skip.
fn run_baseline(
    implementation: &str,
    model: &BlockModel,
    min_time: Duration,
) -> Result<(f64, u64, String, String), String> {
    let out = Command::new("python3")
        .arg("-c")
        .arg(BASELINE)
        .arg("--impl")
        .arg(implementation)
        .arg("--min-time")
        .arg(format!("{}", min_time.as_secs_f64()))
        .arg(model.areas().to_string())
        .arg(model.blocks().to_string())
        .output()
        .map_err(|e| format!("python3 could not be run: {e}"))?;
    if !out.status.success() {
        let msg = String::from_utf8_lossy(&out.stderr);
        return Err(format!(
            "{implementation}: {}",
            msg.lines().last().unwrap_or("failed")
        ));
    }
    let v: serde_json::Value = serde_json::from_slice(&out.stdout)
        .map_err(|e| format!("{implementation}: unreadable output: {e}"))?;
    let get = |k: &str| v.get(k).and_then(|x| x.as_str()).map(str::to_string);
    match (
        v.get("seconds").and_then(|x| x.as_f64()),
        v.get("repetitions").and_then(|x| x.as_u64()),
        get("states"),
        get("transitions"),
    ) {
        (Some(s), Some(r), Some(st), Some(tr)) => Ok((s, r, st, tr)),
        _ => Err(format!(
            "{implementation}: output without seconds or counts"
        )),
    }
}

/// Why a baseline is unavailable on this machine, if it is.
fn unavailable(module: &str) -> Option<String> {
    match Command::new("python3")
        .arg("-c")
        .arg(format!("import {module}"))
        .output()
    {
        Err(e) => Some(format!("python3 not found ({e})")),
        Ok(o) if !o.status.success() => Some(format!(
            "Python module {module} not installed{}",
            if module == "gmpy2" {
                " (pip install gmpy2)"
            } else {
                ""
            }
        )),
        Ok(_) => None,
    }
}

fn fmt_s(s: f64) -> String {
    format!("{s:.3e}")
}

/// Runs `catcheck-bench count`.
pub fn run(a: CountArgs) -> Result<i32, BenchError> {
    if a.min_log2_n > a.max_log2_n {
        errln!(
            "catcheck-bench: --min-log2-n {} is above --max-log2-n {}",
            a.min_log2_n,
            a.max_log2_n
        )?;
        return Ok(EXIT_USAGE);
    }
    let min_time = Duration::from_millis(a.min_time_ms);
    let python_off = if a.no_python {
        Some("--no-python".to_string())
    } else {
        unavailable("math")
    };
    let gmp_off = python_off.clone().or_else(|| unavailable("gmpy2"));
    if let Some(r) = &python_off {
        outln!("skipping the Python baseline: {r}")?;
    }
    if let Some(r) = &gmp_off {
        outln!("skipping the GMP baseline: {r}")?;
    }
    let mut rows = Vec::new();
    let mut failures = Vec::new();
    let bar = Bar::new(
        "catcheck-bench count",
        "",
        (a.min_log2_n..=a.max_log2_n).count() as u64,
        "sizes",
        false,
    );
    for e in a.min_log2_n..=a.max_log2_n {
        let model = BlockModel::new(1 << e, 0, None).map_err(library)?;
        bar.set_message(format!("N = 2^{e}: exact"));
        let (first, exact_s, exact_reps) = measure(min_time, || {
            exact_counts(&model).map(|c| {
                let d = c.to_decimal();
                (c, d)
            })
        });
        let (exact, digits) = first.map_err(library)?;
        bar.set_message(format!("N = 2^{e}: f64"));
        let (fs, f64_s, f64_reps) =
            measure(min_time, || (f64_states(&model), f64_transitions(&model)));
        let f64m = match fs {
            (Ok(s), Ok(t)) => {
                let (error, bound, ok) = errors([s, t], &exact);
                if !ok {
                    failures.push(format!("N = 2^{e}: f64 error {error:e} above its bound"));
                }
                Approx::Ok {
                    seconds: f64_s,
                    reps: f64_reps,
                    error,
                    bound,
                }
            }
            (Err(_), _) => Approx::Overflow {
                seconds: f64_s,
                what: "states",
            },
            (_, Err(_)) => Approx::Overflow {
                seconds: f64_s,
                what: "transitions",
            },
        };
        bar.set_message(format!("N = 2^{e}: lgamma"));
        let (lg, lg_s, lg_reps) = measure(min_time, || lgamma_counts(&model));
        let (error, bound, ok) = errors([lg.states, lg.transitions], &exact);
        if !ok {
            failures.push(format!("N = 2^{e}: lgamma error {error:e} above its bound"));
        }
        let lgamma = Approx::Ok {
            seconds: lg_s,
            reps: lg_reps,
            error,
            bound,
        };
        let mut baseline = |imp: &str, off: &Option<String>, limit: u32| -> Baseline {
            if let Some(r) = off {
                return Baseline::Skipped(r.clone());
            }
            if e > limit {
                return Baseline::Skipped(format!("N above 2^{limit} (--python-max-log2-n)"));
            }
            bar.set_message(format!("N = 2^{e}: {imp}"));
            match run_baseline(imp, &model, min_time) {
                Ok((seconds, reps, s, t)) => {
                    let matches = s == digits.0 && t == digits.1;
                    if !matches {
                        failures.push(format!("N = 2^{e}: {imp} digits differ from exact"));
                    }
                    Baseline::Ran {
                        seconds,
                        reps,
                        matches,
                    }
                }
                Err(r) => Baseline::Skipped(r),
            }
        };
        let python = baseline("math", &python_off, a.python_max_log2_n);
        let gmp = baseline("gmpy2", &gmp_off, u32::MAX);
        bar.inc(1);
        rows.push(Row {
            log2: e,
            n: 1 << e,
            digits: digits.0.len(),
            exact_s,
            exact_reps,
            f64m,
            lgamma,
            python,
            gmp,
        });
    }
    bar.finish();
    print_table(&rows)?;
    std::fs::create_dir_all(&a.out)
        .map_err(|e| BenchError::Usage(format!("--out {}: cannot create: {e}", a.out.display())))?;
    let csv = a.out.join("bench-count.csv");
    let svg = a.out.join("bench-count.svg");
    // The table and its chart are one set: both new or both as they were.
    let cannot = |(p, e): (std::path::PathBuf, std::io::Error)| {
        BenchError::Usage(format!("{}: cannot write: {e}", p.display()))
    };
    let mut files = catcheck::output::FileSet::new(&a.out);
    files
        .write("bench-count.csv", csv_text(&rows).as_bytes())
        .map_err(cannot)?;
    files
        .write("bench-count.svg", svg_text(&rows).as_bytes())
        .map_err(cannot)?;
    files.commit().map_err(cannot)?;
    outln!("wrote {} and {}", csv.display(), svg.display())?;
    if failures.is_empty() {
        outln!("checks: all hold (exact digits equal the baselines'; errors within bounds)")?;
        Ok(EXIT_HOLDS)
    } else {
        for f in &failures {
            outln!("CHECK FAILED: {f}")?;
        }
        Ok(EXIT_FAILS)
    }
}

fn approx_cells(a: &Approx) -> (String, String) {
    match a {
        Approx::Ok { seconds, error, .. } => (fmt_s(*seconds), format!("{error:.1e}")),
        Approx::Overflow { seconds, what } => (fmt_s(*seconds), format!("overflow({what})")),
    }
}

fn baseline_cells(b: &Baseline, exact_s: f64) -> (String, String) {
    match b {
        Baseline::Ran { seconds, .. } => (fmt_s(*seconds), format!("{:.1}", seconds / exact_s)),
        Baseline::Skipped(_) => ("-".into(), "-".into()),
    }
}

fn check_cell(r: &Row) -> &'static str {
    let bad = |b: &Baseline| matches!(b, Baseline::Ran { matches: false, .. });
    let bound = |a: &Approx| matches!(a, Approx::Ok { error, bound, .. } if error > bound);
    if bad(&r.python) || bad(&r.gmp) || bound(&r.f64m) || bound(&r.lgamma) {
        "FAILED"
    } else {
        "ok"
    }
}

fn print_table(rows: &[Row]) -> Result<(), BenchError> {
    outln!(
        "scale 0 (M = B = N); seconds are the best of repeated runs; ratio = baseline time / exact time"
    )?;
    outln!(
        "{:>5} {:>8} {:>9} {:>10} {:>10} {:>21} {:>10} {:>10} {:>10} {:>8} {:>10} {:>8} {:>6}",
        "log2N",
        "N",
        "digits",
        "exact_s",
        "f64_s",
        "f64_rel_err",
        "lgamma_s",
        "lgamma_err",
        "python_s",
        "py/ex",
        "gmpy2_s",
        "gmp/ex",
        "check"
    )?;
    for r in rows {
        let (fs, fe) = approx_cells(&r.f64m);
        let (ls, le) = approx_cells(&r.lgamma);
        let (ps, pr) = baseline_cells(&r.python, r.exact_s);
        let (gs, gr) = baseline_cells(&r.gmp, r.exact_s);
        outln!(
            "{:>5} {:>8} {:>9} {:>10} {:>10} {:>21} {:>10} {:>10} {:>10} {:>8} {:>10} {:>8} {:>6}",
            r.log2,
            r.n,
            r.digits,
            fmt_s(r.exact_s),
            fs,
            fe,
            ls,
            le,
            ps,
            pr,
            gs,
            gr,
            check_cell(r)
        )?;
    }
    let mut reasons: Vec<String> = Vec::new();
    for r in rows {
        for (name, b) in [("python math.comb", &r.python), ("gmpy2", &r.gmp)] {
            if let Baseline::Skipped(why) = b {
                let line = format!("{name} skipped: {why}");
                if !reasons.contains(&line) {
                    reasons.push(line);
                }
            }
        }
    }
    for line in reasons {
        outln!("{line}")?;
    }
    Ok(())
}

fn csv_text(rows: &[Row]) -> String {
    let mut s = String::from(
        "log2_n,n,digits,method,seconds,repetitions,relative_error,relative_error_bound,status,seconds_over_exact\n",
    );
    for r in rows {
        let head = format!("{},{},{}", r.log2, r.n, r.digits);
        let _ = writeln!(s, "{head},exact,{:e},{},0,0,ok,1", r.exact_s, r.exact_reps);
        for (name, a) in [("f64", &r.f64m), ("lgamma", &r.lgamma)] {
            match a {
                Approx::Ok {
                    seconds,
                    reps,
                    error,
                    bound,
                } => {
                    let _ = writeln!(
                        s,
                        "{head},{name},{seconds:e},{reps},{error:e},{bound:e},{},{:e}",
                        if error <= bound { "ok" } else { "above-bound" },
                        seconds / r.exact_s
                    );
                }
                Approx::Overflow { seconds, what } => {
                    let _ = writeln!(
                        s,
                        "{head},{name},{seconds:e},,,,overflow-{what},{:e}",
                        seconds / r.exact_s
                    );
                }
            }
        }
        for (name, b) in [("python-math.comb", &r.python), ("gmpy2", &r.gmp)] {
            match b {
                Baseline::Ran {
                    seconds,
                    reps,
                    matches,
                } => {
                    let _ = writeln!(
                        s,
                        "{head},{name},{seconds:e},{reps},0,0,{},{:e}",
                        if *matches { "ok" } else { "digits-differ" },
                        seconds / r.exact_s
                    );
                }
                Baseline::Skipped(_) => {
                    let _ = writeln!(s, "{head},{name},,,,,skipped,");
                }
            }
        }
    }
    s
}

fn svg_text(rows: &[Row]) -> String {
    let n = |r: &Row| r.n as f64;
    let approx_t = |a: &Approx| match a {
        Approx::Ok { seconds, .. } | Approx::Overflow { seconds, .. } => *seconds,
    };
    let approx_e = |a: &Approx| match a {
        Approx::Ok { error, .. } => Some(error.max(ZERO_FLOOR)),
        Approx::Overflow { .. } => None,
    };
    let base_t = |b: &Baseline| match b {
        Baseline::Ran { seconds, .. } => Some(*seconds),
        Baseline::Skipped(_) => None,
    };
    const EXACT: &str = "#1f77b4";
    const F64: &str = "#d62728";
    const LGAMMA: &str = "#2ca02c";
    const PY: &str = "#9467bd";
    const GMP: &str = "#ff7f0e";
    let time = Panel {
        title: "Time against N (scale 0, M = B = N)".into(),
        xlabel: "N (pixels)".into(),
        ylabel: "seconds (best of repeats)".into(),
        series: vec![
            Series {
                name: "exact (+ decimal)".into(),
                color: EXACT.into(),
                style: Style::LinePoints,
                points: rows.iter().map(|r| (n(r), r.exact_s)).collect(),
            },
            Series {
                name: "f64".into(),
                color: F64.into(),
                style: Style::LinePoints,
                points: rows
                    .iter()
                    .filter(|r| matches!(r.f64m, Approx::Ok { .. }))
                    .map(|r| (n(r), approx_t(&r.f64m)))
                    .collect(),
            },
            Series {
                name: "lgamma".into(),
                color: LGAMMA.into(),
                style: Style::LinePoints,
                points: rows.iter().map(|r| (n(r), approx_t(&r.lgamma))).collect(),
            },
            Series {
                name: "python math.comb".into(),
                color: PY.into(),
                style: Style::LinePoints,
                points: rows
                    .iter()
                    .filter_map(|r| base_t(&r.python).map(|t| (n(r), t)))
                    .collect(),
            },
            Series {
                name: "gmpy2 (GMP)".into(),
                color: GMP.into(),
                style: Style::LinePoints,
                points: rows
                    .iter()
                    .filter_map(|r| base_t(&r.gmp).map(|t| (n(r), t)))
                    .collect(),
            },
        ],
        note: "f64 drawn only where it does not overflow".into(),
    };
    let error = Panel {
        title: "Relative error against N".into(),
        xlabel: "N (pixels)".into(),
        ylabel: "|estimate / exact - 1|".into(),
        series: vec![
            Series {
                name: "exact (0)".into(),
                color: EXACT.into(),
                style: Style::LinePoints,
                points: rows.iter().map(|r| (n(r), ZERO_FLOOR)).collect(),
            },
            Series {
                name: "f64".into(),
                color: F64.into(),
                style: Style::LinePoints,
                points: rows
                    .iter()
                    .filter_map(|r| approx_e(&r.f64m).map(|e| (n(r), e)))
                    .collect(),
            },
            Series {
                name: "lgamma".into(),
                color: LGAMMA.into(),
                style: Style::LinePoints,
                points: rows
                    .iter()
                    .filter_map(|r| approx_e(&r.lgamma).map(|e| (n(r), e)))
                    .collect(),
            },
        ],
        note: format!("an error of 0 is drawn at {ZERO_FLOOR:e}; f64 ends where it overflows"),
    };
    let tradeoff = Panel {
        title: "Speed against accuracy".into(),
        xlabel: "seconds".into(),
        ylabel: "relative error".into(),
        series: vec![
            Series {
                name: "exact".into(),
                color: EXACT.into(),
                style: Style::LinePoints,
                points: rows.iter().map(|r| (r.exact_s, ZERO_FLOOR)).collect(),
            },
            Series {
                name: "f64".into(),
                color: F64.into(),
                style: Style::LinePoints,
                points: rows
                    .iter()
                    .filter_map(|r| approx_e(&r.f64m).map(|e| (approx_t(&r.f64m), e)))
                    .collect(),
            },
            Series {
                name: "lgamma".into(),
                color: LGAMMA.into(),
                style: Style::LinePoints,
                points: rows
                    .iter()
                    .filter_map(|r| approx_e(&r.lgamma).map(|e| (approx_t(&r.lgamma), e)))
                    .collect(),
            },
        ],
        note: "one point per N per method (exact: error 0, drawn at 1e-17)".into(),
    };
    panels(&[time, error, tradeoff])
}
