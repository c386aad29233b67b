//! Unit tests of HL: the free-distance paths against navground's loop, the aperture shortcut.

use super::*;

/// navground's loop (the collision computation tests' reference) with this HL's parameters.
fn scalar_dynamic(hl: &Hl, ex: f32, ey: f32, ns: &[Neighbour]) -> f32 {
    crate::core::collision_computation::tests::dynamic_reference(
        ns,
        hl.speed,
        hl.horizon,
        hl.cos_barrier,
        ex,
        ey,
    )
}

#[test]
fn lanes_equal_scalar_loop() {
    let hl = Hl::new(
        0.12,
        3.5,
        5.0,
        0.05,
        0.5,
        0.5,
        std::f32::consts::PI,
        101.0,
        std::f32::consts::FRAC_PI_2,
        0.0,
        0.5,
    );
    let mut rng = crate::sim::rng::WorldRng::new(7);
    for trial in 0..2000 {
        let count = 1 + trial % 19;
        let list: Vec<Neighbour> = (0..count)
            .map(|_| {
                let pj = [rng.uniform_f32(-2.0, 2.0), rng.uniform_f32(-2.0, 2.0)];
                let vj = [rng.uniform_f32(-0.15, 0.15), rng.uniform_f32(-0.15, 0.15)];
                hl.neighbour([0.0, 0.0], 0.08, pj, 0.08, vj)
            })
            .collect();
        let a = rng.uniform_f32(-3.0, 3.0);
        let (ex, ey) = (a.cos(), a.sin());
        let r = scalar_dynamic(&hl, ex, ey, &list);
        // Each vector width the CPU has gives the scalar loop's bits.
        for path in [
            crate::core::simd::SimdPath::Sse,
            crate::core::simd::SimdPath::Avx,
        ] {
            let mut ns = Neighbours::new(path);
            for n in &list {
                ns.push(*n);
            }
            let w = hl.free_distance(ex, ey, &ns);
            assert_eq!(
                w.to_bits(),
                r.to_bits(),
                "trial {trial} {path:?}: {w} vs {r}"
            );
        }
    }
}

/// The aperture shortcut against the test it skips: whenever `all_inside(rel)` holds, every
/// candidate `rel ± ang` of the table passes `|normalize(rel ± ang)| < aperture` in both
/// semantics. Bearings near the limit's edges (a few ulps to 10⁻² rad inside it), near ±π and
/// shifted by up to ±150 turns (orientations are not wrapped), apertures below, at and above π,
/// and the 1e-3 rad of the margin: decided bearings within 2e-3 of the edge occur.
#[test]
fn all_inside_implies_every_candidate_passes_the_aperture_test() {
    use std::f32::consts::{FRAC_PI_2, PI};
    let mut rng = crate::sim::rng::WorldRng::new(41);
    let (mut decided, mut near_edge) = (0, 0);
    for trial in 0..4000 {
        let aperture = match trial % 4 {
            0 => PI,
            1 => rng.uniform_f32(1.7, 3.1),
            2 => rng.uniform_f32(3.2, 6.0),
            _ => f32::NAN,
        };
        let resolution = [101.0, 31.0, 360.0][trial % 3];
        let hl = Hl::new(
            0.12, 3.5, 5.0, 0.1, 0.5, 0.5, aperture, resolution, FRAC_PI_2, 0.0, 0.5,
        );
        let turns = (trial % 301) as f32 - 150.0;
        for _ in 0..20 {
            let edge = if rng.uniform_f32(0.0, 1.0) < 0.5 {
                hl.inside_limit as f32 - 10f32.powf(rng.uniform_f32(-7.0, -2.0))
            } else {
                rng.uniform_f32(0.0, PI)
            };
            let sign = if rng.uniform_f32(0.0, 1.0) < 0.5 {
                1.0
            } else {
                -1.0
            };
            let rel = sign * edge + turns * crate::core::f32math::TWO_PI_F;
            if !hl.all_inside(rel) {
                continue;
            }
            decided += 1;
            near_edge += usize::from((hl.inside_limit - edge as f64).abs() < 2e-3);
            for t in &hl.angs {
                for off in [t.ang, -t.ang] {
                    for sem in [Semantics::V022, Semantics::V070] {
                        let x = sem.normalize(rel + off);
                        assert!(
                            x.abs() < aperture,
                            "trial {trial}: rel {rel} off {off} {sem:?}: {x} vs {aperture}"
                        );
                    }
                }
            }
        }
    }
    assert!(
        decided > 20_000 && near_edge > 5_000,
        "{decided} {near_edge}"
    );
}
