//! The toy model of the glue's tests: a first-order lag y' = (u − y)/τ (explicit Euler over
//! each communication step), with a time, a fixed parameter τ (s, ≥ 0.1), an input u and an
//! output y. Co-Simulation only; a step whose |y| exceeds 10 is discarded.

use fmi_glue::{
    Category, Causality, Context, DefaultExperiment, Description, Experiment, FmuModel, Initial,
    Mode, ModelInfo, Status, UnitDef, VarType, Variability, Variable,
};
use serde::{Deserialize, Serialize};
use std::convert::Infallible;
use std::sync::OnceLock;

/// Where a value of the lag lives.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Key {
    /// `time`.
    Time,
    /// `tau` (s).
    Tau,
    /// `u`.
    U,
    /// `y`.
    Y,
}

/// The lag (its own snapshot).
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Lag {
    t: f64,
    tau: f64,
    u: f64,
    y: f64,
}

fn var(name: &str, causality: Causality, variability: Variability, access: Key) -> Variable<Key> {
    Variable {
        name: name.into(),
        value_reference: 0,
        ty: VarType::Float64,
        causality,
        variability,
        initial: match causality {
            Causality::Parameter => Some(Initial::Exact),
            Causality::Output => Some(Initial::Calculated),
            _ => None,
        },
        description: format!("the <{name}> & more"),
        unit: Some("s"),
        display_unit: None,
        start: (causality == Causality::Parameter || causality == Causality::Input).then_some(1.0),
        min: (access == Key::Tau).then_some(0.1),
        max: None,
        nominal: None,
        access,
    }
}

static UNITS: [UnitDef; 1] = [UnitDef {
    name: "s",
    base: &[("s", 1)],
    display: &[],
}];

impl FmuModel for Lag {
    type Access = Key;
    type Snapshot = Lag;
    /// The lag cannot fail.
    type Error = Infallible;
    const MODEL_IDENTIFIER: &'static str = "Lag";
    const STATE_MAGIC: [u8; 8] = *b"LAGSTATE";
    const STATE_VERSION: u32 = 1;

    fn variables() -> &'static [Variable<Key>] {
        static T: OnceLock<Vec<Variable<Key>>> = OnceLock::new();
        T.get_or_init(|| {
            let mut v = vec![
                var(
                    "time",
                    Causality::Independent,
                    Variability::Continuous,
                    Key::Time,
                ),
                var("tau", Causality::Parameter, Variability::Fixed, Key::Tau),
                var("u", Causality::Input, Variability::Continuous, Key::U),
                var("y", Causality::Output, Variability::Continuous, Key::Y),
            ];
            for (i, x) in v.iter_mut().enumerate() {
                x.value_reference = i as u32;
            }
            v
        })
    }
    fn info() -> ModelInfo {
        ModelInfo {
            model_exchange: false,
            model_name: "Lag",
            description: "a first-order lag",
            version: "1",
            license: "MIT",
            generation_tool: "toy".into(),
            can_handle_variable_communication_step_size: true,
            can_be_instantiated_only_once_per_process: false,
            units: &UNITS,
            enum_types: &[],
            log_category_description: Category::generic_description,
            default_experiment: DefaultExperiment {
                start_s: 0.0,
                stop_s: 1.0,
                step_s: 0.1,
            },
        }
    }
    fn description() -> &'static Description {
        static D: OnceLock<Description> = OnceLock::new();
        D.get_or_init(Description::of::<Self>)
    }
    fn output_dependencies(_: Key) -> &'static [usize] {
        &[]
    }
    fn instantiate(_: &Context) -> Self {
        Lag {
            tau: 1.0,
            u: 1.0,
            ..Lag::default()
        }
    }
    fn reset(&mut self, ctx: &Context) -> Result<Status, Infallible> {
        *self = Self::instantiate(ctx);
        Ok(Status::Ok)
    }
    fn set_experiment(&mut self, _: &Context, e: Experiment) -> Result<Status, Infallible> {
        self.t = e.start_s;
        Ok(Status::Ok)
    }
    fn enter_initialization_mode(&mut self, _: &Context) -> Result<Status, Infallible> {
        Ok(Status::Ok)
    }
    fn exit_initialization_mode(&mut self, _: &Context) -> Result<Status, Infallible> {
        Ok(Status::Ok)
    }
    fn get(&mut self, _: &Context, v: &Variable<Key>) -> Result<f64, Infallible> {
        Ok(match v.access {
            Key::Time => self.t,
            Key::Tau => self.tau,
            Key::U => self.u,
            Key::Y => self.y,
        })
    }
    fn set<'a>(
        &mut self,
        _: &Context,
        values: impl Iterator<Item = (&'a Variable<Key>, f64)>,
    ) -> Result<Status, Infallible> {
        for (v, x) in values {
            match v.access {
                Key::Tau => self.tau = x,
                Key::U => self.u = x,
                _ => unreachable!(),
            }
        }
        Ok(Status::Ok)
    }
    fn do_step(&mut self, _: &Context, _t: f64, h: f64) -> Result<Status, Infallible> {
        self.y += h * (self.u - self.y) / self.tau;
        self.t += h;
        Ok(if self.y.abs() > 10.0 {
            Status::Discard
        } else {
            Status::Ok
        })
    }
    fn last_successful_time(&self) -> f64 {
        self.t
    }
    fn time(&self) -> f64 {
        self.t
    }
    fn stop_time(&self) -> Option<f64> {
        None
    }
    fn terminated(&self) -> bool {
        false
    }
    fn snapshot(&self) -> Lag {
        self.clone()
    }
    fn restore(&mut self, _: &Context, _: Mode, s: &Lag) -> Result<Status, Infallible> {
        *self = s.clone();
        Ok(Status::Ok)
    }
}
