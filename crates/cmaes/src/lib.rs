#![doc = include_str!("../README.md")]
#![deny(unsafe_code)]
#![deny(missing_docs)]

// One concern per module; the public API is re-exported below, plus the `rng` module.
mod boundary;
mod config;
mod error;
mod minimize;
mod optimizer;
mod params;
mod restart;
mod result;
pub mod rng;
mod run;

pub use config::{CmaesConfig, RestartStrategy};
pub use error::CmaesError;
pub use minimize::{minimize, minimize_with_state};
pub use optimizer::Cmaes;
pub use result::{CmaesResult, Progress, Regime, RunSummary, Termination};
