//! `catcheck-bench canon`: canonical-form throughput against nauty's and Traces' canonical
//! labelling (dreadnaut), on the same categories in the same run.
//!
//! Input: every category with `--arrows` arrows (from the enumerator), each with `--copies`
//! random relabellings, plus optionally groups. Each tool partitions the inputs into classes
//! (catcheck by canonical certificate, dreadnaut by its canonical graph, printed in a second,
//! untimed run); the three
//! partitions must agree and have exactly one class per source category, otherwise the
//! benchmark fails with "wrong answer". catcheck's time is in-process on categories in memory; dreadnaut's
//! is the wall time of one process labelling all graphs minus the wall time of a run that only
//! reads the same graphs (start-up and parsing), both measured in the same run.

use crate::args::CanonArgs;
use crate::error::BenchError;
use catcheck::canon::{canonical_form_with_budget, DEFAULT_MAX_NODES};
use catcheck::construct::{cyclic_group, product_group};
use catcheck::core::Category;
use catcheck::enumerate::{enumerate, Options, MAX_ARROWS};
use catcheck::status::EXIT_HOLDS;
use catcheck_gen::nauty::{category_graph, dreadnaut_available, run_dreadnaut, Engine, Mode};
use catcheck_gen::random::{random_relabel, rng};
use std::collections::HashMap;
use std::time::{Duration, Instant};

/// Class ids from keys: inputs with equal keys get the same id (numbered by first occurrence).
fn classes<K: std::hash::Hash + Eq + Clone>(keys: &[K]) -> Vec<usize> {
    let mut m: HashMap<K, usize> = HashMap::new();
    keys.iter()
        .map(|k| {
            let n = m.len();
            *m.entry(k.clone()).or_insert(n)
        })
        .collect()
}

/// Two inputs on which two partitions disagree.
fn first_disagreement(a: &[usize], b: &[usize]) -> (usize, usize) {
    for i in 0..a.len() {
        for j in 0..i {
            if (a[i] == a[j]) != (b[i] == b[j]) {
                return (j, i);
            }
        }
    }
    (0, 0)
}

/// A human line: to standard output, or with `--json` (`$json`) to standard error (standard
/// output is then the one document).
macro_rules! say {
    ($json:expr; $($t:tt)*) => {
        if $json {
            errln!($($t)*)
        } else {
            outln!($($t)*)
        }
    };
}

/// Runs `catcheck-bench canon`.
pub fn run(a: CanonArgs) -> Result<i32, BenchError> {
    if a.arrows > MAX_ARROWS.min(8) {
        return Err(BenchError::Usage(format!(
            "--arrows {}: at most 8 for the benchmark",
            a.arrows
        )));
    }
    let sources = sources(&a)?;
    // Z_d x Z_(n/d) is isomorphic to Z_n when gcd = 1: such sources are not distinct classes.
    let mut rng = rng(a.seed);
    let mut inputs: Vec<(usize, Category)> = Vec::new();
    for (i, (_, c)) in sources.iter().enumerate() {
        inputs.push((i, c.clone()));
        for _ in 0..a.copies {
            inputs.push((i, random_relabel(&mut rng, c).0));
        }
    }
    // With --json the human lines go to standard error: standard output is the one document.
    let json = a.json;
    let n_inputs = inputs.len();
    say!(json;
        "bench canon: {} categories ({} sources with {} arrows{}, {} relabelled copies each)",
        n_inputs,
        sources.len(),
        a.arrows,
        if a.groups_up_to > 1 {
            format!(" and groups up to order {}", a.groups_up_to)
        } else {
            String::new()
        },
        a.copies
    )?;
    // catcheck.
    let t = Instant::now();
    let mut ours = Vec::with_capacity(n_inputs);
    for (_, c) in &inputs {
        let cf = canonical_form_with_budget(c, DEFAULT_MAX_NODES)
            .map_err(|e| BenchError::Library(format!("canonical form failed: {e}")))?;
        ours.push(cf);
    }
    let ours_time = t.elapsed();
    for (cf, (_, c)) in ours.iter().zip(&inputs) {
        cf.verify(c).map_err(|e| {
            BenchError::WrongAnswer(format!("canonical relabelling rejected by the core: {e}"))
        })?;
    }
    let ours_classes = classes(
        &ours
            .iter()
            .map(|c| c.certificate.clone())
            .collect::<Vec<_>>(),
    );
    // The expected partition: by source, except sources that are isomorphic (groups) merge.
    let src_forms: Vec<Vec<u32>> = sources
        .iter()
        .map(|(_, c)| {
            canonical_form_with_budget(c, DEFAULT_MAX_NODES)
                .map(|f| f.certificate)
                .map_err(|e| BenchError::Library(format!("canonical form failed: {e}")))
        })
        .collect::<Result<_, _>>()?;
    let expected = classes(
        &inputs
            .iter()
            .map(|(i, _)| src_forms[*i].clone())
            .collect::<Vec<_>>(),
    );
    if ours_classes != expected {
        return Err(BenchError::WrongAnswer(
            "a relabelled copy got a canonical form different from its source's".into(),
        ));
    }
    let n_classes = ours_classes.iter().max().map(|&m| m + 1).unwrap_or(0);
    let per = |d: std::time::Duration| d.as_secs_f64() * 1e6 / n_inputs.max(1) as f64;
    say!(json;
        "{:<28} {:>10} {:>14} {:>9}",
        "tool",
        "total s",
        "µs/category",
        "vs catcheck"
    )?;
    say!(json;
        "{:<28} {:>10.4} {:>14.2} {:>9}",
        "catcheck canon (in memory)",
        ours_time.as_secs_f64(),
        per(ours_time),
        "1.00"
    )?;
    let mut json_tools = serde_json::Map::new();
    json_tools.insert(
        "catcheck".into(),
        serde_json::json!({"seconds": ours_time.as_secs_f64(), "us_per_category": per(ours_time)}),
    );
    let skipped = baselines(&a, &inputs, &sources, &expected, ours_time, &mut json_tools)?;
    say!(json;
        "answers checked: {n_classes} classes; catcheck{} agree{}, and every relabelling is re-checked by the core",
        if skipped.is_none() { ", nauty and Traces" } else { "" },
        if skipped.is_none() { "" } else { "s with the sources" }
    )?;
    if a.json {
        // `class_count` (was `classes`, which is the list of classes in `catcheck skeleton`).
        crate::print_json(
            "bench canon",
            serde_json::json!({"inputs": n_inputs, "class_count": n_classes, "tools": json_tools,
                "skipped": skipped, "agree": true}),
        )?;
    }
    Ok(EXIT_HOLDS)
}

/// The source categories: every category with `--arrows` arrows (from the enumerator), then
/// the abelian groups `Z_n` and `Z_d x Z_(n/d)` up to `--groups-up-to`.
fn sources(a: &CanonArgs) -> Result<Vec<(String, Category)>, BenchError> {
    let mut sources: Vec<(String, Category)> = Vec::new();
    let mut invalid = None;
    enumerate(
        &Options {
            arrows: a.arrows,
            objects: None,
            skeletal: false,
        },
        &mut |f| match f.category() {
            Ok(c) => sources.push((format!("n{}#{}", a.arrows, sources.len()), c)),
            Err(e) => invalid = Some(e.to_string()),
        },
    );
    if let Some(e) = invalid {
        return Err(BenchError::Library(e));
    }
    let library = |e: catcheck::construct::ConstructError| BenchError::Library(e.to_string());
    for n in 2..=a.groups_up_to {
        sources.push((format!("Z{n}"), cyclic_group(n).map_err(library)?));
        for d in 2..n {
            if n % d == 0 && d <= n / d {
                let g = product_group(d, n / d).map_err(library)?;
                sources.push((format!("Z{d}xZ{}", n / d), g));
            }
        }
    }
    Ok(sources)
}

/// nauty and Traces (dreadnaut) on the same inputs, when it is installed: their classes must
/// be `expected`; their net times (a run that only reads the graphs subtracted) are printed
/// and recorded in `json_tools`. Returns why they were skipped, if they were.
fn baselines(
    a: &CanonArgs,
    inputs: &[(usize, Category)],
    sources: &[(String, Category)],
    expected: &[usize],
    ours_time: Duration,
    json_tools: &mut serde_json::Map<String, serde_json::Value>,
) -> Result<Option<String>, BenchError> {
    let json = a.json;
    let n_inputs = inputs.len();
    let per = |d: Duration| d.as_secs_f64() * 1e6 / n_inputs.max(1) as f64;
    let mut skipped = None;
    match dreadnaut_available(&a.dreadnaut) {
        Err(why) => {
            say!(json; "nauty and Traces skipped: {why}")?;
            skipped = Some(why.to_string());
        }
        Ok(()) => {
            let t = Instant::now();
            let graphs: Vec<_> = inputs.iter().map(|(_, c)| category_graph(c)).collect();
            let enc = t.elapsed();
            let vertices: usize = graphs.iter().map(|g| g.n).sum();
            let (_, reading) = run_dreadnaut(&a.dreadnaut, &graphs, Engine::DenseNauty, Mode::Read)
                .map_err(|e| BenchError::Baseline(e.to_string()))?;
            for (name, alg) in [("nauty", Engine::DenseNauty), ("Traces", Engine::Traces)] {
                let (_, d) = run_dreadnaut(&a.dreadnaut, &graphs, alg, Mode::Label)
                    .map_err(|e| BenchError::Baseline(e.to_string()))?;
                let (hashes, _) = run_dreadnaut(&a.dreadnaut, &graphs, alg, Mode::Canonical)
                    .map_err(|e| BenchError::Baseline(e.to_string()))?;
                let theirs = classes(&hashes);
                if theirs != expected {
                    let (i, j) = first_disagreement(&theirs, expected);
                    return Err(BenchError::WrongAnswer(format!(
                        "{name}'s classes differ from catcheck's canonical forms: inputs {} and {} (sources {} and {}) are {} by {name} and {} by catcheck",
                        i, j, sources[inputs[i].0].0, sources[inputs[j].0].0,
                        if theirs[i] == theirs[j] { "isomorphic" } else { "not isomorphic" },
                        if expected[i] == expected[j] { "isomorphic" } else { "not isomorphic" },
                    )));
                }
                let net = d.saturating_sub(reading);
                say!(json;
                    "{:<28} {:>10.4} {:>14.2} {:>9.2}",
                    format!("{name} (dreadnaut, net)"),
                    net.as_secs_f64(),
                    per(net),
                    net.as_secs_f64() / ours_time.as_secs_f64().max(1e-9)
                )?;
                json_tools.insert(
                    name.to_lowercase(),
                    serde_json::json!({"seconds": net.as_secs_f64(), "gross_seconds": d.as_secs_f64(), "reading_seconds": reading.as_secs_f64(),
                        "us_per_category": per(net)}),
                );
            }
            say!(json;
                "(graphs: {} vertices in all, encoded in {:.4} s, not counted; net = dreadnaut's wall time minus a run that only reads the same graphs, {:.4} s)",
                vertices,
                enc.as_secs_f64(),
                reading.as_secs_f64()
            )?;
        }
    }
    Ok(skipped)
}
