//! The layering of ARCHITECTURE.md, checked on the source: every module of the library refers
//! (through `crate::...`) only to the modules below it, so that the module graph has no cycle
//! and "the basic reader knows nothing of mob" stays true. The crate graph enforces the kernel's
//! separation by itself; this test enforces the layers inside the `catcheck` library, which the
//! compiler does not.
//!
//! Comment lines are skipped (a doc may name a module above it), and so is everything from a
//! file's first `#[cfg(test)]` on (unit tests may use higher layers to build their inputs).

use std::collections::BTreeSet;
use std::path::{Path, PathBuf};

/// Each top-level module of the library and the modules it may use.
const LAYERS: &[(&str, &[&str])] = &[
    ("construct", &["core"]),
    ("theory", &["core", "budget"]),
    ("check", &["core", "theory"]),
    ("hasse", &["core"]),
    ("chart", &[]),
    ("progress", &[]),
    ("budget", &[]),
    ("output", &[]),
    ("status", &["progress", "output"]),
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
            "search",
            "universal",
        ],
    ),
    ("gripper", &["count", "chart", "output", "budget"]),
    ("universal", &["core", "budget"]),
];

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// The Rust files of module `m` (`src/m.rs` or every file under `src/m/`).
fn files_of(m: &str) -> Vec<PathBuf> {
    let single = root().join("src").join(format!("{m}.rs"));
    if single.is_file() {
        return vec![single];
    }
    let mut out = Vec::new();
    let mut stack = vec![root().join("src").join(m)];
    while let Some(d) = stack.pop() {
        for e in std::fs::read_dir(&d).unwrap_or_else(|e| panic!("{}: {e}", d.display())) {
            let p = e.unwrap().path();
            if p.is_dir() {
                stack.push(p);
            } else if p.extension().is_some_and(|x| x == "rs") {
                out.push(p);
            }
        }
    }
    out.sort();
    out
}

/// The modules that the code (not the comments, not the unit tests) of `path` refers to as
/// `crate::NAME`, each with the first line that does.
fn uses(path: &Path) -> Vec<(String, usize)> {
    let text = std::fs::read_to_string(path).unwrap();
    let mut seen = BTreeSet::new();
    let mut out = Vec::new();
    for (i, line) in text.lines().enumerate() {
        let t = line.trim_start();
        if t.starts_with("#[cfg(test)]") {
            break;
        }
        if t.starts_with("//") {
            continue;
        }
        let mut rest = t;
        while let Some(k) = rest.find("crate::") {
            let after = &rest[k + "crate::".len()..];
            let name: String = after
                .chars()
                .take_while(|c| c.is_ascii_alphanumeric() || *c == '_')
                .collect();
            // `$crate::` in a macro, or an identifier ending in `crate` (`catcheck_crate::`),
            // is not a reference to this crate's modules
            let before = rest[..k].chars().last();
            let own =
                !matches!(before, Some(c) if c == '$' || c.is_ascii_alphanumeric() || c == '_');
            let len = name.len();
            if own && !name.is_empty() && seen.insert(name.clone()) {
                out.push((name, i + 1));
            }
            rest = &after[len..];
        }
    }
    out
}

#[test]
fn every_library_module_uses_only_the_layers_below_it() {
    let known: BTreeSet<&str> = LAYERS.iter().map(|(m, _)| *m).collect();
    let mut bad = Vec::new();
    for (m, allowed) in LAYERS {
        let files = files_of(m);
        assert!(!files.is_empty(), "module {m} has no source files");
        for f in files {
            for (used, line) in uses(&f) {
                if used == *m || allowed.contains(&used.as_str()) {
                    continue;
                }
                bad.push(format!(
                    "{}:{line}: {m} uses crate::{used}{}",
                    f.strip_prefix(root()).unwrap().display(),
                    if known.contains(used.as_str()) {
                        " (a layer it may not use)"
                    } else {
                        " (a module this test does not know: add it to LAYERS)"
                    }
                ));
            }
        }
    }
    assert!(bad.is_empty(), "layering broken:\n{}", bad.join("\n"));
}

#[test]
fn every_library_module_is_in_the_layer_table() {
    let lib = std::fs::read_to_string(root().join("src/lib.rs")).unwrap();
    let declared: Vec<&str> = lib
        .lines()
        .filter_map(|l| l.trim().strip_prefix("pub mod "))
        .map(|l| l.trim_end_matches(';'))
        .collect();
    assert!(declared.len() >= 10, "{declared:?}");
    for m in declared {
        assert!(
            LAYERS.iter().any(|(n, _)| *n == m),
            "src/lib.rs declares `pub mod {m}`, which the layer table of tests/it/layers.rs lacks"
        );
    }
}

#[test]
fn the_kernel_depends_on_no_other_part_of_catcheck() {
    let toml = std::fs::read_to_string(root().join("crates/catcheck-core/Cargo.toml")).unwrap();
    let deps = toml
        .split("[dependencies]")
        .nth(1)
        .expect("a [dependencies] table")
        .split("\n[")
        .next()
        .unwrap();
    let names: Vec<&str> = deps
        .lines()
        .map(str::trim)
        .filter(|l| !l.is_empty() && !l.starts_with('#'))
        .filter_map(|l| l.split(['=', ' ']).next())
        .collect();
    assert!(!names.is_empty());
    for n in &names {
        assert!(
            ["num-bigint", "bitvec", "serde_json", "serde"].contains(n),
            "the kernel depends on {n}: its README must say why, and this list must name it"
        );
    }
    // and no kernel source names the library
    let mut stack = vec![root().join("crates/catcheck-core/src")];
    while let Some(d) = stack.pop() {
        for e in std::fs::read_dir(&d).unwrap() {
            let p = e.unwrap().path();
            if p.is_dir() {
                stack.push(p);
            } else {
                let t = std::fs::read_to_string(&p).unwrap();
                for (i, l) in t.lines().enumerate() {
                    let code = l.trim_start();
                    assert!(
                        code.starts_with("//") || !code.contains("catcheck::"),
                        "{}:{}: the kernel refers to the library",
                        p.display(),
                        i + 1
                    );
                }
            }
        }
    }
}

#[test]
fn the_scanner_sees_a_reference() {
    // the scanner itself: a reference in code is found, one in a comment or after the unit-test
    // marker is not
    let dir = std::env::temp_dir().join(format!("catcheck-layers-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let f = dir.join("x.rs");
    std::fs::write(
        &f,
        "//! crate::mob in a doc\nuse crate::search::iso;\nfn f() { crate::hasse::covers(p); $crate::x; }\n#[cfg(test)]\nuse crate::mob;\n",
    )
    .unwrap();
    let got: Vec<String> = uses(&f).into_iter().map(|(m, _)| m).collect();
    assert_eq!(got, ["search", "hasse"]);
}
