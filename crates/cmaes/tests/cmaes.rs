//! Integration tests of the bounded CMA-ES (`bipop_cmaes`).
//!
//! Run them in release mode: `cargo test --release --test cmaes`.

use std::ops::ControlFlow;
use std::sync::atomic::{AtomicBool, AtomicU64, Ordering};
use std::sync::Arc;

use bipop_cmaes::rng::SplitMix64;
use bipop_cmaes::{
    minimize, minimize_with_state, Cmaes, CmaesConfig, CmaesError, Regime, RestartStrategy,
    Termination,
};
use nalgebra::DMatrix;

// ---------------------------------------------------------------------------------------
// Test problems
// ---------------------------------------------------------------------------------------

/// Standard normal deviate for building test problems (Box–Muller, one deviate per call),
/// drawn from the crate's public SplitMix64, independently of the optimizer's own stream.
fn normal(rng: &mut SplitMix64) -> f64 {
    let u1 = 1.0 - rng.uniform();
    let u2 = rng.uniform();
    (-2.0 * u1.ln()).sqrt() * (2.0 * std::f64::consts::PI * u2).cos()
}

/// A shifted and rotated problem: `z = R (x − x*)`, `f(x) = kernel(z)`.
struct Problem {
    n: usize,
    /// Rotation, row-major.
    rot: Vec<f64>,
    shift: Vec<f64>,
}

impl Problem {
    /// Random orthogonal matrix (Q of the QR factorization of a Gaussian matrix) and an
    /// optimum drawn uniformly in `[-4, 4]^n`.
    fn new(n: usize, seed: u64, rotate: bool) -> Self {
        let mut rng = SplitMix64::new(seed);
        let rot = if rotate {
            let g = DMatrix::from_fn(n, n, |_, _| normal(&mut rng));
            let q = g.qr().q();
            (0..n * n).map(|k| q[(k / n, k % n)]).collect()
        } else {
            (0..n * n)
                .map(|k| if k / n == k % n { 1.0 } else { 0.0 })
                .collect()
        };
        let shift = (0..n).map(|_| rng.uniform_in(-4.0, 4.0)).collect();
        Self { n, rot, shift }
    }

    fn z(&self, x: &[f64], z: &mut [f64]) {
        let d: Vec<f64> = x.iter().zip(&self.shift).map(|(a, b)| a - b).collect();
        for (i, zi) in z.iter_mut().enumerate() {
            let row = &self.rot[i * self.n..(i + 1) * self.n];
            *zi = row.iter().zip(&d).map(|(r, v)| r * v).sum();
        }
    }

    fn sphere(&self, x: &[f64]) -> f64 {
        x.iter()
            .zip(&self.shift)
            .map(|(a, b)| (a - b) * (a - b))
            .sum()
    }

    fn ellipsoid(&self, x: &[f64]) -> f64 {
        let mut z = vec![0.0; self.n];
        self.z(x, &mut z);
        let den = (self.n - 1).max(1) as f64;
        z.iter()
            .enumerate()
            .map(|(i, v)| 1e6f64.powf(i as f64 / den) * v * v)
            .sum()
    }

    fn rastrigin(&self, x: &[f64]) -> f64 {
        let mut z = vec![0.0; self.n];
        self.z(x, &mut z);
        10.0 * self.n as f64
            + z.iter()
                .map(|v| v * v - 10.0 * (2.0 * std::f64::consts::PI * v).cos())
                .sum::<f64>()
    }

    /// Rosenbrock in `z + 1`, so that the optimum is at `x*`.
    fn rosenbrock(&self, x: &[f64]) -> f64 {
        let mut z = vec![0.0; self.n];
        self.z(x, &mut z);
        z.iter_mut().for_each(|v| *v += 1.0);
        z.windows(2)
            .map(|w| 100.0 * (w[0] * w[0] - w[1]).powi(2) + (w[0] - 1.0).powi(2))
            .sum()
    }
}

fn boxed(n: usize, lo: f64, hi: f64) -> (Vec<f64>, Vec<f64>) {
    (vec![lo; n], vec![hi; n])
}

/// Sequential ask/tell loop (no thread pool involved) returning the result.
fn run_serial(
    lo: &[f64],
    hi: &[f64],
    config: &CmaesConfig,
    f: impl Fn(&[f64]) -> f64,
) -> bipop_cmaes::CmaesResult {
    let mut es = Cmaes::new(lo, hi, config).expect("valid configuration");
    while !es.is_finished() {
        let xs = es.ask();
        let fs: Vec<f64> = xs.iter().map(|x| f(x)).collect();
        es.tell(&fs).expect("matching lengths");
    }
    es.result()
}

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

// ---------------------------------------------------------------------------------------
// Convergence
// ---------------------------------------------------------------------------------------

#[test]
fn sphere_reaches_1e_10_in_10d_and_55d() {
    for (n, budget) in [(10, 10_000), (55, 60_000)] {
        let p = Problem::new(n, 11 + n as u64, false);
        let (lo, hi) = boxed(n, -5.0, 5.0);
        let config = CmaesConfig {
            max_evals: budget,
            restart: RestartStrategy::None,
            seed: 3,
            ..CmaesConfig::default()
        };
        let r = run_serial(&lo, &hi, &config, |x| p.sphere(x));
        eprintln!(
            "sphere {n}D: f = {:e} after {} evals ({:?})",
            r.best_f, r.evaluations, r.termination
        );
        assert!(r.best_f <= 1e-10, "sphere {n}D: {}", r.best_f);
    }
}

#[test]
fn rotated_ellipsoid_reaches_1e_10_in_10d_and_55d() {
    for (n, budget) in [(10, 20_000), (55, 200_000)] {
        let p = Problem::new(n, 21 + n as u64, true);
        let (lo, hi) = boxed(n, -5.0, 5.0);
        let config = CmaesConfig {
            max_evals: budget,
            restart: RestartStrategy::None,
            seed: 5,
            ..CmaesConfig::default()
        };
        let r = run_serial(&lo, &hi, &config, |x| p.ellipsoid(x));
        eprintln!(
            "ellipsoid {n}D: f = {:e} after {} evals ({:?})",
            r.best_f, r.evaluations, r.termination
        );
        assert!(r.best_f <= 1e-10, "ellipsoid {n}D: {}", r.best_f);
    }
}

/// Quality bar of pycma 4.x on shifted, rotated 55-D problems with 50 000 evaluations:
/// median best over 5 seeds, Rastrigin ≤ 56 and Rosenbrock ≤ 57.2.
#[test]
fn rastrigin_and_rosenbrock_55d_quality_bar() {
    let n = 55;
    let (lo, hi) = boxed(n, -5.0, 5.0);
    let rastrigin = Problem::new(n, 101, true);
    let rosenbrock = Problem::new(n, 202, true);
    let mut ras = Vec::new();
    let mut ros = Vec::new();
    for seed in 1..=5 {
        let config = CmaesConfig {
            max_evals: 50_000,
            restart: RestartStrategy::Ipop,
            seed,
            ..CmaesConfig::default()
        };
        let r = run_serial(&lo, &hi, &config, |x| rastrigin.rastrigin(x));
        assert_eq!(r.evaluations, 50_000);
        ras.push(r.best_f);
        let r = run_serial(&lo, &hi, &config, |x| rosenbrock.rosenbrock(x));
        ros.push(r.best_f);
    }
    let (mras, mros) = (median(ras.clone()), median(ros.clone()));
    eprintln!("Rastrigin 55D: {ras:?} median {mras}");
    eprintln!("Rosenbrock 55D: {ros:?} median {mros}");
    assert!(mras <= 56.0, "Rastrigin median {mras}");
    assert!(mros <= 57.2, "Rosenbrock median {mros}");
}

// ---------------------------------------------------------------------------------------
// Budget, restarts, ask/tell
// ---------------------------------------------------------------------------------------

#[test]
fn budget_is_exact_across_restarts() {
    let n = 4;
    let (lo, hi) = boxed(n, -5.0, 5.0);
    for strategy in [RestartStrategy::Ipop, RestartStrategy::Bipop] {
        let count = AtomicU64::new(0);
        let config = CmaesConfig {
            max_evals: 12_345,
            restart: strategy,
            seed: 9,
            ..CmaesConfig::default()
        };
        let r = minimize(&lo, &hi, &config, |x| {
            count.fetch_add(1, Ordering::Relaxed);
            x.iter().map(|v| (v - 1.0) * (v - 1.0)).sum()
        })
        .expect("valid configuration");
        assert_eq!(count.load(Ordering::Relaxed), r.evaluations, "{strategy:?}");
        assert_eq!(r.evaluations, 12_345, "{strategy:?}");
        assert_eq!(r.termination, Some(Termination::MaxEvals));
        assert!(r.restarts >= 3, "{strategy:?}: {} restarts", r.restarts);
        assert_eq!(r.runs.len(), r.restarts + 1);
        assert_eq!(
            r.runs.iter().map(|s| s.evaluations).sum::<u64>(),
            r.evaluations
        );
        assert_eq!(
            r.runs.iter().map(|s| s.generations).sum::<u64>(),
            r.generations
        );
        assert_eq!(r.history.len() as u64, r.generations);
        let best_of_history = r.history.iter().copied().fold(f64::INFINITY, f64::min);
        assert_eq!(best_of_history, r.best_f);
        // Every run but the last ended on a run-level criterion.
        for s in &r.runs[..r.runs.len() - 1] {
            let t = s.termination.expect("ended");
            assert!(!t.is_final(), "{t:?}");
        }
        match strategy {
            RestartStrategy::Ipop => {
                assert_eq!(r.runs[1].population_size, 2 * r.runs[0].population_size);
                assert_eq!(r.runs[2].population_size, 4 * r.runs[0].population_size);
                assert!(r.runs.iter().all(|s| s.regime != Regime::Small));
            }
            _ => {
                assert!(r.runs.iter().any(|s| s.regime == Regime::Small));
                assert!(r.runs.iter().any(|s| s.regime == Regime::Large));
            }
        }
    }
}

#[test]
fn ask_tell_truncates_the_last_generation_and_checks_its_input() {
    let (lo, hi) = boxed(3, -1.0, 1.0);
    let config = CmaesConfig {
        max_evals: 25,
        population_size: Some(10),
        restart: RestartStrategy::None,
        ..CmaesConfig::default()
    };
    let mut es = Cmaes::new(&lo, &hi, &config).expect("valid configuration");
    assert_eq!(es.tell(&[1.0]), Err(CmaesError::NoPendingGeneration));
    let mut sizes = Vec::new();
    while !es.is_finished() {
        let xs = es.ask();
        sizes.push(xs.len());
        let err = es.tell(&[0.0]).expect_err("wrong length");
        assert!(matches!(
            err,
            CmaesError::DimensionMismatch { expected, found: 1, .. } if expected == xs.len()
        ));
        let fs: Vec<f64> = xs.iter().map(|x| x.iter().map(|v| v * v).sum()).collect();
        es.tell(&fs).expect("matching length");
    }
    assert_eq!(sizes, vec![10, 10, 5]);
    assert_eq!(es.evaluations(), 25);
    assert_eq!(es.termination(), Some(Termination::MaxEvals));
    assert!(es.ask().is_empty());
    assert_eq!(es.result().evaluations, 25);
    assert_eq!(es.result().generations, 3);
}

#[test]
fn default_population_is_4_plus_3_ln_n() {
    for (n, lambda) in [(1, 4), (2, 6), (10, 10), (55, 16)] {
        let (lo, hi) = boxed(n, 0.0, 1.0);
        let es = Cmaes::new(&lo, &hi, &CmaesConfig::default()).expect("valid");
        assert_eq!(es.population_size(), lambda, "n = {n}");
        assert_eq!(es.dimension(), n);
    }
}

#[test]
fn one_and_two_dimensions_work() {
    for n in [1, 2] {
        let lo = vec![-3.0; n];
        let hi = vec![7.0; n];
        let config = CmaesConfig {
            max_evals: 5_000,
            restart: RestartStrategy::Ipop,
            ..CmaesConfig::default()
        };
        let r = run_serial(&lo, &hi, &config, |x| {
            x.iter().map(|v| (v - 2.0) * (v - 2.0)).sum()
        });
        assert_eq!(r.evaluations, 5_000);
        assert!(r.best_f < 1e-12, "n = {n}: {}", r.best_f);
        assert!(r.best_x.iter().all(|v| (v - 2.0).abs() < 1e-6));
    }
}

#[test]
fn target_f_stops_early() {
    let p = Problem::new(10, 7, false);
    let (lo, hi) = boxed(10, -5.0, 5.0);
    let config = CmaesConfig {
        target_f: Some(1e-3),
        max_evals: 100_000,
        ..CmaesConfig::default()
    };
    let r = run_serial(&lo, &hi, &config, |x| p.sphere(x));
    assert_eq!(r.termination, Some(Termination::TargetReached));
    assert!(r.best_f <= 1e-3);
    assert!(r.evaluations < 5_000, "{}", r.evaluations);
}

#[test]
fn progress_callback_can_stop_early_and_keeps_the_best() {
    let p = Problem::new(8, 3, true);
    let (lo, hi) = boxed(8, -5.0, 5.0);
    let mut es = Cmaes::new(&lo, &hi, &CmaesConfig::default()).expect("valid");
    let mut seen = Vec::new();
    let r = es.minimize(
        |x| p.ellipsoid(x),
        |pr| {
            seen.push(*pr);
            if pr.generation == 7 {
                ControlFlow::Break(())
            } else {
                ControlFlow::Continue(())
            }
        },
    );
    assert_eq!(seen.len(), 7);
    assert!(seen
        .windows(2)
        .all(|w| w[1].evaluations > w[0].evaluations && w[1].best_f <= w[0].best_f));
    assert!(seen
        .iter()
        .all(|pr| pr.sigma > 0.0 && pr.restart == 0 && pr.population_size == 10));
    assert_eq!(r.generations, 7);
    assert_eq!(r.evaluations, 70);
    assert_eq!(r.termination, Some(Termination::UserStop));
    assert_eq!(r.best_f, seen[6].best_f);
    assert_eq!(
        p.ellipsoid(&r.best_x),
        r.best_f,
        "the reported point is the evaluated one"
    );
    assert!(es.ask().is_empty());
}

// ---------------------------------------------------------------------------------------
// Reproducibility
// ---------------------------------------------------------------------------------------

fn fingerprint(r: &bipop_cmaes::CmaesResult) -> Vec<u64> {
    let mut v: Vec<u64> = r.best_x.iter().map(|x| x.to_bits()).collect();
    v.push(r.best_f.to_bits());
    v.extend(r.history.iter().map(|x| x.to_bits()));
    v.extend([r.evaluations, r.generations, r.restarts as u64]);
    v.extend(r.runs.iter().map(|s| s.population_size as u64));
    v
}

#[test]
fn same_seed_is_bit_identical_with_1_and_2_threads() {
    let n = 12;
    let p = Problem::new(n, 77, true);
    let (lo, hi) = boxed(n, -5.0, 5.0);
    let config = CmaesConfig {
        max_evals: 15_000,
        restart: RestartStrategy::Bipop,
        seed: 2024,
        ..CmaesConfig::default()
    };
    let on_pool = |threads: usize, seed: u64| {
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .expect("thread pool");
        let config = CmaesConfig {
            seed,
            ..config.clone()
        };
        pool.install(|| {
            minimize_with_state(
                &lo,
                &hi,
                &config,
                || vec![0.0; n],
                |scratch: &mut Vec<f64>, x: &[f64]| {
                    // Per-thread state, reused between evaluations.
                    p.z(x, scratch);
                    10.0 * n as f64
                        + scratch
                            .iter()
                            .map(|v| v * v - 10.0 * (2.0 * std::f64::consts::PI * v).cos())
                            .sum::<f64>()
                },
            )
            .expect("valid configuration")
        })
    };
    let one = on_pool(1, 2024);
    let two = on_pool(2, 2024);
    let again = on_pool(2, 2024);
    let serial = run_serial(&lo, &hi, &config, |x| p.rastrigin(x));
    assert!(one.restarts >= 1);
    assert_eq!(fingerprint(&one), fingerprint(&two));
    assert_eq!(fingerprint(&two), fingerprint(&again));
    assert_eq!(fingerprint(&one), fingerprint(&serial));
    let other = on_pool(2, 2025);
    assert_ne!(fingerprint(&one), fingerprint(&other));
}

// ---------------------------------------------------------------------------------------
// Bounds, constraint hook, NaN
// ---------------------------------------------------------------------------------------

#[test]
fn evaluated_points_stay_inside_the_box() {
    let n = 8;
    let lo: Vec<f64> = (0..n).map(|i| -1.0 - i as f64).collect();
    let hi: Vec<f64> = (0..n).map(|i| 1.0 + 0.5 * i as f64).collect();
    // Optimum outside the box in every other coordinate.
    let centre: Vec<f64> = (0..n)
        .map(|i| if i % 2 == 0 { 20.0 } else { -0.5 })
        .collect();
    let outside = AtomicU64::new(0);
    let config = CmaesConfig {
        max_evals: 20_000,
        restart: RestartStrategy::Ipop,
        initial_sigma: 0.6,
        ..CmaesConfig::default()
    };
    let r = minimize(&lo, &hi, &config, |x| {
        if x.iter()
            .zip(lo.iter().zip(&hi))
            .any(|(v, (a, b))| !(v >= a && v <= b))
        {
            outside.fetch_add(1, Ordering::Relaxed);
        }
        x.iter().zip(&centre).map(|(a, b)| (a - b) * (a - b)).sum()
    })
    .expect("valid configuration");
    assert_eq!(outside.load(Ordering::Relaxed), 0);
    for (i, (&x, &upper)) in r.best_x.iter().zip(&hi).enumerate() {
        let want = if i % 2 == 0 { upper } else { -0.5 };
        assert!((x - want).abs() < 1e-6, "coordinate {i}: {x}");
    }
}

#[test]
fn optimum_on_the_boundary_is_found_to_1e_8() {
    let n = 10;
    let (lo, hi) = boxed(n, 1.0, 2.0);
    let config = CmaesConfig {
        max_evals: 20_000,
        restart: RestartStrategy::None,
        ..CmaesConfig::default()
    };
    let r = run_serial(&lo, &hi, &config, |x| x.iter().sum());
    assert!(r.best_f - n as f64 <= 1e-8, "{}", r.best_f - n as f64);
    assert!(
        r.best_x.iter().all(|&v| (1.0..=1.0 + 1e-8).contains(&v)),
        "{:?}",
        r.best_x
    );
}

#[test]
fn excluded_disc_constraint_puts_the_optimum_on_the_circle() {
    let n = 6;
    let (lo, hi) = boxed(n, -5.0, 5.0);
    let feasible = |x: &[f64]| x[0] * x[0] + x[1] * x[1] >= 1.0;
    let evaluated_infeasible = AtomicU64::new(0);
    let config = CmaesConfig {
        max_evals: 30_000,
        restart: RestartStrategy::None,
        initial_mean: Some(vec![0.0; n]),
        seed: 4,
        ..CmaesConfig::default()
    };
    let mut es = Cmaes::new(&lo, &hi, &config)
        .expect("valid configuration")
        .with_constraint(feasible);
    let r = es.minimize(
        |x| {
            let f: f64 = x.iter().map(|v| v * v).sum();
            if feasible(x) {
                f
            } else {
                evaluated_infeasible.fetch_add(1, Ordering::Relaxed);
                f + 1e3
            }
        },
        |_| ControlFlow::Continue(()),
    );
    // The mean starts inside the excluded disc, yet resampling kept every evaluated
    // point feasible.
    assert_eq!(evaluated_infeasible.load(Ordering::Relaxed), 0);
    assert_eq!(r.infeasible_evaluations, 0);
    let radius = (r.best_x[0].powi(2) + r.best_x[1].powi(2)).sqrt();
    assert!(feasible(&r.best_x));
    assert!((r.best_f - 1.0).abs() < 1e-6, "f = {}", r.best_f);
    assert!((radius - 1.0).abs() < 1e-6, "radius {radius}");
    assert!(
        r.best_x[2..].iter().all(|v| v.abs() < 1e-3),
        "{:?}",
        r.best_x
    );
}

#[test]
fn candidates_still_infeasible_after_resampling_are_evaluated_anyway() {
    let (lo, hi) = boxed(3, -1.0, 1.0);
    let checks = Arc::new(AtomicU64::new(0));
    let counter = Arc::clone(&checks);
    let config = CmaesConfig {
        max_evals: 50,
        max_resamples: 100,
        ..CmaesConfig::default()
    };
    let mut es = Cmaes::new(&lo, &hi, &config)
        .expect("valid configuration")
        .with_constraint(move |_| {
            counter.fetch_add(1, Ordering::Relaxed);
            false
        });
    let calls = AtomicU64::new(0);
    let r = es.minimize(
        |x| {
            calls.fetch_add(1, Ordering::Relaxed);
            x.iter().map(|v| v * v).sum::<f64>() + 100.0
        },
        |_| ControlFlow::Continue(()),
    );
    assert_eq!(calls.load(Ordering::Relaxed), 50);
    assert_eq!(r.infeasible_evaluations, 50);
    // One test per sample plus 100 resamplings per candidate.
    assert_eq!(checks.load(Ordering::Relaxed), 50 * 101);
}

#[test]
fn nan_regions_are_avoided() {
    let n = 8;
    let (lo, hi) = boxed(n, -5.0, 5.0);
    let centre: Vec<f64> = (0..n).map(|i| 0.3 - 0.1 * i as f64).collect();
    let nans = AtomicU64::new(0);
    let saw_nan_best = AtomicBool::new(false);
    let nan_region = |x: &[f64]| x[0] + x[1] > 1.0 || (x[2] - 3.0).abs() < 1.5;
    let config = CmaesConfig {
        max_evals: 20_000,
        restart: RestartStrategy::None,
        ..CmaesConfig::default()
    };
    let mut es = Cmaes::new(&lo, &hi, &config).expect("valid configuration");
    let r = es.minimize(
        |x| {
            if nan_region(x) {
                nans.fetch_add(1, Ordering::Relaxed);
                f64::NAN
            } else {
                x.iter().zip(&centre).map(|(a, b)| (a - b) * (a - b)).sum()
            }
        },
        |pr| {
            if pr.best_f.is_nan() {
                saw_nan_best.store(true, Ordering::Relaxed);
            }
            ControlFlow::Continue(())
        },
    );
    assert!(
        nans.load(Ordering::Relaxed) > 0,
        "the test must hit the NaN region"
    );
    assert!(!saw_nan_best.load(Ordering::Relaxed));
    assert!(!nan_region(&r.best_x));
    assert!(r.best_f <= 1e-10, "{}", r.best_f);
}

#[test]
fn all_nan_objective_runs_out_its_budget_without_panicking() {
    let (lo, hi) = boxed(5, -1.0, 1.0);
    let config = CmaesConfig {
        max_evals: 777,
        ..CmaesConfig::default()
    };
    let r = minimize(&lo, &hi, &config, |_| f64::NAN).expect("valid configuration");
    assert_eq!(r.evaluations, 777);
    assert_eq!(r.best_f, f64::INFINITY);
    assert!(r.best_x.iter().all(|v| (-1.0..=1.0).contains(v)));
}

// ---------------------------------------------------------------------------------------
// Errors and configuration
// ---------------------------------------------------------------------------------------

#[test]
fn bad_input_returns_the_right_error() {
    let ok = CmaesConfig::default();
    let new =
        |lo: &[f64], hi: &[f64], c: &CmaesConfig| Cmaes::new(lo, hi, c).map(|_| ()).unwrap_err();
    assert_eq!(new(&[], &[], &ok), CmaesError::EmptyBounds);
    assert_eq!(
        new(&[0.0, 0.0], &[1.0], &ok),
        CmaesError::DimensionMismatch {
            what: "upper bounds",
            expected: 2,
            found: 1
        }
    );
    assert!(matches!(
        new(&[0.0, f64::NAN], &[1.0, 1.0], &ok),
        CmaesError::NonFiniteBound { index: 1, .. }
    ));
    assert!(matches!(
        new(&[0.0], &[f64::INFINITY], &ok),
        CmaesError::NonFiniteBound { index: 0, .. }
    ));
    assert!(matches!(
        new(&[-1e308], &[1e308], &ok),
        CmaesError::NonFiniteBound { index: 0, .. }
    ));
    assert_eq!(
        new(&[0.0, 2.0], &[1.0, 2.0], &ok),
        CmaesError::EmptyInterval {
            index: 1,
            lower: 2.0,
            upper: 2.0
        }
    );
    assert!(matches!(
        new(&[0.0, 3.0], &[1.0, 2.0], &ok),
        CmaesError::EmptyInterval { index: 1, .. }
    ));
    let (lo, hi) = ([0.0, 0.0], [1.0, 1.0]);
    let with = |c: CmaesConfig| new(&lo, &hi, &c);
    assert!(matches!(
        with(CmaesConfig {
            initial_mean: Some(vec![0.5; 3]),
            ..ok.clone()
        }),
        CmaesError::DimensionMismatch {
            what: "initial mean",
            expected: 2,
            found: 3
        }
    ));
    assert_eq!(
        with(CmaesConfig {
            initial_mean: Some(vec![0.5, 1.5]),
            ..ok.clone()
        }),
        CmaesError::MeanOutsideBox {
            index: 1,
            value: 1.5,
            lower: 0.0,
            upper: 1.0
        }
    );
    assert!(matches!(
        with(CmaesConfig {
            initial_mean: Some(vec![f64::NAN, 0.5]),
            ..ok.clone()
        }),
        CmaesError::MeanOutsideBox { index: 0, .. }
    ));
    assert_eq!(
        with(CmaesConfig {
            max_evals: 0,
            ..ok.clone()
        }),
        CmaesError::ZeroBudget
    );
    for sigma in [0.0, -0.1, f64::NAN, f64::INFINITY] {
        assert!(matches!(
            with(CmaesConfig {
                initial_sigma: sigma,
                ..ok.clone()
            }),
            CmaesError::InvalidSigma { .. }
        ));
    }
    assert_eq!(
        with(CmaesConfig {
            population_size: Some(1),
            ..ok.clone()
        }),
        CmaesError::InvalidPopulation { population_size: 1 }
    );
    assert!(matches!(
        with(CmaesConfig {
            tol_fun: -1.0,
            ..ok.clone()
        }),
        CmaesError::InvalidTolerance {
            name: "tol_fun",
            ..
        }
    ));
    assert!(matches!(
        with(CmaesConfig {
            target_f: Some(f64::NAN),
            ..ok.clone()
        }),
        CmaesError::InvalidTolerance {
            name: "target_f",
            ..
        }
    ));
    // The drivers pass the errors on, without evaluating anything.
    let calls = AtomicU64::new(0);
    let err = minimize(&[1.0], &[0.0], &ok, |_| {
        calls.fetch_add(1, Ordering::Relaxed);
        0.0
    })
    .unwrap_err();
    assert!(matches!(err, CmaesError::EmptyInterval { index: 0, .. }));
    assert_eq!(calls.load(Ordering::Relaxed), 0);
    // Errors print a message naming the problem.
    assert!(err.to_string().contains("coordinate 0"));
}

#[test]
fn config_round_trips_through_json_and_missing_fields_take_defaults() {
    let c: CmaesConfig =
        serde_json::from_str(r#"{"max_evals": 500, "restart": "Ipop", "seed": 3}"#).expect("parse");
    assert_eq!(c.max_evals, 500);
    assert_eq!(c.restart, RestartStrategy::Ipop);
    assert_eq!(c.initial_sigma, 0.3);
    assert_eq!(c.population_size, None);
    assert_eq!(c.tol_condition, 1e14);
    let full = CmaesConfig {
        initial_mean: Some(vec![0.25, -1.0]),
        target_f: Some(-3.5),
        population_size: Some(12),
        ..c
    };
    let text = serde_json::to_string(&full).expect("serialize");
    let back: CmaesConfig = serde_json::from_str(&text).expect("parse back");
    assert_eq!(back, full);
    let r = minimize(&[-2.0, -2.0], &[2.0, 2.0], &back, |x| {
        x[0] * x[0] + x[1].abs()
    })
    .expect("valid configuration");
    let json = serde_json::to_value(&r).expect("result serializes");
    assert_eq!(json["evaluations"], r.evaluations);
    assert!(json["runs"].is_array() && json["history"].is_array());
}
