//! pelvic-core: the physics of a pelvis pushed by a passive assist device, and what is computed
//! from it. No co-simulation interface, no command line, no files but the embedded gait
//! reference.
//!
//! * [`model`]: the physics (docs/MODEL.md): subject, gait reference, kinematics, device, dynamics.
//! * [`sim`]: the one [`sim::Simulator`] that steps the pelvis through time, used by the
//!   command line, the optimizer and co-simulation hosts alike.
//! * [`case`]: the one [`case::Case`] (subject, gait, integrator, tunnel, limits).
//! * [`optimize`]: the design problem on top of the generic CMA-ES, and the optimizer job.
//! * [`analysis`]: stability (Floquet) and fabrication views of a design.
//! * [`trial`]: a gait reference from a measured OpenSim trial (kinematics, ground reactions).
#![deny(unsafe_code)]
#![deny(missing_docs)]

pub mod analysis;
pub mod case;
pub mod json;
pub mod model;
pub mod optimize;
pub mod quantity;
pub mod sim;
pub mod subjects;
pub mod trial;
