//! Target profiles: TARGET A and B of equation (15), or a profile read from a file.
//!
//! Pixels are indexed `x = 0..N` (the paper's `1..=N` shifted by one; the shift is a phase of one
//! pixel and changes no statistic the paper reports). The sines are evaluated so that mirror
//! images are bit-identical: the phase `x·k mod N` is reduced with integer arithmetic to the first
//! quadrant before `sin` is called, so that areas that are equal by symmetry have equal target
//! sums and ties among them are exact (and then broken at random, as the model says), not decided
//! by rounding.

use super::error::GripperError;

/// Which target profile.
#[derive(Debug, Clone, PartialEq)]
pub enum TargetKind {
    /// TARGET A: `sin(2πx/N · w)` (the paper: `w = 8`).
    A,
    /// TARGET B: `0.8·(sin(2πx/N · w/2) + sin(2πx/N · w))` (the paper: `w = 8`).
    B,
    /// A profile given pixel by pixel (in the same real units as A and B).
    Profile(Vec<f64>),
}

/// `sin(2π·k/n)` for integers, with `k` reduced exactly so that symmetric phases give
/// bit-identical values.
pub(crate) fn sin_turn(k: i64, n: i64) -> f64 {
    let mut k = k.rem_euclid(n);
    let mut sign = 1.0;
    // Work on 4k/n to stay exact in integers: quadrant boundaries at n/4, n/2, 3n/4.
    if 2 * k >= n {
        k -= n / 2; // n is even for every caller (twice a power of two, or one)
        sign = -1.0;
    }
    // now 0 <= k < n/2: sin is symmetric about n/4
    if 4 * k > n {
        k = n / 2 - k;
    }
    sign * (2.0 * std::f64::consts::PI * k as f64 / n as f64).sin()
}

impl TargetKind {
    /// The profile over `n` pixels with `waves` periods of the fast sine.
    pub fn profile(&self, n: usize, waves: u32) -> Vec<f64> {
        let nn = n as i64;
        let w = waves as i64;
        match self {
            TargetKind::A => (0..nn).map(|x| sin_turn(x * w, nn)).collect(),
            TargetKind::B => (0..nn)
                .map(|x| 0.8 * (sin_turn(x * w, 2 * nn) + sin_turn(x * w, nn)))
                .collect(),
            TargetKind::Profile(v) => v.clone(),
        }
    }

    /// A short name for output (`A`, `B`, `file`).
    pub fn name(&self) -> &'static str {
        match self {
            TargetKind::A => "A",
            TargetKind::B => "B",
            TargetKind::Profile(_) => "file",
        }
    }
}

/// Parses a target file: `n` finite numbers separated by whitespace or commas, `#` comments.
pub fn parse_profile(text: &str, path: &str, n: usize) -> Result<Vec<f64>, GripperError> {
    // Each height takes at least one character and a separator: room for more than that is
    // never needed, however large `n` is (the count is checked after the text is read).
    let mut v = Vec::with_capacity(n.min(text.len() / 2 + 1));
    for (li, line) in text.lines().enumerate() {
        let line = line.split('#').next().unwrap_or("");
        for (fi, tok) in line
            .split(|c: char| c.is_whitespace() || c == ',')
            .filter(|t| !t.is_empty())
            .enumerate()
        {
            let x: f64 = tok.parse().map_err(|_| GripperError::BadTarget {
                path: path.to_string(),
                location: Some((li + 1, fi + 1)),
                why: format!("expected a number, found `{}`", truncate(tok)),
            })?;
            if !x.is_finite() {
                return Err(GripperError::BadTarget {
                    path: path.to_string(),
                    location: Some((li + 1, fi + 1)),
                    why: format!("expected a finite number, found `{}`", truncate(tok)),
                });
            }
            v.push(x);
        }
    }
    if v.len() != n {
        return Err(GripperError::BadTarget {
            path: path.to_string(),
            location: None,
            why: format!(
                "expected {n} heights (one per pixel, --n {n}), found {}",
                v.len()
            ),
        });
    }
    Ok(v)
}

fn truncate(s: &str) -> String {
    if s.chars().count() > 20 {
        let t: String = s.chars().take(20).collect();
        format!("{t}...")
    } else {
        s.to_string()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sin_turn_is_symmetric_and_right() {
        let n = 1024;
        for k in 0..n {
            let want = (2.0 * std::f64::consts::PI * k as f64 / n as f64).sin();
            assert!((sin_turn(k, n) - want).abs() < 1e-12, "k = {k}");
            assert_eq!(sin_turn(k, n), sin_turn(n / 2 - k, n));
            assert_eq!(sin_turn(k, n), -sin_turn(k + n / 2, n));
        }
    }

    #[test]
    fn parse_rejects_non_numbers_and_wrong_length() {
        assert_eq!(
            parse_profile("1 2,3\n4", "t", 4).unwrap(),
            vec![1., 2., 3., 4.]
        );
        let e = parse_profile("1 2\n3 x", "t", 4).unwrap_err();
        assert!(e.to_string().contains("line 2, value 2"), "{e}");
        let e = parse_profile("1 2 3", "t", 4).unwrap_err();
        assert!(e.to_string().contains("expected 4 heights"), "{e}");
        assert!(parse_profile("1 2 3 inf", "t", 4).is_err());
    }
}
