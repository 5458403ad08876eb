//! HipController.fmu for the C-ABI tests: `$PELVIC_CONTROLLER_FMU`, else packaged by
//! `fmu_build` (`cargo run --release -p fmu_build`, run once per process, a no-op build when
//! up to date) into `<target>/fmu/host/HipController.fmu` (a plain `fmu_build` is host-only); loaded with the workspace's one FMU test
//! host (`fmu-test-host`), which unpacks it, reads its modelDescription.xml and binds the FMI
//! 2.0 functions of the binary for this platform.
#![allow(dead_code)]

pub use fmu_test_host::*;
use std::path::PathBuf;
use std::sync::OnceLock;

/// An instance of the controller FMU.
pub type Inst = fmu_test_host::Inst<'static>;

/// `<target>/fmu/host/HipController.fmu`, written by `cargo run --release -p fmu_build`.
fn build() -> PathBuf {
    cargo::cargo(&["run", "--release", "-p", "fmu_build"]);
    cargo::target_dir()
        .join("fmu")
        .join("host")
        .join("HipController.fmu")
}

/// The FMU, built and loaded once per process.
pub fn fmu() -> &'static Fmu {
    static FMU: OnceLock<Fmu> = OnceLock::new();
    FMU.get_or_init(|| Fmu::load(&env_path("PELVIC_CONTROLLER_FMU").unwrap_or_else(build)))
}

/// A Co-Simulation instance named `ctrl` with the FMU's GUID.
pub fn instance() -> Inst {
    fmu().instance("ctrl")
}
