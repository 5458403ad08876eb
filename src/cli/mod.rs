//! The command line: `simulate`, `stability`, `optimize`, `sweep`, `study`, `gait`, `osim` and `fmu`, each in its own file; this file
//! parses the arguments and dispatches. `src/main.rs` only calls [`main`].
//!
//! What it may import: everything (it is the application's top).

use std::path::PathBuf;
use std::process::ExitCode;

use clap::{Parser, Subcommand};

use crate::results::StudyOptions;
use case_args::CaseArgs;
use gait_args::GaitArgs;
use optimize::OptimizeArgs;
use pelvic_core::optimize::problem::ObjectiveKind;

/// `println!` that ends the program quietly with status 141 (as a shell reports a process
/// ended by SIGPIPE) when stdout is closed (`pelvic-assist simulate | head -1`), instead of
/// panicking. Every file a subcommand writes is written whole or not at all, so nothing is
/// left half-written.
macro_rules! say {
    ($($t:tt)*) => {
        $crate::cli::say_line(format_args!($($t)*))
    };
}

/// Exit status of a run ended by a closed stdout (128 + SIGPIPE).
const EXIT_PIPE: u8 = 141;
/// Exit status of a run interrupted by Ctrl-C (128 + SIGINT).
const EXIT_INTERRUPTED: u8 = 130;

/// One line to stdout; see [`say!`].
/// An output path of an `--out` option: `-` (stdout, which these outputs never go to) is
/// refused rather than written as a file named `-`.
pub(crate) fn file_arg<T: From<String>>(s: &str) -> std::result::Result<T, String> {
    if s == "-" {
        Err("`-` (stdout) is not an output here: give a file or folder name".into())
    } else {
        Ok(T::from(s.to_string()))
    }
}

pub(crate) fn say_line(args: std::fmt::Arguments) {
    use std::io::Write;
    let mut out = std::io::stdout().lock();
    if let Err(e) = writeln!(out, "{args}").and_then(|()| out.flush()) {
        if e.kind() == std::io::ErrorKind::BrokenPipe {
            std::process::exit(i32::from(EXIT_PIPE));
        }
    }
}

mod case_args;
mod fmu;
mod gait;
mod gait_args;
mod optimize;
mod osim;
mod progress;
mod simulate;
mod stability;
mod study;
mod subjects_check;
mod sweep;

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

#[derive(Subcommand)]
enum Command {
    /// Simulate one design and write its trajectory as CSV.
    Simulate {
        /// A preset (`table2`, `none`) or a design JSON file (also an optimizer result file).
        #[arg(long, default_value = "table2")]
        design: String,
        /// Pelvic ability a ∈ [0, 1]: the patient's hip torque is a·τ_d (default 0, or the
        /// ability stored in a result file given as --design, whose case is used too unless
        /// --gait or case options override it).
        #[arg(long)]
        ability: Option<f64>,
        /// Body-weight support f_g (N); overrides the design's.
        #[arg(long)]
        support: Option<f64>,
        /// Gait cycles to simulate.
        #[arg(long, default_value_t = 1)]
        cycles: usize,
        /// Trajectory CSV to write (seconds, radians, N, N·m, m).
        #[arg(long, value_parser = file_arg::<String>)]
        out: Option<String>,
        /// OpenSim motion to write: the simulated pelvis, the prescribed legs and pelvis
        /// translation in gait2392 coordinates (degrees).
        #[arg(long, value_parser = file_arg::<String>, value_name = "RUN.mot")]
        out_mot: Option<String>,
        #[command(flatten)]
        gait: GaitArgs,
        #[command(flatten)]
        case: CaseArgs,
    },
    /// Fit the gait reference of an OpenSim trial: print its summary, write the reference
    /// (the `reference` of a job file's case) and its FMU start values.
    Gait {
        /// OpenSim inverse-kinematics motion (.mot/.sto).
        ik: PathBuf,
        #[command(flatten)]
        events: gait::EventArgs,
        /// JSON file to write: {"reference", "stride_time_s", "belt_speed_m_s", "fmu_start_values"}.
        #[arg(long, value_parser = file_arg::<PathBuf>)]
        out: Option<PathBuf>,
        #[command(flatten)]
        case: CaseArgs,
    },
    /// The robustness check of a design: periodic gait, Floquet multipliers, det DP, the 62
    /// perturbed starts, 100 cycles, ρ at ±5 % stride time and under the Table 3 tolerances.
    Stability {
        /// A preset (`table2`, `none`) or a design JSON file (also an optimizer result file).
        #[arg(long, required_unless_present = "study")]
        design: Option<String>,
        /// Pelvic ability a ∈ [0, 1] (default 0, or the ability stored in a result file given
        /// as --design, whose case is used too unless --gait or case options override it).
        #[arg(long, value_name = "A")]
        ability: Option<f64>,
        /// The same viscous damper on every rod (N·s/m), replacing the design's dampers.
        #[arg(long, value_name = "C")]
        damper: Option<f64>,
        /// Check the one design on each subject of a list instead (`fukuchi`: the 8 subjects of
        /// the embedded reference, each with its own gait, mass, height and stride time; the
        /// support at the same % of each one's body weight): ρ, basin, cycles held, RMS.
        #[arg(long, value_name = "SET")]
        subjects: Option<subjects_check::SubjectSet>,
        /// With --subjects: check every damped stable optimum of this finished study folder
        /// instead of one design, write its subjects.json and its report again.
        #[arg(long, value_name = "DIR", requires = "subjects", conflicts_with_all = ["design", "ability", "damper", "out"])]
        study: Option<PathBuf>,
        /// Report JSON to write.
        #[arg(long, value_parser = file_arg::<PathBuf>)]
        out: Option<PathBuf>,
        #[command(flatten)]
        gait: GaitArgs,
        #[command(flatten)]
        case: CaseArgs,
    },
    /// Optimize a design (CMA-ES); writes a JSON result (design, objective, errors, budget).
    Optimize {
        #[command(flatten)]
        args: OptimizeArgs,
        #[command(flatten)]
        gait: GaitArgs,
        #[command(flatten)]
        case: CaseArgs,
    },
    /// The designed device as an OpenSim 4 model: stand-alone (pelvis, device, legs; G and
    /// the legs prescribed, the pelvis rotation free) or added to a gait2354/2392-style model
    /// with --into (docs/OPENSIM.md).
    Osim {
        #[command(flatten)]
        args: osim::OsimArgs,
    },
    /// Package a host-only FMU (this machine's platform) from the cdylib built beside this
    /// executable (`cargo build --release` builds both); `cargo run --release -p fmu_build`
    /// also builds it first. The portable FMU is `bash scripts/cross-build.sh`.
    Fmu {
        /// Where to write the FMU (an archive holding other platforms is not replaced).
        #[arg(long, value_parser = file_arg::<PathBuf>, default_value = fmu::DEFAULT_OUT)]
        out: PathBuf,
    },
    /// A grid of optimizations (abilities × subjects × seeds) from a spec file, on this machine
    /// or a Dask cluster; a rerun resumes. Writes summary.csv, report.md/html and figures.
    Sweep {
        #[command(flatten)]
        args: sweep::SweepArgs,
    },
    /// Write a study's report.md/html again from its study.json (after the report's code
    /// changed; numbers and figures stay the study's).
    Report {
        /// The study's output directory (holding study.json).
        #[arg(long)]
        study: PathBuf,
        /// Rewrite this README's generated blocks (between `<!-- generated: NAME` and
        /// `<!-- end generated: NAME -->` lines) from the study instead of its report.
        #[arg(long)]
        readme: Option<PathBuf>,
    },
    /// The paper's study (the main job): every case, figures, report.md/html in --out.
    Study {
        /// Output directory.
        #[arg(long, value_parser = file_arg::<PathBuf>, default_value = "results")]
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
        /// Which section beside the paper's: stable (the default: "gaits that last", the
        /// stable objective without and with dampers), periodic (as --periodic), paper (none).
        #[arg(long, value_name = "paper|periodic|stable", default_value = "stable")]
        objective: String,
        /// The stable objective's margin on the Floquet radius.
        #[arg(long, default_value_t = 0.8)]
        rho_max: f64,
        /// Scale of the stable section's budget on top of --budget (1 = 3 000 evaluations per
        /// job).
        #[arg(long, default_value_t = 1.0)]
        stable_budget: f64,
        /// Seeds of each case's damped stable job (the report shows their spread; the first
        /// seed's optimum is the case's).
        #[arg(long, default_value_t = 1)]
        stable_seeds: usize,
        /// Monte Carlo samples of the sensitivity analysis.
        #[arg(long, default_value_t = 300)]
        monte_carlo: usize,
        /// At the end, check each damped stable optimum on each subject of a set (`fukuchi`;
        /// subjects.json and a table in the report; about 10 s per optimum).
        #[arg(long, value_name = "SET")]
        subjects: Option<subjects_check::SubjectSet>,
        /// Start every stable job's orbit searches at the reference (by default, as
        /// `optimize --warm-start`, at the last generation's best stable gait).
        #[arg(long)]
        no_warm_start: bool,
        /// Accepted for scripts written when the warm start was not the default.
        #[arg(long, hide = true, conflicts_with = "no_warm_start")]
        warm_start: bool,
        /// The search step of every optimization (s; as `optimize --search-step`): the
        /// candidates it resolves run at it, each optimum is scored again at the case's step
        /// (default: three times the case's step, 21.6 ms at the default 7.2 ms).
        #[arg(long, value_name = "S", conflicts_with = "no_search_step")]
        search_step: Option<f64>,
        /// Every optimization at the case's step throughout (no search step).
        #[arg(long)]
        no_search_step: bool,
        /// No progress bars.
        #[arg(long)]
        quiet: bool,
        #[command(flatten)]
        gait: GaitArgs,
        #[command(flatten)]
        case: CaseArgs,
    },
}

/// Parse the command line, run the subcommand and report an error as `error: <message>` on
/// stderr with exit code 1 (a usage error of the parser itself exits with 2).
pub fn main() -> ExitCode {
    let cli = Cli::parse();
    let res = match cli.command {
        Command::Simulate {
            design,
            ability,
            support,
            cycles,
            out,
            out_mot,
            gait,
            case,
        } => gait.case(&case, false).and_then(|c| {
            let (c, ability) =
                simulate::stored_or_given(&design, ability, c, &case, gait.is_given())?;
            simulate::simulate(
                &design,
                ability,
                support,
                cycles,
                simulate::Outputs {
                    csv: out.as_deref(),
                    mot: out_mot.as_deref(),
                },
                &c,
            )
        }),
        Command::Stability {
            design,
            ability,
            damper,
            subjects,
            study,
            out,
            gait,
            case,
        } => gait.case(&case, false).and_then(|c| {
            let (Some(design), None) = (design, &study) else {
                return subjects_check::check_study(study.as_deref(), subjects);
            };
            let (c, ability) =
                simulate::stored_or_given(&design, ability, c, &case, gait.is_given())?;
            stability::stability(&design, ability, damper, subjects, out.as_deref(), &c)
        }),
        Command::Gait {
            ik,
            events,
            out,
            case,
        } => gait::gait(ik, &events, out.as_deref(), &case),
        Command::Optimize { args, gait, case } => gait
            .case(&case, false)
            .and_then(|c| optimize::optimize(args, &c, gait.is_given())),
        Command::Osim { args } => osim::osim(args),
        Command::Fmu { out } => fmu::package_fmu(&out),
        Command::Sweep { args } => sweep::sweep(args),
        Command::Report {
            study,
            readme: Some(readme),
        } => crate::study::rewrite_readme(&study, &readme)
            .map(|()| println!("wrote the generated blocks of {}", readme.display())),
        Command::Report {
            study,
            readme: None,
        } => crate::study::rewrite_report(&study)
            .map(|()| println!("wrote {}", study.join("report.md").display())),
        Command::Study {
            out,
            budget,
            seed,
            periodic,
            periodic_cycles,
            objective,
            rho_max,
            stable_budget,
            stable_seeds,
            monte_carlo,
            subjects,
            no_warm_start,
            warm_start: _,
            search_step,
            no_search_step,
            quiet,
            gait,
            case,
        } => gait.case(&case, true).and_then(|case| {
            let kind = objective
                .parse::<ObjectiveKind>()
                .map_err(crate::Error::Objective)?;
            let opts = StudyOptions {
                out_dir: out,
                budget,
                seed,
                periodic: periodic || kind == ObjectiveKind::Periodic,
                periodic_cycles,
                stable: kind == ObjectiveKind::Stable,
                rho_max,
                stable_budget,
                stable_seeds,
                monte_carlo_samples: monte_carlo,
                check_subjects: subjects.map(subjects_check::SubjectSet::core),
                warm_start: !no_warm_start,
                search_step_s: if no_search_step {
                    None
                } else {
                    search_step.or_else(|| StudyOptions::default_search_step_s(&case))
                },
                case,
                ..StudyOptions::default()
            };
            study::run_study(&opts, quiet)
        }),
    };
    match res {
        Ok(()) => ExitCode::SUCCESS,
        Err(e @ crate::Error::Interrupted { .. }) => {
            eprintln!("{e}");
            ExitCode::from(EXIT_INTERRUPTED)
        }
        Err(e) => {
            eprintln!("error: {e}");
            ExitCode::FAILURE
        }
    }
}
