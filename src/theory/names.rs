//! A name → index map of the reader that keeps each name once: the names in one buffer
//! ([`Names`]) and a hash table of indices into it (4 bytes a slot), rather than a `String` per
//! name in a list and again as a key of a `HashMap<String, usize>` (about 150 bytes a name in
//! all, which made a file of a million short names take 37 times its size).

use crate::core::explicit::Names;
use hashbrown::{DefaultHashBuilder, HashMap, HashTable};
use std::hash::BuildHasher;

/// Unique names in order, and the index of each ([`NameIndex::get`]): about the names' bytes
/// plus 9 to 13 bytes a name.
#[derive(Debug, Clone, Default)]
pub struct NameIndex {
    names: Names,
    table: HashTable<u32>,
    hasher: DefaultHashBuilder,
}

/// Why [`NameIndex::insert`] refused a name.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum InsertError {
    /// The name is there already, with this index.
    Duplicate(usize),
    /// The names would pass 4 GiB, or their number 2^32.
    Full,
}

impl NameIndex {
    /// No names.
    pub fn new() -> NameIndex {
        NameIndex::default()
    }

    /// Room for `n` names without rehashing.
    pub fn with_capacity(n: usize) -> NameIndex {
        NameIndex {
            table: HashTable::with_capacity(n),
            ..NameIndex::default()
        }
    }

    /// Appends `name` with the next index (returned), unless it is there already.
    pub fn insert(&mut self, name: &str) -> Result<usize, InsertError> {
        let hash = self.hasher.hash_one(name);
        let names = &self.names;
        if let Some(&i) = self.table.find(hash, |&i| &names[i as usize] == name) {
            return Err(InsertError::Duplicate(i as usize));
        }
        let i = self.names.len();
        let Ok(i32) = u32::try_from(i) else {
            return Err(InsertError::Full);
        };
        if !self.names.push(name) {
            return Err(InsertError::Full);
        }
        let (names, hasher) = (&self.names, &self.hasher);
        self.table
            .insert_unique(hash, i32, |&j| hasher.hash_one(&names[j as usize]));
        Ok(i)
    }

    /// Room for `names` more names of `bytes` bytes in all, allocated once (the table too).
    pub fn reserve_exact(&mut self, names: usize, bytes: usize) {
        self.names.reserve_exact(names, bytes);
        let hasher = &self.hasher;
        let all = &self.names;
        self.table
            .reserve(names, |&j| hasher.hash_one(&all[j as usize]));
    }

    /// Room for `names` more names of `bytes` bytes in all in the buffer alone, for names
    /// appended with [`NameIndex::push_unlooked`].
    pub fn reserve_names_exact(&mut self, names: usize, bytes: usize) {
        self.names.reserve_exact(names, bytes);
    }

    /// Appends `name` with the next index without entering it in the table, for names that
    /// are never looked up (the implicit identities of a category with no composites given):
    /// [`NameIndex::get`] does not find it. `false` as [`NameIndex::push`] says.
    pub fn push_unlooked(&mut self, name: &str) -> bool {
        u32::try_from(self.names.len()).is_ok() && self.names.push(name)
    }

    /// Appends `name` with the next index even if it is there already (lookups then find its
    /// first index); `false` (nothing appended) when the names would pass 4 GiB or 2^32.
    pub fn push(&mut self, name: &str) -> bool {
        match self.insert(name) {
            Ok(_) => true,
            Err(InsertError::Full) => false,
            Err(InsertError::Duplicate(_)) => {
                u32::try_from(self.names.len()).is_ok() && self.names.push(name)
            }
        }
    }

    /// The index of `name`, if it is there.
    pub fn get(&self, name: &str) -> Option<usize> {
        let hash = self.hasher.hash_one(name);
        self.table
            .find(hash, |&i| &self.names[i as usize] == name)
            .map(|&i| i as usize)
    }

    /// Whether `name` is there.
    pub fn contains(&self, name: &str) -> bool {
        self.get(name).is_some()
    }

    /// The number of names.
    pub fn len(&self) -> usize {
        self.names.len()
    }

    /// Whether there is none.
    pub fn is_empty(&self) -> bool {
        self.names.is_empty()
    }

    /// The names, in index order.
    pub fn names(&self) -> &Names {
        &self.names
    }

    /// The names, dropping the index (spare capacity released).
    pub fn into_names(self) -> Names {
        let mut n = self.names;
        n.shrink_to_fit();
        n
    }
}

/// A map from names to indices that [`super::lookup`] resolves names in.
pub trait NameLookup {
    /// The index of `name`.
    fn index_of(&self, name: &str) -> Option<usize>;
}

impl NameLookup for NameIndex {
    fn index_of(&self, name: &str) -> Option<usize> {
        self.get(name)
    }
}

impl NameLookup for HashMap<String, usize> {
    fn index_of(&self, name: &str) -> Option<usize> {
        self.get(name).copied()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_keep_their_order_and_duplicates_are_refused() {
        let mut ix = NameIndex::new();
        for (k, s) in ["a", "b", "", "ab"].iter().enumerate() {
            assert_eq!(ix.insert(s), Ok(k));
        }
        assert_eq!(ix.insert("b"), Err(InsertError::Duplicate(1)));
        assert_eq!(ix.insert(""), Err(InsertError::Duplicate(2)));
        assert_eq!(ix.get("ab"), Some(3));
        assert_eq!(ix.get("ba"), None);
        assert_eq!(ix.len(), 4);
        assert!(ix.push("a"));
        assert_eq!(ix.get("a"), Some(0));
        assert_eq!(ix.len(), 5);
        let n = ix.into_names();
        assert_eq!(n.iter().collect::<Vec<_>>(), ["a", "b", "", "ab", "a"]);
    }

    #[test]
    fn many_names_survive_rehashing() {
        let mut ix = NameIndex::new();
        for i in 0..10_000 {
            assert_eq!(ix.insert(&format!("o{i}")), Ok(i));
        }
        for i in 0..10_000 {
            assert_eq!(ix.get(&format!("o{i}")), Some(i));
        }
        assert_eq!(ix.get("o10000"), None);
    }
}
