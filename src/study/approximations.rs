//! Common approximations of F(n) against the exact factor: relative error r(n) = A(n)/F(n) − 1
//! over n ≥ 0, its extremes located to 10 digits (golden-section search on r at 200 bits, inside
//! the bracket of the best point of a scan), and whether it over- or underestimates (energy gain
//! or loss).
//!
//! ```
//! use brdfnorm::{lobe::Lobe, study::approximations};
//! let a = &approximations::for_lobe(Lobe::BlinnPhongBrdf)[0]; // (n+8)/(8π)
//! let r = approximations::analyze(a).unwrap();
//! let over = r.over.unwrap();
//! assert!((over.rel - 0.075).abs() < 0.005);
//! assert_eq!(over.at, "8.763741419"); // near 8.8, to 10 digits
//! ```

use rug::float::Constant;
use rug::{Float, Rational};
use serde::Serialize;

use super::{Error, Result};
use crate::lobe::Lobe;
use crate::lobe::float::factor_approx;

const P: u32 = 200;

/// What the figures of [`analyze`] and [`errors_at`] are, and how far they hold.
pub const FIGURES: &str = "F(n) (enclosed at 200 bits) and A(n) (evaluated at 200 bits) are shown \
    rounded to 10 digits; r(n) = A(n)/F(n) − 1 from the same values, printed from its f64 rounding: the digits shown are r's own to within one unit \
    in the last place (an estimate of r to those digits, not a correctly rounded value). Where \
    an extreme lies is a golden-section estimate to 10 digits inside the best bracket of a \
    1 101-point scan of n (0 to 40 in steps of 1/20, then 300 log-spaced points to 10⁶): \
    r is taken to have one extreme in that bracket, which the scan shows but does not prove.";

/// |r| below this is the 200-bit evaluation's rounding, not an error of the approximation.
pub const EXACT_BELOW: f64 = 1e-55;

/// Where an approximation comes from: a typed value, worded by the report.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum Origin {
    /// The Blinn–Phong BRDF normalization quoted in real-time rendering texts and engines.
    QuotedInEngines,
    /// The leading term of the exact factor alone: the lobe's factor without the cosine, for
    /// large n.
    LeadingTerm,
    /// The large-n asymptotic form of the exact factor, whose error is of the order of 2^(−n/2).
    Asymptotic,
    /// The exact factor without its exponentially small term 2^(−(n+2)/2).
    WithoutExponentialTerm,
    /// The factor (or, with `approximation`, the approximation) of the lobe `from`, applied to
    /// this one.
    OtherLobe {
        /// The lobe whose factor it is.
        from: Lobe,
        /// Whether it is that lobe's approximation rather than its exact factor.
        approximation: bool,
    },
}

/// An approximation of F(n) for one lobe.
#[derive(Clone, Debug, Serialize)]
pub struct Approximation {
    /// The lobe it stands in for.
    pub lobe: Lobe,
    /// The formula.
    pub formula: &'static str,
    /// Where it comes from or why it is used.
    pub source: Origin,
    /// The smallest n it is analysed from.
    pub from: f64,
    #[serde(skip)]
    eval: fn(&Float) -> Float,
    /// π·A(n), exactly: every approximation in use is a rational function over π, so at an
    /// integer n it equals F(n) exactly iff π·F(n) is this rational.
    #[serde(skip)]
    times_pi: fn(&Rational) -> Rational,
}

fn over_8pi(x: Float) -> Float {
    x / (Float::with_val(P, Constant::Pi) * 8u32)
}

fn over_2pi(x: Float) -> Float {
    x / (Float::with_val(P, Constant::Pi) * 2u32)
}

/// The approximations for a lobe, most widely used first.
pub fn for_lobe(lobe: Lobe) -> Vec<Approximation> {
    let a = |formula, source, from, eval, times_pi| Approximation {
        lobe,
        formula,
        source,
        from,
        eval,
        times_pi,
    };
    match lobe {
        Lobe::BlinnPhongBrdf => vec![
            a(
                "(n+8)/(8π)",
                Origin::QuotedInEngines,
                0.0,
                |n| over_8pi(Float::with_val(P, n + 8u32)),
                |n| Rational::from(n + 8u32) / 8u32,
            ),
            a(
                "(n+2)/(8π)",
                Origin::LeadingTerm,
                0.0,
                |n| over_8pi(Float::with_val(P, n + 2u32)),
                |n| Rational::from(n + 2u32) / 8u32,
            ),
            a(
                "(n+6+8/n)/(8π)",
                Origin::Asymptotic,
                1.0,
                |n| over_8pi(Float::with_val(P, n + 6u32) + Float::with_val(P, 8u32 / n)),
                |n| (Rational::from(n + 6u32) + Rational::from(8u32 / n)) / 8u32,
            ),
        ],
        Lobe::BlinnPhong => vec![
            a(
                "(n+2)/(8π)",
                Origin::WithoutExponentialTerm,
                0.0,
                |n| over_8pi(Float::with_val(P, n + 2u32)),
                |n| Rational::from(n + 2u32) / 8u32,
            ),
            a(
                "(n+8)/(8π)",
                Origin::OtherLobe {
                    from: Lobe::BlinnPhongBrdf,
                    approximation: true,
                },
                0.0,
                |n| over_8pi(Float::with_val(P, n + 8u32)),
                |n| Rational::from(n + 8u32) / 8u32,
            ),
        ],
        Lobe::Phong => vec![a(
            "(n+2)/(2π)",
            Origin::OtherLobe {
                from: Lobe::PhongBrdf,
                approximation: false,
            },
            0.0,
            |n| over_2pi(Float::with_val(P, n + 2u32)),
            |n| Rational::from(n + 2u32) / 2u32,
        )],
        Lobe::PhongBrdf => vec![a(
            "(n+1)/(2π)",
            Origin::OtherLobe {
                from: Lobe::Phong,
                approximation: false,
            },
            0.0,
            |n| over_2pi(Float::with_val(P, n + 1u32)),
            |n| Rational::from(n + 1u32) / 2u32,
        )],
    }
}

/// An extreme of r(n).
#[derive(Clone, Debug, Serialize)]
pub struct Extreme {
    /// r there (signed; 0.075 is a 7.5% overestimate).
    pub rel: f64,
    /// Where, to 10 significant digits.
    pub at: String,
}

/// One row of the table.
#[derive(Clone, Debug, Serialize)]
pub struct Entry {
    /// The exponent.
    pub n: u32,
    /// F(n), 10 significant digits.
    pub exact: String,
    /// A(n), 10 significant digits.
    pub approx: String,
    /// r(n).
    pub rel: f64,
    /// Whether |r(n)| is above the 200-bit evaluation's resolution ([`EXACT_BELOW`]); when not,
    /// `rel` is noise and the report says "below 10⁻⁵⁵" rather than a number.
    pub resolved: bool,
    /// Whether A(n) = F(n) exactly, decided in Q(√2) against the exact factor (then r = 0).
    pub zero: bool,
}

/// What the analysis finds.
#[derive(Clone, Debug, Serialize)]
pub struct Analysis {
    /// The approximation.
    pub approximation: Approximation,
    /// The largest overestimate (energy gain), if it ever overestimates.
    pub over: Option<Extreme>,
    /// The largest underestimate (energy loss), if it ever underestimates.
    pub under: Option<Extreme>,
    /// Exponents n ≤ 40 of the scan grid where it is exact (|r| below the 200-bit evaluation's
    /// rounding; beyond 40 an O(2^(−n/2)) error can be as small, so none is claimed there).
    pub exact_at: Vec<f64>,
    /// r at n = 0, 1, 2, 4, …, 1024 (from the approximation's first n).
    pub table: Vec<Entry>,
    /// What these numbers are ([`FIGURES`]).
    pub figures: &'static str,
}

fn rel(a: &Approximation, n: &Float) -> Result<Float> {
    let q = n.to_rational().expect("finite");
    let f = factor_approx(a.lobe, &q, P)?;
    Ok(Float::with_val(P, (a.eval)(n) / f.mid()) - 1u32)
}

/// Whether A(k) = F(k) exactly: π·F(k) from the exact route is rational (no √2, no ln 2 part)
/// and equals π·A(k).
fn exactly_equal(a: &Approximation, k: u32) -> Result<bool> {
    use crate::lobe::{Factor, closed};
    let f = closed::energy::<Rational>(a.lobe, i64::from(k))?.factor();
    Ok(match f {
        Factor::Algebraic { times_pi } => {
            *times_pi.b() == 0 && *times_pi.a() == (a.times_pi)(&Rational::from(k))
        }
        Factor::Reciprocal { .. } => false,
    })
}

/// The scan: a step of 1/20 up to 40, then 300 log-spaced points to 10⁶.
fn grid(from: f64) -> Vec<f64> {
    let mut v: Vec<f64> = (0..=800).map(|i| f64::from(i) / 20.0).collect();
    v.extend((1..=300).map(|i| 40.0 * 25_000f64.powf(f64::from(i) / 300.0)));
    v.retain(|&n| n >= from);
    v
}

/// Maximizes s·r on [lo, hi] by golden section at 200 bits (the bracket shrinks to 2^(−120)·|n|,
/// far below the 10 digits reported).
fn golden(a: &Approximation, lo: f64, hi: f64, s: i32) -> Result<(Float, Float)> {
    let g = (Float::with_val(P, 5u32).sqrt() - 1u32) / 2u32; // 0.618…
    let (mut l, mut h) = (Float::with_val(P, lo), Float::with_val(P, hi));
    let f = |x: &Float| -> Result<Float> { Ok(rel(a, x)? * s) };
    let mut x1 = Float::with_val(P, &h - Float::with_val(P, &h - &l) * &g);
    let mut x2 = Float::with_val(P, &l + Float::with_val(P, &h - &l) * &g);
    let (mut f1, mut f2) = (f(&x1)?, f(&x2)?);
    for _ in 0..260 {
        if f1 < f2 {
            l = x1;
            x1 = x2.clone();
            f1 = f2;
            x2 = Float::with_val(P, &l + Float::with_val(P, &h - &l) * &g);
            f2 = f(&x2)?;
        } else {
            h = x2;
            x2 = x1.clone();
            f2 = f1;
            x1 = Float::with_val(P, &h - Float::with_val(P, &h - &l) * &g);
            f1 = f(&x1)?;
        }
    }
    let x = Float::with_val(P, &l + &h) / 2u32;
    let r = rel(a, &x)?;
    Ok((x, r))
}

fn ten_digits(x: &Float) -> String {
    if x.is_zero() {
        return "0".into();
    }
    let s = x.to_string_radix(10, Some(10));
    // MPFR writes 8.812345678e0; keep plain decimals for moderate n.
    match Float::parse(&s) {
        Ok(p) => {
            let v = Float::with_val(64, p).to_f64();
            if (1e-3..1e9).contains(&v.abs()) {
                let int_digits = v.abs().log10().floor() as i32 + 1;
                let dec = (10 - int_digits).max(0) as usize;
                format!("{v:.dec$}")
            } else {
                s
            }
        }
        Err(_) => s,
    }
}

/// Extremes and table of one approximation.
///
/// # Errors
/// Only if the exact factor cannot be evaluated (never on n ≥ 0).
pub fn analyze(a: &Approximation) -> Result<Analysis> {
    let ns = grid(a.from);
    let mut rs = Vec::with_capacity(ns.len());
    for &n in &ns {
        rs.push(rel(a, &Float::with_val(P, n))?.to_f64());
    }
    let exact_at: Vec<f64> = ns
        .iter()
        .zip(&rs)
        .filter(|(n, r)| **n <= 40.0 && r.abs() < EXACT_BELOW)
        .map(|(n, _)| *n)
        .collect();
    let extreme = |s: i32| -> Result<Option<Extreme>> {
        let (i, &best) = rs
            .iter()
            .enumerate()
            .max_by(|x, y| (x.1 * f64::from(s)).total_cmp(&(y.1 * f64::from(s))))
            .expect("non-empty grid");
        // The sign of r at 200 bits, beyond its rounding (the threshold of `exact_at`), decides
        // whether the approximation ever errs this way — not a rounded percentage.
        if best * f64::from(s) <= EXACT_BELOW {
            return Ok(None);
        }
        let lo = ns[i.saturating_sub(1)];
        let hi = ns[(i + 1).min(ns.len() - 1)];
        // An extreme at the end of the range is the end itself.
        let (x, r) = if i == 0 || i + 1 == ns.len() {
            (
                Float::with_val(P, ns[i]),
                rel(a, &Float::with_val(P, ns[i]))?,
            )
        } else {
            golden(a, lo, hi, s)?
        };
        Ok(Some(Extreme {
            rel: r.to_f64(),
            at: ten_digits(&x),
        }))
    };
    let mut table = Vec::new();
    for k in std::iter::once(0).chain((0..=10).map(|e| 1u32 << e)) {
        if f64::from(k) < a.from {
            continue;
        }
        let n = Float::with_val(P, k);
        let f = factor_approx(a.lobe, &Rational::from(k), P)?;
        let approx = (a.eval)(&n);
        let r = rel(a, &n)?.to_f64();
        table.push(Entry {
            n: k,
            exact: ten_digits(&f.mid()),
            approx: ten_digits(&approx),
            rel: r,
            resolved: r.abs() >= EXACT_BELOW,
            zero: exactly_equal(a, k)?,
        });
    }
    Ok(Analysis {
        approximation: a.clone(),
        over: extreme(1)?,
        under: extreme(-1)?,
        exact_at,
        table,
        figures: FIGURES,
    })
}

/// The most exponents one call of [`errors_at`] is asked for by the command line (a table of
/// 10⁴ rows is already more than a reader scans).
pub const MAX_EXPONENTS: u64 = 10_000;

/// One approximation's error at one exponent.
#[derive(Clone, Debug, Serialize)]
pub struct ErrorAt {
    /// The formula.
    pub formula: &'static str,
    /// The exponent, as typed.
    pub n: String,
    /// The exponent, the nearest double.
    pub n_value: f64,
    /// F(n), 10 correctly rounded significant digits.
    pub exact: String,
    /// A(n), 10 significant digits.
    pub approx: String,
    /// r(n) = A(n)/F(n) − 1 (signed; 0.075 is a 7.5% overestimate).
    pub rel: f64,
    /// Whether |r(n)| is above the 200-bit resolution [`EXACT_BELOW`].
    pub resolved: bool,
}

/// Every approximation of `lobe` at each exponent of `ns` (those below an approximation's first
/// n are left out for it): what `approx LOBE --n N` prints.
///
/// # Errors
/// An exponent outside the lobe's domain.
///
/// ```
/// use brdfnorm::{lobe::{Exponent, Lobe}, study::approximations::errors_at};
/// // (n+8)/(8π) at n = 0 is 1/π, the exact factor: no error.
/// let r = errors_at(Lobe::BlinnPhongBrdf, &[Exponent::from_integer(0)]).unwrap();
/// assert_eq!(r[0].formula, "(n+8)/(8π)");
/// assert_eq!(r[0].exact, "0.3183098862");
/// assert!(r[0].rel.abs() < 1e-50 && !r[0].resolved);
/// ```
pub fn errors_at(lobe: Lobe, ns: &[crate::lobe::Exponent]) -> Result<Vec<ErrorAt>> {
    let mut out = Vec::new();
    for n in ns {
        lobe.check_domain(n.value())?;
        let exact = crate::lobe::factor_digits(lobe, n, 10)?.to_string();
        let x = Float::with_val(P, n.value());
        for a in for_lobe(lobe) {
            if x < a.from {
                continue;
            }
            let r = rel(&a, &x)?.to_f64();
            out.push(ErrorAt {
                formula: a.formula,
                n: n.to_string(),
                n_value: Float::with_val(53, n.value()).to_f64(),
                exact: exact.clone(),
                approx: ten_digits(&(a.eval)(&x)),
                rel: r,
                resolved: r.abs() >= EXACT_BELOW,
            });
        }
    }
    if out.is_empty() && !ns.is_empty() {
        let starts: Vec<String> = for_lobe(lobe)
            .iter()
            .map(|a| format!("{} from n = {}", a.formula, a.from))
            .collect();
        let typed: Vec<String> = ns.iter().map(ToString::to_string).collect();
        return Err(Error::NoApproximation {
            lobe,
            n: typed.join(", "),
            why: if starts.is_empty() {
                "the lobe has none".into()
            } else {
                format!("they apply {}", starts.join(", "))
            },
        });
    }
    Ok(out)
}
