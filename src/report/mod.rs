//! Text rendering of reports (JSON comes from their `Serialize` impls).

#[cfg(feature = "charts")]
pub mod bundle;
#[cfg(feature = "charts")]
pub mod chart;
pub mod command_table;
pub mod compensation;
pub mod derivation_layout;
mod error;
pub mod files;
pub mod lean;
pub mod math_box;
pub mod shader;
#[cfg(feature = "docs")]
pub mod site;
pub mod studies;
pub mod typeset;

use std::fmt::Write;

use crate::derivation::check::{ChainReport, StepReport, Strength};
use crate::verify::{Check, Report};

pub use error::{Error, Result};

/// Any report as one pretty-printed JSON document with a final newline (`--json`).
pub fn json_pretty<T: serde::Serialize + ?Sized>(v: &T) -> String {
    serde_json::to_string_pretty(v).expect("reports are plain data and serialize") + "\n"
}

/// An exponent in JSON: as typed (the exact value) and as the nearest double, so that a reader
/// can take either (see docs/json.md).
#[derive(Clone, Debug, serde::Serialize)]
pub struct JsonExponent {
    /// The exponent as typed: exact (`"1/3"`, `"2.5e-3"`).
    pub n: String,
    /// The nearest double.
    pub n_value: f64,
}

impl JsonExponent {
    /// The exponent `typed`, whose exact value is `value`.
    pub fn new(typed: &str, value: &rug::Rational) -> Self {
        JsonExponent {
            n: typed.trim().to_string(),
            n_value: rug::Float::with_val(53, value).to_f64(),
        }
    }
}

/// `factor --json`: one value of F(n) or E(n), to `digits` significant digits (correctly
/// rounded), with the exact form when it was asked for.
#[derive(Clone, Debug, serde::Serialize)]
pub struct FactorValue {
    /// The lobe.
    pub lobe: crate::lobe::Lobe,
    /// The exponent.
    #[serde(flatten)]
    pub n: JsonExponent,
    /// `"factor"` (F(n)) or `"energy"` (E(n)).
    pub quantity: &'static str,
    /// Significant digits of `value`.
    pub digits: u64,
    /// The value, correctly rounded.
    pub value: String,
    /// The exact value (integer n): `a + b√2` times π or 1/π, or with ln 2.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub exact: Option<String>,
}

/// `albedo LOBE --n N --json`: the directional energy at each light angle, with the lobe, the
/// exponent and the digit count it was computed to.
#[derive(Clone, Debug, serde::Serialize)]
pub struct AlbedoDocument<'a> {
    /// The lobe.
    pub lobe: crate::lobe::Lobe,
    /// The exponent.
    #[serde(flatten)]
    pub n: JsonExponent,
    /// Significant digits of each value, correctly rounded.
    pub digits: u64,
    /// One row per light angle.
    pub rows: &'a [crate::albedo::Row],
}

/// How many failures per lobe the text table lists.
pub const MAX_LISTED_FAILURES: usize = 5;

fn check_name(c: Check) -> &'static str {
    match c {
        Check::Routes => "derived closed form = direct integration",
        Check::Binomial => "binomial expansion = direct integration",
        Check::Divergence => "both routes agree on divergence",
        Check::EnergyDigits => "E digits: printed and route (a) = direct integral",
        Check::FactorDigits => "F digits: printed and route (a) = direct integral",
    }
}

/// One certificate's verdict, by file.
pub type CertifyRow = (
    String,
    Result<crate::certificate::Accepted, crate::certificate::CertificateError>,
);

/// `certify`'s verdicts, one line per file.
pub fn certify_text(rows: &[CertifyRow]) -> String {
    let mut s = String::new();
    for (file, v) in rows {
        let _ = match v {
            Ok(a) => writeln!(
                s,
                "{file}: accepted: {} steps, {} integrals and brackets re-derived{}",
                a.steps,
                a.facts,
                if a.uncertified > 0 {
                    format!(
                        "; {} proved steps not carried by the certificate",
                        a.uncertified
                    )
                } else {
                    String::new()
                }
            ),
            Err(e) => writeln!(s, "{file}: REJECTED: {e}"),
        };
    }
    s
}

/// `certify --json`: one object per file.
pub fn certify_json(rows: &[CertifyRow]) -> String {
    use crate::certificate::CertificateError;
    let v: Vec<serde_json::Value> = rows
        .iter()
        .map(|(file, v)| match v {
            Ok(a) => serde_json::json!({
                "file": file, "accepted": true, "steps": a.steps, "facts": a.facts,
                "uncertified": a.uncertified,
            }),
            Err(CertificateError::Rejected { step, fact, reason }) => serde_json::json!({
                "file": file, "accepted": false, "step": step, "fact": fact, "reason": reason,
            }),
            Err(e) => serde_json::json!({
                "file": file, "accepted": false, "reason": e.to_string(),
            }),
        })
        .collect();
    json_pretty(&v)
}

/// The `verify` table, failures and summary line.
pub fn verify_text(r: &Report) -> String {
    let mut s = String::new();
    let _ = writeln!(
        s,
        "{:<18} {:>13} {:>7} {:>7} {:>7} {:>6} {:>9}  symbolic (derivation)",
        "lobe", "n", "skipped", "checks", "passed", "failed", "time"
    );
    for l in &r.lobes {
        let _ = writeln!(
            s,
            "{:<18} {:>13} {:>7} {:>7} {:>7} {:>6} {:>7.3} s  {}",
            l.lobe.name(),
            format!("{}..={}", l.start, l.end),
            l.skipped,
            l.checks,
            l.passed,
            l.failures.len(),
            l.seconds,
            if l.certified {
                format!("{}, certified", l.symbolic)
            } else {
                l.symbolic.clone()
            }
        );
    }
    for l in r.lobes.iter().filter(|l| !l.certified) {
        let _ = writeln!(
            s,
            "FAILED {}: the certificate of its derivation: {}",
            l.lobe, l.certificate
        );
    }
    for l in &r.lobes {
        for f in l.failures.iter().take(MAX_LISTED_FAILURES) {
            let _ = writeln!(s, "FAILED {} n = {}: {}", f.lobe, f.n, check_name(f.check));
            let _ = writeln!(s, "    expected {}", f.expected);
            let _ = writeln!(s, "    got      {}", f.got);
        }
        if l.failures.len() > MAX_LISTED_FAILURES {
            let _ = writeln!(
                s,
                "    … and {} more failures for {}",
                l.failures.len() - MAX_LISTED_FAILURES,
                l.lobe
            );
        }
    }
    let total: f64 = r.lobes.iter().map(|l| l.seconds).sum();
    if r.passed() {
        let _ = writeln!(
            s,
            "all {} checks passed: derivations symbolic and certified (column), routes {} in the range, digits correctly rounded to {}, in {:.3} s",
            r.checks(),
            r.strength,
            r.digits,
            total
        );
    } else {
        let _ = writeln!(
            s,
            "{} of {} checks FAILED in {:.3} s",
            r.failed(),
            r.checks(),
            total
        );
    }
    s
}

fn checks_line(st: &StepReport, exact_range: (i64, i64)) -> String {
    let mut parts = vec![st.verdict()];
    if st.exact_checked > 0 || !st.not_applicable.is_empty() {
        let mut e = format!(
            "exact at {} integers in {}..={}",
            st.exact_checked, exact_range.0, exact_range.1
        );
        if !st.not_applicable.is_empty() {
            let list: Vec<String> = st.not_applicable.iter().map(i64::to_string).collect();
            e.push_str(&format!(" (not applicable at {})", list.join(", ")));
        }
        parts.push(e);
    }
    if st.numeric_checked > 0 {
        parts.push(format!("numeric at {} real n", st.numeric_checked));
    }
    parts.join("; ")
}

fn mark(st: &StepReport) -> &'static str {
    match (st.holds, st.strength) {
        (false, _) => "✗",
        (true, Strength::Unchecked) => " ",
        _ => "✓",
    }
}

/// `derive` as plain text: one step per line, then its rule and verdict.
pub fn derive_text(r: &ChainReport, exact_range: (i64, i64), at: Option<i64>) -> String {
    let mut s = String::new();
    let _ = writeln!(
        s,
        "{}: energy E(n) at L = N and normalization factor F(n) = 1/E(n)\n",
        r.lobe
    );
    let mut prev_subject = "";
    for st in &r.steps {
        let lhs = if st.subject == prev_subject {
            " ".repeat(st.subject.chars().count())
        } else {
            st.subject.clone()
        };
        prev_subject = &st.subject;
        let _ = writeln!(s, "{:>2} {} {lhs} = {}", st.number, mark(st), st.expr);
        let rule = if st.note.is_empty() {
            st.rule.describe().to_string()
        } else {
            format!("{}: {}", st.rule.describe(), st.note)
        };
        let _ = writeln!(s, "       {rule}");
        let _ = writeln!(s, "       {}", checks_line(st, exact_range));
        if let (Some(n), Some(v)) = (at, &st.value_at) {
            let _ = writeln!(s, "       at n = {n}: {v}");
        }
    }
    match (r.first_failure, &r.factor) {
        (Some(k), _) => {
            let st = &r.steps[k - 1];
            let _ = writeln!(
                s,
                "\nerror: step {k} is false ({}): {}",
                st.rule.describe(),
                st.verdict()
            );
        }
        (None, Some(f)) => {
            let _ = writeln!(s, "\nF(n) = {f}    ({})", r.symbolic_summary());
        }
        (None, None) => {}
    }
    s
}

/// `derive` as Markdown with GitHub math: the derivation as one aligned display
/// ([`derivation_layout`]).
pub fn derive_markdown(r: &ChainReport, exact_range: (i64, i64), at: Option<i64>) -> String {
    derive_markdown_with(r, exact_range, at, &mut math_box::MathMap::new())
}

/// [`derive_markdown`], recording every formula's box in `math` (for the HTML backend).
pub fn derive_markdown_with(
    r: &ChainReport,
    exact_range: (i64, i64),
    at: Option<i64>,
    math: &mut math_box::MathMap,
) -> String {
    let l = derivation_layout::layout(r, exact_range, at);
    format!(
        "# Derivation: `{}`\n\n{}",
        r.lobe,
        derivation_layout::markdown(&l, math)
    )
}

/// `derive` as a standalone LaTeX document: the derivation as one `align*` with the rules as
/// tags ([`derivation_layout`]).
pub fn derive_latex(r: &ChainReport, exact_range: (i64, i64), at: Option<i64>) -> String {
    let l = derivation_layout::layout(r, exact_range, at);
    format!(
        "\\documentclass{{article}}\n\\usepackage{{amsmath,amssymb}}\n\\begin{{document}}\n\
         \\section*{{Derivation: \\texttt{{{}}}}}\n{}\\end{{document}}\n",
        r.lobe,
        derivation_layout::latex(&l)
    )
}

/// The plural-aware count: "1 step", "2 steps".
fn count(n: usize, one: &str, many: &str) -> String {
    if n == 1 {
        format!("1 {one}")
    } else {
        format!("{n} {many}")
    }
}

/// A source line with a caret span under it, indented like a compiler's.
fn caret_block(s: &mut String, src_lines: &[&str], line: usize, column: usize, width: usize) {
    let w = line.to_string().len();
    let src = src_lines.get(line.wrapping_sub(1)).copied().unwrap_or("");
    let _ = writeln!(s, "{:w$} |", "");
    let _ = writeln!(s, "{line} | {src}");
    let _ = writeln!(
        s,
        "{:w$} | {}{}",
        "",
        " ".repeat(column.saturating_sub(1)),
        "^".repeat(width.clamp(1, 200))
    );
}

/// The checker's report on one file: each line with its verdict, then each failure like a
/// compiler error (position, the source line, a caret, the witness or the reason), each region
/// that was not read with its reason, then a summary — steps, displays found, read, checked and
/// skipped — with the seed that reproduces the numeric points.
pub fn check_text(
    r: &crate::derivation::user::FileReport,
    sources: &str,
    skip_unreadable: bool,
) -> String {
    use crate::derivation::user::Verdict;
    let mut s = String::new();
    if let Some(e) = &r.error {
        let _ = writeln!(s, "{}: cannot be read: {e}", r.path);
        return s;
    }
    let src_lines: Vec<&str> = sources.lines().collect();
    let steps = r.lines.iter().filter(|l| l.verdict.is_step()).count();
    for l in &r.lines {
        let first = l.verdict == Verdict::Definition;
        let lhs = if first {
            format!("{} =", l.claim)
        } else if let Verdict::NotEquality { relation, .. } = &l.verdict {
            format!("  {relation}")
        } else {
            "  =".into()
        };
        let verdict = match &l.verdict {
            Verdict::Definition => "definition".to_string(),
            Verdict::Holds { detail, .. } => format!("✓ {detail}"),
            Verdict::False { .. } => "✗ FALSE".to_string(),
            Verdict::Undecided { .. } => "? not decided".to_string(),
            Verdict::NotEquality { .. } => "· not an equality, not checked".to_string(),
            Verdict::Equation {
                unknown, solved_at, ..
            } => format!("· an equation for {unknown}: solved at line {solved_at}"),
            Verdict::Alias { name } => format!("· names the value {name}"),
        };
        let text: String = l.text.chars().take(70).collect();
        let _ = writeln!(
            s,
            "{:>4}:{:<3} {lhs} {text:<70}  {verdict}",
            l.line, l.column
        );
    }
    for u in &r.unread {
        if u.line > 0 {
            let _ = writeln!(s, "{:>4}:{:<3} ? not read: {}", u.line, u.column, u.reason);
        }
    }
    for m in &r.measures {
        let _ = writeln!(s, "{:>4}:{:<3} · measure: {}", m.line, m.column, m.reason);
    }
    let mut failures = 0;
    let mut prev_line: Option<usize> = None;
    for (i, l) in r.lines.iter().enumerate() {
        let before = prev_line;
        prev_line = Some(l.line);
        let (kind, what, note) = match &l.verdict {
            Verdict::False { against, witness } => {
                failures += 1;
                let what = if Some(*against) == before || failures == 1 {
                    "this step does not hold".to_string()
                } else {
                    format!(
                        "this step does not hold against line {against}, the last line that held"
                    )
                };
                let before_is = if Some(*against) == before {
                    "the line before is".to_string()
                } else {
                    format!("line {against} is")
                };
                let note = match witness {
                    Some(w) => format!(
                        "at n = {}: {before_is} {}, this line is {}",
                        w.n, w.lhs, w.rhs
                    ),
                    None => "the two sides differ as functions of n".into(),
                };
                (if failures == 1 { "error" } else { "note" }, what, note)
            }
            Verdict::Undecided { reason, .. } => {
                failures += 1;
                (
                    if failures == 1 { "error" } else { "note" },
                    "this step could not be decided".to_string(),
                    reason.clone(),
                )
            }
            Verdict::Holds { against, .. }
                if i > 0
                    && Some(*against) != before
                    && r.lines[i - 1].claim == l.claim
                    && !r.lines[i - 1].verdict.holds() =>
            {
                let _ = writeln!(
                    s,
                    "{}:{}:{}: note: holds again against line {against}, the last line that held",
                    r.path, l.line, l.column
                );
                continue;
            }
            _ => continue,
        };
        let _ = writeln!(s, "{}:{}:{}: {kind}: {what}", r.path, l.line, l.column);
        caret_block(&mut s, &src_lines, l.line, l.column, l.text.chars().count());
        let w = l.line.to_string().len();
        let _ = writeln!(s, "{:w$} = {note}", "");
    }
    for u in &r.unread {
        let kind = if skip_unreadable { "note" } else { "error" };
        if u.line == 0 {
            let _ = writeln!(s, "{}: {kind}: {}", r.path, u.reason);
            continue;
        }
        let _ = writeln!(
            s,
            "{}:{}:{}: {kind}: not read: {}",
            r.path, u.line, u.column, u.reason
        );
        caret_block(&mut s, &src_lines, u.line, u.column, 1);
    }
    let numeric_used = r.lines.iter().any(|l| l.report.numeric_checked > 0);
    let seed = if numeric_used {
        format!(" (numeric points from --seed {})", r.seed)
    } else {
        String::new()
    };
    let d = &r.displays;
    // A plain file is one display: the count says something only about documents with several.
    let plain = d.found <= 1 && d.not_read + d.no_claim == 0;
    let displays = if plain {
        String::new()
    } else {
        format!(
            "; displays: {} found, {} read, {} checked, {} skipped{}",
            d.found,
            d.read,
            r.displays_checked,
            d.not_read + d.no_claim,
            if d.not_read > 0 {
                format!(" ({} not read)", d.not_read)
            } else {
                String::new()
            }
        )
    };
    let unequal = r
        .lines
        .iter()
        .filter(|l| matches!(l.verdict, Verdict::NotEquality { .. }))
        .count();
    let unequal = if unequal > 0 {
        format!(
            ", {} not checked",
            count(
                unequal,
                "relation that is not an equality",
                "relations that are not equalities"
            )
        )
    } else {
        String::new()
    };
    let head = if r.holds {
        match steps {
            0 => "no step to check".to_string(),
            1 => "the 1 step holds".to_string(),
            n => format!("all {n} steps hold"),
        }
    } else {
        format!(
            "{} of {} {}",
            failures,
            count(steps, "step", "steps"),
            if failures == 1 {
                "does not hold"
            } else {
                "do not hold"
            }
        )
    };
    let unread = match r.unread.len() {
        0 => String::new(),
        n => format!(
            "; {} not read{}",
            count(n, "region", "regions"),
            if skip_unreadable { " (skipped)" } else { "" }
        ),
    };
    let _ = writeln!(s, "{}: {head}{unequal}{unread}{displays}{seed}", r.path);
    s
}

/// A derivation document that cannot be parsed, as the user sees it: `file:line:col: message`,
/// the line, and a caret under the offending character.
pub fn document_error_text(path: &str, source: &crate::derivation::document::FileError) -> String {
    if source.line == 0 {
        return format!("{path}: {}", source.message);
    }
    let mut s = format!(
        "{path}:{}:{}: {}",
        source.line, source.column, source.message
    );
    if !source.text.is_empty() && source.column > 0 {
        let w = source.line.to_string().len();
        let _ = write!(
            s,
            "\n{:w$} |\n{} | {}\n{:w$} | {}^",
            "",
            source.line,
            source.text,
            "",
            " ".repeat(source.column - 1)
        );
    }
    s
}
