//! The study's report document (`report.md`, `report.html`): what the study found, as tables
//! and figures, from its [`StudyResult`] alone (so `study.json` can be rendered again).

use pelvic_core::analysis::fabrication;
use pelvic_core::optimize::job::OptimizeResult;
use pelvic_core::quantity::RodValue;

use super::document::Doc;
use crate::results::{PaperCase, StudyResult, SUPPORT_TOLERANCE};

/// Three angles (deg) as `a / b / c` with two decimals.
fn f3(v: [f64; 3]) -> String {
    format!("{:.2} / {:.2} / {:.2}", v[0], v[1], v[2])
}

/// Which gait reference the study used, in one paragraph.
fn gait_paragraph(case: &pelvic_core::case::Case) -> String {
    let Some(src) = case.reference.as_ref().and_then(|r| r.source.as_ref()) else {
        return "Gait reference: the embedded mean of 8 healthy adults (Fukuchi 2018, treadmill at 0.6 m/s), pelvis COM shapes rescaled to slow walking (docs/MODEL.md §3); the figures' band is those subjects' ±1 SD.".into();
    };
    let residuals: Vec<String> = src
        .residual_rms
        .iter()
        .map(|(name, rms)| {
            if name.ends_with("_m") {
                format!("{name} {:.2} mm", rms * 1e3)
            } else {
                format!("{name} {:.3}°", rms.to_degrees())
            }
        })
        .collect();
    format!(
        "Gait reference: the measured trial `{}` ({}); {} stride(s) used ({}), {}; trial stride time {:.4} s and speed {:.3} m/s (used: {:.4} s, {:.3} m/s); pelvis COM {}. Fit residual per signal (RMS against the trial's mean stride, {} harmonics): {}. The figures' band is this trial's mean ± SD over its strides.",
        src.file,
        src.events,
        src.strides_s.len(),
        src.strides_s.iter().map(|s| format!("{:.3}–{:.3} s", s[0], s[1])).collect::<Vec<_>>().join(", "),
        if src.symmetric { "symmetrised (docs/MODEL.md §3)" } else { "as measured (its own left and right halves)" },
        src.stride_time_s,
        src.speed_m_s,
        case.stride_time_s,
        case.belt_speed_m_s,
        src.com,
        src.residual_harmonics,
        residuals.join(", ")
    )
}

/// The study's report: its setup, the optima (paper and periodic objectives), the paper's Table 2
/// design, every design with its figures and springs, and the sensitivity analyses; `bw_n` is the
/// body weight (N).
pub fn study_report(r: &StudyResult, bw_n: f64) -> Doc {
    study_report_with(r, bw_n, None)
}

/// [`study_report`] with the table "one device, many patients" of `subjects.json` when given.
pub fn study_report_with(
    r: &StudyResult,
    bw_n: f64,
    subjects: Option<&crate::results::StudySubjects>,
) -> Doc {
    let o = &r.options;
    let mut d = Doc::new("pelvic-assist study");
    d.h(1, "pelvic-assist: optimal passive pelvic devices (the paper's Section V, reproduced and extended)");
    d.p(&format!(
        "Subject {} kg, {} m; treadmill {} m/s, stride {} s; {} harmonics; RK4 step {} ms. Budget {} evaluations per case (--budget {}), BIPOP active CMA-ES, seed {}. Total wall time {:.1} s on {} threads.",
        o.case.mass_kg, o.case.height_m, o.case.belt_speed_m_s, o.case.stride_time_s, o.case.harmonics, o.case.max_step_s * 1e3,
        r.cases.first().map(|c| c.1.job.cmaes.max_evals).unwrap_or(0), o.budget, o.seed, r.wall_time_s, rayon::current_num_threads()
    ));
    d.p(&gait_paragraph(&o.case));
    if let Some(h) = o.search_step_s {
        d.p(&search_step_paragraph(r, h));
    }
    if let Some(not_run) = &r.interrupted {
        d.p(&format!(
            "**Interrupted (Ctrl-C).** The cases below ran (one stopped early keeps the best design found when it was stopped: `interrupted` in its result file); not run: {}.",
            if not_run.is_empty() { "nothing".to_string() } else { not_run.join(", ") }
        ));
    }
    d.p("Errors are actual − desired pelvis angles over one gait cycle from the reference start (the paper's objective), in degrees as ψ rotation / θ obliquity / φ tilt. 'Stable' means Newton's method found a periodic gait (fixed point of the cycle map) and all six Floquet multipliers lie inside the unit circle.");
    let summary = |set: &[(PaperCase, OptimizeResult)]| -> Vec<Vec<String>> {
        set.iter()
            .map(|(c, res)| {
                let st = &res.stability;
                let last = st
                    .rms_deg_per_cycle
                    .last()
                    .copied()
                    .unwrap_or([f64::NAN; 3]);
                vec![
                    c.name.clone(),
                    format!("{:.0} %", 100.0 * c.ability),
                    format!(
                        "{:.1} %{}",
                        100.0 * res.support_fraction_bw,
                        if c.support_fixed_bw.is_some() {
                            " (fixed)"
                        } else {
                            ""
                        }
                    ),
                    c.paper_support_bw
                        .map(|p| format!("{:.0} %", 100.0 * p))
                        .unwrap_or_default(),
                    format!("{:.3e}", res.one_cycle.objective),
                    f3(res.one_cycle.rms_deg),
                    f3(res.one_cycle.max_deg),
                    format!("{}/{}", st.cycles_completed, st.cycles),
                    f3(last),
                    st.floquet_words(),
                    format!("{:.1}", res.wall_time_s),
                    res.evaluations.to_string(),
                ]
            })
            .collect()
    };
    let header = [
        "case",
        "ability",
        "support f_g (BW)",
        "paper",
        "objective",
        "RMS ψ/θ/φ (°)",
        "max ψ/θ/φ (°)",
        "cycles ok",
        "RMS last cycle (°)",
        "Floquet radius",
        "time (s)",
        "evaluations",
    ];
    d.h(2, "Optima (the paper's one-cycle objective)");
    d.table(&header, summary(&r.cases));
    if !r.periodic_cases.is_empty() {
        d.h(
            2,
            &format!(
                "Optima with the periodic objective ({} cycles + cycle-to-cycle mismatch penalty)",
                o.periodic_cycles
            ),
        );
        d.table(&header, summary(&r.periodic_cases));
    }
    let stable_evals = r.stable_cases.first().map(|(_, s)| s.job.cmaes.max_evals);
    super::lasting_report::section_at(&mut d, &r.lasting, o.rho_max, stable_evals);
    throughput_section(&mut d, r);
    if let Some(s) = subjects {
        super::subjects_report::study_section(&mut d, s);
    }
    if let Some(t2) = &r.table2 {
        d.h(2, "The paper's Table 2 design in this model (ability 0 %)");
        d.p(&format!(
            "Objective {:.3e}; RMS {} °, max {} °; {} of {} cycles before divergence; Floquet radius: {}; the stance leg cannot reach the ankle during {:.0} % of the cycle (knee reported straight). Our subject and gait data differ from the paper's, so its optimum is not optimal here.",
            t2.one_cycle.objective, f3(t2.one_cycle.rms_deg), f3(t2.one_cycle.max_deg), t2.stability.cycles_completed, t2.stability.cycles, t2.stability.floquet_words(), 100.0 * t2.unreachable_fraction
        ));
        d.img(
            "Table 2 design: tilt, obliquity, rotation over the cycle",
            "table2_paper_tracking.png",
        );
    }
    let band = if o
        .case
        .reference
        .as_ref()
        .is_some_and(|r| r.source.is_some())
    {
        "the trial's"
    } else {
        "healthy"
    };
    if let Some(v) = &r.grf_validation {
        d.h(
            2,
            "Validation: the stance-leg ground reaction against the trial's force plates",
        );
        d.p(&format!(
            "The model along the trial's own reference (no device, the healthy hip torque τ_d, no support), its stance-foot ground reaction against the force plates' over the single-support phases (the other foot below the heel-strike threshold), N frame: vertical Z, fore-aft Y, mediolateral X. The force plates imply a body weight of {:.1} N ({:.1} kg; give it as --mass); the model's is {:.1} N.",
            v.measured_weight_n, v.measured_weight_n / 9.81, v.model_weight_n
        ));
        let rows = v
            .windows
            .iter()
            .map(|w| {
                vec![
                    format!(
                        "{} single support ({:.0}–{:.0} %)",
                        w.side, w.pct[0], w.pct[1]
                    ),
                    w.axis.clone(),
                    format!(
                        "{:.0} / {:.0} / {:.0}",
                        w.measured_n[0], w.measured_n[1], w.measured_n[2]
                    ),
                    format!(
                        "{:.0} / {:.0} / {:.0}",
                        w.model_n[0], w.model_n[1], w.model_n[2]
                    ),
                    format!("{:.0}", w.rms_difference_n),
                    format!("{:.2}", w.correlation),
                ]
            })
            .collect();
        d.table(
            &[
                "window",
                "axis",
                "measured mean / min / max (N)",
                "model mean / min / max (N)",
                "RMS difference (N)",
                "correlation (shape)",
            ],
            rows,
        );
        d.img(
            "Stance-foot vertical ground reaction: model against the force plates",
            "ground_reaction.png",
        );
        d.p("What a single-support, prescribed-COM model can reproduce: the vertical force, whose mean is the body weight and whose shape (the two peaks and the mid-stance dip) is the prescribed vertical acceleration of the pelvis COM; its peaks are those of the pelvis alone, so they follow the trial's when the upper body moves with the pelvis. What it cannot: the load transfer of double support (the model switches legs at once at the half cycle, so the phases outside the windows above are not comparable); heel-strike transients and the foot's roll-over (no foot, an ankle pinned to the belt); the fore-aft braking and propulsion and the mediolateral force, which depend on the whole body's momentum, while the model prescribes only the pelvis COM and, by default, counts the upper body (more than half the mass) by its weight alone (`--upper-body-inertia` adds its inertial force −m_u·a_G, which on this trial raises the fore-aft correlation from about −0.2 to 0.6).");
    }
    d.h(2, "Designs (Table 2 style)");
    for (_, res) in r
        .cases
        .iter()
        .chain(r.periodic_cases.iter())
        .chain(r.stable_cases.iter())
    {
        d.h(
            3,
            &format!(
                "{} (f_g = {:.1} N = {:.1} % BW)",
                res.job.name,
                res.design.f_g_n,
                100.0 * res.design.f_g_n / bw_n
            ),
        );
        // The damper row only for a design that has dampers.
        let values: &[RodValue] = if res.design.has_dampers() {
            &RodValue::ALL
        } else {
            &RodValue::PAPER
        };
        let rows = values
            .iter()
            .map(|&v| {
                let mut row = vec![v.quantity().label()];
                row.extend(
                    res.design
                        .rods
                        .iter()
                        .map(|rod| format!("{:.3}", rod.get(v))),
                );
                row
            })
            .collect();
        let mut h = vec!["".to_string()];
        h.extend((1..=res.design.rods.len()).map(|i| format!("i={i}")));
        let hr: Vec<&str> = h.iter().map(String::as_str).collect();
        d.table(&hr, rows);
        d.img(
            &format!("{}: actual vs desired, {band} ±1 SD band", res.job.name),
            &format!("{}_tracking.png", res.job.name),
        );
        d.img(
            &format!("{}: {} cycles", res.job.name, o.stability_cycles),
            &format!("{}_tracking_{}cycles.png", res.job.name, o.stability_cycles),
        );
        d.img(
            &format!(
                "{}: the optimizer's best objective against evaluations",
                res.job.name
            ),
            &format!("{}_convergence.png", res.job.name),
        );
        let springs: Vec<Vec<String>> = res
            .springs
            .iter()
            .map(|s| {
                vec![
                    s.rod.to_string(),
                    format!("{:.1}", s.k_n_per_m),
                    format!("{:.3}", s.unstretched_length_m),
                    if s.needs_pulley {
                        "yes".into()
                    } else {
                        "no".into()
                    },
                    if s.ever_pushes {
                        "yes".into()
                    } else {
                        "no".into()
                    },
                    format!("{:.3} – {:.3}", s.length_range_m[0], s.length_range_m[1]),
                    format!("{:.1} – {:.1}", s.tension_range_n[0], s.tension_range_n[1]),
                    format!("{:.1}", s.peak_force_n),
                ]
            })
            .collect();
        d.p(&format!(
            "Fabrication view, {} (one cycle from the reference start):",
            res.job.name
        ));
        d.table(
            &[
                "rod",
                "k (N/m)",
                "L0 (m)",
                "pulley (L0 < 0)",
                "pushes",
                "length range (m)",
                "tension range (N)",
                "peak force (N)",
            ],
            springs,
        );
        if !res.dampers.is_empty() {
            let rows = res
                .dampers
                .iter()
                .map(|x| {
                    vec![
                        x.rod.to_string(),
                        format!("{:.1}", x.c_n_s_per_m),
                        format!("{:.1}", x.peak_force_n),
                        format!("{:.3}", x.peak_speed_m_s),
                        format!("{:.2}", x.mean_power_w),
                    ]
                })
                .collect();
            d.p(&format!(
                "Dampers, {} (one cycle from the reference start; total mean dissipated power {:.2} W):",
                res.job.name,
                fabrication::total_damper_power_w(&res.dampers)
            ));
            d.table(
                &[
                    "rod",
                    "c (N·s/m)",
                    "peak force (N)",
                    "peak speed (m/s)",
                    "mean power c·L̇² (W)",
                ],
                rows,
            );
        }
    }
    if let (Some(sensitivity), Some(mc)) = (&r.sensitivity, &r.monte_carlo) {
        d.h(
            2,
            "Sensitivity of the ability-0 % optimum (the paper's Table 3 tolerances)",
        );
        d.p(&format!("Nominal RMS {} °. Rod 1's values perturbed one at a time by ± the tolerance (values kept inside their bounds, anchors outside the keep-out):", f3(mc.nominal_rms_deg)));
        d.table(
            &[
                "parameter",
                "tolerance",
                "RMS +tol ψ/θ/φ (°)",
                "RMS −tol ψ/θ/φ (°)",
                "diverged",
            ],
            sensitivity
                .iter()
                .map(|s| {
                    vec![
                        s.parameter.clone(),
                        format!("{:.0} %", 100.0 * s.tolerance),
                        f3(s.plus_rms_deg),
                        f3(s.minus_rms_deg),
                        format!("{:?}", s.diverged),
                    ]
                })
                .collect(),
        );
        d.p(&format!(
            "Monte Carlo: {} samples, every value uniform within ± its Table 3 tolerance (support ±{:.0} %): RMS 5th percentile {} °, median {} °, 95th percentile {} °, worst {} °; {} diverged.",
            mc.samples, 100.0 * SUPPORT_TOLERANCE, f3(mc.rms_percentiles_deg[0]), f3(mc.rms_percentiles_deg[1]), f3(mc.rms_percentiles_deg[2]), f3(mc.rms_max_deg), mc.diverged
        ));
        d.img(
            "Monte Carlo distribution of the RMS error",
            "sensitivity_monte_carlo.png",
        );
    }
    d
}

/// Evaluations per second of each objective's jobs (all their evaluations over all their
/// optimizing wall time, on this study's threads).
/// The study's optimization jobs by objective, in the order they ran: `paper`, `periodic`,
/// `stable` and `stable + dampers` (the report's throughput table and the README's timing line).
pub fn jobs_by_objective(r: &StudyResult) -> [(&'static str, Vec<&OptimizeResult>); 4] {
    let stable = |dampers: bool| {
        r.stable_cases
            .iter()
            .map(|(_, s)| s)
            .filter(|s| s.job.dampers == dampers)
            .collect()
    };
    [
        ("paper", r.cases.iter().map(|(_, s)| s).collect()),
        (
            "periodic",
            r.periodic_cases.iter().map(|(_, s)| s).collect(),
        ),
        ("stable", stable(false)),
        ("stable + dampers", stable(true)),
    ]
}

/// Evaluations per second of a set of jobs: their evaluations over their wall time (`None`
/// without wall time).
pub fn evaluations_per_second(jobs: &[&OptimizeResult]) -> Option<f64> {
    let evals: u64 = jobs.iter().map(|s| s.evaluations).sum();
    let wall: f64 = jobs.iter().map(|s| s.wall_time_s).sum();
    (wall > 0.0).then(|| evals as f64 / wall)
}

fn throughput_section(d: &mut Doc, r: &StudyResult) {
    let groups = jobs_by_objective(r);
    let rows: Vec<Vec<String>> = groups
        .iter()
        .filter(|(_, jobs)| !jobs.is_empty())
        .map(|(name, jobs)| {
            let evals: u64 = jobs.iter().map(|s| s.evaluations).sum();
            let wall: f64 = jobs.iter().map(|s| s.wall_time_s).sum();
            vec![
                name.to_string(),
                jobs.len().to_string(),
                evals.to_string(),
                format!("{wall:.1}"),
                evaluations_per_second(jobs).map_or("–".into(), |v| format!("{v:.0}")),
            ]
        })
        .collect();
    if rows.is_empty() {
        return;
    }
    d.h(2, "Optimizer throughput");
    d.table(
        &[
            "objective",
            "jobs",
            "evaluations",
            "wall time (s)",
            "evaluations per second",
        ],
        rows,
    );
}

/// The study's search step `h` (s) in words: the ladder, the share of each job's evaluations
/// run at each of its steps (their range over the jobs), and that every number is the case's
/// step's.
fn search_step_paragraph(r: &StudyResult, h: f64) -> String {
    let o = &r.options;
    let reports: Vec<&pelvic_core::optimize::job::SearchReport> =
        [&r.cases, &r.periodic_cases, &r.stable_cases]
            .into_iter()
            .flat_map(|set| set.iter().filter_map(|(_, res)| res.search.as_ref()))
            .collect();
    let range = |v: &[f64]| {
        let (lo, hi) = v
            .iter()
            .fold((1.0f64, 0.0f64), |(a, b), &x| (a.min(x), b.max(x)));
        let (lo, hi) = (format!("{:.0}", 100.0 * lo), format!("{:.0}", 100.0 * hi));
        if lo == hi {
            format!("{hi} %")
        } else {
            format!("{lo}–{hi} %")
        }
    };
    let ladder = pelvic_core::optimize::job::search_ladder_s(h, o.case.max_step_s);
    let shares = if reports.is_empty() {
        "no job ran".to_string()
    } else {
        let mut parts = vec![format!(
            "{} of each job's evaluations at one of them",
            range(
                &reports
                    .iter()
                    .map(|s| s.share_at_search_step)
                    .collect::<Vec<_>>()
            )
        )];
        if ladder.len() > 1 {
            for (i, step) in ladder.iter().enumerate() {
                let v: Vec<f64> = reports
                    .iter()
                    .filter_map(|s| s.steps.get(i).map(|l| l.share))
                    .collect();
                if !v.is_empty() {
                    parts.push(format!("{} at {:.1} ms", range(&v), step * 1e3));
                }
            }
        }
        parts.join("; ")
    };
    let steps: Vec<String> = ladder.iter().map(|s| format!("{:.1}", s * 1e3)).collect();
    format!(
        "Search step {:.1} ms (`--search-step`; by default three case steps, `--no-search-step` for none; docs/MODEL.md \"Search step\"): each optimizer ran each candidate at the largest of the steps {} ms whose RK4 resolves its fastest linear mode ({}), the others at the case's {:.1} ms. Every optimum is scored again at the case's step, and every number below is the case's step's (the convergence figures show the search's own scores).",
        h * 1e3,
        steps.join(", "),
        shares,
        o.case.max_step_s * 1e3
    )
}
