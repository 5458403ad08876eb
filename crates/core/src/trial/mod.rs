//! A gait reference from a measured trial: OpenSim Storage files (`storage`), heel strikes from
//! the ground reactions (`events`), OpenSim's conventions mapped to the model's through the
//! rotation matrices of both (`convention`), and the strides averaged and fitted (`reference`).
//! Text in, coefficients out: the application reads and writes the files.

pub mod convention;
pub mod events;
pub mod export;
pub mod grf;
pub mod reference;
pub mod storage;

pub use events::FootEvents;
pub use reference::{fit_trial, TrialOptions};
pub use storage::{Storage, StorageError};

use crate::model::ModelError;
use thiserror::Error;

/// What keeps a trial from giving a gait reference. Every message is one line.
#[derive(Clone, Debug, Error, PartialEq)]
pub enum TrialError {
    /// The file is not a readable Storage file.
    #[error("{file}: {source}")]
    Storage {
        /// Which file ("the kinematics file", "the ground-reaction file").
        file: &'static str,
        /// What is wrong with it.
        source: StorageError,
    },
    /// A column the import needs is missing.
    #[error("{file} has no column `{column}`")]
    MissingColumn {
        /// Which file.
        file: &'static str,
        /// The column (or the alternatives) looked for.
        column: String,
    },
    /// The kinematics do not say whether angles are in degrees.
    #[error("the kinematics file's header does not say inDegrees=yes or inDegrees=no")]
    NoAngleUnit,
    /// Time does not increase.
    #[error(
        "{file}, line {line}: time {time_s} s does not increase (previous row {previous_s} s)"
    )]
    TimeNotIncreasing {
        /// Which file.
        file: &'static str,
        /// Line (1-based).
        line: usize,
        /// The row's time (s).
        time_s: f64,
        /// The previous row's time (s).
        previous_s: f64,
    },
    /// A NaN or infinite value in a column the import uses.
    #[error("{file}, line {line}: `{column}` is {value}")]
    NotFinite {
        /// Which file.
        file: &'static str,
        /// Line (1-based).
        line: usize,
        /// The column.
        column: String,
        /// The value.
        value: f64,
    },
    /// Fewer than two right heel strikes: no full stride.
    #[error("less than one full stride: {found} right heel strike(s) inside the kinematics ({start_s} to {end_s} s); a stride runs from one right heel strike to the next")]
    NoFullStride {
        /// Right heel strikes inside the data.
        found: usize,
        /// First time of the kinematics (s).
        start_s: f64,
        /// Last time of the kinematics (s).
        end_s: f64,
    },
    /// A heel strike outside the kinematics' time range.
    #[error("heel strike at {time_s} s is outside the kinematics ({start_s} to {end_s} s)")]
    EventOutsideData {
        /// The heel strike (s).
        time_s: f64,
        /// First time of the kinematics (s).
        start_s: f64,
        /// Last time of the kinematics (s).
        end_s: f64,
    },
    /// Heel strikes not in increasing order.
    #[error("heel strikes must increase: {time_s} s follows {previous_s} s")]
    EventsNotIncreasing {
        /// The heel strike (s).
        time_s: f64,
        /// The one before it (s).
        previous_s: f64,
    },
    /// A rotational coordinate beyond ±2π rad (after the header's unit): not a gait, most
    /// likely degrees under a header that says radians.
    #[error("{file}, line {line}: `{column}` = {value_rad:.3} rad ({value_deg:.1}°) is beyond ±2π rad, not a gait; {hint}")]
    ImplausibleAngle {
        /// Which file.
        file: &'static str,
        /// Line (1-based).
        line: usize,
        /// The column.
        column: String,
        /// The value as read, in radians.
        value_rad: f64,
        /// The same in degrees.
        value_deg: f64,
        /// The likely cause and the way out.
        hint: String,
    },
    /// A translation beyond ±10 km: not a gait.
    #[error("{file}, line {line}: `{column}` = {value_m} m is beyond ±{limit_m} m, not a gait")]
    ImplausibleTranslation {
        /// Which file.
        file: &'static str,
        /// Line (1-based).
        line: usize,
        /// The column.
        column: String,
        /// The value (m).
        value_m: f64,
        /// The bound (m).
        limit_m: f64,
    },
    /// A fitted angle signal whose residual against the trial's mean stride is tens of degrees.
    #[error("the fit of `{signal}` misses the trial's mean stride by {rms_deg:.1}° RMS (more than {limit_deg}°), not a gait reference; {hint}")]
    ImplausibleFit {
        /// The signal.
        signal: String,
        /// Its residual (deg).
        rms_deg: f64,
        /// The bound (deg).
        limit_deg: f64,
        /// The likely cause and the way out.
        hint: String,
    },
    /// A bad option of the import.
    #[error("--{name}: {reason}")]
    BadOption {
        /// The option.
        name: &'static str,
        /// Why.
        reason: String,
    },
    /// A fitted value the model refuses (a stride time out of range, say).
    #[error(transparent)]
    Model(#[from] ModelError),
}

/// The `time` column of `s`, checked finite and strictly increasing.
pub(crate) fn checked_time(s: &Storage, file: &'static str) -> Result<Vec<f64>, TrialError> {
    let t = checked_column(s, "time", file)?;
    for i in 1..t.len() {
        if t[i] <= t[i - 1] {
            return Err(TrialError::TimeNotIncreasing {
                file,
                line: s.row_lines[i],
                time_s: t[i],
                previous_s: t[i - 1],
            });
        }
    }
    Ok(t)
}

/// Column `name` of `s`, every value finite.
pub(crate) fn checked_column(
    s: &Storage,
    name: &str,
    file: &'static str,
) -> Result<Vec<f64>, TrialError> {
    let v = s.column(name).ok_or_else(|| TrialError::MissingColumn {
        file,
        column: name.into(),
    })?;
    if let Some(i) = v.iter().position(|x| !x.is_finite()) {
        return Err(TrialError::NotFinite {
            file,
            line: s.row_lines[i],
            column: name.into(),
            value: v[i],
        });
    }
    Ok(v)
}
