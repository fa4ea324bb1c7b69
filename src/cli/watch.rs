//! The progress line of the commands that make long library calls without a loop of their own
//! (`check`, `canon`, `iso`, `skeleton`, `equivalence`, `verify`, the universal constructions)
//! and of the reading of their input files.
//!
//! A [`Watch`] is one [`Bar`] for the whole command. It listens to what the library reports on
//! this thread, the library itself drawing nothing:
//! - the reader (the read observer of the command's budget, [`observed`]): `reading FILE` as a
//!   bar over the file's bytes,
//!   then `parsing FILE` over the text's bytes, then a spinner while the entries are built;
//! - the searches (the observer of the command's budget, [`observed`]): each phase as a spinner with its name (`colour
//!   refinement`, `search`, `re-check`), and a counter of search nodes with its rate once the
//!   search reads its clock;
//! - the kernel's stop predicates of the commands ([`steps`], from
//!   [`super::check::kernel_stop`]): a counter of kernel steps;
//! - the command's own stages ([`stage`], [`bar_over`]).
//!
//! When the bar is hidden (standard error not a terminal, `--json`, `CATCHECK_PROGRESS=never`)
//! no [`Watch`] is live: the observers of [`observed`] then find none, at the cost of reading a
//! thread-local of the command line. Lines written to standard output while the bar runs go through
//! [`Bar::suspend`] ([`suspend`], called by [`super::out`]).

use catcheck::budget::{Budget, Report};
use catcheck::progress::{self, Bar};
use catcheck::theory::{self, ReadReport};
use std::cell::{Cell, RefCell};
use std::rc::Rc;
use std::sync::Arc;

/// The longest stage text drawn, in characters (the line stays within 100 columns).
const MAX_TEXT: usize = 48;

/// `msg` as the bar shows it: each word that is a path by its last part (`/tmp/x/z.json#D` as
/// `z.json#D`), and at most [`MAX_TEXT`] characters (cut with `…`).
fn fit(msg: &str) -> String {
    let short: Vec<&str> = msg
        .split(' ')
        .map(|w| match w.rsplit_once('/') {
            Some((_, last)) if !last.is_empty() => last,
            _ => w,
        })
        .collect();
    let short = short.join(" ");
    if short.chars().count() <= MAX_TEXT {
        short
    } else {
        let mut cut: String = short.chars().take(MAX_TEXT - 1).collect();
        cut.push('…');
        cut
    }
}

/// What the bar shows now.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Kind {
    /// A spinner with the stage text.
    Spin,
    /// A counter of this unit.
    Count(&'static str),
    /// A bar over the bytes read or parsed of a file.
    Bytes,
    /// The command's own bar ([`bar_over`]: a table file's lines, one at a time): the
    /// library's phases only add their name to its text, their counts are not shown.
    Bar,
}

struct State {
    bar: Bar,
    /// The stage text.
    label: RefCell<String>,
    kind: Cell<Kind>,
    /// The file being read.
    file: RefCell<String>,
    /// The library's phase within a stage of [`Kind::Bar`].
    phase: RefCell<String>,
}

impl State {
    fn spin(&self, msg: &str) {
        let msg = &fit(msg);
        if self.kind.get() == Kind::Bar {
            *self.phase.borrow_mut() = msg.to_string();
            self.bar
                .set_message(fit(&format!("{}: {msg}", self.label.borrow())));
            return;
        }
        *self.label.borrow_mut() = msg.to_string();
        self.kind.set(Kind::Spin);
        self.bar.spin(msg);
    }

    /// `n` units done: a spinner becomes a counter of `unit`; in a bar of the command's own
    /// (over a table file's lines) the count is a part of its text (`line 3: 1,234 steps`); a
    /// counter of another unit, or a bar over bytes read, is left as it is.
    fn count(&self, unit: &'static str, n: u64) {
        match self.kind.get() {
            Kind::Bar => {
                let phase = self.phase.borrow();
                let sep = if phase.is_empty() { "" } else { ": " };
                self.bar.set_message(fit(&format!(
                    "{}: {phase}{sep}{} {unit}",
                    self.label.borrow(),
                    theory::grouped(n)
                )));
                return;
            }
            Kind::Spin => {
                self.kind.set(Kind::Count(unit));
                self.bar.count(&self.label.borrow(), unit);
            }
            Kind::Count(u) if u == unit => {}
            _ => return,
        }
        self.bar.set_position(n);
    }

    /// A bar over `total` bytes at stage `msg`, `done` of them done.
    fn bytes(&self, msg: String, done: u64, total: u64) {
        let msg = fit(&msg);
        match self.kind.get() {
            Kind::Bar => return,
            Kind::Bytes if *self.label.borrow() == msg => {}
            _ => {
                self.bar.stage(&msg, total, "bytes");
                *self.label.borrow_mut() = msg;
                self.kind.set(Kind::Bytes);
            }
        }
        self.bar.set_position(done);
    }

    fn read(&self, r: ReadReport<'_>) {
        match r {
            ReadReport::File(f) => {
                *self.file.borrow_mut() = f.to_string();
                let msg = format!("reading {f}");
                self.spin(&msg);
            }
            ReadReport::Read {
                done,
                total: Some(t),
            } => {
                let msg = format!("reading {}", self.file.borrow());
                self.bytes(msg, done, t);
            }
            ReadReport::Read { done, total: None } => {
                let msg = fit(&format!("reading {}", self.file.borrow()));
                if *self.label.borrow() != msg {
                    self.spin(&msg);
                }
                self.count("bytes", done);
            }
            ReadReport::Parsed { done, total } => {
                let msg = format!("parsing {}", self.file.borrow());
                self.bytes(msg, done, total);
            }
            ReadReport::Entries => {
                let msg = format!("building the entries of {}", self.file.borrow());
                self.spin(&msg);
            }
            _ => {}
        }
    }

    fn report(&self, r: Report<'_>) {
        match r {
            Report::Phase(p) => self.spin(p),
            Report::Nodes(n) => self.count("nodes", n),
            _ => {}
        }
    }
}

thread_local! {
    /// The state of the live [`Watch`] of this thread.
    static CURRENT: RefCell<Option<Rc<State>>> = const { RefCell::new(None) };
}

fn with_current(f: impl FnOnce(&State)) {
    let s = CURRENT.with(|c| c.borrow().clone());
    if let Some(s) = s {
        f(&s);
    }
}

/// The progress line of one command, from its start to its last line of output (cleared when
/// dropped). Hidden, with nothing installed, when [`progress::shown`] says so.
pub(super) struct Watch {
    state: Option<Rc<State>>,
}

impl Watch {
    /// The progress line of `who` (`catcheck iso`), at the stage `starting`; hidden with `json`.
    pub(super) fn start(who: &str, json: bool) -> Watch {
        if !progress::shown(json) {
            return Watch { state: None };
        }
        let state = Rc::new(State {
            bar: Bar::spinner(who, "starting", json),
            label: RefCell::new("starting".to_string()),
            kind: Cell::new(Kind::Spin),
            file: RefCell::new(String::new()),
            phase: RefCell::new(String::new()),
        });
        CURRENT.with(|c| *c.borrow_mut() = Some(state.clone()));
        Watch { state: Some(state) }
    }

    /// Clears the line and removes the observers (also done on drop): before a command's
    /// own bar, or its output.
    pub(super) fn finish(self) {}
}

impl Drop for Watch {
    fn drop(&mut self) {
        if let Some(state) = self.state.take() {
            CURRENT.with(|c| *c.borrow_mut() = None);
            state.bar.finish();
        }
    }
}

/// `budget` with the observers of the progress line: what the library reports goes to the live
/// [`Watch`] of the thread that reports it, if any (a worker thread has none: it draws
/// nothing). The library reads no thread-local; this drawing state of the command line is its
/// own.
pub(super) fn observed(budget: Budget) -> Budget {
    budget
        .with_observer(Some(Arc::new(|r: Report<'_>| {
            with_current(|s| s.report(r))
        })))
        .with_read_observer(Some(Arc::new(|r: ReadReport<'_>| {
            with_current(|s| s.read(r))
        })))
}

/// Starts the stage `msg` of the live [`Watch`] (a spinner), if any.
pub(super) fn stage(msg: &str) {
    with_current(|s| s.spin(msg));
}

/// Sets the kernel steps done in the stage (a counter of `steps`), if a [`Watch`] is live.
pub(super) fn steps(n: u64) {
    with_current(|s| s.count("steps", n));
}

/// Starts the stage `msg` of the live [`Watch`] as a bar over `total` `unit`s, or, without a
/// total, as a counter of `unit`s; [`advance`] then sets the units done.
pub(super) fn bar_over(msg: &str, total: Option<u64>, unit: &'static str) {
    let msg = &fit(msg);
    with_current(|s| {
        *s.label.borrow_mut() = msg.to_string();
        match total {
            Some(t) => {
                s.kind.set(Kind::Bar);
                s.bar.stage(msg, t, unit);
            }
            None => {
                s.kind.set(Kind::Count(unit));
                s.bar.count(msg, unit);
            }
        }
    });
}

/// Whether a [`Watch`] is live (and drawn) on this thread.
pub(super) fn live() -> bool {
    CURRENT.with(|c| c.borrow().is_some())
}

/// Sets the units done of the stage of [`bar_over`] (or of a counter), with its text `msg`.
pub(super) fn advance(done: u64, msg: Option<String>) {
    with_current(|s| {
        if let Some(m) = msg {
            let m = fit(&m);
            s.bar.set_message(m.clone());
            *s.label.borrow_mut() = m;
            s.phase.borrow_mut().clear();
        }
        s.bar.set_position(done);
    });
}

/// Runs `f` (a write to standard output) with the live bar, if any, taken off the terminal.
pub(super) fn suspend<R>(f: impl FnOnce() -> R) -> R {
    let s = CURRENT.with(|c| c.borrow().clone());
    match s {
        Some(s) => s.bar.suspend(f),
        None => f(),
    }
}

#[cfg(test)]
mod tests {
    use super::fit;

    #[test]
    fn paths_are_shown_by_their_last_part_and_texts_are_cut() {
        assert_eq!(fit("reading /tmp/a/b/z.json"), "reading z.json");
        assert_eq!(fit("kernel check of /x/y.txt:3"), "kernel check of y.txt:3");
        assert_eq!(fit("search"), "search");
        let long = "x".repeat(60);
        assert_eq!(fit(&long).chars().count(), super::MAX_TEXT);
        assert!(fit(&long).ends_with('…'));
    }
}
