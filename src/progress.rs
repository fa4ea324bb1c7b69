//! The progress bar of the long commands of both programs (`catcheck` and `catcheck-bench`),
//! built on [indicatif](https://docs.rs/indicatif) (redraw rate, terminal width, rate and time
//! estimate). Only the command-line code draws; the library's loops report through callbacks
//! ([`crate::gripper::Progress`], the `progress` arguments of [`crate::enumerate`],
//! [`crate::count::Observer`]) that the commands forward to a [`Bar`].
//!
//! Design decisions:
//! - indicatif rather than the six hand-written progress lines this replaces: a well-kept crate
//!   that already handles the redraw rate, the terminal width, the rate and the estimate, and
//!   redrawing around lines printed to standard output ([`Bar::suspend`]).
//! - One bar at a time, on standard error, and only when standard error is a terminal and the
//!   command was not given `--json`: piped or redirected output stays exactly the program's
//!   answer, and a JSON document is never interleaved with anything. The environment variable
//!   [`ENV`] (`CATCHECK_PROGRESS`) overrides the test: `always` draws even when standard error
//!   is not a terminal (for CI logs and for the tests of this module, which run with standard
//!   error piped), `never` never draws; `--json` wins over both.
//! - A bar with a known total shows `who: stage [bar] done/total unit (percent%), rate/s,
//!   ETA time` ([`template`]); work without a total shows a spinner with the elapsed time.
//!   indicatif redraws at most [`REDRAW_HZ`] times a second, whatever the rate of updates, so
//!   the library can report every unit of work.
//! - Every live bar is registered; [`clear`] (called by the Ctrl-C handler through
//!   [`crate::status::clear`]) clears and hides them all, so that `catcheck: interrupted`
//!   starts on a clean line.
//! - A bar is cleared when it is dropped: a command that returns early (an error, a closed
//!   pipe) leaves no stale line behind.

use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle, TermLike, WeakProgressBar};
use std::borrow::Cow;
use std::io::{IsTerminal, Write};
use std::sync::Mutex;
use std::time::Duration;

/// The environment variable that overrides whether bars are drawn: `always` (draw to standard
/// error even when it is not a terminal) or `never`. Unset or any other value: draw only on a
/// terminal. `--json` suppresses the bar in every case.
pub const ENV: &str = "CATCHECK_PROGRESS";

/// The most redraws per second.
pub const REDRAW_HZ: u8 = 8;

/// The live bars, for [`clear`].
static LIVE: Mutex<Vec<WeakProgressBar>> = Mutex::new(Vec::new());

/// Where bars go, from [`ENV`] and whether standard error is a terminal.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Mode {
    /// Standard error, a terminal.
    Terminal,
    /// Standard error, not a terminal, with `CATCHECK_PROGRESS=always`.
    Forced,
    /// Nowhere.
    Hidden,
}

fn mode(json: bool) -> Mode {
    if json {
        return Mode::Hidden;
    }
    match std::env::var(ENV).as_deref() {
        Ok("never") => Mode::Hidden,
        Ok("always") if !std::io::stderr().is_terminal() => Mode::Forced,
        _ if std::io::stderr().is_terminal() => Mode::Terminal,
        _ => Mode::Hidden,
    }
}

/// Whether a bar of a command run with (`json = true`) or without `--json` is drawn.
pub fn shown(json: bool) -> bool {
    mode(json) != Mode::Hidden
}

/// Standard error as indicatif's terminal, for `CATCHECK_PROGRESS=always` when it is not a
/// terminal: the same control sequences as on a terminal, 100 columns wide.
#[derive(Debug)]
struct ForcedStderr;

impl ForcedStderr {
    fn put(&self, s: &str) -> std::io::Result<()> {
        std::io::stderr().lock().write_all(s.as_bytes())
    }
}

impl TermLike for ForcedStderr {
    fn width(&self) -> u16 {
        100
    }
    fn move_cursor_up(&self, n: usize) -> std::io::Result<()> {
        if n > 0 {
            self.put(&format!("\x1b[{n}A"))?;
        }
        Ok(())
    }
    fn move_cursor_down(&self, n: usize) -> std::io::Result<()> {
        if n > 0 {
            self.put(&format!("\x1b[{n}B"))?;
        }
        Ok(())
    }
    fn move_cursor_right(&self, n: usize) -> std::io::Result<()> {
        if n > 0 {
            self.put(&format!("\x1b[{n}C"))?;
        }
        Ok(())
    }
    fn move_cursor_left(&self, n: usize) -> std::io::Result<()> {
        if n > 0 {
            self.put(&format!("\x1b[{n}D"))?;
        }
        Ok(())
    }
    fn write_line(&self, s: &str) -> std::io::Result<()> {
        self.put(&format!("{s}\n"))
    }
    fn write_str(&self, s: &str) -> std::io::Result<()> {
        self.put(s)
    }
    fn clear_line(&self) -> std::io::Result<()> {
        self.put("\r\x1b[K")
    }
    fn flush(&self) -> std::io::Result<()> {
        std::io::stderr().flush()
    }
}

fn target(mode: Mode) -> ProgressDrawTarget {
    match mode {
        Mode::Terminal => ProgressDrawTarget::stderr_with_hz(REDRAW_HZ),
        Mode::Forced => ProgressDrawTarget::term_like_with_hz(Box::new(ForcedStderr), REDRAW_HZ),
        Mode::Hidden => ProgressDrawTarget::hidden(),
    }
}

/// The indicatif template of a bar counting `unit` (e.g. `runs`): the stage, the bar, the
/// position and total, the percentage, the rate and the estimated time to go (indicatif's
/// estimate from the recent rate; `per_sec` and `eta` are written by [`rate_text`] and
/// [`eta_text`]).
pub fn template(unit: &str) -> String {
    // Braces in a unit would be template keys.
    let unit: String = unit.chars().filter(|c| !matches!(c, '{' | '}')).collect();
    format!(
        "{{prefix}}: {{msg}} [{{wide_bar}}] {{human_pos}}/{{human_len}} {unit} ({{percent}}%), \
         {{per_sec}}, ETA {{eta}}"
    )
}

/// The template of a spinner: the stage and the elapsed time.
pub(crate) const SPINNER_TEMPLATE: &str = "{prefix}: {spinner} {msg} ({elapsed})";

/// The template of a counter (a spinner that counts `unit` without a known total): the count,
/// the rate and the elapsed time.
pub(crate) fn counter_template(unit: &str) -> String {
    let unit: String = unit.chars().filter(|c| !matches!(c, '{' | '}')).collect();
    format!("{{prefix}}: {{spinner}} {{msg}}: {{human_pos}} {unit}, {{per_sec}} ({{elapsed}})")
}

/// A rate as the bar shows it: three significant figures or more (`1234/s`, `56.7/s`,
/// `0.89/s`), in millions or billions from ten million on (`146M/s`, `23.1G/s`).
pub fn rate_text(per_sec: f64) -> String {
    if !per_sec.is_finite() || per_sec <= 0.0 {
        "-/s".to_string()
    } else if per_sec >= 1e10 {
        format!("{:.1}G/s", per_sec / 1e9)
    } else if per_sec >= 1e7 {
        format!("{:.0}M/s", per_sec / 1e6)
    } else if per_sec >= 100.0 {
        format!("{per_sec:.0}/s")
    } else if per_sec >= 10.0 {
        format!("{per_sec:.1}/s")
    } else {
        format!("{per_sec:.2}/s")
    }
}

/// A time estimate as the bar shows it: `m:ss`, or `h:mm:ss` from an hour on; `?` before
/// anything is done (no rate yet).
pub fn eta_text(done: u64, eta: Duration) -> String {
    if done == 0 {
        return "?".to_string();
    }
    let s = eta.as_secs_f64().round() as u64;
    let (h, m, s) = (s / 3600, (s / 60) % 60, s % 60);
    if h > 0 {
        format!("{h}:{m:02}:{s:02}")
    } else {
        format!("{m}:{s:02}")
    }
}

fn bar_style(unit: &str) -> ProgressStyle {
    ProgressStyle::with_template(&template(unit))
        .expect("the bar template is valid")
        .with_key(
            "per_sec",
            |st: &indicatif::ProgressState, w: &mut dyn std::fmt::Write| {
                let _ = w.write_str(&rate_text(st.per_sec()));
            },
        )
        .with_key(
            "eta",
            |st: &indicatif::ProgressState, w: &mut dyn std::fmt::Write| {
                let _ = w.write_str(&eta_text(st.pos(), st.eta()));
            },
        )
        .progress_chars("=> ")
}

fn spinner_style() -> ProgressStyle {
    ProgressStyle::with_template(SPINNER_TEMPLATE).expect("the spinner template is valid")
}

fn counter_style(unit: &str) -> ProgressStyle {
    ProgressStyle::with_template(&counter_template(unit))
        .expect("the counter template is valid")
        .with_key(
            "per_sec",
            |st: &indicatif::ProgressState, w: &mut dyn std::fmt::Write| {
                let _ = w.write_str(&rate_text(st.per_sec()));
            },
        )
}

/// One progress bar (or spinner) on standard error; hidden when [`shown`] is false. Cleared
/// when dropped or [`finish`](Bar::finish)ed.
#[derive(Debug)]
pub struct Bar {
    pb: ProgressBar,
}

impl Bar {
    fn register(pb: ProgressBar) -> Bar {
        if let Ok(mut live) = LIVE.lock() {
            live.retain(|w| w.upgrade().is_some());
            live.push(pb.downgrade());
        }
        Bar { pb }
    }

    /// A bar for `who` (program and command, e.g. `catcheck gripper accuracy`) at stage `msg`,
    /// counting `total` units named `unit`; hidden with `json` (the command's `--json`).
    pub fn new(who: &str, msg: &str, total: u64, unit: &str, json: bool) -> Bar {
        let pb = ProgressBar::with_draw_target(Some(total), target(mode(json)))
            .with_style(bar_style(unit))
            .with_prefix(who.to_string())
            .with_message(msg.to_string());
        // Redrawn on its own too, so that the rate and the estimate move while one long unit
        // of work runs.
        if !pb.is_hidden() {
            pb.enable_steady_tick(Duration::from_millis(500));
        }
        Bar::register(pb)
    }

    /// A spinner for `who` at stage `msg`, for work without a known total, redrawn on its own
    /// (so that it moves while one long call runs); hidden with `json`.
    pub fn spinner(who: &str, msg: &str, json: bool) -> Bar {
        let pb = ProgressBar::with_draw_target(None, target(mode(json)))
            .with_style(spinner_style())
            .with_prefix(who.to_string())
            .with_message(msg.to_string());
        if !pb.is_hidden() {
            pb.enable_steady_tick(Duration::from_millis(1000 / REDRAW_HZ as u64));
        }
        Bar::register(pb)
    }

    /// A counter for `who` at stage `msg`: a spinner with the count of `unit` done so far (set
    /// with [`set_position`](Bar::set_position)) and the rate, for work without a known total
    /// (a search that counts what it finds); hidden with `json`.
    pub fn counter(who: &str, msg: &str, unit: &str, json: bool) -> Bar {
        let b = Bar::spinner(who, msg, json);
        b.pb.set_style(counter_style(unit));
        b
    }

    /// Whether the bar is drawn anywhere.
    pub fn is_hidden(&self) -> bool {
        self.pb.is_hidden()
    }

    /// Adds `n` units done.
    pub fn inc(&self, n: u64) {
        self.pb.inc(n);
    }

    /// Sets the units done.
    pub fn set_position(&self, done: u64) {
        self.pb.set_position(done);
    }

    /// The units done.
    pub fn position(&self) -> u64 {
        self.pb.position()
    }

    /// Sets the total (for work whose total is known only as it goes, e.g. per object number).
    pub fn set_total(&self, total: u64) {
        self.pb.set_length(total);
    }

    /// Sets the stage text.
    pub fn set_message(&self, msg: impl Into<Cow<'static, str>>) {
        self.pb.set_message(msg);
    }

    /// Starts a new stage: `msg`, `total` units named `unit`, from 0, with a fresh rate and
    /// estimate (a spinner becomes a bar).
    pub fn stage(&self, msg: &str, total: u64, unit: &str) {
        self.pb.set_style(bar_style(unit));
        self.pb.set_length(total);
        self.pb.reset();
        self.pb.set_message(msg.to_string());
        // A new stage shows at once, however recent the last redraw.
        self.pb.force_draw();
        if !self.pb.is_hidden() {
            self.pb.enable_steady_tick(Duration::from_millis(500));
        }
    }

    /// Starts a stage without a known total: a spinner showing `msg`.
    pub fn spin(&self, msg: &str) {
        // The style first: the new text is never drawn in the old template.
        self.pb.set_style(spinner_style());
        self.pb.set_message(msg.to_string());
        self.pb.reset();
        self.pb.force_draw();
        if !self.pb.is_hidden() {
            self.pb
                .enable_steady_tick(Duration::from_millis(1000 / REDRAW_HZ as u64));
        }
    }

    /// Starts a stage without a known total that counts `unit`: a counter showing `msg`, the
    /// count (from 0, set with [`set_position`](Bar::set_position)) and a fresh rate.
    pub fn count(&self, msg: &str, unit: &str) {
        self.pb.set_style(counter_style(unit));
        self.pb.reset();
        self.pb.set_message(msg.to_string());
        self.pb.force_draw();
        if !self.pb.is_hidden() {
            self.pb
                .enable_steady_tick(Duration::from_millis(1000 / REDRAW_HZ as u64));
        }
    }

    /// A function that sets the units done, for a library callback that may be called from
    /// several threads ([`crate::gripper::Progress::reporting`]).
    pub fn position_setter(&self) -> impl Fn(u64) + Send + Sync + 'static {
        let pb = self.pb.clone();
        move |done| pb.set_position(done)
    }

    /// Runs `f` with the bar taken off the terminal, then draws it again: for a line printed to
    /// standard output while the bar runs (a table row), which would otherwise be written
    /// after the bar on the same terminal line.
    pub fn suspend<R>(&self, f: impl FnOnce() -> R) -> R {
        self.pb.suspend(f)
    }

    /// Clears the bar (also done on drop).
    pub fn finish(&self) {
        self.pb.finish_and_clear();
    }
}

impl Drop for Bar {
    fn drop(&mut self) {
        self.pb.finish_and_clear();
    }
}

/// Clears and hides every live bar (the Ctrl-C handler calls this through
/// [`crate::status::clear`]; a later update of a cleared bar draws nothing).
pub fn clear() {
    let live = match LIVE.lock() {
        Ok(mut l) => std::mem::take(&mut *l),
        Err(_) => return,
    };
    for pb in live.iter().filter_map(WeakProgressBar::upgrade) {
        pb.finish_and_clear();
        pb.set_draw_target(ProgressDrawTarget::hidden());
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::sync::Arc;

    /// A terminal of 100 columns that keeps what is written, to read a drawn line.
    #[derive(Debug, Clone, Default)]
    struct Capture(Arc<Mutex<String>>);

    impl TermLike for Capture {
        fn width(&self) -> u16 {
            100
        }
        fn move_cursor_up(&self, _: usize) -> std::io::Result<()> {
            Ok(())
        }
        fn move_cursor_down(&self, _: usize) -> std::io::Result<()> {
            Ok(())
        }
        fn move_cursor_right(&self, _: usize) -> std::io::Result<()> {
            Ok(())
        }
        fn move_cursor_left(&self, _: usize) -> std::io::Result<()> {
            Ok(())
        }
        fn write_line(&self, s: &str) -> std::io::Result<()> {
            self.write_str(&format!("{s}\n"))
        }
        fn write_str(&self, s: &str) -> std::io::Result<()> {
            self.0.lock().unwrap().push_str(s);
            Ok(())
        }
        fn clear_line(&self) -> std::io::Result<()> {
            self.0.lock().unwrap().clear();
            Ok(())
        }
        fn flush(&self) -> std::io::Result<()> {
            Ok(())
        }
    }

    #[test]
    fn template_names_position_total_percent_rate_and_eta() {
        assert_eq!(
            template("runs"),
            "{prefix}: {msg} [{wide_bar}] {human_pos}/{human_len} runs ({percent}%), {per_sec}, \
             ETA {eta}"
        );
        assert_eq!(template("{x}"), template("x"), "braces cannot become keys");
    }

    #[test]
    fn rate_and_estimate_texts() {
        assert_eq!(rate_text(1234.5), "1234/s");
        assert_eq!(rate_text(9_999_999.0), "9999999/s");
        assert_eq!(rate_text(146_005_047.0), "146M/s");
        assert_eq!(rate_text(2.314e10), "23.1G/s");
        assert_eq!(rate_text(56.74), "56.7/s");
        assert_eq!(rate_text(0.891), "0.89/s");
        assert_eq!(rate_text(0.0), "-/s");
        assert_eq!(rate_text(f64::NAN), "-/s");
        assert_eq!(eta_text(25, Duration::from_secs(30)), "0:30");
        assert_eq!(eta_text(1, Duration::from_secs_f64(7199.6)), "2:00:00");
        assert_eq!(eta_text(3, Duration::from_secs(61)), "1:01");
        assert_eq!(
            eta_text(0, Duration::ZERO),
            "?",
            "no estimate before any work"
        );
    }

    #[test]
    fn a_drawn_bar_has_the_count_the_percentage_a_rate_and_an_estimate() {
        let term = Capture::default();
        let pb = ProgressBar::with_draw_target(
            Some(100),
            ProgressDrawTarget::term_like(Box::new(term.clone())),
        )
        .with_style(bar_style("units"))
        .with_prefix("catcheck test")
        .with_message("stage 1")
        .with_elapsed(Duration::from_secs(10));
        for _ in 0..25 {
            std::thread::sleep(Duration::from_millis(2));
            pb.inc(1);
        }
        pb.force_draw();
        let line = term.0.lock().unwrap().clone();
        assert!(
            line.starts_with("catcheck test: stage 1 ["),
            "the stage first: {line:?}"
        );
        assert!(line.contains("] 25/100 units (25%), "), "{line:?}");
        let rate = line.split(", ").nth(1).unwrap_or("");
        assert!(rate.ends_with("/s"), "a rate: {line:?}");
        let eta = line.rsplit_once(", ETA ").map_or("", |(_, e)| e.trim_end());
        let (m, s) = eta.split_once(':').unwrap_or(("", ""));
        assert!(
            !m.is_empty()
                && m.chars().all(|c| c.is_ascii_digit())
                && s.len() == 2
                && s.chars().all(|c| c.is_ascii_digit()),
            "a time estimate m:ss: {line:?}"
        );
        pb.finish_and_clear();
        assert_eq!(*term.0.lock().unwrap(), "", "finishing clears the line");
    }

    #[test]
    fn json_hides_the_bar_whatever_the_environment() {
        assert!(!shown(true));
        let b = Bar::new("catcheck test", "x", 10, "units", true);
        assert!(b.is_hidden());
        let s = Bar::spinner("catcheck test", "x", true);
        assert!(s.is_hidden());
    }

    #[test]
    fn clear_clears_and_hides_every_live_bar() {
        let term = Capture::default();
        let pb = ProgressBar::with_draw_target(
            Some(10),
            ProgressDrawTarget::term_like(Box::new(term.clone())),
        )
        .with_style(bar_style("units"))
        .with_prefix("catcheck test");
        let b = Bar::register(pb);
        b.inc(3);
        b.pb.force_draw();
        assert!(term.0.lock().unwrap().contains("3/10 units"));
        clear();
        assert_eq!(*term.0.lock().unwrap(), "", "the line is cleared");
        assert!(b.is_hidden(), "and the bar draws nothing more");
        b.inc(1);
        b.pb.force_draw();
        assert_eq!(*term.0.lock().unwrap(), "");
    }
}
