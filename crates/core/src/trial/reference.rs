//! The gait reference of a measured trial (docs/MODEL.md §3 for a patient's own gait): every full
//! right stride inside the kinematics (right heel strike to the next) is time-normalised to
//! 100 phases and averaged; the OpenSim coordinates are mapped to the model's (`convention`);
//! the pelvis COM is the pelvis frame's origin plus the COM offset, its drift over each stride
//! removed (into the treadmill frame) and used as measured; optionally symmetrised; then each
//! signal is fitted with [`fit_signal`].

use super::convention::{
    self, model_hip, nearest_rotation, opensim_hip, opensim_pelvis, zyx_angles,
};
use super::storage::Storage;
use super::{checked_column, checked_time, TrialError};
use crate::model::gait::{GaitCoefficients, TrialSource, LEFT_LEG_SIGNAL_NAMES, SIGNAL_NAMES};
use crate::model::gait_fit::{even_half, fit_signal, mean, odd_half, SAMPLES_PER_STRIDE};
use crate::model::kinematics::{rot_z, Side};
use crate::model::subject::{Subject, REFERENCE_HEIGHT_M};
use crate::quantity::{self, CaseValue, Named};
use nalgebra::{Matrix3, Vector3};
use std::collections::BTreeMap;

/// The pelvis COM in the OpenSim pelvis frame of the generic gait2354/2392 model (m), at the
/// model's reference height (scaled with the height).
pub const PELVIS_COM_OFFSET_M: [f64; 3] = [-0.0707, 0.0, 0.0];

/// The kinematics' columns the import uses (OpenSim gait2354/2392/Rajagopal names).
pub const PELVIS_COLUMNS: [&str; 6] = [
    "pelvis_tilt",
    "pelvis_list",
    "pelvis_rotation",
    "pelvis_tx",
    "pelvis_ty",
    "pelvis_tz",
];
/// The legs' columns, right then left.
pub const LEG_COLUMNS: [[&str; 4]; 2] = [
    [
        "hip_flexion_r",
        "hip_adduction_r",
        "hip_rotation_r",
        "knee_angle_r",
    ],
    [
        "hip_flexion_l",
        "hip_adduction_l",
        "hip_rotation_l",
        "knee_angle_l",
    ],
];

/// Phases of the stance feet's mid-stance windows (fractions of the right stride) where the
/// walking speed is read: the right foot over [0.15, 0.35], the left over [0.65, 0.85].
const SPEED_WINDOWS: [(Side, usize, usize); 2] = [(Side::Right, 15, 35), (Side::Left, 65, 85)];

/// How to fit a trial.
#[derive(Clone, Debug, PartialEq)]
pub struct TrialOptions {
    /// The kinematics file's name, for the provenance.
    pub file: String,
    /// Where the events came from, for the provenance.
    pub events: String,
    /// Symmetrise (docs/MODEL.md §3) instead of using the trial's own left/right halves.
    pub symmetric: bool,
    /// Subject height (m): scales the COM offset and the leg lengths of the speed estimate.
    pub height_m: f64,
    /// Harmonics at which the residual against the trial's curves is stated.
    pub harmonics: usize,
}

/// The coordinates of one stride at phases i/100, i = 0..=100 (rad, m; row 100 = the next
/// heel strike).
struct StrideSamples {
    t0_s: f64,
    duration_s: f64,
    /// pelvis_tilt, list, rotation (rad), tx, ty, tz (m).
    pelvis: [Vec<f64>; 6],
    /// Per leg: hip flexion, adduction, rotation, knee angle (rad).
    legs: [[Vec<f64>; 4]; 2],
}

/// Linear interpolation of `v` over strictly increasing `t` at `x` (t[0] ≤ x ≤ t[last]).
fn interp(t: &[f64], v: &[f64], x: f64) -> f64 {
    let i = t.partition_point(|&ti| ti <= x).clamp(1, t.len() - 1);
    let (t0, t1) = (t[i - 1], t[i]);
    v[i - 1] + (v[i] - v[i - 1]) * (x - t0) / (t1 - t0)
}

/// The right heel strikes checked: increasing, inside [start, end]; at least two.
fn check_events(heel_strikes_s: &[f64], start_s: f64, end_s: f64) -> Result<(), TrialError> {
    for (i, &h) in heel_strikes_s.iter().enumerate() {
        if !h.is_finite() || h < start_s || h > end_s {
            return Err(TrialError::EventOutsideData {
                time_s: h,
                start_s,
                end_s,
            });
        }
        if i > 0 && h <= heel_strikes_s[i - 1] {
            return Err(TrialError::EventsNotIncreasing {
                time_s: h,
                previous_s: heel_strikes_s[i - 1],
            });
        }
    }
    if heel_strikes_s.len() < 2 {
        return Err(TrialError::NoFullStride {
            found: heel_strikes_s.len(),
            start_s,
            end_s,
        });
    }
    Ok(())
}

/// Mean and standard deviation over the strides, per phase.
fn mean_sd(per_stride: &[Vec<f64>]) -> (Vec<f64>, Vec<f64>) {
    let n = per_stride.len() as f64;
    let len = per_stride[0].len();
    let m: Vec<f64> = (0..len)
        .map(|i| per_stride.iter().map(|v| v[i]).sum::<f64>() / n)
        .collect();
    let sd = (0..len)
        .map(|i| {
            if per_stride.len() < 2 {
                0.0
            } else {
                (per_stride
                    .iter()
                    .map(|v| (v[i] - m[i]).powi(2))
                    .sum::<f64>()
                    / (n - 1.0))
                    .sqrt()
            }
        })
        .collect();
    (m, sd)
}

/// The stance ankle's position relative to the pelvis frame's origin, OpenSim ground X
/// (forward) (m), with the model's leg lengths and hip centre at `subject`'s height.
fn ankle_forward_m(subject: &Subject, side: Side, pelvis: &[f64; 3], leg: &[f64; 4]) -> f64 {
    let sh = subject.height_m / REFERENCE_HEIGHT_M;
    let hip = Vector3::new(
        PELVIS_COM_OFFSET_M[0] * sh + subject.hip_right_m[1],
        subject.hip_right_m[2],
        side.sign() * subject.hip_right_m[0],
    );
    let r_p = opensim_pelvis(pelvis[0], pelvis[1], pelvis[2]);
    let r_h = opensim_hip(side, leg[0], leg[1], leg[2]);
    let knee = hip + r_h * Vector3::new(0.0, -subject.thigh_length_m, 0.0);
    let ankle = knee + r_h * rot_z(leg[3]) * Vector3::new(0.0, -subject.shank_length_m, 0.0);
    (r_p * ankle).x
}

/// Least-squares slope of `y` over `x`.
fn slope(x: &[f64], y: &[f64]) -> f64 {
    let (mx, my) = (mean(x), mean(y));
    let num: f64 = x.iter().zip(y).map(|(a, b)| (a - mx) * (b - my)).sum();
    let den: f64 = x.iter().map(|a| (a - mx).powi(2)).sum();
    num / den
}

/// Largest |rotation| of a trial's coordinate (rad): one full turn either way. OpenSim's
/// RRA/Kinematics tools write `inDegrees=no` over values in degrees; those exceed this at once.
pub const MAX_TRIAL_ROTATION_RAD: f64 = std::f64::consts::TAU;

/// Largest |translation| of a trial's pelvis (m): 10 km.
pub const MAX_TRIAL_TRANSLATION_M: f64 = 10_000.0;

/// Largest RMS residual of a fitted angle signal against the trial's mean stride (rad): 20°
/// (a real trial's residual is below a degree at 8 harmonics; a trial in degrees read as
/// radians misses by 47–61°).
pub const MAX_FIT_RESIDUAL_RAD: f64 = 20.0 * std::f64::consts::PI / 180.0;

/// The likely cause of an implausible trial and the way out.
fn unit_hint(header_says_radians: bool) -> String {
    if header_says_radians {
        "the header says inDegrees=no, but the values look like degrees (OpenSim's RRA and \
         Kinematics tools write inDegrees=no over degrees): rerun with --in-degrees yes"
            .into()
    } else {
        "check the file's angles and its inDegrees header (--in-degrees yes|no overrides it)".into()
    }
}

/// Fit the gait reference of the kinematics `ik` with the right heel strikes
/// `heel_strikes_s` (s, every one inside the kinematics).
pub fn fit_trial(
    ik: &Storage,
    heel_strikes_s: &[f64],
    opts: &TrialOptions,
) -> Result<GaitCoefficients, TrialError> {
    const FILE: &str = "the kinematics file";
    quantity::check_admissible(Named::Case(CaseValue::Height, 0), opts.height_m)?;
    quantity::check_admissible(Named::Case(CaseValue::Harmonics, 0), opts.harmonics as f64)?;
    let deg = match ik.in_degrees {
        Some(true) => std::f64::consts::PI / 180.0,
        Some(false) => 1.0,
        None => return Err(TrialError::NoAngleUnit),
    };
    let time = checked_time(ik, FILE)?;
    let col = |name: &str, scale: f64| -> Result<Vec<f64>, TrialError> {
        Ok(checked_column(ik, name, FILE)?
            .into_iter()
            .map(|v| v * scale)
            .collect())
    };
    let hint = unit_hint(ik.in_degrees == Some(false));
    // Every measured sample bounded: rotations within ±2π rad, translations within ±10 km.
    let plausible = |name: &str, v: Vec<f64>, rotation: bool| -> Result<Vec<f64>, TrialError> {
        for (i, &x) in v.iter().enumerate() {
            let line = ik.row_lines.get(i).copied().unwrap_or(0);
            if rotation && x.abs() > MAX_TRIAL_ROTATION_RAD {
                return Err(TrialError::ImplausibleAngle {
                    file: FILE,
                    line,
                    column: name.to_string(),
                    value_rad: x,
                    value_deg: x.to_degrees(),
                    hint: hint.clone(),
                });
            }
            if !rotation && x.abs() > MAX_TRIAL_TRANSLATION_M {
                return Err(TrialError::ImplausibleTranslation {
                    file: FILE,
                    line,
                    column: name.to_string(),
                    value_m: x,
                    limit_m: MAX_TRIAL_TRANSLATION_M,
                });
            }
        }
        Ok(v)
    };
    let mut pelvis_cols = Vec::with_capacity(6);
    for (j, name) in PELVIS_COLUMNS.iter().enumerate() {
        pelvis_cols.push(plausible(
            name,
            col(name, if j < 3 { deg } else { 1.0 })?,
            j < 3,
        )?);
    }
    let mut leg_cols = Vec::with_capacity(8);
    for names in LEG_COLUMNS {
        for name in names {
            leg_cols.push(plausible(name, col(name, deg)?, true)?);
        }
    }
    let (start_s, end_s) = match (time.first(), time.last()) {
        (Some(&a), Some(&b)) if time.len() >= 2 => (a, b),
        _ => {
            return Err(TrialError::NoFullStride {
                found: 0,
                start_s: time.first().copied().unwrap_or(0.0),
                end_s: time.last().copied().unwrap_or(0.0),
            })
        }
    };
    check_events(heel_strikes_s, start_s, end_s)?;
    let n = SAMPLES_PER_STRIDE;
    let strides: Vec<StrideSamples> = heel_strikes_s
        .windows(2)
        .map(|w| {
            let d = w[1] - w[0];
            let at = |v: &Vec<f64>| -> Vec<f64> {
                (0..=n)
                    .map(|i| interp(&time, v, w[0] + d * i as f64 / n as f64))
                    .collect()
            };
            StrideSamples {
                t0_s: w[0],
                duration_s: d,
                pelvis: std::array::from_fn(|j| at(&pelvis_cols[j])),
                legs: std::array::from_fn(|s| std::array::from_fn(|j| at(&leg_cols[4 * s + j]))),
            }
        })
        .collect();
    for s in &strides {
        quantity::check_admissible(Named::Case(CaseValue::StrideTime, 0), s.duration_s)?;
    }
    let stride_time_s = mean(&strides.iter().map(|s| s.duration_s).collect::<Vec<_>>());
    let subject = Subject::from_mass_height(crate::model::subject::DEFAULT_MASS_KG, opts.height_m)?;

    // Walking speed: the stance ankle moves backwards relative to the pelvis at the speed of
    // walking (overground the ankle stands still, on a treadmill the pelvis does).
    let mut speeds = Vec::new();
    for st in &strides {
        for (side, a, b) in SPEED_WINDOWS {
            let leg = &st.legs[if side == Side::Right { 0 } else { 1 }];
            let (ts, xs): (Vec<f64>, Vec<f64>) = (a..=b)
                .map(|i| {
                    let p = [st.pelvis[0][i], st.pelvis[1][i], st.pelvis[2][i]];
                    let l = [leg[0][i], leg[1][i], leg[2][i], leg[3][i]];
                    (
                        st.t0_s + st.duration_s * i as f64 / n as f64,
                        ankle_forward_m(&subject, side, &p, &l),
                    )
                })
                .unzip();
            speeds.push(-slope(&ts, &xs));
        }
    }
    let speed_m_s = mean(&speeds);

    // The mean stride of the OpenSim coordinates (phases 0..99).
    let avg = |f: &dyn Fn(&StrideSamples) -> &Vec<f64>| -> Vec<f64> {
        (0..n)
            .map(|i| strides.iter().map(|s| f(s)[i]).sum::<f64>() / strides.len() as f64)
            .collect()
    };
    let pelvis_mean: [Vec<f64>; 3] = std::array::from_fn(|j| avg(&|s| &s.pelvis[j]));
    let m_of = |tilt: f64, list: f64, rot: f64| {
        convention::to_model_axes(&opensim_pelvis(tilt, list, rot))
    };
    let mean_m = (0..n).fold(Matrix3::zeros(), |acc, i| {
        acc + m_of(pelvis_mean[0][i], pelvis_mean[1][i], pelvis_mean[2][i])
    }) / n as f64;
    let r_bar = nearest_rotation(&mean_m);
    let q_of =
        |tilt: f64, list: f64, rot: f64| zyx_angles(&(m_of(tilt, list, rot) * r_bar.transpose()));

    // Pelvis angles per stride (for the band) and of the mean stride.
    let per_stride_q: Vec<[Vec<f64>; 3]> = strides
        .iter()
        .map(|s| {
            let q: Vec<Vector3<f64>> = (0..n)
                .map(|i| q_of(s.pelvis[0][i], s.pelvis[1][i], s.pelvis[2][i]))
                .collect();
            std::array::from_fn(|j| q.iter().map(|v| v[j]).collect())
        })
        .collect();
    let q_mean: Vec<Vector3<f64>> = (0..n)
        .map(|i| q_of(pelvis_mean[0][i], pelvis_mean[1][i], pelvis_mean[2][i]))
        .collect();
    let band: [(Vec<f64>, Vec<f64>); 3] = std::array::from_fn(|j| {
        mean_sd(
            &per_stride_q
                .iter()
                .map(|q| q[j].clone())
                .collect::<Vec<_>>(),
        )
    });

    // Pelvis COM in N: origin + R_os·offset, each stride's drift removed, mean removed.
    let sh = opts.height_m / REFERENCE_HEIGHT_M;
    let offset = Vector3::from(PELVIS_COM_OFFSET_M) * sh;
    let com_strides: Vec<[Vec<f64>; 3]> = strides
        .iter()
        .map(|s| {
            let r: Vec<Vector3<f64>> = (0..=n)
                .map(|i| {
                    let p = Vector3::new(s.pelvis[3][i], s.pelvis[4][i], s.pelvis[5][i]);
                    convention::ground_to_model()
                        * (p + opensim_pelvis(s.pelvis[0][i], s.pelvis[1][i], s.pelvis[2][i])
                            * offset)
                })
                .collect();
            let drift = r[n] - r[0];
            std::array::from_fn(|j| {
                (0..n)
                    .map(|i| r[i][j] - drift[j] * i as f64 / n as f64)
                    .collect()
            })
        })
        .collect();
    let com: [Vec<f64>; 3] = std::array::from_fn(|j| {
        let m = mean_sd(&com_strides.iter().map(|c| c[j].clone()).collect::<Vec<_>>()).0;
        let mm = mean(&m);
        m.iter().map(|v| v - mm).collect()
    });

    // Legs in the model's convention, the mean stride.
    let legs: [[Vec<f64>; 3]; 2] = std::array::from_fn(|k| {
        let side = if k == 0 { Side::Right } else { Side::Left };
        let c: [Vec<f64>; 4] = std::array::from_fn(|j| avg(&|s| &s.legs[k][j]));
        let (f, g): (Vec<f64>, Vec<f64>) = (0..n)
            .map(|i| model_hip(&r_bar, side, c[0][i], c[1][i], c[2][i]))
            .unzip();
        [f, g, c[3].iter().map(|v| -v).collect()]
    });

    // The trial's own curves (model convention), and what is fitted.
    let q_cols: [Vec<f64>; 3] = std::array::from_fn(|j| q_mean.iter().map(|v| v[j]).collect());
    let own: Vec<(&str, Vec<f64>)> = SIGNAL_NAMES
        .iter()
        .copied()
        .zip(
            com.iter()
                .chain(q_cols.iter())
                .chain(legs[0].iter())
                .cloned(),
        )
        .chain(
            LEFT_LEG_SIGNAL_NAMES
                .iter()
                .copied()
                .zip(legs[1].iter().cloned()),
        )
        .collect();
    let shift = |v: &[f64]| -> Vec<f64> { (0..n).map(|i| v[(i + n / 2) % n]).collect() };
    let mut fitted: Vec<(&str, Vec<f64>, String)> = Vec::new();
    for (k, (name, v)) in own.iter().enumerate() {
        if opts.symmetric && k >= SIGNAL_NAMES.len() {
            continue;
        }
        let (samples, how) = match (opts.symmetric, k) {
            (false, _) => (v.clone(), "as measured".to_string()),
            // ψ, θ and the mediolateral COM are odd over a half cycle; the rest even.
            (true, 0 | 3 | 4) => (odd_half(v), "odd part over a half cycle".into()),
            (true, 1 | 2 | 5) => {
                let e = even_half(v);
                let m = if k == 5 { 0.0 } else { mean(&e) };
                (
                    e.iter().map(|x| x - m).collect(),
                    "even part (T/2-periodic)".into(),
                )
            }
            (true, _) => {
                let left = shift(&own[k + 3].1);
                (
                    v.iter().zip(&left).map(|(r, l)| 0.5 * (r + l)).collect(),
                    "mean of the right leg and the left half a cycle later".into(),
                )
            }
        };
        fitted.push((name, samples, how));
    }
    let mut signals = BTreeMap::new();
    let mut residual_rms = BTreeMap::new();
    for (name, samples, how) in fitted {
        let unit = if name.starts_with("com") { "m" } else { "rad" };
        let description = format!("{name} of the trial {} (OpenSim coordinates mapped through the rotation matrices of both conventions, mean of {} stride(s)), {how}", opts.file, strides.len());
        let sig = fit_signal(unit, description, &samples, None).ok_or(TrialError::BadOption {
            name: "gait",
            reason: "the mean stride cannot be fitted".into(),
        })?;
        let own_curve = &own.iter().find(|(n2, _)| *n2 == name).expect("own curve").1;
        let tr = sig.series.truncated(opts.harmonics);
        let rms = ((0..n)
            .map(|i| (tr.value(i as f64 / n as f64) - own_curve[i]).powi(2))
            .sum::<f64>()
            / n as f64)
            .sqrt();
        if unit == "rad" && rms > MAX_FIT_RESIDUAL_RAD {
            return Err(TrialError::ImplausibleFit {
                signal: name.to_string(),
                rms_deg: rms.to_degrees(),
                limit_deg: MAX_FIT_RESIDUAL_RAD.to_degrees().round(),
                hint: hint.clone(),
            });
        }
        residual_rms.insert(name.to_string(), rms);
        signals.insert(name.to_string(), sig);
    }
    let source = TrialSource {
        file: opts.file.clone(),
        events: opts.events.clone(),
        strides_s: strides.iter().map(|s| [s.t0_s, s.t0_s + s.duration_s]).collect(),
        stride_time_s,
        speed_m_s,
        symmetric: opts.symmetric,
        com: "measured: the pelvis frame's origin + the gait2392 COM offset (-0.0707, 0, 0) m scaled with height, each stride's drift removed, mean removed, not rescaled".into(),
        residual_rms,
        residual_harmonics: opts.harmonics,
        angles_mean_rad: std::array::from_fn(|j| band[j].0.clone()),
        angles_sd_rad: std::array::from_fn(|j| band[j].1.clone()),
        zero_posture: std::array::from_fn(|i| std::array::from_fn(|j| r_bar[(i, j)])),
        measured_grf: None,
        mean_pelvis_position_m: std::array::from_fn(|j| {
            mean(&strides.iter().map(|s| mean(&s.pelvis[3 + j][..n])).collect::<Vec<_>>())
        }),
    };
    Ok(GaitCoefficients {
        provenance: vec![
            format!("Fitted by pelvic-core's trial import from the OpenSim kinematics {} ({}); strides (s): {:?}.", opts.file, opts.events, source.strides_s),
            "OpenSim ground (X forward, Y up, Z right) to the model's N (X right, Y forward, Z up) by C; R = C·R_os·Cᵀ·R̄ᵀ with R̄ the rotation nearest the stride's mean of C·R_os·Cᵀ; (ψ, θ, φ) its Rz·Ry·Rx angles; hips R̄·C·R_hip·Cᵀ = Rx(f)·Ry(σγ)·Rz; knee flexion = −knee_angle.".into(),
            format!("Each stride resampled at 100 phases and averaged; {}.", if opts.symmetric { "symmetrised as docs/MODEL.md §3" } else { "the trial's own left and right halves" }),
            format!("Least squares (QR) on phases i/100, {} harmonics stored. Series convention: y(s) = a0 + sum_k a_k cos(2 pi k s) + b_k sin(2 pi k s), s = t/T, s = 0 at right heel strike.", crate::model::gait_fit::STORED_HARMONICS),
        ],
        signals,
        source: Some(source),
    })
}
