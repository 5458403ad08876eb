//! `pelvic-assist fmu`: package the FMU from the cdylib built beside this executable.

use std::path::Path;

use crate::error::{Error, Result};

/// Write the FMU to `out` (its folder must exist) from the cdylib beside this executable.
pub(super) fn package_fmu(out: &Path) -> Result<()> {
    // The one rule for outputs: the folder that holds the file must exist.
    crate::files::check_output_folder(out)?;
    let exe = std::env::current_exe().map_err(Error::CurrentExe)?;
    let dir = exe.parent().ok_or(Error::ExeDir)?;
    let so = dir.join(pelvic_fmu::package::cdylib_name());
    if !so.exists() {
        return Err(Error::NoCdylib(so));
    }
    pelvic_fmu::package::build_fmu(out, &so).map_err(Error::io(out))?;
    say!("wrote {} (from {})", out.display(), so.display());
    Ok(())
}
