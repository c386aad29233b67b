//! Positions as a numpy `.npy` file (format version 1.0), readable by `np.load`: one float32
//! array of shape (steps, agents, 2), C order, little-endian (`'<f4'`), x then y in m; step 0 is
//! the state after the first update, as in the other position files. Written here because the
//! format is 10 header lines of numpy's documentation and no crate is needed for it; the reader
//! takes what `np.save` writes for such an array in float32 or float64.

use super::positions::Positions;
use std::io::{self, Write};

/// The 6 magic bytes of a `.npy` file.
pub const NPY_MAGIC: &[u8; 6] = b"\x93NUMPY";

/// Writes `p` as `.npy` (version 1.0; header padded with spaces to a multiple of 64 bytes, ending
/// in a newline, as numpy does).
///
/// ```
/// let mut p = navsim::positions::Positions::new(2);
/// p.push_step([[0.5, -1.0], [0.25, 2.0]]);
/// let mut out = Vec::new();
/// navsim::positions::write_npy(&mut out, &p).unwrap();
/// // numpy's header for this array (np.save of np.zeros((1, 2, 2), '<f4')), then 4 f32.
/// let header = "{'descr': '<f4', 'fortran_order': False, 'shape': (1, 2, 2), }";
/// assert_eq!(&out[..10], b"\x93NUMPY\x01\x00\x76\x00");
/// assert!(out[10..].starts_with(header.as_bytes()));
/// assert_eq!((out.len(), out[127]), (128 + 16, b'\n'));
/// assert_eq!(navsim::positions::read_npy(&out).unwrap(), p);
/// ```
pub fn write_npy<W: Write>(w: &mut W, p: &Positions) -> io::Result<()> {
    let dict = format!(
        "{{'descr': '<f4', 'fortran_order': False, 'shape': ({}, {}, 2), }}",
        p.steps(),
        p.agents
    );
    // magic (6) + version (2) + header length (2) + header, to a multiple of 64.
    let total = (10 + dict.len() + 1).div_ceil(64) * 64;
    let header_len = total - 10;
    let mut header = dict.into_bytes();
    header.resize(header_len - 1, b' ');
    header.push(b'\n');
    w.write_all(NPY_MAGIC)?;
    w.write_all(&[1, 0])?;
    w.write_all(&(header_len as u16).to_le_bytes())?;
    w.write_all(&header)?;
    let mut buf = Vec::with_capacity(p.xy.len() * 8);
    for xy in &p.xy {
        buf.extend_from_slice(&xy[0].to_le_bytes());
        buf.extend_from_slice(&xy[1].to_le_bytes());
    }
    w.write_all(&buf)
}

/// Why a `.npy` file is not a positions array.
#[derive(Debug, thiserror::Error, PartialEq)]
pub enum NpyError {
    /// Not the `.npy` magic, or a truncated header.
    #[error("not a .npy file (bad magic or truncated header)")]
    NotNpy,
    /// A format version other than 1.0, 2.0 or 3.0.
    #[error("unsupported .npy version {0}.{1}")]
    Version(u8, u8),
    /// The header is not the dict numpy writes, or describes another array.
    #[error(
        "header {0:?}: expected a C-order float32 or float64 array of shape (steps, agents, 2)"
    )]
    Header(String),
    /// Fewer or more data bytes than the shape declares.
    #[error("{found} data bytes; the shape declares {expected}")]
    Length {
        /// Bytes the shape and dtype need.
        expected: usize,
        /// Bytes present.
        found: usize,
    },
}

/// Reads a `.npy` array of shape (steps, agents, 2), float32 (`'<f4'`) or float64 (`'<f8'`),
/// C order: the positions as f64 (exact for float32) with the agents per step.
///
/// ```
/// use navsim::positions::{NpyError, read_npy_f64};
/// // np.save of np.array([[[1.5, 2.0]]]) (float64), by hand: header padded to 118 bytes.
/// let dict = "{'descr': '<f8', 'fortran_order': False, 'shape': (1, 1, 2), }";
/// let mut f = b"\x93NUMPY\x01\x00\x76\x00".to_vec();
/// f.extend(dict.as_bytes());
/// f.resize(127, b' ');
/// f.push(b'\n');
/// f.extend(1.5f64.to_le_bytes());
/// f.extend(2.0f64.to_le_bytes());
/// assert_eq!(read_npy_f64(&f).unwrap(), (1, vec![[1.5, 2.0]]));
/// f.pop();
/// assert_eq!(read_npy_f64(&f).unwrap_err(), NpyError::Length { expected: 16, found: 15 });
/// ```
pub fn read_npy_f64(bytes: &[u8]) -> Result<(usize, Vec<[f64; 2]>), NpyError> {
    if bytes.len() < 10 || &bytes[..6] != NPY_MAGIC {
        return Err(NpyError::NotNpy);
    }
    let (major, minor) = (bytes[6], bytes[7]);
    let (len, start) = match major {
        1 => (u16::from_le_bytes([bytes[8], bytes[9]]) as usize, 10),
        2 | 3 if bytes.len() >= 12 => (
            u32::from_le_bytes([bytes[8], bytes[9], bytes[10], bytes[11]]) as usize,
            12,
        ),
        _ => return Err(NpyError::Version(major, minor)),
    };
    let header = bytes
        .get(start..start + len)
        .and_then(|h| std::str::from_utf8(h).ok())
        .ok_or(NpyError::NotNpy)?;
    let bad = || NpyError::Header(header.trim().to_string());
    let compact: String = header.chars().filter(|c| !c.is_whitespace()).collect();
    let field = |key: &str| -> Option<&str> {
        let at = compact.find(&format!("'{key}':"))? + key.len() + 3;
        Some(&compact[at..])
    };
    let size = match field("descr") {
        Some(d) if d.starts_with("'<f4'") => 4,
        Some(d) if d.starts_with("'<f8'") => 8,
        _ => return Err(bad()),
    };
    if !field("fortran_order").is_some_and(|f| f.starts_with("False")) {
        return Err(bad());
    }
    let shape = field("shape").ok_or_else(bad)?;
    let inner = shape
        .strip_prefix('(')
        .and_then(|s| s.split(')').next())
        .ok_or_else(bad)?;
    let dims: Vec<usize> = inner
        .split(',')
        .filter(|s| !s.is_empty())
        .map(|s| s.parse().map_err(|_| bad()))
        .collect::<Result<_, _>>()?;
    let [steps, agents, 2] = dims[..] else {
        return Err(bad());
    };
    let data = &bytes[start + len..];
    let expected = steps
        .checked_mul(agents)
        .and_then(|n| n.checked_mul(2 * size))
        .ok_or_else(bad)?;
    if data.len() != expected {
        return Err(NpyError::Length {
            expected,
            found: data.len(),
        });
    }
    let xy = data
        .chunks_exact(2 * size)
        .map(|c| {
            let v = |b: &[u8]| match size {
                4 => f32::from_le_bytes(b.try_into().expect("4")) as f64,
                _ => f64::from_le_bytes(b.try_into().expect("8")),
            };
            [v(&c[..size]), v(&c[size..])]
        })
        .collect();
    Ok((agents, xy))
}

/// Reads a float32 `.npy` positions array written by [`write_npy`] (or `np.save`).
pub fn read_npy(bytes: &[u8]) -> Result<Positions, NpyError> {
    let (agents, xy) = read_npy_f64(bytes)?;
    Ok(Positions {
        agents,
        xy: xy.iter().map(|p| [p[0] as f32, p[1] as f32]).collect(),
    })
}
