//! Binary outcomes of a run. Convention everywhere: +1 = the good outcome (the positive class:
//! a point predicted positive is inside the safety region), -1 = the bad one.

/// Which outcome is being predicted. +1 is the good outcome of each.
///
/// ```
/// use vocab::Outcome;
/// assert_eq!(Outcome::from_name("efficient"), Some(Outcome::Efficient));
/// assert_eq!(Outcome::Safe.bad_outcome(), "collision");
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Outcome {
    /// +1 = no collision in the run.
    Safe,
    /// +1 = no deadlocked agent at the end of the run.
    Efficient,
    /// +1 = neither a collision nor a deadlock.
    Compliant,
}

impl Outcome {
    /// The three outcomes, in the paper's order.
    pub const ALL: [Outcome; 3] = [Outcome::Safe, Outcome::Efficient, Outcome::Compliant];

    /// The CLI name (`safe`, `efficient`, `compliant`).
    ///
    /// ```
    /// use vocab::Outcome;
    /// for o in Outcome::ALL {
    ///     assert_eq!(Outcome::from_name(o.name()), Some(o));
    /// }
    /// assert_eq!(Outcome::Compliant.name(), "compliant");
    /// ```
    pub fn name(self) -> &'static str {
        match self {
            Outcome::Safe => "safe",
            Outcome::Efficient => "efficient",
            Outcome::Compliant => "compliant",
        }
    }

    /// The outcome whose CLI name is `name` (exact, lower case).
    ///
    /// ```
    /// use vocab::Outcome;
    /// assert_eq!(Outcome::from_name("safe"), Some(Outcome::Safe));
    /// assert_eq!(Outcome::from_name("Safe"), None);
    /// ```
    pub fn from_name(name: &str) -> Option<Outcome> {
        Outcome::ALL.into_iter().find(|o| o.name() == name)
    }

    /// What the -1 class means, for messages ("collision", ...).
    ///
    /// ```
    /// use vocab::Outcome;
    /// assert_eq!(Outcome::Efficient.bad_outcome(), "deadlock");
    /// assert_eq!(Outcome::Compliant.bad_outcome(), "collision or deadlock");
    /// ```
    pub fn bad_outcome(self) -> &'static str {
        match self {
            Outcome::Safe => "collision",
            Outcome::Efficient => "deadlock",
            Outcome::Compliant => "collision or deadlock",
        }
    }
}

/// How event counts become labels.
///
/// ```
/// use vocab::LabelMapping;
/// assert_eq!(LabelMapping::Correct.label_from_count(1.0), -1);
/// assert_eq!(LabelMapping::Paper.label_from_count(1.0), 1); // the paper's bug
/// ```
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
    ///
    /// ```
    /// use vocab::LabelMapping::{Correct, Paper};
    /// let counts = [0.0, 1.0, 2.0];
    /// assert_eq!(counts.map(|c| Correct.label_from_count(c)), [1, -1, -1]);
    /// assert_eq!(counts.map(|c| Paper.label_from_count(c)), [1, 1, -1]); // count 1 stays +1
    /// ```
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
