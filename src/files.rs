//! Reading and writing the application's files, with errors that name the file.

use std::path::Path;

use crate::error::{Error, Result};

/// Read a text file.
pub fn read_text(path: &Path) -> Result<String> {
    std::fs::read_to_string(path).map_err(Error::io(path))
}

/// Write a text file whole or not at all ([`write_atomic`]).
pub fn write_text(path: &Path, text: &str) -> Result<()> {
    write_atomic(path, text.as_bytes()).map_err(Error::io(path))
}

/// Write `bytes` to `path` whole or not at all: to a temporary name beside it
/// (`.<name>.tmp-<pid>`), then renamed over `path` (a rename within a folder is atomic), so a
/// run that is killed or fails leaves each of its files complete or absent. The temporary file
/// is removed when writing fails.
pub fn write_atomic(path: &Path, bytes: &[u8]) -> std::io::Result<()> {
    let name = path
        .file_name()
        .ok_or_else(|| std::io::Error::new(std::io::ErrorKind::InvalidInput, "not a file name"))?;
    let tmp = path.with_file_name(format!(
        ".{}.tmp-{}",
        name.to_string_lossy(),
        std::process::id()
    ));
    let res = std::fs::write(&tmp, bytes).and_then(|()| std::fs::rename(&tmp, path));
    if res.is_err() {
        let _ = std::fs::remove_file(&tmp);
    }
    res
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

/// `value` as pretty JSON, to be written to `path` (named in the error).
pub fn to_json<T: serde::Serialize + ?Sized>(path: &Path, value: &T) -> Result<String> {
    serde_json::to_string_pretty(value).map_err(Error::json(path))
}

#[cfg(test)]
mod tests {
    use super::*;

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
