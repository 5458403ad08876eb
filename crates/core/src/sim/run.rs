//! Runs over whole gait cycles: the status of a run, its tracking quadratures and statistics,
//! [`Simulator::run_cycles`].

use crate::model::ModelError;
use crate::sim::output::Outputs;
use crate::sim::simulator::Simulator;
use nalgebra::Matrix6;
use serde::{Deserialize, Serialize};

/// How the run stands.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub enum Status {
    /// Running normally.
    Running,
    /// Stopped: an angle left the limit (or the state became non-finite) at `time_s`.
    Diverged {
        /// Time the continuous run reached the limit, located inside the step (s).
        time_s: f64,
        /// The cause, in words.
        message: String,
    },
    /// Stopped: a spring collapsed (a divergence for the objective).
    Collapsed {
        /// Time the continuous run got shorter than the 1 mm rule, located inside the step (s).
        time_s: f64,
        /// The cause, in words.
        message: String,
    },
}

/// Accumulated tracking quadratures since the start (t0).
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub(crate) struct Quadrature {
    /// ∫ Σ |e_j/d_j|^n_j dt.
    pub(crate) objective: f64,
    /// ∫ e_j² dt (rad²·s).
    pub(crate) sq_err: [f64; 3],
    /// max |e_j| at the step ends (rad).
    pub(crate) max_err: [f64; 3],
}

/// Tracking statistics of one cycle (or one horizon).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct CycleStats {
    /// Objective f over the interval (the paper's Eq. 8 when it is one cycle).
    pub objective: f64,
    /// RMS error of ψ, θ, φ (degrees, for people).
    pub rms_deg: [f64; 3],
    /// Largest error of ψ, θ, φ at the step ends (degrees).
    pub max_deg: [f64; 3],
}

/// Result of [`Simulator::run_cycles`].
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct RunSummary {
    /// Cycles asked for.
    pub cycles: usize,
    /// Simulated time reached (s from t0).
    pub duration_s: f64,
    /// `None` when the run finished; else the failure.
    pub failure: Option<Status>,
    /// Objective: the tracking cost per cycle when finished; J_cap·(2 − t_fail/(N·T)) when not.
    pub objective: f64,
    /// Statistics over the whole run (up to the failure).
    pub total: CycleStats,
    /// Statistics of each completed cycle.
    pub per_cycle: Vec<CycleStats>,
    /// State (q, q̇) at the end (rad, rad/s).
    pub final_state: [f64; 6],
    /// State at the start of the last cycle run (rad, rad/s): with `final_state`, the
    /// cycle-to-cycle mismatch of a (nearly) periodic gait.
    pub last_cycle_start_state: [f64; 6],
}

impl Simulator {
    fn stats_between(
        a: &Quadrature,
        b: &Quadrature,
        duration_s: f64,
        max_err: [f64; 3],
    ) -> CycleStats {
        let rms = |j: usize| {
            if duration_s > 0.0 {
                ((b.sq_err[j] - a.sq_err[j]).max(0.0) / duration_s)
                    .sqrt()
                    .to_degrees()
            } else {
                0.0
            }
        };
        CycleStats {
            objective: b.objective - a.objective,
            rms_deg: [rms(0), rms(1), rms(2)],
            max_deg: max_err.map(f64::to_degrees),
        }
    }

    /// Run `cycles` gait cycles from the current time; per-cycle and total statistics, and the
    /// objective (docs/MODEL.md §6; per cycle for several cycles). When `record` is given, the
    /// outputs at every step end (and the start) are appended to it.
    pub fn run_cycles(&mut self, cycles: usize, record: Option<&mut Vec<Outputs>>) -> RunSummary {
        self.run_cycles_with(cycles, record, None).0
    }

    /// [`Simulator::run_cycles`], returning the error that ended the run too, and, with
    /// `tangent` (and no `record`), advancing d(q, q̇)/dx₀ through the run's steps as
    /// [`Simulator::advance_with_tangent`] does. The summary is the same, bit for bit.
    pub fn run_cycles_with(
        &mut self,
        cycles: usize,
        mut record: Option<&mut Vec<Outputs>>,
        mut tangent: Option<&mut Matrix6<f64>>,
    ) -> (RunSummary, Option<ModelError>) {
        let period = self.ctx.model.period();
        let start = self.t;
        let q_start = self.quad;
        let mut per_cycle = Vec::with_capacity(cycles);
        let mut failure = None;
        let mut error = None;
        if let Some(r) = record.as_deref_mut() {
            r.push(self.outputs());
        }
        let mut last_cycle_start_state = self.state6();
        for c in 0..cycles {
            last_cycle_start_state = self.state6();
            let q_a = self.quad;
            let target = start + (c + 1) as f64 * period;
            let total_max = self.quad.max_err;
            self.quad.max_err = [0.0; 3];
            let res = match (record.as_deref_mut(), tangent.as_deref_mut()) {
                (Some(r), _) => self.advance_with(target, &mut |s| r.push(s.outputs())),
                (None, Some(t)) => self.advance_with_tangent(target, t),
                (None, None) => self.advance_to(target),
            };
            let cycle_max = self.quad.max_err;
            for j in 0..3 {
                self.quad.max_err[j] = total_max[j].max(cycle_max[j]);
            }
            if let Err(e) = res {
                failure = Some(self.status.clone());
                error = Some(e);
                break;
            }
            per_cycle.push(Self::stats_between(&q_a, &self.quad, period, cycle_max));
        }
        let duration_s = self.t - start;
        let total = Self::stats_between(&q_start, &self.quad, duration_s, self.quad.max_err);
        let objective = match &failure {
            None => total.objective / cycles.max(1) as f64,
            Some(Status::Diverged { time_s, .. }) | Some(Status::Collapsed { time_s, .. }) => {
                let frac = ((time_s - start) / (cycles.max(1) as f64 * period)).clamp(0.0, 1.0);
                self.ctx.j_cap * (2.0 - frac)
            }
            Some(Status::Running) => 2.0 * self.ctx.j_cap,
        };
        let summary = RunSummary {
            cycles,
            duration_s,
            failure,
            objective,
            total,
            per_cycle,
            final_state: self.state6(),
            last_cycle_start_state,
        };
        (summary, error)
    }
}
