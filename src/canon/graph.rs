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
    let mut cells = vec![0..m];
    if p > 0 {
        cells.extend([t0..l0, l0..r0, r0..p0, p0..p0 + p]);
    }
    ColouredGraph {
        n: (m + 4 * p) as usize,
        edges,
        cells,
    }
}

/// Appends the dreadnaut commands that read `g`, compute its canonical labelling and print the
/// hash of the canonical graph (`x z`).
pub fn write_dreadnaut(g: &ColouredGraph, out: &mut String) {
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
    out.push_str("]\nx z\n");
}

/// Which canonical-labelling algorithm of dreadnaut.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Algorithm {
    /// nauty (dense), dreadnaut's `An`.
    Nauty,
    /// Traces, dreadnaut's `At`.
    Traces,
}

/// Runs `dreadnaut` on the graphs in one process and returns, for each graph, the hash codes
/// dreadnaut prints for its canonical graph (`z`), and the wall time of the run.
///
/// Equal hashes are what nauty/Traces claim for isomorphic graphs (the hash of the canonical
/// graph, not a proof; the benchmark and the tests compare the partition into classes with the
/// one given by exact canonical forms). Errors (dreadnaut missing, output not understood) are
/// returned as text.
pub fn run_dreadnaut(
    exe: &str,
    graphs: &[ColouredGraph],
    alg: Algorithm,
) -> Result<(Vec<String>, std::time::Duration), String> {
    use std::io::Write as _;
    let mut script = String::from(match alg {
        Algorithm::Nauty => "An -a -m c\n",
        Algorithm::Traces => "At -a -m c\n",
    });
    for g in graphs {
        write_dreadnaut(g, &mut script);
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
    let text = String::from_utf8_lossy(&out.stdout);
    let hashes: Vec<String> = text
        .lines()
        .map(str::trim)
        .filter(|l| l.starts_with('[') && l.ends_with(']'))
        .filter(|l| !l.starts_with("[fixing"))
        .map(|l| l.to_string())
        .collect();
    if hashes.len() != graphs.len() {
        return Err(format!(
            "{exe} printed {} hashes for {} graphs; stderr: {}",
            hashes.len(),
            graphs.len(),
            String::from_utf8_lossy(&out.stderr).trim()
        ));
    }
    Ok((hashes, elapsed))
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
        Err(e) => Err(format!("{exe} cannot be run ({e}); install nauty (apt-get install -y nauty)")),
    }
}
