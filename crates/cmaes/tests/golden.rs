//! Golden fingerprints: the results of fixed seeds, hashed bit for bit.
//!
//! The constants were recorded with the optimizer as it was before the crate was split into
//! modules; any change to the random streams (seeding, sampling, restarts) or to the
//! arithmetic of the update changes them. A deliberate change of results must update them
//! and say so.

use std::ops::ControlFlow;

use bipop_cmaes::{Cmaes, CmaesConfig, CmaesResult, Regime, RestartStrategy};

/// FNV-1a over the bits of everything a run reports.
fn fingerprint(r: &CmaesResult) -> u64 {
    let mut words: Vec<u64> = r.best_x.iter().map(|x| x.to_bits()).collect();
    words.push(r.best_f.to_bits());
    words.extend(r.history.iter().map(|x| x.to_bits()));
    words.extend([
        r.evaluations,
        r.generations,
        r.restarts as u64,
        r.infeasible_evaluations,
    ]);
    for s in &r.runs {
        words.extend([
            s.population_size as u64,
            s.initial_sigma.to_bits(),
            s.generations,
            s.evaluations,
            s.best_f.to_bits(),
        ]);
    }
    let mut h: u64 = 0xCBF2_9CE4_8422_2325;
    for w in words {
        for b in w.to_le_bytes() {
            h ^= u64::from(b);
            h = h.wrapping_mul(0x0000_0100_0000_01B3);
        }
    }
    h
}

/// Shifted Rastrigin, multimodal enough to trigger restarts.
fn rastrigin(x: &[f64]) -> f64 {
    x.iter()
        .enumerate()
        .map(|(i, v)| {
            let z = v - 0.1 * i as f64 - 0.37;
            z * z + 10.0 - 10.0 * (2.0 * std::f64::consts::PI * z).cos()
        })
        .sum()
}

fn run(n: usize, config: &CmaesConfig, constrained: bool) -> CmaesResult {
    let mut es = Cmaes::new(&vec![-5.0; n], &vec![5.0; n], config).expect("valid configuration");
    if constrained {
        es = es.with_constraint(|x| x[0] * x[0] + x[1] * x[1] >= 1.0);
    }
    es.minimize(rastrigin, |_| ControlFlow::Continue(()))
}

fn fingerprints() -> Vec<u64> {
    let mut out = Vec::new();
    for (strategy, seed) in [
        (RestartStrategy::None, 0),
        (RestartStrategy::Ipop, 7),
        (RestartStrategy::Bipop, 2024),
        (RestartStrategy::Bipop, u64::MAX),
    ] {
        let config = CmaesConfig {
            max_evals: 20_000,
            restart: strategy,
            seed,
            ..CmaesConfig::default()
        };
        let r = run(10, &config, false);
        if strategy == RestartStrategy::Bipop {
            // The restarts' random populations, step sizes and means are covered too.
            assert!(r.runs.iter().any(|s| s.regime == Regime::Small), "{seed}");
        }
        out.push(fingerprint(&r));
    }
    let config = CmaesConfig {
        max_evals: 5_000,
        seed: 11,
        initial_mean: Some(vec![0.0; 6]),
        ..CmaesConfig::default()
    };
    out.push(fingerprint(&run(6, &config, true)));
    out
}

#[test]
fn fixed_seeds_give_the_recorded_results() {
    let got = fingerprints();
    assert_eq!(got, GOLDEN, "results changed for a fixed seed");
}

const GOLDEN: [u64; 5] = [
    2856298574290265999,
    9270470982620227606,
    12660672698801549654,
    9196591005501850649,
    6184628947404564307,
];
