//! Correct rounding to the binary formats a shader or an engine stores: f32 and f64.
//!
//! The value comes from an evaluator that encloses it ([`super::Ball`] or [`super::Interval`]). Rounding to nearest is
//! monotone, so when both ends of the enclosure round to the same f32 (f64) that is the correctly
//! rounded value; otherwise the precision grows (Ziv's strategy). F(n) always involves π (and at
//! n = −2, −4 also ln 2), so it is not a rounding midpoint and the loop ends; a finite precision
//! schedule turns anything else into an error instead of a hang.

use rug::Float;
use rug::float::Round;
use serde::Serialize;

use super::error::Error;

/// A binary floating-point format.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Binary {
    /// IEEE 754 binary32 (24-bit significand).
    F32,
    /// IEEE 754 binary64 (53-bit significand).
    F64,
}

impl Binary {
    /// Significand bits, including the implicit one.
    ///
    /// ```
    /// use brdfnorm::numeric::binary::Binary;
    /// assert_eq!((Binary::F32.bits(), Binary::F64.bits()), (f32::MANTISSA_DIGITS, f64::MANTISSA_DIGITS));
    /// ```
    pub fn bits(self) -> u32 {
        match self {
            Binary::F32 => 24,
            Binary::F64 => 53,
        }
    }
    /// "f32" or "f64".
    ///
    /// ```
    /// assert_eq!(brdfnorm::numeric::binary::Binary::F32.name(), "f32");
    /// ```
    pub fn name(self) -> &'static str {
        match self {
            Binary::F32 => "f32",
            Binary::F64 => "f64",
        }
    }
    /// x rounded to nearest in this format, held in an f64 (exactly, for f32).
    ///
    /// ```
    /// use brdfnorm::numeric::binary::Binary;
    /// use rug::Float;
    /// let third = Float::with_val(200, 1) / 3u32;
    /// assert_eq!(Binary::F32.round(&third), f64::from(1.0f32 / 3.0));
    /// assert_eq!(Binary::F64.round(&third), 1.0 / 3.0);
    /// ```
    pub fn round(self, x: &Float) -> f64 {
        match self {
            Binary::F32 => f64::from(x.to_f32_round(Round::Nearest)),
            Binary::F64 => x.to_f64_round(Round::Nearest),
        }
    }
    /// The unit in the last place of this format at x (normal range; subnormals use the smallest
    /// normal's ulp), as a float exponent: ulp = 2^e.
    ///
    /// ```
    /// use brdfnorm::numeric::binary::Binary;
    /// use rug::Float;
    /// // In [1, 2) the f32 ulp is 2^(−23), the f64 ulp 2^(−52) (f32::EPSILON, f64::EPSILON).
    /// let x = Float::with_val(64, 1.5);
    /// assert_eq!((Binary::F32.ulp_exp(&x), Binary::F64.ulp_exp(&x)), (-23, -52));
    /// ```
    pub fn ulp_exp(self, x: &Float) -> i32 {
        let e = x.get_exp().unwrap_or(0) - 1; // x = m·2^e with 1 ≤ m < 2
        let min = match self {
            Binary::F32 => -126,
            Binary::F64 => -1022,
        };
        e.max(min) - (self.bits() as i32 - 1)
    }
    /// |y − x| in units of this format's ulp at x; infinite when y is not finite.
    ///
    /// ```
    /// use brdfnorm::numeric::binary::Binary;
    /// use rug::Float;
    /// let x = Float::with_val(64, 1);
    /// assert_eq!(Binary::F64.ulps_from(1.0 + 2.0 * f64::EPSILON, &x), 2.0);
    /// assert!(Binary::F64.ulps_from(f64::NAN, &x).is_infinite());
    /// ```
    pub fn ulps_from(self, y: f64, x: &Float) -> f64 {
        if !y.is_finite() {
            return f64::INFINITY;
        }
        let d = Float::with_val(x.prec().max(64), Float::with_val(x.prec().max(64), y) - x).abs();
        (d >> self.ulp_exp(x)).to_f64()
    }
}

impl super::ziv_rounding::Target for Binary {
    type Rounded = f64;
    fn digits(&self) -> u64 {
        // Decimal digits that distinguish every value of the format: ⌈bits·log10 2⌉ + 1.
        match self {
            Binary::F32 => 9,
            Binary::F64 => 17,
        }
    }
    fn round_end(&self, x: &Float) -> Option<f64> {
        let r = self.round(x);
        (r.is_finite() && r != 0.0).then_some(r)
    }
}

/// The value correctly rounded to `target`, from `eval(p)` with its bound at p bits
/// ([`super::ziv_rounding::round`] with a binary target).
///
/// # Errors
/// The evaluator's errors; [`Error::RoundingUndecided`] at the precision cap.
///
/// ```
/// use brdfnorm::numeric::{Interval, binary::{Binary, round_binary}};
/// let pi = round_binary::<brdfnorm::numeric::Error, _>(Binary::F32, |p| Ok(Interval::pi(p))).unwrap();
/// assert_eq!(pi as f32, std::f32::consts::PI);
/// ```
pub fn round_binary<E: From<Error>, X: Into<super::Ball>>(
    target: Binary,
    eval: impl FnMut(u32) -> Result<X, E>,
) -> Result<f64, E> {
    super::ziv_rounding::round(&target, 0, eval)
}
