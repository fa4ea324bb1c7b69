//! The log-gamma method: `ln C(n, k)` from Stirling's series, in a form where nothing cancels.
//!
//! With `k ≤ m = n - k` (`C(n, k) = C(n, m)`) and `ln N! = N ln N - N + ½ ln 2πN + s(N)`,
//! `s(N) = 1/(12N) - 1/(360N³) + 1/(1260N⁵) - 1/(1680N⁷) + 1/(1188N⁹) + R(N)`:
//!
//! ```text
//! k < 15:  ln C(n, k) = Σ_{i=1..k} ln((m + i) / i)                   (k terms, each ≥ ln 2)
//! k ≥ 15:  ln C(n, k) = k ln(n/k) - m ln1p(-k/n) - ½ ln(2π k m / n) + s(n) - s(k) - s(m)
//! ```
//!
//! The first two terms of the second form are positive and make up the count (`n H(k/n)`, the
//! entropy form), the third is at most `½ ln 2πn`, the series below `0.006`. The textbook
//! `ln Γ(n+1) - ln Γ(k+1) - ln Γ(n-k+1)` instead subtracts three terms of size `n ln n` to get
//! `n ln 2`, and its rounding errors (a few units in the last place of `n ln n`) swamp small
//! counts: `C(2^40 + 1, 1)` came out 9% off with a stated bound of 6.7e-2 that was not a proof.
//!
//! # Error bound (proof)
//!
//! `u = 2^-53`. Assumed: IEEE double arithmetic rounding to nearest (each operation has relative
//! error at most `u`), and `ln`, `ln_1p` of the platform's libm within 2 ulp (glibc: under 1 ulp),
//! i.e. relative error at most `4u`. All integers here are below `2^42`, exact in `f64`.
//!
//! * `k < 15`: `(m+i)/i ≥ 2` (as `m ≥ k ≥ i`); the quotient's rounding moves the logarithm by at
//!   most `u`, the logarithm adds `4u·t` for a term `t ≥ ln 2`: at most `(1/ln 2 + 4) u t ≤ 5.5 u t`.
//!   Summing 14 terms adds `γ₁₃ Σ|t| ≤ 13.1 u Σ|t|`. Total `≤ 18.6 u Σ|t|`.
//! * `k ≥ 15` (so `m ≥ 15`, `n ≥ 30`): `k ln(n/k)`: `n/k ≥ 2`, so as above `5.5 u`, and the product
//!   `u`: `6.5 u |t|`. `m ln1p(-k/n)`: `x = -k/n`, `|x| ≤ ½`, its rounding moves `ln1p` by
//!   `u |x/(1+x)| ≤ 2u |x| ≤ 2u |ln1p x|`; with `ln1p`'s `4u` and the product: `7.1 u |t|`.
//!   `½ ln w`, `w = 2π k m / n ≥ 2π·15/2 > 47` computed with 4 roundings: `4.1u + 4u ln w ≤ 5.1 u
//!   ln w`. Each series term is below `1/180` and its Horner evaluation within `20u` of itself,
//!   at most `1.3e-17`; the truncation `|R(N)|` is below the first omitted term,
//!   `691 / (360360 N¹¹) ≤ 2.3e-16` at `N ≥ 15`. Summing six terms adds `γ₅ Σ|t| ≤ 5.1 u Σ|t|`.
//!   Total `≤ 12.2 u Σ|t| + 3·2.3e-16 + 3·1.3e-17`.
//!
//! The stated bound is `24 u Σ|t| + 3·2.3e-16 + 1e-16` (twice the proven constant, which also
//! covers the rounding of `Σ|t|` itself), where `Σ|t|` is computed from the terms; since the
//! terms hardly cancel, `Σ|t|` is within `½ ln 2πn + 0.02` of `ln C` and the bound is about
//! `24 u ln C`: relative error `≤ 3e-15` for `C(2^40 + 1, 1)`, `≤ 4.0e-3` at the very largest
//! model (`C(2^41 - 1, 2^40 - 1)`, whose logarithm `1.5e12` has an ulp of `2.4e-4` already).
//! Transitions add `ln(2(M - 1))` (within `4u` of itself) and one rounding of the sum.
//!
//! An [`Estimate`] keeps this absolute bound on the logarithm; the digits printed and their
//! bound (which covers the rounding of the printed mantissa) are [`Estimate::to_scientific`]
//! and [`Estimate::printed_rel_bound`].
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

/// Below this `k` the sum of `k` logarithms; from it on Stirling's series.
const SMALL_K: u64 = 15;
/// `2π`.
const TWO_PI: f64 = std::f64::consts::TAU;
/// The stated error per unit of `Σ|t|` (twice the proven `12.2 u`, see the module doc).
const ERR_PER_MAGNITUDE: f64 = 24.0 * U;
/// The truncation of Stirling's series at `N ≥ 15` (`691 / (360360 · 15¹¹) = 2.22e-16`).
const STIRLING_TRUNCATION: f64 = 2.3e-16;
/// The evaluation error of three series terms (each at most `1.3e-17`).
const SERIES_SLACK: f64 = 1e-16;

/// `s(N) = ln N! - (N ln N - N + ½ ln 2πN)`, Stirling's series to the `N⁻⁹` term (`N ≥ 15`).
fn stirling_series(x: f64) -> f64 {
    let inv = 1.0 / x;
    let inv2 = inv * inv;
    inv * (1.0 / 12.0
        - inv2 * (1.0 / 360.0 - inv2 * (1.0 / 1260.0 - inv2 * (1.0 / 1680.0 - inv2 / 1188.0))))
}

/// `ln C(n, k)` and a proven bound on its absolute error; `(-inf, 0)` when `k > n`.
///
/// With `k ≤ m = n - k`, every term below is non-negative but the small `½ ln(2π k m / n)`, so
/// nothing cancels (the error analysis is in the [module doc](self)):
/// `k < 15`: `Σ_{i=1..k} ln((m + i) / i)`; otherwise
/// `k ln(n/k) - m ln1p(-k/n) - ½ ln(2π k m / n) + s(n) - s(k) - s(m)`.
pub(crate) fn ln_binomial_with_bound(n: u64, k: u64) -> (f64, f64) {
    if k > n {
        return (f64::NEG_INFINITY, 0.0);
    }
    let k = k.min(n - k);
    if k == 0 {
        return (0.0, 0.0);
    }
    let m = n - k;
    let (sum, magnitude, truncation) = if k < SMALL_K {
        let mut sum = 0.0f64;
        for i in 1..=k {
            sum += ((m + i) as f64 / i as f64).ln();
        }
        (sum, sum, 0.0)
    } else {
        let (nf, kf, mf) = (n as f64, k as f64, m as f64);
        let terms = [
            kf * (nf / kf).ln(),
            -mf * (-kf / nf).ln_1p(),
            -0.5 * (TWO_PI * kf * mf / nf).ln(),
            stirling_series(nf),
            -stirling_series(kf),
            -stirling_series(mf),
        ];
        let sum = terms.iter().sum::<f64>();
        let magnitude = terms.iter().map(|t| t.abs()).sum::<f64>();
        (sum, magnitude, 3.0 * STIRLING_TRUNCATION)
    };
    (
        sum,
        ERR_PER_MAGNITUDE * magnitude + truncation + SERIES_SLACK,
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
        Estimate::from_ln(ls, bs)
    };
    let (f, a2, k2) = model.transitions_binomial();
    let transitions = if f == 0 || k2 > a2 {
        Estimate::zero()
    } else {
        let (lc, bc) = ln_binomial_with_bound(a2, k2);
        let lf = (f as f64).ln();
        let lt = lf + lc;
        // ln f within 4u of itself (f ≥ 2), one rounding of the sum; both doubled.
        Estimate::from_ln(lt, bc + 8.0 * U * lf + 2.0 * U * lt.abs())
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
