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

/// Magic header of the compact format.
pub const MAGIC: &[u8; 8] = b"NAVPOS1\0";

/// Positions of one run: `steps` rows of `agents` (x, y) pairs, metres.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Positions {
    pub agents: usize,
    /// row-major: step, agent
    pub xy: Vec<[f32; 2]>,
}

impl Positions {
    pub fn new(agents: usize) -> Self {
        Self {
            agents,
            xy: Vec::new(),
        }
    }
    pub fn steps(&self) -> usize {
        self.xy.len().checked_div(self.agents).unwrap_or(0)
    }
    /// Positions of one step.
    pub fn step(&self, k: usize) -> &[[f32; 2]] {
        &self.xy[k * self.agents..(k + 1) * self.agents]
    }
    pub fn push_step(&mut self, xy: impl IntoIterator<Item = [f32; 2]>) {
        self.xy.extend(xy);
    }
}

/// Writes `step,agent,x,y` with f32 values in shortest round-trip form.
pub fn write_csv<W: Write>(w: &mut W, p: &Positions) -> io::Result<()> {
    writeln!(w, "step,agent,x,y")?;
    for k in 0..p.steps() {
        for (a, xy) in p.step(k).iter().enumerate() {
            writeln!(w, "{k},{a},{},{}", xy[0], xy[1])?;
        }
    }
    Ok(())
}

/// Writes the compact binary format.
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

/// Reads the compact binary format; `InvalidData` on a wrong magic or a truncated file.
pub fn read_compact<R: Read>(r: &mut R) -> io::Result<Positions> {
    let mut head = [0u8; 16];
    r.read_exact(&mut head)
        .map_err(|_| io::Error::new(io::ErrorKind::InvalidData, "truncated header"))?;
    if &head[..8] != MAGIC {
        return Err(io::Error::new(
            io::ErrorKind::InvalidData,
            "not a navsim positions file (bad magic)",
        ));
    }
    let agents = u32::from_le_bytes(head[8..12].try_into().expect("4 bytes")) as usize;
    let steps = u32::from_le_bytes(head[12..16].try_into().expect("4 bytes")) as usize;
    let len = agents
        .checked_mul(steps)
        .and_then(|n| n.checked_mul(8))
        .ok_or_else(|| io::Error::new(io::ErrorKind::InvalidData, "size overflow"))?;
    let mut buf = Vec::new();
    r.take(len as u64).read_to_end(&mut buf)?;
    if buf.len() != len {
        return Err(io::Error::new(
            io::ErrorKind::InvalidData,
            "truncated positions data",
        ));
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
