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
//! every `pub` item of a public module: functions with their signatures, types with their
//! public fields and variants, traits with their items, constants, statics, type aliases, the
//! public methods and associated items of inherent `impl` blocks, and the trait `impl`s of the
//! crate's types (`impl Display for TheoryError`). `pub(crate)`, `pub(super)` and `pub(in ..)`
//! are not public. Items under `#[cfg(test)]` are left out; other `cfg` attributes are shown.

use quote::ToTokens;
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

struct Lister {
    lines: Vec<String>,
}

impl Lister {
    fn push(&mut self, attrs: &[syn::Attribute], line: String) {
        let prefix = cfg_of(attrs).unwrap_or_default();
        self.lines.push(format!("{prefix}{line}"));
    }

    /// Lists the items of the module `path` read from `file` (its own items: `items`); `dir` is
    /// the folder of its child modules' files.
    fn module(&mut self, path: &str, items: &[syn::Item], dir: &Path) {
        for item in items {
            self.item(path, item, dir);
        }
    }

    fn item(&mut self, path: &str, item: &syn::Item, dir: &Path) {
        use syn::Item;
        match item {
            Item::Mod(m) => {
                if !is_public(&m.vis) || is_test_only(&m.attrs) {
                    return;
                }
                let child = format!("{path}::{}", m.ident);
                self.push(&m.attrs, format!("mod {child}"));
                match &m.content {
                    Some((_, items)) => self.module(&child, items, &dir.join(m.ident.to_string())),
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
                        let f = parse(&file);
                        self.module(&child, &f.items, &child_dir);
                    }
                }
            }
            Item::Fn(f) if is_public(&f.vis) => {
                self.push(&f.attrs, format!("fn {path}::{}", sig(&f.sig)));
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
            }
            Item::Type(t) if is_public(&t.vis) => self.push(
                &t.attrs,
                format!(
                    "type {path}::{}{} = {}",
                    t.ident,
                    tokens(&t.generics),
                    tokens(&t.ty)
                ),
            ),
            Item::Const(c) if is_public(&c.vis) => self.push(
                &c.attrs,
                format!("const {path}::{}: {}", c.ident, tokens(&c.ty)),
            ),
            Item::Static(s) if is_public(&s.vis) => self.push(
                &s.attrs,
                format!("static {path}::{}: {}", s.ident, tokens(&s.ty)),
            ),
            Item::Use(u) if is_public(&u.vis) => {
                self.push(&u.attrs, format!("use {path}: {}", tokens(&u.tree)))
            }
            Item::Macro(m) if m.attrs.iter().any(|a| a.path().is_ident("macro_export")) => {
                let name = m.ident.as_ref().map(|i| i.to_string()).unwrap_or_default();
                self.push(&m.attrs, format!("macro {name}!"));
            }
            Item::Impl(i) => self.implementation(path, i),
            _ => {}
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
}

fn parse(file: &Path) -> syn::File {
    let text = std::fs::read_to_string(file).unwrap_or_else(|e| panic!("{}: {e}", file.display()));
    syn::parse_file(&text).unwrap_or_else(|e| panic!("{}: {e}", file.display()))
}

/// The public API of the crate whose root is `root` (`src/lib.rs`), as sorted lines.
fn public_api(crate_name: &str, root: &Path) -> Vec<String> {
    let f = parse(root);
    let mut l = Lister { lines: Vec::new() };
    l.module(crate_name, &f.items, root.parent().unwrap());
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
        mod private { pub fn not_listed() {} }
        pub use private::not_listed as listed;
        pub(crate) mod inner { pub fn not_either() {} }
        pub enum E { A, B(u8) }
    "#;
    let f = syn::parse_file(src).unwrap();
    let mut l = Lister { lines: Vec::new() };
    l.module("k", &f.items, Path::new("/nonexistent"));
    l.lines.sort();
    assert_eq!(
        l.lines,
        [
            "enum k::E",
            "field k::a::S.x: u8",
            "fn k::a::S::new () -> S",
            "fn k::a::f (x : u32) -> u32",
            "impl k::a: impl std :: fmt :: Display for S",
            "mod k::a",
            "struct k::a::S",
            "use k: private :: not_listed as listed",
            "variant k::E::A",
            "variant k::E::B (u8)",
        ]
    );
}
