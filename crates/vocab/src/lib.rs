//! toposafe's shared vocabulary, used by every stage: the outcomes and their sign convention
//! (+1 = the good outcome), the feature names and the one runs-table schema, one confusion-count
//! type with an explicit 0/0 rule, a flat feature matrix, the compat profile, and the numpy-exact
//! numerical helpers. It depends on nothing of the project.
#![warn(missing_docs)]

pub mod bounded;
pub mod compat;
pub mod confusion;
pub mod feature;
pub mod matrix;
pub mod numpy;
pub mod outcome;
pub mod schema;

pub use compat::Compat;
pub use confusion::{Confusion, ZeroDivision};
pub use feature::{Feature, FeatureSet};
pub use matrix::FeatureMatrix;
pub use outcome::{LabelMapping, Outcome};
