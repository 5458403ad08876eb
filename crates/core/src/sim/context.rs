//! The read-only context every simulator of one job shares.

use crate::model::dynamics::Model;
use crate::model::error::ModelError;
use crate::sim::config::SimConfig;
use crate::sim::table::GaitTable;
use std::sync::Arc;

/// Read-only context shared by every simulator of one job: the model, the settings, the
/// optional table of time-only data and the divergence cost cap.
#[derive(Debug)]
pub struct SimContext {
    /// The model.
    pub model: Model,
    /// Integrator and objective settings.
    pub config: SimConfig,
    /// Time-only data on the canonical grid.
    pub table: Option<GaitTable>,
    /// J_cap = ∫₀ᵀ Σ ((limit + |q_dj|)/d_j)^n_j dt: the largest one-cycle cost of a run that stays
    /// inside the limit.
    pub j_cap: f64,
}

impl SimContext {
    /// A context; `tabulate` builds the table of time-only data (worth it when many runs follow).
    pub fn new(model: Model, config: SimConfig, tabulate: bool) -> Result<Arc<Self>, ModelError> {
        config.validate()?;
        let half = 0.5 * model.period();
        let steps = Self::steps_for(half, config.max_step_s);
        // Within its memory budget only (sim::table::GAIT_TABLE_BUDGET_BYTES); without it the
        // simulators compute the same samples step by step.
        let table = if tabulate {
            GaitTable::new(&model, steps)
        } else {
            None
        };
        // J_cap by the trapezoidal rule on a periodic integrand (spectrally accurate).
        let n = 4000;
        let period = model.period();
        let j_cap = (0..n)
            .map(|i| {
                let g = model.gait.sample(i as f64 * period / n as f64);
                let e = g.q_d.map(|v| v.abs() + config.divergence_limit_rad);
                config.tunnel.integrand(&e)
            })
            .sum::<f64>()
            * period
            / n as f64;
        Ok(Arc::new(SimContext {
            model,
            config,
            table,
            j_cap,
        }))
    }

    /// The default model and settings, tabulated.
    pub fn default_context() -> Arc<Self> {
        Self::new(Model::default_model(), SimConfig::default(), true).expect("defaults are valid")
    }

    /// Number of equal steps for an interval of `len_s` with steps ≤ `max_step_s`.
    pub fn steps_for(len_s: f64, max_step_s: f64) -> usize {
        ((len_s / max_step_s) * (1.0 - 1e-12)).ceil().max(1.0) as usize
    }
}
