//! Beam search over anchors with KL-LUCB (anchor-exp 0.0.2.0's `AnchorBaseBeam.anchor_beam`,
//! including its sample sharing between a candidate and its extensions).

use super::bounds::{beta, lower_bound, upper_bound};
use super::cache::LabelCache;
use super::classifier::Classifier;
use super::config::AnchorConfig;
use super::error::AnchorError;
use super::predicates::{Mask, Predicate, anchor_ranges, row_mask};
use super::rng::below;
use super::sampler::{Batch, LabelBuffers, TrainPool, label_batch};
use super::validate::{Checker, Validation};
use crate::algebra::Op;
use rand::Rng;
use std::collections::HashMap;

/// Statistics of one candidate anchor: the samples attributed to it, how many of them the
/// classifier gives the explained label, its coverage, and its predicates in insertion order.
#[derive(Debug, Clone, Default)]
struct Arm {
    idx: Vec<u32>,
    positives: u64,
    coverage: f64,
    order: Vec<u8>,
}

impl Arm {
    fn mean(&self) -> f64 {
        self.positives as f64 / self.idx.len() as f64
    }
}

/// The raw result of a search: the anchor's predicates in insertion order with the precision and
/// coverage of each prefix, or an empty anchor.
#[derive(Debug, Clone)]
pub struct SearchResult {
    pub order: Vec<u8>,
    pub prefix_precision: Vec<f64>,
    pub prefix_coverage: Vec<f64>,
    /// Precision of the full anchor (of the empty anchor when `order` is empty).
    pub precision: f64,
    pub coverage: f64,
    /// Whether the anchor met the threshold (false: anchor-exp's fallback, the best candidate);
    /// with a validity check, whether it passed that check.
    pub valid: bool,
    /// The validity check of the returned anchor (None without a check).
    pub validation: Option<Validation>,
    /// Perturbation samples labelled (model rows including cached ones).
    pub n_samples: usize,
}

pub struct Search<'a, C: Classifier, R: Rng> {
    pub pool: &'a TrainPool,
    pub preds: &'a [Predicate],
    pub x: &'a [f64],
    pub x_bins: &'a [u8],
    pub target: i8,
    pub model: &'a C,
    pub cache: &'a LabelCache,
    pub cfg: &'a AnchorConfig,
    pub rng: R,
    /// The generator of the validity checks (its own stream: the search's draws do not depend on
    /// whether anchors are checked).
    vrng: R,
    checker: Option<Checker<'a, C>>,
    validations: HashMap<Mask, Validation>,
    masks: Vec<Mask>,
    labels: Vec<bool>,
    arms: HashMap<Mask, Arm>,
    coverage_masks: Vec<Mask>,
    batch: Batch,
    buf: LabelBuffers,
}

impl<'a, C: Classifier, R: Rng> Search<'a, C, R> {
    #[allow(clippy::too_many_arguments)]
    pub fn new(
        pool: &'a TrainPool,
        preds: &'a [Predicate],
        x: &'a [f64],
        x_bins: &'a [u8],
        target: i8,
        model: &'a C,
        cache: &'a LabelCache,
        cfg: &'a AnchorConfig,
        rng: R,
        vrng: R,
    ) -> Self {
        let checker = cfg.strict().then(|| Checker {
            pool,
            x,
            x_bins,
            target,
            model,
            cache,
            samples: cfg.validation_samples,
            confidence: cfg.validation_confidence,
            checks: 0,
            batch: Batch::default(),
            buf: LabelBuffers::default(),
        });
        Search {
            pool,
            preds,
            x,
            x_bins,
            target,
            model,
            cache,
            cfg,
            rng,
            vrng,
            checker,
            validations: HashMap::new(),
            masks: Vec::new(),
            labels: Vec::new(),
            arms: HashMap::new(),
            coverage_masks: Vec::new(),
            batch: Batch::default(),
            buf: LabelBuffers::default(),
        }
    }

    /// Draws `n` samples from D(·|anchor), labels them, appends them to the store and returns
    /// (first new index, positives among them).
    fn draw(&mut self, anchor: Mask, n: usize) -> Result<(u32, u64), AnchorError> {
        let ranges = anchor_ranges(self.preds, anchor);
        self.pool.sample(
            &mut self.rng,
            n,
            &ranges,
            self.x,
            self.x_bins,
            &mut self.batch,
        );
        let f = self.pool.n_features;
        let labels = label_batch(&self.batch, f, self.model, self.cache, &mut self.buf)?;
        let first = self.masks.len() as u32;
        let mut positives = 0;
        for (i, &l) in labels.iter().enumerate() {
            let bins = &self.batch.bins[i * f..(i + 1) * f];
            self.masks.push(row_mask(self.preds, bins));
            let hit = l == self.target;
            positives += hit as u64;
            self.labels.push(hit);
        }
        Ok((first, positives))
    }

    /// The validity check of `t` on fresh samples (None without a check; cached per anchor).
    fn validate(&mut self, t: Mask) -> Result<Option<Validation>, AnchorError> {
        let Some(checker) = self.checker.as_mut() else {
            return Ok(None);
        };
        if let Some(v) = self.validations.get(&t) {
            return Ok(Some(*v));
        }
        let v = checker.check(&anchor_ranges(self.preds, t), &mut self.vrng)?;
        self.validations.insert(t, v);
        Ok(Some(v))
    }

    /// Whether `t` passes the validity check (always true without one).
    fn passes(&mut self, t: Mask) -> Result<bool, AnchorError> {
        let tau = self.cfg.threshold;
        Ok(self.validate(t)?.is_none_or(|v| v.passes(tau)))
    }

    /// Draws `n` samples for candidate `t` and attributes them to it.
    fn pull(&mut self, t: Mask, n: usize) -> Result<(), AnchorError> {
        let (first, positives) = self.draw(t, n)?;
        let arm = self.arms.get_mut(&t).expect("pulled arms exist");
        arm.idx.extend(first..first + n as u32);
        arm.positives += positives;
        Ok(())
    }

    fn coverage_of(&self, t: Mask) -> f64 {
        let hits = self.coverage_masks.iter().filter(|&&m| m & t == t).count();
        hits as f64 / self.coverage_masks.len() as f64
    }

    /// Candidates of the next size: every beam member plus one predicate it lacks (first parent in
    /// predicate-major order wins), inheriting the parent's samples that satisfy the new predicate.
    fn candidates(&mut self, beam: &[Mask]) -> Vec<Mask> {
        let m = self.preds.len();
        let mut out = Vec::new();
        if beam.is_empty() {
            for i in 0..m {
                let t: Mask = 1 << i;
                let idx: Vec<u32> = (0..self.masks.len() as u32)
                    .filter(|&s| self.masks[s as usize] & t != 0)
                    .collect();
                let positives = idx.iter().filter(|&&s| self.labels[s as usize]).count() as u64;
                let coverage = self.coverage_of(t);
                self.arms.insert(
                    t,
                    Arm {
                        idx,
                        positives,
                        coverage,
                        order: vec![i as u8],
                    },
                );
                out.push(t);
            }
            return out;
        }
        for f in 0..m {
            let bit: Mask = 1 << f;
            for &t in beam {
                let new_t = t | bit;
                if new_t == t || out.contains(&new_t) {
                    continue;
                }
                if self.cfg.prune_redundant && self.implied(t, f) {
                    continue;
                }
                let parent = &self.arms[&t];
                let idx: Vec<u32> = parent
                    .idx
                    .iter()
                    .copied()
                    .filter(|&s| self.masks[s as usize] & bit != 0)
                    .collect();
                let positives = idx.iter().filter(|&&s| self.labels[s as usize]).count() as u64;
                let mut order = parent.order.clone();
                order.push(f as u8);
                let coverage = self.coverage_of(new_t);
                self.arms.insert(
                    new_t,
                    Arm {
                        idx,
                        positives,
                        coverage,
                        order,
                    },
                );
                out.push(new_t);
            }
        }
        out
    }

    /// Whether anchor `t` already implies predicate `f` (a bound on the same feature and side at
    /// least as tight), so that adding it gives the same box.
    fn implied(&self, t: Mask, f: usize) -> bool {
        let p = self.preds[f];
        self.preds.iter().enumerate().any(|(i, q)| {
            t & (1 << i) != 0
                && q.feature == p.feature
                && q.op == p.op
                && match p.op {
                    Op::Gt => q.cut >= p.cut,
                    Op::Le => q.cut <= p.cut,
                }
        })
    }

    /// KL-LUCB: the `top` candidates of highest precision (ascending order of mean among them; all
    /// candidates in their order when `top` is all of them).
    fn lucb(&mut self, cands: &[Mask], top: usize) -> Result<Vec<usize>, AnchorError> {
        let k = cands.len();
        for &t in cands {
            if self.arms[&t].idx.is_empty() {
                self.pull(t, 1)?;
            }
        }
        if k == top {
            return Ok((0..k).collect());
        }
        let eps = self.cfg.epsilon;
        let delta = self.cfg.delta;
        let mut ub = vec![0.0; k];
        let mut lb = vec![0.0; k];
        let mut t = 1usize;
        loop {
            let means: Vec<f64> = cands.iter().map(|c| self.arms[c].mean()).collect();
            let order = argsort(&means);
            let (not_j, j) = order.split_at(k - top);
            let level = beta(k, t, delta);
            for &a in not_j {
                ub[a] = upper_bound(means[a], level / self.arms[&cands[a]].idx.len() as f64);
            }
            for &a in j {
                lb[a] = lower_bound(means[a], level / self.arms[&cands[a]].idx.len() as f64);
            }
            let ut = first_extreme(not_j, &ub, |a, b| a > b);
            let lt = first_extreme(j, &lb, |a, b| a < b);
            if ub[ut] - lb[lt] <= eps {
                return Ok(j.to_vec());
            }
            let b = self.cfg.batch_size;
            self.pull(cands[ut], b)?;
            self.pull(cands[lt], b)?;
            t += 1;
        }
    }

    /// Runs the whole search.
    pub fn run(mut self) -> Result<SearchResult, AnchorError> {
        let cfg = self.cfg;
        let tau = cfg.threshold;
        let f = self.pool.n_features;
        for _ in 0..cfg.coverage_samples {
            let r = below(&mut self.rng, self.pool.n_rows);
            let m = row_mask(self.preds, &self.pool.bins[r * f..(r + 1) * f]);
            self.coverage_masks.push(m);
        }
        let n0 = cfg.min_samples_start.max(1);
        let (_, mut pos) = self.draw(0, n0)?;
        let level0 = (1.0 / cfg.delta).ln();
        let mut mean = pos as f64 / self.masks.len() as f64;
        let mut lb = lower_bound(mean, level0 / self.masks.len() as f64);
        while mean > tau && lb < tau - cfg.epsilon {
            let (_, p) = self.draw(0, cfg.batch_size)?;
            pos += p;
            mean = pos as f64 / self.masks.len() as f64;
            lb = lower_bound(mean, level0 / self.masks.len() as f64);
        }
        if lb > tau && self.passes(0)? {
            return Ok(SearchResult {
                order: Vec::new(),
                prefix_precision: Vec::new(),
                prefix_coverage: Vec::new(),
                precision: mean,
                coverage: 1.0,
                valid: true,
                validation: self.validations.get(&0).copied(),
                n_samples: self.masks.len(),
            });
        }
        let m = self.preds.len();
        let max_size = cfg.max_anchor_size.unwrap_or(m).min(m);
        let b = cfg.beam_size;
        let level = (1.0 / (cfg.delta / (1.0 + (b as f64 - 1.0) * m as f64))).ln();
        let mut best_cov = -1.0;
        let mut best: Option<Mask> = None;
        let mut beams: Vec<Vec<Mask>> = vec![Vec::new()];
        let mut size = 1;
        while size <= max_size {
            let all = self.candidates(&beams[size - 1]);
            let cands: Vec<Mask> = all
                .into_iter()
                .filter(|t| self.arms[t].coverage > best_cov)
                .collect();
            if cands.is_empty() {
                break;
            }
            let chosen = self.lucb(&cands, b.min(cands.len()))?;
            let level_beam: Vec<Mask> = chosen.iter().map(|&i| cands[i]).collect();
            let mut stop = false;
            for &t in &level_beam {
                let bounds = |arm: &Arm| {
                    let n = arm.idx.len() as f64;
                    let mean = arm.mean();
                    (
                        mean,
                        lower_bound(mean, level / n),
                        upper_bound(mean, level / n),
                    )
                };
                let (mut mean, mut lb, mut ub) = bounds(&self.arms[&t]);
                while (mean >= tau && lb < tau - cfg.epsilon_stop)
                    || (mean < tau && ub >= tau + cfg.epsilon_stop)
                {
                    self.pull(t, cfg.batch_size)?;
                    (mean, lb, ub) = bounds(&self.arms[&t]);
                }
                let coverage = self.arms[&t].coverage;
                if mean >= tau
                    && lb > tau - cfg.epsilon_stop
                    && coverage > best_cov
                    && self.passes(t)?
                {
                    best_cov = coverage;
                    best = Some(t);
                    if best_cov == 1.0 || cfg.stop_on_first {
                        stop = true;
                    }
                }
            }
            beams.push(level_beam);
            if stop {
                break;
            }
            size += 1;
        }
        let (best, valid) = match best {
            Some(t) => (t, true),
            None => {
                let all: Vec<Mask> = beams.iter().flatten().copied().collect();
                let chosen = self.lucb(&all, 1)?;
                (all[chosen[0]], false)
            }
        };
        let order = self.arms[&best].order.clone();
        let mut prefix_precision = Vec::with_capacity(order.len());
        let mut prefix_coverage = Vec::with_capacity(order.len());
        let mut cur: Mask = 0;
        for &p in &order {
            cur |= 1 << p;
            if let Some(arm) = self.arms.get(&cur) {
                prefix_precision.push(arm.mean());
                prefix_coverage.push(arm.coverage);
            }
        }
        // A fallback is checked too: it is valid when it passes (its fresh-sample precision is
        // reported either way).
        let validation = self.validate(best)?;
        let valid = match validation {
            Some(v) => v.passes(tau),
            None => valid,
        };
        let arm = &self.arms[&best];
        Ok(SearchResult {
            precision: arm.mean(),
            coverage: arm.coverage,
            order,
            prefix_precision,
            prefix_coverage,
            valid,
            validation,
            n_samples: self.masks.len(),
        })
    }
}

/// Stable ascending argsort (numpy's argsort is stable for fewer than 17 items, the usual case).
fn argsort(v: &[f64]) -> Vec<usize> {
    let mut idx: Vec<usize> = (0..v.len()).collect();
    idx.sort_by(|&a, &b| v[a].total_cmp(&v[b]));
    idx
}

/// The first element of `among` whose value is extreme under `better` (numpy argmax/argmin).
fn first_extreme(among: &[usize], v: &[f64], better: impl Fn(f64, f64) -> bool) -> usize {
    let mut best = among[0];
    for &a in &among[1..] {
        if better(v[a], v[best]) {
            best = a;
        }
    }
    best
}
