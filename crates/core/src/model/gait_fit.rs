//! Fitting the gait reference's Fourier series to sampled curves over one stride: shared by
//! `tools/fit_gait` (the embedded reference, from `data/raw/gait-data/`) and the run-time fit
//! of a measured trial (the `trial` module, which imports this one).

use super::fourier::FourierSeries;
use super::gait::{Residual, StoredSignal};

/// Harmonics stored: below 50, so that on 100 equispaced samples the columns stay orthogonal
/// and a truncated series is exactly the least-squares fit with fewer harmonics.
pub const STORED_HARMONICS: usize = 24;

/// Samples per stride of a fitted curve (phase s = i/100, i = 0..99; 0 = right heel strike).
pub const SAMPLES_PER_STRIDE: usize = 100;

/// The harmonic counts whose residuals are stored with each signal.
pub const RESIDUAL_HARMONICS: [usize; 7] = [4, 6, 8, 10, 12, 16, 24];

/// Odd part over a half cycle of equispaced samples over one stride: (y(s) − y(s + ½))/2.
pub fn odd_half(v: &[f64]) -> Vec<f64> {
    let n = v.len();
    (0..n).map(|i| 0.5 * (v[i] - v[(i + n / 2) % n])).collect()
}

/// Even part over a half cycle (T/2-periodic): (y(s) + y(s + ½))/2.
pub fn even_half(v: &[f64]) -> Vec<f64> {
    let n = v.len();
    (0..n).map(|i| 0.5 * (v[i] + v[(i + n / 2) % n])).collect()
}

/// Mean of the samples.
pub fn mean(v: &[f64]) -> f64 {
    v.iter().sum::<f64>() / v.len() as f64
}

/// Fit [`STORED_HARMONICS`] harmonics to `samples` (equispaced over one stride, phase i/n),
/// with residuals for [`RESIDUAL_HARMONICS`] over the rows 0..=n: against `rows` (n + 1
/// values) when given (a data column as released, its last row the next stride's first),
/// else against the samples with row n = row 0. `None` when there are too few samples for
/// the harmonics.
pub fn fit_signal(
    unit: &str,
    description: String,
    samples: &[f64],
    rows: Option<&[f64]>,
) -> Option<StoredSignal> {
    let n = samples.len();
    if rows.is_some_and(|r| r.len() != n + 1) {
        return None;
    }
    let s: Vec<f64> = (0..n).map(|i| i as f64 / n as f64).collect();
    let series = FourierSeries::fit(&s, samples, STORED_HARMONICS)?;
    let residuals = RESIDUAL_HARMONICS
        .iter()
        .map(|&h| {
            let tr = series.truncated(h);
            let errs: Vec<f64> = (0..=n)
                .map(|i| tr.value(i as f64 / n as f64) - rows.map_or(samples[i % n], |r| r[i]))
                .collect();
            Residual {
                harmonics: h,
                rms: (errs.iter().map(|e| e * e).sum::<f64>() / errs.len() as f64).sqrt(),
                max: errs.iter().fold(0.0, |m: f64, e| m.max(e.abs())),
            }
        })
        .collect();
    Some(StoredSignal {
        unit: unit.into(),
        description,
        series,
        residuals,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::TAU;

    #[test]
    fn a_series_of_few_harmonics_is_fitted_exactly_and_its_parts_split() {
        let y: Vec<f64> = (0..100)
            .map(|i| {
                let s = i as f64 / 100.0;
                0.3 + 0.2 * (TAU * s).cos() - 0.1 * (2.0 * TAU * s).sin()
            })
            .collect();
        let sig = fit_signal("m", "test".into(), &y, None).unwrap();
        assert!((sig.series.a0 - 0.3).abs() < 1e-14);
        assert!((sig.series.a[0] - 0.2).abs() < 1e-14);
        assert!((sig.series.b[1] + 0.1).abs() < 1e-14);
        assert!(sig.residuals.iter().all(|r| r.rms < 1e-14));
        // Odd harmonic 1 is odd over a half cycle, the mean and harmonic 2 are even.
        let odd = odd_half(&y);
        let even = even_half(&y);
        for i in 0..100 {
            assert!((odd[i] + even[i] - y[i]).abs() < 1e-15);
            assert!((odd[i] - 0.2 * (TAU * i as f64 / 100.0).cos()).abs() < 1e-14);
        }
        assert!(fit_signal("m", "x".into(), &y[..10], None).is_none());
    }
}
