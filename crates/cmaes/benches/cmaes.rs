//! Optimizer overhead of the CMA-ES: one `ask` + `tell` generation on a trivial objective
//! (the sphere), so that the time measured is the optimizer's own work (sampling, bound
//! mapping, update and the amortized lazy eigendecomposition).
//!
//! `cargo bench --bench cmaes`; divide the time per generation by λ for the overhead per
//! evaluation (λ = 16 at n = 55).

use std::hint::black_box;

use bipop_cmaes::{Cmaes, CmaesConfig, RestartStrategy};
use criterion::{criterion_group, criterion_main, Criterion};

fn fresh(n: usize, seed: u64) -> Cmaes {
    let config = CmaesConfig {
        max_evals: u64::MAX,
        restart: RestartStrategy::None,
        seed,
        ..CmaesConfig::default()
    };
    Cmaes::new(&vec![-5.0; n], &vec![5.0; n], &config).expect("valid configuration")
}

fn generation(c: &mut Criterion) {
    for n in [10, 55] {
        let mut es = fresh(n, 1);
        let mut seed = 1;
        let lambda = es.population_size();
        c.bench_function(&format!("ask+tell n={n} lambda={lambda}"), |b| {
            b.iter(|| {
                if es.is_finished() {
                    // A run that converged (TolFun after ~1000 generations) starts afresh;
                    // this is rare enough not to weigh on the figure.
                    seed += 1;
                    es = fresh(n, seed);
                }
                let xs = es.ask();
                let fs: Vec<f64> = xs
                    .iter()
                    .map(|x| x.iter().map(|v| v * v).sum::<f64>())
                    .collect();
                es.tell(black_box(&fs)).expect("matching lengths");
            })
        });
    }
}

criterion_group! {
    name = benches;
    config = Criterion::default()
        .sample_size(30)
        .warm_up_time(std::time::Duration::from_secs(1))
        .measurement_time(std::time::Duration::from_secs(4));
    targets = generation
}
criterion_main!(benches);
