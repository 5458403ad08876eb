//! Model Exchange of this model (FMI 2.0 and 3.0 alike, through the glue): the continuous
//! state x = (ψ, θ, φ, ψ̇, θ̇, φ̇, J) — the pelvis angles (rad), their rates (rad/s) and the
//! running objective `objective.value` — its derivative from the simulator's own right-hand
//! side, the stance switches as time events (every T/2, `nextEventTime`), and the event
//! indicators of the two ways a run ends (docs/MODEL.md §4–5): the margin of each angle to the
//! divergence limit and of each acting spring to 1 mm. A crossing ends the run at the next
//! event update with `terminateSimulation` and the reason logged.
//!
//! The stance side is a discrete state: it changes only at a time event, so between events
//! the equations are those of one stance leg, whatever time the host's integrator tries
//! (its trial steps may pass the switch before it lands on it).

use crate::error::PelvisError;
use crate::instance::PelvisFmu;
use crate::rods::PerCount;
use crate::step::check_time;
use crate::variables::{by_name, n_rods, LocalId, N_RODS};
use fmi_glue::{Category, Context, ContinuousState, EventUpdate};
use nalgebra::Vector3;
use pelvic_core::sim::{ME_ANGLE_INDICATORS, ME_STATES};

/// Number of event indicators of the default (six-rod) FMU: one per angle, one per rod.
pub const N_INDICATORS: usize = ME_ANGLE_INDICATORS + N_RODS;

/// Number of event indicators of the device described now.
pub fn n_indicators() -> usize {
    ME_ANGLE_INDICATORS + n_rods()
}

/// The names of the state variables, in state-vector order, and of their derivatives.
const STATES: [(&str, &str); ME_STATES] = [
    ("pelvis.psi", "pelvis.psi_dot"),
    ("pelvis.theta", "pelvis.theta_dot"),
    ("pelvis.phi", "pelvis.phi_dot"),
    ("pelvis.psi_dot", "pelvis.psi_ddot"),
    ("pelvis.theta_dot", "pelvis.theta_ddot"),
    ("pelvis.phi_dot", "pelvis.phi_ddot"),
    ("objective.value", "objective.rate"),
];

/// The continuous states (value references from the table).
pub fn continuous_states() -> &'static [ContinuousState] {
    static S: PerCount<Vec<ContinuousState>> = PerCount::new();
    S.get(|| {
        let vr = |n: &str| {
            by_name(n)
                .expect("a state variable of the table")
                .value_reference
        };
        STATES
            .iter()
            .map(|(s, d)| ContinuousState {
                state_vr: vr(s),
                derivative_vr: vr(d),
            })
            .collect()
    })
}

/// The event-indicator variables (value references from the table).
pub fn event_indicators() -> &'static [u32] {
    static Z: PerCount<Vec<u32>> = PerCount::new();
    Z.get(|| {
        crate::variables::variables()
            .iter()
            .filter(|v| {
                matches!(
                    v.access,
                    crate::variables::Access::Local(
                        LocalId::AngleMargin(_) | LocalId::LengthMargin(_)
                    )
                )
            })
            .map(|v| v.value_reference)
            .collect()
    })
}

impl PelvisFmu {
    /// The simulator with the current inputs applied (they are held between calls).
    fn me_sim(&mut self) -> Result<&mut pelvic_core::sim::Simulator, PelvisError> {
        let inputs = self.inputs;
        let sim = self.ensure_sim()?;
        sim.set_inputs(Vector3::new(inputs[0], inputs[1], inputs[2]), inputs[3])?;
        Ok(sim)
    }

    /// `SetTime`: within the FMU's time range.
    pub(crate) fn me_set_time(&mut self, t_s: f64) -> Result<(), PelvisError> {
        check_time("the time", t_s)?;
        self.ensure_sim()?.set_time(t_s);
        self.time_s = t_s;
        self.outputs = None;
        Ok(())
    }

    /// `SetContinuousStates`: (q, q̇, J).
    pub(crate) fn me_set_states(&mut self, x: &[f64]) -> Result<(), PelvisError> {
        let x: [f64; ME_STATES] = x.try_into().expect("the glue checked the length");
        let t = self.time_s;
        self.ensure_sim()?.set_me_point(t, &x);
        self.outputs = None;
        Ok(())
    }

    /// `GetContinuousStates`.
    pub(crate) fn me_states(&mut self, x: &mut [f64]) -> Result<(), PelvisError> {
        x.copy_from_slice(&self.ensure_sim()?.me_state());
        Ok(())
    }

    /// `GetDerivatives`: the right-hand side with the stance of the current half cycle.
    pub(crate) fn me_derivatives(&mut self, dx: &mut [f64]) -> Result<(), PelvisError> {
        let half = self.run.stance_half;
        dx.copy_from_slice(&self.me_sim()?.me_derivatives(half)?);
        Ok(())
    }

    /// `GetEventIndicators`.
    pub(crate) fn me_indicators(&mut self, z: &mut [f64]) -> Result<(), PelvisError> {
        self.me_sim()?.me_event_indicators(z);
        Ok(())
    }

    /// The value of a local variable (a state derivative or an event indicator).
    pub(crate) fn read_local(&mut self, id: LocalId) -> Result<f64, PelvisError> {
        Ok(match id {
            LocalId::ObjectiveRate => {
                let mut dx = [0.0; ME_STATES];
                self.me_derivatives(&mut dx)?;
                dx[ME_STATES - 1]
            }
            LocalId::AngleMargin(j) => self.indicator(j)?,
            LocalId::LengthMargin(i) => self.indicator(ME_ANGLE_INDICATORS + i)?,
        })
    }

    fn indicator(&mut self, k: usize) -> Result<f64, PelvisError> {
        let mut z = vec![0.0; n_indicators()];
        self.me_indicators(&mut z)?;
        Ok(z[k])
    }

    /// The stance half cycle a Model Exchange run starts in (after initialization).
    pub(crate) fn me_start(&mut self) -> Result<(), PelvisError> {
        let t = self.time_s;
        let sim = self.ensure_sim()?;
        sim.set_time(t);
        self.run.stance_half = sim.half_index_at(t);
        Ok(())
    }

    /// One event update: a stance switch at a time event, the end of the run at a state
    /// event (an indicator ≤ 0: `terminateSimulation`, the reason logged), and the next time
    /// event.
    pub(crate) fn me_event_update(&mut self, ctx: &Context) -> Result<EventUpdate, PelvisError> {
        let was = self.run.stance_half;
        let sim = self.me_sim()?;
        let t = sim.time();
        let half = sim.half_index_at(t);
        let mut z = vec![0.0; n_indicators()];
        sim.me_event_indicators(&mut z);
        let end = sim.me_end_reason(&z).map(|e| sim.end_with(e).to_string());
        let next = sim.switch_after(half);
        self.outputs = None;
        if half != was {
            let side = if half.rem_euclid(2) == 0 {
                "right"
            } else {
                "left"
            };
            ctx.debug(Category::Events, || {
                format!("stance switch at t = {t} s: the {side} leg is in stance")
            });
            self.run.stance_half = half;
        }
        let mut u = EventUpdate {
            next_event_time_s: Some(next),
            ..EventUpdate::default()
        };
        if let Some(message) = end {
            ctx.report(
                fmi_glue::Status::Ok,
                Category::Events,
                &format!(
                    "event update: {message}; the simulation ends (terminateSimulation), the \
                     outputs hold the state at t = {t} s"
                ),
            );
            self.run.terminated = true;
            self.run.last_successful_time_s = t;
            self.run.failure = Some(message);
            u.terminate_simulation = true;
            u.next_event_time_s = None;
        }
        Ok(u)
    }
}
