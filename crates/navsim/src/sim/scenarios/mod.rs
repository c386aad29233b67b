//! Scenarios: how a run's initial world is built.

pub mod cross;

pub use cross::init_world;
