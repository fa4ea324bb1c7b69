//! The sizes of categories of mobility, as `catcheck mob` reports them: objects, generating
//! transitions, arrows, strongly connected components and the skeleton, for each entry of a
//! theory file that is a category of mobility (or for a block model built from its
//! parameters).
//!
//! The report is a typed value; its `serde::Serialize` form is one entry of the JSON of
//! `catcheck mob --json`, [`MobSize::text`] its lines.

use super::scene::mob_of;
use super::theory::{BlockModelEntry, CompositeEntry, SystemEntry};
use super::MobError;
use crate::check::plural;
use crate::core::thin::Preorder;
use crate::theory::{Entry, Theory};
use num_bigint::BigUint;
use serde::Serialize;

/// The sizes of one category of mobility.
#[derive(Debug, Clone, PartialEq, Eq, Serialize)]
pub struct MobSize {
    /// The entry's name (or how it was given).
    pub name: String,
    /// What it is (`transition system (3 states, 2 steps given)`).
    pub what: String,
    /// Its objects.
    pub objects: usize,
    /// Its generating transitions (the edges of the step relation between reachable states).
    pub generating_transitions: usize,
    /// Its arrows (a decimal string).
    pub arrows: String,
    /// Its strongly connected components.
    pub components: usize,
    /// The skeleton's objects (one per component).
    pub skeleton_objects: usize,
    /// The skeleton's arrows (a decimal string).
    pub skeleton_arrows: String,
    /// Further lines (the parts of a composite; not in the JSON).
    #[serde(skip)]
    pub extra: Vec<String>,
}

/// A category of mobility with its sizes.
#[derive(Debug, Clone)]
pub struct MobItem<'a> {
    /// The sizes.
    pub size: MobSize,
    /// The category.
    pub mob: &'a Preorder,
}

fn skeleton_arrows(p: &Preorder) -> BigUint {
    let mut t = BigUint::from(0u32);
    for c in 0..p.n_components() {
        t += p.reachable_components(c).count_ones() as u64;
    }
    t
}

impl MobSize {
    /// The sizes of `p`.
    pub fn of(name: String, what: String, p: &Preorder, extra: Vec<String>) -> MobSize {
        let k = p.n_components();
        MobSize {
            name,
            what,
            objects: p.n_objects(),
            generating_transitions: p.generating_edges().len(),
            arrows: p.n_arrows().to_string(),
            components: k,
            skeleton_objects: k,
            skeleton_arrows: skeleton_arrows(p).to_string(),
            extra,
        }
    }

    /// The lines `catcheck mob` prints (each ending in a newline).
    pub fn text(&self) -> String {
        let k = self.components;
        let mut s = format!("{}: {}\n", self.name, self.what);
        s.push_str(&format!("  objects: {}\n", self.objects));
        s.push_str(&format!(
            "  generating transitions: {}\n",
            self.generating_transitions
        ));
        s.push_str(&format!("  arrows: {}\n", self.arrows));
        s.push_str(&format!("  strongly connected components: {k}\n"));
        s.push_str(&format!(
            "  skeleton: {k} object{}, {} arrow{}\n",
            if k == 1 { "" } else { "s" },
            self.skeleton_arrows,
            if self.skeleton_arrows == "1" { "" } else { "s" }
        ));
        for e in &self.extra {
            s.push_str(&format!("  {e}\n"));
        }
        s
    }
}

/// What an entry is and the lines on its parts, if it is a category of mobility.
fn describe(e: &Entry) -> Option<(String, Vec<String>)> {
    if let Some(t) = e.extension::<SystemEntry>() {
        return Some((
            format!(
                "transition system ({} states, {} steps given)",
                t.system.n_states(),
                t.system.steps().len()
            ),
            vec![],
        ));
    }
    if let Some(c) = e.extension::<CompositeEntry>() {
        let parts = c
            .composite
            .parts
            .iter()
            .map(|p| {
                format!(
                    "part {}: {} objects, {} ({}){}",
                    p.name,
                    p.mob.n_objects(),
                    plural(p.mob.n_components(), "component"),
                    if p.own_dynamics {
                        "own dynamics"
                    } else {
                        "derived from the projection"
                    },
                    match &p.projection {
                        Ok(_) => String::new(),
                        Err(e) => format!("; {e}"),
                    }
                )
            })
            .collect();
        let m = &c.composite.mob;
        return Some((
            format!(
                "composite ({} states, {} reachable)",
                m.n_system_states(),
                m.preorder.n_objects()
            ),
            parts,
        ));
    }
    if let Some(b) = e.extension::<BlockModelEntry>() {
        return Some((b.model.describe(), vec![]));
    }
    mob_of(e).map(|_| ("thin category".to_string(), vec![]))
}

fn item(e: &Entry) -> Option<MobItem<'_>> {
    let p = mob_of(e)?;
    let (what, extra) = describe(e)?;
    Some(MobItem {
        size: MobSize::of(e.name.clone(), what, p, extra),
        mob: p,
    })
}

/// The categories of mobility of `t` (read from `file`): the entry `name`, or every one.
pub fn mob_sizes<'a>(
    t: &'a Theory,
    file: &str,
    name: Option<&str>,
) -> Result<Vec<MobItem<'a>>, MobError> {
    match name {
        Some(n) => {
            let e = t
                .get(n)
                .ok_or_else(|| MobError::input(file, format!("no entry named {n:?}")))?;
            let it = item(e).ok_or_else(|| {
                MobError::input(
                    format!("{file}#{n}"),
                    format!(
                        "a {} entry, not a category of mobility (catcheck mob reads thin, transition_system, composite and block_model entries)",
                        e.kind()
                    ),
                )
            })?;
            Ok(vec![it])
        }
        None => {
            let items: Vec<MobItem<'a>> = t.entries.iter().filter_map(item).collect();
            if items.is_empty() {
                return Err(MobError::input(
                    file,
                    "no category of mobility in the file (thin, transition_system, composite or block_model entries)",
                ));
            }
            Ok(items)
        }
    }
}
