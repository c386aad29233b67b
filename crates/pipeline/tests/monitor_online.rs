//! The online monitor equals the offline computation exactly: simulated runs streamed step by step
//! as CSV and as JSON lines (positions printed as the exact f64 values of the simulator's f32
//! coordinates) give, at every checkpoint, the same features and scores as the offline replay of
//! the same runs, bit for bit. And the stream reader's bad input: malformed lines skipped with
//! their number (or fatal with strict), steps out of order or missing, agents missing.

use pipeline::monitor::{FitRequest, MonitoredRun, Online, StepReader, events, fit, replay};
use std::fmt::Write as _;
use vocab::Outcome;

fn csv_of(pos: &navsim::positions::Positions) -> String {
    let mut s = String::from("step,agent,x,y\n");
    for k in 0..pos.steps() {
        for (a, p) in pos.step(k).iter().enumerate() {
            writeln!(s, "{k},{a},{},{}", p[0] as f64, p[1] as f64).unwrap();
        }
    }
    s
}

fn jsonl_of(pos: &navsim::positions::Positions) -> String {
    let mut s = String::new();
    for k in 0..pos.steps() {
        let agents: Vec<[f64; 2]> = pos
            .step(k)
            .iter()
            .map(|p| [p[0] as f64, p[1] as f64])
            .collect();
        writeln!(s, "{}", serde_json::json!({"step": k, "agents": agents})).unwrap();
    }
    s
}

#[test]
fn streamed_runs_score_as_the_offline_replay() {
    let mut cfg = navsim::ExperimentConfig::paper_collision();
    cfg.steps = 400;
    let sem = navsim::Semantics::default();
    let mut runs = Vec::new();
    let mut positions = Vec::new();
    for seed in 0..160 {
        let (o, series, pos) =
            pipeline::runs::simulate_series(&cfg, seed, sem, seed >= 150).unwrap();
        let dt = cfg.time_step as f64;
        runs.push(MonitoredRun {
            seed,
            series,
            min_distance: Vec::new(),
            params: [
                o.params.safety_margin as f64,
                o.params.eta as f64,
                o.params.tau as f64,
            ],
            time_step: dt,
            event: events(&o, Outcome::Safe, dt, cfg.steps),
        });
        positions.extend(pos);
    }
    let model = fit(&FitRequest {
        train: &runs[..80],
        calib: &runs[80..150],
        label: Outcome::Safe,
        every_s: 5.0,
        window_steps: 30,
        max_steps: 400,
        epsilon: 0.2,
        delta: 0.05,
        max_rows: 3000,
        experiment_yaml: String::new(),
        semantics: sem.to_string(),
    })
    .unwrap();
    for (run, pos) in runs[150..].iter().zip(&positions) {
        let offline = replay(&model, run);
        for text in [csv_of(pos), jsonl_of(pos)] {
            let mut reader = StepReader::new(text.as_bytes(), "run", true);
            let mut online = Online::new(&model, None).unwrap();
            let mut got = Vec::new();
            while let Some(step) = reader.next_step().unwrap() {
                if let Some(r) = online.push_step(&step).unwrap() {
                    got.push(r.checkpoint);
                }
            }
            assert_eq!(got.len(), offline.checkpoints.len());
            for (a, b) in got.iter().zip(&offline.checkpoints) {
                assert_eq!(a.steps, b.steps);
                let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
                assert_eq!(
                    bits(&a.features),
                    bits(&b.features),
                    "seed {} step {}",
                    run.seed,
                    a.steps
                );
                assert_eq!(a.score.map(f64::to_bits), b.score.map(f64::to_bits));
            }
        }
    }
}

fn read_all(text: &str, strict: bool) -> Result<(usize, Vec<String>), String> {
    let mut r = StepReader::new(text.as_bytes(), "in.csv", strict);
    let mut n = 0;
    while r.next_step().map_err(|e| e.to_string())?.is_some() {
        n += 1;
    }
    Ok((n, r.skipped))
}

#[test]
fn stream_bad_input() {
    let ok = "step,agent,x,y\n0,0,0,0\n0,1,1,0\n1,1,2,0\n1,0,0,0\n";
    assert_eq!(read_all(ok, true).unwrap(), (2, vec![]));
    let bad_line = "step,agent,x,y\n0,0,0,0\n0,1,1,0\nnot,a,row\n1,0,0,0\n1,1,2,0\n";
    let (n, skipped) = read_all(bad_line, false).unwrap();
    assert_eq!(
        (n, skipped),
        (
            2,
            vec!["in.csv: line 4: 3 fields; expected 4 (step,agent,x,y); skipped".to_string()]
        )
    );
    assert_eq!(
        read_all(bad_line, true).unwrap_err(),
        "in.csv: line 4: 3 fields; expected 4 (step,agent,x,y)"
    );
    let missing_step = "step,agent,x,y\n0,0,0,0\n2,0,1,0\n";
    assert!(
        read_all(missing_step, true)
            .unwrap_err()
            .contains("step 2 after step 0; expected step 0 or 1 (a step is missing)")
    );
    let out_of_order = "{\"step\": 0, \"agents\": [[0, 0]]}\n{\"step\": 0, \"agents\": [[0, 0]]}\n";
    assert_eq!(
        read_all(out_of_order, true).unwrap_err(),
        "in.csv: line 2: step 0; expected step 1 (out of order)"
    );
    let missing_agent = "step,agent,x,y\n0,0,0,0\n0,2,1,0\n";
    assert_eq!(
        read_all(missing_agent, true).unwrap_err(),
        "in.csv: step 0: agent 1 missing; expected agents 0..1 once each"
    );
    let no_header = "0,0,0,0\n";
    assert!(
        read_all(no_header, true)
            .unwrap_err()
            .contains("expected the CSV header `step,agent,x,y`")
    );
    // One endless line (a broken pipe feeding no newline) is an error at the 1 MiB bound, even
    // when malformed lines are otherwise skipped.
    let endless = format!(
        "step,agent,x,y\n0,0,0,{}",
        "1".repeat(pipeline::monitor::MAX_LINE + 10)
    );
    assert_eq!(
        read_all(&endless, false).unwrap_err(),
        format!(
            "in.csv: line 2: longer than {} bytes; expected one step (JSON) or one agent (CSV) per line",
            pipeline::monitor::MAX_LINE
        )
    );
}
