//! Categories as coloured graphs for nauty and Traces (`dreadnaut`), the independent tool the
//! tests cross-check against and the benchmark compares with.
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
//! of the poset of components (its Hasse diagram, which determines it) a path `c – e – e' – d`
//! through two gadget vertices of two more colours, and one vertex per object (a fourth colour)
//! adjacent to its component. The object vertices make nauty label every object, as an
//! isomorphism of the thin categories must map them: without them the graph would be that of
//! the skeleton with component sizes, which decides the same question with less work.
//!
//! `dreadnaut` is run as an external process: `As` (sparse nauty) or `At` (Traces), the
//! canonical labelling of both graphs, and `#` to compare them. Its reported CPU time (to
//! 0.01 s) is the time it spent labelling.

use crate::core::{FiniteCategory, Preorder};
use bitvec::prelude::*;
use std::io::Write;
use std::process::{Command, Stdio};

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
pub fn category_graph(c: &FiniteCategory) -> ColouredGraph {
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

/// The covering pairs `(c, d)`, `c < d`, of the poset of components of `p`.
pub fn hasse(p: &Preorder) -> Vec<(usize, usize)> {
    let k = p.n_components();
    let mut out = Vec::new();
    for c in 0..k {
        let mut strict: BitVec = p.reachable_components(c).to_bitvec();
        strict.set(c, false);
        let mut covered = bitvec![0; k];
        for e in strict.iter_ones() {
            let mut up: BitVec = p.reachable_components(e).to_bitvec();
            up.set(e, false);
            covered |= &up;
        }
        for d in strict.iter_ones() {
            if !covered[d] {
                out.push((c, d));
            }
        }
    }
    out
}

/// The graph of a thin category (see the module doc).
pub fn thin_graph(p: &Preorder) -> ColouredGraph {
    let k = p.n_components();
    let h = hasse(p);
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
    /// Traces (`At`).
    Traces,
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

/// Whether `dreadnaut` can be run.
pub fn dreadnaut_available() -> bool {
    Command::new("dreadnaut")
        .stdin(Stdio::piped())
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .spawn()
        .and_then(|mut c| {
            if let Some(mut i) = c.stdin.take() {
                let _ = i.write_all(b"q\n");
            }
            c.wait()
        })
        .map(|s| s.success())
        .unwrap_or(false)
}

/// Compares two graphs with dreadnaut, labelling each `repeat` times (for timing).
pub fn compare(
    a: &ColouredGraph,
    b: &ColouredGraph,
    engine: Engine,
    repeat: usize,
) -> Result<NautyResult, String> {
    compare_with_timeout(a, b, engine, repeat, None)
}

/// As [`compare`], killing dreadnaut (the child process started here, by its id) after
/// `timeout`; `Ok(None)` then.
pub fn compare_with_timeout(
    a: &ColouredGraph,
    b: &ColouredGraph,
    engine: Engine,
    repeat: usize,
    timeout: Option<std::time::Duration>,
) -> Result<NautyResult, String> {
    match run_dreadnaut(a, b, engine, repeat, timeout)? {
        Some(r) => Ok(r),
        None => Err("timeout".to_string()),
    }
}

fn run_dreadnaut(
    a: &ColouredGraph,
    b: &ColouredGraph,
    engine: Engine,
    repeat: usize,
    timeout: Option<std::time::Duration>,
) -> Result<Option<NautyResult>, String> {
    if a.n != b.n
        || a.cells
            .iter()
            .map(Vec::len)
            .ne(b.cells.iter().map(Vec::len))
    {
        return Ok(Some(NautyResult {
            isomorphic: false,
            cpu_seconds: 0.0,
            wall_seconds: 0.0,
        }));
    }
    let mode = match engine {
        Engine::Nauty => "As",
        Engine::Traces => "At",
    };
    let reps = "x ".repeat(repeat.max(1));
    let start = std::time::Instant::now();
    let mut script = format!("{mode} -a -m c\n");
    script.push_str(&dreadnaut_graph(a));
    script.push_str(&format!("{reps}@\n"));
    script.push_str(&dreadnaut_graph(b));
    script.push_str(&format!("{reps}#\nq\n"));
    let mut child = Command::new("dreadnaut")
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .map_err(|e| format!("cannot run dreadnaut: {e}"))?;
    let mut stdin = child.stdin.take().ok_or("no stdin")?;
    let writer = std::thread::spawn(move || stdin.write_all(script.as_bytes()));
    let mut stdout = child.stdout.take().ok_or("no stdout")?;
    let reader = std::thread::spawn(move || {
        let mut s = Vec::new();
        let _ = std::io::Read::read_to_end(&mut stdout, &mut s);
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
                    return Ok(None);
                }
                std::thread::sleep(std::time::Duration::from_millis(2));
            }
            Err(e) => return Err(format!("dreadnaut failed: {e}")),
        }
    }
    let wall = start.elapsed().as_secs_f64();
    let _ = writer.join();
    let stdout_bytes = reader.join().unwrap_or_default();
    let mut stderr_text = String::new();
    if let Some(mut e) = child.stderr.take() {
        let _ = std::io::Read::read_to_string(&mut e, &mut stderr_text);
    }
    let text = String::from_utf8_lossy(&stdout_bytes);
    let mut cpu = 0.0;
    for line in text.lines() {
        if let Some(i) = line.find("cpu time = ") {
            let rest = &line[i + 11..];
            let num: String = rest
                .chars()
                .take_while(|c| c.is_ascii_digit() || *c == '.')
                .collect();
            cpu += num.parse::<f64>().unwrap_or(0.0);
        }
    }
    if text.contains("h and h' are identical") {
        Ok(Some(NautyResult {
            isomorphic: true,
            cpu_seconds: cpu,
            wall_seconds: wall,
        }))
    } else if text.contains("h and h' are different") {
        Ok(Some(NautyResult {
            isomorphic: false,
            cpu_seconds: cpu,
            wall_seconds: wall,
        }))
    } else {
        Err(format!(
            "dreadnaut gave no verdict: {}{}",
            text.chars().take(500).collect::<String>(),
            stderr_text
        ))
    }
}
