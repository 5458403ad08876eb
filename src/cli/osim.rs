//! `pelvic-assist osim`: the designed device as an OpenSim model, stand-alone (system S) or
//! added to a user's gait2354/2392-style model (`--into`); `crate::osim` writes the XML.

use std::path::{Path, PathBuf};

use clap::Args;
use pelvic_core::case::Case;
use pelvic_core::model::gait::GaitCoefficients;
use pelvic_core::model::Design;
use pelvic_core::quantity::CaseValue;
use serde::Deserialize;

use super::case_args::CaseArgs;
use crate::error::{Error, Result};
use crate::files::{check_output_folder, read_text, write_text};
use crate::osim::{self, OsimError};

/// The options of `osim`.
#[derive(Args, Clone, Debug)]
pub(crate) struct OsimArgs {
    /// A preset (`table2`, `none`) or a design JSON file (also an optimizer result file).
    #[arg(long, default_value = "table2")]
    design: String,
    /// The gait reference: the JSON written by `pelvic-assist gait IK.mot --out GAIT.json`
    /// (the trial's reference, stride time, speed and zero posture R̄), or the trial itself
    /// (OpenSim IK .mot/.sto, with --grf or --heel-strikes, as `simulate --gait`); default: the
    /// embedded Fukuchi 2018 mean. Required with --into.
    #[arg(long, value_name = "GAIT.json|IK.mot")]
    gait: Option<PathBuf>,
    #[command(flatten)]
    events: super::gait::EventArgs,
    /// A gait2354/2392-style OpenSim model (with a `pelvis` body) to add the device to;
    /// without it, the stand-alone model of the pelvis, device and legs is written.
    #[arg(long, value_name = "MODEL.osim")]
    into: Option<PathBuf>,
    /// With --into: an over-ground trial; the anchors sit on a frame moving forward at the
    /// walking speed (a prescribed slider) instead of on ground (a treadmill, the default).
    #[arg(long, requires = "into")]
    overground: bool,
    /// Strides the stand-alone model's prescribed splines span from t = 0.
    #[arg(long, default_value_t = 10)]
    cycles: usize,
    /// The OpenSim model to write.
    #[arg(long, value_name = "OUT.osim")]
    out: PathBuf,
    #[command(flatten)]
    case: CaseArgs,
}

/// The part of `gait --out`'s file `osim` reads.
#[derive(Deserialize)]
struct GaitFile {
    reference: Option<GaitCoefficients>,
    stride_time_s: f64,
    belt_speed_m_s: f64,
}

/// The case of the options, with the gait file's reference and timing.
fn case_of(args: &OsimArgs) -> Result<Case> {
    let mut case = args.case.case();
    let is_json = |p: &Path| {
        p.extension()
            .is_some_and(|e| e.eq_ignore_ascii_case("json"))
    };
    if let Some(path) = args.gait.as_deref().filter(|p| !is_json(p)) {
        return args.events.case(path, &args.case, false);
    }
    if args.events.is_given() {
        return Err(pelvic_core::trial::TrialError::BadOption {
            name: "gait",
            reason: "--grf, --heel-strikes and --symmetric describe a trial given as --gait IK.mot, not a gait JSON".into(),
        }
        .into());
    }
    if let Some(path) = &args.gait {
        let file: GaitFile = serde_json::from_str(&read_text(path)?).map_err(Error::json(path))?;
        if !args.case.given(CaseValue::StrideTime) {
            case.stride_time_s = file.stride_time_s;
        }
        if !args.case.given(CaseValue::BeltSpeed) {
            case.belt_speed_m_s = file.belt_speed_m_s;
        }
        case.reference = file.reference;
    }
    case.validate()?;
    Ok(case)
}

/// Write the OpenSim model the options describe.
pub(super) fn osim(args: OsimArgs) -> Result<()> {
    check_output_folder(&args.out)?;
    if !(1..=100).contains(&args.cycles) {
        return Err(Error::Osim(OsimError::Cycles(args.cycles)));
    }
    let case = case_of(&args)?;
    let model = case.model()?;
    let design = Design::load(&args.design)?;
    let device = model.build_device(&design, 0.0)?;
    let text = match &args.into {
        None => osim::standalone(&case, &model, &design, &device, args.cycles),
        Some(user) => {
            if args.gait.is_none() {
                return Err(Error::Osim(OsimError::NoZeroPosture));
            }
            let given = read_text(user)?;
            osim::into_model(&given, &case, &model, &design, &device, args.overground).map_err(
                |e| Error::OsimModel {
                    path: user.clone(),
                    source: e,
                },
            )?
        }
    };
    write_text(&args.out, &text)?;
    say!(
        "wrote {} ({} rods{})",
        args.out.display(),
        design.rods.len(),
        match &args.into {
            Some(p) => format!(", added to {}", shown(p)),
            None => format!(
                ", stand-alone, {} strides of prescribed motion",
                args.cycles
            ),
        }
    );
    Ok(())
}

fn shown(p: &Path) -> String {
    p.display().to_string()
}
