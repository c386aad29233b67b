//! navsim: toposafe's own simulator of navground's Cross / HL / 2WDiff experiment (the one of
//! Toscano-Duran et al., XAI 2025), bit-exact with navground 0.2.2 (the paper's data) or 0.7.0,
//! selected by [`Semantics`].
//!
//! Units: metres, seconds, radians; all state is f32 as in navground (`ng_float_t = float`).

pub mod core;
pub mod semantics;
pub mod sim;
pub mod yaml;

pub use crate::yaml as config;
pub use sim::recording::positions;

pub use semantics::Semantics;
pub use sim::experiment::{CollisionRecord, RunOutcome, run, run_with};
pub use sim::sampling::SampledParams;
pub use sim::scenarios::init_world;
pub use sim::world::World;
pub use yaml::{ConfigError, ConfigWarning, ExperimentConfig, parse};
