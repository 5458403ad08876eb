//! `--gait IK.mot` with `--grf GRF.mot` or `--heel-strikes t1,t2,…`: a measured trial as the
//! gait reference of a case (`pelvic_core::trial`). The stride time and the speed come from
//! the trial unless `--stride-time`/`--speed` are given; mass and height from `--mass`/
//! `--height` (a trial file does not carry them).

use std::path::{Path, PathBuf};

use clap::Args;
use pelvic_core::case::Case;
use pelvic_core::quantity::CaseValue;
use pelvic_core::trial::events::DEFAULT_THRESHOLD_N;
use pelvic_core::trial::grf::measured_grf;
use pelvic_core::trial::{fit_trial, FootEvents, Storage, TrialError, TrialOptions};

use super::case_args::CaseArgs;
use crate::error::{Error, Result};
use crate::files::{read_text_capped, TRIAL_CAP_BYTES};

/// The trial options of `simulate`, `optimize` and `study`.
#[derive(Args, Clone, Debug, Default)]
pub(crate) struct GaitArgs {
    /// OpenSim inverse-kinematics motion (.mot/.sto, gait2354/2392 coordinate names) whose
    /// strides become the gait reference (default: the embedded Fukuchi 2018 mean).
    #[arg(long, value_name = "IK.mot")]
    gait: Option<PathBuf>,
    #[command(flatten)]
    events: EventArgs,
}

/// Where a trial's strides are (`gait` and `--gait`).
#[derive(Args, Clone, Debug, Default)]
pub(crate) struct EventArgs {
    /// OpenSim ground reactions (.mot) giving the right heel strikes (vertical force rising
    /// through --threshold).
    #[arg(long, value_name = "GRF.mot")]
    grf: Option<PathBuf>,
    /// Right heel strikes (s), instead of --grf: t1,t2,… (each stride is one pair).
    #[arg(
        long,
        value_name = "T1,T2,...",
        value_delimiter = ',',
        conflicts_with = "grf",
        allow_hyphen_values = true
    )]
    heel_strikes: Option<Vec<f64>>,
    /// Heel-strike threshold of the vertical ground force (N; default 20).
    #[arg(
        long,
        value_name = "N",
        requires = "grf",
        allow_negative_numbers = true
    )]
    threshold: Option<f64>,
    /// Symmetrise the trial as docs/MODEL.md §3 (`--symmetric=false`: its own left/right halves;
    /// default on for `study`, off otherwise).
    #[arg(long, value_name = "BOOL", num_args = 0..=1, default_missing_value = "true")]
    symmetric: Option<bool>,
    /// Whether the trial's angles are in degrees, overriding its `inDegrees` header (OpenSim's
    /// RRA/Kinematics tools write `inDegrees=no` over degrees).
    #[arg(long, value_name = "yes|no", value_parser = parse_yes_no)]
    in_degrees: Option<bool>,
}

/// `yes` or `no`, as the Storage header writes it.
fn parse_yes_no(s: &str) -> std::result::Result<bool, String> {
    match s {
        "yes" => Ok(true),
        "no" => Ok(false),
        _ => Err(format!("`{s}`: expected yes or no")),
    }
}

impl EventArgs {
    pub(crate) fn is_given(&self) -> bool {
        self.grf.is_some()
            || self.heel_strikes.is_some()
            || self.symmetric.is_some()
            || self.in_degrees.is_some()
    }
}

/// Read a Storage file (a regular file of at most 512 MiB), its errors naming the file.
fn storage(path: &Path) -> Result<Storage> {
    Storage::parse(&read_text_capped(path, TRIAL_CAP_BYTES)?).map_err(|source| Error::Storage {
        path: path.to_path_buf(),
        source,
    })
}

impl GaitArgs {
    /// Whether a trial is given.
    pub(crate) fn is_given(&self) -> bool {
        self.gait.is_some()
    }

    /// The case of `case_args` with the trial's reference (if `--gait` is given), its stride
    /// time and speed unless given; `symmetric_default` when `--symmetric` is not given.
    pub(crate) fn case(&self, case_args: &CaseArgs, symmetric_default: bool) -> Result<Case> {
        match &self.gait {
            Some(ik) => self.events.case(ik, case_args, symmetric_default),
            None if self.events.is_given() => Err(TrialError::BadOption {
                name: "gait",
                reason:
                    "--grf, --heel-strikes, --symmetric and --in-degrees describe a trial given by --gait IK.mot"
                        .into(),
            }
            .into()),
            None => Ok(case_args.case()),
        }
    }
}

impl EventArgs {
    /// The case of `case_args` with the reference of the trial `ik_path`.
    pub(crate) fn case(
        &self,
        ik_path: &Path,
        case_args: &CaseArgs,
        symmetric_default: bool,
    ) -> Result<Case> {
        if self.threshold.is_some() && self.grf.is_none() {
            return Err(TrialError::BadOption {
                name: "threshold",
                reason:
                    "finds heel strikes in --grf GRF.mot; it has no meaning with --heel-strikes"
                        .into(),
            }
            .into());
        }
        let mut case = case_args.case();
        case.validate()?;
        let mut ik = storage(ik_path)?;
        if let Some(d) = self.in_degrees {
            ik.in_degrees = Some(d);
        }
        let mut force = None;
        let (heel_strikes, events) = match (&self.grf, &self.heel_strikes) {
            (Some(grf_path), _) => {
                let threshold = self.threshold.unwrap_or(DEFAULT_THRESHOLD_N);
                let grf = storage(grf_path)?;
                let ev = FootEvents::from_grf(&grf, threshold)?;
                let t = ik.column("time").unwrap_or_default();
                let (t0, t1) = (
                    t.first().copied().unwrap_or(0.0),
                    t.last().copied().unwrap_or(0.0),
                );
                // The force data may span more or less than the kinematics: the strides are
                // the ones inside both.
                let inside: Vec<f64> = ev
                    .right_s
                    .iter()
                    .copied()
                    .filter(|h| (t0..=t1).contains(h))
                    .collect();
                let how = format!(
                    "right heel strikes from {} (`{}` rising through {threshold} N): {:?} s",
                    grf_path.display(),
                    ev.right_column,
                    ev.right_s
                );
                force = Some((grf, ev, threshold));
                (inside, how)
            }
            (None, Some(hs)) => (hs.clone(), format!("right heel strikes given: {hs:?} s")),
            (None, None) => {
                // Named after the option that is missing: the trial may have come as
                // `gait IK.mot` as well as `--gait IK.mot`.
                return Err(TrialError::BadOption {
                    name: "grf",
                    reason: format!(
                        "missing: the trial {} needs --grf GRF.mot or --heel-strikes t1,t2,... for its strides",
                        ik_path.display()
                    ),
                }
                .into());
            }
        };
        let opts = TrialOptions {
            file: ik_path.display().to_string(),
            events,
            symmetric: self.symmetric.unwrap_or(symmetric_default),
            height_m: case.height_m,
            harmonics: case.harmonics,
        };
        let mut coeffs = fit_trial(&ik, &heel_strikes, &opts)?;
        if let (Some((grf, ev, threshold)), Some(src)) = (&force, coeffs.source.as_mut()) {
            src.measured_grf = Some(measured_grf(grf, ev, &src.strides_s, *threshold)?);
        }
        // A fitted trial always has its source (the trial's timing); the settings given on
        // the command line win.
        if let Some(src) = coeffs.source.as_ref() {
            if !case_args.given(CaseValue::StrideTime) {
                case.stride_time_s = src.stride_time_s;
            }
            if !case_args.given(CaseValue::BeltSpeed) {
                case.belt_speed_m_s = src.speed_m_s;
            }
        }
        case.reference = Some(coeffs);
        case.validate()?;
        Ok(case)
    }
}
