//! `catcheck-bench iso`: catcheck's isomorphism test against nauty's and Traces' on the same
//! pairs, in the same run.
//!
//! Each pair is a category and a random relabelling of it, so every answer must be "yes"; the
//! benchmark checks catcheck's answer (re-checked by the core inside) and both engines'
//! answers, and fails (exit status 2, "wrong answer") on any other. catcheck's time is the whole
//! decision (invariants, refinement, search, the core's re-check), measured in-process and
//! averaged over repetitions until at least 50 ms have passed. nauty's and Traces' times are
//! the time dreadnaut spends canonically labelling both graphs, measured as the difference of
//! the wall-clock times of two runs that label each graph a different number of times (so
//! that starting the process and reading the graph cancel out; dreadnaut's own CPU report is
//! rounded to 0.01 s per labelling, too coarse here). The baseline of a row is the faster
//! engine; the ratio is catcheck's time over it (below 1: catcheck faster).

use crate::args::IsoArgs;
use crate::error::{library, BenchError};
use catcheck::core::{Category, Preorder};
use catcheck::progress::Bar;
use catcheck::search::iso::{isomorphism, thin_isomorphism, Decision};
use catcheck::search::nauty::{
    category_graph, compare_with_timeout, dreadnaut_available, thin_graph, ColouredGraph, Engine,
    NautyError,
};
use catcheck::search::Budget;
use catcheck::status::EXIT_HOLDS;
use catcheck_gen::families::{abelian_group, block_model_mob, dihedral_group};
use catcheck_gen::random::{
    random_monoid_sized, random_poset_with_degree, random_relabel, relabelled_preorder, rng,
};
use rand::rngs::StdRng;
use serde_json::json;
use std::time::{Duration, Instant};

#[allow(clippy::large_enum_variant)] // a handful of inputs, built once
enum Pair {
    Explicit(Category, Category),
    Thin(Preorder, Preorder),
}

/// A random relabelling of `c`.
fn relabelled(r: &mut StdRng, c: &Category) -> Category {
    random_relabel(r, c).0
}

fn ours(p: &Pair) -> Result<f64, BenchError> {
    let once = || -> Result<(), BenchError> {
        let ok = match p {
            Pair::Explicit(a, b) => matches!(
                isomorphism(a, b, &Budget::unlimited())
                    .map_err(library)?
                    .decision,
                Decision::Yes(_)
            ),
            Pair::Thin(a, b) => matches!(
                thin_isomorphism(a, b, &Budget::unlimited())
                    .map_err(library)?
                    .decision,
                Decision::Yes(_)
            ),
        };
        if ok {
            Ok(())
        } else {
            Err(BenchError::WrongAnswer(
                "catcheck says a relabelled copy is not isomorphic".into(),
            ))
        }
    };
    let start = Instant::now();
    let mut reps = 0u32;
    while reps == 0 || (start.elapsed() < Duration::from_millis(50) && reps < 1000) {
        once()?;
        reps += 1;
    }
    Ok(start.elapsed().as_secs_f64() / reps as f64)
}

/// Seconds per comparison (two labellings), or `None` on a timeout: the wall-clock time of a
/// dreadnaut run labelling each graph `1 + R` times minus that of a run labelling each once,
/// divided by `R` (process start and graph reading cancel out), with `R` grown until the
/// difference is at least 0.2 s.
fn theirs(
    ga: &ColouredGraph,
    gb: &ColouredGraph,
    e: Engine,
    timeout: Duration,
) -> Result<Option<f64>, BenchError> {
    let run = |repeat: usize| -> Result<Option<f64>, BenchError> {
        match compare_with_timeout(ga, gb, e, repeat, Some(timeout)) {
            Ok(r) if r.isomorphic => Ok(Some(r.wall_seconds)),
            Ok(_) => Err(BenchError::WrongAnswer(format!(
                "{e:?} says a relabelled copy is not isomorphic (encoding error)"
            ))),
            Err(NautyError::Timeout) => Ok(None),
            Err(m) => Err(BenchError::Baseline(m.to_string())),
        }
    };
    let Some(base) = run(1)? else { return Ok(None) };
    // R grows at most eightfold per step, so that a noisy first estimate cannot make a run
    // exceed the timeout; a timeout then falls back on the last estimate.
    let mut extra = 1usize;
    let mut last = None;
    loop {
        let Some(t) = run(1 + extra)? else {
            // the longer run timed out: the last estimate, or the lower bound it implies
            let bound = (timeout.as_secs_f64() - base).max(0.0) / (1 + extra) as f64;
            return Ok(Some(last.unwrap_or(bound)));
        };
        let diff = t - base;
        if diff >= 0.2 || extra >= 4096 {
            return Ok(Some((diff / extra as f64).max(0.0)));
        }
        if diff > 0.0 {
            last = Some(diff / extra as f64);
        }
        let per = (diff / extra as f64).max(1e-5);
        extra = ((0.3 / per).ceil() as usize)
            .clamp(extra * 2, extra * 8)
            .min(4096);
    }
}

struct Row {
    family: &'static str,
    size: String,
    pairs: usize,
    ours: f64,
    nauty: Option<f64>,
    traces: Option<f64>,
}

/// Runs `catcheck-bench iso`.
pub fn run(a: IsoArgs) -> Result<i32, BenchError> {
    if dreadnaut_available("dreadnaut").is_err() {
        return Err(BenchError::Baseline(
            "dreadnaut (nauty) is not installed; `apt-get install nauty` provides the baseline"
                .into(),
        ));
    }
    let mut r = rng(a.seed);
    let orders: &[usize] = if a.quick {
        &[16, 32, 64]
    } else {
        &[16, 32, 64, 128, 256]
    };
    let posets: &[usize] = if a.quick {
        &[50, 200]
    } else {
        &[50, 200, 500, 1000, 2000]
    };
    let monoids: &[(usize, usize)] = if a.quick {
        &[(100, 200)]
    } else {
        &[(100, 200), (200, 400), (400, 800)]
    };
    let blocks: &[usize] = if a.quick { &[4, 6] } else { &[4, 6, 8] };
    let mut cases: Vec<(&'static str, String, Vec<Pair>)> = Vec::new();
    for &n in orders {
        let k = n.trailing_zeros() as usize;
        let g = abelian_group(&vec![2; k]);
        let pairs = (0..a.pairs)
            .map(|_| Pair::Explicit(g.clone(), relabelled(&mut r, &g)))
            .collect();
        cases.push(("group Z2^k", n.to_string(), pairs));
        let g = abelian_group(&[4, n / 4]);
        let pairs = (0..a.pairs)
            .map(|_| Pair::Explicit(g.clone(), relabelled(&mut r, &g)))
            .collect();
        cases.push(("group Z4 x Z(n/4)", n.to_string(), pairs));
        let g = dihedral_group(n / 2);
        let pairs = (0..a.pairs)
            .map(|_| Pair::Explicit(g.clone(), relabelled(&mut r, &g)))
            .collect();
        cases.push(("group D(n/2)", n.to_string(), pairs));
    }
    for &n in posets {
        let pairs = (0..a.pairs)
            .map(|_| {
                let p = random_poset_with_degree(&mut r, n, 3.0);
                let q = relabelled_preorder(&mut r, &p);
                Pair::Thin(p, q)
            })
            .collect();
        cases.push(("poset (thin)", n.to_string(), pairs));
    }
    for &(lo, hi) in monoids {
        let mut pairs = Vec::new();
        for _ in 0..a.pairs {
            let m = random_monoid_sized(&mut r, 5, lo, hi).ok_or_else(|| {
                BenchError::Library(format!("no random monoid of size {lo}..{hi} found"))
            })?;
            let m2 = relabelled(&mut r, &m);
            pairs.push(Pair::Explicit(m, m2));
        }
        cases.push(("random monoid", format!("{lo}-{hi} arrows"), pairs));
    }
    for &m in blocks {
        let p = block_model_mob(m, m);
        let pairs = (0..a.pairs)
            .map(|_| Pair::Thin(p.clone(), relabelled_preorder(&mut r, &p)))
            .collect();
        cases.push((
            "block model Mob (thin)",
            format!("M=B={m}, {} states", p.n_objects()),
            pairs,
        ));
    }
    let timeout = Duration::from_secs(a.nauty_timeout);
    if let Some(f) = &a.family {
        cases.retain(|(family, _, _)| family.contains(f.as_str()));
    }
    let fmt = |s: Option<f64>| match s {
        Some(s) => format!("{:.3}", s * 1e3),
        None => format!("> {}", timeout.as_secs() * 1000),
    };
    let mut all_faster = true;
    if !a.json {
        outln!(
            "{:<24} {:>22} {:>5} {:>12} {:>12} {:>12} {:>9}",
            "family",
            "size",
            "pairs",
            "catcheck ms",
            "nauty ms",
            "Traces ms",
            "ratio"
        )?;
    }
    let mut rows = 0usize;
    let bar = Bar::new("catcheck-bench iso", "", cases.len() as u64, "rows", a.json);
    for (family, size, pairs) in &cases {
        bar.set_message(format!("{family} {size}"));
        let mut row = Row {
            family,
            size: size.clone(),
            pairs: pairs.len(),
            ours: 0.0,
            nauty: Some(0.0),
            traces: Some(0.0),
        };
        for p in pairs {
            row.ours += ours(p)?;
            let (ga, gb) = match p {
                Pair::Explicit(x, y) => (category_graph(x), category_graph(y)),
                Pair::Thin(x, y) => (thin_graph(x), thin_graph(y)),
            };
            let n = theirs(&ga, &gb, Engine::Nauty, timeout)?;
            row.nauty = row.nauty.zip(n).map(|(s, t)| s + t);
            let t = theirs(&ga, &gb, Engine::Traces, timeout)?;
            row.traces = row.traces.zip(t).map(|(s, t)| s + t);
        }
        let k = pairs.len() as f64;
        row.ours /= k;
        row.nauty = row.nauty.map(|s| s / k);
        row.traces = row.traces.map(|s| s / k);
        rows += 1;
        bar.inc(1);
        let base = match (row.nauty, row.traces) {
            (Some(x), Some(y)) => Some(x.min(y)),
            (Some(x), None) | (None, Some(x)) => Some(x),
            (None, None) => None,
        };
        // both engines over the timeout: the ratio is at most ours / timeout
        let (ratio, bound) = match base {
            Some(b) => (row.ours / b.max(1e-9), false),
            None => (row.ours / timeout.as_secs_f64(), true),
        };
        if ratio >= 1.0 {
            all_faster = false;
        }
        if a.json {
            // One JSON Lines record per row; the summary record comes last.
            crate::print_json(
                "bench iso",
                json!({"family": row.family, "size": row.size, "pairs": row.pairs,
                       "catcheck_ms": row.ours * 1e3,
                       "nauty_ms": row.nauty.map(|s| s * 1e3), "traces_ms": row.traces.map(|s| s * 1e3),
                       "ratio": ratio, "ratio_is_upper_bound": bound}),
            )?;
        } else {
            bar.suspend(|| {
                outln!(
                    "{:<24} {:>22} {:>5} {:>12.3} {:>12} {:>12} {:>9}",
                    row.family,
                    row.size,
                    row.pairs,
                    row.ours * 1e3,
                    fmt(row.nauty),
                    fmt(row.traces),
                    if bound {
                        format!("< {ratio:.1e}")
                    } else {
                        format!("{ratio:.3}")
                    }
                )
            })?;
        }
    }
    bar.finish();
    // `row_count` (was `rows`, which is the array of rows in `bench mob`).
    let summary = json!({"row_count": rows, "answers_checked": true,
                         "faster_than_the_better_engine_on_every_row": all_faster, "seed": a.seed});
    if a.json {
        crate::print_json("bench iso", summary)?;
    } else {
        outln!(
            "all answers checked; catcheck faster than the better of nauty and Traces on every row: {all_faster}"
        )?;
    }
    Ok(EXIT_HOLDS)
}
