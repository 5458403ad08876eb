//! Reports: figures of the tracking, the optimizer history and Monte-Carlo sensitivities, and the
//! study's report document.
//!
//! * [`plot`]: SVG and PNG figures rendered in Rust with an embedded font, so they are the
//!   same on any machine (no system fonts, no Python).
//!
//! What it may import: `pelvic_core`, the plotting crates and, for the study's report only,
//! [`crate::study`]'s result types; never [`crate::cli`].

pub mod plot;
