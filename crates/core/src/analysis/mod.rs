//! Views of a design beyond its objective: the stability of its gait ([`stability`]) and what
//! it takes to build it ([`fabrication`]).
pub mod fabrication;
pub mod stability;
