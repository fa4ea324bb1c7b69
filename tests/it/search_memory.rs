//! Search memory: the search structures for n objects are O(n + arrows).
//! The inputs are generated here (explicit discrete categories written to a temporary
//! directory) and each run is capped with `ulimit -v`, so the old O(n²) structures (1.9 GB for
//! an `iso` of 30,000 objects, 11.9 GB for `funcat` of 100,000) fail the test by aborting.

use catcheck_gen::files::{discrete_theory, fresh_dir};

use std::process::Command;

/// Runs catcheck with `args` under a virtual-memory cap of `kb` KB.
fn run_capped(kb: u64, args: &[&str]) -> (i32, String, String) {
    let mut cmd = format!("ulimit -v {kb}; exec \"$0\"");
    for i in 0..args.len() {
        cmd.push_str(&format!(" \"${}\"", i + 1));
    }
    let out = Command::new("sh")
        .arg("-c")
        .arg(cmd)
        .arg(env!("CARGO_BIN_EXE_catcheck"))
        .args(args)
        .output()
        .unwrap();
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&out.stdout).into_owned(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

const Z3: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/theories/group_z3.json");

#[test]
fn iso_of_a_discrete_category_of_30000_objects_fits_in_a_small_budget() {
    let d = fresh_dir("mem-iso");
    let p = discrete_theory(&d, 30_000);
    let p = p.to_str().unwrap();
    let (code, out, err) = run_capped(1_000_000, &["iso", p, p, "--timeout", "120"]);
    assert_eq!(code, 0, "{out}{err}");
    assert!(out.starts_with("isomorphic"), "{out}");
}

#[test]
fn funcat_of_a_discrete_category_of_100000_objects_refuses_without_enumerating() {
    let d = fresh_dir("mem-funcat");
    let p = discrete_theory(&d, 100_000);
    let (code, out, err) = run_capped(1_000_000, &["funcat", p.to_str().unwrap(), Z3]);
    assert_eq!(code, 2, "{out}{err}");
    assert!(
        err.contains("at least 18446744073709551615 arrows") && err.contains("above the limit"),
        "{err}"
    );
}

#[test]
fn functors_from_a_group_into_30000_objects_are_counted_by_object() {
    let d = fresh_dir("mem-count");
    let p = discrete_theory(&d, 30_000);
    // The old code took 101 s: undecided (exit 3) at this budget.
    let (code, out, err) = run_capped(
        1_000_000,
        &[
            "functors",
            Z3,
            p.to_str().unwrap(),
            "--count",
            "--timeout",
            "30",
        ],
    );
    assert_eq!(code, 0, "{out}{err}");
    assert!(out.starts_with("30000 functors"), "{out}");
}

#[test]
fn a_thin_chain_above_the_closure_limit_is_refused_before_allocating() {
    let d = fresh_dir("mem-chain");
    let n = 40_000;
    let p = catcheck_gen::files::chain_theory(&d, n);
    // 40,000² bits = 200 MB per copy: above the limit of 2^30 bits (32,768 components).
    let (code, out, err) = run_capped(1_000_000, &["check", p.to_str().unwrap()]);
    assert_eq!(code, 2, "{out}{err}");
    assert!(err.contains("40000 components"), "{err}");
}

#[test]
fn counting_functors_builds_no_witness_it_does_not_show() {
    // --count shows no functor and writes no certificate: the first functor found must not be
    // turned into JSON. Between two discrete categories of 300,000 objects the old code built
    // both (810 MB, 9 s; 40 s and 4 GB at 1,500,000 objects) and ran out of this memory limit.
    let d = fresh_dir("mem-count-first");
    let p = discrete_theory(&d, 300_000);
    let spec = format!("{}#D", p.display());
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_catcheck"))
        .args([
            "functors",
            &spec,
            &spec,
            "--count",
            "--max-nodes",
            "300010",
            "--timeout",
            "0",
            "--max-memory",
            "400M",
        ])
        .output()
        .unwrap();
    let (so, se) = (
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&out.stderr),
    );
    // The node budget ends the count after the first functors: undecided, with the count.
    assert_eq!(out.status.code(), Some(3), "{so}{se}");
    assert!(
        so.starts_with("undecided: at least 10 functors"),
        "{so}{se}"
    );
    assert!(
        so.contains("search budget exhausted after 300010 nodes"),
        "{so}"
    );
}

#[test]
fn skeleton_builds_no_witness_document_it_does_not_print() {
    // Without --json, --emit or --certificate the witness's JSON, the emitted file and the
    // certificate are not built: for 300,000 objects they took 1.4 GB and 9 s, beyond this
    // memory limit. With --certificate the certificate is written and verifies.
    let d = fresh_dir("mem-skeleton");
    let p = discrete_theory(&d, 300_000);
    let p = p.to_str().unwrap();
    let run = |args: &[&str]| {
        let out = std::process::Command::new(env!("CARGO_BIN_EXE_catcheck"))
            .args(args)
            .output()
            .unwrap();
        (
            out.status.code(),
            String::from_utf8_lossy(&out.stdout).into_owned()
                + &String::from_utf8_lossy(&out.stderr),
        )
    };
    let (code, out) = run(&["skeleton", p, "--max-memory", "500M"]);
    assert_eq!(code, Some(0), "{out}");
    assert!(
        out.contains("300000 objects in 300000 isomorphism classes"),
        "{out}"
    );
    let small = discrete_theory(&fresh_dir("mem-skeleton-cert"), 3);
    let cert = d.join("sk.json");
    let (code, out) = run(&[
        "skeleton",
        small.to_str().unwrap(),
        "--certificate",
        cert.to_str().unwrap(),
    ]);
    assert_eq!(code, Some(0), "{out}");
    let (code, out) = run(&["verify", cert.to_str().unwrap()]);
    assert_eq!(code, Some(0), "{out}");
}
