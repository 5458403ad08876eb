//! The sweep spec (a strict JSON object) and its grid: subjects × rod counts × abilities ×
//! seeds, each an [`OptimizeJob`] named by the SHA-256 of its canonical JSON.
//!
//! ```json
//! {"name": "cohort", "abilities": [0, 0.1, 0.2], "subjects": ["fukuchi", {"label": "p1",
//!  "mass_kg": 80, "height_m": 1.8}], "seeds": [1, 2, 3], "budget": 100000,
//!  "objective": {"cycles": 1}, "pins": {"f_g": 206}, "cmaes": {"restart": "bipop"},
//!  "case": {"harmonics": 8}, "start": "table2", "stability_cycles": 10, "rods": [1, 6, 8],
//!  "check_subjects": "fukuchi"}
//! ```
//!
//! `rods` (optional) is an axis of rod counts: each job's `rods` (the start design's first n
//! rods, padded with inactive ones; each rod in Table 1's box), part of the job and so of its
//! hash; its name gets `_r<n>`. Without it the jobs have the start design's count and are
//! written (and hashed) as before the axis existed.
//!
//! `objective`, `pins` and `cmaes` are copied verbatim into every job (so the sweep follows the
//! job file's own spelling of them); `budget` is the jobs' `cmaes.max_evals` and `seeds` their
//! `cmaes.seed`. `check_subjects` (copied too) checks each job's optimum on each subject of the
//! set, one device for many patients: how many stay stable, the worst ρ and RMS. A subject is `"fukuchi"` (the 8 subjects of the data) or an object: a `label`,
//! `Case` overrides laid over the spec's `case` (a setting of `case` that a subject list
//! overrides, such as the Fukuchi subjects' mass, height, stride time and speed, is refused,
//! never silently replaced), and optionally `reference`, a gait reference
//! file (the shape of `data/gait_reference.json`, relative to the spec's folder) loaded into the
//! job's `case.reference` (a file written by `pelvic-assist gait --out` also gives the
//! trial's stride time and speed, unless the subject sets them).

use std::collections::BTreeSet;
use std::path::Path;

use pelvic_core::case::Case;
use pelvic_core::json;
use pelvic_core::optimize::job::OptimizeJob;
use pelvic_core::quantity::{self, Named, RunValue};
use serde::Deserialize;
use serde_json::{Map, Value};

use super::error::SweepError;
use super::fukuchi;
use super::hash::{canonical_json, sha256_hex};
use crate::error::Result;

/// Most jobs one sweep may hold (refused before any is built).
pub const MAX_JOBS: usize = 100_000;

/// The subject entry that expands to the 8 Fukuchi subjects.
pub const FUKUCHI: &str = "fukuchi";

/// A sweep spec file, as written.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SweepSpec {
    /// A label for the report.
    #[serde(default = "default_name")]
    pub name: String,
    /// Pelvic abilities a ∈ [0, 1] (fractions, not percent).
    pub abilities: Vec<f64>,
    /// `"fukuchi"` or `{"label": …, <Case overrides>, "reference": "gait.json"}` objects.
    pub subjects: Vec<Value>,
    /// One job per seed (the jobs' `cmaes.seed`); default `[1]`.
    #[serde(default = "default_seeds")]
    pub seeds: Vec<u64>,
    /// Evaluations per job (`cmaes.max_evals`); default the job's own.
    #[serde(default)]
    pub budget: Option<u64>,
    /// The jobs' `objective`, verbatim.
    #[serde(default)]
    pub objective: Option<Value>,
    /// The jobs' `pins`, verbatim (SI units).
    #[serde(default)]
    pub pins: Option<Value>,
    /// Further optimizer settings of every job (`cmaes`, verbatim, without `seed` and
    /// `max_evals`, which are `seeds` and `budget`).
    #[serde(default)]
    pub cmaes: Option<Map<String, Value>>,
    /// Case settings shared by every subject (a subject's own override them).
    #[serde(default)]
    pub case: Option<Map<String, Value>>,
    /// The jobs' start design (preset or design file).
    #[serde(default)]
    pub start: Option<String>,
    /// The jobs' stability cycles.
    #[serde(default)]
    pub stability_cycles: Option<usize>,
    /// Whether the jobs search a damper per rod (`c`, N·s/m; the job file's `dampers`).
    #[serde(default)]
    pub dampers: Option<bool>,
    /// Rod counts: one job per count (the jobs' `rods`); default the start design's count.
    #[serde(default)]
    pub rods: Option<Vec<usize>>,
    /// Check each job's optimum on each subject of a set (`"fukuchi"`; the job file's
    /// `check_subjects`): the summary's subjects columns.
    #[serde(default)]
    pub check_subjects: Option<Value>,
}

fn default_name() -> String {
    "sweep".into()
}

fn default_seeds() -> Vec<u64> {
    vec![1]
}

/// One subject of the grid.
#[derive(Clone, Debug)]
pub struct Subject {
    /// Its label (unique in the sweep).
    pub label: String,
    /// Its case (spec `case` + its overrides).
    pub case: Case,
    /// Values estimated rather than measured.
    pub notes: Vec<String>,
}

/// One job of the grid.
#[derive(Clone, Debug)]
pub struct PlannedJob {
    /// SHA-256 of `canonical` (64 hex digits): the name of its job and result files.
    pub hash: String,
    /// The subject's label.
    pub subject: String,
    /// Pelvic ability.
    pub ability: f64,
    /// Seed.
    pub seed: u64,
    /// Rods of the job's design (its `rods`, else the start design's count).
    pub rods: usize,
    /// The job.
    pub job: OptimizeJob,
    /// The job's canonical JSON (the bytes of `jobs/<hash>.json`).
    pub canonical: String,
}

/// The expanded sweep.
#[derive(Clone, Debug)]
pub struct Plan {
    /// The spec's name.
    pub name: String,
    /// The subjects, in the spec's order.
    pub subjects: Vec<Subject>,
    /// The abilities, in the spec's order.
    pub abilities: Vec<f64>,
    /// The seeds.
    pub seeds: Vec<u64>,
    /// The rod counts of the spec's `rods` axis, in its order (empty without the axis).
    pub rods: Vec<usize>,
    /// Every job: subject-major, then rod count, then ability, then seed.
    pub jobs: Vec<PlannedJob>,
}

impl SweepSpec {
    /// Parse a spec strictly (unknown keys and keys given twice refused with their path).
    pub fn from_json(text: &str) -> std::result::Result<SweepSpec, json::JsonError> {
        json::from_str_strict(text)
    }
}

/// Refuse an empty list or a value given twice (sorted, so long lists stay cheap).
fn distinct<T: PartialOrd + std::fmt::Debug>(what: &str, v: &[T]) -> Result<()> {
    if v.is_empty() {
        return Err(SweepError::Spec(format!("`{what}` is empty")).into());
    }
    let mut sorted: Vec<&T> = v.iter().collect();
    sorted.sort_by(|a, b| a.partial_cmp(b).unwrap_or(std::cmp::Ordering::Equal));
    if let Some(w) = sorted.windows(2).find(|w| w[0] == w[1]) {
        return Err(SweepError::Spec(format!("`{what}`: {:?} given twice", w[0])).into());
    }
    Ok(())
}

/// A subject object's case: `base` with its overrides, and its gait reference loaded from a
/// file relative to `dir`.
fn subject_case(
    label: &str,
    base: &Map<String, Value>,
    overrides: Map<String, Value>,
    reference: Option<&str>,
    dir: &Path,
) -> Result<Case> {
    let mut case = base.clone();
    let mut reference_value = None;
    if let Some(file) = reference {
        let path = dir.join(file);
        let err = |message: String| SweepError::ReferenceFile {
            label: label.into(),
            path: path.clone(),
            message,
        };
        let text = atomic_file::read_text_bounded(&path, crate::files::JSON_CAP_BYTES)
            .map_err(|e| err(e.to_string()))?;
        let value: Value = serde_json::from_str(&text).map_err(|e| err(e.to_string()))?;
        let Value::Object(mut object) = value else {
            return Err(err("not a JSON object".into()).into());
        };
        // A file written by `pelvic-assist gait --out`: its reference, and the trial's stride
        // time and speed unless the subject sets them. Else a bare reference (the shape of
        // `data/gait_reference.json`).
        match object.remove("reference") {
            Some(inner) => {
                for key in ["stride_time_s", "belt_speed_m_s"] {
                    if let Some(v) = object.remove(key) {
                        // The subject's own setting wins; the spec's `case` would be silently
                        // overridden by the file's: refused, naming it.
                        if base.contains_key(key) && !overrides.contains_key(key) {
                            return Err(err(format!(
                                "it sets {key} (the trial's), which overrides `case.{key}`: remove it from `case`, or set it on the subject"
                            ))
                            .into());
                        }
                        case.insert(key.into(), v);
                    }
                }
                reference_value = Some(inner);
            }
            None => reference_value = Some(Value::Object(object)),
        }
    }
    case.extend(overrides);
    if let Some(value) = reference_value {
        case.insert("reference".into(), value);
    }
    let text = Value::Object(case).to_string();
    json::from_str_strict::<Case>(&text).map_err(|source| {
        SweepError::Subject {
            label: label.into(),
            source,
        }
        .into()
    })
}

/// The subjects of the spec (`dir`: the spec's folder, for reference files).
fn subjects(spec: &SweepSpec, dir: &Path) -> Result<Vec<Subject>> {
    let base = spec.case.clone().unwrap_or_default();
    let mut out = Vec::new();
    for (i, entry) in spec.subjects.iter().enumerate() {
        match entry {
            Value::String(s) if s == FUKUCHI => {
                for f in fukuchi::subjects()? {
                    let overrides = f.case_overrides();
                    // A setting of `case` that every Fukuchi subject sets for itself would be
                    // silently overridden: refused, naming it.
                    if let Some(key) = overrides.keys().find(|k| base.contains_key(*k)) {
                        let mut own: Vec<&str> = overrides.keys().map(String::as_str).collect();
                        own.sort_unstable();
                        return Err(SweepError::Spec(format!(
                            "`case.{key}`: the \"{FUKUCHI}\" subjects set their own {} (subject {}); remove it from `case`, or list the subjects as objects",
                            own.join(", "),
                            f.label
                        ))
                        .into());
                    }
                    let case = subject_case(&f.label, &base, overrides, None, dir)?;
                    out.push(Subject {
                        label: f.label,
                        case,
                        notes: f
                            .estimated
                            .iter()
                            .map(|s| format!("{s} estimated"))
                            .collect(),
                    });
                }
            }
            Value::Object(m) => {
                let mut m = m.clone();
                let label = match m.remove("label") {
                    Some(Value::String(l)) if !l.is_empty() => l,
                    _ => {
                        return Err(SweepError::Spec(format!(
                            "`subjects[{i}]`: a subject object needs a `label` (a non-empty string)"
                        ))
                        .into())
                    }
                };
                let reference = match m.remove("reference") {
                    None => None,
                    Some(Value::String(r)) => Some(r),
                    Some(_) => {
                        return Err(SweepError::Spec(format!(
                            "`subjects[{i}].reference`: expected a file name"
                        ))
                        .into())
                    }
                };
                let case = subject_case(&label, &base, m, reference.as_deref(), dir)?;
                out.push(Subject {
                    label,
                    case,
                    notes: Vec::new(),
                });
            }
            other => {
                return Err(SweepError::Spec(format!(
                    "`subjects[{i}]`: expected \"{FUKUCHI}\" or a subject object, found {other}"
                ))
                .into())
            }
        }
    }
    let labels: Vec<&str> = out.iter().map(|s| s.label.as_str()).collect();
    distinct("subjects", &labels)?;
    if let Some(l) = labels.iter().find(|l| {
        !l.chars()
            .all(|c| c.is_ascii_alphanumeric() || matches!(c, '_' | '-' | '.'))
    }) {
        return Err(SweepError::Spec(format!(
            "subject label `{l}`: use letters, digits, `_`, `-` and `.` only (it names jobs and CSV rows)"
        ))
        .into());
    }
    Ok(out)
}

/// A job's name: `<subject>_a<ability %>_s<seed>`, with a rods axis
/// `<subject>_r<rods>_a<ability %>_s<seed>`.
fn job_name(subject: &str, rods: Option<usize>, ability: f64, seed: u64) -> String {
    let pct = format!("{:.1}", 100.0 * ability);
    let pct = pct.strip_suffix(".0").unwrap_or(&pct);
    match rods {
        Some(n) => format!("{subject}_r{n}_a{pct}_s{seed}"),
        None => format!("{subject}_a{pct}_s{seed}"),
    }
}

/// A job's canonical JSON (every field, keys sorted, no whitespace) and its SHA-256 (64 hex
/// digits): the name of its job and result files.
pub fn job_hash(job: &OptimizeJob) -> Result<(String, String)> {
    let value = serde_json::to_value(job).map_err(crate::Error::json("jobs/"))?;
    let canonical = canonical_json(&value);
    let hash = sha256_hex(canonical.as_bytes());
    Ok((canonical, hash))
}

/// Expand `spec` (read from a file in folder `dir`) into its jobs, each parsed and validated
/// as `optimize --job` would, before any work.
pub fn expand(spec: &SweepSpec, dir: &Path) -> Result<Plan> {
    distinct("abilities", &spec.abilities)?;
    distinct("seeds", &spec.seeds)?;
    let rod_axis: Vec<Option<usize>> = match &spec.rods {
        None => vec![None],
        Some(r) => {
            distinct("rods", r)?;
            for &n in r {
                quantity::check_count(Named::Run(RunValue::Rods), n as u64)
                    .map_err(|e| SweepError::Spec(format!("`rods`: {e}")))?;
            }
            r.iter().copied().map(Some).collect()
        }
    };
    if spec.subjects.is_empty() {
        return Err(SweepError::Spec("`subjects` is empty".into()).into());
    }
    let fukuchi_count = fukuchi::subjects()?.len();
    if let Some(c) = &spec.cmaes {
        for key in ["seed", "max_evals"] {
            if c.contains_key(key) {
                return Err(SweepError::Spec(format!(
                    "`cmaes.{key}`: give it as `{}`",
                    if key == "seed" { "seeds" } else { "budget" }
                ))
                .into());
            }
        }
    }
    let subject_count: usize = spec
        .subjects
        .iter()
        .map(|s| {
            if s.as_str() == Some(FUKUCHI) {
                fukuchi_count
            } else {
                1
            }
        })
        .sum();
    let count = subject_count
        .saturating_mul(rod_axis.len())
        .saturating_mul(spec.abilities.len())
        .saturating_mul(spec.seeds.len());
    if count > MAX_JOBS {
        return Err(SweepError::Spec(format!(
            "{count} jobs ({subject_count} subjects × {} rod counts × {} abilities × {} seeds): at most {MAX_JOBS} per sweep",
            rod_axis.len(),
            spec.abilities.len(),
            spec.seeds.len()
        ))
        .into());
    }
    let subjects = subjects(spec, dir)?;
    let mut jobs = Vec::with_capacity(count);
    let mut hashes = BTreeSet::new();
    for s in &subjects {
        let case = serde_json::to_value(&s.case).map_err(crate::Error::json(dir))?;
        for &rods in &rod_axis {
            for &ability in &spec.abilities {
                for &seed in &spec.seeds {
                    let name = job_name(&s.label, rods, ability, seed);
                    let mut job = Map::new();
                    job.insert("name".into(), name.clone().into());
                    job.insert("case".into(), case.clone());
                    job.insert("ability".into(), ability.into());
                    let mut cmaes = spec.cmaes.clone().unwrap_or_default();
                    cmaes.insert("seed".into(), seed.into());
                    if let Some(b) = spec.budget {
                        cmaes.insert("max_evals".into(), b.into());
                    }
                    job.insert("cmaes".into(), Value::Object(cmaes));
                    let verbatim = [
                        ("objective", spec.objective.clone()),
                        ("pins", spec.pins.clone()),
                        ("start", spec.start.clone().map(Value::from)),
                        ("stability_cycles", spec.stability_cycles.map(Value::from)),
                        ("dampers", spec.dampers.map(Value::from)),
                        ("rods", rods.map(Value::from)),
                        ("check_subjects", spec.check_subjects.clone()),
                    ];
                    for (key, value) in verbatim {
                        if let Some(v) = value {
                            job.insert(key.into(), v);
                        }
                    }
                    let job = OptimizeJob::from_json(&Value::Object(job).to_string()).map_err(
                        |source| SweepError::Job {
                            name: name.clone(),
                            source,
                        },
                    )?;
                    // Completely, as `optimize --job` does (pins, start, reference, case), so a
                    // sweep refuses a bad job before it writes any file.
                    job.check().map_err(|source| SweepError::Checked {
                        name: name.clone(),
                        source: Box::new(source),
                    })?;
                    let (canonical, hash) = job_hash(&job)?;
                    hashes.insert(hash.clone());
                    let rods = match job.rods {
                        Some(n) => n,
                        None => job.start_design().map(|d| d.rods.len()).map_err(|source| {
                            SweepError::Checked {
                                name: name.clone(),
                                source: Box::new(source),
                            }
                        })?,
                    };
                    jobs.push(PlannedJob {
                        hash,
                        subject: s.label.clone(),
                        ability,
                        seed,
                        rods,
                        job,
                        canonical,
                    });
                }
            }
        }
    }
    debug_assert_eq!(
        hashes.len(),
        jobs.len(),
        "distinct grid points, distinct jobs"
    );
    Ok(Plan {
        name: spec.name.clone(),
        subjects,
        abilities: spec.abilities.clone(),
        seeds: spec.seeds.clone(),
        rods: spec.rods.clone().unwrap_or_default(),
        jobs,
    })
}
