//! navsim: toposafe's own simulator of navground's Cross / HL / 2WDiff experiment (the one of
//! Toscano-Duran et al., XAI 2025), bit-exact with navground 0.2.2 (the paper's data) or 0.7.0,
//! selected by [`Semantics`].
//!
//! Units: metres, seconds, radians; all state is f32 as in navground (`ng_float_t = float`).

pub mod config;
pub mod f32math;
pub mod hl;
pub mod kinematics;
pub mod positions;
pub mod rng;
pub mod run;
pub mod scenario;
pub mod semantics;
pub mod world;

pub use config::{ConfigError, ConfigWarning, ExperimentConfig, parse};
pub use run::{RunOutcome, run, run_with};
pub use scenario::{SampledParams, init_world};
pub use semantics::Semantics;
pub use world::{CollisionRecord, World};
