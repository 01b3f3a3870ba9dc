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
use super::split_product::product;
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
/// Truncate |m| to D + g digits ([`truncated_digits`], exact): the string
/// s = 0.h₁…h_D t₁…t_g × 10^e has s ≤ |m| < s + u, u = 10^(e − D − g), so every |x| in the ball
/// lies in [s − r, s + u + r]. With t the integer t₁…t_g and T = 5·10^(g−1), the D-digit
/// rounding boundaries nearest s are at t = T, inside the decade, and, should x fall into the
/// decade below, where the grid is ten times finer, T/10 below the head h₁…h_D. So if t ≥ T and
/// r/u < t − T, every x lies above the midpoint and rounds up (h₁…h_D plus one unit); if t < T,
/// r/u < T − t − 1 and r/u < t + T/10, every x rounds down to h₁…h_D. Crossing into the decade
/// above moves the next boundary farther away, never nearer; a tie is excluded by the strict
/// inequalities.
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
    let (negative, s, exp) = truncated_digits(b.mid_ref(), u64::try_from(d + g).ok()?)?;
    let (head, tail) = s.split_at(usize::try_from(d).ok()?);
    let t = Integer::from_str_radix(tail, 10).ok()?;
    let half = Integer::from(Integer::u_pow_u(10, u32::try_from(g - 1).ok()?)) * 5u32;
    let above = t >= half;
    let dist = if above {
        Integer::from(&t - &half)
    } else {
        let inside = Integer::from(&half - &t) - 1u32;
        inside.min(t + Integer::from(&half / 10u32))
    };
    if dist == 0 {
        return None;
    }
    // r/u = r·10^(D + g − e), rounded up, against dist rounded down.
    let k = d + g - exp;
    let r_over_u = if k >= 0 {
        b.rad().mul(&pow10(k.unsigned_abs(), true))
    } else {
        b.rad().div(&pow10(k.unsigned_abs(), false))
    };
    let limit = Mag::from_float_lower(&Float::with_val_round(64, dist, Round::Down).0);
    if r_over_u >= limit {
        return None;
    }
    Some(round_head(negative, head, exp, above))
}

/// Truncations longer than this are converted to decimal in two halves, one per core.
const SPLIT_CONVERSION_BITS: u32 = 1 << 17;

/// The first `n` significant decimal digits of |x|, truncated toward zero, exactly:
/// (negative, s, e) with 0.s × 10^e ≤ |x| < (0.s + 10^(−n)) × 10^e, s of n digits, the first
/// nonzero. `None` for 0, non-finite x and n = 0.
///
/// x = M·2^E is scaled by 10^k in integers, X = ⌊|M|·2^E·10^k⌋, for a k that leaves n or n + 1
/// digits, and a surplus digit is dropped (⌊⌊y·10⌋/10⌋ = ⌊y⌋). A long X is made and converted
/// in two halves, X = H·10^h + L, in parallel (by two products, no division): MPFR's conversion
/// is one sequential radix conversion, and at a million digits it is the slowest step of
/// `factor`.
///
/// ```
/// use brdfnorm::numeric::truncated_digits;
/// use rug::Float;
/// let x = Float::with_val(200, 2).sqrt() * -1000;
/// assert_eq!(truncated_digits(&x, 6), Some((true, "141421".to_string(), 4)));
/// // 0.2 in binary is just below or above 1/5; truncation shows which: 0.200000000000000011…
/// let fifth = Float::with_val(53, 0.2);
/// assert_eq!(truncated_digits(&fifth, 18).unwrap().1, "200000000000000011");
/// ```
pub fn truncated_digits(x: &Float, n: u64) -> Option<(bool, String, i64)> {
    if !x.is_normal() || n == 0 {
        return None;
    }
    let negative = x.is_sign_negative();
    let (m, e2) = x.to_integer_exp()?;
    let m = m.abs();
    // |x| < 2^ex, so its decimal exponent is at most ⌈ex·log₁₀2⌉, and at least one less than
    // that (up to the rounding of this estimate, which the loop below absorbs).
    let ex = f64::from(x.get_exp()?);
    let n_i = i64::try_from(n).ok()?;
    let mut k = n_i - (ex * std::f64::consts::LOG10_2).ceil() as i64 + 1;
    loop {
        let s = scaled_digits(&m, e2, k, n_i);
        let len = s.len() as i64;
        if len >= n_i {
            let mut s = s;
            s.truncate(n as usize);
            return Some((negative, s, len - k));
        }
        k += n_i - len;
    }
}

/// The decimal string of ⌊m·2^e2·10^k⌋, m ≥ 0, whose length is about `n`.
///
/// For a long fraction (e2 < 0) the integer is never formed whole: with h = n/2 digits below
/// the split and G = m·10^(k−h), the upper digits are H = ⌊G·2^e2⌋ and the lower h digits
/// L = ⌊(G mod 2^−e2)·10^h·2^e2⌋, so that ⌊m·2^e2·10^k⌋ = H·10^h + L exactly. The two halves
/// cost one product each in place of a full-length division; each product runs as two halves,
/// one per core ([`product`]), and so do the two conversions.
fn scaled_digits(m: &Integer, e2: i32, k: i64, n: i64) -> String {
    let h = n / 2;
    let bits = f64::from(m.significant_bits()) + k as f64 * std::f64::consts::LOG2_10;
    if e2 >= 0 || h > k || bits < f64::from(SPLIT_CONVERSION_BITS) + f64::from(e2.unsigned_abs()) {
        return scaled_floor(m, e2, k).to_string_radix(10);
    }
    let s = e2.unsigned_abs();
    let (upper, lower) = rayon::join(|| pow(k - h), || pow(h));
    let g = product(m, &upper);
    let hi = Integer::from(&g >> s);
    let lo = product(&g.keep_bits(s), &lower) >> s;
    let (mut out, lo) = rayon::join(|| hi.to_string_radix(10), || lo.to_string_radix(10));
    if hi == 0 {
        return lo;
    }
    let h = usize::try_from(h).expect("digit count");
    out.push_str(&"0".repeat(h - lo.len()));
    out.push_str(&lo);
    out
}

/// 10^j as an integer, for the digit counts of a conversion (j ≥ 0, below 2³²).
fn pow(j: i64) -> Integer {
    Integer::from(Integer::u_pow_u(10, u32::try_from(j).expect("digit count")))
}

/// ⌊m·2^e2·10^k⌋ for m ≥ 0, in integers.
fn scaled_floor(m: &Integer, e2: i32, k: i64) -> Integer {
    let mut num = m.clone();
    let mut den = Integer::from(1);
    if k >= 0 {
        num *= pow(k);
    } else {
        den = pow(-k);
    }
    if e2 >= 0 {
        num <<= e2.unsigned_abs();
    } else {
        den <<= e2.unsigned_abs();
    }
    if den.is_power_of_two() {
        num >> (den.significant_bits() - 1)
    } else {
        num / den
    }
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
