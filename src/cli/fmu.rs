//! `pelvic-assist fmu`: package the FMU from the cdylib built beside this executable.

use std::path::Path;

use crate::error::{Error, Result};

/// Write the host-only FMU to `out` (creating its folder) from the cdylib beside this
/// executable; an archive at `out` that holds another platform is not replaced.
pub(super) fn package_fmu(out: &Path) -> Result<()> {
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
    if let Some(parent) = out.parent().filter(|p| !p.as_os_str().is_empty()) {
        std::fs::create_dir_all(parent).map_err(Error::io(parent))?;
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
