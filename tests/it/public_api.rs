//! The public API of the library and of the kernel, as a list kept in the repository
//! (`docs/public-api/catcheck.txt`, `docs/public-api/catcheck-core.txt`): every item a user of
//! the crate can name, with its signature. A change to the API is a change to that list, so it
//! shows in the diff of the commit that makes it; this test fails while the list and the code
//! disagree, and prints the lines that differ.
//!
//! After an intended change: `CATCHECK_BLESS=1 cargo test --release --test it public_api`
//! rewrites the lists; review the diff and commit it with the change.
//!
//! The list is read from the source with `syn` (no nightly rustdoc is needed): starting at the
//! crate root it follows the `pub mod` declarations (a module that is not `pub` is not part of
//! the API, but what a `pub use` re-exports from it is: the `pub use` line is listed), and lists
//! every `pub` item of a public module, and every item a `pub use` brings out of a module that
//! is not public, under the path a user names it by: functions with their signatures, types with their
//! public fields and variants, traits with their items, constants, statics, type aliases, the
//! public methods and associated items of inherent `impl` blocks, and the trait `impl`s of the
//! crate's types (`impl Display for TheoryError`). `pub(crate)`, `pub(super)` and `pub(in ..)`
//! are not public. Items under `#[cfg(test)]` are left out; other `cfg` attributes are shown.

use quote::ToTokens;
use std::collections::{HashMap, HashSet};
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

/// One line of the list: `kind path signature`.
fn tokens(t: &impl ToTokens) -> String {
    t.to_token_stream().to_string()
}

/// A signature without its `fn` keyword: `name <generics> (inputs) -> output where ...`, with
/// `const`, `async` and `unsafe` in front where present.
fn sig(s: &syn::Signature) -> String {
    let mut out = String::new();
    for (present, word) in [
        (s.constness.is_some(), "const "),
        (s.asyncness.is_some(), "async "),
        (s.unsafety.is_some(), "unsafe "),
    ] {
        if present {
            out.push_str(word);
        }
    }
    let inputs: Vec<String> = s.inputs.iter().map(tokens).collect();
    let _ = write!(
        out,
        "{}{} ({}) {}",
        s.ident,
        tokens(&s.generics),
        inputs.join(", "),
        tokens(&s.output)
    );
    if let Some(w) = &s.generics.where_clause {
        let _ = write!(out, " {}", tokens(w));
    }
    out.trim_end().to_string()
}

fn is_public(v: &syn::Visibility) -> bool {
    matches!(v, syn::Visibility::Public(_))
}

fn cfg_of(attrs: &[syn::Attribute]) -> Option<String> {
    let mut out = Vec::new();
    for a in attrs {
        if a.path().is_ident("cfg") {
            out.push(tokens(&a.meta));
        }
    }
    (!out.is_empty()).then(|| format!("[{}] ", out.join(", ")))
}

fn is_test_only(attrs: &[syn::Attribute]) -> bool {
    attrs.iter().any(|a| {
        a.path().is_ident("cfg") && {
            let t = tokens(&a.meta);
            t == "cfg (test)"
        }
    })
}

fn has_path_attr(attrs: &[syn::Attribute]) -> Option<String> {
    for a in attrs {
        if a.path().is_ident("path") {
            if let syn::Meta::NameValue(nv) = &a.meta {
                if let syn::Expr::Lit(syn::ExprLit {
                    lit: syn::Lit::Str(s),
                    ..
                }) = &nv.value
                {
                    return Some(s.value());
                }
            }
        }
    }
    None
}

/// The lister: the lines of the public items, and what a `pub use` may bring out of a module
/// that is not public.
#[derive(Default)]
struct Lister {
    lines: Vec<String>,
    /// The lines of the `pub` items of modules that are not public, by (module, item name),
    /// written with the item's own path: listed only where a public `pub use` re-exports them.
    hidden: HashMap<(String, String), Vec<String>>,
    /// The `pub use` names: (cfg prefix, the module of the `use`, whether that module is
    /// public, the module the name comes from, the name there (`*`: all), the name here).
    uses: Vec<(String, String, bool, String, String, String)>,
}

/// The name of the type an `impl` block is for (`Budget` of `impl Budget`, `S` of `impl<T> S<T>`).
fn self_name(ty: &syn::Type) -> Option<String> {
    match ty {
        syn::Type::Path(p) => p.path.segments.last().map(|s| s.ident.to_string()),
        _ => None,
    }
}

/// The names a `use` tree brings in: (path segments before the name, name, name here).
fn flatten(
    tree: &syn::UseTree,
    prefix: &mut Vec<String>,
    out: &mut Vec<(Vec<String>, String, String)>,
) {
    match tree {
        syn::UseTree::Path(p) => {
            prefix.push(p.ident.to_string());
            flatten(&p.tree, prefix, out);
            prefix.pop();
        }
        syn::UseTree::Name(n) => {
            out.push((prefix.clone(), n.ident.to_string(), n.ident.to_string()))
        }
        syn::UseTree::Rename(r) => {
            out.push((prefix.clone(), r.ident.to_string(), r.rename.to_string()))
        }
        syn::UseTree::Glob(_) => out.push((prefix.clone(), "*".into(), "*".into())),
        syn::UseTree::Group(g) => {
            for t in &g.items {
                flatten(t, prefix, out);
            }
        }
    }
}

/// The module a `use` path in module `here` of crate `root` names (`crate::`, `self::`,
/// `super::`, or a child module of `here`).
fn resolve(root: &str, here: &str, segments: &[String]) -> String {
    let mut at = here.to_string();
    let mut rest = segments;
    match segments.first().map(String::as_str) {
        Some("crate") => {
            at = root.to_string();
            rest = &segments[1..];
        }
        Some("self") => rest = &segments[1..],
        _ => {}
    }
    for s in rest {
        if s == "super" {
            if let Some((parent, _)) = at.rsplit_once("::") {
                at = parent.to_string();
            }
        } else {
            at = format!("{at}::{s}");
        }
    }
    at
}

impl Lister {
    fn push(&mut self, attrs: &[syn::Attribute], line: String) {
        let prefix = cfg_of(attrs).unwrap_or_default();
        self.lines.push(format!("{prefix}{line}"));
    }

    /// Lists the items of the module `path` read from `file` (its own items: `items`); `dir` is
    /// the folder of its child modules' files. A module that is not `public` keeps the lines of
    /// its `pub` items aside, for the `pub use` lines that re-export them.
    fn module(&mut self, path: &str, items: &[syn::Item], dir: &Path, public: bool) {
        // Types of this module that are not public: their trait impls are not API.
        let private: HashSet<String> = items
            .iter()
            .filter_map(|i| match i {
                syn::Item::Struct(s) if !is_public(&s.vis) => Some(s.ident.to_string()),
                syn::Item::Enum(e) if !is_public(&e.vis) => Some(e.ident.to_string()),
                _ => None,
            })
            .collect();
        for item in items {
            let before = self.lines.len();
            let name = self.item(path, item, dir, public, &private);
            if !public {
                let lines: Vec<String> = self.lines.drain(before..).collect();
                if let Some(name) = name {
                    self.hidden
                        .entry((path.to_string(), name))
                        .or_default()
                        .extend(lines);
                }
            }
        }
    }

    /// Lists `item` of module `path`; returns the name it is listed under (for a module that is
    /// not public: the name a `pub use` would re-export).
    fn item(
        &mut self,
        path: &str,
        item: &syn::Item,
        dir: &Path,
        public: bool,
        private: &HashSet<String>,
    ) -> Option<String> {
        use syn::Item;
        match item {
            Item::Mod(m) => {
                if is_test_only(&m.attrs) {
                    return None;
                }
                let child = format!("{path}::{}", m.ident);
                let child_public = public && is_public(&m.vis);
                if child_public {
                    self.push(&m.attrs, format!("mod {child}"));
                }
                match &m.content {
                    Some((_, items)) => {
                        self.module(&child, items, &dir.join(m.ident.to_string()), child_public)
                    }
                    None => {
                        let (file, child_dir) = match has_path_attr(&m.attrs) {
                            Some(p) => {
                                let f = dir.join(p);
                                let d = f.with_extension("");
                                (f, d)
                            }
                            None => {
                                let name = m.ident.to_string();
                                let flat = dir.join(format!("{name}.rs"));
                                if flat.exists() {
                                    (flat, dir.join(&name))
                                } else {
                                    (dir.join(&name).join("mod.rs"), dir.join(&name))
                                }
                            }
                        };
                        // A module that is not public and has no file here (a string crate
                        // of the lister's own test) has nothing to list.
                        if !child_public && !file.exists() {
                            return None;
                        }
                        let f = parse(&file);
                        self.module(&child, &f.items, &child_dir, child_public);
                    }
                }
                None
            }
            Item::Fn(f) if is_public(&f.vis) => {
                self.push(&f.attrs, format!("fn {path}::{}", sig(&f.sig)));
                Some(f.sig.ident.to_string())
            }
            Item::Struct(s) if is_public(&s.vis) => {
                let name = format!("{path}::{}", s.ident);
                self.push(&s.attrs, format!("struct {name}{}", tokens(&s.generics)));
                for (i, f) in s.fields.iter().enumerate() {
                    if is_public(&f.vis) {
                        let field = f
                            .ident
                            .as_ref()
                            .map(|i| i.to_string())
                            .unwrap_or_else(|| i.to_string());
                        self.push(&f.attrs, format!("field {name}.{field}: {}", tokens(&f.ty)));
                    }
                }
                Some(s.ident.to_string())
            }
            Item::Enum(e) if is_public(&e.vis) => {
                let name = format!("{path}::{}", e.ident);
                self.push(&e.attrs, format!("enum {name}{}", tokens(&e.generics)));
                for v in &e.variants {
                    let mut line = format!("variant {name}::{}", v.ident);
                    if !v.fields.is_empty() {
                        let _ = write!(line, " {}", tokens(&v.fields));
                    }
                    self.push(&v.attrs, line);
                }
                Some(e.ident.to_string())
            }
            Item::Trait(t) if is_public(&t.vis) => {
                let name = format!("{path}::{}", t.ident);
                self.push(&t.attrs, format!("trait {name}{}", tokens(&t.generics)));
                for ti in &t.items {
                    match ti {
                        syn::TraitItem::Fn(f) => {
                            self.push(&f.attrs, format!("fn {name}::{}", sig(&f.sig)))
                        }
                        syn::TraitItem::Type(ty) => {
                            self.push(&ty.attrs, format!("type {name}::{}", ty.ident))
                        }
                        syn::TraitItem::Const(c) => self.push(
                            &c.attrs,
                            format!("const {name}::{}: {}", c.ident, tokens(&c.ty)),
                        ),
                        _ => {}
                    }
                }
                Some(t.ident.to_string())
            }
            Item::Type(t) if is_public(&t.vis) => {
                self.push(
                    &t.attrs,
                    format!(
                        "type {path}::{}{} = {}",
                        t.ident,
                        tokens(&t.generics),
                        tokens(&t.ty)
                    ),
                );
                Some(t.ident.to_string())
            }
            Item::Const(c) if is_public(&c.vis) => {
                self.push(
                    &c.attrs,
                    format!("const {path}::{}: {}", c.ident, tokens(&c.ty)),
                );
                Some(c.ident.to_string())
            }
            Item::Static(s) if is_public(&s.vis) => {
                self.push(
                    &s.attrs,
                    format!("static {path}::{}: {}", s.ident, tokens(&s.ty)),
                );
                Some(s.ident.to_string())
            }
            Item::Use(u) if is_public(&u.vis) => {
                if public {
                    self.push(&u.attrs, format!("use {path}: {}", tokens(&u.tree)));
                }
                let mut names = Vec::new();
                flatten(&u.tree, &mut Vec::new(), &mut names);
                let root = path.split("::").next().unwrap_or(path).to_string();
                let cfg = cfg_of(&u.attrs).unwrap_or_default();
                for (segments, name, here) in names {
                    let from = resolve(&root, path, &segments);
                    self.uses
                        .push((cfg.clone(), path.to_string(), public, from, name, here));
                }
                None
            }
            Item::Macro(m) if m.attrs.iter().any(|a| a.path().is_ident("macro_export")) => {
                let name = m.ident.as_ref().map(|i| i.to_string()).unwrap_or_default();
                self.push(&m.attrs, format!("macro {name}!"));
                None
            }
            Item::Impl(i) => {
                let name = self_name(&i.self_ty);
                if name.as_ref().is_some_and(|n| private.contains(n)) {
                    return None;
                }
                self.implementation(path, i);
                name
            }
            _ => None,
        }
    }

    fn implementation(&mut self, path: &str, i: &syn::ItemImpl) {
        if is_test_only(&i.attrs) {
            return;
        }
        let ty = tokens(&i.self_ty);
        match &i.trait_ {
            Some((bang, tr, _)) => {
                let neg = if bang.is_some() { "!" } else { "" };
                self.push(
                    &i.attrs,
                    format!(
                        "impl {path}: impl{} {neg}{} for {ty}",
                        tokens(&i.generics),
                        tokens(tr)
                    ),
                );
            }
            None => {
                for ii in &i.items {
                    match ii {
                        syn::ImplItem::Fn(f) if is_public(&f.vis) => {
                            self.push(&f.attrs, format!("fn {path}::{ty}::{}", sig(&f.sig)))
                        }
                        syn::ImplItem::Const(c) if is_public(&c.vis) => self.push(
                            &c.attrs,
                            format!("const {path}::{ty}::{}: {}", c.ident, tokens(&c.ty)),
                        ),
                        _ => {}
                    }
                }
            }
        }
    }

    /// The items that the `pub use` lines bring out of modules that are not public, listed
    /// under the path a user names them by (`fn catcheck::gripper::Sim::new`, not the private
    /// `gripper::sim::Sim::new`). Re-exports between private modules are followed first.
    fn re_exports(&mut self) {
        let rename = |lines: &[String], from: &str, name: &str, to: &str, here: &str| {
            lines
                .iter()
                .map(|l| {
                    l.replacen(&format!(" {from}::{name}"), &format!(" {to}::{here}"), 1)
                        .replacen(&format!("impl {from}:"), &format!("impl {to}:"), 1)
                })
                .collect::<Vec<_>>()
        };
        let uses = std::mem::take(&mut self.uses);
        for _ in 0..4 {
            for (_, at, public, from, name, here) in &uses {
                if *public || name == "*" {
                    continue;
                }
                if let Some(lines) = self.hidden.get(&(from.clone(), name.clone())).cloned() {
                    let moved = rename(&lines, from, name, at, here);
                    let slot = self.hidden.entry((at.clone(), here.clone())).or_default();
                    for l in moved {
                        if !slot.contains(&l) {
                            slot.push(l);
                        }
                    }
                }
            }
        }
        for (cfg, at, public, from, name, here) in &uses {
            if !*public {
                continue;
            }
            let keys: Vec<(String, String)> = if name == "*" {
                self.hidden
                    .keys()
                    .filter(|(m, _)| m == from)
                    .cloned()
                    .collect()
            } else {
                vec![(from.clone(), name.clone())]
            };
            for key in keys {
                let Some(lines) = self.hidden.get(&key) else {
                    continue;
                };
                let here = if name == "*" { &key.1 } else { here };
                for l in rename(lines, from, &key.1, at, here) {
                    self.lines.push(format!("{cfg}{l}"));
                }
            }
        }
    }
}

fn parse(file: &Path) -> syn::File {
    let text = std::fs::read_to_string(file).unwrap_or_else(|e| panic!("{}: {e}", file.display()));
    syn::parse_file(&text).unwrap_or_else(|e| panic!("{}: {e}", file.display()))
}

/// The public API of the crate whose root is `root` (`src/lib.rs`), as sorted lines.
fn public_api(crate_name: &str, root: &Path) -> Vec<String> {
    let f = parse(root);
    let mut l = Lister::default();
    l.module(crate_name, &f.items, root.parent().unwrap(), true);
    l.re_exports();
    l.lines.sort();
    l.lines.dedup();
    l.lines
}

fn check(crate_name: &str, root: &str, list: &str) {
    let repo = PathBuf::from(env!("CARGO_MANIFEST_DIR"));
    let api = public_api(crate_name, &repo.join(root));
    let mut text = String::new();
    let fns = api
        .iter()
        .filter(|l| l.starts_with("fn ") || l.contains("] fn "))
        .count();
    let _ = writeln!(
        text,
        "# The public API of {crate_name}: {} items, {fns} functions. Checked by tests/it/public_api.rs;",
        api.len()
    );
    let _ = writeln!(
        text,
        "# CATCHECK_BLESS=1 cargo test --release --test it public_api rewrites it."
    );
    for line in &api {
        text.push_str(line);
        text.push('\n');
    }
    let path = repo.join(list);
    if std::env::var_os("CATCHECK_BLESS").is_some() {
        std::fs::create_dir_all(path.parent().unwrap()).unwrap();
        std::fs::write(&path, &text).unwrap();
        return;
    }
    let old = std::fs::read_to_string(&path).unwrap_or_default();
    if old != text {
        let old_lines: std::collections::BTreeSet<&str> = old.lines().skip(2).collect();
        let new_lines: std::collections::BTreeSet<&str> = text.lines().skip(2).collect();
        let mut diff = String::new();
        for l in old_lines.difference(&new_lines) {
            let _ = writeln!(diff, "- {l}");
        }
        for l in new_lines.difference(&old_lines) {
            let _ = writeln!(diff, "+ {l}");
        }
        panic!(
            "the public API of {crate_name} differs from {list} (an API change must update the list: \
             CATCHECK_BLESS=1 cargo test --release --test it public_api):\n{diff}"
        );
    }
}

#[test]
fn the_library_api_is_the_committed_list() {
    check("catcheck", "src/lib.rs", "docs/public-api/catcheck.txt");
}

#[test]
fn the_kernel_api_is_the_committed_list() {
    check(
        "catcheck_core",
        "crates/catcheck-core/src/lib.rs",
        "docs/public-api/catcheck-core.txt",
    );
}

#[test]
fn the_lister_sees_what_it_claims() {
    // A small crate in a string: what is listed and what is not.
    let src = r#"
        pub mod a { pub fn f(x: u32) -> u32 { x } pub(crate) fn g() {} fn h() {}
            pub struct S { pub x: u8, y: u8 } impl S { pub fn new() -> S { S { x: 0, y: 0 } } fn p() {} }
            impl std::fmt::Display for S { fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result { Ok(()) } }
            #[cfg(test)] pub mod t { pub fn hidden() {} }
        }
        mod private { pub fn f2() {} pub struct P; impl P { pub fn m(&self) {} } fn hidden() {} }
        pub use private::f2 as listed;
        pub use self::private::P;
        mod under { pub(crate) struct Q; impl From<u8> for Q { fn from(_: u8) -> Q { Q } } }
        pub(crate) mod inner { pub fn not_either() {} }
        pub enum E { A, B(u8) }
    "#;
    let f = syn::parse_file(src).unwrap();
    let mut l = Lister::default();
    l.module("k", &f.items, Path::new("/nonexistent"), true);
    l.re_exports();
    l.lines.sort();
    assert_eq!(
        l.lines,
        [
            "enum k::E",
            "field k::a::S.x: u8",
            "fn k::P::m (& self)",
            "fn k::a::S::new () -> S",
            "fn k::a::f (x : u32) -> u32",
            "fn k::listed ()",
            "impl k::a: impl std :: fmt :: Display for S",
            "mod k::a",
            "struct k::P",
            "struct k::a::S",
            "use k: private :: f2 as listed",
            "use k: self :: private :: P",
            "variant k::E::A",
            "variant k::E::B (u8)",
        ]
    );
}
