//! The log-gamma method: `ln C(n, k) = ln Γ(n+1) - ln Γ(k+1) - ln Γ(n-k+1)`.
//!
//! `ln Γ` is Stirling's series
//! `(x - ½) ln x - x + ½ ln 2π + 1/(12x) - 1/(360x³) + 1/(1260x⁵) - 1/(1680x⁷) + 1/(1188x⁹)`,
//! truncated where its next term is below `2e-16` for `x ≥ 15`;
//! smaller `x` is first raised above 15 with `Γ(x + 1) = x Γ(x)`, and a smaller integer `x`
//! is `ln (x-1)!` of the exact factorial. (Rust's `f64::ln_gamma` is
//! not stable, and a dozen lines avoid a dependency.)
//!
//! The result never overflows: it is a logarithm. Its error grows with the size, because
//! the three terms, each about `n ln n`, cancel to `ln C(n, k) ≈ n ln 2`: each term carries a
//! few units in the last place of its own size. The stated bound on the absolute error of
//! `ln C` is `10 u (|ln Γ(n+1)| + |ln Γ(k+1)| + |ln Γ(n-k+1)|) + 1e-14` with `u = 2^-53`, and
//! the relative error of the value is at most `expm1` of that; tests check the measured error
//! against this bound at every scale.
//!
//! # Arguments
//! [`lgamma_counts`]`(model)`; [`ln_gamma`]`(x)` for `x ≥ 1`; [`ln_binomial`]`(n, k)`.
//!
//! # Returns
//! Both counts as [`Estimate`]s with their bounds.
//!
//! # Complexity
//! `O(1)`.
//!
//! # Example
//! ```
//! use catcheck::count::{lgamma_counts, BlockModel};
//! let c = lgamma_counts(&BlockModel::new(1 << 20, 0, None).unwrap());
//! assert_eq!(c.states.log10().floor(), 631_302.0); // 631,303 digits
//! ```

use super::model::BlockModel;
use super::{ApproxCounts, Estimate};

const U: f64 = 1.0 / 9_007_199_254_740_992.0; // 2^-53
/// ½ ln 2π.
const HALF_LN_2PI: f64 = 0.918_938_533_204_672_8;

/// `ln Γ(x)` for `x ≥ 1`.
pub fn ln_gamma(x: f64) -> f64 {
    debug_assert!(x >= 1.0);
    if x < 15.0 && x.fract() == 0.0 {
        // (x-1)! ≤ 14! < 2^53 is exact: one rounding, in the logarithm.
        let mut f = 1.0f64;
        let mut i = 2.0;
        while i < x {
            f *= i;
            i += 1.0;
        }
        return f.ln();
    }
    let mut shift = 1.0f64;
    let mut y = x;
    while y < 15.0 {
        shift *= y;
        y += 1.0;
    }
    let inv = 1.0 / y;
    let inv2 = inv * inv;
    let series = inv
        * (1.0 / 12.0
            - inv2 * (1.0 / 360.0 - inv2 * (1.0 / 1260.0 - inv2 * (1.0 / 1680.0 - inv2 / 1188.0))));
    (y - 0.5) * y.ln() - y + HALF_LN_2PI + series - shift.ln()
}

/// `ln C(n, k)` and the stated bound on its absolute error; `(-inf, 0)` when `k > n`.
pub fn ln_binomial_with_bound(n: u64, k: u64) -> (f64, f64) {
    if k > n {
        return (f64::NEG_INFINITY, 0.0);
    }
    let k = k.min(n - k);
    if k == 0 {
        return (0.0, 0.0);
    }
    let l1 = ln_gamma(n as f64 + 1.0);
    let l2 = ln_gamma(k as f64 + 1.0);
    let l3 = ln_gamma((n - k) as f64 + 1.0);
    (
        l1 - l2 - l3,
        10.0 * U * (l1.abs() + l2.abs() + l3.abs()) + 1e-14,
    )
}

/// `ln C(n, k)` (`-inf` when `k > n`).
pub fn ln_binomial(n: u64, k: u64) -> f64 {
    ln_binomial_with_bound(n, k).0
}

/// Both counts of `model` by log-gamma.
pub fn lgamma_counts(model: &BlockModel) -> ApproxCounts {
    let (a, k) = model.states_binomial();
    let (ls, bs) = ln_binomial_with_bound(a, k);
    let states = if ls == 0.0 && bs == 0.0 {
        Estimate::from_value(1.0, 0.0) // C(a, 0) = 1, exactly
    } else {
        Estimate::from_ln(ls, bs.exp_m1())
    };
    let (f, a2, k2) = model.transitions_binomial();
    let transitions = if f == 0 || k2 > a2 {
        Estimate::zero()
    } else {
        let (lc, bc) = ln_binomial_with_bound(a2, k2);
        let lf = (f as f64).ln();
        let lt = lf + lc;
        Estimate::from_ln(lt, (bc + 2.0 * U * (lf + lt.abs())).exp_m1())
    };
    ApproxCounts {
        states,
        transitions,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ln_gamma_of_integers_is_ln_factorial() {
        let mut ln_fact = 0.0f64; // ln((m-1)!) summed in the obvious way
        for m in 1..200u32 {
            if m > 1 {
                ln_fact += ((m - 1) as f64).ln();
            }
            let got = ln_gamma(m as f64);
            assert!(
                (got - ln_fact).abs() <= 1e-13 * ln_fact.max(1.0),
                "Γ({m}): {got} vs {ln_fact}"
            );
        }
    }

    #[test]
    fn ln_gamma_known_values() {
        assert!(ln_gamma(1.0).abs() < 1e-15);
        assert!(ln_gamma(2.0).abs() < 1e-15);
        assert!((ln_gamma(11.0) - 3_628_800f64.ln()).abs() < 1e-14);
        // ln Γ(1e6 + 1) = ln(10^6!) = 12815518.3846582...
        assert!((ln_gamma(1e6 + 1.0) - 12_815_518.384_658_17).abs() < 1e-7);
    }
}
