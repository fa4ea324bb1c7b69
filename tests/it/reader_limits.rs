//! The readers' limits: memory bounded by the input's size, the file limit applied to
//! files that are not regular (`/dev/zero`), duplicate JSON keys refused with their path,
//! projection labels of one form, and human messages.
//!
//! The large inputs are generated here, in a temporary directory, and the peak memory of the
//! child is measured with `/usr/bin/time -f %M` (a test says why it is skipped when that
//! program is missing).

use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::Command;

fn bin() -> &'static str {
    env!("CARGO_BIN_EXE_catcheck")
}

fn scratch(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("catcheck-limits-{}-{name}", std::process::id()));
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// Runs `catcheck ARGS` under `/usr/bin/time`, with the address space capped at `cap_kb` (so
/// that a regression fails the test instead of exhausting the machine): exit status, standard
/// error and peak resident memory in KB; `None` when `/usr/bin/time` is missing.
fn run_measured(args: &[&str], cap_kb: u64) -> Option<(i32, String, u64)> {
    if !Path::new("/usr/bin/time").exists() {
        eprintln!("skipped: /usr/bin/time is not installed, the peak memory cannot be measured");
        return None;
    }
    let dir = scratch("time");
    let report = dir.join(format!("rss-{}", args.join("_").replace('/', "_")));
    let mut script = format!(
        "ulimit -v {cap_kb}; exec /usr/bin/time -f %M -o '{}' '{}'",
        report.display(),
        bin()
    );
    for a in args {
        script.push_str(&format!(" '{a}'"));
    }
    let out = Command::new("sh").arg("-c").arg(&script).output().unwrap();
    let rss: u64 = std::fs::read_to_string(&report)
        .unwrap()
        .lines()
        .rev()
        .find_map(|l| l.trim().parse().ok())
        .expect("a peak memory figure");
    let err = String::from_utf8_lossy(&out.stderr).into_owned();
    Some((out.status.code().unwrap_or(-1), err, rss))
}

/// Writes `head`, then `count` copies of `item` separated by commas, then `tail`.
fn write_repeated(path: &Path, head: &str, item: &str, count: usize, tail: &str) -> u64 {
    let mut f = std::io::BufWriter::new(std::fs::File::create(path).unwrap());
    f.write_all(head.as_bytes()).unwrap();
    let chunk = vec![item; 10_000].join(",");
    let mut left = count;
    let mut first = true;
    while left > 0 {
        let k = left.min(10_000);
        if !first {
            f.write_all(b",").unwrap();
        }
        first = false;
        if k == 10_000 {
            f.write_all(chunk.as_bytes()).unwrap();
        } else {
            f.write_all(vec![item; k].join(",").as_bytes()).unwrap();
        }
        left -= k;
    }
    f.write_all(tail.as_bytes()).unwrap();
    f.flush().unwrap();
    std::fs::metadata(path).unwrap().len()
}

/// The bound: a small multiple of the file's size, plus the program itself.
fn bound_kb(file_bytes: u64) -> u64 {
    3 * file_bytes / 1024 + 40_000
}

#[test]
fn an_unknown_top_level_key_is_refused_before_its_value_is_read() {
    let d = scratch("bogus");
    let f = d.join("bogus.json");
    // 60 MB of `0,`: a generic JSON tree took about 17 times that (1 GB) before the error.
    let size = write_repeated(&f, "{\"bogus\":[", "0", 30_000_000, "]}");
    let Some((code, err, rss)) = run_measured(&["check", f.to_str().unwrap()], 6_000_000) else {
        return;
    };
    assert_eq!(code, 2, "{err}");
    assert!(
        err.contains("bogus: unknown key \"bogus\" (allowed here: catcheck, description, entries)"),
        "{err}"
    );
    assert!(
        rss <= bound_kb(size),
        "peak {rss} KB for a file of {size} bytes"
    );
}

#[test]
fn a_long_composition_row_is_read_compactly_and_refused_with_its_path() {
    let d = scratch("row");
    let f = d.join("row.json");
    // One listed arrow, and a composition-table row of 12 million cells (60 MB of `null,`).
    let head = r#"{"catcheck":1,"entries":[{"kind":"category","name":"C","objects":["x"],"arrows":[["f","x","x"]],"composition_table":[["#;
    let size = write_repeated(&f, head, "null", 12_000_000, "]]}]}");
    let Some((code, err, rss)) = run_measured(&["check", f.to_str().unwrap()], 6_000_000) else {
        return;
    };
    assert_eq!(code, 2, "{err}");
    assert!(
        err.contains("entries[0].composition_table[0]: expected 1 entries, found 12000000"),
        "{err}"
    );
    assert!(
        rss <= bound_kb(size),
        "peak {rss} KB for a file of {size} bytes"
    );
}

#[test]
fn a_long_table_row_stops_the_table_reader_at_the_limit() {
    let d = scratch("table-row");
    let f = d.join("row.txt");
    // `[[0,0,...]]`, 100 MB: the generic tree took 1.67 GB before "expected 1 entries".
    let size = write_repeated(&f, "[[", "0", 50_000_000, "]]\n");
    let Some((code, err, rss)) = run_measured(
        &["check", "--format", "table", f.to_str().unwrap()],
        6_000_000,
    ) else {
        return;
    };
    assert_eq!(code, 2, "{err}");
    let out = Command::new(bin())
        .args(["check", "--format", "table", f.to_str().unwrap()])
        .output()
        .unwrap();
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(
        text.contains("row 0: more than 10000 entries (the limit is 10000 arrows)"),
        "{text}"
    );
    assert!(
        rss <= bound_kb(size),
        "peak {rss} KB for a file of {size} bytes"
    );
}

#[test]
fn a_square_table_is_read_within_a_small_multiple_of_its_size() {
    let d = scratch("table");
    let f = d.join("t.txt");
    // 3000 x 3000 cells of `3000` (undefined): 48 MB.
    let n = 3000;
    let row = format!("[{}]", vec![n.to_string(); n].join(","));
    let size = write_repeated(&f, "[", &row, n, "]\n");
    let Some((code, err, rss)) = run_measured(
        &["check", "--format", "table", f.to_str().unwrap()],
        6_000_000,
    ) else {
        return;
    };
    // Every arrow is undefined on itself: not a category (exit 1), after reading it whole.
    assert_eq!(code, 1, "{err}");
    assert!(
        rss <= bound_kb(size),
        "peak {rss} KB for a file of {size} bytes"
    );
}

#[test]
fn devices_that_are_not_text_are_refused_at_their_first_bad_byte() {
    if !Path::new("/dev/zero").exists() {
        eprintln!("skipped: no /dev/zero");
        return;
    }
    // A budget of 20 MB: reading up to the 1 GiB file limit first (as before) is exit 3.
    for args in [
        &["--max-memory", "20M", "check", "/dev/zero"][..],
        &["--max-memory", "20M", "verify", "/dev/zero"][..],
        &[
            "--max-memory",
            "20M",
            "canon",
            "--format",
            "table",
            "/dev/zero",
        ][..],
        &[
            "--max-memory",
            "20M",
            "check",
            "--format",
            "table",
            "/dev/zero",
        ][..],
        &["--max-memory", "20M", "check", "/dev/urandom"][..],
        &[
            "--max-memory",
            "20M",
            "check",
            "--format",
            "table",
            "/dev/urandom",
        ][..],
    ] {
        let (code, _, err) = catcheck(args);
        assert_eq!(code, 2, "{args:?}: {err}");
        assert!(
            err.contains("not text: byte 0x") || err.contains("not UTF-8 text: byte 0x"),
            "{args:?}: {err}"
        );
        assert!(err.contains(" at offset "), "{args:?}: {err}");
    }
    let (_, _, err) = catcheck(&["check", "/dev/zero"]);
    assert!(
        err.contains("/dev/zero: not text: byte 0x00 at offset 0"),
        "{err}"
    );
    // The offset is that of the first bad byte, across lines and chunks.
    let d = scratch("bad-bytes");
    let p = d.join("t.txt");
    let mut text = "[[0]]\n".repeat(20_000).into_bytes();
    let at = text.len();
    text.extend_from_slice(b"[[0]]\x01\n");
    std::fs::write(&p, &text).unwrap();
    for format in ["table", "theory"] {
        let (code, _, err) = catcheck(&["check", "--format", format, p.to_str().unwrap()]);
        assert_eq!(code, 2, "{err}");
        assert!(
            err.contains(&format!("not text: byte 0x01 at offset {}", at + 5)),
            "{format}: {err}"
        );
    }
    std::fs::write(&p, b"[[0]]\n[[0]\xc3]\n").unwrap();
    let (code, _, err) = catcheck(&["check", "--format", "table", p.to_str().unwrap()]);
    assert_eq!(code, 2, "{err}");
    assert!(
        err.contains("not UTF-8 text: byte 0xc3 at offset 10"),
        "{err}"
    );
    let _ = std::fs::remove_dir_all(&d);
}

#[test]
fn an_endless_stream_of_text_stops_at_the_file_limit() {
    if std::env::var_os("CATCHECK_HEAVY").is_none() {
        eprintln!("skipped: set CATCHECK_HEAVY=1 (reads 1 GiB from a pipe)");
        return;
    }
    let out = Command::new("sh")
        .arg("-c")
        .arg(format!("yes '[[0]]' | '{}' check --format table -", bin()))
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{err}");
    assert!(
        err.contains("standard input: more than the limit of 1073741824 bytes"),
        "{err}"
    );
}

#[test]
fn a_table_file_is_read_one_line_at_a_time() {
    // 400 lines of a 100-arrow group table: about 12 MB of file, 30 KB a line. Under a budget
    // of 8 MB the file cannot be held whole (exit 3 when it was); one line at a time it can.
    let d = scratch("table-lines");
    let p = d.join("z100.txt");
    let row = |i: usize| {
        let cells: Vec<String> = (0..100).map(|j| ((i + j) % 100).to_string()).collect();
        format!("[{}]", cells.join(","))
    };
    let rows: Vec<String> = (0..100).map(row).collect();
    let line = format!("[{}]\n", rows.join(","));
    let mut f = std::io::BufWriter::new(std::fs::File::create(&p).unwrap());
    for _ in 0..400 {
        f.write_all(line.as_bytes()).unwrap();
    }
    f.flush().unwrap();
    drop(f);
    let size = std::fs::metadata(&p).unwrap().len();
    assert!(size > 10_000_000, "{size}");
    // (`canon --format table` reads the same way but keeps every line's category until it
    // prints, so its memory follows the number of lines too: not bounded here.)
    let args = [
        "--max-memory",
        "8M",
        "check",
        "--format",
        "table",
        p.to_str().unwrap(),
    ];
    let (code, out, err) = catcheck(&args);
    assert_eq!(code, 0, "{args:?}: {err}");
    assert_eq!(
        out.lines().filter(|l| l.ends_with(": valid")).count(),
        400,
        "{out}"
    );
    let _ = std::fs::remove_dir_all(&d);
}

#[test]
fn a_certificate_is_verified_within_four_times_its_size() {
    // The certificate of D ≅ D for a discrete D of 50,000 objects (about 7 MB, names in every
    // arrow). A generic JSON tree took 12 to 13 times the text; the kernel's compact reader
    // and the compact category take about 3 times.
    let d = scratch("cert-size");
    let theory = catcheck_gen::files::discrete_theory(&d, 50_000);
    let cert = d.join("c.json");
    let (code, _, err) = catcheck(&[
        "iso",
        theory.to_str().unwrap(),
        theory.to_str().unwrap(),
        "--certificate",
        cert.to_str().unwrap(),
    ]);
    assert_eq!(code, 0, "{err}");
    let size = std::fs::metadata(&cert).unwrap().len();
    assert!(size > 5_000_000, "{size}");
    let budget = format!("{}", 4 * size);
    let (code, out, err) = catcheck(&["--max-memory", &budget, "verify", cert.to_str().unwrap()]);
    assert_eq!(code, 0, "{out}{err}");
    assert!(out.starts_with("verified: "), "{out}");
    let _ = std::fs::remove_dir_all(&d);
}

fn catcheck(args: &[&str]) -> (i32, String, String) {
    let out = Command::new(bin()).args(args).output().unwrap();
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&out.stdout).into_owned(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

#[test]
fn duplicate_keys_are_refused_with_the_key_and_its_path() {
    let d = scratch("dup");
    let f = d.join("f.json");
    std::fs::write(
        &f,
        r#"{"catcheck":1,"entries":[
          {"kind":"thin","name":"P","objects":["A","B"]},
          {"kind":"functor","name":"F","source":"P","target":"P",
           "objects":{"A":"A","A":"B","B":"B"}}]}"#,
    )
    .unwrap();
    let (code, _, err) = catcheck(&["check", f.to_str().unwrap()]);
    assert_eq!(code, 2, "{err}");
    assert!(
        err.contains("entries[1].objects.A: duplicate key \"A\""),
        "{err}"
    );
    // a duplicate top-level key, and one in an entry
    std::fs::write(&f, r#"{"entries":[],"entries":[]}"#).unwrap();
    let (code, _, err) = catcheck(&["check", f.to_str().unwrap()]);
    assert!(
        code == 2 && err.contains("entries: duplicate key \"entries\""),
        "{err}"
    );
    std::fs::write(
        &f,
        r#"{"entries":[{"kind":"thin","name":"P","name":"Q","objects":[]}]}"#,
    )
    .unwrap();
    let (code, _, err) = catcheck(&["check", f.to_str().unwrap()]);
    assert!(
        code == 2 && err.contains("entries[0].name: duplicate key \"name\""),
        "{err}"
    );
}

#[test]
fn a_certificate_with_a_duplicate_key_is_not_verified() {
    let d = scratch("cert");
    let c = d.join("c.json");
    let (code, _, err) = catcheck(&[
        "iso",
        "theories/search.json#Z6",
        "theories/search.json#Z2xZ3",
        "--certificate",
        c.to_str().unwrap(),
    ]);
    assert_eq!(code, 0, "{err}");
    let text = std::fs::read_to_string(&c).unwrap();
    let (code, _, err) = catcheck(&["verify", c.to_str().unwrap()]);
    assert_eq!(code, 0, "{err}");
    // a second "claim" (the last one would have won) and a repeated key deep in the witness
    let tampered = text.replacen(
        "\"claim\":\"isomorphism\"",
        "\"claim\":\"isomorphism\",\"claim\":\"functor\"",
        1,
    );
    assert_ne!(tampered, text);
    std::fs::write(&c, &tampered).unwrap();
    let (code, _, err) = catcheck(&["verify", c.to_str().unwrap()]);
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("claim: duplicate key \"claim\""), "{err}");
    let tampered = text.replacen("\"objects\":[0]", "\"objects\":[0],\"objects\":[0]", 1);
    assert_ne!(tampered, text);
    std::fs::write(&c, &tampered).unwrap();
    let (code, _, err) = catcheck(&["verify", c.to_str().unwrap()]);
    assert_eq!(code, 2, "{err}");
    assert!(err.contains(".objects: duplicate key \"objects\""), "{err}");
}

#[test]
fn projection_labels_are_all_strings_or_all_integers() {
    let d = scratch("labels");
    let f = d.join("l.json");
    std::fs::write(
        &f,
        r#"{ "entries": [
  { "kind": "composite", "name": "c", "n_states": 2, "initial": 0, "steps": [[0, 1]],
    "parts": { "robot": { "projection": [1, "1"] } } }
] }"#,
    )
    .unwrap();
    let (code, _, err) = catcheck(&["check", f.to_str().unwrap()]);
    assert_eq!(code, 2, "{err}");
    assert!(
        err.contains("entries[0].parts.robot.projection[1]: label \"1\" is a string, but the labels before it are integers"),
        "{err}"
    );
    // one form throughout still reads, as before
    for p in [r#"[0, 1]"#, r#"["0", "1"]"#] {
        let text = std::fs::read_to_string(&f)
            .unwrap()
            .replace(r#"[1, "1"]"#, p);
        let g = d.join("ok.json");
        std::fs::write(&g, text).unwrap();
        let (code, out, err) = catcheck(&["check", g.to_str().unwrap()]);
        assert!(code == 0 || code == 1, "{p}: {out}{err}");
    }
}

#[test]
fn a_section_of_the_wrong_length_is_explained_in_words() {
    use catcheck::construct::cyclic_group;
    use catcheck::core::thin_functor::MonotoneMap;
    use catcheck::core::{Functor, ObjId, Preorder};
    use catcheck::search::functors::{search, Constraints};
    use catcheck::search::thin::{monotone_maps, ThinConstraints};
    use catcheck::search::Budget;
    let b = Budget::unlimited();
    let (z4, z6) = (cyclic_group(4).unwrap(), cyclic_group(6).unwrap());
    // no object images at all: the kernel's "wrong_length"
    let cons = Constraints {
        section_of: Some(Functor {
            objects: vec![],
            arrows: vec![],
        }),
        ..Constraints::default()
    };
    let e = search(&z4, &z6, &cons, &b, |_| true)
        .unwrap_err()
        .to_string();
    assert!(!e.contains("wrong_length"), "{e}");
    assert!(
        e.contains("the objects map has 0 entries, expected 1"),
        "{e}"
    );
    let p = Preorder::from_relation(3, &[(0, 1), (1, 2)]).unwrap();
    let cons = ThinConstraints {
        section_of: Some(MonotoneMap {
            objects: vec![ObjId::from_u32(0)],
        }),
        ..ThinConstraints::default()
    };
    let e = monotone_maps(&p, &p, &cons, &b, |_| true)
        .unwrap_err()
        .to_string();
    assert!(!e.contains("wrong_length"), "{e}");
}
