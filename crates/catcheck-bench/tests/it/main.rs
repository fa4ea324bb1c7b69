//! The integration tests of `catcheck-bench`, as one test binary (one build and one link instead
//! of one per file): one module per subject, each saying what it checks. Each test runs the
//! `catcheck-bench` program as a child (`CARGO_BIN_EXE_catcheck-bench`).

mod bench;
mod json_contract;
mod progress;
mod write_errors;
