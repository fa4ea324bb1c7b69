//! Reliability round three, the searches: the phases of `iso` past the search look at the
//! clock, certificates and `--emit` files are streamed (the same bytes), the first monotone map
//! of a chain is found without a cubic candidate scan, `--limit` is at least 1 and "functor" is
//! singular for one, and a read of a pipe or a FIFO that nobody writes to ends at the deadline.
//! The inputs that take seconds run with `CATCHECK_HEAVY=1`.

use catcheck::construct::from_preorder;
use catcheck::core::Preorder;
use catcheck::search::iso::{isomorphism, Decision};
use catcheck::search::Budget;
use catcheck_gen::cli::{run, timeout_bound};
use catcheck_gen::files::{chain_theory, discrete_theory, fresh_dir};
use std::io::Write;
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

const EXE: &str = env!("CARGO_BIN_EXE_catcheck");

fn heavy() -> bool {
    std::env::var_os("CATCHECK_HEAVY").is_some()
}

/// A search with a budget that has run out before it began is undecided in every phase: it
/// used to run its invariants, refinement, witness and re-check to their end when the search
/// itself was too small to look at the clock.
#[test]
fn an_isomorphism_past_its_deadline_is_undecided_whatever_the_phase() {
    let p = Preorder::from_relation(30, &[]).unwrap();
    let c = from_preorder(&p).unwrap();
    let past = Budget::new(None, Some(Duration::ZERO));
    let ans = isomorphism(&c, &c, &past).unwrap();
    assert!(
        matches!(ans.decision, Decision::Undecided(_)),
        "{:?}",
        ans.decision
    );
    let ans = isomorphism(&c, &c, &Budget::unlimited()).unwrap();
    assert!(matches!(ans.decision, Decision::Yes(_)));
}

/// The first functor of a chain to itself took cubic time (every candidate checked against
/// every object placed): 4,000 objects took minutes. It is found at once now; the node count
/// and the count of a small chain are those of the exhaustive check.
#[test]
fn the_first_functor_of_a_long_chain_is_found_within_its_limit() {
    let d = fresh_dir("r3-chain");
    let n = if heavy() { 20_000 } else { 4_000 };
    let c = chain_theory(&d, n);
    let c = c.to_str().unwrap();
    let (code, out, err) = run(EXE, &["functors", c, c, "--timeout", "60", "--json"]);
    assert_eq!(code, 0, "{out}{err}");
    let doc = catcheck_gen::cli::last_json(&out);
    assert_eq!(doc["found"], true, "{doc}");
    assert_eq!(doc["nodes"], n, "one node an object");
    // Monotone maps of the chain of 5 to itself: C(9, 4) = 126.
    let c5 = chain_theory(&d, 5);
    let c5 = c5.to_str().unwrap();
    let (code, out, _) = run(EXE, &["functors", c5, c5, "--count"]);
    assert_eq!(code, 0);
    assert!(out.starts_with("126 functors "), "{out}");
    let _ = std::fs::remove_dir_all(&d);
}

/// `--limit 0` said "at least 1 functors ... (stopped at --limit 0)": it is refused now, and one
/// functor is "1 functor".
#[test]
fn limit_zero_is_refused_and_one_functor_is_singular() {
    let d = fresh_dir("r3-limit");
    let c = chain_theory(&d, 1);
    let c = c.to_str().unwrap();
    let (code, out, err) = run(EXE, &["functors", c, c, "--count", "--limit", "0"]);
    assert_eq!(code, 2, "{out}{err}");
    assert!(err.contains("--limit"), "{err}");
    let (code, out, _) = run(EXE, &["functors", c, c, "--count"]);
    assert_eq!(code, 0);
    assert!(out.starts_with("1 functor "), "{out}");
    let (code, out, _) = run(EXE, &["functors", c, c, "--count", "--limit", "1"]);
    assert_eq!(code, 3);
    assert!(out.starts_with("undecided: at least 1 functor "), "{out}");
    let _ = std::fs::remove_dir_all(&d);
}

/// Waits for `child` at most `within`; kills it and fails when it has not ended.
fn ends_within(mut child: std::process::Child, within: Duration) -> std::process::Output {
    let t = Instant::now();
    while child.try_wait().unwrap().is_none() {
        if t.elapsed() > within {
            let _ = child.kill();
            let _ = child.wait();
            panic!("still running after {within:?}");
        }
        std::thread::sleep(Duration::from_millis(20));
    }
    child.wait_with_output().unwrap()
}

/// `check -` and `verify -` on a pipe that stays open and silent ended only when the writer
/// did (exit 2 after it), and `check FIFO` with no writer never: each is undecided at its
/// limit now, naming it.
#[test]
fn a_silent_pipe_or_a_fifo_without_a_writer_ends_at_the_limit() {
    for cmd in ["check", "verify"] {
        let mut child = Command::new(EXE)
            .args([cmd, "-", "--timeout", "1"])
            .stdin(Stdio::piped())
            .stdout(Stdio::piped())
            .stderr(Stdio::piped())
            .spawn()
            .unwrap();
        // The writer end stays open (and silent) until the program has ended.
        let stdin = child.stdin.take();
        let out = ends_within(child, timeout_bound(1.0) + Duration::from_secs(20));
        drop(stdin);
        let text = String::from_utf8_lossy(&out.stdout);
        assert_eq!(out.status.code(), Some(3), "{cmd}: {text}");
        assert!(text.contains("--timeout 1 s"), "{cmd}: {text}");
    }
    let d = fresh_dir("r3-fifo");
    let fifo = d.join("in.json");
    let made = Command::new("mkfifo").arg(&fifo).status();
    if made.is_ok_and(|s| s.success()) {
        let child = Command::new(EXE)
            .args(["check", fifo.to_str().unwrap(), "--timeout", "1"])
            .stdout(Stdio::piped())
            .stderr(Stdio::piped())
            .spawn()
            .unwrap();
        let out = ends_within(child, timeout_bound(1.0) + Duration::from_secs(20));
        let text = String::from_utf8_lossy(&out.stdout);
        assert_eq!(out.status.code(), Some(3), "{text}");
        assert!(text.contains("--timeout 1 s"), "{text}");
        // A FIFO with a writer is read as before.
        let f = fifo.clone();
        let writer = std::thread::spawn(move || {
            let mut w = std::fs::OpenOptions::new().write(true).open(f).unwrap();
            w.write_all(br#"{"catcheck":1,"entries":[{"kind":"thin","name":"P","objects":["a"],"relation":[]}]}"#)
                .unwrap();
        });
        let (code, out, err) = run(EXE, &["check", fifo.to_str().unwrap(), "--timeout", "30"]);
        writer.join().unwrap();
        assert_eq!(code, 0, "{out}{err}");
    }
    let _ = std::fs::remove_dir_all(&d);
}

/// The certificate and the `--emit` file are streamed: the same file as the one built whole
/// (it verifies, and reads back), and a big one stopped by the clock leaves no file.
#[test]
fn streamed_outputs_verify_and_a_stopped_one_leaves_no_file() {
    let d = fresh_dir("r3-stream");
    let c = discrete_theory(&d, 50);
    let c = c.to_str().unwrap();
    let cert = d.join("cert.json");
    let emit = d.join("emit.json");
    let (code, out, err) = run(
        EXE,
        &[
            "skeleton",
            c,
            "--certificate",
            cert.to_str().unwrap(),
            "--emit",
            emit.to_str().unwrap(),
        ],
    );
    assert_eq!(code, 0, "{out}{err}");
    let (code, out, err) = run(EXE, &["verify", cert.to_str().unwrap()]);
    assert_eq!(code, 0, "{out}{err}");
    let (code, out, err) = run(EXE, &["check", emit.to_str().unwrap()]);
    assert_eq!(code, 0, "{out}{err}");
    if heavy() {
        let big = discrete_theory(&d, 1_000_000);
        let out_cert = d.join("big.json");
        let (code, out, _) = run(
            EXE,
            &[
                "skeleton",
                big.to_str().unwrap(),
                "--timeout",
                "2",
                "--certificate",
                out_cert.to_str().unwrap(),
            ],
        );
        assert_eq!(code, 3, "{out}");
        assert!(!out_cert.exists());
    }
    let _ = std::fs::remove_dir_all(&d);
}
