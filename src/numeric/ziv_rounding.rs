//! Ziv's strategy, the one rounding loop of the crate: evaluate an enclosure, round if both of
//! its ends round to the same output, else raise the precision and evaluate again (docs/math.md,
//! § What "checked" means).
//!
//! The targets — D significant decimal digits ([`super::Digits`]) or an IEEE binary format
//! ([`super::binary`]) — differ only in how they round an end; the loop, its first precision,
//! its growth and its cap are shared here.

use super::ball::Ball;
use super::error::Error;
use super::interval::Interval;
use super::precision;

/// A format to round into.
pub trait Target {
    /// The rounded value.
    type Rounded: PartialEq;
    /// The size of the target for the first attempt and the cap, in decimal digits.
    fn digits(&self) -> u64;
    /// x rounded to nearest in this format, `None` when x cannot be rounded here (zero, infinite,
    /// NaN, out of the format's range).
    fn round_end(&self, x: &rug::Float) -> Option<Self::Rounded>;
    /// The correctly rounded value of every number in `a`, if they all round alike.
    ///
    /// Rounding to nearest is monotone: when both ends round to the same value, so does every
    /// point between them, the true value included. An enclosure that straddles a rounding
    /// boundary (a midpoint between two outputs) gives `None`.
    fn decide(&self, a: &Interval) -> Option<Self::Rounded> {
        if !a.is_tight() {
            return None;
        }
        let lo = self.round_end(a.lo())?;
        let hi = self.round_end(a.hi())?;
        (lo == hi).then_some(lo)
    }
    /// The same decision on a ball: by default on the interval [m − r, m + r] it spans (a
    /// target whose rounding of an end is costly decides from the midpoint's rounding alone,
    /// as [`super::Digits`] does).
    fn decide_ball(&self, b: &Ball) -> Option<Self::Rounded> {
        self.decide(&b.to_interval())
    }
}

/// The precisions the loop tries for `digits` with `slack_bits`: the first, then at least double
/// the last each time, never above [`precision::max_precision`]. At most ⌈log₂(cap/first)⌉ + 1
/// attempts, so the loop is finite by construction.
///
/// ```
/// use brdfnorm::numeric::ziv_rounding::schedule_len;
/// // 20 digits: 123 bits first, doubling up to the cap of 66 816 bits.
/// assert_eq!(schedule_len(20, 0), 11);
/// ```
pub fn schedule_len(digits: u64, slack_bits: u32) -> u32 {
    let first = precision::initial_precision(digits, slack_bits);
    let max = precision::max_precision(digits);
    let mut n = 1;
    let mut p = first;
    while p < max {
        p = p.saturating_mul(2).min(max);
        n += 1;
    }
    n
}

/// The correctly rounded value, in `target`, of the quantity that `eval(p)` encloses at working
/// precision p.
///
/// The first attempt carries [`precision::GUARD_DIGITS`] guard digits plus `slack_bits` of error
/// amplification known in advance. Each retry at least doubles the precision — more if the
/// enclosure's width shows that more bits were lost ([`Ball::lost_bits`]) — so a value that
/// is not a rounding boundary is decided after finitely many attempts; past the cap
/// [`precision::max_precision`] the loop stops with [`Error::RoundingUndecided`], so an
/// evaluator whose enclosure never narrows fails instead of hanging.
///
/// # Errors
/// Whatever `eval` returns, and [`Error::RoundingUndecided`] at the cap.
///
/// ```
/// use brdfnorm::numeric::{Interval, binary::Binary, ziv_rounding::round};
/// // π to f32 and to f64: the standard library's constants are the correctly rounded values.
/// let f: f64 = round::<_, brdfnorm::numeric::Error, _>(&Binary::F32, 0, |p| Ok(Interval::pi(p))).unwrap();
/// assert_eq!(f as f32, std::f32::consts::PI);
/// let d: f64 = round::<_, brdfnorm::numeric::Error, _>(&Binary::F64, 0, |p| Ok(Interval::pi(p))).unwrap();
/// assert_eq!(d, std::f64::consts::PI);
/// // An enclosure that never narrows is an error, not a hang.
/// let never = round::<_, brdfnorm::numeric::Error, _>(&Binary::F32, 0, |p| {
///     Ok(Interval::from_ends(rug::Float::with_val(p, 1), rug::Float::with_val(p, 2)))
/// });
/// assert!(never.is_err());
/// ```
pub fn round<T: Target, E: From<Error>, X: Into<Ball>>(
    target: &T,
    slack_bits: u32,
    mut eval: impl FnMut(u32) -> Result<X, E>,
) -> Result<T::Rounded, E> {
    let digits = target.digits();
    let max = precision::max_precision(digits);
    let mut prec = precision::initial_precision(digits, slack_bits);
    for _ in 0..schedule_len(digits, slack_bits) {
        let a: Ball = eval(prec)?.into();
        if let Some(r) = target.decide_ball(&a) {
            return Ok(r);
        }
        if prec >= max {
            break;
        }
        let need = a.lost_bits().map_or(0, |lost| {
            precision::initial_precision(digits, lost.saturating_add(8))
        });
        prec = need.max(prec.saturating_mul(2)).min(max);
    }
    Err(Error::RoundingUndecided {
        digits,
        max_prec: u64::from(max),
    }
    .into())
}
