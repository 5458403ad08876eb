//! The simulator: state, stepping, divergence detection, objective and outputs.

use crate::model::dynamics::{Device, Model, SpringState, TimeSample};
use crate::model::error::ModelError;
use crate::model::kinematics::Side;
use crate::model::Design;
use crate::quantity::{self, CaseValue, ANGLE_IDS};
use crate::sim::table::GaitTable;
use nalgebra::Vector3;
use serde::{Deserialize, Serialize};
use std::sync::Arc;

/// The tracking "tunnel" of the objective (MODEL.md §6): f = ∫ Σ_j ((q_j − q_dj)/d_j)^(n_j) dt.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Tunnel {
    /// Half-widths d_j for (ψ, θ, φ) (rad).
    pub width_rad: [f64; 3],
    /// Exponents n_j (|x|^n is used, so odd exponents are allowed too).
    pub exponent: [i32; 3],
}

impl Default for Tunnel {
    fn default() -> Self {
        Tunnel {
            width_rad: [0.01, 0.005, 0.005],
            exponent: [6, 6, 6],
        }
    }
}

impl Tunnel {
    /// Integrand Σ_j |e_j/d_j|^n_j for tracking error `e` (rad).
    #[inline]
    pub fn integrand(&self, e: &Vector3<f64>) -> f64 {
        (0..3)
            .map(|j| (e[j] / self.width_rad[j]).abs().powi(self.exponent[j]))
            .sum()
    }
}

/// Integrator and run settings.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct SimConfig {
    /// Largest RK4 step (s). Default 7.2 ms, 1/100 of a half cycle at T = 1.44 s, from the
    /// convergence study in the README: about 1e-7 rad over one cycle of the Table 2 design
    /// against a tight run, under the 1e-6 rad goal with a margin for stiffer designs.
    pub max_step_s: f64,
    /// A run stops as diverged when |ψ|, |θ| or |φ| exceeds this (rad); default 60°.
    pub divergence_limit_rad: f64,
    /// Objective tunnel.
    pub tunnel: Tunnel,
}

impl Default for SimConfig {
    fn default() -> Self {
        SimConfig {
            max_step_s: 0.0072,
            divergence_limit_rad: 60f64.to_radians(),
            tunnel: Tunnel::default(),
        }
    }
}

impl SimConfig {
    /// Check the settings against the admissible ranges of their [`CaseValue`]s.
    pub fn validate(&self) -> Result<(), ModelError> {
        let check = |name: &str, q: CaseValue, v: f64| {
            let def = q.quantity();
            quantity::check(name, def, def.admissible, v)
        };
        check("max_step", CaseValue::MaxStep, self.max_step_s)?;
        check(
            "divergence_limit",
            CaseValue::DivergenceLimit,
            self.divergence_limit_rad,
        )?;
        for (j, angle) in ANGLE_IDS.iter().enumerate() {
            check(
                &format!("width_{angle}"),
                CaseValue::TunnelWidth,
                self.tunnel.width_rad[j],
            )?;
            check(
                &format!("exponent_{angle}"),
                CaseValue::TunnelExponent,
                f64::from(self.tunnel.exponent[j]),
            )?;
        }
        Ok(())
    }
}

/// Read-only context shared by every simulator of one job: the model, the settings, the
/// optional table of time-only data and the divergence cost cap.
#[derive(Debug)]
pub struct SimContext {
    /// The model.
    pub model: Model,
    /// Integrator and objective settings.
    pub config: SimConfig,
    /// Time-only data on the canonical grid.
    pub table: Option<GaitTable>,
    /// J_cap = ∫₀ᵀ Σ ((limit + |q_dj|)/d_j)^n_j dt: the largest one-cycle cost of a run that stays
    /// inside the limit.
    pub j_cap: f64,
}

impl SimContext {
    /// A context; `tabulate` builds the table of time-only data (worth it when many runs follow).
    pub fn new(model: Model, config: SimConfig, tabulate: bool) -> Result<Arc<Self>, ModelError> {
        config.validate()?;
        let half = 0.5 * model.period();
        let steps = Self::steps_for(half, config.max_step_s);
        let table = tabulate.then(|| GaitTable::new(&model, steps));
        // J_cap by the trapezoidal rule on a periodic integrand (spectrally accurate).
        let n = 4000;
        let period = model.period();
        let j_cap = (0..n)
            .map(|i| {
                let g = model.gait.sample(i as f64 * period / n as f64);
                let e = g.q_d.map(|v| v.abs() + config.divergence_limit_rad);
                config.tunnel.integrand(&e)
            })
            .sum::<f64>()
            * period
            / n as f64;
        Ok(Arc::new(SimContext {
            model,
            config,
            table,
            j_cap,
        }))
    }

    /// The default model and settings, tabulated.
    pub fn default_context() -> Arc<Self> {
        Self::new(Model::default_model(), SimConfig::default(), true).expect("defaults are valid")
    }

    /// Number of equal steps for an interval of `len_s` with steps ≤ `max_step_s`.
    pub fn steps_for(len_s: f64, max_step_s: f64) -> usize {
        ((len_s / max_step_s) * (1.0 - 1e-12)).ceil().max(1.0) as usize
    }
}

/// How the run stands.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub enum Status {
    /// Running normally.
    Running,
    /// Stopped: an angle left the limit (or the state became non-finite) at `time_s`.
    Diverged {
        /// Time of the step found beyond the limit (s).
        time_s: f64,
        /// The cause, in words.
        message: String,
    },
    /// Stopped: a spring collapsed (a divergence for the objective).
    Collapsed {
        /// Time of the stage that found it (s).
        time_s: f64,
        /// The cause, in words.
        message: String,
    },
}

/// Accumulated tracking quadratures since the start (t0).
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
struct Quadrature {
    /// ∫ Σ |e_j/d_j|^n_j dt.
    objective: f64,
    /// ∫ e_j² dt (rad²·s).
    sq_err: [f64; 3],
    /// max |e_j| at the step ends (rad).
    max_err: [f64; 3],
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

/// Snapshot of a simulator's mutable state (for FMU get/set/serialize state).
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

/// Every output of the model at one instant (SI; angles in rad).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Outputs {
    /// Time (s).
    pub t: f64,
    /// Stance side (right = 1 leg in stance for s ∈ [0, ½)).
    pub stance: Side,
    /// Pelvis angles ψ, θ, φ (rad).
    pub q: Vector3<f64>,
    /// Rates (rad/s).
    pub qd: Vector3<f64>,
    /// Accelerations (rad/s²); zero when the run has ended.
    pub qdd: Vector3<f64>,
    /// Desired angles (rad).
    pub q_d: Vector3<f64>,
    /// Desired rates (rad/s).
    pub qd_d: Vector3<f64>,
    /// Tracking error q − q_d (rad).
    pub error: Vector3<f64>,
    /// Running objective since t0.
    pub objective: f64,
    /// Patient's stance-hip torque a·τ_d + external (N·m, N frame).
    pub tau_patient_n: Vector3<f64>,
    /// Healthy (needed) stance-hip torque τ_d (N·m, N frame).
    pub tau_needed_n: Vector3<f64>,
    /// Device moment on the pelvis about G (springs, N·m, N frame).
    pub device_moment_n: Vector3<f64>,
    /// Per spring: length (m), tension (N).
    pub springs: Vec<SpringState>,
    /// Force of the stance thigh on the pelvis at the hip (N, N frame).
    pub hip_force_n: Vector3<f64>,
    /// Ground reaction on the stance foot (N, N frame).
    pub ground_reaction_n: Vector3<f64>,
    /// Stance knee flexion (rad).
    pub stance_knee_rad: f64,
    /// Stance ankle angles (about belt X, about shank y) (rad).
    pub stance_ankle_rad: [f64; 2],
    /// Stance hip flexion, adduction, rotation (rad).
    pub stance_hip_rad: [f64; 3],
    /// Stance hip–ankle distance / leg length (> 1: out of reach, knee reported straight).
    pub reach_ratio: f64,
}

/// The pelvis simulator.
#[derive(Clone, Debug)]
pub struct Simulator {
    ctx: Arc<SimContext>,
    device: Device,
    design: Design,
    ability: f64,
    tau_ext_n: Vector3<f64>,
    f_ext_n: f64,
    t0: f64,
    t: f64,
    q: Vector3<f64>,
    qd: Vector3<f64>,
    quad: Quadrature,
    status: Status,
    steps: u64,
}

const STATE: usize = 10;
type Y = [f64; STATE];

impl Simulator {
    /// A simulator for `design` and pelvic ability `ability` ∈ [0, 1], started at `t0_s` from
    /// the reference state (q_d(t0), q̇_d(t0)); unstretched lengths are fixed there.
    pub fn new(
        ctx: Arc<SimContext>,
        design: &Design,
        ability: f64,
        t0_s: f64,
    ) -> Result<Self, ModelError> {
        if !(ability.is_finite() && (0.0..=1.0).contains(&ability)) {
            return Err(ModelError::InvalidParameter {
                name: "ability".into(),
                value: ability,
                reason: "pelvic ability must lie in [0, 1]".into(),
            });
        }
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

    /// Set the pelvic ability a ∈ [0, 1].
    pub fn set_ability(&mut self, a: f64) -> Result<(), ModelError> {
        if !(a.is_finite() && (0.0..=1.0).contains(&a)) {
            return Err(ModelError::InvalidParameter {
                name: "ability".into(),
                value: a,
                reason: "pelvic ability must lie in [0, 1]".into(),
            });
        }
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

    /// Change the design during a run (a tunable FMU parameter): the device is rebuilt with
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

    #[inline]
    fn deriv(&self, ts: &TimeSample, t_actual: f64, y: &Y) -> Result<Y, ModelError> {
        let q = Vector3::new(y[0], y[1], y[2]);
        let qd = Vector3::new(y[3], y[4], y[5]);
        let tau = ts.tau_d * self.ability + self.tau_ext_n;
        let qdd = self
            .ctx
            .model
            .forward(&self.device, ts, &q, &qd, &tau, self.f_ext_n)
            .map_err(|e| match e {
                ModelError::SpringCollapsed {
                    rod,
                    length_m,
                    min_length_m,
                    ..
                } => ModelError::SpringCollapsed {
                    rod,
                    time_s: t_actual,
                    length_m,
                    min_length_m,
                },
                ModelError::Singular { .. } => ModelError::Singular { time_s: t_actual },
                other => other,
            })?;
        let e = q - ts.q_d;
        let tun = &self.ctx.config.tunnel;
        Ok([
            qd.x,
            qd.y,
            qd.z,
            qdd.x,
            qdd.y,
            qdd.z,
            tun.integrand(&e),
            e.x * e.x,
            e.y * e.y,
            e.z * e.z,
        ])
    }

    /// One RK4 step from `ta` to `tb` with time samples (start, middle, end).
    fn rk4(&self, s: &[TimeSample], ta: f64, tb: f64, y: &Y) -> Result<Y, ModelError> {
        let h = tb - ta;
        let tm = ta + 0.5 * h;
        let add = |y: &Y, k: &Y, c: f64| {
            let mut o = *y;
            for i in 0..6 {
                o[i] += c * k[i];
            }
            o
        };
        let k1 = self.deriv(&s[0], ta, y)?;
        let k2 = self.deriv(&s[1], tm, &add(y, &k1, 0.5 * h))?;
        let k3 = self.deriv(&s[1], tm, &add(y, &k2, 0.5 * h))?;
        let k4 = self.deriv(&s[2], tb, &add(y, &k3, h))?;
        let mut o = *y;
        for i in 0..STATE {
            o[i] += h / 6.0 * (k1[i] + 2.0 * (k2[i] + k3[i]) + k4[i]);
        }
        Ok(o)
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
        const TOL: f64 = 1e-9;
        if t_end_s < self.t - TOL {
            return Err(ModelError::TimeBackwards {
                from_s: self.t,
                to_s: t_end_s,
            });
        }
        let half = 0.5 * self.ctx.model.period();
        while self.t < t_end_s - TOL {
            // Next switch strictly after t (switch times are exact multiples of T/2).
            let mut j = (self.t / half).floor() as i64 + 1;
            if (j as f64 * half) <= self.t + TOL {
                j += 1;
            }
            let switch = j as f64 * half;
            let seg_end = if switch < t_end_s - TOL {
                switch
            } else {
                t_end_s
            };
            self.integrate_segment(seg_end, j - 1, on_step)?;
        }
        Ok(())
    }

    /// Integrate from the current time to `seg_end` within half cycle `half_index`.
    fn integrate_segment(
        &mut self,
        seg_end: f64,
        half_index: i64,
        on_step: &mut dyn FnMut(&Simulator),
    ) -> Result<(), ModelError> {
        let ctx = self.ctx.clone();
        let model = &ctx.model;
        let half = 0.5 * model.period();
        let ta0 = self.t;
        let n = SimContext::steps_for(seg_end - ta0, ctx.config.max_step_s);
        let h = (seg_end - ta0) / n as f64;
        let side = Side::of_half_cycle(half_index);
        let hs = half_index as f64 * half;
        let on_grid = ctx.table.as_ref().filter(|tb| {
            tb.steps_per_half == n
                && (ta0 - hs).abs() <= 1e-12 * half
                && (seg_end - (hs + half)).abs() <= 1e-12 * half
        });
        let mut cache: Option<TimeSample> = None;
        let mut y: Y = [
            self.q.x, self.q.y, self.q.z, self.qd.x, self.qd.y, self.qd.z, 0.0, 0.0, 0.0, 0.0,
        ];
        let limit = ctx.config.divergence_limit_rad;
        for k in 0..n {
            let ta = ta0 + k as f64 * h;
            let tb = if k + 1 == n {
                seg_end
            } else {
                ta0 + (k + 1) as f64 * h
            };
            let fly;
            let samples: &[TimeSample] = match on_grid {
                Some(tb_) => tb_.step(half_index, k),
                None => {
                    let s0 = match cache.take() {
                        Some(c) if c.t == ta => c,
                        _ => model.time_sample(ta, side),
                    };
                    fly = [
                        s0,
                        model.time_sample(ta + 0.5 * (tb - ta), side),
                        model.time_sample(tb, side),
                    ];
                    cache = Some(fly[2]);
                    &fly
                }
            };
            let y1 = match self.rk4(samples, ta, tb, &y) {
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
            // Divergence: any angle beyond the limit or any non-finite value.
            let names = ["psi", "theta", "phi"];
            let bad = (0..6)
                .find(|&i| !y1[i].is_finite())
                .map(|_| ("state", f64::NAN))
                .or_else(|| {
                    (0..3)
                        .find(|&i| y1[i].abs() > limit)
                        .map(|i| (names[i], y1[i]))
                });
            if let Some((angle, v)) = bad {
                let e = ModelError::Diverged {
                    time_s: tb,
                    angle,
                    value_deg: v.to_degrees(),
                    limit_deg: limit.to_degrees(),
                };
                self.status = Status::Diverged {
                    time_s: tb,
                    message: e.to_string(),
                };
                return Err(e);
            }
            // Accept.
            self.quad.objective += y1[6] - y[6];
            for j in 0..3 {
                self.quad.sq_err[j] += y1[7 + j] - y[7 + j];
            }
            let qd_end = &samples[2].q_d;
            for j in 0..3 {
                self.quad.max_err[j] = self.quad.max_err[j].max((y1[j] - qd_end[j]).abs());
            }
            y = y1;
            self.q = Vector3::new(y[0], y[1], y[2]);
            self.qd = Vector3::new(y[3], y[4], y[5]);
            self.t = tb;
            self.steps += 1;
            on_step(self);
        }
        Ok(())
    }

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
    /// objective (MODEL.md §6; per cycle for several cycles). When `record` is given, the
    /// outputs at every step end (and the start) are appended to it.
    pub fn run_cycles(
        &mut self,
        cycles: usize,
        mut record: Option<&mut Vec<Outputs>>,
    ) -> RunSummary {
        let period = self.ctx.model.period();
        let start = self.t;
        let q_start = self.quad;
        let mut per_cycle = Vec::with_capacity(cycles);
        let mut failure = None;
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
            let res = match record.as_deref_mut() {
                Some(r) => self.advance_with(target, &mut |s| r.push(s.outputs())),
                None => self.advance_to(target),
            };
            let cycle_max = self.quad.max_err;
            for j in 0..3 {
                self.quad.max_err[j] = total_max[j].max(cycle_max[j]);
            }
            if res.is_err() {
                failure = Some(self.status.clone());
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
        RunSummary {
            cycles,
            duration_s,
            failure,
            objective,
            total,
            per_cycle,
            final_state: self.state6(),
            last_cycle_start_state,
        }
    }

    /// (q, q̇) as one array (rad, rad/s).
    pub fn state6(&self) -> [f64; 6] {
        [
            self.q.x, self.q.y, self.q.z, self.qd.x, self.qd.y, self.qd.z,
        ]
    }

    /// All outputs at the current time.
    pub fn outputs(&self) -> Outputs {
        let model = &self.ctx.model;
        let t = self.t;
        let stance = model.stance(t).side;
        let ts = model.time_sample(t, stance);
        let tau_patient = ts.tau_d * self.ability + self.tau_ext_n;
        let pose = model.pose(&self.device, &ts, &self.q, &self.qd);
        let kin = &pose.kin;
        let mut springs = vec![SpringState::default(); self.device.rods.len()];
        let running = self.status == Status::Running;
        let balance = model.balance_at(&self.device, &pose, self.f_ext_n, Some(&mut springs));
        let qdd = match balance {
            Ok((m, b)) if running => model
                .solve_at(&pose, &m, &b, &tau_patient)
                .unwrap_or_else(|_| Vector3::zeros()),
            _ => Vector3::zeros(),
        };
        let device_moment_n = springs
            .iter()
            .zip(&self.device.rods)
            .map(|(s, r)| (kin.r * r.attach_p).cross(&s.force_n))
            .sum();
        let hip_force_n = model.hip_force(&self.device, &pose, &qdd, self.f_ext_n, &springs);
        let leg = model.stance_pose(t, stance, &ts.r_g, &kin.r);
        let ground_reaction_n =
            model.ground_reaction(t, stance, &self.q, &self.qd, &qdd, &hip_force_n);
        let clean = |v: Vector3<f64>| v.map(|x| if x.is_finite() { x } else { 0.0 });
        let springs = springs
            .into_iter()
            .map(|s| SpringState {
                length_m: if s.length_m.is_finite() {
                    s.length_m
                } else {
                    0.0
                },
                tension_n: if s.tension_n.is_finite() {
                    s.tension_n
                } else {
                    0.0
                },
                force_n: clean(s.force_n),
            })
            .collect();
        Outputs {
            t,
            stance,
            q: self.q,
            qd: self.qd,
            qdd: clean(qdd),
            q_d: ts.q_d,
            qd_d: ts.qd_d,
            error: self.q - ts.q_d,
            objective: self.quad.objective,
            tau_patient_n: tau_patient,
            tau_needed_n: ts.tau_d,
            device_moment_n: clean(device_moment_n),
            springs,
            hip_force_n: clean(hip_force_n),
            ground_reaction_n: clean(ground_reaction_n),
            stance_knee_rad: leg.knee_flexion,
            stance_ankle_rad: leg.ankle,
            stance_hip_rad: leg.hip,
            reach_ratio: leg.reach_ratio,
        }
    }
}
