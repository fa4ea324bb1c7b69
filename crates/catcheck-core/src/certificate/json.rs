//! Reading the untrusted JSON of a certificate: the kernel's one JSON reader
//! ([`crate::json`]) with the verifier's options and stop hook, and its walker's refusals as
//! [`Malformed`](super::Malformed) errors (the path, what was expected and what was found).

use super::{CertError, Malformed};
pub(crate) use crate::json::describe;
use crate::json::walk::WalkError;
use crate::json::{Doc, ParseOptions, ReadHook};

/// A node of a certificate: the kernel's one walker ([`crate::json::walk::Node`]), with no context.
pub(crate) type Node<'v, 'p> = crate::json::walk::Node<'v, 'p>;

/// The one place where the walker's refusals become the verifier's errors.
impl From<WalkError> for CertError {
    fn from(e: WalkError) -> Self {
        CertError::Malformed(Malformed {
            at: e.at,
            message: e.message,
        })
    }
}

/// The largest certificate the verifier reads (bytes of text).
pub const MAX_CERTIFICATE_BYTES: usize = 1 << 30;

/// How the verifier reads a certificate's text.
const OPTIONS: ParseOptions<'static> = ParseOptions {
    root_keys: None,
    what: "certificate",
    // Most certificates are mostly small values: about one word per four bytes.
    bytes_per_word: 4,
};

/// Parses the text of a certificate: JSON, at most [`MAX_CERTIFICATE_BYTES`] long, with no key
/// given twice in one object (the error names the key and its path), into a compact
/// [`Doc`] (about the text's size in memory, see [`crate::json`]).
pub(crate) fn parse_strict(text: &str) -> Result<Doc, CertError> {
    // A predicate that never says stop never stops the reading.
    parse_strict_until(text, &|| false).unwrap_or_else(|_| {
        Err(CertError::Malformed(Malformed {
            at: "(root)".into(),
            message: "internal error: stopped without a stop predicate".into(),
        }))
    })
}

/// The verifier's hook: asks `stop` every 64th time it is asked, every 65,536 values.
struct Every64<'s> {
    stop: &'s dyn Fn() -> bool,
    asked: u64,
}

impl ReadHook for Every64<'_> {
    fn expired(&mut self) -> bool {
        self.asked += 1;
        self.asked.is_multiple_of(64) && (self.stop)()
    }
    fn parsed(&mut self, _done: u64, _total: u64) {}
}

/// [`parse_strict`] that asks `stop` every 65,536 values read; `Err` with the number of values
/// read when it says stop.
pub(crate) fn parse_strict_until(
    text: &str,
    stop: &dyn Fn() -> bool,
) -> Result<Result<Doc, CertError>, u64> {
    if text.len() > MAX_CERTIFICATE_BYTES {
        return Ok(Err(CertError::Malformed(Malformed {
            at: "(root)".into(),
            message: format!(
                "{} bytes of text, above the limit of {MAX_CERTIFICATE_BYTES}",
                text.len()
            ),
        })));
    }
    let mut hook = Every64 { stop, asked: 0 };
    match Doc::parse(text, &OPTIONS, &mut hook) {
        Ok(d) => Ok(Ok(d)),
        Err(e) if e.kind == crate::json::ErrorKind::Stopped => Err(e.values),
        Err(e) => Ok(Err(CertError::Malformed(Malformed {
            at: e.at,
            message: e.message,
        }))),
    }
}
