//! Subject sets: the 8 Fukuchi 2018 subjects whose curves make the gait reference
//! (`data/raw/gait-data/fukuchi2018_subset/subjects_selected.csv`, compiled in), each as case
//! settings (body mass, height, treadmill speed and stride time at that speed, and the subject's
//! own gait reference, fitted to its own curves). A sweep's `"fukuchi"` subjects, the
//! per-subject stability check (`analysis::subjects`) and the robust objective
//! (`optimize::robust`) all read them here.
//!
//! Stride time T = 2 · 60 s / cadence (steps per minute) at the subject's own treadmill speed.
//! Subject 23 lacks height and cadence in the release: its height is its leg length over the
//! mean leg-length-to-height ratio of the other seven, its stride length that of the data's
//! stride-length-on-height fit at that height (`fukuchi2018_spatiotemporal_at_0p6ms.json`,
//! 0.205 H + 0.507 m), and T = stride length / speed. Such values are marked as estimated.

use serde::{Deserialize, Serialize};
use serde_json::{Map, Value};

use crate::case::Case;
use crate::model::ModelError;

/// The subjects table, as committed.
const SUBJECTS_CSV: &str =
    include_str!("../../../data/raw/gait-data/fukuchi2018_subset/subjects_selected.csv");
/// The spatiotemporal summary with the stride-length-on-height fit.
const SPATIOTEMPORAL_JSON: &str =
    include_str!("../../../data/raw/gait-data/fukuchi2018_spatiotemporal_at_0p6ms.json");

/// Each subject's own fitted gait reference (`data/subjects/`, written by `tools/fit_gait` from
/// the subject's curves in `data/raw/gait-data/fukuchi2018_subset/`), by subject id.
const REFERENCES: [(u32, &str); 8] = [
    (
        7,
        include_str!("../../../data/subjects/fukuchi2018_S07.json"),
    ),
    (
        9,
        include_str!("../../../data/subjects/fukuchi2018_S09.json"),
    ),
    (
        12,
        include_str!("../../../data/subjects/fukuchi2018_S12.json"),
    ),
    (
        14,
        include_str!("../../../data/subjects/fukuchi2018_S14.json"),
    ),
    (
        15,
        include_str!("../../../data/subjects/fukuchi2018_S15.json"),
    ),
    (
        16,
        include_str!("../../../data/subjects/fukuchi2018_S16.json"),
    ),
    (
        21,
        include_str!("../../../data/subjects/fukuchi2018_S21.json"),
    ),
    (
        23,
        include_str!("../../../data/subjects/fukuchi2018_S23.json"),
    ),
];

/// One Fukuchi subject as case settings (SI units).
#[derive(Clone, Debug, PartialEq)]
pub struct FukuchiSubject {
    /// `fukuchi_S07`, …
    pub label: String,
    /// Body mass (kg).
    pub mass_kg: f64,
    /// Body height (m).
    pub height_m: f64,
    /// Treadmill speed of the trial (m/s).
    pub belt_speed_m_s: f64,
    /// Stride time at that speed (s).
    pub stride_time_s: f64,
    /// What was estimated rather than measured (empty: nothing).
    pub estimated: Vec<&'static str>,
    /// The subject's own gait reference (the JSON object of its `data/subjects/` file).
    pub reference: Value,
}

impl FukuchiSubject {
    /// The subject's case overrides, keyed as `Case` is in JSON.
    pub fn case_overrides(&self) -> Map<String, Value> {
        let mut m = Map::new();
        m.insert("mass_kg".into(), self.mass_kg.into());
        m.insert("height_m".into(), self.height_m.into());
        m.insert("belt_speed_m_s".into(), self.belt_speed_m_s.into());
        m.insert("stride_time_s".into(), self.stride_time_s.into());
        m.insert("reference".into(), self.reference.clone());
        m
    }
}

/// One row of the CSV: id, speed, height, mass, leg length, cadence (`None`: empty cell).
struct Row {
    id: u32,
    speed_m_s: f64,
    height_m: Option<f64>,
    mass_kg: f64,
    leg_length_m: f64,
    cadence_steps_min: Option<f64>,
}

fn bad(what: String) -> ModelError {
    ModelError::SubjectData {
        reason: format!("the embedded Fukuchi subjects table: {what}"),
    }
}

fn rows() -> Result<Vec<Row>, ModelError> {
    let mut lines = SUBJECTS_CSV.lines();
    let header: Vec<&str> = lines.next().unwrap_or_default().split(',').collect();
    let col = |name: &str| {
        header
            .iter()
            .position(|h| *h == name)
            .ok_or_else(|| bad(format!("no column `{name}`")))
    };
    let [id, speed, height, mass, leg, cadence] = [
        col("subject")?,
        col("speed_m_s")?,
        col("height_m")?,
        col("mass_kg")?,
        col("leg_length_m")?,
        col("cadence_steps_min")?,
    ];
    let mut out = Vec::new();
    for (n, line) in lines.enumerate().filter(|(_, l)| !l.trim().is_empty()) {
        // The last column (the speed's source) is quoted and may hold commas; the numbers
        // come before it.
        let cells: Vec<&str> = line.splitn(header.len(), ',').collect();
        let opt = |k: usize| -> Result<Option<f64>, ModelError> {
            let c = cells.get(k).map(|c| c.trim()).unwrap_or("");
            if c.is_empty() {
                return Ok(None);
            }
            c.parse::<f64>()
                .map(Some)
                .map_err(|e| bad(format!("row {}: `{c}`: {e}", n + 2)))
        };
        let req = |k: usize| -> Result<f64, ModelError> {
            opt(k)?.ok_or_else(|| bad(format!("row {}: column {} is empty", n + 2, header[k])))
        };
        out.push(Row {
            id: req(id)? as u32,
            speed_m_s: req(speed)?,
            height_m: opt(height)?,
            mass_kg: req(mass)?,
            leg_length_m: req(leg)?,
            cadence_steps_min: opt(cadence)?,
        });
    }
    Ok(out)
}

/// The stride-length-on-height fit (slope, intercept in m/m and m).
fn stride_length_fit() -> Result<(f64, f64), ModelError> {
    let v: Value = serde_json::from_str(SPATIOTEMPORAL_JSON).map_err(|e| bad(e.to_string()))?;
    let fit = &v["stride_length_vs_height_fit"];
    match (fit["slope"].as_f64(), fit["intercept"].as_f64()) {
        (Some(s), Some(i)) => Ok((s, i)),
        _ => Err(bad("no stride_length_vs_height_fit".into())),
    }
}

/// The 8 subjects, in the table's order.
pub fn fukuchi() -> Result<Vec<FukuchiSubject>, ModelError> {
    let rows = rows()?;
    let ratios: Vec<f64> = rows
        .iter()
        .filter_map(|r| r.height_m.map(|h| r.leg_length_m / h))
        .collect();
    if ratios.is_empty() {
        return Err(bad("no subject has a height".into()));
    }
    let leg_per_height = ratios.iter().sum::<f64>() / ratios.len() as f64;
    let (slope, intercept) = stride_length_fit()?;
    rows.iter()
        .map(|r| {
            let text = REFERENCES
                .iter()
                .find(|(id, _)| *id == r.id)
                .map(|(_, text)| *text)
                .ok_or_else(|| bad(format!("subject {}: no gait reference", r.id)))?;
            let reference: Value = serde_json::from_str(text)
                .map_err(|e| bad(format!("subject {}: gait reference: {e}", r.id)))?;
            let mut estimated = Vec::new();
            let height_m = r.height_m.unwrap_or_else(|| {
                estimated.push("height (leg length / mean leg-to-height ratio)");
                r.leg_length_m / leg_per_height
            });
            let stride_time_s = match r.cadence_steps_min {
                Some(c) => 2.0 * 60.0 / c,
                None => {
                    estimated.push("stride time (stride-length-on-height fit / speed)");
                    (slope * height_m + intercept) / r.speed_m_s
                }
            };
            Ok(FukuchiSubject {
                label: format!("fukuchi_S{:02}", r.id),
                mass_kg: r.mass_kg,
                height_m,
                belt_speed_m_s: r.speed_m_s,
                stride_time_s,
                estimated,
                reference,
            })
        })
        .collect()
}

/// A named list of subjects (the job file's and the command line's spelling: `"fukuchi"`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum SubjectSet {
    /// The 8 Fukuchi 2018 subjects whose curves make the embedded gait reference.
    Fukuchi,
}

/// The names of the subject sets.
pub const SUBJECT_SETS: [&str; 1] = ["fukuchi"];

impl std::str::FromStr for SubjectSet {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, String> {
        match s {
            "fukuchi" => Ok(SubjectSet::Fukuchi),
            other => Err(format!(
                "unknown subject set `{other}` (the sets are {})",
                SUBJECT_SETS.join(", ")
            )),
        }
    }
}

impl std::fmt::Display for SubjectSet {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(SUBJECT_SETS[*self as usize])
    }
}

impl SubjectSet {
    /// The set's subjects, in order.
    pub fn subjects(self) -> Result<Vec<FukuchiSubject>, ModelError> {
        match self {
            SubjectSet::Fukuchi => fukuchi(),
        }
    }

    /// How many subjects the set holds.
    pub fn count(self) -> usize {
        match self {
            SubjectSet::Fukuchi => REFERENCES.len(),
        }
    }

    /// Each subject's label and its case: `base` (integrator, tunnel, options) with the
    /// subject's own mass, height, speed, stride time and gait reference.
    pub fn cases(self, base: &Case) -> Result<Vec<(String, Case)>, ModelError> {
        self.subjects()?
            .iter()
            .map(|s| Ok((s.label.clone(), s.case(base)?)))
            .collect()
    }
}

impl FukuchiSubject {
    /// `base` with this subject's settings laid over it (the subject's values win, as in a
    /// sweep), read back strictly as a case.
    pub fn case(&self, base: &Case) -> Result<Case, ModelError> {
        let fail = |e: String| ModelError::SubjectData {
            reason: format!("the case of subject {}: {e}", self.label),
        };
        let Value::Object(mut m) = serde_json::to_value(base).map_err(|e| fail(e.to_string()))?
        else {
            return Err(fail("a case is not a JSON object".into()));
        };
        m.extend(self.case_overrides());
        crate::json::from_str_strict::<Case>(&Value::Object(m).to_string())
            .map_err(|e| fail(e.to_string()))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_eight_subjects_with_their_stride_times() {
        let s = fukuchi().unwrap();
        let labels: Vec<&str> = s.iter().map(|x| x.label.as_str()).collect();
        assert_eq!(
            labels,
            [
                "fukuchi_S07",
                "fukuchi_S09",
                "fukuchi_S12",
                "fukuchi_S14",
                "fukuchi_S15",
                "fukuchi_S16",
                "fukuchi_S21",
                "fukuchi_S23"
            ]
        );
        // Subject 7: cadence 80.178 steps/min → T = 1.4967 s; the step length × cadence is the
        // speed (0.455 m × 80.178/min = 0.608 m/s ≈ 0.61 m/s), a check of the columns' meaning.
        assert!((s[0].stride_time_s - 120.0 / 80.1781737193764).abs() < 1e-12);
        assert!((s[0].stride_time_s - 2.0 * 0.455074666814831 / 0.61).abs() < 0.01);
        assert_eq!((s[0].mass_kg, s[0].height_m), (71.75, 1.575));
        assert!(s[..7].iter().all(|x| x.estimated.is_empty()));
        // Subject 23: no height, no cadence; both estimated within the others' range.
        let s23 = &s[7];
        assert_eq!(s23.estimated.len(), 2);
        assert!(s23.height_m > 1.5 && s23.height_m < 1.7, "{}", s23.height_m);
        assert!(s23.stride_time_s > 1.3 && s23.stride_time_s < 1.45);
        assert_eq!((s23.mass_kg, s23.belt_speed_m_s), (44.9, 0.61));
        // Each subject carries its own gait reference, fitted to its own curves.
        for x in &s {
            let r: crate::model::gait::GaitCoefficients =
                serde_json::from_value(x.reference.clone()).unwrap();
            let id = &x.label["fukuchi_S".len()..];
            assert!(
                r.provenance[0].contains(&format!("WBDS{id}")),
                "{}",
                x.label
            );
        }
        assert_ne!(s[0].reference, s[1].reference);
        // Every stride time is that of slow walking (cadence 75–88 steps/min).
        assert!(s
            .iter()
            .all(|x| x.stride_time_s > 1.35 && x.stride_time_s < 1.6));
    }
}
