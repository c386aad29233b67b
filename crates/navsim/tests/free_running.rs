//! (c) Free-running whole runs against navground's recorded f32 poses, twists and commands
//! (reference/navground, made with navground 0.2.2 and 0.7.0 by scripts/navground_ref.py),
//! plus collision records and final stuck-since times from its runs.jsonl.

mod common;
use common::*;
use navsim::{World, run_with};

/// [`check_on`] on every vector width this CPU has (4-lane SSE always, 8-lane AVX when
/// available), each with toposafe's own `sincosf` (the build `core::sincosf::variant` matched)
/// and, on the widest path, with the library call instead: each one must reproduce navground's
/// recorded run bit for bit. (Forcing the library is process-wide; the other tests of this file
/// running meanwhile then use it too, which is exact as well.)
fn check(ver: &str, sm: &str, seed: u32) {
    use navsim::core::simd::{SimdPath, avx_available, force};
    use navsim::core::sincosf::force_library;
    let mut paths = vec![(SimdPath::Sse, false)];
    if avx_available() {
        paths.push((SimdPath::Avx, false));
    }
    let widest = paths[paths.len() - 1].0;
    paths.push((widest, true));
    for (path, library) in paths {
        force(Some(path));
        force_library(library);
        assert_eq!(navsim::core::simd::active(), path);
        check_on(ver, sm, seed);
        force_library(false);
        force(None);
    }
}

fn check_on(ver: &str, sm: &str, seed: u32) {
    let arr = load_npz(&ref_dir(ver, sm).join(format!("poses/run_{seed}.npz")));
    let pose = &arr["pose_f32"];
    let twist = &arr["twist_f32"];
    let cmd = &arr["cmd_f32"];
    let init = &arr["init_pose_f32"];
    let cfg = config(sm);
    let sem = semantics(ver);
    let (w0, _) = navsim::init_world(&cfg, seed, sem);
    for (a, s) in w0.agents.iter().enumerate() {
        let r = &init.f32[a * 3..a * 3 + 3];
        assert_eq!(
            [s.pos[0], s.pos[1], s.theta].map(f32::to_bits),
            [r[0], r[1], r[2]].map(f32::to_bits),
            "init agent {a}"
        );
    }
    let steps_ref = pose.dims[0];
    let mut first_bad: Option<String> = None;
    let out = run_with(&cfg, seed, sem, |k, w: &World| {
        if first_bad.is_some() || k as usize >= steps_ref {
            return;
        }
        for (a, s) in w.agents.iter().enumerate() {
            let o = (k as usize * 20 + a) * 3;
            let p = [s.pos[0], s.pos[1], s.theta];
            let t = [s.vel[0], s.vel[1], s.w];
            let c = s.cmd;
            for (name, ours, theirs) in [
                ("pose", p, &pose.f32[o..o + 3]),
                ("twist", t, &twist.f32[o..o + 3]),
                ("cmd", c, &cmd.f32[o..o + 3]),
            ] {
                if ours
                    .iter()
                    .zip(theirs)
                    .any(|(x, y)| x.to_bits() != y.to_bits() && !(*x == 0.0 && *y == 0.0))
                {
                    first_bad = Some(format!(
                        "step {k} agent {a} {name}: ours {ours:?} navground {theirs:?}"
                    ));
                    return;
                }
            }
        }
    });
    assert!(
        first_bad.is_none(),
        "v{ver} sm{sm} seed {seed}: {}",
        first_bad.unwrap()
    );
    assert_eq!(out.steps as usize, steps_ref, "recorded steps");
    let j = run_json(ver, sm, seed);
    let coll: Vec<[u32; 3]> = j["collisions"]
        .as_array()
        .unwrap()
        .iter()
        .map(|r| {
            let r = r.as_array().unwrap();
            [0, 1, 2].map(|k| r[k].as_u64().unwrap() as u32)
        })
        .collect();
    let mut ours: Vec<[u32; 3]> = out
        .collisions
        .iter()
        .map(|c| [c.step, c.i as u32, c.j as u32])
        .collect();
    let mut theirs = coll.clone();
    ours.sort();
    theirs.sort();
    assert_eq!(ours, theirs, "collision records");
    let dl: Vec<f32> = j["deadlock_times"]
        .as_array()
        .unwrap()
        .iter()
        .map(|v| v.as_f64().unwrap() as f32)
        .collect();
    assert_eq!(out.stuck_since, dl, "final stuck-since");
    assert_eq!(
        out.deadlocks as u64,
        j["n_deadlocked_paper"].as_u64().unwrap()
    );
}

#[test]
fn v022_sm01_seeds_0_2() {
    for s in 0..3 {
        check("0.2.2", "0.1", s);
    }
}

#[test]
fn v022_sm05_seeds_0_2() {
    for s in 0..3 {
        check("0.2.2", "0.5", s);
    }
}

#[test]
fn v070_sm01_seeds_0_2() {
    for s in 0..3 {
        check("0.7.0", "0.1", s);
    }
}

#[test]
fn v070_sm05_seeds_0_2() {
    for s in 0..3 {
        check("0.7.0", "0.5", s);
    }
}

/// The comparison above can fail: navground-0.7 semantics do not reproduce navground 0.2.2's
/// recorded run (seed 2, σ_max 0.1: 64 collision records in 0.2.2).
#[test]
fn wrong_semantics_is_detected() {
    let arr = load_npz(&ref_dir("0.2.2", "0.1").join("poses/run_2.npz"));
    let pose = &arr["pose_f32"];
    let mut differs = false;
    run_with(
        &config("0.1"),
        2,
        navsim::Semantics::V070,
        |k, w: &World| {
            let o = k as usize * 20 * 3;
            differs |= w.agents[0].pos[0].to_bits() != pose.f32[o].to_bits();
        },
    );
    assert!(differs);
}
