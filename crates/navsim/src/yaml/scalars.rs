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

pub(super) fn number(v: &Value, path: &str) -> Result<f32, ConfigError> {
    match v.as_f64() {
        Some(x) if x.is_finite() => Ok(x as f32),
        _ => Err(err(path, format!("expected a number, got {}", describe(v)))),
    }
}

pub(super) fn required_number(
    m: &Map<String, Value>,
    path: &str,
    key: &str,
) -> Result<f32, ConfigError> {
    let kp = join(path, key);
    m.get(key)
        .ok_or_else(|| err(&kp, "missing (expected a number)"))
        .and_then(|v| number(v, &kp))
}

pub(super) fn nonneg_f32(
    m: &Map<String, Value>,
    path: &str,
    key: &str,
    dflt: f32,
) -> Result<f32, ConfigError> {
    let kp = join(path, key);
    match m.get(key) {
        None => Ok(dflt),
        Some(v) => {
            let x = number(v, &kp)?;
            if x < 0.0 {
                return Err(err(&kp, format!("expected a non-negative number, got {x}")));
            }
            Ok(x)
        }
    }
}

pub(super) fn pos_f32(
    m: &Map<String, Value>,
    path: &str,
    key: &str,
    dflt: f32,
) -> Result<f32, ConfigError> {
    let x = nonneg_f32(m, path, key, dflt)?;
    if x <= 0.0 {
        return Err(err(
            &join(path, key),
            format!("expected a positive number, got {x}"),
        ));
    }
    Ok(x)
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
