//! `verify`: for every lobe and integer n in a range, the two exact routes agree exactly, and the
//! digits printed and route (a)'s digits equal those of route (b), direct integration.
//!
//! Checks per (lobe, n) in the lobe's domain:
//!
//! 0. **symbolic** — the lobe's built-in derivation ([`crate::derivation::builtin`]) holds step by
//!    step for all n outside its side conditions (reported as a column, e.g. "all n except −2, −4");
//! 1. **routes** — route (a), the derived closed form evaluated exactly
//!    ([`crate::derivation::builtin::energy`]), equals route (b), direct
//!    integration ([`crate::lobe::direct`]), as exact numbers in Q(√2)(+ ln 2);
//! 2. **binomial** — for even 0 ≤ n ≤ [`BINOMIAL_MAX_N`] on the Blinn-Phong lobes, a third exact
//!    route (binomial expansion in t) equals route (b);
//! 3. **energy digits** / 4. **factor digits** — E(n) and F(n) correctly rounded to D digits from
//!    route (b), the direct integral's exact value (A + B√2)/(L·π) (or its ln 2 form), enclosed in
//!    interval arithmetic and rounded by the Ziv loop, equal the digits `factor` prints
//!    ([`crate::lobe::digits`], from the closed form of docs/math.md) — direct integration shares
//!    no formula with it — and the digits of the real-n evaluation ([`crate::lobe::float`]:
//!    2^(−n/2) by exp2, no Q(√2) arithmetic), which shares no evaluation code with the exact
//!    values but the interval type; and route (a)'s digits where route (a) differs from (b).
//!
//! Exponents outside a lobe's domain are skipped and counted, after checking that route (b) also
//! finds the integral divergent there.

use std::time::Instant;

use rayon::prelude::*;
use rug::Rational;
use serde::Serialize;

use crate::derivation::{builtin, check};
use crate::lobe::closed::ClosedForm;
use crate::lobe::float::{ExactValue, energy_approx, exact_approx, factor_approx};
use crate::lobe::{Energy, Exponent, Lobe, MAX_EXACT_N, Quantity, direct};
use crate::lobe::{Error, Result};
use crate::numeric::{Decimal, round_to_digits};

/// The largest n for the binomial route (its cost grows like n²).
pub const BINOMIAL_MAX_N: i64 = 512;
/// The longest exponent range one `verify` run accepts.
pub const MAX_RANGE_LEN: u64 = 200_001;

/// What to verify.
#[derive(Clone, Debug)]
pub struct Config {
    /// Lobes, in order.
    pub lobes: Vec<Lobe>,
    /// First exponent.
    pub start: i64,
    /// Last exponent (inclusive).
    pub end: i64,
    /// Significant digits for the float checks.
    pub digits: u64,
}

impl Config {
    /// Validates the range and digits.
    ///
    /// # Errors
    /// [`Error::ReversedRange`], [`Error::ExponentOutOfRange`], [`Error::RangeTooLong`], and
    /// [`crate::numeric::Error::DigitsOutOfRange`] inside [`Error::Numeric`].
    pub fn new(lobes: Vec<Lobe>, start: i64, end: i64, digits: u64) -> Result<Self> {
        crate::lobe::checked_range(start, end, MAX_EXACT_N, MAX_RANGE_LEN, "verify")?;
        crate::numeric::precision::check_digits(digits)?;
        Ok(Config {
            lobes,
            start,
            end,
            digits,
        })
    }
}

/// The kind of a check.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum Check {
    /// Closed form = direct integration, exactly.
    Routes,
    /// Binomial expansion = direct integration, exactly.
    Binomial,
    /// Both routes agree the integral diverges.
    Divergence,
    /// E to D digits from route (a) and as printed = E from route (b)'s exact value.
    EnergyDigits,
    /// F to D digits from route (a) and as printed = F from route (b)'s exact value.
    FactorDigits,
}

/// A failed check: the witness exponent and the two values that differ.
#[derive(Clone, Debug, PartialEq, Eq, Serialize)]
pub struct Failure {
    /// The lobe.
    pub lobe: Lobe,
    /// The witness exponent.
    pub n: i64,
    /// Which check.
    pub check: Check,
    /// The first value (route (a) or the printed digits).
    pub expected: String,
    /// The second value (route (b), direct integration).
    pub got: String,
}

/// One lobe's results.
#[derive(Clone, Debug, Serialize)]
pub struct LobeReport {
    /// The lobe.
    pub lobe: Lobe,
    /// First exponent.
    pub start: i64,
    /// Last exponent.
    pub end: i64,
    /// Exponents outside the domain (skipped after the divergence check).
    pub skipped: u64,
    /// Checks run.
    pub checks: u64,
    /// Checks passed.
    pub passed: u64,
    /// Failures, by increasing n (all of them; printing may truncate).
    pub failures: Vec<Failure>,
    /// The symbolic verdict on the lobe's derivation: `all n except −2, −4`, `all n > −1`.
    pub symbolic: String,
    /// The derivation's certificate re-verified by the independent checker
    /// ([`crate::certificate`]): `accepted: 7 steps, 9 facts`, or why it was rejected.
    pub certificate: String,
    /// Whether the checker accepted every step of the certificate.
    pub certified: bool,
    /// Wall time for this lobe, seconds (not part of any golden output).
    pub seconds: f64,
}

/// The whole run.
#[derive(Clone, Debug, Serialize)]
pub struct Report {
    /// Significant digits of the float checks.
    pub digits: u64,
    /// Strength of the verdict, as docs/math.md (§ What "checked" means) defines it.
    pub strength: &'static str,
    /// Per lobe.
    pub lobes: Vec<LobeReport>,
}

impl Report {
    /// Whether every check passed.
    pub fn passed(&self) -> bool {
        self.lobes
            .iter()
            .all(|l| l.failures.is_empty() && l.certified)
    }
    /// Total checks run.
    pub fn checks(&self) -> u64 {
        self.lobes.iter().map(|l| l.checks).sum()
    }
    /// Total failures: failed checks, and derivations whose certificate was not accepted.
    pub fn failed(&self) -> u64 {
        self.lobes
            .iter()
            .map(|l| l.failures.len() as u64 + u64::from(!l.certified))
            .sum()
    }
}

/// Runs the checks with the built-in closed forms; `progress` is called once per exponent done.
pub fn run(cfg: &Config, progress: &(dyn Fn() + Sync)) -> Report {
    run_with(
        cfg,
        crate::derivation::builtin::energy::<Rational>,
        crate::lobe::digits,
        progress,
    )
}

/// The printed digits under test: [`crate::lobe::digits`] in [`run`].
pub type Printed = fn(Lobe, Quantity, &Exponent, u64) -> Result<Decimal>;

/// Runs the checks with a given closed form and printed-digits function (tests substitute wrong
/// ones).
pub fn run_with(
    cfg: &Config,
    closed_form: ClosedForm<Rational>,
    printed: Printed,
    progress: &(dyn Fn() + Sync),
) -> Report {
    let lobes = cfg
        .lobes
        .iter()
        .map(|&lobe| {
            let t0 = Instant::now();
            let outcomes: Vec<Outcome> = (cfg.start..=cfg.end)
                .into_par_iter()
                .map(|n| {
                    let o = check_one(lobe, n, cfg.digits, closed_form, printed);
                    progress();
                    o
                })
                .collect();
            let mut rep = LobeReport {
                lobe,
                start: cfg.start,
                end: cfg.end,
                skipped: 0,
                checks: 0,
                passed: 0,
                failures: Vec::new(),
                symbolic: String::new(),
                certificate: String::new(),
                certified: false,
                seconds: 0.0,
            };
            (rep.symbolic, rep.certificate, rep.certified) = symbolic_verdict(lobe);
            for o in outcomes {
                rep.skipped += u64::from(o.skipped);
                rep.checks += o.checks;
                rep.passed += o.checks - o.failures.len() as u64;
                rep.failures.extend(o.failures);
            }
            rep.seconds = t0.elapsed().as_secs_f64();
            rep
        })
        .collect();
    Report {
        digits: cfg.digits,
        strength: "exact for each integer n",
        lobes,
    }
}

/// The derivation of `lobe`, checked symbolically (cheap: canonical forms only), and its
/// certificate re-verified by the independent checker: the verdict, the checker's, and whether
/// the checker accepted every step without leaving one uncertified.
pub fn symbolic_verdict(lobe: Lobe) -> (String, String, bool) {
    match builtin::derivation(lobe) {
        Ok(d) => {
            let r = check::check(&d, &check::CheckConfig::symbolic_only(), None);
            let (text, ok) = match crate::certificate::check(&check::certificate(&d, &r)) {
                Ok(a) if a.uncertified == 0 => (
                    format!("accepted: {} steps, {} facts", a.steps, a.facts),
                    true,
                ),
                Ok(a) => (format!("{} steps not carried", a.uncertified), false),
                Err(e) => (format!("rejected: {e}"), false),
            };
            (r.symbolic_summary(), text, ok)
        }
        Err(e) => (
            format!("not derived: {e}: {}", e.source),
            String::new(),
            false,
        ),
    }
}

struct Outcome {
    skipped: bool,
    checks: u64,
    failures: Vec<Failure>,
}

fn check_one(
    lobe: Lobe,
    n: i64,
    digits: u64,
    closed_form: ClosedForm<Rational>,
    printed: Printed,
) -> Outcome {
    let mut out = Outcome {
        skipped: false,
        checks: 0,
        failures: Vec::new(),
    };
    let mut fail = |check, expected: String, got: String| {
        out.failures.push(Failure {
            lobe,
            n,
            check,
            expected: clip(expected),
            got: clip(got),
        });
    };
    let a = closed_form(lobe, n);
    let b = direct::energy::<Rational>(lobe, n);
    let (a, b) = match (a, b) {
        (Ok(a), Ok(b)) => (a, b),
        (Err(Error::Diverges { .. }), Err(Error::Diverges { .. })) => {
            out.checks = 1;
            out.skipped = true;
            return out;
        }
        (a, b) => {
            let show =
                |r: Result<Energy<Rational>>| r.map_or_else(|e| e.to_string(), |v| v.to_string());
            out.checks = 1;
            fail(Check::Divergence, show(a), show(b));
            return out;
        }
    };
    out.checks += 1;
    if a != b {
        fail(Check::Routes, a.to_string(), b.to_string());
    }
    if let Some(c) = (n <= BINOMIAL_MAX_N)
        .then(|| direct::energy_binomial::<Rational>(lobe, n))
        .flatten()
    {
        out.checks += 1;
        if c != b {
            fail(Check::Binomial, b.to_string(), c.to_string());
        }
    }
    // Digits. The reference is route (b), the direct integral's exact value E = π(A + B√2)/L,
    // enclosed and rounded (F as 1/E: the exact inverse of a + b√2 with thousands of bits would
    // cost more than all the rest). Held to it:
    // - the digits `factor` prints (lobe::digits: the closed form of docs/math.md, exactly, and
    //   F as its exact inverse, or as 1/E once E's numbers outgrow the working precision) —
    //   direct integration shares no formula with it;
    // - the real-n evaluation of lobe/float.rs at this n (2^(−n/2) by exp2, the 0/0 points by
    //   expm1), which shares no code with the exact values' evaluation but the ball type;
    // - route (a)'s digits, when route (a) differs from (b) (equal exact values give equal digits).
    let printed_n = Exponent::from_integer(n);
    let nq = Rational::from(n);
    let pairs = [
        (
            Check::EnergyDigits,
            ExactValue::Energy(&a),
            ExactValue::Energy(&b),
            Quantity::Energy,
        ),
        (
            Check::FactorDigits,
            ExactValue::FactorOf(&a),
            ExactValue::FactorOf(&b),
            Quantity::Factor,
        ),
    ];
    let show = |r: &Result<Decimal>| r.as_ref().map_or_else(|e| e.to_string(), |d| d.to_string());
    for (check, closed, direct, quantity) in pairs {
        out.checks += 1;
        let from_direct = round_to_digits(digits, 0, |p| Ok(exact_approx(direct, p)));
        let from_closed =
            (a != b).then(|| round_to_digits(digits, 0, |p| Ok(exact_approx(closed, p))));
        let printed = printed(lobe, quantity, &printed_n, digits);
        let from_real = round_to_digits(digits, 0, |p| match quantity {
            Quantity::Energy => energy_approx(lobe, &nq, p),
            Quantity::Factor => factor_approx(lobe, &nq, p),
        });
        for side in [from_closed.as_ref(), Some(&printed), Some(&from_real)]
            .into_iter()
            .flatten()
        {
            match (side, &from_direct) {
                (Ok(x), Ok(y)) if x == y => {}
                _ => {
                    fail(check, show(side), show(&from_direct));
                    break;
                }
            }
        }
    }
    out
}

fn clip(s: String) -> String {
    const MAX: usize = 400;
    if s.chars().count() <= MAX {
        s
    } else {
        let head: String = s.chars().take(MAX).collect();
        format!("{head}… ({} characters)", s.chars().count())
    }
}

/// The number of exponents a config covers per lobe (for progress bars).
pub fn exponents(cfg: &Config) -> u64 {
    (cfg.end - cfg.start) as u64 + 1
}
