//! One optimizer generation on the real design problem: ask, evaluate the default population
//! (16 designs, one gait cycle each, in parallel with rayon), tell.
use bipop_cmaes::{Cmaes, CmaesConfig};
use criterion::{criterion_group, criterion_main, Criterion};
use pelvic_core::model::Design;
use pelvic_core::optimize::problem::{DesignProblem, ObjectiveSpec};
use pelvic_core::sim::SimContext;
use rayon::prelude::*;
use std::collections::BTreeMap;

fn generation(c: &mut Criterion) {
    let ctx = SimContext::default_context();
    let problem = DesignProblem::new(
        ctx,
        0.6,
        ObjectiveSpec::default(),
        &Design::table2(),
        &BTreeMap::new(),
    )
    .unwrap();
    let (lo, hi) = problem.free_bounds();
    let config = CmaesConfig {
        initial_mean: Some(problem.free_start()),
        max_evals: u64::MAX / 2,
        ..CmaesConfig::default()
    };
    let mut es = Cmaes::new(&lo, &hi, &config).unwrap();
    c.bench_function(
        "optimizer generation: 55-D design, default population, 1 cycle each",
        |b| {
            b.iter(|| {
                let xs = es.ask();
                let f: Vec<f64> = xs.par_iter().map(|x| problem.cost(x)).collect();
                es.tell(&f).unwrap();
            })
        },
    );
}

criterion_group! {
    name = optimizer;
    config = Criterion::default().sample_size(30).measurement_time(std::time::Duration::from_secs(4));
    targets = generation
}
criterion_main!(optimizer);
