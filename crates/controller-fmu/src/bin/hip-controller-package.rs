//! Packages `HipController.fmu` (FMI 2.0), `HipController-fmi3.fmu` (FMI 3.0, beside it, from
//! the same library) and the SSP system `PelvicAssistHipControl.ssp` (of the FMI 2.0 FMUs):
//!
//! ```text
//! hip-controller-package --so LIB --out HipController.fmu [--pelvis-fmu PelvicAssist.fmu --ssp OUT.ssp]
//! ```
//!
//! `fmu_build` runs it after building the cdylibs (it cannot link this crate itself: with
//! `pelvic-fmu` it would hold every `fmi2*` symbol twice).
#![deny(missing_docs)]

use hip_controller_fmu::package::{build_fmu, fmi3_path, fmi3_token, guid, Version};
use hip_controller_fmu::ssp::write_ssp;
use std::path::PathBuf;
use std::process::ExitCode;

const USAGE: &str = "usage: hip-controller-package --so LIB --out FMU [--pelvis-fmu FMU --ssp SSP]";

fn run(args: &[String]) -> Result<(), String> {
    let (mut so, mut out, mut pelvis, mut ssp) = (None, None, None, None);
    let mut it = args.iter();
    while let Some(a) = it.next() {
        let slot = match a.as_str() {
            "--so" => &mut so,
            "--out" => &mut out,
            "--pelvis-fmu" => &mut pelvis,
            "--ssp" => &mut ssp,
            "-h" | "--help" => {
                println!("{USAGE}");
                return Ok(());
            }
            other => return Err(format!("unknown argument `{other}`\n{USAGE}")),
        };
        *slot = Some(PathBuf::from(it.next().ok_or(USAGE)?));
    }
    let (so, out) = so.zip(out).ok_or(USAGE)?;
    build_fmu(&out, Version::Fmi2, &so).map_err(|e| e.to_string())?;
    println!("wrote {} (guid {})", out.display(), guid());
    let out3 = fmi3_path(&out);
    build_fmu(&out3, Version::Fmi3, &so).map_err(|e| e.to_string())?;
    println!(
        "wrote {} (instantiationToken {})",
        out3.display(),
        fmi3_token()
    );
    match (pelvis, ssp) {
        (Some(pelvis), Some(ssp)) => {
            write_ssp(&ssp, &pelvis, &out).map_err(|e| e.to_string())?;
            println!("wrote {}", ssp.display());
            Ok(())
        }
        (None, None) => Ok(()),
        _ => Err(format!("--pelvis-fmu and --ssp go together\n{USAGE}")),
    }
}

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    match run(&args) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("hip-controller-package: {e}");
            ExitCode::FAILURE
        }
    }
}
