//! Reader memory: a theory file of a million short names is read within a small
//! multiple of its size; `FILE:K` and standard input are read line by line; and `check` exits 1,
//! not 3, when its budget runs out after an entry was found INVALID.
//!
//! Each memory test runs under `--max-memory` (the heap budget: passing it is exit 3 with "out
//! of memory"), set below what the reader took before: a `String` per name and two maps of them
//! made `check` of a discrete category of 1,000,000 objects (9.9 MB) take 37 times the file
//! (369 MB), and `FILE:K` and `check -` of a table read the whole input first. The inputs are
//! generated here.

use catcheck_gen::cli::run;
use catcheck_gen::files::{chain_theory, discrete_theory, fresh_dir};
use std::io::Write;
use std::path::Path;
use std::process::{Command, Stdio};

fn bin() -> &'static str {
    env!("CARGO_BIN_EXE_catcheck")
}

/// `catcheck ARGS` with the file `input` on standard input.
fn run_stdin(args: &[&str], input: &Path) -> (i32, String, String) {
    let out = Command::new(bin())
        .args(args)
        .stdin(std::fs::File::open(input).unwrap())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .output()
        .unwrap();
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&out.stdout).into_owned(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

/// `n` times the size of the file at `p`, in bytes, as a `--max-memory` value.
fn times(p: &Path, n: u64) -> String {
    (n * std::fs::metadata(p).unwrap().len()).to_string()
}

#[test]
fn a_discrete_category_of_a_million_objects_is_checked_within_15_times_its_size() {
    let d = fresh_dir("rmem-discrete");
    let p = discrete_theory(&d, 1_000_000);
    let limit = times(&p, 15);
    let ps = p.to_str().unwrap();
    let (code, out, err) = run(bin(), &["--max-memory", &limit, "check", ps]);
    assert_eq!(code, 0, "{out}{err}");
    assert!(
        out.contains("1000000 objects") && out.contains("valid"),
        "{out}"
    );
    // The same from standard input: parsed where it is kept, not from a copy.
    let (code, out, err) = run_stdin(&["--max-memory", &limit, "check", "-"], &p);
    assert_eq!(code, 0, "{out}{err}");
    assert!(out.contains("1000000 objects"), "{out}");
    let _ = std::fs::remove_dir_all(&d);
}

#[test]
fn a_chain_of_a_million_objects_is_refused_within_7_times_its_size() {
    // Above the closure limit: refused (exit 2), but only after its names and relation are
    // read, which took 295 MB (9.3 times the 31.7 MB file) and now about 4.5 times.
    let d = fresh_dir("rmem-chain");
    let p = chain_theory(&d, 1_000_000);
    let limit = times(&p, 7);
    let (code, out, err) = run(
        bin(),
        &["--max-memory", &limit, "check", p.to_str().unwrap()],
    );
    assert_eq!(code, 2, "{out}{err}");
    assert!(err.contains("reachability closure"), "{err}");
    let _ = std::fs::remove_dir_all(&d);
}

/// A table file of `n` lines `[[0]]` (the terminal category), 6 bytes each.
fn many_tables(d: &Path, n: usize) -> std::path::PathBuf {
    let p = d.join("tables.txt");
    let mut f = std::io::BufWriter::new(std::fs::File::create(&p).unwrap());
    for _ in 0..n {
        f.write_all(b"[[0]]\n").unwrap();
    }
    f.flush().unwrap();
    p
}

#[test]
fn a_late_line_of_a_table_file_is_read_without_reading_the_file_whole() {
    // 6 MB of lines; the heap budget of 2 MiB is a third of it.
    let d = fresh_dir("rmem-line");
    let p = many_tables(&d, 1_000_000);
    let spec = format!("{}:1000000", p.display());
    let (code, out, err) = run(
        bin(),
        &["--max-memory", "2M", "canon", "--format", "table", &spec],
    );
    assert_eq!(code, 0, "{out}{err}");
    assert_eq!(out.trim(), "[[0]]", "{out}{err}");
    // Past the end: the reader counted the lines on its way.
    let spec = format!("{}:1000001", p.display());
    let (code, _, err) = run(
        bin(),
        &["--max-memory", "2M", "canon", "--format", "table", &spec],
    );
    assert_eq!(code, 2, "{err}");
    assert!(
        err.contains("no table on line 1000001 (the file has 1000000 lines)"),
        "{err}"
    );
    let _ = std::fs::remove_dir_all(&d);
}

#[test]
fn a_table_file_on_standard_input_is_streamed() {
    // A million comment lines (4 MB) and one table: `check --format table -` holds one line.
    let d = fresh_dir("rmem-stdin");
    let p = d.join("comments.txt");
    let mut f = std::io::BufWriter::new(std::fs::File::create(&p).unwrap());
    for _ in 0..1_000_000 {
        f.write_all(b"# c\n").unwrap();
    }
    f.write_all(b"[[0]]\n").unwrap();
    f.flush().unwrap();
    drop(f);
    let (code, out, err) = run_stdin(
        &["--max-memory", "2M", "check", "--format", "table", "-"],
        &p,
    );
    assert_eq!(code, 0, "{out}{err}");
    assert!(
        out.contains("standard input:1000001:") && out.contains("valid"),
        "{out}"
    );
    let _ = std::fs::remove_dir_all(&d);
}

/// The table line of the cyclic group of order `n`.
fn cyclic(n: usize) -> String {
    let rows: Vec<String> = (0..n)
        .map(|g| {
            let r: Vec<String> = (0..n).map(|f| ((g + f) % n).to_string()).collect();
            format!("[{}]", r.join(","))
        })
        .collect();
    format!("[{}]", rows.join(","))
}

#[test]
fn an_invalid_entry_wins_over_a_budget_that_runs_out_later() {
    // Line 1 is not a category; the budget stops the check of line 2 (Z300 by the reference
    // associativity check, 27,000,000 triples): the claim is known not to hold, exit 1.
    let d = fresh_dir("rmem-exit");
    let p = d.join("two.txt");
    std::fs::write(&p, format!("[[1,0],[0,0]]\n{}\n", cyclic(300))).unwrap();
    let ps = p.to_str().unwrap();
    let args = [
        "check",
        "--format",
        "table",
        ps,
        "--assoc",
        "reference",
        "--max-steps",
        "1000000",
    ];
    let (code, out, err) = run(bin(), &args);
    assert_eq!(code, 1, "{out}{err}");
    assert!(
        out.contains("INVALID") && out.contains("undecided"),
        "{out}"
    );
    // The same as a theory file of two entries.
    let t = d.join("two.json");
    let z: Vec<String> = (0..300).map(|i| format!("\"a{i}\"")).collect();
    let table: Vec<String> = (0..300)
        .map(|g| {
            let r: Vec<String> = (0..300)
                .map(|f| format!("\"a{}\"", (g + f) % 300))
                .collect();
            format!("[{}]", r.join(","))
        })
        .collect();
    let arrows: Vec<String> = z.iter().map(|a| format!("[{a},\"x\",\"x\"]")).collect();
    std::fs::write(
        &t,
        format!(
            r#"{{"catcheck":1,"entries":[
{{"kind":"category","name":"bad","objects":["A","B","C"],"arrows":[["f","A","B"],["g","B","C"]]}},
{{"kind":"category","name":"Z300","objects":["x"],"arrows":[{}],"identities":{{"x":"a0"}},"composition_table":[{}]}}]}}"#,
            arrows.join(","),
            table.join(",")
        ),
    )
    .unwrap();
    let ts = t.to_str().unwrap();
    let (code, out, err) = run(
        bin(),
        &[
            "check",
            ts,
            "--assoc",
            "reference",
            "--max-steps",
            "1000000",
        ],
    );
    assert_eq!(code, 1, "{out}{err}");
    assert!(out.contains("bad: ") && out.contains("INVALID"), "{out}");
    assert!(out.contains("undecided"), "{out}");
    // canon likewise: line 1 is not a category, the search of line 2 stops at its budget.
    let c = d.join("canon.txt");
    std::fs::write(&c, format!("[[1,0],[0,0]]\n{}\n", cyclic(40))).unwrap();
    let cs = c.to_str().unwrap();
    let (code, out, err) = run(
        bin(),
        &["canon", "--format", "table", cs, "--max-nodes", "1"],
    );
    assert_eq!(code, 1, "{out}{err}");
    assert!(
        out.contains("not a category") && out.contains("undecided"),
        "{out}"
    );
    let _ = std::fs::remove_dir_all(&d);
}

#[test]
fn a_table_file_of_a_million_lines_is_checked_without_keeping_its_verdicts() {
    // 1,000,000 lines `[[0]]` (6 MB): `check --format table` printed each verdict as it came
    // but also kept all of them (a `Verdict` a line), 302 MB at its peak; now it keeps their
    // count (5 MB), and the heap budget of 2 MiB is a third of the file. By default 300,000
    // lines (the old code's verdicts, about 90 MB, are still 45 times the budget; the run took
    // 132 s of the test suite at load 14 with a million); a million with `CATCHECK_HEAVY=1`.
    let n: usize = if std::env::var("CATCHECK_HEAVY").is_ok_and(|v| v == "1") {
        1_000_000
    } else {
        300_000
    };
    let d = fresh_dir("rmem-verdicts");
    let p = many_tables(&d, n);
    let ps = p.to_str().unwrap();
    let args = ["--max-memory", "2M", "check", "--format", "table", ps];
    let (code, out, err) = run(bin(), &args);
    assert_eq!(code, 0, "{}{err}", &out[out.len().saturating_sub(2000)..]);
    assert_eq!(out.lines().count(), n, "{err}");
    assert!(
        out.ends_with(&format!(":{n}: category, 1 object, 1 arrow: valid\n")),
        "{err}"
    );
    // The same from standard input, and one INVALID line among them: exit 1.
    let (code, out, err) = run_stdin(
        &args[..5].iter().copied().chain(["-"]).collect::<Vec<_>>(),
        &p,
    );
    assert_eq!(code, 0, "{err}");
    assert_eq!(out.lines().count(), n, "{err}");
    let mut text = std::fs::read_to_string(&p).unwrap();
    let line = n / 10 * 7;
    let at = 6 * line;
    text.replace_range(at..at + 6, "[[1]]\n");
    std::fs::write(&p, text).unwrap();
    let (code, out, err) = run(bin(), &args);
    assert_eq!(code, 1, "{err}");
    let bad: Vec<&str> = out.lines().filter(|l| l.contains("INVALID")).collect();
    assert_eq!(bad.len(), 1, "{err}");
    assert!(bad[0].contains(&format!(":{}: ", line + 1)), "{}", bad[0]);
    let _ = std::fs::remove_dir_all(&d);
}
