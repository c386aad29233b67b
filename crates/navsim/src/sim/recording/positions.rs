//! Per-run position files: CSV `step,agent,x,y` or a compact little-endian binary.
//!
//! Step 0 is the state after the first world update (as navground records poses).
//!
//! Compact format (all little-endian):
//! ```text
//! magic   8 bytes  b"NAVPOS1\0"
//! agents  u32
//! steps   u32
//! then steps * agents * 2 f32: x, y of agent 0..agents for step 0, then step 1, ...
//! ```

use std::io::{self, Read, Write};

pub use super::npy::{NPY_MAGIC, NpyError, read_npy, read_npy_f64, write_npy};

/// Magic header of the compact format.
pub const MAGIC: &[u8; 8] = b"NAVPOS1\0";

/// Positions of one run: `steps` rows of `agents` (x, y) pairs (m, world frame).
///
/// ```
/// use navsim::positions::Positions;
///
/// let mut p = Positions::new(2);
/// p.push_step([[0.0, 0.0], [1.0, 0.0]]);
/// p.push_step([[0.1, 0.0], [0.9, 0.0]]);
/// assert_eq!(p.steps(), 2);
/// assert_eq!(p.step(1), &[[0.1, 0.0], [0.9, 0.0]]);
/// assert_eq!(p.xy[2], [0.1, 0.0]); // row-major: step 1, agent 0
/// ```
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Positions {
    /// Agents per step.
    pub agents: usize,
    /// Row-major: step, then agent.
    pub xy: Vec<[f32; 2]>,
}

impl Positions {
    /// No steps yet, `agents` per step.
    ///
    /// ```
    /// use navsim::positions::Positions;
    ///
    /// let p = Positions::new(20);
    /// assert_eq!((p.agents, p.steps()), (20, 0));
    /// ```
    pub fn new(agents: usize) -> Self {
        Self {
            agents,
            xy: Vec::new(),
        }
    }
    /// Number of complete steps (0 when `agents` is 0).
    ///
    /// ```
    /// use navsim::positions::Positions;
    ///
    /// let mut p = Positions::new(3);
    /// p.push_step([[0.0; 2]; 3]);
    /// p.push_step([[1.0; 2]; 3]);
    /// assert_eq!(p.steps(), 2); // 6 pairs / 3 agents
    /// // No agents, no steps (rather than a division by zero).
    /// assert_eq!(Positions::new(0).steps(), 0);
    /// ```
    pub fn steps(&self) -> usize {
        self.xy.len().checked_div(self.agents).unwrap_or(0)
    }
    /// Positions of step `k`, agents in order; panics if `k >= steps()`.
    ///
    /// ```
    /// use navsim::positions::Positions;
    ///
    /// let mut p = Positions::new(2);
    /// p.push_step([[0.0, 1.0], [2.0, 3.0]]);
    /// p.push_step([[4.0, 5.0], [6.0, 7.0]]);
    /// assert_eq!(p.step(0), &[[0.0, 1.0], [2.0, 3.0]]);
    /// assert_eq!(p.step(1)[1], [6.0, 7.0]);
    /// ```
    pub fn step(&self, k: usize) -> &[[f32; 2]] {
        &self.xy[k * self.agents..(k + 1) * self.agents]
    }
    /// Appends one step; `xy` should hold `agents` pairs.
    ///
    /// ```
    /// use navsim::{ExperimentConfig, Semantics, positions::Positions, run_with};
    ///
    /// // Recording a short run: one row of 20 agents per recorded step.
    /// let mut cfg = ExperimentConfig::paper_collision();
    /// cfg.steps = 5;
    /// let mut p = Positions::new(cfg.agents());
    /// let out = run_with(&cfg, 0, Semantics::V022, |_, w| p.push_step(w.agents.iter().map(|a| a.pos)));
    /// assert_eq!((p.steps(), p.xy.len()), (out.steps as usize, 20 * out.steps as usize));
    /// ```
    pub fn push_step(&mut self, xy: impl IntoIterator<Item = [f32; 2]>) {
        self.xy.extend(xy);
    }
}

/// Writes `step,agent,x,y` with f32 values in shortest round-trip form.
///
/// ```
/// let mut p = navsim::positions::Positions::new(2);
/// p.push_step([[0.5, -1.0], [0.1, 2.0]]);
/// let mut out = Vec::new();
/// navsim::positions::write_csv(&mut out, &p)?;
/// assert_eq!(String::from_utf8(out).unwrap(), "step,agent,x,y\n0,0,0.5,-1\n0,1,0.1,2\n");
/// # Ok::<(), std::io::Error>(())
/// ```
pub fn write_csv<W: Write>(w: &mut W, p: &Positions) -> io::Result<()> {
    writeln!(w, "step,agent,x,y")?;
    for k in 0..p.steps() {
        for (a, xy) in p.step(k).iter().enumerate() {
            writeln!(w, "{k},{a},{},{}", xy[0], xy[1])?;
        }
    }
    Ok(())
}

/// Writes the compact binary format (see the module documentation).
///
/// ```
/// use navsim::positions::{MAGIC, Positions, read_compact, write_compact};
///
/// let mut p = Positions::new(2);
/// p.push_step([[0.5, -1.0], [0.1, 2.0]]);
/// let mut bytes = Vec::new();
/// write_compact(&mut bytes, &p)?;
/// assert_eq!((&bytes[..8], bytes.len()), (&MAGIC[..], 16 + 2 * 8));
/// assert_eq!(read_compact(&mut bytes.as_slice())?, p);
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn write_compact<W: Write>(w: &mut W, p: &Positions) -> io::Result<()> {
    w.write_all(MAGIC)?;
    w.write_all(&(p.agents as u32).to_le_bytes())?;
    w.write_all(&(p.steps() as u32).to_le_bytes())?;
    for xy in &p.xy {
        w.write_all(&xy[0].to_le_bytes())?;
        w.write_all(&xy[1].to_le_bytes())?;
    }
    Ok(())
}

/// Why [`read_compact`] rejected its input.
///
/// ```
/// use navsim::positions::{ReadError, read_compact};
///
/// assert!(matches!(read_compact(&mut &b"NAVPOS"[..]), Err(ReadError::TruncatedHeader)));
/// let foreign = *b"PK\x03\x04 not positions";
/// assert!(matches!(read_compact(&mut &foreign[..]), Err(ReadError::BadMagic)));
/// // Header: 1 agent, 1 step, so 8 data bytes are due; 4 are there.
/// let mut short = b"NAVPOS1\0".to_vec();
/// short.extend(1u32.to_le_bytes());
/// short.extend(1u32.to_le_bytes());
/// short.extend([0u8; 4]);
/// let e = read_compact(&mut short.as_slice()).unwrap_err();
/// assert!(matches!(e, ReadError::TruncatedData));
/// // As an io::Error it is invalid data.
/// assert_eq!(std::io::Error::from(e).kind(), std::io::ErrorKind::InvalidData);
/// ```
#[derive(Debug, thiserror::Error)]
pub enum ReadError {
    /// Fewer than the 16 header bytes (magic, agents, steps).
    #[error("truncated header")]
    TruncatedHeader,
    /// The first 8 bytes are not [`MAGIC`].
    #[error("not a navsim positions file (bad magic)")]
    BadMagic,
    /// `agents * steps * 8` does not fit in `usize`.
    #[error("size overflow")]
    SizeOverflow,
    /// Fewer data bytes than the header declares.
    #[error("truncated positions data")]
    TruncatedData,
    /// More bytes than the header declares; `offset` is the byte offset (from the start of the
    /// file) of the first byte after the declared data.
    #[error("unexpected bytes after the declared positions data, at byte {offset}")]
    TrailingBytes {
        /// Byte offset of the first extra byte: `16 + agents * steps * 8`.
        offset: u64,
    },
    /// The reader failed.
    #[error(transparent)]
    Io(#[from] io::Error),
}

impl From<ReadError> for io::Error {
    /// [`ReadError::Io`] unwrapped, every other variant as [`io::ErrorKind::InvalidData`].
    fn from(e: ReadError) -> Self {
        match e {
            ReadError::Io(e) => e,
            e => io::Error::new(io::ErrorKind::InvalidData, e),
        }
    }
}

/// Length of the compact header: magic, agents (u32), steps (u32).
const HEADER_LEN: usize = MAGIC.len() + 8;

/// Reads the compact binary format. Rejects a wrong magic, a truncated file, and any byte after
/// the declared data ([`ReadError::TrailingBytes`]); the reader is read to its end.
///
/// ```
/// use navsim::positions::{Positions, ReadError, read_compact, write_compact};
///
/// let mut p = Positions::new(1);
/// p.push_step([[1.0, 2.0]]);
/// let mut bytes = Vec::new();
/// write_compact(&mut bytes, &p)?;
/// assert_eq!(read_compact(&mut bytes.as_slice())?.step(0), &[[1.0, 2.0]]);
/// bytes.push(0);
/// assert!(matches!(
///     read_compact(&mut bytes.as_slice()),
///     Err(ReadError::TrailingBytes { offset: 24 })
/// ));
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn read_compact<R: Read>(r: &mut R) -> Result<Positions, ReadError> {
    let mut head = [0u8; HEADER_LEN];
    r.read_exact(&mut head)
        .map_err(|_| ReadError::TruncatedHeader)?;
    if &head[..8] != MAGIC {
        return Err(ReadError::BadMagic);
    }
    let agents = u32::from_le_bytes(head[8..12].try_into().expect("4 bytes")) as usize;
    let steps = u32::from_le_bytes(head[12..16].try_into().expect("4 bytes")) as usize;
    let len = agents
        .checked_mul(steps)
        .and_then(|n| n.checked_mul(8))
        .ok_or(ReadError::SizeOverflow)?;
    let mut buf = Vec::new();
    r.by_ref().take(len as u64).read_to_end(&mut buf)?;
    if buf.len() != len {
        return Err(ReadError::TruncatedData);
    }
    let mut extra = [0u8; 1];
    loop {
        match r.read(&mut extra) {
            Ok(0) => break,
            Ok(_) => {
                return Err(ReadError::TrailingBytes {
                    offset: HEADER_LEN as u64 + len as u64,
                });
            }
            Err(e) if e.kind() == io::ErrorKind::Interrupted => continue,
            Err(e) => return Err(e.into()),
        }
    }
    let xy = buf
        .chunks_exact(8)
        .map(|c| {
            [
                f32::from_le_bytes(c[..4].try_into().expect("4")),
                f32::from_le_bytes(c[4..].try_into().expect("4")),
            ]
        })
        .collect();
    Ok(Positions { agents, xy })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn two_steps() -> Positions {
        let mut p = Positions::new(2);
        p.push_step([[0.5, -1.25], [f32::MIN_POSITIVE, 3.0]]);
        p.push_step([[-0.0, 1e-7], [2.5, f32::MAX]]);
        p
    }

    fn compact(p: &Positions) -> Vec<u8> {
        let mut b = Vec::new();
        write_compact(&mut b, p).unwrap();
        b
    }

    #[test]
    fn compact_round_trips_bit_for_bit() {
        let p = two_steps();
        let b = compact(&p);
        assert_eq!(b.len(), HEADER_LEN + 2 * 2 * 8);
        let q = read_compact(&mut b.as_slice()).unwrap();
        assert_eq!((q.agents, q.steps()), (2, 2));
        let bits =
            |p: &Positions| -> Vec<[u32; 2]> { p.xy.iter().map(|v| v.map(f32::to_bits)).collect() };
        assert_eq!(bits(&q), bits(&p));
    }

    #[test]
    fn extra_bytes_after_the_data_are_rejected_with_their_offset() {
        let mut b = compact(&two_steps());
        b.extend_from_slice(&[0, 0, 0]);
        let e = read_compact(&mut b.as_slice()).unwrap_err();
        assert!(
            matches!(e, ReadError::TrailingBytes { offset: 48 }),
            "{e:?}"
        );
        assert!(e.to_string().contains("at byte 48"), "{e}");
        let io: io::Error = e.into();
        assert_eq!(io.kind(), io::ErrorKind::InvalidData);
    }

    #[test]
    fn a_header_only_file_of_zero_steps_reads() {
        let b = compact(&Positions::new(20));
        let p = read_compact(&mut b.as_slice()).unwrap();
        assert_eq!((p.agents, p.steps()), (20, 0));
        let mut b = b;
        b.push(7);
        let e = read_compact(&mut b.as_slice()).unwrap_err();
        assert!(
            matches!(e, ReadError::TrailingBytes { offset: 16 }),
            "{e:?}"
        );
    }

    #[test]
    fn truncated_or_foreign_input_is_rejected() {
        let b = compact(&two_steps());
        for (input, want) in [
            (&b[..10], "truncated header"),
            (&b[..b.len() - 1], "truncated positions data"),
            (&b"NAVPOS2\0\0\0\0\0\0\0\0\0"[..], "bad magic"),
        ] {
            let e = read_compact(&mut &input[..]).unwrap_err();
            assert!(e.to_string().contains(want), "{e} (want {want})");
        }
    }
}
