//! The agent-level core, as navground's `core` library: behaviours, the collision computation
//! they rely on, kinematics and the f32 math shared by all of them. Nothing here knows about a
//! world, a scenario or a run.

pub mod atan2f;
pub mod behaviors;
pub mod collision_computation;
pub mod f32math;
pub mod kinematics;
pub mod simd;
pub mod sincosf;
