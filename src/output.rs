//! Output files that are whole or absent: [`AtomicFile`] writes under a temporary name in the
//! target's directory and renames over the target only on [`AtomicFile::commit`]; a
//! [`FileSet`] does so for a set of files in one folder, all new or all old.
//!
//! Design decisions:
//! - The temporary is `.NAME.tmp-PID` beside the target, so that the final rename stays on one
//!   file system (a rename there is atomic: a reader sees the old file or the new one, never a
//!   part). Dropped without a commit (an error, a panic that unwinds), the temporary is removed.
//! - A target that exists and is not a regular file (`/dev/stdout`, a character device, a FIFO)
//!   is written directly: renaming onto it would replace the device node, not write to it.
//! - Every live temporary is in one process-wide registry, so that a signal handler (the
//!   `catcheck` command's Ctrl-C) can remove them all with [`remove_temporaries`] before it ends
//!   the process. The registry's lock is held while a temporary is created, renamed or removed,
//!   and `remove_temporaries` never releases it: after it, no temporary is created or renamed.

use std::fs::File;
use std::io::{BufWriter, Write};
use std::path::{Path, PathBuf};
use std::sync::{Mutex, MutexGuard};

/// The live temporary files of this process.
static LIVE: Mutex<Vec<PathBuf>> = Mutex::new(Vec::new());

fn live() -> MutexGuard<'static, Vec<PathBuf>> {
    LIVE.lock().unwrap_or_else(|e| e.into_inner())
}

/// A file being written: under a temporary name until [`AtomicFile::commit`], or directly when
/// the target is not a regular file. Implements [`Write`] (buffered).
#[derive(Debug)]
pub struct AtomicFile {
    out: Option<BufWriter<File>>,
    /// The target (symbolic links resolved, so that a link keeps pointing to the new file).
    target: PathBuf,
    /// The temporary; `None` when the target is written directly.
    temp: Option<PathBuf>,
}

/// The temporary name of `target`: `.NAME.tmp-PID` in the same directory.
pub(crate) fn temporary_name(target: &Path) -> PathBuf {
    let name = target
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_default();
    target.with_file_name(format!(".{name}.tmp-{}", std::process::id()))
}

impl AtomicFile {
    /// Starts writing `target`. Fails as [`File::create`] would (a missing directory, no
    /// permission); the target itself is untouched until the commit.
    pub fn create(target: &Path) -> std::io::Result<AtomicFile> {
        let target = resolved(target.to_path_buf());
        match std::fs::metadata(&target) {
            Ok(m) if !m.is_file() => {
                let f = std::fs::OpenOptions::new()
                    .write(true)
                    .truncate(true)
                    .open(&target)?;
                return Ok(AtomicFile {
                    out: Some(BufWriter::new(f)),
                    target,
                    temp: None,
                });
            }
            _ => {}
        }
        if target.file_name().is_none() {
            return Err(std::io::Error::new(
                std::io::ErrorKind::InvalidInput,
                "not a file name",
            ));
        }
        let temp = temporary_name(&target);
        let mut reg = live();
        let f = File::create(&temp)?;
        reg.push(temp.clone());
        drop(reg);
        Ok(AtomicFile {
            out: Some(BufWriter::new(f)),
            target,
            temp: Some(temp),
        })
    }

    /// Flushes, syncs and renames the temporary over the target: from here on the target holds
    /// everything written. On an error the temporary is removed and the target is untouched.
    pub fn commit(mut self) -> std::io::Result<()> {
        let out = self.out.take().expect("an uncommitted file");
        let f = out.into_inner().map_err(|e| e.into_error())?;
        let Some(temp) = self.temp.take() else {
            return Ok(());
        };
        let synced = f.sync_all();
        drop(f);
        let mut reg = live();
        let done = synced.and_then(|()| std::fs::rename(&temp, &self.target));
        if done.is_err() {
            let _ = std::fs::remove_file(&temp);
        }
        reg.retain(|p| p != &temp);
        done
    }
}

impl Write for AtomicFile {
    fn write(&mut self, buf: &[u8]) -> std::io::Result<usize> {
        self.out.as_mut().expect("an uncommitted file").write(buf)
    }

    fn flush(&mut self) -> std::io::Result<()> {
        self.out.as_mut().expect("an uncommitted file").flush()
    }
}

impl Drop for AtomicFile {
    fn drop(&mut self) {
        if let Some(temp) = self.temp.take() {
            self.out = None;
            let mut reg = live();
            let _ = std::fs::remove_file(&temp);
            reg.retain(|p| p != &temp);
        }
    }
}

/// Writes `bytes` to `target` whole: through an [`AtomicFile`], committed.
pub fn write_whole(target: &Path, bytes: &[u8]) -> std::io::Result<()> {
    let mut f = AtomicFile::create(target)?;
    f.write_all(bytes)?;
    f.commit()
}

/// How a streamed write ([`write_streamed`]) did not end with the file written.
#[derive(Debug)]
#[non_exhaustive]
pub enum StreamError {
    /// The stop check said stop (a deadline, a memory limit, an interrupt): nothing was left
    /// behind.
    Stopped,
    /// The write failed (the temporary is removed, the target untouched).
    Io(std::io::Error),
}

impl std::fmt::Display for StreamError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            StreamError::Stopped => f.write_str("stopped while writing"),
            StreamError::Io(e) => write!(f, "{e}"),
        }
    }
}

impl std::error::Error for StreamError {}

/// A streamed write looks at its stop check every this many bytes.
pub const STREAM_CHECK_EVERY: usize = 1 << 16;

/// The writer [`write_streamed`] hands its writing function: writes through to the file and
/// fails (an error of kind [`std::io::ErrorKind::Other`]) once the stop check says stop,
/// looked at every [`STREAM_CHECK_EVERY`] bytes.
struct Checked<'a, W: Write> {
    out: W,
    stop: &'a dyn Fn() -> bool,
    since: usize,
    stopped: bool,
}

impl<W: Write> Write for Checked<'_, W> {
    fn write(&mut self, buf: &[u8]) -> std::io::Result<usize> {
        if self.stopped {
            return Err(std::io::Error::other("stopped"));
        }
        self.since += buf.len();
        if self.since >= STREAM_CHECK_EVERY {
            self.since = 0;
            if (self.stop)() {
                self.stopped = true;
                return Err(std::io::Error::other("stopped"));
            }
        }
        self.out.write(buf)
    }

    fn flush(&mut self) -> std::io::Result<()> {
        self.out.flush()
    }
}

/// Writes `target` whole or not at all, as it is made: `write` writes into an [`AtomicFile`]
/// (buffered) instead of building the whole text in memory first, and the write stops
/// ([`StreamError::Stopped`], no file left, the target untouched) once `stop` says so; `stop`
/// is looked at before the file is created, every [`STREAM_CHECK_EVERY`] bytes, and before
/// the commit.
pub fn write_streamed(
    target: &Path,
    stop: &dyn Fn() -> bool,
    write: impl FnOnce(&mut dyn Write) -> std::io::Result<()>,
) -> Result<(), StreamError> {
    if stop() {
        return Err(StreamError::Stopped);
    }
    let f = AtomicFile::create(target).map_err(StreamError::Io)?;
    let mut w = Checked {
        out: f,
        stop,
        since: 0,
        stopped: false,
    };
    let done = write(&mut w);
    let Checked { out, stopped, .. } = w;
    if stopped {
        return Err(StreamError::Stopped);
    }
    done.map_err(StreamError::Io)?;
    if stop() {
        return Err(StreamError::Stopped);
    }
    out.commit().map_err(StreamError::Io)
}

/// A set of files written into one folder that are all new or all old: the whole set is one
/// commit ([`FileSet::commit`]). Until then every file is written under its temporary name
/// `.NAME.tmp-PID` beside its target (as [`AtomicFile`] does) and the folder's files are as they
/// were; dropped without a commit (an error, a time limit, a panic that unwinds), the set
/// removes its temporaries and changes nothing.
///
/// Design decisions:
/// - The commit replaces the set file by file, keeping the old set until the new one is
///   complete: each old target is first linked (hard link; a copy where the file system has
///   none) to a backup `.NAME.tmp-PID.old`, then the new file is renamed over it (a reader sees
///   the old file or the new one at every moment); when a rename fails, the files already
///   replaced are restored from their backups and the new ones that had no old file are
///   removed, so the folder is as it was. On success the backups are removed.
/// - Rather than a temporary folder swapped in by rename, because the folder may hold other
///   files (the user's own, or `--out .`), be a mount point or belong to someone else: only the
///   set's own names are replaced, every other file of the folder is left alone.
/// - The commit holds the registry's lock of the temporaries throughout (creating, renaming,
///   restoring and removing), so that Ctrl-C ([`remove_temporaries`]) waits for it to finish or
///   to roll back: an interrupted command leaves the whole old set or the whole new one.
/// - Limits: a process killed outright (SIGKILL, a power cut) in the middle of the commit (a
///   few renames) can leave part of the new set beside part of the old one, and backups; a
///   restoring rename that itself fails (it is a rename within one folder) is reported in the
///   error. A target that exists and is not a regular file (a directory, a device) is refused
///   when its file is written, before the commit.
#[derive(Debug)]
pub struct FileSet {
    dir: PathBuf,
    staged: Vec<Staged>,
    /// The folders [`FileSet::create_in`] made, deepest first: removed again (when empty) if
    /// the set is dropped without a commit.
    created: Vec<PathBuf>,
    committed: bool,
}

/// A file of a [`FileSet`], complete under its temporary name.
#[derive(Debug)]
struct Staged {
    name: String,
    /// The target (symbolic links resolved).
    target: PathBuf,
    /// The temporary, registered in [`LIVE`]; `None` once renamed or removed.
    temp: Option<PathBuf>,
}

impl Drop for Staged {
    fn drop(&mut self) {
        if let Some(temp) = self.temp.take() {
            let mut reg = live();
            let _ = std::fs::remove_file(&temp);
            reg.retain(|p| p != &temp);
        }
    }
}

/// The backup name of `target` during a commit: `.NAME.tmp-PID.old` in the same directory.
fn backup_name(target: &Path) -> PathBuf {
    let mut name = temporary_name(target).into_os_string();
    name.push(".old");
    PathBuf::from(name)
}

/// `target` with a symbolic link resolved (as [`AtomicFile::create`] does), so that a link
/// keeps pointing to the new file.
fn resolved(target: PathBuf) -> PathBuf {
    if std::fs::symlink_metadata(&target).is_ok_and(|m| m.file_type().is_symlink()) {
        if let Ok(real) = std::fs::canonicalize(&target) {
            return real;
        }
    }
    target
}

impl FileSet {
    /// A set of files in `dir` (which must exist).
    pub fn new(dir: &Path) -> FileSet {
        FileSet {
            dir: dir.to_path_buf(),
            staged: Vec::new(),
            created: Vec::new(),
            committed: false,
        }
    }

    /// A set of files in `dir`, creating it (and its missing parents) first; the folders it
    /// created are removed again, when empty, if the set is dropped without a commit.
    pub fn create_in(dir: &Path) -> std::io::Result<FileSet> {
        let mut missing = Vec::new();
        let mut d = Some(dir);
        while let Some(p) = d.filter(|p| !p.as_os_str().is_empty() && !p.exists()) {
            missing.push(p.to_path_buf());
            d = p.parent();
        }
        std::fs::create_dir_all(dir)?;
        let mut set = FileSet::new(dir);
        set.created = missing;
        Ok(set)
    }

    /// Writes `dir/name` whole under its temporary name, to be renamed into place by
    /// [`FileSet::commit`] (a name written again replaces its earlier text). On an error every
    /// file of the set is removed (nothing in the folder has changed) and the error is
    /// returned with the path that failed.
    pub fn write(&mut self, name: &str, bytes: &[u8]) -> Result<(), (PathBuf, std::io::Error)> {
        let p = self.dir.join(name);
        let target = resolved(p.clone());
        // A name written again: its earlier temporary goes first (the new one has its name).
        self.staged.retain(|s| s.target != target);
        match self.stage(&p, target, bytes) {
            Ok(s) => {
                self.staged.push(s);
                Ok(())
            }
            Err(e) => {
                self.staged.clear();
                Err((p, e))
            }
        }
    }

    /// Writes `bytes` to the temporary of `target` (`p` resolved) and syncs it.
    fn stage(&self, p: &Path, target: PathBuf, bytes: &[u8]) -> std::io::Result<Staged> {
        if let Ok(m) = std::fs::metadata(&target) {
            if !m.is_file() {
                let what = if m.is_dir() {
                    "a directory"
                } else {
                    "not a regular file"
                };
                return Err(std::io::Error::new(
                    std::io::ErrorKind::InvalidInput,
                    format!("the target is {what}, not a file of a set written whole"),
                ));
            }
        }
        if target.file_name().is_none() {
            return Err(std::io::Error::new(
                std::io::ErrorKind::InvalidInput,
                "not a file name",
            ));
        }
        let temp = temporary_name(&target);
        let f = {
            let mut reg = live();
            let f = File::create(&temp)?;
            reg.push(temp.clone());
            f
        };
        let staged = Staged {
            name: p
                .file_name()
                .map(|n| n.to_string_lossy().into_owned())
                .unwrap_or_default(),
            target,
            temp: Some(temp),
        };
        let mut out = BufWriter::new(f);
        out.write_all(bytes)?;
        let f = out.into_inner().map_err(|e| e.into_error())?;
        f.sync_all()?;
        Ok(staged)
    }

    /// The names written so far, in order.
    pub fn names(&self) -> Vec<String> {
        self.staged.iter().map(|s| s.name.clone()).collect()
    }

    /// Renames every file of the set into place, all of them or none (see the type's doc): on
    /// an error the folder is as it was before the commit, and the error is returned with the
    /// path that failed.
    pub fn commit(mut self) -> Result<(), (PathBuf, std::io::Error)> {
        let mut staged = std::mem::take(&mut self.staged);
        let mut reg = live();
        // (target, its backup if it had an old file) for each file renamed into place
        let mut done: Vec<(PathBuf, Option<PathBuf>)> = Vec::new();
        let mut failed = None;
        for s in &mut staged {
            let Some(temp) = s.temp.clone() else {
                continue;
            };
            let mut backup = None;
            if std::fs::symlink_metadata(&s.target).is_ok_and(|m| m.is_file()) {
                let b = backup_name(&s.target);
                let _ = std::fs::remove_file(&b);
                reg.push(b.clone());
                let kept = std::fs::hard_link(&s.target, &b)
                    .or_else(|_| std::fs::copy(&s.target, &b).map(|_| ()));
                if let Err(e) = kept {
                    let _ = std::fs::remove_file(&b);
                    reg.retain(|p| p != &b);
                    failed = Some((s.target.clone(), e));
                    break;
                }
                backup = Some(b);
            }
            if let Err(e) = std::fs::rename(&temp, &s.target) {
                if let Some(b) = &backup {
                    let _ = std::fs::remove_file(b);
                    reg.retain(|p| p != b);
                }
                failed = Some((s.target.clone(), e));
                break;
            }
            reg.retain(|p| p != &temp);
            s.temp = None;
            done.push((s.target.clone(), backup));
        }
        let result = match failed {
            None => {
                for b in done.iter().filter_map(|(_, b)| b.as_ref()) {
                    let _ = std::fs::remove_file(b);
                }
                Ok(())
            }
            Some((path, e)) => {
                // Back to the old set: each replaced file from its backup, each new one removed.
                let mut not_restored = Vec::new();
                for (target, backup) in done.iter().rev() {
                    let undone = match backup {
                        Some(b) => std::fs::rename(b, target),
                        None => std::fs::remove_file(target),
                    };
                    if let Err(e) = undone {
                        not_restored.push(format!("{}: {e}", target.display()));
                        // The backup is then the old file's only copy: it stays.
                        if let Some(b) = backup {
                            reg.retain(|p| p != b);
                        }
                    }
                }
                if not_restored.is_empty() {
                    Err((path, e))
                } else {
                    let why = format!("{e}; and could not restore {}", not_restored.join(", "));
                    Err((path, std::io::Error::new(e.kind(), why)))
                }
            }
        };
        for b in done.iter().filter_map(|(_, b)| b.as_ref()) {
            reg.retain(|p| p != b);
        }
        for s in &mut staged {
            if let Some(temp) = s.temp.take() {
                let _ = std::fs::remove_file(&temp);
                reg.retain(|p| p != &temp);
            }
        }
        drop(reg);
        self.committed = result.is_ok();
        result
    }
}

impl Drop for FileSet {
    fn drop(&mut self) {
        self.staged.clear();
        if !self.committed {
            for d in &self.created {
                if std::fs::remove_dir(d).is_err() {
                    break;
                }
            }
        }
    }
}

/// Removes every live temporary file and keeps the registry locked for the rest of the
/// process, so that no temporary is created or renamed afterwards: for a handler that ends the
/// process next (Ctrl-C). Returns how many it removed.
pub fn remove_temporaries() -> usize {
    let reg = live();
    let mut n = 0;
    for p in reg.iter() {
        if std::fs::remove_file(p).is_ok() {
            n += 1;
        }
    }
    // Never unlocked: the process is about to end.
    std::mem::forget(reg);
    n
}

/// [`remove_temporaries`] for the out-of-memory handler ([`crate::memory`]): the same, unless
/// the registry is locked (perhaps by the very thread that ran out of memory while it held the
/// lock): then nothing is removed rather than waiting forever.
pub(crate) fn remove_temporaries_if_free() -> usize {
    let Ok(reg) = LIVE.try_lock() else {
        return 0;
    };
    let mut n = 0;
    for p in reg.iter() {
        if std::fs::remove_file(p).is_ok() {
            n += 1;
        }
    }
    std::mem::forget(reg);
    n
}

#[cfg(test)]
mod tests {
    use super::*;

    fn dir(tag: &str) -> PathBuf {
        let d = std::env::temp_dir().join(format!("catcheck-output-{tag}-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&d);
        std::fs::create_dir_all(&d).unwrap();
        d
    }

    fn names(d: &Path) -> Vec<String> {
        let mut v: Vec<String> = std::fs::read_dir(d)
            .unwrap()
            .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
            .collect();
        v.sort();
        v
    }

    #[test]
    fn commit_renames_and_drop_removes() {
        let d = dir("commit");
        let t = d.join("a.txt");
        std::fs::write(&t, "old").unwrap();
        let mut f = AtomicFile::create(&t).unwrap();
        f.write_all(b"new").unwrap();
        assert_eq!(std::fs::read_to_string(&t).unwrap(), "old");
        assert_eq!(names(&d).len(), 2);
        f.commit().unwrap();
        assert_eq!(std::fs::read_to_string(&t).unwrap(), "new");
        assert_eq!(names(&d), ["a.txt"]);

        let mut g = AtomicFile::create(&t).unwrap();
        g.write_all(b"partial").unwrap();
        drop(g);
        assert_eq!(std::fs::read_to_string(&t).unwrap(), "new");
        assert_eq!(names(&d), ["a.txt"]);
        let _ = std::fs::remove_dir_all(&d);
    }

    #[test]
    fn a_missing_directory_is_an_error_and_leaves_nothing() {
        let d = dir("missing");
        let e = AtomicFile::create(&d.join("no/such/x")).unwrap_err();
        assert_eq!(e.kind(), std::io::ErrorKind::NotFound);
        assert!(names(&d).is_empty());
        let _ = std::fs::remove_dir_all(&d);
    }

    #[test]
    fn a_stopped_stream_leaves_no_file_and_a_whole_one_is_committed() {
        let d = dir("stream");
        let t = d.join("s.json");
        let big = vec![b'x'; 4 * STREAM_CHECK_EVERY];
        let calls = std::cell::Cell::new(0);
        let stop = || {
            calls.set(calls.get() + 1);
            calls.get() > 2
        };
        let r = write_streamed(&t, &stop, |w| w.write_all(&big));
        assert!(matches!(r, Err(StreamError::Stopped)), "{r:?}");
        assert!(names(&d).is_empty(), "{:?}", names(&d));
        write_streamed(&t, &|| false, |w| w.write_all(&big)).unwrap();
        assert_eq!(std::fs::read(&t).unwrap().len(), big.len());
        assert_eq!(names(&d), ["s.json"]);
        let _ = std::fs::remove_dir_all(&d);
    }

    #[test]
    fn a_device_is_written_directly() {
        let f = AtomicFile::create(Path::new("/dev/null")).unwrap();
        assert!(f.temp.is_none());
        f.commit().unwrap();
        assert!(Path::new("/dev/null").exists());
    }
    #[test]
    fn a_file_set_is_all_new_or_all_old() {
        let d = dir("set");
        std::fs::write(d.join("a.csv"), "old a").unwrap();
        std::fs::write(d.join("mine.txt"), "the user's").unwrap();
        // Written but not committed: the folder is as it was.
        let mut s = FileSet::new(&d);
        s.write("a.csv", b"new a").unwrap();
        s.write("b.csv", b"new b").unwrap();
        assert_eq!(std::fs::read_to_string(d.join("a.csv")).unwrap(), "old a");
        assert!(!d.join("b.csv").exists());
        assert_eq!(s.names(), ["a.csv", "b.csv"]);
        drop(s);
        assert_eq!(names(&d), ["a.csv", "mine.txt"]);
        // Committed: every file of the set is new, the others are left alone.
        let mut s = FileSet::new(&d);
        s.write("a.csv", b"new a").unwrap();
        s.write("b.csv", b"new b").unwrap();
        s.commit().unwrap();
        assert_eq!(std::fs::read_to_string(d.join("a.csv")).unwrap(), "new a");
        assert_eq!(std::fs::read_to_string(d.join("b.csv")).unwrap(), "new b");
        assert_eq!(names(&d), ["a.csv", "b.csv", "mine.txt"]);
        let _ = std::fs::remove_dir_all(&d);
    }

    #[test]
    fn a_failed_commit_restores_the_old_set() {
        let d = dir("set-rollback");
        for n in ["a", "b", "c"] {
            std::fs::write(d.join(n), format!("old {n}")).unwrap();
        }
        let mut s = FileSet::new(&d);
        for n in ["a", "b", "c", "d"] {
            s.write(n, format!("new {n}").as_bytes()).unwrap();
        }
        // `c` becomes a folder after it was written: its rename fails in the commit, after `a`
        // and `b` were replaced.
        std::fs::remove_file(d.join("c")).unwrap();
        std::fs::create_dir(d.join("c")).unwrap();
        std::fs::write(d.join("c/inside"), "x").unwrap();
        let (p, _) = s.commit().unwrap_err();
        assert_eq!(p, d.join("c"));
        assert_eq!(std::fs::read_to_string(d.join("a")).unwrap(), "old a");
        assert_eq!(std::fs::read_to_string(d.join("b")).unwrap(), "old b");
        assert!(d.join("c").is_dir());
        assert_eq!(names(&d), ["a", "b", "c"]);
        let _ = std::fs::remove_dir_all(&d);
    }

    #[test]
    fn a_file_set_refuses_a_folder_as_a_file_and_changes_nothing() {
        let d = dir("set-folder");
        std::fs::write(d.join("a"), "old a").unwrap();
        std::fs::create_dir(d.join("b")).unwrap();
        let mut s = FileSet::new(&d);
        s.write("a", b"new a").unwrap();
        let (p, e) = s.write("b", b"new b").unwrap_err();
        assert_eq!(p, d.join("b"));
        assert!(e.to_string().contains("a directory"), "{e}");
        assert!(s.names().is_empty());
        drop(s);
        assert_eq!(std::fs::read_to_string(d.join("a")).unwrap(), "old a");
        assert_eq!(names(&d), ["a", "b"]);
        let _ = std::fs::remove_dir_all(&d);
    }

    #[test]
    fn a_file_set_removes_the_folders_it_made_unless_committed() {
        let d = dir("set-create");
        let out = d.join("x/y");
        let mut s = FileSet::create_in(&out).unwrap();
        s.write("a", b"a").unwrap();
        drop(s);
        assert!(names(&d).is_empty());
        let mut s = FileSet::create_in(&out).unwrap();
        s.write("a", b"a").unwrap();
        s.commit().unwrap();
        assert_eq!(names(&out), ["a"]);
        let _ = std::fs::remove_dir_all(&d);
    }
}
