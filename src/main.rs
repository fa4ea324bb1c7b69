//! The `catcheck` command. Thin: parses flags (all defined in `cli/args.rs`), calls the library,
//! prints, and maps outcomes to the documented exit statuses.
//!
//! Exit statuses: 0 the property holds, 1 it does not, 2 input or usage error, 3 undecided.

mod cli;

fn main() {
    // Rust ignores SIGPIPE, so printing into a closed pipe (`catcheck ... | head`) would panic;
    // restore the default action, under which the process ends quietly as other tools do.
    #[cfg(unix)]
    // SAFETY: setting a signal's disposition to SIG_DFL before any thread starts is sound.
    unsafe {
        libc::signal(libc::SIGPIPE, libc::SIG_DFL);
    }
    let code = cli::run();
    std::process::exit(code);
}
