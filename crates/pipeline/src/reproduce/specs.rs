//! The paper's experiments: which target, which inputs, where each one's data come from.

use crate::results::{Features, Target};
use safety::{FeatureSet, Outcome};

/// ε of every region (the paper's).
pub const EPSILON: f64 = 0.1;
/// Confidence of the (correct) binomial PS index outside `--compat paper`.
pub const DELTA: f64 = 1e-6;

/// The paper's PS compliant rule (§5.3), `2.68 <= meanEntropy <= 2.75 AND 2.68 <= medianEntropy
/// <= 2.75`, as (lower, upper) bounds of (meanEntropy, medianEntropy), both inclusive.
///
/// ```
/// assert_eq!(pipeline::reproduce::specs::PAPER_COMPLIANT_BOX, ([2.68, 2.68], [2.75, 2.75]));
/// ```
pub const PAPER_COMPLIANT_BOX: ([f64; 2], [f64; 2]) = ([2.68, 2.68], [2.75, 2.75]);

/// One analysed experiment: which target, which inputs, and where its data come from.
///
/// ```
/// use pipeline::reproduce::specs::{SPECS, SimSet};
/// use pipeline::results::{Features, Target};
/// let behaviour = SPECS.iter().find(|s| s.features == Features::Behaviour).unwrap();
/// assert_eq!(behaviour.target, Target::Safe);
/// assert_eq!(behaviour.sim, SimSet::Baseline);
/// // Only the compliant experiment has no exported SVM.
/// assert_eq!(SPECS.iter().filter(|s| s.svm.is_none()).count(), 1);
/// ```
#[derive(Clone, Copy)]
pub struct Spec {
    /// What +1 means.
    pub target: Target,
    /// The inputs.
    pub features: Features,
    /// Published folder holding its dataset and split.
    pub folder: &'static str,
    /// Prefix of the paper's exported SVM in svm_models/, if it has one.
    pub svm: Option<&'static str>,
    /// Which simulated dataset it uses.
    pub sim: SimSet,
}

/// Which simulated runs table an experiment uses.
///
/// ```
/// use pipeline::reproduce::specs::SimSet;
/// assert_eq!(serde_json::to_string(&SimSet::Deadlock).unwrap(), "\"deadlock\"");
/// ```
#[derive(Clone, Copy, PartialEq, Eq, Debug, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum SimSet {
    /// σ_max 0.1.
    Collision,
    /// σ_max 0.5.
    Deadlock,
    /// The behaviour baseline's own data (3000 steps under --compat paper).
    Baseline,
}

/// The paper's four experiments: safe on topology, safe on behaviour parameters, efficient and
/// compliant on topology.
pub const SPECS: [Spec; 4] = [
    Spec {
        target: Target::Safe,
        features: Features::Topological,
        folder: "ExpTopologicalCollision",
        svm: Some("ExpTopologicalCollision"),
        sim: SimSet::Collision,
    },
    Spec {
        target: Target::Safe,
        features: Features::Behaviour,
        folder: "ExpBehaviorCollision",
        svm: Some("ExpBehaviorCollision"),
        sim: SimSet::Baseline,
    },
    Spec {
        target: Target::Efficient,
        features: Features::Topological,
        folder: "ExpTopologicalDeadlock",
        svm: Some("ExpTopologicalDeadlock"),
        sim: SimSet::Deadlock,
    },
    Spec {
        target: Target::Compliant,
        features: Features::Topological,
        folder: "ExpTopologicalDeadlock",
        svm: None,
        sim: SimSet::Deadlock,
    },
];

impl Spec {
    /// The outcome predicted (+1 = good).
    ///
    /// ```
    /// use pipeline::reproduce::specs::SPECS;
    /// assert_eq!(SPECS[2].label(), vocab::Outcome::Efficient);
    /// ```
    pub fn label(&self) -> Outcome {
        self.target
    }
    /// The model inputs.
    ///
    /// ```
    /// use pipeline::reproduce::specs::SPECS;
    /// assert_eq!(SPECS[0].set(), safety::FeatureSet::Topological);
    /// assert_eq!(SPECS[1].set(), safety::FeatureSet::Behavior);
    /// ```
    pub fn set(&self) -> FeatureSet {
        match self.features {
            Features::Topological => FeatureSet::Topological,
            Features::Behaviour => FeatureSet::Behavior,
        }
    }
}
