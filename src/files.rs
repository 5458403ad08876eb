//! Reading and writing the application's files, with errors that name the file.

use std::path::Path;

use crate::error::{Error, Result};

/// Read a text file.
pub fn read_text(path: &Path) -> Result<String> {
    std::fs::read_to_string(path).map_err(Error::io(path))
}

/// Write a text file.
pub fn write_text(path: &Path, text: &str) -> Result<()> {
    std::fs::write(path, text).map_err(Error::io(path))
}

/// `value` as pretty JSON, to be written to `path` (named in the error).
pub fn to_json<T: serde::Serialize + ?Sized>(path: &Path, value: &T) -> Result<String> {
    serde_json::to_string_pretty(value).map_err(Error::json(path))
}
