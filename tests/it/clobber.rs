//! Outputs are whole or absent and never clobber an input. An output flag
//! naming an input file (by any spelling) is refused with exit 2 naming both; `--emit` leaves
//! an existing file alone until the work is done; a full disk leaves no part of `gripper fig4`.

use catcheck_gen::files::fresh_dir;

use std::path::Path;
use std::process::Command;

const EXE: &str = env!("CARGO_BIN_EXE_catcheck");

fn run(d: &Path, args: &[&str]) -> (Option<i32>, String) {
    let out = Command::new(EXE)
        .args(args)
        .current_dir(d)
        .output()
        .unwrap();
    (
        out.status.code(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

#[test]
fn an_output_flag_naming_an_input_is_refused() {
    let d = fresh_dir("clobber-input");
    let z3 = Path::new(env!("CARGO_MANIFEST_DIR")).join("theories/group_z3.json");
    let original = std::fs::read(&z3).unwrap();
    std::fs::write(d.join("in.json"), &original).unwrap();
    std::os::unix::fs::symlink("in.json", d.join("link.json")).unwrap();
    let cases: &[&[&str]] = &[
        &["funcat", "in.json#Z3", "in.json#Z3", "--emit", "in.json"],
        &["funcat", "in.json#Z3", "./in.json#Z3", "--emit=./in.json"],
        &["iso", "in.json", "in.json", "--certificate", "link.json"],
        &["functors", "in.json", "in.json", "--certificate", "in.json"],
    ];
    for args in cases {
        let (code, err) = run(&d, args);
        assert_eq!(code, Some(2), "{args:?}: {err}");
        assert!(
            err.contains("refusing to overwrite the input"),
            "{args:?}: {err}"
        );
        assert_eq!(
            std::fs::read(d.join("in.json")).unwrap(),
            original,
            "{args:?}"
        );
    }
    // Another file is written as before.
    let (code, err) = run(
        &d,
        &["iso", "in.json", "in.json", "--certificate", "c.json"],
    );
    assert_eq!(code, Some(0), "{err}");
    assert!(d.join("c.json").is_file());
    let _ = std::fs::remove_dir_all(&d);
}

#[test]
fn emit_keeps_the_old_file_until_the_work_is_done() {
    let d = fresh_dir("clobber-emit");
    std::fs::write(d.join("keep.txt"), "old contents\n").unwrap();
    // A run that fails after parsing (a timeout of zero is undecided, or a refused size):
    // either way keep.txt must be as it was while and after the command ran.
    let mut child = Command::new(EXE)
        .args(["enumerate", "--arrows", "9", "--emit", "keep.txt"])
        .current_dir(&d)
        .stdout(std::process::Stdio::null())
        .stderr(std::process::Stdio::null())
        .spawn()
        .unwrap();
    std::thread::sleep(std::time::Duration::from_millis(300));
    let during = std::fs::read_to_string(d.join("keep.txt")).unwrap();
    let _ = child.kill();
    let _ = child.wait();
    assert_eq!(during, "old contents\n");
    let _ = std::fs::remove_dir_all(&d);
}

/// Mounts a tmpfs of `size` (`64k`) on `d`; `false`, with the reason printed, when it cannot
/// (not root): the test is then skipped.
fn mount_tmpfs(d: &std::path::Path, size: &str) -> bool {
    let ok = Command::new("mount")
        .args(["-t", "tmpfs", "-o", &format!("size={size}"), "tmpfs"])
        .arg(d)
        .status()
        .is_ok_and(|s| s.success());
    if !ok {
        eprintln!("skipped: cannot mount a small tmpfs (not root?)");
    }
    ok
}

/// A 64 KiB tmpfs: `gripper fig4` fills it, exits 2 and leaves no file behind.
#[test]
fn a_full_disk_leaves_no_part_of_fig4() {
    let d = fresh_dir("clobber-fig4");
    if !mount_tmpfs(&d, "64k") {
        return;
    }
    let out = d.join("f");
    let o = Command::new(EXE)
        .args([
            "gripper", "fig4", "--runs", "10", "--cycles", "1500", "--out",
        ])
        .arg(&out)
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&o.stderr).into_owned();
    let left: Vec<_> = std::fs::read_dir(&out)
        .map(|r| r.map(|e| e.unwrap().file_name()).collect())
        .unwrap_or_default();
    let _ = Command::new("umount").arg(&d).status();
    let _ = std::fs::remove_dir_all(&d);
    assert_eq!(o.status.code(), Some(2), "{err}");
    assert!(err.contains("No space left on device"), "{err}");
    assert!(left.is_empty(), "{left:?}");
}

/// An 8 KiB tmpfs: `gripper accuracy` writes two of its six files, fails on the third, exits 2
/// and removes the two (its tables and charts are all there or none).
#[test]
fn a_full_disk_leaves_no_part_of_accuracy() {
    let d = fresh_dir("clobber-accuracy");
    if !mount_tmpfs(&d, "8k") {
        return;
    }
    let o = Command::new(EXE)
        .args([
            "gripper",
            "accuracy",
            "--runs-list",
            "2,4",
            "--resamples",
            "5",
            "--cycles",
            "100",
            "--tracker-n",
            "128",
            "--tracker-runs",
            "1",
            "--out",
        ])
        .arg(&d)
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&o.stderr).into_owned();
    let left: Vec<_> = std::fs::read_dir(&d)
        .map(|r| r.map(|e| e.unwrap().file_name()).collect())
        .unwrap_or_default();
    let _ = Command::new("umount").arg(&d).status();
    let _ = std::fs::remove_dir_all(&d);
    assert_eq!(o.status.code(), Some(2), "{err}");
    assert!(err.contains("No space left on device"), "{err}");
    assert!(
        err.contains("the files written before it were removed"),
        "{err}"
    );
    assert!(left.is_empty(), "{left:?}");
}
