//! Output folders that never lose data. A result is built in one stable staging folder beside the
//! output (`.<name>.staging`), which holds a manifest of the request and a lock with the holder's
//! pid; it is renamed into place only when complete, and an old result is moved away only then.
//! An interrupted run leaves the staging folder, and a rerun of the same request resumes from it
//! (stages keep their own resumable state there, e.g. simulated runs tables); a different
//! request starts it afresh. `--out` may not be the working directory, one of its parents, `/` or
//! the home folder, and `--force` never replaces a folder holding files the tool did not write.

use crate::error::{Context, Error, Result};
use std::fs;
use std::path::{Path, PathBuf};

const LOCK: &str = "lock.pid";
const MANIFEST: &str = "staging.json";

/// A staging folder for one output folder, locked by this process until dropped.
#[derive(Debug)]
pub struct Staging {
    out: PathBuf,
    dir: PathBuf,
    /// True when the staging folder was left by an interrupted run of the same request.
    pub resumed: bool,
}

/// Refuses output paths whose replacement would destroy what the user did not ask to: the
/// working directory, one of its parents, the root or the home folder.
///
/// ```
/// assert!(pipeline::outdir::check_out_path(std::path::Path::new(".")).is_err());
/// assert!(pipeline::outdir::check_out_path(std::path::Path::new("/")).is_err());
/// assert!(pipeline::outdir::check_out_path(std::path::Path::new("results-of-today")).is_ok());
/// ```
pub fn check_out_path(out: &Path) -> Result<()> {
    let refuse = |why: &str| {
        Err(Error::BadInput(format!(
            "--out {}: {why}; choose a folder of its own",
            out.display()
        )))
    };
    let abs = absolute(out);
    if abs.parent().is_none() {
        return refuse("is the root folder");
    }
    if let Some(home) = std::env::var_os("HOME").map(PathBuf::from)
        && absolute(&home) == abs
    {
        return refuse("is the home folder");
    }
    if let Ok(cwd) = std::env::current_dir() {
        let cwd = absolute(&cwd);
        if cwd == abs {
            return refuse("is the working directory");
        }
        if cwd.starts_with(&abs) {
            return refuse("is a parent of the working directory");
        }
    }
    Ok(())
}

/// `path` made absolute and normalised lexically (`.` and `..` removed), without touching the
/// filesystem (the folder may not exist yet); symlinked folders are resolved where they exist.
fn absolute(path: &Path) -> PathBuf {
    let joined = if path.is_absolute() {
        path.to_path_buf()
    } else {
        std::env::current_dir()
            .unwrap_or_else(|_| PathBuf::from("/"))
            .join(path)
    };
    let joined = fs::canonicalize(&joined).unwrap_or(joined);
    let mut out = PathBuf::new();
    for c in joined.components() {
        match c {
            std::path::Component::CurDir => {}
            std::path::Component::ParentDir => {
                out.pop();
            }
            other => out.push(other.as_os_str()),
        }
    }
    out
}

/// Checks that `out` may receive a result: not a file, empty or absent unless `force`; with
/// `force`, every entry must be one the tool writes (`owned` names the top-level entries of a
/// complete result), else the first other entry is named.
pub fn check_replaceable(out: &Path, force: bool, owned: &[&str]) -> Result<()> {
    check_out_path(out)?;
    if out.is_file() {
        return Err(Error::BadInput(format!(
            "--out {}: is a file, expected a folder",
            out.display()
        )));
    }
    let entries: Vec<String> = match fs::read_dir(out) {
        Ok(d) => d
            .filter_map(|e| e.ok())
            .map(|e| e.file_name().to_string_lossy().into_owned())
            .collect(),
        Err(_) => return Ok(()),
    };
    if entries.is_empty() {
        return Ok(());
    }
    if !force {
        let what = if owned.iter().any(|f| out.join(f).exists()) {
            "holds another run's results"
        } else {
            "exists and is not empty"
        };
        return Err(Error::BadInput(format!(
            "--out {}: {what}; choose another folder or pass --force to replace it",
            out.display()
        )));
    }
    let mut foreign: Vec<&String> = entries
        .iter()
        .filter(|e| !owned.contains(&e.as_str()))
        .collect();
    foreign.sort();
    if let Some(f) = foreign.first() {
        return Err(Error::BadInput(format!(
            "--out {}: --force replaces only toposafe's own results, and {} was not written by it; move it away or choose another folder",
            out.display(),
            out.join(f).display()
        )));
    }
    Ok(())
}

impl Staging {
    /// ```
    /// let dir = tempfile::tempdir().unwrap();
    /// let out = dir.path().join("result");
    /// let s = pipeline::outdir::Staging::open(&out, "request 1").unwrap();
    /// assert!(!s.resumed);
    /// std::fs::write(s.dir().join("table.csv"), "a,b\n").unwrap();
    /// s.publish().unwrap();
    /// assert!(out.join("table.csv").is_file());
    /// ```
    ///
    /// The staging folder of `out` for a request whose inputs are summed up by `fingerprint`
    /// (e.g. the command line's effective options): created, or resumed when an interrupted run
    /// of the same request left it, or started afresh when it was another request's. Refused
    /// while another live process holds it.
    pub fn open(out: &Path, fingerprint: &str) -> Result<Staging> {
        let name = out
            .file_name()
            .map(|n| n.to_string_lossy().into_owned())
            .unwrap_or_else(|| "out".into());
        let parent = out
            .parent()
            .filter(|p| !p.as_os_str().is_empty())
            .unwrap_or(Path::new("."));
        let dir = parent.join(format!(".{name}.staging"));
        let lock = dir.join(LOCK);
        if let Ok(text) = fs::read_to_string(&lock)
            && let Ok(pid) = text.trim().parse::<u32>()
            && pid != std::process::id()
            && process_alive(pid)
        {
            return Err(Error::BadInput(format!(
                "--out {}: in use by pid {pid} (its staging folder {} is locked); wait for it or stop it",
                out.display(),
                dir.display()
            )));
        }
        let manifest = dir.join(MANIFEST);
        let resumed = fs::read_to_string(&manifest).is_ok_and(|m| m == fingerprint);
        if dir.exists() && !resumed {
            fs::remove_dir_all(&dir).with_context(|| format!("clearing {}", dir.display()))?;
        }
        fs::create_dir_all(&dir).with_context(|| format!("creating {}", dir.display()))?;
        crate::output::write_atomic(&lock, std::process::id().to_string().as_bytes())?;
        crate::output::write_atomic(&manifest, fingerprint.as_bytes())?;
        Ok(Staging {
            out: out.to_path_buf(),
            dir,
            resumed,
        })
    }

    /// The staging folder (write the result here).
    pub fn dir(&self) -> &Path {
        &self.dir
    }

    /// Publishes the complete result: the staging folder becomes `out`; an old `out` is moved
    /// aside first and removed only once the new one is in place.
    pub fn publish(self) -> Result<()> {
        let _ = fs::remove_file(self.dir.join(LOCK));
        let _ = fs::remove_file(self.dir.join(MANIFEST));
        let out = &self.out;
        if out.exists() {
            let old = self.dir.with_extension("old");
            let _ = fs::remove_dir_all(&old);
            fs::rename(out, &old).with_context(|| format!("moving away {}", out.display()))?;
            fs::rename(&self.dir, out).with_context(|| format!("renaming to {}", out.display()))?;
            let _ = fs::remove_dir_all(&old);
        } else {
            fs::rename(&self.dir, out).with_context(|| format!("renaming to {}", out.display()))?;
        }
        crate::output::sync_dir(out.parent().unwrap_or(Path::new(".")));
        Ok(())
    }
}

/// True when a process with this pid exists (Linux `/proc`; elsewhere assume alive).
fn process_alive(pid: u32) -> bool {
    if cfg!(target_os = "linux") {
        Path::new(&format!("/proc/{pid}")).exists()
    } else {
        true
    }
}

/// Runs `work` for the output folder `out` the way every analysis command does: `out` is checked
/// before the work (see [`check_replaceable`]: refused if not empty, unless `force`, and then only
/// if it holds nothing but the files in `owned`); the files `work` returns are written into a
/// staging folder that replaces `out` as a whole only once all are written. On an error nothing
/// is left behind and `out` is untouched.
///
/// ```
/// let dir = tempfile::tempdir().unwrap();
/// let out = dir.path().join("regions");
/// pipeline::outdir::write_result(&out, false, &["a.csv"], || Ok(vec![("a.csv", b"x\n".to_vec())])).unwrap();
/// // A second run without --force is refused; with it, the folder is replaced.
/// assert!(pipeline::outdir::write_result(&out, false, &["a.csv"], || Ok(vec![])).is_err());
/// pipeline::outdir::write_result(&out, true, &["a.csv"], || Ok(vec![("a.csv", b"y\n".to_vec())])).unwrap();
/// assert_eq!(std::fs::read(out.join("a.csv")).unwrap(), b"y\n");
/// ```
pub fn write_result<F>(out: &Path, force: bool, owned: &[&str], work: F) -> Result<()>
where
    F: FnOnce() -> Result<Vec<(&'static str, Vec<u8>)>>,
{
    check_replaceable(out, force, owned)?;
    let files = work()?;
    let staging = Staging::open(out, "result")?;
    let written = (|| -> Result<()> {
        for (name, bytes) in &files {
            crate::output::write_atomic(&staging.dir().join(name), bytes)?;
        }
        Ok(())
    })();
    match written {
        Ok(()) => staging.publish(),
        Err(e) => {
            let _ = fs::remove_dir_all(staging.dir());
            Err(e)
        }
    }
}
