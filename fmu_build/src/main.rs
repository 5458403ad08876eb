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
use std::io;
use std::path::{Path, PathBuf};
use std::process::{Command, ExitCode, ExitStatus};

const USAGE: &str = "usage: fmu_build [--write-golden] [--out PATH] [--so PATH]";

/// Why the build stopped (printed after `fmu_build: `).
#[derive(Debug, thiserror::Error)]
enum BuildError {
    /// Reading or writing a file or directory.
    #[error("{}: {source}", .path.display())]
    Io {
        /// The file or directory.
        path: PathBuf,
        /// The I/O error.
        source: io::Error,
    },
    /// `docs/FMU.md` without the markers of its generated variable table.
    #[error("{}: the variable table markers are missing", .path.display())]
    NoTableMarkers {
        /// The file.
        path: PathBuf,
    },
    /// cargo could not be started.
    #[error("cannot run cargo: {0}")]
    CargoNotRun(#[source] io::Error),
    /// The build of the cdylib failed.
    #[error("cargo build --release -p {} --lib failed ({status})", CDYLIB_PACKAGE)]
    CargoFailed {
        /// cargo's exit status.
        status: ExitStatus,
    },
    /// Packaging the `.fmu` failed.
    #[error(transparent)]
    Package(io::Error),
    /// An option without its value.
    #[error("{}", USAGE)]
    Usage,
    /// An argument that is not an option.
    #[error("unknown argument `{argument}`\n{}", USAGE)]
    UnknownArgument {
        /// The argument.
        argument: String,
    },
}

/// A `map_err` for an I/O error on `path`.
fn at(path: &Path) -> impl FnOnce(io::Error) -> BuildError + '_ {
    move |source| BuildError::Io {
        path: path.to_path_buf(),
        source,
    }
}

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

fn write_golden() -> Result<(), BuildError> {
    let root = manifest_dir();
    let xml_path = root.join("modelDescription").join("modelDescription.xml");
    let xml_dir = xml_path.parent().expect("has a parent");
    std::fs::create_dir_all(xml_dir).map_err(at(xml_dir))?;
    std::fs::write(&xml_path, model_description_xml()).map_err(at(&xml_path))?;
    println!("wrote {} (guid {})", xml_path.display(), guid());
    let md_path = root.join("docs").join("FMU.md");
    let md = std::fs::read_to_string(&md_path).map_err(at(&md_path))?;
    let new = with_current_variables(&md).ok_or_else(|| BuildError::NoTableMarkers {
        path: md_path.clone(),
    })?;
    std::fs::write(&md_path, new).map_err(at(&md_path))?;
    println!("wrote the variable table of {}", md_path.display());
    Ok(())
}

fn build_cdylib() -> Result<PathBuf, BuildError> {
    let cargo = std::env::var_os("CARGO").unwrap_or_else(|| "cargo".into());
    let status = Command::new(cargo)
        .args(["build", "--release", "-p", CDYLIB_PACKAGE, "--lib"])
        .current_dir(manifest_dir())
        .status()
        .map_err(BuildError::CargoNotRun)?;
    if !status.success() {
        return Err(BuildError::CargoFailed { status });
    }
    Ok(target_dir().join("release").join(cdylib_name()))
}

fn run(args: &[String]) -> Result<(), BuildError> {
    let mut out: Option<PathBuf> = None;
    let mut so: Option<PathBuf> = None;
    let mut it = args.iter();
    while let Some(a) = it.next() {
        match a.as_str() {
            "--write-golden" => return write_golden(),
            "--out" => out = Some(it.next().ok_or(BuildError::Usage)?.into()),
            "--so" => so = Some(it.next().ok_or(BuildError::Usage)?.into()),
            "-h" | "--help" => {
                println!("{USAGE}");
                return Ok(());
            }
            other => {
                return Err(BuildError::UnknownArgument {
                    argument: other.to_string(),
                })
            }
        }
    }
    let so = match so {
        Some(p) => p,
        None => build_cdylib()?,
    };
    let out = out.unwrap_or_else(|| target_dir().join("fmu").join("PelvicAssist.fmu"));
    build_fmu(&out, Path::new(&so)).map_err(BuildError::Package)?;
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
