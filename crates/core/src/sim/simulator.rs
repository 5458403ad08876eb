//! The simulator: state, stepping (RK4 landing on every stance switch), divergence and
//! spring-collapse detection.

use crate::model::dual::Dual6;
use crate::model::dynamics::{Device, Instant, Model, TimeSample};
use crate::model::error::ModelError;
use crate::model::scalar::{self, Real};
use crate::model::Design;
use crate::quantity::{self, Named};
use crate::sim::context::SimContext;
use crate::sim::output::Output;
use crate::sim::run::{Quadrature, Status};
use crate::sim::step_check::{self, StepEvent, StepInterpolant};
use crate::sim::table::{self, SegmentSteps};
use nalgebra::{Matrix6, Vector3};
use serde::{Deserialize, Serialize};
use std::sync::Arc;

/// Snapshot of a simulator's mutable state (for a host that saves and restores states).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct SimSnapshot {
    t: f64,
    q: [f64; 3],
    qd: [f64; 3],
    quad: Quadrature,
    status: Status,
    steps: u64,
    tau_ext_n: [f64; 3],
    f_ext_n: f64,
    ability: f64,
    t0: f64,
}

impl SimSnapshot {
    /// Time of the snapshot (s).
    pub fn time_s(&self) -> f64 {
        self.t
    }

    /// Start time t0 of the run it was taken from (s).
    pub fn start_s(&self) -> f64 {
        self.t0
    }

    /// Check a snapshot that came from outside (a deserialized FMU state) as strictly as set
    /// values: every number finite, each pelvis angle within ±π rad, the ability in [0, 1].
    /// The error names the value (`pelvis.theta`, rad) and, when out of range, the range.
    pub fn validate(&self) -> Result<(), ModelError> {
        let finite = |name: String, v: f64| {
            if v.is_finite() {
                Ok(())
            } else {
                Err(ModelError::NotFinite { name, value: v })
            }
        };
        finite("time t (s)".into(), self.t)?;
        finite("start time t0 (s)".into(), self.t0)?;
        for j in 0..3 {
            let angle = Output::Angle(j).name();
            finite(format!("pelvis angle {angle} (rad)"), self.q[j])?;
            if self.q[j].abs() > std::f64::consts::PI {
                return Err(ModelError::InvalidParameter {
                    name: angle,
                    value: self.q[j],
                    reason: "a pelvis angle lies in [-π, π] rad".into(),
                });
            }
            finite(
                format!("pelvis rate {} (rad/s)", Output::Rate(j).name()),
                self.qd[j],
            )?;
            finite(format!("external hip torque {j} (N·m)"), self.tau_ext_n[j])?;
            finite(
                format!("objective squared error {j} (rad²·s)"),
                self.quad.sq_err[j],
            )?;
            finite(
                format!("objective largest error {j} (rad)"),
                self.quad.max_err[j],
            )?;
        }
        finite("external support force (N)".into(), self.f_ext_n)?;
        finite("running objective".into(), self.quad.objective)?;
        quantity::check_admissible(Named::Ability, self.ability)?;
        match &self.status {
            Status::Running => Ok(()),
            Status::Diverged { time_s, .. } | Status::Collapsed { time_s, .. } => {
                finite("time of the end of the run (s)".into(), *time_s)
            }
        }
    }
}

/// The pelvis simulator.
#[derive(Clone, Debug)]
pub struct Simulator {
    pub(super) ctx: Arc<SimContext>,
    pub(super) device: Device,
    pub(super) design: Design,
    pub(super) ability: f64,
    pub(super) tau_ext_n: Vector3<f64>,
    pub(super) f_ext_n: f64,
    pub(super) t0: f64,
    pub(super) t: f64,
    pub(super) q: Vector3<f64>,
    pub(super) qd: Vector3<f64>,
    pub(super) quad: Quadrature,
    pub(super) status: Status,
    pub(super) steps: u64,
}

/// The integrated state in the kernel's scalar `S`: (q, q̇) (rad, rad/s), and the four
/// quadratures of the objective (∫ integrand, ∫ e_j²), which are values only.
#[derive(Clone, Copy, Debug)]
struct Y<S> {
    x: [S; 6],
    quad: [f64; 4],
}

/// The time-only data of one RK4 stage instant of a simulator: the model's [`Instant`] of the
/// device and the stance hip torque and desired angles there. Built once per distinct instant
/// ([`SegmentStages`]): an RK4 step's middle serves its k2 and k3, its end the next step's
/// k1.
#[derive(Clone, Debug)]
pub(super) struct Stage<'a> {
    /// The model's per-instant data.
    pub(super) inst: Instant<'a>,
    /// The actual time (s): the time of the sample shifted to the run's cycle, for errors.
    pub(super) t_actual: f64,
    /// The stance hip torque τ = a·τ_d + τ_ext (N·m, N frame).
    pub(super) tau_n: Vector3<f64>,
    /// The desired angles q_d (rad).
    pub(super) q_d: Vector3<f64>,
}

/// The stage instants of the RK4 steps of one segment (one stance): per step the middle
/// instant (shared by k2 and k3) and the end instant, which the next step takes as its start
/// when it is the same sample (always, within a segment). The start and end live in two slots
/// that swap roles each step, so the carried instant is not copied, and a new instant is
/// computed in its slot ([`Instant::update`]), not moved there. Never carried across
/// segments: a new segment (a stance switch) makes new stages.
pub(super) struct SegmentStages<'a> {
    dev: &'a Device,
    ends: [Option<Stage<'a>>; 2],
    middle: Option<Stage<'a>>,
    parity: usize,
}

impl<'a> SegmentStages<'a> {
    /// No stage yet, for the device `dev`.
    pub(super) fn new(dev: &'a Device) -> Self {
        SegmentStages {
            dev,
            ends: [None, None],
            middle: None,
            parity: 0,
        }
    }

    /// The stage instants (start, middle, end) of `sim`'s step from `ta` to `tb` (s) with time
    /// samples `samples` (start, middle, end): the start is the step before's end when that is
    /// the same instant (its actual and its sample time), else it is built.
    #[inline]
    pub(super) fn step(
        &mut self,
        sim: &Simulator,
        ta: f64,
        tb: f64,
        samples: &[TimeSample],
    ) -> [&Stage<'a>; 3] {
        let dev = self.dev;
        let [a, b] = &mut self.ends;
        let (start_slot, end_slot) = if self.parity == 0 { (a, b) } else { (b, a) };
        self.parity ^= 1;
        let carried =
            matches!(start_slot, Some(st) if st.t_actual == ta && st.inst.t == samples[0].t);
        let start = if carried {
            &*start_slot.get_or_insert_with(|| sim.stage(dev, &samples[0], ta))
        } else {
            renew(start_slot, sim, dev, &samples[0], ta)
        };
        let tm = ta + 0.5 * (tb - ta);
        let middle = renew(&mut self.middle, sim, dev, &samples[1], tm);
        let end = renew(end_slot, sim, dev, &samples[2], tb);
        [start, middle, end]
    }
}

/// `slot` made the stage of time sample `ts` at the actual time `t_actual` (s), in place when
/// it holds one.
#[inline]
fn renew<'s, 'a>(
    slot: &'s mut Option<Stage<'a>>,
    sim: &Simulator,
    dev: &'a Device,
    ts: &TimeSample,
    t_actual: f64,
) -> &'s Stage<'a> {
    if let Some(st) = slot.as_mut() {
        sim.restage(st, ts, t_actual);
    }
    slot.get_or_insert_with(|| sim.stage(dev, ts, t_actual))
}

/// The values (real parts) of a state.
#[inline(always)]
fn re6<S: Real>(x: &[S; 6]) -> [f64; 6] {
    x.map(|v| v.re())
}

impl Simulator {
    /// A simulator for `design` and pelvic ability `ability` ∈ [0, 1], started at `t0_s` from
    /// the reference state (q_d(t0), q̇_d(t0)); unstretched lengths are fixed there.
    pub fn new(
        ctx: Arc<SimContext>,
        design: &Design,
        ability: f64,
        t0_s: f64,
    ) -> Result<Self, ModelError> {
        quantity::check_admissible(Named::Ability, ability)?;
        if !t0_s.is_finite() {
            return Err(ModelError::NotFinite {
                name: "t0_s".into(),
                value: t0_s,
            });
        }
        let device = ctx.model.build_device(design, t0_s)?;
        let g = ctx.model.gait.sample(t0_s);
        Ok(Simulator {
            ctx,
            device,
            design: design.clone(),
            ability,
            tau_ext_n: Vector3::zeros(),
            f_ext_n: 0.0,
            t0: t0_s,
            t: t0_s,
            q: g.q_d,
            qd: g.qd_d,
            quad: Quadrature::default(),
            status: Status::Running,
            steps: 0,
        })
    }

    /// The shared context.
    pub fn context(&self) -> &Arc<SimContext> {
        &self.ctx
    }
    /// The model.
    pub fn model(&self) -> &Model {
        &self.ctx.model
    }
    /// The design simulated.
    pub fn design(&self) -> &Design {
        &self.design
    }
    /// The built device (unstretched lengths, …).
    pub fn device(&self) -> &Device {
        &self.device
    }
    /// Current time (s).
    pub fn time(&self) -> f64 {
        self.t
    }
    /// Pelvis angles (rad).
    pub fn q(&self) -> Vector3<f64> {
        self.q
    }
    /// Pelvis angular rates (rad/s).
    pub fn qd(&self) -> Vector3<f64> {
        self.qd
    }
    /// Run status.
    pub fn status(&self) -> &Status {
        &self.status
    }
    /// Accepted RK4 steps since the start.
    pub fn steps(&self) -> u64 {
        self.steps
    }
    /// Objective accumulated since t0.
    pub fn objective_so_far(&self) -> f64 {
        self.quad.objective
    }
    /// Pelvic ability a.
    pub fn ability(&self) -> f64 {
        self.ability
    }

    /// Set the state (q, q̇) (rad, rad/s), e.g. for a perturbation or a cycle map.
    pub fn set_state(&mut self, q: Vector3<f64>, qd: Vector3<f64>) {
        self.q = q;
        self.qd = qd;
    }

    /// Restart the integration at time `t_s` (s, ≥ t0) from the state (q, q̇) (rad, rad/s): one
    /// segment of a multiple-shooting cycle. The device (its unstretched lengths, fixed at t0)
    /// and the inputs are kept; the objective's quadrature restarts from zero.
    pub fn start_segment(
        &mut self,
        t_s: f64,
        q: Vector3<f64>,
        qd: Vector3<f64>,
    ) -> Result<(), ModelError> {
        if !t_s.is_finite() {
            return Err(ModelError::NotFinite {
                name: "t_s".into(),
                value: t_s,
            });
        }
        if t_s < self.t0 {
            return Err(ModelError::TimeBackwards {
                from_s: self.t0,
                to_s: t_s,
            });
        }
        self.t = t_s;
        self.q = q;
        self.qd = qd;
        self.quad = Quadrature::default();
        self.status = Status::Running;
        self.steps = 0;
        Ok(())
    }

    /// Set the pelvic ability a ∈ [0, 1].
    pub fn set_ability(&mut self, a: f64) -> Result<(), ModelError> {
        quantity::check_admissible(Named::Ability, a)?;
        self.ability = a;
        Ok(())
    }

    /// External inputs, held until changed: a stance-hip torque (N·m, N frame) added to the
    /// patient's, and an extra upward force at the pelvis COM (N).
    pub fn set_inputs(&mut self, tau_ext_n: Vector3<f64>, f_ext_n: f64) -> Result<(), ModelError> {
        for (i, v) in tau_ext_n
            .iter()
            .chain(std::iter::once(&f_ext_n))
            .enumerate()
        {
            if !v.is_finite() {
                return Err(ModelError::NotFinite {
                    name: ["tau_ext_x", "tau_ext_y", "tau_ext_z", "f_ext"][i].into(),
                    value: *v,
                });
            }
        }
        self.tau_ext_n = tau_ext_n;
        self.f_ext_n = f_ext_n;
        Ok(())
    }

    /// Change the design during a run (a tunable parameter of a host): the device is rebuilt with
    /// unstretched lengths for the original start time t0, the state is kept. On error nothing
    /// changes.
    pub fn set_design(&mut self, design: &Design) -> Result<(), ModelError> {
        self.device = self.ctx.model.build_device(design, self.t0)?;
        self.design = design.clone();
        Ok(())
    }

    /// Restart from the reference state at `t0_s` (unstretched lengths fixed anew there).
    pub fn reset(&mut self, t0_s: f64) -> Result<(), ModelError> {
        *self = Simulator::new(self.ctx.clone(), &self.design, self.ability, t0_s)?;
        Ok(())
    }

    /// Snapshot of the mutable state.
    pub fn snapshot(&self) -> SimSnapshot {
        SimSnapshot {
            t: self.t,
            q: self.q.into(),
            qd: self.qd.into(),
            quad: self.quad,
            status: self.status.clone(),
            steps: self.steps,
            tau_ext_n: self.tau_ext_n.into(),
            f_ext_n: self.f_ext_n,
            ability: self.ability,
            t0: self.t0,
        }
    }

    /// Restore a snapshot taken from a simulator of the same design; the unstretched lengths are
    /// rebuilt for the snapshot's start time.
    pub fn restore(&mut self, s: &SimSnapshot) -> Result<(), ModelError> {
        if s.t0 != self.t0 {
            self.device = self.ctx.model.build_device(&self.design, s.t0)?;
        }
        self.t = s.t;
        self.q = s.q.into();
        self.qd = s.qd.into();
        self.quad = s.quad;
        self.status = s.status.clone();
        self.steps = s.steps;
        self.tau_ext_n = s.tau_ext_n.into();
        self.f_ext_n = s.f_ext_n;
        self.ability = s.ability;
        self.t0 = s.t0;
        Ok(())
    }

    /// The time-only data of the stage instant of time sample `ts` at the actual time
    /// `t_actual` (s) for the device `dev` (this simulator's).
    #[inline]
    fn stage<'a>(&self, dev: &'a Device, ts: &TimeSample, t_actual: f64) -> Stage<'a> {
        Stage {
            inst: self.ctx.model.instant(dev, ts),
            t_actual,
            tau_n: self.hip_torque_n(ts),
            q_d: ts.q_d,
        }
    }

    /// The patient's stance hip torque at time sample `ts`: τ = a·τ_d + τ_ext (N·m, N frame).
    #[inline]
    pub(super) fn hip_torque_n(&self, ts: &TimeSample) -> Vector3<f64> {
        ts.tau_d * self.ability + self.tau_ext_n
    }

    /// Make `st` the stage instant of time sample `ts` at `t_actual` (s), in place: what
    /// [`Simulator::stage`] builds for its device.
    #[inline]
    fn restage(&self, st: &mut Stage, ts: &TimeSample, t_actual: f64) {
        st.inst.update(&self.ctx.model, ts);
        st.t_actual = t_actual;
        st.tau_n = self.hip_torque_n(ts);
        st.q_d = ts.q_d;
    }

    /// q̈ (rad/s²) at the stage instant `st` and state (q, q̇) (rad, rad/s); springs shorter
    /// than `min_length_m` (m) end the run, an error carrying the actual time.
    #[inline]
    fn qdd_at<S: Real>(
        &self,
        st: &Stage,
        q: &Vector3<S>,
        qd: &Vector3<S>,
        min_length_m: f64,
    ) -> Result<Vector3<S>, ModelError> {
        self.ctx
            .model
            .forward_at(&st.inst, q, qd, &st.tau_n, self.f_ext_n, min_length_m)
            .map_err(|e| match e {
                ModelError::SpringCollapsed {
                    rod,
                    length_m,
                    min_length_m,
                    ..
                } => ModelError::SpringCollapsed {
                    rod,
                    time_s: st.t_actual,
                    length_m,
                    min_length_m,
                },
                ModelError::Singular { .. } => ModelError::Singular {
                    time_s: st.t_actual,
                },
                other => other,
            })
    }

    /// The right-hand side at (q, q̇) = `x` at the stage instant `st`: (q̇, q̈) in the kernel's
    /// scalar, and the objective's integrands (values); springs shorter than `min_length_m`
    /// (m) end the run (the 1 mm rule at a point of the solution, 0 at a stage state).
    #[inline]
    fn deriv<S: Real>(
        &self,
        st: &Stage,
        x: &[S; 6],
        min_length_m: f64,
    ) -> Result<Y<S>, ModelError> {
        let q = Vector3::new(x[0], x[1], x[2]);
        let qd = Vector3::new(x[3], x[4], x[5]);
        let qdd = self.qdd_at(st, &q, &qd, min_length_m)?;
        let e = scalar::re(&q) - st.q_d;
        let tun = &self.ctx.config.tunnel;
        Ok(Y {
            x: [qd.x, qd.y, qd.z, qdd.x, qdd.y, qdd.z],
            quad: [tun.integrand(&e), e.x * e.x, e.y * e.y, e.z * e.z],
        })
    }

    /// One RK4 step from `ta` to `tb` (s) at the stage instants `st` (start, middle, end).
    #[inline]
    fn rk4<S: Real>(
        &self,
        st: [&Stage; 3],
        ta: f64,
        tb: f64,
        y: &Y<S>,
    ) -> Result<Y<S>, ModelError> {
        let h = tb - ta;
        let add = |y: &Y<S>, k: &Y<S>, c: f64| {
            let mut o = y.x;
            for (oi, ki) in o.iter_mut().zip(&k.x) {
                *oi += *ki * c;
            }
            o
        };
        // k1 is at a point of the solution; the other stages are predictor states, which
        // never decide a collapse (docs/MODEL.md §4): the accepted step's interpolant does.
        let k1 = self.deriv(st[0], &y.x, self.ctx.model.options.spring_min_length_m)?;
        let k2 = self.deriv(st[1], &add(y, &k1, 0.5 * h), 0.0)?;
        let k3 = self.deriv(st[1], &add(y, &k2, 0.5 * h), 0.0)?;
        let k4 = self.deriv(st[2], &add(y, &k3, h), 0.0)?;
        let mut o = *y;
        let c = h / 6.0;
        for i in 0..6 {
            o.x[i] += (k1.x[i] + (k2.x[i] + k3.x[i]) * 2.0 + k4.x[i]) * c;
        }
        for i in 0..4 {
            o.quad[i] += c * (k1.quad[i] + 2.0 * (k2.quad[i] + k3.quad[i]) + k4.quad[i]);
        }
        Ok(o)
    }

    /// The right-hand side (q̇, q̈, the objective's four integrands) at time sample `ts` and
    /// state `y` (q, q̇ first), with springs shorter than `min_length_m` (m) collapsed.
    pub(super) fn deriv10(
        &self,
        ts: &TimeSample,
        t_actual: f64,
        y: &[f64; 10],
        min_length_m: f64,
    ) -> Result<[f64; 10], ModelError> {
        let x = [y[0], y[1], y[2], y[3], y[4], y[5]];
        let st = self.stage(&self.device, ts, t_actual);
        let d = self.deriv(&st, &x, min_length_m)?;
        let (a, b) = (d.x, d.quad);
        Ok([a[0], a[1], a[2], a[3], a[4], a[5], b[0], b[1], b[2], b[3]])
    }

    /// Advance to `t_end_s` (s). Steps land on every stance switch and on `t_end_s`. A target
    /// within 1e-9 s of the current time is a no-op. After a divergence or collapse the
    /// simulator stays where it failed and returns [`ModelError::Ended`] on further calls.
    pub fn advance_to(&mut self, t_end_s: f64) -> Result<(), ModelError> {
        self.advance_with(t_end_s, &mut |_| {})
    }

    /// As [`Simulator::advance_to`], calling `on_step` after every accepted step.
    pub fn advance_with(
        &mut self,
        t_end_s: f64,
        on_step: &mut dyn FnMut(&Simulator),
    ) -> Result<(), ModelError> {
        let mut x = self.state6();
        self.advance_generic(t_end_s, &mut x, on_step)
    }

    /// As [`Simulator::advance_to`], carrying the derivative of the state with respect to a
    /// start state along: `tangent` holds d(q, q̇)/dx₀ at the current time (the identity when
    /// x₀ is the current state) and is advanced through the same RK4 steps and stance switches
    /// (the derivative of the discrete map; [`Dual6`] arithmetic, docs/MODEL.md §9.2). The
    /// state's values are those [`Simulator::advance_to`] computes, bit for bit. After a failure
    /// `tangent` is left as it was.
    pub fn advance_with_tangent(
        &mut self,
        t_end_s: f64,
        tangent: &mut Matrix6<f64>,
    ) -> Result<(), ModelError> {
        let s = self.state6();
        let mut x = [Dual6::default(); 6];
        for (i, xi) in x.iter_mut().enumerate() {
            xi.re = s[i];
            for j in 0..6 {
                xi.eps[j] = tangent[(i, j)];
            }
        }
        self.advance_generic(t_end_s, &mut x, &mut |_| {})?;
        for (i, xi) in x.iter().enumerate() {
            for j in 0..6 {
                tangent[(i, j)] = xi.eps[j];
            }
        }
        Ok(())
    }

    /// Advance from the state `x` (whose values are the current state) to `t_end_s` (s).
    fn advance_generic<S: Real>(
        &mut self,
        t_end_s: f64,
        x: &mut [S; 6],
        on_step: &mut dyn FnMut(&Simulator),
    ) -> Result<(), ModelError> {
        if let Status::Diverged { message, .. } | Status::Collapsed { message, .. } = &self.status {
            return Err(ModelError::Ended {
                cause: message.clone(),
            });
        }
        if !t_end_s.is_finite() {
            return Err(ModelError::NotFinite {
                name: "t_end_s".into(),
                value: t_end_s,
            });
        }

        if t_end_s < self.t - table::SEGMENT_TOL_S {
            return Err(ModelError::TimeBackwards {
                from_s: self.t,
                to_s: t_end_s,
            });
        }
        let half = 0.5 * self.ctx.model.period();
        while let Some((seg_end, half_index)) = table::next_segment(self.t, t_end_s, half) {
            self.integrate_segment(seg_end, half_index, x, on_step)?;
        }
        Ok(())
    }

    /// Integrate from the current time to `seg_end` within half cycle `half_index`.
    fn integrate_segment<S: Real>(
        &mut self,
        seg_end: f64,
        half_index: i64,
        x: &mut [S; 6],
        on_step: &mut dyn FnMut(&Simulator),
    ) -> Result<(), ModelError> {
        let ctx = self.ctx.clone();
        let model = &ctx.model;
        let mut grid = SegmentSteps::new(&ctx, self.t, seg_end, half_index);
        let mut y = Y {
            x: *x,
            quad: [0.0; 4],
        };
        let limit = ctx.config.divergence_limit_rad;
        // Per rod, a lower bound of its length at the current time (unknown at the start of a
        // segment): most steps then need no trigonometry for the 1 mm rule.
        let mut shortest = vec![f64::NEG_INFINITY; self.device.rods.len()];
        // The device does not change within a segment; its copy lets the stage instants
        // outlive a step while the step's end updates the simulator.
        let device = self.device.clone();
        let mut stages = SegmentStages::new(&device);
        for k in 0..grid.steps() {
            let (ta, tb, samples) = grid.step(k);
            let st = stages.step(self, ta, tb, samples);
            let y1 = match self.rk4(st, ta, tb, &y) {
                Ok(v) => v,
                Err(e) => {
                    let message = e.to_string();
                    self.status = match e {
                        ModelError::SpringCollapsed { time_s, .. } => {
                            Status::Collapsed { time_s, message }
                        }
                        _ => Status::Diverged {
                            time_s: tb,
                            message,
                        },
                    };
                    return Err(e);
                }
            };
            // A non-finite state ends the run at the step's end.
            let (ya, yb) = (re6(&y.x), re6(&y1.x));
            if yb.iter().any(|v| !v.is_finite()) {
                return Err(self.fail(ModelError::Diverged {
                    time_s: tb,
                    angle: "state",
                    value_deg: f64::NAN,
                    limit_deg: limit.to_degrees(),
                }));
            }
            // The continuous run over the step: an angle beyond the limit or a spring below
            // 1 mm anywhere in it, at the located time (docs/MODEL.md §4–5).
            let ip = StepInterpolant::new(&ya, &yb, &samples[0], &samples[2]);
            let min_len = model.options.spring_min_length_m;
            match step_check::first_event(&self.device, &ip, limit, min_len, &mut shortest) {
                Some(StepEvent::Diverged {
                    time_s,
                    angle,
                    value_rad,
                }) => {
                    return Err(self.fail(ModelError::Diverged {
                        time_s,
                        angle: crate::quantity::ANGLE_IDS[angle],
                        value_deg: value_rad.to_degrees(),
                        limit_deg: limit.to_degrees(),
                    }))
                }
                Some(StepEvent::Collapsed {
                    time_s,
                    rod,
                    length_m,
                }) => {
                    return Err(self.fail(ModelError::SpringCollapsed {
                        rod: rod + 1,
                        time_s,
                        length_m,
                        min_length_m: min_len,
                    }))
                }
                None => {}
            }
            // Accept.
            self.quad.objective += y1.quad[0] - y.quad[0];
            for j in 0..3 {
                self.quad.sq_err[j] += y1.quad[1 + j] - y.quad[1 + j];
            }
            let qd_end = &samples[2].q_d;
            for j in 0..3 {
                self.quad.max_err[j] = self.quad.max_err[j].max((yb[j] - qd_end[j]).abs());
            }
            y = y1;
            *x = y.x;
            self.q = Vector3::new(yb[0], yb[1], yb[2]);
            self.qd = Vector3::new(yb[3], yb[4], yb[5]);
            self.t = tb;
            self.steps += 1;
            on_step(self);
        }
        Ok(())
    }

    /// End the run with `e` (a divergence or a collapse at its time): the status says so, the
    /// state stays at the last accepted step.
    pub(super) fn fail(&mut self, e: ModelError) -> ModelError {
        let message = e.to_string();
        self.status = match e {
            ModelError::SpringCollapsed { time_s, .. } => Status::Collapsed { time_s, message },
            ModelError::Diverged { time_s, .. } => Status::Diverged { time_s, message },
            _ => Status::Diverged {
                time_s: self.t,
                message,
            },
        };
        e
    }

    /// (q, q̇) as one array (rad, rad/s).
    pub fn state6(&self) -> [f64; 6] {
        [
            self.q.x, self.q.y, self.q.z, self.qd.x, self.qd.y, self.qd.z,
        ]
    }
}
