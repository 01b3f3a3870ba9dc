//! Checking a chain of steps at the three strengths of docs/math.md, § What "checked" means.
//!
//! Each step `subject = expr` is compared with the previous expression of the same subject (or
//! with what the step defines):
//!
//! 1. **symbolic** — both sides reduce to canonical constants in n ([`crate::symbolic::Canon`])
//!    and are equal as functions of n, away from the side conditions collected on the way;
//! 2. **exact** — for each integer n in a range, both sides evaluate to the same exact number
//!    (integrals by direct integration); where a side divides by zero or diverges at n the step is
//!    *not applicable* there, which is reported, not counted as a failure;
//! 3. **numeric** — at sample real n both sides agree to D digits (integrals by tanh–sinh in their
//!    own variable).
//!
//! A step holds when no strength refutes it; its strength is the strongest that confirmed it. A
//! failing step carries a witness n with both sides' values.

use rayon::prelude::*;
use rug::{Float, Rational};
use serde::Serialize;

use super::{Derivation, Rule};
use crate::exact::ExactVal;
use crate::numeric::precision::BITS_PER_DIGIT;
use crate::symbolic::side::minus;
use crate::symbolic::{Canon, Expr, NotApplicable, OutOfClass, Sides};

/// Where the checks are made.
#[derive(Clone, Debug)]
pub struct CheckConfig {
    /// Integer exponents for the exact check (inclusive).
    pub exact: (i64, i64),
    /// Real exponents for the numeric check.
    pub points: Vec<Rational>,
    /// Digits to which the numeric check compares.
    pub digits: u64,
}

/// The largest |n| of the exact check of a built-in derivation (`derive --exact`): each integer
/// costs one exact evaluation of every step, whose numbers grow like 2^(n/2).
pub const MAX_EXACT_N: u64 = 10_000;

impl CheckConfig {
    /// The working precision of the numeric check: D digits and 20 guard digits.
    pub fn precision(&self) -> u32 {
        ((self.digits + 20) as f64 * BITS_PER_DIGIT) as u32
    }
    /// Symbolic checks only (no exact range, no numeric points).
    pub fn symbolic_only() -> Self {
        CheckConfig {
            exact: (1, 0),
            points: Vec::new(),
            digits: 30,
        }
    }
}

impl Default for CheckConfig {
    fn default() -> Self {
        let q = |p: i64, d: i64| Rational::from((p, d));
        CheckConfig {
            exact: (-8, 64),
            points: vec![q(1, 2), q(7, 3), q(37, 4), q(-5, 2), q(-13, 3)],
            digits: 30,
        }
    }
}

/// The strength of a verdict (docs/math.md, § What "checked" means).
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum Strength {
    /// No check could be made.
    Unchecked,
    /// Agreement to D digits at sample real n.
    Numeric,
    /// Exact equality for each integer n in the range.
    Exact,
    /// Equality of canonical forms for all n outside the side conditions.
    Symbolic,
}

/// A witness that a step is false.
#[derive(Clone, Debug, PartialEq, Eq, Serialize)]
pub struct Witness {
    /// The exponent.
    pub n: String,
    /// The left side's value there.
    pub lhs: String,
    /// The right side's value there.
    pub rhs: String,
}

/// The verdict on one step.
#[derive(Clone, Debug, Serialize)]
pub struct StepReport {
    /// 1-based step number.
    pub number: usize,
    /// The subject.
    pub subject: String,
    /// The step's right-hand side, as text.
    pub expr: String,
    /// The rule.
    pub rule: Rule,
    /// The rule's parameters, as text.
    pub note: String,
    /// The rule's parameters as typed values (a built-in step's; empty for a user's line).
    #[serde(skip)]
    pub facts: Vec<super::fact::Fact>,
    /// Side conditions, as text (`n ≠ −2, −4`).
    pub sides: String,
    /// Excluded exponents.
    pub excluded: Vec<String>,
    /// The convergence bound L of "n > L".
    pub lower_bound: Option<String>,
    /// Symbolic result: `proved`, `refuted`, or why it could not be decided.
    pub symbolic: String,
    /// Integers checked exactly.
    pub exact_checked: u64,
    /// Integers in the range where a side divides by zero or diverges.
    pub not_applicable: Vec<i64>,
    /// Real points checked numerically.
    pub numeric_checked: u64,
    /// Whether the step holds.
    pub holds: bool,
    /// The strongest confirming check.
    pub strength: Strength,
    /// A witness n for a false step.
    pub witness: Option<Witness>,
    /// The exact value of the right side at the requested n (`derive --n`).
    pub value_at: Option<String>,
}

impl StepReport {
    /// Counts a numeric comparison at `p`: whether a and b agree to `digits` significant digits,
    /// recording the first disagreement as the witness.
    ///
    /// `floor` raises the scale to the magnitude of the terms that make up the values: where
    /// terms of size M cancel to a result near 0, both sides are noise of size 10^(−working
    /// digits)·M, and agreement to D digits means |a − b| ≤ 10^(−D)·M.
    pub(crate) fn numeric_agree(
        &mut self,
        p: &Rational,
        a: &Float,
        b: &Float,
        digits: u64,
        floor: Option<&Float>,
    ) -> bool {
        self.numeric_checked += 1;
        let prec = a.prec();
        let tol = Float::with_val(64, 10).pow(-(digits as i32));
        let scale = Float::with_val(prec, a.abs_ref()).max(&Float::with_val(prec, b.abs_ref()));
        let scale = match floor {
            Some(m) if m.is_finite() => scale.max(m),
            _ => scale,
        };
        let agree = Float::with_val(prec, a - b).abs() <= Float::with_val(prec, &scale * &tol);
        if !agree && self.witness.is_none() {
            let show = |x: &Float| x.to_string_radix(10, Some(digits as usize));
            self.witness = Some(Witness {
                n: p.to_string(),
                lhs: show(a),
                rhs: show(b),
            });
        }
        agree
    }

    /// Sets the verdict: whether the step holds, and its strength — the strongest check that
    /// confirmed it (symbolic if `proved`, else exact, else numeric).
    pub(crate) fn settle(&mut self, holds: bool, proved: bool) {
        self.holds = holds;
        self.strength = if !holds {
            Strength::Unchecked
        } else if proved {
            Strength::Symbolic
        } else if self.exact_checked > 0 {
            Strength::Exact
        } else if self.numeric_checked > 0 {
            Strength::Numeric
        } else {
            Strength::Unchecked
        };
    }

    /// Records that the step is related by a relation that is not an equality, unchecked.
    pub(crate) fn symbol_note(&mut self, relation: &str) {
        self.symbolic = format!("'{relation}' is not an equality: not checked");
        self.holds = true;
        self.strength = Strength::Unchecked;
    }

    /// A report with nothing checked yet.
    pub fn blank(number: usize, subject: &str, expr: String, rule: Rule, note: &str) -> Self {
        StepReport {
            number,
            subject: subject.to_string(),
            expr,
            rule,
            note: note.to_string(),
            facts: Vec::new(),
            sides: String::new(),
            excluded: Vec::new(),
            lower_bound: None,
            symbolic: "definition".into(),
            exact_checked: 0,
            not_applicable: Vec::new(),
            numeric_checked: 0,
            holds: true,
            strength: Strength::Unchecked,
            witness: None,
            value_at: None,
        }
    }
    /// `proved for all n except n ∈ {−2, −4}` and the like.
    pub fn verdict(&self) -> String {
        if !self.holds {
            return match &self.witness {
                Some(w) => format!(
                    "FALSE: at n = {} the left side is {} but the right side is {}",
                    w.n, w.lhs, w.rhs
                ),
                None => "FALSE: the two sides differ as functions of n".into(),
            };
        }
        match self.strength {
            Strength::Symbolic => {
                let domain = match &self.lower_bound {
                    Some(l) => format!("all n > {l}"),
                    None => "all n".into(),
                };
                if self.excluded.is_empty() {
                    format!("proved for {domain}")
                } else {
                    format!(
                        "proved for {domain} except n ∈ {{{}}}",
                        self.excluded.join(", ")
                    )
                }
            }
            Strength::Exact => format!(
                "exact for {} integers n (symbolic: {})",
                self.exact_checked, self.symbolic
            ),
            Strength::Numeric => format!(
                "numeric at {} real n (symbolic: {})",
                self.numeric_checked, self.symbolic
            ),
            Strength::Unchecked => "definition".into(),
        }
    }
}

/// The verdict on a chain.
#[derive(Clone, Debug, Serialize)]
pub struct ChainReport {
    /// The lobe.
    pub lobe: crate::lobe::Lobe,
    /// Per step.
    pub steps: Vec<StepReport>,
    /// Whether every step holds.
    pub holds: bool,
    /// The first false step (1-based).
    pub first_failure: Option<usize>,
    /// The derived factor F(n), as text.
    pub factor: Option<String>,
}

impl ChainReport {
    /// For `verify`'s symbolic column: `all n except −2, −4`, `all n > −1`, or `FAILED at step k`.
    pub fn symbolic_summary(&self) -> String {
        if let Some(k) = self.first_failure {
            return format!("FAILED at step {k}");
        }
        let Some((lb, ex)) = self.symbolic_domain() else {
            return "not all steps symbolic".into();
        };
        let domain = lb.map_or("all n".to_string(), |l| format!("all n > {l}"));
        if ex.is_empty() {
            domain
        } else {
            format!("{domain} except {}", ex.join(", "))
        }
    }

    /// Where the whole chain is proved, when every checked step is proved symbolically: the
    /// convergence bound L of "n > L" (if any) and the excluded exponents above it. A step
    /// excluding n = −1 inside a chain that holds for n > −1 excludes nothing more.
    pub fn symbolic_domain(&self) -> Option<(Option<String>, Vec<String>)> {
        if self.first_failure.is_some()
            || self
                .steps
                .iter()
                .any(|s| s.strength != Strength::Symbolic && s.strength != Strength::Unchecked)
        {
            return None;
        }
        let mut ex: Vec<String> = self.steps.iter().flat_map(|s| s.excluded.clone()).collect();
        ex.sort();
        ex.dedup();
        let lb = self
            .steps
            .iter()
            .filter_map(|s| s.lower_bound.clone())
            .next();
        // An excluded exponent at or below the convergence bound is already outside the domain.
        let parse = |x: &str| x.replace('−', "-").parse::<Rational>().ok();
        if let Some(l) = lb.as_deref().and_then(parse) {
            ex.retain(|x| parse(x).is_some_and(|v| v > l));
        }
        Some((lb, ex))
    }
}

/// An expression's values at every strength.
pub(crate) struct Vals {
    sym: Result<Canon, OutOfClass>,
    sides: Sides,
    exact: Vec<Result<ExactVal, NotApplicable>>,
    numeric: Vec<Result<Float, NotApplicable>>,
}

impl Vals {
    /// The conditions its evaluation needs, as a step's domain: the lower bound and the
    /// excluded exponents.
    pub(crate) fn domain(&self) -> (Option<String>, Vec<String>) {
        domain_of(&self.sides)
    }
}

fn domain_of(sides: &Sides) -> (Option<String>, Vec<String>) {
    (
        sides.lower_bound().map(|l| minus(&l)),
        sides.excluded().iter().rev().map(minus).collect(),
    )
}

pub(crate) fn values(e: &Expr, cfg: &CheckConfig, prec: u32) -> Vals {
    values_with(e, cfg, prec, false)
}

/// The values; with `cross_check`, a value the kernel decided is evaluated numerically at three
/// points only.
pub(crate) fn values_with(e: &Expr, cfg: &CheckConfig, prec: u32, cross_check: bool) -> Vals {
    let mut sides = Sides::new();
    let sym = e.eval_symbolic(&mut sides);
    let exact = (cfg.exact.0..=cfg.exact.1)
        .into_par_iter()
        .map(|n| {
            if super::deadline::expired() {
                Err(NotApplicable::TimeLimit)
            } else {
                e.eval_exact(n)
            }
        })
        .collect();
    // Quadrature outside the convergence domain cannot converge and costs the most: skip it.
    // A value the kernel decided needs only a cross-check: the two points nearest n = 6, where
    // the lobes' integrands are smooth and quadrature is cheap; an undecided one gets every point.
    let mut cross: Vec<usize> = (0..cfg.points.len()).collect();
    if cross_check && sym.is_ok() {
        let four = Rational::from(6);
        cross.sort_by_key(|&k| Rational::from(&cfg.points[k] - &four).abs());
        cross.truncate(2);
    }
    let numeric = cfg
        .points
        .par_iter()
        .enumerate()
        .map(|(k, p)| {
            if !cross.contains(&k) {
                Err(NotApplicable::DecidedSymbolically)
            } else if sym.is_err() || sides.allows(p) {
                e.eval_numeric(p, prec)
            } else {
                Err(NotApplicable::Diverges(p.to_string()))
            }
        })
        .collect();
    Vals {
        sym,
        sides,
        exact,
        numeric,
    }
}

/// Checks every step of a derivation; `value_at` adds each step's exact value at that n.
pub fn check(d: &Derivation, cfg: &CheckConfig, value_at: Option<i64>) -> ChainReport {
    let prec = cfg.precision();
    // Values of every right side and every `defines`, in parallel.
    let (exprs, pairs) = pairing(d);
    let vals: Vec<Vals> = exprs.par_iter().map(|e| values(e, cfg, prec)).collect();
    let mut steps = Vec::new();
    for ((i, s), &(rhs_i, lhs_i)) in d.steps.iter().enumerate().zip(&pairs) {
        let mut rep = StepReport {
            value_at: value_at.map(|n| {
                match (
                    d.lobe.check_domain(&Rational::from(n)),
                    s.expr.eval_exact(n),
                ) {
                    (Err(e), _) => format!("not applicable: {e}"),
                    (Ok(()), Ok(v)) => v.to_string(),
                    (Ok(()), Err(e)) => format!("not applicable: {e}"),
                }
            }),
            facts: s.facts.clone(),
            ..StepReport::blank(
                i + 1,
                &s.subject,
                s.expr.to_string(),
                s.rule,
                &super::fact::note(&s.facts),
            )
        };
        let rhs = &vals[rhs_i];
        let Some(lhs_i) = lhs_i else {
            if s.rule != Rule::Definition {
                rep.holds = false;
                rep.symbolic = format!("{} is used before it is defined", s.subject);
            }
            steps.push(rep);
            continue;
        };
        let lhs = &vals[lhs_i];
        compare(&mut rep, lhs, rhs, cfg);
        steps.push(rep);
    }
    let first_failure = steps.iter().find(|s| !s.holds).map(|s| s.number);
    let factor = d.last("F").map(|e| e.to_string());
    ChainReport {
        lobe: d.lobe,
        holds: first_failure.is_none(),
        first_failure,
        steps,
        factor,
    }
}

/// Every right side and `defines` of the chain, and for each step the index of its right side
/// and of what it is compared with (the subject's previous right side, or what it defines).
fn pairing(d: &Derivation) -> (Vec<&Expr>, Vec<(usize, Option<usize>)>) {
    let exprs: Vec<&Expr> = d
        .steps
        .iter()
        .flat_map(|s| std::iter::once(&s.expr).chain(s.defines.as_ref()))
        .collect();
    let mut idx = 0;
    let mut last: std::collections::HashMap<&str, usize> = std::collections::HashMap::new();
    let mut pairs = Vec::new();
    for s in &d.steps {
        let rhs_i = idx;
        idx += 1;
        let lhs_i = if s.defines.is_some() {
            idx += 1;
            Some(idx - 1)
        } else {
            last.get(s.subject.as_str()).copied()
        };
        last.insert(&s.subject, rhs_i);
        pairs.push((rhs_i, lhs_i));
    }
    (exprs, pairs)
}

/// The certificate of every step of `r` proved for all n ([`crate::certificate`]): both sides
/// with the antiderivatives and substitutions that give their integrals, and the domain claimed.
/// A proved step the certificate cannot carry is listed with the reason.
///
/// ```
/// use brdfnorm::derivation::{builtin, check};
/// use brdfnorm::lobe::Lobe;
/// let d = builtin::derivation(Lobe::BlinnPhongBrdf).unwrap();
/// let r = check::check(&d, &check::CheckConfig::symbolic_only(), None);
/// let c = check::certificate(&d, &r);
/// let ok = brdfnorm::certificate::check(&c).unwrap();
/// assert_eq!((ok.steps, ok.uncertified), (12, 0));
/// ```
pub fn certificate(d: &Derivation, r: &ChainReport) -> crate::certificate::format::Certificate {
    let (exprs, pairs) = pairing(d);
    let proved = r
        .steps
        .iter()
        .zip(&pairs)
        .filter_map(|(rep, &(rhs_i, lhs_i))| {
            let lhs_i = lhs_i.filter(|_| rep.holds && rep.strength == Strength::Symbolic)?;
            Some((rep, exprs[lhs_i], exprs[rhs_i]))
        });
    certificate_of(&d.lobe.to_string(), proved)
}

/// The certificate of steps proved for all n, each with its report and its two sides.
pub(crate) fn certificate_of<'a>(
    name: &str,
    proved: impl Iterator<Item = (&'a StepReport, &'a Expr, &'a Expr)>,
) -> crate::certificate::format::Certificate {
    use crate::certificate::format::{self, Certificate, Domain, Uncertified};
    let ascii = |s: &String| s.replace('−', "-");
    let mut steps = Vec::new();
    let mut uncertified = Vec::new();
    for (rep, lhs, rhs) in proved {
        let sides = crate::symbolic::certificate::node(lhs)
            .and_then(|l| Ok((l, crate::symbolic::certificate::node(rhs)?)));
        match sides {
            Ok((lhs, rhs)) => steps.push(format::Step {
                step: rep.number,
                subject: rep.subject.clone(),
                domain: Domain {
                    lower_bound: rep.lower_bound.as_ref().map(ascii),
                    excluded: rep.excluded.iter().map(ascii).collect(),
                },
                lhs,
                rhs,
            }),
            Err(e) => uncertified.push(Uncertified {
                step: rep.number,
                reason: e.0,
            }),
        }
    }
    Certificate {
        format: format::FORMAT.into(),
        version: format::VERSION,
        derivation: name.into(),
        steps,
        uncertified,
    }
}

pub(crate) fn compare(rep: &mut StepReport, lhs: &Vals, rhs: &Vals, cfg: &CheckConfig) {
    let mut sides = lhs.sides.clone();
    sides.extend(&rhs.sides);
    rep.sides = sides.to_string();
    (rep.lower_bound, rep.excluded) = domain_of(&sides);
    let symbolic_ok = match (&lhs.sym, &rhs.sym) {
        (Ok(a), Ok(b)) => {
            let same = a.same(b);
            rep.symbolic = if same {
                "proved".into()
            } else {
                "refuted".into()
            };
            Some(same)
        }
        (Err(e), _) | (_, Err(e)) => {
            rep.symbolic = format!("not decided ({})", e.0);
            None
        }
    };
    // Exact, nearest n to 0 first so that the witness is the simplest one.
    let (lo, hi) = cfg.exact;
    let mut order: Vec<i64> = (lo..=hi).collect();
    order.sort_by_key(|n| (n.unsigned_abs(), *n < 0));
    for n in order {
        let k = (n - lo) as usize;
        match (&lhs.exact[k], &rhs.exact[k]) {
            (Ok(a), Ok(b)) => {
                rep.exact_checked += 1;
                if a != b && rep.witness.is_none() {
                    rep.witness = Some(Witness {
                        n: n.to_string(),
                        lhs: a.to_string(),
                        rhs: b.to_string(),
                    });
                }
            }
            _ => {
                if sides.admits(&Rational::from(n)) {
                    rep.not_applicable.push(n);
                }
            }
        }
    }
    rep.not_applicable.sort();
    let exact_failed = rep.witness.is_some();
    let mut numeric_failed = false;
    for (k, p) in cfg.points.iter().enumerate() {
        if !sides.allows(p) {
            continue;
        }
        if let (Ok(a), Ok(b)) = (&lhs.numeric[k], &rhs.numeric[k])
            && a.is_finite()
            && b.is_finite()
        {
            numeric_failed |= !rep.numeric_agree(p, a, b, cfg.digits, None);
        }
    }
    rep.settle(
        symbolic_ok != Some(false) && !exact_failed && !numeric_failed,
        symbolic_ok == Some(true),
    );
}

use rug::ops::Pow;
