//! How every input file of the repository reads, compared with a committed snapshot
//! (`tests/snapshots/reader.txt`), so that a change to the JSON readers (the theory reader
//! and the kernel's certificate verifier) cannot change what any file reads as without this
//! test saying which file and how.
//!
//! For every file of `theories/`, `tests/data/`, `fuzz/seeds/` and `fuzz/regressions/`, and for
//! a fixed set of mutations of each (truncations, one byte removed, one byte doubled), the
//! snapshot holds one line per reader: the theory reader's result (a digest of the entries read,
//! or the exact error message), the certificate verifier's result (the claim, or the exact
//! rejection), and the kernel entry reader's result on each entry of a theory file. It also holds
//! the verdict of the certificates the library writes for the identity witnesses of every
//! category of the theory files, and of the same mutations of them.
//!
//! Regenerate (only when a change of behaviour is intended, and say so in the commit):
//! `CATCHECK_UPDATE_SNAPSHOT=1 cargo test --release --test it reader_snapshot::`.

use catcheck::core::certificate::read_entry;
use catcheck::core::certificate::Claim;
use catcheck::core::explicit::FiniteCategory;
use catcheck::core::functor::{EquivalenceWitness, Functor, IsoWitness, NaturalTransformation};
use catcheck::core::thin_functor::MonotoneMap;
use catcheck::core::{AnyCategory, CategoryRef};
use catcheck::search::certificate::{certificate, verify, Witness};
use catcheck::theory::{parse_str_within, Body};
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

fn root() -> &'static Path {
    Path::new(env!("CARGO_MANIFEST_DIR"))
}

/// Every file under `dir`, recursively, in a fixed order.
fn files_under(dir: &Path, out: &mut Vec<PathBuf>) {
    let Ok(entries) = std::fs::read_dir(dir) else {
        return;
    };
    let mut paths: Vec<PathBuf> = entries.map(|e| e.unwrap().path()).collect();
    paths.sort();
    for p in paths {
        if p.is_dir() {
            files_under(&p, out);
        } else {
            out.push(p);
        }
    }
}

/// FNV-1a, 64 bits: a digest that is the same on every run and machine.
fn digest(s: &str) -> String {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for b in s.bytes() {
        h ^= u64::from(b);
        h = h.wrapping_mul(0x0100_0000_01b3);
    }
    format!("{h:016x}")
}

/// Everything read of an explicit category: names, ends, identities and every composite.
fn render_explicit(c: &FiniteCategory, out: &mut String) {
    for x in c.objects() {
        let _ = write!(out, "o{}={:?};", x.index(), c.object_name(x));
    }
    for a in c.arrows() {
        let _ = write!(
            out,
            "a{}={:?}:{}->{};",
            a.index(),
            c.arrow_name(a),
            c.dom(a).index(),
            c.cod(a).index()
        );
    }
    for x in c.objects() {
        let _ = write!(out, "id{}={};", x.index(), c.identity(x).index());
    }
    for g in c.arrows() {
        for (f, h) in c.row(g) {
            let _ = write!(
                out,
                "{}.{}={:?};",
                g.index(),
                f.index(),
                h.map(|h| h.index())
            );
        }
    }
}

fn render_category(c: CategoryRef<'_>, out: &mut String) {
    match c {
        CategoryRef::Explicit(c) => render_explicit(c, out),
        CategoryRef::Thin(p) => {
            for x in p.objects() {
                let _ = write!(out, "o{}={:?};", x.index(), p.object_name(x));
            }
            for &(a, b) in p.generating_edges() {
                let _ = write!(out, "{}<{};", a.index(), b.index());
            }
        }
    }
}

/// The theory reader's result on `text`: per entry its name, kind, path and a digest of what
/// was read, or the exact error.
fn theory_line(text: &str, kinds: &catcheck::theory::Kinds) -> String {
    match parse_str_within(text, "FILE", kinds, &catcheck::budget::Budget::unlimited()) {
        Err(e) => format!("error {:?}: {e}", e.kind),
        Ok(t) => {
            let mut s = String::from("ok");
            for e in &t.entries {
                let mut body = String::new();
                match &e.body {
                    Body::Category(c) => {
                        render_explicit(&c.category, &mut body);
                        let mut paths: Vec<_> = c
                            .composite_paths
                            .iter()
                            .map(|((g, f), p)| (g.index(), f.index(), p.clone()))
                            .collect();
                        paths.sort();
                        let _ = write!(body, "{paths:?}{:?}", c.table);
                    }
                    Body::Thin(_) => render_category(e.view().unwrap(), &mut body),
                    Body::Functor(f) => {
                        let _ = write!(body, "{f:?}");
                    }
                    Body::Natural(n) => {
                        let _ = write!(body, "{n:?}");
                    }
                    other => {
                        let _ = write!(body, "{other:?}");
                        if let Some(v) = e.view() {
                            render_category(v, &mut body);
                        }
                    }
                }
                let _ = write!(
                    s,
                    " | {} {} {} {:?} {}",
                    e.name,
                    e.kind(),
                    e.path,
                    e.description,
                    digest(&body)
                );
            }
            s
        }
    }
}

/// The certificate verifier's result on `text`.
fn cert_line(text: &str) -> String {
    match verify(text) {
        Ok(v) => format!("ok {:?} {}", v.claim, v.kind),
        Err(e) => format!("error {e}"),
    }
}

/// The kernel entry reader's result on each entry of a theory file (JSON with `entries`).
fn kernel_entry_lines(text: &str, out: &mut Vec<String>) {
    let Ok(v) = serde_json::from_str::<serde_json::Value>(text) else {
        return;
    };
    let Some(entries) = v.get("entries").and_then(|e| e.as_array()) else {
        return;
    };
    for (i, e) in entries.iter().enumerate() {
        let line = match read_entry(e) {
            Ok((name, c)) => {
                let mut body = String::new();
                render_category(c.view(), &mut body);
                format!("ok {name} {} {}", c.kind(), digest(&body))
            }
            Err(e) => format!("error {e}"),
        };
        out.push(format!("  kernel entries[{i}]: {line}"));
    }
}

/// Mutations of `text`: truncated at 8 places, one byte removed at 8 places, one byte doubled
/// at 8 places (at char boundaries, so that each stays UTF-8).
fn mutations(text: &str) -> Vec<(String, String)> {
    let n = text.len();
    let mut out = Vec::new();
    if n == 0 {
        return out;
    }
    let at = |k: usize| {
        let mut p = (n * k / 9).min(n - 1);
        while !text.is_char_boundary(p) {
            p -= 1;
        }
        p
    };
    for k in 1..=8 {
        let p = at(k);
        let next = text[p..].chars().next().map_or(0, char::len_utf8);
        out.push((format!("truncate@{p}"), text[..p].to_string()));
        out.push((
            format!("remove@{p}"),
            format!("{}{}", &text[..p], &text[p + next..]),
        ));
        out.push((
            format!("double@{p}"),
            format!("{}{}", &text[..p + next], &text[p..]),
        ));
    }
    out
}

/// The certificates of the identity witnesses of a category (each claim it can make).
fn identity_certificates(c: CategoryRef<'_>) -> Vec<(&'static str, String)> {
    match c {
        CategoryRef::Explicit(c) => {
            let id = Functor::identity(c);
            let ids = NaturalTransformation {
                components: c.objects().map(|x| c.identity(x)).collect(),
            };
            let iso = IsoWitness {
                forward: id.clone(),
                backward: id.clone(),
            };
            let eq = EquivalenceWitness {
                forward: id.clone(),
                backward: id.clone(),
                unit: ids.clone(),
                counit: ids,
            };
            let any = AnyCategory::Explicit(c.clone());
            vec![
                ("iso", certificate(&any, &any, &Witness::Iso(&iso))),
                (
                    "equivalence",
                    certificate(&any, &any, &Witness::Equivalence(&eq)),
                ),
                ("functor", certificate(&any, &any, &Witness::Functor(&id))),
            ]
            .into_iter()
            .map(|(k, v)| (k, v.to_string()))
            .collect()
        }
        CategoryRef::Thin(p) => {
            let id = MonotoneMap {
                objects: p.objects().collect(),
            };
            let any = AnyCategory::Thin(p.clone());
            vec![
                (
                    "thin iso",
                    certificate(&any, &any, &Witness::Thin(Claim::Isomorphism, &id, &id)),
                ),
                (
                    "thin equivalence",
                    certificate(&any, &any, &Witness::Thin(Claim::Equivalence, &id, &id)),
                ),
                ("monotone", certificate(&any, &any, &Witness::Monotone(&id))),
            ]
            .into_iter()
            .map(|(k, v)| (k, v.to_string()))
            .collect()
        }
    }
}

/// The snapshot as this build reads the files.
fn snapshot() -> String {
    let kinds = catcheck::mob::kinds();
    let mut files = Vec::new();
    for dir in ["theories", "tests/data", "fuzz/seeds", "fuzz/regressions"] {
        files_under(&root().join(dir), &mut files);
    }
    let mut lines = Vec::new();
    for path in files {
        let rel = path.strip_prefix(root()).unwrap().display().to_string();
        let bytes = std::fs::read(&path).unwrap();
        let Ok(text) = String::from_utf8(bytes) else {
            lines.push(format!("{rel}: not UTF-8"));
            continue;
        };
        lines.push(rel.clone());
        lines.push(format!("  theory: {}", theory_line(&text, &kinds)));
        lines.push(format!("  certificate: {}", cert_line(&text)));
        kernel_entry_lines(&text, &mut lines);
        for (m, t) in mutations(&text) {
            lines.push(format!("  {m} theory: {}", theory_line(&t, &kinds)));
            lines.push(format!("  {m} certificate: {}", cert_line(&t)));
        }
        // The certificates of the identity witnesses of each (small) category of the file.
        if let Ok(t) = parse_str_within(
            &text,
            "FILE",
            &kinds,
            &catcheck::budget::Budget::unlimited(),
        ) {
            for e in &t.entries {
                let Some(c) = e.view() else { continue };
                if c.n_objects() > 200 {
                    continue;
                }
                for (claim, cert) in identity_certificates(c) {
                    lines.push(format!("  {} {claim}: {}", e.name, cert_line(&cert)));
                    for (m, t) in mutations(&cert) {
                        lines.push(format!("  {} {claim} {m}: {}", e.name, cert_line(&t)));
                    }
                }
            }
        }
    }
    lines.push(String::new());
    lines.join("\n")
}

#[test]
fn every_file_reads_as_the_snapshot_says() {
    let now = snapshot();
    let path = root().join("tests/snapshots/reader.txt");
    std::fs::create_dir_all(path.parent().unwrap()).unwrap();
    if std::env::var_os("CATCHECK_UPDATE_SNAPSHOT").is_some() {
        std::fs::write(&path, &now).unwrap();
        return;
    }
    let then = std::fs::read_to_string(&path).expect("tests/snapshots/reader.txt");
    let (a, b): (Vec<&str>, Vec<&str>) = (then.lines().collect(), now.lines().collect());
    // The first line that differs, with the file it belongs to.
    for (i, (x, y)) in a.iter().zip(&b).enumerate() {
        if x != y {
            let file = a[..=i].iter().rev().find(|l| !l.starts_with(' ')).unwrap();
            panic!("{file}: line {}\n  snapshot: {x}\n  now:      {y}", i + 1);
        }
    }
    assert_eq!(
        a.len(),
        b.len(),
        "the snapshot and this build read a different number of lines"
    );
}
