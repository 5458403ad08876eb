//! The paper's Section V study, reproduced and extended: optimal devices for ability 30/60/90 %
//! (support free), 60 % with support fixed at 30 % BW, 0 % (the paper's Table 2 case), the
//! paper's own Table 2 design through our model, sensitivity to manufacturing errors, and the
//! stability of every optimum over many cycles (optionally with a periodic objective too).

use crate::report::plot::{self, Band, Trace};
use bipop_cmaes::RestartStrategy;
use pelvic_core::case::Case;
use pelvic_core::model::device::Design;
use pelvic_core::optimize::job::{self, JobProgress, OptimizeJob, OptimizeResult};
use pelvic_core::optimize::problem::ObjectiveSpec;
use pelvic_core::sim::csv::trajectory_csv;
use pelvic_core::sim::{Outputs, RunSummary, SimContext, Simulator};
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use std::sync::atomic::AtomicBool;
use std::sync::Arc;
use std::time::Instant;

/// Evaluations per case at `--budget 1`.
pub const DEFAULT_EVALS_PER_CASE: u64 = 100_000;

/// Table 3 of the paper: tolerances (fraction) for β, x_o, y_o, z_o, k, δ, m, d_m, d_s.
pub const TABLE3_TOLERANCE: [f64; 9] = [0.02, 0.03, 0.01, 0.05, 0.04, 0.02, 0.01, 0.03, 0.02];

/// Tolerance assumed for the support force in the Monte Carlo (fraction; not in Table 3).
pub const SUPPORT_TOLERANCE: f64 = 0.01;

/// Settings of the study.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct StudyOptions {
    /// Output directory.
    pub out_dir: PathBuf,
    /// Scales the evaluation budget of every case (1 = 100 000 evaluations).
    pub budget: f64,
    /// Seed of the first case (each case adds its index).
    pub seed: u64,
    /// Also run every case with the periodic objective over `periodic_cycles` cycles.
    pub periodic: bool,
    /// Cycles of the periodic objective.
    pub periodic_cycles: usize,
    /// Cycles of the stability check.
    pub stability_cycles: usize,
    /// Monte Carlo samples of the sensitivity analysis.
    pub monte_carlo_samples: usize,
    /// Subject, gait and integrator.
    pub case: Case,
}

impl Default for StudyOptions {
    fn default() -> Self {
        StudyOptions {
            out_dir: PathBuf::from("results"),
            budget: 1.0,
            seed: 1,
            periodic: false,
            periodic_cycles: 5,
            stability_cycles: 10,
            monte_carlo_samples: 300,
            case: Case::default(),
        }
    }
}

/// One paper case.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct PaperCase {
    /// File-name label.
    pub name: String,
    /// Ability a.
    pub ability: f64,
    /// f_g pinned as a fraction of BW (None: free).
    pub support_fixed_bw: Option<f64>,
    /// The paper's support fraction found for this case (None: not reported).
    pub paper_support_bw: Option<f64>,
}

/// The paper's cases, in its order.
pub fn paper_cases() -> Vec<PaperCase> {
    let c = |name: &str, a: f64, fixed: Option<f64>, paper: Option<f64>| PaperCase {
        name: name.into(),
        ability: a,
        support_fixed_bw: fixed,
        paper_support_bw: paper,
    };
    vec![
        c("ability30_free", 0.3, None, Some(0.76)),
        c("ability60_free", 0.6, None, Some(0.52)),
        c("ability90_free", 0.9, None, Some(0.14)),
        c("ability60_support30", 0.6, Some(0.30), Some(0.30)),
        c("ability0_free", 0.0, None, Some(0.98)),
    ]
}

/// One sensitivity row: rod 1's parameter perturbed by ±tolerance.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct SensitivityRow {
    /// Parameter (`rod1.beta`, …).
    pub parameter: String,
    /// Tolerance (fraction).
    pub tolerance: f64,
    /// RMS errors ψ, θ, φ (deg) with +tolerance.
    pub plus_rms_deg: [f64; 3],
    /// With −tolerance.
    pub minus_rms_deg: [f64; 3],
    /// Whether each run diverged.
    pub diverged: [bool; 2],
}

/// Monte Carlo over all values with Table 3 tolerances.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct MonteCarlo {
    /// Samples.
    pub samples: usize,
    /// Samples that diverged within the cycle.
    pub diverged: usize,
    /// Percentiles (5, 50, 95) of the RMS error per angle (deg).
    pub rms_percentiles_deg: [[f64; 3]; 3],
    /// Largest RMS error per angle (deg).
    pub rms_max_deg: [f64; 3],
    /// The nominal design's RMS errors (deg).
    pub nominal_rms_deg: [f64; 3],
}

/// Everything the study found.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct StudyResult {
    /// Options used.
    pub options: StudyOptions,
    /// Per case (paper objective), and with the periodic objective when asked.
    pub cases: Vec<(PaperCase, OptimizeResult)>,
    /// The periodic-objective optima (same order), when asked.
    pub periodic_cases: Vec<(PaperCase, OptimizeResult)>,
    /// The paper's Table 2 design in our model at ability 0: one cycle stats and stability.
    pub table2: OptimizeResultLite,
    /// Sensitivity of the 0 % optimum to rod 1's tolerances.
    pub sensitivity: Vec<SensitivityRow>,
    /// Monte Carlo over every value.
    pub monte_carlo: MonteCarlo,
    /// Total wall time (s).
    pub wall_time_s: f64,
}

/// A design evaluated without optimizing.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct OptimizeResultLite {
    /// One cycle: objective, RMS/max (deg).
    pub one_cycle: pelvic_core::sim::CycleStats,
    /// Stability over many cycles.
    pub stability: pelvic_core::analysis::stability::Stability,
    /// Springs.
    pub springs: Vec<pelvic_core::analysis::fabrication::SpringSpec>,
    /// Fraction of the cycle in which the stance leg cannot reach the ankle.
    pub unreachable_fraction: f64,
}

/// Run `cycles` cycles from the reference start, recording the outputs at every step.
fn record_cycles(
    ctx: &Arc<SimContext>,
    design: &Design,
    ability: f64,
    cycles: usize,
) -> Result<(Simulator, Vec<Outputs>, RunSummary), String> {
    let mut sim = Simulator::new(ctx.clone(), design, ability, 0.0).map_err(|e| e.to_string())?;
    let mut rows = Vec::new();
    let summary = sim.run_cycles(cycles, Some(&mut rows));
    Ok((sim, rows, summary))
}

/// The rows of the first cycle (t ≤ T) of a recording that starts at t = 0.
fn first_cycle(rows: &[Outputs], period: f64) -> &[Outputs] {
    let n = rows.iter().take_while(|o| o.t <= period + 1e-9).count();
    &rows[..n]
}

fn traces(rows: &[Outputs], period: f64) -> (Vec<f64>, [Vec<f64>; 3], [Vec<f64>; 3]) {
    let pct: Vec<f64> = rows.iter().map(|o| 100.0 * o.t / period).collect();
    let a = [0, 1, 2].map(|j| rows.iter().map(|o| o.q[j].to_degrees()).collect::<Vec<_>>());
    let d = [0, 1, 2].map(|j| {
        rows.iter()
            .map(|o| o.q_d[j].to_degrees())
            .collect::<Vec<_>>()
    });
    (pct, a, d)
}

fn write(path: &Path, text: &str) -> Result<(), String> {
    std::fs::write(path, text).map_err(|e| format!("{}: {e}", path.display()))
}

fn figure(
    dir: &Path,
    stem: &str,
    title: &str,
    rows: &[Outputs],
    period: f64,
    band: &Band,
) -> Result<(), String> {
    let (pct, a, d) = traces(rows, period);
    let actual = Trace {
        pct: &pct,
        deg: [&a[0], &a[1], &a[2]],
    };
    let desired = Trace {
        pct: &pct,
        deg: [&d[0], &d[1], &d[2]],
    };
    plot::plot_tracking(&dir.join(stem), title, &actual, &desired, band).map_err(|e| e.to_string())
}

fn rms_of(ctx: &Arc<SimContext>, design: &Design, ability: f64) -> ([f64; 3], bool) {
    match Simulator::new(ctx.clone(), design, ability, 0.0) {
        Ok(mut s) => {
            let r = s.run_cycles(1, None);
            (r.total.rms_deg, r.failure.is_some())
        }
        Err(_) => ([f64::NAN; 3], true),
    }
}

/// Perturb `v` by fraction `f` and bring it back into the bounds and outside the keep-out.
fn perturbed(base: &Design, changes: &[(usize, f64)], bw: f64) -> Design {
    let mut v = base.to_vec();
    let n = base.rods.len();
    let (lo, hi) = Design::bounds(n, bw);
    for &(i, f) in changes {
        v[i] = (v[i] * (1.0 + f)).clamp(lo[i], hi[i]);
    }
    Design::from_slice(&v)
        .expect("same length")
        .pushed_out_of_keep_out()
}

struct SplitMix(u64);
impl SplitMix {
    fn uniform(&mut self) -> f64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        ((z ^ (z >> 31)) >> 11) as f64 / (1u64 << 53) as f64
    }
}

fn percentile(sorted: &[f64], p: f64) -> f64 {
    if sorted.is_empty() {
        return f64::NAN;
    }
    let k = ((sorted.len() - 1) as f64 * p).round() as usize;
    sorted[k]
}

/// Run the study, writing every file into `opts.out_dir`; `log` receives progress lines.
pub fn run(
    opts: &StudyOptions,
    log: &mut dyn FnMut(&str),
    progress: &mut dyn FnMut(&str, &JobProgress),
    stop: &AtomicBool,
) -> Result<StudyResult, String> {
    let t0 = Instant::now();
    let dir = &opts.out_dir;
    std::fs::create_dir_all(dir).map_err(|e| format!("{}: {e}", dir.display()))?;
    if !(opts.budget > 0.0 && opts.budget.is_finite()) {
        return Err(format!("--budget must be > 0 (got {})", opts.budget));
    }
    let ctx = opts.case.context(true).map_err(|e| e.to_string())?;
    let period = ctx.model.period();
    let bw = ctx.model.body_weight_n();
    let band = Band::embedded();
    let evals = ((DEFAULT_EVALS_PER_CASE as f64 * opts.budget).round() as u64).max(20);
    let mut cases = Vec::new();
    let mut periodic_cases = Vec::new();
    let variants: Vec<(bool, ObjectiveSpec)> = std::iter::once((false, ObjectiveSpec::default()))
        .chain(opts.periodic.then_some((
            true,
            ObjectiveSpec {
                cycles: opts.periodic_cycles,
                periodic: true,
            },
        )))
        .collect();
    for (periodic, spec) in variants {
        for (k, pc) in paper_cases().into_iter().enumerate() {
            let name = if periodic {
                format!("{}_periodic", pc.name)
            } else {
                pc.name.clone()
            };
            let mut pins = BTreeMap::new();
            if let Some(f) = pc.support_fixed_bw {
                pins.insert("f_g".to_string(), f * bw);
            }
            let job = OptimizeJob {
                name: name.clone(),
                case: opts.case.clone(),
                ability: pc.ability,
                start: "table2".into(),
                pins,
                max_evals: evals,
                seed: opts.seed + k as u64,
                objective: spec,
                restart: RestartStrategy::Bipop,
                stability_cycles: opts.stability_cycles,
                ..OptimizeJob::default()
            };
            log(&format!(
                "case {name}: ability {:.0} %, {} evaluations",
                100.0 * pc.ability,
                evals
            ));
            let res = job::run(&job, &mut |p| progress(&name, p), stop)?;
            log(&format!(
                "  objective {:.4e} (start {:.3e}); RMS {:.2}°, {:.2}°, {:.2}°; support {:.0} % BW; {:.1} s",
                res.objective, res.start_objective, res.one_cycle.rms_deg[0], res.one_cycle.rms_deg[1], res.one_cycle.rms_deg[2],
                100.0 * res.support_fraction_bw, res.wall_time_s
            ));
            write(
                &dir.join(format!("{name}.design.json")),
                &res.design.to_json(),
            )?;
            let start_values = pelvic_fmu::variables::design_start_values(&res.design, pc.ability);
            write(
                &dir.join(format!("{name}.fmu_start_values.json")),
                &serde_json::to_string_pretty(&start_values).map_err(|e| e.to_string())?,
            )?;
            write(
                &dir.join(format!("{name}.result.json")),
                &serde_json::to_string_pretty(&res).map_err(|e| e.to_string())?,
            )?;
            // One recording serves both files: the first cycle is its prefix.
            let (_, rows10, _) =
                record_cycles(&ctx, &res.design, pc.ability, opts.stability_cycles)?;
            let rows = first_cycle(&rows10, period);
            write(
                &dir.join(format!("{name}.trajectory.csv")),
                &trajectory_csv(rows),
            )?;
            write(
                &dir.join(format!(
                    "{name}.trajectory_{}cycles.csv",
                    opts.stability_cycles
                )),
                &trajectory_csv(&rows10),
            )?;
            let title = format!(
                "ability {:.0} %, support {:.0} % BW{}",
                100.0 * pc.ability,
                100.0 * res.support_fraction_bw,
                if periodic {
                    " (periodic objective)"
                } else {
                    ""
                }
            );
            figure(
                dir,
                &format!("{name}_tracking"),
                &title,
                rows,
                period,
                &band,
            )?;
            figure(
                dir,
                &format!("{name}_tracking_{}cycles", opts.stability_cycles),
                &format!("{title}, {} cycles", opts.stability_cycles),
                &rows10,
                period,
                &band,
            )?;
            let (ev, bf): (Vec<f64>, Vec<f64>) = res.history.iter().map(|h| (h[0], h[1])).unzip();
            plot::plot_convergence(
                &dir.join(format!("{name}_convergence")),
                &format!("{name}: best objective"),
                &ev,
                &bf,
            )
            .map_err(|e| e.to_string())?;
            if periodic {
                periodic_cases.push((pc, res));
            } else {
                cases.push((pc, res));
            }
        }
    }
    // The paper's own Table 2 design through our model.
    log("the paper's Table 2 design at ability 0");
    let t2 = Design::table2();
    let (sim2, rows2, one) = record_cycles(&ctx, &t2, 0.0, 1)?;
    let table2 = OptimizeResultLite {
        one_cycle: pelvic_core::sim::CycleStats {
            objective: one.objective,
            ..one.total
        },
        stability: pelvic_core::analysis::stability::analyze(&ctx, &t2, 0.0, opts.stability_cycles),
        springs: pelvic_core::analysis::fabrication::springs(&sim2, &rows2),
        unreachable_fraction: rows2.iter().filter(|o| o.reach_ratio > 1.0).count() as f64
            / rows2.len().max(1) as f64,
    };
    write(
        &dir.join("table2_paper.trajectory.csv"),
        &trajectory_csv(&rows2),
    )?;
    figure(
        dir,
        "table2_paper_tracking",
        "the paper's Table 2 design in this model (ability 0 %)",
        &rows2,
        period,
        &band,
    )?;

    // Sensitivity of the 0 % optimum (the paper's Table 3 analysis).
    log("sensitivity of the ability-0 optimum");
    let (pc0, r0) = cases
        .iter()
        .find(|(c, _)| c.ability == 0.0)
        .ok_or("no ability-0 case")?;
    let d0 = r0.design.clone();
    let sensitivity: Vec<SensitivityRow> = (0..9)
        .map(|p| {
            let tol = TABLE3_TOLERANCE[p];
            let (plus, dp) = rms_of(&ctx, &perturbed(&d0, &[(p, tol)], bw), pc0.ability);
            let (minus, dm) = rms_of(&ctx, &perturbed(&d0, &[(p, -tol)], bw), pc0.ability);
            SensitivityRow {
                parameter: Design::param_name(p, d0.rods.len()),
                tolerance: tol,
                plus_rms_deg: plus,
                minus_rms_deg: minus,
                diverged: [dp, dm],
            }
        })
        .collect();
    let mut rng = SplitMix(opts.seed ^ 0x5EED);
    let n = d0.rods.len();
    let samples: Vec<Design> = (0..opts.monte_carlo_samples)
        .map(|_| {
            let changes: Vec<(usize, f64)> = (0..Design::len_for(n))
                .map(|i| {
                    let tol = if i == 9 * n {
                        SUPPORT_TOLERANCE
                    } else {
                        TABLE3_TOLERANCE[i % 9]
                    };
                    (i, tol * (2.0 * rng.uniform() - 1.0))
                })
                .collect();
            perturbed(&d0, &changes, bw)
        })
        .collect();
    use rayon::prelude::*;
    let mc: Vec<([f64; 3], bool)> = samples
        .par_iter()
        .map(|d| rms_of(&ctx, d, pc0.ability))
        .collect();
    let nominal = rms_of(&ctx, &d0, pc0.ability).0;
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
    )
    .map_err(|e| e.to_string())?;

    let result = StudyResult {
        options: opts.clone(),
        cases,
        periodic_cases,
        table2,
        sensitivity,
        monte_carlo,
        wall_time_s: t0.elapsed().as_secs_f64(),
    };
    write(
        &dir.join("study.json"),
        &serde_json::to_string_pretty(&result).map_err(|e| e.to_string())?,
    )?;
    let doc = report(&result, bw);
    write(&dir.join("report.md"), &doc.markdown())?;
    write(&dir.join("report.html"), &doc.html())?;
    log(&format!(
        "wrote {} ({:.1} s)",
        dir.join("report.md").display(),
        result.wall_time_s
    ));
    Ok(result)
}

/// A report as blocks, rendered to Markdown and to HTML from the same content.
#[derive(Default)]
pub struct Doc {
    blocks: Vec<Block>,
}

enum Block {
    Heading(usize, String),
    Para(String),
    Table(Vec<String>, Vec<Vec<String>>),
    Image(String, String),
}

fn esc(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
}

impl Doc {
    fn h(&mut self, level: usize, s: &str) {
        self.blocks.push(Block::Heading(level, s.into()));
    }
    fn p(&mut self, s: &str) {
        self.blocks.push(Block::Para(s.into()));
    }
    fn table(&mut self, header: &[&str], rows: Vec<Vec<String>>) {
        self.blocks.push(Block::Table(
            header.iter().map(|s| s.to_string()).collect(),
            rows,
        ));
    }
    fn img(&mut self, alt: &str, src: &str) {
        self.blocks.push(Block::Image(alt.into(), src.into()));
    }
    /// Markdown text.
    pub fn markdown(&self) -> String {
        let mut s = String::new();
        for b in &self.blocks {
            match b {
                Block::Heading(l, t) => {
                    let _ = writeln!(s, "{} {t}\n", "#".repeat(*l));
                }
                Block::Para(t) => {
                    let _ = writeln!(s, "{t}\n");
                }
                Block::Table(h, rows) => {
                    let _ = writeln!(s, "| {} |", h.join(" | "));
                    let _ = writeln!(s, "|{}", "---|".repeat(h.len()));
                    for r in rows {
                        let _ = writeln!(s, "| {} |", r.join(" | "));
                    }
                    s.push('\n');
                }
                Block::Image(alt, src) => {
                    let _ = writeln!(s, "![{alt}]({src})\n");
                }
            }
        }
        s
    }
    /// A standalone HTML page.
    pub fn html(&self) -> String {
        let mut s = String::from("<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>pelvic-assist study</title>\n<style>body{font-family:sans-serif;max-width:1100px;margin:2em auto;line-height:1.4}table{border-collapse:collapse;margin:1em 0}td,th{border:1px solid #bbb;padding:3px 8px;text-align:right}th{background:#eee}img{max-width:100%}</style></head><body>\n");
        for b in &self.blocks {
            match b {
                Block::Heading(l, t) => {
                    let _ = writeln!(s, "<h{l}>{}</h{l}>", esc(t));
                }
                Block::Para(t) => {
                    let _ = writeln!(s, "<p>{}</p>", esc(t).replace("**", ""));
                }
                Block::Table(h, rows) => {
                    s.push_str("<table><tr>");
                    for c in h {
                        let _ = write!(s, "<th>{}</th>", esc(c));
                    }
                    s.push_str("</tr>\n");
                    for r in rows {
                        s.push_str("<tr>");
                        for c in r {
                            let _ = write!(s, "<td>{}</td>", esc(c));
                        }
                        s.push_str("</tr>\n");
                    }
                    s.push_str("</table>\n");
                }
                Block::Image(alt, src) => {
                    let _ = writeln!(
                        s,
                        "<figure><img src=\"{}\" alt=\"{}\"><figcaption>{}</figcaption></figure>",
                        esc(src),
                        esc(alt),
                        esc(alt)
                    );
                }
            }
        }
        s.push_str("</body></html>\n");
        s
    }
}

fn f3(v: [f64; 3]) -> String {
    format!("{:.2} / {:.2} / {:.2}", v[0], v[1], v[2])
}

fn report(r: &StudyResult, bw: f64) -> Doc {
    let o = &r.options;
    let mut d = Doc::default();
    d.h(1, "pelvic-assist: optimal passive pelvic devices (the paper's Section V, reproduced and extended)");
    d.p(&format!(
        "Subject {} kg, {} m; treadmill {} m/s, stride {} s; {} harmonics; RK4 step {} ms. Budget {} evaluations per case (--budget {}), BIPOP active CMA-ES, seed {}. Total wall time {:.1} s on {} threads.",
        o.case.mass_kg, o.case.height_m, o.case.belt_speed_m_s, o.case.stride_time_s, o.case.harmonics, o.case.max_step_s * 1e3,
        r.cases.first().map(|c| c.1.job.max_evals).unwrap_or(0), o.budget, o.seed, r.wall_time_s, rayon::current_num_threads()
    ));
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
                    format!(
                        "{:.3}{}",
                        st.spectral_radius,
                        if st.stable {
                            " stable"
                        } else if st.periodic_orbit_found {
                            " unstable"
                        } else {
                            " no orbit"
                        }
                    ),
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
    let t2 = &r.table2;
    d.h(2, "The paper's Table 2 design in this model (ability 0 %)");
    d.p(&format!(
        "Objective {:.3e}; RMS {} °, max {} °; {} of {} cycles before divergence; Floquet radius {:.3}; the stance leg cannot reach the ankle during {:.0} % of the cycle (knee reported straight). Our subject and gait data differ from the paper's, so its optimum is not optimal here.",
        t2.one_cycle.objective, f3(t2.one_cycle.rms_deg), f3(t2.one_cycle.max_deg), t2.stability.cycles_completed, t2.stability.cycles, t2.stability.spectral_radius, 100.0 * t2.unreachable_fraction
    ));
    d.img(
        "Table 2 design: tilt, obliquity, rotation over the cycle",
        "table2_paper_tracking.png",
    );
    d.h(2, "Designs (Table 2 style)");
    for (c, res) in r.cases.iter().chain(r.periodic_cases.iter()) {
        d.h(
            3,
            &format!(
                "{} (f_g = {:.1} N = {:.1} % BW)",
                res.job.name,
                res.design.f_g_n,
                100.0 * res.design.f_g_n / bw
            ),
        );
        let rows = [
            "β (rad)", "x_o (m)", "y_o (m)", "z_o (m)", "k (N/m)", "δ (m)", "m (kg)", "d_m (m)",
            "d_s (m)",
        ]
        .iter()
        .enumerate()
        .map(|(p, label)| {
            let mut row = vec![label.to_string()];
            row.extend(res.design.rods.iter().map(|rod| {
                let v = [
                    rod.beta_rad,
                    rod.x_o_m,
                    rod.y_o_m,
                    rod.z_o_m,
                    rod.k_n_per_m,
                    rod.delta_m,
                    rod.m_kg,
                    rod.d_m_m,
                    rod.d_s_m,
                ][p];
                format!("{v:.3}")
            }));
            row
        })
        .collect();
        let mut h = vec!["".to_string()];
        h.extend((1..=res.design.rods.len()).map(|i| format!("i={i}")));
        let hr: Vec<&str> = h.iter().map(String::as_str).collect();
        d.table(&hr, rows);
        d.img(
            &format!("{}: actual vs desired, healthy ±1 SD band", res.job.name),
            &format!("{}_tracking.png", res.job.name),
        );
        d.img(
            &format!("{}: {} cycles", res.job.name, o.stability_cycles),
            &format!("{}_tracking_{}cycles.png", res.job.name, o.stability_cycles),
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
        d.p(&format!("Fabrication view, {} (one cycle):", c.name));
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
    }
    d.h(
        2,
        "Sensitivity of the ability-0 % optimum (the paper's Table 3 tolerances)",
    );
    d.p(&format!("Nominal RMS {} °. Rod 1's values perturbed one at a time by ± the tolerance (values kept inside their bounds, anchors outside the keep-out):", f3(r.monte_carlo.nominal_rms_deg)));
    d.table(
        &[
            "parameter",
            "tolerance",
            "RMS +tol ψ/θ/φ (°)",
            "RMS −tol ψ/θ/φ (°)",
            "diverged",
        ],
        r.sensitivity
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
    let mc = &r.monte_carlo;
    d.p(&format!(
        "Monte Carlo: {} samples, every value uniform within ± its Table 3 tolerance (support ±{:.0} %): RMS 5th percentile {} °, median {} °, 95th percentile {} °, worst {} °; {} diverged.",
        mc.samples, 100.0 * SUPPORT_TOLERANCE, f3(mc.rms_percentiles_deg[0]), f3(mc.rms_percentiles_deg[1]), f3(mc.rms_percentiles_deg[2]), f3(mc.rms_max_deg), mc.diverged
    ));
    d.img(
        "Monte Carlo distribution of the RMS error",
        "sensitivity_monte_carlo.png",
    );
    d
}
