//! Correctly rounded decimal output with Ziv's strategy.

use std::fmt;

use rug::float::Round;
use rug::{Float, Integer};
use serde::Serialize;

use super::ball::Ball;
use super::error::Error;
use super::interval::Interval;
use super::mag::Mag;
use super::precision;
use super::ziv_rounding::Target;

/// ±0.d₁d₂…d_D × 10^exp: a decimal with D significant digits, d₁ ≠ 0 (or the single digit 0).
#[derive(Clone, Debug, PartialEq, Eq, Hash, Serialize)]
pub struct Decimal {
    /// Whether the value is negative.
    pub negative: bool,
    /// The significant digits.
    pub digits: String,
    /// The decimal exponent: the value is 0.digits × 10^exp.
    pub exp: i64,
}

impl Decimal {
    /// The number of significant digits.
    ///
    /// ```
    /// use brdfnorm::numeric::{Interval, round_to_digits};
    /// let pi = round_to_digits::<brdfnorm::numeric::Error, _>(7, 0, |p| Ok(Interval::pi(p))).unwrap();
    /// assert_eq!((pi.significant_digits(), pi.to_string().as_str()), (7, "3.141593"));
    /// ```
    pub fn significant_digits(&self) -> usize {
        self.digits.len()
    }

    /// Scientific notation, `d.ddd…e±X`.
    ///
    /// ```
    /// use brdfnorm::numeric::{Interval, round_to_digits};
    /// use rug::Rational;
    /// // 1/(8π) = 0.0397887357729738…: four digits 3.979e-2.
    /// let x = Rational::from((1, 8));
    /// let d = round_to_digits::<brdfnorm::numeric::Error, _>(4, 0, |p| Ok(Interval::rational(&x, p).div(&Interval::pi(p)))).unwrap();
    /// assert_eq!(d.to_scientific(), "3.979e-2");
    /// ```
    pub fn to_scientific(&self) -> String {
        let (h, t) = self.digits.split_at(1);
        let sign = if self.negative { "-" } else { "" };
        let dot = if t.is_empty() { "" } else { "." };
        format!("{sign}{h}{dot}{t}e{}", self.exp - 1)
    }
}

/// Positional notation when the digits reach the decimal point or start within five zeros of it,
/// scientific otherwise; never a trailing zero that is not a significant digit.
impl fmt::Display for Decimal {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let d = self.digits.len() as i64;
        let sign = if self.negative { "-" } else { "" };
        if self.exp > 0 && self.exp <= d {
            let (int, frac) = self.digits.split_at(self.exp as usize);
            let dot = if frac.is_empty() { "" } else { "." };
            write!(f, "{sign}{int}{dot}{frac}")
        } else if self.exp <= 0 && self.exp > -5 {
            write!(
                f,
                "{sign}0.{}{}",
                "0".repeat((-self.exp) as usize),
                self.digits
            )
        } else {
            f.write_str(&self.to_scientific())
        }
    }
}

/// Rounds the enclosure `a` to `digits` significant decimal digits if every number in it rounds
/// alike: both ends are rounded to nearest (MPFR's correctly rounded conversion) and must agree.
/// An enclosure that reaches across a midpoint between two D-digit decimals is undecided; a point
/// enclosure sitting exactly on one (a rational such as 1/4; never F(n), which involves π)
/// rounds half to even, as MPFR's conversion does.
///
/// ```
/// use brdfnorm::numeric::{Interval, decide};
/// use rug::{Float, Rational};
/// // 1/3 enclosed at 200 bits: decided at 3 digits.
/// let q = Interval::rational(&Rational::from((1, 3)), 200);
/// assert_eq!(decide(&q, 3).unwrap().to_string(), "0.333");
/// // [0.24999, 0.25001] straddles the 1-digit midpoint 0.25: undecided.
/// let wide = Interval::from_ends(Float::with_val(64, 0.24999), Float::with_val(64, 0.25001));
/// assert!(decide(&wide, 1).is_none());
/// assert_eq!(decide(&wide, 2).unwrap().to_string(), "0.25");
/// ```
pub fn decide(a: &Interval, digits: u64) -> Option<Decimal> {
    Digits(digits).decide(a)
}

/// x rounded to nearest to `digits` significant digits; `None` for 0 and non-finite x.
fn round_end(x: &Float, digits: u64) -> Option<Decimal> {
    if !x.is_normal() {
        return None;
    }
    let (negative, all, exp) = x.to_sign_string_exp(10, Some(usize::try_from(digits).ok()?));
    Some(Decimal {
        negative,
        digits: all,
        exp: i64::from(exp?),
    })
}

/// Significant decimal digits as a Ziv target.
#[derive(Clone, Copy, Debug)]
pub struct Digits(pub u64);

impl super::ziv_rounding::Target for Digits {
    type Rounded = Decimal;
    fn digits(&self) -> u64 {
        self.0
    }
    fn round_end(&self, x: &Float) -> Option<Decimal> {
        round_end(x, self.0)
    }
    fn decide_ball(&self, b: &Ball) -> Option<Decimal> {
        decide_ball(b, self.0)
    }
}

/// Digits converted beyond D when deciding on a ball, at least: a decision fails only when they
/// come within the radius of …5000000000, about once in 10¹⁰. At higher precision the midpoint
/// is converted to all the digits its precision holds, so that a value nearer a boundary is
/// decided as soon as the precision separates it.
const BALL_GUARD_DIGITS: i64 = 10;

/// 10^k as a bound: rounded up, or down (`up` false), by squaring (each step keeps its direction).
fn pow10(k: u64, up: bool) -> Mag {
    let step = |a: &Mag, b: &Mag| if up { a.mul(b) } else { a.mul_lower(b) };
    let (mut acc, mut base, mut k) = (Mag::from_u64(1), Mag::from_u64(10), k);
    while k > 0 {
        if k & 1 == 1 {
            acc = step(&acc, &base);
        }
        base = step(&base, &base);
        k >>= 1;
    }
    acc
}

/// The D-digit rounding of every number in the ball m ± r, from one conversion of m.
///
/// Convert m to D + g digits, rounded to nearest (MPFR's conversion is correctly rounded): the
/// string s = 0.h₁…h_D t₁…t_g × 10^e is within u/2 of m, u = 10^(e − D − g), so every x in the
/// ball is within r + u/2 of s. With t the integer t₁…t_g and T = 5·10^(g−1), the D-digit
/// rounding boundaries nearest s are at t = T (|t − T|·u away, inside the decade) and, should x
/// fall into the decade below, where the grid is ten times finer, (t + T/10)·u away. So if
/// r/u < min(|t − T|, t + T/10) − 1/2, every x rounds as s does: h₁…h_D, plus one unit if
/// t > T (a tie is excluded by the strict inequality). Crossing into the decade above moves the
/// next boundary farther away, never nearer.
///
/// An exact ball (r = 0) is rounded directly, ties to even as [`decide`] does.
fn decide_ball(b: &Ball, digits: u64) -> Option<Decimal> {
    if !b.is_tight() {
        return None;
    }
    if b.rad().is_zero() {
        return round_end(b.mid_ref(), digits);
    }
    let d = i64::try_from(digits).ok()?;
    // The digits the precision holds, less a few for the radius. Any g ≥ 1 gives a correct
    // answer (the test below is exact); g only decides how often the answer is "undecided".
    let held = (f64::from(b.prec()) * std::f64::consts::LOG10_2) as i64 - d - 3;
    let g = held.max(BALL_GUARD_DIGITS);
    let (negative, s, exp) = b
        .mid_ref()
        .to_sign_string_exp(10, Some(usize::try_from(d + g).ok()?));
    let exp = i64::from(exp?);
    if s.len() as i64 != d + g || !s.bytes().all(|c| c.is_ascii_digit()) {
        return Digits(digits).decide(&b.to_interval());
    }
    let (head, tail) = s.split_at(usize::try_from(d).ok()?);
    let t = Integer::from_str_radix(tail, 10).ok()?;
    let half = Integer::from(Integer::u_pow_u(10, u32::try_from(g - 1).ok()?)) * 5u32;
    let above = t > half;
    let inside = Integer::from(&t - &half).abs();
    let below = t + Integer::from(&half / 10u32);
    let dist = inside.min(below);
    if dist == 0 {
        return None;
    }
    // r/u = r·10^(D + g − e), rounded up, against dist − 1/2 rounded down.
    let k = d + g - exp;
    let r_over_u = if k >= 0 {
        b.rad().mul(&pow10(k.unsigned_abs(), true))
    } else {
        b.rad().div(&pow10(k.unsigned_abs(), false))
    };
    let twice = Float::with_val_round(64, dist * 2u32 - 1u32, Round::Down).0;
    let limit = Mag::from_float_lower(&twice).mul_lower(&Mag::pow2(-1));
    if r_over_u >= limit {
        return None;
    }
    Some(round_head(negative, head, exp, above))
}

/// h₁…h_D × 10^e, plus one unit in the last place if `up` (carrying, and into the next decade
/// for 9…9).
fn round_head(negative: bool, head: &str, exp: i64, up: bool) -> Decimal {
    if !up {
        return Decimal {
            negative,
            digits: head.to_string(),
            exp,
        };
    }
    let mut digits = head.as_bytes().to_vec();
    for c in digits.iter_mut().rev() {
        if *c == b'9' {
            *c = b'0';
        } else {
            *c += 1;
            return Decimal {
                negative,
                digits: String::from_utf8(digits).expect("ASCII digits"),
                exp,
            };
        }
    }
    // 9…9 + 1 = 10…0: one more decade, the same number of digits.
    digits[0] = b'1';
    Decimal {
        negative,
        digits: String::from_utf8(digits).expect("ASCII digits"),
        exp: exp + 1,
    }
}

/// The correctly rounded `digits`-digit decimal of the value that `eval(p)` encloses at
/// precision p ([`super::ziv_rounding::round`] with a decimal target).
///
/// `slack_bits` is error amplification known in advance (added to the first attempt's precision).
///
/// # Errors
/// Whatever `eval` returns; [`Error::DigitsOutOfRange`] unless 1 ≤ `digits` ≤
/// [`precision::MAX_DIGITS`]; [`Error::RoundingUndecided`] at [`precision::max_precision`].
///
/// ```
/// use brdfnorm::numeric::{Interval, round_to_digits};
/// let pi = round_to_digits::<brdfnorm::numeric::Error, _>(30, 0, |p| Ok(Interval::pi(p))).unwrap();
/// assert_eq!(pi.to_string(), "3.14159265358979323846264338328");
/// ```
pub fn round_to_digits<E: From<Error>, X: Into<Ball>>(
    digits: u64,
    slack_bits: u32,
    eval: impl FnMut(u32) -> std::result::Result<X, E>,
) -> std::result::Result<Decimal, E> {
    precision::check_digits(digits)?;
    super::ziv_rounding::round(&Digits(digits), slack_bits, eval)
}

/// The float `v` as a point enclosure, e.g. an f32/f64 result being compared (its value is exact).
///
/// ```
/// use brdfnorm::numeric::{decide, exact_float};
/// // Held at 200 bits, the double is exact and 20 of its digits are certified.
/// let a = exact_float(rug::Float::with_val(200, 0.1f64));
/// // The double nearest 0.1 is 0.1000000000000000055511151231257827…
/// assert_eq!(decide(&a, 20).unwrap().to_string(), "0.10000000000000000555");
/// ```
pub fn exact_float(v: Float) -> Interval {
    Interval::point(v)
}
