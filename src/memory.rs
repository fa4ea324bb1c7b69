//! A memory budget for the command-line programs: [`Budget`], a global allocator over
//! [`std::alloc::System`] that counts the bytes in use and turns an allocation that would pass
//! the budget, or that the system refuses (`ulimit -v`), into exit status 3 with a message
//! instead of Rust's abort (exit 134).
//!
//! Design decisions:
//! - The budget is the flag `--max-memory SIZE` of `catcheck` when given ([`set_limit`], after
//!   the command line is parsed), else `CATCHECK_MAX_MEMORY` (bytes, or with a suffix K, M, G:
//!   powers of 1024) when set, else half the physical memory (`MemTotal` of `/proc/meminfo`, or the cgroup's
//!   `memory.max` when smaller). Until [`init`] runs there is no budget.
//! - It counts the heap bytes requested, not the resident set: the allocator's own overhead,
//!   stacks and the binary are outside it, so the peak RSS is a little above the budget.
//! - On failure the handler removes the temporary output files ([`crate::output`]), writes
//!   `PROGRAM: out of memory: ...` with a raw `write(2)` (formatted on the stack, no allocation)
//!   and ends with `_exit(3)` (libc, the reason for the `libc` dependency): `std::process::exit`
//!   runs the exit handlers, which may allocate or wait on locks.
//! - A `try_reserve` that would fail ends the process the same way: the budget is for the whole
//!   program, not one container.
//! - This process-wide limit is the backstop. The limit of one call is
//!   [`crate::budget::Budget::with_max_memory`]: the budget's periodic check compares
//!   [`in_use`] with it and stops the computation (undecided) before the allocator has to end
//!   the process; the allocator still catches a single allocation that would pass the limit
//!   between two checks. When [`Budget`] is not the global allocator (a library user),
//!   [`in_use`] is `None` and a budget with a memory limit cannot be made.

use std::alloc::{GlobalAlloc, Layout, System};
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};

static LIMIT: AtomicUsize = AtomicUsize::new(usize::MAX);
static USED: AtomicUsize = AtomicUsize::new(0);
static FAILING: AtomicBool = AtomicBool::new(false);
/// Set by the first allocation through [`Budget`]: the counter counts the process's heap only
/// when [`Budget`] is its global allocator.
static COUNTING: AtomicBool = AtomicBool::new(false);

/// The global allocator of the programs: [`System`] under a byte budget (see the module).
#[derive(Debug)]
pub struct Budget {
    program: &'static str,
}

impl Budget {
    /// The allocator of `program` (the word its messages start with).
    pub const fn new(program: &'static str) -> Budget {
        Budget { program }
    }

    fn fail(&self, size: usize) -> ! {
        FAILING.store(true, Ordering::SeqCst);
        crate::output::remove_temporaries_if_free();
        let mut buf = [0u8; 256];
        let mut n = 0;
        let used = USED.load(Ordering::Relaxed).saturating_sub(size);
        let limit = LIMIT.load(Ordering::Relaxed);
        for part in [
            Part::S(self.program),
            Part::S(": out of memory: allocating "),
            Part::N(size),
            Part::S(" bytes with "),
            Part::N(used),
            Part::S(" in use (limit "),
            Part::N(limit),
            Part::S(" bytes; set --max-memory or CATCHECK_MAX_MEMORY to change it)\n"),
        ] {
            n = part.put(&mut buf, n);
        }
        // SAFETY: writes `n` initialised bytes of `buf` to standard error, then ends the process.
        unsafe {
            libc::write(2, buf.as_ptr().cast(), n);
            libc::_exit(crate::status::EXIT_UNDECIDED)
        }
    }

    fn take(&self, size: usize) -> bool {
        if !COUNTING.load(Ordering::Relaxed) {
            COUNTING.store(true, Ordering::Relaxed);
        }
        if FAILING.load(Ordering::Relaxed) {
            return true;
        }
        let before = USED.fetch_add(size, Ordering::Relaxed);
        before.saturating_add(size) <= LIMIT.load(Ordering::Relaxed)
    }
}

enum Part<'a> {
    S(&'a str),
    N(usize),
}

impl Part<'_> {
    fn put(&self, buf: &mut [u8], mut at: usize) -> usize {
        let mut digits = [0u8; 20];
        let bytes: &[u8] = match self {
            Part::S(s) => s.as_bytes(),
            Part::N(v) => {
                let (mut v, mut k) = (*v, digits.len());
                loop {
                    k -= 1;
                    digits[k] = b'0' + (v % 10) as u8;
                    v /= 10;
                    if v == 0 {
                        break;
                    }
                }
                &digits[k..]
            }
        };
        for &b in bytes {
            if at < buf.len() {
                buf[at] = b;
                at += 1;
            }
        }
        at
    }
}

// SAFETY: every call goes to `System` with the caller's layout; the counter only decides
// whether to call it.
unsafe impl GlobalAlloc for Budget {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        if !self.take(layout.size()) {
            self.fail(layout.size());
        }
        let p = unsafe { System.alloc(layout) };
        if p.is_null() {
            self.fail(layout.size());
        }
        p
    }

    unsafe fn alloc_zeroed(&self, layout: Layout) -> *mut u8 {
        if !self.take(layout.size()) {
            self.fail(layout.size());
        }
        let p = unsafe { System.alloc_zeroed(layout) };
        if p.is_null() {
            self.fail(layout.size());
        }
        p
    }

    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        unsafe { System.dealloc(ptr, layout) };
        USED.fetch_sub(layout.size(), Ordering::Relaxed);
    }

    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        if new_size > layout.size() && !self.take(new_size - layout.size()) {
            self.fail(new_size);
        }
        let p = unsafe { System.realloc(ptr, layout, new_size) };
        if p.is_null() {
            self.fail(new_size);
        }
        if new_size < layout.size() {
            USED.fetch_sub(layout.size() - new_size, Ordering::Relaxed);
        }
        p
    }
}

/// The heap bytes in use, as the counting allocator [`Budget`] counts them, or `None` when it is
/// not the global allocator of this process (a library user that did not install it; the
/// counter would say 0 then, so it says nothing). The periodic check of a
/// [`crate::budget::Budget`] with a memory limit reads it.
pub fn in_use() -> Option<usize> {
    COUNTING
        .load(Ordering::Relaxed)
        .then(|| USED.load(Ordering::Relaxed))
}

/// Parses a `CATCHECK_MAX_MEMORY` value: bytes, or a number with K, M, G or T (powers of 1024).
pub fn parse_size(s: &str) -> Option<usize> {
    let s = s.trim();
    let (num, mul) = match s.char_indices().last()? {
        (i, 'K' | 'k') => (&s[..i], 1usize << 10),
        (i, 'M' | 'm') => (&s[..i], 1 << 20),
        (i, 'G' | 'g') => (&s[..i], 1 << 30),
        (i, 'T' | 't') => (&s[..i], 1 << 40),
        _ => (s, 1),
    };
    num.trim().parse::<usize>().ok()?.checked_mul(mul)
}

/// The default budget: half the physical memory (or of the cgroup's limit when smaller).
pub fn default_limit() -> Option<usize> {
    let total = std::fs::read_to_string("/proc/meminfo").ok().and_then(|m| {
        m.lines()
            .find_map(|l| l.strip_prefix("MemTotal:"))
            .and_then(|v| v.trim().trim_end_matches("kB").trim().parse::<usize>().ok())
            .map(|kb| kb.saturating_mul(1024))
    });
    let cgroup = std::fs::read_to_string("/sys/fs/cgroup/memory.max")
        .ok()
        .and_then(|v| v.trim().parse::<usize>().ok());
    match (total, cgroup) {
        (Some(t), Some(c)) => Some(t.min(c) / 2),
        (Some(t), None) => Some(t / 2),
        (None, c) => c.map(|c| c / 2),
    }
}

/// Sets the budget from `CATCHECK_MAX_MEMORY`, else [`default_limit`]; an unreadable value is
/// an error message (the caller exits 2). Returns the budget in bytes.
pub fn init() -> Result<usize, String> {
    let limit = match std::env::var("CATCHECK_MAX_MEMORY") {
        Ok(v) => parse_size(&v).filter(|&n| n > 0).ok_or_else(|| {
            format!("CATCHECK_MAX_MEMORY={v}: not a size (bytes, or a number with K, M, G or T)")
        })?,
        Err(_) => default_limit().unwrap_or(usize::MAX),
    };
    LIMIT.store(limit, Ordering::Relaxed);
    Ok(limit)
}

/// Sets the budget to `bytes` (the `--max-memory` flag, which wins over `CATCHECK_MAX_MEMORY`).
/// The bytes already in use count against it; the next allocation past it ends the program.
pub fn set_limit(bytes: usize) {
    LIMIT.store(bytes, Ordering::Relaxed);
}

/// The parser of a `--max-memory` value: [`parse_size`], above 0; the message states the syntax.
pub fn parse_limit(s: &str) -> Result<usize, String> {
    parse_size(s)
        .filter(|&n| n > 0)
        .ok_or_else(|| format!("expected a size: bytes, or a number with K, M, G or T (powers of 1024), above 0, found {s:?}"))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sizes_parse() {
        assert_eq!(parse_size("200M"), Some(200 << 20));
        assert_eq!(parse_size("12345"), Some(12345));
        assert_eq!(parse_size("1g"), Some(1 << 30));
        assert_eq!(parse_size("x"), None);
        assert_eq!(parse_size(""), None);
    }
}
