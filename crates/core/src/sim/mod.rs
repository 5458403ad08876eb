//! Time integration and stance switching: the one [`Simulator`] used by the command line, the
//! optimizer and co-simulation hosts.
//!
//! * Fixed-step classical RK4 (order 4) on (q, q̇) plus the objective's quadratures. Every
//!   interval between breakpoints (stance switches at multiples of T/2, and the caller's target
//!   times) is cut into equal steps no longer than `max_step_s`, so steps land exactly on every
//!   switch and the step times are computed as t_a + k·h (no drift).
//! * Everything that depends on time only ([`TimeSample`]) is computed on the fly or, for runs on
//!   the canonical grid (full half cycles from a switch time), read from a [`GaitTable`] shared
//!   by every run of an optimization.

mod config;
mod context;
pub mod csv;
mod lanes;
mod model_exchange;
mod output;
mod run;
mod simulator;
mod step_check;
mod stiffness;
mod table;

pub use crate::model::dynamics::TimeSample;
pub use config::{SimConfig, Tunnel};
pub use context::SimContext;
pub use model_exchange::{ME_ANGLE_INDICATORS, ME_STATES};
pub use output::{Output, Outputs};
pub use run::{CycleStats, RunSummary, Status};
pub use simulator::{SimSnapshot, Simulator};
pub use stiffness::{rate_bound_per_s, step_resolves, RATE_SAMPLES};
pub use table::{GaitTable, GAIT_TABLE_BUDGET_BYTES};
