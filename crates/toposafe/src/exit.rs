//! Error reporting and exit codes.
//!
//! Commands return `anyhow::Error`. An error is *bad input* (exit 2) when it is, or wraps, a
//! [`BadInput`], a [`pipeline::Error::BadInput`] or a report error wrapping one; anything else is an internal error (exit 1). Either way one line goes to stderr:
//! `error: <message>` with the causes joined by `: `.

use std::fmt;

/// Marks an error as the user's input being wrong (exit code 2).
#[derive(Debug)]
pub struct BadInput(pub String);

impl fmt::Display for BadInput {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for BadInput {}

/// Wraps any displayable error as bad input, flattening its cause chain into one line.
pub fn bad_input<E: Into<anyhow::Error>>(err: E) -> anyhow::Error {
    let err: anyhow::Error = err.into();
    anyhow::Error::new(BadInput(one_line(&err)))
}

/// Shorthand for `Err(bad_input(..))` from a message.
pub fn bad_input_msg(msg: impl Into<String>) -> anyhow::Error {
    anyhow::Error::new(BadInput(msg.into()))
}

fn one_line(err: &anyhow::Error) -> String {
    let mut parts: Vec<String> = Vec::new();
    for cause in err.chain() {
        let s = cause.to_string().replace('\n', " ");
        if !parts.iter().any(|p| p.contains(&s)) {
            parts.push(s);
        }
    }
    parts.join(": ")
}

/// Prints the error as one line and returns the exit code.
pub fn report(err: &anyhow::Error) -> i32 {
    let bad = err.chain().any(|c| {
        c.downcast_ref::<BadInput>().is_some()
            || c.downcast_ref::<pipeline::Error>()
                .is_some_and(pipeline::Error::is_bad_input)
            || c.downcast_ref::<report::Error>()
                .is_some_and(report::Error::is_bad_input)
    });
    eprintln!("error: {}", one_line(err));
    if bad { 2 } else { 1 }
}

/// A panic is a bug; still print one line, not a trace, and exit 1.
pub fn install_panic_hook() {
    std::panic::set_hook(Box::new(|info| {
        let msg = info
            .payload()
            .downcast_ref::<&str>()
            .map(|s| s.to_string())
            .or_else(|| info.payload().downcast_ref::<String>().cloned())
            .unwrap_or_else(|| "unknown panic".into());
        let loc = info
            .location()
            .map(|l| format!(" at {}:{}", l.file(), l.line()))
            .unwrap_or_default();
        eprintln!("error: internal error (a bug in toposafe, please report it): {msg}{loc}");
        std::process::exit(1);
    }));
}
