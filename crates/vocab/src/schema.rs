//! The runs table: one row per simulated run, the format `simulate` writes (`runs.csv`,
//! `runs.parquet`) and every analysis reads. The one definition of its columns.

/// Columns of the runs table, in order: run identity and parameters, the run's outcome counts,
/// then every entropy statistic ([`crate::Feature::ALL`] from index 3 on).
///
/// - `seed`: navground's run seed (run index + `run_index`).
/// - `safety_margin` (m), `eta` (s), `tau` (s): the sampled HL parameters.
/// - `steps`: simulated steps.
/// - `collisions`: collision records (one per overlapping pair per step).
/// - `deadlocks`: agents stuck at the end since before T_max − 5 s (the paper's count).
/// - `*_entropy`: statistics of the per-step H0 persistent entropy series (nats).
pub const RUNS_COLUMNS: [&str; 19] = {
    let mut c = [""; 19];
    c[0] = "seed";
    let mut i = 0;
    while i < 3 {
        c[1 + i] = HL_PARAMETERS[i];
        i += 1;
    }
    c[4] = "steps";
    c[5] = COLLISIONS;
    c[6] = DEADLOCKS;
    let mut i = 0;
    while i < 12 {
        c[7 + i] = ENTROPY_COLUMNS[i];
        i += 1;
    }
    c
};

/// The sampled HL parameters, the columns between `seed` and `steps` of a toposafe runs table. A
/// table imported from navground has the sampled properties of its behaviour there instead
/// (ORCA has no `eta` or `tau`); every other column is the same.
pub const HL_PARAMETERS: [&str; 3] = ["safety_margin", "eta", "tau"];

/// The entropy statistics columns, the last twelve of every runs table.
///
/// ```
/// assert_eq!(vocab::schema::ENTROPY_COLUMNS[0], "mean_entropy");
/// assert_eq!(vocab::schema::ENTROPY_COLUMNS[..], vocab::schema::RUNS_COLUMNS[7..]);
/// ```
pub const ENTROPY_COLUMNS: [&str; 12] = [
    "mean_entropy",
    "median_entropy",
    "std_entropy",
    "iqr_entropy",
    "range_entropy",
    "p10_entropy",
    "p25_entropy",
    "p75_entropy",
    "p90_entropy",
    "kurtosis_entropy",
    "skewness_entropy",
    "acf1_entropy",
];

/// The header line of `runs.csv` (no newline).
pub const RUNS_HEADER: &str = "seed,safety_margin,eta,tau,steps,collisions,deadlocks,\
mean_entropy,median_entropy,std_entropy,iqr_entropy,range_entropy,p10_entropy,p25_entropy,\
p75_entropy,p90_entropy,kurtosis_entropy,skewness_entropy,acf1_entropy";

/// Integer columns (Int64 in Parquet); every other column is a float64.
pub const INTEGER_COLUMNS: [&str; 4] = ["seed", "steps", "collisions", "deadlocks"];

/// Column of the collision count.
pub const COLLISIONS: &str = "collisions";
/// Column of the deadlock count.
pub const DEADLOCKS: &str = "deadlocks";

/// True when `name` is an integer column of the runs table.
///
/// ```
/// assert!(vocab::schema::is_integer_column("seed"));
/// assert!(!vocab::schema::is_integer_column("mean_entropy"));
/// ```
pub fn is_integer_column(name: &str) -> bool {
    INTEGER_COLUMNS.contains(&name)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::feature::Feature;

    #[test]
    fn header_is_the_column_list_and_features_follow_their_names() {
        assert_eq!(RUNS_HEADER, RUNS_COLUMNS.join(","));
        let features: Vec<&str> = [1, 2, 3]
            .into_iter()
            .chain(7..19)
            .map(|i| RUNS_COLUMNS[i])
            .collect();
        let names: Vec<&str> = Feature::ALL.iter().map(|f| f.toposafe_name()).collect();
        assert_eq!(features, names);
        assert_eq!(RUNS_COLUMNS[1..4], HL_PARAMETERS);
    }
}
