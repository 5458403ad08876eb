//! The shared library of `PelvicAssist.fmu` (`binaries/<platform>/PelvicAssist.so` in the
//! archive): the 34 FMI 2.0 functions of [`pelvic_fmu::PelvisFmu`], exported through the
//! generic glue of `fmi2_glue`, and nothing else. `fmu_build` builds and packages it.
#![deny(unsafe_code)]
#![deny(missing_docs)]

/// The exports. `#[no_mangle]` and the forwarding `unsafe` blocks the macro expands to count
/// as unsafe code: this module, which holds nothing else, is the one place allowed to.
#[allow(unsafe_code)]
pub mod exports {
    fmi2_glue::export_fmi2!(pelvic_fmu::PelvisFmu);
}
