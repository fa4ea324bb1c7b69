//! Both counts of one block model by a chosen [`Method`], as `catcheck count` prints them: exact
//! digits, an estimate with its error bound, or (for `f64`) an overflow with the size it would
//! have had.
//!
//! What the computation is doing can be watched through an [`Observer`] (progress on a
//! terminal, timings): the library prints nothing itself.

use super::{
    binomial, f64_states, f64_transitions, lgamma_counts, log10_natural, primes::primes_up_to,
    transitions_from_states, BlockModel, CountError, Estimate, ExactCounts, Method, MAX_EXACT_TOP,
};

/// One count.
#[derive(Debug, Clone, PartialEq)]
pub enum Count {
    /// Exact decimal digits and the count's `log10`.
    Exact(String, f64),
    /// An estimate.
    Approx(Estimate),
    /// The `f64` method overflowed; the count's `log10`.
    Overflow(f64),
}

impl Count {
    /// The count's `log10` (`-inf` for zero).
    pub fn log10(&self) -> f64 {
        match self {
            Count::Exact(_, l) | Count::Overflow(l) => *l,
            Count::Approx(e) => e.log10(),
        }
    }
}

/// Watches a count being computed (every method has a default that does nothing).
pub trait Observer {
    /// A long step begins (only for large exact counts).
    fn progress(&mut self, _what: &str) {}
    /// A step ended (for timings).
    fn lap(&mut self, _what: &str) {}
    /// The long steps are over.
    fn done(&mut self) {}
    /// Whether to run the prime sieve once alone first, to time it.
    fn time_the_sieve(&self) -> bool {
        false
    }
}

/// An observer that watches nothing.
#[derive(Debug, Clone, Copy, Default)]
pub struct Quiet;

impl Observer for Quiet {}

/// The numbers of states and transitions of `model` by `method`. The `f64` method's overflow
/// is a [`Count::Overflow`], not an error; an exact count above [`MAX_EXACT_TOP`] is refused.
pub fn count_by(
    model: &BlockModel,
    method: Method,
    obs: &mut dyn Observer,
) -> Result<(Count, Count), CountError> {
    Ok(match method {
        Method::Exact => {
            let (a, k) = model.states_binomial();
            if a > MAX_EXACT_TOP {
                return Err(CountError::TooLargeForExact { top: a });
            }
            let big = a >= 1 << 16;
            if obs.time_the_sieve() {
                std::hint::black_box(primes_up_to(a));
                obs.lap("sieve alone (repeated inside the binomial)");
            }
            if big {
                obs.progress(&format!("S = {}: C({a}, {k}): product tree", model.scale()));
            }
            let states = binomial(a, k);
            obs.lap("states: sieve, exponents, product tree");
            let transitions = transitions_from_states(model, &states);
            obs.lap("transitions: exact division");
            let c = ExactCounts {
                states,
                transitions,
            };
            if big {
                obs.progress(&format!("S = {}: C({a}, {k}): to decimal", model.scale()));
            }
            let (s, t) = c.to_decimal();
            obs.lap("decimal conversion of both (two threads)");
            if big {
                obs.done();
            }
            (
                Count::Exact(s, log10_natural(&c.states)),
                Count::Exact(t, log10_natural(&c.transitions)),
            )
        }
        Method::F64 => {
            let cell = |r: Result<Estimate, CountError>| match r {
                Ok(e) => Ok(Count::Approx(e)),
                Err(CountError::Overflow { log10, .. }) => Ok(Count::Overflow(log10)),
                Err(e) => Err(e),
            };
            (cell(f64_states(model))?, cell(f64_transitions(model))?)
        }
        Method::Lgamma => {
            let c = lgamma_counts(model);
            (Count::Approx(c.states), Count::Approx(c.transitions))
        }
    })
}
