//! The theory reader's JSON: the kernel's one JSON reader ([`crate::core::json`]), with the
//! options of a theory file and the reading hook of one read.
//!
//! The document, its values and its strictness (a duplicate key refused at its first repeat,
//! with its path; the keys of the root object limited to those of the format, refused before
//! their value is read; the layout's size limits) are the kernel's, shared with the certificate
//! verifier. This module maps its errors to [`TheoryError`]s and makes a read's [`ReadLimits`]
//! its hook, the one place where the kernel's reader meets the deadline, the stop flag and the
//! progress observer of the read (all passed in, none a thread-local).

use super::{ErrorKind, ReadLimits, ReadReport, TheoryError};
use crate::core::json::{self, ParseOptions, ReadHook};

pub use crate::core::json::{Array, Doc, Entries, Items, Json, Object, View as JsonRef};

/// The reading hook of one read: the deadline and stop flag of its [`ReadLimits`] stop it, and its
/// read observer hears how far the parsing got, every [`json::HOOK_EVERY`] values parsed.
impl ReadHook for &ReadLimits {
    fn expired(&mut self) -> bool {
        ReadLimits::expired(self)
    }
    fn parsed(&mut self, done: u64, total: u64) {
        self.report(ReadReport::Parsed { done, total });
    }
}

/// Reads `text` into a [`Doc`], without limits. `root_keys`, when given, are the only keys
/// allowed in a root object: another key is refused before its value is read. Errors: malformed
/// JSON ([`ErrorKind::Syntax`], at `line L, column C`), a duplicate key or an unknown root key
/// ([`ErrorKind::Content`], at its path), a document too large for the layout
/// ([`ErrorKind::Io`]). The file is not named (the caller adds it).
pub fn parse(text: &str, root_keys: Option<&[&str]>) -> Result<Doc, TheoryError> {
    parse_with(text, root_keys, &mut &ReadLimits::unlimited())
}

/// [`parse`] on the given hook (a read's [`ReadLimits`]: the deadline passed or the stop flag
/// set is an [`ErrorKind::OutOfTime`] error saying how far it got).
pub fn parse_with(
    text: &str,
    root_keys: Option<&[&str]>,
    hook: &mut dyn ReadHook,
) -> Result<Doc, TheoryError> {
    if text.starts_with(BYTE_ORDER_MARK) {
        return Err(byte_order_mark("line 1, column 1"));
    }
    let opts = ParseOptions {
        root_keys,
        what: "file",
        // Most files are mostly small values: about one word per three bytes.
        bytes_per_word: 3,
    };
    Doc::parse(text, &opts, hook).map_err(|e| {
        let kind = match e.kind {
            json::ErrorKind::Syntax => ErrorKind::Syntax,
            json::ErrorKind::Content => ErrorKind::Content,
            json::ErrorKind::TooLarge => ErrorKind::Io,
            json::ErrorKind::Stopped => ErrorKind::OutOfTime,
        };
        TheoryError::of(kind, "", &e.at, e.message)
    })
}

/// The UTF-8 byte-order mark (bytes EF BB BF), which some editors put at the start of a file.
pub const BYTE_ORDER_MARK: char = '\u{feff}';

/// The error of a text that starts with a byte-order mark, at `location`: named, since the JSON
/// reader alone would say only "expected value" at the first column.
pub fn byte_order_mark(location: &str) -> TheoryError {
    TheoryError::of(
        ErrorKind::Syntax,
        "",
        location,
        "the text starts with a UTF-8 byte-order mark (bytes EF BB BF), which JSON does not \
         allow; save the file without it"
            .to_string(),
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_kernel_reader_errors_become_theory_errors_of_their_kind() {
        let e = parse(r#"{"x": [{"A": 1, "A": 2}]}"#, None).unwrap_err();
        assert_eq!(
            (e.location.as_str(), e.kind),
            ("x[0].A", ErrorKind::Content)
        );
        assert!(e.message.contains("duplicate key \"A\""), "{e}");
        let e = parse(r#"{"entries": [], "bogus": [0, 0, "#, Some(&["entries"])).unwrap_err();
        assert_eq!((e.location.as_str(), e.kind), ("bogus", ErrorKind::Content));
        assert!(e.message.starts_with("unknown key \"bogus\""), "{e}");
        let e = parse("[1, 2", None).unwrap_err();
        assert_eq!(
            (e.location.as_str(), e.kind),
            ("line 1, column 5", ErrorKind::Syntax)
        );
        let e = parse("\u{feff}{}", None).unwrap_err();
        assert_eq!(
            (e.location.as_str(), e.kind),
            ("line 1, column 1", ErrorKind::Syntax)
        );
        assert!(e.message.contains("byte-order mark"), "{e}");
        let stop = &mut StopNow;
        let e = parse_with(&format!("[{}0]", "0,".repeat(2000)), None, stop).unwrap_err();
        assert_eq!((e.location.as_str(), e.kind), ("", ErrorKind::OutOfTime));
        assert!(e.message.starts_with("parsed about "), "{e}");
    }

    struct StopNow;

    impl ReadHook for StopNow {
        fn expired(&mut self) -> bool {
            true
        }
        fn parsed(&mut self, _: u64, _: u64) {}
    }
}
