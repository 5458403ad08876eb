//! The `.fmu` archive: `modelDescription.xml`, `binaries/<platform>/<modelIdentifier>.<ext>`,
//! `documentation/index.html` and any resources, deflate-compressed, forward slashes, fixed
//! timestamps (the archive is reproducible).

use std::io::{self, Write};
use std::path::Path;

/// The FMI platform folder of this build (`binaries/<platform>`).
pub fn platform() -> &'static str {
    if cfg!(all(target_os = "linux", target_pointer_width = "64")) {
        "linux64"
    } else if cfg!(all(target_os = "linux", target_pointer_width = "32")) {
        "linux32"
    } else if cfg!(all(target_os = "windows", target_pointer_width = "64")) {
        "win64"
    } else if cfg!(all(target_os = "windows", target_pointer_width = "32")) {
        "win32"
    } else if cfg!(target_os = "macos") {
        "darwin64"
    } else {
        "unknown"
    }
}

/// File name of the binary inside the FMU (`<modelIdentifier>.so` on Linux).
pub fn binary_name(model_identifier: &str) -> String {
    let ext = if cfg!(target_os = "windows") {
        "dll"
    } else if cfg!(target_os = "macos") {
        "dylib"
    } else {
        "so"
    };
    format!("{model_identifier}.{ext}")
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

/// What goes into an archive besides the binary.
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
}

/// Write the FMU archive to `out_path` with the shared library at `so_path` as the binary:
/// `modelDescription.xml`, `binaries/<platform>/<modelIdentifier>.<ext>`,
/// `documentation/index.html`, then the resources. Written to a temporary file first and
/// renamed.
pub fn write_fmu(out_path: &Path, so_path: &Path, contents: Contents<'_>) -> io::Result<()> {
    use zip::write::SimpleFileOptions;
    let binary = std::fs::read(so_path).map_err(|e| {
        io::Error::new(
            e.kind(),
            format!("cannot read the FMU binary {}: {e}", so_path.display()),
        )
    })?;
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
        let mut entries: Vec<(String, Vec<u8>, u32)> = vec![
            (
                "modelDescription.xml".into(),
                contents.model_description.as_bytes().to_vec(),
                0o644,
            ),
            (
                format!(
                    "binaries/{}/{}",
                    platform(),
                    binary_name(contents.model_identifier)
                ),
                binary,
                0o755,
            ),
            (
                "documentation/index.html".into(),
                contents.documentation_html.as_bytes().to_vec(),
                0o644,
            ),
        ];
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
