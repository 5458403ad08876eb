//! `pelvic-assist optimize`: a design optimization job from a file and/or options, its result
//! JSON.

use std::collections::BTreeMap;
use std::path::PathBuf;

use bipop_cmaes::RestartStrategy;
use clap::Args;
use pelvic_core::json;
use pelvic_core::optimize::job::{self, OptimizeJob};
use pelvic_core::optimize::problem::{ObjectiveKind, ObjectiveSpec};

use super::progress::{progress_bar, show, stop_flag};
use crate::error::{Error, Result};
use crate::files::{check_output_folder, read_text, result_json, write_text};
use pelvic_core::case::Case;

/// Options of `optimize` (each overrides the job file's field).
#[derive(Args, Clone, Debug)]
pub(super) struct OptimizeArgs {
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
    /// Objective: paper (docs/MODEL.md §6), periodic (plus the cycle-to-cycle mismatch penalty) or
    /// stable (tracking on the periodic gait, Floquet radius ≤ --rho-max first; §9.3).
    #[arg(long, value_name = "paper|periodic|stable")]
    objective: Option<String>,
    /// The stable objective's margin on the Floquet radius (default 0.8).
    #[arg(long)]
    rho_max: Option<f64>,
    /// Search the dampers' coefficients too (rod{i}.c ∈ [0, 200] N·s/m; without, they stay
    /// at the start design's).
    #[arg(long)]
    dampers: bool,
    /// Rods of the device searched (1 to 12, each in Table 1's box): the start design's first
    /// n rods, padded with inactive ones (default: the start design's count, 6 for the presets).
    #[arg(long)]
    rods: Option<usize>,
    /// Score the stable objective on the worst subject of a set instead of the mean gait
    /// (`fukuchi`: the 8 subjects, each with its own gait, mass, height and stride time; the
    /// support at the same % of each one's body weight); needs `--objective stable`.
    #[arg(long, value_name = "SET")]
    robust: Option<super::subjects_check::SubjectSet>,
    /// Start each orbit search of the stable objective at the previous generation's best gait
    /// (its x* and DP) once that gait is stable within the margin; from the reference start
    /// when none is found there. Needs `--objective stable`, not `--robust`.
    #[arg(long)]
    warm_start: bool,
    /// The search step (s; e.g. 0.0144, twice the default step): each candidate whose
    /// fastest linear rate it resolves runs at this RK4 step, the others at the case's; the
    /// optimum is scored again at the case's step (docs/MODEL.md, "Search step").
    #[arg(long, value_name = "S")]
    search_step: Option<f64>,
    /// Restart strategy: none, ipop, bipop.
    #[arg(long)]
    restart: Option<String>,
    /// Result JSON to write.
    #[arg(long, value_parser = super::file_arg::<std::path::PathBuf>, default_value = "optimum.json")]
    out: PathBuf,
    /// No progress bar.
    #[arg(long)]
    quiet: bool,
}

/// `NAME=VALUE` of a `--pin`.
fn parse_pin(p: &str) -> Result<(String, f64)> {
    let (name, value) = p
        .split_once('=')
        .ok_or_else(|| Error::PinSyntax(p.to_string()))?;
    let v: f64 = value.trim().parse().map_err(|source| Error::PinValue {
        pin: p.to_string(),
        source,
    })?;
    Ok((name.trim().to_string(), v))
}

/// The job of `a` (its file, or the `case` options), with `a`'s overrides; with a trial
/// (`trial`) the case's reference, stride time and speed replace the job file's.
fn job_of(a: &OptimizeArgs, case: &Case, trial: bool) -> Result<OptimizeJob> {
    let mut job = match &a.job {
        Some(path) => {
            let mut job =
                OptimizeJob::from_json(&read_text(path)?).map_err(Error::strict_json(path))?;
            if trial {
                job.case.reference = case.reference.clone();
                job.case.stride_time_s = case.stride_time_s;
                job.case.belt_speed_m_s = case.belt_speed_m_s;
            }
            job
        }
        None => OptimizeJob {
            case: case.clone(),
            ..OptimizeJob::default()
        },
    };
    if let Some(v) = a.ability {
        job.ability = v;
    }
    if let Some(path) = &a.pins_file {
        let pins: BTreeMap<String, f64> =
            json::from_str_strict(&read_text(path)?).map_err(Error::strict_json(path))?;
        job.pins.extend(pins);
    }
    for p in &a.pins {
        let (name, v) = parse_pin(p)?;
        job.pins.insert(name, v);
    }
    if let Some(v) = a.evals {
        job.cmaes.max_evals = v;
    }
    if let Some(v) = a.seed {
        job.cmaes.seed = v;
    }
    if let Some(v) = &a.start {
        job.start = v.clone();
    }
    if let Some(c) = a.cycles {
        job.objective = ObjectiveSpec {
            cycles: c,
            ..job.objective
        };
    }
    if let Some(k) = &a.objective {
        job.objective.kind = k.parse::<ObjectiveKind>().map_err(Error::Objective)?;
    }
    if let Some(r) = a.rho_max {
        job.objective.rho_max = r;
    }
    if a.dampers {
        job.dampers = true;
    }
    if let Some(n) = a.rods {
        job.rods = Some(n);
    }
    if let Some(set) = a.robust {
        job.objective.robust = Some(pelvic_core::optimize::robust::RobustSpec {
            subjects: set.core(),
        });
    }
    if a.warm_start {
        job.objective.warm_start = true;
    }
    if let Some(h) = a.search_step {
        job.search_step_s = Some(h);
    }
    job.objective.check().map_err(Error::Usage)?;
    if let Some(r) = &a.restart {
        job.cmaes.restart = r
            .parse::<RestartStrategy>()
            .map_err(|_| Error::Restart(r.clone()))?;
    }
    Ok(job)
}

/// Run the job of `a`, print its summary and write its result JSON.
pub(super) fn optimize(a: OptimizeArgs, case: &Case, trial: bool) -> Result<()> {
    let job = job_of(&a, case, trial)?;
    job.validate()?;
    check_output_folder(&a.out)?;
    let stop = stop_flag();
    let pb = progress_bar(a.quiet, job.cmaes.max_evals, &job.name);
    let res = job::run(&job, &mut |p| show(&pb, p), &stop)?;
    pb.finish_and_clear();
    let r = &res.one_cycle.rms_deg;
    say!(
        "objective {:.4e} (start {:.3e}); one-cycle RMS ψ {:.2}°, θ {:.2}°, φ {:.2}°; support {:.1} % BW; {} evaluations in {:.1} s ({} evaluations per second){}",
        res.objective, res.start_objective, r[0], r[1], r[2], 100.0 * res.support_fraction_bw, res.evaluations, res.wall_time_s,
        res.evaluations_per_second().map_or("–".into(), |v| format!("{v:.0}")),
        if res.interrupted { " (interrupted: best so far)" } else { "" }
    );
    if let Some(s) = &res.search {
        let shares: Vec<String> = s
            .steps
            .iter()
            .map(|l| format!("{:.1} ms: {:.0} %", l.step_s * 1e3, 100.0 * l.share))
            .collect();
        say!(
            "search at a {:.1} ms step ({} of the evaluations; the others at the case's {:.1} ms): its best {:.4e}; its {} latest improvements scored again at the case's step: the optimum is {}",
            s.step_s * 1e3, shares.join(", "), job.case.max_step_s * 1e3, s.objective, s.rescored,
            if s.rescored_rank == 0 { "the search's best".to_string() } else { format!("improvement {} before it", s.rescored_rank) }
        );
    }
    say!(
        "stability over {} cycles: {} completed, Floquet radius: {}",
        res.stability.cycles,
        res.stability.cycles_completed,
        res.stability.floquet_words()
    );
    write_text(&a.out, &result_json(&a.out, &res)?)?;
    say!("wrote {}", a.out.display());
    if res.interrupted {
        return Err(Error::Interrupted {
            what: format!("the best design found so far is in {}", a.out.display()),
        });
    }
    Ok(())
}
