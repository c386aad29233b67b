//! The simulation, as navground's `sim` library: agents in a world, the Cross scenario that
//! builds it, parameter sampling, one experimental run and what it records.

pub mod agents;
pub mod experiment;
pub mod recording;
pub mod rng;
pub mod sampling;
pub mod scenarios;
pub mod world;
