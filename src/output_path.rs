//! Where a command's outputs go ([`Output`]: standard output for `-`, else a file written whole),
//! and the one check of a command's outputs against its inputs ([`check`]), made before anything
//! is computed or written.
//!
//! Design decisions:
//! - `-` is standard output for every output flag that names a file (`--emit`, `--certificate`,
//!   `--out`, `--dot`), as it is standard input for every reader. A flag that names a folder
//!   (`gripper fig4 --out DIR`) refuses `-`: a folder of files has no standard output.
//! - An input is compared as the reader will open it: a theory spec `FILE#name` is split by
//!   [`split_entry`] and a table spec `FILE:K` by [`split_table_line`], the functions the reader
//!   itself calls, so that `d#1/s.json#Z6` is the file `d#1/s.json` here too. `-` is standard
//!   input: the file it was redirected from, when it is one.
//! - Files are compared by (device, inode), so that another spelling (`./in.json`, a relative
//!   path from elsewhere), a symbolic link or a hard link is the same file. The outputs follow
//!   symbolic links as [`crate::output::AtomicFile`] does.
//! - Besides overwriting an input, the check refuses two outputs to one file or both to standard
//!   output, `-` beside `--json` (whose document is standard output), and an output whose folder
//!   takes no new file (the temporary of a whole-file write goes there, [`crate::output`]), so that
//!   `--emit /proc/version` is refused up front with the folder named rather than after the
//!   work with "No such file or directory".

use crate::theory::spec::{split_entry, split_table_line};
use std::io::Write;
use std::os::unix::fs::MetadataExt;
use std::path::{Path, PathBuf};

/// The path that names standard output on the command line.
pub const STDOUT_PATH: &str = "-";

/// Where an output goes.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Output {
    /// Standard output (the path `-`).
    Stdout,
    /// A file, written whole or not at all ([`crate::output::write_whole`]).
    File(PathBuf),
}

impl Output {
    /// The output an output flag's value names: `-` is standard output.
    pub fn of(value: &Path) -> Output {
        if value.as_os_str() == STDOUT_PATH {
            Output::Stdout
        } else {
            Output::File(value.to_path_buf())
        }
    }

    /// Whether this is standard output.
    pub fn is_stdout(&self) -> bool {
        matches!(self, Output::Stdout)
    }

    /// Writes `bytes` whole: to standard output (flushed; a closed pipe is recorded as
    /// [`crate::status::note_stdout_error`] says), or to the file through
    /// [`crate::output::write_whole`].
    pub fn write_whole(&self, bytes: &[u8]) -> std::io::Result<()> {
        match self {
            Output::Stdout => {
                let mut out = std::io::stdout().lock();
                out.write_all(bytes)
                    .and_then(|()| out.flush())
                    .inspect_err(crate::status::note_stdout_error)
            }
            Output::File(p) => crate::output::write_whole(p, bytes),
        }
    }

    /// Starts writing: a [`Sink`] that is standard output, or a file that is whole once
    /// committed ([`crate::output::AtomicFile`]).
    pub fn create(&self) -> std::io::Result<Sink> {
        match self {
            Output::Stdout => Ok(Sink::Stdout(std::io::stdout())),
            Output::File(p) => crate::output::AtomicFile::create(p).map(Sink::File),
        }
    }
}

impl std::fmt::Display for Output {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Output::Stdout => f.write_str(STDOUT_PATH),
            Output::File(p) => write!(f, "{}", p.display()),
        }
    }
}

/// An output being written ([`Output::create`]); implements [`Write`].
#[derive(Debug)]
pub enum Sink {
    /// Standard output.
    Stdout(std::io::Stdout),
    /// A file, whole once committed.
    File(crate::output::AtomicFile),
}

impl Sink {
    /// Ends the writing: standard output is flushed, a file committed
    /// ([`crate::output::AtomicFile::commit`]).
    pub fn commit(self) -> std::io::Result<()> {
        match self {
            Sink::Stdout(mut s) => s.flush().inspect_err(crate::status::note_stdout_error),
            Sink::File(f) => f.commit(),
        }
    }
}

impl Write for Sink {
    fn write(&mut self, buf: &[u8]) -> std::io::Result<usize> {
        match self {
            Sink::Stdout(s) => s.write(buf).inspect_err(crate::status::note_stdout_error),
            Sink::File(f) => f.write(buf),
        }
    }

    fn flush(&mut self) -> std::io::Result<()> {
        match self {
            Sink::Stdout(s) => s.flush().inspect_err(crate::status::note_stdout_error),
            Sink::File(f) => f.flush(),
        }
    }
}

/// One output of a command: the flag, where it goes, and what it writes.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct OutputArg {
    /// The flag (`--emit`).
    pub flag: String,
    /// Where it goes.
    pub output: Output,
    /// What it writes, in words (`the certificate`), for the messages.
    pub what: String,
    /// Whether the flag names a folder the command writes files into (`-` is refused).
    pub folder: bool,
}

impl OutputArg {
    /// The flag `flag` naming a file (`-`: standard output) that receives `what`.
    pub fn file(flag: &str, value: &Path, what: &str) -> OutputArg {
        OutputArg {
            flag: flag.to_string(),
            output: Output::of(value),
            what: what.to_string(),
            folder: false,
        }
    }

    /// The flag `flag` naming a folder that receives `what`.
    pub fn folder(flag: &str, value: &Path, what: &str) -> OutputArg {
        OutputArg {
            folder: true,
            ..OutputArg::file(flag, value, what)
        }
    }

    /// How the command line gave it: `--emit out.json`.
    fn said(&self) -> String {
        format!("{} {}", self.flag, self.output)
    }
}

/// What an input reads.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Input {
    /// Standard input (the path `-`).
    Stdin,
    /// A file.
    File(PathBuf),
}

impl Input {
    /// The input the path `path` names: `-` is standard input.
    pub fn of(path: &Path) -> Input {
        if crate::theory::is_stdin(path) {
            Input::Stdin
        } else {
            Input::File(path.to_path_buf())
        }
    }
}

/// One input of a command, as the reader will open it.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct InputArg {
    /// How the command line gave it (`the input in.json#Z6`, `--section-of p.json#P`).
    pub said: String,
    /// What the reader opens.
    pub input: Input,
}

impl InputArg {
    /// A theory spec `FILE#name` or `FILE`: the file [`split_entry`] gives the reader.
    pub fn theory(said: &str, spec: &str) -> InputArg {
        InputArg::file(said, Path::new(split_entry(spec).0))
    }

    /// A table spec `FILE:K` or `FILE`: the file [`split_table_line`] gives the reader.
    pub fn table(said: &str, spec: &str) -> InputArg {
        InputArg::file(said, Path::new(split_table_line(spec).0))
    }

    /// A file read whole (`-`: standard input).
    pub fn file(said: &str, path: &Path) -> InputArg {
        InputArg {
            said: said.to_string(),
            input: Input::of(path),
        }
    }
}

/// Why a command's outputs are refused ([`check`]): a usage error, exit status 2.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum PathError {
    /// `-` for a flag that names a folder.
    StdoutFolder {
        /// The flag.
        flag: String,
        /// What it writes.
        what: String,
    },
    /// `-` beside `--json`, whose document is standard output.
    StdoutWithJson {
        /// The flag.
        flag: String,
        /// What it writes.
        what: String,
    },
    /// Two outputs `-`.
    StdoutTwice {
        /// The first flag.
        first: String,
        /// The second flag.
        second: String,
    },
    /// An output is one of the inputs.
    Overwrite {
        /// The output, as given (`--emit in.json`).
        output: String,
        /// The input, as given (`the input in.json#Z6`).
        input: String,
    },
    /// Two outputs are one file.
    SameOutput {
        /// The first output, as given.
        first: String,
        /// The second output, as given.
        second: String,
    },
    /// An output cannot be written where it is.
    NotWritable {
        /// The output, as given.
        output: String,
        /// Why, in words.
        why: String,
    },
}

impl std::fmt::Display for PathError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            PathError::StdoutFolder { flag, what } => write!(
                f,
                "{flag} -: {flag} names the folder that receives {what}, and standard output is \
                 not a folder; give {flag} DIR"
            ),
            PathError::StdoutWithJson { flag, what } => write!(
                f,
                "{flag} - writes {what} to standard output; with --json give {flag} FILE"
            ),
            PathError::StdoutTwice { first, second } => write!(
                f,
                "{first} - and {second} - both write to standard output; give one of them a FILE"
            ),
            PathError::Overwrite { output, input } => write!(
                f,
                "{output}: refusing to overwrite {input}, the same file; write the output to \
                 another file"
            ),
            PathError::SameOutput { first, second } => write!(
                f,
                "{second}: the same file as {first}; write the two outputs to two files"
            ),
            PathError::NotWritable { output, why } => write!(f, "{output}: cannot write: {why}"),
        }
    }
}

impl std::error::Error for PathError {}

/// The (device, inode) of the regular file at `path` (symbolic links followed), if it is one.
fn file_id(path: &Path) -> Option<(u64, u64)> {
    std::fs::metadata(path)
        .ok()
        .filter(|m| m.is_file())
        .map(|m| (m.dev(), m.ino()))
}

/// The (device, inode) of the regular file an input reads, if it reads one: standard input's
/// when it was redirected from a file.
fn input_id(input: &Input) -> Option<(u64, u64)> {
    match input {
        Input::File(p) => file_id(p),
        Input::Stdin => file_id(Path::new("/dev/stdin")),
    }
}

/// Where the file `path` is, as one path: its canonical form when it exists, else its canonical
/// folder and its name (`None` when neither resolves).
fn place(path: &Path) -> Option<PathBuf> {
    if let Ok(p) = std::fs::canonicalize(path) {
        return Some(p);
    }
    let name = path.file_name()?;
    let parent = match path.parent() {
        Some(p) if !p.as_os_str().is_empty() => p,
        _ => Path::new("."),
    };
    std::fs::canonicalize(parent).ok().map(|p| p.join(name))
}

/// Whether a whole-file write of `path` can make its temporary beside it: the folder exists and
/// takes a new file (tried with a file created and removed at once). `None` when it can, or
/// when the write itself will say why not (no such folder, a device written directly).
fn cannot_create_beside(path: &Path) -> Option<String> {
    match std::fs::metadata(path) {
        Ok(m) if m.is_dir() => return Some("it is a folder; give a file name".into()),
        // A device or a pipe is written directly, not through a temporary.
        Ok(m) if !m.is_file() => return None,
        _ => {}
    }
    let target = std::fs::canonicalize(path).unwrap_or_else(|_| path.to_path_buf());
    let parent = match target.parent() {
        Some(p) if !p.as_os_str().is_empty() => p.to_path_buf(),
        _ => PathBuf::from("."),
    };
    if !std::fs::metadata(&parent).is_ok_and(|m| m.is_dir()) {
        return None;
    }
    let probe = parent.join(format!(".catcheck-probe.tmp-{}", std::process::id()));
    match std::fs::OpenOptions::new()
        .write(true)
        .create_new(true)
        .open(&probe)
    {
        Ok(_) => {
            let _ = std::fs::remove_file(&probe);
            None
        }
        // Left by an earlier probe of this process id: the folder takes files.
        Err(e) if e.kind() == std::io::ErrorKind::AlreadyExists => None,
        // `/proc`: the folder is there, but a new name in it is "not found".
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => Some(format!(
            "the folder {} takes no new file (a file is written whole through a temporary \
             file beside it)",
            parent.display()
        )),
        Err(e) => Some(format!(
            "cannot create a file in the folder {}: {e} (a file is written whole through a \
             temporary file beside it)",
            parent.display()
        )),
    }
}

/// The one check of a command's outputs, before anything is computed or written: `Err` when an
/// output is `-` for a folder, or `-` with `json` (the command's `--json`), or `-` twice; when an
/// output is the same file as an input (as the reader opens it, by device and inode) or as
/// another output; or when an output's folder takes no new file.
pub fn check(outputs: &[OutputArg], inputs: &[InputArg], json: bool) -> Result<(), PathError> {
    let mut stdout: Option<&OutputArg> = None;
    for o in outputs.iter().filter(|o| o.output.is_stdout()) {
        if o.folder {
            return Err(PathError::StdoutFolder {
                flag: o.flag.clone(),
                what: o.what.clone(),
            });
        }
        if json {
            return Err(PathError::StdoutWithJson {
                flag: o.flag.clone(),
                what: o.what.clone(),
            });
        }
        if let Some(first) = stdout {
            return Err(PathError::StdoutTwice {
                first: first.flag.clone(),
                second: o.flag.clone(),
            });
        }
        stdout = Some(o);
    }
    let files: Vec<(&OutputArg, &Path)> = outputs
        .iter()
        .filter(|o| !o.folder)
        .filter_map(|o| match &o.output {
            Output::File(p) => Some((o, p.as_path())),
            Output::Stdout => None,
        })
        .collect();
    for (o, p) in &files {
        let Some(id) = file_id(p) else { continue };
        if let Some(i) = inputs.iter().find(|i| input_id(&i.input) == Some(id)) {
            return Err(PathError::Overwrite {
                output: o.said(),
                input: i.said.clone(),
            });
        }
    }
    for (k, (o, p)) in files.iter().enumerate() {
        for (first, q) in &files[..k] {
            let same_id = file_id(p).is_some() && file_id(p) == file_id(q);
            let same_place = place(p).is_some() && place(p) == place(q);
            if same_id || same_place {
                return Err(PathError::SameOutput {
                    first: first.said(),
                    second: o.said(),
                });
            }
        }
    }
    for (o, p) in &files {
        if let Some(why) = cannot_create_beside(p) {
            return Err(PathError::NotWritable {
                output: o.said(),
                why,
            });
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn dir(name: &str) -> PathBuf {
        let d = std::env::temp_dir().join(format!(
            "catcheck-output-path-{name}-{}",
            std::process::id()
        ));
        let _ = std::fs::remove_dir_all(&d);
        std::fs::create_dir_all(&d).unwrap();
        d
    }

    #[test]
    fn an_input_is_the_file_the_reader_opens() {
        let d = dir("reader");
        std::fs::create_dir_all(d.join("d#1")).unwrap();
        let f = d.join("d#1/s.json");
        std::fs::write(&f, "{}").unwrap();
        let spec = format!("{}#Z6", f.display());
        let out = [OutputArg::file("--emit", &f, "the file")];
        let e = check(&out, &[InputArg::theory("the input", &spec)], false).unwrap_err();
        assert!(matches!(e, PathError::Overwrite { .. }), "{e}");
        let t = d.join("T");
        std::fs::write(&t, "[[0]]\n").unwrap();
        let spec = format!("{}:1", t.display());
        let out = [OutputArg::file("--certificate", &t, "the certificate")];
        let e = check(&out, &[InputArg::table("the input", &spec)], false).unwrap_err();
        assert!(e.to_string().contains("refusing to overwrite"), "{e}");
        // Another file of the same folder is fine.
        let other = [OutputArg::file("--emit", &d.join("o.json"), "the file")];
        assert_eq!(
            check(&other, &[InputArg::theory("the input", &spec)], false),
            Ok(())
        );
        let _ = std::fs::remove_dir_all(&d);
    }

    #[test]
    fn standard_output_is_one_output_and_no_folder() {
        let dash = Path::new("-");
        let e = check(
            &[OutputArg::folder("--out", dash, "the figures")],
            &[],
            false,
        );
        assert!(matches!(e, Err(PathError::StdoutFolder { .. })), "{e:?}");
        let e = check(&[OutputArg::file("--emit", dash, "the file")], &[], true);
        assert!(matches!(e, Err(PathError::StdoutWithJson { .. })), "{e:?}");
        let two = [
            OutputArg::file("--emit", dash, "the file"),
            OutputArg::file("--certificate", dash, "the certificate"),
        ];
        assert!(matches!(
            check(&two, &[], false),
            Err(PathError::StdoutTwice { .. })
        ));
        assert_eq!(
            check(&two[..1], &[InputArg::file("the input", dash)], false),
            Ok(())
        );
    }

    #[test]
    fn two_outputs_to_one_file_are_refused() {
        let d = dir("two");
        let a = d.join("a.json");
        let b = d.join(".").join("a.json");
        let outs = [
            OutputArg::file("--emit", &a, "the file"),
            OutputArg::file("--certificate", &b, "the certificate"),
        ];
        assert!(matches!(
            check(&outs, &[], false),
            Err(PathError::SameOutput { .. })
        ));
        let _ = std::fs::remove_dir_all(&d);
    }

    #[test]
    fn a_folder_is_not_a_file_output() {
        let d = dir("folder");
        let e = check(&[OutputArg::file("--emit", &d, "the file")], &[], false).unwrap_err();
        assert!(e.to_string().contains("it is a folder"), "{e}");
        let _ = std::fs::remove_dir_all(&d);
    }
}
