//! What `modelDescription.xml` says about this model beyond its variables (name,
//! description, capabilities, units, enumeration types, log categories, default experiment),
//! and the rendered description and GUID.

use crate::rods::{in_words, PerCount};
use crate::variables::{n_rods, preset_enum, SIDE};
use crate::PelvisFmu;
use fmi_glue::{Category, DefaultExperiment, EnumType, FmuModel, ModelInfo, UnitDef};
use pelvic_core::model::gait::DEFAULT_STRIDE_TIME_S;
use pelvic_core::sim::SimConfig;

/// The enumeration types of the device described now, in TypeDefinitions order.
fn enum_types() -> &'static [&'static EnumType] {
    static TYPES: PerCount<[&'static EnumType; 2]> = PerCount::new();
    TYPES.get(|| [preset_enum(), &SIDE])
}

/// The model's description text for the device described now.
fn model_text() -> &'static str {
    static TEXT: PerCount<String> = PerCount::new();
    TEXT.get(|| {
        format!(
            "Pelvis and passive pelvic assist device during treadmill walking: \
             Newton–Euler dynamics of the pelvis (ψ, θ, φ) with {} spring–mass rod{} \
             and body-weight support, prescribed single-support gait (Fukuchi 2018, \
             OpenSim gait2354), fixed-step RK4 landing on every stance switch",
            in_words(n_rods()),
            if n_rods() == 1 { "" } else { "s" }
        )
    })
}

/// The units the table uses, with their SI decomposition and display units.
pub fn unit_definitions() -> Vec<UnitDef> {
    fmi_glue::variables::used_units(&fmi_glue::units::SI, <PelvisFmu as FmuModel>::variables())
}

/// This FMU's description of each log category.
pub fn log_category_description(c: Category) -> &'static str {
    match c {
        Category::StatusError => {
            "errors: illegal call sequences, invalid arguments or parameter values, failed \
             initialization (always reported)"
        }
        Category::StatusWarning => "warnings: unknown log categories, the stance leg out of reach",
        Category::FmiCall => "every FMI function call with its arguments",
        Category::Events => {
            "simulation events: stance switches, divergence (Discard in Co-Simulation, terminateSimulation in Model Exchange; always reported), \
             tunable parameter changes"
        }
    }
}

/// The metadata of modelDescription.xml.
pub fn info() -> ModelInfo {
    ModelInfo {
        model_exchange: true,
        model_name: crate::MODEL_IDENTIFIER,
        description: model_text(),
        version: env!("CARGO_PKG_VERSION"),
        license: "MIT",
        generation_tool: format!("pelvic-assist {}", env!("CARGO_PKG_VERSION")),
        can_handle_variable_communication_step_size: true,
        can_be_instantiated_only_once_per_process: false,
        units: &fmi_glue::units::SI,
        enum_types: enum_types(),
        log_category_description,
        default_experiment: DefaultExperiment {
            start_s: 0.0,
            stop_s: 2.0 * DEFAULT_STRIDE_TIME_S,
            step_s: SimConfig::default().max_step_s,
        },
    }
}

/// The instantiation token (GUID), derived from the model description.
pub fn guid() -> &'static str {
    PelvisFmu::description().guid()
}

/// The complete `modelDescription.xml` text (FMI 2.0).
pub fn model_description_xml() -> String {
    PelvisFmu::description().xml().to_string()
}

/// The FMI 3.0 `instantiationToken`, derived from the FMI 3.0 model description.
pub fn fmi3_token() -> &'static str {
    PelvisFmu::description().fmi3_token()
}

/// The complete FMI 3.0 `modelDescription.xml` text.
pub fn fmi3_model_description_xml() -> String {
    PelvisFmu::description().fmi3_xml().to_string()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn guid_is_stable_and_well_formed() {
        let g = guid();
        assert_eq!(g.len(), 38);
        assert!(g.starts_with('{') && g.ends_with('}'));
        assert_eq!(&g[15..16], "8", "version nibble");
        assert!(model_description_xml().contains(g));
        assert_eq!(fmi_glue::Description::of::<PelvisFmu>().guid(), g);
    }
}
