//! The block model's parameters, checked on construction, and the errors of the counting methods.

use std::fmt;

/// The largest `N` and the largest `B` accepted (`2^40`): far beyond anything the paper
/// considers, small enough that every size is an exact `f64` and every product of two sizes fits
/// a `u128`.
pub const MAX_SIZE: u64 = 1 << 40;

/// The largest binomial top `B + M - 1` the exact method accepts (`2^27`): `C(2^27, 2^26)` has
/// about 40 million decimal digits, seconds of work and a few hundred MiB of memory.
pub const MAX_EXACT_TOP: u64 = 1 << 27;

/// A counting method.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Method {
    /// Big integers, exact.
    Exact,
    /// A floating-point product with an error bound.
    F64,
    /// A log-gamma estimate with an error bound.
    Lgamma,
}

impl Method {
    /// The name used on the command line and in machine output.
    pub fn name(self) -> &'static str {
        match self {
            Method::Exact => "exact",
            Method::F64 => "f64",
            Method::Lgamma => "lgamma",
        }
    }
}

/// Why a block model or a count was refused.
#[derive(Debug, Clone, PartialEq)]
#[non_exhaustive]
pub enum CountError {
    /// `N = 0`.
    ZeroPixels,
    /// `N` is not a power of two.
    NotPowerOfTwo {
        /// The `N` given.
        n: u64,
    },
    /// `N` above [`MAX_SIZE`].
    TooManyPixels {
        /// The `N` given.
        n: u64,
    },
    /// `S > log2 N`.
    ScaleOutOfRange {
        /// The scale given.
        scale: u32,
        /// `log2 N`.
        max: u32,
    },
    /// `B` above [`MAX_SIZE`].
    TooManyBlocks {
        /// The `B` given.
        blocks: u64,
    },
    /// The binomial top `B + M - 1` is above [`MAX_EXACT_TOP`] for the exact method.
    TooLargeForExact {
        /// `B + M - 1`.
        top: u64,
    },
    /// A count leaves the range of `f64` (only the `f64` method).
    Overflow {
        /// "states" or "transitions".
        what: &'static str,
        /// The count's `log10`, from the log-gamma estimate.
        log10: f64,
    },
}

impl fmt::Display for CountError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            CountError::ZeroPixels => write!(f, "N = 0: the number of pixels must be at least 1"),
            CountError::NotPowerOfTwo { n } => write!(f, "N = {n}: not a power of two"),
            CountError::TooManyPixels { n } => {
                write!(f, "N = {n}: too large (at most 2^40 = {MAX_SIZE})")
            }
            CountError::ScaleOutOfRange { scale, max } => {
                write!(f, "S = {scale}: out of range (0 ..= log2 N = {max})")
            }
            CountError::TooManyBlocks { blocks } => {
                write!(f, "B = {blocks}: too large (at most 2^40 = {MAX_SIZE})")
            }
            CountError::TooLargeForExact { top } => write!(
                f,
                "B + M - 1 = {top}: too large for the exact method (at most 2^27 = {MAX_EXACT_TOP}); \
                 use the f64 or lgamma method"
            ),
            CountError::Overflow { what, log10 } => write!(
                f,
                "overflow: {what} is about 10^{log10:.1}, beyond the largest f64 (about 1.8e308); \
                 use the exact or lgamma method"
            ),
        }
    }
}

impl std::error::Error for CountError {}

/// The block model at one scale: `N` pixels, scale `S`, `M = N / 2^S` areas, `B` blocks.
///
/// Construction checks every parameter, so a `BlockModel` is always countable by the
/// approximate methods; the exact method adds the limit [`MAX_EXACT_TOP`].
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct BlockModel {
    n: u64,
    scale: u32,
    areas: u64,
    blocks: u64,
}

impl BlockModel {
    /// The model for `n` pixels at `scale`, with `blocks` blocks (`None`: `B = M`, as in the
    /// paper).
    ///
    /// # Errors
    /// `n` zero, not a power of two or above [`MAX_SIZE`]; `scale > log2 n`; `blocks` above
    /// [`MAX_SIZE`].
    pub fn new(n: u64, scale: u32, blocks: Option<u64>) -> Result<Self, CountError> {
        let max = Self::max_scale(n)?;
        if scale > max {
            return Err(CountError::ScaleOutOfRange { scale, max });
        }
        let areas = n >> scale;
        let blocks = blocks.unwrap_or(areas);
        if blocks > MAX_SIZE {
            return Err(CountError::TooManyBlocks { blocks });
        }
        Ok(BlockModel {
            n,
            scale,
            areas,
            blocks,
        })
    }

    /// `log2 n`, the coarsest scale, after checking `n`.
    ///
    /// # Errors
    /// `n` zero, not a power of two or above [`MAX_SIZE`].
    pub fn max_scale(n: u64) -> Result<u32, CountError> {
        if n == 0 {
            return Err(CountError::ZeroPixels);
        }
        if !n.is_power_of_two() {
            return Err(CountError::NotPowerOfTwo { n });
        }
        if n > MAX_SIZE {
            return Err(CountError::TooManyPixels { n });
        }
        Ok(n.trailing_zeros())
    }

    /// `N`, the number of pixels.
    pub fn n(&self) -> u64 {
        self.n
    }

    /// `S`, the scale.
    pub fn scale(&self) -> u32 {
        self.scale
    }

    /// `M = N / 2^S`, the number of areas.
    pub fn areas(&self) -> u64 {
        self.areas
    }

    /// `B`, the number of blocks.
    pub fn blocks(&self) -> u64 {
        self.blocks
    }

    /// `(a, k)` with `states = C(a, k)`: `(B + M - 1, M - 1)`.
    pub fn states_binomial(&self) -> (u64, u64) {
        (self.blocks + self.areas - 1, self.areas - 1)
    }

    /// `(f, a, k)` with `transitions = f · C(a, k)`: `(2 (M - 1), B + M - 2, M - 1)`
    /// (for `M = 1`, `f = 0`).
    pub fn transitions_binomial(&self) -> (u64, u64, u64) {
        (
            2 * (self.areas - 1),
            (self.blocks + self.areas).saturating_sub(2),
            self.areas - 1,
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rejects_bad_parameters() {
        assert_eq!(BlockModel::new(0, 0, None), Err(CountError::ZeroPixels));
        assert_eq!(
            BlockModel::new(1000, 0, None),
            Err(CountError::NotPowerOfTwo { n: 1000 })
        );
        assert_eq!(
            BlockModel::new(1 << 41, 0, None),
            Err(CountError::TooManyPixels { n: 1 << 41 })
        );
        assert_eq!(
            BlockModel::new(1024, 11, None),
            Err(CountError::ScaleOutOfRange { scale: 11, max: 10 })
        );
        assert_eq!(
            BlockModel::new(1024, 0, Some(u64::MAX)),
            Err(CountError::TooManyBlocks { blocks: u64::MAX })
        );
    }

    #[test]
    fn sizes_at_the_edges() {
        let m = BlockModel::new(1, 0, None).unwrap();
        assert_eq!((m.areas(), m.blocks()), (1, 1));
        assert_eq!(m.states_binomial(), (1, 0));
        assert_eq!(m.transitions_binomial(), (0, 0, 0));
        let m = BlockModel::new(1 << 40, 40, Some(0)).unwrap();
        assert_eq!(m.transitions_binomial(), (0, 0, 0));
        let m = BlockModel::new(MAX_SIZE, 0, Some(MAX_SIZE)).unwrap();
        assert_eq!(m.states_binomial(), (2 * MAX_SIZE - 1, MAX_SIZE - 1));
    }
}
