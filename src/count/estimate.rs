//! An approximate count: the approximate methods' honest result.
//!
//! An [`Estimate`] is a natural logarithm (so it never overflows), the `f64` value itself when
//! the method computed one, and an upper bound on the relative error `|estimate / exact - 1|`
//! that the method proves (the `f64` product) or states from its error analysis (log-gamma), and
//! that the tests check against the exact counts. It prints only the digits its bound
//! justifies, marked approximate; it is never `inf` or `NaN`.
//!
//! # Example
//! ```
//! use catcheck::count::{f64_counts, BlockModel};
//! let c = f64_counts(&BlockModel::new(1024, 7, None).unwrap()).unwrap();
//! assert_eq!(c.states.to_scientific(), "6.4350000000000e3");
//! assert!(c.states.rel_bound() < 1e-14);
//! ```

use super::exact::ln_parts;
use malachite_nz::natural::Natural;

/// An approximate non-negative count.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Estimate {
    ln: f64,
    value: Option<f64>,
    rel_bound: f64,
}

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
        }
    }

    /// An estimate computed as a finite positive `f64`.
    pub(crate) fn from_value(value: f64, rel_bound: f64) -> Self {
        debug_assert!(value.is_finite() && value > 0.0);
        Estimate {
            ln: value.ln(),
            value: Some(value),
            rel_bound,
        }
    }

    /// An estimate given by its natural logarithm.
    pub(crate) fn from_ln(ln: f64, rel_bound: f64) -> Self {
        debug_assert!(ln.is_finite());
        Estimate {
            ln,
            value: None,
            rel_bound,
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

    /// An upper bound on `|estimate / exact - 1|`.
    pub fn rel_bound(&self) -> f64 {
        self.rel_bound
    }

    /// How many significant digits the error bound justifies: `⌊-log10 bound⌋`, from 1 to 15.
    pub fn significant_digits(&self) -> usize {
        if self.rel_bound <= 0.0 {
            return 15;
        }
        (-self.rel_bound.log10()).floor().clamp(1.0, 15.0) as usize
    }

    /// Scientific notation with [`significant_digits`](Self::significant_digits) digits:
    /// `6.43500e3`; an integer when the estimate is known to be exact (`0`, `1`).
    pub fn to_scientific(&self) -> String {
        if self.is_zero() {
            return "0".to_string();
        }
        let d = self.significant_digits();
        if let (Some(v), true) = (self.value, self.is_exact()) {
            if v.fract() == 0.0 && v < 9_007_199_254_740_992.0 {
                return format!("{v:.0}");
            }
        }
        if let Some(v) = self.value {
            return format!("{:.*e}", d - 1, v);
        }
        let l = self.log10();
        let mut e = l.floor();
        let mut mant = 10f64.powf(l - e);
        let mut s = format!("{:.*}", d - 1, mant);
        if s.starts_with("10") {
            mant /= 10.0;
            e += 1.0;
            s = format!("{:.*}", d - 1, mant);
        }
        format!("{s}e{e}")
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
        assert_eq!(
            Estimate::from_value(6435.0, 1e-6).to_scientific(),
            "6.43500e3"
        );
        assert_eq!(
            Estimate::from_ln(6435f64.ln(), 1e-6).to_scientific(),
            "6.43500e3"
        );
        // Rounding up to the next power of ten.
        assert_eq!(
            Estimate::from_ln(9.9999999f64.ln(), 1e-3).to_scientific(),
            "1.00e1"
        );
        let big = Estimate::from_ln(1000.5 * std::f64::consts::LN_10, 1e-4);
        assert_eq!(big.to_scientific(), "3.162e1000");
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
