//! The library side of categories of mobility: ranking, the block model's counts and moves
//! against brute force, `Mob` against a brute-force closure, coarse-graining, sections and
//! critical states against brute force on small random composites.

use catcheck::core::ids::ObjId;
use catcheck::core::thin::Preorder;
use catcheck::core::thin_functor::{check_monotone, MonotoneMap};
use catcheck::mob::coarse::coarse_grain;
use catcheck::mob::composite::{Composite, PartSpec};
use catcheck::mob::critical::critical_states;
use catcheck::mob::section::sections;
use catcheck::mob::system::from_object;
use catcheck::mob::{BlockModel, Ranker, TransitionSystem};
use catcheck::search::Budget;
use num_bigint::BigUint;
use proptest::prelude::*;
use std::collections::BTreeSet;

fn compositions(m: usize, b: usize) -> Vec<Vec<u32>> {
    if m == 1 {
        return vec![vec![b as u32]];
    }
    let mut out = Vec::new();
    for c in 0..=b {
        for mut rest in compositions(m - 1, b - c) {
            rest.insert(0, c as u32);
            out.push(rest);
        }
    }
    out
}

fn brute_moves(a: &[u32]) -> Vec<Vec<u32>> {
    let mut out = Vec::new();
    for i in 0..a.len().saturating_sub(1) {
        for (s, d) in [(i, i + 1), (i + 1, i)] {
            if a[s] > 0 {
                let mut b = a.to_vec();
                b[s] -= 1;
                b[d] += 1;
                out.push(b);
            }
        }
    }
    out
}

#[test]
fn ranking_is_a_bijection_and_moves_are_the_brute_force_moves() {
    for m in 1..=6 {
        for b in 0..=6 {
            let r = Ranker::with_limit(m, b, 1 << 20).unwrap();
            let all = compositions(m, b);
            assert_eq!(r.total(), all.len(), "m={m} b={b}");
            let mut seen = BTreeSet::new();
            let mut it = r.iter();
            let mut i = 0u64;
            while let Some(c) = it.next_counts() {
                let c = c.to_vec();
                assert_eq!(r.rank(&c), i, "m={m} b={b} {c:?}");
                assert_eq!(r.unrank(i), c);
                assert!(seen.insert(c.clone()));
                let fast: BTreeSet<u64> = r.moves_of(&c, i).into_iter().collect();
                let slow: BTreeSet<u64> = brute_moves(&c).iter().map(|x| r.rank(x)).collect();
                assert_eq!(fast, slow, "m={m} b={b} {c:?}");
                i += 1;
            }
            assert_eq!(i as usize, all.len());
            let edges = r.all_moves();
            assert_eq!(edges, catcheck::mob::block::hashed_moves(&r), "m={m} b={b}");
            let brute: usize = all.iter().map(|a| brute_moves(a).len()).sum();
            assert_eq!(edges.len(), brute);
        }
    }
}

#[test]
fn block_model_counts_match_enumeration_and_the_paper() {
    for (n, s, b) in [
        (8u64, 0u64, 3u64),
        (16, 2, 4),
        (16, 1, 3),
        (64, 4, 5),
        (8, 3, 8),
    ] {
        let m = BlockModel::new(n, s, Some(b)).unwrap();
        let all = compositions(m.areas as usize, b as usize);
        let moves: usize = all.iter().map(|a| brute_moves(a).len()).sum();
        assert_eq!(m.n_states(), BigUint::from(all.len()));
        assert_eq!(m.n_moves(), BigUint::from(moves));
        let mob = m.build(1 << 20).unwrap();
        assert_eq!(mob.preorder.n_objects(), all.len());
        assert_eq!(mob.n_generating(), moves);
        assert_eq!(mob.preorder.n_components(), 1);
    }
    let s7 = BlockModel::new(1024, 7, None).unwrap();
    assert_eq!(s7.n_states().to_string(), "6435");
    assert_eq!(s7.n_moves().to_string(), "48048");
    let s6 = BlockModel::new(1024, 6, None).unwrap();
    assert_eq!(s6.n_states().to_string(), "300540195");
    assert!(s6.build(1_000_000).is_err());
}

#[test]
fn coarse_graining_is_a_functor_onto_the_coarse_model() {
    for (n, s, b) in [(1024u64, 7u64, 8u64), (64, 3, 4), (16, 0, 3), (8, 2, 5)] {
        let fine = BlockModel::new(n, s, Some(b)).unwrap();
        let coarse = BlockModel::new(n, s + 1, Some(b)).unwrap();
        let (f, (mf, mc)) = coarse_grain(&fine, &coarse, 1 << 20).unwrap();
        assert!(check_monotone(&mf.preorder, &mc.preorder, &f, 1).is_empty());
        let rf = fine.ranker(1 << 20).unwrap();
        let rc = coarse.ranker(1 << 20).unwrap();
        let mut hit = vec![false; rc.total()];
        for (i, y) in f.objects.iter().enumerate() {
            let c = rf.unrank(i as u64);
            let d = rc.unrank(y.index() as u64);
            for k in 0..d.len() {
                assert_eq!(d[k], c[2 * k] + c[2 * k + 1]);
            }
            hit[y.index()] = true;
        }
        assert!(hit.iter().all(|&h| h));
    }
    let a = BlockModel::new(64, 3, Some(4)).unwrap();
    let b = BlockModel::new(64, 4, Some(5)).unwrap();
    assert!(coarse_grain(&a, &b, 1000).is_err());
}

fn closure(n: usize, edges: &[(usize, usize)]) -> Vec<Vec<bool>> {
    let mut r = vec![vec![false; n]; n];
    for (i, row) in r.iter_mut().enumerate() {
        row[i] = true;
    }
    for &(a, b) in edges {
        r[a][b] = true;
    }
    for k in 0..n {
        for i in 0..n {
            for j in 0..n {
                if r[i][k] && r[k][j] {
                    r[i][j] = true;
                }
            }
        }
    }
    r
}

fn system() -> impl Strategy<Value = (usize, usize, Vec<(usize, usize)>)> {
    (1usize..8).prop_flat_map(|n| {
        (
            Just(n),
            0..n,
            proptest::collection::vec((0..n, 0..n), 0..(3 * n)),
        )
    })
}

/// All bijections `a → b` that preserve and reflect `≤` (brute force).
fn brute_isomorphic(a: &Preorder, b: &Preorder) -> bool {
    let n = a.n_objects();
    if n != b.n_objects() {
        return false;
    }
    let mut perm: Vec<usize> = (0..n).collect();
    fn next(p: &mut [usize]) -> bool {
        let n = p.len();
        if n < 2 {
            return false;
        }
        let mut i = n - 1;
        while i > 0 && p[i - 1] >= p[i] {
            i -= 1;
        }
        if i == 0 {
            return false;
        }
        let mut j = n - 1;
        while p[j] <= p[i - 1] {
            j -= 1;
        }
        p.swap(i - 1, j);
        p[i..].reverse();
        true
    }
    let o = |i: usize| ObjId::from_u32(i as u32);
    loop {
        let ok = (0..n).all(|x| (0..n).all(|y| a.le(o(x), o(y)) == b.le(o(perm[x]), o(perm[y]))));
        if ok {
            return true;
        }
        if !next(&mut perm) {
            return false;
        }
    }
}

proptest! {
    #[test]
    fn mob_is_reachability_from_the_initial_state((n, init, steps) in system()) {
        let ts = TransitionSystem::new(n, init, steps.clone(), None).unwrap();
        let mob = ts.mob().unwrap();
        let r = closure(n, &steps);
        let reach: Vec<usize> = (0..n).filter(|&s| r[init][s]).collect();
        prop_assert_eq!(mob.preorder.n_objects(), reach.len());
        let mut arrows = 0u64;
        for &x in &reach {
            for &y in &reach {
                let (ox, oy) = (mob.object_of(x).unwrap(), mob.object_of(y).unwrap());
                prop_assert_eq!(mob.preorder.le(ox, oy), r[x][y]);
                arrows += r[x][y] as u64;
            }
        }
        prop_assert_eq!(mob.preorder.n_arrows(), BigUint::from(arrows));
        for (s, &reached) in r[init].iter().enumerate() {
            prop_assert_eq!(mob.object_of(s).is_some(), reached);
        }
        // Mob from x: the up-set, with the order restricted.
        for x in mob.preorder.objects() {
            let (sub, members) = from_object(&mob.preorder, x);
            let up: Vec<ObjId> = mob.preorder.objects().filter(|&y| mob.preorder.le(x, y)).collect();
            prop_assert_eq!(&members, &up);
            for (i, &a) in members.iter().enumerate() {
                for (j, &b) in members.iter().enumerate() {
                    prop_assert_eq!(sub.le(ObjId::from_u32(i as u32), ObjId::from_u32(j as u32)), mob.preorder.le(a, b));
                }
            }
        }
    }

    #[test]
    fn sections_and_critical_states_match_brute_force(
        (n, init, steps) in system(),
        rl in proptest::collection::vec(0u8..3, 8),
        tl in proptest::collection::vec(0u8..3, 8),
    ) {
        let ts = TransitionSystem::new(n, init, steps, None).unwrap();
        let mob = ts.mob().unwrap();
        let labels = |v: &[u8]| (0..n).map(|i| v[i].to_string()).collect::<Vec<_>>();
        let comp = Composite::new(mob, vec![
            PartSpec::Derived { name: "robot".into(), labels: labels(&rl) },
            PartSpec::Derived { name: "target".into(), labels: labels(&tl) },
        ]).unwrap();
        let c = &comp.mob.preorder;
        let robot = comp.part("robot").unwrap();
        let target = comp.part("target").unwrap();
        let (r, pr) = (&robot.mob, robot.projection.as_ref().unwrap());
        let (t, pt) = (&target.mob, target.projection.as_ref().unwrap());
        prop_assert!(check_monotone(c, r, pr, 1).is_empty());
        prop_assert!(check_monotone(c, t, pt, 1).is_empty());
        // Sections by brute force: every choice in the fibres, kept when monotone.
        let fibres: Vec<Vec<ObjId>> = r.objects()
            .map(|y| c.objects().filter(|x| pr.objects[x.index()] == y).collect())
            .collect();
        let mut count = 0u64;
        let mut idx = vec![0usize; fibres.len()];
        'outer: loop {
            let s = MonotoneMap { objects: idx.iter().enumerate().map(|(i, &j)| fibres[i][j]).collect() };
            if check_monotone(r, c, &s, 1).is_empty() { count += 1; }
            for i in 0..idx.len() {
                idx[i] += 1;
                if idx[i] < fibres[i].len() { continue 'outer; }
                idx[i] = 0;
            }
            break;
        }
        let found = sections(c, r, pr, 1 << 20);
        prop_assert!(found.complete);
        prop_assert_eq!(found.count, BigUint::from(count));
        prop_assert_eq!(found.example.is_some(), count > 0);
        // Critical states by brute force.
        let cs = critical_states(c, t, pt, &Budget::unlimited()).unwrap();
        prop_assert!(cs.undecided.is_empty());
        for x in c.objects() {
            let (a, _) = from_object(c, x);
            let (b, _) = from_object(t, pt.objects[x.index()]);
            prop_assert_eq!(cs.critical.contains(&x), brute_isomorphic(&a, &b));
        }
    }
}

/// `CATCHECK_HEAVY=1`: the block model at scale 6 with 8 blocks (490,314 arrangements, 5,116,320
/// moves) and its coarse-graining to scale 7, checked by the core.
#[test]
fn heavy_block_model_at_scale_6() {
    if std::env::var("CATCHECK_HEAVY").ok().as_deref() != Some("1") {
        eprintln!("skipped: set CATCHECK_HEAVY=1");
        return;
    }
    let fine = BlockModel::new(1024, 6, Some(8)).unwrap();
    let coarse = BlockModel::new(1024, 7, Some(8)).unwrap();
    let (f, (mf, mc)) = coarse_grain(&fine, &coarse, 1_000_000).unwrap();
    assert_eq!(mf.preorder.n_objects(), 490_314);
    assert_eq!(mf.n_generating(), 5_116_320);
    assert_eq!(mf.preorder.n_components(), 1);
    assert_eq!(mc.preorder.n_objects(), 6435);
    assert!(check_monotone(&mf.preorder, &mc.preorder, &f, 1).is_empty());
}

fn preorder() -> impl Strategy<Value = Preorder> {
    (1usize..6).prop_flat_map(|n| {
        proptest::collection::vec((0..n, 0..n), 0..(2 * n))
            .prop_map(move |e| Preorder::from_relation(n, &e).unwrap())
    })
}

proptest! {
    #[test]
    fn functor_is_equivalence_matches_brute_force(
        p in preorder(),
        q in preorder(),
        img in proptest::collection::vec(0usize..6, 6),
    ) {
        let f = MonotoneMap {
            objects: (0..p.n_objects())
                .map(|i| ObjId::from_u32((img[i] % q.n_objects()) as u32))
                .collect(),
        };
        if !check_monotone(&p, &q, &f, 1).is_empty() {
            return Ok(());
        }
        let o = |i: usize| ObjId::from_u32(i as u32);
        let full = (0..p.n_objects()).all(|x| {
            (0..p.n_objects()).all(|y| !q.le(f.objects[x], f.objects[y]) || p.le(o(x), o(y)))
        });
        let ess = (0..q.n_objects()).all(|y| f.objects.iter().any(|&fx| q.iso(fx, o(y))));
        let got = catcheck::mob::thin_iso::thin_functor_is_equivalence(&p, &q, &f);
        prop_assert_eq!(got.is_ok(), full && ess, "{:?}", got);
    }
}

fn json_value() -> impl Strategy<Value = serde_json::Value> {
    use serde_json::json;
    let leaf = prop_oneof![
        Just(json!(null)),
        Just(json!(-1)),
        Just(json!(0)),
        Just(json!(1)),
        Just(json!(3)),
        Just(json!(1024)),
        Just(json!(4294967296u64)),
        Just(json!(1.5)),
        Just(json!("a")),
        Just(json!("b")),
        Just(json!("S")),
        Just(json!(true)),
    ];
    leaf.prop_recursive(3, 24, 4, |inner| {
        prop_oneof![
            proptest::collection::vec(inner.clone(), 0..4).prop_map(serde_json::Value::Array),
            proptest::collection::vec(
                (
                    prop_oneof![
                        Just("states"),
                        Just("n_states"),
                        Just("initial"),
                        Just("steps"),
                        Just("parts"),
                        Just("robot"),
                        Just("target"),
                        Just("projection"),
                        Just("system"),
                        Just("n"),
                        Just("scale"),
                        Just("blocks"),
                        Just("source")
                    ],
                    inner
                ),
                0..4
            )
            .prop_map(|kv| serde_json::Value::Object(
                kv.into_iter().map(|(k, v)| (k.to_string(), v)).collect()
            )),
        ]
    })
}

proptest! {
    /// The readers of the mob kinds never panic, whatever the entry holds.
    #[test]
    fn mob_readers_never_panic(
        kinds in proptest::collection::vec(
            prop_oneof![Just("transition_system"), Just("composite"), Just("block_model"), Just("coarse_grain")],
            1..4),
        bodies in proptest::collection::vec(json_value(), 4),
    ) {
        let mut entries = Vec::new();
        for (i, k) in kinds.iter().enumerate() {
            let mut e = match bodies[i].clone() {
                serde_json::Value::Object(m) => m,
                _ => serde_json::Map::new(),
            };
            e.insert("kind".into(), serde_json::json!(k));
            e.insert("name".into(), serde_json::json!(["a", "b", "S", "T"][i]));
            entries.push(serde_json::Value::Object(e));
        }
        let text = serde_json::json!({"entries": entries}).to_string();
        let _ = catcheck::mob::read::parse_str_within(&text, "fuzz.json", &catcheck::budget::Budget::unlimited());
    }
}

fn count_leaves(v: &serde_json::Value) -> usize {
    match v {
        serde_json::Value::Array(a) => a.iter().map(count_leaves).sum(),
        serde_json::Value::Object(m) => m.values().map(count_leaves).sum(),
        _ => 1,
    }
}

/// Replaces the `n`-th leaf (depth first); returns whether it was found.
fn replace_leaf(v: &mut serde_json::Value, n: &mut usize, new: &serde_json::Value) -> bool {
    match v {
        serde_json::Value::Array(a) => a.iter_mut().any(|x| replace_leaf(x, n, new)),
        serde_json::Value::Object(m) => m.values_mut().any(|x| replace_leaf(x, n, new)),
        leaf => {
            if *n == 0 {
                *leaf = new.clone();
                true
            } else {
                *n -= 1;
                false
            }
        }
    }
}

proptest! {
    /// One leaf of a scene replaced by another value: read or rejected, never a panic.
    #[test]
    fn mutated_scenes_never_panic(
        file in prop_oneof![
            Just("theories/rigid_gripper.json"),
            Just("theories/jamming_gripper.json"),
            Just("theories/gripper_s7.json"),
            Just("tests/data/mob/named_system.json"),
        ],
        picks in proptest::collection::vec((any::<usize>(), json_value()), 1..3),
    ) {
        let path = format!("{}/{file}", env!("CARGO_MANIFEST_DIR"));
        let mut v: serde_json::Value =
            serde_json::from_str(&std::fs::read_to_string(path).unwrap()).unwrap();
        for (i, new) in picks {
            let mut k = i % count_leaves(&v);
            prop_assert!(replace_leaf(&mut v, &mut k, &new));
        }
        let _ = catcheck::mob::read::parse_str_within(&v.to_string(), "mutated.json", &catcheck::budget::Budget::unlimited());
    }
}

#[test]
fn definition_11_reads_the_searches_clock() {
    use catcheck::mob::definitions::Options;
    use catcheck::mob::robot_report;
    // Two isomorphic composite states over one robot state: P_robot is an equivalence and not
    // an isomorphism, so Definition 11 asks whether it is an equivalence.
    let c = Preorder::from_relation(2, &[(0, 1), (1, 0)]).unwrap();
    let r = Preorder::from_relation(1, &[]).unwrap();
    let pr = MonotoneMap {
        objects: vec![ObjId::from_u32(0), ObjId::from_u32(0)],
    };
    let opts = Options::default();
    let rep = robot_report(&c, &r, &pr, None, &opts).unwrap();
    let v11 = rep.get(11).unwrap();
    assert_eq!(v11.holds, Some(true), "{}", v11.detail);
    assert!(
        v11.detail.contains("P_robot is an equivalence"),
        "{}",
        v11.detail
    );
    // With the deadline past, the verdict is undecided, not a guess.
    let past = Options {
        budget: Budget::unlimited().with_deadline(Some(std::time::Instant::now())),
        ..Options::default()
    };
    let rep = robot_report(&c, &r, &pr, None, &past).unwrap();
    let v11 = rep.get(11).unwrap();
    assert_eq!(v11.holds, None, "{}", v11.detail);
    assert!(
        v11.detail.starts_with("undecided: stopped "),
        "{}",
        v11.detail
    );
}
