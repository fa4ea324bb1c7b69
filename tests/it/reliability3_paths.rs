//! Reliability, round three: outputs that could overwrite inputs, `-` as standard output for
//! every output flag, entry names the command line can name, and messages that say what is
//! wrong. Each test failed on the program before the round (the defect it is named for) and
//! passes now.

use catcheck_gen::files::fresh_dir;

use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};

const EXE: &str = env!("CARGO_BIN_EXE_catcheck");

/// The exit status, standard output and standard error of `catcheck ARGS` run in `d`.
fn run(d: &Path, args: &[&str]) -> (Option<i32>, String, String) {
    run_stdin(d, args, None)
}

fn run_stdin(d: &Path, args: &[&str], stdin: Option<&[u8]>) -> (Option<i32>, String, String) {
    let mut child = Command::new(EXE)
        .args(args)
        .current_dir(d)
        .stdin(if stdin.is_some() {
            Stdio::piped()
        } else {
            Stdio::null()
        })
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    if let Some(bytes) = stdin {
        child.stdin.take().unwrap().write_all(bytes).unwrap();
    }
    let out = child.wait_with_output().unwrap();
    (
        out.status.code(),
        String::from_utf8_lossy(&out.stdout).into_owned(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

fn search_json() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("theories/search.json")
}

/// `FILE#name` is split at the last `#` by the reader; the check of the outputs split it at the
/// first, so an output onto a file whose path holds `#` replaced it.
#[test]
fn an_output_onto_an_input_whose_path_holds_a_hash_is_refused() {
    let d = fresh_dir("r3-hash-path");
    let original = std::fs::read(search_json()).unwrap();
    std::fs::create_dir_all(d.join("d#1")).unwrap();
    std::fs::write(d.join("d#1/s.json"), &original).unwrap();
    std::fs::write(d.join("a#b.json"), &original).unwrap();
    for args in [
        &["skeleton", "d#1/s.json#Z6", "--emit", "d#1/s.json"][..],
        &["funcat", "a#b.json#Z6", "a#b.json#Z6", "--emit", "a#b.json"],
        &["funcat", "a#b.json#Z6", "./a#b.json#Z4", "--emit=a#b.json"],
    ] {
        let (code, _, err) = run(&d, args);
        assert_eq!(code, Some(2), "{args:?}: {err}");
        assert!(
            err.contains("refusing to overwrite the input"),
            "{args:?}: {err}"
        );
    }
    assert_eq!(std::fs::read(d.join("d#1/s.json")).unwrap(), original);
    assert_eq!(std::fs::read(d.join("a#b.json")).unwrap(), original);
    // Another file beside it is written.
    let (code, _, err) = run(&d, &["skeleton", "d#1/s.json#Z6", "--emit", "d#1/sk.json"]);
    assert_eq!(code, Some(0), "{err}");
    assert!(d.join("d#1/sk.json").is_file());
}

/// A table line `T:K` reads the file `T`: a certificate onto `T` replaced it.
#[test]
fn an_output_onto_a_table_file_named_by_its_line_is_refused() {
    let d = fresh_dir("r3-table-line");
    let table = "[[0]]\n[[0]]\n";
    for args in [
        &[
            "iso",
            "--format",
            "table",
            "T:1",
            "T:1",
            "--certificate",
            "T",
        ][..],
        &[
            "functors",
            "--format",
            "table",
            "T:1",
            "T:2",
            "--certificate",
            "T",
        ],
        &[
            "equivalence",
            "--format",
            "table",
            "T:1",
            "T:2",
            "--certificate",
            "./T",
        ],
    ] {
        std::fs::write(d.join("T"), table).unwrap();
        let (code, _, err) = run(&d, args);
        assert_eq!(code, Some(2), "{args:?}: {err}");
        assert!(
            err.contains("refusing to overwrite the input T:"),
            "{args:?}: {err}"
        );
        assert_eq!(std::fs::read_to_string(d.join("T")).unwrap(), table);
    }
}

/// `-` was standard output for `mob --dot -` only: `--emit -`, `--certificate -`, `--out -`
/// created a file named `-`.
#[test]
fn dash_is_standard_output_for_every_output_flag() {
    let d = fresh_dir("r3-dash");
    let s = search_json();
    let s = s.to_str().unwrap();
    let z6 = format!("{s}#Z6");
    let z2z3 = format!("{s}#Z2xZ3");
    // The file on standard output, the command's own lines on standard error.
    let (code, out, err) = run(&d, &["skeleton", &z6, "--emit", "-"]);
    assert_eq!(code, Some(0), "{err}");
    assert!(out.starts_with("{\"catcheck\":1,"), "{out}");
    assert!(err.contains("isomorphism classes"), "{err}");
    let (code, cert, err) = run(&d, &["iso", &z6, &z2z3, "--certificate", "-"]);
    assert_eq!(code, Some(0), "{err}");
    assert!(cert.starts_with("{\"catcheck_certificate\":1"), "{cert}");
    let (code, out, err) = run_stdin(&d, &["verify", "-"], Some(cert.as_bytes()));
    assert_eq!(code, Some(0), "{out}{err}");
    let (code, out, err) = run(&d, &["enumerate", "--arrows", "2", "--emit", "-"]);
    assert_eq!(code, Some(0), "{err}");
    assert_eq!(out.lines().count(), 3, "{out}");
    assert!(out.lines().all(|l| l.starts_with("[[")), "{out}");
    let (code, out, err) = run(&d, &["funcat", &z6, &z6, "--emit", "-"]);
    assert_eq!(code, Some(0), "{err}");
    assert!(out.starts_with("{\"catcheck\":1,"), "{out}");
    assert!(
        !d.join("-").exists(),
        "a file named - was created in {}",
        d.display()
    );
}

/// `-` where standard output cannot take it: a folder, beside `--json`, twice.
#[test]
fn dash_is_refused_for_a_folder_beside_json_and_twice() {
    let d = fresh_dir("r3-dash-refused");
    let s = search_json();
    let z6 = format!("{}#Z6", s.display());
    for (args, says) in [
        (
            &["gripper", "fig4", "--out", "-"][..],
            "standard output is not a folder",
        ),
        (
            &["gripper", "accuracy", "--out", "-"],
            "standard output is not a folder",
        ),
        (
            &["skeleton", &z6, "--emit", "-", "--json"],
            "with --json give --emit FILE",
        ),
        (
            &["skeleton", &z6, "--emit", "-", "--certificate", "-"],
            "both write to standard output",
        ),
    ] {
        let (code, out, err) = run(&d, args);
        assert_eq!(code, Some(2), "{args:?}: {err}");
        assert!(err.contains(says), "{args:?}: {err}");
        assert!(out.is_empty(), "{args:?}: {out}");
    }
    assert!(!d.join("-").exists());
}

/// Two outputs to one file: the second replaced the first.
#[test]
fn two_outputs_to_one_file_are_refused() {
    let d = fresh_dir("r3-two-outputs");
    let z6 = format!("{}#Z6", search_json().display());
    let (code, _, err) = run(
        &d,
        &[
            "skeleton",
            &z6,
            "--emit",
            "x.json",
            "--certificate",
            "./x.json",
        ],
    );
    assert_eq!(code, Some(2), "{err}");
    assert!(err.contains("the same file as --emit x.json"), "{err}");
    assert!(!d.join("x.json").exists());
}

const NAMES: &str = r#"{"catcheck": 1, "entries": [
 {"kind": "category", "name": "C#D", "objects": ["*"], "arrows": []}
]}"#;

/// An entry name the command line cannot name (`FILE#C#D` reads the file `FILE#C`), or the
/// empty name (`FILE#` is the file alone), was accepted by the reader.
#[test]
fn entry_names_are_not_empty_and_hold_no_hash() {
    let d = fresh_dir("r3-names");
    std::fs::write(d.join("hash.json"), NAMES).unwrap();
    std::fs::write(d.join("empty.json"), NAMES.replace("C#D", "")).unwrap();
    let (code, _, err) = run(&d, &["check", "hash.json"]);
    assert_eq!(code, Some(2), "{err}");
    assert!(err.contains("hash.json: entries[0].name:"), "{err}");
    assert!(err.contains("'#'"), "{err}");
    let (code, _, err) = run(&d, &["check", "empty.json"]);
    assert_eq!(code, Some(2), "{err}");
    assert!(err.contains("empty.json: entries[0].name:"), "{err}");
    assert!(err.contains("may not be empty"), "{err}");
    // The same rule in the library's reader.
    let e = catcheck::mob::read::parse_str_within(
        NAMES,
        "x.json",
        &catcheck::budget::Budget::unlimited(),
    )
    .unwrap_err();
    assert_eq!(e.location, "entries[0].name", "{e}");
}

/// `verify --json` of a malformed certificate printed a JSON record on standard output and
/// nothing on standard error; an error writes its message only, on standard error.
#[test]
fn verify_of_a_malformed_certificate_is_an_error_on_standard_error() {
    let d = fresh_dir("r3-verify");
    std::fs::write(d.join("c.json"), "{\"catcheck_certificate\": 1}").unwrap();
    for json in [true, false] {
        let mut args = vec!["verify", "c.json"];
        if json {
            args.push("--json");
        }
        let (code, out, err) = run(&d, &args);
        assert_eq!(code, Some(2), "{args:?}: {out}{err}");
        assert!(out.is_empty(), "{args:?}: {out}");
        assert_eq!(
            err, "catcheck: c.json: not a valid certificate: (root): missing key \"claim\"\n",
            "{args:?}"
        );
    }
}

/// `--max-errors 0` still reported one counterexample: it is a usage error now.
#[test]
fn max_errors_zero_is_refused() {
    let d = fresh_dir("r3-max-errors");
    let bad = Path::new(env!("CARGO_MANIFEST_DIR")).join("theories/invalid/not_associative.json");
    let bad = bad.to_str().unwrap();
    let (code, out, err) = run(&d, &["check", bad, "--max-errors", "0"]);
    assert_eq!(code, Some(2), "{out}{err}");
    assert!(out.is_empty(), "{out}");
    assert!(err.contains("--max-errors"), "{err}");
    let (code, out, _) = run(&d, &["check", bad, "--max-errors", "1"]);
    assert_eq!(code, Some(1));
    assert_eq!(out.matches("  - ").count(), 1, "{out}");
}

/// The messages of a failed output name the file and the real cause.
#[test]
fn output_errors_name_the_file_and_the_cause() {
    let d = fresh_dir("r3-output-errors");
    let z6 = format!("{}#Z6", search_json().display());
    if Path::new("/dev/full").exists() {
        let (code, _, err) = run(&d, &["enumerate", "--arrows", "2", "--emit", "/dev/full"]);
        assert_eq!(code, Some(2), "{err}");
        assert!(err.contains("--emit /dev/full: cannot write"), "{err}");
    }
    if Path::new("/proc/version").is_file() {
        let (code, out, err) = run(&d, &["skeleton", &z6, "--emit", "/proc/version"]);
        assert_eq!(code, Some(2), "{err}");
        assert!(out.is_empty(), "{out}");
        assert!(err.contains("--emit /proc/version: cannot write"), "{err}");
        assert!(err.contains("the folder /proc takes no new file"), "{err}");
        assert!(!err.contains("No such file"), "{err}");
    }
    let (code, _, err) = run(&d, &["skeleton", &z6, "--emit", "."]);
    assert_eq!(code, Some(2), "{err}");
    assert!(err.contains("it is a folder"), "{err}");
}

/// `--timeout 1e-300` was echoed with 300 zeros.
#[test]
fn a_tiny_timeout_is_echoed_compactly() {
    let d = fresh_dir("r3-timeout");
    let s = search_json();
    let (z6, v4) = (format!("{}#Z6", s.display()), format!("{}#V4", s.display()));
    let (code, out, err) = run(&d, &["iso", &z6, &v4, "--timeout", "1e-300"]);
    assert_eq!(code, Some(3), "{out}{err}");
    assert!(out.contains("(--timeout 0.000000001 s)"), "{out}");
    assert!(out.len() < 200, "{out}");
}

/// A byte-order mark was "expected value at line 1 column 1"; a top-level `description` of
/// any JSON type was accepted.
#[test]
fn a_byte_order_mark_and_a_non_string_description_are_named() {
    let d = fresh_dir("r3-bom");
    let mut bom = vec![0xef, 0xbb, 0xbf];
    bom.extend_from_slice(br#"{"catcheck": 1, "entries": []}"#);
    std::fs::write(d.join("bom.json"), &bom).unwrap();
    let (code, _, err) = run(&d, &["check", "bom.json"]);
    assert_eq!(code, Some(2), "{err}");
    assert!(err.contains("byte-order mark"), "{err}");
    let (code, out, err) = run_stdin(
        &d,
        &["check", "--format", "table", "-"],
        Some(b"\xef\xbb\xbf[[0]]\n"),
    );
    assert_ne!(code, Some(0), "{out}{err}");
    assert!(
        format!("{out}{err}").contains("byte-order mark"),
        "{out}{err}"
    );
    std::fs::write(
        d.join("desc.json"),
        r#"{"catcheck": 1, "description": 5, "entries": []}"#,
    )
    .unwrap();
    let (code, _, err) = run(&d, &["check", "desc.json"]);
    assert_eq!(code, Some(2), "{err}");
    assert!(
        err.contains("desc.json: description: expected a string"),
        "{err}"
    );
}

/// The state-limit refusal said "raise it with --max-states" in commands that have no such flag.
#[test]
fn the_state_limit_message_names_only_flags_the_command_has() {
    let d = fresh_dir("r3-max-states");
    std::fs::write(
        d.join("big.json"),
        r#"{"catcheck": 1, "entries": [
  {"kind": "transition_system", "name": "t", "n_states": 2000000, "steps": []},
  {"kind": "category", "name": "P", "objects": ["*"], "arrows": []}]}"#,
    )
    .unwrap();
    for args in [
        &["equivalence", "big.json", "--left", "P", "--right", "P"][..],
        &["iso", "big.json#P", "big.json#P"],
        &["check", "big.json"],
    ] {
        let (code, _, err) = run(&d, args);
        assert_eq!(code, Some(2), "{args:?}: {err}");
        assert!(
            err.contains("above the limit of 1000000"),
            "{args:?}: {err}"
        );
        assert!(!err.contains("--max-states"), "{args:?}: {err}");
    }
    let (code, _, err) = run(&d, &["mob", "big.json#t"]);
    assert_eq!(code, Some(2), "{err}");
    assert!(err.contains("raise it with --max-states"), "{err}");
    // A block model entry, the same.
    std::fs::write(
        d.join("block.json"),
        r#"{"catcheck": 1, "entries": [
  {"kind": "block_model", "name": "b", "n": 1024, "scale": 6},
  {"kind": "category", "name": "P", "objects": ["*"], "arrows": []}]}"#,
    )
    .unwrap();
    let (code, _, err) = run(&d, &["iso", "block.json#P", "block.json#P"]);
    assert_eq!(code, Some(2), "{err}");
    assert!(err.contains("arrangements"), "{err}");
    assert!(!err.contains("--max-states"), "{err}");
    let (code, _, err) = run(&d, &["mob", "block.json#b"]);
    assert_eq!(code, Some(2), "{err}");
    assert!(err.contains("raise the limit with --max-states"), "{err}");
}
