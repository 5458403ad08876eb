//! The gait reference's Fourier coefficients as named parameters (the FMU's, the start values
//! the command line writes): `gait.series.<signal>.a0`, `.a[k]`, `.b[k]` (k = 1..24), in the
//! signal's unit (m or rad). The left leg's own signals default to the right leg half a cycle
//! later (a_k, b_k times (−1)^k), which is what a reference without them means.

use super::gait::{GaitCoefficients, StoredSignal, LEFT_LEG_SIGNAL_NAMES, SIGNAL_NAMES};
use super::gait_fit::STORED_HARMONICS;

/// Every signal a parameter set holds: the nine of [`SIGNAL_NAMES`], then the left leg's.
pub fn all_signal_names() -> impl Iterator<Item = &'static str> {
    SIGNAL_NAMES
        .iter()
        .chain(LEFT_LEG_SIGNAL_NAMES.iter())
        .copied()
}

/// Number of signals of [`all_signal_names`].
pub const N_SIGNALS: usize = SIGNAL_NAMES.len() + LEFT_LEG_SIGNAL_NAMES.len();

/// Which coefficient of a series.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Coefficient {
    /// The mean a0.
    Mean,
    /// The cosine coefficient a_k (k ≥ 1).
    Cos(usize),
    /// The sine coefficient b_k (k ≥ 1).
    Sin(usize),
}

/// One coefficient of one signal.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct CoefficientId {
    /// Index into [`all_signal_names`].
    pub signal: usize,
    /// Which coefficient.
    pub coefficient: Coefficient,
}

/// Every coefficient parameter, signal by signal: a0, a1, b1, a2, b2, …
pub fn coefficient_ids() -> impl Iterator<Item = CoefficientId> {
    (0..N_SIGNALS).flat_map(|signal| {
        std::iter::once(Coefficient::Mean)
            .chain((1..=STORED_HARMONICS).flat_map(|k| [Coefficient::Cos(k), Coefficient::Sin(k)]))
            .map(move |coefficient| CoefficientId {
                signal,
                coefficient,
            })
    })
}

impl CoefficientId {
    /// The signal's name in the coefficient file (`psi_d_rad`).
    pub fn signal_name(self) -> &'static str {
        all_signal_names()
            .nth(self.signal)
            .expect("signal index in range")
    }

    /// The signal's unit, "m" or "rad".
    pub fn unit(self) -> &'static str {
        if self.signal_name().ends_with("_m") {
            "m"
        } else {
            "rad"
        }
    }

    /// `gait.series.psi_d.a[3]`: the signal's name without its unit suffix.
    pub fn structured_name(self) -> String {
        let n = self.signal_name();
        let base = n
            .strip_suffix("_rad")
            .or_else(|| n.strip_suffix("_m"))
            .unwrap_or(n);
        match self.coefficient {
            Coefficient::Mean => format!("gait.series.{base}.a0"),
            Coefficient::Cos(k) => format!("gait.series.{base}.a[{k}]"),
            Coefficient::Sin(k) => format!("gait.series.{base}.b[{k}]"),
        }
    }

    /// Its value in `c` (0 beyond the stored harmonics; a left-leg coefficient of a reference
    /// without the left leg's own signals is the right leg's half a cycle later).
    pub fn get(self, c: &GaitCoefficients) -> f64 {
        let name = self.signal_name();
        if let Some(s) = c.signals.get(name) {
            return read(s, self.coefficient);
        }
        let Some(j) = LEFT_LEG_SIGNAL_NAMES.iter().position(|n| *n == name) else {
            return 0.0;
        };
        let right = &c.signals.get(SIGNAL_NAMES[6 + j]);
        right.map_or(0.0, |s| match self.coefficient {
            Coefficient::Mean => read(s, self.coefficient),
            Coefficient::Cos(k) | Coefficient::Sin(k) => {
                read(s, self.coefficient) * if k % 2 == 0 { 1.0 } else { -1.0 }
            }
        })
    }

    /// Set it in `c` to `v`: the left leg's own signals are first made from the right leg's
    /// when `c` has none; the residuals of a changed series no longer hold, so they are
    /// dropped.
    pub fn set(self, c: &mut GaitCoefficients, v: f64) {
        if self.get(c) == v {
            return;
        }
        let name = self.signal_name();
        if !c.signals.contains_key(name) && LEFT_LEG_SIGNAL_NAMES.contains(&name) {
            for (j, left) in LEFT_LEG_SIGNAL_NAMES.iter().enumerate() {
                let mut s = match c.signals.get(SIGNAL_NAMES[6 + j]) {
                    Some(s) => s.clone(),
                    None => continue,
                };
                for k in 0..s.series.a.len() {
                    if k % 2 == 0 {
                        s.series.a[k] = -s.series.a[k];
                        s.series.b[k] = -s.series.b[k];
                    }
                }
                s.description = format!("the right leg's series half a cycle later ({left})");
                c.signals.insert((*left).to_string(), s);
            }
        }
        let Some(s) = c.signals.get_mut(name) else {
            return;
        };
        s.residuals.clear();
        let ser = &mut s.series;
        match self.coefficient {
            Coefficient::Mean => ser.a0 = v,
            Coefficient::Cos(k) | Coefficient::Sin(k) => {
                if ser.a.len() < k {
                    ser.a.resize(k, 0.0);
                    ser.b.resize(k, 0.0);
                }
                if let Coefficient::Cos(_) = self.coefficient {
                    ser.a[k - 1] = v;
                } else {
                    ser.b[k - 1] = v;
                }
            }
        }
    }
}

fn read(s: &StoredSignal, c: Coefficient) -> f64 {
    match c {
        Coefficient::Mean => s.series.a0,
        Coefficient::Cos(k) => s.series.a.get(k - 1).copied().unwrap_or(0.0),
        Coefficient::Sin(k) => s.series.b.get(k - 1).copied().unwrap_or(0.0),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::gait::{GaitReference, EMBEDDED_COEFFICIENTS};

    #[test]
    fn names_are_unique_and_the_left_leg_defaults_to_the_right_half_a_cycle_later() {
        let ids: Vec<_> = coefficient_ids().collect();
        assert_eq!(ids.len(), N_SIGNALS * (2 * STORED_HARMONICS + 1));
        let names: std::collections::BTreeSet<_> =
            ids.iter().map(|i| i.structured_name()).collect();
        assert_eq!(names.len(), ids.len());
        assert!(names.contains("gait.series.psi_d.b[24]"));
        assert!(names.contains("gait.series.com_x.a0"));
        let base: GaitCoefficients = serde_json::from_str(EMBEDDED_COEFFICIENTS).unwrap();
        let mut c = base.clone();
        // Setting every parameter to the value it reads changes nothing.
        for id in coefficient_ids() {
            id.set(&mut c, id.get(&base));
        }
        assert_eq!(c, base);
        // Materialising the left leg gives the same motion (to round-off).
        let id = coefficient_ids()
            .find(|i| i.structured_name() == "gait.series.left_knee_flexion.a[2]")
            .unwrap();
        id.set(&mut c, id.get(&base) + 1e-3);
        let g0 = GaitReference::from_coefficients(&base, 8, 1.44, 0.6).unwrap();
        let g1 = GaitReference::from_coefficients(&c, 8, 1.44, 0.6).unwrap();
        assert!(g1.leg_left.is_some());
        for i in 0..20 {
            let t = i as f64 * 0.07;
            let (a, b) = (g0.sample(t).left, g1.sample(t).left);
            assert!((a.flexion.p - b.flexion.p).abs() < 1e-12);
            let want = 1e-3 * (2.0 * std::f64::consts::TAU * t / 1.44).cos();
            assert!((b.knee.p - a.knee.p - want).abs() < 1e-12);
        }
    }
}
