//! Certificates: a witness written to a file, and its re-check using only the checking core.
//!
//! # Format
//!
//! ```json
//! { "catcheck_certificate": 1,
//!   "claim": "isomorphism" | "equivalence" | "functor",
//!   "left": ENTRY, "right": ENTRY,
//!   "witness": { "forward": MAP, "backward": MAP, "unit": [ARROW...], "counit": [ARROW...] } }
//! ```
//!
//! `left` and `right` are theory-file entries (`"kind": "category"` or `"kind": "thin"`, with
//! different names), read by the theory reader. A MAP is `{"objects": [OBJ...], "arrows":
//! [ARROW...]}` (0-based indices in the order the entry lists them; identities that the entry
//! leaves implicit come after the listed arrows), or `{"objects": [...]}` between thin
//! categories. `isomorphism` needs `forward` and `backward`; `equivalence` also needs `unit` and
//! `counit` between explicit categories (between thin ones the natural isomorphisms are
//! implied and must be left out); `functor` needs only `forward`.
//!
//! # Verification fails closed
//!
//! [`verify`] rejects any unknown key, unknown claim, unknown version, a missing part, an index
//! that is not a non-negative integer, an invalid category, and any witness the core rejects.
//! The decision is made by [`crate::core`] alone: `check_category`, `check_functor`,
//! `check_isomorphism`, `check_equivalence` and their thin counterparts.

use super::emit::{category_entry, thin_entry};
use crate::core::thin_functor::{
    check_monotone, check_thin_equivalence, check_thin_isomorphism, MonotoneMap,
};
use crate::core::{
    check_category, check_equivalence, check_functor, check_isomorphism, AnyCategory, ArrowId,
    AssocMethod, EquivalenceWitness, Functor, IsoWitness, NaturalTransformation, ObjId,
};
use crate::theory::parse_str;
use serde_json::{json, Map, Value};

/// The claim of a certificate.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Claim {
    /// `left ≅ right`.
    Isomorphism,
    /// `left ≃ right`.
    Equivalence,
    /// `forward` is a functor `left → right`.
    Functor,
}

impl Claim {
    /// The name used in the file.
    pub fn name(self) -> &'static str {
        match self {
            Claim::Isomorphism => "isomorphism",
            Claim::Equivalence => "equivalence",
            Claim::Functor => "functor",
        }
    }
}

/// A witness to be written.
#[derive(Debug, Clone)]
pub enum Witness<'a> {
    /// An explicit isomorphism.
    Iso(&'a IsoWitness),
    /// An explicit equivalence.
    Equivalence(&'a EquivalenceWitness),
    /// A functor.
    Functor(&'a Functor),
    /// A thin isomorphism or equivalence (`F`, `G`).
    Thin(Claim, &'a MonotoneMap, &'a MonotoneMap),
    /// A monotone map (a functor of thin categories).
    Monotone(&'a MonotoneMap),
}

fn entry(name: &str, c: &AnyCategory) -> Value {
    match c {
        AnyCategory::Explicit(c) => category_entry(name, c),
        AnyCategory::Thin(p) => thin_entry(name, p),
    }
}

fn fmap(f: &Functor) -> Value {
    json!({
        "objects": f.objects.iter().map(|x| x.raw()).collect::<Vec<_>>(),
        "arrows": f.arrows.iter().map(|a| a.raw()).collect::<Vec<_>>(),
    })
}

fn mmap(f: &MonotoneMap) -> Value {
    json!({ "objects": f.objects.iter().map(|x| x.raw()).collect::<Vec<_>>() })
}

fn comps(t: &NaturalTransformation) -> Value {
    json!(t.components.iter().map(|a| a.raw()).collect::<Vec<_>>())
}

/// The certificate of a witness between `left` and `right` (exactly the categories the
/// witness refers to).
pub fn certificate(left: &AnyCategory, right: &AnyCategory, w: &Witness<'_>) -> Value {
    let (claim, witness) = match w {
        Witness::Iso(w) => (
            Claim::Isomorphism,
            json!({"forward": fmap(&w.forward), "backward": fmap(&w.backward)}),
        ),
        Witness::Equivalence(w) => (
            Claim::Equivalence,
            json!({"forward": fmap(&w.forward), "backward": fmap(&w.backward),
                   "unit": comps(&w.unit), "counit": comps(&w.counit)}),
        ),
        Witness::Functor(f) => (Claim::Functor, json!({"forward": fmap(f)})),
        Witness::Thin(c, f, g) => (*c, json!({"forward": mmap(f), "backward": mmap(g)})),
        Witness::Monotone(f) => (Claim::Functor, json!({"forward": mmap(f)})),
    };
    json!({
        "catcheck_certificate": 1,
        "claim": claim.name(),
        "left": entry("left", left),
        "right": entry("right", right),
        "witness": witness,
    })
}

/// Why a certificate was not accepted.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum CertError {
    /// The file is not a certificate catcheck understands (exit status 2).
    Malformed(String),
    /// It is well-formed, but the core rejects it (exit status 1).
    Rejected(String),
}

impl std::fmt::Display for CertError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            CertError::Malformed(m) => write!(f, "not a valid certificate: {m}"),
            CertError::Rejected(m) => write!(f, "certificate rejected: {m}"),
        }
    }
}

fn bad(m: impl Into<String>) -> CertError {
    CertError::Malformed(m.into())
}

fn only_keys(o: &Map<String, Value>, path: &str, keys: &[&str]) -> Result<(), CertError> {
    for k in o.keys() {
        if !keys.contains(&k.as_str()) {
            return Err(bad(format!(
                "{path}: unknown key {k:?} (expected one of: {})",
                keys.join(", ")
            )));
        }
    }
    Ok(())
}

fn indices(v: &Value, path: &str) -> Result<Vec<u32>, CertError> {
    let a = v
        .as_array()
        .ok_or_else(|| bad(format!("{path}: expected an array of indices")))?;
    a.iter()
        .enumerate()
        .map(|(i, x)| {
            x.as_u64()
                .filter(|&n| n <= crate::core::ids::MAX_ID as u64)
                .map(|n| n as u32)
                .ok_or_else(|| {
                    bad(format!(
                        "{path}[{i}]: expected a non-negative integer index, found {x}"
                    ))
                })
        })
        .collect()
}

fn get<'a>(o: &'a Map<String, Value>, key: &str, path: &str) -> Result<&'a Value, CertError> {
    o.get(key)
        .ok_or_else(|| bad(format!("{path}: missing key {key:?}")))
}

fn functor_of(v: &Value, path: &str) -> Result<Functor, CertError> {
    let o = v.as_object().ok_or_else(|| {
        bad(format!(
            "{path}: expected an object {{\"objects\", \"arrows\"}}"
        ))
    })?;
    only_keys(o, path, &["objects", "arrows"])?;
    Ok(Functor {
        objects: indices(get(o, "objects", path)?, &format!("{path}.objects"))?
            .into_iter()
            .map(ObjId::from_u32)
            .collect(),
        arrows: indices(get(o, "arrows", path)?, &format!("{path}.arrows"))?
            .into_iter()
            .map(ArrowId::from_u32)
            .collect(),
    })
}

fn monotone_of(v: &Value, path: &str) -> Result<MonotoneMap, CertError> {
    let o = v
        .as_object()
        .ok_or_else(|| bad(format!("{path}: expected an object {{\"objects\"}}")))?;
    only_keys(o, path, &["objects"])?;
    Ok(MonotoneMap {
        objects: indices(get(o, "objects", path)?, &format!("{path}.objects"))?
            .into_iter()
            .map(ObjId::from_u32)
            .collect(),
    })
}

/// What a verified certificate establishes.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Verified {
    /// The claim.
    pub claim: Claim,
    /// "explicit" or "thin".
    pub kind: &'static str,
}

/// Re-checks a certificate with the core only. See the module documentation.
pub fn verify(text: &str) -> Result<Verified, CertError> {
    let v: Value = serde_json::from_str(text).map_err(|e| {
        bad(format!(
            "line {}, column {}: malformed JSON: {e}",
            e.line(),
            e.column()
        ))
    })?;
    let o = v
        .as_object()
        .ok_or_else(|| bad("the top level must be a JSON object"))?;
    only_keys(
        o,
        "$",
        &["catcheck_certificate", "claim", "left", "right", "witness"],
    )?;
    if get(o, "catcheck_certificate", "$")?.as_u64() != Some(1) {
        return Err(bad("catcheck_certificate: expected version 1"));
    }
    let claim = match get(o, "claim", "$")?.as_str() {
        Some("isomorphism") => Claim::Isomorphism,
        Some("equivalence") => Claim::Equivalence,
        Some("functor") => Claim::Functor,
        other => {
            return Err(bad(format!(
                "claim: expected \"isomorphism\", \"equivalence\" or \"functor\", found {other:?}"
            )))
        }
    };
    let theory = json!({"catcheck": 1, "entries": [get(o, "left", "$")?, get(o, "right", "$")?]});
    let t = parse_str(
        &theory.to_string(),
        "certificate",
        &crate::theory::Kinds::basic(),
    )
    .map_err(|e| bad(format!("left/right (read as entries[0], entries[1]): {e}")))?;
    if t.entries.len() != 2 {
        return Err(bad("expected exactly two categories"));
    }
    let cats: Vec<AnyCategory> = t
        .entries
        .iter()
        .map(|e| {
            e.as_category()
                .ok_or_else(|| bad(format!("{} is a {}, not a category", e.name, e.kind())))
        })
        .collect::<Result<_, _>>()?;
    for (which, c) in ["left", "right"].iter().zip(&cats) {
        if let AnyCategory::Explicit(c) = c {
            let r = check_category(c, AssocMethod::Generators, 1);
            if !r.is_valid() {
                return Err(CertError::Rejected(format!("{which} is not a category")));
            }
        }
    }
    let w = get(o, "witness", "$")?
        .as_object()
        .ok_or_else(|| bad("witness: expected an object"))?;
    let rej = |m: String| CertError::Rejected(m);
    match (&cats[0], &cats[1]) {
        (AnyCategory::Explicit(c), AnyCategory::Explicit(d)) => {
            match claim {
                Claim::Functor => {
                    only_keys(w, "witness", &["forward"])?;
                    let f = functor_of(get(w, "forward", "witness")?, "witness.forward")?;
                    if let Some(v) = check_functor(c, d, &f, 1).into_iter().next() {
                        return Err(rej(format!("not a functor: {}", v.kind())));
                    }
                }
                Claim::Isomorphism => {
                    only_keys(w, "witness", &["forward", "backward"])?;
                    let iw = IsoWitness {
                        forward: functor_of(get(w, "forward", "witness")?, "witness.forward")?,
                        backward: functor_of(get(w, "backward", "witness")?, "witness.backward")?,
                    };
                    check_isomorphism(c, d, &iw).map_err(|e| rej(e.to_string()))?;
                }
                Claim::Equivalence => {
                    only_keys(w, "witness", &["forward", "backward", "unit", "counit"])?;
                    let nat = |k: &str| -> Result<NaturalTransformation, CertError> {
                        Ok(NaturalTransformation {
                            components: indices(get(w, k, "witness")?, &format!("witness.{k}"))?
                                .into_iter()
                                .map(ArrowId::from_u32)
                                .collect(),
                        })
                    };
                    let ew = EquivalenceWitness {
                        forward: functor_of(get(w, "forward", "witness")?, "witness.forward")?,
                        backward: functor_of(get(w, "backward", "witness")?, "witness.backward")?,
                        unit: nat("unit")?,
                        counit: nat("counit")?,
                    };
                    check_equivalence(c, d, &ew).map_err(|e| rej(e.to_string()))?;
                }
            }
            Ok(Verified {
                claim,
                kind: "explicit",
            })
        }
        (AnyCategory::Thin(p), AnyCategory::Thin(q)) => {
            match claim {
                Claim::Functor => {
                    only_keys(w, "witness", &["forward"])?;
                    let f = monotone_of(get(w, "forward", "witness")?, "witness.forward")?;
                    if let Some(v) = check_monotone(p, q, &f, 1).into_iter().next() {
                        return Err(rej(format!("not a functor: {}", v.describe(p, q, &f))));
                    }
                }
                Claim::Isomorphism | Claim::Equivalence => {
                    only_keys(w, "witness", &["forward", "backward"])?;
                    let f = monotone_of(get(w, "forward", "witness")?, "witness.forward")?;
                    let g = monotone_of(get(w, "backward", "witness")?, "witness.backward")?;
                    let r = if claim == Claim::Isomorphism {
                        check_thin_isomorphism(p, q, &f, &g)
                    } else {
                        check_thin_equivalence(p, q, &f, &g)
                    };
                    r.map_err(|e| rej(format!("the core rejects the witness ({})", e.kind())))?;
                }
            }
            Ok(Verified {
                claim,
                kind: "thin",
            })
        }
        _ => Err(bad(
            "left and right must both be explicit (\"category\") or both thin",
        )),
    }
}
