//! Experiment configuration in navground's own YAML schema (the subset the Cross / HL / 2WDiff
//! experiment uses). Keys navground knows but toposafe ignores produce [`ConfigWarning`]s; keys
//! navground does not know are errors naming the key path and the closest valid key.

mod error;
mod paper;
mod parser;
mod scalars;
mod schema;

pub use error::{ConfigError, ConfigWarning, SUPPORTED, Unused};
pub use paper::{COLLISION_YAML, DEADLOCK_YAML};
pub use parser::parse;
pub use schema::{CrossConfig, ExperimentConfig, GroupConfig, HlConfig, KinematicsConfig, Param};

#[cfg(test)]
mod range_tests;
