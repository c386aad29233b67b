//! Positions as a stream, for `toposafe monitor run`: CSV `step,agent,x,y` (a header line, then
//! one row per agent and step, steps in order from 0) or JSON lines `{"step": k, "agents":
//! [[x, y], ...]}`; the format is chosen by the first non-empty line. A malformed line is
//! reported with its number and skipped (or is an error with `strict`); a step out of order, a
//! missing step or a step with missing or repeated agents is an error naming the step.

use crate::error::{Error, Result};
use std::io::BufRead;

/// The longest line a stream may hold (bytes): a JSON step of ~10,000 agents.
pub const MAX_LINE: usize = 1 << 20;

/// Reads steps from `input` (named `name` in messages).
pub struct StepReader<R: BufRead> {
    input: R,
    name: String,
    strict: bool,
    line: usize,
    json: Option<bool>,
    /// The first JSON line, read to choose the format and not yet parsed.
    peeked: Option<String>,
    pending: Option<(u64, usize, [f64; 2])>,
    expected: u64,
    /// Messages about skipped lines (`line N: ...`), for the caller to show.
    pub skipped: Vec<String>,
}

impl<R: BufRead> StepReader<R> {
    /// A reader; `strict` makes a malformed line an error instead of a skipped one.
    pub fn new(input: R, name: &str, strict: bool) -> Self {
        StepReader {
            input,
            name: name.to_string(),
            strict,
            line: 0,
            json: None,
            peeked: None,
            pending: None,
            expected: 0,
            skipped: Vec::new(),
        }
    }

    fn read_line(&mut self) -> Result<Option<String>> {
        if let Some(l) = self.peeked.take() {
            return Ok(Some(l));
        }
        use std::io::Read;
        let mut bytes = Vec::new();
        // At most MAX_LINE bytes per line: a stream of one endless line is an error, not an
        // allocation that grows until the process is killed.
        let n = (&mut self.input)
            .take(MAX_LINE as u64 + 1)
            .read_until(b'\n', &mut bytes)
            .map_err(|e| Error::BadInput(format!("{}: cannot read: {e}", self.name)))?;
        if n == 0 {
            return Ok(None);
        }
        self.line += 1;
        if bytes.len() > MAX_LINE && bytes.last() != Some(&b'\n') {
            return Err(Error::BadInput(format!(
                "{}: line {}: longer than {MAX_LINE} bytes; expected one step (JSON) or one agent (CSV) per line",
                self.name, self.line
            )));
        }
        let s = String::from_utf8(bytes).map_err(|_| {
            Error::BadInput(format!("{}: line {}: not UTF-8", self.name, self.line))
        })?;
        Ok(Some(s.trim().to_string()))
    }

    fn malformed(&mut self, what: String) -> Result<()> {
        let msg = format!("{}: line {}: {what}", self.name, self.line);
        if self.strict {
            return Err(Error::BadInput(msg));
        }
        self.skipped.push(format!("{msg}; skipped"));
        Ok(())
    }

    fn check_step(&mut self, step: u64) -> Result<()> {
        if step != self.expected {
            return Err(Error::BadInput(format!(
                "{}: line {}: step {step}; expected step {} ({})",
                self.name,
                self.line,
                self.expected,
                if step < self.expected {
                    "out of order"
                } else {
                    "a step is missing"
                }
            )));
        }
        Ok(())
    }

    /// The next step's positions (agents in index order), None at the end of the input.
    pub fn next_step(&mut self) -> Result<Option<Vec<[f64; 2]>>> {
        loop {
            if self.json == Some(true) {
                return self.next_json();
            }
            if self.json == Some(false) {
                return self.next_csv();
            }
            let Some(l) = self.read_line()? else {
                return Ok(None);
            };
            if l.is_empty() {
                continue;
            }
            if l.starts_with('{') {
                self.json = Some(true);
                self.peeked = Some(l);
                continue;
            }
            if l.replace(' ', "") != "step,agent,x,y" {
                return Err(Error::BadInput(format!(
                    "{}: line {}: expected the CSV header `step,agent,x,y` or a JSON line {{\"step\": .., \"agents\": [[x, y], ..]}}",
                    self.name, self.line
                )));
            }
            self.json = Some(false);
        }
    }

    fn next_json(&mut self) -> Result<Option<Vec<[f64; 2]>>> {
        loop {
            let Some(l) = self.read_line()? else {
                return Ok(None);
            };
            if l.is_empty() {
                continue;
            }
            match self.parse_json_line(&l) {
                Ok(r) => return self.accept_json(r).map(Some),
                Err(what) => self.malformed(what)?,
            }
        }
    }

    fn accept_json(&mut self, (step, pts): (u64, Vec<[f64; 2]>)) -> Result<Vec<[f64; 2]>> {
        self.check_step(step)?;
        self.expected += 1;
        Ok(pts)
    }

    fn parse_json_line(&self, l: &str) -> std::result::Result<(u64, Vec<[f64; 2]>), String> {
        let v: serde_json::Value = serde_json::from_str(l).map_err(|e| format!("not JSON: {e}"))?;
        let step = v
            .get("step")
            .and_then(|s| s.as_u64())
            .ok_or("no integer `step`")?;
        let agents = v
            .get("agents")
            .and_then(|a| a.as_array())
            .ok_or("no `agents` array")?;
        agents
            .iter()
            .enumerate()
            .map(|(i, p)| match p.as_array().map(|a| a.as_slice()) {
                Some([x, y]) => match (x.as_f64(), y.as_f64()) {
                    (Some(x), Some(y)) => Ok([x, y]),
                    _ => Err(format!("agent {i}: expected [x, y] numbers")),
                },
                _ => Err(format!("agent {i}: expected [x, y]")),
            })
            .collect::<std::result::Result<Vec<_>, _>>()
            .map(|pts| (step, pts))
    }

    fn parse_csv_row(l: &str) -> std::result::Result<(u64, usize, [f64; 2]), String> {
        let f: Vec<&str> = l.split(',').map(str::trim).collect();
        if f.len() != 4 {
            return Err(format!("{} fields; expected 4 (step,agent,x,y)", f.len()));
        }
        let step = f[0]
            .parse()
            .map_err(|_| format!("step {:?}: not an integer", f[0]))?;
        let agent = f[1]
            .parse()
            .map_err(|_| format!("agent {:?}: not an integer", f[1]))?;
        let x: f64 = f[2]
            .parse()
            .map_err(|_| format!("x {:?}: not a number", f[2]))?;
        let y: f64 = f[3]
            .parse()
            .map_err(|_| format!("y {:?}: not a number", f[3]))?;
        Ok((step, agent, [x, y]))
    }

    fn next_csv(&mut self) -> Result<Option<Vec<[f64; 2]>>> {
        let mut rows: Vec<(usize, [f64; 2])> = Vec::new();
        if let Some((step, agent, xy)) = self.pending.take() {
            self.check_step(step)?;
            rows.push((agent, xy));
        }
        while let Some(l) = self.read_line()? {
            if l.is_empty() {
                continue;
            }
            let (step, agent, xy) = match Self::parse_csv_row(&l) {
                Ok(r) => r,
                Err(what) => {
                    self.malformed(what)?;
                    continue;
                }
            };
            if rows.is_empty() {
                self.check_step(step)?;
                rows.push((agent, xy));
            } else if step == self.expected {
                rows.push((agent, xy));
            } else if step == self.expected + 1 {
                self.pending = Some((step, agent, xy));
                break;
            } else {
                return Err(Error::BadInput(format!(
                    "{}: line {}: step {step} after step {}; expected step {} or {} ({})",
                    self.name,
                    self.line,
                    self.expected,
                    self.expected,
                    self.expected + 1,
                    if step < self.expected {
                        "out of order"
                    } else {
                        "a step is missing"
                    }
                )));
            }
        }
        if rows.is_empty() {
            return Ok(None);
        }
        rows.sort_by_key(|r| r.0);
        for (i, (a, _)) in rows.iter().enumerate() {
            if *a != i {
                return Err(Error::BadInput(format!(
                    "{}: step {}: agent {} {}; expected agents 0..{} once each",
                    self.name,
                    self.expected,
                    if *a < i { *a } else { i },
                    if *a < i { "repeated" } else { "missing" },
                    rows.len() - 1
                )));
            }
        }
        self.expected += 1;
        Ok(Some(rows.into_iter().map(|r| r.1).collect()))
    }
}
