//! The `.deriv` file format: a header naming the exponent's domain, then claims, each a chain of
//! equalities.
//!
//! ```text
//! # Phong, original (comments run from # to the end of the line)
//! n: real > -1
//! E = ∫_Ω cos^n θ dω
//!   = ∫_0^{2π} ∫_0^{π/2} cos^n θ sin θ dθ dφ
//!   = 2π I
//! I = ∫_0^{π/2} cos^n θ sin θ dθ
//!   = [−cos^(n+1) θ]_0^{π/2} − n I
//!   = 1/(n+1)
//! ```
//!
//! A line `NAME = expr` starts a claim; a line `= expr` continues the current one. Names of
//! claims may be used in any expression and stand for the claim's first expression.

use rug::Rational;

use super::syntax::{Ast, parse_expr};

/// The longest line accepted, in bytes.
pub const MAX_LINE: usize = 100_000;
/// The largest file accepted, in bytes.
pub const MAX_FILE: usize = 10 << 20;

/// The exponent's domain from the header.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Domain {
    /// `integer` or `real`.
    pub integer: bool,
    /// A lower bound and whether it is strict (`>`), if given.
    pub lower: Option<(Rational, bool)>,
}

impl Domain {
    /// Whether n lies in the domain.
    pub fn contains(&self, n: &Rational) -> bool {
        (!self.integer || *n.denom() == 1)
            && self
                .lower
                .as_ref()
                .is_none_or(|(l, strict)| if *strict { n > l } else { n >= l })
    }
}

/// One expression line.
#[derive(Clone, Debug)]
pub struct Line {
    /// 1-based line number.
    pub line: usize,
    /// 1-based column (characters) where the expression starts.
    pub column: usize,
    /// The expression's text.
    pub text: String,
    /// The parsed expression.
    pub ast: Ast,
}

/// A claim: its name and its chain of expressions.
#[derive(Clone, Debug)]
pub struct Claim {
    /// The name.
    pub name: String,
    /// The chain; each line after the first is claimed equal to the one before.
    pub lines: Vec<Line>,
}

/// A parsed file.
#[derive(Clone, Debug)]
pub struct DerivFile {
    /// The exponent's domain.
    pub domain: Domain,
    /// The claims in order.
    pub claims: Vec<Claim>,
}

/// An error at a position of a file.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
#[error("{line}:{column}: {message}")]
pub struct FileError {
    /// 1-based line (0 for the whole file).
    pub line: usize,
    /// 1-based column (0 for the whole line).
    pub column: usize,
    /// What is wrong and what was expected.
    pub message: String,
    /// The offending line's text, for the caret display.
    pub text: String,
}

fn strip_comment(s: &str) -> &str {
    s.split('#').next().unwrap_or("")
}

/// Parses a `.deriv` file from bytes.
///
/// # Errors
/// [`FileError`] for non-UTF-8 input, an oversized file or line, a missing or malformed header,
/// a continuation line before any claim, or an expression that does not parse.
pub fn parse_file(bytes: &[u8]) -> Result<DerivFile, FileError> {
    let whole = |message: String| FileError {
        line: 0,
        column: 0,
        message,
        text: String::new(),
    };
    if bytes.len() > MAX_FILE {
        return Err(whole(format!(
            "the file has {} bytes; at most {MAX_FILE} are accepted",
            bytes.len()
        )));
    }
    let text = std::str::from_utf8(bytes).map_err(|e| {
        let line = bytes[..e.valid_up_to()]
            .iter()
            .filter(|&&b| b == b'\n')
            .count()
            + 1;
        FileError {
            line,
            column: 0,
            message: format!("the file is not valid UTF-8 (at byte {})", e.valid_up_to()),
            text: String::new(),
        }
    })?;
    let mut domain = None;
    let mut claims: Vec<Claim> = Vec::new();
    for (i, raw) in text.lines().enumerate() {
        let line = i + 1;
        let at = |column: usize, message: String| FileError {
            line,
            column,
            message,
            text: raw.chars().take(200).collect(),
        };
        if raw.len() > MAX_LINE {
            return Err(at(
                0,
                format!(
                    "line {line} has {} bytes; at most {MAX_LINE} are accepted",
                    raw.len()
                ),
            ));
        }
        let body = strip_comment(raw);
        if body.trim().is_empty() {
            continue;
        }
        let indent = body.chars().take_while(|c| c.is_whitespace()).count();
        let trimmed = body.trim();
        if domain.is_none() {
            domain = Some(parse_header(trimmed).map_err(|m| at(indent + 1, m))?);
            continue;
        }
        // `= expr` or `NAME = expr`.
        let (name, rest, rest_col) = if let Some(r) = trimmed.strip_prefix('=') {
            (None, r, indent + 2)
        } else if let Some((lhs, r)) = trimmed.split_once('=') {
            let lhs = lhs.trim();
            if lhs.is_empty()
                || !lhs.chars().all(|c| c.is_alphanumeric() || c == '_')
                || lhs.chars().next().is_some_and(|c| c.is_ascii_digit())
            {
                return Err(at(
                    indent + 1,
                    format!("expected a claim name before '=', found '{lhs}'"),
                ));
            }
            let eq = trimmed.len() - r.len() - 1;
            (
                Some(lhs.to_string()),
                r,
                indent + 1 + trimmed[..eq].chars().count() + 1,
            )
        } else {
            return Err(at(
                indent + 1,
                "expected '= expression' or 'NAME = expression'".into(),
            ));
        };
        let lead = rest.chars().take_while(|c| c.is_whitespace()).count();
        let expr_text = rest.trim();
        let column = rest_col + lead;
        if expr_text.is_empty() {
            return Err(at(column, "expected an expression after '='".into()));
        }
        let ast = parse_expr(expr_text).map_err(|e| at(column + e.column - 1, e.message))?;
        let l = Line {
            line,
            column,
            text: expr_text.to_string(),
            ast,
        };
        match name {
            Some(n) => {
                if claims.iter().any(|c| c.name == n) {
                    return Err(at(
                        indent + 1,
                        format!("the claim '{n}' is already defined"),
                    ));
                }
                claims.push(Claim {
                    name: n,
                    lines: vec![l],
                });
            }
            None => match claims.last_mut() {
                Some(c) => c.lines.push(l),
                None => {
                    return Err(at(
                        indent + 1,
                        "a continuation '= …' before any claim: start with 'NAME = expression'"
                            .into(),
                    ));
                }
            },
        }
    }
    let domain = domain.ok_or_else(|| {
        whole(
            "no derivation found: expected a header such as 'n: real > -1' and at least one claim"
                .into(),
        )
    })?;
    if claims.is_empty() {
        return Err(whole(
            "no claims: after the header, write 'NAME = expression' and lines '= expression'"
                .into(),
        ));
    }
    Ok(DerivFile { domain, claims })
}

/// `n: integer`, `n: real`, optionally `>= a` or `> a`.
fn parse_header(s: &str) -> Result<Domain, String> {
    let bad =
        || format!("expected a header such as 'n: integer >= 0' or 'n: real > -1', found '{s}'");
    let (var, rest) = s.split_once(':').ok_or_else(bad)?;
    if var.trim() != "n" {
        return Err(format!(
            "the exponent must be called n, found '{}'",
            var.trim()
        ));
    }
    let mut words = rest.split_whitespace();
    let integer = match words.next() {
        Some("integer") => true,
        Some("real") => false,
        _ => return Err(bad()),
    };
    let lower = match (words.next(), words.next()) {
        (None, _) => None,
        (Some(op @ (">" | ">=" | "≥")), Some(v)) => {
            let v = v.replace('−', "-");
            let r: crate::lobe::Exponent = v.parse().map_err(|_| bad())?;
            Some((r.value().clone(), op == ">"))
        }
        _ => return Err(bad()),
    };
    if words.next().is_some() {
        return Err(bad());
    }
    Ok(Domain { integer, lower })
}
