//! The HL ("human-like", Guzzi et al. 2013) behaviour: direction search over dynamic free
//! distances, static free distance speed limit, in navground's f32 operation order.

use crate::core::atan2f::atan2;
use crate::core::behaviors::blocking::Blocking;
use crate::core::collision_computation::{
    Neighbour, Neighbours, Sensor, free_distance, static_free_distance,
};
use crate::core::f32math::{cpp_clamp, cpp_min, norm2, rotate};
use crate::core::kinematics::TwoWheels;
use crate::semantics::Semantics;

/// Per-agent HL constants (derived once per run).
///
/// ```
/// use navsim::core::behaviors::Hl;
/// use std::f32::consts::{FRAC_PI_2, PI};
///
/// // 0.5 m/s, 4 rad/s, horizon 5 m, σ = -0.1 m (clamped to 0), τ 0.125 s, η 0.5 s, aperture π,
/// // 101 directions, barrier angle π/2, ε 0, rotation τ 0.5 s.
/// let hl = Hl::new(0.5, 4.0, 5.0, -0.1, 0.125, 0.5, PI, 101.0, FRAC_PI_2, 0.0, 0.5);
/// assert_eq!(hl.safety_margin, 0.0);
/// assert_eq!(hl.cos_barrier, FRAC_PI_2.cos());
/// // Search steps of 2π / 101 rad, from 0 while below 1.6 rad: 0, da, ..., 25 da (25 da = 1.555).
/// assert_eq!(hl.angs.len(), 26);
/// ```
#[derive(Debug, Clone)]
pub struct Hl {
    /// Target speed (m/s), `clamp(optimal_speed, ±V)` with `V` the kinematics' max speed.
    pub speed: f32,
    /// Max angular speed of a command (rad/s), `clamp(optimal_angular_speed, ±W)`.
    pub angular_speed: f32,
    /// Distance up to which obstacles are considered (m).
    pub horizon: f32,
    /// Safety margin σ added to both radii (m, `max(0, configured)`).
    pub safety_margin: f32,
    /// Relaxation time of the wheel speeds towards the new command (s; 0 disables relaxation).
    pub tau: f32,
    /// Time to collision kept: the speed is limited to `static free distance / eta` (s).
    pub eta: f32,
    /// Half-width of the searched directions around the agent's heading (rad).
    pub aperture: f32,
    /// An overlapping neighbour closer than this angle to a direction blocks it (rad).
    pub barrier_angle: f32,
    /// `cos(barrier_angle)`.
    pub cos_barrier: f32,
    /// A neighbour closer than `epsilon` beyond contact is pushed out to that distance (m).
    pub epsilon: f32,
    /// Time to turn towards the desired direction: `ω = angle error / rotation_tau` (s).
    pub rotation_tau: f32,
    /// Search angles `ang_j` (f32 accumulation of `da = 2 aperture / resolution`, `ang_j < 1.6`),
    /// their `cos`, `sin` and lower bounds, in search order.
    pub angs: Vec<Angle>,
    /// Every candidate lies within the aperture when the target's bearing from the heading,
    /// `rel` reduced to `[−π, π]`, is below this in magnitude (rad; NaN: never):
    /// `min(aperture, π) − max ang − 10⁻³` (see [`Hl::all_inside`]).
    inside_limit: f64,
}

/// One search angle magnitude and a lower bound of every distance-to-virtual-target of the
/// candidates at this or a larger angle (used to stop the search early without changing its
/// result).
///
/// ```
/// use navsim::core::behaviors::Hl;
/// use std::f32::consts::FRAC_PI_2;
///
/// // Aperture 1 rad, 4 directions: da = 2 * 1 / 4 = 0.5 rad, angles 0, 0.5, 1, 1.5 (< 1.6).
/// let hl = Hl::new(0.5, 4.0, 5.0, 0.0, 0.0, 0.5, 1.0, 4.0, FRAC_PI_2, 0.0, 0.5);
/// let angs: Vec<f32> = hl.angs.iter().map(|a| a.ang).collect();
/// assert_eq!(angs, [0.0, 0.5, 1.0, 1.5]);
/// let a = hl.angs[2];
/// assert_eq!((a.cos, a.sin), (1.0f32.cos(), 1.0f32.sin()));
/// // The first angle bounds nothing; the others stay below horizon * sin(ang).
/// assert_eq!(hl.angs[0].lower_bound, f64::NEG_INFINITY);
/// assert!(hl.angs[1..].iter().all(|a| a.lower_bound <= 5.0 * a.sin as f64));
/// ```
#[derive(Debug, Clone, Copy)]
pub struct Angle {
    /// Offset from the direction to the target (rad, non-negative; searched as `±ang`).
    pub ang: f32,
    /// `cos(ang)`.
    pub cos: f32,
    /// `sin(ang)`.
    pub sin: f32,
    /// Lower bound of the distance to the virtual target (m) at this and every larger angle.
    pub lower_bound: f64,
}

impl Hl {
    /// HL with the given parameters (units as the fields), building the angle table for
    /// `aperture` and `resolution` (the number of directions in `[-aperture, aperture]`,
    /// truncated to an integer and clamped to [1, 361]).
    ///
    /// ```
    /// use navsim::core::behaviors::Hl;
    /// use std::f32::consts::FRAC_PI_2;
    ///
    /// let with = |aperture: f32, resolution: f32| {
    ///     Hl::new(0.5, 4.0, 5.0, 0.0, 0.0, 0.5, aperture, resolution, FRAC_PI_2, 0.0, 0.5)
    /// };
    /// // da = 2 * aperture / resolution = 0.5 rad: angles 0, 0.5, 1, 1.5.
    /// assert_eq!(with(1.0, 4.0).angs.len(), 4);
    /// // Resolution 0 is clamped to 1: da = 2 rad, only the angle 0 is below 1.6.
    /// assert_eq!(with(1.0, 0.0).angs.len(), 1);
    /// // -7 wraps as unsigned, then clamps to 361: da = 2 / 361 rad, 288 da = 1.5956 < 1.6, so 289.
    /// assert_eq!(with(1.0, -7.0).angs.len(), 289);
    /// ```
    #[allow(clippy::too_many_arguments)]
    pub fn new(
        speed: f32,
        angular_speed: f32,
        horizon: f32,
        safety_margin: f32,
        tau: f32,
        eta: f32,
        aperture: f32,
        resolution: f32,
        barrier_angle: f32,
        epsilon: f32,
        rotation_tau: f32,
    ) -> Self {
        // navground's `HLBehavior::set_resolution(unsigned)` clamps to [1, 361]; its YAML reads an
        // int, so a negative value wraps as unsigned first (-7 becomes 4294967289, then 361:
        // measured with navground 0.2.2 and 0.7.0, tests/navground_clamps.rs).
        let r = resolution as i64;
        let r = if r < 0 { i64::from(r as i32 as u32) } else { r };
        let resolution = r.clamp(1, 361) as f32;
        let da = 2.0 * aperture / resolution;
        let mut angs = Vec::new();
        let mut ang = 0.0f32;
        let h = horizon as f64;
        while ang < 1.6 {
            let s = ang.sin();
            // computed distances are >= H|sin(ang)| up to f32 rounding (< 3e-5 in the radicand)
            let hs = h * s as f64;
            let lb = if angs.is_empty() {
                f64::NEG_INFINITY
            } else {
                (hs * hs - 1e-4).max(0.0).sqrt() * (1.0 - 1e-6)
            };
            angs.push(Angle {
                ang,
                cos: ang.cos(),
                sin: s,
                lower_bound: lb,
            });
            if da <= 0.0 {
                break;
            }
            ang += da;
        }
        for k in (0..angs.len().saturating_sub(1)).rev() {
            angs[k].lower_bound = angs[k].lower_bound.min(angs[k + 1].lower_bound);
        }
        let pi = std::f64::consts::PI;
        // NaN aperture: NaN limit (`f64::min` would drop the NaN)
        let cap = if aperture as f64 >= pi {
            pi
        } else {
            aperture as f64
        };
        let widest = angs.last().map_or(0.0, |t| t.ang as f64);
        let inside_limit = cap - widest - 1e-3;
        Self {
            speed,
            angular_speed,
            horizon,
            safety_margin: safety_margin.max(0.0),
            tau,
            eta,
            aperture,
            barrier_angle,
            cos_barrier: barrier_angle.cos(),
            epsilon,
            rotation_tau,
            angs,
            inside_limit,
        }
    }

    /// Neighbour cache entry for own position `p` (m, world frame), own radius `r` (m), neighbour
    /// at `pj` with radius `rj` and absolute velocity `vj` (m/s).
    ///
    /// ```
    /// use navsim::core::behaviors::Hl;
    /// use std::f32::consts::{FRAC_PI_2, PI};
    ///
    /// // Own radius 0.25 m, σ = 0.125 m, neighbour radius 0.125 m: m = 0.5 m.
    /// let hl = Hl::new(0.5, 4.0, 5.0, 0.125, 0.0, 0.5, PI, 101.0, FRAC_PI_2, 0.0, 0.5);
    /// let n = hl.neighbour([1.0, 1.0], 0.25, [2.0, 1.0], 0.125, [0.0, -0.5]);
    /// // δ = (1, 0) m, C = 1 - 0.25 = 0.75 m², the neighbour's absolute velocity kept.
    /// assert_eq!((n.dx, n.dy, n.c, n.vx, n.vy), (1.0, 0.0, 0.75, 0.0, -0.5));
    ///
    /// // With ε = 0.25 m a neighbour just touching (|δ| = m = 0.5 m) is pushed out to m + ε = 0.75 m:
    /// // C = 0.5625 - 0.25 = 0.3125 m².
    /// let hl = Hl::new(0.5, 4.0, 5.0, 0.125, 0.0, 0.5, PI, 101.0, FRAC_PI_2, 0.25, 0.5);
    /// let n = hl.neighbour([0.0, 0.0], 0.25, [0.5, 0.0], 0.125, [0.0, 0.0]);
    /// assert_eq!((n.dx, n.dy, n.c), (0.75, 0.0, 0.3125));
    /// ```
    #[inline]
    pub fn neighbour(&self, p: [f32; 2], r: f32, pj: [f32; 2], rj: f32, vj: [f32; 2]) -> Neighbour {
        let (dx, dy) = (pj[0] - p[0], pj[1] - p[1]);
        self.sensor(p, r, f32::INFINITY)
            .entry(dx, dy, norm2(dx, dy), rj, vj)
            .0
    }

    /// What the Bounded state estimation of an agent at `p` (m, world frame) with radius `r` (m)
    /// and range `range` (m) needs for this behaviour's neighbour cache.
    ///
    /// ```
    /// use navsim::core::behaviors::Hl;
    /// use std::f32::consts::{FRAC_PI_2, PI};
    /// let hl = Hl::new(0.5, 4.0, 5.0, 0.125, 0.0, 0.5, PI, 101.0, FRAC_PI_2, 0.25, 0.5);
    /// let s = hl.sensor([1.0, 2.0], 0.25, 5.0);
    /// assert_eq!((s.inflated_radius, s.epsilon, s.range), (0.375, 0.25, 5.0));
    /// ```
    #[inline]
    pub fn sensor(&self, p: [f32; 2], r: f32, range: f32) -> Sensor {
        Sensor {
            pos: p,
            range,
            inflated_radius: r + self.safety_margin,
            epsilon: self.epsilon,
        }
    }

    /// Whether every candidate `rel + off` (rad, f32 sum) passes the aperture test
    /// `|normalize(rel + off)| < aperture`. navground's normalisation returns `x − j 2π_f32` for
    /// some integer `j`, rounded once (`2π_f32` = `TWO_PI_F`; 2.4e-7 rad at most), and
    /// `rel + off` is rounded once (under 3.1e-5 rad for |rel| < 1000). With `m = rel − n 2π_f32`
    /// (exact in f64, the nearest `n`) and `|m| < inside_limit`, the value `m + off` plus those
    /// errors lies within the aperture and 10⁻³ rad inside `(−π, π)`; any other `j` would put
    /// the result more than `2π_f32 − π` from it, outside the range the normalisation returns.
    #[inline(always)]
    fn all_inside(&self, rel: f32) -> bool {
        let tp = crate::core::f32math::TWO_PI_F as f64;
        let r = rel as f64;
        r.abs() < 1000.0 && (r - (r / tp).round() * tp).abs() < self.inside_limit
    }

    /// Distance (m) from the point `f` m along the candidate at angle `t` from the target
    /// direction to the virtual target `horizon` m along the target direction (navground's
    /// order of operations).
    #[inline(always)]
    fn distance_to_target(&self, t: &Angle, f: f32) -> f32 {
        let h = self.horizon;
        if t.cos * h < f {
            (t.sin * h).abs()
        } else {
            (h * h + f * f - 2.0 * f * h * t.cos).sqrt()
        }
    }

    /// [`free_distance`] with this agent's target speed, horizon and barrier angle.
    #[inline(always)]
    fn free_distance(&self, ex: f32, ey: f32, ns: &Neighbours) -> f32 {
        free_distance(ns, self.speed, self.horizon, self.cos_barrier, ex, ey)
    }

    /// Desired absolute velocity (m/s, world frame) towards `target` from pose `(p, theta)`
    /// (m, rad) among the neighbours `ns` (navground's `desired_velocity_towards_point`).
    /// Candidates are visited in navground's order (offset 0, then +da, -da, +2da, ...); ties
    /// keep the earlier one. Zero when no direction lies within the aperture.
    ///
    /// ```
    /// use navsim::Semantics;
    /// use navsim::core::behaviors::Hl;
    /// use navsim::core::collision_computation::Neighbours;
    /// use std::f32::consts::{FRAC_PI_2, PI};
    ///
    /// let sem = Semantics::V022;
    /// // 0.5 m/s, horizon 5 m, η 0.5 s, aperture π, 101 directions (da = 2π / 101 rad).
    /// let hl = Hl::new(0.5, 4.0, 5.0, 0.0, 0.0, 0.5, PI, 101.0, FRAC_PI_2, 0.0, 0.5);
    /// let free = Neighbours::default();
    /// // Nothing around: straight to the target at the target speed (5 m / η = 10 m/s is no limit).
    /// assert_eq!(hl.desired_velocity(sem, [0.0, 0.0], 0.0, [2.0, 0.0], &free), [0.5, 0.0]);
    /// // A short horizon limits the speed to horizon / η = 1 m / 4 s = 0.25 m/s.
    /// let cautious = Hl::new(0.5, 4.0, 1.0, 0.0, 0.0, 4.0, PI, 101.0, FRAC_PI_2, 0.0, 0.5);
    /// assert_eq!(cautious.desired_velocity(sem, [0.0, 0.0], 0.0, [2.0, 0.0], &free), [0.25, 0.0]);
    ///
    /// // A still neighbour 1 m ahead with m = 0.5 m: rays miss it only above asin(0.5) = π/6; the
    /// // first searched angle above is 9 da = 0.5599 rad (8 da = 0.4977 rad hits it). Between +9 da
    /// // and -9 da (a tie by symmetry) the earlier, +9 da, is kept: the agent veers left.
    /// let mut ns = Neighbours::default();
    /// ns.push(hl.neighbour([0.0, 0.0], 0.25, [1.0, 0.0], 0.25, [0.0, 0.0]));
    /// let v = hl.desired_velocity(sem, [0.0, 0.0], 0.0, [2.0, 0.0], &ns);
    /// assert!((v[1].atan2(v[0]) - 9.0 * 2.0 * PI / 101.0).abs() < 1e-5);
    /// assert!((v[0].hypot(v[1]) - 0.5).abs() < 1e-6);
    ///
    /// // A target behind, outside a 0.1 rad aperture: no direction to search, zero velocity.
    /// let narrow = Hl::new(0.5, 4.0, 5.0, 0.0, 0.0, 0.5, 0.1, 101.0, FRAC_PI_2, 0.0, 0.5);
    /// assert_eq!(narrow.desired_velocity(sem, [0.0, 0.0], 0.0, [-2.0, 0.0], &free), [0.0, 0.0]);
    /// ```
    pub fn desired_velocity(
        &self,
        sem: Semantics,
        p: [f32; 2],
        theta: f32,
        target: [f32; 2],
        ns: &Neighbours,
    ) -> [f32; 2] {
        use crate::core::sincosf::{self, AS_DISPATCH, AS_LIBM, AS_PLAIN, Variant};
        #[cfg(target_arch = "x86_64")]
        if ns.path() == crate::core::simd::SimdPath::Avx {
            // SAFETY: a neighbour set is on the AVX path only on a CPU with AVX
            // (`Neighbours::set_path`); the variant is Fma only on a CPU with FMA.
            return unsafe {
                match sincosf::variant() {
                    Variant::Fma => self.desired_velocity_avx_fma(sem, p, theta, target, ns),
                    Variant::Plain => {
                        self.desired_velocity_avx::<AS_PLAIN>(sem, p, theta, target, ns)
                    }
                    Variant::Libm => {
                        self.desired_velocity_avx::<AS_LIBM>(sem, p, theta, target, ns)
                    }
                }
            };
        }
        // without AVX the search is compiled once; the FMA variant needs the `fma` feature
        // compiled in, so the sine and cosine are chosen per call
        self.search::<AS_DISPATCH>(sem, p, theta, target, ns)
    }

    /// [`Hl::desired_velocity`] compiled for AVX, so that the AVX free-distance kernels and the
    /// sine and cosine (`SC`: [`crate::core::sincosf`]'s `AS_*`) inline into the search
    /// (callgrind: docs/simulator.md).
    ///
    /// # Safety
    /// The CPU must support AVX.
    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx")]
    unsafe fn desired_velocity_avx<const SC: u8>(
        &self,
        sem: Semantics,
        p: [f32; 2],
        theta: f32,
        target: [f32; 2],
        ns: &Neighbours,
    ) -> [f32; 2] {
        self.search::<SC>(sem, p, theta, target, ns)
    }

    /// [`Hl::desired_velocity_avx`] with FMA too, for the FMA build of glibc's `sincosf`
    /// (Rust never fuses `a * b + c` on its own, so the rest computes as without it).
    ///
    /// # Safety
    /// The CPU must support AVX and FMA.
    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx,fma")]
    unsafe fn desired_velocity_avx_fma(
        &self,
        sem: Semantics,
        p: [f32; 2],
        theta: f32,
        target: [f32; 2],
        ns: &Neighbours,
    ) -> [f32; 2] {
        self.search::<{ crate::core::sincosf::AS_FMA }>(sem, p, theta, target, ns)
    }

    /// The body of [`Hl::desired_velocity`], its sine and cosine by `SC` ([`crate::core::sincosf`]'s
    /// `AS_*`).
    #[inline(always)]
    fn search<const SC: u8>(
        &self,
        sem: Semantics,
        p: [f32; 2],
        theta: f32,
        target: [f32; 2],
        ns: &Neighbours,
    ) -> [f32; 2] {
        let start = atan2(target[1] - p[1], target[0] - p[0]);
        let blocking = ns
            .has_overlap()
            .then(|| Blocking::new(ns, start, self.speed, self.cos_barrier))
            .filter(|b| !b.is_empty());
        // the scan compiled for each case, so that the common ones keep their code short
        let rel = start - theta;
        let all = self.all_inside(rel);
        let none = &Blocking::NONE;
        let best = match (&blocking, all) {
            (Some(b), true) => self.scan::<SC, true, true>(sem, rel, start, b, ns),
            (Some(b), false) => self.scan::<SC, true, false>(sem, rel, start, b, ns),
            (None, true) => self.scan::<SC, false, true>(sem, rel, start, none, ns),
            (None, false) => self.scan::<SC, false, false>(sem, rel, start, none, ns),
        };
        let Some((a, ex, ey)) = best else {
            return [0.0, 0.0];
        };
        let sd = static_free_distance(ns, sem, self.horizon, self.barrier_angle, a, ex, ey);
        let v = cpp_min(self.speed, sd / self.eta);
        [v * ex, v * ey]
    }

    /// The candidate directions of [`Hl::search`] from `start` (rad, world frame; `rel` is
    /// `start − θ`): the best one as `(a, cos a, sin a)`, if any. `BLOCKING` false: `blocking`
    /// decides nothing. `ALL_INSIDE`: every candidate is within the aperture
    /// (`|rel| < inside_limit`), which then needs no test.
    #[inline(always)]
    fn scan<const SC: u8, const BLOCKING: bool, const ALL_INSIDE: bool>(
        &self,
        sem: Semantics,
        rel: f32,
        start: f32,
        blocking: &Blocking,
        ns: &Neighbours,
    ) -> Option<(f32, f32, f32)> {
        let h = self.horizon;
        let mut best_dist = h;
        let mut best: Option<(f32, f32, f32)> = None; // (a, cos a, sin a)
        let mut out = [0u8; 2];
        for t in &self.angs {
            if !ALL_INSIDE && out[0] == 2 && out[1] == 2 {
                break;
            }
            if t.lower_bound > best_dist as f64 {
                break;
            }
            let ang = t.ang;
            for (k, state) in out.iter_mut().enumerate() {
                let off = if k == 0 { ang } else { -ang };
                let inside = ALL_INSIDE || sem.normalize(rel + off).abs() < self.aperture;
                if !ALL_INSIDE {
                    if *state == 1 && !inside {
                        *state = 2;
                    }
                    if *state == 0 && inside {
                        *state = 1;
                    }
                }
                if inside {
                    let a = start + off;
                    let sin_off = if k == 0 { t.sin } else { -t.sin };
                    if BLOCKING && blocking.blocks(t.cos, sin_off) {
                        // certainly blocked: free distance +0, navground's value; the sine and
                        // cosine are computed only if it becomes the best
                        let d = self.distance_to_target(t, 0.0);
                        if d < best_dist {
                            best_dist = d;
                            let (ey, ex) = crate::core::sincosf::sin_cos_as::<SC>(a);
                            best = Some((a, ex, ey));
                        }
                    } else {
                        let (ey, ex) = crate::core::sincosf::sin_cos_as::<SC>(a);
                        let d = self.distance_to_target(t, self.free_distance(ex, ey, ns));
                        if d < best_dist {
                            best_dist = d;
                            best = Some((a, ex, ey));
                        }
                    }
                }
                if ang == 0.0 {
                    break;
                }
            }
        }
        best
    }

    /// HL's `Behavior::compute_cmd` for an agent at `(pos, theta)` (m, rad, world frame) with
    /// kinematics `kin`: the desired velocity towards `target` turned into a feasible body twist
    /// `(v, ω)`, or a stop when `target` is `None` (no target, or already satisfied), then
    /// relaxed (time constant [`Hl::tau`], over `max(control_period, dt)` s) from the previous
    /// actuated command `act`, which is `(vx, vy, ω)` in the world frame if `act_abs`, else
    /// `(v, 0, ω)` in the body frame.
    ///
    /// Returns the command in the same convention and whether it is in the world frame (only
    /// for a stop under [`Semantics::satisfied_cmd_is_absolute`]).
    ///
    /// ```
    /// use navsim::Semantics;
    /// use navsim::core::behaviors::Hl;
    /// use navsim::core::collision_computation::Neighbours;
    /// use navsim::core::kinematics::TwoWheels;
    /// use navsim::yaml::KinematicsConfig;
    /// use std::f32::consts::{FRAC_PI_2, PI};
    ///
    /// let kin = TwoWheels::new(&KinematicsConfig {
    ///     wheel_axis: 0.5,
    ///     max_speed: 1.0,
    ///     max_forward_speed: 1.0,
    ///     max_backward_speed: 0.0,
    ///     max_angular_speed: 4.0,
    /// });
    /// let free = Neighbours::default();
    /// let (pos, theta, target) = ([0.0, 0.0], 0.0, Some([2.0, 0.0]));
    /// // τ = 0: no relaxation. Target straight ahead: 0.5 m/s forward, no turn, body frame.
    /// let hl = Hl::new(0.5, 4.0, 5.0, 0.0, 0.0, 0.5, PI, 101.0, FRAC_PI_2, 0.0, 0.5);
    /// let cmd = |hl: &Hl, sem, target| {
    ///     hl.compute_cmd(sem, &kin, 0.1, 0.1, pos, theta, target, &free, [0.0; 3], false)
    /// };
    /// assert_eq!(cmd(&hl, Semantics::V022, target), ([0.5, 0.0, 0.0], false));
    /// // No target: a stop, in the world frame under 0.2.2 and the body frame under 0.7.0.
    /// assert_eq!(cmd(&hl, Semantics::V022, None), ([0.0; 3], true));
    /// assert_eq!(cmd(&hl, Semantics::V070, None), ([0.0; 3], false));
    /// // τ = 0.5 s over a 0.1 s control period, from a standstill: both wheels reach
    /// // (1 - e^(-0.1 / 0.5)) of 0.5 m/s = 0.0906 m/s.
    /// let relaxed = Hl::new(0.5, 4.0, 5.0, 0.0, 0.5, 0.5, PI, 101.0, FRAC_PI_2, 0.0, 0.5);
    /// let (c, abs) = cmd(&relaxed, Semantics::V022, target);
    /// assert!(!abs && (c[0] - 0.5 * (1.0 - (-0.2f32).exp())).abs() < 1e-6);
    /// assert_eq!((c[1], c[2]), (0.0, 0.0));
    /// ```
    #[allow(clippy::too_many_arguments)]
    pub fn compute_cmd(
        &self,
        sem: Semantics,
        kin: &TwoWheels,
        control_period: f32,
        dt: f32,
        pos: [f32; 2],
        theta: f32,
        target: Option<[f32; 2]>,
        ns: &Neighbours,
        act: [f32; 3],
        act_abs: bool,
    ) -> ([f32; 3], bool) {
        let (cv, cw, c_abs) = match target {
            Some(t) => {
                let dv = self.desired_velocity(sem, pos, theta, t, ns);
                let dangle = if norm2(dv[0], dv[1]) == 0.0 {
                    0.0
                } else {
                    atan2(dv[1], dv[0]) - theta
                };
                let om = cpp_clamp(
                    sem.normalize(dangle) / self.rotation_tau,
                    -self.angular_speed,
                    self.angular_speed,
                );
                let (vx, _) = rotate(dv[0], dv[1], -theta);
                let (v, w) = kin.feasible(vx, om);
                (v, w, false)
            }
            None => (0.0, 0.0, sem.satisfied_cmd_is_absolute()),
        };
        if self.tau > 0.0 {
            let (l1, r1) = kin.wheels(cv, cw);
            let a0 = if act_abs {
                rotate(act[0], act[1], -theta).0
            } else {
                act[0]
            };
            let (l0, r0) = kin.wheels(a0, act[2]);
            let k = (-(control_period.max(dt) / self.tau)).exp();
            let l = k * (l0 - l1) + l1;
            let r = k * (r0 - r1) + r1;
            let v = (l + r) / 2.0;
            let w = (r - l) / kin.wheel_axis;
            if c_abs {
                let (vx, vy) = rotate(v, 0.0, theta);
                return ([vx, vy, w], true);
            }
            return ([v, 0.0, w], false);
        }
        ([cv, 0.0, cw], c_abs)
    }
}

#[cfg(test)]
mod tests;
