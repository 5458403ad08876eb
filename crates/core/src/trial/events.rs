//! Gait events from an OpenSim ground-reaction file: a heel strike is the instant a foot's
//! vertical force rises through a threshold (default 20 N) and stays above it for a contact's
//! shortest plausible time, linearly interpolated between the samples.

use super::storage::Storage;
use super::TrialError;

/// Default threshold of the vertical force for a heel strike (N).
pub const DEFAULT_THRESHOLD_N: f64 = 20.0;

/// A contact shorter than this (s) is noise, not a stance.
pub const MIN_CONTACT_S: f64 = 0.05;

/// OpenSim's names of a foot's vertical ground force: the example trials' `ground_force_vy`
/// (right) and `1_ground_force_vy` (left), and the usual `r_`/`l_`, `_r_`/`_l_`, `calcn_`
/// spellings of other exports. The first label found is used.
pub const RIGHT_VERTICAL_FORCE: [&str; 5] = [
    "ground_force_vy",
    "r_ground_force_vy",
    "ground_force_r_vy",
    "R_ground_force_vy",
    "calcn_r_ground_force_vy",
];
/// See [`RIGHT_VERTICAL_FORCE`].
pub const LEFT_VERTICAL_FORCE: [&str; 5] = [
    "1_ground_force_vy",
    "l_ground_force_vy",
    "ground_force_l_vy",
    "L_ground_force_vy",
    "calcn_l_ground_force_vy",
];

/// Heel strikes of both feet (s), in time order.
#[derive(Clone, Debug, PartialEq)]
pub struct FootEvents {
    /// Right heel strikes (s).
    pub right_s: Vec<f64>,
    /// Left heel strikes (s).
    pub left_s: Vec<f64>,
    /// The label of the right foot's vertical force column.
    pub right_column: String,
    /// The label of the left foot's vertical force column.
    pub left_column: String,
}

/// The first of `names` that `s` holds.
pub(crate) fn find_column<'a>(s: &Storage, names: &[&'a str]) -> Option<&'a str> {
    names.iter().copied().find(|n| s.has(n))
}

/// Times (s) at which `force_n` rises through `threshold_n` and stays above it for
/// [`MIN_CONTACT_S`].
pub fn rising_crossings(time_s: &[f64], force_n: &[f64], threshold_n: f64) -> Vec<f64> {
    let mut out = Vec::new();
    for i in 1..time_s.len().min(force_n.len()) {
        let (f0, f1) = (force_n[i - 1], force_n[i]);
        if f0 < threshold_n && f1 >= threshold_n {
            let t = time_s[i - 1] + (threshold_n - f0) / (f1 - f0) * (time_s[i] - time_s[i - 1]);
            let stays = time_s[i..]
                .iter()
                .zip(&force_n[i..])
                .take_while(|(&tk, _)| tk < t + MIN_CONTACT_S)
                .all(|(_, &f)| f >= threshold_n);
            let long_enough = time_s.last().is_some_and(|&te| te >= t + MIN_CONTACT_S);
            if stays && long_enough {
                out.push(t);
            }
        }
    }
    out
}

impl FootEvents {
    /// Heel strikes of both feet from a ground-reaction Storage file.
    pub fn from_grf(grf: &Storage, threshold_n: f64) -> Result<FootEvents, TrialError> {
        if !(threshold_n.is_finite() && threshold_n > 0.0) {
            return Err(TrialError::BadOption {
                name: "threshold",
                reason: format!("{threshold_n} N: a heel-strike threshold is a positive force"),
            });
        }
        let time = super::checked_time(grf, "the ground-reaction file")?;
        let col = |names: &[&'static str], foot: &'static str| {
            let name = find_column(grf, names).ok_or(TrialError::MissingColumn {
                file: "the ground-reaction file",
                column: format!("{} (the {foot} foot's vertical force)", names.join(" or ")),
            })?;
            let v = super::checked_column(grf, name, "the ground-reaction file")?;
            Ok::<_, TrialError>((name.to_string(), rising_crossings(&time, &v, threshold_n)))
        };
        let (right_column, right_s) = col(&RIGHT_VERTICAL_FORCE, "right")?;
        let (left_column, left_s) = col(&LEFT_VERTICAL_FORCE, "left")?;
        Ok(FootEvents {
            right_s,
            left_s,
            right_column,
            left_column,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_crossing_is_interpolated_and_a_spike_is_not_a_heel_strike() {
        let t: Vec<f64> = (0..200).map(|i| i as f64 * 0.01).collect();
        // 0 N, then a ramp 0 → 100 N from t = 0.5 s over 0.1 s (20 N at 0.52 s), held.
        let f: Vec<f64> = t
            .iter()
            .map(|&x| (1000.0 * (x - 0.5)).clamp(0.0, 100.0))
            .collect();
        let hs = rising_crossings(&t, &f, 20.0);
        assert_eq!(hs.len(), 1);
        assert!((hs[0] - 0.52).abs() < 1e-12, "{hs:?}");
        let mut spike = vec![0.0; 200];
        spike[30] = 50.0;
        assert!(rising_crossings(&t, &spike, 20.0).is_empty());
    }
}
