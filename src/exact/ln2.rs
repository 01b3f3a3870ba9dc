//! Numbers α + β·ln 2 with α, β ∈ Q(√2): the exact values at the exceptional exponents.
//!
//! At n = −2 and n = −4 the Blinn-Phong closed forms are 0/0 and the hemisphere integral picks up a
//! ln 2 (MATH.md). ln 2 is transcendental, so {1, ln 2} is linearly independent over Q(√2) and two
//! such numbers are equal exactly when both parts are: equality stays decidable. The sign, which
//! needs ln 2's value, is decided by interval evaluation at growing precision.

use std::cmp::Ordering;
use std::fmt;

use rug::Float;
use rug::float::Round;
use rug::ops::{AddAssignRound, MulAssignRound};

use super::qsqrt2::{DivisionByZero, QSqrt2};
use super::rational::Rat;

/// `alg + ln2 · ln 2`.
///
/// ```
/// use brdfnorm::exact::{QSqrt2, WithLn2};
/// use rug::Rational;
/// // 4(1 − ln 2): E(−2)/π of blinn-phong-brdf.
/// let e = WithLn2::new(QSqrt2::<Rational>::from_i64(4), QSqrt2::from_i64(-4));
/// assert_eq!(e.to_string(), "4 − 4·ln 2");
/// assert!(e.is_positive());
/// ```
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub struct WithLn2<R> {
    alg: QSqrt2<R>,
    ln2: QSqrt2<R>,
}

impl<R: Rat> WithLn2<R> {
    /// `alg + ln2 · ln 2`.
    pub fn new(alg: QSqrt2<R>, ln2: QSqrt2<R>) -> Self {
        WithLn2 { alg, ln2 }
    }
    /// The algebraic number `alg` (no ln 2 part).
    pub fn algebraic(alg: QSqrt2<R>) -> Self {
        WithLn2 {
            alg,
            ln2: QSqrt2::zero(),
        }
    }
    /// `ln 2`.
    pub fn ln2() -> Self {
        WithLn2 {
            alg: QSqrt2::zero(),
            ln2: QSqrt2::one(),
        }
    }
    /// The algebraic part.
    pub fn alg(&self) -> &QSqrt2<R> {
        &self.alg
    }
    /// The coefficient of ln 2.
    pub fn ln2_part(&self) -> &QSqrt2<R> {
        &self.ln2
    }
    /// The value as an element of Q(√2), when it has no ln 2 part.
    pub fn as_algebraic(&self) -> Option<&QSqrt2<R>> {
        self.ln2.is_zero().then_some(&self.alg)
    }
    /// `self + o`.
    #[allow(clippy::should_implement_trait)]
    pub fn add(&self, o: &Self) -> Self {
        WithLn2 {
            alg: self.alg.add(&o.alg),
            ln2: self.ln2.add(&o.ln2),
        }
    }
    /// `self − o`.
    #[allow(clippy::should_implement_trait)]
    pub fn sub(&self, o: &Self) -> Self {
        WithLn2 {
            alg: self.alg.sub(&o.alg),
            ln2: self.ln2.sub(&o.ln2),
        }
    }
    /// `self · c` for `c` ∈ Q(√2) (the set is a Q(√2)-vector space, not a ring: ln²2 is outside).
    pub fn scale(&self, c: &QSqrt2<R>) -> Self {
        WithLn2 {
            alg: self.alg.mul(c),
            ln2: self.ln2.mul(c),
        }
    }
    /// `self / c` for `c` ∈ Q(√2).
    ///
    /// # Errors
    /// [`DivisionByZero`] when `c = 0`.
    pub fn div_algebraic(&self, c: &QSqrt2<R>) -> Result<Self, DivisionByZero> {
        Ok(WithLn2 {
            alg: self.alg.checked_div(c)?,
            ln2: self.ln2.checked_div(c)?,
        })
    }
    /// Whether `self = 0` (decided exactly by linear independence of 1 and ln 2).
    pub fn is_zero(&self) -> bool {
        self.alg.is_zero() && self.ln2.is_zero()
    }
    /// Whether `self > 0`.
    pub fn is_positive(&self) -> bool {
        self.signum() == Ordering::Greater
    }

    /// The exact sign. Without a ln 2 part it is Q(√2)'s exact sign; otherwise the number is
    /// transcendental (nonzero), and an enclosure computed with directed rounding at doubling
    /// precision excludes 0 after finitely many steps.
    pub fn signum(&self) -> Ordering {
        if self.ln2.is_zero() {
            return self.alg.signum();
        }
        let mut prec = 64u32;
        loop {
            let (lo, hi) = self.enclose(prec);
            if lo > 0 {
                return Ordering::Greater;
            }
            if hi < 0 {
                return Ordering::Less;
            }
            prec = prec.saturating_mul(2);
        }
    }

    /// A rigorous enclosure `[lo, hi]` of the value, computed with outward rounding at `prec` bits.
    pub fn enclose(&self, prec: u32) -> (Float, Float) {
        let part = |q: &QSqrt2<R>, round: Round| -> Float {
            // b√2 rounded towards `round` takes √2 from the other side when b < 0.
            let b = q.b();
            let sqrt_dir = if b.signum() == Ordering::Less {
                flip(round)
            } else {
                round
            };
            let mut sqrt2 = Float::with_val(prec, 2);
            sqrt2.sqrt_round(sqrt_dir);
            let mut acc = Float::with_val_round(prec, b.to_rug(), round).0;
            acc.mul_assign_round(&sqrt2, round);
            acc.add_assign_round(Float::with_val_round(prec, q.a().to_rug(), round).0, round);
            acc
        };
        let ln2 = |round: Round| Float::with_val_round(prec, rug::float::Constant::Log2, round).0;
        let scaled = |round: Round| -> Float {
            // c·ln 2 with c's sign choosing which end of ln 2 to use.
            let c_lo = part(&self.ln2, Round::Down);
            let c_hi = part(&self.ln2, Round::Up);
            let cands = [
                Float::with_val_round(prec, &c_lo * &ln2(Round::Down), round).0,
                Float::with_val_round(prec, &c_lo * &ln2(Round::Up), round).0,
                Float::with_val_round(prec, &c_hi * &ln2(Round::Down), round).0,
                Float::with_val_round(prec, &c_hi * &ln2(Round::Up), round).0,
            ];
            let down = round == Round::Down;
            cands
                .into_iter()
                .reduce(|a, b| if (b < a) == down { b } else { a })
                .expect("four candidates")
        };
        let mut lo = part(&self.alg, Round::Down);
        lo.add_assign_round(scaled(Round::Down), Round::Down);
        let mut hi = part(&self.alg, Round::Up);
        hi.add_assign_round(scaled(Round::Up), Round::Up);
        (lo, hi)
    }

    /// Converts the coefficients to another rational backend (exact).
    pub fn convert<S: Rat>(&self) -> WithLn2<S> {
        WithLn2 {
            alg: self.alg.convert(),
            ln2: self.ln2.convert(),
        }
    }
}

fn flip(r: Round) -> Round {
    match r {
        Round::Down => Round::Up,
        Round::Up => Round::Down,
        other => other,
    }
}

/// Writes `α + β·ln 2`, parenthesizing a two-part β: `4 − 4·ln 2`, `(1 + √2)·ln 2`.
impl<R: Rat> fmt::Display for WithLn2<R> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if self.ln2.is_zero() {
            return write!(f, "{}", self.alg);
        }
        let two_part = !self.ln2.a().is_zero() && !self.ln2.b().is_zero();
        let coef = |f: &mut fmt::Formatter<'_>, c: &QSqrt2<R>| -> fmt::Result {
            if two_part {
                write!(f, "({c})·ln 2")
            } else if *c == QSqrt2::one() {
                write!(f, "ln 2")
            } else {
                write!(f, "{c}·ln 2")
            }
        };
        if self.alg.is_zero() {
            return coef(f, &self.ln2);
        }
        write!(f, "{}", self.alg)?;
        if !two_part && self.ln2.signum() == Ordering::Less {
            write!(f, " − ")?;
            coef(f, &self.ln2.neg())
        } else {
            write!(f, " + ")?;
            coef(f, &self.ln2)
        }
    }
}
