//! Parsing rules from text: `name <= v`, `name > v`, intervals `a < name <= b`, joined by `and`
//! (any case) or `∧`. `≤` is accepted for `<=`. The optional prefix `IF` and a trailing
//! `THEN ...` (skope-rules' rule files) are ignored. `true` is the empty rule.

use super::condition::{Condition, Op};
use super::error::RuleError;
use super::rule::Rule;

impl Rule {
    /// Parses `text` against the feature names (column i has name `names[i]`).
    ///
    /// ```
    /// use rules::Rule;
    /// let names = ["x", "y"];
    /// // skope-rules' `IF ... THEN ...` and an interval term are accepted.
    /// let rule = Rule::parse("IF 0.5 < x <= 1.5 and y <= 2 THEN safe", &names).unwrap();
    /// assert_eq!(rule.to_string(), "x <= 1.5 and x > 0.5 and y <= 2.0");
    /// assert!(Rule::parse("true", &names).unwrap().is_empty());
    /// assert!(Rule::parse("x >= 1", &names).is_err()); // only <= and >
    /// assert_eq!(
    ///     Rule::parse("x > inf", &names).unwrap_err().to_string(),
    ///     "threshold of `x` must be a finite number, got inf"
    /// );
    /// ```
    pub fn parse<S: AsRef<str>>(text: &str, names: &[S]) -> Result<Rule, RuleError> {
        let mut body = text.trim();
        if let Some(rest) = body.strip_prefix("IF ") {
            body = rest.trim();
        }
        if let Some(pos) = body.find(" THEN") {
            body = body[..pos].trim();
        }
        let normalised = body.replace('≤', "<=").replace('∧', " and ");
        if normalised.trim().eq_ignore_ascii_case("true") {
            return Ok(Rule::always());
        }
        let mut conditions = Vec::new();
        for term in split_and(&normalised) {
            conditions.extend(parse_term(term.trim(), text, names)?);
        }
        Ok(Rule::new(conditions))
    }

    /// Parses one line of a skope-rules rule file as the paper shipped them
    /// (`RULE k: IF … THEN …, COVERING: c, ERROR: e`): the `RULE k: ` prefix and the trailing
    /// `, COVERING…` statistics are dropped and the rest goes to [`Rule::parse`]. A line without
    /// the prefix is read as a rule as it stands.
    ///
    /// ```
    /// use rules::Rule;
    /// let names = ["meanEntropy", "medianEntropy"];
    /// let line = "RULE 2: IF medianEntropy <= 2.65 THEN output = 1, COVERING: 0.49, ERROR: 0.02";
    /// let rule = Rule::parse_skope_line(line, &names).unwrap();
    /// assert_eq!(rule.to_string(), "medianEntropy <= 2.65");
    /// // A bare rule is the same as Rule::parse.
    /// let bare = Rule::parse_skope_line("meanEntropy > 2.68", &names).unwrap();
    /// assert_eq!(bare, Rule::parse("meanEntropy > 2.68", &names).unwrap());
    /// ```
    pub fn parse_skope_line<S: AsRef<str>>(line: &str, names: &[S]) -> Result<Rule, RuleError> {
        let line = line.trim();
        let body = match line.strip_prefix("RULE ") {
            Some(rest) => rest.split_once(": ").map(|(_, b)| b).unwrap_or(rest),
            None => line,
        };
        let body = body.split(", COVERING").next().unwrap_or(body);
        Rule::parse(body, names)
    }
}

fn split_and(s: &str) -> Vec<&str> {
    let mut out = Vec::new();
    let mut rest = s;
    loop {
        let lower = rest.to_ascii_lowercase();
        match lower.find(" and ") {
            Some(p) => {
                out.push(&rest[..p]);
                rest = &rest[p + 5..];
            }
            None => {
                out.push(rest);
                return out;
            }
        }
    }
}

fn bad(term: &str, rule: &str, expected: &'static str) -> RuleError {
    RuleError::BadTerm {
        term: term.to_string(),
        rule: rule.to_string(),
        expected,
    }
}

const EXPECTED: &str = "expected `name <= value`, `name > value` or `low < name <= high`";

fn parse_term<S: AsRef<str>>(
    term: &str,
    rule: &str,
    names: &[S],
) -> Result<Vec<Condition>, RuleError> {
    let tokens: Vec<&str> = term.split_whitespace().collect();
    match tokens.as_slice() {
        [name, op, value] => {
            let op = match *op {
                "<=" => Op::Le,
                ">" => Op::Gt,
                _ => return Err(bad(term, rule, EXPECTED)),
            };
            Ok(vec![condition(name, op, value, term, rule, names)?])
        }
        [low, "<", name, "<=", high] => Ok(vec![
            condition(name, Op::Gt, low, term, rule, names)?,
            condition(name, Op::Le, high, term, rule, names)?,
        ]),
        _ => Err(bad(term, rule, EXPECTED)),
    }
}

fn condition<S: AsRef<str>>(
    name: &str,
    op: Op,
    value: &str,
    term: &str,
    rule: &str,
    names: &[S],
) -> Result<Condition, RuleError> {
    let feature = names
        .iter()
        .position(|n| n.as_ref() == name)
        .ok_or_else(|| RuleError::UnknownFeature {
            name: name.to_string(),
            rule: rule.to_string(),
            known: names
                .iter()
                .map(|n| n.as_ref())
                .collect::<Vec<_>>()
                .join(", "),
        })?;
    let threshold: f64 = value
        .parse()
        .map_err(|_| bad(term, rule, "the threshold must be a number"))?;
    if !threshold.is_finite() {
        return Err(RuleError::NonFiniteThreshold {
            name: name.to_string(),
            value: threshold,
        });
    }
    Ok(Condition::new(feature, name, op, threshold))
}
