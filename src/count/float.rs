//! The `f64` method: the multiplicative formula in floating point, with a proven error bound,
//! refusing where a count leaves the range of `f64`.
//!
//! `C(n, k) = Π_{i=1..k} (n - k + i) / i` with `k ≤ n - k`. Each step multiplies the running
//! product by the quotient `(n-k+i) / i ≥ 1`: the integers are exact in `f64` (`n ≤ 2^41`), the
//! quotient and the product are each rounded once, so after `r` roundings the relative error is at
//! most `(1 + u)^r - 1 ≤ r u / (1 - r u)` with `u = 2^-53`. The partial products are
//! `C(n-k+i, i)`, increasing, so no intermediate overflows before the result does: the first
//! infinite partial product is an overflow of the count itself, reported as
//! [`CountError::Overflow`] (with the count's size from the log-gamma estimate), never as `inf`.
//! Transitions multiply by `2 (M - 1)` (exact in `f64`): one more rounding.
//!
//! # Arguments
//! [`f64_counts`]`(model)`, or one count: [`f64_states`], [`f64_transitions`].
//!
//! # Returns
//! Both counts as [`Estimate`]s with their bounds, or the overflow.
//!
//! # Complexity
//! `O(min(k, 1100))` floating-point operations: `C(2i, i) > 2^i`, so the product overflows
//! within about 1,030 steps when it overflows at all.
//!
//! # Example
//! ```
//! use catcheck::count::{f64_counts, BlockModel, CountError};
//! let c = f64_counts(&BlockModel::new(1024, 3, None).unwrap()).unwrap();
//! assert!((c.states.log10() - 75.46).abs() < 0.01);
//! let e = f64_counts(&BlockModel::new(1024, 0, None).unwrap()).unwrap_err();
//! assert!(matches!(e, CountError::Overflow { what: "states", .. }));
//! ```

use super::lgamma::ln_binomial;
use super::model::{BlockModel, CountError};
use super::{ApproxCounts, Estimate};

const U: f64 = 1.0 / 9_007_199_254_740_992.0; // 2^-53

/// The bound `r u / (1 - r u)` after `r` roundings.
fn bound(r: u64) -> f64 {
    let ru = r as f64 * U;
    ru / (1.0 - ru)
}

/// `C(n, k)` in `f64` and the number of roundings done, or `None` on overflow.
pub(crate) fn binomial_f64(n: u64, k: u64) -> Option<(f64, u64)> {
    if k > n {
        return Some((0.0, 0));
    }
    let k = k.min(n - k);
    let mut r = 1.0f64;
    for i in 1..=k {
        r *= (n - k + i) as f64 / i as f64;
        if !r.is_finite() {
            return None;
        }
    }
    Some((r, 2 * k))
}

fn overflow(what: &'static str, ln: f64) -> CountError {
    CountError::Overflow {
        what,
        log10: ln / std::f64::consts::LN_10,
    }
}

/// The states of `model` by the `f64` product.
///
/// # Errors
/// [`CountError::Overflow`] when the count is above `f64::MAX`.
pub fn f64_states(model: &BlockModel) -> Result<Estimate, CountError> {
    let (a, k) = model.states_binomial();
    let (s, rs) = binomial_f64(a, k).ok_or_else(|| overflow("states", ln_binomial(a, k)))?;
    Ok(Estimate::from_value(s, bound(rs)))
}

/// The transitions of `model` by the `f64` product.
///
/// # Errors
/// [`CountError::Overflow`] when the count is above `f64::MAX`.
pub fn f64_transitions(model: &BlockModel) -> Result<Estimate, CountError> {
    let (f, a, k) = model.transitions_binomial();
    if f == 0 || k > a {
        return Ok(Estimate::zero());
    }
    let ln = || (f as f64).ln() + ln_binomial(a, k);
    let (c, rc) = binomial_f64(a, k).ok_or_else(|| overflow("transitions", ln()))?;
    let t = c * f as f64;
    if !t.is_finite() {
        return Err(overflow("transitions", ln()));
    }
    Ok(Estimate::from_value(t, bound(rc + 1)))
}

/// Both counts of `model` by the `f64` product.
///
/// # Errors
/// [`CountError::Overflow`] when a count is above `f64::MAX` (states first).
pub fn f64_counts(model: &BlockModel) -> Result<ApproxCounts, CountError> {
    Ok(ApproxCounts {
        states: f64_states(model)?,
        transitions: f64_transitions(model)?,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn small_binomials_are_exact_or_close() {
        assert_eq!(binomial_f64(15, 7).unwrap().0, 6435.0);
        assert_eq!(binomial_f64(3, 5).unwrap().0, 0.0);
        assert_eq!(binomial_f64(0, 0).unwrap().0, 1.0);
        let (v, r) = binomial_f64(1029, 514).unwrap();
        assert!(v.is_finite() && r == 1028);
        assert!(binomial_f64(1030, 515).is_none()); // C(1029, 514) is the last one below f64::MAX
    }
}
