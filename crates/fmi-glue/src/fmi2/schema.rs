//! FMI 2.0 `modelDescription.xml`, written with quick-xml's [`Writer`] (and its escaping)
//! from a model's variable table and [`ModelInfo`]: Co-Simulation always, Model Exchange
//! beside it when the model offers it (its continuous states as `derivative` attributes and
//! `Derivatives`, its event-indicator count).

use crate::description::{
    flag, list, to_text, write_enum_items, write_log_categories_and_experiment, write_units,
    Structure,
};
use crate::variables::real;
use crate::{FmuModel, ModelInfo};
use quick_xml::events::{BytesDecl, BytesText, Event};
use quick_xml::Writer;
use std::io;

/// The FMI 2.0 description of `M` with instantiation token `guid`.
pub fn render<M: FmuModel>(info: &ModelInfo, guid: &str) -> String {
    to_text(|w| write_document::<M>(w, info, guid))
}

fn write_document<M: FmuModel>(
    w: &mut Writer<Vec<u8>>,
    info: &ModelInfo,
    guid: &str,
) -> io::Result<()> {
    w.write_event(Event::Decl(BytesDecl::new("1.0", Some("UTF-8"), None)))?;
    // One attribute per line on the root element.
    let indicators = if info.model_exchange {
        M::event_indicators().len()
    } else {
        0
    }
    .to_string();
    let mut root = w.create_element("fmiModelDescription");
    for attr in [
        ("fmiVersion", "2.0"),
        ("modelName", info.model_name),
        ("guid", guid),
        ("description", info.description),
        ("version", info.version),
        ("license", info.license),
        ("generationTool", info.generation_tool.as_str()),
        ("variableNamingConvention", "structured"),
        ("numberOfEventIndicators", indicators.as_str()),
    ] {
        root = root.new_line().with_attribute(attr);
    }
    root.write_inner_content(|w| write_body::<M>(w, info))?;
    Ok(())
}

fn write_body<M: FmuModel>(w: &mut Writer<Vec<u8>>, info: &ModelInfo) -> io::Result<()> {
    let vars = M::variables();
    let states: &[crate::ContinuousState] = if info.model_exchange {
        M::continuous_states()
    } else {
        &[]
    };
    if info.model_exchange {
        w.create_element("ModelExchange")
            .with_attributes([
                ("modelIdentifier", M::MODEL_IDENTIFIER),
                ("needsExecutionTool", "false"),
                ("completedIntegratorStepNotNeeded", "false"),
                (
                    "canBeInstantiatedOnlyOncePerProcess",
                    flag(info.can_be_instantiated_only_once_per_process),
                ),
                ("canNotUseMemoryManagementFunctions", "true"),
                ("canGetAndSetFMUstate", "true"),
                ("canSerializeFMUstate", "true"),
                ("providesDirectionalDerivative", "false"),
            ])
            .write_empty()?;
    }
    w.create_element("CoSimulation")
        .with_attributes([
            ("modelIdentifier", M::MODEL_IDENTIFIER),
            ("needsExecutionTool", "false"),
            (
                "canHandleVariableCommunicationStepSize",
                flag(info.can_handle_variable_communication_step_size),
            ),
            ("canInterpolateInputs", "false"),
            ("maxOutputDerivativeOrder", "0"),
            ("canRunAsynchronuously", "false"),
            (
                "canBeInstantiatedOnlyOncePerProcess",
                flag(info.can_be_instantiated_only_once_per_process),
            ),
            ("canNotUseMemoryManagementFunctions", "true"),
            ("canGetAndSetFMUstate", "true"),
            ("canSerializeFMUstate", "true"),
            ("providesDirectionalDerivative", "false"),
        ])
        .write_empty()?;

    write_units(w, info, vars)?;

    // FMI 2.0: TypeDefinitions holds one or more SimpleType; a model without enumerations
    // writes none.
    if !info.enum_types.is_empty() {
        w.create_element("TypeDefinitions")
            .write_inner_content(|w| {
                for e in info.enum_types {
                    w.create_element("SimpleType")
                        .with_attribute(("name", e.type_name()))
                        .write_inner_content(|w| {
                            w.create_element("Enumeration")
                                .write_inner_content(|w| write_enum_items(w, e))?;
                            Ok(())
                        })?;
                }
                Ok(())
            })?;
    }

    write_log_categories_and_experiment(w, info)?;

    w.create_element("ModelVariables")
        .write_inner_content(|w| {
            for v in vars {
                let comment = format!(" index {} ", v.index());
                w.write_event(Event::Comment(BytesText::from_escaped(comment.as_str())))?;
                let vr = v.value_reference.to_string();
                let mut sv = w
                    .create_element("ScalarVariable")
                    .with_attribute(("name", v.name.as_str()))
                    .with_attribute(("valueReference", vr.as_str()))
                    .with_attribute(("description", v.description.as_str()))
                    .with_attribute(("causality", v.causality.xml_name()))
                    .with_attribute(("variability", v.variability.xml_name()));
                if let Some(i) = v.initial {
                    sv = sv.with_attribute(("initial", i.xml_name()));
                }
                sv.write_inner_content(|w| {
                    let mut attrs: Vec<(&str, String)> = Vec::new();
                    // A state derivative names its state (by ModelVariables index).
                    if let Some(s) = states.iter().find(|s| s.derivative_vr == v.value_reference) {
                        attrs.push(("derivative", (s.state_vr as usize + 1).to_string()));
                    }
                    if let crate::VarType::Enumeration(e) = v.ty {
                        attrs.push(("declaredType", e.type_name().into()));
                    }
                    if let Some(u) = v.unit {
                        attrs.push(("unit", u.into()));
                    }
                    if let Some(d) = v.display_unit {
                        attrs.push(("displayUnit", d.into()));
                    }
                    if let Some(m) = v.min {
                        attrs.push(("min", v.ty.value_text(m)));
                    }
                    if let Some(m) = v.max {
                        attrs.push(("max", v.ty.value_text(m)));
                    }
                    if let Some(n) = v.nominal {
                        attrs.push(("nominal", real(n)));
                    }
                    if let Some(s) = v.start {
                        attrs.push(("start", v.ty.value_text(s)));
                    }
                    w.create_element(v.ty.fmi2_name())
                        .with_attributes(attrs.iter().map(|(k, x)| (*k, x.as_str())))
                        .write_empty()?;
                    Ok(())
                })?;
            }
            Ok(())
        })?;

    // ModelStructure: 1-based positions in ModelVariables (value reference + 1), never value
    // references.
    let structure = Structure::of::<M>(info);
    let index = |vr: u32| (vr + 1).to_string();
    w.create_element("ModelStructure")
        .write_inner_content(|w| {
            w.create_element("Outputs").write_inner_content(|w| {
                for (vr, deps) in &structure.outputs {
                    w.create_element("Unknown")
                        .with_attribute(("index", index(*vr).as_str()))
                        .with_attribute(("dependencies", list(deps.iter().map(|d| d + 1)).as_str()))
                        .write_empty()?;
                }
                Ok(())
            })?;
            if !structure.derivatives.is_empty() {
                w.create_element("Derivatives").write_inner_content(|w| {
                    for vr in &structure.derivatives {
                        w.create_element("Unknown")
                            .with_attribute(("index", index(*vr).as_str()))
                            .write_empty()?;
                    }
                    Ok(())
                })?;
            }
            w.create_element("InitialUnknowns")
                .write_inner_content(|w| {
                    for vr in &structure.initial_unknowns {
                        w.create_element("Unknown")
                            .with_attribute(("index", index(*vr).as_str()))
                            .write_empty()?;
                    }
                    Ok(())
                })?;
            Ok(())
        })?;
    Ok(())
}
