//! Views of a design beyond its objective: its periodic gait and Floquet multipliers
//! ([`periodic`]), the stability of its gait ([`stability`]) and what
//! it takes to build it ([`fabrication`]).
pub mod fabrication;
pub mod periodic;
pub mod stability;
