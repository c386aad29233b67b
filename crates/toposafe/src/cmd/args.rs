//! Argument groups shared by the commands (`#[command(flatten)]`): the data selection of the
//! analyses and the compat flag, with their conversions to the pipeline's vocabulary.

use std::path::PathBuf;

/// The data an analysis runs on: a runs table, its split, the label and the features.
#[derive(clap::Args, Debug, Clone)]
pub struct DataArgs {
    /// Runs table: toposafe's runs.csv or the paper's dataset.csv.
    #[arg(long, value_name = "FILE")]
    pub dataset: PathBuf,
    /// Folder with the paper's split files train.csv, test.csv, calib.csv (and optionally
    /// split_run_indices.csv).
    #[arg(long, value_name = "DIR", conflicts_with_all = ["seed", "stratify"])]
    pub split_dir: Option<PathBuf>,
    /// Seed of the random 40/10/50 train/test/calibration split (default 0).
    #[arg(long, value_name = "S")]
    pub seed: Option<u64>,
    /// Split each class separately in the 40/10/50 proportions.
    #[arg(long)]
    pub stratify: bool,
    /// Outcome to predict; +1 = safe (no collision), efficient (no deadlock), compliant (neither).
    #[arg(long, value_enum)]
    pub label: LabelArg,
    /// Model inputs.
    #[arg(long, value_enum, default_value = "topological")]
    pub features: FeaturesArg,
}

impl DataArgs {
    /// The pipeline's data selection.
    pub fn selection(&self) -> pipeline::data::DataSelection {
        pipeline::data::DataSelection {
            dataset: self.dataset.clone(),
            split_dir: self.split_dir.clone(),
            seed: self.seed,
            stratify: self.stratify,
            label: self.label.into(),
            features: self.features.into(),
        }
    }
}

/// `--compat paper`: reproduce the paper's numbers (its label mapping, PS index, CP quantile,
/// SkopeRules build, Anchors settings); the whole list is docs/compat-paper.md.
#[derive(clap::Args, Debug, Clone, Copy)]
pub struct CompatFlag {
    /// Reproduce the paper's notebooks, bugs included (see docs/compat-paper.md).
    #[arg(long, value_enum)]
    pub compat: Option<CompatArg>,
}

impl CompatFlag {
    /// The compat profile.
    pub fn profile(self) -> vocab::Compat {
        match self.compat {
            Some(CompatArg::Paper) => vocab::Compat::Paper,
            None => vocab::Compat::Correct,
        }
    }
}

/// The values of `--compat`.
#[derive(Clone, Copy, PartialEq, Eq, Debug, clap::ValueEnum)]
pub enum CompatArg {
    /// The paper's notebooks.
    Paper,
}

/// The values of `--label`.
#[derive(Clone, Copy, Debug, clap::ValueEnum)]
pub enum LabelArg {
    /// +1 = no collision.
    Safe,
    /// +1 = no deadlock.
    Efficient,
    /// +1 = neither.
    Compliant,
}

/// The values of `--features`.
#[derive(Clone, Copy, Debug, clap::ValueEnum)]
pub enum FeaturesArg {
    /// mean, median, std, IQR of the per-step entropy.
    Topological,
    /// The 4 statistics plus range, percentiles, kurtosis, skewness, lag-1 autocorrelation.
    TopologicalExtended,
    /// σ, η, τ.
    Behavior,
}

impl From<LabelArg> for vocab::Outcome {
    fn from(arg: LabelArg) -> vocab::Outcome {
        match arg {
            LabelArg::Safe => vocab::Outcome::Safe,
            LabelArg::Efficient => vocab::Outcome::Efficient,
            LabelArg::Compliant => vocab::Outcome::Compliant,
        }
    }
}

impl From<FeaturesArg> for vocab::FeatureSet {
    fn from(arg: FeaturesArg) -> vocab::FeatureSet {
        match arg {
            FeaturesArg::Topological => vocab::FeatureSet::Topological,
            FeaturesArg::TopologicalExtended => vocab::FeatureSet::TopologicalExtended,
            FeaturesArg::Behavior => vocab::FeatureSet::Behavior,
        }
    }
}

/// What to do with the infinite H0 bar (`--infinite-bar`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum InfiniteBarArg {
    /// Cap it at the cloud's diameter (the paper's choice).
    Cap,
    /// Leave it out.
    Drop,
}

impl From<InfiniteBarArg> for pipeline::InfiniteBar {
    fn from(a: InfiniteBarArg) -> Self {
        match a {
            InfiniteBarArg::Cap => pipeline::InfiniteBar::Cap,
            InfiniteBarArg::Drop => pipeline::InfiniteBar::Drop,
        }
    }
}

/// The worker pool of `--threads N` (0 = one per CPU), within the limit of `pipeline::limits`.
pub fn thread_pool(threads: usize) -> anyhow::Result<rayon::ThreadPool> {
    pipeline::limits::check_threads(threads)?;
    Ok(rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()?)
}
