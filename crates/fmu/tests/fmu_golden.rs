//! The committed `modelDescription/modelDescription.xml` (FMI 2.0),
//! `modelDescription/fmi3/modelDescription.xml` (FMI 3.0) and the variable table of
//! `docs/FMU.md` are what the library generates (regenerate them with
//! `cargo run -p fmu_build -- --write-golden`).

use pelvic_fmu::package::{with_current_variables, FMU_MD};
use pelvic_fmu::{fmi3_model_description_xml, fmi3_token, guid, model_description_xml};
use std::path::Path;

const REGENERATE: &str = "regenerate with `cargo run -p fmu_build -- --write-golden`";

/// The workspace root (this crate is `<root>/crates/fmu`).
fn root() -> &'static Path {
    Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/../.."))
}

/// The golden file at `rel` (from the workspace root) equals `generated`; the panic names
/// the first line that differs.
fn check_golden(rel: &str, generated: &str) -> String {
    let path = root().join(rel);
    let golden = std::fs::read_to_string(&path)
        .unwrap_or_else(|e| panic!("{}: {e}; {REGENERATE}", path.display()));
    if golden != generated {
        let line = golden
            .lines()
            .zip(generated.lines())
            .position(|(a, b)| a != b)
            .map_or(golden.lines().count().min(generated.lines().count()), |i| i);
        panic!(
            "{} differs from the generated model description (first at line {}: {:?} vs {:?}); {REGENERATE}",
            path.display(),
            line + 1,
            golden.lines().nth(line),
            generated.lines().nth(line),
        );
    }
    golden
}

#[test]
fn golden_model_description_is_current() {
    let golden = check_golden(
        "modelDescription/modelDescription.xml",
        &model_description_xml(),
    );
    assert!(golden.contains(guid()));
}

#[test]
fn golden_fmi3_model_description_is_current() {
    let golden = check_golden(
        "modelDescription/fmi3/modelDescription.xml",
        &fmi3_model_description_xml(),
    );
    assert!(golden.contains("fmiVersion=\"3.0\""));
    assert!(golden.contains(&format!("instantiationToken=\"{}\"", fmi3_token())));
    assert_ne!(
        fmi3_token(),
        guid(),
        "each version's token is its own text's"
    );
}

#[test]
fn documented_variable_table_is_current() {
    let current = with_current_variables(FMU_MD).expect("docs/FMU.md has the variable markers");
    assert!(
        current == FMU_MD,
        "the variable table of docs/FMU.md is stale; {REGENERATE}"
    );
    let on_disk = std::fs::read_to_string(root().join("docs/FMU.md")).unwrap();
    assert!(
        on_disk == FMU_MD,
        "docs/FMU.md changed since this test was built"
    );
}
