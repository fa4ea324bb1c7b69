//! Output files that are whole or absent: [`AtomicFile`] writes under a temporary name in the
//! target's directory and renames over the target only on [`AtomicFile::commit`].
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
        let mut target = target.to_path_buf();
        if std::fs::symlink_metadata(&target).is_ok_and(|m| m.file_type().is_symlink()) {
            if let Ok(real) = std::fs::canonicalize(&target) {
                target = real;
            }
        }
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

/// A set of files written into one folder that are all there or none: each file is whole or
/// absent by itself ([`write_whole`]), and when one write fails the files this set already
/// wrote are removed too (a figure, or a table and its charts, is never left in part).
#[derive(Debug)]
pub struct FileSet {
    dir: PathBuf,
    written: Vec<PathBuf>,
}

impl FileSet {
    /// A set of files in `dir` (which must exist).
    pub fn new(dir: &Path) -> FileSet {
        FileSet {
            dir: dir.to_path_buf(),
            written: Vec::new(),
        }
    }

    /// Writes `dir/name` whole. On an error, every file this set wrote before is removed and
    /// the error is returned with the path that failed.
    pub fn write(&mut self, name: &str, bytes: &[u8]) -> Result<(), (PathBuf, std::io::Error)> {
        let p = self.dir.join(name);
        if let Err(e) = write_whole(&p, bytes) {
            for f in self.written.drain(..) {
                let _ = std::fs::remove_file(f);
            }
            return Err((p, e));
        }
        self.written.push(p);
        Ok(())
    }

    /// The names written so far, in order.
    pub fn names(&self) -> Vec<String> {
        self.written
            .iter()
            .filter_map(|p| p.file_name().map(|n| n.to_string_lossy().into_owned()))
            .collect()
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
}
