//! Theory files: catcheck's JSON format, and the composition-table format of the public
//! database of small categories.
//!
//! The format is documented in `docs/theory-format.md`. A theory file is one JSON object with
//! an `entries` array; each entry has a `kind` and a `name`. Every later capability adds kinds
//! to the same format. Readers never panic and never trust the input: every error names the
//! file, the JSON path (`entries[2].arrows[3].dom`) or line, what was expected and what was
//! found. A file that is well-formed but describes an invalid category is *not* a reading
//! error: it is read, and the checks of [`crate::core`] report the violation.
//!
//! This reader knows the kinds `category`, `thin`, `functor` and `natural`; a layer above adds
//! its own kinds through a [`Kinds`] value passed to [`parse_str_within`] and [`load_file_within`] (see
//! `kind`; `crate::mob` adds the categories of mobility). The reader depends on the checking
//! kernel alone.

pub mod json;
pub(crate) mod kind;
pub(crate) mod names;
pub mod spec;
pub mod table;
pub mod tape;

pub use kind::{EntryKind, Extension, Kinds, Problem};
pub use names::{NameIndex, NameLookup};

use crate::core::explicit::{BuildError, FiniteCategory, Names};
use crate::core::functor::{Functor, NaturalTransformation};
use crate::core::ids::{ArrowId, ObjId};
use crate::core::json::walk::Path as JsonPath;
use crate::core::thin::Preorder;
use crate::core::thin_functor::MonotoneMap;
use crate::core::{AnyCategory, CategoryRef};
use hashbrown::HashMap;
use json::{each, each_key, require, tuple, with_key, Node};
use std::fmt;
use std::path::Path;
use std::sync::Arc;
use tape::{Doc, JsonRef};

/// The largest theory file read (bytes).
pub const MAX_FILE_BYTES: u64 = 1 << 30;

/// What kind of reading error a [`TheoryError`] is.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[non_exhaustive]
pub enum ErrorKind {
    /// The file could not be read, is too large or is not UTF-8 text.
    Io,
    /// The text is not JSON (or a table line is not a list of lists).
    Syntax,
    /// The JSON does not describe entries of the format (wrong key, type, name, reference).
    Content,
    /// A name on the command line (`FILE#name`, `FILE:K`) does not resolve.
    Resolve,
    /// The deadline (or the stop flag) of the read's budget ([`ReadLimits`]) passed first: not an input error but an
    /// unfinished read (the command's answer is "undecided", exit status 3). The message says
    /// how far it got (`12,345 of 129,752,109 bytes read`).
    OutOfTime,
}

/// How far a read has got, told to the read observer of the budget of the read
/// ([`crate::budget::Budget::with_read_observer`]).
pub use crate::budget::ReadReport;

/// The observer of reads ([`crate::budget::Budget::with_read_observer`]).
pub use crate::budget::ReadObserver;

/// The limits of one read ([`crate::budget::Budget::read_limits`]): the readers
/// ([`read_text_within`], [`tape::parse_with`], the entries' arrays,
/// [`table::parse_matrix_with`]) look at its clock and stop flag as they go and stop with an
/// [`ErrorKind::OutOfTime`] error saying how far they got, and tell its read observer how far
/// they got when they look (every 1 MiB read, every 1024 values parsed), so that it costs
/// about as much.
pub use crate::budget::ReadLimits;

/// `1234000` as `1,234,000`.
pub fn grouped(n: u64) -> String {
    crate::core::axioms::grouped(n)
}

/// An error reading a theory file: where and what (made by [`TheoryError::at`] and
/// [`TheoryError::of`]).
#[derive(Debug, Clone, PartialEq, Eq)]
#[non_exhaustive]
pub struct TheoryError {
    /// What kind of error it is.
    pub kind: ErrorKind,
    /// The file (empty when reading a string).
    pub file: String,
    /// The JSON path, or `line L, column C`.
    pub location: String,
    /// What was expected and what was found.
    pub message: String,
}

impl TheoryError {
    /// An error in the content at a location (the file is filled in by the reader).
    pub fn at(location: &str, message: impl Into<String>) -> Self {
        TheoryError::of(ErrorKind::Content, "", location, message)
    }

    /// An error of `kind` in `file` at `location`.
    pub fn of(kind: ErrorKind, file: &str, location: &str, message: impl Into<String>) -> Self {
        TheoryError {
            kind,
            file: file.to_string(),
            location: location.to_string(),
            message: message.into(),
        }
    }

    fn in_file(mut self, file: &str) -> Self {
        if self.file.is_empty() {
            self.file = file.to_string();
        }
        self
    }
}

impl fmt::Display for TheoryError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match (self.file.is_empty(), self.location.is_empty()) {
            (false, false) => write!(f, "{}: {}: {}", self.file, self.location, self.message),
            (false, true) => write!(f, "{}: {}", self.file, self.message),
            (true, false) => write!(f, "{}: {}", self.location, self.message),
            (true, true) => write!(f, "{}", self.message),
        }
    }
}

impl std::error::Error for TheoryError {}

/// A theory file, read and resolved.
#[derive(Debug, Clone)]
pub struct Theory {
    /// The file it was read from.
    pub file: String,
    /// The entries, in file order.
    pub entries: Vec<Entry>,
}

/// One named entry.
#[derive(Debug, Clone)]
pub struct Entry {
    /// Its name.
    pub name: String,
    /// Its JSON path (`entries[3]`).
    pub path: String,
    /// The optional free-text description.
    pub description: Option<String>,
    /// What it is.
    pub body: Body,
}

/// The kinds of entries.
#[derive(Debug, Clone)]
#[non_exhaustive]
#[allow(clippy::large_enum_variant)] // a few entries per file; boxing would change the API
pub enum Body {
    /// An explicit category (`"kind": "category"`).
    Category(CategoryEntry),
    /// A thin category given by a generating relation (`"kind": "thin"`).
    Thin(Preorder),
    /// A functor between two categories of the file (`"kind": "functor"`).
    Functor(FunctorEntry),
    /// A natural transformation between two functors of the file (`"kind": "natural"`).
    Natural(NaturalEntry),
    /// An entry of a kind added to the reader (see [`Kinds`]).
    Extension(Arc<dyn Extension>),
}

/// An explicit category with the JSON paths of its given composites.
#[derive(Debug, Clone)]
pub struct CategoryEntry {
    /// The category (possibly invalid: the checks say).
    pub category: FiniteCategory,
    /// For each composite given in the file as a triple of `composition`, `(g, f)` → its JSON
    /// path (see [`CategoryEntry::composite_path`] for those of a `composition_table`).
    pub composite_paths: HashMap<(ArrowId, ArrowId), String>,
    /// The JSON path of the `composition_table`, if the composites were given as one, and the
    /// number of arrows it lists. Its cells' paths are not stored one by one (a table of
    /// 4,096 arrows has 16 million of them): [`CategoryEntry::composite_path`] makes them.
    pub table: Option<(String, usize)>,
}

impl CategoryEntry {
    /// The JSON path where the composite `g∘f` was given in the file, if it was given there:
    /// a triple of `composition`, or the cell `composition_table[g][f]` of a listed pair.
    pub fn composite_path(&self, g: ArrowId, f: ArrowId) -> Option<String> {
        if let Some(p) = self.composite_paths.get(&(g, f)) {
            return Some(p.clone());
        }
        let (path, listed) = self.table.as_ref()?;
        (g.index() < *listed && f.index() < *listed)
            .then(|| format!("{path}[{}][{}]", g.index(), f.index()))
    }
}

/// The map of a functor entry.
#[derive(Debug, Clone)]
pub enum FunctorMap {
    /// Between explicit categories.
    Explicit(Functor),
    /// Between thin categories.
    Thin(MonotoneMap),
}

/// A functor entry.
#[derive(Debug, Clone)]
pub struct FunctorEntry {
    /// The name of the source category entry.
    pub source: String,
    /// The name of the target category entry.
    pub target: String,
    /// The maps.
    pub map: FunctorMap,
}

/// A natural transformation entry.
#[derive(Debug, Clone)]
pub struct NaturalEntry {
    /// The name of the source functor entry.
    pub source: String,
    /// The name of the target functor entry.
    pub target: String,
    /// The components (explicit functors), or `None` between thin functors.
    pub components: Option<NaturalTransformation>,
    /// Whether the entry claims a natural isomorphism.
    pub iso: bool,
}

impl Theory {
    /// The entry called `name`.
    pub fn get(&self, name: &str) -> Option<&Entry> {
        self.entries.iter().find(|e| e.name == name)
    }

    /// The category of the entry called `name`, if it is a category (of either kind).
    pub fn category(&self, name: &str) -> Option<AnyCategory> {
        self.get(name).and_then(|e| e.as_category())
    }

    /// A borrowed view of the category of the entry called `name`, if it is one.
    pub(crate) fn category_view(&self, name: &str) -> Option<CategoryRef<'_>> {
        self.get(name).and_then(|e| e.view())
    }

    /// The names of the entries that are categories.
    pub fn category_names(&self) -> Vec<&str> {
        self.entries
            .iter()
            .filter(|e| e.is_category())
            .map(|e| e.name.as_str())
            .collect()
    }
}

impl Entry {
    /// The entry's kind as written in the file.
    pub fn kind(&self) -> &'static str {
        match &self.body {
            Body::Category(_) => "category",
            Body::Thin(_) => "thin",
            Body::Functor(_) => "functor",
            Body::Natural(_) => "natural",
            Body::Extension(x) => x.kind(),
        }
    }

    /// Whether this entry is a category (without building a copy of it).
    pub(crate) fn is_category(&self) -> bool {
        self.view().is_some()
    }

    /// The body of an entry of an added kind, as its concrete type `T`.
    pub fn extension<T: Extension>(&self) -> Option<&T> {
        match &self.body {
            Body::Extension(x) => x.downcast::<T>(),
            _ => None,
        }
    }

    /// This entry as a category, if it is one (a copy; see [`Entry::view`]).
    pub(crate) fn as_category(&self) -> Option<AnyCategory> {
        self.view().map(|v| v.to_owned())
    }

    /// A borrowed view of this entry's category, if it is one.
    pub fn view(&self) -> Option<CategoryRef<'_>> {
        match &self.body {
            Body::Category(c) => Some(CategoryRef::Explicit(&c.category)),
            Body::Thin(p) => Some(CategoryRef::Thin(p)),
            Body::Extension(x) => x.view(),
            Body::Functor(_) | Body::Natural(_) => None,
        }
    }
}

/// Reads and resolves a theory file with the given kinds (`-`: standard input, see
/// [`read_text_within`]) within `budget` (a caller that wants no limits passes
/// `&Budget::unlimited()`, visibly): its deadline and stop flag stop the reading, the parsing and
/// the building of the entries (an [`ErrorKind::OutOfTime`] error saying how far it got), and
/// its read observer hears how far it got.
pub fn load_file_within(
    path: &Path,
    kinds: &Kinds,
    budget: &crate::budget::Budget,
) -> Result<Theory, TheoryError> {
    let limits = budget.read_limits();
    let name = input_name(path);
    // The text is dropped once its compact tree is built (the tree takes at most about twice
    // the text's size; see [`tape`]).
    // Standard input is parsed where it is kept ([`stdin_text`]), not from a copy.
    let doc = if is_stdin(path) {
        let text = stdin_text(&limits)?;
        tape::parse_with(text, Some(ROOT_KEYS), &mut &limits).map_err(|e| e.in_file(&name))?
    } else {
        let text = read_text_with(path, &limits)?;
        tape::parse_with(&text, Some(ROOT_KEYS), &mut &limits).map_err(|e| e.in_file(&name))?
    };
    parse_doc(&doc, &limits, &name, kinds)
}

/// The path that names standard input on the command line.
pub(crate) const STDIN_PATH: &str = "-";

/// How errors name standard input (the path `-`).
pub(crate) const STDIN_NAME: &str = "standard input";

/// Whether `path` is `-`, standard input.
pub fn is_stdin(path: &Path) -> bool {
    path.as_os_str() == STDIN_PATH
}

/// How errors name the input `path`: its display form, or "standard input" for `-`.
pub fn input_name(path: &Path) -> String {
    if is_stdin(path) {
        STDIN_NAME.to_string()
    } else {
        path.display().to_string()
    }
}

/// Reads a file as UTF-8 text, with a size limit ([`MAX_FILE_BYTES`]), checked as it is read
/// ([`read_checked`]), within `budget`. The path `-` reads standard input instead, named
/// "standard input" in errors; standard input is read once, so naming `-` twice (`iso - -`)
/// reads the same text twice. Its deadline and stop flag are looked at every 1 MiB (an
/// [`ErrorKind::OutOfTime`] error saying how far it got), and its read observer hears how far
/// it got.
pub fn read_text_within(
    path: &Path,
    budget: &crate::budget::Budget,
) -> Result<String, TheoryError> {
    read_text_with(path, &budget.read_limits())
}

/// [`read_text_within`] with the read limits `limits` (the budget and layout limits of one read).
pub fn read_text_with(path: &Path, limits: &ReadLimits) -> Result<String, TheoryError> {
    if is_stdin(path) {
        return stdin_text(limits).map(str::to_string);
    }
    let name = path.display().to_string();
    limits.report(ReadReport::File(&name));
    let (file, hint) = open_limited(path, MAX_FILE_BYTES).map_err(|m| read_error(&name, m))?;
    let fd = stall_of(&file);
    read_chunks_on(file, fd, MAX_FILE_BYTES, hint, true, limits)
        .and_then(into_text)
        .map_err(|m| read_error(&name, m))
}

/// Reads at most `limit` bytes of the file at `path`: a regular file larger than `limit` is
/// refused before anything is read, and any other file (a device such as `/dev/zero`, a pipe)
/// is refused as soon as it passes the limit, so that reading never holds more than `limit`
/// bytes (plus one chunk). The error is a message in words.
pub fn read_limited(path: &Path, limit: u64) -> Result<Vec<u8>, String> {
    let (file, hint) = open_limited(path, limit)?;
    read_chunks(file, limit, hint, false, &ReadLimits::unlimited())
}

/// [`read_limited`], and the bytes must be text ([`read_checked`]).
pub fn read_limited_text(path: &Path, limit: u64) -> Result<String, String> {
    let (file, hint) = open_limited(path, limit)?;
    read_chunks(file, limit, hint, true, &ReadLimits::unlimited()).and_then(into_text)
}

/// Opens `path`, refusing a regular file above `limit`; its size when it is a regular file.
fn open_limited(path: &Path, limit: u64) -> Result<(std::fs::File, Option<u64>), String> {
    let file = open_file(path).map_err(|e| format!("cannot read: {e}"))?;
    let meta = file.metadata().map_err(|e| format!("cannot read: {e}"))?;
    if meta.is_file() && meta.len() > limit {
        return Err(format!(
            "file of {} bytes, above the limit of {limit}",
            meta.len()
        ));
    }
    Ok((file, meta.is_file().then_some(meta.len())))
}

/// Opens `path` for reading. A FIFO is opened without waiting for a writer (`O_NONBLOCK`, then
/// made blocking again): [`read_chunks`] waits for its data with `poll(2)` on the reading
/// deadline instead, so that a FIFO nobody writes to cannot hold a command past its limit.
fn open_file(path: &Path) -> std::io::Result<std::fs::File> {
    #[cfg(unix)]
    {
        use std::os::unix::fs::{FileTypeExt, OpenOptionsExt};
        if std::fs::metadata(path).is_ok_and(|m| m.file_type().is_fifo()) {
            let f = std::fs::OpenOptions::new()
                .read(true)
                .custom_flags(libc::O_NONBLOCK)
                .open(path)?;
            poll::set_blocking(&f)?;
            return Ok(f);
        }
    }
    std::fs::File::open(path)
}

/// Waiting for the bytes of a pipe, a FIFO or a terminal on the reading deadline.
#[cfg(unix)]
mod poll {
    use super::ReadLimits;
    use std::os::fd::{AsRawFd, RawFd};
    use std::time::Instant;

    /// The longest single wait, so that the stop flag (Ctrl-C) is seen this often (ms).
    const SLICE_MS: u128 = 50;

    /// Clears `O_NONBLOCK` on `f`.
    pub(super) fn set_blocking(f: &impl AsRawFd) -> std::io::Result<()> {
        let fd = f.as_raw_fd();
        // SAFETY: fcntl on a descriptor `f` owns, with flags it returned.
        let flags = unsafe { libc::fcntl(fd, libc::F_GETFL) };
        if flags < 0 {
            return Err(std::io::Error::last_os_error());
        }
        // SAFETY: as above.
        if unsafe { libc::fcntl(fd, libc::F_SETFL, flags & !libc::O_NONBLOCK) } < 0 {
            return Err(std::io::Error::last_os_error());
        }
        Ok(())
    }

    /// Whether reads of `fd` can wait for a writer (it is not a regular file or a block
    /// device): a pipe, a FIFO, a socket, a terminal.
    pub(super) fn can_stall(fd: RawFd) -> bool {
        // SAFETY: fstat into a zeroed stat buffer of the right type.
        let mut st: libc::stat = unsafe { std::mem::zeroed() };
        if unsafe { libc::fstat(fd, &mut st) } != 0 {
            return false;
        }
        let kind = st.st_mode & libc::S_IFMT;
        kind != libc::S_IFREG && kind != libc::S_IFBLK
    }

    /// Waits until `fd` has bytes (or an end, or an error, for the read to tell), looking at
    /// `limits` at least every [`SLICE_MS`]; `false` when they expired first.
    pub(super) fn wait_readable(fd: RawFd, limits: &ReadLimits) -> bool {
        loop {
            if limits.expired() {
                return false;
            }
            let ms = limits
                .deadline()
                .map_or(SLICE_MS, |d| {
                    d.saturating_duration_since(Instant::now()).as_millis() + 1
                })
                .min(SLICE_MS) as libc::c_int;
            let mut p = libc::pollfd {
                fd,
                events: libc::POLLIN,
                revents: 0,
            };
            // SAFETY: one pollfd, valid for the call.
            let r = unsafe { libc::poll(&mut p, 1, ms) };
            if r > 0 {
                return true;
            }
            if r < 0 && std::io::Error::last_os_error().kind() != std::io::ErrorKind::Interrupted {
                return true;
            }
        }
    }
}

/// The descriptor [`read_chunks`] waits on before each read (`None`: it reads without
/// waiting): that of `r` when its reads can stall ([`poll::can_stall`]).
#[cfg(unix)]
fn stall_fd(r: &impl std::os::fd::AsRawFd) -> Option<i32> {
    let fd = r.as_raw_fd();
    poll::can_stall(fd).then_some(fd)
}

/// [`stall_fd`] where there is one (unix), else `None`.
fn stall_of<T>(_r: &T) -> Option<i32>
where
    T: MaybeFd,
{
    _r.stall()
}

/// A reader whose descriptor [`read_chunks_on`] may wait on.
trait MaybeFd {
    /// Its descriptor, when its reads can stall.
    fn stall(&self) -> Option<i32>;
}

#[cfg(unix)]
impl<T: std::os::fd::AsRawFd> MaybeFd for T {
    fn stall(&self) -> Option<i32> {
        stall_fd(self)
    }
}

#[cfg(not(unix))]
impl<T> MaybeFd for T {
    fn stall(&self) -> Option<i32> {
        None
    }
}

/// The size of one read of [`read_checked`] (bytes).
pub const READ_CHUNK: usize = 1 << 16;

/// Reads at most `limit` bytes from `r` as text, checking each chunk of [`READ_CHUNK`] bytes as
/// it arrives, so that a stream that is not text is refused at its first bad chunk rather than
/// after `limit` bytes (`/dev/zero`, `/dev/urandom`, a binary file): the bytes must be UTF-8,
/// and contain no control character other than tab, line feed and carriage return (JSON allows
/// no other anywhere, not even inside a string, and a table line is JSON). The error names the
/// byte offset of the first bad byte. A stream of valid-looking text still stops at `limit`.
pub fn read_checked(r: impl std::io::Read, limit: u64) -> Result<String, String> {
    read_chunks(r, limit, None, true, &ReadLimits::unlimited()).and_then(into_text)
}

/// The bytes of `r`, at most `limit` (`size`: the expected length, to allocate once); with
/// `text`, each chunk is checked as [`read_checked`] says. The reading deadline is looked at
/// every 1 MiB: `Err` with [`OUT_OF_TIME`] and how many bytes were read.
fn read_chunks(
    r: impl std::io::Read,
    limit: u64,
    size: Option<u64>,
    text: bool,
    limits: &ReadLimits,
) -> Result<Vec<u8>, String> {
    read_chunks_on(r, None, limit, size, text, limits)
}

/// [`read_chunks`], waiting for the bytes of `fd` (that of `r`, when its reads can stall: a
/// pipe, a FIFO, a terminal) with `poll(2)` before each read, so that the deadline and the
/// stop flag end a read that nobody writes to (`Err` with [`OUT_OF_TIME`]).
fn read_chunks_on(
    mut r: impl std::io::Read,
    fd: Option<i32>,
    limit: u64,
    size: Option<u64>,
    text: bool,
    limits: &ReadLimits,
) -> Result<Vec<u8>, String> {
    let mut bytes: Vec<u8> = Vec::new();
    if let Some(n) = size {
        // The size is known: one allocation (the file may still grow; the limit bounds it).
        bytes
            .try_reserve_exact(n as usize + 1)
            .map_err(|_| format!("cannot hold a file of {n} bytes in memory"))?;
    }
    let mut chunk = vec![0u8; READ_CHUNK];
    // Bytes before `valid` are known to be UTF-8 (a sequence may straddle two chunks).
    let mut valid = 0;
    for k in 0u64.. {
        // The reading deadline ([`ReadLimits`]), looked at every 1 MiB.
        if k % 16 == 0 {
            limits.report(ReadReport::Read {
                done: bytes.len() as u64,
                total: size,
            });
        }
        if k % 16 == 0 && limits.expired() {
            let of = size
                .map(|n| format!(" of {}", grouped(n)))
                .unwrap_or_default();
            return Err(format!(
                "{OUT_OF_TIME}{}{of} bytes read",
                grouped(bytes.len() as u64)
            ));
        }
        #[cfg(unix)]
        if let Some(fd) = fd {
            if !poll::wait_readable(fd, limits) {
                return Err(format!(
                    "{OUT_OF_TIME}{} bytes read (waiting for more)",
                    grouped(bytes.len() as u64)
                ));
            }
        }
        #[cfg(not(unix))]
        let _ = fd;
        let n = match r.read(&mut chunk) {
            Ok(0) => break,
            Ok(n) => n,
            Err(e) if e.kind() == std::io::ErrorKind::Interrupted => continue,
            Err(e) => return Err(format!("cannot read: {e}")),
        };
        let at = bytes.len();
        if (at + n) as u64 > limit {
            return Err(format!(
                "more than the limit of {limit} bytes (not a regular file, or it grew while read)"
            ));
        }
        bytes
            .try_reserve(n)
            .map_err(|_| format!("cannot hold more than {at} bytes in memory"))?;
        bytes.extend_from_slice(&chunk[..n]);
        if text {
            // The first bad byte of the chunk: a control character, or one that is not UTF-8.
            let control = chunk[..n]
                .iter()
                .position(|&b| is_control(b))
                .map(|k| at + k);
            let utf8 = match std::str::from_utf8(&bytes[valid..]) {
                Ok(_) => {
                    valid = bytes.len();
                    None
                }
                Err(e) if e.error_len().is_none() => {
                    valid += e.valid_up_to();
                    None
                }
                Err(e) => Some(valid + e.valid_up_to()),
            };
            match (control, utf8) {
                (Some(c), u) if u.is_none_or(|u| c < u) => return Err(control_byte(bytes[c], c)),
                (_, Some(u)) => return Err(not_utf8(&bytes, u)),
                _ => {}
            }
        }
    }
    if text && valid < bytes.len() {
        return Err(not_utf8(&bytes, valid));
    }
    Ok(bytes)
}

/// Whether `b` is a control character that JSON never allows (all but tab, line feed and
/// carriage return; these are invalid even inside a JSON string) and a table line neither.
pub(crate) fn is_control(b: u8) -> bool {
    b < 0x20 && !matches!(b, b'\t' | b'\n' | b'\r')
}

/// The error of a control byte `b` at offset `at`.
pub(crate) fn control_byte(b: u8, at: impl std::fmt::Display) -> String {
    format!(
        "not text: byte 0x{b:02x} at offset {at} (a control character, which JSON and table lines never contain)"
    )
}

fn not_utf8(bytes: &[u8], at: usize) -> String {
    format!(
        "not UTF-8 text: byte 0x{:02x} at offset {at} is not part of a valid character",
        bytes[at]
    )
}

/// Bytes checked by [`read_chunks`] as text, as a `String`.
fn into_text(bytes: Vec<u8>) -> Result<String, String> {
    String::from_utf8(bytes).map_err(|e| format!("not UTF-8 text: {e}"))
}

/// The error message of a read stopped by the deadline ([`ReadLimits`]): it starts
/// with this (the rest says how far it got), so that [`read_limited`]'s callers can tell it
/// from an input error.
pub const OUT_OF_TIME: &str = "stopped at the time limit: ";

/// The [`TheoryError`] of a message of [`read_limited`]: [`ErrorKind::OutOfTime`] when the
/// deadline stopped it, else [`ErrorKind::Io`].
fn read_error(name: &str, m: String) -> TheoryError {
    match m.strip_prefix(OUT_OF_TIME) {
        Some(rest) => TheoryError::of(ErrorKind::OutOfTime, name, "", rest.to_string()),
        None => TheoryError::of(ErrorKind::Io, name, "", m),
    }
}

/// The text of standard input, read once per process and kept ([`read_checked`], with the
/// limit of a file); an error if it was streamed instead ([`take_stdin_stream`]).
pub(crate) fn stdin_text(limits: &ReadLimits) -> Result<&'static str, TheoryError> {
    limits.report(ReadReport::File(STDIN_NAME));
    match STDIN_TEXT.get_or_init(|| {
        let stdin = std::io::stdin().lock();
        let fd = stall_of(&stdin);
        read_chunks_on(stdin, fd, MAX_FILE_BYTES, None, true, limits).and_then(into_text)
    }) {
        Ok(t) => Ok(t),
        Err(m) => Err(read_error(STDIN_NAME, m.clone())),
    }
}

/// Standard input, read whole once ([`stdin_text`]) or streamed once ([`take_stdin_stream`]).
static STDIN_TEXT: std::sync::OnceLock<Result<String, String>> = std::sync::OnceLock::new();

/// Standard input to be read as a stream, one line at a time, if it has not been read yet
/// (`None`: it was, and [`stdin_text`] holds it). Once streamed it cannot be read again: a later
/// [`stdin_text`] is an error saying so.
pub(crate) fn take_stdin_stream() -> Option<std::io::StdinLock<'static>> {
    let mut fresh = false;
    STDIN_TEXT.get_or_init(|| {
        fresh = true;
        Err("standard input was already read as a stream of table lines; it is read once".into())
    });
    fresh.then(|| std::io::stdin().lock())
}

/// Parses a theory file from text (`file` names it in errors) with the given kinds, within
/// `budget` (as [`load_file_within`]).
pub fn parse_str_within(
    text: &str,
    file: &str,
    kinds: &Kinds,
    budget: &crate::budget::Budget,
) -> Result<Theory, TheoryError> {
    let limits = budget.read_limits();
    let doc = tape::parse_with(text, Some(ROOT_KEYS), &mut &limits).map_err(|e| e.in_file(file))?;
    parse_doc(&doc, &limits, file, kinds)
}

/// The keys of a theory file's root object.
const ROOT_KEYS: &[&str] = &["catcheck", "description", "entries"];

/// Resolves a document read by [`tape::parse`].
fn parse_doc(
    doc: &Doc,
    limits: &ReadLimits,
    file: &str,
    kinds: &Kinds,
) -> Result<Theory, TheoryError> {
    limits.report(ReadReport::Entries);
    parse_value(doc, limits, kinds)
        .map(|entries| Theory {
            file: file.to_string(),
            entries,
        })
        .map_err(|e| e.in_file(file))
}

fn parse_value(doc: &Doc, limits: &ReadLimits, kinds: &Kinds) -> Result<Vec<Entry>, TheoryError> {
    let root = Node::root(doc.root(), limits);
    root.only_keys(ROOT_KEYS)?;
    with_key(root, "catcheck", |v| match v {
        None => Ok(()),
        Some(v) if v.value.as_u64() == Some(1) => Ok(()),
        Some(v) => Err(v.expected("the format version 1").into()),
    })?;
    // The file's description is a string, as an entry's is.
    with_key(root, "description", |d| {
        d.map(|d| d.str().map(|_| ())).transpose()?;
        Ok(())
    })?;
    let mut entries: Vec<Entry> = Vec::new();
    let mut seen: HashMap<String, String> = HashMap::new();
    require(root, "entries", |list| {
        each(list, |_, node| {
            let name = require(node, "name", |n| Ok(n.str()?.to_string()))?;
            if let Some(why) = bad_entry_name(&name) {
                return Err(TheoryError::at(
                    &JsonPath::Key(&node.path, "name").to_string(),
                    why,
                ));
            }
            if let Some(first) = seen.get(&name) {
                return Err(TheoryError::at(
                    &JsonPath::Key(&node.path, "name").to_string(),
                    format!("duplicate entry name {name:?} (first at {first})"),
                ));
            }
            let kind = require(node, "kind", |k| Ok(k.str()?.to_string()))?;
            let description = with_key(node, "description", |d| {
                d.map(|d| Ok(d.str()?.to_string())).transpose()
            })?;
            let body = match kind.as_str() {
                "category" => Body::Category(parse_category(node)?),
                "thin" => Body::Thin(parse_thin(node)?),
                "functor" => Body::Functor(parse_functor(node, &entries)?),
                "natural" => Body::Natural(parse_natural(node, &entries)?),
                other => match kinds.get(other) {
                    Some(k) => k.parse(node, &entries)?,
                    None => {
                        return Err(TheoryError::at(
                            &JsonPath::Key(&node.path, "kind").to_string(),
                            format!(
                                "unknown kind {other:?} (known: {})",
                                kinds.names().join(", ")
                            ),
                        ))
                    }
                },
            };
            seen.insert(name.clone(), node.at());
            entries.push(Entry {
                name,
                path: node.at(),
                description,
                body,
            });
            Ok(())
        })
    })?;
    Ok(entries)
}

/// Why `name` cannot be an entry's name, if it cannot: the command line names an entry as
/// `FILE#NAME`, split at the last `#` ([`spec::split_entry`]), so a name is not empty and holds
/// no `#`; every entry of a file can then be named, and every label `FILE#NAME` printed names
/// it back.
pub fn bad_entry_name(name: &str) -> Option<String> {
    if name.is_empty() {
        Some(
            "an entry name may not be empty (the command line names an entry as FILE#NAME)"
                .to_string(),
        )
    } else if name.contains('#') {
        Some(format!(
            "entry name {name:?} holds '#', which the command line reads as the end of the file's \
             name (FILE#NAME); rename the entry"
        ))
    } else {
        None
    }
}

/// Reads a list of unique names.
pub(crate) fn parse_names(
    node: Node<'_>,
    what: &str,
) -> Result<(Vec<String>, HashMap<String, usize>), TheoryError> {
    let mut names = Vec::new();
    let mut index = HashMap::new();
    each(node, |i, n| {
        let s = n.str()?.to_string();
        if index.insert(s.clone(), i).is_some() {
            return Err(n.fail(format!("duplicate {what} name {s:?}")).into());
        }
        names.push(s);
        Ok(())
    })?;
    Ok((names, index))
}

/// Reads a list of unique names into a [`NameIndex`] (the names once, in one buffer).
pub(crate) fn parse_name_index(node: Node<'_>, what: &str) -> Result<NameIndex, TheoryError> {
    let mut index = NameIndex::new();
    index.reserve_exact(node.array()?.len(), name_bytes(node));
    each(node, |_, n| {
        let s = n.str()?;
        index.insert(s).map_err(|e| match e {
            names::InsertError::Duplicate(_) => n.fail(format!("duplicate {what} name {s:?}")),
            names::InsertError::Full => n.fail(format!("more than 4 GiB of {what} names")),
        })?;
        Ok(())
    })?;
    Ok(index)
}

/// The bytes of the strings of a list (of names, or of arrows whose first element or `name`
/// is one): to allocate their buffer once.
fn name_bytes(list: Node<'_>) -> usize {
    let Ok(items) = list.array() else { return 0 };
    items
        .iter()
        .map(|v| match v.view() {
            JsonRef::String(s) => s.len(),
            JsonRef::Array(a) => match a.iter().next().map(|n| n.view()) {
                Some(JsonRef::String(s)) => s.len(),
                _ => 0,
            },
            JsonRef::Object(o) => match o.get("name").map(|n| n.view()) {
                Some(JsonRef::String(s)) => s.len(),
                _ => 0,
            },
            _ => 0,
        })
        .sum()
}

/// Looks a name up, with an error naming the kind of thing and the path.
pub fn lookup(node: Node<'_>, index: &impl NameLookup, what: &str) -> Result<usize, TheoryError> {
    let s = node.str()?;
    index
        .index_of(s)
        .ok_or_else(|| node.fail(format!("unknown {what} {s:?}")).into())
}

fn build_error(node: Node<'_>, e: BuildError) -> TheoryError {
    node.fail(e.to_string()).into()
}

fn parse_category(node: Node<'_>) -> Result<CategoryEntry, TheoryError> {
    node.only_keys(&[
        "kind",
        "name",
        "description",
        "objects",
        "arrows",
        "identities",
        "composition",
        "composition_table",
    ])?;
    // Names in one buffer each, indexed by 32-bit slots (a `String` per name in a list and
    // again in a map cost about 150 bytes a name).
    let oindex = require(node, "objects", |n| parse_name_index(n, "object"))?;
    let (mut aindex, mut dom, mut cod) = parse_arrows(node, &oindex)?;
    let n_listed = aindex.len();
    let given = parse_identities(node, &oindex, &aindex)?;
    let has_triples = node.object()?.contains_key("composition");
    let has_table = node.object()?.contains_key("composition_table");
    let ids = implicit_identities(
        node,
        oindex.names(),
        given,
        &mut aindex,
        (&mut dom, &mut cod),
        has_triples || has_table,
    )?;
    // Nothing looks an object up by name any more: its table goes before the category is built.
    let onames = oindex.into_names();
    let mut c =
        FiniteCategory::new(onames.len(), dom, cod, ids).map_err(|e| build_error(node, e))?;
    if has_triples && has_table {
        return Err(node
            .fail("give \"composition\" or \"composition_table\", not both")
            .into());
    }
    let composite_paths = parse_composition(node, &mut c, &aindex)?;
    let table = parse_composition_table(node, &mut c, &aindex, n_listed)?;
    c.fill_identity_composites();
    c.set_compact_names(Some(onames), Some(aindex.into_names()))
        .map_err(|e| build_error(node, e))?;
    Ok(CategoryEntry {
        category: c,
        composite_paths,
        table,
    })
}

/// The listed arrows of a `category` entry (`arrows`): their names, in order, and their
/// domains and codomains.
fn parse_arrows(
    node: Node<'_>,
    oindex: &NameIndex,
) -> Result<(NameIndex, Vec<ObjId>, Vec<ObjId>), TheoryError> {
    let mut aindex = NameIndex::new();
    let mut dom = Vec::new();
    let mut cod = Vec::new();
    require(node, "arrows", |list| {
        let n = list.array()?.len();
        aindex.reserve_exact(n, name_bytes(list));
        dom.reserve_exact(n);
        cod.reserve_exact(n);
        each(list, |i, a| {
            // The name goes into the index where it is read (its `&str` lives no longer).
            let mut add = |name: &str| match aindex.insert(name) {
                Ok(k) => {
                    debug_assert_eq!(k, i);
                    Ok(())
                }
                Err(names::InsertError::Duplicate(_)) => {
                    Err(a.fail(format!("duplicate arrow name {name:?}")).into())
                }
                Err(names::InsertError::Full) => {
                    Err(a.fail("more than 4 GiB of arrow names").into())
                }
            };
            let (d, c) = match a.value.view() {
                JsonRef::Array(v) if v.len() == 3 => {
                    let mut v = v.iter();
                    let mut next = |i: usize| a.index(v.next().expect("3 elements"), i);
                    add(next(0).str()?)?;
                    let d = lookup(next(1), oindex, "object")?;
                    let c = lookup(next(2), oindex, "object")?;
                    (d, c)
                }
                JsonRef::Object(_) => {
                    a.only_keys(&["name", "dom", "cod"])?;
                    require(a, "name", |n| add(n.str()?))?;
                    let d = require(a, "dom", |n| lookup(n, oindex, "object"))?;
                    let c = require(a, "cod", |n| lookup(n, oindex, "object"))?;
                    (d, c)
                }
                _ => {
                    return Err(a
                        .expected("an arrow: {\"name\", \"dom\", \"cod\"} or [name, dom, cod]")
                        .into())
                }
            };
            dom.push(ObjId::new(d).expect("object index fits"));
            cod.push(ObjId::new(c).expect("object index fits"));
            Ok(())
        })
    })?;
    Ok((aindex, dom, cod))
}

/// No identity known yet (a slot of [`parse_identities`]).
const NO_IDENTITY: u32 = u32::MAX;

/// The identities given under `identities`: one slot per object, its arrow or
/// [`NO_IDENTITY`] (4 bytes an object).
fn parse_identities(
    node: Node<'_>,
    oindex: &NameIndex,
    aindex: &NameIndex,
) -> Result<Vec<u32>, TheoryError> {
    let mut identity: Vec<u32> = vec![NO_IDENTITY; oindex.names().len()];
    with_key(node, "identities", |ids| {
        let Some(ids) = ids else { return Ok(()) };
        each_key(ids, |k, vn| {
            let x = oindex
                .get(k)
                .ok_or_else(|| vn.fail(format!("unknown object {k:?}")))?;
            identity[x] = lookup(vn, aindex, "arrow")? as u32;
            Ok(())
        })
    })?;
    Ok(identity)
}

/// Every identity: the given ones, and for each other object `X` an implicit arrow named
/// `1_X` added after the listed ones (to `aindex`, and its domain and codomain to `dom_cod`),
/// allocated once. The implicit names are entered in the name table only when composites
/// are given (`looked_up`: nothing else looks an arrow up by name).
fn implicit_identities(
    node: Node<'_>,
    onames: &Names,
    mut identity: Vec<u32>,
    aindex: &mut NameIndex,
    (dom, cod): (&mut Vec<ObjId>, &mut Vec<ObjId>),
    looked_up: bool,
) -> Result<Vec<ArrowId>, TheoryError> {
    let missing = identity.iter().filter(|&&i| i == NO_IDENTITY).count();
    let missing_bytes: usize = (0..onames.len())
        .filter(|&x| identity[x] == NO_IDENTITY)
        .map(|x| 2 + onames[x].len())
        .sum();
    if looked_up {
        aindex.reserve_exact(missing, missing_bytes);
    } else {
        aindex.reserve_names_exact(missing, missing_bytes);
    }
    dom.reserve_exact(missing);
    cod.reserve_exact(missing);
    let mut name = String::new();
    for (x, slot) in identity.iter_mut().enumerate() {
        if *slot == NO_IDENTITY {
            name.clear();
            name.push_str("1_");
            name.push_str(&onames[x]);
            if aindex.contains(&name) {
                return Err(TheoryError::at(
                    &node.at(),
                    format!(
                        "object {:?} has no identity given, and the implicit name {name:?} is taken by an arrow; list it under \"identities\"",
                        &onames[x]
                    ),
                ));
            }
            let i = aindex.len();
            let added = if looked_up {
                aindex.insert(&name).is_ok()
            } else {
                aindex.push_unlooked(&name)
            };
            if !added {
                return Err(node.fail("more than 4 GiB of arrow names").into());
            }
            dom.push(ObjId::new(x).expect("fits"));
            cod.push(ObjId::new(x).expect("fits"));
            *slot = u32::try_from(i).map_err(|_| node.fail("more than 2^32 arrows"))?;
        }
    }
    Ok(identity
        .iter()
        .map(|&i| ArrowId::new(i as usize).expect("fits"))
        .collect())
}

/// Sets the composites given as triples under `composition`; the path of each, by `(g, f)`.
fn parse_composition(
    node: Node<'_>,
    c: &mut FiniteCategory,
    aindex: &NameIndex,
) -> Result<HashMap<(ArrowId, ArrowId), String>, TheoryError> {
    let mut composite_paths = HashMap::new();
    with_key(node, "composition", |comp| {
        let Some(comp) = comp else { return Ok(()) };
        each(comp, |_, t| {
            let [g, f, h] = tuple(t, "a triple [g, f, h] meaning g∘f = h", |n| {
                lookup(n, aindex, "arrow")
            })?;
            let (g, f, h) = (aid(g), aid(f), aid(h));
            set(c, t, g, f, h, aindex.names())?;
            composite_paths.insert((g, f), t.at());
            Ok(())
        })
    })?;
    Ok(composite_paths)
}

/// Sets the composites given as a `composition_table` (one row and one column per listed
/// arrow, `null` for none); its path and its number of arrows, if given.
fn parse_composition_table(
    node: Node<'_>,
    c: &mut FiniteCategory,
    aindex: &NameIndex,
    given: usize,
) -> Result<Option<(String, usize)>, TheoryError> {
    let mut table = None;
    with_key(node, "composition_table", |tab| {
        let Some(tab) = tab else { return Ok(()) };
        table = Some((tab.at(), given));
        let rows = tab.array()?;
        if rows.len() != given {
            return Err(tab
                .fail(format!(
                    "expected {given} rows (one per listed arrow, in order), found {}",
                    rows.len()
                ))
                .into());
        }
        each(tab, |gi, row| {
            let cells = row.array()?;
            if cells.len() != given {
                return Err(row
                    .fail(format!("expected {given} entries, found {}", cells.len()))
                    .into());
            }
            each(row, |fi, cell| {
                if cell.value.is_null() {
                    return Ok(());
                }
                let h = lookup(cell, aindex, "arrow")?;
                set(c, cell, aid(gi), aid(fi), aid(h), aindex.names())?;
                Ok(())
            })
        })
    })?;
    Ok(table)
}

fn aid(i: usize) -> ArrowId {
    ArrowId::new(i).expect("arrow index fits")
}

fn oid(i: usize) -> ObjId {
    ObjId::new(i).expect("object index fits")
}

/// Reads an object `{key: value}` whose keys are names of `keys` and whose values are names of
/// `values` (`what` they are, in errors): `slots[key] = value`.
fn read_map(
    m: Node<'_>,
    keys: &impl NameLookup,
    unknown_key: impl Fn(&str) -> String,
    values: &impl NameLookup,
    what: &str,
    slots: &mut [Option<usize>],
) -> Result<(), TheoryError> {
    each_key(m, |k, vn| {
        let x = keys.index_of(k).ok_or_else(|| vn.fail(unknown_key(k)))?;
        slots[x] = Some(lookup(vn, values, what)?);
        Ok(())
    })
}

/// The slots, all filled; or an error at `node` naming the first empty one.
fn filled(
    node: Node<'_>,
    slots: &[Option<usize>],
    missing: impl Fn(usize) -> String,
) -> Result<Vec<usize>, TheoryError> {
    slots
        .iter()
        .enumerate()
        .map(|(i, s)| s.ok_or_else(|| node.fail(missing(i)).into()))
        .collect()
}

fn set(
    c: &mut FiniteCategory,
    at: Node<'_>,
    g: ArrowId,
    f: ArrowId,
    h: ArrowId,
    names: &Names,
) -> Result<(), TheoryError> {
    let e = match c.set_composite(g, f, h) {
        Ok(()) => return Ok(()),
        Err(e) => e,
    };
    Err(match e {
        BuildError::NotComposable { .. } => at.fail(format!(
            "composite {}∘{} given, but {} ends where {} does not start",
            &names[g.index()],
            &names[f.index()],
            &names[f.index()],
            &names[g.index()]
        )),
        BuildError::Conflict { old, new, .. } => at.fail(format!(
            "composite {}∘{} given twice: first {}, now {}",
            &names[g.index()],
            &names[f.index()],
            &names[old.index()],
            &names[new.index()]
        )),
        other => at.fail(other.to_string()),
    }
    .into())
}

fn parse_thin(node: Node<'_>) -> Result<Preorder, TheoryError> {
    node.only_keys(&["kind", "name", "description", "objects", "relation"])?;
    let index = require(node, "objects", |n| parse_name_index(n, "object"))?;
    let mut edges = Vec::new();
    with_key(node, "relation", |rel| {
        let Some(rel) = rel else { return Ok(()) };
        each(rel, |_, e| {
            let [a, b] = tuple(e, "a pair [x, y] meaning x → y", |n| {
                lookup(n, &index, "object")
            })?;
            // Object indices are 32-bit (the name index): 8 bytes an edge, not 16.
            let small = |i: usize| {
                u32::try_from(i).map_err(|_| e.fail(format!("object index {i} above 2^32")))
            };
            edges.push((small(a)?, small(b)?));
            Ok(())
        })
    })?;
    // The closure looks at the reading deadline ([`ReadLimits`]) as it goes.
    let mut p = Preorder::from_relation_u32_with_stop(
        index.len(),
        &edges,
        crate::core::thin::DEFAULT_MAX_CLOSURE_BITS,
        &mut || node.context.expired(),
    )
    .map_err(|e| match e {
        crate::core::ThinError::Stopped { .. }
        | crate::core::ThinError::StoppedInComponents { .. } => TheoryError::of(
            ErrorKind::OutOfTime,
            "",
            &node.at(),
            format!("building the thin category: {e}"),
        ),
        e => node.fail(e.to_string()).into(),
    })?;
    p.set_compact_names(Some(index.into_names()))
        .map_err(|e| node.fail(e.to_string()))?;
    Ok(p)
}

fn category_ref<'e>(
    node: Node<'_>,
    key: &str,
    entries: &'e [Entry],
) -> Result<(String, CategoryRef<'e>), TheoryError> {
    require(node, key, |n| {
        let s = n.str()?;
        let e = entries.iter().find(|e| e.name == s).ok_or_else(|| {
            n.fail(format!(
                "unknown category {s:?} (categories must come before the entries that use them)"
            ))
        })?;
        let c = e
            .view()
            .ok_or_else(|| n.fail(format!("{s:?} is a {}, not a category", e.kind())))?;
        Ok((s.to_string(), c))
    })
}

/// The reading deadline passed while the names of a category were indexed for the entry at
/// `node` (`done` of `of` names).
fn indexing_stopped(node: Node<'_>, what: &str, done: usize, of: usize) -> TheoryError {
    TheoryError::of(
        ErrorKind::OutOfTime,
        "",
        &node.at(),
        format!(
            "stopped here while indexing the names of the {what} it refers to ({} of {}; the file was read and parsed)",
            grouped(done as u64),
            grouped(of as u64)
        ),
    )
}

/// The index of a category's object names (a repeated name resolves to its first), for the
/// entry at `node`, on the reading clock ([`ReadLimits::tick`]).
fn object_index(node: Node<'_>, c: CategoryRef<'_>) -> Result<NameIndex, TheoryError> {
    let n = c.n_objects();
    let mut ix = NameIndex::with_capacity(n);
    for i in 0..n {
        if node.context.tick() {
            return Err(indexing_stopped(node, "objects", i, n));
        }
        ix.push(&c.object_name(oid(i)));
    }
    Ok(ix)
}

/// The index of a category's arrow names (a repeated name resolves to its first), as
/// [`object_index`].
fn arrow_index(node: Node<'_>, c: &FiniteCategory) -> Result<NameIndex, TheoryError> {
    let n = c.n_arrows();
    let mut ix = NameIndex::with_capacity(n);
    for (i, a) in c.arrows().enumerate() {
        if node.context.tick() {
            return Err(indexing_stopped(node, "arrows", i, n));
        }
        ix.push(&c.arrow_name(a));
    }
    Ok(ix)
}

fn parse_functor(node: Node<'_>, entries: &[Entry]) -> Result<FunctorEntry, TheoryError> {
    node.only_keys(&[
        "kind",
        "name",
        "description",
        "source",
        "target",
        "objects",
        "arrows",
    ])?;
    let (sname, src) = category_ref(node, "source", entries)?;
    let (tname, dst) = category_ref(node, "target", entries)?;
    // An endofunctor's source and target share one index (names are unique among entries).
    let si = object_index(node, src)?;
    let ti_own;
    let ti = if tname == sname {
        &si
    } else {
        ti_own = object_index(node, dst)?;
        &ti_own
    };
    let mut objects: Vec<Option<usize>> = vec![None; src.n_objects()];
    require(node, "objects", |m| {
        let unknown = |k: &str| format!("unknown object {k:?} of {sname:?}");
        let what = format!("object of {tname:?}");
        read_map(m, &si, unknown, ti, &what, &mut objects)
    })?;
    let objects: Vec<ObjId> = filled(node, &objects, |i| {
        format!(
            "object {:?} has no image under \"objects\"",
            src.object_name(oid(i))
        )
    })?
    .into_iter()
    .map(oid)
    .collect();
    let map = match (src, dst) {
        (CategoryRef::Thin(_), CategoryRef::Thin(_)) => {
            if node.object()?.contains_key("arrows") {
                return Err(node
                    .fail("a functor between thin categories is given by \"objects\" alone")
                    .into());
            }
            FunctorMap::Thin(MonotoneMap { objects })
        }
        (CategoryRef::Explicit(s), CategoryRef::Explicit(t)) => {
            let sa = arrow_index(node, s)?;
            let ta_own;
            let ta = if tname == sname {
                &sa
            } else {
                ta_own = arrow_index(node, t)?;
                &ta_own
            };
            let mut arrows: Vec<Option<usize>> = vec![None; s.n_arrows()];
            with_key(node, "arrows", |m| {
                let Some(m) = m else { return Ok(()) };
                let unknown = |k: &str| format!("unknown arrow {k:?} of {sname:?}");
                let what = format!("arrow of {tname:?}");
                read_map(m, &sa, unknown, ta, &what, &mut arrows)
            })?;
            // An identity left out goes to the identity of the image.
            for x in s.objects() {
                let i = s.identity(x).index();
                if arrows[i].is_none() {
                    arrows[i] = Some(t.identity(objects[x.index()]).index());
                }
            }
            let arrows = filled(node, &arrows, |i| {
                format!(
                    "arrow {:?} has no image under \"arrows\"",
                    s.arrow_name(aid(i))
                )
            })?
            .into_iter()
            .map(aid)
            .collect();
            FunctorMap::Explicit(Functor { objects, arrows })
        }
        _ => {
            return Err(node
                .fail(format!(
                    "functors between a {} and a {} category are not supported; convert one side",
                    src.kind(),
                    dst.kind()
                ))
                .into())
        }
    };
    Ok(FunctorEntry {
        source: sname,
        target: tname,
        map,
    })
}

fn parse_natural(node: Node<'_>, entries: &[Entry]) -> Result<NaturalEntry, TheoryError> {
    node.only_keys(&[
        "kind",
        "name",
        "description",
        "source",
        "target",
        "components",
        "iso",
    ])?;
    let fref = |key: &str| -> Result<FunctorEntry, TheoryError> {
        require(node, key, |n| {
            let s = n.str()?;
            match entries.iter().find(|e| e.name == s).map(|e| &e.body) {
                Some(Body::Functor(f)) => Ok(f.clone()),
                Some(_) => Err(n.fail(format!("{s:?} is not a functor")).into()),
                None => Err(n
                    .fail(format!(
                    "unknown functor {s:?} (functors must come before the entries that use them)"
                ))
                    .into()),
            }
        })
    };
    let (f, g) = (fref("source")?, fref("target")?);
    if f.source != g.source || f.target != g.target {
        return Err(node.fail(format!(
            "the functors go {} → {} and {} → {}; a natural transformation needs the same source and target",
            f.source, f.target, g.source, g.target
        )).into());
    }
    let iso = with_key(node, "iso", |v| Ok(v.map(|v| v.bool()).transpose()?))?.unwrap_or(false);
    let src = entries
        .iter()
        .find(|e| e.name == f.source)
        .and_then(|e| e.view())
        .expect("checked");
    let dst = entries
        .iter()
        .find(|e| e.name == f.target)
        .and_then(|e| e.view())
        .expect("checked");
    let components = match (src, dst) {
        (CategoryRef::Explicit(s), CategoryRef::Explicit(t)) => {
            let (si, ta) = (object_index(node, src)?, arrow_index(node, t)?);
            let mut comps: Vec<Option<usize>> = vec![None; s.n_objects()];
            require(node, "components", |m| {
                let unknown = |k: &str| format!("unknown object {k:?} of {:?}", f.source);
                let what = format!("arrow of {:?}", f.target);
                read_map(m, &si, unknown, &ta, &what, &mut comps)
            })?;
            let comps = filled(node, &comps, |i| {
                format!("object {:?} has no component", s.object_name(oid(i)))
            })?
            .into_iter()
            .map(aid)
            .collect();
            Some(NaturalTransformation { components: comps })
        }
        _ => {
            if node.object()?.contains_key("components") {
                return Err(node.fail(
                    "between thin categories the components are implied; leave out \"components\"",
                ).into());
            }
            None
        }
    };
    Ok(NaturalEntry {
        source: f_name(node, "source")?,
        target: f_name(node, "target")?,
        components,
        iso,
    })
}

fn f_name(node: Node<'_>, key: &str) -> Result<String, TheoryError> {
    require(node, key, |n| Ok(n.str()?.to_string()))
}
