//! `toposafe design` end to end with real (short) simulations: the same design whatever the
//! thread count, each search run's recorded target equal to what `toposafe simulate` gives for
//! that run's parameters and seed, the rerun rule, and bad input (exit 2, one line, nothing
//! written).

mod common;
use common::{arg, toposafe, toposafe_ok};

/// Small search and verification sizes: 2 rounds of 20 runs, 60 verification runs.
const SIZES: [&str; 12] = [
    "--budget",
    "40",
    "--round",
    "20",
    "--verify",
    "60",
    "--epsilon",
    "0.2",
    "--confidence",
    "0.9",
    "--grid",
    "8",
];

/// `toposafe [-q] design` of the deadlock preset (10 s runs) at [`SIZES`], `--threads T --out OUT`.
fn small_in(out: &std::path::Path, threads: &str, quiet: bool) -> std::process::Output {
    let out = arg(out);
    let mut args: Vec<&str> = if quiet { vec!["-q"] } else { vec![] };
    args.extend_from_slice(&[
        "design",
        "--preset",
        "deadlock",
        "--target",
        "compliant",
        "--steps",
        "100",
    ]);
    args.extend_from_slice(&SIZES);
    args.extend_from_slice(&["--threads", threads, "--out", &out]);
    toposafe(&args)
}

fn small(out: &std::path::Path, threads: &str) -> std::process::Output {
    let o = small_in(out, threads, true);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    o
}

#[test]
fn design_is_deterministic_and_its_runs_are_the_simulators() {
    let tmp = testkit::temp_dir("design-cli");
    let (a, b) = (tmp.join("a"), tmp.join("b"));
    small(&a, "1");
    small(&b, "2");
    for f in [
        "design.json",
        "design.md",
        "search_runs.csv",
        "verification_runs.csv",
        "slice_safety_margin_eta.png",
    ] {
        let (x, y) = (
            std::fs::read(a.join(f)).unwrap(),
            std::fs::read(b.join(f)).unwrap(),
        );
        assert!(x == y, "{f} differs between 1 and 2 threads");
    }
    let json: serde_json::Value =
        serde_json::from_slice(&std::fs::read(a.join("design.json")).unwrap()).unwrap();
    let d = &json["design"];
    assert_eq!(d["search_runs"].as_array().unwrap().len(), 40);
    assert_eq!(d["verification_runs"].as_array().unwrap().len(), 60);
    let status = d["status"].as_str().unwrap();
    assert!(
        status == "found" || status == "none found within budget",
        "{status}"
    );
    assert_eq!(
        d["found"].as_bool().unwrap(),
        d["verification"]["passed"].as_bool().unwrap()
    );

    // Three search runs simulated again by `simulate` from a config with their parameters as
    // constants: the compliant label (no collision record, no deadlocked agent) must agree.
    let csv = std::fs::read_to_string(a.join("search_runs.csv")).unwrap();
    let yaml = navsim::config::DEADLOCK_YAML;
    for line in csv.lines().skip(1).take(3) {
        let f: Vec<&str> = line.split(',').collect();
        let (seed, sigma, eta, tau) = (f[1], f[2], f[3], f[4]);
        let value = |v: &str| format!("{}", v.parse::<f64>().unwrap() as f32);
        let cfg = yaml
            .replacen("tau:\n          sampler: uniform\n          from: 0.0\n          to: 1.0\n          once: true", &format!("tau: {}", value(tau)), 1)
            .replacen("eta:\n          sampler: uniform\n          from: 0.0\n          to: 1.0\n          once: true", &format!("eta: {}", value(eta)), 1)
            .replacen("safety_margin:\n          sampler: uniform\n          from: 0.0\n          to: 0.5\n          once: true", &format!("safety_margin: {}", value(sigma)), 1);
        assert!(!cfg.contains("sampler"), "the three samplers were replaced");
        let path = tmp.join(format!("run_{seed}.yaml"));
        std::fs::write(&path, cfg).unwrap();
        let out = tmp.join(format!("sim_{seed}"));
        toposafe_ok(&[
            "-q",
            "simulate",
            "--config",
            &arg(&path),
            "--runs",
            "1",
            "--run-index",
            seed,
            "--steps",
            "100",
            "--out",
            &arg(&out),
        ]);
        let runs = std::fs::read_to_string(out.join("runs.csv")).unwrap();
        let row: Vec<&str> = runs.lines().nth(1).unwrap().split(',').collect();
        let compliant = row[5] == "0" && row[6] == "0";
        assert_eq!(
            compliant,
            f[5] == "1",
            "seed {seed}: simulate gives {row:?}, design {line}"
        );
    }

    // The same request again (another thread count): nothing to do.
    let out = small_in(&a, "1", false);
    assert!(out.status.success());
    assert!(String::from_utf8_lossy(&out.stderr).contains("nothing to do"));
}

fn refused(args: &[&str], needle: &str) {
    let tmp = testkit::temp_dir("design-refused");
    let out_dir = tmp.join("out");
    let mut all: Vec<String> = args.iter().map(|s| s.to_string()).collect();
    all.extend(["--out".to_string(), arg(&out_dir)]);
    let all: Vec<&str> = all.iter().map(|s| s.as_str()).collect();
    let out = toposafe(&all);
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{args:?}: {err}");
    assert!(err.contains(needle), "{args:?}: {err}");
    assert_eq!(err.trim_end().lines().count(), 1, "one line: {err}");
    assert!(!out_dir.exists(), "{args:?} wrote {}", out_dir.display());
}

#[test]
fn bad_input_is_exit_2_naming_the_reason() {
    let tmp = testkit::temp_dir("design-bad-input");
    // A target the config cannot produce: 4 s runs cannot show a deadlock.
    refused(
        &[
            "design",
            "--preset",
            "deadlock",
            "--target",
            "efficient",
            "--steps",
            "40",
        ],
        "cannot show a deadlock",
    );
    // A budget smaller than one round.
    refused(
        &[
            "design",
            "--preset",
            "deadlock",
            "--target",
            "compliant",
            "--budget",
            "50",
            "--round",
            "100",
        ],
        "--budget 50: smaller than one round of 100 runs",
    );
    // Configs the design cannot search, each an edit of the deadlock preset with --target safe:
    // (file, config, expected message).
    let fixed = navsim::config::DEADLOCK_YAML
        .replacen("tau:\n          sampler: uniform\n          from: 0.0\n          to: 1.0\n          once: true", "tau: 0.5", 1)
        .replacen("eta:\n          sampler: uniform\n          from: 0.0\n          to: 1.0\n          once: true", "eta: 0.5", 1)
        .replacen("safety_margin:\n          sampler: uniform\n          from: 0.0\n          to: 0.5\n          once: true", "safety_margin: 0.1", 1);
    assert!(!fixed.contains("sampler"));
    let cases = [
        // No sampled parameter.
        (
            "fixed.yaml",
            fixed,
            "samples none of safety_margin, eta, tau",
        ),
        // One agent cannot collide: a safe target would hold in every run.
        (
            "alone.yaml",
            navsim::config::DEADLOCK_YAML.replacen("number: 20", "number: 1", 1),
            "cannot collide",
        ),
        // Sampled per agent: a run has no single parameter point.
        (
            "per_agent.yaml",
            navsim::config::DEADLOCK_YAML.replacen("once: true", "once: false", 1),
            "once: false",
        ),
    ];
    for (name, yaml, needle) in cases {
        let path = tmp.join(name);
        std::fs::write(&path, yaml).unwrap();
        refused(
            &["design", "--config", &arg(&path), "--target", "safe"],
            needle,
        );
    }
    // Too few verification runs for the confidence.
    refused(
        &[
            "design", "--preset", "deadlock", "--target", "safe", "--verify", "30",
        ],
        "--verify 30: too few runs",
    );
    // An unknown target label.
    refused(
        &["design", "--preset", "deadlock", "--target", "fast"],
        "fast",
    );
    // A rule file without a rule.
    let rule = tmp.join("rule.txt");
    std::fs::write(&rule, "# nothing\n\n").unwrap();
    refused(
        &[
            "design",
            "--preset",
            "deadlock",
            "--target",
            "safe",
            "--rule-from",
            &arg(&rule),
        ],
        "no rule",
    );
}

#[test]
fn region_and_rule_targets() {
    let tmp = testkit::temp_dir("design-targets");
    let runs = tmp.join("runs");
    toposafe_ok(&[
        "-q",
        "simulate",
        "--preset",
        "deadlock",
        "--runs",
        "300",
        "--steps",
        "300",
        "--out",
        &arg(&runs),
    ]);
    let regions = tmp.join("regions");
    toposafe_ok(&[
        "-q",
        "regions",
        "--dataset",
        &arg(&runs.join("runs.csv")),
        "--label",
        "efficient",
        "--epsilon",
        "0.2",
        "--delta",
        "0.01",
        "--out",
        &arg(&regions),
    ]);
    let small: Vec<&str> = ["--steps", "300"].into_iter().chain(SIZES).collect();
    // A region fitted for another label than the target.
    let mut args = vec![
        "design",
        "--preset",
        "deadlock",
        "--target",
        "compliant",
        "--region-from",
    ];
    let r = arg(&regions);
    args.push(&r);
    args.extend_from_slice(&small);
    refused(&args, "label `efficient`; the target is `compliant`");
    // The region of its own label: the report says the region's guarantee does not carry over.
    let out = tmp.join("in-region");
    let o = arg(&out);
    let mut args = vec![
        "-q",
        "design",
        "--preset",
        "deadlock",
        "--target",
        "efficient",
        "--region-from",
        &r,
        "--out",
        &o,
    ];
    args.extend_from_slice(&small);
    toposafe_ok(&args);
    let md = std::fs::read_to_string(out.join("design.md")).unwrap();
    assert!(
        md.contains("inside the cp region of") && md.contains("does not carry over"),
        "{md}"
    );
    // A rule on a parameter: each run's target is then the rule on its own (f32) parameter,
    // known without simulating (hand check).
    let rule = tmp.join("rule.txt");
    std::fs::write(
        &rule,
        "# runs with a small safety margin\nsafety_margin <= 0.2\n",
    )
    .unwrap();
    let out = tmp.join("rule");
    let (ru, o) = (arg(&rule), arg(&out));
    let mut args = vec![
        "-q",
        "design",
        "--preset",
        "deadlock",
        "--target",
        "safe",
        "--rule-from",
        &ru,
        "--out",
        &o,
    ];
    args.extend_from_slice(&small);
    toposafe_ok(&args);
    let csv = std::fs::read_to_string(out.join("search_runs.csv")).unwrap();
    let mut both = [0, 0];
    for line in csv.lines().skip(1) {
        let f: Vec<&str> = line.split(',').collect();
        let sigma = f[2].parse::<f64>().unwrap() as f32;
        let expected = (sigma as f64) <= 0.2;
        assert_eq!(f[5] == "1", expected, "{line}");
        both[expected as usize] += 1;
    }
    assert!(
        both[0] > 0 && both[1] > 0,
        "runs on both sides of the rule: {both:?}"
    );
}
