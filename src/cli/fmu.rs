//! `pelvic-assist fmu`: package the FMU from the cdylib built beside this executable.

use std::path::Path;

use crate::error::{Error, Result};

/// Write the FMU to `out` (creating its folder) from the cdylib beside this executable.
pub(super) fn package_fmu(out: &Path) -> Result<()> {
    let exe = std::env::current_exe().map_err(Error::CurrentExe)?;
    let dir = exe.parent().ok_or(Error::ExeDir)?;
    let so = dir.join(pelvic_fmu::package::cdylib_name());
    if !so.exists() {
        return Err(Error::NoCdylib(so));
    }
    if let Some(parent) = out.parent().filter(|p| !p.as_os_str().is_empty()) {
        std::fs::create_dir_all(parent).map_err(Error::io(parent))?;
    }
    pelvic_fmu::package::build_fmu(out, &so).map_err(Error::io(out))?;
    say!("wrote {} (from {})", out.display(), so.display());
    Ok(())
}
