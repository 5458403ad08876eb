//! Reports: figures of the tracking, the optimizer history and Monte-Carlo sensitivities, and the
//! study's report document.
//!
//! * [`plot`]: SVG and PNG figures rendered in Rust with an embedded font, so they are the
//!   same on any machine (no system fonts, no Python);
//! * [`document`]: a generic document (headings, paragraphs, tables, images) rendered to
//!   Markdown and HTML;
//! * [`study_report`]: the study's report, built from its result, with its section
//!   [`lasting_report`] ("gaits that last");
//! * [`sweep_report`]: a sweep's report, built from its plan and results;
//! * [`readme_blocks`]: the README's generated blocks, the study snapshot's numbers.
//! * [`subjects_report`]: the table "one device, many patients" of both.
//!
//! What it may import: `pelvic_core`, the plotting crates and, for [`study_report`],
//! [`lasting_report`] and [`sweep_report`] only, the result types: the study's from
//! [`crate::results`] (never the study's own module, which imports this one), the sweep's from
//! [`crate::sweep`]; never [`crate::cli`]. [`plot`] and [`document`] import nothing of this
//! crate.

pub mod document;
pub mod lasting_report;
pub mod plot;
pub mod readme_blocks;
pub mod study_report;
pub mod subjects_report;
pub mod sweep_report;
