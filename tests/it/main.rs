//! The integration tests of the `catcheck` package, as one test binary (one build and one link
//! instead of one per file): one module per subject. Each module's own comment says what it
//! checks. The tests run in threads of one process, so none of them changes the process's
//! environment, working directory or limits: a test that needs its own process (a `ulimit`, a
//! signal, an environment variable) runs the `catcheck` program as a child
//! (`CARGO_BIN_EXE_catcheck`). The heavy cases run with `CATCHECK_HEAVY=1`. One module:
//! `cargo test --release --test it MODULE::` (for example `budgets_last::`).
//!
//! proptest keeps the seeds of past failures of the module `m` in
//! `tests/proptest-regressions/m.txt` (its default place for a module of a test binary whose
//! folder holds a `main.rs`).

/// The counting allocator of the `catcheck` program, so that a budget's memory limit can be
/// tested in this process ([`catcheck::memory::in_use`]); no process-wide limit is set
/// (`catcheck::memory::init` is not called), so it never ends the process.
#[global_allocator]
static ALLOC: catcheck::memory::Budget = catcheck::memory::Budget::new("it");

/// The flag definitions of the `catcheck` program, as `src/main.rs` sees them (the `args` fuzz
/// target includes them the same way); `fuzz_replay` checks them, through `fuzz/args_check.rs`,
/// which names them `crate::cli`.
#[allow(dead_code, missing_docs)]
#[path = "../../src/cli/args.rs"]
mod cli_args;
#[allow(dead_code, missing_docs)]
#[path = "../../src/cli/help.rs"]
mod cli_help;
mod cli {
    pub(crate) use super::cli_args as args;
    pub(crate) use super::cli_help as help;
}

mod adjoint_explicit;
mod bench_moved;
mod budget_values;
mod budgets;
mod budgets_check;
mod budgets_enum;
mod budgets_last;
mod budgets_load;
mod candidate;
mod canon;
mod census;
mod certificate;
mod chart_legend;
mod checked_api;
mod cli_check;
mod cli_conventions;
mod cli_printers;
mod clobber;
mod constructors;
#[allow(clippy::needless_range_loop)]
mod core_props;
mod count;
mod count_bounds;
mod doc_links;
mod docs;
mod enumerate;
mod enumerate_split;
mod fuzz_replay;
mod gripper;
mod interrupt;
mod iso_generators;
mod json_contract;
mod kan;
mod kan_props;
mod layers;
mod lexmin;
mod messages;
mod mob;
mod mob_cli;
mod mob_generators;
mod out_of_memory;
mod progress;
mod public_api;
mod reader_limits;
mod reader_memory;
mod reader_snapshot;
mod reliability3_enum;
mod reliability3_gripper;
mod reliability3_paths;
mod reliability3_search;
mod reliability3_univ;
mod search;
mod search_cli;
#[cfg(unix)]
mod search_memory;
mod search_nauty;
mod theory_errors;
mod universal;
mod universal_props;
mod write_errors;
