//! The integration tests of `catcheck-core`, as one test binary (one build and one link instead
//! of one per file): one module per subject, each saying what it checks.

mod category;
mod certificate;
mod stop;
