//! Certificates: writing a witness to a file. The verifier is the kernel's
//! ([`catcheck_core::certificate`]), re-exported here.
//!
//! [`certificate`] writes the format documented in [`catcheck_core::certificate`]: the two
//! categories as theory-file entries named `left` and `right` (every arrow listed, identities
//! named under `"identities"`, so that the witness's indices are the categories' own ids), and
//! the witness as index maps. [`verify`] re-checks such a file with the kernel alone: it reads
//! the two entries with the kernel's own reader, not with [`crate::theory`], so that nothing in
//! this library has to be trusted for a verified certificate to be right.

use super::emit::{category_entry, thin_entry, write_category_entry, write_thin_entry, EntryNames};
use crate::core::thin_functor::MonotoneMap;
use crate::core::{
    AnyCategory, CategoryRef, EquivalenceWitness, Functor, IsoWitness, NaturalTransformation,
};
use serde_json::{json, Value};
use std::io::{self, Write};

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

fn write_ints(w: &mut dyn Write, v: impl Iterator<Item = u32>) -> io::Result<()> {
    w.write_all(b"[")?;
    let mut buf = itoa_buf();
    for (i, x) in v.enumerate() {
        if i > 0 {
            w.write_all(b",")?;
        }
        w.write_all(fmt_u32(&mut buf, x))?;
    }
    w.write_all(b"]")
}

/// A buffer for [`fmt_u32`].
fn itoa_buf() -> [u8; 10] {
    [0; 10]
}

/// `x` in decimal, in `buf`.
fn fmt_u32(buf: &mut [u8; 10], mut x: u32) -> &[u8] {
    let mut i = buf.len();
    loop {
        i -= 1;
        buf[i] = b'0' + (x % 10) as u8;
        x /= 10;
        if x == 0 {
            break;
        }
    }
    &buf[i..]
}

fn write_fmap(w: &mut dyn Write, f: &Functor) -> io::Result<()> {
    w.write_all(b"{\"arrows\":")?;
    write_ints(w, f.arrows.iter().map(|a| a.raw()))?;
    w.write_all(b",\"objects\":")?;
    write_ints(w, f.objects.iter().map(|x| x.raw()))?;
    w.write_all(b"}")
}

fn write_mmap(w: &mut dyn Write, f: &MonotoneMap) -> io::Result<()> {
    w.write_all(b"{\"objects\":")?;
    write_ints(w, f.objects.iter().map(|x| x.raw()))?;
    w.write_all(b"}")
}

fn write_entry(w: &mut dyn Write, name: &str, c: CategoryRef<'_>) -> io::Result<()> {
    match c {
        CategoryRef::Explicit(c) => write_category_entry(w, name, c, &EntryNames::of(c)),
        CategoryRef::Thin(p) => write_thin_entry(w, name, p, &EntryNames::thin(p)),
    }
}

/// Writes the certificate of a witness between `left` and `right` (exactly the categories the
/// witness refers to) to `w`: the same bytes as `serde_json::to_writer` of [`certificate`],
/// written as they are made instead of built as one JSON value first (see
/// [`super::emit::write_category_entry`]); put it through `crate::output::write_streamed` to
/// write a file whole, on a clock.
pub fn write_certificate(
    w: &mut dyn Write,
    left: CategoryRef<'_>,
    right: CategoryRef<'_>,
    wit: &Witness<'_>,
) -> io::Result<()> {
    let claim = match wit {
        Witness::Iso(_) => Claim::Isomorphism,
        Witness::Equivalence(_) => Claim::Equivalence,
        Witness::Functor(_) | Witness::Monotone(_) => Claim::Functor,
        Witness::Thin(c, _, _) => *c,
    };
    w.write_all(b"{\"catcheck_certificate\":1,\"claim\":")?;
    super::emit::write_str(w, claim.name())?;
    w.write_all(b",\"left\":")?;
    write_entry(w, "left", left)?;
    w.write_all(b",\"right\":")?;
    write_entry(w, "right", right)?;
    w.write_all(b",\"witness\":")?;
    match wit {
        Witness::Iso(x) => {
            w.write_all(b"{\"backward\":")?;
            write_fmap(w, &x.backward)?;
            w.write_all(b",\"forward\":")?;
            write_fmap(w, &x.forward)?;
        }
        Witness::Equivalence(x) => {
            w.write_all(b"{\"backward\":")?;
            write_fmap(w, &x.backward)?;
            w.write_all(b",\"counit\":")?;
            write_ints(w, x.counit.components.iter().map(|a| a.raw()))?;
            w.write_all(b",\"forward\":")?;
            write_fmap(w, &x.forward)?;
            w.write_all(b",\"unit\":")?;
            write_ints(w, x.unit.components.iter().map(|a| a.raw()))?;
        }
        Witness::Functor(f) => {
            w.write_all(b"{\"forward\":")?;
            write_fmap(w, f)?;
        }
        Witness::Thin(_, f, g) => {
            w.write_all(b"{\"backward\":")?;
            write_mmap(w, g)?;
            w.write_all(b",\"forward\":")?;
            write_mmap(w, f)?;
        }
        Witness::Monotone(f) => {
            w.write_all(b"{\"forward\":")?;
            write_mmap(w, f)?;
        }
    }
    w.write_all(b"}}")
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::construct::{cyclic_group, product_group};
    use crate::core::thin_functor::MonotoneMap;
    use crate::core::{CategoryRef, ObjId};

    #[test]
    fn the_streamed_certificate_is_the_bytes_of_the_value() {
        let c = cyclic_group(6).unwrap();
        let d = product_group(2, 3).unwrap();
        let ans =
            crate::search::iso::isomorphism(&c, &d, &crate::search::Budget::unlimited()).unwrap();
        let crate::search::iso::Decision::Yes(w) = ans.decision else {
            panic!("C6 ≅ C2 × C3")
        };
        let (l, r) = (c.table(), d.table());
        for wit in [Witness::Iso(&w), Witness::Functor(&w.forward)] {
            let v = certificate(
                &AnyCategory::Explicit(l.clone()),
                &AnyCategory::Explicit(r.clone()),
                &wit,
            );
            let mut out = Vec::new();
            write_certificate(
                &mut out,
                CategoryRef::Explicit(l),
                CategoryRef::Explicit(r),
                &wit,
            )
            .unwrap();
            assert_eq!(String::from_utf8(out).unwrap(), v.to_string());
        }
        let p = crate::core::Preorder::from_relation(3, &[(0, 1), (1, 2)]).unwrap();
        let id = MonotoneMap {
            objects: (0..3).map(|i| ObjId::new(i).unwrap()).collect(),
        };
        for wit in [
            Witness::Thin(Claim::Isomorphism, &id, &id),
            Witness::Monotone(&id),
        ] {
            let v = certificate(
                &AnyCategory::Thin(p.clone()),
                &AnyCategory::Thin(p.clone()),
                &wit,
            );
            let mut out = Vec::new();
            write_certificate(&mut out, CategoryRef::Thin(&p), CategoryRef::Thin(&p), &wit)
                .unwrap();
            assert_eq!(String::from_utf8(out).unwrap(), v.to_string());
        }
    }
}
