//! Packaging of this FMU: the `.fmu` archives of FMI 2.0 and FMI 3.0 (the glue's layout plus
//! `resources/design_table2.json`), its HTML documentation from `docs/FMU.md`, and the
//! generated variable table of `docs/FMU.md`.

use crate::variables::variables;
use crate::{fmi3_model_description_xml, model_description_xml, MODEL_IDENTIFIER};
use fmi_glue::doc;
pub use fmi_glue::doc::{BEGIN_VARIABLES, END_VARIABLES};
pub use fmi_glue::package::{
    fmi3_path, platform, platform_names, platforms_in, Binary, Platform, Version, PLATFORMS,
};
use pelvic_core::model::Design;
use std::io;
use std::path::Path;

/// The user documentation (`docs/FMU.md`), the source of `documentation/index.html`.
pub const FMU_MD: &str = include_str!("../../../docs/FMU.md");

/// The project's licence (`LICENSE`), `documentation/licenses/LICENSE-pelvic-assist.txt`.
pub const PROJECT_LICENSE: &str = include_str!("../../../LICENSE");
/// The FMU's licence entry point (`docs/fmu-licenses.txt`: the project's licence, the data
/// licences, the crates), `documentation/licenses/license.txt`.
pub const LICENSES_TXT: &str = include_str!("../../../docs/fmu-licenses.txt");

/// The cargo package whose cdylib is the FMU's shared library (this one).
pub const CDYLIB_PACKAGE: &str = "pelvic-fmu";
/// The library target name of [`CDYLIB_PACKAGE`].
pub const CDYLIB_LIB_NAME: &str = "pelvic_fmu";

/// File name of the binary inside the FMU (`PelvicAssist.so` on Linux).
pub fn binary_name() -> String {
    fmi_glue::package::binary_name(MODEL_IDENTIFIER)
}

/// The file name of the shared library cargo builds for [`CDYLIB_PACKAGE`]
/// (`libpelvic_fmu.so` on Linux), in `<target>/<profile>/`.
pub fn cdylib_name() -> String {
    fmi_glue::package::cdylib_file_name(CDYLIB_LIB_NAME)
}

/// The variable table as Markdown (the generated section of `docs/FMU.md`).
pub fn variables_markdown() -> String {
    doc::variables_markdown(variables())
}

/// `text` (the contents of `docs/FMU.md`) with its generated variable section replaced by
/// the current table. `None` when the markers are missing.
pub fn with_current_variables(text: &str) -> Option<String> {
    doc::with_current_variables(text, variables())
}

/// `documentation/index.html`: `docs/FMU.md` rendered to HTML, with the variable table
/// generated from the variable table.
pub fn documentation_html() -> String {
    doc::documentation_html(FMU_MD, MODEL_IDENTIFIER, variables())
}

/// Write the FMI 2.0 FMU archive to `out_path` from the shared library at `so_path`, for
/// this build's platform only; see [`build_fmu_for`].
pub fn build_fmu(out_path: &Path, so_path: &Path) -> io::Result<()> {
    build_fmu_for(out_path, Version::Fmi2, &[Binary::native(so_path)])
}

/// Write the FMU archive of `version` to `out_path` with one shared library per platform
/// (its folder in `version`): `modelDescription.xml` of that version,
/// `binaries/<platform>/PelvicAssist.<ext>` for each of `binaries`,
/// `documentation/index.html`, `documentation/licenses/` (the entry point `license.txt` and
/// the project's licence) and `resources/design_table2.json`, deflate-compressed, forward
/// slashes, fixed timestamps (the archive is reproducible). Written to a temporary file
/// first and renamed. The same libraries serve both versions (they export both).
pub fn build_fmu_for(out_path: &Path, version: Version, binaries: &[Binary]) -> io::Result<()> {
    let xml = match version {
        Version::Fmi2 => model_description_xml(),
        Version::Fmi3 => fmi3_model_description_xml(),
    };
    let html = documentation_html();
    fmi_glue::package::write_fmu(
        out_path,
        version,
        binaries,
        fmi_glue::package::Contents {
            model_identifier: MODEL_IDENTIFIER,
            model_description: &xml,
            documentation_html: &html,
            resources: vec![(
                "design_table2.json".into(),
                Design::table2()
                    .with_rod_count(crate::variables::n_rods())
                    .to_json()
                    .into_bytes(),
            )],
            documentation: vec![
                (
                    "licenses/license.txt".into(),
                    LICENSES_TXT.as_bytes().to_vec(),
                ),
                (
                    "licenses/LICENSE-pelvic-assist.txt".into(),
                    PROJECT_LICENSE.as_bytes().to_vec(),
                ),
            ],
        },
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use fmi_glue::doc::escape;

    #[test]
    fn documentation_has_every_variable() {
        let html = documentation_html();
        for v in variables() {
            assert!(html.contains(&*escape(&v.name)), "{}", v.name);
        }
        assert!(html.contains("<pre><code>"));
        assert!(html.contains("<strong><code>device.preset</code></strong>"));
        assert!(!html.contains("**"));
    }
}
