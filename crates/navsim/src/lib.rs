//! navsim: toposafe's own simulator of navground's Cross / HL / 2WDiff experiment (the one of
//! Toscano-Duran et al., XAI 2025), bit-exact with navground 0.2.2 (the paper's data) or 0.7.0,
//! selected by [`Semantics`].
//!
//! Units: metres, seconds, radians; all state is f32 as in navground (`ng_float_t = float`).
//! Positions and velocities are in the world frame unless a field says otherwise; angles are
//! counter-clockwise from the world x axis.
//!
//! Layout, as navground's own libraries:
//! * [`core`]: what one agent computes (the HL behaviour, its collision computation, 2WDiff
//!   kinematics, f32 math);
//! * [`sim`]: agents in a world, the Cross scenario, parameter sampling, a run and its
//!   position recording;
//! * [`yaml`]: the experiment schema and its parser;
//! * [`semantics`]: the one place where navground 0.2.2 and 0.7.0 differ.
//!
//! ```
//! let (cfg, warnings) = navsim::parse(navsim::config::COLLISION_YAML)?;
//! assert!(warnings.is_empty());
//! let mut cfg = cfg;
//! cfg.steps = 20;
//! let outcome = navsim::run(&cfg, 2, navsim::Semantics::V022);
//! assert_eq!(outcome.steps, 20);
//! # Ok::<(), navsim::ConfigError>(())
//! ```

#![warn(missing_docs)]

pub mod core;
pub mod semantics;
pub mod sim;
pub mod yaml;

/// The configuration module under its former name (`navsim::config::parse`, ...).
pub use crate::yaml as config;
pub use sim::recording::positions;

pub use semantics::Semantics;
pub use sim::experiment::{
    CollisionRecord, DEADLOCK_WINDOW_S, RunOutcome, is_deadlocked, run, run_with,
};
pub use sim::sampling::SampledParams;
pub use sim::scenarios::init_world;
pub use sim::world::World;
pub use yaml::{ConfigError, ConfigWarning, ExperimentConfig, parse};
