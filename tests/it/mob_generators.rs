//! `catcheck mob FILE#NAME --dot OUT` on an explicit category: the drawn arrows
//! (`catcheck::mob::generators`) generate every arrow, none can be dropped, the irreducible
//! arrows are exactly those that are not composites, every other non-identity arrow is listed
//! with a true decomposition; and the command writes the drawing.

use catcheck::core::{ArrowId, Category};
use catcheck::mob::generators::{generated, generators, to_dot};
use catcheck::theory::Body;
use catcheck_gen::families::{abelian_group, dihedral_group};
use catcheck_gen::strategies::*;
use proptest::prelude::*;

fn run(args: &[&str]) -> (i32, String, String) {
    catcheck_gen::cli::run(env!("CARGO_BIN_EXE_catcheck"), args)
}

/// Every property of the rule (GUIDE.md, `catcheck mob`), checked by brute force on `c`.
fn check_rule(c: &Category) {
    let g = generators(c);
    let id: Vec<bool> = {
        let mut v = vec![false; c.n_arrows()];
        for x in c.objects() {
            v[c.identity(x).index()] = true;
        }
        v
    };
    let composite = |h: ArrowId| {
        c.arrows().any(|gg| {
            !id[gg.index()]
                && c.arrows()
                    .any(|f| !id[f.index()] && c.compose(gg, f) == Some(h))
        })
    };
    // irreducible = non-identity and not a composite of two non-identity arrows
    let want: Vec<ArrowId> = c
        .arrows()
        .filter(|&a| !id[a.index()] && !composite(a))
        .collect();
    assert_eq!(g.irreducible, want);
    for &a in &g.extra {
        assert!(!id[a.index()] && composite(a));
    }
    let drawn = g.drawn();
    // the drawn arrows generate every arrow
    assert!(generated(c, &drawn).iter().all(|&x| x), "{drawn:?}");
    // and none can be dropped
    for i in 0..drawn.len() {
        let mut rest = drawn.clone();
        let a = rest.remove(i);
        assert!(!generated(c, &rest)[a.index()], "{a:?} is redundant");
    }
    // every other non-identity arrow is listed once, with a true decomposition
    let listed: Vec<ArrowId> = g.composites.iter().map(|t| t.0).collect();
    let rest: Vec<ArrowId> = c
        .arrows()
        .filter(|a| !id[a.index()] && !drawn.contains(a))
        .collect();
    assert_eq!(listed, rest);
    for &(h, gg, f) in &g.composites {
        assert!(!id[gg.index()] && !id[f.index()]);
        assert_eq!(c.compose(gg, f), Some(h));
    }
    let dot = to_dot(c, "t", usize::MAX).unwrap();
    assert_eq!(dot.matches("->").count(), drawn.len(), "{dot}");
    assert_eq!(dot.matches("style=dashed").count(), g.extra.len(), "{dot}");
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(cases(128)))]

    #[test]
    fn the_rule_holds_on_random_categories(c in category()) {
        check_rule(&c);
    }

    #[test]
    fn the_rule_holds_on_groups(c in group()) {
        check_rule(&c);
    }

    #[test]
    fn the_rule_holds_on_transformation_monoids(c in transformation_monoid()) {
        check_rule(&c);
    }
}

#[test]
fn groups_need_extra_arrows() {
    for c in [
        abelian_group(&[2, 2]),
        abelian_group(&[6]),
        dihedral_group(4),
    ] {
        let g = generators(&c);
        // in a group every element is a composite, so all drawn arrows are extra
        assert!(g.irreducible.is_empty());
        assert!(!g.extra.is_empty());
        check_rule(&c);
    }
}

#[test]
fn the_rule_holds_on_the_shipped_theories() {
    let mut seen = 0;
    for f in std::fs::read_dir("theories").unwrap() {
        let p = f.unwrap().path();
        if p.extension().is_none_or(|x| x != "json") {
            continue;
        }
        let t = catcheck::mob::read::load_file_within(&p, &catcheck::budget::Budget::unlimited())
            .unwrap();
        for e in &t.entries {
            if let Body::Category(ce) = &e.body {
                if let Ok(c) = Category::new(ce.category.clone()) {
                    check_rule(&c);
                    seen += 1;
                }
            }
        }
    }
    assert!(seen >= 4, "{seen} explicit categories in theories/");
}

#[test]
fn mob_dot_draws_an_explicit_category() {
    let (code, out, err) = run(&["mob", "theories/free_square.json#free_square", "--dot", "-"]);
    assert_eq!(code, 0, "{err}");
    assert!(out.starts_with("digraph \"free_square\""), "{out}");
    for e in [
        "o0 -> o1 [label=\"f\"];",
        "o1 -> o3 [label=\"g\"];",
        "o0 -> o2 [label=\"h\"];",
        "o2 -> o3 [label=\"k\"];",
        "label=\"composites: gf = g∘f, kh = k∘h\";",
    ] {
        assert!(out.contains(e), "{e} in {out}");
    }
    assert_eq!(out.matches("->").count(), 4, "{out}");
    // Z3: no arrow is irreducible, r is drawn (dashed) so that the drawing generates
    let dir = std::env::temp_dir().join(format!("catcheck_mob_gen_{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("z3.dot");
    let ps = path.to_str().unwrap();
    let (code, out, err) = run(&["mob", "theories/group_z3.json", "--dot", ps]);
    assert_eq!(code, 0, "{err}");
    assert!(out.contains("Generating arrows written to"), "{out}");
    assert!(out.contains("irreducible arrows: 0"), "{out}");
    let dot = std::fs::read_to_string(&path).unwrap();
    assert!(
        dot.contains("o0 -> o0 [label=\"r\", style=dashed];"),
        "{dot}"
    );
    assert!(dot.contains("label=\"composites: r2 = r∘r\";"), "{dot}");
    let (code, out, err) = run(&["mob", "theories/group_z3.json", "--dot", ps, "--json"]);
    assert_eq!(code, 0, "{err}");
    let j = catcheck_gen::cli::last_json(&out);
    assert_eq!(j["entries"][0]["extra_drawn_arrows"], 1);
    assert_eq!(j["entries"][0]["irreducible_arrows"], 0);
    let _ = std::fs::remove_dir_all(&dir);
    // two category entries and no name; the cap; without --dot still not a mob
    let (code, _, err) = run(&["mob", "theories/free_square.json", "--dot", "-"]);
    assert_eq!(code, 2);
    assert!(err.contains("the file holds 2 category entries"), "{err}");
    let (code, _, err) = run(&[
        "mob",
        "theories/group_z3.json",
        "--dot",
        "-",
        "--dot-max",
        "2",
    ]);
    assert_eq!(code, 2);
    assert!(
        err.contains("the category has 3 arrows, above the --dot-max limit of 2"),
        "{err}"
    );
    let (code, _, err) = run(&["mob", "theories/group_z3.json"]);
    assert_eq!(code, 2);
    assert!(err.contains("no category of mobility"), "{err}");
}
