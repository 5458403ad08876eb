//! Helpers shared by pelvic-core's integration tests; crates/fmu/tests/fmu_strict.rs includes
//! this module too (`study_designs`), so its paths are found from the workspace root.
#![allow(dead_code)]

use pelvic_core::model::device::{Design, Rod, KEEP_OUT_RADIUS_M};

/// The project's one small generator.
pub use bipop_cmaes::rng::SplitMix64 as Rng;

/// A random design inside the bounds and outside the keep-out.
pub fn random_design(rng: &mut Rng, body_weight_n: f64) -> Design {
    let rods = (0..6)
        .map(|_| {
            let (mut x, mut y);
            loop {
                x = rng.uniform_in(-1.5, 1.5);
                y = rng.uniform_in(-1.5, 1.5);
                if x.hypot(y) >= KEEP_OUT_RADIUS_M {
                    break;
                }
            }
            Rod {
                beta_rad: rng.uniform_in(-std::f64::consts::PI, std::f64::consts::PI),
                x_o_m: x,
                y_o_m: y,
                z_o_m: rng.uniform_in(-0.8, 1.5),
                k_n_per_m: rng.uniform_in(0.0, 150.0),
                delta_m: rng.uniform_in(-0.35, 0.35),
                m_kg: rng.uniform_in(0.0, 1.5),
                d_m_m: rng.uniform_in(0.166, 1.0),
                d_s_m: rng.uniform_in(0.166, 1.0),
                c_n_s_per_m: rng.uniform_in(0.0, 200.0),
            }
        })
        .collect();
    Design {
        rods,
        f_g_n: rng.uniform_in(0.0, body_weight_n),
    }
}

/// The committed study optima (`docs/study/*.design.json`), each with the pelvic ability its
/// name gives (`ability60_free_stable` → 0.6), sorted by name: every case's paper, periodic,
/// stable and damped optimum (not the damped job's extra seeds, `*_seed<N>`, nor the jobs'
/// starts, `*.start`).
pub fn study_designs() -> Vec<(String, Design, f64)> {
    let dir = workspace_root().join("docs/study");
    let mut out: Vec<(String, Design, f64)> = std::fs::read_dir(&dir)
        .unwrap()
        .flatten()
        .filter_map(|e| {
            let name = e.file_name().to_string_lossy().into_owned();
            let stem = name.strip_suffix(".design.json")?.to_string();
            if stem.contains("_seed") || stem.ends_with(".start") {
                return None;
            }
            let pct: f64 = stem
                .strip_prefix("ability")?
                .split('_')
                .next()?
                .parse()
                .ok()?;
            let design = Design::load(e.path().to_str().unwrap()).unwrap();
            Some((stem, design, pct / 100.0))
        })
        .collect();
    out.sort_by(|a, b| a.0.cmp(&b.0));
    out
}

/// A free pelvis: hips at G, G fixed, no gravity, massless legs, reference angles zero (the
/// default subject and the embedded gait's timing at 8 harmonics).
pub fn free_pelvis_model() -> pelvic_core::model::dynamics::Model {
    use pelvic_core::model::dynamics::{Model, Options};
    use pelvic_core::model::fourier::FourierSeries;
    use pelvic_core::model::gait::GaitReference;
    let mut subject = pelvic_core::model::Subject::default_subject();
    subject.hip_right_m = [0.0, 0.0, 0.0];
    subject.thigh_mass_kg = 0.0;
    subject.shank_mass_kg = 0.0;
    subject.foot_mass_kg = 0.0;
    let mut gait = GaitReference::embedded(8, 1.44, 0.6).unwrap();
    let zero = || FourierSeries::constant(0.0);
    gait.com = [zero(), zero(), zero()];
    gait.angles = [zero(), zero(), zero()];
    let options = Options {
        gravity_m_s2: 0.0,
        ..Options::default()
    };
    Model::new(subject, gait, options).unwrap()
}

/// The workspace root: the first folder up from the manifest of the crate whose test includes
/// this module that holds the lock file.
fn workspace_root() -> &'static std::path::Path {
    std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .ancestors()
        .find(|d| d.join("Cargo.lock").is_file())
        .expect("the workspace root above the manifest")
}
