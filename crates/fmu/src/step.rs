//! `fmi2DoStep` of this model: the time checks, one `Simulator::advance_to` with the inputs
//! held, the divergence as `fmi2Discard`, the stance-switch events and the once-per-run
//! out-of-reach message.

use crate::error::PelvisError;
use crate::instance::PelvisFmu;
use fmi_glue::instance::time_tolerance;
use fmi_glue::{Category, Context, Status};
use nalgebra::Vector3;
use pelvic_core::sim::Status as SimStatus;

/// The admissible range of every time of the FMU is [−`TIME_LIMIT_S`, +`TIME_LIMIT_S`] s
/// (start, stop, the end of every step, the time of a deserialized state). The simulator
/// lands on stance switches and on requested times with an absolute tolerance of 1e-9 s;
/// at |t| = 1e6 s one f64 ulp is 2⁻³³ s ≈ 1.2e-10 s, below it, while at 1e7 s it is
/// 1.9e-9 s, above it (and at ≈ 1e16 s one ulp exceeds 1 s, so t + k·h stops moving and
/// the time loop never ends). 1e6 s (11.6 days of walking) is far beyond any gait session.
pub const TIME_LIMIT_S: f64 = 1e6;

/// The most RK4 steps one `fmi2DoStep` may take: a longer step is refused with `fmi2Error`
/// before any work, so no call blocks the importer for long. Measured through the C ABI
/// (release build, the FMU's on-the-fly time samples): 1e6 steps took 1.9 s, so 2e5 steps
/// are ≈ 0.4 s. It still allows 0.2 s steps at the smallest `solver.max_step` (1e-6 s) and
/// ≈ 1400 s at the default (7.2 ms). A step of h seconds takes at most
/// h / max_step + h / (T/2) + 2 steps (each interval between stance switches is cut into
/// equal steps ≤ max_step).
pub const MAX_STEPS_PER_DO_STEP: u64 = 200_000;

/// A time within [−[`TIME_LIMIT_S`], +[`TIME_LIMIT_S`]] s, else
/// [`PelvisError::TimeOutOfRange`] naming it.
pub(crate) fn check_time(what: &'static str, value_s: f64) -> Result<(), PelvisError> {
    if value_s.abs() <= TIME_LIMIT_S {
        Ok(())
    } else {
        Err(PelvisError::TimeOutOfRange { what, value_s })
    }
}

/// The RK4 steps a step of `h_s` takes at most (with max step `max_step_s` and half
/// period `half_s`), and the longest step that stays within [`MAX_STEPS_PER_DO_STEP`].
pub(crate) fn step_budget(h_s: f64, max_step_s: f64, half_s: f64) -> (f64, f64) {
    let per_s = 1.0 / max_step_s + 1.0 / half_s;
    (
        h_s * per_s + 2.0,
        (MAX_STEPS_PER_DO_STEP as f64 - 2.0) / per_s,
    )
}

impl PelvisFmu {
    /// `fmi2DoStep(t, h)`: from the communication point `t` (which must match the FMU's
    /// time within [`time_tolerance`]) to `t + h` with the inputs held. A divergence or a
    /// collapsed spring ends the step with `fmi2Discard` (the glue moves to StepFailed;
    /// `fmi2LastSuccessfulTime` = the last good time, `fmi2Terminated` = true).
    pub(crate) fn step(&mut self, ctx: &Context, t: f64, h: f64) -> Result<Status, PelvisError> {
        let target = t + h;
        check_time(
            "the step's end currentCommunicationPoint + communicationStepSize",
            target,
        )?;
        let inputs = self.inputs;
        let logging_events = ctx.debug_enabled(Category::Events);
        let sim = self
            .sim
            .as_mut()
            .expect("a simulator exists after initialization");
        let max_step_s = self.params.case.max_step_s;
        let (steps, h_max_s) = step_budget(h, max_step_s, 0.5 * sim.model().period());
        if steps > MAX_STEPS_PER_DO_STEP as f64 {
            return Err(PelvisError::StepTooLong {
                h_s: h,
                max_step_s,
                steps,
                h_max_s,
            });
        }
        sim.set_inputs(Vector3::new(inputs[0], inputs[1], inputs[2]), inputs[3])?;
        let before = sim.time();
        let result = sim.advance_to(target);
        self.outputs = None;
        match result {
            Ok(()) => {
                self.time_s = target;
                self.run.last_successful_time_s = target;
                if logging_events {
                    self.log_switches(ctx, before, target);
                }
                self.check_reach(ctx);
                Ok(Status::Ok)
            }
            Err(e) => match sim.status().clone() {
                SimStatus::Diverged { time_s, message }
                | SimStatus::Collapsed { time_s, message } => {
                    let last = sim.time();
                    self.time_s = last;
                    self.run.last_successful_time_s = last;
                    self.run.terminated = true;
                    self.run.failure = Some(message.clone());
                    ctx.report(
                        Status::Discard,
                        Category::Events,
                        &format!(
                            "{}: {message}; the step from {t} s to {target} s is \
                             discarded, last successful time {last} s (failure found at \
                             {time_s} s); the outputs hold that last good state",
                            ctx.function()
                        ),
                    );
                    Ok(Status::Discard)
                }
                SimStatus::Running => Err(PelvisError::Simulator(e)),
            },
        }
    }

    fn log_switches(&self, ctx: &Context, from: f64, to: f64) {
        let Some(sim) = &self.sim else { return };
        let half = 0.5 * sim.model().period();
        let mut k = (from / half).floor() + 1.0;
        while k * half <= to + time_tolerance(to) {
            let ts = k * half;
            let side = if (k as i64).rem_euclid(2) == 0 {
                "right"
            } else {
                "left"
            };
            ctx.debug(Category::Events, || {
                format!("stance switch at t = {ts} s: the {side} leg is in stance")
            });
            k += 1.0;
        }
    }

    /// The once-per-run message of docs/MODEL.md §3 when the stance leg cannot reach: the reach
    /// ratio is the model's own ([`pelvic_core::model::Model::reach_ratio`]). The stance leg
    /// is kinematic only (the pelvis equations do not depend on it), so the step itself is
    /// exact: the message is always passed on, in the category `logStatusWarning` but with
    /// status `fmi2OK`, and the step returns `fmi2OK` (strict masters such as fmusim stop on
    /// any other status of `fmi2DoStep`, and the FMI Library checker counts every message
    /// logged with `fmi2Warning` as an FMU warning).
    fn check_reach(&mut self, ctx: &Context) {
        if self.run.reach_warned {
            return;
        }
        let Some(sim) = &self.sim else {
            return;
        };
        let t = sim.time();
        let ratio = sim.model().reach_ratio(t, &sim.q());
        if ratio <= 1.0 {
            return;
        }
        self.run.reach_warned = true;
        ctx.report(
            Status::Ok,
            Category::StatusWarning,
            &format!(
                "{}: at t = {t} s the stance leg cannot reach the belt (hip–ankle \
                 distance {:.4} × leg length): the knee is reported straight \
                 (stance.reach_ratio shows it); the pelvis motion is unaffected; logged once \
                 per run",
                ctx.function(),
                ratio
            ),
        );
    }
}
