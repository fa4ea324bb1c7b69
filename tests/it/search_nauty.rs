//! Cross-check of catcheck's isomorphism verdicts against nauty and Traces (`dreadnaut`),
//! through the coloured-graph encodings of `catcheck::search::nauty`, on a few hundred random
//! pairs. Skipped, with the reason printed, when `dreadnaut` is not installed
//! (`apt-get install nauty`).

use catcheck::construct::opposite;
use catcheck::core::{Category, Preorder};
use catcheck::search::iso::{isomorphism, thin_isomorphism};
use catcheck::search::Budget;
use catcheck_gen::nauty::{category_graph, compare, dreadnaut_available, thin_graph, Engine};
use catcheck_gen::random::*;
use rand::Rng;

fn pairs() -> Vec<(Category, Category)> {
    let mut r = rng(2024);
    let mut out = Vec::new();
    for _ in 0..50 {
        let c = random_category(&mut r, 40);
        let (d, _) = random_relabel(&mut r, &c);
        out.push((c.clone(), d));
        if let Some(m) = mutate(&mut r, &c) {
            let (m, _) = random_relabel(&mut r, &m);
            out.push((c.clone(), m));
        }
        let (o, _) = random_relabel(&mut r, &opposite(&c));
        out.push((c, o));
    }
    // random monoids of equal size: often isomorphic, often not
    let monoids: Vec<Category> = (0..80)
        .map(|_| {
            let g = r.gen_range(1..=2);
            random_monoid(&mut r, 3, g)
        })
        .collect();
    for i in 0..monoids.len() {
        for j in i + 1..monoids.len() {
            if monoids[i].n_arrows() == monoids[j].n_arrows() && out.len() < 260 && r.gen_bool(0.3)
            {
                out.push((monoids[i].clone(), monoids[j].clone()));
            }
        }
    }
    out
}

fn thin_pairs() -> Vec<(Preorder, Preorder)> {
    let mut r = rng(99);
    let mut out = Vec::new();
    for _ in 0..60 {
        let n = r.gen_range(2..=12);
        let p = random_preorder(&mut r, n, 0.15);
        let mut perm: Vec<usize> = (0..n).collect();
        rand::seq::SliceRandom::shuffle(perm.as_mut_slice(), &mut r);
        let edges: Vec<(usize, usize)> = p
            .generating_edges()
            .iter()
            .map(|&(a, b)| (perm[a.index()], perm[b.index()]))
            .collect();
        out.push((p.clone(), Preorder::from_relation(n, &edges).unwrap()));
        out.push((p, random_preorder(&mut r, n, 0.15)));
    }
    out
}

#[test]
fn verdicts_agree_with_nauty_and_traces() {
    if let Err(why) = dreadnaut_available("dreadnaut") {
        println!("SKIPPED: {why}; dreadnaut (nauty) enables this cross-check");
        return;
    }
    let mut agree = [0usize; 2];
    let mut yes = 0;
    let ps = pairs();
    assert!(ps.len() >= 200, "{} pairs", ps.len());
    for (k, (a, b)) in ps.iter().enumerate() {
        let ours = isomorphism(a, b, &Budget::unlimited())
            .unwrap()
            .decision
            .as_bool()
            .expect("decided");
        yes += ours as usize;
        let (ga, gb) = (category_graph(a), category_graph(b));
        for (i, engine) in [Engine::Nauty, Engine::Traces].into_iter().enumerate() {
            let theirs = compare(&ga, &gb, engine, 1).unwrap();
            assert_eq!(
                ours, theirs.isomorphic,
                "pair {k}: catcheck says {ours}, {engine:?} says {}",
                theirs.isomorphic
            );
            agree[i] += 1;
        }
    }
    let tps = thin_pairs();
    for (k, (p, q)) in tps.iter().enumerate() {
        let ours = thin_isomorphism(p, q, &Budget::unlimited())
            .unwrap()
            .decision
            .as_bool()
            .expect("decided");
        let (gp, gq) = (thin_graph(p), thin_graph(q));
        for engine in [Engine::Nauty, Engine::Traces] {
            let theirs = compare(&gp, &gq, engine, 1).unwrap();
            assert_eq!(ours, theirs.isomorphic, "thin pair {k} ({engine:?})");
        }
    }
    println!(
        "{} explicit pairs ({yes} isomorphic) and {} thin pairs agree with nauty and Traces",
        ps.len(),
        tps.len()
    );
    // both verdicts occur, so the comparison means something
    assert!(yes > 20 && yes < ps.len() - 20, "{yes} of {}", ps.len());
}

/// Large posets (1000 and 2000 elements, the sizes of `catcheck-bench iso`), where catcheck
/// refines on the Hasse diagram: relabelled copies given by other generating relations, and
/// copies with one generating edge moved (mostly not isomorphic). The verdicts must be
/// Traces' (and nauty's, up to 1000 elements); every "yes" is re-checked by the core inside `thin_isomorphism`.
#[test]
fn large_poset_verdicts_agree_with_nauty_and_traces() {
    use catcheck_gen::random::random_poset_with_degree as degree_poset;
    if let Err(why) = dreadnaut_available("dreadnaut") {
        println!("SKIPPED: {why}; dreadnaut (nauty) enables this cross-check");
        return;
    }
    let mut r = rng(4242);
    let mut verdicts = [0usize; 2];
    for round in 0..8 {
        let n = if round < 4 { 1000 } else { 2000 };
        let degree = [3.0, 1.0][round % 2];
        let p = degree_poset(&mut r, n, degree);
        let mut edges: Vec<(usize, usize)> = p
            .generating_edges()
            .iter()
            .map(|&(a, b)| (a.index(), b.index()))
            .collect();
        for _ in 0..n / 2 {
            // a redundant generator: some x ≤ y of the order
            let x = r.gen_range(0..n);
            let y = r.gen_range(0..n);
            let (xo, yo) = (
                catcheck::core::ObjId::from_u32(x as u32),
                catcheck::core::ObjId::from_u32(y as u32),
            );
            if x != y && p.le(xo, yo) {
                edges.push((x, y));
            }
        }
        let mut moved = edges.clone();
        let i = r.gen_range(0..moved.len());
        moved[i].1 = r.gen_range(0..n);
        let mut perm: Vec<usize> = (0..n).collect();
        rand::seq::SliceRandom::shuffle(perm.as_mut_slice(), &mut r);
        for es in [&edges, &moved] {
            let mut es: Vec<(usize, usize)> = es.iter().map(|&(a, b)| (perm[a], perm[b])).collect();
            rand::seq::SliceRandom::shuffle(es.as_mut_slice(), &mut r);
            let q = Preorder::from_relation(n, &es).unwrap();
            let ours = thin_isomorphism(&p, &q, &Budget::unlimited())
                .unwrap()
                .decision
                .as_bool()
                .expect("decided");
            verdicts[ours as usize] += 1;
            let (gp, gq) = (thin_graph(&p), thin_graph(&q));
            // nauty takes seconds on some 2000-element graphs: Traces alone there
            let engines: &[Engine] = if n <= 1000 {
                &[Engine::Nauty, Engine::Traces]
            } else {
                &[Engine::Traces]
            };
            for &engine in engines {
                let theirs = compare(&gp, &gq, engine, 1).unwrap();
                assert_eq!(ours, theirs.isomorphic, "round {round} ({engine:?})");
            }
        }
    }
    println!(
        "16 large thin pairs agree with Traces (and nauty up to 1000 elements) ({} isomorphic, {} not)",
        verdicts[1], verdicts[0]
    );
    assert!(verdicts[0] > 0 && verdicts[1] >= 8, "{verdicts:?}");
}
