//! The check against the f32 free distance it stands in for.

use super::*;
use crate::core::collision_computation::{Crowd, Sensor, free_distance};
use crate::core::simd::SimdPath;

/// Every candidate the check decides has free distance 0 on each path (the f32 kernels, which
/// the other parity tests hold to navground's loop), in congested crowds with still, slow and
/// fast neighbours, barrier angles whose cosine has either sign, and a 101-direction search
/// from a random start; and the check decides most of the blocked candidates.
#[test]
fn blocked_candidates_are_blocked() {
    let mut rng = crate::sim::rng::WorldRng::new(31);
    let (mut decided, mut blocked) = (0usize, 0usize);
    for trial in 0..1500 {
        let agents = 2 + trial % 25;
        let spread = rng.uniform_f32(0.2, 1.5);
        let mut crowd = Crowd::default();
        for k in 0..agents {
            let p = [
                rng.uniform_f32(-spread, spread),
                rng.uniform_f32(-spread, spread),
            ];
            let w = match k % 3 {
                0 => 0.0,
                1 => 1e-4,
                _ => 0.1,
            };
            let v = [rng.uniform_f32(-w, w), rng.uniform_f32(-w, w)];
            crowd.push(p, v, 0.08);
        }
        crowd.finish();
        let me = trial % agents;
        let sensor = Sensor {
            pos: [crowd.px[me], crowd.py[me]],
            range: 5.0,
            inflated_radius: 0.08 + rng.uniform_f32(0.0, 0.5),
            epsilon: 0.0,
        };
        let speed = rng.uniform_f32(0.05, 0.3);
        let cos_b = rng.uniform_f32(-0.3, 0.9);
        let h = 5.0;
        let pi = std::f32::consts::PI;
        let start = rng.uniform_f32(-pi, pi);
        let sets: Vec<Neighbours> = [SimdPath::Sse, SimdPath::Avx]
            .into_iter()
            .map(|path| {
                let mut ns = Neighbours::new(path);
                ns.sense(&crowd, me, &sensor);
                ns
            })
            .collect();
        let check = Blocking::new(&sets[0], start, speed, cos_b);
        let da = 2.0 * std::f32::consts::PI / 101.0;
        let mut ang = 0.0f32;
        while ang < 1.6 {
            for off in [ang, -ang] {
                let a = start + off;
                let (ex, ey) = (a.cos(), a.sin());
                let f: Vec<f32> = sets
                    .iter()
                    .map(|ns| free_distance(ns, speed, h, cos_b, ex, ey))
                    .collect();
                assert_eq!(f[0].to_bits(), f[1].to_bits(), "trial {trial}");
                let says = check.blocks(ang.cos(), off.signum() * ang.sin());
                if says {
                    assert_eq!(
                        f[0], 0.0,
                        "trial {trial} off {off}: decided but free {}",
                        f[0]
                    );
                    decided += 1;
                }
                blocked += usize::from(f[0] == 0.0);
            }
            ang += da;
        }
    }
    // most blocked candidates are decided (the rest: fast neighbours, the margin)
    assert!(
        decided > 20_000 && decided * 10 > blocked * 7,
        "{decided} of {blocked}"
    );
}

/// At the edge of the blocked sector: a still or slow overlapping neighbour at bearing `γ`, the
/// candidate `μ` inside the barrier angle `β` (θ = β − μ), μ from 10⁻⁹ to 10⁻³ rad. Where the
/// check decides, the f32 free distance is 0. With no margin (`MARGIN` = 0) this test fails
/// (checked): the check then decides candidates that the f32 test leaves free.
#[test]
fn the_margin_covers_the_f32_rounding_at_the_sector_edge() {
    let mut rng = crate::sim::rng::WorldRng::new(37);
    let mut decided = 0;
    for trial in 0..20_000 {
        let gamma = rng.uniform_f32(-3.1, 3.1);
        let beta = rng.uniform_f32(0.2, 1.8);
        let mu = 10f32.powf(rng.uniform_f32(-9.0, -3.0));
        let r = rng.uniform_f32(0.05, 0.6);
        let v = if trial % 2 == 0 {
            [0.0, 0.0]
        } else {
            [rng.uniform_f32(-1e-4, 1e-4), rng.uniform_f32(-1e-4, 1e-4)]
        };
        let (dx, dy) = (r * gamma.cos(), r * gamma.sin());
        let n = crate::core::collision_computation::Neighbour {
            dx,
            dy,
            vx: v[0],
            vy: v[1],
            c: dx * dx + dy * dy - 0.7 * 0.7,
        };
        let speed = rng.uniform_f32(0.05, 0.3);
        let cos_b = beta.cos();
        for side in [1.0f32, -1.0] {
            let start = gamma - side * (beta - mu);
            let mut ns = Neighbours::default();
            ns.push(n);
            if Blocking::new(&ns, start, speed, cos_b).blocks(1.0, 0.0) {
                decided += 1;
                let f = free_distance(&ns, speed, 5.0, cos_b, start.cos(), start.sin());
                assert_eq!(f, 0.0, "trial {trial}: μ {mu}, decided but free");
            }
        }
    }
    assert!(decided > 5000, "{decided}");
}
