//! What a finished sweep found: one row per job (`summary.csv`), and per ability the mean ± SD
//! across subjects of each subject's best seed (lowest objective): support, RMS errors and the
//! Floquet radius ρ.

use std::fmt::Write as _;

use pelvic_core::analysis::fabrication::total_damper_power_w;
use pelvic_core::optimize::job::OptimizeResult;
use pelvic_core::quantity::{ABILITY, ANGLE_IDS, SUPPORT_FORCE};

use super::spec::{Plan, PlannedJob};

/// Mean and sample standard deviation (n − 1; 0 for fewer than two values) of `n` values.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MeanSd {
    /// Mean (0 when `n` = 0).
    pub mean: f64,
    /// Sample standard deviation.
    pub sd: f64,
    /// Values.
    pub n: usize,
}

impl MeanSd {
    /// Of the finite values of `v`.
    pub fn of(v: impl IntoIterator<Item = f64>) -> MeanSd {
        let v: Vec<f64> = v.into_iter().filter(|x| x.is_finite()).collect();
        let n = v.len();
        if n == 0 {
            return MeanSd {
                mean: 0.0,
                sd: 0.0,
                n,
            };
        }
        let mean = v.iter().sum::<f64>() / n as f64;
        let sd = if n > 1 {
            (v.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / (n - 1) as f64).sqrt()
        } else {
            0.0
        };
        MeanSd { mean, sd, n }
    }
}

/// The Floquet radius of a result, `None` when no periodic orbit was found.
pub fn rho(r: &OptimizeResult) -> Option<f64> {
    r.stability.floquet_radius()
}

/// A job with its result.
pub type Done<'a> = (&'a PlannedJob, &'a OptimizeResult);

/// The best seed (lowest objective) of `subject` at `ability` and `rods` rods, if any ran.
fn best_seed<'a>(done: &[Done<'a>], subject: &str, rods: usize, ability: f64) -> Option<Done<'a>> {
    done.iter()
        .filter(|(j, _)| j.subject == subject && j.rods == rods && j.ability == ability)
        .min_by(|x, y| x.1.objective.total_cmp(&y.1.objective))
        .copied()
}

/// Per subject (plan order) and ability (plan order): the best seed's result, if any ran. A
/// sweep with a rods axis compares seeds of one rod count only: its first.
pub fn best_seeds<'a>(plan: &Plan, done: &[Done<'a>]) -> Vec<Vec<Option<Done<'a>>>> {
    let rods = plan
        .rods
        .first()
        .copied()
        .or_else(|| plan.jobs.first().map(|j| j.rods))
        .unwrap_or(0);
    plan.subjects
        .iter()
        .map(|s| {
            plan.abilities
                .iter()
                .map(|&a| best_seed(done, &s.label, rods, a))
                .collect()
        })
        .collect()
}

/// The RMS of the three angles together, √((ψ² + θ² + φ²)/3) (degrees), of per-angle RMS.
pub fn combined_rms_deg(rms_deg: [f64; 3]) -> f64 {
    (rms_deg.iter().map(|r| r * r).sum::<f64>() / 3.0).sqrt()
}

/// The RMS errors over the last cycle of a result's stability run (degrees): on the gait it
/// settles to when stable; `None` when the run did not complete its cycles.
pub fn last_cycle_rms_deg(r: &OptimizeResult) -> Option<[f64; 3]> {
    (r.stability.cycles_completed == r.stability.cycles)
        .then(|| r.stability.rms_deg_per_cycle.last().copied())
        .flatten()
}

/// One (rod count, ability) cell of a sweep with a rods axis: across subjects (each at its
/// best seed), mean ± SD.
#[derive(Clone, Debug)]
pub struct RodStats {
    /// Rods of the design.
    pub rods: usize,
    /// Pelvic ability.
    pub ability: f64,
    /// Jobs of the cell with a result (every subject and seed).
    pub jobs_done: usize,
    /// Jobs of the cell in the plan.
    pub jobs: usize,
    /// Support f_g as a fraction of body weight.
    pub support_bw: MeanSd,
    /// One-cycle RMS errors ψ, θ, φ from the reference start (degrees).
    pub rms_deg: [MeanSd; 3],
    /// [`combined_rms_deg`] of the one-cycle errors (degrees).
    pub rms_combined_deg: MeanSd,
    /// [`combined_rms_deg`] over the last cycle of the stability run (degrees).
    pub rms_last_cycle_deg: MeanSd,
    /// Floquet radius ρ, over the subjects whose optimum has a periodic orbit.
    pub rho: MeanSd,
    /// Mean power dissipated by the dampers over one cycle from the reference start (W).
    pub damper_power_w: MeanSd,
    /// The objective each subject's best seed reached.
    pub objective: MeanSd,
    /// Subjects whose optimum is a stable periodic gait.
    pub stable: usize,
    /// Seeds (of every subject) whose optimum is a stable periodic gait.
    pub stable_seeds: usize,
}

/// Per rod count (plan order) and ability (plan order) of a sweep with a rods axis (empty
/// without one).
pub fn rod_stats(plan: &Plan, done: &[Done]) -> Vec<RodStats> {
    let mut out = Vec::new();
    for &n in &plan.rods {
        for &a in &plan.abilities {
            let cell = |j: &PlannedJob| j.rods == n && j.ability == a;
            let all: Vec<&OptimizeResult> =
                done.iter().filter(|(j, _)| cell(j)).map(|d| d.1).collect();
            let best: Vec<&OptimizeResult> = plan
                .subjects
                .iter()
                .filter_map(|s| best_seed(done, &s.label, n, a).map(|d| d.1))
                .collect();
            let of = |f: &dyn Fn(&OptimizeResult) -> Option<f64>| {
                MeanSd::of(best.iter().filter_map(|r| f(r)))
            };
            out.push(RodStats {
                rods: n,
                ability: a,
                jobs_done: all.len(),
                jobs: plan.jobs.iter().filter(|j| cell(j)).count(),
                support_bw: of(&|r| Some(r.support_fraction_bw)),
                rms_deg: [0, 1, 2].map(|i| of(&|r| Some(r.one_cycle.rms_deg[i]))),
                rms_combined_deg: of(&|r| Some(combined_rms_deg(r.one_cycle.rms_deg))),
                rms_last_cycle_deg: of(&|r| last_cycle_rms_deg(r).map(combined_rms_deg)),
                rho: of(&|r| rho(r)),
                damper_power_w: of(&|r| Some(total_damper_power_w(&r.dampers))),
                objective: of(&|r| Some(r.objective)),
                stable: best.iter().filter(|r| r.stability.stable).count(),
                stable_seeds: all.iter().filter(|r| r.stability.stable).count(),
            });
        }
    }
    out
}

/// One ability's statistics across subjects (each at its best seed).
#[derive(Clone, Debug)]
pub struct AbilityStats {
    /// Pelvic ability.
    pub ability: f64,
    /// Support f_g as a fraction of body weight.
    pub support_bw: MeanSd,
    /// One-cycle RMS errors ψ, θ, φ (degrees).
    pub rms_deg: [MeanSd; 3],
    /// Floquet radius ρ, over the subjects whose optimum has a periodic orbit.
    pub rho: MeanSd,
    /// Subjects whose optimum is a stable periodic gait.
    pub stable: usize,
    /// Largest spread (max − min) of the support across seeds of one subject (fraction of BW).
    pub seed_spread_bw: f64,
}

/// The statistics of every ability, in plan order.
pub fn ability_stats(plan: &Plan, done: &[Done]) -> Vec<AbilityStats> {
    let best = best_seeds(plan, done);
    plan.abilities
        .iter()
        .enumerate()
        .map(|(k, &a)| {
            let at: Vec<&OptimizeResult> =
                best.iter().filter_map(|row| row[k].map(|d| d.1)).collect();
            let seed_spread_bw = plan
                .subjects
                .iter()
                .map(|s| {
                    let v: Vec<f64> = done
                        .iter()
                        .filter(|(j, _)| j.subject == s.label && j.ability == a)
                        .map(|(_, r)| r.support_fraction_bw)
                        .collect();
                    let hi = v.iter().copied().fold(f64::NEG_INFINITY, f64::max);
                    let lo = v.iter().copied().fold(f64::INFINITY, f64::min);
                    if v.is_empty() {
                        0.0
                    } else {
                        hi - lo
                    }
                })
                .fold(0.0, f64::max);
            AbilityStats {
                ability: a,
                support_bw: MeanSd::of(at.iter().map(|r| r.support_fraction_bw)),
                rms_deg: [0, 1, 2].map(|i| MeanSd::of(at.iter().map(|r| r.one_cycle.rms_deg[i]))),
                rho: MeanSd::of(at.iter().filter_map(|r| rho(r))),
                stable: at.iter().filter(|r| r.stability.stable).count(),
                seed_spread_bw,
            }
        })
        .collect()
}

/// A CSV cell of `v`: empty when it is not finite (never `NaN` in a file).
fn cell(v: f64) -> String {
    if v.is_finite() {
        v.to_string()
    } else {
        String::new()
    }
}

/// `summary.csv`: one row per job with a result, in plan order. Column names derive from the
/// quantities (`ability`, `f_g_N`) and the result's fields; ρ is empty without a periodic orbit,
/// and so is any value that is not finite. `rods` is the job's rod count and `damper_power_W`
/// the dampers' mean dissipated power over one cycle from the reference start. With
/// `check_subjects`, four more: subjects stable, subjects checked, the worst ρ (empty when a
/// subject has no gait) and the worst RMS.
pub fn summary_csv(plan: &Plan, done: &[Done]) -> String {
    // The best seed of the job's own subject, rod count and ability.
    let is_best = |j: &PlannedJob| {
        best_seed(done, &j.subject, j.rods, j.ability).is_some_and(|b| b.0.hash == j.hash)
    };
    let mut s = String::new();
    let _ = write!(
        s,
        "job,hash,subject,{},seed,best_seed,{},support_fraction_bw,objective",
        ABILITY.json_key(),
        SUPPORT_FORCE.json_key()
    );
    for a in ANGLE_IDS {
        let _ = write!(s, ",rms_{a}_deg");
    }
    s.push_str(",cycles_completed,stability_cycles,spectral_radius,stable,evaluations,wall_time_s,rods,damper_power_W");
    // The per-subject check's columns, when a job of the sweep asked for it (`check_subjects`).
    let checked = done.iter().any(|(_, r)| r.subjects.is_some());
    if checked {
        s.push_str(",subjects_stable,subjects_checked,subjects_worst_rho,subjects_worst_rms_deg");
    }
    s.push('\n');
    for j in &plan.jobs {
        let Some((_, r)) = done.iter().find(|(d, _)| d.hash == j.hash) else {
            continue;
        };
        let _ = write!(
            s,
            "{},{},{},{},{},{},{},{},{}",
            j.job.name,
            j.hash,
            j.subject,
            j.ability,
            j.seed,
            is_best(j),
            cell(r.design.f_g_n),
            cell(r.support_fraction_bw),
            if r.objective.is_finite() {
                format!("{:e}", r.objective)
            } else {
                String::new()
            }
        );
        for v in r.one_cycle.rms_deg {
            let _ = write!(s, ",{}", cell(v));
        }
        let _ = write!(
            s,
            ",{},{},{},{},{},{},{},{}",
            r.stability.cycles_completed,
            r.stability.cycles,
            rho(r).map(cell).unwrap_or_default(),
            r.stability.stable,
            r.evaluations,
            cell(r.wall_time_s),
            j.rods,
            cell(total_damper_power_w(&r.dampers))
        );
        if checked {
            // Empty cells: not checked, or no ρ (a subject without a gait) / RMS to give.
            let _ = match &r.subjects {
                Some(c) => write!(
                    s,
                    ",{},{},{},{}",
                    c.stable_count,
                    c.rows.len(),
                    c.worst_rho.map(cell).unwrap_or_default(),
                    c.worst_rms_deg.map(cell).unwrap_or_default()
                ),
                None => write!(s, ",,,,"),
            };
        }
        s.push('\n');
    }
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn mean_and_sample_sd() {
        let m = MeanSd::of([2.0, 4.0, 4.0, 4.0, 5.0, 5.0, 7.0, 9.0]);
        assert_eq!(m.mean, 5.0);
        // Σ(x − 5)² = 32, n − 1 = 7.
        assert!((m.sd - (32.0f64 / 7.0).sqrt()).abs() < 1e-15);
        assert_eq!(MeanSd::of([3.0, f64::NAN]).sd, 0.0);
        assert_eq!(MeanSd::of([]).n, 0);
    }
}
