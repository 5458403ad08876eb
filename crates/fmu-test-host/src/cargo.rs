//! Building an FMU of this workspace from a test: the workspace root, the cargo target folder
//! and a cargo command run in it (what the suites' support modules need to find or build the
//! FMU they test when no environment variable names one).

use std::path::{Path, PathBuf};

/// The workspace root (this crate is `<root>/crates/fmu-test-host`).
pub fn workspace_root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
}

/// The cargo target folder of the running test binary: `$CARGO_TARGET_DIR` (a relative one
/// from the workspace root), else the one the binary was built in
/// (`<target>/<profile>/deps/<binary>`).
pub fn target_dir() -> PathBuf {
    if let Some(d) = std::env::var_os("CARGO_TARGET_DIR").filter(|d| !d.is_empty()) {
        let d = PathBuf::from(d);
        return if d.is_absolute() {
            d
        } else {
            workspace_root().join(d)
        };
    }
    let exe = std::env::current_exe().expect("current exe");
    exe.ancestors()
        .nth(3)
        .map(Path::to_path_buf)
        .unwrap_or_else(|| workspace_root().join("target"))
}

/// Run `cargo <args>` (the cargo running the tests, `$CARGO`) in the workspace root with
/// [`target_dir`] as its target folder; panics if it fails.
pub fn cargo(args: &[&str]) {
    let cargo = std::env::var_os("CARGO").unwrap_or_else(|| "cargo".into());
    let st = std::process::Command::new(cargo)
        .args(args)
        .env("CARGO_TARGET_DIR", target_dir())
        .current_dir(workspace_root())
        .status()
        .unwrap_or_else(|e| panic!("run cargo {}: {e}", args.join(" ")));
    assert!(st.success(), "cargo {} failed", args.join(" "));
}

/// The name of the running test binary without cargo's hash (`fmu_abi-0123abcd` →
/// `fmu_abi`): a folder name that stays the same across rebuilds.
pub fn test_binary_name() -> String {
    let exe = std::env::current_exe().expect("current exe");
    let stem = exe.file_stem().unwrap().to_string_lossy().into_owned();
    stem.rsplit_once('-')
        .map_or(stem.clone(), |(a, _)| a.to_string())
}
