//! The `.fmu` archive: `modelDescription.xml`, `binaries/<platform>/<modelIdentifier>.<ext>`,
//! `documentation/index.html` and any resources, deflate-compressed, forward slashes, fixed
//! timestamps (the archive is reproducible).

use std::io::{self, Write};
use std::path::Path;

/// The platform folders this glue packages, with the file extension of the shared library
/// in each. FMI 2.0.5 §2.3 standardizes `win32`, `win64`, `linux32`, `linux64`, `darwin32` and
/// `darwin64` for 32- and 64-bit **x86**, and for any other platform the FMI 3.0 platform
/// tuples (`<arch>-<os>`, FMI 3.0 §2.5.1.4.1), e.g. `aarch64-linux` for 64-bit ARM Linux.
pub const PLATFORMS: &[(&str, &str)] = &[
    ("win32", "dll"),
    ("win64", "dll"),
    ("linux32", "so"),
    ("linux64", "so"),
    ("darwin32", "dylib"),
    ("darwin64", "dylib"),
    ("aarch64-linux", "so"),
    ("aarch64-darwin", "dylib"),
    ("aarch64-windows", "dll"),
];

/// The FMI platform folder of this build (`binaries/<platform>`), see [`PLATFORMS`];
/// `unknown` for a platform FMI names no folder for.
pub fn platform() -> &'static str {
    let (arch, os) = (std::env::consts::ARCH, std::env::consts::OS);
    match (arch, os) {
        ("x86_64", "linux") => "linux64",
        ("x86", "linux") => "linux32",
        ("x86_64", "windows") => "win64",
        ("x86", "windows") => "win32",
        ("x86_64", "macos") => "darwin64",
        ("aarch64", "linux") => "aarch64-linux",
        ("aarch64", "macos") => "aarch64-darwin",
        ("aarch64", "windows") => "aarch64-windows",
        _ => "unknown",
    }
}

/// The extension of the shared library in the platform folder `platform` (`so`, `dll`,
/// `dylib`), `None` for a folder not in [`PLATFORMS`].
pub fn binary_extension(platform: &str) -> Option<&'static str> {
    PLATFORMS
        .iter()
        .find(|(p, _)| *p == platform)
        .map(|(_, ext)| *ext)
}

/// File name of the binary inside the FMU for this build (`<modelIdentifier>.so` on Linux).
pub fn binary_name(model_identifier: &str) -> String {
    let ext = binary_extension(platform()).unwrap_or("so");
    format!("{model_identifier}.{ext}")
}

/// One binary of an FMU: the platform folder and the shared library to put there.
#[derive(Clone, Debug)]
pub struct Binary {
    /// The platform folder (one of [`PLATFORMS`]).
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

/// Write the FMU archive to `out_path` with one shared library per platform folder:
/// `modelDescription.xml`, `binaries/<platform>/<modelIdentifier>.<ext>` for each of
/// `binaries`, `documentation/index.html` and the further documentation, then the resources.
/// An unknown platform folder, one given twice, or no binary at all is refused
/// (`InvalidInput`) before anything is written. Written to a temporary file first and renamed.
pub fn write_fmu(out_path: &Path, binaries: &[Binary], contents: Contents<'_>) -> io::Result<()> {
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
    for (i, b) in binaries.iter().enumerate() {
        let ext = binary_extension(&b.platform).ok_or_else(|| {
            invalid(format!(
                "unknown platform folder `{}` (known: {})",
                b.platform,
                PLATFORMS
                    .iter()
                    .map(|(p, _)| *p)
                    .collect::<Vec<_>>()
                    .join(", ")
            ))
        })?;
        if binaries[..i].iter().any(|o| o.platform == b.platform) {
            return Err(invalid(format!(
                "platform folder `{}` given twice",
                b.platform
            )));
        }
        let binary = std::fs::read(&b.path).map_err(|e| {
            io::Error::new(
                e.kind(),
                format!("cannot read the FMU binary {}: {e}", b.path.display()),
            )
        })?;
        entries.push((
            format!(
                "binaries/{}/{}.{ext}",
                b.platform, contents.model_identifier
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
    let tmp = out_path.with_extension(format!("fmu.tmp{}", std::process::id()));
    let zerr = |e: zip::result::ZipError| io::Error::other(e.to_string());
    {
        let file = std::fs::File::create(&tmp)?;
        let mut zip = zip::ZipWriter::new(io::BufWriter::new(file));
        let opts =
            SimpleFileOptions::default().compression_method(zip::CompressionMethod::Deflated);
        for (path, data) in contents.resources {
            entries.push((format!("resources/{path}"), data, 0o644));
        }
        for (name, data, mode) in entries {
            zip.start_file(name, opts.unix_permissions(mode))
                .map_err(zerr)?;
            zip.write_all(&data)?;
        }
        zip.finish().map_err(zerr)?.flush()?;
    }
    std::fs::rename(&tmp, out_path)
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
    fn one_archive_holds_a_binary_per_platform_and_refuses_bad_folders() {
        let dir = std::env::temp_dir().join(format!("fmi2-package-test.{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let (so, dll) = (dir.join("a.so"), dir.join("b.dll"));
        std::fs::write(&so, b"so").unwrap();
        std::fs::write(&dll, b"dll").unwrap();
        let bin = |p: &str, path: &Path| Binary {
            platform: p.into(),
            path: path.to_path_buf(),
        };
        let out = dir.join("M.fmu");
        write_fmu(
            &out,
            &[
                bin("linux64", &so),
                bin("win64", &dll),
                bin("aarch64-linux", &so),
            ],
            contents(),
        )
        .unwrap();
        let mut z = zip::ZipArchive::new(std::fs::File::open(&out).unwrap()).unwrap();
        let names: Vec<String> = z.file_names().map(|n| n.unwrap().into_owned()).collect();
        for n in [
            "binaries/linux64/M.so",
            "binaries/win64/M.dll",
            "binaries/aarch64-linux/M.so",
            "documentation/licenses/license.txt",
        ] {
            assert!(names.iter().any(|x| x == n), "{n} in {names:?}");
        }
        let mut dll_bytes = Vec::new();
        io::Read::read_to_end(
            &mut z.by_name("binaries/win64/M.dll").unwrap(),
            &mut dll_bytes,
        )
        .unwrap();
        assert_eq!(dll_bytes, b"dll");
        for bad in [
            vec![],
            vec![bin("linux-x86_64", &so)],
            vec![bin("win64", &dll), bin("win64", &dll)],
        ] {
            let e = write_fmu(&dir.join("bad.fmu"), &bad, contents()).unwrap_err();
            assert_eq!(e.kind(), io::ErrorKind::InvalidInput, "{e}");
            assert!(!dir.join("bad.fmu").exists());
        }
        std::fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn this_build_has_a_standard_platform_folder() {
        assert!(binary_extension(platform()).is_some(), "{}", platform());
        assert_eq!(binary_extension("win64"), Some("dll"));
        assert_eq!(binary_extension("aarch64-linux"), Some("so"));
    }
}
