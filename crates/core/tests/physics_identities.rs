//! docs/MODEL.md §7: identities that must hold, checked against closed forms and invariants.

mod common;
use common::{random_design, Rng};
use nalgebra::{Matrix3, Vector3};
use pelvic_core::model::device::{Design, Rod};
use pelvic_core::model::dynamics::{Model, Options};
use pelvic_core::model::fourier::FourierSeries;
use pelvic_core::model::gait::GaitReference;
use pelvic_core::model::kinematics::{PelvisKinematics, Side};
use pelvic_core::model::Subject;
use pelvic_core::sim::{Outputs, SimConfig, SimContext, Simulator};
use std::sync::Arc;

#[test]
fn forward_of_inverse_is_identity() {
    let model = Model::default_model();
    let mut rng = Rng::new(7);
    let mut worst: f64 = 0.0;
    for case in 0..400 {
        let design = random_design(&mut rng, model.body_weight_n());
        let dev = model
            .build_device(&design, rng.uniform_in(0.0, 1.44))
            .unwrap();
        let t = rng.uniform_in(0.0, 3.0);
        let side = if case % 2 == 0 {
            Side::Right
        } else {
            Side::Left
        };
        let ts = model.time_sample(t, side);
        let q = Vector3::new(
            rng.uniform_in(-0.5, 0.5),
            rng.uniform_in(-0.5, 0.5),
            rng.uniform_in(-0.5, 0.5),
        );
        let qd = Vector3::new(
            rng.uniform_in(-2.0, 2.0),
            rng.uniform_in(-2.0, 2.0),
            rng.uniform_in(-2.0, 2.0),
        );
        let qdd = Vector3::new(
            rng.uniform_in(-20.0, 20.0),
            rng.uniform_in(-20.0, 20.0),
            rng.uniform_in(-20.0, 20.0),
        );
        let f_extra = rng.uniform_in(-50.0, 50.0);
        let tau = match model.inverse(&dev, &ts, &q, &qd, &qdd, f_extra) {
            Ok(t) => t,
            Err(_) => continue, // a random spring may be collapsed at a random pose
        };
        let back = model.forward(&dev, &ts, &q, &qd, &tau, f_extra).unwrap();
        let rel = (back - qdd).norm() / qdd.norm();
        worst = worst.max(rel);
    }
    assert!(worst <= 1e-9, "worst relative error {worst:e}");
}

/// A model with both hips at G, G fixed and the swing leg frozen (adduction 0), so that
/// τ_h = 0 does no work and energy must be conserved.
fn conservative_model(com_moves: bool) -> Model {
    hips_at_g_model(!com_moves, 9.81, |_, gait| {
        gait.leg = [constant(0.3), constant(0.0), constant(0.5)];
    })
}

fn constant(v: f64) -> FourierSeries {
    FourierSeries::constant(v)
}

/// The default model with both hips moved to G, the COM held at the origin when `fixed_com`,
/// gravity `g_m_s2`, and whatever else `edit` changes.
fn hips_at_g_model(
    fixed_com: bool,
    g_m_s2: f64,
    edit: impl FnOnce(&mut Subject, &mut GaitReference),
) -> Model {
    let mut subject = Subject::default_subject();
    subject.hip_right_m = [0.0, 0.0, 0.0];
    let mut gait = GaitReference::embedded(8, 1.44, 0.6).unwrap();
    if fixed_com {
        gait.com = [constant(0.0), constant(0.0), constant(0.0)];
    }
    edit(&mut subject, &mut gait);
    let options = Options {
        gravity_m_s2: g_m_s2,
        ..Options::default()
    };
    Model::new(subject, gait, options).unwrap()
}

/// Mechanical energy in the frame translating with G (J): kinetic + gravity + springs.
fn energy(sim: &Simulator) -> f64 {
    let model = sim.model();
    let t = sim.time();
    let stance = model.stance(t).side;
    let ts = model.time_sample(t, stance);
    let mut tot = sim.device().fixed;
    tot += &ts.swing;
    let kin = PelvisKinematics::new(&sim.q(), &sim.qd());
    let w = kin.omega_p;
    let i_g = tot.inertia + Matrix3::identity() * tot.q.trace() - tot.q;
    let kinetic = 0.5 * w.dot(&(i_g * w));
    let gravity = model.options.gravity_m_s2 * (kin.r * tot.c).z;
    let o: Outputs = sim.outputs();
    let springs: f64 = o
        .springs
        .iter()
        .zip(&sim.device().rods)
        .map(|(s, r)| 0.5 * r.k * (s.length_m - r.l0).powi(2))
        .sum();
    kinetic + gravity + springs
}

fn energy_drift(model: &Model, step: f64, design: &Design) -> (f64, f64) {
    let cfg = SimConfig {
        max_step_s: step,
        ..SimConfig::default()
    };
    let ctx = SimContext::new(model.clone(), cfg, false).unwrap();
    let mut sim = Simulator::new(ctx, design, 0.0, 0.0).unwrap();
    sim.set_state(Vector3::new(0.1, -0.05, 0.08), Vector3::new(0.5, -0.3, 0.4));
    let e0 = energy(&sim);
    let mut worst: f64 = 0.0;
    for k in 1..=20 {
        sim.advance_to(k as f64 * 0.072).unwrap();
        worst = worst.max((energy(&sim) - e0).abs());
    }
    (worst, e0)
}

fn gentle_design() -> Design {
    let mut d = Design::table2();
    d.f_g_n = 300.0;
    d
}

#[test]
fn energy_is_conserved_with_fixed_hips_and_frozen_leg() {
    let model = conservative_model(false);
    let (d1, e0) = energy_drift(&model, 0.004, &gentle_design());
    let (d2, _) = energy_drift(&model, 0.002, &gentle_design());
    // RK4: the energy error falls like h^4 (16× per halving; allow 10×) and is tiny.
    assert!(d1 < 1e-6 * e0.abs().max(1.0), "drift {d1:e} J of {e0} J");
    assert!(d2 < d1 / 10.0, "drift does not converge: {d1:e} → {d2:e}");
}

/// Damped run of `design` with RK4 steps of `step` s over 1.44 s: (the largest
/// |E(t) − E(0) + ∫₀ᵗ Σ c_i L̇_i² dt| (J), the energy dissipated by then (J)). The dissipated
/// power is integrated by composite Simpson on the step grid (fourth order, like RK4).
fn damped_energy_balance(model: &Model, step: f64, design: &Design) -> (f64, f64) {
    let cfg = SimConfig {
        max_step_s: step,
        ..SimConfig::default()
    };
    let ctx = SimContext::new(model.clone(), cfg, false).unwrap();
    let mut sim = Simulator::new(ctx, design, 0.0, 0.0).unwrap();
    sim.set_state(Vector3::new(0.1, -0.05, 0.08), Vector3::new(0.5, -0.3, 0.4));
    let power = |sim: &Simulator| -> f64 {
        let o = sim.outputs();
        o.springs
            .iter()
            .zip(&sim.device().rods)
            .map(|(s, r)| r.c * s.length_rate_m_s * s.length_rate_m_s)
            .sum()
    };
    let e0 = energy(&sim);
    let n = (1.44 / step).round() as usize;
    let (mut dissipated, mut worst) = (0.0, 0.0_f64);
    let mut p0 = power(&sim);
    for k in (0..n).step_by(2) {
        sim.advance_to((k + 1) as f64 * step).unwrap();
        let p1 = power(&sim);
        sim.advance_to((k + 2) as f64 * step).unwrap();
        let p2 = power(&sim);
        dissipated += 2.0 * step / 6.0 * (p0 + 4.0 * p1 + p2);
        p0 = p2;
        worst = worst.max((energy(&sim) - e0 + dissipated).abs());
    }
    (worst, dissipated)
}

#[test]
fn dampers_dissipate_exactly_the_energy_lost() {
    // docs/MODEL.md §9.1: hips at G, G fixed, frozen leg, τ_h = 0: dE/dt = −Σ c_i L̇_i².
    let model = conservative_model(false);
    let mut design = gentle_design();
    for (i, r) in design.rods.iter_mut().enumerate() {
        r.c_n_s_per_m = 10.0 + 8.0 * i as f64;
    }
    let (r1, lost) = damped_energy_balance(&model, 0.004, &design);
    let (r2, _) = damped_energy_balance(&model, 0.002, &design);
    assert!(lost > 1e-2, "the dampers dissipated only {lost:e} J");
    assert!(
        r1 < 1e-6 * lost,
        "balance off by {r1:e} J of {lost} J dissipated"
    );
    assert!(r2 < r1 / 10.0, "balance does not converge: {r1:e} → {r2:e}");
}

#[test]
fn energy_is_not_conserved_when_the_com_moves() {
    let fixed = energy_drift(&conservative_model(false), 0.004, &gentle_design()).0;
    let moving = energy_drift(&conservative_model(true), 0.004, &gentle_design()).0;
    assert!(
        moving > 1e-3,
        "moving COM changed the energy by only {moving:e} J"
    );
    assert!(moving > 1e4 * fixed);
}

#[test]
fn one_spring_one_mass_oscillates_at_the_closed_form_frequency() {
    let model = hips_at_g_model(true, 0.0, |subject, gait| {
        subject.thigh_mass_kg = 0.0;
        subject.shank_mass_kg = 0.0;
        subject.foot_mass_kg = 0.0;
        gait.angles = [constant(0.0), constant(0.0), constant(0.0)];
    });
    let (k, d_s, m, d_m, a) = (120.0, 0.6, 1.2, 0.8, 0.5);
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
        c_n_s_per_m: 0.0,
    };
    let izz = model.subject.pelvis_inertia_kgm2[2] + m * d_m * d_m;
    let omega = d_s * (k / izz).sqrt();
    let cfg = SimConfig {
        max_step_s: 0.001,
        ..SimConfig::default()
    };
    let ctx = SimContext::new(model, cfg, false).unwrap();
    let mut sim = Simulator::new(Arc::clone(&ctx), &design, 0.0, 0.0).unwrap();
    let eps = 1e-4;
    sim.set_state(Vector3::new(eps, 0.0, 0.0), Vector3::zeros());
    let period = std::f64::consts::TAU / omega;
    let mut worst: f64 = 0.0;
    for k in 1..=200 {
        let t = k as f64 * period / 100.0; // two periods
        sim.advance_to(t).unwrap();
        worst = worst.max((sim.q().x - eps * (omega * t).cos()).abs());
        assert!(
            sim.q().y.abs() < 1e-9 * eps.max(1.0) && sim.q().z.abs() < 1e-9,
            "ψ motion leaked into θ/φ"
        );
    }
    // Nonlinearity at 1e-4 rad is ~1e-8 relative; RK4 at 1 ms ~1e-9.
    assert!(
        worst < 1e-6 * eps,
        "ψ(t) departs from ε cos ωt by {worst:e} rad (ω = {omega} rad/s)"
    );
}

fn mirror(q: &Vector3<f64>) -> Vector3<f64> {
    Vector3::new(-q.x, -q.y, q.z)
}

#[test]
fn mirrored_design_started_half_a_cycle_later_gives_mirrored_trajectories() {
    let ctx = SimContext::default_context();
    let mut design = Design::table2();
    design.f_g_n = 500.0;
    let half = 0.72;
    let mut a = Simulator::new(ctx.clone(), &design, 0.6, 0.0).unwrap();
    let mut b = Simulator::new(ctx.clone(), &design.mirrored(), 0.6, half).unwrap();
    assert!((mirror(&a.q()) - b.q()).norm() < 1e-12);
    let mut worst: f64 = 0.0;
    for k in 1..=20 {
        let t = k as f64 * 0.072;
        a.advance_to(t).unwrap();
        b.advance_to(half + t).unwrap();
        worst = worst
            .max((mirror(&a.q()) - b.q()).norm())
            .max((mirror(&a.qd()) - b.qd()).norm() * 0.01);
        let (oa, ob) = (a.outputs(), b.outputs());
        // Hip torque is a pseudo-vector: mirrored (x, −y, −z).
        let ta = oa.tau_patient_n;
        assert!(
            (Vector3::new(ta.x, -ta.y, -ta.z) - ob.tau_patient_n).norm() < 1e-6,
            "τ not mirrored at t={t}"
        );
    }
    assert!(worst < 1e-8, "mirror mismatch {worst:e} rad");
}

fn run_recorded(step: f64) -> Vec<Outputs> {
    let cfg = SimConfig {
        max_step_s: step,
        ..SimConfig::default()
    };
    let ctx = SimContext::new(Model::default_model(), cfg, true).unwrap();
    let mut sim = Simulator::new(ctx, &Design::table2(), 0.0, 0.0).unwrap();
    let mut rows = Vec::new();
    let r = sim.run_cycles(1, Some(&mut rows));
    assert!(r.failure.is_none());
    rows
}

/// Largest angle difference at the times the coarse run shares with the fine run.
fn max_error(coarse: &[Outputs], fine: &[Outputs]) -> f64 {
    let ratio = (fine.len() - 1) / (coarse.len() - 1);
    coarse
        .iter()
        .enumerate()
        .map(|(i, c)| (c.q - fine[i * ratio].q).amax())
        .fold(0.0, f64::max)
}

#[test]
fn rk4_converges_at_fourth_order_and_the_default_step_reaches_1e6_rad() {
    let tight = run_recorded(0.72 / 1600.0);
    let e50 = max_error(&run_recorded(0.72 / 50.0), &tight);
    let e100 = max_error(&run_recorded(0.72 / 100.0), &tight);
    let e200 = max_error(&run_recorded(0.72 / 200.0), &tight);
    let order1 = (e50 / e100).log2();
    let order2 = (e100 / e200).log2();
    assert!(
        (3.5..4.6).contains(&order1) && (3.5..4.6).contains(&order2),
        "observed orders {order1:.2}, {order2:.2} ({e50:e}, {e100:e}, {e200:e})"
    );
    let default = max_error(&run_recorded(SimConfig::default().max_step_s), &tight);
    assert!(
        default <= 1e-6,
        "default step error {default:e} rad over a cycle"
    );
}

#[test]
fn time_never_drifts_and_steps_land_on_switches() {
    let ctx = SimContext::default_context();
    let mut sim = Simulator::new(ctx, &Design::table2(), 0.0, 0.0).unwrap();
    let mut times = Vec::new();
    sim.advance_with(1.44, &mut |s| times.push(s.time()))
        .unwrap();
    assert!(times.contains(&0.72), "no step ends exactly on the switch");
    assert_eq!(*times.last().unwrap(), 1.44);
    // Odd communication steps: the state after many small calls equals a direct run to
    // round-off only on the same grid; but time is exact: t = t0 + n·h.
    let ctx = SimContext::default_context();
    let mut s2 = Simulator::new(ctx, &Design::table2(), 0.0, 0.0).unwrap();
    for n in 1..=1440 {
        s2.advance_to(n as f64 * 0.001).unwrap();
        assert_eq!(s2.time(), n as f64 * 0.001);
    }
}

/// Angular momentum about G (N frame) of the pelvis, its point masses and the swing leg.
fn angular_momentum(sim: &Simulator, design: &Design) -> Vector3<f64> {
    let model = sim.model();
    let t = sim.time();
    let stance = model.stance(t).side;
    let g = model.gait.sample(t);
    let kin = PelvisKinematics::new(&sim.q(), &sim.qd());
    let w = kin.omega_p;
    let mut h = Matrix3::from_diagonal(&Vector3::from(model.subject.pelvis_inertia_kgm2)) * w;
    for r in &design.rods {
        let p = Vector3::new(r.beta_rad.cos(), r.beta_rad.sin(), 0.0) * r.d_m_m;
        h += p.cross(&w.cross(&p)) * r.m_kg;
    }
    for b in model.swing_bodies(&g, stance) {
        h += b.inertia * (w + b.omega) + b.rho.cross(&(w.cross(&b.rho) + b.vel)) * b.mass;
    }
    kin.r * h
}

#[test]
fn angular_momentum_is_conserved_with_a_moving_swing_leg_and_no_external_moment() {
    // Hips at G, G fixed, g = 0, no springs: every load passes through G, so the angular
    // momentum about G is conserved while the swing leg swings (within one stance phase).
    let model = hips_at_g_model(true, 0.0, |_, _| {});
    let mut design = Design::table2();
    design.f_g_n = 0.0; // body weight is 0 N at g = 0
    for r in &mut design.rods {
        r.k_n_per_m = 0.0;
    }
    let cfg = SimConfig {
        max_step_s: 0.002,
        ..SimConfig::default()
    };
    let ctx = SimContext::new(model, cfg, false).unwrap();
    let mut sim = Simulator::new(ctx, &design, 0.0, 0.0).unwrap();
    sim.set_state(
        Vector3::new(0.05, -0.04, 0.03),
        Vector3::new(0.4, -0.2, 0.3),
    );
    let h0 = angular_momentum(&sim, &design);
    let mut worst: f64 = 0.0;
    for k in 1..=35 {
        sim.advance_to(k as f64 * 0.02).unwrap();
        worst = worst.max((angular_momentum(&sim, &design) - h0).norm());
    }
    assert!(
        h0.norm() > 0.1,
        "test needs a spinning pelvis: |H| = {}",
        h0.norm()
    );
    assert!(
        worst < 1e-7 * h0.norm(),
        "angular momentum drifted by {worst:e} of {}",
        h0.norm()
    );
}
