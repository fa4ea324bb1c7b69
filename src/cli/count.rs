//! `catcheck count`: prints the block model's counts (the work is in `catcheck::count`).
//!
//! Exit statuses: 0 printed; 2 a bad argument, an exact count too large to compute, or an `f64`
//! overflow for a single scale (the request is outside the method's range). With
//! `--all-scales` an `f64` overflow is a cell reading `overflow` (JSON: `null`, listed under
//! `"overflow"`), not an error.

use super::args::{CountArgs, CountMethodArg};
use super::{CliError, EXIT_HOLDS};
use catcheck::count::primes::primes_up_to;
use catcheck::count::{
    binomial, f64_states, f64_transitions, lgamma_counts, log10_natural, transitions_from_states,
    BlockModel, CountError, Estimate, ExactCounts, Method, MAX_EXACT_TOP, MAX_SIZE,
};
use serde_json::{json, Value};
use std::io::Write;
use std::time::Instant;

/// One count as printed.
enum Cell {
    /// Exact decimal digits.
    Exact(String, f64),
    /// An estimate.
    Approx(Estimate),
    /// The `f64` method overflowed.
    Overflow(f64),
}

impl Cell {
    fn log10(&self) -> f64 {
        match self {
            Cell::Exact(_, l) | Cell::Overflow(l) => *l,
            Cell::Approx(e) => e.log10(),
        }
    }

    fn log10_text(&self) -> String {
        let l = self.log10();
        if l.is_finite() {
            format!("{l:.3}")
        } else {
            "-".to_string()
        }
    }

    fn value_text(&self) -> String {
        match self {
            Cell::Exact(d, _) => d.clone(),
            Cell::Approx(e) if e.is_exact() => e.to_scientific(),
            Cell::Approx(e) => format!("≈{}", e.to_scientific()),
            Cell::Overflow(_) => "overflow".to_string(),
        }
    }

    fn json_value(&self) -> Value {
        match self {
            Cell::Exact(d, _) => Value::String(d.clone()),
            Cell::Approx(e) => Value::String(e.to_scientific()),
            Cell::Overflow(_) => Value::Null,
        }
    }
}

fn method_of(m: CountMethodArg) -> Method {
    match m {
        CountMethodArg::Exact => Method::Exact,
        CountMethodArg::F64 => Method::F64,
        CountMethodArg::Lgamma => Method::Lgamma,
    }
}

/// The command-line message for a refusal of the library, naming the flag.
fn describe(e: &CountError, a: &CountArgs) -> CliError {
    CliError(match e {
        CountError::ZeroPixels => "--n 0: must be a positive power of two".to_string(),
        CountError::NotPowerOfTwo { n } => format!("--n {n}: not a power of two"),
        CountError::TooManyPixels { n } => {
            format!("--n {n}: too large (at most 2^40 = {MAX_SIZE})")
        }
        CountError::ScaleOutOfRange { scale, max } => format!(
            "--scale {scale}: out of range for --n {} (0 ..= log2 N = {max})",
            a.n
        ),
        CountError::TooManyBlocks { blocks } => {
            format!("--blocks {blocks}: too large (at most 2^40 = {MAX_SIZE})")
        }
        CountError::TooLargeForExact { top } => format!(
            "--method exact: B + M - 1 = {top} is too large to count exactly (at most 2^27 = \
             {MAX_EXACT_TOP}); use --method lgamma"
        ),
        CountError::Overflow { what, log10 } => format!(
            "--method f64: overflow: the {what} count is about 10^{log10:.1}, beyond the largest \
             f64 (about 1.8e308); use --method exact or --method lgamma"
        ),
        other => other.to_string(),
    })
}

fn progress(msg: &str) {
    catcheck::status::line("catcheck: count", msg);
}

/// Both counts of one model by one method.
fn compute(model: &BlockModel, method: Method) -> Result<(Cell, Cell), CountError> {
    Ok(match method {
        Method::Exact => {
            let (a, k) = model.states_binomial();
            if a > MAX_EXACT_TOP {
                return Err(CountError::TooLargeForExact { top: a });
            }
            let big = a >= 1 << 16;
            let profile = std::env::var_os("CATCHECK_PROFILE").is_some();
            let mut clock = Instant::now();
            let mut lap = |what: &str| {
                if profile {
                    eprintln!(
                        "catcheck: profile: S = {}: {what}: {:.1} ms",
                        model.scale(),
                        clock.elapsed().as_secs_f64() * 1e3
                    );
                }
                clock = Instant::now();
            };
            if profile {
                std::hint::black_box(primes_up_to(a));
                lap("sieve alone (repeated inside the binomial)");
            }
            if big {
                progress(&format!("S = {}: C({a}, {k}): product tree", model.scale()));
            }
            let states = binomial(a, k);
            lap("states: sieve, exponents, product tree");
            let transitions = transitions_from_states(model, &states);
            lap("transitions: exact division");
            let c = ExactCounts {
                states,
                transitions,
            };
            if big {
                progress(&format!("S = {}: C({a}, {k}): to decimal", model.scale()));
            }
            let (s, t) = c.to_decimal();
            lap("decimal conversion of both (two threads)");
            if big {
                catcheck::status::clear();
            }
            (
                Cell::Exact(s, log10_natural(&c.states)),
                Cell::Exact(t, log10_natural(&c.transitions)),
            )
        }
        Method::F64 => {
            let cell = |r: Result<Estimate, CountError>| match r {
                Ok(e) => Ok(Cell::Approx(e)),
                Err(CountError::Overflow { log10, .. }) => Ok(Cell::Overflow(log10)),
                Err(e) => Err(e),
            };
            (cell(f64_states(model))?, cell(f64_transitions(model))?)
        }
        Method::Lgamma => {
            let c = lgamma_counts(model);
            (Cell::Approx(c.states), Cell::Approx(c.transitions))
        }
    })
}

/// One line of `--json` output (fields in this order).
#[derive(serde::Serialize)]
struct JsonRow {
    n: u64,
    scale: u32,
    areas: u64,
    blocks: u64,
    method: &'static str,
    exact: bool,
    states: Value,
    transitions: Value,
    log10_states: Value,
    log10_transitions: Value,
    #[serde(skip_serializing_if = "Option::is_none")]
    states_relative_error_bound: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    transitions_relative_error_bound: Option<f64>,
    #[serde(skip_serializing_if = "Vec::is_empty")]
    overflow: Vec<&'static str>,
}

fn json_row(model: &BlockModel, method: Method, s: &Cell, t: &Cell) -> String {
    let bound = |c: &Cell| match c {
        Cell::Approx(e) => Some(e.rel_bound()),
        _ => None,
    };
    let row = JsonRow {
        n: model.n(),
        scale: model.scale(),
        areas: model.areas(),
        blocks: model.blocks(),
        method: method.name(),
        exact: method == Method::Exact,
        states: s.json_value(),
        transitions: t.json_value(),
        // Non-finite (the log of a zero count) becomes null.
        log10_states: json!(s.log10()),
        log10_transitions: json!(t.log10()),
        states_relative_error_bound: bound(s),
        transitions_relative_error_bound: bound(t),
        overflow: [("states", s), ("transitions", t)]
            .into_iter()
            .filter(|(_, c)| matches!(c, Cell::Overflow(_)))
            .map(|(w, _)| w)
            .collect(),
    };
    serde_json::to_string(&row).unwrap_or_default()
}

fn method_note(method: Method, c: &Cell) -> String {
    match (method, c) {
        (Method::Exact, _) => String::new(),
        (_, Cell::Approx(e)) if e.is_exact() => "; exact".to_string(),
        (Method::F64, Cell::Approx(e)) => {
            format!("; f64 product, relative error ≤ {:.1e}", e.rel_bound())
        }
        (_, Cell::Approx(e)) => format!("; log-gamma, relative error ≤ {:.1e}", e.rel_bound()),
        _ => String::new(),
    }
}

/// Runs `catcheck count`.
pub fn run(a: CountArgs) -> Result<i32, CliError> {
    let method = method_of(a.method);
    let mut out = String::new();
    if a.all_scales {
        let max = BlockModel::max_scale(a.n).map_err(|e| describe(&e, &a))?;
        let b = match a.blocks {
            Some(b) => format!("B = {b} blocks"),
            None => "B = M blocks".to_string(),
        };
        if !a.json {
            out.push_str(&format!(
                "N = {} pixels, {b}, method {}\n{:>3} {:>13} {:>13} {:>14} {:>18}  {}  {}\n",
                a.n,
                method.name(),
                "S",
                "M",
                "B",
                "log10(states)",
                "log10(transitions)",
                "states",
                "transitions"
            ));
        }
        for scale in 0..=max {
            let model = BlockModel::new(a.n, scale, a.blocks).map_err(|e| describe(&e, &a))?;
            let (s, t) = compute(&model, method).map_err(|e| describe(&e, &a))?;
            if a.json {
                out.push_str(&json_row(&model, method, &s, &t));
                out.push('\n');
            } else {
                out.push_str(&format!(
                    "{:>3} {:>13} {:>13} {:>14} {:>18}  {}  {}\n",
                    scale,
                    model.areas(),
                    model.blocks(),
                    s.log10_text(),
                    t.log10_text(),
                    s.value_text(),
                    t.value_text()
                ));
            }
        }
    } else {
        let scale = a.scale.unwrap_or(0); // clap requires --scale or --all-scales
        let model = BlockModel::new(a.n, scale, a.blocks).map_err(|e| describe(&e, &a))?;
        let (s, t) = compute(&model, method).map_err(|e| describe(&e, &a))?;
        for c in [&s, &t] {
            if let Cell::Overflow(l) = c {
                let what = if std::ptr::eq(c, &s) {
                    "states"
                } else {
                    "transitions"
                };
                let e = CountError::Overflow { what, log10: *l };
                return Err(describe(&e, &a));
            }
        }
        if a.json {
            out.push_str(&json_row(&model, method, &s, &t));
            out.push('\n');
        } else {
            let (sa, sk) = model.states_binomial();
            let (f, ta, tk) = model.transitions_binomial();
            let eq = |c: &Cell| match c {
                Cell::Approx(e) if !e.is_exact() => "≈",
                _ => "=",
            };
            out.push_str(&format!(
                "N = {} pixels, scale S = {}: M = {} areas, B = {} blocks; method {}\n",
                model.n(),
                model.scale(),
                model.areas(),
                model.blocks(),
                method.name()
            ));
            out.push_str(&format!(
                "states      = C({sa}, {sk}) {} {}  (log10 {}{})\n",
                eq(&s),
                s.value_text().trim_start_matches('≈'),
                s.log10_text(),
                method_note(method, &s)
            ));
            out.push_str(&format!(
                "transitions = {f}·C({ta}, {tk}) {} {}  (log10 {}{})\n",
                eq(&t),
                t.value_text().trim_start_matches('≈'),
                t.log10_text(),
                method_note(method, &t)
            ));
        }
    }
    let clock = Instant::now();
    let stdout = std::io::stdout();
    let mut lock = stdout.lock();
    match lock.write_all(out.as_bytes()).and_then(|_| lock.flush()) {
        Ok(()) => {
            if std::env::var_os("CATCHECK_PROFILE").is_some() {
                let ms = clock.elapsed().as_secs_f64() * 1e3;
                eprintln!("catcheck: profile: writing {} bytes: {ms:.1} ms", out.len());
            }
            Ok(EXIT_HOLDS)
        }
        Err(e) if e.kind() == std::io::ErrorKind::BrokenPipe => Ok(EXIT_HOLDS),
        Err(e) => Err(CliError(format!("writing the output: {e}"))),
    }
}
