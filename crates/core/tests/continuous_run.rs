//! docs/MODEL.md §4–5, the two rules about the continuous run: the 1 mm spring rule is decided on
//! the solution between accepted steps (never on a stage's predictor state), and the divergence
//! time is located inside the step. A pelvis spinning about Z (no gravity, G fixed, hips at G,
//! massless legs) has a closed-form motion that RK4 reproduces exactly (ψ linear or quadratic
//! in t), so the times are known.

mod common;

use common::free_pelvis_model;
use nalgebra::Vector3;
use pelvic_core::model::device::{Design, Rod};
use pelvic_core::model::ModelError;
use pelvic_core::sim::{SimConfig, SimContext, Simulator, Status};
use std::sync::Arc;

/// Rod 1 of an otherwise empty device: attachment on the rod at d_s = `d_m` along x of P,
/// a negligible spring (1e-6 N/m) anchored at radius `radius_m` and azimuth `azimuth_rad`.
fn one_anchor(d_m: f64, radius_m: f64, azimuth_rad: f64) -> Design {
    let mut design = Design::none();
    design.rods[0] = Rod {
        beta_rad: 0.0,
        x_o_m: radius_m * azimuth_rad.cos(),
        y_o_m: radius_m * azimuth_rad.sin(),
        z_o_m: 0.0,
        k_n_per_m: 1e-6,
        delta_m: 0.0,
        m_kg: 0.0,
        d_m_m: 0.5,
        d_s_m: d_m,
        c_n_s_per_m: 0.0,
    };
    design
}

fn spinning(design: &Design, step_s: f64, rate_rad_s: f64) -> Simulator {
    let cfg = SimConfig {
        max_step_s: step_s,
        ..SimConfig::default()
    };
    let ctx = SimContext::new(free_pelvis_model(), cfg, false).unwrap();
    let mut sim = Simulator::new(Arc::clone(&ctx), design, 0.0, 0.0).unwrap();
    sim.set_state(Vector3::zeros(), Vector3::new(rate_rad_s, 0.0, 0.0));
    sim
}

#[test]
fn a_spring_dipping_below_1_mm_between_steps_collapses_at_the_located_time() {
    // ψ = ω t; the attachment (radius d) passes the anchor (radius d + ε) at t* = 0.1025 s,
    // a quarter into the step [0.10, 0.11] s: at the step ends and at every stage the distance
    // is ≥ 2.5 mm, the true minimum ε = 0.5 mm.
    let (d, eps, omega, t_star) = (0.5, 5e-4, 2.0, 0.1025);
    let design = one_anchor(d, d + eps, omega * t_star);
    let mut sim = spinning(&design, 0.01, omega);
    let e = sim.advance_to(0.2).unwrap_err();
    // Distance² = ε² + 2d(d + ε)(1 − cos Δ) at angular separation Δ: 1 mm at Δ_c.
    let min = 1e-3;
    let delta_c = (1.0 - (min * min - eps * eps) / (2.0 * d * (d + eps))).acos();
    let t_c = t_star - delta_c / omega;
    match e {
        ModelError::SpringCollapsed { rod, time_s, .. } => {
            assert_eq!(rod, 1);
            assert!(
                (time_s - t_c).abs() <= 1e-6,
                "collapse at {time_s} s, closed form {t_c} s"
            );
        }
        other => panic!("expected a collapse, got {other}"),
    }
    assert!(
        matches!(sim.status(), Status::Collapsed { time_s, .. } if (time_s - t_c).abs() <= 1e-6)
    );
}

#[test]
fn a_stage_state_below_1_mm_is_no_collapse() {
    // Decelerating spin: ψ̈ = −α, ψ̇(0) = α·0.11, so the pelvis turns back at t = 0.11 s, the
    // middle of the step [0.10, 0.12] s. RK4's second stage predicts ψ there α h²/8 = 3 mrad
    // past the true turning angle; an anchor 0.3 mm off that predicted point is 1.5 mm from
    // the true path's closest point: no collapse, though the stage state is at 0.3 mm.
    let (d, eps, alpha, h, t_turn): (f64, f64, f64, f64, f64) = (0.5, 3e-4, 60.0, 0.02, 0.11);
    let model = free_pelvis_model();
    let i_zz = model.subject.pelvis_inertia_kgm2[2];
    let omega0 = alpha * t_turn;
    let psi_true = omega0 * t_turn - 0.5 * alpha * t_turn * t_turn;
    let (ta, w_a) = (0.10, omega0 - alpha * 0.10);
    let psi_a = omega0 * ta - 0.5 * alpha * ta * ta;
    let psi_stage = psi_a + 0.5 * h * w_a;
    assert!((psi_stage - psi_true - alpha * h * h / 8.0).abs() < 1e-12);
    let design = one_anchor(d, d + eps, psi_stage);
    let mut sim = spinning(&design, h, omega0);
    sim.set_inputs(Vector3::new(0.0, 0.0, -alpha * i_zz), 0.0)
        .unwrap();
    let mut shortest = f64::INFINITY;
    sim.advance_with(0.2, &mut |s| {
        shortest = shortest.min(s.outputs().springs[0].length_m);
    })
    .unwrap();
    let psi_end = omega0 * 0.2 - 0.5 * alpha * 0.04;
    // (to 1e-6 rad: the 1e-6 N/m spring pulls a little)
    assert!(
        (sim.q().x - psi_end).abs() < 1e-6,
        "{} vs {psi_end}",
        sim.q().x
    );
    assert!(shortest > 1e-3, "{shortest}");
}

#[test]
fn the_divergence_time_is_located_inside_the_step() {
    // ψ = ω t reaches the 60° limit at t = (π/3)/ω = 0.5236 s, inside the step [0.52, 0.53] s.
    let omega = 2.0;
    let mut sim = spinning(&Design::none(), 0.01, omega);
    let s = sim.run_cycles(1, None);
    let t_exact = std::f64::consts::FRAC_PI_3 / omega;
    let Some(Status::Diverged { time_s, .. }) = s.failure else {
        panic!("expected a divergence: {:?}", s.failure)
    };
    assert!(
        (time_s - t_exact).abs() <= 1e-6,
        "diverged at {time_s} s, closed form {t_exact} s"
    );
    // The diverged cost moves with the located time, not with the step.
    let j_cap = sim.context().j_cap;
    let expected = j_cap * (2.0 - t_exact / 1.44);
    assert!((s.objective - expected).abs() <= 1e-6 * j_cap);
}
