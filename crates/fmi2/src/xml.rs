//! `modelDescription.xml`, written with quick-xml's [`Writer`] (and its escaping) from a
//! model's variable table and [`ModelInfo`], and the instantiation token (GUID) derived from
//! a hash of that text.

use crate::logging::Category;
use crate::variables::{real, used_units, Causality};
use crate::{FmuModel, ModelInfo};
use quick_xml::events::{BytesDecl, BytesText, Event};
use quick_xml::Writer;
use std::io;

/// The GUID placeholder hashed in place of the real token.
const GUID_PLACEHOLDER: &str = "{00000000-0000-0000-0000-000000000000}";

/// A model's rendered description: the XML text, its GUID and the GUID's 64-bit hash
/// (written into serialized FMU states).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Description {
    xml: String,
    guid: String,
    token_hash: u64,
}

impl Description {
    /// Render the description of `M` (twice: once with a zero GUID to derive the GUID).
    pub fn of<M: FmuModel>() -> Self {
        let info = M::info();
        let guid = guid_from(fnv1a128(render::<M>(&info, GUID_PLACEHOLDER).as_bytes()));
        let xml = render::<M>(&info, &guid);
        let token_hash = fnv1a128(guid.as_bytes()) as u64;
        Description {
            xml,
            guid,
            token_hash,
        }
    }

    /// The complete `modelDescription.xml` text.
    pub fn xml(&self) -> &str {
        &self.xml
    }

    /// The instantiation token: a GUID made from the FNV-1a 128-bit hash of the model
    /// description (with a zero GUID in its place). Any change of the table changes it.
    pub fn guid(&self) -> &str {
        &self.guid
    }

    /// A 64-bit hash of the instantiation token.
    pub fn token_hash(&self) -> u64 {
        self.token_hash
    }
}

/// FNV-1a, 128 bits.
fn fnv1a128(bytes: &[u8]) -> u128 {
    let mut h: u128 = 0x6c62_272e_07bb_0142_62b8_2175_6295_c58d;
    for b in bytes {
        h ^= u128::from(*b);
        h = h.wrapping_mul(0x0000_0000_0100_0000_0000_0000_0000_013b);
    }
    h
}

/// Format 128 bits as an RFC 9562 version-8 (custom) UUID in braces.
fn guid_from(h: u128) -> String {
    let h = (h & !(0xf << 76)) | (0x8 << 76); // version 8
    let h = (h & !(0x3 << 62)) | (0x2 << 62); // variant 10
    let hex = format!("{h:032x}");
    format!(
        "{{{}-{}-{}-{}-{}}}",
        &hex[0..8],
        &hex[8..12],
        &hex[12..16],
        &hex[16..20],
        &hex[20..32]
    )
}

fn flag(b: bool) -> &'static str {
    if b {
        "true"
    } else {
        "false"
    }
}

fn render<M: FmuModel>(info: &ModelInfo, guid: &str) -> String {
    let mut w = Writer::new_with_indent(Vec::new(), b' ', 2);
    write_document::<M>(&mut w, info, guid).expect("writing XML into a Vec cannot fail");
    let mut bytes = w.into_inner();
    bytes.push(b'\n');
    String::from_utf8(bytes).expect("quick-xml writes the UTF-8 it is given")
}

fn write_document<M: FmuModel>(
    w: &mut Writer<Vec<u8>>,
    info: &ModelInfo,
    guid: &str,
) -> io::Result<()> {
    w.write_event(Event::Decl(BytesDecl::new("1.0", Some("UTF-8"), None)))?;
    // One attribute per line on the root element.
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
        ("numberOfEventIndicators", "0"),
    ] {
        root = root.new_line().with_attribute(attr);
    }
    root.write_inner_content(|w| write_body::<M>(w, info))?;
    Ok(())
}

fn write_body<M: FmuModel>(w: &mut Writer<Vec<u8>>, info: &ModelInfo) -> io::Result<()> {
    let vars = M::variables();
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

    w.create_element("UnitDefinitions")
        .write_inner_content(|w| {
            for u in used_units(info.units, vars) {
                w.create_element("Unit")
                    .with_attribute(("name", u.name))
                    .write_inner_content(|w| {
                        let exps: Vec<(&str, String)> = u
                            .base
                            .iter()
                            .filter(|(_, e)| *e != 0)
                            .map(|(b, e)| (*b, e.to_string()))
                            .collect();
                        w.create_element("BaseUnit")
                            .with_attributes(exps.iter().map(|(b, e)| (*b, e.as_str())))
                            .write_empty()?;
                        for (d, factor) in u.display {
                            w.create_element("DisplayUnit")
                                .with_attribute(("name", *d))
                                .with_attribute(("factor", real(*factor).as_str()))
                                .write_empty()?;
                        }
                        Ok(())
                    })?;
            }
            Ok(())
        })?;

    // FMI 2.0: TypeDefinitions holds one or more SimpleType; a model without enumerations
    // writes none.
    if !info.enum_types.is_empty() {
        w.create_element("TypeDefinitions")
            .write_inner_content(|w| {
                for e in info.enum_types {
                    w.create_element("SimpleType")
                        .with_attribute(("name", e.type_name()))
                        .write_inner_content(|w| {
                            w.create_element("Enumeration").write_inner_content(|w| {
                                for (name, value, description) in e.items() {
                                    w.create_element("Item")
                                        .with_attribute(("name", *name))
                                        .with_attribute(("value", value.to_string().as_str()))
                                        .with_attribute(("description", *description))
                                        .write_empty()?;
                                }
                                Ok(())
                            })?;
                            Ok(())
                        })?;
                }
                Ok(())
            })?;
    }

    w.create_element("LogCategories").write_inner_content(|w| {
        for c in Category::ALL {
            w.create_element("Category")
                .with_attribute(("name", c.name()))
                .with_attribute(("description", (info.log_category_description)(c)))
                .write_empty()?;
        }
        Ok(())
    })?;

    let e = info.default_experiment;
    w.create_element("DefaultExperiment")
        .with_attribute(("startTime", real(e.start_s).as_str()))
        .with_attribute(("stopTime", real(e.stop_s).as_str()))
        .with_attribute(("stepSize", real(e.step_s).as_str()))
        .write_empty()?;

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
                    w.create_element(v.ty.xml_name())
                        .with_attributes(attrs.iter().map(|(k, x)| (*k, x.as_str())))
                        .write_empty()?;
                    Ok(())
                })?;
            }
            Ok(())
        })?;

    // ModelStructure: 1-based positions in ModelVariables, never value references.
    let input_index: Vec<usize> = vars
        .iter()
        .filter(|v| v.causality == Causality::Input)
        .map(|v| v.index())
        .collect();
    let outputs = || vars.iter().filter(|v| v.causality == Causality::Output);
    w.create_element("ModelStructure")
        .write_inner_content(|w| {
            w.create_element("Outputs").write_inner_content(|w| {
                for v in outputs() {
                    let deps: Vec<String> = M::output_dependencies(v.access)
                        .iter()
                        .map(|k| input_index[*k].to_string())
                        .collect();
                    w.create_element("Unknown")
                        .with_attribute(("index", v.index().to_string().as_str()))
                        .with_attribute(("dependencies", deps.join(" ").as_str()))
                        .write_empty()?;
                }
                Ok(())
            })?;
            w.create_element("InitialUnknowns")
                .write_inner_content(|w| {
                    for v in outputs() {
                        w.create_element("Unknown")
                            .with_attribute(("index", v.index().to_string().as_str()))
                            .write_empty()?;
                    }
                    Ok(())
                })?;
            Ok(())
        })?;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn guids_are_well_formed() {
        let g = guid_from(fnv1a128(b"any text"));
        assert_eq!(g.len(), 38);
        assert!(g.starts_with('{') && g.ends_with('}'));
        assert_eq!(&g[15..16], "8", "version nibble");
        assert_eq!(g, guid_from(fnv1a128(b"any text")));
        assert_ne!(g, guid_from(fnv1a128(b"any other text")));
    }
}
