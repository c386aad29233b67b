//! The sweep's bookkeeping types: which block of seeds a shard takes ([`ShardSpec`]) and the
//! manifest that describes a run directory ([`Manifest`]).

use crate::error::{Context, Error, Result};
use serde::{Deserialize, Serialize};
use std::fs;
use std::ops::Range;
use std::path::Path;

/// Name of the manifest file inside an output directory.
pub const MANIFEST: &str = "manifest.json";
const FORMAT: &str = "toposafe-runs/1";

/// Shard I of K, 1-based.
///
/// ```
/// use pipeline::sweep::ShardSpec;
///
/// // 10 seeds from 100 in 3 shards: [100 + floor(10 i / 3), 100 + floor(10 (i + 1) / 3)).
/// let blocks: Vec<_> = (1..=3).map(|index| ShardSpec { index, count: 3 }.seeds(100, 10)).collect();
/// assert_eq!(blocks, [100..103, 103..106, 106..110]);
/// assert_eq!(ShardSpec::WHOLE.seeds(100, 10), 100..110);
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct ShardSpec {
    /// I, 1-based.
    pub index: u64,
    /// K.
    pub count: u64,
}

impl ShardSpec {
    /// The whole sweep as one shard.
    pub const WHOLE: ShardSpec = ShardSpec { index: 1, count: 1 };

    /// Parses `I/K` with 1 <= I <= K.
    ///
    /// ```
    /// use pipeline::sweep::ShardSpec;
    /// let shard = ShardSpec::parse("2/3").unwrap();
    /// assert_eq!(shard.seeds(100, 10), 103..106);
    /// assert!(ShardSpec::parse("4/3").is_err());
    /// ```
    pub fn parse(text: &str) -> Result<Self, String> {
        let (i, k) = text
            .split_once('/')
            .ok_or_else(|| format!("--shard '{text}': expected I/K, e.g. 3/16"))?;
        let parse = |s: &str, what: &str| {
            s.trim()
                .parse::<u64>()
                .map_err(|_| format!("--shard '{text}': {what} '{s}' is not a positive integer"))
        };
        let (index, count) = (parse(i, "index")?, parse(k, "count")?);
        if count == 0 || index == 0 || index > count {
            return Err(format!("--shard '{text}': need 1 <= I <= K"));
        }
        Ok(ShardSpec { index, count })
    }

    /// Seeds of this shard within the sweep `[start, start + runs)`.
    ///
    /// ```
    /// use pipeline::sweep::ShardSpec;
    ///
    /// // Shard 4 of 4 of 10 seeds from 0: [floor(30 / 4), 10) = [7, 10).
    /// assert_eq!(ShardSpec { index: 4, count: 4 }.seeds(0, 10), 7..10);
    /// // More shards than runs: some shards are empty.
    /// assert_eq!(ShardSpec { index: 1, count: 4 }.seeds(0, 2), 0..0);
    /// ```
    pub fn seeds(&self, start: u64, runs: u64) -> Range<u64> {
        let bound = |i: u64| start + ((i as u128 * runs as u128) / self.count as u128) as u64;
        bound(self.index - 1)..bound(self.index)
    }
}

/// What a directory of runs holds; compared field by field before resuming or merging.
///
/// ```
/// use pipeline::sweep::{Manifest, ShardSpec};
///
/// let m = Manifest::new("c0ffee".into(), 100, 10, ShardSpec { index: 2, count: 3 });
/// assert_eq!((m.format.as_str(), m.sweep_run_index, m.sweep_runs), ("toposafe-runs/1", 100, 10));
/// assert_eq!((m.seed_start, m.seed_end), (103, 106));
/// // Incomplete until the directory's tables are written.
/// assert!(!m.complete && m.rows.is_none() && m.runs_csv_sha256.is_none());
/// ```
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Manifest {
    /// `toposafe-runs/1`.
    pub format: String,
    /// The version that wrote it.
    pub toposafe_version: String,
    /// SHA-256 of the effective experiment (config after command-line overrides), hex.
    pub config_sha256: String,
    /// First seed and number of runs of the whole sweep.
    pub sweep_run_index: u64,
    /// Runs of the whole sweep.
    pub sweep_runs: u64,
    /// This directory's shard.
    pub shard: ShardSpec,
    /// This directory's seeds, `[seed_start, seed_end)`.
    pub seed_start: u64,
    /// End (exclusive) of this directory's seeds.
    pub seed_end: u64,
    /// Filled in when the directory is complete.
    pub complete: bool,
    /// Rows of `runs.csv`, once complete.
    pub rows: Option<u64>,
    /// SHA-256 of `runs.csv`, once complete.
    pub runs_csv_sha256: Option<String>,
    /// The output options that change what the directory holds (simulator semantics, steps per
    /// run, positions format), readable; a resume with other options is refused, naming them.
    #[serde(default)]
    pub outputs: Option<String>,
    /// Config keys that change the experiment navground would simulate but that toposafe does
    /// not implement, ignored on request (`simulate --allow-unsupported`); absent when none.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub ignored_unsupported: Vec<String>,
}

impl Manifest {
    /// The manifest of a new (incomplete) run.
    ///
    /// ```
    /// use pipeline::sweep::{Manifest, ShardSpec};
    ///
    /// // Shard 3 of 3 of 10 runs from 100: seeds [100 + floor(20 / 3), 110) = [106, 110).
    /// let m = Manifest::new("c0ffee".into(), 100, 10, ShardSpec { index: 3, count: 3 });
    /// assert_eq!(m.seeds(), 106..110);
    /// assert_eq!(m.toposafe_version, env!("CARGO_PKG_VERSION"));
    /// ```
    pub fn new(config_sha256: String, run_index: u64, runs: u64, shard: ShardSpec) -> Self {
        let seeds = shard.seeds(run_index, runs);
        Manifest {
            format: FORMAT.into(),
            toposafe_version: env!("CARGO_PKG_VERSION").into(),
            config_sha256,
            sweep_run_index: run_index,
            sweep_runs: runs,
            shard,
            seed_start: seeds.start,
            seed_end: seeds.end,
            complete: false,
            rows: None,
            runs_csv_sha256: None,
            outputs: None,
            ignored_unsupported: Vec::new(),
        }
    }

    /// The same manifest recording `outputs` (see [`Manifest::outputs`]).
    ///
    /// ```
    /// use pipeline::sweep::{Manifest, ShardSpec};
    ///
    /// let base = Manifest::new("c0ffee".into(), 0, 10, ShardSpec::WHOLE);
    /// let a = base.clone().with_outputs("steps 2000".into());
    /// let b = base.with_outputs("steps 100".into());
    /// assert_eq!(a.outputs.as_deref(), Some("steps 2000"));
    /// assert_eq!(a.difference(&b).unwrap(), "output options: steps 2000 (directory) vs steps 100 (this run)");
    /// ```
    pub fn with_outputs(mut self, outputs: String) -> Self {
        self.outputs = Some(outputs);
        self
    }

    /// The same manifest recording the config keys ignored on request.
    pub fn with_ignored_unsupported(mut self, keys: Vec<String>) -> Self {
        self.ignored_unsupported = keys;
        self
    }

    /// This directory's seeds.
    ///
    /// ```
    /// use pipeline::sweep::{Manifest, ShardSpec};
    ///
    /// let m = Manifest::new("c0ffee".into(), 5, 4, ShardSpec::WHOLE);
    /// assert_eq!(m.seeds().collect::<Vec<_>>(), [5, 6, 7, 8]);
    /// ```
    pub fn seeds(&self) -> Range<u64> {
        self.seed_start..self.seed_end
    }

    /// Reads `dir/manifest.json`; `Ok(None)` when there is none.
    ///
    /// ```
    /// use pipeline::sweep::{Manifest, ShardSpec};
    /// let dir = tempfile::tempdir().unwrap();
    /// assert!(Manifest::load(dir.path()).unwrap().is_none());
    /// let m = Manifest::new("c0ffee".into(), 0, 10, ShardSpec::WHOLE);
    /// m.save(dir.path()).unwrap();
    /// assert_eq!(Manifest::load(dir.path()).unwrap(), Some(m));
    /// ```
    pub fn load(dir: &Path) -> Result<Option<Self>> {
        let path = dir.join(MANIFEST);
        if !path.exists() {
            return Ok(None);
        }
        let text =
            fs::read_to_string(&path).with_context(|| format!("reading {}", path.display()))?;
        let manifest: Manifest = serde_json::from_str(&text).map_err(|e| {
            Error::BadInput(format!("{}: not a toposafe manifest: {e}", path.display()))
        })?;
        if manifest.format != FORMAT {
            return Err(Error::BadInput(format!(
                "{}: format '{}', expected '{FORMAT}'",
                path.display(),
                manifest.format
            )));
        }
        Ok(Some(manifest))
    }

    /// Writes `dir/manifest.json` atomically.
    ///
    /// ```
    /// use pipeline::sweep::{MANIFEST, Manifest, ShardSpec};
    ///
    /// let dir = tempfile::tempdir().unwrap();
    /// let m = Manifest::new("c0ffee".into(), 0, 10, ShardSpec::WHOLE);
    /// m.save(dir.path()).unwrap();
    /// let json: serde_json::Value =
    ///     serde_json::from_str(&std::fs::read_to_string(dir.path().join(MANIFEST)).unwrap()).unwrap();
    /// assert_eq!((json["format"].as_str(), json["seed_end"].as_u64()), (Some("toposafe-runs/1"), Some(10)));
    /// assert_eq!(Manifest::load(dir.path()).unwrap(), Some(m));
    /// ```
    pub fn save(&self, dir: &Path) -> Result<()> {
        let text = serde_json::to_string_pretty(self)?;
        crate::output::write_atomic(&dir.join(MANIFEST), text.as_bytes())
    }

    /// The first difference that forbids resuming `self` from `other`, as `field: a vs b`.
    ///
    /// ```
    /// use pipeline::sweep::{Manifest, ShardSpec};
    ///
    /// let first = Manifest::new("c0ffee".into(), 0, 10, ShardSpec { index: 1, count: 2 });
    /// assert_eq!(first.difference(&first.clone()), None);
    /// let second = Manifest::new("c0ffee".into(), 0, 10, ShardSpec { index: 2, count: 2 });
    /// assert_eq!(first.difference(&second).unwrap(), "shard: 1/2 (directory) vs 2/2 (this run)");
    /// // Fields are compared in order: the config comes before the shard.
    /// let other = Manifest::new("decaf".into(), 0, 10, ShardSpec { index: 2, count: 2 });
    /// assert_eq!(first.difference(&other).unwrap(), "config_sha256: c0ffee (directory) vs decaf (this run)");
    /// ```
    pub fn difference(&self, other: &Manifest) -> Option<String> {
        let pairs = [
            (
                "output options",
                self.outputs.clone().unwrap_or_default(),
                other.outputs.clone().unwrap_or_default(),
            ),
            (
                "config_sha256",
                self.config_sha256.clone(),
                other.config_sha256.clone(),
            ),
            (
                "sweep run_index",
                self.sweep_run_index.to_string(),
                other.sweep_run_index.to_string(),
            ),
            (
                "sweep runs",
                self.sweep_runs.to_string(),
                other.sweep_runs.to_string(),
            ),
            (
                "shard",
                format!("{}/{}", self.shard.index, self.shard.count),
                format!("{}/{}", other.shard.index, other.shard.count),
            ),
        ];
        pairs
            .into_iter()
            .find(|(_, a, b)| a != b)
            .map(|(field, a, b)| format!("{field}: {a} (directory) vs {b} (this run)"))
    }
}
