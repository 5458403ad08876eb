//! What the command-line tests share: the binary, its stderr, a temporary path per test.
// Each test file is its own crate and uses a subset of these.
#![allow(dead_code)]

use std::path::PathBuf;
use std::process::{Command, Output};

/// The `pelvic-assist` binary Cargo built for these tests.
pub fn cli() -> Command {
    Command::new(env!("CARGO_BIN_EXE_pelvic-assist"))
}

/// Run the binary with `args` and wait for it.
pub fn run(args: &[&str]) -> Output {
    cli().args(args).output().expect("run the command line")
}

/// What the run wrote to stderr.
pub fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

/// `pelvic-{group}-{pid}-{name}` in the temporary folder (not created): one name per test
/// and per test process.
pub fn temp_path(group: &str, name: &str) -> PathBuf {
    std::env::temp_dir().join(format!("pelvic-{group}-{}-{name}", std::process::id()))
}

/// [`temp_path`] as a fresh, empty folder.
pub fn fresh_dir(group: &str, name: &str) -> PathBuf {
    let d = temp_path(group, name);
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}
