//! Views of a design beyond its objective: its periodic gait and Floquet multipliers
//! ([`periodic`], with [`multiple_shooting`] for strongly unstable gaits), the stability of its gait ([`stability`]), how robust that gait is to
//! perturbed starts, the stride time and the tolerances ([`robustness`], [`tolerance`]), on each
//! subject of a set ([`subjects`]) and
//! what it takes to build it ([`fabrication`]).
pub mod fabrication;
pub mod multiple_shooting;
pub mod periodic;
pub mod robustness;
pub mod stability;
pub mod subjects;
pub mod tolerance;
