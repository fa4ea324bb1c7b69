//! `catcheck-bench axioms`: the axiom check on large explicit categories with both
//! associativity methods, timed in the same run; asserts that both accept.

use crate::args::AxiomsArgs;
use crate::error::BenchError;
use catcheck::construct;
use catcheck::core::axioms::{check_category, AssocMethod};
use catcheck::core::explicit::FiniteCategory;
use catcheck::progress::Bar;
use catcheck::status::EXIT_HOLDS;
use catcheck_gen::families::grid;
use serde_json::json;
use std::time::Instant;

/// The number of composable triples of `c`.
fn triples(c: &FiniteCategory) -> u128 {
    let mut t = 0u128;
    for f in c.arrows() {
        for &g in c.outgoing(c.cod(f)) {
            t += c.outgoing(c.cod(g)).len() as u128;
        }
    }
    t
}

fn time(c: &FiniteCategory, m: AssocMethod) -> (f64, bool) {
    let t = Instant::now();
    let ok = check_category(c, m, 1).is_valid();
    (t.elapsed().as_secs_f64(), ok)
}

/// Runs the benchmark.
pub fn run(a: AxiomsArgs) -> Result<i32, BenchError> {
    let mut cases: Vec<(String, FiniteCategory)> = Vec::new();
    for g in &a.groups {
        let (n, m) = g
            .split_once('x')
            .and_then(|(n, m)| Some((n.parse::<usize>().ok()?, m.parse::<usize>().ok()?)))
            .filter(|&(n, m)| n > 0 && m > 0 && n * m <= 10_000)
            .ok_or_else(|| {
                BenchError::Usage(format!("--groups {g}: expected NxM with 1 <= N*M <= 10000"))
            })?;
        cases.push((
            format!("Z{n} x Z{m}"),
            construct::product_group(n, m)
                .map_err(|e| BenchError::Library(e.to_string()))?
                .into_table(),
        ));
    }
    for &n in &a.posets {
        if n == 0 || n > 2000 {
            return Err(BenchError::Usage(format!(
                "--posets {n}: expected 1..=2000"
            )));
        }
        // The chain of n elements and a grid of about n elements.
        let k = (1..=n)
            .filter(|k| n % k == 0 && k * k <= n)
            .max()
            .unwrap_or(1);
        for (label, p) in [
            (format!("chain {n}"), grid(1, n)),
            (format!("grid {k}x{}", n / k), grid(k, n / k)),
        ] {
            let c = construct::from_preorder(&p)
                .map_err(|e| BenchError::Library(format!("{label}: {e}")))?;
            cases.push((label, c.into_table()));
        }
    }
    if !a.json {
        outln!(
            "{:<16} {:>8} {:>14} {:>14} {:>12} {:>12} {:>8}",
            "category",
            "arrows",
            "pairs",
            "triples",
            "reference s",
            "light s",
            "ratio"
        )?;
    }
    let bar = Bar::new(
        "catcheck-bench axioms",
        "",
        cases.len() as u64,
        "categories",
        a.json,
    );
    for (name, c) in cases {
        bar.set_message(format!("{name}, {} arrows", c.n_arrows()));
        let t = triples(&c);
        let (tl, okl) = time(&c, AssocMethod::Generators);
        let reference =
            (t <= a.max_reference_triples as u128).then(|| time(&c, AssocMethod::Reference));
        if !okl || reference.map(|r| !r.1).unwrap_or(false) {
            return Err(BenchError::WrongAnswer(format!(
                "a valid category was rejected: {name}"
            )));
        }
        let ratio = reference.map(|(tr, _)| tr / tl);
        if a.json {
            // One JSON Lines record per case; `arrows` is a decimal string, as everywhere.
            crate::print_json(
                "bench axioms",
                json!({"category": name, "arrows": c.n_arrows().to_string(),
                       "pairs": c.n_composable_pairs(),
                       "triples": t.to_string(), "reference_seconds": reference.map(|r| r.0),
                       "light_seconds": tl, "ratio": ratio, "accepted": true}),
            )?;
        } else {
            let rs = reference
                .map(|r| format!("{:.3}", r.0))
                .unwrap_or_else(|| "skipped".into());
            let ra = ratio
                .map(|r| format!("{r:.1}x"))
                .unwrap_or_else(|| "-".into());
            bar.suspend(|| {
                outln!(
                    "{:<16} {:>8} {:>14} {:>14} {:>12} {:>12.4} {:>8}",
                    name,
                    c.n_arrows(),
                    c.n_composable_pairs(),
                    t,
                    rs,
                    tl,
                    ra
                )
            })?;
        }
        bar.inc(1);
    }
    bar.finish();
    if !a.json {
        outln!("both methods accepted every category; \"skipped\": more triples than --max-reference-triples")?;
    }
    Ok(EXIT_HOLDS)
}
