//! Gait reference: the prescribed motion of docs/MODEL.md §3 as Fourier series in the gait phase.
//!
//! The coefficients are fitted by `tools/fit_gait` from the mean curves in `data/raw/gait-data/`
//! and committed in `data/gait_reference.json` (with provenance and the fit residual per
//! signal); the library embeds that file, so nothing is read from disk at run time.

use super::fourier::{FourierSeries, Harmonics, Pva};
use super::measured_grf::MeasuredGrf;
use crate::model::error::ModelError;
use nalgebra::Vector3;
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;

/// The committed coefficient file (JSON), embedded in the library.
pub const EMBEDDED_COEFFICIENTS: &str = include_str!("../../../../data/gait_reference.json");

/// The embedded coefficients, parsed once.
pub fn embedded_coefficients() -> Result<&'static GaitCoefficients, ModelError> {
    static PARSED: std::sync::OnceLock<Result<GaitCoefficients, String>> =
        std::sync::OnceLock::new();
    PARSED
        .get_or_init(|| serde_json::from_str(EMBEDDED_COEFFICIENTS).map_err(|e| e.to_string()))
        .as_ref()
        .map_err(|e| ModelError::InvalidParameter {
            name: "gait coefficients".into(),
            value: f64::NAN,
            reason: format!("embedded file does not parse: {e}"),
        })
}

/// Default number of harmonics (8: at 0.69 Hz stride frequency about the customary 6 Hz
/// low-pass of gait kinematics; docs/MODEL.md §3).
pub const DEFAULT_HARMONICS: usize = 8;

/// Default treadmill speed (m/s).
pub const DEFAULT_BELT_SPEED_M_S: f64 = 0.6;

/// Default stride time (s): Fukuchi 2018 treadmill data interpolated to 0.6 m/s and 1.74 m.
pub const DEFAULT_STRIDE_TIME_S: f64 = 1.44;

/// Fit quality of one signal for one harmonic count, over the 101 rows of the source curve.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct Residual {
    /// Number of harmonics of the truncated series.
    pub harmonics: usize,
    /// Root-mean-square of (series − data) over the rows 0–100 (signal unit).
    pub rms: f64,
    /// Largest |series − data| over the rows 0–100 (signal unit).
    pub max: f64,
}

/// One fitted signal of the coefficient file.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct StoredSignal {
    /// Unit of the signal ("m" or "rad").
    pub unit: String,
    /// What the signal is and how it was derived from the data.
    pub description: String,
    /// The series with every stored harmonic (truncate it for fewer).
    pub series: FourierSeries,
    /// Fit residuals for a few harmonic counts.
    pub residuals: Vec<Residual>,
}

/// The coefficient file: provenance and the fitted signals by name.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct GaitCoefficients {
    /// Where the data came from, how it was processed, by which tool.
    pub provenance: Vec<String>,
    /// Fitted signals by name (see [`SIGNAL_NAMES`]; a trial fitted without symmetrisation
    /// adds the left leg's [`LEFT_LEG_SIGNAL_NAMES`]).
    pub signals: BTreeMap<String, StoredSignal>,
    /// The measured trial it was fitted from (absent for the embedded Fukuchi mean).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub source: Option<TrialSource>,
}

/// Facts of the measured trial a reference was fitted from, for the report and the summary.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct TrialSource {
    /// The kinematics file as given.
    pub file: String,
    /// Where the gait events came from (the ground-reaction file and its threshold, or the
    /// heel strikes given).
    pub events: String,
    /// The strides used: right heel strike to the next (s).
    pub strides_s: Vec<[f64; 2]>,
    /// Mean stride time of the trial (s).
    pub stride_time_s: f64,
    /// Walking speed estimated from the trial (m/s): the stance ankle's backward speed relative
    /// to the pelvis in mid-stance.
    pub speed_m_s: f64,
    /// Whether the angles, COM and legs were symmetrised (docs/MODEL.md §3) or used as measured.
    pub symmetric: bool,
    /// How the pelvis COM was used ("measured": pelvis translation + COM offset, drift
    /// removed, not rescaled).
    pub com: String,
    /// RMS of (series at `residual_harmonics` − the trial's own mean stride) per signal, in
    /// the signal's unit, over the 100 phases.
    pub residual_rms: BTreeMap<String, f64>,
    /// The harmonic count of `residual_rms`.
    pub residual_harmonics: usize,
    /// The trial's pelvis angles ψ, θ, φ (rad) over the stride at phases i/100: the mean over
    /// the strides used.
    pub angles_mean_rad: [Vec<f64>; 3],
    /// Their standard deviation over the strides (rad; 0 with one stride).
    pub angles_sd_rad: [Vec<f64>; 3],
    /// R̄, the zero posture: the rotation nearest the stride's mean of C·R_os·Cᵀ, N frame
    /// (rows), so that an exported motion has the trial's absolute posture.
    pub zero_posture: [[f64; 3]; 3],
    /// Mean position of the pelvis frame's origin over the strides, OpenSim ground (m).
    pub mean_pelvis_position_m: [f64; 3],
    /// The trial's measured ground reaction over the stride, when its force data were given
    /// (for validating the model's stance-leg ground reaction).
    #[serde(default)]
    pub measured_grf: Option<MeasuredGrf>,
}

/// Names of the signals the model needs, in the order of [`GaitReference`]'s fields.
pub const SIGNAL_NAMES: [&str; 9] = [
    "com_x_m",
    "com_y_m",
    "com_z_m",
    "psi_d_rad",
    "theta_d_rad",
    "phi_d_rad",
    "hip_flexion_rad",
    "hip_adduction_rad",
    "knee_flexion_rad",
];

/// Phases at which a reference signal's bound is checked (a series of 24 harmonics is
/// sampled 10 times per shortest period).
const BOUND_CHECK_PHASES: usize = 240;

/// Refuse a reference signal with a non-finite coefficient, a coefficient outside its range
/// (`quantity::reference_coefficient_range`) or a value beyond its bound
/// (`quantity::reference_signal_bound`), naming the signal and the coefficient.
pub fn check_signal_bounds(name: &str, ser: &FourierSeries) -> Result<(), ModelError> {
    let bound = crate::quantity::reference_signal_bound(name);
    let unit = if name.ends_with("_m") { "m" } else { "rad" };
    let coefficients = std::iter::once(("a0".to_string(), ser.a0, true))
        .chain(
            ser.a
                .iter()
                .enumerate()
                .map(|(k, &v)| (format!("a[{}]", k + 1), v, false)),
        )
        .chain(
            ser.b
                .iter()
                .enumerate()
                .map(|(k, &v)| (format!("b[{}]", k + 1), v, false)),
        );
    for (which, v, mean) in coefficients {
        let r = crate::quantity::reference_coefficient_range(bound, mean);
        if !v.is_finite() {
            return Err(ModelError::NotFinite {
                name: format!("{name}.{which}"),
                value: v,
            });
        }
        if !r.contains(v) {
            return Err(ModelError::InvalidParameter {
                name: format!("{name}.{which}"),
                value: v,
                reason: format!(
                    "a gait reference coefficient must lie in [{}, {}] {unit}",
                    r.lower, r.upper
                ),
            });
        }
    }
    for i in 0..BOUND_CHECK_PHASES {
        let phase = i as f64 / BOUND_CHECK_PHASES as f64;
        let y = ser.value(phase);
        if y.is_nan() || y.abs() > bound {
            return Err(ModelError::InvalidParameter {
                name: name.into(),
                value: y,
                reason: format!(
                    "the gait reference signal reaches this value at phase {phase:.3}; it must stay within ±{bound} {unit}"
                ),
            });
        }
    }
    Ok(())
}

/// The left leg's own signals of a trial fitted without symmetrisation (hip flexion, hip
/// adduction, knee flexion, rad, in the right stride's time base).
pub const LEFT_LEG_SIGNAL_NAMES: [&str; 3] = [
    "left_hip_flexion_rad",
    "left_hip_adduction_rad",
    "left_knee_flexion_rad",
];

/// Leg angles relative to the pelvis (rad, rad/s, rad/s²): hip flexion f, hip adduction γ,
/// knee flexion κ.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct LegAngles {
    /// Hip flexion f (rad; + moves the knee forward), referred to the model pelvis.
    pub flexion: Pva,
    /// Hip adduction γ (rad; + moves the knee towards the midline).
    pub adduction: Pva,
    /// Knee flexion κ (rad; + moves the foot backwards).
    pub knee: Pva,
}

/// Prescribed motion at one instant.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct GaitSample {
    /// Pelvis COM position relative to its cycle mean, N frame (m).
    pub r_g: Vector3<f64>,
    /// Pelvis COM velocity, N frame (m/s).
    pub v_g: Vector3<f64>,
    /// Pelvis COM acceleration, N frame (m/s²).
    pub a_g: Vector3<f64>,
    /// Desired pelvis angles (ψ, θ, φ) (rad).
    pub q_d: Vector3<f64>,
    /// Desired angular rates (rad/s).
    pub qd_d: Vector3<f64>,
    /// Desired angular accelerations (rad/s²).
    pub qdd_d: Vector3<f64>,
    /// Right leg angles.
    pub right: LegAngles,
    /// Left leg angles (the right-leg curves shifted by half a cycle).
    pub left: LegAngles,
}

/// The prescribed motion: stride time, belt speed and one Fourier series per signal.
/// Every field is public so a study (or a test) can replace any signal.
#[derive(Clone, Debug, PartialEq)]
pub struct GaitReference {
    /// Stride time T (s).
    pub stride_time_s: f64,
    /// Treadmill belt speed v (m/s); the belt surface moves towards −Y.
    pub belt_speed_m_s: f64,
    /// Pelvis COM, N frame X (right), Y (forward), Z (up) (m).
    pub com: [FourierSeries; 3],
    /// Desired pelvis angles ψ, θ, φ (rad).
    pub angles: [FourierSeries; 3],
    /// Right-leg hip flexion, hip adduction, knee flexion (rad); the left leg is the same curve
    /// half a cycle later unless `leg_left` gives its own.
    pub leg: [FourierSeries; 3],
    /// The left leg's own curves (rad, at the right stride's phase), for a measured trial used
    /// without symmetrisation.
    pub leg_left: Option<[FourierSeries; 3]>,
}

impl GaitReference {
    /// The embedded reference with `harmonics` harmonics, stride time and belt speed.
    pub fn embedded(
        harmonics: usize,
        stride_time_s: f64,
        belt_speed_m_s: f64,
    ) -> Result<Self, ModelError> {
        Self::from_coefficients(
            embedded_coefficients()?,
            harmonics,
            stride_time_s,
            belt_speed_m_s,
        )
    }

    /// Build from a coefficient set, truncating every series to `harmonics`.
    pub fn from_coefficients(
        coeffs: &GaitCoefficients,
        harmonics: usize,
        stride_time_s: f64,
        belt_speed_m_s: f64,
    ) -> Result<Self, ModelError> {
        if !(stride_time_s.is_finite() && stride_time_s > 0.0) {
            return Err(ModelError::InvalidParameter {
                name: "stride_time_s".into(),
                value: stride_time_s,
                reason: "must be a positive number of seconds".into(),
            });
        }
        if !belt_speed_m_s.is_finite() || belt_speed_m_s < 0.0 {
            return Err(ModelError::InvalidParameter {
                name: "belt_speed_m_s".into(),
                value: belt_speed_m_s,
                reason: "must be a non-negative speed in m/s".into(),
            });
        }
        for (name, sig) in &coeffs.signals {
            let ser = &sig.series;
            if ser.a.len() != ser.b.len() {
                return Err(ModelError::InvalidParameter {
                    name: name.clone(),
                    value: ser.b.len() as f64,
                    reason: format!(
                        "a series needs as many sine as cosine coefficients ({})",
                        ser.a.len()
                    ),
                });
            }
            check_signal_bounds(name, ser)?;
        }
        let max_h = coeffs
            .signals
            .values()
            .map(|s| s.series.harmonics())
            .min()
            .unwrap_or(0);
        if harmonics == 0 || harmonics > max_h {
            return Err(ModelError::InvalidParameter {
                name: "harmonics".into(),
                value: harmonics as f64,
                reason: format!("must be between 1 and {max_h} (the harmonics stored)"),
            });
        }
        let get = |name: &str| -> Result<FourierSeries, ModelError> {
            coeffs
                .signals
                .get(name)
                .map(|s| s.series.truncated(harmonics))
                .ok_or_else(|| ModelError::InvalidParameter {
                    name: name.into(),
                    value: f64::NAN,
                    reason: "signal missing from the gait coefficient file".into(),
                })
        };
        Ok(GaitReference {
            stride_time_s,
            belt_speed_m_s,
            com: [
                get(SIGNAL_NAMES[0])?,
                get(SIGNAL_NAMES[1])?,
                get(SIGNAL_NAMES[2])?,
            ],
            angles: [
                get(SIGNAL_NAMES[3])?,
                get(SIGNAL_NAMES[4])?,
                get(SIGNAL_NAMES[5])?,
            ],
            leg: [
                get(SIGNAL_NAMES[6])?,
                get(SIGNAL_NAMES[7])?,
                get(SIGNAL_NAMES[8])?,
            ],
            leg_left: if coeffs.signals.contains_key(LEFT_LEG_SIGNAL_NAMES[0]) {
                Some([
                    get(LEFT_LEG_SIGNAL_NAMES[0])?,
                    get(LEFT_LEG_SIGNAL_NAMES[1])?,
                    get(LEFT_LEG_SIGNAL_NAMES[2])?,
                ])
            } else {
                None
            },
        })
    }

    /// Largest harmonic count of any series.
    pub fn harmonics(&self) -> usize {
        self.com
            .iter()
            .chain(self.angles.iter())
            .chain(self.leg.iter())
            .chain(self.leg_left.iter().flatten())
            .map(|s| s.harmonics())
            .max()
            .unwrap_or(0)
    }

    /// The pelvis COM position alone at time `t_s` (s) (m, N frame): a quarter of the work of
    /// [`GaitReference::sample`].
    pub fn com_position(&self, t_s: f64) -> Vector3<f64> {
        let period = self.stride_time_s;
        let h = Harmonics::new(t_s / period, self.harmonics());
        Vector3::from_fn(|i, _| self.com[i].eval_with(&h, period).p)
    }

    /// The prescribed motion at time `t_s` (s).
    pub fn sample(&self, t_s: f64) -> GaitSample {
        let period = self.stride_time_s;
        let n = self.harmonics();
        let s = t_s / period;
        let h = Harmonics::new(s, n);
        let hl = Harmonics::new(s + 0.5, n);
        let v3 = |ser: &[FourierSeries; 3], h: &Harmonics| {
            let e = [
                ser[0].eval_with(h, period),
                ser[1].eval_with(h, period),
                ser[2].eval_with(h, period),
            ];
            (
                Vector3::new(e[0].p, e[1].p, e[2].p),
                Vector3::new(e[0].v, e[1].v, e[2].v),
                Vector3::new(e[0].a, e[1].a, e[2].a),
            )
        };
        let (r_g, v_g, a_g) = v3(&self.com, &h);
        let (q_d, qd_d, qdd_d) = v3(&self.angles, &h);
        let leg = |l: &[FourierSeries; 3], h: &Harmonics| LegAngles {
            flexion: l[0].eval_with(h, period),
            adduction: l[1].eval_with(h, period),
            knee: l[2].eval_with(h, period),
        };
        GaitSample {
            r_g,
            v_g,
            a_g,
            q_d,
            qd_d,
            qdd_d,
            right: leg(&self.leg, &h),
            left: match &self.leg_left {
                Some(l) => leg(l, &h),
                None => leg(&self.leg, &hl),
            },
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::quantity::CaseValue;

    #[test]
    fn the_harmonics_bound_is_what_the_embedded_file_stores() {
        let c: GaitCoefficients = serde_json::from_str(EMBEDDED_COEFFICIENTS).unwrap();
        let stored = c
            .signals
            .values()
            .map(|s| s.series.harmonics())
            .min()
            .unwrap();
        let bound = CaseValue::Harmonics.quantity().admissible.upper;
        assert_eq!(stored as f64, bound);
        assert!(GaitReference::embedded(stored, 1.44, 0.6).is_ok());
        assert!(GaitReference::embedded(stored + 1, 1.44, 0.6).is_err());
        // A malformed reference (a job file's) is refused, not a panic.
        let mut bad = c.clone();
        bad.signals.get_mut("psi_d_rad").unwrap().series.b.pop();
        let e = GaitReference::from_coefficients(&bad, 8, 1.44, 0.6).unwrap_err();
        assert!(e.to_string().contains("psi_d_rad"), "{e}");
    }
}
