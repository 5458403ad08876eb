//! The robust stable objective (docs/MODEL.md §9.3, "One device, many patients"): the stable
//! objective scored on the worst subject of a set instead of the mean gait. Job file:
//! `"objective": {"kind": "stable", "robust": {"subjects": "fukuchi"}}`.
//!
//! A design's cost is J_cap · max_s c_s / J_cap,s: c_s its stable-objective cost
//! ([`StableTier`](crate::optimize::objective::StableTier)) on subject s's own case (gait
//! reference, mass, height, speed, stride time; [`crate::subjects`]) with the support at the
//! design's fraction of that subject's body weight, J_cap,s that case's J_cap and J_cap the base
//! case's. Each subject's cost is thus measured in its own J_cap (which depends on its gait), so
//! the tiers keep their meaning: below J_cap every subject has a gait with ρ ≤ ρ_max and the cost
//! is the worst tracking; in (J_cap, 2 J_cap) some subject's gait is unstable, the cost rising
//! with its radius; and so on. The evaluation returned is the worst subject's (its summary,
//! gait and tier), with that cost. Subjects are evaluated one after the other inside one
//! evaluation, so the results do not depend on the thread count.

use std::sync::Arc;

use serde::{Deserialize, Serialize};

use crate::case::Case;
use crate::model::{Design, ModelError};
use crate::optimize::objective::{ObjectiveKind, ObjectiveSpec, STABLE_REFUSED_OFFSET};
use crate::optimize::problem::{DesignProblem, Evaluation};
use crate::sim::{SimContext, Simulator};
use crate::subjects::SubjectSet;

/// The job file's `"robust"` object inside `"objective"`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RobustSpec {
    /// The subjects whose worst case is scored (`"fukuchi"`).
    pub subjects: SubjectSet,
}

/// One subject of a robust problem: its problem (the base problem on its context) and scales.
#[derive(Clone, Debug)]
struct SubjectProblem {
    /// `fukuchi_S07`, …
    label: String,
    /// The base problem with this subject's context and the plain stable objective.
    problem: DesignProblem,
    /// This subject's body weight over the base case's (the support's scale).
    bw_ratio: f64,
    /// J_cap of the base case over this subject's (the cost's scale).
    cost_scale: f64,
}

/// The subjects of a robust problem, built once per job.
#[derive(Clone, Debug)]
pub struct SubjectCases {
    /// Which set.
    pub set: SubjectSet,
    subjects: Vec<SubjectProblem>,
}

impl SubjectCases {
    /// The subjects' labels, in order.
    pub fn labels(&self) -> Vec<&str> {
        self.subjects.iter().map(|s| s.label.as_str()).collect()
    }

    /// The robust evaluation of `design` (already past the keep-out) for the base problem
    /// `base`: the worst subject's stable evaluation, its cost as the module says.
    pub(crate) fn evaluate(&self, base: &DesignProblem, design: &Design) -> Evaluation {
        let mut worst: Option<Evaluation> = None;
        for s in &self.subjects {
            let mut d = design.clone();
            d.f_g_n = design.f_g_n * s.bw_ratio;
            let Ok(sim) = Simulator::new(s.problem.ctx.clone(), &d, base.ability, 0.0) else {
                return Evaluation {
                    objective: base.ctx.j_cap * (STABLE_REFUSED_OFFSET + 1.0),
                    summary: None,
                    periodic_penalty: 0.0,
                    gait: None,
                    tier: None,
                    search_level: None,
                };
            };
            let mut e = s.problem.evaluate_stable(&d, sim, None);
            e.objective *= s.cost_scale;
            // The first of equal costs stays: the same subject whatever the order of ties.
            if worst.as_ref().is_none_or(|w| e.objective > w.objective) {
                worst = Some(e);
            }
        }
        worst.unwrap_or_else(|| Evaluation {
            objective: base.ctx.j_cap * (STABLE_REFUSED_OFFSET + 1.0),
            summary: None,
            periodic_penalty: 0.0,
            gait: None,
            tier: None,
            search_level: None,
        })
    }
}

impl DesignProblem {
    /// The problem of a job: [`DesignProblem::with_dampers`] on `ctx` (the context of `case`),
    /// and with a robust objective the subjects' problems over `case` (their integrator and
    /// options; the subject settings are each subject's own).
    pub fn for_case(
        case: &Case,
        ctx: Arc<SimContext>,
        ability: f64,
        spec: ObjectiveSpec,
        start: &Design,
        pins: &std::collections::BTreeMap<String, f64>,
        dampers: bool,
    ) -> Result<Self, ModelError> {
        let plain = ObjectiveSpec {
            robust: None,
            ..spec
        };
        let mut p = Self::with_dampers(ctx, ability, plain, start, pins, dampers)?;
        let Some(robust) = spec.robust else {
            return Ok(p);
        };
        if spec.kind != ObjectiveKind::Stable {
            return Err(ModelError::SubjectData {
                reason: "the robust objective scores the stable objective on the worst subject: \
                         it needs `kind: \"stable\"`"
                    .into(),
            });
        }
        let base_bw_n = p.ctx.model.body_weight_n();
        let mut subjects = Vec::new();
        for (label, c) in robust.subjects.cases(case)? {
            let ctx_s = c.context(true)?;
            subjects.push(SubjectProblem {
                label,
                bw_ratio: ctx_s.model.body_weight_n() / base_bw_n,
                cost_scale: p.ctx.j_cap / ctx_s.j_cap,
                problem: DesignProblem {
                    ctx: ctx_s,
                    ..p.clone()
                },
            });
        }
        if subjects.is_empty() {
            return Err(ModelError::SubjectData {
                reason: format!("the subject set `{}` has no subject", robust.subjects),
            });
        }
        p.spec = spec;
        p.subjects = Some(Arc::new(SubjectCases {
            set: robust.subjects,
            subjects,
        }));
        Ok(p)
    }
}
