//! Exact JSON numbers for saved results (`results.json`, `figure_data.json`, `provenance.json`),
//! for fields marked `#[serde(with = "pipeline::exact")]`.
//!
//! A finite number is written as the shortest decimal that reads back as the same value (what
//! serde_json writes anyway) and read back with Rust's correctly rounded parser, not serde_json's
//! faster best-effort one, so a value survives a round trip bit for bit. JSON has no NaN or
//! infinity, and serde_json would write them as `null`; here they are the strings `"NaN"`,
//! `"inf"` and `"-inf"`: a saved result holds a NaN only where its format says so. Reading needs
//! serde_json's deserializer (the number's text is taken as a raw value).
//!
//! ```
//! #[derive(serde::Serialize, serde::Deserialize, PartialEq, Debug)]
//! struct Point {
//!     #[serde(with = "pipeline::exact")]
//!     x: f64,
//!     #[serde(with = "pipeline::exact")]
//!     ys: Vec<f64>,
//! }
//! let p = Point { x: 0.1 + 0.2, ys: vec![f64::NAN, -0.0, 1e-300, f64::INFINITY] };
//! let text = serde_json::to_string(&p).unwrap();
//! assert_eq!(text, r#"{"x":0.30000000000000004,"ys":["NaN",-0.0,1e-300,"inf"]}"#);
//! let back: Point = serde_json::from_str(&text).unwrap();
//! assert_eq!(back.x.to_bits(), p.x.to_bits());
//! assert!(back.ys[0].is_nan() && back.ys[1].is_sign_negative() && back.ys[3] == f64::INFINITY);
//! ```

use serde::de::Error as _;
use serde::{Deserialize, Deserializer, Serialize, Serializer};
use serde_json::value::RawValue;

/// A value whose numbers are written and read exactly.
///
/// Implemented for `f64`, `f32`, and `Option`, `Vec` and `[_; 2]` of those; used through
/// `#[serde(with = "pipeline::exact")]` (see the module example).
///
/// ```
/// #[derive(serde::Serialize, serde::Deserialize)]
/// struct Band {
///     #[serde(with = "pipeline::exact")]
///     edges: Option<[f32; 2]>,
/// }
/// let text = serde_json::to_string(&Band { edges: Some([0.1, f32::NEG_INFINITY]) }).unwrap();
/// // An f32 is written as the shortest decimal of the f32, not of its f64 widening.
/// assert_eq!(text, r#"{"edges":[0.1,"-inf"]}"#);
/// let back: Band = serde_json::from_str(&text).unwrap();
/// assert_eq!(back.edges, Some([0.1, f32::NEG_INFINITY]));
/// ```
pub trait Exact: Sized {
    /// Writes the value.
    fn write<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error>;
    /// Reads the value (from serde_json).
    fn read<'de, D: Deserializer<'de>>(d: D) -> Result<Self, D::Error>;
}

/// `#[serde(with = "pipeline::exact")]`: writes `v` exactly.
///
/// ```
/// let mut out = Vec::new();
/// pipeline::exact::serialize(&f64::NAN, &mut serde_json::Serializer::new(&mut out)).unwrap();
/// assert_eq!(out, br#""NaN""#);
/// ```
pub fn serialize<T: Exact, S: Serializer>(v: &T, s: S) -> Result<S::Ok, S::Error> {
    v.write(s)
}

/// `#[serde(with = "pipeline::exact")]`: reads a value written by [`serialize`].
///
/// ```
/// let mut d = serde_json::Deserializer::from_str("[1e-300, \"inf\"]");
/// let v: Vec<f64> = pipeline::exact::deserialize(&mut d).unwrap();
/// assert_eq!(v, [1e-300, f64::INFINITY]);
/// // Only numbers and the three strings are accepted.
/// let mut d = serde_json::Deserializer::from_str("\"nan\"");
/// assert!(pipeline::exact::deserialize::<f64, _>(&mut d).is_err());
/// ```
pub fn deserialize<'de, T: Exact, D: Deserializer<'de>>(d: D) -> Result<T, D::Error> {
    T::read(d)
}

/// The non-finite value a string stands for, or the number a JSON number's text is.
fn parse<F: std::str::FromStr>(raw: &str, nan: F, inf: F, neg_inf: F) -> Result<F, String> {
    match raw {
        "\"NaN\"" => Ok(nan),
        "\"inf\"" => Ok(inf),
        "\"-inf\"" => Ok(neg_inf),
        t => t
            .parse::<F>()
            .map_err(|_| format!("expected a number or \"NaN\", \"inf\", \"-inf\", got {t}")),
    }
}

fn non_finite(v: f64) -> &'static str {
    if v.is_nan() {
        "NaN"
    } else if v > 0.0 {
        "inf"
    } else {
        "-inf"
    }
}

impl Exact for f64 {
    fn write<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        if self.is_finite() {
            s.serialize_f64(*self)
        } else {
            s.serialize_str(non_finite(*self))
        }
    }
    fn read<'de, D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        let raw = Box::<RawValue>::deserialize(d)?;
        parse(raw.get(), f64::NAN, f64::INFINITY, f64::NEG_INFINITY).map_err(D::Error::custom)
    }
}

impl Exact for f32 {
    fn write<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        if self.is_finite() {
            s.serialize_f32(*self)
        } else {
            s.serialize_str(non_finite(f64::from(*self)))
        }
    }
    fn read<'de, D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        let raw = Box::<RawValue>::deserialize(d)?;
        parse(raw.get(), f32::NAN, f32::INFINITY, f32::NEG_INFINITY).map_err(D::Error::custom)
    }
}

/// Writes a borrowed [`Exact`] value.
struct W<'a, T>(&'a T);

impl<T: Exact> Serialize for W<'_, T> {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        self.0.write(s)
    }
}

/// Reads an [`Exact`] value.
struct R<T>(T);

impl<'de, T: Exact> Deserialize<'de> for R<T> {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        T::read(d).map(R)
    }
}

impl<T: Exact> Exact for Option<T> {
    fn write<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        match self {
            Some(v) => s.serialize_some(&W(v)),
            None => s.serialize_none(),
        }
    }
    fn read<'de, D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        Ok(Option::<R<T>>::deserialize(d)?.map(|r| r.0))
    }
}

impl<T: Exact> Exact for Vec<T> {
    fn write<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        s.collect_seq(self.iter().map(W))
    }
    fn read<'de, D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        Ok(Vec::<R<T>>::deserialize(d)?
            .into_iter()
            .map(|r| r.0)
            .collect())
    }
}

impl<T: Exact> Exact for [T; 2] {
    fn write<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        s.collect_seq(self.iter().map(W))
    }
    fn read<'de, D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        let [a, b] = <[R<T>; 2]>::deserialize(d)?;
        Ok([a.0, b.0])
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[derive(Serialize, Deserialize, Debug, PartialEq)]
    struct All {
        #[serde(with = "crate::exact")]
        a: f32,
        #[serde(with = "crate::exact")]
        b: Option<f64>,
        #[serde(with = "crate::exact")]
        c: Option<f64>,
        #[serde(with = "crate::exact")]
        d: Vec<[f64; 2]>,
    }

    // Values whose 17-digit shortest form serde_json's default parser does not always read back
    // exactly (it scales an integer significand above 2^53 by a power of ten): every bit must
    // survive here.
    #[test]
    fn round_trip_is_bit_exact() {
        let hard = [
            -0.15650505492974953,
            0.1 + 0.2,
            2.2250738585072014e-308,
            1.7976931348623157e308,
            5e-324,
            0.12345678901234568,
            std::f64::consts::PI,
        ];
        let v = All {
            a: 0.1f32,
            b: None,
            c: Some(f64::NEG_INFINITY),
            d: hard.iter().map(|&x| [x, -x / 3.0]).collect(),
        };
        let text = serde_json::to_string(&v).unwrap();
        let back: All = serde_json::from_str(&text).unwrap();
        assert_eq!(back.a.to_bits(), v.a.to_bits());
        assert_eq!(back.b, None);
        assert_eq!(back.c, Some(f64::NEG_INFINITY));
        for (x, y) in back.d.iter().zip(&v.d) {
            assert_eq!(x[0].to_bits(), y[0].to_bits());
            assert_eq!(x[1].to_bits(), y[1].to_bits());
        }
        assert!(text.contains("\"-inf\""), "{text}");
        // serde_json's own f64 reading (no `float_roundtrip` feature in this workspace) is not
        // always exact (about 15 % of these values change); this module's is.
        #[derive(Serialize, Deserialize)]
        struct One(#[serde(with = "crate::exact")] f64);
        let mut x = 0.7390851332151607f64;
        let (mut plain, mut exact) = (0, 0);
        for _ in 0..20_000 {
            x = (x * 3.999 * (1.0 - x)).abs();
            let t = serde_json::to_string(&x).unwrap();
            plain += usize::from(serde_json::from_str::<f64>(&t).unwrap().to_bits() != x.to_bits());
            let t = serde_json::to_string(&One(x)).unwrap();
            exact +=
                usize::from(serde_json::from_str::<One>(&t).unwrap().0.to_bits() != x.to_bits());
        }
        eprintln!("f64 round trips changed: serde_json {plain} of 20000, exact {exact}");
        assert_eq!(exact, 0);
        let bad = serde_json::from_str::<All>(r#"{"a":"nan","b":null,"c":null,"d":[]}"#);
        assert!(bad.is_err());
    }
}
