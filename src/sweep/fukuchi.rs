//! The 8 Fukuchi 2018 subjects of a sweep's `"fukuchi"` entry: the core's subject set
//! ([`pelvic_core::subjects`], where the table, the estimates and the references are read), its
//! errors as the sweep spec's.

pub use pelvic_core::subjects::FukuchiSubject;

use super::error::SweepError;

/// The 8 subjects, in the table's order.
pub fn subjects() -> Result<Vec<FukuchiSubject>, SweepError> {
    pelvic_core::subjects::fukuchi().map_err(|e| SweepError::Spec(e.to_string()))
}
