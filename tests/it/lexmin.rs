//! Tests of the SmallCategories database's form (`catcheck canon --lexmin`): line for line equal
//! to the database's files for every cell up to 6 arrows (tests/data/smallcats, public domain),
//! equal to a brute force over the database's relabellings, invariant under relabelling, and
//! different for non-isomorphic categories.

use catcheck::canon::{canonical_form, lexmin_form, lexmin_form_with_budget, CanonError};
use catcheck::construct::{cyclic_group, relabel};
use catcheck::core::Category;
use catcheck::enumerate::{enumerate, Options};
use catcheck::theory::table;
use catcheck_gen::random::{random_relabel, rng};
use catcheck_gen::strategies::{cases, category_with_relabelling};
use proptest::prelude::*;
use std::collections::HashSet;
use std::path::PathBuf;

const EXE: &str = env!("CARGO_BIN_EXE_catcheck");

fn data(n: usize, k: usize) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join(format!("tests/data/smallcats/cats{n}-{k}.txt"))
}

/// The cells the database holds for `n <= 6`: `(0, 0)` and `1 <= k <= n`.
fn cells() -> Vec<(usize, usize)> {
    let mut v = vec![(0, 0)];
    for n in 1..=6 {
        for k in 1..=n {
            v.push((n, k));
        }
    }
    v
}

fn all(n: usize, objects: Option<usize>) -> Vec<Category> {
    let mut v = Vec::new();
    enumerate(
        &Options {
            arrows: n,
            objects,
            skeletal: false,
        },
        &mut |f| {
            v.push(
                f.category()
                    .expect("the kernel accepts every generated category"),
            )
        },
    );
    v
}

fn line(c: &Category) -> String {
    let cf = lexmin_form(c).expect("lexmin form");
    cf.verify(c).expect("the core accepts the relabelling");
    cf.table_line()
}

/// The least table over every relabelling with the identities first, by brute force (the
/// database's `process-minion-out`: the group `S_k × S_{n−k}`).
fn brute_force(c: &Category) -> Vec<usize> {
    let n = c.n_arrows();
    let ids: Vec<usize> = c.objects().map(|x| c.identity(x).index()).collect();
    let others: Vec<usize> = (0..n).filter(|a| !ids.contains(a)).collect();
    let mut best: Option<Vec<usize>> = None;
    for p in permutations(&ids) {
        for q in permutations(&others) {
            // at[new] = old
            let at: Vec<usize> = p.iter().chain(&q).copied().collect();
            let mut label = vec![0; n];
            for (new, &old) in at.iter().enumerate() {
                label[old] = new;
            }
            let mut t = Vec::with_capacity(n * n);
            for &g in &at {
                for &f in &at {
                    let h = c.compose(
                        catcheck::core::ids::ArrowId::new(g).unwrap(),
                        catcheck::core::ids::ArrowId::new(f).unwrap(),
                    );
                    t.push(h.map(|h| label[h.index()]).unwrap_or(n));
                }
            }
            if best.as_ref().is_none_or(|b| t < *b) {
                best = Some(t);
            }
        }
    }
    best.unwrap_or_default()
}

fn permutations(xs: &[usize]) -> Vec<Vec<usize>> {
    if xs.is_empty() {
        return vec![Vec::new()];
    }
    let mut out = Vec::new();
    for i in 0..xs.len() {
        let mut rest = xs.to_vec();
        let x = rest.remove(i);
        for mut p in permutations(&rest) {
            p.insert(0, x);
            out.push(p);
        }
    }
    out
}

fn sorted_lines(text: &str) -> Vec<String> {
    let mut v: Vec<String> = table::lines(text).map(|(_, l)| l.to_string()).collect();
    v.sort();
    v
}

#[test]
fn cli_lines_equal_the_database_files_up_to_six_arrows() {
    let dir = std::env::temp_dir().join(format!("catcheck-lexmin-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let mut total = 0;
    for (n, k) in cells() {
        let emit = dir.join(format!("e{n}-{k}.txt"));
        let (n_s, k_s) = (n.to_string(), k.to_string());
        let (st, _, err) = catcheck_gen::cli::run(
            EXE,
            &[
                "enumerate",
                "--arrows",
                &n_s,
                "--objects",
                &k_s,
                "--emit",
                emit.to_str().unwrap(),
            ],
        );
        assert_eq!(st, 0, "enumerate {n} {k}: {err}");
        let (st, out, err) = catcheck_gen::cli::run(
            EXE,
            &[
                "canon",
                "--format",
                "table",
                "--lexmin",
                emit.to_str().unwrap(),
            ],
        );
        assert_eq!(st, 0, "canon --lexmin of cell {n}-{k}: {err}");
        let db = std::fs::read_to_string(data(n, k)).unwrap();
        let db_lines: Vec<String> = table::lines(&db).map(|(_, l)| l.to_string()).collect();
        // the database's promise: each file is sorted
        let mut sorted_db = db_lines.clone();
        sorted_db.sort();
        assert_eq!(db_lines, sorted_db, "cats{n}-{k}.txt is sorted");
        let ours = sorted_lines(&out);
        assert_eq!(
            ours.len(),
            db_lines.len(),
            "cell {n}-{k}: {} classes, the database has {}",
            ours.len(),
            db_lines.len()
        );
        for (i, (a, b)) in ours.iter().zip(&sorted_db).enumerate() {
            assert_eq!(a, b, "cell {n}-{k}, sorted line {}", i + 1);
        }
        total += ours.len();
    }
    // 1 + 1 + 3 + 11 + 55 + 329 + 2858 (the database's totals for n <= 6)
    assert_eq!(total, 3258);
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn cli_json_carries_the_database_line() {
    let path = data(4, 2);
    let (st, out, err) = catcheck_gen::cli::run(
        EXE,
        &[
            "canon",
            "--format",
            "table",
            "--lexmin",
            "--json",
            path.to_str().unwrap(),
        ],
    );
    assert_eq!(st, 0, "{err}");
    let db = std::fs::read_to_string(&path).unwrap();
    let db_lines: Vec<&str> = table::lines(&db).map(|(_, l)| l).collect();
    let docs: Vec<serde_json::Value> = out
        .lines()
        .map(|l| serde_json::from_str(l).expect("JSON Lines"))
        .collect();
    assert_eq!(docs.len(), 16);
    for (d, l) in docs.iter().zip(&db_lines) {
        // a database line is its own least form
        let want: serde_json::Value = serde_json::from_str(l).unwrap();
        assert_eq!(d["canonical"], want);
        assert_eq!(d["form"], "lexmin");
        assert_eq!(d["objects"], 2);
        assert_eq!(d["arrows"], "4"); // a decimal string, as in every document
        assert_eq!(d["verified"], true);
    }
    // without --lexmin the form is the other canonical form
    let (st, out, _) = catcheck_gen::cli::run(
        EXE,
        &[
            "canon",
            "--format",
            "table",
            "--json",
            path.to_str().unwrap(),
        ],
    );
    assert_eq!(st, 0);
    assert!(out.lines().all(|l| l.contains("\"form\":\"canonical\"")));
}

#[test]
fn database_lines_are_fixed_points_under_shuffles() {
    // every database line for n = 6, shuffled, comes back as itself
    let mut seed = 0u64;
    for k in 1..=6 {
        let db = std::fs::read_to_string(data(6, k)).unwrap();
        for (no, l) in table::lines(&db).step_by(7) {
            let m = table::parse_matrix_with(
                l,
                &format!("line {no}"),
                &catcheck::theory::ReadLimits::unlimited(),
            )
            .unwrap();
            let c = Category::new(table::from_matrix(&m).unwrap()).unwrap();
            for _ in 0..3 {
                seed += 1;
                let r = random_relabel(&mut rng(seed), &c).0;
                assert_eq!(line(&r), l, "cats6-{k}.txt line {no}, seed {seed}");
            }
        }
    }
}

#[test]
fn equals_brute_force_and_separates_classes_up_to_five_arrows() {
    let mut seen = HashSet::new();
    let mut count = 0;
    for n in 0..=5 {
        for (i, c) in all(n, None).iter().enumerate() {
            let r = random_relabel(&mut rng(1000 + i as u64), c).0;
            let cf = lexmin_form(&r).unwrap();
            cf.verify(&r).unwrap();
            let want = brute_force(&r);
            let got: Vec<usize> = cf.certificate.iter().map(|&x| x as usize).collect();
            assert_eq!(got, want, "n = {n}, category {i}");
            // identities first
            for x in cf.category.objects() {
                assert!(cf.category.identity(x).index() < cf.category.n_objects());
            }
            assert_eq!(cf.table_line(), line(c), "n = {n}, category {i}: invariant");
            assert!(
                seen.insert(cf.table_line()),
                "n = {n}, category {i}: a repeated line"
            );
            count += 1;
        }
    }
    assert_eq!(count, 1 + 1 + 3 + 11 + 55 + 329);
}

#[test]
fn agrees_with_the_canonical_form_on_isomorphism() {
    // two categories have equal lexmin lines exactly when their canonical forms are equal
    let cs: Vec<Category> = all(4, None);
    for (i, a) in cs.iter().enumerate() {
        for (j, b) in cs.iter().enumerate() {
            let b = random_relabel(&mut rng((i * 100 + j) as u64), b).0;
            let same =
                canonical_form(a).unwrap().certificate == canonical_form(&b).unwrap().certificate;
            assert_eq!(line(a) == line(&b), same, "categories {i} and {j}");
            assert_eq!(same, i == j);
        }
    }
}

#[test]
fn cyclic_group_of_order_twelve() {
    // the least table puts an involution first: row 1 starts [1, 0] (1∘1 = 0 beats 1∘1 = 2)
    let z = cyclic_group(12).unwrap();
    let want = line(&z);
    let m = table::parse_matrix_with(&want, "lexmin", &catcheck::theory::ReadLimits::unlimited())
        .unwrap();
    assert_eq!(&m[1][..2], &[1, 0]);
    assert_eq!(m[0], (0..12).collect::<Vec<_>>());
    let (r, _) = relabel(&z, &[0], &[0, 7, 3, 11, 5, 9, 1, 4, 8, 2, 10, 6]).unwrap();
    assert_eq!(line(&r), want);
    for seed in 0..5 {
        assert_eq!(line(&random_relabel(&mut rng(seed), &z).0), want);
    }
}

#[test]
fn groups_equal_brute_force() {
    // groups have many automorphisms (the orbit pruning's case): Z6, Z2 × Z4, S3 and Z7,
    // relabelled, against all (n-1)! relabellings
    use catcheck::construct::{product_group, transformation_monoid};
    let gs = [
        cyclic_group(6).unwrap(),
        cyclic_group(7).unwrap(),
        product_group(2, 4).unwrap(),
        product_group(2, 2).unwrap(),
        transformation_monoid(3, &[vec![1, 0, 2], vec![1, 2, 0]]).unwrap(),
    ];
    let sizes: Vec<usize> = gs.iter().map(|g| g.n_arrows()).collect();
    assert_eq!(sizes, [6, 7, 8, 4, 6]);
    for (i, g) in gs.iter().enumerate() {
        for seed in 0..3 {
            let r = random_relabel(&mut rng(seed), g).0;
            let cf = lexmin_form(&r).unwrap();
            let got: Vec<usize> = cf.certificate.iter().map(|&x| x as usize).collect();
            assert_eq!(got, brute_force(&r), "group {i}, seed {seed}");
        }
    }
}

#[test]
fn out_of_budget_is_an_error() {
    let z = cyclic_group(6).unwrap();
    match lexmin_form_with_budget(&z, 2) {
        Err(CanonError::OutOfBudget { nodes }) => assert!(nodes > 2),
        other => panic!("expected OutOfBudget, got {other:?}"),
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(cases(64)))]
    #[test]
    fn invariant_under_relabelling((c, po, pa) in category_with_relabelling()) {
        prop_assume!(c.n_arrows() <= 12);
        let (r, _) = relabel(&c, &po, &pa).unwrap();
        prop_assert_eq!(line(&c), line(&r));
    }
}
