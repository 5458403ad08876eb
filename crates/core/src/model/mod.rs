//! Pure physics of the pelvis + passive device: see `docs/MODEL.md`.
//!
//! Free functions over a read-only [`dynamics::Model`] and explicit data, so the same code
//! serves the command line, the optimizer (many designs in parallel) and co-simulation hosts.
pub mod error;
pub mod fourier;
pub mod gait;
pub mod gait_fit;
pub mod gait_params;
pub mod measured_grf;

pub use error::ModelError;
pub mod device;
pub mod dual;
pub mod dynamics;
pub mod kinematics;
pub mod knee_lock;
pub mod lanes;
pub mod mass;
pub mod scalar;
pub mod springs;
pub mod stance_leg;
pub mod subject;

pub use device::Design;
pub use dynamics::Model;
pub use subject::Subject;
