//! Docs that cannot drift: the shell sessions of README.md and GUIDE.md are run against the
//! built `catcheck` and compared with what it prints, and the counts the docs give (the kernel's
//! dependencies) are checked against the repository.
//!
//! **The sessions.** Every fenced block of README.md or GUIDE.md that holds a line starting with
//! `$ ` is a shell session, and its fence says what happens to it:
//!
//! - ```` ```console ````: run by [`console_blocks_print_what_they_show`]. Each `$ COMMAND` line
//!   is run by `sh -c` from the repository's root, with the built `catcheck` first on the `PATH`
//!   (`cargo run --release --` stands for it too), standard error sent where standard output
//!   goes (as a terminal shows both), `CATCHECK_PROGRESS=never` and `LC_ALL=C`. The lines after
//!   it, up to the next `$ ` line, are what it must print. A last line `[exit N]` is the exit
//!   status it must end with; without one the status must be 0. Two wildcards, as in trycmd:
//!   `[..]` inside a line matches any text (a time, a rate, a thread count), and a line `...`
//!   of its own matches any number of lines. `/tmp/` in a block is a fresh directory for that
//!   block (the block's commands run in order and share it), so that runs in parallel do not
//!   meet; blank lines at the end of an output are not compared.
//! - ```` ```console,heavy ````: run the same way only when `CATCHECK_HEAVY=1` (the block takes
//!   seconds).
//! - ```` ```console,ignore ````: never run (a benchmark, a run of minutes, a command that
//!   writes outside the repository).
//!
//! A heavy or ignored block must say so in the text just above it, naming this file
//! (`tests/it/docs.rs`) and why; a session in any other fence (```` ```text ````, a bare fence) is an
//! error. So no block is skipped without a visible reason.

use std::collections::BTreeSet;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

const EXE: &str = env!("CARGO_BIN_EXE_catcheck");

/// This file, as the docs name it beside a block it does not run (if it moves, change this and
/// the docs' sentences together).
const THIS: &str = "tests/it/docs.rs";

/// The files whose sessions are run.
const FILES: &[&str] = &["README.md", "GUIDE.md"];

/// What happens to a session block.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Mode {
    Run,
    Heavy,
    Ignore,
}

/// A fenced block: where it starts (1-based line of the fence), its info string, its lines and
/// the text between the previous block and this one.
struct Block {
    line: usize,
    info: String,
    body: Vec<String>,
    before: String,
}

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

fn read(file: &str) -> String {
    std::fs::read_to_string(root().join(file)).unwrap_or_else(|e| panic!("{file}: {e}"))
}

/// The fenced blocks of a Markdown text (fences of three backticks at the start of a line).
fn blocks(text: &str) -> Vec<Block> {
    let mut out = Vec::new();
    let mut lines = text.lines().enumerate();
    let mut before = String::new();
    while let Some((i, line)) = lines.next() {
        let Some(info) = line.strip_prefix("```") else {
            before.push_str(line);
            before.push('\n');
            continue;
        };
        let mut body = Vec::new();
        for (_, l) in lines.by_ref() {
            if l.starts_with("```") {
                break;
            }
            body.push(l.to_string());
        }
        out.push(Block {
            line: i + 1,
            info: info.trim().to_string(),
            body,
            before: std::mem::take(&mut before),
        });
    }
    out
}

/// The mode of a block, `None` for a block that is not a session, or the error that makes it
/// neither run nor marked.
fn mode(file: &str, b: &Block) -> Result<Option<Mode>, String> {
    let session = b.body.iter().any(|l| l.starts_with("$ "));
    let m = match b.info.as_str() {
        "console" => Mode::Run,
        "console,heavy" => Mode::Heavy,
        "console,ignore" => Mode::Ignore,
        other if other.starts_with("console") => {
            return Err(format!(
                "{file}:{}: unknown fence ```{other} (```console, ```console,heavy or ```console,ignore)",
                b.line
            ))
        }
        other if session => {
            return Err(format!(
                "{file}:{}: a shell session in a ```{other} fence: make it ```console (run by \
                 tests/it/docs.rs) or mark it ```console,heavy or ```console,ignore with the reason \
                 in the text above it",
                b.line
            ))
        }
        _ => return Ok(None),
    };
    if !session {
        return Err(format!(
            "{file}:{}: a ```{} block with no `$ ` command",
            b.line, b.info
        ));
    }
    if m != Mode::Run {
        // The paragraph just above the block (after the last blank line of the text before it).
        let para = b.before.trim_end().rsplit("\n\n").next().unwrap_or("");
        if !para.contains(THIS) {
            return Err(format!(
                "{file}:{}: a ```{} block without a sentence just above it naming tests/it/docs.rs and \
                 saying why it is not run",
                b.line, b.info
            ));
        }
    }
    Ok(Some(m))
}

/// One command of a session and what it must print.
struct Step {
    line: usize,
    command: String,
    expected: Vec<String>,
    status: i32,
}

fn steps(b: &Block) -> Vec<Step> {
    let mut out: Vec<Step> = Vec::new();
    for (k, l) in b.body.iter().enumerate() {
        if let Some(c) = l.strip_prefix("$ ") {
            out.push(Step {
                line: b.line + 1 + k,
                command: c.to_string(),
                expected: Vec::new(),
                status: 0,
            });
        } else if let Some(s) = out.last_mut() {
            s.expected.push(l.trim_end().to_string());
        }
    }
    for s in &mut out {
        trim_blank_tail(&mut s.expected);
        if let Some(n) = s
            .expected
            .last()
            .and_then(|l| l.strip_prefix("[exit ")?.strip_suffix(']')?.parse().ok())
        {
            s.status = n;
            s.expected.pop();
            trim_blank_tail(&mut s.expected);
        }
    }
    out
}

fn trim_blank_tail(v: &mut Vec<String>) {
    while v.last().is_some_and(|l| l.is_empty()) {
        v.pop();
    }
}

/// Whether `line` matches `pattern`, in which every `[..]` stands for any text.
fn line_matches(pattern: &str, line: &str) -> bool {
    let parts: Vec<&str> = pattern.split("[..]").collect();
    if parts.len() == 1 {
        return pattern == line;
    }
    let (first, last) = (parts[0], parts[parts.len() - 1]);
    if !line.starts_with(first) || line.len() < first.len() + last.len() || !line.ends_with(last) {
        return false;
    }
    let mut rest = &line[first.len()..line.len() - last.len()];
    for p in &parts[1..parts.len() - 1] {
        match rest.find(p) {
            Some(i) => rest = &rest[i + p.len()..],
            None => return false,
        }
    }
    true
}

/// Whether `lines` match `pattern`, in which a line `...` stands for any number of lines.
fn lines_match(pattern: &[String], lines: &[String]) -> bool {
    match pattern.split_first() {
        None => lines.is_empty(),
        Some((p, rest)) if p == "..." => (0..=lines.len()).any(|k| lines_match(rest, &lines[k..])),
        Some((p, rest)) => {
            !lines.is_empty() && line_matches(p, &lines[0]) && lines_match(rest, &lines[1..])
        }
    }
}

/// Runs one command in `scratch` (for `/tmp/`): its exit status and output, with the scratch
/// directory written back as `/tmp`.
fn run(command: &str, scratch: &Path) -> (i32, Vec<String>) {
    let dir = scratch.to_str().expect("a UTF-8 temporary directory");
    let command = command
        .replace("cargo run --release -- ", "catcheck ")
        .replace("/tmp/", &format!("{dir}/"));
    let bin = Path::new(EXE).parent().unwrap();
    let path = std::env::var_os("PATH").unwrap_or_default();
    let mut paths = vec![bin.to_path_buf()];
    paths.extend(std::env::split_paths(&path));
    let out_file = scratch.join(".output");
    let out = std::fs::File::create(&out_file).unwrap();
    let mut child = Command::new("sh")
        .arg("-c")
        .arg(format!("{{ {command}\n}} 2>&1"))
        .current_dir(root())
        .env("PATH", std::env::join_paths(paths).unwrap())
        .env("CATCHECK_PROGRESS", "never")
        .env("LC_ALL", "C")
        .stdin(Stdio::null())
        .stdout(out)
        .spawn()
        .expect("runs sh");
    let start = Instant::now();
    let status = loop {
        if let Some(s) = child.try_wait().unwrap() {
            break s.code().unwrap_or(-1);
        }
        if start.elapsed() > Duration::from_secs(300) {
            let _ = child.kill();
            panic!("`{command}` ran for more than 300 s");
        }
        std::thread::sleep(Duration::from_millis(5));
    };
    let text = std::fs::read_to_string(&out_file).unwrap_or_default();
    let mut lines: Vec<String> = text
        .replace(&format!("{dir}/"), "/tmp/")
        .replace(dir, "/tmp")
        .lines()
        .map(|l| l.trim_end().to_string())
        .collect();
    trim_blank_tail(&mut lines);
    (status, lines)
}

/// All session blocks of the docs, with their file and mode; the errors of the unmarked ones.
fn sessions() -> (Vec<(&'static str, Block, Mode)>, Vec<String>) {
    let mut found = Vec::new();
    let mut errors = Vec::new();
    for file in FILES {
        for b in blocks(&read(file)) {
            match mode(file, &b) {
                Ok(Some(m)) => found.push((*file, b, m)),
                Ok(None) => {}
                Err(e) => errors.push(e),
            }
        }
    }
    (found, errors)
}

#[test]
fn console_blocks_print_what_they_show() {
    let heavy = std::env::var_os("CATCHECK_HEAVY").is_some_and(|v| v == "1");
    let (found, mut failures) = sessions();
    let (mut ran, mut skipped) = (0, 0);
    for (n, (file, b, m)) in found.iter().enumerate() {
        if *m == Mode::Ignore || (*m == Mode::Heavy && !heavy) {
            skipped += 1;
            continue;
        }
        let scratch =
            std::env::temp_dir().join(format!("catcheck-docs-{}-{n}", std::process::id()));
        std::fs::create_dir_all(&scratch).unwrap();
        let start = Instant::now();
        for s in steps(b) {
            let (status, lines) = run(&s.command, &scratch);
            if status != s.status || !lines_match(&s.expected, &lines) {
                failures.push(format!(
                    "{file}:{}: `$ {}`\n--- shown (exit {}):\n{}\n--- printed (exit {status}):\n{}",
                    s.line,
                    s.command,
                    s.status,
                    s.expected.join("\n"),
                    lines.join("\n")
                ));
            }
        }
        eprintln!("{file}:{}: {:.2} s", b.line, start.elapsed().as_secs_f64());
        let _ = std::fs::remove_dir_all(&scratch);
        ran += 1;
    }
    eprintln!("{ran} session blocks run, {skipped} not run (marked)");
    assert!(ran > 0, "no session block was run");
    assert!(failures.is_empty(), "{}", failures.join("\n\n"));
}

#[test]
fn the_matcher_keeps_its_promises() {
    let v = |s: &[&str]| s.iter().map(|x| x.to_string()).collect::<Vec<_>>();
    assert!(line_matches("took [..] s", "took 1.53 s"));
    assert!(line_matches("a [..] b [..] c", "a x b y c"));
    assert!(!line_matches("a [..] b [..] c", "a x c"));
    assert!(!line_matches("took [..] s", "took 1.53 ms!"));
    assert!(!line_matches("exact", "exact "));
    assert!(lines_match(
        &v(&["a", "...", "d"]),
        &v(&["a", "b", "c", "d"])
    ));
    assert!(lines_match(&v(&["a", "...", "d"]), &v(&["a", "d"])));
    assert!(!lines_match(&v(&["a", "...", "d"]), &v(&["a", "b"])));
    assert!(!lines_match(&v(&["a"]), &v(&["a", "b"])));
    // A session outside a console fence, and an ignored block without its reason, are errors.
    let unmarked = blocks("text\n\n```text\n$ catcheck check x\n```\n");
    assert!(mode("GUIDE.md", &unmarked[0]).is_err());
    let silent = blocks("Some text.\n\n```console,ignore\n$ catcheck check x\n```\n");
    assert!(mode("GUIDE.md", &silent[0]).is_err());
    let marked =
        blocks("(`tests/it/docs.rs` does not run this: slow.)\n\n```console,ignore\n$ x\n```\n");
    assert_eq!(mode("GUIDE.md", &marked[0]), Ok(Some(Mode::Ignore)));
    let plain = blocks("```sh\ncargo build\n```\n");
    assert_eq!(mode("GUIDE.md", &plain[0]), Ok(None));
    // Statuses and outputs are read as the module doc says.
    let s = steps(&blocks("```console\n$ a\nout\n[exit 3]\n$ b\n\n```\n")[0]);
    assert_eq!((s[0].status, s[0].expected.clone()), (3, v(&["out"])));
    assert_eq!((s[1].status, s[1].expected.len()), (0, 0));
}

/// The package names of the `[dependencies]` table of a `Cargo.toml` text.
fn dependencies(toml: &str) -> BTreeSet<String> {
    let table = toml
        .split("\n[dependencies]")
        .nth(1)
        .expect("a [dependencies] table")
        .split("\n[")
        .next()
        .unwrap();
    table
        .lines()
        .map(str::trim)
        .filter(|l| !l.is_empty() && !l.starts_with('#'))
        .filter_map(|l| l.split(['=', ' ']).next())
        .map(str::to_string)
        .collect()
}

/// The `code spans` of a text.
fn ticked(text: &str) -> BTreeSet<String> {
    text.split('`')
        .skip(1)
        .step_by(2)
        .map(str::to_string)
        .collect()
}

/// The cells of the Markdown table rows of `text` whose first cell starts with `first`.
fn rows<'a>(text: &'a str, first: &str) -> Vec<Vec<&'a str>> {
    text.lines()
        .filter_map(|l| l.strip_prefix("| "))
        .filter(|l| l.starts_with(first))
        .map(|l| l.split(" | ").map(str::trim).collect())
        .collect()
}

/// The section of a Markdown text under the heading `heading`, up to the next heading of any
/// level.
fn section<'a>(text: &'a str, heading: &str) -> &'a str {
    let start = text
        .find(&format!("\n{heading}\n"))
        .unwrap_or_else(|| panic!("no heading {heading:?}"));
    let rest = &text[start + heading.len() + 2..];
    &rest[..rest.find("\n#").unwrap_or(rest.len())]
}

#[test]
fn the_kernel_dependencies_are_the_ones_the_docs_name() {
    let deps = dependencies(&read("crates/catcheck-core/Cargo.toml"));
    assert!(deps.contains("serde_json"), "{deps:?}");
    let arch = read("ARCHITECTURE.md");
    let row = rows(section(&arch, "## The crates"), "`crates/catcheck-core`");
    assert_eq!(
        row.len(),
        1,
        "one row of the kernel in ARCHITECTURE.md's crate table"
    );
    let named = ticked(row[0][3]);
    assert_eq!(
        named, deps,
        "ARCHITECTURE.md's crate table names the kernel's dependencies {named:?}; its Cargo.toml has {deps:?}"
    );
    let readme = read("crates/catcheck-core/README.md");
    let why: BTreeSet<String> = rows(section(&readme, "## Dependencies, and why"), "`")
        .iter()
        .flat_map(|r| ticked(r[0]))
        .collect();
    assert_eq!(
        why, deps,
        "the kernel's README gives the reasons of {why:?}; its Cargo.toml has {deps:?}"
    );
}

#[test]
fn the_crate_table_lists_every_crate() {
    let arch = read("ARCHITECTURE.md");
    let listed: BTreeSet<String> = rows(section(&arch, "## The crates"), "`crates/")
        .iter()
        .map(|r| r[0].trim_matches('`').to_string())
        .collect();
    let crates: BTreeSet<String> = std::fs::read_dir(root().join("crates"))
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.join("Cargo.toml").is_file())
        .map(|p| format!("crates/{}", p.file_name().unwrap().to_str().unwrap()))
        .collect();
    assert!(crates.len() >= 3, "{crates:?}");
    assert_eq!(
        listed, crates,
        "ARCHITECTURE.md's crate table against the folders of crates/"
    );
}

/// The `.rs` files under `dir`, as paths relative to `base`.
fn rust_files(base: &Path, dir: &str) -> BTreeSet<String> {
    let mut out = BTreeSet::new();
    let mut stack = vec![base.join(dir)];
    while let Some(d) = stack.pop() {
        for e in std::fs::read_dir(&d).unwrap() {
            let p = e.unwrap().path();
            if p.is_dir() {
                stack.push(p);
            } else if p.extension().is_some_and(|x| x == "rs") {
                let rel = p.strip_prefix(base).unwrap().to_str().unwrap().to_string();
                out.insert(rel);
            }
        }
    }
    out
}

#[test]
fn the_kernel_readme_lists_every_file_of_the_kernel() {
    let base = root().join("crates/catcheck-core");
    let mut files = rust_files(&base, "src");
    files.extend(rust_files(&base, "tests"));
    let readme = read("crates/catcheck-core/README.md");
    let listed: BTreeSet<String> = rows(section(&readme, "## What is in it, file by file"), "`")
        .iter()
        .map(|r| r[0].trim_matches('`').to_string())
        .collect();
    assert!(files.contains("src/axioms.rs"), "{files:?}");
    assert_eq!(
        listed, files,
        "crates/catcheck-core/README.md's file table against the kernel's files"
    );
}
