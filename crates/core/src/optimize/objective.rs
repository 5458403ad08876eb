//! Which objective a design search minimizes (`paper | periodic | stable`), its job-file
//! spelling, and the tiers of the stable-design objective (docs/MODEL.md §9.3).
//!
//! Job file: `"objective": {"kind": "stable", "rho_max": 0.8}`, `{"kind": "periodic",
//! "cycles": 5}`, `{"kind": "paper"}` (the default; `cycles` > 1 averages the paper's cost over
//! several cycles). The old spelling `"periodic": true` still reads as `"kind": "periodic"`;
//! beside another kind it is refused. `{"kind": "stable", "robust": {"subjects": "fukuchi"}}`
//! scores the stable objective on the worst subject of the set (`optimize::robust`); `robust`
//! lives inside `objective` because it changes what the objective measures, not the job, and
//! it is refused beside any kind but `stable`.

use serde::{Deserialize, Serialize};

pub use crate::optimize::robust::RobustSpec;

/// The objective kinds.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum ObjectiveKind {
    /// The paper's f over `cycles` cycles from the reference start (docs/MODEL.md §6).
    #[default]
    Paper,
    /// The paper's f over `cycles` cycles plus a cycle-to-cycle mismatch penalty:
    /// T·Σ_j (|Δq_j|/d_j)^n_j + T·Σ_j (|Δq̇_j|·T/(2π)/d_j)^n_j, Δ the state change over the last
    /// cycle (for one cycle: against the reference start, itself periodic). It prices a
    /// mismatch like a constant tracking error of that size over a cycle.
    Periodic,
    /// Tracking on the periodic gait, priced so that a Floquet radius above `rho_max` costs
    /// more than any tracking error (docs/MODEL.md §9.3, tiers in [`StableTier`]).
    Stable,
}

/// The names of the kinds, as the job file and the command line spell them.
pub const OBJECTIVE_KINDS: [&str; 3] = ["paper", "periodic", "stable"];

impl std::str::FromStr for ObjectiveKind {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, String> {
        match s {
            "paper" => Ok(ObjectiveKind::Paper),
            "periodic" => Ok(ObjectiveKind::Periodic),
            "stable" => Ok(ObjectiveKind::Stable),
            other => Err(format!(
                "unknown objective `{other}` (the objectives are {})",
                OBJECTIVE_KINDS.join(", ")
            )),
        }
    }
}

/// The default margin ρ_max of the stable objective.
pub const DEFAULT_RHO_MAX: f64 = 0.8;

/// Which objective to minimize.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(try_from = "ObjectiveFile")]
pub struct ObjectiveSpec {
    /// Paper, periodic or stable.
    pub kind: ObjectiveKind,
    /// Cycles simulated per evaluation by the paper's and the periodic objective (1 = the
    /// paper's); with more, the tracking cost per cycle. The stable objective ignores it.
    pub cycles: usize,
    /// The stable objective's margin on the Floquet radius: a periodic gait with ρ ≤ rho_max
    /// and any tracking beats every gait with ρ > rho_max.
    pub rho_max: f64,
    /// The stable objective on the worst subject of a set instead of the mean gait
    /// (`optimize::robust`); `None`: the job's own case. Absent from the JSON when `None`, so
    /// the files (and a sweep's job hashes) of every other objective are unchanged.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub robust: Option<RobustSpec>,
    /// The stable objective's orbit searches start at the previous generation's best gait
    /// (its x* and DP) once that gait is stable within the margin, and from the reference
    /// start only when none is found from there (`periodic::WarmStart`; default `false`: every
    /// search starts at the reference). Measured on a 30 000-evaluation job with dampers: a
    /// quarter fewer cycles per evaluation, 99.9 % of the candidates scored the same (README:
    /// Speed). Absent from the JSON when `false`, so other jobs' files and hashes are unchanged.
    #[serde(skip_serializing_if = "std::ops::Not::not")]
    pub warm_start: bool,
}

impl Default for ObjectiveSpec {
    fn default() -> Self {
        ObjectiveSpec {
            kind: ObjectiveKind::Paper,
            cycles: 1,
            rho_max: DEFAULT_RHO_MAX,
            robust: None,
            warm_start: false,
        }
    }
}

impl ObjectiveSpec {
    /// The objective `kind` with the defaults otherwise.
    pub fn of(kind: ObjectiveKind) -> Self {
        ObjectiveSpec {
            kind,
            ..ObjectiveSpec::default()
        }
    }

    /// Whether the options go together, in words when they do not: `robust` and
    /// `warm_start` belong to the stable objective, and a warm start to the job's own case
    /// (each subject of `robust` has its own gait).
    pub fn check(&self) -> Result<(), String> {
        let kind = OBJECTIVE_KINDS[self.kind as usize];
        if self.robust.is_some() && self.kind != ObjectiveKind::Stable {
            return Err(format!(
                "`robust` scores the stable objective on the worst subject: it needs `kind: \
                 \"stable\"`, not `\"{kind}\"`"
            ));
        }
        if self.warm_start && self.kind != ObjectiveKind::Stable {
            return Err(format!(
                "`warm_start` starts the stable objective's orbit searches at the last \
                 generation's best gait: it needs `kind: \"stable\"`, not `\"{kind}\"`"
            ));
        }
        if self.warm_start && self.robust.is_some() {
            return Err(
                "`warm_start` and `robust` do not go together: each subject of the \
                        robust objective has its own gait"
                    .into(),
            );
        }
        Ok(())
    }
}

/// The job-file form: every field optional, the old `periodic` flag accepted.
#[derive(Deserialize)]
#[serde(default, deny_unknown_fields)]
struct ObjectiveFile {
    kind: Option<ObjectiveKind>,
    cycles: usize,
    rho_max: f64,
    periodic: Option<bool>,
    robust: Option<RobustSpec>,
    warm_start: bool,
}

impl Default for ObjectiveFile {
    fn default() -> Self {
        let d = ObjectiveSpec::default();
        ObjectiveFile {
            kind: None,
            cycles: d.cycles,
            rho_max: d.rho_max,
            periodic: None,
            robust: None,
            warm_start: d.warm_start,
        }
    }
}

impl TryFrom<ObjectiveFile> for ObjectiveSpec {
    type Error = String;
    fn try_from(f: ObjectiveFile) -> Result<Self, String> {
        let kind = match (f.kind, f.periodic) {
            (Some(k), None) => k,
            (None, None) | (None, Some(false)) => ObjectiveKind::Paper,
            (None, Some(true)) | (Some(ObjectiveKind::Periodic), Some(true)) => {
                ObjectiveKind::Periodic
            }
            (Some(k), Some(p)) => {
                return Err(format!(
                    "`periodic: {p}` (the old spelling of `kind: \"periodic\"`) beside `kind: \
                     \"{}\"`: give `kind` alone",
                    OBJECTIVE_KINDS[k as usize]
                ))
            }
        };
        let spec = ObjectiveSpec {
            kind,
            cycles: f.cycles,
            rho_max: f.rho_max,
            robust: f.robust,
            warm_start: f.warm_start,
        };
        spec.check()?;
        Ok(spec)
    }
}

/// Where a design falls in the stable objective (docs/MODEL.md §9.3), best tier first. With J_cap
/// the largest cost of a run inside the divergence limit (docs/MODEL.md §6):
///
/// | tier | cost | slope inside the tier |
/// |---|---|---|
/// | stable with margin (ρ ≤ ρ_max) | f on the periodic gait, ∈ [0, J_cap] | tracking |
/// | unstable (ρ > ρ_max) | J_cap·(2 − ρ_max/ρ) ∈ (J_cap, 2 J_cap) | ρ |
/// | no periodic gait | J_cap·(3 − 1/(1 + r)) ∈ [2 J_cap, 3 J_cap) | r = smallest \|P(x) − x\| seen |
/// | diverged (the cycle from the reference start fails) | J_cap·(4 − t_fail/T) ∈ [3 J_cap, 4 J_cap] | t_fail |
/// | refused (keep-out) | J_cap·(5 + violation/r_keep) | violation |
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum StableTier {
    /// A periodic gait with ρ ≤ ρ_max; its tracking cost f (one cycle from x*).
    Stable {
        /// f over one cycle from x*.
        tracking: f64,
    },
    /// A periodic gait with ρ > ρ_max.
    Unstable {
        /// Its Floquet radius.
        rho: f64,
    },
    /// No periodic gait found.
    NoOrbit {
        /// The smallest |P(x) − x| met (rad, rad/s).
        smallest_residual: f64,
    },
    /// The cycle from the reference start fails at `t_fail_s` (from t0).
    Diverged {
        /// Time of the failure after the start (s).
        t_fail_s: f64,
    },
}

impl StableTier {
    /// The cost of the tier (see the table), for J_cap `j_cap`, margin `rho_max` and stride
    /// time `period_s`.
    pub fn cost(&self, j_cap: f64, rho_max: f64, period_s: f64) -> f64 {
        match *self {
            StableTier::Stable { tracking } => tracking.clamp(0.0, j_cap),
            StableTier::Unstable { rho } => j_cap * (2.0 - (rho_max / rho).min(1.0)),
            StableTier::NoOrbit { smallest_residual } => {
                let r = if smallest_residual.is_finite() {
                    smallest_residual.max(0.0)
                } else {
                    f64::INFINITY
                };
                j_cap * (3.0 - 1.0 / (1.0 + r))
            }
            StableTier::Diverged { t_fail_s } => {
                j_cap * (4.0 - (t_fail_s / period_s).clamp(0.0, 1.0))
            }
        }
    }
}

/// The refusal cost of the stable objective's tiers (above every diverged run).
pub const STABLE_REFUSED_OFFSET: f64 = 5.0;
