//! Which per-experiment errors mean "not run by design" (the data cannot support the stage) and
//! which are failures. The reason text is the one the report has always shown,
//! `failed: <error>`, for both kinds, so the report's bytes do not depend on the classification;
//! the kind decides the exit status and the end-of-run summary.
//!
//! Not run by design: a calibration set too small for the PS / CP guarantee, a split part that is
//! empty or has a single class, SkopeRules' target class without both kinds of row, no border
//! point (or no +1 anchor) to explain, no training row for Anchors. Everything else (a model file
//! that does not parse, a feature mismatch, an internal error) is a failure.

use crate::error::{Error, Flat};
use crate::results::Missing;

/// Errors that can say whether they come from a lack of data.
pub(crate) trait WantOfData: std::error::Error {
    /// True when the stage cannot run on this data by design (too few or one-class rows).
    fn want_of_data(&self) -> bool;
}

impl WantOfData for safety::Error {
    fn want_of_data(&self) -> bool {
        matches!(
            self,
            safety::Error::CalibrationTooSmall(_)
                | safety::Error::SingleClass { .. }
                | safety::Error::EmptyPart { .. }
        )
    }
}

impl WantOfData for rules::skope::SkopeError {
    fn want_of_data(&self) -> bool {
        matches!(
            self,
            rules::skope::SkopeError::OneClass { .. } | rules::skope::SkopeError::Empty
        )
    }
}

impl WantOfData for rules::anchors::AnchorError {
    fn want_of_data(&self) -> bool {
        matches!(
            self,
            rules::anchors::AnchorError::NoBorderPoints { .. }
                | rules::anchors::AnchorError::NoAnchors { .. }
                | rules::anchors::AnchorError::EmptyTrain
        )
    }
}

/// The error of a stage, classified: not run by design when it comes from a lack of data, else
/// failed; the reason reads `failed: <error>` either way (as the report always showed it).
pub(crate) fn classify<E: WantOfData>(e: E) -> Missing {
    let by_design = e.want_of_data();
    let text = format!("failed: {}", Flat::from(e).0);
    if by_design {
        Missing::NotRun(text)
    } else {
        Missing::Failed(text)
    }
}

/// A failure of a stage (any other error): `failed: <error>`.
pub(crate) fn failed(e: impl Into<Error>) -> Missing {
    Missing::Failed(format!("failed: {}", e.into()))
}

#[cfg(test)]
mod tests {
    use super::*;

    // The classification keeps today's text: `failed: ` + the error's one-line message.
    #[test]
    fn calibration_too_small_is_by_design_and_keeps_its_text() {
        let m = classify(safety::Error::CalibrationTooSmall("got 10".into()));
        assert_eq!(
            m,
            Missing::NotRun("failed: calibration set too small: got 10".into())
        );
        let m = classify(safety::Error::Parameter {
            name: "sigma".into(),
            value: "-1".into(),
            expected: "> 0".into(),
        });
        assert!(m.is_failed());
        assert_eq!(m.reason(), "failed: sigma = -1: > 0");
        assert_eq!(
            failed(Error::BadInput("x.json: bad".into())),
            Missing::Failed("failed: x.json: bad".into())
        );
    }
}
