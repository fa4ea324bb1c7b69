//! Output files are whole or absent (GUIDE.md, conventions): every file `catcheck` writes goes
//! to a temporary `.NAME.tmp-PID` beside it and is renamed when complete; Ctrl-C (SIGINT) ends
//! the command with status 130, removes the temporaries and leaves existing targets unchanged.
//!
//! The long runs are interrupted once they have started writing (their temporary exists); no
//! timing decides a pass. The files of `gripper fig4` are one set: an interrupted run leaves
//! the earlier figure as it was.

use catcheck_gen::files::{file_names, fresh_dir};

use std::path::Path;
use std::process::{Child, Command, Stdio};

fn bin() -> &'static str {
    env!("CARGO_BIN_EXE_catcheck")
}

fn temporaries(d: &Path) -> Vec<String> {
    file_names(d)
        .into_iter()
        .filter(|n| n.contains(".tmp-"))
        .collect()
}

/// Waits until `ready()` holds while the child still runs; panics if the child ends first.
fn wait_until(child: &mut Child, what: &str, ready: impl Fn() -> bool) {
    loop {
        if ready() {
            return;
        }
        if let Some(st) = child.try_wait().unwrap() {
            panic!("the command ended ({st}) before {what}");
        }
        std::thread::sleep(std::time::Duration::from_millis(50));
    }
}

/// Sends SIGINT to `child` and returns its exit code and standard error.
fn interrupt(child: Child) -> (Option<i32>, String) {
    let st = Command::new("kill")
        .args(["-INT", &child.id().to_string()])
        .status()
        .unwrap();
    assert!(st.success(), "kill -INT failed: {st}");
    let out = child.wait_with_output().unwrap();
    (
        out.status.code(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

fn spawn(args: &[&str]) -> Child {
    Command::new(bin())
        .args(args)
        .stdout(Stdio::null())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap()
}

#[test]
fn an_interrupted_emit_leaves_the_old_file_and_no_temporary() {
    let d = fresh_dir("interrupt-emit");
    let out = d.join("cats.txt");
    std::fs::write(&out, "old\n").unwrap();
    let o = out.to_str().unwrap();
    // tens of seconds on one thread: interrupted long before the end
    let mut child = spawn(&["enumerate", "--arrows", "8", "--threads", "1", "--emit", o]);
    let d2 = d.clone();
    wait_until(&mut child, "its temporary file appeared", || {
        !temporaries(&d2).is_empty()
    });
    let (code, err) = interrupt(child);
    assert_eq!(code, Some(130), "stderr: {err}");
    assert!(err.contains("catcheck: interrupted"), "stderr: {err}");
    assert_eq!(std::fs::read_to_string(&out).unwrap(), "old\n");
    assert_eq!(file_names(&d), ["cats.txt"]);
    let _ = std::fs::remove_dir_all(&d);
}

#[test]
fn an_interrupted_emit_to_a_new_file_leaves_nothing() {
    let d = fresh_dir("interrupt-emit-new");
    let out = d.join("cats.txt");
    let o = out.to_str().unwrap();
    let mut child = spawn(&["enumerate", "--arrows", "8", "--threads", "1", "--emit", o]);
    let d2 = d.clone();
    wait_until(&mut child, "its temporary file appeared", || {
        !temporaries(&d2).is_empty()
    });
    let (code, err) = interrupt(child);
    assert_eq!(code, Some(130), "stderr: {err}");
    assert!(file_names(&d).is_empty(), "{:?}", file_names(&d));
    let _ = std::fs::remove_dir_all(&d);
}

/// A file `fig4` writes is complete: a CSV ends with a newline, an SVG with `</svg>`.
fn complete(p: &Path) -> bool {
    let t = std::fs::read_to_string(p).unwrap();
    match p.extension().and_then(|e| e.to_str()) {
        Some("svg") => t.trim_end().ends_with("</svg>"),
        Some("csv") => t.ends_with('\n') && t.lines().count() > 1,
        _ => false,
    }
}

#[test]
fn an_interrupted_fig4_leaves_the_earlier_figure_as_it_was() {
    let d = fresh_dir("interrupt-fig4");
    let out = d.join("f4");
    let o = out.to_str().unwrap();
    // an earlier, small figure
    let r = Command::new(bin())
        .args(["gripper", "fig4", "--out", o])
        .args(["--runs", "2", "--cycles", "50", "--threads", "1"])
        .output()
        .unwrap();
    assert_eq!(r.status.code(), Some(0));
    let read = |n: &String| std::fs::read(out.join(n)).unwrap();
    let before: Vec<_> = file_names(&out)
        .into_iter()
        .map(|n| (read(&n), n))
        .collect();
    assert_eq!(before.len(), 16);
    // the default 1000 runs of 3000 cycles for panels D and F, on one thread: many seconds;
    // panels A and B are written (under their temporary names) first
    let mut child = spawn(&["gripper", "fig4", "--out", o, "--threads", "1"]);
    let out2 = out.clone();
    wait_until(&mut child, "panel B was written", || {
        temporaries(&out2)
            .iter()
            .any(|n| n.starts_with(".fig4b.svg"))
    });
    let (code, err) = interrupt(child);
    assert_eq!(code, Some(130), "stderr: {err}");
    assert!(temporaries(&out).is_empty(), "{:?}", file_names(&out));
    let after: Vec<_> = file_names(&out)
        .into_iter()
        .map(|n| (read(&n), n))
        .collect();
    assert!(
        after == before,
        "the earlier figure changed: {:?}",
        file_names(&out)
    );
    for f in file_names(&out) {
        assert!(complete(&out.join(&f)), "{f} is not complete");
    }
    let _ = std::fs::remove_dir_all(&d);
}

#[test]
fn a_normal_run_leaves_exactly_the_complete_files() {
    let d = fresh_dir("interrupt-normal");
    let out = d.join("cats.txt");
    std::fs::write(&out, "old\n").unwrap();
    let o = out.to_str().unwrap();
    let r = Command::new(bin())
        .args(["enumerate", "--arrows", "4", "--emit", o, "--json"])
        .output()
        .unwrap();
    assert_eq!(r.status.code(), Some(0));
    let j: serde_json::Value = serde_json::from_slice(&r.stdout).unwrap();
    assert_eq!(j["count"], "55");
    let text = std::fs::read_to_string(&out).unwrap();
    assert_eq!(text.lines().count(), 55);
    assert!(text.ends_with("]]\n"));
    assert_eq!(file_names(&d), ["cats.txt"]);

    let f4 = d.join("f4");
    let r = Command::new(bin())
        .args(["gripper", "fig4", "--out", f4.to_str().unwrap()])
        .args(["--runs", "2", "--cycles", "200", "--threads", "1"])
        .output()
        .unwrap();
    assert_eq!(
        r.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&r.stderr)
    );
    let files = file_names(&f4);
    assert!(files.contains(&"fig4f.svg".to_string()), "{files:?}");
    for f in &files {
        assert!(complete(&f4.join(f)), "{f} is not complete");
    }
    let _ = std::fs::remove_dir_all(&d);
}

#[test]
fn emit_to_a_device_writes_directly() {
    // `/dev/stdout` is not renamed over: the categories come out on standard output
    let r = Command::new(bin())
        .args(["enumerate", "--arrows", "3", "--emit", "/dev/stdout"])
        .output()
        .unwrap();
    assert_eq!(r.status.code(), Some(0));
    let text = String::from_utf8_lossy(&r.stdout);
    assert!(text.starts_with("[[0, 1, 2]"), "{text}");
}
