//! Every reference to a Markdown file in the repository resolves, and every heading anchor in a
//! link to one names a heading that exists.
//!
//! The files read are the tracked ones (and new ones git does not ignore) ending in `.rs`, `.md`,
//! `.toml`, `.json`, `.txt` or `.py`, and the CI script `.ci/run`; without git, a walk of the tree
//! that skips `target/` and `.git/`. A reference is any path ending in `.md` (`docs/semantics.md`,
//! `../GUIDE.md`, a Markdown link `[text](GUIDE.md#conventions)`); it resolves when the file exists
//! relative to the folder of the file that names it or to the top of the repository. URLs are
//! skipped. An anchor (`#the-height-unit`, or `(#anchor)` inside a Markdown file) must be the
//! GitHub slug of a heading of the target: lower case, punctuation removed, spaces turned into
//! hyphens, `-1`, `-2`, ... appended to repeated headings; lines inside code fences are not
//! headings. A citation of numbered sections after a reference (`docs/semantics.md section 3`,
//! `sections 3 and 4`) must name sections the target numbers (`## 3. ...`).
//!
//! This file itself is read for its comments only, so that the examples in its string literals
//! are not taken for references.

use std::collections::HashMap;
use std::path::{Component, Path, PathBuf};

const EXTENSIONS: [&str; 6] = ["rs", "md", "toml", "json", "txt", "py"];

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// The files to read, relative to the root, sorted.
fn files() -> Vec<PathBuf> {
    let root = root();
    let out = std::process::Command::new("git")
        .args([
            "ls-files",
            "-z",
            "--cached",
            "--others",
            "--exclude-standard",
        ])
        .current_dir(&root)
        .output();
    let mut v: Vec<PathBuf> = match out {
        Ok(o) if o.status.success() => o
            .stdout
            .split(|&b| b == 0)
            .filter(|s| !s.is_empty())
            .map(|s| PathBuf::from(String::from_utf8_lossy(s).into_owned()))
            .collect(),
        _ => {
            let mut v = Vec::new();
            walk(&root, Path::new(""), &mut v);
            v
        }
    };
    v.retain(|p| wanted(p) && root.join(p).is_file());
    v.sort();
    v.dedup();
    v
}

fn wanted(p: &Path) -> bool {
    p == Path::new(".ci/run")
        || p.extension()
            .and_then(|e| e.to_str())
            .is_some_and(|e| EXTENSIONS.contains(&e))
}

fn walk(root: &Path, rel: &Path, out: &mut Vec<PathBuf>) {
    let Ok(entries) = std::fs::read_dir(root.join(rel)) else {
        return;
    };
    for e in entries.flatten() {
        let name = e.file_name();
        let r = rel.join(&name);
        if r == Path::new("target") || r == Path::new(".git") || r == Path::new("fuzz/target") {
            continue;
        }
        if e.path().is_dir() {
            walk(root, &r, out);
        } else {
            out.push(r);
        }
    }
}

/// A reference found in a line: the path as written, the anchor after it, if any, and the
/// numbered sections it cites (`docs/semantics.md section 3`, `sections 3 and 4`).
#[derive(Debug, PartialEq)]
struct Reference {
    path: String,
    anchor: Option<String>,
    sections: Vec<u32>,
}

/// The section numbers cited right after a reference: ` section 3`, ` sections 1 and 2`.
fn cited_sections(rest: &str) -> Vec<u32> {
    let rest = rest.trim_start_matches(',');
    let Some(list) = rest
        .strip_prefix(" sections ")
        .or_else(|| rest.strip_prefix(" section "))
    else {
        return Vec::new();
    };
    let mut out = Vec::new();
    for word in list.split(' ') {
        let word = word.trim_end_matches([',', '.', ')', ';', ':']);
        match word.parse::<u32>() {
            Ok(n) => out.push(n),
            Err(_) if word == "and" || word.is_empty() => {}
            Err(_) => break,
        }
    }
    out
}

fn is_path_char(c: char) -> bool {
    c.is_ascii_alphanumeric() || matches!(c, '_' | '.' | '/' | '-')
}

fn is_anchor_char(c: char) -> bool {
    c.is_alphanumeric() || matches!(c, '_' | '-')
}

/// Every `*.md` path in `line`, with its anchor; and, in a Markdown file, the anchors of links
/// to the same file (`](#anchor)`), as references with an empty path.
fn references(line: &str, markdown: bool) -> Vec<Reference> {
    let chars: Vec<char> = line.chars().collect();
    let mut out = Vec::new();
    let mut i = 0;
    while i + 3 <= chars.len() {
        let ends_md = chars[i] == '.' && chars[i + 1] == 'm' && chars[i + 2] == 'd';
        let after = chars.get(i + 3).copied();
        if !ends_md || after.is_some_and(|c| c.is_ascii_alphanumeric() || c == '_') {
            i += 1;
            continue;
        }
        let mut start = i;
        while start > 0 && is_path_char(chars[start - 1]) {
            start -= 1;
        }
        let path: String = chars[start..i + 3].iter().collect();
        let before: String = chars[..start].iter().collect();
        let mut end = i + 3;
        let mut anchor = None;
        if after == Some('#') {
            let mut j = end + 1;
            while j < chars.len() && is_anchor_char(chars[j]) {
                j += 1;
            }
            anchor = Some(chars[end + 1..j].iter().collect::<String>());
            end = j;
        }
        let stem = path.trim_start_matches(['.', '/']);
        let url = before.ends_with("://") || before.ends_with(':') || path.contains("//");
        if stem.len() > 3 && !url {
            let rest: String = chars[end..].iter().collect();
            let sections = cited_sections(&rest);
            out.push(Reference {
                path,
                anchor,
                sections,
            });
        }
        i = end;
    }
    if markdown {
        let mut rest = line;
        while let Some(k) = rest.find("](#") {
            let tail = &rest[k + 3..];
            let a: String = tail.chars().take_while(|&c| is_anchor_char(c)).collect();
            out.push(Reference {
                path: String::new(),
                anchor: Some(a),
                sections: Vec::new(),
            });
            rest = tail;
        }
    }
    out
}

/// `a/b/../c` → `a/c`, lexically.
fn normalise(p: &Path) -> PathBuf {
    let mut out = PathBuf::new();
    for c in p.components() {
        match c {
            Component::ParentDir => {
                out.pop();
            }
            Component::CurDir => {}
            other => out.push(other),
        }
    }
    out
}

/// The file a reference names, relative to the root: first relative to the folder of the file
/// that names it, then to the root.
fn resolve(from: &Path, target: &str) -> Option<PathBuf> {
    let root = root();
    let dir = from.parent().unwrap_or(Path::new(""));
    [normalise(&dir.join(target)), normalise(Path::new(target))]
        .into_iter()
        .find(|p| !p.as_os_str().is_empty() && root.join(p).is_file())
}

/// GitHub's anchor for a heading's text.
fn slug(text: &str) -> String {
    text.trim()
        .to_lowercase()
        .chars()
        .filter(|&c| c.is_alphanumeric() || matches!(c, ' ' | '-' | '_'))
        .map(|c| if c == ' ' { '-' } else { c })
        .collect()
}

/// The anchors of the headings of a Markdown text, with GitHub's suffixes for repeats.
fn anchors(text: &str) -> Vec<String> {
    let mut seen: HashMap<String, usize> = HashMap::new();
    let mut out = Vec::new();
    let mut fence = false;
    for line in text.lines() {
        let t = line.trim_start();
        if t.starts_with("```") || t.starts_with("~~~") {
            fence = !fence;
            continue;
        }
        if fence || line.starts_with("    ") {
            continue;
        }
        let hashes = t.chars().take_while(|&c| c == '#').count();
        if !(1..=6).contains(&hashes) || !t[hashes..].starts_with(' ') {
            continue;
        }
        let s = slug(t[hashes..].trim().trim_end_matches('#'));
        let n = seen.entry(s.clone()).or_insert(0);
        out.push(if *n == 0 {
            s.clone()
        } else {
            format!("{s}-{n}")
        });
        *n += 1;
    }
    out
}

/// The numbers of the numbered headings (`## 3. Categories of mobility`) of a Markdown text.
fn numbered_sections(text: &str) -> Vec<u32> {
    let mut fence = false;
    let mut out = Vec::new();
    for line in text.lines() {
        if line.trim_start().starts_with("```") {
            fence = !fence;
            continue;
        }
        let Some(rest) = line.strip_prefix("## ") else {
            continue;
        };
        if fence {
            continue;
        }
        if let Some((n, _)) = rest.split_once(". ") {
            if let Ok(n) = n.parse() {
                out.push(n);
            }
        }
    }
    out
}

/// The lines of a file that are searched: all of them, or the comments only for this file.
fn searched_lines(rel: &Path, text: &str) -> Vec<(usize, String)> {
    let own = rel == Path::new("tests/it/doc_links.rs");
    text.lines()
        .enumerate()
        .filter_map(|(k, l)| {
            if !own {
                return Some((k + 1, l.to_string()));
            }
            l.trim_start()
                .starts_with("//")
                .then(|| (k + 1, l.to_string()))
        })
        .collect()
}

#[test]
fn every_markdown_reference_resolves() {
    let root = root();
    let files = files();
    assert!(
        files.iter().any(|f| f == Path::new("README.md")),
        "the file list does not contain README.md: {files:?}"
    );
    let mut anchor_cache: HashMap<PathBuf, Vec<String>> = HashMap::new();
    let mut dangling = Vec::new();
    let mut checked = 0;
    for rel in &files {
        let Ok(text) = std::fs::read_to_string(root.join(rel)) else {
            continue;
        };
        let markdown = rel.extension().is_some_and(|e| e == "md");
        for (n, line) in searched_lines(rel, &text) {
            for r in references(&line, markdown) {
                checked += 1;
                let target = if r.path.is_empty() {
                    Some(rel.clone())
                } else {
                    resolve(rel, &r.path)
                };
                let Some(target) = target else {
                    dangling.push(format!(
                        "{}:{n} -> {} (no such file)",
                        rel.display(),
                        r.path
                    ));
                    continue;
                };
                if !r.sections.is_empty() {
                    let text = std::fs::read_to_string(root.join(&target)).unwrap_or_default();
                    let have = numbered_sections(&text);
                    for s in &r.sections {
                        if !have.contains(s) {
                            dangling.push(format!(
                                "{}:{n} -> {} section {s} (no section {s} in {})",
                                rel.display(),
                                r.path,
                                target.display()
                            ));
                        }
                    }
                }
                let Some(a) = r.anchor.as_deref() else {
                    continue;
                };
                let heads = anchor_cache.entry(target.clone()).or_insert_with(|| {
                    anchors(&std::fs::read_to_string(root.join(&target)).unwrap_or_default())
                });
                if a.is_empty() || !heads.iter().any(|h| h == a) {
                    dangling.push(format!(
                        "{}:{n} -> {}#{a} (no heading with that anchor in {})",
                        rel.display(),
                        r.path,
                        target.display()
                    ));
                }
            }
        }
    }
    assert!(
        checked > 50,
        "only {checked} references found: is the scan broken?"
    );
    assert!(
        dangling.is_empty(),
        "{} dangling references:\n{}",
        dangling.len(),
        dangling.join("\n")
    );
}

#[test]
fn references_are_found_as_written() {
    let r = references(
        "see [the guide](GUIDE.md#the-height-unit) and docs/semantics.md.",
        true,
    );
    assert_eq!(
        r,
        vec![
            Reference {
                path: "GUIDE.md".into(),
                anchor: Some("the-height-unit".into()),
                sections: vec![]
            },
            Reference {
                path: "docs/semantics.md".into(),
                anchor: None,
                sections: vec![]
            },
        ]
    );
    assert_eq!(
        references("`../GUIDE.md`, crates/catcheck-core/README.md", false).len(),
        2
    );
    assert!(references("https://github.com/o/r/blob/main/README.md", false).is_empty());
    assert!(references("every `*.md` file, a .md suffix, x.mdx", false).is_empty());
    assert_eq!(
        references("[up](#conventions)", true),
        vec![Reference {
            path: String::new(),
            anchor: Some("conventions".into()),
            sections: vec![]
        }]
    );
    let cite = |s: &str| {
        references(s, false)
            .into_iter()
            .map(|r| r.sections)
            .collect::<Vec<_>>()
    };
    assert_eq!(cite("(docs/semantics.md section 4)."), vec![vec![4]]);
    assert_eq!(
        cite("docs/semantics.md sections 3 and 4: x"),
        vec![vec![3, 4]]
    );
    assert_eq!(
        cite("docs/semantics.md sections 1 and 2."),
        vec![vec![1, 2]]
    );
    assert_eq!(cite("docs/semantics.md states it"), vec![Vec::<u32>::new()]);
}

#[test]
fn numbered_sections_are_read() {
    let text = "# t\n## 1. One\n```\n## 9. not one\n```\n## 2. Two\n### 3. not a section\n";
    assert_eq!(numbered_sections(text), vec![1, 2]);
}

#[test]
fn headings_get_github_anchors() {
    let text = "# catcheck\n## 1. Finite categories\n```\n# not a heading\n```\n\
                ### Light's test against every triple\n## `catcheck count`: states (Fig. 4E)\n\
                ### Tests\n### Tests\n";
    assert_eq!(
        anchors(text),
        vec![
            "catcheck",
            "1-finite-categories",
            "lights-test-against-every-triple",
            "catcheck-count-states-fig-4e",
            "tests",
            "tests-1",
        ]
    );
}

#[test]
fn references_resolve_from_the_folder_or_the_root() {
    assert_eq!(
        resolve(Path::new("docs/semantics.md"), "../GUIDE.md"),
        Some(PathBuf::from("GUIDE.md"))
    );
    assert_eq!(
        resolve(Path::new("src/mob/block.rs"), "docs/semantics.md"),
        Some(PathBuf::from("docs/semantics.md"))
    );
    assert_eq!(
        resolve(Path::new("src/lib.rs"), "docs/no-such-file.md"),
        None
    );
}
