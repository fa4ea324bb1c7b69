//! The JSON contract of `catcheck` and `catcheck-bench` (GUIDE.md, "JSON output"), for the tests
//! that check it: the table of key types read from GUIDE.md, the check of one document against
//! it, the splitting of standard output into documents, and the commands a program's help pages
//! list.
//!
//! The table is read from the guide itself, so that the documentation and the tests cannot
//! drift apart: a key that is not in the table, or has another type, is an error.

use serde_json::Value;
use std::collections::BTreeMap;

/// The values that are data (maps keyed by the input's names, tables), not records: their inner
/// keys are not checked.
pub const OPAQUE: &[&str] = &[
    "witness",
    "functor",
    "functors",
    "isomorphism",
    "by_objects",
    "skeletal_by_objects",
    "canonical",
    "arrow_map",
    "object_map",
    "legs",
    "adjoint",
    "unit_components",
    "counit_components",
    "extension",
    "transformation",
];

/// A JSON type of the table.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Kind {
    /// A JSON string.
    String,
    /// A JSON number without fraction or exponent.
    Integer,
    /// Any JSON number (or `null`: serde_json writes a value that is not finite as `null`).
    Number,
    /// `true` or `false`.
    Boolean,
    /// A JSON array.
    Array,
    /// A JSON object.
    Object,
}

/// The type of a key: its kind, and whether `null` is allowed.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct KeyType {
    /// The kind.
    pub kind: Kind,
    /// Whether the key may be `null`.
    pub nullable: bool,
}

impl KeyType {
    /// Whether `v` has this type.
    pub fn admits(&self, v: &Value) -> bool {
        match (self.kind, v) {
            (_, Value::Null) => self.nullable || self.kind == Kind::Number,
            (Kind::String, Value::String(_)) => true,
            (Kind::Integer, Value::Number(n)) => n.is_u64() || n.is_i64(),
            (Kind::Number, Value::Number(_)) => true,
            (Kind::Boolean, Value::Bool(_)) => true,
            (Kind::Array, Value::Array(_)) => true,
            (Kind::Object, Value::Object(_)) => true,
            _ => false,
        }
    }
}

/// The table of key types: `key` or `parent.key` (a key of a nested record whose type differs
/// from the top-level key of the same name) to its type.
#[derive(Debug, Clone, Default)]
pub struct KeyTypes {
    /// The types, by key.
    pub types: BTreeMap<String, KeyType>,
}

/// Reads the table between `<!-- json-key-types: begin -->` and `<!-- json-key-types: end -->`
/// of GUIDE.md's text. Panics, naming the line, when a row is malformed or a key repeats.
pub fn key_types(guide: &str) -> KeyTypes {
    let start = guide
        .find("<!-- json-key-types: begin -->")
        .expect("GUIDE.md has the key-type table");
    let end = guide
        .find("<!-- json-key-types: end -->")
        .expect("GUIDE.md ends the key-type table");
    let mut t = KeyTypes::default();
    for line in guide[start..end].lines().skip(1) {
        let cells: Vec<&str> = line.split('|').map(str::trim).collect();
        if cells.len() < 4 || !cells[1].starts_with('`') {
            continue; // the header and its rule
        }
        let key = cells[1].trim_matches('`').to_string();
        let (word, nullable) = match cells[2].strip_suffix(" or null") {
            Some(w) => (w, true),
            None => (cells[2], false),
        };
        let kind = match word {
            "string" => Kind::String,
            "integer" => Kind::Integer,
            "number" => Kind::Number,
            "boolean" => Kind::Boolean,
            "array" => Kind::Array,
            "object" => Kind::Object,
            other => panic!("GUIDE.md key-type table: {key}: unknown type {other:?}: {line}"),
        };
        let old = t.types.insert(key.clone(), KeyType { kind, nullable });
        assert!(old.is_none(), "GUIDE.md key-type table: {key} twice");
    }
    assert!(
        t.types.len() > 50,
        "GUIDE.md key-type table: {} keys",
        t.types.len()
    );
    t
}

impl KeyTypes {
    /// Checks one document (or JSON Lines record): an object whose `command` is `command` and
    /// `catcheck_version` is `version`, every key of it (at any depth, but inside [`OPAQUE`]
    /// values) in the table with its type. Returns every problem found, each naming its path.
    pub fn check(&self, doc: &Value, command: &str, version: &str) -> Vec<String> {
        let mut problems = Vec::new();
        match doc.as_object() {
            None => problems.push(format!("not an object: {doc}")),
            Some(m) => {
                if m.get("command").and_then(Value::as_str) != Some(command) {
                    problems.push(format!("command {:?}, not {command:?}", m.get("command")));
                }
                if m.get("catcheck_version").and_then(Value::as_str) != Some(version) {
                    problems.push(format!(
                        "catcheck_version {:?}, not {version:?}",
                        m.get("catcheck_version")
                    ));
                }
                self.walk(m, "", "", &mut problems);
            }
        }
        problems
    }

    fn walk(
        &self,
        m: &serde_json::Map<String, Value>,
        parent: &str,
        path: &str,
        problems: &mut Vec<String>,
    ) {
        for (k, v) in m {
            let here = format!("{path}.{k}");
            let qualified = format!("{parent}.{k}");
            let (name, ty) = match self.types.get(&qualified) {
                Some(t) => (qualified.as_str(), t),
                None => match self.types.get(k) {
                    Some(t) => (k.as_str(), t),
                    None => {
                        problems.push(format!("{here}: key not in GUIDE.md's table"));
                        continue;
                    }
                },
            };
            if !ty.admits(v) {
                problems.push(format!("{here}: {v} is not a {:?} (key `{name}`)", ty.kind));
            }
            if name == k && OPAQUE.contains(&k.as_str()) {
                continue;
            }
            match v {
                Value::Object(inner) => self.walk(inner, k, &here, problems),
                Value::Array(items) => {
                    for (i, item) in items.iter().enumerate() {
                        if let Value::Object(inner) = item {
                            self.walk(inner, k, &format!("{here}[{i}]"), problems);
                        }
                    }
                }
                _ => {}
            }
        }
    }
}

/// How a command writes `--json`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Shape {
    /// Exactly one document, on one line.
    One,
    /// JSON Lines: one or more records, one per line.
    Lines,
}

/// The documents of a command's standard output: exactly one line for [`Shape::One`], one or
/// more lines for [`Shape::Lines`], each a JSON object. Returns a message when the output is
/// not of that shape.
pub fn documents(stdout: &str, shape: Shape) -> Result<Vec<Value>, String> {
    let lines: Vec<&str> = stdout.lines().collect();
    match (shape, lines.len()) {
        (_, 0) => return Err("no output".to_string()),
        (Shape::One, n) if n > 1 => {
            return Err(format!("{n} lines, not one document: {stdout}"));
        }
        _ => {}
    }
    if !stdout.ends_with('\n') {
        return Err("the output does not end with a newline".to_string());
    }
    lines
        .iter()
        .map(|l| serde_json::from_str::<Value>(l).map_err(|e| format!("not JSON ({e}): {l}")))
        .collect()
}

/// Every command path of a program, from its help pages (`exe --help`, `exe SUB --help`, ...):
/// each with whether its help page offers `--json`. The root is the empty path.
pub fn commands(exe: &str) -> Vec<(Vec<String>, bool)> {
    let mut out = Vec::new();
    let mut todo: Vec<Vec<String>> = vec![vec![]];
    while let Some(path) = todo.pop() {
        let mut args: Vec<&str> = path.iter().map(String::as_str).collect();
        args.push("--help");
        let (code, help, err) = crate::cli::run(exe, &args);
        assert_eq!(code, 0, "{args:?}: {err}");
        let json = help.lines().any(|l| l.trim_start().starts_with("--json"));
        for sub in help
            .lines()
            .skip_while(|l| *l != "Commands:")
            .skip(1)
            .take_while(|l| l.starts_with("  "))
            .filter_map(|l| l.split_whitespace().next())
            .filter(|n| *n != "help")
        {
            let mut next = path.clone();
            next.push(sub.to_string());
            todo.push(next);
        }
        out.push((path, json));
    }
    out.sort();
    out
}
