//! The controller FMU's own errors (the glue reports each as `"<fmi2Function>: <error>"`).

/// What the controller refuses.
#[derive(Debug, thiserror::Error)]
pub enum ControllerError {
    /// `fmi2SetupExperiment` with a start time that is not a number.
    #[error("start time {start_s} is not a finite number")]
    StartTimeNotFinite {
        /// The start time (s).
        start_s: f64,
    },
    /// A stop time before the start, or not a number.
    #[error("stop time {stop_s} s must be a finite number ≥ the start time {start_s} s")]
    InvalidStopTime {
        /// The stop time (s).
        stop_s: f64,
        /// The start time (s).
        start_s: f64,
    },
    /// A variable that is computed, not set.
    #[error("`{name}` cannot be set")]
    NotSettable {
        /// The variable.
        name: String,
    },
    /// A communication point or step size that is not a number.
    #[error("communication point {t_s} s and step size {h_s} s must be finite numbers")]
    StepNotFinite {
        /// The communication point (s).
        t_s: f64,
        /// The step size (s).
        h_s: f64,
    },
    /// A step size ≤ 0.
    #[error("the communication step size must be > 0 s, got {h_s} s")]
    StepNotPositive {
        /// The step size (s).
        h_s: f64,
    },
    /// A communication point that is not the FMU's time.
    #[error(
        "currentCommunicationPoint = {t_s} s does not match the FMU's time {now_s} s \
         (difference {:e} s, tolerance {tolerance_s:e} s)",
        t_s - now_s
    )]
    TimeMismatch {
        /// The communication point (s).
        t_s: f64,
        /// The FMU's time (s).
        now_s: f64,
        /// The tolerance (s).
        tolerance_s: f64,
    },
    /// A step past the stop time.
    #[error(
        "the step to t = {target_s} s goes past the stop time {stop_s} s set by \
         fmi2SetupExperiment"
    )]
    PastStopTime {
        /// Where the step would end (s).
        target_s: f64,
        /// The stop time (s).
        stop_s: f64,
    },
    /// A deserialized state with a value the variable table does not admit.
    #[error("the FMU state is invalid: {0}")]
    StateValue(fmi2_glue::Error),
    /// A deserialized state whose time is not a number.
    #[error("the FMU state is invalid: its time is not finite")]
    StateTimeNotFinite,
}
