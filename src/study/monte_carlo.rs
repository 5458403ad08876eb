//! Monte Carlo over every design value with the paper's Table 3 tolerances, and its histogram.

use std::path::Path;
use std::sync::Arc;

use bipop_cmaes::rng::SplitMix64;
use pelvic_core::analysis::tolerance;
use pelvic_core::model::device::Design;
use pelvic_core::sim::SimContext;
use rayon::prelude::*;

use super::sensitivity::{perturbed, rms_of};
use crate::error::Result;
use crate::report::plot;
use crate::results::MonteCarlo;

/// The `p` quantile (0..=1) of `sorted` by nearest rank; NaN when empty.
fn percentile(sorted: &[f64], p: f64) -> f64 {
    if sorted.is_empty() {
        return f64::NAN;
    }
    let k = ((sorted.len() - 1) as f64 * p).round() as usize;
    sorted[k]
}

/// `samples` designs around `d0`, every value uniform within ± its tolerance (seeded by `seed`),
/// one cycle each at pelvic `ability` (body weight `bw_n`, N); the distribution of their mean
/// RMS error is drawn to `<dir>/sensitivity_monte_carlo.{svg,png}`.
pub(super) fn run(
    ctx: &Arc<SimContext>,
    d0: &Design,
    ability: f64,
    bw_n: f64,
    samples: usize,
    seed: u64,
    dir: &Path,
) -> Result<MonteCarlo> {
    let mut rng = SplitMix64::new(seed ^ 0x5EED);
    let n = d0.rods.len();
    let designs: Vec<Design> = (0..samples)
        .map(|_| {
            let changes = tolerance::random_changes(&mut rng, n);
            perturbed(d0, &changes, bw_n)
        })
        .collect();
    let mc: Vec<([f64; 3], bool)> = designs
        .par_iter()
        .map(|d| rms_of(ctx, d, ability))
        .collect();
    let nominal = rms_of(ctx, d0, ability).0;
    let mut per_angle: [Vec<f64>; 3] = [vec![], vec![], vec![]];
    for (r, _) in &mc {
        for j in 0..3 {
            if r[j].is_finite() {
                per_angle[j].push(r[j]);
            }
        }
    }
    for v in &mut per_angle {
        v.sort_by(f64::total_cmp);
    }
    let monte_carlo = MonteCarlo {
        samples: mc.len(),
        diverged: mc.iter().filter(|(_, d)| *d).count(),
        rms_percentiles_deg: [0.05, 0.5, 0.95]
            .map(|p| [0, 1, 2].map(|j| percentile(&per_angle[j], p))),
        rms_max_deg: [0, 1, 2].map(|j| per_angle[j].last().copied().unwrap_or(f64::NAN)),
        nominal_rms_deg: nominal,
    };
    let overall: Vec<f64> = mc
        .iter()
        .filter(|(_, d)| !d)
        .map(|(r, _)| ((r[0] * r[0] + r[1] * r[1] + r[2] * r[2]) / 3.0).sqrt())
        .collect();
    let nominal_overall =
        ((nominal[0].powi(2) + nominal[1].powi(2) + nominal[2].powi(2)) / 3.0).sqrt();
    plot::plot_histogram(
        &dir.join("sensitivity_monte_carlo"),
        "Monte Carlo: Table 3 tolerances on every value (ability 0 % optimum)",
        "RMS error, mean of ψ, θ, φ (deg)",
        &overall,
        Some(nominal_overall),
    )?;
    Ok(monte_carlo)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn percentile_is_nearest_rank() {
        let v = [1.0, 2.0, 3.0, 4.0, 5.0];
        assert_eq!(percentile(&v, 0.0), 1.0);
        assert_eq!(percentile(&v, 0.5), 3.0);
        assert_eq!(percentile(&v, 0.95), 5.0);
        assert!(percentile(&[], 0.5).is_nan());
    }
}
