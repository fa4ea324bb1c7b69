//! An approximate count: the approximate methods' honest result.
//!
//! An [`Estimate`] is a natural logarithm (so it never overflows), the `f64` value itself when
//! the method computed one, and proven bounds on its error: the relative error
//! `|estimate / exact - 1|` ([`rel_bound`](Estimate::rel_bound)) and the absolute error of the
//! logarithm ([`ln_bound`](Estimate::ln_bound)), from the method's error analysis (the `f64`
//! product, [`float`](super::float); log-gamma, [`lgamma`](super::lgamma)), which the tests check
//! against the exact counts.
//!
//! **What is printed keeps the promise.** [`to_scientific`](Estimate::to_scientific) prints the
//! digits the bound calls for plus a guard digit or two (enough that rounding to them adds at
//! most the bound itself), and [`printed_rel_bound`](Estimate::printed_rel_bound) bounds
//! `|printed / exact - 1|` for the *printed* decimal number: the estimate's own bound plus the
//! rounding to the printed mantissa, measured in exact arithmetic (an `f64` value) or in
//! double-double arithmetic on the logarithm, and rounded up. [`bound_text`](Estimate::bound_text)
//! is that bound rounded up to two significant digits, as `catcheck count` prints it. The printed
//! value is never `inf` or `NaN`.
//!
//! # Example
//! ```
//! use catcheck::count::{f64_counts, BlockModel};
//! let c = f64_counts(&BlockModel::new(1024, 7, None).unwrap()).unwrap();
//! assert_eq!(c.states.to_scientific(), "6.435000000000000e3");
//! assert!(c.states.rel_bound() < 1e-14);
//! assert!(c.states.printed_rel_bound() < 1e-14);
//! assert_eq!(c.states.bound_text(), "1.6e-15");
//! ```

use super::exact::ln_parts;
use malachite_nz::natural::Natural;

/// An approximate non-negative count.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Estimate {
    ln: f64,
    value: Option<f64>,
    rel_bound: f64,
    ln_bound: f64,
}

const U: f64 = 1.0 / 9_007_199_254_740_992.0; // 2^-53

/// `ln 10` as a sum of two `f64`s (hi + lo), to reduce huge logarithms to a mantissa.
const LN10_HI: f64 = std::f64::consts::LN_10;
const LN10_LO: f64 = -2.170_756_223_382_249_4e-16;

/// `ln 2` as a sum of two `f64`s (hi + lo), for the error measurement of huge numbers.
const LN2_HI: f64 = std::f64::consts::LN_2;
const LN2_LO: f64 = 2.319_046_813_846_299_6e-17;

impl Estimate {
    /// The count zero, known exactly (a factor of the closed form is zero).
    pub fn zero() -> Self {
        Estimate {
            ln: f64::NEG_INFINITY,
            value: Some(0.0),
            rel_bound: 0.0,
            ln_bound: 0.0,
        }
    }

    /// An estimate computed as a finite positive `f64`, with a proven bound `rel_bound` on
    /// `|value / exact - 1|` (below 1).
    pub(crate) fn from_value(value: f64, rel_bound: f64) -> Self {
        debug_assert!(value.is_finite() && value > 0.0 && (0.0..1.0).contains(&rel_bound));
        // value ∈ exact·[1 - b, 1 + b], so |ln value - ln exact| ≤ -ln(1 - b); rounded up.
        let ln_bound = if rel_bound == 0.0 {
            0.0
        } else {
            -(-rel_bound).ln_1p() * (1.0 + 8.0 * U) + f64::MIN_POSITIVE
        };
        Estimate {
            ln: value.ln(),
            value: Some(value),
            rel_bound,
            ln_bound,
        }
    }

    /// An estimate given by its natural logarithm and a proven bound `ln_bound` on
    /// `|ln - ln exact|`.
    pub(crate) fn from_ln(ln: f64, ln_bound: f64) -> Self {
        debug_assert!(ln.is_finite() && ln_bound.is_finite() && ln_bound >= 0.0);
        // |estimate / exact - 1| ≤ e^δ - 1; expm1 within 2 ulp, rounded up.
        let rel_bound = if ln_bound == 0.0 {
            0.0
        } else {
            ln_bound.exp_m1() * (1.0 + 8.0 * U) + f64::MIN_POSITIVE
        };
        Estimate {
            ln,
            value: None,
            rel_bound,
            ln_bound,
        }
    }

    /// Whether the estimate is known to be exact (its error bound is 0).
    pub fn is_exact(&self) -> bool {
        self.rel_bound == 0.0
    }

    /// Whether the count is (exactly) zero.
    pub fn is_zero(&self) -> bool {
        self.value == Some(0.0)
    }

    /// The natural logarithm of the estimate (`-inf` for zero).
    pub fn ln(&self) -> f64 {
        self.ln
    }

    /// `log10` of the estimate (`-inf` for zero).
    pub fn log10(&self) -> f64 {
        self.ln / std::f64::consts::LN_10
    }

    /// The `f64` the method computed, if it computed one (the `f64` method).
    pub fn value(&self) -> Option<f64> {
        self.value
    }

    /// A proven upper bound on `|estimate / exact - 1|` for the estimate as computed (before
    /// printing: see [`printed_rel_bound`](Self::printed_rel_bound)).
    pub fn rel_bound(&self) -> f64 {
        self.rel_bound
    }

    /// A proven upper bound on `|ln estimate - ln exact|`.
    pub fn ln_bound(&self) -> f64 {
        self.ln_bound
    }

    /// How many significant digits [`to_scientific`](Self::to_scientific) prints: the fewest
    /// with half a unit in the last place at most the bound (`½·10^(1-d) ≤ rel_bound`, so the
    /// rounding at most doubles the error), from 1 to 17 for an `f64` value and to 15 for a
    /// logarithm (whose mantissa is known to about `1e-15` at best).
    pub fn significant_digits(&self) -> usize {
        let max = if self.value.is_some() { 17 } else { 15 };
        if self.rel_bound <= 0.0 {
            return max;
        }
        let d = (1.0 + (0.5 / self.rel_bound).log10()).ceil();
        if d.is_finite() {
            d.clamp(1.0, max as f64) as usize
        } else {
            max
        }
    }

    /// Scientific notation with [`significant_digits`](Self::significant_digits) digits:
    /// `6.435000000000000e3`; an integer when the estimate is known to be exact (`0`, `1`).
    pub fn to_scientific(&self) -> String {
        self.printed().0
    }

    /// A proven upper bound on `|printed / exact - 1|`, where `printed` is the decimal number
    /// [`to_scientific`](Self::to_scientific) prints: the estimate's own bound and the rounding
    /// to the printed digits. 0 when the estimate is exact and printed as an integer.
    pub fn printed_rel_bound(&self) -> f64 {
        self.printed().1
    }

    /// [`printed_rel_bound`](Self::printed_rel_bound) rounded *up* to two significant digits, as
    /// printed: `3.1e-8`.
    pub fn bound_text(&self) -> String {
        round_up_text(self.printed_rel_bound())
    }

    /// The printed text and its bound.
    fn printed(&self) -> (String, f64) {
        if self.is_zero() {
            return ("0".to_string(), 0.0);
        }
        if let (Some(v), true) = (self.value, self.is_exact()) {
            if v.fract() == 0.0 && v < 9_007_199_254_740_992.0 {
                return (format!("{v:.0}"), 0.0);
            }
        }
        let d = self.significant_digits();
        match self.value {
            Some(v) => self.printed_value(v, d),
            None => self.printed_ln(d),
        }
    }

    /// An `f64` value: Rust prints the exact binary value correctly rounded to `d` digits; the
    /// rounding `r = |printed - v| / v` is measured in exact integer arithmetic, and
    /// `|printed / exact - 1| ≤ (1 + r)(1 + b) - 1`.
    fn printed_value(&self, v: f64, d: usize) -> (String, f64) {
        let text = format!("{:.*e}", d - 1, v);
        let r = match decimal_parts(&text) {
            Some((m, k)) => {
                let (vm, ve) = binary_parts(v);
                // printed / v = (m · 10^k) / (vm · 2^ve), both sides made integers.
                let ten = |e: u64| {
                    use malachite_base::num::arithmetic::traits::Pow;
                    Natural::from(10u64).pow(e)
                };
                let mut a = Natural::from(m);
                let mut b = Natural::from(vm);
                if k >= 0 {
                    a *= ten(k as u64);
                } else {
                    b *= ten(k.unsigned_abs());
                }
                if ve >= 0 {
                    b <<= ve as u64;
                } else {
                    a <<= ve.unsigned_abs();
                }
                let diff = if a >= b { a - &b } else { &b - a };
                // ratio is within a few ulp of itself: a generous factor covers it.
                ratio(&diff, &b) * (1.0 + 1e-9)
            }
            None => f64::INFINITY, // unreachable: Rust's `{:e}` always parses
        };
        let b = self.rel_bound;
        let bound = (b + r + b * r) * (1.0 + 4.0 * U) + f64::MIN_POSITIVE;
        (text, bound)
    }

    /// A logarithm `c`: `c = E ln 10 + g` with `g ∈ [0, ln 10)` in double-double arithmetic, the
    /// mantissa `e^g` rounded to `d` digits `m`; then `|ln printed - ln exact| ≤ |ln m - g| +
    /// (rounding of that) + ln_bound`, and the relative error is at most `expm1` of that.
    fn printed_ln(&self, d: usize) -> (String, f64) {
        let c = self.ln;
        let mut e = (c / LN10_HI).floor();
        let mut red = reduce(c, e);
        if red.0 < 0.0 {
            e -= 1.0;
            red = reduce(c, e);
        } else if red.0 >= LN10_HI {
            e += 1.0;
            red = reduce(c, e);
        }
        let mut s = format!("{:.*}", d - 1, red.0.exp());
        if s.starts_with("10") {
            e += 1.0;
            red = reduce(c, e);
            s = format!("{:.*}", d - 1, red.0.exp());
        }
        let (g, g_slack) = red;
        let m: f64 = s.parse().unwrap_or(f64::NAN);
        let lm = m.ln();
        let diff = lm - g;
        // Parsing m (u), ln m (4u·|ln m|), the subtraction (u·|diff|), and g's own slack.
        let slack = g_slack + 2.0 * (U + 4.0 * U * lm.abs() + U * diff.abs());
        let delta = diff.abs() + slack + self.ln_bound;
        let bound = delta.exp_m1() * (1.0 + 8.0 * U) + f64::MIN_POSITIVE;
        (
            format!("{s}e{e}"),
            if bound.is_nan() { f64::INFINITY } else { bound },
        )
    }
    /// The relative error `|estimate / exact - 1|` against the exact count, measured to about
    /// `1e-16` (in exact rational arithmetic for an `f64` value; in double-double arithmetic on
    /// the logarithm otherwise). Zero against zero is 0; a non-zero estimate of zero is `inf`.
    pub fn relative_error(&self, exact: &Natural) -> f64 {
        if *exact == 0u64 {
            return if self.is_zero() { 0.0 } else { f64::INFINITY };
        }
        if self.is_zero() {
            return 1.0;
        }
        if let Some(v) = self.value {
            // v = m · 2^e exactly; compare m · 2^max(e,0) with exact · 2^max(-e,0).
            let bits = v.to_bits();
            let biased = ((bits >> 52) & 0x7ff) as i64;
            let frac = bits & ((1u64 << 52) - 1);
            let (m, e) = if biased == 0 {
                (frac, -1074)
            } else {
                (frac | 1 << 52, biased - 1075)
            };
            let a = Natural::from(m) << (e.max(0) as u64);
            let b = exact.clone() << ((-e).max(0) as u64);
            let diff = if a >= b { a - &b } else { &b - a };
            return ratio(&diff, &b);
        }
        // d = ln(estimate) - ln(exact), ln(exact) = ln t + s·ln 2 with s·ln 2 in double-double.
        let (lt, s) = ln_parts(exact);
        let s = s as f64;
        let p = s * LN2_HI;
        let p_err = s.mul_add(LN2_HI, -p);
        let d = (self.ln - p) - (p_err + s * LN2_LO + lt);
        d.exp_m1().abs()
    }
}

/// `g = c - e ln 10` in double-double arithmetic, and a bound on its rounding error.
///
/// `p = fl(e · LN10_HI)` with its exact error by `mul_add`; `c - p` is exact when `p` is within
/// a factor 2 of `c` (Sterbenz), and its rounding is counted anyway; the two remaining
/// operations round once each; `LN10_HI + LN10_LO` is within `1e-31` of `ln 10`.
fn reduce(c: f64, e: f64) -> (f64, f64) {
    let p = e * LN10_HI;
    let p_err = e.mul_add(LN10_HI, -p);
    let lo = e * LN10_LO;
    let g = (c - p) - p_err - lo;
    let slack = 2.0 * U * ((c - p).abs() + p_err.abs() + lo.abs() + g.abs()) + e.abs() * 1e-31;
    (g, slack)
}

/// `(m, k)` with `text = m · 10^k` exactly, for Rust's `{:e}` output `d.ddde±x`.
fn decimal_parts(text: &str) -> Option<(u64, i64)> {
    let (mant, exp) = text.split_once('e')?;
    let exp: i64 = exp.parse().ok()?;
    let (int, frac) = mant.split_once('.').unwrap_or((mant, ""));
    let digits: u64 = format!("{int}{frac}").parse().ok()?;
    Some((digits, exp - frac.len() as i64))
}

/// `(m, e)` with `v = m · 2^e` exactly (`v` finite, non-negative).
fn binary_parts(v: f64) -> (u64, i64) {
    let bits = v.to_bits();
    let biased = ((bits >> 52) & 0x7ff) as i64;
    let frac = bits & ((1u64 << 52) - 1);
    if biased == 0 {
        (frac, -1074)
    } else {
        (frac | 1 << 52, biased - 1075)
    }
}

/// `x` rounded up to two significant digits, as `{:.1e}` prints it (`3.1e-8`): never below `x`.
pub(crate) fn round_up_text(x: f64) -> String {
    if x == 0.0 {
        return "0".to_string();
    }
    if !x.is_finite() {
        return "inf".to_string();
    }
    let s = format!("{x:.1e}");
    let parsed: f64 = s.parse().unwrap_or(f64::INFINITY);
    if parsed > x {
        return s;
    }
    // Bump the last digit: 2.9e-8 -> 3.0e-8, 9.9e-8 -> 1.0e-7.
    let (mant, exp) = s.split_once('e').unwrap_or((&s, "0"));
    let exp: i32 = exp.parse().unwrap_or(0);
    let tenths: u32 = mant.replace('.', "").parse().unwrap_or(99) + 1;
    if tenths >= 100 {
        format!("1.0e{}", exp + 1)
    } else {
        format!("{}.{}e{exp}", tenths / 10, tenths % 10)
    }
}

/// `x / y` as an `f64` (`y > 0`).
fn ratio(x: &Natural, y: &Natural) -> f64 {
    if *x == 0u64 {
        return 0.0;
    }
    let (lx, sx) = ln_parts(x);
    let (ly, sy) = ln_parts(y);
    (lx - ly + (sx as f64 - sy as f64) * LN2_HI).exp()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn scientific_notation() {
        assert_eq!(Estimate::zero().to_scientific(), "0");
        assert_eq!(Estimate::from_value(1.0, 0.0).to_scientific(), "1");
        // 1e-6: 7 digits (½·10^-6 ≤ 1e-6).
        assert_eq!(
            Estimate::from_value(6435.0, 1e-6).to_scientific(),
            "6.435000e3"
        );
        assert_eq!(
            Estimate::from_ln(6435f64.ln(), 1e-6).to_scientific(),
            "6.435000e3"
        );
        // Rounding up to the next power of ten.
        assert_eq!(
            Estimate::from_ln(9.99999999f64.ln(), 1e-3).to_scientific(),
            "1.000e1"
        );
        let big = Estimate::from_ln(1000.5 * std::f64::consts::LN_10, 1e-4);
        assert_eq!(big.to_scientific(), "3.1623e1000");
    }

    #[test]
    fn the_printed_bound_covers_the_rounding() {
        // 1.9e17 with bound 1e-3: 4 digits, "1.922e17"; its rounding 0.0079% is added.
        let v = 192_154_133_857_304_576.0;
        let e = Estimate::from_value(v, 1e-3);
        assert_eq!(e.to_scientific(), "1.922e17");
        let r = (1.922e17 - v).abs() / v;
        let b = e.printed_rel_bound();
        assert!(b >= 1e-3 + r && b < 1e-3 + r + 1e-6, "{b}");
        let e = Estimate::from_ln(v.ln(), 1e-3);
        assert_eq!(e.to_scientific(), "1.922e17");
        assert!(
            e.printed_rel_bound() >= 1e-3 + r,
            "{}",
            e.printed_rel_bound()
        );
        // Exact integers print as such, with bound 0.
        assert_eq!(Estimate::from_value(35.0, 0.0).printed_rel_bound(), 0.0);
    }

    #[test]
    fn bounds_are_rounded_up() {
        assert_eq!(round_up_text(2.94e-8), "3.0e-8");
        assert_eq!(round_up_text(2.96e-8), "3.0e-8");
        assert_eq!(round_up_text(3.0e-8), "3.1e-8");
        assert_eq!(round_up_text(9.96e-8), "1.0e-7");
        assert_eq!(round_up_text(9.91e-8), "1.0e-7");
        assert_eq!(round_up_text(0.0), "0");
        for x in [1.234e-5, 6.7e-2, 1e-300, 2.3e-308, 0.5, 1.0] {
            let s = round_up_text(x);
            assert!(s.parse::<f64>().unwrap() > x, "{x}: {s}");
        }
    }

    #[test]
    fn relative_error_is_measured_exactly() {
        let exact = Natural::from(1u64 << 60);
        let est = Estimate::from_value((1u64 << 60) as f64 * (1.0 + 2f64.powi(-40)), 0.0);
        let err = est.relative_error(&exact);
        assert!((err / 2f64.powi(-40) - 1.0).abs() < 1e-12, "{err}");
        let est = Estimate::from_value(0.5, 0.0);
        assert!((est.relative_error(&Natural::from(1u64)) - 0.5).abs() < 1e-15);
        // A huge number, 2^200 · (1 + 1e-10), by its logarithm (ulp of ln: 2.8e-14).
        let exact = Natural::from(1u64) << 200u64;
        let est = Estimate::from_ln(200.0 * LN2_HI + 1e-10, 0.0);
        let err = est.relative_error(&exact);
        assert!((err / 1e-10 - 1.0).abs() < 1e-2, "{err}");
        assert_eq!(Estimate::zero().relative_error(&Natural::from(0u64)), 0.0);
        assert_eq!(Estimate::zero().relative_error(&Natural::from(3u64)), 1.0);
    }
}
