//! `pelvic-assist fmu`: package the FMU from the cdylib built beside this executable.

use std::path::Path;

use crate::error::{Error, Result};

/// Where `pelvic-assist fmu` writes by default (relative to the working folder): beside, never
/// over, the portable FMU of `scripts/cross-build.sh` in `target/fmu/`.
pub(super) const DEFAULT_OUT: &str = "target/fmu/host/PelvicAssist.fmu";

/// Write the host-only FMU to `out` from the cdylib beside this executable; an archive at `out`
/// that holds another platform is not replaced. The default folder (`target/fmu/host/`) is
/// created; any other `--out` follows the rule for outputs: its folder must exist.
pub(super) fn package_fmu(out: &Path) -> Result<()> {
    if out == Path::new(DEFAULT_OUT) {
        // The build's own folder (no user path): created with its parents.
        let folder = Path::new(DEFAULT_OUT).parent().unwrap_or(Path::new("."));
        std::fs::create_dir_all(folder).map_err(Error::io(folder))?;
    }
    // The one rule for outputs: the folder that holds the file must exist.
    crate::files::check_output_folder(out)?;
    let exe = std::env::current_exe().map_err(Error::CurrentExe)?;
    let dir = exe.parent().ok_or(Error::ExeDir)?;
    let so = dir.join(pelvic_fmu::package::cdylib_name());
    if !so.exists() {
        return Err(Error::NoCdylib(so));
    }
    let existing = pelvic_fmu::package::platforms_in(out)
        .map_err(Error::io(out))?
        .unwrap_or_default();
    let native = pelvic_fmu::package::platform();
    if existing.iter().any(|p| p.fmi2 != native) {
        return Err(Error::WouldDropPlatforms {
            path: out.to_path_buf(),
            existing: existing.iter().map(|p| p.fmi2).collect(),
            new: native,
        });
    }
    pelvic_fmu::package::build_fmu(out, &so).map_err(Error::io(out))?;
    say!(
        "wrote {} (from {}; host-only: binaries/{native} of this machine's build; the portable \
         FMU is `bash scripts/cross-build.sh`)",
        out.display(),
        so.display()
    );
    Ok(())
}
