//! Midpoint–radius enclosures: a full-precision midpoint rounded to nearest and a radius bounded
//! above by a small float ([`Mag`]) — the representation of Arb's balls (docs/math.md,
//! § What "checked" means).
//!
//! A [`Ball`] m ± r stands for a real x with |x − m| ≤ r. An operation computes the midpoint once,
//! rounded to nearest (MPFR reports whether it rounded; if so the error is at most half an ulp —
//! except ln, exp and atan at up to 320 bits, whose midpoints come from a table and a short series
//! within 0.57 ulp, by their own bound: `elementary`), and the radius from the inputs' radii in a
//! few 30-bit operations rounded up:
//!
//! - (a ± r_a) + (b ± r_b) ⊂ (a + b) ± (r_a + r_b);
//! - (a ± r_a)(b ± r_b) ⊂ ab ± (|a| r_b + |b| r_a + r_a r_b);
//! - (a ± r_a)/(b ± r_b) ⊂ a/b ± (|a| r_b + |b| r_a)/(|b|(|b| − r_b)), for r_b < |b|;
//! - √(m ± r) ⊂ √m ± r/(√m + √(m − r)), for r < m (√ is concave: the slope on [m − r, m + r]
//!   is at most 1/(2√(m − r)), and the secant bound above is exact);
//! - e^(m ± r) ⊂ e^m ± e^m (e^r − 1), and likewise expm1 and 2ˣ = e^(x ln 2);
//! - ln(m ± r) ⊂ ln m ± r/(m − r), for r < m (the slope 1/t is at most 1/(m − r));
//!
//! each plus the midpoint's own rounding error. Against the endpoint form ([`super::Interval`]),
//! which rounds every operation twice at full precision, this costs one full-precision rounding
//! per operation: proving costs little more than estimating. The endpoint form stays where it is
//! cheaper: at low precision, and for monotone functions over wide arguments, where a first-order
//! radius would overestimate.
//!
//! ```
//! use brdfnorm::numeric::Ball;
//! use rug::Float;
//! // √2 · √2 encloses 2, with a radius of a few ulps at 200 bits.
//! let r = Ball::exact(Float::with_val(200, 2)).sqrt();
//! let two = r.mul(&r);
//! assert!(two.contains(&Float::with_val(200, 2)));
//! assert!(two.rad().to_float() < Float::with_val(64, 1) >> 196u32);
//! ```

use std::cmp::Ordering;

use rug::float::{Constant, Round};
use rug::ops::Pow;
use rug::{Float, Integer, Rational};

use super::interval::Interval;
use super::mag::Mag;

mod elementary;

/// m ± r: a midpoint float and a radius bound (module docs). A ball with an infinite radius
/// encloses the whole line: nothing is known.
#[derive(Clone, Debug, PartialEq)]
pub struct Ball {
    mid: Float,
    rad: Mag,
}

/// The bound on |v − x| for v = x rounded to nearest at v's precision, given MPFR's report of the
/// direction it rounded: 0 if exact, else half an ulp of v, 2^(EXP(v) − p − 1).
pub(super) fn rounding_error(v: &Float, dir: Ordering) -> Mag {
    if dir == Ordering::Equal {
        return Mag::ZERO;
    }
    match v.get_exp() {
        Some(e) => Mag::pow2(i64::from(e) - i64::from(v.prec()) - 1),
        // A rounding to 0 (underflow) or to ±∞: no bound from the midpoint.
        None => Mag::INFINITY,
    }
}

/// From this precision on [`Ball::div_integer`] divides in integers.
const INTEGER_DIVISION_BITS: u32 = 4096;

/// `expr` at `prec` bits, rounded to nearest, with its rounding error.
fn nearest<T>(prec: u32, expr: T) -> (Float, Mag)
where
    Float: rug::ops::AssignRound<T, Round = Round, Ordering = Ordering>,
{
    let (v, dir) = Float::with_val_round(prec, expr, Round::Nearest);
    let err = rounding_error(&v, dir);
    (v, err)
}

impl Ball {
    /// The whole line at `prec` bits.
    ///
    /// ```
    /// assert!(!brdfnorm::numeric::Ball::entire(64).is_finite());
    /// ```
    pub fn entire(prec: u32) -> Ball {
        Ball {
            mid: Float::with_val(prec, 0),
            rad: Mag::INFINITY,
        }
    }

    /// The float v exactly: v ± 0.
    ///
    /// ```
    /// use brdfnorm::numeric::Ball;
    /// assert!(Ball::exact(rug::Float::with_val(64, 3)).rad().is_zero());
    /// ```
    pub fn exact(v: Float) -> Ball {
        if !v.is_finite() {
            return Ball::entire(v.prec());
        }
        Ball {
            mid: v,
            rad: Mag::ZERO,
        }
    }

    /// m ± r from a midpoint and a radius of the caller's own analysis.
    ///
    /// ```
    /// use brdfnorm::numeric::{Ball, Mag};
    /// let b = Ball::new(rug::Float::with_val(64, 1), Mag::pow2(-2));
    /// assert!(b.contains(&rug::Float::with_val(64, 1.25)) && !b.contains(&rug::Float::with_val(64, 1.5)));
    /// ```
    pub fn new(mid: Float, rad: Mag) -> Ball {
        if !mid.is_finite() {
            return Ball::entire(mid.prec());
        }
        Ball { mid, rad }
    }

    /// A value correctly rounded to nearest at its precision: v ± ½ulp.
    ///
    /// ```
    /// use brdfnorm::numeric::Ball;
    /// use rug::Float;
    /// let third = Ball::from_nearest(Float::with_val(53, 1) / 3u32);
    /// assert!(third.contains(&(Float::with_val(200, 1) / 3u32)));
    /// ```
    pub fn from_nearest(v: Float) -> Ball {
        let err = rounding_error(&v, Ordering::Less);
        Ball::new(v, err)
    }

    /// The rational r at `prec` bits: r rounded to nearest ± its rounding error (0 when r is a
    /// `prec`-bit float).
    ///
    /// ```
    /// use brdfnorm::numeric::Ball;
    /// use rug::{Float, Rational};
    /// assert!(Ball::rational(&Rational::from((3, 4)), 64).rad().is_zero());
    /// let tenth = Ball::rational(&Rational::from((1, 10)), 53);
    /// assert_eq!(tenth.mid().to_f64(), 0.1);
    /// assert!(!tenth.rad().is_zero());
    /// ```
    pub fn rational(r: &Rational, prec: u32) -> Ball {
        let (v, err) = nearest(prec, r);
        Ball::new(v, err)
    }

    /// The integer z at `prec` bits (exact when z fits).
    ///
    /// ```
    /// use brdfnorm::numeric::Ball;
    /// use rug::Integer;
    /// assert!(Ball::integer(&Integer::from(12345), 64).rad().is_zero());
    /// ```
    pub fn integer(z: &Integer, prec: u32) -> Ball {
        let (v, err) = nearest(prec, z);
        Ball::new(v, err)
    }

    /// The integer z at the fewest bits that hold it exactly, `prec` at most (rounded there if
    /// longer). Operations take the wider operand's precision, and MPFR's products and quotients
    /// with a short operand cost a multiple of its length: a coefficient a thousand bits long
    /// times a million-bit π costs a pass over π, where [`Ball::integer`] at full precision
    /// would cost a full-length product.
    ///
    /// ```
    /// use brdfnorm::numeric::Ball;
    /// use rug::Integer;
    /// let z = Ball::short_integer(&Integer::from(12345), 10_000);
    /// assert!(z.rad().is_zero() && z.prec() <= 14);
    /// assert_eq!(z.mul(&Ball::pi(10_000)).prec(), 10_000);
    /// ```
    pub fn short_integer(z: &Integer, prec: u32) -> Ball {
        let bits = z.significant_bits() - z.find_one(0).unwrap_or(0);
        Ball::integer(z, bits.clamp(2, prec.max(2)))
    }

    /// π at `prec` bits: [`super::pi::pi`] (correctly rounded) ± ½ulp.
    ///
    /// ```
    /// use brdfnorm::numeric::Ball;
    /// let pi = Ball::pi(53);
    /// assert!(pi.contains(&rug::Float::with_val(300, rug::float::Constant::Pi)));
    /// ```
    pub fn pi(prec: u32) -> Ball {
        Ball::from_nearest(super::pi::pi(prec))
    }

    /// 1/π at `prec` bits: [`super::pi::inv_pi`] (correctly rounded) ± ½ulp.
    ///
    /// ```
    /// use brdfnorm::numeric::Ball;
    /// use rug::{Float, float::Constant};
    /// let r = Ball::inv_pi(64);
    /// assert!(r.contains(&(Float::with_val(300, 1) / Float::with_val(300, Constant::Pi))));
    /// ```
    pub fn inv_pi(prec: u32) -> Ball {
        Ball::from_nearest(super::pi::inv_pi(prec))
    }

    /// ln 2 at `prec` bits (MPFR's, correctly rounded) ± ½ulp.
    ///
    /// ```
    /// use brdfnorm::numeric::Ball;
    /// assert!(Ball::ln2(64).contains(&rug::Float::with_val(300, rug::float::Constant::Log2)));
    /// ```
    pub fn ln2(prec: u32) -> Ball {
        let (v, err) = nearest(prec, Constant::Log2);
        Ball::new(v, err)
    }

    /// The ball about the interval's midpoint that holds it.
    ///
    /// ```
    /// use brdfnorm::numeric::{Ball, Interval};
    /// use rug::Float;
    /// let i = Interval::from_ends(Float::with_val(64, 1), Float::with_val(64, 2));
    /// let b = Ball::from_interval(&i);
    /// assert_eq!((b.mid().to_f64(), b.rad().to_float().to_f64()), (1.5, 0.5));
    /// ```
    pub fn from_interval(i: &Interval) -> Ball {
        if !i.is_bounded() {
            return Ball::entire(i.prec());
        }
        let mid = i.mid();
        let up = Float::with_val_round(64, i.hi() - &mid, Round::Up).0;
        let down = Float::with_val_round(64, &mid - i.lo(), Round::Up).0;
        Ball::new(mid, Mag::from_float(&up.max(&down)))
    }

    /// [m − r, m + r] rounded outward at the midpoint's precision.
    ///
    /// ```
    /// use brdfnorm::numeric::{Ball, Mag};
    /// let i = Ball::new(rug::Float::with_val(64, 1), Mag::pow2(-1)).to_interval();
    /// assert_eq!((i.lo().to_f64(), i.hi().to_f64()), (0.5, 1.5));
    /// ```
    pub fn to_interval(&self) -> Interval {
        if !self.is_finite() {
            return Interval::entire(self.prec());
        }
        let (lo, hi) = self.ends(self.prec());
        Interval::from_ends(lo, hi)
    }

    /// m − r rounded down and m + r rounded up, at `prec` bits.
    pub fn ends(&self, prec: u32) -> (Float, Float) {
        let r = self.rad.to_float();
        (
            Float::with_val_round(prec, &self.mid - &r, Round::Down).0,
            Float::with_val_round(prec, &self.mid + &r, Round::Up).0,
        )
    }

    /// The midpoint (a copy, as [`Interval::mid`]; [`Ball::mid_ref`] borrows it).
    pub fn mid(&self) -> Float {
        self.mid.clone()
    }
    /// The midpoint, borrowed.
    pub fn mid_ref(&self) -> &Float {
        &self.mid
    }
    /// The radius bound.
    pub fn rad(&self) -> Mag {
        self.rad
    }
    /// The midpoint's precision in bits.
    pub fn prec(&self) -> u32 {
        self.mid.prec()
    }
    /// Whether the radius is finite.
    pub fn is_finite(&self) -> bool {
        self.rad.is_finite()
    }
    /// Whether x lies in [m − r, m + r] (decided exactly).
    ///
    /// ```
    /// use brdfnorm::numeric::Ball;
    /// assert!(Ball::ln2(64).contains(&rug::Float::with_val(500, rug::float::Constant::Log2)));
    /// ```
    pub fn contains(&self, x: &Float) -> bool {
        if !self.is_finite() {
            return true;
        }
        let (Some(m), Some(xv), Some(r)) = (
            self.mid.to_rational(),
            x.to_rational(),
            self.rad.to_float().to_rational(),
        ) else {
            return false;
        };
        Rational::from(&m - &xv).abs() <= r
    }

    /// Whether 0 may be enclosed (r ≥ |m|): the sign is undecided.
    pub fn contains_zero(&self) -> bool {
        !self.is_finite() || self.rad >= Mag::from_float_lower(&self.mid)
    }

    /// How many of the p bits the radius costs, about p + log₂(2r/|m|) clamped to [0, p]: 0 for an
    /// exact ball, `None` when 0 may be enclosed. Read off the exponents; it only steers how far
    /// the Ziv loop raises the precision.
    ///
    /// ```
    /// use brdfnorm::numeric::Ball;
    /// assert!(Ball::pi(64).lost_bits().unwrap() <= 2);
    /// assert_eq!(Ball::entire(64).lost_bits(), None);
    /// ```
    pub fn lost_bits(&self) -> Option<u32> {
        if self.contains_zero() {
            return None;
        }
        let Some(r) = self.rad.bit_length() else {
            return Some(0);
        };
        let m = i64::from(self.mid.get_exp()?);
        let p = i64::from(self.prec());
        Some((p + 2 + r - m).clamp(0, p) as u32)
    }

    /// Whether the ball is finite, excludes 0 and is narrow — r < 2^(−10)|m| or so: enough for a
    /// rounding decision to be worth trying.
    ///
    /// ```
    /// use brdfnorm::numeric::Ball;
    /// assert!(Ball::pi(64).is_tight());
    /// ```
    pub fn is_tight(&self) -> bool {
        self.rad.is_zero()
            || self
                .lost_bits()
                .is_some_and(|b| b.saturating_add(10) < self.prec())
    }

    fn prec_with(&self, o: &Ball) -> u32 {
        self.prec().max(o.prec())
    }

    /// The same ball with its midpoint rounded to nearest at `prec` bits, the rounding added to
    /// the radius.
    ///
    /// ```
    /// use brdfnorm::numeric::Ball;
    /// use rug::Float;
    /// let third = Ball::exact(Float::with_val(300, 1) / 3u32).with_prec(53);
    /// assert!(third.prec() == 53 && third.contains(&(Float::with_val(300, 1) / 3u32)));
    /// ```
    pub fn with_prec(&self, prec: u32) -> Ball {
        let (mid, err) = nearest(prec, &self.mid);
        Ball::new(mid, self.rad.add(&err))
    }

    /// The sum.
    ///
    /// ```
    /// use brdfnorm::numeric::Ball;
    /// use rug::{Float, Rational};
    /// let s = Ball::rational(&Rational::from((1, 3)), 64).add(&Ball::rational(&Rational::from((2, 3)), 64));
    /// assert!(s.contains(&Float::with_val(64, 1)));
    /// ```
    pub fn add(&self, o: &Ball) -> Ball {
        let (mid, err) = nearest(self.prec_with(o), &self.mid + &o.mid);
        Ball::new(mid, self.rad.add(&o.rad).add(&err))
    }

    /// The difference.
    ///
    /// ```
    /// use brdfnorm::numeric::Ball;
    /// use rug::Float;
    /// let d = Ball::pi(64).sub(&Ball::pi(64));
    /// assert!(d.contains(&Float::with_val(64, 0)));
    /// ```
    pub fn sub(&self, o: &Ball) -> Ball {
        let (mid, err) = nearest(self.prec_with(o), &self.mid - &o.mid);
        Ball::new(mid, self.rad.add(&o.rad).add(&err))
    }

    /// −x, exact.
    pub fn neg(&self) -> Ball {
        Ball {
            mid: -self.mid.clone(),
            rad: self.rad,
        }
    }

    /// x·2^e, exact.
    ///
    /// ```
    /// use brdfnorm::numeric::Ball;
    /// assert_eq!(Ball::pi(64).mul_pow2(3).mid().to_f64(), 8.0 * std::f64::consts::PI);
    /// ```
    pub fn mul_pow2(&self, e: i32) -> Ball {
        Ball::new(
            Float::with_val(self.prec(), &self.mid << e),
            self.rad.mul(&Mag::pow2(i64::from(e))),
        )
    }

    /// The product.
    ///
    /// ```
    /// use brdfnorm::numeric::Ball;
    /// use rug::Float;
    /// let sq = Ball::pi(64).mul(&Ball::pi(64));
    /// assert!(sq.contains(&Float::with_val(300, rug::float::Constant::Pi).square()));
    /// ```
    pub fn mul(&self, o: &Ball) -> Ball {
        let (mid, err) = nearest(self.prec_with(o), &self.mid * &o.mid);
        self.product(o, mid, err)
    }

    /// The product, its midpoints multiplied on two cores
    /// ([`super::split_product::float_product`]): the same ball as [`Ball::mul`], for long
    /// operands in about 0.85 of its time at 3.3·10⁵ bits and 0.78 at 3.3·10⁶, with more work.
    /// For a step that has the machine to itself.
    ///
    /// ```
    /// use brdfnorm::numeric::Ball;
    /// let (a, b) = (Ball::pi(200_000), Ball::inv_pi(200_000).neg());
    /// let (m, n) = (a.mul(&b), a.mul_two_cores(&b));
    /// assert_eq!((m.mid(), m.rad()), (n.mid(), n.rad()));
    /// ```
    pub fn mul_two_cores(&self, o: &Ball) -> Ball {
        let (mid, dir) = super::split_product::float_product(&self.mid, &o.mid, self.prec_with(o));
        let err = rounding_error(&mid, dir);
        self.product(o, mid, err)
    }

    /// The ball of a product from its rounded midpoint and that rounding's error.
    fn product(&self, o: &Ball, mid: Float, err: Mag) -> Ball {
        // |a|·r_b + |b|·r_a + r_a·r_b: a factor's magnitude is read only where the other
        // factor has a radius (an exact node or constant often has none).
        let part = |m: &Float, r: &Mag| {
            if r.is_zero() {
                Mag::ZERO
            } else {
                Mag::from_float(m).mul(r)
            }
        };
        let rad = part(&self.mid, &o.rad)
            .add(&part(&o.mid, &self.rad))
            .add(&self.rad.mul(&o.rad))
            .add(&err);
        Ball::new(mid, rad)
    }

    /// x·c for an exact float c (an integer coefficient, say): one rounding, and the radius
    /// scaled by |c| — cheaper than [`Ball::mul`] with `Ball::exact(c)`, which would clone c.
    ///
    /// ```
    /// use brdfnorm::numeric::Ball;
    /// use rug::Float;
    /// let x = Ball::pi(64).mul_exact(&Float::with_val(8, -3));
    /// assert!(x.contains(&(Float::with_val(300, rug::float::Constant::Pi) * -3i32)));
    /// ```
    pub fn mul_exact(&self, c: &Float) -> Ball {
        self.mul_exact_bounded(c, &Mag::from_float(c))
    }

    /// [`Ball::mul_exact`] with |c| ≤ `c_abs` given: for a coefficient used many times, whose
    /// bound is read once.
    pub(crate) fn mul_exact_bounded(&self, c: &Float, c_abs: &Mag) -> Ball {
        let (mid, err) = nearest(self.prec(), &self.mid * c);
        let rad = if self.rad.is_zero() {
            err
        } else {
            self.rad.mul(c_abs).add(&err)
        };
        Ball::new(mid, rad)
    }

    /// xᵏ for an integer k ≥ 0: the midpoint by MPFR's correctly rounded power, the radius by the
    /// mean value theorem, |(m + δ)ᵏ − mᵏ| ≤ k·r·(|m| + r)^(k−1) for |δ| ≤ r.
    ///
    /// ```
    /// use brdfnorm::numeric::Ball;
    /// use rug::ops::Pow;
    /// use rug::Float;
    /// let x = Ball::pi(64).pow_u(37);
    /// assert!(x.contains(&Float::with_val(300, rug::float::Constant::Pi).pow(37u32)));
    /// ```
    pub fn pow_u(&self, k: u32) -> Ball {
        if !self.is_finite() {
            return Ball::entire(self.prec());
        }
        let (mid, err) = nearest(self.prec(), (&self.mid).pow(k));
        if self.rad.is_zero() || k == 0 {
            return Ball::new(mid, err);
        }
        let base = Mag::from_float(&self.mid).add(&self.rad);
        Ball::new(mid, Mag::power_radius(&self.rad, &base, k).add(&err))
    }

    /// xʸ = e^(y·ln x) for x > 0; the whole line if x's ball reaches 0 or below.
    ///
    /// ```
    /// use brdfnorm::numeric::Ball;
    /// use rug::ops::Pow;
    /// use rug::{Float, Rational};
    /// let x = Ball::exact(Float::with_val(64, 0.75)).pow(&Ball::rational(&Rational::from((37, 2)), 64));
    /// assert!(x.contains(&Float::with_val(300, 0.75).pow(Float::with_val(300, 18.5))));
    /// ```
    pub fn pow(&self, y: &Ball) -> Ball {
        self.ln().mul(y).exp()
    }

    /// The quotient; the whole line when the divisor may be 0.
    ///
    /// ```
    /// use brdfnorm::numeric::Ball;
    /// use rug::Float;
    /// let one = Ball::exact(Float::with_val(64, 1));
    /// assert!(one.div(&Ball::pi(64)).contains(&(1 / Float::with_val(300, rug::float::Constant::Pi))));
    /// assert!(!one.div(&Ball::exact(Float::with_val(64, 0))).is_finite());
    /// ```
    pub fn div(&self, o: &Ball) -> Ball {
        let p = self.prec_with(o);
        let b_lo = Mag::from_float_lower(&o.mid);
        let gap = b_lo.sub_lower(&o.rad);
        if gap.is_zero() {
            return Ball::entire(p);
        }
        let (mid, err) = nearest(p, &self.mid / &o.mid);
        let rad = if self.rad.is_zero() && o.rad.is_zero() {
            err
        } else {
            let num = Mag::from_float(&self.mid)
                .mul(&o.rad)
                .add(&Mag::from_float(&o.mid).mul(&self.rad));
            num.div(&b_lo.mul_lower(&gap)).add(&err)
        };
        Ball::new(mid, rad)
    }

    /// x/z for a non-zero integer z, by GMP's integer division, whose cost is a multiple of z's
    /// length: MPFR divides by a short float at the cost of a full-length division (at a million
    /// digits, 30 ms for a thousand-bit z, against half a millisecond this way). Below 4096 bits
    /// it is [`Ball::div`] by z, cheaper there than the conversions.
    ///
    /// With m = M·2^E and s ≥ 0 chosen so that the quotient keeps p + 2 bits, q = trunc(M·2^s/z)
    /// is within 2^(E−s) of m/z (0 when the division is exact); rounding q·2^(E−s) to p bits adds
    /// half an ulp; the radius becomes r/|z|, rounded up. z = 0 gives the whole line.
    ///
    /// ```
    /// use brdfnorm::numeric::Ball;
    /// use rug::{Float, Integer};
    /// let z = Integer::from(Integer::u_pow_u(7, 300));
    /// let q = Ball::pi(5_000).div_integer(&z);
    /// let want = Float::with_val(6_000, rug::float::Constant::Pi) / Float::with_val(6_000, &z);
    /// assert!(q.contains(&want) && q.prec() == 5_000);
    /// assert!(q.rad().bit_length().unwrap() < want.get_exp().unwrap() as i64 - 4_990);
    /// assert!(!Ball::pi(64).div_integer(&Integer::new()).is_finite());
    /// ```
    pub fn div_integer(&self, z: &Integer) -> Ball {
        let p = self.prec();
        if *z == 0 || !self.is_finite() {
            return Ball::entire(p);
        }
        if p < INTEGER_DIVISION_BITS {
            return self.div(&Ball::short_integer(z, p));
        }
        let z_abs = Integer::from(z.abs_ref());
        let z_lo = Mag::from_float_lower(&Float::with_val_round(64, &z_abs, Round::Down).0);
        let rad = self.rad.div(&z_lo);
        let Some((m, e)) = self.mid.to_integer_exp() else {
            return Ball::new(Float::with_val(p, 0), rad);
        };
        if m == 0 {
            return Ball::new(Float::with_val(p, 0), rad);
        }
        let s = (p + 2 + z.significant_bits()).saturating_sub(m.significant_bits());
        let (q, rem) = (m << s).div_rem(z.clone());
        let (mut v, dir) = Float::with_val_round(p, &q, Round::Nearest);
        let shift = i64::from(e) - i64::from(s);
        match i32::try_from(shift) {
            Ok(sh) => v <<= sh,
            Err(_) => return Ball::entire(p),
        }
        let truncation = if rem == 0 {
            Mag::ZERO
        } else {
            Mag::pow2(shift)
        };
        let err = rounding_error(&v, dir);
        Ball::new(v, rad.add(&err).add(&truncation))
    }

    /// 1/x.
    ///
    /// ```
    /// use brdfnorm::numeric::Ball;
    /// assert_eq!(Ball::pi(64).recip().mid().to_f64(), std::f64::consts::FRAC_1_PI);
    /// ```
    pub fn recip(&self) -> Ball {
        Ball::exact(Float::with_val(self.prec(), 1)).div(self)
    }

    /// √x, for x > 0 (or an exact x ≥ 0); the whole line if the ball reaches 0 or below.
    ///
    /// ```
    /// use brdfnorm::numeric::Ball;
    /// use rug::Float;
    /// let r = Ball::exact(Float::with_val(64, 2)).sqrt();
    /// assert!(r.contains(&Float::with_val(300, 2).sqrt()));
    /// ```
    pub fn sqrt(&self) -> Ball {
        let p = self.prec();
        if self.mid < 0 || !self.is_finite() {
            return Ball::entire(p);
        }
        let (mid, err) = nearest(p, self.mid.sqrt_ref());
        if self.rad.is_zero() {
            return Ball::new(mid, err);
        }
        let lower = Mag::from_float_lower(&self.mid).sub_lower(&self.rad);
        if lower.is_zero() {
            return Ball::entire(p);
        }
        // r/(√m + √(m − r)) ≤ r/(2√(m − r)).
        let slope = self
            .rad
            .div(&lower.sqrt_lower().mul_lower(&Mag::from_u64(2)));
        Ball::new(mid, slope.add(&err))
    }

    /// eˣ.
    ///
    /// ```
    /// use brdfnorm::numeric::Ball;
    /// use rug::Float;
    /// assert!(Ball::ln2(64).exp().contains(&Float::with_val(64, 2)));
    /// ```
    pub fn exp(&self) -> Ball {
        // e^m (e^r − 1), with e^m ≤ |mid| + err.
        let p = self.prec();
        let value = elementary::exp(&self.mid, p).unwrap_or_else(|| nearest(p, self.mid.exp_ref()));
        self.growing(value, false)
    }

    /// 2ˣ.
    ///
    /// ```
    /// use brdfnorm::numeric::Ball;
    /// use rug::{Float, Rational};
    /// let x = Ball::rational(&Rational::from((-37, 2)), 64).exp2();
    /// assert!(x.contains(&Float::with_val(300, Float::with_val(300, -18.5).exp2())));
    /// ```
    pub fn exp2(&self) -> Ball {
        // 2^m (2^r − 1) ≤ 2^m (e^r − 1), since ln 2 < 1.
        self.growing(nearest(self.prec(), self.mid.exp2_ref()), false)
    }

    /// eˣ − 1 without the cancellation of computing eˣ first.
    ///
    /// ```
    /// use brdfnorm::numeric::Ball;
    /// use rug::Float;
    /// assert!(Ball::ln2(64).expm1().contains(&Float::with_val(64, 1)));
    /// ```
    pub fn expm1(&self) -> Ball {
        // |expm1(x) − expm1(m)| = e^m |e^(x−m) − 1|, with e^m = 1 + expm1(m) ≤ 1 + |mid| + err.
        self.growing(nearest(self.prec(), self.mid.exp_m1_ref()), true)
    }

    /// The ball of f(m ± r) for f = exp, 2ˣ or expm1, from f(m) rounded to nearest with its error:
    /// |f(x) − f(m)| ≤ e^m (e^r − 1) on the ball, with e^m bounded by |f(m)| + err (plus 1 for
    /// expm1, `plus_one`).
    fn growing(&self, (mid, err): (Float, Mag), plus_one: bool) -> Ball {
        if !self.is_finite() {
            return Ball::entire(self.prec());
        }
        let base = if plus_one {
            Mag::from_u64(1)
        } else {
            Mag::ZERO
        };
        let e_m = base.add(&Mag::from_float(&mid)).add(&err);
        let rad = e_m.mul(&self.rad.expm1()).add(&err);
        Ball::new(mid, rad)
    }

    /// sin x: |sin′| ≤ 1, so the radius grows by at most r.
    ///
    /// ```
    /// use brdfnorm::numeric::Ball;
    /// use rug::Float;
    /// assert!(Ball::pi(64).sin().contains(&Float::with_val(64, 0)));
    /// ```
    pub fn sin(&self) -> Ball {
        self.contracting(nearest(self.prec(), self.mid.sin_ref()))
    }

    /// cos x: |cos′| ≤ 1.
    ///
    /// ```
    /// use brdfnorm::numeric::Ball;
    /// use rug::Float;
    /// assert!(Ball::pi(64).cos().contains(&Float::with_val(64, -1)));
    /// ```
    pub fn cos(&self) -> Ball {
        self.contracting(nearest(self.prec(), self.mid.cos_ref()))
    }

    /// (sin x, cos x) from one MPFR evaluation, which costs little more than either alone; each
    /// with |′| ≤ 1, as [`Ball::sin`] and [`Ball::cos`].
    ///
    /// ```
    /// use brdfnorm::numeric::Ball;
    /// use rug::Float;
    /// let (s, c) = Ball::pi(64).mul_pow2(-2).sin_cos();
    /// let half = Float::with_val(300, 0.5).sqrt();
    /// assert!(s.contains(&half) && c.contains(&half));
    /// ```
    pub fn sin_cos(&self) -> (Ball, Ball) {
        let p = self.prec();
        let (mut sin, mut cos) = (self.mid.clone(), Float::new(p));
        let (ds, dc) = sin.sin_cos_round(&mut cos, Round::Nearest);
        let (es, ec) = (rounding_error(&sin, ds), rounding_error(&cos, dc));
        (self.contracting((sin, es)), self.contracting((cos, ec)))
    }

    /// atan x: |atan′| = 1/(1 + x²) ≤ 1.
    ///
    /// ```
    /// use brdfnorm::numeric::Ball;
    /// use rug::Float;
    /// let q = Ball::exact(Float::with_val(64, 1)).atan().mul_pow2(2);
    /// assert!(q.contains(&Float::with_val(300, rug::float::Constant::Pi)));
    /// ```
    pub fn atan(&self) -> Ball {
        let p = self.prec();
        let value =
            elementary::atan(&self.mid, p).unwrap_or_else(|| nearest(p, self.mid.atan_ref()));
        self.contracting(value)
    }

    /// f(m ± r) for an f with |f′| ≤ 1 everywhere, from f(m) with its error bound err: radius
    /// r + err.
    fn contracting(&self, (mid, err): (Float, Mag)) -> Ball {
        if !self.is_finite() {
            return Ball::entire(self.prec());
        }
        Ball::new(mid, self.rad.add(&err))
    }

    /// ln x, for x > 0; the whole line if the ball reaches 0 or below.
    ///
    /// ```
    /// use brdfnorm::numeric::Ball;
    /// use rug::Float;
    /// let l = Ball::exact(Float::with_val(64, 2)).ln();
    /// assert!(l.contains(&Float::with_val(300, rug::float::Constant::Log2)));
    /// ```
    pub fn ln(&self) -> Ball {
        let p = self.prec();
        if self.mid <= 0 || !self.is_finite() {
            return Ball::entire(p);
        }
        let lower = Mag::from_float_lower(&self.mid).sub_lower(&self.rad);
        if lower.is_zero() {
            return Ball::entire(p);
        }
        let (mid, err) =
            elementary::ln(&self.mid, p).unwrap_or_else(|| nearest(p, self.mid.ln_ref()));
        Ball::new(mid, self.rad.div(&lower).add(&err))
    }
}

impl From<Interval> for Ball {
    fn from(i: Interval) -> Ball {
        Ball::from_interval(&i)
    }
}

impl From<Ball> for Interval {
    fn from(b: Ball) -> Interval {
        b.to_interval()
    }
}
