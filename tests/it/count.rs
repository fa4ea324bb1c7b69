//! `catcheck count`: the closed forms against enumeration, the paper's figures, where the
//! approximate methods break, and the command line.
//!
//! Heavy cases (`N = 2^20` exactly, Python at large sizes) run only with `CATCHECK_HEAVY=1`.

use catcheck::count::brute::enumerate;
use catcheck::count::{
    binomial, closed, exact_counts, f64_counts, f64_states, f64_transitions, lgamma_counts,
    log10_natural, BlockModel, CountError,
};
use malachite_nz::natural::Natural;
use proptest::prelude::*;
use std::process::Command;

fn heavy() -> bool {
    std::env::var("CATCHECK_HEAVY").is_ok_and(|v| v == "1")
}

fn nat(x: u64) -> Natural {
    Natural::from(x)
}

// ---------------------------------------------------------------- closed forms vs enumeration

/// Every `(M, B)` with at most 60,000 arrangements and `M, B ≤ 40`: the closed forms equal the
/// enumeration, and no state has two moves to the same target.
#[test]
fn closed_forms_equal_brute_force_for_all_small_sizes() {
    let mut cases = 0;
    for m in 1..=40u64 {
        for b in 0..=40u64 {
            let want_states = closed::states(m, b);
            if want_states > nat(60_000) {
                break; // larger B only grows the count
            }
            let got = enumerate(m as usize, b as u32, 60_000).expect("within the limit");
            assert_eq!(nat(got.states), want_states, "states, M = {m}, B = {b}");
            assert_eq!(
                nat(got.transitions),
                closed::transitions(m, b),
                "transitions, M = {m}, B = {b}"
            );
            assert_eq!(got.parallel_moves, 0, "M = {m}, B = {b}");
            cases += 1;
        }
    }
    assert!(cases > 300, "only {cases} cases");
}

/// The exact method (one binomial and an exact division) equals the plain closed forms at every
/// power-of-two model up to N = 2^12, every scale, B = M and a few other B.
#[test]
fn exact_method_equals_closed_forms() {
    for e in 0..=12u32 {
        let n = 1u64 << e;
        for s in 0..=e {
            for b in [None, Some(0), Some(1), Some(7), Some(300)] {
                let model = BlockModel::new(n, s, b).unwrap();
                let c = exact_counts(&model).unwrap();
                let (m, b) = (model.areas(), model.blocks());
                assert_eq!(c.states, closed::states(m, b), "N = {n}, S = {s}, B = {b}");
                assert_eq!(
                    c.transitions,
                    closed::transitions(m, b),
                    "N = {n}, S = {s}, B = {b}"
                );
            }
        }
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]
    /// A fast count equals the plain count, and the estimates are within their bounds.
    #[test]
    fn random_models(e in 0u32..=11, s_frac in 0.0f64..=1.0, b in proptest::option::of(0u64..3000)) {
        let s = (s_frac * e as f64).floor() as u32;
        let model = BlockModel::new(1 << e, s, b).unwrap();
        let c = exact_counts(&model).unwrap();
        prop_assert_eq!(&c.states, &closed::states(model.areas(), model.blocks()));
        prop_assert_eq!(&c.transitions, &closed::transitions(model.areas(), model.blocks()));
        let lg = lgamma_counts(&model);
        prop_assert!(lg.states.relative_error(&c.states) <= lg.states.rel_bound());
        prop_assert!(lg.transitions.relative_error(&c.transitions) <= lg.transitions.rel_bound());
        if let Ok(s) = f64_states(&model) {
            prop_assert!(s.relative_error(&c.states) <= s.rel_bound());
        }
        if let Ok(t) = f64_transitions(&model) {
            prop_assert!(t.relative_error(&c.transitions) <= t.rel_bound());
        }
    }
}

// ---------------------------------------------------------------- the paper's figures (Fig. 4E)

#[test]
fn paper_orders_of_magnitude_at_n_1024() {
    // S = 3: M = B = 128: "in the order of 10^75 and 10^77".
    let c = exact_counts(&BlockModel::new(1024, 3, None).unwrap()).unwrap();
    assert_eq!(c.states, binomial(255, 127));
    assert_eq!(log10_natural(&c.states).floor(), 75.0);
    assert_eq!(log10_natural(&c.transitions).floor(), 77.0);
    assert_eq!(c.states.to_string().len(), 76);
    assert_eq!(c.transitions.to_string().len(), 78);
    // S = 7: M = B = 8: "in the order of 10^3 and 10^4"; 6,435 arrangements, 48,048 moves.
    let c = exact_counts(&BlockModel::new(1024, 7, None).unwrap()).unwrap();
    assert_eq!(c.states, nat(6435));
    assert_eq!(c.transitions, nat(48048));
    // Undirected edges would be half: the paper's 10^4 needs directed (state, move) pairs.
    assert_eq!(log10_natural(&(c.transitions / nat(2))).floor(), 4.0);
}

#[test]
fn the_counts_grow_as_the_scale_gets_finer() {
    let mut prev: Option<(Natural, Natural)> = None;
    for s in (0..=10).rev() {
        let c = exact_counts(&BlockModel::new(1024, s, None).unwrap()).unwrap();
        if let Some((ps, pt)) = &prev {
            assert!(c.states > *ps && c.transitions > *pt, "S = {s}");
        }
        prev = Some((c.states, c.transitions));
    }
}

// ---------------------------------------------------------------- where the approximations break

/// At N = 1024 the f64 method overflows at S = 0 (both counts, about 10^614 and 10^617) and at
/// S = 1 (the transitions only, about 10^309.06; the states, about 10^306.35, still fit), and
/// works at every coarser scale, within its bound.
#[test]
fn f64_overflows_at_the_two_finest_scales_of_n_1024() {
    for s in 0..=10u32 {
        let model = BlockModel::new(1024, s, None).unwrap();
        let exact = exact_counts(&model).unwrap();
        let st = f64_states(&model);
        let tr = f64_transitions(&model);
        match s {
            0 => {
                assert!(
                    matches!(st, Err(CountError::Overflow { what: "states", log10 }) if (log10 - 614.45).abs() < 0.01)
                );
                assert!(matches!(
                    tr,
                    Err(CountError::Overflow {
                        what: "transitions",
                        ..
                    })
                ));
                assert!(matches!(
                    f64_counts(&model),
                    Err(CountError::Overflow { what: "states", .. })
                ));
            }
            1 => {
                let st = st.unwrap();
                let err = st.relative_error(&exact.states);
                eprintln!(
                    "f64 N = 1024 S = 1 states: error {err:.2e}, bound {:.2e}",
                    st.rel_bound()
                );
                assert!(err <= st.rel_bound());
                assert!(
                    matches!(tr, Err(CountError::Overflow { what: "transitions", log10 }) if (log10 - 309.06).abs() < 0.01)
                );
            }
            _ => {
                for (name, e, x) in [
                    ("states", st.unwrap(), &exact.states),
                    ("transitions", tr.unwrap(), &exact.transitions),
                ] {
                    let err = e.relative_error(x);
                    eprintln!(
                        "f64 N = 1024 S = {s} {name}: error {err:.2e}, bound {:.2e}",
                        e.rel_bound()
                    );
                    assert!(err <= e.rel_bound(), "S = {s}: {err} > {}", e.rel_bound());
                    assert!(err < 1e-13, "S = {s}: {err}");
                    assert!(e.value().unwrap().is_finite());
                }
            }
        }
    }
}

/// The largest f64-countable states at scale 0: N = 512 (C(1023, 511) ≈ 10^306.3) fits,
/// N = 1024 does not.
#[test]
fn f64_range_at_scale_zero() {
    assert!(f64_states(&BlockModel::new(512, 0, None).unwrap()).is_ok());
    assert!(f64_transitions(&BlockModel::new(512, 0, None).unwrap()).is_err());
    assert!(f64_transitions(&BlockModel::new(256, 0, None).unwrap()).is_ok());
    assert!(f64_states(&BlockModel::new(1024, 0, None).unwrap()).is_err());
}

/// The measured relative error of log-gamma at every scale of N = 1024, against the exact value:
/// within its stated bound, and below 1e-11 everywhere (the bound itself is below 3e-11).
#[test]
fn lgamma_relative_error_at_every_scale_of_n_1024() {
    for s in 0..=10u32 {
        let model = BlockModel::new(1024, s, None).unwrap();
        let exact = exact_counts(&model).unwrap();
        let lg = lgamma_counts(&model);
        for (name, e, x) in [
            ("states", lg.states, &exact.states),
            ("transitions", lg.transitions, &exact.transitions),
        ] {
            let err = e.relative_error(x);
            eprintln!(
                "lgamma N = 1024 S = {s} {name}: error {err:.2e}, bound {:.2e}",
                e.rel_bound()
            );
            assert!(
                err <= e.rel_bound(),
                "S = {s} {name}: {err:e} > {:e}",
                e.rel_bound()
            );
            assert!(
                err < 1e-11 && e.rel_bound() < 3e-11,
                "S = {s} {name}: {err:e}"
            );
        }
    }
}

/// Log-gamma's error grows with N; at N = 2^16 it is still within its bound and below 1e-9.
#[test]
fn lgamma_relative_error_grows_with_n() {
    let sizes: &[u32] = if heavy() {
        &[4, 8, 12, 16, 20]
    } else {
        &[4, 8, 12, 16]
    };
    for &e in sizes {
        let model = BlockModel::new(1 << e, 0, None).unwrap();
        let exact = exact_counts(&model).unwrap();
        let lg = lgamma_counts(&model);
        let err = lg.states.relative_error(&exact.states);
        assert!(
            err <= lg.states.rel_bound(),
            "N = 2^{e}: {err:e} > {:e}",
            lg.states.rel_bound()
        );
        assert!(
            err < 1e-9 * (1u64 << e.saturating_sub(16)) as f64,
            "N = 2^{e}: {err:e}"
        );
    }
}

/// N = 2^20 exactly: 631,303 digits (the figure of GUIDE.md).
#[test]
fn the_large_case_has_631303_digits() {
    if !heavy() {
        eprintln!("skipped: set CATCHECK_HEAVY=1");
        return;
    }
    let c = exact_counts(&BlockModel::new(1 << 20, 0, None).unwrap()).unwrap();
    let (s, t) = c.to_decimal();
    assert_eq!(s.len(), 631_303);
    assert_eq!(t, c.transitions.to_string());
    assert_eq!(
        lgamma_counts(&BlockModel::new(1 << 20, 0, None).unwrap())
            .states
            .log10()
            .floor(),
        631_302.0
    );
}

// ---------------------------------------------------------------- Python's exact integers

/// The exact counts equal Python's `math.comb` through the repository's baseline script
/// (skipped with a reason when python3 is absent).
#[test]
fn exact_counts_equal_pythons() {
    let script = concat!(env!("CARGO_MANIFEST_DIR"), "/scripts/count_baseline.py");
    let sizes: &[(u64, u32)] = if heavy() {
        &[(1024, 0), (1024, 3), (1 << 16, 0), (1 << 18, 0), (64, 6)]
    } else {
        &[(1024, 0), (1024, 3), (1024, 7), (4096, 0), (64, 6)]
    };
    for &(n, s) in sizes {
        let model = BlockModel::new(n, s, None).unwrap();
        let out = match Command::new("python3")
            .arg(script)
            .arg(model.areas().to_string())
            .arg(model.blocks().to_string())
            .output()
        {
            Ok(o) => o,
            Err(e) => {
                eprintln!("skipped: python3 not found ({e})");
                return;
            }
        };
        assert!(
            out.status.success(),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
        let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
        let (st, tr) = exact_counts(&model).unwrap().to_decimal();
        assert_eq!(v["states"].as_str().unwrap(), st, "N = {n}, S = {s}");
        assert_eq!(v["transitions"].as_str().unwrap(), tr, "N = {n}, S = {s}");
    }
}

// ---------------------------------------------------------------- the command line

fn catcheck(args: &[&str]) -> (i32, String, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_catcheck"))
        .args(args)
        .output()
        .expect("run catcheck");
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&out.stdout).into_owned(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

#[test]
fn cli_prints_the_counts() {
    let (code, out, _) = catcheck(&["count", "--n", "1024", "--scale", "7"]);
    assert_eq!(code, 0);
    assert!(out.contains("M = 8 areas, B = 8 blocks"), "{out}");
    assert!(
        out.contains("states      = C(15, 7) = 6435  (log10 3.809)"),
        "{out}"
    );
    assert!(
        out.contains("transitions = 14·C(14, 7) = 48048  (log10 4.682)"),
        "{out}"
    );
    let (code, out, _) = catcheck(&["count", "--n", "1024", "--scale", "3", "--blocks", "2"]);
    assert_eq!(code, 0);
    // C(129, 127) = 8256; 2·127·C(128, 127) = 32512.
    assert!(out.contains("= 8256 ") && out.contains("= 32512 "), "{out}");
}

#[test]
fn cli_json_shape() {
    let (code, out, _) = catcheck(&["count", "--n", "1024", "--scale", "3", "--json"]);
    assert_eq!(code, 0);
    let v: serde_json::Value = serde_json::from_str(out.trim()).unwrap();
    let obj = v.as_object().unwrap();
    let keys: Vec<&str> = obj.keys().map(String::as_str).collect();
    for k in [
        "n",
        "scale",
        "areas",
        "blocks",
        "states",
        "transitions",
        "log10_states",
        "log10_transitions",
    ] {
        assert!(keys.contains(&k), "missing {k} in {out}");
    }
    assert_eq!(v["n"], 1024);
    assert_eq!(v["scale"], 3);
    assert_eq!(v["areas"], 128);
    assert_eq!(v["blocks"], 128);
    assert_eq!(v["exact"], true);
    for k in ["states", "transitions"] {
        let s = v[k].as_str().unwrap();
        assert!(
            !s.is_empty() && s.bytes().all(|b| b.is_ascii_digit()),
            "{k}: {s}"
        );
    }
    assert_eq!(
        v["states"].as_str().unwrap(),
        binomial(255, 127).to_string()
    );
    assert!((v["log10_states"].as_f64().unwrap() - 75.46).abs() < 0.01);
    assert!((v["log10_transitions"].as_f64().unwrap() - 77.566).abs() < 0.01);
}

#[test]
fn cli_all_scales() {
    let (code, out, _) = catcheck(&["count", "--n", "1024", "--all-scales", "--json"]);
    assert_eq!(code, 0);
    let rows: Vec<serde_json::Value> = out
        .lines()
        .map(|l| serde_json::from_str(l).unwrap())
        .collect();
    assert_eq!(rows.len(), 11);
    assert_eq!(rows[7]["states"], "6435");
    assert_eq!(rows[10]["transitions"], "0");
    assert!(rows[10]["log10_transitions"].is_null());
    let (code, out, _) = catcheck(&["count", "--n", "1024", "--all-scales", "--method", "f64"]);
    assert_eq!(code, 0);
    let s0 = out.lines().nth(2).unwrap();
    assert!(s0.ends_with("overflow  overflow"), "{s0}");
    assert!(!out.contains("inf") && !out.contains("NaN"), "{out}");
    let (code, out, _) = catcheck(&[
        "count",
        "--n",
        "1024",
        "--all-scales",
        "--method",
        "f64",
        "--json",
    ]);
    assert_eq!(code, 0);
    let s1: serde_json::Value = serde_json::from_str(out.lines().nth(1).unwrap()).unwrap();
    assert!(s1["transitions"].is_null());
    assert_eq!(s1["overflow"], serde_json::json!(["transitions"]));
    assert_eq!(s1["exact"], false);
}

#[test]
fn cli_approximate_methods_say_so() {
    let (code, out, _) = catcheck(&["count", "--n", "1024", "--scale", "3", "--method", "f64"]);
    assert_eq!(code, 0);
    assert!(out.contains("≈ 2.88432941172"), "{out}");
    assert!(out.contains("relative error ≤"), "{out}");
    let (code, out, _) = catcheck(&[
        "count", "--n", "1024", "--scale", "0", "--method", "lgamma", "--json",
    ]);
    assert_eq!(code, 0);
    let v: serde_json::Value = serde_json::from_str(out.trim()).unwrap();
    assert_eq!(v["exact"], false);
    assert!(
        v["states"].as_str().unwrap().starts_with("2.8485457"),
        "{out}"
    );
    assert!(v["states"].as_str().unwrap().ends_with("e614"), "{out}");
    assert!(v["states_relative_error_bound"].as_f64().unwrap() < 1e-10);
}

#[test]
fn cli_f64_overflow_is_an_error() {
    let (code, out, err) = catcheck(&["count", "--n", "1024", "--scale", "0", "--method", "f64"]);
    assert_eq!(code, 2);
    assert!(out.is_empty(), "{out}");
    assert!(
        err.starts_with("catcheck: --method f64: overflow: the states count is about 10^614.5"),
        "{err}"
    );
    let (code, _, err) = catcheck(&["count", "--n", "1024", "--scale", "1", "--method", "f64"]);
    assert_eq!(code, 2);
    assert!(
        err.contains("overflow: the transitions count is about 10^309.1"),
        "{err}"
    );
    assert!(!err.contains("inf"));
}

#[test]
fn cli_rejects_bad_arguments() {
    let cases: &[(&[&str], &str)] = &[
        (
            &["count", "--n", "1000", "--scale", "0"],
            "catcheck: --n 1000: not a power of two",
        ),
        (
            &["count", "--n", "0", "--scale", "0"],
            "catcheck: --n 0: must be a positive power of two",
        ),
        (
            &["count", "--n", "1024", "--scale", "11"],
            "catcheck: --scale 11: out of range for --n 1024 (0 ..= log2 N = 10)",
        ),
        (
            &["count", "--n", "2199023255552", "--scale", "0"],
            "catcheck: --n 2199023255552: too large (at most 2^40 = 1099511627776)",
        ),
        (
            &[
                "count",
                "--n",
                "1024",
                "--scale",
                "0",
                "--blocks",
                "18446744073709551615",
            ],
            "catcheck: --blocks 18446744073709551615: too large",
        ),
        (
            &["count", "--n", "1099511627776", "--scale", "0"],
            "catcheck: --method exact: B + M - 1 = 2199023255551 is too large to count exactly",
        ),
        (
            &[
                "count",
                "--n",
                "1024",
                "--scale",
                "0",
                "--blocks",
                "1099511627776",
            ],
            "catcheck: --method exact: B + M - 1 = 1099511628799 is too large",
        ),
        (
            &["count", "--n", "1024", "--all-scales", "--n", "3"],
            "error:",
        ),
        (&["count", "--n", "-4", "--scale", "0"], "error:"),
        (
            &["count", "--n", "1e3", "--scale", "0"],
            "invalid value '1e3' for '--n <N>'",
        ),
        (
            &["count", "--n", "99999999999999999999999", "--scale", "0"],
            "--n <N>",
        ),
        (&["count", "--n", "1024", "--scale", "-1"], "error:"),
        (&["count", "--n", "1024"], "--scale"),
        (
            &["count", "--n", "1024", "--scale", "1", "--all-scales"],
            "cannot be used with",
        ),
        (
            &["count", "--n", "1024", "--scale", "1", "--method", "gmp"],
            "invalid value 'gmp'",
        ),
        (
            &[
                "count",
                "--n",
                "8",
                "--all-scales",
                "--method",
                "exact",
                "--blocks",
                "9999999999999",
            ],
            "too large",
        ),
    ];
    for (args, want) in cases {
        let (code, out, err) = catcheck(args);
        assert_eq!(code, 2, "{args:?}: {err}");
        assert!(out.is_empty(), "{args:?}: {out}");
        assert!(err.contains(want), "{args:?}: expected {want:?} in {err:?}");
        assert!(!err.contains("panicked"), "{args:?}: {err}");
    }
}

/// Huge sizes that the approximate methods can still answer, instantly.
#[test]
fn cli_lgamma_at_the_largest_sizes() {
    let (code, out, err) = catcheck(&[
        "count",
        "--n",
        "1099511627776",
        "--scale",
        "0",
        "--method",
        "lgamma",
    ]);
    assert_eq!(code, 0, "{err}");
    assert!(
        out.contains("states      = C(2199023255551, 1099511627775) ≈ "),
        "{out}"
    );
    let (code, _, err) = catcheck(&[
        "count",
        "--n",
        "1099511627776",
        "--scale",
        "0",
        "--method",
        "f64",
    ]);
    assert_eq!(code, 2);
    assert!(err.contains("overflow"), "{err}");
}

/// Piped output stays quiet on stderr (progress is only for a terminal), also for a count large
/// enough to show progress on one.
#[test]
fn cli_is_quiet_when_piped() {
    let (code, out, err) = catcheck(&["count", "--n", "131072", "--scale", "0"]);
    assert_eq!(code, 0);
    assert!(err.is_empty(), "{err}");
    assert!(
        out.contains("(log10 78910."),
        "{}",
        &out[..200.min(out.len())]
    );
}

#[test]
fn cli_edge_sizes() {
    let (code, out, _) = catcheck(&["count", "--n", "1", "--scale", "0"]);
    assert_eq!(code, 0);
    assert!(
        out.contains("C(1, 0) = 1 ") && out.contains("0·C(0, 0) = 0 "),
        "{out}"
    );
    let (code, out, _) = catcheck(&[
        "count", "--n", "8", "--scale", "1", "--blocks", "0", "--json",
    ]);
    assert_eq!(code, 0);
    let v: serde_json::Value = serde_json::from_str(out.trim()).unwrap();
    assert_eq!(
        (v["states"].as_str(), v["transitions"].as_str()),
        (Some("1"), Some("0"))
    );
    for method in ["f64", "lgamma"] {
        let (code, out, _) = catcheck(&[
            "count", "--n", "8", "--scale", "3", "--method", method, "--json",
        ]);
        assert_eq!(code, 0);
        let v: serde_json::Value = serde_json::from_str(out.trim()).unwrap();
        assert_eq!(v["transitions"], "0", "{method}: {out}");
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(256))]
    /// No input panics: any `N`, `S`, `B` is either refused with an error or counted; the
    /// approximate methods give finite logarithms or an overflow error, never `inf` or `NaN`.
    #[test]
    fn no_input_panics(
        n in prop_oneof![any::<u64>(), (0u32..64).prop_map(|e| 1u64 << e)],
        scale in prop_oneof![any::<u32>(), 0u32..45],
        blocks in proptest::option::of(prop_oneof![any::<u64>(), 0u64..5000, Just(1u64 << 40)]),
    ) {
        let Ok(model) = BlockModel::new(n, scale, blocks) else { return Ok(()); };
        let lg = lgamma_counts(&model);
        for e in [lg.states, lg.transitions] {
            prop_assert!(e.is_zero() || (e.ln().is_finite() && e.rel_bound().is_finite()));
            let s = e.to_scientific();
            prop_assert!(!s.contains("inf") && !s.contains("NaN"), "{}", s);
        }
        for r in [f64_states(&model), f64_transitions(&model)] {
            match r {
                Ok(e) => prop_assert!(e.value().unwrap().is_finite()),
                Err(CountError::Overflow { log10, .. }) => prop_assert!(log10 > 308.0),
                Err(e) => prop_assert!(false, "unexpected {}", e),
            }
        }
        let (top, _) = model.states_binomial();
        if top <= 1 << 12 {
            prop_assert!(exact_counts(&model).is_ok());
        } else if top > catcheck::count::MAX_EXACT_TOP {
            prop_assert!(
                matches!(exact_counts(&model), Err(CountError::TooLargeForExact { .. })),
                "expected the exact method to refuse",
            );
        }
    }
}
