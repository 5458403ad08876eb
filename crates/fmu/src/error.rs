//! [`PelvisError`]: the failures of the pelvis FMU's model ([`crate::PelvisFmu`]'s
//! [`FmuModel::Error`](fmi_glue::FmuModel::Error)); the glue logs their `Display` after the
//! function's name. A [`ModelError`] of the core is carried whole; the ones a host can fix
//! by a parameter are told in the FMU's words (the FMI names of the variables to change).

use fmi_glue::Mode;
use pelvic_core::model::ModelError;
use pelvic_core::quantity::{DesignValue, Named};
use std::fmt;

/// What was being built when the core refused the parameters.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Stage {
    /// The case's model (subject, gait, integrator): [`pelvic_core::case::Case::context`].
    Model,
    /// The simulator of the design and ability (`fmi2ExitInitializationMode`).
    Device,
    /// A new design set after initialization (nothing changed).
    NewDesign,
    /// The simulator of a state set by `fmi2SetFMUstate`.
    StateDevice,
}

impl fmt::Display for Stage {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            Stage::Model => "the model cannot be built: ",
            Stage::Device => "the device cannot be built: ",
            Stage::NewDesign => "the new design is rejected, nothing changed: ",
            Stage::StateDevice => "the state's device cannot be built: ",
        })
    }
}

/// A failure of the pelvis FMU's model.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum PelvisError {
    /// A time outside the admissible range [−[`TIME_LIMIT_S`](crate::step::TIME_LIMIT_S),
    /// +[`TIME_LIMIT_S`](crate::step::TIME_LIMIT_S)] s (a start, stop or step-end time, or
    /// a time in a deserialized state).
    #[error(
        "{what} = {value_s} s is outside the admissible range [{}, {}] s (beyond it the f64 \
         time grid is coarser than the integrator's 1e-9 s landing tolerance)",
        -crate::step::TIME_LIMIT_S,
        crate::step::TIME_LIMIT_S
    )]
    TimeOutOfRange {
        /// Which time, e.g. `startTime`.
        what: &'static str,
        /// The time given (s).
        value_s: f64,
    },
    /// `fmi2DoStep` with a step that needs more RK4 steps than
    /// [`MAX_STEPS_PER_DO_STEP`](crate::step::MAX_STEPS_PER_DO_STEP); refused before any
    /// work.
    #[error(
        "communicationStepSize = {h_s} s needs about {steps:.3e} RK4 steps of solver.max_step \
         = {max_step_s} s, more than the {} allowed per Co-Simulation step: the allowed step sizes \
         are (0, {h_max_s:.6e}] s (split the step or increase solver.max_step)",
        crate::step::MAX_STEPS_PER_DO_STEP
    )]
    StepTooLong {
        /// `communicationStepSize` (s).
        h_s: f64,
        /// `solver.max_step` (s).
        max_step_s: f64,
        /// The RK4 steps it would take (an upper estimate).
        steps: f64,
        /// The longest step allowed with this max_step (s).
        h_max_s: f64,
    },
    /// A rod's anchor inside the keep-out circle: both anchor parameters are named.
    #[error(
        "{stage}{source} (parameters device.rod[{rod}].x_o and device.rod[{rod}].y_o; set \
         both in one set call when moving an anchor across the keep-out circle)"
    )]
    KeepOut {
        /// What was being built.
        stage: Stage,
        /// Rod number, 1-based.
        rod: usize,
        /// The core's [`ModelError::KeepOut`] (radius and keep-out radius).
        source: ModelError,
    },
    /// `device.f_g` above its upper bound, the subject's body weight M·g (the table's
    /// minimum refuses values below the lower bound first).
    #[error(
        "{stage}`{variable}` = {value} {unit} is outside [{lower}, {upper}] {unit} (f_g is at \
         most the subject's body weight M·g)"
    )]
    FgAboveBodyWeight {
        /// What was being built.
        stage: Stage,
        /// The FMI variable (`device.f_g`).
        variable: String,
        /// The value (N).
        value: f64,
        /// Lower bound (N).
        lower: f64,
        /// Upper bound: the body weight M·g (N).
        upper: f64,
        /// Its unit.
        unit: &'static str,
    },
    /// Another design value outside the bounds the core gives it.
    #[error("{stage}`{variable}` = {value} {unit} is outside [{lower}, {upper}] {unit}")]
    OutOfBounds {
        /// What was being built.
        stage: Stage,
        /// The FMI variable, e.g. `device.rod[3].k`.
        variable: String,
        /// The value.
        value: f64,
        /// Lower bound.
        lower: f64,
        /// Upper bound.
        upper: f64,
        /// Its unit.
        unit: &'static str,
    },
    /// Any other refusal of the core while building `stage`.
    #[error("{stage}{source}")]
    NotBuilt {
        /// What was being built.
        stage: Stage,
        /// The core's error.
        source: ModelError,
    },
    /// The simulator refused inputs, the ability or a snapshot, or failed in a step without
    /// ending the run (a run that diverges or collapses is `fmi2Discard`, not an error); the
    /// core's error is carried whole, its text unchanged.
    #[error(transparent)]
    Simulator(#[from] ModelError),
    /// A deserialized state whose design vectors have the wrong length.
    #[error("the design has {got} values, expected {expected}")]
    StateDesignLength {
        /// Values in the state.
        got: usize,
        /// Values of the FMU's design.
        expected: usize,
    },
    /// A deserialized state with a parameter the table refuses (type, min, max).
    #[error(transparent)]
    StateParameter(fmi_glue::Error),
    /// A deserialized state with a NaN or infinite value.
    #[error("serialized state holds a non-finite {what}")]
    StateNotFinite {
        /// Which value, e.g. `pelvis angle q[1] (rad)`.
        what: String,
    },
    /// A deserialized state with a value outside its bounds, or inconsistent with the rest.
    #[error("serialized state is refused: {what}")]
    StateInvalid {
        /// What is wrong, with the value, its unit and the allowed range.
        what: String,
    },
    /// A deserialized state with an input the table refuses (min, max).
    #[error(transparent)]
    StateInput(fmi_glue::Error),
    /// A state of an initialized mode without the simulator's snapshot.
    #[error("the FMU state (mode {mode:?}) has no simulator snapshot")]
    StateWithoutSimulator {
        /// The state's mode.
        mode: Mode,
    },
}

impl PelvisError {
    /// The core refused to build `stage`: in the FMU's words where a parameter is to blame.
    pub fn building(stage: Stage, e: ModelError) -> Self {
        match e {
            ModelError::KeepOut { rod, .. } => PelvisError::KeepOut {
                stage,
                rod,
                source: e,
            },
            ModelError::OutOfBounds {
                quantity,
                value,
                lower,
                upper,
            } => {
                let variable = quantity.structured_name();
                let unit = quantity.quantity().unit.symbol();
                if quantity == Named::Design(DesignValue::SupportForce) {
                    PelvisError::FgAboveBodyWeight {
                        stage,
                        variable,
                        value,
                        lower,
                        upper,
                        unit,
                    }
                } else {
                    PelvisError::OutOfBounds {
                        stage,
                        variable,
                        value,
                        lower,
                        upper,
                        unit,
                    }
                }
            }
            other => PelvisError::NotBuilt {
                stage,
                source: other,
            },
        }
    }

    /// A closure for `map_err`: [`PelvisError::building`] of `stage`.
    pub(crate) fn while_building(stage: Stage) -> impl FnOnce(ModelError) -> Self {
        move |e| PelvisError::building(stage, e)
    }
}
