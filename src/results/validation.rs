//! The model's stance ground reaction against a trial's measured one ([`GrfValidation`]), per
//! single-support window and axis ([`GrfWindow`]).

use serde::{Deserialize, Serialize};

/// One axis of one single-support window: measured against model (N).
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct GrfWindow {
    /// "right" or "left" single support.
    pub side: String,
    /// "vertical", "fore-aft" or "mediolateral".
    pub axis: String,
    /// Phases (% of the cycle) of the window: first and last.
    pub pct: [f64; 2],
    /// Measured mean, minimum, maximum (N).
    pub measured_n: [f64; 3],
    /// Model mean, minimum, maximum (N).
    pub model_n: [f64; 3],
    /// RMS of model − measured over the window (N).
    pub rms_difference_n: f64,
    /// Correlation of the two curves over the window (shape).
    pub correlation: f64,
}

/// The validation of the model's ground reaction against a trial's.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct GrfValidation {
    /// The body weight the force plates imply (mean total vertical force, N).
    pub measured_weight_n: f64,
    /// The model's body weight M·g (N).
    pub model_weight_n: f64,
    /// Per window and axis.
    pub windows: Vec<GrfWindow>,
    /// The model's stance ground reaction at phases i/100 (N frame X, Y, Z; N).
    pub model_n: [Vec<f64>; 3],
}
