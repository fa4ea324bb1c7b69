//! Tests of `catcheck enumerate`: the published totals, an independent brute-force count, the
//! core's axiom check on every emitted category, distinct canonical forms, skeletons.
//!
//! Heavy runs (n = 6, 7, 8 totals through the binary) need `CATCHECK_HEAVY=1`.

use catcheck::canon::canonical_form;
use catcheck::core::axioms::{check_category, AssocMethod};
use catcheck::core::explicit::FiniteCategory;
use catcheck::enumerate::{enumerate, is_skeletal, Options};
use catcheck::search::skeleton::skeleton;
use catcheck::theory::table;
use catcheck_gen::families::all_categories;
use std::collections::{BTreeMap, HashSet};

/// OEIS A125696: categories with n arrows up to isomorphism, n = 0..7.
const TOTALS: [u64; 8] = [1, 1, 3, 11, 55, 329, 2858, 36440];
/// OEIS A058129: monoids of order n, n = 0..7 (0 for n = 0: a monoid has a unit).
const MONOIDS: [u64; 8] = [0, 1, 2, 7, 35, 228, 2237, 31559];

fn heavy() -> bool {
    std::env::var("CATCHECK_HEAVY").is_ok_and(|v| v == "1")
}

fn run(args: &[&str]) -> (i32, String, String) {
    catcheck_gen::cli::run(env!("CARGO_BIN_EXE_catcheck"), args)
}

use catcheck_gen::cli::last_json;

#[test]
fn totals_up_to_5() {
    for n in 0..=5 {
        let s = enumerate(
            &Options {
                arrows: n,
                objects: None,
                skeletal: false,
            },
            &mut |_| {},
        );
        assert_eq!(s.total(), TOTALS[n], "n = {n}");
        assert_eq!(
            s.by_objects.get(&1).copied().unwrap_or(0),
            MONOIDS[n],
            "monoids n = {n}"
        );
    }
}

#[test]
fn cli_json_totals_up_to_5() {
    for (n, total) in TOTALS.iter().enumerate().take(6) {
        let (code, out, err) = run(&["enumerate", "--arrows", &n.to_string(), "--json"]);
        assert_eq!(code, 0, "{err}");
        let j = last_json(&out);
        assert_eq!(j["count"], total.to_string(), "n = {n}");
    }
    let (code, out, _) = run(&["enumerate", "--arrows", "5", "--objects", "1", "--json"]);
    assert_eq!(code, 0);
    let j = last_json(&out);
    assert_eq!(j["count"], "228");
    assert_eq!(j["by_objects"]["1"], "228");
}

#[test]
fn heavy_totals_6_and_7() {
    if !heavy() {
        eprintln!("skipped: set CATCHECK_HEAVY=1 for n = 6, 7");
        return;
    }
    for n in 6..=7 {
        let (code, out, err) = run(&["enumerate", "--arrows", &n.to_string(), "--json"]);
        assert_eq!(code, 0, "{err}");
        let j = last_json(&out);
        assert_eq!(j["count"], TOTALS[n].to_string(), "n = {n}");
        assert_eq!(
            j["by_objects"]["1"],
            MONOIDS[n].to_string(),
            "monoids n = {n}"
        );
    }
    let (code, out, err) = run(&["enumerate", "--arrows", "6", "--verify", "--json"]);
    assert_eq!(code, 0, "{err}");
    assert_eq!(last_json(&out)["verified"], true);
}

/// n = 8 (1,723,286 categories, about two minutes in a release build): with
/// `CATCHECK_HEAVY=1`, and best run as `cargo test --release`.
#[test]
fn heavy_total_8() {
    if !heavy() {
        eprintln!("skipped: set CATCHECK_HEAVY=1 for n = 8");
        return;
    }
    let (code, out, err) = run(&["enumerate", "--arrows", "8", "--json"]);
    assert_eq!(code, 0, "{err}");
    let j = last_json(&out);
    assert_eq!(j["count"], "1723286");
    assert_eq!(j["by_objects"]["1"], "1668997"); // OEIS A058129, n = 8
}

#[test]
fn every_emitted_is_a_category_and_distinct() {
    for n in 0..=5 {
        let cats = all_categories(n);
        let mut forms = HashSet::new();
        for c in &cats {
            let r = check_category(c, AssocMethod::Reference, 1);
            assert!(r.violations.is_empty(), "{}", table::to_line(c));
            assert_eq!(c.n_arrows(), n);
            let cf = canonical_form(c).expect("canonical form");
            assert!(
                forms.insert(cf.certificate.clone()),
                "two emitted categories are isomorphic: {}",
                table::to_line(c)
            );
        }
    }
}

#[test]
fn emit_file_round_trips() {
    let dir = std::env::temp_dir().join(format!("catcheck-enum-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("c4.txt");
    let (code, out, err) = run(&[
        "enumerate",
        "--arrows",
        "4",
        "--emit",
        path.to_str().unwrap(),
        "--json",
    ]);
    assert_eq!(code, 0, "{err}");
    assert_eq!(last_json(&out)["count"], "55");
    let text = std::fs::read_to_string(&path).unwrap();
    let lines: Vec<_> = table::lines(&text).collect();
    assert_eq!(lines.len(), 55);
    let mut by = BTreeMap::new();
    for (k, l) in lines {
        let m = table::parse_matrix_with(
            l,
            &format!("line {k}"),
            &catcheck::theory::ReadLimits::unlimited(),
        )
        .unwrap();
        let c = table::from_matrix(&m).expect("a category structure");
        assert!(check_category(&c, AssocMethod::Reference, 1)
            .violations
            .is_empty());
        *by.entry(c.n_objects()).or_insert(0) += 1;
    }
    assert_eq!(by, BTreeMap::from([(1, 35), (2, 16), (3, 3), (4, 1)]));
    // `catcheck canon --format table` reads the emitted file: one form per line, exit 0.
    let (code, out, err) = run(&["canon", "--format", "table", path.to_str().unwrap()]);
    assert_eq!(code, 0, "{err}");
    assert_eq!(out.lines().count(), 55);
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn skeletal_filter_and_skeletons() {
    // Skeletal counts, and: the skeleton of every category with n arrows is skeletal, equivalent
    // in size to its iso classes, and among the skeletal categories with at most n arrows.
    let mut skeletal_forms: HashSet<Vec<u32>> = HashSet::new();
    let expected_skeletal = [1u64, 1, 3, 11, 54, 328];
    for (n, &expected) in expected_skeletal.iter().enumerate() {
        let mut count = 0;
        enumerate(
            &Options {
                arrows: n,
                objects: None,
                skeletal: true,
            },
            &mut |f| {
                assert!(f.skeletal);
                count += 1;
                skeletal_forms.insert(canonical_form(&f.category().unwrap()).unwrap().certificate);
            },
        );
        assert_eq!(count, expected, "n = {n}");
        for c in all_categories(n) {
            let s = skeleton(&c).expect("skeleton").category;
            assert!(check_category(&s, AssocMethod::Reference, 1)
                .violations
                .is_empty());
            let is_sk = s.n_objects() == c.n_objects();
            assert_eq!(is_sk, skeletal_by_table(&c), "{}", table::to_line(&c));
            assert!(
                skeletal_forms.contains(&canonical_form(&s).unwrap().certificate),
                "skeleton of {} not among the skeletal categories",
                table::to_line(&c)
            );
        }
    }
    let (code, out, _) = run(&["enumerate", "--arrows", "5", "--skeletal", "--json"]);
    assert_eq!(code, 0);
    assert_eq!(last_json(&out)["count"], "328");
}

/// Skeletal by the definition, on the explicit category (independent of the enumerator's test).
fn skeletal_by_table(c: &FiniteCategory) -> bool {
    for x in c.objects() {
        for y in c.objects() {
            if x < y
                && c.hom(x, y)
                    .any(|f| catcheck::core::functor::inverse(c, f).is_some())
            {
                return false;
            }
        }
    }
    true
}

#[test]
fn is_skeletal_agrees_with_definition() {
    for n in 0..=5 {
        enumerate(
            &Options {
                arrows: n,
                objects: None,
                skeletal: false,
            },
            &mut |f| {
                assert_eq!(
                    is_skeletal(f.layout, f.table),
                    skeletal_by_table(&f.category().unwrap())
                );
            },
        );
    }
}

// ---------------------------------------------------------------------------------------------
// Brute force, independent of the enumerator and of the canonical form.

fn permutations(n: usize) -> Vec<Vec<usize>> {
    if n == 0 {
        return vec![vec![]];
    }
    let mut out = Vec::new();
    for p in permutations(n - 1) {
        for i in 0..=p.len() {
            let mut q = p.clone();
            q.insert(i, n - 1);
            out.push(q);
        }
    }
    out
}

/// The smallest relabelling of a full matrix (`n` = undefined) over all arrow permutations.
fn min_key(m: &[Vec<usize>], perms: &[Vec<usize>]) -> Vec<usize> {
    let n = m.len();
    let mut best: Option<Vec<usize>> = None;
    for p in perms {
        let mut k = vec![0usize; n * n];
        for g in 0..n {
            for f in 0..n {
                let v = m[g][f];
                k[p[g] * n + p[f]] = if v == n { n } else { p[v] };
            }
        }
        if best.as_ref().is_none_or(|b| k < *b) {
            best = Some(k);
        }
    }
    best.unwrap_or_default()
}

/// n ≤ 3: every (n+1)^(n²) matrix, read by the table reader and filtered by the core's check.
fn brute_all_tables(n: usize) -> BTreeMap<usize, usize> {
    let perms = permutations(n);
    let cells = n * n;
    let total = (n + 1).pow(cells as u32);
    let mut classes: BTreeMap<usize, HashSet<Vec<usize>>> = BTreeMap::new();
    for code in 0..total {
        let mut x = code;
        let mut m = vec![vec![0usize; n]; n];
        for i in 0..cells {
            m[i / n][i % n] = x % (n + 1);
            x /= n + 1;
        }
        let Ok(c) = table::from_matrix(&m) else {
            continue;
        };
        if !check_category(&c, AssocMethod::Reference, 1)
            .violations
            .is_empty()
        {
            continue;
        }
        classes
            .entry(c.n_objects())
            .or_default()
            .insert(min_key(&m, &perms));
    }
    classes.into_iter().map(|(k, s)| (k, s.len())).collect()
}

/// n = 4: identities are arrows 0..k (any category is isomorphic to one so labelled), every
/// choice of ends for the other arrows, every well-typed table, associativity checked directly.
fn brute_typed(n: usize) -> BTreeMap<usize, usize> {
    let perms = permutations(n);
    let mut out = BTreeMap::new();
    for k in 1..=n {
        let s = n - k;
        let mut classes: HashSet<Vec<usize>> = HashSet::new();
        let ends_total = (k * k).pow(s as u32);
        for code in 0..ends_total {
            let mut x = code;
            let mut dom: Vec<usize> = (0..k).collect();
            let mut cod: Vec<usize> = (0..k).collect();
            for _ in 0..s {
                dom.push((x % (k * k)) / k);
                cod.push(x % k);
                x /= k * k;
            }
            let mut m = vec![vec![n; n]; n];
            for f in 0..n {
                m[cod[f]][f] = f;
                m[f][dom[f]] = f;
            }
            let cells: Vec<(usize, usize)> = (k..n)
                .flat_map(|g| (k..n).map(move |f| (g, f)))
                .filter(|&(g, f)| cod[f] == dom[g])
                .collect();
            let cands: Vec<Vec<usize>> = cells
                .iter()
                .map(|&(g, f)| {
                    (0..n)
                        .filter(|&h| dom[h] == dom[f] && cod[h] == cod[g])
                        .collect()
                })
                .collect();
            if cands.iter().any(|c| c.is_empty()) {
                continue;
            }
            let mut idx = vec![0usize; cells.len()];
            loop {
                for (i, &(g, f)) in cells.iter().enumerate() {
                    m[g][f] = cands[i][idx[i]];
                }
                let mut assoc = true;
                't: for a in 0..n {
                    for b in 0..n {
                        if m[a][b] == n {
                            continue;
                        }
                        for c in 0..n {
                            if m[b][c] == n {
                                continue;
                            }
                            if m[m[a][b]][c] != m[a][m[b][c]] {
                                assoc = false;
                                break 't;
                            }
                        }
                    }
                }
                if assoc {
                    classes.insert(min_key(&m, &perms));
                }
                // next combination
                let mut i = 0;
                loop {
                    if i == cells.len() {
                        break;
                    }
                    idx[i] += 1;
                    if idx[i] < cands[i].len() {
                        break;
                    }
                    idx[i] = 0;
                    i += 1;
                }
                if i == cells.len() {
                    break;
                }
            }
        }
        out.insert(k, classes.len());
    }
    out
}

fn enumerated_by_objects(n: usize) -> BTreeMap<usize, usize> {
    let s = enumerate(
        &Options {
            arrows: n,
            objects: None,
            skeletal: false,
        },
        &mut |_| {},
    );
    s.by_objects
        .into_iter()
        .filter(|&(_, c)| c > 0)
        .map(|(k, c)| (k, c as usize))
        .collect()
}

#[test]
fn brute_force_every_table_up_to_3() {
    for n in 1..=3 {
        assert_eq!(brute_all_tables(n), enumerated_by_objects(n), "n = {n}");
    }
}

#[test]
fn brute_force_typed_tables_4() {
    let b = brute_typed(4);
    assert_eq!(b, BTreeMap::from([(1, 35), (2, 16), (3, 3), (4, 1)]));
    assert_eq!(b, enumerated_by_objects(4));
    assert_eq!(brute_typed(3), enumerated_by_objects(3));
}

#[test]
fn usage_errors() {
    let (code, _, err) = run(&["enumerate", "--arrows", "99"]);
    assert_eq!(code, 2);
    assert!(err.contains("--arrows 99"), "{err}");
    let (code, _, err) = run(&["enumerate", "--arrows", "3", "--objects", "4"]);
    assert_eq!(code, 2);
    assert!(err.contains("--objects 4"), "{err}");
    let (code, _, err) = run(&["enumerate", "--arrows", "3", "--emit", "/nonexistent/dir/x"]);
    assert_eq!(code, 2);
    assert!(err.contains("--emit"), "{err}");
}
