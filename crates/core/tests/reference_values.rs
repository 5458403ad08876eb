//! docs/MODEL.md §8: values from an independent implementation of the same specification.

use nalgebra::Vector3;
use pelvic_core::model::kinematics::Side;
use pelvic_core::model::{Design, Model};
use pelvic_core::sim::{SimContext, Simulator};

/// (t, stance, q̈ on the reference state, τ_d), Table 2 design, ability 0.
const REFERENCE: [(f64, Side, [f64; 3], [f64; 3]); 3] = [
    (
        0.1,
        Side::Right,
        [1.398948756, 4.259492762, 10.81224308],
        [3.610188243, 69.98390677, -10.17725103],
    ),
    (
        0.5,
        Side::Right,
        [-1.454028176, -0.7387811908, 7.656130944],
        [-8.441175135, 64.2813385, 7.62237529],
    ),
    (
        0.9,
        Side::Left,
        [-1.162689168, 1.065582578, 7.678722081],
        [8.167172603, -56.27365446, 2.988090034],
    ),
];

#[test]
fn accelerations_and_healthy_torque_match_the_reference_implementation() {
    let model = Model::default_model();
    let dev = model.build_device(&Design::table2(), 0.0).unwrap();
    for (t, side, qdd_ref, tau_ref) in REFERENCE {
        assert_eq!(model.stance(t).side, side);
        let ts = model.time_sample(t, side);
        let qdd = model
            .forward(&dev, &ts, &ts.q_d, &ts.qd_d, &Vector3::zeros(), 0.0)
            .unwrap();
        for j in 0..3 {
            // The reference values are printed with 10 significant digits.
            assert!(
                (qdd[j] - qdd_ref[j]).abs() <= 5e-9 * qdd_ref[j].abs().max(1.0),
                "t={t} qdd[{j}] = {} vs {}",
                qdd[j],
                qdd_ref[j]
            );
            assert!(
                (ts.tau_d[j] - tau_ref[j]).abs() <= 5e-8 * tau_ref[j].abs().max(1.0),
                "t={t} tau_d[{j}] = {} vs {}",
                ts.tau_d[j],
                tau_ref[j]
            );
        }
    }
}

#[test]
fn table2_unstretched_lengths_and_ankle_height() {
    let model = Model::default_model();
    let dev = model.build_device(&Design::table2(), 0.0).unwrap();
    let l0: Vec<f64> = dev.rods.iter().map(|r| r.l0).collect();
    // Rods 2 and 4 are pulley springs (L0 < 0): about −0.265 m and −0.291 m.
    assert!((l0[1] + 0.265).abs() < 0.001, "{l0:?}");
    assert!((l0[3] + 0.291).abs() < 0.001, "{l0:?}");
    assert_eq!(l0.iter().filter(|&&l| l < 0.0).count(), 2);
    assert!(
        (model.ankle_height_m() - 0.890).abs() < 0.0005,
        "H_a = {}",
        model.ankle_height_m()
    );
}

#[test]
fn table2_one_cycle_errors_and_objective() {
    let ctx = SimContext::default_context();
    assert!(
        (ctx.j_cap / 2.80e14 - 1.0).abs() < 0.005,
        "J_cap = {:e}",
        ctx.j_cap
    );
    let mut sim = Simulator::new(ctx, &Design::table2(), 0.0, 0.0).unwrap();
    let r = sim.run_cycles(1, None);
    assert!(r.failure.is_none());
    let rms = r.total.rms_deg;
    for (got, want) in rms.iter().zip([7.35, 6.01, 14.57]) {
        assert!((got - want).abs() < 0.006, "RMS {rms:?}");
    }
    assert!(
        (r.objective / 9.44e10 - 1.0).abs() < 0.001,
        "f = {:e}",
        r.objective
    );
}
