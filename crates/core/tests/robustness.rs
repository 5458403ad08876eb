//! docs/MODEL.md §9.3: the robustness check of a design (perturbed starts, long run, stride time,
//! tolerances): what it reports for a damped stable gait and an undamped unstable one, the box
//! of its starts, and the same report whatever the thread count.

mod threads;

use pelvic_core::analysis::robustness::{self, RobustnessSpec};
use pelvic_core::case::Case;
use pelvic_core::model::Design;

fn design(name: &str, c: f64) -> Design {
    let path = format!(
        "{}/../../data/designs/{name}.design.json",
        env!("CARGO_MANIFEST_DIR")
    );
    let mut d = Design::load(&path).unwrap();
    for r in &mut d.rods {
        r.c_n_s_per_m = c;
    }
    d
}

#[test]
fn the_starts_are_the_12_axis_ones_and_50_inside_the_box() {
    let spec = RobustnessSpec::default();
    let p = robustness::perturbations(&spec);
    assert_eq!(p.len(), 62);
    let (a, r) = (2f64.to_radians(), 10f64.to_radians());
    for (k, d) in p.iter().enumerate() {
        let nonzero = d.iter().filter(|v| **v != 0.0).count();
        if k < 12 {
            assert_eq!(nonzero, 1);
        }
        for (i, v) in d.iter().enumerate() {
            assert!(v.abs() <= if i < 3 { a } else { r } * (1.0 + 1e-15));
        }
    }
    assert_eq!(p[0][0], a);
    assert_eq!(p[11][5], -r);
}

#[test]
fn a_damped_gait_holds_and_an_undamped_one_does_not_whatever_the_threads() {
    let spec = RobustnessSpec {
        tolerance_samples: 20,
        ..RobustnessSpec::default()
    };
    let case = Case::default();
    let damped = design("ability30_free", 30.0);
    let run = |threads: usize| {
        threads::on_threads(threads, || {
            robustness::check(&case, &damped, 0.3, &spec).unwrap()
        })
    };
    let (one, two) = (run(1), run(2));
    assert_eq!(one, two, "bit-identical across thread counts");
    let g = one.gait.as_ref().unwrap();
    assert!(g.spectral_radius < 0.8);
    assert_eq!(one.returned, 62);
    // A start that returned ends within the tolerance of x*; the gait holds 100 cycles.
    assert!(one.starts.iter().all(|s| s.cycles_completed == 20));
    assert_eq!(one.long_run_cycles_completed, 100);
    assert!(one
        .stride
        .iter()
        .all(|s| s.spectral_radius.is_some_and(|r| r < 1.0)));
    assert_eq!(one.tolerance_stable_share, Some(1.0));
    // Without dampers: ρ > 1, no start returns, the long run diverges.
    let undamped = robustness::check(&case, &design("ability30_free", 0.0), 0.3, &spec).unwrap();
    assert!(undamped.gait.as_ref().unwrap().spectral_radius > 1.0);
    assert_eq!(undamped.returned, 0);
    assert!(undamped.long_run_cycles_completed < 100);
    assert!(undamped.starts.iter().all(|s| !s.returned));
}
