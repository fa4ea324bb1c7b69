//! Files for the command-line tests: fresh temporary folders, their listings, and generated
//! theory files too large to ship (the inputs of the budget, memory and reader-limit tests).

use std::path::{Path, PathBuf};

/// An empty folder `catcheck-{tag}-{pid}` under the system's temporary folder (emptied if a
/// previous run left it). Panics if it cannot be made: a test with no folder cannot run.
pub fn fresh_dir(tag: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("catcheck-{tag}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// The names of the entries of folder `d`, sorted.
pub fn file_names(d: &Path) -> Vec<String> {
    let mut v: Vec<String> = std::fs::read_dir(d)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    v.sort();
    v
}

/// Writes `{"catcheck":1,"entries":[...]}` with one explicit category `D` of `n` objects
/// `o0 .. o{n-1}` and no other arrows to `d/discrete_{n}.json`, and returns that path.
pub fn discrete_theory(d: &Path, n: usize) -> PathBuf {
    let objs: Vec<String> = (0..n).map(|i| format!("\"o{i}\"")).collect();
    let text = format!(
        r#"{{"catcheck":1,"entries":[{{"kind":"category","name":"D","objects":[{}],"arrows":[]}}]}}"#,
        objs.join(",")
    );
    let p = d.join(format!("discrete_{n}.json"));
    std::fs::write(&p, text).unwrap();
    p
}

/// Writes a theory file with one thin category `C`, the chain `o0 -> o1 -> ... -> o{n-1}`
/// (`n >= 1`), to `d/chain_{n}.json`, and returns that path.
pub fn chain_theory(d: &Path, n: usize) -> PathBuf {
    let objs: Vec<String> = (0..n).map(|i| format!("\"o{i}\"")).collect();
    let rel: Vec<String> = (1..n)
        .map(|i| format!("[\"o{}\",\"o{i}\"]", i - 1))
        .collect();
    let text = format!(
        r#"{{"catcheck":1,"entries":[{{"kind":"thin","name":"C","objects":[{}],"relation":[{}]}}]}}"#,
        objs.join(","),
        rel.join(",")
    );
    let p = d.join(format!("chain_{n}.json"));
    std::fs::write(&p, text).unwrap();
    p
}

/// A composition-table line (the SmallCategories format, one line) of the group `Z_n`
/// (`i∘j = i + j mod n`), `n >= 1`.
pub fn cyclic_line(n: usize) -> String {
    let rows: Vec<String> = (0..n)
        .map(|i| {
            let r: Vec<String> = (0..n).map(|j| ((i + j) % n).to_string()).collect();
            format!("[{}]", r.join(","))
        })
        .collect();
    format!("[{}]\n", rows.join(","))
}

/// A composition-table line of the group `Z2^k` (`i∘j = i xor j`).
pub fn z2k_line(k: u32) -> String {
    let n = 1usize << k;
    let rows: Vec<String> = (0..n)
        .map(|i| {
            let r: Vec<String> = (0..n).map(|j| (i ^ j).to_string()).collect();
            format!("[{}]", r.join(","))
        })
        .collect();
    format!("[{}]\n", rows.join(","))
}

/// Writes a theory file with the monoid `T4` of all maps of a 4-element set (256 arrows, one
/// object `X`, composed as maps), the discrete category `Three` (objects `a`, `b`, `c`), the
/// functor `XXX: Three → T4` sending each object to `X`, and `extra` (more entries, each
/// beginning with a comma) to `d/t4.json`, and returns that path: `X + X + X` and `X × X × X`
/// are over 256³ cocones and cones, beyond any small budget.
pub fn t4_theory(d: &Path, extra: &str) -> PathBuf {
    let maps: Vec<[usize; 4]> = (0..256)
        .map(|c| [c % 4, (c / 4) % 4, (c / 16) % 4, (c / 64) % 4])
        .collect();
    let name = |m: &[usize; 4]| format!("m{}{}{}{}", m[0], m[1], m[2], m[3]);
    let id = [0, 1, 2, 3];
    let arrows: Vec<String> = maps
        .iter()
        .filter(|m| **m != id)
        .map(|m| format!("[\"{}\",\"X\",\"X\"]", name(m)))
        .collect();
    let mut comp = Vec::new();
    for g in maps.iter().filter(|m| **m != id) {
        for f in maps.iter().filter(|m| **m != id) {
            let gf = [g[f[0]], g[f[1]], g[f[2]], g[f[3]]];
            let gf = if gf == id {
                "1_X".to_string()
            } else {
                name(&gf)
            };
            comp.push(format!("[\"{}\",\"{}\",\"{gf}\"]", name(g), name(f)));
        }
    }
    let p = d.join("t4.json");
    std::fs::write(
        &p,
        format!(
            r#"{{"catcheck":1,"entries":[{{"kind":"category","name":"T4","objects":["X"],"arrows":[{}],"composition":[{}]}},{{"kind":"category","name":"Three","objects":["a","b","c"],"arrows":[]}},{{"kind":"functor","name":"XXX","source":"Three","target":"T4","objects":{{"a":"X","b":"X","c":"X"}}}}{extra}]}}"#,
            arrows.join(","),
            comp.join(",")
        ),
    )
    .unwrap();
    p
}
