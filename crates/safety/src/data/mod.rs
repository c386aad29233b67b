//! Reading the inputs: runs tables ([`Dataset`]), train / test / calibration splits ([`Split`]),
//! their model inputs ([`SplitData`]) and the paper's exported SVMs ([`paper_model`]). Nothing here
//! depends on the method.

pub mod dataset;
pub mod paper_model;
pub mod split;
pub mod split_data;
mod table;

pub use dataset::{Dataset, DatasetFormat};
pub use paper_model::{PaperSvm, read_paper_svm, read_paper_svm_from_readers};
pub use split::{Part, Split, SplitOrigin, SplitReaders};
pub use split_data::{PartData, SplitData};
