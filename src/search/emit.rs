//! Writing categories and functors as theory-file entries (docs/theory-format.md), so that
//! whatever catcheck computes (a skeleton, a functor category) can be read back by every
//! command.
//!
//! Names: the category's own names when they are present and unique, otherwise `o0, o1, ...`
//! for objects and `a0, a1, ...` for arrows. Every arrow is listed (identities included, named
//! under `"identities"`), and composites with an identity are left out (the reader fills
//! them in); every other composable pair is one `[g, f, g∘f]` triple.

use crate::core::{FiniteCategory, Functor, Preorder};
use serde_json::{json, Map, Value};

fn unique(names: Option<&[String]>, n: usize, prefix: &str) -> Vec<String> {
    if let Some(v) = names {
        let mut s: Vec<&String> = v.iter().collect();
        s.sort();
        s.dedup();
        if v.len() == n && s.len() == n {
            return v.to_vec();
        }
    }
    (0..n).map(|i| format!("{prefix}{i}")).collect()
}

/// The object and arrow names used when `c` is emitted.
pub fn names(c: &FiniteCategory) -> (Vec<String>, Vec<String>) {
    (
        unique(c.object_names(), c.n_objects(), "o"),
        unique(c.arrow_names(), c.n_arrows(), "a"),
    )
}

/// The object names used when `p` is emitted.
pub fn thin_names(p: &Preorder) -> Vec<String> {
    unique(p.names(), p.n_objects(), "o")
}

/// `c` as a `"kind": "category"` entry.
pub fn category_entry(name: &str, c: &FiniteCategory) -> Value {
    let (on, an) = names(c);
    let arrows: Vec<Value> = c
        .arrows()
        .map(|a| json!([an[a.index()], on[c.dom(a).index()], on[c.cod(a).index()]]))
        .collect();
    let mut ids = Map::new();
    for x in c.objects() {
        ids.insert(on[x.index()].clone(), json!(an[c.identity(x).index()]));
    }
    let is_id = |a: crate::core::ArrowId| c.identity(c.dom(a)) == a;
    let mut comp = Vec::new();
    for g in c.arrows() {
        if is_id(g) {
            continue;
        }
        for (f, h) in c.row(g) {
            if is_id(f) {
                continue;
            }
            if let Some(h) = h {
                comp.push(json!([an[g.index()], an[f.index()], an[h.index()]]));
            }
        }
    }
    json!({
        "kind": "category",
        "name": name,
        "objects": on,
        "arrows": arrows,
        "identities": Value::Object(ids),
        "composition": comp,
    })
}

/// `p` as a `"kind": "thin"` entry (its generating relation).
pub fn thin_entry(name: &str, p: &Preorder) -> Value {
    let on = thin_names(p);
    let rel: Vec<Value> = p
        .generating_edges()
        .iter()
        .map(|&(a, b)| json!([on[a.index()], on[b.index()]]))
        .collect();
    json!({ "kind": "thin", "name": name, "objects": on, "relation": rel })
}

/// `f: c → d` as a `"kind": "functor"` entry between entries named `source` and `target`.
pub fn functor_entry(
    name: &str,
    source: (&str, &FiniteCategory),
    target: (&str, &FiniteCategory),
    f: &Functor,
) -> Value {
    let (so, sa) = names(source.1);
    let (to, ta) = names(target.1);
    let mut objects = Map::new();
    for (x, y) in f.objects.iter().enumerate() {
        objects.insert(so[x].clone(), json!(to[y.index()]));
    }
    let mut arrows = Map::new();
    for (a, b) in f.arrows.iter().enumerate() {
        arrows.insert(sa[a].clone(), json!(ta[b.index()]));
    }
    json!({
        "kind": "functor", "name": name, "source": source.0, "target": target.0,
        "objects": Value::Object(objects), "arrows": Value::Object(arrows),
    })
}

/// A theory file holding `entries`.
pub fn theory_file(description: &str, entries: Vec<Value>) -> Value {
    json!({ "catcheck": 1, "description": description, "entries": entries })
}
