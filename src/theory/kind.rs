//! The kinds of entries a reader knows: the four built in (`category`, `thin`, `functor`,
//! `natural`) and any registered by a layer above the reader.
//!
//! Design decisions:
//! - The basic reader knows nothing of what is built on it. A layer that adds kinds (the
//!   categories of mobility of `crate::mob`) implements [`EntryKind`] for each and passes them,
//!   in a [`Kinds`] value, to [`super::parse_str`] / [`super::load_file`]; its entries are kept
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
pub const BUILT_IN: [&str; 4] = ["category", "thin", "functor", "natural"];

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

    /// These kinds and `kind` (replacing an added kind of the same name; a built-in name is
    /// never replaced, see the module documentation).
    pub fn with(mut self, kind: impl EntryKind + 'static) -> Kinds {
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
