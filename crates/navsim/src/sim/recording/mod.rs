//! What a run records beyond its outcome.

pub mod positions;
