//! Small `u32` identifiers for objects and arrows.
//!
//! Ids are 0-based inside catcheck; names appear only at the edges (theory files and output).
//! The largest id is [`MAX_ID`]: `u32::MAX` is reserved as the "no arrow" sentinel of the
//! composition table, so a category can have at most `u32::MAX` objects and arrows.

use std::fmt;

/// The largest id an object or arrow can have (`u32::MAX - 1`).
pub const MAX_ID: u32 = u32::MAX - 1;

macro_rules! id_type {
    ($(#[$doc:meta])* $name:ident, $prefix:literal) => {
        $(#[$doc])*
        #[derive(Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash, Default)]
        pub struct $name(u32);

        impl $name {
            /// The id with index `i`, or `None` when `i` exceeds [`MAX_ID`].
            pub fn new(i: usize) -> Option<Self> {
                u32::try_from(i).ok().filter(|&v| v <= MAX_ID).map($name)
            }
            /// The id with index `i`; callers guarantee `i <= MAX_ID` (checked in debug builds).
            #[inline]
            pub fn from_u32(i: u32) -> Self {
                debug_assert!(i <= MAX_ID);
                $name(i)
            }
            /// The 0-based index of this id.
            #[inline]
            pub fn index(self) -> usize {
                self.0 as usize
            }
            /// The raw `u32` value.
            #[inline]
            pub fn raw(self) -> u32 {
                self.0
            }
        }

        impl fmt::Debug for $name {
            fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
                write!(f, concat!($prefix, "{}"), self.0)
            }
        }
    };
}

id_type!(
    /// An object of a finite category.
    ObjId,
    "o"
);
id_type!(
    /// An arrow of an explicit finite category.
    ArrowId,
    "a"
);

/// Iterates `ObjId(0)..ObjId(n)`.
pub fn objects(n: usize) -> impl Iterator<Item = ObjId> + Clone {
    (0..n as u32).map(ObjId)
}

/// Iterates `ArrowId(0)..ArrowId(m)`.
pub fn arrows(m: usize) -> impl Iterator<Item = ArrowId> + Clone {
    (0..m as u32).map(ArrowId)
}
