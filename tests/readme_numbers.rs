//! The README's generated blocks are what the committed study snapshot (`docs/study/study.json`)
//! gives: a number in them cannot go stale against the snapshot it quotes. After a new snapshot,
//! `pelvic-assist report --study docs/study --readme README.md` rewrites them.

use pelvic_assist::report::readme_blocks::{block_body, BLOCK_NAMES};
use std::path::Path;

fn root() -> &'static Path {
    Path::new(env!("CARGO_MANIFEST_DIR"))
}

#[test]
fn the_readme_quotes_the_study_snapshot() {
    let readme = std::fs::read_to_string(root().join("README.md")).unwrap();
    let blocks = pelvic_assist::study::readme_blocks(&root().join("docs/study")).unwrap();
    assert_eq!(
        blocks.iter().map(|b| b.0).collect::<Vec<_>>(),
        BLOCK_NAMES.to_vec()
    );
    for (name, body) in &blocks {
        let quoted = block_body(&readme, name).unwrap_or_else(|e| panic!("README.md: {e}"));
        assert_eq!(
            quoted,
            body.trim_end(),
            "README.md's block `{name}` is not what docs/study gives: run \
             `pelvic-assist report --study docs/study --readme README.md`"
        );
    }
}

#[test]
fn the_snapshot_reports_every_case_of_the_paper() {
    // An invariant of the snapshot the README quotes: the five paper cases, each with its
    // periodic optimum and its damped stable optima at three seeds (the README's command).
    let text = std::fs::read_to_string(root().join("docs/study/study.json")).unwrap();
    let v: serde_json::Value = serde_json::from_str(&text).unwrap();
    assert_eq!(v["cases"].as_array().unwrap().len(), 5);
    assert_eq!(v["periodic_cases"].as_array().unwrap().len(), 5);
    let damped = v["lasting"]
        .as_array()
        .unwrap()
        .iter()
        .filter(|r| r["variant"] == "stable + dampers")
        .count();
    assert_eq!(damped, 15, "five cases × three seeds");
    // Every design the report names is in the folder.
    for set in ["cases", "periodic_cases", "stable_cases"] {
        for pair in v[set].as_array().unwrap() {
            let name = pair[1]["job"]["name"].as_str().unwrap();
            for ext in [".design.json", ".result.json", ".fmu_start_values.json"] {
                let f = root().join("docs/study").join(format!("{name}{ext}"));
                assert!(f.is_file(), "{} missing", f.display());
            }
        }
    }
}
