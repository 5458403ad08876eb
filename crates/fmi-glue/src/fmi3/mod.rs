//! FMI 3.0, Model Exchange and Co-Simulation: the `modelDescription.xml` writer
//! ([`schema`]).

pub mod schema;
