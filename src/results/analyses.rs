//! The analyses after the cases: the paper's Table 2 design through this model
//! ([`OptimizeResultLite`]), the one-at-a-time sensitivity ([`SensitivityRow`], the paper's
//! Table 3 tolerances) and the Monte Carlo over every design value ([`MonteCarlo`]).

use pelvic_core::analysis::fabrication::SpringSpec;
use pelvic_core::analysis::stability::Stability;
use pelvic_core::sim::CycleStats;
use serde::{Deserialize, Serialize};

/// A design evaluated without optimizing (the paper's Table 2 design).
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct OptimizeResultLite {
    /// One cycle from the reference start: objective, RMS and largest errors (deg).
    pub one_cycle: CycleStats,
    /// Stability over the study's stability cycles.
    pub stability: Stability,
    /// The springs to build (one per rod with a spring; SI units).
    pub springs: Vec<SpringSpec>,
    /// Fraction (0..=1) of the cycle's samples in which the stance leg cannot reach the ankle.
    pub unreachable_fraction: f64,
}

/// One sensitivity row: rod 1's parameter perturbed by ±tolerance.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct SensitivityRow {
    /// Parameter (`rod1.beta`, …).
    pub parameter: String,
    /// Tolerance (fraction of the value).
    pub tolerance: f64,
    /// RMS errors ψ, θ, φ (deg) with +tolerance.
    pub plus_rms_deg: [f64; 3],
    /// RMS errors ψ, θ, φ (deg) with −tolerance.
    pub minus_rms_deg: [f64; 3],
    /// Whether each run (+, −) diverged.
    pub diverged: [bool; 2],
}

/// Monte Carlo over all design values with the Table 3 tolerances (uniform within ± each).
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct MonteCarlo {
    /// Samples drawn.
    pub samples: usize,
    /// Samples that diverged within the cycle.
    pub diverged: usize,
    /// Percentiles (5, 50, 95) of the RMS error per angle (deg).
    pub rms_percentiles_deg: [[f64; 3]; 3],
    /// Largest RMS error per angle (deg).
    pub rms_max_deg: [f64; 3],
    /// The nominal design's RMS errors (deg).
    pub nominal_rms_deg: [f64; 3],
}
