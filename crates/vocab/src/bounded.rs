//! Bounds on what a reader of user input accepts, so that an endless or huge input (`/dev/zero`,
//! a pipe that never ends, a file larger than the memory) is refused with a message naming the
//! bound instead of growing a buffer until the allocation aborts the process.
//!
//! [`Bounded`] wraps any [`Read`]: it fails with [`std::io::ErrorKind::InvalidData`] once more
//! than `max_total` bytes have been read or, for text, once a line exceeds `max_line` bytes. Every
//! reader of a user's file (runs tables, splits, point clouds, positions, JSON, YAML) goes through
//! it, so the memory a read can take is bounded before anything is allocated.

use std::io::{self, Read};

/// The longest line a text table may have (1 MiB; a runs-table row is about 200 bytes).
pub const MAX_LINE_BYTES: u64 = 1 << 20;

/// Fallback input budget when the available memory is unknown (4 GiB).
const FALLBACK_BUDGET: u64 = 4 << 30;

/// The most bytes one input file may have: a quarter of the memory available now (Linux
/// `MemAvailable`), because a parsed table takes a few times its text; 4 GiB where it is unknown.
///
/// ```
/// assert!(vocab::bounded::input_budget() > 0);
/// ```
pub fn input_budget() -> u64 {
    available_memory().map_or(FALLBACK_BUDGET, |b| (b / 4).max(1 << 20))
}

/// Bytes of memory available now (Linux `MemAvailable`), if known.
///
/// ```
/// if let Some(bytes) = vocab::bounded::available_memory() {
///     assert!(bytes > 0);
/// }
/// ```
pub fn available_memory() -> Option<u64> {
    let text = std::fs::read_to_string("/proc/meminfo").ok()?;
    let line = text.lines().find(|l| l.starts_with("MemAvailable:"))?;
    let kib: u64 = line.split_whitespace().nth(1)?.parse().ok()?;
    Some(kib.saturating_mul(1024))
}

/// A reader that refuses more than `max_total` bytes and, for text, lines longer than
/// `max_line` bytes.
///
/// ```
/// use std::io::Read;
/// use vocab::bounded::Bounded;
/// let mut text = String::new();
/// Bounded::text(&b"a,b\n1,2\n"[..], 16, 1024).read_to_string(&mut text).unwrap();
/// assert_eq!(text, "a,b\n1,2\n");
/// // An endless line of zeros (like /dev/zero) stops at the line bound.
/// let err = Bounded::text(std::io::repeat(0), 16, 1024).read_to_end(&mut Vec::new()).unwrap_err();
/// assert_eq!(err.to_string(), "line 1 is longer than 16 bytes: not a text table");
/// // Any input stops at the size bound.
/// let err = Bounded::binary(std::io::repeat(7), 100).read_to_end(&mut Vec::new()).unwrap_err();
/// assert_eq!(err.to_string(), "more than 100 bytes, the most one input may have here");
/// ```
pub struct Bounded<R> {
    inner: R,
    max_line: Option<u64>,
    max_total: u64,
    default_total: bool,
    total: u64,
    line_len: u64,
    line: u64,
}

impl<R: Read> Bounded<R> {
    /// Text input: lines of at most `max_line` bytes, `max_total` bytes in all.
    ///
    /// ```
    /// use std::io::Read;
    /// use vocab::bounded::Bounded;
    /// let table = &b"ab\ncd\n"[..]; // two lines of 2 bytes, 6 bytes in all
    /// let mut text = String::new();
    /// Bounded::text(table, 2, 6).read_to_string(&mut text).unwrap();
    /// assert_eq!(text, "ab\ncd\n");
    /// // A 1-byte line bound refuses line 1; a 5-byte total refuses the 6 bytes.
    /// let err = Bounded::text(table, 1, 6).read_to_end(&mut Vec::new()).unwrap_err();
    /// assert_eq!(err.to_string(), "line 1 is longer than 1 bytes: not a text table");
    /// assert!(Bounded::text(table, 2, 5).read_to_end(&mut Vec::new()).is_err());
    /// ```
    pub fn text(inner: R, max_line: u64, max_total: u64) -> Self {
        Bounded {
            inner,
            max_line: Some(max_line),
            max_total,
            default_total: false,
            total: 0,
            line_len: 0,
            line: 1,
        }
    }

    /// Text input with the default bounds: [`MAX_LINE_BYTES`] and [`input_budget`].
    ///
    /// ```
    /// use std::io::Read;
    /// use vocab::bounded::Bounded;
    /// let mut text = String::new();
    /// Bounded::text_default(&b"seed,eta\n1,0.5\n"[..]).read_to_string(&mut text).unwrap();
    /// assert_eq!(text.lines().count(), 2);
    /// ```
    pub fn text_default(inner: R) -> Self {
        Bounded {
            default_total: true,
            ..Bounded::text(inner, MAX_LINE_BYTES, input_budget())
        }
    }

    /// Binary (or one-line) input: `max_total` bytes in all.
    ///
    /// ```
    /// use std::io::Read;
    /// use vocab::bounded::Bounded;
    /// // No line bound: 10 bytes without a newline pass a 10-byte bound, 11 do not.
    /// let mut out = Vec::new();
    /// Bounded::binary(&[b'x'; 10][..], 10).read_to_end(&mut out).unwrap();
    /// assert_eq!(out.len(), 10);
    /// assert!(Bounded::binary(&[b'x'; 11][..], 10).read_to_end(&mut Vec::new()).is_err());
    /// ```
    pub fn binary(inner: R, max_total: u64) -> Self {
        Bounded {
            inner,
            max_line: None,
            max_total,
            default_total: false,
            total: 0,
            line_len: 0,
            line: 1,
        }
    }

    /// Binary input with the default bound, [`input_budget`].
    ///
    /// ```
    /// use std::io::Read;
    /// use vocab::bounded::Bounded;
    /// let mut out = Vec::new();
    /// Bounded::binary_default(&[0u8, 1, 2][..]).read_to_end(&mut out).unwrap();
    /// assert_eq!(out, [0, 1, 2]);
    /// ```
    pub fn binary_default(inner: R) -> Self {
        Bounded {
            default_total: true,
            ..Bounded::binary(inner, input_budget())
        }
    }
}

impl<R: Read> Read for Bounded<R> {
    fn read(&mut self, buf: &mut [u8]) -> io::Result<usize> {
        let n = self.inner.read(buf)?;
        self.total += n as u64;
        if self.total > self.max_total {
            return Err(io::Error::new(
                io::ErrorKind::InvalidData,
                format!(
                    "more than {} bytes, the most one input may have here{}",
                    self.max_total,
                    if self.default_total {
                        " (a quarter of the available memory)"
                    } else {
                        ""
                    }
                ),
            ));
        }
        if let Some(max_line) = self.max_line {
            for &b in &buf[..n] {
                if b == b'\n' {
                    self.line += 1;
                    self.line_len = 0;
                } else {
                    self.line_len += 1;
                    if self.line_len > max_line {
                        return Err(io::Error::new(
                            io::ErrorKind::InvalidData,
                            format!(
                                "line {} is longer than {max_line} bytes: not a text table",
                                self.line
                            ),
                        ));
                    }
                }
            }
        }
        Ok(n)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn counts_lines_across_reads() {
        // Lines of 3, 5 and 2 bytes read one byte at a time: the 5-byte line (line 2) breaks a
        // 4-byte bound.
        struct OneByte<'a>(&'a [u8]);
        impl Read for OneByte<'_> {
            fn read(&mut self, buf: &mut [u8]) -> io::Result<usize> {
                let Some((&b, rest)) = self.0.split_first() else {
                    return Ok(0);
                };
                buf[0] = b;
                self.0 = rest;
                Ok(1)
            }
        }
        let err = Bounded::text(OneByte(b"abc\nabcde\nab\n"), 4, 100)
            .read_to_end(&mut Vec::new())
            .unwrap_err();
        assert_eq!(
            err.to_string(),
            "line 2 is longer than 4 bytes: not a text table"
        );
        let mut out = Vec::new();
        Bounded::text(OneByte(b"abc\nabcd\nab\n"), 4, 100)
            .read_to_end(&mut out)
            .unwrap();
        assert_eq!(out, b"abc\nabcd\nab\n");
    }

    #[test]
    fn total_bound_is_inclusive() {
        let mut out = Vec::new();
        Bounded::binary(&[1u8; 10][..], 10)
            .read_to_end(&mut out)
            .unwrap();
        assert_eq!(out.len(), 10);
        assert!(
            Bounded::binary(&[1u8; 11][..], 10)
                .read_to_end(&mut Vec::new())
                .is_err()
        );
    }
}
