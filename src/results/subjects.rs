//! `subjects.json` beside a study's `study.json`: each damped stable optimum checked on each
//! subject of a set (`pelvic_core::analysis::subjects`), written by the study's last phase or by
//! `stability --subjects fukuchi --study DIR`, read by the report.

use pelvic_core::analysis::subjects::SubjectsSummary;
use pelvic_core::subjects::SubjectSet;
use serde::{Deserialize, Serialize};

/// The file's name in the study folder.
pub const SUBJECTS_FILE: &str = "subjects.json";

/// One optimum's check.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DesignSubjects {
    /// The optimum's job name (`ability30_free_stable_dampers_seed101`), its files' stem.
    pub name: String,
    /// Pelvic ability a ∈ [0, 1] of its case.
    pub ability: f64,
    /// Its support as a fraction of the study case's body weight.
    pub support_fraction_bw: f64,
    /// The check.
    pub check: SubjectsSummary,
}

/// The whole file.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct StudySubjects {
    /// The set checked.
    pub set: SubjectSet,
    /// Each damped stable optimum of the study, in the study's order.
    pub designs: Vec<DesignSubjects>,
}
