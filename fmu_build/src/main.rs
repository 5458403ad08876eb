//! Builds the FMUs and the SSP system: `cargo run --release -p fmu_build`.
//!
//! Runs `cargo build --release -p pelvic-fmu -p hip-controller-fmu --lib` (honouring
//! `CARGO_TARGET_DIR`) and packages those cdylibs, which export both FMI versions, as
//! `<target dir>/fmu/host/PelvicAssist.fmu` (FMI 2.0) and `PelvicAssist-fmi3.fmu` (FMI 3.0: its
//! modelDescription.xml, the binaries in the FMI 3.0 platform folders, the same resources and
//! documentation), `HipController.fmu` and `HipController-fmi3.fmu`, then the FMI 2.0 pair into
//! `<target dir>/fmu/host/PelvicAssistHipControl.ssp` (by running the controller crate's
//! `hip-controller-package`: linking that crate here too would give this binary every `fmi2*`
//! symbol twice).
//!
//! **Host-only or portable.** A plain run packages this machine's build only (`binaries/linux64`
//! linked against this machine's glibc), so it writes into `<target dir>/fmu/host/` and says so.
//! `<target dir>/fmu/` itself holds the portable FMUs, written when `--binary` gives every
//! platform of [`PORTABLE`] (linux64 for glibc ≥ 2.17, win64, aarch64-linux:
//! `scripts/cross-build.sh` builds them and passes them here). An existing archive that holds
//! a platform the new one lacks is never replaced: the run stops and says which platforms
//! would be lost.
//!
//! Options:
//! * `--write-golden`: rewrite `modelDescription/modelDescription.xml`,
//!   `modelDescription/fmi3/modelDescription.xml` and the generated variable table of
//!   `docs/FMU.md` from the variable table, then stop (no build).
//! * `--out PATH`: write PelvicAssist.fmu there instead of the default folder (`host/` or the
//!   portable one, above) (and the FMI 3.0 archive beside it,
//!   `<stem>-fmi3.fmu`, and so the controller's FMUs and the SSP system).
//! * `--so PATH`: package this shared library as PelvicAssist.fmu and PelvicAssist-fmi3.fmu
//!   instead of building one (only those are written then: the controller and the SSP need
//!   their own build).
//! * `--rods N`: the FMUs of a device of N rods (1 to 12; default the paper's 6), from the
//!   same shared library (it serves every count: the archive's GUID / instantiationToken
//!   selects N at instantiation, `pelvic_fmu::rods`): only the modelDescription.xml, the
//!   documentation and the design resource differ. Written as `PelvicAssist-rodsN.fmu` and
//!   `PelvicAssist-rodsN-fmi3.fmu` beside the six-rod ones (never over them); the controller's
//!   FMUs and the SSP system, which pair with the six-rod FMU, are not written then.
//! * `--binary PLATFORM=PATH` (repeatable): put the shared library at PATH into the
//!   platform's folder of both archives (PLATFORM in either naming: `linux64` or
//!   `x86_64-linux`, `win64` or `x86_64-windows`, `aarch64-linux`, ... —
//!   `fmi_glue::package::PLATFORMS`; the FMI 2.0 archive gets `binaries/linux64`, the FMI 3.0
//!   one `binaries/x86_64-linux`); this build's own platform gets the native build unless it
//!   is given too. `scripts/cross-build.sh` builds the linux64 (glibc ≥ 2.17), win64 and
//!   aarch64-linux libraries once and passes them here.

#![deny(missing_docs)]

use pelvic_fmu::package::{
    build_fmu_for, cdylib_name, fmi3_path, platform_names, platforms_in, with_current_variables,
    Binary, Platform, Version, CDYLIB_PACKAGE,
};
use pelvic_fmu::variables::N_RODS as DEFAULT_RODS;
use pelvic_fmu::{fmi3_model_description_xml, fmi3_token, guid, model_description_xml};
use std::io;
use std::path::{Path, PathBuf};
use std::process::{Command, ExitCode, ExitStatus};

const USAGE: &str = "usage: fmu_build [--write-golden] [--rods N] [--out PATH] [--so PATH] \
                     [--binary PLATFORM=PATH]...";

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
        platform_names()
    )]
    BadBinary {
        /// The value given.
        value: String,
    },
    /// A platform given twice (in either naming).
    #[error("--binary: platform {platform} given twice")]
    DuplicatePlatform {
        /// The folder.
        platform: String,
    },
    /// The archive at `path` holds platforms this build would drop.
    #[error(
        "{} holds binaries for {}; this build has {} only, so it is not replaced \
         (remove it first, or write elsewhere with --out){}",
        .path.display(),
        .existing.join(", "),
        .new.join(", "),
        if .new.len() < PORTABLE.len() { PORTABLE_HINT } else { "" }
    )]
    WouldDropPlatforms {
        /// The archive.
        path: PathBuf,
        /// Its platform folders (FMI 2.0 names).
        existing: Vec<&'static str>,
        /// The new build's platform folders (FMI 2.0 names).
        new: Vec<&'static str>,
    },
    /// A `--rods` value that is not a supported count.
    #[error("--rods {value}: {message}")]
    BadRods {
        /// The value given.
        value: String,
        /// Why it is refused.
        message: String,
    },
    /// `--write-golden` with another count than six.
    #[error("--write-golden writes the six-rod FMU's golden files: give it without --rods")]
    GoldenOfOtherCount,
    /// An argument that is not an option.
    #[error("unknown argument `{argument}`\n{}", USAGE)]
    UnknownArgument {
        /// The argument.
        argument: String,
    },
}

/// The platforms of the portable FMU (FMI 2.0 folder names), in `<target dir>/fmu/`.
const PORTABLE: [&str; 3] = ["linux64", "win64", "aarch64-linux"];

/// How to get the portable FMU, for messages.
const PORTABLE_HINT: &str = "; the portable FMU (linux64 for glibc >= 2.17, win64, \
    aarch64-linux) is `bash scripts/cross-build.sh` (it installs the cross tools when missing)";

/// Whether `binaries` (the ones given with `--binary`) cover every platform of [`PORTABLE`].
fn is_portable(binaries: &[Binary]) -> bool {
    PORTABLE.iter().all(|p| {
        binaries
            .iter()
            .any(|b| Platform::named(&b.platform) == Platform::named(p))
    })
}

/// Where the FMI 2.0 pelvis FMU goes without `--out`: `<target dir>/fmu/PelvicAssist.fmu` for
/// the portable set, `<target dir>/fmu/host/PelvicAssist.fmu` for anything less; of another
/// rod count than six `PelvicAssist-rods<n>.fmu` there.
fn default_out(target: &Path, portable: bool) -> PathBuf {
    let fmu = target.join("fmu");
    let n = pelvic_fmu::rods::count();
    let name = if n == DEFAULT_RODS {
        "PelvicAssist.fmu".to_string()
    } else {
        format!("PelvicAssist-rods{n}.fmu")
    };
    if portable { fmu } else { fmu.join("host") }.join(name)
}

/// Select the rod count of `--rods` (before anything is described).
fn select_rods(args: &[String]) -> Result<(), BuildError> {
    let mut it = args.iter();
    while let Some(a) = it.next() {
        if a == "--rods" {
            let value = it.next().ok_or(BuildError::Usage)?;
            let bad = |message: String| BuildError::BadRods {
                value: value.clone(),
                message,
            };
            let n: usize = value
                .parse()
                .map_err(|e: std::num::ParseIntError| bad(e.to_string()))?;
            pelvic_fmu::rods::select(n).map_err(|e| bad(e.to_string()))?;
        }
    }
    Ok(())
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

/// The golden model descriptions, relative to the workspace root: FMI 2.0, FMI 3.0.
const GOLDEN_XML: [&str; 2] = [
    "modelDescription/modelDescription.xml",
    "modelDescription/fmi3/modelDescription.xml",
];

fn write_golden() -> Result<(), BuildError> {
    let root = manifest_dir();
    for (rel, xml, token) in [
        (
            GOLDEN_XML[0],
            model_description_xml(),
            format!("guid {}", guid()),
        ),
        (
            GOLDEN_XML[1],
            fmi3_model_description_xml(),
            format!("instantiationToken {}", fmi3_token()),
        ),
    ] {
        let xml_path = root.join(rel);
        let xml_dir = xml_path.parent().expect("has a parent");
        std::fs::create_dir_all(xml_dir).map_err(at(xml_dir))?;
        atomic_file::write(&xml_path, xml.as_bytes()).map_err(at(&xml_path))?;
        println!("wrote {} ({token})", xml_path.display());
    }
    let md_path = root.join("docs").join("FMU.md");
    let md = std::fs::read_to_string(&md_path).map_err(at(&md_path))?;
    let new = with_current_variables(&md).ok_or_else(|| BuildError::NoTableMarkers {
        path: md_path.clone(),
    })?;
    atomic_file::write(&md_path, new.as_bytes()).map_err(at(&md_path))?;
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
    select_rods(args)?;
    let six = pelvic_fmu::rods::count() == DEFAULT_RODS;
    let mut out: Option<PathBuf> = None;
    let mut so: Option<PathBuf> = None;
    let mut binaries: Vec<Binary> = Vec::new();
    let mut it = args.iter();
    while let Some(a) = it.next() {
        match a.as_str() {
            "--write-golden" if !six => return Err(BuildError::GoldenOfOtherCount),
            "--write-golden" => return write_golden(),
            "--rods" => {
                it.next();
            }
            "--out" => out = Some(it.next().ok_or(BuildError::Usage)?.into()),
            "--so" => so = Some(it.next().ok_or(BuildError::Usage)?.into()),
            "--binary" => {
                let b = parse_binary(it.next().ok_or(BuildError::Usage)?)?;
                let same =
                    |o: &Binary| Platform::named(&o.platform) == Platform::named(&b.platform);
                if binaries.iter().any(same) {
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
    let portable = is_portable(&binaries);
    let out = out.unwrap_or_else(|| default_out(&target_dir(), portable));
    // The controller's FMUs and the SSP go beside the pelvis FMU.
    let dir = out
        .parent()
        .filter(|d| !d.as_os_str().is_empty())
        .map_or_else(|| PathBuf::from("."), Path::to_path_buf);
    if let Some(so) = so {
        with_native(&mut binaries, &so);
        return write_both(&out, &binaries, portable);
    }
    let (so, controller_so) = build_cdylibs()?;
    with_native(&mut binaries, &so);
    write_both(&out, &binaries, portable)?;
    if !six {
        // The controller and the SSP system pair with the six-rod FMU (already built).
        return Ok(());
    }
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

/// Both archives of the pelvis from the same libraries: FMI 2.0 at `out`, FMI 3.0 beside it.
/// Neither is written if either existing archive holds a platform `binaries` lack.
fn write_both(out: &Path, binaries: &[Binary], portable: bool) -> Result<(), BuildError> {
    let new: Vec<&'static Platform> = binaries
        .iter()
        .filter_map(|b| Platform::named(&b.platform))
        .collect();
    for path in [out.to_path_buf(), fmi3_path(out)] {
        let existing = platforms_in(&path).map_err(at(&path))?.unwrap_or_default();
        if existing.iter().any(|p| !new.contains(p)) {
            return Err(BuildError::WouldDropPlatforms {
                path,
                existing: existing.iter().map(|p| p.fmi2).collect(),
                new: new.iter().map(|p| p.fmi2).collect(),
            });
        }
    }
    for (path, version, token) in [
        (out.to_path_buf(), Version::Fmi2, format!("guid {}", guid())),
        (
            fmi3_path(out),
            Version::Fmi3,
            format!("instantiationToken {}", fmi3_token()),
        ),
    ] {
        build_fmu_for(&path, version, binaries).map_err(BuildError::Package)?;
        let folders: Vec<&str> = binaries
            .iter()
            .filter_map(|b| Platform::named(&b.platform))
            .map(|p| p.folder(version))
            .collect();
        println!(
            "wrote {} ({token}; binaries: {})",
            path.display(),
            folders.join(", ")
        );
    }
    if !portable {
        println!(
            "fmu_build: host-only FMUs, for this machine's platform only (linked against its C \
             library){PORTABLE_HINT}, into {}",
            default_out(&target_dir(), true).display()
        );
    }
    Ok(())
}

/// `PLATFORM=PATH` of `--binary`.
fn parse_binary(value: &str) -> Result<Binary, BuildError> {
    let bad = || BuildError::BadBinary {
        value: value.to_string(),
    };
    let (platform, path) = value.split_once('=').ok_or_else(bad)?;
    if path.is_empty() || Platform::named(platform).is_none() {
        return Err(bad());
    }
    Ok(Binary {
        platform: platform.to_string(),
        path: path.into(),
    })
}

/// Add this build's library for this build's platform unless one was given (in either
/// naming).
fn with_native(binaries: &mut Vec<Binary>, so: &Path) {
    let native = Platform::native();
    if !binaries
        .iter()
        .any(|b| Platform::named(&b.platform) == native)
    {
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
