//! `catcheck functors`, `iso`, `skeleton`, `equivalence`, `funcat` and `verify`.
//!
//! Every positive answer is re-checked by the core before it is printed (the library does the
//! re-check for isomorphisms, equivalences and skeletons; every functor listed or counted here
//! goes through `check_functor` or `check_monotone`). A failed re-check is exit status 2 with
//! a message starting with `bug:`.

use super::args::{
    BudgetArgs, EquivalenceArgs, Format, FuncatArgs, FunctorsArgs, IsoArgs, SkeletonArgs,
    VerifyArgs,
};
use super::{CliError, EXIT_FAILS, EXIT_HOLDS, EXIT_UNDECIDED, EXIT_USAGE};
use catcheck::construct::from_preorder;
use catcheck::core::thin_functor::{check_monotone, MonotoneMap};
use catcheck::core::{
    check_category, check_functor, AnyCategory, ArrowId, AssocMethod, EquivalenceWitness,
    FiniteCategory, Functor, NaturalTransformation, ObjId, Preorder,
};
use catcheck::mob::read::{load_file, resolve_theory};
use catcheck::search::certificate::{
    certificate, verify as verify_cert, CertError, Claim, Witness,
};
use catcheck::search::emit::{
    category_entry, functor_entry, names, theory_file, thin_entry, thin_names,
};
use catcheck::search::equivalence::{any_equivalence, AnyEquivalence};
use catcheck::search::funcat::functor_category;
use catcheck::search::functors::{search as functor_search, Constraints};
use catcheck::search::iso::{any_isomorphism, as_preorder, AnyIso, Decision};
use catcheck::search::skeleton::skeleton as explicit_skeleton;
use catcheck::search::thin::{monotone_maps, skeleton as thin_skeleton, ThinConstraints};
use catcheck::search::{Budget, Completion};
use catcheck::theory::spec::{resolve_in, resolve_table, split_entry, NamedCategory};
use catcheck::theory::{read_text, Body, FunctorMap, Theory};
use serde_json::{json, Map, Value};
use std::path::Path;
use std::time::Duration;

/// Human output shows at most this many entries of a map.
const SHOW: usize = 6;

fn budget(b: &BudgetArgs) -> Result<Budget, CliError> {
    let timeout = match b.timeout {
        None => None,
        Some(t) if (0.0..1e9).contains(&t) => Some(Duration::from_secs_f64(t)),
        Some(t) => {
            return Err(CliError(format!(
                "--timeout: expected a non-negative number of seconds, found {t}"
            )))
        }
    };
    Ok(Budget::new(b.max_nodes, timeout))
}

fn load(spec: &str, format: Format) -> Result<NamedCategory, CliError> {
    let named = match format {
        Format::Theory => resolve_theory(spec).map(|(n, _)| n)?,
        Format::Table => resolve_table(spec)?,
    };
    valid(named)
}

/// A category of an already loaded theory, checked as [`load`] checks it.
fn load_in(t: &Theory, file: &str, name: &str) -> Result<NamedCategory, CliError> {
    valid(resolve_in(t, file, Some(name))?)
}

/// Rejects an explicit category that fails the axioms (the search engines assume valid input).
fn valid(named: NamedCategory) -> Result<NamedCategory, CliError> {
    if let AnyCategory::Explicit(c) = &named.category {
        let r = check_category(c, AssocMethod::Generators, 1);
        if let Some(v) = r.violations.first() {
            return Err(CliError(format!(
                "{} is not a category ({}); `catcheck check` reports why",
                named.label,
                v.describe(c)
            )));
        }
    }
    Ok(named)
}

fn write_json(path: &Path, v: &Value) -> Result<(), CliError> {
    let text = serde_json::to_string(v).map_err(|e| CliError(format!("bug: {e}")))?;
    std::fs::write(path, text + "\n")
        .map_err(|e| CliError(format!("{}: cannot write: {e}", path.display())))
}

fn obj_names(c: &AnyCategory) -> Vec<String> {
    match c {
        AnyCategory::Explicit(c) => names(c).0,
        AnyCategory::Thin(p) => thin_names(p),
    }
}

fn functor_json(src: &FiniteCategory, dst: &FiniteCategory, f: &Functor) -> Value {
    let (so, sa) = names(src);
    let (to, ta) = names(dst);
    let mut objects = Map::new();
    for (x, y) in f.objects.iter().enumerate() {
        objects.insert(so[x].clone(), json!(to[y.index()]));
    }
    let mut arrows = Map::new();
    for (a, b) in f.arrows.iter().enumerate() {
        arrows.insert(sa[a].clone(), json!(ta[b.index()]));
    }
    json!({"objects": objects, "arrows": arrows})
}

fn monotone_json(src: &Preorder, dst: &Preorder, f: &MonotoneMap) -> Value {
    let (so, to) = (thin_names(src), thin_names(dst));
    let mut objects = Map::new();
    for (x, y) in f.objects.iter().enumerate() {
        objects.insert(so[x].clone(), json!(to[y.index()]));
    }
    json!({ "objects": objects })
}

fn nat_json(src: &FiniteCategory, dst: &FiniteCategory, t: &NaturalTransformation) -> Value {
    let so = names(src).0;
    let ta = names(dst).1;
    let mut m = Map::new();
    for (x, a) in t.components.iter().enumerate() {
        m.insert(so[x].clone(), json!(ta[a.index()]));
    }
    Value::Object(m)
}

fn show_map(label: &str, v: &Value) {
    if let Some(m) = v.as_object() {
        // A short map is shown whole; a long one by its first SHOW pairs and a count.
        let shown = if m.len() <= 2 * SHOW { m.len() } else { SHOW };
        let items: Vec<String> = m
            .iter()
            .take(shown)
            .map(|(k, v)| format!("{k} ↦ {}", v.as_str().unwrap_or("?")))
            .collect();
        let more = if m.len() > shown {
            format!(
                ", ... ({} more; --json or --certificate gives all)",
                m.len() - shown
            )
        } else {
            String::new()
        };
        println!("  {label}: {}{more}", items.join(", "));
    }
}

fn show_functor(v: &Value) {
    for k in ["objects", "arrows"] {
        if let Some(m) = v.get(k) {
            show_map(k, m);
        }
    }
}

// ---------------------------------------------------------------- functors

#[allow(clippy::large_enum_variant)] // one value per run
enum Side {
    Explicit(FiniteCategory, FiniteCategory),
    Thin(Preorder, Preorder),
}

const MAX_EXPAND_ARROWS: u64 = 1_000_000;

fn expand(c: &AnyCategory, label: &str) -> Result<FiniteCategory, CliError> {
    match c {
        AnyCategory::Explicit(c) => Ok(c.clone()),
        AnyCategory::Thin(p) => {
            let m = p.n_arrows();
            if m > num_bigint::BigUint::from(MAX_EXPAND_ARROWS) {
                return Err(CliError(format!(
                    "{label} is thin with {m} arrows; functors between a thin and an explicit category expand the thin one into a table, which is limited to {MAX_EXPAND_ARROWS} arrows"
                )));
            }
            from_preorder(p).map_err(|e| CliError(format!("{label}: {e}")))
        }
    }
}

fn parse_fix(
    fix: &str,
    src: &AnyCategory,
    dst: &AnyCategory,
) -> Result<(bool, usize, usize), CliError> {
    let Some((l, r)) = fix.split_once('=') else {
        return Err(CliError(format!("--fix {fix:?}: expected X=Y")));
    };
    let (kind, l) = if let Some(s) = l.strip_prefix("object:") {
        (Some(true), s)
    } else if let Some(s) = l.strip_prefix("arrow:") {
        (Some(false), s)
    } else {
        (None, l)
    };
    let lookup = |c: &AnyCategory, name: &str, object: bool| -> Option<usize> {
        match c {
            AnyCategory::Explicit(c) => {
                let (o, a) = names(c);
                let v = if object { o } else { a };
                v.iter().position(|n| n == name)
            }
            AnyCategory::Thin(p) => {
                if object {
                    thin_names(p).iter().position(|n| n == name)
                } else {
                    None
                }
            }
        }
    };
    let object = match kind {
        Some(k) => k,
        None => lookup(src, l, true).is_some(),
    };
    let what = if object { "object" } else { "arrow" };
    let x = lookup(src, l, object).ok_or_else(|| {
        CliError(format!(
            "--fix {fix:?}: the source has no {what} named {l:?}"
        ))
    })?;
    let y = lookup(dst, r, object).ok_or_else(|| {
        CliError(format!(
            "--fix {fix:?}: the target has no {what} named {r:?}"
        ))
    })?;
    Ok((object, x, y))
}

/// Runs `catcheck functors`.
pub fn functors(a: FunctorsArgs) -> Result<i32, CliError> {
    let bud = budget(&a.budget)?;
    let src = load(&a.source, a.format)?;
    let dst = load(&a.target, a.format)?;
    let mut fixes = Vec::new();
    for f in &a.fix {
        fixes.push(parse_fix(f, &src.category, &dst.category)?);
    }
    let section = match &a.section_of {
        None => None,
        Some(spec) => {
            let (file, name) = split_entry(spec);
            let name = name.ok_or_else(|| {
                CliError(format!(
                    "--section-of {spec:?}: expected FILE#NAME of a functor entry"
                ))
            })?;
            let t = load_file(Path::new(file))?;
            let e = t.get(name).ok_or_else(|| {
                CliError(format!("--section-of: {file} has no entry named {name:?}"))
            })?;
            let Body::Functor(fe) = &e.body else {
                return Err(CliError(format!(
                    "--section-of: entry {name:?} is a {}, not a functor",
                    e.kind()
                )));
            };
            Some(fe.map.clone())
        }
    };
    let side = match (&src.category, &dst.category) {
        (AnyCategory::Thin(p), AnyCategory::Thin(q)) => Side::Thin(p.clone(), q.clone()),
        _ => Side::Explicit(
            expand(&src.category, &src.label)?,
            expand(&dst.category, &dst.label)?,
        ),
    };
    let mode = if a.count {
        "count"
    } else if a.all {
        "all"
    } else {
        "first"
    };
    let limit = a.limit.unwrap_or(u64::MAX);
    let mut found: u64 = 0;
    let mut first_json: Option<Value> = None;
    let mut first_cert: Option<Value> = None;
    let mut bug: Option<String> = None;
    let mut hit_limit = false;
    let json_out = a.json;
    let emit = |v: Value, n: u64| {
        if mode == "all" {
            if json_out {
                println!("{}", json!({"index": n, "functor": v}));
            } else {
                println!("functor {n}:");
                show_functor(&v);
            }
        }
    };
    let stats = match &side {
        Side::Explicit(c, d) => {
            let section_of = match section {
                None => None,
                Some(FunctorMap::Explicit(p)) => {
                    if let Some(v) = check_functor(d, c, &p, 1).into_iter().next() {
                        return Err(CliError(format!(
                            "--section-of: the functor is not a functor from the target to the source: {}",
                            v.kind()
                        )));
                    }
                    Some(p)
                }
                Some(FunctorMap::Thin(_)) => {
                    return Err(CliError(
                        "--section-of: a functor between thin categories, but the search is between explicit ones".into(),
                    ))
                }
            };
            let mut cons = Constraints {
                full: a.full,
                faithful: a.faithful,
                bijective_on_objects: a.bijective_on_objects,
                section_of,
                ..Constraints::default()
            };
            for &(obj, x, y) in &fixes {
                if obj {
                    cons.fix_objects
                        .push((ObjId::from_u32(x as u32), ObjId::from_u32(y as u32)));
                } else {
                    cons.fix_arrows
                        .push((ArrowId::from_u32(x as u32), ArrowId::from_u32(y as u32)));
                }
            }
            functor_search(c, d, &cons, &bud, |f| {
                if let Some(v) = check_functor(c, d, f, 1).into_iter().next() {
                    bug = Some(format!(
                        "bug: a functor found fails the core's check: {}",
                        v.describe(c, d, f)
                    ));
                    return false;
                }
                found += 1;
                let v = functor_json(c, d, f);
                if first_json.is_none() {
                    first_json = Some(v.clone());
                    first_cert = Some(certificate(
                        &AnyCategory::Explicit(c.clone()),
                        &AnyCategory::Explicit(d.clone()),
                        &Witness::Functor(f),
                    ));
                }
                emit(v, found - 1);
                if found >= limit {
                    hit_limit = true;
                    return false;
                }
                mode != "first"
            })
        }
        Side::Thin(p, q) => {
            let section_of = match section {
                None => None,
                Some(FunctorMap::Thin(s)) => {
                    if let Some(v) = check_monotone(q, p, &s, 1).into_iter().next() {
                        return Err(CliError(format!(
                            "--section-of: the functor is not a functor from the target to the source: {}",
                            v.kind()
                        )));
                    }
                    Some(s)
                }
                Some(FunctorMap::Explicit(_)) => {
                    return Err(CliError(
                        "--section-of: a functor between explicit categories, but the search is between thin ones".into(),
                    ))
                }
            };
            if fixes.iter().any(|f| !f.0) {
                return Err(CliError(
                    "--fix: thin categories have only objects to fix".into(),
                ));
            }
            let cons = ThinConstraints {
                fix_objects: fixes
                    .iter()
                    .map(|&(_, x, y)| (ObjId::from_u32(x as u32), ObjId::from_u32(y as u32)))
                    .collect(),
                full: a.full,
                bijective_on_objects: a.bijective_on_objects,
                section_of,
            };
            monotone_maps(p, q, &cons, &bud, |f| {
                if let Some(v) = check_monotone(p, q, f, 1).into_iter().next() {
                    bug = Some(format!(
                        "bug: a monotone map found fails the core's check: {}",
                        v.describe(p, q, f)
                    ));
                    return false;
                }
                found += 1;
                let v = monotone_json(p, q, f);
                if first_json.is_none() {
                    first_json = Some(v.clone());
                    first_cert = Some(certificate(
                        &AnyCategory::Thin(p.clone()),
                        &AnyCategory::Thin(q.clone()),
                        &Witness::Monotone(f),
                    ));
                }
                emit(v, found - 1);
                if found >= limit {
                    hit_limit = true;
                    return false;
                }
                mode != "first"
            })
        }
    };
    if let Some(b) = bug {
        return Err(CliError(b));
    }
    if let (Some(path), Some(cert)) = (&a.certificate, &first_cert) {
        write_json(path, cert)?;
    }
    let complete = stats.completion == Completion::Complete && (!hit_limit || mode == "first");
    let undecided = !(complete || mode == "first" && found > 0);
    let what = format!("{} → {}", src.label, dst.label);
    let mut out = json!({
        "command": "functors",
        "source": src.label,
        "target": dst.label,
        "mode": mode,
        "complete": complete,
        "nodes": stats.nodes,
    });
    match mode {
        "count" | "all" => {
            out["count"] = json!(found.to_string());
            if !complete {
                out["count_is_lower_bound"] = json!(true);
                out["reason"] = json!(if hit_limit {
                    format!("stopped at --limit {limit}")
                } else {
                    format!("search budget exhausted after {} nodes", stats.nodes)
                });
            }
        }
        _ => {
            out["found"] = json!(found > 0);
            if let Some(v) = &first_json {
                out["functor"] = v.clone();
            }
            if found == 0 {
                out["reason"] = json!(if complete {
                    format!("exhausted search: no such functor ({} nodes)", stats.nodes)
                } else {
                    format!(
                        "search budget exhausted after {} nodes without finding one",
                        stats.nodes
                    )
                });
            }
        }
    }
    if a.json {
        println!("{out}");
    } else {
        match mode {
            "count" | "all" => {
                if complete {
                    println!("{found} functors {what}");
                } else {
                    println!(
                        "undecided: at least {found} functors {what} ({})",
                        out["reason"].as_str().unwrap_or("")
                    );
                }
            }
            _ => match &first_json {
                Some(v) => {
                    println!("a functor {what} (re-checked by the core):");
                    show_functor(v);
                }
                None => println!(
                    "{}: {}",
                    if complete { "no functor" } else { "undecided" },
                    out["reason"].as_str().unwrap_or("")
                ),
            },
        }
    }
    Ok(if undecided {
        EXIT_UNDECIDED
    } else if found > 0 {
        EXIT_HOLDS
    } else {
        EXIT_FAILS
    })
}

// ---------------------------------------------------------------- iso

fn iso_witness_json(a: &AnyCategory, b: &AnyCategory, w: &AnyIso) -> Value {
    match (w, a, b) {
        (AnyIso::Explicit(w), AnyCategory::Explicit(c), AnyCategory::Explicit(d)) => json!({
            "forward": functor_json(c, d, &w.forward),
            "backward": functor_json(d, c, &w.backward),
        }),
        (AnyIso::Thin(f, g), _, _) => {
            let (p, q) = (thin_view(a), thin_view(b));
            match (p, q) {
                (Some(p), Some(q)) => json!({
                    "forward": monotone_json(&p, &q, f),
                    "backward": monotone_json(&q, &p, g),
                }),
                _ => json!(null),
            }
        }
        _ => json!(null),
    }
}

/// The preorder a thin witness refers to (an explicit thin category read as a preorder).
fn thin_view(c: &AnyCategory) -> Option<Preorder> {
    match c {
        AnyCategory::Thin(p) => Some(p.clone()),
        AnyCategory::Explicit(c) => as_preorder(c).ok(),
    }
}

fn decision_json<W>(d: &Decision<W>) -> Value {
    match d.as_bool() {
        Some(b) => json!(b),
        None => Value::Null,
    }
}

fn exit_of<W>(d: &Decision<W>) -> i32 {
    match d.as_bool() {
        Some(true) => EXIT_HOLDS,
        Some(false) => EXIT_FAILS,
        None => EXIT_UNDECIDED,
    }
}

/// Runs `catcheck iso`.
pub fn iso(a: IsoArgs) -> Result<i32, CliError> {
    let bud = budget(&a.budget)?;
    let l = load(&a.left, a.format)?;
    let r = load(&a.right, a.format)?;
    let ans = any_isomorphism(&l.category, &r.category, &bud).map_err(CliError)?;
    let mut out = json!({
        "command": "iso",
        "left": l.label,
        "right": r.label,
        "isomorphic": decision_json(&ans.decision),
        "reason": ans.decision.reason(),
        "nodes": ans.nodes,
    });
    if let Decision::Yes(w) = &ans.decision {
        out["witness"] = iso_witness_json(&l.category, &r.category, w);
        if let Some(path) = &a.certificate {
            write_json(path, &iso_certificate(&l.category, &r.category, w)?)?;
        }
    }
    if a.json {
        println!("{out}");
    } else {
        match &ans.decision {
            Decision::Yes(_) => {
                println!(
                    "isomorphic: {} ≅ {} (witness re-checked by the core)",
                    l.label, r.label
                );
                if let Some(f) = out["witness"].get("forward") {
                    show_functor(f);
                }
            }
            Decision::No(why) => println!("not isomorphic: {why}"),
            Decision::Undecided(why) => println!("undecided: {why}"),
        }
    }
    Ok(exit_of(&ans.decision))
}

fn iso_certificate(a: &AnyCategory, b: &AnyCategory, w: &AnyIso) -> Result<Value, CliError> {
    Ok(match w {
        AnyIso::Explicit(w) => certificate(a, b, &Witness::Iso(w)),
        AnyIso::Thin(f, g) => {
            let p = thin_view(a).ok_or_else(|| CliError("bug: thin witness".into()))?;
            let q = thin_view(b).ok_or_else(|| CliError("bug: thin witness".into()))?;
            certificate(
                &AnyCategory::Thin(p),
                &AnyCategory::Thin(q),
                &Witness::Thin(Claim::Isomorphism, f, g),
            )
        }
    })
}

// ---------------------------------------------------------------- skeleton

/// Runs `catcheck skeleton`.
pub fn skeleton(a: SkeletonArgs) -> Result<i32, CliError> {
    let c = load(&a.category, a.format)?;
    let onames = obj_names(&c.category);
    let (classes, reps, out, emitted, cert): (Vec<Vec<usize>>, Vec<usize>, Value, Value, Value) =
        match &c.category {
            AnyCategory::Explicit(cat) => {
                let s = explicit_skeleton(cat).map_err(CliError)?;
                let classes: Vec<Vec<usize>> = s
                    .classes
                    .iter()
                    .map(|k| k.iter().map(|x| x.index()).collect())
                    .collect();
                let reps: Vec<usize> = s.representatives.iter().map(|x| x.index()).collect();
                let w = &s.witness;
                let out = json!({
                    "skeleton": {"objects": s.category.n_objects(), "arrows": s.category.n_arrows().to_string()},
                    "witness": {
                        "retraction": functor_json(cat, &s.category, &w.forward),
                        "inclusion": functor_json(&s.category, cat, &w.backward),
                        "unit": nat_json(cat, cat, &w.unit),
                        "counit": nat_json(&s.category, &s.category, &w.counit),
                    }
                });
                let emitted = theory_file(
                    &format!(
                        "the skeleton of {}, with its retraction and inclusion",
                        c.label
                    ),
                    vec![
                        category_entry("C", cat),
                        category_entry("skeleton", &s.category),
                        functor_entry(
                            "retraction",
                            ("C", cat),
                            ("skeleton", &s.category),
                            &w.forward,
                        ),
                        functor_entry(
                            "inclusion",
                            ("skeleton", &s.category),
                            ("C", cat),
                            &w.backward,
                        ),
                    ],
                );
                let cert = certificate(
                    &c.category,
                    &AnyCategory::Explicit(s.category.clone()),
                    &Witness::Equivalence(w),
                );
                (classes, reps, out, emitted, cert)
            }
            AnyCategory::Thin(p) => {
                let (s, r, i) = thin_skeleton(p);
                catcheck::core::check_thin_equivalence(p, &s, &r, &i).map_err(|e| {
                    CliError(format!(
                        "bug: the skeleton's equivalence fails the core's check: {}",
                        e.kind()
                    ))
                })?;
                let classes: Vec<Vec<usize>> = (0..p.n_components())
                    .map(|k| p.members(k).iter().map(|x| x.index()).collect())
                    .collect();
                let reps: Vec<usize> = classes.iter().map(|k| k[0]).collect();
                let out = json!({
                    "skeleton": {"objects": s.n_objects(), "arrows": s.n_arrows().to_string()},
                    "witness": {
                        "retraction": monotone_json(p, &s, &r),
                        "inclusion": monotone_json(&s, p, &i),
                    }
                });
                let emitted = theory_file(
                    &format!(
                        "the skeleton of {} (its poset of strongly connected components)",
                        c.label
                    ),
                    vec![thin_entry("skeleton", &s)],
                );
                let cert = certificate(
                    &c.category,
                    &AnyCategory::Thin(s.clone()),
                    &Witness::Thin(Claim::Equivalence, &r, &i),
                );
                (classes, reps, out, emitted, cert)
            }
        };
    if let Some(path) = &a.emit {
        write_json(path, &emitted)?;
    }
    if let Some(path) = &a.certificate {
        write_json(path, &cert)?;
    }
    let class_names: Vec<Vec<&str>> = classes
        .iter()
        .map(|k| k.iter().map(|&x| onames[x].as_str()).collect())
        .collect();
    let rep_names: Vec<&str> = reps.iter().map(|&x| onames[x].as_str()).collect();
    let mut full = json!({
        "command": "skeleton",
        "category": c.label,
        "objects": c.category.n_objects(),
        "classes": class_names,
        "representatives": rep_names,
    });
    if let (Some(m), Some(o)) = (full.as_object_mut(), out.as_object()) {
        for (k, v) in o {
            m.insert(k.clone(), v.clone());
        }
    }
    if a.json {
        println!("{full}");
    } else {
        println!(
            "{}: {} objects in {} isomorphism classes; skeleton with {} objects and {} arrows (equivalence re-checked by the core)",
            c.label,
            c.category.n_objects(),
            classes.len(),
            full["skeleton"]["objects"],
            full["skeleton"]["arrows"].as_str().unwrap_or("?")
        );
        for (k, class) in class_names.iter().take(SHOW).enumerate() {
            println!(
                "  class {k}: representative {}: {{{}}}",
                class[0],
                class.join(", ")
            );
        }
        if class_names.len() > SHOW {
            println!(
                "  ... ({} more classes; --json gives all)",
                class_names.len() - SHOW
            );
        }
    }
    Ok(EXIT_HOLDS)
}

// ---------------------------------------------------------------- equivalence

/// The two categories of `catcheck equivalence`, and the theory file they both come from (for
/// its candidate functor), loaded once.
fn two_categories(
    a: &EquivalenceArgs,
) -> Result<(NamedCategory, NamedCategory, Option<Theory>), CliError> {
    match a.files.as_slice() {
        [l, r] => {
            if a.left.is_some() || a.right.is_some() {
                return Err(CliError(
                    "--left/--right name entries of one file; with two specs, name them as FILE#NAME".into(),
                ));
            }
            if a.format == Format::Theory {
                // Two entries of one file: read it once.
                if let ((lf, Some(ln)), (rf, Some(rn))) = (split_entry(l), split_entry(r)) {
                    if lf == rf {
                        let t = load_file(Path::new(lf))?;
                        return Ok((load_in(&t, lf, ln)?, load_in(&t, rf, rn)?, Some(t)));
                    }
                }
            }
            Ok((load(l, a.format)?, load(r, a.format)?, None))
        }
        [file] => {
            if a.format == Format::Table {
                return Err(CliError(
                    "with --format table, give two specs FILE:K FILE:L".into(),
                ));
            }
            let t = load_file(Path::new(file))?;
            let (l, r) = match (&a.left, &a.right) {
                (Some(l), Some(r)) => (l.clone(), r.clone()),
                (None, None) => {
                    let cats = t.category_names();
                    if cats.len() != 2 {
                        return Err(CliError(format!(
                            "{file} holds {} categories ({}); name the two with --left and --right",
                            cats.len(),
                            cats.join(", ")
                        )));
                    }
                    (cats[0].to_string(), cats[1].to_string())
                }
                _ => return Err(CliError("give both --left and --right".into())),
            };
            Ok((load_in(&t, file, &l)?, load_in(&t, file, &r)?, Some(t)))
        }
        _ => Err(CliError("expected one file or two category specs".into())),
    }
}

/// The functor entry of the file (when both categories are entries of one theory file) that
/// goes from the left category to the right one, and whether it is an equivalence: `Ok` with
/// the witness built from it (re-checked by the core), or why not.
#[allow(clippy::type_complexity)]
fn candidate(
    l: &NamedCategory,
    r: &NamedCategory,
    t: Option<&Theory>,
) -> Result<Option<(String, Result<AnyEquivalence, String>)>, CliError> {
    use catcheck::search::candidate::{
        explicit_functor_is_equivalence, thin_functor_is_equivalence,
    };
    let (Some(t), (_, Some(ln)), (_, Some(rn))) = (t, split_entry(&l.label), split_entry(&r.label))
    else {
        return Ok(None);
    };
    for e in &t.entries {
        let Body::Functor(fe) = &e.body else { continue };
        if fe.source != ln || fe.target != rn {
            continue;
        }
        let verdict = match (&fe.map, &l.category, &r.category) {
            (FunctorMap::Thin(f), AnyCategory::Thin(p), AnyCategory::Thin(q)) => {
                match check_monotone(p, q, f, 1).into_iter().next() {
                    Some(v) => Err(format!("not a functor: {}", v.describe(p, q, f))),
                    None => thin_functor_is_equivalence(p, q, f)
                        .map(|g| AnyEquivalence::Thin(f.clone(), g)),
                }
            }
            (FunctorMap::Explicit(f), AnyCategory::Explicit(c), AnyCategory::Explicit(d)) => {
                explicit_functor_is_equivalence(c, d, f).map(AnyEquivalence::Explicit)
            }
            _ => continue,
        };
        if let Err(why) = &verdict {
            if why.starts_with("bug:") {
                return Err(CliError(why.clone()));
            }
        }
        return Ok(Some((e.name.clone(), verdict)));
    }
    Ok(None)
}

/// Runs `catcheck equivalence`.
pub fn equivalence(a: EquivalenceArgs) -> Result<i32, CliError> {
    let bud = budget(&a.budget)?;
    let (l, r, theory) = two_categories(&a)?;
    let cand = candidate(&l, &r, theory.as_ref())?;
    let eq = match &cand {
        // The file's own functor is an equivalence: it is the witness.
        Some((_, Ok(w))) => catcheck::search::iso::Answer {
            decision: Decision::Yes(w.clone()),
            nodes: 0,
        },
        _ => any_equivalence(&l.category, &r.category, &bud).map_err(CliError)?,
    };
    let iso = match &eq.decision {
        Decision::No(why) => Decision::No(format!("not equivalent, so not isomorphic: {why}")),
        _ => {
            any_isomorphism(&l.category, &r.category, &bud)
                .map_err(CliError)?
                .decision
        }
    };
    let mut out = json!({
        "command": "equivalence",
        "left": l.label,
        "right": r.label,
        "equivalent": decision_json(&eq.decision),
        "isomorphic": decision_json(&iso),
        "reason": eq.decision.reason(),
        "isomorphic_reason": iso.reason(),
        "nodes": eq.nodes,
    });
    if let Some((name, verdict)) = &cand {
        out["candidate"] = json!({
            "functor": name,
            "equivalence": verdict.is_ok(),
            "reason": match verdict {
                Ok(_) => "full, faithful and essentially surjective; witness re-checked by the core".to_string(),
                Err(why) => why.clone(),
            },
        });
    }
    if let Decision::Yes(w) = &eq.decision {
        let (wj, cert) = match w {
            AnyEquivalence::Explicit(w) => {
                let (AnyCategory::Explicit(c), AnyCategory::Explicit(d)) =
                    (&l.category, &r.category)
                else {
                    return Err(CliError("bug: explicit witness for thin categories".into()));
                };
                (
                    equivalence_json(c, d, w),
                    certificate(&l.category, &r.category, &Witness::Equivalence(w)),
                )
            }
            AnyEquivalence::Thin(f, g) => {
                let p =
                    thin_view(&l.category).ok_or_else(|| CliError("bug: thin witness".into()))?;
                let q =
                    thin_view(&r.category).ok_or_else(|| CliError("bug: thin witness".into()))?;
                (
                    json!({"forward": monotone_json(&p, &q, f), "backward": monotone_json(&q, &p, g)}),
                    certificate(
                        &AnyCategory::Thin(p.clone()),
                        &AnyCategory::Thin(q.clone()),
                        &Witness::Thin(Claim::Equivalence, f, g),
                    ),
                )
            }
        };
        out["witness"] = wj;
        if let Some(path) = &a.certificate {
            write_json(path, &cert)?;
        }
    }
    if let Decision::Yes(w) = &iso {
        out["isomorphism"] = iso_witness_json(&l.category, &r.category, w);
    }
    if a.json {
        println!("{out}");
    } else {
        let word = |d: Option<bool>| match d {
            Some(true) => "yes",
            Some(false) => "no",
            None => "undecided",
        };
        println!(
            "equivalent: {} ({})",
            word(eq.decision.as_bool()),
            eq.decision.reason()
        );
        println!("isomorphic: {} ({})", word(iso.as_bool()), iso.reason());
        if let Some(c) = out.get("candidate") {
            let yes = c["equivalence"].as_bool() == Some(true);
            println!(
                "candidate {}: {} ({})",
                c["functor"].as_str().unwrap_or(""),
                if yes {
                    "an equivalence"
                } else {
                    "not an equivalence"
                },
                c["reason"].as_str().unwrap_or("")
            );
        }
        if let Some(f) = out["witness"].get("forward") {
            println!("F: {} → {}", l.label, r.label);
            show_functor(f);
        }
        if let Some(g) = out["witness"].get("backward") {
            println!("G: {} → {}", r.label, l.label);
            show_functor(g);
        }
        if let Some(Decision::Yes(AnyEquivalence::Thin(..))) = Some(&eq.decision) {
            println!("η: Id ⇒ G∘F and ε: F∘G ⇒ Id: each component is a reachability fact x ≅ G(F x), F(G y) ≅ y, checked by the core");
        }
    }
    Ok(exit_of(&eq.decision))
}

fn equivalence_json(c: &FiniteCategory, d: &FiniteCategory, w: &EquivalenceWitness) -> Value {
    json!({
        "forward": functor_json(c, d, &w.forward),
        "backward": functor_json(d, c, &w.backward),
        "unit": nat_json(c, c, &w.unit),
        "counit": nat_json(d, d, &w.counit),
    })
}

// ---------------------------------------------------------------- funcat

/// Runs `catcheck funcat`.
pub fn funcat(a: FuncatArgs) -> Result<i32, CliError> {
    let bud = budget(&a.budget)?;
    let s = load(&a.source, a.format)?;
    let t = load(&a.target, a.format)?;
    let (c, d) = (
        expand(&s.category, &s.label)?,
        expand(&t.category, &t.label)?,
    );
    let fc = match functor_category(&c, &d, a.max_objects, a.max_arrows, &bud) {
        Ok(fc) => fc,
        Err(catcheck::search::funcat::FuncatError::Undecided { what, so_far }) => {
            let msg = format!(
                "undecided: the search budget ran out while counting the {what} of Fun(A, B) ({so_far} found so far)"
            );
            if a.json {
                println!(
                    "{}",
                    json!({"command": "funcat", "built": Value::Null, "reason": msg})
                );
            } else {
                println!("{msg}");
            }
            return Ok(EXIT_UNDECIDED);
        }
        Err(e) => return Err(CliError(e.to_string())),
    };
    let cat = &fc.category;
    if let Some(path) = &a.emit {
        let mut entries = vec![category_entry("Fun", cat)];
        entries.insert(0, category_entry("B", &d));
        entries.insert(0, category_entry("A", &c));
        write_json(
            path,
            &theory_file(
                &format!(
                    "Fun(A, B) for A = {}, B = {}: object Fi is functor i, arrow tj natural transformation j",
                    s.label, t.label
                ),
                entries,
            ),
        )?;
    }
    let functors: Vec<Value> = fc
        .functors
        .iter()
        .map(|f| functor_json(&c, &d, f))
        .collect();
    let out = json!({
        "command": "funcat",
        "source": s.label,
        "target": t.label,
        "built": true,
        "objects": cat.n_objects(),
        "arrows": cat.n_arrows().to_string(),
        "composable_pairs": cat.n_composable_pairs().to_string(),
        "functors": functors,
    });
    if a.json {
        println!("{out}");
    } else {
        println!(
            "Fun({}, {}): {} objects (functors), {} arrows (natural transformations), {} composable pairs",
            s.label,
            t.label,
            cat.n_objects(),
            cat.n_arrows(),
            cat.n_composable_pairs()
        );
        for (i, f) in functors.iter().enumerate().take(SHOW) {
            println!("F{i}:");
            show_functor(f);
        }
        if let Some(p) = &a.emit {
            println!("written to {}", p.display());
        }
    }
    Ok(EXIT_HOLDS)
}

// ---------------------------------------------------------------- verify

/// Runs `catcheck verify`.
pub fn verify(a: VerifyArgs) -> Result<i32, CliError> {
    let text = read_text(&a.certificate)?;
    let file = a.certificate.display().to_string();
    let (code, out) = match verify_cert(&text) {
        Ok(v) => (
            EXIT_HOLDS,
            json!({"command": "verify", "file": file, "verified": true, "claim": v.claim.name(), "kind": v.kind,
                   "reason": "the checking core accepts the witness"}),
        ),
        Err(CertError::Rejected(m)) => (
            EXIT_FAILS,
            json!({"command": "verify", "file": file, "verified": false, "reason": format!("rejected: {m}")}),
        ),
        Err(CertError::Malformed(m)) => (
            EXIT_USAGE,
            json!({"command": "verify", "file": file, "verified": false, "reason": format!("not a valid certificate: {m}")}),
        ),
    };
    if a.json {
        println!("{out}");
    } else if code == EXIT_HOLDS {
        println!(
            "verified: {file}: {} ({}), re-checked by the core",
            out["claim"].as_str().unwrap_or("?"),
            out["kind"].as_str().unwrap_or("?")
        );
    } else if code == EXIT_USAGE {
        eprintln!("catcheck: {file}: {}", out["reason"].as_str().unwrap_or(""));
    } else {
        println!("{file}: {}", out["reason"].as_str().unwrap_or(""));
    }
    Ok(code)
}
