//! Reading back a `toposafe simulate` run directory: its experiment (`config.yaml`) and its runs
//! table's rows with their seeds (`runs.csv`), for the commands that work from one (the monitor's
//! recorded runs, the navground export).

use crate::error::{Error, Result};
use crate::inputs::Row;
use navsim::{ExperimentConfig, Semantics};
use std::path::Path;

fn bad(path: &Path, what: impl std::fmt::Display) -> Error {
    Error::BadInput(format!("{}: {what}", path.display()))
}

/// The experiment of a `toposafe simulate` run directory: its `config.yaml` (the YAML used,
/// after the header comment `# toposafe simulate: semantics S, runs N, run_index I, steps T`),
/// parsed, with `steps` set to the run length used; the semantics; the YAML without the header.
pub(crate) fn simulate_config(dir: &Path) -> Result<(ExperimentConfig, Semantics, String)> {
    let cfg_path = dir.join("config.yaml");
    let text = crate::inputs::read_text(&cfg_path, crate::inputs::InputKind::Text)?;
    let (header, yaml) = text.split_once('\n').unwrap_or((&text, ""));
    let field = |key: &str| -> Option<&str> {
        header
            .strip_prefix("# toposafe simulate: ")?
            .split(", ")
            .find_map(|kv| kv.strip_prefix(key)?.strip_prefix(' '))
    };
    let (Some(sem), Some(steps)) = (field("semantics"), field("steps")) else {
        return Err(bad(
            &cfg_path,
            "line 1: expected the header `# toposafe simulate: semantics S, runs N, run_index I, steps T` that `simulate` writes",
        ));
    };
    let semantics: Semantics = sem
        .parse()
        .map_err(|e: String| bad(&cfg_path, format!("line 1: semantics: {e}")))?;
    let steps: u32 = steps.parse().map_err(|_| {
        bad(
            &cfg_path,
            format!("line 1: steps {steps:?}: expected a count"),
        )
    })?;
    let (mut config, _) = navsim::parse(yaml).map_err(|e| bad(&cfg_path, e))?;
    config.steps = steps;
    Ok((config, semantics, yaml.to_string()))
}

/// The rows of the directory's `runs.csv` (toposafe's columns exactly) with each row's seed;
/// a seed beyond 32 bits is bad input naming the line.
pub(crate) fn runs_rows(dir: &Path) -> Result<Vec<(u32, Row)>> {
    let runs_csv = dir.join("runs.csv");
    let rows = crate::inputs::read_csv(&runs_csv, &vocab::schema::RUNS_COLUMNS)?;
    rows.into_iter()
        .map(|r| {
            let seed = crate::inputs::parse_index(&runs_csv, &r, 0, "seed")?;
            let seed = u32::try_from(seed).map_err(|_| {
                bad(
                    &runs_csv,
                    format!("line {}: seed {seed} exceeds 32 bits", r.line),
                )
            })?;
            Ok((seed, r))
        })
        .collect()
}
