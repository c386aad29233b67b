//! Two-wheeled differential drive ("2WDiff") with navground's feasibility rule.

use crate::core::f32math::{cpp_clamp, cpp_min};
use crate::yaml::KinematicsConfig;

/// Derived 2WDiff limits. Twists are in the body frame: forward speed `v` (m/s, positive
/// forwards) and angular speed `ω` (rad/s, positive counter-clockwise).
#[derive(Debug, Clone, Copy)]
pub struct TwoWheels {
    /// Distance between the wheels (m).
    pub wheel_axis: f32,
    /// Effective max speed `V = min(max(max_backward, max_forward), max_speed)` (m/s).
    pub max_speed: f32,
    /// Max forward speed (m/s).
    pub max_forward: f32,
    /// Max backward speed (m/s, non-negative; 0 = cannot reverse).
    pub max_backward: f32,
    /// Effective max angular speed `W = min(2 V / wheel_axis, max_angular_speed)` (rad/s).
    pub max_angular: f32,
}

impl TwoWheels {
    /// The limits of a `2WDiff` kinematics config.
    pub fn new(c: &KinematicsConfig) -> Self {
        let v = c
            .max_backward_speed
            .max(c.max_forward_speed)
            .min(c.max_speed);
        let w = (2.0 * v / c.wheel_axis).min(c.max_angular_speed);
        Self {
            wheel_axis: c.wheel_axis,
            max_speed: v,
            max_forward: c.max_forward_speed,
            max_backward: c.max_backward_speed,
            max_angular: w,
        }
    }

    /// navground's `feasible(v, ω)`: clamps ω to `±W`, then `v` to
    /// `[-min(max_backward, V - |ω| w/2), min(max_forward, V - |ω| w/2)]` with `w` the wheel
    /// axis; returns the feasible `(v, ω)`.
    #[inline]
    pub fn feasible(&self, v: f32, w: f32) -> (f32, f32) {
        let w = cpp_clamp(w, -self.max_angular, self.max_angular);
        let vmax = self.max_speed - w.abs() * self.wheel_axis / 2.0;
        let v = cpp_clamp(
            v,
            -cpp_min(self.max_backward, vmax),
            cpp_min(self.max_forward, vmax),
        );
        (v, w)
    }

    /// Left and right wheel speeds (m/s) of the body twist `(v, ω)`: `(v - ω w/2, v + ω w/2)`.
    #[inline]
    pub fn wheels(&self, v: f32, w: f32) -> (f32, f32) {
        let r = w * self.wheel_axis / 2.0;
        (v - r, v + r)
    }
}
