//! Arbitrary bytes as the parameters of `catcheck count` (N, S, B): the library must refuse or
//! count, never panic, never give a non-finite estimate, and the exact method must agree with
//! the plain closed forms wherever it is cheap.
#![no_main]
use catcheck::count::{closed, exact_counts, f64_counts, lgamma_counts, BlockModel, CountError};
use libfuzzer_sys::fuzz_target;

fn word(data: &[u8], at: usize) -> u64 {
    let mut b = [0u8; 8];
    for (i, x) in b.iter_mut().enumerate() {
        *x = data.get(at + i).copied().unwrap_or(0);
    }
    u64::from_le_bytes(b)
}

fuzz_target!(|data: &[u8]| {
    let flags = data.first().copied().unwrap_or(0);
    // Half the time a power of two, so that most inputs reach the counting code.
    let n = if flags & 1 == 0 { 1u64 << (word(data, 1) % 64) } else { word(data, 1) };
    let scale = if flags & 2 == 0 { (word(data, 9) % 48) as u32 } else { word(data, 9) as u32 };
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
        assert_eq!(c.transitions, closed::transitions(model.areas(), model.blocks()));
    }
});
