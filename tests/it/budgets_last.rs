//! Budgets everywhere, for the last steps that were not interrupted: the kernel's
//! checks of a functor or natural transformation entry of `check`, and the re-checks of the
//! witnesses (skeleton, iso, equivalence, canon, verify) once the search is done. The step
//! budget of `check` (`--max-steps`, counted by the kernel in blocks of 65,536) stops them at
//! a known place, so the phase is checked exactly; `--timeout 1` on inputs whose loading and
//! checking take longer stops within the documented bound (10% or 0.2 s, with the slack of
//! tests/it/budgets.rs). Inputs are generated here.

use catcheck_gen::cli::last_json;
use catcheck_gen::files::{discrete_theory, fresh_dir};
use std::path::{Path, PathBuf};
use std::time::Duration;

fn run(args: &[&str]) -> (i32, String, String, Duration) {
    catcheck_gen::cli::run_timed(env!("CARGO_BIN_EXE_catcheck"), args)
}

/// The documented bound with slack ([`catcheck_gen::cli::timeout_bound`]).
fn bound(limit: f64) -> Duration {
    catcheck_gen::cli::timeout_bound(limit)
}

/// A theory file with the explicit discrete category `D` of `n` objects and the identity
/// functor entry `F: D → D`.
fn discrete_with_functor(d: &Path, n: usize) -> PathBuf {
    let objs: Vec<String> = (0..n).map(|i| format!("\"o{i}\"")).collect();
    let map: Vec<String> = (0..n).map(|i| format!("\"o{i}\":\"o{i}\"")).collect();
    let text = format!(
        r#"{{"catcheck":1,"entries":[{{"kind":"category","name":"D","objects":[{}],"arrows":[]}},{{"kind":"functor","name":"F","source":"D","target":"D","objects":{{{}}},"arrows":{{}}}}]}}"#,
        objs.join(","),
        map.join(",")
    );
    let p = d.join(format!("discrete_functor_{n}.json"));
    std::fs::write(&p, text).unwrap();
    p
}

/// A theory file with the thin chain `C` of `n` objects, the identity functor `F: C → C` and
/// the identity natural isomorphism `t: F ⇒ F`.
fn chain_with_functor(d: &Path, n: usize) -> PathBuf {
    let objs: Vec<String> = (0..n).map(|i| format!("\"o{i}\"")).collect();
    let rel: Vec<String> = (1..n)
        .map(|i| format!("[\"o{}\",\"o{i}\"]", i - 1))
        .collect();
    let map: Vec<String> = (0..n).map(|i| format!("\"o{i}\":\"o{i}\"")).collect();
    let text = format!(
        r#"{{"catcheck":1,"entries":[{{"kind":"thin","name":"C","objects":[{}],"relation":[{}]}},{{"kind":"functor","name":"F","source":"C","target":"C","objects":{{{}}}}},{{"kind":"natural","name":"t","source":"F","target":"F","iso":true}}]}}"#,
        objs.join(","),
        rel.join(","),
        map.join(",")
    );
    let p = d.join(format!("chain_functor_{n}.json"));
    std::fs::write(&p, text).unwrap();
    p
}

#[test]
fn the_functor_entry_of_check_is_stopped_in_the_kernel_check_of_the_functor() {
    let d = fresh_dir("last-check-functor");
    let p = discrete_with_functor(&d, 300_000);
    let s = p.to_string_lossy().into_owned();
    // Without a budget both entries are valid.
    let (code, out, err, _) = run(&["check", &s]);
    assert_eq!(code, 0, "{out} {err}");
    assert!(out.contains("F: functor D → D: valid"), "{out}");
    // The axioms of D take fewer than 1,000,000 steps, the functor's check 1,500,000 more
    // (five passes of 300,000 objects, arrows or composable pairs): 1,500,000 stops inside it.
    let (code, out, err, _) = run(&["check", &s, "--max-steps", "1500000", "--json"]);
    assert_eq!(code, 3, "{out} {err}");
    let j = last_json(&out);
    assert_eq!(j["undecided"], true, "{out}");
    assert_eq!(j["name"], "F", "{out}");
    assert_eq!(j["phase"], "functor", "{out}");
    assert_eq!(j["position"], 2, "{out}");
    let progress = j["progress"].as_str().unwrap_or("");
    assert!(
        progress.starts_with("the kernel's check of the functor: "),
        "{out}"
    );
    assert!(j["done"].as_u64() < j["total"].as_u64(), "{out}");
    // D's verdict came first.
    assert!(out.contains(r#""name":"D""#), "{out}");
    let _ = std::fs::remove_dir_all(d);
}

#[test]
fn thin_functor_and_natural_entries_are_stopped_in_their_kernel_checks() {
    let d = fresh_dir("last-check-thin");
    let p = chain_with_functor(&d, 20_000);
    let s = p.to_string_lossy().into_owned();
    let (code, out, err, _) = run(&["check", &s]);
    assert_eq!(code, 0, "{out} {err}");
    // A thin category has no axiom check: the first block of the step budget is the functor's.
    let (code, out, err, _) = run(&["check", &s, "--max-steps", "1"]);
    assert_eq!(code, 3, "{out} {err}");
    assert!(
        out.contains("F (entry 2 of 3): the kernel's check of the functor: 0 of 20,000 objects mapped; stopped by the step budget (--max-steps 1)"),
        "{out}"
    );
    let (code, out, err, _) = run(&["check", &s, "--max-steps", "65537", "--json"]);
    assert_eq!(code, 3, "{out} {err}");
    let j = last_json(&out);
    assert_eq!(j["name"], "t", "{out}");
    assert_eq!(j["phase"], "natural", "{out}");
    assert!(
        j["progress"]
            .as_str()
            .unwrap_or("")
            .starts_with("the kernel's check of the natural transformation: the source functor: "),
        "{out}"
    );
    let _ = std::fs::remove_dir_all(d);
}

/// Runs `args` with `--timeout limit` and checks the bound, exit status 3 and "undecided".
fn stops_in_time(args: &[&str], limit: &str) -> String {
    let l: f64 = limit.parse().unwrap();
    let args = [args, &["--timeout", limit]].concat();
    let (code, out, err, took) = run(&args);
    assert!(
        took <= bound(l),
        "{args:?}: took {took:?} with --timeout {limit} (bound {:?}); {out} {err}",
        bound(l)
    );
    assert_eq!(code, 3, "{args:?}: {out} {err}");
    assert!(out.contains("undecided"), "{args:?}: {out} {err}");
    assert!(
        out.contains(&format!("--timeout {limit} s")),
        "{args:?}: {out}"
    );
    out
}

#[test]
fn check_of_a_big_functor_entry_stops_in_time() {
    let d = fresh_dir("last-check-timeout");
    let p = discrete_with_functor(&d, 600_000);
    // The whole check takes 1.7 s of CPU here: with --timeout 1 a machine twice as fast
    // answered "valid" (exit 0). 0.05 s leaves a margin of 30 here, 10 on a machine 3 times
    // faster.
    stops_in_time(&["check", &p.to_string_lossy()], "0.05");
    let _ = std::fs::remove_dir_all(d);
}

#[test]
fn skeleton_and_equivalence_of_a_big_input_stop_in_time() {
    let d = fresh_dir("last-skeleton");
    let p = discrete_theory(&d, 600_000);
    let s = p.to_string_lossy().into_owned();
    // Without a limit, 1.0 s (skeleton) and 3.3 s (equivalence) of wall time here (release
    // build, 2 cores, load 4): --timeout 0.1 and 0.3 leave a margin of 10 on a machine 3 times
    // faster. (With --timeout 1 the skeleton finished first on a quiet machine.) Whichever phase
    // the clock runs out in (reading, skeleton, search), the answer names the limit.
    stops_in_time(&["skeleton", &s], "0.1");
    stops_in_time(&["equivalence", &s, &s], "0.3");
    let _ = std::fs::remove_dir_all(d);
}

/// A certificate of the identity isomorphism of the discrete category of `n` objects (the
/// identities are implicit: arrow `i` is `1_oi`).
fn discrete_certificate(d: &Path, n: usize) -> PathBuf {
    let objs: Vec<String> = (0..n).map(|i| format!("\"o{i}\"")).collect();
    let objs = objs.join(",");
    let ids: Vec<String> = (0..n).map(|i| i.to_string()).collect();
    let ids = ids.join(",");
    let map = format!(r#"{{"objects":[{ids}],"arrows":[{ids}]}}"#);
    let text = format!(
        r#"{{"catcheck_certificate":1,"claim":"isomorphism","left":{{"kind":"category","name":"L","objects":[{objs}],"arrows":[]}},"right":{{"kind":"category","name":"R","objects":[{objs}],"arrows":[]}},"witness":{{"forward":{map},"backward":{map}}}}}"#
    );
    let p = d.join(format!("certificate_{n}.json"));
    std::fs::write(&p, text).unwrap();
    p
}

#[test]
fn verify_of_a_big_certificate_stops_in_time_in_every_phase() {
    let d = fresh_dir("last-verify");
    let p = discrete_certificate(&d, 600_000);
    let s = p.to_string_lossy().into_owned();
    // The parsing, the reading of the categories and the kernel's checks all read the clock.
    // The whole verification takes 3.1 s of CPU here, so --timeout 1 left a machine 3 times
    // faster no margin; 0.1 s leaves 30 here, 10 there.
    let out = stops_in_time(&["verify", &s], "0.1");
    // In a phase of the verification, or (a slow machine) still reading the 28 MB of text.
    assert!(
        out.contains(&format!("undecided: {s}: stopped in "))
            || (out.contains(&format!("undecided: reading {s}: ")) && out.contains(" bytes read")),
        "{out}"
    );
    let out = stops_in_time(&["verify", &s, "--json"], "0.1");
    let j = last_json(&out);
    assert_eq!(j["undecided"], true, "{out}");
    assert!(
        j["phase"] == "reading" || j["phase"] == "kernel check",
        "{out}"
    );
    let _ = std::fs::remove_dir_all(d);
}

/// `enumerate --labelled-check` reads the budget in both of its stages: the node limit stops
/// the plain count at once, and `--timeout 1` stops the cell of 7 arrows (about a minute of
/// work) within the documented bound.
#[test]
fn the_labelled_check_takes_a_budget() {
    let (code, out, err, _) = run(&[
        "enumerate",
        "--arrows",
        "6",
        "--labelled-check",
        "--max-nodes",
        "100",
        "--json",
    ]);
    assert_eq!(code, 3, "{out}{err}");
    let v = last_json(&out);
    assert_eq!(v["undecided"], true, "{v}");
    assert_eq!(v["phase"], "the labelled count", "{v}");
    assert!(v["nodes"].as_u64().unwrap() >= 100, "{v}");
    assert!(
        v["reason"].as_str().unwrap().contains("--max-nodes 100"),
        "{v}"
    );
    let (code, out, err, took) = run(&[
        "enumerate",
        "--arrows",
        "7",
        "--labelled-check",
        "--timeout",
        "1",
    ]);
    assert_eq!(code, 3, "{out}{err}");
    assert!(
        out.contains("undecided: the time limit (--timeout 1 s)"),
        "{out}"
    );
    assert!(took <= bound(1.0), "took {took:?}");
    // Within the budget the answer is the same as without one.
    let (code, out, err, _) = run(&["enumerate", "--arrows", "4", "--labelled-check", "--json"]);
    assert_eq!(code, 0, "{out}{err}");
    assert_eq!(last_json(&out)["holds"], true);
}

/// `enumerate merge --timeout`: the reading of a part that never ends (`yes` on standard
/// input) stops at the deadline, undecided with phase `reading`, not at the 1 GiB reading limit.
#[test]
fn enumerate_merge_takes_a_time_limit() {
    use std::process::{Command, Stdio};
    let mut yes = Command::new("yes").stdout(Stdio::piped()).spawn().unwrap();
    let (out, took) = catcheck_gen::cli::output_timed(
        Command::new(env!("CARGO_BIN_EXE_catcheck"))
            .args(["enumerate", "merge", "-", "--timeout", "0.05", "--json"])
            .stdin(yes.stdout.take().unwrap()),
    );
    let _ = yes.kill();
    let _ = yes.wait();
    let text = String::from_utf8_lossy(&out.stdout);
    assert_eq!(out.status.code(), Some(3), "{text}");
    let v = last_json(&text);
    assert_eq!(v["phase"], "reading", "{v}");
    assert!(
        v["reason"].as_str().unwrap().contains("standard input"),
        "{v}"
    );
    assert!(took <= bound(0.05), "took {took:?}");
}

/// `equivalence` with a candidate functor between explicit categories decides the candidate
/// in time linear in the arrows, not in the square of the objects: the identity of a discrete
/// category of 100,000 objects is an equivalence. (The old pairwise fullness test visited 10^10
/// pairs of objects, off the clock: 609 s, after which the isomorphism search found its budget
/// spent and said undecided.)
#[test]
fn the_candidate_test_is_linear_in_the_arrows() {
    let d = fresh_dir("candidate-linear");
    let f = discrete_with_functor(&d, 100_000);
    let spec = format!("{}#D", f.display());
    // 4.6 s of CPU (7.7 s at load 5) here: 300 s leaves a slow, loaded machine a wide margin,
    // and the old code (609 s) still fails.
    let (code, out, err, _) = run(&["equivalence", &spec, &spec, "--timeout", "300", "--json"]);
    assert_eq!(code, 0, "{out}{err}");
    let v = last_json(&out);
    assert_eq!(v["candidate"]["functor"], "F", "{v}");
    assert_eq!(v["candidate"]["equivalence"], true, "{v}");
    assert_eq!(v["equivalent"], true, "{v}");
    assert_eq!(v["isomorphic"], true, "{v}");
    let _ = std::fs::remove_dir_all(&d);
}
