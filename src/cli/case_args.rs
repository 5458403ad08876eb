//! The subject, gait and integrator options shared by the subcommands, and their [`Case`].

use clap::Args;
use pelvic_core::case::Case;

/// Subject, gait and integrator settings shared by the subcommands.
#[derive(Args, Clone, Debug)]
pub(crate) struct CaseArgs {
    /// Body mass (kg).
    #[arg(long, default_value_t = 70.0)]
    mass: f64,
    /// Body height (m).
    #[arg(long, default_value_t = 1.74)]
    height: f64,
    /// Treadmill speed (m/s).
    #[arg(long, default_value_t = 0.6)]
    speed: f64,
    /// Stride time (s).
    #[arg(long, default_value_t = 1.44)]
    stride_time: f64,
    /// Harmonics of the prescribed gait signals.
    #[arg(long, default_value_t = 8)]
    harmonics: usize,
    /// Largest integrator step (s).
    #[arg(long, default_value_t = 0.0072)]
    step: f64,
    /// Divergence limit (degrees).
    #[arg(long, default_value_t = 60.0)]
    divergence_limit: f64,
    /// Add the upper body's inertial force at the pelvis COM (default: weight only).
    #[arg(long)]
    upper_body_inertia: bool,
}

impl CaseArgs {
    pub(crate) fn case(&self) -> Case {
        Case {
            mass_kg: self.mass,
            height_m: self.height,
            belt_speed_m_s: self.speed,
            stride_time_s: self.stride_time,
            harmonics: self.harmonics,
            max_step_s: self.step,
            divergence_limit_rad: self.divergence_limit.to_radians(),
            upper_body_inertia: self.upper_body_inertia,
            ..Case::default()
        }
    }
}
