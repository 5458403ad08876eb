//! Multiple shooting for the periodic gait (MODEL.md §9.2): the search for strongly unstable
//! orbits, where single shooting ([`find_single`](super::periodic::find_single)) fails because one cycle amplifies
//! every error by ρ.
//!
//! The cycle is cut at K nodes t_k ≈ k·T/K (k = 0..K−1, t_0 = 0 the right heel strike, where
//! the unstretched lengths are fixed; each t_k is put on the integrator's step grid, so the
//! segments take exactly the steps of one uninterrupted cycle and their composition is the
//! cycle map P). The unknowns are the states x_k at the nodes (rad, rad/s); the segment map Φ_k
//! integrates from (t_k, x_k) to t_{k+1} with the same simulator. Newton solves the stacked,
//! cyclic defects F_k = Φ_k(x_k) − x_{k+1 mod K} = 0 with the safeguards of single shooting:
//! forward-difference segment Jacobians (6 segment runs each, so one fresh stacked Jacobian
//! costs 6 cycle maps), Broyden updates of each segment Jacobian after a step that halved |F|,
//! a fresh Jacobian after one that did not and once below 1e-7, a backtracking line search on
//! |F| (up to six halvings), an iteration cap. A solution whose single-cycle residual
//! |P(x_0) − x_0| (one uninterrupted cycle, [`CycleMap::apply`]) is above
//! [`RESIDUAL_TOL`] is polished further (|F| target divided by 100, down to 1e-14); a fixed
//! point with a node beyond the divergence limit is no gait. The monodromy matrix is the
//! product J_{K−1}·…·J_0 of segment Jacobians taken at the solution.
//!
//! Each search starts from one set of node states; [`find`] tries several and reports, when
//! none converges, the smallest |F| reached from each ([`StartEvidence`]).

use crate::analysis::periodic::{multipliers_of, CycleMap, PeriodicGait, RESIDUAL_TOL};
use crate::model::{Design, ModelError};
use crate::sim::{SimContext, Simulator};
use nalgebra::{DMatrix, DVector, Matrix6, Vector6};
use serde::{Deserialize, Serialize};
use std::sync::Arc;

/// Nodes per cycle by default (quarter cycles: two per stance).
pub const DEFAULT_NODES: usize = 4;
/// Newton iterations at most, per start.
const NEWTON_ITERATIONS: usize = 100;
/// Step halvings of the line search at most.
const HALVINGS: usize = 20;
/// Below this stacked defect one fresh Jacobian is taken (rad, rad/s).
const POLISH_DEFECT: f64 = 1e-7;
/// The smallest |F| target of the final polish (rad, rad/s): round-off level.
const FINEST_TARGET: f64 = 1e-14;
/// Fresh segment Jacobians taken this close to the solution (stacked norm, rad and rad/s)
/// make its monodromy matrix.
const REUSE_DISTANCE: f64 = 2e-6;

/// What one start of the search reached when it did not converge.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct StartEvidence {
    /// The start, in words ("the reference at 4 nodes").
    pub start: String,
    /// The smallest stacked defect |F| reached (rad, rad/s); infinite when no segment set
    /// from it could be integrated.
    pub smallest_defect: f64,
    /// Why the search stopped, in words.
    pub cause: String,
}

impl std::fmt::Display for StartEvidence {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        if self.smallest_defect.is_finite() {
            write!(
                f,
                "from {} the smallest defect reached was {:.3e} (rad, rad/s; {})",
                self.start, self.smallest_defect, self.cause
            )
        } else {
            write!(
                f,
                "from {} no defect could be computed ({})",
                self.start, self.cause
            )
        }
    }
}

/// The evidence of several starts in words, for an error message ("" when there is none).
pub fn evidence_words(evidence: &[StartEvidence]) -> String {
    if evidence.is_empty() {
        return String::new();
    }
    let parts: Vec<String> = evidence.iter().map(|e| e.to_string()).collect();
    format!("; multiple shooting: {}", parts.join("; "))
}

/// The K segment maps of one design at one ability.
#[derive(Clone, Debug)]
pub struct Segments {
    proto: Simulator,
    cycle: CycleMap,
    /// t_0 = 0, …, t_K = T (s).
    times_s: Vec<f64>,
    limit_rad: f64,
    runs: std::cell::Cell<usize>,
}

impl Segments {
    /// The segments of `design` at pelvic `ability` for `nodes` nodes per cycle (at least 1, at
    /// most one per integrator step), started at t0 = 0.
    pub fn new(
        ctx: &Arc<SimContext>,
        design: &Design,
        ability: f64,
        nodes: usize,
    ) -> Result<Self, ModelError> {
        let period = ctx.model.period();
        let half = 0.5 * period;
        let n = SimContext::steps_for(half, ctx.config.max_step_s);
        let nodes = nodes.clamp(1, 2 * n);
        let h = half / n as f64;
        let times_s = (0..=nodes)
            .map(|k| {
                // The grid step nearest k·T/K, written as half cycle + steps into it.
                let i = (2 * k * n + nodes / 2) / nodes;
                if k == nodes {
                    period
                } else {
                    (i / n) as f64 * half + (i % n) as f64 * h
                }
            })
            .collect();
        Ok(Segments {
            proto: Simulator::new(ctx.clone(), design, ability, 0.0)?,
            cycle: CycleMap::new(ctx, design, ability)?,
            times_s,
            limit_rad: ctx.config.divergence_limit_rad,
            runs: std::cell::Cell::new(0),
        })
    }

    /// Nodes per cycle K.
    pub fn nodes(&self) -> usize {
        self.times_s.len() - 1
    }

    /// The node times t_0..t_{K−1} (s).
    pub fn node_times_s(&self) -> &[f64] {
        &self.times_s[..self.nodes()]
    }

    /// The reference state x_d(t_k) at each node (rad, rad/s).
    pub fn reference_nodes(&self) -> Vec<Vector6<f64>> {
        self.node_times_s()
            .iter()
            .map(|&t| {
                let g = self.proto.model().gait.sample(t);
                Vector6::new(g.q_d.x, g.q_d.y, g.q_d.z, g.qd_d.x, g.qd_d.y, g.qd_d.z)
            })
            .collect()
    }

    /// The nodes of the trajectory from x_0 = `x0`; where a segment fails, the reference
    /// states from there on.
    pub fn trajectory_nodes(&self, x0: &Vector6<f64>) -> Vec<Vector6<f64>> {
        let mut nodes = self.reference_nodes();
        nodes[0] = *x0;
        for k in 1..self.nodes() {
            match self.apply(k - 1, &nodes[k - 1]) {
                Ok(x) => nodes[k] = x,
                Err(_) => break,
            }
        }
        nodes
    }

    /// Φ_k(x): the state at t_{k+1} from `x` at t_k, or the failure of the segment.
    pub fn apply(&self, k: usize, x: &Vector6<f64>) -> Result<Vector6<f64>, ModelError> {
        self.runs.set(self.runs.get() + 1);
        let mut sim = self.proto.clone();
        sim.start_segment(
            self.times_s[k],
            x.fixed_rows::<3>(0).into(),
            x.fixed_rows::<3>(3).into(),
        )?;
        sim.advance_to(self.times_s[k + 1])?;
        Ok(Vector6::from_row_slice(&sim.state6()))
    }

    /// Cycle maps spent so far: segment runs count 1/K, uninterrupted cycles 1.
    pub fn cycle_maps(&self) -> f64 {
        self.runs.get() as f64 / self.nodes() as f64 + self.cycle.count() as f64
    }

    /// DΦ_k(x) by forward differences from Φ_k(x) = `phi` (6 segment runs; the step rule of
    /// [`super::periodic`]).
    fn jacobian(
        &self,
        k: usize,
        x: &Vector6<f64>,
        phi: &Vector6<f64>,
    ) -> Result<Matrix6<f64>, ModelError> {
        let mut m = Matrix6::zeros();
        for j in 0..6 {
            let mut xp = *x;
            xp[j] += 1e-7 * (1.0 + x[j].abs());
            let h = xp[j] - x[j];
            m.set_column(j, &((self.apply(k, &xp)? - phi) / h));
        }
        Ok(m)
    }

    fn jacobians(
        &self,
        xs: &[Vector6<f64>],
        phis: &[Vector6<f64>],
    ) -> Result<Vec<Matrix6<f64>>, ModelError> {
        (0..xs.len())
            .map(|k| self.jacobian(k, &xs[k], &phis[k]))
            .collect()
    }

    /// Φ_k(x_k) for every k and the stacked defects F.
    fn defects(
        &self,
        xs: &[Vector6<f64>],
    ) -> Result<(Vec<Vector6<f64>>, DVector<f64>), ModelError> {
        let kn = xs.len();
        let phis = (0..kn)
            .map(|k| self.apply(k, &xs[k]))
            .collect::<Result<Vec<_>, _>>()?;
        let mut f = DVector::zeros(6 * kn);
        for k in 0..kn {
            let d = phis[k] - xs[(k + 1) % kn];
            f.rows_mut(6 * k, 6).copy_from(&d);
        }
        Ok((phis, f))
    }
}

/// The Newton step Δ of J_k Δ_k − Δ_{k+1} = −F_k (cyclic), or None when singular.
fn newton_step(js: &[Matrix6<f64>], f: &DVector<f64>) -> Option<Vec<Vector6<f64>>> {
    let kn = js.len();
    let mut a = DMatrix::zeros(6 * kn, 6 * kn);
    for (k, j) in js.iter().enumerate() {
        a.view_mut((6 * k, 6 * k), (6, 6)).copy_from(j);
        let next = (k + 1) % kn;
        for i in 0..6 {
            a[(6 * k + i, 6 * next + i)] -= 1.0;
        }
    }
    let d = a.lu().solve(&(-f))?;
    if d.iter().any(|v| !v.is_finite()) {
        return None;
    }
    Some((0..kn).map(|k| d.fixed_rows::<6>(6 * k).into()).collect())
}

fn stacked_distance(a: &[Vector6<f64>], b: &[Vector6<f64>]) -> f64 {
    a.iter()
        .zip(b)
        .map(|(x, y)| (x - y).norm_squared())
        .sum::<f64>()
        .sqrt()
}

/// The states at the nodes (rad, rad/s).
type Nodes = Vec<Vector6<f64>>;

/// A converged search: the nodes, |P(x_0) − x_0| and the monodromy matrix.
struct Solution {
    nodes: Vec<Vector6<f64>>,
    residual: f64,
    monodromy: Matrix6<f64>,
}

/// One Newton search from `start` (one state per node).
fn solve(segs: &Segments, start: Vec<Vector6<f64>>) -> Result<Solution, (f64, String)> {
    let mut xs = start;
    let (mut phis, mut f) = segs.defects(&xs).map_err(|e| {
        (
            f64::INFINITY,
            format!("a segment from the start fails: {e}"),
        )
    })?;
    let mut best = f.norm();
    let mut jac: Option<Vec<Matrix6<f64>>> = None;
    let mut fresh: Option<(Nodes, Vec<Matrix6<f64>>)> = None;
    let mut polished = false;
    let mut iterations = 0;
    let mut target = RESIDUAL_TOL;
    loop {
        while f.norm() > target {
            if iterations == NEWTON_ITERATIONS {
                return Err((best, format!("{NEWTON_ITERATIONS} Newton iterations")));
            }
            iterations += 1;
            let polish = !polished && f.norm() <= POLISH_DEFECT;
            let js = match &jac {
                Some(j) if !polish => j.clone(),
                _ => {
                    polished |= polish;
                    let js = segs.jacobians(&xs, &phis).map_err(|e| {
                        (best, format!("a difference step of a segment fails: {e}"))
                    })?;
                    fresh = Some((xs.clone(), js.clone()));
                    js
                }
            };
            let Some(step) = newton_step(&js, &f) else {
                return Err((best, "a singular Newton system".into()));
            };
            let mut lambda = 1.0;
            let mut accepted = None;
            for _ in 0..=HALVINGS {
                let xt: Vec<Vector6<f64>> =
                    xs.iter().zip(&step).map(|(x, d)| x + d * lambda).collect();
                if let Ok((pt, ft)) = segs.defects(&xt) {
                    if ft.norm() < f.norm() {
                        accepted = Some((xt, pt, ft));
                        break;
                    }
                }
                lambda *= 0.5;
            }
            let Some((xn, pn, fnew)) = accepted else {
                if jac.is_some() {
                    jac = None; // a stale Jacobian: take a fresh one and retry
                    continue;
                }
                return Err((best, "the line search found no smaller defect".into()));
            };
            let halved = fnew.norm() <= 0.5 * f.norm();
            // Broyden's update of each segment Jacobian along its step.
            jac = halved.then(|| {
                js.iter()
                    .enumerate()
                    .map(|(k, j)| {
                        let s = xn[k] - xs[k];
                        let ss = s.norm_squared();
                        if ss > 0.0 {
                            j + (pn[k] - phis[k] - j * s) * s.transpose() / ss
                        } else {
                            *j
                        }
                    })
                    .collect()
            });
            (xs, phis, f) = (xn, pn, fnew);
            best = best.min(f.norm());
        }
        // A fixed point beyond the divergence limit is no gait.
        if xs
            .iter()
            .any(|x| (0..3).any(|i| x[i].abs() > segs.limit_rad))
        {
            return Err((
                best,
                "the fixed point lies beyond the divergence limit".into(),
            ));
        }
        // The single-cycle residual, from one uninterrupted cycle.
        let residual = segs
            .cycle
            .apply(&xs[0])
            .map(|p| (p - xs[0]).norm())
            .unwrap_or(f64::INFINITY);
        if residual <= RESIDUAL_TOL {
            break;
        }
        if target <= FINEST_TARGET {
            return Err((
                best,
                format!("|F| at round-off but |P(x) − x| = {residual:.3e}"),
            ));
        }
        target = (target / 100.0).max(FINEST_TARGET);
    }
    let js = match fresh {
        Some((xf, js)) if stacked_distance(&xs, &xf) <= REUSE_DISTANCE => js,
        _ => segs.jacobians(&xs, &phis).map_err(|e| {
            (
                best,
                format!("a difference step at the solution fails: {e}"),
            )
        })?,
    };
    let monodromy = js.iter().fold(Matrix6::identity(), |m, j| j * m);
    let residual = (segs
        .cycle
        .apply(&xs[0])
        .map_err(|e| (best, e.to_string()))?
        - xs[0])
        .norm();
    Ok(Solution {
        nodes: xs,
        residual,
        monodromy,
    })
}

/// The periodic gait by multiple shooting with `nodes` nodes per cycle, tried from the
/// reference at the nodes, from the trajectory through the reference start x_d(t0) and then
/// from the trajectory through each of `extra_starts` (states
/// at t0, rad and rad/s, e.g. the best state of single shooting), or the evidence of every
/// start. `cycle_maps` of the gait counts segment runs as 1/K.
pub fn find(
    ctx: &Arc<SimContext>,
    design: &Design,
    ability: f64,
    nodes: usize,
    extra_starts: &[[f64; 6]],
) -> Result<PeriodicGait, MultipleShootingError> {
    let segs = Segments::new(ctx, design, ability, nodes)?;
    find_with(&segs, extra_starts)
}

/// Why multiple shooting found no gait.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum MultipleShootingError {
    /// The design cannot be simulated at all.
    #[error(transparent)]
    Model(#[from] ModelError),
    /// No start converged: what each reached.
    #[error("no periodic gait found{}", evidence_words(.evidence))]
    NotFound {
        /// One entry per start.
        evidence: Vec<StartEvidence>,
        /// Cycle maps spent (segment runs count 1/K).
        cycle_maps: f64,
    },
}

/// [`find`] on prepared segments.
pub fn find_with(
    segs: &Segments,
    extra_starts: &[[f64; 6]],
) -> Result<PeriodicGait, MultipleShootingError> {
    let kn = segs.nodes();
    let x_ref = segs.reference_nodes()[0];
    let mut starts = vec![
        (
            format!("the reference at {kn} nodes"),
            segs.reference_nodes(),
        ),
        (
            "the trajectory from the reference start".into(),
            segs.trajectory_nodes(&x_ref),
        ),
    ];
    for x in extra_starts {
        let x0 = Vector6::from_row_slice(x);
        if (x0 - x_ref).norm() > 0.0 {
            starts.push((
                "the trajectory through single shooting's best state".into(),
                segs.trajectory_nodes(&x0),
            ));
        }
    }
    let mut evidence = Vec::new();
    for (name, start) in starts {
        match solve(segs, start) {
            Ok(sol) => {
                let x = sol.nodes[0];
                let (multipliers, spectral_radius, det_dp) = multipliers_of(&sol.monodromy);
                let m = &sol.monodromy;
                return Ok(PeriodicGait {
                    state: x.into(),
                    residual: sol.residual,
                    offset_from_reference: (x - x_ref).norm(),
                    monodromy: std::array::from_fn(|i| std::array::from_fn(|j| m[(i, j)])),
                    multipliers,
                    spectral_radius,
                    det_dp,
                    cycle_maps: segs.cycle_maps().ceil() as usize,
                    shooting_nodes: kn,
                });
            }
            Err((smallest_defect, cause)) => evidence.push(StartEvidence {
                start: name,
                smallest_defect,
                cause,
            }),
        }
    }
    Err(MultipleShootingError::NotFound {
        evidence,
        cycle_maps: segs.cycle_maps(),
    })
}
