//! Checking a derivation someone wrote: each line against the one before it, at the strongest
//! strength available — symbolic and exact when both lines fall in the kernel's class, exact per
//! integer n when fixing n brings them in, numeric (quadrature in the written variables, at sample
//! points drawn afresh for each run) otherwise.
//!
//! A step is ✓ only when a check confirmed it. A point where a side overflows, is NaN, is not
//! real, or sits on a pole is *not decided there*, never a refutation; a step that no check could
//! decide is reported as such, with the reason, and fails the file. After a false step, later
//! lines are compared with the last line that held, so one mistake is reported once.

use std::collections::{BTreeMap, BTreeSet, HashMap};

use rand::{Rng, SeedableRng};
use rayon::prelude::*;
use rug::{Float, Rational};
use serde::Serialize;

use super::Rule;
use super::check::{CheckConfig, StepReport, Strength, Vals, Witness, compare, values_with};
use super::domain::Domain;
use super::file::{Claim, DerivFile, Line, Substitution};
use super::lower::{EvalError, LimitExceeded, Names, check_limits, eval_numeric, lower, magnitude};
use super::parser::Ast;
use super::parser::subst_var;

/// Why a line has no expression of the kernel's class.
#[derive(Clone, Debug, thiserror::Error)]
enum Unlowered {
    /// Beyond the documented limits.
    #[error(transparent)]
    Limit(LimitExceeded),
    /// Outside the class.
    #[error("{}", .0.0)]
    OutOfClass(crate::symbolic::OutOfClass),
}

/// How a file is checked.
#[derive(Clone, Debug)]
pub struct Options {
    /// Integer range of the exact check (clipped to each chain's domain).
    pub range: (i64, i64),
    /// Digits to which the numeric check compares.
    pub digits: u64,
    /// The seed of the numeric sample points (printed, so that a verdict can be reproduced).
    pub seed: u64,
    /// The weakest strength that counts as confirmed.
    pub require: Strength,
    /// The time one step may take before it is reported "not decided: time limit".
    pub time_limit: std::time::Duration,
}

/// The default time budget of one step.
pub const DEFAULT_TIME_LIMIT: std::time::Duration = std::time::Duration::from_secs(5);

/// The largest |n| of the exact check of a user derivation (`check --n`).
pub const MAX_RANGE_N: u64 = 20_000;

impl Options {
    /// Defaults with a fixed seed (deterministic: for documentation and tests).
    pub fn new(range: (i64, i64), digits: u64) -> Self {
        Options {
            range,
            digits,
            seed: 0,
            require: Strength::Numeric,
            time_limit: DEFAULT_TIME_LIMIT,
        }
    }
}

/// The verdict on one line, typed: the text, the JSON and the documentation render from it.
#[derive(Clone, Debug, PartialEq, Serialize)]
#[serde(tag = "verdict", rename_all = "kebab-case")]
pub enum Verdict {
    /// A claim's first line: what the name stands for.
    Definition,
    /// The line equals the line it was compared with.
    Holds {
        /// The strongest check that confirmed it.
        strength: Strength,
        /// The line it was compared with (the line before, or the last line that held).
        against: usize,
        /// What the check established: `proved for all n > −1`, `agrees to 30 digits at 8 points`.
        detail: String,
    },
    /// The line differs from the line it was compared with.
    False {
        /// The line it was compared with.
        against: usize,
        /// Where: an exponent with both sides' values.
        witness: Option<Witness>,
    },
    /// No check could decide the step.
    Undecided {
        /// The line it was compared with.
        against: usize,
        /// Why not.
        reason: String,
    },
    /// The step is an equation for an unknown constant that a later line states the value of
    /// (`1 = C∫_Ω cos θ dω`, then `C = 1/π`): it is checked there, as that value's check.
    Equation {
        /// The unknown.
        unknown: String,
        /// The line that states its value.
        solved_at: usize,
    },
    /// The line is a bare name not defined elsewhere (`F_2 = F^* = …`, `… = u`): it names the
    /// value; the next line is compared with the line before it.
    Alias {
        /// The name.
        name: String,
    },
    /// The line is related to the one before by a relation that is not an equality
    /// (`\approx`, `\le`): reported, not checked; later lines are compared with it.
    NotEquality {
        /// The line before.
        against: usize,
        /// The relation as written.
        relation: String,
    },
}

impl Verdict {
    /// Whether the line holds (a definition holds trivially; a relation that is not an equality
    /// claims nothing the checker could refute).
    pub fn holds(&self) -> bool {
        matches!(
            self,
            Verdict::Definition
                | Verdict::Holds { .. }
                | Verdict::NotEquality { .. }
                | Verdict::Equation { .. }
                | Verdict::Alias { .. }
        )
    }
    /// Whether the line is a step the checker decided or tried to (not a definition, not a
    /// relation it does not check).
    pub fn is_step(&self) -> bool {
        !matches!(
            self,
            Verdict::Definition
                | Verdict::NotEquality { .. }
                | Verdict::Equation { .. }
                | Verdict::Alias { .. }
        )
    }
}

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
    /// The verdict.
    pub verdict: Verdict,
    /// The details of the checks (rule `definition` for a claim's first line).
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
    /// Index into `lines` of the first step that does not hold (false or undecided).
    pub first_failure: Option<usize>,
    /// The integer range of the exact check, after the first chain's domain.
    pub exact_range: (i64, i64),
    /// The seed of the numeric sample points.
    pub seed: u64,
    /// Digits of the numeric check.
    pub digits: u64,
    /// The weakest strength accepted.
    pub require: Strength,
    /// Whether the document gave a domain (else n is real).
    pub domain_given: bool,
    /// Math found and not read, with positions and reasons.
    pub unread: Vec<crate::derivation::document::Unread>,
    /// The display blocks found, read, not read and without a claim.
    pub displays: crate::derivation::file::Displays,
    /// Statements of the solid-angle measure, noted and not checked.
    pub measures: Vec<crate::derivation::document::Unread>,
    /// Display blocks with at least one step checked.
    pub displays_checked: usize,
    /// The file could not be read at all (then nothing else is filled in).
    pub error: Option<String>,
    /// The steps proved for all n, with their two sides, for [`certificate`].
    #[serde(skip)]
    pub proved: Vec<Proved>,
}

/// A step proved for all n: its report (numbered by its line) and the two sides compared.
#[derive(Clone, Debug)]
pub struct Proved {
    report: StepReport,
    /// Both sides, or None when the two lines are identical as written (nothing to re-derive).
    sides: Option<(crate::symbolic::Expr, crate::symbolic::Expr)>,
}

/// The certificate of every step of the file proved for all n ([`crate::certificate`]), each
/// numbered by its line; a step the certificate cannot carry is listed with the reason.
///
/// ```
/// use brdfnorm::derivation::{file, user};
/// let text = "I = \\int_0^1 x^n dx\nI = [x^(n+1)/(n+1)]_0^1\nI = 1/(n+1)\n";
/// let f = file::parse_file(text.as_bytes()).unwrap();
/// let r = user::check_file("i.deriv", &f, (-8, 64), 30);
/// let c = user::certificate(&r);
/// let ok = brdfnorm::certificate::check(&c).unwrap();
/// assert_eq!((ok.steps, ok.uncertified), (2, 0));
/// ```
pub fn certificate(r: &FileReport) -> crate::certificate::format::Certificate {
    let carried = r
        .proved
        .iter()
        .filter_map(|p| p.sides.as_ref().map(|(a, b)| (&p.report, a, b)));
    let mut c = super::check::certificate_of(&r.path, carried);
    for p in r.proved.iter().filter(|p| p.sides.is_none()) {
        c.uncertified.push(crate::certificate::format::Uncertified {
            step: p.report.number,
            reason: "identical as written to the line it is compared with".into(),
        });
    }
    c.uncertified.sort_by_key(|u| u.step);
    c
}

impl FileReport {
    /// The report of a file that could not be read at all.
    pub fn unreadable(path: &str, error: String) -> Self {
        FileReport {
            path: path.to_string(),
            lines: Vec::new(),
            holds: false,
            first_failure: None,
            exact_range: (0, -1),
            seed: 0,
            digits: 0,
            require: Strength::Numeric,
            domain_given: false,
            unread: Vec::new(),
            displays: Default::default(),
            measures: Vec::new(),
            displays_checked: 0,
            error: Some(error),
            proved: Vec::new(),
        }
    }
    /// Whether the file passes: every step holds and everything was read (or `skip_unreadable`).
    pub fn passes(&self, skip_unreadable: bool) -> bool {
        self.error.is_none() && self.holds && (skip_unreadable || self.unread.is_empty())
    }
}

/// Sample points for the numeric check: 8 rationals with random large denominators, one in each
/// of 8 intervals spread over the domain (so none is an integer or a half, and none is known in
/// advance).
pub fn sample_points(domain: &Domain, seed: u64) -> Vec<Rational> {
    let mut rng = rand_pcg::Pcg64::seed_from_u64(seed);
    let (base, spans): (Rational, Vec<(f64, f64)>) = match &domain.lower {
        Some((l, _)) => (
            l.clone(),
            // Not closer than 1/2 to the bound: there the lobes' integrands have endpoint
            // singularities of order up to −1/2, which quadrature still resolves.
            vec![
                (0.5, 1.0),
                (1.0, 2.0),
                (2.0, 3.0),
                (3.0, 6.0),
                (6.0, 11.0),
                (11.0, 20.0),
                (20.0, 35.0),
                (35.0, 60.0),
            ],
        ),
        None => (
            Rational::new(),
            vec![
                (-6.0, -2.0),
                (-2.0, -1.0),
                (-1.0, 0.0),
                (0.0, 1.0),
                (1.0, 3.0),
                (3.0, 8.0),
                (8.0, 20.0),
                (20.0, 45.0),
            ],
        ),
    };
    let mut out = Vec::new();
    for (a, b) in spans {
        let den: i64 = rng.random_range(1009..9973);
        let lo = (a * den as f64).ceil() as i64 + 1;
        let hi = (b * den as f64).floor() as i64 - 1;
        let num = rng.random_range(lo..=hi.max(lo));
        let p = Rational::from((num, den)) + &base;
        if domain.contains(&p) && *p.denom() != 1 {
            out.push(p);
        }
    }
    out
}

/// The check configuration for a chain's domain: the exact range clipped to it, the numeric
/// points in it (none for an integer domain: there the integers are the points).
pub fn config_for(domain: &Domain, range: (i64, i64), digits: u64, seed: u64) -> CheckConfig {
    let mut lo = range.0;
    if let Some((l, _)) = &domain.lower {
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
    CheckConfig {
        exact: (lo, range.1),
        points: if domain.integer {
            Vec::new()
        } else {
            sample_points(domain, seed)
        },
        digits,
    }
}

/// Checks every line of a parsed file with a fixed seed (see [`check_file_with`]).
pub fn check_file(path: &str, f: &DerivFile, range: (i64, i64), digits: u64) -> FileReport {
    check_file_with(path, f, &Options::new(range, digits))
}

struct Flat<'a> {
    claim: &'a str,
    line: &'a Line,
    /// Index of the line it is compared with (None: a definition).
    prev: Option<usize>,
    cfg: usize,
    /// Whether its claim was written as one expression (`C = 3/8`), read or not.
    lone: bool,
    /// Whether it states its name's value again after other claims (see [`Start::Restates`]).
    restates: bool,
    /// The document section of its claim.
    section: usize,
}

/// Checks every line of a parsed file.
pub fn check_file_with(path: &str, f: &DerivFile, opt: &Options) -> FileReport {
    // One configuration per distinct domain.
    let mut domains: Vec<Domain> = Vec::new();
    let mut cfgs: Vec<CheckConfig> = Vec::new();
    let mut flat: Vec<Flat> = Vec::new();
    let mut last_of: HashMap<&str, usize> = HashMap::new();
    let start = starts(&f.claims);
    let anew: Vec<bool> = start.iter().map(|s| *s != Start::Resumes).collect();
    // The claim each flat line belongs to, and the claim a continuation resumes.
    let mut claim_of: Vec<usize> = Vec::new();
    let mut home: Vec<usize> = Vec::with_capacity(f.claims.len());
    let mut last_claim: HashMap<&str, usize> = HashMap::new();
    for (ci, c) in f.claims.iter().enumerate() {
        home.push(if anew[ci] {
            ci
        } else {
            last_claim.get(c.name.as_str()).map_or(ci, |&h| home[h])
        });
        last_claim.insert(&c.name, ci);
    }
    for (ci, c) in f.claims.iter().enumerate() {
        let k = match domains.iter().position(|d| *d == c.domain) {
            Some(k) => k,
            None => {
                domains.push(c.domain.clone());
                cfgs.push(config_for(&c.domain, opt.range, opt.digits, opt.seed));
                domains.len() - 1
            }
        };
        let lead = leading_alias(c, &f.claims);
        for (i, l) in c.lines.iter().enumerate() {
            let prev = if i == lead && lead > 0 {
                // `F₂ = F* = ∫ …`: F* is a second name, and the integral the definition.
                None
            } else if i > 0 {
                Some(flat.len() - 1)
            } else if start[ci] != Start::New {
                last_of.get(c.name.as_str()).copied()
            } else {
                None
            };
            flat.push(Flat {
                claim: &c.name,
                line: l,
                prev,
                cfg: k,
                lone: c.rows == 1,
                restates: i == 0 && start[ci] == Start::Restates,
                section: c.section,
            });
            claim_of.push(ci);
        }
        last_of.insert(&c.name, flat.len() - 1);
    }
    let prec = cfgs.first().map_or(200, CheckConfig::precision);
    // Names: each claim's first expression, lowered where it fits the class. A name defined
    // more than once (r₂ for one density, then for another) means, at each chain, the
    // definition in force there (`in_force`); each distinct choice is a scope of its own.
    let mut versions: HashMap<&str, Vec<usize>> = HashMap::new();
    for (ci, c) in f.claims.iter().enumerate() {
        if anew[ci] {
            versions.entry(&c.name).or_default().push(ci);
        }
    }
    let mut scope_keys: Vec<Vec<(&str, (usize, bool))>> = Vec::new();
    let mut scope_of_claim: Vec<usize> = Vec::with_capacity(f.claims.len());
    for &h in &home {
        let mut key: Vec<(&str, (usize, bool))> = versions
            .iter()
            .map(|(name, vs)| (*name, in_force(&f.claims, name, vs, h)))
            .collect();
        key.sort_unstable();
        let s = match scope_keys.iter().position(|k| *k == key) {
            Some(s) => s,
            None => {
                scope_keys.push(key);
                scope_keys.len() - 1
            }
        };
        scope_of_claim.push(s);
    }
    if scope_keys.is_empty() {
        scope_keys.push(Vec::new());
    }
    let scopes: Vec<(HashMap<String, Ast>, Names)> =
        scope_keys.iter().map(|key| scope(f, key)).collect();
    let scope_of = |k: usize| scope_of_claim.get(claim_of[k]).copied().unwrap_or(0);
    // Per scope, the names defined more than once whose value there is the one stated last
    // before (not one that solves the scope's equations): a relation in one may mean a case the
    // text did not write down.
    let redefined: Vec<BTreeMap<&str, Vec<(usize, usize)>>> = scope_keys
        .iter()
        .map(|key| {
            versions
                .iter()
                .filter(|(name, vs)| {
                    vs.len() > 1 && !key.iter().any(|(n, (_, solved))| n == *name && *solved)
                })
                .map(|(name, vs)| {
                    (
                        *name,
                        vs.iter()
                            .map(|&v| (f.claims[v].lines[0].line, f.claims[v].section))
                            .collect(),
                    )
                })
                .collect()
        })
        .collect();
    let limits: Vec<Result<(), LimitExceeded>> =
        flat.iter().map(|x| check_limits(&x.line.ast)).collect();
    let lowered: Vec<Result<crate::symbolic::Expr, Unlowered>> = flat
        .iter()
        .zip(&limits)
        .enumerate()
        .map(|(k, (x, lim))| match lim {
            Ok(()) => lower(&x.line.ast, &scopes[scope_of(k)].1).map_err(Unlowered::OutOfClass),
            Err(m) => Err(Unlowered::Limit(m.clone())),
        })
        .collect();
    // The per-line values are computed side by side; together they get one step's budget.
    super::deadline::set_in(opt.time_limit);
    let vals: Vec<Option<Vals>> = lowered
        .par_iter()
        .zip(&flat)
        .map(|(e, x)| {
            e.as_ref()
                .ok()
                .map(|e| values_with(e, &cfgs[x.cfg], prec, true))
        })
        .collect();
    let cache = NumericCache::default();
    let mut lines: Vec<LineReport> = Vec::with_capacity(flat.len());
    // The last line of each chain position that held: the anchor after a false step.
    let mut anchor_of: Vec<usize> = Vec::with_capacity(flat.len());
    // The index of the line each step was compared with.
    let mut compared: Vec<Option<usize>> = vec![None; flat.len()];
    for (k, x) in flat.iter().enumerate() {
        let first = x.prev.is_none();
        let mut rep = StepReport::blank(
            k + 1,
            x.claim,
            x.line.text.clone(),
            if first {
                Rule::Definition
            } else {
                Rule::Simplify
            },
            "",
        );
        let verdict = match x.prev {
            None => {
                anchor_of.push(k);
                Verdict::Definition
            }
            Some(p)
                if x.line.relation.kind != crate::derivation::latex_commands::Relation::Equal =>
            {
                anchor_of.push(k);
                rep.symbol_note(&x.line.relation.symbol);
                Verdict::NotEquality {
                    against: flat[p].line.line,
                    relation: x.line.relation.symbol.clone(),
                }
            }
            Some(p) if matches!(&x.line.ast, Ast::Var(v) if v != "n" && !scopes[scope_of(k)].0.contains_key(v)) =>
            {
                // A fresh name for the value: nothing to compare; the next line skips it.
                anchor_of.push(
                    if lines[p].verdict.holds()
                        && !matches!(lines[p].verdict, Verdict::Alias { .. })
                    {
                        p
                    } else {
                        anchor_of[p]
                    },
                );
                Verdict::Alias {
                    name: match &x.line.ast {
                        Ast::Var(v) => v.clone(),
                        _ => String::new(),
                    },
                }
            }
            Some(p) => {
                // Compare with the line before if it held, else with the last line that did.
                let against = if lines[p].verdict.holds()
                    && !matches!(lines[p].verdict, Verdict::Alias { .. })
                {
                    p
                } else {
                    anchor_of[p]
                };
                compared[k] = Some(against);
                super::deadline::set_in(opt.time_limit);
                let v = step(
                    &mut rep,
                    &flat,
                    against,
                    k,
                    &limits,
                    &vals,
                    &cfgs[x.cfg],
                    &domains[x.cfg],
                    prec,
                    &scopes[scope_of(k)].0,
                    &redefined[scope_of(k)],
                    &f.substitutions,
                    opt,
                    &cache,
                );
                // An equation for a constant stated later is not a failed step of its chain: the
                // next line is an expression in that constant too, and is compared with it.
                let equation = flat[k + 1..].iter().enumerate().any(|(j, later)| {
                    later.prev.is_none()
                        && stated_value(&flat, k + 1 + j)
                        && scopes[scope_of(k)].0.contains_key(later.claim)
                        && mentions(&x.line.ast, later.claim)
                            != mentions(&flat[against].line.ast, later.claim)
                });
                anchor_of.push(if v.holds() || equation {
                    k
                } else {
                    anchor_of[p]
                });
                v
            }
        };
        let verdict = match verdict {
            Verdict::False { against, .. } if x.restates => Verdict::Undecided {
                against,
                reason: format!(
                    "{} is stated again with a value other than the one at line {against}: a new case, or a wrong restatement (give a new case its own name to have it checked)",
                    x.claim
                ),
            },
            v => v,
        };
        rep.holds = verdict.holds();
        lines.push(LineReport {
            line: x.line.line,
            column: x.line.column,
            claim: x.claim.to_string(),
            text: x.line.text.clone(),
            in_class: lowered[k].is_ok(),
            out_of_class: lowered[k].as_ref().err().map(ToString::to_string),
            verdict,
            report: rep,
        });
    }
    super::deadline::clear();
    let defined = |name: &str| scopes.iter().any(|s| s.0.contains_key(name));
    let solved = solve_equations(&flat, &compared, &defined, &mut lines);
    // Each line shown proved for all n, with the pair of lines the kernel proved equal: its own,
    // or for a value that solves an equation, the equation's.
    let proved = lines
        .iter()
        .enumerate()
        .filter(|(_, l)| {
            matches!(
                l.verdict,
                Verdict::Holds {
                    strength: Strength::Symbolic,
                    ..
                }
            )
        })
        .filter_map(|(i, l)| {
            let k = solved.iter().find(|(d, _)| *d == i).map_or(i, |(_, k)| *k);
            let a = compared[k]?;
            let mut report = lines[k].report.clone();
            report.number = l.line;
            report.subject = l.claim.clone();
            let sides = match (&lowered[a], &lowered[k]) {
                (Ok(x), Ok(y)) if report.symbolic == "proved" => Some((x.clone(), y.clone())),
                // x = x: true where x is defined, which its own conditions say.
                (Ok(x), Ok(y)) if report.symbolic == "identical expressions" => {
                    (report.lower_bound, report.excluded) = vals[k].as_ref()?.domain();
                    Some((x.clone(), y.clone()))
                }
                _ if report.symbolic == "identical expressions" => None,
                _ => return None,
            };
            Some(Proved { report, sides })
        })
        .collect();
    let first_failure = lines.iter().position(|l| !l.verdict.holds());
    let displays_checked = {
        let mut d: Vec<usize> = flat
            .iter()
            .zip(&lines)
            .filter(|(_, l)| l.verdict.is_step())
            .map(|(x, _)| x.line.display)
            .collect();
        d.dedup();
        d.len()
    };
    FileReport {
        path: path.to_string(),
        holds: first_failure.is_none(),
        first_failure,
        lines,
        exact_range: cfgs.first().map_or(opt.range, |c| c.exact),
        seed: opt.seed,
        digits: opt.digits,
        require: opt.require,
        domain_given: f.domain_given,
        unread: f.unread.clone(),
        measures: f.measures.clone(),
        displays: f.displays,
        displays_checked,
        error: None,
        proved,
    }
}

/// The index of a claim's first line that is a value: 1 when the chain begins with a second
/// bare name nothing defines (`F_2 = F^* = ∫ … = 2πB`), else 0.
fn leading_alias(c: &Claim, claims: &[Claim]) -> usize {
    match &c.lines[..] {
        [first, _, ..] if matches!(&first.ast, Ast::Var(v) if v != "n" && !claims.iter().any(|d| d.name == *v)) => {
            1
        }
        _ => 0,
    }
}

/// How a claim relates to earlier claims of its name.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Start {
    /// A name's first claim; or a derivation of its own for a name stated before (several
    /// lines: `r₂ = ∫_0^θ b(θ′) dθ′ = …` for a second density); or the value that solves the
    /// equation just before it (`1 = ∫_0^2 C r² dr = …`, then `C = 3/8` after an earlier
    /// `C = 1/2`): texts restate a symbol for a new case.
    New,
    /// The value stated again right after its own chain (`F &= …` then `F(n) = …`): the same
    /// claim, compared with its last line.
    Resumes,
    /// The value stated again after other claims (`x = cos(2πb)·√(1−a²)`, and later, for the
    /// sphere, `x = cos(2πb)·2√(a−a²)`): compared with the earlier value, and in force after
    /// it; when the two differ the text may mean a new case, so that is not decided, not false.
    Restates,
}

fn starts(claims: &[Claim]) -> Vec<Start> {
    claims
        .iter()
        .enumerate()
        .map(|(ci, c)| {
            let before = ci.checked_sub(1).map(|p| &claims[p]);
            let solves = before.is_some_and(|b| {
                b.name != c.name
                    && b.lines.iter().any(|l| mentions(&l.ast, &c.name))
                    && !b.lines.iter().all(|l| mentions(&l.ast, &c.name))
            });
            if !c.continues || c.rows > 1 || solves {
                Start::New
            } else if before.is_some_and(|b| b.name == c.name) {
                Start::Resumes
            } else {
                Start::Restates
            }
        })
        .collect()
}

/// Which of a name's definitions (claim indices `vs`, in order) is in force in claim `ci`: the
/// next one when it is a lone constant (no free variable but n) and every claim from `ci` to it
/// uses the name (the value solves the equations they state: `1 = C∫…`, `1 = C·π`, `C = 1/π`),
/// else the latest before it, else the first.
fn in_force(claims: &[Claim], name: &str, vs: &[usize], ci: usize) -> (usize, bool) {
    let uses = |c: &Claim| c.lines.iter().any(|l| mentions(&l.ast, name));
    let closed = |c: &Claim| {
        let mut free = BTreeSet::new();
        free_names(&c.lines[0].ast, &HashMap::new(), &mut free);
        free.iter().all(|v| v == "n")
    };
    if let Some(&next) = vs.iter().find(|&&v| v > ci)
        && claims[next].rows == 1
        && closed(&claims[next])
        && claims[ci..next].iter().all(uses)
    {
        return (next, true);
    }
    let v = vs
        .iter()
        .rev()
        .find(|&&v| v <= ci)
        .or(vs.first())
        .copied()
        .unwrap_or(ci);
    (v, false)
}

/// The definitions and lowered names of one scope: `key` picks the claim that defines each name,
/// and says whether that value is one that solves the scope's equations (see `in_force`).
fn scope(f: &DerivFile, key: &[(&str, (usize, bool))]) -> (HashMap<String, Ast>, Names) {
    let mut defs: HashMap<String, Ast> = HashMap::new();
    for (ci, c) in f.claims.iter().enumerate() {
        let chosen = match key.iter().find(|(n, _)| *n == c.name) {
            Some(&(_, (v, _))) => v == ci,
            None => !c.continues,
        };
        if chosen {
            let first = leading_alias(c, &f.claims);
            defs.insert(c.name.clone(), c.lines[first].ast.clone());
        }
    }
    // A letter that is an integration variable somewhere in the document is a variable there, and
    // a line `x = …` elsewhere is a substitution, not a value for every x (φ = 2π r₁ after
    // r₁ = ∫_0^φ …: r₁ is then the function of φ its chain derives).
    let mut bound = BTreeSet::new();
    for c in &f.claims {
        for l in &c.lines {
            integration_variables(&l.ast, &mut bound);
        }
    }
    // …except where the letter's value solves the equations the scope states (the median x of
    // a density, after `∫_0^2 x² dx` elsewhere).
    for k in &bound {
        if !key.iter().any(|(n, (_, solved))| n == k && *solved) {
            defs.remove(k);
        }
    }
    // Names that still refer to themselves through others (a change of variable stated both
    // ways between two names that no integral binds) stand for no value: they are variables.
    let cyclic: Vec<String> = defs
        .keys()
        .filter(|k| refers_to_itself(k, &defs))
        .cloned()
        .collect();
    for k in &cyclic {
        defs.remove(k);
    }
    let mut names = Names::new();
    loop {
        let before = names.len();
        for (k, d) in &defs {
            if names.contains_key(k) {
                continue;
            }
            if let Ok(e) = lower(d, &names) {
                names.insert(k.clone(), e);
            }
        }
        if names.len() == before {
            break;
        }
    }
    (defs, names)
}

/// Lines `a` and `k` with the prose substitutions stated before line `k` put in, the most
/// recent for each name, until their free names agree (at most four rounds: `v = a² + u²`, then
/// `u = tan θ′`): a blank report to check them in, the two expressions and what was used.
fn substituted(
    flat: &[Flat],
    a: usize,
    k: usize,
    defs: &HashMap<String, Ast>,
    subs: &[Substitution],
) -> Option<(StepReport, (Ast, Ast, String))> {
    let at = flat[k].line.line;
    let (mut x, mut y) = (flat[a].line.ast.clone(), flat[k].line.ast.clone());
    let mut used: Vec<&Substitution> = Vec::new();
    for _ in 0..4 {
        let (mut fa, mut fb) = (BTreeSet::new(), BTreeSet::new());
        free_names(&x, defs, &mut fa);
        free_names(&y, defs, &mut fb);
        let differ: BTreeSet<&String> = fa.symmetric_difference(&fb).collect();
        if differ.is_empty() {
            break;
        }
        let next: Vec<&Substitution> = differ
            .iter()
            .filter_map(|v| {
                subs.iter().rev().find(|s| {
                    s.name == **v && s.line <= at && !used.iter().any(|u| u.name == s.name)
                })
            })
            .collect();
        if next.is_empty() {
            return None;
        }
        for s in next {
            x = subst_var(&x, &s.name, &s.value);
            y = subst_var(&y, &s.name, &s.value);
            used.push(s);
        }
    }
    if used.is_empty() {
        return None;
    }
    let mut rep = StepReport::blank(
        k + 1,
        flat[k].claim,
        flat[k].line.text.clone(),
        Rule::Simplify,
        "",
    );
    rep.symbolic = String::new();
    let text = used
        .iter()
        .map(|s| format!("{} (line {})", s.text, s.line))
        .collect::<Vec<_>>()
        .join(", ");
    Some((rep, (x, y, text)))
}

/// The variables that integrals and brackets in `a` bind.
fn integration_variables(a: &Ast, out: &mut BTreeSet<String>) {
    let mut stack = vec![a];
    while let Some(x) = stack.pop() {
        match x {
            Ast::Num(_) | Ast::Var(_) | Ast::Pi => {}
            Ast::Neg(y) | Ast::Call(_, y) | Ast::Hemisphere(y) => stack.push(y),
            Ast::Add(y, z) | Ast::Sub(y, z) | Ast::Mul(y, z) | Ast::Div(y, z) | Ast::Pow(y, z) => {
                stack.push(y);
                stack.push(z);
            }
            Ast::Int { body, var, lo, hi } => {
                out.insert(var.clone());
                stack.extend([body.as_ref(), lo.as_ref(), hi.as_ref()]);
            }
            Ast::Bracket { body, var, lo, hi } => {
                if let Some(v) = var {
                    out.insert(v.clone());
                }
                stack.extend([body.as_ref(), lo.as_ref(), hi.as_ref()]);
            }
        }
    }
}

/// Whether the definition of `name` reaches `name` again through the definitions it mentions.
fn refers_to_itself(name: &str, defs: &HashMap<String, Ast>) -> bool {
    let mut seen = BTreeSet::new();
    let mut stack = vec![name.to_string()];
    while let Some(k) = stack.pop() {
        let Some(d) = defs.get(&k) else { continue };
        let mut out = BTreeSet::new();
        free_names(d, &HashMap::new(), &mut out);
        for m in out {
            if m == name {
                return true;
            }
            if defs.contains_key(&m) && seen.insert(m.clone()) {
                stack.push(m);
            }
        }
    }
    false
}

/// Whether two values agree to `digits` significant digits of the larger.
fn relatively_close(x: &Float, y: &Float, digits: u64) -> bool {
    use rug::ops::Pow;
    let prec = x.prec();
    let tol = Float::with_val(64, 10).pow(-(digits as i32));
    let scale = Float::with_val(prec, x.abs_ref()).max(&Float::with_val(prec, y.abs_ref()));
    Float::with_val(prec, x - y).abs() <= Float::with_val(prec, &scale * &tol)
}

/// Whether `a` mentions the free name `v`.
fn mentions(a: &Ast, v: &str) -> bool {
    // Where it occurs as written, outside the variables integrals and brackets name: a bracket
    // without one (`C·[r²/2]_0^2` written `C r²/2 |_0^2`) mentions every name in its body.
    match a {
        Ast::Var(s) => s == v,
        Ast::Num(_) | Ast::Pi => false,
        Ast::Neg(y) | Ast::Call(_, y) => mentions(y, v),
        Ast::Hemisphere(y) => v != "θ" && v != "φ" && mentions(y, v),
        Ast::Add(y, z) | Ast::Sub(y, z) | Ast::Mul(y, z) | Ast::Div(y, z) | Ast::Pow(y, z) => {
            mentions(y, v) || mentions(z, v)
        }
        Ast::Int { body, var, lo, hi } => {
            mentions(lo, v) || mentions(hi, v) || (var != v && mentions(body, v))
        }
        Ast::Bracket { body, var, lo, hi } => {
            mentions(lo, v) || mentions(hi, v) || (var.as_deref() != Some(v) && mentions(body, v))
        }
    }
}

/// Whether `v` occurs in `a` only as a factor of the top-level product (C, C², −C·X/Y), never
/// in a sum, a denominator, a function's argument or an integral: how an unknown constant C
/// appears in `1 = C∫_Ω cos θ dω`.
fn only_outside(a: &Ast, v: &str) -> bool {
    let is_v = |x: &Ast| match x {
        Ast::Var(s) => s == v,
        // C², C^{1/2}: a power of the unknown with a constant exponent.
        Ast::Pow(b, e) => matches!(b.as_ref(), Ast::Var(s) if s == v) && !mentions(e, v),
        _ => false,
    };
    match a {
        _ if is_v(a) => true,
        Ast::Mul(x, y) => {
            (is_v(x) || only_outside(x, v)) && !mentions(y, v)
                || (is_v(y) || only_outside(y, v)) && !mentions(x, v)
        }
        Ast::Div(x, y) => only_outside(x, v) && !mentions(y, v),
        Ast::Neg(x) => only_outside(x, v),
        _ => false,
    }
}

/// A name that makes the step an equation rather than an identity: free, on one side only, and
/// there only as a constant of the arithmetic (`1 = Cπ`, `2x = 1`).
fn unknown_constant(a: &Ast, b: &Ast, defs: &HashMap<String, Ast>) -> Option<String> {
    let mut free = BTreeSet::new();
    free_names(a, defs, &mut free);
    free_names(b, defs, &mut free);
    free.into_iter().find(|v| {
        let (ia, ib) = (mentions(a, v), mentions(b, v));
        ia != ib && only_outside(if ia { a } else { b }, v)
    })
}

/// Whether line `d` states a value and nothing more: a claim of one line (`C = 1/π`), not one
/// whose chain goes on (`I = ∫ … = 1/(n+1)` is a name for an integral that is then derived).
fn stated_value(flat: &[Flat], d: usize) -> bool {
    flat[d].prev.is_none()
        && flat[d].lone
        && flat.get(d + 1).is_none_or(|next| next.prev != Some(d))
}

/// Equations solved in a later step: where an earlier chain states an equation in a constant C
/// (one side mentions C, the other does not) and a later one-line claim states `C = value`, the
/// equation
/// was checked with C at that value; its verdict becomes the value's, at the line that states
/// it, and the equation itself is reported as solved there.
fn solve_equations(
    flat: &[Flat],
    compared: &[Option<usize>],
    defined: &dyn Fn(&str) -> bool,
    lines: &mut [LineReport],
) -> Vec<(usize, usize)> {
    let mut solved = Vec::new();
    for d in 0..flat.len() {
        let name = flat[d].claim;
        if lines[d].verdict != Verdict::Definition || !defined(name) || !stated_value(flat, d) {
            continue;
        }
        // The nearest equation before it, after the name's previous value.
        let since = (0..d)
            .rev()
            .find(|&k| flat[k].claim == name && stated_value(flat, k))
            .map_or(0, |k| k + 1);
        let Some(k) = (since..d).rev().find(|&k| {
            flat[k].claim != name
                && lines[k].verdict.is_step()
                && compared[k].is_some_and(|a| {
                    mentions(&flat[k].line.ast, name) != mentions(&flat[a].line.ast, name)
                })
        }) else {
            continue;
        };
        let eq_line = flat[k].line.line;
        let verdict = match lines[k].verdict.clone() {
            Verdict::Holds {
                strength, detail, ..
            } => Verdict::Holds {
                strength,
                against: eq_line,
                detail: format!("solves the equation of line {eq_line} for {name}: {detail}"),
            },
            Verdict::False { witness, .. } => Verdict::False {
                against: eq_line,
                witness,
            },
            Verdict::Undecided { reason, .. } => Verdict::Undecided {
                against: eq_line,
                reason: format!("the equation of line {eq_line} for {name}: {reason}"),
            },
            other => other,
        };
        lines[d].report = lines[k].report.clone();
        lines[d].verdict = verdict;
        lines[k].verdict = Verdict::Equation {
            unknown: name.to_string(),
            solved_at: flat[d].line.line,
        };
        solved.push((d, k));
    }
    solved
}

/// The verdict on line `k` compared with line `a`.
#[allow(clippy::too_many_arguments)]
fn step(
    rep: &mut StepReport,
    flat: &[Flat],
    a: usize,
    k: usize,
    limits: &[Result<(), LimitExceeded>],
    vals: &[Option<Vals>],
    cfg: &CheckConfig,
    domain: &Domain,
    prec: u32,
    defs: &HashMap<String, Ast>,
    redefined: &BTreeMap<&str, Vec<(usize, usize)>>,
    subs: &[Substitution],
    opt: &Options,
    cache: &NumericCache,
) -> Verdict {
    let against = flat[a].line.line;
    for lim in [&limits[a], &limits[k]] {
        if let Err(m) = lim {
            return Verdict::Undecided {
                against,
                reason: format!("beyond the checker's limits: {m}"),
            };
        }
    }
    if flat[a].line.ast == flat[k].line.ast {
        rep.symbolic = "identical expressions".into();
        rep.settle(true, true);
        return Verdict::Holds {
            strength: Strength::Symbolic,
            against,
            detail: "identical to the line it is compared with".into(),
        };
    }
    let as_written = |rep: &mut StepReport| {
        numeric_only(
            rep,
            &flat[a].line.ast,
            &flat[k].line.ast,
            cfg,
            prec,
            defs,
            domain,
            cache,
        )
    };
    match (&vals[a], &vals[k]) {
        (Some(x), Some(y)) => {
            compare(rep, x, y, cfg);
            let numeric_witness_only = !rep.holds
                && rep.symbolic != "refuted"
                && rep.witness.as_ref().is_some_and(|w| w.n.contains('/'));
            if numeric_witness_only {
                // Refuted at a real point only, with nothing exact against it: decide it on the
                // lines as written, where the tolerance accounts for terms that cancel.
                rep.witness = None;
                rep.numeric_checked = 0;
                rep.exact_checked = 0;
                as_written(rep);
            }
        }
        _ => as_written(rep),
    }
    // Under an integer domain only the integers count: a symbolic difference between the real
    // functions refutes nothing that the exact check does not.
    if domain.integer && rep.symbolic == "refuted" && rep.witness.is_none() {
        rep.symbolic = "differs as a function of real n; equal at every integer checked".into();
        rep.settle(true, false);
    }
    if !rep.holds {
        if let Some(c) = unknown_constant(&flat[a].line.ast, &flat[k].line.ast, defs) {
            return Verdict::Undecided {
                against,
                reason: format!(
                    "an equation in the unknown {c}, not an identity: state its value ({c} = …) in a later line to have it solved and checked"
                ),
            };
        }
        let (mut fa, mut fb) = (BTreeSet::new(), BTreeSet::new());
        free_names(&flat[a].line.ast, defs, &mut fa);
        free_names(&flat[k].line.ast, defs, &mut fb);
        let only_a: Vec<&String> = fa.difference(&fb).collect();
        let only_b: Vec<&String> = fb.difference(&fa).collect();
        if !only_a.is_empty() && !only_b.is_empty() {
            // A substitution the text states in prose (`back-substituting $v = a^2 + u^2$`)
            // may join the two: checked with it put in.
            if let Some((mut with, used)) = substituted(flat, a, k, defs, subs)
                && {
                    numeric_only(&mut with, &used.0, &used.1, cfg, prec, defs, domain, cache);
                    with.holds && with.strength != Strength::Unchecked
                }
            {
                let detail = format!(
                    "with {} substituted: agrees to {} digits at {} points",
                    used.2, cfg.digits, with.numeric_checked
                );
                *rep = with;
                return Verdict::Holds {
                    strength: rep.strength,
                    against,
                    detail,
                };
            }
            // I on one side and B on the other: two names for what the text may treat as one
            // quantity; as independent variables the step would be refuted for a renaming.
            return Verdict::Undecided {
                against,
                reason: format!(
                    "the two lines use different free names ({} before, {} here): if they name the same quantity, write it one way",
                    only_a
                        .iter()
                        .map(|s| s.as_str())
                        .collect::<Vec<_>>()
                        .join(", "),
                    only_b
                        .iter()
                        .map(|s| s.as_str())
                        .collect::<Vec<_>>()
                        .join(", ")
                ),
            };
        }
        // A symbol the text defines for several cases (r₂ for one density, then another) may,
        // in a relation outside its own chains, mean a case whose definition the text left out
        // ("the same steps give cos θ = 1 − r₂").
        // Not when the step's own section states the name once, before it: that is the case
        // it means.
        let settled = |at: &[(usize, usize)]| {
            let here: Vec<usize> = at
                .iter()
                .filter(|(_, s)| *s == flat[k].section)
                .map(|(l, _)| *l)
                .collect();
            matches!(here[..], [l] if l <= flat[k].line.line)
        };
        if let Some((name, at)) = redefined.iter().find(|(name, at)| {
            flat[k].claim != **name
                && !settled(at)
                && (mentions(&flat[a].line.ast, name) || mentions(&flat[k].line.ast, name))
        }) {
            return Verdict::Undecided {
                against,
                reason: format!(
                    "false if {name} is the one in force here, but the text defines {name} {} times (lines {}): if this line means another case, state its definition before it",
                    at.len(),
                    at.iter()
                        .map(|(l, _)| l.to_string())
                        .collect::<Vec<_>>()
                        .join(", ")
                ),
            };
        }
        return Verdict::False {
            against,
            witness: rep.witness.clone(),
        };
    }
    let detail = match rep.strength {
        Strength::Symbolic => rep.verdict(),
        Strength::Exact => format!(
            "exact at {} integers n in {}..={}",
            rep.exact_checked, cfg.exact.0, cfg.exact.1
        ),
        Strength::Numeric => format!(
            "agrees to {} digits at {} points",
            cfg.digits, rep.numeric_checked
        ),
        Strength::Unchecked if super::deadline::expired() => {
            return Verdict::Undecided {
                against,
                reason: format!(
                    "not decided: time limit ({} s a step; --time-limit raises it)",
                    opt.time_limit.as_secs_f64()
                ),
            };
        }
        Strength::Unchecked => {
            return Verdict::Undecided {
                against,
                reason: format!("no check could decide it: {}", rep.symbolic),
            };
        }
    };
    if rep.strength < opt.require {
        return Verdict::Undecided {
            against,
            reason: format!(
                "confirmed only at strength {} ({detail}); --require {} asks for more",
                strength_name(rep.strength),
                strength_name(opt.require)
            ),
        };
    }
    Verdict::Holds {
        strength: rep.strength,
        against,
        detail,
    }
}

/// The name of a strength as `--require` spells it.
pub fn strength_name(s: Strength) -> &'static str {
    match s {
        Strength::Symbolic => "symbolic",
        Strength::Exact => "exact",
        Strength::Numeric => "numeric",
        Strength::Unchecked => "unchecked",
    }
}

/// The free names of a line other than n and the claims: the variables of an identity such as
/// 2cos²h − 1 = cos 2h, sampled like n.
fn free_names(a: &Ast, defs: &HashMap<String, Ast>, out: &mut BTreeSet<String>) {
    let mut stack: Vec<(&Ast, Vec<String>)> = vec![(a, Vec::new())];
    // Names whose definitions were entered: their free names are the line's too (L₀ = √π(1 −
    // cos α) makes α a variable of every line that uses L₀).
    let mut entered: BTreeSet<&str> = BTreeSet::new();
    while let Some((x, bound)) = stack.pop() {
        match x {
            Ast::Var(s) => {
                if bound.contains(s) || s == "n" {
                    continue;
                }
                match defs.get(s) {
                    Some(d) => {
                        if entered.insert(s.as_str()) {
                            stack.push((d, Vec::new()));
                        }
                    }
                    None => {
                        out.insert(s.clone());
                    }
                }
            }
            Ast::Num(_) | Ast::Pi => {}
            Ast::Neg(y) | Ast::Call(_, y) => stack.push((y, bound)),
            Ast::Hemisphere(y) => {
                let mut b = bound.clone();
                b.push("θ".into());
                b.push("φ".into());
                stack.push((y, b));
            }
            Ast::Add(y, z) | Ast::Sub(y, z) | Ast::Mul(y, z) | Ast::Div(y, z) | Ast::Pow(y, z) => {
                stack.push((y, bound.clone()));
                stack.push((z, bound));
            }
            Ast::Int { body, var, lo, hi } => {
                stack.push((lo, bound.clone()));
                stack.push((hi, bound.clone()));
                let mut b = bound;
                b.push(var.clone());
                stack.push((body, b));
            }
            Ast::Bracket { body, var, lo, hi } => {
                stack.push((lo, bound.clone()));
                stack.push((hi, bound.clone()));
                let mut b = bound;
                // An inferred bracket variable: the body's single free name is bound.
                match var {
                    Some(v) => b.push(v.clone()),
                    None => {
                        let mut inner = BTreeSet::new();
                        free_names(body, defs, &mut inner);
                        b.extend(inner);
                    }
                }
                stack.push((body, b));
            }
        }
    }
}

/// Numeric values of lines outside the class, by (expression, point, sampled free variables): a
/// line compared twice (with the line before and after it), or an expression written on several
/// lines, is evaluated once.
type NumericCache = std::sync::Mutex<HashMap<(String, String, String), Result<Float, EvalError>>>;

/// The numeric check for lines outside the class: both sides by direct evaluation at the sample
/// points (every integer of the range for an integer domain), compared to D digits; and exactly
/// at each integer n where fixing n brings both lines into the class.
#[allow(clippy::too_many_arguments)]
fn numeric_only(
    rep: &mut StepReport,
    a: &Ast,
    b: &Ast,
    cfg: &CheckConfig,
    prec: u32,
    defs: &HashMap<String, Ast>,
    domain: &Domain,
    cache: &NumericCache,
) {
    rep.symbolic = "not decided (outside the symbolic class)".into();
    // Exact at each integer n: with n fixed, exponents such as n² become constants and the line
    // may fall in the class after all.
    let mut exact_ns = BTreeSet::new();
    let (lo, hi) = cfg.exact;
    let mut order: Vec<i64> = (lo..=hi)
        .filter(|n| domain.contains(&Rational::from(*n)))
        .collect();
    order.sort_by_key(|n| (n.unsigned_abs(), *n < 0));
    for &n in &order {
        if super::deadline::expired() {
            break;
        }
        let (Ok(x), Ok(y)) = (lower_at(a, n, defs), lower_at(b, n, defs)) else {
            continue;
        };
        if let (Ok(x), Ok(y)) = (x.eval_exact(n), y.eval_exact(n)) {
            rep.exact_checked += 1;
            exact_ns.insert(n);
            if x != y {
                rep.witness = Some(Witness {
                    n: n.to_string(),
                    lhs: x.to_string(),
                    rhs: y.to_string(),
                });
                break;
            }
        }
    }
    // Numeric at the points the exact check did not settle.
    let points: Vec<Rational> = if domain.integer {
        order
            .iter()
            .filter(|n| !exact_ns.contains(n))
            .map(|n| Rational::from(*n))
            .collect()
    } else {
        cfg.points.clone()
    };
    let mut free = BTreeSet::new();
    free_names(a, defs, &mut free);
    free_names(b, defs, &mut free);
    let free: Vec<String> = free.into_iter().collect();
    type Sides = (
        Rational,
        Vec<Float>,
        Result<Float, EvalError>,
        Result<Float, EvalError>,
    );
    let results: Vec<Sides> = if rep.witness.is_some() {
        Vec::new()
    } else {
        points
            .par_iter()
            .enumerate()
            .map(|(i, p)| {
                // Free variables at generic points in (0, 1.3): inside every lobe's range of angles.
                let vars: Vec<Float> = (0..free.len())
                    .map(|j| {
                        let q = Rational::from((1 + 7 * (i as i64 + 1) + 13 * j as i64, 97))
                            + Rational::from((j as i64, 7));
                        Float::with_val(prec, q)
                    })
                    .collect();
                let env: Vec<(String, Float)> = free.iter().cloned().zip(vars.clone()).collect();
                let key = |ast: &Ast| (ast.to_string(), format!("{p}#{i}"), free.join(","));
                let value = |ast: &Ast| {
                    if let Some(v) = cache.lock().expect("cache").get(&key(ast)) {
                        return v.clone();
                    }
                    let v = eval_numeric(ast, p, prec, defs, &env);
                    cache.lock().expect("cache").insert(key(ast), v.clone());
                    v
                };
                (p.clone(), vars, value(a), value(b))
            })
            .collect()
    };
    let mut failed = rep.witness.is_some();
    let mut undecided: Option<String> = None;
    for (p, vars, x, y) in results {
        match (x, y) {
            (Ok(x), Ok(y)) if x.is_finite() && y.is_finite() => {
                // Where the values disagree relatively, they may both be the noise of terms that
                // cancel: the tolerance is then relative to the largest term, not to the result.
                let floor = (!relatively_close(&x, &y, cfg.digits)).then(|| {
                    let env: Vec<(String, Float)> =
                        free.iter().cloned().zip(vars.iter().cloned()).collect();
                    let m = |ast: &Ast| magnitude(ast, &p, prec, defs, &env);
                    Float::with_val(prec, m(a)).max(&Float::with_val(prec, m(b)))
                });
                failed |= !rep.numeric_agree(&p, &x, &y, cfg.digits, floor.as_ref());
            }
            (Ok(_), Ok(_)) => {
                undecided.get_or_insert_with(|| format!("at n = {p} a side is not finite"));
            }
            (Err(e), _) | (_, Err(e)) => {
                undecided.get_or_insert_with(|| format!("at n = {p}: {e}"));
            }
        }
    }
    if let Some(u) = &undecided {
        rep.symbolic = format!("not decided (outside the symbolic class); numeric: {u}");
    }
    rep.settle(!failed, false);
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
    subst_var(a, "n", &Ast::Num(Rational::from(n)))
}
