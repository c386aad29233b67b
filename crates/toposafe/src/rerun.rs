//! The rerun rule for the result commands, from the command line: the request is the command's
//! own arguments (without `--out`, `--force`, `--threads`, `-q`, `-v`, which do not change the
//! result) and the SHA-256 of every argument that names an existing file or folder (a folder's
//! files one by one). The rule itself is `pipeline::outdir::write_result_for`.

use pipeline::outdir::{Request, Written, write_result_for};
use std::path::Path;

/// Options that never change a result, with whether they take a value.
const IGNORED: [(&str, bool); 7] = [
    ("--out", true),
    ("--threads", true),
    ("--force", false),
    ("-q", false),
    ("--quiet", false),
    ("-v", false),
    ("--verbose", false),
];

/// The request of this process's command line, for `command`.
pub fn request(command: &str) -> pipeline::Result<Request> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let mut options = Vec::new();
    let mut it = args.into_iter();
    while let Some(a) = it.next() {
        let name = a.split('=').next().unwrap_or(&a);
        match IGNORED.iter().find(|(n, _)| *n == name) {
            Some((_, takes_value)) => {
                if *takes_value && !a.contains('=') {
                    it.next();
                }
            }
            None => options.push(a),
        }
    }
    let mut req = Request::new(command, options.clone());
    for o in &options {
        let value = o.split_once('=').map_or(o.as_str(), |(_, v)| v);
        if !value.is_empty() && Path::new(value).exists() {
            req = req.input(Path::new(value))?;
        }
    }
    Ok(req)
}

/// Writes a result of `command` into `out` under the rerun rule; says so when it already was.
pub fn write<F>(
    command: &str,
    out: &Path,
    force: bool,
    owned: &[&str],
    work: F,
) -> pipeline::Result<Written>
where
    F: FnOnce() -> pipeline::Result<Vec<(&'static str, Vec<u8>)>>,
{
    let req = request(command)?;
    let done = write_result_for(out, force, owned, &req, work)?;
    if done == Written::AlreadyComplete {
        crate::progress::info(&format!(
            "{command}: {} already holds this result (same options and inputs, see its request.json): nothing to do",
            out.display()
        ));
    }
    Ok(done)
}
