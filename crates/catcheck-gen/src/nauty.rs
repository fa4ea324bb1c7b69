//! Categories as coloured graphs for nauty and Traces (`dreadnaut`), the independent tool the
//! tests cross-check against and the benchmarks compare with: the one graph type, the one pair
//! of encodings and the one way of running `dreadnaut` of the project (the canonical-form
//! benchmark and the isomorphism benchmark both use them). It lives here, beside the test
//! generators, and not in the library: only the tests and the benchmarks run nauty, so the
//! encodings are not part of the library's public API.
//!
//! # Encodings
//!
//! Explicit category: one vertex per arrow (two colours: identities, other arrows), and for
//! each composable pair `(g, f)` with `h = g∘f` three vertices `T_g`, `T_f`, `T_h` (three more
//! colours) with edges `T_g–g`, `T_f–f`, `T_h–h`, `T_g–T_f`, `T_f–T_h`. The partial
//! composition determines the category (objects are the identities, `dom a` is the identity
//! `e` with `a∘e` defined), so two categories are isomorphic exactly when these coloured
//! graphs are.
//!
//! Thin category: one vertex per strongly connected component, for each covering pair `c < d`
//! of the poset of components (its Hasse diagram, [`catcheck::hasse::covers`], which determines
//! it) a path `c – e – e' – d`
//! through two gadget vertices of two more colours, and one vertex per object (a fourth colour)
//! adjacent to its component. The object vertices make nauty label every object, as an
//! isomorphism of the thin categories must map them: without them the graph would be that of
//! the skeleton with component sizes, which decides the same question with less work.
//!
//! `dreadnaut` is run as an external process (started here and ended by its own id on a
//! timeout): [`compare`] labels two graphs canonically and compares them with `#` (its
//! reported CPU time, to 0.01 s, is the time it spent labelling); [`run_dreadnaut`] labels many
//! graphs in one process and returns a key per canonical graph.

use catcheck::core::{Category, Preorder};
use catcheck::hasse::covers;
use std::fmt;
use std::io::Write;
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

/// Why `dreadnaut` gave no answer.
#[derive(Debug, Clone, PartialEq, Eq)]
#[non_exhaustive]
pub enum NautyError {
    /// The program could not be started.
    NotRunnable {
        /// The program.
        exe: String,
        /// The operating system's reason.
        reason: String,
    },
    /// Talking to the process failed (a pipe, waiting for it).
    Io(String),
    /// The run was stopped after its timeout.
    Timeout,
    /// The output held no verdict, or not one canonical graph per graph given.
    NoVerdict(String),
}

impl fmt::Display for NautyError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            NautyError::NotRunnable { exe, reason } => write!(
                f,
                "{exe} cannot be run ({reason}); install nauty (apt-get install -y nauty)"
            ),
            NautyError::Io(s) => write!(f, "dreadnaut failed: {s}"),
            NautyError::Timeout => write!(f, "timeout"),
            NautyError::NoVerdict(s) => write!(f, "dreadnaut gave no verdict: {s}"),
        }
    }
}

impl std::error::Error for NautyError {}

/// A vertex-coloured undirected graph: `adj[v]` lists the neighbours `w > v`; `cells` is the
/// ordered colour partition.
#[derive(Debug, Clone)]
pub struct ColouredGraph {
    /// The number of vertices.
    pub n: usize,
    /// For each vertex, its neighbours with a larger index.
    pub adj: Vec<Vec<u32>>,
    /// The colour classes, in a fixed order of colours.
    pub cells: Vec<Vec<u32>>,
}

fn push_edge(adj: &mut [Vec<u32>], a: usize, b: usize) {
    let (lo, hi) = (a.min(b), a.max(b));
    adj[lo].push(hi as u32);
}

/// The graph of an explicit category (see the module doc).
pub fn category_graph(c: &Category) -> ColouredGraph {
    let m = c.n_arrows();
    let pairs = c.n_composable_pairs();
    let n = m + 3 * pairs;
    let mut adj = vec![Vec::new(); n];
    let mut cells = vec![Vec::new(); 5];
    for a in c.arrows() {
        let is_id = c.identity(c.dom(a)) == a;
        cells[if is_id { 0 } else { 1 }].push(a.raw());
    }
    let mut t = m;
    for g in c.arrows() {
        for (f, h) in c.row(g) {
            let Some(h) = h else { continue };
            let (tg, tf, th) = (t, t + 1, t + 2);
            t += 3;
            push_edge(&mut adj, tg, g.index());
            push_edge(&mut adj, tf, f.index());
            push_edge(&mut adj, th, h.index());
            push_edge(&mut adj, tg, tf);
            push_edge(&mut adj, tf, th);
            cells[2].push(tg as u32);
            cells[3].push(tf as u32);
            cells[4].push(th as u32);
        }
    }
    adj.truncate(t);
    ColouredGraph { n: t, adj, cells }
}

/// The graph of a thin category (see the module doc).
pub fn thin_graph(p: &Preorder) -> ColouredGraph {
    let k = p.n_components();
    let h: Vec<(usize, usize)> = covers(p).pairs().collect();
    let n_obj = p.n_objects();
    let n = k + 2 * h.len() + n_obj;
    let mut adj = vec![Vec::new(); n];
    let mut cells = vec![Vec::new(); 3];
    for c in 0..k {
        cells[0].push(c as u32);
    }
    for (i, &(c, d)) in h.iter().enumerate() {
        let (e, e2) = (k + 2 * i, k + 2 * i + 1);
        push_edge(&mut adj, c, e);
        push_edge(&mut adj, e, e2);
        push_edge(&mut adj, e2, d);
        cells[1].push(e as u32);
        cells[2].push(e2 as u32);
    }
    // every object, attached to its component
    let base = k + 2 * h.len();
    cells.push(Vec::new());
    for x in p.objects() {
        let v = base + x.index();
        push_edge(&mut adj, p.component(x), v);
        cells[3].push(v as u32);
    }
    ColouredGraph { n, adj, cells }
}

/// The dreadnaut input for the graph (`g` ... `.` and `f=[...]`).
pub fn dreadnaut_graph(g: &ColouredGraph) -> String {
    let mut s = String::with_capacity(g.n * 8);
    s.push_str(&format!("n={} g\n", g.n));
    for (v, nb) in g.adj.iter().enumerate() {
        for w in nb {
            s.push_str(&w.to_string());
            s.push(' ');
        }
        s.push(if v + 1 == g.n { '.' } else { ';' });
        s.push('\n');
    }
    if g.n == 0 {
        s.push_str(".\n");
    }
    let cells: Vec<String> = g
        .cells
        .iter()
        .filter(|c| !c.is_empty())
        .map(|c| {
            c.iter()
                .map(|v| v.to_string())
                .collect::<Vec<_>>()
                .join(",")
        })
        .collect();
    s.push_str(&format!("f=[{}]\n", cells.join("|")));
    s
}

/// nauty's engines.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Engine {
    /// Sparse nauty (`As`).
    Nauty,
    /// Dense nauty (`An`).
    DenseNauty,
    /// Traces (`At`).
    Traces,
}

impl Engine {
    fn command(self) -> &'static str {
        match self {
            Engine::Nauty => "As",
            Engine::DenseNauty => "An",
            Engine::Traces => "At",
        }
    }
}

/// The verdict of dreadnaut with its reported CPU time (seconds, summed over both labellings
/// and every repetition; dreadnaut rounds each to 0.01 s) and the wall-clock time of the whole
/// process (reading the graphs included).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct NautyResult {
    /// Whether the canonical graphs are identical.
    pub isomorphic: bool,
    /// The CPU time dreadnaut reported.
    pub cpu_seconds: f64,
    /// The wall-clock time of the dreadnaut process.
    pub wall_seconds: f64,
}

/// Whether `exe` (normally `"dreadnaut"`) can be run; why not otherwise (for skipping
/// cross-checks with a printed reason).
pub fn dreadnaut_available(exe: &str) -> Result<(), NautyError> {
    match Command::new(exe)
        .stdin(Stdio::piped())
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .spawn()
    {
        Ok(mut c) => {
            if let Some(mut i) = c.stdin.take() {
                let _ = i.write_all(b"q\n");
            }
            c.wait().map_err(|e| NautyError::Io(e.to_string()))?;
            Ok(())
        }
        Err(e) => Err(NautyError::NotRunnable {
            exe: exe.to_string(),
            reason: e.to_string(),
        }),
    }
}

/// What a run printed, and how long it took.
struct Output {
    stdout: String,
    stderr: String,
    wall: Duration,
}

/// Runs `exe` on `script`, killing it (the child started here, by its id) after `timeout`.
fn run(exe: &str, script: String, timeout: Option<Duration>) -> Result<Output, NautyError> {
    let start = Instant::now();
    let mut child = Command::new(exe)
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .map_err(|e| NautyError::NotRunnable {
            exe: exe.to_string(),
            reason: e.to_string(),
        })?;
    let io = |what: &str| NautyError::Io(format!("no {what} pipe"));
    let mut stdin = child.stdin.take().ok_or_else(|| io("stdin"))?;
    let writer = std::thread::spawn(move || stdin.write_all(script.as_bytes()));
    let mut stdout = child.stdout.take().ok_or_else(|| io("stdout"))?;
    let reader = std::thread::spawn(move || {
        let mut s = Vec::new();
        let _ = std::io::Read::read_to_end(&mut stdout, &mut s);
        s
    });
    let mut stderr = child.stderr.take().ok_or_else(|| io("stderr"))?;
    let err_reader = std::thread::spawn(move || {
        let mut s = Vec::new();
        let _ = std::io::Read::read_to_end(&mut stderr, &mut s);
        s
    });
    loop {
        match child.try_wait() {
            Ok(Some(_)) => break,
            Ok(None) => {
                if timeout.is_some_and(|t| start.elapsed() > t) {
                    let _ = child.kill();
                    let _ = child.wait();
                    let _ = writer.join();
                    let _ = reader.join();
                    let _ = err_reader.join();
                    return Err(NautyError::Timeout);
                }
                std::thread::sleep(Duration::from_millis(2));
            }
            Err(e) => return Err(NautyError::Io(e.to_string())),
        }
    }
    let wall = start.elapsed();
    writer
        .join()
        .map_err(|_| NautyError::Io("the writer thread failed".into()))?
        .map_err(|e| NautyError::Io(format!("writing to {exe}: {e}")))?;
    let stdout = reader.join().unwrap_or_default();
    let stderr = err_reader.join().unwrap_or_default();
    Ok(Output {
        stdout: String::from_utf8_lossy(&stdout).into_owned(),
        stderr: String::from_utf8_lossy(&stderr).into_owned(),
        wall,
    })
}

/// Compares two graphs with dreadnaut, labelling each `repeat` times (for timing).
pub fn compare(
    a: &ColouredGraph,
    b: &ColouredGraph,
    engine: Engine,
    repeat: usize,
) -> Result<NautyResult, NautyError> {
    compare_with_timeout(a, b, engine, repeat, None)
}

/// As [`compare`], killing dreadnaut after `timeout` ([`NautyError::Timeout`] then).
pub fn compare_with_timeout(
    a: &ColouredGraph,
    b: &ColouredGraph,
    engine: Engine,
    repeat: usize,
    timeout: Option<Duration>,
) -> Result<NautyResult, NautyError> {
    if a.n != b.n
        || a.cells
            .iter()
            .map(Vec::len)
            .ne(b.cells.iter().map(Vec::len))
    {
        return Ok(NautyResult {
            isomorphic: false,
            cpu_seconds: 0.0,
            wall_seconds: 0.0,
        });
    }
    let reps = "x ".repeat(repeat.max(1));
    let mut script = format!("{} -a -m c\n", engine.command());
    script.push_str(&dreadnaut_graph(a));
    script.push_str(&format!("{reps}@\n"));
    script.push_str(&dreadnaut_graph(b));
    script.push_str(&format!("{reps}#\nq\n"));
    let out = run("dreadnaut", script, timeout)?;
    let mut cpu = 0.0;
    for line in out.stdout.lines() {
        if let Some(i) = line.find("cpu time = ") {
            let rest = &line[i + 11..];
            let num: String = rest
                .chars()
                .take_while(|c| c.is_ascii_digit() || *c == '.')
                .collect();
            cpu += num.parse::<f64>().unwrap_or(0.0);
        }
    }
    let isomorphic = if out.stdout.contains("h and h' are identical") {
        true
    } else if out.stdout.contains("h and h' are different") {
        false
    } else {
        return Err(NautyError::NoVerdict(format!(
            "{}{}",
            out.stdout.chars().take(500).collect::<String>(),
            out.stderr
        )));
    };
    Ok(NautyResult {
        isomorphic,
        cpu_seconds: cpu,
        wall_seconds: out.wall.as_secs_f64(),
    })
}

/// What a [`run_dreadnaut`] run does with each graph.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Mode {
    /// Only read it (the parsing baseline of the benchmark).
    Read,
    /// Compute its canonical labelling (`x`), printing nothing but the statistics.
    Label,
    /// Compute its canonical labelling and print the canonical graph (`x b`); the run returns
    /// a 128-bit hash of each canonical graph's adjacency lists.
    Canonical,
}

/// Runs `exe` (dreadnaut) on the graphs in one process, returning one key per graph in
/// [`Mode::Canonical`] (two graphs get equal keys exactly when their canonical graphs printed by
/// dreadnaut are equal, up to a 128-bit hash collision) and the wall time of the run.
///
/// dreadnaut's own `z` hash codes are not used: they are weak on these graphs (`Z32` and
/// `Z2×Z16` get the same three codes from nauty 2.8.6).
pub fn run_dreadnaut(
    exe: &str,
    graphs: &[ColouredGraph],
    engine: Engine,
    mode: Mode,
) -> Result<(Vec<u128>, Duration), NautyError> {
    let mut script = format!("{} -a -m c\n", engine.command());
    for g in graphs {
        script.push_str(&dreadnaut_graph(g));
        match mode {
            Mode::Read => {}
            Mode::Label => script.push_str("x\n"),
            Mode::Canonical => script.push_str("x b \"@@\\n\"\n"),
        }
    }
    script.push_str("q\n");
    let out = run(exe, script, None)?;
    if mode != Mode::Canonical {
        return Ok((Vec::new(), out.wall));
    }
    let mut keys = Vec::with_capacity(graphs.len());
    let mut chunk: Vec<&str> = Vec::new();
    for line in out.stdout.lines() {
        if line == "@@" {
            keys.push(key_of(&chunk));
            chunk.clear();
        } else {
            chunk.push(line);
        }
    }
    if keys.len() != graphs.len() {
        return Err(NautyError::NoVerdict(format!(
            "{exe} printed {} canonical graphs for {} graphs; stderr: {}",
            keys.len(),
            graphs.len(),
            out.stderr.trim()
        )));
    }
    Ok((keys, out.wall))
}

/// Whether a line starts an adjacency list as dreadnaut prints it (`  12 :  3 4;`).
fn is_adjacency(line: &str) -> bool {
    let t = line.trim_start();
    let digits = t.bytes().take_while(|b| b.is_ascii_digit()).count();
    digits > 0 && t[digits..].trim_start().starts_with(':')
}

/// The key of one printed canonical graph: the lines from the first adjacency line (`v : ...`)
/// on (statistics such as Traces' `Level 1: ...` and the labelling come before it), hashed with
/// two differently seeded 64-bit hashers.
fn key_of(chunk: &[&str]) -> u128 {
    use std::hash::{Hash, Hasher};
    let start = chunk
        .iter()
        .position(|l| is_adjacency(l))
        .unwrap_or(chunk.len());
    let mut a = std::collections::hash_map::DefaultHasher::new();
    let mut b = std::collections::hash_map::DefaultHasher::new();
    0xA5A5u16.hash(&mut b);
    for l in &chunk[start..] {
        l.trim().hash(&mut a);
        l.trim().hash(&mut b);
    }
    ((a.finish() as u128) << 64) | b.finish() as u128
}
