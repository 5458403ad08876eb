//! The simulator's equations for a host's integrator (FMI Model Exchange): the continuous
//! state x = (ψ, θ, φ, ψ̇, θ̇, φ̇, J) — angles (rad), rates (rad/s) and the running objective
//! J (the integral of §6) — its derivative from the same right-hand side the simulator's own
//! RK4 uses, the stance half cycle as a discrete state that changes only at the time events
//! T/2·k, and the event indicators of the two ways a run ends (docs/MODEL.md §4–5): the margin of
//! each angle to the divergence limit and of each acting spring to the 1 mm length.
//!
//! The right-hand side of a stage is bit for bit the one of [`Simulator::advance_to`]: a host
//! that takes RK4 steps on the simulator's grid reproduces its run to round-off.

use crate::model::error::ModelError;
use crate::model::kinematics::{PelvisKinematics, Side};
use crate::model::springs::rod_length_and_rate;
use crate::sim::simulator::Simulator;
use nalgebra::Vector3;

/// Length of the Model Exchange state vector: q (3), q̇ (3), J.
pub const ME_STATES: usize = 7;
/// Event indicators before the springs': one per angle.
pub const ME_ANGLE_INDICATORS: usize = 3;

impl Simulator {
    /// The stance half cycle (index k of [k·T/2, (k + 1)·T/2)) a run at `t_s` is in, a time
    /// within 1e-9 s before a switch counting as after it (the index an event at `t_s` sets).
    pub fn half_index_at(&self, t_s: f64) -> i64 {
        let half = 0.5 * self.model().period();
        ((t_s + 1e-9) / half).floor() as i64
    }

    /// The end of half cycle `half_index` (s): the next stance switch, a time event.
    pub fn switch_after(&self, half_index: i64) -> f64 {
        (half_index + 1) as f64 * 0.5 * self.model().period()
    }

    /// The Model Exchange state (q, q̇, J) (rad, rad/s, objective units).
    pub fn me_state(&self) -> [f64; ME_STATES] {
        let (q, qd) = (self.q, self.qd);
        [q.x, q.y, q.z, qd.x, qd.y, qd.z, self.quad.objective]
    }

    /// Set the time (s) and the Model Exchange state (q, q̇, J), as a host's integrator does.
    pub fn set_me_point(&mut self, t_s: f64, x: &[f64; ME_STATES]) {
        self.t = t_s;
        self.q = Vector3::new(x[0], x[1], x[2]);
        self.qd = Vector3::new(x[3], x[4], x[5]);
        self.quad.objective = x[6];
    }

    /// Set the time (s) only.
    pub fn set_time(&mut self, t_s: f64) {
        self.t = t_s;
    }

    /// dx/dt at the current time and state with the stance of half cycle `half_index`: (q̇,
    /// q̈, the objective's integrand). The 1 mm rule is not applied here (it is an event
    /// indicator); a singular balance is an error.
    pub fn me_derivatives(&self, half_index: i64) -> Result<[f64; ME_STATES], ModelError> {
        let side = Side::of_half_cycle(half_index);
        let ts = self.ctx.model.time_sample(self.t, side);
        let (q, qd) = (self.q, self.qd);
        let y = [q.x, q.y, q.z, qd.x, qd.y, qd.z, 0.0, 0.0, 0.0, 0.0];
        let d = self.deriv10(&ts, self.t, &y, 0.0)?;
        Ok([d[0], d[1], d[2], d[3], d[4], d[5], d[6]])
    }

    /// The event indicators at the current time and state, into `z` (3 + one per rod):
    /// limit − |q_j| (rad) for each angle, then L_i − 1 mm (m) for each rod that acts (a
    /// spring or a damper), and 1 m for a rod that does not. A run ends when one of them
    /// becomes negative.
    pub fn me_event_indicators(&self, z: &mut [f64]) {
        let limit = self.ctx.config.divergence_limit_rad;
        for (zj, qj) in z.iter_mut().zip(self.q.iter()) {
            *zj = limit - qj.abs();
        }
        let g = self.ctx.model.gait.sample(self.t);
        let kin = PelvisKinematics::new(&self.q, &self.qd);
        let min_len = self.ctx.model.options.spring_min_length_m;
        for (i, rod) in self.device.rods.iter().enumerate() {
            z[ME_ANGLE_INDICATORS + i] = if rod.acts() {
                let len = rod_length_and_rate(rod, &kin, &g.r_g, &g.v_g).0;
                if len.is_finite() {
                    len - min_len
                } else {
                    -1.0
                }
            } else {
                1.0
            };
        }
    }

    /// Why a run with indicators `z` ends, if one is ≤ 0 (for the log): the angle beyond the
    /// limit or the rod whose spring collapsed, as the simulator words it.
    pub fn me_end_reason(&self, z: &[f64]) -> Option<ModelError> {
        let k = z.iter().position(|v| *v <= 0.0)?;
        let limit = self.ctx.config.divergence_limit_rad;
        Some(if k < ME_ANGLE_INDICATORS {
            ModelError::Diverged {
                time_s: self.t,
                angle: crate::quantity::ANGLE_IDS[k],
                value_deg: self.q[k].to_degrees(),
                limit_deg: limit.to_degrees(),
            }
        } else {
            let min_length_m = self.ctx.model.options.spring_min_length_m;
            ModelError::SpringCollapsed {
                rod: k - ME_ANGLE_INDICATORS + 1,
                time_s: self.t,
                length_m: z[k] + min_length_m,
                min_length_m,
            }
        })
    }

    /// End the run for `e` (found by a host's event): the status says so, as after a
    /// divergence found by [`Simulator::advance_to`].
    pub fn end_with(&mut self, e: ModelError) -> ModelError {
        self.fail(e)
    }
}
