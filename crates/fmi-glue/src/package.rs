//! The `.fmu` archive of either FMI version: `modelDescription.xml`,
//! `binaries/<platform>/<modelIdentifier>.<ext>`, `documentation/index.html` and any
//! resources, deflate-compressed, forward slashes, fixed timestamps (the archive is
//! reproducible). One list of binaries gives both versions' archives: [`PLATFORMS`] maps each
//! platform to its folder in each version.

use std::io::{self, Write};
use std::path::Path;

/// The FMI version an archive is for: it chooses the modelDescription.xml and the names of
/// the platform folders.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Version {
    /// FMI 2.0: `binaries/linux64`, ...
    Fmi2,
    /// FMI 3.0: `binaries/x86_64-linux`, ...
    Fmi3,
}

/// A platform this glue packages: its folder under `binaries/` in each version, the Rust
/// target it is (`std::env::consts::ARCH`, `OS`) and the extension of the shared library.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Platform {
    /// The FMI 2.0 folder.
    pub fmi2: &'static str,
    /// The FMI 3.0 platform tuple `<arch>-<sys>` (FMI 3.0 §2.5.1.4.1).
    pub fmi3: &'static str,
    /// `std::env::consts::ARCH` of the platform.
    pub arch: &'static str,
    /// `std::env::consts::OS` of the platform.
    pub os: &'static str,
    /// The file extension of a shared library there (`so`, `dll`, `dylib`).
    pub extension: &'static str,
}

impl Platform {
    /// The platform's folder in archives of `version`.
    pub fn folder(&self, version: Version) -> &'static str {
        match version {
            Version::Fmi2 => self.fmi2,
            Version::Fmi3 => self.fmi3,
        }
    }

    /// The platform whose folder is `name` in either version (`linux64` or `x86_64-linux`).
    pub fn named(name: &str) -> Option<&'static Platform> {
        PLATFORMS.iter().find(|p| p.fmi2 == name || p.fmi3 == name)
    }

    /// This build's platform, if FMI names a folder for it.
    pub fn native() -> Option<&'static Platform> {
        let (arch, os) = (std::env::consts::ARCH, std::env::consts::OS);
        PLATFORMS.iter().find(|p| p.arch == arch && p.os == os)
    }
}

/// The platforms this glue packages, each with its folder in both versions: FMI 2.0.5 §2.3
/// standardizes `win32`, `win64`, `linux32`, `linux64`, `darwin32` and `darwin64` for 32- and
/// 64-bit **x86**, and for any other platform the FMI 3.0 platform tuples (`<arch>-<sys>`,
/// FMI 3.0 §2.5.1.4.1), e.g. `aarch64-linux` for 64-bit ARM Linux; FMI 3.0 names every
/// platform by its tuple.
pub const PLATFORMS: &[Platform] = &[
    platform_row("win32", "x86-windows", "x86", "windows", "dll"),
    platform_row("win64", "x86_64-windows", "x86_64", "windows", "dll"),
    platform_row("linux32", "x86-linux", "x86", "linux", "so"),
    platform_row("linux64", "x86_64-linux", "x86_64", "linux", "so"),
    platform_row("darwin32", "x86-darwin", "x86", "macos", "dylib"),
    platform_row("darwin64", "x86_64-darwin", "x86_64", "macos", "dylib"),
    platform_row("aarch64-linux", "aarch64-linux", "aarch64", "linux", "so"),
    platform_row(
        "aarch64-darwin",
        "aarch64-darwin",
        "aarch64",
        "macos",
        "dylib",
    ),
    platform_row(
        "aarch64-windows",
        "aarch64-windows",
        "aarch64",
        "windows",
        "dll",
    ),
];

const fn platform_row(
    fmi2: &'static str,
    fmi3: &'static str,
    arch: &'static str,
    os: &'static str,
    extension: &'static str,
) -> Platform {
    Platform {
        fmi2,
        fmi3,
        arch,
        os,
        extension,
    }
}

/// Every folder name [`Platform::named`] accepts, for messages.
pub fn platform_names() -> String {
    let mut names: Vec<&str> = Vec::new();
    for n in PLATFORMS.iter().flat_map(|p| [p.fmi2, p.fmi3]) {
        if !names.contains(&n) {
            names.push(n);
        }
    }
    names.join(", ")
}

/// The FMI 2.0 platform folder of this build (`binaries/<platform>`), see [`PLATFORMS`];
/// `unknown` for a platform FMI names no folder for.
pub fn platform() -> &'static str {
    Platform::native().map_or("unknown", |p| p.fmi2)
}

/// The extension of the shared library in the platform folder `platform` (`so`, `dll`,
/// `dylib`; either version's name), `None` for a folder not in [`PLATFORMS`].
pub fn binary_extension(platform: &str) -> Option<&'static str> {
    Platform::named(platform).map(|p| p.extension)
}

/// File name of the binary inside the FMU for this build (`<modelIdentifier>.so` on Linux).
pub fn binary_name(model_identifier: &str) -> String {
    let ext = binary_extension(platform()).unwrap_or("so");
    format!("{model_identifier}.{ext}")
}

/// One binary of an FMU: the platform and the shared library to put there.
#[derive(Clone, Debug)]
pub struct Binary {
    /// The platform's folder in either version (`linux64` or `x86_64-linux`, see
    /// [`PLATFORMS`]): the archive of each version puts the library in its own folder.
    pub platform: String,
    /// The shared library built for it.
    pub path: std::path::PathBuf,
}

impl Binary {
    /// This build's platform folder with the library at `path`.
    pub fn native(path: &Path) -> Binary {
        Binary {
            platform: platform().to_string(),
            path: path.to_path_buf(),
        }
    }
}

/// The file name cargo gives the shared library of the library target `lib_name`
/// (`lib<lib_name>.so` on Linux).
pub fn cdylib_file_name(lib_name: &str) -> String {
    format!(
        "{}{lib_name}{}",
        std::env::consts::DLL_PREFIX,
        std::env::consts::DLL_SUFFIX
    )
}

/// Where the FMI 3.0 archive goes beside the FMI 2.0 one at `fmi2_path`: the same folder,
/// `<stem>-fmi3.fmu` (`PelvicAssist.fmu` → `PelvicAssist-fmi3.fmu`).
pub fn fmi3_path(fmi2_path: &Path) -> std::path::PathBuf {
    let stem = fmi2_path
        .file_stem()
        .map_or_else(|| "fmu".into(), |s| s.to_string_lossy().into_owned());
    fmi2_path.with_file_name(format!("{stem}-fmi3.fmu"))
}

/// What goes into an archive besides the binaries.
#[derive(Clone, Debug)]
pub struct Contents<'a> {
    /// `modelIdentifier` (names the binary).
    pub model_identifier: &'a str,
    /// `modelDescription.xml`.
    pub model_description: &'a str,
    /// `documentation/index.html`.
    pub documentation_html: &'a str,
    /// Files under `resources/`: (path inside `resources/`, bytes).
    pub resources: Vec<(String, Vec<u8>)>,
    /// Further files under `documentation/` (e.g. `licenses/license.txt`): (path inside
    /// `documentation/`, bytes).
    pub documentation: Vec<(String, Vec<u8>)>,
}

/// Write the FMU archive of `version` to `out_path` with one shared library per platform:
/// `modelDescription.xml`, `binaries/<folder>/<modelIdentifier>.<ext>` for each of `binaries`
/// (the platform's folder in `version`), `documentation/index.html` and the further
/// documentation, then the resources. An unknown platform, one given twice (in either
/// naming), or no binary at all is refused (`InvalidInput`) before anything is written.
/// Written by `atomic_file::write_with` (a private temporary in its folder, renamed).
pub fn write_fmu(
    out_path: &Path,
    version: Version,
    binaries: &[Binary],
    contents: Contents<'_>,
) -> io::Result<()> {
    use zip::write::SimpleFileOptions;
    let invalid = |m: String| io::Error::new(io::ErrorKind::InvalidInput, m);
    if binaries.is_empty() {
        return Err(invalid("no binary to package".into()));
    }
    let mut entries: Vec<(String, Vec<u8>, u32)> = vec![(
        "modelDescription.xml".into(),
        contents.model_description.as_bytes().to_vec(),
        0o644,
    )];
    let mut seen: Vec<&Platform> = Vec::new();
    for b in binaries {
        let platform = Platform::named(&b.platform).ok_or_else(|| {
            invalid(format!(
                "unknown platform folder `{}` (known: {})",
                b.platform,
                platform_names()
            ))
        })?;
        if seen.contains(&platform) {
            return Err(invalid(format!(
                "platform `{}` given twice ({} / {})",
                b.platform, platform.fmi2, platform.fmi3
            )));
        }
        seen.push(platform);
        let binary = std::fs::read(&b.path).map_err(|e| {
            io::Error::new(
                e.kind(),
                format!("cannot read the FMU binary {}: {e}", b.path.display()),
            )
        })?;
        entries.push((
            format!(
                "binaries/{}/{}.{}",
                platform.folder(version),
                contents.model_identifier,
                platform.extension
            ),
            binary,
            0o755,
        ));
    }
    entries.push((
        "documentation/index.html".into(),
        contents.documentation_html.as_bytes().to_vec(),
        0o644,
    ));
    for (path, data) in contents.documentation {
        entries.push((format!("documentation/{path}"), data, 0o644));
    }
    if let Some(dir) = out_path.parent() {
        std::fs::create_dir_all(dir)?;
    }
    let zerr = |e: zip::result::ZipError| io::Error::other(e.to_string());
    for (path, data) in contents.resources {
        entries.push((format!("resources/{path}"), data, 0o644));
    }
    // The workspace's one writer: a private temporary in the archive's folder, renamed.
    atomic_file::write_with(out_path, |w| {
        let mut zip = zip::ZipWriter::new(w);
        let opts =
            SimpleFileOptions::default().compression_method(zip::CompressionMethod::Deflated);
        for (name, data, mode) in entries {
            zip.start_file(name, opts.unix_permissions(mode))
                .map_err(zerr)?;
            zip.write_all(&data)?;
        }
        zip.finish().map_err(zerr)?.flush()
    })
}

/// The platforms an existing archive at `fmu` holds a binary for (any `binaries/<folder>/`
/// entry whose folder is in [`PLATFORMS`], in either version's naming), in [`PLATFORMS`]
/// order; `Ok(None)` when there is no file at `fmu`. A packager asks this before it replaces
/// an archive, so that a build never silently overwrites an FMU for more platforms with one
/// for fewer.
pub fn platforms_in(fmu: &Path) -> io::Result<Option<Vec<&'static Platform>>> {
    let file = match std::fs::File::open(fmu) {
        Ok(f) => f,
        Err(e) if e.kind() == io::ErrorKind::NotFound => return Ok(None),
        Err(e) => return Err(e),
    };
    let bad = |e: zip::result::ZipError| io::Error::new(io::ErrorKind::InvalidData, e.to_string());
    let z = zip::ZipArchive::new(io::BufReader::new(file)).map_err(bad)?;
    let mut found: Vec<&'static Platform> = Vec::new();
    for name in z.file_names() {
        let name = name.map_err(bad)?;
        let mut parts = name.split('/');
        if let (Some("binaries"), Some(folder), Some(file)) =
            (parts.next(), parts.next(), parts.next())
        {
            if let Some(p) = Platform::named(folder).filter(|_| !file.is_empty()) {
                if !found.contains(&p) {
                    found.push(p);
                }
            }
        }
    }
    found.sort_by_key(|p| PLATFORMS.iter().position(|q| q == *p));
    Ok(Some(found))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn contents() -> Contents<'static> {
        Contents {
            model_identifier: "M",
            model_description: "<x/>",
            documentation_html: "<p/>",
            resources: vec![],
            documentation: vec![("licenses/license.txt".into(), b"L".to_vec())],
        }
    }

    #[test]
    fn platforms_in_lists_the_binaries_of_an_archive() {
        let dir = std::env::temp_dir().join(format!("fmi-platforms-test.{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let so = dir.join("a.so");
        std::fs::write(&so, b"so").unwrap();
        let out = dir.join("M.fmu");
        assert_eq!(platforms_in(&out).unwrap(), None);
        let bin = |p: &str| Binary {
            platform: p.into(),
            path: so.clone(),
        };
        write_fmu(
            &out,
            Version::Fmi3,
            &[bin("aarch64-linux"), bin("win64"), bin("linux64")],
            contents(),
        )
        .unwrap();
        let names: Vec<&str> = platforms_in(&out)
            .unwrap()
            .unwrap()
            .iter()
            .map(|p| p.fmi2)
            .collect();
        assert_eq!(names, ["win64", "linux64", "aarch64-linux"]);
        write_fmu(&out, Version::Fmi2, &[bin("linux64")], contents()).unwrap();
        let names: Vec<&str> = platforms_in(&out)
            .unwrap()
            .unwrap()
            .iter()
            .map(|p| p.fmi2)
            .collect();
        assert_eq!(names, ["linux64"]);
        std::fs::write(&out, b"not a zip").unwrap();
        assert!(platforms_in(&out).is_err());
        std::fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn one_archive_holds_a_binary_per_platform_and_refuses_bad_folders() {
        let dir = std::env::temp_dir().join(format!("fmi-package-test.{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let (so, dll) = (dir.join("a.so"), dir.join("b.dll"));
        std::fs::write(&so, b"so").unwrap();
        std::fs::write(&dll, b"dll").unwrap();
        let bin = |p: &str, path: &Path| Binary {
            platform: p.into(),
            path: path.to_path_buf(),
        };
        // The same list, in both namings mixed, for both versions.
        let binaries = [
            bin("linux64", &so),
            bin("x86_64-windows", &dll),
            bin("aarch64-linux", &so),
        ];
        let names = |out: &Path| {
            let z = zip::ZipArchive::new(std::fs::File::open(out).unwrap()).unwrap();
            z.file_names()
                .map(|n| n.unwrap().into_owned())
                .collect::<Vec<String>>()
        };
        let fmi2 = dir.join("M.fmu");
        write_fmu(&fmi2, Version::Fmi2, &binaries, contents()).unwrap();
        let fmi3 = dir.join("M-fmi3.fmu");
        write_fmu(&fmi3, Version::Fmi3, &binaries, contents()).unwrap();
        for (out, want, not) in [
            (
                &fmi2,
                [
                    "binaries/linux64/M.so",
                    "binaries/win64/M.dll",
                    "binaries/aarch64-linux/M.so",
                ],
                "binaries/x86_64-linux/M.so",
            ),
            (
                &fmi3,
                [
                    "binaries/x86_64-linux/M.so",
                    "binaries/x86_64-windows/M.dll",
                    "binaries/aarch64-linux/M.so",
                ],
                "binaries/linux64/M.so",
            ),
        ] {
            let names = names(out);
            for n in want.iter().chain(&["documentation/licenses/license.txt"]) {
                assert!(names.iter().any(|x| x == n), "{n} in {names:?}");
            }
            assert!(!names.iter().any(|x| x == not), "{not} in {names:?}");
        }
        let mut z = zip::ZipArchive::new(std::fs::File::open(&fmi3).unwrap()).unwrap();
        let mut dll_bytes = Vec::new();
        io::Read::read_to_end(
            &mut z.by_name("binaries/x86_64-windows/M.dll").unwrap(),
            &mut dll_bytes,
        )
        .unwrap();
        assert_eq!(dll_bytes, b"dll");
        for bad in [
            vec![],
            vec![bin("linux-x86_64", &so)],
            vec![bin("win64", &dll), bin("win64", &dll)],
            vec![bin("linux64", &so), bin("x86_64-linux", &so)],
        ] {
            for version in [Version::Fmi2, Version::Fmi3] {
                let e = write_fmu(&dir.join("bad.fmu"), version, &bad, contents()).unwrap_err();
                assert_eq!(e.kind(), io::ErrorKind::InvalidInput, "{e}");
                assert!(!dir.join("bad.fmu").exists());
            }
        }
        std::fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn this_build_has_a_standard_platform_folder() {
        assert!(binary_extension(platform()).is_some(), "{}", platform());
        assert_eq!(binary_extension("win64"), Some("dll"));
        assert_eq!(binary_extension("x86_64-windows"), Some("dll"));
        assert_eq!(
            fmi3_path(Path::new("a/b/PelvicAssist.fmu")),
            Path::new("a/b/PelvicAssist-fmi3.fmu")
        );
        assert_eq!(binary_extension("aarch64-linux"), Some("so"));
        let native = Platform::native().expect("a platform FMI names");
        assert_eq!(native.fmi2, platform());
        // Every tuple is <arch>-<sys> of FMI 3.0.
        for p in PLATFORMS {
            let (arch, sys) = p.fmi3.split_once('-').unwrap();
            assert!(["x86", "x86_64", "aarch64"].contains(&arch), "{}", p.fmi3);
            assert!(["linux", "windows", "darwin"].contains(&sys), "{}", p.fmi3);
            assert_eq!(Platform::named(p.fmi2), Some(p));
            assert_eq!(Platform::named(p.fmi3), Some(p));
        }
    }
}
