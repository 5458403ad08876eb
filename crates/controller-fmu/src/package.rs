//! Packaging of this FMU: the `.fmu` archives of FMI 2.0 and FMI 3.0 (the glue's layout, no
//! resources) and their HTML documentation with the generated variable table.

use crate::variables::variables;
use crate::{HipController, MODEL_IDENTIFIER};
pub use fmi_glue::package::{fmi3_path, Version};
use fmi_glue::{doc, FmuModel};
use std::io;
use std::path::Path;

/// The cargo package whose cdylib is the FMU's shared library (this one).
pub const CDYLIB_PACKAGE: &str = "hip-controller-fmu";
/// The library target name of [`CDYLIB_PACKAGE`].
pub const CDYLIB_LIB_NAME: &str = "hip_controller_fmu";

/// The user documentation of `documentation/index.html` (the variable table is generated).
pub const DOC_MD: &str = "# HipController.fmu

A patient's stance-hip controller for `PelvicAssist.fmu`: the torque on the pelvis (N·m, N \
frame) is the patient's share `a·τ_d` of the healthy stance-hip torque plus PD feedback of the \
pelvis angles ψ, θ, φ (rad) on the z, y, x axes. Stateless: the outputs are the law applied to \
the current inputs (direct feedthrough), `fmi2DoStep` only advances the time. The SSP system \
`PelvicAssistHipControl.ssp` couples it to the pelvis FMU; see `docs/FMU.md` of pelvic-assist.

## Variables

<!-- BEGIN VARIABLES (generated: cargo run -p fmu_build -- --write-golden) -->
<!-- END VARIABLES -->
";

/// File name of the binary inside the FMU (`HipController.so` on Linux).
pub fn binary_name() -> String {
    fmi_glue::package::binary_name(MODEL_IDENTIFIER)
}

/// The file name of the shared library cargo builds for [`CDYLIB_PACKAGE`].
pub fn cdylib_name() -> String {
    fmi_glue::package::cdylib_file_name(CDYLIB_LIB_NAME)
}

/// The GUID (derived from the model description).
pub fn guid() -> &'static str {
    HipController::description().guid()
}

/// The complete `modelDescription.xml` text (FMI 2.0).
pub fn model_description_xml() -> String {
    HipController::description().xml().to_string()
}

/// The FMI 3.0 `instantiationToken`.
pub fn fmi3_token() -> &'static str {
    HipController::description().fmi3_token()
}

/// The complete FMI 3.0 `modelDescription.xml` text.
pub fn fmi3_model_description_xml() -> String {
    HipController::description().fmi3_xml().to_string()
}

/// `documentation/index.html`.
pub fn documentation_html() -> String {
    doc::documentation_html(DOC_MD, MODEL_IDENTIFIER, variables())
}

/// Write the FMU archive of `version` to `out_path` from the shared library at `so_path`
/// (this build's platform; the library exports both versions).
pub fn build_fmu(out_path: &Path, version: Version, so_path: &Path) -> io::Result<()> {
    let xml = match version {
        Version::Fmi2 => model_description_xml(),
        Version::Fmi3 => fmi3_model_description_xml(),
    };
    let html = documentation_html();
    fmi_glue::package::write_fmu(
        out_path,
        version,
        &[fmi_glue::package::Binary::native(so_path)],
        fmi_glue::package::Contents {
            model_identifier: MODEL_IDENTIFIER,
            model_description: &xml,
            documentation_html: &html,
            resources: vec![],
            documentation: vec![],
        },
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn description_and_documentation_name_every_variable() {
        let xml = model_description_xml();
        let html = documentation_html();
        for v in variables() {
            assert!(xml.contains(&format!("name=\"{}\"", v.name)), "{}", v.name);
            assert!(html.contains(&*doc::escape(&v.name)), "{}", v.name);
        }
        assert!(xml.contains(guid()));
        let xml3 = fmi3_model_description_xml();
        for v in variables() {
            assert!(xml3.contains(&format!("name=\"{}\"", v.name)), "{}", v.name);
        }
        assert!(xml3.contains(&format!("instantiationToken=\"{}\"", fmi3_token())));
    }
}
