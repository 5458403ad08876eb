//! The paper's cases ([`paper_cases`]): the abilities and supports of its Section V, with the
//! support the paper found for each (the report's comparison column).

use serde::{Deserialize, Serialize};

/// One paper case: a pelvic ability, with the support force free or pinned.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct PaperCase {
    /// File-name label (`ability60_support30`, …).
    pub name: String,
    /// Pelvic ability a ∈ [0, 1] (fraction of the desired hip torque the patient provides).
    pub ability: f64,
    /// Body-weight support f_g pinned as a fraction of the body weight (None: optimized).
    pub support_fixed_bw: Option<f64>,
    /// The paper's support found for this case, as a fraction of the body weight (None: not
    /// reported).
    pub paper_support_bw: Option<f64>,
}

impl PaperCase {
    /// The case's pinned design values: the support force f_g (N) when it is fixed, as a
    /// fraction `support_fixed_bw` of the body weight `body_weight_n` (N).
    pub fn pins(&self, body_weight_n: f64) -> std::collections::BTreeMap<String, f64> {
        self.support_fixed_bw
            .map(|f| ("f_g".to_string(), f * body_weight_n))
            .into_iter()
            .collect()
    }
}

/// The paper's cases, in its order.
pub fn paper_cases() -> Vec<PaperCase> {
    let c = |name: &str, a: f64, fixed: Option<f64>, paper: Option<f64>| PaperCase {
        name: name.into(),
        ability: a,
        support_fixed_bw: fixed,
        paper_support_bw: paper,
    };
    vec![
        c("ability30_free", 0.3, None, Some(0.76)),
        c("ability60_free", 0.6, None, Some(0.52)),
        c("ability90_free", 0.9, None, Some(0.14)),
        c("ability60_support30", 0.6, Some(0.30), Some(0.30)),
        c("ability0_free", 0.0, None, Some(0.98)),
    ]
}
