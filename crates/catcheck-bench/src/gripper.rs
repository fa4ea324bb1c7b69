//! `catcheck-bench gripper`: the simulator's speed on one thread and on all threads, against the
//! NumPy reference (`scripts/gripper_reference.py`) run on the same parameters in the same run.
//!
//! Checks, which decide the exit status (0 hold, 1 one fails): the thread counts give identical
//! statistics, and NumPy's mean `R_a` agrees with catcheck's within 4 standard errors at every
//! cycle the script reports. NumPy missing is reported as skipped, not as a failure.

use crate::args::GripperArgs;
use crate::error::{library, BenchError};
use catcheck::gripper::{simulate, Incremental, Keep, Params, Progress, Stats, TargetKind};
use catcheck::progress::Bar;
use catcheck::status::{EXIT_FAILS, EXIT_HOLDS};
use std::path::Path;

/// Runs `catcheck-bench gripper`: catcheck on one thread and on all threads, the NumPy
/// reference on the same parameters in the same run, the figures and their ratios; checks that
/// the thread counts give identical statistics and that NumPy's mean `R_a` agrees within
/// 4 standard errors (exit 1 if not).
pub fn run(a: GripperArgs) -> Result<i32, BenchError> {
    if a.runs == 0 || a.numpy_runs == 0 {
        return Err(BenchError::Usage(
            "--runs and --numpy-runs must be at least 1".into(),
        ));
    }
    let p = Params {
        cycles: a.cycles,
        ..Params::paper(TargetKind::A, a.smin)
    };
    let model = p.model().map_err(library)?;
    let all = std::thread::available_parallelism().map_or(1, |n| n.get());
    let bar = Bar::new(
        "catcheck-bench gripper",
        "catcheck",
        a.runs as u64,
        "runs",
        a.json,
    );
    let time = |t: usize| {
        bar.stage(
            &format!("catcheck, {t} thread{}", if t == 1 { "" } else { "s" }),
            a.runs as u64,
            "runs",
        );
        let progress = Progress::reporting("runs", a.runs as u64, bar.position_setter());
        let cpu0 = cpu_seconds();
        let start = std::time::Instant::now();
        let st = simulate::<Incremental>(&model, 1, a.runs, t, Keep::default(), Some(&progress));
        let wall = start.elapsed().as_secs_f64();
        (
            st,
            wall,
            cpu0.and_then(|c0| cpu_seconds().map(|c1| c1 - c0)),
        )
    };
    let (st1, s1, cpu1) = time(1);
    let (stn, sn, _) = time(all);
    if st1 != stn {
        bar.finish();
        errln!("catcheck-bench: gripper: 1 thread and {all} threads gave different statistics")?;
        return Ok(EXIT_FAILS);
    }
    let cycles = (a.runs * a.cycles) as f64;
    let (cps1, cpsn) = (cycles / s1, cycles / sn);
    let cpu_cps1 = cpu1.map(|c| cycles / c);
    let mut out = serde_json::json!({
        "model": {"n": 1024, "target": "A", "smin": a.smin, "smax": 7, "unit": model.unit,
                  "cycles": a.cycles},
        "catcheck": {"runs": a.runs, "threads": all, "seconds_1": s1, "seconds_all": sn,
                     "cycles_per_second_1": cps1, "cycles_per_second_all": cpsn,
                     "cpu_seconds_1": cpu1, "cycles_per_cpu_second_1": cpu_cps1,
                     "ra_final": stn.ra_mean(a.cycles), "ra_final_sem": stn.ra_sem(a.cycles)},
    });
    // A relative path that is not found from the working directory is taken from the
    // repository root (two levels above this crate), where the default script lives.
    let script = if a.script.exists() {
        a.script.clone()
    } else {
        Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("../..")
            .join(&a.script)
    };
    bar.spin(&format!("NumPy reference, {} runs", a.numpy_runs));
    let np = std::process::Command::new(&a.python)
        .arg(&script)
        .args([
            "--runs",
            &a.numpy_runs.to_string(),
            "--cycles",
            &a.cycles.to_string(),
        ])
        .args([
            "--smin",
            &a.smin.to_string(),
            "--unit",
            &model.unit.to_string(),
        ])
        .output();
    bar.finish();
    let code = numpy_record(&a, np, &script, &stn, (cps1, cpsn, cpu_cps1), &mut out);
    if a.json {
        crate::print_json("bench gripper", out)?;
        return Ok(code);
    }
    print_text(&a, &out, model.unit, all, (s1, sn), (cps1, cpsn, cpu_cps1))?;
    Ok(code)
}

/// The NumPy reference's record for the `--json` document (or why it was skipped), with its
/// checks: NumPy's mean `R_a` within 4 standard errors of catcheck's (`stn`) at every cycle it
/// reports; the exit status is [`EXIT_FAILS`] when one fails.
fn numpy_record(
    a: &GripperArgs,
    np: std::io::Result<std::process::Output>,
    script: &Path,
    stn: &Stats,
    (cps1, cpsn, cpu_cps1): (f64, f64, Option<f64>),
    out: &mut serde_json::Value,
) -> i32 {
    let mut code = EXIT_HOLDS;
    let numpy: Result<serde_json::Value, String> = match np {
        Err(e) => Err(format!("cannot run {}: {e}", a.python)),
        Ok(o) if !o.status.success() => Err(format!(
            "{} {} failed (is NumPy installed?): {}",
            a.python,
            script.display(),
            String::from_utf8_lossy(&o.stderr)
                .lines()
                .last()
                .unwrap_or("")
        )),
        Ok(o) => serde_json::from_slice(&o.stdout).map_err(|e| format!("bad output: {e}")),
    };
    match numpy {
        Err(reason) => {
            out["numpy"] = serde_json::json!({"skipped": reason});
        }
        Ok(v) => {
            let ncps = v["cycles_per_second"].as_f64().unwrap_or(f64::NAN);
            let ncpu = v["cycles_per_cpu_second"].as_f64();
            let mut checks = Vec::new();
            if let Some(ra) = v["ra"].as_object() {
                for (c, e) in ra {
                    let t: usize = c.parse().unwrap_or(0);
                    let (m, sem) = (
                        e["mean"].as_f64().unwrap_or(f64::NAN),
                        e["sem"].as_f64().unwrap_or(f64::NAN),
                    );
                    let (cm, csem) = (stn.ra_mean(t), stn.ra_sem(t));
                    let tol = 4.0 * (sem * sem + csem * csem).sqrt() + 1e-9;
                    let ok = (m - cm).abs() <= tol;
                    if !ok {
                        code = EXIT_FAILS;
                    }
                    checks.push(serde_json::json!({"cycle": t, "numpy": m, "numpy_sem": sem,
                        "catcheck": cm, "catcheck_sem": csem, "agree": ok}));
                }
            }
            checks.sort_by_key(|c| c["cycle"].as_u64());
            out["numpy"] = serde_json::json!({"runs": a.numpy_runs,
                "seconds": v["seconds"], "cycles_per_second": ncps,
                "cycles_per_cpu_second": ncpu,
                "ratio_1_thread": cps1 / ncps, "ratio_all_threads": cpsn / ncps,
                "cpu_ratio_1_thread": cpu_cps1.zip(ncpu).map(|(a, b)| a / b),
                "ra_checks": checks});
        }
    }
    code
}

/// The text report: the model, catcheck's speeds (`all` threads), NumPy's and the checks, from
/// the record `out`.
fn print_text(
    a: &GripperArgs,
    out: &serde_json::Value,
    unit: f64,
    all: usize,
    (s1, sn): (f64, f64),
    (cps1, cpsn, cpu_cps1): (f64, f64, Option<f64>),
) -> Result<(), BenchError> {
    outln!(
        "gripper, N = 1024, TARGET A, S = {}..7, unit {}, {} cycles per run",
        a.smin,
        unit,
        a.cycles
    )?;
    outln!(
        "catcheck, 1 thread:   {:>12.0} cycles/s ({} runs in {:.2} s)",
        cps1,
        a.runs,
        s1
    )?;
    outln!(
        "catcheck, {all} threads:  {:>12.0} cycles/s ({} runs in {:.2} s; statistics identical to 1 thread)",
        cpsn, a.runs, sn
    )?;
    match out["numpy"].get("skipped") {
        Some(r) => outln!("NumPy reference: skipped: {}", r.as_str().unwrap_or(""))?,
        None => {
            let n = &out["numpy"];
            outln!(
                "NumPy reference:      {:>12.0} cycles/s ({} runs batched, {:.2} s)",
                n["cycles_per_second"].as_f64().unwrap_or(f64::NAN),
                a.numpy_runs,
                n["seconds"].as_f64().unwrap_or(f64::NAN)
            )?;
            outln!(
                "ratio (wall clock): {:.1}x on 1 thread, {:.1}x on {all} threads",
                n["ratio_1_thread"].as_f64().unwrap_or(f64::NAN),
                n["ratio_all_threads"].as_f64().unwrap_or(f64::NAN)
            )?;
            if let Some(r) = n["cpu_ratio_1_thread"].as_f64() {
                outln!(
                    "ratio (CPU time, 1 thread; robust to a shared machine): {r:.1}x \
                     ({:.0} against {:.0} cycles per CPU second)",
                    cpu_cps1.unwrap_or(f64::NAN),
                    n["cycles_per_cpu_second"].as_f64().unwrap_or(f64::NAN)
                )?;
            }
            for c in n["ra_checks"].as_array().into_iter().flatten() {
                outln!(
                    "  R_a at cycle {:>5}: catcheck {:.5} ± {:.5}, NumPy {:.5} ± {:.5}: {}",
                    c["cycle"],
                    c["catcheck"].as_f64().unwrap_or(f64::NAN),
                    c["catcheck_sem"].as_f64().unwrap_or(f64::NAN),
                    c["numpy"].as_f64().unwrap_or(f64::NAN),
                    c["numpy_sem"].as_f64().unwrap_or(f64::NAN),
                    if c["agree"].as_bool() == Some(true) {
                        "agree"
                    } else {
                        "DISAGREE"
                    }
                )?;
            }
        }
    }
    Ok(())
}

/// This process's CPU time (user + system), from `/proc/self/stat` (Linux; `USER_HZ` = 100
/// ticks per second, fixed by the kernel ABI). `None` elsewhere.
fn cpu_seconds() -> Option<f64> {
    let stat = std::fs::read_to_string("/proc/self/stat").ok()?;
    // Fields after the command name (which is parenthesised and may contain spaces).
    let rest = stat.rsplit_once(')')?.1;
    let f: Vec<&str> = rest.split_whitespace().collect();
    let utime: f64 = f.get(11)?.parse().ok()?;
    let stime: f64 = f.get(12)?.parse().ok()?;
    Some((utime + stime) / 100.0)
}
