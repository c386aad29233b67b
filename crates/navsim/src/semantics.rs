//! The one place where navground 0.2.2 (the paper's data) and navground 0.7.0 (current) differ for
//! the Cross / HL / 2WDiff experiment. Everything else in the simulator is shared code.
//!
//! See `docs/simulator.md` for the full list:
//! pose integration, controller arrival and "still" test, command frame while braking,
//! stuck-test timing and `speed_tolerance` handling.

use crate::core::f32math::{PI_F, TWO_PI_F};
use std::fmt;
use std::str::FromStr;

/// Which navground version's semantics to reproduce.
///
/// ```
/// use navsim::Semantics;
///
/// assert_eq!(Semantics::default(), Semantics::V022);
/// assert_eq!("0.7".parse::<Semantics>(), Ok(Semantics::V070));
/// assert_eq!("navground-0.2.2".parse::<Semantics>(), Ok(Semantics::V022));
/// assert!("0.5".parse::<Semantics>().is_err());
/// assert_eq!(Semantics::V070.to_string(), "navground-0.7");
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Default)]
pub enum Semantics {
    /// navground 0.2.2: made the paper's datasets (default).
    #[default]
    V022,
    /// navground 0.7.0: current navground.
    V070,
}

impl Semantics {
    /// The CLI / config spelling.
    ///
    /// ```
    /// use navsim::Semantics;
    ///
    /// assert_eq!(Semantics::V022.name(), "navground-0.2");
    /// // The name parses back.
    /// assert_eq!(Semantics::V070.name().parse(), Ok(Semantics::V070));
    /// ```
    pub fn name(self) -> &'static str {
        match self {
            Semantics::V022 => "navground-0.2",
            Semantics::V070 => "navground-0.7",
        }
    }

    /// Controller speed tolerance actually used: 0.2.2's agent sampler has no `speed_tolerance`
    /// key and keeps the controller default 0.01; 0.7.0 applies the group value.
    ///
    /// ```
    /// use navsim::Semantics;
    ///
    /// // The paper's groups set `speed_tolerance: 0.02` (m/s); only 0.7.0 applies it.
    /// assert_eq!(Semantics::V022.speed_tolerance(Some(0.02)), 0.01);
    /// assert_eq!(Semantics::V070.speed_tolerance(Some(0.02)), 0.02);
    /// assert_eq!(Semantics::V070.speed_tolerance(None), 0.01);
    /// ```
    pub fn speed_tolerance(self, configured: Option<f32>) -> f32 {
        match self {
            Semantics::V022 => 0.01,
            Semantics::V070 => configured.unwrap_or(0.01),
        }
    }

    /// Controller "still" test on the twist `(vx, vy, ω)` and the previous command (m/s, rad/s).
    /// 0.2.2: twist speed only. 0.7.0: speed and angular speed of both the twist and the previous
    /// command.
    ///
    /// ```
    /// use navsim::Semantics;
    /// use navsim::semantics::StillTolerance;
    ///
    /// let tol = StillTolerance { speed: 0.01, angular: 0.01 };
    /// // Nearly no speed (0.005 m/s) but turning at 0.5 rad/s: still for 0.2.2, not for 0.7.0.
    /// let turning = [0.003, 0.004, 0.5];
    /// assert!(Semantics::V022.is_still(&tol, turning, [0.0; 3]));
    /// assert!(!Semantics::V070.is_still(&tol, turning, [0.0; 3]));
    /// // 0.7.0 also needs the previous command still.
    /// assert!(Semantics::V070.is_still(&tol, [0.0; 3], [0.0; 3]));
    /// assert!(!Semantics::V070.is_still(&tol, [0.0; 3], [0.1, 0.0, 0.0]));
    /// ```
    pub fn is_still(self, tol: &StillTolerance, twist: [f32; 3], prev_cmd: [f32; 3]) -> bool {
        let v = crate::core::f32math::norm2(twist[0], twist[1]);
        match self {
            Semantics::V022 => v < tol.speed,
            Semantics::V070 => {
                v < tol.speed
                    && twist[2].abs() < tol.angular
                    && crate::core::f32math::norm2(prev_cmd[0], prev_cmd[1]) < tol.speed
                    && prev_cmd[2].abs() < tol.angular
            }
        }
    }

    /// 0.7.0 replaces the behaviour target by `Stop` when a move action succeeds; 0.2.2 keeps the
    /// (satisfied) waypoint.
    ///
    /// ```
    /// use navsim::Semantics;
    ///
    /// assert!(!Semantics::V022.stop_target_on_arrival());
    /// assert!(Semantics::V070.stop_target_on_arrival());
    /// ```
    pub fn stop_target_on_arrival(self) -> bool {
        self == Semantics::V070
    }

    /// 0.2.2's controller returns the absolute zero twist without calling the behaviour when it
    /// has no action; 0.7.0 always calls the behaviour (which relaxes towards a stop).
    ///
    /// ```
    /// use navsim::Semantics;
    ///
    /// assert!(Semantics::V022.idle_controller_skips_behavior());
    /// assert!(!Semantics::V070.idle_controller_skips_behavior());
    /// ```
    pub fn idle_controller_skips_behavior(self) -> bool {
        self == Semantics::V022
    }

    /// 0.2.2's base behaviour returns the zero twist in the absolute frame when the target is
    /// satisfied, and the HL relaxation converts its result back to that frame.
    ///
    /// ```
    /// use navsim::Semantics;
    ///
    /// assert!(Semantics::V022.satisfied_cmd_is_absolute());
    /// assert!(!Semantics::V070.satisfied_cmd_is_absolute());
    /// ```
    pub fn satisfied_cmd_is_absolute(self) -> bool {
        self == Semantics::V022
    }

    /// 0.2.2 evaluates the stuck test at the start of the agent update (previous target and
    /// command); 0.7.0 after the new command is computed.
    ///
    /// ```
    /// use navsim::Semantics;
    ///
    /// assert!(Semantics::V022.stuck_test_before_control());
    /// assert!(!Semantics::V070.stuck_test_before_control());
    /// ```
    pub fn stuck_test_before_control(self) -> bool {
        self == Semantics::V022
    }

    /// Pose integration over `dt` (s) of an agent at `pos` (m) with orientation `theta` (rad),
    /// velocity `(vx, vy)` (m/s, world frame) and angular speed `w` (rad/s); returns the new
    /// position and orientation. 0.2.2: explicit Euler. 0.7.0: exact arc (Euler when `w == 0`).
    /// θ is never normalised.
    ///
    /// ```
    /// use navsim::Semantics;
    /// use navsim::core::f32math::HALF_PI_F;
    ///
    /// // 1 m/s along x while turning at π/2 rad/s, for 1 s.
    /// let (pos, theta) = Semantics::V022.integrate([0.0, 0.0], 0.0, 1.0, 0.0, HALF_PI_F, 1.0);
    /// assert_eq!((pos, theta), ([1.0, 0.0], HALF_PI_F)); // Euler: straight on, then turned
    /// // Exact: a quarter of a circle of radius v / ω = 2 / π m, ending at (2/π, 2/π).
    /// let (pos, theta) = Semantics::V070.integrate([0.0, 0.0], 0.0, 1.0, 0.0, HALF_PI_F, 1.0);
    /// let r = 2.0 / std::f32::consts::PI;
    /// assert!((pos[0] - r).abs() < 1e-6 && (pos[1] - r).abs() < 1e-6);
    /// assert_eq!(theta, HALF_PI_F);
    /// // Without turning both are Euler.
    /// let straight = Semantics::V070.integrate([1.0, 2.0], 0.5, 0.5, -1.0, 0.0, 0.5);
    /// assert_eq!(straight, ([1.25, 1.5], 0.5));
    /// ```
    #[inline]
    pub fn integrate(
        self,
        pos: [f32; 2],
        theta: f32,
        vx: f32,
        vy: f32,
        w: f32,
        dt: f32,
    ) -> ([f32; 2], f32) {
        match self {
            Semantics::V022 => ([pos[0] + dt * vx, pos[1] + dt * vy], theta + dt * w),
            Semantics::V070 => {
                if w != 0.0 {
                    let c = (w * dt).cos() - 1.0;
                    let s = (w * dt).sin();
                    let ddx = (s * vx + c * vy) / w;
                    let ddy = (-c * vx + s * vy) / w;
                    ([pos[0] + ddx, pos[1] + ddy], theta + dt * w)
                } else {
                    ([pos[0] + vx * dt, pos[1] + vy * dt], theta)
                }
            }
        }
    }

    /// `normalize_angle` of `a` (rad): f32 `fmod(a, 2π)` folded into [-π, π]. 0.2.2 compares the
    /// remainder with the double π, 0.7.0 with the f32 π (differs only for a remainder of exactly
    /// ±π_f).
    ///
    /// ```
    /// use navsim::Semantics;
    /// use navsim::core::f32math::{PI_F, TWO_PI_F};
    ///
    /// let sem = Semantics::V022;
    /// assert_eq!(sem.normalize(1.0), 1.0);
    /// assert_eq!(sem.normalize(1.5 * PI_F), 1.5 * PI_F - TWO_PI_F); // -π/2
    /// assert_eq!(sem.normalize(7.0), 7.0 - TWO_PI_F); // fmod(7, 2π) = 0.7168
    /// // π_f = 3.14159274 exceeds the double π = 3.14159265...: 0.2.2 folds it to -π_f, 0.7.0
    /// // keeps it.
    /// assert_eq!(Semantics::V022.normalize(PI_F), -PI_F);
    /// assert_eq!(Semantics::V070.normalize(PI_F), PI_F);
    /// ```
    #[inline]
    pub fn normalize(self, a: f32) -> f32 {
        // fmod(a, 2π) is exact; it is `a` itself when |a| < 2π
        let r = if a.abs() < TWO_PI_F {
            a
        } else {
            fmod_two_pi(a)
        };
        let (below, above) = match self {
            Semantics::V022 => (
                (r as f64) < -std::f64::consts::PI,
                (r as f64) > std::f64::consts::PI,
            ),
            Semantics::V070 => (r < -PI_F, r > PI_F),
        };
        if below {
            r + TWO_PI_F
        } else if above {
            r - TWO_PI_F
        } else {
            r
        }
    }
}

/// `fmod(a, 2π)` (`a % TWO_PI_F`), without the library call where HL's angles lie: for
/// 2π < |a| < 4π the quotient truncates to ±1 and `a ∓ 2π` is exact (Sterbenz: the operands are
/// within a factor of 2), so the result is fmod's, bit for bit; it is tested exhaustively over
/// every f32 of that domain (`fmod_two_pi_equals_fmod_on_its_whole_domain`). Elsewhere (|a| ≤ 2π
/// exactly, |a| ≥ 4π, NaN, infinities) it is fmod itself. Measured: the software `fmodf` was
/// 2 % of a collision run's instructions (docs/simulator.md).
///
/// ```
/// use navsim::semantics::fmod_two_pi;
/// use navsim::core::f32math::TWO_PI_F;
/// assert_eq!(fmod_two_pi(TWO_PI_F + 1.0), (TWO_PI_F + 1.0) % TWO_PI_F);
/// assert_eq!(fmod_two_pi(-TWO_PI_F).to_bits(), (-0.0f32).to_bits()); // fmod's sign of zero
/// assert_eq!(fmod_two_pi(100.0), 100.0 % TWO_PI_F);
/// ```
#[inline]
pub fn fmod_two_pi(a: f32) -> f32 {
    const FOUR_PI_F: f32 = 2.0 * TWO_PI_F;
    if a > TWO_PI_F && a < FOUR_PI_F {
        a - TWO_PI_F
    } else if a < -TWO_PI_F && a > -FOUR_PI_F {
        a + TWO_PI_F
    } else {
        fmod_call(a)
    }
}

/// `a % TWO_PI_F` out of line: LLVM treats `%` on floats as free of side effects and may compute
/// it before the branch above, calling the software `fmodf` for every angle (measured: 141k
/// calls per collision run once the surrounding code changed, against 1,132 that need it).
#[cold]
#[inline(never)]
fn fmod_call(a: f32) -> f32 {
    a % TWO_PI_F
}

/// Controller tolerances for the "still" test.
///
/// ```
/// use navsim::Semantics;
/// use navsim::semantics::StillTolerance;
///
/// let tol = StillTolerance { speed: 0.01, angular: 0.01 };
/// // 0.2.2 tests the twist's speed only: 0.02 m/s is moving, 0.005 m/s is still.
/// assert!(!Semantics::V022.is_still(&tol, [0.02, 0.0, 0.0], [0.0; 3]));
/// assert!(Semantics::V022.is_still(&tol, [0.005, 0.0, 0.0], [0.0; 3]));
/// ```
#[derive(Clone, Copy, Debug)]
pub struct StillTolerance {
    /// Speed under which the agent is still (m/s).
    pub speed: f32,
    /// Angular speed under which the agent is still (rad/s; 0.7.0 only).
    pub angular: f32,
}

impl fmt::Display for Semantics {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

impl FromStr for Semantics {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, String> {
        match s {
            "navground-0.2" | "navground-0.2.2" | "0.2" | "0.2.2" => Ok(Semantics::V022),
            "navground-0.7" | "navground-0.7.0" | "0.7" | "0.7.0" => Ok(Semantics::V070),
            _ => Err(format!(
                "unknown semantics `{s}` (expected navground-0.2 or navground-0.7)"
            )),
        }
    }
}
