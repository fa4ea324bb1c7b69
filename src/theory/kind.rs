//! The kinds of entries a reader knows: the four built in (`category`, `thin`, `functor`,
//! `natural`) and any registered by a layer above the reader.
//!
//! Design decisions:
//! - The basic reader knows nothing of what is built on it. A layer that adds kinds (the
//!   categories of mobility of `crate::mob`) implements [`EntryKind`] for each and passes them,
//!   in a [`Kinds`] value, to [`super::parse_str_within`] / [`super::load_file_within`]; its entries are kept
//!   as [`Extension`] values, which say what they denote (a thin category or nothing), how
//!   `catcheck check` summarises them, and what is wrong with them.
//! - Limits that an added kind needs (the number of states it may build) are fields of that
//!   kind's value: they travel with the [`Kinds`] of one call, never in a global.
//! - A built-in kind cannot be replaced: the built-in names are looked up first.

use super::json::Node;
use super::{Body, Entry, TheoryError};
use crate::core::CategoryRef;
use std::any::Any;
use std::fmt;
use std::sync::Arc;

/// The names of the built-in kinds, in the order error messages list them.
pub(crate) const BUILT_IN: [&str; 4] = ["category", "thin", "functor", "natural"];

/// A kind of entry added to the reader.
pub trait EntryKind: fmt::Debug + Send + Sync {
    /// The value of `"kind"` that selects it.
    fn name(&self) -> &'static str;

    /// Reads an entry of this kind; `entries` are the entries before it (which it may name).
    /// Every error names the JSON path (see [`Node::fail`]).
    fn parse(&self, node: Node<'_>, entries: &[Entry]) -> Result<Body, TheoryError>;
}

/// Something `catcheck check` reports about an added entry (a counterexample).
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Problem {
    /// A stable machine-readable kind (`projection_not_a_functor`).
    pub kind: &'static str,
    /// What is wrong, in words.
    pub message: String,
}

/// The body of an entry of an added kind.
pub trait Extension: fmt::Debug + Send + Sync + Any {
    /// The entry's kind as written in the file.
    fn kind(&self) -> &'static str;

    /// The category it denotes, if it denotes one.
    fn view(&self) -> Option<CategoryRef<'_>>;

    /// For `catcheck check`: a one-line summary (sizes).
    fn summary(&self) -> String;

    /// For `catcheck check`: what is wrong with it (empty when nothing is).
    fn problems(&self) -> Vec<Problem> {
        Vec::new()
    }
}

impl dyn Extension {
    /// This body as its concrete type, if it is one.
    pub fn downcast<T: Extension>(&self) -> Option<&T> {
        (self as &dyn Any).downcast_ref::<T>()
    }
}

/// The kinds a reader reads: the built-in ones and the added ones.
#[derive(Debug, Clone, Default)]
pub struct Kinds {
    added: Vec<Arc<dyn EntryKind>>,
}

impl Kinds {
    /// The built-in kinds alone.
    pub fn basic() -> Kinds {
        Kinds::default()
    }

    /// These kinds and `kind` (replacing an added kind of the same name). A kind with a
    /// built-in name is not added: the built-in kinds are never replaced.
    pub fn with(mut self, kind: impl EntryKind + 'static) -> Kinds {
        if BUILT_IN.contains(&kind.name()) {
            return self;
        }
        self.added.retain(|k| k.name() != kind.name());
        self.added.push(Arc::new(kind));
        self
    }

    /// The added kind called `name`.
    pub fn get(&self, name: &str) -> Option<&dyn EntryKind> {
        self.added
            .iter()
            .find(|k| k.name() == name)
            .map(|k| k.as_ref())
    }

    /// Every kind's name: the built-in ones first, then the added ones in order.
    pub fn names(&self) -> Vec<&'static str> {
        BUILT_IN
            .iter()
            .copied()
            .chain(self.added.iter().map(|k| k.name()))
            .collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::budget::Budget;
    use crate::check::check_theory;
    use crate::core::axioms::AssocMethod;

    /// A kind of the tests: `{"kind": "note", "name": ..., "text": ...}`, denoting nothing.
    #[derive(Debug)]
    struct NoteKind;

    #[derive(Debug)]
    struct Note(String);

    impl EntryKind for NoteKind {
        fn name(&self) -> &'static str {
            "note"
        }
        fn parse(&self, node: Node<'_>, _: &[Entry]) -> Result<Body, TheoryError> {
            node.only_keys(&["kind", "name", "text"])?;
            let t = super::super::json::require(node, "text", |n| Ok(n.str()?.to_string()))?;
            Ok(Body::Extension(Arc::new(Note(t))))
        }
    }

    impl Extension for Note {
        fn kind(&self) -> &'static str {
            "note"
        }
        fn view(&self) -> Option<CategoryRef<'_>> {
            None
        }
        fn summary(&self) -> String {
            format!("note: {}", self.0)
        }
        fn problems(&self) -> Vec<Problem> {
            if self.0.is_empty() {
                vec![Problem {
                    kind: "empty_note",
                    message: "the note is empty".into(),
                }]
            } else {
                Vec::new()
            }
        }
    }

    const TEXT: &str = r#"{"entries": [{"kind": "note", "name": "a", "text": "hi"},
                                       {"kind": "note", "name": "b", "text": ""}]}"#;

    #[test]
    fn an_added_kind_is_read_summarised_and_checked_by_itself() {
        let e =
            super::super::parse_str_within(TEXT, "t.json", &Kinds::basic(), &Budget::unlimited())
                .unwrap_err();
        assert!(
            e.to_string().contains(
                "entries[0].kind: unknown kind \"note\" (known: category, thin, functor, natural)"
            ),
            "{e}"
        );
        let kinds = Kinds::basic().with(NoteKind);
        assert_eq!(
            kinds.names(),
            vec!["category", "thin", "functor", "natural", "note"]
        );
        let t =
            super::super::parse_str_within(TEXT, "t.json", &kinds, &Budget::unlimited()).unwrap();
        assert_eq!(t.entries[0].kind(), "note");
        assert!(!t.entries[0].is_category());
        assert_eq!(t.entries[0].extension::<Note>().unwrap().0, "hi");
        let v = check_theory(&t, AssocMethod::Generators, 3);
        assert!(v[0].valid && v[0].summary == "note: hi");
        assert!(!v[1].valid && v[1].errors[0].kind == "empty_note");
    }

    #[test]
    fn a_built_in_kind_is_never_replaced() {
        #[derive(Debug)]
        struct Fake;
        impl EntryKind for Fake {
            fn name(&self) -> &'static str {
                "category"
            }
            fn parse(&self, node: Node<'_>, _: &[Entry]) -> Result<Body, TheoryError> {
                Err(node.fail("fake").into())
            }
        }
        let kinds = Kinds::basic().with(Fake);
        assert_eq!(kinds.names(), BUILT_IN.to_vec());
        let text =
            r#"{"entries": [{"kind": "category", "name": "C", "objects": ["x"], "arrows": []}]}"#;
        assert!(
            super::super::parse_str_within(text, "t.json", &kinds, &Budget::unlimited()).is_ok()
        );
    }
}
