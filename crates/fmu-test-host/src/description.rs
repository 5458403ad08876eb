//! What the host reads of an FMI 2.0 `modelDescription.xml`: the GUID, the model identifier,
//! the variables and the model structure's outputs and initial unknowns.

use std::collections::HashMap;

/// A variable as `modelDescription.xml` declares it.
#[derive(Clone, Debug, Default)]
pub struct Variable {
    /// 1-based position among the `ScalarVariable`s (the index `ModelStructure` uses).
    pub index: usize,
    /// `name`.
    pub name: String,
    /// `valueReference`.
    pub vr: crate::Vr,
    /// The type element: `Real`, `Integer`, `Boolean`, `Enumeration` or `String`.
    pub ty: String,
    /// `causality` (`local` when absent).
    pub causality: String,
    /// `variability` (`continuous` when absent).
    pub variability: String,
    /// The `start` attribute of the type element, as written.
    pub start: Option<String>,
}

/// The parts of a model description the host uses.
pub(crate) struct Parsed {
    pub guid: String,
    pub model_identifier: String,
    pub vars: Vec<Variable>,
    /// `ModelStructure/Outputs`: index and dependencies.
    pub outputs: Vec<(usize, Vec<usize>)>,
    /// `ModelStructure/InitialUnknowns`: indices.
    pub initial_unknowns: Vec<usize>,
}

/// Read `xml`; panics if it is not well-formed or lacks what the host needs.
pub(crate) fn parse(xml: &str) -> Parsed {
    use quick_xml::events::Event;
    let mut r = quick_xml::Reader::from_str(xml);
    let mut guid = None;
    let (mut co_simulation, mut model_exchange) = (None, None);
    let mut vars: Vec<Variable> = Vec::new();
    let mut outputs = Vec::new();
    let mut initial_unknowns = Vec::new();
    let mut section = String::new();
    loop {
        let ev = r.read_event().expect("well-formed XML");
        let (e, empty) = match &ev {
            Event::Start(e) => (e.clone(), false),
            Event::Empty(e) => (e.clone(), true),
            Event::End(e) => {
                if e.name().as_ref() == "Outputs" || e.name().as_ref() == "InitialUnknowns" {
                    section.clear();
                }
                continue;
            }
            Event::Eof => break,
            _ => continue,
        };
        let attrs: HashMap<String, String> = e
            .attributes()
            .map(|a| {
                let a = a.expect("a well-formed attribute");
                (
                    a.key.as_ref().to_string(),
                    a.normalized_value(quick_xml::XmlVersion::Explicit1_0)
                        .expect("an attribute value")
                        .into_owned(),
                )
            })
            .collect();
        let tag = e.name().as_ref().to_string();
        match tag.as_str() {
            "fmiModelDescription" => guid = attrs.get("guid").cloned(),
            "CoSimulation" => co_simulation = attrs.get("modelIdentifier").cloned(),
            "ModelExchange" => model_exchange = attrs.get("modelIdentifier").cloned(),
            "ScalarVariable" => vars.push(Variable {
                index: vars.len() + 1,
                name: attrs["name"].clone(),
                vr: attrs["valueReference"]
                    .parse()
                    .expect("a valueReference is a number"),
                causality: attrs.get("causality").cloned().unwrap_or("local".into()),
                variability: attrs
                    .get("variability")
                    .cloned()
                    .unwrap_or("continuous".into()),
                ..Default::default()
            }),
            "Real" | "Integer" | "Boolean" | "Enumeration" | "String" if !vars.is_empty() => {
                let v = vars.last_mut().unwrap();
                if v.ty.is_empty() {
                    v.ty = tag.clone();
                    v.start = attrs.get("start").cloned();
                }
            }
            "Outputs" | "InitialUnknowns" if !empty => section = tag.clone(),
            "Unknown" => {
                let i: usize = attrs["index"].parse().expect("an index is a number");
                let deps = attrs
                    .get("dependencies")
                    .map(|d| {
                        d.split_whitespace()
                            .map(|x| x.parse().expect("a dependency is a number"))
                            .collect()
                    })
                    .unwrap_or_default();
                match section.as_str() {
                    "Outputs" => outputs.push((i, deps)),
                    "InitialUnknowns" => initial_unknowns.push(i),
                    _ => {}
                }
            }
            _ => {}
        }
    }
    Parsed {
        guid: guid.expect("fmiModelDescription has a guid"),
        model_identifier: co_simulation
            .or(model_exchange)
            .expect("a CoSimulation or ModelExchange element with a modelIdentifier"),
        vars,
        outputs,
        initial_unknowns,
    }
}
