//! The exports of the FMU's shared library: the 34 FMI 2.0 functions of [`HipController`],
//! each a one-line call into the generic glue (`fmi_glue::abi`), and nothing else.
//!
//! `#[no_mangle]` and the forwarding `unsafe` blocks the macro expands to count as unsafe
//! code: this module is the one place of the crate allowed it (`#[allow(unsafe_code)]` in
//! `lib.rs`); it holds the macro call only.

use crate::HipController;

fmi_glue::export_fmi2!(HipController);
