//! E(n) and F(n) correctly rounded — to D significant digits or to f32/f64 — at any exponent
//! typed exactly: integer n through the exact value (a + b√2 times π^±1, cheapest at high
//! precision), other n through the stable real-n evaluation; both through Ziv's loop.

use rug::Rational;

use super::float::{ExactValue, energy_approx, exact_approx, factor_approx};
use super::{Exponent, Lobe, Result};
use crate::numeric::{Decimal, round_to_digits};

/// Which quantity to evaluate.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Quantity {
    /// E(n), the hemisphere energy.
    Energy,
    /// F(n) = 1/E(n), the normalization factor.
    Factor,
}

/// Runs `f` on the exact E(k) or F(k) — the closed form of docs/math.md, exactly: `derive` proves it equal
/// to the derived one for every n and `verify` checks both against direct integration;
/// re-deriving it here would cost each process ≈ 8 ms, most of a 10⁵-digit answer.
///
/// F is the exact inverse (a + b√2 over π, one division at working precision) while E's numbers
/// are short next to the working precision `prec`; once they are longer — thousands of bits at
/// large n and a hundred digits — the exact inverse costs more in gcds than 1/E costs in one
/// more division, and F is enclosed as 1/E.
fn with_exact<T>(
    lobe: Lobe,
    quantity: Quantity,
    k: i64,
    prec: u32,
    f: impl FnOnce(ExactValue<'_, Rational>) -> Result<T>,
) -> Result<T> {
    let e = super::closed::energy::<Rational>(lobe, k)?;
    match quantity {
        Quantity::Energy => f(ExactValue::Energy(&e)),
        Quantity::Factor if exact_bits(&e) > u64::from(prec) => f(ExactValue::FactorOf(&e)),
        Quantity::Factor => f(ExactValue::Factor(&e.factor())),
    }
}

/// The bits of E/π's exact numbers: numerators and denominators of its rational parts.
fn exact_bits(e: &super::Energy<Rational>) -> u64 {
    let q = |r: &Rational| u64::from(r.numer().significant_bits() + r.denom().significant_bits());
    let x = |v: &crate::exact::QSqrt2<Rational>| q(v.a()) + q(v.b());
    x(e.over_pi.alg()) + x(e.over_pi.ln2_part())
}

/// E(n) or F(n) correctly rounded to `digits` significant digits.
///
/// Integer n within the exact range go through the exact value (a + b√2 times π^±1, cheapest at
/// high precision); other n through the stable real-n evaluation of [`super::float`].
///
/// # Errors
/// Domain ([`super::Error::Diverges`]) and digit-count errors.
///
/// ```
/// use brdfnorm::lobe::{Exponent, Lobe, Quantity, digits};
/// // phong at n = 1: E = 2π/2 = π.
/// let e = digits(Lobe::Phong, Quantity::Energy, &Exponent::from_integer(1), 20).unwrap();
/// assert_eq!(e.to_string(), "3.1415926535897932385");
/// ```
pub fn digits(lobe: Lobe, quantity: Quantity, n: &Exponent, digits: u64) -> Result<Decimal> {
    crate::numeric::precision::check_digits(digits)?;
    if let Ok(k) = n.exact_integer() {
        let prec = crate::numeric::precision::initial_precision(digits, 0);
        return with_exact(lobe, quantity, k, prec, |v| {
            round_to_digits(digits, 0, |p| Ok(exact_approx(v, p)))
        });
    }
    let slack = n.value().clone().abs().to_f64().max(1.0).log2().ceil() as u32;
    round_to_digits(digits, slack, |p| match quantity {
        Quantity::Energy => energy_approx(lobe, n.value(), p),
        Quantity::Factor => factor_approx(lobe, n.value(), p),
    })
}

/// The largest |n| whose f32/f64 rounding goes through the exact value (see [`binary`]).
pub const EXACT_BINARY_LIMIT: u64 = 256;

/// E(n) or F(n) correctly rounded to f32 or f64 (returned in an f64; exact for f32), through the
/// same evaluators as [`digits`] and Ziv's loop of [`crate::numeric::binary::round_binary`]: the constant
/// a shader should carry.
///
/// Small integer n go through the exact value; from |n| > [`EXACT_BINARY_LIMIT`] on, through the
/// real-n enclosure, whose cost does not grow with n: the exact value of Blinn–Phong carries
/// 2^(−n/2) with n/2 bits, all but the first few dozen below the last bit of an f64, so a table to
/// 10⁶ would cost time quadratic in its length. Both are enclosures; they give the same rounding.
///
/// ```
/// use brdfnorm::lobe::{Exponent, Lobe, Quantity, binary};
/// use brdfnorm::numeric::binary::Binary;
/// let f = binary(Lobe::BlinnPhongBrdf, Quantity::Factor, &Exponent::from_integer(37), Binary::F32);
/// assert_eq!(f.unwrap() as f32, 1.7195185_f32);
/// ```
///
/// # Errors
/// Outside the lobe's domain.
pub fn binary(
    lobe: Lobe,
    quantity: Quantity,
    n: &Exponent,
    target: crate::numeric::binary::Binary,
) -> Result<f64> {
    if let Ok(k) = n.exact_integer()
        && k.unsigned_abs() <= EXACT_BINARY_LIMIT
    {
        return with_exact(lobe, quantity, k, u32::MAX, |v| {
            crate::numeric::binary::round_binary(target, |p| Ok(exact_approx(v, p)))
        });
    }
    crate::numeric::binary::round_binary(target, |p| match quantity {
        Quantity::Energy => energy_approx(lobe, n.value(), p),
        Quantity::Factor => factor_approx(lobe, n.value(), p),
    })
}

/// F(n) correctly rounded to `d` significant digits; see [`digits`].
///
/// ```
/// use brdfnorm::lobe::{Exponent, Lobe, factor_digits};
/// // phong-brdf at n = 0: F = 2/(2π) = 1/π = 0.318309886183790671537…
/// let f = factor_digits(Lobe::PhongBrdf, &Exponent::from_integer(0), 15).unwrap();
/// assert_eq!(f.to_string(), "0.318309886183791");
/// ```
///
/// # Errors
/// As [`digits`].
pub fn factor_digits(lobe: Lobe, n: &Exponent, d: u64) -> Result<Decimal> {
    digits(lobe, Quantity::Factor, n, d)
}
