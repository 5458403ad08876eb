//! One instance of this FMU's model in safe Rust: the parameters, inputs, the simulator and
//! its outputs, get/set, and [`FmuModel`] for the glue (which owns the mode, the guard and
//! the logger). Stepping is in [`crate::step`]; the FMU state's data in [`crate::snapshot`],
//! its capture, restore and byte form in [`crate::state_io`].

use crate::description;
use crate::error::{PelvisError, Stage};
use crate::snapshot::{Experiment, RunInfo, Snapshot};
use crate::step::check_time;
use crate::variables::{n_rods, variables, Access, OutputId, ParamId, Params, Variable, N_INPUTS};
use fmi_glue::{
    Category, Context, ContinuousState, Description, EventUpdate, FmuModel, Interface, Mode,
    ModelInfo, Status,
};
use nalgebra::Vector3;
use pelvic_core::case::Case;
use pelvic_core::model::ModelError;
use pelvic_core::sim::{Outputs, SimContext, Simulator};
use std::sync::Arc;

/// One FMU instance: the glue's instance around this model.
pub type Instance = fmi_glue::Instance<PelvisFmu>;

/// The simulation context of a case: built by [`Case::context`], as the command line and the
/// study build theirs.
fn build_context(case: &Case) -> Result<Arc<SimContext>, ModelError> {
    case.context(false)
}

/// The pelvis model of the FMU: parameters, inputs, the simulator and its outputs.
pub struct PelvisFmu {
    pub(crate) params: Params,
    pub(crate) inputs: [f64; N_INPUTS],
    pub(crate) experiment: Experiment,
    pub(crate) time_s: f64,
    pub(crate) sim: Option<Simulator>,
    /// Parameters changed (before initialization) since `sim` was built.
    pub(crate) sim_stale: bool,
    /// The context of the last case built: instances of equal cases share it.
    ctx: Option<(Case, Arc<SimContext>)>,
    pub(crate) outputs: Option<Outputs>,
    pub(crate) run: RunInfo,
}

impl std::fmt::Debug for PelvisFmu {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("PelvisFmu")
            .field("time_s", &self.time_s)
            .finish_non_exhaustive()
    }
}

impl Default for PelvisFmu {
    /// Every start value.
    fn default() -> Self {
        PelvisFmu {
            params: Params::default(),
            inputs: [0.0; N_INPUTS],
            experiment: Experiment::default(),
            time_s: 0.0,
            sim: None,
            sim_stale: true,
            ctx: None,
            outputs: None,
            run: RunInfo::new(0.0),
        }
    }
}

impl PelvisFmu {
    /// The communication time (s).
    pub fn time(&self) -> f64 {
        self.time_s
    }
    /// The simulator, once built.
    pub fn simulator(&self) -> Option<&Simulator> {
        self.sim.as_ref()
    }

    pub(crate) fn context(&mut self, p: &Params) -> Result<Arc<SimContext>, PelvisError> {
        if let Some((k, c)) = &self.ctx {
            if *k == p.case {
                return Ok(c.clone());
            }
        }
        let ctx = build_context(&p.case).map_err(PelvisError::while_building(Stage::Model))?;
        self.ctx = Some((p.case.clone(), ctx.clone()));
        Ok(ctx)
    }

    pub(crate) fn ensure_sim(&mut self) -> Result<&mut Simulator, PelvisError> {
        if self.sim.is_none() || self.sim_stale {
            let params = self.params.clone();
            let ctx = self.context(&params)?;
            let sim = Simulator::new(
                ctx,
                &params.design(),
                params.ability,
                self.experiment.start_s,
            )
            .map_err(PelvisError::while_building(Stage::Device))?;
            self.sim = Some(sim);
            self.sim_stale = false;
            self.outputs = None;
        }
        Ok(self.sim.as_mut().expect("just built"))
    }

    fn ensure_outputs(&mut self) -> Result<&Outputs, PelvisError> {
        if self.outputs.is_none() {
            let inputs = self.inputs;
            let sim = self.ensure_sim()?;
            sim.set_inputs(Vector3::new(inputs[0], inputs[1], inputs[2]), inputs[3])?;
            self.outputs = Some(sim.outputs());
        }
        Ok(self.outputs.as_ref().expect("just computed"))
    }

    fn read(&mut self, v: &Variable) -> Result<f64, PelvisError> {
        Ok(match v.access {
            Access::Time => self.time_s,
            Access::Param(id) => self.params.get(id),
            Access::Local(id) => self.read_local(id)?,
            Access::Input(k) => self.inputs[k],
            Access::Output(id) => {
                // The state itself is read from the simulator; everything else comes from
                // one (lazy) evaluation of all outputs. Both give the same numbers.
                let sim = self.sim.as_ref().filter(|_| !self.sim_stale);
                let direct = match (id, sim) {
                    (OutputId::Angle(j), Some(s)) => Some(s.q()[j]),
                    (OutputId::Rate(j), Some(s)) => Some(s.qd()[j]),
                    (OutputId::Objective, Some(s)) => Some(s.objective_so_far()),
                    _ => None,
                };
                match direct {
                    Some(v) if v.is_finite() => v,
                    Some(_) => 0.0,
                    None => id.value(self.ensure_outputs()?),
                }
            }
        })
    }
}

impl FmuModel for PelvisFmu {
    type Access = Access;
    type Snapshot = Snapshot;
    type Error = PelvisError;

    const MODEL_IDENTIFIER: &'static str = crate::MODEL_IDENTIFIER;
    const STATE_MAGIC: [u8; 8] = *b"PELVFMU\0";
    /// 1: the snapshot of [`crate::snapshot::Snapshot`] (parameters, inputs, experiment,
    /// time, simulator, run). Dampers or gait parameters that change it increase this.
    const STATE_VERSION: u32 = crate::snapshot::STATE_VERSION;

    fn variables() -> &'static [Variable] {
        variables()
    }

    fn info() -> ModelInfo {
        description::info()
    }

    /// One per rod count ([`crate::rods`]), each rendered once.
    fn description() -> &'static Description {
        static D: crate::rods::PerCount<Description> = crate::rods::PerCount::new();
        D.get(Description::of::<Self>)
    }

    /// The token of an archive of n rods selects n ([`crate::rods`]).
    fn select_variant(token: &str) -> Result<(), String> {
        crate::rods::select_for_token(token).map_err(|e| e.to_string())
    }

    fn output_dependencies(access: Access) -> &'static [usize] {
        match access {
            Access::Output(id) => crate::outputs::input_dependencies(id),
            _ => &[],
        }
    }

    fn instantiate(_ctx: &Context) -> Self {
        PelvisFmu::default()
    }

    /// Every start value; the model built for the last parameters is kept as a cache.
    fn reset(&mut self, _ctx: &Context) -> Result<Status, PelvisError> {
        let cache = self.ctx.take();
        *self = PelvisFmu {
            ctx: cache,
            ..PelvisFmu::default()
        };
        Ok(Status::Ok)
    }

    /// The tolerance is not used: the integrator is a fixed-step RK4 whose step is
    /// `solver.max_step`.
    fn set_experiment(
        &mut self,
        ctx: &Context,
        e: fmi_glue::Experiment,
    ) -> Result<Status, PelvisError> {
        let fmi_glue::Experiment {
            tolerance,
            start_s,
            stop_s,
        } = e;
        check_time("startTime", start_s)?;
        if let Some(stop) = stop_s {
            check_time("stopTime", stop)?;
        }
        if let Some(tol) = tolerance {
            ctx.debug(Category::FmiCall, || {
                format!(
                    "tolerance {tol} ignored: fixed-step RK4 with steps ≤ solver.max_step = {} s",
                    self.params.case.max_step_s
                )
            });
        }
        self.experiment = Experiment { start_s, stop_s };
        self.time_s = start_s;
        self.run = RunInfo::new(start_s);
        Ok(Status::Ok)
    }

    fn enter_initialization_mode(&mut self, _ctx: &Context) -> Result<Status, PelvisError> {
        self.time_s = self.experiment.start_s;
        Ok(Status::Ok)
    }

    /// Builds the model and the simulator from the parameters (the keep-out and the
    /// body-weight bound of f_g are checked here).
    fn exit_initialization_mode(&mut self, ctx: &Context) -> Result<Status, PelvisError> {
        self.ensure_sim()?;
        self.run = RunInfo::new(self.time_s);
        if ctx.interface() == Interface::ModelExchange {
            self.me_start()?;
        }
        ctx.debug(Category::Events, || {
            format!(
                "initialized at t = {} s: {} rods, f_g = {} N, ability {}",
                self.time_s,
                n_rods(),
                self.params.design.last().copied().unwrap_or(0.0),
                self.params.ability
            )
        });
        Ok(Status::Ok)
    }

    fn get(&mut self, _ctx: &Context, v: &Variable) -> Result<f64, PelvisError> {
        self.read(v)
    }

    /// After initialization the whole new design is checked too (keep-out, f_g ≤ body
    /// weight); on any error nothing changes.
    fn set<'a>(
        &mut self,
        ctx: &Context,
        values: impl Iterator<Item = (&'a Variable, f64)>,
    ) -> Result<Status, PelvisError> {
        let mut staged: Option<Params> = None;
        let mut inputs = self.inputs;
        let (mut design_changed, mut ability_changed) = (false, false);
        for (v, x) in values {
            match v.access {
                Access::Param(id) => {
                    staged.get_or_insert_with(|| self.params.clone()).set(id, x);
                    match id {
                        ParamId::Design(_) => design_changed = true,
                        ParamId::Ability => ability_changed = true,
                        _ => {}
                    }
                }
                Access::Input(k) => inputs[k] = x,
                Access::Time | Access::Output(_) | Access::Local(_) => {
                    unreachable!("the glue refuses to set outputs and the independent variable")
                }
            }
        }
        if let Some(params) = staged {
            if ctx.mode().running() {
                let sim = self
                    .sim
                    .as_mut()
                    .expect("a simulator exists after initialization");
                if design_changed {
                    sim.set_design(&params.design())
                        .map_err(PelvisError::while_building(Stage::NewDesign))?;
                }
                if ability_changed {
                    sim.set_ability(params.ability)?;
                }
                let t = self.time_s;
                ctx.debug(Category::Events, || {
                    format!("tunable parameters changed at t = {t} s")
                });
            } else {
                self.sim_stale = true;
            }
            self.params = params;
        }
        self.inputs = inputs;
        self.outputs = None;
        Ok(Status::Ok)
    }

    fn do_step(&mut self, ctx: &Context, t: f64, h: f64) -> Result<Status, PelvisError> {
        self.step(ctx, t, h)
    }

    fn last_successful_time(&self) -> f64 {
        self.run.last_successful_time_s
    }

    fn time(&self) -> f64 {
        self.time_s
    }

    fn stop_time(&self) -> Option<f64> {
        self.experiment.stop_s
    }

    /// True once the run has ended (divergence).
    fn terminated(&self) -> bool {
        self.run.terminated
    }

    fn snapshot(&self) -> Snapshot {
        self.capture()
    }

    fn restore(&mut self, _ctx: &Context, mode: Mode, s: &Snapshot) -> Result<Status, PelvisError> {
        self.restore_from(mode, s)
    }

    fn check_snapshot(s: &Snapshot) -> Result<(), PelvisError> {
        s.check()
    }

    fn continuous_states() -> &'static [ContinuousState] {
        crate::model_exchange::continuous_states()
    }

    fn event_indicators() -> &'static [u32] {
        crate::model_exchange::event_indicators()
    }

    fn set_time(&mut self, _ctx: &Context, t_s: f64) -> Result<Status, PelvisError> {
        self.me_set_time(t_s).map(|()| Status::Ok)
    }

    fn set_continuous_states(&mut self, _ctx: &Context, x: &[f64]) -> Result<Status, PelvisError> {
        self.me_set_states(x).map(|()| Status::Ok)
    }

    fn get_continuous_states(
        &mut self,
        _ctx: &Context,
        x: &mut [f64],
    ) -> Result<Status, PelvisError> {
        self.me_states(x).map(|()| Status::Ok)
    }

    fn get_derivatives(&mut self, _ctx: &Context, dx: &mut [f64]) -> Result<Status, PelvisError> {
        self.me_derivatives(dx).map(|()| Status::Ok)
    }

    fn get_event_indicators(
        &mut self,
        _ctx: &Context,
        z: &mut [f64],
    ) -> Result<Status, PelvisError> {
        self.me_indicators(z).map(|()| Status::Ok)
    }

    /// Angles 0.1 rad, rates 1 rad/s, the objective 1e6 (its typical size over a cycle of a
    /// good design).
    fn get_nominals(&self, x: &mut [f64]) {
        x.copy_from_slice(&[0.1, 0.1, 0.1, 1.0, 1.0, 1.0, 1e6]);
    }

    fn update_discrete_states(&mut self, ctx: &Context) -> Result<EventUpdate, PelvisError> {
        self.me_event_update(ctx)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::state_io::{deserialize_state, serialize_state};
    use crate::variables::{by_name, VarType};
    use fmi_glue::fmi2::Func;
    use fmi_glue::{Family, LogSink};
    use std::cell::RefCell;
    use std::rc::Rc;

    type Log = Rc<RefCell<Vec<(Status, Category, String)>>>;

    fn instance() -> (Instance, Log) {
        let log: Log = Rc::default();
        let l = log.clone();
        let sink: LogSink = Box::new(move |s, c, t| l.borrow_mut().push((s, c, t.to_string())));
        (Instance::new("test", sink, false), log)
    }

    fn vr(name: &str) -> u32 {
        by_name(name).unwrap().value_reference
    }

    fn get(inst: &mut Instance, name: &str) -> f64 {
        let mut x = f64::NAN;
        let fam = match by_name(name).unwrap().ty {
            VarType::Float64 => Family::Real,
            VarType::Boolean => Family::Boolean,
            _ => Family::Integer,
        };
        inst.get_values(fam, &[vr(name)], |_, v| x = v).unwrap();
        x
    }

    fn initialized() -> (Instance, Log) {
        let (mut i, log) = instance();
        i.setup_experiment(None, 0.0, None).unwrap();
        i.enter_initialization_mode().unwrap();
        i.exit_initialization_mode().unwrap();
        (i, log)
    }

    #[test]
    fn guard_rejects_illegal_calls_and_catches_panics() {
        let (mut i, log) = instance();
        let s = i.call(Func::DoStep, String::new, |i| i.do_step(0.0, 0.1));
        assert_eq!(s, Status::Error);
        assert_eq!(i.mode(), Mode::Error);
        assert!(log.borrow()[0].2.contains("illegal call sequence"));
        assert_eq!(
            i.call(Func::Reset, String::new, Instance::reset),
            Status::Ok
        );
        assert_eq!(i.mode(), Mode::Instantiated);
        let s = i.call(Func::SetupExperiment, String::new, |_| panic!("boom"));
        assert_eq!(s, Status::Fatal);
        assert_eq!(i.mode(), Mode::Fatal);
        assert!(log.borrow().last().unwrap().2.contains("boom"));
        assert_eq!(
            i.call(Func::Reset, String::new, Instance::reset),
            Status::Error
        );
    }

    #[test]
    fn outputs_follow_the_simulator() {
        let (mut i, _) = initialized();
        let ctx = i.model().simulator().unwrap().context().clone();
        let mut sim = Simulator::new(ctx, &pelvic_core::model::Design::table2(), 0.0, 0.0).unwrap();
        for k in 0..50 {
            let t = k as f64 * 0.01;
            assert_eq!(i.do_step(t, 0.01).unwrap(), Status::Ok);
            sim.advance_to(t + 0.01).unwrap();
        }
        assert_eq!(get(&mut i, "pelvis.theta"), sim.q()[1]);
        assert_eq!(get(&mut i, "objective.value"), sim.objective_so_far());
        assert_eq!(get(&mut i, "time"), 0.5);
        assert_eq!(get(&mut i, "stance.side"), 1.0);
    }

    #[test]
    fn fixed_parameters_are_frozen_after_initialization() {
        let (mut i, _) = initialized();
        let e = i
            .set_values(Family::Real, &[vr("subject.mass")], &[80.0])
            .unwrap_err();
        assert!(e.to_string().contains("fixed parameter"), "{e}");
        assert!(
            matches!(&e, fmi_glue::Error::FixedParameter { name, .. } if name == "subject.mass"),
            "{e:?}"
        );
        i.set_values(Family::Real, &[vr("device.f_g")], &[600.0])
            .unwrap();
        assert_eq!(i.model().simulator().unwrap().design().f_g_n, 600.0);
        // Keep-out after initialization: the whole call is rejected.
        let e = i
            .set_values(
                Family::Real,
                &[vr("device.rod[1].x_o"), vr("device.rod[1].y_o")],
                &[0.1, 0.1],
            )
            .unwrap_err();
        assert!(e.to_string().contains("keep-out"), "{e}");
        assert_eq!(get(&mut i, "device.rod[1].x_o"), 0.35);
    }

    #[test]
    fn keep_out_is_checked_at_initialization() {
        let (mut i, _) = instance();
        i.set_values(
            Family::Real,
            &[vr("device.rod[4].x_o"), vr("device.rod[4].y_o")],
            &[0.1, 0.05],
        )
        .unwrap();
        i.enter_initialization_mode().unwrap();
        let e = i.exit_initialization_mode().unwrap_err();
        let text = e.to_string();
        assert!(
            text.contains("rod 4") && text.contains("device.rod[4].x_o"),
            "{e}"
        );
        assert!(
            matches!(
                e.model_error::<PelvisError>(),
                Some(PelvisError::KeepOut {
                    stage: Stage::Device,
                    rod: 4,
                    ..
                })
            ),
            "{e:?}"
        );
    }

    #[test]
    fn state_round_trip_is_bit_identical() {
        let (mut i, _) = initialized();
        for k in 0..20 {
            i.do_step(k as f64 * 0.01, 0.01).unwrap();
        }
        let s = i.capture_state();
        let bytes = serialize_state(&s);
        let back = deserialize_state(&bytes).unwrap();
        assert_eq!(back, s);
        let run = |i: &mut Instance| {
            for k in 20..60 {
                i.do_step(k as f64 * 0.01, 0.01).unwrap();
            }
            variables()
                .iter()
                .filter(|v| v.ty == VarType::Float64)
                .map(|v| get(i, &v.name).to_bits())
                .collect::<Vec<_>>()
        };
        let a = run(&mut i);
        let (mut j, _) = instance();
        j.restore_state(&back).unwrap();
        assert_eq!(run(&mut j), a);
        let mut bad = bytes.clone();
        *bad.last_mut().unwrap() ^= 1;
        assert!(deserialize_state(&bad)
            .unwrap_err()
            .to_string()
            .contains("checksum"));
    }

    /// A step that needs 1e9 RK4 steps is refused before any work: no step taken, the time
    /// unchanged (the C-ABI test, crates/fmu/tests/fmu_limits.rs, shows the old hang).
    #[test]
    fn too_long_a_step_does_no_work() {
        let (mut i, _) = instance();
        i.set_values(Family::Real, &[vr("solver.max_step")], &[1e-6])
            .unwrap();
        i.setup_experiment(None, 0.0, None).unwrap();
        i.enter_initialization_mode().unwrap();
        i.exit_initialization_mode().unwrap();
        let e = i.do_step(0.0, 1000.0).unwrap_err();
        assert!(
            matches!(
                e.model_error::<PelvisError>(),
                Some(PelvisError::StepTooLong { h_s, .. }) if *h_s == 1000.0
            ),
            "{e:?}"
        );
        assert_eq!(i.model().simulator().unwrap().steps(), 0);
        assert_eq!(i.model().time(), 0.0);
        // Just within the budget: it is taken, and the estimate bounds the steps.
        let (steps, h_max) = crate::step::step_budget(1.0, 1e-6, 0.72);
        assert!(steps > crate::step::MAX_STEPS_PER_DO_STEP as f64 && h_max < 1.0);
        let (mut j, _) = instance();
        j.set_values(Family::Real, &[vr("solver.max_step")], &[1e-4])
            .unwrap();
        j.setup_experiment(None, 0.0, None).unwrap();
        j.enter_initialization_mode().unwrap();
        j.exit_initialization_mode().unwrap();
        let (est, _) = crate::step::step_budget(3.0, 1e-4, 0.72);
        assert_eq!(j.do_step(0.0, 3.0).unwrap(), Status::Ok);
        let taken = j.model().simulator().unwrap().steps() as f64;
        assert!(
            taken <= est && taken >= 3.0 / 1e-4,
            "{taken} steps, estimate {est}"
        );
    }

    #[test]
    fn times_beyond_the_range_are_refused() {
        let (mut i, _) = instance();
        for t in [5e16, -1e17, 1e6 + 1.0] {
            let e = i.setup_experiment(None, t, None).unwrap_err();
            assert!(
                matches!(
                    e.model_error::<PelvisError>(),
                    Some(PelvisError::TimeOutOfRange { what: "startTime", value_s }) if *value_s == t
                ),
                "{e:?}"
            );
        }
        i.setup_experiment(None, -1e6, Some(1e6)).unwrap();
    }
}
