//! The model's parameters and their validation, and the model they define: the target in
//! integer sub-units and the layout of the scales.
//!
//! # Exactness
//!
//! Gripper heights are integers (counts of height units `u`). The target is real; it is
//! quantised once to sub-units `u / Q` with `Q = 2^16` ([`SUBUNITS`]), so the target error is at
//! most `u / 2^17` per pixel, far below anything the statistics resolve. From then on everything
//! is integer: the difference `H_x = Q·g_x − T_x` (in sub-units), the area sums of `H` at every
//! scale, the scaled fitting measure `D = 2·ΣH_P − ΣH_L − ΣH_R` (`= 2^(S+1)·(Q/u)·(h_P −
//! (h_L + h_R)/2)`; at an edge `2·ΣH_P − 2·ΣH_nb`) and the key `|D|·2^(S_max − S)` that compares
//! `R` across scales. Ties are therefore exact, and the incremental update and the full
//! recomputation agree bit for bit. `R_a` is kept as the integer `Σ_x |N·H_x − ΣH|`
//! (`= N²·(Q/u)·R_a`), also updated incrementally, and sums over runs are exact (`i128`), so
//! the statistics do not depend on the order in which threads finish.

use super::error::GripperError;
use super::target::TargetKind;

/// Sub-units per height unit (the target's quantisation step is `u / SUBUNITS`).
pub const SUBUNITS: i64 = 1 << 16;

/// The largest pixel count accepted (`2^16`).
pub const MAX_N: usize = 1 << 16;

/// The largest number of cycles per run accepted (the per-cycle statistics are kept in memory).
pub const MAX_CYCLES: usize = 1_000_000;

/// The default height unit, `1/64` of the sines' amplitude: found by `catcheck gripper calibrate`
/// (GUIDE.md), it reproduces the paper's crossovers 375, 888, 1398.
pub const DEFAULT_UNIT: f64 = 0.015625;

/// The parameters of one simulated configuration.
#[derive(Debug, Clone, PartialEq)]
pub struct Params {
    /// Pixels (a power of two).
    pub n: usize,
    /// The target.
    pub target: TargetKind,
    /// Periods of the fast sine of TARGET A and B over the `n` pixels (the paper: 8).
    pub waves: u32,
    /// Finest scale considered (`S_min ≥ 1`).
    pub smin: u32,
    /// Coarsest scale considered (`S_max ≤ log2 N − 1`, so that every scale has two areas).
    pub smax: u32,
    /// The height unit, in the target's units.
    pub unit: f64,
    /// Cycles per run.
    pub cycles: usize,
}

impl Params {
    /// The paper's configuration: N = 1024, target A, S = 2..7, 3000 cycles, the default unit.
    pub fn paper(target: TargetKind, smin: u32) -> Params {
        Params {
            n: 1024,
            target,
            waves: 8,
            smin,
            smax: 7,
            unit: DEFAULT_UNIT,
            cycles: 3000,
        }
    }

    /// Checks the parameters and builds the model.
    pub fn model(&self) -> Result<Model, GripperError> {
        let n = self.n;
        if !(4..=MAX_N).contains(&n) || !n.is_power_of_two() {
            return Err(GripperError::BadPixelCount {
                n,
                why: format!("the pixel count must be a power of two between 4 and {MAX_N}"),
            });
        }
        let log2n = n.trailing_zeros();
        if self.smin == 0 {
            return Err(GripperError::BadScale {
                why: "--smin 0: the finest scale is at least 1 (a move sends half of an area's \
                      2^S particles to each side, and 2^(0-1) is not a whole particle)"
                    .into(),
            });
        }
        if self.smin > self.smax {
            return Err(GripperError::BadScale {
                why: format!(
                    "--smin {} is greater than --smax {}: the finest scale must not exceed the \
                     coarsest",
                    self.smin, self.smax
                ),
            });
        }
        if self.smax >= log2n {
            return Err(GripperError::BadScale {
                why: format!(
                    "--smax {} is beyond what --n {n} allows: a scale needs at least two areas, so \
                     S <= log2 N - 1 = {}",
                    self.smax,
                    log2n - 1
                ),
            });
        }
        if !(self.unit.is_finite() && self.unit > 0.0) {
            return Err(GripperError::BadParameter {
                name: "--unit",
                why: format!(
                    "the height unit must be a positive finite number, got {}",
                    self.unit
                ),
            });
        }
        if self.cycles == 0 || self.cycles > MAX_CYCLES {
            return Err(GripperError::BadParameter {
                name: "--cycles",
                why: format!("between 1 and {MAX_CYCLES} cycles, got {}", self.cycles),
            });
        }
        if (self.waves == 0 || !self.waves.is_multiple_of(2))
            && !matches!(self.target, TargetKind::Profile(_))
        {
            return Err(GripperError::BadParameter {
                name: "--waves",
                why: format!(
                    "must be a positive even number (TARGET B has waves/2 slow periods), got {}",
                    self.waves
                ),
            });
        }
        let profile = self.target.profile(n, self.waves);
        if profile.len() != n {
            return Err(GripperError::BadTarget {
                path: "target".into(),
                location: None,
                why: format!("expected {n} heights, found {}", profile.len()),
            });
        }
        Model::new(self, &profile, SUBUNITS)
    }
}

/// A validated model: the target in sub-units and the scale layout.
#[derive(Debug, Clone)]
pub struct Model {
    /// Pixels.
    pub n: usize,
    /// Finest scale.
    pub smin: u32,
    /// Coarsest scale.
    pub smax: u32,
    /// The height unit.
    pub unit: f64,
    /// Sub-units per unit (`Q`).
    pub q: i64,
    /// Cycles per run.
    pub cycles: usize,
    /// The target in sub-units, `T_x = round(Q·target_x / u)`.
    pub target: Vec<i64>,
    /// The target as given (real units), for output.
    pub target_real: Vec<f64>,
    /// `offsets[s - smin]` is where scale `s` starts in the flat key array; the last entry is its
    /// length.
    pub offsets: Vec<usize>,
}

impl Model {
    /// Builds the model from a validated parameter set, a target profile (real units) and the
    /// sub-unit count `q` (use [`SUBUNITS`]; `1` means the target is quantised to whole units).
    pub fn new(p: &Params, profile: &[f64], q: i64) -> Result<Model, GripperError> {
        let n = p.n;
        let scale = q as f64 / p.unit;
        if !scale.is_finite() {
            return Err(GripperError::BadParameter {
                name: "--unit",
                why: format!("{:?} is too small a height unit", p.unit),
            });
        }
        let mut target = Vec::with_capacity(n);
        let limit = (1i64 << 40) as f64;
        for (x, &t) in profile.iter().enumerate() {
            let v = (t * scale).round();
            if !v.is_finite() || v.abs() > limit {
                return Err(GripperError::TooLarge {
                    why: format!(
                        "target pixel {x} is {t}, which is more than 2^40 / {q} units of {:?} \
                         (raise --unit)",
                        p.unit
                    ),
                });
            }
            target.push(v as i64);
        }
        // A unit so coarse that every height rounds to 0 leaves nothing to fit (R_a would be 0
        // from the start): refuse it, stating the range that keeps the target.
        let treal = profile.iter().fold(0.0f64, |a, t| a.max(t.abs()));
        if treal > 0.0 && target.iter().all(|&t| t == 0) {
            return Err(GripperError::BadParameter {
                name: "--unit",
                why: format!(
                    "{:?} quantises the whole target to 0 (its largest height is {treal}); the \
                     height unit must be from {:e} to {:e} (at most 2·{q}·{treal}, at least \
                     {q}·{treal} / 2^40)",
                    p.unit,
                    q as f64 * treal / limit,
                    2.0 * q as f64 * treal
                ),
            });
        }
        // Bound every integer the simulator forms: |H_x| <= Q·cycles + max|T|; keys are at most
        // 4·2^S·max|H|·2^(smax-S) = 2^(smax+2)·max|H|; the R_a integer at most 2·N²·max|H|.
        let tmax = target
            .iter()
            .map(|t| t.unsigned_abs() as u128)
            .max()
            .unwrap_or(0);
        let hmax = (q as u128) * (p.cycles as u128) + tmax;
        let key_max = hmax << (p.smax + 2);
        let ra_max = 2 * (n as u128) * (n as u128) * hmax;
        if key_max > (1u128 << 62) || ra_max > (1u128 << 62) {
            return Err(GripperError::TooLarge {
                why: format!(
                    "--cycles {} with --n {n} could overflow the exact 64-bit arithmetic \
                     (at most about 2^62 / (2·N²·2^16) cycles)",
                    p.cycles
                ),
            });
        }
        let mut offsets = vec![0usize];
        for s in p.smin..=p.smax {
            let last = *offsets.last().unwrap_or(&0);
            offsets.push(last + (n >> s));
        }
        Ok(Model {
            n,
            smin: p.smin,
            smax: p.smax,
            unit: p.unit,
            q,
            cycles: p.cycles,
            target,
            target_real: profile.to_vec(),
            offsets,
        })
    }

    /// Number of scales.
    pub fn n_scales(&self) -> usize {
        (self.smax - self.smin + 1) as usize
    }

    /// Length of the flat key array (all areas of all scales).
    pub fn n_keys(&self) -> usize {
        *self.offsets.last().unwrap_or(&0)
    }

    /// The scale and area of a flat key index.
    pub fn decode(&self, flat: usize) -> (u32, usize) {
        let mut i = 0;
        while self.offsets[i + 1] <= flat {
            i += 1;
        }
        (self.smin + i as u32, flat - self.offsets[i])
    }

    /// `R_a` in the target's units from the integer `Σ|N·H_x − ΣH|`.
    pub fn ra_real(&self, ra_int: f64) -> f64 {
        ra_int / (self.n as f64 * self.n as f64) * self.unit / self.q as f64
    }
}
