//! Fits the Fourier coefficients of the gait reference (docs/MODEL.md §3) to the mean curves of
//! `data/raw/gait-data/` (a copy of the project's shared gait data, with its provenance) and writes `data/gait_reference.json` (coefficients, provenance, fit
//! residuals) and `data/normal_band.csv` (healthy ±1 SD band for plots, model sign convention).
//!
//! Usage: `cargo run -p fit_gait -- [GAIT_DATA_DIR] [OUT_DIR]`
//! (defaults `data/raw/gait-data` and `data`). The output is deterministic.

#![deny(unsafe_code)]
#![deny(missing_docs)]

use pelvic_core::model::gait::{GaitCoefficients, StoredSignal};
use pelvic_core::model::gait_fit::{even_half, fit_signal, mean, odd_half, STORED_HARMONICS};
use std::collections::BTreeMap;
use std::error::Error;
use std::fs;
use std::path::Path;

/// Peak-to-peak COM excursions at slow walking (m), docs/MODEL.md §3: vertical, mediolateral, fore-aft.
const COM_P2P_VERT_M: f64 = 0.025;
const COM_P2P_ML_M: f64 = 0.070;
const COM_P2P_AP_M: f64 = 0.018;

struct Table {
    header: Vec<String>,
    rows: Vec<Vec<f64>>,
}

impl Table {
    fn read(path: &Path, sep: char) -> Result<Table, Box<dyn Error>> {
        let text = fs::read_to_string(path).map_err(|e| format!("{}: {e}", path.display()))?;
        let mut lines = text.lines().filter(|l| !l.trim().is_empty());
        let header: Vec<String> = lines
            .next()
            .ok_or("empty file")?
            .split(sep)
            .map(|s| s.trim().to_string())
            .collect();
        let mut rows = Vec::new();
        for l in lines {
            let r: Result<Vec<f64>, _> = l.split(sep).map(|s| s.trim().parse::<f64>()).collect();
            rows.push(r.map_err(|e| format!("{}: bad number in `{l}`: {e}", path.display()))?);
        }
        Ok(Table { header, rows })
    }
    fn col(&self, name: &str) -> Result<Vec<f64>, Box<dyn Error>> {
        let j = self
            .header
            .iter()
            .position(|h| h == name)
            .ok_or(format!("no column {name}"))?;
        Ok(self.rows.iter().map(|r| r[j]).collect())
    }
}

/// Rows 0..=99 of a 101-row curve (row 100 repeats row 0).
fn cycle(v: &[f64]) -> Vec<f64> {
    v[..100].to_vec()
}

fn scale_p2p(v: &[f64], p2p: f64) -> (Vec<f64>, f64) {
    let (lo, hi) = v
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &x| {
            (a.min(x), b.max(x))
        });
    let f = p2p / (hi - lo);
    (v.iter().map(|x| x * f).collect(), f)
}

/// Fit rows 0–99 (`samples`, 100 values) and report residuals over rows 0–100 (see
/// [`fit_signal`]).
fn signal(unit: &str, description: String, samples: &[f64], rows: Option<&[f64]>) -> StoredSignal {
    fit_signal(unit, description, samples, rows).expect("100 samples fit 24 harmonics")
}

/// The seven angle curves of a reference (degrees, 101 rows, row 100 = row 0 of the next
/// stride, data sign conventions): the symmetrised pelvis angles, the raw tilt (whose mean
/// refers the hip flexion to the model pelvis) and the right leg's angles.
struct AngleCurves {
    rotation_sym_deg: Vec<f64>,
    obliquity_sym_deg: Vec<f64>,
    tilt_sym_deg: Vec<f64>,
    tilt_deg: Vec<f64>,
    hip_flexion_deg: Vec<f64>,
    hip_adduction_deg: Vec<f64>,
    knee_flexion_deg: Vec<f64>,
    /// The columns' names, in the field order above (they go into the descriptions).
    names: [String; 7],
}

/// The six angle signals of a reference in the model's sign convention (rad), fitted on rows
/// 0-99 with residuals over rows 0-100 against the curves as given; `from` names the columns.
fn angle_signals(c: &AngleCurves) -> BTreeMap<String, StoredSignal> {
    let deg = std::f64::consts::PI / 180.0;
    let map = |v: &[f64], f: &dyn Fn(f64) -> f64| -> Vec<f64> { v.iter().map(|&x| f(x)).collect() };
    let [rot, obl, tilt_sym, tilt, flex, add, knee] = &c.names;
    let tilt_mean = mean(&cycle(&c.tilt_sym_deg));
    let tilt_data_mean = mean(&cycle(&c.tilt_deg));
    let angle_signals: [(&str, Vec<f64>, String); 6] = [
        ("psi_d_rad", map(&c.rotation_sym_deg, &|v| v * deg),
         format!("desired pelvis rotation ψ_d = {rot} (+ = right side forward)")),
        ("theta_d_rad", map(&c.obliquity_sym_deg, &|v| -v * deg),
         format!("desired pelvis obliquity θ_d = −{obl} (data + = right side up; model + = right side drops)")),
        ("phi_d_rad", map(&c.tilt_sym_deg, &|v| -(v - tilt_mean) * deg),
         format!("desired pelvis tilt φ_d = −({tilt_sym} − {tilt_mean:.4}°) (data + = anterior; model + = posterior tilt)")),
        // Swing leg: right-leg curves; the left leg is the same curve half a cycle later.
        ("hip_flexion_rad", map(&c.hip_flexion_deg, &|v| (v - tilt_data_mean) * deg),
         format!("right hip flexion referred to the model pelvis: {flex} − mean({tilt}) = {flex} − {tilt_data_mean:.4}°")),
        ("hip_adduction_rad", map(&c.hip_adduction_deg, &|v| v * deg),
         format!("right hip adduction = {add} (+ = knee towards the midline)")),
        ("knee_flexion_rad", map(&c.knee_flexion_deg, &|v| v * deg),
         format!("right knee flexion = {knee} (+ = foot backwards)")),
    ];
    angle_signals
        .into_iter()
        .map(|(name, r, description)| {
            (
                name.to_string(),
                signal("rad", description, &r[..100], Some(&r)),
            )
        })
        .collect()
}

fn main() -> Result<(), Box<dyn Error>> {
    let args: Vec<String> = std::env::args().collect();
    let data = Path::new(
        args.get(1)
            .map(String::as_str)
            .unwrap_or("data/raw/gait-data"),
    );
    let out = Path::new(args.get(2).map(String::as_str).unwrap_or("data"));
    let chosen = Table::read(&data.join("chosen_trajectories_101.csv"), ',')?;
    let band = Table::read(&data.join("fukuchi2018_treadmill_0p6ms_mean_n8.csv"), ',')?;
    if chosen.rows.len() != 101 || band.rows.len() != 101 {
        return Err("expected 101 rows (0-100 % of the cycle)".into());
    }
    let mut signals = BTreeMap::new();

    // Pelvis COM: remove the mean, symmetrise, scale the symmetrised samples, then fit.
    let com = |name: &str, odd: bool, p2p: f64| -> Result<(Vec<f64>, f64), Box<dyn Error>> {
        let raw = cycle(&chosen.col(name)?);
        let m = mean(&raw);
        let centred: Vec<f64> = raw.iter().map(|x| x - m).collect();
        let sym = if odd {
            odd_half(&centred)
        } else {
            even_half(&centred)
        };
        let sym_mean = mean(&sym);
        let sym: Vec<f64> = sym.iter().map(|x| x - sym_mean).collect();
        Ok(scale_p2p(&sym, p2p))
    };
    let (x, fx) = com("pelvis_ml_m_gait2354", true, COM_P2P_ML_M)?;
    let (y, fy) = com("pelvis_ap_m_gait2354", false, COM_P2P_AP_M)?;
    let (z, fz) = com("pelvis_vert_m_gait2354", false, COM_P2P_VERT_M)?;
    let right_stance_mean_x = mean(&x[..50]);
    if right_stance_mean_x <= 0.0 {
        return Err(
            "COM sign check failed: on average over right stance the COM must lie to the right"
                .into(),
        );
    }
    signals.insert("com_x_m".into(), signal("m", format!(
        "pelvis COM, N-frame X (+ right): gait2354 pelvis_ml_m, mean removed, odd over a half cycle, scaled by {fx:.6} to {COM_P2P_ML_M} m peak-to-peak; mean over right stance {right_stance_mean_x:+.5} m (right, as it must be)"), &x, None));
    signals.insert("com_y_m".into(), signal("m", format!(
        "pelvis COM, N-frame Y (+ forward): gait2354 pelvis_ap_m, mean removed, even (T/2-periodic), scaled by {fy:.6} to {COM_P2P_AP_M} m peak-to-peak"), &y, None));
    signals.insert("com_z_m".into(), signal("m", format!(
        "pelvis COM, N-frame Z (+ up): gait2354 pelvis_vert_m, mean removed, even (T/2-periodic), scaled by {fz:.6} to {COM_P2P_VERT_M} m peak-to-peak"), &z, None));

    // Reference pelvis angles and right-leg angles (rad) in the model's sign convention, all
    // 101 rows (fit on rows 0-99, residuals over 0-100 against the data as released).
    let mean_curves = AngleCurves {
        rotation_sym_deg: chosen.col("pelvis_rotation_deg_sym")?,
        obliquity_sym_deg: chosen.col("pelvis_obliquity_deg_sym")?,
        tilt_sym_deg: chosen.col("pelvis_tilt_deg_sym")?,
        tilt_deg: chosen.col("pelvis_tilt_deg")?,
        hip_flexion_deg: chosen.col("hip_flexion_deg")?,
        hip_adduction_deg: chosen.col("hip_adduction_deg")?,
        knee_flexion_deg: chosen.col("knee_flexion_deg")?,
        names: [
            "pelvis_rotation_deg_sym",
            "pelvis_obliquity_deg_sym",
            "pelvis_tilt_deg_sym",
            "pelvis_tilt_deg",
            "hip_flexion_deg",
            "hip_adduction_deg",
            "knee_flexion_deg",
        ]
        .map(String::from),
    };
    let com_signals = signals.clone();
    signals.extend(angle_signals(&mean_curves));

    let coeffs = GaitCoefficients {
        provenance: vec![
            "Fitted by tools/fit_gait (cargo run -p fit_gait) from data/raw/gait-data/ (see data/README.md for provenance and licences).".into(),
            "Pelvis and leg angles: mean of 8 healthy young adults on a treadmill at 0.57-0.64 m/s (mean 0.606 m/s), Fukuchi, Fukuchi & Duarte 2018, PeerJ 6:e4640, data doi 10.6084/m9.figshare.5722711 (CC BY 4.0); subjects 7, 9, 12, 14, 16 (trial T02), 15, 21, 23 (T01).".into(),
            "Pelvis COM shapes: OpenSim gait2354 example trial subject01_walk1 (opensim-org/opensim-models, Pipelines/Gait2354_Simbody, about 1.12 m/s), mean removed, symmetrised, rescaled to slow-walking peak-to-peak excursions (vertical 0.025 m, mediolateral 0.070 m, fore-aft 0.018 m).".into(),
            format!("Least squares (QR) on rows 0-99 at phase s = row/100 (row 100 repeats row 0), {STORED_HARMONICS} harmonics stored; truncating to fewer harmonics gives the least-squares fit with fewer, since the columns are orthogonal on the equispaced rows."),
            "Series convention: y(s) = a0 + sum_k a_k cos(2 pi k s) + b_k sin(2 pi k s), s = t/T, s = 0 at right heel strike. Residuals are over rows 0-100 in the signal's unit.".into(),
        ],
        signals,
        source: None,
    };
    fs::create_dir_all(out)?;
    fs::write(
        out.join("gait_reference.json"),
        serde_json::to_string_pretty(&coeffs)? + "\n",
    )?;

    // One reference per Fukuchi subject: the subject's own curves (the same columns whose mean
    // across the 8 is `chosen_trajectories_101.csv`), symmetrised as the mean is, with the
    // shared COM shapes. The mean of their coefficients is the embedded reference's (the fit
    // is linear), to the data's rounding: a test checks it.
    let subject_dir = out.join("subjects");
    fs::create_dir_all(&subject_dir)?;
    let subset = data.join("fukuchi2018_subset");
    let mut files: Vec<_> = fs::read_dir(&subset)?
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|x| x == "tsv"))
        .collect();
    files.sort();
    for path in &files {
        let stem = path
            .file_stem()
            .and_then(|s| s.to_str())
            .unwrap_or_default();
        let id: u32 = stem
            .strip_prefix("WBDS")
            .and_then(|r| r.get(..2))
            .and_then(|d| d.parse().ok())
            .ok_or(format!("{}: not a WBDSnn file", path.display()))?;
        let t = Table::read(path, '\t')?;
        if t.rows.len() != 101 {
            return Err(format!("{}: expected 101 rows", path.display()).into());
        }
        let odd = |v: Vec<f64>| -> Vec<f64> {
            let h = odd_half(&v[..100]);
            h.iter().chain(std::iter::once(&h[0])).copied().collect()
        };
        let even = |v: Vec<f64>| -> Vec<f64> {
            let h = even_half(&v[..100]);
            h.iter().chain(std::iter::once(&h[0])).copied().collect()
        };
        let curves = AngleCurves {
            rotation_sym_deg: odd(t.col("RPelvisAngleY")?),
            obliquity_sym_deg: odd(t.col("RPelvisAngleX")?),
            tilt_sym_deg: even(t.col("RPelvisAngleZ")?),
            tilt_deg: t.col("RPelvisAngleZ")?,
            hip_flexion_deg: t.col("RHipAngleZ")?,
            hip_adduction_deg: t.col("RHipAngleX")?,
            knee_flexion_deg: t.col("RKneeAngleZ")?,
            names: [
                format!("{stem} RPelvisAngleY, symmetrised"),
                format!("{stem} RPelvisAngleX, symmetrised"),
                format!("{stem} RPelvisAngleZ, symmetrised"),
                format!("{stem} RPelvisAngleZ"),
                format!("{stem} RHipAngleZ"),
                format!("{stem} RHipAngleX"),
                format!("{stem} RKneeAngleZ"),
            ],
        };
        let mut subject_signals = com_signals.clone();
        subject_signals.extend(angle_signals(&curves));
        let file = GaitCoefficients {
            provenance: vec![
                format!("Fitted by tools/fit_gait (cargo run -p fit_gait) from data/raw/gait-data/fukuchi2018_subset/{stem}.tsv: subject {id} of Fukuchi, Fukuchi & Duarte 2018, PeerJ 6:e4640, data doi 10.6084/m9.figshare.5722711 (CC BY 4.0), treadmill walking at the speed of subjects_selected.csv."),
                "Pelvis angles symmetrised as the 8-subject mean is (obliquity and rotation: odd part over a half cycle; tilt: even part, its mean removed); leg angles of the right leg, the left leg half a cycle later; the COM shapes are the shared ones of the embedded reference (data/gait_reference.json), as no per-subject translation was released.".into(),
                format!("Least squares (QR) on rows 0-99 at phase s = row/100, {STORED_HARMONICS} harmonics stored; series convention and residuals as in data/gait_reference.json."),
            ],
            signals: subject_signals,
            source: None,
        };
        fs::write(
            subject_dir.join(format!("fukuchi2018_S{id:02}.json")),
            serde_json::to_string_pretty(&file)? + "\n",
        )?;
    }

    // Healthy band in the model's convention (degrees, for plots): ψ = rotation, θ = −obliquity,
    // φ = −(tilt − mean tilt).
    let bm = mean(&cycle(&band.col("pelvis_tilt_deg_mean")?));
    let mut csv = String::from("# Healthy band (mean and SD over 8 subjects, Fukuchi 2018 treadmill at 0.6 m/s, CC BY 4.0), model sign convention, degrees. Written by tools/fit_gait.rs.\n");
    csv.push_str("pct_gait_cycle,psi_mean_deg,psi_sd_deg,theta_mean_deg,theta_sd_deg,phi_mean_deg,phi_sd_deg\n");
    let (rm, rs) = (
        band.col("pelvis_rotation_deg_mean")?,
        band.col("pelvis_rotation_deg_sd")?,
    );
    let (om, os) = (
        band.col("pelvis_obliquity_deg_mean")?,
        band.col("pelvis_obliquity_deg_sd")?,
    );
    let (tm, ts) = (
        band.col("pelvis_tilt_deg_mean")?,
        band.col("pelvis_tilt_deg_sd")?,
    );
    for i in 0..101 {
        csv.push_str(&format!(
            "{i},{:.4},{:.4},{:.4},{:.4},{:.4},{:.4}\n",
            rm[i],
            rs[i],
            -om[i],
            os[i],
            -(tm[i] - bm),
            ts[i]
        ));
    }
    fs::write(out.join("normal_band.csv"), csv)?;
    println!(
        "wrote {} and {}",
        out.join("gait_reference.json").display(),
        out.join("normal_band.csv").display()
    );
    Ok(())
}
