//! Kinematics: which twists an agent can actually follow.

mod two_wheels;

pub use two_wheels::TwoWheels;
