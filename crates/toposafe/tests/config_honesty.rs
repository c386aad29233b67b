//! Honest configs: a navground key that changes the simulated experiment but that toposafe does
//! not implement is exit 2 naming its key path (nothing written) unless `--allow-unsupported`,
//! which runs without it and records it in manifest.json; a key that does not change the runs
//! (a recording flag, a group's name) only warns. The key paths are navground's schema (see
//! docs/navground-reference.md); the expected classification is the README's table.

mod common;
use common::assert_bad_input;
use std::process::Command;

const BIN: &str = env!("CARGO_BIN_EXE_toposafe");

fn base() -> String {
    std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../navsim/configs/collision.yaml"
    ))
    .unwrap()
}

/// (key path, how to insert it into the paper's collision config).
fn unsupported() -> Vec<(&'static str, String)> {
    let b = base();
    vec![
        (
            "scenario.obstacles",
            b.replace("  type: Cross", "  type: Cross\n  obstacles: [[0, 0]]"),
        ),
        (
            "scenario.walls",
            b.replace("  type: Cross", "  type: Cross\n  walls: []"),
        ),
        (
            "scenario.inits",
            b.replace("  type: Cross", "  type: Cross\n  inits: {}"),
        ),
        (
            "scenario.property_samplers",
            b.replace("  type: Cross", "  type: Cross\n  property_samplers: {}"),
        ),
        (
            "scenario.groups[0].position",
            b.replace(
                "      number: 20",
                "      number: 20\n      position: [0, 0]",
            ),
        ),
        (
            "scenario.groups[0].orientation",
            b.replace("      number: 20", "      number: 20\n      orientation: 0"),
        ),
        (
            "scenario.groups[0].kinematics.max_acceleration",
            b.replace(
                "        wheel_axis: 0.094",
                "        wheel_axis: 0.094\n        max_acceleration: 1",
            ),
        ),
        (
            "scenario.groups[0].behavior.social_margin",
            b.replace(
                "        optimal_speed: 0.12",
                "        optimal_speed: 0.12\n        social_margin: {}",
            ),
        ),
        (
            "scenario.groups[0].behavior.modulations",
            b.replace(
                "        optimal_speed: 0.12",
                "        optimal_speed: 0.12\n        modulations: []",
            ),
        ),
    ]
}

fn simulate(dir: &std::path::Path, yaml: &str, name: &str, extra: &[&str]) -> std::process::Output {
    let cfg = dir.join(format!("{name}.yaml"));
    std::fs::write(&cfg, yaml).unwrap();
    Command::new(BIN)
        .args(["simulate", "--runs", "2", "--steps", "10", "-q", "--config"])
        .arg(&cfg)
        .args(extra)
        .arg("--out")
        .arg(dir.join(name))
        .output()
        .unwrap()
}

#[test]
fn unsupported_keys_are_refused_or_recorded() {
    let dir = testkit::temp_dir("config-honesty");
    for (i, (key, yaml)) in unsupported().into_iter().enumerate() {
        assert!(yaml != base(), "{key}: not inserted");
        let name = format!("u{i}");
        let out = simulate(&dir, &yaml, &name, &[]);
        assert_bad_input(
            &out,
            &[&format!("key `{key}`"), "--allow-unsupported"],
            &dir.join(&name),
        );
        let name = format!("a{i}");
        let out = simulate(&dir, &yaml, &name, &["--allow-unsupported"]);
        assert!(
            out.status.success(),
            "{key}: {}",
            String::from_utf8_lossy(&out.stderr)
        );
        let m: serde_json::Value = serde_json::from_str(
            &std::fs::read_to_string(dir.join(&name).join("manifest.json")).unwrap(),
        )
        .unwrap();
        assert_eq!(m["ignored_unsupported"], serde_json::json!([key]), "{key}");
    }
}

#[test]
fn inert_keys_only_warn() {
    let dir = testkit::temp_dir("config-inert");
    let b = base();
    for (key, yaml) in [
        ("record_twist", format!("record_twist: true\n{b}")),
        (
            "scenario.groups[0].name",
            b.replace("      number: 20", "      number: 20\n      name: fleet"),
        ),
    ] {
        let out = simulate(&dir, &yaml, "x", &["--force"]);
        assert!(out.status.success(), "{key}");
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(
            err.contains(&format!(
                "key `{key}`: known to navground, does not change the runs"
            )),
            "{err}"
        );
        let m = std::fs::read_to_string(dir.join("x/manifest.json")).unwrap();
        assert!(!m.contains("ignored_unsupported"));
    }
}
