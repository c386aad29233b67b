//! Extreme but finite values (reliability issue): what cannot be computed in f32 is rejected with
//! the key path and the valid range; what can is accepted. Values chosen by hand.

use super::{COLLISION_YAML, ConfigError, parse};

/// The collision config with the first `from` replaced by `to`.
fn with(from: &str, to: &str) -> String {
    assert!(COLLISION_YAML.contains(from), "collision.yaml has `{from}`");
    COLLISION_YAML.replacen(from, to, 1)
}

fn rejected(yaml: &str) -> String {
    match parse(yaml) {
        Err(e @ ConfigError::Key { .. }) => e.to_string(),
        other => panic!("expected a key error, got {other:?}"),
    }
}

#[test]
fn side_zero_is_rejected_with_the_range() {
    assert_eq!(
        rejected(&with("side: 4", "side: 0")),
        "key `scenario.side`: 0 is out of range: expected a finite length > 0 (at most 3.4e38, the 32-bit float range)"
    );
}

#[test]
fn side_beyond_f32_is_rejected_with_the_range() {
    assert_eq!(
        rejected(&with("side: 4", "side: 1e39")),
        "key `scenario.side`: 1e39 is out of range: expected a finite length > 0 (at most 3.4e38, the 32-bit float range)"
    );
}

#[test]
fn radius_beyond_f32_is_rejected() {
    assert_eq!(
        rejected(&with("radius: 0.08", "radius: 1e39")),
        "key `scenario.groups[0].radius`: 1e39 is out of range: expected a finite length >= 0 (at most 3.4e38, the 32-bit float range)"
    );
}

#[test]
fn time_step_beyond_f32_is_rejected() {
    assert_eq!(
        rejected(&with("time_step: 0.1", "time_step: 1e39")),
        "key `time_step`: 1e39 is out of range: expected a finite duration > 0 (at most 3.4e38, the 32-bit float range)"
    );
}

/// 1e-50 is positive as written but rounds to 0 as f32; the message says so.
#[test]
fn time_step_that_rounds_to_zero_is_rejected() {
    assert_eq!(
        rejected(&with("time_step: 0.1", "time_step: 1e-50")),
        "key `time_step`: 1e-50 is out of range: expected a finite duration > 0 (at most 3.4e38, the 32-bit float range; 1e-50 rounds to 0)"
    );
}

/// `target_margin = side/2`: every agent starts at the centre (cross.rs clamps the half-width
/// `side/2 - target_margin` at 0), where the initial spacing divides 0 by 0.
#[test]
fn target_margin_at_half_side_is_rejected() {
    let e = rejected(&with("target_margin: 0.1", "target_margin: 2"));
    assert_eq!(
        e,
        "key `scenario.target_margin`: 2 is out of range: with 20 agents expected a length < side/2 = 2 (by at least 1.1e-19): the agents start in [-p, p]² with p = side/2 - target_margin, and at p = 0 (or so small that squared distances underflow to 0 in 32-bit floats) they start on one point, where the initial spacing divides 0 by 0"
    );
    let e = rejected(&with("target_margin: 0.1", "target_margin: 3"));
    assert!(
        e.starts_with("key `scenario.target_margin`: 3 is out of range: with 20 agents expected a length < side/2 = 2 "),
        "{e}"
    );
}

/// A missing `target_margin` takes navground's 0.5, which a side of 1 leaves no room for.
#[test]
fn default_target_margin_is_named_as_the_default() {
    let e = rejected(&with("  target_margin: 0.1\n", "").replace("side: 4", "side: 1"));
    assert!(
        e.starts_with(
            "key `scenario.target_margin`: 0.5 (the default) is out of range: with 20 agents expected a length < side/2 = 0.5 "
        ),
        "{e}"
    );
}

/// A side so small that no target margin leaves a usable square names `side`.
#[test]
fn side_too_small_for_two_agents_is_rejected() {
    let e =
        rejected(&with("side: 4", "side: 1e-30").replace("target_margin: 0.1", "target_margin: 0"));
    assert!(
        e.starts_with(
            "key `scenario.side`: 1e-30 is out of range: with 20 agents expected a finite length >= 2.2e-19 (at most 3.4e38)"
        ),
        "{e}"
    );
}

/// One agent has no partner to be spaced from: it starts at the centre and the run is finite, as
/// in navground; so the same margins are accepted then.
#[test]
fn one_agent_may_start_at_the_centre() {
    let yaml = with("number: 20", "number: 1").replace("target_margin: 0.1", "target_margin: 2");
    let (mut cfg, _) = parse(&yaml).expect("one agent at the centre is computable");
    cfg.steps = 50;
    let mut finite = true;
    crate::run_with(&cfg, 0, crate::Semantics::V022, |_, w| {
        finite &= w.agents.iter().all(|a| a.pos.iter().all(|x| x.is_finite()));
    });
    assert!(finite);
}

/// Every f32 key (lengths, durations, speeds, behaviour values, sampler bounds) rejects a value
/// beyond the f32 range, naming its own path.
#[test]
fn every_f32_key_rejects_a_value_beyond_f32() {
    let cases = [
        ("tolerance: 0.5", "tolerance: 1e39", "scenario.tolerance"),
        (
            "agent_margin: 0.1",
            "agent_margin: -1e39",
            "scenario.agent_margin",
        ),
        (
            "target_margin: 0.1",
            "target_margin: 1e39",
            "scenario.target_margin",
        ),
        (
            "control_period: 0.1",
            "control_period: 1e39",
            "scenario.groups[0].control_period",
        ),
        (
            "speed_tolerance: 0.02",
            "speed_tolerance: 1e39",
            "scenario.groups[0].speed_tolerance",
        ),
        (
            "speed_tolerance: 0.02",
            "speed_tolerance: 0.02\n      angular_speed_tolerance: 1e39",
            "scenario.groups[0].angular_speed_tolerance",
        ),
        (
            "wheel_axis: 0.094",
            "wheel_axis: 1e39",
            "scenario.groups[0].kinematics.wheel_axis",
        ),
        (
            "max_speed: 0.166",
            "max_speed: 1e39",
            "scenario.groups[0].kinematics.max_speed",
        ),
        (
            "max_speed: 0.166",
            "max_speed: 0.166\n        max_angular_speed: 1e39",
            "scenario.groups[0].kinematics.max_angular_speed",
        ),
        (
            "optimal_speed: 0.12",
            "optimal_speed: 1e39",
            "scenario.groups[0].behavior.optimal_speed",
        ),
        (
            "horizon: 5.0",
            "horizon: -1e39",
            "scenario.groups[0].behavior.horizon",
        ),
        (
            "horizon: 5.0",
            "horizon: 5.0\n        aperture: 1e39",
            "scenario.groups[0].behavior.aperture",
        ),
        (
            "to: 0.1",
            "to: 1e39",
            "scenario.groups[0].behavior.safety_margin.to",
        ),
        (
            "range_of_view: 5.0",
            "range_of_view: 1e39",
            "scenario.groups[0].state_estimation.range_of_view",
        ),
    ];
    for (from, to, path) in cases {
        let e = rejected(&with(from, to));
        let v = to.rsplit(": ").next().unwrap();
        assert!(
            e.starts_with(&format!(
                "key `{path}`: {v} is out of range: expected a finite "
            )),
            "{to}: {e}"
        );
        assert!(e.contains("at most 3.4e38"), "{to}: {e}");
    }
}

/// Speeds default to +inf (no limit); a written value beyond f32 is still an error, which says
/// how to get no limit.
#[test]
fn a_speed_beyond_f32_points_to_leaving_the_key_out() {
    assert_eq!(
        rejected(&with("max_speed: 0.166", "max_speed: 1e39")),
        "key `scenario.groups[0].kinematics.max_speed`: 1e39 is out of range: expected a finite speed >= 0 (at most 3.4e38, the 32-bit float range; leave the key out for no limit)"
    );
}

/// Both bounds fit in f32 but their difference does not: navground draws `r·(to − from) + from`.
#[test]
fn sampler_spread_beyond_f32_is_rejected() {
    let yaml = with(
        "from: 0.0\n          to: 0.1",
        "from: -3e38\n          to: 3e38",
    );
    assert_eq!(
        rejected(&yaml),
        "key `scenario.groups[0].behavior.safety_margin`: to - from = 6e38 is out of range: expected at most 3.4e38 (navground draws r·(to - from) + from in 32-bit floats)"
    );
}

/// The largest f32 itself and lengths far beyond the paper's are accepted.
#[test]
fn large_but_finite_values_are_accepted() {
    for (from, to) in [
        ("side: 4", "side: 3.4e38"),
        ("side: 4", "side: 1e6"),
        ("time_step: 0.1", "time_step: 1e10"),
        ("radius: 0.08", "radius: 1e30"),
        ("horizon: 5.0", "horizon: 1e38"),
        ("target_margin: 0.1", "target_margin: 1.9999"),
    ] {
        parse(&with(from, to)).unwrap_or_else(|e| panic!("{to}: {e}"));
    }
}

/// A large but computable side simulates to finite positions (agents spread over a 1e6 m square).
#[test]
fn a_large_side_simulates_to_finite_positions() {
    for (from, to) in [
        ("side: 4", "side: 1e6"),
        ("target_margin: 0.1", "target_margin: 1.9999"),
    ] {
        let (mut cfg, _) = parse(&with(from, to)).unwrap();
        cfg.steps = 100;
        for sem in [crate::Semantics::V022, crate::Semantics::V070] {
            let mut finite = true;
            let out = crate::run_with(&cfg, 3, sem, |_, w| {
                finite &= w
                    .agents
                    .iter()
                    .all(|a| a.pos.iter().chain(&a.vel).all(|x| x.is_finite()));
            });
            assert!(finite && out.steps > 0, "{to} {sem:?}");
        }
    }
}

/// The bound the messages write as 1.1e-19 (and 2.2e-19 for `side`) is 2^-63, whose square is a
/// normal f32.
#[test]
fn min_half_width_is_two_to_the_minus_63() {
    use super::parser::MIN_HALF_WIDTH;
    assert_eq!(MIN_HALF_WIDTH, 2f32.powi(-63));
    assert!((MIN_HALF_WIDTH * MIN_HALF_WIDTH).is_normal());
    assert_eq!(format!("{:.1e}", MIN_HALF_WIDTH), "1.1e-19");
    assert_eq!(format!("{:.1e}", 2.0 * MIN_HALF_WIDTH), "2.2e-19");
}
