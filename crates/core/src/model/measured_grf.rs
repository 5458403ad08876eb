//! The measured ground reaction of a trial over the reference stride, as plain data: part of a
//! gait reference fitted from a trial with force data (`gait::TrialSource::measured_grf`), for
//! validating the model's stance-leg ground reaction. The trial import (`trial::grf`) computes
//! it from the force-plate file; the model only carries it.

use serde::{Deserialize, Serialize};

/// The measured ground reaction over the reference stride.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MeasuredGrf {
    /// Force of the ground on the stance foot, N axes X, Y, Z (N), at phases i/100.
    pub stance_n: [Vec<f64>; 3],
    /// Whether the other foot's vertical force is below the heel-strike threshold there.
    pub single_support: Vec<bool>,
    /// Mean total vertical force over the strides (N): the subject's weight if the trial is
    /// steady walking.
    pub mean_total_vertical_n: f64,
    /// The heel-strike threshold used (N).
    pub threshold_n: f64,
}
