//! Output folders that never lose data. A result is built in one stable staging folder beside the
//! output (`.<name>.staging`), which holds a manifest of the request (`staging.json`); it is renamed
//! into place only when complete, and an old result is moved away only then. Every process writing
//! an output folder holds its lock (`.<name>.lock` beside it, see [`Lock`]): a second process on
//! the same `--out` is refused with the holder's pid, and a dead holder's lock is taken over. An
//! interrupted run leaves the staging folder, and a rerun of the same request resumes from it
//! (stages keep their own resumable state there, e.g. simulated runs tables). A staging folder is
//! removed only when it holds no manifest or nothing besides it (nothing to resume), and never
//! while its lock is held; one holding another request's work is kept and the new request refused,
//! naming it. `--out` may not be the working directory, one of its parents, `/`, the home folder,
//! a file or a path under a file, and `--force` never replaces a folder holding files the tool did
//! not write.

use crate::error::{Context, Error, Result};
use std::fs;
use std::io::Write;
use std::path::{Path, PathBuf};

/// The lock file older versions kept inside the staging folder (not work to keep).
const OLD_LOCK: &str = "lock.pid";
const MANIFEST: &str = "staging.json";

/// A staging folder for one output folder; its [`Lock`] is held until published or dropped.
///
/// ```
/// use pipeline::outdir::Staging;
///
/// let dir = tempfile::tempdir().unwrap();
/// let out = dir.path().join("result");
/// // An old result is replaced as a whole, only once the new one is complete.
/// std::fs::create_dir(&out).unwrap();
/// std::fs::write(out.join("old.csv"), "1\n").unwrap();
/// let s = Staging::open(&out, "request 2").unwrap();
/// std::fs::write(s.dir().join("new.csv"), "2\n").unwrap();
/// assert!(out.join("old.csv").is_file()); // untouched while the new result is built
/// s.publish().unwrap();
/// assert!(out.join("new.csv").is_file() && !out.join("old.csv").exists());
/// assert!(!pipeline::outdir::staging_path(&out).exists());
/// ```
#[derive(Debug)]
pub struct Staging {
    dir: PathBuf,
    lock: Lock,
    /// True when the staging folder was left by an interrupted run of the same request.
    pub resumed: bool,
}

/// The exclusive right to write one output folder: the file `.<name>.lock` beside it, holding the
/// holder's pid under an advisory lock (`flock`) that the system releases when the holder dies, so
/// the lock of a killed process is taken over (where the filesystem has no advisory locks, a lock
/// file naming a live pid other than ours counts as held). Released, and its file removed, on drop.
///
/// Taking it also undoes what a publish interrupted between its two renames left (see
/// [`Staging::publish`]): the old result is put back when the new one is not in place.
///
/// ```
/// let dir = tempfile::tempdir().unwrap();
/// let out = dir.path().join("runs");
/// let lock = pipeline::outdir::Lock::acquire(&out).unwrap();
/// let again = pipeline::outdir::Lock::acquire(&out).unwrap_err().to_string();
/// assert!(again.contains(&format!("in use by pid {}", std::process::id())), "{again}");
/// drop(lock);
/// assert!(!dir.path().join(".runs.lock").exists());
/// pipeline::outdir::Lock::acquire(&out).unwrap();
/// ```
#[derive(Debug)]
pub struct Lock {
    out: PathBuf,
    path: PathBuf,
    file: fs::File,
}

/// Refuses output paths whose replacement would destroy what the user did not ask to (the
/// working directory, one of its parents, the root or the home folder) and paths that cannot be a
/// folder (a file, or a path under a file), naming the file.
///
/// ```
/// assert!(pipeline::outdir::check_out_path(std::path::Path::new(".")).is_err());
/// assert!(pipeline::outdir::check_out_path(std::path::Path::new("/")).is_err());
/// assert!(pipeline::outdir::check_out_path(std::path::Path::new("results-of-today")).is_ok());
/// let dir = tempfile::tempdir().unwrap();
/// let file = dir.path().join("notes.txt");
/// std::fs::write(&file, "mine").unwrap();
/// let e = pipeline::outdir::check_out_path(&file.join("sub")).unwrap_err();
/// assert!(e.is_bad_input() && e.to_string().contains(&*file.to_string_lossy()), "{e}");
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
    if out.exists() && !out.is_dir() {
        return refuse("is a file, expected a folder");
    }
    let mut ancestors = out
        .ancestors()
        .skip(1)
        .filter(|a| !a.as_os_str().is_empty());
    if let Some(file) = ancestors.find(|a| a.exists()).filter(|a| !a.is_dir()) {
        return refuse(&format!("{} is a file, not a folder", file.display()));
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

/// `out`'s sibling `.<name><suffix>` (`out` is normalised first when it ends in `.` or `..`).
fn sibling(out: &Path, suffix: &str) -> PathBuf {
    let out = if out.file_name().is_some() {
        out.to_path_buf()
    } else {
        absolute(out)
    };
    let name = out
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_else(|| "out".into());
    let parent = out
        .parent()
        .filter(|p| !p.as_os_str().is_empty())
        .unwrap_or(Path::new("."));
    parent.join(format!(".{name}{suffix}"))
}

/// The staging folder of the output folder `out`: `.<name>.staging` beside it.
///
/// ```
/// use std::path::Path;
/// let staging = pipeline::outdir::staging_path(Path::new("a/runs"));
/// assert_eq!(staging, Path::new("a/.runs.staging"));
/// ```
pub fn staging_path(out: &Path) -> PathBuf {
    sibling(out, ".staging")
}

/// The lock file of the output folder `out`: `.<name>.lock` beside it (see [`Lock`]).
///
/// ```
/// use std::path::Path;
/// assert_eq!(pipeline::outdir::lock_path(Path::new("runs")), Path::new("./.runs.lock"));
/// ```
pub fn lock_path(out: &Path) -> PathBuf {
    sibling(out, ".lock")
}

/// Where [`Staging::publish`] keeps the old result until the new one is in place.
fn old_path(out: &Path) -> PathBuf {
    sibling(out, ".old")
}

/// Names of the entries of `dir`; `Ok(None)` when it does not exist.
fn entries(dir: &Path) -> Result<Option<Vec<String>>> {
    let read = match fs::read_dir(dir) {
        Ok(d) => d,
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => return Ok(None),
        Err(e) => return Err(e).with_context(|| format!("reading {}", dir.display())),
    };
    let mut names = Vec::new();
    for e in read {
        let e = e.with_context(|| format!("reading {}", dir.display()))?;
        names.push(e.file_name().to_string_lossy().into_owned());
    }
    Ok(Some(names))
}

/// Checks that `out` may receive a result: not a file, empty or absent unless `force`; with
/// `force`, every entry must be one the tool writes (`owned` names the top-level entries of a
/// complete result), else the first other entry is named.
///
/// ```
/// use pipeline::outdir::check_replaceable;
/// let dir = tempfile::tempdir().unwrap();
/// let out = dir.path().join("regions");
/// check_replaceable(&out, false, &["metrics.csv"]).unwrap(); // absent
/// std::fs::create_dir(&out).unwrap();
/// std::fs::write(out.join("metrics.csv"), "x").unwrap();
/// assert!(check_replaceable(&out, false, &["metrics.csv"]).is_err());
/// check_replaceable(&out, true, &["metrics.csv"]).unwrap();
/// std::fs::write(out.join("notes.txt"), "mine").unwrap();
/// let e = check_replaceable(&out, true, &["metrics.csv"]).unwrap_err();
/// assert!(e.to_string().contains("notes.txt"));
/// ```
pub fn check_replaceable(out: &Path, force: bool, owned: &[&str]) -> Result<()> {
    check_out_path(out)?;
    let entries = match entries(out)? {
        Some(e) if !e.is_empty() => e,
        _ => return Ok(()),
    };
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

impl Lock {
    /// Takes the lock of the output folder `out` (creating its parent folders), or refuses with
    /// "`--out DIR`: in use by pid N" while another live process holds it.
    ///
    /// ```
    /// use pipeline::outdir::{Lock, lock_path};
    ///
    /// let dir = tempfile::tempdir().unwrap();
    /// // Parent folders are created; the lock file beside `out` holds our pid.
    /// let out = dir.path().join("a/b/runs");
    /// let lock = Lock::acquire(&out).unwrap();
    /// let file = lock_path(&out);
    /// assert_eq!(file, dir.path().join("a/b/.runs.lock"));
    /// assert_eq!(std::fs::read_to_string(&file).unwrap(), std::process::id().to_string());
    /// drop(lock);
    /// assert!(!file.exists());
    /// ```
    pub fn acquire(out: &Path) -> Result<Lock> {
        let path = lock_path(out);
        let parent = path.parent().unwrap_or(Path::new("."));
        fs::create_dir_all(parent).map_err(|e| {
            Error::BadInput(format!(
                "--out {}: cannot create the folder {}: {e}",
                out.display(),
                parent.display()
            ))
        })?;
        // A holder releasing the lock removes its file: the file locked here may be gone since.
        for _ in 0..64 {
            let file = fs::OpenOptions::new()
                .read(true)
                .write(true)
                .create(true)
                .truncate(false)
                .open(&path)
                .map_err(|e| {
                    Error::BadInput(format!(
                        "--out {}: cannot create its lock {}: {e}",
                        out.display(),
                        path.display()
                    ))
                })?;
            match file.try_lock() {
                Ok(()) => {}
                Err(fs::TryLockError::WouldBlock) => return Err(in_use(out, &path)),
                // No advisory locks on this filesystem: the pid alone decides.
                Err(fs::TryLockError::Error(_)) => {
                    if read_pid(&path)
                        .is_some_and(|pid| pid != std::process::id() && process_alive(pid))
                    {
                        return Err(in_use(out, &path));
                    }
                }
            }
            if !same_file(&file, &path) {
                continue;
            }
            let write = |mut f: &fs::File| -> std::io::Result<()> {
                f.set_len(0)?;
                f.write_all(std::process::id().to_string().as_bytes())?;
                f.sync_all()
            };
            write(&file).with_context(|| format!("writing {}", path.display()))?;
            let lock = Lock {
                out: out.to_path_buf(),
                path,
                file,
            };
            lock.recover()?;
            return Ok(lock);
        }
        Err(Error::internal(format!(
            "{}: could not take the lock (it kept being replaced)",
            path.display()
        )))
    }

    /// The output folder this lock is for.
    ///
    /// ```
    /// let dir = tempfile::tempdir().unwrap();
    /// let out = dir.path().join("runs");
    /// let lock = pipeline::outdir::Lock::acquire(&out).unwrap();
    /// assert_eq!(lock.out(), out);
    /// ```
    pub fn out(&self) -> &Path {
        &self.out
    }

    /// Undoes what an interrupted [`Staging::publish`] left: the old result moved aside and the
    /// new one not in place (put back), or the old one still aside once the new one is (removed).
    fn recover(&self) -> Result<()> {
        let old = old_path(&self.out);
        if !old.is_dir() {
            return Ok(());
        }
        if self.out.exists() {
            fs::remove_dir_all(&old).with_context(|| format!("removing {}", old.display()))
        } else {
            fs::rename(&old, &self.out).with_context(|| {
                format!(
                    "putting back {} (left by an interrupted replacement) as {}",
                    old.display(),
                    self.out.display()
                )
            })
        }
    }
}

impl Drop for Lock {
    fn drop(&mut self) {
        // Removed while still held, so that a process that opened this file meanwhile retries.
        if same_file(&self.file, &self.path) {
            let _ = fs::remove_file(&self.path);
        }
        let _ = self.file.unlock();
    }
}

fn in_use(out: &Path, lock: &Path) -> Error {
    let holder = match read_pid(lock) {
        Some(pid) => format!("pid {pid}"),
        None => "another process".into(),
    };
    Error::BadInput(format!(
        "--out {}: in use by {holder} (its lock is {}); wait for it or stop it",
        out.display(),
        lock.display()
    ))
}

/// The pid in a lock file; waits briefly while its holder is still writing it.
fn read_pid(lock: &Path) -> Option<u32> {
    for _ in 0..50 {
        match fs::read_to_string(lock) {
            Ok(text) if !text.trim().is_empty() => return text.trim().parse().ok(),
            Ok(_) => std::thread::sleep(std::time::Duration::from_millis(10)),
            Err(_) => return None,
        }
    }
    None
}

/// True when the open `file` is still the one at `path` (not removed or replaced meanwhile).
fn same_file(file: &fs::File, path: &Path) -> bool {
    #[cfg(unix)]
    {
        use std::os::unix::fs::MetadataExt;
        match (file.metadata(), fs::metadata(path)) {
            (Ok(a), Ok(b)) => a.dev() == b.dev() && a.ino() == b.ino(),
            _ => false,
        }
    }
    #[cfg(not(unix))]
    {
        let _ = file;
        path.exists()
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
    /// (e.g. the command line's effective options), with `out`'s [`Lock`]: created, or resumed
    /// when an interrupted run of the same request left it. A leftover without a manifest, or
    /// with nothing besides it, is removed; one holding another request's work is kept and this
    /// request refused, naming it. Refused while another live process holds the lock.
    pub fn open(out: &Path, fingerprint: &str) -> Result<Staging> {
        Staging::open_with(Lock::acquire(out)?, fingerprint)
    }

    /// [`Staging::open`] with `lock` already taken (for callers that check `out` under it first).
    ///
    /// ```
    /// use pipeline::outdir::{Lock, Staging};
    /// let dir = tempfile::tempdir().unwrap();
    /// let out = dir.path().join("result");
    /// let s = Staging::open_with(Lock::acquire(&out).unwrap(), "request 1").unwrap();
    /// std::fs::write(s.dir().join("part.csv"), "1\n").unwrap();
    /// drop(s); // interrupted: the staging folder is kept, its lock released
    /// // Another request does not remove the interrupted one's work...
    /// let e = Staging::open(&out, "request 2").unwrap_err().to_string();
    /// assert!(e.contains(".result.staging"), "{e}");
    /// // ...and the same request resumes it.
    /// let s = Staging::open(&out, "request 1").unwrap();
    /// assert!(s.resumed && s.dir().join("part.csv").is_file());
    /// ```
    pub fn open_with(lock: Lock, fingerprint: &str) -> Result<Staging> {
        let out = lock.out().to_path_buf();
        let dir = staging_path(&out);
        let manifest = dir.join(MANIFEST);
        let found = fs::read_to_string(&manifest).ok();
        let resumed = found.as_deref() == Some(fingerprint);
        if !resumed && let Some(names) = entries(&dir)? {
            let work = names.iter().any(|n| n != MANIFEST && n != OLD_LOCK);
            if found.is_some() && work {
                return Err(Error::BadInput(format!(
                    "--out {}: {} holds the unfinished work of another request, kept so that it can be resumed; rerun that command to finish it, or remove {} to start this one",
                    out.display(),
                    dir.display(),
                    dir.display()
                )));
            }
            fs::remove_dir_all(&dir).with_context(|| format!("clearing {}", dir.display()))?;
        }
        fs::create_dir_all(&dir).with_context(|| format!("creating {}", dir.display()))?;
        let _ = fs::remove_file(dir.join(OLD_LOCK));
        crate::output::write_atomic(&manifest, fingerprint.as_bytes())?;
        Ok(Staging { dir, lock, resumed })
    }

    /// The staging folder (write the result here).
    ///
    /// ```
    /// use pipeline::outdir::{Staging, staging_path};
    ///
    /// let dir = tempfile::tempdir().unwrap();
    /// let out = dir.path().join("result");
    /// let s = Staging::open(&out, "request 1").unwrap();
    /// // `.<name>.staging` beside `out`, holding the request's manifest.
    /// assert_eq!(s.dir(), staging_path(&out));
    /// assert_eq!(s.dir(), dir.path().join(".result.staging"));
    /// assert!(s.dir().join("staging.json").is_file());
    /// ```
    pub fn dir(&self) -> &Path {
        &self.dir
    }

    /// Publishes the complete result: the staging folder becomes `out`; an old `out` is moved
    /// aside first and removed only once the new one is in place (a publish interrupted between
    /// the two renames is undone by the next [`Lock::acquire`]). The lock is released last.
    ///
    /// ```
    /// use pipeline::outdir::Staging;
    ///
    /// let dir = tempfile::tempdir().unwrap();
    /// let out = dir.path().join("result");
    /// let s = Staging::open(&out, "request 1").unwrap();
    /// std::fs::write(s.dir().join("metrics.csv"), "a\n").unwrap();
    /// s.publish().unwrap();
    /// // The staging folder became `out` (without its manifest); the lock is released.
    /// let names: Vec<_> = std::fs::read_dir(&out).unwrap().map(|e| e.unwrap().file_name()).collect();
    /// assert_eq!(names, ["metrics.csv"]);
    /// assert!(!dir.path().join(".result.lock").exists());
    /// ```
    pub fn publish(self) -> Result<()> {
        let manifest = self.dir.join(MANIFEST);
        fs::remove_file(&manifest).with_context(|| format!("removing {}", manifest.display()))?;
        let out = self.lock.out();
        let renamed = |from: &Path, to: &Path| {
            fs::rename(from, to)
                .with_context(|| format!("renaming {} to {}", from.display(), to.display()))
        };
        if out.exists() {
            let old = old_path(out);
            renamed(out, &old)?;
            renamed(&self.dir, out)?;
            // Best effort: what is left is removed by the next `Lock::acquire` of `out`.
            let _ = fs::remove_dir_all(&old);
        } else {
            renamed(&self.dir, out)?;
        }
        crate::output::sync_dir(out.parent().unwrap_or(Path::new(".")));
        Ok(())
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
        // Nothing here is resumable: what an interrupted run left is not published with ours.
        for name in entries(staging.dir())?.unwrap_or_default() {
            if name != MANIFEST {
                let path = staging.dir().join(name);
                if path.is_dir() {
                    fs::remove_dir_all(&path)
                } else {
                    fs::remove_file(&path)
                }
                .with_context(|| format!("removing {}", path.display()))?;
            }
        }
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

mod request;
pub use request::{
    Prior, REQUEST_FILE, Request, Written, request_json, rerun_state, write_result_for,
};

#[cfg(test)]
mod tests;
