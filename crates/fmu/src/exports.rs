//! The exports of the FMU's shared library: the 44 FMI 2.0 and the 75 FMI 3.0 functions of
//! [`PelvisFmu`], each a one-line call into the generic glue (`fmi_glue::fmi2::abi`,
//! `fmi_glue::fmi3::abi`), and nothing else. One library serves both FMUs (the FMI 2.0 and
//! the FMI 3.0 archive): the two versions' names do not clash.
//!
//! `#[no_mangle]` and the forwarding `unsafe` blocks the macro expands to count as unsafe
//! code: this module is the one place of the crate allowed it (`#[allow(unsafe_code)]` in
//! `lib.rs`); it holds the macro call only.

use crate::PelvisFmu;

fmi_glue::export_fmi2!(PelvisFmu);
fmi_glue::export_fmi3!(PelvisFmu);
