//! The `catcheck mob` and `catcheck robot` commands: the scenes' verdicts, the output of
//! `catcheck mob`, and one test per rejection path (exit status 2, message asserted).

use std::process::Command;

fn run(args: &[&str]) -> (i32, String, String) {
    catcheck_gen::cli::run(env!("CARGO_BIN_EXE_catcheck"), args)
}

use catcheck_gen::cli::last_json;

fn holds(j: &serde_json::Value, def: u64) -> serde_json::Value {
    j["definitions"]
        .as_array()
        .unwrap()
        .iter()
        .find(|d| d["def"] == def)
        .unwrap()["holds"]
        .clone()
}

fn def(j: &serde_json::Value, def: u64) -> serde_json::Value {
    j["definitions"]
        .as_array()
        .unwrap()
        .iter()
        .find(|d| d["def"] == def)
        .unwrap()
        .clone()
}

#[test]
fn rigid_gripper_is_hard_and_every_state_is_critical() {
    let (code, out, err) = run(&["robot", "theories/rigid_gripper.json", "--json"]);
    assert_eq!(code, 0, "{err}");
    let j = last_json(&out);
    assert_eq!(holds(&j, 9), true);
    assert_eq!(def(&j, 9)["sections"], "1");
    assert_eq!(holds(&j, 10), true);
    assert_eq!(def(&j, 10)["projection_is_isomorphism"], true);
    assert_eq!(holds(&j, 11), true);
    assert_eq!(def(&j, 12)["critical"], 4);
    assert_eq!(holds(&j, 13), true);
    assert_eq!(holds(&j, 14), true);
}

#[test]
fn jamming_gripper_is_soft_not_hard_with_two_critical_states() {
    let (code, out, err) = run(&["robot", "theories/jamming_gripper.json", "--json"]);
    assert_eq!(code, 0, "{err}");
    let j = last_json(&out);
    assert_eq!(def(&j, 9)["sections"], "10");
    assert_eq!(holds(&j, 10), false);
    assert_eq!(def(&j, 10)["projection_is_isomorphism"], false);
    assert_eq!(holds(&j, 11), true);
    assert_eq!(def(&j, 11)["projection_is_equivalence"], true);
    assert_eq!(
        def(&j, 11)["witness"]["backward"],
        serde_json::json!([
            ["soft down", "(3,0,0) soft down"],
            ["jammed down", "(1,1,1) jammed down"],
            ["jammed up", "(1,1,1) jammed up"]
        ])
    );
    assert_eq!(def(&j, 12)["critical"], 2);
    assert_eq!(
        def(&j, 12)["examples"],
        serde_json::json!(["(1,1,1) jammed down", "(1,1,1) jammed up"])
    );
    assert_eq!(holds(&j, 13), true);
    assert_eq!(holds(&j, 14), true);
}

#[test]
fn too_soft_gripper_is_soft_but_not_effective() {
    let (code, out, err) = run(&["robot", "theories/too_soft_gripper.json", "--json"]);
    assert_eq!(code, 1, "{err}");
    let j = last_json(&out);
    assert_eq!(def(&j, 9)["sections"], "100");
    assert_eq!(holds(&j, 10), false);
    assert_eq!(holds(&j, 11), true);
    assert_eq!(def(&j, 12)["critical"], 0);
    assert_eq!(holds(&j, 13), false);
    assert_eq!(def(&j, 13)["not_reaching"], 21);
    assert_eq!(holds(&j, 14), false);
}

#[test]
fn gripper_s7_is_soft_not_hard_through_coarse_graining() {
    let (code, out, err) = run(&["robot", "theories/gripper_s7.json", "--json"]);
    assert_eq!(code, 0, "{err}");
    let j = last_json(&out);
    assert_eq!(holds(&j, 10), false);
    assert_eq!(holds(&j, 11), true);
    assert_eq!(def(&j, 11)["projection_is_equivalence"], true);
    assert_eq!(holds(&j, 12), serde_json::Value::Null);
    // Sections of coarse-graining: a coarse count a splits into two fine counts in a + 1 ways.
    let mut expect = num_bigint::BigUint::from(1u32);
    for a in 0..=8u32 {
        for b in 0..=8 - a {
            for c in 0..=8 - a - b {
                let d = 8 - a - b - c;
                expect *= (a + 1) * (b + 1) * (c + 1) * (d + 1);
            }
        }
    }
    assert_eq!(def(&j, 9)["sections"], expect.to_string());
}

#[test]
fn equivalence_of_gripper_s7_says_equivalent_not_isomorphic() {
    let (code, out, err) = run(&["equivalence", "theories/gripper_s7.json", "--json"]);
    assert_eq!(code, 0, "{err}");
    let j = last_json(&out);
    assert_eq!(j["equivalent"], true);
    assert_eq!(j["isomorphic"], false);
}

#[test]
fn mob_prints_the_sizes_of_the_block_models() {
    let (code, out, err) = run(&["mob", "theories/gripper_s7.json", "--json"]);
    assert_eq!(code, 0, "{err}");
    let j = last_json(&out);
    let e = &j["entries"][0];
    assert_eq!(e["objects"], 6435);
    assert_eq!(e["generating_transitions"], 48048);
    assert_eq!(e["arrows"], (6435u64 * 6435).to_string());
    assert_eq!(e["components"], 1);
    assert_eq!(e["skeleton_objects"], 1);
    let e = &j["entries"][1];
    assert_eq!(e["objects"], 165);
    assert_eq!(e["generating_transitions"], 720);
    let (code, out, _) = run(&["mob", "--block", "1024,7,8"]);
    assert_eq!(code, 0);
    assert!(out.contains("objects: 6435"), "{out}");
    assert!(out.contains("generating transitions: 48048"), "{out}");
}

#[test]
fn mob_of_a_composite_and_its_hasse_diagram() {
    let (code, out, err) = run(&["mob", "theories/jamming_gripper.json", "--json"]);
    assert_eq!(code, 0, "{err}");
    let e = &last_json(&out)["entries"][0];
    assert_eq!(e["objects"], 12);
    assert_eq!(e["components"], 2);
    assert_eq!(e["skeleton_arrows"], "3");
    // 10 soft states x 10 + 2 x 2 jammed among themselves + 10 x 2 soft to jammed.
    assert_eq!(e["arrows"], "124");
    let (code, out, _) = run(&[
        "mob",
        "theories/rigid_gripper.json#pick_and_place",
        "--dot",
        "-",
    ]);
    assert_eq!(code, 0);
    assert!(out.starts_with("digraph"), "{out}");
    assert_eq!(out.matches("->").count(), 1, "{out}");
    assert!(out.contains("(+2 isomorphic)"), "{out}");
}

#[test]
fn dot_refuses_above_its_cap() {
    let (code, _, err) = run(&[
        "mob",
        "theories/too_soft_gripper.json",
        "--dot",
        "-",
        "--dot-max",
        "1",
    ]);
    assert_eq!(code, 2);
    assert!(
        err.contains("the skeleton has 2 objects, above the --dot-max limit of 1"),
        "{err}"
    );
}

fn rejects(args: &[&str], needle: &str) {
    let (code, out, err) = run(args);
    assert_eq!(code, 2, "stdout: {out}\nstderr: {err}");
    assert!(err.contains(needle), "expected {needle:?} in: {err}");
    assert!(!err.contains("panicked"), "{err}");
}

#[test]
fn rejects_a_projection_of_the_wrong_length() {
    rejects(
        &["robot", "tests/data/mob/wrong_length.json"],
        "entries[0].parts.robot.projection: expected 3 labels (one per composite state, in state order), found 2",
    );
}

#[test]
fn rejects_a_step_naming_an_unknown_state() {
    rejects(
        &["mob", "tests/data/mob/unknown_state_name.json"],
        "entries[0].steps[1][1]: unknown state \"r\"",
    );
    rejects(
        &["mob", "tests/data/mob/unknown_state_index.json"],
        "entries[0].steps[1][1]: state index 3 out of range (there are 3 states)",
    );
}

#[test]
fn rejects_a_projection_that_is_not_a_functor() {
    rejects(
        &["robot", "tests/data/mob/not_a_functor.json"],
        "composite step c → o is sent to closed → open",
    );
    rejects(
        &["robot", "tests/data/mob/unreachable_part_state.json"],
        "composite state b projects onto robot state broken, which is not reachable",
    );
}

#[test]
fn rejects_a_candidate_functor_that_is_not_a_functor() {
    rejects(
        &["robot", "tests/data/mob/candidate_not_functor.json"],
        "the projection onto the robot is not a functor: arrow a → b is sent to y → x",
    );
}

#[test]
fn refuses_the_block_model_at_scale_6_with_its_exact_size() {
    let needle =
        "has 300540195 arrangements and 4653525600 moves, above the limit of 1000000 states";
    rejects(&["mob", "tests/data/mob/s6_too_large.json"], needle);
    rejects(
        &["mob", "--block", "1024,6"],
        "catcheck count --n 1024 --scale 6",
    );
    rejects(
        &[
            "equivalence",
            "tests/data/mob/s6_too_large.json",
            "tests/data/mob/s6_too_large.json",
        ],
        needle,
    );
    rejects(
        &["mob", "--block", "1024,0"],
        "has 284854572418…987875 (615 digits, about 2.85e614) arrangements",
    );
}

#[test]
fn max_states_raises_and_lowers_the_limit() {
    rejects(
        &["mob", "theories/gripper_s7.json", "--max-states", "6000"],
        "has 6435 arrangements and 48048 moves, above the limit of 6000 states",
    );
    let (code, out, _) = run(&["mob", "--block", "64,3,6", "--max-states", "2000"]);
    assert_eq!(code, 0);
    assert!(out.contains("objects: 1716"), "{out}");
    rejects(
        &["mob", "tests/data/mob/too_many_states.json"],
        "entries[0].n_states: 5000000 states, above the limit of 1000000 (raise it with --max-states)",
    );
}

#[test]
fn rejects_bad_block_model_parameters() {
    rejects(
        &["mob", "tests/data/mob/bad_n.json"],
        "entries[0].n: n must be a power of two between 1 and 2^40, found 1000",
    );
    rejects(
        &["mob", "tests/data/mob/bad_scale.json"],
        "entries[0].scale: scale must be between 0 and log2(n) = 10 for n = 1024, found 11",
    );
    rejects(
        &["mob", "tests/data/mob/bad_initial.json"],
        "entries[0].initial: the initial counts sum to 3, but there are 4 blocks",
    );
    rejects(
        &["mob", "tests/data/mob/coarse_mismatch.json"],
        "entries[2]: coarse-graining goes from scale S to S + 1, found scales 3 and 5",
    );
    rejects(
        &["mob", "--block", "12,1"],
        "--block: n must be a power of two",
    );
    rejects(
        &["mob", "--block", "1024"],
        "--block: expected N,SCALE or N,SCALE,BLOCKS",
    );
    rejects(
        &["mob", "--block", "1024,x"],
        "--block: SCALE must be a non-negative integer",
    );
}

#[test]
fn robot_needs_a_robot_part_and_a_composite() {
    rejects(
        &["robot", "tests/data/mob/unknown_state_name.json"],
        "unknown state \"r\"",
    );
    rejects(
        &["robot", "tests/data/mob/too_few.json"],
        "needs a composite entry",
    );
}

#[test]
fn gripper_s7_composite_is_effectively_soft_with_two_critical_states() {
    let (code, out, err) = run(&["robot", "theories/gripper_s7_composite.json", "--json"]);
    assert_eq!(code, 0, "{err}");
    let j = last_json(&out);
    assert_eq!(holds(&j, 10), false);
    assert_eq!(holds(&j, 11), true);
    assert_eq!(def(&j, 11)["projection_is_equivalence"], true);
    assert_eq!(def(&j, 12)["critical"], 2);
    assert_eq!(holds(&j, 13), true);
    assert_eq!(holds(&j, 14), true);
    let (_, out2, _) = run(&["robot", "theories/gripper_s7.json", "--json"]);
    // The same sections as coarse-graining alone: the jammed states are forced.
    assert_eq!(
        def(&j, 9)["sections"],
        def(&last_json(&out2), 9)["sections"]
    );
}

#[test]
fn every_scene_has_a_description() {
    for f in [
        "gripper_s7",
        "gripper_s7_composite",
        "rigid_gripper",
        "jamming_gripper",
        "too_soft_gripper",
        "clumsy_gripper",
    ] {
        let text =
            std::fs::read_to_string(format!("{}/theories/{f}.json", env!("CARGO_MANIFEST_DIR")))
                .unwrap();
        let v: serde_json::Value = serde_json::from_str(&text).unwrap();
        assert!(
            v["description"].as_str().is_some_and(|d| d.len() > 100),
            "{f}"
        );
    }
}

#[test]
fn reads_the_gripper_simulators_shape_and_tells_same_size_from_isomorphic() {
    // State 3 (oscillating with 4) has an up-set of 2 states, like the target's from "free"
    // (free → held), but a 2-cycle is not a 2-chain: not critical. States 1 and 2 are.
    let (code, out, err) = run(&["robot", "tests/data/mob/gripper_shape.json", "--json"]);
    assert_eq!(code, 0, "{err}");
    let j = last_json(&out);
    assert_eq!(holds(&j, 10), true);
    assert_eq!(def(&j, 10)["projection_is_isomorphism"], true);
    assert_eq!(def(&j, 12)["critical"], 2);
    assert_eq!(def(&j, 12)["examples"], serde_json::json!(["1", "2"]));
    assert_eq!(holds(&j, 13), false);
    assert_eq!(def(&j, 13)["examples"], serde_json::json!(["3", "4"]));
    assert_eq!(holds(&j, 14), true);
}

#[test]
fn clumsy_gripper_has_critical_states_but_is_neither_effective_nor_soft() {
    let (code, out, err) = run(&["robot", "theories/clumsy_gripper.json", "--json"]);
    assert_eq!(code, 1, "{err}");
    let j = last_json(&out);
    assert_eq!(def(&j, 9)["sections"], "10");
    assert_eq!(holds(&j, 10), false);
    assert_eq!(holds(&j, 11), false);
    assert_eq!(def(&j, 11)["projection_is_equivalence"], false);
    assert_eq!(def(&j, 12)["critical"], 2);
    assert_eq!(holds(&j, 13), false);
    assert_eq!(def(&j, 13)["not_reaching"], 9);
    assert_eq!(holds(&j, 14), false);
}

#[test]
fn a_search_out_of_budget_is_undecided_exit_3() {
    // P_robot (constant) is a functor but neither an isomorphism nor an equivalence, so hard and
    // soft need the search (three interchangeable states: it cannot be decided without nodes).
    let (code, out, err) = run(&["robot", "tests/data/mob/needs_search.json", "--json"]);
    assert_eq!(code, 0, "{err}");
    let j = last_json(&out);
    assert_eq!(holds(&j, 11), true);
    assert_eq!(def(&j, 11)["projection_is_equivalence"], false);
    assert_eq!(holds(&j, 10), true);
    let (code, out, err) = run(&[
        "robot",
        "tests/data/mob/needs_search.json",
        "--json",
        "--max-nodes",
        "0",
    ]);
    assert_eq!(code, 3, "{err}");
    assert_eq!(holds(&last_json(&out), 11), serde_json::Value::Null);
    // A critical state that needs the search is undecided too, and so is Def. 13. States 0 and
    // 1 are critical (a 2-cycle, like the target's u ⇄ v) though P_target is constant on them.
    let f = "tests/data/mob/critical_needs_search.json";
    let (code, out, _) = run(&["robot", f, "--json"]);
    assert_eq!(code, 0);
    let j = last_json(&out);
    assert_eq!(def(&j, 12)["critical"], 4);
    assert_eq!(def(&j, 12)["through_projection"], 2);
    assert_eq!(holds(&j, 13), true);
    // State 0's Mob (a bottom below three states) is isomorphic to the target's from p, but not
    // through P_target: that needs the search, so with no budget it is undecided.
    let f = "tests/data/mob/critical_undecided.json";
    let (code, out, _) = run(&["robot", f, "--json"]);
    assert_eq!(code, 0);
    assert_eq!(def(&last_json(&out), 12)["critical"], 8);
    let (code, out, _) = run(&["robot", f, "--json", "--max-nodes", "0"]);
    assert_eq!(code, 0);
    let j = last_json(&out);
    assert_eq!(def(&j, 12)["critical"], 7);
    assert_eq!(def(&j, 12)["undecided"], 1);
}

#[test]
fn critical_through_projection_is_the_stricter_reading() {
    let f = "tests/data/mob/critical_needs_search.json";
    let (code, out, _) = run(&["robot", f, "--json", "--critical", "through-projection"]);
    assert_eq!(code, 0);
    let j = last_json(&out);
    assert_eq!(def(&j, 12)["critical"], 2);
    assert_eq!(def(&j, 12)["examples"], serde_json::json!(["2", "3"]));
    // States 0 and 1 reach no state critical in this reading.
    assert_eq!(holds(&j, 13), false);
    assert_eq!(def(&j, 13)["examples"], serde_json::json!(["0", "1"]));
}

#[test]
fn check_problems_name_the_bad_projection() {
    let t = catcheck::mob::read::load_file_within(
        std::path::Path::new(concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/tests/data/mob/not_a_functor.json"
        )),
        &catcheck::budget::Budget::unlimited(),
    )
    .unwrap();
    let e = t.get("c").unwrap();
    let catcheck::theory::Body::Extension(x) = &e.body else {
        panic!("a composite is an entry of an added kind");
    };
    let p = x.problems();
    assert_eq!(p.len(), 1);
    assert_eq!(p[0].kind, "projection_not_a_functor");
    assert!(
        p[0].message
            .contains("composite step c → o is sent to closed → open"),
        "{p:?}"
    );
    assert!(x.summary().starts_with("composite: Mob with 2 objects"));
}

#[test]
fn composite_and_part_with_named_systems() {
    let (code, out, err) = run(&["robot", "tests/data/mob/named_system.json", "--json"]);
    assert_eq!(code, 1, "{err}");
    let j = last_json(&out);
    // s(up), s(down) must lie in one strongly connected component: {0, 1} or {3, 2}.
    assert_eq!(def(&j, 9)["sections"], "2");
    assert_eq!(holds(&j, 11), false);
    assert_eq!(def(&j, 12)["critical"], 0);
    let (code, out, _) = run(&["mob", "tests/data/mob/named_system.json#c", "--json"]);
    assert_eq!(code, 0);
    assert_eq!(last_json(&out)["entries"][0]["arrows"], "12");
    rejects(
        &["robot", "tests/data/mob/system_and_inline.json"],
        "entries[1]: give the composite's dynamics inline or as \"system\", not both (found \"system\" and \"steps\")",
    );
}

#[test]
fn graphviz_reads_the_drawings() {
    // Hasse diagrams of thin categories, and the generators of explicit ones.
    use std::io::Write;
    let have_dot = Command::new("dot").arg("-V").output().is_ok();
    if !have_dot {
        eprintln!("skipped: Graphviz `dot` is not installed (apt-get install graphviz)");
        return;
    }
    for f in [
        "theories/clumsy_gripper.json",
        "tests/data/mob/critical_undecided.json",
        "theories/group_z3.json",
        "theories/free_square.json#commuting_square",
    ] {
        let (code, dot, _) = run(&["mob", f, "--dot", "-"]);
        assert_eq!(code, 0);
        let mut child = Command::new("dot")
            .arg("-Tsvg")
            .stdin(std::process::Stdio::piped())
            .stdout(std::process::Stdio::piped())
            .stderr(std::process::Stdio::piped())
            .spawn()
            .unwrap();
        child
            .stdin
            .take()
            .unwrap()
            .write_all(dot.as_bytes())
            .unwrap();
        let out = child.wait_with_output().unwrap();
        assert!(
            out.status.success(),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
        assert!(String::from_utf8_lossy(&out.stdout).contains("<svg"));
    }
}

#[test]
fn reads_a_file_written_by_catcheck_gripper_mob() {
    // Written by `catcheck gripper mob --n 16 --smin 2 --out FILE` (branch gripper, 8ecd472).
    let (code, out, err) = run(&["robot", "tests/data/mob/gripper_n16_a_smin2.json", "--json"]);
    assert_eq!(code, 0, "{err}");
    let j = last_json(&out);
    assert_eq!(def(&j, 10)["projection_is_isomorphism"], true);
    assert_eq!(def(&j, 12)["critical"], 3);
    assert_eq!(holds(&j, 13), true);
    assert_eq!(holds(&j, 14), true);
}

#[test]
fn the_state_limit_travels_with_each_call() {
    // The same file read twice in one process, with two limits, gives both answers (and a
    // third read with the first limit gives the first answer again): no limit is global.
    use catcheck::budget::Budget;
    use catcheck::mob::read::load_file_within;
    let f = std::path::Path::new(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/theories/gripper_s7.json"
    ));
    let low = Budget::unlimited().with_max_states(Some(6000));
    let high = Budget::unlimited().with_max_states(Some(7000));
    let refused = |b: &Budget| load_file_within(f, b).map(|_| ()).unwrap_err().to_string();
    assert!(
        refused(&low)
            .contains("has 6435 arrangements and 48048 moves, above the limit of 6000 states"),
        "{}",
        refused(&low)
    );
    let t = load_file_within(f, &high).expect("6435 states are within 7000");
    assert!(t.category_names().len() >= 2);
    assert!(refused(&low).contains("above the limit of 6000 states"));
    // Two threads at once, each with its own limit.
    let (a, b) = std::thread::scope(|s| {
        let a = s.spawn(|| load_file_within(f, &low).is_err());
        let b = s.spawn(|| load_file_within(f, &high).is_ok());
        (a.join().unwrap(), b.join().unwrap())
    });
    assert!(a && b);
}

/// The best section by brute force: for each robot state `ρ`, the set of composite states
/// `{x : P_robot x ≤ ρ}` (right) or `{x : ρ ≤ P_robot x}` (left) and its greatest (least)
/// element, looked for among all pairs. `None` when some set has none; otherwise the images and
/// whether `P_robot(G ρ) ≅ ρ` for every `ρ`.
fn brute_adjoint(
    c: &catcheck::core::Preorder,
    r: &catcheck::core::Preorder,
    pr: &catcheck::core::thin_functor::MonotoneMap,
    right: bool,
) -> Option<(Vec<catcheck::core::ObjId>, bool)> {
    let mut images = Vec::new();
    for y in r.objects() {
        let set: Vec<_> = c
            .objects()
            .filter(|&x| {
                let px = pr.objects[x.index()];
                if right {
                    r.le(px, y)
                } else {
                    r.le(y, px)
                }
            })
            .collect();
        let best = set.iter().copied().find(|&m| {
            set.iter()
                .all(|&x| if right { c.le(x, m) } else { c.le(m, x) })
        })?;
        images.push(best);
    }
    let section = r
        .objects()
        .all(|y| r.iso(pr.objects[images[y.index()].index()], y));
    Some((images, section))
}

/// `catcheck robot` reports, beside Definition 9, whether `P_robot` has a left and a right
/// adjoint and whether each is a section. On the small shipped scenes both are compared with a
/// brute force over all pairs of states (and every image printed must be the greatest (least)
/// element of its set); `gripper_s7` and its composite are equivalences (Definition 11), whose
/// adjoints exist on both sides and are quasi-inverses, so sections.
#[test]
fn robot_reports_the_adjoints_of_the_projection() {
    use catcheck::mob::{read::load_file_within, scene::pick};
    let small = [
        "theories/clumsy_gripper.json",
        "theories/jamming_gripper.json",
        "theories/rigid_gripper.json",
        "theories/too_soft_gripper.json",
    ];
    let mut seen_none = false;
    for file in small {
        let (code, out, err) = run(&["robot", file, "--json"]);
        assert!(code == 0 || code == 1, "{file}: {err}");
        let j = last_json(&out);
        let t = load_file_within(
            std::path::Path::new(file),
            &catcheck::budget::Budget::unlimited(),
        )
        .unwrap();
        let s = pick(file, None, &t).unwrap();
        for (side, right) in [("left", false), ("right", true)] {
            let got = &j["adjoints"][side];
            let want = brute_adjoint(s.c, s.r, s.pr, right);
            assert_eq!(got["exists"], want.is_some(), "{file} {side}: {got}");
            match want {
                None => {
                    seen_none = true;
                    assert!(got["section"].is_null(), "{file} {side}: {got}");
                    assert!(got["detail"].as_str().unwrap().contains("no"), "{got}");
                }
                Some((images, section)) => {
                    assert_eq!(got["section"], section, "{file} {side}: {got}");
                    let by_name = |n: &str| s.c.objects().find(|&x| s.c.object_name(x) == n);
                    let pairs = got["adjoint"].as_array().unwrap();
                    assert_eq!(pairs.len(), s.r.n_objects());
                    for (y, pair) in s.r.objects().zip(pairs) {
                        assert_eq!(pair[0], s.r.object_name(y).as_ref());
                        let x = by_name(pair[1].as_str().unwrap()).unwrap();
                        assert!(s.c.iso(x, images[y.index()]), "{file} {side}: {pair}");
                    }
                }
            }
        }
        let text = run(&["robot", file]).1;
        assert!(
            text.contains("Adj. left ") && text.contains("Adj. right "),
            "{text}"
        );
    }
    assert!(
        seen_none,
        "some small scene has no adjoint (clumsy_gripper)"
    );
    for file in [
        "theories/gripper_s7.json",
        "theories/gripper_s7_composite.json",
    ] {
        let (code, out, err) = run(&["robot", file, "--json"]);
        assert_eq!(code, 0, "{file}: {err}");
        let j = last_json(&out);
        assert_eq!(holds(&j, 11), true, "{file}");
        for side in ["left", "right"] {
            assert_eq!(j["adjoints"][side]["exists"], true, "{file} {side}");
            assert_eq!(j["adjoints"][side]["section"], true, "{file} {side}");
        }
    }
}
