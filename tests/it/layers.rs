//! The layering of ARCHITECTURE.md ("Layers only look down"), checked on the source: every
//! module of the library refers only to the modules below it, the library never refers to the
//! command line, so that the module graph has no cycle and "the basic reader knows nothing of
//! mob" stays true. The crate graph enforces the kernel's separation by itself; this test
//! enforces the layers inside the `catcheck` package, which the compiler does not.
//!
//! # How
//!
//! Every `.rs` file of `src/` is parsed with `syn` (the whole file: unit-test modules included),
//! reached from the two crate roots (`src/lib.rs`, the library; `src/main.rs`, the command
//! line) by their `mod` declarations, and every reference to a module of the package is
//! resolved to the top-level module it names: `use` trees (grouped, nested, renamed, globs),
//! paths in expressions, types, patterns and attributes, and paths inside macro calls (their
//! tokens), each of which may start with `crate::`, `self::`, `super::` (any number of them,
//! from inline modules too), `catcheck::` (the library, from the command line) or
//! `catcheck_core::` (the kernel). A file that no `mod` declaration reaches is an error too.
//!
//! A `#[cfg(test)]` module (or item) may use what its parent may use, plus [`TEST_HELPERS`]
//! (the modules unit tests build their inputs with). The same function, [`check`], runs on the
//! real tree and on the fixtures of the last tests, which show that it fails on each kind of
//! violation it claims to catch, with file and line.

use proc_macro2::{Spacing, TokenStream, TokenTree};
use std::collections::{BTreeMap, BTreeSet};
use std::path::PathBuf;
use syn::visit::Visit;

/// Each top-level module of the package and the modules it may use (`core` is the kernel,
/// `catcheck::core`; `cli` is the command line, `src/main.rs` and `src/cli/`). ARCHITECTURE.md
/// shows the same table (checked below).
const LAYERS: &[(&str, &[&str])] = &[
    ("core", &[]),
    ("construct", &["core"]),
    ("theory", &["core", "budget"]),
    ("check", &["core", "theory"]),
    ("hasse", &["core"]),
    ("chart", &[]),
    ("progress", &[]),
    ("budget", &["memory"]),
    ("output", &[]),
    ("status", &["progress", "output"]),
    ("output_path", &["theory", "output", "status"]),
    ("memory", &["output", "status"]),
    ("count", &[]),
    ("search", &["core", "construct", "hasse", "budget"]),
    ("canon", &["core", "construct", "search", "theory"]),
    (
        "enumerate",
        &["core", "construct", "search", "canon", "theory"],
    ),
    (
        "mob",
        &[
            "core",
            "construct",
            "theory",
            "check",
            "hasse",
            "budget",
            "search",
            "universal",
        ],
    ),
    ("gripper", &["count", "chart", "output", "budget"]),
    ("universal", &["core", "budget"]),
    (
        "cli",
        &[
            "core",
            "construct",
            "theory",
            "check",
            "hasse",
            "chart",
            "progress",
            "budget",
            "output",
            "output_path",
            "status",
            "memory",
            "count",
            "search",
            "canon",
            "enumerate",
            "mob",
            "gripper",
            "universal",
        ],
    ),
];

/// What a `#[cfg(test)]` module may use beside what its parent may: the constructions its
/// inputs are built with, and the kernel.
const TEST_HELPERS: &[&str] = &["core", "construct"];

/// The unit tests that use a module their layer and [`TEST_HELPERS`] do not give them, each
/// (file, module it uses) with why. Only `#[cfg(test)]` code can be excepted.
const TEST_EXCEPTIONS: &[(&str, &str)] = &[
    // The test of an added kind (a kind registered on top of the reader, as mob registers
    // its own) checks the theory it reads with `check::check_theory`, which sits above the
    // reader; moving it to tests/ would need the test kind public.
    ("src/theory/kind.rs", "check"),
    // The refinement's test compares it with the previous code on every category of up to 5
    // arrows, which the enumeration (above canon) lists.
    ("src/canon/refine.rs", "enumerate"),
];

/// The name of the library crate, as the command line names it.
const LIB: &str = "catcheck";
/// The kernel crate, re-exported by the library as `core`.
const KERNEL: &str = "catcheck_core";

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// One reference that breaks the layering (or a file the checker could not read).
#[derive(Debug, Clone, PartialEq, Eq, PartialOrd, Ord)]
struct Violation {
    /// The file, relative to the package (`src/search/iso.rs`).
    file: String,
    /// The line of the reference (1-based; 0 for a whole file).
    line: usize,
    /// What is wrong.
    what: String,
}

impl std::fmt::Display for Violation {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{}:{}: {}", self.file, self.line, self.what)
    }
}

/// Which crate a file belongs to.
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
enum Krate {
    /// The library, rooted at `src/lib.rs`.
    Lib,
    /// The command line, rooted at `src/main.rs`.
    Bin,
}

/// Checks the package whose sources are `files` (path relative to the package, `src/...`, to
/// text) against `layers`: every violation, sorted. The real tree and the fixtures both go
/// through here.
fn check(
    files: &BTreeMap<String, String>,
    layers: &[(&str, &[&str])],
    test_helpers: &[&str],
    test_exceptions: &[(&str, &str)],
) -> Vec<Violation> {
    let table: BTreeMap<&str, BTreeSet<&str>> = layers
        .iter()
        .map(|(m, a)| (*m, a.iter().copied().collect()))
        .collect();
    let mut out = Vec::new();
    let mut reached = BTreeSet::new();
    // the names the library's root declares: its modules (layers) and its other items
    let lib_root_items = match files.get("src/lib.rs").map(|t| syn::parse_file(t)) {
        Some(Ok(f)) => root_items(&f),
        Some(Err(e)) => {
            out.push(parse_error("src/lib.rs", &e));
            BTreeSet::new()
        }
        None => BTreeSet::new(),
    };
    // (file, crate, module path, in a test module, directory of its child modules)
    let mut queue: Vec<(String, Krate, Vec<String>, bool, String)> = Vec::new();
    for (f, k) in [("src/lib.rs", Krate::Lib), ("src/main.rs", Krate::Bin)] {
        if files.contains_key(f) {
            queue.push((f.to_string(), k, vec![], false, "src".to_string()));
        }
    }
    while let Some((file, krate, module, in_test, dir)) = queue.pop() {
        reached.insert(file.clone());
        let text = &files[&file];
        let parsed = match syn::parse_file(text) {
            Ok(p) => p,
            Err(e) => {
                out.push(parse_error(&file, &e));
                continue;
            }
        };
        let mut w = Walker {
            file: &file,
            krate,
            module,
            in_test,
            dir,
            lib_root_items: &lib_root_items,
            table: &table,
            test_helpers,
            test_exceptions,
            children: Vec::new(),
            out: &mut out,
        };
        w.visit_file(&parsed);
        for (name, module, in_test, dir) in std::mem::take(&mut w.children) {
            let flat = format!("{dir}/{name}.rs");
            let nested = format!("{dir}/{name}/mod.rs");
            let (path, child_dir) = if files.contains_key(&flat) {
                (flat, format!("{dir}/{name}"))
            } else if files.contains_key(&nested) {
                (nested, format!("{dir}/{name}"))
            } else {
                out.push(Violation {
                    file: file.clone(),
                    line: 0,
                    what: format!("`mod {name};` has no file {flat} or {nested}"),
                });
                continue;
            };
            queue.push((path, krate, module, in_test, child_dir));
        }
    }
    for f in files.keys() {
        if f.ends_with(".rs") && !reached.contains(f) {
            out.push(Violation {
                file: f.clone(),
                line: 0,
                what: "no `mod` declaration reaches this file, so it was not checked".into(),
            });
        }
    }
    out.sort();
    out.dedup();
    out
}

fn parse_error(file: &str, e: &syn::Error) -> Violation {
    Violation {
        file: file.to_string(),
        line: e.span().start().line,
        what: format!("does not parse: {e}"),
    }
}

/// The items declared at a crate root other than its modules (`VERSION`, the re-export
/// `core`): a path to one of them names no layer.
fn root_items(f: &syn::File) -> BTreeSet<String> {
    let mut s = BTreeSet::new();
    for item in &f.items {
        match item {
            syn::Item::Const(c) => {
                s.insert(c.ident.to_string());
            }
            syn::Item::Static(c) => {
                s.insert(c.ident.to_string());
            }
            syn::Item::Fn(c) => {
                s.insert(c.sig.ident.to_string());
            }
            syn::Item::Struct(c) => {
                s.insert(c.ident.to_string());
            }
            syn::Item::Enum(c) => {
                s.insert(c.ident.to_string());
            }
            syn::Item::Type(c) => {
                s.insert(c.ident.to_string());
            }
            syn::Item::Macro(c) => {
                if let Some(i) = &c.ident {
                    s.insert(i.to_string());
                }
            }
            syn::Item::Use(u) => {
                let mut names = Vec::new();
                use_names(&u.tree, &mut names);
                s.extend(names);
            }
            _ => {}
        }
    }
    s
}

/// The names a `use` tree brings into scope.
fn use_names(t: &syn::UseTree, out: &mut Vec<String>) {
    match t {
        syn::UseTree::Path(p) => use_names(&p.tree, out),
        syn::UseTree::Name(n) => out.push(n.ident.to_string()),
        syn::UseTree::Rename(r) => out.push(r.rename.to_string()),
        syn::UseTree::Glob(_) => {}
        syn::UseTree::Group(g) => g.items.iter().for_each(|t| use_names(t, out)),
    }
}

/// Whether the attributes hold `#[cfg(test)]` (or `#[cfg(all(test, ...))]`).
fn is_test(attrs: &[syn::Attribute]) -> bool {
    attrs.iter().any(|a| {
        if !a.path().is_ident("cfg") {
            return false;
        }
        let Ok(list) = a.meta.require_list() else {
            return false;
        };
        let t: String = list
            .tokens
            .to_string()
            .chars()
            .filter(|c| !c.is_whitespace())
            .collect();
        t == "test"
            || t.strip_prefix("all(")
                .is_some_and(|r| r.split([',', ')']).any(|w| w == "test"))
    })
}

/// The visitor of one file.
struct Walker<'a> {
    file: &'a str,
    krate: Krate,
    /// The module the visitor is in (`["search", "iso", "tests"]`).
    module: Vec<String>,
    in_test: bool,
    /// The directory of the current module's child module files.
    dir: String,
    lib_root_items: &'a BTreeSet<String>,
    table: &'a BTreeMap<&'a str, BTreeSet<&'a str>>,
    test_helpers: &'a [&'a str],
    test_exceptions: &'a [(&'a str, &'a str)],
    /// `mod NAME;` declarations met: (name, its module path, in a test module, directory).
    children: Vec<(String, Vec<String>, bool, String)>,
    out: &'a mut Vec<Violation>,
}

impl Walker<'_> {
    /// The layer the current code belongs to.
    fn layer(&self) -> Option<&str> {
        match self.krate {
            Krate::Bin => Some("cli"),
            Krate::Lib => self.module.first().map(String::as_str),
        }
    }

    fn report(&mut self, line: usize, what: String) {
        let test = if self.in_test {
            " (in a #[cfg(test)] module)"
        } else {
            ""
        };
        self.out.push(Violation {
            file: self.file.to_string(),
            line,
            what: format!("{what}{test}"),
        });
    }

    /// Resolves a path (its segments, `crate`, `self` and `super` included) written at `line`,
    /// and reports it if it names a module the current one may not use. `glob` when it ends in
    /// `*` (or names a module whose items are all imported).
    fn reference(&mut self, segs: &[String], line: usize, glob: bool) {
        let Some(first) = segs.first() else {
            return;
        };
        let shown = segs.join("::");
        // (crate of the target, full path from that crate's root)
        let (krate, full): (Krate, Vec<String>) = match first.as_str() {
            "crate" => (self.krate, segs[1..].to_vec()),
            "self" | "super" => {
                let mut base = self.module.clone();
                let mut i = 0;
                while i < segs.len() && (segs[i] == "self" || segs[i] == "super") {
                    if segs[i] == "super" && base.pop().is_none() {
                        self.report(line, format!("`{shown}` goes above the crate root"));
                        return;
                    }
                    i += 1;
                }
                base.extend_from_slice(&segs[i..]);
                (self.krate, base)
            }
            LIB => (Krate::Lib, segs[1..].to_vec()),
            KERNEL => (Krate::Lib, std::iter::once("core".to_string()).collect()),
            // a name in scope: at a crate root, maybe one of its modules; deeper down, a child
            // of the current module (same layer) or another crate
            _ if self.module.is_empty() && segs.len() > 1 => (self.krate, segs.to_vec()),
            _ => return,
        };
        let Some(top) = full.first() else {
            if glob && krate == Krate::Lib && self.krate == Krate::Lib && !self.module.is_empty() {
                self.report(
                    line,
                    format!("`{shown}::*` imports every module of the library"),
                );
            }
            return;
        };
        let target: &str = match krate {
            Krate::Bin => "cli",
            Krate::Lib if self.table.contains_key(top.as_str()) => top.as_str(),
            Krate::Lib if self.lib_root_items.contains(top) => return,
            Krate::Lib if self.krate == Krate::Lib && self.module.is_empty() => return,
            Krate::Lib => {
                self.report(
                    line,
                    format!(
                        "`{shown}` names `{top}`, a module the layer table of tests/it/layers.rs \
                         does not know: add it to LAYERS"
                    ),
                );
                return;
            }
        };
        let Some(layer) = self.layer().map(str::to_string) else {
            return; // the library's root declares every module
        };
        if target == layer {
            return;
        }
        let allowed = self.table.get(layer.as_str());
        let ok = allowed.is_some_and(|a| a.contains(target))
            || (self.in_test && self.test_helpers.contains(&target))
            || (self.in_test && self.test_exceptions.contains(&(self.file, target)));
        if !ok {
            let why = if allowed.is_none() {
                format!("{layer}, a module the layer table of tests/it/layers.rs does not know,")
            } else {
                layer.clone()
            };
            self.report(
                line,
                format!("{why} uses {target} (`{shown}`), a layer it may not use"),
            );
        }
    }

    /// The paths of a `use` tree, each reported with its own line.
    fn use_tree(&mut self, prefix: &mut Vec<String>, t: &syn::UseTree, line: usize) {
        match t {
            syn::UseTree::Path(p) => {
                let line = if prefix.is_empty() {
                    p.ident.span().start().line
                } else {
                    line
                };
                prefix.push(p.ident.to_string());
                self.use_tree(prefix, &p.tree, line);
                prefix.pop();
            }
            syn::UseTree::Name(n) => {
                let l = n.ident.span().start().line;
                let name = n.ident.to_string();
                if name == "self" {
                    self.reference(prefix, l.max(line), false);
                } else {
                    prefix.push(name);
                    self.reference(prefix, l, false);
                    prefix.pop();
                }
            }
            syn::UseTree::Rename(r) => {
                prefix.push(r.ident.to_string());
                self.reference(prefix, r.ident.span().start().line, false);
                prefix.pop();
            }
            syn::UseTree::Glob(g) => {
                let l = g.star_token.spans[0].start().line;
                self.reference(prefix, l, true)
            }
            syn::UseTree::Group(g) => {
                for t in &g.items {
                    self.use_tree(prefix, t, line);
                }
            }
        }
    }

    /// The paths inside a macro call's tokens (`$crate::` excluded: a macro's own crate).
    fn tokens(&mut self, ts: TokenStream) {
        let tts: Vec<TokenTree> = ts.into_iter().collect();
        let mut i = 0;
        while i < tts.len() {
            match &tts[i] {
                TokenTree::Group(g) => self.tokens(g.stream()),
                TokenTree::Ident(id) => {
                    let after_dollar =
                        i > 0 && matches!(&tts[i - 1], TokenTree::Punct(p) if p.as_char() == '$');
                    let after_colons = i > 1 && is_colons(&tts[i - 2], &tts[i - 1]);
                    if !after_dollar && !after_colons {
                        let mut segs = vec![id.to_string()];
                        let mut j = i;
                        while j + 2 < tts.len() && is_colons(&tts[j + 1], &tts[j + 2]) {
                            match tts.get(j + 3) {
                                Some(TokenTree::Ident(n)) => {
                                    segs.push(n.to_string());
                                    j += 3;
                                }
                                _ => break,
                            }
                        }
                        if segs.len() > 1 {
                            self.reference(&segs, id.span().start().line, false);
                        }
                        i = j;
                    }
                }
                _ => {}
            }
            i += 1;
        }
    }
}

fn is_colons(a: &TokenTree, b: &TokenTree) -> bool {
    matches!((a, b), (TokenTree::Punct(x), TokenTree::Punct(y))
        if x.as_char() == ':' && x.spacing() == Spacing::Joint && y.as_char() == ':')
}

/// The attributes of an item (for `#[cfg(test)]` on one).
fn item_attrs(i: &syn::Item) -> &[syn::Attribute] {
    match i {
        syn::Item::Const(x) => &x.attrs,
        syn::Item::Enum(x) => &x.attrs,
        syn::Item::ExternCrate(x) => &x.attrs,
        syn::Item::Fn(x) => &x.attrs,
        syn::Item::ForeignMod(x) => &x.attrs,
        syn::Item::Impl(x) => &x.attrs,
        syn::Item::Macro(x) => &x.attrs,
        syn::Item::Mod(x) => &x.attrs,
        syn::Item::Static(x) => &x.attrs,
        syn::Item::Struct(x) => &x.attrs,
        syn::Item::Trait(x) => &x.attrs,
        syn::Item::TraitAlias(x) => &x.attrs,
        syn::Item::Type(x) => &x.attrs,
        syn::Item::Union(x) => &x.attrs,
        syn::Item::Use(x) => &x.attrs,
        _ => &[],
    }
}

impl<'ast> Visit<'ast> for Walker<'_> {
    fn visit_item(&mut self, i: &'ast syn::Item) {
        let was = self.in_test;
        self.in_test |= is_test(item_attrs(i));
        syn::visit::visit_item(self, i);
        self.in_test = was;
    }

    fn visit_item_mod(&mut self, m: &'ast syn::ItemMod) {
        let name = m.ident.to_string();
        let mut module = self.module.clone();
        module.push(name.clone());
        match &m.content {
            None => {
                let child = (name, module, self.in_test, self.dir.clone());
                self.children.push(child);
            }
            Some((_, items)) => {
                let saved_module = std::mem::replace(&mut self.module, module);
                let saved_dir = self.dir.clone();
                self.dir = format!("{}/{name}", self.dir);
                for a in &m.attrs {
                    self.visit_attribute(a);
                }
                for i in items {
                    self.visit_item(i);
                }
                self.module = saved_module;
                self.dir = saved_dir;
            }
        }
    }

    fn visit_item_use(&mut self, u: &'ast syn::ItemUse) {
        let mut prefix = Vec::new();
        if u.leading_colon.is_some() {
            return; // `use ::name`: another crate
        }
        self.use_tree(&mut prefix, &u.tree, u.use_token.span.start().line);
    }

    fn visit_path(&mut self, p: &'ast syn::Path) {
        if p.leading_colon.is_none() {
            let segs: Vec<String> = p.segments.iter().map(|s| s.ident.to_string()).collect();
            let line = p.segments[0].ident.span().start().line;
            self.reference(&segs, line, false);
        }
        syn::visit::visit_path(self, p);
    }

    fn visit_macro(&mut self, m: &'ast syn::Macro) {
        self.visit_path(&m.path);
        self.tokens(m.tokens.clone());
    }
}

/// The sources of the real package: every file under `src/`, by path relative to the package.
fn real_tree() -> BTreeMap<String, String> {
    let mut out = BTreeMap::new();
    let mut stack = vec![root().join("src")];
    while let Some(d) = stack.pop() {
        for e in std::fs::read_dir(&d).unwrap_or_else(|e| panic!("{}: {e}", d.display())) {
            let p = e.unwrap().path();
            if p.is_dir() {
                stack.push(p);
            } else if p.extension().is_some_and(|x| x == "rs") {
                let rel = p
                    .strip_prefix(root())
                    .unwrap()
                    .to_string_lossy()
                    .replace('\\', "/");
                out.insert(rel, std::fs::read_to_string(&p).unwrap());
            }
        }
    }
    out
}

#[test]
fn every_module_uses_only_the_layers_below_it() {
    let tree = real_tree();
    assert!(tree.len() > 100, "{} files", tree.len());
    let bad = check(&tree, LAYERS, TEST_HELPERS, TEST_EXCEPTIONS);
    let shown: Vec<String> = bad.iter().map(ToString::to_string).collect();
    assert!(bad.is_empty(), "layering broken:\n{}", shown.join("\n"));
    // and every exception is still needed
    let without = check(&tree, LAYERS, TEST_HELPERS, &[]);
    for (file, used) in TEST_EXCEPTIONS {
        assert!(
            without
                .iter()
                .any(|v| v.file == *file && v.what.contains(&format!(" uses {used} "))),
            "the exception ({file}, {used}) of TEST_EXCEPTIONS is no longer needed: remove it"
        );
    }
}

#[test]
fn every_library_module_is_in_the_layer_table_and_the_table_has_no_cycle() {
    let lib = syn::parse_file(&std::fs::read_to_string(root().join("src/lib.rs")).unwrap())
        .expect("src/lib.rs parses");
    let declared: BTreeSet<String> = lib
        .items
        .iter()
        .filter_map(|i| match i {
            syn::Item::Mod(m) => Some(m.ident.to_string()),
            _ => None,
        })
        .collect();
    assert!(declared.len() >= 10, "{declared:?}");
    let in_table: BTreeSet<String> = LAYERS
        .iter()
        .map(|(m, _)| m.to_string())
        .filter(|m| m != "core" && m != "cli")
        .collect();
    assert_eq!(
        declared, in_table,
        "the modules src/lib.rs declares and the layer table of tests/it/layers.rs differ"
    );
    for (m, allowed) in LAYERS {
        for a in *allowed {
            assert!(
                LAYERS.iter().any(|(n, _)| n == a),
                "{m} may use {a}, not in the table"
            );
        }
    }
    assert!(
        !LAYERS
            .iter()
            .any(|(m, a)| *m != "cli" && a.contains(&"cli")),
        "nothing in the library may use the command line"
    );
    // no cycle: repeatedly remove a module all of whose allowed modules are removed
    let mut left: BTreeMap<&str, &[&str]> = LAYERS.iter().copied().collect();
    while !left.is_empty() {
        let ready: Vec<&str> = left
            .iter()
            .filter(|(_, a)| a.iter().all(|x| !left.contains_key(x)))
            .map(|(m, _)| *m)
            .collect();
        assert!(
            !ready.is_empty(),
            "the layer table has a cycle among {:?}",
            left.keys()
        );
        for m in ready {
            left.remove(m);
        }
    }
}

#[test]
fn architecture_md_shows_the_layer_table() {
    // the table between the two markers of ARCHITECTURE.md: `| `m` | `a`, `b` |` rows
    let doc = std::fs::read_to_string(root().join("ARCHITECTURE.md")).unwrap();
    let start = doc
        .find("<!-- layers: begin -->")
        .expect("ARCHITECTURE.md marks its layer table");
    let end = doc.find("<!-- layers: end -->").expect("its end");
    let mut shown = BTreeMap::new();
    for row in doc[start..end]
        .lines()
        .map(str::trim_start)
        .filter(|l| l.starts_with("| `"))
    {
        let cells: Vec<&str> = row.split('|').map(str::trim).collect();
        let names = |c: &str| -> BTreeSet<String> {
            c.split(',')
                .map(|w| w.trim().trim_matches('`').to_string())
                .filter(|w| !w.is_empty() && w != "nothing")
                .collect()
        };
        let m = names(cells[1]).into_iter().next().unwrap();
        shown.insert(m, names(cells[2]));
    }
    let table: BTreeMap<String, BTreeSet<String>> = LAYERS
        .iter()
        .filter(|(m, _)| *m != "cli")
        .map(|(m, a)| (m.to_string(), a.iter().map(|s| s.to_string()).collect()))
        .collect();
    assert_eq!(
        shown, table,
        "ARCHITECTURE.md's layer table and LAYERS of tests/it/layers.rs differ"
    );
}

/// The names of a Cargo.toml table's keys.
fn dependencies(toml: &str, table: &str) -> Vec<String> {
    let Some(deps) = toml.split(&format!("\n{table}\n")).nth(1) else {
        return Vec::new();
    };
    deps.split("\n[")
        .next()
        .unwrap()
        .lines()
        .map(str::trim)
        .filter(|l| !l.is_empty() && !l.starts_with('#'))
        .filter_map(|l| l.split(['=', ' ']).next())
        .map(str::to_string)
        .collect()
}

#[test]
fn the_kernel_depends_on_no_other_part_of_catcheck() {
    let toml = std::fs::read_to_string(root().join("crates/catcheck-core/Cargo.toml")).unwrap();
    let names = dependencies(&toml, "[dependencies]");
    // ARCHITECTURE.md and the kernel's README name these four
    assert_eq!(names, ["num-bigint", "bitvec", "serde_json", "serde"]);
    let doc = std::fs::read_to_string(root().join("ARCHITECTURE.md")).unwrap();
    assert!(
        doc.contains("`num-bigint`, `bitvec`, `serde_json`, `serde` only"),
        "ARCHITECTURE.md's crate table must name the kernel's four dependencies"
    );
    // and no kernel source names the library (parsed: paths and macro tokens)
    let mut stack = vec![root().join("crates/catcheck-core/src")];
    while let Some(d) = stack.pop() {
        for e in std::fs::read_dir(&d).unwrap() {
            let p = e.unwrap().path();
            if p.is_dir() {
                stack.push(p);
            } else if p.extension().is_some_and(|x| x == "rs") {
                let text = std::fs::read_to_string(&p).unwrap();
                let file = syn::parse_file(&text).unwrap();
                let mut f = NamesCrate(LIB, Vec::new());
                f.visit_file(&file);
                assert!(
                    f.1.is_empty(),
                    "{}:{:?}: the kernel refers to the library",
                    p.display(),
                    f.1
                );
            }
        }
    }
}

/// The lines where a path starts with the crate name `.0`.
struct NamesCrate(&'static str, Vec<usize>);

impl<'ast> Visit<'ast> for NamesCrate {
    fn visit_path(&mut self, p: &'ast syn::Path) {
        if p.segments[0].ident == self.0 {
            self.1.push(p.segments[0].ident.span().start().line);
        }
        syn::visit::visit_path(self, p);
    }
    fn visit_use_path(&mut self, p: &'ast syn::UsePath) {
        if p.ident == self.0 {
            self.1.push(p.ident.span().start().line);
        }
    }
}

// ---- the checker fails on each kind of violation it claims to catch ----

/// A fixture package: `src/lib.rs` declaring `mods`, and `files` (path, text).
fn fixture(mods: &[&str], files: &[(&str, &str)]) -> Vec<String> {
    let mut tree = BTreeMap::new();
    let lib: String = mods.iter().map(|m| format!("pub mod {m};\n")).collect();
    tree.insert("src/lib.rs".to_string(), lib);
    for (p, t) in files {
        tree.insert(p.to_string(), t.to_string());
    }
    check(&tree, LAYERS, TEST_HELPERS, &[])
        .iter()
        .map(ToString::to_string)
        .collect()
}

fn fixture_file(name: &str) -> String {
    std::fs::read_to_string(root().join("tests/data/layers").join(name)).unwrap()
}

#[test]
fn the_checker_reports_an_upward_use() {
    let got = fixture(
        &["construct", "mob"],
        &[
            ("src/construct.rs", &fixture_file("upward_use.rs")),
            ("src/mob.rs", ""),
        ],
    );
    assert_eq!(
        got,
        ["src/construct.rs:3: construct uses mob (`crate::mob::Mob`), a layer it may not use"]
    );
}

#[test]
fn the_checker_reports_a_grouped_use() {
    let got = fixture(
        &["construct", "search", "hasse"],
        &[
            ("src/construct.rs", ""),
            ("src/search/mod.rs", "pub mod iso;\n"),
            ("src/search/iso.rs", ""),
            ("src/hasse.rs", &fixture_file("grouped_use.rs")),
        ],
    );
    assert_eq!(
        got,
        [
            "src/hasse.rs:3: hasse uses construct (`crate::construct`), a layer it may not use",
            "src/hasse.rs:5: hasse uses search (`crate::search::iso::isomorphism`), a layer it may not use",
        ]
    );
}

#[test]
fn the_checker_reports_super_super() {
    // src/count/exact.rs, inside `mod inner`: super::super is the crate root
    let got = fixture(
        &["count", "mob"],
        &[
            ("src/count/mod.rs", "pub mod exact;\n"),
            ("src/count/exact.rs", &fixture_file("super_super.rs")),
            ("src/mob.rs", ""),
        ],
    );
    assert_eq!(
        got,
        ["src/count/exact.rs:4: count uses mob (`super::super::mob::Mob`), a layer it may not use"]
    );
}

#[test]
fn the_checker_reports_a_qualified_path_in_an_expression_a_type_and_a_macro() {
    let got = fixture(
        &["chart", "gripper"],
        &[
            ("src/chart.rs", &fixture_file("qualified_path.rs")),
            ("src/gripper.rs", ""),
        ],
    );
    assert_eq!(
        got,
        [
            "src/chart.rs:3: chart uses gripper (`crate::gripper::Params`), a layer it may not use",
            "src/chart.rs:4: chart uses gripper (`crate::gripper::simulate`), a layer it may not use",
            "src/chart.rs:5: chart uses gripper (`crate::gripper::name`), a layer it may not use",
        ]
    );
}

#[test]
fn the_checker_reports_a_test_module_using_what_it_may_not() {
    // `construct` (a test helper) is allowed in the unit tests of count; `mob` is not
    let got = fixture(
        &["count", "construct", "mob"],
        &[
            ("src/count.rs", &fixture_file("test_module.rs")),
            ("src/construct.rs", ""),
            ("src/mob.rs", ""),
        ],
    );
    assert_eq!(
        got,
        [
            "src/count.rs:8: count uses mob (`crate::mob::Mob`), a layer it may not use (in a #[cfg(test)] module)",
            "src/count.rs:9: count uses mob (`super::super::mob::scene`), a layer it may not use (in a #[cfg(test)] module)",
        ]
    );
}

#[test]
fn the_checker_reports_the_library_using_the_cli() {
    let got = fixture(
        &["search"],
        &[
            ("src/search.rs", &fixture_file("uses_cli.rs")),
            (
                "src/main.rs",
                "mod cli;\nfn main() { catcheck::search::run(); }\n",
            ),
            (
                "src/cli/mod.rs",
                "use catcheck::search;\nuse crate::cli::x;\n",
            ),
        ],
    );
    assert_eq!(
        got,
        ["src/search.rs:2: search uses cli (`crate::cli::args::Cli`), a layer it may not use"]
    );
}

#[test]
fn the_checker_reports_an_unknown_module_and_an_unread_file() {
    let got = fixture(
        &["count", "newthing"],
        &[
            ("src/count.rs", "use crate::newthing::X;\n"),
            ("src/newthing.rs", ""),
            ("src/orphan.rs", "use crate::mob::Mob;\n"),
        ],
    );
    assert_eq!(
        got,
        [
            "src/count.rs:1: `crate::newthing::X` names `newthing`, a module the layer table of \
             tests/it/layers.rs does not know: add it to LAYERS",
            "src/orphan.rs:0: no `mod` declaration reaches this file, so it was not checked",
        ]
    );
}

#[test]
fn the_checker_accepts_what_is_allowed() {
    // down the layers, inside the module, `$crate` in a macro, comments, strings, and another
    // crate's paths are no violation
    let got = fixture(
        &["search", "construct", "hasse"],
        &[
            ("src/search/mod.rs", "pub mod iso;\n"),
            ("src/search/iso.rs", &fixture_file("allowed.rs")),
            ("src/construct.rs", ""),
            ("src/hasse.rs", ""),
        ],
    );
    assert_eq!(got, Vec::<String>::new());
}
