//! A category as a vertex-coloured graph, for nauty and Traces (`dreadnaut`).
//!
//! Vertices: one per arrow (colour 0), and for each composable pair `(g, f)` with `h = g∘f` a
//! pair vertex `t` (colour 1) and three gadget vertices `L`, `R`, `P` (colours 2, 3, 4) with the
//! edges `t–L–g`, `t–R–f`, `t–P–h`. A colour-preserving graph isomorphism maps arrows to arrows
//! and pair vertices to pair vertices with their roles (each pair vertex has exactly one
//! neighbour of each gadget colour, each gadget vertex one arrow neighbour), so it is exactly a
//! bijection of arrows preserving the partial composition, i.e. an isomorphism of categories.
//! Size: `m + 4P` vertices and `6P` edges for `m` arrows and `P` composable pairs.

use crate::core::explicit::FiniteCategory;
use std::fmt::Write;

/// A vertex-coloured undirected graph.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct ColouredGraph {
    /// The number of vertices.
    pub n: usize,
    /// The edges.
    pub edges: Vec<(u32, u32)>,
    /// The colour classes, in order (a partition of `0..n` into consecutive ranges).
    pub cells: Vec<std::ops::Range<u32>>,
}

/// Encodes a category (see the module doc).
pub fn to_graph(c: &FiniteCategory) -> ColouredGraph {
    let m = c.n_arrows() as u32;
    let p = c.n_composable_pairs() as u32;
    let mut edges = Vec::with_capacity(6 * p as usize);
    let (t0, l0, r0, p0) = (m, m + p, m + 2 * p, m + 3 * p);
    let mut i = 0u32;
    for g in c.arrows() {
        for (f, h) in c.row(g) {
            let h = h.map(|h| h.raw()).unwrap_or(g.raw());
            edges.push((t0 + i, l0 + i));
            edges.push((l0 + i, g.raw()));
            edges.push((t0 + i, r0 + i));
            edges.push((r0 + i, f.raw()));
            edges.push((t0 + i, p0 + i));
            edges.push((p0 + i, h));
            i += 1;
        }
    }
    let mut cells: Vec<std::ops::Range<u32>> = Vec::with_capacity(5);
    cells.push(0..m);
    if p > 0 {
        cells.extend([t0..l0, l0..r0, r0..p0, p0..p0 + p]);
    }
    ColouredGraph {
        n: (m + 4 * p) as usize,
        edges,
        cells,
    }
}

/// Appends the dreadnaut commands that read `g` and its colouring.
pub fn write_dreadnaut_graph(g: &ColouredGraph, out: &mut String) {
    let _ = writeln!(out, "n={} g", g.n);
    let mut adj = vec![Vec::new(); g.n];
    for &(a, b) in &g.edges {
        let (a, b) = (a.min(b), a.max(b));
        adj[a as usize].push(b);
    }
    for (v, ns) in adj.iter().enumerate() {
        if ns.is_empty() {
            continue;
        }
        let _ = write!(out, "{v}:");
        for w in ns {
            let _ = write!(out, " {w}");
        }
        out.push_str(";\n");
    }
    out.push_str(".\nf=[");
    let mut first = true;
    for c in &g.cells {
        if c.is_empty() {
            continue;
        }
        if !first {
            out.push('|');
        }
        first = false;
        let _ = write!(out, "{}:{}", c.start, c.end - 1);
    }
    out.push_str("]\n");
}

/// Which canonical-labelling algorithm of dreadnaut.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Algorithm {
    /// nauty (dense), dreadnaut's `An`.
    Nauty,
    /// Traces, dreadnaut's `At`.
    Traces,
}

/// What a dreadnaut run does with each graph.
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

/// Runs `dreadnaut` on the graphs in one process, returning one key per graph in
/// [`Mode::Canonical`] (two graphs get equal keys exactly when their canonical graphs printed by
/// dreadnaut are equal, up to a 128-bit hash collision) and the wall time of the run.
///
/// dreadnaut's own `z` hash codes are not used: they are weak on these graphs (`Z32` and
/// `Z2×Z16` get the same three codes from nauty 2.8.6).
pub fn run_dreadnaut(
    exe: &str,
    graphs: &[ColouredGraph],
    alg: Algorithm,
    mode: Mode,
) -> Result<(Vec<u128>, std::time::Duration), String> {
    use std::io::Write as _;
    let mut script = String::from(match alg {
        Algorithm::Nauty => "An -a -m c\n",
        Algorithm::Traces => "At -a -m c\n",
    });
    for g in graphs {
        write_dreadnaut_graph(g, &mut script);
        match mode {
            Mode::Read => {}
            Mode::Label => script.push_str("x\n"),
            Mode::Canonical => script.push_str("x b \"@@\\n\"\n"),
        }
    }
    script.push_str("q\n");
    let start = std::time::Instant::now();
    let mut child = std::process::Command::new(exe)
        .stdin(std::process::Stdio::piped())
        .stdout(std::process::Stdio::piped())
        .stderr(std::process::Stdio::piped())
        .spawn()
        .map_err(|e| format!("cannot run {exe}: {e}"))?;
    let mut stdin = child.stdin.take().ok_or("no stdin")?;
    let writer = std::thread::spawn(move || stdin.write_all(script.as_bytes()));
    let out = child
        .wait_with_output()
        .map_err(|e| format!("{exe}: {e}"))?;
    let elapsed = start.elapsed();
    writer
        .join()
        .map_err(|_| "writer thread failed".to_string())?
        .map_err(|e| format!("writing to {exe}: {e}"))?;
    if mode != Mode::Canonical {
        return Ok((Vec::new(), elapsed));
    }
    let text = String::from_utf8_lossy(&out.stdout);
    let mut keys = Vec::with_capacity(graphs.len());
    let mut chunk: Vec<&str> = Vec::new();
    for line in text.lines() {
        if line == "@@" {
            keys.push(key_of(&chunk));
            chunk.clear();
        } else {
            chunk.push(line);
        }
    }
    if keys.len() != graphs.len() {
        return Err(format!(
            "{exe} printed {} canonical graphs for {} graphs; stderr: {}",
            keys.len(),
            graphs.len(),
            String::from_utf8_lossy(&out.stderr).trim()
        ));
    }
    Ok((keys, elapsed))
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

/// Whether `exe` runs (for skipping cross-checks with a printed reason).
pub fn dreadnaut_available(exe: &str) -> Result<(), String> {
    match std::process::Command::new(exe)
        .stdin(std::process::Stdio::piped())
        .stdout(std::process::Stdio::null())
        .stderr(std::process::Stdio::null())
        .spawn()
    {
        Ok(mut c) => {
            drop(c.stdin.take());
            let _ = c.wait();
            Ok(())
        }
        Err(e) => Err(format!(
            "{exe} cannot be run ({e}); install nauty (apt-get install -y nauty)"
        )),
    }
}
