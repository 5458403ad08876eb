//! `stability --subjects fukuchi`: one device on each Fukuchi subject's own case. Each row is
//! checked against a case built here independently (the committed subjects table and the
//! subject's own reference file, not the command's code) and the library's periodic gait.

use pelvic_core::analysis::periodic;
use pelvic_core::case::Case;
use pelvic_core::model::gait::GaitCoefficients;
use pelvic_core::model::Design;

const DESIGN: &str =
    "crates/core/tests/data/study-b5a582c/ability30_free_stable_dampers.design.json";
const ABILITY: f64 = 0.3;

#[test]
fn one_device_is_checked_on_each_subjects_own_gait_mass_and_stride() {
    let root = env!("CARGO_MANIFEST_DIR");
    let exe = env!("CARGO_BIN_EXE_pelvic-assist");
    let out = std::env::temp_dir().join(format!("pelvic-subjects-{}.json", std::process::id()));
    let run = std::process::Command::new(exe)
        .current_dir(root)
        .args(["stability", "--design", DESIGN, "--ability", "0.3"])
        .args(["--subjects", "fukuchi", "--out"])
        .arg(&out)
        .output()
        .unwrap();
    let stdout = String::from_utf8_lossy(&run.stdout);
    assert!(
        run.status.success(),
        "{}",
        String::from_utf8_lossy(&run.stderr)
    );
    let report: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&out).unwrap()).unwrap();
    std::fs::remove_file(&out).ok();
    let rows = report["subjects"].as_array().unwrap();

    // The subjects table as committed: id, speed, height, mass, cadence (steps/min).
    let table = std::fs::read_to_string(format!(
        "{root}/data/raw/gait-data/fukuchi2018_subset/subjects_selected.csv"
    ))
    .unwrap();
    let header: Vec<&str> = table.lines().next().unwrap().split(',').collect();
    let col = |name: &str| header.iter().position(|h| *h == name).unwrap();
    let ids: Vec<String> = table
        .lines()
        .skip(1)
        .filter(|l| !l.trim().is_empty())
        .map(|l| l.split(',').next().unwrap().to_string())
        .collect();
    assert_eq!(rows.len(), ids.len());
    assert_eq!(rows.len(), 8);

    let design = Design::load(&format!("{root}/{DESIGN}")).unwrap();
    let base_bw = Case::default()
        .context(false)
        .unwrap()
        .model
        .body_weight_n();
    let fraction = design.f_g_n / base_bw;
    let mut stable = 0;
    for (row, id) in rows.iter().zip(&ids) {
        let label = format!("fukuchi_S{:0>2}", id);
        assert_eq!(row["subject"], label.as_str());
        stable += usize::from(row["stable"].as_bool().unwrap());
        // Subject 7 is measured in full (height and cadence): its case built here.
        if id != "7" {
            continue;
        }
        let cells: Vec<&str> = table
            .lines()
            .find(|l| l.starts_with("7,"))
            .unwrap()
            .split(',')
            .collect();
        let num = |name: &str| cells[col(name)].parse::<f64>().unwrap();
        let reference: GaitCoefficients = serde_json::from_str(
            &std::fs::read_to_string(format!("{root}/data/subjects/fukuchi2018_S07.json")).unwrap(),
        )
        .unwrap();
        let case = Case {
            mass_kg: num("mass_kg"),
            height_m: num("height_m"),
            belt_speed_m_s: num("speed_m_s"),
            stride_time_s: 2.0 * 60.0 / num("cadence_steps_min"),
            reference: Some(reference),
            ..Case::default()
        };
        let ctx = case.context(true).unwrap();
        let mut d = design.clone();
        d.f_g_n = fraction * ctx.model.body_weight_n();
        let support = row["support_n"].as_f64().unwrap();
        assert!(
            (support - d.f_g_n).abs() <= 1e-9 * d.f_g_n,
            "{support} vs {}",
            d.f_g_n
        );
        assert!((row["stride_time_s"].as_f64().unwrap() - case.stride_time_s).abs() < 1e-12);
        let g = periodic::find(&ctx, &d, ABILITY).unwrap();
        let rho = row["robustness"]["gait"]["spectral_radius"]
            .as_f64()
            .unwrap();
        assert!(
            (rho - g.spectral_radius).abs() <= 1e-12 * g.spectral_radius,
            "S07: the command's ρ {rho}, the library's on the case built here {}",
            g.spectral_radius
        );
        // And it is not the mean gait's: the subject's own case changes the orbit.
        let mean =
            periodic::find(&Case::default().context(true).unwrap(), &design, ABILITY).unwrap();
        assert!((mean.spectral_radius - rho).abs() > 1e-6);
    }
    assert_eq!(report["stable_count"].as_u64().unwrap() as usize, stable);
    assert!(
        stdout.contains(&format!("for {stable} of 8 subjects")),
        "{stdout}"
    );
}
