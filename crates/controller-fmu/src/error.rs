//! The controller FMU's own errors (the glue reports each as `"<fmi2Function>: <error>"`).

/// What the controller refuses.
#[derive(Debug, thiserror::Error)]
pub enum ControllerError {
    /// A variable that is computed, not set.
    #[error("`{name}` cannot be set")]
    NotSettable {
        /// The variable.
        name: String,
    },
    /// An output that is not finite (cannot happen within the declared bounds).
    #[error("`{name}` is not finite")]
    TorqueNotFinite {
        /// The output.
        name: String,
    },
    /// A deserialized state with a value the variable table does not admit.
    #[error("the FMU state is invalid: {0}")]
    StateValue(fmi_glue::Error),
    /// A deserialized state whose time is not a number.
    #[error("the FMU state is invalid: its time is not finite")]
    StateTimeNotFinite,
}
