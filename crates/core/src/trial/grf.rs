//! The measured ground reaction of a trial over its strides, for validating the model's
//! stance-leg ground reaction: the stance foot's force (the right foot over the first half
//! of the right stride, the left over the second) at the 100 phases, in the model's N axes
//! (X right = OpenSim Z, Y forward = X, Z up = Y), averaged over the strides; where only the
//! stance foot touches the ground (single support); and the body weight the force plates
//! imply (the mean total vertical force over whole strides). The result is the model's plain
//! data type `model::measured_grf::MeasuredGrf`: the import depends on the model, never the
//! other way round.

use super::events::{find_column, FootEvents};
use super::storage::Storage;
use super::{checked_column, checked_time, TrialError};
use crate::model::gait_fit::{mean, SAMPLES_PER_STRIDE};
use crate::model::measured_grf::MeasuredGrf;

/// Interpolate `v` over strictly increasing `t` at `x` inside [t0, t_last].
fn at(t: &[f64], v: &[f64], x: f64) -> f64 {
    let i = t.partition_point(|&ti| ti <= x).clamp(1, t.len() - 1);
    v[i - 1] + (v[i] - v[i - 1]) * (x - t[i - 1]) / (t[i] - t[i - 1])
}

/// The measured ground reaction of `grf` over `strides_s` (each inside the force data).
pub fn measured_grf(
    grf: &Storage,
    events: &FootEvents,
    strides_s: &[[f64; 2]],
    threshold_n: f64,
) -> Result<MeasuredGrf, TrialError> {
    const FILE: &str = "the ground-reaction file";
    let time = checked_time(grf, FILE)?;
    let (t0, t1) = match (time.first(), time.last()) {
        (Some(&a), Some(&b)) if time.len() >= 2 => (a, b),
        _ => (f64::INFINITY, f64::NEG_INFINITY), // no data: every stride is outside it
    };
    let axes = |vertical: &str| -> Result<[Vec<f64>; 3], TrialError> {
        // OpenSim vx (forward), vy (up), vz (right) → N's Z right, X forward: (vz, vx, vy).
        let names = [
            vertical.replace("vy", "vz"),
            vertical.replace("vy", "vx"),
            vertical.to_string(),
        ];
        let cols: Vec<Vec<f64>> = names
            .iter()
            .map(|n| {
                find_column(grf, &[n.as_str()])
                    .ok_or(TrialError::MissingColumn {
                        file: FILE,
                        column: n.clone(),
                    })
                    .and_then(|n| checked_column(grf, n, FILE))
            })
            .collect::<Result<_, _>>()?;
        Ok([cols[0].clone(), cols[1].clone(), cols[2].clone()])
    };
    let feet = [axes(&events.right_column)?, axes(&events.left_column)?];
    let n = SAMPLES_PER_STRIDE;
    let mut stance = [vec![0.0; n], vec![0.0; n], vec![0.0; n]];
    let mut single = vec![true; n];
    let mut totals = Vec::new();
    for s in strides_s {
        for &t in s {
            if !(t0..=t1).contains(&t) {
                return Err(TrialError::EventOutsideData {
                    time_s: t,
                    start_s: t0,
                    end_s: t1,
                });
            }
        }
        for i in 0..n {
            let t = s[0] + (s[1] - s[0]) * i as f64 / n as f64;
            let (on, off) = if i < n / 2 { (0, 1) } else { (1, 0) };
            for (j, st) in stance.iter_mut().enumerate() {
                st[i] += at(&time, &feet[on][j], t) / strides_s.len() as f64;
            }
            if at(&time, &feet[off][2], t) >= threshold_n {
                single[i] = false;
            }
            totals.push(at(&time, &feet[0][2], t) + at(&time, &feet[1][2], t));
        }
    }
    Ok(MeasuredGrf {
        stance_n: stance,
        single_support: single,
        mean_total_vertical_n: mean(&totals),
        threshold_n,
    })
}
