//! Binary outcomes of a run. Convention everywhere: +1 = the good outcome, -1 = the bad one.

/// Which outcome is being predicted. +1 is the good outcome of each.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Label {
    /// +1 = no collision in the run.
    Safe,
    /// +1 = no deadlocked agent at the end of the run.
    Efficient,
    /// +1 = neither a collision nor a deadlock.
    Compliant,
}

impl Label {
    /// The CLI name (`safe`, `efficient`, `compliant`).
    pub fn name(self) -> &'static str {
        match self {
            Label::Safe => "safe",
            Label::Efficient => "efficient",
            Label::Compliant => "compliant",
        }
    }

    /// What the -1 class means, for messages ("collision", ...).
    pub fn bad_outcome(self) -> &'static str {
        match self {
            Label::Safe => "collision",
            Label::Efficient => "deadlock",
            Label::Compliant => "collision or deadlock",
        }
    }
}

/// How event counts become labels.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum LabelMapping {
    /// Correct: count > 0 -> -1, count == 0 -> +1.
    #[default]
    Correct,
    /// The paper's SVM notebooks (spec §4.3, §13 item 1): only count > 1 -> -1, so a count of exactly
    /// 1 stays +1. See [`crate::compat::paper_label_from_count`].
    Paper,
}

impl LabelMapping {
    /// The ±1 label of one event count (number of collision records or deadlocked agents).
    pub fn label_from_count(self, count: f64) -> i8 {
        match self {
            LabelMapping::Correct => {
                if count > 0.0 {
                    -1
                } else {
                    1
                }
            }
            LabelMapping::Paper => crate::compat::paper_label_from_count(count),
        }
    }
}
