//! The errors of the optimizer: invalid bounds or configuration, misuse of ask/tell.

/// Invalid input to the optimizer. No function of this crate panics on bad input: it
/// returns one of these.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum CmaesError {
    /// The bounds have no component.
    #[error("the search space is empty: bounds have no component")]
    EmptyBounds,
    /// Two inputs that must have the same length do not.
    #[error("dimension mismatch in {what}: expected {expected}, found {found}")]
    DimensionMismatch {
        /// Which input is wrong.
        what: &'static str,
        /// Expected length.
        expected: usize,
        /// Length given.
        found: usize,
    },
    /// A bound, or the width `upper − lower`, is not finite.
    #[error("bounds of coordinate {index} are not finite: [{lower}, {upper}]")]
    NonFiniteBound {
        /// Coordinate.
        index: usize,
        /// Lower bound given.
        lower: f64,
        /// Upper bound given.
        upper: f64,
    },
    /// `lower ≥ upper`.
    #[error("bounds of coordinate {index} are empty: lower {lower} >= upper {upper}")]
    EmptyInterval {
        /// Coordinate.
        index: usize,
        /// Lower bound given.
        lower: f64,
        /// Upper bound given.
        upper: f64,
    },
    /// The initial mean is outside the box (or not finite).
    #[error("initial mean coordinate {index} = {value} is outside [{lower}, {upper}]")]
    MeanOutsideBox {
        /// Coordinate.
        index: usize,
        /// Value given.
        value: f64,
        /// Lower bound.
        lower: f64,
        /// Upper bound.
        upper: f64,
    },
    /// `max_evals` is zero.
    #[error("the evaluation budget max_evals is zero")]
    ZeroBudget,
    /// The initial step size is not a finite positive number.
    #[error("initial sigma {sigma} must be finite and positive")]
    InvalidSigma {
        /// Value given.
        sigma: f64,
    },
    /// The population size is below 2.
    #[error("population size {population_size} is below 2")]
    InvalidPopulation {
        /// Value given.
        population_size: usize,
    },
    /// A tolerance is negative or NaN.
    #[error("tolerance {name} = {value} must be a non-negative number")]
    InvalidTolerance {
        /// Name of the configuration field.
        name: &'static str,
        /// Value given.
        value: f64,
    },
    /// A restart strategy that is none of `none`, `ipop`, `bipop`.
    #[error("unknown restart strategy `{given}` (none, ipop or bipop)")]
    UnknownRestart {
        /// What was given.
        given: String,
    },
    /// [`Cmaes::tell`](crate::Cmaes::tell) was called without a generation pending from
    /// [`Cmaes::ask`](crate::Cmaes::ask).
    #[error("tell called without a pending generation from ask")]
    NoPendingGeneration,
}
