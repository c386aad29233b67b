//! Out-of-range behaviour values, as navground treats them (reliability issue). Expected values
//! come from the real navground 0.2.2 and 0.7.0 (pip), probed in the test by
//! `scripts/navground_clamp_probe.py` (it loads the YAML, builds the world and reads the
//! behaviour's properties back): both versions clamp `horizon` and `safety_margin` below at 0
//! (`Behavior::set_horizon` / `set_safety_margin`, `std::max(0, v)`), clamp `resolution` to
//! [1, 361] after reading it as an int (-7 wraps as unsigned to 361), and fail to build the world
//! when `resolution` is not an integer. toposafe must then give a clamped value the same runs as
//! the clamp's result, and reject a non-integer resolution with exit 2.

use std::path::Path;
use std::process::Command;

/// `(case, behaviour properties or the error)` for each probe case, from navground `venv`.
fn probe(venv: &str, cases: &[&str]) -> Vec<(String, String)> {
    let out = testkit::run_python(venv, "scripts/navground_clamp_probe.py", cases);
    out.lines()
        .skip(1)
        .map(|l| {
            let (name, rest) = l.split_once(": ").unwrap();
            (name.to_string(), rest.to_string())
        })
        .collect()
}

fn prop(line: &str, key: &str) -> String {
    let at = line.find(" init: ").expect("world built");
    let init = &line[at..];
    let k = init.find(&format!("{key}=")).unwrap() + key.len() + 1;
    init[k..].split([' ', ';']).next().unwrap().to_string()
}

#[test]
fn navground_clamps_and_rejects_as_documented() {
    let cases = [
        "horizon=-5",
        "safety_margin=-0.5",
        "resolution=-7",
        "resolution=0",
        "resolution=1.5",
    ];
    for venv in ["navground022", "navground070"] {
        let got = probe(venv, &cases);
        let find = |c: &str| {
            got.iter()
                .find(|(n, _)| n == c)
                .map(|(_, r)| r.clone())
                .unwrap()
        };
        assert_eq!(prop(&find("horizon=-5"), "h"), "0", "{venv}");
        assert_eq!(prop(&find("safety_margin=-0.5"), "sm"), "0", "{venv}");
        assert_eq!(prop(&find("resolution=-7"), "res"), "361", "{venv}");
        assert_eq!(prop(&find("resolution=0"), "res"), "1", "{venv}");
        assert!(find("resolution=1.5").contains("INIT-EXC"), "{venv}");
    }
}

fn simulate(dir: &Path, tag: &str, from: &str, to: &str) -> std::process::Output {
    let yaml = navsim::config::COLLISION_YAML.replacen(from, to, 1);
    assert_ne!(
        yaml,
        navsim::config::COLLISION_YAML,
        "{from} is in the config"
    );
    let cfg = dir.join(format!("{tag}.yaml"));
    std::fs::write(&cfg, yaml).unwrap();
    Command::new(env!("CARGO_BIN_EXE_toposafe"))
        .args(["simulate", "--config"])
        .arg(&cfg)
        .args(["--runs", "2", "--steps", "60", "--quiet", "--out"])
        .arg(dir.join(tag))
        .output()
        .unwrap()
}

fn runs_csv(dir: &Path, tag: &str) -> String {
    std::fs::read_to_string(dir.join(tag).join("runs.csv")).unwrap()
}

#[test]
fn toposafe_clamps_like_navground_and_rejects_a_fractional_resolution() {
    let dir = testkit::temp_dir("clamps");
    const H: &str = "horizon: 5.0";
    let pairs = [
        (
            H,
            "horizon: 5.0\n        resolution: -7",
            "horizon: 5.0\n        resolution: 361",
        ),
        (
            H,
            "horizon: 5.0\n        resolution: 0",
            "horizon: 5.0\n        resolution: 1",
        ),
        (H, "horizon: -5", "horizon: 0"),
    ];
    for (k, (from, clamped, limit)) in pairs.iter().enumerate() {
        let a = simulate(&dir, &format!("a{k}"), from, clamped);
        let b = simulate(&dir, &format!("b{k}"), from, limit);
        assert!(
            a.status.success(),
            "{clamped}: {}",
            String::from_utf8_lossy(&a.stderr)
        );
        assert!(
            b.status.success(),
            "{limit}: {}",
            String::from_utf8_lossy(&b.stderr)
        );
        assert_eq!(
            runs_csv(&dir, &format!("a{k}")),
            runs_csv(&dir, &format!("b{k}")),
            "{clamped} vs {limit}"
        );
    }
    let o = simulate(&dir, "frac", H, "horizon: 5.0\n        resolution: 1.5");
    assert_eq!(o.status.code(), Some(2));
    let e = String::from_utf8_lossy(&o.stderr);
    assert!(e.contains("resolution") && e.contains("integer"), "{e}");
    assert!(!dir.join("frac").exists(), "nothing written");
}
