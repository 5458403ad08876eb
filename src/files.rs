//! Reading and writing the application's files, with errors that name the file.

use std::path::Path;

use crate::error::{Error, Result};

pub use atomic_file::{JSON_CAP_BYTES, TRIAL_CAP_BYTES};

/// Read a JSON input (design, job, sweep spec, study, gait reference): a regular file of at
/// most [`JSON_CAP_BYTES`] (64 MiB), else an error naming the file and the cap.
pub fn read_text(path: &Path) -> Result<String> {
    read_text_capped(path, JSON_CAP_BYTES)
}

/// Read a regular text file of at most `cap_bytes`, else an error naming the file and the cap.
pub fn read_text_capped(path: &Path, cap_bytes: u64) -> Result<String> {
    atomic_file::read_text_bounded(path, cap_bytes).map_err(Error::io(path))
}

/// Write a text file whole or not at all ([`write_atomic`]).
pub fn write_text(path: &Path, text: &str) -> Result<()> {
    write_atomic(path, text.as_bytes()).map_err(Error::io(path))
}

/// Write `bytes` to `path` whole or not at all, through the workspace's one writer
/// (`atomic_file::write`: a private, unpredictably named temporary file created with `O_EXCL`
/// in the target's folder, fsynced, renamed over `path`, the folder fsynced). A symlink planted
/// in the folder is never followed; a failed write leaves `path` as it was and no temporary.
pub fn write_atomic(path: &Path, bytes: &[u8]) -> std::io::Result<()> {
    atomic_file::write(path, bytes)
}

/// Refuse, before any work, an output file whose folder does not exist.
pub fn check_output_folder(path: &Path) -> Result<()> {
    match path.parent().filter(|d| !d.as_os_str().is_empty()) {
        Some(dir) if !dir.is_dir() => Err(Error::io(path)(std::io::Error::new(
            std::io::ErrorKind::NotFound,
            format!("its folder {} does not exist", dir.display()),
        ))),
        _ => Ok(()),
    }
}

/// Create the output folder `dir` of a command whose `--out` is a folder (sweep, study): the
/// folder itself if missing, never its parents (the rule of [`check_output_folder`]: the folder
/// that holds an output must exist).
pub fn create_out_folder(dir: &Path) -> Result<()> {
    if dir.is_dir() {
        return Ok(());
    }
    check_output_folder(dir)?;
    std::fs::create_dir(dir).map_err(Error::io(dir))
}

/// `value` as pretty JSON, to be written to `path` (named in the error).
pub fn to_json<T: serde::Serialize + ?Sized>(path: &Path, value: &T) -> Result<String> {
    serde_json::to_string_pretty(value).map_err(Error::json(path))
}

/// A result as pretty JSON, to be written to `path`, read back before it is returned: serde_json
/// writes a NaN or an infinity as `null`, which a number field does not read back, so a
/// non-finite number in a result is an error ([`Error::NotFinite`]) and never a file. (A NaN in
/// an optional field reads back as "absent", which is what it means there.)
pub fn result_json<T: serde::Serialize + serde::de::DeserializeOwned>(
    path: &Path,
    value: &T,
) -> Result<String> {
    let text = to_json(path, value)?;
    serde_json::from_str::<T>(&text).map_err(|source| Error::NotFinite {
        path: path.to_path_buf(),
        source,
    })?;
    Ok(text)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[derive(serde::Serialize, serde::Deserialize)]
    struct Rms {
        rms_rad: [f64; 3],
        support_n: f64,
        optional_rho: Option<f64>,
    }

    #[test]
    fn a_result_with_a_non_finite_number_is_refused_not_written_as_null() {
        let path = Path::new("r.json");
        let ok = Rms {
            rms_rad: [0.1, 0.2, 0.3],
            support_n: 500.0,
            optional_rho: None,
        };
        assert!(result_json(path, &ok).is_ok());
        for bad in [
            Rms {
                rms_rad: [0.1, f64::NAN, 0.3],
                ..ok
            },
            Rms {
                support_n: f64::INFINITY,
                ..ok
            },
        ] {
            let e = result_json(path, &bad).unwrap_err().to_string();
            assert!(
                e.contains("r.json") && e.contains("not a finite number"),
                "{e}"
            );
            // The plain writer would have written null there.
            assert!(to_json(path, &bad).unwrap().contains("null"));
        }
    }

    #[test]
    fn an_atomic_write_leaves_the_whole_file_and_no_temporary() {
        let dir = std::env::temp_dir().join(format!("pelvic-atomic-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let path = dir.join("a.csv");
        std::fs::write(&path, "old").unwrap();
        write_text(&path, "new text").unwrap();
        assert_eq!(std::fs::read_to_string(&path).unwrap(), "new text");
        let names: Vec<_> = std::fs::read_dir(&dir).unwrap().flatten().collect();
        assert_eq!(names.len(), 1, "no temporary file is left");
        // A write that cannot happen (the folder is gone) leaves nothing behind.
        std::fs::remove_dir_all(&dir).unwrap();
        assert!(write_text(&path, "x").is_err());
        assert!(!dir.exists());
    }
}
