//! `fmi2DoStep` of this model: the time checks, one `Simulator::advance_to` with the inputs
//! held, the divergence as `fmi2Discard`, the stance-switch events and the once-per-run
//! out-of-reach warning.

use crate::error::PelvisError;
use crate::instance::PelvisFmu;
use fmi2_glue::instance::time_tolerance;
use fmi2_glue::{Category, Context, Status};
use nalgebra::Vector3;
use pelvic_core::sim::Status as SimStatus;

impl PelvisFmu {
    /// `fmi2DoStep(t, h)`: from the communication point `t` (which must match the FMU's
    /// time within [`time_tolerance`]) to `t + h` with the inputs held. A divergence or a
    /// collapsed spring ends the step with `fmi2Discard` (the glue moves to StepFailed;
    /// `fmi2LastSuccessfulTime` = the last good time, `fmi2Terminated` = true).
    pub(crate) fn step(&mut self, ctx: &Context, t: f64, h: f64) -> Result<Status, PelvisError> {
        if !t.is_finite() || !h.is_finite() {
            return Err(PelvisError::StepNotFinite { t_s: t, h_s: h });
        }
        if h <= 0.0 {
            return Err(PelvisError::StepNotPositive { h_s: h });
        }
        let now = self.time_s;
        if (t - now).abs() > time_tolerance(now) {
            return Err(PelvisError::TimeMismatch { t_s: t, now_s: now });
        }
        let target = t + h;
        if let Some(stop) = self.experiment.stop_s {
            if target > stop + time_tolerance(stop) {
                return Err(PelvisError::PastStopTime {
                    target_s: target,
                    stop_s: stop,
                });
            }
        }
        let inputs = self.inputs;
        let logging_events = ctx.debug_enabled(Category::Events);
        let sim = self
            .sim
            .as_mut()
            .expect("a simulator exists after initialization");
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
                Ok(self.check_reach(ctx))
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
                            "fmi2DoStep: {message}; the step from {t} s to {target} s is \
                             discarded, last successful time {last} s (failure found at \
                             {time_s} s); the outputs hold that last good state"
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

    /// The once-per-run warning of MODEL.md §3 when the stance leg cannot reach: the reach
    /// ratio is the model's own ([`pelvic_core::model::Model::reach_ratio`]).
    fn check_reach(&mut self, ctx: &Context) -> Status {
        if self.run.reach_warned {
            return Status::Ok;
        }
        let Some(sim) = &self.sim else {
            return Status::Ok;
        };
        let t = sim.time();
        let ratio = sim.model().reach_ratio(t, &sim.q());
        if ratio <= 1.0 {
            return Status::Ok;
        }
        self.run.reach_warned = true;
        ctx.report(
            Status::Warning,
            Category::StatusWarning,
            &format!(
                "fmi2DoStep: at t = {t} s the stance leg cannot reach the belt (hip–ankle \
                 distance {:.4} × leg length): the knee is reported straight \
                 (stance.reach_ratio shows it); warned once per run",
                ratio
            ),
        );
        Status::Warning
    }
}
