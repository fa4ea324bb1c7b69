//! The bodies of the fuzz targets, one function per target, shared by the targets under
//! `fuzz/fuzz_targets/` and by the replay test `tests/it/fuzz_replay.rs` (both include this file
//! with `#[path]`), so that `cargo test` runs exactly what the fuzzer runs.
//!
//! Each function feeds arbitrary bytes to one reader of untrusted input and asserts that it
//! never panics and returns a value or a typed error; where it is cheap, it also checks a
//! round trip. Work is capped (small sizes only) so that every input runs in milliseconds.
//!
//! The `args` target's body is in `args_check.rs`: it needs the command's flag definitions.

// Each fuzz target uses one of these functions; the others are unused there.
#![allow(dead_code)]

use catcheck::core::axioms::AssocMethod;
use catcheck::core::Category;

/// A fuzz target's body: arbitrary bytes in, a panic is a failure.
pub type Body = fn(&[u8]);

/// The names of the targets whose bodies are here, with the body.
pub const TARGETS: [(&str, Body); 7] = [
    ("theory", theory),
    ("table", table),
    ("certificate", certificate),
    ("target", target_file),
    ("count", count),
    ("paths", paths),
    ("enumerate_merge", enumerate_merge),
];

/// The largest table (in arrows) whose canonical form is computed.
const CANON_ARROWS: usize = 12;

/// The canonical forms computed per input (the first tables of the file).
const CANON_TABLES: usize = 8;

/// Search nodes of one canonical form.
const CANON_NODES: u64 = 20_000;

/// Theory files (`catcheck check FILE`): the theory-file reader with every kind the command
/// line reads, both associativity checks, and the table reader on the same bytes.
pub fn theory(data: &[u8]) {
    // Block models and transition systems are limited to 20,000 states here (the refusal
    // above the limit is fuzzed too): a legitimate model of a million states takes 5 s to build
    // in a release build and over 28 s in the instrumented fuzz build, which libFuzzer reports
    // as a timeout (a found input: two block models of 64 areas, 766,480 arrangements).
    let budget = catcheck::budget::Budget::unlimited().with_max_states(Some(20_000));
    catcheck::check::fuzz_one(data, &catcheck::mob::kinds(), &budget.read_limits());
}

/// Table files (`catcheck check --format table`, `catcheck canon --format table`): the whole
/// file through `check_table`; every line through the matrix reader, the structure inference
/// and the kernel, with the round trip `parse_matrix_with(to_line(c), &catcheck::theory::ReadLimits::unlimited()) == m`; and the canonical form
/// of the first small tables (the form's own table has the same form).
pub fn table(data: &[u8]) {
    use catcheck::theory::table;
    let Ok(text) = std::str::from_utf8(data) else {
        return;
    };
    // `check --format table`: a value (the verdicts) or a typed error.
    let _ = catcheck::check::check_table(text, "fuzz", AssocMethod::Generators, 3);
    for (i, (k, line)) in table::lines(text).enumerate() {
        let loc = format!("line {k}");
        let Ok(m) =
            table::parse_matrix_with(line, &loc, &catcheck::theory::ReadLimits::unlimited())
        else {
            continue;
        };
        let Ok(c) = table::from_matrix(&m) else {
            continue;
        };
        let again = table::to_line(&c);
        let back =
            table::parse_matrix_with(&again, &loc, &catcheck::theory::ReadLimits::unlimited())
                .expect("to_line writes a readable line");
        assert_eq!(back, m, "table round trip: {line} -> {again}");
        if m.len() > CANON_ARROWS || i >= CANON_TABLES {
            continue;
        }
        // `canon --format table`: the kernel first, then the canonical form.
        let Ok(checked) = Category::new(c) else {
            continue;
        };
        let Ok(form) = catcheck::canon::canonical_form_with_budget(&checked, CANON_NODES) else {
            continue;
        };
        form.verify(&checked)
            .expect("a canonical form verifies against its source");
        let line2 = form.table_line();
        let m2 = table::parse_matrix_with(
            &line2,
            "canonical",
            &catcheck::theory::ReadLimits::unlimited(),
        )
        .expect("a canonical line is readable");
        let c2 = table::from_matrix(&m2).expect("a canonical table is a category");
        let c2 = Category::new(c2).expect("a canonical table passes the kernel");
        if let Ok(form2) = catcheck::canon::canonical_form_with_budget(&c2, CANON_NODES) {
            assert_eq!(
                form2.table_line(),
                line2,
                "canonical form of a canonical form"
            );
        }
    }
}

/// Certificates (`catcheck verify`): the kernel's verifier accepts (a claim and a kind) or
/// refuses with a typed error; an accepted certificate is accepted again after a round trip
/// through `serde_json` (pretty-printed), with the same claim.
pub fn certificate(data: &[u8]) {
    use catcheck::core::certificate::{verify, CertError};
    let Ok(text) = std::str::from_utf8(data) else {
        return;
    };
    match verify(text) {
        Ok(v) => {
            assert!(v.kind == "explicit" || v.kind == "thin", "kind {}", v.kind);
            let value: serde_json::Value =
                serde_json::from_str(text).expect("an accepted certificate is JSON");
            let pretty = serde_json::to_string_pretty(&value).expect("a Value prints");
            assert_eq!(verify(&pretty), Ok(v), "verify after a JSON round trip");
        }
        Err(CertError::Malformed(m)) => assert!(!m.at.is_empty(), "a malformed error says where"),
        Err(e) => {
            let _ = e.to_string();
        }
    }
}

/// Target files (`catcheck gripper ... --target-file`): the profile reader with a pixel count
/// taken from the first bytes (mostly a valid power of two, sometimes any number), then the
/// model built from the profile. An accepted profile has exactly `n` finite heights.
pub fn target_file(data: &[u8]) {
    use catcheck::gripper::{parse_profile, Params, TargetKind};
    let Some((&first, rest)) = data.split_first() else {
        return;
    };
    // The first byte: below 192, a pixel count 4 << (byte % 9) (4 ..= 1024, the sizes the
    // simulator uses) and the text follows; otherwise any count, as the next 8 bytes (little
    // endian), then the text: the reader itself must refuse it without allocating for it.
    let (n, text) = if first < 192 {
        (4usize << (first % 9), rest)
    } else {
        let at = rest.len().min(8);
        (word(rest, 0) as usize, &rest[at..])
    };
    let Ok(text) = std::str::from_utf8(text) else {
        return;
    };
    let Ok(profile) = parse_profile(text, "fuzz", n) else {
        return;
    };
    assert_eq!(profile.len(), n);
    assert!(profile.iter().all(|x| x.is_finite()));
    let params = Params {
        n,
        target: TargetKind::Profile(profile),
        waves: 8,
        smin: 1,
        smax: n.trailing_zeros().saturating_sub(1).max(1),
        unit: catcheck::gripper::DEFAULT_UNIT,
        cycles: 1,
    };
    let _ = params.model();
}

/// The arguments of `catcheck count` (N, S, B): the library refuses or counts, never panics,
/// never gives a non-finite estimate, and the exact method agrees with the plain closed forms
/// wherever it is cheap.
pub fn count(data: &[u8]) {
    use catcheck::count::{
        closed, exact_counts, f64_counts, lgamma_counts, BlockModel, CountError,
    };
    let flags = data.first().copied().unwrap_or(0);
    // Half the time a power of two, so that most inputs reach the counting code.
    let n = if flags & 1 == 0 {
        1u64 << (word(data, 1) % 64)
    } else {
        word(data, 1)
    };
    let scale = if flags & 2 == 0 {
        (word(data, 9) % 48) as u32
    } else {
        word(data, 9) as u32
    };
    let blocks = match flags >> 2 & 3 {
        0 => None,
        1 => Some(word(data, 17) % 4096),
        _ => Some(word(data, 17)),
    };
    let Ok(model) = BlockModel::new(n, scale, blocks) else {
        return;
    };
    let lg = lgamma_counts(&model);
    for e in [lg.states, lg.transitions] {
        assert!(e.is_zero() || e.ln().is_finite());
        assert!(!e.to_scientific().contains("inf") && !e.to_scientific().contains("NaN"));
    }
    match f64_counts(&model) {
        Ok(c) => assert!(c.states.value().is_some_and(f64::is_finite)),
        Err(CountError::Overflow { .. }) => {}
        Err(e) => panic!("unexpected {e}"),
    }
    let (top, _) = model.states_binomial();
    if top <= 1 << 12 {
        let c = exact_counts(&model).expect("small enough");
        assert_eq!(c.states, closed::states(model.areas(), model.blocks()));
        assert_eq!(
            c.transitions,
            closed::transitions(model.areas(), model.blocks())
        );
    }
}

/// The part files of `catcheck enumerate merge`: the input is up to four part files separated
/// by the byte 0x1e. Each goes through the part reader (`PartSummary::read`): a part it accepts
/// passes its own consistency check and comes back the same from its JSON; the parts it accepts
/// go through the merge's checks (`merge_within`, for cells of at most 7 arrows, whose shape list
/// takes milliseconds), and a merge it accepts is the whole cell, consistent, with the sums of
/// the parts.
pub fn enumerate_merge(data: &[u8]) {
    use catcheck::enumerate::split::{merge_within, Part, PartSummary};
    let Ok(text) = std::str::from_utf8(data) else {
        return;
    };
    let limits = catcheck::theory::ReadLimits::unlimited();
    let mut parts = Vec::new();
    for (i, t) in text.split('\u{1e}').take(4).enumerate() {
        let Ok(p) = PartSummary::read(t, &limits) else {
            continue;
        };
        assert_eq!(p.check(), Ok(()));
        // The same part back from its JSON (`seconds` up to the last bits of its decimal form).
        let back = PartSummary::from_json(&serde_json::Value::Object(p.to_json())).unwrap();
        assert_eq!(
            (&back.options, back.part, back.split, &back.stats),
            (&p.options, p.part, p.split, &p.stats)
        );
        assert!((back.seconds - p.seconds).abs() <= 1e-9 * p.seconds.abs().max(1.0));
        parts.push((format!("part{i}"), p));
    }
    if parts.is_empty() || parts.iter().any(|(_, p)| p.options.arrows > 7) {
        return;
    }
    let Ok(m) = merge_within(&parts, &catcheck::budget::Budget::unlimited()) else {
        return;
    };
    let whole = &m.summary;
    assert_eq!(whole.part, Part::WHOLE);
    assert_eq!(whole.check(), Ok(()));
    let total: u128 = parts.iter().map(|(_, p)| p.stats.total() as u128).sum();
    assert_eq!(whole.stats.total() as u128, total);
    assert_eq!(whole.part.modulus(), 1);
    assert_eq!(parts.len() as u64, parts[0].1.part.modulus());
}

/// The little-endian 64-bit word at `at` (zeros past the end).
fn word(data: &[u8], at: usize) -> u64 {
    let mut b = [0u8; 8];
    for (i, x) in b.iter_mut().enumerate() {
        *x = data.get(at + i).copied().unwrap_or(0);
    }
    u64::from_le_bytes(b)
}

/// The folder of the `paths` target, made once per process: a theory file `a.json`, a symbolic
/// link and a hard link to it, files whose names hold `#` and `:` (`d#1/s.json`, `b#c.json`,
/// `x:1`), a table file `T` and a folder `dir`. Every path of an input stays inside it.
fn paths_folder() -> &'static std::path::Path {
    static DIR: std::sync::OnceLock<std::path::PathBuf> = std::sync::OnceLock::new();
    DIR.get_or_init(|| {
        let d = std::env::temp_dir().join(format!("catcheck-fuzz-paths-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&d);
        std::fs::create_dir_all(d.join("d#1")).expect("the fuzz folder");
        std::fs::create_dir_all(d.join("dir")).expect("the fuzz folder");
        for f in ["a.json", "d#1/s.json", "b#c.json", "x:1", "T"] {
            std::fs::write(d.join(f), "{}").expect("a fuzz file");
        }
        let _ = std::os::unix::fs::symlink("a.json", d.join("link.json"));
        let _ = std::fs::hard_link(d.join("a.json"), d.join("hard.json"));
        d
    })
}

/// A path of the `paths` target's input, kept inside [`paths_folder`]: only the characters
/// `A-Za-z0-9#:._-`, components joined by `/`, no `..` and no empty component; `-` alone is
/// kept (standard input or output).
fn paths_spec(raw: &str) -> String {
    if raw == "-" {
        return raw.to_string();
    }
    let clean: String = raw
        .chars()
        .filter(|c| c.is_ascii_alphanumeric() || "#:._-/".contains(*c))
        .take(64)
        .collect();
    let parts: Vec<&str> = clean
        .split('/')
        .filter(|p| !p.is_empty() && *p != "..")
        .collect();
    format!("{}/{}", paths_folder().display(), parts.join("/"))
}

/// The file the reader opens for an input, worked out here apart from the library (the
/// contract of docs/theory-format.md): a theory spec is cut at its last `#` when a name follows,
/// a table spec at its last `:` when only digits follow.
fn paths_reader_file(kind: u8, spec: &str) -> String {
    let cut = |sep: char, ok: &dyn Fn(&str) -> bool| match spec.rfind(sep) {
        Some(i) if ok(&spec[i + 1..]) => spec[..i].to_string(),
        _ => spec.to_string(),
    };
    match kind {
        b'i' => cut('#', &|n: &str| !n.is_empty()),
        b't' => cut(':', &|k: &str| {
            !k.is_empty() && k.bytes().all(|b| b.is_ascii_digit())
        }),
        _ => spec.to_string(),
    }
}

/// The (device, inode) of the regular file at `p`, links followed.
fn paths_id(p: &str) -> Option<(u64, u64)> {
    use std::os::unix::fs::MetadataExt;
    std::fs::metadata(p)
        .ok()
        .filter(|m| m.is_file())
        .map(|m| (m.dev(), m.ino()))
}

/// The names in [`paths_folder`], recursively, sorted.
fn paths_listing() -> Vec<std::path::PathBuf> {
    fn walk(d: &std::path::Path, out: &mut Vec<std::path::PathBuf>) {
        let Ok(rd) = std::fs::read_dir(d) else { return };
        for e in rd.flatten() {
            let p = e.path();
            if p.is_dir() && !p.is_symlink() {
                walk(&p, out);
            }
            out.push(p);
        }
    }
    let mut v = Vec::new();
    walk(paths_folder(), &mut v);
    v.sort();
    v
}

/// The command line's check of its outputs (`catcheck::output_path::check`): the input is lines
/// `KIND PATH`, KIND `i` a theory spec, `t` a table spec, `f` a file read whole, `o` an output
/// file, `d` an output folder, and a line `j` for `--json` (at most 8 lines; the paths kept
/// inside one folder of files with `#` and `:` in their names and links between them). It
/// never panics, leaves the folder as it was (its probe of a folder is removed), and agrees
/// with the contract worked out here: when it accepts, no output file is the file the reader
/// opens for an input (by device and inode), there is at most one `-`, none beside `j` or as a
/// folder; when it refuses an overwrite, there is one.
pub fn paths(data: &[u8]) {
    use catcheck::output_path::{check, InputArg, Output, OutputArg, PathError};
    let text = String::from_utf8_lossy(data);
    let mut inputs: Vec<(u8, String)> = Vec::new();
    let mut outputs: Vec<(bool, String)> = Vec::new();
    let mut json = false;
    for line in text.lines().take(8) {
        let Some(&kind) = line.as_bytes().first() else {
            continue;
        };
        let raw = line.get(1..).unwrap_or("").trim();
        match kind {
            b'i' | b't' | b'f' => inputs.push((kind, paths_spec(raw))),
            b'o' | b'd' => outputs.push((kind == b'd', paths_spec(raw))),
            b'j' => json = true,
            _ => {}
        }
    }
    let ins: Vec<InputArg> = inputs
        .iter()
        .map(|(k, s)| match k {
            b'i' => InputArg::theory("the input", s),
            b't' => InputArg::table("the input", s),
            _ => InputArg::file("--file", std::path::Path::new(s)),
        })
        .collect();
    let outs: Vec<OutputArg> = outputs
        .iter()
        .map(|(folder, s)| {
            let p = std::path::Path::new(s);
            if *folder {
                OutputArg::folder("--out", p, "the files")
            } else {
                OutputArg::file("--emit", p, "the file")
            }
        })
        .collect();
    let before = paths_listing();
    let verdict = check(&outs, &ins, json);
    assert_eq!(paths_listing(), before, "the check left a file behind");
    assert_eq!(
        check(&outs, &ins, json),
        verdict,
        "the check is not repeatable"
    );
    let collides = outputs.iter().any(|(folder, o)| {
        !folder
            && o != "-"
            && paths_id(o).is_some()
            && inputs.iter().any(|(k, s)| {
                // `-` is standard input, never a file of the folder.
                let file = paths_reader_file(*k, s);
                file != "-" && paths_id(&file) == paths_id(o)
            })
    });
    let stdouts: Vec<&OutputArg> = outs.iter().filter(|o| o.output == Output::Stdout).collect();
    match &verdict {
        Ok(()) => {
            assert!(
                !collides,
                "accepted an output onto an input: {outputs:?} {inputs:?}"
            );
            assert!(stdouts.len() <= 1, "accepted two outputs -");
            assert!(
                stdouts.iter().all(|o| !o.folder && !json),
                "accepted - as a folder or beside --json"
            );
        }
        Err(PathError::Overwrite { .. }) => {
            assert!(collides, "refused an overwrite that is none: {verdict:?}")
        }
        Err(e) => assert!(!e.to_string().is_empty()),
    }
}
