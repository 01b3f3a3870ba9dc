//! A checked derivation laid out as a paper sets it: one aligned display whose right-hand column
//! gives each step's rule, what was verified stated once for the whole chain (with a note only on
//! a step that was verified differently), the rules' details in one sentence after the display,
//! and the result as the display's last line — once. Built once from the checked chain as typed
//! boxes and prose, then written as LaTeX (`align*` with `\tag*`), as Markdown with GitHub math
//! (one `aligned` display) and, through the Markdown's formula map, as MathML.

use super::math_box::{AlignedRow, MathBox, MathMap, Op, Prose, record};
use super::typeset::{fact_prose, n_relation, rule_formula, rule_prose, text_box};
use crate::derivation::Rule;
use crate::derivation::check::{ChainReport, StepReport, Strength};

/// A derivation ready to be written in any format.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Layout {
    /// What the definition's note says of the lobe, as a sentence (may be empty).
    pub lead: Prose,
    /// The display's rows.
    pub rows: Vec<AlignedRow>,
    /// The rules' details too long for the column (`by parts: f = t, …`).
    pub details: Prose,
    /// What was verified, once for the chain.
    pub certificate: Prose,
}

/// A note longer than this many characters goes after the display, not into the column.
const COLUMN_CHARS: usize = 24;

fn chars(p: &Prose) -> usize {
    // A formula counts its LaTeX over two: roughly its printed width in characters.
    p.0.iter()
        .map(|i| match i {
            super::math_box::Inline::Text(t) => t.chars().count(),
            super::math_box::Inline::Math(m) => super::math_box::latex(m).chars().count() / 2,
        })
        .sum()
}

/// `n`, `n > −1`, `n ≠ −2, −4` as formulas.
fn n() -> MathBox {
    MathBox::letter("n")
}

/// The mark of a false step: ✗, `\times` in LaTeX.
fn false_mark() -> Prose {
    let mut p = Prose::default();
    p.push_math(MathBox::Ident {
        tex: "\\times".into(),
        text: "\u{2717}".into(),
    });
    p
}

/// The conditions a step was proved under: `n > −1`, `n ≠ −2, −4`, or all n.
fn conditions(st: &StepReport) -> Prose {
    domain_prose(st.lower_bound.as_deref(), &st.excluded)
}

/// How a step was verified, as the certificate compares them.
fn kind(st: &StepReport) -> (Strength, Prose, bool) {
    let conds = if st.strength == Strength::Symbolic {
        conditions(st)
    } else {
        Prose::default()
    };
    (st.strength, conds, st.numeric_checked > 0)
}

/// Lays the chain out. `exact_range` is the range of the exact check; `at` adds each step's
/// exact value at that integer n to its note.
pub fn layout(r: &ChainReport, exact_range: (i64, i64), at: Option<i64>) -> Layout {
    let verified: Vec<&StepReport> = r
        .steps
        .iter()
        .filter(|s| s.holds && s.strength != Strength::Unchecked)
        .collect();
    // The way most steps were verified is the chain's; the others are noted where they stand.
    let mut kinds: Vec<((Strength, Prose, bool), usize)> = Vec::new();
    for s in &verified {
        let k = kind(s);
        match kinds.iter_mut().find(|(x, _)| *x == k) {
            Some((_, c)) => *c += 1,
            None => kinds.push((k, 1)),
        }
    }
    let typical = kinds.iter().max_by_key(|(_, c)| *c).map(|(k, _)| k.clone());

    let mut lead = Prose::default();
    let mut details = Prose::default();
    let mut rows = Vec::new();
    let mut prev_subject = "";
    for (i, st) in r.steps.iter().enumerate() {
        // Two simplifications in a row show only the second: both are checked, so the chain
        // through the first is proved, and the reader sees the simplified form.
        let next = r.steps.get(i + 1);
        if st.rule == Rule::Simplify
            && st.holds
            && next.is_some_and(|n| n.rule == Rule::Simplify && n.holds && n.subject == st.subject)
        {
            continue;
        }
        let lhs = (st.subject != prev_subject).then(|| text_box(&st.subject));
        prev_subject = &st.subject;
        let mut note = rule_prose(st.rule);
        // The rule's identity, then the step's own note.
        let mut detail = Prose::default();
        if let Some(f) = rule_formula(st.rule) {
            detail.push_math(f);
        }
        for f in &st.facts {
            if !detail.is_empty() {
                detail.push_text(", ");
            }
            detail.extend(fact_prose(f));
        }
        if !detail.is_empty() {
            match st.rule {
                Rule::Definition => {
                    lead = detail;
                    note = Prose::default();
                }
                Rule::Simplify => note = detail,
                _ if chars(&detail) + chars(&note) <= COLUMN_CHARS => {
                    note.push_text(", ");
                    note.extend(detail);
                }
                _ => {
                    if !details.is_empty() {
                        details.push_text(". ");
                    }
                    // A detail starts its clause: "By parts: …".
                    details.extend(rule_prose(st.rule).capitalized());
                    details.push_text(": ");
                    details.extend(detail);
                }
            }
        } else if st.rule == Rule::Definition {
            note = Prose::default();
        }
        if !st.holds {
            note = false_mark();
            note.push_text(" false");
            if let Some(w) = &st.witness {
                note.push_text(" at ");
                note.push_math(n_relation(Op::Eq, &[&w.n]));
            }
        } else if st.strength != Strength::Unchecked && Some(kind(st)) != typical {
            note.push_text(match st.strength {
                Strength::Symbolic => " (proved for ",
                Strength::Exact => " (exact check only",
                _ => " (numeric check only",
            });
            if st.strength == Strength::Symbolic {
                note.extend(conditions(st));
            }
            note.push_text(")");
        }
        if let (Some(k), Some(v)) = (at, &st.value_at) {
            note.push_text("; at ");
            note.push_math(n_relation(Op::Eq, &[k.to_string()]));
            note.push_text(&format!(": {v}"));
        }
        rows.push(AlignedRow {
            lhs,
            rhs: text_box(&st.expr),
            note,
        });
    }
    if !details.is_empty() {
        details.push_text(".");
    }
    Layout {
        lead,
        rows,
        details,
        certificate: certificate(r, &verified, typical.as_ref(), exact_range),
    }
}

/// The verdict in a few words, for an index: "proved for n ≠ −2, −4", "false at step 3".
pub fn summary(r: &ChainReport) -> Prose {
    if let Some(k) = r.first_failure {
        return Prose::text(&format!("false at step {k}"));
    }
    if r.steps.iter().all(|s| s.strength == Strength::Unchecked) {
        return Prose::text("no step to verify");
    }
    // Steps proved under different conditions (n > −1 for the integrals, n ≠ −1 for F = 1/E)
    // prove the chain where all of them hold.
    match r.symbolic_domain() {
        Some((lb, ex)) => {
            let mut p = Prose::text("proved for ");
            p.extend(domain_prose(lb.as_deref(), &ex));
            p
        }
        None => Prose::text("not every step proved symbolically"),
    }
}

/// `n > L and n ≠ …`, or all n.
fn domain_prose(lower_bound: Option<&str>, excluded: &[String]) -> Prose {
    let mut p = Prose::default();
    if let Some(l) = lower_bound {
        p.push_math(n_relation(Op::Gt, &[l]));
    }
    if !excluded.is_empty() {
        if !p.is_empty() {
            p.push_text(" and ");
        }
        p.push_math(n_relation(Op::Ne, excluded));
    }
    if p.is_empty() {
        p.push_text("all ");
        p.push_math(n());
    }
    p
}

/// The sentence that states what was verified, for the whole chain.
fn certificate(
    r: &ChainReport,
    verified: &[&StepReport],
    typical: Option<&(Strength, Prose, bool)>,
    exact_range: (i64, i64),
) -> Prose {
    let mut p = Prose::default();
    if let Some(k) = r.first_failure {
        let st = &r.steps[k - 1];
        p.push_text(&format!("Step {k}, marked "));
        p.extend(false_mark());
        p.push_text(" (");
        p.extend(rule_prose(st.rule));
        p.push_text("), is false");
        if let Some(w) = &st.witness {
            p.push_text(": at ");
            p.push_math(n_relation(Op::Eq, &[&w.n]));
            p.push_text(&format!(
                " the left side is {} but the right side is {}",
                w.lhs, w.rhs
            ));
        }
        p.push_text(". ");
    }
    let Some((strength, conds, numeric)) = typical else {
        p.push_text("No step was verified.");
        return p;
    };
    let all = verified.len()
        == r.steps
            .iter()
            .filter(|s| s.strength != Strength::Unchecked)
            .count();
    p.push_text(if all {
        "Every step was "
    } else {
        "The steps were "
    });
    if *strength == Strength::Symbolic {
        p.push_text("proved by the symbolic kernel for ");
        p.extend(conds.clone());
        p.push_text(", ");
    }
    let exact = verified.iter().map(|s| s.exact_checked).max().unwrap_or(0);
    if exact > 0 {
        // Every integer of the range is checked, those where a side is undefined only where
        // both are (said below): the count is the range's.
        let (a, b) = exact_range;
        p.push_text("checked exactly at ");
        p.push_text(&format!("the {} integers ", b - a + 1));
        p.push_math(MathBox::Row(vec![
            super::typeset::text_box_inline(&a.to_string()),
            MathBox::Op(Op::Le),
            n(),
            MathBox::Op(Op::Le),
            super::typeset::text_box_inline(&b.to_string()),
        ]));
        let mut undefined: Vec<i64> = verified
            .iter()
            .flat_map(|s| s.not_applicable.iter().copied())
            .collect();
        undefined.sort_unstable();
        undefined.dedup();
        if !undefined.is_empty() {
            p.push_text(" (at ");
            let values: Vec<String> = undefined.iter().map(i64::to_string).collect();
            p.push_math(n_relation(Op::Eq, &values));
            p.push_text(" only where both sides are defined)");
        }
    }
    let numeric_points = verified
        .iter()
        .map(|s| s.numeric_checked)
        .max()
        .unwrap_or(0);
    if *numeric && numeric_points > 0 {
        p.push_text(&format!(", and numerically at {numeric_points} real "));
        p.push_math(n());
    }
    p.push_text(".");
    p
}

/// The layout as LaTeX (text mode): the lead, an `align*` whose rules are `\tag*`s, the details
/// and the certificate.
pub fn latex(l: &Layout) -> String {
    let mut s = String::new();
    if !l.lead.is_empty() {
        s.push_str(&l.lead.capitalized().latex());
        s.push_str(".\n");
    }
    s.push_str("\\begin{align*}\n");
    for (k, r) in l.rows.iter().enumerate() {
        if let Some(lhs) = &r.lhs {
            s.push_str(&super::math_box::latex(lhs));
        }
        s.push_str(" &= ");
        s.push_str(&super::math_box::latex(&r.rhs));
        if !r.note.is_empty() {
            s.push_str(&format!(" \\tag*{{{}}}", r.note.latex()));
        }
        // No line break after the last row: align* would set an empty row.
        s.push_str(if k + 1 < l.rows.len() {
            " \\\\\n"
        } else {
            "\n"
        });
    }
    s.push_str("\\end{align*}\n");
    // Each its own paragraph: the rules' details, then what was verified.
    for p in [&l.details, &l.certificate] {
        if !p.is_empty() {
            s.push_str(&p.latex());
            s.push_str("\n\n");
        }
    }
    s
}

/// The layout as Markdown with GitHub math: one `aligned` display, every formula recorded in
/// `math` for the HTML backend.
pub fn markdown(l: &Layout, math: &mut MathMap) -> String {
    let mut s = String::new();
    if !l.lead.is_empty() {
        s.push_str(&l.lead.capitalized().markdown(math));
        s.push_str(".\n\n");
    }
    let display = MathBox::Aligned(l.rows.clone());
    s.push_str(&format!("$$\n{}\n$$\n\n", record(&display, math)));
    for p in [&l.details, &l.certificate] {
        if !p.is_empty() {
            s.push_str(&p.markdown(math));
            s.push_str("\n\n");
        }
    }
    s
}
