//! Certificates: writing a witness to a file. The verifier is the kernel's
//! ([`catcheck_core::certificate`]), re-exported here.
//!
//! [`certificate`] writes the format documented in [`catcheck_core::certificate`]: the two
//! categories as theory-file entries named `left` and `right` (every arrow listed, identities
//! named under `"identities"`, so that the witness's indices are the categories' own ids), and
//! the witness as index maps. [`verify`] re-checks such a file with the kernel alone: it reads
//! the two entries with the kernel's own reader, not with [`crate::theory`], so that nothing in
//! this library has to be trusted for a verified certificate to be right.

use super::emit::{category_entry, thin_entry};
use crate::core::thin_functor::MonotoneMap;
use crate::core::{AnyCategory, EquivalenceWitness, Functor, IsoWitness, NaturalTransformation};
use serde_json::{json, Value};

pub use catcheck_core::certificate::{
    verify, verify_owned, verify_owned_until, CertError, Claim, Malformed, Rejection, Side,
    Verified, VerifyStopped,
};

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
