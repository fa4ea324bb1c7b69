//! Reading the theory-file kinds of categories of mobility (docs/theory-format.md):
//! `transition_system`, `composite`, `block_model` and `coarse_grain`.
//!
//! Each reader checks everything against the file before anything is built: states named in
//! steps exist, projections have one label per composite state, sizes are within
//! the state limit of the reading budget ([`crate::budget::Budget::states_limit`]), a coarse-graining joins two block models of the same `N` and `B`
//! at scales `S` and `S + 1`. Every error names the JSON path. The categories are built while
//! reading, so that every command can take them as thin categories.
//!
//! The four kinds are registered with the basic reader by [`kinds`]; each reads the state limit
//! of the budget of the call it is read in (no limit is global).

use super::block::BlockModel;
use super::coarse::{check as check_coarse, check_pair, coarse_map};
use super::composite::{Composite, PartSpec};
use super::system::{Mob, TransitionSystem};
use crate::core::json::walk::Path as JsonPath;
use crate::core::{CategoryRef, Preorder};
use crate::theory::json::{each, require, tuple, with_key, Node};
use crate::theory::tape::JsonRef;
use crate::theory::{
    Body, Entry, EntryKind, Extension, FunctorEntry, FunctorMap, Kinds, Problem, TheoryError,
};
use hashbrown::HashMap;
use std::sync::Arc;

/// The basic kinds and the four kinds of this module (their state limit is the reading
/// budget's, [`crate::budget::Budget::states_limit`]).
pub fn kinds() -> Kinds {
    [
        Which::TransitionSystem,
        Which::Composite,
        Which::BlockModel,
        Which::CoarseGrain,
    ]
    .into_iter()
    .fold(Kinds::basic(), |k, which| k.with(MobKind { which }))
}

/// The kinds of this module.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[non_exhaustive]
pub enum Which {
    /// `transition_system`.
    TransitionSystem,
    /// `composite`.
    Composite,
    /// `block_model`.
    BlockModel,
    /// `coarse_grain` (read as a functor entry between two block models).
    CoarseGrain,
}

/// One kind of this module.
#[derive(Debug, Clone, Copy)]
pub struct MobKind {
    /// Which kind.
    pub which: Which,
}

impl EntryKind for MobKind {
    fn name(&self) -> &'static str {
        match self.which {
            Which::TransitionSystem => "transition_system",
            Which::Composite => "composite",
            Which::BlockModel => "block_model",
            Which::CoarseGrain => "coarse_grain",
        }
    }

    fn parse(&self, node: Node<'_>, entries: &[Entry]) -> Result<Body, TheoryError> {
        let o = node.context.budget().states_limit();
        Ok(match self.which {
            Which::TransitionSystem => Body::Extension(Arc::new(parse_transition_system(node, o)?)),
            Which::Composite => Body::Extension(Arc::new(parse_composite(node, entries, o)?)),
            Which::BlockModel => Body::Extension(Arc::new(parse_block_model(node, o)?)),
            Which::CoarseGrain => Body::Functor(parse_coarse_grain(node, entries, o)?),
        })
    }
}

/// `Mob with 3 objects, 2 generating transitions, 2 strongly connected components`.
fn size(p: &Preorder) -> String {
    format!(
        "Mob with {} objects, {} generating transitions, {} strongly connected components",
        p.n_objects(),
        p.generating_edges().len(),
        p.n_components()
    )
}

impl Extension for SystemEntry {
    fn kind(&self) -> &'static str {
        "transition_system"
    }
    fn view(&self) -> Option<CategoryRef<'_>> {
        Some(CategoryRef::Thin(&self.mob.preorder))
    }
    fn summary(&self) -> String {
        format!("transition system: {}", size(&self.mob.preorder))
    }
}

impl Extension for CompositeEntry {
    fn kind(&self) -> &'static str {
        "composite"
    }
    fn view(&self) -> Option<CategoryRef<'_>> {
        Some(CategoryRef::Thin(&self.composite.mob.preorder))
    }
    fn summary(&self) -> String {
        format!(
            "composite: {}; parts {}",
            size(&self.composite.mob.preorder),
            self.composite
                .parts
                .iter()
                .map(|p| p.name.as_str())
                .collect::<Vec<_>>()
                .join(", ")
        )
    }
    /// A part with dynamics of its own whose projection is not a functor.
    fn problems(&self) -> Vec<Problem> {
        self.composite
            .parts
            .iter()
            .filter_map(|p| p.projection.as_ref().err())
            .map(|m| Problem {
                kind: "projection_not_a_functor",
                message: m.to_string(),
            })
            .collect()
    }
}

impl Extension for BlockModelEntry {
    fn kind(&self) -> &'static str {
        "block_model"
    }
    fn view(&self) -> Option<CategoryRef<'_>> {
        Some(CategoryRef::Thin(&self.mob.preorder))
    }
    fn summary(&self) -> String {
        format!("{}: {}", self.model.describe(), size(&self.mob.preorder))
    }
}

/// A `transition_system` entry.
#[derive(Debug, Clone)]
pub struct SystemEntry {
    /// The system as given.
    pub system: TransitionSystem,
    /// Its `Mob` from the initial state.
    pub mob: Mob,
}

/// A `composite` entry.
#[derive(Debug, Clone)]
pub struct CompositeEntry {
    /// The composite with its parts.
    pub composite: Composite,
    /// The transition system entry it was built from, if named.
    pub system: Option<String>,
}

/// A `block_model` entry.
#[derive(Debug, Clone)]
pub struct BlockModelEntry {
    /// The model.
    pub model: BlockModel,
    /// The initial arrangement.
    pub initial: Vec<u64>,
    /// Its `Mob`.
    pub mob: Mob,
}

struct States {
    n: usize,
    names: Vec<String>,
    index: HashMap<String, usize>,
    named: bool,
}

/// Whether the reading budget's state limit was set by the command (its `--max-states`): only
/// then do the messages say to raise it with that flag, which the other commands do not have.
fn limit_settable(n: Node<'_>) -> bool {
    n.context.budget().max_states.is_some()
}

/// `e`, its message worded for the command that reads ([`limit_settable`]).
fn worded(n: Node<'_>, e: super::BlockError) -> super::BlockError {
    match e {
        super::BlockError::TooLarge {
            model,
            states,
            moves,
            limit,
            count_command,
            settable: _,
        } => super::BlockError::TooLarge {
            model,
            states,
            moves,
            limit,
            count_command,
            settable: limit_settable(n),
        },
        e => e,
    }
}

fn too_many(n: Node<'_>, count: usize, max_states: usize) -> Result<(), TheoryError> {
    if count > max_states {
        let hint = if limit_settable(n) {
            "(raise it with --max-states)"
        } else {
            "(this command's fixed limit; `catcheck mob` and `catcheck robot` can raise it)"
        };
        return Err(n
            .fail(format!(
                "{count} states, above the limit of {max_states} {hint}"
            ))
            .into());
    }
    Ok(())
}

fn parse_states(node: Node<'_>, max_states: usize) -> Result<States, TheoryError> {
    let obj = node.object()?;
    match (obj.contains_key("states"), obj.contains_key("n_states")) {
        (true, true) => Err(node
            .fail("give \"states\" or \"n_states\", not both")
            .into()),
        (false, false) => Err(node
            .fail("missing key \"states\" (a list of names) or \"n_states\" (a count)")
            .into()),
        (true, false) => {
            let (names, index) = require(node, "states", |n| {
                too_many(n, n.array()?.len(), max_states)?;
                crate::theory::parse_names(n, "state")
            })?;
            Ok(States {
                n: names.len(),
                names,
                index,
                named: true,
            })
        }
        (false, true) => {
            let n = require(node, "n_states", |n| {
                let k = n.usize()?;
                too_many(n, k, max_states)?;
                if k == 0 {
                    return Err(n
                        .fail("a transition system needs at least one state (the initial one)")
                        .into());
                }
                Ok(k)
            })?;
            Ok(States {
                n,
                names: (0..n).map(|i| i.to_string()).collect(),
                index: HashMap::new(),
                named: false,
            })
        }
    }
}

fn state_ref(n: Node<'_>, st: &States) -> Result<usize, TheoryError> {
    match n.value.view() {
        JsonRef::String(s) if st.named => st
            .index
            .get(s)
            .copied()
            .ok_or_else(|| n.fail(format!("unknown state {s:?}")).into()),
        JsonRef::String(s) => Err(n.fail(format!(
            "unknown state {s:?}: the states are given by \"n_states\", so name them by index 0..{}",
            st.n.saturating_sub(1)
        )).into()),
        JsonRef::Number(_) => {
            let i = n.usize()?;
            if i >= st.n {
                Err(n.fail(format!(
                    "state index {i} out of range (there are {} states)",
                    st.n
                )).into())
            } else {
                Ok(i)
            }
        }
        _ => Err(n.expected("a state (name or index)").into()),
    }
}

fn parse_inline_system(node: Node<'_>, max_states: usize) -> Result<TransitionSystem, TheoryError> {
    let st = parse_states(node, max_states)?;
    let initial = require(node, "initial", |n| state_ref(n, &st))?;
    let mut steps = Vec::new();
    require(node, "steps", |list| {
        each(list, |_, e| {
            let [a, b] = tuple(e, "a pair [from, to]", |n| state_ref(n, &st))?;
            steps.push((a, b));
            Ok(())
        })
    })?;
    TransitionSystem::new(st.n, initial, steps, Some(st.names))
        .map_err(|e| node.fail(e.to_string()).into())
}

/// Reads a `transition_system` entry.
pub(crate) fn parse_transition_system(
    node: Node<'_>,
    max_states: usize,
) -> Result<SystemEntry, TheoryError> {
    node.only_keys(&[
        "kind",
        "name",
        "description",
        "states",
        "n_states",
        "initial",
        "steps",
    ])?;
    let system = parse_inline_system(node, max_states)?;
    let mob = system.mob().map_err(|e| node.fail(e.to_string()))?;
    Ok(SystemEntry { system, mob })
}

/// A projection label: a string, or a non-negative integer written as its decimal digits.
/// All the labels of one projection are of one form (`first`: the form of the first label,
/// `true` for a string), so that `1` and `"1"` never name the same state unnoticed.
fn label(n: Node<'_>, first: &mut Option<bool>) -> Result<String, TheoryError> {
    let (s, is_string) = match n.value.view() {
        JsonRef::String(s) => (s.to_string(), true),
        JsonRef::Number(_) => (n.usize()?.to_string(), false),
        _ => {
            return Err(n
                .expected("a label (a string or a non-negative integer)")
                .into())
        }
    };
    match *first {
        None => *first = Some(is_string),
        Some(f) if f != is_string => {
            let shown = if is_string {
                format!("{s:?}")
            } else {
                s.clone()
            };
            let (this, that) = if is_string {
                ("a string", "integers")
            } else {
                ("an integer", "strings")
            };
            return Err(n.fail(format!(
                "label {shown} is {this}, but the labels before it are {that}: write all the labels of a projection as strings or all as integers (1 and \"1\" would name the same state)"
            )).into());
        }
        Some(_) => {}
    }
    Ok(s)
}

/// Reads a `composite` entry.
pub(crate) fn parse_composite(
    node: Node<'_>,
    entries: &[Entry],
    max_states: usize,
) -> Result<CompositeEntry, TheoryError> {
    node.only_keys(&[
        "kind",
        "name",
        "description",
        "states",
        "n_states",
        "initial",
        "steps",
        "system",
        "parts",
    ])?;
    let obj = node.object()?;
    let (system, sys_name) = if obj.contains_key("system") {
        for k in ["states", "n_states", "initial", "steps"] {
            if obj.contains_key(k) {
                return Err(node.fail(format!(
                    "give the composite's dynamics inline or as \"system\", not both (found \"system\" and {k:?})"
                )).into());
            }
        }
        let (name, e) = system_ref(node, "system", entries)?;
        (e.system.clone(), Some(name))
    } else {
        (parse_inline_system(node, max_states)?, None)
    };
    let mob = system.mob().map_err(|e| node.fail(e.to_string()))?;
    let n = system.n_states();
    let mut specs = Vec::new();
    require(node, "parts", |parts| {
        let m = parts.object()?;
        if m.is_empty() {
            return Err(parts
                .fail("a composite needs at least one part (robot, target, ...)")
                .into());
        }
        for (pname, pv) in m.iter() {
            let part = parts.key(pv, pname);
            part.only_keys(&["projection", "system"])?;
            let labels = require(part, "projection", |proj| {
                let v = proj.array()?;
                if v.len() != n {
                    return Err(proj
                        .fail(format!(
                        "expected {n} labels (one per composite state, in state order), found {}",
                        v.len()
                    ))
                        .into());
                }
                let mut out = Vec::with_capacity(n);
                let mut first = None;
                each(proj, |_, l| {
                    out.push(label(l, &mut first)?);
                    Ok(())
                })?;
                Ok(out)
            })?;
            let own = part.object()?.contains_key("system");
            if own {
                let (sname, e) = system_ref(part, "system", entries)?;
                let names: HashMap<String, usize> = (0..e.system.n_states())
                    .map(|i| (e.system.state_name(i), i))
                    .collect();
                let states = require(part, "projection", |proj| {
                    let mut out = Vec::with_capacity(n);
                    each(proj, |i, l| {
                        let s = &labels[i];
                        let k = names.get(s).copied().ok_or_else(|| {
                            l.fail(format!(
                                "unknown state {s:?} of the part's system {sname:?}"
                            ))
                        })?;
                        out.push(k);
                        Ok(())
                    })?;
                    Ok(out)
                })?;
                specs.push(PartSpec::Own {
                    name: pname.to_string(),
                    states,
                    labels,
                    system: Box::new(e.mob.clone()),
                    system_name: sname,
                });
            } else {
                specs.push(PartSpec::Derived {
                    name: pname.to_string(),
                    labels,
                });
            }
        }
        Ok(())
    })?;
    let composite = Composite::new(mob, specs).map_err(|e| node.fail(e.to_string()))?;
    Ok(CompositeEntry {
        composite,
        system: sys_name,
    })
}

fn system_ref<'e>(
    node: Node<'_>,
    key: &str,
    entries: &'e [Entry],
) -> Result<(String, &'e SystemEntry), TheoryError> {
    require(node, key, |n| {
        let s = n.str()?;
        entry_of(n, s, entries, "transition system", "transition_system")
    })
}

/// The entry called `s` as a `T` (`what`/`kind` name it in errors).
fn entry_of<'e, T: Extension>(
    n: Node<'_>,
    s: &str,
    entries: &'e [Entry],
    what: &str,
    kind: &str,
) -> Result<(String, &'e T), TheoryError> {
    match entries.iter().find(|e| e.name == s) {
        Some(e) => match e.extension::<T>() {
            Some(t) => Ok((s.to_string(), t)),
            None => Err(n.fail(format!("{s:?} is not a {kind} entry")).into()),
        },
        None => Err(n
            .fail(format!(
                "unknown {what} {s:?} (entries must come before the entries that use them)"
            ))
            .into()),
    }
}

fn u64_key(node: Node<'_>, key: &str) -> Result<Option<u64>, TheoryError> {
    with_key(node, key, |v| {
        v.map(|v| {
            v.value
                .as_u64()
                .ok_or_else(|| v.expected("a non-negative integer").into())
        })
        .transpose()
    })
}

/// Reads a `block_model` entry and builds its `Mob` (refused above the reading budget's state limit).
pub(crate) fn parse_block_model(
    node: Node<'_>,
    max_states: usize,
) -> Result<BlockModelEntry, TheoryError> {
    node.only_keys(&[
        "kind",
        "name",
        "description",
        "n",
        "scale",
        "blocks",
        "initial",
    ])?;
    let n = u64_key(node, "n")?.ok_or_else(|| node.fail("missing key \"n\""))?;
    let scale = u64_key(node, "scale")?.ok_or_else(|| node.fail("missing key \"scale\""))?;
    let blocks = u64_key(node, "blocks")?;
    let model = BlockModel::new(n, scale, blocks).map_err(|e| {
        let key = match e {
            super::BlockError::BadN(_) => "n",
            super::BlockError::BadScale { .. } => "scale",
            _ => "blocks",
        };
        TheoryError::at(&JsonPath::Key(&node.path, key).to_string(), e.to_string())
    })?;
    let initial = with_key(node, "initial", |v| {
        let Some(v) = v else { return Ok(None) };
        let mut out = Vec::new();
        each(v, |_, c| {
            out.push(
                c.value
                    .as_u64()
                    .ok_or_else(|| c.expected("a block count"))?,
            );
            Ok(())
        })?;
        model
            .check_initial(&out)
            .map_err(|e| v.fail(e.to_string()))?;
        Ok(Some(out))
    })?;
    // On the reading clock: a block model of a million arrangements takes seconds to build.
    let budget = node.context.budget().clock_only();
    let mob = model
        .build_within(max_states, initial.as_deref(), &budget)
        .map_err(|e| match e {
            super::block::BlockError::OutOfBudget { .. } => out_of_time(node, e.to_string()),
            e => node.fail(worded(node, e).to_string()).into(),
        })?;
    Ok(BlockModelEntry {
        model,
        initial: initial.unwrap_or_else(|| model.default_initial()),
        mob,
    })
}

/// The reading deadline passed while the entry at `node` was built: an unfinished read, not an
/// input error (the command is undecided).
fn out_of_time(node: Node<'_>, message: String) -> TheoryError {
    TheoryError::of(crate::theory::ErrorKind::OutOfTime, "", &node.at(), message)
}

/// Reads a `coarse_grain` entry: a functor entry between two block models.
pub(crate) fn parse_coarse_grain(
    node: Node<'_>,
    entries: &[Entry],
    max_states: usize,
) -> Result<FunctorEntry, TheoryError> {
    node.only_keys(&["kind", "name", "description", "source", "target"])?;
    let block = |key: &str| -> Result<(String, &BlockModelEntry), TheoryError> {
        require(node, key, |n| {
            entry_of(n, n.str()?, entries, "block model", "block_model")
        })
    };
    let (sname, fine) = block("source")?;
    let (tname, coarse) = block("target")?;
    check_pair(&fine.model, &coarse.model).map_err(|e| node.fail(e.to_string()))?;
    let stopped = |what: &str| {
        out_of_time(
            node,
            format!("stopped here before {what} (the file was read and parsed)"),
        )
    };
    if node.context.expired() {
        return Err(stopped("building the coarse-graining map"));
    }
    let f = coarse_map(&fine.model, &coarse.model, max_states).map_err(|e| {
        let e = match e {
            super::coarse::CoarseError::Block(b) => {
                super::coarse::CoarseError::Block(worded(node, b))
            }
            e => e,
        };
        node.fail(e.to_string())
    })?;
    if node.context.expired() {
        return Err(stopped("the check that the coarse-graining is monotone"));
    }
    check_coarse(&fine.mob, &coarse.mob, &f).map_err(|e| node.fail(e.to_string()))?;
    Ok(FunctorEntry {
        source: sname,
        target: tname,
        map: FunctorMap::Thin(f),
    })
}
