//! Unit tests of the collision computation: each path against navground's loops.

use super::*;

#[test]
fn push_keeps_values_and_pads_neutral() {
    let mut ns = Neighbours::new(SimdPath::Sse);
    for k in 0..11 {
        ns.push(Neighbour {
            dx: k as f32,
            dy: 2.0 * k as f32,
            vx: 0.5,
            vy: -0.5,
            c: k as f32 - 3.0,
        });
    }
    assert_eq!((ns.blocks.len(), ns.len()), (2, 11));
    assert_eq!(ns.blocks[1].dx[..4], [8.0, 9.0, 10.0, 0.0]);
    assert_eq!(ns.blocks[1].c[3], 1.0);
    assert_eq!(ns.blocks[0].c[0], -3.0);
    assert!(ns.overlap);
}

/// The sensing of each path against navground's loop (every other agent in uid order, the
/// range test, then the cache entry), bit for bit: random crowds of 1–30 agents, ranges that
/// exclude some, with and without ε, overlaps included.
#[test]
fn sensing_paths_equal_the_reference_loop() {
    let mut rng = crate::sim::rng::WorldRng::new(11);
    let bits = |n: &Neighbour, nd: f32| [n.dx, n.dy, n.vx, n.vy, n.c, nd].map(f32::to_bits);
    let mut overlaps = 0;
    for trial in 0..3000 {
        let agents = 1 + trial % 30;
        let mut crowd = Crowd::default();
        for _ in 0..agents {
            let p = [rng.uniform_f32(-1.5, 1.5), rng.uniform_f32(-1.5, 1.5)];
            let v = [rng.uniform_f32(-0.2, 0.2), rng.uniform_f32(-0.2, 0.2)];
            crowd.push(p, v, rng.uniform_f32(0.05, 0.2));
        }
        crowd.finish();
        let me = trial % agents;
        let sensor = Sensor {
            pos: [crowd.px[me], crowd.py[me]],
            range: rng.uniform_f32(0.2, 3.0),
            inflated_radius: crowd.r[me] + rng.uniform_f32(0.0, 0.1),
            epsilon: if trial % 2 == 0 {
                0.0
            } else {
                rng.uniform_f32(0.0, 0.3)
            },
        };
        let mut reference = Vec::new();
        for j in 0..agents {
            if j == me {
                continue;
            }
            let (dx, dy) = (crowd.px[j] - sensor.pos[0], crowd.py[j] - sensor.pos[1]);
            let d = norm2(dx, dy);
            if d < sensor.range + crowd.r[j] {
                let (n, nd) = sensor.entry(dx, dy, d, crowd.r[j], [crowd.vx[j], crowd.vy[j]]);
                reference.push(bits(&n, nd));
            }
        }
        let mut flags = Vec::new();
        for path in [SimdPath::Sse, SimdPath::Avx] {
            let mut ns = Neighbours::new(path);
            ns.sense(&crowd, me, &sensor);
            let got: Vec<_> = ns.iter().map(|(n, nd)| bits(&n, nd)).collect();
            assert_eq!(got, reference, "trial {trial} {path:?}");
            // every other slot is the neutral entry, bit for bit
            let neutral = bits(
                &Neighbour {
                    dx: 0.0,
                    dy: 0.0,
                    vx: 0.0,
                    vy: 0.0,
                    c: 1.0,
                },
                0.0,
            );
            for s in 0..ns.blocks.len() * LANES8 {
                if ns.valid[s / LANES8] & (1 << (s % LANES8)) == 0 {
                    let (n, nd) = ns.slot(s);
                    assert_eq!(bits(&n, nd), neutral, "trial {trial} slot {s}");
                }
            }
            flags.push(ns.overlap);
        }
        let any = reference.iter().any(|e| f32::from_bits(e[4]) < 0.0);
        assert_eq!(flags, [any, any], "trial {trial}");
        overlaps += usize::from(any);
    }
    // both kinds of neighbour set occur
    assert!(overlaps > 300 && overlaps < 2700, "{overlaps}");
}

/// navground's static free distance loop over a neighbour list, as in its source (the
/// reference: no slots, no vectors).
fn static_reference(list: &[Neighbour], sem: Semantics, h: f32, barrier: f32, a: f32) -> f32 {
    let (ex, ey) = (a.cos(), a.sin());
    let mut sd = h;
    for n in list {
        if n.c < 0.0 {
            if sem.normalize(a - n.dy.atan2(n.dx)).abs() < barrier {
                return 0.0;
            }
            continue;
        }
        let b = n.dx * ex + n.dy * ey;
        if b < 0.0 {
            continue;
        }
        let d = b * b - n.c;
        if d < 0.0 {
            continue;
        }
        let ds = b - d.sqrt();
        if ds < 0.0 {
            continue;
        }
        if ds < sd {
            sd = ds;
        }
        if sd == 0.0 {
            break;
        }
    }
    sd
}

/// Both paths' static free distance = the reference loop, bit for bit, on sensed crowds
/// (neutral slots between the neighbours), with and without overlaps, and on sets whose
/// answer is a contact at distance exactly 0 (the AVX path's fallback).
#[test]
fn static_free_distance_paths_equal_the_reference_loop() {
    let mut rng = crate::sim::rng::WorldRng::new(5);
    let (mut zeros, mut overlapping, mut contacts) = (0, 0, 0);
    for trial in 0..4000 {
        let agents = 2 + trial % 25;
        let mut crowd = Crowd::default();
        for _ in 0..agents {
            let p = [rng.uniform_f32(-1.0, 1.0), rng.uniform_f32(-1.0, 1.0)];
            crowd.push(p, [0.0, 0.0], 0.08);
        }
        crowd.finish();
        let me = trial % agents;
        let sensor = Sensor {
            pos: [crowd.px[me], crowd.py[me]],
            range: rng.uniform_f32(0.5, 3.0),
            inflated_radius: 0.08 + rng.uniform_f32(0.0, 0.1),
            epsilon: 0.0,
        };
        let a = rng.uniform_f32(-3.2, 3.2);
        let (h, sem) = (rng.uniform_f32(0.5, 5.0), Semantics::V022);
        let mut reference = Vec::new();
        let mut got = Vec::new();
        for path in [SimdPath::Sse, SimdPath::Avx] {
            let mut ns = Neighbours::new(path);
            ns.sense(&crowd, me, &sensor);
            let list: Vec<Neighbour> = ns.iter().map(|(n, _)| n).collect();
            reference.push(static_reference(&list, sem, h, 1.5, a).to_bits());
            let (ex, ey) = (a.cos(), a.sin());
            got.push(static_free_distance(&ns, sem, h, 1.5, a, ex, ey).to_bits());
            overlapping += usize::from(ns.overlap && path == SimdPath::Avx);
        }
        assert_eq!(got, reference, "trial {trial}");
        zeros += usize::from(f32::from_bits(got[1]) == 0.0);
        // A neighbour touching the ray at distance 0: δ = m e, so B = m and C = 0.
        let (ex, ey) = (a.cos(), a.sin());
        let m = 0.25f32;
        let touching = Neighbour {
            dx: m * ex,
            dy: m * ey,
            vx: 0.0,
            vy: 0.0,
            c: 0.0,
        };
        let far = Neighbour {
            dx: 2.0 * ex,
            dy: 2.0 * ey,
            vx: 0.0,
            vy: 0.0,
            c: 3.0,
        };
        let list = [far, touching];
        let r = static_reference(&list, sem, h, 1.5, a);
        for path in [SimdPath::Sse, SimdPath::Avx] {
            let mut ns = Neighbours::new(path);
            list.iter().for_each(|n| ns.push(*n));
            let v = static_free_distance(&ns, sem, h, 1.5, a, ex, ey);
            assert_eq!(v.to_bits(), r.to_bits(), "trial {trial} contact {path:?}");
        }
        contacts += usize::from(r == 0.0);
    }
    // Two contacts at distance 0 of opposite signs (zero radii, δ = ±0): the loop stops at
    // the first, +0; a vector minimum alone would give −0 (hand-worked lane by lane).
    let a = 0.5f32;
    let z = Neighbour {
        dx: 0.0,
        dy: 0.0,
        vx: 0.0,
        vy: 0.0,
        c: 0.0,
    };
    let list = [
        z,
        Neighbour {
            dx: -0.0,
            dy: -0.0,
            ..z
        },
    ];
    let r = static_reference(&list, Semantics::V022, 5.0, 1.5, a);
    assert!(r == 0.0 && r.is_sign_positive());
    for path in [SimdPath::Sse, SimdPath::Avx] {
        let mut ns = Neighbours::new(path);
        list.iter().for_each(|n| ns.push(*n));
        let v = static_free_distance(&ns, Semantics::V022, 5.0, 1.5, a, a.cos(), a.sin());
        assert_eq!(v.to_bits(), r.to_bits(), "signed zeros {path:?}");
    }
    // every branch was taken
    assert!(
        zeros > 100 && overlapping > 100 && contacts > 100,
        "{zeros} {overlapping} {contacts}"
    );
}

/// navground's dynamic free distance loop over a neighbour list (navground.md §6.2, the
/// reference of every dynamic free distance test: no slots, no vectors, no packed set of
/// overlapping neighbours).
pub(crate) fn dynamic_reference(
    list: &[Neighbour],
    s: f32,
    h: f32,
    cos_b: f32,
    ex: f32,
    ey: f32,
) -> f32 {
    let (vx, vy) = (s * ex, s * ey);
    let mut free = h;
    for n in list {
        let (dvx, dvy) = (vx - n.vx, vy - n.vy);
        let b = n.dx * dvx + n.dy * dvy;
        if n.c < 0.0 {
            let a = dvx * dvx + dvy * dvy;
            if b < a.sqrt() * norm2(n.dx, n.dy) * cos_b {
                continue;
            }
            return 0.0;
        }
        if b <= 0.0 {
            continue;
        }
        let a = dvx * dvx + dvy * dvy;
        let d = b * b - a * n.c;
        if d < 0.0 {
            continue;
        }
        let dist = s * (b - d.sqrt()) / a;
        if dist >= 0.0 && dist < free {
            free = dist;
        }
    }
    free
}

/// The dynamic free distance of each path against navground's loop, bit for bit, in congested
/// crowds (many overlapping neighbours, more than 8 in some sets, so the packed set of
/// overlapping neighbours spans blocks; still and moving neighbours), every direction of a
/// 101-direction search: blocked directions (0), directions where overlapping neighbours do not
/// block, and sets without overlap all occur.
#[test]
fn dynamic_free_distance_paths_equal_the_reference_loop_in_crowds() {
    let mut rng = crate::sim::rng::WorldRng::new(23);
    let (mut blocked, mut overlap_free, mut packed_spans, mut plain) = (0, 0, 0, 0);
    for trial in 0..600 {
        let agents = 2 + trial % 29;
        let spread = rng.uniform_f32(0.3, 2.0);
        let mut crowd = Crowd::default();
        for k in 0..agents {
            let p = [
                rng.uniform_f32(-spread, spread),
                rng.uniform_f32(-spread, spread),
            ];
            let v = if k % 3 == 0 {
                [0.0, 0.0]
            } else {
                [rng.uniform_f32(-0.15, 0.15), rng.uniform_f32(-0.15, 0.15)]
            };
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
        let (speed, h) = (0.12, rng.uniform_f32(0.5, 5.0));
        let cos_b = rng.uniform_f32(-0.2, 1.0);
        let mut sets = Vec::new();
        for path in [SimdPath::Sse, SimdPath::Avx] {
            let mut ns = Neighbours::new(path);
            ns.sense(&crowd, me, &sensor);
            sets.push(ns);
        }
        let list: Vec<Neighbour> = sets[0].iter().map(|(n, _)| n).collect();
        // the packed set holds exactly the overlapping neighbours, in slot order
        let overlapping: Vec<_> = list.iter().filter(|n| n.c < 0.0).copied().collect();
        for ns in &sets {
            let packed: Vec<Neighbour> = (0..ns.n_overlapping)
                .map(|s| {
                    let (l, k) = (&ns.overlapping[s / LANES8], s % LANES8);
                    assert!(ns.overlapping_valid[s / LANES8] & (1 << k) != 0);
                    Neighbour {
                        dx: l.dx[k],
                        dy: l.dy[k],
                        vx: l.vx[k],
                        vy: l.vy[k],
                        c: l.c[k],
                    }
                })
                .collect();
            assert_eq!(packed, overlapping, "trial {trial}");
        }
        packed_spans += usize::from(overlapping.len() > LANES8);
        let start = rng.uniform_f32(-3.2, 3.2);
        for j in 0..101 {
            let a = start + j as f32 * (2.0 * std::f32::consts::PI / 101.0);
            let (ex, ey) = (a.cos(), a.sin());
            let r = dynamic_reference(&list, speed, h, cos_b, ex, ey);
            for ns in &sets {
                let v = free_distance(ns, speed, h, cos_b, ex, ey);
                assert_eq!(
                    v.to_bits(),
                    r.to_bits(),
                    "trial {trial} dir {j} {:?}",
                    ns.path
                );
            }
            match (overlapping.is_empty(), r == 0.0) {
                (true, _) => plain += 1,
                (false, true) => blocked += 1,
                (false, false) => overlap_free += 1,
            }
        }
    }
    assert!(
        blocked > 5000 && overlap_free > 5000 && packed_spans > 20 && plain > 2000,
        "{blocked} {overlap_free} {packed_spans} {plain}"
    );
}
