//! A model's rendered descriptions, one per version ([`crate::fmi2::schema`],
//! [`crate::fmi3::schema`]), and the instantiation token of each: a GUID derived from a hash
//! of its own text (rendered with a zero token in its place), so that any change of the
//! table or the metadata changes it.

use crate::logging::Category;
use crate::variables::{real, used_units, Causality, EnumType, Variable};
use crate::{FmuModel, ModelInfo};
use quick_xml::Writer;
use std::io;

/// The token placeholder hashed in place of the real token.
pub(crate) const GUID_PLACEHOLDER: &str = "{00000000-0000-0000-0000-000000000000}";

/// A model's rendered descriptions: the FMI 2.0 and FMI 3.0 texts, their tokens, and a
/// 64-bit hash of the FMI 2.0 GUID (written into serialized FMU states: a state of one
/// version's FMU is a state of the other's, since the model is the same).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Description {
    xml: String,
    guid: String,
    fmi3_xml: String,
    fmi3_token: String,
    token_hash: u64,
}

/// Render with a zero token, derive the token from that text's hash, render again with it.
fn with_token(render: impl Fn(&str) -> String) -> (String, String) {
    let token = guid_from(fnv1a128(render(GUID_PLACEHOLDER).as_bytes()));
    (render(&token), token)
}

impl Description {
    /// Render the descriptions of `M` (each twice: once with a zero token to derive it).
    pub fn of<M: FmuModel>() -> Self {
        let info = M::info();
        let (xml, guid) = with_token(|t| crate::fmi2::schema::render::<M>(&info, t));
        let (fmi3_xml, fmi3_token) = with_token(|t| crate::fmi3::schema::render::<M>(&info, t));
        let token_hash = fnv1a128(guid.as_bytes()) as u64;
        Description {
            xml,
            guid,
            fmi3_xml,
            fmi3_token,
            token_hash,
        }
    }

    /// The complete FMI 2.0 `modelDescription.xml` text.
    pub fn xml(&self) -> &str {
        &self.xml
    }

    /// The FMI 2.0 instantiation token: a GUID made from the FNV-1a 128-bit hash of the
    /// model description (with a zero GUID in its place). Any change of the table changes it.
    pub fn guid(&self) -> &str {
        &self.guid
    }

    /// The complete FMI 3.0 `modelDescription.xml` text.
    pub fn fmi3_xml(&self) -> &str {
        &self.fmi3_xml
    }

    /// The FMI 3.0 `instantiationToken`, by the same rule from the FMI 3.0 text.
    pub fn fmi3_token(&self) -> &str {
        &self.fmi3_token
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

// -------------------------------------------------------------------------------------------
// What both versions write alike (UnitDefinitions, LogCategories, DefaultExperiment).

/// `"true"` / `"false"`.
pub(crate) fn flag(b: bool) -> &'static str {
    if b {
        "true"
    } else {
        "false"
    }
}

/// The XML text a writer function produces (two-space indent, a final newline).
pub(crate) fn to_text(write: impl FnOnce(&mut Writer<Vec<u8>>) -> io::Result<()>) -> String {
    let mut w = Writer::new_with_indent(Vec::new(), b' ', 2);
    write(&mut w).expect("writing XML into a Vec cannot fail");
    let mut bytes = w.into_inner();
    bytes.push(b'\n');
    String::from_utf8(bytes).expect("quick-xml writes the UTF-8 it is given")
}

/// `UnitDefinitions`: the units the variables use (the same elements in FMI 2.0 and 3.0).
pub(crate) fn write_units<A>(
    w: &mut Writer<Vec<u8>>,
    info: &ModelInfo,
    vars: &[Variable<A>],
) -> io::Result<()> {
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

    Ok(())
}

/// `LogCategories` and `DefaultExperiment` (the same elements in FMI 2.0 and 3.0).
pub(crate) fn write_log_categories_and_experiment(
    w: &mut Writer<Vec<u8>>,
    info: &ModelInfo,
) -> io::Result<()> {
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

    Ok(())
}

/// The `Item`s of an enumeration type (the same elements in FMI 2.0 and 3.0).
pub(crate) fn write_enum_items(w: &mut Writer<Vec<u8>>, e: &EnumType) -> io::Result<()> {
    for (name, value, description) in e.items() {
        w.create_element("Item")
            .with_attribute(("name", *name))
            .with_attribute(("value", value.to_string().as_str()))
            .with_attribute(("description", *description))
            .write_empty()?;
    }
    Ok(())
}

/// The model structure both versions describe, by value reference (FMI 2.0 writes each as
/// its ModelVariables index, value reference + 1: the same order).
pub(crate) struct Structure {
    /// Each output and the knowns it depends on directly. With Model Exchange the continuous
    /// states are knowns too: an output that is a state depends on nothing else, every other
    /// output on its inputs and on the states (never understated).
    pub(crate) outputs: Vec<(u32, Vec<u32>)>,
    /// The state derivatives, in state-vector order (Model Exchange).
    pub(crate) derivatives: Vec<u32>,
    /// The outputs and the state derivatives that are no outputs, in table order.
    pub(crate) initial_unknowns: Vec<u32>,
    /// The event-indicator variables (Model Exchange).
    pub(crate) event_indicators: Vec<u32>,
}

impl Structure {
    /// The structure of `M` (its Model Exchange part only when `info` offers it).
    pub(crate) fn of<M: FmuModel>(info: &ModelInfo) -> Self {
        let vars = M::variables();
        let (states, indicators): (&[crate::ContinuousState], &[u32]) = if info.model_exchange {
            (M::continuous_states(), M::event_indicators())
        } else {
            (&[], &[])
        };
        let state_vrs: Vec<u32> = states.iter().map(|s| s.state_vr).collect();
        let input_vrs: Vec<u32> = vars
            .iter()
            .filter(|v| v.causality == Causality::Input)
            .map(|v| v.value_reference)
            .collect();
        let outputs: Vec<(u32, Vec<u32>)> = vars
            .iter()
            .filter(|v| v.causality == Causality::Output)
            .map(|v| {
                let deps = if state_vrs.contains(&v.value_reference) {
                    Vec::new()
                } else {
                    let mut d: Vec<u32> = M::output_dependencies(v.access)
                        .iter()
                        .map(|k| input_vrs[*k])
                        .chain(state_vrs.iter().copied())
                        .collect();
                    d.sort_unstable();
                    d
                };
                (v.value_reference, deps)
            })
            .collect();
        let derivatives: Vec<u32> = states.iter().map(|s| s.derivative_vr).collect();
        let mut initial_unknowns: Vec<u32> = outputs.iter().map(|(vr, _)| *vr).collect();
        for d in &derivatives {
            if !initial_unknowns.contains(d) {
                initial_unknowns.push(*d);
            }
        }
        initial_unknowns.sort_unstable();
        Structure {
            outputs,
            derivatives,
            initial_unknowns,
            event_indicators: indicators.to_vec(),
        }
    }
}

/// Numbers as the space-separated list of an XML attribute.
pub(crate) fn list(numbers: impl IntoIterator<Item = u32>) -> String {
    numbers
        .into_iter()
        .map(|n| n.to_string())
        .collect::<Vec<_>>()
        .join(" ")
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
