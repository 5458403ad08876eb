//! Design optimization: the pelvic-device problem on top of the generic CMA-ES
//! ([`problem`]), the objectives ([`objective`], the robust one in [`robust`]) and the optimizer
//! job ([`job`]).
pub mod job;
pub mod objective;
pub mod problem;
pub mod robust;
