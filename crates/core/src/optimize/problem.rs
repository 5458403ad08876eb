//! The design-optimization problem: a design vector with pinned values removed, the keep-out
//! constraint, and the objective ([`ObjectiveSpec`]): the paper's of docs/MODEL.md §6 (one cycle or
//! N cycles), N cycles with a periodicity penalty, or the stable-design objective of §9.3.

use crate::analysis::periodic::{self, OrbitError, PeriodicGait};
use crate::model::device::{Design, KEEP_OUT_RADIUS_M};
use crate::model::error::ModelError;
use crate::optimize::objective::STABLE_REFUSED_OFFSET;
use crate::quantity::{self, DesignValue, Named, RodValue, RunValue};
use crate::sim::{RunSummary, SimContext, Simulator};
use nalgebra::Vector3;
use std::collections::BTreeMap;
use std::sync::Arc;

pub use crate::optimize::objective::{ObjectiveKind, ObjectiveSpec, StableTier};

/// Result of one evaluation.
#[derive(Clone, Debug)]
pub struct Evaluation {
    /// The objective (docs/MODEL.md §6, plus the periodicity penalty if asked); infeasible designs
    /// cost more than any simulated one.
    pub objective: f64,
    /// The simulation summary (`None` for designs refused before simulating).
    pub summary: Option<RunSummary>,
    /// The periodicity penalty included in `objective`.
    pub periodic_penalty: f64,
    /// The stable objective's periodic gait (`None` for the other objectives, or without one).
    pub gait: Option<PeriodicGait>,
    /// The stable objective's tier (`None` for the other objectives).
    pub tier: Option<StableTier>,
    /// The search step it was simulated at: the index into the problem's
    /// [`DesignProblem::search_ctxs`] (0 the largest step); `None` at the case's step, and
    /// for designs refused before simulating.
    pub search_level: Option<usize>,
}

/// A design problem: which values are free, their bounds, and how a design is scored.
#[derive(Clone, Debug)]
pub struct DesignProblem {
    /// The simulation context (model, integrator, table).
    pub ctx: Arc<SimContext>,
    /// Pelvic ability a ∈ [0, 1].
    pub ability: f64,
    /// Objective settings.
    pub spec: ObjectiveSpec,
    /// Number of rods.
    pub rods: usize,
    /// Indices (into the full design vector) of the free values.
    pub free: Vec<usize>,
    /// Full design vector: pinned values and the start of the free ones.
    pub base: Vec<f64>,
    /// Bounds of the full vector.
    pub lower: Vec<f64>,
    /// Upper bounds of the full vector.
    pub upper: Vec<f64>,
    /// The robust objective's subjects (`optimize::robust`; built by
    /// [`DesignProblem::for_case`]); `None` for every other objective.
    pub subjects: Option<Arc<crate::optimize::robust::SubjectCases>>,
    /// The search steps' contexts ([`DesignProblem::with_search_steps`]), largest step first:
    /// the same model at larger integrator steps; each candidate runs at the first that
    /// resolves it ([`SEARCH_MAX_H_RATE`]), else at `ctx`'s step. Empty: every candidate at
    /// `ctx`'s step.
    pub search_ctxs: Vec<Arc<SimContext>>,
}

/// The largest h·|λ|_bound at which a candidate runs at the search step
/// ([`DesignProblem::with_search_step`]), with h the search step (s) and |λ|_bound the bound on
/// its fastest linear rate (1/s, `Simulator::fastest_rate_bound_per_s`, 1.0–1.4× above the
/// largest |λ| on the study's optima): 2. RK4 is stable to |hλ| ≈ 2.8. Measured at a search
/// step of 14.4 ms (twice the default) on 577 designs around the study's 15 damped stable
/// optima (each free value moved by up to a quarter of its box), the stable objective at the
/// two steps: below h·|λ|_bound = 2.5 the same tier for every design, the objective within
/// 3.6e-4 relative (1.6e-3 for diverged runs, whose failure time moves) and ρ within 1e-4;
/// from 2.5 on, tiers flip and costs differ by orders of magnitude. On the 20 stable optima
/// themselves: ρ within 1e-4 wherever admitted; the one refused (h·|λ|_bound 4.1) has ρ
/// 0.3296 against 0.3423 at 7.2 ms, and at 18 ms it diverges.
pub const SEARCH_MAX_H_RATE: f64 = 2.0;

impl DesignProblem {
    /// A damper-free problem ([`DesignProblem::with_dampers`] with `dampers` false): the
    /// paper's 9n + 1 values are searched.
    pub fn new(
        ctx: Arc<SimContext>,
        ability: f64,
        spec: ObjectiveSpec,
        start: &Design,
        pins: &BTreeMap<String, f64>,
    ) -> Result<Self, ModelError> {
        Self::with_dampers(ctx, ability, spec, start, pins, false)
    }

    /// A problem starting from `start`, with the values named in `pins` (`rod1.k`, `f_g`, …)
    /// pinned. Pinned values are checked against their bounds. Without `dampers` every damper
    /// coefficient stays at the start's value (0 for the paper's device) and the search runs
    /// over the paper's 9n + 1 values in their order, exactly as before dampers existed.
    pub fn with_dampers(
        ctx: Arc<SimContext>,
        ability: f64,
        spec: ObjectiveSpec,
        start: &Design,
        pins: &BTreeMap<String, f64>,
        dampers: bool,
    ) -> Result<Self, ModelError> {
        if spec.robust.is_some() {
            return Err(ModelError::SubjectData {
                reason: "the robust objective needs its subjects' base case: build the problem \
                         with DesignProblem::for_case"
                    .into(),
            });
        }
        quantity::check_admissible(Named::Ability, ability)?;
        quantity::check_count(Named::Run(RunValue::Cycles), spec.cycles as u64)?;
        quantity::check_admissible(Named::Run(RunValue::RhoMax), spec.rho_max)?;
        let rods = start.rods.len();
        let bw = ctx.model.body_weight_n();
        let (lower, upper) = Design::bounds(rods, bw);
        let mut base = start.to_vec();
        // Clamp the start into the box (a start on the boundary is fine).
        for i in 0..base.len() {
            base[i] = base[i].clamp(lower[i], upper[i]);
        }
        let mut pinned = vec![false; base.len()];
        if !dampers {
            for r in 0..rods {
                pinned[DesignValue::Rod(r, RodValue::C).index(rods)] = true;
            }
        }
        for (name, &v) in pins {
            let q = DesignValue::parse(name, rods).ok_or_else(|| ModelError::InvalidParameter {
                name: name.clone(),
                value: v,
                reason: format!(
                    "no such design parameter (names are {} … {}, {})",
                    DesignValue::Rod(0, RodValue::Beta),
                    DesignValue::Rod(rods - 1, RodValue::C),
                    DesignValue::SupportForce
                ),
            })?;
            // A pinned value is part of the optimized design: inside the search box (Table 1).
            quantity::check(Named::Design(q), q.search(bw), v)?;
            let i = q.index(rods);
            base[i] = v;
            pinned[i] = true;
        }
        // An anchor whose both coordinates are pinned inside the keep-out can never be valid.
        for r in 0..rods {
            let (xi, yi) = (
                DesignValue::Rod(r, RodValue::XO).index(rods),
                DesignValue::Rod(r, RodValue::YO).index(rods),
            );
            if pinned[xi] && pinned[yi] {
                let radius_m = base[xi].hypot(base[yi]);
                if radius_m < KEEP_OUT_RADIUS_M {
                    return Err(ModelError::KeepOut {
                        rod: r + 1,
                        radius_m,
                        keep_out_m: KEEP_OUT_RADIUS_M,
                    });
                }
            }
        }
        let free = (0..base.len()).filter(|&i| !pinned[i]).collect();
        Ok(DesignProblem {
            ctx,
            ability,
            spec,
            rods,
            free,
            base,
            lower,
            upper,
            subjects: None,
            search_ctxs: Vec::new(),
        })
    }

    /// The problem with its candidates run at the larger step `search_ctx` (the same model
    /// and settings, another `max_step_s`) wherever that step resolves them: RK4 at the search
    /// step h on a candidate whose fastest-rate bound is |λ|_bound when h·|λ|_bound ≤
    /// [`SEARCH_MAX_H_RATE`], at `ctx`'s step otherwise (or when the bound cannot be taken).
    /// Its scores differ from `ctx`'s by the integrator's error at h (on the study's optima
    /// ≤ 6.4e-4 relative in the paper's objective at twice the default step): a job scores
    /// its optimum again at `ctx`'s step.
    pub fn with_search_step(self, search_ctx: Arc<SimContext>) -> Self {
        self.with_search_steps(vec![search_ctx])
    }

    /// [`DesignProblem::with_search_step`] with a ladder of search steps `search_ctxs`,
    /// largest step first: each candidate runs at the first step that resolves it
    /// (h·|λ|_bound ≤ [`SEARCH_MAX_H_RATE`], the bound taken once, at the largest step's
    /// instants), else at `ctx`'s step. A stiff candidate that the largest step does not
    /// resolve then still runs at an intermediate step rather than the case's.
    pub fn with_search_steps(self, search_ctxs: Vec<Arc<SimContext>>) -> Self {
        DesignProblem {
            search_ctxs,
            ..self
        }
    }

    /// The problem with every candidate at `ctx`'s step (its search steps removed).
    pub fn at_case_step(&self) -> Self {
        DesignProblem {
            search_ctxs: Vec::new(),
            ..self.clone()
        }
    }

    /// The search step `sim` runs at (its index in [`DesignProblem::search_ctxs`]), `None` at
    /// the case's.
    fn search_level(&self, sim: &Simulator) -> Option<usize> {
        self.search_ctxs
            .iter()
            .position(|c| Arc::ptr_eq(c, sim.context()))
    }

    /// The simulator of `design` at the reference start: at the largest search step that
    /// resolves the design ([`DesignProblem::with_search_steps`]), else at `ctx`'s step.
    fn simulator(&self, design: &Design) -> Result<Simulator, ModelError> {
        if let Some(coarsest) = self.search_ctxs.first() {
            let sim = Simulator::new(coarsest.clone(), design, self.ability, 0.0)?;
            if let Ok(rate) = sim.fastest_rate_bound_per_s() {
                let resolving = self
                    .search_ctxs
                    .iter()
                    .position(|c| crate::sim::step_resolves(c, rate, SEARCH_MAX_H_RATE));
                match resolving {
                    Some(0) => return Ok(sim),
                    Some(i) => {
                        let ctx = self.search_ctxs[i].clone();
                        return Simulator::new(ctx, design, self.ability, 0.0);
                    }
                    None => {}
                }
            }
        }
        Simulator::new(self.ctx.clone(), design, self.ability, 0.0)
    }

    /// Bounds of the free values.
    pub fn free_bounds(&self) -> (Vec<f64>, Vec<f64>) {
        (
            self.free.iter().map(|&i| self.lower[i]).collect(),
            self.free.iter().map(|&i| self.upper[i]).collect(),
        )
    }

    /// The start point in free coordinates.
    pub fn free_start(&self) -> Vec<f64> {
        self.free.iter().map(|&i| self.base[i]).collect()
    }

    /// Full design vector from free values.
    pub fn expand(&self, x: &[f64]) -> Vec<f64> {
        let mut v = self.base.clone();
        for (k, &i) in self.free.iter().enumerate() {
            v[i] = x[k];
        }
        v
    }

    /// The design of free values `x`.
    pub fn design(&self, x: &[f64]) -> Design {
        Design::from_slice(&self.expand(x)).expect("length is 10n + 1 by construction")
    }

    /// Total keep-out violation Σ max(0, r_keep − √(x_o² + y_o²)) (m) of a full vector.
    pub fn keep_out_violation(&self, full: &[f64]) -> f64 {
        (0..self.rods)
            .map(|r| {
                let (x, y) = (
                    full[DesignValue::Rod(r, RodValue::XO).index(self.rods)],
                    full[DesignValue::Rod(r, RodValue::YO).index(self.rods)],
                );
                (KEEP_OUT_RADIUS_M - x.hypot(y)).max(0.0)
            })
            .sum()
    }

    /// Whether free values `x` satisfy the keep-out (the box is the optimizer's business).
    pub fn feasible(&self, x: &[f64]) -> bool {
        self.keep_out_violation(&self.expand(x)) == 0.0
    }

    /// Score free values `x`. A design outside the keep-out costs J_cap·(3 + violation/r_keep),
    /// above every diverged run (≤ 2 J_cap), which costs more than every finished one.
    pub fn evaluate(&self, x: &[f64]) -> Evaluation {
        self.evaluate_warm(x, None)
    }

    /// [`DesignProblem::evaluate`], the stable objective's orbit search warm-started at
    /// `warm` (a state near the design's periodic gait, e.g. a nearby design's gait and its
    /// monodromy matrix): the search starts there, and from the reference start only when it
    /// finds no gait from it. A job uses it with [`ObjectiveSpec::warm_start`] (it can land on
    /// another gait than the reference start's search). The other objectives ignore it.
    pub fn evaluate_warm(&self, x: &[f64], warm: Option<&periodic::WarmStart>) -> Evaluation {
        let full = self.expand(x);
        let violation = self.keep_out_violation(&full);
        let offset = match self.spec.kind {
            ObjectiveKind::Stable => STABLE_REFUSED_OFFSET,
            _ => 3.0,
        };
        let refused = |extra: f64| Evaluation {
            objective: self.ctx.j_cap * (offset + extra),
            summary: None,
            periodic_penalty: 0.0,
            gait: None,
            tier: None,
            search_level: None,
        };
        if violation > 0.0 {
            return refused(violation / KEEP_OUT_RADIUS_M);
        }
        let design = match Design::from_slice(&full) {
            Ok(d) => d,
            Err(_) => return refused(1.0),
        };
        if let Some(subjects) = &self.subjects {
            return subjects.evaluate(self, &design);
        }
        let mut sim = match self.simulator(&design) {
            Ok(s) => s,
            Err(_) => return refused(1.0),
        };
        if self.spec.kind == ObjectiveKind::Stable {
            return self.evaluate_stable(&design, sim, warm);
        }
        let summary = sim.run_cycles(self.spec.cycles, None);
        let mut penalty = 0.0;
        if self.spec.kind == ObjectiveKind::Periodic && summary.failure.is_none() {
            penalty = self.periodic_penalty(&summary);
        }
        Evaluation {
            objective: summary.objective + penalty,
            summary: Some(summary),
            periodic_penalty: penalty,
            gait: None,
            tier: None,
            search_level: self.search_level(&sim),
        }
    }

    /// The stable-design objective (docs/MODEL.md §9.3; tiers in [`StableTier`]): the cycle from
    /// the reference start, the periodic gait (its search reuses that cycle, and starts at
    /// `warm` when given), its radius, tracking over one cycle from x* (the search's
    /// own last cycle there when it ended on x*). `sim` is the design's simulator at the
    /// reference start.
    pub(crate) fn evaluate_stable(
        &self,
        design: &Design,
        mut sim: Simulator,
        warm: Option<&periodic::WarmStart>,
    ) -> Evaluation {
        // The candidate's context: the search step's or the case's (`simulator`); the
        // same model, period and J_cap.
        let ctx = sim.context().clone();
        let search_level = self.search_level(&sim);
        let period = ctx.model.period();
        let (j_cap, rho_max) = (ctx.j_cap, self.spec.rho_max);
        let mut from_x = sim.clone();
        let first = sim.run_cycles(1, None);
        let done = |tier: StableTier, summary: RunSummary, gait: Option<PeriodicGait>| Evaluation {
            objective: tier.cost(j_cap, rho_max, period),
            summary: Some(summary),
            periodic_penalty: 0.0,
            gait,
            tier: Some(tier),
            search_level,
        };
        if first.failure.is_some() {
            let tier = StableTier::Diverged {
                t_fail_s: first.duration_s,
            };
            return done(tier, first, None);
        }
        let no_orbit = StableTier::NoOrbit {
            smallest_residual: f64::INFINITY,
        };
        let Ok(map) = periodic::CycleMap::new(&ctx, design, self.ability) else {
            return done(no_orbit, first, None);
        };
        let start = periodic::SearchStart {
            reference_image: Some(first.final_state),
            warm: warm.cloned(),
            shortcut: Some(periodic::TierShortcut::objective(rho_max)),
        };
        let gait = match periodic::find_from(&map, &start) {
            Ok(g) => g,
            Err(OrbitError::NotFound {
                smallest_residual, ..
            }) => return done(StableTier::NoOrbit { smallest_residual }, first, None),
            Err(_) => return done(no_orbit, first, None),
        };
        if gait.spectral_radius > rho_max {
            let tier = StableTier::Unstable {
                rho: gait.spectral_radius,
            };
            return done(tier, first, Some(gait));
        }
        let x = &gait.state;
        let on_gait = map.last_run_from(x).unwrap_or_else(|| {
            from_x.set_state(
                Vector3::new(x[0], x[1], x[2]),
                Vector3::new(x[3], x[4], x[5]),
            );
            from_x.run_cycles(1, None)
        });
        let tier = match on_gait.failure {
            None => StableTier::Stable {
                tracking: on_gait.objective,
            },
            Some(_) => StableTier::NoOrbit {
                smallest_residual: gait.residual,
            },
        };
        done(tier, on_gait, Some(gait))
    }

    /// The cycle-to-cycle mismatch penalty of a finished run (see [`ObjectiveKind::Periodic`]).
    fn periodic_penalty(&self, s: &RunSummary) -> f64 {
        let period = self.ctx.model.period();
        let end = &s.final_state;
        let before: [f64; 6] = if s.cycles >= 2 {
            s.last_cycle_start_state
        } else {
            let g = self.ctx.model.gait.sample(0.0);
            [g.q_d.x, g.q_d.y, g.q_d.z, g.qd_d.x, g.qd_d.y, g.qd_d.z]
        };
        let tun = &self.ctx.config.tunnel;
        let dq = Vector3::new(end[0] - before[0], end[1] - before[1], end[2] - before[2]);
        let dw = Vector3::new(end[3] - before[3], end[4] - before[4], end[5] - before[5])
            * (period / std::f64::consts::TAU);
        period * (tun.integrand(&dq) + tun.integrand(&dw))
    }

    /// The cost handed to the optimizer: log10 of the objective (same ranking, relative
    /// tolerances).
    pub fn cost(&self, x: &[f64]) -> f64 {
        self.evaluate(x).objective.max(1e-300).log10()
    }
}
