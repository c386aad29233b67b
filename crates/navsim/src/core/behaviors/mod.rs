//! Navigation behaviours: from a target and the perceived neighbours to a command.

pub mod blocking;
pub mod hl;

pub use hl::Hl;
