//! The command-line conventions of `catcheck`, through the built binary: `-`
//! reads standard input, `--target A`/`B` in either case, a closed standard output ends with
//! status 141, `completions` and `man`, and every `--help` page ends with examples that run and
//! the exit statuses.

use catcheck_gen::cli::run;
use std::io::{Read, Write};
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};

const EXE: &str = env!("CARGO_BIN_EXE_catcheck");

/// Runs catcheck with `args` and `input` on standard input: (status, stdout, stderr).
fn run_stdin(args: &[&str], input: &[u8]) -> (i32, String, String) {
    let mut child = Command::new(EXE)
        .args(args)
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("runs");
    let mut stdin = child.stdin.take().unwrap();
    let input = input.to_vec();
    let writer = std::thread::spawn(move || {
        let _ = stdin.write_all(&input);
    });
    let out = child.wait_with_output().unwrap();
    writer.join().unwrap();
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&out.stdout).into_owned(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

fn shipped_theories() -> Vec<PathBuf> {
    let mut v: Vec<PathBuf> = std::fs::read_dir("theories")
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "json"))
        .collect();
    v.sort();
    assert!(v.len() >= 8, "{v:?}");
    v
}

#[test]
fn check_of_standard_input_equals_check_of_the_file() {
    for p in shipped_theories() {
        let file = p.to_str().unwrap();
        let text = std::fs::read(&p).unwrap();
        for json in [false, true] {
            let mut args = vec!["check"];
            if json {
                args.push("--json");
            }
            let (code, out, err) = run(EXE, &[args.clone(), vec![file]].concat());
            let (scode, sout, serr) = run_stdin(&[args, vec!["-"]].concat(), &text);
            assert_eq!((scode, &sout), (code, &out), "{file}: {err} / {serr}");
            assert_eq!(code, 0, "{file}: {err}");
        }
    }
    // A table file on standard input.
    let (code, out, _) = run_stdin(
        &["check", "--format", "table", "-"],
        b"[[0]]\n[[0,1],[1,0]]\n",
    );
    assert_eq!(code, 0, "{out}");
    assert_eq!(out.lines().count(), 2, "{out}");
}

#[test]
fn other_commands_read_standard_input() {
    let search = std::fs::read("theories/search.json").unwrap();
    // iso, with both categories entries of standard input (read once, used twice).
    let (code, out, err) = run_stdin(&["iso", "--json", "-#Z6", "-#Z2xZ3"], &search);
    let (fcode, fout, _) = run(
        EXE,
        &[
            "iso",
            "--json",
            "theories/search.json#Z6",
            "theories/search.json#Z2xZ3",
        ],
    );
    assert_eq!((code, fcode), (0, 0), "{err}");
    let (s, f) = (
        catcheck_gen::cli::last_json(&out),
        catcheck_gen::cli::last_json(&fout),
    );
    assert_eq!(s["isomorphic"], f["isomorphic"]);
    assert_eq!(s["left"], "-#Z6");
    // functors --count.
    let (code, out, err) = run_stdin(&["functors", "--count", "-#Z4", "-#Z6"], &search);
    let (_, fout, _) = run(
        EXE,
        &[
            "functors",
            "--count",
            "theories/search.json#Z4",
            "theories/search.json#Z6",
        ],
    );
    assert_eq!(code, 0, "{err}");
    assert_eq!(
        out.split_whitespace().next(),
        fout.split_whitespace().next()
    );
    // robot, the whole document but the file name.
    for (f, want) in [
        ("theories/jamming_gripper.json", 0),
        ("theories/too_soft_gripper.json", 1),
    ] {
        let text = std::fs::read(f).unwrap();
        let (code, out, err) = run_stdin(&["robot", "--json", "-"], &text);
        let (fcode, fout, _) = run(EXE, &["robot", "--json", f]);
        assert_eq!((code, fcode), (want, want), "{f}: {err}");
        let (s, f) = (
            catcheck_gen::cli::last_json(&out),
            catcheck_gen::cli::last_json(&fout),
        );
        assert_eq!(s["definitions"], f["definitions"]);
    }
    // equivalence of two entries of one file on standard input.
    let iso = std::fs::read("theories/iso_objects.json").unwrap();
    let (code, out, err) = run_stdin(
        &["equivalence", "-", "--left", "twins", "--right", "arrow"],
        &iso,
    );
    assert_eq!(code, 0, "{err}");
    assert!(out.contains("equivalent: yes"), "{out}");
    // mob and canon.
    let poset = std::fs::read("theories/poset_divisors12.json").unwrap();
    let (code, out, _) = run_stdin(&["mob", "-"], &poset);
    let (_, fout, _) = run(EXE, &["mob", "theories/poset_divisors12.json"]);
    assert_eq!((code, &out), (0, &fout));
    let (code, out, err) = run_stdin(&["canon", "-#Z6"], &search);
    let (_, fout, _) = run(EXE, &["canon", "theories/search.json#Z6"]);
    assert_eq!(code, 0, "{err}");
    assert_eq!(out.lines().last(), fout.lines().last());
    // verify of a certificate on standard input.
    let dir = std::env::temp_dir().join(format!("catcheck-stdin-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let cert = dir.join("iso.json");
    let (code, _, err) = run(
        EXE,
        &[
            "iso",
            "theories/search.json#Z6",
            "theories/search.json#Z2xZ3",
            "--certificate",
            cert.to_str().unwrap(),
        ],
    );
    assert_eq!(code, 0, "{err}");
    let (code, out, err) = run_stdin(&["verify", "-"], &std::fs::read(&cert).unwrap());
    assert_eq!(code, 0, "{err}");
    assert!(out.contains("standard input"), "{out}");
    let _ = std::fs::remove_dir_all(&dir);
    // A target profile on standard input: the same system as from a file.
    let profile: String = (0..8)
        .map(|i| format!("{} ", (i % 3) as f64 * 0.5))
        .collect();
    let (code, out, err) = run_stdin(
        &["gripper", "mob", "--n", "8", "--target-file", "-"],
        profile.as_bytes(),
    );
    assert_eq!(code, 0, "{err}");
    assert!(out.starts_with("{"), "{out}");
}

#[test]
fn errors_name_standard_input() {
    let (code, _, err) = run_stdin(&["check", "-"], b"{");
    assert_eq!(code, 2);
    assert!(err.contains("catcheck: standard input: "), "{err}");
    assert!(!err.contains("-: "), "{err}");
    let (code, _, err) = run_stdin(
        &["iso", "-#nope", "-#Z6"],
        &std::fs::read("theories/search.json").unwrap(),
    );
    assert_eq!(code, 2);
    assert!(
        err.contains("standard input") && err.contains("nope"),
        "{err}"
    );
}

#[test]
fn gripper_targets_are_case_insensitive() {
    let sim = |t: &str| {
        let (code, out, err) = run(
            EXE,
            &[
                "gripper",
                "simulate",
                "--target",
                t,
                "--runs",
                "4",
                "--cycles",
                "50",
                "--threads",
                "1",
            ],
        );
        assert_eq!(code, 0, "--target {t}: {err}");
        out
    };
    let (a, b) = (sim("a"), sim("b"));
    assert_eq!(sim("A"), a);
    assert_eq!(sim("B"), b);
    assert_ne!(a, b);
    let (code, _, err) = run(EXE, &["gripper", "mob", "--n", "8", "--target", "B"]);
    assert_eq!(code, 0, "{err}");
    let (code, _, _) = run(EXE, &["gripper", "simulate", "--target", "C"]);
    assert_eq!(code, 2);
}

/// Runs catcheck with stdout a pipe whose reader reads `keep` bytes and then closes it.
fn status_after_closed_pipe(args: &[&str], keep: usize) -> (Option<i32>, String) {
    let mut child = Command::new(EXE)
        .args(args)
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let mut first = vec![0u8; keep];
    child.stdout.take().unwrap().read_exact(&mut first).unwrap();
    // The read end is dropped here: the next write fails with EPIPE.
    let out = child.wait_with_output().unwrap();
    (
        out.status.code(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

#[test]
fn a_closed_pipe_ends_with_status_141() {
    // Outputs far beyond a pipe buffer (64 KiB): 1.26 MB of digits, about 130 KB of CSV. (An
    // output that fits in the pipe buffer and is written at once, before the reader closes,
    // is a success, as for every Unix tool: `count --n 1024 --scale 3` prints 323 bytes.)
    for args in [
        &["count", "--n", "1048576", "--scale", "0"][..],
        &["count", "--n", "1048576", "--scale", "0", "--json"],
        &["count", "--n", "1048576", "--all-scales"],
        &[
            "gripper",
            "simulate",
            "--runs",
            "2",
            "--cycles",
            "5000",
            "--threads",
            "1",
        ],
    ] {
        let (code, err) = status_after_closed_pipe(args, 10);
        assert!(!err.contains("panicked"), "{args:?}: {err}");
        assert_eq!(code, Some(141), "{args:?}: {err}");
    }
    // A file argument that is the closed pipe: `enumerate --emit /dev/stdout` (36,452 lines,
    // 5.9 MB, far beyond a pipe buffer).
    #[cfg(target_os = "linux")]
    {
        let args = [
            "enumerate",
            "--arrows",
            "7",
            "--emit",
            "/dev/stdout",
            "--threads",
            "1",
        ];
        let (code, err) = status_after_closed_pipe(&args, 10);
        assert!(!err.contains("panicked"), "{err}");
        assert_eq!(code, Some(141), "{err}");
    }
}

#[test]
fn completions_for_every_shell() {
    for shell in ["bash", "zsh", "fish", "elvish", "powershell", "BASH"] {
        let (code, out, err) = run(EXE, &["completions", shell]);
        assert_eq!(code, 0, "{shell}: {err}");
        assert!(out.contains("catcheck"), "{shell}");
        if shell == "bash" {
            for sub in [
                "check",
                "count",
                "functors",
                "iso",
                "skeleton",
                "equivalence",
                "funcat",
                "verify",
                "gripper",
                "mob",
                "robot",
                "canon",
                "enumerate",
                "completions",
                "man",
                "simulate",
                "fig4",
                "merge",
            ] {
                assert!(out.contains(sub), "bash completions without {sub}");
            }
        }
    }
    let (code, _, _) = run(EXE, &["completions", "tcsh"]);
    assert_eq!(code, 2);
}

#[test]
fn man_page_is_roff_with_the_exit_statuses() {
    let (code, out, err) = run(EXE, &["man"]);
    assert_eq!(code, 0, "{err}");
    // clap_mangen opens with the two lines that define the quote string, then the title.
    let th = out.lines().position(|l| l.starts_with(".TH "));
    assert!(th.is_some_and(|i| i <= 2), "{}", &out[..out.len().min(300)]);
    assert!(out.contains(".TH catcheck 1"), "{out}");
    for s in ["Exit statuses", "141", "undecided", "completions"] {
        assert!(out.contains(s), "man page without {s:?}");
    }
}

/// The subcommands listed under `Commands:` of a help page (but `help`).
fn subcommands(help: &str) -> Vec<String> {
    help.lines()
        .skip_while(|l| *l != "Commands:")
        .skip(1)
        .take_while(|l| l.starts_with("  "))
        .filter_map(|l| l.split_whitespace().next())
        .filter(|n| *n != "help")
        .map(str::to_string)
        .collect()
}

/// The example lines of a help page.
fn examples(help: &str) -> Vec<String> {
    help.lines()
        .skip_while(|l| *l != "Examples:")
        .skip(1)
        .take_while(|l| l.starts_with("  "))
        .map(|l| l.trim().to_string())
        .collect()
}

#[test]
#[cfg(unix)]
fn every_help_page_ends_with_examples_that_run_and_the_exit_statuses() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let bin_dir = Path::new(EXE).parent().unwrap();
    // The examples write files: they run in a scratch directory that sees the shipped theories.
    let dir = std::env::temp_dir().join(format!("catcheck-help-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    std::os::unix::fs::symlink(root.join("theories"), dir.join("theories")).unwrap();
    let path = format!(
        "{}:{}",
        bin_dir.display(),
        std::env::var("PATH").unwrap_or_default()
    );
    let mut todo: Vec<Vec<String>> = vec![vec![]];
    let mut pages = 0;
    let mut ran = 0;
    while let Some(cmd) = todo.pop() {
        let mut args: Vec<&str> = cmd.iter().map(String::as_str).collect();
        args.push("--help");
        let (code, help, err) = run(EXE, &args);
        assert_eq!(code, 0, "{args:?}: {err}");
        pages += 1;
        let tail: String = help
            .lines()
            .skip_while(|l| *l != "Examples:")
            .collect::<Vec<_>>()
            .join("\n");
        assert!(
            tail.contains("Exit statuses:"),
            "{args:?}: no exit statuses after the examples"
        );
        for s in ["  0 ", "  1 ", "  2 ", "  3 ", "  141 "] {
            assert!(tail.contains(s), "{args:?}: exit status {s:?} missing");
        }
        let ex = examples(&help);
        assert!((1..=3).contains(&ex.len()), "{args:?}: examples {ex:?}");
        for line in ex {
            assert!(line.contains("catcheck "), "{args:?}: {line}");
            let out = Command::new("sh")
                .args(["-c", &line])
                .current_dir(&dir)
                .env("PATH", &path)
                .output()
                .unwrap();
            let err = String::from_utf8_lossy(&out.stderr);
            let code = out.status.code();
            assert!(
                matches!(code, Some(0 | 1 | 3)),
                "{args:?}: example `{line}` exited {code:?}: {err}"
            );
            assert!(!err.contains("Usage:"), "{args:?}: `{line}`: {err}");
            ran += 1;
        }
        for s in subcommands(&help) {
            let mut next = cmd.clone();
            next.push(s);
            todo.push(next);
        }
    }
    let _ = std::fs::remove_dir_all(&dir);
    // catcheck, its 15 visible commands, 5 gripper subcommands, enumerate merge.
    assert!(pages >= 22, "{pages} help pages");
    assert!(ran >= 2 * pages - 10, "{ran} examples run");
}
