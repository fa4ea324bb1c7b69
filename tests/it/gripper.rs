//! The gripper simulator: the incremental tracker against full recomputation, determinism over
//! thread counts, the model's rules (edge rule, particle counts, conservation, the initial
//! phase), and every bad-input rejection through the built binary.
//!
//! Heavy runs (1000 runs of the paper's configuration) only with `CATCHECK_HEAVY=1`.

use catcheck::gripper::{
    simulate, FullRecompute, Incremental, Keep, Model, Params, Sim, TargetKind,
};
use std::process::Command;

fn model(n: usize, target: TargetKind, smin: u32, smax: u32, unit: f64, cycles: usize) -> Model {
    Params {
        n,
        target,
        waves: 8,
        smin,
        smax,
        unit,
        cycles,
    }
    .model()
    .expect("valid parameters")
}

fn paper(target: TargetKind, smin: u32, cycles: usize) -> Model {
    Params {
        cycles,
        ..Params::paper(target, smin)
    }
    .model()
    .expect("valid parameters")
}

/// Runs both trackers side by side and asserts identical moves, heights, keys and R_a.
fn assert_same_trajectory(m: &Model, seed: u64, run: u64) {
    let mut a: Sim<Incremental> = Sim::new(m, seed, run);
    let mut b: Sim<FullRecompute> = Sim::new(m, seed, run);
    use catcheck::gripper::Fitness;
    assert_eq!(a.fitness().keys(), b.fitness().keys());
    assert_eq!(a.ra_int(), b.ra_int());
    for t in 1..=m.cycles {
        let sa = a.step();
        let sb = b.step();
        assert_eq!(sa, sb, "cycle {t}: different steps");
        assert_eq!(a.last_move(), b.last_move(), "cycle {t}: different moves");
        assert_eq!(a.heights(), b.heights(), "cycle {t}");
        assert_eq!(a.ra_int(), b.ra_int(), "cycle {t}: R_a");
        assert_eq!(a.fitness().keys(), b.fitness().keys(), "cycle {t}: keys");
    }
}

#[test]
fn incremental_equals_full_recomputation() {
    assert_same_trajectory(&paper(TargetKind::A, 2, 1500), 7, 0);
    assert_same_trajectory(&paper(TargetKind::B, 2, 1500), 7, 3);
    assert_same_trajectory(&paper(TargetKind::B, 4, 600), 11, 1);
    assert_same_trajectory(&model(64, TargetKind::A, 1, 4, 0.1, 800), 1, 0);
    assert_same_trajectory(&model(16, TargetKind::B, 1, 2, 0.25, 300), 2, 5);
    // a coarse unit, so that exact ties and "nothing moves" cycles happen
    assert_same_trajectory(&model(32, TargetKind::A, 1, 3, 0.5, 300), 3, 2);
}

#[test]
fn simulate_statistics_equal_with_either_tracker() {
    let m = model(128, TargetKind::B, 1, 5, 0.05, 400);
    let keep = Keep {
        scales: true,
        per_run: true,
    };
    let a = simulate::<Incremental>(&m, 5, 9, 2, keep, None);
    let b = simulate::<FullRecompute>(&m, 5, 9, 1, keep, None);
    assert_eq!(a, b);
}

#[test]
fn same_seed_same_statistics_for_any_thread_count() {
    let m = paper(TargetKind::B, 2, 400);
    let keep = Keep {
        scales: true,
        per_run: true,
    };
    let one = simulate::<Incremental>(&m, 42, 13, 1, keep, None);
    for threads in [2, 3, 8] {
        let many = simulate::<Incremental>(&m, 42, 13, threads, keep, None);
        assert_eq!(one, many, "{threads} threads");
        assert_eq!(one.csv(true), many.csv(true));
    }
    let other = simulate::<Incremental>(&m, 43, 13, 2, keep, None);
    assert_ne!(
        one.ra_sum, other.ra_sum,
        "a different seed gives different runs"
    );
}

#[test]
fn csv_does_not_depend_on_threads_through_the_binary() {
    let run = |threads: &str| {
        let out = Command::new(env!("CARGO_BIN_EXE_catcheck"))
            .args([
                "gripper",
                "simulate",
                "--runs",
                "7",
                "--cycles",
                "200",
                "--target",
                "b",
                "--scales",
                "--threads",
                threads,
            ])
            .output()
            .expect("run catcheck");
        assert!(
            out.status.success(),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
        String::from_utf8(out.stdout).expect("utf-8")
    };
    let one = run("1");
    assert_eq!(one, run("2"));
    assert_eq!(one, run("5"));
    let mut lines = one.lines();
    assert_eq!(
        lines.next(),
        Some("cycle,ra_mean,ra_sem,particles_mean,win_s2,win_s3,win_s4,win_s5,win_s6,win_s7,win_none")
    );
    assert_eq!(
        one.lines().count(),
        202,
        "header, the flat start and 200 cycles"
    );
    assert!(one.lines().nth(1).is_some_and(|l| l.starts_with("0,")));
}

#[test]
fn every_move_conserves_height_and_moves_two_to_the_s_particles() {
    for (m, seed) in [
        (paper(TargetKind::A, 2, 1000), 1),
        (paper(TargetKind::B, 3, 1000), 2),
        (model(32, TargetKind::A, 1, 3, 0.2, 500), 3),
    ] {
        let mut sim: Sim<Incremental> = Sim::new(&m, seed, 0);
        for t in 1..=m.cycles {
            let before = sim.heights().to_vec();
            let step = sim.step();
            let after = sim.heights();
            assert_eq!(after.iter().sum::<i64>(), 0, "cycle {t}: total height");
            let Some(s) = step.scale else {
                assert_eq!(before, after);
                assert_eq!(step.particles, 0);
                continue;
            };
            let len = 1usize << s;
            assert_eq!(step.particles as usize, len);
            let mv = sim.last_move().clone();
            let area = mv.p * len..(mv.p + 1) * len;
            // The area's every pixel changed by dir; 2^S distinct neighbour pixels by -dir;
            // nothing else changed.
            let mut sorted = mv.pixels.clone();
            sorted.sort_unstable();
            sorted.dedup();
            assert_eq!(
                sorted.len(),
                len,
                "cycle {t}: 2^S distinct neighbour pixels"
            );
            for x in 0..m.n {
                let d = after[x] - before[x];
                if area.contains(&x) {
                    assert_eq!(d, mv.dir);
                } else if sorted.binary_search(&x).is_ok() {
                    assert_eq!(d, -mv.dir);
                } else {
                    assert_eq!(d, 0, "cycle {t}: pixel {x} changed");
                }
            }
            let m_areas = m.n >> s;
            if mv.p > 0 && mv.p + 1 < m_areas {
                let left = sorted.iter().filter(|&&x| x < area.start).count();
                assert_eq!(left, len / 2, "half to the left");
                assert!(sorted
                    .iter()
                    .all(|&x| x >= area.start - len && x < area.end + len));
            }
        }
    }
}

#[test]
fn edge_rule_moves_everything_to_the_one_neighbour() {
    // A tall bump over the first 8 pixels: the edge area 0 at scale 3 is the maximum, D < 0
    // (the gripper is far below the target), so area 0 is raised and all 8 pixels of area 1 are
    // lowered.
    let mut t = vec![0.0; 32];
    for v in t.iter_mut().take(8) {
        *v = 4.0;
    }
    let m = model(32, TargetKind::Profile(t), 3, 3, 1.0, 1);
    let mut sim: Sim<Incremental> = Sim::new(&m, 1, 0);
    let step = sim.step();
    assert_eq!(step.scale, Some(3));
    assert_eq!(step.area, 0);
    let g = sim.heights();
    assert!(g[..8].iter().all(|&v| v == 1), "{g:?}");
    assert!(g[8..16].iter().all(|&v| v == -1), "{g:?}");
    assert!(g[16..].iter().all(|&v| v == 0), "{g:?}");
    // And at the right edge.
    let mut t = vec![0.0; 32];
    for v in t.iter_mut().skip(24) {
        *v = -4.0;
    }
    let m = model(32, TargetKind::Profile(t), 3, 3, 1.0, 1);
    let mut sim: Sim<Incremental> = Sim::new(&m, 1, 0);
    let step = sim.step();
    assert_eq!((step.scale, step.area), (Some(3), 3));
    let g = sim.heights();
    assert!(g[24..].iter().all(|&v| v == -1), "{g:?}");
    assert!(g[16..24].iter().all(|&v| v == 1), "{g:?}");
    assert!(g[..16].iter().all(|&v| v == 0), "{g:?}");
}

#[test]
fn symmetric_ties_are_exact() {
    // TARGET A at scale 6: all 16 areas have the same |D| (edges included); it is the maximum.
    let m = paper(TargetKind::A, 2, 1);
    let sim: Sim<Incremental> = Sim::new(&m, 1, 0);
    use catcheck::gripper::Fitness;
    let keys = sim.fitness().keys();
    let best = *keys.iter().max().expect("keys");
    let winners: Vec<_> = (0..keys.len())
        .filter(|&i| keys[i] == best)
        .map(|i| m.decode(i))
        .collect();
    assert_eq!(winners.len(), 16, "{winners:?}");
    assert!(winners.iter().all(|&(s, _)| s == 6));
    // The tie is broken at random: different runs start in different areas.
    let firsts: std::collections::BTreeSet<usize> = (0..40)
        .map(|r| {
            let mut s: Sim<Incremental> = Sim::new(&m, 1, r);
            s.step().area
        })
        .collect();
    assert!(firsts.len() > 5, "{firsts:?}");
}

#[test]
fn initial_phase_moves_64_particles_per_cycle() {
    for target in [TargetKind::A, TargetKind::B] {
        let m = paper(target.clone(), 2, 60);
        let st = simulate::<Incremental>(&m, 1, 20, 2, Keep::default(), None);
        for t in 1..=60 {
            assert_eq!(st.particles_mean(t), 64.0, "{target:?}, cycle {t}");
        }
    }
}

#[test]
fn targets_a_and_b_have_the_same_initial_ra() {
    let a = paper(TargetKind::A, 2, 1);
    let b = paper(TargetKind::B, 2, 1);
    let ra = |m: &Model| {
        let s: Sim<Incremental> = Sim::new(m, 1, 0);
        m.ra_real(s.ra_int() as f64)
    };
    let (ra_a, ra_b) = (ra(&a), ra(&b));
    assert!((ra_a - 2.0 / std::f64::consts::PI).abs() < 1e-3, "{ra_a}");
    assert!((ra_a - ra_b).abs() / ra_a < 0.02, "A {ra_a} B {ra_b}");
}

#[test]
fn heavy_paper_crossovers() {
    if std::env::var("CATCHECK_HEAVY").as_deref() != Ok("1") {
        eprintln!("skipped: set CATCHECK_HEAVY=1");
        return;
    }
    let (r, _) = catcheck::gripper::calibrate::evaluate(
        catcheck::gripper::DEFAULT_UNIT,
        3000,
        1000,
        1,
        std::thread::available_parallelism().map_or(1, |n| n.get()),
        None,
    )
    .expect("valid");
    for (c, p) in r.crossovers.iter().zip([375usize, 888, 1398]) {
        let c = c.expect("a crossover");
        assert!((c as f64 / p as f64 - 1.0).abs() < 0.1, "{c} vs {p}");
    }
}

// ---- bad input: exit status 2 and a clear message, one test per rejection ----

fn run_bad(args: &[&str]) -> String {
    let out = Command::new(env!("CARGO_BIN_EXE_catcheck"))
        .args(args)
        .output()
        .expect("run catcheck");
    assert_eq!(out.status.code(), Some(2), "{args:?}: {out:?}");
    assert!(out.stdout.is_empty(), "nothing on standard output");
    String::from_utf8_lossy(&out.stderr).into_owned()
}

#[test]
fn bad_n_not_a_power_of_two() {
    let e = run_bad(&["gripper", "simulate", "--n", "1000", "--runs", "1"]);
    assert!(e.contains("--n 1000") && e.contains("power of two"), "{e}");
}

#[test]
fn bad_smin_above_smax() {
    let e = run_bad(&[
        "gripper", "simulate", "--smin", "5", "--smax", "4", "--runs", "1",
    ]);
    assert!(e.contains("--smin 5 is greater than --smax 4"), "{e}");
}

#[test]
fn bad_scale_beyond_log2_n() {
    let e = run_bad(&[
        "gripper", "simulate", "--n", "64", "--smax", "6", "--runs", "1",
    ]);
    assert!(
        e.contains("--smax 6 is beyond") && e.contains("log2 N - 1 = 5"),
        "{e}"
    );
    let e = run_bad(&["gripper", "simulate", "--smin", "0", "--runs", "1"]);
    assert!(e.contains("--smin 0"), "{e}");
}

#[test]
fn bad_zero_runs() {
    let e = run_bad(&["gripper", "simulate", "--runs", "0"]);
    assert!(e.contains("--runs 0"), "{e}");
}

fn temp_file(name: &str, text: &str) -> std::path::PathBuf {
    let dir = std::env::temp_dir().join(format!("catcheck-gripper-test-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
    let p = dir.join(name);
    std::fs::write(&p, text).expect("write temp file");
    p
}

/// The error of `catcheck gripper simulate --n 8` on a target file of `text`.
fn bad_target_file(name: &str, text: &str) -> String {
    let p = temp_file(name, text);
    let ps = p.to_str().expect("utf-8 path");
    run_bad(&[
        "gripper",
        "simulate",
        "--n",
        "8",
        "--smax",
        "2",
        "--target-file",
        ps,
    ])
}

#[test]
fn bad_target_file_wrong_length() {
    let e = bad_target_file("short.txt", "0.5 0.25\n1 2 3\n");
    assert!(
        e.contains("expected 8 heights") && e.contains("found 5"),
        "{e}"
    );
}

#[test]
fn bad_target_file_non_number() {
    let e = bad_target_file("word.txt", "0 1 2 3\n4 five 6 7\n");
    assert!(e.contains("line 2, value 2") && e.contains("`five`"), "{e}");
}

#[test]
fn bad_unit_and_missing_file() {
    let e = run_bad(&["gripper", "simulate", "--unit", "0", "--runs", "1"]);
    assert!(e.contains("--unit"), "{e}");
    let e = run_bad(&["gripper", "simulate", "--target-file", "/nonexistent/t.txt"]);
    assert!(e.contains("/nonexistent/t.txt"), "{e}");
}

// ---- gripper mob ----

#[test]
fn mob_writes_the_theory_file_contract() {
    let out = Command::new(env!("CARGO_BIN_EXE_catcheck"))
        .args(["gripper", "mob", "--n", "16", "--smin", "2"])
        .output()
        .expect("run catcheck");
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).expect("JSON");
    assert_eq!(v["catcheck"], 1);
    let e = &v["entries"][0];
    assert_eq!(e["kind"], "composite");
    assert_eq!(e["name"], "gripper_n16_a_smin2");
    assert_eq!(e["initial"], 0);
    let n = e["n_states"].as_u64().expect("n_states") as usize;
    assert_eq!(n, 24);
    let steps = e["steps"].as_array().expect("steps");
    assert_eq!(steps.len(), 50);
    for s in steps {
        let a = s[0].as_u64().expect("index") as usize;
        let b = s[1].as_u64().expect("index") as usize;
        assert!(a < n && b < n && a != b);
    }
    let robot = e["parts"]["robot"]["projection"].as_array().expect("robot");
    let target = e["parts"]["target"]["projection"]
        .as_array()
        .expect("target");
    assert_eq!((robot.len(), target.len()), (n, n));
    assert_eq!(robot[0], "0,0,0,0", "state 0 is the flat start");
    // held exactly at the states without successors
    for (i, t) in target.iter().enumerate() {
        let has_succ = steps.iter().any(|s| s[0].as_u64() == Some(i as u64));
        assert_eq!(t == "held", !has_succ, "state {i}");
    }
}

/// Runs `catcheck ARGS`; expects exit status 3 and `needle` in standard error.
fn run_undecided(args: &[&str], needle: &str) {
    let out = Command::new(env!("CARGO_BIN_EXE_catcheck"))
        .args(args)
        .output()
        .expect("run catcheck");
    assert_eq!(out.status.code(), Some(3), "{args:?}");
    let e = String::from_utf8_lossy(&out.stderr);
    assert!(e.contains(needle), "{e}");
}

#[test]
fn mob_refuses_above_the_state_cap_with_status_3() {
    let mob = ["gripper", "mob", "--n", "16", "--smin", "1"];
    run_undecided(
        &[&mob[..], &["--max-states", "100"]].concat(),
        "more than --max-states 100 states",
    );
    run_undecided(
        &[&mob[..], &["--horizon", "5"]].concat(),
        "not closed within --horizon 5",
    );
}

#[test]
fn mob_rejects_large_n() {
    let e = run_bad(&["gripper", "mob", "--n", "128"]);
    assert!(e.contains("--n 128"), "{e}");
}

// ---- panel and chart writers ----

#[test]
fn fig4_writes_every_panel() {
    let dir = std::env::temp_dir().join(format!("catcheck-fig4-test-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
    let cfg = catcheck::gripper::fig4::Fig4Config {
        unit: catcheck::gripper::DEFAULT_UNIT,
        cycles: 300,
        runs: 3,
        seed: 1,
        threads: 2,
    };
    let s = catcheck::gripper::fig4::write_fig4(&dir, &cfg, None).expect("fig4");
    for panel in ["a", "b", "c", "d", "d_b", "e", "f", "g"] {
        for ext in ["csv", "svg"] {
            let name = format!("fig4{panel}.{ext}");
            assert!(s.files.contains(&name), "{name}");
            let text = std::fs::read_to_string(dir.join(&name)).expect("written");
            assert!(!text.is_empty());
            if ext == "svg" {
                assert!(text.starts_with("<svg") && text.trim_end().ends_with("</svg>"));
            }
        }
    }
    let d = std::fs::read_to_string(dir.join("fig4d.csv")).expect("fig4d");
    assert_eq!(d.lines().count(), 302);
    assert!(d.starts_with("cycle,ra_smin2,sem_smin2,"));
    let e = std::fs::read_to_string(dir.join("fig4e.csv")).expect("fig4e");
    assert!(e.contains("\n7,8,6435,48048,"), "{e}");
    assert_eq!(s.cycles_simulated, 8 * 3 * 300);
}

#[test]
fn accuracy_tables_are_consistent() {
    let rows = catcheck::gripper::accuracy::runs_vs_error(
        catcheck::gripper::DEFAULT_UNIT,
        600,
        &[2, 4],
        5,
        1,
        2,
        None,
    )
    .expect("accuracy");
    assert_eq!(rows.iter().map(|r| r.runs).collect::<Vec<_>>(), vec![2, 4]);
    for r in &rows {
        assert!(r.ra_se > 0.0 && r.seconds >= 0.0);
        let found = 5 - r.crossover_missing[0];
        assert!(found == 0 || r.crossover_mean[0] > 100.0);
    }
    let t = catcheck::gripper::accuracy::incremental_vs_full(&[64, 128], 0.05, 200, 2)
        .expect("trackers");
    assert!(t.iter().all(|r| r.identical));
}

// ---- property: the incremental tracker equals full recomputation on random models ----

mod random_models {
    use super::*;
    use proptest::prelude::*;

    fn arb_model() -> impl Strategy<Value = Model> {
        (3u32..=8)
            .prop_flat_map(|log2n| {
                let n = 1usize << log2n;
                (
                    Just(n),
                    1u32..log2n,
                    1u32..log2n,
                    proptest::collection::vec(-2.0f64..2.0, n),
                    prop_oneof![Just(0.05f64), Just(0.25), Just(1.0), 0.01f64..1.5],
                )
            })
            .prop_map(|(n, a, b, profile, unit)| {
                let (smin, smax) = (a.min(b), a.max(b));
                Params {
                    n,
                    target: TargetKind::Profile(profile),
                    waves: 8,
                    smin,
                    smax,
                    unit,
                    cycles: 150,
                }
                .model()
                .expect("valid by construction")
            })
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(48))]
        #[test]
        fn incremental_equals_full_on_random_models(m in arb_model(), seed in any::<u64>(), run in 0u64..1000) {
            assert_same_trajectory(&m, seed, run);
        }
    }
}
