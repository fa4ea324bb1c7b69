//! `catcheck count`: prints the block model's counts (the work is in `catcheck::count`).
//!
//! Exit statuses: 0 printed; 2 a bad argument, an exact count too large to compute, or an `f64`
//! overflow for a single scale (the request is outside the method's range). With
//! `--all-scales` an `f64` overflow is a cell reading `overflow` (JSON: `null`, listed under
//! `"overflow"`), not an error.

use super::args::{CountArgs, CountMethodArg};
use super::{CliError, EXIT_HOLDS};
use catcheck::count::{
    count_by, BlockModel, Count, CountError, Method, Observer, MAX_EXACT_TOP, MAX_SIZE,
};
use serde_json::{json, Value};
use std::time::Instant;

fn log10_text(c: &Count) -> String {
    let l = c.log10();
    if l.is_finite() {
        format!("{l:.3}")
    } else {
        "-".to_string()
    }
}

fn value_text(c: &Count) -> String {
    match c {
        Count::Exact(d, _) => d.clone(),
        Count::Approx(e) if e.is_exact() => e.to_scientific(),
        Count::Approx(e) => format!("≈{}", e.to_scientific()),
        Count::Overflow(_) => "overflow".to_string(),
    }
}

fn json_value(c: &Count) -> Value {
    match c {
        Count::Exact(d, _) => Value::String(d.clone()),
        Count::Approx(e) => Value::String(e.to_scientific()),
        Count::Overflow(_) => Value::Null,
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

/// Progress on a terminal (a spinner of `catcheck::progress`, started at the first stage the
/// library reports, so that a quick count draws nothing); timings with `CATCHECK_PROFILE` set.
struct Watch {
    profile: bool,
    clock: Instant,
    scale: u32,
    json: bool,
    bar: Option<catcheck::progress::Bar>,
}

impl Watch {
    fn new(model: &BlockModel, json: bool) -> Self {
        Watch {
            profile: std::env::var_os("CATCHECK_PROFILE").is_some(),
            clock: Instant::now(),
            scale: model.scale(),
            json,
            bar: None,
        }
    }
}

impl Observer for Watch {
    fn progress(&mut self, what: &str) {
        match &self.bar {
            Some(b) => b.set_message(what.to_string()),
            None => {
                self.bar = Some(catcheck::progress::Bar::spinner(
                    "catcheck count",
                    what,
                    self.json,
                ))
            }
        }
    }
    fn lap(&mut self, what: &str) {
        // A failed write stops the timings; the last one (after the output) fails the same
        // way and ends the command with status 2.
        if self.profile
            && errln!(
                "catcheck: profile: S = {}: {what}: {:.1} ms",
                self.scale,
                self.clock.elapsed().as_secs_f64() * 1e3
            )
            .is_err()
        {
            self.profile = false;
        }
        self.clock = Instant::now();
    }
    fn done(&mut self) {
        self.bar = None;
    }
    fn time_the_sieve(&self) -> bool {
        self.profile
    }
}

fn compute(model: &BlockModel, method: Method, json: bool) -> Result<(Count, Count), CountError> {
    count_by(model, method, &mut Watch::new(model, json))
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

fn json_row(model: &BlockModel, method: Method, s: &Count, t: &Count) -> String {
    let bound = |c: &Count| match c {
        // The bound of the printed digits (`states`, `transitions`), not only of the estimate.
        Count::Approx(e) => Some(e.printed_rel_bound()),
        _ => None,
    };
    let row = JsonRow {
        n: model.n(),
        scale: model.scale(),
        areas: model.areas(),
        blocks: model.blocks(),
        method: method.name(),
        exact: method == Method::Exact,
        states: json_value(s),
        transitions: json_value(t),
        // Non-finite (the log of a zero count) becomes null.
        log10_states: json!(s.log10()),
        log10_transitions: json!(t.log10()),
        states_relative_error_bound: bound(s),
        transitions_relative_error_bound: bound(t),
        overflow: [("states", s), ("transitions", t)]
            .into_iter()
            .filter(|(_, c)| matches!(c, Count::Overflow(_)))
            .map(|(w, _)| w)
            .collect(),
    };
    // One JSON Lines record per scale (`--all-scales`), or the one document; keys sorted.
    super::json_text("count", &row).unwrap_or_default()
}

fn method_note(method: Method, c: &Count) -> String {
    match (method, c) {
        (Method::Exact, _) => String::new(),
        (_, Count::Approx(e)) if e.is_exact() => "; exact".to_string(),
        (Method::F64, Count::Approx(e)) => {
            format!("; f64 product, relative error ≤ {}", e.bound_text())
        }
        (_, Count::Approx(e)) => format!("; log-gamma, relative error ≤ {}", e.bound_text()),
        _ => String::new(),
    }
}

/// Runs `catcheck count`.
pub fn run(a: CountArgs) -> Result<i32, CliError> {
    let method = method_of(a.method);
    let mut out = String::new();
    if a.all_scales {
        all_scales(&a, method, &mut out)?;
    } else {
        one_scale(&a, method, &mut out)?;
    }
    let clock = Instant::now();
    // A closed standard output is exit status 141 (it was 0 here: the error was dropped).
    let code = super::write_stdout(out.as_bytes())?;
    if code == EXIT_HOLDS && std::env::var_os("CATCHECK_PROFILE").is_some() {
        let ms = clock.elapsed().as_secs_f64() * 1e3;
        errln!("catcheck: profile: writing {} bytes: {ms:.1} ms", out.len())?;
    }
    Ok(code)
}

/// The table of `--all-scales`, appended to `out`.
fn all_scales(a: &CountArgs, method: Method, out: &mut String) -> Result<(), CliError> {
    let max = BlockModel::max_scale(a.n).map_err(|e| describe(&e, a))?;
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
        let model = BlockModel::new(a.n, scale, a.blocks).map_err(|e| describe(&e, a))?;
        let (s, t) = compute(&model, method, a.json).map_err(|e| describe(&e, a))?;
        if a.json {
            out.push_str(&json_row(&model, method, &s, &t));
            out.push('\n');
        } else {
            out.push_str(&format!(
                "{:>3} {:>13} {:>13} {:>14} {:>18}  {}  {}\n",
                scale,
                model.areas(),
                model.blocks(),
                log10_text(&s),
                log10_text(&t),
                value_text(&s),
                value_text(&t)
            ));
        }
    }
    Ok(())
}

/// The counts of one scale, appended to `out`.
fn one_scale(a: &CountArgs, method: Method, out: &mut String) -> Result<(), CliError> {
    let scale = a.scale.unwrap_or(0); // clap requires --scale or --all-scales
    let model = BlockModel::new(a.n, scale, a.blocks).map_err(|e| describe(&e, a))?;
    let (s, t) = compute(&model, method, a.json).map_err(|e| describe(&e, a))?;
    for c in [&s, &t] {
        if let Count::Overflow(l) = c {
            let what = if std::ptr::eq(c, &s) {
                "states"
            } else {
                "transitions"
            };
            let e = CountError::Overflow { what, log10: *l };
            return Err(describe(&e, a));
        }
    }
    if a.json {
        out.push_str(&json_row(&model, method, &s, &t));
        out.push('\n');
    } else {
        let (sa, sk) = model.states_binomial();
        let (f, ta, tk) = model.transitions_binomial();
        let eq = |c: &Count| match c {
            Count::Approx(e) if !e.is_exact() => "≈",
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
            value_text(&s).trim_start_matches('≈'),
            log10_text(&s),
            method_note(method, &s)
        ));
        out.push_str(&format!(
            "transitions = {f}·C({ta}, {tk}) {} {}  (log10 {}{})\n",
            eq(&t),
            value_text(&t).trim_start_matches('≈'),
            log10_text(&t),
            method_note(method, &t)
        ));
    }
    Ok(())
}
