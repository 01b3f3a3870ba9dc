//! Checking a derivation someone wrote (`.deriv`): each line against the one before it, at the
//! strongest strength available — symbolic and exact when both lines fall in the kernel's class,
//! numeric (quadrature in the written variables) otherwise.

use std::collections::HashMap;

use rayon::prelude::*;
use rug::{Float, Rational};
use serde::Serialize;

use super::Rule;
use super::check::{CheckConfig, StepReport, Vals, Witness, compare, values};
use super::file::{DerivFile, Domain};
use super::lower::{Names, eval_numeric, lower};
use super::syntax::Ast;

/// The verdict on one line.
#[derive(Clone, Debug, Serialize)]
pub struct LineReport {
    /// 1-based line.
    pub line: usize,
    /// 1-based column of the expression.
    pub column: usize,
    /// The claim the line belongs to.
    pub claim: String,
    /// The line's expression as written.
    pub text: String,
    /// Whether the line is in the kernel's class.
    pub in_class: bool,
    /// Why not, if not.
    pub out_of_class: Option<String>,
    /// The verdict (rule `definition` for a claim's first line).
    pub report: StepReport,
}

/// The verdict on a file.
#[derive(Clone, Debug, Serialize)]
pub struct FileReport {
    /// The file as given.
    pub path: String,
    /// Per line.
    pub lines: Vec<LineReport>,
    /// Whether every step holds.
    pub holds: bool,
    /// Index into `lines` of the first false step.
    pub first_failure: Option<usize>,
    /// The integer range of the exact check, after the domain.
    pub exact_range: (i64, i64),
}

/// The check configuration for a file's domain: the exact range clipped to it, the numeric points
/// in it (integers for an integer domain).
pub fn config_for(domain: &Domain, range: (i64, i64), digits: u64) -> CheckConfig {
    let mut lo = range.0;
    if let Some((l, _)) = &domain.lower {
        // The first integer in the domain (the bound is at most a few digits, from the header).
        let mut start = l
            .clone()
            .floor()
            .numer()
            .to_i64()
            .unwrap_or(lo)
            .max(lo.saturating_sub(1));
        while !domain.contains(&Rational::from(start)) && start <= range.1 {
            start += 1;
        }
        lo = lo.max(start);
    }
    let base = CheckConfig::default();
    let points: Vec<Rational> = if domain.integer {
        [1i64, 5, 12]
            .into_iter()
            .map(Rational::from)
            .filter(|p| domain.contains(p))
            .collect()
    } else {
        base.points
            .into_iter()
            .filter(|p| domain.contains(p))
            .collect()
    };
    CheckConfig {
        exact: (lo, range.1),
        points,
        digits,
    }
}

/// Checks every line of a parsed file.
pub fn check_file(path: &str, f: &DerivFile, range: (i64, i64), digits: u64) -> FileReport {
    let cfg = config_for(&f.domain, range, digits);
    let prec = cfg.precision();
    let defs: HashMap<String, Ast> = f
        .claims
        .iter()
        .map(|c| (c.name.clone(), c.lines[0].ast.clone()))
        .collect();
    // Lower the definitions, resolving names that refer to other claims.
    let mut names = Names::new();
    loop {
        let before = names.len();
        for c in &f.claims {
            if names.contains_key(&c.name) {
                continue;
            }
            if let Ok(e) = lower(&c.lines[0].ast, &names) {
                names.insert(c.name.clone(), e);
            }
        }
        if names.len() == before {
            break;
        }
    }
    let flat: Vec<(&str, &super::file::Line, bool)> = f
        .claims
        .iter()
        .flat_map(|c| {
            c.lines
                .iter()
                .enumerate()
                .map(move |(i, l)| (c.name.as_str(), l, i == 0))
        })
        .collect();
    let lowered: Vec<Result<crate::symbolic::Expr, String>> = flat
        .iter()
        .map(|(_, l, _)| lower(&l.ast, &names).map_err(|e| e.0))
        .collect();
    let vals: Vec<Option<Vals>> = lowered
        .par_iter()
        .map(|e| e.as_ref().ok().map(|e| values(e, &cfg, prec)))
        .collect();
    let mut lines = Vec::new();
    for (k, (claim, l, first)) in flat.iter().enumerate() {
        let mut rep = StepReport::blank(
            k + 1,
            claim,
            l.text.clone(),
            if *first {
                Rule::Definition
            } else {
                Rule::Simplify
            },
            "",
        );
        if !first {
            match (&vals[k - 1], &vals[k]) {
                (Some(a), Some(b)) => compare(&mut rep, a, b, &cfg),
                _ => numeric_only(
                    &mut rep,
                    &flat[k - 1].1.ast,
                    &l.ast,
                    &cfg,
                    prec,
                    &defs,
                    &f.domain,
                ),
            }
        }
        lines.push(LineReport {
            line: l.line,
            column: l.column,
            claim: claim.to_string(),
            text: l.text.clone(),
            in_class: lowered[k].is_ok(),
            out_of_class: lowered[k].as_ref().err().cloned(),
            report: rep,
        });
    }
    let first_failure = lines.iter().position(|l| !l.report.holds);
    FileReport {
        path: path.to_string(),
        holds: first_failure.is_none(),
        first_failure,
        lines,
        exact_range: cfg.exact,
    }
}

/// The numeric check for lines outside the class: both sides by direct evaluation at the domain's
/// sample points, compared to D digits.
fn numeric_only(
    rep: &mut StepReport,
    a: &Ast,
    b: &Ast,
    cfg: &CheckConfig,
    prec: u32,
    defs: &HashMap<String, Ast>,
    domain: &Domain,
) {
    rep.symbolic = "not decided (outside the symbolic class)".into();
    type Sides = (Rational, Result<Float, String>, Result<Float, String>);
    let results: Vec<Sides> = cfg
        .points
        .par_iter()
        .filter(|p| domain.contains(p))
        .map(|p| {
            (
                p.clone(),
                eval_numeric(a, p, prec, defs),
                eval_numeric(b, p, prec, defs),
            )
        })
        .collect();
    let mut failed = false;
    for (p, x, y) in results {
        match (x, y) {
            (Ok(x), Ok(y)) => failed |= !rep.numeric_agree(&p, &x, &y, cfg.digits),
            (Err(e), _) | (_, Err(e)) => {
                if rep.symbolic.starts_with("not decided") {
                    rep.symbolic =
                        format!("not decided (outside the symbolic class); numeric: {e}");
                }
            }
        }
    }
    // Exact at each integer n: with n fixed, exponents such as n² become constants and the line
    // may fall in the class after all.
    let mut exact_failed = false;
    if rep.witness.is_none() {
        let (lo, hi) = cfg.exact;
        for n in lo..=hi {
            if !domain.contains(&Rational::from(n)) {
                continue;
            }
            let (Ok(x), Ok(y)) = (lower_at(a, n, defs), lower_at(b, n, defs)) else {
                continue;
            };
            if let (Ok(x), Ok(y)) = (x.eval_exact(n), y.eval_exact(n)) {
                rep.exact_checked += 1;
                if x != y {
                    exact_failed = true;
                    rep.witness = Some(Witness {
                        n: n.to_string(),
                        lhs: x.to_string(),
                        rhs: y.to_string(),
                    });
                    break;
                }
            }
        }
    }
    let failed = failed || exact_failed;
    rep.settle(!failed, false);
    if rep.exact_checked == 0 && rep.numeric_checked == 0 && !failed {
        rep.holds = false;
        rep.symbolic = format!("{}; no check could be made", rep.symbolic);
    }
}

/// The expression with n replaced by the integer `n`, lowered into the class (claims likewise).
fn lower_at(
    a: &Ast,
    n: i64,
    defs: &HashMap<String, Ast>,
) -> Result<crate::symbolic::Expr, crate::symbolic::OutOfClass> {
    let mut names = Names::new();
    loop {
        let before = names.len();
        for (k, d) in defs {
            if names.contains_key(k) {
                continue;
            }
            if let Ok(e) = lower(&subst_n(d, n), &names) {
                names.insert(k.clone(), e);
            }
        }
        if names.len() == before {
            break;
        }
    }
    lower(&subst_n(a, n), &names)
}

fn subst_n(a: &Ast, n: i64) -> Ast {
    let r = |x: &Ast| Box::new(subst_n(x, n));
    match a {
        Ast::Var(v) if v == "n" => Ast::Num(Rational::from(n)),
        Ast::Num(_) | Ast::Var(_) | Ast::Pi => a.clone(),
        Ast::Neg(x) => Ast::Neg(r(x)),
        Ast::Add(x, y) => Ast::Add(r(x), r(y)),
        Ast::Sub(x, y) => Ast::Sub(r(x), r(y)),
        Ast::Mul(x, y) => Ast::Mul(r(x), r(y)),
        Ast::Div(x, y) => Ast::Div(r(x), r(y)),
        Ast::Pow(x, y) => Ast::Pow(r(x), r(y)),
        Ast::Call(f, x) => Ast::Call(*f, r(x)),
        Ast::Int { body, var, lo, hi } => Ast::Int {
            body: r(body),
            var: var.clone(),
            lo: r(lo),
            hi: r(hi),
        },
        Ast::Hemisphere(x) => Ast::Hemisphere(r(x)),
        Ast::Bracket { body, var, lo, hi } => Ast::Bracket {
            body: r(body),
            var: var.clone(),
            lo: r(lo),
            hi: r(hi),
        },
    }
}
