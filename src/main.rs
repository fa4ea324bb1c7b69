//! The `catcheck` command. Thin: parses flags (all defined in `cli/args.rs`), calls the library,
//! prints, and maps outcomes to the documented exit statuses.
//!
//! Exit statuses: 0 the property holds, 1 it does not, 2 input or usage error, 3 undecided, 141
//! standard output closed early, 130 interrupted (Ctrl-C).

mod cli;

fn main() {
    // `catcheck ... | head`: a closed stdout ends catcheck quietly with status 141.
    catcheck::status::exit_quietly_on_closed_stdout();
    // Ctrl-C: no partial output file, no temporary left, exit status 130.
    cli::exit_cleanly_on_interrupt();
    let code = cli::run();
    std::process::exit(code);
}
