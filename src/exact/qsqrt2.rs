//! The quadratic field Q(√2): numbers a + b√2 with a, b rational.
//!
//! Every E(n)/π and F(n)·π of the lobes at an integer exponent lies here, because
//! 2^(−n/2) = 2^(−(n+1)/2)·√2 for odd n. All operations are exact; the sign is decided without
//! floating point (compare a² with 2b²), so comparisons are exact too.

use std::cmp::Ordering;
use std::fmt;
use std::ops::{Add, Mul, Neg, Sub};

use rug::Float;

use super::rational::{Rat, fmt_fraction};

/// `a + b√2` with `a`, `b` ∈ Q, over the rational backend `R`.
///
/// ```
/// use brdfnorm::exact::QSqrt2;
/// use rug::Rational;
/// // 1 + 2^(−1/2) = 1 + √2/2, and its inverse 2 − √2.
/// let x = QSqrt2::<Rational>::one().add(&QSqrt2::pow2_half(-1));
/// assert_eq!(x.to_string(), "1 + 1/2·√2");
/// assert_eq!(x.inv().unwrap().to_string(), "2 − √2");
/// ```
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub struct QSqrt2<R> {
    a: R,
    b: R,
}

/// Division by zero in an exact field.
#[derive(Clone, Copy, Debug, PartialEq, Eq, thiserror::Error)]
#[error("division by zero in an exact computation")]
pub struct DivisionByZero;

impl<R: Rat> QSqrt2<R> {
    /// `a + b√2`.
    pub fn new(a: R, b: R) -> Self {
        QSqrt2 { a, b }
    }
    /// The rational `a` (as `a + 0√2`).
    pub fn rational(a: R) -> Self {
        QSqrt2 { a, b: R::zero() }
    }
    /// 0.
    pub fn zero() -> Self {
        Self::rational(R::zero())
    }
    /// 1.
    pub fn one() -> Self {
        Self::rational(R::one())
    }
    /// The integer `v`.
    pub fn from_i64(v: i64) -> Self {
        Self::rational(R::from_i64(v))
    }
    /// √2.
    pub fn sqrt2() -> Self {
        QSqrt2 {
            a: R::zero(),
            b: R::one(),
        }
    }
    /// The rational part `a`.
    pub fn a(&self) -> &R {
        &self.a
    }
    /// The coefficient `b` of √2.
    pub fn b(&self) -> &R {
        &self.b
    }

    /// `2^(k/2)` exactly, for any integer `k`: `2^(k/2)` for even `k`, `2^((k−1)/2)·√2` for odd.
    ///
    /// ```
    /// use brdfnorm::exact::QSqrt2;
    /// use rug::Rational;
    /// assert_eq!(QSqrt2::<Rational>::pow2_half(-3).to_string(), "1/4·√2");
    /// assert_eq!(QSqrt2::<Rational>::pow2_half(4).to_string(), "4");
    /// ```
    pub fn pow2_half(k: i64) -> Self {
        let half = k.div_euclid(2);
        if k.rem_euclid(2) == 0 {
            Self::rational(R::pow2(half))
        } else {
            QSqrt2 {
                a: R::zero(),
                b: R::pow2(half),
            }
        }
    }

    /// `self + o`.
    #[allow(clippy::should_implement_trait)]
    pub fn add(&self, o: &Self) -> Self {
        QSqrt2 {
            a: self.a.add(&o.a),
            b: self.b.add(&o.b),
        }
    }
    /// `self − o`.
    #[allow(clippy::should_implement_trait)]
    pub fn sub(&self, o: &Self) -> Self {
        QSqrt2 {
            a: self.a.sub(&o.a),
            b: self.b.sub(&o.b),
        }
    }
    /// `self · o = (ac + 2bd) + (ad + bc)√2`.
    #[allow(clippy::should_implement_trait)]
    pub fn mul(&self, o: &Self) -> Self {
        let ac = self.a.mul(&o.a);
        let bd2 = self.b.mul(&o.b).mul_pow2(1);
        let ad = self.a.mul(&o.b);
        let bc = self.b.mul(&o.a);
        QSqrt2 {
            a: ac.add(&bd2),
            b: ad.add(&bc),
        }
    }
    /// `self · r` for rational `r`.
    pub fn scale(&self, r: &R) -> Self {
        QSqrt2 {
            a: self.a.mul(r),
            b: self.b.mul(r),
        }
    }
    /// `self · 2^k`.
    pub fn mul_pow2(&self, k: i64) -> Self {
        QSqrt2 {
            a: self.a.mul_pow2(k),
            b: self.b.mul_pow2(k),
        }
    }
    /// `−self`.
    #[allow(clippy::should_implement_trait)]
    pub fn neg(&self) -> Self {
        QSqrt2 {
            a: self.a.neg(),
            b: self.b.neg(),
        }
    }
    /// The field norm `a² − 2b²`, zero only for 0 (√2 is irrational).
    pub fn norm(&self) -> R {
        self.a.mul(&self.a).sub(&self.b.mul(&self.b).mul_pow2(1))
    }
    /// The conjugate `a − b√2`.
    pub fn conj(&self) -> Self {
        QSqrt2 {
            a: self.a.clone(),
            b: self.b.neg(),
        }
    }
    /// `1/self = (a − b√2)/(a² − 2b²)`.
    ///
    /// # Errors
    /// [`DivisionByZero`] when `self = 0`.
    pub fn inv(&self) -> Result<Self, DivisionByZero> {
        let n = self.norm();
        if n.is_zero() {
            return Err(DivisionByZero);
        }
        let c = self.conj();
        Ok(QSqrt2 {
            a: c.a.checked_div(&n).ok_or(DivisionByZero)?,
            b: c.b.checked_div(&n).ok_or(DivisionByZero)?,
        })
    }
    /// `self / o`.
    ///
    /// # Errors
    /// [`DivisionByZero`] when `o = 0`.
    pub fn checked_div(&self, o: &Self) -> Result<Self, DivisionByZero> {
        if o.b.is_zero() {
            // Rational divisor: avoid the norm's squarings, which dominate at large n.
            return Ok(QSqrt2 {
                a: self.a.checked_div(&o.a).ok_or(DivisionByZero)?,
                b: self.b.checked_div(&o.a).ok_or(DivisionByZero)?,
            });
        }
        Ok(self.mul(&o.inv()?))
    }
    /// `self^k` for any integer `k` (negative powers invert).
    ///
    /// # Errors
    /// [`DivisionByZero`] for a negative power of 0.
    pub fn powi(&self, k: i64) -> Result<Self, DivisionByZero> {
        let base = if k < 0 { self.inv()? } else { self.clone() };
        let mut e = k.unsigned_abs();
        let mut acc = Self::one();
        let mut sq = base;
        while e > 0 {
            if e & 1 == 1 {
                acc = acc.mul(&sq);
            }
            e >>= 1;
            if e > 0 {
                sq = sq.mul(&sq);
            }
        }
        Ok(acc)
    }

    /// Whether `self = 0`.
    pub fn is_zero(&self) -> bool {
        self.a.is_zero() && self.b.is_zero()
    }

    /// The exact sign of `a + b√2`: when a and b disagree, the larger of a² and 2b² wins.
    pub fn signum(&self) -> Ordering {
        let (sa, sb) = (self.a.signum(), self.b.signum());
        if sb == Ordering::Equal || sa == sb {
            return if sa == Ordering::Equal { sb } else { sa };
        }
        if sa == Ordering::Equal {
            return sb;
        }
        let a2 = self.a.mul(&self.a);
        let b2 = self.b.mul(&self.b).mul_pow2(1);
        if a2 > b2 { sa } else { sb }
    }

    /// Total bit size of the four integers: what exact arithmetic on this number costs.
    pub fn bits(&self) -> u64 {
        self.a.bits() + self.b.bits()
    }

    /// Converts the coefficients to another rational backend (exact).
    pub fn convert<S: Rat>(&self) -> QSqrt2<S> {
        QSqrt2 {
            a: S::from_rug(&self.a.to_rug()),
            b: S::from_rug(&self.b.to_rug()),
        }
    }

    /// The parts of `a + b√2` as floats of `prec` bits, each correctly rounded: `(a, b·√2)`.
    /// Summing them is left to the caller, which knows how to account for cancellation.
    pub fn float_parts(&self, prec: u32) -> (Float, Float) {
        let a = self.a.to_float(prec);
        let b = if self.b.is_zero() {
            Float::with_val(prec, 0)
        } else {
            self.b.to_float(prec) * Float::with_val(prec, 2).sqrt()
        };
        (a, b)
    }
}

impl<R: Rat> PartialOrd for QSqrt2<R> {
    fn partial_cmp(&self, other: &Self) -> Option<Ordering> {
        Some(self.cmp(other))
    }
}

impl<R: Rat> Ord for QSqrt2<R> {
    /// Exact order: the sign of the difference.
    fn cmp(&self, other: &Self) -> Ordering {
        self.sub(other).signum()
    }
}

impl<R: Rat> Add for &QSqrt2<R> {
    type Output = QSqrt2<R>;
    fn add(self, o: Self) -> QSqrt2<R> {
        QSqrt2::add(self, o)
    }
}
impl<R: Rat> Sub for &QSqrt2<R> {
    type Output = QSqrt2<R>;
    fn sub(self, o: Self) -> QSqrt2<R> {
        QSqrt2::sub(self, o)
    }
}
impl<R: Rat> Mul for &QSqrt2<R> {
    type Output = QSqrt2<R>;
    fn mul(self, o: Self) -> QSqrt2<R> {
        QSqrt2::mul(self, o)
    }
}
impl<R: Rat> Neg for &QSqrt2<R> {
    type Output = QSqrt2<R>;
    fn neg(self) -> QSqrt2<R> {
        QSqrt2::neg(self)
    }
}

/// Writes `a + b√2` in lowest terms, dropping zero parts and unit coefficients:
/// `3/4`, `√2`, `1/2 − 3/4·√2`, `0`.
impl<R: Rat> fmt::Display for QSqrt2<R> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let a = self.a.to_rug();
        let b = self.b.to_rug();
        let b_abs = b.clone().abs();
        let b_neg = b.cmp0() == Ordering::Less;
        let write_b = |f: &mut fmt::Formatter<'_>| -> fmt::Result {
            if b_abs == 1 {
                write!(f, "√2")
            } else {
                fmt_fraction(f, &b_abs)?;
                write!(f, "·√2")
            }
        };
        match (a.cmp0() == Ordering::Equal, b.cmp0() == Ordering::Equal) {
            (_, true) => fmt_fraction(f, &a),
            (true, false) => {
                if b_neg {
                    write!(f, "−")?;
                }
                write_b(f)
            }
            (false, false) => {
                fmt_fraction(f, &a)?;
                write!(f, " {} ", if b_neg { "−" } else { "+" })?;
                write_b(f)
            }
        }
    }
}
