//! Tabulated time-only data on the canonical step grid.

use crate::model::dynamics::{Model, TimeSample};
use crate::model::kinematics::Side;
use crate::sim::context::SimContext;

/// [`TimeSample`]s of one gait cycle on the canonical grid: each half cycle (right stance from
/// 0, left stance from T/2) in `steps_per_half` equal RK4 steps, three samples per step (start,
/// middle, end). Valid for every cycle (the prescribed motion is T-periodic).
#[derive(Clone, Debug)]
pub struct GaitTable {
    /// Steps per half cycle.
    pub steps_per_half: usize,
    samples: Vec<TimeSample>,
}

/// The memory budget of one gait table (bytes): 256 MiB, a table of about 460 000 samples
/// (the default step of 7.2 ms needs 600). A finer step is not tabulated: its simulators
/// compute the same samples step by step (slower, in constant memory), so no allocation grows
/// with 1/step.
pub const GAIT_TABLE_BUDGET_BYTES: usize = 256 * 1024 * 1024;

impl GaitTable {
    /// Bytes of the table of `steps_per_half` steps per half cycle.
    pub fn bytes(steps_per_half: usize) -> usize {
        steps_per_half
            .saturating_mul(6)
            .saturating_mul(std::mem::size_of::<TimeSample>())
    }

    /// Tabulate `model` with `steps_per_half` steps per half cycle, or `None` when the table
    /// would exceed [`GAIT_TABLE_BUDGET_BYTES`] or the memory cannot be reserved.
    pub fn new(model: &Model, steps_per_half: usize) -> Option<GaitTable> {
        if Self::bytes(steps_per_half) > GAIT_TABLE_BUDGET_BYTES {
            return None;
        }
        let period = model.period();
        let half = 0.5 * period;
        let h = half / steps_per_half as f64;
        let mut samples = Vec::new();
        samples.try_reserve_exact(2 * steps_per_half * 3).ok()?;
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
        Some(GaitTable {
            steps_per_half,
            samples,
        })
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

/// The RK4 steps of one segment from `ta0_s` to `end_s` inside half cycle `half_index` (no
/// stance switch inside) and their time samples (start, middle, end): the gait table's when the
/// segment is that whole half cycle on the table's grid, else computed step by step, each
/// step's end sample reused as the next one's start. The one step grid of the simulator and of
/// its lockstep runs.
pub struct SegmentSteps<'a> {
    model: &'a Model,
    table: Option<&'a GaitTable>,
    ta0_s: f64,
    end_s: f64,
    h_s: f64,
    steps: usize,
    half_index: i64,
    side: Side,
    fly: Option<[TimeSample; 3]>,
}

/// Time tolerance of the segment boundaries (s): a time this close to a stance switch is on it.
pub const SEGMENT_TOL_S: f64 = 1e-9;

/// The segment that starts at `t_s` on the way to `t_end_s` (s), with stance switches every
/// `half_s` (T/2, exact multiples): its end (the next switch strictly after `t_s`, or `t_end_s`)
/// and its half cycle's index; `None` once `t_s` has reached `t_end_s`.
pub fn next_segment(t_s: f64, t_end_s: f64, half_s: f64) -> Option<(f64, i64)> {
    if t_s >= t_end_s - SEGMENT_TOL_S {
        return None;
    }
    let mut j = (t_s / half_s).floor() as i64 + 1;
    if (j as f64 * half_s) <= t_s + SEGMENT_TOL_S {
        j += 1;
    }
    let switch = j as f64 * half_s;
    let end = if switch < t_end_s - SEGMENT_TOL_S {
        switch
    } else {
        t_end_s
    };
    Some((end, j - 1))
}

impl<'a> SegmentSteps<'a> {
    /// The steps of `ctx`'s integrator (at most `max_step_s` each, equal) from `ta0_s` to
    /// `end_s` (s) in half cycle `half_index` (even = right stance).
    pub fn new(ctx: &'a SimContext, ta0_s: f64, end_s: f64, half_index: i64) -> Self {
        let model = &ctx.model;
        let half = 0.5 * model.period();
        let steps = SimContext::steps_for(end_s - ta0_s, ctx.config.max_step_s);
        let hs = half_index as f64 * half;
        let table = ctx.table.as_ref().filter(|tb| {
            tb.steps_per_half == steps
                && (ta0_s - hs).abs() <= 1e-12 * half
                && (end_s - (hs + half)).abs() <= 1e-12 * half
        });
        SegmentSteps {
            model,
            table,
            ta0_s,
            end_s,
            h_s: (end_s - ta0_s) / steps as f64,
            steps,
            half_index,
            side: Side::of_half_cycle(half_index),
            fly: None,
        }
    }

    /// How many steps.
    pub fn steps(&self) -> usize {
        self.steps
    }

    /// Step `k` (< [`SegmentSteps::steps`]): its start and end times (s) and its samples.
    #[inline]
    pub fn step(&mut self, k: usize) -> (f64, f64, &[TimeSample]) {
        let ta = self.ta0_s + k as f64 * self.h_s;
        let tb = if k + 1 == self.steps {
            self.end_s
        } else {
            self.ta0_s + (k + 1) as f64 * self.h_s
        };
        if let Some(table) = self.table {
            return (ta, tb, table.step(self.half_index, k));
        }
        let (model, side) = (self.model, self.side);
        let s0 = match self.fly.take() {
            Some(f) if f[2].t == ta => f[2],
            _ => model.time_sample(ta, side),
        };
        let fly = self.fly.insert([
            s0,
            model.time_sample(ta + 0.5 * (tb - ta), side),
            model.time_sample(tb, side),
        ]);
        (ta, tb, fly)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_table_beyond_its_memory_budget_is_not_built() {
        let model = Model::default_model();
        // The default step: tabulated.
        assert!(GaitTable::new(&model, 100).is_some());
        // The smallest admissible step, 1e-6 s at T = 1.44 s: 720 000 steps per half cycle,
        // 2.5 GB before; not tabulated now (the simulators compute the samples step by step).
        let steps = 720_000;
        assert!(GaitTable::bytes(steps) > GAIT_TABLE_BUDGET_BYTES);
        assert!(GaitTable::new(&model, steps).is_none());
    }
}
