//! Command dispatch and the exit-status convention.

use clap::FromArgMatches;
use std::io::Write;

/// `println!` to standard output, returning `Result<(), CliError>` instead of panicking: a
/// failed write (a full disk, a closed pipe) is the command's error (exit 2, or 141 for a closed
/// pipe, see `catcheck::status::write_stdout`). Use as `outln!(...)?`.
macro_rules! outln {
    () => {
        $crate::cli::out(format_args!("\n"))
    };
    ($($arg:tt)*) => {
        $crate::cli::out(format_args!("{}\n", format_args!($($arg)*)))
    };
}

/// `print!` to standard output, returning `Result<(), CliError>` (see [`outln!`]).
macro_rules! out {
    ($($arg:tt)*) => {
        $crate::cli::out(format_args!($($arg)*))
    };
}

/// `eprintln!` to standard error, returning `Result<(), CliError>`: a failed write is exit 2
/// (with no message, there being nowhere to write it).
macro_rules! errln {
    ($($arg:tt)*) => {
        $crate::cli::err(format_args!("{}\n", format_args!($($arg)*)))
    };
}

mod args;
mod help;

/// Writes `args` to standard output; the error of a failed write (the macros [`outln!`] and
/// [`out!`]).
pub fn out(args: std::fmt::Arguments<'_>) -> Result<(), CliError> {
    // With an output `-` (`--emit -`), standard output is that output's alone.
    if REPORT_ON_STDERR.load(std::sync::atomic::Ordering::Relaxed) {
        return err(args);
    }
    // Off the terminal while it is written, if a progress line is live.
    watch::suspend(|| catcheck::status::write_stdout(args)).map_err(CliError::from)
}

/// Writes `args` to standard error; the error of a failed write (the macro [`errln!`]).
pub fn err(args: std::fmt::Arguments<'_>) -> Result<(), CliError> {
    watch::suspend(|| catcheck::status::write_stderr(args)).map_err(CliError::from)
}

pub use catcheck::status::{
    EXIT_CLOSED_STDOUT, EXIT_FAILS, EXIT_HOLDS, EXIT_UNDECIDED, EXIT_USAGE,
};

/// An error of the command line: printed as `catcheck: <message>`, exit status 2.
#[derive(Debug)]
pub struct CliError(pub String);

impl<T: std::fmt::Display> From<T> for CliError {
    fn from(e: T) -> Self {
        CliError(e.to_string())
    }
}

/// The message of `catcheck bench ...`: the benchmarks are the program `catcheck-bench` now,
/// with the same subcommands and flags.
fn moved_bench(rest: &[String]) -> CliError {
    let args = if rest.is_empty() {
        "SUB ...".to_string()
    } else {
        rest.join(" ")
    };
    CliError(format!(
        "the benchmarks moved out of catcheck into their own program: run \
         `cargo run --release -p catcheck-bench -- {args}` (subcommands: axioms, count, iso, \
         mob, gripper, canon)"
    ))
}

/// Installs the Ctrl-C (SIGINT) handler: it removes every temporary output file (the files
/// being written are whole or absent, see `catcheck::output`), says `catcheck: interrupted`
/// and ends the process with status 130. The command itself needs no check of its own.
pub fn exit_cleanly_on_interrupt() {
    let installed = ctrlc::set_handler(|| {
        catcheck::output::remove_temporaries();
        catcheck::status::clear();
        let _ = catcheck::status::write_stderr(format_args!("catcheck: interrupted\n"));
        std::process::exit(catcheck::status::EXIT_INTERRUPTED);
    });
    if let Err(e) = installed {
        // Without the handler Ctrl-C still ends the process (the default action); only a
        // temporary file may be left.
        let _ =
            catcheck::status::write_stderr(format_args!("catcheck: cannot catch Ctrl-C: {e}\n"));
    }
}

/// Keeps `x` alive to the end of the process rather than freeing it: for the big structures of a
/// command (a theory of millions of objects), called just before the last output, since the
/// process exits right after and freeing millions of heap blocks took seconds (3,000,000 objects).
/// The library itself never does this: its values drop normally.
pub(crate) fn leak<T>(x: T) {
    std::mem::forget(x);
}

/// The `--max-memory` of the command line, if given: the process's limit (the allocator's
/// backstop, [`catcheck::memory::set_limit`]) and the memory limit of every budget the commands
/// make ([`load::TimeLimit::budget`]).
static MAX_MEMORY: std::sync::OnceLock<usize> = std::sync::OnceLock::new();

/// The `--max-memory` of the command line, if given.
pub(crate) fn max_memory() -> Option<usize> {
    MAX_MEMORY.get().copied()
}

/// Parses the command line and runs the command; returns the exit status.
pub fn run() -> i32 {
    let parsed = help::command()
        .try_get_matches()
        .and_then(|m| args::Cli::from_arg_matches(&m));
    let cli = match parsed {
        Ok(c) => c,
        Err(e) => {
            let code = match e.kind() {
                clap::error::ErrorKind::DisplayHelp | clap::error::ErrorKind::DisplayVersion => 0,
                _ => EXIT_USAGE,
            };
            // `--help >/dev/full`: the help is output like any other.
            return catcheck::status::printed("catcheck", e.print(), code);
        }
    };
    if let Some(bytes) = cli.max_memory {
        catcheck::memory::set_limit(bytes);
        let _ = MAX_MEMORY.set(bytes);
    }
    if let Err(CliError(msg)) = check_outputs(&cli.command) {
        return catcheck::status::report_error("catcheck", &format_args!("{msg}"));
    }
    let result: Result<i32, CliError> = match cli.command {
        args::Command::Check(a) => check::run(a),
        args::Command::Count(a) => count::run(a),
        args::Command::Mob(a) => mob::run(a),
        args::Command::Robot(a) => robot::run(a),
        args::Command::Functors(a) => search::functors(a),
        args::Command::Iso(a) => search::iso(a),
        args::Command::Skeleton(a) => search::skeleton(a),
        args::Command::Equivalence(a) => search::equivalence(a),
        args::Command::Funcat(a) => search::funcat(a),
        args::Command::Verify(a) => search::verify(a),
        args::Command::Gripper(a) => gripper::run(a),
        args::Command::Bench(a) => Err(moved_bench(&a.rest)),
        args::Command::Canon(a) => canon::run(a),
        args::Command::Enumerate(a) => enumerate::run(a),
        args::Command::Completions(a) => completions(a),
        args::Command::Man(_) => man(),
        args::Command::Limit(a) => universal::limit(a, catcheck::universal::Side::Limit),
        args::Command::Colimit(a) => universal::limit(a, catcheck::universal::Side::Colimit),
        args::Command::Product(a) => universal::named_two(a, universal::Named::Product),
        args::Command::Coproduct(a) => universal::named_two(a, universal::Named::Coproduct),
        args::Command::Equalizer(a) => universal::named_two(a, universal::Named::Equalizer),
        args::Command::Coequalizer(a) => universal::named_two(a, universal::Named::Coequalizer),
        args::Command::Pullback(a) => universal::named_two(a, universal::Named::Pullback),
        args::Command::Pushout(a) => universal::named_two(a, universal::Named::Pushout),
        args::Command::Terminal(a) => universal::named_one(a, universal::Named::Terminal),
        args::Command::Initial(a) => universal::named_one(a, universal::Named::Initial),
        args::Command::Adjoint(a) => universal::adjoint(a),
        args::Command::Kan(a) => universal::kan(a),
    };
    let code = match result {
        Ok(code) => code,
        Err(CliError(msg)) => catcheck::status::report_error("catcheck", &format_args!("{msg}")),
    };
    // What is still buffered goes out now, so that a closed pipe is seen here (exit 141), not
    // ignored by the flush at exit.
    catcheck::status::finish("catcheck", code)
}

/// The outputs of a command (a file or folder an output flag names, `-` being standard output)
/// and its inputs as the reader will open them (a theory spec split as the theory reader
/// splits it, a table spec as the table reader does, a file read whole), from the parsed
/// arguments, and whether it prints `--json`: what [`catcheck::output_path::check`] compares.
/// `verify CERT` reads its certificate: it has no output.
fn paths_of(
    command: &args::Command,
) -> (
    Vec<catcheck::output_path::OutputArg>,
    Vec<catcheck::output_path::InputArg>,
    bool,
) {
    use catcheck::output_path::{InputArg, OutputArg};
    use std::path::Path;
    let spec = |value: &str, format: args::Format| {
        let said = format!("the input {value}");
        match format {
            args::Format::Theory => InputArg::theory(&said, value),
            args::Format::Table => InputArg::table(&said, value),
        }
    };
    let file =
        |flag: &str, path: &Path| InputArg::file(&format!("{flag} {}", path.display()), path);
    let out = |flag: &str, value: &Option<std::path::PathBuf>, what: &str| {
        value
            .as_deref()
            .map(|p| OutputArg::file(flag, p, what))
            .into_iter()
            .collect::<Vec<_>>()
    };
    let cert = "the certificate";
    match command {
        args::Command::Functors(a) => {
            let mut inputs = vec![spec(&a.source, a.format), spec(&a.target, a.format)];
            if let Some(s) = &a.section_of {
                inputs.push(InputArg::theory(&format!("--section-of {s}"), s));
            }
            (out("--certificate", &a.certificate, cert), inputs, a.json)
        }
        args::Command::Iso(a) => (
            out("--certificate", &a.certificate, cert),
            vec![spec(&a.left, a.format), spec(&a.right, a.format)],
            a.json,
        ),
        args::Command::Skeleton(a) => {
            let mut outputs = out("--emit", &a.emit, "the skeleton's theory file");
            outputs.extend(out("--certificate", &a.certificate, cert));
            (outputs, vec![spec(&a.category, a.format)], a.json)
        }
        args::Command::Equivalence(a) => {
            let inputs = match a.files.as_slice() {
                // One theory file holding both categories, read whole.
                [one] => vec![InputArg::file(&format!("the input {one}"), Path::new(one))],
                specs => specs.iter().map(|s| spec(s, a.format)).collect(),
            };
            (out("--certificate", &a.certificate, cert), inputs, a.json)
        }
        args::Command::Funcat(a) => (
            out("--emit", &a.emit, "Fun(A, B) as a theory file"),
            vec![spec(&a.source, a.format), spec(&a.target, a.format)],
            a.json,
        ),
        args::Command::Mob(a) => {
            let dot = a.dot.as_ref().map(std::path::PathBuf::from);
            let inputs = a
                .file
                .iter()
                .map(|f| spec(f, args::Format::Theory))
                .collect();
            (out("--dot", &dot, "the drawing"), inputs, a.json)
        }
        args::Command::Gripper(g) => match &g.command {
            args::GripperCommand::Simulate(a) => (
                out("--out", &a.out, "the CSV"),
                a.model
                    .target_file
                    .iter()
                    .map(|p| file("--target-file", p))
                    .collect(),
                a.json,
            ),
            args::GripperCommand::Fig4(a) => (
                vec![OutputArg::folder("--out", &a.out, "the files of Fig. 4")],
                vec![],
                a.json,
            ),
            args::GripperCommand::Accuracy(a) => (
                vec![OutputArg::folder("--out", &a.out, "the tables and charts")],
                vec![],
                a.json,
            ),
            args::GripperCommand::Mob(a) => (
                out("--out", &a.out, "the theory file"),
                a.target_file
                    .iter()
                    .map(|p| file("--target-file", p))
                    .collect(),
                a.json,
            ),
            args::GripperCommand::Calibrate(_) => (vec![], vec![], false),
        },
        args::Command::Enumerate(a) if a.command.is_none() => (
            out("--emit", &a.emit, "the composition tables"),
            vec![],
            a.json,
        ),
        _ => (vec![], vec![], false),
    }
}

/// Set when an output is standard output (`--emit -`): the command's own lines then go to
/// standard error, so that standard output holds exactly that output.
static REPORT_ON_STDERR: std::sync::atomic::AtomicBool = std::sync::atomic::AtomicBool::new(false);

/// Refuses (exit 2) the outputs of `command` that [`catcheck::output_path::check`] refuses: an
/// output that is one of the inputs as the reader opens them (`skeleton 'd#1/s.json#Z6' --emit
/// 'd#1/s.json'`, `iso --format table T:1 T:1 --certificate T`), by device and inode, two
/// outputs to one file, `-` for a folder, twice, or beside `--json`, and an output whose folder
/// takes no file. With an output `-`, the command's own lines go to standard error.
fn check_outputs(command: &args::Command) -> Result<(), CliError> {
    let (outputs, inputs, json) = paths_of(command);
    catcheck::output_path::check(&outputs, &inputs, json).map_err(CliError::from)?;
    if outputs.iter().any(|o| o.output.is_stdout()) {
        REPORT_ON_STDERR.store(true, std::sync::atomic::Ordering::Relaxed);
    }
    Ok(())
}

/// Writes `bytes` whole to the output `path` names (`-`: standard output,
/// [`catcheck::output_path::Output`]): a failed write to standard output is its error
/// (`writing standard output: ...`, or exit 141 for a closed pipe), a failed file write the
/// error `file_error` makes of it.
pub(crate) fn write_output(
    path: &std::path::Path,
    bytes: &[u8],
    file_error: impl FnOnce(std::io::Error) -> CliError,
) -> Result<(), CliError> {
    let output = catcheck::output_path::Output::of(path);
    match output.write_whole(bytes) {
        Ok(()) => Ok(()),
        Err(error) if output.is_stdout() => Err(CliError::from(catcheck::status::OutputError {
            stream: "standard output",
            error,
        })),
        Err(e) => Err(file_error(e)),
    }
}

/// Writes `bytes` to standard output and flushes: `Ok(0)`, or exit status 141 when standard
/// output is closed (`catcheck ... | head`), or an error naming what failed.
pub fn write_stdout(bytes: &[u8]) -> Result<i32, CliError> {
    let stdout = std::io::stdout();
    let mut lock = stdout.lock();
    match lock.write_all(bytes).and_then(|_| lock.flush()) {
        Ok(()) => Ok(EXIT_HOLDS),
        Err(e) if e.kind() == std::io::ErrorKind::BrokenPipe => {
            catcheck::status::note_stdout_error(&e);
            Ok(EXIT_CLOSED_STDOUT)
        }
        Err(e) => Err(CliError(format!("writing standard output: {e}"))),
    }
}

/// The `--json` document (or JSON Lines record) of `command` as one line of text: the keys of
/// `body` and the two keys that every document has, `command` (the subcommand path, words
/// joined by one space: `"check"`, `"gripper simulate"`, `"enumerate merge"`) and
/// `catcheck_version` ([`catcheck::VERSION`]). Keys are sorted (a `serde_json` map). A body that
/// is not an object is the value of the key `value`. GUIDE.md, "JSON output", is the contract.
pub fn json_text<T: serde::Serialize>(command: &str, body: &T) -> Result<String, CliError> {
    let body = serde_json::to_value(body)?;
    Ok(catcheck::status::json_document(command, body).to_string())
}

/// Prints [`json_text`] of `body` as one line on standard output.
pub fn print_json<T: serde::Serialize>(command: &str, body: &T) -> Result<(), CliError> {
    outln!("{}", json_text(command, body)?)
}

/// Runs `catcheck completions SHELL`.
fn completions(a: args::CompletionsArgs) -> Result<i32, CliError> {
    let mut buf = Vec::new();
    clap_complete::generate(a.shell, &mut help::command(), "catcheck", &mut buf);
    write_stdout(&buf)
}

/// Runs `catcheck man`.
fn man() -> Result<i32, CliError> {
    let mut buf = Vec::new();
    clap_mangen::Man::new(help::command())
        .render(&mut buf)
        .map_err(|e| CliError(format!("man: {e}")))?;
    write_stdout(&buf)
}

mod canon;
mod check;
mod count;
mod enumerate;
mod gripper;
mod load;
mod mob;
mod robot;
mod search;
mod universal;
mod watch;
