//! Limits are values: a stop flag or a deadline in one call's [`Budget`]
//! stops that call's reading and search, and no other call on the same thread sees it (the
//! thread-local limits this replaced did not keep them apart).

use catcheck::budget::Budget;
use catcheck::search::functors::{search, Constraints};
use catcheck::search::Completion;
use catcheck::theory::{ErrorKind, Kinds};
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::{Arc, Mutex};
use std::time::Duration;

/// A theory file of one discrete category of `n` objects.
fn discrete(n: usize) -> String {
    let objects: Vec<String> = (0..n).map(|i| format!("\"x{i}\"")).collect();
    format!(
        r#"{{"entries": [{{"kind": "category", "name": "D", "objects": [{}], "arrows": []}}]}}"#,
        objects.join(",")
    )
}

#[test]
fn a_stop_flag_in_the_value_stops_a_read_and_a_search() {
    let text = discrete(50_000);
    let kinds = Kinds::basic();
    let flag = Arc::new(AtomicBool::new(true));
    let stopped = Budget::unlimited().with_stop(flag.clone());
    let e = catcheck::theory::parse_str_within(&text, "d.json", &kinds, &stopped).unwrap_err();
    assert_eq!(e.kind, ErrorKind::OutOfTime, "{e}");
    // The same text on the same thread with another budget reads.
    let t =
        catcheck::theory::parse_str_within(&text, "d.json", &kinds, &Budget::unlimited()).unwrap();
    assert_eq!(t.entries.len(), 1);
    // A search: Z3 → Z3 has 3 functors; with the flag set it stops at its first clock read.
    let z3 = catcheck::construct::cyclic_group(3).unwrap();
    let all = search(
        &z3,
        &z3,
        &Constraints::default(),
        &Budget::unlimited(),
        |_| true,
    )
    .unwrap();
    assert_eq!(all.completion, Completion::Complete);
    let big = catcheck::construct::cyclic_group(64).unwrap();
    let s = search(&big, &big, &Constraints::default(), &stopped, |_| true).unwrap();
    assert_eq!(s.completion, Completion::OutOfBudget, "{s:?}");
    flag.store(false, Ordering::Relaxed);
    let s = search(&z3, &z3, &Constraints::default(), &stopped, |_| true).unwrap();
    assert_eq!(
        s.completion,
        Completion::Complete,
        "the flag cleared: {s:?}"
    );
}

#[test]
fn two_reads_on_one_thread_keep_their_own_deadlines_and_observers() {
    let text = discrete(20_000);
    let kinds = Kinds::basic();
    let heard = Arc::new(Mutex::new(0usize));
    let h = heard.clone();
    let past = Budget::new(None, Some(Duration::ZERO))
        .with_read_observer(Some(Arc::new(move |_| *h.lock().unwrap() += 1)));
    let late = Budget::new(None, Some(Duration::from_secs(3600)));
    let e = catcheck::theory::parse_str_within(&text, "d.json", &kinds, &past).unwrap_err();
    assert_eq!(e.kind, ErrorKind::OutOfTime, "{e}");
    assert!(
        past.name_limit(&e.message)
            .ends_with("stopped by the time limit (--timeout 0 s)"),
        "{}",
        past.name_limit(&e.message)
    );
    let heard_past = *heard.lock().unwrap();
    assert!(heard_past > 0, "the observer of the first read heard it");
    // The second read, on the same thread, has a deadline an hour away and no observer.
    assert!(catcheck::theory::parse_str_within(&text, "d.json", &kinds, &late).is_ok());
    assert_eq!(
        *heard.lock().unwrap(),
        heard_past,
        "and did not hear the second"
    );
}

#[test]
fn a_memory_limit_in_the_value_stops_a_skeleton_undecided_naming_it() {
    use catcheck::core::{AnyCategory, Category};
    use catcheck::search::skeleton::skeleton_within;
    let kinds = Kinds::basic();
    let t = catcheck::theory::parse_str_within(
        &discrete(300_000),
        "d.json",
        &kinds,
        &Budget::unlimited(),
    )
    .unwrap();
    let Some(AnyCategory::Explicit(fc)) = t.category("D") else {
        panic!("D is an explicit category")
    };
    let d = Category::new(fc).unwrap();
    // This test binary counts its heap (`main.rs`): the limit is a little above what is in use
    // now; the skeleton of 300,000 objects needs tens of megabytes more.
    let used = catcheck::memory::in_use().expect("the counting allocator is installed");
    let limit = used + (4 << 20);
    let small = Budget::unlimited().with_max_memory(Some(limit)).unwrap();
    let stopped = skeleton_within(&d, &small).unwrap_err();
    assert!(small.memory_stopped(), "{stopped}");
    assert_eq!(
        small.stopped_by(),
        format!(
            "the memory limit (--max-memory {})",
            catcheck::budget::size_words(limit)
        )
    );
    assert!(
        small
            .name_limit(&stopped.to_string())
            .contains("; stopped by the memory limit (--max-memory "),
        "{}",
        small.name_limit(&stopped.to_string())
    );
    // The same category with another budget, without a memory limit, has its skeleton.
    assert!(skeleton_within(&d, &Budget::unlimited()).is_ok_and(|r| r.is_ok()));
    assert!(!Budget::unlimited().memory_stopped());
}
