//! This model's outputs: each output variable is one [`Output`] of the core (name, unit,
//! description and value are defined there, once, and shared with the command line's CSV);
//! what the FMU adds is which inputs an output depends on directly (ModelStructure).

/// An output of the model: the core's definition.
pub use pelvic_core::sim::Output as OutputId;

/// The inputs (0..[`crate::variables::N_INPUTS`]: hip torque x, y, z, support force) output
/// `o` depends on directly at the same instant (direct feedthrough); the rest depend on the
/// state only.
pub fn input_dependencies(o: OutputId) -> &'static [usize] {
    match o {
        // q̈ solves the balance with the input torque and force on the right-hand side;
        // the hip force and the ground reaction follow from q̈ and the support force.
        OutputId::Acceleration(_) | OutputId::HipForce(_) | OutputId::GroundReaction(_) => {
            &[0, 1, 2, 3]
        }
        // a·τ_d + τ_ext.
        OutputId::TorquePatient(0) => &[0],
        OutputId::TorquePatient(1) => &[1],
        OutputId::TorquePatient(_) => &[2],
        _ => &[],
    }
}
