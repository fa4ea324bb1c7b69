//! Reliability round three, universal constructions: the budget read in every loop of the
//! limit search (also when no cone is ever listed), the apexes found without a look at every
//! pair of objects, the cones counted once so that a candidate whose hom-set sizes differ from
//! the counts is refuted without factorizations, and counts in the singular for one.

use catcheck::construct::free_category;
use catcheck::core::functor::Functor;
use catcheck::search::Budget;
use catcheck::universal::explicit::{explicit_limit, LimitAnswer};
use catcheck::universal::Side;
use catcheck_gen::cli::{run, run_timed};
use catcheck_gen::files::fresh_dir;
use std::sync::atomic::AtomicBool;
use std::sync::Arc;
use std::time::Duration;

const EXE: &str = env!("CARGO_BIN_EXE_catcheck");

/// A theory file with the discrete category `D` on `n` objects and its identity functor `id`.
fn discrete_with_identity(n: usize) -> String {
    let objs: Vec<String> = (0..n).map(|i| format!("\"o{i}\"")).collect();
    let map: Vec<String> = (0..n).map(|i| format!("\"o{i}\":\"o{i}\"")).collect();
    format!(
        r#"{{"catcheck":1,"entries":[{{"kind":"category","name":"D","objects":[{}],"arrows":[]}},{{"kind":"functor","name":"id","source":"D","target":"D","objects":{{{}}}}}]}}"#,
        objs.join(","),
        map.join(",")
    )
}

/// The chain `X{m-1} → ... → X0` with legs `a_i: X_i → A`, `b_i: X_i → B`, the objects listed
/// from the top down: `X0` is the product of `A` and `B`, and every other candidate accepts the
/// cones listed before it and is refuted by the next one only.
fn chain_product(m: usize) -> String {
    let mut objs: Vec<String> = (0..m).rev().map(|i| format!("\"X{i}\"")).collect();
    objs.push("\"A\"".into());
    objs.push("\"B\"".into());
    let (mut arrows, mut comp) = (Vec::new(), Vec::new());
    for i in 0..m {
        for j in 0..i {
            arrows.push(format!("[\"t{i}_{j}\",\"X{i}\",\"X{j}\"]"));
            comp.push(format!("[\"a{j}\",\"t{i}_{j}\",\"a{i}\"]"));
            comp.push(format!("[\"b{j}\",\"t{i}_{j}\",\"b{i}\"]"));
            for k in 0..j {
                comp.push(format!("[\"t{j}_{k}\",\"t{i}_{j}\",\"t{i}_{k}\"]"));
            }
        }
        arrows.push(format!("[\"a{i}\",\"X{i}\",\"A\"]"));
        arrows.push(format!("[\"b{i}\",\"X{i}\",\"B\"]"));
    }
    format!(
        r#"{{"catcheck":1,"entries":[{{"kind":"category","name":"C","objects":[{}],"arrows":[{}],"composition":[{}]}}]}}"#,
        objs.join(","),
        arrows.join(","),
        comp.join(",")
    )
}

fn write(tag: &str, name: &str, text: &str) -> String {
    let d = fresh_dir(tag);
    let p = d.join(name);
    std::fs::write(&p, text).unwrap();
    p.to_string_lossy().into_owned()
}

/// A search whose stop flag is set answers "undecided" at its first look at the budget, also
/// when the diagram has no cone at all (the old search listed no cone, so it never looked).
#[test]
fn a_stopped_budget_is_read_when_no_cone_is_listed() {
    let c = free_category(300, &[], 1000).unwrap();
    let d = Functor::identity(c.table());
    let stop = Arc::new(AtomicBool::new(true));
    let b = Budget::unlimited().with_stop(stop);
    for side in [Side::Limit, Side::Colimit] {
        let ans = explicit_limit(&c, &c, &d, side, &b).unwrap();
        assert!(matches!(ans, LimitAnswer::Undecided { .. }), "{ans:?}");
        // Without the flag the answer is "no cone".
        let ans = explicit_limit(&c, &c, &d, side, &Budget::unlimited()).unwrap();
        assert!(matches!(ans, LimitAnswer::NoLimit(_)), "{ans:?}");
    }
}

/// The identity diagram of a large discrete category: answered (no cone) or stopped well within
/// a generous bound of its one-second limit; with `CATCHECK_HEAVY=1` the reported 16,000 objects
/// (the old search took 12 to 40 s, quadratic, and read no clock), else 3,000.
#[test]
fn a_large_discrete_identity_diagram_ends_within_its_limits() {
    let n = if std::env::var_os("CATCHECK_HEAVY").is_some() {
        16_000
    } else {
        3_000
    };
    let f = write("r3univ-disc", "disc.json", &discrete_with_identity(n));
    for cmd in ["limit", "colimit"] {
        for extra in [&["--timeout", "1"][..], &["--max-nodes", "10"][..]] {
            let spec = format!("{f}#id");
            let mut args = vec![cmd, spec.as_str()];
            args.extend_from_slice(extra);
            let (code, out, err, took) = run_timed(EXE, &args);
            assert!(
                code == 1 || code == 3,
                "{cmd} {extra:?}: {code} {out} {err}"
            );
            if code == 1 {
                assert!(out.contains("at all"), "{out}");
            }
            assert!(took < Duration::from_secs(30), "{cmd} {extra:?}: {took:?}");
        }
    }
}

/// The product in a chain whose candidates each accept every cone listed before them: the old
/// search made about `m²/2` factorizations (840 steps for `m = 40`), so `--max-nodes 300` left
/// it undecided; counting the cones per apex once refutes each candidate but the product by
/// its hom-set sizes.
#[test]
fn the_cones_are_counted_once() {
    let f = write("r3univ-chain", "chain.json", &chain_product(40));
    let spec = format!("{f}#C");
    let (code, out, err) = run(EXE, &["product", &spec, "A", "B", "--max-nodes", "300"]);
    assert_eq!(code, 0, "{out} {err}");
    assert!(out.contains(": X0 (re-checked by the core"), "{out}");
    // The reason of a product that does not exist is the old one, word for word.
    let (code, out, _) = run(
        EXE,
        &["product", "theories/universal.json#TwoCones", "A", "B"],
    );
    assert_eq!(code, 1);
    assert_eq!(
        out.trim_end(),
        "no product of A and B in theories/universal.json#TwoCones: none of the 2 cones is \
         universal: Y (left: ya, right: yb) factors through X (left: xa, right: xb) by 0 arrows; \
         X (left: xa, right: xb) factors through Y (left: ya, right: yb) by 0 arrows"
    );
}

/// One cone, one candidate, one step, one object: in the singular.
#[test]
fn counts_of_one_are_singular() {
    // X has an idempotent e with xa∘e = xa, xb∘e = xb: its one cone factors through itself by
    // two arrows (1 and e).
    let one_cone = r#"{"catcheck":1,"entries":[{"kind":"category","name":"C","objects":["A","B","X"],"arrows":[["xa","X","A"],["xb","X","B"],["e","X","X"]],"composition":[["e","e","e"],["xa","e","xa"],["xb","e","xb"]]}]}"#;
    let f = write("r3univ-one", "one.json", one_cone);
    let spec = format!("{f}#C");
    let (code, out, _) = run(EXE, &["product", &spec, "A", "B"]);
    assert_eq!(code, 1, "{out}");
    assert!(out.contains("the 1 cone is not universal: "), "{out}");
    assert!(!out.contains("1 cones"), "{out}");
    let (code, out, _) = run(EXE, &["product", &spec, "A", "B", "--max-nodes", "3"]);
    assert_eq!(code, 3, "{out}");
    assert!(
        out.contains("after 3 steps: 1 cone tried as candidates"),
        "{out}"
    );
    let (code, out, _) = run(
        EXE,
        &[
            "adjoint",
            "theories/adjoints.json#walk_to_point",
            "--right",
            "--max-nodes",
            "2",
        ],
    );
    assert_eq!(code, 3, "{out}");
    assert!(
        out.contains("for 0 of 1 object of the target, 1 candidate tried, 2 steps"),
        "{out}"
    );
    let (code, out, _) = run(
        EXE,
        &[
            "kan",
            "--right",
            "theories/kan.json#K",
            "theories/kan.json#F",
            "--max-nodes",
            "1",
        ],
    );
    assert_eq!(code, 3, "{out}");
    assert!(out.contains("after 1 step of the construction"), "{out}");
    assert!(!out.contains("1 steps"), "{out}");
}
