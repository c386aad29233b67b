//! The compat profile: one value, built once from `--compat`, from which every stage reads its
//! deviations from the correct method. The default is correct; [`Compat::Paper`] reproduces the
//! numbers of the paper's notebooks, bugs included. The whole list, with its reasons, is
//! `docs/compat-paper.md`; the pipeline maps the profile to each stage's settings in one function
//! per stage (`pipeline::regions::region_config`, `pipeline::skope::oob_mode`, the Anchors
//! settings in `pipeline::anchors` and `pipeline::reproduce::anchors`).

use crate::outcome::{LabelMapping, Outcome};

/// Which method a run follows.
///
/// ```
/// use vocab::{Compat, LabelMapping, Outcome};
/// assert_eq!(Compat::Paper.svm_labels(Outcome::Safe), LabelMapping::Paper);
/// assert_eq!(Compat::Paper.svm_labels(Outcome::Compliant), LabelMapping::Correct);
/// assert_eq!(Compat::Correct.rule_decimals(), 5);
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Hash)]
pub enum Compat {
    /// The correct method (the default).
    #[default]
    Correct,
    /// The paper's notebooks, bugs included (`--compat paper`).
    Paper,
}

impl Compat {
    /// True under `--compat paper`.
    ///
    /// ```
    /// use vocab::Compat;
    /// assert!(Compat::Paper.is_paper());
    /// assert!(!Compat::default().is_paper()); // the default is the correct method
    /// ```
    pub fn is_paper(self) -> bool {
        self == Compat::Paper
    }

    /// The name written to results and provenance: `none` or `paper`.
    ///
    /// ```
    /// use vocab::Compat;
    /// assert_eq!(Compat::Correct.name(), "none");
    /// assert_eq!(Compat::Paper.name(), "paper");
    /// ```
    pub fn name(self) -> &'static str {
        match self {
            Compat::Correct => "none",
            Compat::Paper => "paper",
        }
    }

    /// Label mapping of the SVM / PS / CP stage: the paper's count-1 bug for safe and efficient
    /// (its compliant notebook mapped correctly).
    ///
    /// ```
    /// use vocab::{Compat, LabelMapping, Outcome};
    /// assert_eq!(Compat::Paper.svm_labels(Outcome::Efficient), LabelMapping::Paper);
    /// assert_eq!(Compat::Paper.svm_labels(Outcome::Compliant), LabelMapping::Correct);
    /// assert_eq!(Compat::Correct.svm_labels(Outcome::Safe), LabelMapping::Correct);
    /// // Under the paper a run with exactly 1 collision record is labelled +1 (safe).
    /// assert_eq!(Compat::Paper.svm_labels(Outcome::Safe).label_from_count(1.0), 1);
    /// ```
    pub fn svm_labels(self, outcome: Outcome) -> LabelMapping {
        if self.is_paper() && outcome != Outcome::Compliant {
            LabelMapping::Paper
        } else {
            LabelMapping::Correct
        }
    }

    /// Label mapping of SkopeRules: correct in both modes (the paper's SkopeRules notebooks were).
    ///
    /// ```
    /// use vocab::{Compat, LabelMapping};
    /// assert_eq!(Compat::Paper.skope_labels(), LabelMapping::Correct);
    /// assert_eq!(Compat::Correct.skope_labels(), LabelMapping::Correct);
    /// ```
    pub fn skope_labels(self) -> LabelMapping {
        LabelMapping::Correct
    }

    /// Decimals of rule thresholds in reports: anchor-exp's 2 under the paper, else 5.
    ///
    /// ```
    /// use vocab::Compat;
    /// assert_eq!(Compat::Paper.rule_decimals(), 2);
    /// assert_eq!(Compat::Correct.rule_decimals(), 5);
    /// ```
    pub fn rule_decimals(self) -> u32 {
        if self.is_paper() { 2 } else { 5 }
    }

    /// Steps of the behaviour-parameter baseline's runs: 3000 under the paper (its data were made
    /// so), else the same 2000 as the topological experiment (a fair comparison).
    ///
    /// ```
    /// use vocab::Compat;
    /// assert_eq!(Compat::Paper.baseline_steps(), 3000);
    /// assert_eq!(Compat::Correct.baseline_steps(), 2000);
    /// ```
    pub fn baseline_steps(self) -> u32 {
        if self.is_paper() { 3000 } else { 2000 }
    }
}

/// The paper's SVM-notebook label of an event count: "count > 1 -> -1", then "count == 0 -> +1",
/// so a count of 1 is never relabelled and stays +1 (safe). Correct would be count > 0 -> -1.
///
/// ```
/// assert_eq!(vocab::compat::paper_label_from_count(1.0), 1);
/// assert_eq!(vocab::compat::paper_label_from_count(2.0), -1);
/// ```
pub fn paper_label_from_count(count: f64) -> i8 {
    if count > 1.0 { -1 } else { 1 }
}
