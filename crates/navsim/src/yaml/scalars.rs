//! Reading scalar values and key paths out of a parsed YAML tree, with the error messages of
//! [`ConfigError`].

use super::error::{ConfigError, err};
use serde_json::{Map, Value};

pub(super) fn join(path: &str, key: &str) -> String {
    if path.is_empty() {
        key.to_string()
    } else {
        format!("{path}.{key}")
    }
}

pub(super) fn describe(v: &Value) -> String {
    match v {
        Value::Null => "null".into(),
        Value::Bool(b) => format!("boolean {b}"),
        Value::Number(n) => format!("number {n}"),
        Value::String(s) => format!("string {s:?}"),
        Value::Array(_) => "a list".into(),
        Value::Object(_) => "a mapping".into(),
    }
}

pub(super) fn path_or_root(path: &str) -> &str {
    if path.is_empty() { "<root>" } else { path }
}

pub(super) fn type_is(
    m: &Map<String, Value>,
    path: &str,
    expected: &str,
    what: &str,
) -> Result<(), ConfigError> {
    let kp = join(path, "type");
    match m.get("type") {
        Some(Value::String(t)) if t == expected => Ok(()),
        Some(Value::String(t)) => Err(err(
            &kp,
            format!("unknown {what} type `{t}` (toposafe supports `{expected}`)"),
        )),
        Some(v) => Err(err(
            &kp,
            format!("expected a {what} type string, got {}", describe(v)),
        )),
        None => Err(err(&kp, format!("missing (expected `{expected}`)"))),
    }
}

/// The f32 range as the messages write it (`f32::MAX` = 3.4028235e38).
const F32_RANGE: &str = "at most 3.4e38, the 32-bit float range";

/// A number for a message: the shortest decimal that reads back as `x`, in exponent form when it
/// is very large or small (`1e39`, `1e-30`, `0.5`, `2`).
pub(super) fn show(x: f64) -> String {
    let a = x.abs();
    if a == 0.0 || (1e-4..1e16).contains(&a) {
        format!("{x}")
    } else {
        format!("{x:e}")
    }
}

/// [`show`] for an f32 (its own shortest decimal, not that of the widened f64).
pub(super) fn show32(x: f32) -> String {
    let a = x.abs();
    if a == 0.0 || (1e-4..1e16).contains(&a) {
        format!("{x}")
    } else {
        format!("{x:e}")
    }
}

/// The value as written: the YAML number itself (`1e39`, `0`), else its description.
fn written(v: &Value) -> String {
    match v.as_f64() {
        Some(x) => show(x),
        None => describe(v),
    }
}

/// Reads a number as navground does: f64, rounded to f32 (`x` and the f32, which may be ±inf).
fn read(v: &Value, path: &str) -> Result<(f64, f32), ConfigError> {
    match v.as_f64() {
        Some(x) if x.is_finite() => Ok((x, x as f32)),
        _ => Err(err(path, format!("expected a number, got {}", describe(v)))),
    }
}

/// A number read into f32; beyond the f32 range (it would be ±inf) it is an error.
pub(super) fn number(v: &Value, path: &str) -> Result<f32, ConfigError> {
    let (_, f) = read(v, path)?;
    if f.is_infinite() {
        return Err(err(
            path,
            format!(
                "{} is out of range: expected a finite number (magnitude {F32_RANGE})",
                written(v)
            ),
        ));
    }
    Ok(f)
}

/// The value at required `key` with its joined path, or `missing (expected {what})` at that path.
pub(super) fn required<'a>(
    m: &'a Map<String, Value>,
    path: &str,
    key: &str,
    what: &str,
) -> Result<(&'a Value, String), ConfigError> {
    let kp = join(path, key);
    match m.get(key) {
        Some(v) => Ok((v, kp)),
        None => Err(err(&kp, format!("missing (expected {what})"))),
    }
}

pub(super) fn required_number(
    m: &Map<String, Value>,
    path: &str,
    key: &str,
) -> Result<f32, ConfigError> {
    let (v, kp) = required(m, path, key, "a number")?;
    number(v, &kp)
}

/// What an f32 key holds, for its range message.
#[derive(Clone, Copy)]
pub(super) enum Quantity {
    /// m
    Length,
    /// s
    Duration,
    /// m/s
    Speed,
    /// rad/s
    AngularSpeed,
    /// m/s or rad/s, a threshold
    Tolerance,
}

impl Quantity {
    fn noun(self) -> &'static str {
        match self {
            Quantity::Length => "length",
            Quantity::Duration => "duration",
            Quantity::Speed => "speed",
            Quantity::AngularSpeed => "angular speed",
            Quantity::Tolerance => "tolerance",
        }
    }
}

/// An f32 key whose value must be finite and `>= 0` (`> 0` when `positive`); the error names the
/// range, e.g. `0 is out of range: expected a finite length > 0 (at most 3.4e38, ...)`. A key
/// whose default is +inf (no limit) says to leave it out rather than write a value beyond f32.
fn ranged_f32(
    m: &Map<String, Value>,
    path: &str,
    key: &str,
    dflt: f32,
    q: Quantity,
    positive: bool,
) -> Result<f32, ConfigError> {
    let kp = join(path, key);
    let Some(v) = m.get(key) else {
        return Ok(dflt);
    };
    let (x, f) = read(v, &kp)?;
    let in_range = f.is_finite() && if positive { f > 0.0 } else { f >= 0.0 };
    if in_range {
        return Ok(f);
    }
    let mut note = String::new();
    if x != 0.0 && f == 0.0 {
        note.push_str(&format!("; {} rounds to 0", show(x)));
    }
    if dflt.is_infinite() && f.is_infinite() {
        note.push_str("; leave the key out for no limit");
    }
    Err(err(
        &kp,
        format!(
            "{} is out of range: expected a finite {} {} 0 ({F32_RANGE}{note})",
            written(v),
            q.noun(),
            if positive { ">" } else { ">=" },
        ),
    ))
}

/// An f32 key in `[0, f32::MAX]`.
pub(super) fn nonneg_f32(
    m: &Map<String, Value>,
    path: &str,
    key: &str,
    dflt: f32,
    q: Quantity,
) -> Result<f32, ConfigError> {
    ranged_f32(m, path, key, dflt, q, false)
}

/// An f32 key in `(0, f32::MAX]`.
pub(super) fn pos_f32(
    m: &Map<String, Value>,
    path: &str,
    key: &str,
    dflt: f32,
    q: Quantity,
) -> Result<f32, ConfigError> {
    ranged_f32(m, path, key, dflt, q, true)
}

pub(super) fn uint(
    m: &Map<String, Value>,
    path: &str,
    key: &str,
    dflt: u32,
) -> Result<u32, ConfigError> {
    let kp = join(path, key);
    match m.get(key) {
        None => Ok(dflt),
        Some(v) => match v.as_i64() {
            Some(x) if x < 0 => Err(err(
                &kp,
                format!("expected a non-negative integer, got {x}"),
            )),
            Some(x) if x > u32::MAX as i64 => Err(err(&kp, format!("integer {x} is too large"))),
            Some(x) => Ok(x as u32),
            None => Err(err(
                &kp,
                format!("expected a non-negative integer, got {}", describe(v)),
            )),
        },
    }
}

pub(super) fn boolean(
    m: &Map<String, Value>,
    path: &str,
    key: &str,
    dflt: bool,
) -> Result<bool, ConfigError> {
    match m.get(key) {
        None => Ok(dflt),
        Some(Value::Bool(b)) => Ok(*b),
        Some(v) => Err(err(
            &join(path, key),
            format!("expected true or false, got {}", describe(v)),
        )),
    }
}
