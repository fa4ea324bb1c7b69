//! The certificate verifier: re-checks a witness written to a file, with this crate alone.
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
//! `left` and `right` are theory-file entries of kind `"category"` or `"thin"` (both of the
//! same kind, with different names; docs/theory-format.md), read by this crate's own reader
//! (`certificate/entry.rs`). A MAP is `{"objects": [OBJ...], "arrows": [ARROW...]}` of 0-based
//! indices in the order the entry lists them (identities that the entry leaves implicit come
//! after the listed arrows), or `{"objects": [...]}` between thin categories. `isomorphism`
//! needs `forward` and `backward`; `equivalence` also needs `unit` and `counit` between explicit
//! categories (between thin ones the natural isomorphisms are implied and must be left out);
//! `functor` needs only `forward`. The library writes certificates with
//! `catcheck::search::certificate::certificate`.
//!
//! # Verification fails closed
//!
//! [`verify`] rejects any unknown key, unknown claim, unknown version, a missing part, an index
//! that is not a non-negative integer, categories of different kinds, an invalid category and
//! any witness a check rejects. Every decision is made by this crate's checks:
//! [`Category::new`](crate::Category::new), [`check_functor`](crate::check_functor),
//! [`check_isomorphism`](crate::check_isomorphism),
//! [`check_equivalence`](crate::check_equivalence), [`check_monotone`](crate::check_monotone),
//! [`check_thin_isomorphism`](crate::check_thin_isomorphism) and
//! [`check_thin_equivalence`](crate::check_thin_equivalence) (through their `_until` forms). The reader
//! only turns JSON into tables; it never decides that something holds.
//!
//! # Errors
//!
//! A [`CertError`] is either [`CertError::Malformed`] (the text is not a certificate this
//! verifier reads: the `catcheck verify` exit status 2) with the JSON path of the problem
//! (`left.arrows[3]`, `witness.forward.objects[0]`) or the line and column of malformed JSON, or
//! [`CertError::Rejected`] (a well-formed certificate that a check refuses: exit status 1), with
//! the typed violation.
//!
//! ```
//! use catcheck_core::certificate::{verify, CertError, Claim};
//! // Z/2: one object and an involution s (s∘s = 1); the identity 1_* is implicit, so it is
//! // arrow 1, after the listed arrow s. The identity functor is an isomorphism Z/2 ≅ Z/2.
//! let text = r#"{
//!   "catcheck_certificate": 1, "claim": "isomorphism",
//!   "left":  {"kind": "category", "name": "L", "objects": ["*"], "arrows": [["s", "*", "*"]],
//!             "composition": [["s", "s", "1_*"]]},
//!   "right": {"kind": "category", "name": "R", "objects": ["*"], "arrows": [["s", "*", "*"]],
//!             "composition": [["s", "s", "1_*"]]},
//!   "witness": {"forward":  {"objects": [0], "arrows": [0, 1]},
//!               "backward": {"objects": [0], "arrows": [0, 1]}}}"#;
//! assert_eq!(verify(text).unwrap().claim, Claim::Isomorphism);
//! // Sending s to the identity gives functors, but not inverse ones: rejected.
//! let bad = text.replace("[0, 1]", "[1, 1]");
//! assert!(matches!(verify(&bad), Err(CertError::Rejected(_))));
//! // A misspelt key is never ignored: malformed, with its JSON path.
//! let typo = text.replace("\"backward\"", "\"backwards\"");
//! let e = verify(&typo).unwrap_err().to_string();
//! assert!(e.contains("witness.backwards: unknown key"), "{e}");
//! //! ```

mod entry;
mod json;

use crate::category::{Checked, InvalidCategory};
use crate::functor::{
    check_equivalence_until, check_functor_until, check_isomorphism_until, EquivalenceWitness,
    Functor, FunctorViolation, IsoWitness, NaturalTransformation, WitnessError,
};
use crate::ids::{ArrowId, ObjId, MAX_ID};
use crate::thin_functor::{
    check_monotone_until, check_thin_equivalence_until, check_thin_isomorphism_until, MonotoneMap,
    ThinViolation,
};
use crate::AnyCategory;
pub use json::MAX_CERTIFICATE_BYTES;
use json::{describe, Node};
use serde_json::Value;
use std::fmt;

/// The claim of a certificate.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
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

    /// The claim with this name in the file, if there is one.
    pub fn from_name(name: &str) -> Option<Claim> {
        [Claim::Isomorphism, Claim::Equivalence, Claim::Functor]
            .into_iter()
            .find(|c| c.name() == name)
    }
}

/// What a verified certificate establishes.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Verified {
    /// The claim.
    pub claim: Claim,
    /// "explicit" or "thin".
    pub kind: &'static str,
}

/// Why a certificate was not accepted.
#[derive(Debug, Clone, PartialEq, Eq)]
#[non_exhaustive]
pub enum CertError {
    /// The text is not a certificate this verifier reads (`catcheck verify` exits with 2).
    Malformed(Malformed),
    /// It is well-formed, but a check rejects it (`catcheck verify` exits with 1).
    Rejected(Rejection),
}

impl fmt::Display for CertError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            CertError::Malformed(m) => write!(f, "not a valid certificate: {m}"),
            CertError::Rejected(r) => write!(f, "certificate rejected: {r}"),
        }
    }
}

impl std::error::Error for CertError {
    fn source(&self) -> Option<&(dyn std::error::Error + 'static)> {
        match self {
            CertError::Malformed(m) => Some(m),
            CertError::Rejected(r) => Some(r),
        }
    }
}

/// Where and why the text is not a certificate.
#[derive(Debug, Clone, PartialEq, Eq)]
#[non_exhaustive]
pub struct Malformed {
    /// The JSON path of the offending value (`left.arrows[3]`, `(root)` for the document), or
    /// `line L, column C` when the text is not JSON.
    pub at: String,
    /// What was expected and what was found.
    pub message: String,
}

impl fmt::Display for Malformed {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}: {}", self.at, self.message)
    }
}

impl std::error::Error for Malformed {}

/// Which category of the certificate.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Side {
    /// `left`.
    Left,
    /// `right`.
    Right,
}

impl Side {
    /// "left" or "right", the key in the file.
    pub fn name(self) -> &'static str {
        match self {
            Side::Left => "left",
            Side::Right => "right",
        }
    }
}

/// The check that refused a well-formed certificate.
#[derive(Debug, Clone, PartialEq, Eq)]
#[non_exhaustive]
pub enum Rejection {
    /// `left` or `right` breaks an axiom of a category.
    NotACategory {
        /// Which one.
        side: Side,
        /// The table and the first violation.
        error: Box<InvalidCategory>,
    },
    /// The `forward` map of a `functor` claim between explicit categories is not a functor.
    NotAFunctor {
        /// The first violation.
        violation: FunctorViolation,
        /// It, in words with the categories' names.
        description: String,
    },
    /// An isomorphism or equivalence witness between explicit categories is refused.
    Witness(WitnessError),
    /// The `forward` map of a `functor` claim between thin categories is not monotone.
    NotMonotone {
        /// The first violation.
        violation: ThinViolation,
        /// It, in words with the categories' names.
        description: String,
    },
    /// An isomorphism or equivalence witness between thin categories is refused.
    ThinWitness(ThinViolation),
}

impl fmt::Display for Rejection {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Rejection::NotACategory { side, error } => {
                write!(f, "{} is not a category", side.name())?;
                match error.report.violations.first() {
                    Some(v) => write!(f, ": {}", v.describe(&error.table)),
                    None => Ok(()),
                }
            }
            Rejection::NotAFunctor { description, .. }
            | Rejection::NotMonotone { description, .. } => {
                write!(f, "not a functor: {description}")
            }
            Rejection::Witness(e) => write!(f, "{e}"),
            Rejection::ThinWitness(v) => write!(f, "the witness is refused: {v}"),
        }
    }
}

impl std::error::Error for Rejection {
    fn source(&self) -> Option<&(dyn std::error::Error + 'static)> {
        match self {
            Rejection::NotACategory { error, .. } => Some(error.as_ref()),
            Rejection::NotAFunctor { violation, .. } => Some(violation),
            Rejection::Witness(e) => Some(e),
            Rejection::NotMonotone { violation, .. } | Rejection::ThinWitness(violation) => {
                Some(violation)
            }
        }
    }
}

const TOP_KEYS: &[&str] = &["catcheck_certificate", "claim", "left", "right", "witness"];

/// Re-checks a certificate with this crate only. See the module documentation.
pub fn verify(text: &str) -> Result<Verified, CertError> {
    // A predicate that never says stop never stops the check.
    match verify_doc(&json::parse_strict(text)?, &|| false) {
        Ok(v) => Ok(v),
        Err(Fail::Cert(e)) => Err(e),
        Err(Fail::Stopped(s)) => Err(CertError::Malformed(Malformed {
            at: "(root)".to_string(),
            message: format!("internal error: stopped without a stop predicate: {s}"),
        })),
    }
}

/// [`verify`] of a text the caller gives up: it is dropped as soon as it is parsed, so that a
/// large certificate is not held twice (as text and as its compact tree) while it is checked.
pub fn verify_owned(text: String) -> Result<Verified, CertError> {
    // A predicate that never says stop never stops the check.
    match verify_owned_until(text, &|| false) {
        Ok(r) => r,
        Err(s) => Err(CertError::Malformed(Malformed {
            at: "(root)".to_string(),
            message: format!("internal error: stopped without a stop predicate: {s}"),
        })),
    }
}

/// Where [`verify_owned_until`] stopped because its predicate said so: the phase (`parsing the
/// certificate`, `reading the certificate's categories`, `the kernel's check of the left category`, `... of the right category`, `...
/// of the witness`) and how far it got, in words.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct VerifyStopped {
    /// The phase.
    pub phase: &'static str,
    /// How far it got.
    pub progress: String,
}

/// `the kernel's check of the witness: the forward functor: 65,536 of 1,000,000 composable
/// pairs`.
impl fmt::Display for VerifyStopped {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}: {}", self.phase, self.progress)
    }
}

/// [`verify_owned`] that asks `stop` as it goes: every 65,536 values while the text is parsed,
/// then in the axiom checks of the two categories ([`crate::check_category_until`]) and the
/// witness's ([`crate::check_isomorphism_until`] and the like). The outer `Err` says where it
/// stopped.
pub fn verify_owned_until(
    text: String,
    stop: &dyn Fn() -> bool,
) -> Result<Result<Verified, CertError>, VerifyStopped> {
    let doc = match json::parse_strict_until(&text, stop) {
        Ok(Ok(d)) => d,
        Ok(Err(e)) => return Ok(Err(e)),
        Err(values) => {
            return Err(VerifyStopped {
                phase: "parsing the certificate",
                progress: format!(
                    "{} values read, of {} bytes of text",
                    crate::axioms::grouped(values),
                    crate::axioms::grouped(text.len() as u64)
                ),
            })
        }
    };
    drop(text);
    match verify_doc(&doc, stop) {
        Ok(v) => Ok(Ok(v)),
        Err(Fail::Cert(e)) => Ok(Err(e)),
        Err(Fail::Stopped(s)) => Err(s),
    }
}

/// Why [`verify_doc`] did not verify: the certificate's error, or the stop predicate.
enum Fail {
    Cert(CertError),
    Stopped(VerifyStopped),
}

impl From<CertError> for Fail {
    fn from(e: CertError) -> Self {
        Fail::Cert(e)
    }
}

impl From<crate::json::walk::WalkError> for Fail {
    fn from(e: crate::json::walk::WalkError) -> Self {
        Fail::Cert(e.into())
    }
}

fn witness_stopped(s: crate::functor::CheckStopped) -> Fail {
    Fail::Stopped(VerifyStopped {
        phase: "the kernel's check of the witness",
        progress: s.to_string(),
    })
}

fn verify_doc(doc: &crate::json::Doc, stop: &dyn Fn() -> bool) -> Result<Verified, Fail> {
    let root = Node::root(doc.root(), ());
    root.only_keys(TOP_KEYS)?;
    let claim = read_claim(root)?;
    let (left, right) = read_sides(root, stop)?;
    let witness = root.require("witness")?;
    witness.object()?;
    let keys: &[&str] = match (claim, &left) {
        (Claim::Functor, _) => &["forward"],
        (Claim::Equivalence, Checked::Explicit(_)) => &["forward", "backward", "unit", "counit"],
        _ => &["forward", "backward"],
    };
    witness.only_keys(keys)?;
    match (&left, &right) {
        (Checked::Explicit(c), Checked::Explicit(d)) => {
            check_explicit_witness(claim, c, d, witness, stop)?;
            Ok(Verified {
                claim,
                kind: "explicit",
            })
        }
        (Checked::Thin(p), Checked::Thin(q)) => {
            check_thin_witness(claim, p, q, witness, stop)?;
            Ok(Verified {
                claim,
                kind: "thin",
            })
        }
        // Unreachable after the kind comparison in `read_sides`; refused rather than assumed.
        _ => Err(root
            .fail("left and right must both be explicit (\"category\") or both thin")
            .into()),
    }
}

/// The certificate's version (must be 1) and its claim.
fn read_claim(root: Node<'_, '_>) -> Result<Claim, Fail> {
    let version = root.require("catcheck_certificate")?;
    if version.value.as_u64() != Some(1) {
        return Err(version
            .fail(format!(
                "expected version 1, found {}",
                describe(version.value)
            ))
            .into());
    }
    let claim_node = root.require("claim")?;
    let claim = claim_node
        .value
        .as_str()
        .and_then(Claim::from_name)
        .ok_or_else(|| {
            claim_node.expected("the claim \"isomorphism\", \"equivalence\" or \"functor\"")
        })?;
    Ok(claim)
}

/// The certificate's `left` and `right` categories, read (with distinct names and of the same
/// kind) and checked by the kernel, asking `stop`.
fn read_sides(root: Node<'_, '_>, stop: &dyn Fn() -> bool) -> Result<(Checked, Checked), Fail> {
    let clock = entry::Clock::new(stop);
    let read = |node: Node<'_, '_>| -> Result<(String, AnyCategory), Fail> {
        entry::read_entry_until(node, &clock).map_err(|e| match e {
            CertError::Malformed(m) if clock.stopped() => Fail::Stopped(VerifyStopped {
                phase: "reading the certificate's categories",
                progress: format!("at {}", m.at),
            }),
            e => Fail::Cert(e),
        })
    };
    let (left_name, left) = read(root.require("left")?)?;
    let right_node = root.require("right")?;
    let (right_name, right) = read(right_node)?;
    if left_name == right_name {
        return Err(right_node
            .require("name")?
            .fail(format!(
                "duplicate entry name {right_name:?} (left has it too)"
            ))
            .into());
    }
    if left.kind() != right.kind() {
        return Err(root
            .fail(format!(
                "left and right must both be explicit (\"category\") or both thin, found {} and {}",
                left.kind(),
                right.kind()
            ))
            .into());
    }
    let check = |side: Side, c: AnyCategory| -> Result<Checked, Fail> {
        match c.check_until(stop) {
            Err(s) => Err(Fail::Stopped(VerifyStopped {
                phase: match side {
                    Side::Left => "the kernel's check of the left category",
                    Side::Right => "the kernel's check of the right category",
                },
                progress: s.to_string(),
            })),
            Ok(r) => Ok(
                r.map_err(|error| CertError::Rejected(Rejection::NotACategory { side, error }))?
            ),
        }
    };
    let left = check(Side::Left, left)?;
    let right = check(Side::Right, right)?;
    Ok((left, right))
}

/// The kernel's check of the witness of `claim` between explicit categories `c` and `d`,
/// asking `stop`.
fn check_explicit_witness(
    claim: Claim,
    c: &crate::Category,
    d: &crate::Category,
    witness: Node<'_, '_>,
    stop: &dyn Fn() -> bool,
) -> Result<(), Fail> {
    let rejected = |r: Rejection| CertError::Rejected(r);
    let forward = functor_of(witness.require("forward")?)?;
    match claim {
        Claim::Functor => {
            let vs = check_functor_until(c, d, &forward, 1, stop).map_err(witness_stopped)?;
            if let Some(v) = vs.into_iter().next() {
                let description = v.describe(c, d, &forward);
                return Err(rejected(Rejection::NotAFunctor {
                    violation: v,
                    description,
                })
                .into());
            }
        }
        Claim::Isomorphism => {
            let w = IsoWitness {
                forward,
                backward: functor_of(witness.require("backward")?)?,
            };
            check_isomorphism_until(c, d, &w, stop)
                .map_err(witness_stopped)?
                .map_err(|e| rejected(Rejection::Witness(e)))?;
        }
        Claim::Equivalence => {
            let w = EquivalenceWitness {
                forward,
                backward: functor_of(witness.require("backward")?)?,
                unit: transformation_of(witness.require("unit")?)?,
                counit: transformation_of(witness.require("counit")?)?,
            };
            check_equivalence_until(c, d, &w, stop)
                .map_err(witness_stopped)?
                .map_err(|e| rejected(Rejection::Witness(e)))?;
        }
    }
    Ok(())
}

/// The kernel's check of the witness of `claim` between thin categories `p` and `q`, asking
/// `stop`.
fn check_thin_witness(
    claim: Claim,
    p: &crate::Preorder,
    q: &crate::Preorder,
    witness: Node<'_, '_>,
    stop: &dyn Fn() -> bool,
) -> Result<(), Fail> {
    let rejected = |r: Rejection| CertError::Rejected(r);
    let forward = monotone_of(witness.require("forward")?)?;
    match claim {
        Claim::Functor => {
            let vs = check_monotone_until(p, q, &forward, 1, stop).map_err(witness_stopped)?;
            if let Some(v) = vs.into_iter().next() {
                let description = v.describe(p, q, &forward);
                return Err(rejected(Rejection::NotMonotone {
                    violation: v,
                    description,
                })
                .into());
            }
        }
        Claim::Isomorphism | Claim::Equivalence => {
            let backward = monotone_of(witness.require("backward")?)?;
            let r = if claim == Claim::Isomorphism {
                check_thin_isomorphism_until(p, q, &forward, &backward, stop)
            } else {
                check_thin_equivalence_until(p, q, &forward, &backward, stop)
            };
            r.map_err(witness_stopped)?
                .map_err(|v| rejected(Rejection::ThinWitness(v)))?;
        }
    }
    Ok(())
}

/// Reads one `"category"` or `"thin"` entry with the verifier's reader: its name and its
/// category, not yet checked (pass it to [`AnyCategory::check`]). The paths in errors are
/// relative to the entry (`arrows[3]`). The verifier reads `left` and `right` with this.
pub fn read_entry(entry: &Value) -> Result<(String, AnyCategory), CertError> {
    let doc = json::parse_strict(&entry.to_string())?;
    entry::read_entry(Node::root(doc.root(), ()))
}

/// An array of indices (`u32` ids no larger than [`MAX_ID`]).
fn indices(node: Node<'_, '_>) -> Result<Vec<u32>, CertError> {
    node.items()?
        .map(|x| {
            x.value
                .as_u64()
                .filter(|&n| n <= u64::from(MAX_ID))
                .map(|n| n as u32)
                .ok_or_else(|| x.expected("a non-negative integer index").into())
        })
        .collect()
}

/// `{"objects": [...], "arrows": [...]}`.
fn functor_of(node: Node<'_, '_>) -> Result<Functor, CertError> {
    node.only_keys(&["objects", "arrows"])?;
    Ok(Functor {
        objects: indices(node.require("objects")?)?
            .into_iter()
            .map(ObjId::from_u32)
            .collect(),
        arrows: indices(node.require("arrows")?)?
            .into_iter()
            .map(ArrowId::from_u32)
            .collect(),
    })
}

/// `{"objects": [...]}`.
fn monotone_of(node: Node<'_, '_>) -> Result<MonotoneMap, CertError> {
    node.only_keys(&["objects"])?;
    Ok(MonotoneMap {
        objects: indices(node.require("objects")?)?
            .into_iter()
            .map(ObjId::from_u32)
            .collect(),
    })
}

/// `[ARROW...]`, one component per object.
fn transformation_of(node: Node<'_, '_>) -> Result<NaturalTransformation, CertError> {
    Ok(NaturalTransformation {
        components: indices(node)?.into_iter().map(ArrowId::from_u32).collect(),
    })
}
