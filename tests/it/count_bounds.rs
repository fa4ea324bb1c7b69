//! The approximate methods of `catcheck count` keep their promise. The value
//! printed (after rounding to the printed digits) is within the printed relative-error bound of
//! the exact count, checked in exact rational arithmetic against the exact method (big integers,
//! `catcheck::count::binomial`) over random `(N, S, B)`, including huge `N` with few areas or
//! few blocks, where the exact count is cheap.

use catcheck::count::{
    closed, f64_states, f64_transitions, lgamma_counts, BlockModel, Estimate, MAX_SIZE,
};
use catcheck_gen::cli::run;
use malachite_base::num::arithmetic::traits::Pow;
use malachite_nz::natural::Natural;
use proptest::prelude::*;

const EXE: &str = env!("CARGO_BIN_EXE_catcheck");

/// A non-negative rational `num / den`.
#[derive(Debug, Clone)]
struct Rat {
    num: Natural,
    den: Natural,
}

fn pow10(e: u64) -> Natural {
    Natural::from(10u64).pow(e)
}

/// A decimal number as printed: `1.921541e17`, `6435`, `3.0e-8`.
fn decimal(text: &str) -> Rat {
    let (mant, exp) = text.split_once('e').unwrap_or((text, "0"));
    let exp: i64 = exp
        .parse()
        .unwrap_or_else(|_| panic!("exponent of {text:?}"));
    let (int, frac) = mant.split_once('.').unwrap_or((mant, ""));
    let digits: Natural = format!("{int}{frac}")
        .parse()
        .unwrap_or_else(|_| panic!("digits of {text:?}"));
    let k = exp - frac.len() as i64;
    if k >= 0 {
        Rat {
            num: digits * pow10(k as u64),
            den: Natural::from(1u64),
        }
    } else {
        Rat {
            num: digits,
            den: pow10(k.unsigned_abs()),
        }
    }
}

/// A finite non-negative `f64`, exactly.
fn binary(x: f64) -> Rat {
    assert!(x.is_finite() && x >= 0.0, "{x}");
    let bits = x.to_bits();
    let biased = ((bits >> 52) & 0x7ff) as i64;
    let frac = bits & ((1u64 << 52) - 1);
    let (m, e) = if biased == 0 {
        (frac, -1074)
    } else {
        (frac | 1 << 52, biased - 1075)
    };
    if e >= 0 {
        Rat {
            num: Natural::from(m) << (e as u64),
            den: Natural::from(1u64),
        }
    } else {
        Rat {
            num: Natural::from(m),
            den: Natural::from(1u64) << e.unsigned_abs(),
        }
    }
}

/// `|printed - exact| ≤ bound · exact`, exactly.
fn within(printed: &Rat, bound: &Rat, exact: &Natural) -> bool {
    // |pn/pd - x| ≤ (bn/bd)·x  ⇔  |pn - x·pd|·bd ≤ bn·x·pd
    let xpd = exact * &printed.den;
    let diff = if printed.num >= xpd {
        &printed.num - &xpd
    } else {
        &xpd - &printed.num
    };
    diff * &bound.den <= &bound.num * xpd
}

/// The relative error of the printed value, for messages.
fn error_of(printed: &Rat, exact: &Natural) -> f64 {
    let p = f64::try_from(&printed.num).unwrap_or(f64::NAN)
        / f64::try_from(&printed.den).unwrap_or(f64::NAN);
    // Good enough for a message (the check itself is exact).
    let x: f64 = exact.to_string().parse().unwrap_or(f64::NAN);
    (p / x - 1.0).abs()
}

/// Checks one estimate's printed value against both printed forms of its bound.
fn check(what: &str, e: &Estimate, exact: &Natural) -> Result<(), String> {
    let text = e.to_scientific();
    let p = decimal(&text);
    let b = e.printed_rel_bound();
    if !within(&p, &binary(b), exact) {
        return Err(format!(
            "{what}: printed {text} is {:e} from the exact value, above its bound {b:e}",
            error_of(&p, exact)
        ));
    }
    let bt = e.bound_text();
    if !within(&p, &decimal(&bt), exact) {
        return Err(format!(
            "{what}: printed {text} is {:e} from the exact value, above the printed bound {bt}",
            error_of(&p, exact)
        ));
    }
    // The estimate itself within its own (internal) bound, too.
    let err = e.relative_error(exact);
    if err > e.rel_bound() {
        return Err(format!(
            "{what}: the estimate is {err:e} off, above its bound {:e}",
            e.rel_bound()
        ));
    }
    Ok(())
}

/// Whether the exact counts are cheap: few factors (huge `N` with few areas or blocks), or a
/// small binomial top.
fn cheap(model: &BlockModel) -> bool {
    let (a, k) = model.states_binomial();
    k.min(a - k) <= 3000 || a <= 1 << 17
}

fn exact(model: &BlockModel) -> (Natural, Natural) {
    (
        closed::states(model.areas(), model.blocks()),
        closed::transitions(model.areas(), model.blocks()),
    )
}

fn check_model(model: &BlockModel) -> Result<(), String> {
    let (xs, xt) = exact(model);
    let name = format!(
        "N = {} S = {} B = {}",
        model.n(),
        model.scale(),
        model.blocks()
    );
    let lg = lgamma_counts(model);
    check(&format!("lgamma states, {name}"), &lg.states, &xs)?;
    check(&format!("lgamma transitions, {name}"), &lg.transitions, &xt)?;
    if let Ok(s) = f64_states(model) {
        check(&format!("f64 states, {name}"), &s, &xs)?;
    }
    if let Ok(t) = f64_transitions(model) {
        check(&format!("f64 transitions, {name}"), &t, &xt)?;
    }
    Ok(())
}

/// `(N, S, B)` with a cheap exact count: few areas and any blocks up to 2^40, any areas and few
/// blocks, or everything moderate.
fn models() -> impl Strategy<Value = BlockModel> {
    let any_blocks = prop_oneof![
        Just(None),
        (0u64..100).prop_map(Some),
        (0u64..=MAX_SIZE).prop_map(Some),
        Just(Some(MAX_SIZE)),
    ];
    prop_oneof![
        (0u32..=40, 0u32..=11, any_blocks).prop_map(|(e, j, b)| (1u64 << e, e - j.min(e), b)),
        (0u32..=40, 0.0f64..=1.0, 0u64..=3000).prop_map(|(e, f, b)| (
            1u64 << e,
            (f * e as f64) as u32,
            Some(b)
        )),
        (0u32..=16, 0.0f64..=1.0, proptest::option::of(0u64..=65536)).prop_map(|(e, f, b)| (
            1u64 << e,
            (f * e as f64) as u32,
            b
        )),
    ]
    .prop_map(|(n, s, b)| BlockModel::new(n, s, b).expect("valid by construction"))
    .prop_filter("exact count cheap", cheap)
}

/// The two cases once wrong, the largest few-area and few-block models, and every scale of
/// N = 1024 and N = 2^16.
#[test]
fn corner_cases_keep_the_printed_bound() {
    let mut models = vec![
        BlockModel::new(1 << 40, 39, Some(1 << 40)).unwrap(),
        BlockModel::new(1 << 40, 20, Some(3)).unwrap(),
        BlockModel::new(1 << 40, 40, Some(1 << 40)).unwrap(),
        BlockModel::new(1 << 40, 0, Some(1)).unwrap(),
        BlockModel::new(1 << 40, 0, Some(2)).unwrap(),
        BlockModel::new(1 << 40, 0, Some(14)).unwrap(),
        BlockModel::new(1 << 40, 0, Some(15)).unwrap(),
        BlockModel::new(1 << 40, 0, Some(3000)).unwrap(),
        BlockModel::new(1 << 40, 29, Some(1 << 40)).unwrap(),
        BlockModel::new(1 << 40, 30, None).unwrap(),
    ];
    for e in [10u32, 16] {
        for s in 0..=e {
            models.push(BlockModel::new(1 << e, s, None).unwrap());
        }
    }
    for m in &models {
        if let Err(e) = check_model(m) {
            panic!("{e}");
        }
    }
}

/// The log-gamma bound stays useful at every size: below 5e-3 even at the largest model
/// (N = B = 2^40 at scale 0, a logarithm of 1.5e12 whose own ulp is 2.4e-4), below 1e-12 for
/// counts of up to 10^100.
#[test]
fn lgamma_bounds_are_small() {
    let lg = lgamma_counts(&BlockModel::new(1 << 40, 0, None).unwrap());
    for e in [lg.states, lg.transitions] {
        assert!(e.printed_rel_bound() < 5e-3, "{}", e.printed_rel_bound());
    }
    for s in 0..=40 {
        for b in [None, Some(1), Some(7), Some(1 << 20)] {
            let m = BlockModel::new(1 << 40, s, b).unwrap();
            let lg = lgamma_counts(&m);
            for e in [lg.states, lg.transitions] {
                if e.log10() < 100.0 {
                    assert!(e.printed_rel_bound() < 1e-12, "S = {s} B = {b:?}: {e:?}");
                }
            }
        }
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(400))]
    /// Random models: both approximate methods, both counts, the printed value within the
    /// printed bound of the exact value (and the estimate within its own bound).
    #[test]
    fn printed_values_within_printed_bounds(model in models()) {
        if let Err(e) = check_model(&model) {
            prop_assert!(false, "{}", e);
        }
    }
}

/// The value and the bound of one line of `catcheck count`'s text output:
/// `states      = C(a, k) ≈ VALUE  (log10 L; METHOD, relative error ≤ BOUND)`.
fn parse_line(line: &str) -> (String, String) {
    let value = line
        .split_once(" ≈ ")
        .and_then(|(_, r)| r.split_whitespace().next())
        .unwrap_or_else(|| panic!("no value in {line:?}"));
    let bound = line
        .split_once("relative error ≤ ")
        .and_then(|(_, r)| r.strip_suffix(')'))
        .unwrap_or_else(|| panic!("no bound in {line:?}"));
    (value.to_string(), bound.to_string())
}

/// The command line, text and JSON, against the exact value: the two cases once wrong and random
/// models.
fn check_cli(model: &BlockModel, method: &str) -> Result<(), String> {
    let (n, s, b) = (
        model.n().to_string(),
        model.scale().to_string(),
        model.blocks().to_string(),
    );
    let args = [
        "count", "--n", &n, "--scale", &s, "--blocks", &b, "--method", method,
    ];
    let (xs, xt) = exact(model);
    let (code, out, err) = run(EXE, &args);
    if code == 2 && method == "f64" && err.contains("overflow") {
        return Ok(());
    }
    if code != 0 {
        return Err(format!("{args:?}: exit {code}: {err}"));
    }
    for (line, x) in out.lines().skip(1).zip([&xs, &xt]) {
        if !line.contains(" ≈ ") {
            continue; // exact: `= 1`, `= 0`
        }
        let (v, bound) = parse_line(line);
        let p = decimal(&v);
        if !within(&p, &decimal(&bound), x) {
            return Err(format!(
                "{args:?}: printed {v} is {:e} from the exact value, above the printed bound {bound}",
                error_of(&p, x)
            ));
        }
    }
    let mut json_args = args.to_vec();
    json_args.push("--json");
    let (code, out, err) = run(EXE, &json_args);
    if code != 0 {
        return Err(format!("{json_args:?}: exit {code}: {err}"));
    }
    let v: serde_json::Value = serde_json::from_str(out.trim()).map_err(|e| e.to_string())?;
    for (key, x) in [("states", &xs), ("transitions", &xt)] {
        let Some(bound) = v[format!("{key}_relative_error_bound")].as_f64() else {
            continue; // exact
        };
        let text = v[key].as_str().ok_or("value not a string")?;
        let p = decimal(text);
        if !within(&p, &binary(bound), x) {
            return Err(format!(
                "{json_args:?}: {key} {text} is {:e} from the exact value, above the bound {bound:e}",
                error_of(&p, x)
            ));
        }
    }
    Ok(())
}

/// The two cases once wrong: `--scale 39 --blocks 2^40` printed 1e12 (≤ 6.7e-2) against
/// 1,099,511,627,777 (9.05% away); `--scale 20 --blocks 3` printed 1.921541e17 (≤ 3.0e-8)
/// against 192154133857304576 (1.8e-7 away).
#[test]
fn cli_issue_cases() {
    for (s, b) in [(39, 1u64 << 40), (20, 3)] {
        let model = BlockModel::new(1 << 40, s, Some(b)).unwrap();
        for method in ["lgamma", "f64"] {
            if let Err(e) = check_cli(&model, method) {
                panic!("{e}");
            }
        }
    }
    let (code, out, _) = run(
        EXE,
        &[
            "count",
            "--n",
            "1099511627776",
            "--scale",
            "39",
            "--blocks",
            "1099511627776",
            "--method",
            "lgamma",
        ],
    );
    assert_eq!(code, 0);
    assert!(out.contains("≈ 1.09951162777"), "{out}");
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(40))]
    /// The command line on random models, both methods, text and JSON.
    #[test]
    fn cli_printed_values_within_printed_bounds(model in models(), f64_method in any::<bool>()) {
        let method = if f64_method { "f64" } else { "lgamma" };
        if let Err(e) = check_cli(&model, method) {
            prop_assert!(false, "{}", e);
        }
    }
}
