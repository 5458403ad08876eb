//! docs/MODEL.md §9.2: the periodic gait (fixed point of the cycle map) and its Floquet multipliers,
//! checked against a closed-form monodromy, an independent Jacobian and its own invariants.

mod common;

use nalgebra::{Matrix2, Vector3};
use pelvic_core::analysis::periodic::{self, OrbitError};
use pelvic_core::model::device::{Design, Rod};
use pelvic_core::sim::{SimConfig, SimContext};
use std::sync::Arc;

fn design(name: &str) -> Design {
    let path = format!(
        "{}/../../data/designs/{name}.design.json",
        env!("CARGO_MANIFEST_DIR")
    );
    Design::load(&path).unwrap()
}

/// The one-cycle optimum at 30 % ability of the study snapshot, with `c` N·s/m on every rod.
fn damped(c: f64) -> Design {
    let mut d = design("ability30_free");
    for r in &mut d.rods {
        r.c_n_s_per_m = c;
    }
    d
}

#[test]
fn the_periodic_gait_is_a_fixed_point_and_det_dp_is_the_product_of_the_multipliers() {
    let ctx = SimContext::default_context();
    for (name, d, ability) in [
        ("ability30_free", design("ability30_free"), 0.3),
        ("ability30_free + 30 N·s/m", damped(30.0), 0.3),
        (
            "ability60_free_periodic",
            design("ability60_free_periodic"),
            0.6,
        ),
    ] {
        let g = periodic::find(&ctx, &d, ability).unwrap();
        // An independent check of the fixed point: one more cycle from x*.
        let map = periodic::CycleMap::new(&ctx, &d, ability).unwrap();
        let x = nalgebra::Vector6::from_row_slice(&g.state);
        let again = (map.apply(&x).unwrap() - x).norm();
        assert!(again <= 1e-9, "{name}: |P(x*) − x*| = {again:e}");
        let prod = g
            .multipliers
            .iter()
            .fold(nalgebra::Complex::new(1.0, 0.0), |p, m| {
                p * nalgebra::Complex::new(m[0], m[1])
            });
        assert!(
            (prod.re - g.det_dp).abs() <= 1e-9 * g.det_dp.abs().max(1.0) && prod.im.abs() < 1e-9,
            "{name}: Π λ = {prod} against det DP = {}",
            g.det_dp
        );
        assert!(g.spectral_radius >= g.det_dp.abs().powf(1.0 / 6.0) - 1e-12);
        eprintln!(
            "{name}: ρ = {:.4}, det DP = {:.4}, residual {:.1e}, {} cycle maps, |x* − x_d| = {:.3e}",
            g.spectral_radius, g.det_dp, g.residual, g.cycle_maps, g.offset_from_reference
        );
    }
}

#[test]
fn forward_and_central_difference_jacobians_agree_on_three_designs() {
    let ctx = SimContext::default_context();
    for (name, d, ability) in [
        ("ability30_free", design("ability30_free"), 0.3),
        ("ability30_free + 30 N·s/m", damped(30.0), 0.3),
        (
            "ability60_free_periodic",
            design("ability60_free_periodic"),
            0.6,
        ),
    ] {
        let g = periodic::find(&ctx, &d, ability).unwrap();
        let central = periodic::monodromy_central(&ctx, &d, ability, &g.state).unwrap();
        let scale = central.amax();
        let mut worst: f64 = 0.0;
        for i in 0..6 {
            for j in 0..6 {
                worst = worst.max((g.monodromy[i][j] - central[(i, j)]).abs());
            }
        }
        let (_, rho_c, det_c) = periodic::multipliers_of(&central);
        eprintln!(
            "{name}: max |DP_forward − DP_central| = {worst:.2e} of max |DP| {scale:.2e}; \
             ρ {:.6} / {rho_c:.6}, det {:.6} / {det_c:.6}",
            g.spectral_radius, g.det_dp
        );
        assert!(worst <= 1e-5 * scale.max(1.0), "{name}: {worst:e}");
        assert!((g.spectral_radius - rho_c).abs() <= 1e-5 * rho_c.max(1.0));
        assert!((g.det_dp - det_c).abs() <= 1e-5 * det_c.abs().max(1.0));
    }
}

/// A free pelvis (hips at G, G fixed, no gravity, massless legs, reference angles zero) with one
/// spring + damper whose rest length is the reference one: at x* = 0 the linearised motion is a
/// damped oscillator in ψ (ω² = k d²/I, 2γ = c d²/I) and free in θ and φ.
#[test]
fn the_monodromy_of_a_damped_linear_oscillator_is_its_closed_form() {
    let model = common::free_pelvis_model();
    let (k, c, d_s, m, d_m, a) = (120.0, 20.0, 0.6, 1.2, 0.8, 0.5);
    let mut design = Design::none();
    design.rods[0] = Rod {
        beta_rad: 0.0,
        x_o_m: d_s,
        y_o_m: -a,
        z_o_m: 0.0,
        k_n_per_m: k,
        delta_m: 0.0,
        m_kg: m,
        d_m_m: d_m,
        d_s_m: d_s,
        c_n_s_per_m: c,
    };
    let i_zz = model.subject.pelvis_inertia_kgm2[2] + m * d_m * d_m;
    let period = model.period();
    let cfg = SimConfig {
        max_step_s: 0.001,
        ..SimConfig::default()
    };
    let ctx = SimContext::new(model, cfg, false).unwrap();
    let g = periodic::find(&ctx, &design, 0.0).unwrap();
    assert!(
        Vector3::from_row_slice(&g.state[..3]).norm() < 1e-12,
        "x* = 0"
    );
    // Closed form: exp(A T), A = [[0, 1], [−ω², −2γ]] (ψ, ψ̇); [[1, T], [0, 1]] for θ and φ.
    let (w2, gamma) = (k * d_s * d_s / i_zz, c * d_s * d_s / (2.0 * i_zz));
    let wd = (w2 - gamma * gamma).sqrt();
    let (e, cs, sn) = (
        (-gamma * period).exp(),
        (wd * period).cos(),
        (wd * period).sin(),
    );
    let psi = Matrix2::new(
        e * (cs + gamma / wd * sn),
        e * sn / wd,
        -e * w2 / wd * sn,
        e * (cs - gamma / wd * sn),
    );
    let free = Matrix2::new(1.0, period, 0.0, 1.0);
    let mut expected = [[0.0; 6]; 6];
    for (j, block) in [(0, psi), (1, free), (2, free)] {
        for r in 0..2 {
            for s in 0..2 {
                expected[j + 3 * r][j + 3 * s] = block[(r, s)];
            }
        }
    }
    let worst = g
        .monodromy
        .iter()
        .flatten()
        .zip(expected.iter().flatten())
        .map(|(a, b)| (a - b).abs())
        .fold(0.0, f64::max);
    assert!(worst < 1e-5, "DP differs from exp(A T) by {worst:e}");
    // det exp(A T) = exp(tr A · T) = e^{−2γT}; the ψ pair is e^{(−γ ± iω_d)T}.
    assert!((g.det_dp - (-2.0 * gamma * period).exp()).abs() < 1e-6);
    let pair = nalgebra::Complex::new(-gamma * period, wd * period).exp();
    for sign in [1.0, -1.0] {
        assert!(
            g.multipliers
                .iter()
                .any(|l| (l[0] - pair.re).abs() < 1e-6 && (l[1] - sign * pair.im).abs() < 1e-6),
            "{:?} lacks {pair}",
            g.multipliers
        );
    }
}

#[test]
fn no_orbit_is_a_typed_error_with_the_smallest_residual() {
    // No device, no ability: the first cycle from the reference already diverges.
    let ctx = SimContext::default_context();
    let e = periodic::find(&ctx, &Design::none(), 0.0).unwrap_err();
    assert!(matches!(e, OrbitError::StartFails { .. }), "{e}");
    assert!(e.to_string().contains("no periodic gait"), "{e}");
    // Out of the admissible range: the design's own error.
    let mut bad = Design::table2();
    bad.rods[0].c_n_s_per_m = -1.0;
    let e = periodic::find(&ctx, &bad, 0.0).unwrap_err();
    assert!(e.to_string().contains("rod1.c"), "{e}");
    let _: Arc<SimContext> = ctx;
}
