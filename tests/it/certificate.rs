//! Certificates across the two crates: what the library's writer produces, the kernel's
//! verifier accepts, and every one-entry tampering of it is refused. Also: the kernel's own
//! entry reader reads every category of the theory files exactly as the library's theory reader
//! does, and refuses what it refuses.

use catcheck::core::certificate::read_entry;
use catcheck::core::{
    AnyCategory, ArrowId, EquivalenceWitness, FiniteCategory, Functor, IsoWitness, MonotoneMap,
    NaturalTransformation, ObjId, Preorder,
};
use catcheck::mob::read::{load_file_within, parse_str_within};
use catcheck::search::certificate::{certificate, verify, CertError, Claim, Witness};
use serde_json::{json, Value};
use std::path::PathBuf;

fn theory_path(rel: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("theories")
        .join(rel)
}

/// The theory files made only of categories, functors and transformations.
const FILES: &[&str] = &[
    "search.json",
    "free_square.json",
    "group_z3.json",
    "iso_objects.json",
    "poset_divisors12.json",
    "invalid/identity_not_unit.json",
    "invalid/missing_composite.json",
    "invalid/not_a_functor.json",
    "invalid/not_associative.json",
    "invalid/not_monotone.json",
    "invalid/not_natural.json",
    "invalid/wrong_hom_set.json",
];

fn category(file: &str, name: &str) -> AnyCategory {
    let t = load_file_within(&theory_path(file), &catcheck::budget::Budget::unlimited()).unwrap();
    t.category(name)
        .unwrap_or_else(|| panic!("{file}#{name} is a category"))
}

/// Every category entry of `file`, as JSON.
fn category_entries(file: &str) -> Vec<Value> {
    let text = std::fs::read_to_string(theory_path(file)).unwrap();
    let v: Value = serde_json::from_str(&text).unwrap();
    v["entries"]
        .as_array()
        .unwrap()
        .iter()
        .filter(|e| e["kind"] == "category" || e["kind"] == "thin")
        .cloned()
        .collect()
}

fn same(a: &AnyCategory, b: &AnyCategory) -> bool {
    match (a, b) {
        (AnyCategory::Explicit(a), AnyCategory::Explicit(b)) => a == b,
        (AnyCategory::Thin(a), AnyCategory::Thin(b)) => a == b,
        _ => false,
    }
}

#[test]
fn the_kernel_reads_every_category_of_the_theory_files_as_the_library_does() {
    let mut n = 0;
    for file in FILES {
        let theory =
            load_file_within(&theory_path(file), &catcheck::budget::Budget::unlimited()).unwrap();
        for e in category_entries(file) {
            let (name, kernel) = read_entry(&e).unwrap_or_else(|err| panic!("{file}: {err}"));
            let library = theory.category(&name).unwrap();
            assert!(same(&kernel, &library), "{file}#{name}: the readers differ");
            // ... and they agree on validity.
            assert_eq!(
                kernel.check().is_ok(),
                library.check().is_ok(),
                "{file}#{name}"
            );
            n += 1;
        }
    }
    assert!(n >= 20, "{n} entries compared");
}

#[test]
fn the_kernel_refuses_what_the_library_refuses() {
    let bad = [
        json!({"kind": "category", "name": "C", "objects": ["A"], "arrows": [["f", "A", "Q"]]}),
        json!({"kind": "category", "name": "C", "objects": ["A"], "arrows": [["f", "A"]]}),
        json!({"kind": "category", "name": "C", "objects": ["A"],
               "arrows": [{"name": "f", "dom": "A", "cod": "A", "codomain": "A"}]}),
        json!({"kind": "category", "name": "C", "objects": ["A", "A"], "arrows": []}),
        json!({"kind": "category", "name": "C", "objects": ["A"],
               "arrows": [["f", "A", "A"], ["f", "A", "A"]]}),
        json!({"kind": "category", "name": "C", "objects": ["X"], "arrows": [["1_X", "X", "X"]]}),
        json!({"kind": "category", "name": "C", "objects": ["A"], "arrows": [],
               "identities": {"B": "1_A"}}),
        json!({"kind": "category", "name": "C", "objects": ["A"], "arrows": [["f", "A", "A"]],
               "composition": [["f", "f", "f"], ["f", "f", "1_A"]]}),
        json!({"kind": "category", "name": "C", "objects": ["A", "B"],
               "arrows": [["f", "A", "B"]], "composition": [["f", "f", "f"]]}),
        json!({"kind": "category", "name": "C", "objects": ["A"], "arrows": [["f", "A", "A"]],
               "composition": [], "composition_table": [[null]]}),
        json!({"kind": "category", "name": "C", "objects": ["A"], "arrows": [["f", "A", "A"]],
               "composition_table": [[null], [null]]}),
        json!({"kind": "category", "name": "C", "objects": ["A"]}),
        json!({"kind": "category", "name": "C", "description": 1, "objects": [], "arrows": []}),
        json!({"kind": "thin", "name": "P", "objects": ["a"], "relation": [["a"]]}),
        json!({"kind": "thin", "name": "P", "objects": ["a"], "relation": [["a", "b"]]}),
        json!({"kind": "thin", "name": "P", "objects": ["a"], "arrows": []}),
        json!({"kind": "thin", "name": "P"}),
    ];
    for e in bad {
        let file = json!({"catcheck": 1, "entries": [e]}).to_string();
        assert!(
            parse_str_within(&file, "t", &catcheck::budget::Budget::unlimited()).is_err(),
            "the library accepts {e}"
        );
        assert!(
            matches!(read_entry(&e), Err(CertError::Malformed(_))),
            "the kernel accepts {e}"
        );
    }
    // The optional parts, in every syntax, are accepted by both.
    let good = [
        json!({"kind": "category", "name": "C", "description": "d", "objects": ["A"],
               "arrows": [{"name": "f", "dom": "A", "cod": "A"}], "identities": {},
               "composition_table": [["f"]]}),
        json!({"kind": "category", "name": "C", "objects": ["A"], "arrows": [["i", "A", "A"]],
               "identities": {"A": "i"}}),
        json!({"kind": "thin", "name": "P", "objects": ["a", "b"]}),
    ];
    for e in good {
        let file = json!({"catcheck": 1, "entries": [e]}).to_string();
        let (name, kernel) = read_entry(&e).unwrap();
        let library = parse_str_within(&file, "t", &catcheck::budget::Budget::unlimited())
            .unwrap()
            .category(&name)
            .unwrap();
        assert!(same(&kernel, &library), "{e}");
    }
}

// ---------------------------------------------------------------- witnesses

fn identity_iso(c: &FiniteCategory) -> IsoWitness {
    IsoWitness {
        forward: Functor::identity(c),
        backward: Functor::identity(c),
    }
}

fn identity_equivalence(c: &FiniteCategory) -> EquivalenceWitness {
    let ids = NaturalTransformation {
        components: c.objects().map(|x| c.identity(x)).collect(),
    };
    EquivalenceWitness {
        forward: Functor::identity(c),
        backward: Functor::identity(c),
        unit: ids.clone(),
        counit: ids,
    }
}

/// `c` relabelled by reversing its objects and arrows, with the isomorphism `c ≅ relabelled`.
fn reversed(c: &FiniteCategory) -> (FiniteCategory, IsoWitness) {
    let (n, m) = (c.n_objects(), c.n_arrows());
    let so = |x: ObjId| ObjId::from_u32((n - 1 - x.index()) as u32);
    let sa = |a: ArrowId| ArrowId::from_u32((m - 1 - a.index()) as u32);
    let mut dom = vec![ObjId::from_u32(0); m];
    let mut cod = dom.clone();
    for a in c.arrows() {
        dom[sa(a).index()] = so(c.dom(a));
        cod[sa(a).index()] = so(c.cod(a));
    }
    let mut ids = vec![ArrowId::from_u32(0); n];
    for x in c.objects() {
        ids[so(x).index()] = sa(c.identity(x));
    }
    let mut d = FiniteCategory::new(n, dom, cod, ids).unwrap();
    for g in c.arrows() {
        for (f, h) in c.row(g) {
            d.set_composite(sa(g), sa(f), sa(h.unwrap())).unwrap();
        }
    }
    let f = Functor {
        objects: c.objects().map(so).collect(),
        arrows: c.arrows().map(sa).collect(),
    };
    // Reversal is its own inverse.
    (
        d,
        IsoWitness {
            forward: f.clone(),
            backward: f,
        },
    )
}

fn reversed_preorder(p: &Preorder) -> (Preorder, MonotoneMap) {
    let n = p.n_objects();
    let s = |x: ObjId| n - 1 - x.index();
    let edges: Vec<(usize, usize)> = p
        .generating_edges()
        .iter()
        .map(|&(a, b)| (s(a), s(b)))
        .collect();
    let q = Preorder::from_relation(n, &edges).unwrap();
    let f = MonotoneMap {
        objects: p.objects().map(|x| ObjId::from_u32(s(x) as u32)).collect(),
    };
    (q, f)
}

// ---------------------------------------------------------------- tampering

fn rejected(cert: &Value, what: &str) {
    match verify(&cert.to_string()) {
        Err(CertError::Rejected(_)) => {}
        other => panic!("{what}: expected a rejection, got {other:?}"),
    }
}

fn accepted(cert: &Value, claim: Claim, kind: &str) {
    let v = verify(&cert.to_string()).unwrap_or_else(|e| panic!("{e}\n{cert}"));
    assert_eq!((v.claim, v.kind), (claim, kind));
}

/// Sets every entry of the index array at `path` (one at a time) to `change(old)`; each such
/// certificate must be refused by a check.
fn tamper_each(cert: &Value, path: &[&str], change: impl Fn(u64) -> Option<u64>, what: &str) {
    let mut at = cert;
    for k in path {
        at = &at[*k];
    }
    let len = at
        .as_array()
        .unwrap_or_else(|| panic!("{what}: no array at {}", path.join(".")))
        .len();
    assert!(len > 0, "{what}: nothing to tamper at {}", path.join("."));
    for i in 0..len {
        let mut c = cert.clone();
        let mut slot = &mut c;
        for k in path {
            slot = &mut slot[*k];
        }
        let old = slot[i].as_u64().unwrap();
        let Some(new) = change(old) else { continue };
        slot[i] = json!(new);
        rejected(&c, &format!("{what}: {}[{i}] = {new}", path.join(".")));
    }
}

/// Replaces the result of each composition triple of `right` by another arrow of `right`.
fn tamper_composites(cert: &Value, what: &str) {
    let arrows: Vec<String> = cert["right"]["arrows"]
        .as_array()
        .unwrap()
        .iter()
        .map(|a| a[0].as_str().unwrap().to_string())
        .collect();
    let triples = cert["right"]["composition"].as_array().unwrap().len();
    for k in 0..triples {
        let mut c = cert.clone();
        let old = c["right"]["composition"][k][2]
            .as_str()
            .unwrap()
            .to_string();
        let i = arrows.iter().position(|a| *a == old).unwrap();
        c["right"]["composition"][k][2] = json!(arrows[(i + 1) % arrows.len()]);
        if arrows.len() > 1 {
            rejected(&c, &format!("{what}: composite {k}"));
        }
    }
}

const EXPLICIT: &[(&str, &str)] = &[
    ("search.json", "Z4"),
    ("search.json", "Z6"),
    ("search.json", "V4"),
    ("search.json", "Z2xZ3"),
    ("search.json", "TwoIsoPlusArrow"),
    ("search.json", "Arrow"),
    ("search.json", "Z4sdZ4"),
    ("free_square.json", "free_square"),
    ("free_square.json", "commuting_square"),
    ("group_z3.json", "Z3"),
    ("iso_objects.json", "twins"),
];

const THIN: &[(&str, &str)] = &[
    ("search.json", "Chain3"),
    ("search.json", "CycleThenTail"),
    ("search.json", "Chain2"),
    ("poset_divisors12.json", "divisors12"),
];

fn explicit(file: &str, name: &str) -> FiniteCategory {
    match category(file, name) {
        AnyCategory::Explicit(c) => c,
        AnyCategory::Thin(_) => panic!("{name} is explicit"),
    }
}

fn thin(file: &str, name: &str) -> Preorder {
    match category(file, name) {
        AnyCategory::Thin(p) => p,
        AnyCategory::Explicit(_) => panic!("{name} is thin"),
    }
}

#[test]
fn explicit_isomorphism_certificates_verify_and_tampering_is_refused() {
    for &(file, name) in EXPLICIT {
        let c = explicit(file, name);
        let (m, n) = (c.n_arrows() as u64, c.n_objects() as u64);
        let any = AnyCategory::Explicit(c.clone());
        // c ≅ c by the identity.
        let w = identity_iso(&c);
        let cert = certificate(&any, &any, &Witness::Iso(&w));
        accepted(&cert, Claim::Isomorphism, "explicit");
        // Inverse functors are bijections: changing one image breaks G∘F = Id.
        for map in ["forward", "backward"] {
            tamper_each(
                &cert,
                &["witness", map, "arrows"],
                |a| (m > 1).then_some((a + 1) % m),
                name,
            );
            tamper_each(
                &cert,
                &["witness", map, "objects"],
                |x| (n > 1).then_some((x + 1) % n),
                name,
            );
        }
        // The identity is a functor c → c' only if c' has c's composites.
        tamper_composites(&cert, name);
        // c ≅ c reversed.
        let (d, w) = reversed(&c);
        let cert = certificate(&any, &AnyCategory::Explicit(d), &Witness::Iso(&w));
        accepted(&cert, Claim::Isomorphism, "explicit");
        tamper_each(
            &cert,
            &["witness", "forward", "arrows"],
            |a| (m > 1).then_some((a + 1) % m),
            name,
        );
        tamper_each(
            &cert,
            &["witness", "backward", "objects"],
            |x| (n > 1).then_some((x + 1) % n),
            name,
        );
    }
}

#[test]
fn explicit_equivalence_and_functor_certificates_verify_and_tampering_is_refused() {
    for &(file, name) in EXPLICIT {
        let c = explicit(file, name);
        let (m, n) = (c.n_arrows() as u64, c.n_objects() as u64);
        let any = AnyCategory::Explicit(c.clone());
        let w = identity_equivalence(&c);
        let cert = certificate(&any, &any, &Witness::Equivalence(&w));
        accepted(&cert, Claim::Equivalence, "explicit");
        // An index out of range anywhere in the witness.
        for map in ["forward", "backward"] {
            tamper_each(&cert, &["witness", map, "arrows"], |_| Some(m), name);
            tamper_each(&cert, &["witness", map, "objects"], |_| Some(n), name);
        }
        tamper_each(&cert, &["witness", "unit"], |_| Some(m), name);
        tamper_each(&cert, &["witness", "counit"], |_| Some(m), name);
        // A component that is not an arrow x → x (the objects' identities, shifted).
        if n > 1 {
            let ids: Vec<u64> = c.objects().map(|x| c.identity(x).index() as u64).collect();
            let shift = |a: u64| {
                let i = ids.iter().position(|&b| b == a).unwrap();
                Some(ids[(i + 1) % ids.len()])
            };
            tamper_each(&cert, &["witness", "unit"], shift, name);
            tamper_each(&cert, &["witness", "counit"], shift, name);
        }
        // A functor: the identity.
        let f = Functor::identity(&c);
        let cert = certificate(&any, &any, &Witness::Functor(&f));
        accepted(&cert, Claim::Functor, "explicit");
        tamper_each(&cert, &["witness", "forward", "arrows"], |_| Some(m), name);
        tamper_composites(&cert, name);
    }
}

#[test]
fn an_equivalence_that_is_not_an_isomorphism_verifies() {
    // TwoIsoPlusArrow (A ≅ B by f, g; h: A → C; hg: B → C) ≃ Arrow (u: X → Y).
    let c = explicit("search.json", "TwoIsoPlusArrow");
    let d = explicit("search.json", "Arrow");
    let arrow =
        |k: &FiniteCategory, name: &str| k.arrows().find(|&a| k.arrow_name(a) == name).unwrap();
    let obj =
        |k: &FiniteCategory, name: &str| k.objects().find(|&x| k.object_name(x) == name).unwrap();
    let on =
        |k: &FiniteCategory, names: &[&str]| names.iter().map(|s| obj(k, s)).collect::<Vec<_>>();
    let an =
        |k: &FiniteCategory, names: &[&str]| names.iter().map(|s| arrow(k, s)).collect::<Vec<_>>();
    // arrows of c in id order: f, g, h, hg, 1_A, 1_B, 1_C; of d: u, 1_X, 1_Y.
    let w = EquivalenceWitness {
        forward: Functor {
            objects: on(&d, &["X", "X", "Y"]),
            arrows: an(&d, &["1_X", "1_X", "u", "u", "1_X", "1_X", "1_Y"]),
        },
        backward: Functor {
            objects: on(&c, &["A", "C"]),
            arrows: an(&c, &["h", "1_A", "1_C"]),
        },
        unit: NaturalTransformation {
            components: an(&c, &["1_A", "g", "1_C"]),
        },
        counit: NaturalTransformation {
            components: an(&d, &["1_X", "1_Y"]),
        },
    };
    let cert = certificate(
        &AnyCategory::Explicit(c),
        &AnyCategory::Explicit(d),
        &Witness::Equivalence(&w),
    );
    accepted(&cert, Claim::Equivalence, "explicit");
    // Claimed as an isomorphism, the same functors are refused.
    let mut iso = cert.clone();
    iso["claim"] = json!("isomorphism");
    let o = iso["witness"].as_object_mut().unwrap();
    o.remove("unit");
    o.remove("counit");
    rejected(&iso, "an equivalence is not an isomorphism");
    // The unit at B must be g: B → A; 1_B is refused.
    let mut c2 = cert.clone();
    c2["witness"]["unit"][1] = json!(5);
    rejected(&c2, "unit at B");
}

#[test]
fn thin_certificates_verify_and_tampering_is_refused() {
    for &(file, name) in THIN {
        let p = thin(file, name);
        let n = p.n_objects() as u64;
        let any = AnyCategory::Thin(p.clone());
        let id = MonotoneMap::identity(&p);
        for claim in [Claim::Isomorphism, Claim::Equivalence] {
            let cert = certificate(&any, &any, &Witness::Thin(claim, &id, &id));
            accepted(&cert, claim, "thin");
            tamper_each(&cert, &["witness", "forward", "objects"], |_| Some(n), name);
            tamper_each(
                &cert,
                &["witness", "backward", "objects"],
                |_| Some(n),
                name,
            );
        }
        let (q, f) = reversed_preorder(&p);
        let q = AnyCategory::Thin(q);
        let cert = certificate(&any, &q, &Witness::Thin(Claim::Isomorphism, &f, &f));
        accepted(&cert, Claim::Isomorphism, "thin");
        // An isomorphism is a bijection on objects: changing one image breaks G∘F = Id.
        if n > 1 {
            tamper_each(
                &cert,
                &["witness", "forward", "objects"],
                |x| Some((x + 1) % n),
                name,
            );
            tamper_each(
                &cert,
                &["witness", "backward", "objects"],
                |x| Some((x + 1) % n),
                name,
            );
        }
        let cert = certificate(&any, &q, &Witness::Monotone(&f));
        accepted(&cert, Claim::Functor, "thin");
        tamper_each(&cert, &["witness", "forward", "objects"], |_| Some(n), name);
    }
    // CycleThenTail (a ≅ b ≅ c, then d) ≃ Chain2 (s → t), not ≅.
    let p = AnyCategory::Thin(thin("search.json", "CycleThenTail"));
    let q = AnyCategory::Thin(thin("search.json", "Chain2"));
    let map = |v: &[u32]| MonotoneMap {
        objects: v.iter().map(|&i| ObjId::from_u32(i)).collect(),
    };
    let (f, g) = (map(&[0, 0, 0, 1]), map(&[0, 3]));
    let cert = certificate(&p, &q, &Witness::Thin(Claim::Equivalence, &f, &g));
    accepted(&cert, Claim::Equivalence, "thin");
    let mut iso = cert.clone();
    iso["claim"] = json!("isomorphism");
    rejected(&iso, "an equivalence is not an isomorphism");
    // The backward map must hit d's class: with t ↦ c, F∘G sends t to s, which is not ≅ t.
    let mut c2 = cert.clone();
    c2["witness"]["backward"]["objects"][1] = json!(2);
    rejected(&c2, "t ↦ c");
}
