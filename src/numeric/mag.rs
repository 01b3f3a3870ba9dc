//! Bounds on non-negative reals as small floats: the radius of a [`super::Ball`].
//!
//! A [`Mag`] is m·2^e with a 30-bit mantissa (2²⁹ ≤ m < 2³⁰, or m = 0) and a 64-bit exponent —
//! the layout of Arb's `mag_t` — or +∞. Each operation says its direction in its name and keeps
//! it: [`Mag::add`], [`Mag::mul`], [`Mag::div`] and [`Mag::from_float`] round **up** (the result
//! is ≥ the exact value, and above it by at most 2^(−29) relative); the `_lower` ones round
//! **down**. A radius only ever has to be an upper bound, so these few directed operations are the
//! whole of its arithmetic, and none allocates.
//!
//! Hand-written because no crate offers it: rug's `Float` at 30 bits would do the same rounding
//! with a heap allocation per radius, which is what the midpoint–radius form is there to save.
//!
//! ```
//! use brdfnorm::numeric::Mag;
//! // 1/3 rounded up, then times 3: an upper bound of 1, above it by less than 2^(−28).
//! let third = Mag::from_u64(1).div(&Mag::from_u64(3));
//! let one = third.mul(&Mag::from_u64(3));
//! assert!(one >= Mag::from_u64(1) && one <= Mag::from_u64(1).add(&Mag::pow2(-28)));
//! ```

use std::cmp::Ordering;

use rug::Float;
use rug::float::Round;

const BITS: u32 = 30;
/// Exponents beyond this (in either direction) are past any MPFR float's range: above it a bound
/// is +∞, below it it is clamped up (still an upper bound).
const EXP_LIMIT: i64 = 1 << 40;

/// m·2^e ≥ 0 with 2²⁹ ≤ m < 2³⁰ (module docs), 0, or +∞.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct Mag {
    man: u32,
    exp: i64,
}

impl Mag {
    /// 0.
    pub const ZERO: Mag = Mag { man: 0, exp: 0 };
    /// +∞: no bound.
    pub const INFINITY: Mag = Mag {
        man: 1 << (BITS - 1),
        exp: i64::MAX,
    };

    /// m·2^e rounded up to 30 bits.
    fn up(m: u128, e: i64) -> Mag {
        Self::normalize(m, e, true)
    }

    /// m·2^e rounded down to 30 bits.
    fn down(m: u128, e: i64) -> Mag {
        Self::normalize(m, e, false)
    }

    fn normalize(m: u128, e: i64, up: bool) -> Mag {
        if m == 0 {
            return Mag::ZERO;
        }
        let bits = 128 - m.leading_zeros();
        let (mut q, mut e) = if bits > BITS {
            let s = bits - BITS;
            let lost = m & ((1u128 << s) - 1) != 0;
            ((m >> s) as u64 + u64::from(up && lost), e + i64::from(s))
        } else {
            ((m as u64) << (BITS - bits), e - i64::from(BITS - bits))
        };
        if q == 1 << BITS {
            q >>= 1;
            e += 1;
        }
        if e > EXP_LIMIT {
            return if up {
                Mag::INFINITY
            } else {
                Mag::pow2(EXP_LIMIT)
            };
        }
        if e < -EXP_LIMIT {
            return if up { Mag::pow2(-EXP_LIMIT) } else { Mag::ZERO };
        }
        Mag {
            man: q as u32,
            exp: e,
        }
    }

    /// 2^k, exactly (clamped to the exponent range).
    ///
    /// ```
    /// use brdfnorm::numeric::Mag;
    /// assert_eq!(Mag::pow2(-3).to_float().to_f64(), 0.125);
    /// ```
    pub fn pow2(k: i64) -> Mag {
        let k = k.clamp(-EXP_LIMIT, EXP_LIMIT);
        Mag {
            man: 1 << (BITS - 1),
            exp: k - i64::from(BITS - 1),
        }
    }

    /// The integer k rounded up.
    ///
    /// ```
    /// use brdfnorm::numeric::Mag;
    /// assert_eq!(Mag::from_u64(12345).to_float().to_f64(), 12345.0);
    /// assert!(Mag::from_u64(u64::MAX).to_float() >= u64::MAX);
    /// ```
    pub fn from_u64(k: u64) -> Mag {
        Self::up(u128::from(k), 0)
    }

    /// An upper bound of |x|: +∞ for an infinite or NaN x.
    ///
    /// ```
    /// use brdfnorm::numeric::Mag;
    /// use rug::Float;
    /// let third = Float::with_val(200, 1) / 3u32;
    /// let m = Mag::from_float(&-third.clone());
    /// assert!(m.to_float() > third && m.to_float() < third.clone() * (1.0 + 1e-8));
    /// ```
    pub fn from_float(x: &Float) -> Mag {
        Self::of_float(x, true)
    }

    /// A lower bound of |x| (0 for 0, and +∞'s lower bound is the largest bound for infinity).
    ///
    /// ```
    /// use brdfnorm::numeric::Mag;
    /// use rug::Float;
    /// let third = Float::with_val(200, 1) / 3u32;
    /// assert!(Mag::from_float_lower(&third).to_float() < third);
    /// ```
    pub fn from_float_lower(x: &Float) -> Mag {
        Self::of_float(x, false)
    }

    fn of_float(x: &Float, up: bool) -> Mag {
        // A normal float's significand, read in place: its top 30 bits, and whether any bit
        // below them is set. (Converting through an f64 cost a call into MPFR per radius, a
        // sixth of the instructions of the albedo band's ball arithmetic.)
        let (Some(sig), Some(e)) = (x.get_significand(), x.get_exp()) else {
            return if x.is_zero() {
                Mag::ZERO
            } else if up {
                Mag::INFINITY
            } else {
                Mag::pow2(EXP_LIMIT)
            };
        };
        let limbs = sig.as_limbs();
        let Some((&top, rest)) = limbs.split_last() else {
            return if up { Mag::INFINITY } else { Mag::ZERO };
        };
        // x = 0.1b₂b₃…₂ · 2^e, the top limb's highest bit the leading 1.
        let width = 8 * std::mem::size_of_val(&top) as u32;
        // A limb is 32 bits on some targets, 64 on this one.
        #[allow(clippy::useless_conversion)]
        let top = u64::from(top);
        let shift = width - BITS;
        let head = top >> shift;
        let lost = top & ((1u64 << shift) - 1) != 0 || rest.iter().any(|&l| l != 0);
        Self::normalize(
            u128::from(head + u64::from(up && lost)),
            i64::from(e) - i64::from(BITS),
            up,
        )
    }

    /// Whether this is 0.
    pub fn is_zero(&self) -> bool {
        self.man == 0
    }

    /// Whether this is finite.
    pub fn is_finite(&self) -> bool {
        self.exp != i64::MAX
    }

    /// The value as a float, exactly (64 bits hold 30; +∞ for +∞).
    ///
    /// ```
    /// use brdfnorm::numeric::Mag;
    /// assert!(Mag::INFINITY.to_float().is_infinite());
    /// assert_eq!(Mag::ZERO.to_float(), 0);
    /// ```
    pub fn to_float(&self) -> Float {
        if !self.is_finite() {
            return Float::with_val(64, rug::float::Special::Infinity);
        }
        let e = i32::try_from(self.exp).unwrap_or(if self.exp > 0 { i32::MAX } else { i32::MIN });
        Float::with_val(64, self.man) << e
    }

    /// The exponent of the bit just above the value: 2^(k−1) ≤ x < 2^k (`None` for 0 and +∞).
    ///
    /// ```
    /// use brdfnorm::numeric::Mag;
    /// assert_eq!(Mag::from_u64(5).bit_length(), Some(3));
    /// ```
    pub fn bit_length(&self) -> Option<i64> {
        (!self.is_zero() && self.is_finite()).then(|| self.exp + i64::from(BITS))
    }

    /// k·r·b^(k−1) rounded up: the mean-value bound on |(m + δ)^k − m^k| for |δ| ≤ r and
    /// |m| + r ≤ b (the derivative k·z^(k−1) is at most k·b^(k−1) on the segment), shared by
    /// the real and the complex power.
    ///
    /// ```
    /// use brdfnorm::numeric::Mag;
    /// // 3·2^(−10)·2² = 0.01171875, exactly.
    /// let r = Mag::power_radius(&Mag::pow2(-10), &Mag::from_u64(2), 3);
    /// assert_eq!(r.to_float().to_f64(), 0.01171875);
    /// ```
    pub fn power_radius(r: &Mag, b: &Mag, k: u32) -> Mag {
        if k == 0 {
            return Mag::ZERO;
        }
        let power = b.pow_u(k - 1);
        Mag::from_u64(u64::from(k)).mul(r).mul(&power)
    }

    /// xᵏ by squaring, each product rounded up.
    ///
    /// ```
    /// use brdfnorm::numeric::Mag;
    /// assert_eq!(Mag::from_u64(3).pow_u(4), Mag::from_u64(81));
    /// assert_eq!(Mag::pow2(-7).pow_u(0), Mag::from_u64(1));
    /// ```
    pub fn pow_u(&self, k: u32) -> Mag {
        let mut power = Mag::from_u64(1);
        let (mut base, mut e) = (*self, k);
        while e > 0 {
            if e & 1 == 1 {
                power = power.mul(&base);
            }
            base = base.mul(&base);
            e >>= 1;
        }
        power
    }

    /// a + b rounded up.
    ///
    /// ```
    /// use brdfnorm::numeric::Mag;
    /// // 1 + 2^(−100): the tiny term still rounds the sum up.
    /// let s = Mag::from_u64(1).add(&Mag::pow2(-100));
    /// assert!(s > Mag::from_u64(1));
    /// ```
    pub fn add(&self, o: &Mag) -> Mag {
        if !self.is_finite() || !o.is_finite() {
            return Mag::INFINITY;
        }
        if o.is_zero() {
            return *self;
        }
        if self.is_zero() {
            return *o;
        }
        let (big, small) = if self.exp >= o.exp {
            (self, o)
        } else {
            (o, self)
        };
        let d = big.exp - small.exp;
        if d <= 33 {
            // The common case in 64 bits: 2³⁰·2³³ + 2³⁰ < 2⁶⁴, and at least 31 bits (big's
            // mantissa is at least 2²⁹, the sum at d = 0 at least 2³⁰).
            let m = (u64::from(big.man) << d) + u64::from(small.man);
            let s = 64 - m.leading_zeros() - BITS;
            let lost = m & ((1u64 << s) - 1) != 0;
            let (mut q, mut e) = ((m >> s) + u64::from(lost), small.exp + i64::from(s));
            if q == 1 << BITS {
                q >>= 1;
                e += 1;
            }
            if e > EXP_LIMIT {
                return Mag::INFINITY;
            }
            Mag {
                man: q as u32,
                exp: e,
            }
        } else if d <= 64 {
            let m = (u128::from(big.man) << d) + u128::from(small.man);
            Self::up(m, small.exp)
        } else {
            // small < 2^(e_big − 34): below a quarter of big's last bit; a sticky bit rounds up.
            Self::up((u128::from(big.man) << 2) | 1, big.exp - 2)
        }
    }

    /// a·b rounded up.
    ///
    /// ```
    /// use brdfnorm::numeric::Mag;
    /// assert_eq!(Mag::from_u64(6).mul(&Mag::pow2(-1)), Mag::from_u64(3));
    /// ```
    pub fn mul(&self, o: &Mag) -> Mag {
        if self.is_zero() || o.is_zero() {
            return if self.is_finite() && o.is_finite() {
                Mag::ZERO
            } else {
                Mag::INFINITY
            };
        }
        if !self.is_finite() || !o.is_finite() {
            return Mag::INFINITY;
        }
        Self::up(u128::from(self.man) * u128::from(o.man), self.exp + o.exp)
    }

    /// a·b rounded down.
    pub fn mul_lower(&self, o: &Mag) -> Mag {
        if self.is_zero() || o.is_zero() {
            return Mag::ZERO;
        }
        if !self.is_finite() || !o.is_finite() {
            return Mag::pow2(EXP_LIMIT);
        }
        Self::down(u128::from(self.man) * u128::from(o.man), self.exp + o.exp)
    }

    /// a/b rounded up; +∞ for b = 0.
    ///
    /// ```
    /// use brdfnorm::numeric::Mag;
    /// assert_eq!(Mag::from_u64(1).div(&Mag::from_u64(4)), Mag::pow2(-2));
    /// assert!(!Mag::from_u64(1).div(&Mag::ZERO).is_finite());
    /// ```
    pub fn div(&self, o: &Mag) -> Mag {
        if o.is_zero() || !self.is_finite() {
            return Mag::INFINITY;
        }
        if self.is_zero() || !o.is_finite() {
            return Mag::ZERO;
        }
        // 30 bits over 30 bits with 34 bits of headroom: a quotient of at least 34 bits, whose
        // ceiling rounds up to the same 30 bits as the exact quotient would (and in u64, where a
        // u128 division is a library call).
        let num = u64::from(self.man) << 34;
        let den = u64::from(o.man);
        let q = num.div_ceil(den);
        Self::up(u128::from(q), self.exp - 34 - o.exp)
    }

    /// a − b rounded down, and 0 when b ≥ a.
    ///
    /// ```
    /// use brdfnorm::numeric::Mag;
    /// assert_eq!(Mag::from_u64(5).sub_lower(&Mag::from_u64(3)), Mag::from_u64(2));
    /// assert!(Mag::from_u64(3).sub_lower(&Mag::from_u64(5)).is_zero());
    /// ```
    pub fn sub_lower(&self, o: &Mag) -> Mag {
        if *o >= *self {
            return Mag::ZERO;
        }
        if o.is_zero() {
            return *self;
        }
        if !self.is_finite() {
            return Mag::pow2(EXP_LIMIT);
        }
        let d = self.exp - o.exp; // ≥ 0, since o < self and both are normalized
        if d <= 64 {
            let m = (u128::from(self.man) << d) - u128::from(o.man);
            Self::down(m, o.exp)
        } else {
            // o is below a quarter of self's last bit: self minus one quarter-ulp, rounded down.
            Self::down((u128::from(self.man) << 2) - 1, self.exp - 2)
        }
    }

    /// e^x − 1 rounded up, for the radius of an exponential.
    ///
    /// ```
    /// use brdfnorm::numeric::Mag;
    /// use rug::Float;
    /// let e = Mag::from_u64(1).expm1();
    /// assert!(e.to_float() >= Float::with_val(64, 1).exp_m1());
    /// ```
    pub fn expm1(&self) -> Mag {
        if !self.is_finite() {
            return Mag::INFINITY;
        }
        if self.is_zero() {
            return Mag::ZERO;
        }
        if self.exp + i64::from(BITS) > 30 {
            return Mag::INFINITY;
        }
        let x = self.to_float();
        Mag::from_float(&Float::with_val_round(64, x.exp_m1_ref(), Round::Up).0)
    }

    /// √x rounded down, for the divisor in the radius of a square root.
    ///
    /// ```
    /// use brdfnorm::numeric::Mag;
    /// assert_eq!(Mag::from_u64(16).sqrt_lower(), Mag::from_u64(4));
    /// assert!(Mag::from_u64(2).sqrt_lower().to_float() < 1.4142136);
    /// ```
    pub fn sqrt_lower(&self) -> Mag {
        if !self.is_finite() {
            return Mag::pow2(EXP_LIMIT / 2);
        }
        let x = self.to_float();
        Mag::from_float_lower(&Float::with_val_round(64, x.sqrt_ref(), Round::Down).0)
    }
}

impl PartialOrd for Mag {
    fn partial_cmp(&self, o: &Mag) -> Option<Ordering> {
        Some(self.cmp(o))
    }
}

/// By value: normalized mantissas compare by exponent first.
impl Ord for Mag {
    fn cmp(&self, o: &Mag) -> Ordering {
        match (self.is_zero(), o.is_zero()) {
            (true, true) => Ordering::Equal,
            (true, false) => Ordering::Less,
            (false, true) => Ordering::Greater,
            _ => self.exp.cmp(&o.exp).then(self.man.cmp(&o.man)),
        }
    }
}
