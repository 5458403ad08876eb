//! `pelvic-assist gait IK.mot --grf GRF.mot --out gait.json`: the gait reference of an OpenSim
//! trial, its summary (file, strides used, stride time, speed, fit residual per signal), and a
//! JSON file with the reference (the `reference` of a job file's case) and the FMU start
//! values that run this gait.

use std::path::{Path, PathBuf};

use pelvic_core::case::Case;
use serde::Serialize;

use super::case_args::CaseArgs;
pub(crate) use super::gait_args::EventArgs;
use crate::error::Result;
use crate::files::{check_output_folder, to_json, write_text};
use pelvic_core::model::gait::GaitCoefficients;

/// What `gait --out` writes.
#[derive(Serialize)]
struct GaitFile<'a> {
    /// The fitted reference (`GaitCoefficients`, the shape of `data/gait_reference.json`;
    /// always present for a trial's case).
    reference: Option<&'a GaitCoefficients>,
    /// The stride time used (s): the trial's unless `--stride-time` was given.
    stride_time_s: f64,
    /// The treadmill speed used (m/s): the trial's unless `--speed` was given.
    belt_speed_m_s: f64,
    /// `simulate_fmu(fmu, start_values=...)` for this gait and subject (SI units).
    fmu_start_values: std::collections::BTreeMap<String, f64>,
}

/// The summary lines of a case's trial reference (empty for the embedded one).
pub(crate) fn summary(case: &Case) -> Vec<String> {
    let Some(src) = case.reference.as_ref().and_then(|r| r.source.as_ref()) else {
        return vec!["gait: the embedded Fukuchi 2018 mean (0.6 m/s)".into()];
    };
    let mut v = vec![
        format!("gait: {} ({})", src.file, src.events),
        format!(
            "strides used: {} ({}), {}",
            src.strides_s.len(),
            src.strides_s
                .iter()
                .map(|s| format!("{:.3}–{:.3} s", s[0], s[1]))
                .collect::<Vec<_>>()
                .join(", "),
            if src.symmetric {
                "symmetrised"
            } else {
                "as measured (own left/right halves)"
            }
        ),
        format!(
            "stride time {:.4} s (trial {:.4} s), speed {:.3} m/s (trial {:.3} m/s)",
            case.stride_time_s, src.stride_time_s, case.belt_speed_m_s, src.speed_m_s
        ),
        format!(
            "fit residual (RMS against the trial's mean stride, {} harmonics):",
            src.residual_harmonics
        ),
    ];
    for (name, rms) in &src.residual_rms {
        v.push(if name.ends_with("_m") {
            format!("  {name:<24} {:.2} mm", rms * 1e3)
        } else {
            format!("  {name:<24} {:.3}°", rms.to_degrees())
        });
    }
    v
}

/// Fit the trial `ik`, print its summary and write `out` if given.
pub(super) fn gait(
    ik: PathBuf,
    events: &EventArgs,
    out: Option<&Path>,
    case_args: &CaseArgs,
) -> Result<()> {
    if let Some(p) = out {
        check_output_folder(p)?;
    }
    let case = events.case(&ik, case_args, false)?;
    for line in summary(&case) {
        say!("{line}");
    }
    if let Some(path) = out {
        let file = GaitFile {
            reference: case.reference.as_ref(),
            stride_time_s: case.stride_time_s,
            belt_speed_m_s: case.belt_speed_m_s,
            fmu_start_values: case.structured_values(),
        };
        write_text(path, &to_json(path, &file)?)?;
        say!("wrote {}", path.display());
    }
    Ok(())
}
