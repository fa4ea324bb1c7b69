//! The census of small categories: the labelled cross-check (orbit counting), the
//! per-cell counts against the table in `tests/data/census/cells.json`, and the `--json` and
//! progress behaviour of `catcheck enumerate`.
//!
//! Heavy runs (`CATCHECK_HEAVY=1`): the labelled check at n = 7 for 2..7 objects, and the
//! n >= 8 cells of the data file through the binary (times printed).

use catcheck::construct::relabel;
use catcheck::core::Category;
use catcheck::enumerate::labelled::{automorphisms, check, count, orbit_sum_of, Counting};
use catcheck::enumerate::{enumerate, Options};
use std::collections::BTreeMap;

fn heavy() -> bool {
    std::env::var("CATCHECK_HEAVY").is_ok_and(|v| v == "1")
}

fn run(args: &[&str]) -> (i32, String, String) {
    catcheck_gen::cli::run(env!("CARGO_BIN_EXE_catcheck"), args)
}

fn classes(n: usize, k: usize) -> Vec<Category> {
    let mut v = Vec::new();
    enumerate(
        &Options {
            arrows: n,
            objects: Some(k),
            skeletal: false,
        },
        &mut |f| v.push(f.category().expect("a category")),
    );
    v
}

/// The data file: `(n, k) -> count`, the cells n <= 7 and the heavy cells.
/// The cells `n <= 7`, the heavy cells, the totals.
type Table = (
    BTreeMap<(usize, usize), u64>,
    Vec<(usize, usize, u64)>,
    BTreeMap<usize, u64>,
);

fn data() -> serde_json::Value {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/data/census/cells.json");
    serde_json::from_str(&std::fs::read_to_string(path).unwrap()).unwrap()
}

/// `[n, k, count]` rows as a map.
fn rows(v: &serde_json::Value) -> BTreeMap<(usize, usize), u64> {
    v.as_array()
        .unwrap()
        .iter()
        .map(|r| {
            let a = r.as_array().unwrap();
            let u = |i: usize| a[i].as_u64().unwrap();
            ((u(0) as usize, u(1) as usize), u(2))
        })
        .collect()
}

fn table() -> Table {
    let j = data();
    let cells = rows(&j["cells"]);
    let heavy = j["census"]
        .as_array()
        .unwrap()
        .iter()
        .map(|e| {
            let u = |key: &str| e[key].as_u64().unwrap();
            (u("n") as usize, u("k") as usize, u("count"))
        })
        .collect();
    let totals = j["totals"]
        .as_object()
        .unwrap()
        .iter()
        .map(|(n, c)| (n.parse().unwrap(), c.as_u64().unwrap()))
        .collect();
    (cells, heavy, totals)
}

#[test]
fn labelled_count_equals_orbit_sum_up_to_6() {
    for n in 0..=6 {
        let c = check(n, None, &mut |_, _| {}).expect("check runs");
        assert_eq!(c.cells.len(), n + 1);
        for cell in &c.cells {
            assert_eq!(
                cell.labelled, cell.orbit_sum,
                "n = {n}, k = {}: labelled count against the orbit sum",
                cell.objects
            );
        }
        assert!(c.holds());
    }
}

#[test]
fn labelled_counter_variants_agree() {
    // Every identity set counted separately, and every table counted checked by the kernel:
    // the same numbers as the fast count (identities 0..k-1, times C(n, k)).
    for n in 0..=4 {
        for k in 0..=n {
            let fast = count(n, k, &Counting::default()).unwrap();
            let plain = count(
                n,
                k,
                &Counting {
                    every_identity_set: true,
                    kernel_check: true,
                },
            )
            .unwrap();
            assert_eq!(fast, plain, "n = {n}, k = {k}");
        }
    }
    // Known by hand: the monoids on {0, 1}, and (n = 3, k = 2) in the module's unit test.
    assert_eq!(count(2, 1, &Counting::default()).unwrap(), 4);
}

#[test]
fn automorphism_counts_of_known_categories() {
    use catcheck::construct::{cyclic_group, product_group};
    assert_eq!(automorphisms(&cyclic_group(5).unwrap()).unwrap(), 4); // (Z/5)^×
    assert_eq!(automorphisms(&product_group(2, 2).unwrap()).unwrap(), 6); // GL(2, 2)
    assert_eq!(automorphisms(&cyclic_group(8).unwrap()).unwrap(), 4);
}

#[test]
fn the_check_catches_a_missing_and_a_duplicated_class() {
    let n = 5;
    for k in 1..=3 {
        let cs = classes(n, k);
        let labelled = count(n, k, &Counting::default()).unwrap();
        assert_eq!(orbit_sum_of(n, &cs).unwrap(), labelled);
        // Drop one class: too small.
        assert!(orbit_sum_of(n, &cs[1..]).unwrap() < labelled, "k = {k}");
        // Add a relabelled copy of one class (a duplicate the enumerator must not produce):
        // too large.
        let c = &cs[cs.len() / 2];
        let mut perm: Vec<usize> = (0..n).collect();
        perm.rotate_left(1);
        let objs: Vec<usize> = (0..c.n_objects()).collect();
        let (copy, _) = relabel(c, &objs, &perm).expect("a relabelling");
        let mut dup: Vec<&Category> = cs.iter().collect();
        dup.push(&copy);
        assert!(orbit_sum_of(n, dup).unwrap() > labelled, "k = {k}");
    }
}

#[test]
fn census_table_marks_agree_with_the_public_table() {
    // The marks of the census table (BENCHMARKS.md) against the copy of the public table:
    // "matches" and "settles" cells have the public value, "new" cells are blank there, and a
    // value from the later version of the database is the same as catcheck's.
    let j = data();
    let public = rows(&j["public_table"]);
    let census = j["census"].as_array().unwrap();
    assert!(
        census.len() >= 40,
        "every cell 8 <= n <= 12 with n - k <= 7"
    );
    let mut marks = BTreeMap::new();
    for e in census {
        let (n, k) = (
            e["n"].as_u64().unwrap() as usize,
            e["k"].as_u64().unwrap() as usize,
        );
        let count = e["count"].as_u64().unwrap();
        let mark = e["mark"].as_str().unwrap();
        *marks.entry(mark.to_string()).or_insert(0) += 1;
        match mark {
            "matches" | "settles" => assert_eq!(public.get(&(n, k)), Some(&count), "({n}, {k})"),
            "new" => assert_eq!(public.get(&(n, k)), None, "({n}, {k})"),
            other => panic!("({n}, {k}): unknown mark {other}"),
        }
        assert_eq!(mark == "settles", [(9, 3), (10, 4)].contains(&(n, k)));
        if let Some(later) = e.get("later_database") {
            assert_eq!(later.as_u64(), Some(count), "({n}, {k})");
        }
    }
    assert_eq!(marks["settles"], 2);
    assert!(marks["new"] >= 9, "{marks:?}");
    // The public table's cells up to n = 7 are complete: every object number is there.
    for n in 1..=7 {
        for k in 1..=n {
            assert!(public.contains_key(&(n, k)), "public ({n}, {k})");
        }
    }
}

#[test]
fn cells_up_to_7_match_the_table() {
    let (cells, _, totals) = table();
    let public = rows(&data()["public_table"]);
    for n in 0..=7 {
        let s = enumerate(
            &Options {
                arrows: n,
                objects: None,
                skeletal: false,
            },
            &mut |_| {},
        );
        for k in 0..=n {
            let got = s.by_objects.get(&k).copied().unwrap_or(0);
            let want = cells.get(&(n, k)).copied().unwrap_or(0);
            assert_eq!(got, want, "cell (n, k) = ({n}, {k})");
            if n > 0 && k > 0 {
                assert_eq!(public.get(&(n, k)), Some(&got), "public table ({n}, {k})");
            }
        }
        assert_eq!(s.total(), totals[&n], "total n = {n}");
        let sum: u64 = (0..=n).filter_map(|k| cells.get(&(n, k))).sum();
        assert_eq!(sum, totals[&n], "the data file's cells add up, n = {n}");
    }
}

#[test]
fn json_is_exactly_one_document() {
    for args in [
        &["enumerate", "--arrows", "4", "--json"][..],
        &["enumerate", "--arrows", "5", "--objects", "2", "--json"][..],
        &["enumerate", "--arrows", "5", "--verify", "--json"][..],
        &["enumerate", "--arrows", "4", "--labelled-check", "--json"][..],
    ] {
        let (code, out, err) = run(args);
        assert_eq!(code, 0, "{err}");
        let j: serde_json::Value = serde_json::from_str(&out)
            .unwrap_or_else(|e| panic!("{args:?}: stdout is not one JSON document ({e}): {out}"));
        assert!(j.is_object(), "{args:?}");
    }
    let (_, out, _) = run(&["enumerate", "--arrows", "4", "--json"]);
    let j: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert_eq!(j["count"], "55");
    assert_eq!(j["by_objects"]["2"], "16");
}

#[test]
fn labelled_check_cli() {
    let (code, out, err) = run(&["enumerate", "--arrows", "5", "--labelled-check", "--json"]);
    assert_eq!(code, 0, "{err}");
    let j: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert_eq!(j["labelled"], j["orbit_sum"]);
    assert_eq!(j["holds"], true);
    let sum: u128 = j["cells"]
        .as_array()
        .unwrap()
        .iter()
        .map(|c| c["labelled"].as_str().unwrap().parse::<u128>().unwrap())
        .sum();
    assert_eq!(j["labelled"], sum.to_string());
    let (code, out, _) = run(&[
        "enumerate",
        "--arrows",
        "3",
        "--objects",
        "2",
        "--labelled-check",
    ]);
    assert_eq!(code, 0);
    assert!(out.contains("holds"), "{out}");
    assert!(out.contains("18"), "{out}"); // 3 classes, 6 labellings each
    let (code, _, err) = run(&["enumerate", "--arrows", "3", "--labelled-check", "--verify"]);
    assert_eq!(code, 2, "{err}");
}

#[test]
fn piped_output_has_no_progress() {
    // The test harness pipes stdout and stderr: no progress line, no carriage return.
    for args in [
        &["enumerate", "--arrows", "6"][..],
        &["enumerate", "--arrows", "4", "--labelled-check"][..],
    ] {
        let (code, out, err) = run(args);
        assert_eq!(code, 0, "{err}");
        assert!(err.is_empty(), "{args:?}: stderr {err:?}");
        assert!(
            !out.contains('\r') && !out.contains("shape "),
            "{args:?}: {out}"
        );
    }
}

#[test]
fn heavy_labelled_check_7() {
    if !heavy() {
        eprintln!("skipped: set CATCHECK_HEAVY=1 for the labelled check at n = 7, 2..7 objects");
        return;
    }
    for k in 2..=7 {
        let t = std::time::Instant::now();
        let c = check(7, Some(k), &mut |_, _| {}).unwrap();
        eprintln!("n = 7, k = {k}: {:?} in {:.1?}", c.cells[0], t.elapsed());
        assert!(c.holds(), "n = 7, k = {k}: {:?}", c.cells[0]);
    }
}

#[test]
fn heavy_census_cells_8_to_12() {
    if !heavy() {
        eprintln!("skipped: set CATCHECK_HEAVY=1 for the census cells 8 <= n <= 12");
        return;
    }
    let (_, cells, _) = table();
    for (n, k, want) in cells {
        let t = std::time::Instant::now();
        let (code, out, err) = run(&[
            "enumerate",
            "--arrows",
            &n.to_string(),
            "--objects",
            &k.to_string(),
            "--json",
        ]);
        assert_eq!(code, 0, "{err}");
        let j: serde_json::Value = serde_json::from_str(&out).unwrap();
        eprintln!("({n}, {k}) = {} in {:.1?}", j["count"], t.elapsed());
        assert_eq!(j["count"], want.to_string(), "cell ({n}, {k})");
    }
}

#[test]
fn a_cell_beyond_the_filler_is_undecided() {
    // The monoids of order 12 have a layout group of 11! - 1 permutations: too large for the
    // filler's tables, so the answer is "undecided" (exit 3) at once, not an attempt.
    let (code, out, _) = run(&["enumerate", "--arrows", "12", "--objects", "1", "--json"]);
    assert_eq!(code, 3, "{out}");
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert_eq!(v["undecided"], true);
    assert!(v["reason"].as_str().unwrap().contains("39916799"), "{v}");
    let (code, out, _) = run(&["enumerate", "--arrows", "12", "--objects", "1"]);
    assert_eq!(code, 3);
    assert!(
        out.starts_with("undecided: a shape with 1 object has"),
        "{out}"
    );
}

#[test]
fn census_cells_with_at_most_three_non_identity_arrows() {
    // The cheap cells of the census table (n - k <= 3, up to n = 12), in CI. The cells with
    // 11 and 12 objects need the shapes up to the objects without non-identity arrows: 12!
    // object permutations would not fit in memory.
    let (_, census, _) = table();
    let mut checked = 0;
    for (n, k, want) in census.into_iter().filter(|&(n, k, _)| n - k <= 3) {
        let s = enumerate(
            &Options {
                arrows: n,
                objects: Some(k),
                skeletal: false,
            },
            &mut |_| {},
        );
        assert_eq!(s.total(), want, "cell ({n}, {k})");
        checked += 1;
    }
    assert_eq!(checked, 20);
}
