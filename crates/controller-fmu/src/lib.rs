//! FMI 2.0 Co-Simulation FMU of a patient's stance-hip controller (`HipController.fmu`),
//! built on the same generic glue (`fmi_glue`) as `PelvicAssist.fmu`; see the section
//! "Coupling a controller: the SSP system" of `docs/FMU.md`.
//!
//! The controller is stateless: at every instant its three outputs are the stance-hip torque
//! (N·m, N frame) the patient applies to the pelvis,
//!
//! ```text
//! τ_x = a·τ_d,x + K_p,φ (φ_d − φ) + K_d,φ (φ̇_d − φ̇)
//! τ_y = a·τ_d,y + K_p,θ (θ_d − θ) + K_d,θ (θ̇_d − θ̇)
//! τ_z = a·τ_d,z + K_p,ψ (ψ_d − ψ) + K_d,ψ (ψ̇_d − ψ̇)
//! ```
//!
//! (ψ is about Z, θ about nearly Y, φ about nearly X), from its inputs: the pelvis angles and
//! rates (rad, rad/s), their reference values, and the healthy stance-hip torque τ_d (N·m)
//! of the reference gait, all of which the pelvis FMU outputs. It needs no model of its own.
//!
//! * [`variables`]: the ordered variable table and where each value lives.
//! * [`model`]: [`HipController`], the model behind an instance ([`fmi_glue::FmuModel`]).
//! * [`package`]: the `.fmu` archive and its HTML documentation; [`ssp`]: the SSP system
//!   `PelvicAssistHipControl.ssp` of both FMUs. The binary `hip-controller-package` writes
//!   both (`fmu_build` runs it): a crate that linked this library and `pelvic-fmu` together
//!   would hold two definitions of every `fmi2*` symbol.
//! * [`exports`]: the 44 `fmi2*` and 75 `fmi3*` C functions of the cdylib
//!   (`fmi_glue::export_fmi2!`, `fmi_glue::export_fmi3!`), the
//!   only module allowed `unsafe_code`.
#![deny(unsafe_code)]
#![deny(missing_docs)]

pub mod error;
#[allow(unsafe_code)]
pub mod exports;
pub mod model;
pub mod package;
pub mod ssp;
pub mod variables;

pub use model::HipController;

/// The FMU's model identifier (binary name, `modelIdentifier` attribute).
pub const MODEL_IDENTIFIER: &str = "HipController";

/// The default pelvic ability a of the patient (the SSP system's too): 0.6, one of the
/// paper's abilities (0, 0.3, 0.6, 0.9), at which the Table 2 device alone lets the pelvis
/// diverge within 20 cycles.
pub const DEFAULT_ABILITY: f64 = 0.6;
/// Default proportional gains (N·m/rad) for ψ, θ, φ: with [`DEFAULT_KD`] they keep the
/// default Table 2 case at ability [`DEFAULT_ABILITY`] inside the objective's tunnel
/// (|q − q_d| < d) over 20 cycles at a coupling step ≤ T/300 (docs/FMU.md).
pub const DEFAULT_KP: [f64; 3] = [16000.0, 16000.0, 24000.0];
/// Default derivative gains (N·m·s/rad) for ψ, θ, φ.
pub const DEFAULT_KD: [f64; 3] = [800.0, 800.0, 800.0];

/// The gains and the ability of the control law.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Gains {
    /// Pelvic ability a (0 = none, 1 = healthy): the share of τ_d the patient produces.
    pub ability: f64,
    /// Proportional gains for ψ, θ, φ (N·m/rad).
    pub kp: [f64; 3],
    /// Derivative gains for ψ, θ, φ (N·m·s/rad).
    pub kd: [f64; 3],
}

impl Default for Gains {
    fn default() -> Self {
        Gains {
            ability: DEFAULT_ABILITY,
            kp: DEFAULT_KP,
            kd: DEFAULT_KD,
        }
    }
}

/// What the controller measures: the pelvis state, its reference and τ_d.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Measured {
    /// Pelvis angles ψ, θ, φ (rad).
    pub q: [f64; 3],
    /// Pelvis rates ψ̇, θ̇, φ̇ (rad/s).
    pub qd: [f64; 3],
    /// Reference angles ψ_d, θ_d, φ_d (rad).
    pub q_ref: [f64; 3],
    /// Reference rates (rad/s).
    pub qd_ref: [f64; 3],
    /// Healthy stance-hip torque τ_d, x, y, z (N·m, N frame).
    pub tau_d: [f64; 3],
}

/// The N-frame axis (0 = x, 1 = y, 2 = z) each angle ψ, θ, φ is fed back on: ψ about Z,
/// θ about nearly Y, φ about nearly X.
pub const AXIS_OF_ANGLE: [usize; 3] = [2, 1, 0];

/// The stance-hip torque (N·m, N frame, x, y, z): a·τ_d plus PD feedback of each angle on
/// its axis ([`AXIS_OF_ANGLE`]).
pub fn hip_torque(g: &Gains, m: &Measured) -> [f64; 3] {
    let mut tau = m.tau_d.map(|t| g.ability * t);
    for (j, &axis) in AXIS_OF_ANGLE.iter().enumerate() {
        tau[axis] += g.kp[j] * (m.q_ref[j] - m.q[j]) + g.kd[j] * (m.qd_ref[j] - m.qd[j]);
    }
    tau
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn law_is_feedforward_plus_pd_per_axis() {
        let g = Gains {
            ability: 0.5,
            kp: [1.0, 10.0, 100.0],
            kd: [2.0, 20.0, 200.0],
        };
        let m = Measured {
            q: [0.1, 0.2, 0.3],
            qd: [1.0, 2.0, 3.0],
            q_ref: [0.0; 3],
            qd_ref: [0.5, 0.5, 0.5],
            tau_d: [4.0, 6.0, 8.0],
        };
        let t = hip_torque(&g, &m);
        // x ← φ, y ← θ, z ← ψ.
        assert_eq!(t[0], 2.0 + 100.0 * -0.3 + 200.0 * -2.5);
        assert_eq!(t[1], 3.0 + 10.0 * -0.2 + 20.0 * -1.5);
        assert_eq!(t[2], 4.0 + 1.0 * -0.1 + 2.0 * (0.5 - 1.0));
        let zero = Gains { ability: 0.0, ..g };
        let on_ref = Measured {
            q: m.q_ref,
            qd: m.qd_ref,
            ..m
        };
        assert_eq!(hip_torque(&zero, &on_ref), [0.0; 3]);
    }
}
