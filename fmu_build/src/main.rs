//! Builds the FMU: `cargo run --release --bin fmu_build`.
//!
//! Runs `cargo build --release -p pelvic-fmu --lib` (honouring `CARGO_TARGET_DIR`)
//! and packages that cdylib as `<target dir>/fmu/PelvicAssist.fmu`.
//!
//! Options:
//! * `--write-golden`: rewrite `modelDescription/modelDescription.xml` and the generated
//!   variable table of `docs/FMU.md` from the variable table, then stop (no build).
//! * `--out PATH`: write the FMU there instead.
//! * `--so PATH`: package this shared library instead of building one.

#![deny(missing_docs)]

use pelvic_fmu::package::{build_fmu, cdylib_name, with_current_variables, CDYLIB_PACKAGE};
use pelvic_fmu::{guid, model_description_xml};
use std::path::{Path, PathBuf};
use std::process::{Command, ExitCode};

const USAGE: &str = "usage: fmu_build [--write-golden] [--out PATH] [--so PATH]";

/// The workspace root (this package lives in `<root>/fmu_build`).
fn manifest_dir() -> PathBuf {
    let here = PathBuf::from(env!("CARGO_MANIFEST_DIR"));
    here.parent().map(Path::to_path_buf).unwrap_or(here)
}

/// The target directory cargo uses: `CARGO_TARGET_DIR`, else `<crate>/target`.
fn target_dir() -> PathBuf {
    match std::env::var_os("CARGO_TARGET_DIR") {
        Some(d) if !d.is_empty() => {
            let d = PathBuf::from(d);
            if d.is_absolute() {
                d
            } else {
                std::env::current_dir()
                    .expect("a current directory")
                    .join(d)
            }
        }
        _ => manifest_dir().join("target"),
    }
}

fn write_golden() -> Result<(), String> {
    let root = manifest_dir();
    let xml_path = root.join("modelDescription").join("modelDescription.xml");
    std::fs::create_dir_all(xml_path.parent().expect("has a parent")).map_err(|e| e.to_string())?;
    std::fs::write(&xml_path, model_description_xml())
        .map_err(|e| format!("{}: {e}", xml_path.display()))?;
    println!("wrote {} (guid {})", xml_path.display(), guid());
    let md_path = root.join("docs").join("FMU.md");
    let md =
        std::fs::read_to_string(&md_path).map_err(|e| format!("{}: {e}", md_path.display()))?;
    let new = with_current_variables(&md).ok_or_else(|| {
        format!(
            "{}: the variable table markers are missing",
            md_path.display()
        )
    })?;
    std::fs::write(&md_path, new).map_err(|e| format!("{}: {e}", md_path.display()))?;
    println!("wrote the variable table of {}", md_path.display());
    Ok(())
}

fn build_cdylib() -> Result<PathBuf, String> {
    let cargo = std::env::var_os("CARGO").unwrap_or_else(|| "cargo".into());
    let status = Command::new(cargo)
        .args(["build", "--release", "-p", CDYLIB_PACKAGE, "--lib"])
        .current_dir(manifest_dir())
        .status()
        .map_err(|e| format!("cannot run cargo: {e}"))?;
    if !status.success() {
        return Err(format!(
            "cargo build --release -p {CDYLIB_PACKAGE} --lib failed ({status})"
        ));
    }
    Ok(target_dir().join("release").join(cdylib_name()))
}

fn run(args: &[String]) -> Result<(), String> {
    let mut out: Option<PathBuf> = None;
    let mut so: Option<PathBuf> = None;
    let mut it = args.iter();
    while let Some(a) = it.next() {
        match a.as_str() {
            "--write-golden" => return write_golden(),
            "--out" => out = Some(it.next().ok_or(USAGE)?.into()),
            "--so" => so = Some(it.next().ok_or(USAGE)?.into()),
            "-h" | "--help" => {
                println!("{USAGE}");
                return Ok(());
            }
            other => return Err(format!("unknown argument `{other}`\n{USAGE}")),
        }
    }
    let so = match so {
        Some(p) => p,
        None => build_cdylib()?,
    };
    let out = out.unwrap_or_else(|| target_dir().join("fmu").join("PelvicAssist.fmu"));
    build_fmu(&out, Path::new(&so)).map_err(|e| e.to_string())?;
    println!("wrote {} (guid {})", out.display(), guid());
    Ok(())
}

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    match run(&args) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("fmu_build: {e}");
            ExitCode::FAILURE
        }
    }
}
