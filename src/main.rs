//! `pelvic-assist`: simulate a design, optimize one, run the paper's study, build the FMU.

use bipop_cmaes::RestartStrategy;
use clap::{Args, Parser, Subcommand};
use pelvic_assist::study::{self, StudyOptions};
use pelvic_core::case::Case;
use pelvic_core::model::Design;
use pelvic_core::optimize::job::{self, JobProgress, OptimizeJob};
use pelvic_core::optimize::problem::ObjectiveSpec;
use pelvic_core::sim::csv::trajectory_csv;
use pelvic_core::sim::{Simulator, Status};
use std::collections::BTreeMap;
use std::path::PathBuf;
use std::process::ExitCode;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::Arc;
use std::time::Instant;

#[derive(Parser)]
#[command(
    name = "pelvic-assist",
    version,
    about = "Passive pelvic assist devices: simulate, optimize, study, FMU"
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

/// Subject, gait and integrator settings shared by the subcommands.
#[derive(Args, Clone, Debug)]
struct CaseArgs {
    /// Body mass (kg).
    #[arg(long, default_value_t = 70.0)]
    mass: f64,
    /// Body height (m).
    #[arg(long, default_value_t = 1.74)]
    height: f64,
    /// Treadmill speed (m/s).
    #[arg(long, default_value_t = 0.6)]
    speed: f64,
    /// Stride time (s).
    #[arg(long, default_value_t = 1.44)]
    stride_time: f64,
    /// Harmonics of the prescribed gait signals.
    #[arg(long, default_value_t = 8)]
    harmonics: usize,
    /// Largest integrator step (s).
    #[arg(long, default_value_t = 0.0072)]
    step: f64,
    /// Divergence limit (degrees).
    #[arg(long, default_value_t = 60.0)]
    divergence_limit: f64,
    /// Add the upper body's inertial force at the pelvis COM (default: weight only).
    #[arg(long)]
    upper_body_inertia: bool,
}

impl CaseArgs {
    fn case(&self) -> Case {
        Case {
            mass_kg: self.mass,
            height_m: self.height,
            belt_speed_m_s: self.speed,
            stride_time_s: self.stride_time,
            harmonics: self.harmonics,
            max_step_s: self.step,
            divergence_limit_deg: self.divergence_limit,
            upper_body_inertia: self.upper_body_inertia,
            ..Case::default()
        }
    }
}

#[derive(Subcommand)]
enum Command {
    /// Simulate one design and write its trajectory as CSV.
    Simulate {
        /// A preset (`table2`, `none`) or a design JSON file (also an optimizer result file).
        #[arg(long, default_value = "table2")]
        design: String,
        /// Pelvic ability a ∈ [0, 1]: the patient's hip torque is a·τ_d.
        #[arg(long, default_value_t = 0.0)]
        ability: f64,
        /// Body-weight support f_g (N); overrides the design's.
        #[arg(long)]
        support: Option<f64>,
        /// Gait cycles to simulate.
        #[arg(long, default_value_t = 1)]
        cycles: usize,
        /// Trajectory CSV to write (seconds, radians, N, N·m, m).
        #[arg(long)]
        out: Option<String>,
        #[command(flatten)]
        case: CaseArgs,
    },
    /// Optimize a design (CMA-ES); writes a JSON result (design, objective, errors, budget).
    Optimize {
        #[command(flatten)]
        args: OptimizeArgs,
        #[command(flatten)]
        case: CaseArgs,
    },
    /// Package the FMU from the cdylib built beside this executable (`cargo build --release`
    /// builds both); `cargo run --release --bin fmu_build` also builds it first.
    Fmu {
        /// Where to write the FMU.
        #[arg(long, default_value = "target/fmu/PelvicAssist.fmu")]
        out: PathBuf,
    },
    /// The paper's study (the main job): every case, figures, report.md/html in --out.
    Study {
        /// Output directory.
        #[arg(long, default_value = "results")]
        out: PathBuf,
        /// Scale of the evaluation budget (1 = 100 000 evaluations per case).
        #[arg(long, default_value_t = 1.0)]
        budget: f64,
        /// Seed.
        #[arg(long, default_value_t = 1)]
        seed: u64,
        /// Also run every case with the periodic objective.
        #[arg(long)]
        periodic: bool,
        /// Cycles of the periodic objective.
        #[arg(long, default_value_t = 5)]
        periodic_cycles: usize,
        /// Monte Carlo samples of the sensitivity analysis.
        #[arg(long, default_value_t = 300)]
        monte_carlo: usize,
        /// No progress bars.
        #[arg(long)]
        quiet: bool,
        #[command(flatten)]
        case: CaseArgs,
    },
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    let res = match cli.command {
        Command::Simulate {
            design,
            ability,
            support,
            cycles,
            out,
            case,
        } => simulate(
            &design,
            ability,
            support,
            cycles,
            out.as_deref(),
            &case.case(),
        ),
        Command::Optimize { args, case } => optimize(args, &case),
        Command::Fmu { out } => package_fmu(&out),
        Command::Study {
            out,
            budget,
            seed,
            periodic,
            periodic_cycles,
            monte_carlo,
            quiet,
            case,
        } => {
            let opts = StudyOptions {
                out_dir: out,
                budget,
                seed,
                periodic,
                periodic_cycles,
                monte_carlo_samples: monte_carlo,
                case: case.case(),
                ..StudyOptions::default()
            };
            run_study(&opts, quiet)
        }
    };
    match res {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {e}");
            ExitCode::FAILURE
        }
    }
}

fn simulate(
    design: &str,
    ability: f64,
    support: Option<f64>,
    cycles: usize,
    out: Option<&str>,
    case: &Case,
) -> Result<(), String> {
    let mut design = Design::load(design)?;
    if let Some(f) = support {
        design.f_g_n = f;
    }
    if cycles == 0 {
        return Err("--cycles must be at least 1".into());
    }
    let ctx = case.context(true).map_err(|e| e.to_string())?;
    // Timed run: the simulation alone, as the optimizer runs it.
    let mut sim = Simulator::new(ctx.clone(), &design, ability, 0.0).map_err(|e| e.to_string())?;
    let t = Instant::now();
    let summary = sim.run_cycles(cycles, None);
    let wall = t.elapsed();
    println!(
        "design: {} rods, f_g = {:.1} N ({:.1} % BW), ability {:.0} %",
        design.rods.len(),
        design.f_g_n,
        100.0 * design.f_g_n / ctx.model.body_weight_n(),
        100.0 * ability
    );
    println!(
        "objective (per cycle, MODEL.md §6): {:.6e}",
        summary.objective
    );
    let t3 = |v: [f64; 3]| format!("psi {:.3}°, theta {:.3}°, phi {:.3}°", v[0], v[1], v[2]);
    println!("RMS error: {}", t3(summary.total.rms_deg));
    println!("max error: {}", t3(summary.total.max_deg));
    if summary.per_cycle.len() > 1 {
        for (i, c) in summary.per_cycle.iter().enumerate() {
            println!("  cycle {:>2}: RMS {}", i + 1, t3(c.rms_deg));
        }
    }
    match &summary.failure {
        None => println!(
            "finished {} cycle(s) ({:.3} s simulated)",
            cycles, summary.duration_s
        ),
        Some(Status::Diverged { time_s, message } | Status::Collapsed { time_s, message }) => {
            println!("STOPPED at t = {time_s:.4} s: {message}")
        }
        Some(Status::Running) => {}
    }
    println!(
        "simulation wall time: {:.3} ms ({} RK4 steps)",
        wall.as_secs_f64() * 1e3,
        sim.steps()
    );
    if let Some(path) = out {
        let mut sim = Simulator::new(ctx, &design, ability, 0.0).map_err(|e| e.to_string())?;
        let mut rows = Vec::new();
        sim.run_cycles(cycles, Some(&mut rows));
        let unreachable = rows.iter().filter(|o| o.reach_ratio > 1.0).count();
        if unreachable > 0 {
            println!(
                "warning: the stance leg cannot reach the ankle in {:.1} % of the samples (knee reported straight; see reach_ratio)",
                100.0 * unreachable as f64 / rows.len() as f64
            );
        }
        std::fs::write(path, trajectory_csv(&rows)).map_err(|e| format!("{path}: {e}"))?;
        println!("wrote {path} ({} rows)", rows.len());
    }
    Ok(())
}

/// Options of `optimize` (each overrides the job file's field).
#[derive(Args, Clone, Debug)]
struct OptimizeArgs {
    /// A JSON job file (see `OptimizeJob`); the options below override its fields (its `case`
    /// replaces the subject/gait options).
    #[arg(long)]
    job: Option<PathBuf>,
    /// Pelvic ability a ∈ [0, 1].
    #[arg(long)]
    ability: Option<f64>,
    /// Pin a design value: NAME=VALUE in SI units (e.g. f_g=206, rod1.k=100); repeatable.
    #[arg(long = "pin", value_name = "NAME=VALUE")]
    pins: Vec<String>,
    /// A JSON file of pinned values: {"f_g": 206.0, "rod1.k": 100.0}.
    #[arg(long)]
    pins_file: Option<PathBuf>,
    /// Exact evaluation budget.
    #[arg(long)]
    evals: Option<u64>,
    /// Random seed.
    #[arg(long)]
    seed: Option<u64>,
    /// Start design: preset or JSON file.
    #[arg(long)]
    start: Option<String>,
    /// Cycles per evaluation (the paper: 1).
    #[arg(long)]
    cycles: Option<usize>,
    /// Add the cycle-to-cycle mismatch penalty (a periodic gait).
    #[arg(long)]
    periodic: bool,
    /// Restart strategy: none, ipop, bipop.
    #[arg(long)]
    restart: Option<String>,
    /// Result JSON to write.
    #[arg(long, default_value = "optimum.json")]
    out: PathBuf,
    /// No progress bar.
    #[arg(long)]
    quiet: bool,
}

/// Ctrl-C sets the flag; the optimizer stops after the current generation, keeping its best.
fn stop_flag() -> Arc<AtomicBool> {
    let flag = Arc::new(AtomicBool::new(false));
    let f = flag.clone();
    // A second handler (a second study phase) cannot be installed: keep the first.
    let _ = ctrlc::set_handler(move || f.store(true, Ordering::Relaxed));
    flag
}

fn progress_bar(quiet: bool, total: u64, label: &str) -> indicatif::ProgressBar {
    if quiet {
        return indicatif::ProgressBar::hidden();
    }
    let pb = indicatif::ProgressBar::new(total);
    pb.set_style(
        indicatif::ProgressStyle::with_template(
            "{prefix:>20} [{elapsed_precise}<{eta_precise}] {bar:30} {pos}/{len} evals  {msg}",
        )
        .expect("valid template"),
    );
    pb.set_prefix(label.to_string());
    pb
}

fn show(pb: &indicatif::ProgressBar, p: &JobProgress) {
    pb.set_length(p.max_evals);
    pb.set_position(p.evaluations);
    pb.set_message(format!(
        "gen {} run {} best {:.3e}  RMS {:.2}°/{:.2}°/{:.2}°",
        p.generation,
        p.restart,
        p.best_objective,
        p.best_rms_deg[0],
        p.best_rms_deg[1],
        p.best_rms_deg[2]
    ));
}

fn optimize(a: OptimizeArgs, case: &CaseArgs) -> Result<(), String> {
    let mut job = match &a.job {
        Some(path) => {
            let text =
                std::fs::read_to_string(path).map_err(|e| format!("{}: {e}", path.display()))?;
            serde_json::from_str::<OptimizeJob>(&text)
                .map_err(|e| format!("{}: {e}", path.display()))?
        }
        None => OptimizeJob {
            case: case.case(),
            ..OptimizeJob::default()
        },
    };
    if let Some(v) = a.ability {
        job.ability = v;
    }
    if let Some(path) = &a.pins_file {
        let text = std::fs::read_to_string(path).map_err(|e| format!("{}: {e}", path.display()))?;
        let pins: BTreeMap<String, f64> =
            serde_json::from_str(&text).map_err(|e| format!("{}: {e}", path.display()))?;
        job.pins.extend(pins);
    }
    for p in &a.pins {
        let (name, value) = p
            .split_once('=')
            .ok_or_else(|| format!("--pin `{p}`: expected NAME=VALUE"))?;
        let v: f64 = value
            .trim()
            .parse()
            .map_err(|e| format!("--pin `{p}`: {e}"))?;
        job.pins.insert(name.trim().to_string(), v);
    }
    if let Some(v) = a.evals {
        job.max_evals = v;
    }
    if let Some(v) = a.seed {
        job.seed = v;
    }
    if let Some(v) = a.start {
        job.start = v;
    }
    if let Some(c) = a.cycles {
        job.objective = ObjectiveSpec {
            cycles: c,
            ..job.objective
        };
    }
    if a.periodic {
        job.objective.periodic = true;
    }
    if let Some(r) = &a.restart {
        job.restart = match r.as_str() {
            "none" => RestartStrategy::None,
            "ipop" => RestartStrategy::Ipop,
            "bipop" => RestartStrategy::Bipop,
            other => return Err(format!("--restart `{other}`: expected none, ipop or bipop")),
        };
    }
    let stop = stop_flag();
    let pb = progress_bar(a.quiet, job.max_evals, &job.name);
    let res = job::run(&job, &mut |p| show(&pb, p), &stop)?;
    pb.finish_and_clear();
    let r = &res.one_cycle.rms_deg;
    println!(
        "objective {:.4e} (start {:.3e}); one-cycle RMS ψ {:.2}°, θ {:.2}°, φ {:.2}°; support {:.1} % BW; {} evaluations in {:.1} s{}",
        res.objective, res.start_objective, r[0], r[1], r[2], 100.0 * res.support_fraction_bw, res.evaluations, res.wall_time_s,
        if res.interrupted { " (interrupted: best so far)" } else { "" }
    );
    println!(
        "stability over {} cycles: {} completed, Floquet radius {:.3} ({})",
        res.stability.cycles,
        res.stability.cycles_completed,
        res.stability.spectral_radius,
        if res.stability.stable {
            "stable periodic gait"
        } else {
            "not a stable periodic gait"
        }
    );
    let text = serde_json::to_string_pretty(&res).map_err(|e| e.to_string())?;
    std::fs::write(&a.out, text).map_err(|e| format!("{}: {e}", a.out.display()))?;
    println!("wrote {}", a.out.display());
    Ok(())
}

fn run_study(opts: &StudyOptions, quiet: bool) -> Result<(), String> {
    let stop = stop_flag();
    // The log line of a new case closes the previous case's bar; both callbacks share it.
    let current: std::cell::RefCell<Option<(String, indicatif::ProgressBar)>> =
        std::cell::RefCell::new(None);
    let res = study::run(
        opts,
        &mut |line| {
            if let Some((_, pb)) = current.borrow_mut().take() {
                pb.finish_and_clear();
            }
            println!("{line}");
        },
        &mut |name, p| {
            let mut cur = current.borrow_mut();
            if cur.as_ref().is_none_or(|(n, _)| n != name) {
                *cur = Some((name.to_string(), progress_bar(quiet, p.max_evals, name)));
            }
            if let Some((_, pb)) = cur.as_ref() {
                show(pb, p);
            }
        },
        &stop,
    )
    .map_err(|e| e.to_string())?;
    println!(
        "study finished in {:.1} s: {}",
        res.wall_time_s,
        opts.out_dir.join("report.md").display()
    );
    Ok(())
}

fn package_fmu(out: &std::path::Path) -> Result<(), String> {
    let exe = std::env::current_exe().map_err(|e| format!("cannot locate this executable: {e}"))?;
    let dir = exe.parent().ok_or("the executable has no directory")?;
    let so = dir.join(pelvic_fmu::package::cdylib_name());
    if !so.exists() {
        return Err(format!(
            "{} not found: build it with `cargo build --release` (or run `cargo run --release --bin fmu_build`)",
            so.display()
        ));
    }
    if let Some(parent) = out.parent().filter(|p| !p.as_os_str().is_empty()) {
        std::fs::create_dir_all(parent).map_err(|e| format!("{}: {e}", parent.display()))?;
    }
    pelvic_fmu::package::build_fmu(out, &so).map_err(|e| format!("{}: {e}", out.display()))?;
    println!("wrote {} (from {})", out.display(), so.display());
    Ok(())
}
