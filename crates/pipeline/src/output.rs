//! Crash-safe output: every file is written to a temporary file in the same directory (crate
//! `tempfile`), synced, renamed into place when complete, and the directory entry is synced, so a
//! reader never sees a half-written file and a power cut keeps either the old or the new one.

use crate::error::{Context, Result};
use std::fs;
use std::io::Write;
use std::path::Path;

/// Writes `bytes` to `path` atomically (temporary file + fsync + rename + directory fsync).
///
/// ```
/// let dir = tempfile::tempdir().unwrap();
/// let path = dir.path().join("a/b.txt");
/// pipeline::output::write_atomic(&path, b"hello").unwrap();
/// assert_eq!(std::fs::read(&path).unwrap(), b"hello");
/// // An ordinary file's permissions (0666 less the umask), not a temporary file's 0600.
/// #[cfg(unix)]
/// {
///     use std::os::unix::fs::PermissionsExt;
///     let plain = dir.path().join("plain.txt");
///     std::fs::write(&plain, b"x").unwrap();
///     let mode = |p: &std::path::Path| std::fs::metadata(p).unwrap().permissions().mode() & 0o777;
///     assert_eq!(mode(&path), mode(&plain));
/// }
/// ```
pub fn write_atomic(path: &Path, bytes: &[u8]) -> Result<()> {
    write_atomic_with(path, |w| {
        w.write_all(bytes)?;
        Ok(())
    })
}

/// Streams into a temporary file via `fill`, then renames it to `path`. On error the temporary file
/// is removed and `path` is untouched.
///
/// ```
/// use pipeline::Error;
/// use std::io::Write;
///
/// let dir = tempfile::tempdir().unwrap();
/// let path = dir.path().join("table.csv");
/// pipeline::output::write_atomic_with(&path, |w| {
///     for k in 0..3 {
///         writeln!(w, "{k}")?;
///     }
///     Ok(())
/// })
/// .unwrap();
/// assert_eq!(std::fs::read_to_string(&path).unwrap(), "0\n1\n2\n");
/// // A failing `fill` leaves the old file as it was and no temporary file behind.
/// let e = pipeline::output::write_atomic_with(&path, |w| {
///     w.write_all(b"half")?;
///     Err(Error::BadInput("stop".into()))
/// })
/// .unwrap_err();
/// assert_eq!(e.to_string(), format!("writing {}: stop", path.display()));
/// assert_eq!(std::fs::read_to_string(&path).unwrap(), "0\n1\n2\n");
/// assert_eq!(std::fs::read_dir(dir.path()).unwrap().count(), 1);
/// ```
pub fn write_atomic_with<F>(path: &Path, fill: F) -> Result<()>
where
    F: FnOnce(&mut std::io::BufWriter<fs::File>) -> Result<()>,
{
    let parent = path
        .parent()
        .filter(|p| !p.as_os_str().is_empty())
        .unwrap_or(Path::new("."));
    fs::create_dir_all(parent).with_context(|| format!("creating {}", parent.display()))?;
    let name = path
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_default();
    let prefix = format!(".{name}.tmp-");
    let mut builder = tempfile::Builder::new();
    builder.prefix(&prefix);
    // tempfile creates 0600 files; a result is an ordinary file: 0666 less the umask, as
    // `fs::write` would make it (0644 under the usual umask 022).
    #[cfg(unix)]
    builder.permissions(std::os::unix::fs::PermissionsExt::from_mode(0o666));
    let tmp = builder
        .tempfile_in(parent)
        .with_context(|| format!("creating a temporary file in {}", parent.display()))?;
    let (file, tmp_path) = tmp.into_parts();
    let mut w = std::io::BufWriter::new(file);
    fill(&mut w).with_context(|| format!("writing {}", path.display()))?;
    let file = w
        .into_inner()
        .map_err(|e| e.into_error())
        .with_context(|| format!("writing {}", path.display()))?;
    file.sync_all()
        .with_context(|| format!("syncing {}", path.display()))?;
    tmp_path
        .persist(path)
        .map_err(|e| e.error)
        .with_context(|| format!("renaming to {}", path.display()))?;
    sync_dir(parent);
    Ok(())
}

/// Syncs a directory's entries (after a rename into it); best effort where the platform cannot.
///
/// ```
/// let dir = tempfile::tempdir().unwrap();
/// pipeline::output::sync_dir(dir.path());
/// // Best effort: a folder that cannot be opened is skipped without an error.
/// pipeline::output::sync_dir(&dir.path().join("missing"));
/// ```
pub fn sync_dir(dir: &Path) {
    if let Ok(d) = fs::File::open(dir) {
        let _ = d.sync_all();
    }
}

/// SHA-256 (hex) of the file at `path`, read in 1 MiB blocks (a recording can be gigabytes).
///
/// ```
/// let dir = tempfile::tempdir().unwrap();
/// let p = dir.path().join("a");
/// std::fs::write(&p, "seed\n0\n").unwrap();
/// // By sha256sum.
/// assert_eq!(pipeline::output::file_sha256(&p).unwrap(), "20a85bdb7fd21742546ed619abda4df5143abe243fa727ec71443b8cca3a2e64");
/// ```
pub fn file_sha256(path: &Path) -> Result<String> {
    use sha2::{Digest, Sha256};
    use std::io::Read;
    let mut f = std::fs::File::open(path).with_context(|| format!("reading {}", path.display()))?;
    let mut hasher = Sha256::new();
    let mut buf = vec![0u8; 1 << 20];
    loop {
        let n = f
            .read(&mut buf)
            .with_context(|| format!("reading {}", path.display()))?;
        if n == 0 {
            break;
        }
        hasher.update(&buf[..n]);
    }
    Ok(hex(&hasher.finalize()))
}

/// Lower-case hex of `bytes` (how every SHA-256 is written in toposafe's files).
pub(crate) fn hex(bytes: &[u8]) -> String {
    bytes.iter().map(|b| format!("{b:02x}")).collect()
}
