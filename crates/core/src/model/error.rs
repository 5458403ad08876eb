//! The one error type of the model and the simulator: every variant names what went wrong,
//! with the value, its unit and where it happened.

use crate::quantity::Named;
use thiserror::Error;

/// " m", " N/m", or nothing for a quantity without a unit: how a value's unit follows it.
fn unit_suffix(q: &Named) -> String {
    match q.quantity().unit.symbol() {
        "" => String::new(),
        u => format!(" {u}"),
    }
}

/// Errors of the physics, the design and the simulation.
#[derive(Clone, Debug, Error, PartialEq)]
pub enum ModelError {
    /// A value is outside its range (docs/MODEL.md §4, Table 1, or the case's admissible ranges).
    #[error("`{quantity}` = {value}{unit} is outside its bounds [{lower}, {upper}]{unit}", unit = unit_suffix(quantity))]
    OutOfBounds {
        /// The quantity, with its place (rod, angle): every name of it derives from this.
        quantity: Named,
        /// The offending value (unit of the quantity).
        value: f64,
        /// Lower bound (unit of the quantity).
        lower: f64,
        /// Upper bound (unit of the quantity).
        upper: f64,
    },
    /// A value is NaN or infinite.
    #[error("parameter `{name}` is not a finite number ({value})")]
    NotFinite {
        /// Parameter name.
        name: String,
        /// The offending value.
        value: f64,
    },
    /// A spring anchor lies inside the radial keep-out around the subject.
    #[error("anchor of rod {rod} is {radius_m:.4} m from the pelvis axis, inside the keep-out radius {keep_out_m} m (√(x_o² + y_o²) must be ≥ {keep_out_m} m)")]
    KeepOut {
        /// Rod number, 1-based.
        rod: usize,
        /// √(x_o² + y_o²) of its anchor (m).
        radius_m: f64,
        /// The keep-out radius (m).
        keep_out_m: f64,
    },
    /// A design vector of the wrong length.
    #[error(
        "a design vector has 9 values per rod + f_g ({expected} for the paper's 6 rods), got {got}"
    )]
    WrongLength {
        /// Expected number of values.
        expected: usize,
        /// Number given.
        got: usize,
    },
    /// A device with a number of rods the model does not support.
    #[error("a device has {min} to {max} rods (the paper's has 6); this design has {got}")]
    RodCount {
        /// Rods of the design.
        got: usize,
        /// Fewest supported.
        min: usize,
        /// Most supported.
        max: usize,
    },
    /// A request for more integrator work (or more recorded rows) than a run may do.
    #[error("{what} would take {amount:.3e} {unit}, more than the {limit:.0e} allowed (use fewer cycles or evaluations, or a larger max_step)")]
    TooMuchWork {
        /// What was asked for.
        what: &'static str,
        /// How much (integrator steps or rows).
        amount: f64,
        /// `steps` or `rows`.
        unit: &'static str,
        /// The bound.
        limit: f64,
    },
    /// Any other invalid setting (subject, gait, integrator, objective).
    #[error("invalid parameter `{name}` = {value}: {reason}")]
    InvalidParameter {
        /// Parameter name.
        name: String,
        /// The offending value.
        value: f64,
        /// Why it is invalid.
        reason: String,
    },
    /// The embedded data of a subject set is unreadable, or a subject's case is refused.
    #[error("{reason}")]
    SubjectData {
        /// What is wrong, naming the file or the subject.
        reason: String,
    },
    /// A job's options that do not go together (e.g. a warm start outside the stable
    /// objective), in words.
    #[error("{reason}")]
    Options {
        /// Which options, and why.
        reason: String,
    },
    /// A spring became shorter than the minimum length: its direction is undefined.
    #[error("spring of rod {rod} collapsed at t = {time_s:.6} s (length {length_m:.3e} m < {min_length_m} m)")]
    SpringCollapsed {
        /// Rod number, 1-based.
        rod: usize,
        /// Time of the stage that found it (s).
        time_s: f64,
        /// Spring length found (m).
        length_m: f64,
        /// Minimum allowed length (m).
        min_length_m: f64,
    },
    /// The pelvis left the divergence limit.
    #[error("simulation diverged at t = {time_s:.6} s: {angle} = {value_deg:.2}° beyond the limit ±{limit_deg:.1}°")]
    Diverged {
        /// Time the continuous run reaches the limit, located inside the step (s).
        time_s: f64,
        /// Which angle: "psi", "theta", "phi" or "state" (non-finite).
        angle: &'static str,
        /// Its value (degrees, for people).
        value_deg: f64,
        /// The limit (degrees).
        limit_deg: f64,
    },
    /// The stance leg cannot reach its ankle (hip–ankle distance beyond l_t + l_s).
    #[error("at t = {time_s:.6} s the stance leg cannot reach the ankle: hip–ankle distance is {reach_ratio:.4} × the leg length")]
    LegOutOfReach {
        /// Time (s).
        time_s: f64,
        /// Hip–ankle distance / (l_t + l_s), > 1.
        reach_ratio: f64,
    },
    /// The 3×3 system of the angular-momentum balance cannot be solved.
    #[error("singular dynamics at t = {time_s:.6} s: the mass matrix (or the angle-rate map) is not invertible")]
    Singular {
        /// Time (s).
        time_s: f64,
    },
    /// A request for a time before the simulator's current time.
    #[error("cannot step from t = {from_s} s to t = {to_s} s: time only moves forward")]
    TimeBackwards {
        /// Current time (s).
        from_s: f64,
        /// Requested time (s).
        to_s: f64,
    },
    /// The simulator stopped earlier (diverged or collapsed) and must be reset.
    #[error("the simulation has already ended: {cause}")]
    Ended {
        /// The error that ended it.
        cause: String,
    },
}
