//! The committed `modelDescription/modelDescription.xml` and the variable table of
//! `docs/FMU.md` are what the library generates (regenerate both with
//! `cargo run -p fmu_build -- --write-golden`).

use pelvic_fmu::package::{with_current_variables, FMU_MD};
use pelvic_fmu::{guid, model_description_xml};
use std::path::Path;

const REGENERATE: &str = "regenerate with `cargo run -p fmu_build -- --write-golden`";

#[test]
fn golden_model_description_is_current() {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("modelDescription/modelDescription.xml");
    let golden = std::fs::read_to_string(&path)
        .unwrap_or_else(|e| panic!("{}: {e}; {REGENERATE}", path.display()));
    let generated = model_description_xml();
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
    assert!(golden.contains(guid()));
}

#[test]
fn documented_variable_table_is_current() {
    let current = with_current_variables(FMU_MD).expect("docs/FMU.md has the variable markers");
    assert!(
        current == FMU_MD,
        "the variable table of docs/FMU.md is stale; {REGENERATE}"
    );
    let on_disk =
        std::fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join("docs/FMU.md")).unwrap();
    assert!(
        on_disk == FMU_MD,
        "docs/FMU.md changed since this test was built"
    );
}
