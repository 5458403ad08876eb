//! One FMU instance in safe Rust, for every version and interface: the mode, the logger,
//! the guard every exported function goes through, the value-reference dispatch of get/set,
//! the Co-Simulation step checks and the Model Exchange calls; the model's own behaviour is
//! the [`FmuModel`] it holds. The C ABIs ([`crate::fmi2::abi`], [`crate::fmi3::abi`]) only
//! convert pointers and calls these methods through [`Instance::call`].

use crate::error::Error;
use crate::fmu_state::FmuState;
use crate::logging::{Category, LogSettings, LogSink};
use crate::mode::{Function, Interface, Mode, Status};
use crate::variables::{lookup, Causality, Family, SetValue, Variability, Variable};
use crate::{EventUpdate, Experiment, FmuModel};
use std::cell::Cell;
use std::collections::HashSet;
use std::panic::{catch_unwind, AssertUnwindSafe};

/// Tolerance for comparing communication points: 1e-9·max(1, |t|) s (importers accumulate
/// round-off in their time grid).
pub fn time_tolerance(t: f64) -> f64 {
    1e-9 * t.abs().max(1.0)
}

/// At most this many messages reach the host's logger during one FMI call of one instance
/// (through [`Context::report`] and [`Context::debug`]); the rest are counted and replaced by
/// one final "N more messages suppressed" message. The guard's own message explaining an
/// `fmi2Error`/`fmi2Fatal` always comes through, after it. A model cannot flood the host,
/// however many events one call meets.
pub const MAX_MESSAGES_PER_CALL: u32 = 100;

/// What the glue keeps of an instance besides the model: its name, logger, debug-logging
/// switches and mode. Models read it (mode, logging) and log through it.
pub struct Context {
    name: String,
    sink: LogSink,
    logging: LogSettings,
    /// `loggingOn` of the instantiation (restored by reset).
    logging_on_at_instantiation: bool,
    mode: Mode,
    interface: Interface,
    /// Messages passed on during the current call.
    sent_this_call: Cell<u32>,
    /// The C name of the function being called (`fmi2DoStep`, `fmi3DoStep`), for messages.
    function: Cell<&'static str>,
    /// Messages withheld during the current call (beyond [`MAX_MESSAGES_PER_CALL`]), and the
    /// category of the last one.
    suppressed_this_call: Cell<(u64, Category)>,
}

impl Context {
    /// The instance name.
    pub fn name(&self) -> &str {
        &self.name
    }
    /// The current mode.
    pub fn mode(&self) -> Mode {
        self.mode
    }
    /// The interface the instance was made for.
    pub fn interface(&self) -> Interface {
        self.interface
    }
    /// The C name of the function being called (`fmi2DoStep`, `fmi3DoStep`; empty outside a
    /// call): a model's messages name it, whatever the version.
    pub fn function(&self) -> &'static str {
        self.function.get()
    }
    /// Pass a message on unconditionally (it explains a non-OK status), within the
    /// [`MAX_MESSAGES_PER_CALL`] cap.
    pub fn report(&self, status: Status, category: Category, text: &str) {
        if self.admit(category) {
            (self.sink)(status, category, text);
        }
    }
    /// Whether debug messages of `category` are passed on.
    pub fn debug_enabled(&self, category: Category) -> bool {
        self.logging.debug(category)
    }
    /// Pass a debug message on when its category is enabled, within the
    /// [`MAX_MESSAGES_PER_CALL`] cap (a withheld message is never formatted).
    pub fn debug(&self, category: Category, text: impl FnOnce() -> String) {
        if self.logging.debug(category) && self.admit(category) {
            (self.sink)(Status::Ok, category, &text());
        }
    }
    /// Messages withheld so far during the current call.
    pub fn suppressed_this_call(&self) -> u64 {
        self.suppressed_this_call.get().0
    }

    /// Count a message against the cap: whether it may be passed on.
    fn admit(&self, category: Category) -> bool {
        let sent = self.sent_this_call.get();
        if sent < MAX_MESSAGES_PER_CALL {
            self.sent_this_call.set(sent + 1);
            true
        } else {
            let (n, _) = self.suppressed_this_call.get();
            self.suppressed_this_call.set((n + 1, category));
            false
        }
    }

    /// A new call starts: the cap counts from zero.
    fn begin_call(&self) {
        self.sent_this_call.set(0);
        self.suppressed_this_call.set((0, Category::Events));
    }

    /// The call ends: say how many messages were withheld, if any.
    fn end_call(&self, func: impl Function) {
        let (n, category) = self.suppressed_this_call.get();
        if n > 0 {
            (self.sink)(
                Status::Ok,
                category,
                &format!(
                    "{}: {n} more messages suppressed (at most {MAX_MESSAGES_PER_CALL} \
                     messages per call)",
                    func.name()
                ),
            );
        }
        self.begin_call();
    }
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

/// A Boolean as the table stores it (0/1); other families unchanged.
fn normalize(family: Family, x: f64) -> f64 {
    if family == Family::Boolean {
        f64::from(u8::from(x != 0.0))
    } else {
        x
    }
}

/// One FMU instance of model `M`.
pub struct Instance<M: FmuModel> {
    ctx: Context,
    model: M,
    /// Addresses of the FMU states this instance created and has not freed (managed by the C
    /// ABI, which never dereferences a state pointer that is not in this set).
    pub(crate) states: HashSet<usize>,
}

impl<M: FmuModel> std::fmt::Debug for Instance<M> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Instance")
            .field("name", &self.ctx.name)
            .field("mode", &self.ctx.mode)
            .finish_non_exhaustive()
    }
}

impl<M: FmuModel> Instance<M> {
    /// A new Co-Simulation instance (instantiation has checked its arguments).
    pub fn new(name: &str, sink: LogSink, logging_on: bool) -> Self {
        Self::with_interface(name, sink, logging_on, Interface::CoSimulation)
    }

    /// A new instance of `interface` (instantiation has checked its arguments).
    pub fn with_interface(
        name: &str,
        sink: LogSink,
        logging_on: bool,
        interface: Interface,
    ) -> Self {
        let ctx = Context {
            name: name.to_string(),
            sink,
            logging: LogSettings::new(logging_on),
            logging_on_at_instantiation: logging_on,
            mode: Mode::Instantiated,
            interface,
            sent_this_call: Cell::new(0),
            function: Cell::new(""),
            suppressed_this_call: Cell::new((0, Category::Events)),
        };
        let model = M::instantiate(&ctx);
        Instance {
            ctx,
            model,
            states: HashSet::new(),
        }
    }

    /// The instance name.
    pub fn name(&self) -> &str {
        &self.ctx.name
    }
    /// The current mode.
    pub fn mode(&self) -> Mode {
        self.ctx.mode
    }
    /// The glue's part of the instance.
    pub fn context(&self) -> &Context {
        &self.ctx
    }
    /// The model.
    pub fn model(&self) -> &M {
        &self.model
    }

    /// Pass a message on unconditionally (it explains a non-OK status).
    pub fn report(&self, status: Status, category: Category, text: &str) {
        self.ctx.report(status, category, text);
    }

    /// Pass a debug message on when its category is enabled.
    pub fn debug(&self, category: Category, text: impl FnOnce() -> String) {
        self.ctx.debug(category, text);
    }

    /// The guard every exported function goes through: logs the call (logFmiCall), checks
    /// that `func` is allowed in the current mode ("illegal call sequence" otherwise), runs
    /// `body` under `catch_unwind`, and turns the outcome into a status. An error (`Err`) is
    /// logged as `"<function>: <error>"` and moves the instance to the Error mode; a panic is
    /// logged and moves it to Fatal (only `fmi2FreeInstance` is accepted afterwards). At most
    /// [`MAX_MESSAGES_PER_CALL`] messages of the call reach the logger, then one saying how
    /// many were suppressed, then the error's own message.
    pub fn call<F: Function>(
        &mut self,
        func: F,
        args: impl FnOnce() -> String,
        body: impl FnOnce(&mut Instance<M>) -> Result<Status, Error>,
    ) -> Status {
        self.ctx.begin_call();
        self.ctx.function.set(func.name());
        let outcome = catch_unwind(AssertUnwindSafe(|| {
            self.debug(Category::FmiCall, || format!("{}({})", func.name(), args()));
            let (mode, interface) = (self.ctx.mode, self.ctx.interface);
            if !func.allowed_in(mode, interface) {
                return Err(Error::IllegalCall {
                    func: func.name(),
                    mode,
                    allowed: func.allowed_modes(interface),
                });
            }
            body(self)
        }));
        // The sink only formats and calls the host; guard it all the same.
        let _ = catch_unwind(AssertUnwindSafe(|| self.ctx.end_call(func)));
        match outcome {
            Ok(Ok(status)) => status,
            Ok(Err(e)) => {
                if self.ctx.mode != Mode::Fatal {
                    self.ctx.mode = Mode::Error;
                }
                (self.ctx.sink)(
                    Status::Error,
                    Category::StatusError,
                    &format!("{}: {e}", func.name()),
                );
                Status::Error
            }
            Err(payload) => {
                self.ctx.mode = Mode::Fatal;
                let text = panic_text(payload.as_ref());
                // The sink only formats and calls the host; guard it all the same.
                let _ = catch_unwind(AssertUnwindSafe(|| {
                    (self.ctx.sink)(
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

    /// `fmi2SetDebugLogging` / `fmi3SetDebugLogging`.
    pub fn set_debug_logging(&mut self, on: bool, categories: &[String]) -> Result<Status, Error> {
        let unknown = self.ctx.logging.set(on, categories);
        if unknown.is_empty() {
            return Ok(Status::Ok);
        }
        let known: Vec<&str> = Category::ALL.iter().map(|c| c.name()).collect();
        self.report(
            Status::Warning,
            Category::StatusWarning,
            &format!(
                "SetDebugLogging: unknown log categories {unknown:?} ignored (this FMU has \
                 {known:?})"
            ),
        );
        Ok(Status::Warning)
    }

    /// `fmi2SetupExperiment` (FMI 3.0 passes the same to [`Instance::enter_initialization`]).
    pub fn setup_experiment(
        &mut self,
        tolerance: Option<f64>,
        start_s: f64,
        stop_s: Option<f64>,
    ) -> Result<Status, Error> {
        if !start_s.is_finite() {
            return Err(Error::StartTimeNotFinite { start_s });
        }
        if let Some(stop) = stop_s {
            if !stop.is_finite() || stop < start_s {
                return Err(Error::InvalidStopTime {
                    start_s,
                    stop_s: stop,
                });
            }
        }
        let e = Experiment {
            tolerance,
            start_s,
            stop_s,
        };
        self.model
            .set_experiment(&self.ctx, e)
            .map_err(Error::model)
    }

    /// `fmi3EnterInitializationMode(tolerance, start, stop)`: the experiment, then
    /// initialization mode.
    pub fn enter_initialization(
        &mut self,
        tolerance: Option<f64>,
        start_s: f64,
        stop_s: Option<f64>,
    ) -> Result<Status, Error> {
        let a = self.setup_experiment(tolerance, start_s, stop_s)?;
        let b = self.enter_initialization_mode()?;
        Ok(a.max(b))
    }

    /// `fmi2EnterInitializationMode`.
    pub fn enter_initialization_mode(&mut self) -> Result<Status, Error> {
        self.ctx.mode = Mode::InitializationMode;
        self.model
            .enter_initialization_mode(&self.ctx)
            .map_err(Error::model)
    }

    /// Exit initialization mode: to StepComplete (Co-Simulation) or Event Mode (Model
    /// Exchange).
    pub fn exit_initialization_mode(&mut self) -> Result<Status, Error> {
        let status = self
            .model
            .exit_initialization_mode(&self.ctx)
            .map_err(Error::model)?;
        self.ctx.mode = match self.ctx.interface {
            Interface::CoSimulation => Mode::StepComplete,
            Interface::ModelExchange => Mode::EventMode,
        };
        Ok(status)
    }

    /// `fmi2Terminate`.
    pub fn terminate(&mut self) -> Result<Status, Error> {
        let status = self.model.terminate(&self.ctx).map_err(Error::model)?;
        self.ctx.mode = Mode::Terminated;
        Ok(status)
    }

    /// Reset: "the same state as if fmi2Instantiate would have been called": every
    /// start value, the debug logging of `fmi2Instantiate`. The FMU states of the instance
    /// stay valid.
    pub fn reset(&mut self) -> Result<Status, Error> {
        self.ctx.mode = Mode::Instantiated;
        self.ctx.logging = LogSettings::new(self.ctx.logging_on_at_instantiation);
        self.model.reset(&self.ctx).map_err(Error::model)
    }

    // ---------------------------------------------------------------------------------------
    // Get and set.

    /// `fmi2GetReal` / `fmi2GetInteger` / `fmi2GetBoolean` (booleans as 0/1): `out[i]` gets
    /// the value of `vrs[i]`.
    pub fn get_values(
        &mut self,
        family: Family,
        vrs: &[u32],
        mut out: impl FnMut(usize, f64),
    ) -> Result<Status, Error> {
        let vars = M::variables();
        for (i, &vr) in vrs.iter().enumerate() {
            let v = lookup(vars, vr, family)?;
            out(i, self.model.get(&self.ctx, v).map_err(Error::model)?);
        }
        Ok(Status::Ok)
    }

    fn check_settable(&self, v: &Variable<M::Access>) -> Result<(), Error> {
        let (name, vr) = (|| v.name.clone(), v.value_reference);
        let mode = self.ctx.mode;
        match v.causality {
            Causality::Parameter => {
                if mode.running() && v.variability == Variability::Fixed {
                    Err(Error::FixedParameter { name: name(), vr })
                } else if mode == Mode::ContinuousTimeMode {
                    Err(Error::TunableOutsideEventMode { name: name(), vr })
                } else {
                    Ok(())
                }
            }
            Causality::Input => Ok(()),
            Causality::Output | Causality::Local => {
                Err(Error::OutputNotSettable { name: name(), vr })
            }
            Causality::Independent => Err(Error::IndependentNotSettable { name: name(), vr }),
        }
    }

    /// `fmi2SetReal` / `fmi2SetInteger` / `fmi2SetBoolean` (booleans 0 or 1, anything else
    /// refused: [`Error::NotABoolean`]). The call is
    /// atomic: every value is checked first (type, causality, variability, min/max), then the
    /// model applies them all or, on error, none.
    pub fn set_values<T: SetValue>(
        &mut self,
        family: Family,
        vrs: &[u32],
        vals: &[T],
    ) -> Result<Status, Error> {
        let vars = M::variables();
        for (&vr, &val) in vrs.iter().zip(vals) {
            let v = lookup(vars, vr, family)?;
            self.check_settable(v)?;
            let x = val.as_f64();
            if family == Family::Boolean && x != 0.0 && x != 1.0 {
                return Err(Error::NotABoolean {
                    name: v.name.clone(),
                    vr,
                    value: x,
                });
            }
            v.check_value(normalize(family, x))?;
        }
        let values = vrs
            .iter()
            .zip(vals)
            .map(|(&vr, &val)| (&vars[vr as usize], normalize(family, val.as_f64())));
        self.model.set(&self.ctx, values).map_err(Error::model)
    }

    // ---------------------------------------------------------------------------------------
    // Stepping and status.

    /// `fmi2DoStep(t, h)`; a `fmi2Discard` moves the instance to StepFailed.
    pub fn do_step(&mut self, t: f64, h: f64) -> Result<Status, Error> {
        if !t.is_finite() || !h.is_finite() {
            return Err(Error::StepNotFinite { t_s: t, h_s: h });
        }
        if h <= 0.0 {
            return Err(Error::StepNotPositive { h_s: h });
        }
        let now = self.model.time();
        if (t - now).abs() > time_tolerance(now) {
            return Err(Error::TimeMismatch { t_s: t, now_s: now });
        }
        if let Some(stop) = self.model.stop_time() {
            let target = t + h;
            if target > stop + time_tolerance(stop) {
                return Err(Error::PastStopTime {
                    target_s: target,
                    stop_s: stop,
                });
            }
        }
        let status = self.model.do_step(&self.ctx, t, h).map_err(Error::model)?;
        if status == Status::Discard {
            self.ctx.mode = Mode::StepFailed;
        }
        Ok(status)
    }

    /// `fmi2LastSuccessfulTime`.
    pub fn last_successful_time(&self) -> f64 {
        self.model.last_successful_time()
    }

    /// `fmi2Terminated`.
    pub fn terminated(&self) -> bool {
        self.model.terminated()
    }

    // ---------------------------------------------------------------------------------------
    // Model Exchange.

    fn check_length(array: &'static str, given: usize, expected: usize) -> Result<(), Error> {
        if given == expected {
            Ok(())
        } else {
            Err(Error::WrongLength {
                array,
                given,
                expected,
            })
        }
    }

    /// `fmi2SetTime` / `fmi3SetTime`: a finite time (s).
    pub fn set_time(&mut self, t_s: f64) -> Result<Status, Error> {
        if !t_s.is_finite() {
            return Err(Error::TimeNotFinite { t_s });
        }
        self.model.set_time(&self.ctx, t_s).map_err(Error::model)
    }

    /// `fmi2SetContinuousStates` / `fmi3SetContinuousStates`: `x` has one finite value per
    /// continuous state.
    pub fn set_continuous_states(&mut self, x: &[f64]) -> Result<Status, Error> {
        Self::check_length("x[]", x.len(), M::continuous_states().len())?;
        if let Some((index, &value)) = x.iter().enumerate().find(|(_, v)| !v.is_finite()) {
            return Err(Error::StateNotFinite { index, value });
        }
        self.model
            .set_continuous_states(&self.ctx, x)
            .map_err(Error::model)
    }

    /// `fmi2GetContinuousStates` / `fmi3GetContinuousStates`.
    pub fn get_continuous_states(&mut self, x: &mut [f64]) -> Result<Status, Error> {
        Self::check_length("x[]", x.len(), M::continuous_states().len())?;
        self.model
            .get_continuous_states(&self.ctx, x)
            .map_err(Error::model)
    }

    /// `fmi2GetDerivatives` / `fmi3GetContinuousStateDerivatives`.
    pub fn get_derivatives(&mut self, dx: &mut [f64]) -> Result<Status, Error> {
        Self::check_length("derivatives[]", dx.len(), M::continuous_states().len())?;
        self.model
            .get_derivatives(&self.ctx, dx)
            .map_err(Error::model)
    }

    /// `fmi2GetEventIndicators` / `fmi3GetEventIndicators`.
    pub fn get_event_indicators(&mut self, z: &mut [f64]) -> Result<Status, Error> {
        Self::check_length("eventIndicators[]", z.len(), M::event_indicators().len())?;
        self.model
            .get_event_indicators(&self.ctx, z)
            .map_err(Error::model)
    }

    /// `fmi2GetNominalsOfContinuousStates` / `fmi3GetNominalsOfContinuousStates`.
    pub fn get_nominals(&mut self, x: &mut [f64]) -> Result<Status, Error> {
        Self::check_length("x_nominal[]", x.len(), M::continuous_states().len())?;
        self.model.get_nominals(x);
        Ok(Status::Ok)
    }

    /// `fmi2EnterEventMode` / `fmi3EnterEventMode`.
    pub fn enter_event_mode(&mut self) -> Result<Status, Error> {
        self.ctx.mode = Mode::EventMode;
        self.model.enter_event_mode(&self.ctx).map_err(Error::model)
    }

    /// `fmi2NewDiscreteStates` / `fmi3UpdateDiscreteStates`: one event iteration.
    pub fn update_discrete_states(&mut self) -> Result<EventUpdate, Error> {
        self.model
            .update_discrete_states(&self.ctx)
            .map_err(Error::model)
    }

    /// `fmi2EnterContinuousTimeMode` / `fmi3EnterContinuousTimeMode`.
    pub fn enter_continuous_time_mode(&mut self) -> Result<Status, Error> {
        self.ctx.mode = Mode::ContinuousTimeMode;
        Ok(Status::Ok)
    }

    /// `fmi3EnterStepMode`: from Event Mode to Step Mode (Co-Simulation with
    /// `eventModeUsed`, which this glue's instantiation refuses: never reached in practice).
    pub fn enter_step_mode(&mut self) -> Result<Status, Error> {
        self.ctx.mode = Mode::StepComplete;
        Ok(Status::Ok)
    }

    /// `fmi2CompletedIntegratorStep` / `fmi3CompletedIntegratorStep`:
    /// `(enter_event_mode, terminate_simulation)`.
    pub fn completed_integrator_step(&mut self) -> Result<(bool, bool), Error> {
        self.model
            .completed_integrator_step(&self.ctx)
            .map_err(Error::model)
    }

    // ---------------------------------------------------------------------------------------
    // FMU state.

    /// `fmi2GetFMUstate`: a copy of the instance's state.
    pub fn capture_state(&self) -> FmuState<M::Snapshot> {
        FmuState {
            mode: self.ctx.mode,
            model: self.model.snapshot(),
        }
    }

    /// `fmi2SetFMUstate`: continue from `s` (its mode too).
    pub fn restore_state(&mut self, s: &FmuState<M::Snapshot>) -> Result<Status, Error> {
        let status = self
            .model
            .restore(&self.ctx, s.mode, &s.model)
            .map_err(Error::model)?;
        self.ctx.mode = s.mode;
        Ok(status)
    }
}
