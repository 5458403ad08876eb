//! One FMU instance in safe Rust: the state machine's guard, parameters, inputs, the
//! simulator, the outputs, FMU states and their serialization. The C ABI ([`super::abi`]) only
//! converts pointers and calls these methods through [`Instance::call`].

use super::logging::{Category, LogSettings};
use super::state::{Func, Mode, Status};
use super::variables::{
    by_vr, fmi_param_name, Access, Causality, ContextKey, OutputId, Params, VarType, Variability,
    Variable, N_INPUTS,
};
use nalgebra::Vector3;
use pelvic_core::case::Case;
use pelvic_core::model::fourier::Harmonics;
use pelvic_core::model::kinematics::{rot_x, rot_y, rot_z};
use pelvic_core::model::ModelError;
use pelvic_core::sim::{
    Outputs, SimConfig, SimContext, SimSnapshot, Simulator, Status as SimStatus, Tunnel,
};
use serde::{Deserialize, Serialize};
use std::collections::HashSet;
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::sync::Arc;

/// Where log messages go: (status, category, text). The C ABI forwards them to the host's
/// `fmi2CallbackLogger`.
pub type LogSink = Box<dyn Fn(Status, Category, &str)>;

/// Tolerance for comparing communication points: 1e-9·max(1, |t|) s (importers accumulate
/// round-off in their time grid).
pub fn time_tolerance(t: f64) -> f64 {
    1e-9 * t.abs().max(1.0)
}

/// `fmi2SetupExperiment` values.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Experiment {
    /// Start time (s).
    pub start_s: f64,
    /// Stop time (s), when defined: `fmi2DoStep` refuses to step past it.
    pub stop_s: Option<f64>,
}

/// Run bookkeeping for the status functions and the once-per-run warnings.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct RunInfo {
    /// `fmi2LastSuccessfulTime` (s).
    pub last_successful_time_s: f64,
    /// `fmi2Terminated`: the slave wants the simulation to end (it diverged).
    pub terminated: bool,
    /// The cause of the end of the run, if it ended.
    pub failure: Option<String>,
    /// The out-of-reach warning was given.
    pub reach_warned: bool,
}

impl RunInfo {
    fn new(t: f64) -> Self {
        RunInfo {
            last_successful_time_s: t,
            terminated: false,
            failure: None,
            reach_warned: false,
        }
    }
}

/// A copy of everything that makes up an instance's state (`fmi2FMUstate`): the mode, the
/// parameters, the inputs, the time and the simulator's snapshot.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct FmuState {
    mode: Mode,
    params: Params,
    inputs: [f64; N_INPUTS],
    experiment: Experiment,
    time_s: f64,
    sim: Option<SimSnapshot>,
    run: RunInfo,
}

impl FmuState {
    /// The communication time of the state (s).
    pub fn time(&self) -> f64 {
        self.time_s
    }
    /// The mode the instance returns to when the state is set.
    pub fn mode(&self) -> Mode {
        self.mode
    }
}

const STATE_MAGIC: [u8; 8] = *b"PELVFMU\0";
const STATE_FORMAT: u32 = 1;
const HEADER_LEN: usize = 8 + 4 + 8 + 8 + 8;

fn fnv1a64(bytes: &[u8]) -> u64 {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for b in bytes {
        h ^= u64::from(*b);
        h = h.wrapping_mul(0x0000_0100_0000_01b3);
    }
    h
}

/// Serialize a state: header (magic "PELVFMU\0", format version, hash of the instantiation
/// token, payload length, payload checksum; little endian) + the postcard payload.
pub fn serialize_state(s: &FmuState) -> Vec<u8> {
    let payload = postcard::to_allocvec(s).expect("an FMU state always serializes");
    let mut out = Vec::with_capacity(HEADER_LEN + payload.len());
    out.extend_from_slice(&STATE_MAGIC);
    out.extend_from_slice(&STATE_FORMAT.to_le_bytes());
    out.extend_from_slice(&super::xml::token_hash().to_le_bytes());
    out.extend_from_slice(&(payload.len() as u64).to_le_bytes());
    out.extend_from_slice(&fnv1a64(&payload).to_le_bytes());
    out.extend_from_slice(&payload);
    out
}

/// Read a state written by [`serialize_state`]; every header field is checked, and so are
/// the parameters.
pub fn deserialize_state(bytes: &[u8]) -> Result<FmuState, String> {
    if bytes.len() < HEADER_LEN {
        return Err(format!(
            "a serialized FMU state has at least {HEADER_LEN} bytes, got {}",
            bytes.len()
        ));
    }
    let u32_at = |i: usize| u32::from_le_bytes(bytes[i..i + 4].try_into().expect("4 bytes"));
    let u64_at = |i: usize| u64::from_le_bytes(bytes[i..i + 8].try_into().expect("8 bytes"));
    if bytes[..8] != STATE_MAGIC {
        return Err("not a serialized state of this FMU (bad magic number)".into());
    }
    let format = u32_at(8);
    if format != STATE_FORMAT {
        return Err(format!(
            "serialized state format {format} is not supported (this FMU writes format \
             {STATE_FORMAT})"
        ));
    }
    if u64_at(12) != super::xml::token_hash() {
        return Err(
            "the serialized state was written by a different FMU (instantiation \
                    token mismatch)"
                .into(),
        );
    }
    let len = u64_at(20);
    if len != (bytes.len() - HEADER_LEN) as u64 {
        return Err(format!(
            "serialized state is {} bytes, its header says {}",
            bytes.len(),
            len + HEADER_LEN as u64
        ));
    }
    let payload = &bytes[HEADER_LEN..];
    if fnv1a64(payload) != u64_at(28) {
        return Err("serialized state is corrupt (checksum mismatch)".into());
    }
    let s: FmuState = postcard::from_bytes(payload)
        .map_err(|e| format!("serialized state does not decode: {e}"))?;
    s.params.validate()?;
    if s.inputs.iter().any(|v| !v.is_finite()) || !s.time_s.is_finite() {
        return Err("serialized state holds a non-finite input or time".into());
    }
    Ok(s)
}

/// A model error in the FMU's words.
fn describe(e: &ModelError) -> String {
    match e {
        ModelError::KeepOut { rod, .. } => format!(
            "{e} (parameters device.rod[{rod}].x_o and device.rod[{rod}].y_o; set \
             both in one fmi2SetReal call when moving an anchor across the keep-out circle)"
        ),
        ModelError::OutOfBounds {
            name,
            value,
            lower,
            upper,
            unit,
        } => format!(
            "`{}` = {value} {unit} is outside [{lower}, {upper}] {unit}{}",
            fmi_param_name(name),
            if name == "f_g" {
                " (f_g is at most the subject's body weight M·g)"
            } else {
                ""
            }
        ),
        other => other.to_string(),
    }
}

/// Build the model and the simulation context for `p` (every fixed parameter). The model is
/// built by [`Case::model`], as the command line builds it; the integrator settings keep the
/// FMU's radians exactly.
fn build_context(p: &Params) -> Result<Arc<SimContext>, ModelError> {
    let case = Case {
        mass_kg: p.mass_kg,
        height_m: p.height_m,
        belt_speed_m_s: p.belt_speed_m_s,
        stride_time_s: p.stride_time_s,
        harmonics: p.harmonics as usize,
        upper_body_inertia: p.upper_body_inertia,
        ..Case::default()
    };
    let config = SimConfig {
        max_step_s: p.max_step_s,
        divergence_limit_rad: p.divergence_limit_rad,
        tunnel: Tunnel {
            width_rad: p.tunnel_width_rad,
            exponent: p.tunnel_exponent,
        },
    };
    SimContext::new(case.model()?, config, false)
}

fn panic_text(p: &(dyn std::any::Any + Send)) -> String {
    if let Some(s) = p.downcast_ref::<&str>() {
        (*s).to_string()
    } else if let Some(s) = p.downcast_ref::<String>() {
        s.clone()
    } else {
        "unknown panic payload".into()
    }
}

/// One FMU instance.
pub struct Instance {
    name: String,
    sink: LogSink,
    logging: LogSettings,
    /// `loggingOn` of `fmi2Instantiate` (restored by `fmi2Reset`).
    logging_on_at_instantiation: bool,
    mode: Mode,
    params: Params,
    inputs: [f64; N_INPUTS],
    experiment: Experiment,
    time_s: f64,
    sim: Option<Simulator>,
    /// Parameters changed (before initialization) since `sim` was built.
    sim_stale: bool,
    ctx: Option<(ContextKey, Arc<SimContext>)>,
    outputs: Option<Outputs>,
    run: RunInfo,
    /// Addresses of the FMU states this instance created and has not freed (managed by the C
    /// ABI, which never dereferences a state pointer that is not in this set).
    pub states: HashSet<usize>,
}

impl std::fmt::Debug for Instance {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Instance")
            .field("name", &self.name)
            .field("mode", &self.mode)
            .field("time_s", &self.time_s)
            .finish_non_exhaustive()
    }
}

/// Read `vals[i]` as f64 for the setters.
pub trait SetValue: Copy {
    /// The value as the table stores it.
    fn as_f64(self) -> f64;
}
impl SetValue for f64 {
    fn as_f64(self) -> f64 {
        self
    }
}
impl SetValue for i32 {
    fn as_f64(self) -> f64 {
        f64::from(self)
    }
}

/// Which `fmi2Set*` / `fmi2Get*` family a call belongs to.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Family {
    /// `fmi2GetReal` / `fmi2SetReal`.
    Real,
    /// `fmi2GetInteger` / `fmi2SetInteger` (Integer and Enumeration variables).
    Integer,
    /// `fmi2GetBoolean` / `fmi2SetBoolean`.
    Boolean,
}

impl Family {
    fn accepts(self, ty: VarType) -> bool {
        matches!(
            (self, ty),
            (Family::Real, VarType::Real)
                | (Family::Integer, VarType::Integer)
                | (Family::Integer, VarType::Enumeration(_))
                | (Family::Boolean, VarType::Boolean)
        )
    }
    fn name(self) -> &'static str {
        match self {
            Family::Real => "Real",
            Family::Integer => "Integer or Enumeration",
            Family::Boolean => "Boolean",
        }
    }
}

impl Instance {
    /// A new instance (`fmi2Instantiate` has checked its arguments).
    pub fn new(name: &str, sink: LogSink, logging_on: bool) -> Self {
        let params = Params::default();
        let experiment = Experiment {
            start_s: 0.0,
            stop_s: None,
        };
        Instance {
            name: name.to_string(),
            sink,
            logging: LogSettings::new(logging_on),
            logging_on_at_instantiation: logging_on,
            mode: Mode::Instantiated,
            params,
            inputs: [0.0; N_INPUTS],
            experiment,
            time_s: 0.0,
            sim: None,
            sim_stale: true,
            ctx: None,
            outputs: None,
            run: RunInfo::new(0.0),
            states: HashSet::new(),
        }
    }

    /// The instance name.
    pub fn name(&self) -> &str {
        &self.name
    }
    /// The current mode.
    pub fn mode(&self) -> Mode {
        self.mode
    }
    /// The communication time (s).
    pub fn time(&self) -> f64 {
        self.time_s
    }
    /// The simulator, once built.
    pub fn simulator(&self) -> Option<&Simulator> {
        self.sim.as_ref()
    }

    /// Pass a message on unconditionally (it explains a non-OK status).
    pub fn report(&self, status: Status, category: Category, text: &str) {
        (self.sink)(status, category, text);
    }

    /// Pass a debug message on when its category is enabled.
    pub fn debug(&self, category: Category, text: impl FnOnce() -> String) {
        if self.logging.debug(category) {
            (self.sink)(Status::Ok, category, &text());
        }
    }

    /// The guard every exported function goes through: logs the call (logFmiCall), checks
    /// that `func` is allowed in the current mode ("illegal call sequence" otherwise), runs
    /// `body` under `catch_unwind`, and turns the outcome into a status. An error (`Err`) is
    /// logged and moves the instance to the Error mode; a panic is logged and moves it to
    /// Fatal (only `fmi2FreeInstance` is accepted afterwards).
    pub fn call(
        &mut self,
        func: Func,
        args: impl FnOnce() -> String,
        body: impl FnOnce(&mut Instance) -> Result<Status, String>,
    ) -> Status {
        let outcome = catch_unwind(AssertUnwindSafe(|| {
            self.debug(Category::FmiCall, || format!("{}({})", func.name(), args()));
            if !func.allowed_in(self.mode) {
                return Err(format!(
                    "illegal call sequence: not allowed in state {:?} (allowed in {:?})",
                    self.mode,
                    func.allowed_modes()
                ));
            }
            body(self)
        }));
        match outcome {
            Ok(Ok(status)) => status,
            Ok(Err(text)) => {
                if self.mode != Mode::Fatal {
                    self.mode = Mode::Error;
                }
                self.report(
                    Status::Error,
                    Category::StatusError,
                    &format!("{}: {text}", func.name()),
                );
                Status::Error
            }
            Err(payload) => {
                self.mode = Mode::Fatal;
                let text = panic_text(payload.as_ref());
                // The sink only formats and calls the host; guard it all the same.
                let _ = catch_unwind(AssertUnwindSafe(|| {
                    self.report(
                        Status::Fatal,
                        Category::StatusError,
                        &format!(
                            "{}: internal error (panic: {text}); the instance can only be freed",
                            func.name()
                        ),
                    )
                }));
                Status::Fatal
            }
        }
    }

    // ---------------------------------------------------------------------------------------
    // Logging, experiment, modes.

    /// `fmi2SetDebugLogging`.
    pub fn set_debug_logging(&mut self, on: bool, categories: &[String]) -> Result<Status, String> {
        let unknown = self.logging.set(on, categories);
        if unknown.is_empty() {
            return Ok(Status::Ok);
        }
        let known: Vec<&str> = Category::ALL.iter().map(|c| c.name()).collect();
        self.report(
            Status::Warning,
            Category::StatusWarning,
            &format!(
                "fmi2SetDebugLogging: unknown log categories {unknown:?} ignored (this FMU has \
                 {known:?})"
            ),
        );
        Ok(Status::Warning)
    }

    /// `fmi2SetupExperiment` (the tolerance is not used: the integrator is a fixed-step RK4
    /// whose step is `solver.max_step`).
    pub fn setup_experiment(
        &mut self,
        tolerance: Option<f64>,
        start_s: f64,
        stop_s: Option<f64>,
    ) -> Result<Status, String> {
        if !start_s.is_finite() {
            return Err(format!("start time {start_s} is not a finite number"));
        }
        if let Some(stop) = stop_s {
            if !stop.is_finite() || stop < start_s {
                return Err(format!(
                    "stop time {stop} s must be a finite number ≥ the start time {start_s} s"
                ));
            }
        }
        if let Some(tol) = tolerance {
            self.debug(Category::FmiCall, || {
                format!(
                    "tolerance {tol} ignored: fixed-step RK4 with steps ≤ solver.max_step = {} s",
                    self.params.max_step_s
                )
            });
        }
        self.experiment = Experiment { start_s, stop_s };
        self.time_s = start_s;
        self.run = RunInfo::new(start_s);
        Ok(Status::Ok)
    }

    /// `fmi2EnterInitializationMode`.
    pub fn enter_initialization_mode(&mut self) -> Result<Status, String> {
        self.mode = Mode::InitializationMode;
        self.time_s = self.experiment.start_s;
        Ok(Status::Ok)
    }

    /// `fmi2ExitInitializationMode`: builds the model and the simulator from the parameters
    /// (the keep-out and the body-weight bound of f_g are checked here).
    pub fn exit_initialization_mode(&mut self) -> Result<Status, String> {
        self.ensure_sim()?;
        self.mode = Mode::StepComplete;
        self.run = RunInfo::new(self.time_s);
        self.debug(Category::Events, || {
            format!(
                "initialized at t = {} s: {} rods, f_g = {} N, ability {}",
                self.time_s,
                super::variables::N_RODS,
                self.params.design[super::variables::N_DESIGN - 1],
                self.params.ability
            )
        });
        Ok(Status::Ok)
    }

    /// `fmi2Terminate`.
    pub fn terminate(&mut self) -> Result<Status, String> {
        self.mode = Mode::Terminated;
        Ok(Status::Ok)
    }

    /// `fmi2Reset`: "the same state as if fmi2Instantiate would have been called": every
    /// start value, the debug logging of `fmi2Instantiate`. The FMU states of the instance
    /// stay valid, and the model built for the last parameters is kept as a cache.
    pub fn reset(&mut self) -> Result<Status, String> {
        self.mode = Mode::Instantiated;
        self.logging = LogSettings::new(self.logging_on_at_instantiation);
        self.params = Params::default();
        self.inputs = [0.0; N_INPUTS];
        self.experiment = Experiment {
            start_s: 0.0,
            stop_s: None,
        };
        self.time_s = 0.0;
        self.sim = None;
        self.sim_stale = true;
        self.outputs = None;
        self.run = RunInfo::new(0.0);
        Ok(Status::Ok)
    }

    // ---------------------------------------------------------------------------------------
    // Simulator.

    fn context(&mut self, p: &Params) -> Result<Arc<SimContext>, String> {
        let key = p.context_key();
        if let Some((k, c)) = &self.ctx {
            if *k == key {
                return Ok(c.clone());
            }
        }
        let ctx =
            build_context(p).map_err(|e| format!("the model cannot be built: {}", describe(&e)))?;
        self.ctx = Some((key, ctx.clone()));
        Ok(ctx)
    }

    fn ensure_sim(&mut self) -> Result<&mut Simulator, String> {
        if self.sim.is_none() || self.sim_stale {
            let params = self.params.clone();
            let ctx = self.context(&params)?;
            let sim = Simulator::new(
                ctx,
                &params.design(),
                params.ability,
                self.experiment.start_s,
            )
            .map_err(|e| format!("the device cannot be built: {}", describe(&e)))?;
            self.sim = Some(sim);
            self.sim_stale = false;
            self.outputs = None;
        }
        Ok(self.sim.as_mut().expect("just built"))
    }

    fn ensure_outputs(&mut self) -> Result<&Outputs, String> {
        if self.outputs.is_none() {
            let inputs = self.inputs;
            let sim = self.ensure_sim()?;
            sim.set_inputs(Vector3::new(inputs[0], inputs[1], inputs[2]), inputs[3])
                .map_err(|e| e.to_string())?;
            self.outputs = Some(sim.outputs());
        }
        Ok(self.outputs.as_ref().expect("just computed"))
    }

    // ---------------------------------------------------------------------------------------
    // Get and set.

    fn lookup(vr: u32, family: Family) -> Result<&'static Variable, String> {
        let v = by_vr(vr).ok_or_else(|| {
            format!(
                "unknown value reference {vr} (this FMU has 0..{})",
                super::variables::variables().len() - 1
            )
        })?;
        if !family.accepts(v.ty) {
            return Err(format!(
                "value reference {vr} is `{}`, a {} variable, not {}",
                v.name,
                v.ty.xml_name(),
                family.name()
            ));
        }
        Ok(v)
    }

    fn read(&mut self, v: &Variable) -> Result<f64, String> {
        Ok(match v.access {
            Access::Time => self.time_s,
            Access::Param(id) => self.params.get(id),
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
                    None => id.eval(self.ensure_outputs()?),
                }
            }
        })
    }

    /// `fmi2GetReal` / `fmi2GetInteger` / `fmi2GetBoolean` (booleans as 0/1): `out[i]` gets
    /// the value of `vrs[i]`.
    pub fn get_values(
        &mut self,
        family: Family,
        vrs: &[u32],
        mut out: impl FnMut(usize, f64),
    ) -> Result<Status, String> {
        for (i, &vr) in vrs.iter().enumerate() {
            let v = Self::lookup(vr, family)?;
            out(i, self.read(v)?);
        }
        Ok(Status::Ok)
    }

    fn check_settable(&self, v: &Variable) -> Result<(), String> {
        match v.causality {
            Causality::Parameter => {
                if self.mode == Mode::StepComplete && v.variability == Variability::Fixed {
                    Err(format!(
                        "`{}` is a fixed parameter: it can only be set before \
                         fmi2ExitInitializationMode (only tunable parameters change between \
                         steps)",
                        v.name
                    ))
                } else {
                    Ok(())
                }
            }
            Causality::Input => Ok(()),
            Causality::Output => Err(format!("`{}` is an output and cannot be set", v.name)),
            Causality::Independent => Err(format!(
                "`{}` is the independent variable and cannot be set",
                v.name
            )),
        }
    }

    /// `fmi2SetReal` / `fmi2SetInteger` / `fmi2SetBoolean` (booleans as 0/1). The call is
    /// atomic: every value is checked first (type, causality, variability, min/max) and, after
    /// initialization, the whole new design too (keep-out, f_g ≤ body weight); on any error
    /// nothing changes.
    pub fn set_values<T: SetValue>(
        &mut self,
        family: Family,
        vrs: &[u32],
        vals: &[T],
    ) -> Result<Status, String> {
        let mut staged: Option<Params> = None;
        let mut inputs = self.inputs;
        let (mut design_changed, mut ability_changed) = (false, false);
        for (&vr, &val) in vrs.iter().zip(vals) {
            let v = Self::lookup(vr, family)?;
            self.check_settable(v)?;
            let x = val.as_f64();
            let x = if family == Family::Boolean {
                f64::from(u8::from(x != 0.0))
            } else {
                x
            };
            v.check_value(x)?;
            match v.access {
                Access::Param(id) => {
                    staged.get_or_insert_with(|| self.params.clone()).set(id, x);
                    match id {
                        super::variables::ParamId::Design(_) => design_changed = true,
                        super::variables::ParamId::Ability => ability_changed = true,
                        _ => {}
                    }
                }
                Access::Input(k) => inputs[k] = x,
                Access::Time | Access::Output(_) => unreachable!("checked by check_settable"),
            }
        }
        if let Some(params) = staged {
            if self.mode == Mode::StepComplete {
                let sim = self
                    .sim
                    .as_mut()
                    .expect("a simulator exists after initialization");
                if design_changed {
                    sim.set_design(&params.design()).map_err(|e| {
                        format!(
                            "the new design is rejected, nothing changed: {}",
                            describe(&e)
                        )
                    })?;
                }
                if ability_changed {
                    sim.set_ability(params.ability).map_err(|e| e.to_string())?;
                }
                let t = self.time_s;
                self.debug(Category::Events, || {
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

    // ---------------------------------------------------------------------------------------
    // Stepping.

    /// `fmi2DoStep(t, h)`: from the communication point `t` (which must match the FMU's
    /// time within [`time_tolerance`]) to `t + h` with the inputs held. A divergence or a
    /// collapsed spring ends the step with `fmi2Discard` (mode StepFailed,
    /// `fmi2LastSuccessfulTime` = the last good time, `fmi2Terminated` = true).
    pub fn do_step(&mut self, t: f64, h: f64) -> Result<Status, String> {
        if !t.is_finite() || !h.is_finite() {
            return Err(format!(
                "communication point {t} s and step size {h} s must be finite numbers"
            ));
        }
        if h <= 0.0 {
            return Err(format!(
                "the communication step size must be > 0 s, got {h} s"
            ));
        }
        let now = self.time_s;
        if (t - now).abs() > time_tolerance(now) {
            return Err(format!(
                "currentCommunicationPoint = {t} s does not match the FMU's time {now} s \
                 (difference {:e} s, tolerance {:e} s)",
                t - now,
                time_tolerance(now)
            ));
        }
        let target = t + h;
        if let Some(stop) = self.experiment.stop_s {
            if target > stop + time_tolerance(stop) {
                return Err(format!(
                    "the step to t = {target} s goes past the stop time {stop} s set by \
                     fmi2SetupExperiment"
                ));
            }
        }
        let inputs = self.inputs;
        let logging_events = self.logging.debug(Category::Events);
        let sim = self
            .sim
            .as_mut()
            .expect("a simulator exists after initialization");
        sim.set_inputs(Vector3::new(inputs[0], inputs[1], inputs[2]), inputs[3])
            .map_err(|e| e.to_string())?;
        let before = sim.time();
        let result = sim.advance_to(target);
        self.outputs = None;
        match result {
            Ok(()) => {
                self.time_s = target;
                self.run.last_successful_time_s = target;
                if logging_events {
                    self.log_switches(before, target);
                }
                Ok(self.check_reach())
            }
            Err(e) => match sim.status().clone() {
                SimStatus::Diverged { time_s, message }
                | SimStatus::Collapsed { time_s, message } => {
                    let last = sim.time();
                    self.time_s = last;
                    self.run.last_successful_time_s = last;
                    self.run.terminated = true;
                    self.run.failure = Some(message.clone());
                    self.mode = Mode::StepFailed;
                    self.report(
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
                SimStatus::Running => Err(e.to_string()),
            },
        }
    }

    fn log_switches(&self, from: f64, to: f64) {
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
            self.debug(Category::Events, || {
                format!("stance switch at t = {ts} s: the {side} leg is in stance")
            });
            k += 1.0;
        }
    }

    /// The once-per-run warning of MODEL.md §3 when the stance leg cannot reach.
    fn check_reach(&mut self) -> Status {
        if self.run.reach_warned {
            return Status::Ok;
        }
        let Some(sim) = &self.sim else {
            return Status::Ok;
        };
        let model = sim.model();
        let t = sim.time();
        let stance = model.stance(t).side;
        // The reach ratio of the stance-leg inverse kinematics, |hip − ankle| / leg length,
        // from the COM series alone (a quarter of a full gait sample: this runs every step
        // until the warning is given).
        let period = model.period();
        let h = Harmonics::new(t / period, model.gait.harmonics());
        let com = &model.gait.com;
        let r_g = Vector3::new(
            com[0].eval_with(&h, period).p,
            com[1].eval_with(&h, period).p,
            com[2].eval_with(&h, period).p,
        );
        let q = sim.q();
        let r = rot_z(q.x) * rot_y(q.y) * rot_x(q.z);
        let hip = r_g + r * model.hip(stance);
        let ratio = (hip - model.stance_ankle(t, stance)).norm() / model.subject.leg_length_m();
        if ratio <= 1.0 {
            return Status::Ok;
        }
        self.run.reach_warned = true;
        self.report(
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

    /// `fmi2LastSuccessfulTime`.
    pub fn last_successful_time(&self) -> f64 {
        self.run.last_successful_time_s
    }

    /// `fmi2Terminated`: true once the run has ended (divergence).
    pub fn terminated(&self) -> bool {
        self.run.terminated
    }

    // ---------------------------------------------------------------------------------------
    // FMU state.

    /// `fmi2GetFMUstate`: a copy of the instance's state.
    pub fn capture_state(&self) -> FmuState {
        FmuState {
            mode: self.mode,
            params: self.params.clone(),
            inputs: self.inputs,
            experiment: self.experiment,
            time_s: self.time_s,
            sim: if self.sim_stale {
                None
            } else {
                self.sim.as_ref().map(Simulator::snapshot)
            },
            run: self.run.clone(),
        }
    }

    /// `fmi2SetFMUstate`: continue from `s` (the mode too). The simulator is rebuilt from the
    /// state's parameters and restored from its snapshot, bit for bit.
    pub fn restore_state(&mut self, s: &FmuState) -> Result<Status, String> {
        s.params.validate()?;
        let sim = match &s.sim {
            Some(snap) => {
                let ctx = self.context(&s.params)?;
                let mut sim = Simulator::new(
                    ctx,
                    &s.params.design(),
                    s.params.ability,
                    s.experiment.start_s,
                )
                .map_err(|e| format!("the state's device cannot be built: {}", describe(&e)))?;
                sim.restore(snap).map_err(|e| e.to_string())?;
                Some(sim)
            }
            None => None,
        };
        if sim.is_none()
            && !matches!(
                s.mode,
                Mode::Instantiated | Mode::InitializationMode | Mode::Error
            )
        {
            return Err(format!(
                "the FMU state (mode {:?}) has no simulator snapshot",
                s.mode
            ));
        }
        self.mode = s.mode;
        self.params = s.params.clone();
        self.inputs = s.inputs;
        self.experiment = s.experiment;
        self.time_s = s.time_s;
        self.sim_stale = sim.is_none();
        self.sim = sim;
        self.outputs = None;
        self.run = s.run.clone();
        Ok(Status::Ok)
    }
}

#[cfg(test)]
mod tests {
    use super::super::variables::{by_name, variables};
    use super::*;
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
            VarType::Real => Family::Real,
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
        let ctx = i.simulator().unwrap().context().clone();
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
        assert!(e.contains("fixed parameter"), "{e}");
        i.set_values(Family::Real, &[vr("device.f_g")], &[600.0])
            .unwrap();
        assert_eq!(i.simulator().unwrap().design().f_g_n, 600.0);
        // Keep-out after initialization: the whole call is rejected.
        let e = i
            .set_values(
                Family::Real,
                &[vr("device.rod[1].x_o"), vr("device.rod[1].y_o")],
                &[0.1, 0.1],
            )
            .unwrap_err();
        assert!(e.contains("keep-out"), "{e}");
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
        assert!(
            e.contains("rod 4") && e.contains("device.rod[4].x_o"),
            "{e}"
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
                .filter(|v| v.ty == VarType::Real)
                .map(|v| get(i, &v.name).to_bits())
                .collect::<Vec<_>>()
        };
        let a = run(&mut i);
        let (mut j, _) = instance();
        j.restore_state(&back).unwrap();
        assert_eq!(run(&mut j), a);
        let mut bad = bytes.clone();
        *bad.last_mut().unwrap() ^= 1;
        assert!(deserialize_state(&bad).unwrap_err().contains("checksum"));
    }
}
