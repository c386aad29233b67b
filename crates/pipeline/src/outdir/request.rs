//! The rerun rule of the result commands (`regions`, `rules`, `monitor fit|eval`, `features`):
//! a result folder records what it was computed from in `request.json` (the command, its
//! options, the SHA-256 of every input file). Rerunning the same request into a complete result
//! is a successful no-op; another request is refused naming the first difference, unless
//! `--force`. (A result is written whole or not at all, so there is no partial one to resume:
//! an interrupted run leaves only its staging folder, which the rerun redoes.)

use crate::error::{Context, Error, Result};
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;
use std::path::Path;

/// File of a result folder that holds its [`Request`].
pub const REQUEST_FILE: &str = "request.json";

/// What a result is computed from.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
pub struct Request {
    /// The command (`regions`, `rules skope`, ...).
    pub command: String,
    /// Its options as given, without those that do not change the result (`--out`, `--force`,
    /// `--threads`, `-q`, `-v`).
    pub options: Vec<String>,
    /// SHA-256 (hex) of every input file, by path as given; a folder's files are listed one by
    /// one (`DIR/a.csv`).
    pub inputs: BTreeMap<String, String>,
}

/// What a request stored in a result folder holds: the request and the files written.
#[derive(Serialize, Deserialize)]
struct Stored {
    #[serde(flatten)]
    request: Request,
    files: Vec<String>,
}

/// How [`write_result_for`] ended.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Written {
    /// The result was computed and written.
    New,
    /// The folder already held this request's complete result: nothing was done.
    AlreadyComplete,
}

impl Request {
    /// A request of `command` with `options`, no inputs yet.
    pub fn new(command: &str, options: Vec<String>) -> Request {
        Request {
            command: command.to_string(),
            options,
            inputs: BTreeMap::new(),
        }
    }

    /// Adds the input `path`: a file, or every file under a folder (recursively, in name
    /// order).
    ///
    /// ```
    /// let dir = tempfile::tempdir().unwrap();
    /// std::fs::write(dir.path().join("runs.csv"), "seed\n0\n").unwrap();
    /// let r = pipeline::outdir::Request::new("regions", vec![]).input(&dir.path().join("runs.csv")).unwrap();
    /// let (_, sha) = r.inputs.iter().next().unwrap();
    /// // SHA-256 of "seed\n0\n", by sha256sum.
    /// assert_eq!(sha, "20a85bdb7fd21742546ed619abda4df5143abe243fa727ec71443b8cca3a2e64");
    /// ```
    pub fn input(mut self, path: &Path) -> Result<Request> {
        if path.is_dir() {
            let mut names: Vec<_> = std::fs::read_dir(path)
                .with_context(|| format!("reading {}", path.display()))?
                .filter_map(|e| e.ok().map(|e| e.path()))
                .collect();
            names.sort();
            for p in names {
                self = self.input(&p)?;
            }
        } else if path.is_file() {
            let sha = crate::output::file_sha256(path)?;
            self.inputs.insert(path.display().to_string(), sha);
        }
        Ok(self)
    }

    /// The first difference from `earlier`, in words.
    fn difference(&self, earlier: &Request) -> Option<String> {
        if self.command != earlier.command {
            return Some(format!("it holds a `{}` result", earlier.command));
        }
        if self.options != earlier.options {
            return Some(format!(
                "its options were `{}`, now `{}`",
                earlier.options.join(" "),
                self.options.join(" ")
            ));
        }
        for (path, sha) in &self.inputs {
            match earlier.inputs.get(path) {
                None => return Some(format!("{path} was not an input")),
                Some(s) if s != sha => return Some(format!("{path} changed since")),
                Some(_) => {}
            }
        }
        earlier
            .inputs
            .keys()
            .find(|p| !self.inputs.contains_key(*p))
            .map(|p| format!("{p} was an input and is gone"))
    }
}

/// [`super::write_result`] under the rerun rule: when `out` already holds the complete result of
/// the same `request` (its `request.json` and every file it lists), nothing is done and
/// [`Written::AlreadyComplete`] returned; when it holds another request's, it is refused naming
/// the difference unless `force`. The result gets a `request.json`.
///
/// ```
/// use pipeline::outdir::{Request, Written, write_result_for};
/// let dir = tempfile::tempdir().unwrap();
/// let out = dir.path().join("regions");
/// let req = Request::new("regions", vec!["--epsilon".into(), "0.1".into()]);
/// let files = || Ok(vec![("a.csv", b"x\n".to_vec())]);
/// assert_eq!(write_result_for(&out, false, &["a.csv"], &req, files).unwrap(), Written::New);
/// // The same request again: a no-op.
/// assert_eq!(write_result_for(&out, false, &["a.csv"], &req, files).unwrap(), Written::AlreadyComplete);
/// // Another one: refused, naming the difference, unless --force.
/// let other = Request::new("regions", vec!["--epsilon".into(), "0.2".into()]);
/// let e = write_result_for(&out, false, &["a.csv"], &other, files).unwrap_err().to_string();
/// assert!(e.contains("--epsilon 0.1") && e.contains("--force"), "{e}");
/// assert_eq!(write_result_for(&out, true, &["a.csv"], &other, files).unwrap(), Written::New);
/// ```
pub fn write_result_for<F>(
    out: &Path,
    force: bool,
    owned: &[&str],
    request: &Request,
    work: F,
) -> Result<Written>
where
    F: FnOnce() -> Result<Vec<(&'static str, Vec<u8>)>>,
{
    let prior = rerun_state(out, force, request)?;
    if prior == Prior::Complete {
        return Ok(Written::AlreadyComplete);
    }
    let mut owned: Vec<&str> = owned.to_vec();
    owned.push(REQUEST_FILE);
    super::write_result(out, force || prior == Prior::Incomplete, &owned, || {
        let mut files = work()?;
        let names: Vec<String> = files.iter().map(|(n, _)| n.to_string()).collect();
        files.push((REQUEST_FILE, request_json(request, &names)?.into_bytes()));
        Ok(files)
    })?;
    Ok(Written::New)
}

/// What `out` holds for a request, by its `request.json` (see [`rerun_state`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Prior {
    /// The complete result of this request: nothing to do.
    Complete,
    /// This request's result with a file missing: redo it (no `--force` needed).
    Incomplete,
    /// No result recorded for any request (absent, empty, or not written under the rule), or
    /// another request's when `force`: the usual output checks decide.
    Other,
}

/// The rerun rule at the start of a command writing `out` for `request`: what `out` holds, or
/// bad input naming the difference when it holds another request's result and not `force`.
///
/// ```
/// use pipeline::outdir::{Prior, Request, rerun_state, write_result_for};
/// let dir = tempfile::tempdir().unwrap();
/// let out = dir.path().join("r");
/// let req = Request::new("reproduce", vec!["runs 300".into()]);
/// assert_eq!(rerun_state(&out, false, &req).unwrap(), Prior::Other);
/// write_result_for(&out, false, &["a"], &req, || Ok(vec![("a", vec![])])).unwrap();
/// assert_eq!(rerun_state(&out, false, &req).unwrap(), Prior::Complete);
/// let other = Request::new("reproduce", vec!["runs 200".into()]);
/// assert!(rerun_state(&out, false, &other).unwrap_err().to_string().contains("runs 300"));
/// assert_eq!(rerun_state(&out, true, &other).unwrap(), Prior::Other);
/// ```
pub fn rerun_state(out: &Path, force: bool, request: &Request) -> Result<Prior> {
    let Some(stored) = stored(out) else {
        return Ok(Prior::Other);
    };
    match request.difference(&stored.request) {
        None if stored.files.iter().all(|f| out.join(f).exists()) => Ok(Prior::Complete),
        None => Ok(Prior::Incomplete),
        Some(_) if force => Ok(Prior::Other),
        Some(diff) => Err(Error::BadInput(format!(
            "--out {}: holds the result of another request ({diff}); choose another folder or pass --force to replace it",
            out.display()
        ))),
    }
}

/// The `request.json` text of `request` for a result whose top-level entries are `files`.
pub fn request_json(request: &Request, files: &[String]) -> Result<String> {
    let stored = Stored {
        request: request.clone(),
        files: files.to_vec(),
    };
    Ok(serde_json::to_string_pretty(&stored)
        .map_err(|e| Error::internal(format!("request.json: {e}")))?
        + "\n")
}

fn stored(out: &Path) -> Option<Stored> {
    let text = std::fs::read_to_string(out.join(REQUEST_FILE)).ok()?;
    serde_json::from_str(&text).ok()
}
