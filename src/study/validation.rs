//! A first validation of the model against a trial with force data: the model's stance-leg
//! ground reaction along the trial's own reference (no device, the healthy hip torque, no
//! support) against the trial's measured one over the single-support phases.

use pelvic_core::model::measured_grf::MeasuredGrf;
use pelvic_core::model::Design;
use pelvic_core::sim::SimContext;
use std::sync::Arc;

use super::recording::record_cycles;
use crate::error::Result;
use crate::results::{GrfValidation, GrfWindow};

fn stats(v: &[f64]) -> [f64; 3] {
    let m = v.iter().sum::<f64>() / v.len() as f64;
    [
        m,
        v.iter().copied().fold(f64::INFINITY, f64::min),
        v.iter().copied().fold(f64::NEG_INFINITY, f64::max),
    ]
}

fn correlation(a: &[f64], b: &[f64]) -> f64 {
    let (ma, mb) = (stats(a)[0], stats(b)[0]);
    let cov: f64 = a.iter().zip(b).map(|(x, y)| (x - ma) * (y - mb)).sum();
    let va: f64 = a.iter().map(|x| (x - ma).powi(2)).sum();
    let vb: f64 = b.iter().map(|y| (y - mb).powi(2)).sum();
    if va > 0.0 && vb > 0.0 {
        cov / (va * vb).sqrt()
    } else {
        0.0
    }
}

/// Compare the model of `ctx` along its reference with the measured `grf`.
pub(super) fn validate(
    ctx: &Arc<SimContext>,
    grf: &MeasuredGrf,
    bw_n: f64,
) -> Result<GrfValidation> {
    let period = ctx.model.period();
    let (_, rows, _) = record_cycles(ctx, &Design::none(), 1.0, 1)?;
    let n = grf.single_support.len();
    // The model's rows at phase i/n (linear interpolation between the recorded steps).
    let model_n: [Vec<f64>; 3] = std::array::from_fn(|j| {
        (0..n)
            .map(|i| {
                let t = period * i as f64 / n as f64;
                let k = rows.partition_point(|o| o.t <= t).clamp(1, rows.len() - 1);
                let (a, b) = (&rows[k - 1], &rows[k]);
                let w = if b.t > a.t {
                    (t - a.t) / (b.t - a.t)
                } else {
                    0.0
                };
                a.ground_reaction_n[j] + w * (b.ground_reaction_n[j] - a.ground_reaction_n[j])
            })
            .collect()
    });
    let mut windows = Vec::new();
    for (side, range) in [("right", 0..n / 2), ("left", n / 2..n)] {
        let idx: Vec<usize> = range.filter(|&i| grf.single_support[i]).collect();
        if idx.len() < 3 {
            continue;
        }
        for (j, axis) in [(2, "vertical"), (1, "fore-aft"), (0, "mediolateral")] {
            let meas: Vec<f64> = idx.iter().map(|&i| grf.stance_n[j][i]).collect();
            let model: Vec<f64> = idx.iter().map(|&i| model_n[j][i]).collect();
            let rms = (meas
                .iter()
                .zip(&model)
                .map(|(a, b)| (a - b).powi(2))
                .sum::<f64>()
                / meas.len() as f64)
                .sqrt();
            windows.push(GrfWindow {
                side: side.into(),
                axis: axis.into(),
                pct: [
                    100.0 * idx[0] as f64 / n as f64,
                    100.0 * idx[idx.len() - 1] as f64 / n as f64,
                ],
                measured_n: stats(&meas),
                model_n: stats(&model),
                rms_difference_n: rms,
                correlation: correlation(&meas, &model),
            });
        }
    }
    Ok(GrfValidation {
        measured_weight_n: grf.mean_total_vertical_n,
        model_weight_n: bw_n,
        windows,
        model_n,
    })
}
