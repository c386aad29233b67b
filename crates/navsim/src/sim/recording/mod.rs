//! What a run records beyond its outcome.

mod npy;
pub mod positions;
