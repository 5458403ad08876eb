//! `PelvicAssistHipControl.ssp`: an SSP 1.0 system of `PelvicAssist.fmu` and
//! `HipController.fmu` (SystemStructure.ssd, the parameter set
//! `resources/PelvicAssistHipControl.ssv`, both FMUs in `resources/`).
//!
//! Connections: the pelvis FMU's angles, rates, reference and τ_d (`hip.torque_needed_*`) go
//! to the controller's inputs of the same names; the controller's `hip.torque_*` go to the
//! pelvis FMU's `input.hip_torque_*`. The parameter set sets the pelvis FMU's
//! `subject.ability` to 0, so the patient's a·τ_d is counted once, in the controller.
//!
//! The root system carries two annotations: OMSimulator's (`org.openmodelica`: a fixed-step
//! master, `oms-ma`, at the communication step [`COMMUNICATION_STEP_S`]), which OMSimulator
//! needs to know the system's type, and the coupling note (`org.pelvic-assist.coupling`). The
//! root element holds only what OMSimulator accepts there (System, Units, DefaultExperiment):
//! it refuses any other child, an `ssd:Annotations` too ("wrong xml schema detected").

use crate::variables::{ANGLES, AXES};
use crate::{DEFAULT_ABILITY, DEFAULT_KD, DEFAULT_KP};
use quick_xml::events::{BytesDecl, BytesText, Event};
use quick_xml::Writer;
use std::io::{self, Write};
use std::path::Path;

/// The system's name (the `.ssp` file stem).
pub const SYSTEM_NAME: &str = "PelvicAssistHipControl";
/// The pelvis component's name in the system.
pub const PELVIS: &str = "pelvis";
/// The controller component's name in the system.
pub const CONTROLLER: &str = "controller";
/// The parameter set inside the archive.
pub const SSV_PATH: &str = "resources/PelvicAssistHipControl.ssv";
/// The system's default stop time (s): 20 gait cycles of T = 1.44 s.
/// (written as 28.8, not as the product 20 · 1.44 = 28.799999999999997).
pub const STOP_TIME_S: f64 = 28.8;

/// The SSP 1.0 namespaces, declared on the root of both documents.
const NAMESPACES: [(&str, &str); 3] = [
    (
        "xmlns:ssc",
        "http://ssp-standard.org/SSP1/SystemStructureCommon",
    ),
    (
        "xmlns:ssd",
        "http://ssp-standard.org/SSP1/SystemStructureDescription",
    ),
    (
        "xmlns:ssv",
        "http://ssp-standard.org/SSP1/SystemStructureParameterValues",
    ),
];
/// The system's communication step (s): T/400 = 3.6 ms, the controller FMU's default
/// experiment step, inside the coupling's stability limit (h ≤ T/300; docs/FMU.md). Written as
/// the coupling note's `communicationStepSize` and as OMSimulator's master step.
pub const COMMUNICATION_STEP_S: f64 = crate::model::DEFAULT_STEP_S;

/// OMSimulator's annotation type. OMSimulator takes a system's type from this vendor
/// annotation on the `ssd:System` (`oms:Annotations/oms:SimulationInformation`); without it the
/// type is "none" and the import fails (`[NewSystem] internal error`).
pub const OMS_ANNOTATION: &str = "org.openmodelica";
/// The namespace OMSimulator declares for its `oms:` elements (its schema `oms.xsd`).
/// OMSimulator matches the elements by their prefixed names, so the prefix is `oms`.
pub const OMS_NAMESPACE: &str =
    "https://raw.githubusercontent.com/OpenModelica/OMSimulator/master/schema/oms.xsd";
/// OMSimulator's fixed-step master of a weakly coupled (co-simulation) system, as it names it
/// in `oms:FixedStepMaster description`.
pub const OMS_MASTER: &str = "oms-ma";
/// `relativeTolerance` of the fixed-step master (1): OMSimulator's own default. oms.xsd
/// requires the attribute, but the fixed-step master does not use it (only the variable-step
/// masters' error control does); it declares no `absoluteTolerance` for this element.
pub const OMS_RELATIVE_TOLERANCE: f64 = 1e-4;

/// The namespace of this project's coupling annotation.
const PA_NAMESPACE: &str = "urn:pelvic-assist:ssp";
/// The coupling annotation's type.
pub const COUPLING_ANNOTATION: &str = "org.pelvic-assist.coupling";

/// The units the .ssd names, with their SI base-unit exponents.
const SSD_UNITS: [(&str, &[(&str, &str)]); 5] = [
    ("rad", &[("rad", "1")]),
    ("rad/s", &[("s", "-1"), ("rad", "1")]),
    ("N.m", &[("kg", "1"), ("m", "2"), ("s", "-2")]),
    (
        "N.m/rad",
        &[("kg", "1"), ("m", "2"), ("s", "-2"), ("rad", "-1")],
    ),
    (
        "N.m.s/rad",
        &[("kg", "1"), ("m", "2"), ("s", "-1"), ("rad", "-1")],
    ),
];
/// The units the parameter set names.
const SSV_UNITS: [(&str, &[(&str, &str)]); 2] = [SSD_UNITS[3], SSD_UNITS[4]];

/// One coupled signal: (pelvis connector, controller connector, unit, pelvis → controller).
fn signals() -> Vec<(String, String, &'static str, bool)> {
    let mut s = Vec::new();
    for (suffix, unit) in [("", "rad"), ("_dot", "rad/s")] {
        for prefix in ["pelvis", "reference"] {
            for a in ANGLES {
                let n = format!("{prefix}.{a}{suffix}");
                s.push((n.clone(), n, unit, true));
            }
        }
    }
    for x in AXES {
        let n = format!("hip.torque_needed_{x}");
        s.push((n.clone(), n, "N.m", true));
    }
    for x in AXES {
        s.push((
            format!("input.hip_torque_{x}"),
            format!("hip.torque_{x}"),
            "N.m",
            false,
        ));
    }
    s
}

/// The parameter set: (component, variable, value, unit).
pub fn parameters() -> Vec<(&'static str, String, f64, Option<&'static str>)> {
    let mut p = vec![
        (PELVIS, "subject.ability".to_string(), 0.0, None),
        (
            CONTROLLER,
            "subject.ability".to_string(),
            DEFAULT_ABILITY,
            None,
        ),
    ];
    for (j, a) in ANGLES.iter().enumerate() {
        p.push((
            CONTROLLER,
            format!("gain.kp_{a}"),
            DEFAULT_KP[j],
            Some("N.m/rad"),
        ));
    }
    for (j, a) in ANGLES.iter().enumerate() {
        p.push((
            CONTROLLER,
            format!("gain.kd_{a}"),
            DEFAULT_KD[j],
            Some("N.m.s/rad"),
        ));
    }
    p
}

/// The free texts of the .ssd: the only strings in it that are not names from the variable
/// tables (a test writes others, with every character XML escapes).
struct SsdTexts<'a> {
    generation_tool: &'a str,
    description: &'a str,
    stability_limit: &'a str,
    coupling_note: &'a str,
}

/// `SystemStructure.ssd`.
pub fn ssd_xml() -> io::Result<String> {
    let generation_tool = format!("pelvic-assist {} (fmu_build)", env!("CARGO_PKG_VERSION"));
    let coupling_note = format!(
        "The patient's ability a is counted once: the controller produces a·τ_d \
         (controller.subject.ability = {DEFAULT_ABILITY:?}) and the parameter set sets the pelvis \
         FMU's own pelvis.subject.ability to 0, so the pelvis FMU adds no a·τ_d of its own and \
         a·τ_d is not counted twice. τ_d and the reference come from the pelvis FMU \
         (hip.torque_needed_*, reference.*). Use a communication step of at most T/300 \
         (T = 1.44 s); see docs/FMU.md."
    );
    render(|w| {
        write_ssd(
            w,
            &SsdTexts {
                generation_tool: &generation_tool,
                description: "The pelvis and the Table 2 device (PelvicAssist.fmu) with a \
                              patient's stance-hip controller (HipController.fmu): a·τ_d \
                              feedforward plus PD feedback of the pelvis angles",
                stability_limit: "between T/300 and T/200 (4.8 ms and 7.2 ms) with the default \
                                  gains",
                coupling_note: &coupling_note,
            },
        )
    })
}

/// A document written by `body` into a fresh indented writer, after the XML declaration.
fn render(body: impl FnOnce(&mut Writer<Vec<u8>>) -> io::Result<()>) -> io::Result<String> {
    let mut w = Writer::new_with_indent(Vec::new(), b' ', 2);
    w.write_event(Event::Decl(BytesDecl::new("1.0", Some("UTF-8"), None)))?;
    body(&mut w)?;
    let mut bytes = w.into_inner();
    bytes.push(b'\n');
    String::from_utf8(bytes).map_err(|e| io::Error::new(io::ErrorKind::InvalidData, e))
}

fn write_ssd(w: &mut Writer<Vec<u8>>, t: &SsdTexts) -> io::Result<()> {
    let sig = signals();
    let params = parameters();
    let component = |w: &mut Writer<Vec<u8>>, name: &str, source: &str, pelvis_side: bool| {
        w.create_element("ssd:Component")
            .with_attributes([
                ("name", name),
                ("type", "application/x-fmu-sharedlibrary"),
                ("source", source),
            ])
            .write_inner_content(|w| {
                w.create_element("ssd:Connectors")
                    .write_inner_content(|w| {
                        for (p, k, unit, to_controller) in &sig {
                            let (n, kind) = match (pelvis_side, *to_controller) {
                                (true, true) => (p, "output"),
                                (true, false) => (p, "input"),
                                (false, true) => (k, "input"),
                                (false, false) => (k, "output"),
                            };
                            write_connector(w, n, kind, Some(unit))?;
                        }
                        for (comp, var, _, unit) in &params {
                            if *comp == name {
                                write_connector(w, var, "parameter", *unit)?;
                            }
                        }
                        Ok(())
                    })?;
                Ok(())
            })?;
        Ok::<_, io::Error>(())
    };
    w.create_element("ssd:SystemStructureDescription")
        .with_attributes(NAMESPACES)
        .with_attribute(("xmlns:oms", OMS_NAMESPACE))
        .with_attributes([
            ("version", "1.0"),
            ("name", SYSTEM_NAME),
            ("generationTool", t.generation_tool),
            ("license", "MIT"),
        ])
        .write_inner_content(|w| {
            w.create_element("ssd:System")
                .with_attributes([("name", SYSTEM_NAME), ("description", t.description)])
                .write_inner_content(|w| {
                    w.create_element("ssd:ParameterBindings")
                        .write_inner_content(|w| {
                            w.create_element("ssd:ParameterBinding")
                                .with_attribute(("source", SSV_PATH))
                                .write_empty()?;
                            Ok(())
                        })?;
                    w.create_element("ssd:Elements").write_inner_content(|w| {
                        component(w, PELVIS, "resources/PelvicAssist.fmu", true)?;
                        component(w, CONTROLLER, "resources/HipController.fmu", false)
                    })?;
                    w.create_element("ssd:Connections")
                        .write_inner_content(|w| {
                            for (p, k, _, to_controller) in &sig {
                                let (se, sc, ee, ec) = if *to_controller {
                                    (PELVIS, p, CONTROLLER, k)
                                } else {
                                    (CONTROLLER, k, PELVIS, p)
                                };
                                w.create_element("ssd:Connection")
                                    .with_attributes([
                                        ("startElement", se),
                                        ("startConnector", sc.as_str()),
                                        ("endElement", ee),
                                        ("endConnector", ec.as_str()),
                                    ])
                                    .write_empty()?;
                            }
                            Ok(())
                        })?;
                    write_system_annotations(w, t)
                })?;
            write_units(w, "ssd:Units", &SSD_UNITS)?;
            w.create_element("ssd:DefaultExperiment")
                .with_attributes([
                    ("startTime", "0.0"),
                    ("stopTime", format!("{STOP_TIME_S:?}").as_str()),
                ])
                .write_empty()?;
            Ok(())
        })?;
    Ok(())
}

/// The root system's annotations: OMSimulator's first (it reads only the first
/// `ssc:Annotation` of a system, and only if its type is [`OMS_ANNOTATION`]), then the coupling
/// note.
fn write_system_annotations(w: &mut Writer<Vec<u8>>, t: &SsdTexts) -> io::Result<()> {
    // Decimal notation (xs:decimal in oms.xsd): Display never writes an exponent.
    let step = COMMUNICATION_STEP_S.to_string();
    let rel_tol = OMS_RELATIVE_TOLERANCE.to_string();
    w.create_element("ssd:Annotations")
        .write_inner_content(|w| {
            w.create_element("ssc:Annotation")
                .with_attribute(("type", OMS_ANNOTATION))
                .write_inner_content(|w| {
                    w.create_element("oms:Annotations")
                        .write_inner_content(|w| {
                            w.create_element("oms:SimulationInformation")
                                .write_inner_content(|w| {
                                    w.create_element("oms:FixedStepMaster")
                                        .with_attributes([
                                            ("description", OMS_MASTER),
                                            ("stepSize", step.as_str()),
                                            ("relativeTolerance", rel_tol.as_str()),
                                        ])
                                        .write_empty()?;
                                    Ok(())
                                })?;
                            Ok(())
                        })?;
                    Ok(())
                })?;
            w.create_element("ssc:Annotation")
                .with_attribute(("type", COUPLING_ANNOTATION))
                .write_inner_content(|w| {
                    w.create_element("pa:Coupling")
                        .with_attributes([
                            ("xmlns:pa", PA_NAMESPACE),
                            ("communicationStepSize", step.as_str()),
                            ("stabilityLimit", t.stability_limit),
                        ])
                        .write_text_content(BytesText::new(t.coupling_note))?;
                    Ok(())
                })?;
            Ok(())
        })?;
    Ok(())
}

fn write_connector(
    w: &mut Writer<Vec<u8>>,
    name: &str,
    kind: &str,
    unit: Option<&str>,
) -> io::Result<()> {
    w.create_element("ssd:Connector")
        .with_attributes([("name", name), ("kind", kind)])
        .write_inner_content(|w| {
            let real = w.create_element("ssc:Real");
            match unit {
                Some(u) => real.with_attribute(("unit", u)),
                None => real,
            }
            .write_empty()?;
            Ok(())
        })?;
    Ok(())
}

fn write_units(
    w: &mut Writer<Vec<u8>>,
    element: &str,
    units: &[(&str, &[(&str, &str)])],
) -> io::Result<()> {
    w.create_element(element).write_inner_content(|w| {
        for (name, base) in units {
            w.create_element("ssc:Unit")
                .with_attribute(("name", *name))
                .write_inner_content(|w| {
                    w.create_element("ssc:BaseUnit")
                        .with_attributes(base.iter().copied())
                        .write_empty()?;
                    Ok(())
                })?;
        }
        Ok(())
    })?;
    Ok(())
}

/// `resources/PelvicAssistHipControl.ssv`: the parameter set (names `<component>.<variable>`).
pub fn ssv_xml() -> io::Result<String> {
    render(|w| {
        w.create_element("ssv:ParameterSet")
            .with_attributes(NAMESPACES)
            .with_attributes([("version", "1.0"), ("name", SYSTEM_NAME)])
            .write_inner_content(|w| {
                w.create_element("ssv:Parameters")
                    .write_inner_content(|w| {
                        for (comp, var, value, unit) in parameters() {
                            let name = format!("{comp}.{var}");
                            let value = format!("{value:?}");
                            w.create_element("ssv:Parameter")
                                .with_attribute(("name", name.as_str()))
                                .write_inner_content(|w| {
                                    let real = w
                                        .create_element("ssv:Real")
                                        .with_attribute(("value", value.as_str()));
                                    match unit {
                                        Some(u) => real.with_attribute(("unit", u)),
                                        None => real,
                                    }
                                    .write_empty()?;
                                    Ok(())
                                })?;
                        }
                        Ok(())
                    })?;
                write_units(w, "ssv:Units", &SSV_UNITS)
            })?;
        Ok(())
    })
}

/// Write the `.ssp` archive to `out_path` with the FMUs at `pelvis_fmu` and `controller_fmu`
/// (deflated XML, stored FMUs, fixed timestamps; written by `atomic_file::write_with`: a
/// private temporary file in its folder, renamed).
pub fn write_ssp(out_path: &Path, pelvis_fmu: &Path, controller_fmu: &Path) -> io::Result<()> {
    use zip::write::SimpleFileOptions;
    let read = |p: &Path| {
        std::fs::read(p)
            .map_err(|e| io::Error::new(e.kind(), format!("cannot read {}: {e}", p.display())))
    };
    let entries = [
        (
            "SystemStructure.ssd".to_string(),
            ssd_xml()?.into_bytes(),
            true,
        ),
        (SSV_PATH.to_string(), ssv_xml()?.into_bytes(), true),
        (
            "resources/PelvicAssist.fmu".to_string(),
            read(pelvis_fmu)?,
            false,
        ),
        (
            "resources/HipController.fmu".to_string(),
            read(controller_fmu)?,
            false,
        ),
    ];
    if let Some(dir) = out_path.parent() {
        std::fs::create_dir_all(dir)?;
    }
    let zerr = |e: zip::result::ZipError| io::Error::other(e.to_string());
    // The workspace's one writer: a private temporary in the archive's folder, renamed.
    atomic_file::write_with(out_path, |w| {
        let mut zip = zip::ZipWriter::new(w);
        for (name, data, deflate) in entries {
            let method = if deflate {
                zip::CompressionMethod::Deflated
            } else {
                zip::CompressionMethod::Stored
            };
            let opts = SimpleFileOptions::default()
                .compression_method(method)
                .unix_permissions(0o644);
            zip.start_file(name, opts).map_err(zerr)?;
            zip.write_all(&data)?;
        }
        zip.finish().map_err(zerr)?.flush()
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use quick_xml::escape::resolve_predefined_entity;
    use quick_xml::events::BytesStart;
    use quick_xml::{Reader, XmlVersion};
    use std::error::Error;

    type TestResult = Result<(), Box<dyn Error>>;

    /// An element read back: its name, attributes (unescaped), text and child elements.
    #[derive(Debug, Default)]
    struct Node {
        name: String,
        attrs: Vec<(String, String)>,
        text: String,
        children: Vec<Node>,
    }

    impl Node {
        fn attr(&self, key: &str) -> Option<&str> {
            self.attrs
                .iter()
                .find(|(k, _)| k == key)
                .map(|(_, v)| v.as_str())
        }
        fn named(&self, name: &str) -> impl Iterator<Item = &Node> {
            let name = name.to_string();
            self.children.iter().filter(move |c| c.name == name)
        }
        fn child(&self, name: &str) -> Result<&Node, String> {
            self.named(name)
                .next()
                .ok_or_else(|| format!("<{}> has no <{name}>", self.name))
        }
        fn walk<'a>(&'a self, out: &mut Vec<&'a Node>) {
            out.push(self);
            for c in &self.children {
                c.walk(out);
            }
        }
    }

    fn element(e: &BytesStart) -> Result<Node, Box<dyn Error>> {
        let mut attrs = Vec::new();
        for a in e.attributes() {
            let a = a?;
            let v = a.normalized_value(XmlVersion::Explicit1_0)?;
            attrs.push((a.key.as_ref().to_string(), v.into_owned()));
        }
        Ok(Node {
            name: e.name().as_ref().to_string(),
            attrs,
            ..Node::default()
        })
    }

    /// The root element of `xml`, parsed with quick-xml's reader (entities resolved).
    fn parse(xml: &str) -> Result<Node, Box<dyn Error>> {
        let mut r = Reader::from_str(xml);
        let mut stack = vec![Node::default()];
        loop {
            let top = stack.len() - 1;
            match r.read_event()? {
                Event::Start(e) => stack.push(element(&e)?),
                Event::Empty(e) => {
                    let n = element(&e)?;
                    stack[top].children.push(n);
                }
                Event::End(_) => {
                    let n = stack.pop().ok_or("unbalanced end tag")?;
                    stack
                        .last_mut()
                        .ok_or("end tag at the top")?
                        .children
                        .push(n);
                }
                Event::Text(t) => stack[top].text.push_str(&t.xml10_content()),
                Event::GeneralRef(g) => match g.resolve_char_ref()? {
                    Some(c) => stack[top].text.push(c),
                    None => {
                        let name = g.xml10_content();
                        let v = resolve_predefined_entity(&name)
                            .ok_or_else(|| format!("unknown entity &{name};"))?;
                        stack[top].text.push_str(v);
                    }
                },
                Event::Eof => break,
                _ => {}
            }
        }
        let mut doc = stack.pop().ok_or("no document")?;
        if stack.is_empty() && doc.children.len() == 1 {
            Ok(doc.children.remove(0))
        } else {
            Err("not one root element".into())
        }
    }

    #[test]
    fn every_connection_joins_declared_connectors() -> TestResult {
        let ssd = parse(&ssd_xml()?)?;
        let system = ssd.child("ssd:System")?;
        let elements = system.child("ssd:Elements")?;
        let kind_of = |component: &str, connector: &str| -> Option<String> {
            let c = elements
                .named("ssd:Component")
                .find(|c| c.attr("name") == Some(component))?;
            let k = c
                .child("ssd:Connectors")
                .ok()?
                .named("ssd:Connector")
                .find(|k| k.attr("name") == Some(connector))?;
            k.attr("kind").map(str::to_string)
        };
        let connections: Vec<_> = system
            .child("ssd:Connections")?
            .named("ssd:Connection")
            .collect();
        assert_eq!(connections.len(), 18);
        for c in &connections {
            let end = |e: &str, k: &str| Some((c.attr(e)?, c.attr(k)?));
            let (se, sc) = end("startElement", "startConnector").ok_or("start")?;
            let (ee, ec) = end("endElement", "endConnector").ok_or("end")?;
            assert_eq!(kind_of(se, sc).as_deref(), Some("output"), "{se}.{sc}");
            assert_eq!(kind_of(ee, ec).as_deref(), Some("input"), "{ee}.{ec}");
        }
        assert_eq!(signals().len(), connections.len());

        let ssv = parse(&ssv_xml()?)?;
        let ability = ssv
            .child("ssv:Parameters")?
            .named("ssv:Parameter")
            .find(|p| p.attr("name") == Some("pelvis.subject.ability"))
            .ok_or("no pelvis.subject.ability")?;
        assert_eq!(ability.child("ssv:Real")?.attr("value"), Some("0.0"));
        Ok(())
    }

    /// What OMSimulator needs of the root: no child but System, Units, Enumerations and
    /// DefaultExperiment, and on the root system, as its first annotation, a fixed-step master
    /// at the communication step T/400 = 1.44 s / 400.
    #[test]
    fn root_is_what_omsimulator_imports() -> TestResult {
        let root = parse(&ssd_xml()?)?;
        let names: Vec<&str> = root.children.iter().map(|c| c.name.as_str()).collect();
        assert_eq!(names, ["ssd:System", "ssd:Units", "ssd:DefaultExperiment"]);
        assert_eq!(
            root.attr("xmlns:oms"),
            Some(
                "https://raw.githubusercontent.com/OpenModelica/OMSimulator/master/schema/oms.xsd"
            )
        );
        let annotations: Vec<_> = root
            .child("ssd:System")?
            .child("ssd:Annotations")?
            .named("ssc:Annotation")
            .collect();
        let types: Vec<_> = annotations.iter().map(|a| a.attr("type")).collect();
        assert_eq!(
            types,
            [Some("org.openmodelica"), Some("org.pelvic-assist.coupling")]
        );
        let master = annotations[0]
            .child("oms:Annotations")?
            .child("oms:SimulationInformation")?
            .child("oms:FixedStepMaster")?;
        assert_eq!(master.attr("description"), Some("oms-ma"));
        let step: f64 = master.attr("stepSize").ok_or("no stepSize")?.parse()?;
        assert_eq!(step, 1.44 / 400.0);
        let rel_tol: f64 = master
            .attr("relativeTolerance")
            .ok_or("no tolerance")?
            .parse()?;
        assert!(rel_tol > 0.0 && rel_tol < 1e-2, "{rel_tol}");
        let coupling = annotations[1].child("pa:Coupling")?;
        assert_eq!(
            coupling.attr("communicationStepSize"),
            master.attr("stepSize")
        );
        Ok(())
    }

    /// Every free text goes in escaped: written with XML's special characters (and the
    /// whitespace an attribute value would lose), it reads back unchanged.
    #[test]
    fn attributes_and_text_are_escaped() -> TestResult {
        let nasty = "a<b & c>d \"q\" 'p' &amp; ]]> tab\there\nnew line\r a·τ_d";
        let xml = render(|w| {
            write_ssd(
                w,
                &SsdTexts {
                    generation_tool: nasty,
                    description: nasty,
                    stability_limit: nasty,
                    coupling_note: nasty,
                },
            )
        })?;
        let root = parse(&xml)?;
        assert_eq!(root.attr("generationTool"), Some(nasty));
        assert_eq!(root.child("ssd:System")?.attr("description"), Some(nasty));
        let mut all = Vec::new();
        root.walk(&mut all);
        let coupling: Vec<_> = all.iter().filter(|n| n.name == "pa:Coupling").collect();
        assert_eq!(coupling.len(), 1);
        assert_eq!(coupling[0].attr("stabilityLimit"), Some(nasty));
        assert_eq!(coupling[0].text, nasty);
        // Nothing but entities: the raw text holds none of the characters unescaped.
        assert!(!xml.contains("a<b") && !xml.contains("& c") && !xml.contains("\"q\""));
        Ok(())
    }
}
