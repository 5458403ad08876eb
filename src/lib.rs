//! pelvic-assist, the application: the paper's study and its report and figures. The command
//! line (`src/main.rs`) drives it; the physics is `pelvic_core`, the FMU `pelvic_fmu`.
#![deny(unsafe_code)]

pub mod report;
pub mod study;
