//! The `catcheck` command. Thin: parses flags (all defined in `cli/args.rs`), calls the library,
//! prints, and maps outcomes to the documented exit statuses.
//!
//! Exit statuses: 0 the property holds, 1 it does not, 2 input or usage error, 3 undecided.

mod cli;

fn main() {
    // Rust ignores SIGPIPE, so `println!` into a closed pipe (`catcheck ... | head`) panics with
    // "failed printing to stdout: Broken pipe". That is not an error of catcheck's: end quietly
    // with the status a process killed by SIGPIPE has (141), as other Unix tools do. SIGPIPE
    // itself stays ignored, so that writing to a child process that has died (the dreadnaut
    // runs of the benchmarks) is an error the code handles, not a signal that kills catcheck.
    let default_hook = std::panic::take_hook();
    std::panic::set_hook(Box::new(move |info| {
        let payload = info.payload();
        let msg = payload
            .downcast_ref::<String>()
            .map(String::as_str)
            .or_else(|| payload.downcast_ref::<&str>().copied())
            .unwrap_or("");
        if msg.starts_with("failed printing to stdout") && msg.contains("Broken pipe") {
            std::process::exit(141);
        }
        default_hook(info)
    }));
    let code = cli::run();
    std::process::exit(code);
}
