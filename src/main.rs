//! The `catcheck` command. Thin: parses flags (all defined in `cli/args.rs`), calls the library,
//! prints, and maps outcomes to the documented exit statuses.
//!
//! Exit statuses: 0 the property holds, 1 it does not, 2 input or usage error, 3 undecided, 141
//! standard output closed early, 130 interrupted (Ctrl-C).

mod cli;

/// The memory budget (`CATCHECK_MAX_MEMORY`, default half the physical memory): passing it is
/// exit status 3 with a message, not an abort (`catcheck::memory`).
#[global_allocator]
static ALLOC: catcheck::memory::Budget = catcheck::memory::Budget::new("catcheck");

fn main() {
    if let Err(msg) = catcheck::memory::init() {
        let _ = catcheck::status::write_stderr(format_args!("catcheck: {msg}\n"));
        std::process::exit(catcheck::status::EXIT_USAGE);
    }
    // `catcheck ... | head`: a closed stdout ends catcheck quietly with status 141.
    catcheck::status::exit_quietly_on_closed_stdout();
    // Ctrl-C: no partial output file, no temporary left, exit status 130.
    cli::exit_cleanly_on_interrupt();
    let code = cli::run();
    std::process::exit(code);
}
