//! The healthy band of the pelvis angles (`data/normal_band.csv`, compiled in).

use super::FigureError;

/// The healthy band of the pelvis angles: mean and SD across subjects at each percent of the
/// gait cycle, in degrees.
///
/// Index 0, 1, 2 of `mean_deg` and `sd_deg` are psi (rotation), theta (obliquity) and phi
/// (tilt), in the model's sign convention, as in `data/normal_band.csv`.
#[derive(Debug, Clone, PartialEq)]
pub struct Band {
    /// Percent of the gait cycle of each row (0..=100 for the committed data).
    pub pct: Vec<f64>,
    /// Mean angle in degrees: psi, theta, phi; each as long as `pct`.
    pub mean_deg: [Vec<f64>; 3],
    /// Standard deviation in degrees: psi, theta, phi; each as long as `pct`.
    pub sd_deg: [Vec<f64>; 3],
    /// What the band is, for the figures' legend.
    pub label: String,
}

/// The legend of the embedded band.
const HEALTHY_LABEL: &str = "Healthy band (mean ± 1 SD)";

/// The committed band, compiled in.
const NORMAL_BAND_CSV: &str = include_str!("../../../data/normal_band.csv");

/// Column names of the band CSV, in the order of [`Band::parse`]'s output:
/// pct, then (mean, sd) for psi, theta, phi.
const BAND_COLUMNS: [&str; 7] = [
    "pct_gait_cycle",
    "psi_mean_deg",
    "psi_sd_deg",
    "theta_mean_deg",
    "theta_sd_deg",
    "phi_mean_deg",
    "phi_sd_deg",
];

impl Band {
    /// Parse the text of `data/normal_band.csv`.
    ///
    /// Lines starting with `#` and blank lines are skipped; the first other line is the header,
    /// which must name the columns `pct_gait_cycle, psi_mean_deg, psi_sd_deg, theta_mean_deg,
    /// theta_sd_deg, phi_mean_deg, phi_sd_deg` (in any order; extra columns are ignored).
    /// A row with a non-finite value is skipped. A malformed number, a negative SD, a short
    /// row or no data row at all is an `Err` naming the line.
    pub fn parse(csv: &str) -> Result<Band, FigureError> {
        let mut lines = csv
            .lines()
            .enumerate()
            .map(|(i, l)| (i + 1, l.trim()))
            .filter(|(_, l)| !l.is_empty() && !l.starts_with('#'));
        let (_, header) = lines.next().ok_or_else(|| {
            FigureError::Band("band CSV: no header line (the text is empty)".to_string())
        })?;
        let names: Vec<&str> = header.split(',').map(str::trim).collect();
        let mut idx = [0usize; 7];
        for (slot, want) in idx.iter_mut().zip(BAND_COLUMNS) {
            *slot = names.iter().position(|n| *n == want).ok_or_else(|| {
                FigureError::Band(format!("band CSV: header has no column '{want}': {header}"))
            })?;
        }
        let mut band = Band {
            label: HEALTHY_LABEL.to_string(),
            pct: Vec::new(),
            mean_deg: [Vec::new(), Vec::new(), Vec::new()],
            sd_deg: [Vec::new(), Vec::new(), Vec::new()],
        };
        for (line_no, line) in lines {
            let fields: Vec<&str> = line.split(',').map(str::trim).collect();
            let mut v = [0.0f64; 7];
            for (k, (&col, out)) in idx.iter().zip(v.iter_mut()).enumerate() {
                let text = fields.get(col).ok_or_else(|| {
                    FigureError::Band(format!(
                        "band CSV line {line_no}: {} fields, no column '{}'",
                        fields.len(),
                        BAND_COLUMNS[k]
                    ))
                })?;
                *out = text.parse::<f64>().map_err(|_| {
                    FigureError::Band(format!(
                        "band CSV line {line_no}: '{text}' in column '{}' is not a number",
                        BAND_COLUMNS[k]
                    ))
                })?;
            }
            if v.iter().any(|x| !x.is_finite()) {
                continue;
            }
            for a in 0..3 {
                let sd = v[2 + 2 * a];
                if sd < 0.0 {
                    return Err(FigureError::Band(format!(
                        "band CSV line {line_no}: negative SD {sd} in column '{}'",
                        BAND_COLUMNS[2 + 2 * a]
                    )));
                }
            }
            band.pct.push(v[0]);
            for a in 0..3 {
                band.mean_deg[a].push(v[1 + 2 * a]);
                band.sd_deg[a].push(v[2 + 2 * a]);
            }
        }
        if band.pct.is_empty() {
            return Err(FigureError::Band(
                "band CSV: no data row with finite values".to_string(),
            ));
        }
        Ok(band)
    }

    /// The committed healthy band (`data/normal_band.csv`, compiled in).
    ///
    /// The text is a compile-time constant checked by the tests; should it ever fail to
    /// parse, an empty band is returned (figures are then drawn without a band) rather than
    /// panicking.
    pub fn embedded() -> Band {
        Band::parse(NORMAL_BAND_CSV).unwrap_or_else(|_| Band {
            label: HEALTHY_LABEL.to_string(),
            pct: Vec::new(),
            mean_deg: [Vec::new(), Vec::new(), Vec::new()],
            sd_deg: [Vec::new(), Vec::new(), Vec::new()],
        })
    }

    /// The band of a case: its measured trial's mean ± SD over the strides used (phases
    /// 0–99 %, row 100 = row 0) when its reference came from a trial, else the embedded one.
    pub fn of_case(case: &pelvic_core::case::Case) -> Band {
        let Some(src) = case.reference.as_ref().and_then(|r| r.source.as_ref()) else {
            return Band::embedded();
        };
        let n = src.angles_mean_rad[0].len();
        let rows = |v: &[f64]| -> Vec<f64> { (0..=n).map(|i| v[i % n].to_degrees()).collect() };
        Band {
            pct: (0..=n).map(|i| 100.0 * i as f64 / n as f64).collect(),
            mean_deg: std::array::from_fn(|j| rows(&src.angles_mean_rad[j])),
            sd_deg: std::array::from_fn(|j| rows(&src.angles_sd_rad[j])),
            label: format!(
                "Trial (mean ± 1 SD over {} stride{})",
                src.strides_s.len(),
                if src.strides_s.len() == 1 { "" } else { "s" }
            ),
        }
    }

    /// Number of rows.
    pub fn len(&self) -> usize {
        self.pct.len()
    }

    /// True when the band has no row.
    pub fn is_empty(&self) -> bool {
        self.pct.is_empty()
    }
}
