//! `toposafe design`: behaviour parameters chosen before deployment. An adaptive search over the
//! config's sampled parameter box proposes a box (a rule `lo <= σ <= hi and ...`) where the
//! target (+1: no collision, no deadlock, or both; or "the run's entropy statistics land in a
//! region") is likely, from its own runs only; the box is then verified once on fresh runs drawn
//! uniformly inside it, with a one-sided Clopper-Pearson lower bound on the target rate at the
//! requested confidence, passed or failed against 1 - ε.
//!
//! What the bound means: with probability at least `confidence` over the verification runs, the
//! average target rate over the box under uniform sampling of the parameters is at least the
//! bound. It is an average over the box, not a guarantee at every point of it. When the target is
//! a region, the region's own ε-guarantee (about runs drawn like its training runs) does not
//! carry over to the parameters restricted to the box; the verified bound is what holds.
//! A failed verification is reported as "none found within budget" with the box and its bounds;
//! the verification runs are never used to choose another box.
//!
//! ```
//! use pipeline::design::{Dimension, DesignOptions, Oracle, design};
//! /// P(target | x) = 1 - x on x in [0, 1] (a known probability: the seam tests use).
//! struct Linear(Vec<Dimension>);
//! impl Oracle for Linear {
//!     fn dimensions(&self) -> &[Dimension] { &self.0 }
//!     fn target(&self, x: &[f64], seed: u32) -> pipeline::Result<bool> {
//!         Ok((seed as f64 / 4294967296.0) < 1.0 - x[0])
//!     }
//!     fn describe(&self) -> String { "P = 1 - x".into() }
//! }
//! let o = Linear(vec![Dimension { name: "x".into(), unit: "m".into(), from: 0.0, to: 1.0 }]);
//! let opts = DesignOptions { epsilon: 0.2, budget: 200, round: 50, verify: 200, ..DesignOptions::default() };
//! let d = design(&o, &opts, &pipeline::Silent).unwrap();
//! assert_eq!(d.search_runs.len(), 200);
//! assert_eq!(d.verification_runs.len(), 200);
//! // The box starts at x = 0, where the rate is highest; its true average is 1 - hi/2.
//! assert_eq!(d.chosen.lo, [0.0]);
//! if d.found {
//!     assert!(d.verification.lower_bound >= 0.8);
//! }
//! ```

pub mod oracle;
pub mod search;
pub mod space;
pub mod surrogate;

pub use oracle::{Oracle, SimulatorOracle, Target};
pub use space::{Dimension, Draws, Stream, UnitBox};
pub use surrogate::{Estimate, Surrogate};

use crate::error::{Error, Result};
use crate::progress::Progress;
use serde::Serialize;

/// How the search runs are placed.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Default)]
#[serde(rename_all = "lowercase")]
pub enum Strategy {
    /// A uniform first round, then rounds placed by the surrogate near the level set.
    #[default]
    Adaptive,
    /// Every search run uniform in the sampled box (the baseline a plain sweep gives).
    Uniform,
}

/// The design's settings.
#[derive(Debug, Clone, Serialize)]
pub struct DesignOptions {
    /// The box must have a target rate of at least 1 - ε (in (0, 1)).
    pub epsilon: f64,
    /// Confidence of the verified lower bound (in (0, 1)).
    pub confidence: f64,
    /// Search runs (simulations the search may use), at least one round.
    pub budget: usize,
    /// Runs per round.
    pub round: usize,
    /// Verification runs, drawn uniformly in the chosen box (on top of the budget).
    pub verify: usize,
    /// Design seed: every point, candidate and simulator seed is drawn from it.
    pub seed: u64,
    /// Where the search runs go.
    pub strategy: Strategy,
    /// Box edges lie on a grid of this many cells per parameter.
    pub grid: usize,
    /// Candidate points scored per adaptive round.
    pub candidates: usize,
}

impl Default for DesignOptions {
    fn default() -> Self {
        DesignOptions {
            epsilon: 0.1,
            confidence: 0.99,
            budget: 600,
            round: 100,
            verify: 400,
            seed: 0,
            strategy: Strategy::Adaptive,
            grid: 16,
            candidates: 2000,
        }
    }
}

/// The largest budget the surrogate's leave-one-out fit (quadratic in runs) is allowed.
pub const MAX_BUDGET: usize = 20_000;

/// The most verification runs (each is kept in design.json).
pub const MAX_VERIFY: usize = 1_000_000;

/// The most candidates scored per round.
pub const MAX_CANDIDATES: usize = 1_000_000;

/// The most grid boxes the box search enumerates ((g (g + 1) / 2)^d for g cells and d
/// parameters): 16 cells give 2.5 M for three parameters, 24 cells 27 M.
pub const MAX_BOXES: u64 = 30_000_000;

/// One simulated (or oracle) run.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct DesignRun {
    /// Search round (0 = the uniform first round); `None` for a verification run.
    pub round: Option<usize>,
    /// The parameter values, in the dimensions' units and order.
    pub point: Vec<f64>,
    /// The simulator seed.
    pub seed: u32,
    /// Whether the run met the target.
    pub target: bool,
}

/// What one round did.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Round {
    /// 0-based.
    pub round: usize,
    /// Runs simulated in it.
    pub runs: usize,
    /// Of which met the target.
    pub positives: usize,
    /// Bandwidths of the surrogate that placed them (normalised; empty for uniform runs).
    pub bandwidths: Vec<f64>,
}

/// The proposed box, in the parameters' units and normalised.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ChosenBox {
    /// Lower corner (units).
    pub lo: Vec<f64>,
    /// Upper corner (units).
    pub hi: Vec<f64>,
    /// Normalised box ([0, 1] per parameter).
    pub unit: UnitBox,
    /// Its volume over the sampled box's.
    pub volume: f64,
    /// The surrogate's average P(target) over it (from the search runs).
    pub predicted_rate: f64,
    /// The verification's pass probability if the box's rate were `predicted_rate` (the box
    /// maximises volume times it).
    pub pass_probability: f64,
    /// Search runs inside it, and how many met the target (descriptive: the search places its
    /// runs near the level set, so their rate is not the box's average).
    pub search_runs_inside: (usize, usize),
}

/// The verification of the box.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Verification {
    /// Fresh runs drawn uniformly in the box.
    pub runs: usize,
    /// Of which met the target.
    pub successes: usize,
    /// successes / runs.
    pub rate: f64,
    /// One-sided Clopper-Pearson lower bound on the box's average rate at `confidence`.
    pub lower_bound: f64,
    /// The bound's confidence.
    pub confidence: f64,
    /// 1 - ε.
    pub required: f64,
    /// The fewest successes among `runs` that pass (the least count whose bound reaches
    /// `required`).
    pub needed: usize,
    /// `lower_bound >= required`.
    pub passed: bool,
}

/// A design: the box, how it was found and its verification.
#[derive(Debug, Clone, Serialize)]
pub struct Design {
    /// The searched parameters.
    pub dimensions: Vec<Dimension>,
    /// The oracle's description of the target.
    pub target: String,
    /// The settings.
    pub options: DesignOptions,
    /// The rate at which `verify` runs are likely (one standard deviation above the fewest
    /// successes that pass) to certify 1 - ε at the confidence: the level the search's runs
    /// follow.
    pub required_rate: f64,
    /// The rounds.
    pub rounds: Vec<Round>,
    /// The box.
    pub chosen: ChosenBox,
    /// Its verification.
    pub verification: Verification,
    /// Whether the verification passed: a box with a verified rate of at least 1 - ε.
    pub found: bool,
    /// `found` or `none found within budget`.
    pub status: String,
    /// Search runs, in order.
    pub search_runs: Vec<DesignRun>,
    /// Verification runs, in order.
    pub verification_runs: Vec<DesignRun>,
    /// What the bound is and is not.
    pub notes: Vec<String>,
}

/// One-sided Clopper-Pearson lower bound (`rules::anchors::clopper_pearson_lower`, checked
/// against scipy there).
pub use rules::anchors::clopper_pearson_lower;

/// The level the search follows: the smallest p (in steps of 0.0005) at which one
/// standard deviation fewer successes than expected among `verify` runs still gives a
/// Clopper-Pearson bound of at least `level`. Bad input when even `verify` successes out of
/// `verify` cannot (too few verification runs), naming the minimum.
///
/// ```
/// use pipeline::design::required_rate;
/// let p = required_rate(400, 0.99, 0.9).unwrap();
/// assert!(p > 0.92 && p < 0.95, "{p}");
/// // 0.99^(1/40) = 0.891 < 0.9: 40 runs, all good, cannot show 0.9 at 99 %.
/// let e = required_rate(40, 0.99, 0.9).unwrap_err().to_string();
/// assert!(e.contains("at least 44"), "{e}");
/// ```
pub fn required_rate(verify: usize, confidence: f64, level: f64) -> Result<f64> {
    let v = verify as f64;
    for i in 0..=2000 {
        let p = i as f64 / 2000.0;
        let k = (p * v - (v * p * (1.0 - p)).sqrt()).floor().max(0.0) as usize;
        if clopper_pearson_lower(k.min(verify), verify, confidence) >= level {
            return Ok(p);
        }
    }
    let min = ((1.0 - confidence).ln() / level.ln()).ceil();
    Err(Error::BadInput(format!(
        "--verify {verify}: too few runs to show a rate of {level} at confidence {confidence} even if all succeed; expected at least {min}"
    )))
}

fn check(o: &DesignOptions) -> Result<()> {
    let bad = |m: String| Err(Error::BadInput(m));
    if !(o.epsilon > 0.0 && o.epsilon < 1.0) {
        return bad(format!(
            "--epsilon {}: expected a number in (0, 1)",
            o.epsilon
        ));
    }
    if !(o.confidence > 0.0 && o.confidence < 1.0) {
        return bad(format!(
            "--confidence {}: expected a number in (0, 1)",
            o.confidence
        ));
    }
    if o.round == 0 {
        return bad("--round 0: expected at least 1 run per round".into());
    }
    if o.budget < o.round {
        return bad(format!(
            "--budget {}: smaller than one round of {} runs; expected at least {}",
            o.budget, o.round, o.round
        ));
    }
    if o.budget > MAX_BUDGET {
        return bad(format!(
            "--budget {}: the surrogate's fit grows with the square of the runs; expected at most {MAX_BUDGET}",
            o.budget
        ));
    }
    if !(1..=64).contains(&o.grid) {
        return bad(format!("--grid {}: expected 1 to 64 cells", o.grid));
    }
    if o.candidates == 0 || o.candidates > MAX_CANDIDATES {
        return bad(format!(
            "--candidates {}: expected 1 to {MAX_CANDIDATES}",
            o.candidates
        ));
    }
    if o.verify > MAX_VERIFY {
        return bad(format!(
            "--verify {}: expected at most {MAX_VERIFY} runs",
            o.verify
        ));
    }
    Ok(())
}

fn to_units(dims: &[Dimension], u: &[f64]) -> Vec<f64> {
    dims.iter().zip(u).map(|(d, u)| d.at(*u)).collect()
}

fn normalise(dims: &[Dimension], x: &[f64]) -> Vec<f64> {
    dims.iter()
        .zip(x)
        .map(|(d, x)| (x - d.from) / (d.to - d.from))
        .collect()
}

/// Runs the oracle at `units` points with `seeds`, in parallel, results in order.
fn simulate(
    oracle: &dyn Oracle,
    stage: &str,
    units: &[Vec<f64>],
    seeds: &[u32],
    progress: &dyn Progress,
) -> Result<Vec<bool>> {
    crate::in_memory::per_seed(stage, 0..units.len() as u32, progress, |i| {
        oracle.target(&units[i as usize], seeds[i as usize])
    })
}

/// The search, the box and its verification (see the module docs). Deterministic for a seed
/// whatever the thread count: every draw is keyed by (seed, stream, index) and every parallel
/// result is collected in order. Progress: one unit per round (`design round k`) and one for the
/// verification.
pub fn design(
    oracle: &dyn Oracle,
    opts: &DesignOptions,
    progress: &dyn Progress,
) -> Result<Design> {
    check(opts)?;
    let dims = oracle.dimensions().to_vec();
    let d = dims.len();
    if d == 0 || d > 3 {
        return Err(Error::BadInput(format!(
            "{d} searched parameters; design searches 1 to 3"
        )));
    }
    let g = opts.grid as u64;
    let boxes = (g * (g + 1) / 2).pow(d as u32);
    if boxes > MAX_BOXES {
        return Err(Error::BadInput(format!(
            "--grid {}: {boxes} boxes over {d} parameters; expected at most {MAX_BOXES} (at most {} cells for {d} parameters)",
            opts.grid,
            (1..=64u64)
                .take_while(|g| (g * (g + 1) / 2).pow(d as u32) <= MAX_BOXES)
                .last()
                .unwrap_or(1)
        )));
    }
    let level = 1.0 - opts.epsilon;
    let required = required_rate(opts.verify, opts.confidence, level)?;
    let verifier = search::Verifier::new(opts.verify, opts.confidence, level)
        .ok_or_else(|| Error::internal("required_rate accepted a verification that cannot pass"))?;
    let draws = Draws::new(opts.seed);
    let mut unit_pts: Vec<Vec<f64>> = Vec::new();
    let mut runs: Vec<DesignRun> = Vec::new();
    let mut rounds = Vec::new();
    let n_rounds = opts.budget.div_ceil(opts.round);
    let first = match opts.strategy {
        Strategy::Adaptive => opts.round,
        Strategy::Uniform => opts.budget,
    };
    let mut round = 0;
    while runs.len() < opts.budget {
        let (new, bandwidths): (Vec<Vec<f64>>, Vec<f64>) = if round == 0 {
            let pts = (0..first as u64)
                .map(|i| draws.point(Stream::Search, i, d))
                .collect();
            (pts, Vec::new())
        } else {
            let y: Vec<bool> = runs.iter().map(|r| r.target).collect();
            let s = Surrogate::fit(&unit_pts, &y);
            let cands: Vec<Vec<f64>> = (0..opts.candidates as u64)
                .map(|i| draws.point(Stream::Candidates(round as u32), i, d))
                .collect();
            let k = opts.round.min(opts.budget - runs.len());
            // A quarter of the round along the level set, the rest uniform in the current best
            // box grown by two grid cells per side (what decides the answer: the box's average
            // and its edges). Chosen on bench_design_profile (20 seeds, ε 0.1 and 0.2).
            let grown = search::best_box(&s, d, opts.grid, &verifier)
                .unit
                .grown(2.0 / opts.grid as f64);
            let k_level = k.div_ceil(4);
            let picked = search::select_batch(&s, &cands, required, k_level);
            let mut pts: Vec<Vec<f64>> = picked.into_iter().map(|i| cands[i].clone()).collect();
            pts.extend(
                (0..(k - k_level) as u64)
                    .map(|i| grown.at(&draws.point(Stream::Inside(round as u32), i, d))),
            );
            (pts, s.bandwidths.clone())
        };
        let start = runs.len() as u64;
        let seeds: Vec<u32> = (0..new.len() as u64)
            .map(|i| draws.seed(Stream::SearchSeed, start + i))
            .collect();
        let units: Vec<Vec<f64>> = new.iter().map(|u| to_units(&dims, u)).collect();
        let stage = match opts.strategy {
            Strategy::Adaptive => format!("design round {}/{n_rounds}", round + 1),
            Strategy::Uniform => "design uniform runs".to_string(),
        };
        let targets = simulate(oracle, &stage, &units, &seeds, progress)?;
        rounds.push(Round {
            round,
            runs: new.len(),
            positives: targets.iter().filter(|t| **t).count(),
            bandwidths,
        });
        for ((u, x), (seed, t)) in new
            .into_iter()
            .zip(units)
            .zip(seeds.into_iter().zip(targets))
        {
            unit_pts.push(u);
            runs.push(DesignRun {
                round: Some(round),
                point: x,
                seed,
                target: t,
            });
        }
        round += 1;
    }
    let y: Vec<bool> = runs.iter().map(|r| r.target).collect();
    let s = Surrogate::fit(&unit_pts, &y);
    let gb = search::best_box(&s, d, opts.grid, &verifier);
    let inside: Vec<&DesignRun> = runs
        .iter()
        .zip(&unit_pts)
        .filter(|(_, u)| gb.unit.contains(u))
        .map(|(r, _)| r)
        .collect();
    let chosen = ChosenBox {
        lo: to_units(&dims, &gb.unit.lo),
        hi: to_units(&dims, &gb.unit.hi),
        volume: gb.unit.volume(),
        predicted_rate: gb.predicted_rate,
        pass_probability: gb.pass_probability,
        search_runs_inside: (inside.len(), inside.iter().filter(|r| r.target).count()),
        unit: gb.unit,
    };
    // Verification: fresh uniform draws in the box, seeds from their own stream.
    let v_units: Vec<Vec<f64>> = (0..opts.verify as u64)
        .map(|i| to_units(&dims, &chosen.unit.at(&draws.point(Stream::Verify, i, d))))
        .collect();
    let v_seeds: Vec<u32> = (0..opts.verify as u64)
        .map(|i| draws.seed(Stream::VerifySeed, i))
        .collect();
    let v_targets = simulate(oracle, "design verify", &v_units, &v_seeds, progress)?;
    let successes = v_targets.iter().filter(|t| **t).count();
    let lower = clopper_pearson_lower(successes, opts.verify, opts.confidence);
    let passed = lower >= level;
    let verification = Verification {
        runs: opts.verify,
        successes,
        rate: successes as f64 / opts.verify as f64,
        lower_bound: lower,
        confidence: opts.confidence,
        required: level,
        needed: verifier.k_min,
        passed,
    };
    let verification_runs = v_units
        .into_iter()
        .zip(v_seeds.into_iter().zip(v_targets))
        .map(|(point, (seed, target))| DesignRun {
            round: None,
            point,
            seed,
            target,
        })
        .collect();
    let mut notes = vec![
        "The bound is on the average target rate over the box when its parameters are drawn uniformly; it is not a guarantee at every point of the box.".to_string(),
        "The box was chosen on the search runs only; the verification runs were drawn afterwards, uniformly in the box, and used once.".to_string(),
    ];
    notes.extend(oracle.notes());
    if gb.pass_probability < 0.5 {
        notes.push(format!(
            "The surrogate gave no box an even chance of passing the verification (this box: {:.3}); it is the box of largest expected verified volume.",
            gb.pass_probability
        ));
    }
    Ok(Design {
        target: oracle.describe(),
        dimensions: dims,
        options: opts.clone(),
        required_rate: required,
        rounds,
        chosen,
        status: if passed {
            "found"
        } else {
            "none found within budget"
        }
        .to_string(),
        found: passed,
        verification,
        search_runs: runs,
        verification_runs,
        notes,
    })
}

impl Design {
    /// The surrogate refitted on the search runs (their recorded parameters normalised again,
    /// so equal to the fit the box was chosen with up to rounding), for figures.
    pub fn surrogate(&self) -> Surrogate {
        let pts: Vec<Vec<f64>> = self
            .search_runs
            .iter()
            .map(|r| normalise(&self.dimensions, &r.point))
            .collect();
        let y: Vec<bool> = self.search_runs.iter().map(|r| r.target).collect();
        Surrogate::fit(&pts, &y)
    }

    /// `design.json`: the whole design (settings, rounds, box, verification, runs), pretty JSON
    /// with a final newline.
    pub fn to_json(&self) -> Result<String> {
        let mut s = serde_json::to_string_pretty(&serde_json::json!({
            "format": "toposafe design",
            "version": 1,
            "design": self,
        }))
        .map_err(|e| Error::internal(format!("design.json: {e}")))?;
        s.push('\n');
        Ok(s)
    }

    /// The search runs (`verification = false`) or the verification runs as CSV:
    /// `round,seed,<parameter columns>,target` (round empty for verification runs; target 1 =
    /// met).
    ///
    /// ```
    /// use pipeline::design::{Dimension, DesignOptions, Oracle, design};
    /// struct Low(Vec<Dimension>);
    /// impl Oracle for Low {
    ///     fn dimensions(&self) -> &[Dimension] { &self.0 }
    ///     fn target(&self, x: &[f64], _: u32) -> pipeline::Result<bool> { Ok(x[0] < 0.3) }
    ///     fn describe(&self) -> String { "low".into() }
    /// }
    /// let o = Low(vec![Dimension { name: "eta".into(), unit: "s".into(), from: 0.0, to: 1.0 }]);
    /// let d = design(&o, &DesignOptions { budget: 60, round: 30, verify: 50, ..Default::default() }, &pipeline::Silent).unwrap();
    /// let csv = d.runs_csv(false);
    /// assert!(csv.starts_with("round,seed,eta,target\n0,"));
    /// assert_eq!(csv.lines().count(), 61);
    /// ```
    pub fn runs_csv(&self, verification: bool) -> String {
        let mut s = String::from("round,seed");
        for d in &self.dimensions {
            s.push(',');
            s.push_str(&d.name);
        }
        s.push_str(",target\n");
        let runs = if verification {
            &self.verification_runs
        } else {
            &self.search_runs
        };
        for r in runs {
            if let Some(k) = r.round {
                s.push_str(&k.to_string());
            }
            s.push_str(&format!(",{}", r.seed));
            for x in &r.point {
                s.push_str(&format!(",{x}"));
            }
            s.push_str(if r.target { ",1\n" } else { ",0\n" });
        }
        s
    }
}
