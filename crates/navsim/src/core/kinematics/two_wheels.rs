//! Two-wheeled differential drive ("2WDiff") with navground's feasibility rule.

use crate::core::f32math::{cpp_clamp, cpp_min};
use crate::yaml::KinematicsConfig;

/// Derived 2WDiff limits. Twists are in the body frame: forward speed `v` (m/s, positive
/// forwards) and angular speed `ω` (rad/s, positive counter-clockwise).
///
/// ```
/// use navsim::core::kinematics::TwoWheels;
///
/// // Wheels 0.5 m apart, at most 1 m/s, forwards only.
/// let kin = TwoWheels {
///     wheel_axis: 0.5,
///     max_speed: 1.0,
///     max_forward: 1.0,
///     max_backward: 0.0,
///     max_angular: 4.0,
/// };
/// // Turning at 2 rad/s uses 2 * 0.5 / 2 = 0.5 m/s of each wheel's speed budget.
/// assert_eq!(kin.feasible(1.0, 2.0), (0.5, 2.0));
/// assert_eq!(kin.wheels(0.5, 2.0), (0.0, 1.0));
/// ```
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
    ///
    /// ```
    /// use navsim::ExperimentConfig;
    /// use navsim::core::kinematics::TwoWheels;
    ///
    /// // The paper's Thymio: wheel axis 0.094 m, max speed 0.166 m/s, other limits navground's
    /// // defaults (unbounded forward and angular speed, no reversing).
    /// let cfg = ExperimentConfig::paper_collision();
    /// let kin = TwoWheels::new(&cfg.scenario.groups[0].kinematics);
    /// assert_eq!((kin.max_speed, kin.max_forward, kin.max_backward), (0.166, f32::INFINITY, 0.0));
    /// // W = 2 V / wheel_axis = 0.332 / 0.094 = 3.5319... rad/s (spinning on the spot at full wheel
    /// // speed).
    /// assert!((kin.max_angular - 0.332 / 0.094).abs() < 1e-6);
    /// ```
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
    ///
    /// ```
    /// use navsim::core::kinematics::TwoWheels;
    /// use navsim::yaml::KinematicsConfig;
    ///
    /// // V = 1 m/s, W = min(2 * 1 / 0.5, 10) = 4 rad/s, no reversing.
    /// let kin = TwoWheels::new(&KinematicsConfig {
    ///     wheel_axis: 0.5,
    ///     max_speed: 1.0,
    ///     max_forward_speed: 1.0,
    ///     max_backward_speed: 0.0,
    ///     max_angular_speed: 10.0,
    /// });
    /// assert_eq!(kin.max_angular, 4.0);
    /// assert_eq!(kin.feasible(2.0, 0.0), (1.0, 0.0)); // speed capped at V
    /// assert_eq!(kin.feasible(1.0, 2.0), (0.5, 2.0)); // V - 2 * 0.5 / 2 = 0.5 m/s left
    /// assert_eq!(kin.feasible(0.0, 9.0), (0.0, 4.0)); // ω capped at W, nothing left for v
    /// assert_eq!(kin.feasible(-1.0, 0.0), (0.0, 0.0)); // cannot reverse
    /// ```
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
    ///
    /// ```
    /// use navsim::core::kinematics::TwoWheels;
    ///
    /// let kin = TwoWheels {
    ///     wheel_axis: 0.5,
    ///     max_speed: 1.0,
    ///     max_forward: 1.0,
    ///     max_backward: 0.0,
    ///     max_angular: 4.0,
    /// };
    /// // ω w / 2 = 2 * 0.5 / 2 = 0.5 m/s: the right wheel is faster for a left (positive) turn.
    /// assert_eq!(kin.wheels(1.0, 2.0), (0.5, 1.5));
    /// assert_eq!(kin.wheels(0.3, 0.0), (0.3, 0.3));
    /// ```
    #[inline]
    pub fn wheels(&self, v: f32, w: f32) -> (f32, f32) {
        let r = w * self.wheel_axis / 2.0;
        (v - r, v + r)
    }
}
