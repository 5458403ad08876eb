//! `PelvicAssistHipControl.ssp`: an SSP 1.0 system of `PelvicAssist.fmu` and
//! `HipController.fmu` (SystemStructure.ssd, the parameter set
//! `resources/PelvicAssistHipControl.ssv`, both FMUs in `resources/`).
//!
//! Connections: the pelvis FMU's angles, rates, reference and τ_d (`hip.torque_needed_*`) go
//! to the controller's inputs of the same names; the controller's `hip.torque_*` go to the
//! pelvis FMU's `input.hip_torque_*`. The parameter set sets the pelvis FMU's
//! `subject.ability` to 0, so the patient's a·τ_d is counted once, in the controller.

use crate::variables::{ANGLES, AXES};
use crate::{DEFAULT_ABILITY, DEFAULT_KD, DEFAULT_KP};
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

const NS: &str = "xmlns:ssc=\"http://ssp-standard.org/SSP1/SystemStructureCommon\" \
                  xmlns:ssd=\"http://ssp-standard.org/SSP1/SystemStructureDescription\" \
                  xmlns:ssv=\"http://ssp-standard.org/SSP1/SystemStructureParameterValues\"";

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

fn connector(name: &str, kind: &str, unit: Option<&str>) -> String {
    let ty = match unit {
        Some(u) => format!("<ssc:Real unit=\"{u}\"/>"),
        None => "<ssc:Real/>".into(),
    };
    format!("          <ssd:Connector name=\"{name}\" kind=\"{kind}\">{ty}</ssd:Connector>\n")
}

/// `SystemStructure.ssd`.
pub fn ssd_xml() -> String {
    let sig = signals();
    let params = parameters();
    let component = |name: &str, source: &str, pelvis_side: bool| {
        let mut c = format!(
            "      <ssd:Component name=\"{name}\" type=\"application/x-fmu-sharedlibrary\" \
             source=\"resources/{source}.fmu\">\n        <ssd:Connectors>\n"
        );
        for (p, k, unit, to_controller) in &sig {
            let (n, kind) = match (pelvis_side, *to_controller) {
                (true, true) => (p, "output"),
                (true, false) => (p, "input"),
                (false, true) => (k, "input"),
                (false, false) => (k, "output"),
            };
            c.push_str(&connector(n, kind, Some(unit)));
        }
        for (comp, var, _, unit) in &params {
            if *comp == name {
                c.push_str(&connector(var, "parameter", *unit));
            }
        }
        c.push_str("        </ssd:Connectors>\n      </ssd:Component>\n");
        c
    };
    let mut connections = String::new();
    for (p, k, _, to_controller) in &sig {
        let (se, sc, ee, ec) = if *to_controller {
            (PELVIS, p, CONTROLLER, k)
        } else {
            (CONTROLLER, k, PELVIS, p)
        };
        connections.push_str(&format!(
            "      <ssd:Connection startElement=\"{se}\" startConnector=\"{sc}\" \
             endElement=\"{ee}\" endConnector=\"{ec}\"/>\n"
        ));
    }
    let units = [
        ("rad", "rad=\"1\""),
        ("rad/s", "s=\"-1\" rad=\"1\""),
        ("N.m", "kg=\"1\" m=\"2\" s=\"-2\""),
        ("N.m/rad", "kg=\"1\" m=\"2\" s=\"-2\" rad=\"-1\""),
        ("N.m.s/rad", "kg=\"1\" m=\"2\" s=\"-1\" rad=\"-1\""),
    ]
    .iter()
    .map(|(n, b)| format!("    <ssc:Unit name=\"{n}\"><ssc:BaseUnit {b}/></ssc:Unit>\n"))
    .collect::<String>();
    format!(
        "<?xml version=\"1.0\" encoding=\"UTF-8\"?>
<ssd:SystemStructureDescription {NS} version=\"1.0\" name=\"{SYSTEM_NAME}\" \
generationTool=\"pelvic-assist {version} (fmu_build)\" license=\"MIT\">
  <ssd:System name=\"{SYSTEM_NAME}\" description=\"The pelvis and the Table 2 device \
(PelvicAssist.fmu) with a patient's stance-hip controller (HipController.fmu): a·τ_d \
feedforward plus PD feedback of the pelvis angles\">
    <ssd:ParameterBindings>
      <ssd:ParameterBinding source=\"{SSV_PATH}\"/>
    </ssd:ParameterBindings>
    <ssd:Elements>
{pelvis}{controller}    </ssd:Elements>
    <ssd:Connections>
{connections}    </ssd:Connections>
  </ssd:System>
  <ssd:Units>
{units}  </ssd:Units>
  <ssd:DefaultExperiment startTime=\"0.0\" stopTime=\"{STOP_TIME_S:?}\"/>
  <ssd:Annotations>
    <ssc:Annotation type=\"org.pelvic-assist.coupling\">
      <pa:Coupling xmlns:pa=\"urn:pelvic-assist:ssp\" communicationStepSize=\"{step:?}\" \
stabilityLimit=\"between T/300 and T/200 (4.8 ms and 7.2 ms) with the default gains\">The \
patient's ability a is counted once: the controller produces a·τ_d (controller.subject.ability \
= {DEFAULT_ABILITY:?}) and the parameter set sets the pelvis FMU's own pelvis.subject.ability \
to 0, so the pelvis FMU adds no a·τ_d of its own and a·τ_d is not counted twice. τ_d and the \
reference come from the pelvis FMU (hip.torque_needed_*, reference.*). Use a communication step \
of at most T/300 (T = 1.44 s); see docs/FMU.md.</pa:Coupling>
    </ssc:Annotation>
  </ssd:Annotations>
</ssd:SystemStructureDescription>
",
        version = env!("CARGO_PKG_VERSION"),
        pelvis = component(PELVIS, "PelvicAssist", true),
        controller = component(CONTROLLER, "HipController", false),
        step = crate::model::DEFAULT_STEP_S,
    )
}

/// `resources/PelvicAssistHipControl.ssv`: the parameter set (names `<component>.<variable>`).
pub fn ssv_xml() -> String {
    let mut s = format!(
        "<?xml version=\"1.0\" encoding=\"UTF-8\"?>
<ssv:ParameterSet {NS} version=\"1.0\" name=\"{SYSTEM_NAME}\">
  <ssv:Parameters>
"
    );
    for (comp, var, value, unit) in parameters() {
        let unit = unit.map(|u| format!(" unit=\"{u}\"")).unwrap_or_default();
        s.push_str(&format!(
            "    <ssv:Parameter name=\"{comp}.{var}\"><ssv:Real value=\"{value:?}\"{unit}/></ssv:Parameter>\n"
        ));
    }
    s.push_str("  </ssv:Parameters>\n  <ssv:Units>\n");
    for (n, b) in [
        ("N.m/rad", "kg=\"1\" m=\"2\" s=\"-2\" rad=\"-1\""),
        ("N.m.s/rad", "kg=\"1\" m=\"2\" s=\"-1\" rad=\"-1\""),
    ] {
        s.push_str(&format!(
            "    <ssc:Unit name=\"{n}\"><ssc:BaseUnit {b}/></ssc:Unit>\n"
        ));
    }
    s.push_str("  </ssv:Units>\n</ssv:ParameterSet>\n");
    s
}

/// Write the `.ssp` archive to `out_path` with the FMUs at `pelvis_fmu` and `controller_fmu`
/// (deflated XML, stored FMUs, fixed timestamps; written to a temporary file and renamed).
pub fn write_ssp(out_path: &Path, pelvis_fmu: &Path, controller_fmu: &Path) -> io::Result<()> {
    use zip::write::SimpleFileOptions;
    let read = |p: &Path| {
        std::fs::read(p)
            .map_err(|e| io::Error::new(e.kind(), format!("cannot read {}: {e}", p.display())))
    };
    let entries = [
        (
            "SystemStructure.ssd".to_string(),
            ssd_xml().into_bytes(),
            true,
        ),
        (SSV_PATH.to_string(), ssv_xml().into_bytes(), true),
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
    let tmp = out_path.with_extension(format!("ssp.tmp{}", std::process::id()));
    let zerr = |e: zip::result::ZipError| io::Error::other(e.to_string());
    {
        let mut zip = zip::ZipWriter::new(io::BufWriter::new(std::fs::File::create(&tmp)?));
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
        zip.finish().map_err(zerr)?.flush()?;
    }
    std::fs::rename(&tmp, out_path)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_connection_joins_declared_connectors() {
        let ssd = ssd_xml();
        for (p, k, _, to_controller) in signals() {
            let (pk, kk) = if to_controller {
                ("output", "input")
            } else {
                ("input", "output")
            };
            assert!(ssd.contains(&format!("name=\"{p}\" kind=\"{pk}\"")), "{p}");
            assert!(ssd.contains(&format!("name=\"{k}\" kind=\"{kk}\"")), "{k}");
        }
        assert_eq!(ssd.matches("<ssd:Connection ").count(), 18);
        assert!(ssv_xml()
            .contains("<ssv:Parameter name=\"pelvis.subject.ability\"><ssv:Real value=\"0.0\"/>"));
    }
}
