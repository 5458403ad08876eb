//! Tabulated time-only data on the canonical step grid.

use crate::model::dynamics::{Model, TimeSample};
use crate::model::kinematics::Side;

/// [`TimeSample`]s of one gait cycle on the canonical grid: each half cycle (right stance from
/// 0, left stance from T/2) in `steps_per_half` equal RK4 steps, three samples per step (start,
/// middle, end). Valid for every cycle (the prescribed motion is T-periodic).
#[derive(Clone, Debug)]
pub struct GaitTable {
    /// Steps per half cycle.
    pub steps_per_half: usize,
    samples: Vec<TimeSample>,
}

impl GaitTable {
    /// Tabulate `model` with `steps_per_half` steps per half cycle.
    pub fn new(model: &Model, steps_per_half: usize) -> GaitTable {
        let period = model.period();
        let half = 0.5 * period;
        let h = half / steps_per_half as f64;
        let mut samples = Vec::with_capacity(2 * steps_per_half * 3);
        for j in 0..2usize {
            let side = Side::of_half_cycle(j as i64);
            let start = j as f64 * half;
            for k in 0..steps_per_half {
                let ta = start + k as f64 * h;
                let tb = if k + 1 == steps_per_half {
                    start + half
                } else {
                    start + (k + 1) as f64 * h
                };
                samples.push(model.time_sample(ta, side));
                samples.push(model.time_sample(ta + 0.5 * (tb - ta), side));
                samples.push(model.time_sample(tb, side));
            }
        }
        GaitTable {
            steps_per_half,
            samples,
        }
    }

    /// Samples (start, middle, end) of step `k` of half cycle `half_index` (any integer; even =
    /// right stance), shifted to the actual time `t_offset_s` of that half cycle's cycle.
    #[inline]
    pub fn step(&self, half_index: i64, k: usize) -> &[TimeSample] {
        let j = half_index.rem_euclid(2) as usize;
        let i = (j * self.steps_per_half + k) * 3;
        &self.samples[i..i + 3]
    }
}
