//! Builds the FMUs and the SSP system: `cargo run --release -p fmu_build`.
//!
//! Runs `cargo build --release -p pelvic-fmu -p hip-controller-fmu --lib` (honouring
//! `CARGO_TARGET_DIR`) and packages those cdylibs as `<target dir>/fmu/PelvicAssist.fmu` and
//! `<target dir>/fmu/HipController.fmu`, then both into `<target dir>/fmu/PelvicAssistHipControl.ssp`
//! (by running the controller crate's `hip-controller-package`: linking that crate here too
//! would give this binary every `fmi2*` symbol twice).
//!
//! Options:
//! * `--write-golden`: rewrite `modelDescription/modelDescription.xml` and the generated
//!   variable table of `docs/FMU.md` from the variable table, then stop (no build).
//! * `--out PATH`: write PelvicAssist.fmu there instead.
//! * `--so PATH`: package this shared library as PelvicAssist.fmu instead of building one
//!   (only that FMU is written then: the controller and the SSP need their own build).
//! * `--binary PLATFORM=PATH` (repeatable): put the shared library at PATH into
//!   `binaries/PLATFORM/` of PelvicAssist.fmu (PLATFORM one of `linux64`, `win64`,
//!   `aarch64-linux`, ... — `fmi_glue::package::PLATFORMS`); this build's own platform gets
//!   the native build unless it is given too. `scripts/cross-build.sh` builds the linux64
//!   (glibc ≥ 2.17), win64 and aarch64-linux libraries and passes them here.

#![deny(missing_docs)]

use pelvic_fmu::package::{
    build_fmu_for, cdylib_name, platform, with_current_variables, Binary, CDYLIB_PACKAGE, PLATFORMS,
};
use pelvic_fmu::{guid, model_description_xml};
use std::io;
use std::path::{Path, PathBuf};
use std::process::{Command, ExitCode, ExitStatus};

const USAGE: &str =
    "usage: fmu_build [--write-golden] [--out PATH] [--so PATH] [--binary PLATFORM=PATH]...";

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
    /// The build of the cdylibs failed.
    #[error(
        "cargo build --release -p {} -p {} --lib failed ({status})",
        CDYLIB_PACKAGE,
        CONTROLLER_PACKAGE
    )]
    CargoFailed {
        /// cargo's exit status.
        status: ExitStatus,
    },
    /// The controller's packager (the controller FMU and the SSP system) failed.
    #[error("{} failed ({status})", .packager.display())]
    PackagerFailed {
        /// The packaging binary.
        packager: PathBuf,
        /// Its exit status.
        status: ExitStatus,
    },
    /// Packaging the `.fmu` failed.
    #[error(transparent)]
    Package(io::Error),
    /// An option without its value.
    #[error("{}", USAGE)]
    Usage,
    /// A `--binary` value that is not `PLATFORM=PATH` with a known platform folder.
    #[error(
        "--binary {value}: expected PLATFORM=PATH with PLATFORM one of {}",
        PLATFORMS.iter().map(|(p, _)| *p).collect::<Vec<_>>().join(", ")
    )]
    BadBinary {
        /// The value given.
        value: String,
    },
    /// A platform folder given twice.
    #[error("--binary: platform folder {platform} given twice")]
    DuplicatePlatform {
        /// The folder.
        platform: String,
    },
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

/// The controller FMU's package (its cdylib and its packaging binary).
const CONTROLLER_PACKAGE: &str = "hip-controller-fmu";
/// The controller's library target name.
const CONTROLLER_LIB: &str = "hip_controller_fmu";
/// The binary that packages the controller FMU and the SSP system.
const CONTROLLER_PACKAGER: &str = "hip-controller-package";

/// Build the release cdylibs of both FMUs (and the controller's packaging binary); the
/// pelvis FMU's and the controller's library paths.
fn build_cdylibs() -> Result<(PathBuf, PathBuf), BuildError> {
    let cargo = std::env::var_os("CARGO").unwrap_or_else(|| "cargo".into());
    let controller = CONTROLLER_PACKAGE;
    let status = Command::new(cargo)
        .args([
            "build",
            "--release",
            "-p",
            CDYLIB_PACKAGE,
            "-p",
            controller,
            "--lib",
            "--bin",
            CONTROLLER_PACKAGER,
        ])
        .current_dir(manifest_dir())
        .status()
        .map_err(BuildError::CargoNotRun)?;
    if !status.success() {
        return Err(BuildError::CargoFailed { status });
    }
    let release = target_dir().join("release");
    Ok((
        release.join(cdylib_name()),
        release.join(format!(
            "{}{CONTROLLER_LIB}{}",
            std::env::consts::DLL_PREFIX,
            std::env::consts::DLL_SUFFIX
        )),
    ))
}

fn run(args: &[String]) -> Result<(), BuildError> {
    let mut out: Option<PathBuf> = None;
    let mut so: Option<PathBuf> = None;
    let mut binaries: Vec<Binary> = Vec::new();
    let mut it = args.iter();
    while let Some(a) = it.next() {
        match a.as_str() {
            "--write-golden" => return write_golden(),
            "--out" => out = Some(it.next().ok_or(BuildError::Usage)?.into()),
            "--so" => so = Some(it.next().ok_or(BuildError::Usage)?.into()),
            "--binary" => {
                let b = parse_binary(it.next().ok_or(BuildError::Usage)?)?;
                if binaries.iter().any(|o| o.platform == b.platform) {
                    return Err(BuildError::DuplicatePlatform {
                        platform: b.platform,
                    });
                }
                binaries.push(b);
            }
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
    let dir = target_dir().join("fmu");
    let out = out.unwrap_or_else(|| dir.join("PelvicAssist.fmu"));
    if let Some(so) = so {
        with_native(&mut binaries, &so);
        build_fmu_for(&out, &binaries).map_err(BuildError::Package)?;
        println!("wrote {} (guid {})", out.display(), guid());
        return Ok(());
    }
    let (so, controller_so) = build_cdylibs()?;
    with_native(&mut binaries, &so);
    build_fmu_for(&out, &binaries).map_err(BuildError::Package)?;
    let folders: Vec<&str> = binaries.iter().map(|b| b.platform.as_str()).collect();
    println!(
        "wrote {} (guid {}; binaries: {})",
        out.display(),
        guid(),
        folders.join(", ")
    );
    let packager = target_dir().join("release").join(format!(
        "{CONTROLLER_PACKAGER}{}",
        std::env::consts::EXE_SUFFIX
    ));
    let status = Command::new(&packager)
        .arg("--so")
        .arg(&controller_so)
        .arg("--out")
        .arg(dir.join("HipController.fmu"))
        .arg("--pelvis-fmu")
        .arg(&out)
        .arg("--ssp")
        .arg(dir.join("PelvicAssistHipControl.ssp"))
        .status()
        .map_err(at(&packager))?;
    if !status.success() {
        return Err(BuildError::PackagerFailed { packager, status });
    }
    Ok(())
}

/// `PLATFORM=PATH` of `--binary`.
fn parse_binary(value: &str) -> Result<Binary, BuildError> {
    let bad = || BuildError::BadBinary {
        value: value.to_string(),
    };
    let (platform, path) = value.split_once('=').ok_or_else(bad)?;
    if path.is_empty() || !PLATFORMS.iter().any(|(p, _)| *p == platform) {
        return Err(bad());
    }
    Ok(Binary {
        platform: platform.to_string(),
        path: path.into(),
    })
}

/// Add this build's library for this build's platform folder unless one was given.
fn with_native(binaries: &mut Vec<Binary>, so: &Path) {
    if !binaries.iter().any(|b| b.platform == platform()) {
        binaries.insert(0, Binary::native(so));
    }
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
