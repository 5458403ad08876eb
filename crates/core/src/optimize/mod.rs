//! Design optimization: the pelvic-device problem on top of the generic CMA-ES
//! ([`problem`]) and the optimizer job ([`job`]).
pub mod job;
pub mod objective;
pub mod problem;
