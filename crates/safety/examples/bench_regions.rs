//! Times fit + calibrate of the paper's collision experiment (4000 training rows, 5000 calibration
//! rows): libsvm-rs SVM (sigma 0.5, eta 0.3, tau 0.5), scores of the calibration rows, PS and CP.
//! Used by scripts/bench_regions.sh. usage: bench_regions SPLIT_DIR REPEATS (SPLIT_DIR holds
//! dataset.csv and the split files, as for scripts/sklearn_bench_regions.py)

use safety::{
    FeatureSet, LabelMapping, Outcome, RegionConfig, ScoreModel, SolverOptions, SplitData,
    SvmParams, conformal, fit_svm, probabilistic_scaling,
};
use std::time::Instant;

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let repeats: usize = args[2].parse().expect("repeats");
    let data = SplitData::from_paper_dir(
        args[1].as_ref(),
        FeatureSet::Topological,
        Outcome::Safe,
        LabelMapping::Paper,
    )
    .expect("split data");
    let cfg = RegionConfig::paper(0.1);
    let mut times = Vec::new();
    let mut fit_times = Vec::new();
    let mut rho = (0.0, 0.0);
    for _ in 0..repeats {
        let t = Instant::now();
        let model = fit_svm(
            &data.train.x,
            &data.train.y,
            &data.feature_names,
            &SvmParams::PAPER,
            &SolverOptions::default(),
        )
        .expect("fit");
        let fit = t.elapsed().as_secs_f64();
        let s = model.scores(&data.calib.x);
        let ps = probabilistic_scaling(&s, &data.calib.y, cfg.epsilon, cfg.ps_index).expect("ps");
        let cp = conformal(&s, &data.calib.y, cfg.epsilon, cfg.cp_rule).expect("cp");
        times.push(t.elapsed().as_secs_f64());
        fit_times.push(fit);
        rho = (ps.rho_eps, cp.rho_eps);
    }
    times.sort_by(f64::total_cmp);
    fit_times.sort_by(f64::total_cmp);
    println!(
        "toposafe fit+calibrate median {:.4} s min {:.4} s (fit {:.4} s) over {repeats}; rho_ps {:.5} rho_cp {:.5}",
        times[repeats / 2],
        times[0],
        fit_times[repeats / 2],
        rho.0,
        rho.1
    );
}
