//! The report's notes on what differs from the paper by construction.

/// What differs from the paper by construction, for the report.
///
/// ```
/// use pipeline::reproduce::gaps::gap_notes;
/// // Three notes always, one more for the published data, two more for simulated data.
/// assert_eq!(gap_notes(true, vocab::Compat::Paper).len(), 4);
/// assert_eq!(gap_notes(false, vocab::Compat::Correct).len(), 5);
/// assert!(gap_notes(false, vocab::Compat::Paper)[3].starts_with("Simulated data: "));
/// ```
pub fn gap_notes(published: bool, compat: vocab::Compat) -> Vec<String> {
    let mut g = vec![
        "Anchors: the explainer is seeded (seed 0, one stream per explained point), the paper's anchor-exp run was not; a border point whose anchor search is close to the threshold can therefore get a different anchor than in the paper's run. Only the border points are explained (the paper explained all 1000 test points, which does not change the border points' anchors).".to_string(),
        "The paper's unions differ from its own anchors in places (spec §13): the collision-PS \"method labels\" are CP labels, the deadlock-CP conjunction was coded as an OR, the behaviour union keeps 3 of the 5 anchors. This run evaluates the anchors it found, as found, so those cells differ by construction.".to_string(),
        "Table 1's behaviour FPR/TNR use TNR 0.7532 in the paper's LaTeX, where its notebook counts give 0.7573 (spec §15): a slip in the paper, so a 0.2-point gap there is expected.".to_string(),
    ];
    if published {
        g.push(if compat.is_paper() {
            "--from-published --compat paper: the SVM / PS / CP rows use the paper's exported SVMs (α, b from its pickles) and its label mapping (a count of exactly 1 stays +1), PS index and numpy CP quantile, so their confusion counts must equal the notebook outputs; the compliant SVM is ours (the paper exported none).".to_string()
        } else {
            "--from-published without --compat paper: correct labels (count > 0 = −1), a libsvm refit of the SVM and the correct PS / CP rules, so the numbers differ from the paper's by design.".to_string()
        });
    } else {
        g.push("Simulated data: runs use navground 0.2.2 semantics (bit-exact with the paper's datasets, run i = seed i), but the train/test/calibration split is a seeded random permutation while the paper's was unseeded, so test sets differ; the SVM is refitted with libsvm (the paper's OSQP solution and its random offset cannot be refitted exactly).".to_string());
        g.push(if compat.is_paper() {
            "--compat paper: the behaviour-parameter baseline uses 3000-step runs, as the paper's data did (spec §13 item 2), and the SVM uses the paper's label mapping (count 1 = safe).".to_string()
        } else {
            "Default: the behaviour baseline uses the same 2000-step runs and split as the topological experiment (a fair comparison; the paper's baseline had 3000-step runs), and labels are correct (count > 0 = −1), so the paper's count-1 rows are labelled differently.".to_string()
        });
    }
    g
}
