//! The periodic gait of a design and its Floquet multipliers (docs/MODEL.md §9.2).
//!
//! The cycle map P takes the state x = (q, q̇) (rad, rad/s) at a right heel strike t0 (the
//! start, where the unstretched lengths are fixed) to the state one stride T later. A periodic
//! gait is a fixed point x* = P(x*); its multipliers are the eigenvalues of DP(x*).
//!
//! Single shooting ([`find_single`], the fast path and the optimizer's; [`find_from`] with a
//! known P(x_ref) or a warm start) is, from the reference start, a few plain iterations of P
//! (kept while each at least halves the residual: they converge at rate ρ where the gait is
//! stable), then Newton on
//! P(x) − x with exact Jacobians: one cycle in dual
//! numbers ([`CycleMap::apply_with_tangent`], the derivative of the discrete map through the
//! same RK4 steps and stance switches) gives P(x) and DP(x), taken at the start, after a step
//! that did not halve the residual and once below 1e-7 (unless one already lies within the
//! reuse distance); Broyden updates between them, and a
//! backtracking line search on |P(x) − x| (up to six halvings; trial points run plain, a
//! tangent costing 3–5 plain cycles, by the day). It stops at |P(x) − x| ≤ [`RESIDUAL_TOL`] (the
//! objective's: [`TierShortcut::residual_tol`]); DP(x*)
//! is the last exact Jacobian when it was taken within [`REUSE_DISTANCE`] of x* (or the
//! objective's [`TierShortcut::reuse_distance`]), else a tangent cycle at x*. From a warm start
//! ([`WarmStart`], e.g. a nearby design's gait and its DP) Newton begins at once, its first
//! Jacobian the warm start's, and a full step shorter than the reuse distance runs its trial
//! point with the tangent, so that the one exact Jacobian is taken where it is DP(x*): about 2
//! plain cycles and one tangent from a gait 1e-3 away, and the reference start only when that
//! finds no gait. [`find`] falls back
//! on multiple shooting ([`crate::analysis::multiple_shooting`], K = 4 nodes) when single
//! shooting finds no gait: its reach extends to strongly unstable orbits, whose error one cycle
//! amplifies by ρ. The stable objective's search cuts short where a design's tier is already
//! decided ([`TierShortcut`]); every analysis runs the whole search.
//!
//! Difference steps (documented rule, one per column j): forward h_j = 1e-7·(1 + |x_j|)
//! (truncation O(h) ≈ 1e-7 relative, round-off ≈ 1e-14/h ≈ 1e-7); central h_j = 1e-5·(1 + |x_j|)
//! (truncation O(h²) ≈ 1e-10, round-off ≈ 1e-9). The map is smooth in x: the integrator has
//! fixed steps and no adaptive control. [`monodromy_central`] is the independent second
//! Jacobian the tests compare the tangent ([`monodromy_tangent`]) against; the forward
//! differences remain for the stability analysis' check at the reference start.

use crate::analysis::multiple_shooting::{
    self, evidence_words, MultipleShootingError, StartEvidence,
};
use crate::model::{Design, ModelError};
use crate::sim::{RunSummary, SimContext, Simulator};
use nalgebra::{Matrix6, Vector6};
use serde::{Deserialize, Serialize};
use std::sync::Arc;

/// The fixed-point residual the search stops at (|P(x) − x|, rad and rad/s, Euclidean).
pub const RESIDUAL_TOL: f64 = 1e-9;
/// Below this residual one exact Jacobian is taken (rad, rad/s).
const POLISH_RESIDUAL: f64 = 1e-7;
/// An exact Jacobian taken this close to x* is used as DP(x*) (rad, rad/s): its error
/// (distance × |D²P|) stays at the forward difference's of old, about 1e-7 relative.
pub const REUSE_DISTANCE: f64 = 2e-6;
/// Plain iterations of P tried before Newton.
const PLAIN_ITERATIONS: usize = 3;
/// The stable objective's plain iterations at most ([`TierShortcut`]): beyond
/// [`PLAIN_ITERATIONS`], while each quarters the residual and it is above
/// [`FAST_PLAIN_RESIDUAL`].
const FAST_PLAIN_ITERATIONS: usize = 8;
/// The residual where the objective's plain iterations hand over to Newton (rad, rad/s): an
/// exact Jacobian taken there lies about residual/(1 − ρ) from x*, inside the shortcut's far
/// distance for ρ ≤ 0.9.
const FAST_PLAIN_RESIDUAL: f64 = 1e-4;
/// Newton iterations at most.
const NEWTON_ITERATIONS: usize = 25;
/// Step halvings of the line search at most.
const HALVINGS: usize = 6;
/// What one cycle with its tangent costs in plain cycles, for [`CycleMap::cost_cycles`]
/// (criterion, benches/model.rs: 3.6–5.1 by the machine's load; the larger whole number below).
pub const TANGENT_CYCLE_COST: usize = 4;

/// Why no periodic gait was found.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum OrbitError {
    /// The design cannot be simulated at all (invalid values, keep-out).
    #[error(transparent)]
    Model(#[from] ModelError),
    /// The first cycle from the reference start already fails (a divergence or a collapse):
    /// nothing to iterate on.
    #[error(
        "no periodic gait found: the cycle from the reference start fails ({cause}){}",
        evidence_words(.evidence)
    )]
    StartFails {
        /// The failure, in words.
        cause: String,
        /// What multiple shooting reached from each of its starts (empty when it was not
        /// tried).
        evidence: Vec<StartEvidence>,
    },
    /// Newton did not reach the tolerance (or its fixed point lies beyond the divergence
    /// limit).
    #[error(
        "no periodic gait found: the smallest |P(x) − x| seen was {smallest_residual:.3e} \
         (rad, rad/s) after {cycle_maps} cycle maps{}",
        evidence_words(.evidence)
    )]
    NotFound {
        /// The smallest residual met (rad, rad/s).
        smallest_residual: f64,
        /// The state where it was met (rad, rad/s).
        best_state: [f64; 6],
        /// Cycle maps spent (multiple shooting's segment runs count 1/K, rounded up).
        cycle_maps: usize,
        /// What multiple shooting reached from each of its starts (empty when it was not
        /// tried).
        evidence: Vec<StartEvidence>,
    },
}

/// A periodic gait and its stability.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct PeriodicGait {
    /// x* = (q, q̇) at the right heel strike (rad, rad/s).
    pub state: [f64; 6],
    /// |P(x*) − x*| (rad, rad/s).
    pub residual: f64,
    /// |x* − x_d(t0)|: how far the gait starts from the reference (rad, rad/s).
    pub offset_from_reference: f64,
    /// The monodromy matrix DP(x*), row-major.
    pub monodromy: [[f64; 6]; 6],
    /// Floquet multipliers (re, im), largest modulus first.
    pub multipliers: Vec<[f64; 2]>,
    /// Spectral radius ρ = max |λ|: < 1 is an asymptotically stable gait.
    pub spectral_radius: f64,
    /// det DP(x*) = Π λ: the volume change of one cycle (1 without dissipation).
    pub det_dp: f64,
    /// Cycle maps spent on the search and the multipliers (multiple shooting's segment runs
    /// count 1/K, rounded up).
    pub cycle_maps: usize,
    /// Shooting nodes per cycle of the search that found it: 1 for single shooting, K for
    /// multiple shooting.
    #[serde(default = "one_node")]
    pub shooting_nodes: usize,
}

fn one_node() -> usize {
    1
}

impl PeriodicGait {
    /// Whether the gait is stable with margin: ρ ≤ `rho_max`.
    pub fn stable_within(&self, rho_max: f64) -> bool {
        self.spectral_radius <= rho_max
    }

    /// det DP for people, to the digits that mean something ([`det_dp_text`]).
    pub fn det_dp_text(&self) -> String {
        det_dp_text(self.det_dp)
    }

    /// The bound ρ ≥ |det DP|^(1/6) for people ([`det_dp_bound_text`]).
    pub fn det_dp_bound_text(&self) -> String {
        det_dp_bound_text(self.det_dp)
    }
}

/// Below this |det DP| the value is round-off of the difference Jacobian: two exact
/// implementations disagree on its sign and exponent, so it is written as "< 1e-12".
pub const DET_DP_FLOOR: f64 = 1e-12;

/// det DP = Π λ for people: "< 1e-12" below [`DET_DP_FLOOR`] (round-off), else three significant
/// digits (the forward-difference Jacobian's entries are good to about 1e-7 relative, and more
/// digits of a product of six multipliers would be noise for |λ| ≫ 1).
pub fn det_dp_text(det: f64) -> String {
    if !det.is_finite() {
        "–".into()
    } else if det.abs() < DET_DP_FLOOR {
        "< 1e-12".into()
    } else {
        format!("{det:.2e}")
    }
}

/// |det DP|^(1/6), the lower bound of ρ, for people: "< 0.01" where det DP is below
/// [`DET_DP_FLOOR`] (1e-12^(1/6) = 0.01), else three decimals.
pub fn det_dp_bound_text(det: f64) -> String {
    if !det.is_finite() {
        "–".into()
    } else if det.abs() < DET_DP_FLOOR {
        "< 0.01".into()
    } else {
        format!("{:.3}", det.abs().powf(1.0 / 6.0))
    }
}

/// The cycle map of one design at one ability: one prepared simulator cloned per evaluation.
#[derive(Clone, Debug)]
pub struct CycleMap {
    proto: Simulator,
    period_s: f64,
    limit_rad: f64,
    maps: std::cell::Cell<usize>,
    tangents: std::cell::Cell<usize>,
    /// The last cycle that finished: its start and its run (the tracking on it).
    last: std::cell::RefCell<Option<(Vector6<f64>, RunSummary)>>,
}

impl CycleMap {
    /// The cycle map of `design` at pelvic ability `ability`, started at t0 = 0 (right heel
    /// strike; unstretched lengths fixed in the reference pose there).
    pub fn new(ctx: &Arc<SimContext>, design: &Design, ability: f64) -> Result<Self, ModelError> {
        Ok(CycleMap {
            proto: Simulator::new(ctx.clone(), design, ability, 0.0)?,
            period_s: ctx.model.period(),
            limit_rad: ctx.config.divergence_limit_rad,
            maps: std::cell::Cell::new(0),
            tangents: std::cell::Cell::new(0),
            last: std::cell::RefCell::new(None),
        })
    }

    /// The reference start x_d(t0) (rad, rad/s).
    pub fn reference(&self) -> Vector6<f64> {
        Vector6::from_row_slice(&self.proto.state6())
    }

    /// One cycle from `x`, with the tangent when `tangent` is given (the identity on entry).
    fn run(
        &self,
        x: &Vector6<f64>,
        tangent: Option<&mut Matrix6<f64>>,
    ) -> Result<Vector6<f64>, ModelError> {
        let mut sim = self.proto.clone();
        sim.set_state(x.fixed_rows::<3>(0).into(), x.fixed_rows::<3>(3).into());
        let (summary, error) = sim.run_cycles_with(1, None, tangent);
        if let Some(e) = error {
            return Err(e);
        }
        let px = Vector6::from_row_slice(&summary.final_state);
        *self.last.borrow_mut() = Some((*x, summary));
        Ok(px)
    }

    /// P(x), or the failure of the cycle (a divergence or a collapse).
    pub fn apply(&self, x: &Vector6<f64>) -> Result<Vector6<f64>, ModelError> {
        self.maps.set(self.maps.get() + 1);
        self.run(x, None)
    }

    /// P(x) and its exact derivative DP(x): one cycle in dual numbers, the derivative of the
    /// discrete map through the same RK4 steps and stance switches (docs/MODEL.md §9.2). P(x)
    /// is [`CycleMap::apply`]'s, bit for bit.
    pub fn apply_with_tangent(
        &self,
        x: &Vector6<f64>,
    ) -> Result<(Vector6<f64>, Matrix6<f64>), ModelError> {
        self.tangents.set(self.tangents.get() + 1);
        let mut dp = Matrix6::identity();
        let px = self.run(x, Some(&mut dp))?;
        if dp.iter().any(|v| !v.is_finite()) {
            return Err(ModelError::Diverged {
                time_s: self.period_s,
                angle: "state derivative",
                value_deg: f64::NAN,
                limit_deg: self.limit_rad.to_degrees(),
            });
        }
        Ok((px, dp))
    }

    /// The run of the last cycle that finished, when it started at `x` (bit for bit): its
    /// tracking statistics, as [`Simulator::run_cycles`] gives them for one cycle from `x`.
    pub fn last_run_from(&self, x: &[f64; 6]) -> Option<RunSummary> {
        match &*self.last.borrow() {
            Some((at, s)) if at.as_slice() == x.as_slice() => Some(s.clone()),
            _ => None,
        }
    }

    /// Cycles simulated so far (plain and tangent).
    pub fn count(&self) -> usize {
        self.maps.get() + self.tangents.get()
    }

    /// Cycles simulated with their tangent so far.
    pub fn tangent_count(&self) -> usize {
        self.tangents.get()
    }

    /// The work so far in plain cycles: a tangent cycle counts [`TANGENT_CYCLE_COST`].
    pub fn cost_cycles(&self) -> usize {
        self.maps.get() + TANGENT_CYCLE_COST * self.tangents.get()
    }

    /// DP(x) by forward differences from P(x) = `px` (6 maps; see the module's step rule).
    pub fn jacobian_forward(
        &self,
        x: &Vector6<f64>,
        px: &Vector6<f64>,
    ) -> Result<Matrix6<f64>, ModelError> {
        let mut m = Matrix6::zeros();
        for j in 0..6 {
            let h = 1e-7 * (1.0 + x[j].abs());
            let mut xp = *x;
            xp[j] += h;
            let h = xp[j] - x[j];
            m.set_column(j, &((self.apply(&xp)? - px) / h));
        }
        Ok(m)
    }

    /// DP(x) by central differences (12 maps; see the module's step rule).
    pub fn jacobian_central(&self, x: &Vector6<f64>) -> Result<Matrix6<f64>, ModelError> {
        let mut m = Matrix6::zeros();
        for j in 0..6 {
            let h = 1e-5 * (1.0 + x[j].abs());
            let (mut xp, mut xm) = (*x, *x);
            xp[j] += h;
            xm[j] -= h;
            let col = (self.apply(&xp)? - self.apply(&xm)?) / (xp[j] - xm[j]);
            m.set_column(j, &col);
        }
        Ok(m)
    }
}

/// Floquet multipliers of `m` (re, im), largest modulus first, its spectral radius and its
/// determinant.
pub fn multipliers_of(m: &Matrix6<f64>) -> (Vec<[f64; 2]>, f64, f64) {
    let mut mult: Vec<[f64; 2]> = m
        .complex_eigenvalues()
        .iter()
        .map(|c| [c.re, c.im])
        .collect();
    mult.sort_by(|a, b| b[0].hypot(b[1]).total_cmp(&a[0].hypot(a[1])));
    let rho = mult.first().map_or(f64::NAN, |c| c[0].hypot(c[1]));
    (mult, rho, m.determinant())
}

/// The monodromy matrix of `design` at `x` by central differences (the independent Jacobian
/// to compare [`find`]'s with).
pub fn monodromy_central(
    ctx: &Arc<SimContext>,
    design: &Design,
    ability: f64,
    x: &[f64; 6],
) -> Result<Matrix6<f64>, ModelError> {
    CycleMap::new(ctx, design, ability)?.jacobian_central(&Vector6::from_row_slice(x))
}

/// The monodromy matrix of `design` at `x` from the cycle's tangent (exact derivative of the
/// discrete map).
pub fn monodromy_tangent(
    ctx: &Arc<SimContext>,
    design: &Design,
    ability: f64,
    x: &[f64; 6],
) -> Result<Matrix6<f64>, ModelError> {
    let map = CycleMap::new(ctx, design, ability)?;
    Ok(map.apply_with_tangent(&Vector6::from_row_slice(x))?.1)
}

/// The periodic gait of `design` at pelvic `ability` and its multipliers, or why there is none:
/// single shooting first, then, when it finds none, multiple shooting with
/// [`multiple_shooting::DEFAULT_NODES`] nodes from the reference and from single shooting's best
/// state. An error carries the evidence of both.
pub fn find(
    ctx: &Arc<SimContext>,
    design: &Design,
    ability: f64,
) -> Result<PeriodicGait, OrbitError> {
    let map = CycleMap::new(ctx, design, ability)?;
    let single = match find_with(&map) {
        Ok(g) => return Ok(g),
        Err(e @ OrbitError::Model(_)) => return Err(e),
        Err(e) => e,
    };
    let extra: Vec<[f64; 6]> = match &single {
        OrbitError::NotFound { best_state, .. } => vec![*best_state],
        _ => Vec::new(),
    };
    let spent = map.count() as f64;
    let segs =
        multiple_shooting::Segments::new(ctx, design, ability, multiple_shooting::DEFAULT_NODES)?;
    match multiple_shooting::find_with(&segs, &extra) {
        Ok(mut g) => {
            g.cycle_maps = (spent + segs.cycle_maps()).ceil() as usize;
            Ok(g)
        }
        Err(MultipleShootingError::Model(e)) => Err(OrbitError::Model(e)),
        Err(MultipleShootingError::NotFound {
            evidence,
            cycle_maps,
        }) => Err(match single {
            OrbitError::NotFound {
                smallest_residual,
                best_state,
                ..
            } => OrbitError::NotFound {
                smallest_residual,
                best_state,
                cycle_maps: (spent + cycle_maps).ceil() as usize,
                evidence,
            },
            OrbitError::StartFails { cause, .. } => OrbitError::StartFails { cause, evidence },
            other => other,
        }),
    }
}

/// [`find`], started at `warm` when given: the gait single shooting finds from there, else
/// (no gait from it, or no `warm`) [`find`]'s. A design can have several periodic gaits; this
/// is how an analysis reports the one an optimizer's warm-started search scored.
pub fn find_warm(
    ctx: &Arc<SimContext>,
    design: &Design,
    ability: f64,
    warm: Option<&WarmStart>,
) -> Result<PeriodicGait, OrbitError> {
    if let Some(w) = warm {
        let map = CycleMap::new(ctx, design, ability)?;
        if let Some(gait) = search_warm(&map, w, &SearchStart::default()) {
            return Ok(gait);
        }
    }
    find(ctx, design, ability)
}

/// Single shooting only (the module documentation's search): the fast path, and the
/// optimizer's objective, whose cost and results it keeps.
pub fn find_single(
    ctx: &Arc<SimContext>,
    design: &Design,
    ability: f64,
) -> Result<PeriodicGait, OrbitError> {
    let map = CycleMap::new(ctx, design, ability)?;
    find_with(&map)
}

/// [`find_single`] on a prepared cycle map.
pub fn find_with(map: &CycleMap) -> Result<PeriodicGait, OrbitError> {
    find_from(map, &SearchStart::default())
}

/// Where single shooting starts: what is known of the reference start, and a warm start.
#[derive(Clone, Debug, Default)]
pub struct SearchStart {
    /// P(x_d(t0)) when already computed (the caller ran the cycle from the reference start).
    pub reference_image: Option<[f64; 6]>,
    /// A start near the periodic gait (e.g. the gait of a nearby design): the search starts
    /// there, and from the reference start only when it finds no gait from it.
    pub warm: Option<WarmStart>,
    /// The stable objective's shortcuts (`None`: the whole search, as every analysis runs it).
    pub shortcut: Option<TierShortcut>,
}

/// A warm start: a state near the gait sought and, when known, a Jacobian near DP there.
#[derive(Clone, Debug, PartialEq)]
pub struct WarmStart {
    /// The state to start from (rad, rad/s): e.g. a nearby design's x*.
    pub state: [f64; 6],
    /// DP at that state for that nearby design (row-major, as
    /// [`PeriodicGait::monodromy`]): the search's first Jacobian, so that it starts with a
    /// plain cycle and takes its first exact Jacobian only where that can serve as DP(x*).
    /// `None`: the first cycle is a tangent one.
    pub monodromy: Option<[[f64; 6]; 6]>,
    /// The spectral radius of `monodromy` (dimensionless, [`multipliers_of`]'s) when the
    /// caller already has it (a gait's [`PeriodicGait::spectral_radius`]): the objective's
    /// search compares it with its margin, and a generation's candidates share one warm
    /// start, so each need not decompose that matrix again. `None`: the search computes it.
    /// A wrong value only moves the point where the search takes its exact Jacobian (hence its
    /// cost): the gait is still found to the search's tolerance, and DP(x*) is still an exact
    /// Jacobian that the distance rules admit.
    pub monodromy_radius: Option<f64>,
}

impl From<&PeriodicGait> for WarmStart {
    /// A gait (typically of a nearby design) as a warm start, its monodromy matrix included.
    fn from(g: &PeriodicGait) -> Self {
        WarmStart {
            state: g.state,
            monodromy: Some(g.monodromy),
            monodromy_radius: Some(g.spectral_radius),
        }
    }
}

/// How far the stable objective (docs/MODEL.md §9.3) may cut a search short: what it compares
/// is the tier a design falls in and, inside the tiers, the tracking or ρ, not the last digits
/// of the multipliers. The optimum's reported stability is always computed by the whole search.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TierShortcut {
    /// The objective's margin ρ_max.
    pub rho_max: f64,
    /// DP(x*) may be the exact Jacobian of an iterate this close to x* (rad, rad/s), whatever
    /// its radius (the analyses': [`REUSE_DISTANCE`]). It saves the last tangent cycle at the
    /// price of an error of about distance × |D²P| in the multipliers (≲ 1e-3 at 1e-4), far
    /// below what separates the designs the objective compares.
    pub reuse_distance: f64,
    /// An exact Jacobian taken up to this far from x* (rad, rad/s) is DP(x*) when its radius
    /// lies at least [`TierShortcut::rho_margin`] from ρ_max: the tier it gives is the tier
    /// of x* (its error, about distance × |D²P|, measured ≤ 1e-3 at 1e-3 on three optima:
    /// `tests/tangent_monodromy.rs`).
    pub far_distance: f64,
    /// How far from ρ_max the radius of a far Jacobian must lie (dimensionless).
    pub rho_margin: f64,
    /// A warm search whose warm DP's radius lies at least [`TierShortcut::rho_margin`] from
    /// ρ_max runs the trial point of its first full Newton step up to this long (rad, rad/s)
    /// with its tangent: the step lands near x* (a median 2e-5 residual from a parent 5e-3
    /// away, late in a damped job), inside the far distance, so that exact Jacobian is DP(x*)
    /// and the search ends one plain cycle later. Near the margin, and for the later steps,
    /// the rule is the analyses': a full step within the reuse distance.
    pub tangent_step: f64,
    /// The search stops at this residual |P(x) − x| (rad, rad/s; the analyses':
    /// [`RESIDUAL_TOL`]): x then lies within about |(I − DP)⁻¹|·residual of x*, which moves
    /// the tracking over the cycle from it by ≲ 1e-6 relative (`tests/tangent_monodromy.rs`).
    pub residual_tol: f64,
    /// The search gives up (no gait; the smallest residual met so far is the tier's slope)
    /// once it has spent this many plain cycles' worth ([`CycleMap::cost_cycles`]).
    pub max_cost_cycles: usize,
}

impl TierShortcut {
    /// The optimizer's: an exact Jacobian up to 1e-4 from x* is DP(x*), and a far one up to
    /// 1e-3 from x* when its ρ lies at least 0.05 from ρ_max; a warm search clear of the
    /// margin takes its tangent on a first step up to 2e-2 long; stop at a residual of 3e-8
    /// (the last Newton step from an exact Jacobian mostly lands at 1e-9–2e-8, one plain
    /// cycle short of the analyses' 1e-9); give up after 100 cycles' worth (the whole search
    /// of the study's undamped stable optima spends 25–56, 32–79 in the previous snapshot, of
    /// a damped one about 15; of the searches of an undamped job's candidates that find no
    /// gait, a tenth spends more than 88 and up to 178).
    pub fn objective(rho_max: f64) -> Self {
        TierShortcut {
            rho_max,
            reuse_distance: 1e-4,
            far_distance: 1e-3,
            rho_margin: 0.05,
            tangent_step: 2e-2,
            residual_tol: 3e-8,
            max_cost_cycles: 100,
        }
    }
}

/// Single shooting from `start`. From a warm start ([`SearchStart::warm`]) first: Newton at
/// once (its first Jacobian the warm start's, else an exact one there), whose full steps
/// shorter than the reuse distance run their trial point with its tangent, so that the exact
/// Jacobian is taken where it can serve as DP(x*) (the objective's: also its first step up to
/// [`TierShortcut::tangent_step`] when clear of the margin); from the reference start when
/// that finds no gait. From the reference start: up to three plain iterations of P (kept while each at
/// least halves the residual), then Newton on P(x) − x with exact Jacobians (the cycle's
/// tangent, [`CycleMap::apply_with_tangent`]) and Broyden updates between them, a backtracking
/// line search on |P(x) − x| (halving up to six times; trial points run plain) and at most 25
/// iterations. An exact Jacobian is taken at the start, after a step that did not halve the
/// residual, and once when the residual first falls below 1e-7 (its Newton step polishes x*)
/// unless the last one may already serve as DP there; DP(x*) is the last exact Jacobian when
/// it was taken within [`REUSE_DISTANCE`] of x* (or, with [`SearchStart::shortcut`], within
/// its reuse distance, or its far distance and clear of ρ_max), else a tangent cycle at x*.
pub fn find_from(map: &CycleMap, start: &SearchStart) -> Result<PeriodicGait, OrbitError> {
    if let Some(w) = &start.warm {
        if let Some(gait) = search_warm(map, w, start) {
            return Ok(gait);
        }
    }
    search_cold(map, start)
}

/// The search from a warm start, or `None` when it finds no gait (the caller then starts from
/// the reference; the cycles spent here stay counted).
fn search_warm(map: &CycleMap, w: &WarmStart, start: &SearchStart) -> Option<PeriodicGait> {
    let x = Vector6::from_row_slice(&w.state);
    if x.iter().any(|v| !v.is_finite()) {
        return None;
    }
    let mut s = match w.monodromy {
        Some(m) => {
            let jac = Matrix6::from_fn(|i, j| m[i][j]);
            if jac.iter().any(|v| !v.is_finite()) {
                return None;
            }
            Search::new(x, map.apply(&x).ok()?, Some(jac), None)
        }
        None => {
            let (px, jac) = map.apply_with_tangent(&x).ok()?;
            Search::new(x, px, Some(jac), Some((x, jac)))
        }
    };
    // The objective's first exact Jacobian may be taken a long step away when the warm
    // start's radius is clear of the margin: the far distance then likely covers it.
    // (The carried radius is the warm matrix's; a first Jacobian of our own has none.)
    let radius = |j: &Matrix6<f64>| {
        w.monodromy
            .as_ref()
            .and(w.monodromy_radius)
            .unwrap_or_else(|| multipliers_of(j).1)
    };
    let first_step = match (start.shortcut, &s.jac) {
        (Some(sc), Some(j)) if (radius(j) - sc.rho_max).abs() >= sc.rho_margin => sc.tangent_step,
        _ => reuse_distance(start),
    };
    s.newton(map, start, Some(first_step)).ok()?;
    s.finish(map, start).ok()
}

/// The search from the reference start (the module documentation's).
fn search_cold(map: &CycleMap, start: &SearchStart) -> Result<PeriodicGait, OrbitError> {
    let x_ref = map.reference();
    // The reference start's image (the same values whoever computed it, so the search from
    // it is the same too).
    let px_ref = match start.reference_image {
        Some(p) => Vector6::from_row_slice(&p),
        None => map.apply(&x_ref).map_err(|e| OrbitError::StartFails {
            cause: e.to_string(),
            evidence: Vec::new(),
        })?,
    };
    let mut s = Search::new(x_ref, px_ref, None, None);
    // Plain iterations while they converge well: they approach the gait that attracts (the
    // stable one, where there are several), at rate ρ. The objective goes on while each
    // quarters the residual, down to FAST_PLAIN_RESIDUAL: its first exact Jacobian is then
    // near enough x* to be DP(x*).
    let plain_iterations = match start.shortcut {
        Some(_) => FAST_PLAIN_ITERATIONS,
        None => PLAIN_ITERATIONS,
    };
    for k in 0..plain_iterations {
        let r = s.r.norm();
        if r <= residual_tol(start) || (k >= PLAIN_ITERATIONS && r <= FAST_PLAIN_RESIDUAL) {
            break;
        }
        let Ok(pp) = map.apply(&s.px) else { break };
        let r_next = pp - s.px;
        let rate = if k < PLAIN_ITERATIONS { 0.5 } else { 0.25 };
        if r_next.norm() > rate * r {
            break;
        }
        s.moved_to(s.px, pp);
    }
    s.newton(map, start, None)?;
    s.finish(map, start)
}

/// A single-shooting search under way: the iterate, its image and residual, the Jacobians
/// known, and the best iterate met.
struct Search {
    x: Vector6<f64>,
    px: Vector6<f64>,
    /// P(x) − x (rad, rad/s).
    r: Vector6<f64>,
    /// The Jacobian in use (exact, Broyden-updated, or a warm start's).
    jac: Option<Matrix6<f64>>,
    /// The last exact Jacobian and where it was taken.
    exact: Option<(Vector6<f64>, Matrix6<f64>)>,
    /// The smallest |P(x) − x| met (rad, rad/s) and where.
    best: (f64, Vector6<f64>),
}

impl Search {
    fn new(
        x: Vector6<f64>,
        px: Vector6<f64>,
        jac: Option<Matrix6<f64>>,
        exact: Option<(Vector6<f64>, Matrix6<f64>)>,
    ) -> Self {
        let r = px - x;
        Search {
            x,
            px,
            r,
            jac,
            exact,
            best: (r.norm(), x),
        }
    }

    /// The search moves to `x` with image `px`.
    fn moved_to(&mut self, x: Vector6<f64>, px: Vector6<f64>) {
        (self.x, self.px, self.r) = (x, px, px - x);
        if self.r.norm() < self.best.0 {
            self.best = (self.r.norm(), x);
        }
    }

    fn not_found(&self, map: &CycleMap) -> OrbitError {
        OrbitError::NotFound {
            smallest_residual: self.best.0,
            best_state: self.best.1.into(),
            cycle_maps: map.count(),
            evidence: Vec::new(),
        }
    }

    /// Whether an exact Jacobian taken at `xj` may be DP at `x`: within the reuse distance,
    /// or (the objective's shortcut) within the far distance with its radius clearly on one
    /// side of ρ_max.
    fn usable(start: &SearchStart, xj: &Vector6<f64>, j: &Matrix6<f64>, x: &Vector6<f64>) -> bool {
        let d = (x - xj).norm();
        d <= reuse_distance(start)
            || start.shortcut.is_some_and(|s| {
                d <= s.far_distance && (multipliers_of(j).1 - s.rho_max).abs() >= s.rho_margin
            })
    }

    /// Newton on P(x) − x down to [`RESIDUAL_TOL`] (the objective's
    /// [`TierShortcut::residual_tol`]; the doc of [`find_from`]). With `tangent_trials`
    /// (rad, rad/s), a full step up to that long while no exact Jacobian has been taken, and
    /// up to the reuse distance after, runs its trial point with its tangent when no exact
    /// Jacobian held could serve there.
    fn newton(
        &mut self,
        map: &CycleMap,
        start: &SearchStart,
        tangent_trials: Option<f64>,
    ) -> Result<(), OrbitError> {
        let over_budget = |map: &CycleMap| {
            start
                .shortcut
                .is_some_and(|s| map.cost_cycles() >= s.max_cost_cycles)
        };
        let usable_at = |exact: &Option<(Vector6<f64>, Matrix6<f64>)>, x: &Vector6<f64>| {
            exact
                .as_ref()
                .is_some_and(|(xe, je)| Self::usable(start, xe, je, x))
        };
        let mut polished = false;
        let mut iterations = 0;
        while self.r.norm() > residual_tol(start) {
            if iterations == NEWTON_ITERATIONS || over_budget(map) {
                return Err(self.not_found(map));
            }
            iterations += 1;
            let x = self.x;
            let exact_here = self.exact.as_ref().is_some_and(|(xe, _)| *xe == x);
            // Near the fixed point one exact Jacobian: its Newton step polishes x*, and it is
            // the monodromy matrix there (not needed when the last one is already that close).
            let polish =
                !polished && self.r.norm() <= POLISH_RESIDUAL && !usable_at(&self.exact, &x);
            let j = match self.jac {
                Some(j) if !polish || exact_here => {
                    polished |= polish;
                    j
                }
                _ => {
                    polished |= polish;
                    let (_, j) = map
                        .apply_with_tangent(&x)
                        .map_err(|_| self.not_found(map))?;
                    self.exact = Some((x, j));
                    j
                }
            };
            let fresh = self.exact.as_ref().is_some_and(|(xe, _)| *xe == x);
            let Some(step) = (j - Matrix6::identity()).lu().solve(&(-self.r)) else {
                return Err(self.not_found(map));
            };
            let mut lambda = 1.0;
            let mut accepted = None;
            for _ in 0..=HALVINGS {
                let xt = x + step * lambda;
                let longest = tangent_trials.map(|first| match self.exact {
                    None => first,
                    Some(_) => reuse_distance(start),
                });
                let with_tangent = lambda == 1.0
                    && longest.is_some_and(|l| step.norm() <= l)
                    && !usable_at(&self.exact, &xt);
                let trial = if with_tangent {
                    map.apply_with_tangent(&xt).map(|(p, jt)| (p, Some(jt)))
                } else {
                    map.apply(&xt).map(|p| (p, None))
                };
                if let Ok((pt, jt)) = trial {
                    if (pt - xt).norm() < self.r.norm() {
                        accepted = Some((xt, pt, jt));
                        break;
                    }
                }
                lambda *= 0.5;
            }
            let Some((xn, pn, jn)) = accepted else {
                if !fresh {
                    self.jac = None; // a stale Jacobian: take an exact one and retry
                    continue;
                }
                return Err(self.not_found(map));
            };
            let r = self.r;
            self.moved_to(xn, pn);
            if let Some(jn) = jn {
                (self.jac, self.exact) = (Some(jn), Some((xn, jn)));
                continue;
            }
            // Broyden's update of DP − I along the step taken, then of DP; an exact Jacobian
            // again after a step that did not halve the residual.
            let halved = self.r.norm() <= 0.5 * r.norm();
            let s = xn - x;
            let y = self.r - r;
            let a = j - Matrix6::identity();
            let upd = (y - a * s) * s.transpose() / s.norm_squared();
            self.jac = halved.then(|| j + upd);
        }
        Ok(())
    }

    /// The gait at the converged iterate: no gait beyond the divergence limit; DP(x*) the last
    /// exact Jacobian when it may serve there, else a tangent cycle at x*.
    fn finish(self, map: &CycleMap, start: &SearchStart) -> Result<PeriodicGait, OrbitError> {
        let x = self.x;
        if (0..3).any(|i| x[i].abs() > map.limit_rad) {
            return Err(self.not_found(map));
        }
        let m = match &self.exact {
            Some((xj, j)) if Self::usable(start, xj, j, &x) => *j,
            _ => {
                // P(x*) again with its tangent: the same values, bit for bit.
                let (p, j) = map
                    .apply_with_tangent(&x)
                    .map_err(|_| self.not_found(map))?;
                debug_assert_eq!(p, self.px);
                j
            }
        };
        let (multipliers, spectral_radius, det_dp) = multipliers_of(&m);
        Ok(PeriodicGait {
            state: x.into(),
            residual: self.r.norm(),
            offset_from_reference: (x - map.reference()).norm(),
            monodromy: std::array::from_fn(|i| std::array::from_fn(|j| m[(i, j)])),
            multipliers,
            spectral_radius,
            det_dp,
            cycle_maps: map.count(),
            shooting_nodes: 1,
        })
    }
}

/// The residual the search stops at (rad, rad/s): the objective's, else [`RESIDUAL_TOL`].
fn residual_tol(start: &SearchStart) -> f64 {
    start.shortcut.map_or(RESIDUAL_TOL, |s| s.residual_tol)
}

/// The distance within which an exact Jacobian is DP(x*) (rad, rad/s): the objective's, else
/// [`REUSE_DISTANCE`].
fn reuse_distance(start: &SearchStart) -> f64 {
    start.shortcut.map_or(REUSE_DISTANCE, |s| s.reuse_distance)
}

#[cfg(test)]
mod tests {
    use super::{det_dp_bound_text, det_dp_text};

    #[test]
    fn det_dp_is_written_to_its_significant_digits() {
        assert_eq!(det_dp_text(-8.94e-21), "< 1e-12");
        assert_eq!(det_dp_text(3.8e-17), "< 1e-12");
        assert_eq!(det_dp_text(2.034e-10), "2.03e-10");
        assert_eq!(det_dp_text(1.0515), "1.05e0");
        assert_eq!(det_dp_text(f64::NAN), "–");
        assert_eq!(det_dp_bound_text(-8.94e-21), "< 0.01");
        // 0.262^(1/6) = 0.800: the bound the undamped stable optima sit on.
        assert_eq!(det_dp_bound_text(0.262), "0.800");
    }
}
