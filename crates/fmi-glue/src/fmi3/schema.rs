//! FMI 3.0 `modelDescription.xml`, written with quick-xml's [`Writer`] (and its escaping)
//! from the same variable table and [`ModelInfo`] as the FMI 2.0 one: the same names and
//! value references, FMI 3.0 types (`Float64`, `Int32`, `Boolean`, `Enumeration`), Model
//! Exchange and Co-Simulation, and a ModelStructure by value reference.

use crate::description::{
    flag, list, to_text, write_enum_items, write_log_categories_and_experiment, write_units,
    Structure,
};
use crate::variables::{VarType, Variable};
use crate::{FmuModel, ModelInfo};
use quick_xml::events::{BytesDecl, Event};
use quick_xml::Writer;
use std::io;

/// A `Float64Type` of the description: a unit, display unit and nominal value that
/// Float64 variables share.
struct FloatType {
    name: String,
    unit: Option<&'static str>,
    display_unit: Option<&'static str>,
    nominal: Option<f64>,
}

impl FloatType {
    /// Whether `v` is of this type.
    fn of<A>(&self, v: &Variable<A>) -> bool {
        v.ty == VarType::Float64
            && (v.unit, v.display_unit, v.nominal) == (self.unit, self.display_unit, self.nominal)
    }
}

/// The Float64Types of `vars`, in order of first use: one per (unit, display unit, nominal)
/// of a Float64 variable that has any of them, named after them (`rad`, `rad in deg`,
/// `N.m, nominal 10.0`).
fn float_types<A>(vars: &[Variable<A>]) -> Vec<FloatType> {
    let mut types: Vec<FloatType> = Vec::new();
    for v in vars.iter().filter(|v| v.ty == VarType::Float64) {
        if (v.unit, v.display_unit, v.nominal) == (None, None, None)
            || types.iter().any(|t| t.of(v))
        {
            continue;
        }
        let mut name = v.unit.unwrap_or("1").to_string();
        if let Some(d) = v.display_unit {
            name.push_str(&format!(" in {d}"));
        }
        if let Some(n) = v.nominal {
            name.push_str(&format!(", nominal {}", crate::variables::real(n)));
        }
        types.push(FloatType {
            name,
            unit: v.unit,
            display_unit: v.display_unit,
            nominal: v.nominal,
        });
    }
    types
}

/// The FMI 3.0 description of `M` with instantiation token `token`.
pub fn render<M: FmuModel>(info: &ModelInfo, token: &str) -> String {
    to_text(|w| write_document::<M>(w, info, token))
}

fn write_document<M: FmuModel>(
    w: &mut Writer<Vec<u8>>,
    info: &ModelInfo,
    token: &str,
) -> io::Result<()> {
    w.write_event(Event::Decl(BytesDecl::new("1.0", Some("UTF-8"), None)))?;
    let mut root = w.create_element("fmiModelDescription");
    for attr in [
        ("fmiVersion", "3.0"),
        ("modelName", info.model_name),
        ("instantiationToken", token),
        ("description", info.description),
        ("version", info.version),
        ("license", info.license),
        ("generationTool", info.generation_tool.as_str()),
        ("variableNamingConvention", "structured"),
    ] {
        root = root.new_line().with_attribute(attr);
    }
    root.write_inner_content(|w| write_body::<M>(w, info))?;
    Ok(())
}

fn write_body<M: FmuModel>(w: &mut Writer<Vec<u8>>, info: &ModelInfo) -> io::Result<()> {
    let vars = M::variables();
    let common = [
        ("modelIdentifier", M::MODEL_IDENTIFIER),
        ("needsExecutionTool", "false"),
        (
            "canBeInstantiatedOnlyOncePerProcess",
            flag(info.can_be_instantiated_only_once_per_process),
        ),
        ("canGetAndSetFMUState", "true"),
        ("canSerializeFMUState", "true"),
        ("providesDirectionalDerivatives", "false"),
        ("providesAdjointDerivatives", "false"),
    ];
    let states: &[crate::ContinuousState] = if info.model_exchange {
        M::continuous_states()
    } else {
        &[]
    };
    if info.model_exchange {
        w.create_element("ModelExchange")
            .with_attributes(common)
            .with_attribute(("needsCompletedIntegratorStep", "true"))
            .write_empty()?;
    }
    w.create_element("CoSimulation")
        .with_attributes(common)
        .with_attributes([
            ("canHandleVariableCommunicationStepSize", "true"),
            ("maxOutputDerivativeOrder", "0"),
            ("providesIntermediateUpdate", "false"),
            ("mightReturnEarlyFromDoStep", "false"),
            ("canReturnEarlyAfterIntermediateUpdate", "false"),
            ("hasEventMode", "false"),
        ])
        .write_empty()?;

    write_units(w, info, vars)?;

    // A Float64 variable's unit, display unit and nominal value are those of its declared
    // type: one Float64Type per combination the table uses. The standard allows them on the
    // variable too, but importers differ: the `fmi` crate (0.8) refuses those attributes on
    // a variable and reads them on a type, as every FMI 3.0 importer does.
    let float_types = float_types(vars);
    if !info.enum_types.is_empty() || !float_types.is_empty() {
        w.create_element("TypeDefinitions")
            .write_inner_content(|w| {
                for t in &float_types {
                    let mut e = w
                        .create_element("Float64Type")
                        .with_attribute(("name", t.name.as_str()));
                    if let Some(u) = t.unit {
                        e = e.with_attribute(("unit", u));
                    }
                    if let Some(d) = t.display_unit {
                        e = e.with_attribute(("displayUnit", d));
                    }
                    if let Some(n) = t.nominal {
                        e = e.with_attribute(("nominal", crate::variables::real(n).as_str()));
                    }
                    e.write_empty()?;
                }
                for e in info.enum_types {
                    w.create_element("EnumerationType")
                        .with_attribute(("name", e.type_name()))
                        .write_inner_content(|w| write_enum_items(w, e))?;
                }
                Ok(())
            })?;
    }

    write_log_categories_and_experiment(w, info)?;

    w.create_element("ModelVariables")
        .write_inner_content(|w| {
            for v in vars {
                let mut attrs: Vec<(&str, String)> = vec![
                    ("name", v.name.clone()),
                    ("valueReference", v.value_reference.to_string()),
                    ("description", v.description.clone()),
                    ("causality", v.causality.xml_name().into()),
                    ("variability", v.variability.xml_name().into()),
                ];
                if let Some(i) = v.initial {
                    attrs.push(("initial", i.xml_name().into()));
                }
                if let VarType::Enumeration(e) = v.ty {
                    attrs.push(("declaredType", e.type_name().into()));
                }
                if let Some(t) = float_types.iter().find(|t| t.of(v)) {
                    attrs.push(("declaredType", t.name.clone()));
                }
                if let Some(m) = v.min {
                    attrs.push(("min", v.ty.value_text(m)));
                }
                if let Some(m) = v.max {
                    attrs.push(("max", v.ty.value_text(m)));
                }
                if let Some(s) = v.start {
                    attrs.push(("start", v.ty.value_text(s)));
                }
                // A state derivative names its state (by value reference).
                if let Some(s) = states.iter().find(|s| s.derivative_vr == v.value_reference) {
                    attrs.push(("derivative", s.state_vr.to_string()));
                }
                w.create_element(v.ty.fmi3_name())
                    .with_attributes(attrs.iter().map(|(k, x)| (*k, x.as_str())))
                    .write_empty()?;
            }
            Ok(())
        })?;

    // ModelStructure, by value reference.
    let structure = Structure::of::<M>(info);
    w.create_element("ModelStructure")
        .write_inner_content(|w| {
            for (vr, deps) in &structure.outputs {
                w.create_element("Output")
                    .with_attribute(("valueReference", vr.to_string().as_str()))
                    .with_attribute(("dependencies", list(deps.iter().copied()).as_str()))
                    .write_empty()?;
            }
            for (element, vrs) in [
                ("ContinuousStateDerivative", &structure.derivatives),
                ("InitialUnknown", &structure.initial_unknowns),
                ("EventIndicator", &structure.event_indicators),
            ] {
                for vr in vrs {
                    w.create_element(element)
                        .with_attribute(("valueReference", vr.to_string().as_str()))
                        .write_empty()?;
                }
            }
            Ok(())
        })?;
    Ok(())
}
